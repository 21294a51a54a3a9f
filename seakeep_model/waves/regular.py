"""Regular (Airy, small-amplitude) waves in any depth: surface, particles, pressure, energy.

A wave travels towards +x (its own direction): zeta = za cos(k x - w t + eps). Depth z below the
still-water level is positive DOWN (0 <= z <= h), as in the book and the body axes; the
vertical particle displacement and velocity are positive UP, like the elevation. With
S(z) = sinh k(h - z) / sinh kh, C(z) = cosh k(h - z) / sinh kh, P(z) = cosh k(h - z) / cosh kh
(all -> e^{-kz} in deep water; evaluated in exponential form, stable for any kh):

  particle displacement  xi = -za C(z) sin(theta),  zeta_v = za S(z) cos(theta),
  particle velocity      u = w za C(z) cos(theta),   w_up = w za S(z) sin(theta),
  orbit semi-axes        za C(z) (horizontal), za S(z) (vertical): circles in deep water,
                         ellipses in finite depth, flat (S = 0) at the bottom,
  gauge pressure         p = rho g (z + za P(z) cos(theta))          (book 3.9-3.11),
  energy per unit area   E = rho g za^2 / 2 (half potential, half kinetic), flux E c_g,

theta = k x - w t + eps. The Smith effect: under a crest p = rho g (z + za P(z)) is less
than the hydrostatic rho g (z + za) of the local water column, by rho g za (1 - P(z)).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from seakeep_model.errors import SeakeepError
from seakeep_model.units import RHO_SEA, G
from seakeep_model.waves import dispersion


def _depth_factors(k: float, depth: float, z: ArrayLike) -> tuple[np.ndarray, ...]:
    """(S, C, P) of the module docstring at depths z (m, down +), for wave number k."""
    z = np.asarray(z, dtype=float)
    if np.any(z < 0.0) or np.any(z > depth):
        raise SeakeepError(f"depth below still water z must be in [0, h = {depth}] m")
    a = np.exp(-k * z)
    if math.isinf(depth):
        return a, a, a
    b = np.exp(-k * (2.0 * depth - z))  # e^{-k(2h - z)}
    e2 = math.exp(-2.0 * k * depth)
    one_minus = -math.expm1(-2.0 * k * depth)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (a - b) / one_minus
        c = (a + b) / one_minus
    return s, c, (a + b) / (1.0 + e2)


@dataclass(frozen=True)
class RegularWave:
    """One regular wave train: amplitude za (m), frequency omega (rad/s), phase eps (rad),
    in water of `depth` (m, inf = deep), travelling towards +x."""

    amplitude: float
    omega: float
    phase: float = 0.0
    depth: float = math.inf
    g: float = G

    def __post_init__(self) -> None:
        if not (self.amplitude >= 0.0 and math.isfinite(self.amplitude)):
            raise SeakeepError(f"wave amplitude must be finite and >= 0 m, got {self.amplitude}")
        if not (self.omega > 0.0 and math.isfinite(self.omega)):
            raise SeakeepError(f"wave frequency must be finite and > 0 rad/s, got {self.omega}")
        dispersion.check_depth(self.depth)
        dispersion.check_g(self.g)

    @classmethod
    def from_wavelength(cls, amplitude: float, length: float, phase: float = 0.0,
                        depth: float = math.inf, g: float = G) -> RegularWave:
        """The wave of a given length L (m) (the book's examples give L, not T)."""
        if not length > 0.0:
            raise SeakeepError(f"wavelength must be > 0 m, got {length}")
        omega = float(dispersion.angular_frequency(2.0 * math.pi / length, depth, g))
        return cls(amplitude, omega, phase, depth, g)

    @classmethod
    def from_period(cls, amplitude: float, period: float, phase: float = 0.0,
                    depth: float = math.inf, g: float = G) -> RegularWave:
        """The wave of a given period T (s)."""
        if not period > 0.0:
            raise SeakeepError(f"wave period must be > 0 s, got {period}")
        return cls(amplitude, 2.0 * math.pi / period, phase, depth, g)

    @property
    def k(self) -> float:
        """Wave number (rad/m)."""
        return float(dispersion.wave_number(self.omega, self.depth, self.g))

    @property
    def wavelength(self) -> float:
        """Wavelength L = 2 pi / k (m)."""
        return 2.0 * math.pi / self.k

    @property
    def period(self) -> float:
        """Period T = 2 pi / omega (s)."""
        return 2.0 * math.pi / self.omega

    @property
    def celerity(self) -> float:
        """Phase velocity c = omega / k (m/s)."""
        return self.omega / self.k

    @property
    def group_velocity(self) -> float:
        """Group (energy) velocity c_g (m/s)."""
        return float(dispersion.group_velocity(self.k, self.depth, self.g))

    @property
    def steepness(self) -> float:
        """Wave slope amplitude k za (rad); H/L = k za / pi."""
        return self.k * self.amplitude

    def theta(self, x: ArrayLike, t: ArrayLike) -> np.ndarray:
        """Phase argument k x - w t + eps (rad)."""
        return self.k * np.asarray(x, dtype=float) - self.omega * np.asarray(t, dtype=float) \
            + self.phase

    def elevation(self, x: ArrayLike, t: ArrayLike) -> np.ndarray:
        """Surface elevation zeta (m, up +)."""
        return self.amplitude * np.cos(self.theta(x, t))

    def displacement(self, x: ArrayLike, z: ArrayLike,
                     t: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Particle displacement (xi horizontal +x, zeta_v vertical up +) (m) about its mean
        position at depth z (m, down +)."""
        s, c, _ = _depth_factors(self.k, self.depth, z)
        th = self.theta(x, t)
        return -self.amplitude * c * np.sin(th), self.amplitude * s * np.cos(th)

    def velocity(self, x: ArrayLike, z: ArrayLike,
                 t: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Particle velocity (u horizontal +x, w vertical up +) (m/s) at depth z (m, down +)."""
        s, c, _ = _depth_factors(self.k, self.depth, z)
        th = self.theta(x, t)
        wa = self.omega * self.amplitude
        return wa * c * np.cos(th), wa * s * np.sin(th)

    def orbit_semi_axes(self, z: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Semi-axes (horizontal, vertical) of the particle orbit at depth z (m)."""
        s, c, _ = _depth_factors(self.k, self.depth, z)
        return self.amplitude * c, self.amplitude * s

    def pressure_head(self, x: ArrayLike, z: ArrayLike, t: ArrayLike) -> np.ndarray:
        """zeta_p = za P(z) cos(theta) (m): dynamic pressure over rho g (lines of equal
        pressure, book 3.10/3.11)."""
        _, _, p = _depth_factors(self.k, self.depth, z)
        return self.amplitude * p * np.cos(self.theta(x, t))

    def pressure(self, x: ArrayLike, z: ArrayLike, t: ArrayLike,
                 rho: float = RHO_SEA) -> np.ndarray:
        """Gauge pressure p = rho g (z + zeta_p) (Pa) at depth z (m, down +) (book 3.9)."""
        return rho * self.g * (np.asarray(z, dtype=float) + self.pressure_head(x, z, t))

    def energy_density(self, rho: float = RHO_SEA) -> float:
        """Mean energy per unit surface area, rho g za^2 / 2 (J/m^2)."""
        return energy_density(self.amplitude, rho, self.g)

    def energy_flux(self, rho: float = RHO_SEA) -> float:
        """Mean energy flux per unit crest length, E c_g (W/m)."""
        return self.energy_density(rho) * self.group_velocity


def energy_density(amplitude: ArrayLike, rho: float = RHO_SEA, g: float = G) -> np.ndarray:
    """Energy per unit area rho g za^2 / 2 (J/m^2) of waves of amplitude za (m)."""
    a = np.asarray(amplitude, dtype=float)
    return 0.5 * rho * g * a * a


def superpose(waves: Iterable[RegularWave], x: ArrayLike, t: ArrayLike) -> np.ndarray:
    """Elevation (m) of the sum of regular trains (all travelling towards +x)."""
    total = np.zeros(np.broadcast_shapes(np.shape(x), np.shape(t)))
    for wave in waves:
        total = total + wave.elevation(x, t)
    return total


def standing_wave(x: ArrayLike, t: ArrayLike, amplitude: float, k: float,
                  omega: float) -> np.ndarray:
    """Standing wave zeta = 2 za cos(k x) sin(w t) (m), the sum of za sin(kx + wt) and
    -za sin(kx - wt) (book 3.8); nodes at cos kx = 0, L/2 apart."""
    x = np.asarray(x, dtype=float)
    t = np.asarray(t, dtype=float)
    return 2.0 * amplitude * np.cos(k * x) * np.sin(omega * t)


def add_harmonics(a1: float, a2: float, delta: float) -> tuple[float, float]:
    """a1 cos(wt) + a2 cos(wt + delta) = a cos(wt + eps): returns (a, eps) (book 2.10/2.11),
    eps the lead (rad) over the first component, by atan2."""
    c = a1 + a2 * math.cos(delta)
    s = a2 * math.sin(delta)
    return math.hypot(c, s), math.atan2(s, c)
