"""Unit strings of the model ("m/s2", "N.m.s/rad", "deg", "1") as FMI UnitDefinitions:
exponents of the SI base units (kg, m, s, rad) and a factor."""

from __future__ import annotations

import math
import re

from seakeep_model.errors import SeakeepError

BASE = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
_SYMBOLS: dict[str, tuple[float, dict[str, int]]] = {
    "m": (1.0, {"m": 1}),
    "s": (1.0, {"s": 1}),
    "kg": (1.0, {"kg": 1}),
    "rad": (1.0, {"rad": 1}),
    "N": (1.0, {"kg": 1, "m": 1, "s": -2}),
    "W": (1.0, {"kg": 1, "m": 2, "s": -3}),
    "J": (1.0, {"kg": 1, "m": 2, "s": -2}),
    "Pa": (1.0, {"kg": 1, "m": -1, "s": -2}),
    "deg": (math.pi / 180.0, {"rad": 1}),
}
_TOKEN = re.compile(r"^([A-Za-z]+)(-?\d+)?$")


def parse_unit(unit: str) -> tuple[float, dict[str, int]]:
    """(factor, {base: exponent}) of a unit string such as 'N.m.s2/rad2' or '1/s'."""
    factor, exps = 1.0, {}
    parts = unit.split("/")
    if len(parts) > 2:
        raise SeakeepError(f"unit '{unit}': at most one '/'")
    for sign, part in zip((1, -1), parts, strict=False):
        for tok in part.split("."):
            if tok in ("1", ""):
                continue
            m = _TOKEN.match(tok)
            if not m or m.group(1) not in _SYMBOLS:
                raise SeakeepError(f"unit '{unit}': unknown symbol '{tok}'")
            f, base = _SYMBOLS[m.group(1)]
            e = sign * int(m.group(2) or 1)
            factor *= f**e
            for b, n in base.items():
                exps[b] = exps.get(b, 0) + n * e
    return factor, {b: n for b, n in exps.items() if n != 0}
