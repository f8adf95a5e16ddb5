"""Monte Carlo and parameter sweeps of the landing, on this machine or on a Dask cluster.

Usage:
  .venv/bin/python scripts/sweep.py --grid delay=0.1:0.9:0.1 --grid tdpa_on=true,false --seeds 5 \\
      --ssv fmus/landing/fig9.ssv --out out/sweep.csv [--jobs N | --dask ADDRESS | --dask local:N]

Each run is one `landing-master` process on `fmus/Landing.ssp` (TDPAs first in the Gauss-Seidel
order, stop on `ugv.landed` / `ugv.crashed`), one task per batch of runs, single-threaded inside: the
parallelism is across runs. The result is one CSV row per run (its parameters, seeds, outcome,
landing summary and wall time) and a table per grid point (landed fraction, landing time, touchdown
sink, retries, smallest passivity margin) printed at the end. A progress bar (tqdm, on stderr) shows
the runs done, the rate, the ETA and the outcomes so far.

Outcome of a run (column `outcome`): `landed` (a touchdown within every limit), `touchdown outside
the limits` (on the platform, not a crash), `crashed` (hard impact, side or ground strike), `no
landing` (no touchdown by --stop-time), `timeout` (the master's own --timeout, --run-timeout here,
stopped it; a master that does not return 10 s later is killed) or `error` (the master failed; the
column `error` has its message). A failed run is a row like any other, never an exception out of the
sweep; the exit status is 1 when any run failed (error or timeout).

Parameter spaces (`--grid NAME=SPEC`, repeatable, full factorial):
  SPEC   `a,b,c` (a list), `start:stop:step` (stop included) or `linspace:a:b:n`;
  NAME   `instance.variable`, or an alias that sets both sides of the link or both TDPAs:
         delay, jitter, loss (link_ag and link_ga), tdpa_on (tdpa_a and tdpa_g),
         turbulence (aircraft.turbulence), port (tdpa_a and tdpa_g).
`--seeds N` repeats every grid point with N replicates. Each run's seeds (aircraft.turb_seed,
link_ag.seed, link_ga.seed) are derived from a hash of its parameter record and replicate index, so a
run can be repeated or retried exactly, and adding a grid value does not change the other runs.

Resume: with `--resume` the runs whose run_id is already in the output CSV are skipped (the CSV is
the manifest); rows are appended as runs finish. A run_id names only the run's parameters, so beside
the CSV `<out>.fingerprint.json` records what else its rows depend on: a SHA-256 of the system's
contents (the .ssp or every file of an SSP folder, archives by their members without an FMU's
documentation/, so a new packaging of the same build matches), of the master binary and of each --ssv file, the --set overrides and the
stop time. `--resume` refuses a CSV whose fingerprint differs or is missing, saying
what changed, rather than mixing rows of two builds. `--dry-run` only lists the runs.

Dask: `--dask tcp://scheduler:8786` sends the batches to an existing cluster; `--dask local:N` starts
a LocalCluster of N single-threaded worker processes. The workers run the master binary and read the
system at the same absolute paths as here, so a remote cluster needs this checkout (built and
packaged) at the same path on every worker host, e.g. on a shared file system. Before the first run a
pre-flight check asks every worker whether it sees the master and the system files and stops with the
workers' names and what they miss. Batches are retried twice (a run is deterministic, so a retry only
helps against a lost worker); a batch that still fails becomes one error row per run. Task keys name
the runs (`landing-<run_id>` or `landing-<first run_id>+<n>`), as the dashboard shows them.

Batch size: `--batch auto` (the default) makes about four tasks per worker (at most 16 runs per
task), so that no core idles at the end of a sweep and a lost task costs little.
"""
import argparse
import concurrent.futures as cf
import csv
import hashlib
import io
import itertools
import json
import math
import os
import pathlib
import sys
import time
import zipfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # also when loaded by path
import landing_runs  # noqa: E402
from landing_runs import ROOT, STOP_ON_LANDING, SYSTEM  # noqa: E402

ALIASES = {
    "delay": ["link_ag.delay", "link_ga.delay"],
    "jitter": ["link_ag.jitter", "link_ga.jitter"],
    "loss": ["link_ag.loss", "link_ga.loss"],
    "tdpa_on": ["tdpa_a.tdpa_on", "tdpa_g.tdpa_on"],
    "port": ["tdpa_a.port", "tdpa_g.port"],
    "turbulence": ["aircraft.turbulence"],
}
SEED_VARS = ["aircraft.turb_seed", "link_ag.seed", "link_ga.seed"]
RESULT_FIELDS = ["status", "outcome", "landed", "crashed", "landing_time", "touchdown_time", "retries", "dx_td", "dy_td",
                 "dvz_td", "dvxy_td", "pc_active_fraction_a", "pc_active_fraction_g", "min_margin_a",
                 "min_margin_g", "end_time", "wall_s", "error"]


TIMEOUT = "timeout"
ERROR = "error"
FAILED = (TIMEOUT, ERROR)  # outcomes of a run that did not finish
KILL_GRACE_S = 10.0  # a master that ignores its --timeout this much longer is killed (stuck in an FMU call)
MAX_BATCH = 16


def parse_spec(spec):
    """Values of one grid dimension, as strings ready for --set."""
    if spec.startswith("linspace:"):
        a, b, n = spec.split(":")[1:]
        a, b, n = float(a), float(b), int(n)
        if n < 1:
            raise ValueError(f"linspace needs n >= 1: {spec}")
        return [repr(a + (b - a) * k / (n - 1)) if n > 1 else repr(a) for k in range(n)]
    if spec.count(":") == 2 and "," not in spec:
        a, b, h = (float(x) for x in spec.split(":"))
        if not (h > 0 and b >= a):
            raise ValueError(f"start:stop:step needs step > 0 and stop >= start: {spec}")
        n = int(math.floor((b - a) / h + 1e-9)) + 1
        return [repr(round(a + k * h, 12)) for k in range(n)]
    values = [v.strip() for v in spec.split(",") if v.strip()]
    if not values:
        raise ValueError(f"empty value list: {spec!r}")
    return values


def parse_grid(items):
    dims = []
    for item in items:
        name, sep, spec = item.partition("=")
        if not sep or not name:
            raise ValueError(f"--grid expects NAME=SPEC, got {item!r}")
        if name not in ALIASES and "." not in name:
            raise ValueError(f"--grid {name}: not instance.variable nor one of {', '.join(ALIASES)}")
        dims.append((name, parse_spec(spec)))
    return dims


def run_id(params, replicate):
    text = json.dumps([sorted(params.items()), replicate])
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def seeds_of(rid):
    """Three positive 31-bit seeds derived from the run id."""
    h = hashlib.sha256(("seeds" + rid).encode()).digest()
    return [1 + int.from_bytes(h[4 * k:4 * k + 4], "little") % (2**31 - 2) for k in range(3)]


def make_runs(dims, n_seeds):
    runs = []
    names = [n for n, _ in dims]
    for combo in itertools.product(*[vals for _, vals in dims]) if dims else [()]:
        params = dict(zip(names, combo))
        for rep in range(n_seeds):
            rid = run_id(params, rep)
            runs.append({"run_id": rid, "replicate": rep, "params": params, "seeds": seeds_of(rid)})
    return runs


def master_options(run, opts):
    """The master options of one run (see `landing_runs.master_args`)."""
    sets = list(opts["sets"]) + [f"{var}={seed}" for var, seed in zip(SEED_VARS, run["seeds"])]
    sets += [f"{target}={value}" for name, value in run["params"].items() for target in ALIASES.get(name, [name])]
    return {"stop_time": opts["stop_time"], "stop_when": STOP_ON_LANDING, "ssv": list(opts["ssv"]), "set": sets,
            "timeout": opts.get("run_timeout")}


def master_args(run, opts):
    """The master's command line of one run."""
    return landing_runs.master_args(opts["system"], opts["master"], **master_options(run, opts))


def outcome_of(case):
    """The outcome of one finished master process (see the module doc) and its error message ("" when
    the run finished)."""
    s = case.summary or {}
    if case.timed_out:
        tail = case.stderr.strip().splitlines()[-1:] or ["timeout"]
        return TIMEOUT, s.get("error") or tail[0]
    if not case.ok:
        tail = case.stderr.strip().splitlines()[-1:] or [f"exit {case.returncode}"]
        return ERROR, s.get("error") or tail[0]
    landing = landing_runs.landing_of(s)
    touchdown = "landing_time" in landing or "touchdown_time" in landing
    return landing_runs.outcome(landing.get("landed"), landing.get("crashed"), touchdown), ""


def run_one(run, opts):
    """One run as a result row; never raises (a failure to start the master is an error row too)."""
    t0 = time.perf_counter()
    try:
        case = landing_runs.run_case(opts["system"], master=opts["master"], cwd=opts["root"], tmp_prefix="sweep-",
                                     **master_options(run, opts), summary_json=True,
                                     kill_after=opts["run_timeout"] + KILL_GRACE_S)
    except Exception as e:  # noqa: BLE001 - e.g. the binary vanished, no space for the temporary directory
        return {"status": ERROR, "outcome": ERROR, "wall_s": round(time.perf_counter() - t0, 4),
                "error": f"{type(e).__name__}: {e}"}
    outcome, error = outcome_of(case)
    row = {"status": "ok" if outcome not in FAILED else outcome, "outcome": outcome, "wall_s": round(case.wall, 4),
           "error": error}
    s = case.summary or {}
    landing = landing_runs.landing_of(s)
    for k in RESULT_FIELDS:
        if k in landing:
            row[k] = landing[k]
    row["end_time"] = s.get("end_time", "")
    return row


def run_batch(batch, opts):
    """Run a batch of runs one after the other; returns (run, result row) per run and never raises
    for a failed run: its row says which outcome and why."""
    return [(run, run_one(run, opts)) for run in batch]


def failed_batch(batch, why):
    """The rows of a batch whose task failed for good (e.g. its workers died): one error row per run."""
    return [(run, {"status": ERROR, "outcome": ERROR, "wall_s": "", "error": why}) for run in batch]


def batch_size(n_runs, n_workers):
    """Runs per task: about four tasks per worker (load balance at the end of a sweep; a lost task
    costs little), at most MAX_BATCH runs (the per-task overhead is already small then)."""
    return max(1, min(MAX_BATCH, math.ceil(n_runs / (4 * max(1, n_workers)))))


def task_key(batch):
    """A Dask task key that names the runs of a batch."""
    rid = batch[0]["run_id"]
    return f"landing-{rid}" if len(batch) == 1 else f"landing-{rid}+{len(batch) - 1}"


def preflight(opts):
    """Why this process cannot run the sweep's masters (a list of reasons; empty when it can). Runs on
    every Dask worker too, so it checks only paths, with no import of this checkout."""
    import os.path

    why = []
    if not os.access(opts["master"], os.X_OK):
        why.append(f"no executable master at {opts['master']}")
    for f in [opts["system"], *opts["ssv"]]:
        if not os.path.exists(f):
            why.append(f"no {f}")
    return why


def batches(runs, size):
    return [runs[i:i + size] for i in range(0, len(runs), size)]


def _hash_into(h, name, data, named=True):
    """Feed one file to `h`: a zip archive (.ssp, .fmu) by its members' names and contents, recursively,
    so that the archive's timestamps (packaging writes new ones every time) and an FMU's documentation
    do not count. `named`: the name is part of the content (a member or a folder's file; not the
    system file's own name)."""
    if named:
        h.update(name.encode() + b"\0")
    if name.endswith((".ssp", ".fmu")):
        try:
            with zipfile.ZipFile(io.BytesIO(data)) as z:
                # An FMU's documentation/ (its README as HTML) does not change a run.
                for m in sorted(n for n in z.namelist() if not n.startswith("documentation/")):
                    _hash_into(h, m, z.read(m))
            return
        except zipfile.BadZipFile:
            pass  # not an archive after all: its bytes
    h.update(len(data).to_bytes(8, "little") + data)


def sha256_of(path):
    """Content hash of a file or of a folder's files (relative paths and contents, sorted); archives
    count by their members, not their bytes."""
    path = pathlib.Path(path)
    h = hashlib.sha256()
    files = sorted(p for p in path.rglob("*") if p.is_file()) if path.is_dir() else [path]
    for p in files:
        _hash_into(h, str(p.relative_to(path)) if path.is_dir() else p.name, p.read_bytes(), path.is_dir())
    return h.hexdigest()


def fingerprint(opts):
    """What a sweep's rows depend on besides their run_id (the run's parameters)."""
    return {"system": sha256_of(opts["system"]), "master": sha256_of(opts["master"]),
            "ssv": [sha256_of(f) for f in opts["ssv"]], "sets": list(opts["sets"]), "stop_time": opts["stop_time"]}


def fingerprint_path(out):
    return out.with_name(out.name + ".fingerprint.json")


def resume_mismatch(out, want):
    """Why the rows of `out` cannot be resumed with fingerprint `want`, or None."""
    fp = fingerprint_path(out)
    if not out.exists():
        return None
    try:
        have = json.loads(fp.read_text())
    except FileNotFoundError:
        return f"{fp} is missing, so the rows of {out} cannot be told apart from another build's"
    except (OSError, ValueError) as e:
        return f"{fp} is unreadable ({e})"
    if not isinstance(have, dict):
        return f"{fp} is not a fingerprint (a JSON object)"
    changed = [k for k in want if have.get(k) != want[k]]
    if changed:
        return f"{out} was made with a different " + ", ".join(changed) + f" (see {fp})"
    return None


def read_done(path):
    if not path.exists():
        return set()
    with path.open() as f:
        return {r["run_id"] for r in csv.DictReader(f) if r.get("status") == "ok"}


def aggregate(rows, names):
    """Per grid point: n, landed fraction, mean landing time, mean / max sink, max retries, min margins."""
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[n] for n in names), []).append(r)

    def num(r, k):
        try:
            v = float(r.get(k, ""))
            return v if math.isfinite(v) else None
        except (TypeError, ValueError):
            return None

    table = []
    for key in sorted(groups, key=lambda k: [(float(x) if _is_number(x) else x) for x in k]):
        g = [r for r in groups[key] if r["status"] == "ok"]
        landed = [r for r in g if str(r.get("landed")) in ("True", "true", "1")]
        t = [num(r, "landing_time") for r in landed if num(r, "landing_time") is not None]
        sink = [num(r, "dvz_td") for r in g if num(r, "dvz_td") is not None]
        retries = [num(r, "retries") for r in g if num(r, "retries") is not None]
        margins = [m for r in g for m in (num(r, "min_margin_a"), num(r, "min_margin_g")) if m is not None]
        table.append({
            **dict(zip(names, key)),
            "runs": len(groups[key]),
            "errors": len(groups[key]) - len(g),
            "landed": f"{len(landed)}/{len(g)}",
            "t_land_mean": round(sum(t) / len(t), 2) if t else "",
            "sink_mean": round(sum(sink) / len(sink), 3) if sink else "",
            "sink_max": round(max(sink), 3) if sink else "",
            "retries_max": int(max(retries)) if retries else "",
            "min_margin": f"{min(margins):.3g}" if margins else "",
        })
    return table


def _is_number(x):
    try:
        float(x)
        return True
    except ValueError:
        return False


def print_table(table, file=sys.stdout):
    if not table:
        return
    cols = list(table[0])
    print("| " + " | ".join(cols) + " |", file=file)
    print("|" + "---|" * len(cols), file=file)
    for row in table:
        print("| " + " | ".join(str(row[c]) for c in cols) + " |", file=file)


class Progress:
    """The sweep's progress bar (tqdm on stderr): runs done of the total, rate, ETA, outcome counts."""

    def __init__(self, total, enabled):
        from tqdm import tqdm

        self.bar = tqdm(total=total, unit="run", disable=not enabled, dynamic_ncols=True, file=sys.stderr,
                        smoothing=0.05, mininterval=0.5 if sys.stderr.isatty() else 10.0)
        self.counts = {}

    def done(self, row):
        self.counts[row["outcome"]] = self.counts.get(row["outcome"], 0) + 1
        self.bar.set_postfix_str(", ".join(f"{k} {v}" for k, v in sorted(self.counts.items())), refresh=False)
        self.bar.update(1)

    def close(self):
        self.bar.close()


def execute(todo, opts, n_jobs, dask_address, batch, on_result):
    """Run the runs in batches locally (n_jobs processes) or on Dask; call on_result(run, row) as they
    finish. `batch` is the runs per task, or None for `batch_size`. Never raises for a failed run or
    task; raises SystemExit when the pre-flight check fails."""
    if dask_address is None:
        size = batch or batch_size(len(todo), n_jobs)
        with cf.ThreadPoolExecutor(max_workers=n_jobs) as pool:  # each thread waits on one master process
            futures = {pool.submit(run_batch, b, opts): b for b in batches(todo, size)}
            for fut in cf.as_completed(list(futures)):
                batch_runs = futures.pop(fut)  # a finished task's rows are not kept after on_result
                try:
                    results = fut.result()
                except Exception as e:  # noqa: BLE001 - run_one does not raise; this is a bug guard
                    results = failed_batch(batch_runs, f"task failed: {type(e).__name__}: {e}")
                for run, row in results:
                    on_result(run, row)
        return
    import cloudpickle
    from distributed import Client, LocalCluster, as_completed

    # The task function travels by value, so the workers need this checkout's files, not this module
    # (functions of __main__ are pickled by value anyway; an imported sweep module must be registered,
    # and landing_runs always: a worker need not have scripts/ on its path).
    if __name__ != "__main__" and __name__ in sys.modules:
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    cloudpickle.register_pickle_by_value(landing_runs)
    cluster = None
    if dask_address.startswith("local:"):
        cluster = LocalCluster(n_workers=int(dask_address.split(":", 1)[1]), threads_per_worker=1,
                               processes=True, dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(dask_address)
    try:
        workers = client.scheduler_info()["workers"]
        if not workers:
            sys.exit(f"sweep: the Dask scheduler {dask_address} has no workers")
        problems = {w: why for w, why in client.run(preflight, opts).items() if why}
        if problems:
            sys.exit("sweep: pre-flight check failed; these Dask workers cannot run the landing (the workers need "
                     "this checkout, built and packaged, at the same path):\n"
                     + "\n".join(f"  {w}: {'; '.join(why)}" for w, why in sorted(problems.items())))
        n_threads = sum(w.get("nthreads", 1) for w in workers.values())
        work = batches(todo, batch or batch_size(len(todo), n_threads))
        futures = client.map(run_batch, work, opts=opts, retries=2, pure=False, key=[task_key(b) for b in work])
        batch_of = {f.key: b for f, b in zip(futures, work)}
        done = as_completed(futures)
        del futures, work  # only `done` holds the pending tasks: a finished one is released below
        for fut in done:
            batch_runs = batch_of.pop(fut.key)
            try:
                results = fut.result()
            except Exception as e:  # noqa: BLE001 - e.g. KilledWorker after its retries: rows, not a crash
                results = failed_batch(batch_runs, f"task {fut.key} failed: {type(e).__name__}: {e}")
            fut.release()  # the cluster drops the result (a worker's memory stays flat over a long sweep)
            for run, row in results:
                on_result(run, row)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--grid", action="append", default=[], metavar="NAME=SPEC")
    ap.add_argument("--seeds", type=int, default=1, help="replicates per grid point (default 1)")
    ap.add_argument("--ssv", action="append", default=[], type=pathlib.Path, help="parameter set, repeatable")
    ap.add_argument("--set", action="append", default=[], dest="sets", metavar="INST.VAR=VALUE",
                    help="fixed override for every run, repeatable")
    ap.add_argument("--stop-time", type=float, default=150.0)
    ap.add_argument("--system", type=pathlib.Path, default=SYSTEM)
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "sweep.csv")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="local processes (default: cores)")
    ap.add_argument("--dask", metavar="ADDRESS", help="tcp://host:port of a Dask scheduler, or local:N")
    ap.add_argument("--batch", default="auto", help="runs per task, or auto (about four tasks per worker)")
    ap.add_argument("--run-timeout", type=float, default=120.0, metavar="S",
                    help="wall-clock limit of one run (the master's --timeout; default 120 s, a landing takes < 2 s)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    ap.add_argument("--resume", action="store_true", help="skip the runs already in --out")
    ap.add_argument("--dry-run", action="store_true", help="list the runs and exit")
    a = ap.parse_args(argv)

    try:
        dims = parse_grid(a.grid)
    except ValueError as e:
        ap.error(str(e))
    if a.batch == "auto":
        a.batch = None
    else:
        try:
            a.batch = int(a.batch)
        except ValueError:
            ap.error(f"--batch: {a.batch!r} is neither a number nor auto")
        if a.batch < 1:
            ap.error("--batch must be >= 1")
    if a.seeds < 1 or a.jobs < 1:
        ap.error("--seeds and --jobs must be >= 1")
    if not (a.run_timeout > 0 and math.isfinite(a.run_timeout)):
        ap.error("--run-timeout must be a positive number of seconds")
    for f in a.ssv:
        if not f.exists():
            ap.error(f"--ssv {f}: no such file")
    runs = make_runs(dims, a.seeds)
    names = [n for n, _ in dims]
    if a.dry_run:
        for r in runs:
            print(r["run_id"], r["replicate"], json.dumps(r["params"]), r["seeds"])
        print(f"{len(runs)} runs")
        return 0
    if why := landing_runs.missing(a.system):
        sys.exit(why)
    opts = {"master": str(landing_runs.master_path().resolve()), "system": str(a.system.resolve()), "root": str(ROOT),
            "stop_time": a.stop_time, "ssv": [str(f.resolve()) for f in a.ssv], "sets": a.sets,
            "run_timeout": a.run_timeout}
    if why := preflight(opts):
        sys.exit("sweep: pre-flight check failed: " + "; ".join(why))

    want = fingerprint(opts)
    if a.resume and (why := resume_mismatch(a.out, want)):
        sys.exit(f"sweep: --resume: {why}; remove it (and its fingerprint) or choose another --out")
    done = read_done(a.out) if a.resume else set()
    todo = [r for r in runs if r["run_id"] not in done]
    a.out.parent.mkdir(parents=True, exist_ok=True)
    fields = ["run_id", "replicate", *names, *SEED_VARS, *RESULT_FIELDS]
    append = a.resume and a.out.exists()
    if append:
        with a.out.open() as f:
            rows = [r for r in csv.DictReader(f) if r.get("status") == "ok"]
        # Rewrite the manifest without the failed rows: they run again.
        with a.out.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)
    fingerprint_path(a.out).write_text(json.dumps(want, indent=1) + "\n")
    t0 = time.perf_counter()
    with a.out.open("a" if append else "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        if not append:
            w.writeheader()

        progress = Progress(len(todo), enabled=not a.no_progress)

        def on_result(run, res):
            row = {"run_id": run["run_id"], "replicate": run["replicate"], **run["params"],
                   **dict(zip(SEED_VARS, run["seeds"])), **res}
            w.writerow(row)
            f.flush()
            progress.done(row)

        try:
            execute(todo, opts, a.jobs, a.dask, a.batch, on_result)
        finally:
            progress.close()
    wall = time.perf_counter() - t0
    # The table comes from the CSV, not from rows kept in memory: a long sweep's driver stays flat.
    with a.out.open() as f:
        rows = list(csv.DictReader(f))
    n_err = sum(1 for r in rows if r.get("status") != "ok")
    print(f"{len(todo)} runs in {wall:.1f} s ({len(runs) - len(todo)} already done), {n_err} failed; rows in {a.out}")
    print_table(aggregate(rows, names))
    outcomes = {}
    for r in rows:
        outcomes[r.get("outcome", "")] = outcomes.get(r.get("outcome", ""), 0) + 1
    print("outcomes: " + ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items())))
    for r in rows:
        if r.get("status") != "ok":
            print(f"failed ({r.get('outcome')}): {r['run_id']} {r.get('error', '')}", file=sys.stderr)
    return 1 if n_err else 0


if __name__ == "__main__":
    sys.exit(main())
