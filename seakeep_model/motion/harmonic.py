"""Simple harmonic motion and same-frequency harmonic addition (book Ch. 2, eqs 2.1-2.11).

z = z_a cos(w t + eps): eps > 0 leads cos(w t), eps < 0 lags. Units are whatever the caller
uses (the amplitude's unit; w in rad/s, phases in rad unless a name says _deg).
"""

from __future__ import annotations

import numpy as np

ArrayLike = float | np.ndarray

__all__ = ["add_harmonics", "phase_shift", "shm", "shm_energy"]


def shm(
    t: ArrayLike, amplitude: float, omega: float, phase: float = 0.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Displacement, velocity and acceleration of z = z_a cos(w t + eps) (eqs 2.1-2.3).

    Velocity amplitude z_a w (leads by 90 deg), acceleration amplitude z_a w^2 (leads by 180).
    """
    arg = omega * np.asarray(t, dtype=float) + phase
    z = amplitude * np.cos(arg)
    return z, -amplitude * omega * np.sin(arg), -amplitude * omega**2 * np.cos(arg)


def shm_energy(mass: float, omega: float, amplitude: float) -> float:
    """Total energy E = m w^2 z_a^2 / 2 = 2 pi^2 m z_a^2 / T^2 (eq. 2.7), constant in time."""
    return 0.5 * mass * omega**2 * amplitude**2


def add_harmonics(
    a1: ArrayLike, a2: ArrayLike, delta: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """a1 cos(w t) + a2 cos(w t + delta) = a cos(w t + eps) (eqs 2.8-2.11).

    Returns (a, eps): a = sqrt(a1^2 + a2^2 + 2 a1 a2 cos delta) and eps the lead of the sum over
    the first component, by atan2 (so it is right in every quadrant). The same holds with sin
    in place of cos throughout. Phases in rad.
    """
    total = np.asarray(a1) + np.asarray(a2) * np.exp(1j * np.asarray(delta))
    return np.abs(total), np.angle(total)


def phase_shift(phase: ArrayLike, omega: ArrayLike) -> np.ndarray:
    """Shift of z_a cos(w t + eps) along the t axis (where the argument is zero): -eps/w."""
    return -np.asarray(phase) / np.asarray(omega)
