"""Linear (Airy) dispersion in any depth: w^2 = g k tanh(k h), celerity, group velocity.

All functions are vectorised (numpy broadcasting) and SI: omega in rad/s, k in rad/m, depth h
in m (`math.inf` = deep water), g in m/s^2. Deep and shallow limits come out exactly:
h = inf gives k = w^2/g; k h -> 0 gives c -> sqrt(g h).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from seakeep_model.errors import SeakeepError
from seakeep_model.units import G

#: k h beyond which tanh(k h) == 1 in binary64 (tanh(19.1) rounds to 1): deep water exactly.
KH_DEEP = 19.1
_NEWTON_MAX_ITER = 60


def check_depth(depth: float) -> float:
    """`depth` as a float, or SeakeepError unless it is > 0 (math.inf allowed)."""
    depth = float(depth)
    if not depth > 0.0:
        raise SeakeepError(f"water depth must be > 0 m (math.inf for deep water), got {depth}")
    return depth


def check_g(g: float) -> float:
    """`g` as a float, or SeakeepError unless it is finite and > 0."""
    g = float(g)
    if not (g > 0.0 and math.isfinite(g)):
        raise SeakeepError(f"gravity g must be a finite value > 0 m/s^2, got {g}")
    return g


def solve_kh(y: ArrayLike) -> np.ndarray:
    """Solve x tanh x = y for x = k h >= 0, where y = w^2 h / g >= 0.

    Initial guess x0 = y / sqrt(tanh y) (Eckart, within 5 % for all y; exact in both limits),
    then Newton on f(x) = x tanh x - y until |dx| <= 1e-15 x. The C code repeats this rule.
    """
    y = np.asarray(y, dtype=float)
    shape = y.shape
    y = np.atleast_1d(y).ravel()
    if np.any(y < 0.0) or np.any(np.isnan(y)):
        raise SeakeepError("w^2 h / g must be >= 0 (negative or NaN frequency or depth)")
    x = np.where(y > 0.0, y / np.sqrt(np.tanh(np.where(y > 0.0, y, 1.0))), 0.0)
    deep = y >= KH_DEEP
    x = np.where(deep, y, x)
    active = (~deep) & (y > 0.0)
    for _ in range(_NEWTON_MAX_ITER):
        if not np.any(active):
            break
        xa = x[active]
        t = np.tanh(xa)
        dx = (xa * t - y[active]) / (t + xa * (1.0 - t * t))
        x[active] = xa - dx
        done = np.abs(dx) <= 1e-15 * np.abs(xa)
        idx = np.flatnonzero(active)
        active[idx[done]] = False
    return x.reshape(shape)


def wave_number(omega: ArrayLike, depth: float = math.inf, g: float = G) -> np.ndarray:
    """Wave number k (rad/m) of waves of circular frequency `omega` (rad/s) in `depth` (m).

    Solves w^2 = g k tanh(k h); deep water (depth = inf, or k h >= 19.1) gives k = w^2/g
    exactly. omega = 0 gives k = 0. Negative omega is an error.
    """
    depth, g = check_depth(depth), check_g(g)
    omega = np.asarray(omega, dtype=float)
    if np.any(omega < 0.0) or np.any(np.isnan(omega)):
        raise SeakeepError("wave frequency omega must be >= 0 rad/s")
    k_deep = omega * omega / g
    if math.isinf(depth):
        return k_deep
    return solve_kh(k_deep * depth) / depth


def angular_frequency(k: ArrayLike, depth: float = math.inf, g: float = G) -> np.ndarray:
    """Circular frequency w = sqrt(g k tanh(k h)) (rad/s) of the wave number `k` (rad/m)."""
    depth, g = check_depth(depth), check_g(g)
    k = np.asarray(k, dtype=float)
    if np.any(k < 0.0):
        raise SeakeepError("wave number k must be >= 0 rad/m")
    return np.sqrt(g * k * _tanh_kh(k, depth))


def _tanh_kh(k: np.ndarray, depth: float) -> np.ndarray:
    return np.ones_like(k) if math.isinf(depth) else np.tanh(k * depth)


def phase_velocity(k: ArrayLike, depth: float = math.inf, g: float = G) -> np.ndarray:
    """Celerity c = w / k = sqrt((g/k) tanh(k h)) (m/s); k -> 0 gives sqrt(g h)."""
    depth, g = check_depth(depth), check_g(g)
    k = np.asarray(k, dtype=float)
    if np.any(k < 0.0):
        raise SeakeepError("wave number k must be >= 0 rad/m")
    if math.isinf(depth):
        with np.errstate(divide="ignore"):
            return np.sqrt(g / k)
    kh = k * depth
    # tanh(kh)/kh -> 1 as kh -> 0: c^2 = g h tanh(kh)/kh.
    ratio = np.where(kh > 1e-8, np.tanh(kh) / np.where(kh > 1e-8, kh, 1.0), 1.0 - kh * kh / 3.0)
    return np.sqrt(g * depth * ratio)


def group_velocity_ratio(k: ArrayLike, depth: float = math.inf) -> np.ndarray:
    """n = c_g / c = (1 + 2kh / sinh 2kh) / 2: 1/2 in deep water, 1 in shallow water."""
    k = np.asarray(k, dtype=float)
    if math.isinf(depth):
        return np.full_like(k, 0.5)
    x = 2.0 * k * depth
    # 2kh / sinh 2kh = 2x e^-x / (1 - e^-2x), stable for all x >= 0 (-> 1 as x -> 0).
    with np.errstate(invalid="ignore", divide="ignore"):
        term = np.where(x > 1e-8, 2.0 * x * np.exp(-x) / -np.expm1(-2.0 * np.maximum(x, 1e-8)),
                        1.0 - x * x / 6.0)
    return 0.5 * (1.0 + term)


def group_velocity(k: ArrayLike, depth: float = math.inf, g: float = G) -> np.ndarray:
    """Group velocity c_g = dw/dk = c (1 + 2kh / sinh 2kh) / 2 (m/s), the energy speed."""
    return phase_velocity(k, depth, g) * group_velocity_ratio(k, check_depth(depth))


def wavelength(omega: ArrayLike, depth: float = math.inf, g: float = G) -> np.ndarray:
    """Wavelength L = 2 pi / k (m) of waves of frequency `omega` (rad/s)."""
    with np.errstate(divide="ignore"):
        return 2.0 * np.pi / wave_number(omega, depth, g)


def wavelength_from_period(period: ArrayLike, depth: float = math.inf, g: float = G) -> np.ndarray:
    """Wavelength L (m) of waves of period T (s); deep water L = g T^2 / (2 pi)."""
    period = np.asarray(period, dtype=float)
    if np.any(period <= 0.0):
        raise SeakeepError("wave period must be > 0 s")
    return wavelength(2.0 * np.pi / period, depth, g)


def period_from_wavelength(length: ArrayLike, depth: float = math.inf, g: float = G) -> np.ndarray:
    """Period T (s) of waves of length L (m); deep water T = sqrt(2 pi L / g)."""
    length = np.asarray(length, dtype=float)
    if np.any(length <= 0.0):
        raise SeakeepError("wavelength must be > 0 m")
    return 2.0 * np.pi / angular_frequency(2.0 * np.pi / length, depth, g)


def depth_regime(k: float, depth: float) -> str:
    """'deep' (h > L/2), 'shallow' (h < L/20) or 'intermediate', the book's criteria."""
    depth = check_depth(depth)
    if math.isinf(depth):
        return "deep"
    h_over_l = depth * float(k) / (2.0 * math.pi)
    return "deep" if h_over_l > 0.5 else ("shallow" if h_over_l < 0.05 else "intermediate")
