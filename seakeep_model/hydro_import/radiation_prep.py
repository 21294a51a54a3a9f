"""What panel-code radiation data need before the state-space fit (motion.radiation).

* Irregular frequencies: a panel method without a lid (Capytaine without `lid_mesh`, WAMIT
  with IRR = 0) has spurious resonances of the interior problem; they show as narrow spikes
  of A(w) and B(w) over one or two frequencies, often with B_ii < 0. `find_irregular`
  removes them: (a) any frequency where a diagonal damping is negative beyond
  NEGATIVE_DAMPING = 5 % of its maximum (impossible for a passive body; coarse meshes give
  small negative roll damping, ~2 %, far from resonance), then (b) iteratively the
  frequency whose diagonal A_ii or B_ii deviates most from the quadratic through its
  neighbours (two on each side, leave-one-out; interior frequencies only), relative to the
  range of that coefficient over the other frequencies, while that deviation exceeds `tol`
  (default SPIKE_TOL = 0.3: smooth but coarsely sampled panel data, 10 frequencies over the
  rise of B from 0 to its peak, deviate by up to ~30 %; irregular-frequency spikes by the
  order of the range).
  At most a third of the frequencies may go. Genuine narrow resonances (moonpools, gaps
  between hulls) look the same: turn removal off (irregular="keep") for such bodies and
  remove the irregular frequencies at the source (a lid: Capytaine `lid_mesh`, WAMIT IRR).
* The neighbourhood of an irregular frequency is contaminated too: the spurious resonance
  has a tail (an unconstrained rational fit of the coarse barge's heave kernel puts a pole
  with damping ratio 0.01 at the irregular frequency, 2.46 rad/s, from data that stop at
  2.3 rad/s). `find_irregular(truncate=True)` therefore drops every frequency above
  (1 - IRREGULAR_MARGIN) times the lowest irregular one (then any number of
  frequencies may be irregular: only the lowest matters) (irregular="truncate", the default);
  the tail extrapolation below takes over from there.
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

SPIKE_TOL = 0.3
IRREGULAR_MARGIN = 0.1
NEGATIVE_DAMPING = 0.05
TAIL_POINTS = 3
TAIL_FACTORS = (1.5, 2.0, 3.0)


def _loo_deviation(w: np.ndarray, q: np.ndarray, k: int) -> float:
    """|q_k - quadratic through up to two neighbours each side| / range(q without k); 0 at
    the first and last frequency (a one-sided extrapolation cannot tell a spike from a
    trend: end points go only by the negative-damping test)."""
    if k in (0, len(w) - 1):
        return 0.0
    idx = [j for j in range(max(0, k - 2), min(len(w), k + 3)) if j != k]
    if len(idx) < 2:
        return 0.0
    deg = min(2, len(idx) - 1)
    coef = np.polyfit(w[idx], q[idx], deg)
    others = np.delete(q, k)
    scale = float(np.ptp(others))
    if scale <= 0.0:
        return 0.0
    return abs(float(q[k] - np.polyval(coef, w[k]))) / scale


def _worst_spike(w: np.ndarray, a: np.ndarray, b: np.ndarray, keep: np.ndarray):
    """(deviation, index into the full grid) of the worst spike among the kept frequencies."""
    best, where = 0.0, -1
    for pos, k in enumerate(keep):
        for q in (a[keep], b[keep]):
            for i in range(6):
                dev = _loo_deviation(w[keep], q[:, i], pos)
                if dev > best:
                    best, where = dev, int(k)
    return best, where


def find_irregular(omega: np.ndarray, added_mass: np.ndarray, damping: np.ndarray,
                   tol: float = SPIKE_TOL, truncate: bool = False) -> list[int]:
    """Indices of the frequencies to drop (see the module docstring); (W,), (W, 6, 6) arrays.

    truncate=False: the negative-damping frequencies and, one by one, the spikes (at most a
    third of the grid, else a SeakeepError). truncate=True: the spikes are first judged on
    the full grid (so the point next to a negative-damping one keeps its neighbours), then
    everything from (1 - IRREGULAR_MARGIN) x the lowest flagged frequency up is dropped (no
    second search below the cut: with fewer neighbours it would cascade on coarse grids).
    """
    w = np.asarray(omega, dtype=float)
    a = np.diagonal(np.asarray(added_mass, dtype=float), axis1=1, axis2=2)  # (W, 6)
    b = np.diagonal(np.asarray(damping, dtype=float), axis1=1, axis2=2)
    bmax = np.max(np.abs(b), axis=0)
    neg = np.any((b < -NEGATIVE_DAMPING * bmax[None]) & (bmax[None] > 0), axis=1)
    drop = {int(k) for k in np.flatnonzero(neg)}
    if truncate:
        flagged = set(drop)
        for k in range(len(w)):
            if max(_loo_deviation(w, q[:, i], k) for q in (a, b) for i in range(6)) > tol:
                flagged.add(k)
        if flagged:
            cut = (1.0 - IRREGULAR_MARGIN) * w[min(flagged)]
            drop = {int(k) for k in np.flatnonzero(w >= cut)}
        return sorted(drop)
    limit = len(w) // 3
    while len(drop) <= limit:
        keep = np.array([k for k in range(len(w)) if k not in drop])
        dev, where = _worst_spike(w, a, b, keep)
        if dev <= tol:
            break
        drop.add(where)
    if len(drop) > limit:
        raise SeakeepError(f"radiation data: {len(drop)} of {len(w)} frequencies look irregular "
                           "(spikes or negative damping); check the file, or pass "
                           "irregular='keep' or 'truncate'")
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

