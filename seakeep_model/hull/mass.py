"""Mass properties: weights, radii of gyration, parallel-axis transfers, weight changes,
ballasting a model to a target gyradius, and empirical virtual roll gyradii.

Units: any consistent set (SI in the package; the tests use the book's ton, ft, s with
masses in ton s^2/ft). Positions are in one Cartesian frame; inertia tensors are
I = sum m (|r|^2 E - r r^T) (positive products-of-inertia convention: I_xy = -sum m x y).
Radii of gyration are k_i = sqrt(I_ii / m) about axes through the centre of gravity
(Bhattacharyya eqs. 4.14-4.16: k_xx^2 = sum w (y^2 + z^2) / W, etc.).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from seakeep_model.errors import SeakeepError


def point_inertia(mass: float, offset: np.ndarray) -> np.ndarray:
    """Inertia tensor (3, 3) of a point mass at `offset` from the reference point."""
    r = np.asarray(offset, dtype=float)
    return mass * (float(r @ r) * np.eye(3) - np.outer(r, r))


@dataclass(frozen=True)
class Weight:
    """One item: mass, position (3,) of its own CG, own inertia (3, 3) about that CG."""

    mass: float
    position: np.ndarray
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", np.asarray(self.position, dtype=float))
        object.__setattr__(self, "inertia", np.asarray(self.inertia, dtype=float))
        if self.mass < 0.0 or self.position.shape != (3,) or self.inertia.shape != (3, 3):
            raise SeakeepError("Weight: mass >= 0, position (3,), inertia (3, 3) required")


@dataclass(frozen=True)
class MassProperties:
    """Total mass, centre of gravity (3,) and inertia (3, 3) about the centre of gravity."""

    mass: float
    cog: np.ndarray
    inertia: np.ndarray

    @classmethod
    def from_gyradius(cls, mass: float, cog: Iterable[float], gyradius: Iterable[float]
                      ) -> MassProperties:
        k = np.asarray(list(gyradius), dtype=float)
        return cls(mass, np.asarray(list(cog), dtype=float), np.diag(mass * k**2))

    @classmethod
    def from_weights(cls, weights: Iterable[Weight]) -> MassProperties:
        """Combine items (own inertias included) about their common centre of gravity."""
        items = list(weights)
        m = sum(w.mass for w in items)
        if m <= 0.0:
            raise SeakeepError("mass properties: the total mass must be > 0")
        cog = sum(w.mass * w.position for w in items) / m
        inertia = sum(w.inertia + point_inertia(w.mass, w.position - cog) for w in items)
        return cls(m, cog, inertia)

    @property
    def gyradius(self) -> np.ndarray:
        """(3,) kxx, kyy, kzz about the centre of gravity."""
        return np.sqrt(np.diag(self.inertia) / self.mass)

    def inertia_about(self, point: Iterable[float]) -> np.ndarray:
        """Inertia tensor about parallel axes through `point` (parallel-axis theorem)."""
        return self.inertia + point_inertia(self.mass, np.asarray(list(point), float) - self.cog)

    def as_weight(self) -> Weight:
        return Weight(self.mass, self.cog, self.inertia)

    def add(self, weight: Weight) -> MassProperties:
        """The properties after adding an item."""
        return MassProperties.from_weights([self.as_weight(), weight])

    def remove(self, weight: Weight) -> MassProperties:
        """The properties after removing an item (its own inertia is removed too)."""
        m = self.mass - weight.mass
        if m <= 0.0:
            raise SeakeepError(f"cannot remove {weight.mass:g} from a total of {self.mass:g}")
        cog = (self.mass * self.cog - weight.mass * weight.position) / m
        about_old = self.inertia - weight.inertia - point_inertia(weight.mass,
                                                                 weight.position - self.cog)
        inertia = about_old - point_inertia(m, cog - self.cog)  # transfer to the new CG
        return MassProperties(m, cog, inertia)

    def shift(self, weight: Weight, to: Iterable[float]) -> MassProperties:
        """The properties after moving an item (same own inertia) to a new position."""
        moved = Weight(weight.mass, np.asarray(list(to), float), weight.inertia)
        return self.remove(weight).add(moved)


def ballast_offset_for_gyradius(mass: float, gyradius: float, target: float,
                                ballast_each: float, offset: float) -> float:
    """Distance from the CG at which to put a symmetric pair of ballast weights so the
    radius of gyration becomes `target` (Bhattacharyya Example 4.10).

    mass: total mass with the ballast; gyradius: present radius of gyration with the two
    weights (each `ballast_each`) at `offset` either side of the CG on the axis normal to
    the rotation axis. Returns the new offset: 2 w r^2 = m k_t^2 - (m k^2 - 2 w d^2).
    """
    rest = mass * gyradius**2 - 2.0 * ballast_each * offset**2
    need = mass * target**2 - rest
    if need < 0.0:
        raise SeakeepError(
            f"target gyradius {target:g} is below {np.sqrt(rest / mass):g}, what the rest of "
            f"the model has without the ballast pair")
    return float(np.sqrt(need / (2.0 * ballast_each)))


def virtual_roll_gyradius(kxx: float, added_fraction: float = 0.20) -> float:
    """Virtual (dry + added) roll gyradius k'_xx = kxx sqrt(1 + added fraction).

    The book's rule (Bhattacharyya eq. 4.19s): added roll inertia about 20 % of I_xx.
    """
    return float(kxx * np.sqrt(1.0 + added_fraction))


KATO_FACTORS: dict[str, float] = {  # f of Kato's formula (Bhattacharyya Section 4.5)
    "passenger": 0.125, "cargo": 0.125, "passenger-cargo": 0.125, "tanker": 0.133,
    "bonito": 0.200,
}


def kato_virtual_roll_gyradius(beam: float, draft: float, block: float,
                               deck_coefficient: float, effective_depth: float,
                               f: float | str = 0.125) -> float:
    """Kato's empirical virtual roll gyradius of merchant ships and fishing vessels, m:

        (k'_xx / B)^2 = f [Cb Cu + 1.10 Cu (1 - Cb)(H0/d - 2.20) + (H0/B)^2]

    Cu: upper-deck area / (L B); H0 = D + A/L the effective depth with superstructures
    (A: their projected lateral area); d: mean draft. f: 0.125 passenger and cargo, 0.133
    tankers, 0.200 bonito fishers (or one of KATO_FACTORS' names). The coefficient 1.10 and
    the bracket are the reference notes' reading and recollection of Kato's formula (the scan
    is partly illegible): treat the result as an estimate (flagged "verify" in the notes).
    """
    if isinstance(f, str):
        if f not in KATO_FACTORS:
            raise SeakeepError(f"Kato factor: unknown ship type {f!r}; "
                               f"known: {', '.join(KATO_FACTORS)}")
        f = KATO_FACTORS[f]
    bracket = (block * deck_coefficient
               + 1.10 * deck_coefficient * (1.0 - block) * (effective_depth / draft - 2.20)
               + (effective_depth / beam) ** 2)
    if bracket <= 0.0:
        raise SeakeepError("Kato virtual roll gyradius: the formula's bracket is not positive "
                           "for these coefficients")
    return float(beam * np.sqrt(f * bracket))
