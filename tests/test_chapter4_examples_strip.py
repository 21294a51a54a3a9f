"""Bhattacharyya Ch. 4 strip-integral examples (the "Example 4.1 model"), in the book's units.

Model: L = 19.20 ft, B = 2.592 ft, T = 1.144 ft, five stations 4.8 ft apart (station 0 at the
FP), Simpson 1-4-2-4-1; lever arms from the LCG 0.48 ft forward of midship (Examples
4.12-4.14) or from midship (4.6, 4.17, 4.23, at mu = 120 deg). ft, lb, s; g = 32.2.
"""

import numpy as np
import pytest

from seakeep_model.motion.estimates import (
    heave_added_mass,
    heave_damping,
    heave_exciting_force,
    heave_force_coefficient,
    heave_restoring,
    integrate_stations,
    pitch_added_inertia,
    pitch_damping,
    pitch_exciting_moment,
    pitch_moment_coefficient,
    pitch_restoring,
    roll_exciting_moment,
    roll_moment_coefficient,
    smith_effective_depth,
)
from seakeep_model.waves import encounter_frequency

G = 32.2
RHO = 1.9384  # fresh water, Example 4.3
L, B, T = 19.20, 2.592, 1.144
X_MID = np.array([9.6, 4.8, 0.0, -4.8, -9.6])  # stations 0, 5, 10, 15, 20 from midship (fwd +)
LCG = 0.48
BEAM = np.array([0.0, B, B, B, 0.0])
HALF = BEAM / 2
C_LEWIS = np.array([0.0, 0.98, 0.98, 0.84, 0.0])  # Fig. 4.4 readings, Table 4.1
A_BAR = np.array([0.0, 0.570, 0.570, 0.660, 0.0])  # Fig. 4.6 readings, Table 4.2
OMEGA_E = 4.811  # the book's encounter frequency


def test_simpson_is_the_books_1_4_2_4_1_rule():
    f = np.array([1.0, 2.0, 3.0, 5.0, 8.0])
    assert integrate_stations(X_MID, f) == pytest.approx(4.8 / 3 * (1 + 8 + 6 + 20 + 8))


def test_example_4_1_encounter_frequency_and_heave_added_mass():
    omega = np.sqrt(2 * np.pi * G / 19.20)
    assert omega == pytest.approx(3.245, abs=0.0015)  # book truncates 3.2461 to 3.245
    # head sea, u = 4.788 ft/s; book 4.811 from the rounded 3.245 (4.813 unrounded)
    assert float(encounter_frequency(3.245, 4.788, 180.0, g=G)) == pytest.approx(4.811, 5e-4)
    assert float(encounter_frequency(omega, 4.788, 180.0, g=G)) == pytest.approx(4.813, 5e-4)
    assert OMEGA_E**2 * B / (2 * G) == pytest.approx(0.932, abs=0.0005)
    added = heave_added_mass(X_MID, BEAM, C_LEWIS, RHO)
    # book: SUM 47.246 -> dM = 75.6 lb-s^2/ft (3 figures), = 0.86 of the model mass
    assert added == pytest.approx(75.6, abs=0.05)
    assert added / (2837.76 / G) == pytest.approx(0.86, abs=0.005)


def test_example_4_2_heave_damping():
    # b_x = rho g^2 A^2 / we^3; book b = 106.67 lb-s/ft with A^2 rounded to 0.325, 0.436
    # (exact squares give 106.61: 0.06 %)
    b = heave_damping(X_MID, A_BAR, OMEGA_E, RHO, G)
    assert b == pytest.approx(106.67, rel=1e-3)
    b_book_squares = heave_damping(X_MID, np.sqrt([0, 0.325, 0.325, 0.436, 0]), OMEGA_E, RHO, G)
    assert b_book_squares == pytest.approx(106.67, abs=0.01)


def test_example_4_3_heave_restoring():
    # c = rho g int 2y dx; book 2588 lb/ft (to the unit), A_wp = 41.47 ft^2
    assert heave_restoring(X_MID, HALF, RHO, G) == pytest.approx(2588, abs=0.6)
    assert heave_restoring(X_MID, HALF, 1.0, 1.0) == pytest.approx(41.47, abs=0.005)


def test_example_4_6_heave_exciting_force_at_120_deg():
    k = 2 * np.pi / 19.2
    assert k == pytest.approx(0.327, abs=0.0005)
    # book uses k = 0.327 (Table 4.4), rho = 1.93(8), za = 0.2 ft, reference at midship
    f0 = heave_force_coefficient(X_MID, HALF, 0.327, 120.0, L, B)
    assert f0 == pytest.approx(0.638, abs=0.0005)  # book 0.638 (3 decimals)
    force = heave_exciting_force(X_MID, HALF, 0.327, 120.0, 0.20, 1.938, G)
    # book 396.2 lb; it rounds cos(0.785) to 0.707 (3 figures): 0.1 %
    assert force == pytest.approx(396.2, rel=1e-3)
    assert force == pytest.approx(1.938 * G * L * B * 0.20 * f0, rel=1e-12)
    # beam seas: f0 -> C_wp (the sum reduces to the waterplane area)
    cwp = heave_restoring(X_MID, HALF, 1, 1) / (L * B)
    assert heave_force_coefficient(X_MID, HALF, 0.327, 90.0, L, B) == pytest.approx(cwp)


def test_smith_correction_forms():
    # the book's single mean depth T_m and the section-wise form coincide for a box-like
    # model with a common depth; the factor is e^{-k T_m}
    k = 0.327
    plain = heave_exciting_force(X_MID, HALF, k, 120.0, 0.2, RHO, G)
    single = heave_exciting_force(X_MID, HALF, k, 120.0, 0.2, RHO, G, smith_depth=0.5)
    per_station = heave_exciting_force(X_MID, HALF, k, 120.0, 0.2, RHO, G,
                                       smith_depth=np.full(5, 0.5))
    assert single == pytest.approx(plain * np.exp(-k * 0.5), rel=1e-12)
    assert per_station == pytest.approx(single, rel=1e-12)
    # a section-wise depth weights each strip: deeper forward sections lose more force
    deeper_fwd = heave_exciting_force(X_MID, HALF, k, 120.0, 0.2, RHO, G,
                                      smith_depth=[0, 1.0, 0.5, 0.5, 0])
    assert deeper_fwd < single
    m_plain = pitch_exciting_moment(X_MID, HALF, k, 120.0, 0.2, RHO, G)
    m_smith = pitch_exciting_moment(X_MID, HALF, k, 120.0, 0.2, RHO, G, smith_depth=0.5)
    assert m_smith == pytest.approx(m_plain * np.exp(-k * 0.5), rel=1e-12)
    # exact Froude-Krylov depth of a rectangular section is its draft
    z = np.array([T, 0.0, -0.5])  # keel corner first, as hull.Section (z strictly decreasing)
    y = np.array([B / 2, B / 2, B / 2])
    assert smith_effective_depth(y, z, k) == pytest.approx(T, rel=1e-9)
    # triangle (V) section y = (B/2)(1 - z/T): B - k int_0^T b e^{-kz} dz = B (1 - e^{-kT})/(kT),
    # an effective depth shallower than half the draft
    zt = np.linspace(T, 0.0, 2001)
    yt = B / 2 * (1 - zt / T)
    d = smith_effective_depth(yt, zt, k)
    expected = -np.log((1 - np.exp(-k * T)) / (k * T)) / k
    assert d == pytest.approx(expected, rel=1e-9)  # piecewise-linear b integrated exactly
    assert 0 < d < T / 2


def test_example_4_12_added_pitch_inertia():
    # x from the LCG; book SUM 855.3 -> dI_yy = 1368.5 lb-s^2-ft (1 decimal)
    added = pitch_added_inertia(X_MID, BEAM, C_LEWIS, RHO, x_ref=LCG)
    assert added == pytest.approx(1368.5, rel=5e-4)  # book rounds a_x to 3 decimals


def test_example_4_13_pitch_damping():
    b = pitch_damping(X_MID, A_BAR, OMEGA_E, RHO, G, x_ref=LCG)
    assert b == pytest.approx(2108.9, rel=1e-3)  # book squares A to 3 decimals (0.06 %)


def test_example_4_14_pitch_restoring():
    # book SUM 30,191.4 -> c = 48,306.2 ft-lb/rad; 48,308 with rho = 1.9384 unrounded
    c = pitch_restoring(X_MID, HALF, RHO, G, x_ref=LCG)
    assert c == pytest.approx(48_306.2, rel=1e-4)


def test_example_4_17_pitch_exciting_moment_at_120_deg():
    # book: integral -56.288, f_theta = 4 x (-56.288)/(B L^2) = -0.2356 (4 decimals)
    f_theta = pitch_moment_coefficient(X_MID, HALF, 0.327, 120.0, L, B)
    assert f_theta == pytest.approx(-0.2356, abs=0.0001)
    # M0 = f_theta rho g za B L^2 / 2 = -1.40e3 ft-lb (printed value illegible; notes: -1405)
    m0 = pitch_exciting_moment(X_MID, HALF, 0.327, 120.0, 0.2, 1.938, G)
    assert m0 == pytest.approx(f_theta * 1.938 * G * 0.2 * B * L**2 / 2, rel=1e-12)
    assert m0 == pytest.approx(-1405, abs=2)
    # no pitch moment in beam seas
    assert pitch_exciting_moment(X_MID, HALF, 0.327, 90.0, 0.2, 1.938, G) == pytest.approx(0.0)


def test_example_4_23_roll_exciting_moment_at_120_deg():
    # book: SUM 16.666, integral 26.666, f_phi = 0.1043 (4 decimals), M0 = 62.6 ft-lb, rho 1.93
    f_phi = roll_moment_coefficient(X_MID, HALF, 0.327, 120.0, L, B, T)
    assert f_phi == pytest.approx(0.1043, rel=1e-3)  # book's cos 0.707 (3 figures)
    m0 = roll_exciting_moment(X_MID, HALF, 0.327, 120.0, 0.2, 1.93, G)
    assert m0 == pytest.approx(62.6, abs=0.05)
    assert m0 == pytest.approx(1.93 * G * 0.327 * 0.2 * L * B**2 * T * f_phi, rel=1e-12)
    # beam seas: M0 = rho g k za I_T with I_T = (2/3) int y^3 dx
    i_t = 2 / 3 * integrate_stations(X_MID, HALF**3)
    beam_sea = roll_exciting_moment(X_MID, HALF, 0.327, 90.0, 0.2, 1.93, G)
    assert beam_sea == pytest.approx(1.93 * G * 0.327 * 0.2 * i_t, rel=1e-12)


def test_example_4_1_with_computed_lewis_coefficients_instead_of_the_chart():
    # the built-in hull "book_model" is the Example 4.1 model (SI); the sections module's
    # Lewis-form heave added mass at we = 4.811 rad/s stands in for the Fig. 4.4 chart
    hull_module = pytest.importorskip("seakeep_model.hull")
    sections_module = pytest.importorskip("seakeep_model.sections")
    from seakeep_model.units import SLUG

    hull = hull_module.load_hull("book_model")
    coef = sections_module.compute_sections(hull.sections, np.array([OMEGA_E]),
                                            rho=hull.rho, g=hull.g)
    beams = np.array([s.beam for s in hull.sections])
    wet = beams > 0
    c_lewis = coef.a33[wet, 0] / (hull.rho * np.pi * beams[wet] ** 2 / 8)
    # stations aft -> fwd: 15 (beta 0.928), 10, 5 (beta 0.993). The chart is read to two
    # decimals (0.98) at beta 0.993; at beta 0.928 the book interpolates between the chart's
    # beta curves (0.84 vs Lewis 0.81): 0.04
    assert c_lewis[1:] == pytest.approx([0.98, 0.98], abs=0.01)
    assert c_lewis[0] == pytest.approx(0.84, abs=0.04)
    added = integrate_stations(hull.stations, coef.a33[:, 0]) / SLUG  # slug = lb-s^2/ft
    assert added == pytest.approx(75.6, rel=0.025)  # follows from the C differences
