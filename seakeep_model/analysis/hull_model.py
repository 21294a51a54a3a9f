"""From a hull to what the analysis needs: one StripModel, its HydroDatabase, the SymbolicModel.

The strip-theory RAO solver and the database (hence the state-space model) are built from the
SAME StripModel, so a comparison between them measures only the time-domain representation
(radiation fit, speed terms), not two different section tables.

Actuators, points: ModelOptions.from_hull (the hull's [fins], [rudder], [points]; the one
place that maps the hull file to model options). A hull file without fins or rudder gets
NOMINAL ones when `nominal=True` (say so wherever a result uses them):
    fins: a pair at the bilge, area L B / 200 each, CL_alpha 3.0 /rad (aspect ratio about 1),
          lever B/2, limit 25 deg;
    rudder: area (L T / 100)(1 + 25 (B/L)^2) (the classical DNV estimate), CL_alpha 2.5 /rad,
          centre of pressure (-L/2, 0, T/2), limit 35 deg.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass

from seakeep_model.symbolic import (
    FinOptions,
    ModelOptions,
    RudderOptions,
    SymbolicModel,
    build_model,
)


@dataclass(frozen=True)
class HullModel:
    """A hull's strip model, database and symbolic model; which actuators are nominal."""

    hull: object
    strip: object            # seakeep_model.strip.model.StripModel
    database: object         # seakeep_model.strip.database.HydroDatabase
    model: SymbolicModel
    nominal_fins: bool
    nominal_rudder: bool


def nominal_fins(hull) -> FinOptions:
    """Nominal roll-stabiliser fins of a hull without [fins] (see the module docstring)."""
    return FinOptions(area=hull.length * hull.beam / 200.0, lift_slope=3.0,
                      lever=hull.beam / 2.0, max_angle=math.radians(25.0))


def nominal_rudder(hull) -> RudderOptions:
    """Nominal rudder of a hull without [rudder] (see the module docstring)."""
    area = hull.length * hull.draft / 100.0 * (1.0 + 25.0 * (hull.beam / hull.length) ** 2)
    return RudderOptions(area=area, lift_slope=2.5, x=-hull.length / 2.0, z=hull.draft / 2.0,
                         max_angle=math.radians(35.0))


def model_options(hull, nominal: bool = True) -> tuple[ModelOptions, bool, bool]:
    """(ModelOptions.from_hull(hull) with nominal fins/rudder where the hull has none (if
    `nominal`), fins_are_nominal, rudder_is_nominal)."""
    opt = ModelOptions.from_hull(hull)
    nf = nominal and opt.fins is None
    nr = nominal and opt.rudder is None
    opt = dataclasses.replace(opt, fins=nominal_fins(hull) if nf else opt.fins,
                              rudder=nominal_rudder(hull) if nr else opt.rudder)
    return opt, nf, nr


def hull_model(hull, speed=None, omega=None, heading_deg=None, omega_e=None,
               method: str = "stf", nominal: bool = True) -> HullModel:
    """Strip model, database and SymbolicModel of `hull` (a Hull, built-in name or path).

    omega_e: the radiation table's encounter frequencies (default as in strip.build).
    speed, omega, heading_deg: grids of the excitation table (defaults of
    seakeep_model.strip.build.default_grids); the speeds must include every operating speed
    you will linearise at for the excitation to be tabulated there (it is interpolated
    linearly in speed otherwise).
    """
    from seakeep_model.hull import load_hull
    from seakeep_model.strip.build import (
        default_grids,
        encounter_range,
        hydro_database,
        strip_model_for,
    )
    from seakeep_model.strip.rao import _grid

    if isinstance(hull, str):
        hull = load_hull(hull)
    grids = default_grids(hull)
    omega = grids["omega"] if omega is None else _grid(omega, "omega", positive=True)
    heading = grids["heading_deg"] if heading_deg is None else _grid(heading_deg, "heading_deg")
    speed = grids["speed"] if speed is None else _grid(speed, "speed")
    omega_e = grids["omega_e"] if omega_e is None else _grid(omega_e, "omega_e", positive=True)
    lo, hi = encounter_range(omega, heading, speed, hull.g, getattr(hull, "depth", math.inf))
    lo = min(lo, float(omega.min()), float(omega_e.min()))
    hi = max(hi, float(omega.max()), float(omega_e.max()))
    strip = strip_model_for(hull, method, (0.98 * lo, 1.02 * hi))
    db = hydro_database(hull, omega_e=omega_e, omega=omega, heading_deg=heading, speed=speed,
                        model=strip)
    opt, nf, nr = model_options(hull, nominal)
    model = build_model(db, opt)
    return HullModel(hull=hull, strip=strip, database=db, model=model, nominal_fins=nf,
                     nominal_rudder=nr)


@functools.lru_cache(maxsize=4)
def cached_hull_model(hull: str, method: str = "stf") -> HullModel:
    """hull_model(hull) on the hull's default grids, built once per process for a built-in
    name or path (the radiation fit takes tens of seconds; the CLI and tests reuse it)."""
    return hull_model(hull, method=method)
