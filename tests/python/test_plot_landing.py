"""scripts/plot_landing.py: the title from the run's parameters, the touchdown verdict, the PNG."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import plot_landing  # noqa: E402


def master():
    p = pathlib.Path(os.environ.get("LANDING_MASTER", ROOT / "target" / "release" / "landing-master"))
    if not p.exists():
        pytest.fail(f"{p} is missing: cargo build --release -p landing-master (or set LANDING_MASTER)")
    return p


def run_records():
    """The --record flags of scripts/run (the plot needs those columns)."""
    return re.findall(r"--record \S+", (ROOT / "scripts" / "run").read_text())


def landing(tmp_path, *sets):
    csv = tmp_path / "landing.csv"
    args = [str(master()), str(ROOT / "fmus" / "Landing.ssp"), "--stop-time", "150",
            "--stop-when", "ugv.landed", "--stop-when", "ugv.crashed", "--output-file", str(csv)]
    for r in run_records():
        args += r.split()
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True)
    return csv


def test_default_landing_title_verdict_and_png(tmp_path):
    csv = landing(tmp_path)
    col = plot_landing.read_csv(csv)
    assert plot_landing.title(col) == "Landing: 0.5 s one-way delay, TDPA on, turbulence none (seed 1)"
    t_td, text = plot_landing.verdict(col)
    assert t_td == pytest.approx(43.42, abs=0.01)
    assert text.startswith("touchdown at t = 43.42 s, within limits: |dx| 0.0476 <= ")
    png = tmp_path / "landing.png"
    plot_landing.main(str(csv), str(png))
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_failed_limit_is_named_and_the_parameters_are_in_the_title(tmp_path):
    # A 1 cm window: this touchdown is 0.022 m from the centre along the car.
    csv = landing(tmp_path, "ugv.dx_td_max=0.01", "aircraft.turbulence=1", "aircraft.turb_seed=7",
                  "link_ga.delay=0.4")
    col = plot_landing.read_csv(csv)
    assert plot_landing.title(col) == (
        "Landing: one-way delays 0.5 s (air to ground), 0.4 s (ground to air), TDPA on, "
        "turbulence light (seed 7)")
    _, text = plot_landing.verdict(col)
    assert re.fullmatch(r"touchdown at t = [0-9.]+ s, outside the landing limits: \|dx\| [0-9.]+ > 0.01 m", text), text


def test_missing_columns_are_a_clear_error(tmp_path):
    csv = tmp_path / "bare.csv"
    csv.write_text("time,ugv.x\n0,1\n")
    with pytest.raises(SystemExit, match="lacks the columns link_ag.delay"):
        plot_landing.read_csv(csv)
