"""Hydrostatics and the large-angle GZ curve, by integrating the sections.

Sign conventions (DESIGN.md): body axes x forward, y starboard, z down, origin midship on
the centreplane in the calm waterplane; heave + down, roll + starboard down, pitch + bow up.
The restoring matrix C gives the hydrostatic + gravity force F = -C xi for a small
displacement xi = (surge, sway, heave, roll, pitch, yaw) about the origin:

    C33 = rho g Awp                                  (N/m)
    C35 = C53 = -rho g Awp lcf                       (N/rad, = N m/m)
    C44 = rho g (I_T - V z_B) + m g z_G              (N m/rad)
    C55 = rho g (I_L0 - V z_B) + m g z_G             (N m/rad)

with I_T the transverse waterplane inertia, I_L0 = int 2 b x^2 dx the longitudinal one about
the origin (not the LCF), z_B and z_G the depths of the centre of buoyancy and of gravity
below the waterline, m the hull mass. With m = rho V (equilibrium) C44 = m g GM_T.
C35 < 0 when the waterplane centre lies forward (lcf > 0): heaving down then immerses more
area forward, whose extra buoyancy pushes the bow up (a positive pitch moment, -C53 z > 0).
A weight aft of the LCF therefore gives a positive pitch = bow up = trim by the stern.

GM_L and BM_L are about the LCF (the naval architect's figures); KB is above the keel
(the deepest point of the hull, z = draft). Integration along the ship is Simpson's rule
over the stations (scipy.integrate.simpson), so the book's five-station tables are
reproduced; across a section the polygon through its points is integrated exactly.

GZ at large heel: for each heel angle the heeled waterline is moved (sinkage solved by
Brent's method) until the immersed volume equals the upright one. By default trim is held
fixed: exact for fore-aft symmetric hulls with G over the LCB; for others the trimming
moment of the heeled buoyancy is ignored. `free_trim=True` also solves the trim so that B
and G stay on one vertical (damped Newton on sinkage and trim). The deck is
watertight (sections are closed at the deck); the ends are the end sections (no
stem/transom beyond them).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields

import numpy as np
from scipy.integrate import simpson
from scipy.optimize import brentq

from seakeep_model.errors import SeakeepError
from seakeep_model.hull.section import Section

HYDROSTATICS_UNITS: dict[str, str] = {
    "volume": "m3", "displacement": "kg", "waterplane_area": "m2", "lcf": "m", "lcb": "m",
    "kb": "m", "bm_t": "m", "bm_l": "m", "gm_t": "m", "gm_l": "m", "c33": "N/m", "c35": "N",
    "c55": "N.m/rad", "c44": "N.m/rad", "kg": "m", "km_t": "m", "km_l": "m", "z_b": "m",
    "i_t": "m4", "i_l": "m4", "block": "1", "prismatic": "1", "midship": "1",
    "waterplane": "1",
}


@dataclass(frozen=True)
class Hydrostatics:
    """Upright hydrostatics at the design waterline z = 0 (SI; see the module docstring).

    volume: displaced volume V, m^3; displacement: rho V, kg;
    waterplane_area: Awp, m^2; lcf, lcb: x of the centre of flotation / buoyancy, m;
    kb: centre of buoyancy above the keel, m; bm_t, bm_l, gm_t, gm_l: metacentric radii and
    heights (transverse; longitudinal about the LCF), m; c33 (N/m), c35 (N), c55, c44
    (N m/rad): restoring coefficients about the origin; kg: centre of gravity above the keel;
    km_t, km_l = kb + bm; z_b: depth of the centre of buoyancy below the waterline;
    i_t, i_l: waterplane second moments (transverse; longitudinal about the LCF), m^4;
    block, prismatic, midship, waterplane: achieved form coefficients on L, B, T.
    """

    volume: float
    displacement: float
    waterplane_area: float
    lcf: float
    lcb: float
    kb: float
    bm_t: float
    bm_l: float
    gm_t: float
    gm_l: float
    c33: float
    c35: float
    c55: float
    c44: float
    kg: float
    km_t: float
    km_l: float
    z_b: float
    i_t: float
    i_l: float
    block: float
    prismatic: float
    midship: float
    waterplane: float

    def as_dict(self) -> dict[str, float]:
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def restoring_matrix(self) -> np.ndarray:
        """(6, 6) hydrostatic restoring about the origin (symmetric hull, cog on centreplane)."""
        c = np.zeros((6, 6))
        c[2, 2] = self.c33
        c[2, 4] = c[4, 2] = self.c35
        c[3, 3] = self.c44
        c[4, 4] = self.c55
        return c


def integrate(values: np.ndarray, x: np.ndarray) -> float:
    """Integral along the ship by Simpson's rule over the stations (trapezoid for 2)."""
    if x.size < 2:
        return 0.0
    return float(simpson(values, x=x))


def compute_hydrostatics(sections: Sequence[Section], rho: float, g: float, mass: float,
                         cog: np.ndarray, length: float, beam: float, draft: float
                         ) -> Hydrostatics:
    """Hydrostatics of the sections at the waterline z = 0 (see the module docstring)."""
    x = np.array([s.x for s in sections])
    area = np.array([s.area for s in sections])
    zc = np.array([s.centroid_depth for s in sections])
    b = np.array([0.5 * s.beam for s in sections])
    volume = integrate(area, x)
    if volume <= 0.0:
        raise ValueError("the hull has no submerged volume at z = 0")
    lcb = integrate(area * x, x) / volume
    z_b = integrate(area * zc, x) / volume
    awp = integrate(2.0 * b, x)
    lcf = integrate(2.0 * b * x, x) / awp if awp > 0.0 else 0.0
    tiny = 1e-12 * length  # round-off of a symmetric hull: report exactly 0
    lcb = 0.0 if abs(lcb) < tiny else lcb
    lcf = 0.0 if abs(lcf) < tiny else lcf
    i_t = integrate(2.0 / 3.0 * b**3, x)
    i_l0 = integrate(2.0 * b * x**2, x)
    i_l = i_l0 - awp * lcf**2
    z_g = float(cog[2])
    kb, kg = draft - z_b, draft - z_g
    bm_t, bm_l = i_t / volume, i_l / volume
    rg = rho * g
    amid = max(s.area for s in sections)  # largest section stands for the midship one
    return Hydrostatics(
        volume=volume,
        displacement=rho * volume,
        waterplane_area=awp,
        lcf=lcf,
        lcb=lcb,
        kb=kb,
        bm_t=bm_t,
        bm_l=bm_l,
        gm_t=kb + bm_t - kg,
        gm_l=kb + bm_l - kg,
        c33=rg * awp,
        c35=-rg * awp * lcf + 0.0,  # + 0.0: no negative zero for lcf = 0
        c55=rg * (i_l0 - volume * z_b) + mass * g * z_g,
        c44=rg * (i_t - volume * z_b) + mass * g * z_g,
        kg=kg,
        km_t=kb + bm_t,
        km_l=kb + bm_l,
        z_b=z_b,
        i_t=i_t,
        i_l=i_l,
        block=volume / (length * beam * draft),
        prismatic=volume / (amid * length),
        midship=amid / (beam * draft),
        waterplane=awp / (length * beam),
    )


@dataclass(frozen=True)
class SectionCurves:
    """Sectional properties against the local immersion h (for large-amplitude motions).

    x: (S,) stations, m; immersion: (N,) h, m (+ deeper: the local waterline at z = -h);
    beam, area: (S, N) waterline beam (m) and immersed area (m^2) at that waterline;
    centroid_depth: (S, N) depth of the area's centroid below that waterline, m.
    Above the deck the section is closed (area stays at the full section).
    """

    x: np.ndarray
    immersion: np.ndarray
    beam: np.ndarray
    area: np.ndarray
    centroid_depth: np.ndarray


def section_curves(sections: Sequence[Section], immersion: np.ndarray) -> SectionCurves:
    """SectionCurves of the sections at each immersion h (m, + deeper)."""
    h = np.asarray(immersion, dtype=float).ravel()
    shape = (len(sections), h.size)
    beam, area, depth = np.zeros(shape), np.zeros(shape), np.zeros(shape)
    for i, s in enumerate(sections):
        for j, hj in enumerate(h):
            wet = s.submerged(-hj)
            beam[i, j], area[i, j], depth[i, j] = wet.beam, wet.area, wet.centroid_depth
    return SectionCurves(np.array([s.x for s in sections]), h, beam, area, depth)


class _PolygonSet:
    """All full sections as one vertex array, for vectorised clipping at a heeled waterline."""

    def __init__(self, sections: Sequence[Section]):
        ys, zs, ids = [], [], []
        for i, s in enumerate(sections):
            py, pz = s.polygon()
            ys.append(py)
            zs.append(pz)
            ids.append(np.full(py.size, i))
        self.y = np.concatenate(ys)
        self.z = np.concatenate(zs)
        self.pid = np.concatenate(ids)
        self.n = len(sections)
        self.x = np.array([s.x for s in sections])
        self.next = _next_in_group(self.pid)
        self.radius = float(np.max(np.hypot(self.y, self.z))) if self.y.size else 0.0

    def immersed(self, heel: float, sinkage: float | np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per-section area and centroid (y, z) below the waterline of Section.immersed;
        `sinkage` is one number or one per section."""
        ny, nz = np.sin(heel), np.cos(heel)
        level = np.broadcast_to(np.asarray(sinkage, dtype=float), (self.n,))[self.pid]
        d = ny * self.y + nz * self.z + level
        d1 = d[self.next]
        y1, z1 = self.y[self.next], self.z[self.next]
        inside = d >= 0.0
        crosses = inside != (d1 >= 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(crosses, d / (d - d1), 0.0)
        oy = np.stack([self.y, self.y + t * (y1 - self.y)], axis=1).ravel()
        oz = np.stack([self.z, self.z + t * (z1 - self.z)], axis=1).ravel()
        keep = np.stack([inside, crosses], axis=1).ravel()
        pid = np.repeat(self.pid, 2)[keep]
        oy, oz = oy[keep], oz[keep]
        nxt = _next_in_group(pid)
        cross = oy * oz[nxt] - oy[nxt] * oz
        a2 = np.bincount(pid, cross, minlength=self.n)
        sy = np.bincount(pid, (oy + oy[nxt]) * cross, minlength=self.n)
        sz = np.bincount(pid, (oz + oz[nxt]) * cross, minlength=self.n)
        ok = np.abs(a2) > 1e-300
        cy = np.where(ok, sy / np.where(ok, 3.0 * a2, 1.0), 0.0)
        cz = np.where(ok, sz / np.where(ok, 3.0 * a2, 1.0), 0.0)
        return 0.5 * np.abs(a2), cy, cz


def _next_in_group(pid: np.ndarray) -> np.ndarray:
    """Index of the next vertex of the same polygon (wrapping), for grouped, ordered ids."""
    n = pid.size
    if n == 0:
        return np.zeros(0, dtype=int)
    k = np.arange(n)
    is_start = np.ones(n, dtype=bool)
    is_start[1:] = pid[1:] != pid[:-1]
    start = np.maximum.accumulate(np.where(is_start, k, 0))
    is_last = np.ones(n, dtype=bool)
    is_last[:-1] = pid[1:] != pid[:-1]
    return np.where(is_last, start, k + 1)


def gz_curve(sections: Sequence[Section], volume: float, cog: np.ndarray,
             heel_deg: np.ndarray, free_trim: bool = False) -> np.ndarray:
    """Righting lever GZ (m, positive restoring) at each heel angle (deg), constant volume.

    GZ = (y_B - y_G) cos(phi) - (z_B - z_G) sin(phi): the horizontal distance from G to the
    line of action of the buoyancy, positive when buoyancy acts on the low (starboard) side
    for a starboard-down heel phi > 0. The volume is held at `volume` (the design waterline's).

    Fixed trim (default): only the sinkage is solved. `free_trim=True` also solves the trim
    angle theta (bow up +) so that the centre of buoyancy is on the same earth vertical as G
    longitudinally: a body point is then wet where
    y sin(phi) + z cos(phi) >= (x sin(theta) - s)/cos(theta) (heel first, then trim).
    """
    polys = _PolygonSet(sections)
    x = polys.x
    shape = np.shape(heel_deg)
    heel = np.deg2rad(np.asarray(heel_deg, dtype=float).ravel())
    out = np.empty(heel.size)
    r = polys.radius * 1.01 + 1e-9
    length = float(x[-1] - x[0]) if x.size > 1 else 1.0
    trim = 0.0
    for i, phi in enumerate(heel):

        def excess(s: float, phi: float = phi) -> float:
            return integrate(polys.immersed(phi, s)[0], x) - volume

        s = brentq(excess, -r, r, xtol=1e-12 * r, rtol=1e-13, maxiter=200)
        level: float | np.ndarray = s
        if free_trim:
            level, trim = _free_trim_level(polys, phi, volume, cog, s, trim, length)
        area, cy, cz = polys.immersed(phi, level)
        vol = integrate(area, x)
        yb = integrate(area * cy, x) / vol
        zb = integrate(area * cz, x) / vol
        out[i] = (yb - cog[1]) * np.cos(phi) - (zb - cog[2]) * np.sin(phi)
    return out.reshape(shape)


def _free_trim_level(polys: _PolygonSet, phi: float, volume: float, cog: np.ndarray,
                     s0: float, trim0: float, length: float) -> tuple[np.ndarray, float]:
    """Per-section sinkage and trim angle (rad) of the free-floating hull at heel phi."""
    x = polys.x

    def levels(s: float, theta: float) -> np.ndarray:
        return (s - x * np.sin(theta)) / np.cos(theta)

    def residual(v: np.ndarray) -> np.ndarray:
        s, theta = v
        area, cy, cz = polys.immersed(phi, levels(s, theta))
        vol = integrate(area, x)
        if vol <= 0.0:
            return np.array([-1.0, 0.0])
        xb = integrate(area * x, x) / vol
        vb = integrate(area * (cy * np.sin(phi) + cz * np.cos(phi)), x) / vol
        vg = cog[1] * np.sin(phi) + cog[2] * np.cos(phi)
        # earth-longitudinal positions X = x cos(theta) + sin(theta) (vertical after heel)
        dx = (xb - cog[0]) * np.cos(theta) + (vb - vg) * np.sin(theta)
        return np.array([vol / volume - 1.0, dx / length])

    # Newton on (s, theta) with finite-difference Jacobian steps sized to the hull
    # (library solvers take relative steps, useless at s = theta = 0), halving steps
    # until the residual drops.
    v = np.array([s0, trim0])
    f = residual(v)
    steps = np.array([1e-7 * length, 1e-7])
    for _ in range(50):
        if np.max(np.abs(f)) < 1e-12:
            break
        jac = np.column_stack([(residual(v + np.eye(2)[j] * steps[j]) - f) / steps[j]
                               for j in range(2)])
        try:
            dv = np.linalg.solve(jac, -f)
        except np.linalg.LinAlgError:
            break
        lam = 1.0
        while lam > 1e-4:
            trial = residual(v + lam * dv)
            if np.max(np.abs(trial)) < np.max(np.abs(f)):
                v, f = v + lam * dv, trial
                break
            lam *= 0.5
        else:
            break
    if np.max(np.abs(f)) > 1e-9:
        raise SeakeepError(f"GZ with free trim: no equilibrium found at heel "
                           f"{np.rad2deg(phi):.4g} deg (residual {np.max(np.abs(f)):.2g})")
    s, theta = v
    return levels(s, theta), float(theta)
