"""The FMI Cross-Check references in cross-check/: current, valid for FMPy's validator, and reproduced by
FMPy's run of each FMU within the stated tolerance (scripts/cross_check.py)."""
import filecmp
import pathlib
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import cross_check  # noqa: E402
import landing_runs  # noqa: E402

# FMPy 0.3.32's validate_signal imports scipy.ndimage.filters, deprecated in SciPy 1.x.
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    if landing_runs.missing():
        pytest.fail(landing_runs.missing())
    out = tmp_path_factory.mktemp("xc")
    cross_check.generate(out)
    return out


def test_checked_in_references_are_current(tree):
    for m in cross_check.MODELS:
        ours, kept = cross_check.model_dir(tree, m), cross_check.model_dir(ROOT / "cross-check", m)
        for suffix in ["_in.csv", "_ref.csv", "_ref.opt"]:
            assert filecmp.cmp(ours / f"{m}{suffix}", kept / f"{m}{suffix}", shallow=False), (
                f"{kept / (m + suffix)} differs from a fresh run: regenerate with "
                f"`.venv/bin/python scripts/cross_check.py generate` and review the change")
        assert (ours / "ReadMe.md").read_text() == (kept / "ReadMe.md").read_text()


def test_tree_validates_and_fmpy_reproduces_the_references(tree):
    assert cross_check.check(tree) == []


def test_a_wrong_reference_is_found(tree, tmp_path):
    bad = tmp_path / "bad"
    shutil.copytree(tree, bad)
    ref = cross_check.model_dir(bad, "Aircraft") / "Aircraft_ref.csv"
    lines = ref.read_text().splitlines()
    # Raise the height column (h, the 4th) by 1 mm in one row: far above the tolerance.
    cells = lines[400].split(",")
    cells[3] = repr(float(cells[3]) + 1e-3)
    lines[400] = ",".join(cells)
    ref.write_text("\n".join(lines) + "\n")
    problems = cross_check.check(bad)
    assert len(problems) == 1 and "Aircraft" in problems[0] and " h" in problems[0], problems


def test_a_column_the_fmu_lacks_is_found_by_fmpys_validator(tree, tmp_path):
    bad = tmp_path / "bad"
    shutil.copytree(tree, bad)
    inp = cross_check.model_dir(bad, "Ugv") / "Ugv_in.csv"
    text = inp.read_text()
    inp.write_text(text.replace("V_k_des", "V_des", 1))
    problems = cross_check.validate(bad)
    assert any("Variable 'V_des' does not exist" in p for p in problems), problems


def test_the_master_refuses_such_an_input_file(tree, tmp_path):
    d = cross_check.model_dir(tree, "Ugv")
    bad = tmp_path / "Ugv_in.csv"
    bad.write_text((d / "Ugv_in.csv").read_text().replace("V_k_des", "V_des", 1))
    p = subprocess.run([str(landing_runs.master_path()), str(d / "Ugv.fmu"), "--input-file", str(bad),
                        "--stop-time", "1"], capture_output=True, text=True)
    assert p.returncode == 1
    assert "column 'V_des'" in p.stderr and "no variable 'V_des'" in p.stderr, p.stderr
