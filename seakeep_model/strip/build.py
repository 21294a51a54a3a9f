"""From a hull to strip-theory results: `strip_model_for`, `hydro_database`, `rao_table`.

Sectional 2-D coefficients are computed ONCE (seakeep_model.sections) on a frequency grid
that covers every encounter frequency needed, then interpolated in we.

Default grids (when neither the call nor the hull file gives them), L = ship length:
    omega (wave):  the hull's [frequencies], else 46 values sqrt(g/L) * [0.6 .. 6.0]
    heading_deg:   0, 15, ..., 360 (25 values; 360 repeats 0 so tables interpolate all round)
    speed:         the hull's [speeds], else Fn = 0, 0.1, 0.2, 0.3
    omega_e (radiation table): 80 values sqrt(g/L) * [0.1 .. 10] (geometric), extended at
                   the same ratio to cover the encounter frequencies of the excitation table
                   (head seas at speed reach ~20 sqrt(g/L) on the default grids), so that the
                   time-domain radiation fits see data wherever the excitation acts.
"""

from __future__ import annotations

import math

import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.strip.database import HydroDatabase
from seakeep_model.strip.excitation import wave_number
from seakeep_model.strip.model import StripModel, strip_model
from seakeep_model.strip.radiation import check_transom
from seakeep_model.strip.rao import _grid, solve_rao
from seakeep_model.strip.ship import ship_from_hull

METHODS = {"stf": ("stf", "nsm"), "nsm": ("stf", "nsm"), "osm": ("osm", "osm")}


def _load(hull):
    if isinstance(hull, str):
        from seakeep_model.hull import load_hull

        return load_hull(hull)
    return hull


def default_grids(hull) -> dict[str, np.ndarray]:
    """The default omega, heading_deg, speed and omega_e grids of `hull` (see module doc)."""
    hull = _load(hull)
    scale = math.sqrt(hull.g / hull.length)
    freqs = getattr(hull, "frequencies", None)
    speeds = getattr(hull, "speeds", None)
    grids = {
        "omega": np.asarray(freqs.omega, float) if freqs is not None
        else scale * np.linspace(0.6, 6.0, 46),
        "heading_deg": np.arange(0.0, 361.0, 15.0),
        "speed": np.asarray(speeds.values, float) if speeds is not None
        else np.array([0.0, 0.1, 0.2, 0.3]) * math.sqrt(hull.g * hull.length),
    }
    grids["omega_e"] = _cover_encounter(scale * np.geomspace(0.1, 10.0, 80), grids, hull)
    return grids


def _cover_encounter(omega_e: np.ndarray, grids: dict[str, np.ndarray], hull) -> np.ndarray:
    """omega_e extended geometrically (same ratio) up to 1.02 x the largest encounter
    frequency of the excitation grids omega, heading_deg, speed (rad/s)."""
    _, hi = encounter_range(grids["omega"], grids["heading_deg"], grids["speed"], hull.g,
                            getattr(hull, "depth", math.inf))
    ratio = omega_e[-1] / omega_e[-2]
    n_more = int(math.ceil(math.log(1.02 * hi / omega_e[-1]) / math.log(ratio))) \
        if 1.02 * hi > omega_e[-1] else 0
    return np.concatenate([omega_e, omega_e[-1] * ratio ** np.arange(1, n_more + 1)])


def encounter_range(omega: np.ndarray, heading_deg: np.ndarray, speed: np.ndarray, g: float,
                    depth: float = math.inf) -> tuple[float, float]:
    """(min, max) of |we| > 0 over the table (rad/s)."""
    k = wave_number(omega, g, depth)
    we = np.abs(omega[None, None, :] - speed[:, None, None] * k[None, None, :]
                * np.cos(np.deg2rad(heading_deg))[None, :, None])
    pos = we[we > 1e-6]
    return float(pos.min()) if pos.size else float(omega.min()), float(we.max())


def strip_model_for(hull, method: str = "stf", omega_range: tuple[float, float] | None = None,
                    n_sections_grid: int = 100, sections_method: str = "auto",
                    roll_damping="hull", transom: bool = False) -> StripModel:
    """A StripModel for `hull` (a Hull, a built-in name or a path): sections computed once
    on `n_sections_grid` frequencies (geometric) over `omega_range` (rad/s); `transom`:
    STF's transom end terms at the aft station (method "stf"/"nsm" only)."""
    hull = _load(hull)
    if method not in METHODS:
        raise SeakeepError(f"strip method '{method}': expected one of {tuple(METHODS)}")
    check_transom(transom, *METHODS[method])
    if omega_range is None:
        g = default_grids(hull)
        omega_range = (float(g["omega_e"][0]), float(g["omega_e"][-1]))
    lo, hi = omega_range
    if not (0 < lo < hi and math.isfinite(hi)):
        raise SeakeepError(f"section frequency range ({lo}, {hi}) rad/s must be 0 < lo < hi")
    grid = np.geomspace(lo, hi, n_sections_grid)
    ship = ship_from_hull(hull, grid, method=sections_method)
    vertical, lateral = METHODS[method]
    return strip_model(ship, vertical=vertical, lateral=lateral, roll_damping=roll_damping,
                       transom=transom)


def _table_model(hull, omega, heading, speed, omega_e, method, sections_method, roll_damping,
                 transom=False):
    lo, hi = encounter_range(omega, heading, speed, hull.g, getattr(hull, "depth", math.inf))
    lo = min(lo, float(omega.min()), float(omega_e.min()) if omega_e is not None else lo)
    hi = max(hi, float(omega.max()), float(omega_e.max()) if omega_e is not None else hi)
    return strip_model_for(hull, method, (0.98 * lo, 1.02 * hi), sections_method=sections_method,
                           roll_damping=roll_damping, transom=transom)


def rao_table(hull, omega=None, heading_deg=None, speed=None, method: str = "stf",
              sections_method: str = "auto", roll_damping="hull",
              wave_amplitude: float | None = None, transom: bool = False):
    """RAO Dataset (see rao.solve_rao) of `hull` on the given or default grids
    (`transom`: STF transom end terms, see strip_model_for)."""
    hull = _load(hull)
    d = default_grids(hull)
    omega = d["omega"] if omega is None else _grid(omega, "omega", positive=True)
    heading = d["heading_deg"] if heading_deg is None else _grid(heading_deg, "heading_deg")
    speed = d["speed"] if speed is None else _grid(speed, "speed")
    model = _table_model(hull, omega, heading, speed, None, method, sections_method,
                         roll_damping, transom)
    return solve_rao(model, omega, heading, speed, wave_amplitude=wave_amplitude)


def hydro_database(hull, omega_e=None, omega=None, heading_deg=None, speed=None,
                   method: str = "stf", sections_method: str = "auto",
                   roll_damping="hull", model: StripModel | None = None,
                   transom: bool = False) -> HydroDatabase:
    """The HydroDatabase of `hull` by strip theory (method "stf": STF heave-pitch and
    Tasai N.S.M. sway-yaw-roll; "osm": ordinary strip method for both).

    Radiation A0/A1/A2, B0/B1/B2 on omega_e (default: the default grid extended to cover
    every encounter frequency of the excitation table; speed terms, including the folded
    speed-restoring terms -C/we^2, as coefficients of U and U^2), their we -> inf limits,
    the excitation table (speed, heading, omega, dof), hydrostatic restoring and the
    rigid-body mass matrix about the origin, the viscous roll damping (linear, in
    viscous_damping[3, 3]) and its quadratic coefficient. `transom`: STF's transom end
    terms (with `model` given, the model's own choice is used; transom=True with a model
    built without them is a SeakeepError). With them the
    U-damping B1 keeps a non-zero we -> inf limit (U a_A(inf) at the transom).
    """
    hull = _load(hull)
    d = default_grids(hull)
    omega = d["omega"] if omega is None else _grid(omega, "omega", positive=True)
    heading = d["heading_deg"] if heading_deg is None else _grid(heading_deg, "heading_deg")
    speed = d["speed"] if speed is None else _grid(speed, "speed")
    if omega_e is None:
        omega_e = _cover_encounter(d["omega_e"],
                                   {"omega": omega, "heading_deg": heading, "speed": speed}, hull)
    else:
        omega_e = _grid(omega_e, "omega_e", positive=True)
    if model is None:
        model = _table_model(hull, omega, heading, speed, omega_e, method, sections_method,
                             roll_damping, transom)
    elif transom is not False and transom != model.transom:
        raise SeakeepError(f"hydro_database: transom={transom!r} but the given model has "
                           f"transom={model.transom}")
    rad = model.radiation(omega_e)
    exc, _ = model.excitation(omega, heading, speed)
    visc = np.zeros((6, 6))
    quad = 0.0
    if model.viscous is not None:
        visc[3, 3] = model.viscous.linear
        quad = model.viscous.quadratic
    return HydroDatabase(
        name=model.ship.name, rho=model.ship.rho, g=model.ship.g, ref=np.zeros(3),
        mass_matrix=model.mass_matrix(), restoring=model.ship.restoring,
        omega_e=omega_e, added_mass=rad.added_mass, damping=rad.damping,
        added_mass_inf=model.added_mass_inf(), omega=omega, heading_deg=heading,
        speed=speed, excitation=exc, viscous_damping=visc, quadratic_roll_damping=quad,
        source=(f"seakeep strip theory: heave-pitch {model.vertical}, sway-yaw-roll "
                f"{model.lateral}{', STF transom terms' if model.transom else ''}; "
                f"{model.ship.source}; surge added mass (Soding) "
                f"{model.surge_added_mass:.4g} kg; viscous roll: "
                f"{model.viscous.source if model.viscous else 'none'}"),
    )
