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


class _FiniteDepth:
    """Scalar w(k), c_g(k) and w_e(k) in finite depth (explicit in k: no inner solve)."""

    def __init__(self, ucos: float, depth: float, g: float) -> None:
        self.ucos, self.h, self.g = ucos, depth, g

    def omega(self, k: float) -> float:
        return math.sqrt(self.g * k * math.tanh(k * self.h))

    def we(self, k: float) -> float:
        return self.omega(k) - k * self.ucos

    def cg(self, k: float) -> float:
        x = 2.0 * k * self.h
        ratio = 0.5 * (1.0 + (x / math.sinh(x) if 1e-8 < x < 700.0 else (1.0 if x <= 1e-8
                                                                            else 0.0)))
        return ratio * self.omega(k) / k

    def solve(self, fn: Callable[[float], float], lo: float, hi: float) -> float:
        return optimize.brentq(fn, lo, hi, xtol=1e-15, rtol=1e-15, maxiter=500)

    def k_star(self) -> float | None:
        """k of the fold, c_g(k*) = U cos mu; None if there is none."""
        if self.ucos <= 0.0 or self.ucos >= math.sqrt(self.g * self.h):
            return None  # head/beam seas, or c_g <= sqrt(g h) <= U cos mu everywhere
        hi = self.g / self.ucos**2
        while self.cg(hi) > self.ucos:
            hi *= 2.0
        return self.solve(lambda k: self.cg(k) - self.ucos, 1e-12 * hi, hi)

    def above(self, target: float, lo: float) -> float:
        """A k > lo with w_e(k) below `target` (w_e decreasing there)."""
        hi = max(2.0 * lo, 1e-6)
        while self.we(hi) > target:
            hi *= 2.0
        return hi

    def roots(self, we: float, k_star: float | None) -> list[float]:
        """Wave frequencies with |w_e| = we (see the module docstring)."""
        fe = self.we
        if self.ucos < 0.0:  # w_e increases monotonically from 0
            hi = 1e-6
            while fe(hi) < we:
                hi *= 2.0
            return [self.omega(self.solve(lambda k: fe(k) - we, 0.0, hi))]
        start = 0.0 if k_star is None else k_star
        ks = [self.solve(lambda k: fe(k) + we, start, self.above(-we, start))]
        if k_star is not None and we < fe(k_star):
            ks.append(self.solve(lambda k: fe(k) - we, 0.0, k_star))
            ks.append(self.solve(lambda k: fe(k) - we, k_star, self.above(we, k_star)))
        return [self.omega(k) for k in ks]


def _critical_omega(ucos: float, depth: float, g: float) -> float | None:
    """w* with c_g(w*) = U cos mu (the fold), or None when there is none (w_e monotone)."""
    if ucos <= 0.0:
        return None
    if math.isinf(depth):
        return g / (2.0 * ucos)
    fd = _FiniteDepth(ucos, depth, g)
    k_star = fd.k_star()
    return None if k_star is None else fd.omega(k_star)


def _deep_roots(we: float, ucos: float, g: float) -> list[float]:
    """Closed-form roots in deep water, w_e = w - a w^2, a = U cos mu / g."""
    a = ucos / g
    if a < 0.0:  # head seas: w = 2 we / (1 + sqrt(1 + 4 |a| we)), no cancellation
        return [2.0 * we / (1.0 + math.sqrt(1.0 - 4.0 * a * we))]
    roots = [(1.0 + math.sqrt(1.0 + 4.0 * a * we)) / (2.0 * a)]  # w_e = -we
    disc = 1.0 - 4.0 * a * we
    if disc > 0.0:
        root = math.sqrt(disc)
        roots += [2.0 * we / (1.0 + root), (1.0 + root) / (2.0 * a)]
    return roots


def _check_we(omega_e: float) -> float:
    we = float(omega_e)
    if not (we > 0.0 and math.isfinite(we)):
        raise SeakeepError(f"encounter frequency must be a finite value > 0 rad/s, got {omega_e}")
    return we


def wave_frequencies_for_encounter(omega_e: float, speed: float, heading_deg: float,
                                   depth: float = math.inf, g: float = G) -> np.ndarray:
    """All wave frequencies w > 0 (rad/s, sorted) met at the encounter frequency |w_e|.

    One in head and beam seas (and at zero speed); in following seas up to three (see the
    module docstring). `omega_e` (rad/s) must be > 0. Deep water in closed form; finite depth
    by bracketed Brent iterations in k (w_e(k) is explicit), to ~1e-15.
    """
    return _frequencies_for_encounter([_check_we(omega_e)], speed, heading_deg, depth, g)[0]


def _frequencies_for_encounter(we_list: list[float], speed: float, heading_deg: float,
                               depth: float, g: float) -> list[np.ndarray]:
    depth, g = check_depth(depth), check_g(g)
    ucos = _u_cos(speed, heading_deg)
    if ucos == 0.0:
        return [np.array([we]) for we in we_list]
    if math.isinf(depth):
        return [np.array(sorted(_deep_roots(we, ucos, g))) for we in we_list]
    fd = _FiniteDepth(ucos, depth, g)
    k_star = fd.k_star()
    return [np.array(sorted(fd.roots(we, k_star))) for we in we_list]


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
    flat = np.atleast_1d(np.asarray(omega_e, dtype=float)).ravel()
    res = np.zeros(flat.size)
    positive = np.flatnonzero(flat > 0.0)
    roots = _frequencies_for_encounter([float(flat[i]) for i in positive], speed, heading_deg,
                                       depth, g)
    for i, r in zip(positive, roots, strict=True):
        jac = np.abs(encounter_derivative(r, speed, heading_deg, depth, g))
        with np.errstate(divide="ignore"):
            res[i] = float(np.sum(np.asarray(spectrum(r)) / jac))
    return res.reshape(np.shape(omega_e))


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
