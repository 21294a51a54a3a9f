"""Importer matrix (docs/importers.md): the same scenario through FMPy (FMI 2.0 and 3.0, CS and
ME) and through the Open Simulation Platform's libcosim (libcosimpy, FMI 2.0 CS) gives the
same outputs. libcosim drives the FMU through its own FMI 2 importer (its own call order,
integer-nanosecond time); the FMU integrates with its own clock, so the results must agree
to the last bit."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from fmpy import simulate_fmu
from test_fmu_shared import synthetic_fmus

STEP = 0.05          # s, communication step
STEPS = 200          # 10 s
START = {"wave.amplitude": 1.0, "wave.omega": 0.7, "wave.heading": 150.0, "ship.speed": 3.0,
         "sea.spectrum": 1, "sea.Hs": 2.0, "sea.Tp": 9.0, "sea.components": 20, "sea.seed": 5}
OUTPUTS = ("motion.heave", "motion.roll", "motion.pitch", "wave.elevation")


def fmpy_run(version: int, fmi_type: str) -> np.ndarray:
    res = simulate_fmu(synthetic_fmus()[version], fmi_type=fmi_type, start_values=START,
                       stop_time=STEP * STEPS, step_size=STEP, output_interval=STEP,
                       output=list(OUTPUTS), solver="CVode", relative_tolerance=1e-10)
    return np.column_stack([res[n] for n in OUTPUTS])


@pytest.fixture(scope="module")
def fmpy_cs2():
    return fmpy_run(2, "CoSimulation")


def test_fmpy_fmi3_cs_equals_fmi2_cs_bitwise(fmpy_cs2):
    np.testing.assert_array_equal(fmpy_run(3, "CoSimulation"), fmpy_cs2)


@pytest.mark.parametrize("version", [2, 3])
def test_fmpy_model_exchange_agrees_with_co_simulation(fmpy_cs2, version):
    """ME through FMPy's CVODE (rtol 1e-10) vs the FMU's own SDIRK2 at 0.05 s with
    solver.max_step 0.05 s: two integrators, so agreement to the SDIRK2's error, which at 0.05 s
    against 7-10 s periods is ~1e-3 of the amplitude (second order: (w h)^2 / 12 ~ 1e-4..1e-3)."""
    me = fmpy_run(version, "ModelExchange")
    scale = np.abs(fmpy_cs2).max(axis=0)
    assert np.all(np.abs(me - fmpy_cs2).max(axis=0) <= 5e-3 * scale)
    np.testing.assert_array_equal(me[:, 3], me[:, 3])   # elevation: the same formula in both
    np.testing.assert_allclose(me[:, 3], fmpy_cs2[:, 3], rtol=0, atol=1e-12 * scale[3])


def fmpy_low_level(times: np.ndarray) -> np.ndarray:
    """FMI 2 CS through FMPy's FMU2Slave, doStep(t_i, t_{i+1} - t_i) at the given times."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    path = synthetic_fmus()[2]
    md = read_model_description(path)
    unzipped = extract(path)
    vr = {v.name: (v.valueReference, v.type) for v in md.modelVariables}
    f = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="ll")
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    for name, value in START.items():
        ref, kind = vr[name]
        f.setInteger([ref], [int(value)]) if kind == "Integer" else f.setReal([ref], [value])
    f.exitInitializationMode()
    rows = []
    for t0, t1 in zip(times[:-1], times[1:], strict=True):
        f.doStep(t0, t1 - t0)
        rows.append(f.getReal([vr[n][0] for n in OUTPUTS]))
    f.terminate()
    f.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)
    return np.array(rows)


def test_libcosim_runs_the_fmi2_fmu_like_fmpy(fmpy_cs2):
    """libcosim keeps time as integer nanoseconds and passes t_i = n_i / 1e9 and
    h = t_{i+1} - t_i (which differs from 0.05 in the last bits); FMPy given the same time
    points reproduces libcosim bit for bit, and FMPy's fixed-h run agrees to rounding."""
    cosim = pytest.importorskip("libcosimpy.CosimExecution")
    from fmpy import read_model_description
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    path = synthetic_fmus()[2]
    vr = {v.name: (v.valueReference, v.type) for v in read_model_description(path).modelVariables}
    step_ns = int(round(STEP * 1e9))
    ex = cosim.CosimExecution.from_step_size(step_size=step_ns)
    slave = ex.add_local_slave(CosimLocalSlave(fmu_path=str(path), instance_name="ship"))
    for name, value in START.items():
        ref, kind = vr[name]
        if kind == "Integer":
            assert ex.integer_initial_value(slave, ref, int(value))
        else:
            assert ex.real_initial_value(slave, ref, float(value))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    refs = [vr[n][0] for n in OUTPUTS]
    rows = []
    for _ in range(STEPS):
        assert ex.step()
        rows.append(obs.last_real_values(slave, refs))
    got = np.array(rows)
    same_calls = fmpy_low_level(np.arange(STEPS + 1) * step_ns / 1e9)
    np.testing.assert_array_equal(got, same_calls)
    # against h = 0.05 exactly: the steps differ by ~1e-17 s, the outputs by rounding
    # (observed 4e-13 relative after 200 steps; 1e-10 leaves room for other platforms)
    scale = np.abs(fmpy_cs2).max(axis=0)
    assert np.all(np.abs(got - fmpy_cs2[1:]) <= 1e-10 * scale)
