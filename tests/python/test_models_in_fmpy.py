"""Model-level facts checked in FMPy, the way a user would see them."""
import numpy as np
from fmpy import read_model_description, simulate_fmu

from conftest import fmu_path


def test_aircraft_default_experiment_flies_steady_level_flight():
    path = str(fmu_path("Aircraft"))
    md = read_model_description(path)
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    res = simulate_fmu(path, output=["h", "V_k", "chi", "T_cmd"])
    assert res["time"][-1] == float(md.defaultExperiment.stopTime)
    # Trimmed at initialization: a constant command holds the initial height and speed.
    assert np.max(np.abs(res["h"] - start["h0"])) < 0.01
    assert np.max(np.abs(res["V_k"] - start["V_k0"])) < 0.01
    assert np.max(np.abs(res["chi"] - start["chi0"])) < 1e-3


def test_channel_delays_a_signal_in_fmpy():
    path = str(fmu_path("Channel"))
    signal = np.array([(0.0, 0.0), (10.0, 10.0)], dtype=[("time", np.float64), ("in_x", np.float64)])
    res = simulate_fmu(path, start_values={"delay": 0.5}, input=signal, stop_time=5.0,
                       output_interval=0.01, output=["out_x", "t_sent", "age"])
    late = res[res["time"] > 1.0]
    # The held packet is the input as it was at its send time, at least 0.5 s old.
    assert np.allclose(late["out_x"], late["t_sent"], atol=1e-9)
    assert np.all(late["age"] >= 0.5 - 1e-9)
    assert np.all(late["age"] < 0.5 + 0.01 + 0.02 + 1e-9)
