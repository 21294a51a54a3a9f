"""The Hull: geometry (sections), mass properties and the hull file's optional tables."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from seakeep_model.hull.hydrostatics import (
    Hydrostatics,
    SectionCurves,
    compute_hydrostatics,
    gz_curve,
    section_curves,
)
from seakeep_model.hull.mass import MassProperties
from seakeep_model.hull.section import Section
from seakeep_model.hull.tables import Frequencies, LiftingSurface, RollDamping, Speeds


@dataclass(eq=False)
class Hull:
    """A ship hull ready for hydrostatics and strip theory (SI, body axes of DESIGN.md).

    name, rho (kg/m^3), g (m/s^2), depth (water depth, m; math.inf = deep water);
    length, beam, draft: main particulars, m; moulded_depth: keel to (lowest) deck, m;
    kind: geometry kind of the hull file; sections: ordered aft -> forward;
    mass (kg), cog (3,) (m), inertia (3, 3) about the cog (kg m^2);
    roll_damping, fins, rudder, speeds, frequencies: optional tables or None;
    points: named points (3,) in body axes, m; source: where the hull came from.
    """

    name: str
    rho: float
    g: float
    depth: float
    length: float
    beam: float
    draft: float
    moulded_depth: float
    kind: str
    sections: tuple[Section, ...]
    mass: float
    cog: np.ndarray
    inertia: np.ndarray
    roll_damping: RollDamping | None = None
    fins: LiftingSurface | None = None
    rudder: LiftingSurface | None = None
    points: dict[str, np.ndarray] = field(default_factory=dict)
    speeds: Speeds | None = None
    frequencies: Frequencies | None = None
    source: str = ""

    @property
    def stations(self) -> np.ndarray:
        """(S,) x of the sections, m, increasing."""
        return np.array([s.x for s in self.sections])

    @property
    def gyradius(self) -> np.ndarray:
        """(3,) kxx, kyy, kzz about the cog, m."""
        return np.sqrt(np.diag(self.inertia) / self.mass)

    @property
    def freeboard(self) -> float:
        """Moulded depth minus draft, m."""
        return self.moulded_depth - self.draft

    @property
    def deep_water(self) -> bool:
        return math.isinf(self.depth)

    @property
    def mass_properties(self) -> MassProperties:
        """Mass, cog and inertia as a MassProperties (to add, remove or shift weights)."""
        return MassProperties(self.mass, self.cog.copy(), self.inertia.copy())

    def with_mass_properties(self, mp: MassProperties) -> Hull:
        """A copy of this hull with other mass properties (e.g. after a weight shift)."""
        return replace(self, mass=float(mp.mass), cog=np.asarray(mp.cog, dtype=float),
                       inertia=np.asarray(mp.inertia, dtype=float))

    @cached_property
    def hydrostatics(self) -> Hydrostatics:
        """Upright hydrostatics at the design waterline (see hull.hydrostatics)."""
        return compute_hydrostatics(self.sections, self.rho, self.g, self.mass, self.cog,
                                    self.length, self.beam, self.draft)

    def gz(self, heel_deg: np.ndarray | float, free_trim: bool = False) -> np.ndarray:
        """Righting lever GZ (m) at the heel angles (deg, + starboard down) at the design
        waterline's displacement volume; fixed trim unless `free_trim`
        (see hull.hydrostatics.gz_curve)."""
        return gz_curve(self.sections, self.hydrostatics.volume, self.cog, heel_deg,
                        free_trim=free_trim)

    def section_curves(self, immersion: np.ndarray) -> SectionCurves:
        """Beam, area and centroid of every section at local immersions h (m, + deeper;
        waterline at z = -h): tables for large-amplitude heave-pitch and bow emergence."""
        return section_curves(self.sections, immersion)

    def __repr__(self) -> str:
        return (f"Hull({self.name!r}, kind={self.kind!r}, L={self.length:.4g} m, "
                f"B={self.beam:.4g} m, T={self.draft:.4g} m, {len(self.sections)} sections)")
