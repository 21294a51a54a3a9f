"""Decay-test analysis (seakeep_model.motion.decay): synthetic decays of known damping, the
book's extinction-curve example (Table 4.14) and Example 4.22."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.decay import (
    analyse_decay,
    damping_factor_from_extinction,
    equivalent_linear_damping,
    extinction_coefficient_from_point,
    extinction_curve,
    find_peaks,
    fit_extinction,
)
from seakeep_model.motion.oscillator import Oscillator

G = 32.2


@pytest.mark.parametrize("kappa", [0.02, 0.08, 0.2])
def test_linear_decay_recovers_the_exact_damping(kappa):
    osc = Oscillator.from_damping_factor(a=2.0e9, c=8.0e8, damping_factor=kappa)  # roll, SI
    t = np.arange(0.0, 12 * osc.damped_period, 0.1)  # ~ 16 samples per damped period / 2
    phi = osc.free_response(t, x0=np.radians(15.0), v0=0.0).displacement
    res = analyse_decay(t, phi, virtual_inertia=osc.a, min_amplitude=1e-9)
    # parabolic peak interpolation at ~60 samples per period: peak times and values to
    # ~1e-5 relative, so the identified numbers agree to 1e-4
    assert res.damped_period == pytest.approx(osc.damped_period, rel=1e-4)
    assert res.decay_constant == pytest.approx(osc.decay_constant, rel=1e-4)
    assert res.natural_frequency == pytest.approx(osc.natural_frequency, rel=1e-4)
    assert res.damping_factor == pytest.approx(kappa, rel=1e-4)
    assert res.damping_linear == pytest.approx(osc.b, rel=1e-4)
    # the extinction curve of a linear decay is a straight line through the origin with
    # slope 2 tanh(h/2), h = pi kappa/sqrt(1 - kappa^2), which inverts exactly to kappa
    h = np.pi * kappa / np.sqrt(1 - kappa**2)
    assert res.extinction_linear.a == pytest.approx(2 * np.tanh(h / 2), rel=1e-4)
    assert damping_factor_from_extinction(res.extinction_linear.a) == pytest.approx(kappa, 1e-4)
    # the book's a = pi kappa is its small-damping limit: 0.03 % off at kappa = 0.02
    if kappa == 0.02:
        assert damping_factor_from_extinction(res.extinction_linear.a, exact=False) \
            == pytest.approx(kappa, rel=1e-3)
    # peaks alternate in sign, one per half period
    assert np.all(np.sign(res.peaks.values[1:]) == -np.sign(res.peaks.values[:-1]))


def test_quadratic_damping_is_identified_from_the_extinction_curve():
    a, c = 1.0e9, 4.0e8
    b1 = 2 * 0.02 * np.sqrt(a * c)
    b2 = 0.3 * a  # N m s^2 / rad^2: strong quadratic (eddy, bilge-keel) damping
    sol = solve_ivp(
        lambda _t, y: [y[1], -(b1 * y[1] + b2 * y[1] * abs(y[1]) + c * y[0]) / a],
        (0.0, 300.0), [np.radians(20.0), 0.0], t_eval=np.arange(0.0, 300.0, 0.05),
        rtol=1e-10, atol=1e-12,
    )
    res = analyse_decay(sol.t, sol.y[0], virtual_inertia=a)
    got_b1, got_b2 = res.damping_quadratic
    # the half-swing energy balance at the mean amplitude is first order in the decrement:
    # 0.2 % on b1 and 0.5 % on b2 here; 2 % leaves margin
    assert got_b1 == pytest.approx(b1, rel=0.02)
    assert got_b2 == pytest.approx(b2, rel=0.02)
    # a linear fit cannot represent it: the decrement ratio grows with amplitude
    assert res.extinction_quadratic.rms_residual < 0.05 * res.extinction_linear.rms_residual
    # the equivalent linear damping at 10 deg, wn: b1 + 8/(3 pi) w A b2
    w = np.sqrt(c / a)
    b_eq = equivalent_linear_damping(got_b1, got_b2, np.radians(10.0), w)
    assert b_eq == pytest.approx(b1 + 8 / (3 * np.pi) * w * np.radians(10.0) * b2, rel=0.02)


def test_noisy_record_with_offset():
    osc = Oscillator.from_damping_factor(a=1.0, c=0.25, damping_factor=0.06)
    t = np.arange(0.0, 250.0, 0.2)
    clean = osc.free_response(t, x0=0.2, v0=0.0).displacement
    rng = np.random.default_rng(7)
    noisy = clean + 0.03 + rng.normal(0.0, 5e-4, t.size)  # 0.25 % noise, 0.03 rad heel
    res = analyse_decay(t, noisy, offset=0.03, min_amplitude=0.01)
    # noise 5e-4 on peaks >= 0.01: each ln-amplitude within ~5 %, ten peaks or more in the
    # log-linear fit: kappa to ~3 %
    assert res.damping_factor == pytest.approx(0.06, rel=0.03)
    assert res.damped_period == pytest.approx(osc.damped_period, rel=0.005)


def test_peak_finding_edges():
    t = np.linspace(0, 10, 1001)
    x = np.cos(2 * np.pi * 0.5 * t) * np.exp(-0.1 * t)  # released from rest at t = 0
    # start excluded; first trough where tan(pi t) = -0.1/pi; parabola at dt = 0.01: 1e-5
    first = 1.0 - np.arctan(0.1 / np.pi) / np.pi
    assert find_peaks(t, x).times[0] == pytest.approx(first, abs=1e-5)
    with_start = find_peaks(t, x, include_start=True)
    assert with_start.times[0] == 0.0 and with_start.values[0] == 1.0
    with pytest.raises(SeakeepError, match="increase"):
        find_peaks(t[::-1], x)
    with pytest.raises(SeakeepError, match="at least 3"):
        analyse_decay(t[:150], x[:150])


# Extinction-curve example (no number), Table 4.14: successive roll amplitudes, degrees
BOOK_AMPLITUDES = np.array([15.0, 11.0, 8.5, 6.5, 5.0, 4.1, 3.3, 2.6])


def test_book_extinction_curve_example_table_4_14():
    mean, dec = extinction_curve(BOOK_AMPLITUDES)
    assert mean == pytest.approx([13.0, 9.75, 7.5, 5.75, 4.55, 3.70, 2.95])
    assert dec == pytest.approx([4.0, 2.5, 2.0, 1.5, 0.9, 0.8, 0.7])
    # the book fairs the curve by eye and takes one point: 2.1 deg at 7 deg -> K1 = 0.3,
    # giving 3 deg at 10 deg and 1.5 deg at 5 deg
    k1 = extinction_coefficient_from_point(7.0, 2.1)
    assert k1 == pytest.approx(0.3)
    assert (k1 * 10.0, k1 * 5.0) == (pytest.approx(3.0), pytest.approx(1.5))
    # least squares through the origin over all seven swings (sum m d / sum m^2 =
    # 109.12/396.47 by hand) gives a lower slope than the book's faired 0.3
    lin = fit_extinction(mean, dec, "linear")
    assert lin.a == pytest.approx(109.12 / 396.47, rel=1e-4)
    assert lin.a == pytest.approx(0.275, abs=0.0005)
    # the ratio falls from 0.31 to 0.24 with amplitude: quadratic damping (b > 0)
    quad = fit_extinction(mean, dec, "quadratic")
    assert quad.b > 0.0 and quad.rms_residual < lin.rms_residual
    # K1 = 0.3 -> kappa = K1/pi = 0.095 (book's relation); exact linear inversion 0.0958
    assert damping_factor_from_extinction(0.3, exact=False) == pytest.approx(0.0955, abs=5e-5)
    assert damping_factor_from_extinction(0.3) == pytest.approx(0.0958, abs=5e-5)


def test_example_4_22_roll_decay_after_three_oscillations():
    # k_xx 30.8 ft, GM 4.84 ft, 15,000 tons, b = 32,000 ft-ton-s, 20 % added inertia, 7 deg
    a = 1.2 * 15000.0 / G * 30.8**2
    osc = Oscillator(a, 32000.0, 15000.0 * 4.84)
    # book: 2 nu = 0.0603, nu = 0.0301 (0.03017 truncated), wn^2 = 0.137, wd = 0.369
    assert 2 * osc.decay_constant == pytest.approx(0.0603, abs=0.00005)
    assert osc.decay_constant == pytest.approx(0.0301, abs=0.0001)
    assert osc.natural_frequency**2 == pytest.approx(0.137, abs=0.0005)
    assert osc.damped_frequency == pytest.approx(0.369, abs=0.0005)
    # D = nu C/wd = 0.571 deg (book, from its truncated nu; 0.5727 unrounded)
    assert osc.decay_constant * 7.0 / osc.damped_frequency == pytest.approx(0.571, abs=0.002)
    # after 3 periods, t = 51 s: book 1.50 deg (1.496 unrounded)
    phi_51 = osc.free_response(np.array([51.0]), x0=7.0, v0=0.0).displacement[0]
    assert phi_51 == pytest.approx(1.50, abs=0.005)
    # and the decay analysis of the record gives back the book's damping
    t = np.arange(0.0, 150.0, 0.25)
    record = np.radians(osc.free_response(t, x0=7.0, v0=0.0).displacement)
    res = analyse_decay(t, record, virtual_inertia=a, include_start=True)
    assert np.degrees(res.peaks.values[0]) == 7.0
    # the 6th peak after the start (3 full periods) is 7 e^{-nu 3 Td}
    assert np.degrees(abs(res.peaks.values[6])) == pytest.approx(
        7.0 * np.exp(-osc.decay_constant * 3 * osc.damped_period), rel=1e-4
    )
    assert res.damped_period == pytest.approx(2 * np.pi / 0.369, rel=2e-3)  # book's wd 3 fig.
    assert res.damping_linear == pytest.approx(32000.0, rel=1e-4)  # interpolation: 1e-5
