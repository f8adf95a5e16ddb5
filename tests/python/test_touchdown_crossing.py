"""scripts/touchdown_crossing.py: the level-crossing weighting against closed forms, a short study (three
runs) whose prediction and observation are both fractions, and a short hold whose climb-rate spread is
that of a flying aircraft. About 3 s."""
import importlib.util
import math
import sys

import pytest

from conftest import ROOT

spec = importlib.util.spec_from_file_location("touchdown_crossing", ROOT / "scripts" / "touchdown_crossing.py")
crossing = importlib.util.module_from_spec(spec)
sys.modules["touchdown_crossing"] = crossing
spec.loader.exec_module(crossing)


def test_gaussian_fraction_is_rayleigh_at_zero_mean():
    # mu = 0: the crossing speed is Rayleigh, P(v > L) = exp(-L^2 / (2 sigma^2)).
    for sigma in (0.15, 0.2, 0.25):
        assert abs(crossing.gaussian_fraction(0.0, sigma, 0.5) - math.exp(-0.125 / sigma**2)) < 1e-4
    # A larger mean sink crosses faster.
    assert crossing.gaussian_fraction(0.1, 0.2, 0.5) > crossing.gaussian_fraction(0.0, 0.2, 0.5)


def test_sample_weighting():
    # Samples 0.2 and 0.6 (and an upward one, which never crosses): weights 0.2 and 0.6.
    assert abs(crossing.crossing_fraction([0.2, 0.6, -0.3], 0.5) - 0.75) < 1e-12
    assert crossing.crossing_median([0.2, 0.6, -0.3]) == 0.6
    # Weights 0.1, 0.2, 0.4: half the weight (0.35) is reached at 0.4.
    assert crossing.crossing_median([0.4, 0.1, 0.2]) == 0.4
    assert crossing.crossing_median([0.1, 0.2, 0.3, 0.4, 2.0]) == 2.0
    assert math.isnan(crossing.crossing_fraction([-0.1], 0.5))


def test_short_study_and_hold():
    res = crossing.study(3, seed0=7)
    assert res["failed"] == 0 and res["touchdowns"] == 3 and res["samples"] > 0
    # Three light-turbulence touchdowns within the limits sink at 0.05-0.5 m/s; the crossing density
    # of their near-surface samples has its median in the same range.
    assert 0.05 < res["observed_median"] < 0.5 and 0.05 < res["predicted_median"] < 0.5, res
    h = crossing.hold([13], hold_time=6.0)
    assert h["held"] == 1 and h["failed"] == 0 and 0.05 < h["sd"] < 0.5, h
    # A hold too short to measure is refused before any run.
    with pytest.raises(SystemExit):
        crossing.main(["--hold", "--seeds", "13", "--hold-time", "4"])
