"""Spectra, moments, Rayleigh statistics, spreading and the encounter transformation."""

import math

import numpy as np
import pytest
from scipy import integrate

from seakeep_model.errors import SeakeepError
from seakeep_model.waves import (
    band_spectral_density,
    bretschneider,
    cos2s,
    encounter_frequency,
    encounter_period,
    encounter_spectrum,
    fully_developed_peak_period,
    heading_for_encounter_frequency,
    issc,
    ittc,
    jonswap,
    jonswap_normalisation,
    max_encounter_frequency,
    pierson_moskowitz,
    rayleigh_exceedance,
    rayleigh_expected_max,
    rayleigh_mean_of_highest,
    rayleigh_most_probable_max,
    rayleigh_pdf,
    sea_state_statistics,
    spectral_moments,
    spectrum_function,
    wave_frequencies_for_encounter,
)
from seakeep_model.waves.spectra import T1_OVER_TP, TZ_OVER_TP

G_FT = 32.2


def _m0(fn, wp):
    """m0 by adaptive quadrature to infinity (error < 1e-11 relative, far below the tests)."""
    parts = [(0.0, 0.5 * wp), (0.5 * wp, 2.0 * wp), (2.0 * wp, 10.0 * wp), (10.0 * wp, np.inf)]
    return sum(integrate.quad(fn, a, b, epsabs=0.0, epsrel=1e-12, limit=400,
                              points=[wp] if a < wp < b else None)[0] for a, b in parts)


SPECTRA = {
    "pm": lambda w: pierson_moskowitz(w, 4.0, 10.0),
    "pm_fully_developed": lambda w: pierson_moskowitz(w, 4.0),
    "ittc_tp": lambda w: ittc(w, 4.0, tp=10.0),
    "ittc_t1": lambda w: ittc(w, 4.0, t1=7.7),
    "ittc_tz": lambda w: ittc(w, 4.0, tz=7.1),
    "issc": lambda w: issc(w, 4.0, t1=7.7),
    "jonswap_1": lambda w: jonswap(w, 4.0, 10.0, 1.0),
    "jonswap_3.3": lambda w: jonswap(w, 4.0, 10.0, 3.3),
    "jonswap_7": lambda w: jonswap(w, 4.0, 10.0, 7.0),
    "jonswap_20": lambda w: jonswap(w, 4.0, 10.0, 20.0),
}


@pytest.mark.parametrize("name", sorted(SPECTRA))
def test_integral_of_spectrum_is_hs2_over_16(name):
    # Every spectrum is normalised to m0 = Hs^2/16 = 1 m^2 for Hs = 4 m. The only
    # approximation is JONSWAP's fixed Simpson rule for C(gamma), accurate to < 1e-10;
    # adaptive quadrature to 1e-12: tolerance 1e-9.
    assert _m0(SPECTRA[name], 2 * math.pi / 10.0) == pytest.approx(1.0, rel=1e-9)


def test_bretschneider_periods_exact_and_itrc_constants():
    # T1 = 0.7718 Tp, Tz = 0.7104 Tp in closed form; the ITTC (1978) 173 and 691 constants.
    st = sea_state_statistics("ittc", 4.0, 10.0)
    assert st.t1 == pytest.approx(T1_OVER_TP * 10.0, rel=1e-8)  # quadrature + tail ~1e-9
    assert st.tz == pytest.approx(TZ_OVER_TP * 10.0, rel=1e-8)
    assert T1_OVER_TP == pytest.approx(0.7718, abs=5e-5)
    assert TZ_OVER_TP == pytest.approx(0.7104, abs=5e-5)
    w = np.array([0.4, 0.7, 1.3])
    t1, hs = 7.0, 3.0
    itrc_1978 = 173.0 * hs**2 / t1**4 / w**5 * np.exp(-691.0 / (t1**4 * w**4))
    np.testing.assert_allclose(ittc(w, hs, t1=t1), itrc_1978, rtol=0.01)  # 173, 691 rounded
    # ISSC in T1 with 0.11/0.44 is the same shape with T1 = 0.7703 Tp.
    issc_pub = 0.11 / (2 * np.pi) * hs**2 * t1 * (w * t1 / (2 * np.pi)) ** -5 * np.exp(
        -0.44 * (w * t1 / (2 * np.pi)) ** -4)
    np.testing.assert_allclose(issc(w, hs, t1=t1), issc_pub, rtol=1e-13)


def test_pm_fully_developed_alpha_and_peak():
    # Without Tp, PM is alpha g^2 w^-5 exp(-5/4 (wp/w)^4), alpha = 0.0081.
    tp = fully_developed_peak_period(4.0)
    assert tp == pytest.approx(10.0, abs=0.01)  # Hs = 4 m <-> Tp = 10 s
    wp = 2 * np.pi / tp
    w = np.array([0.5, 0.9, 1.5])
    np.testing.assert_allclose(pierson_moskowitz(w, 4.0),
                               0.0081 * 9.81**2 / w**5 * np.exp(-1.25 * (wp / w) ** 4), rtol=1e-12)


def test_jonswap_shape_peak_and_gamma():
    wp = 2 * np.pi / 10.0
    for gamma in (1.0, 3.3, 7.0):
        c = jonswap_normalisation(gamma)
        # At the peak, S = C gamma S_PM(wp) exactly.
        assert float(jonswap(wp, 4.0, 10.0, gamma)) == pytest.approx(
            c * gamma * float(bretschneider(wp, 4.0, 10.0)), rel=1e-14)
        st = sea_state_statistics("jonswap", 4.0, 10.0, gamma)
        assert st.tp == pytest.approx(10.0, rel=1e-6)  # bounded Brent to 1e-10 rad/s (flat top)
    # gamma = 1 is PM.
    w = np.linspace(0.2, 3, 50)
    np.testing.assert_allclose(jonswap(w, 4.0, 10.0, 1.0), bretschneider(w, 4.0, 10.0))
    # The closed approximation 1 - 0.287 ln(gamma) agrees within 1 % at gamma = 3.3.
    assert jonswap_normalisation(3.3) == pytest.approx(1 - 0.287 * math.log(3.3), rel=0.01)


def test_spectrum_errors():
    with pytest.raises(SeakeepError, match="gamma"):
        jonswap(1.0, 4.0, 10.0, 0.5)
    with pytest.raises(SeakeepError, match="Hs"):
        bretschneider(1.0, -1.0, 10.0)
    with pytest.raises(SeakeepError, match="Tp"):
        spectrum_function("pm", 4.0, 0.0)
    with pytest.raises(SeakeepError, match="unknown wave spectrum"):
        spectrum_function("neumann", 4.0, 10.0)
    with pytest.raises(SeakeepError, match="exactly one"):
        ittc(1.0, 4.0, tp=10.0, t1=7.0)


def test_moments_and_statistics_of_a_known_spectrum():
    st = sea_state_statistics("jonswap", 3.0, 9.0, 3.3)
    assert st.m0 == pytest.approx(9.0 / 16.0, rel=1e-9)  # Simpson + analytic tail
    assert st.hs == pytest.approx(3.0, rel=1e-9)
    assert 0.0 < st.epsilon < 1.0
    # The array-moment routine on a rectangle spectrum: m_n = S (b^(n+1) - a^(n+1)) / (n+1).
    w = np.linspace(0.5, 1.5, 201)
    m = spectral_moments(w, np.full_like(w, 2.0), orders=(0, 1, 2, 4))
    assert m[0] == pytest.approx(2.0)
    assert m[2] == pytest.approx(2.0 * (1.5**3 - 0.5**3) / 3)
    assert m[4] == pytest.approx(2.0 * (1.5**5 - 0.5**5) / 5, rel=1e-9)


# ------------------------------------------------------------------ Rayleigh

def test_rayleigh_book_example_table_5_5():
    # Book's Rayleigh example: E = 8.59^2 = 73.8 ft^2. Legible: p(2.5) = 0.0623,
    # p(17.5) = 0.0075 (4 decimals), P(H > 10) = 0.258 (3 decimals).
    e = 8.59**2
    assert float(rayleigh_pdf(2.5, e)) == pytest.approx(0.0623, abs=5e-5)
    assert float(rayleigh_pdf(17.5, e)) == pytest.approx(0.0075, abs=5e-5)
    assert float(rayleigh_exceedance(10.0, e)) == pytest.approx(0.258, abs=5e-4)
    # The book's area check: 5-8-(-1) rule on 0-2.5 ft gives 0.084, Simpson 2.5-22.5 gives
    # 0.918, total ~1.0 (book, 3 decimals; the 5-8-1 rule is coarse, so compare to 0.002).
    h = np.arange(0.0, 22.51, 2.5)
    p = rayleigh_pdf(h, e)
    first = 2.5 / 12 * (5 * p[0] + 8 * p[1] - p[2])
    rest = integrate.simpson(p[1:], x=h[1:])
    assert first == pytest.approx(0.084, abs=0.002)
    assert rest == pytest.approx(0.918, abs=0.002)
    # Mean height 0.886 sqrt(E) = 7.61 ft (the book, with 0.89, prints 7.65).
    assert rayleigh_mean_of_highest(1.0, e) == pytest.approx(7.61, abs=0.005)


def test_rayleigh_factors_5_3a_to_c_and_amplitude_table():
    assert rayleigh_mean_of_highest(1.0, 1.0) == pytest.approx(0.886, abs=5e-4)
    assert rayleigh_mean_of_highest(1 / 3, 1.0) == pytest.approx(1.416, abs=5e-4)
    assert rayleigh_mean_of_highest(0.1, 1.0) == pytest.approx(1.800, abs=5e-4)
    # Amplitudes E = 2 m0: 1.25, 2.00, 2.55 sqrt(m0) (book table; 2.546 by theory).
    assert rayleigh_mean_of_highest(1.0, 2.0) == pytest.approx(1.25, abs=0.005)
    assert rayleigh_mean_of_highest(1 / 3, 2.0) == pytest.approx(2.00, abs=0.005)
    assert rayleigh_mean_of_highest(0.1, 2.0) == pytest.approx(2.55, abs=0.005)
    # Heights E = 8 m0: H1/3 = 4.0 sqrt(m0) (book 5.6).
    assert rayleigh_mean_of_highest(1 / 3, 8.0) == pytest.approx(4.0, abs=0.01)


def test_rayleigh_moments_by_integration():
    # Mean sqrt(pi E)/2, mean square E, and the 1/3 mean by direct integration (quad 1e-10).
    e = 3.7
    mean = integrate.quad(lambda h: h * float(rayleigh_pdf(h, e)), 0, np.inf)[0]
    msq = integrate.quad(lambda h: h * h * float(rayleigh_pdf(h, e)), 0, np.inf)[0]
    assert mean == pytest.approx(math.sqrt(math.pi * e) / 2, rel=1e-9)
    assert msq == pytest.approx(e, rel=1e-9)
    h3 = math.sqrt(e * math.log(3.0))
    top = integrate.quad(lambda h: h * float(rayleigh_pdf(h, e)), h3, np.inf)[0] * 3.0
    assert rayleigh_mean_of_highest(1 / 3, e) == pytest.approx(top, rel=1e-9)


def test_expected_maximum_of_n():
    # N = 1: the mean; large N: sqrt(ln N) + gamma_Euler / (2 sqrt(ln N)) (error O(1/ln^1.5 N),
    # 0.3 % at N = 1e4); Monte Carlo with 20000 samples of N = 100 (std error 0.3 %).
    assert rayleigh_expected_max(1, 1.0) == pytest.approx(math.sqrt(math.pi) / 2, rel=1e-9)
    n = 10_000
    asym = math.sqrt(math.log(n)) + 0.5772156649 / (2 * math.sqrt(math.log(n)))
    assert rayleigh_expected_max(n, 1.0) == pytest.approx(asym, rel=0.005)
    rng = np.random.default_rng(7)
    samples = np.sqrt(-np.log(rng.random((20000, 100)))).max(axis=1)
    assert rayleigh_expected_max(100, 1.0) == pytest.approx(samples.mean(), rel=0.01)
    assert rayleigh_most_probable_max(1000, 4.0) == pytest.approx(2 * math.sqrt(math.log(1000)))


# ------------------------------------------------------------------ spreading

@pytest.mark.parametrize("s", [1.0, 2.5, 10.0, 75.0, 600.0])
def test_cos2s_is_normalised_and_has_the_right_spread(s):
    # quad to 1e-10 on a smooth integrand: tolerances 1e-9 / 1e-8.
    total = integrate.quad(lambda th: float(cos2s(th, s)), -np.pi, np.pi, points=[0.0])[0]
    assert total == pytest.approx(1.0, rel=1e-9)
    mean_cos = integrate.quad(lambda th: math.cos(th) * float(cos2s(th, s)), -np.pi, np.pi,
                              points=[0.0])[0]
    assert mean_cos == pytest.approx(s / (s + 1), rel=1e-8)
    with pytest.raises(SeakeepError, match="long-crested"):
        cos2s(0.0, 0.0)


# ------------------------------------------------------------------ encounter

def test_encounter_frequency_book_examples():
    # Example 4.26: mu = 150 deg, V = 33.78 ft/s: we = w + 0.9085 w^2 (book, 4 digits).
    w = np.array([0.1, 0.5, 1.0])
    we = encounter_frequency(w, 33.78, 150.0, g=G_FT)
    np.testing.assert_allclose((we - w) / w**2, 0.9085, atol=5e-5)
    # Example 4.24: synchronous rolling, w = 0.474 (L = 900 ft), V = 59.1 ft/s, we = 0.419:
    # the book says mu ~ 82.5 deg; its own numbers give cos mu = 0.1336, mu = 82.3 deg.
    mu = heading_for_encounter_frequency(0.474, 0.419, 35 * 1.689, g=G_FT)
    assert mu == pytest.approx(82.3, abs=0.1)
    # Beam seas and zero speed: we = w.
    np.testing.assert_allclose(encounter_frequency(w, 10.0, 90.0), w, rtol=1e-15)
    np.testing.assert_allclose(encounter_period(w, 0.0, 0.0), 2 * np.pi / w)


@pytest.mark.parametrize("depth", [math.inf, 40.0, 8.0])
@pytest.mark.parametrize("heading", [0.0, 45.0, 90.0, 135.0, 180.0])
@pytest.mark.parametrize("speed", [0.0, 3.0, 10.0])
def test_encounter_inverse_round_trips(depth, heading, speed):
    # Every returned w meets the ship at |we| (to 1e-12), and the count is right:
    # one root unless following seas with we below the fold (three).
    for we in (0.05, 0.3, 0.8, 1.5):
        roots = wave_frequencies_for_encounter(we, speed, heading, depth)
        assert np.all(np.diff(roots) > 0)
        np.testing.assert_allclose(np.abs(encounter_frequency(roots, speed, heading, depth)), we,
                                   rtol=1e-11)
        fold = max_encounter_frequency(speed, heading, depth)
        expected = 3 if (speed * math.cos(math.radians(heading)) > 1e-9 and we < fold) else 1
        assert roots.size == expected


def test_encounter_roots_match_closed_form_deep_following():
    # Deep following seas: w_e = w - a w^2, a = U cos mu / g: roots of a w^2 - w +- we = 0.
    u, mu, we = 6.0, 20.0, 0.25
    a = u * math.cos(math.radians(mu)) / 9.81
    expect = sorted([(1 - math.sqrt(1 - 4 * a * we)) / (2 * a),
                     (1 + math.sqrt(1 - 4 * a * we)) / (2 * a),
                     (1 + math.sqrt(1 + 4 * a * we)) / (2 * a)])
    np.testing.assert_allclose(wave_frequencies_for_encounter(we, u, mu), expect, rtol=1e-14)
    assert max_encounter_frequency(u, mu) == pytest.approx(1 / (4 * a), rel=1e-14)


def _encounter_m0(spec, speed, heading, depth=math.inf):
    fold = max_encounter_frequency(speed, heading, depth)
    se = lambda x: float(encounter_spectrum(x, spec, speed, heading, depth))  # noqa: E731
    opts = dict(epsabs=1e-9, epsrel=1e-7, limit=200)
    if math.isfinite(fold) and fold > 0:
        # The 1/sqrt singularity at the fold is an endpoint of both pieces (quad handles it).
        return (integrate.quad(se, 0.0, fold, **opts)[0]
                + integrate.quad(se, fold, 3 * fold, **opts)[0]
                + integrate.quad(se, 3 * fold, np.inf, **opts)[0])
    return integrate.quad(se, 0.0, 2.0, **opts)[0] + integrate.quad(se, 2.0, np.inf, **opts)[0]


@pytest.mark.parametrize("heading,depth", [(180.0, math.inf), (135.0, math.inf),
                                           (0.0, math.inf), (30.0, math.inf), (0.0, 60.0)])
def test_encounter_spectrum_keeps_m0(heading, depth):
    # Sum over branches of S / |dwe/dw| conserves the variance, also across the
    # following-sea fold (integrable 1/sqrt singularity). m0 = 1 m^2; quad error ~1e-6 at the
    # singular endpoint, so tolerance 1e-4.
    spec = spectrum_function("jonswap", 4.0, 10.0, 3.3)
    assert _encounter_m0(spec, 8.0, heading, depth) == pytest.approx(1.0, rel=1e-4)


def test_encounter_spectrum_head_sea_shifts_energy_up():
    spec = spectrum_function("pm", 4.0, 10.0)
    we = np.linspace(0.2, 2.5, 400)
    se = encounter_spectrum(we, spec, 8.0, 180.0)
    assert we[np.argmax(se)] > 2 * np.pi / 10.0 * 1.2  # head-sea peak well above wp


def test_section_5_4_band_density_and_example_5_3_wave_spectrum():
    # Sec. 5.4 procedure (Fig. 5.14): amplitudes 0.866, 1.414, 1.118, 0.707 ft in the band
    # 0.75-0.85 rad/s: S(0.8) = 2.25 / 0.1 = 22.5 ft^2 s (book; amplitudes printed to 3 dp).
    assert band_spectral_density([0.866, 1.414, 1.118, 0.707], 0.1) == pytest.approx(22.5,
                                                                                       abs=0.01)
    # Example 5.3: wave spectrum ordinates (1/2) za^2 / 0.2 = 5.625, 15.625, 10.0, 2.5 ft^2 s.
    ordinates = [band_spectral_density([za], 0.2) for za in (1.5, 2.5, 2.0, 1.0)]
    np.testing.assert_allclose(ordinates, [5.625, 15.625, 10.0, 2.5])


def test_fmu_spectrum_codes_name_the_same_spectra():
    w = np.linspace(0.2, 2.0, 30)
    for code, name in ((1, "jonswap"), (2, "pm"), (3, "ittc"), (4, "issc")):
        np.testing.assert_array_equal(spectrum_function(code, 4.0, 10.0)(w),
                                      spectrum_function(name, 4.0, 10.0)(w))
    with pytest.raises(SeakeepError, match="sea.spectrum code"):
        spectrum_function(0, 4.0, 10.0)
