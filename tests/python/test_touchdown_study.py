"""scripts/touchdown_study.py: a short study (three runs of the light-turbulence cell) reports each run's
outcome, the success count and a Wilson interval that contains the observed rate; the Markdown names
the counts; parameter sets by name or path, several in turn, and a missing one is an error before any
run. About 4 s."""
import importlib.util
import sys

from conftest import ROOT

spec = importlib.util.spec_from_file_location("touchdown_study", ROOT / "scripts" / "touchdown_study.py")
study = importlib.util.module_from_spec(spec)
sys.modules["touchdown_study"] = study
spec.loader.exec_module(study)


def test_wilson_interval():
    lo, hi = study.wilson(190, 207)
    assert abs(lo - 0.8724) < 1e-4 and abs(hi - 0.9481) < 1e-4
    assert study.wilson(0, 10)[0] == 0.0 and study.wilson(10, 10)[1] == 1.0


def test_seed_designs():
    # Independent: every run its own gust history; paired: one per cycle of delays.
    assert study.seeds(5, 1001, 2, "independent") == [1001, 1002, 1003, 1004, 1005]
    assert study.seeds(5, 1001, 2, "paired") == [1001, 1001, 1002, 1002, 1003]


def test_short_study(tmp_path):
    md = tmp_path / "study.md"
    rc = study.main(["--runs", "3", "--delays", "0.1,0.5,0.9", "--seed0", "7", "--markdown", str(md)])
    assert rc == 0
    text = md.read_text()
    assert "successes:" in text and "Wilson 95 % interval" in text
    res = study.study(3, 7, None, [0.1, 0.5, 0.9])
    assert [r["seed"] for r in res["rows"]] == [7, 8, 9] and res["design"] == "independent"
    assert res["runs"] == 3 and sum(res["outcomes"].values()) == 3
    lo, hi = res["wilson95"]
    assert lo <= res["rate"] <= hi
    for r in res["rows"]:
        assert r["outcome"] in ("landed", "landed after more than one retry", "touchdown outside the limits",
                                "crashed", "no touchdown")
        assert r["success"] == (r["outcome"] == "landed")


def test_parameter_sets_by_name_or_path_and_in_turn(capsys):
    # By name (the packaged set) and by path give the same set; several apply in turn.
    assert study.resolve_ssv("fig9.ssv") == str(study.LANDING / "fig9.ssv")
    path = str(ROOT / "fmus" / "landing" / "fig9.ssv")
    assert study.resolve_ssv(path) == path
    res = study.study(1, 7, ["fig9.ssv", "landing22.ssv"], [0.5])
    assert res["ssv"] == "fig9.ssv + landing22.ssv"
    assert res["rows"][0]["outcome"] != "error", res["rows"][0]
    # A missing set stops with a clear message before any run.
    try:
        study.main(["--runs", "1", "--ssv", "no_such_set.ssv"])
    except SystemExit as e:
        assert e.code == 2
    else:
        raise AssertionError("a missing parameter set was accepted")
    assert "no_such_set.ssv: no such file" in capsys.readouterr().err
