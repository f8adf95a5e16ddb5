"""scripts/delay_margin.py: the no-TDPA lateral loop at the default gains is stable at 0.3 s one-way
delay and unstable (a bounded limit cycle of metres) at 1.4 s; the JSON has the result fields; a
master failure is reported. Three 120 s runs of the master, about 2 s."""
import importlib.util
import json
import sys

import pytest

from conftest import ROOT

spec = importlib.util.spec_from_file_location("delay_margin", ROOT / "scripts" / "delay_margin.py")
delay_margin = importlib.util.module_from_spec(spec)
sys.modules["delay_margin"] = delay_margin
spec.loader.exec_module(delay_margin)


@pytest.fixture(autouse=True)
def master_exists():
    if not delay_margin.master_path().exists():
        pytest.fail(f"{delay_margin.master_path()} is missing: cargo build --release -p landing-master")


def test_delay_grid():
    assert delay_margin.parse_delays("0.05:0.2:0.05") == [0.05, 0.1, 0.15, 0.2]
    assert delay_margin.parse_delays("1.4,0.3") == [0.3, 1.4]
    with pytest.raises(ValueError, match="step > 0"):
        delay_margin.parse_delays("1:0:0.1")
    with pytest.raises(ValueError, match="set by the scan"):
        delay_margin.check_sets(["link_ga.delay=0.2"])


def test_lateral_stable_at_small_delay_unstable_at_large(tmp_path, capsys):
    out = tmp_path / "margin.json"
    assert delay_margin.main(["--axis", "y", "--delays", "0.3,1.4", "--jobs", "2", "--json", str(out)]) == 0
    res = json.loads(out.read_text())
    y = res["axes"]["y"]
    assert set(res["axes"]) == {"y"} and res["delays"] == [0.3, 1.4]
    assert {"first_unstable", "amplitude_at_first_unstable", "all_stable", "runs"} <= set(y)
    small, large = y["runs"]
    assert {"margin", "stable_but_growing"} <= set(y) and y["stable_but_growing"] == []
    assert {"delay", "peak_x", "peak_y", "stable", "growth", "wall_s"} <= set(small)
    assert small["delay"] == 0.3 and small["stable"] and small["peak_y"] < 1e-3
    assert large["delay"] == 1.4 and not large["stable"] and large["peak_y"] > 1.0
    assert 0.8 < large["growth"] < 1.25, "a saturated limit cycle, neither decaying nor growing"
    assert y["margin"] == 0.3 and y["first_unstable"] == 1.4 and not y["all_stable"]
    assert y["amplitude_at_first_unstable"] == large["peak_y"]
    assert res["system_margin"] == 0.3
    printed = capsys.readouterr().out
    assert "| 0.3 |" in printed and "y margin 0.3 s, first unstable 1.4 s" in printed


def test_master_failure_is_an_error(capsys):
    assert delay_margin.main(["--axis", "x", "--delays", "0.3", "--set", "tdpa_a.no_such_variable=1"]) == 1
    err = capsys.readouterr().err
    assert "landing-master failed" in err and "no_such_variable" in err
