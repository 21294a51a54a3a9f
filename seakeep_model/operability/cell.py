"""One cell of an operability sweep: one speed and one heading, every Tp and every criterion.

The RAOs of the cell are solved once (strip.rao.solve_rao on the sweep's StripModel), then
for every criterion the transfer function H(w) of its quantity (per unit wave amplitude) and
the encounter moments of its response to a sea of Hs = 1 m at every Tp of the scatter table:

    m_n(Tp) = int sum_d  w_d |we(w, mu_d)|^n |H(w, mu_d)|^2 S_1(w; Tp) dw     (n = 0, 2, 4)

(Simpson's rule on the wave-frequency grid, as strip.statistics; directions mu_d with weights
w_d: the heading alone for long-crested seas, a cos-2s quadrature otherwise). Linear theory
makes every m_n proportional to Hs^2, so each criterion gives a closed-form limiting Hs:

    amplitudes (roll, pitch, heave, accelerations):  Hs_lim = limit / (c sqrt(m0_1)),
        c = 1 (rms), 2 (significant amplitude), 4 (significant double amplitude)
    deck wetness, probability P_lim, freeboard F:    Hs_lim = F / sqrt(2 m0_1 ln(1/P_lim))
    slamming (Ochi), draft T, threshold v:           Hs_lim = sqrt((T^2/m0_1 + v^2/m2_1)
                                                                  / (2 ln(1/P_lim)))
    events per hour N_lim: P_lim = N_lim / nu, nu = 3600 sqrt(m2_1/m0_1) / (2 pi) (the
        up-crossing rate of the relative motion, independent of Hs); never exceeded if >= 1
    MSI, limit M %:  Hs_lim = a_lim(we) / a_1, a_1 = sqrt(2/pi) sqrt(m4_1) (mean |acc|),
        we = sqrt(m4_1/m2_1), a_lim from msi.msi_limit_acceleration
Hs_lim = inf where the response vanishes (the criterion can never be exceeded).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import simpson

from seakeep_model.operability.criteria import AMPLITUDE_FACTOR, ResolvedCriterion
from seakeep_model.operability.msi import (
    MEAN_ABS_OVER_RMS,
    motion_sickness_incidence,
    msi_limit_acceleration,
)

DOF_INDEX = {"heave": 2, "roll": 3, "pitch": 4}


@dataclass(frozen=True)
class CellResult:
    """hs_limit (C, T) m: limiting Hs per criterion and Tp; unit_value (C, T): each
    criterion's measure in a sea of Hs = 1 m (SI: rad, m, m/s^2, probability, 1/h, %)."""

    speed_index: int
    heading_index: int
    hs_limit: np.ndarray
    unit_value: np.ndarray


def _transfer(rc: ResolvedCriterion, ds, motions: dict) -> np.ndarray:
    """(D, W) complex transfer function of the criterion's quantity per unit wave amplitude."""
    from seakeep_model.strip.rao import point_motion

    rao = ds["rao"].values[0]                                    # (D, W, 6)
    if rc.quantity in DOF_INDEX:
        return rao[..., DOF_INDEX[rc.quantity]]
    if rc.point not in motions:
        motions[rc.point] = point_motion(ds, rc.point)
    pm = motions[rc.point]
    if rc.quantity == "vertical_acceleration":
        return pm["acceleration"].values[0, ..., 2]
    if rc.quantity == "lateral_acceleration":
        acc = pm["acceleration"].values[0, ..., 1]
        return acc - rc.g * rao[..., 3] if rc.include_gravity else acc
    if rc.quantity in ("slamming", "deck_wetness"):
        return pm["relative_motion"].values[0]
    if rc.quantity == "msi":
        return pm["displacement"].values[0, ..., 2]
    raise ValueError(rc.quantity)  # pragma: no cover - validated on load


def moments(h: np.ndarray, we: np.ndarray, weights: np.ndarray, omega: np.ndarray,
            unit_spectra: np.ndarray) -> dict[int, np.ndarray]:
    """{n: (T,)} encounter moments m0, m2, m4 of |h|^2 (D, W) in the seas (T, W)."""
    h2 = np.abs(h) ** 2
    awe = np.abs(we)
    out = {}
    for n in (0, 2, 4):
        g = np.einsum("d,dw->w", weights, awe**n * h2)          # (W,)
        out[n] = simpson(g[None, :] * unit_spectra, x=omega, axis=-1)
    return out


def _limits(rc: ResolvedCriterion, m: dict[int, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """(hs_limit (T,), unit_value (T,)) of one criterion from its unit-Hs moments."""
    m0, m2, m4 = m[0], m[2], m[4]
    pos = m0 > 0
    safe0 = np.where(pos, m0, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        if rc.statistic in AMPLITUDE_FACTOR:
            value = AMPLITUDE_FACTOR[rc.statistic] * np.sqrt(m0)
            return np.where(value > 0, rc.limit / np.where(value > 0, value, 1.0), np.inf), value
        if rc.quantity in ("slamming", "deck_wetness"):
            nu = np.where(pos, 3600.0 * np.sqrt(m2 / safe0) / (2 * math.pi), 0.0)
            if rc.quantity == "deck_wetness":
                q = rc.freeboard**2 / safe0                                 # -2 ln P at Hs=1
            else:
                q = rc.draft**2 / safe0 + rc.threshold_velocity**2 / np.where(m2 > 0, m2, 1.0)
            p1 = np.where(pos, np.exp(-0.5 * q), 0.0)
            if rc.statistic == "per_hour":
                p_lim = np.where(nu > 0, rc.limit / np.where(nu > 0, nu, 1.0), np.inf)
                value = p1 * nu
            else:
                p_lim = np.full_like(m0, rc.limit)
                value = p1
            ok = pos & (p_lim < 1.0)
            hs = np.where(ok, np.sqrt(q / (2.0 * np.log(1.0 / np.where(ok, p_lim, 0.5)))),
                          np.inf)
            return hs, value
        if rc.quantity == "msi":
            a1 = MEAN_ABS_OVER_RMS * np.sqrt(m4)
            ok = (a1 > 0) & (m2 > 0)
            we = np.sqrt(np.where(ok, m4 / np.where(m2 > 0, m2, 1.0), 1.0))
            a_lim = msi_limit_acceleration(rc.limit, we, rc.g)
            hs = np.where(ok, a_lim / np.where(ok, a1, 1.0), np.inf)
            value = np.where(ok, motion_sickness_incidence(a1, we, rc.g), 0.0)
            return hs, value
    raise ValueError(rc.statistic)  # pragma: no cover - validated on load


def evaluate_cell(model, omega: np.ndarray, speed: float, heading_deg: float,
                  offsets_deg: np.ndarray, weights: np.ndarray,
                  criteria: tuple[ResolvedCriterion, ...], unit_spectra: np.ndarray,
                  speed_index: int = 0, heading_index: int = 0) -> CellResult:
    """Limiting Hs (C, T) of every criterion at one speed (m/s) and heading (deg, mu).

    model: the sweep's StripModel; omega (W,) rad/s; offsets_deg/weights (D,): the sea's
    directions about the heading and their weights (sum 1); unit_spectra (T, W) at Hs = 1 m.
    """
    from seakeep_model.strip.rao import solve_rao

    ds = solve_rao(model, omega, heading_deg + np.asarray(offsets_deg, dtype=float), [speed])
    we = ds["omega_e"].values[0]                                  # (D, W)
    motions: dict = {}
    hs = np.empty((len(criteria), unit_spectra.shape[0]))
    val = np.empty_like(hs)
    for i, rc in enumerate(criteria):
        m = moments(_transfer(rc, ds, motions), we, weights, omega, unit_spectra)
        hs[i], val[i] = _limits(rc, m)
    return CellResult(speed_index, heading_index, hs, val)
