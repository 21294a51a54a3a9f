"""Motion-sickness incidence (MSI): O'Hanlon & McCauley (1974), in Lloyd's (1989) form.

O'Hanlon & McCauley exposed some 500 seated subjects to vertical sinusoidal motion for two
hours and fitted the percentage who vomited as a cumulative normal distribution of the log of
the acceleration, with a mean that depends on the frequency. Lloyd ("Seakeeping: Ship
Behaviour in Rough Weather", 1989, p. 335) gives the fit for irregular motion as

    MSI = 100 Phi(z) %,   z = (log10(a / g) - mu) / 0.4,   mu = -0.819 + 2.32 (log10 we)^2

with a the MEAN ABSOLUTE vertical acceleration (for a Gaussian process a = sqrt(2/pi)
sqrt(m4) of the vertical displacement spectrum), we = sqrt(m4/m2) (rad/s) the mean encounter
frequency of the vertical motion, and Phi the standard normal distribution function.
The most provocative frequency is we = 1 rad/s (0.16 Hz), where MSI = 50 % at a = 0.152 g:
the experiments' finding that sickness peaks near 1/6 Hz.
Exposure: the fit is for 2 hours. Longer exposures give a higher incidence; this module does
not model the exposure time (McCauley et al. 1976 did), so a "20 % in 4 h" limit evaluated
with it is optimistic.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike
from scipy.special import ndtr, ndtri

from seakeep_model.errors import SeakeepError

MSI_SIGMA = 0.4          #: standard deviation of log10(a/g) in Lloyd's fit
MEAN_ABS_OVER_RMS = math.sqrt(2.0 / math.pi)   #: E|a| / rms for a Gaussian process


def msi_log_mean(omega_e: ArrayLike) -> np.ndarray:
    """mu(we) = -0.819 + 2.32 (log10 we)^2: log10(a/g) at which MSI = 50 % (we in rad/s)."""
    we = np.asarray(omega_e, dtype=float)
    return -0.819 + 2.32 * np.log10(np.where(we > 0, we, np.nan)) ** 2


def motion_sickness_incidence(mean_abs_acceleration: ArrayLike, omega_e: ArrayLike,
                              g: float = 9.81) -> np.ndarray:
    """MSI (%) after 2 h for a mean absolute vertical acceleration (m/s^2) at a mean
    encounter frequency (rad/s); 0 where the acceleration is 0."""
    a = np.asarray(mean_abs_acceleration, dtype=float)
    if np.any(a < 0):
        raise SeakeepError("MSI: the mean absolute acceleration must be >= 0 m/s^2")
    with np.errstate(divide="ignore"):
        z = (np.log10(a / g) - msi_log_mean(omega_e)) / MSI_SIGMA
    return 100.0 * ndtr(z)


def msi_limit_acceleration(msi_percent: float, omega_e: ArrayLike, g: float = 9.81
                           ) -> np.ndarray:
    """The mean absolute vertical acceleration (m/s^2) at which MSI reaches `msi_percent`
    at the encounter frequency omega_e (rad/s): g 10^(mu + 0.4 Phi^-1(MSI/100))."""
    if not 0 < msi_percent < 100:
        raise SeakeepError(f"MSI limit must be in (0, 100) %, got {msi_percent}")
    return g * 10.0 ** (msi_log_mean(omega_e) + MSI_SIGMA * ndtri(msi_percent / 100.0))
