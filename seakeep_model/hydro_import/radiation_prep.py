"""What panel-code radiation data need before the state-space fit (motion.radiation).

* Irregular frequencies: a panel method without a lid (Capytaine without `lid_mesh`, WAMIT
  with IRR = 0) has spurious resonances of the interior problem; they show as narrow spikes
  of A(w) and B(w) over one or two frequencies, often with B_ii < 0. `find_irregular`
  removes them: (a) any frequency where a diagonal damping is negative beyond
  NEGATIVE_DAMPING of its maximum (impossible for a passive body), then (b) iteratively the
  frequency whose diagonal A_ii or B_ii deviates most from the quadratic through its
  neighbours (two on each side, leave-one-out), relative to the range of that coefficient
  over the other frequencies, while that deviation exceeds `tol` (default SPIKE_TOL: smooth
  panel data sampled at 10+ frequencies deviate by a few per cent; irregular-frequency
  spikes by tens of per cent or more). At most a third of the frequencies may go.
  Genuine narrow resonances (moonpools, gaps between hulls) look the same: turn removal off
  (irregular="keep") for such bodies and remove the irregular frequencies at the source
  (a lid).
* A_inf: taken from the data when it has the infinite frequency (Capytaine omega = inf,
  WAMIT PER = 0); otherwise `tail_added_mass_inf` fits A(w) = A_inf + c / w^2 (the
  high-frequency form of a strictly proper rational kernel, K(s) ~ c1/s: Im K = w (A - A_inf)
  ~ -c1/w) by least squares over the last TAIL_POINTS frequencies of every pair.
* Truncated range: `extend_tail` appends TAIL_FACTORS * w_max with A = A_inf + (A(w_max) -
  A_inf) (w_max/w)^2 and B = B(w_max) (w_max/w)^2 (the same rational form: Re K ~ -c2/w^2),
  so the fit sees the decay beyond the data instead of leaving it free.
"""

from __future__ import annotations

import numpy as np

from seakeep_model.errors import SeakeepError

SPIKE_TOL = 0.25
NEGATIVE_DAMPING = 0.02
TAIL_POINTS = 3
TAIL_FACTORS = (1.5, 2.0, 3.0)


def _loo_deviation(w: np.ndarray, q: np.ndarray, k: int) -> float:
    """|q_k - quadratic (or line) through up to two neighbours each side| / range(q without k)."""
    idx = [j for j in range(max(0, k - 2), min(len(w), k + 3)) if j != k]
    if len(idx) < 2:
        return 0.0
    deg = min(2, len(idx) - 1)
    coef = np.polyfit(w[idx], q[idx], deg)
    others = np.delete(q, k)
    scale = float(np.ptp(others))
    if scale <= 0.0:
        return 0.0
    dev = abs(float(q[k] - np.polyval(coef, w[k]))) / scale
    edge = k in (0, len(w) - 1)  # one-sided extrapolation: be twice as lenient
    return dev / 2.0 if edge else dev


def find_irregular(omega: np.ndarray, added_mass: np.ndarray, damping: np.ndarray,
                   tol: float = SPIKE_TOL) -> list[int]:
    """Indices of the frequencies to drop (see the module docstring); (W,), (W, 6, 6) arrays."""
    w = np.asarray(omega, dtype=float)
    a = np.diagonal(np.asarray(added_mass, dtype=float), axis1=1, axis2=2)  # (W, 6)
    b = np.diagonal(np.asarray(damping, dtype=float), axis1=1, axis2=2)
    bmax = np.max(np.abs(b), axis=0)
    neg = np.any((b < -NEGATIVE_DAMPING * bmax[None]) & (bmax[None] > 0), axis=1)
    drop = sorted(int(k) for k in np.flatnonzero(neg))
    limit = len(w) // 3
    while len(drop) <= limit:
        keep = np.array([k for k in range(len(w)) if k not in drop])
        best, where = 0.0, -1
        for pos, k in enumerate(keep):
            for q in (a[keep], b[keep]):
                for i in range(6):
                    dev = _loo_deviation(w[keep], q[:, i], pos)
                    if dev > best:
                        best, where = dev, int(k)
        if best <= tol:
            break
        drop.append(where)
    if len(drop) > limit:
        raise SeakeepError(f"radiation data: {len(drop)} of {len(w)} frequencies look irregular "
                           "(spikes or negative damping); check the file, or pass "
                           "irregular='keep'")
    return sorted(drop)


def tail_added_mass_inf(omega: np.ndarray, added_mass: np.ndarray) -> np.ndarray:
    """(6, 6) A_inf from A = A_inf + c/w^2 fitted over the last TAIL_POINTS frequencies."""
    w = np.asarray(omega, dtype=float)[-TAIL_POINTS:]
    am = np.asarray(added_mass, dtype=float)[-TAIL_POINTS:].reshape(len(w), 36)
    basis = np.stack([np.ones_like(w), 1.0 / w**2], axis=1)
    sol, *_ = np.linalg.lstsq(basis, am, rcond=None)
    return sol[0].reshape(6, 6)


def extend_tail(omega: np.ndarray, added_mass: np.ndarray, damping: np.ndarray,
                added_mass_inf: np.ndarray):
    """(omega, A, B) with TAIL_FACTORS * w_max appended (see the module docstring)."""
    w = np.asarray(omega, dtype=float)
    wt = w[-1] * np.asarray(TAIL_FACTORS)
    r = (w[-1] / wt)[:, None, None] ** 2
    a_t = added_mass_inf[None] + (added_mass[-1] - added_mass_inf)[None] * r
    b_t = damping[-1][None] * r
    return (np.concatenate([w, wt]), np.concatenate([added_mass, a_t]),
            np.concatenate([damping, b_t]))
