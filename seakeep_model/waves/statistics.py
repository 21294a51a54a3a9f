"""Spectral moments, sea-state statistics and the Rayleigh law of wave heights.

Moments m_n = integral of w^n S(w) dw (S in m^2 s/rad, w in rad/s). From them:
Hs = 4 sqrt(m0) (m), Tz = 2 pi sqrt(m0/m2), T1 = 2 pi m0/m1 (s), bandwidth
epsilon = sqrt(1 - m2^2/(m0 m4)).

Rayleigh law (narrow-band sea; heights or amplitudes): p(H) = (2H/E) exp(-H^2/E),
P(H > H1) = exp(-H1^2/E), E = mean of H^2. For heights E = 8 m0, for amplitudes E = 2 m0.
Mean of the highest fraction q: sqrt(E) [a + sqrt(pi)/(2q) erfc(a)], a = sqrt(ln(1/q)):
mean 0.886, 1/3-highest 1.416, 1/10-highest 1.800 times sqrt(E) (book eqs 5.3a-c), so
H1/3 = 4.005 sqrt(m0) (book 5.6: 4.0).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy import integrate, optimize

from seakeep_model.errors import SeakeepError
from seakeep_model.waves import spectra as _spectra


def spectral_moments(omega: ArrayLike, s: ArrayLike, orders: tuple[int, ...] = (0, 1, 2, 4),
                     ) -> dict[int, float]:
    """Moments {n: m_n} of spectrum samples `s` on the increasing grid `omega` (Simpson rule).

    No tail is added beyond the grid: give a grid that covers the spectrum.
    Works for wave, encounter and response spectra alike (units of s times rad^n/s^n).
    """
    w = np.asarray(omega, dtype=float)
    s = np.asarray(s, dtype=float)
    if w.ndim != 1 or w.shape != s.shape or w.size < 3:
        raise SeakeepError("spectral_moments needs 1-D omega and S of the same length >= 3")
    if np.any(np.diff(w) <= 0.0):
        raise SeakeepError("spectral_moments needs a strictly increasing omega grid")
    return {int(n): float(integrate.simpson(w**n * s, x=w)) for n in orders}


def band_spectral_density(amplitudes: ArrayLike, band_width: float) -> float:
    """Spectral density of a band from the amplitudes of the components in it,
    S = (1/2) sum za^2 / dw (m^2 s/rad) (book eq. 5.7; the inverse of a_i = sqrt(2 S dw))."""
    a = np.asarray(amplitudes, dtype=float)
    band_width = float(band_width)
    if not band_width > 0.0:
        raise SeakeepError(f"band width must be > 0 rad/s, got {band_width}")
    return float(0.5 * np.sum(a * a) / band_width)


def significant_height(m0: float) -> float:
    """Hs = 4 sqrt(m0) (m) (book eq. 5.6)."""
    return 4.0 * math.sqrt(m0)


def zero_crossing_period(m0: float, m2: float) -> float:
    """Tz = 2 pi sqrt(m0 / m2) (s)."""
    return 2.0 * math.pi * math.sqrt(m0 / m2)


def mean_period(m0: float, m1: float) -> float:
    """T1 = 2 pi m0 / m1 (s)."""
    return 2.0 * math.pi * m0 / m1


def bandwidth(m0: float, m2: float, m4: float) -> float:
    """Spectral bandwidth epsilon = sqrt(1 - m2^2 / (m0 m4)) (0 narrow, 1 broad)."""
    return math.sqrt(max(0.0, 1.0 - m2 * m2 / (m0 * m4)))


@dataclass(frozen=True)
class SeaStateStatistics:
    """Moments and statistics of a sea spectrum (SI: m, s, rad/s).

    m0..m2 are integrated to infinity (the w^-5 tail beyond the grid added analytically);
    m4 diverges for a w^-5 tail, so m4 and epsilon are integrated up to `omega_cutoff` only.
    """

    spectrum: str
    m0: float  # m^2
    m1: float  # m^2 rad/s
    m2: float  # m^2 rad^2/s^2
    m4: float  # m^2 rad^4/s^4, up to omega_cutoff
    hs: float  # 4 sqrt(m0), m
    tz: float  # s
    t1: float  # s
    tp: float  # s, peak of the spectrum
    omega_peak: float  # rad/s
    epsilon: float  # bandwidth with the truncated m4
    omega_cutoff: float  # rad/s, upper limit of m4

    UNITS = {"m0": "m2", "m1": "m2.rad/s", "m2": "m2.rad2/s2", "m4": "m2.rad4/s4", "hs": "m",
             "tz": "s", "t1": "s", "tp": "s", "omega_peak": "rad/s", "epsilon": "1",
             "omega_cutoff": "rad/s"}

    def as_dict(self) -> dict:
        """Plain dict of the fields (for JSON)."""
        return asdict(self)


def sea_state_statistics(spectrum: str, hs: float, tp: float, gamma: float = 3.3,
                         cutoff_factor: float = 4.0, n_grid: int = 8000) -> SeaStateStatistics:
    """Moments and statistics of a named spectrum ('jonswap', 'pm', 'ittc', 'issc').

    Quadrature: Simpson over [0.2 wp, wp] and [wp, 10 wp] (n_grid/4 and n_grid intervals;
    below 0.2 wp the spectrum is < e^-3000), plus the tail beyond wc = 10 wp for n < 4:
    there every spectrum here is C w^-5 exp(-B w^-4), B = 5/4 wp^4 (the JONSWAP peak
    factor is 1 to e^-1000), and
    integral_wc^inf w^(n-5) exp(-B w^-4) dw = wc^(n-4)/(4-n) - B wc^(n-8)/(8-n) + O(B^2 wc^-8)
    (relative error 1e-8 of a 1e-4-of-m0 tail). m4 is integrated up to
    omega_cutoff = cutoff_factor * wp only (default 4 wp, the synthesis' upper limit).
    """
    name = _spectra.canonical_spectrum_name(spectrum)
    fn = _spectra.spectrum_function(name, hs, tp, gamma)
    wp = 2.0 * math.pi / tp
    w_end = 10.0 * wp
    # Two Simpson pieces split at wp, where JONSWAP's sigma (so its 2nd derivative) jumps.
    w_lo = np.linspace(0.2 * wp, wp, n_grid // 4 + 1)
    w_hi = np.linspace(wp, w_end, n_grid + 1)
    m_lo = spectral_moments(w_lo, fn(w_lo), orders=(0, 1, 2))
    s_hi = fn(w_hi)
    m = spectral_moments(w_hi, s_hi, orders=(0, 1, 2))
    m = {n: m[n] + m_lo[n] for n in m}
    b = 1.25 * wp**4
    c_tail = float(s_hi[-1]) * w_end**5 * math.exp(b / w_end**4)
    for n in (0, 1, 2):
        m[n] += c_tail * (w_end ** (n - 4) / (4 - n) - b * w_end ** (n - 8) / (8 - n))
    wc = float(cutoff_factor) * wp
    if not cutoff_factor >= 1.0:
        raise SeakeepError(f"cutoff_factor (m4 limit over wp) must be >= 1, got {cutoff_factor}")
    w4_lo = np.linspace(0.2 * wp, wp, n_grid // 4 + 1)
    w4_hi = np.linspace(wp, wc, n_grid + 1)
    m4 = (spectral_moments(w4_lo, fn(w4_lo), orders=(4,))[4]
          + (spectral_moments(w4_hi, fn(w4_hi), orders=(4,))[4] if wc > wp else 0.0))
    # Peak: found numerically (grid, then bounded Brent); these spectra peak at wp exactly.
    wfine = np.linspace(0.8 * wp, 1.25 * wp, 451)
    i = int(np.argmax(fn(wfine)))
    lo, hi = wfine[max(i - 1, 0)], wfine[min(i + 1, wfine.size - 1)]
    w_peak = float(optimize.minimize_scalar(lambda x: -float(fn(x)), bounds=(lo, hi),
                                            method="bounded", options={"xatol": 1e-10}).x)
    return SeaStateStatistics(
        spectrum=name, m0=m[0], m1=m[1], m2=m[2], m4=m4, hs=significant_height(m[0]),
        tz=zero_crossing_period(m[0], m[2]), t1=mean_period(m[0], m[1]),
        tp=2.0 * math.pi / w_peak, omega_peak=w_peak, epsilon=bandwidth(m[0], m[2], m4),
        omega_cutoff=wc)


# ---------------------------------------------------------------- Rayleigh statistics

def _check_e(mean_square: float) -> float:
    mean_square = float(mean_square)
    if not mean_square > 0.0:
        raise SeakeepError(f"Rayleigh mean square E must be > 0, got {mean_square}")
    return mean_square


def rayleigh_pdf(h: ArrayLike, mean_square: float) -> np.ndarray:
    """Rayleigh density p(H) = (2H/E) exp(-H^2/E) (1/m); 0 for H < 0. E = mean of H^2."""
    e = _check_e(mean_square)
    h = np.asarray(h, dtype=float)
    return np.where(h >= 0.0, 2.0 * h / e * np.exp(-h * h / e), 0.0)


def rayleigh_exceedance(h: ArrayLike, mean_square: float) -> np.ndarray:
    """P(H > h) = exp(-h^2/E); 1 for h <= 0."""
    e = _check_e(mean_square)
    h = np.asarray(h, dtype=float)
    return np.where(h > 0.0, np.exp(-h * h / e), 1.0)


def rayleigh_mean_of_highest(fraction: float, mean_square: float) -> float:
    """Mean of the highest `fraction` (1 = all, 1/3, 1/10) of Rayleigh heights, same units
    as sqrt(E): sqrt(E) [a + sqrt(pi)/(2q) erfc(a)], a = sqrt(ln(1/q))."""
    e = _check_e(mean_square)
    q = float(fraction)
    if not 0.0 < q <= 1.0:
        raise SeakeepError(f"fraction of highest waves must be in (0, 1], got {fraction}")
    a = math.sqrt(math.log(1.0 / q))
    return math.sqrt(e) * (a + math.sqrt(math.pi) / (2.0 * q) * math.erfc(a))


def rayleigh_most_probable_max(n_waves: float, mean_square: float) -> float:
    """Mode of the largest of N Rayleigh heights, sqrt(E ln N) (large-N form)."""
    e = _check_e(mean_square)
    if not n_waves > 1:
        raise SeakeepError(f"number of waves must be > 1, got {n_waves}")
    return math.sqrt(e * math.log(n_waves))


def rayleigh_expected_max(n_waves: int, mean_square: float) -> float:
    """Expected largest of N independent Rayleigh heights (exact):
    sqrt(E) * integral_0^inf 1 - (1 - exp(-x^2))^N dx.
    For large N it tends to sqrt(E) (sqrt(ln N) + 0.5772 / (2 sqrt(ln N)))."""
    e = _check_e(mean_square)
    n = int(n_waves)
    if n < 1:
        raise SeakeepError(f"number of waves must be >= 1, got {n_waves}")

    def f(x: float) -> float:
        return -math.expm1(n * math.log1p(-math.exp(-x * x))) if x > 0 else 1.0

    x0 = math.sqrt(math.log(n)) if n > 1 else 1.0
    val = integrate.quad(f, 0.0, x0, epsabs=1e-13)[0] + integrate.quad(f, x0, x0 + 12.0,
                                                                      epsabs=1e-13)[0]
    return math.sqrt(e) * val


def number_of_waves(duration: float, tz: float) -> float:
    """Number of waves in a record of `duration` (s) with zero up-crossing period Tz (s)."""
    return float(duration) / float(tz)


def amplitude_mean_square(m0: float) -> float:
    """E for wave AMPLITUDES of a narrow-band sea, 2 m0 (heights: 8 m0)."""
    return 2.0 * float(m0)


def height_mean_square(m0: float) -> float:
    """E for wave HEIGHTS (crest to trough) of a narrow-band sea, 8 m0."""
    return 8.0 * float(m0)


