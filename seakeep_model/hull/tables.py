"""The optional tables of a hull file, validated: roll damping, fins, rudder, speeds, frequencies.

All SI; angles in rad except fields whose name ends in `_deg`. Positions are body axes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class BilgeKeels:
    """A pair of bilge keels (port keel mirrors the starboard one).

    span: depth of the keel plate normal to the hull, m; length: m;
    position: (3,) centre of the starboard keel's root, body axes, m.
    """

    span: float
    length: float
    position: np.ndarray


@dataclass(frozen=True)
class RollDamping:
    """Viscous roll damping data ([roll_damping]); at most one of the decay descriptions.

    extinction_a, extinction_b: decay-test extinction curve
        delta_phi = a phi_m + b phi_m^2 per single swing (phi in rad; a: -, b: 1/rad);
    fraction_of_critical: linear roll damping as a fraction of critical (-);
    bilge_keels: geometry for an empirical bilge-keel damping estimate, or None.
    """

    extinction_a: float | None = None
    extinction_b: float | None = None
    fraction_of_critical: float | None = None
    bilge_keels: BilgeKeels | None = None


@dataclass(frozen=True)
class LiftingSurface:
    """A fin pair or a rudder: lift L = 1/2 rho U^2 area lift_slope angle.

    area: one surface, m^2; lift_slope: dCL/dalpha, 1/rad; position: (3,) centre of
    pressure (starboard fin for a pair; the port fin mirrors it and moves antisymmetrically),
    m; max_angle: rad; max_angle_deg: the same in degrees.
    """

    area: float
    lift_slope: float
    position: np.ndarray
    max_angle: float

    @property
    def max_angle_deg(self) -> float:
        return float(np.rad2deg(self.max_angle))


@dataclass(frozen=True)
class Speeds:
    """Ship speeds for tables and sweeps ([speeds] values in m/s or knots), m/s, increasing."""

    values: np.ndarray


@dataclass(frozen=True)
class Frequencies:
    """Wave frequencies for tables and sweeps ([frequencies]), rad/s, > 0, increasing."""

    omega: np.ndarray
