"""Seakeeping criteria as data: TOML files, validated on load with errors naming the key.

A criteria file (see data/nordforsk_1987_merchant.toml for a complete, commented one):

    [set]
    name = "..."                      # required
    source = "..."                    # required: where the limits come from
    [[criterion]]
    name = "roll"                     # required, unique
    quantity = "roll"                 # see QUANTITIES
    statistic = "rms"                 # see STATISTICS (which ones a quantity accepts)
    limit = 6.0                       # in `unit`, > 0; or instead:
    limit_by_length = [[100.0, 0.275], [330.0, 0.05]]   # [ship length m, limit] pairs,
                                      # linear in between, constant outside
    unit = "deg"                      # see UNITS (which ones a quantity accepts)
    point = "bridge"                  # where a local quantity is taken (see below)
    # optional: include_gravity (lateral acceleration, default true), draft (slamming, m),
    # freeboard (deck wetness, m), threshold_velocity (slamming, m/s), note

Quantities and what is evaluated (linear, Gaussian, narrow-band responses; body axes):
    roll, pitch, heave         rigid-body motion at the origin (rad, rad, m)
    vertical_acceleration      kinematic vertical acceleration at `point` (m/s^2)
    lateral_acceleration       lateral specific force at `point`: a_y - g phi with
                               include_gravity (the gravity component a person or an
                               accelerometer on deck feels when the ship rolls), else a_y
    slamming                   Ochi: relative motion at `point` beyond the local draft AND
                               relative velocity beyond threshold_velocity (0.093 sqrt(gL))
    deck_wetness               relative motion at `point` beyond the freeboard there
    msi                        motion-sickness incidence (O'Hanlon & McCauley 1974 in Lloyd's
                               form, 2 h exposure) from the vertical motion at `point`
Statistics: rms = sqrt(m0), significant_amplitude = 2 sqrt(m0), significant_double_amplitude
= 4 sqrt(m0) (motions and accelerations); probability (per cycle of the relative motion) or
per_hour (events per hour) for slamming and deck wetness; percent for msi.
Points: a name from the hull's [points], a built-in location ("fp": forward-most station,
"ap": aft-most station, "midship": x = 0, all on the centreline at the waterline; "cog"),
an explicit [x, y, z] (body axes, m), or a table {from_fp = 0.1, y = 0.0, z = 0.0}: x at
that fraction of the ship length aft of the forward-most station.
"""

from __future__ import annotations

import difflib
import math
import os
import sys
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from seakeep_model.errors import SeakeepError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


class CriteriaFileError(SeakeepError):
    """A criteria file that cannot be read or fails validation (names the key and why)."""


QUANTITIES = ("roll", "pitch", "heave", "vertical_acceleration", "lateral_acceleration",
              "slamming", "deck_wetness", "msi")
AMPLITUDE_STATISTICS = ("rms", "significant_amplitude", "significant_double_amplitude")
EVENT_STATISTICS = ("probability", "per_hour")
STATISTICS = AMPLITUDE_STATISTICS + EVENT_STATISTICS + ("percent",)
#: statistic -> factor on sqrt(m0)
AMPLITUDE_FACTOR = {"rms": 1.0, "significant_amplitude": 2.0,
                    "significant_double_amplitude": 4.0}

_ANGLE_UNITS = {"deg": math.pi / 180.0, "rad": 1.0}
_LENGTH_UNITS = {"m": 1.0}
_ACCEL_UNITS = {"g": None, "m/s2": 1.0}  # g: multiplied by the hull's g at resolution
_EVENT_UNITS = {"1": 1.0, "1/h": 1.0}
_PERCENT_UNITS = {"%": 1.0, "percent": 1.0}
#: quantity -> (statistics accepted, units accepted, needs a point)
RULES: dict[str, tuple[tuple[str, ...], dict[str, float | None], bool]] = {
    "roll": (AMPLITUDE_STATISTICS, _ANGLE_UNITS, False),
    "pitch": (AMPLITUDE_STATISTICS, _ANGLE_UNITS, False),
    "heave": (AMPLITUDE_STATISTICS, _LENGTH_UNITS, False),
    "vertical_acceleration": (AMPLITUDE_STATISTICS, _ACCEL_UNITS, True),
    "lateral_acceleration": (AMPLITUDE_STATISTICS, _ACCEL_UNITS, True),
    "slamming": (EVENT_STATISTICS, _EVENT_UNITS, True),
    "deck_wetness": (EVENT_STATISTICS, _EVENT_UNITS, True),
    "msi": (("percent",), _PERCENT_UNITS, True),
}
CRITERION_KEYS = ("name", "quantity", "statistic", "limit", "limit_by_length", "unit", "point",
                  "include_gravity", "draft", "freeboard", "threshold_velocity", "note")
SET_KEYS = ("name", "source", "note")
BUILTIN_POINTS = ("fp", "ap", "midship", "cog")


@dataclass(frozen=True)
class Criterion:
    """One limit as written in the file (units as written; see `resolve` for SI).

    limit: the limit in `unit`, or None when `limit_by_length` ((n, 2) [L m, limit]) is given;
    point: a point name, (3,) body-axes coordinates (m), or {"from_fp": f, "y": m, "z": m};
    draft, freeboard (m), threshold_velocity (m/s): None = taken from the hull / Ochi.
    """

    name: str
    quantity: str
    statistic: str
    unit: str
    limit: float | None = None
    limit_by_length: tuple[tuple[float, float], ...] | None = None
    point: Any = None
    include_gravity: bool = True
    draft: float | None = None
    freeboard: float | None = None
    threshold_velocity: float | None = None
    note: str = ""

    def limit_for_length(self, length: float) -> float:
        """The limit (in `unit`) for a ship of `length` m (linear in the length table)."""
        if self.limit is not None:
            return self.limit
        table = np.array(self.limit_by_length, dtype=float)
        return float(np.interp(length, table[:, 0], table[:, 1]))

    def with_limit(self, limit: float) -> Criterion:
        """A copy with a fixed limit (in `unit`)."""
        from dataclasses import replace

        return replace(self, limit=float(limit), limit_by_length=None)


@dataclass(frozen=True)
class CriteriaSet:
    """A named, sourced list of criteria (names unique)."""

    name: str
    source: str
    criteria: tuple[Criterion, ...]
    note: str = ""
    path: str = ""

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.criteria)

    def replace_limit(self, name: str, limit: float) -> CriteriaSet:
        """A copy with criterion `name` given a fixed limit (in its unit)."""
        from dataclasses import replace

        if name not in self.names:
            raise SeakeepError(f"no criterion named {name!r}; have {', '.join(self.names)}")
        crit = tuple(c.with_limit(limit) if c.name == name else c for c in self.criteria)
        return replace(self, criteria=crit)

    def subset(self, names) -> CriteriaSet:
        """A copy with only the criteria named (in the given order)."""
        from dataclasses import replace

        by = {c.name: c for c in self.criteria}
        missing = [n for n in names if n not in by]
        if missing:
            raise SeakeepError(f"no criterion named {missing[0]!r}; have {', '.join(by)}")
        return replace(self, criteria=tuple(by[n] for n in names))


@dataclass(frozen=True)
class ResolvedCriterion:
    """A criterion made concrete for one hull, all SI (what a sweep cell evaluates).

    limit: SI (rad, m, m/s^2, probability, events per hour, percent); point (3,) m;
    draft, freeboard (m), threshold_velocity (m/s) for slamming / deck wetness; g (m/s^2).
    """

    name: str
    quantity: str
    statistic: str
    limit: float
    unit: str
    unit_factor: float   # SI value = file value * unit_factor
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    include_gravity: bool = True
    draft: float = 0.0
    freeboard: float = 0.0
    threshold_velocity: float = 0.0
    g: float = 9.81
    length: float = 1.0
    extra: dict = field(default_factory=dict)


# -- reading -------------------------------------------------------------------------------
def _suggest(key: str, known) -> str:
    close = difflib.get_close_matches(key, list(known), n=1, cutoff=0.6)
    return f' (did you mean "{close[0]}"?)' if close else ""


def _fail(source: str, where: str, message: str):
    raise CriteriaFileError(f"{source}: {where}: {message}")


def _number(source: str, where: str, key: str, value: Any, positive: bool = True) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(source, where, f"key '{key}': expected a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v) or (positive and v <= 0):
        _fail(source, where, f"key '{key}': must be a finite number > 0, got {value!r}")
    return v


def builtin_criteria_names() -> tuple[str, ...]:
    """Names of the criteria sets shipped in seakeep_model/operability/data/."""
    folder = resources.files("seakeep_model.operability") / "data"
    return tuple(sorted(p.name[:-5] for p in folder.iterdir()
                        if p.name.endswith(".toml") and not p.name.startswith("scatter_")))


def _resolve_path(spec: str | os.PathLike, prefix: str, kind: str, names) -> Path:
    text = os.fspath(spec)
    path = Path(text)
    if path.is_file():
        return path
    folder = resources.files("seakeep_model.operability") / "data"
    for candidate in (f"{prefix}{text}.toml", f"{prefix}{text}.csv"):
        p = folder / candidate
        if p.is_file():
            return Path(str(p))
    raise SeakeepError(f'"{text}" is neither a {kind} file nor a built-in {kind}'
                       f"{_suggest(text, names)}; built-ins: {', '.join(names)}")


def load_criteria(spec: str | os.PathLike) -> CriteriaSet:
    """A CriteriaSet from a TOML file path or a built-in name (builtin_criteria_names())."""
    path = _resolve_path(spec, "", "criteria set", builtin_criteria_names())
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise CriteriaFileError(f"{path}: cannot read the criteria file ({exc})") from None
    return loads_criteria(text, source=str(path))


def loads_criteria(text: str, source: str = "<criteria>") -> CriteriaSet:
    """A CriteriaSet from TOML text (validated; CriteriaFileError names the key)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise CriteriaFileError(f"{source}: not valid TOML ({exc})") from None
    for key in data:
        if key not in ("set", "criterion"):
            _fail(source, "top level", f"unknown table [{key}]{_suggest(key, ('set', 'criterion'))}"
                  "; expected [set] and [[criterion]]")
    head = data.get("set")
    if not isinstance(head, dict):
        _fail(source, "[set]", "missing: give name and source of the criteria set")
    for key in head:
        if key not in SET_KEYS:
            _fail(source, "[set]", f"unknown key '{key}'{_suggest(key, SET_KEYS)}")
    for key in ("name", "source"):
        if not isinstance(head.get(key), str) or not head[key].strip():
            _fail(source, "[set]", f"key '{key}': required, a non-empty string")
    items = data.get("criterion")
    if not isinstance(items, list) or not items:
        _fail(source, "[[criterion]]", "at least one [[criterion]] table is required")
    crits = []
    for i, item in enumerate(items, start=1):
        crits.append(_criterion(item, source, i))
    names = [c.name for c in crits]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        _fail(source, "[[criterion]]", f"criterion name {dup[0]!r} is used more than once")
    return CriteriaSet(name=head["name"], source=head["source"], criteria=tuple(crits),
                       note=str(head.get("note", "")), path=source)


def _criterion(item: Any, source: str, i: int) -> Criterion:
    where = f"[[criterion]] #{i}"
    if not isinstance(item, dict):
        _fail(source, where, "must be a table")
    name = item.get("name")
    if not isinstance(name, str) or not name.strip():
        _fail(source, where, "key 'name': required, a non-empty string")
    where = f"[[criterion]] #{i} ({name!r})"
    for key in item:
        if key not in CRITERION_KEYS:
            _fail(source, where, f"unknown key '{key}'{_suggest(key, CRITERION_KEYS)}")
    quantity = item.get("quantity")
    if quantity not in QUANTITIES:
        _fail(source, where, f"key 'quantity': {quantity!r} is not one of {', '.join(QUANTITIES)}"
              f"{_suggest(str(quantity), QUANTITIES)}")
    stats, units, needs_point = RULES[quantity]
    statistic = item.get("statistic", stats[0] if len(stats) == 1 else None)
    if statistic is None:
        _fail(source, where, f"key 'statistic': required for {quantity}; one of "
              f"{', '.join(stats)}")
    if statistic not in stats:
        _fail(source, where, f"key 'statistic': {statistic!r} is not valid for {quantity}; "
              f"expected one of {', '.join(stats)}")
    default_unit = {"probability": "1", "per_hour": "1/h"}.get(
        statistic, next(iter(units)) if len(units) == 1 else None)
    unit = item.get("unit", default_unit)
    if unit is None:
        _fail(source, where, f"key 'unit': required for {quantity}; one of {', '.join(units)}")
    if unit not in units:
        _fail(source, where, f"key 'unit': {unit!r} is not valid for {quantity}; expected one of "
              f"{', '.join(units)}")
    if statistic == "per_hour" and unit != "1/h":
        _fail(source, where, "key 'unit': a per_hour limit has unit '1/h'")
    if statistic == "probability" and unit != "1":
        _fail(source, where, "key 'unit': a probability has unit '1'")
    has_limit, has_table = "limit" in item, "limit_by_length" in item
    if has_limit == has_table:
        _fail(source, where, "give exactly one of 'limit' and 'limit_by_length'")
    limit = table = None
    if has_limit:
        limit = _number(source, where, "limit", item["limit"])
        _check_limit(source, where, "limit", statistic, limit)
    else:
        raw = item["limit_by_length"]
        if not isinstance(raw, list) or len(raw) < 2 or not all(
                isinstance(r, list) and len(r) == 2 for r in raw):
            _fail(source, where, "key 'limit_by_length': expected at least two [length m, "
                  "limit] pairs")
        table = tuple((_number(source, where, "limit_by_length", r[0]),
                       _number(source, where, "limit_by_length", r[1])) for r in raw)
        lengths = [r[0] for r in table]
        if any(b <= a for a, b in zip(lengths, lengths[1:], strict=False)):
            _fail(source, where, "key 'limit_by_length': ship lengths must increase")
        for _, v in table:
            _check_limit(source, where, "limit_by_length", statistic, v)
    point = item.get("point")
    if needs_point:
        if point is None:
            _fail(source, where, f"key 'point': required for {quantity} (a name from the hull's "
                  "[points], fp/ap/midship/cog, [x, y, z] or {from_fp = ...})")
        point = _point(source, where, point)
    elif point is not None:
        _fail(source, where, f"key 'point': {quantity} is a rigid-body motion at the origin; "
              "remove 'point'")
    extras = {"include_gravity": "lateral_acceleration", "draft": "slamming",
              "threshold_velocity": "slamming", "freeboard": "deck_wetness"}
    for key, q in extras.items():
        if key in item and quantity != q:
            _fail(source, where, f"key '{key}': only for {q} criteria")
    include_gravity = item.get("include_gravity", True)
    if not isinstance(include_gravity, bool):
        _fail(source, where, "key 'include_gravity': expected true or false")
    opt = {k: (_number(source, where, k, item[k]) if k in item else None)
           for k in ("draft", "freeboard", "threshold_velocity")}
    note = item.get("note", "")
    if not isinstance(note, str):
        _fail(source, where, "key 'note': expected a string")
    return Criterion(name=name, quantity=quantity, statistic=statistic, unit=unit, limit=limit,
                     limit_by_length=table, point=point, include_gravity=include_gravity,
                     note=note, **opt)


def _check_limit(source: str, where: str, key: str, statistic: str, v: float) -> None:
    if statistic == "probability" and not v < 1:
        _fail(source, where, f"key '{key}': a probability limit must be in (0, 1), got {v}")
    if statistic == "percent" and not v < 100:
        _fail(source, where, f"key '{key}': a percentage limit must be in (0, 100), got {v}")


def _point(source: str, where: str, value: Any):
    if isinstance(value, str):
        if not value.strip():
            _fail(source, where, "key 'point': empty name")
        return value
    if isinstance(value, list):
        if len(value) != 3:
            _fail(source, where, f"key 'point': expected [x, y, z], got {value!r}")
        return tuple(_number(source, where, "point", v, positive=False) for v in value)
    if isinstance(value, dict):
        for key in value:
            if key not in ("from_fp", "y", "z"):
                _fail(source, where, f"key 'point': unknown key '{key}' (from_fp, y, z)")
        if "from_fp" not in value:
            _fail(source, where, "key 'point': a point table needs from_fp (fraction of L)")
        f = _number(source, where, "point.from_fp", value["from_fp"], positive=False)
        if not 0 <= f <= 1:
            _fail(source, where, f"key 'point': from_fp must be in [0, 1], got {f}")
        return {"from_fp": f, "y": _number(source, where, "point.y", value.get("y", 0.0), False),
                "z": _number(source, where, "point.z", value.get("z", 0.0), False)}
    _fail(source, where, f"key 'point': expected a name, [x, y, z] or a table, got {value!r}")


# -- resolution against a hull -------------------------------------------------------------
def point_coordinates(hull, point, what: str = "point") -> np.ndarray:
    """(3,) body-axes coordinates (m) of a criterion point on `hull` (see module doc)."""
    x = np.asarray(hull.stations, dtype=float)
    if isinstance(point, str):
        if point in hull.points:
            return np.asarray(hull.points[point], dtype=float)
        if point == "fp":
            return np.array([x.max(), 0.0, 0.0])
        if point == "ap":
            return np.array([x.min(), 0.0, 0.0])
        if point == "midship":
            return np.zeros(3)
        if point == "cog":
            return np.asarray(hull.cog, dtype=float)
        have = ", ".join(hull.points) or "none"
        hint = _suggest(point, [*hull.points, *BUILTIN_POINTS])
        raise SeakeepError(
            f"{what}: point {point!r} is not in the hull's [points] (has: {have}) nor a "
            f"built-in location ({', '.join(BUILTIN_POINTS)}){hint}; "
            f"add it to the hull file's [points] or give point = [x, y, z] in the criterion")
    if isinstance(point, dict):
        return np.array([x.max() - point["from_fp"] * hull.length, point["y"], point["z"]])
    return np.asarray(point, dtype=float)


def local_draft(hull, x: float) -> float:
    """Section draft (m) at station x, linear between the hull's sections."""
    drafts = np.array([s.draft for s in hull.sections])
    return float(np.interp(x, hull.stations, drafts))


def resolve(criteria: CriteriaSet, hull) -> tuple[ResolvedCriterion, ...]:
    """The criteria made concrete for `hull`: SI limits (length-dependent ones at the hull's
    length), point coordinates, drafts, freeboards, Ochi's threshold velocity."""
    from seakeep_model.strip.statistics import ochi_threshold_velocity

    out = []
    for c in criteria.criteria:
        factor = RULES[c.quantity][1][c.unit]
        if factor is None:          # "g"
            factor = hull.g
        what = f"criterion {c.name!r}"
        point = (0.0, 0.0, 0.0) if c.point is None else tuple(
            float(v) for v in point_coordinates(hull, c.point, what))
        draft = freeboard = v_th = 0.0
        if c.quantity == "slamming":
            draft = c.draft if c.draft is not None else local_draft(hull, point[0])
            if draft <= 0:
                raise SeakeepError(f"{what}: the hull has no draft at x = {point[0]:g} m; "
                                   "move the point aft or give draft = ... m")
            v_th = c.threshold_velocity if c.threshold_velocity is not None \
                else ochi_threshold_velocity(hull.length, hull.g)
        if c.quantity == "deck_wetness":
            freeboard = c.freeboard if c.freeboard is not None else hull.freeboard
            if freeboard <= 0:
                raise SeakeepError(f"{what}: freeboard {freeboard:g} m must be > 0; "
                                   "give freeboard = ... m")
        out.append(ResolvedCriterion(
            name=c.name, quantity=c.quantity, statistic=c.statistic,
            limit=c.limit_for_length(hull.length) * factor, unit=c.unit, unit_factor=factor,
            point=point, include_gravity=c.include_gravity, draft=float(draft),
            freeboard=float(freeboard), threshold_velocity=float(v_th), g=float(hull.g),
            length=float(hull.length)))
    return tuple(out)
