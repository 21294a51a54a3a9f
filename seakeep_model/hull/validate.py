"""Typed access to one TOML table with HullFileErrors that name the key and the reason.

`Table(data, "mass", source)` wraps the dict of `[mass]`; each `number`/`vector`/... call
marks its key as known, and `finish()` rejects the keys nobody asked for, with a "did you
mean" suggestion for typos.
"""

from __future__ import annotations

import difflib
import math
from typing import Any

import numpy as np

from seakeep_model.errors import HullFileError

REQUIRED = object()  # sentinel: the key must be present


def _typename(value: Any) -> str:
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "an array"
    if isinstance(value, dict):
        return "a table"
    return type(value).__name__


def suggest(key: str, known: list[str] | tuple[str, ...]) -> str:
    """' (did you mean "x"?)' for the closest known key, or ''."""
    close = difflib.get_close_matches(key, list(known), n=1, cutoff=0.6)
    return f' (did you mean "{close[0]}"?)' if close else ""


def shown(key: Any) -> str:
    """A key as it can stand in a one-line message (control characters escaped)."""
    text = str(key)
    return text if text.isprintable() else repr(text)


class Table:
    """One table of the hull file (see the module docstring)."""

    def __init__(self, data: Any, name: str, source: str):
        self.name = name
        self.source = source
        if not isinstance(data, dict):
            self.fail(f"[{name}] must be a table, got {_typename(data)}")
        self.data: dict = data
        self.known: list[str] = []

    # -- errors ---------------------------------------------------------------------------
    def fail(self, message: str) -> None:
        raise HullFileError(f"{self.source}: {message}")

    def where(self, key: str) -> str:
        return f"[{self.name}] {key}"

    # -- accessors ------------------------------------------------------------------------
    def has(self, key: str) -> bool:
        if key not in self.known:
            self.known.append(key)
        return key in self.data

    def raw(self, key: str, default: Any = REQUIRED) -> Any:
        self.has(key)
        if key not in self.data:
            if default is REQUIRED:
                unknown = [k for k in self.data if k not in self.known]
                typo = difflib.get_close_matches(key, unknown, n=1, cutoff=0.6)
                if typo:  # report the likely typo rather than the missing key
                    self.fail(f'[{self.name}] {shown(typo[0])}: unknown key '
                              f'(did you mean "{key}"?)')
                self.fail(f"{self.where(key)}: missing (required)")
            return default
        return self.data[key]

    def _as_number(self, key: str, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(f"{self.where(key)}: expected a number, got {_typename(value)}")
        f = float(value)
        if not math.isfinite(f):
            self.fail(f"{self.where(key)}: must be finite, got {value!r}")
        return f

    def number(self, key: str, default: Any = REQUIRED, *, positive: bool = False,
               nonnegative: bool = False, at_most: float | None = None,
               at_least: float | None = None, allow_inf: bool = False) -> float:
        """A float; `positive` (> 0), `nonnegative` (>= 0), `at_least`, `at_most` checked with
        the unit-free message naming the key; `allow_inf` accepts the string "inf" or +inf."""
        if not self.has(key) and default is not REQUIRED:
            return default
        value = self.raw(key)
        if allow_inf and (value == "inf" or (isinstance(value, float) and value == math.inf)):
            return math.inf
        f = self._as_number(key, value)
        if positive and f <= 0.0:
            self.fail(f"{self.where(key)}: must be > 0, got {value!r}")
        if nonnegative and f < 0.0:
            self.fail(f"{self.where(key)}: must be >= 0, got {value!r}")
        if at_most is not None and f > at_most:
            self.fail(f"{self.where(key)}: must be <= {at_most:g}, got {value!r}")
        if at_least is not None and f < at_least:
            self.fail(f"{self.where(key)}: must be >= {at_least:g}, got {value!r}")
        return f

    def integer(self, key: str, default: Any = REQUIRED, *, minimum: int = 1,
                maximum: int | None = None) -> int:
        if not self.has(key) and default is not REQUIRED:
            return default
        value = self.raw(key)
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(f"{self.where(key)}: expected an integer, got {_typename(value)}")
        if value < minimum:
            self.fail(f"{self.where(key)}: must be >= {minimum}, got {value}")
        if maximum is not None and value > maximum:
            self.fail(f"{self.where(key)}: must be <= {maximum}, got {value}")
        return int(value)

    def string(self, key: str, default: Any = REQUIRED) -> str:
        if not self.has(key) and default is not REQUIRED:
            return default
        value = self.raw(key)
        if not isinstance(value, str):
            self.fail(f"{self.where(key)}: expected a string, got {_typename(value)}")
        return value

    def numbers(self, key: str, default: Any = REQUIRED, *, length: int | None = None,
                min_length: int = 1) -> np.ndarray:
        """A 1-D float array from a TOML array of numbers."""
        if not self.has(key) and default is not REQUIRED:
            return default
        value = self.raw(key)
        return self.as_numbers(key, value, length=length, min_length=min_length)

    def as_numbers(self, key: str, value: Any, *, length: int | None = None,
                   min_length: int = 1) -> np.ndarray:
        if not isinstance(value, list):
            self.fail(f"{self.where(key)}: expected an array of numbers, got {_typename(value)}")
        if length is not None and len(value) != length:
            self.fail(f"{self.where(key)}: expected {length} numbers, got {len(value)}")
        if len(value) < min_length:
            self.fail(f"{self.where(key)}: expected at least {min_length} numbers, "
                      f"got {len(value)}")
        return np.array([self._as_number(key, v) for v in value], dtype=float)

    def matrix(self, key: str, rows: int, cols: int) -> np.ndarray:
        value = self.raw(key)
        if not isinstance(value, list) or len(value) != rows:
            self.fail(f"{self.where(key)}: expected {rows} rows of {cols} numbers")
        return np.array([self.as_numbers(key, r, length=cols) for r in value])

    def subtable(self, key: str) -> Table | None:
        self.has(key)
        if key not in self.data:
            return None
        return Table(self.data[key], f"{self.name}.{key}", self.source)

    def finish(self) -> None:
        """Reject unknown keys (typos get a suggestion)."""
        for key in self.data:
            if key not in self.known:
                self.fail(f"[{self.name}] {shown(key)}: unknown key{suggest(key, self.known)}; "
                          f"known keys: {', '.join(self.known)}")
