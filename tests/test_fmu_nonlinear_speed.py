"""The nonlinear FMU at forward speed in calm water, and a doStep that cannot make progress.

Regression for a Discard ("Newton iterations did not converge") at t = 17-28 s of a calm-water
run at 5 m/s from rest, which FMPy's simulate_fmu retried forever. The cause was the Newton
convergence test of fmu_src/sk_integrator.c: purely relative to the stage terms, so once the
pitch had decayed to rounding noise (1e-12 rad, its velocity 1e-12 rad/s) it demanded
corrections of 1e-24, below the rounding of the pitch residual itself. The test now has the
floor of the states' nominal value 1 (as the Python simulator's ||dz|| <= tol (1 + ||z||)).
A substep that still fails is retried in halves (10 deep) by sk_instance.c's doStep, and when
even that fails doStep returns Error (not Discard, which FMPy retries with the same step
forever) with a log message naming the reason.

One FMU (FMI 2) of the nonlinear model of the shallow Wigley hull of tests/test_fmu_events.py
with 11 stations (sections_method "lewis", n_coarse 10) is built for the module (~1 min), with
the model's own integrator (ROS2, model.info["integrator"]). The doStep-failure tests need a
step that cannot progress: SDIRK2's Newton iteration fails on an absurd heave velocity,
while ROS2 (linearly implicit, no iteration) integrates it (an absurd external force of 1e300
N too: its W balances it, no overflow), so they run on a second FMU of the same model with
info["integrator"] = "sdirk2" (~1 min more); the failure handling they test (Error naming the
reason, the halving retries, the state restored) is the instance's, shared by both
integrators (fmu_src/sk_instance.c, sk_do_step).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from nonlinear_helpers import shallow_wigley

from build_fmu import build_fmu
from seakeep_model.hull import loads_hull
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear_model
from seakeep_model.motion.timedomain import InputBuilder, simulate

SHALLOW_WIGLEY_11 = shallow_wigley(11)
SPEED = 5.0
T_END = 60.0
DT = 0.05


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    model = build_nonlinear_model(loads_hull(SHALLOW_WIGLEY_11),
                                  NonlinearOptions(sections_method="lewis", n_coarse=10))
    path = build_fmu(model, tmp_path_factory.mktemp("nlspeed") / "nl11.fmu", 2,
                     osp_beside=False)
    return model, str(path)


@pytest.fixture(scope="module")
def built_sdirk2(built, tmp_path_factory):
    """The same model's FMU with the SDIRK2 integrator (see the module docstring)."""
    model = dataclasses.replace(built[0], info={**built[0].info, "integrator": "sdirk2"})
    path = build_fmu(model, tmp_path_factory.mktemp("nlspeed2") / "nl11s.fmu", 2,
                     osp_beside=False)
    return model, str(path)


def _equilibrium(model) -> np.ndarray:
    """The model's steady state at SPEED in calm water: f(x) = 0 by Newton from rest (least
    squares: the roll rows are singular with the cog in the waterline, roll stays 0)."""
    u = InputBuilder(model, speed=SPEED)(0.0)[0]
    p = model.defaults("parameters")
    x = np.zeros(model.nx)
    for _ in range(20):
        f = np.asarray(model.ode(x, u, p)).ravel()
        x = x - np.linalg.lstsq(np.asarray(model.ode_jac_x(x, u, p)), f, rcond=None)[0]
    return x


def test_calm_water_at_speed_runs_and_settles_to_the_steady_sinkage(built):
    model, path = built
    t0 = time.perf_counter()
    # timeout: a Discard retried by FMPy would loop until it; the run takes ~0.1 s
    r = simulate_fmu(path, stop_time=T_END, output_interval=DT,
                     start_values={"ship.speed": SPEED}, timeout=30,
                     output=["motion.heave", "motion.pitch"])
    assert time.perf_counter() - t0 < 30
    assert r["time"][-1] == pytest.approx(T_END)   # the whole run, no step refused
    eq = _equilibrium(model)
    heave_eq = eq[model.index("states", "motion.heave")]
    pitch_eq = eq[model.index("states", "motion.pitch")]
    # the steady heave at 5 m/s: a rise of 0.22 um, the same as at rest (the 11-station
    # hydrostatics float the exact Wigley displacement that high; this model has no squat,
    # and thrust and drag change nothing here); after 60 s the heave transient (decay ~10 s)
    # is < 1e-11 m, so 1e-4 relative is the integrator's settling, not luck
    assert heave_eq == pytest.approx(-2.2309e-7, rel=1e-3)
    assert r["motion.heave"][-1] == pytest.approx(heave_eq, rel=1e-4)
    # trim: the equilibrium is level (pitch_eq ~ 1e-23 rad); the pitch transient of 6e-10
    # rad has decayed by more than 100 at 60 s
    assert abs(pitch_eq) < 1e-15
    assert np.max(np.abs(r["motion.pitch"][-200:])) < 6e-12
    # the Python simulator with the FMU's scheme (the model's own, LAM3) and step agrees
    # along the whole run: same equations, same arithmetic to the rounding of the LUs
    ds = simulate(model, T_END, DT, speed=SPEED)
    assert ds.attrs["method"] == "lam3"
    np.testing.assert_allclose(r["motion.heave"], ds["motion.heave"].values, rtol=0,
                               atol=1e-12)


def test_doStep_that_cannot_progress_returns_error_not_an_endless_discard(built_sdirk2,
                                                                         capfd):
    """A heave velocity of 1e6 m/s crosses the hull's depth of 12 m in 12 us: Newton cannot
    converge even on substeps of 0.05 s / 2^10 = 49 us. doStep must return Error (FMPy raises
    at once) rather than Discard (FMPy's simulate_fmu retries the same step forever), and log
    why: the reason, the integrator, the halvings, the time the state is restored to. (The
    message is read from FMPy's default logger's print: a `logger=` of simulate_fmu replaces
    the target of FMPy's process-wide logger proxy, which then crashes the next FMU that logs
    through the default callbacks once that Python function is gone.)"""
    _, path = built_sdirk2
    t0 = time.perf_counter()
    with pytest.raises(FMICallException) as err:
        simulate_fmu(path, stop_time=2.0, output_interval=DT, timeout=30,
                     start_values={"ship.speed": SPEED, "state.velocity.heave": 1e6})
    assert err.value.status == 3   # fmi2Error
    assert time.perf_counter() - t0 < 10   # the halvings are bounded: ~0.05 s here
    out = capfd.readouterr().out
    failed = [m for m in out.splitlines() if "fmiDoStep:" in m]
    assert len(failed) == 1, out[-500:]
    assert "Newton iterations did not converge (SDIRK2 integrator)" in failed[0]
    assert "10 halvings of 0.05 s" in failed[0]
    assert "the state is restored to t = 0 s" in failed[0]


def test_failed_doStep_leaves_the_state_of_the_last_communication_point(built_sdirk2):
    """After the refused step the FMU reports the start of that step as its last successful time
    (fmi2GetRealStatus is allowed in the Error state), and its states are those of that
    time (restored: the 1e6 m/s set at the start, the heave still 0)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave, fmi2LastSuccessfulTime

    _, path = built_sdirk2
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(path)
    f = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.setReal([vr["ship.speed"], vr["state.velocity.heave"]], [SPEED, 1e6])
    f.exitInitializationMode()
    with pytest.raises(FMICallException) as err:
        f.doStep(0.0, DT)
    assert err.value.status == 3
    assert f.getRealStatus(fmi2LastSuccessfulTime) == 0.0
    assert f.getReal([vr["state.velocity.heave"], vr["state.motion.heave"]]) == [1e6, 0.0]
    f.freeInstance()
