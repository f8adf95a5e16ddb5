"""Landing-safety maps: the probability of a landing within limits over one-way delay x packet loss and
over delay x turbulence intensity, TDPA off and on side by side, with Wilson 95 % intervals, and the
landing-time distributions. One command runs the whole study through scripts/sweep.py (progress bar,
outcome per run, per-run timeout, resumable) and writes the maps to docs/.

Usage:
  .venv/bin/python scripts/safety_maps.py [--seeds-loss 15] [--seeds-turbulence 13] [--jobs N | --dask ADDR]
      [--out out/safety] [--docs docs] [--quick]

The study (defaults: 1,000 runs):
- map 1, delay x loss: one-way delay 0.1, 0.3, 0.5, 0.7, 0.9 s (both links) x Bernoulli loss 0, 0.1,
  0.2, 0.4 (both links) x TDPA off / on, in light Dryden turbulence (`fig9.ssv`, the reference case of
  the touchdown targets) so that every replicate differs (turbulence and channel seeds per run);
  `--seeds-loss` replicates per cell (15: 600 runs);
- map 2, delay x turbulence: the same delays x MIL-F-8785C intensity none / light / moderate / severe
  (`aircraft.turbulence` 0-3, no loss) x TDPA off / on. Without turbulence and loss a run has no random
  input, so that column is one run per cell (the map says "1 run, deterministic"); the others have
  `--seeds-turbulence` replicates (13: 400 runs). Severe turbulence is beyond the airframe's envelope
  in places: report only.
A run lands when the ground vehicle's verdict is `landed` (a touchdown within every limit) within 150 s,
whatever the number of retries; each cell shows the landed fraction k/n, and the figure its Wilson
score interval (95 %). Every seed is derived from a hash of the run's parameters (scripts/sweep.py),
so a rerun gives the same rows and `--resume` (always on) continues an interrupted study. Rows of
another build or other options are refused (scripts/sweep.py, the fingerprint); `--fresh` removes
the study's rows first.

Outputs: `<out>/delay_loss.csv`, `<out>/delay_turbulence*.csv` (one row per run), and in `<docs>`:
`figures/safety_delay_loss.png`, `figures/safety_delay_turbulence.png`, `figures/landing_times.png`
and `safety_maps.md` (tables with k/n and intervals, outcome counts, wall time, machine).
`--quick` runs a 2 x 2 x 2 study with one replicate and writes to --out only (for the tests).
"""
import argparse
import csv
import math
import os
import pathlib
import platform
import subprocess
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # also when loaded by path
import landing_runs  # noqa: E402
import sweep  # noqa: E402
from landing_runs import LANDED, LANDING, ROOT, wilson  # noqa: E402

DELAYS = ["0.1", "0.3", "0.5", "0.7", "0.9"]
LOSSES = ["0", "0.1", "0.2", "0.4"]
TURBULENCE = {"0": "none", "1": "light", "2": "moderate", "3": "severe"}
TDPA = ["false", "true"]
STOP_TIME = 150.0


def study_plan(seeds_loss, seeds_turbulence, quick=False):
    """The sweeps of the study: (name, --grid items, --seeds, --ssv list)."""
    delays = DELAYS[::4] if quick else DELAYS
    losses = LOSSES[::3] if quick else LOSSES
    turb = ["1", "2"] if quick else [k for k in TURBULENCE if k != "0"]
    fig9 = [str(LANDING / "fig9.ssv")]
    grid = lambda *g: [x for item in g for x in ("--grid", item)]
    plan = [("delay_loss", grid("delay=" + ",".join(delays), "loss=" + ",".join(losses), "tdpa_on=false,true"),
             seeds_loss, fig9)]
    if not quick:
        plan.append(("delay_turbulence0", grid("delay=" + ",".join(delays), "turbulence=0", "tdpa_on=false,true"), 1,
                     []))
    plan.append(("delay_turbulence", grid("delay=" + ",".join(delays), "turbulence=" + ",".join(turb),
                                          "tdpa_on=false,true"), seeds_turbulence, []))
    return plan


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def cells(rows, x, y):
    """(tdpa_on, y value, x value) -> {"k", "n", "lo", "hi", "outcomes", "times"} over the rows."""
    out = {}
    for r in rows:
        c = out.setdefault((r["tdpa_on"], r[y], r[x]), {"k": 0, "n": 0, "outcomes": {}, "times": []})
        c["n"] += 1
        c["outcomes"][r["outcome"]] = c["outcomes"].get(r["outcome"], 0) + 1
        if r["outcome"] == LANDED:
            c["k"] += 1
            c["times"].append(float(r["landing_time"]))
    for c in out.values():
        c["lo"], c["hi"] = wilson(c["k"], c["n"])
    return out


def heat_maps(table, xs, ys, x_label, y_label, y_names, title, path):
    """Two heat maps (TDPA off, TDPA on) of the landed fraction, each cell annotated with k/n and the
    Wilson 95 % interval."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axes = plt.subplots(1, 2, figsize=(11, 0.9 * len(ys) + 2.0), sharey=True)
    for ax, on in zip(axes, TDPA):
        p = np.full((len(ys), len(xs)), np.nan)
        for i, yv in enumerate(ys):
            for j, xv in enumerate(xs):
                c = table.get((on, yv, xv))
                if not c:
                    continue
                p[i, j] = c["k"] / c["n"]
                txt = f"{c['k']}/{c['n']}\n[{c['lo']:.2f}, {c['hi']:.2f}]"
                ax.text(j, i, txt, ha="center", va="center", fontsize=7.5,
                        color="white" if p[i, j] < 0.15 or p[i, j] > 0.95 else "black")
        im = ax.imshow(p, vmin=0, vmax=1, cmap="RdYlGn", origin="lower", aspect="auto")
        ax.set_xticks(range(len(xs)), xs)
        ax.set_yticks(range(len(ys)), [y_names.get(y, y) for y in ys])
        ax.set_xlabel(x_label)
        ax.set_title(f"TDPA {'on' if on == 'true' else 'off'}")
    axes[0].set_ylabel(y_label)
    fig.colorbar(im, ax=axes, label="P(landing within limits)", shrink=0.9)
    fig.suptitle(title, fontsize=10)
    pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def landing_time_plot(groups, path):
    """Box plots of the landing time per delay, TDPA off and on, one panel per group of runs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(groups), figsize=(5.5 * len(groups), 3.6), sharey=True, squeeze=False)
    for ax, (title, rows) in zip(axes[0], groups):
        for k, (on, color) in enumerate(zip(TDPA, ["tab:orange", "tab:blue"])):
            data = [[float(r["landing_time"]) for r in rows
                     if r["delay"] == d and r["tdpa_on"] == on and r["outcome"] == LANDED] for d in DELAYS]
            pos = [i + (k - 0.5) * 0.35 for i in range(len(DELAYS))]
            keep = [(p, d) for p, d in zip(pos, data) if d]
            if keep:
                b = ax.boxplot([d for _, d in keep], positions=[p for p, _ in keep], widths=0.3, patch_artist=True,
                               manage_ticks=False, medianprops={"color": "black"})
                for patch in b["boxes"]:
                    patch.set_facecolor(color)
            ax.plot([], [], color=color, lw=6, label=f"TDPA {'on' if on == 'true' else 'off'}")
        ax.set_xticks(range(len(DELAYS)), DELAYS)
        ax.set_xlabel("one-way delay (s)")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("landing time t_td (s), landed runs")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def markdown_table(table, xs, ys, y_label, y_names, x_label="delay (s)"):
    lines = []
    for on in TDPA:
        lines += ["", f"TDPA {'on' if on == 'true' else 'off'}: landed k/n [Wilson 95 %]", "",
                  f"| {y_label} \\ {x_label} | " + " | ".join(xs) + " |", "|---" * (len(xs) + 1) + "|"]
        for yv in ys:
            row = []
            for xv in xs:
                c = table.get((on, yv, xv))
                row.append(f"{c['k']}/{c['n']} [{c['lo']:.2f}, {c['hi']:.2f}]" if c else "")
            lines.append(f"| {y_names.get(yv, yv)} | " + " | ".join(row) + " |")
    return lines


def outcome_table(rows):
    kinds = sorted({r["outcome"] for r in rows})
    lines = ["| TDPA | runs | " + " | ".join(kinds) + " |", "|---" * (len(kinds) + 2) + "|"]
    for on in TDPA:
        g = [r for r in rows if r["tdpa_on"] == on]
        lines.append(f"| {'on' if on == 'true' else 'off'} | {len(g)} | "
                     + " | ".join(str(sum(r["outcome"] == k for r in g)) for k in kinds) + " |")
    return lines


def time_table(rows):
    lines = ["| delay (s) | TDPA off: median t_td (s) [min, max], n | TDPA on: median t_td (s) [min, max], n |",
             "|---|---|---|"]
    for d in DELAYS:
        cols = []
        for on in TDPA:
            t = sorted(float(r["landing_time"]) for r in rows
                       if r["delay"] == d and r["tdpa_on"] == on and r["outcome"] == LANDED)
            cols.append(f"{t[len(t) // 2]:.1f} [{t[0]:.1f}, {t[-1]:.1f}], {len(t)}" if t else "no landing")
        lines.append(f"| {d} | " + " | ".join(cols) + " |")
    return lines


def machine():
    try:
        model = next(l.split(":", 1)[1].strip() for l in subprocess.run(["lscpu"], capture_output=True, text=True)
                     .stdout.splitlines() if l.startswith("Model name"))
    except (OSError, StopIteration):
        model = platform.processor() or "unknown CPU"
    return f"{model}, {os.cpu_count()} cores"


def write_docs(docs, loss_rows, turb_rows, wall, n_runs, command, jobs):
    figs = pathlib.Path(docs) / "figures"
    lt = cells(loss_rows, "delay", "loss")
    tt = cells(turb_rows, "delay", "turbulence")
    loss_names = {v: v for v in LOSSES}
    turb_names = {k: v for k, v in TURBULENCE.items()}
    heat_maps(lt, DELAYS, LOSSES, "one-way delay (s)", "packet loss (both links)", loss_names,
              "P(landing within limits), light turbulence: delay x loss", figs / "safety_delay_loss.png")
    heat_maps(tt, DELAYS, list(TURBULENCE), "one-way delay (s)", "turbulence (MIL-F-8785C)", turb_names,
              "P(landing within limits), no loss: delay x turbulence", figs / "safety_delay_turbulence.png")
    landing_time_plot([("light turbulence, all loss rates", loss_rows),
                       ("no loss, all turbulence intensities", turb_rows)], figs / "landing_times.png")
    all_rows = loss_rows + turb_rows
    md = ["# Landing-safety maps", "",
          "The probability of a landing within every touchdown limit (the ground vehicle's verdict `landed`, "
          "any number of retries, within 150 s) over one-way delay x packet loss and over delay x turbulence "
          "intensity, TDPA off and on, with Wilson 95 % score intervals. Generated by "
          "`scripts/safety_maps.py` (the study's plan and definitions are in its docstring); do not edit by hand.",
          "", f"Command: `{command}`", "",
          f"{n_runs} runs in {wall:.0f} s wall time on {machine()} ({jobs}), "
          f"{n_runs / wall:.2f} runs/s (the runs of this invocation; a resumed study counts only the new ones).",
          "",
          "## Delay x loss (light Dryden turbulence, `fig9.ssv`)", "",
          "![delay x loss](figures/safety_delay_loss.png)",
          *markdown_table(lt, DELAYS, LOSSES, "loss", loss_names), "",
          "## Delay x turbulence (no loss)", "",
          "Without turbulence and loss a run has no random input: that row is one deterministic run per cell.",
          "Severe turbulence is report-only (beyond the airframe's envelope in places).", "",
          "![delay x turbulence](figures/safety_delay_turbulence.png)",
          *markdown_table(tt, DELAYS, list(TURBULENCE), "turbulence", turb_names), "",
          "## Outcomes", "", *outcome_table(all_rows), "",
          "## Landing times", "", "![landing times](figures/landing_times.png)", "",
          "Light turbulence, all loss rates:", "", *time_table(loss_rows), "",
          "No loss, all turbulence intensities:", "", *time_table(turb_rows), ""]
    (pathlib.Path(docs) / "safety_maps.md").write_text("\n".join(md))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--seeds-loss", type=int, default=15, help="replicates per delay x loss cell (default 15)")
    ap.add_argument("--seeds-turbulence", type=int, default=13,
                    help="replicates per delay x turbulence cell with turbulence (default 13)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--dask", metavar="ADDRESS", help="run on a Dask cluster (see scripts/sweep.py)")
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "safety")
    ap.add_argument("--docs", type=pathlib.Path, default=ROOT / "docs")
    ap.add_argument("--quick", action="store_true", help="a 2 x 2 x 2 study, one replicate, no docs")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--fresh", action="store_true",
                    help="remove the study's rows in --out first (a resume refuses rows of another build)")
    a = ap.parse_args(argv)
    if a.seeds_loss < 1 or a.seeds_turbulence < 1:
        ap.error("--seeds-loss and --seeds-turbulence must be >= 1")
    seeds = (1, 1) if a.quick else (a.seeds_loss, a.seeds_turbulence)
    plan = study_plan(*seeds, quick=a.quick)
    a.out.mkdir(parents=True, exist_ok=True)
    if a.fresh:
        for name, *_ in plan:
            for f in (a.out / f"{name}.csv", sweep.fingerprint_path(a.out / f"{name}.csv")):
                f.unlink(missing_ok=True)
    t0 = time.perf_counter()
    failed = 0
    resumed = sum(len(read_rows(a.out / f"{name}.csv")) for name, *_ in plan if (a.out / f"{name}.csv").exists())
    for name, grid, n, ssv in plan:
        argv = [*grid, "--seeds", str(n), "--stop-time", str(STOP_TIME), "--out", str(a.out / f"{name}.csv"),
                "--resume", *[x for f in ssv for x in ("--ssv", f)],
                *(["--dask", a.dask] if a.dask else ["--jobs", str(a.jobs)]),
                *(["--no-progress"] if a.no_progress else [])]
        print(f"== {name}: {len(sweep.make_runs(sweep.parse_grid(grid[1::2]), n))} runs", flush=True)
        failed += sweep.main(argv)
    wall = time.perf_counter() - t0
    loss_rows = read_rows(a.out / "delay_loss.csv")
    turb_rows = [r for name, *_ in plan if name.startswith("delay_turbulence") for r in read_rows(a.out / f"{name}.csv")]
    n_runs = len(loss_rows) + len(turb_rows)
    print(f"study: {n_runs} runs in {wall:.1f} s ({n_runs / wall:.2f} runs/s)"
          + (f"; {resumed} rows were there before (resumed)" if resumed else ""))
    if not a.quick:
        command = ".venv/bin/python scripts/safety_maps.py"
        command += f" --seeds-loss {a.seeds_loss}" if a.seeds_loss != 15 else ""
        command += f" --seeds-turbulence {a.seeds_turbulence}" if a.seeds_turbulence != 13 else ""
        where = f"--dask {a.dask}" if a.dask else f"--jobs {a.jobs}"
        write_docs(a.docs, loss_rows, turb_rows, wall, n_runs - resumed, command, where)
        print(f"maps in {a.docs / 'safety_maps.md'} and {a.docs / 'figures'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
