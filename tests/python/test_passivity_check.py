"""scripts/passivity_check.py: on a real TDPA-on run (the default landing, 0.5 s one-way delay, 40 s)
the offline recomputation passes and agrees with the FMU's own `margin` output; a CSV whose applied
effort is scaled up fails; a wrong link delay is caught; a missing column is a clear input error. One
40 s run of the master, a few seconds in all."""
import csv
import importlib.util
import json
import sys

import pytest

from conftest import ROOT

spec = importlib.util.spec_from_file_location("passivity_check", ROOT / "scripts" / "passivity_check.py")
passivity_check = importlib.util.module_from_spec(spec)
sys.modules["passivity_check"] = passivity_check
spec.loader.exec_module(passivity_check)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """The default landing (fmus/Landing.ssp: 0.5 s delay, TDPA on), 40 s, checked by --run."""
    if not passivity_check.master_path().exists():
        pytest.fail(f"{passivity_check.master_path()} is missing: cargo build --release -p landing-master")
    if not passivity_check.SYSTEM.exists():
        pytest.fail(f"{passivity_check.SYSTEM} is missing: run scripts/package first (scripts/test does)")
    d = tmp_path_factory.mktemp("passivity")
    out_csv, out_json = d / "run.csv", d / "report.json"
    rc = passivity_check.main(["--run", "--stop-time", "40", "--csv", str(out_csv), "--json", str(out_json)])
    return rc, out_csv, json.loads(out_json.read_text())


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def params(rep, path, drop=()):
    """The run's parameters (the report of --run holds them) as a --params-json file."""
    path.write_text(json.dumps({k: v for k, v in rep["parameters"].items() if k not in drop}))
    return str(path)


def write(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def check_doctored(run, tmp_path, capsys, name, columns, factor):
    """The run's CSV with `columns` multiplied by `factor`, checked: (exit status, JSON report)."""
    _, out_csv, rep = run
    header, rows = read(out_csv)
    cols = [header.index(c) for c in columns]
    for row in rows:
        for i in cols:
            row[i] = repr(factor * float(row[i]))
    bad, out_json = tmp_path / f"{name}.csv", tmp_path / f"{name}.json"
    write(bad, header, rows)
    pj = params(rep, tmp_path / "params.json")
    capsys.readouterr()
    rc = passivity_check.main([str(bad), "--params-json", pj, "--json", str(out_json)])
    return rc, json.loads(out_json.read_text())


def test_a_real_tdpa_on_run_passes_and_agrees_with_the_fmu(run):
    rc, out_csv, rep = run
    assert rc == 0 and rep["passed"]
    assert rep["step"] == 0.01 and rep["rows"] == 4001
    assert [r["tdpn"] for r in rep["tdpns"]] == ["g->a", "a->g"]
    for r in rep["tdpns"]:
        assert r["judged_steps"] == 4000, r  # TDPA on from the start, one epoch
        assert r["delay"] == 0.5 and r["ideal_channel"]
        assert r["verdict_margin"] >= -1e-6, r
        # The offline margin is the FMU's own margin (one row later) to rounding ...
        assert r["fmu_margin_compared"] == 3999
        assert r["fmu_margin_max_diff"] <= 1e-6, r
        # ... and the producer's e_in carried over the 0.5 s link is the consumer's held E_in.
        assert r["shift_max_diff"] <= 1e-6, r
        # The credit side: the consumer's packet carries its applied effort, and the producer's e_in is
        # eq. 6 on what it received.
        assert r["packet_effort_compared"] >= 3990 and r["packet_effort_max_diff"] <= 1e-9, r
        assert r["producer_e_in_max_diff"] <= 1e-6, r
        f = r["final"]
        assert f["margin"] == pytest.approx(f["E_in_received"] + f["E0"] - f["E_out_applied"], abs=1e-9)
    # The ground vehicle really consumed energy from its TDPN in these 40 s: the check is not vacuous.
    g = rep["tdpns"][1]
    assert g["final"]["E_out_applied"] > 1.0 and g["min_margin_after_first_output"] is not None


def test_an_applied_effort_scaled_up_fails(run, tmp_path, capsys):
    # Ten times the ground vehicle's applied effort: ten times the output energy of its port, more than
    # the input energy it received (at the end the received energy is about 3 times the output).
    g = run[2]["tdpns"][1]["final"]
    assert g["E_in_received"] + g["E0"] < 10 * g["E_out_applied"]
    cols = ["ugv.f_est_applied", "ugv.f_lat_est_applied"]
    rc, res = check_doctored(run, tmp_path, capsys, "doctored", cols, 10)
    assert rc == 1
    printed = capsys.readouterr().out
    assert printed.rstrip().endswith("FAIL")
    ga, ag = res["tdpns"]
    assert ga["passed"], "the aircraft's TDPN was not touched"
    assert not ag["passed"] and ag["verdict_margin"] < -1.0
    assert any(m.startswith("margin") for m in ag["failures"])
    # The FMU's margin was computed with the true effort: the disagreement is reported too.
    assert ag["fmu_margin_max_diff"] > 1.0


def test_a_packet_effort_other_than_the_applied_one_fails(run, tmp_path, capsys):
    # The aircraft's packet says 20 % more effort than the aircraft applied (a predicted effort with a
    # model error would): the ground's input energy would be credited on it.
    cols = [f"tdpa_a.{k}" for k in ("f_sent", "fx_sent", "fy_sent")]
    rc, res = check_doctored(run, tmp_path, capsys, "packet", cols, 1.2)
    assert rc == 1
    ga, ag = res["tdpns"]
    assert ag["passed"], "the ground's TDPN was not touched"
    assert not ga["passed"] and ga["packet_effort_max_diff"] > 1.0
    assert any("packet effort differs" in m for m in ga["failures"]), ga["failures"]


def test_a_producer_input_energy_other_than_eq_6_fails(run, tmp_path, capsys):
    rc, res = check_doctored(run, tmp_path, capsys, "e_in", ["tdpa_g.e_in"], 1.1)
    assert rc == 1
    ga, ag = res["tdpns"]
    assert ga["producer_e_in_max_diff"] > 1e-3
    assert any("differs from eq. 6" in m for m in ga["failures"]), ga["failures"]


def test_deviation_mode_pairs_the_applied_effort_with_the_trim_of_its_step(tmp_path):
    # effort_mode = 1: the effort is the deviation from the vehicle's trim, which varies along the run.
    out_json = tmp_path / "dev.json"
    rc = passivity_check.main(["--run", "--stop-time", "40", "--set", "tdpa_a.effort_mode=1", "--set",
                               "tdpa_g.effort_mode=1", "--json", str(out_json)])
    rep = json.loads(out_json.read_text())
    assert rc == 0 and rep["passed"], rep
    for r in rep["tdpns"]:
        assert r["fmu_margin_compared"] == 3999 and r["fmu_margin_max_diff"] <= 1e-6, r
        assert r["packet_effort_max_diff"] <= 1e-9 and r["producer_e_in_max_diff"] <= 1e-6, r


def test_a_wrong_link_delay_is_caught_by_the_shifted_input_energy(run, tmp_path, capsys):
    _, out_csv, rep = run
    pj = params(rep, tmp_path / "params.json")
    assert passivity_check.main([str(out_csv), "--params-json", pj]) == 0
    assert passivity_check.main([str(out_csv), "--params-json", pj, "--delay-ag", "0.48"]) == 1
    assert "shifted tdpa_a.e_in disagrees with tdpa_g.E_in" in capsys.readouterr().out


def test_a_missing_column_is_bad_input(run, tmp_path, capsys):
    _, out_csv, rep = run
    header, rows = read(out_csv)
    i = header.index("tdpa_g.margin")
    write(tmp_path / "cut.csv", header[:i] + header[i + 1:], [r[:i] + r[i + 1:] for r in rows])
    capsys.readouterr()
    assert passivity_check.main([str(tmp_path / "cut.csv")]) == 2
    err = capsys.readouterr().err
    assert "missing column tdpa_g.margin" in err and "--record tdpa_g.margin" in err
    # A parameter that is neither recorded nor given is bad input as well, named with its flag.
    i = header.index("link_ag.delay")
    write(tmp_path / "nodelay.csv", header[:i] + header[i + 1:], [r[:i] + r[i + 1:] for r in rows])
    pj = params(rep, tmp_path / "params.json", drop=("link_ag.delay",))
    assert passivity_check.main([str(tmp_path / "nodelay.csv"), "--params-json", pj]) == 2
    err = capsys.readouterr().err
    assert "link_ag.delay" in err and "--record link_ag.delay" in err and "--delay-ag" in err
    assert passivity_check.main([str(tmp_path / "nodelay.csv"), "--params-json", pj, "--delay", "0.5"]) == 0
