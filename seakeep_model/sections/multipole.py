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
angle (all frequencies at once; normal equations from K-independent blocks); the forces by
Gauss-Legendre quadrature of phi n ds in the mapping angle. The far field gives the
radiated-wave amplitude ratios (heave: abar = K pi |s0|, per unit heave amplitude).
Truncation: 12, 24, 48 or 96 multipoles, the first that meets the residual and energy
tolerances (solve_lewis); near-plate forms (B/2T < 0.2 or > 5) need the larger ones, and
B/2T ~ 0.05 does not converge at 96 (reported; compute_sections then uses Frank).
Limits omega -> inf (phi = 0 on the free surface: basis Re zeta^{-(2m-1)}, Im zeta^{-2m})
are solved the same way. No irregular frequencies (the multipoles are outside the body).
Cost: about 15 ms CPU per section for 200 frequencies at 12 multipoles (exp1 dominates).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .free_surface import pv_wave_integral
from .lewis import LewisFit, mapping, mapping_derivative

N_MULTIPOLES = 12
MULTIPOLE_LADDER = (12, 24, 48, 96)
CONVERGED_RESIDUAL = 0.03
CONVERGED_ENERGY = 2e-3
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
    energy_error: np.ndarray  # (W,) |b - rho g^2 Abar^2/omega^3| / max b, heave and sway
    n_multipoles: int
    converged: bool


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


def _lstsq(c0: np.ndarray, a0: np.ndarray, a1: np.ndarray, km: np.ndarray, b: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray]:
    """Least squares for the columns [c0(K), A0 + K M A1] at every frequency at once.

    c0 (W, P) complex (the wave source or dipole), A0, A1 (P, N) real (multipoles), km (W,),
    b (P, r) real. Normal equations with column scaling, the Gram matrix assembled from
    K-independent blocks, O(W (N^2 + P N)): the scaled columns are nearly orthogonal on the
    unit circle (condition numbers 1.2-75 measured up to B/2T = 20 with 96 multipoles), so
    squaring the condition number costs nothing. Returns x (W, 1+N, r) and the relative rms
    residual (W, r).
    """
    # einsum, not @: the operands are small and BLAS threading only adds overhead here
    kk = km[:, None, None]
    g00 = np.einsum("pi,pj->ij", a0, a0)
    g01 = np.einsum("pi,pj->ij", a0, a1)
    g11 = np.einsum("pi,pj->ij", a1, a1)
    gmm = g00[None] + kk * (g01 + g01.T)[None] + kk**2 * g11[None]           # (W, N, N)
    c0h = np.conj(c0)
    g0m = np.einsum("wp,pi->wi", c0h, a0) + km[:, None] * np.einsum("wp,pi->wi", c0h, a1)
    n = a0.shape[1]
    gram = np.empty((km.size, n + 1, n + 1), dtype=complex)
    gram[:, 0, 0] = np.sum(np.abs(c0) ** 2, axis=1)
    gram[:, 0, 1:] = g0m
    gram[:, 1:, 0] = np.conj(g0m)
    gram[:, 1:, 1:] = gmm
    rhs = np.empty((km.size, n + 1, b.shape[1]), dtype=complex)
    rhs[:, 0, :] = np.einsum("wp,pr->wr", c0h, b)
    rhs[:, 1:, :] = (np.einsum("pi,pr->ir", a0, b)[None]
                     + kk * np.einsum("pi,pr->ir", a1, b)[None])
    d = np.sqrt(np.real(np.einsum("wii->wi", gram)))
    d = np.where(d > 0.0, d, 1.0)
    y = np.linalg.solve(gram / (d[:, :, None] * d[:, None, :]), rhs / d[:, :, None])
    x = y / d[:, :, None]
    bb = np.sum(b * b, axis=0)[None, :]
    r2 = (np.real(np.einsum("wir,wij,wjr->wr", np.conj(x), gram, x))
          - 2.0 * np.real(np.einsum("wir,wir->wr", np.conj(x), rhs)) + bb)
    res = np.sqrt(np.maximum(r2, 0.0) / np.where(bb > 0.0, bb, 1.0))
    return x, res


def solve_lewis(fit: LewisFit, omega: np.ndarray, rho: float, g: float,
                n_multipoles: int | None = None) -> MultipoleResult:
    """Added mass, damping and couplings of a valid Lewis section over omega (rad/s > 0).

    n_multipoles=None chooses the truncation: 12, 24, 48, 96 multipoles in turn until the
    Neumann residual (relative rms) is below CONVERGED_RESIDUAL and the pressure damping
    matches the radiated-wave energy to CONVERGED_ENERGY in heave and sway at every
    frequency (ship-like sections stop at 12-24; near-plate forms, B/2T < 0.2 or > 5, need
    48-96). `converged` on the result says whether the last one passed.
    """
    if not fit.valid:
        raise ValueError(f"invalid Lewis fit: {fit.reason}")
    omega = np.asarray(omega, dtype=float)
    if n_multipoles is not None:
        return _solve_lewis(fit, omega, rho, g, n_multipoles)
    for nm in MULTIPOLE_LADDER:
        r = _solve_lewis(fit, omega, rho, g, nm)
        if r.converged:
            break
    return r


def _energy_error(b: np.ndarray, ratio: np.ndarray, omega: np.ndarray, rho: float,
                  g: float) -> np.ndarray:
    """|b - rho g^2 Abar^2/omega^3| relative to the largest |b| over the frequencies (some
    sections radiate no sway wave at one frequency: a pointwise ratio would be undefined)."""
    ref = rho * g**2 * ratio**2 / omega**3
    return np.abs(b - ref) / max(float(np.max(np.abs(b))), 1e-300)


def _solve_lewis(fit: LewisFit, omega: np.ndarray, rho: float, g: float, nm: int
                 ) -> MultipoleResult:
    k = omega**2 / g
    km = k * fit.scale
    col = _contour(fit, _collocation_angles(max(N_COLLOCATION, 3 * nm)))
    th_q, wt_q = _quadrature(max(N_QUADRATURE, 2 * nm))
    quad = _contour(fit, th_q)

    g0_c, g0_dn_c, d0_c, d0_dn_c = _wave_terms(col.w, col.zw, k)
    g0_q, _, d0_q, _ = _wave_terms(quad.w, quad.zw, k)
    wn = {i: wt_q * quad.normals[i] for i in (2, 3, 4)}   # quadrature weights x n_i ds/dth

    # heave (symmetric)
    _, _, dn0, dn1 = _multipole_parts(col.zeta, fit, nm, True)
    pot0, pot1, _, _ = _multipole_parts(quad.zeta, fit, nm, True)
    x3, res3 = _lstsq(g0_dn_c, dn0, dn1, km, col.normals[3][:, None])
    # integral of phi n3 ds: source by quadrature, multipoles from precomputed moments
    mom = (wn[3] @ pot0)[None, :] + km[:, None] * (wn[3] @ pot1)[None, :]   # (W, N)
    src3 = np.einsum("wp,p->w", g0_q, wn[3])
    f33 = -2.0 * rho * (src3 * x3[:, 0, 0] + np.sum(mom * x3[:, 1:, 0], axis=1))

    # sway and roll (antisymmetric)
    _, _, dn0, dn1 = _multipole_parts(col.zeta, fit, nm, False)
    pot0, pot1, _, _ = _multipole_parts(quad.zeta, fit, nm, False)
    rhs = np.stack([col.normals[2], col.normals[4]], axis=1)
    xa, resa = _lstsq(d0_dn_c, dn0, dn1, km, rhs)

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
    ratio3 = k * np.pi * np.abs(x3[:, 0, 0])
    ratio2 = k * k * np.pi * np.abs(xa[:, 0, 0])
    residual = np.maximum(res3[:, 0], resa.max(axis=1))
    energy = np.maximum(_energy_error(b33, ratio3, omega, rho, g),
                        _energy_error(b22, ratio2, omega, rho, g))
    return MultipoleResult(
        omega=omega, a33=a33, b33=b33, a22=a22, b22=b22, a42=a42, b42=b42,
        a24=a24, b24=b24, a44=a44, b44=b44,
        heave_wave_ratio=ratio3, sway_wave_ratio=ratio2,
        residual=residual, energy_error=energy, n_multipoles=nm,
        converged=bool(np.all(residual < CONVERGED_RESIDUAL)
                       and np.all(energy < CONVERGED_ENERGY)),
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
