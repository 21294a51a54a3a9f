"""Wave scatter diagrams: an Hs x Tp occurrence table with the spectrum to use for each cell.

TOML (data/scatter_north_atlantic_illustrative.toml is a complete example):

    [scatter]
    name = "..."; source = "..."          # required
    spectrum = "jonswap"                  # jonswap | ittc (| pm, issc, bretschneider)
    gamma = 3.3                           # JONSWAP only (default 3.3)
    spreading = 0.0                       # cos-2s exponent; 0 = long-crested (default)
    hs = [0.5, 1.5, ...]                  # representative Hs of each class, m, increasing
    tp = [5.0, 6.0, ...]                  # representative Tp of each class, s, increasing
    occurrence = [[...], ...]             # one row per hs, one column per tp, >= 0
                                          # (counts, per mille, ...: normalised on load)

CSV: optional `# key = value` lines (name, source, spectrum, gamma, spreading), then a header
`hs\\tp,<tp1>,<tp2>,...` and one row per Hs class: `<hs>,<occ1>,<occ2>,...`.
"""

from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass
from importlib import resources

import numpy as np

from seakeep_model.errors import SeakeepError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


class ScatterFileError(SeakeepError):
    """A scatter-diagram file that cannot be read or fails validation."""


SCATTER_KEYS = ("name", "source", "spectrum", "gamma", "spreading", "hs", "tp", "occurrence",
                "note")


@dataclass(frozen=True)
class ScatterDiagram:
    """hs (NH,) m, tp (NT,) s, probability (NH, NT) summing to 1; spectrum, gamma, spreading
    (cos-2s exponent, 0 = long-crested) of every sea state; name, source, path."""

    name: str
    source: str
    hs: np.ndarray
    tp: np.ndarray
    probability: np.ndarray
    spectrum: str = "jonswap"
    gamma: float = 3.3
    spreading: float = 0.0
    note: str = ""
    path: str = ""

    def unit_spectra(self, omega: np.ndarray) -> np.ndarray:
        """(NT, W) wave spectra at Hs = 1 m for every Tp of the table (m^2 s / rad)."""
        from seakeep_model.waves.spectra import spectrum_function

        return np.stack([spectrum_function(self.spectrum, 1.0, float(tp), self.gamma)(omega)
                         for tp in self.tp])


def builtin_scatter_names() -> tuple[str, ...]:
    """Names of the scatter diagrams shipped in seakeep_model/operability/data/."""
    folder = resources.files("seakeep_model.operability") / "data"
    return tuple(sorted(p.name[8:].rsplit(".", 1)[0] for p in folder.iterdir()
                        if p.name.startswith("scatter_")))


def _fail(source: str, message: str):
    raise ScatterFileError(f"{source}: {message}")


def load_scatter(spec: str | os.PathLike) -> ScatterDiagram:
    """A ScatterDiagram from a .toml or .csv path or a built-in name."""
    from seakeep_model.operability.criteria import _resolve_path

    path = _resolve_path(spec, "scatter_", "scatter diagram", builtin_scatter_names())
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ScatterFileError(f"{path}: cannot read the scatter file ({exc})") from None
    if path.suffix.lower() == ".csv":
        return loads_scatter_csv(text, source=str(path))
    return loads_scatter(text, source=str(path))


def loads_scatter(text: str, source: str = "<scatter>") -> ScatterDiagram:
    """A ScatterDiagram from TOML text (validated; ScatterFileError names the key)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScatterFileError(f"{source}: not valid TOML ({exc})") from None
    if set(data) != {"scatter"}:
        _fail(source, "expected exactly one table, [scatter]")
    return scatter_from_dict(data["scatter"], source)


def loads_scatter_csv(text: str, source: str = "<scatter.csv>") -> ScatterDiagram:
    """A ScatterDiagram from CSV text (see the module docstring)."""
    meta: dict = {}
    rows = []
    for n, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            if "=" in s:
                key, value = (p.strip() for p in s[1:].split("=", 1))
                meta[key] = value
            continue
        rows.append((n, [c.strip() for c in s.split(",")]))
    if len(rows) < 2:
        _fail(source, "expected a header row hs\\tp,<tp>... and at least one Hs row")

    def num(n: int, cell: str) -> float:
        try:
            return float(cell)
        except ValueError:
            _fail(source, f"line {n}: {cell!r} is not a number")

    head_n, head = rows[0]
    tp = [num(head_n, c) for c in head[1:]]
    hs, occ = [], []
    for n, cells in rows[1:]:
        if len(cells) != len(head):
            _fail(source, f"line {n}: {len(cells)} columns, the header has {len(head)}")
        hs.append(num(n, cells[0]))
        occ.append([num(n, c) for c in cells[1:]])
    for key in ("gamma", "spreading"):
        if key in meta:
            meta[key] = num(0, meta[key])
    return scatter_from_dict({**meta, "hs": hs, "tp": tp, "occurrence": occ}, source)


def _vector(source: str, key: str, value) -> np.ndarray:
    if not isinstance(value, list) or not value or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        _fail(source, f"key '{key}': expected a non-empty array of numbers")
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        _fail(source, f"key '{key}': values must be finite and > 0")
    if np.any(np.diff(arr) <= 0):
        _fail(source, f"key '{key}': values must increase")
    return arr


def scatter_from_dict(d: dict, source: str = "<scatter>") -> ScatterDiagram:
    """Validate the [scatter] table `d` and build the ScatterDiagram."""
    from seakeep_model.waves.spectra import canonical_spectrum_name, check_gamma
    from seakeep_model.waves.spreading import check_spreading

    if not isinstance(d, dict):
        _fail(source, "[scatter] must be a table")
    for key in d:
        if key not in SCATTER_KEYS:
            import difflib

            close = difflib.get_close_matches(key, SCATTER_KEYS, n=1)
            hint = f' (did you mean "{close[0]}"?)' if close else ""
            _fail(source, f"[scatter] unknown key '{key}'{hint}")
    for key in ("name", "source"):
        if not isinstance(d.get(key), str) or not d[key].strip():
            _fail(source, f"[scatter] key '{key}': required, a non-empty string")
    for key in ("hs", "tp", "occurrence"):
        if key not in d:
            _fail(source, f"[scatter] key '{key}': required")
    hs = _vector(source, "hs", d["hs"])
    tp = _vector(source, "tp", d["tp"])
    occ = d["occurrence"]
    if not isinstance(occ, list) or len(occ) != len(hs):
        _fail(source, f"key 'occurrence': expected {len(hs)} rows (one per hs), got "
              f"{len(occ) if isinstance(occ, list) else 'no array'}")
    for i, row in enumerate(occ):
        if not isinstance(row, list) or len(row) != len(tp) or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) for v in row):
            _fail(source, f"key 'occurrence': row {i + 1} (hs = {hs[i]:g} m) must have "
                  f"{len(tp)} numbers (one per tp)")
    p = np.asarray(occ, dtype=float)
    if not np.all(np.isfinite(p)) or np.any(p < 0):
        _fail(source, "key 'occurrence': values must be finite and >= 0")
    total = float(p.sum())
    if not total > 0:
        _fail(source, "key 'occurrence': all zero")
    try:
        spectrum = canonical_spectrum_name(d.get("spectrum", "jonswap"))
        gamma = check_gamma(d.get("gamma", 3.3))
        spreading = check_spreading(d.get("spreading", 0.0))
    except SeakeepError as exc:
        _fail(source, f"[scatter] {exc}")
    except (TypeError, ValueError):
        _fail(source, "[scatter] gamma and spreading must be numbers")
    if not math.isfinite(total):
        _fail(source, "key 'occurrence': sum overflows")
    return ScatterDiagram(name=d["name"], source=d["source"], hs=hs, tp=tp,
                          probability=p / total, spectrum=spectrum, gamma=gamma,
                          spreading=spreading, note=str(d.get("note", "")), path=source)


def scatter_to_toml(sc: ScatterDiagram) -> str:
    """TOML text of a scatter diagram (probabilities written as they are)."""
    def arr(a) -> str:
        return "[" + ", ".join(f"{v:.10g}" for v in a) + "]"

    rows = ",\n    ".join(arr(r) for r in sc.probability)
    return (f'[scatter]\nname = "{sc.name}"\nsource = "{sc.source}"\n'
            f'spectrum = "{sc.spectrum}"\ngamma = {sc.gamma:g}\nspreading = {sc.spreading:g}\n'
            f"hs = {arr(sc.hs)}\ntp = {arr(sc.tp)}\noccurrence = [\n    {rows},\n]\n")
