"""Touchdown study: the success rate of the cooperative landing in turbulence, with its Wilson 95 %
interval and the distribution of touchdown sink rates.

Usage:
  .venv/bin/python scripts/touchdown_study.py [--runs 207] [--seed0 1001] [--ssv fig9.ssv [--ssv ...]]
      [--delays 0.1,...,0.9] [--design independent|paired] [--tdpa on|off] [--set INST.VAR=VALUE ...] [--jobs N]
      [--system fmus/Landing.ssp] [--markdown docs/touchdown_study.md] [--png docs/figures/touchdown_sinks.png]
      [--json out/touchdown.json]

Run k (k = 0 .. runs-1) uses the delay delays[k % len(delays)] (one way, both links) and the turbulence
seed (`aircraft.turb_seed`) seed0 + k (`--design independent`, the default) or seed0 + k // len(delays)
(`--design paired`: one gust history for a whole cycle of delays, for comparing delays), with the
parameter sets `--ssv` (a path, or the name of one of the packaged system's `fmus/landing/*.ssv`;
several apply in turn, e.g. `--ssv fig9.ssv --ssv landing22.ssv`; default `fig9.ssv`: light Dryden
turbulence, MIL-F-8785C)
and TDPA on. The default seeds start at 1001, so that no test's seed (the tests use 1-5 and a few
10-digit ones) is part of the study.

The Wilson interval assumes independent runs. In the paired design they are not: a strong gust near the
platform fails a seed at several delays at the same instant, so its interval is too narrow. Hence the
independent design is the default.

A run is a success when it lands within every touchdown limit (`ugv.landed`), with at most one retry
(`tdpa_a.n_retry`), within 150 s. Its outcome is one of: landed, landed after more than one retry,
touchdown outside the limits (`ugv.td_outcome` 2, with the reason: sink, position or speed),
crashed, no touchdown. The Wilson score interval (95 %, z = 1.96) bounds the success probability:
  (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n).
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # also when loaded by path
import landing_runs  # noqa: E402
from landing_runs import LANDED, LANDING, SYSTEM, wilson  # noqa: E402

DELAYS = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
RECORD = ["ugv.landed", "ugv.crashed", "ugv.touchdown", "ugv.t_td", "ugv.td_outcome", "ugv.dvz_td",
          "ugv.dx_td", "ugv.dy_td", "ugv.dvxy_td", "tdpa_a.n_retry"]


def master():
    return landing_runs.master_or_exit("touchdown_study.py: {} not found (cargo build --release -p landing-master)")


def one(system, ssv, delay, seed, on, sets):
    on_s = "true" if on else "false"
    case = landing_runs.run_case(
        system, master=master(), stop_time="150", stop_when=["ugv.touchdown", "ugv.crashed"], output_file=True,
        ssv=ssv or None, record=RECORD,
        set=[f"link_ag.delay={delay}", f"link_ga.delay={delay}", f"tdpa_a.tdpa_on={on_s}", f"tdpa_g.tdpa_on={on_s}",
             f"aircraft.turb_seed={seed}"] + list(sets))
    if not case.ok:
        return {"delay": delay, "seed": seed, "outcome": "error", "message": case.stderr.strip()[-300:],
                "success": False}
    v = case.data
    retries = int(v["tdpa_a.n_retry"])
    landed = v["ugv.landed"] > 0.5
    outcome = landing_runs.outcome(landed, v["ugv.crashed"] > 0.5, v["ugv.touchdown"] > 0.5)
    if outcome == LANDED and retries > 1:
        outcome = "landed after more than one retry"
    return {"delay": delay, "seed": seed, "outcome": outcome, "success": landed and retries <= 1,
            "retries": retries, "t_td": v["ugv.t_td"], "sink": v["ugv.dvz_td"],
            "dx": v["ugv.dx_td"], "dy": v["ugv.dy_td"], "dvxy": v["ugv.dvxy_td"]}


def seeds(runs, seed0, n_delays, design):
    """Turbulence seed of each run: one seed for every n_delays consecutive runs (paired) or one per run
    (independent)."""
    if design == "paired":
        return [seed0 + k // n_delays for k in range(runs)]
    return [seed0 + k for k in range(runs)]


def resolve_ssv(name):
    """A parameter set given as a path, or by the name of one of the packaged system's sets."""
    for p in (pathlib.Path(name), LANDING / name):
        if p.is_file():
            return str(p)
    raise ValueError(f"parameter set {name}: no such file, nor in {LANDING}")


def study(runs, seed0=1001, ssv=None, delays=DELAYS, on=True, sets=(), jobs=None, system=None,
          design="independent"):
    """`ssv`: one parameter set or a list of them (applied in turn); None: `fig9.ssv`."""
    system = system or SYSTEM
    names = ["fig9.ssv"] if ssv is None else [ssv] if isinstance(ssv, str) else list(ssv)
    ssv = [resolve_ssv(n) for n in names]
    specs = list(zip([delays[k % len(delays)] for k in range(runs)], seeds(runs, seed0, len(delays), design)))
    with cf.ThreadPoolExecutor(jobs or os.cpu_count() or 2) as ex:
        rows = list(ex.map(lambda s: one(system, ssv, s[0], s[1], on, sets), specs))
    k = sum(r["success"] for r in rows)
    lo, hi = wilson(k, len(rows))
    outcomes = {}
    for r in rows:
        outcomes[r["outcome"]] = outcomes.get(r["outcome"], 0) + 1
    return {"runs": len(rows), "successes": k, "rate": k / max(1, len(rows)), "wilson95": [lo, hi],
            "outcomes": outcomes, "seed0": seed0, "design": design,
            "ssv": " + ".join(pathlib.Path(p).name for p in ssv), "tdpa_on": on,
            "sets": list(sets), "rows": rows}


def histogram(sinks, width=0.05, top=1.2):
    bins = [0] * int(round(top / width))
    for s in sinks:
        bins[min(len(bins) - 1, max(0, int(s / width)))] += 1
    return [(i * width, (i + 1) * width, n) for i, n in enumerate(bins)]


def markdown(res):
    sinks = [r["sink"] for r in res["rows"] if "sink" in r and r["outcome"] != "no touchdown"]
    lo, hi = res["wilson95"]
    lines = [
        "# Touchdown study",
        "",
        f"Generated by `scripts/touchdown_study.py` ({res['runs']} runs: delays 0.1-0.9 s one way in turn, "
        f"turbulence seeds from {res['seed0']}, {'one per run' if res['design'] == 'independent' else 'one per cycle of delays'}, "
        f"parameter set `{res['ssv']}`, TDPA "
        f"{'on' if res['tdpa_on'] else 'off'}{', ' + ' '.join(res['sets']) if res['sets'] else ''}).",
        "",
        "A success lands within every touchdown limit with at most one retry within 150 s.",
        "",
        f"- successes: {res['successes']} of {res['runs']} = {res['rate']:.3f}",
        f"- Wilson 95 % interval: [{lo:.3f}, {hi:.3f}]",
        "",
        "| outcome | runs |",
        "|---|---|",
    ]
    lines += [f"| {k} | {v} |" for k, v in sorted(res["outcomes"].items())]
    lines += ["", "Touchdown sink rate (relative, m/s; limit 0.5, crash above 1.0):", "",
              "| sink | runs |", "|---|---|"]
    for a, b, n in histogram(sinks):
        if n:
            lines.append(f"| {a:.2f}-{b:.2f} | {n} {'#' * n} |")
    if sinks:
        s = sorted(sinks)
        lines += ["", f"median {s[len(s) // 2]:.3f} m/s, 90th percentile {s[int(0.9 * (len(s) - 1))]:.3f} m/s, "
                      f"largest {s[-1]:.3f} m/s, above 0.5 m/s: {sum(x > 0.5 for x in s)} of {len(s)}"]
    return "\n".join(lines) + "\n"


def png(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sinks = [r["sink"] for r in res["rows"] if "sink" in r and r["outcome"] != "no touchdown"]
    fig, ax = plt.subplots(figsize=(6, 3.2))
    ax.hist(sinks, bins=[i * 0.05 for i in range(25)], color="tab:blue", edgecolor="white")
    ax.axvline(0.5, color="tab:red", ls="--", label="limit 0.5 m/s")
    ax.set_xlabel("touchdown sink rate (m/s)")
    ax.set_ylabel("runs")
    lo, hi = res["wilson95"]
    ax.set_title(f"{res['runs']} runs, success {res['rate']:.3f} (Wilson 95 %: {lo:.3f}-{hi:.3f})", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--runs", type=int, default=207)
    ap.add_argument("--seed0", type=int, default=1001)
    ap.add_argument("--ssv", action="append", default=None,
                    help="parameter set: a path or the name of a packaged one; repeat to apply several in turn "
                         "(default: fig9.ssv)")
    ap.add_argument("--delays", default=",".join(str(d) for d in DELAYS))
    ap.add_argument("--tdpa", choices=["on", "off"], default="on")
    ap.add_argument("--design", choices=["independent", "paired"], default="independent",
                    help="paired: one seed drives a whole cycle of delays; independent: every run its own seed")
    ap.add_argument("--set", action="append", default=[], dest="sets", metavar="INST.VAR=VALUE")
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--system", default=None)
    ap.add_argument("--markdown", default=None)
    ap.add_argument("--png", default=None)
    ap.add_argument("--json", default=None)
    a = ap.parse_args(argv)
    if a.runs < 1:
        ap.error("--runs must be at least 1")
    delays = [float(x) for x in a.delays.split(",") if x]
    try:
        for n in a.ssv or []:
            resolve_ssv(n)
    except ValueError as e:
        ap.error(str(e))
    res = study(a.runs, a.seed0, a.ssv, delays, a.tdpa == "on", a.sets, a.jobs, a.system, a.design)
    text = markdown(res)
    print(text)
    if a.markdown:
        pathlib.Path(a.markdown).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(a.markdown).write_text(text)
    if a.png:
        png(res, a.png)
    if a.json:
        pathlib.Path(a.json).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(a.json).write_text(json.dumps(res, indent=1))
    errors = [r for r in res["rows"] if r["outcome"] == "error"]
    if errors:
        print(f"{len(errors)} runs failed, first: {errors[0]['message']}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
