"""Bhattacharyya Ch. 4 worked examples on the 1-DOF oscillator, in the book's units.

Units: ft, s, long tons (2240 lb) or lb, g = 32.2 ft/s^2 (reference notes
uncoupled_heave_pitch_roll.md, Sec. 3). Each tolerance states the book's rounding.
Strip-integral examples are in test_chapter4_examples_strip.py, decay examples in
test_decay.py. Mass properties (Examples 4.10, 4.11, the weight removal after 4.20) use
seakeep_model.hull.mass and the encounter frequency seakeep_model.waves (deep water: the
book's we = w - (w^2 U/g) cos mu), the one place each of those lives.
"""

import numpy as np
import pytest

from seakeep_model.hull.mass import MassProperties, Weight, ballast_offset_for_gyradius
from seakeep_model.motion.estimates import (
    froude_scale,
    heave_period_from_form,
    roll_amplitude_effective_slope,
    roll_period,
)
from seakeep_model.motion.harmonic import add_harmonics
from seakeep_model.motion.oscillator import (
    Oscillator,
    damping_from_half_power,
    magnification,
    peak_magnification,
    peak_tuning,
    phase_lag_deg,
)
from seakeep_model.waves import encounter_frequency, heading_for_encounter_frequency

G = 32.2  # ft/s^2, the book's gravity
TON = 2240.0  # lb per long ton


# ---------------------------------------------------------------------------------- heave


def test_example_4_4_undamped_heave_after_an_initial_velocity():
    # T_z = 6.81 s; z(0) = 0, z'(0) = 5.52 ft/s; a 4-ton winch on deck. The hull data are
    # illegible, only c/a matters: choose a = 1 and c = wn^2.
    wn = 2 * np.pi / 6.81
    assert wn == pytest.approx(0.92, abs=0.005)  # book prints 0.92 (2 decimals)
    osc = Oscillator(a=1.0, b=0.0, c=wn**2)
    t = np.linspace(0, 6.81, 2001)
    resp = osc.free_response(t, x0=0.0, v0=5.52)
    # book: z = 6 sin 0.92 t, from 5.52/0.92 with wn rounded to 0.92 (5.52/0.9226 = 5.98)
    assert np.allclose(resp.displacement, 5.52 / wn * np.sin(wn * t), atol=1e-12)
    assert resp.displacement.max() == pytest.approx(6.0, abs=0.03)
    # max acceleration A wn^2: book 5.08 ft/s^2 = 6 x 0.92^2 (rounded inputs; exact 5.09)
    acc_max = np.abs(resp.acceleration).max()
    assert acc_max == pytest.approx(5.08, abs=0.02)
    # winch force = weight + m a: book 4.63 tons (2 decimals)
    assert 4.0 + 4.0 / G * acc_max == pytest.approx(4.63, abs=0.005)


def test_example_4_5_heave_period_scales_with_root_lambda():
    # (a) T_z = 2 pi sqrt(C C_B T/(g C_wp)) (4.9b): geometric similarity gives sqrt(lambda)
    t_model = heave_period_from_form(1.9, 0.7, 1.0, 0.8, G)
    t_ship = heave_period_from_form(1.9, 0.7, 25.0, 0.8, G)
    assert t_ship / t_model == pytest.approx(5.0, rel=1e-12)
    # (b) model 16.8 ft, ship 420 ft: lambda = 25; model 1.362 s -> ship 6.81 s (2 decimals)
    assert float(froude_scale(1.362, "period", 420.0 / 16.8)) == pytest.approx(6.81, abs=0.005)


def _example_4_7():
    disp = 12500.0 * TON  # lb
    a = 1.8 * disp / G  # added mass 80 %
    b = 1.70 * 12500.0 / np.sqrt(G * 450.0) * TON  # b sqrt(gL)/Delta = 1.70 (Delta in tons)
    c = 1.99 * G * 450.0 * 70.0 * 0.80  # rho g L B C_wp
    f0 = 0.17 * 1.99 * G * 10.0 * 450.0 * 70.0  # f0 rho g za L B
    return Oscillator(a, b, c), f0


def test_example_4_7_heave_amplitude_of_a_450_ft_ship():
    osc, f0 = _example_4_7()
    # book values to its printed digits (integers: +-1 lb; 3 decimals for rates)
    assert osc.a == pytest.approx(1_565_222, abs=6)  # book rounds 12,500 x 2240 x 1.8/32.2
    assert osc.b == pytest.approx(395_427, abs=7)  # book: 176.53 ton-s/ft x 2240
    assert osc.c == pytest.approx(1_614_766, abs=1)
    assert f0 == pytest.approx(3_431_377, abs=1)
    assert osc.natural_frequency == pytest.approx(1.016, abs=0.0005)
    assert osc.decay_constant == pytest.approx(0.126, abs=0.0005)
    assert osc.damping_factor == pytest.approx(0.124, abs=0.0005)
    assert float(osc.static_amplitude(f0)) == pytest.approx(2.125, abs=0.0005)
    # z_a = z_st mu: book 4.70 ft from the rounded Lambda = 1.161, kappa = 0.124 (4.705);
    # unrounded 4.685: within the book's 2-decimal rounding of its rounded inputs
    assert 2.125 * magnification(1.161, 0.124) == pytest.approx(4.70, abs=0.006)
    assert float(osc.steady_amplitude(f0, 1.18)) == pytest.approx(4.70, abs=0.02)


def test_example_4_8_phase_acceleration_and_relative_motion():
    osc, f0 = _example_4_7()
    # (a) the book's principal-value arctan: eps_z = -39.6 deg (1 decimal) ...
    assert float(phase_lag_deg(1.161, 0.124, principal_value=True)) == pytest.approx(
        -39.6, abs=0.05
    )
    # ... but above resonance (Lambda > 1) the motion lags the force by MORE than 90 deg:
    # atan2 gives 140.4 deg (book's own limit eps -> 180 deg as Lambda -> inf). Default:
    assert float(phase_lag_deg(1.161, 0.124)) == pytest.approx(140.4, abs=0.05)
    assert float(osc.phase_lag_deg(1.18)) == pytest.approx(140.4, abs=0.1)  # unrounded inputs
    # (b) max acceleration z_a we^2: book 6.54 ft/s^2 = 4.70 x 1.18^2
    assert 4.70 * 1.18**2 == pytest.approx(6.54, abs=0.005)
    resp = osc.forced_response(np.linspace(0, 200, 40001), f0, 1.18)
    steady_acc = np.abs(resp.acceleration[-5000:]).max()  # transient gone after 150 s
    assert steady_acc == pytest.approx(6.54, rel=0.005)  # book rounds z_a = 4.685 to 4.70
    # (d) relative motion s = zeta - z = za [cos wt - 0.47 cos(wt - eps)]:
    # s = 10 cos wt + 4.7 cos(wt - eps + 180 deg). Book (eps = -39.6 deg): s_max = 7.04 ft at
    # we t = 25.11 deg (it rounds; 7.047 ft at 25.16 deg exactly)
    amp_book, lead_book = add_harmonics(10.0, 4.7, np.radians(180.0 + 39.6))
    assert float(amp_book) == pytest.approx(7.04, abs=0.01)
    assert float(np.degrees(-lead_book)) == pytest.approx(25.11, abs=0.06)
    # physically (eps = +140.4 deg lag) the relative motion is twice as large: 13.95 ft
    amp, _ = add_harmonics(10.0, 4.7, np.radians(180.0 - 140.4))
    assert float(amp) == pytest.approx(13.95, abs=0.01)


def test_half_power_text_example_fig_4_7():
    # read-offs Lambda2 = 0.700, Lambda1 = 1.125 at 0.707 mu_max
    # book's small-damping formula: kappa = (1.125 - 0.700)/2 = 0.2125, printed 0.21
    assert float(damping_from_half_power(0.700, 1.125, method="book")) == pytest.approx(
        0.21, abs=0.005
    )
    # without Lambda1 + Lambda2 = 2 (here 1.825), with the book's line sqrt(2)/(4 kappa):
    # Lambda1^2 - Lambda2^2 = 4 kappa sqrt(1 + kappa^2) -> 0.190 (notes' CHECK)
    assert float(damping_from_half_power(0.700, 1.125, method="resonance")) == pytest.approx(
        0.190, abs=0.0005
    )
    # and with the line at the true peak / sqrt(2): kappa sqrt(1 - kappa^2) = 0.1939 -> 0.198
    kap = float(damping_from_half_power(0.700, 1.125, method="exact"))
    assert kap * np.sqrt(1 - kap**2) == pytest.approx((1.125**2 - 0.7**2) / 4, rel=1e-12)
    assert kap == pytest.approx(0.198, abs=0.0005)


def test_ship_model_correlation_periods_scale_with_root_lambda():
    # T = 2 pi k / sqrt(g GM), k1 = lambda k2, GM1 = lambda GM2  =>  T1 = lambda^(1/2) T2
    lam = 36.0
    t2 = roll_period(1.2, 0.15, G)
    t1 = roll_period(1.2 * lam, 0.15 * lam, G)
    assert t1 / t2 == pytest.approx(np.sqrt(lam), rel=1e-12)
    assert float(froude_scale(t2, "period", lam)) == pytest.approx(t1, rel=1e-12)
    # masses scale as lambda^3, lengths as lambda (same water)
    assert float(froude_scale(2.0, "mass", lam)) == pytest.approx(2.0 * lam**3)
    assert float(froude_scale(froude_scale(3.0, "inertia", lam), "inertia", lam, to="model")) \
        == pytest.approx(3.0)


# ---------------------------------------------------------------------------------- mass properties


def test_example_4_10_ballasting_a_model_to_the_pitch_gyradius():
    # 11.5 lb model with two 2-lb weights 10 in fore and aft of the CG has k_yy = 12 in;
    # wanted k_yy = 0.25 x 60 in = 15 in: how far out must the weights go? Book: r = 18.3 in
    # from 4 r^2 = 1335 with I rounded to 2590 - 1655 (exact 18.24 in; the notes' 18.27)
    r = ballast_offset_for_gyradius(11.5, 12.0, 15.0, 2.0, 10.0)
    assert r == pytest.approx(np.sqrt((11.5 * 15**2 - 11.5 * 12**2 + 400) / 4), rel=1e-12)
    assert r == pytest.approx(18.3, abs=0.07)  # the book's rounding of I to 3 figures
    # moving the pair there with the general weight-shift gives k_yy = 15 in
    props = MassProperties.from_gyradius(11.5, [0, 0, 0], [12.0, 12.0, 12.0])
    for x in (10.0, -10.0):
        props = props.shift(Weight(2.0, [x, 0, 0]), [np.sign(x) * r, 0, 0])
    assert props.gyradius[1] == pytest.approx(15.0, rel=1e-12)


def test_example_4_11_weight_shift_new_cg_and_radii_of_gyration():
    # L = 500 ft, B = 70 ft, 13,000 tons; CG 10 ft aft of midship, 30 ft above keel;
    # kxx = 0.40 B, kyy = kzz = 0.25 L. 200 tons at (100 fwd, 5 stbd, 50 up) moved to
    # (50 fwd, 10 stbd, 20 up). Axes: x fwd of midship, y stbd, z above keel; masses tons/g.
    props = MassProperties.from_gyradius(13000.0 / G, [-10.0, 0.0, 30.0], [28.0, 125.0, 125.0])
    item = Weight(200.0 / G, [100.0, 5.0, 50.0])
    # removal, about the old CG (book integers to the unit; relative 2e-6 covers its
    # rounding of the CG shifts)
    about_old = np.diag(props.inertia) - np.diag(
        200.0 / G * (np.dot(item.position - props.cog, item.position - props.cog) * np.eye(3)
                     - np.outer(item.position - props.cog, item.position - props.cog)))
    assert about_old == pytest.approx([313_882, 6_230_590, 6_232_919], rel=2e-6)
    removed = props.remove(item)
    assert 250.0 - removed.cog[0] == pytest.approx(261.72, abs=0.005)  # ft from FP
    assert removed.cog[1] == pytest.approx(-0.08, abs=0.005)
    assert removed.cog[2] == pytest.approx(29.69, abs=0.005)
    assert np.diag(removed.inertia) == pytest.approx([313_841, 6_229_376, 6_231_740], rel=2e-6)
    final = removed.add(Weight(200.0 / G, [50.0, 10.0, 20.0]))
    assert 250.0 - final.cog[0] == pytest.approx(260.77, abs=0.005)
    assert final.cog[1] == pytest.approx(0.08, abs=0.005)
    assert final.cog[2] == pytest.approx(29.54, abs=0.005)
    # final I_yy printed 6,253,267 is OCR-doubtful (notes: 6,253,247); I_xx, I_zz legible
    assert np.diag(final.inertia) == pytest.approx([315_036, 6_253_247, 6_255_657], rel=2e-6)
    # k_zz printed 124.48 ft; k_xx, k_yy illegible: the notes' recomputed 27.93, 124.45
    assert final.gyradius == pytest.approx([27.93, 124.45, 124.48], abs=0.005)


# ---------------------------------------------------------------------------------- pitch


def test_example_4_18_pitch_amplitude_and_phase_in_head_seas():
    disp = 12500.0  # tons
    a = 7_233_000.0  # ton-s^2-ft (book)
    b = 0.154 * disp * 450.0**2 / np.sqrt(G * 450.0)  # b sqrt(gL)/(Delta L^2) = 0.154
    assert b == pytest.approx(3_240_000, rel=1e-3)  # book rounds 3,238,333 to 3 figures
    m0 = 0.25 * 0.5 * 64.0 * 10.0 * 450.0**2 * 70.0 / TON  # f_theta rho g za B L^2/2, rho g = 64
    assert m0 == pytest.approx(506_250, abs=0.5)
    osc = Oscillator(a, b, disp * 450.0)  # c = Delta GM_L, GM_L = 450 ft (inferred)
    assert float(osc.static_amplitude(m0)) == pytest.approx(0.090, abs=0.0005)
    assert float(osc.tuning(1.18)) == pytest.approx(1.338, abs=0.0005)
    assert osc.damping_factor == pytest.approx(0.254, abs=0.0005)
    theta_a = float(osc.steady_amplitude(m0, 1.18))
    assert theta_a == pytest.approx(0.086, abs=0.0005)  # book 0.086 rad (3 decimals)
    assert np.degrees(0.086) == pytest.approx(4.93, abs=0.005)  # book converts the rounded rad
    # book: eps_theta = "+41 deg" by principal-value arctan (-40.7 deg: pitch ahead of M) ...
    assert float(osc.phase_lag_deg(1.18, principal_value=True)) == pytest.approx(-41.0, abs=0.5)
    # ... physically the pitch lags the moment by 139.3 deg (Lambda > 1)
    lag = float(osc.phase_lag_deg(1.18))
    assert lag == pytest.approx(139.3, abs=0.05)
    # wave -> pitch: the moment lags the wave by 90 deg: book 90 - 41 = 49 deg; correct 229.3
    assert 90.0 + lag == pytest.approx(229.3, abs=0.05)


def test_example_4_16_damped_pitch_decay_structure():
    # Grade C (data of 4.15 partly illegible; omega_d printed both 0.947 and "0.7311"):
    # only the structure of the solution theta = A e^{-nu t} sin(wd t - delta) (4.18g) is
    # checked, with nu = 0.0904 (printed 0.090, from b/(2a)) and the omega_d = 0.947 that
    # fits -delta = 1.48
    nu, wd = 0.0904, 0.947
    # nu = b/(2a), b = 2.5e6 ft-ton-s, a = 1.9 (15,000/g) 125^2 (Delta, k_yy inferred)
    assert 2.5e6 / (2 * 1.9 * 15000.0 / G * 125.0**2) == pytest.approx(nu, abs=5e-5)
    osc = Oscillator(a=1.0, b=2 * nu, c=wd**2 + nu**2)
    assert osc.damped_frequency == pytest.approx(wd, rel=1e-12)
    minus_delta = np.arctan2(wd, nu)  # from theta(0) = 5 deg, theta'(0) = 0
    assert minus_delta == pytest.approx(1.48, abs=0.005)
    amp = 5.0 / np.sin(minus_delta)
    # book: A = 5/sin 1.48 = 5.021 with -delta rounded; unrounded 5.0225
    assert 5.0 / np.sin(1.48) == pytest.approx(5.021, abs=0.0005)
    assert amp == pytest.approx(5.021, abs=0.002)
    t = np.linspace(0, 20, 201)
    book_form = amp * np.exp(-nu * t) * np.sin(wd * t + minus_delta)
    assert np.allclose(osc.free_response(t, x0=5.0, v0=0.0).displacement, book_form)
    # after n whole damped periods theta = 5 e^{-nu n Td}: 5.00, 2.74, 1.51, 0.83 deg
    td = 2 * np.pi / wd
    after = osc.free_response(np.arange(4) * td, x0=5.0, v0=0.0).displacement
    assert after == pytest.approx([5.00, 2.74, 1.51, 0.83], abs=0.005)


# ---------------------------------------------------------------------------------- roll


def _roll_4_20(disp=12500.0, gm=5.79):
    a = 1.2 * disp / G * 30.8**2  # ton-s^2-ft, added roll inertia 20 %
    return Oscillator(a, 32_000.0, disp * gm)


def test_example_4_20_natural_and_damped_roll_period():
    osc = _roll_4_20()
    assert osc.natural_frequency == pytest.approx(0.405, abs=0.0005)
    # book 15.51 s = 2 pi/0.405 (frequency rounded first); unrounded 15.526 s
    assert 2 * np.pi / 0.405 == pytest.approx(15.51, abs=0.005)
    assert osc.natural_period == pytest.approx(15.51, abs=0.02)
    # damped period: the book prints 15.52 s, which does not follow from its data:
    # nu = 32,000/(2a) = 0.0362 1/s, Td = Tn/sqrt(1 - (nu/wn)^2) = 15.59 s (15.57 with the
    # rounded wn). We assert the consistent value.
    assert osc.decay_constant == pytest.approx(0.0362, abs=0.00005)
    assert osc.damped_period == pytest.approx(15.588, abs=0.001)
    assert osc.damped_period - 15.52 > 0.05


def test_example_after_4_20_period_after_removing_a_weight():
    # 20,000 tons, GM 4 ft, T 20 s; remove 60 tons from 40 ft above the CG; 20 % added inertia
    virtual = (20.0 / (2 * np.pi)) ** 2 * 20000.0 * 4.0
    assert virtual == pytest.approx(810_000, rel=1e-3)  # book rounds 810,569 to 810,000

    def new_period(virtual_inertia):
        props = MassProperties.from_gyradius(
            20000.0 / G, [0, 0, 0], [np.sqrt(virtual_inertia / 1.2 / (20000.0 / G)), 1.0, 1.0])
        props = props.remove(Weight(60.0 / G, [0.0, 0.0, 40.0]))
        assert -props.cog[2] == pytest.approx(0.12, abs=0.005)  # CG moves 0.12 ft down
        return 2 * np.pi * np.sqrt(1.2 * props.inertia[0, 0] / (props.mass * G * 4.0))

    # book 19.98 s (2 decimals) from its rounded I' = 810,000 (19.979) ...
    assert new_period(810_000.0) == pytest.approx(19.98, abs=0.005)
    # ... unrounded 19.986 s: the rounding of I' accounts for the last digit
    assert new_period(virtual) == pytest.approx(19.986, abs=0.0005)


def test_example_4_21_roll_period_of_a_sister_ship():
    lam = (12000.0 / 10000.0) ** (1 / 3)
    # book prints lambda = 1.062 (1.0627 truncated) and sqrt(lambda) = 1.031
    assert lam == pytest.approx(1.062, abs=0.001) and np.sqrt(lam) == pytest.approx(1.031, 5e-4)
    # (a) no added mass: T scales as sqrt(lambda); book 10.31 s
    assert float(froude_scale(10.0, "period", lam)) == pytest.approx(10.31, abs=0.005)
    # (b) with 16 % added mass, real GMs: T2/T1 = lambda sqrt(GM1/GM2), added mass cancels
    k1 = 10.0 * np.sqrt(G * 4.0) / (2 * np.pi * np.sqrt(1.16))  # dry k1 giving T1 = 10 s
    t1 = roll_period(k1 * np.sqrt(1.16), 4.0, G)
    t2 = roll_period(lam * k1 * np.sqrt(1.16), 4.25, G)
    assert t1 == pytest.approx(10.0, rel=1e-12)
    assert t2 == pytest.approx(10.31, abs=0.005)


def test_example_4_24_heading_for_synchronous_rolling():
    # T_phi = 15 s, V = 35 kn (1.689 ft/s per kn), L_w = 900 ft
    w = np.sqrt(2 * np.pi * G / 900.0)
    assert w == pytest.approx(0.474, abs=0.0005)
    mu = heading_for_encounter_frequency(w, 2 * np.pi / 15, 35 * 1.689, g=G)
    # book prints 82.5 deg; its own numbers give cos mu = 0.1334, mu = 82.3 deg (both with
    # the rounded 0.474/0.419 and exactly): the book rounds to half a degree
    assert mu == pytest.approx(82.3, abs=0.05)
    assert abs(mu - 82.5) < 0.25
    assert float(encounter_frequency(w, 35 * 1.689, mu, g=G)) == pytest.approx(2 * np.pi / 15)


def test_example_4_25_undamped_forced_roll_in_beam_seas():
    # max slope 5 deg, T_phi = 15 s, no damping: phi_a = alpha0/(1 - Lambda^2)
    wn = 2 * np.pi / 15
    osc = Oscillator(a=1.0, b=0.0, c=wn**2)
    alpha0 = np.radians(5.0)
    results = {}
    for length in (300.0, 600.0):
        w = np.sqrt(2 * np.pi * G / length)
        # exciting moment c alpha0 sin(w t): complex steady amplitude c alpha0 H(w)
        amp = alpha0 * osc.c * np.real(osc.receptance(w))  # real: undamped
        results[length] = (2 * np.pi / w, w, w / wn, amp)
    period, w, lam, amp = results[300.0]
    assert (period, w) == (pytest.approx(7.65, abs=0.005), pytest.approx(0.821, abs=0.0005))
    assert lam == pytest.approx(1.96, abs=0.005)
    # book: 0.0308 rad = 1.77 deg; exactly -0.0307 rad = -1.76 deg (180 deg out of phase,
    # the ship rolls into the wave). Book's last digit is its rounding of Lambda.
    assert amp < 0.0
    assert abs(amp) == pytest.approx(0.0308, abs=0.00015)
    # the same amplitude per unit wave amplitude: mu k sin(90 deg), za = alpha0/k
    k = w**2 / G
    per_unit = float(roll_amplitude_effective_slope(w, 0.0, 90.0, wn, 0.0, G))
    assert per_unit * alpha0 / k == pytest.approx(abs(amp), rel=1e-12)
    assert np.degrees(abs(amp)) == pytest.approx(1.77, abs=0.015)
    period, w, lam, amp = results[600.0]
    assert (period, w) == (pytest.approx(10.82, abs=0.005), pytest.approx(0.581, abs=0.0005))
    assert lam == pytest.approx(1.386, abs=0.0005)
    # printed answer illegible; the notes' CHECK: 0.0947 rad = 5.42 deg, out of phase
    assert amp == pytest.approx(-0.0947, abs=0.00005)


# legible cells of Table 4.16 (omega: (Lambda or None, mu)), book rounds to 3 decimals
TABLE_4_16 = {
    0.40: (1.346, 1.179), 0.50: (1.795, 0.445), 0.70: (2.827, 0.143), 0.80: (None, 0.094),
    1.00: (None, 0.047), 1.10: (None, 0.035), 1.70: (None, 0.009), 1.80: (None, 0.007),
    1.90: (None, 0.006), 2.00: (13.908, 0.005),
}


def test_example_4_26_roll_magnification_table_and_maximum_roll():
    osc = _roll_4_20()
    assert osc.natural_frequency == pytest.approx(0.405, abs=0.0005)
    assert osc.damping_factor == pytest.approx(0.089, abs=0.0005)
    speed = 20 * 1.689  # 33.78 ft/s
    omega = np.array(sorted(TABLE_4_16))
    we = encounter_frequency(omega, speed, 150.0, g=G)
    assert float(encounter_frequency(0.60, speed, 150.0, g=G)) == pytest.approx(0.927, abs=5e-4)
    lam = we / 0.405  # the book divides by its rounded 0.405, with kappa = 0.089
    mu = magnification(lam, 0.089)
    for i, w in enumerate(omega):
        lam_book, mu_book = TABLE_4_16[w]
        if lam_book is not None:
            # book's omega_e was rounded to 3 decimals before dividing: +-0.003 in Lambda
            assert lam[i] == pytest.approx(lam_book, abs=0.004)
        assert mu[i] == pytest.approx(mu_book, abs=0.0006)  # 3-decimal rounding
    # the unrounded table row at omega = 0.30 (OCR garbled): Lambda 0.943, mu 4.965
    lam_03 = float(encounter_frequency(0.3, speed, 150.0, g=G)) / 0.405
    assert float(magnification(lam_03, 0.089)) == pytest.approx(4.965, abs=0.0005)
    # (b) maximum: Lambda = sqrt(1 - 2 kappa^2) = 0.992, mu_max = 5.64
    assert float(peak_tuning(0.089)) == pytest.approx(0.992, abs=0.0005)
    assert float(peak_magnification(0.089)) == pytest.approx(5.64, abs=0.005)
    # wave frequency giving Lambda = 0.992: omega + 0.9085 omega^2 = 0.992 x 0.405 -> 0.3128
    # (book reads 0.312 off the plot), L_w = 2 pi g/omega^2 = 2078 ft with the book's 0.312
    coef = speed / G * np.cos(np.radians(30.0))
    w_peak = (-1 + np.sqrt(1 + 4 * coef * 0.992 * 0.405)) / (2 * coef)
    assert w_peak == pytest.approx(0.312, abs=0.001)
    assert 2 * np.pi * G / 0.312**2 == pytest.approx(2078, abs=0.5)
    # alpha0 = pi H / L_w = 0.091: the wave height is illegible; H = 60 ft fits (notes)
    assert np.pi * 60.0 / 2078.0 == pytest.approx(0.091, abs=0.0005)
    # phi_a = mu_max alpha0 sin(150 deg) = 2.82 alpha0; alpha0 = 0.091 -> 0.257 rad = 14.7 deg
    phi_a = float(peak_magnification(0.089)) * 0.5 * 0.091
    # the same through the per-unit-amplitude form mu k |sin mu| at the peak frequency
    per_slope = roll_amplitude_effective_slope(w_peak, speed, 150.0, 0.405, 0.089, G) / (
        w_peak**2 / G)
    assert float(per_slope) == pytest.approx(0.5 * 5.64, abs=0.005)
    assert phi_a == pytest.approx(0.257, abs=0.0005)
    assert np.degrees(phi_a) == pytest.approx(14.7, abs=0.05)


def test_example_4_27_transient_and_steady_roll_from_rest():
    # phi'' + 0.0724 phi' + 0.164 phi = 0.164 alpha_e sin 0.20 t, alpha_e = pi/20, from rest
    osc = Oscillator(a=1.0, b=0.0724, c=0.164)
    assert osc.decay_constant == pytest.approx(0.0362, abs=1e-12)
    assert osc.natural_frequency == pytest.approx(0.405, abs=0.0005)
    assert osc.damped_frequency == pytest.approx(0.403, abs=0.0005)
    lam, kap = 0.20 / 0.405, 0.0362 / 0.405  # the book's rounded wn
    assert lam == pytest.approx(0.494, abs=0.0005)
    assert float(magnification(lam, kap)) == pytest.approx(1.314, abs=0.0005)
    eps = np.radians(float(phase_lag_deg(lam, kap)))
    assert eps == pytest.approx(0.116, abs=0.0005)  # 6.65 deg
    alpha_e = np.pi / 20
    t = np.linspace(0, 300, 3001)
    resp = osc.forced_response(t, 0.164 * alpha_e, 0.20, force_phase_deg=-90.0)
    assert resp.displacement[0] == 0.0 and resp.velocity[0] == pytest.approx(0.0, abs=1e-15)
    # forced amplitude 1.314 pi/20 = 0.206 rad (11.8 deg)
    assert np.abs(resp.steady).max() == pytest.approx(0.206, abs=0.0005)
    # transient = e^{-nu t}(C1 cos wd t + C2 sin wd t): C1 = 0.0239, C2 = -0.0995 rad (notes'
    # CHECK 0.02393, -0.09947; printed values partly illegible)
    assert resp.transient[0] == pytest.approx(0.0239, abs=0.00005)
    t_quarter = np.pi / (2 * osc.damped_frequency)
    c2 = osc.free_response(np.array([t_quarter]), x0=0.0, v0=1.0).displacement[0]  # unit C2
    transient_q = osc.forced_response(np.array([0.0, t_quarter]), 0.164 * alpha_e, 0.20,
                                      force_phase_deg=-90.0).transient[1]
    assert transient_q / (c2 * osc.damped_frequency) == pytest.approx(-0.0995, abs=0.0001)
    # the natural part dies out within its envelope sqrt(C1^2 + C2^2) e^{-0.0362 t}
    envelope = np.hypot(resp.transient[0], -0.09947) * np.exp(-0.0362 * t)
    assert np.all(np.abs(resp.transient) <= envelope * (1 + 1e-4))  # 1e-4: C2 to 4 figures
    assert np.abs(resp.transient[-1]) < 1e-4 * abs(resp.transient[0])
