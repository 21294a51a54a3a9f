"""seakeep_model.hull: the hull file, sections, hydrostatics, GZ and mass properties.

    from seakeep_model.hull import load_hull, Hull, Section
    hull = load_hull("wigley")      # a built-in name (wigley, box, lewis, book_model) or a path
    hull.hydrostatics.gm_t, hull.gz([10, 20, 30]), hull.sections[0].area

Modules: hullfile (TOML reading/validation), shapes (Wigley, box, Lewis forms, parametric
Lewis hull), section (Section), hydrostatics (Hydrostatics, GZ), mass (weights, radii of
gyration, ballasting, virtual roll gyradius), periods (fallback natural periods), tables
(the optional hull-file tables), model (Hull).
"""

from seakeep_model.errors import HullFileError
from seakeep_model.hull.hullfile import builtin_names, load_hull, loads_hull, parse_hull
from seakeep_model.hull.hydrostatics import Hydrostatics, SectionCurves
from seakeep_model.hull.mass import MassProperties, Weight
from seakeep_model.hull.model import Hull
from seakeep_model.hull.section import Section
from seakeep_model.hull.tables import (
    BilgeKeels,
    Frequencies,
    LiftingSurface,
    RollDamping,
    Speeds,
)

__all__ = [
    "BilgeKeels",
    "Frequencies",
    "Hull",
    "HullFileError",
    "Hydrostatics",
    "LiftingSurface",
    "MassProperties",
    "RollDamping",
    "Section",
    "SectionCurves",
    "Speeds",
    "Weight",
    "builtin_names",
    "load_hull",
    "loads_hull",
    "parse_hull",
]
