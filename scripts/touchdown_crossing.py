"""Touchdown crossing analysis: why touchdown sinks in turbulence are what they are, from the climb rate
near the platform (README, "Touchdown").

Usage:
  .venv/bin/python scripts/touchdown_crossing.py [--runs 207] [--seed0 1001] [--band 0.1] [--limit 0.5]
      [--set INST.VAR=VALUE ...] [--jobs N] [--json out/crossing.json]
  .venv/bin/python scripts/touchdown_crossing.py --hold [--seeds 12,...,19] [--hold-time 60] [--set ...]

Study mode runs the touchdown study's runs (`scripts/touchdown_study.py`: light turbulence `fig9.ssv`, TDPA
on, delays 0.1-0.9 s in turn, seed seed0 + k) and records the aircraft's height and climb rate. It
collects the sink rate -h_dot of every step in TOUCHDOWN (`tdpa_a.phase` 7) with the aircraft between 0
and `--band` m above the platform. Contact happens when the height crosses the surface, so the sink at
contact follows Rice's level-crossing density (S. O. Rice, "Mathematical analysis of random noise",
Bell System Technical Journal 23-24, 1944-45): p_td(v) is proportional to v p(v | h = 0), v > 0. The
script weights the collected samples by their sink and reports the predicted fraction of touchdowns
above `--limit` and the predicted median, next to the runs' own touchdown sinks (`ugv.dvz_td`).
`gaussian_fraction(mu, sigma, limit)` gives the same fraction for a Gaussian climb rate, the bound a
flare has to reach.

Hold mode measures the flare's gust rejection alone: HOLD at `tdpa_a.h_hold` = 0.35 m with the commit
switched off (`commit_x` = `commit_v` = 1e-6, `t_hold_max` = hold time), 0.3 s delay, light turbulence; it
reports the standard deviation of the climb rate over the hold (after its first second), pooled over
the seeds that held at least 4 s more (the first hold of each run; a run whose aircraft touches the
platform before does not count). `--set` changes both modes (for example `aircraft.FL_PTCH_DAMP=5`,
`aircraft.servo_tc=0.02`).
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import pathlib
import statistics
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # also when loaded by path
import landing_runs  # noqa: E402
from landing_runs import LANDING, SYSTEM  # noqa: E402
from touchdown_study import DELAYS, seeds  # noqa: E402  (the study's runs, one definition)

TOUCHDOWN, HOLD = 7, 6
RECORD = ["aircraft.h", "aircraft.h_dot", "tdpa_a.phase", "ugv.touchdown", "ugv.dvz_td", "ugv.h_platform"]
SETTLE = 1.0  # s at the start of a hold left out: the end of the flare
MIN_HOLD = 4.0  # s of hold after SETTLE for a seed to count as held


def crossing_fraction(sinks, limit):
    """Rice's level-crossing weighting of climb-rate samples taken at the level: the fraction of
    crossings faster than `limit` (only downward samples, v > 0, cross)."""
    down = [v for v in sinks if v > 0]
    total = sum(down)
    return sum(v for v in down if v > limit) / total if total > 0 else float("nan")


def crossing_median(sinks):
    """The median of the crossing density (the sink weighted by itself)."""
    down = sorted(v for v in sinks if v > 0)
    half, acc = sum(down) / 2, 0.0
    for v in down:
        acc += v
        if acc >= half:
            return v
    return float("nan")


def gaussian_fraction(mu, sigma, limit, n=20000, top=None):
    """The crossing fraction above `limit` for a Gaussian sink rate N(mu, sigma^2) at the level."""
    top = top or (abs(mu) + 10 * sigma)
    dv = top / n
    w = [(i * dv) * math.exp(-0.5 * ((i * dv - mu) / sigma) ** 2) for i in range(1, n + 1)]
    total = sum(w)
    return sum(x for i, x in enumerate(w, 1) if i * dv > limit) / total


def master():
    return landing_runs.master_or_exit("touchdown_crossing.py: {} not found (cargo build --release -p landing-master)")


def run(system, delay, seed, sets, stop_time=150.0):
    """One run's recorded columns (None if the master failed)."""
    case = landing_runs.run_case(
        system, master=master(), read=landing_runs.columns, tmp_prefix="crossing-", stop_time=str(stop_time),
        stop_when=["ugv.touchdown", "ugv.crashed"], output_file=True, ssv=str(LANDING / "fig9.ssv"),
        record=RECORD,
        set=[f"link_ag.delay={delay}", f"link_ga.delay={delay}", f"aircraft.turb_seed={seed}"] + list(sets))
    return case.data if case.ok else None


def near_surface(cols, band):
    """Sink samples in TOUCHDOWN between 0 and `band` above the platform (the ground vehicle's
    `h_platform`)."""
    return [-hd for h, hd, ph, hp in zip(cols["aircraft.h"], cols["aircraft.h_dot"], cols["tdpa_a.phase"],
                                         cols["ugv.h_platform"])
            if int(ph) == TOUCHDOWN and 0.0 < h - hp <= band]


def study(runs, seed0=1001, band=0.1, limit=0.5, sets=(), jobs=None, system=None):
    system = system or SYSTEM
    specs = list(zip([DELAYS[k % len(DELAYS)] for k in range(runs)],
                     seeds(runs, seed0, len(DELAYS), "independent")))
    with cf.ThreadPoolExecutor(jobs or os.cpu_count() or 2) as ex:
        results = list(ex.map(lambda s: run(system, s[0], s[1], sets), specs))
    failed = sum(r is None for r in results)
    samples, touchdowns = [], []
    for cols in results:
        if cols is None:
            continue
        samples += near_surface(cols, band)
        if cols["ugv.touchdown"][-1] > 0.5:
            touchdowns.append(abs(cols["ugv.dvz_td"][-1]))
    out = {"runs": runs, "failed": failed, "seed0": seed0, "band": band, "limit": limit, "sets": list(sets),
           "samples": len(samples), "touchdowns": len(touchdowns)}
    if samples:
        out.update(mean_sink=statistics.fmean(samples), sd=statistics.pstdev(samples),
                   predicted_above=crossing_fraction(samples, limit), predicted_median=crossing_median(samples))
    if touchdowns:
        out.update(observed_above=sum(s > limit for s in touchdowns) / len(touchdowns),
                   observed_median=statistics.median(touchdowns))
    return out


def hold(seeds, hold_time=60.0, sets=(), jobs=None, system=None):
    """The climb rate's standard deviation in HOLD at 0.35 m, pooled over the seeds."""
    system = system or SYSTEM
    hold_sets = ["tdpa_a.h_hold=0.35", "tdpa_a.commit_x=0.000001", "tdpa_a.commit_v=0.000001",
                 f"tdpa_a.t_hold_max={hold_time}"] + list(sets)

    def one(seed):
        cols = run(system, 0.3, seed, hold_sets, stop_time=100.0 + hold_time)
        if cols is None:
            return None
        # The first hold only (the hold timeout ends it with a go-around), after SETTLE s.
        hd, t_start = [], None
        for t, v, ph in zip(cols["time"], cols["aircraft.h_dot"], cols["tdpa_a.phase"]):
            if int(ph) == HOLD:
                t_start = t if t_start is None else t_start
                if t - t_start >= SETTLE:
                    hd.append((t, v))
            elif t_start is not None:
                break
        return hd

    with cf.ThreadPoolExecutor(jobs or os.cpu_count() or 2) as ex:
        per_seed = list(ex.map(one, seeds))
    failed = sum(h is None for h in per_seed)
    held = [h for h in per_seed if h and h[-1][0] - h[0][0] >= MIN_HOLD]
    pooled = [v for h in held for _, v in h]
    return {"seeds": list(seeds), "held": len(held), "failed": failed, "hold_time": hold_time, "sets": list(sets),
            "samples": len(pooled), "sd": statistics.pstdev(pooled) if pooled else float("nan")}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--runs", type=int, default=207)
    ap.add_argument("--seed0", type=int, default=1001)
    ap.add_argument("--band", type=float, default=0.1)
    ap.add_argument("--limit", type=float, default=0.5)
    ap.add_argument("--hold", action="store_true")
    ap.add_argument("--seeds", default="12,13,14,15,16,17,18,19")
    ap.add_argument("--hold-time", type=float, default=60.0)
    ap.add_argument("--set", action="append", default=[], dest="sets", metavar="INST.VAR=VALUE")
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--system", default=None)
    ap.add_argument("--json", default=None)
    a = ap.parse_args(argv)
    if a.runs < 1 or a.band <= 0 or a.limit <= 0 or a.hold_time <= SETTLE + MIN_HOLD:
        ap.error(f"--runs must be >= 1, --band and --limit > 0, --hold-time > {SETTLE + MIN_HOLD:g} s")
    if a.hold:
        res = hold([int(s) for s in a.seeds.split(",") if s], a.hold_time, a.sets, a.jobs, a.system)
        print(f"hold at 0.35 m, {res['held']} of {len(res['seeds'])} seeds held: climb-rate sd {res['sd']:.4f} m/s "
              f"({res['samples']} samples)")
    else:
        res = study(a.runs, a.seed0, a.band, a.limit, a.sets, a.jobs, a.system)
        if "mean_sink" in res:
            print(f"TOUCHDOWN within {a.band} m: {res['samples']} samples, mean sink {res['mean_sink']:.3f} m/s, "
                  f"sd {res['sd']:.3f} m/s; crossing density: {100 * res['predicted_above']:.1f} % above "
                  f"{a.limit} m/s, median {res['predicted_median']:.3f} m/s")
        if "observed_above" in res:
            print(f"runs: {res['touchdowns']} touchdowns, {100 * res['observed_above']:.1f} % above {a.limit} m/s, "
                  f"median {res['observed_median']:.3f} m/s")
    if a.json:
        pathlib.Path(a.json).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(a.json).write_text(json.dumps(res, indent=1))
    if res.get("failed"):
        print(f"{res['failed']} runs failed", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
