"""Regular waves: dispersion limits, kinematics, pressure, energy and the book's Ch. 2-3 examples.

Book examples are compared in the book's units (ft, s, g = 32.2 ft/s^2) within the book's
printed rounding (the last printed digit), unless stated otherwise.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from seakeep_model.errors import SeakeepError
from seakeep_model.waves import (
    RegularWave,
    add_harmonics,
    angular_frequency,
    depth_regime,
    energy_density,
    group_velocity,
    period_from_wavelength,
    phase_velocity,
    standing_wave,
    superpose,
    wave_number,
    wavelength_from_period,
)
from seakeep_model.waves.dispersion import solve_kh

G_FT = 32.2


# ------------------------------------------------------------------ dispersion

def test_dispersion_residual_is_machine_small_for_all_kh():
    # kh from 1e-8 (very shallow) to 50 (deep): w^2 = g k tanh kh to ~1e-15 relative.
    kh = np.logspace(-8, np.log10(50.0), 400)
    h = 20.0
    omega = np.sqrt(9.81 * (kh / h) * np.tanh(kh))
    k = wave_number(omega, depth=h)
    np.testing.assert_allclose(k * h, kh, rtol=1e-13)


def test_solve_kh_limits_exact():
    # x tanh x = y: deep (y >= 19.1) gives x = y exactly; y = 0 gives 0.
    assert solve_kh(25.0) == 25.0
    assert solve_kh(0.0) == 0.0
    # very shallow: x ~ sqrt(y) (1 + y/6); relative error O(y^2) = 1e-24.
    y = 1e-12
    assert solve_kh(y) == pytest.approx(math.sqrt(y) * (1 + y / 6.0), rel=1e-14)


def test_deep_water_is_exactly_w2_over_g():
    omega = np.linspace(0.1, 3.0, 30)
    np.testing.assert_array_equal(wave_number(omega), omega**2 / 9.81)
    # Finite but deep depth joins without a step: kh = 40 -> tanh = 1 in binary64.
    np.testing.assert_allclose(wave_number(omega, depth=40.0 * 9.81 / 0.01), omega**2 / 9.81,
                               rtol=1e-15)


def test_shallow_water_celerity_is_sqrt_gh_and_group_equals_phase():
    h = 2.0
    k = np.array([1e-6, 1e-4])  # kh = 2e-6, 2e-4: corrections O(kh^2) < 1e-7
    np.testing.assert_allclose(phase_velocity(k, h), math.sqrt(9.81 * h), rtol=1e-7)
    np.testing.assert_allclose(group_velocity(k, h), phase_velocity(k, h), rtol=1e-7)


def test_group_velocity_half_celerity_in_deep_water_and_equals_dw_dk():
    k = np.linspace(0.01, 1.0, 20)
    np.testing.assert_allclose(group_velocity(k), 0.5 * phase_velocity(k), rtol=1e-15)
    # Any depth: c_g = dw/dk by central differences (step 1e-6 relative: error ~1e-10).
    for h in (5.0, 30.0, math.inf):
        dk = 1e-6 * k
        dwdk = (angular_frequency(k + dk, h) - angular_frequency(k - dk, h)) / (2 * dk)
        np.testing.assert_allclose(group_velocity(k, h), dwdk, rtol=1e-8)


def test_conversions_round_trip_and_book_constant():
    # Book: T = 0.442 sqrt(L) in fps, 0.800 sqrt(L) in metres (deep water), 3 digits.
    assert period_from_wavelength(100.0, g=G_FT) / 10.0 == pytest.approx(0.442, abs=5e-4)
    assert period_from_wavelength(100.0, g=9.81) / 10.0 == pytest.approx(0.800, abs=5e-4)
    for h in (3.0, 50.0, math.inf):
        length = wavelength_from_period(8.0, depth=h)
        assert period_from_wavelength(length, depth=h) == pytest.approx(8.0, rel=1e-13)


def test_bad_inputs_raise_clear_errors():
    with pytest.raises(SeakeepError, match="depth"):
        wave_number(1.0, depth=-3.0)
    with pytest.raises(SeakeepError, match="omega"):
        wave_number(-1.0)
    with pytest.raises(SeakeepError, match="amplitude"):
        RegularWave(-1.0, 1.0)


# ------------------------------------------------------------------ book examples, Ch. 2-3

def test_example_2_1_shm_amplitudes():
    # z = 5 cos 0.5t ft: velocity amplitude 2.5 ft/s, acceleration 1.25 ft/s^2 (phasor i w).
    w = 0.5
    z = 5.0 + 0j
    assert abs(1j * w * z) == pytest.approx(2.50)
    assert abs(-(w**2) * z) == pytest.approx(1.25)


def test_example_2_4_addition_of_two_shm():
    # 8 sin wt + 7 sin(wt + 45 deg): a = 13.86, lead over the first 20.9 deg (book).
    a, eps = add_harmonics(8.0, 7.0, math.pi / 4)
    assert a == pytest.approx(13.86, abs=0.005)
    assert math.degrees(eps) == pytest.approx(20.9, abs=0.05)


def test_example_3_1_deep_water_20ft_wave():
    # L = 20 ft deep: V = 10.12 ft/s (reconstructed, 2 decimals); profile shift 1.01 ft in 0.1 s.
    w = RegularWave.from_wavelength(1.0, 20.0, g=G_FT)
    assert w.celerity == pytest.approx(10.12, abs=0.005)
    assert w.celerity * 0.1 == pytest.approx(1.01, abs=0.005)


def test_example_3_2a_deep_water_1000ft_wave():
    # V = 71.6 ft/s (book, 1 decimal); T = 13.96 s in the book, 13.97 exactly: allow 0.01 s.
    w = RegularWave.from_wavelength(20.0, 1000.0, g=G_FT)
    assert w.celerity == pytest.approx(71.6, abs=0.05)
    assert w.period == pytest.approx(13.965, abs=0.01)
    assert depth_regime(w.k, math.inf) == "deep"


def test_example_3_2b_finite_depth_150ft():
    # kh = 0.942 (book). The book prints V = 61.9 ft/s, but sqrt((g/k) tanh kh) with its own
    # kh = 0.9425 gives 61.4 ft/s (tanh 0.9425 = 0.7364): the book's figure is an arithmetic
    # slip, so we assert the correct 61.4 (1 decimal) and check 61.9 is NOT reproduced.
    w = RegularWave.from_wavelength(20.0, 1000.0, depth=150.0, g=G_FT)
    assert w.k * 150.0 == pytest.approx(0.942, abs=5e-4)
    assert w.celerity == pytest.approx(61.4, abs=0.05)
    assert abs(w.celerity - 61.9) > 0.4
    assert depth_regime(w.k, 150.0) == "intermediate"
    # Orbit at the bottom: vertical amplitude 0, horizontal za cosech kh = 18.4 ft (book).
    horizontal, vertical = w.orbit_semi_axes(150.0)
    assert float(vertical) == pytest.approx(0.0, abs=1e-12)
    assert float(horizontal) == pytest.approx(18.4, abs=0.05)
    # Book remark: at h = L/20 = 50 ft the shallow-water speed sqrt(g h) = 40 ft/s (40.1).
    assert float(phase_velocity(1e-9, 50.0, g=G_FT)) == pytest.approx(40.1, abs=0.05)


def test_example_3_3_standing_wave_table():
    # zeta = 0.5 cos(0.1 pi x) sin(pi t) (book) from za = 0.25 ft, k = 0.1 pi, w = pi;
    # recomputed table entries (3 decimals) and nodes at x = 5, 15 ft.
    z = lambda x, t: float(standing_wave(x, t, 0.25, 0.1 * math.pi, math.pi))  # noqa: E731
    assert z(0.0, 0.5) == pytest.approx(0.500, abs=5e-4)
    assert z(2.0, 0.3) == pytest.approx(0.327, abs=5e-4)
    assert z(4.0, 0.1) == pytest.approx(0.048, abs=5e-4)
    assert z(12.0, 0.4) == pytest.approx(-0.385, abs=5e-4)
    assert z(5.0, 0.37) == pytest.approx(0.0, abs=1e-12)
    assert z(15.0, 0.21) == pytest.approx(0.0, abs=1e-12)
    # t = 0.6 s repeats t = 0.4 s (book note).
    assert z(2.0, 0.6) == pytest.approx(z(2.0, 0.4), abs=1e-12)


def test_standing_wave_is_sum_of_opposite_trains():
    # za sin(kx + wt) - za sin(kx - wt): a train towards -x plus one towards +x (book 3.8).
    k, w, za = 0.3, 1.7, 0.8
    x = np.linspace(0, 30, 61)[:, None]
    t = np.linspace(0, 10, 41)[None, :]
    # Towards +x: za cos(kx - wt + pi/2) = -za sin(kx - wt) (deep water with g = w^2/k);
    # towards -x: za sin(kx + wt).
    forward = RegularWave(za, w, phase=math.pi / 2, g=w**2 / k)
    backward = za * np.sin(k * x + w * t)
    total = forward.elevation(x, t) + backward
    np.testing.assert_allclose(total, standing_wave(x, t, za, k, w), atol=1e-12)


def test_example_3_4_two_standing_waves_make_a_progressive_wave():
    # 2za cos kx sin wt + 2za sin kx cos wt = 2za sin(kx + wt).
    k, w, za = 0.5, 2.0, 0.3
    x, t = np.meshgrid(np.linspace(0, 20, 41), np.linspace(0, 5, 21))
    lhs = standing_wave(x, t, za, k, w) + 2 * za * np.sin(k * x) * np.cos(w * t)
    np.testing.assert_allclose(lhs, 2 * za * np.sin(k * x + w * t), atol=1e-12)


def test_superposition_of_equal_trains_is_one_train():
    # Same k and w: phasor addition (book 3.3).
    w1 = RegularWave(1.0, 0.8, phase=0.0)
    w2 = RegularWave(0.5, 0.8, phase=1.0)
    a, eps = add_harmonics(1.0, 0.5, 1.0)
    x = np.linspace(0, 200, 50)
    np.testing.assert_allclose(superpose([w1, w2], x, 3.0),
                               RegularWave(a, 0.8, phase=eps).elevation(x, 3.0), atol=1e-12)


def test_table_3_4_decay_with_depth():
    # zeta_z / za = e^{-2 pi z/L}: 0.7304 at z/L = 0.05 (legible), 0.0432 at 0.5 (recomputed).
    w = RegularWave.from_wavelength(1.0, 100.0)
    assert float(w.orbit_semi_axes(5.0)[0]) == pytest.approx(0.7304, abs=5e-5)
    assert float(w.orbit_semi_axes(50.0)[1]) == pytest.approx(0.0432, abs=5e-5)


def test_example_3_5_model_basin_wave_and_smith_effect():
    # L = 10 ft, za = 0.3 ft, sine profile (phase -pi/2), rho g = 64.4 lb/ft^3.
    w = RegularWave.from_wavelength(0.3, 10.0, phase=-math.pi / 2, g=G_FT)
    assert w.celerity == pytest.approx(7.15, abs=0.015)  # book 7.15 from photos; deep 7.16
    assert w.period == pytest.approx(1.396, abs=0.0015)  # book 1.396; deep 1.397
    assert w.omega == pytest.approx(4.49, abs=0.01)
    assert w.k == pytest.approx(0.628, abs=5e-4)
    rho = 64.4 / G_FT
    crest = float(w.pressure(2.5, 0.5, 0.0, rho=rho))
    trough = float(w.pressure(7.5, 0.5, 0.0, rho=rho))
    assert crest == pytest.approx(46.3114, abs=5e-5)  # Table 3.5, 4 decimals
    assert trough == pytest.approx(18.0886, abs=5e-5)
    # Smith effect: 5.21 psf below the hydrostatic 51.52 under the crest, above 12.88 under the
    # trough, = rho g za (1 - e^{-kz}).
    assert crest - 64.4 * 0.8 == pytest.approx(-5.21, abs=0.005)
    assert trough - 64.4 * 0.2 == pytest.approx(5.21, abs=0.005)
    # Table 3.5 rows x = 0.5 and 1.0 ft.
    assert float(w.pressure(0.5, 0.5, 0.0, rho=rho)) == pytest.approx(36.5607, abs=5e-5)
    assert float(w.pressure(1.0, 0.5, 0.0, rho=rho)) == pytest.approx(40.4945, abs=5e-5)
    # Energy per foot of breadth over one wavelength, with the book's rho g = 64.4:
    # 1/2 rho g za^2 L = 28.98 ft lb/ft (the OCR's 29.016 does not follow from any stated rho).
    assert w.energy_density(rho=rho) * 10.0 == pytest.approx(28.98, abs=0.005)


def test_pressure_decays_cosh_in_finite_depth_and_exp_in_deep():
    za, k = 1.0, 0.1
    z = np.array([0.0, 5.0, 10.0, 20.0])
    h = 20.0
    w = RegularWave(za, float(angular_frequency(k, h)), depth=h)
    head = w.pressure_head(0.0, z, 0.0)
    np.testing.assert_allclose(head, np.cosh(k * (h - z)) / np.cosh(k * h), rtol=1e-13)
    deep = RegularWave(za, float(angular_frequency(k)))
    np.testing.assert_allclose(deep.pressure_head(0.0, z, 0.0), np.exp(-k * z), rtol=1e-14)


def test_particle_kinematics_finite_depth_formulas_and_consistency():
    h, k, za = 15.0, 0.2, 0.7
    w = RegularWave(za, float(angular_frequency(k, h)), depth=h)
    z = np.array([0.0, 3.0, 15.0])
    x, t = 4.0, 1.3
    u, wv = w.velocity(x, z, t)
    th = k * x - w.omega * t
    np.testing.assert_allclose(
        u, w.omega * za * np.cosh(k * (h - z)) / np.sinh(k * h) * np.cos(th), rtol=1e-13)
    np.testing.assert_allclose(
        wv, w.omega * za * np.sinh(k * (h - z)) / np.sinh(k * h) * np.sin(th), atol=1e-14)
    # Velocity is the time derivative of displacement (central difference, error ~1e-9).
    dt = 1e-5
    xi_p, zv_p = w.displacement(x, z, t + dt)
    xi_m, zv_m = w.displacement(x, z, t - dt)
    np.testing.assert_allclose((xi_p - xi_m) / (2 * dt), u, atol=1e-8)
    np.testing.assert_allclose((zv_p - zv_m) / (2 * dt), wv, atol=1e-8)
    # The surface particle moves with the surface: vertical displacement at z = 0 = elevation.
    assert float(w.displacement(x, 0.0, t)[1]) == pytest.approx(float(w.elevation(x, t)))
    # Deep water: circular orbits of radius za e^{-kz}.
    deep = RegularWave(za, float(angular_frequency(k)))
    a_h, a_v = deep.orbit_semi_axes(z)
    np.testing.assert_allclose(a_h, a_v)
    np.testing.assert_allclose(a_h, za * np.exp(-k * z))


def test_energy_density_and_example_5_3_total():
    # Example 5.3: four waves of height 3, 5, 4, 2 ft in fresh water (rho g = 62.4 lb/ft^3):
    # total energy 421.2 lb ft/ft^2 (book), m0 = sum za^2/2 = 6.75 ft^2.
    za = np.array([3.0, 5.0, 4.0, 2.0]) / 2.0
    e = energy_density(za, rho=62.4 / G_FT, g=G_FT)
    assert float(np.sum(e)) == pytest.approx(421.2, abs=0.05)
    assert float(e[2]) == pytest.approx(124.8, abs=0.05)
    assert float(np.sum(0.5 * za**2)) == pytest.approx(6.75)
    # Its wavelengths L = 2 pi g / w^2 for w = 0.4 ... 1.0 rad/s: 1265 ... 202 ft.
    # The book prints whole feet (1264.5 is printed 1265): allow 1 ft.
    assert 2 * math.pi / float(wave_number(0.4, g=G_FT)) == pytest.approx(1265, abs=1.0)
    assert 2 * math.pi / float(wave_number(1.0, g=G_FT)) == pytest.approx(202, abs=1.0)


@settings(max_examples=200, deadline=None)
@given(kh=st.floats(1e-6, 40.0), h=st.floats(0.5, 5000.0))
def test_dispersion_inverts_exactly_for_any_depth(kh, h):
    # w(k) then k(w) returns k to 1e-13 (Newton converges to machine precision).
    k = kh / h
    w = float(angular_frequency(k, h))
    assert float(wave_number(w, h)) == pytest.approx(k, rel=1e-13)
    # c_g/c lies between the deep (1/2) and shallow (1) limits.
    ratio = float(group_velocity(k, h) / phase_velocity(k, h))
    assert 0.5 - 1e-15 <= ratio <= 1.0 + 1e-15
