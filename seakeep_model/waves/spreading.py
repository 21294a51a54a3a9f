"""Directional spreading: the cos-2s (Longuet-Higgins) function, normalised to 1.

D(theta) = C(s) cos^(2s)((theta - theta0)/2) on -pi < theta - theta0 <= pi (1/rad),
C(s) = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)), so that the integral over a full circle is 1.
Its mean resultant length is E[cos(theta - theta0)] = s / (s + 1).
In seakeep s = 0 means long-crested (all energy in theta0), as the FMU parameter
`sea.spreading` says; the uniform D = 1/(2 pi) that s = 0 would give literally is not offered.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike
from scipy import special

from seakeep_model.errors import SeakeepError


def check_spreading(s: float) -> float:
    """The cos-2s exponent as a float, or SeakeepError unless 0 <= s <= 1000."""
    s = float(s)
    if not 0.0 <= s <= 1000.0:
        raise SeakeepError(f"spreading exponent s must be in [0, 1000] (0 = long-crested), got {s}")
    return s


def cos2s_normalisation(s: float) -> float:
    """C(s) = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) (1/rad), via log-gamma for large s."""
    s = check_spreading(s)
    log_ratio = special.gammaln(s + 1.0) - special.gammaln(s + 0.5)
    return math.exp(log_ratio) / (2.0 * math.sqrt(math.pi))


def cos2s(theta_rad: ArrayLike, s: float, theta0_rad: float = 0.0) -> np.ndarray:
    """Spreading density D(theta) (1/rad) of the cos-2s law about the mean direction theta0."""
    s = check_spreading(s)
    if s == 0.0:
        raise SeakeepError("s = 0 is long-crested in seakeep: there is no spreading density")
    d = np.asarray(theta_rad, dtype=float) - theta0_rad
    d = np.angle(np.exp(1j * d))  # wrap to (-pi, pi]
    return cos2s_normalisation(s) * np.abs(np.cos(0.5 * d)) ** (2.0 * s)


def mean_resultant_length(s: float) -> float:
    """E[cos(theta - theta0)] = s / (s + 1) under cos-2s spreading (1 for long-crested)."""
    s = check_spreading(s)
    return 1.0 if s == 0.0 else s / (s + 1.0)
