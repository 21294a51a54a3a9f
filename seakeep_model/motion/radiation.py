"""Radiation memory of the Cummins equation as a fitted state-space model.

The Cummins equation writes the radiation force of a linear ship as

    F_rad(t) = -A_inf nu'(t) - mu(t),        mu(t) = int_0^t K(t - tau) nu(tau) dtau,

with nu the velocity, A_inf the infinite-frequency added mass and K the retardation kernel.
Its Fourier transform follows from the frequency-dependent added mass A(w) and damping B(w):

    K(iw) = B(w) + i w (A(w) - A_inf).

Frequency-domain identification (Perez & Fossen, "A Matlab toolbox for parametric
identification of radiation-force models of ships and offshore structures", MIC 30(1), 2009):
for each significant pair (i, j) a rational K(s) = P(s)/Q(s) is fitted, with Q monic of degree
n, P of degree n - 1 (relative degree 1: K(iw) -> 0 as w -> inf) and P(0) = 0 (a zero at
s = 0: the memory does not act on a constant velocity). The fit is

1. linearised least squares (Levy) on  P(s_k) - K_k Q(s_k) = 0, iteratively re-weighted by
   1/|Q_prev(s_k)| (Sanathanan-Koerner) so that it converges to the true output-error fit;
   frequency and magnitude are normalised first for conditioning;
2. made stable by reflecting any pole with Re >= 0 into the left half-plane, then P refitted
   by linear least squares with Q fixed (an output-error fit, no longer a weighted one); if
   the error is still above tol, refined over stable denominators only (pole pairs as
   damping ratio >= ZETA_MIN and natural frequency in [w_min/10, 10 w_max], P by linear
   least squares for each: variable projection, bounded trust region), with penalties on
   Re K < 0 (diagonal pairs) and on |K| above the data's maximum;
3. for diagonal pairs, checked for passivity (Re K(iw) >= 0 on a dense logarithmic grid from
   w_min/10 to 10 w_max plus the data); if violated, the output vector C of the realisation is
   re-optimised (the fit is linear in C): least squares on the data subject to
   Re K(iw_k) >= 0 on the dense grid and K(0) = 0 (SLSQP). Off-diagonal pairs need not be
   passive on their own and are only reported.

The order n is chosen automatically: the smallest n in [2, max_order] whose normalised error
||K_fit - K||_2 / ||K||_2 over the data is below `tol`; if none is, the lowest order after
which STALL_ORDERS further orders do not reduce the error by 5 %. Weights (optional, e.g.
`response_weights`) make the error relative to the response it causes. The stable
refinement is bounded to REFINE_EVALS residual evaluations. If A_inf is not given it is
estimated by the same linearised fit of F(s) = B + i w A = A_inf s + R(s)/Q(s) (R of
degree n, R(0) = 0); A_inf is the leading coefficient, and K is then fitted with it.

The result is one realisation (A_r, B_r, C_r) per pair (x' = A_r x + B_r nu_j, mu_i += C_r x),
balanced for conditioning, and a block state space of the whole 6x6 radiation force.

Speed-dependent terms (`fit_speed_terms`): for the coefficients of U and U^2 of the database,
G_n(iw) = -w^2 (A_n(w) - A_n,inf) + i w B_n(w) is fitted as S + D s + R(s), R strictly
proper and stable (same machinery, no zero at s = 0, no passivity requirement), realised as
a state space driven by the DISPLACEMENT (see seakeep_model.symbolic.model for why).

Data that are not Kramers-Kronig consistent (A and B not a causal pair) cannot be fitted to
small error by any stable kernel; the error reported per pair says how far off the fit is.
Strip-theory coefficients (sums of 2-D potential-flow sections) are causal; a KK check on a
table that stops while B is still significant (e.g. wall-sided sections in sway, B ~ w^-3)
must include the damping above the table, or it shows a spurious inconsistency of several %.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.optimize
import scipy.signal

from seakeep_model.errors import SeakeepError

DEFAULT_TOL = 0.02  # normalised L2 fit error that stops the order search
DEFAULT_MAX_ORDER = 10
DEFAULT_THRESHOLD = 1e-3  # pairs with |K_ij| below this fraction of sqrt(|K_ii||K_jj|) are dropped


@dataclass(frozen=True)
class KernelFit:
    """One fitted retardation kernel K_ij(s) = c^T (sI - a)^-1 b (SI units of B_ij).

    Attributes:
        i, j: DOF indices (force i, velocity j); -1 for a fit not tied to a pair.
        order: number of states n.
        a, b, c: realisation, shapes (n, n), (n,), (n,).
        a_inf: the infinite-frequency added mass used (given or estimated).
        a_inf_estimated: True if a_inf was estimated from the data.
        error: normalised L2 error ||wt (K_fit - K)||/||wt K|| over the data frequencies (wt:
            the weights of the fit, 1 by default); error_plain: the same without weights.
        min_real: min over the dense grid of Re K_fit(iw) / max|K| (diagonal: >= 0 is passive).
        passivity_enforced: True if C was re-optimised to make Re K >= 0.
    """

    i: int
    j: int
    order: int
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    a_inf: float
    a_inf_estimated: bool
    error: float
    min_real: float
    passivity_enforced: bool
    error_plain: float = float("nan")

    def kernel(self, omega: np.ndarray) -> np.ndarray:
        """K_fit(i w) at frequencies omega (rad/s), complex array like omega."""
        return _frequency_response(self.a, self.b, self.c, np.asarray(omega, dtype=float))

    @property
    def poles(self) -> np.ndarray:
        return np.linalg.eigvals(self.a)

    def added_mass(self, omega: np.ndarray) -> np.ndarray:
        """A(w) implied by the fit: A_inf + Im K_fit(iw) / w."""
        w = np.asarray(omega, dtype=float)
        return self.a_inf + self.kernel(w).imag / w

    def damping(self, omega: np.ndarray) -> np.ndarray:
        """B(w) implied by the fit: Re K_fit(iw)."""
        return self.kernel(omega).real


@dataclass(frozen=True)
class RadiationStateSpace:
    """Block state space of the 6x6 radiation memory: x' = a x + b nu, mu = c x.

    Attributes:
        a: (nr, nr) block-diagonal state matrix (1/s).
        b: (nr, 6) input matrix (velocity of each DOF).
        c: (6, nr) output matrix (memory force/moment of each DOF).
        fits: the fitted pairs, in the order of their state blocks.
        a_inf: (6, 6) infinite-frequency added mass used by the fits.
    """

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    fits: tuple[KernelFit, ...]
    a_inf: np.ndarray
    dropped: tuple[tuple[int, int], ...] = field(default=())
    omega: np.ndarray | None = None  # the data frequencies of the fit, rad/s

    @property
    def n_states(self) -> int:
        return self.a.shape[0]

    def kernel(self, omega: np.ndarray) -> np.ndarray:
        """K(iw) of the assembled model, shape (W, 6, 6)."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        out = np.zeros((len(w), 6, 6), dtype=complex)
        for f in self.fits:
            out[:, f.i, f.j] += f.kernel(w)
        return out

    def matrix_passivity(self, omega: np.ndarray) -> float:
        """min over omega of the least eigenvalue of the Hermitian part of K(iw), divided by
        max |K|: >= 0 means the whole 6x6 memory is passive (dissipates energy)."""
        k = self.kernel(omega)
        herm = 0.5 * (k + np.conj(np.transpose(k, (0, 2, 1))))
        scale = float(np.max(np.abs(k))) or 1.0
        return float(np.min(np.linalg.eigvalsh(herm))) / scale

    def info(self) -> dict:
        """Fit orders, errors and passivity per pair, for reports and the FMU docs."""
        margin = None
        if self.omega is not None and self.fits:
            margin = self.matrix_passivity(_dense_grid(np.asarray(self.omega)))
        return {
            "n_states": self.n_states,
            "matrix_passivity_min": margin,
            "pairs": [
                {
                    "i": f.i,
                    "j": f.j,
                    "order": f.order,
                    "error": float(f.error),
                    "error_plain": float(f.error_plain),
                    "min_real_normalised": float(f.min_real),
                    "passivity_enforced": f.passivity_enforced,
                    "a_inf": float(f.a_inf),
                    "a_inf_estimated": f.a_inf_estimated,
                    "max_pole_real": float(np.max(f.poles.real)),
                }
                for f in self.fits
            ],
            "dropped_pairs": [list(p) for p in self.dropped],
        }


def _frequency_response(a: np.ndarray, b: np.ndarray, c: np.ndarray, w: np.ndarray) -> np.ndarray:
    n = a.shape[0]
    eye = np.eye(n)
    flat = np.ravel(w)
    out = np.array([c @ np.linalg.solve(1j * wk * eye - a, b) for wk in flat], dtype=complex)
    return out.reshape(np.shape(w))


def _vander(s: np.ndarray, powers: range) -> np.ndarray:
    return np.stack([s**m for m in powers], axis=1)


def _sk_fit(s: np.ndarray, data: np.ndarray, n: int, num_powers: range, iterations: int = 30,
            wt: np.ndarray | None = None):
    """Sanathanan-Koerner fit data ~ N(s)/Q(s), Q monic of degree n, N with the given powers,
    rows weighted by wt (default 1).

    Returns (num_coeffs indexed like num_powers, q_coeffs q_0..q_{n-1}) in normalised units.
    """
    wt = np.ones(len(s)) if wt is None else wt
    weights = wt.copy()
    vn = _vander(s, num_powers)
    vq = _vander(s, range(n))
    q = None
    for _ in range(iterations):
        lhs = np.concatenate([vn, -data[:, None] * vq], axis=1) * weights[:, None]
        rhs = data * s**n * weights
        lhs_r = np.concatenate([lhs.real, lhs.imag])
        rhs_r = np.concatenate([rhs.real, rhs.imag])
        sol, *_ = np.linalg.lstsq(lhs_r, rhs_r, rcond=None)
        q_new = sol[len(num_powers) :]
        qs = s**n + vq @ q_new
        weights = wt / np.maximum(np.abs(qs), 1e-12)
        if q is not None and np.allclose(q_new, q, rtol=1e-10, atol=1e-12):
            q = q_new
            break
        q = q_new
    return sol[: len(num_powers)], q


def _stable_denominator(q: np.ndarray) -> np.ndarray:
    """Monic Q (highest power first) with its unstable/marginal roots reflected to Re < 0."""
    roots = np.roots(np.concatenate([[1.0], q[::-1]]))
    re = roots.real
    small = 1e-6 * max(np.max(np.abs(roots)), 1e-12)
    re = np.where(re >= -small, -np.maximum(np.abs(re), small), re)
    return np.real(np.poly(re + 1j * roots.imag))


def _refit_numerator(s: np.ndarray, data: np.ndarray, den: np.ndarray, num_powers: range,
                     wt: np.ndarray | None = None):
    """Linear least-squares numerator (powers num_powers) for a fixed denominator (high first),
    rows weighted by wt."""
    wt = np.ones(len(s)) if wt is None else wt
    qs = np.polyval(den, s)
    basis = _vander(s, num_powers) / qs[:, None] * wt[:, None]
    lhs = np.concatenate([basis.real, basis.imag])
    rhs = np.concatenate([(data * wt).real, (data * wt).imag])
    sol, *_ = np.linalg.lstsq(lhs, rhs, rcond=None)
    num = np.zeros(max(num_powers) + 1)
    num[list(num_powers)] = sol
    return num[::-1]  # highest power first


def _balanced(a: np.ndarray, b: np.ndarray, c: np.ndarray):
    _, (sc, _perm) = scipy.linalg.matrix_balance(a, permute=False, separate=True)
    d = sc.astype(float)
    a_b = (a * d[None, :]) / d[:, None]  # D^-1 A D
    return a_b, b / d, c * d


def _state_space(num: np.ndarray, den: np.ndarray, w_ref: float, scale: float):
    with warnings.catch_warnings():  # tiny leading numerator terms: checked by the caller's
        warnings.simplefilter("ignore", scipy.signal.BadCoefficients)  # error on the data
        a, b, c, d = scipy.signal.tf2ss(num, den)
    if abs(float(np.ravel(d)[0])) > 1e-9 * max(np.max(np.abs(c)), 1e-300):
        raise RuntimeError("radiation fit is not strictly proper")
    return _balanced(a * w_ref, b[:, 0] * w_ref, c[0] * scale)


def _coarse_grid(omega: np.ndarray) -> np.ndarray:
    """120 log-spaced frequencies from w_min/10 to 10 w_max (penalties of the refinement)."""
    return np.geomspace(omega[0] / 10.0, omega[-1] * 10.0, 120)


def _dense_grid(omega: np.ndarray) -> np.ndarray:
    lo, hi = omega[0] / 10.0, omega[-1] * 10.0
    return np.unique(np.concatenate([np.geomspace(lo, hi, 400), omega]))


def _enforce_passivity(a, b, c, omega, k_data, dense, wt):
    """Re-optimise c: weighted least squares on the data s.t. Re K >= 0 on `dense`, K(0) = 0."""
    n = a.shape[0]
    eye = np.eye(n)
    phi_d = np.array([np.linalg.solve(1j * w * eye - a, b) for w in omega])  # K = phi @ c
    phi_d = phi_d * wt[:, None]
    k_data = k_data * wt
    phi_g = np.array([np.linalg.solve(1j * w * eye - a, b) for w in dense]).real
    phi_0 = -np.linalg.solve(a, b)
    scale = np.max(np.abs(k_data / wt))
    lhs = np.concatenate([phi_d.real, phi_d.imag])
    rhs = np.concatenate([k_data.real, k_data.imag]) / scale
    cs = c / scale
    colscale = np.maximum(np.abs(cs), 1e-12)

    def obj(z):
        r = lhs @ (z * colscale) - rhs
        return float(r @ r)

    def grad(z):
        r = lhs @ (z * colscale) - rhs
        return 2.0 * (lhs.T @ r) * colscale

    cons = [
        {"type": "ineq", "fun": lambda z: phi_g @ (z * colscale),
         "jac": lambda z: phi_g * colscale},
        {"type": "eq", "fun": lambda z: np.array([phi_0 @ (z * colscale)]),
         "jac": lambda z: (phi_0 * colscale)[None, :]},
    ]
    res = scipy.optimize.minimize(obj, np.ones(n), jac=grad, constraints=cons, method="SLSQP",
                                  options={"maxiter": 500, "ftol": 1e-14})
    return res.x * colscale * scale


def _denominator_from_params(theta: np.ndarray, n: int) -> np.ndarray:
    """Monic Hurwitz polynomial (high first) from (zeta_k, log w_k) pairs (+ log c if n odd)."""
    den = np.array([1.0])
    for k in range(n // 2):
        zeta, w0 = theta[2 * k], np.exp(theta[2 * k + 1])
        den = np.polymul(den, [1.0, 2.0 * zeta * w0, w0 * w0])
    if n % 2:
        den = np.polymul(den, [1.0, np.exp(theta[-1])])
    return den


def _params_from_denominator(den: np.ndarray, n: int, lo: np.ndarray, hi: np.ndarray):
    """Inverse of _denominator_from_params for a stable den, clipped into the bounds."""
    roots = np.roots(den)
    cplx = sorted((z for z in roots if z.imag > 1e-9 * abs(z)), key=lambda z: z.imag)
    reals = sorted(z.real for z in roots if abs(z.imag) <= 1e-9 * abs(z))
    theta: list[float] = []
    for z in cplx:
        w0 = abs(z)
        theta += [-z.real / w0, np.log(w0)]
    while len(reals) >= 2:  # two real poles r1, r2 as one pair with zeta >= 1
        r1, r2 = reals.pop(), reals.pop()
        w0 = np.sqrt(r1 * r2)
        theta += [-(r1 + r2) / (2 * w0), np.log(w0)]
    if reals:
        theta += [np.log(-reals[0])]
    return np.clip(np.array(theta), lo + 1e-12, hi - 1e-12)


OVERSHOOT = 1.5  # a fit whose |K| on the dense grid exceeds 1.5 max|K_data| is rejected
PENALTY = 3.0  # weight of the passivity/overshoot penalties in the refinement
ZETA_MIN = 0.01  # least damping ratio of a refined radiation pole (no near-undamped ringing)
REFINE_EVALS = 40  # residual evaluations of one stable refinement (cost bound)
STALL_ORDERS = 3  # stop the order search when 3 orders in a row do not improve by 5 %


def _refine_stable(den, n, omega, w_ref, project, passive: bool, overshoot: bool = True):
    """Output-error fit over stable denominators (variable projection, bounded trust region).

    Pole pairs are parametrised by damping ratio zeta in [ZETA_MIN, 50] and natural frequency
    in [w_min/10, 10 w_max]; a real pole (odd n) in the same band. `project(d)` returns the
    fit error on the data and the fitted values on the dense grid for the best numerator of
    denominator d (linear least squares). Penalty residuals (weight PENALTY): any |fit| on
    the dense grid above the data's maximum (1 in normalised units; `overshoot`), and for
    diagonal pairs (`passive`) the negative part of Re K, steering the search to passive
    fits without spurious resonances so that the final passivity enforcement changes little.
    Returns the refined denominator (highest power first).
    """
    wl, wh = np.log(omega[0] / w_ref / 10.0), np.log(omega[-1] / w_ref * 10.0)
    lo = np.array([ZETA_MIN, wl] * (n // 2) + [wl] * (n % 2))
    hi = np.array([50.0, wh] * (n // 2) + [wh] * (n % 2))
    theta0 = _params_from_denominator(den, n, lo, hi)

    def residual(theta):
        e, kd = project(_denominator_from_params(theta, n))
        parts = [e.real, e.imag]
        if overshoot:
            parts.append(PENALTY * np.maximum(np.abs(kd) - 1.0, 0.0))
        if passive:
            parts.append(PENALTY * np.minimum(kd.real, 0.0))
        return np.concatenate(parts)

    sol = scipy.optimize.least_squares(residual, theta0, bounds=(lo, hi), method="trf",
                                       max_nfev=REFINE_EVALS, xtol=1e-8, ftol=1e-10)
    return _denominator_from_params(sol.x, n)


def _fit_order(omega, added_mass, damping, n, w_ref, scale, a_inf_fixed, tol,
               passive: bool = False, wt: np.ndarray | None = None):
    """One fit of order n. Returns (a, b, c, a_inf, k_used, error).

    Levy/SK linear fit, unstable poles reflected, numerator refitted; if the error is still
    above tol, a bounded output-error refinement over stable denominators (_refine_stable).
    """
    s = 1j * omega / w_ref
    a_inf = a_inf_fixed
    if a_inf is None:
        f_data = (damping + 1j * omega * added_mass) / scale
        r, _q = _sk_fit(s, f_data, n, range(1, n + 2), wt=wt)
        a_inf = float(r[-1]) * scale / w_ref
    k_used = k_from(added_mass, damping, omega, a_inf)
    kn = k_used / scale
    _p, q = _sk_fit(s, kn, n, range(1, n), wt=wt)
    den = _stable_denominator(q)
    num = _refit_numerator(s, kn, den, range(1, n), wt)
    err = _error(np.polyval(num, s) / np.polyval(den, s), kn, wt)
    if err > tol:
        s_dense = 1j * _coarse_grid(omega) / w_ref

        w_norm = 1.0 if wt is None else wt / np.linalg.norm(wt * kn) * np.linalg.norm(kn)

        def project(d):
            nu = _refit_numerator(s, kn, d, range(1, n), wt)
            return ((np.polyval(nu, s) / np.polyval(d, s) - kn) * w_norm,
                    np.polyval(nu, s_dense) / np.polyval(d, s_dense))

        den2 = _refine_stable(den, n, omega, w_ref, project, passive)
        num2 = _refit_numerator(s, kn, den2, range(1, n), wt)
        err2 = _error(np.polyval(num2, s) / np.polyval(den2, s), kn, wt)
        if err2 < err:
            num, den = num2, den2
    a, b, c = _state_space(num, den, w_ref, scale)
    err = _error(_frequency_response(a, b, c, omega), k_used, wt)
    return a, b, c, a_inf, k_used, err


def k_from(added_mass, damping, omega, a_inf):
    """K(iw) = B(w) + i w (A(w) - A_inf)."""
    return damping + 1j * omega * (added_mass - a_inf)


def _error(k_fit: np.ndarray, k_data: np.ndarray, wt: np.ndarray | None = None) -> float:
    """Normalised (weighted) L2 error ||wt (fit - data)|| / ||wt data||."""
    wt = 1.0 if wt is None else wt
    norm = np.linalg.norm(wt * k_data)
    return float(np.linalg.norm(wt * (k_fit - k_data)) / norm) if norm > 0 else 0.0


def fit_kernel(
    omega: np.ndarray,
    added_mass: np.ndarray,
    damping: np.ndarray,
    a_inf: float | None = None,
    *,
    tol: float = DEFAULT_TOL,
    max_order: int = DEFAULT_MAX_ORDER,
    diagonal: bool = True,
    pair: tuple[int, int] = (-1, -1),
    weights: np.ndarray | None = None,
) -> KernelFit:
    """Fit the retardation kernel of one pair from A(w) (kg...) and B(w) (N s/m...).

    omega: (W,) increasing rad/s > 0, at least 4 points. a_inf: given A_inf, or None to estimate.
    diagonal: check and enforce passivity (Re K >= 0). weights: (W,) >= 0 relative weights of
    the frequencies in the fit and its error (default uniform; see fit_radiation for the
    response weighting). Returns a stable KernelFit.
    """
    w = np.asarray(omega, dtype=float)
    am = np.asarray(added_mass, dtype=float)
    bd = np.asarray(damping, dtype=float)
    if w.ndim != 1 or len(w) < 4 or np.any(np.diff(w) <= 0) or np.any(w <= 0):
        raise SeakeepError("radiation fit: omega must be an increasing grid of >= 4 values > 0")
    if am.shape != w.shape or bd.shape != w.shape:
        raise SeakeepError("radiation fit: added_mass and damping must have the shape of omega")
    if not (np.all(np.isfinite(am)) and np.all(np.isfinite(bd))):
        raise SeakeepError("radiation fit: added mass or damping contains NaN or Inf")
    if max_order < 2:
        raise SeakeepError("radiation fit: max_order must be >= 2")
    wt = _weights(weights, w, pair)
    w_ref = float(np.sqrt(w[0] * w[-1]))
    k_guess = k_from(am, bd, w, am[-1] if a_inf is None else a_inf)
    scale = float(np.max(np.abs(k_guess))) or 1.0
    dense = _dense_grid(w)
    best = None
    stall = 0
    for n in range(2, max_order + 1):
        try:
            a, b, c, a_inf_used, k_used, err = _fit_order(w, am, bd, n, w_ref, scale, a_inf,
                                                           tol, diagonal, wt)
        except (np.linalg.LinAlgError, RuntimeError, ValueError):
            continue
        kmax = float(np.max(np.abs(k_used))) or 1.0
        k_dense = _frequency_response(a, b, c, dense)
        if np.max(np.abs(k_dense)) > OVERSHOOT * kmax:
            continue  # a spurious resonance outside the data: reject this order
        min_real = float(np.min(k_dense.real)) / kmax
        enforced = False
        if diagonal and min_real < 0.0:
            c = _enforce_passivity(a, b, c, w, k_used, dense, wt)
            enforced = True
            min_real = float(np.min(_frequency_response(a, b, c, dense).real)) / kmax
            err = _error(_frequency_response(a, b, c, w), k_used, wt)
        plain = _error(_frequency_response(a, b, c, w), k_used)
        cand = (n, a, b, c, a_inf_used, err, min_real, enforced, plain)
        if best is None or err < 0.95 * best[5]:
            best, stall = cand, 0
        else:
            stall += 1
        if err < tol:
            best = cand
            break
        if stall >= STALL_ORDERS:
            break
    if best is None:
        raise SeakeepError(f"radiation fit of pair {pair}: no order converged")
    n, a, b, c, a_inf_used, err, min_real, enforced, plain = best
    return KernelFit(
        i=pair[0], j=pair[1], order=n, a=a, b=b, c=c, a_inf=float(a_inf_used),
        a_inf_estimated=a_inf is None, error=err, min_real=min_real, passivity_enforced=enforced,
        error_plain=plain,
    )


def _weights(weights, w, pair) -> np.ndarray:
    if weights is None:
        return np.ones(len(w))
    wt = np.asarray(weights, dtype=float)
    if wt.shape != w.shape or not np.all(np.isfinite(wt)) or np.any(wt < 0) or wt.max() <= 0:
        raise SeakeepError(f"fit weights of pair {pair}: must be finite, >= 0, not all 0, "
                           "shaped like omega")
    return wt / wt.max()


BLOCKS = ((0, 2, 4), (1, 3, 5))  # the longitudinal and the lateral modes
WEIGHT_EXPONENT = 0.5  # response weights are compressed (sqrt) and floored, so that a
WEIGHT_FLOOR = 0.05  # lightly damped resonance does not make the rest of the band irrelevant


def response_weights(omega, mass_matrix, added_mass, damping, restoring) -> np.ndarray:
    """(W, 6, 6) frequency weights w / sigma_min(Z_b(w)) of each pair, Z = -w^2 (M + A) +
    i w B + C the impedance, Z_b its block of the pair's modes (surge-heave-pitch or
    sway-roll-yaw), scaled by its diagonal so that units do not matter.

    A kernel error dK causes the response error ~ |Z^-1| w dK, so these weights make a fit
    error count as the response error it causes: most at the (coupled) resonances instead of
    at the peak of |K|. Pairs across the blocks get the geometric mean of the two blocks'.
    Each block's weights are normalised to 1, compressed (** WEIGHT_EXPONENT) and floored at
    WEIGHT_FLOOR, so a lightly damped resonance does not make the rest of the band irrelevant.
    """
    w = np.asarray(omega, dtype=float)
    z = (-(w**2)[:, None, None] * (np.asarray(mass_matrix)[None] + added_mass)
         + 1j * w[:, None, None] * damping + np.asarray(restoring)[None])
    per_block = []
    for blk in BLOCKS:
        zb = z[:, blk][:, :, blk]
        d = np.max(np.abs(np.diagonal(zb, axis1=1, axis2=2)), axis=0)
        d = 1.0 / np.sqrt(np.maximum(d, 1e-300))
        zn = zb * d[None, :, None] * d[None, None, :]
        smin = np.linalg.svd(zn, compute_uv=False)[:, -1]
        per_block.append(w / np.maximum(smin, 1e-12 * np.max(smin)))
    dof_w = np.zeros((len(w), 6))
    for blk, wb in zip(BLOCKS, per_block, strict=True):
        wb = (wb / np.max(wb)) ** WEIGHT_EXPONENT
        dof_w[:, list(blk)] = np.maximum(wb, WEIGHT_FLOOR)[:, None]
    return np.sqrt(dof_w[:, :, None] * dof_w[:, None, :])


def fit_radiation(
    omega: np.ndarray,
    added_mass: np.ndarray,
    damping: np.ndarray,
    added_mass_inf: np.ndarray | None = None,
    *,
    tol: float = DEFAULT_TOL,
    max_order: int = DEFAULT_MAX_ORDER,
    threshold: float = DEFAULT_THRESHOLD,
    weights: np.ndarray | None = None,
) -> RadiationStateSpace:
    """Fit all significant pairs of (W, 6, 6) zero-speed A(w), B(w) and assemble a block model.

    weights: optional (W, 6, 6) frequency weights per pair (e.g. `response_weights`).
    A pair (i, j) is fitted when max_w |K_ij| >= threshold * sqrt(max|K_ii| max|K_jj|) (and the
    diagonals are non-zero); others are dropped (listed in `dropped`).
    """
    w = np.asarray(omega, dtype=float)
    am = np.asarray(added_mass, dtype=float)
    bd = np.asarray(damping, dtype=float)
    if am.shape != (len(w), 6, 6) or bd.shape != (len(w), 6, 6):
        raise SeakeepError("radiation fit: added_mass and damping must have shape (W, 6, 6)")
    a_inf_all = None if added_mass_inf is None else np.asarray(added_mass_inf, dtype=float)
    ref_inf = am[-1] if a_inf_all is None else a_inf_all
    mag = np.max(np.abs(bd + 1j * w[:, None, None] * (am - ref_inf[None])), axis=0)
    fits: list[KernelFit] = []
    dropped: list[tuple[int, int]] = []
    for i in range(6):
        for j in range(6):
            ref = np.sqrt(mag[i, i] * mag[j, j])
            if mag[i, j] == 0.0 or ref == 0.0 or mag[i, j] < threshold * ref:
                if mag[i, j] > 0.0:
                    dropped.append((i, j))
                continue
            fits.append(
                fit_kernel(
                    w, am[:, i, j], bd[:, i, j],
                    None if a_inf_all is None else float(a_inf_all[i, j]),
                    tol=tol, max_order=max_order, diagonal=(i == j), pair=(i, j),
                    weights=None if weights is None else weights[:, i, j],
                )
            )
    return assemble(fits, dropped, w)


def assemble(fits: list[KernelFit], dropped=(), omega=None) -> RadiationStateSpace:
    """Block-diagonal state space of a list of pair fits (omega: their data frequencies)."""
    nr = sum(f.order for f in fits)
    a = np.zeros((nr, nr))
    b = np.zeros((nr, 6))
    c = np.zeros((6, nr))
    a_inf = np.zeros((6, 6))
    k = 0
    for f in fits:
        sl = slice(k, k + f.order)
        a[sl, sl] = f.a
        b[sl, f.j] = f.b
        c[f.i, sl] = f.c
        a_inf[f.i, f.j] = f.a_inf
        k += f.order
    return RadiationStateSpace(a=a, b=b, c=c, fits=tuple(fits), a_inf=a_inf,
                               dropped=tuple(dropped), omega=omega)


# ---- speed-dependent terms in displacement form ------------------------------------------

@dataclass(frozen=True)
class DisplacementFit:
    """G(s) = stiffness + damping s + c^T (sI - a)^-1 b: force per unit displacement (N/m ...).

    Used for the speed-dependent radiation terms: for speed power n (1 or 2) and pair (i, j),
    G = -w^2 (A_n(w) - A_n,inf) + i w B_n(w), the part of the force coefficient of U^n beyond
    its infinite-frequency added mass. The realisation is driven by the displacement eta_j.
    """

    i: int
    j: int
    power: int
    order: int
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    stiffness: float
    damping: float
    error: float

    def response(self, omega: np.ndarray) -> np.ndarray:
        w = np.asarray(omega, dtype=float)
        mem = _frequency_response(self.a, self.b, self.c, w) if self.order else 0.0
        return self.stiffness + 1j * w * self.damping + mem

    @property
    def poles(self) -> np.ndarray:
        return np.linalg.eigvals(self.a) if self.order else np.zeros(0)


def _fit_with_den(s, g, den, m, wt):
    """Weighted least squares g ~ c + b s + P(s)/den(s) (deg P < m) -> (num high-first, c, b)."""
    cols = [np.ones_like(s), s]
    if m:
        qs = np.polyval(den, s)
        cols += [s**k / qs for k in range(m)]
    basis = np.stack(cols, axis=1) * wt[:, None]
    lhs = np.concatenate([basis.real, basis.imag])
    rhs = np.concatenate([(g * wt).real, (g * wt).imag])
    sol, *_ = np.linalg.lstsq(lhs, rhs, rcond=None)
    num = sol[2:][::-1] if m else np.zeros(0)
    return num, sol[0], sol[1]


def fit_displacement_kernel(
    omega: np.ndarray,
    g: np.ndarray,
    *,
    tol: float = DEFAULT_TOL,
    max_order: int = DEFAULT_MAX_ORDER,
    pair: tuple[int, int] = (-1, -1),
    power: int = 1,
    weights: np.ndarray | None = None,
) -> DisplacementFit:
    """Fit G(iw) (complex, (W,)) by c + b s + R(s), R strictly proper and stable.

    Order m = 0 (no states: a constant stiffness and damping) up to max_order: the smallest m
    whose normalised error ||G_fit - G|| / ||G|| is below tol, else the least error. The
    linear (Levy/SK) fit of G Q = N (deg N = m + 1) gives c, b from N's two leading
    coefficients; unstable poles are reflected and a bounded stable refinement follows when
    the error is above tol, as in `fit_kernel`. Fits whose memory part overshoots the data's
    maximum by more than OVERSHOOT on the dense grid are rejected. weights: (W,) relative
    frequency weights of the fit and its error (default uniform).
    """
    w = np.asarray(omega, dtype=float)
    gd = np.asarray(g, dtype=complex)
    if gd.shape != w.shape or not np.all(np.isfinite(gd)):
        raise SeakeepError(f"speed-term fit of pair {pair}: data must be finite, shaped omega")
    wt = _weights(weights, w, pair)
    w_ref = float(np.sqrt(w[0] * w[-1]))
    scale = float(np.max(np.abs(gd))) or 1.0
    s = 1j * w / w_ref
    gn = gd / scale
    w_norm = wt / (np.linalg.norm(wt * gn) / np.linalg.norm(gn))
    stall = 0
    s_dense = 1j * _coarse_grid(w) / w_ref
    best = None
    for m in range(0, max_order + 1):
        den = np.array([1.0])
        if m:
            _n, q = _sk_fit(s, gn, m, range(0, m + 2), wt=wt)
            den = _stable_denominator(q)
        num, c0, b0 = _fit_with_den(s, gn, den, m, wt)

        def err_of(num, c0, b0, den, m=m):
            fit = c0 + b0 * s + (np.polyval(num, s) / np.polyval(den, s) if m else 0.0)
            return _error(fit, gn, wt)

        err = err_of(num, c0, b0, den)
        if m and err > tol:
            def project(d, m=m):
                nu, cc, bb = _fit_with_den(s, gn, d, m, wt)
                fit = cc + bb * s + np.polyval(nu, s) / np.polyval(d, s)
                return (fit - gn) * w_norm, np.polyval(nu, s_dense) / np.polyval(d, s_dense)

            den2 = _refine_stable(den, m, w, w_ref, project, passive=False)
            num2, c2, b2 = _fit_with_den(s, gn, den2, m, wt)
            err2 = err_of(num2, c2, b2, den2)
            if err2 < err:
                num, c0, b0, den, err = num2, c2, b2, den2, err2
        if m:
            mem_dense = np.polyval(num, s_dense) / np.polyval(den, s_dense)
            if np.max(np.abs(mem_dense)) > OVERSHOOT:
                continue
            a, b, c = _state_space(np.atleast_1d(num), den, w_ref, scale)
        else:
            a, b, c = np.zeros((0, 0)), np.zeros(0), np.zeros(0)
        cand = DisplacementFit(i=pair[0], j=pair[1], power=power, order=m, a=a, b=b, c=c,
                               stiffness=float(c0) * scale, damping=float(b0) * scale / w_ref,
                               error=err)
        if m:
            cand = DisplacementFit(**{**cand.__dict__,
                                      "error": _error(cand.response(w), gd, wt)})
        if best is None or cand.error < 0.95 * best.error:
            best, stall = cand, 0
        else:
            stall += 1
        if cand.error < tol:
            best = cand
            break
        if stall >= STALL_ORDERS:
            break
    return best


@dataclass(frozen=True)
class SpeedStateSpace:
    """Speed-dependent radiation terms: for n = 1, 2 the force -U^n (A_n,inf nu' + D_n nu +
    S_n eta + c_n x_n), x_n' = a_n x_n + b_n eta (block state spaces driven by displacement).

    damping, stiffness: (3, 6, 6) D_n, S_n (index 0 unused: zeros); a, b, c: per power n the
    block matrices (index 0 unused: empty); fits: all DisplacementFit.
    """

    damping: np.ndarray
    stiffness: np.ndarray
    a: tuple[np.ndarray, np.ndarray, np.ndarray]
    b: tuple[np.ndarray, np.ndarray, np.ndarray]
    c: tuple[np.ndarray, np.ndarray, np.ndarray]
    fits: tuple[DisplacementFit, ...]

    def n_states(self, power: int) -> int:
        return self.a[power].shape[0]

    def response(self, omega: np.ndarray, power: int) -> np.ndarray:
        """Fitted G_n(iw), shape (W, 6, 6)."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        out = np.zeros((len(w), 6, 6), dtype=complex)
        for f in self.fits:
            if f.power == power:
                out[:, f.i, f.j] += f.response(w)
        return out

    def info(self) -> dict:
        return {
            "n_states": [self.n_states(1), self.n_states(2)],
            "pairs": [{"i": f.i, "j": f.j, "power": f.power, "order": f.order,
                       "error": float(f.error), "stiffness": f.stiffness,
                       "damping": f.damping,
                       "max_pole_real": float(np.max(f.poles.real)) if f.order else None}
                      for f in self.fits],
        }


def fit_speed_terms(
    omega: np.ndarray,
    added_mass: np.ndarray,
    damping: np.ndarray,
    added_mass_inf: np.ndarray,
    *,
    speed_ref: float,
    tol: float = DEFAULT_TOL,
    max_order: int = DEFAULT_MAX_ORDER,
    threshold: float = DEFAULT_THRESHOLD,
    weights: np.ndarray | None = None,
) -> SpeedStateSpace:
    """Fit the U^1 and U^2 radiation terms of a database ((3, W, 6, 6) A, B; (3, 6, 6) A_inf).

    A pair (n, i, j) is fitted when speed_ref^n max|G_n,ij| >= threshold *
    sqrt(max|H0_ii| max|H0_jj|), H0 = -w^2 A0 + i w B0 the zero-speed radiation impedance
    (or when that reference is zero and G is not). weights: optional (W, 6, 6) frequency
    weights per pair (e.g. `response_weights` / w: a displacement term dG causes the relative
    response error dG / |Z|).
    """
    w = np.asarray(omega, dtype=float)
    am = np.asarray(added_mass, dtype=float)
    bd = np.asarray(damping, dtype=float)
    ai = np.asarray(added_mass_inf, dtype=float)
    h0 = np.max(np.abs(-(w**2)[:, None, None] * am[0] + 1j * w[:, None, None] * bd[0]), axis=0)
    fits: list[DisplacementFit] = []
    dmp = np.zeros((3, 6, 6))
    stf = np.zeros((3, 6, 6))
    blocks: list = [(np.zeros((0, 0)), np.zeros((0, 6)), np.zeros((6, 0)))]
    for n in (1, 2):
        g_all = -(w**2)[:, None, None] * (am[n] - ai[n][None]) + 1j * w[:, None, None] * bd[n]
        mag = np.max(np.abs(g_all), axis=0)
        pf: list[DisplacementFit] = []
        for i in range(6):
            for j in range(6):
                ref = np.sqrt(h0[i, i] * h0[j, j])
                if mag[i, j] == 0.0 or (ref > 0 and speed_ref**n * mag[i, j] < threshold * ref):
                    continue
                f = fit_displacement_kernel(
                    w, g_all[:, i, j], tol=tol, max_order=max_order, pair=(i, j), power=n,
                    weights=None if weights is None else weights[:, i, j])
                pf.append(f)
                dmp[n, i, j] = f.damping
                stf[n, i, j] = f.stiffness
        nr = sum(f.order for f in pf)
        a = np.zeros((nr, nr))
        b = np.zeros((nr, 6))
        c = np.zeros((6, nr))
        k = 0
        for f in pf:
            sl = slice(k, k + f.order)
            a[sl, sl] = f.a
            b[sl, f.j] = f.b
            c[f.i, sl] = f.c
            k += f.order
        blocks.append((a, b, c))
        fits += pf
    return SpeedStateSpace(damping=dmp, stiffness=stf, a=tuple(x[0] for x in blocks),
                           b=tuple(x[1] for x in blocks), c=tuple(x[2] for x in blocks),
                           fits=tuple(fits))
