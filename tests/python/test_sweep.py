"""scripts/sweep.py: grid parsing, seed derivation, local runs, resume, and the same runs on a Dask
LocalCluster (the workers call the master binary; the task function travels by value)."""
import csv
import importlib.util
import pathlib
import subprocess
import sys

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
    # A bad value makes the master fail: the row says why and the exit status is 1.
    bad = tmp_path / "bad.csv"
    assert sweep.main(["--grid", "link_ag.delay=-1", "--stop-time", "1", "--out", str(bad)]) == 1
    (r,) = rows(bad)
    assert r["status"] == "error" and "delay" in r["error"]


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
