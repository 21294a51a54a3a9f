"""LAM3, the one-evaluation-a-step integrator of the nonlinear FMU (fmu_src/sk_integrator.c
`sk_lam3_step`) and of the Python simulator (seakeep_model.motion.timedomain, method "lam3",
`lam3_steps`): the Adams-Moulton method of order 3 made linearly implicit with ROS2's W.

Asserted: order 3 for the exact W, for W = 0 and for a W kept from t = 0 (the global error
falls 8 times per halving of h); for a linear model with the exact W it is AM3 itself, and for
W = 0 Adams-Bashforth 3 (the recurrences computed here); its stability limit (z = h lambda
> -6 on the real axis, not L-stable); the C step equals the Python step to rounding, with
the history restarted (ROS2 steps) after sk_sdirk_forget_history and step-size changes; the
nonlinear model declares it, and its FMU steps with ONE model evaluation a step (the outputs'
out_ode) and equals the Python simulator to 1e-12 m; an input set to a new value restarts the
history (two ROS2 steps), the same value does not.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from integrator_harness import (
    compile_integrator_harness,
    exact,
    f_problem,
    harness_runner,
    harness_source,
    jac_problem,
)
from nonlinear_helpers import shallow_wigley

from seakeep_model.motion.timedomain import (
    lam3_steps,
    model_integrator,
    model_w_max_age,
    simulate,
)

T_END = 2.0
Y0 = np.array([1.0, 0.0, 1.0])

HARNESS = harness_source("sk_lam3_step", "sk_sdirk_forget_history", -5.0)


def python_lam3(h: float, w: str = "exact", max_age: int = 20, steps: int | None = None,
                restart=None) -> np.ndarray:
    """The states on the grid of step h from Y0 (to T_END, or `steps` steps) with W exact
    (refreshed every max_age steps), zero, or the Jacobian at t = 0 for the whole run."""
    n = round(T_END / h) if steps is None else steps
    times = np.arange(n + 1) * h
    jacs = {"exact": lambda _k, y: jac_problem(y), "zero": lambda _k, y: np.zeros((3, 3)),
            "stale": lambda _k, _y: jac_problem(Y0)}
    return lam3_steps(lambda _k, t, y: f_problem(t, y), jacs[w], Y0, times,
                      w_max_age=max_age if w != "stale" else 10**9, restart=restart)


@pytest.fixture(scope="module")
def harness(tmp_path_factory):
    return harness_runner(compile_integrator_harness(tmp_path_factory.mktemp("lam3"), HARNESS))


# ---- order, stability, C = Python --------------------------------------------------------

STEPS = (0.01, 0.005, 0.0025)


@pytest.mark.parametrize("w", ["exact", "zero", "stale"])
def test_order_three_for_the_exact_and_for_a_wrong_W(w):
    """The global error at t = 2 s falls ~8 times per halving of h with the exact Jacobian, with
    W = 0 (Adams-Bashforth 3) and with the Jacobian of t = 0 kept for the whole run: order 3
    for any W (the two ROS2 steps that start it have local errors O(h^3), which keeps order
    3). Measured ratios 7.9-8.5 on these steps (9.1 at h = 0.02: the O(h^4) term); [7, 9.5]
    separates order 3 from 2 (ratio 4) and 4 (16)."""
    err = [np.max(np.abs(python_lam3(h, w)[-1] - exact(T_END))) for h in STEPS]
    ratios = [err[i] / err[i + 1] for i in range(len(err) - 1)]
    assert all(7.0 < r < 9.5 for r in ratios), (err, ratios)
    assert err[-1] > 1e-10    # the method's error, not rounding (>= 9.6e-9 here)


@pytest.mark.parametrize("z", [-0.5, -5.0, -7.0, 0.3j])
def test_linear_with_the_exact_W_is_am3_and_with_zero_W_ab3(z):
    """x' = lambda x, z = lambda h: after the two ROS2 steps, the exact W gives AM3's
    recurrence (1 - 5z/12) x_{n+1} = (1 + 8z/12) x_n - z/12 x_{n-1} and W = 0 Adams-Bashforth
    3's, x_{n+1} = x_n + z (23 x_n - 16 x_{n-1} + 5 x_{n-2}) / 12, to rounding (1e-12 of the
    values over 60 steps). z = -7 is outside AM3's real interval (-6, 0): the exact-W run
    grows (this integrator is for models that are not stiff; SDIRK2 and ROS2 are L-stable);
    z = -5 decays; z = 0.3i (an undamped oscillation, h w = 0.3) grows by (h w)^4 / 24 a step
    to leading order."""
    h, n = 1.0, 60
    lam = complex(z)
    times = np.arange(n + 1) * h
    # x' = lambda x as the real 2 x 2 system of (Re x, Im x)
    a = np.array([[lam.real, -lam.imag], [lam.imag, lam.real]])

    def f(_k, _t, y):
        return a @ y

    def run(wmat):
        y = lam3_steps(f, lambda _k, _y: wmat, np.array([1.0, 0.0]), times)
        return y[:, 0] + 1j * y[:, 1]

    am, ab = run(a), run(np.zeros((2, 2)))
    ref_am, ref_ab = list(am[:3]), list(ab[:3])
    for _ in range(3, n + 1):
        ref_am.append(((1 + 8 * lam / 12) * ref_am[-1] - lam / 12 * ref_am[-2])
                      / (1 - 5 * lam / 12))
        ref_ab.append(ref_ab[-1] + lam * (23 * ref_ab[-1] - 16 * ref_ab[-2] + 5 * ref_ab[-3])
                      / 12)
    np.testing.assert_allclose(am, ref_am, rtol=1e-12, atol=1e-300)
    np.testing.assert_allclose(ab, ref_ab, rtol=1e-12, atol=1e-300)
    # (AM3 and AB3 start from the same two ROS2 steps: the exact-W start is ROS2's R(z))
    if z == -7.0:      # AM3's root 1.075 there: the run grows from its ROS2-damped start
        assert abs(am[-1]) > 2.0 * abs(am[-11])
    elif z == -5.0:
        assert abs(am[-1]) < 1e-3
    elif z == 0.3j:
        growth = abs(am[-1]) / abs(am[2])
        assert growth == pytest.approx((1 + 0.3**4 / 24) ** (n - 2), rel=2e-3)


def test_c_step_equals_the_python_step(harness):
    """The C sk_lam3_step and timedomain.lam3_steps on the same problem, h = 0.01, 200 steps,
    W exact (refreshed every 20 steps) or zero: equal to 1e-13 (the same operations; the C
    solves the ROS2 starts with its sparse LU, the Python with scipy's). One evaluation a
    step after the two ROS2 starts (2 each): 200 + 2 right-hand sides; factors: ROS2's once,
    LAM3's at each of the 10 Jacobians."""
    y_c, st = harness(0, 0, 20, 0.01, 200)
    assert np.max(np.abs(y_c - python_lam3(0.01, steps=200)[-1])) < 1e-13
    assert st == {"steps": 200, "rhs": 202, "jac": 10, "lu": 11, "starts": 2}
    y_c, _ = harness(0, 1, 20, 0.01, 200)
    assert np.max(np.abs(y_c - python_lam3(0.01, "zero", steps=200)[-1])) < 1e-13


def test_history_restarts_in_c(harness):
    """sk_sdirk_forget_history before steps 49, 99, 149 and 199 (an input changed): two ROS2
    steps each time (one before the last step), 2 + 3 x 2 + 1 = 9 starts, one extra
    right-hand side each, the W kept; the Python restart at the same steps gives the same
    states (1e-13). A step size that changes (h, h/2 alternating every
    25 steps) restarts the history at each change (2 starts each) and factorises both
    matrices again, with the same W."""
    y_c, st = harness(0, 0, 1000, 0.01, 200, 50)
    assert st["starts"] == 9 and st["rhs"] == 209 and st["jac"] == 1
    y_py = python_lam3(0.01, max_age=1000, steps=200, restart=lambda k: k % 50 == 49)[-1]
    assert np.max(np.abs(y_c - y_py)) < 1e-13
    _, st = harness(0, 0, 1000, 0.01, 200, 0, 25)
    assert st["starts"] == 16 and st["jac"] == 1
    assert st["lu"] == 16                  # 8 ROS2 and 8 LAM3 factorisations (h, h/2)


# ---- the nonlinear FMU --------------------------------------------------------------------

DT, T_SIM, SPEED = 0.05, 40.0, 5.0
WAVE = {"wave.amplitude": 1.0, "wave.omega": 0.75, "wave.heading": 180.0}
_MESSAGES: list[str] = []


def _log(_env, _name, _status, _category, message):
    _MESSAGES.append(message.decode())


@pytest.fixture(scope="module")
def nonlinear(tmp_path_factory):
    """The nonlinear model of the 11-station shallow Wigley (tests/nonlinear_helpers.py), its
    own integrator, and its FMU (FMI 2)."""
    from build_fmu import build_fmu
    from seakeep_model.hull import loads_hull
    from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear_model

    model = build_nonlinear_model(loads_hull(shallow_wigley(11)),
                                  NonlinearOptions(sections_method="lewis", n_coarse=10))
    path = build_fmu(model, tmp_path_factory.mktemp("lam3fmu") / "nl.fmu", 2,
                     osp_beside=False)
    return model, str(path)


def _run_fmu(path: str, change_at: float | None = None, amp: float = 1.0,
             sea: dict | None = None) -> tuple[dict, dict]:
    """doStep over T_SIM at DT; wave.amplitude set before every step (to amp, or to 1.1 from
    change_at on); sea: sea.* parameters. Returns the heave/pitch arrays and the statistics
    logged at terminate."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import (
        FMU2Slave,
        defaultCallbacks,
        fmi2CallbackFunctions,
        fmi2CallbackLoggerTYPE,
    )

    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(_log)     # held until the instance is freed
    callbacks.allocateMemory = defaultCallbacks.allocateMemory
    callbacks.freeMemory = defaultCallbacks.freeMemory
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="lam3")
    fmu.instantiate(callbacks=callbacks, loggingOn=True)
    start = {**WAVE, "wave.amplitude": amp, "ship.speed": SPEED, "solver.max_step": DT}
    fmu.setReal([vr[n] for n in start], list(start.values()))
    for name, value in (sea or {}).items():
        if name in ("sea.components", "sea.seed", "sea.spectrum"):
            fmu.setInteger([vr[name]], [int(value)])
        else:
            fmu.setReal([vr[name]], [float(value)])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    n = round(T_SIM / DT)
    out = {"motion.heave": [], "motion.pitch": []}
    read = [vr[k] for k in out]
    for k in range(n + 1):
        for key, val in zip(out, fmu.getReal(read), strict=True):
            out[key].append(val)
        if k == n:
            break
        now = 1.1 if change_at is not None and k * DT >= change_at - 1e-9 else amp
        fmu.setReal([vr["wave.amplitude"]], [now])
        fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
    _MESSAGES.clear()
    fmu.terminate()
    stats = [m for m in _MESSAGES if m.startswith("integrator ")]
    fmu.freeInstance()
    del callbacks
    assert len(stats) == 1, _MESSAGES[-5:]
    counts = {k: int(v) for v, k in re.findall(
        r"(\d+) (steps|right-hand sides|Jacobians|factorisations|wave fills|ROS2 starts|"
        r"out_ode|ode|out|of them)\b", stats[0])}
    counts["name"] = stats[0].split()[1].rstrip(":")
    samples = re.search(r"(\d+) event samples, (\d+) from the outputs", stats[0])
    counts["event samples"], counts["from outputs"] = map(int, samples.groups())
    return {k: np.array(v) for k, v in out.items()}, counts


def test_nonlinear_fmu_one_evaluation_a_step_equals_python(nonlinear):
    """In a regular head wave (1 m, 0.75 rad/s, lambda = 110 m ~ L) at 5 m/s for 40 s, the
    model's own integrator LAM3: (1) the FMU and the Python simulator agree to 1e-12 m (same
    equations, W policy and arithmetic; the C and Python station seas and LUs differ by
    rounding); (2) the FMU takes n steps with n + 2 right-hand sides (the two ROS2 starts
    take 2) and one wave fill and one out_ode a step (the outputs and the step's f at the
    same point), a Jacobian every w_max_age steps; an input set every step to its own value
    does not restart; (3) setting wave.amplitude to a new value restarts the history once
    (2 more ROS2 starts); (4) LAM3 is closer to ROS2 at h/4 (a reference 16x more accurate
    than ROS2 at h) than ROS2 at h is: measured against Radau (bench/nonlinear_integrators.py)
    its error is 8.7e-5 of the heave amplitude, ROS2's 5.0e-4."""
    model, path = nonlinear
    assert model_integrator(model) == "lam3"
    r, st = _run_fmu(path)
    n = round(T_SIM / DT)
    assert st["name"] == "LAM3"
    assert st["steps"] == n and st["right-hand sides"] == n + 2 and st["ROS2 starts"] == 2
    assert st["Jacobians"] == -(-n // model_w_max_age(model))
    assert st["out_ode"] <= n + 3 and st["ode"] == 2 and st["wave fills"] <= n + 3, st
    # the event counters: the initialisation sample, then one a step from its outputs
    assert st["event samples"] == n + 1 and st["from outputs"] == n
    ds = simulate(model, T_SIM, DT, inputs=WAVE, speed=SPEED)
    assert ds.attrs["method"] == "lam3"
    heave = ds["motion.heave"].values
    amp = np.max(np.abs(heave))
    assert amp > 0.1
    np.testing.assert_allclose(r["motion.heave"], heave, rtol=0, atol=1e-12)
    np.testing.assert_allclose(r["motion.pitch"], ds["motion.pitch"].values, rtol=0,
                               atol=1e-13)
    _, st2 = _run_fmu(path, change_at=20.0)
    assert st2["ROS2 starts"] == 4 and st2["right-hand sides"] == n + 4
    ref = simulate(model, T_SIM, DT / 4, inputs=WAVE, speed=SPEED,
                   method="ros2")["motion.heave"].values[::4]
    ros2 = simulate(model, T_SIM, DT, inputs=WAVE, speed=SPEED,
                    method="ros2")["motion.heave"].values
    e_lam3, e_ros2 = np.max(np.abs(heave - ref)), np.max(np.abs(ros2 - ref))
    assert e_lam3 < 0.5 * e_ros2, (e_lam3 / amp, e_ros2 / amp)
    assert e_lam3 < 3e-4 * amp


SEA = {"sea.spectrum": 1, "sea.Hs": 4.0, "sea.Tp": 10.0, "sea.direction": 150.0,
       "sea.components": 50, "sea.seed": 1, "sea.ramp_time": 10.0}


def test_nonlinear_fmu_in_a_sea_takes_the_zero_amplitude_variant(nonlinear):
    """In the irregular sea (JONSWAP Hs 4 m, Tp 10 s, 150 deg, 50 components) with
    wave.amplitude = 0, every out_ode evaluation is the variant without the regular wave's
    terms (SymbolicModel.zero_input_variant, skm_out_ode_zero: the same values), and the FMU
    equals the Python simulator (the full model) to 1e-12 m over 40 s (the C and numpy
    station seas and the LUs differ by rounding); with wave.amplitude 1 m it takes none."""
    from seakeep_model.waves import synthesize_components

    model, path = nonlinear
    assert model.zero_input_variant is not None
    assert model.zero_input_variant.input == "wave.amplitude"
    r, st = _run_fmu(path, amp=0.0, sea=SEA)
    assert st["of them"] == st["out_ode"] > round(T_SIM / DT)
    waves = synthesize_components(hs=4.0, tp=10.0, direction_deg=150.0, n=50, seed=1)
    ds = simulate(model, T_SIM, DT, waves=waves, speed=SPEED, ramp_time=10.0)
    heave = ds["motion.heave"].values
    assert np.std(heave[200:]) > 0.05        # the sea moves the ship
    np.testing.assert_allclose(r["motion.heave"], heave, rtol=0, atol=1e-12)
    np.testing.assert_allclose(r["motion.pitch"], ds["motion.pitch"].values, rtol=0,
                               atol=1e-13)
    _, st1 = _run_fmu(path, amp=1.0, sea=SEA)
    assert st1["of them"] == 0
