"""No-TDPA delay margin of the full six-FMU landing system, per axis.

Usage:
  .venv/bin/python scripts/delay_margin.py [--axis x|y|both] [--delays 0.05:1.5:0.05] \\
      [--set tdpa_a.kd_y=0.7 --set tdpa_g.kd_y=0.7] [--jobs N] [--json out/margin.json]

Definition. Every run is one `landing-master` process on `fmus/Landing.ssp` (Gauss-Seidel in the
SSD's stepping order, step from the SSD) with
  - the aircraft holding constant height above the platform, no landing logic
    (`tdpa_a.landing_enabled=false`), the PO/PC off on both sides (`tdpa_a.tdpa_on=false`,
    `tdpa_g.tdpa_on=false`), still air (`aircraft.turbulence` and the gust at their defaults: none);
  - the vehicles aligned (`aircraft.y0=0`, `aircraft.h0=6.75`, i.e. 5 m above the 1.75 m platform,
    `ugv.x0=0`), then an initial offset of 0.1 m in ONE axis: x axis `ugv.x0=0.1`, y axis
    `aircraft.y0=-0.1` (relative position = ugv minus aircraft, so both are +0.1 m);
  - a constant one-way delay T on both links (`link_ag.delay=T`, `link_ga.delay=T`);
  - 120 s, recording ugv.x, ugv.y, aircraft.x, aircraft.y; x_rel = ugv.x - aircraft.x,
    y_rel = ugv.y - aircraft.y.
The run at delay T is stable when the peak |offset in the excited axis| over [60, 120] s is below
0.05 m (the peak of the other axis is reported too). The axis's margin is the largest grid delay T
such that every grid delay up to and including T is stable; the first unstable grid delay and the
late peak amplitude there are reported with it (a limit cycle bounded by the controllers' and
vehicles' saturations shows as a bounded amplitude, a growing oscillation as a large one). The
system margin is the smaller of the two axes' margins. When every grid delay is stable the margin is
reported as at least the last grid delay; when the first one is unstable there is no margin.

The criterion sees 120 s only: a slowly growing oscillation that has not yet reached 0.05 m counts as
stable. As a diagnostic (it does not change the margin) each run also reports the growth of the
excited axis, the peak over [100, 120] s divided by the peak over [80, 100] s (< 1 decaying, about 1
for a saturated limit cycle, > 1 growing); a stable run with growth above 1.05 (and a peak above
the numerical floor of 1e-6 m) is marked "yes (growing)" and listed as stable_but_growing.

Reference: A. Muskardin et al., "Energy-Based Cooperative Control for Landing Fixed-Wing UAVs on
Mobile Platforms under Communication Delays": without the TDPA the cooperative system becomes
unstable between 0.8 and 0.9 s one-way delay.

`--set INST.VAR=VALUE` (repeatable) is applied to every run after the definition's values (so it can
change the gains or the conditions), except the variables the scan owns (the link delays and the
offset variables ugv.x0 / aircraft.y0), which it refuses. A master failure (exit status != 0)
stops the tool with the command line and the master's error; the exit status is then 1.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # also when loaded by path
import landing_runs  # noqa: E402
from landing_runs import ROOT, SYSTEM, master_path, stepping_order  # noqa: E402

STOP_TIME = 120.0  # s
WINDOW = (60.0, 120.0)  # s, where the late peak is taken
THRESHOLD = 0.05  # m, stable when the late peak of the excited axis is below it
TREND = ((80.0, 100.0), (100.0, 120.0))  # s, growth = peak over the last / peak over the one before
GROWING = 1.05  # a stable run whose growth exceeds it is flagged (stable only within the 120 s)
FLOOR = 1e-6  # m, peaks below it are at the numerical floor: no growth flag
OFFSET = 0.1  # m, initial relative offset in the excited axis
DEFAULT_DELAYS = "0.05:1.5:0.05"
RECORD = ["ugv.x", "ugv.y", "aircraft.x", "aircraft.y"]
BASE = [  # the definition's conditions, applied before the user's --set
    "tdpa_a.landing_enabled=false",
    "tdpa_a.tdpa_on=false",
    "tdpa_g.tdpa_on=false",
    "aircraft.y0=0",
    "aircraft.h0=6.75",
    "ugv.x0=0",
]
EXCITE = {"x": "ugv.x0=%r" % OFFSET, "y": "aircraft.y0=%r" % -OFFSET}
OWNED = {"link_ag.delay", "link_ga.delay", "ugv.x0", "aircraft.y0"}


class MasterError(RuntimeError):
    """A landing-master run failed."""


def parse_delays(spec):
    """`start:stop:step` (stop included) or a comma list `a,b,c`; values in s, rounded to 1e-9."""
    if spec.count(":") == 2 and "," not in spec:
        a, b, h = (float(x) for x in spec.split(":"))
        if not (h > 0 and b >= a):
            raise ValueError(f"--delays start:stop:step needs step > 0 and stop >= start: {spec}")
        n = int(math.floor((b - a) / h + 1e-9)) + 1
        values = [round(a + k * h, 9) for k in range(n)]
    else:
        try:
            values = [round(float(v), 9) for v in spec.split(",") if v.strip()]
        except ValueError:
            raise ValueError(f"--delays expects start:stop:step or a,b,c: {spec!r}") from None
    if not values:
        raise ValueError(f"--delays: no delay in {spec!r}")
    if any(not math.isfinite(v) or v < 0 for v in values):
        raise ValueError(f"--delays: delays must be finite and >= 0: {spec!r}")
    return sorted(set(values))


def check_sets(sets):
    for s in sets:
        name, sep, value = s.partition("=")
        if not sep or "." not in name or not value:
            raise ValueError(f"--set expects INST.VAR=VALUE, got {s!r}")
        if name.strip() in OWNED:
            raise ValueError(f"--set {name}: set by the scan itself (the delays and the initial offset)")


def run_sets(axis, delay, sets):
    """The --set values of one run: the definition's, the user's, the offset and the delays."""
    excite = EXCITE[axis]
    base = [b for b in BASE if b.partition("=")[0] != excite.partition("=")[0]]  # the offset replaces it
    return base + list(sets) + [excite, f"link_ag.delay={delay!r}", f"link_ga.delay={delay!r}"]


def _finite_or_none(v):
    return v if math.isfinite(v) else None


def late_peaks(csv_path):
    """Peak |x_rel| and |y_rel| over the window (inf when a value in it is not finite), and the same
    peaks over the two trend intervals."""
    spans = {"window": WINDOW, **dict(zip(("before", "last"), TREND))}
    peak = {k: {"x": 0.0, "y": 0.0} for k in spans}
    rows = 0
    with open(csv_path, newline="") as f:
        r = csv.DictReader(f)
        missing = [c for c in ["time"] + RECORD if c not in (r.fieldnames or [])]
        if missing:
            raise MasterError(f"{csv_path}: columns {missing} missing")
        for row in r:
            t = float(row["time"])
            inside = [k for k, (a, b) in spans.items() if a - 1e-9 <= t <= b + 1e-9]
            if not inside:
                continue
            rows += "window" in inside
            for ax in ("x", "y"):
                d = abs(float(row[f"ugv.{ax}"]) - float(row[f"aircraft.{ax}"]))
                for k in inside:
                    peak[k][ax] = max(peak[k][ax], d) if math.isfinite(d) else math.inf
    if rows == 0:
        raise MasterError(f"{csv_path}: no row in the window [{WINDOW[0]}, {WINDOW[1]}] s")
    return peak


def growth_of(before, last):
    """Envelope ratio of the last trend interval to the one before (> 1: still growing)."""
    if not (math.isfinite(before) and math.isfinite(last)) or before <= 0:
        return None
    return last / before


def run_one(axis, delay, sets, opts):
    """One run; returns its record, raises MasterError when the master fails."""
    case = landing_runs.run_case(opts["system"], read=late_peaks, cwd=opts["root"], tmp_prefix="delay-margin-",
                                 master=opts["master"], stop_time=repr(STOP_TIME), set=run_sets(axis, delay, sets),
                                 output_file=True, record=RECORD)
    if not case.ok:
        err = "\n  ".join(case.stderr.strip().splitlines()[-5:]) or "(no message)"
        raise MasterError(f"landing-master failed (exit {case.returncode}) for axis {axis}, delay {delay} s:\n"
                          f"  {err}\n  command: {' '.join(case.args)}")
    peak = case.data
    w = peak["window"]
    return {"delay": delay, "peak_x": w["x"], "peak_y": w["y"], "stable": w[axis] < THRESHOLD,
            "growth": growth_of(peak["before"][axis], peak["last"][axis]), "wall_s": round(case.wall, 3)}


def margin_of(runs):
    """(margin, first unstable run) of the runs sorted by delay; margin None if the first is unstable."""
    margin, first = None, None
    for r in runs:
        if not r["stable"]:
            first = r
            break
        margin = r["delay"]
    return margin, first


def scan(axes, delays, sets=(), jobs=None, system=SYSTEM):
    """Run every (axis, delay); returns the result record (see the JSON of `main`)."""
    check_sets(sets)
    system = pathlib.Path(system)
    if why := landing_runs.missing(system):
        raise MasterError(why)
    opts = {"master": str(master_path().resolve()), "system": str(system.resolve()), "root": str(ROOT)}
    jobs = jobs or os.cpu_count() or 1
    t0 = time.perf_counter()
    results = {ax: [] for ax in axes}
    with cf.ThreadPoolExecutor(max_workers=jobs) as pool:  # each thread waits on one master process
        futures = {pool.submit(run_one, ax, d, list(sets), opts): ax for ax in axes for d in delays}
        try:
            for fut in cf.as_completed(futures):
                results[futures[fut]].append(fut.result())
        except BaseException:
            for f in futures:
                f.cancel()
            raise
    wall = time.perf_counter() - t0
    out = {
        "definition": {
            "system": str(system), "order": stepping_order(system), "stop_time": STOP_TIME, "window": list(WINDOW),
            "threshold": THRESHOLD, "offset": OFFSET, "base_sets": BASE, "trend": [list(t) for t in TREND],
            "growing": GROWING,
            "excitation": {ax: EXCITE[ax] for ax in axes}, "delays_on": ["link_ag.delay", "link_ga.delay"],
        },
        "sets": list(sets),
        "delays": list(delays),
        "axes": {},
        "wall_s": round(wall, 2),
        "runs": len(axes) * len(delays),
    }
    for ax in axes:
        runs = sorted(results[ax], key=lambda r: r["delay"])
        margin, first = margin_of(runs)
        out["axes"][ax] = {
            "margin": margin,
            "all_stable": first is None,
            "first_unstable": first["delay"] if first else None,
            "amplitude_at_first_unstable": _finite_or_none(first[f"peak_{ax}"]) if first else None,
            "stable_but_growing": [r["delay"] for r in runs if growing(r, ax)],
            "runs": [{**r, "peak_x": _finite_or_none(r["peak_x"]), "peak_y": _finite_or_none(r["peak_y"])}
                     for r in runs],
        }
    margins = [out["axes"][ax]["margin"] for ax in axes]
    out["system_margin"] = None if None in margins else min(margins)
    out["system_margin_is_lower_bound"] = all(out["axes"][ax]["all_stable"] for ax in axes)
    return out


def growing(run, ax):
    """A run stable by the definition whose excited-axis envelope still grows at the end."""
    return (run["stable"] and run["growth"] is not None and run["growth"] > GROWING
            and run[f"peak_{ax}"] is not None and run[f"peak_{ax}"] > FLOOR)


def fmt_peak(v):
    return "non-finite" if v is None else f"{v:.4g}"


def margin_text(ax, r, delays):
    if r["margin"] is None:
        m = f"none (unstable at the first grid delay {delays[0]:g} s)"
    elif r["all_stable"]:
        m = f">= {r['margin']:g} s (stable on the whole grid)"
    else:
        m = f"{r['margin']:g} s"
    if r["first_unstable"] is not None:
        m += f", first unstable {r['first_unstable']:g} s (late peak {fmt_peak(r['amplitude_at_first_unstable'])} m)"
    if r["stable_but_growing"]:
        m += f" [stable but still growing at {', '.join(f'{d:g}' for d in r['stable_but_growing'])} s]"
    return f"{ax} margin {m}"


def report(res, file=None):
    file = file or sys.stdout
    for ax, r in res["axes"].items():
        print(f"\n### {ax} axis (initial offset {OFFSET} m in {ax}; stable: late peak |{ax}_rel| < {THRESHOLD} m)\n",
              file=file)
        print(f"| delay (s) | peak x (m) | peak y (m) | stable | growth {ax} |", file=file)
        print("|---|---|---|---|---|", file=file)
        for run in r["runs"]:
            stable = ("yes (growing)" if growing(run, ax) else "yes") if run["stable"] else "no"
            g = "" if run["growth"] is None else f"{run['growth']:.3g}"
            print(f"| {run['delay']:g} | {fmt_peak(run['peak_x'])} | {fmt_peak(run['peak_y'])} | {stable} | {g} |",
                  file=file)
    parts = [margin_text(ax, r, res["delays"]) for ax, r in res["axes"].items()]
    sm = res["system_margin"]
    if len(res["axes"]) == 2:
        smt = "none" if sm is None else (f">= {sm:g} s" if res["system_margin_is_lower_bound"] else f"{sm:g} s")
        parts.append(f"system margin {smt}")
    sets = " ".join(res["sets"]) or "(model defaults)"
    print(f"\nsummary [{sets}]: " + "; ".join(parts) + f"; {res['runs']} runs in {res['wall_s']:.1f} s", file=file)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--set", action="append", default=[], dest="sets", metavar="INST.VAR=VALUE",
                    help="start value for every run, repeatable (e.g. tdpa_a.kd_y=0.7)")
    ap.add_argument("--axis", choices=["x", "y", "both"], default="both")
    ap.add_argument("--delays", default=DEFAULT_DELAYS, metavar="START:STOP:STEP",
                    help=f"one-way delays in s, stop included, or a list a,b,c (default {DEFAULT_DELAYS})")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel master processes (default: cores)")
    ap.add_argument("--json", type=pathlib.Path, metavar="FILE", help="write the results as JSON")
    ap.add_argument("--system", type=pathlib.Path, default=SYSTEM, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.jobs < 1:
        ap.error("--jobs must be >= 1")
    try:
        delays = parse_delays(a.delays)
        check_sets(a.sets)
    except ValueError as e:
        ap.error(str(e))
    axes = ["x", "y"] if a.axis == "both" else [a.axis]
    try:
        res = scan(axes, delays, a.sets, a.jobs, a.system)
    except MasterError as e:
        print(f"delay_margin: {e}", file=sys.stderr)
        return 1
    report(res)
    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps(res, indent=1) + "\n")
        print(f"results in {a.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
