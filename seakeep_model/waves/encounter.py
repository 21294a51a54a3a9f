"""Encounter frequency, its inverse, and the encounter spectrum (any depth).

w_e = w - k(w) U cos(mu), mu = 180 deg head seas, 0 following, 90 beam (DESIGN.md); U >= 0 is
the ship speed (m/s), k from the dispersion relation in the given depth. w_e is SIGNED here
(w_e < 0: the ship overtakes the waves); a ship feels |w_e|.

Following seas (U cos mu > 0): dw_e/dw = 1 - U cos mu / c_g(w) vanishes where c_g = U cos mu
(deep water w* = g / (2 U cos mu)), where w_e peaks at w_e,max (deep: g / (4 U cos mu)).
So an encounter frequency |w_e| is met by up to three wave frequencies: two with w_e = +|w_e|
(w below and above w*) if |w_e| < w_e,max, and one with w_e = -|w_e| (beyond w_e = 0).
The encounter spectrum sums those branches, S_e(w_e) = sum S(w_i) / |dw_e/dw (w_i)|, and is
integrably singular (1/sqrt) at w_e,max; it keeps m0.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike
from scipy import optimize

from seakeep_model.errors import SeakeepError
from seakeep_model.units import G
from seakeep_model.waves.dispersion import (
    check_depth,
    check_g,
    group_velocity,
    wave_number,
)


def _speed(speed: float) -> float:
    speed = float(speed)
    if not (speed >= 0.0 and math.isfinite(speed)):
        raise SeakeepError(f"ship speed must be a finite value >= 0 m/s, got {speed}")
    return speed


def _u_cos(speed: float, heading_deg: float) -> float:
    heading_deg = float(heading_deg)
    if not math.isfinite(heading_deg):
        raise SeakeepError(f"wave heading must be finite degrees, got {heading_deg}")
    c = math.cos(math.radians(heading_deg))
    return _speed(speed) * (0.0 if abs(c) < 1e-15 else c)  # beam seas exactly: cos 90 deg = 0


def encounter_frequency(omega: ArrayLike, speed: float, heading_deg: float,
                        depth: float = math.inf, g: float = G) -> np.ndarray:
    """Signed encounter frequency w_e = w - k U cos(mu) (rad/s)."""
    k = wave_number(omega, depth, g)
    return np.asarray(omega, dtype=float) - k * _u_cos(speed, heading_deg)


def encounter_period(omega: ArrayLike, speed: float, heading_deg: float,
                     depth: float = math.inf, g: float = G) -> np.ndarray:
    """Encounter period T_e = 2 pi / |w_e| (s); inf where the ship rides with the waves."""
    we = np.abs(encounter_frequency(omega, speed, heading_deg, depth, g))
    with np.errstate(divide="ignore"):
        return np.where(we > 0.0, 2.0 * np.pi / np.where(we > 0.0, we, 1.0), np.inf)


def encounter_derivative(omega: ArrayLike, speed: float, heading_deg: float,
                         depth: float = math.inf, g: float = G) -> np.ndarray:
    """dw_e/dw = 1 - U cos(mu) / c_g(w) (dimensionless)."""
    k = wave_number(omega, depth, g)
    with np.errstate(divide="ignore"):
        return 1.0 - _u_cos(speed, heading_deg) / group_velocity(k, depth, g)


def _critical_omega(ucos: float, depth: float, g: float) -> float | None:
    """w* with c_g(w*) = U cos mu (the fold), or None when there is none (w_e monotone)."""
    if ucos <= 0.0:
        return None
    if math.isinf(depth):
        return g / (2.0 * ucos)
    if ucos >= math.sqrt(g * depth):  # c_g <= sqrt(g h) everywhere: w_e decreases from 0
        return None
    cg = lambda w: float(group_velocity(wave_number(w, depth, g), depth, g)) - ucos  # noqa: E731
    hi = 2.0 * g / ucos
    while cg(hi) > 0.0:
        hi *= 2.0
    return optimize.brentq(cg, 1e-12 * hi, hi, xtol=1e-15, rtol=1e-15, maxiter=500)


def wave_frequencies_for_encounter(omega_e: float, speed: float, heading_deg: float,
                                   depth: float = math.inf, g: float = G) -> np.ndarray:
    """All wave frequencies w > 0 (rad/s, sorted) met at the encounter frequency |w_e|.

    One in head and beam seas (and at zero speed); in following seas up to three (see the
    module docstring). `omega_e` (rad/s) must be > 0.
    """
    depth, g = check_depth(depth), check_g(g)
    we = float(omega_e)
    if not (we > 0.0 and math.isfinite(we)):
        raise SeakeepError(f"encounter frequency must be a finite value > 0 rad/s, got {omega_e}")
    ucos = _u_cos(speed, heading_deg)
    if ucos == 0.0:
        return np.array([we])
    if math.isinf(depth):
        a = ucos / g  # w_e = w - a w^2
        if a < 0.0:  # head seas: w = 2 we / (1 + sqrt(1 + 4 |a| we)), no cancellation
            return np.array([2.0 * we / (1.0 + math.sqrt(1.0 - 4.0 * a * we))])
        roots = [(1.0 + math.sqrt(1.0 + 4.0 * a * we)) / (2.0 * a)]  # w_e = -we
        disc = 1.0 - 4.0 * a * we
        if disc > 0.0:
            root = math.sqrt(disc)
            roots += [2.0 * we / (1.0 + root), (1.0 + root) / (2.0 * a)]
        return np.array(sorted(roots))
    f = lambda w, target: float(w - wave_number(w, depth, g) * ucos) - target  # noqa: E731
    solve = lambda lo, hi, target: optimize.brentq(  # noqa: E731
        f, lo, hi, args=(target,), xtol=1e-14, rtol=1e-15, maxiter=500)
    if ucos < 0.0:  # w_e increases monotonically from 0
        hi = 2.0 * we
        while f(hi, we) < 0.0:
            hi *= 2.0
        return np.array([solve(0.0, hi, we)])
    w_star = _critical_omega(ucos, depth, g)
    roots = []
    start = 0.0 if w_star is None else w_star
    hi = max(2.0 * start, we, 1e-3)
    while f(hi, -we) > 0.0:
        hi *= 2.0
    roots.append(solve(start, hi, -we))
    if w_star is not None:
        we_max = f(w_star, 0.0)
        if we < we_max:
            roots.append(solve(0.0, w_star, we))
            hi2 = w_star
            while f(hi2, we) > 0.0:
                hi2 *= 2.0
            roots.append(solve(w_star, hi2, we))
    return np.array(sorted(roots))


def max_encounter_frequency(speed: float, heading_deg: float, depth: float = math.inf,
                            g: float = G) -> float:
    """The largest w_e over all waves (rad/s): the fold of following seas; inf in head or
    beam seas (w_e grows without bound); 0 when U cos mu >= sqrt(g h) (w_e <= 0 for all w)."""
    depth, g = check_depth(depth), check_g(g)
    ucos = _u_cos(speed, heading_deg)
    w_star = _critical_omega(ucos, depth, g)
    if w_star is None:
        return math.inf if ucos <= 0.0 else 0.0
    return float(encounter_frequency(w_star, speed, heading_deg, depth, g))


def heading_for_encounter_frequency(omega: float, omega_e: float, speed: float,
                                    depth: float = math.inf, g: float = G) -> float:
    """Heading mu in [0, 180] deg at which waves of frequency `omega` are met at `omega_e`
    (w_e = w - k U cos mu solved for cos mu); NaN if no heading gives it. The mirror heading
    -mu (360 - mu) gives the same."""
    k = float(wave_number(omega, depth, g))
    speed = _speed(speed)
    if speed == 0.0 or k == 0.0:
        return math.nan
    c = (float(omega) - float(omega_e)) / (k * speed)
    return math.degrees(math.acos(c)) if -1.0 <= c <= 1.0 else math.nan


def encounter_spectrum(omega_e: ArrayLike, spectrum: Callable[[ArrayLike], np.ndarray],
                       speed: float, heading_deg: float, depth: float = math.inf,
                       g: float = G) -> np.ndarray:
    """Encounter spectrum S_e(|w_e|) = sum over branches S(w_i) / |dw_e/dw(w_i)| (m^2 s/rad).

    `spectrum` maps wave frequency (rad/s) to S(w). Infinite exactly at the fold w_e,max of
    following seas (integrable); 0 for w_e <= 0.
    """
    we = np.atleast_1d(np.asarray(omega_e, dtype=float))
    out = np.zeros_like(we)
    for i, wei in enumerate(we):
        if not wei > 0.0:
            continue
        roots = wave_frequencies_for_encounter(wei, speed, heading_deg, depth, g)
        jac = np.abs(encounter_derivative(roots, speed, heading_deg, depth, g))
        with np.errstate(divide="ignore"):
            out[i] = float(np.sum(np.asarray(spectrum(roots)) / jac))
    return out.reshape(np.shape(omega_e))


def encounter_spectral_moments(omega: ArrayLike, s: ArrayLike, speed: float, heading_deg: float,
                               orders: tuple[int, ...] = (0, 1, 2, 4), depth: float = math.inf,
                               g: float = G) -> dict[int, float]:
    """Moments of the encounter spectrum, m_n,e = integral |w_e(w)|^n S(w) dw, computed in the
    WAVE-frequency domain (Simpson on the increasing grid `omega` with samples `s`): exact
    change of variables, so the following-sea fold needs no special care."""
    from seakeep_model.waves.statistics import spectral_moments

    w = np.asarray(omega, dtype=float)
    we = np.abs(encounter_frequency(w, speed, heading_deg, depth, g))
    s = np.asarray(s, dtype=float)
    return {n: spectral_moments(w, we**n * s, orders=(0,))[0] for n in orders}
