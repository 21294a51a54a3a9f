"""Wave spectra S(w) (m^2 s/rad) as functions of the circular frequency w (rad/s).

Every spectrum here is one-sided, S(w) = 0 for w <= 0, and integrates to m0 = Hs^2 / 16.

* `bretschneider(w, hs, tp)`: the two-parameter form
  S = (5/16) Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4), wp = 2 pi / Tp.
  For S = A w^-5 exp(-B w^-4) the moments are m_n = (A/4) B^(n/4 - 1) Gamma(1 - n/4), so the
  periods are exact multiples of Tp: T1 = 2 pi m0/m1 = T1_OVER_TP Tp (0.7718 Tp) and
  Tz = 2 pi sqrt(m0/m2) = TZ_OVER_TP Tp (0.7104 Tp); m4 diverges (w^-5 tail).
* `ittc(w, hs, tp=|t1=|tz=)`: the ITTC/Bretschneider two-parameter spectrum; it IS the form
  above, parameterised by whichever period is given (exact conversions). With T1 its
  constants are A = 172.8 Hs^2/T1^4, B = 691.2/T1^4, the ITTC (1978) "173" and "691".
* `issc(w, hs, t1=|tp=)`: the ISSC (1964) form with its published constants,
  S = 0.11/(2 pi) Hs^2 T1 (w T1/2 pi)^-5 exp(-0.44 (w T1/2 pi)^-4); m0 = Hs^2/16 exactly
  (0.11/(4 0.44) = 1/16), but its T1 is 0.7703 Tp (the rounded 0.44), not 0.7718 Tp.
* `pierson_moskowitz(w, hs, tp=None)`: S = alpha g^2 w^-5 exp(-5/4 (wp/w)^4), alpha = 0.0081.
  Given Tp it is the Hs-Tp form above (the "PM spectrum" of design codes); without Tp it is
  the fully developed sea, where alpha fixes wp = (16 alpha g^2 / (5 Hs^2))^(1/4)
  (Tp = 15.66 sqrt(Hs/g): Hs = 4 m gives Tp = 10.0 s).
* `jonswap(w, hs, tp, gamma=3.3, sigma_a=0.07, sigma_b=0.09)`:
  S = C(gamma) * bretschneider(w, hs, tp) * gamma^r, r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)),
  sigma = sigma_a for w <= wp, sigma_b for w > wp. C(gamma) = `jonswap_normalisation` makes
  m0 = Hs^2/16 exactly; it is computed by a FIXED quadrature rule that the C code repeats
  (see there), not by an approximate formula such as 1 - 0.287 ln(gamma).

With Hs and Tp given, PM, ITTC and ISSC are one and the same function; they differ only in
which period they are naturally stated with.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

from seakeep_model.errors import SeakeepError
from seakeep_model.units import G

PM_ALPHA = 0.0081  #: Phillips constant of the Pierson-Moskowitz spectrum
T1_OVER_TP = (4.0 / 5.0) ** 0.25 / math.gamma(0.75)  #: T1/Tp of the Bretschneider form, 0.7718
TZ_OVER_TP = (4.0 / (5.0 * math.pi)) ** 0.25  #: Tz/Tp of the Bretschneider form, 0.7104
ISSC_T1_OVER_TP = (0.44 / 1.25) ** 0.25  #: T1/Tp of the ISSC form with its 0.44, 0.7703
JONSWAP_QUAD_INTERVALS = 512  #: Simpson intervals on each side of the peak (C uses the same)
JONSWAP_SIGMA_SPAN = 10.0  #: the peak factor is integrated over wp (1 +- 10 sigma)

#: Spectrum names and the integer codes of the FMU parameter `sea.spectrum` (0 = no sea).
SPECTRUM_CODES = {"jonswap": 1, "pm": 2, "ittc": 3, "issc": 4}
SPECTRUM_ALIASES = {"pierson_moskowitz": "pm", "pierson-moskowitz": "pm",
                    "bretschneider": "ittc"}


def _check_positive(name: str, value: float, unit: str) -> float:
    value = float(value)
    if not (value > 0.0 and math.isfinite(value)):
        raise SeakeepError(f"{name} must be a finite value > 0 {unit}, got {value}")
    return value


def check_gamma(gamma: float) -> float:
    """JONSWAP peak enhancement `gamma` as a float, or SeakeepError unless 1 <= gamma <= 20."""
    gamma = float(gamma)
    if not (1.0 <= gamma <= 20.0):
        raise SeakeepError(f"JONSWAP gamma must be in [1, 20] (1 = Pierson-Moskowitz), got {gamma}")
    return gamma


def _w(omega: ArrayLike) -> np.ndarray:
    return np.asarray(omega, dtype=float)


def bretschneider(omega: ArrayLike, hs: float, tp: float) -> np.ndarray:
    """Two-parameter Bretschneider spectrum (5/16) Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4)."""
    hs, tp = _check_positive("Hs", hs, "m"), _check_positive("Tp", tp, "s")
    w = _w(omega)
    wp = 2.0 * math.pi / tp
    pos = w > 0.0
    ws = np.where(pos, w, 1.0)
    s = 5.0 / 16.0 * hs * hs * wp**4 / ws**5 * np.exp(-1.25 * (wp / ws) ** 4)
    return np.where(pos, s, 0.0)


def _one_period(tp: float | None, **others: float | None) -> tuple[str, float]:
    given = {"tp": tp, **others}
    given = {k: v for k, v in given.items() if v is not None}
    if len(given) != 1:
        names = ", ".join(["tp", *others])
        got = ", ".join(sorted(given)) or "none"
        raise SeakeepError(f"give exactly one of the periods {names} (got {got})")
    ((name, value),) = given.items()
    return name, _check_positive(name.upper() if name != "tp" else "Tp", value, "s")


def ittc(omega: ArrayLike, hs: float, tp: float | None = None, t1: float | None = None,
         tz: float | None = None) -> np.ndarray:
    """ITTC/Bretschneider two-parameter spectrum from Hs and ONE of Tp, T1 (mean), Tz (zero
    up-crossing) periods, converted exactly (T1 = 0.7718 Tp, Tz = 0.7104 Tp)."""
    name, value = _one_period(tp, t1=t1, tz=tz)
    factor = {"tp": 1.0, "t1": T1_OVER_TP, "tz": TZ_OVER_TP}[name]
    return bretschneider(omega, hs, value / factor)


def issc(omega: ArrayLike, hs: float, t1: float | None = None,
         tp: float | None = None) -> np.ndarray:
    """ISSC (1964) spectrum 0.11/(2 pi) Hs^2 T1 (w T1/2pi)^-5 exp(-0.44 (w T1/2pi)^-4) from Hs
    and the mean period T1 (or Tp, with T1 = 0.7703 Tp, exact for these constants)."""
    name, value = _one_period(tp, t1=t1)
    return bretschneider(omega, hs, value / ISSC_T1_OVER_TP if name == "t1" else value)


def fully_developed_peak_period(hs: float, g: float = G) -> float:
    """Tp (s) of the fully developed Pierson-Moskowitz sea of significant height `hs` (m)."""
    hs = _check_positive("Hs", hs, "m")
    wp = (16.0 * PM_ALPHA * g * g / (5.0 * hs * hs)) ** 0.25
    return 2.0 * math.pi / wp


def pierson_moskowitz(omega: ArrayLike, hs: float, tp: float | None = None,
                      g: float = G) -> np.ndarray:
    """Pierson-Moskowitz spectrum: with `tp` the Hs-Tp form (= Bretschneider); without, the
    fully developed sea alpha g^2 w^-5 exp(-5/4 (wp/w)^4) with Tp from Hs."""
    if tp is None:
        tp = fully_developed_peak_period(hs, g)
    return bretschneider(omega, hs, tp)


def _simpson(f: Callable[[np.ndarray], np.ndarray], a: float, b: float, n: int) -> float:
    """Composite Simpson rule with n (even) intervals on [a, b]; weights 1, 4, 2, ..., 4, 1."""
    x = a + (b - a) * np.arange(n + 1) / n
    wts = np.full(n + 1, 2.0)
    wts[1::2] = 4.0
    wts[0] = wts[-1] = 1.0
    return float(np.sum(wts * f(x)) * ((b - a) / n) / 3.0)


def jonswap_normalisation(gamma: float, sigma_a: float = 0.07, sigma_b: float = 0.09) -> float:
    """C(gamma) = 1 / I, I = m0 of the un-normalised JONSWAP / (Hs^2/16), by a fixed rule.

    With x = w / wp, I = 1 + 5 * integral of x^-5 exp(-5/4 x^-4) (gamma^r(x) - 1) dx, the
    integrand being zero to double precision outside 1 +- 10 sigma (r = e^-50). The integral is
    a composite Simpson rule with 512 intervals on [max(1 - 10 sigma_a, 0.2), 1] and 512 on
    [1, 1 + 10 sigma_b] (split at the kink of sigma at x = 1). Error < 1e-10 relative (tests).
    """
    gamma = check_gamma(gamma)
    sigma_a = _check_positive("sigma_a", sigma_a, "")
    sigma_b = _check_positive("sigma_b", sigma_b, "")
    if gamma == 1.0:
        return 1.0

    def integrand(sigma: float) -> Callable[[np.ndarray], np.ndarray]:
        def f(x: np.ndarray) -> np.ndarray:
            r = np.exp(-((x - 1.0) ** 2) / (2.0 * sigma * sigma))
            return x**-5 * np.exp(-1.25 * x**-4) * (gamma**r - 1.0)
        return f

    n = JONSWAP_QUAD_INTERVALS
    lo = max(1.0 - JONSWAP_SIGMA_SPAN * sigma_a, 0.2)
    hi = 1.0 + JONSWAP_SIGMA_SPAN * sigma_b
    extra = _simpson(integrand(sigma_a), lo, 1.0, n) + _simpson(integrand(sigma_b), 1.0, hi, n)
    return 1.0 / (1.0 + 5.0 * extra)


def jonswap(omega: ArrayLike, hs: float, tp: float, gamma: float = 3.3, sigma_a: float = 0.07,
            sigma_b: float = 0.09) -> np.ndarray:
    """JONSWAP spectrum C(gamma) S_bretschneider(w) gamma^r, normalised to m0 = Hs^2/16."""
    c = jonswap_normalisation(gamma, sigma_a, sigma_b)
    w = _w(omega)
    wp = 2.0 * math.pi / _check_positive("Tp", tp, "s")
    sigma = np.where(w <= wp, sigma_a, sigma_b)
    r = np.exp(-((w - wp) ** 2) / (2.0 * sigma * sigma * wp * wp))
    return c * bretschneider(w, hs, tp) * gamma**r


def canonical_spectrum_name(name: str | int) -> str:
    """'jonswap', 'pm', 'ittc' or 'issc' for a name, an alias or an FMU `sea.spectrum` code
    (1-4); SeakeepError otherwise."""
    if isinstance(name, (int, np.integer)) and not isinstance(name, bool):
        by_code = {code: key for key, code in SPECTRUM_CODES.items()}
        if int(name) not in by_code:
            raise SeakeepError(f"unknown sea.spectrum code {name}; known: 1 JONSWAP, 2 PM, "
                               "3 ITTC, 4 ISSC")
        return by_code[int(name)]
    key = str(name).strip().lower()
    key = SPECTRUM_ALIASES.get(key, key)
    if key not in SPECTRUM_CODES:
        known = ", ".join(sorted(SPECTRUM_CODES))
        raise SeakeepError(f"unknown wave spectrum {name!r}; known: {known}")
    return key


def spectrum(name: str | int, omega: ArrayLike, hs: float, tp: float,
             gamma: float = 3.3) -> np.ndarray:
    """Evaluate a named spectrum ('jonswap', 'pm', 'ittc', 'issc') from Hs (m) and Tp (s).

    `gamma` is used by JONSWAP only. This is the dispatch the FMU's `sea.spectrum` code uses.
    """
    key = canonical_spectrum_name(name)
    if key == "jonswap":
        return jonswap(omega, hs, tp, gamma)
    return bretschneider(omega, hs, tp)


def spectrum_function(name: str | int, hs: float, tp: float,
                      gamma: float = 3.3) -> Callable[[ArrayLike], np.ndarray]:
    """The named spectrum as a function of omega only (validated once, here)."""
    key = canonical_spectrum_name(name)
    hs, tp = _check_positive("Hs", hs, "m"), _check_positive("Tp", tp, "s")
    if key == "jonswap":
        gamma = check_gamma(gamma)
    return lambda omega: spectrum(key, omega, hs, tp, gamma)
