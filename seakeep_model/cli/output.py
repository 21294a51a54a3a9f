"""Shared output helpers for CLI commands: JSON (the stable contract) and aligned tables."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np


def _plain(value: Any) -> Any:
    """Convert numpy scalars/arrays (recursively) to JSON-ready Python values; NaN -> None."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.floating, float)):
        f = float(value)
        return None if math.isnan(f) else f
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def dumps_json(data: Mapping[str, Any]) -> str:
    """JSON text of `data` (numpy made plain, NaN as null), indented, keys in given order."""
    return json.dumps(_plain(data), indent=2, allow_nan=False)


def format_table(rows: Sequence[tuple[str, float, str]], digits: int = 6) -> str:
    """Lines `name  value  unit`, aligned, values to `digits` significant figures."""
    width = max((len(r[0]) for r in rows), default=0)
    return "\n".join(f"{name:<{width}}  {value:>14.{digits}g}  {unit}"
                     for name, value, unit in rows)
