"""ROS2, the linearly implicit W-method of the FMU (fmu_src/sk_integrator.c, sk_ros2_step) and of
the Python simulator (seakeep_model.motion.timedomain, method "ros2", `ros2_steps`): order 2
with the exact Jacobian and with a wrong W (the W-method property), L-stable with the exact W,
the C and the Python steps equal to rounding, and the nonlinear FMU built with
model.info["integrator"] = "ros2": equal to the Python ROS2, within the O(h^2) difference of
SDIRK2, two right-hand sides per step.

The test problem (manufactured, nonlinear and non-autonomous), exact solution
y = (cos t, sin t, 1 + 0.5 sin 2t) from (1, 0, 1):
    y1' = -y2 (y1^2 + y2^2),  y2' = y1 (y1^2 + y2^2),  y3' = -y3^2 + g(t)^2 + g'(t).
"""

from __future__ import annotations

import dataclasses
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

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.timedomain import (
    ROS2_GAMMA,
    ROS2_GAMMA_VERWER,
    model_integrator,
    model_w_max_age,
    ros2_steps,
    simulate,
)

T_END = 2.0

HARNESS = harness_source("sk_ros2_step", "sk_sdirk_invalidate", -10000.0)


def python_ros2(h: float, w: str = "exact", max_age: int = 20,
                gamma: float = ROS2_GAMMA) -> np.ndarray:
    """The final state at T_END with W exact (refreshed every max_age steps), zero, or the
    Jacobian at t = 0 for the whole run ("stale")."""
    n = round(T_END / h)
    times = np.arange(n + 1) * h
    y0 = np.array([1.0, 0.0, 1.0])
    jacs = {"exact": lambda _k, y: jac_problem(y), "zero": lambda _k, y: np.zeros((3, 3)),
            "stale": lambda _k, _y: jac_problem(y0)}
    return ros2_steps(lambda _k, t, y: f_problem(t, y), jacs[w], y0, times,
                      w_max_age=max_age if w != "stale" else 10**9, gamma=gamma)[-1]


def ros2_r(z: complex, gamma: float) -> complex:
    """The stability function of ROS2 with the exact W: x_1 = R(z) x_0 for x' = lambda x,
    z = lambda h (from the two stage equations)."""
    d = 1.0 - gamma * z
    return 1.0 + 1.5 * z / d + 0.5 * z * (1.0 + (z - 2.0) / d) / d


@pytest.fixture(scope="module")
def harness(tmp_path_factory):
    return harness_runner(compile_integrator_harness(tmp_path_factory.mktemp("ros2"), HARNESS))


# ---- order, L-stability, C = Python ------------------------------------------------------

STEPS = (0.005, 0.0025, 0.00125)


@pytest.mark.parametrize("gamma", [ROS2_GAMMA, ROS2_GAMMA_VERWER])
@pytest.mark.parametrize("w", ["exact", "zero", "stale"])
def test_order_two_for_the_exact_and_for_a_wrong_W(w, gamma):
    """The global error at t = 2 s falls by ~4 per halving of h with the exact Jacobian AND
    with W = 0 (then ROS2 is Heun's explicit method) or the Jacobian of t = 0 kept for the
    whole run: order 2 does not depend on W. For both L-stable gammas. Measured ratios
    3.67-4.01 on these steps (the O(h^3) term makes them 4 (1 + O(h)); with the small gamma
    (the default) and the exact W the h^2 term is 370 times smaller and the ratio still 3.3
    at h = 0.01, hence these small steps); [3.5, 4.5] separates order 2 from 1 (ratio 2) and
    3 (ratio 8)."""
    err = [np.max(np.abs(python_ros2(h, w, gamma=gamma) - exact(T_END))) for h in STEPS]
    ratios = [err[i] / err[i + 1] for i in range(len(err) - 1)]
    assert all(3.5 < r < 4.5 for r in ratios), (err, ratios)
    # and the error is that of the method, not rounding (>= 1.3e-7 here, rounding ~1e-15)
    assert err[-1] > 1e-9


@pytest.mark.parametrize("gamma", [ROS2_GAMMA, ROS2_GAMMA_VERWER])
def test_l_stable_with_the_exact_W_not_with_a_wrong_one(gamma):
    """y' = lambda y, lambda h = -1e4, one step: with the exact W the result is R(z) y0, R the
    stability function of ROS2 at z = lambda h: |R| = 4.8e-4 (gamma = 1 - 1/sqrt(2)) or 8.3e-5
    (1 + 1/sqrt(2)), damped in one step (R(-inf) = 0: L-stable; the trapezoidal rule would give
    R ~ -1, ringing). With W = 0 the method is explicit and blows up (R = 1 + z + z^2/2)."""
    h, z = 1.0, -1e4
    lam = z / h
    r_exact = ros2_r(z, gamma)
    y_exact = ros2_steps(lambda _k, _t, y: lam * y, lambda _k, _y: np.array([[lam]]),
                         np.array([1.0]), np.array([0.0, h]), gamma=gamma)[-1, 0]
    y_zero = ros2_steps(lambda _k, _t, y: lam * y, lambda _k, _y: np.zeros((1, 1)),
                        np.array([1.0]), np.array([0.0, h]), gamma=gamma)[-1, 0]
    # rounding: R is a difference of O(1/gamma^2) terms cancelling to 1e-4, ~1e-12 relative
    assert y_exact == pytest.approx(r_exact, rel=1e-10)
    assert abs(y_exact) < 1e-3                             # damped > 1000 in one step
    assert y_zero == pytest.approx(1.0 + z + z * z / 2.0, rel=1e-12)


def test_c_step_equals_the_python_step_and_l_stability_in_c(harness):
    """The C sk_ros2_step and timedomain.ros2_steps on the same problem, W exact and refreshed
    every 20 steps, h = 0.01, 200 steps: equal to 1e-13 (the same operations in the same
    order; they differ only in the LU's rounding, ~1e-16 per step, over 200 steps). And the
    stiff decay in C as in Python."""
    y_c, st = harness(0, 0, 20, 0.01, 200)
    y_py = python_ros2(0.01)
    assert np.max(np.abs(y_c - y_py)) < 1e-13
    # 2 right-hand sides a step, W every 20 steps
    assert st == {"steps": 200, "rhs": 400, "jac": 10, "lu": 10, "starts": 0}
    y_c, _ = harness(0, 1, 20, 0.01, 200)       # W = 0
    assert np.max(np.abs(y_c - python_ros2(0.01, "zero"))) < 1e-13
    y_c, _ = harness(0, 0, 20, 0.01, 200, 0, 0, ROS2_GAMMA_VERWER)
    assert np.max(np.abs(y_c - python_ros2(0.01, gamma=ROS2_GAMMA_VERWER))) < 1e-13
    y1, _ = harness(1, 0, 20, 1.0, 1)
    assert y1[0] == pytest.approx(ros2_r(-1e4, ROS2_GAMMA), rel=1e-10)   # the C default
    y1, _ = harness(1, 1, 20, 1.0, 1)
    assert y1[0] > 1e7


def test_w_policy_in_c(harness):
    """W is evaluated at the first step, every w_max_age steps and after sk_sdirk_invalidate;
    a change of h refactorises I - gamma h W with the same W (no new Jacobian), a change by
    rounding does not."""
    _, st = harness(0, 0, 20, 0.01, 200, 30)   # invalidated before steps 29, 59, ..., 179
    # a new W before steps 0, 20, 29, 49, 59, 79, 89, 109, 119, 139, 149, 169, 179, 199
    assert st["jac"] == st["lu"] == 14
    _, st = harness(0, 0, 1000, 0.01, 200, 0, 25)     # h, h/2 alternating every 25 steps
    assert st["jac"] == 1 and st["lu"] == 8           # 7 changes of h: factorised again
    assert st["rhs"] == 400
    # an importer's steps t_{n+1} - t_n differ by an ulp: no new factors (the factors of
    # gamma h' W are those of a W' = (h' / h) W: still order 2)
    _, st = harness(0, 0, 1000, 0.01, 200, 0, -25)
    assert st["jac"] == st["lu"] == 1


# ---- model.info["integrator"] -------------------------------------------------------------

def test_model_integrator_default_and_bad_value():
    class M:
        info: dict = {}

    m = M()
    assert model_integrator(m) == "sdirk2"
    m.info = {"integrator": "ros2"}
    assert model_integrator(m) == "ros2"
    m.info = {"integrator": "rk4"}
    with pytest.raises(SeakeepError, match="'rk4'"):
        model_integrator(m)


# ---- the nonlinear FMU ----------------------------------------------------------------------

A, OMEGA, SPEED, DT, T_SIM = 1.0, 0.75, 5.0, 0.05, 40.0
# the regular wave through the model's own inputs, as the FMU's wave.* inputs (not ramped)
WAVE = {"wave.amplitude": A, "wave.omega": OMEGA, "wave.heading": 180.0}


@pytest.fixture(scope="module")
def nonlinear(tmp_path_factory):
    """The nonlinear model of the 11-station shallow Wigley (tests/nonlinear_helpers.py) with
    info["integrator"] = "ros2", and its FMU (FMI 2; builds in ~50 s)."""
    from build_fmu import build_fmu
    from seakeep_model.hull import loads_hull
    from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear_model

    nl = build_nonlinear_model(loads_hull(shallow_wigley(11)),
                               NonlinearOptions(sections_method="lewis", n_coarse=10))
    sm = getattr(nl, "model", nl)   # the SymbolicModel (or a NonlinearModel holding it)
    model = dataclasses.replace(sm, info={**sm.info, "integrator": "ros2"})
    path = build_fmu(model, tmp_path_factory.mktemp("ros2fmu") / "nl.fmu", 2,
                     osp_beside=False)
    return model, str(path)


def _run_fmu(path: str, max_step: float = DT):
    from fmpy import simulate_fmu

    messages: list[str] = []

    def logger(_env, _name, _status, _category, message):
        messages.append(message.decode())

    r = simulate_fmu(path, stop_time=T_SIM, output_interval=DT, debug_logging=True,
                     logger=logger,
                     start_values={**WAVE, "ship.speed": SPEED, "solver.max_step": max_step},
                     output=["motion.heave", "motion.pitch"])
    stats = [m for m in messages if m.startswith("integrator ")]
    assert len(stats) == 1, messages[-5:]
    w = re.findall(r"(\d+) (steps|right-hand sides|Jacobians|factorisations|wave fills)",
                   stats[0])
    return r, stats[0], {k: int(v) for v, k in w}


def test_nonlinear_fmu_ros2_equals_python_and_counts(nonlinear):
    """In a regular head wave (1 m, 0.75 rad/s, lambda = 110 m ~ L) at 5 m/s for 40 s:
    (1) the FMU's ROS2 and the Python simulator's "ros2" (the model's default until LAM3) agree to
    1e-12 m (same equations, same W policy, the same arithmetic; the C and Python station
    seas and the LUs differ by rounding, ~1e-15 of the 0.5 m heave per step);
    (2) 2 right-hand sides per step exactly, a Jacobian every w_max_age (the model's
    info["w_max_age"]: 100 for the nonlinear model) steps, and one wave fill per step (the
    fill at t_n + h is the next step's first stage, kept by time);
    (3) SDIRK2 (Python) differs by O(h^2): with gamma = 1 - 1/sqrt(2) and the exact W, ROS2 has
    SDIRK2's stability function (local error 0.040 (w h)^3 on an oscillation, against 1.36
    (w h)^3 for Verwer's 1 + 1/sqrt(2), computed below), so they differ only through the
    nonlinear terms and the stale W (refreshed at the same times at half the step). Measured
    against Radau (rtol 1e-10): errors 3.9e-4
    (ROS2) and 5.3e-4 (SDIRK2) of the heave amplitude at h = 0.05 s, difference 2.0e-4
    (1.6e-2 with gamma = 1 + 1/sqrt(2)); asserted between 1e-5 and 1e-3 of the amplitude, and
    4 times smaller at half the step (measured 3.7; 3 to 5: order 2 within the O(h^3) term)."""
    model, path = nonlinear
    assert model_integrator(model) == "ros2"
    r, text, st = _run_fmu(path)
    assert text.startswith("integrator ROS2")
    n = round(T_SIM / DT)
    assert st["steps"] == n and st["right-hand sides"] == 2 * n
    age = model_w_max_age(model)   # the model's info["w_max_age"], default 20
    assert st["Jacobians"] == -(-n // age)
    # and factorised only then: FMPy's steps t_{n+1} - t_n differ by rounding, which does not
    # refactorise (measured 473 factorisations for 40 Jacobians before that rule)
    assert st["factorisations"] == st["Jacobians"]
    # one fill per step (the stage at t_n + h) and the start's: the t_n stage and the
    # outputs at t_n + h reuse the fill of the same time
    assert st["wave fills"] <= n + 2, st
    ds = simulate(model, T_SIM, DT, inputs=WAVE, speed=SPEED)
    assert ds.attrs["method"] == "ros2"
    heave = ds["motion.heave"].values
    amp = np.max(np.abs(heave))
    assert amp > 0.1    # a real response (the wave is 1 m)
    np.testing.assert_allclose(r["motion.heave"], heave, rtol=0, atol=1e-12)
    np.testing.assert_allclose(r["motion.pitch"], ds["motion.pitch"].values, rtol=0,
                               atol=1e-13)
    def sim(dt: float, method: str | None = None, m=model) -> np.ndarray:
        return simulate(m, T_SIM, dt, inputs=WAVE, speed=SPEED,
                        method=method)["motion.heave"].values

    diff = np.max(np.abs(sim(DT, "sdirk2") - heave))
    assert 1e-5 * amp < diff < 1e-3 * amp, diff / amp
    # at half the step, W refreshed at the same times (its age in steps doubled): the
    # W-method's O(h^2) error constant depends on W's history, which must not change with h
    half = dataclasses.replace(model, info={**model.info, "w_max_age": 2 * age})
    ratio = diff / np.max(np.abs(sim(DT / 2, m=half) - sim(DT / 2, "sdirk2")))
    assert 3.0 < ratio < 5.0, ratio
    th = 0.05
    assert abs(ros2_r(1j * th, ROS2_GAMMA_VERWER) - np.exp(1j * th)) / th**3 == pytest.approx(
        1.36, abs=0.01)
    assert abs(ros2_r(1j * th, ROS2_GAMMA) - np.exp(1j * th)) / th**3 == pytest.approx(
        0.0404, abs=0.001)
