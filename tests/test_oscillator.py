"""Analytic behaviour of the 1-DOF oscillator (seakeep_model.motion.oscillator)."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.oscillator import (
    Oscillator,
    damping_from_half_power,
    free_response,
    half_power_tunings,
    magnification,
    peak_magnification,
    peak_tuning,
    phase_lag_deg,
)

KAPPAS = np.array([0.01, 0.05, 0.1, 0.2, 0.4, 0.6])


def test_magnification_limits():
    # slow forcing: the motion is the static one, mu -> 1 (error O(Lambda^2) = 1e-8 here)
    assert np.allclose(magnification(1e-4, KAPPAS), 1.0, atol=1e-7)
    # fast forcing: mu ~ 1/Lambda^2 -> 0 (relative error O(1/Lambda^2) = 1e-8)
    lam = 1e4
    assert np.allclose(magnification(lam, KAPPAS) * lam**2, 1.0, rtol=1e-6)
    # at resonance mu = 1/(2 kappa) (book eq. 4.32), exact algebra: machine precision
    assert np.allclose(magnification(1.0, KAPPAS), 1.0 / (2.0 * KAPPAS), rtol=1e-12)
    # undamped: 1/|1 - Lambda^2|
    assert np.isclose(magnification(2.0, 0.0), 1.0 / 3.0, rtol=1e-12)


def test_peak_location_and_height_match_a_brute_force_maximum():
    lam = np.linspace(0.0, 1.5, 300001)  # step 5e-6
    for kap in KAPPAS[KAPPAS < 1 / np.sqrt(2)]:
        mu = magnification(lam, kap)
        i = int(np.argmax(mu))
        # the peak is flat: its location is found to ~ sqrt(step) precision, the height to ~step
        assert abs(lam[i] - peak_tuning(kap)) < 2e-3
        assert np.isclose(mu[i], peak_magnification(kap), rtol=1e-8)
        assert np.isclose(peak_tuning(kap), np.sqrt(1 - 2 * kap**2), rtol=1e-14)


def test_no_peak_above_one_over_root_two():
    # kappa >= 1/sqrt(2): mu decreases monotonically from mu(0) = 1 (book: "no peak")
    lam = np.linspace(0, 3, 3001)
    mu = magnification(lam, 0.75)
    assert np.all(np.diff(mu) <= 0.0)
    assert peak_tuning(0.75) == 0.0 and peak_magnification(0.75) == 1.0


def test_phase_lag_quadrants():
    # 90 deg at resonance for any damping (exact: atan2(x, 0))
    assert np.allclose(phase_lag_deg(1.0, KAPPAS), 90.0, atol=1e-12)
    # 0 -> 180 monotonically through resonance; in phase at Lambda = 0
    lam = np.linspace(0, 5, 501)
    eps = phase_lag_deg(lam, 0.1)
    assert eps[0] == 0.0 and np.all(np.diff(eps) > 0.0) and eps[-1] < 180.0
    assert phase_lag_deg(1e6, 0.1) > 179.99
    # the book's principal value equals atan2 below resonance and is 180 deg less above it
    below, above = np.array([0.3, 0.9]), np.array([1.1, 3.0])
    assert np.allclose(phase_lag_deg(below, 0.1, principal_value=True), phase_lag_deg(below, 0.1))
    assert np.allclose(
        phase_lag_deg(above, 0.1, principal_value=True), phase_lag_deg(above, 0.1) - 180.0
    )
    assert phase_lag_deg(1.0, 0.1, principal_value=True) == 90.0


def test_vectorised_broadcasting():
    lam = np.linspace(0.1, 2, 7)[:, None]
    out = magnification(lam, KAPPAS[None, :])
    assert out.shape == (7, KAPPAS.size)
    assert np.isclose(out[3, 2], magnification(lam[3, 0], KAPPAS[2]))


@pytest.mark.parametrize("kappa", [0.0, 0.05, 0.7, 1.0, 1.0 + 1e-7, 2.0, 10.0])
def test_free_response_matches_numerical_integration_in_every_regime(kappa):
    osc = Oscillator.from_damping_factor(a=3.0, c=12.0, damping_factor=kappa)
    t = np.linspace(0.0, 20.0, 201)
    resp = osc.free_response(t, x0=0.4, v0=-1.1)
    sol = solve_ivp(
        lambda _t, y: [y[1], -(osc.b * y[1] + osc.c * y[0]) / osc.a],
        (0.0, 20.0), [0.4, -1.1], t_eval=t, rtol=1e-11, atol=1e-13,
    )
    # integrator tolerance 1e-11 relative: agreement to 1e-8 leaves margin for accumulation
    assert np.allclose(resp.displacement, sol.y[0], atol=1e-8)
    assert np.allclose(resp.velocity, sol.y[1], atol=1e-8)
    assert resp.displacement[0] == pytest.approx(0.4) and resp.velocity[0] == pytest.approx(-1.1)


def test_free_response_without_restoring_is_non_oscillatory():
    # c = 0 (sway, yaw): x = x0 + v0 (1 - e^{-2 nu t}) / (2 nu), no natural frequency
    osc = Oscillator(a=2.0, b=0.8, c=0.0)
    t = np.linspace(0, 30, 61)
    resp = osc.free_response(t, x0=1.0, v0=0.5)
    nu = 0.2
    assert np.allclose(resp.displacement, 1.0 + 0.5 * (1 - np.exp(-2 * nu * t)) / (2 * nu))
    assert osc.regime == "no restoring" and osc.natural_period == np.inf


def test_energy_decay_of_free_response_matches_the_damping():
    # dE/dt = -b v^2: E(t) - E(0) = -int_0^t b v^2 dt
    osc = Oscillator.from_damping_factor(a=5.0e6, c=2.0e7, damping_factor=0.08)
    t = np.linspace(0.0, 30.0, 30001)
    resp = osc.free_response(t, x0=0.3, v0=0.2)
    energy = osc.energy(resp.displacement, resp.velocity)
    dissipated = osc.b * np.concatenate(
        ([0.0], np.cumsum(0.5 * (resp.velocity[1:] ** 2 + resp.velocity[:-1] ** 2) * np.diff(t)))
    )
    # trapezoid error ~ (dt * wn)^2 / 12 ~ 1e-7 of the energy
    assert np.allclose(energy, energy[0] - dissipated, rtol=0, atol=1e-6 * energy[0])
    # and the book's decay envelope: peaks of energy fall as e^{-2 nu t}
    assert energy[-1] < energy[0] * np.exp(-2 * osc.decay_constant * 30.0) * 1.3


def test_characteristic_numbers():
    osc = Oscillator(a=4.0, b=1.6, c=100.0)
    assert osc.natural_frequency == pytest.approx(5.0)
    assert osc.decay_constant == pytest.approx(0.2)
    assert osc.damping_factor == pytest.approx(0.04)
    assert osc.critical_damping == pytest.approx(40.0)
    assert osc.damped_frequency == pytest.approx(np.sqrt(25.0 - 0.04))
    assert osc.damped_period == pytest.approx(osc.natural_period / np.sqrt(1 - 0.04**2))
    assert osc.regime == "underdamped"
    assert Oscillator.from_damping_factor(1.0, 1.0, 1.0).regime == "critical"
    assert Oscillator.from_damping_factor(1.0, 1.0, 3.0).regime == "overdamped"
    assert np.isnan(Oscillator.from_damping_factor(1.0, 1.0, 3.0).damped_frequency)


def test_forced_response_steady_state_and_initial_conditions():
    osc = Oscillator.from_damping_factor(a=2.0e3, c=8.0e3, damping_factor=0.15)
    we = 2.6
    t = np.linspace(0, 200, 20001)
    resp = osc.forced_response(t, f0=500.0, omega_e=we, x0=0.1, v0=-0.2, force_phase_deg=30.0)
    assert resp.displacement[0] == pytest.approx(0.1, abs=1e-12)
    assert resp.velocity[0] == pytest.approx(-0.2, abs=1e-12)
    # steady amplitude = static amplitude x magnification; lag = book eq. 4.8f (atan2)
    lam = we / osc.natural_frequency
    amp = 500.0 / 8.0e3 * magnification(lam, 0.15)
    assert np.abs(resp.steady).max() == pytest.approx(amp, rel=1e-6)  # sampling of the max
    lag = phase_lag_deg(lam, 0.15)
    expected = amp * np.cos(we * t + np.radians(30.0) - np.radians(lag))
    assert np.allclose(resp.steady, expected, atol=1e-12)
    # the transient dies out: after 200 s, e^{-nu t} ~ 1e-26
    assert abs(resp.transient[-1]) < 1e-12
    # the ODE holds: a x'' + b x' + c x = F
    force = 500.0 * np.cos(we * t + np.radians(30.0))
    residual = osc.a * resp.acceleration + osc.b * resp.velocity + osc.c * resp.displacement
    assert np.allclose(residual, force, atol=1e-9 * 500.0)


def test_half_power_round_trips():
    for kap in (0.02, 0.1, 0.2, 0.3):
        lo, hi = half_power_tunings(kap, level="peak")
        # the crossings really are at mu_max / sqrt(2) (exact algebra: 1e-12)
        assert np.allclose(magnification(np.array([lo, hi]), kap),
                           peak_magnification(kap) / np.sqrt(2), rtol=1e-12)
        assert damping_from_half_power(lo, hi, method="exact") == pytest.approx(kap, rel=1e-12)
        lo_r, hi_r = half_power_tunings(kap, level="resonance")
        assert np.allclose(magnification(np.array([lo_r, hi_r]), kap),
                           np.sqrt(2) / (4 * kap), rtol=1e-12)
        assert damping_from_half_power(lo_r, hi_r, method="resonance") == pytest.approx(kap)
    # the book's (Lambda1 - Lambda2)/2 is good only for light damping: 0.3 % at kappa = 0.02
    lo, hi = half_power_tunings(0.02, level="resonance")
    assert damping_from_half_power(lo, hi, method="book") == pytest.approx(0.02, rel=3e-3)


def test_bad_input_is_a_clear_error():
    with pytest.raises(SeakeepError, match="a must be > 0"):
        Oscillator(a=0.0, b=1.0, c=1.0)
    with pytest.raises(SeakeepError, match="damping"):
        Oscillator(a=1.0, b=-1.0, c=1.0)
    with pytest.raises(SeakeepError, match="tuning"):
        magnification(-1.0, 0.1)
    with pytest.raises(SeakeepError, match="undamped resonance"):
        Oscillator(1.0, 0.0, 4.0).forced_response(np.array([0.0, 1.0]), 1.0, 2.0)
    with pytest.raises(SeakeepError, match="method"):
        damping_from_half_power(0.9, 1.1, method="nope")


def test_free_response_function_broadcasts_over_parameters():
    t = np.linspace(0, 10, 11)[:, None]
    nu = np.array([0.0, 0.5, 2.0, 5.0])[None, :]
    x, v = free_response(t, 2.0, nu, 1.0, 0.0)
    assert x.shape == (11, 4)
    # critical column (nu = wn = 2): x = (1 + 2 t) e^{-2t}
    assert np.allclose(x[:, 2], (1 + 2 * t[:, 0]) * np.exp(-2 * t[:, 0]))
