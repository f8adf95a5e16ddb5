"""scripts/sweep.py: grid parsing, seed derivation, local runs, resume, outcomes, timeouts, failed
runs as rows, batch sizes, and the same runs on a Dask LocalCluster and on a `dask scheduler` with two
`dask worker` processes, one of them killed mid-run (the workers call the master binary; the task
function travels by value)."""
import csv
import importlib.util
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("sweep", ROOT / "scripts" / "sweep.py")
sweep = importlib.util.module_from_spec(spec)
sys.modules["sweep"] = sweep
spec.loader.exec_module(sweep)


def test_grid_specs_and_aliases():
    assert sweep.parse_spec("0.1:0.3:0.1") == ["0.1", "0.2", "0.3"]
    assert sweep.parse_spec("linspace:0:1:3") == ["0.0", "0.5", "1.0"]
    assert sweep.parse_spec("true,false") == ["true", "false"]
    with pytest.raises(ValueError, match="step > 0"):
        sweep.parse_spec("1:0:0.1")
    with pytest.raises(ValueError, match="not instance.variable"):
        sweep.parse_grid(["dealy=0.1"])
    runs = sweep.make_runs(sweep.parse_grid(["delay=0.1,0.2", "tdpa_on=true,false"]), 3)
    assert len(runs) == 12
    args = sweep.master_args(runs[0], {"master": "m", "system": "s", "stop_time": 10, "ssv": [], "sets": []})
    assert "link_ag.delay=0.1" in args and "link_ga.delay=0.1" in args and "tdpa_g.tdpa_on=true" in args


def test_seeds_depend_only_on_the_run_record():
    a = sweep.make_runs(sweep.parse_grid(["delay=0.1,0.2"]), 2)
    b = sweep.make_runs(sweep.parse_grid(["delay=0.1,0.2,0.3"]), 2)
    by_id = {r["run_id"]: r["seeds"] for r in b}
    assert all(by_id[r["run_id"]] == r["seeds"] for r in a), "adding a grid value changed other runs"
    assert len({tuple(r["seeds"]) for r in b}) == len(b)
    assert all(1 <= s < 2**31 for r in b for s in r["seeds"])


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_local_sweep_runs_resumes_and_reports_errors(tmp_path, capsys):
    out = tmp_path / "s.csv"
    argv = ["--grid", "delay=0.2,0.5", "--seeds", "2", "--stop-time", "20", "--jobs", "2", "--out", str(out)]
    assert sweep.main(argv) == 0
    first = rows(out)
    assert len(first) == 4 and all(r["status"] == "ok" for r in first)
    assert all(float(r["end_time"]) == pytest.approx(20.0) for r in first)
    # Resume: nothing to do, the manifest keeps its rows.
    assert sweep.main(argv + ["--resume"]) == 0
    assert "0 runs in" in capsys.readouterr().out
    assert len(rows(out)) == 4
    assert all(r["outcome"] == "no touchdown" for r in first), "20 s is too short for a touchdown"
    # A bad value makes the master fail: the row says why and the exit status is 1.
    bad = tmp_path / "bad.csv"
    assert sweep.main(["--grid", "link_ag.delay=-1", "--stop-time", "1", "--out", str(bad)]) == 1
    (r,) = rows(bad)
    assert r["status"] == "error" and r["outcome"] == "error" and "delay" in r["error"]


def test_resume_refuses_rows_of_another_build_or_other_options(tmp_path, capsys):
    """A run_id names only the run's parameters: resuming a CSV made with another system, master, --set
    or stop time would mix two builds' rows, so --resume refuses it and says what differs; the rows stay."""
    out = tmp_path / "r.csv"

    def argv(out, stop="2", *extra):
        return ["--grid", "delay=0.2", "--stop-time", stop, "--jobs", "1", "--out", str(out), "--no-progress",
                *extra]

    assert sweep.main(argv(out)) == 0
    before = out.read_text()
    fp = sweep.fingerprint_path(out)
    good = fp.read_text()
    assert json.loads(good)["sets"] == []
    with pytest.raises(SystemExit, match="different sets"):
        sweep.main(argv(out, "2", "--resume", "--set", "aircraft.turbulence=0"))
    with pytest.raises(SystemExit, match="different stop_time"):
        sweep.main(argv(out, "3", "--resume"))
    # Another build of the system: a folder copy of it whose SSD then changes.
    system = tmp_path / "landing"
    shutil.copytree(ROOT / "fmus" / "landing", system)
    other = tmp_path / "o.csv"
    assert sweep.main(argv(other, "2", "--system", str(system))) == 0
    ssd = system / "SystemStructure.ssd"
    ssd.write_text(ssd.read_text().replace("<!--", "<!-- changed:", 1))
    with pytest.raises(SystemExit, match="different system"):
        sweep.main(argv(other, "2", "--system", str(system), "--resume"))
    # A CSV without its fingerprint (an older sweep) is refused too, not guessed at.
    fp.unlink()
    with pytest.raises(SystemExit, match="fingerprint.json is missing"):
        sweep.main(argv(out, "2", "--resume"))
    assert out.read_text() == before, "a refused resume leaves the rows as they were"
    # With its fingerprint back the same options resume, with nothing left to do.
    fp.write_text(good)
    capsys.readouterr()
    assert sweep.main(argv(out, "2", "--resume")) == 0
    assert "0 runs in" in capsys.readouterr().out


def test_a_new_packaging_of_the_same_build_has_the_same_fingerprint(tmp_path):
    """Archives count by their members: the same files zipped again with other timestamps match."""
    a, b = tmp_path / "a.ssp", tmp_path / "b.ssp"
    for p, when in [(a, (2020, 1, 1, 0, 0, 0)), (b, (2026, 12, 18, 12, 0, 0))]:
        with zipfile.ZipFile(p, "w") as z:
            z.writestr(zipfile.ZipInfo("SystemStructure.ssd", when), "<ssd/>")
    assert a.read_bytes() != b.read_bytes()
    assert sweep.sha256_of(a) == sweep.sha256_of(b)
    with zipfile.ZipFile(b, "w") as z:
        z.writestr("SystemStructure.ssd", "<ssd changed/>")
    assert sweep.sha256_of(a) != sweep.sha256_of(b)


def test_outcomes_of_landings_crashes_and_timeouts(tmp_path, capsys):
    """Each outcome is its own value in the outcome column, and a failure is a row, not an exception."""
    out = tmp_path / "o.csv"
    # The default landing (sink about 0.12 m/s, |dx| about 0.15 m at touchdown); the same touchdown judged
    # with a crash speed of 0.05 m/s (a hard impact) and with a 1 cm window (outside the limits); a run
    # stopped by the per-run timeout.
    assert sweep.main(["--grid", "delay=0.1", "--out", str(out), "--no-progress"]) == 0
    (landed,) = rows(out)
    assert landed["outcome"] == "landed" and float(landed["landing_time"]) > 30
    for sets, want in [(["ugv.dvz_td_max=0.02", "ugv.dvz_crash=0.05"], "crashed"),
                       (["ugv.dx_td_max=0.01"], "touchdown outside the limits")]:
        f = tmp_path / f"{want[:5]}.csv"
        assert sweep.main(["--grid", "delay=0.1", "--out", str(f), "--no-progress",
                           *[a for s in sets for a in ("--set", s)]]) == 0
        (r,) = rows(f)
        assert r["outcome"] == want and r["status"] == "ok" and r["landed"] == "False", r
    slow = tmp_path / "t.csv"
    assert sweep.main(["--grid", "delay=0.1,0.2", "--out", str(slow), "--run-timeout", "0.001", "--no-progress"]) == 1
    assert [r["outcome"] for r in rows(slow)] == ["timeout", "timeout"]
    assert all("--timeout" in r["error"] for r in rows(slow))
    assert "timeout 2" in capsys.readouterr().out


def test_a_run_that_cannot_start_is_an_error_row(tmp_path):
    opts = {"master": str(tmp_path / "gone"), "system": str(sweep.SYSTEM), "root": str(ROOT), "stop_time": 1.0,
            "ssv": [], "sets": [], "run_timeout": 5.0}
    ((run, row),) = sweep.run_batch(sweep.make_runs([], 1), opts)
    assert row["outcome"] == "error" and "gone" in row["error"], row
    assert sweep.preflight(opts) == [f"no executable master at {tmp_path / 'gone'}"]


def test_batch_size_follows_the_run_count_and_the_workers():
    assert sweep.batch_size(1, 2) == 1
    assert sweep.batch_size(8, 2) == 1  # four tasks per worker
    assert sweep.batch_size(100, 2) == 13
    assert sweep.batch_size(100000, 2) == sweep.MAX_BATCH
    runs = sweep.make_runs(sweep.parse_grid(["delay=0.1,0.2,0.3"]), 1)
    assert sweep.task_key(runs[:1]) == "landing-" + runs[0]["run_id"]
    assert sweep.task_key(runs) == f"landing-{runs[0]['run_id']}+2"


def test_dask_local_cluster_gives_the_same_rows(tmp_path):
    """As a user runs it: the script as a process, a LocalCluster of two worker processes."""
    pytest.importorskip("distributed")
    argv = [sys.executable, str(ROOT / "scripts" / "sweep.py"), "--grid", "delay=0.3,0.6", "--stop-time", "15",
            "--batch", "1"]
    local, dask = tmp_path / "local.csv", tmp_path / "dask.csv"
    subprocess.run(argv + ["--jobs", "1", "--out", str(local)], check=True, timeout=120, cwd=ROOT)
    subprocess.run(argv + ["--dask", "local:2", "--out", str(dask)], check=True, timeout=120, cwd=ROOT)
    key = lambda r: r["run_id"]
    drop = ("wall_s",)
    a = [{k: v for k, v in r.items() if k not in drop} for r in sorted(rows(local), key=key)]
    b = [{k: v for k, v in r.items() if k not in drop} for r in sorted(rows(dask), key=key)]
    assert a == b and len(a) == 2


def _sorted_rows(path, drop=("wall_s",)):
    return [{k: v for k, v in r.items() if k not in drop} for r in sorted(rows(path), key=lambda r: r["run_id"])]


def test_dask_scheduler_and_two_workers_one_killed_mid_run(tmp_path):
    """A `dask scheduler` and two `dask worker` processes on loopback; the sweep goes through the
    scheduler's address; one worker is killed (SIGKILL) while it runs a task. Every row arrives once
    and equals the local run's."""
    distributed = pytest.importorskip("distributed")
    dask = pathlib.Path(sys.executable).parent / "dask"
    sched_file = tmp_path / "scheduler.json"
    env = {**os.environ, "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", sched_file], stderr=subprocess.DEVNULL, env=env)]
    try:
        for _ in range(300):
            if sched_file.exists() and sched_file.stat().st_size:
                break
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        for name in ("w0", "w1"):
            procs.append(subprocess.Popen([dask, "worker", address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                                           "--name", name], stderr=subprocess.DEVNULL, env=env))
        client = distributed.Client(address, timeout=30)
        client.wait_for_workers(2, timeout=60)
        victim = next(a for a, w in client.scheduler_info()["workers"].items() if w["name"] == "w0")

        grid = ["--grid", "delay=0.2,0.4,0.6,0.8", "--grid", "tdpa_on=true,false", "--seeds", "2", "--stop-time", "40",
                "--batch", "1", "--no-progress"]
        out = tmp_path / "dask.csv"
        sweep_proc = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "sweep.py"), *grid, "--dask", address,
                                       "--out", str(out)], cwd=ROOT)
        # Kill w0 while it holds a task, after the first rows have arrived.
        killed = False
        deadline = time.monotonic() + 120
        while not killed and time.monotonic() < deadline and sweep_proc.poll() is None:
            n = len(rows(out)) if out.exists() else 0
            if n >= 2 and client.processing(workers=[victim]).get(victim):
                procs[1].send_signal(signal.SIGKILL)
                killed = True
            time.sleep(0.02)
        assert killed, "the sweep ended before w0 could be killed mid-run"
        assert sweep_proc.wait(timeout=300) == 0
        assert procs[1].wait(timeout=10) == -signal.SIGKILL
        client.close()
    finally:
        for p in procs:
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()

    local = tmp_path / "local.csv"
    subprocess.run([sys.executable, str(ROOT / "scripts" / "sweep.py"), *grid, "--jobs", "2", "--out", str(local)],
                   check=True, timeout=300, cwd=ROOT)
    got, want = _sorted_rows(out), _sorted_rows(local)
    assert len({r["run_id"] for r in rows(out)}) == len(rows(out)) == 16, "a row arrived twice or not at all"
    assert got == want


def test_dask_preflight_names_the_workers_that_miss_the_checkout(tmp_path):
    """The workers check the paths themselves (here a master that exists on no worker)."""
    pytest.importorskip("distributed")
    opts = {"master": str(tmp_path / "no-master"), "system": str(sweep.SYSTEM), "root": str(ROOT), "stop_time": 1.0,
            "ssv": [str(tmp_path / "no.ssv")], "sets": [], "run_timeout": 5.0}
    with pytest.raises(SystemExit) as e:
        sweep.execute(sweep.make_runs([], 1), opts, 1, "local:1", None, lambda run, row: None)
    msg = str(e.value)
    assert "pre-flight check failed" in msg and "no executable master at" in msg and "no.ssv" in msg
    assert "tcp://127.0.0.1:" in msg, msg
