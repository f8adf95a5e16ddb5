"""Every packaged FMU in FMPy (validate, simulate the default experiment, raw C ABI logger checks)
and in libcosim (load, connect, step)."""
import ctypes
import pathlib
import tempfile
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import fmu_ids, fmu_path

IDS = fmu_ids()


@pytest.mark.parametrize("fmu_id", IDS)
def test_fmpy_validate_finds_no_problem(fmu_id):
    problems = validate_fmu(str(fmu_path(fmu_id)))
    assert problems == [], problems


@pytest.mark.parametrize("fmu_id", IDS)
def test_every_variable_has_a_description_and_every_real_a_unit(fmu_id):
    md = read_model_description(str(fmu_path(fmu_id)))
    for v in md.modelVariables:
        assert v.description, f"{v.name} has no description"
        if v.type == "Real":
            assert v.unit, f"{v.name} has no unit"


@pytest.mark.parametrize("fmu_id", IDS)
def test_fmpy_simulates_the_default_experiment(fmu_id):
    md = read_model_description(str(fmu_path(fmu_id)))
    de = md.defaultExperiment
    res = simulate_fmu(str(fmu_path(fmu_id)), fmi_type="CoSimulation", validate=True)
    assert res["time"][0] == pytest.approx(float(de.startTime))
    assert res["time"][-1] == pytest.approx(float(de.stopTime))
    for name in res.dtype.names:
        col = res[name]
        if col.dtype.kind == "f":
            assert np.all(np.isfinite(col)), name


@pytest.mark.parametrize("fmu_id", IDS)
def test_libcosim_loads_connects_and_steps(fmu_id):
    from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    md = read_model_description(str(fmu_path(fmu_id)))
    step = float(md.defaultExperiment.stepSize)
    ex = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    a = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path(fmu_id)), instance_name="a"))
    b = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path(fmu_id)), instance_name="b"))
    assert a >= 0 and b >= 0
    variables = ex.slave_variables(a)
    reals = [v for v in variables if v.type == CosimVariableType.REAL.value]
    outs = [v for v in reals if v.causality == CosimVariableCausality.OUTPUT.value]
    ins = [v for v in reals if v.causality == CosimVariableCausality.INPUT.value]
    assert outs, "the FMU has Real outputs"
    if ins:
        # Wire a's first Real output to b's first Real input, the way a system file would.
        assert ex.connect_real_variables(a, outs[0].reference, b, ins[0].reference) == 0
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    assert ex.simulate_until(target_time=int(round(100 * step * 1e9)))
    status = ex.status()
    assert status.current_time == int(round(100 * step * 1e9))
    values = obs.last_real_values(slave_index=b, variable_references=[v.reference for v in outs])
    assert all(np.isfinite(values)), values
    if ins:
        fed = obs.last_real_values(slave_index=b, variable_references=[ins[0].reference])[0]
        assert np.isfinite(fed)


# ---- raw C ABI: the logger gets the caller's componentEnvironment, a copy of the instance name,
# ---- a declared non-NULL category, and a message whose '%' are escaped for printf.

LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)
STEP_FINISHED = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int)


class Callbacks(ctypes.Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ctypes.c_void_p),
        ("freeMemory", ctypes.c_void_p),
        ("stepFinished", ctypes.c_void_p),
        ("componentEnvironment", ctypes.c_void_p),
    ]


@pytest.mark.parametrize("fmu_id", IDS)
def test_logger_contract_through_the_raw_c_abi(fmu_id):
    md = read_model_description(str(fmu_path(fmu_id)))
    categories = {c.name for c in md.logCategories}
    with tempfile.TemporaryDirectory() as d:
        with zipfile.ZipFile(fmu_path(fmu_id)) as z:
            z.extractall(d)
        lib = ctypes.CDLL(str(pathlib.Path(d) / "binaries" / "linux64" / f"{fmu_id}.so"))
        records = []

        def log(env, name, status, category, message):
            records.append((env, name, status, category, message))

        cb_log = LOGGER(log)
        env = ctypes.c_void_p(0xDEADBEEF)
        cbs = Callbacks(cb_log, None, None, None, env)
        lib.fmi2Instantiate.restype = ctypes.c_void_p
        lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                        ctypes.POINTER(Callbacks), ctypes.c_int, ctypes.c_int]
        name = ctypes.create_string_buffer(b"raw instance")
        c = lib.fmi2Instantiate(name, 1, md.guid.encode(), pathlib.Path(d, "resources").as_uri().encode(),
                                ctypes.byref(cbs), 0, 1)
        assert c
        # Overwrite the caller's buffer: the FMU must have copied the name.
        ctypes.memset(name, ord("X"), 12)
        lib.fmi2SetDebugLogging.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_size_t,
                                            ctypes.POINTER(ctypes.c_char_p)]
        cats = (ctypes.c_char_p * 1)(b"100% bogus")
        assert lib.fmi2SetDebugLogging(c, 1, 1, cats) == 3
        lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        assert lib.fmi2DoStep(c, 0.0, 0.1, 1) == 3
        lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
        lib.fmi2FreeInstance(c)
    assert records, "the FMU logged its errors"
    for env_, name_, status, category, message in records:
        assert env_ == 0xDEADBEEF, "componentEnvironment is passed back"
        assert name_ == b"raw instance", "the instance name was copied"
        assert category is not None and category.decode() in categories
    errors = [m.decode() for (_, _, s, _, m) in records if s == 3]
    assert any("unknown log category \"100%% bogus\"" in m for m in errors), errors
    assert any("fmi2DoStep: Illegal call sequence" in m for m in errors), errors
    for m in (r[4].decode() for r in records):
        assert "%" not in m.replace("%%", ""), f"unescaped % in {m!r}"
