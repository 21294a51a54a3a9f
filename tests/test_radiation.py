"""Radiation memory: frequency-domain identification of the retardation kernel."""

import numpy as np
import pytest
import scipy.special

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.radiation import (
    fit_displacement_kernel,
    fit_kernel,
    fit_radiation,
    k_from,
    response_weights,
)
from seakeep_model.symbolic.synthetic import ADDED_MASS_INF, KERNELS, kernel_response

OMEGA = np.geomspace(0.1, 5.0, 80)


def _data(terms, a_inf, omega=OMEGA):
    k = kernel_response(terms, omega)
    return a_inf + k.imag / omega, k.real


def test_known_rational_heave_kernel_is_recovered_exactly():
    # heave kernel of the synthetic ship: two passive 2nd-order terms -> a 4th-order K(s)
    terms = KERNELS[(2, 2)]
    a, b = _data(terms, ADDED_MASS_INF[(2, 2)])
    fit = fit_kernel(OMEGA, a, b, ADDED_MASS_INF[(2, 2)], tol=1e-8)
    assert fit.order == 4
    assert fit.error < 1e-8  # exact data of a 4th-order rational: only round-off remains
    true_poles = np.concatenate([np.roots([1, 2 * z * w0, w0**2]) for _, z, w0 in terms])
    np.testing.assert_allclose(np.sort_complex(fit.poles), np.sort_complex(true_poles),
                               rtol=1e-6)
    # the fitted kernel extrapolates like the true one far outside the data
    w_out = np.array([0.01, 20.0])
    np.testing.assert_allclose(fit.kernel(w_out), kernel_response(terms, w_out), rtol=1e-5)
    assert not fit.passivity_enforced


def test_infinite_frequency_added_mass_is_estimated_from_exact_data():
    terms = KERNELS[(2, 2)]
    a_inf = ADDED_MASS_INF[(2, 2)]
    a, b = _data(terms, a_inf)
    fit = fit_kernel(OMEGA, a, b, None, tol=1e-8)
    assert fit.a_inf_estimated
    assert fit.a_inf == pytest.approx(a_inf, rel=1e-6)  # exact rational data: round-off only


def _gaussian_heave_data(omega):
    """A non-rational, causal kernel K(t) = k0 exp(-a t^2) cos(b t) (heave-like: a damping
    hump at w ~ b, B(0) ~ 2 % of the peak), with A, B in closed form (Dawson function)."""
    k0, a, b = 2.0e7, 0.09, 1.2
    ra = np.sqrt(a)
    damp = k0 * 0.25 * np.sqrt(np.pi / a) * (np.exp(-((b - omega) ** 2) / (4 * a))
                                             + np.exp(-((b + omega) ** 2) / (4 * a)))
    sine = k0 / (2 * ra) * (scipy.special.dawsn((omega + b) / (2 * ra))
                            + scipy.special.dawsn((omega - b) / (2 * ra)))
    a_inf = 3.0e6
    return a_inf - sine / omega, damp, a_inf


def test_realistic_heave_kernel_fits_within_two_percent_stable_and_passive():
    omega = np.linspace(0.2, 3.0, 40)
    a, b, a_inf = _gaussian_heave_data(omega)
    fit = fit_kernel(omega, a, b, a_inf, tol=0.02)
    # 2 %: the default order-search tolerance; a non-rational kernel needs order 5 for it
    assert fit.error < 0.02
    assert fit.order <= 8
    assert np.all(fit.poles.real < 0)
    dense = np.geomspace(0.02, 30.0, 2000)
    # passive: Re K >= 0 everywhere; enforced on a 400-point log grid, so between its points
    # a violation of order 1e-7 of max|K| may remain
    assert np.min(fit.kernel(dense).real) >= -1e-6 * np.max(np.abs(b))
    # the fit reproduces A and B themselves, not only K
    kk = k_from(a, b, omega, a_inf)
    assert np.max(np.abs(fit.damping(omega) - b)) < 0.03 * np.max(np.abs(kk))
    assert abs(fit.kernel(np.array([1e-4]))[0]) < 1e-3 * np.max(np.abs(kk))  # K(0) = 0


def test_non_passive_fit_of_a_diagonal_term_is_made_passive():
    # exact data of a rational kernel whose real part goes negative at high frequency
    s = 1j * OMEGA
    k = (3.0e6 * s**2 + 5.0e6 * s) / (s**3 + 1.1 * s**2 + 2.3 * s + 0.9)
    assert np.min(k.real) < 0
    loose = fit_kernel(OMEGA, 1e6 + k.imag / OMEGA, k.real, 1e6, diagonal=False, tol=1e-8)
    assert loose.min_real < -0.01 and not loose.passivity_enforced  # reported, not changed
    fit = fit_kernel(OMEGA, 1e6 + k.imag / OMEGA, k.real, 1e6, diagonal=True, tol=0.05)
    assert fit.passivity_enforced
    assert fit.min_real >= -1e-6  # SLSQP constraint tolerance on the normalised kernel
    assert np.all(fit.poles.real < 0)


def test_fit_radiation_assembles_the_significant_pairs():
    from seakeep_model.symbolic.synthetic import synthetic_database

    db = synthetic_database()
    rad = fit_radiation(db.omega_e, db.added_mass[0], db.damping[0], db.added_mass_inf[0],
                        tol=1e-6)
    assert {(f.i, f.j) for f in rad.fits} == set(KERNELS)
    assert rad.n_states == sum(2 * len(t) for t in KERNELS.values())
    k = rad.kernel(OMEGA)
    for (i, j), terms in KERNELS.items():
        np.testing.assert_allclose(k[:, i, j], kernel_response(terms, OMEGA),
                                   atol=1e-6 * np.max(np.abs(kernel_response(terms, OMEGA))))
    assert np.max(np.linalg.eigvals(rad.a).real) < 0
    info = rad.info()
    assert info["n_states"] == rad.n_states and len(info["pairs"]) == len(KERNELS)
    # the synthetic 6x6 kernel is passive as a matrix (sway-roll block positive definite)
    assert info["matrix_passivity_min"] >= -1e-9


def test_bad_input_is_a_clear_error():
    with pytest.raises(SeakeepError, match="increasing"):
        fit_kernel(np.array([1.0, 0.5, 2.0, 3.0]), np.ones(4), np.ones(4), 1.0)
    with pytest.raises(SeakeepError, match="NaN"):
        fit_kernel(OMEGA, np.full(80, np.nan), np.ones(80), 1.0)


def test_displacement_kernel_recovers_stiffness_damping_and_memory():
    # G(s) = S + D s + R(s) with a known stable R: the speed-term form (e.g. STF G_2,55)
    s = 1j * OMEGA
    stiff, damp = -4.0e6, 2.5e5
    r = 3.0e6 / (s**2 + 1.2 * s + 1.5)
    fit = fit_displacement_kernel(OMEGA, stiff + damp * s + r, tol=1e-9)
    assert fit.order == 2
    assert fit.stiffness == pytest.approx(stiff, rel=1e-6)  # exact data: round-off only
    assert fit.damping == pytest.approx(damp, rel=1e-6)
    assert np.all(fit.poles.real < 0)
    # a pure stiffness + damping needs no states
    assert fit_displacement_kernel(OMEGA, stiff + damp * s, tol=1e-9).order == 0


def test_response_weights_peak_at_the_resonance():
    from seakeep_model.symbolic.synthetic import synthetic_database

    db = synthetic_database()
    wts = response_weights(db.omega_e, db.mass_matrix, db.added_mass[0],
                           db.damping[0] + db.viscous_damping[None], db.restoring)
    # the lateral block (sway-roll-yaw) resonates in roll: w_n = sqrt(C44 / (I44 + A44))
    # roughly, the weight of the roll pair peaks within 15 % of it (coupling, A44(w))
    w_roll = np.sqrt(db.restoring[3, 3] / (db.mass_matrix[3, 3] + db.added_mass[0, :, 3, 3]))
    k = np.argmax(wts[:, 3, 3])
    assert db.omega_e[k] == pytest.approx(w_roll[k], rel=0.15)
    assert np.max(wts) <= 1.0 and np.min(wts) > 0
