"""Time-domain simulator: steady regular-wave response vs the frequency domain, calm water,
free decay vs the eigen-solution, integrator order, speed changes during a run."""

import numpy as np
import pytest
import scipy.linalg

from seakeep_model.motion.timedomain import (
    SpeedSchedule,
    harmonic_response,
    regular_wave,
    simulate,
)
from seakeep_model.strip.database import DOF_NAMES
from seakeep_model.symbolic import ModelOptions, build_model
from seakeep_model.symbolic.synthetic import synthetic_database


@pytest.fixture(scope="module")
def db():
    return synthetic_database()


@pytest.fixture(scope="module")
def model(db):
    return build_model(db, ModelOptions(points={"bow": (45.0, 0.0, -5.0)}))


def _harmonic_fit(t, y, w):
    """Complex amplitude of y ~ Re{z e^{i w t}} + a + b t (the linear part absorbs the slow
    drift of the modes without restoring)."""
    a = np.stack([np.cos(w * t), -np.sin(w * t), np.ones_like(t), t], axis=1)
    c, *_ = np.linalg.lstsq(a, y, rcond=None)
    return c[0] + 1j * c[1]


def _linear_response(model, w, force, speed, params=None):
    """Steady response of the model's own linearisation at speed U to excitation `force`."""
    u = model.defaults("inputs")
    u[model.index("inputs", "ship.speed")] = speed
    p = model.defaults("parameters")
    for key, val in (params or {}).items():
        p[model.index("parameters", key)] = val
    x0 = np.zeros(model.nx)
    jx = np.asarray(model.ode_jac_x(x0, u, p))
    ju = np.asarray(model.ode_jac_u(x0, u, p))
    cols = [model.index("inputs", f"excitation.{n}") for n in
            ("force.x", "force.y", "force.z", "moment.k", "moment.m", "moment.n")]
    return np.linalg.solve(1j * w * np.eye(model.nx) - jx, ju[:, cols] @ force)[:6]


def test_regular_wave_steady_state_equals_frequency_domain_at_zero_speed(model, db):
    w = db.omega_e[40]  # 0.72 rad/s, on the database grid (no interpolation in the reference)
    mu = 150.0  # bow-quartering: all six modes excited
    ds = simulate(model, 330.0, 0.1, waves=regular_wave(1.0, w, mu), ramp_time=60.0)
    force = model.excitation.interpolate([w], [mu], 0.0)[0]
    ref = harmonic_response(db, w, force)
    t = ds.time.values
    sel = t >= 270.0
    for k, dof in enumerate(DOF_NAMES):
        z = _harmonic_fit(t[sel], ds[f"motion.{dof}"].values[sel], w)
        # 2 %: SDIRK2 at w h = 0.07 errs by ~(w h)^2/12 ~ 4e-4 in amplitude and phase, the
        # kernels are exact rationals, and the remaining 1-2 orders of magnitude cover the
        # transient of the lightly damped roll and of sway/yaw (no restoring) at t >= 270 s
        assert abs(z - ref[k]) <= 0.02 * abs(ref[k]), dof
    # relative motion at the bow = local wave + its vertical displacement
    r = ds["point.bow.relative_motion"].values
    zb = ds["point.bow.displacement"].values
    assert np.max(np.abs(r - zb)[sel]) == pytest.approx(1.0, rel=1e-3)


def test_regular_wave_at_speed_equals_the_linear_model(model, db):
    speed, w, mu = 5.0, 0.7, 180.0
    comps = regular_wave(1.0, w, mu)
    w_e = w - comps[4][0] * speed * np.cos(np.radians(mu))
    # the spring keeps the (physically) directionally unstable sway-yaw of strip theory at
    # speed from growing out of round-off; the reference linearisation includes it too
    spring = {"model.spring.period_s": 100.0}
    ds = simulate(model, 260.0, 0.1, waves=comps, speed=speed, ramp_time=50.0, params=spring)
    force = model.excitation.interpolate([w], [mu], speed)[0]
    ref = _linear_response(model, w_e, force, speed, spring)
    t = ds.time.values
    sel = t >= 200.0
    for k in (0, 2, 4):  # head seas: surge, heave, pitch
        z = _harmonic_fit(t[sel], ds[f"motion.{DOF_NAMES[k]}"].values[sel], w_e)
        # 2 %: (w_e h)^2/12 ~ 8e-3 at w_e = 0.95, dt 0.1, plus transient residue
        assert abs(z - ref[k]) <= 0.02 * abs(ref[k]), DOF_NAMES[k]


def test_calm_water_stays_at_rest(model):
    ds = simulate(model, 50.0, 0.1, speed=10.0)
    assert np.all(ds["state"].values == 0.0)


def test_free_heave_decay_matches_the_eigen_solution(model):
    x0 = np.zeros(model.nx)
    x0[2] = 0.5
    u = model.defaults("inputs")
    p = model.defaults("parameters")
    jx = np.asarray(model.ode_jac_x(np.zeros(model.nx), u, p))
    ds = simulate(model, 40.0, 0.05, x0=x0)
    t = ds.time.values
    exact = np.array([(scipy.linalg.expm(jx * tk) @ x0)[2] for tk in t[::20]])
    # SDIRK2 global error ~ (w h)^2 of the amplitude: w = 1.1, h = 0.05 -> < 1 %
    np.testing.assert_allclose(ds["motion.heave"].values[::20], exact, atol=0.005 * 0.5)
    # the damped period from zero crossings equals that of the eigenvalue that dominates the
    # heave decay (largest modal contribution |c_k v_k,heave|, c = V^-1 x0)
    lam, vec = np.linalg.eig(jx)
    contribution = np.abs(np.linalg.solve(vec, x0) * vec[2])
    heave_like = np.argmax(contribution * (lam.imag > 0))
    period = 2 * np.pi / lam[heave_like].imag
    z = ds["motion.heave"].values
    cross = t[:-1][(z[:-1] > 0) & (z[1:] <= 0)]
    assert np.mean(np.diff(cross)) == pytest.approx(period, rel=0.01)  # 1 %: dt / period


def test_sdirk2_is_second_order_and_agrees_with_radau(model):
    x0 = np.zeros(model.nx)
    x0[3] = 0.1  # roll decay
    ref = simulate(model, 20.0, 0.4, x0=x0, method="radau", rtol=1e-10)["motion.roll"].values
    e = []
    for dt in (0.4, 0.2, 0.1):
        y = simulate(model, 20.0, dt, x0=x0)["motion.roll"].values
        e.append(np.max(np.abs(y[:: int(round(0.4 / dt))] - ref)))
    # order 2: halving the step divides the error by ~4 (3 to 5 allows for the pre-asymptotic
    # regime and the Radau reference error, 1e-10 relative)
    assert 3.0 < e[0] / e[1] < 5.0 and 3.0 < e[1] / e[2] < 5.0
    # absolute: the phase error of a second-order method, ~ w t (w h)^2 / 12 ~ 5e-4 rad over
    # 20 s at w = 0.65, h = 0.1 (SDIRK2's error constant is about twice the trapezoid's)
    assert e[2] < 2e-3 * 0.1


def test_irregular_sea_is_the_superposition_of_component_responses(model):
    from seakeep_model.waves import synthesize_components

    comps = synthesize_components("jonswap", hs=3.0, tp=9.0, direction_deg=160.0, n=25,
                                  seed=4, duration=600.0)
    ds = simulate(model, 330.0, 0.1, waves=comps, ramp_time=60.0)
    t = ds.time.values
    sel = t >= 270.0
    forces = model.excitation.interpolate(comps.omega, comps.heading_deg, 0.0)
    heave = np.zeros(sel.sum())
    for i in range(len(comps.omega)):
        x = _linear_response(model, comps.omega[i], forces[i] * comps.amplitude[i], 0.0)
        heave += np.real(x[2] * np.exp(1j * (comps.omega[i] * t[sel] - comps.phase[i])))
    err = np.max(np.abs(ds["motion.heave"].values[sel] - heave))
    # 2 % of the peak: integration error ~(w h)^2/12 at the highest components (w ~ 1.5)
    assert err < 0.02 * np.max(np.abs(heave))


def test_speed_change_mid_run_is_smooth(model):
    sched = (np.array([0.0, 100.0, 110.0]), np.array([0.0, 0.0, 6.0]))
    ds = simulate(model, 200.0, 0.1, waves=regular_wave(1.0, 0.7, 180.0), speed=sched,
                  ramp_time=40.0, params={"model.spring.period_s": 100.0})
    x = ds["state"].values
    assert np.all(np.isfinite(x))
    step = np.max(np.abs(np.diff(x, axis=0)), axis=1)
    t = ds.time.values[1:]
    before = step[(t > 60) & (t < 100)].max()
    during = step[(t >= 100) & (t <= 112)].max()
    after = step[t > 150].max()
    # the states move by no more per step while the speed changes than in the steady runs on
    # either side (the encounter frequency rises from 0.70 to 0.99 rad/s, hence "after")
    assert during <= 1.5 * max(before, after)
    speed = ds["ship.speed"].values
    assert speed[0] == 0.0 and speed[-1] == 6.0


def test_speed_schedule_distance_is_the_exact_integral():
    s = SpeedSchedule((np.array([10.0, 20.0]), np.array([2.0, 4.0])))
    t = np.array([0.0, 5.0, 10.0, 15.0, 20.0, 30.0])
    # 2 m/s up to t = 10, linear to 4 m/s at 20, then 4 m/s
    expect = np.array([0.0, 10.0, 20.0, 20.0 + 5 * 2 + 0.5 * 0.2 * 25, 50.0, 90.0])
    np.testing.assert_allclose(s.distance(t), expect)
