"""Reading and validating the TOML hull file (DESIGN.md, "Hull file").

Tables and keys (SI; body axes x forward, y starboard, z down, origin midship on the
centreplane in the calm waterplane; angles in degrees only where a key ends in `_deg`):

[ship]        name (str, required), rho (1025.0), g (9.81), depth = the WATER depth, m
              (default inf = deep water; TOML inf or "inf")
[geometry]    kind = "wigley" | "box" | "lewis" | "offsets"; here depth = the MOULDED depth
              of the hull, keel to deck, m (sections are closed at the deck for GZ)
  wigley, box:  length, beam, draft; depth (default 1.6 draft, i.e. a freeboard of 0.6 T:
                an assumption when the real depth is unknown); n_stations (21, equally
                spaced from x = -L/2 to L/2); wall-sided above the waterline
  lewis:        as box plus block, midship, waterplane (coefficients on L, B, T) and
                lcb (x of the centre of buoyancy, m, default 0); the construction is in
                hull.shapes
  offsets:      either [[geometry.stations]] tables, each with x and either
                  points = [[y, z], ...] (half-breadth, depth; keel-to-deck or deck-to-keel)
                  or beam, draft, area (a Lewis-form section with that area, wall-sided up
                  to the deck at z = draft - depth),
                or csv = "file.csv" (relative to the hull file; header x,y,z; rows grouped by
                station in increasing x); optional length (default: station span), depth
                (moulded, for Lewis-form stations; default 1.6 draft)
[mass]        mass (kg; default the displacement rho V), cog = [x, y, z] (required),
              gyradius = [kxx, kyy, kzz] about the cog, or inertia = 3x3 about the cog
[roll_damping] extinction_a, extinction_b (1/rad) | fraction_of_critical;
              optional [roll_damping.bilge_keels] span, length, position = [x, y, z]
[fins], [rudder] area (m^2), lift_slope (1/rad), position = [x, y, z], max_angle_deg
[points]      name = [x, y, z] ...
[speeds]      values = [...] (m/s) or knots = [...]
[frequencies] omega = [...] (rad/s) or min, max, count (equally spaced)
"""

from __future__ import annotations

import csv
import math
import os
import sys
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from seakeep_model.errors import HullFileError
from seakeep_model.hull import shapes
from seakeep_model.hull.model import Hull
from seakeep_model.hull.section import Section
from seakeep_model.hull.tables import (
    BilgeKeels,
    Frequencies,
    LiftingSurface,
    RollDamping,
    Speeds,
)
from seakeep_model.hull.validate import Table, shown, suggest
from seakeep_model.units import KNOT

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

TABLES = ("ship", "geometry", "mass", "roll_damping", "fins", "rudder", "points", "speeds",
          "frequencies")
KINDS = ("wigley", "box", "lewis", "offsets")
DEFAULT_DEPTH_RATIO = 1.6  # moulded depth / draft when a parametric hull gives no depth
DEFAULT_STATIONS = 21
MAX_STATIONS = 2001      # strip theory needs tens of stations; more only costs time
MIN_DIMENSION = 1e-3     # m: no model basin tests a hull smaller than a millimetre
GYRADIUS_LIMIT = 10.0   # x the largest dimension: weights on board give k < ~L/2; this only
                        # catches values no ship can have (e.g. 1e308), not unusual ones
MASS_RATIO_RANGE = (0.5, 2.0)   # mass / displacement: beyond it the ship cannot float near
                                # the design waterline about which the hydrostatics are linear


def builtin_names() -> tuple[str, ...]:
    """Names of the hulls shipped in seakeep_model/hull/builtin/."""
    folder = resources.files("seakeep_model.hull") / "builtin"
    return tuple(sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml")))


def builtin_path(name: str) -> Path:
    """Path of a built-in hull file (HullFileError if there is none of that name)."""
    folder = resources.files("seakeep_model.hull") / "builtin"
    path = folder / f"{name}.toml"
    if not path.is_file():
        raise HullFileError(f'no built-in hull "{name}"{suggest(name, builtin_names())}; '
                            f"built-ins: {', '.join(builtin_names())}")
    return Path(str(path))


def load_hull(hull: str | os.PathLike) -> Hull:
    """A Hull from a built-in name (wigley, box, lewis, book_model) or a TOML file path."""
    text = os.fspath(hull)
    path = Path(text)
    if not path.is_file():
        looks_like_name = os.sep not in text and "/" not in text and not text.endswith(".toml")
        if looks_like_name and text in builtin_names():
            path = builtin_path(text)
        elif looks_like_name:
            raise HullFileError(
                f'"{text}" is neither a hull file nor a built-in hull'
                f"{suggest(text, builtin_names())}; built-ins: {', '.join(builtin_names())}")
        else:
            raise HullFileError(f"{text}: no such hull file")
    try:
        content = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise HullFileError(f"{path}: cannot read the hull file ({exc})") from None
    return loads_hull(content, source=str(path), base_dir=path.parent)


def loads_hull(text: str, source: str = "<hull>", base_dir: str | os.PathLike | None = None
               ) -> Hull:
    """A Hull from TOML text; `base_dir` resolves relative CSV paths."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise HullFileError(f"{source}: invalid TOML: {exc}") from None
    return parse_hull(data, source=source, base_dir=base_dir)


def parse_hull(data: dict[str, Any], source: str = "<hull>",
               base_dir: str | os.PathLike | None = None) -> Hull:
    """A Hull from the parsed TOML tables (validated; HullFileError on any mistake)."""
    top = Table(data, "", source)
    for key in data:
        if key not in TABLES:
            top.fail(f"[{shown(key)}]: unknown table{suggest(key, TABLES)}; "
                     f"known tables: {', '.join(TABLES)}")
    for key in ("ship", "geometry", "mass"):
        if key not in data:
            top.fail(f"[{key}]: missing (required table)")

    ship = Table(data["ship"], "ship", source)
    name = ship.string("name")
    # physical ranges: fresh water to brine, gravity from a small moon to ~10 g
    rho = ship.number("rho", 1025.0, positive=True, at_least=100.0, at_most=1e5)
    g = ship.number("g", 9.81, positive=True, at_least=0.1, at_most=100.0)
    depth = ship.number("depth", math.inf, positive=True, allow_inf=True)
    ship.finish()

    geo = Table(data["geometry"], "geometry", source)
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    kind, sections, length, beam, draft, moulded = _geometry(geo, base)
    geo.finish()

    tmp = Hull(name=name, rho=rho, g=g, depth=depth, length=length, beam=beam, draft=draft,
               moulded_depth=moulded, kind=kind, sections=sections, mass=1.0,
               cog=np.zeros(3), inertia=np.eye(3), source=source)
    try:
        with np.errstate(all="ignore"):
            volume = tmp.hydrostatics.volume
    except ValueError as exc:
        geo.fail(f"[geometry]: {exc}")
    if not math.isfinite(volume):
        geo.fail("[geometry]: the dimensions are too large to integrate (volume overflows)")
    mass_t = Table(data["mass"], "mass", source)
    mass, cog, inertia = _mass(mass_t, rho * volume, max(length, beam, moulded))
    mass_t.finish()

    hull = Hull(
        name=name, rho=rho, g=g, depth=depth, length=length, beam=beam, draft=draft,
        moulded_depth=moulded, kind=kind, sections=sections, mass=mass, cog=cog,
        inertia=inertia,
        roll_damping=_roll_damping(data, source),
        fins=_lifting(data, "fins", source),
        rudder=_lifting(data, "rudder", source),
        points=_points(data, source),
        speeds=_speeds(data, source),
        frequencies=_frequencies(data, source),
        source=source,
    )
    with np.errstate(all="ignore"):
        values = hull.hydrostatics.as_dict()
    bad = [k for k, v in values.items() if not math.isfinite(v)]
    if bad:
        mass_t.fail(f"[mass]/[geometry]: the values overflow the hydrostatics ({', '.join(bad)} "
                    f"not finite)")
    return hull


# -- geometry ---------------------------------------------------------------------------------
def _geometry(geo: Table, base: Path
              ) -> tuple[str, tuple[Section, ...], float, float, float, float]:
    kind = geo.string("kind")
    if kind not in KINDS:
        geo.fail(f'[geometry] kind: unknown kind "{kind}"{suggest(kind, KINDS)}; '
                 f"known kinds: {', '.join(KINDS)}")
    if kind == "offsets":
        return _offsets(geo, base)
    length = geo.number("length", positive=True, at_least=MIN_DIMENSION)
    beam = geo.number("beam", positive=True, at_least=MIN_DIMENSION)
    draft = geo.number("draft", positive=True, at_least=MIN_DIMENSION)
    moulded = geo.number("depth", DEFAULT_DEPTH_RATIO * draft, positive=True)
    if moulded < draft:
        geo.fail(f"[geometry] depth: the moulded depth ({moulded:g} m) is less than the draft "
                 f"({draft:g} m)")
    n = geo.integer("n_stations", DEFAULT_STATIONS, minimum=3, maximum=MAX_STATIONS)
    xs = np.linspace(-0.5 * length, 0.5 * length, n)
    if kind == "wigley":
        sections = tuple(shapes.wigley_section(x, length, beam, draft, moulded) for x in xs)
    elif kind == "box":
        sections = tuple(shapes.box_section(x, beam, draft, moulded) for x in xs)
    else:
        block = geo.number("block", positive=True, at_most=1.0)
        midship = geo.number("midship", positive=True, at_most=1.0)
        waterplane = geo.number("waterplane", positive=True)
        if waterplane >= 1.0:
            geo.fail("[geometry] waterplane: must be < 1 (use kind = \"box\" for a box)")
        if block >= midship:
            geo.fail(f"[geometry] block: must be less than midship ({midship:g}): the "
                     f"prismatic coefficient block/midship must be < 1")
        lcb = geo.number("lcb", 0.0)
        lo, hi = shapes.lewis_sigma_range(beam / (2.0 * draft))
        if not lo < midship < hi:
            geo.fail(f"[geometry] midship: {midship:g} is outside the Lewis-form range "
                     f"({lo:.3f}, {hi:.3f}) for B/T = {beam / draft:.3g}")
        try:
            sections = shapes.parametric_lewis_sections(length, beam, draft, moulded, block,
                                                        midship, waterplane, n, lcb=lcb)
        except ValueError as exc:   # the messages name the coefficient (block or lcb)
            msg = str(exc)
            geo.fail(f"[geometry] {msg}" if msg.startswith(("block", "lcb")) else
                     f"[geometry] lcb: {msg}")
    return kind, sections, length, beam, draft, moulded


def _offsets(geo: Table, base: Path
             ) -> tuple[str, tuple[Section, ...], float, float, float, float]:
    has_st, has_csv = geo.has("stations"), geo.has("csv")
    if has_st == has_csv:
        geo.fail("[geometry]: kind = \"offsets\" needs exactly one of stations "
                 "([[geometry.stations]]) or csv")
    moulded_key = geo.number("depth", None, positive=True)
    if has_csv:
        rows = _read_csv(geo, base / geo.string("csv"))
    else:
        rows = _inline_stations(geo, moulded_key)
    xs = np.array([r[0] for r in rows])
    if xs.size < 2:
        geo.fail("[geometry] stations: at least 2 stations are needed")
    bad = np.flatnonzero(np.diff(xs) <= 0.0)
    if bad.size:
        i = int(bad[0])
        geo.fail(f"[geometry] stations: x must increase strictly aft to forward; station "
                 f"{i + 2} (x = {xs[i + 1]:g}) does not follow station {i + 1} (x = {xs[i]:g})")
    sections = tuple(r[1] for r in rows)
    if not any(s.area > 0.0 for s in sections):
        geo.fail("[geometry] stations: no section is immersed below z = 0")
    length = geo.number("length", float(xs[-1] - xs[0]), positive=True)
    beam = max(s.beam for s in sections)
    draft = max(s.draft for s in sections)
    deck = min(float(s.z[-1]) for s in sections if s.area > 0.0)
    return "offsets", sections, length, beam, draft, draft - deck


def _inline_stations(geo: Table, moulded_key: float | None) -> list[tuple[float, Section]]:
    stations = geo.raw("stations")
    if not isinstance(stations, list) or not stations:
        geo.fail("[geometry] stations: expected an array of tables ([[geometry.stations]])")
    rows = []
    drafts = []
    for i, st in enumerate(stations):
        t = Table(st, f"geometry.stations #{i + 1}", geo.source)
        x = t.number("x")
        if t.has("points"):
            pts = t.raw("points")
            if not isinstance(pts, list) or len(pts) < 2:
                t.fail(f"[{t.name}] points: expected at least 2 [y, z] pairs")
            arr = np.array([t.as_numbers("points", p, length=2) for p in pts])
            rows.append((x, _points_section(t, x, arr[:, 0], arr[:, 1])))
        else:
            beam = t.number("beam", nonnegative=True)
            draft = t.number("draft", positive=True)
            area = t.number("area", nonnegative=True)
            drafts.append(draft)
            rows.append((x, (beam, draft, area, t)))
        t.finish()
    moulded = moulded_key if moulded_key is not None else (
        DEFAULT_DEPTH_RATIO * max(drafts) if drafts else 0.0)
    out = []
    for x, item in rows:
        if isinstance(item, Section):
            out.append((x, item))
            continue
        beam, draft, area, t = item
        if moulded < draft:
            t.fail(f"[{t.name}] draft: {draft:g} m exceeds the moulded depth {moulded:g} m")
        if (beam == 0.0) != (area == 0.0):
            t.fail(f"[{t.name}] area: a section with beam {beam:g} and area {area:g} "
                   f"cannot exist (both must be zero, or both positive)")
        if beam == 0.0:  # a zero-width (dry) end section
            out.append((x, Section(x, np.zeros(2), np.array([draft, draft - moulded]))))
            continue
        try:
            out.append((x, shapes.lewis_section(x, beam, draft, area / (beam * draft),
                                                moulded)))
        except ValueError as exc:
            t.fail(f"[{t.name}] area: {exc}")
    return out


def _points_section(t: Table, x: float, y: np.ndarray, z: np.ndarray) -> Section:
    if np.any(y < 0.0):
        t.fail(f"[{t.name}] points: half-breadths y must be >= 0")
    if z.size > 1 and np.all(np.diff(z) > 0.0):  # given deck first: reverse to keel first
        y, z = y[::-1], z[::-1]
    if np.any(np.diff(z) >= 0.0):
        t.fail(f"[{t.name}] points: z must be strictly monotonic (keel to deck or deck to "
               f"keel; z is down positive, 0 at the waterline)")
    return Section(x, y, z)


def _read_csv(geo: Table, path: Path) -> list[tuple[float, Section]]:
    if not path.is_file():
        geo.fail(f"[geometry] csv: file not found: {path}")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        geo.fail(f"[geometry] csv: cannot read {path} ({exc})")
    lines = [(n, ln) for n, ln in enumerate(text.splitlines(), start=1)
             if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines or [h.strip().lower() for h in next(csv.reader([lines[0][1]]))] != [
            "x", "y", "z"]:
        geo.fail(f"[geometry] csv: {path.name}: the first line must be the header x,y,z")
    groups: list[tuple[float, list[tuple[float, float]]]] = []
    for lineno, line in lines[1:]:
        row = next(csv.reader([line]))
        try:
            x, y, z = (float(v) for v in row)
        except ValueError:
            geo.fail(f"[geometry] csv: {path.name} line {lineno}: expected three numbers "
                     f"x,y,z, got {line.strip()!r}")
        if not all(math.isfinite(v) for v in (x, y, z)):
            geo.fail(f"[geometry] csv: {path.name} line {lineno}: non-finite value")
        if groups and groups[-1][0] == x:
            groups[-1][1].append((y, z))
        else:
            if any(g[0] == x for g in groups):
                geo.fail(f"[geometry] csv: {path.name} line {lineno}: station x = {x:g} "
                         f"appears again after other stations (group rows by station)")
            groups.append((x, [(y, z)]))
    out = []
    for x, pts in groups:
        arr = np.array(pts)
        if arr.shape[0] < 2:
            geo.fail(f"[geometry] csv: station x = {x:g} has fewer than 2 points")
        t = Table({}, f"geometry csv station x = {x:g}", geo.source)
        out.append((x, _points_section(t, x, arr[:, 0], arr[:, 1])))
    return out


# -- mass -------------------------------------------------------------------------------------
def _mass(t: Table, displacement: float, size: float) -> tuple[float, np.ndarray, np.ndarray]:
    """[mass]: mass (kg, default the displacement), cog, gyradius or inertia; `size` is the
    hull's largest dimension (m), which bounds the radii of gyration."""
    mass = t.number("mass", displacement, positive=True)
    lo, hi = MASS_RATIO_RANGE
    if not (lo * displacement <= mass <= hi * displacement):
        t.fail(f"[mass] mass: {mass:g} kg is {mass / displacement:.3g} x the displacement "
               f"{displacement:.6g} kg; the hull file describes the ship at its design waterline, "
               f"so the mass must be within {lo:g}..{hi:g} x the displacement (omit it to use "
               "the displacement)")
    cog = t.numbers("cog", length=3)
    has_k, has_i = t.has("gyradius"), t.has("inertia")
    if has_k == has_i:
        t.fail("[mass]: give exactly one of gyradius = [kxx, kyy, kzz] or inertia (3x3)")
    if has_k:
        k = t.numbers("gyradius", length=3)
        if np.any(k <= 0.0):
            t.fail(f"[mass] gyradius: radii of gyration must be > 0, got {k.tolist()}")
        if np.any(k > GYRADIUS_LIMIT * size):
            t.fail(f"[mass] gyradius: radii of gyration must be <= {GYRADIUS_LIMIT:g} x the "
                   f"hull's largest dimension {size:g} m, got {k.tolist()}")
        inertia = np.diag(mass * k**2)
    else:
        inertia = t.matrix("inertia", 3, 3)
        if not np.allclose(inertia, inertia.T, rtol=1e-9, atol=1e-12 * np.abs(inertia).max()):
            t.fail("[mass] inertia: the matrix must be symmetric")
        if np.any(np.linalg.eigvalsh(inertia) <= 0.0):
            t.fail("[mass] inertia: the matrix must be positive definite")
        if np.sqrt(np.linalg.eigvalsh(inertia).max() / mass) > GYRADIUS_LIMIT * size:
            t.fail(f"[mass] inertia: its radii of gyration exceed {GYRADIUS_LIMIT:g} x the "
                   f"hull's largest dimension {size:g} m")
    return mass, cog, inertia


# -- optional tables --------------------------------------------------------------------------
def _roll_damping(data: dict, source: str) -> RollDamping | None:
    if "roll_damping" not in data:
        return None
    t = Table(data["roll_damping"], "roll_damping", source)
    a = t.number("extinction_a", None, nonnegative=True)
    b = t.number("extinction_b", None, nonnegative=True)
    zeta = t.number("fraction_of_critical", None, nonnegative=True)
    if zeta is not None and zeta >= 1.0:
        t.fail(f"[roll_damping] fraction_of_critical: must be < 1 (critical damping), got {zeta:g}")
    bk_t = t.subtable("bilge_keels")
    t.finish()
    if (a is not None or b is not None) and zeta is not None:
        t.fail("[roll_damping]: give the extinction coefficients or fraction_of_critical, "
               "not both")
    if b is not None and a is None:
        t.fail("[roll_damping] extinction_a: missing (extinction_b needs extinction_a)")
    keels = None
    if bk_t is not None:
        keels = BilgeKeels(span=bk_t.number("span", positive=True),
                           length=bk_t.number("length", positive=True),
                           position=bk_t.numbers("position", length=3))
        bk_t.finish()
    if a is None and zeta is None and keels is None:
        t.fail("[roll_damping]: empty; give extinction_a (and extinction_b), "
               "fraction_of_critical or [roll_damping.bilge_keels]")
    return RollDamping(extinction_a=a, extinction_b=b if a is not None else None,
                       fraction_of_critical=zeta, bilge_keels=keels)


def _lifting(data: dict, key: str, source: str) -> LiftingSurface | None:
    if key not in data:
        return None
    t = Table(data[key], key, source)
    surf = LiftingSurface(
        area=t.number("area", positive=True),
        lift_slope=t.number("lift_slope", positive=True),
        position=t.numbers("position", length=3),
        max_angle=math.radians(t.number("max_angle_deg", positive=True, at_most=90.0)),
    )
    t.finish()
    return surf


def _points(data: dict, source: str) -> dict[str, np.ndarray]:
    if "points" not in data:
        return {}
    t = Table(data["points"], "points", source)
    out = {str(name): t.numbers(name, length=3) for name in list(t.data)}
    t.finish()
    return out


def _increasing(t: Table, key: str, values: np.ndarray) -> np.ndarray:
    if np.any(np.diff(values) <= 0.0):
        t.fail(f"[{t.name}] {key}: values must increase strictly")
    return values


def _speeds(data: dict, source: str) -> Speeds | None:
    if "speeds" not in data:
        return None
    t = Table(data["speeds"], "speeds", source)
    has_v, has_k = t.has("values"), t.has("knots")
    if has_v == has_k:
        t.fail("[speeds]: give exactly one of values (m/s) or knots")
    key = "values" if has_v else "knots"
    v = _increasing(t, key, t.numbers(key))
    t.finish()
    return Speeds(values=v if has_v else v * KNOT)


def _frequencies(data: dict, source: str) -> Frequencies | None:
    if "frequencies" not in data:
        return None
    t = Table(data["frequencies"], "frequencies", source)
    if t.has("omega"):
        w = _increasing(t, "omega", t.numbers("omega"))
        if np.any(w <= 0.0):
            t.fail("[frequencies] omega: frequencies must be > 0")
        if any(t.has(k) for k in ("min", "max", "count")):
            t.fail("[frequencies]: give omega or min/max/count, not both")
    else:
        lo = t.number("min", positive=True)
        hi = t.number("max", positive=True)
        n = t.integer("count", minimum=2)
        if hi <= lo:
            t.fail(f"[frequencies] max: must exceed min ({lo:g}), got {hi:g}")
        w = np.linspace(lo, hi, n)
    t.finish()
    return Frequencies(omega=w)
