"""Sectional tables of the nonlinear model: geometry and added mass against the local immersion.

For every station x_i of the hull and a grid of local immersions h (m, + = deeper: the local
water surface is h above the design waterline, measured along the section's z axis; the keel
emerges at h = -draft_i, the deck edge goes under at h = freeboard_i) the tables hold, exactly
for the polygon of the section (starboard offsets mirrored):

* Q(h) = int_{-inf}^{h} A(s) ds = h A(h) + S(h)   (m^3 per m: the "volume function")
  with A(h) the wetted area below the local surface and S(h) = int int z dA its first moment
  about the design waterline (z down). The model uses the cubic spline of Q and DERIVES
  A = Q', S = Q - h Q' and the waterline width b = Q'', so that dS/dh = -h dA/dh holds exactly:
  the buoyancy force and moment are then exactly the gradient of a potential (energy
  conservation, and a symmetric restoring Jacobian). Q is C2 (b is continuous, piecewise
  linear between knots, as it is for a polyline section). Beyond the top of the grid the
  section is fully submerged and Q is continued linearly (A constant, b = 0); below the
  bottom it is dry (Q = A = S = 0).
* moments M_n(h) = int int (z / z_scale)^n dA, n = 0..N (for the depth attenuation of the
  Froude-Krylov pressure, see model.py), cubic splines.
* b_exact(h): the exact wetted width 2 y(-h) (for checks; the model uses Q'').
* a33_inf(h): the infinite-frequency (Lewis / close-fit, "reflected body") heave added mass
  per unit length of the section clipped at h, from `seakeep_model.sections` (method "auto"),
  on a coarser grid; held at the deck value above the deck (the sections module has no
  fully submerged sections); zero for a dry section (bow emergence).
* a33(omega), b33(omega) at the design waterline on a frequency grid (zero speed), used to
  scale the immersion-dependent a33_inf to the representative frequency (model.py).

A flat-bottomed section has an added mass that jumps from 0 to the flat-plate value
rho pi b^2 / 8 at emergence; the spline spreads that jump over one coarse grid interval
(the physical slamming impulse becomes a large finite force over that interval).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.hull.section import clip_polygon
from seakeep_model.strip.ship import station_weights

N_MOMENTS = 14  # series order of the Froude-Krylov depth attenuation (error < 1e-6 for k z < 2.5)
_GL_T, _GL_W = np.polynomial.legendre.leggauss(9)  # exact for degree <= 17 along an edge
_GL_T = 0.5 * (_GL_T + 1.0)
_GL_W = 0.5 * _GL_W


def polygon_moments(py: np.ndarray, pz: np.ndarray, n_max: int, scale: float) -> np.ndarray:
    """int int (z/scale)^n dy dz, n = 0..n_max, over a closed polygon (either orientation).

    Green's theorem: int int f(z) dA = -oint F(z) dy with F' = f, F = scale (z/scale)^(n+1)
    / (n+1); each edge by Gauss-Legendre (exact for n_max <= 16). Sign fixed by the area.
    """
    if py.size < 3:
        return np.zeros(n_max + 1)
    y1, z1 = np.roll(py, -1), np.roll(pz, -1)
    dy = y1 - py
    zq = (pz[:, None] + _GL_T[None, :] * (z1 - pz)[:, None]) / scale     # (E, G)
    n = np.arange(n_max + 1)
    f = zq[None, :, :] ** (n[:, None, None] + 1) / (n[:, None, None] + 1)  # (N, E, G)
    m = -scale * np.einsum("neg,g,e->n", f, _GL_W, dy)
    return m * (1.0 if m[0] >= 0 else -1.0)


@dataclass(frozen=True)
class ImmersionTables:
    """Sectional tables against the local immersion (see the module docstring). SI.

    x, weights: (S,) stations and their quadrature weights (Simpson as the hydrostatics);
    draft, deck: (S,) keel depth and deck-edge height above the design waterline;
    h: (H,) fine immersion grid; q: (S, H) volume function; moments: (S, N+1, H);
    b_exact: (S, H); z_scale: m; a_full: (S,) fully submerged area;
    h_am: (Ha,) coarse grid; a33_inf: (S, Ha) kg/m; omega: (W,) rad/s;
    a33, b33: (S, W) at the design waterline; a22, a24, a44: (S, W) for the roll inertia.
    """

    x: np.ndarray
    weights: np.ndarray
    draft: np.ndarray
    deck: np.ndarray
    h: np.ndarray
    q: np.ndarray
    moments: np.ndarray
    b_exact: np.ndarray
    z_scale: float
    a_full: np.ndarray
    h_am: np.ndarray
    a33_inf: np.ndarray
    omega: np.ndarray
    a33: np.ndarray
    b33: np.ndarray
    a22: np.ndarray
    a24: np.ndarray
    a44: np.ndarray

    @property
    def a33_inf0(self) -> np.ndarray:
        """(S,) a33_inf at the design waterline (h = 0 is a knot of h_am)."""
        return self.a33_inf[:, int(np.argmin(np.abs(self.h_am)))]


def _grid(lo: float, hi: float, step: float) -> np.ndarray:
    """Uniform grid with step `step` containing 0 and covering [lo, hi]."""
    n_lo, n_hi = int(math.ceil(-lo / step)), int(math.ceil(hi / step))
    return step * np.arange(-n_lo, n_hi + 1, dtype=float)


def build_tables(hull, n_fine: int = 48, n_coarse: int = 14, n_omega: int = 40,
                 sections_method: str = "auto") -> ImmersionTables:
    """ImmersionTables of a Hull: fine grid step T/n_fine, added-mass grid step T/n_coarse,
    frequencies geometric over sqrt(g/L) [0.3, 8] (n_omega); sections_method as in
    `seakeep_model.sections.compute_sections` ("lewis" is fast, "auto" may use close-fit)."""
    from seakeep_model.sections import compute_sections

    secs = tuple(hull.sections)
    if len(secs) < 3:
        raise SeakeepError("nonlinear model: the hull needs at least 3 sections")
    x = np.array([s.x for s in secs])
    draft = np.array([max(float(s.z[0]), 0.0) for s in secs])
    deck = np.array([-float(s.z[-1]) for s in secs])
    t_max = float(draft.max())
    if t_max <= 0:
        raise SeakeepError("nonlinear model: no section reaches below the waterline")
    z_scale = float(max(max(np.max(np.abs(s.z)) for s in secs), 1e-9))
    top = float(deck.max())
    h = _grid(-(t_max + 0.25 * t_max), top + 0.5 * t_max, t_max / n_fine)
    n_st, n_h = len(secs), len(h)
    q = np.zeros((n_st, n_h))
    mom = np.zeros((n_st, N_MOMENTS + 1, n_h))
    b_ex = np.zeros((n_st, n_h))
    a_full = np.zeros(n_st)
    for i, s in enumerate(secs):
        py, pz = s.polygon()
        a_full[i] = polygon_moments(py, pz, 0, z_scale)[0]
        for j, hj in enumerate(h):
            qy, qz = clip_polygon(py, pz, 0.0, 1.0, -hj)   # wet where z >= -h
            m = polygon_moments(qy, qz, N_MOMENTS, z_scale)
            mom[i, :, j] = m
            q[i, j] = hj * m[0] + z_scale * m[1]
            b_ex[i, j] = 2.0 * s.half_breadth(-hj)
    h_am = _grid(-(t_max + 0.25 * t_max), top + 0.5 * t_max, t_max / n_coarse)
    a_inf = np.zeros((n_st, len(h_am)))
    for j, hj in enumerate(h_am):
        clipped = [s.submerged(-min(hj, deck[i] - 1e-6 * t_max)) for i, s in enumerate(secs)]
        wet = [i for i, c in enumerate(clipped) if c.y.size >= 2 and c.area > 0 and c.beam > 0]
        if wet:
            coef = compute_sections([clipped[i] for i in wet], np.array([1.0]), rho=hull.rho,
                                    g=hull.g, method=sections_method)
            a_inf[wet, j] = coef.a33_inf
    omega = math.sqrt(hull.g / hull.length) * np.geomspace(0.3, 8.0, n_omega)
    coef = compute_sections(secs, omega, rho=hull.rho, g=hull.g, method=sections_method)
    return ImmersionTables(
        x=x, weights=station_weights(x), draft=draft, deck=deck, h=h, q=q, moments=mom,
        b_exact=b_ex, z_scale=z_scale, a_full=a_full, h_am=h_am, a33_inf=a_inf,
        omega=omega, a33=np.asarray(coef.a33), b33=np.asarray(coef.b33),
        a22=np.asarray(coef.a22), a24=np.asarray(coef.a24), a44=np.asarray(coef.a44))
