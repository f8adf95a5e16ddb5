"""scripts/fidelity.py: at 0.1 s one-way delay in still air both the TDPA-off and the TDPA-on landing
land, T0 is the TDPA-off time, the TDPA-on run stays passive on the applied quantities and its
desired-speed differences are reported; the JSON holds the rows. Two landings, about 2 s."""
import importlib.util
import json
import math
import sys

from conftest import ROOT

spec = importlib.util.spec_from_file_location("fidelity", ROOT / "scripts" / "fidelity.py")
fidelity = importlib.util.module_from_spec(spec)
sys.modules["fidelity"] = fidelity
spec.loader.exec_module(fidelity)


def test_short_delay_study(tmp_path):
    out = tmp_path / "fidelity.json"
    fidelity.main(["--delays", "0.1", "--json", str(out)])
    res = json.loads(out.read_text())
    (row,) = res["rows"]
    assert row["delay"] == 0.1
    assert row["off"]["landed"] and row["on"]["landed"]
    assert res["t0"] == row["off"]["t_land"]
    assert row["on"]["min_margin_a"] >= -1e-6 and row["on"]["min_margin_g"] >= -1e-6
    assert math.isfinite(row["dv_rms_a"]) and math.isfinite(row["dv_rms_g"])
    assert row["on"]["e0_a"] > 0.0 and row["on"]["e0_g"] == 0.0
