"""scripts/safety_maps.py: the study's plan (1,000 runs by default), the per-cell landed fraction and
Wilson interval, the documents it writes, and a quick study end to end through scripts/sweep.py."""
import csv
import importlib.util
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
spec = importlib.util.spec_from_file_location("safety_maps", ROOT / "scripts" / "safety_maps.py")
maps = importlib.util.module_from_spec(spec)
spec.loader.exec_module(maps)
import sweep  # noqa: E402


def n_runs(plan):
    return sum(len(sweep.make_runs(sweep.parse_grid(grid[1::2]), n)) for _, grid, n, _ in plan)


def test_the_default_study_is_1000_runs_over_both_maps():
    plan = maps.study_plan(15, 13)
    assert n_runs(plan) == 1000
    assert [name for name, *_ in plan] == ["delay_loss", "delay_turbulence0", "delay_turbulence"]
    assert n_runs(maps.study_plan(1, 1, quick=True)) == 16


def row(delay, on, loss, outcome, t=""):
    return {"delay": delay, "tdpa_on": on, "loss": loss, "turbulence": "1", "outcome": outcome, "landing_time": t}


def test_cells_count_landings_within_limits_only():
    rows = [row("0.1", "true", "0", "landed", "40"), row("0.1", "true", "0", "landed", "42"),
            row("0.1", "true", "0", "touchdown outside the limits"), row("0.1", "true", "0", "timeout"),
            row("0.1", "false", "0", "crashed")]
    c = maps.cells(rows, "delay", "loss")
    on = c[("true", "0", "0.1")]
    assert (on["k"], on["n"], on["times"]) == (2, 4, [40.0, 42.0])
    assert (on["lo"], on["hi"]) == pytest.approx(maps.wilson(2, 4))
    assert on["outcomes"] == {"landed": 2, "touchdown outside the limits": 1, "timeout": 1}
    assert c[("false", "0", "0.1")]["k"] == 0


def test_documents_and_figures_are_written(tmp_path):
    loss = [row(d, on, l, "landed" if on == "true" else "no touchdown", "45" if on == "true" else "")
            for d in maps.DELAYS for l in maps.LOSSES for on in maps.TDPA]
    turb = [{**row(d, on, "0", "landed", "44"), "turbulence": t} for d in maps.DELAYS for t in maps.TURBULENCE
            for on in maps.TDPA]
    maps.write_docs(tmp_path, loss, turb, 12.0, len(loss) + len(turb), "cmd", "--jobs 2")
    md = (tmp_path / "safety_maps.md").read_text()
    assert "1/1 [0.21, 1.00]" in md and "0/1 [0.00, 0.79]" in md
    assert "80 runs in 12 s" in md
    for f in ["safety_delay_loss.png", "safety_delay_turbulence.png", "landing_times.png"]:
        assert (tmp_path / "figures" / f).stat().st_size > 10_000


def test_quick_study_end_to_end(tmp_path):
    assert maps.main(["--quick", "--out", str(tmp_path), "--no-progress"]) == 0
    with open(tmp_path / "delay_loss.csv") as f:
        loss = list(csv.DictReader(f))
    assert len(loss) == 8 and {r["loss"] for r in loss} == {"0", "0.4"}
    assert all(r["outcome"] in ("landed", "touchdown outside the limits", "crashed", "no touchdown") for r in loss)
    # TDPA on at 0.1 s, light turbulence, no loss: the reference landing.
    (ref,) = [r for r in loss if r["delay"] == "0.1" and r["loss"] == "0" and r["tdpa_on"] == "true"]
    assert ref["outcome"] == "landed"


def test_a_study_of_another_build_is_refused_and_fresh_starts_over(tmp_path):
    """The study always resumes; rows whose fingerprint differs stop it with the reason, and --fresh
    removes them and runs the study again."""
    assert maps.main(["--quick", "--out", str(tmp_path), "--no-progress"]) == 0
    fp = tmp_path / "delay_loss.csv.fingerprint.json"
    fp.write_text(fp.read_text().replace('"stop_time"', '"stop_time_of_another_build"'))
    with pytest.raises(SystemExit, match="different stop_time"):
        maps.main(["--quick", "--out", str(tmp_path), "--no-progress"])
    assert maps.main(["--quick", "--out", str(tmp_path), "--no-progress", "--fresh"]) == 0
    with open(tmp_path / "delay_loss.csv") as f:
        assert len(list(csv.DictReader(f))) == 8
