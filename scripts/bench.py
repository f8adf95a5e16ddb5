"""Benchmarks of the landing, measured side by side in one run and printed as ratios.

Usage:
  .venv/bin/python scripts/bench.py [--quick] [--reps N] [--stop-time T] [--out out/bench.json]
                                    [--no-baseline]

Every section runs the default landing (fmus/Landing.ssp, h = 0.01 s) with the same stop time for
every tool (60 s; --quick: 10 s), takes the best of N repetitions (the least disturbed one: the
machine's other load only ever adds time) and states its method in the printed table and in the
JSON (out/bench.json: per section its measurements, its ratios and its targets; "ratios" at the top
collects every ratio):

1. master vs floor: the floor is the time inside the FMI calls of the steps (fmi2DoStep of every
   instance and the fmi2Get/Set of the connections), measured in the same process by the master's
   --profile; the ratio is the stepping loop's wall time of an unprofiled run (the summary's
   wall_time_s) over the floor of a profiled run; 3N runs of each kind, alternating, pinned to one
   core (taskset -c 1). Also: the floor less the clock reads' own time, the paired median, the
   floor with the observers' reads, and the ratio within one profiled run.
2. libcosim (libcosimpy, the same .ssp, from_ssp_file with the SSD's osp:FixedStepAlgorithm
   baseStepSize 0.01) with one worker thread (a copy of the SSP whose annotation says
   numWorkerThreads="1") and with its default worker count (also pinned to one core), per step
   after the first step (which holds libcosim's initialization); no observer; the child's thread
   count is sampled. Ratio libcosim / our master (unpinned, like them).
3. FMPy simulate_ssp on the same .ssp (scripts/fmpy_landing.py's parameter set): a shorter stop
   time (10 s; --quick 1 s), so the real-time factors are compared; FMPy's stepping time is its
   run minus a run of one step (setup: unzip, load, instantiate).
4. sweep throughput: scripts/sweep.py --grid delay=... --seeds N --jobs 1 and --jobs 2 (its CLI
   only), runs per second of the whole sweep command.
5. peak memory: the max RSS of one landing's master process (os.wait4) and the RSS of the sweep's
   driver process (the worker: its threads wait on the master processes) sampled from /proc when
   the sweep's CSV holds 100 rows and at its last row (1000 runs; --quick: 20 and 120).
6. FMUs vs the baseline commit (1737316): its FMUs and master built in a git worktree under
   target/bench-baseline (cached: a second run does not rebuild; --quick skips the section when no
   cached build exists), then per-step cost of each FMU alone in one harness (this tree's master,
   `landing-master X.fmu --stop-time T --step-size 0.01`, wall_time_s / steps, nothing subtracted)
   for the old and the new .fmu, and the landing's real-time factor on one core (old master + old
   SSP vs this master + this SSP).

Numbers measured on a loaded machine are noisy; the table says what the machine was doing.
"""
import argparse
import json
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
MASTER = ROOT / "target" / "release" / "landing-master"
SSP = ROOT / "fmus" / "Landing.ssp"
PYTHON = sys.executable
STEP = 0.01
CORE = "1"  # the core of the pinned runs (taskset -c)
BASELINE_COMMIT = "1737316"
BASELINE_DIR = ROOT / "target" / "bench-baseline"
FMUS = ["Aircraft", "Channel", "Tdpa", "Ugv"]

# Targets: (ratio key, bound, "<=" or ">=").
TARGETS = {
    "master_over_floor": (1.10, "<="),
    "master_over_floor_clock_corrected": (1.10, "<="),
    "sweep_speedup_2_over_1": (1.8, ">="),
    "sweep_rss_end_over_100": (1.10, "<="),
    "sweep_rss_late_over_100": (1.10, "<="),
    "aircraft_speedup": (3.0, ">="),
    "landing_rtf_speedup": (2.5, ">="),
}


def pinned(args, pin):
    return (["taskset", "-c", CORE] if pin else []) + [str(a) for a in args]


def run_child(args, pin=False, cwd=ROOT, env=None, cpu=None):
    """Run a command to its end; returns (returncode, stdout, stderr, max RSS of the child in MB).
    `cpu`, a list, receives the CPU time (user + system, s) of the child and its reaped children."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        p = subprocess.Popen(pinned(args, pin), cwd=cwd, stdout=out, stderr=err, env=env)
        _, status, usage = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
        if cpu is not None:
            cpu.append(usage.ru_utime + usage.ru_stime)
        out.seek(0)
        err.seek(0)
        # ru_maxrss is in kB on Linux. Through taskset the child is exec'd in place (same pid).
        return p.returncode, out.read().decode(), err.read().decode(), usage.ru_maxrss / 1024.0


def master_run(system, stop, *extra, master=MASTER, pin=False):
    """One master run; returns its summary JSON (with "max_rss_mb")."""
    with tempfile.TemporaryDirectory(prefix="bench-") as d:
        js = pathlib.Path(d) / "summary.json"
        # No --no-progress: the baseline's master does not know it, and stderr is not a terminal.
        args = [master, system, "--stop-time", stop, "--step-size", STEP, "--summary-json", js, *extra]
        rc, _, err, rss = run_child(args, pin=pin)
        if rc != 0:
            raise RuntimeError(f"{' '.join(map(str, args))} failed ({rc}): {err.strip()[-500:]}")
        s = json.loads(js.read_text())
    s["max_rss_mb"] = rss
    return s


def best(n, fn, key):
    """The run with the smallest `key` of n runs of fn()."""
    runs = [fn() for _ in range(n)]
    return min(runs, key=key), runs


# ---- 1. master vs floor ------------------------------------------------------------------------

def bench_floor(a, ours):
    # The two kinds of run alternate, so that both see the same phases of the machine's other
    # load, and there are three times as many as elsewhere: a run is short, and a preemption
    # inside an FMI call lengthens the floor as much as one outside lengthens the master's time.
    plain_runs, prof_runs = [], []
    for _ in range(3 * a.reps):
        plain_runs.append(master_run(SSP, a.stop_time, pin=True))
        prof_runs.append(master_run(SSP, a.stop_time, "--profile", pin=True))
    plain = min(plain_runs, key=lambda s: s["wall_time_s"])
    prof = min(prof_runs, key=lambda s: s["fmi_profile"]["floor_s"])
    # Each unprofiled run over the floor of the profiled run next to it: less sensitive than the
    # two bests to a phase of the other load that one kind of run happened to miss.
    paired = sorted(u["wall_time_s"] / v["fmi_profile"]["floor_s"] for u, v in zip(plain_runs, prof_runs))
    p = prof["fmi_profile"]
    floor = p["floor_s"]
    # Each timed call also measures one empty interval (two clock reads); without it the floor
    # is this much smaller, and the ratio that much larger.
    floor_corrected = floor - p["floor_calls"] * p["clock_overhead_per_call_s"]
    shares = {f"do_step {k}": v / floor for k, v in p["do_step_s"].items()}
    shares["get (connections)"] = p["get_total_s"] / floor
    shares["set (connections)"] = p["set_total_s"] / floor
    return {
        "method": f"best of {3 * a.reps} each, alternating, taskset -c {CORE}; master = wall_time_s of an unprofiled run, "
                  "floor = fmi_profile.floor_s (doStep + connection get/set) of a --profile run",
        "stop_time_s": a.stop_time,
        "steps": plain["steps"],
        "master_wall_s": plain["wall_time_s"],
        "master_wall_runs_s": [s["wall_time_s"] for s in plain_runs],
        "profiled_wall_s": prof["wall_time_s"],
        "floor_s": floor,
        "floor_clock_corrected_s": floor_corrected,
        "clock_overhead_per_call_s": p["clock_overhead_per_call_s"],
        "floor_calls": p["floor_calls"],
        "observer_get_s": p["observer_get_total_s"],
        "per_step_master_us": 1e6 * plain["wall_time_s"] / plain["steps"],
        "per_step_floor_us": 1e6 * floor / prof["steps"],
        "floor_shares": shares,
        "max_rss_mb": plain["max_rss_mb"],
        # Pinned over unpinned time per step: well above 1 when something else runs on that core.
        "pinned_over_unpinned": (plain["wall_time_s"] / plain["steps"]) / (ours["wall_time_s"] / ours["steps"]),
        "ratios": {
            "master_over_floor": plain["wall_time_s"] / floor,
            "master_over_floor_clock_corrected": plain["wall_time_s"] / floor_corrected,
            "master_over_floor_with_observer_reads": plain["wall_time_s"] / (floor + p["observer_get_total_s"]),
            "profiled_run_wall_over_its_floor": prof["wall_time_s"] / floor,
            "master_over_floor_paired_median": paired[len(paired) // 2],
        },
    }


# ---- 2. libcosim --------------------------------------------------------------------------------

LIBCOSIM_CHILD = r"""
import json, sys, time
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
log_output_level(CosimLogLevel.ERROR)
ssp, stop = sys.argv[1], float(sys.argv[2])
ex = CosimExecution.from_ssp_file(ssp)  # the SSD's osp:FixedStepAlgorithm (baseStepSize, numWorkerThreads)
assert ex.step(1)                       # the first step holds libcosim's initialization
t0 = time.perf_counter()
assert ex.simulate_until(target_time=int(round(stop * 1e9)))
wall = time.perf_counter() - t0
st = ex.status()
print(json.dumps({"wall_s": wall, "end_ns": st.current_time}))
"""


def one_worker_ssp(d):
    """A copy of the .ssp whose osp:FixedStepAlgorithm asks for one worker thread."""
    out = pathlib.Path(d) / "Landing-1worker.ssp"
    with zipfile.ZipFile(SSP) as zin, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "SystemStructure.ssd":
                text, n = re.subn(r'<osp:FixedStepAlgorithm baseStepSize="([^"]*)"\s*/>',
                                  r'<osp:FixedStepAlgorithm baseStepSize="\1" numWorkerThreads="1"/>',
                                  data.decode())
                if n != 1:
                    raise RuntimeError("the SSD has no osp:FixedStepAlgorithm annotation to change")
                data = text.encode()
            zout.writestr(item, data)
    return out


def libcosim_run(ssp, stop, pin=False):
    """One libcosim run in a child process; also the most threads the child had (its main thread
    and libcosim's workers), sampled from /proc while it runs."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        p = subprocess.Popen(pinned([PYTHON, "-c", LIBCOSIM_CHILD, ssp, stop], pin), cwd=ROOT, stdout=out, stderr=err)
        threads = 0
        while p.poll() is None:
            try:
                threads = max(threads, len(os.listdir(f"/proc/{p.pid}/task")))
            except OSError:
                pass
            time.sleep(0.005)
        out.seek(0)
        err.seek(0)
        rc, out, err = p.returncode, out.read().decode(), err.read().decode()
    if rc != 0:
        raise RuntimeError(f"libcosim run failed ({rc}): {err.strip()[-500:]}")
    r = json.loads(out.strip().splitlines()[-1])
    r["threads"] = threads
    if r["end_ns"] != int(round(stop * 1e9)):
        raise RuntimeError(f"libcosim stopped at {r['end_ns']} ns")
    return r


def bench_libcosim(a, ours):
    n = int(round(a.stop_time / STEP))
    ours_step = ours["wall_time_s"] / ours["steps"]
    with tempfile.TemporaryDirectory(prefix="bench-") as d:
        one = one_worker_ssp(d)
        w1, _ = best(a.reps, lambda: libcosim_run(one, a.stop_time), key=lambda r: r["wall_s"])
        wd, _ = best(a.reps, lambda: libcosim_run(SSP, a.stop_time), key=lambda r: r["wall_s"])
        wp, _ = best(a.reps, lambda: libcosim_run(SSP, a.stop_time, pin=True), key=lambda r: r["wall_s"])
    per = {k: r["wall_s"] / (n - 1) for k, r in [("1 worker", w1), ("default workers", wd),
                                                   ("default workers, one core", wp)]}
    return {
        "method": f"best of {a.reps}; libcosimpy from_ssp_file, steps 2..{n} timed (the first holds the "
                  "initialization), no observer; ours: wall_time_s / steps of an unpinned run (best of N)",
        "stop_time_s": a.stop_time,
        "per_step_us": {"ours": 1e6 * ours_step, **{k: 1e6 * v for k, v in per.items()}},
        # On a 2-core machine libcosim's default is one worker thread too: the threads show it.
        "threads": {"1 worker": w1["threads"], "default workers": wd["threads"]},
        "ratios": {
            "libcosim_1worker_over_master": per["1 worker"] / ours_step,
            "libcosim_default_over_master": per["default workers"] / ours_step,
            "libcosim_default_one_core_over_master": per["default workers, one core"] / ours_step,
        },
    }


# ---- 3. FMPy ------------------------------------------------------------------------------------

FMPY_CHILD = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
import fmpy_landing
stop = float(sys.argv[2])
t0 = time.perf_counter()
res = fmpy_landing.simulate(stop_time=stop, step_size=0.01)
print(json.dumps({"wall_s": time.perf_counter() - t0, "rows": len(res)}))
"""


def fmpy_run(stop):
    rc, out, err, _ = run_child([PYTHON, "-c", FMPY_CHILD, ROOT / "scripts", stop])
    if rc != 0:
        raise RuntimeError(f"FMPy run failed ({rc}): {err.strip()[-500:]}")
    return json.loads(out.strip().splitlines()[-1])


def bench_fmpy(a, ours):
    stop = a.fmpy_stop_time
    long, _ = best(max(1, a.reps // 2), lambda: fmpy_run(stop), key=lambda r: r["wall_s"])
    short, _ = best(max(1, a.reps // 2), lambda: fmpy_run(STEP), key=lambda r: r["wall_s"])
    stepping = max(long["wall_s"] - short["wall_s"], 1e-9)
    rtf_fmpy = (stop - STEP) / stepping
    return {
        "method": f"best of {max(1, a.reps // 2)}; FMPy simulate_ssp {stop} s minus a one-step run "
                  f"(setup), real-time factors compared (ours over {a.stop_time} s, unpinned)",
        "fmpy_stop_time_s": stop,
        "fmpy_wall_s": long["wall_s"],
        "fmpy_setup_s": short["wall_s"],
        "fmpy_rtf": rtf_fmpy,
        "master_rtf": ours["real_time_factor"],
        "ratios": {"master_rtf_over_fmpy_rtf": ours["real_time_factor"] / rtf_fmpy},
    }


# ---- 4. sweep throughput ------------------------------------------------------------------------

def sweep_cmd(out, grid, seeds, jobs, stop):
    return [PYTHON, ROOT / "scripts" / "sweep.py", "--grid", grid, "--seeds", seeds, "--jobs", jobs,
            "--stop-time", stop, "--out", out]


def rows_of(csv_path):
    try:
        with open(csv_path) as f:
            return max(0, sum(1 for _ in f) - 1)
    except OSError:
        return 0


def bench_sweep(a):
    res = {}
    with tempfile.TemporaryDirectory(prefix="bench-") as d:
        for jobs in (1, 2):
            best_rate, walls, cores = 0.0, [], []
            for k in range(a.sweep_reps):
                out = pathlib.Path(d) / f"sweep-{jobs}-{k}.csv"
                t0 = time.perf_counter()
                cpu = []
                rc, _, err, _ = run_child(sweep_cmd(out, a.sweep_grid, a.sweep_seeds, jobs, a.stop_time), cpu=cpu)
                wall = time.perf_counter() - t0
                # CPU time over wall time: the cores the sweep got (other load takes the rest).
                cores.append(cpu[0] / wall)
                if rc != 0:
                    raise RuntimeError(f"sweep --jobs {jobs} failed ({rc}): {err.strip()[-500:]}")
                n = rows_of(out)
                walls.append(wall)
                best_rate = max(best_rate, n / wall)
            res[jobs] = {"runs": n, "walls_s": walls, "runs_per_s": best_rate, "cores_used": cores}
    return {
        "method": f"best of {a.sweep_reps}; scripts/sweep.py --grid {a.sweep_grid} --seeds {a.sweep_seeds} "
                  f"--stop-time {a.stop_time} --jobs 1 / 2, runs per wall second of the whole command",
        "jobs_1": res[1],
        "jobs_2": res[2],
        "ratios": {"sweep_speedup_2_over_1": res[2]["runs_per_s"] / res[1]["runs_per_s"]},
    }


# ---- 5. memory ----------------------------------------------------------------------------------

def rss_mb(pid):
    try:
        for line in pathlib.Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def bench_memory(a, landing):
    n_total, n_first = a.mem_runs, a.mem_first
    # A linspace of distinct delays: n_total distinct runs, each short (the start-up and the
    # sweep's bookkeeping are what could leak, not the steps).
    grid = f"delay=linspace:0.1:0.9:{n_total}"
    samples = []
    with tempfile.TemporaryDirectory(prefix="bench-") as d:
        out = pathlib.Path(d) / "mem.csv"
        cmd = sweep_cmd(out, grid, 1, 2, a.mem_stop_time)
        p = subprocess.Popen([str(c) for c in cmd], cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        while p.poll() is None:
            r, m = rows_of(out), rss_mb(p.pid)
            if m is not None:
                samples.append((r, m))
            time.sleep(0.01)
        err = p.stderr.read().decode()
        if p.returncode != 0:
            raise RuntimeError(f"memory sweep failed ({p.returncode}): {err.strip()[-500:]}")
        n_done = rows_of(out)
    at_first = next((s for s in samples if s[0] >= n_first), None)
    # Late in the sweep but before its end, where the driver reads the CSV back for its final table
    # (a one-time cost of the table's size, not growth per run).
    late_rows = max(n_first + 1, int(0.9 * n_total))
    late = next((s for s in samples if s[0] >= late_rows), None)
    last = samples[-1] if samples else None
    if at_first is None or late is None or last is None or n_done < n_total:
        raise RuntimeError(f"memory sweep: {n_done} of {n_total} rows, {len(samples)} samples")
    return {
        "method": f"one landing: max RSS of the master process ({a.stop_time} s, os.wait4); sweep: "
                  f"VmRSS of scripts/sweep.py (--jobs 2, {n_total} runs of {a.mem_stop_time} s) sampled "
                  f"every 10 ms, at the first samples with >= {n_first} and >= {late_rows} rows (growth "
                  f"per run between them) and at the last sample (with the final table)",
        "landing_max_rss_mb": landing["max_rss_mb"],
        "sweep_rss_at_rows": {str(at_first[0]): at_first[1], str(late[0]): late[1], str(last[0]): last[1]},
        "sweep_growth_kb_per_run": (late[1] - at_first[1]) * 1024 / max(1, late[0] - at_first[0]),
        "sweep_runs": n_done,
        "ratios": {"sweep_rss_late_over_100": late[1] / at_first[1],
                   "sweep_rss_end_over_100": last[1] / at_first[1]},
    }


# ---- 6. baseline --------------------------------------------------------------------------------

def baseline_paths():
    src = BASELINE_DIR / "src"
    return {"src": src, "target": BASELINE_DIR / "target", "ready": BASELINE_DIR / "READY",
            "master": BASELINE_DIR / "target" / "release" / "landing-master",
            "ssp": src / "fmus" / "Landing.ssp", "fmus": src / "fmus"}


def baseline_ready():
    p = baseline_paths()
    if not p["ready"].exists() or p["ready"].read_text().strip() != BASELINE_COMMIT:
        return False
    return p["master"].exists() and p["ssp"].exists() and all((p["fmus"] / f"{f}.fmu").exists() for f in FMUS)


def build_baseline():
    """Build the baseline commit's master and FMUs in a detached worktree under target/."""
    p = baseline_paths()
    BASELINE_DIR.mkdir(parents=True, exist_ok=True)
    if not (p["src"] / ".git").exists():
        subprocess.run(["git", "worktree", "prune"], cwd=ROOT, check=True)
        subprocess.run(["git", "worktree", "add", "--detach", str(p["src"]), BASELINE_COMMIT], cwd=ROOT, check=True)
    venv = p["src"] / ".venv"
    if not venv.exists():
        venv.symlink_to(ROOT / ".venv")  # its scripts/package runs .venv/bin/python
    env = dict(os.environ, CARGO_TARGET_DIR=str(p["target"]))
    print(f"building the baseline {BASELINE_COMMIT} in {p['src']} (cached for the next run)", file=sys.stderr)
    subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "landing-master"], cwd=p["src"], env=env, check=True)
    subprocess.run(["scripts/package"], cwd=p["src"], env=env, check=True, stdout=subprocess.DEVNULL)
    p["ready"].write_text(BASELINE_COMMIT + "\n")


def bench_baseline(a):
    if not baseline_ready():
        if a.quick or a.no_baseline:
            return {"skipped": f"no cached build of {BASELINE_COMMIT} in {BASELINE_DIR} "
                               "(a run without --quick builds it)"}
        build_baseline()
    p = baseline_paths()
    per_step, ratios = {}, {}
    for f in FMUS:
        row = {}
        for label, fmu in [("old", p["fmus"] / f"{f}.fmu"), ("new", ROOT / "fmus" / f"{f}.fmu")]:
            s, _ = best(a.reps, lambda: master_run(fmu, a.stop_time, pin=True), key=lambda s: s["wall_time_s"])
            row[label] = 1e6 * s["wall_time_s"] / s["steps"]
        per_step[f] = row
        ratios[f"{f.lower()}_speedup"] = row["old"] / row["new"]
    old, _ = best(a.reps, lambda: master_run(p["ssp"], a.stop_time, master=p["master"], pin=True),
                  key=lambda s: s["wall_time_s"])
    new, _ = best(a.reps, lambda: master_run(SSP, a.stop_time, pin=True), key=lambda s: s["wall_time_s"])
    ratios["landing_rtf_speedup"] = new["real_time_factor"] / old["real_time_factor"]
    return {
        "method": f"best of {a.reps}, taskset -c {CORE}; per FMU: this tree's master on the FMU alone "
                  f"(--stop-time {a.stop_time} --step-size {STEP}), wall_time_s / steps, nothing subtracted; "
                  "landing: each commit's master on its own Landing.ssp",
        "baseline_commit": BASELINE_COMMIT,
        "per_step_us": per_step,
        "landing_rtf": {"old": old["real_time_factor"], "new": new["real_time_factor"]},
        "ratios": ratios,
    }


# ---- report -------------------------------------------------------------------------------------

def cpu_pressure():
    """The share of time in which some task waited for a CPU over the last 60 s (Linux PSI), %:
    near 0 on an idle machine; or None where the kernel has no /proc/pressure."""
    try:
        for line in pathlib.Path("/proc/pressure/cpu").read_text().splitlines():
            if line.startswith("some "):
                return float(dict(kv.split("=") for kv in line.split()[1:])["avg60"])
    except (OSError, KeyError, ValueError):
        return None
    return None


def machine():
    model, cores = "?", os.cpu_count()
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return {"cpu": model, "cores": cores, "load_average_at_start": os.getloadavg(),
            "cpu_pressure_avg60_at_start_pct": cpu_pressure(),
            "date_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime())}


def verdict(key, value):
    if key not in TARGETS:
        return "", ""
    bound, op = TARGETS[key]
    ok = value <= bound if op == "<=" else value >= bound
    return f"{op} {bound:g}", "met" if ok else "NOT met"


def done(sec):
    """A section that ran (neither failed nor skipped)."""
    return bool(sec) and "error" not in sec and "skipped" not in sec


def print_table(report, file=sys.stdout):
    m = report["machine"]
    print(f"machine: {m['cpu']}, {m['cores']} cores, load average at start "
          f"{', '.join(f'{x:.2f}' for x in m['load_average_at_start'])}, at the end "
          f"{', '.join(f'{x:.2f}' for x in report['load_average_at_end'])}; CPU pressure (some, avg60) "
          f"{m['cpu_pressure_avg60_at_start_pct']}% / {report['cpu_pressure_avg60_at_end_pct']}%", file=file)
    print("| section | ratio | value | target | |", file=file)
    print("|---|---|---|---|---|", file=file)
    for name, sec in report["sections"].items():
        if "skipped" in sec:
            print(f"| {name} | skipped: {sec['skipped']} | | | |", file=file)
            continue
        if "error" in sec:
            print(f"| {name} | FAILED: {sec['error'][:200]} | | | |", file=file)
            continue
        for k, v in sec["ratios"].items():
            target, ok = verdict(k, v)
            print(f"| {name} | {k} | {v:.3g} | {target} | {ok} |", file=file)
    s1 = report["sections"].get("1 master vs floor")
    if done(s1):
        print(f"\nmaster {s1['per_step_master_us']:.2f} us/step, floor {s1['per_step_floor_us']:.2f} us/step; "
              "floor shares: " + ", ".join(f"{k} {100 * v:.1f}%" for k, v in s1["floor_shares"].items()), file=file)
        if s1["pinned_over_unpinned"] > 1.3:
            print(f"warning: the pinned runs took {s1['pinned_over_unpinned']:.2f}x the time per step of the "
                  f"unpinned ones: core {CORE} was busy with other work, section 1 is unreliable", file=file)
    s2 = report["sections"].get("2 libcosim")
    if done(s2):
        print("per step (us): " + ", ".join(f"{k} {v:.2f}" for k, v in s2["per_step_us"].items())
              + "; libcosim threads (main + workers): " + ", ".join(f"{k} {v}" for k, v in s2["threads"].items()),
              file=file)
    s3 = report["sections"].get("3 FMPy")
    if done(s3):
        print(f"real-time factor: ours {s3['master_rtf']:.0f}x, FMPy {s3['fmpy_rtf']:.1f}x "
              f"({s3['fmpy_stop_time_s']} s, setup {s3['fmpy_setup_s']:.2f} s subtracted)", file=file)
    s4 = report["sections"].get("4 sweep")
    if done(s4):
        c1, c2 = (max(s4[k]["cores_used"]) for k in ("jobs_1", "jobs_2"))
        print(f"sweep: {s4['jobs_1']['runs_per_s']:.2f} runs/s (--jobs 1, {c1:.2f} cores busy), "
              f"{s4['jobs_2']['runs_per_s']:.2f} runs/s (--jobs 2, {c2:.2f} cores busy), "
              f"{s4['jobs_1']['runs']} runs", file=file)
    s5 = report["sections"].get("5 memory")
    if done(s5):
        rss = ", ".join(f"{v:.1f} MB at {k} rows" for k, v in s5["sweep_rss_at_rows"].items())
        print(f"memory: one landing {s5['landing_max_rss_mb']:.1f} MB max RSS; sweep driver {rss} "
              f"({s5['sweep_growth_kb_per_run']:.2f} kB per run between the first two)", file=file)
    s6 = report["sections"].get("6 FMUs vs baseline")
    if done(s6):
        print("per step (us), old -> new: " + ", ".join(
            f"{k} {v['old']:.2f} -> {v['new']:.2f}" for k, v in s6["per_step_us"].items())
            + f"; landing RTF {s6['landing_rtf']['old']:.0f}x -> {s6['landing_rtf']['new']:.0f}x", file=file)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--quick", action="store_true",
                    help="short runs and few repetitions (for the test); skips section 6 without a cached baseline")
    ap.add_argument("--reps", type=int, help="repetitions, best taken (default 5; --quick 2)")
    ap.add_argument("--stop-time", type=float, help="s, every tool (default 60; --quick 10)")
    ap.add_argument("--no-baseline", action="store_true", help="skip section 6 unless the baseline is cached")
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "bench.json")
    a = ap.parse_args(argv)
    q = a.quick
    a.reps = a.reps or (2 if q else 5)
    a.stop_time = a.stop_time or (10.0 if q else 60.0)
    a.fmpy_stop_time = 1.0 if q else 10.0
    # The sweep sends batches of 4 runs to its workers (its --batch default), so the run count is a
    # multiple of 8: an even number of batches for the two workers.
    a.sweep_grid = "delay=0.3,0.6" if q else "delay=0.1:0.9:0.1"
    a.sweep_seeds = 8
    a.sweep_reps = 1 if q else 2
    a.mem_runs, a.mem_first = (120, 20) if q else (1000, 100)
    a.mem_stop_time = 0.1
    for need, how in [(MASTER, "cargo build --release -p landing-master"), (SSP, "scripts/package")]:
        if not need.exists():
            sys.exit(f"{need} not found: run {how}")

    report = {"machine": machine(), "quick": q, "sections": {}}
    secs = report["sections"]
    t0 = time.perf_counter()
    ours, _ = best(a.reps, lambda: master_run(SSP, a.stop_time), key=lambda s: s["wall_time_s"])
    failed = []
    # A section that fails is reported as such, and the others still run (the exit status is 1).
    for name, fn in [("1 master vs floor", lambda: bench_floor(a, ours)),
                     ("2 libcosim", lambda: bench_libcosim(a, ours)),
                     ("3 FMPy", lambda: bench_fmpy(a, ours)),
                     ("4 sweep", lambda: bench_sweep(a)),
                     ("5 memory", lambda: bench_memory(a, ours)),
                     ("6 FMUs vs baseline", lambda: bench_baseline(a))]:
        try:
            secs[name] = fn()
        except (RuntimeError, OSError, subprocess.CalledProcessError) as e:
            secs[name] = {"error": str(e), "ratios": {}}
            failed.append(name)
            print(f"bench: section {name} failed: {e}", file=sys.stderr)
    report["elapsed_s"] = time.perf_counter() - t0
    report["load_average_at_end"] = os.getloadavg()
    report["cpu_pressure_avg60_at_end_pct"] = cpu_pressure()
    report["ratios"] = {k: v for sec in secs.values() for k, v in sec.get("ratios", {}).items()}
    report["targets"] = {k: {"bound": b, "op": op, "met": verdict(k, report["ratios"][k])[1] == "met"}
                         for k, (b, op) in TARGETS.items() if k in report["ratios"]}
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(report, indent=2) + "\n")
    print_table(report)
    print(f"\n{report['elapsed_s']:.0f} s; wrote {a.out}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
