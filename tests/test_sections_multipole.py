"""Ursell-Tasai multipoles on Lewis sections: published values, energy, limits, symmetries."""

import math

import numpy as np
import pytest

from seakeep_model.sections.lewis import fit_lewis, sway_added_mass_zero
from seakeep_model.sections.multipole import solve_lewis, solve_lewis_infinite

RHO, G = 1025.0, 9.81
CIRCLE = fit_lewis(2.0, 1.0, math.pi / 4)          # R = 1 m
HALF_CIRCLE_MASS = RHO * math.pi / 2               # rho pi R^2 / 2


def _omega(kr: np.ndarray, r: float = 1.0) -> np.ndarray:
    return np.sqrt(np.asarray(kr) * G / r)


def test_circle_heave_matches_ursell():
    """Half-immersed circle in heave, Ursell (1949), Vugts (1968) circular-cylinder curves:
    C33 = a33/(rho pi R^2/2) falls from the low-frequency log rise to its minimum of about 0.6
    near omega^2 R/g = 0.8-1 and tends to 1 at high frequency (tested separately); the wave
    amplitude ratio rises monotonically from 0 towards its maximum near omega^2 R/g = 1.5-2.
    Tolerance +-0.02 on C33: the precision to which the published curve is read. The level
    of Abar (0.865 at KR = 1.5 here) is pinned by the energy test and the Frank comparison,
    not by a quoted table value."""
    kr = np.array([0.1, 0.4, 0.8, 1.0, 1.5, 2.0])
    r = solve_lewis(CIRCLE, _omega(kr), RHO, G)
    c33 = r.a33 / HALF_CIRCLE_MASS
    assert c33[2] == pytest.approx(0.60, abs=0.02)
    assert np.argmin(c33) in (2, 3)                     # minimum near KR = 0.8-1
    assert c33[0] > 1.3                                 # log rise at low frequency
    assert r.heave_wave_ratio[4] == pytest.approx(0.865, abs=0.01)   # regression value
    assert np.all(np.diff(r.heave_wave_ratio[:5]) > 0)


def test_circle_heave_converged_in_the_number_of_multipoles():
    """12 against 20 multipoles: the coefficients agree to 1e-3 (the series is converged)."""
    om = _omega([0.2, 0.8, 1.5, 2.5])
    a = solve_lewis(CIRCLE, om, RHO, G, n_multipoles=12)
    b = solve_lewis(CIRCLE, om, RHO, G, n_multipoles=20)
    for name in ("a33", "b33", "a22", "b22"):
        x, y = getattr(a, name), getattr(b, name)
        assert np.max(np.abs(x - y)) < 1e-3 * np.max(np.abs(y)), name


@pytest.mark.parametrize("h, sigma", [(1.0, math.pi / 4), (2.0, 0.9), (0.6, 0.8),
                                      (1.0, 0.6)])
def test_damping_equals_radiated_wave_energy(h, sigma):
    """b = rho g^2 Abar^2/omega^3 (deep water, waves on both sides): pressure integration
    against the far-field wave amplitude, two independent routes. Tolerance 0.3 %: the
    residual of the truncated Neumann fit (measured 0.01-0.1 %)."""
    fit = fit_lewis(2 * h, 1.0, sigma)
    om = np.sqrt(np.array([0.1, 0.5, 1.0, 2.0]) * G / h)
    r = solve_lewis(fit, om, RHO, G)
    assert r.b33 == pytest.approx(RHO * G**2 * r.heave_wave_ratio**2 / om**3, rel=3e-3)
    assert r.b22 == pytest.approx(RHO * G**2 * r.sway_wave_ratio**2 / om**3, rel=3e-3)
    assert np.all(r.b33 > 0) and np.all(r.b22 > 0)


def test_heave_low_frequency_limits():
    """omega -> 0: the source strength is fixed by the flux B, so a33 ~ -(rho B^2/pi) ln K
    (d a33/d ln K -> -rho B^2/pi) and b33 -> rho omega B^2 (Abar -> K B). Tolerance 1 %:
    the next terms are O(K ln K) at K B = 2e-5."""
    b = 2.0
    k = np.array([1e-5, 1e-4])
    r = solve_lewis(CIRCLE, np.sqrt(k * G), RHO, G)
    slope = np.diff(r.a33)[0] / np.diff(np.log(k))[0]
    assert slope == pytest.approx(-RHO * b**2 / math.pi, rel=1e-2)
    assert r.b33[0] / (RHO * math.sqrt(k[0] * G) * b**2) == pytest.approx(1.0, rel=1e-3)


def test_heave_high_frequency_limit():
    """omega -> inf: C33 -> 1 for the circle (Landweber-Macagno); at K R = 100 within 1 %."""
    r = solve_lewis(CIRCLE, _omega([100.0]), RHO, G)
    assert r.a33[0] / HALF_CIRCLE_MASS == pytest.approx(1.0, abs=1e-2)


def test_circle_has_no_roll_about_its_centre():
    """Every normal of the circle passes through O1: a44 = b44 = a24 = b24 = 0."""
    r = solve_lewis(CIRCLE, _omega([0.3, 1.0, 2.0]), RHO, G)
    scale = HALF_CIRCLE_MASS
    for name in ("a44", "b44", "a42", "b42", "a24", "b24"):
        assert np.max(np.abs(getattr(r, name))) < 1e-9 * scale, name


@pytest.mark.parametrize("h, sigma", [(2.0, 0.9), (0.6, 0.8), (1.0, 0.95)])
def test_sway_roll_reciprocity_and_roll_damping_lever(h, sigma):
    """a24 = a42, b24 = b42 (Green's theorem) and b44 = b22 l_w^2, i.e. N_theta = N l_w^2
    (one outgoing antisymmetric wave). Tolerance 0.2 %: truncation (measured < 0.03 %)."""
    fit = fit_lewis(2 * h, 1.0, sigma)
    r = solve_lewis(fit, np.sqrt(np.array([0.1, 0.5, 1.0, 2.0]) * G / h), RHO, G)
    assert r.a24 == pytest.approx(r.a42, rel=2e-3)
    assert r.b24 == pytest.approx(r.b42, rel=2e-3)
    assert r.b44 == pytest.approx(r.b42**2 / r.b22, rel=2e-3)


def test_tasai_appendix_lewis_example():
    """Tasai (1971) appendix, as the reference notes state it: Lewis section H0 = B/2T = 2.0,
    sigma = 0.9 (inferred by the notes), low-frequency values from his ref. 8:
    K0 = m'/(rho S) = 0.7 and l_eta/T = -0.8.
    l_eta (from O1, downward +, Tasai sign l_eta = -A42/A22 in body axes) is reproduced:
    -0.817 at omega -> 0, i.e. -0.8 to the paper's one digit.
    K0 is NOT: the omega -> 0 sway added mass of this Lewis form is the double-body value
    0.547 rho S (closed form, independently checked), and the frequency-dependent maximum is
    0.67 rho S near omega^2 B/2g = 0.3; 0.7 must belong to another frequency or definition
    in ref. 8 (not in the notes). We assert what the physics gives."""
    t = 1.0
    fit = fit_lewis(4.0 * t, t, 0.9)
    r = solve_lewis(fit, np.array([1e-3]), RHO, G)
    l_eta = -r.a42[0] / r.a22[0]
    assert l_eta / t == pytest.approx(-0.8, abs=0.05)        # the paper's one digit
    s = 0.9 * 4.0 * t * t
    assert r.a22[0] / (RHO * s) == pytest.approx(sway_added_mass_zero(fit, RHO) / (RHO * s),
                                                 rel=1e-3)
    assert r.a22[0] / (RHO * s) == pytest.approx(0.547, abs=0.002)


def test_book_example_4_1_and_4_2_chart_readings():
    """Book Examples 4.1/4.2 (reference notes, uncoupled heave): omega^2 B/2g = 0.932,
    B/T = 2.266: beta = 0.993 -> C = 0.98, Abar = 0.570; beta = 0.928 -> C = 0.84,
    Abar = 0.660, read from Lewis-form charts (Figs 4.4, 4.6). Tolerance 0.04 in C and
    0.03 in Abar: chart-reading precision of the book (two digits off a small figure)."""
    b, t = 2.266, 1.0
    om = np.array([math.sqrt(0.932 * 2 * G / b)])
    for beta, c_book, abar_book in ((0.993, 0.98, 0.570), (0.928, 0.84, 0.660)):
        r = solve_lewis(fit_lewis(b, t, beta), om, RHO, G)
        assert r.a33[0] / (RHO * math.pi * b**2 / 8) == pytest.approx(c_book, abs=0.04)
        assert r.heave_wave_ratio[0] == pytest.approx(abar_book, abs=0.03)


def test_infinite_frequency_sway_of_the_circle():
    """phi = 0 on the surface, sway of the half-immersed circle: no closed form; the series
    converges slowly (waterline singularity) to a22/(rho pi R^2/2) = 0.405 (12 terms 0.4048,
    30 terms 0.4052). The finite-frequency curve approaches it from below."""
    lim = solve_lewis_infinite(CIRCLE, RHO)
    assert lim.a22 / HALF_CIRCLE_MASS == pytest.approx(0.405, abs=2e-3)
    r = solve_lewis(CIRCLE, _omega([5.0, 20.0]), RHO, G)
    assert r.a22[0] < r.a22[1] < lim.a22


@pytest.mark.parametrize("h, sigma, n_min", [(2.0, 0.72, 12), (10.0, 0.78, 48),
                                             (0.2, 0.77, 24)])
def test_truncation_is_chosen_until_converged(h, sigma, n_min):
    """Near-plate forms need many multipoles (12 give a 97 % residual at B/2T = 10): the
    ladder 12, 24, 48, 96 stops when the Neumann residual is < 3 % and the damping matches
    the radiated energy to 0.2 %; the answer then agrees with a 96-term solution to 0.5 %
    of each coefficient's largest value."""
    fit = fit_lewis(2 * h, 1.0, sigma)
    om = np.sqrt(np.array([0.05, 0.5, 1.0, 2.0, 4.0]) * G / h)
    r = solve_lewis(fit, om, RHO, G)
    assert r.converged and r.n_multipoles >= n_min
    ref = solve_lewis(fit, om, RHO, G, n_multipoles=96)
    for name in ("a33", "b33", "a22", "b22", "a44", "b44"):
        x, y = getattr(r, name), getattr(ref, name)
        assert np.max(np.abs(x - y)) < 5e-3 * np.max(np.abs(y)), name


def test_unconverged_series_is_reported():
    """A nearly vertical plate, B/2T = 0.05, sigma = 0.99, at low frequency: 96 multipoles
    are not enough (residual 6 % against the 3 % tolerance)."""
    fit = fit_lewis(0.1, 1.0, 0.99)
    r = solve_lewis(fit, np.sqrt(np.array([0.01, 0.05, 0.1]) * G / 0.05), RHO, G)
    assert not r.converged and r.n_multipoles == 96
