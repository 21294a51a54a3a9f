"""Ursell-Tasai multipole solution for a Lewis section in deep water: heave, sway, roll.

Conventions: w = z + i y (z down, y starboard), mapping w = M (zeta - a1/zeta + a3/zeta^3)
(see lewis.py), time e^{+i omega t}, K = omega^2/g. A unit-velocity potential phi_j
(d phi_j/dn = n_j on the hull, n out of the body into the fluid; n2 = n_y, n3 = n_z,
n4 = y n_z - z n_y about O1, the waterline point on the centreplane) gives

    a_ij - i b_ij/omega = -rho * (integral over the wetted contour of phi_j n_i ds),

i.e. the hydrodynamic force F_i = -a_ij x_j'' - b_ij x_j' in body axes (x fwd, y stbd, z down;
roll positive starboard down). a42 = roll moment about O1 per unit sway acceleration with that
sign; the Tasai levers (from O1, downward positive: the depth at which the sway force acts)
are l_eta = -a42/a22 and l_w = -b42/b22 (minus because y is to starboard and z down).

Potentials (Ursell 1949 for heave; Tasai 1959/1961, de Jong, Vugts 1968 for sway/roll):
  heave  phi = s0 G0(w) + sum_m p_m Re[ zeta^{-2m} + K M sum_k e_k zeta^{-(2m-1+2k)}/(2m-1+2k) ]
  sway   phi = d0 D0(w) + sum_m q_m Im[ zeta^{-(2m+1)} + K M sum_k e_k zeta^{-(2m+2k)}/(2m+2k) ]
with e = (1, a1, -3 a3) (each multipole then satisfies K phi + phi_z = 0 on the free surface
exactly in the mapped plane, d phi/dxi + K |w'| phi = 0 on Re zeta = 0), G0 the outgoing
free-surface wave source at O1 and D0 = dG0/dy the outgoing horizontal wave dipole
(free_surface.py: PV integrals in closed form with the complex exponential integral E1,
scipy.special.exp1, branch-corrected). The complex strengths (s0, p) or (d0, q) are found by
least squares on the Neumann condition at collocation points equally spaced in the mapping
angle (all frequencies at once by a batched QR); the forces by Gauss-Legendre quadrature of
phi n ds in the mapping angle. The far field gives the radiated-wave amplitude ratios
(heave: abar = K pi |s0|, per unit heave amplitude). Limits omega -> inf (phi = 0 on the
free surface: basis Re zeta^{-(2m-1)}, Im zeta^{-2m}) are solved the same way.
No irregular frequencies (the multipoles are outside the body).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .free_surface import pv_wave_integral
from .lewis import LewisFit, mapping, mapping_derivative

N_MULTIPOLES = 12
N_COLLOCATION = 40
N_QUADRATURE = 48


@dataclass(frozen=True)
class MultipoleResult:
    """Sectional coefficients of one Lewis section over frequency (SI, per unit length)."""

    omega: np.ndarray
    a33: np.ndarray
    b33: np.ndarray
    a22: np.ndarray
    b22: np.ndarray
    a42: np.ndarray  # roll moment about O1 per unit sway acceleration (F4 = -a42 y'')
    b42: np.ndarray
    a24: np.ndarray  # sway force per unit roll acceleration (= a42 by symmetry)
    b24: np.ndarray
    a44: np.ndarray
    b44: np.ndarray
    heave_wave_ratio: np.ndarray  # radiated wave amplitude / heave amplitude
    sway_wave_ratio: np.ndarray  # radiated wave amplitude / sway amplitude
    residual: np.ndarray  # (W,) max relative rms residual of the Neumann fits


@dataclass(frozen=True)
class _Contour:
    zeta: np.ndarray
    w: np.ndarray
    zw: np.ndarray  # zeta w'(zeta) = |w'| (n_z + i n_y)
    normals: dict[int, np.ndarray]  # scaled n_i |w'|


def _contour(fit: LewisFit, theta: np.ndarray) -> _Contour:
    zeta = np.exp(1j * theta)
    w = mapping(zeta, fit.a1, fit.a3, fit.scale)
    zw = zeta * mapping_derivative(zeta, fit.a1, fit.a3, fit.scale)
    y, z = w.imag, w.real
    normals = {2: zw.imag, 3: zw.real, 4: y * zw.real - z * zw.imag}
    return _Contour(zeta, w, zw, normals)


def _collocation_angles(n: int) -> np.ndarray:
    return (np.arange(n) + 0.5) / n * 0.5 * np.pi


def _quadrature(n: int) -> tuple[np.ndarray, np.ndarray]:
    x, wts = np.polynomial.legendre.leggauss(n)
    return 0.25 * np.pi * (x + 1.0), 0.25 * np.pi * wts


def _multipole_parts(zeta: np.ndarray, fit: LewisFit, n_mult: int, symmetric: bool
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Multipoles at points zeta: phi = pot0 + K M pot1, |w'| dphi/dn = dn0 + K M dn1, (P, N)."""
    e = np.array([1.0, fit.a1, -3.0 * fit.a3])
    m = np.arange(1, n_mult + 1)
    main_pow = 2 * m if symmetric else 2 * m + 1                     # (N,)
    corr_pow = (2 * m - 1 if symmetric else 2 * m)[:, None] + 2 * np.arange(3)[None, :]
    zi = 1.0 / zeta[:, None]                                          # (P, 1)
    main = zi ** main_pow[None, :]                                    # (P, N)
    corr_terms = zi[:, :, None] ** corr_pow[None, :, :]               # (P, N, 3)
    corr_pot = np.sum(e * corr_terms / corr_pow[None], axis=2)        # (P, N)
    corr_dn = -np.sum(e * corr_terms, axis=2)                         # zeta d/dzeta
    main_dn = -main_pow[None, :] * main
    part = np.real if symmetric else np.imag
    return part(main), part(corr_pot), part(main_dn), part(corr_dn)


def _multipole_terms_inf(zeta: np.ndarray, n_mult: int, symmetric: bool
                         ) -> tuple[np.ndarray, np.ndarray]:
    """omega -> inf basis (phi = 0 on the free surface): Re z^-(2m-1) / Im z^-2m, (P, N)."""
    m = np.arange(1, n_mult + 1)
    p = 2 * m - 1 if symmetric else 2 * m
    t = (1.0 / zeta[:, None]) ** p[None, :]
    part = np.real if symmetric else np.imag
    return part(t), part(-p[None, :] * t)


def _wave_terms(w: np.ndarray, zw: np.ndarray, k: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Outgoing wave source G0 and horizontal dipole D0 = dG0/dy at O1, (W, P) complex.

    Returns (G0, |w'| dG0/dn, D0, |w'| dD0/dn); the spatial real part is taken before the
    temporal i of the outgoing standing-wave term is attached.
    """
    kk = k[:, None]
    wi = w[None, :]
    f = pv_wave_integral(wi, kk)
    fp = -1.0 / wi - kk * f
    fpp = 1.0 / wi**2 - kk * fp
    ew = np.exp(-kk * wi)
    ewn = ew * zw[None, :]
    g0 = f.real - 1j * np.pi * ew.real
    g0_dn = (fp * zw[None, :]).real + 1j * np.pi * kk * ewn.real
    d0 = (1j * fp).real - 1j * np.pi * kk * ew.imag
    d0_dn = (1j * fpp * zw[None, :]).real + 1j * np.pi * kk**2 * ewn.imag
    return g0, g0_dn, d0, d0_dn


def _lstsq(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Batched least squares with column scaling: a (W, P, n), b (P, r) -> x (W, n, r)."""
    scale = np.linalg.norm(a, axis=1, keepdims=True)
    scale = np.where(scale > 0.0, scale, 1.0)
    q, r = np.linalg.qr(a / scale)
    bb = np.broadcast_to(b, (a.shape[0],) + b.shape).astype(complex)
    # einsum rather than batched @: these matrices are tiny and BLAS threading only costs
    x = np.linalg.solve(r, np.einsum("wpi,wpr->wir", np.conj(q), bb))
    x = x / np.swapaxes(scale, 1, 2)
    bnorm = np.linalg.norm(bb, axis=1)
    res = (np.linalg.norm(np.einsum("wpi,wir->wpr", a, x) - bb, axis=1)
           / np.where(bnorm > 0.0, bnorm, 1.0))
    return x, res


def solve_lewis(fit: LewisFit, omega: np.ndarray, rho: float, g: float,
                n_multipoles: int = N_MULTIPOLES) -> MultipoleResult:
    """Added mass, damping and couplings of a valid Lewis section over omega (rad/s > 0)."""
    if not fit.valid:
        raise ValueError(f"invalid Lewis fit: {fit.reason}")
    omega = np.asarray(omega, dtype=float)
    k = omega**2 / g
    km = k * fit.scale
    nm = n_multipoles
    col = _contour(fit, _collocation_angles(max(N_COLLOCATION, 3 * nm)))
    th_q, wt_q = _quadrature(N_QUADRATURE)
    quad = _contour(fit, th_q)

    g0_c, g0_dn_c, d0_c, d0_dn_c = _wave_terms(col.w, col.zw, k)
    g0_q, _, d0_q, _ = _wave_terms(quad.w, quad.zw, k)
    wn = {i: wt_q * quad.normals[i] for i in (2, 3, 4)}   # quadrature weights x n_i ds/dth

    # heave (symmetric)
    _, _, dn0, dn1 = _multipole_parts(col.zeta, fit, nm, True)
    pot0, pot1, _, _ = _multipole_parts(quad.zeta, fit, nm, True)
    a_mat = np.concatenate(
        [g0_dn_c[:, :, None], (dn0[None] + km[:, None, None] * dn1[None]).astype(complex)],
        axis=2)
    x3, res3 = _lstsq(a_mat, col.normals[3][:, None])
    # integral of phi n3 ds: source by quadrature, multipoles from precomputed moments
    mom = (wn[3] @ pot0)[None, :] + km[:, None] * (wn[3] @ pot1)[None, :]   # (W, N)
    src3 = np.einsum("wp,p->w", g0_q, wn[3])
    f33 = -2.0 * rho * (src3 * x3[:, 0, 0] + np.sum(mom * x3[:, 1:, 0], axis=1))

    # sway and roll (antisymmetric)
    _, _, dn0, dn1 = _multipole_parts(col.zeta, fit, nm, False)
    pot0, pot1, _, _ = _multipole_parts(quad.zeta, fit, nm, False)
    a_mat = np.concatenate(
        [d0_dn_c[:, :, None], (dn0[None] + km[:, None, None] * dn1[None]).astype(complex)],
        axis=2)
    rhs = np.stack([col.normals[2], col.normals[4]], axis=1)
    xa, resa = _lstsq(a_mat, rhs)

    def force(i: int) -> np.ndarray:
        m = (wn[i] @ pot0)[None, :] + km[:, None] * (wn[i] @ pot1)[None, :]
        src = np.einsum("wp,p->w", d0_q, wn[i])[:, None] * xa[:, 0, :]
        return -2.0 * rho * (src + np.sum(m[:, :, None] * xa[:, 1:, :], axis=1))

    f2 = force(2)   # sway force due to (sway, roll)
    f4 = force(4)   # roll moment due to (sway, roll)

    def split(c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return c.real, -omega * c.imag

    a33, b33 = split(f33)
    a22, b22 = split(f2[:, 0])
    a24, b24 = split(f2[:, 1])
    a42, b42 = split(f4[:, 0])
    a44, b44 = split(f4[:, 1])
    return MultipoleResult(
        omega=omega, a33=a33, b33=b33, a22=a22, b22=b22, a42=a42, b42=b42,
        a24=a24, b24=b24, a44=a44, b44=b44,
        heave_wave_ratio=k * np.pi * np.abs(x3[:, 0, 0]),
        sway_wave_ratio=k * k * np.pi * np.abs(xa[:, 0, 0]),
        residual=np.maximum(res3[:, 0], resa.max(axis=1)),
    )


@dataclass(frozen=True)
class InfiniteFrequency:
    """omega -> inf limits (phi = 0 on the free surface), SI per unit length, about O1."""

    a33: float
    a22: float
    a42: float
    a44: float


def solve_lewis_infinite(fit: LewisFit, rho: float, n_multipoles: int = N_MULTIPOLES
                         ) -> InfiniteFrequency:
    """Infinite-frequency added masses of a valid Lewis section by the multipole series."""
    nm = n_multipoles
    col = _contour(fit, _collocation_angles(max(N_COLLOCATION, 3 * nm)))
    th_q, wt_q = _quadrature(N_QUADRATURE)
    quad = _contour(fit, th_q)
    out = {}
    for sym, rhs_keys in ((True, (3,)), (False, (2, 4))):
        _, dn = _multipole_terms_inf(col.zeta, nm, sym)
        rhs = np.stack([col.normals[i] for i in rhs_keys], axis=1)
        x, *_ = np.linalg.lstsq(dn, rhs, rcond=None)
        pot, _ = _multipole_terms_inf(quad.zeta, nm, sym)
        phi = pot @ x                                                     # (P, r)
        for j, key in enumerate(rhs_keys):
            for i in rhs_keys:
                out[(i, key)] = -2.0 * rho * float(np.sum(phi[:, j] * wt_q * quad.normals[i]))
    return InfiniteFrequency(a33=out[(3, 3)], a22=out[(2, 2)], a42=out[(4, 2)],
                             a44=out[(4, 4)])
