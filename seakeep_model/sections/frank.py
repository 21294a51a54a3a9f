"""Close-fit (Frank 1967 pulsating source) method for arbitrary sections, deep water.

Conventions as multipole.py: w = z + i y (z down, y starboard), time e^{+i omega t},
K = omega^2/g; a_ij - i b_ij/omega = -rho * integral(phi_j n_i ds), F_i = -a_ij x_j'' - ...,
n2 = n_y, n3 = n_z, n4 = y n_z - z n_y about O1 (body-axis signs; compute_sections converts
the coupling to Tasai's sign).

Method. The wetted starboard contour (keel -> waterline) is cut into straight panels of
constant source strength; the port half is the mirror image, with equal (heave) or opposite
(sway, roll) strengths. The outgoing free-surface Green function for a source at w0:

    G = ln|w - w0| - ln|w + conj(w0)| - 2 Re F(w + conj(w0)) + 2 pi i Re e^{-K (w + conj(w0))}

(F the PV wave integral of free_surface.py, closed form with the complex E1). Every term is
integrated over a panel in closed form (s ln s - s for the logs, the antiderivative
A = -(F + ln u)/K for F, the exponential exactly), and so are their normal derivatives; the
self-induced normal velocity is +pi (fluid side). Neumann conditions at the panel midpoints,
forces by the midpoint rule. Far field: the radiated-wave amplitude ratio per unit motion.
Panels are cosine-spaced in arc length between the corners of the offsets (kept as
vertices). The error of this constant-strength scheme is ~ c/N, so results are Richardson-
extrapolated from N = 60 and N/2 panels (0.05-0.6 % from the multipoles on Lewis shapes).

Irregular frequencies. A plain source distribution fails where the interior (sloshing-type)
problem of the section has an eigenfrequency; for a rectangle B x T these are
K_n = (n pi/B) coth(n pi T/B), n odd for heave, n even for sway/roll (the first at
K B/2 = pi/2 coth(pi T/B)); a section inside its B x T box has its irregular wavenumbers at
or above the rectangle's (`irregular_wavenumbers`; measured: half-immersed circle heave
K R = 1.83 against the estimate 1.71, sway 3.26 against 3.15; rectangles on the estimate).
They are REMOVED by a partial waterline lid (after Ohmatsu 1975): extra constant-strength
source panels on the interior waterline over |y| < LID_SPAN B/2 with phi = 0 at their
midpoints. The exterior solution is unchanged; the augmented interior problem has Dirichlet
conditions on the body and most of the lid, which removes the eigenvalues in the practical
range (tested up to K B/2 = 6: no condition-number spikes, coefficients within 2 % of the
multipoles through the plain method's irregular frequencies). A lid reaching the hull
(span 1) spoils the accuracy near the waterline corner (5-10 % at 40 panels), hence the
span 0.7. `lid=False` gives the plain Frank method (tests, comparison).
Cost: about 10-15 ms per frequency (60 + 30 panels, scipy exp1 on ~3e4 complex points);
more than 48 frequencies are solved at 48 and spline-interpolated (see solve_frank), so a
section at 200 frequencies costs about 0.5 s.
omega -> inf: the same panels with G = ln|w - w0| - ln|w + conj(w0)| (phi = 0 on the surface).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from ..errors import SeakeepError
from .free_surface import pv_wave_integral

N_PANELS = 60
N_FREQ_DIRECT = 48
LID_SPAN = 0.7    # fraction of the half beam covered by the lid
LID_PANELS = (4, 16)   # lid panel count: about the body panel length, within these bounds


@dataclass(frozen=True)
class FrankResult:
    """Sectional coefficients by the close-fit method over frequency (SI, per unit length)."""

    omega: np.ndarray
    a33: np.ndarray
    b33: np.ndarray
    a22: np.ndarray
    b22: np.ndarray
    a42: np.ndarray  # roll moment about O1 per unit sway acceleration (body-axis sign)
    b42: np.ndarray
    a24: np.ndarray  # sway force per unit roll acceleration (body-axis sign)
    b24: np.ndarray
    a44: np.ndarray
    b44: np.ndarray
    heave_wave_ratio: np.ndarray
    sway_wave_ratio: np.ndarray
    condition: np.ndarray  # (W, 2) condition numbers of the heave / sway systems


@dataclass(frozen=True)
class FrankInfinite:
    """omega -> inf limits (phi = 0 on the free surface), about O1, body-axis sign."""

    a33: float
    a22: float
    a42: float
    a44: float


def irregular_wavenumbers(beam: float, draft: float, n_max: int = 4) -> np.ndarray:
    """Rectangle estimate K_n = (n pi/B) coth(n pi T/B), n = 1..n_max (1/m).

    Odd n are symmetric (heave) modes, even n antisymmetric (sway/roll). For a section that
    fits in its B x T box this is a lower bound of its irregular wavenumbers.
    """
    n = np.arange(1, n_max + 1)
    return n * np.pi / beam / np.tanh(n * np.pi * draft / beam)


def wetted_contour(y: np.ndarray, z: np.ndarray, index: int | None = None
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Starboard wetted contour from the keel on the centreplane up to the waterline (z = 0).

    y >= 0 half-breadths and z (down +, strictly decreasing) from the keel up; the part above
    z = 0 is cut off at the interpolated waterline point, and a centreplane point is added at
    the keel if the offsets start off the centreline (flat bottom).
    """
    where = f"section {index}: " if index is not None else ""
    y, z = np.asarray(y, dtype=float), np.asarray(z, dtype=float)
    if np.any(np.diff(z) >= 0.0):
        raise SeakeepError(f"{where}offsets z must be strictly decreasing (keel first)")
    if z[0] <= 0.0 or z[-1] > 0.0:
        raise SeakeepError(f"{where}offsets must span the waterline (keel below z = 0)")
    k = int(np.searchsorted(-z, 0.0))          # first index with z <= 0
    yw = float(np.interp(0.0, [-z[k - 1], -z[k]], [y[k - 1], y[k]]))
    ys = np.concatenate([y[:k], [yw]])
    zs = np.concatenate([z[:k], [0.0]])
    if ys[0] > 0.0:
        ys = np.concatenate([[0.0], ys])
        zs = np.concatenate([[zs[0]], zs])
    if yw <= 0.0:
        raise SeakeepError(f"{where}zero waterline beam: no close-fit solution")
    if np.any((ys[1:-1] <= 0.0) & (ys[:-2] <= 0.0)):
        raise SeakeepError(f"{where}zero-thickness centreplane appendage (several offsets at "
                           "y = 0): give it a thickness or leave it out")
    return ys, zs


def _panelize(y: np.ndarray, z: np.ndarray, n: int) -> np.ndarray:
    """Vertices (n+1,) w = z + i y on the contour, cosine-spaced in arc length (keel->wl).

    Corners of the offsets are kept as vertices so that chines are resolved.
    """
    seg = np.hypot(np.diff(y), np.diff(z))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    # corners: direction change over 20 degrees
    d = np.angle(np.diff(z) + 1j * np.diff(y))
    turn = np.abs(np.angle(np.exp(1j * np.diff(d))))
    corners = s[1:-1][turn > np.radians(20.0)]
    knots = np.concatenate([[0.0], corners, [s[-1]]])
    pieces = []
    for a, b in zip(knots[:-1], knots[1:], strict=True):
        m = max(2, int(round(n * (b - a) / s[-1])))
        t = 0.5 * (1.0 - np.cos(np.linspace(0.0, np.pi, m + 1)))
        pieces.append(a + (b - a) * t[:-1])
    sv = np.concatenate(pieces + [[s[-1]]])
    return np.interp(sv, s, z) + 1j * np.interp(sv, s, y)


def _log_pot(w: np.ndarray, va: np.ndarray, vb: np.ndarray) -> np.ndarray:
    """integral_0^1 ln|w - w0(t)| dt, w0 = va + t (vb - va); (F, P) real."""
    d = (vb - va)[None, :]
    s0 = (w[:, None] - va[None, :]) / d

    def g(s: np.ndarray) -> np.ndarray:
        with np.errstate(divide="ignore", invalid="ignore"):
            r = s * np.log(s) - s
        return np.where(s == 0.0, 0.0, r)

    return np.log(np.abs(d)) + (g(s0) - g(s0 - 1.0)).real


def _log_dw(w: np.ndarray, va: np.ndarray, vb: np.ndarray) -> np.ndarray:
    """d/dw of integral_0^1 ln(w - w0(t)) dt = ln(s0/(s0 - 1))/(vb - va); (F, P) complex."""
    d = (vb - va)[None, :]
    s0 = (w[:, None] - va[None, :]) / d
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.log(s0 / (s0 - 1.0)) / d


def _chain_terms(w: np.ndarray, n_field: np.ndarray, verts: np.ndarray, k: np.ndarray,
                 on_surface: bool, self_diag: int | None) -> tuple[np.ndarray, np.ndarray]:
    """Potential and scaled normal derivative (W, F, P) at field points w from a panel chain.

    Values per unit source strength: integral over each panel of G ds and of dG/dn ds, with
    n_field = n_z + i n_y at the field points (any value where only the potential is used).
    self_diag: if given, field points self_diag + j lie at the midpoint of panel j
    (self-induced normal velocity +pi, fluid side).
    """
    va, vb = verts[:-1], verts[1:]
    length = np.abs(vb - va)
    cb = np.conj(vb - va)[None, None, :]                        # conj(Delta)
    kk = k[:, None, None]
    u = w[:, None] + np.conj(verts)[None, :]                   # (F, P+1)
    f = pv_wave_integral(u[None], kk)                          # (W, F, P+1)
    a = -(f + np.log(u)[None]) / kk                            # antiderivative of F
    e = np.exp(-kk * u[None])
    de = e[..., 1:] - e[..., :-1]
    nf = n_field[None, :, None]
    pot = (-2.0 * ((a[..., 1:] - a[..., :-1]) / cb).real
           + 1j * (2.0 * np.pi) * (-de / (kk * cb)).real)
    dn = (-2.0 * ((f[..., 1:] - f[..., :-1]) / cb * nf).real
          + 1j * (2.0 * np.pi) * (de / cb * nf).real)
    if not on_surface:
        pot_log, dn_log = _log_terms(w, n_field, verts, self_diag)
        pot = pot + pot_log[None]
        dn = dn + dn_log[None]
    return pot * length[None, None, :], dn * length[None, None, :]


def _log_terms(w: np.ndarray, n_field: np.ndarray, verts: np.ndarray, self_diag: int | None
               ) -> tuple[np.ndarray, np.ndarray]:
    """ln|w - w0| - ln|w + conj(w0)| integrated over each panel (per unit length of the
    parameter t in [0, 1]): potential and normal derivative, (F, P) real."""
    va, vb = verts[:-1], verts[1:]
    length = np.abs(vb - va)
    pot = _log_pot(w, va, vb) - _log_pot(-np.conj(w), va, vb)
    s1 = (w[:, None] + np.conj(va)[None, :]) / np.conj(vb - va)[None, :]
    img = np.log((s1 + 1.0) / s1) / np.conj(vb - va)[None, :]
    direct = (_log_dw(w, va, vb) * n_field[:, None]).real
    if self_diag is not None:
        j = np.arange(va.size)
        direct[self_diag + j, j] = np.pi / length
    return pot, direct - (img * n_field[:, None]).real


@dataclass(frozen=True)
class _Geometry:
    verts: np.ndarray      # body vertices keel -> waterline
    mid: np.ndarray        # (N,) panel midpoints
    length: np.ndarray
    normal: np.ndarray     # n_z + i n_y, out of the body
    lid: np.ndarray        # lid vertices (M+1,) on z = 0 (centre -> waterline)
    lid_mid: np.ndarray
    n_i: dict[int, np.ndarray]


def _geometry(y: np.ndarray, z: np.ndarray, n_panels: int) -> _Geometry:
    verts = _panelize(y, z, n_panels)
    mid = 0.5 * (verts[:-1] + verts[1:])
    d = np.diff(verts)
    length = np.abs(d)
    normal = -1j * d / length
    half_beam = float(verts[-1].imag)
    m = int(np.clip(round(LID_SPAN * half_beam / np.mean(length)), *LID_PANELS))
    t = np.linspace(0.0, 1.0, m + 1)
    lid = 1j * half_beam * LID_SPAN * t
    lid_mid = 0.5 * (lid[:-1] + lid[1:])
    n_i = {2: normal.imag, 3: normal.real, 4: mid.imag * normal.real - mid.real * normal.imag}
    return _Geometry(verts, mid, length, normal, lid, lid_mid, n_i)


_FIELDS = ("a33", "b33", "a22", "b22", "a42", "b42", "a24", "b24", "a44", "b44",
           "heave_wave_ratio", "sway_wave_ratio")


def solve_frank(y: np.ndarray, z: np.ndarray, omega: np.ndarray, rho: float, g: float,
                n_panels: int = N_PANELS, lid: bool = True,
                max_direct: int | None = N_FREQ_DIRECT,
                richardson: bool = True) -> FrankResult:
    """Added mass and damping of the wetted contour (y, z) (from wetted_contour) over omega.

    richardson: the constant-strength panel error is ~ c/N (measured), so the result is the
    extrapolation 2 F(N) - F(N/2) (cost +25 %): against the multipoles on Lewis shapes the
    error drops from 0.5-1.5 % to 0.05-0.6 % at N = 60 (boxes: 0.3-1 % -> 0.1-0.35 %).
    With more than `max_direct` frequencies (and the lid on, so that the curves are smooth)
    the panels are solved at max_direct frequencies geometrically spaced over the range and
    every coefficient is interpolated by a cubic spline in ln omega (measured error below
    0.02 % of each coefficient's range for 48 nodes over omega^2 B/2g = 0.005-5).
    max_direct=None solves at every frequency.
    """
    omega = np.asarray(omega, dtype=float)
    if lid and max_direct is not None and omega.size > max_direct:
        return _interpolated(y, z, omega, rho, g, n_panels, max_direct, richardson)
    fine = _solve_panels(y, z, omega, rho, g, n_panels, lid)
    if not richardson:
        return fine
    coarse = _solve_panels(y, z, omega, rho, g, max(n_panels // 2, 4), lid)
    fields = {name: 2.0 * getattr(fine, name) - getattr(coarse, name) for name in _FIELDS}
    return FrankResult(omega=omega, condition=fine.condition, **fields)


def _solve_panels(y: np.ndarray, z: np.ndarray, omega: np.ndarray, rho: float, g: float,
                  n_panels: int, lid: bool) -> FrankResult:
    """One panel solution (no extrapolation, no interpolation)."""
    k = omega**2 / g
    geo = _geometry(y, z, n_panels)
    nb = geo.mid.size

    nl = geo.lid_mid.size if lid else 0
    fields = np.concatenate([geo.mid, geo.lid_mid[:nl]])
    nfield = np.concatenate([geo.normal, np.ones(nl, dtype=complex)])
    chains = [_chain_terms(fields, nfield, geo.verts, k, False, 0),
              _chain_terms(fields, nfield, np.conj(geo.verts), k, False, None)]
    if lid:
        chains += [_chain_terms(fields, nfield, geo.lid, k, True, None),
                   _chain_terms(fields, nfield, np.conj(geo.lid), k, True, None)]
    results = {}
    conds = []
    for sign, keys in ((1.0, (3,)), (-1.0, (2, 4))):
        pot = np.concatenate([chains[c][0] + sign * chains[c + 1][0]
                              for c in range(0, len(chains), 2)], axis=2)
        dn = np.concatenate([chains[c][1] + sign * chains[c + 1][1]
                             for c in range(0, len(chains), 2)], axis=2)
        # rows: Neumann at body midpoints, phi = 0 at lid midpoints
        mat = np.concatenate([dn[:, :nb], pot[:, nb:]], axis=1)
        rhs = np.zeros((mat.shape[1], len(keys)), dtype=complex)
        for j, key in enumerate(keys):
            rhs[:nb, j] = geo.n_i[key]
        sig = np.linalg.solve(mat, np.broadcast_to(rhs, (k.size,) + rhs.shape))
        conds.append(np.linalg.cond(mat, p=1))
        # einsum, not batched @ (BLAS threading overhead on small blocks)
        phi = np.einsum("wnm,wmr->wnr", pot[:, :nb], sig)        # (W, N, r) on the body
        far = np.einsum("wom,wmr->wor", _far_field(geo, k, sign, lid), sig)   # (W, 1, r)
        for j, key in enumerate(keys):
            for i in keys:
                f = -2.0 * rho * np.sum(phi[:, :, j] * (geo.n_i[i] * geo.length)[None], axis=1)
                results[(i, key)] = (f.real, -omega * f.imag)
            results[("far", key)] = k * np.abs(far[:, 0, j])
    return FrankResult(
        omega=omega, a33=results[(3, 3)][0], b33=results[(3, 3)][1],
        a22=results[(2, 2)][0], b22=results[(2, 2)][1],
        a42=results[(4, 2)][0], b42=results[(4, 2)][1],
        a24=results[(2, 4)][0], b24=results[(2, 4)][1],
        a44=results[(4, 4)][0], b44=results[(4, 4)][1],
        heave_wave_ratio=results[("far", 3)], sway_wave_ratio=results[("far", 2)],
        condition=np.stack(conds, axis=1))


def _interpolated(y: np.ndarray, z: np.ndarray, omega: np.ndarray, rho: float, g: float,
                  n_panels: int, n_nodes: int, richardson: bool) -> FrankResult:
    lo, hi = float(omega.min()), float(omega.max())
    nodes = np.geomspace(lo, hi, n_nodes)
    r = solve_frank(y, z, nodes, rho, g, n_panels, True, None, richardson)
    x, xq = np.log(nodes), np.log(omega)
    fields = {}
    for name in (*_FIELDS, "condition"):
        fields[name] = CubicSpline(x, getattr(r, name), axis=0)(xq)
    return FrankResult(omega=omega, **fields)


def _far_field(geo: _Geometry, k: np.ndarray, sign: float, lid: bool) -> np.ndarray:
    """(W, 1, N[+M]) amplitude of e^{-Kz - iKy} far to starboard per unit panel strength."""

    def chain(verts: np.ndarray) -> np.ndarray:
        va, vb = verts[:-1], verts[1:]
        cb = np.conj(vb - va)[None, :]
        kk = k[:, None]
        e = (np.exp(-kk * np.conj(va)[None]) - np.exp(-kk * np.conj(vb)[None])) / (kk * cb)
        return 2j * np.pi * e * np.abs(vb - va)[None, :]

    cols = [chain(geo.verts) + sign * chain(np.conj(geo.verts))]
    if lid:
        cols.append(chain(geo.lid) + sign * chain(np.conj(geo.lid)))
    return np.concatenate(cols, axis=1)[:, None, :]


def solve_frank_infinite(y: np.ndarray, z: np.ndarray, rho: float,
                         n_panels: int = N_PANELS, richardson: bool = True) -> FrankInfinite:
    """omega -> inf added masses by the close-fit panels (phi = 0 on the free surface),
    Richardson-extrapolated from N and N/2 panels like solve_frank."""
    fine = _infinite_panels(y, z, rho, n_panels)
    if not richardson:
        return fine
    coarse = _infinite_panels(y, z, rho, max(n_panels // 2, 4))
    return FrankInfinite(**{name: 2.0 * getattr(fine, name) - getattr(coarse, name)
                            for name in ("a33", "a22", "a42", "a44")})


def _infinite_panels(y: np.ndarray, z: np.ndarray, rho: float, n_panels: int
                     ) -> FrankInfinite:
    geo = _geometry(y, z, n_panels)
    length = geo.length[None, :]
    pot_b, dn_b = (x * length for x in _log_terms(geo.mid, geo.normal, geo.verts, 0))
    pot_m, dn_m = (x * length for x in _log_terms(geo.mid, geo.normal, np.conj(geo.verts),
                                                   None))
    out = {}
    for sign, keys in ((1.0, (3,)), (-1.0, (2, 4))):
        rhs = np.stack([geo.n_i[i] for i in keys], axis=1)
        sig = np.linalg.solve(dn_b + sign * dn_m, rhs)
        phi = (pot_b + sign * pot_m) @ sig
        for j, key in enumerate(keys):
            for i in keys:
                out[(i, key)] = -2.0 * rho * float(np.sum(phi[:, j] * geo.n_i[i] * geo.length))
    return FrankInfinite(a33=out[(3, 3)], a22=out[(2, 2)], a42=out[(4, 2)], a44=out[(4, 4)])
