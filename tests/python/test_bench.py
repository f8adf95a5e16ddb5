"""scripts/bench.py --quick runs and writes every section's ratios.

Not a timed test: it checks that each benchmark ran and produced finite positive ratios, never how
fast anything was (the machine may be busy). It fails when a section or one of its ratios is missing.
The baseline section (6) may be skipped in quick mode only when no cached baseline build exists,
and then it must say so.
"""
import json
import math
import subprocess
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import bench  # noqa: E402

# Every section and the ratios it must report.
EXPECTED = {
    "1 master vs floor": ["master_over_floor", "master_over_floor_clock_corrected",
                          "master_over_floor_with_observer_reads", "profiled_run_wall_over_its_floor",
                          "master_over_floor_paired_median"],
    "2 libcosim": ["libcosim_1worker_over_master", "libcosim_default_over_master",
                   "libcosim_default_one_core_over_master"],
    "3 FMPy": ["master_rtf_over_fmpy_rtf"],
    "4 sweep": ["sweep_speedup_2_over_1"],
    "5 memory": ["sweep_rss_end_over_100", "sweep_rss_late_over_100"],
    "6 FMUs vs baseline": ["aircraft_speedup", "channel_speedup", "tdpa_speedup", "ugv_speedup",
                           "landing_rtf_speedup"],
}


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    for need in (bench.MASTER, bench.SSP):
        if not need.exists():
            pytest.fail(f"{need} is missing: cargo build --release -p landing-master and scripts/package")
    out = tmp_path_factory.mktemp("bench") / "bench.json"
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "bench.py"), "--quick", "--out", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(out.read_text()), proc.stdout


def positive(x):
    return isinstance(x, (int, float)) and math.isfinite(x) and x > 0


def test_every_section_reports_finite_positive_ratios(report):
    data, stdout = report
    assert set(data["sections"]) == set(EXPECTED), sorted(data["sections"])
    for name, keys in EXPECTED.items():
        sec = data["sections"][name]
        if name == "6 FMUs vs baseline" and not bench.baseline_ready():
            assert "skipped" in sec and sec["skipped"], sec
            assert "skipped" in stdout, stdout
            continue
        assert "skipped" not in sec, f"{name} was skipped: {sec.get('skipped')}"
        for k in keys:
            assert k in sec["ratios"], f"{name}: no ratio {k}"
            assert positive(sec["ratios"][k]), f"{name}: {k} = {sec['ratios'][k]!r}"
            assert data["ratios"][k] == sec["ratios"][k]
            assert k in stdout, f"{k} is not in the printed table"


def test_the_floor_section_has_per_instance_shares(report):
    data, _ = report
    sec = data["sections"]["1 master vs floor"]
    shares = sec["floor_shares"]
    for inst in ["aircraft", "ugv", "link_ag", "link_ga", "tdpa_a", "tdpa_g"]:
        assert positive(shares[f"do_step {inst}"]), shares
    assert sum(shares.values()) == pytest.approx(1.0)
    assert 0 < sec["floor_s"] <= sec["profiled_wall_s"]


def test_the_machine_is_named(report):
    data, stdout = report
    assert data["machine"]["cores"] >= 1 and data["machine"]["cpu"]
    assert "machine:" in stdout
