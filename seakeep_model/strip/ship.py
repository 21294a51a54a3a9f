"""The ship as strip theory sees it: plain arrays of sectional quantities.

`StripShip` holds what every strip-theory integral needs and nothing else: the stations x
(aft -> forward), each section's submerged contour (for the Froude-Krylov pressure
integrals), the sectional added mass and damping tabulated once on a frequency grid
(`SectionTable`, interpolated in the encounter frequency), and the rigid-body and
hydrostatic matrices about the origin (midship, centreplane, calm waterline; DESIGN axes:
x forward, y starboard, z down).

Sectional coefficient signs are those of `seakeep_model.sections` (INTERFACES.md):
a24 = a22 * l_eta and b24 = b22 * l_w with the levers measured from the waterline point
O1, downward positive (Tasai's m' l_eta and N l_w). The conversion to the right-handed
DESIGN roll (starboard down) is made in `radiation.py`, in one place.

`ship_from_hull` builds a StripShip from a `seakeep_model.hull.Hull` by calling
`seakeep_model.sections.compute_sections` once on the given frequency grid.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline

from seakeep_model.errors import SeakeepError

COEF_NAMES: tuple[str, ...] = ("a33", "b33", "a22", "b22", "a44", "b44", "a24", "b24")
INF_NAMES: tuple[str, ...] = ("a33_inf", "a22_inf", "a44_inf", "a24_inf")


@dataclass(frozen=True)
class SectionTable:
    """Sectional 2-D coefficients on a frequency grid, shapes (S, W); SI per unit length.

    a33/b33 heave (kg/m, N s/m^2), a22/b22 sway, a44/b44 roll about O1 (kg m^2/m,
    N m s/m), a24/b24 sway-roll coupling about O1 (kg m/m, N s/m); *_inf: (S,) limits.
    """

    omega: np.ndarray
    a33: np.ndarray
    b33: np.ndarray
    a22: np.ndarray
    b22: np.ndarray
    a44: np.ndarray
    b44: np.ndarray
    a24: np.ndarray
    b24: np.ndarray
    a33_inf: np.ndarray
    a22_inf: np.ndarray
    a44_inf: np.ndarray
    a24_inf: np.ndarray

    def __post_init__(self) -> None:
        w = np.asarray(self.omega, dtype=float)
        if w.ndim != 1 or len(w) < 2 or np.any(~np.isfinite(w)) or np.any(np.diff(w) <= 0):
            raise SeakeepError("section table: omega must be an increasing finite grid (>= 2)")
        if np.any(w <= 0):
            raise SeakeepError(f"section table: frequencies must be > 0, got {w.min():g} rad/s")
        shape = self.a33.shape
        for name in COEF_NAMES:
            value = np.asarray(getattr(self, name), dtype=float)
            if value.ndim != 2 or value.shape[1] != len(w) or value.shape != shape:
                raise SeakeepError(f"section table '{name}': shape {value.shape}, expected "
                                   f"(S, {len(w)})")
            _check_finite(value, name)
        for name in INF_NAMES:
            value = np.asarray(getattr(self, name), dtype=float)
            if value.shape != (shape[0],):
                raise SeakeepError(f"section table '{name}': shape {value.shape}, expected "
                                   f"({shape[0]},)")
            _check_finite(value, name)

    def at(self, omega_e: np.ndarray) -> dict[str, np.ndarray]:
        """The coefficients at |omega_e| (any shape Q): dict name -> (S, *Q) arrays.

        Cubic-spline interpolation in log(omega) (not-a-knot; linear for a 2- or 3-point
        grid); outside the grid the end values are held (the grid should cover the
        encounter frequencies used; `hydro_database` makes it so). A spline, not
        piecewise-linear: the kinks of linear interpolation are not a causal A/B pair, cost
        ~1 % near the peaks of B on a 100-point grid, and push the rational radiation fits
        of the time domain to higher orders.
        """
        we = np.abs(np.asarray(omega_e, dtype=float))
        flat = np.log(np.clip(we.reshape(-1), self.omega[0], self.omega[-1]))
        lw = np.log(self.omega)
        out = {}
        for name in COEF_NAMES:
            v = np.asarray(getattr(self, name), dtype=float)
            if len(lw) >= 4:
                vq = CubicSpline(lw, v, axis=1)(flat)
            else:
                vq = np.stack([np.interp(flat, lw, row) for row in v])
            out[name] = vq.reshape((v.shape[0],) + we.shape)
        return out


@dataclass(frozen=True)
class StripShip:
    """Plain-array ship for strip theory (SI, DESIGN body axes, origin at midship waterline).

    x: (S,) stations, increasing; beam, draft, area: (S,) waterline beam, draft, submerged
    area of each section; contours: per section the submerged starboard contour (y, z)
    from the keel (z = draft) up to the waterline (z = 0); table: SectionTable;
    mass (kg), cog (3,), inertia (3, 3) about the cog; restoring (6, 6) about the origin.
    """

    name: str
    rho: float
    g: float
    x: np.ndarray
    beam: np.ndarray
    draft: np.ndarray
    area: np.ndarray
    contours: tuple[tuple[np.ndarray, np.ndarray], ...]
    table: SectionTable
    mass: float
    cog: np.ndarray
    inertia: np.ndarray
    restoring: np.ndarray
    length: float = 0.0
    depth: float = math.inf
    source: str = ""
    roll_damping: object | None = None
    extra: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        x = np.asarray(self.x, dtype=float)
        _check_finite(x, "stations x")
        if x.ndim != 1 or len(x) < 3 or np.any(np.diff(x) <= 0):
            raise SeakeepError("strip ship: stations x must be increasing, at least 3")
        for name in ("beam", "draft", "area"):
            v = np.asarray(getattr(self, name), dtype=float)
            if v.shape != x.shape:
                raise SeakeepError(f"strip ship '{name}': shape {v.shape}, expected {x.shape}")
            _check_finite(v, name)
            if np.any(v < 0):
                i = int(np.argmax(v < 0))
                raise SeakeepError(f"strip ship: station {i} (x = {x[i]:g} m) has {name} < 0")
        for i in range(len(x)):
            wet_beam, wet_draft = self.beam[i] > 0, self.draft[i] > 0
            if wet_beam != wet_draft:
                raise SeakeepError(
                    f"strip ship: station {i} (x = {x[i]:g} m) has beam {self.beam[i]:g} m and "
                    f"draft {self.draft[i]:g} m: a wet section needs both > 0, a dry one both 0")
        if len(self.contours) != len(x):
            raise SeakeepError("strip ship: one contour per station is needed")
        if self.table.a33.shape[0] != len(x):
            raise SeakeepError("strip ship: section table has a different number of stations")
        for key, value in (("mass", self.mass), ("rho", self.rho), ("g", self.g)):
            if not (math.isfinite(value) and value > 0):
                raise SeakeepError(f"strip ship: {key} must be finite and > 0, got {value!r}")
        for key, shape in (("cog", (3,)), ("inertia", (3, 3)), ("restoring", (6, 6))):
            v = np.asarray(getattr(self, key), dtype=float)
            if v.shape != shape:
                raise SeakeepError(f"strip ship '{key}': shape {v.shape}, expected {shape}")
            _check_finite(v, key)

    @property
    def ship_length(self) -> float:
        """Length used for scaling (m): the given length or the station span."""
        return float(self.length) if self.length > 0 else float(self.x[-1] - self.x[0])

    def mass_matrix(self) -> np.ndarray:
        """(6, 6) rigid-body mass matrix about the origin (kg, kg m, kg m^2)."""
        return rigid_body_mass_matrix(self.mass, self.cog, self.inertia)


def rigid_body_mass_matrix(mass: float, cog: np.ndarray, inertia_cog: np.ndarray) -> np.ndarray:
    """(6, 6) rigid-body mass matrix about the origin from the mass, cog and inertia at the cog.

    M = [[m I, -m S(r)], [m S(r), I_g - m S(r)^2]] with S(r) v = r x v (DESIGN axes).
    """
    r = np.asarray(cog, dtype=float)
    s = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
    m = np.zeros((6, 6))
    m[:3, :3] = mass * np.eye(3)
    m[:3, 3:] = -mass * s
    m[3:, :3] = mass * s
    m[3:, 3:] = np.asarray(inertia_cog, dtype=float) - mass * s @ s
    return m


def station_weights(x: np.ndarray) -> np.ndarray:
    """Quadrature weights over the stations: composite Simpson for an odd number of equally
    spaced stations (the book's 1-4-2-4-1 rule), the trapezoidal rule otherwise."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    h = np.diff(x)
    if n >= 3 and n % 2 == 1 and np.allclose(h, h[0], rtol=1e-9, atol=0.0):
        w = np.full(n, 2.0)
        w[1::2] = 4.0
        w[0] = w[-1] = 1.0
        return w * h[0] / 3.0
    w = np.zeros(n)
    w[:-1] += h / 2
    w[1:] += h / 2
    return w


def submerged_contour(y: np.ndarray, z: np.ndarray, station: str = "") -> tuple[np.ndarray,
                                                                                 np.ndarray]:
    """The part of a starboard contour (keel first, z decreasing, z down) below z = 0.

    Returns (y, z) from the keel (largest z) to the waterline point (z = 0), with the
    crossing interpolated. A section whose keel is at or above the waterline gives empty
    arrays.
    """
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    _check_finite(y, f"section {station} y")
    _check_finite(z, f"section {station} z")
    if y.shape != z.shape or y.ndim != 1 or len(y) < 2:
        raise SeakeepError(f"section {station}: y and z must be 1-D of the same length >= 2")
    if np.any(np.diff(z) >= 0):
        raise SeakeepError(f"section {station}: z must be strictly decreasing (keel first)")
    if np.any(y < 0):
        raise SeakeepError(f"section {station}: half-breadths must be >= 0")
    if z[0] <= 0:
        return np.zeros(0), np.zeros(0)
    wet = z > 0
    yy, zz = list(y[wet]), list(z[wet])
    k = int(np.sum(wet))
    if k < len(z):
        t = z[k - 1] / (z[k - 1] - z[k])
        yy.append(y[k - 1] + t * (y[k] - y[k - 1]))
        zz.append(0.0)
    elif zz[-1] != 0.0:
        raise SeakeepError(f"section {station}: contour ends below the waterline")
    return np.array(yy), np.array(zz)


def ship_from_hull(hull, omega: Sequence[float], method: str = "auto",
                   roll_damping: object | None = None) -> StripShip:
    """A StripShip from a `seakeep_model.hull.Hull`: sections computed once on `omega`."""
    from seakeep_model.sections import compute_sections

    omega = np.asarray(omega, dtype=float)
    _check_frequencies(omega, "omega (section grid)")
    sections = tuple(hull.sections)
    coef = compute_sections(sections, omega, rho=hull.rho, g=hull.g, method=method)
    table = SectionTable(
        omega=np.asarray(coef.omega, dtype=float),
        **{n: np.asarray(getattr(coef, n), dtype=float) for n in COEF_NAMES + INF_NAMES},
    )
    contours = tuple(
        submerged_contour(s.y, s.z, station=f"{i} (x = {s.x:g} m)") for i, s in enumerate(sections)
    )
    hs = hull.hydrostatics
    c = np.zeros((6, 6))
    c[2, 2] = hs.c33
    c[2, 4] = c[4, 2] = hs.c35
    c[3, 3] = hs.c44
    c[4, 4] = hs.c55
    return StripShip(
        name=hull.name, rho=float(hull.rho), g=float(hull.g),
        x=np.array([s.x for s in sections], dtype=float),
        beam=np.array([s.beam for s in sections], dtype=float),
        draft=np.array([s.draft for s in sections], dtype=float),
        area=np.array([s.area for s in sections], dtype=float),
        contours=contours, table=table, mass=float(hull.mass),
        cog=np.asarray(hull.cog, dtype=float), inertia=np.asarray(hull.inertia, dtype=float),
        restoring=c, length=float(hull.length), depth=float(getattr(hull, "depth", math.inf)),
        source=f"hull '{hull.name}', sections method '{method}' "
               f"({', '.join(sorted(set(coef.method)))})",
        roll_damping=roll_damping if roll_damping is not None else
        getattr(hull, "roll_damping", None),
    )


def _check_finite(value: np.ndarray, name: str) -> None:
    v = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(v)):
        idx = np.argwhere(~np.isfinite(v))[0]
        raise SeakeepError(f"{name}: NaN or Inf at index {tuple(int(i) for i in idx)}")


def _check_frequencies(omega: np.ndarray, name: str) -> None:
    w = np.asarray(omega, dtype=float)
    if w.ndim != 1 or len(w) == 0:
        raise SeakeepError(f"{name}: must be a non-empty 1-D array")
    _check_finite(w, name)
    if np.any(w <= 0):
        raise SeakeepError(f"{name}: frequencies must be > 0, got {w.min():g} rad/s")
