"""Lewis conformal mapping of a ship section and its closed-form added masses.

Mapping (complex w = z + i y, z down, y to starboard; zeta = r e^{i theta}, |zeta| >= 1 is the
fluid, theta = 0 the keel, theta = pi/2 the waterline):

    w(zeta) = M (zeta - a1 / zeta + a3 / zeta^3)
    on |zeta| = 1:  y = M [(1 + a1) sin th - a3 sin 3th],  z = M [(1 - a1) cos th + a3 cos 3th]

so B/2 = M (1 + a1 + a3), T = M (1 - a1 + a3), A = (pi/2) M^2 (1 - a1^2 - 3 a3^2).
With H = B/(2T) and sigma = A/(B T):  a1 = c (1 + a3), c = (H - 1)/(H + 1), and with
P = (4 sigma/pi)(1 - c^2) + c^2:  (P + 3) a3^2 + 2 P a3 + (P - 1) = 0,
a3 = (-P + sqrt(3 - 2 P)) / (P + 3)   (the root giving the circle a1 = a3 = 0 at H = 1,
sigma = pi/4; Journee's C1 = P + 3).

Every Lewis form meets the waterline vertically (dy/dtheta = 0 at theta = pi/2: wall-sided)
and crosses the centreplane horizontally. Box-like forms (sigma -> 1) with
a3 < -(1 - a1)/9 have a bottom that dips below the keel point off the centreline
(`LewisFit.max_depth` > T); they are admissible (the classic Lewis practice) but fit a box
poorly, which `lewis_deviation` measures and compute_sections(method="auto") uses.

Admissibility (a fit is refused with a reason):
  * no real root (3 - 2P < 0: sigma too large for this H),
  * the map is not conformal in |zeta| > 1 (a root of zeta^4 + a1 zeta^2 - 3 a3 outside the
    unit circle: the contour loops / is non-injective),
  * the contour leaves the quadrant y >= 0, z >= 0 (crosses the centreplane or rises above
    the waterline: re-entrant),
  * the quarter contour intersects itself.
The admissible region found this way agrees with Journee's published bounds
3pi/32 (2 - 1/H) <= sigma <= pi/32 (10 + H + 1/H) for H >= 1 (2 - H for H < 1) where those
bounds bite (see tests). Limits: H = 1, sigma = pi/4 is the half-immersed circle; T -> 0 or
B -> 0 are the flat plates (a1 = +1 / -1), which are degenerate (no fit; dry or plate).

Closed forms (rho = water density; per unit length, the half-section in the free surface):
  * heave, omega -> inf (phi = 0 on the free surface = rigid double body translating
    normal to the surface): a33_inf = (rho pi/2) M^2 [(1 + a1)^2 + 3 a3^2]
    (Landweber & Macagno 1957; C33 = a33/(rho pi B^2/8) = 1 for the circle),
  * roll about O1, omega -> inf (rigid double-body rotation also has phi = 0 on the
    surface): a44_inf = rho pi M^4 [a1^2 (1 + a3)^2 + 2 a3^2],
  * sway, omega -> 0 (d phi/dz = 0 on the surface = rigid double body translating along the
    surface): a22_0 = (rho pi/2) M^2 [(1 - a1)^2 + 3 a3^2].
The sway infinite-frequency limit has no such closed form (the image half sways the other
way); the multipole module computes it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LewisFit:
    """Result of fitting a Lewis form to (B, T, sigma); coefficients only if `valid`."""

    beam: float
    draft: float
    sigma: float
    a1: float
    a3: float
    scale: float  # M, m
    valid: bool
    reason: str  # "" when valid

    @property
    def half_beam_draft_ratio(self) -> float:
        """H = B/(2T)."""
        return self.beam / (2.0 * self.draft)

    @property
    def max_depth(self) -> float:
        """Deepest point of the contour, m: = draft unless the bottom dips below the keel
        point off the centreline (box-like forms with a3 < -(1 - a1)/9)."""
        _, z = self.contour(np.linspace(0.0, 0.5 * math.pi, 721))
        return float(z.max())

    def contour(self, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(y, z) of the contour at mapping angles theta (rad; 0 keel, pi/2 waterline), m."""
        w = mapping(np.exp(1j * np.asarray(theta)), self.a1, self.a3, self.scale)
        return w.imag, w.real


def mapping(zeta: np.ndarray, a1: float, a3: float, scale: float) -> np.ndarray:
    """w = z + i y = M (zeta - a1/zeta + a3/zeta^3)."""
    return scale * (zeta - a1 / zeta + a3 / zeta**3)


def mapping_derivative(zeta: np.ndarray, a1: float, a3: float, scale: float) -> np.ndarray:
    """dw/dzeta = M (1 + a1/zeta^2 - 3 a3/zeta^4)."""
    return scale * (1.0 + a1 / zeta**2 - 3.0 * a3 / zeta**4)


def journee_sigma_bounds(h: float) -> tuple[float, float]:
    """Journee's (1992) published admissible range of sigma for H = B/(2T)."""
    lo = 3.0 * math.pi / 32.0 * (2.0 - (1.0 / h if h >= 1.0 else h))
    hi = math.pi / 32.0 * (10.0 + h + 1.0 / h)
    return lo, hi


def _segments_intersect(y: np.ndarray, z: np.ndarray) -> bool:
    """True if the open polyline (y, z) intersects itself (non-adjacent segments)."""
    p = np.stack([y, z], axis=1)
    a, b = p[:-1], p[1:]
    n = len(a)
    d = b - a

    def cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]

    ai, di = a[:, None, :], d[:, None, :]
    aj, dj = a[None, :, :], d[None, :, :]
    den = cross(di, dj)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = cross(aj - ai, dj) / den
        s = cross(aj - ai, di) / den
    hit = (den != 0) & (t > 1e-9) & (t < 1 - 1e-9) & (s > 1e-9) & (s < 1 - 1e-9)
    idx = np.arange(n)
    hit &= np.abs(idx[:, None] - idx[None, :]) > 1
    return bool(hit.any())


def fit_lewis(beam: float, draft: float, sigma: float) -> LewisFit:
    """Fit a Lewis form to waterline beam B (m), draft T (m) and sigma = A/(B T).

    Never raises for a geometrically impossible fit: returns valid=False with the reason.
    """
    nan = float("nan")

    def refuse(reason: str, a1: float = nan, a3: float = nan, m: float = nan) -> LewisFit:
        return LewisFit(beam, draft, sigma, a1, a3, m, False, reason)

    if not (beam > 0.0 and draft > 0.0):
        return refuse(f"beam {beam} and draft {draft} must both be > 0 for a Lewis form")
    if not (0.0 < sigma <= 1.0):
        return refuse(f"area coefficient sigma = {sigma:.4f} outside (0, 1]")
    h = beam / (2.0 * draft)
    c = (h - 1.0) / (h + 1.0)
    p = 4.0 * sigma / math.pi * (1.0 - c * c) + c * c
    disc = 3.0 - 2.0 * p
    if disc < 0.0:
        return refuse(f"no real Lewis form: sigma = {sigma:.4f} too large for B/2T = {h:.4f}")
    a3 = (-p + math.sqrt(disc)) / (p + 3.0)
    a1 = c * (1.0 + a3)
    m = beam / (2.0 * (1.0 + a1 + a3))
    # conformal in |zeta| > 1: roots s = zeta^2 of s^2 + a1 s - 3 a3 inside the unit circle
    roots = np.roots([1.0, a1, -3.0 * a3])
    if np.max(np.abs(roots)) > 1.0 + 1e-9:
        return refuse(
            f"Lewis map not conformal outside the unit circle (B/2T = {h:.4f}, "
            f"sigma = {sigma:.4f}, a1 = {a1:.4f}, a3 = {a3:.4f}): the contour loops",
            a1, a3, m)
    theta = np.linspace(0.0, 0.5 * math.pi, 721)
    w = mapping(np.exp(1j * theta), a1, a3, m)
    y, z = w.imag, w.real
    tol = 1e-9 * max(beam, draft)
    if np.min(y) < -tol:
        return refuse(
            f"re-entrant Lewis form (B/2T = {h:.4f}, sigma = {sigma:.4f}): the contour "
            "crosses the centreplane", a1, a3, m)
    if np.min(z) < -tol:
        return refuse(
            f"re-entrant Lewis form (B/2T = {h:.4f}, sigma = {sigma:.4f}): the contour "
            "rises above the waterline", a1, a3, m)
    if _segments_intersect(y[::6], z[::6]):     # 121 points: O(n^2) pair test
        return refuse(
            f"Lewis contour intersects itself (B/2T = {h:.4f}, sigma = {sigma:.4f})",
            a1, a3, m)
    return LewisFit(beam, draft, sigma, a1, a3, m, True, "")


def heave_added_mass_inf(fit: LewisFit, rho: float) -> float:
    """a33 at omega -> inf, kg/m (Landweber & Macagno closed form)."""
    return 0.5 * rho * math.pi * fit.scale**2 * ((1.0 + fit.a1) ** 2 + 3.0 * fit.a3**2)


def sway_added_mass_zero(fit: LewisFit, rho: float) -> float:
    """a22 at omega -> 0 (rigid-wall free surface, double body), kg/m."""
    return 0.5 * rho * math.pi * fit.scale**2 * ((1.0 - fit.a1) ** 2 + 3.0 * fit.a3**2)


def roll_added_inertia_inf(fit: LewisFit, rho: float) -> float:
    """a44 about O1 at omega -> inf, kg m^2/m (rigid double-body rotation)."""
    a1, a3 = fit.a1, fit.a3
    return rho * math.pi * fit.scale**4 * (a1**2 * (1.0 + a3) ** 2 + 2.0 * a3**2)


def lewis_deviation(fit: LewisFit, y: np.ndarray, z: np.ndarray, n: int = 200) -> float:
    """Largest distance between the Lewis contour and the polyline (y, z) (keel on the
    centreplane -> waterline), both ways, over max(B/2, T): how well the form fits."""
    seg = np.hypot(np.diff(y), np.diff(z))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    t = np.linspace(0.0, s[-1], n)
    p = np.interp(t, s, z) + 1j * np.interp(t, s, y)
    ly, lz = fit.contour(np.linspace(0.0, 0.5 * math.pi, n))
    q = lz + 1j * ly
    d = np.abs(p[:, None] - q[None, :])
    return float(max(d.min(axis=1).max(), d.min(axis=0).max()) / max(0.5 * fit.beam,
                                                                      fit.draft))
