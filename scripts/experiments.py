"""The paper's experiments (Figs. 9, 10, 11, and a touchdown study over turbulence seeds) on the landing system, run by our master.

Usage: .venv/bin/python scripts/experiments.py [--tecs] [--jobs N]

Runs every experiment with `landing-master` (path from $LANDING_MASTER, else
target/release/landing-master; build it and `scripts/package` first), two processes at a time (--jobs),
and writes docs/figures/fig9.png, fig10.png, fig11.png and the table docs/results.md. Raw CSV and
summary JSON files go to out/experiments/. With --tecs it also regenerates
aircraft-fmu/tecs_decoupling.png (runs the aircraft-fmu test that writes its CSV).
"""
import argparse
import os
import pathlib
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # also when loaded by path
from landing_runs import LANDING, ROOT, STOP_ON_LANDING, SYSTEM, missing, outcome, run_case  # noqa: E402

OUT = ROOT / "out" / "experiments"
DOCS = ROOT / "docs"
FIGURES = DOCS / "figures"
DELAYS = [round(0.1 * k, 1) for k in range(1, 10)]  # one-way delay, s (Fig. 9)
FIG10_DELAYS = [0.1, 0.9]
DECIMATION = 5  # 0.05 s rows: enough for the plots, small files
RECORD = [
    "aircraft.x", "aircraft.y", "aircraft.h",
    "ugv.x", "ugv.y", "ugv.h_platform",
    "tdpa_a.V_k_des", "tdpa_g.V_k_des", "tdpa_a.n_retry", "tdpa_a.phase",
]
FIG11_WINDOWS = [(5, 15), (20, 30), (75, 90)]
FIG11_CASES = {  # name: (label, extra master options)
    "fig11_2d": ("2-D port, PO/PC on at 30 s", {"scenario": LANDING / "fig11.json"}),
    "fig11_scalar": ("scalar port (paper), PO/PC on at 30 s",
                     {"scenario": LANDING / "fig11.json", "set": ["tdpa_a.port=0", "tdpa_g.port=0"]}),
    "fig11_off": ("PO/PC never on", {}),
}


def read_columns(csv):
    data = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
    return {k: data[k] for k in data.dtype.names}


def run_master(name, options):
    """Run one experiment (master options of `landing_runs.master_args`); return (columns as a dict of
    arrays, summary dict, wall time)."""
    case = run_case(SYSTEM, read=read_columns, cwd=ROOT, decimation=DECIMATION, output_file=OUT / f"{name}.csv",
                    summary_json=OUT / f"{name}.json", record=RECORD, **options)
    if not case.ok:
        sys.exit(f"{name}: landing-master failed ({case.returncode}):\n{case.stderr}")
    return case.data, case.summary, case.wall


def fig9_args(delay, tdpa_on):
    sets = [f"link_ag.delay={delay}", f"link_ga.delay={delay}"]
    if not tdpa_on:
        sets += ["tdpa_a.tdpa_on=false", "tdpa_g.tdpa_on=false"]
    return {"ssv": LANDING / "fig9.ssv", "stop_time": 150, "stop_when": STOP_ON_LANDING, "set": sets}


SEEDS = [1, 2, 3, 4, 5]  # turbulence seeds of the touchdown study (docs/reproduction-targets.md: 5 seeds per cell)


def td_args(delay, tdpa_on, seed):
    """The Fig. 9 run with turbulence seed `seed`, or in still air when `seed` is None."""
    args = fig9_args(delay, tdpa_on)
    args["set"].append("aircraft.turbulence=0" if seed is None else f"aircraft.turb_seed={seed}")
    return args


def td_key(delay, seed):
    """Key of the TDPA-on touchdown run with turbulence seed `seed`: seed 1 is the Fig. 9 run itself."""
    return ("fig9", delay, True) if seed == 1 else ("td", delay, True, seed)


def fig11_args(extra):
    return {"ssv": LANDING / "fig11.ssv", "stop_time": 90, **extra}


def rel_norm(d):
    """3-D relative position |platform - aircraft|, m."""
    return np.sqrt((d["ugv.x"] - d["aircraft.x"]) ** 2 + (d["ugv.y"] - d["aircraft.y"]) ** 2
                   + (d["ugv.h_platform"] - d["aircraft.h"]) ** 2)


def retry_times(d):
    """Times at which tdpa_a.n_retry counts up (the go-around decisions)."""
    n = d["tdpa_a.n_retry"]
    return d["time"][1:][np.diff(n) > 0]


def plot_fig9(runs):
    fig, axes = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    colors = plt.cm.viridis(np.linspace(0, 0.95, len(DELAYS)))
    for ax, on in zip(axes, [False, True]):
        for delay, c in zip(DELAYS, colors):
            d, s, _ = runs[("fig9", delay, on)]
            r = rel_norm(d)
            ax.plot(d["time"], r, color=c, lw=1, label=f"{delay:.1f} s")
            tr = retry_times(d)
            ax.plot(tr, np.interp(tr, d["time"], r), "x", color=c, ms=8, mew=2)
            if s["domain"]["landing"]["landed"]:
                ax.plot(d["time"][-1], r[-1], "o", color=c, ms=4)
        ax.set_title(f"TDPA {'on' if on else 'off'} (x: retry, o: landed)")
        ax.set_ylabel("|relative position| (m)")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(title="one-way delay", ncol=3, fontsize=8)
    axes[1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(FIGURES / "fig9.png", dpi=120)
    plt.close(fig)


def plot_fig10(runs):
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5), sharex="row")
    for row, delay in enumerate(FIG10_DELAYS):
        for col, (var, who) in enumerate([("tdpa_a.V_k_des", "UAV"), ("tdpa_g.V_k_des", "UGV")]):
            ax = axes[row, col]
            for on, color in [(False, "black"), (True, "red")]:
                d, _, _ = runs[("fig9", delay, on)]
                ax.plot(d["time"], d[var], color=color, lw=0.8, label=f"TDPA {'on' if on else 'off'}")
            ax.set_title(f"{who}, one-way delay {delay} s")
            ax.set_ylabel("desired ground speed (m/s)")
            ax.grid(True, alpha=0.3)
    axes[0, 0].legend()
    for ax in axes[1]:
        ax.set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(FIGURES / "fig10.png", dpi=120)
    plt.close(fig)


def plot_fig11(runs):
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    styles = {"fig11_2d": ("tab:red", "-"), "fig11_scalar": ("tab:blue", "-"), "fig11_off": ("gray", ":")}
    for name, (label, _) in FIG11_CASES.items():
        d, _, _ = runs[(name,)]
        color, ls = styles[name]
        axes[0].plot(d["time"], d["ugv.x"] - d["aircraft.x"], color=color, ls=ls, lw=1, label=label)
        axes[1].plot(d["time"], d["ugv.y"] - d["aircraft.y"], color=color, ls=ls, lw=1, label=label)
    for ax, name in zip(axes, ["x", "y"]):
        ax.axvline(30, color="k", ls="--", lw=1)
        ax.set_ylabel(f"relative {name} (m)")
        ax.grid(True, alpha=0.3)
    axes[0].set_title("4 s round trip from 5 s, crosswind gust at 5 s, PO/PC on at 30 s (dashed)")
    axes[1].set_xlabel("time (s)")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(FIGURES / "fig11.png", dpi=120)
    plt.close(fig)


def fmt(v, spec=".3g"):
    return "–" if v is None else format(v, spec)


def write_table(runs, total_wall, jobs):
    lines = [
        "# Results of the experiments",
        "",
        "Generated by `.venv/bin/python scripts/experiments.py` (our master, Gauss-Seidel in the "
        "stepping order of the SSD's annotation, step 0.01 s). Do not edit by hand.",
        "",
        "## Fig. 9 / Fig. 10: delay sweep (`fig9.ssv`, stop on `ugv.landed`/`ugv.crashed`, 150 s max)",
        "",
        "PC duty: fraction of steps with `pc_active`; min margin: smallest passivity margin "
        "(`tdpa_x.margin`, J) over the run, as printed by the master's summary.",
        "",
        "| delay (s) | TDPA | landed | landing time (s) | retries | PC duty UAV | PC duty UGV "
        "| min margin UAV (J) | min margin UGV (J) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for delay in DELAYS:
        for on in [False, True]:
            _, s, _ = runs[("fig9", delay, on)]
            L = s["domain"]["landing"]
            landed = "yes" if L["landed"] else ("crashed" if L.get("crashed") else "no")
            lines.append(
                f"| {delay:.1f} | {'on' if on else 'off'} | {landed} "
                f"| {fmt(L.get('landing_time'), '.1f') if L['landed'] else '–'} | {L.get('retries', '–')} "
                f"| {fmt(L.get('pc_active_fraction_a'), '.2f')} | {fmt(L.get('pc_active_fraction_g'), '.2f')} "
                f"| {fmt(L.get('min_margin_a'))} | {fmt(L.get('min_margin_g'))} |")
    lines += [
        "",
        "## Fig. 11: 4 s round trip and a gust at 5 s, PO/PC on at 30 s (`fig11.ssv`, `fig11.json`, 90 s)",
        "",
        "Peak |relative position| (platform minus aircraft), m, in each window.",
        "",
        "| case | " + " | ".join(f"x [{a},{b}] s | y [{a},{b}] s" for a, b in FIG11_WINDOWS) + " |",
        "|---|" + "---|---|" * len(FIG11_WINDOWS),
    ]
    for name, (label, _) in FIG11_CASES.items():
        d, _, _ = runs[(name,)]
        t, xr, yr = d["time"], d["ugv.x"] - d["aircraft.x"], d["ugv.y"] - d["aircraft.y"]
        cells = []
        for a, b in FIG11_WINDOWS:
            w = (t >= a) & (t <= b)
            cells += [f"{np.max(np.abs(xr[w])):.2f}", f"{np.max(np.abs(yr[w])):.2f}"]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    lines += [
        "",
        "## Touchdown: still air and five turbulence seeds (`fig9.ssv` with `aircraft.turbulence=0` or "
        "`aircraft.turb_seed=1..5`)",
        "",
        "Still air: the Fig. 9 start without turbulence. Turbulent: TDPA on, light Dryden turbulence, "
        f"seeds {SEEDS[0]}-{SEEDS[-1]}; landed counts touchdowns within every landing limit (sink "
        "<= 0.5 m/s, horizontal relative speed <= 1 m/s, |dx| <= 1.5 m, |dy| <= 2 m); seed 1 is the Fig. 9 "
        "run (`fig9.ssv` sets `turb_seed = 1`); sink is the relative sink speed at the first touchdown.",
        "",
        "| delay (s) | still air, TDPA off | still air, TDPA on: landing time (s), sink (m/s) "
        "| turbulent, TDPA on: landed | sink mean (m/s) | sink max (m/s) | max retries |",
        "|---|---|---|---|---|---|---|",
    ]
    for delay in DELAYS:
        off = runs[("td", delay, False, None)][1]["domain"]["landing"]
        on = runs[("td", delay, True, None)][1]["domain"]["landing"]
        turb = [runs[td_key(delay, seed)][1]["domain"]["landing"] for seed in SEEDS]
        sinks = [L["dvz_td"] for L in turb if "dvz_td" in L]
        off_cell = (f"landed {off['landing_time']:.1f} s" if off["landed"] else
                    outcome(False, off["crashed"], "dvz_td" in off)) + f", {off['retries']} retries"
        on_cell = (f"{on['landing_time']:.1f}, {on['dvz_td']:.2f}" if on["landed"] else
                   f"not landed ({on['retries']} retries)")
        lines.append(
            f"| {delay:.1f} | {off_cell} | {on_cell} | {sum(L['landed'] for L in turb)}/{len(turb)} "
            f"| {fmt(np.mean(sinks) if sinks else None, '.2f')} | {fmt(max(sinks) if sinks else None, '.2f')} "
            f"| {max(L['retries'] for L in turb)} |")
    lines += ["", f"{len(runs)} runs, {total_wall:.1f} s wall time in all ({jobs} processes).", ""]
    (DOCS / "results.md").write_text("\n".join(lines))


def tecs_plot():
    """aircraft-fmu/tecs_decoupling.png, as aircraft-fmu/README.md describes it."""
    csv = OUT / "tecs.csv"
    env = dict(os.environ, AIRCRAFT_DECOUPLING_CSV=str(csv))
    subprocess.run(["cargo", "test", "-p", "aircraft-fmu", "--release", "--test", "flight", "tecs_decouples"],
                   cwd=ROOT, env=env, check=True)
    subprocess.run([sys.executable, "aircraft-fmu/plot_tecs_decoupling.py", str(csv),
                    "aircraft-fmu/tecs_decoupling.png"], cwd=ROOT, check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tecs", action="store_true", help="also regenerate aircraft-fmu/tecs_decoupling.png")
    parser.add_argument("--jobs", type=int, default=2, help="parallel master processes (default 2)")
    opts = parser.parse_args()
    if why := missing():
        sys.exit(why)
    OUT.mkdir(parents=True, exist_ok=True)
    FIGURES.mkdir(parents=True, exist_ok=True)

    jobs = {("fig9", d, on): (f"fig9_{d:.1f}_{'on' if on else 'off'}", fig9_args(d, on))
            for d in DELAYS for on in [False, True]}
    jobs.update({(name,): (name, fig11_args(extra)) for name, (_, extra) in FIG11_CASES.items()})
    for d in DELAYS:
        for on, seed in [(False, None), (True, None)] + [(True, s) for s in SEEDS if s != 1]:
            tag = "still" if seed is None else f"seed{seed}"
            jobs[("td", d, on, seed)] = (f"td_{d:.1f}_{'on' if on else 'off'}_{tag}", td_args(d, on, seed))
    t0 = time.perf_counter()
    with ThreadPoolExecutor(max_workers=opts.jobs) as pool:  # each thread waits on one master process
        futures = {key: pool.submit(run_master, *job) for key, job in jobs.items()}
        runs = {key: f.result() for key, f in futures.items()}
    total = time.perf_counter() - t0
    for key, (_, s, wall) in runs.items():
        L = s["domain"]["landing"]
        print(f"{jobs[key][0]:16s} {wall:5.2f} s  end {s['end_time']:6.2f} s  landed {L['landed']!s:5s} "
              f"retries {L.get('retries')}")

    plot_fig9(runs)
    plot_fig10(runs)
    plot_fig11(runs)
    write_table(runs, total, opts.jobs)
    print(f"wrote {FIGURES}/fig9.png fig10.png fig11.png and {DOCS}/results.md ({len(runs)} runs, {total:.1f} s)")
    if opts.tecs:
        tecs_plot()


if __name__ == "__main__":
    main()
