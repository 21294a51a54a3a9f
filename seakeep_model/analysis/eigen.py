"""Eigen-analysis of a linearised ship: natural frequencies, damping ratios, mode shapes,
stability, set beside the one-degree-of-freedom estimates.

For each eigenvalue lambda of A (one per complex pair, Im >= 0):
    natural frequency wn = |lambda| (rad/s), damping ratio zeta = -Re(lambda)/|lambda|,
    damped frequency wd = Im(lambda), period 2 pi / wd (oscillatory modes).
Mode shape: the six displacement components of the right eigenvector (states motion.*),
scaled so that the dominant component is 1 (complex: relative amplitude and phase).
Participation: the kinetic-energy share m_j |v_j|^2 / sum_k m_k |v_k|^2 with m_j the diagonal
of M + A_inf(U) (recovered from the linear model: d nu'/d force.external = (M + A_inf)^-1), a
unit-consistent measure of which DOF dominates.
Modal magnification: how strongly the mode shows in the response of the motions to external
forces. With the residue R = C_motion v w^H B_force / (w^H v) made dimensionless by the same
masses, Rn_ji = R_ji sqrt(m_j m_i), the peak of the mode's term |Rn|/|Re lambda| times wn^2 is
~ 1/(2 zeta) for a lightly damped 1-DOF oscillator; modes of the radiation memory show small
values. A mode is a "ship" mode when this exceeds SHIP_MODE_MAGNIFICATION.
Rigid-body modes: surge, sway and yaw have no hydrostatic restoring, so A has eigenvalues at 0
(position, and at zero speed velocity too, since the memory kernel has K(0) = 0). Eigenvalues
with |lambda| < zero_tol are not listed as modes (they are not oscillations; their
eigenvectors are ill-conditioned Jordan vectors); instead each DOF free of restoring (read
from the null space of A) gets one entry of kind "rigid-body", with no natural period or
damping ratio (rigid_body_dofs also gives the number of zero eigenvalues).
Unstable modes (Re lambda > zero_tol) are flagged; at forward speed the strip-theory speed
terms (Munk moment -U^2 A22 in yaw, U B22 sway-yaw coupling) can make the bare hull's sway-yaw
motion unstable, since the model has no rudder or keel lift proportional to drift.

One-DOF estimates (heave, roll, pitch): the oscillator a x'' + b x' + c x with the same rigid-
body mass/inertia, the database's added mass and damping of that DOF at its own natural
frequency (solved: wn^2 (M_jj + A_jj(wn, U)) = C_jj), the viscous damping and the hydrostatic
restoring C_jj (seakeep_model.motion.oscillator.Oscillator), all about the centre of gravity
(matrices moved from the reference point by H^T K H): a free ship rolls about an axis near G,
and roll about the waterline origin would carry the sway-roll coupling m zG as roll inertia.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.optimize

from seakeep_model.analysis.linearize import LinearModel
from seakeep_model.errors import SeakeepError
from seakeep_model.motion.oscillator import Oscillator
from seakeep_model.strip.database import DOF_NAMES

ZERO_TOL = 1e-5            # rad/s: |lambda| below this is a rigid-body (zero) mode
SHIP_MODE_MAGNIFICATION = 0.5
EXTERNAL = tuple(f"force.external.{n}" for n in "xyzkmn")
MOTIONS = tuple(f"motion.{d}" for d in DOF_NAMES)


@dataclass(frozen=True)
class Mode:
    """One eigenvalue (complex pairs listed once, Im >= 0) and its mode shape."""

    eigenvalue: complex
    kind: str                      # "oscillatory", "aperiodic" or "rigid-body"
    natural_frequency: float       # rad/s (|lambda|; nan for rigid-body)
    damping_ratio: float           # -Re/|lambda| (nan for rigid-body)
    damped_frequency: float        # Im lambda, rad/s
    period: float                  # 2 pi / Im lambda, s (inf if not oscillatory)
    shape: np.ndarray              # (6,) complex displacement, dominant component = 1
    participation: np.ndarray      # (6,) kinetic-energy shares, sum 1
    magnification: float           # modal magnification (see module docstring); nan if rigid
    stable: bool

    @property
    def dominant(self) -> str:
        """Name of the DOF with the largest kinetic-energy share."""
        return DOF_NAMES[int(np.argmax(self.participation))]

    @property
    def is_ship_mode(self) -> bool:
        return self.kind != "rigid-body" and self.magnification >= SHIP_MODE_MAGNIFICATION


def dof_masses(lin: LinearModel) -> np.ndarray:
    """(6,) diagonal of M + A_inf(U) at the operating point (kg, kg m^2)."""
    rows = [lin.states.index(f"velocity.{d}") for d in DOF_NAMES]
    cols = [lin.input_index(n) for n in EXTERNAL]
    inv = np.asarray(lin.sys.B)[np.ix_(rows, cols)]
    return np.diag(np.linalg.inv(inv)).copy()


def static_stiffness(lin: LinearModel) -> np.ndarray:
    """(6, 6) the restoring the linear model offers to a steady displacement eta (N/m ...):
    with nu = 0 and the internal (memory) states z at rest, z = -A_zz^-1 A_z,eta eta, so
    nu' = -(M + A_inf)^-1 K eta, K = -(M + A_inf) (A_nu,eta - A_nu,z A_zz^-1 A_z,eta)."""
    a = np.asarray(lin.sys.A, dtype=float)
    pos = [lin.states.index(f"motion.{d}") for d in DOF_NAMES]
    vel = [lin.states.index(f"velocity.{d}") for d in DOF_NAMES]
    rest = [k for k in range(a.shape[0]) if k not in pos and k not in vel]
    a_ve = a[np.ix_(vel, pos)]
    if rest:
        a_ve = a_ve - a[np.ix_(vel, rest)] @ np.linalg.solve(a[np.ix_(rest, rest)],
                                                             a[np.ix_(rest, pos)])
    cols = [lin.input_index(n) for n in EXTERNAL]
    minv = np.asarray(lin.sys.B)[np.ix_(vel, cols)]
    return -np.linalg.solve(minv, a_ve)


def rigid_body_dofs(lin: LinearModel, zero_tol: float = ZERO_TOL) -> tuple[tuple[str, ...], int]:
    """(DOFs free of restoring, number of zero eigenvalues |lambda| < zero_tol).

    The free DOFs are those in the null space of the mass-normalised static stiffness
    (static_stiffness; a displacement that no force resists, to zero_tol^2), not read from
    the eigenvectors of the zero eigenvalues, which form Jordan blocks (position and velocity)
    whose computed eigenvectors are ill-conditioned and arbitrary within the block."""
    a = np.asarray(lin.sys.A, dtype=float)
    n_zero = int(np.sum(np.abs(np.linalg.eigvals(a)) < zero_tol))
    sq = np.sqrt(np.abs(dof_masses(lin)))
    k = static_stiffness(lin) / np.outer(sq, sq)          # 1/s^2
    # a direction is free when its mass-normalised stiffness is below zero_tol^2 (a natural
    # frequency below zero_tol) or at round-off of the largest
    _, sv, vt = np.linalg.svd(k)
    null = vt[sv < max(zero_tol**2, 1e-12 * sv.max())].T
    if null.size == 0:
        return (), n_zero
    energy = np.sum(null**2, axis=1)
    free = tuple(d for d, e in zip(DOF_NAMES, energy, strict=True) if e > 1e-6)
    return free, n_zero


def modes(lin: LinearModel, zero_tol: float = ZERO_TOL) -> list[Mode]:
    """The modes of `lin` (needs the force.external.* inputs and motion.* states): first one
    "rigid-body" entry per DOF free of restoring (eigenvalue 0, unit shape; see
    rigid_body_dofs), then every eigenvalue with |lambda| >= zero_tol (complex pairs once),
    sorted by natural frequency."""
    a = np.asarray(lin.sys.A, dtype=float)
    mass = dof_masses(lin)
    lam, vl, vr = scipy.linalg.eig(a, left=True, right=True)
    mrows = [lin.states.index(n) for n in MOTIONS]
    crow = np.zeros((6, a.shape[0]))
    crow[np.arange(6), mrows] = 1.0
    bcol = np.asarray(lin.sys.B)[:, [lin.input_index(n) for n in EXTERNAL]]
    sq = np.sqrt(np.abs(mass))
    out = []
    for dof in rigid_body_dofs(lin, zero_tol)[0]:
        unit = np.zeros(6)
        unit[DOF_NAMES.index(dof)] = 1.0
        out.append(Mode(0j, "rigid-body", np.nan, np.nan, 0.0, np.inf, unit.astype(complex),
                        unit, np.nan, True))
    for k, ev in enumerate(lam):
        if ev.imag < -1e-12 * max(1.0, abs(ev)) or abs(ev) < zero_tol:
            continue
        v = vr[mrows, k]
        energy = np.abs(mass) * np.abs(v) ** 2
        part = energy / energy.sum() if energy.sum() > 0 else np.full(6, np.nan)
        big = int(np.argmax(np.abs(v) * sq))
        shape = v / v[big] if v[big] != 0 else v
        w = vl[:, k]
        den = np.conj(w) @ vr[:, k]
        res = np.outer(crow @ vr[:, k], np.conj(w) @ bcol) / den
        rn = np.abs(res) * np.outer(sq, sq)
        wn = abs(ev)
        magn = float(np.max(rn) * wn / max(abs(ev.real), 1e-300) * wn)
        oscill = ev.imag > 1e-9 * wn
        out.append(Mode(
            eigenvalue=complex(ev), kind="oscillatory" if oscill else "aperiodic",
            natural_frequency=float(wn), damping_ratio=float(-ev.real / wn),
            damped_frequency=float(ev.imag) if oscill else 0.0,
            period=float(2 * np.pi / ev.imag) if oscill else np.inf,
            shape=shape, participation=part, magnification=magn,
            stable=bool(ev.real <= zero_tol)))
    out.sort(key=lambda m: (m.kind != "rigid-body", np.nan_to_num(m.natural_frequency)))
    return out


def ship_mode(mode_list: list[Mode], dof: str) -> Mode | None:
    """The oscillatory ship mode dominated by `dof` with the largest magnification."""
    cand = [m for m in mode_list if m.kind == "oscillatory" and m.is_ship_mode
            and m.dominant == dof]
    return max(cand, key=lambda m: m.magnification) if cand else None


def centre_of_gravity(mass_matrix: np.ndarray) -> np.ndarray:
    """(3,) position of G (m, body axes) from a rigid-body mass matrix about the reference
    point: M[:3, 3:] = -m S(r_G)."""
    m = float(mass_matrix[0, 0])
    s = -np.asarray(mass_matrix)[:3, 3:] / m
    return np.array([s[2, 1], s[0, 2], s[1, 0]])


def shift_to(point: np.ndarray) -> np.ndarray:
    """H (6, 6) with x_ref = H x_point for small motions (translations at the reference point
    from those at `point` r: v_ref = v_r + r x omega); matrices move as H^T K H."""
    r = np.asarray(point, dtype=float)
    h = np.eye(6)
    h[:3, 3:] = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    return h


def one_dof_oscillator(db, dof: str, speed: float = 0.0) -> Oscillator | None:
    """The 1-DOF oscillator of heave, roll or pitch about the centre of gravity (see the module
    docstring); None if the DOF has no positive restoring."""
    j = DOF_NAMES.index(dof)
    h = shift_to(centre_of_gravity(db.mass_matrix))

    def move(k: np.ndarray) -> np.ndarray:
        return np.einsum("ai,...ab,bj->...ij", h, k, h)

    c = float(move(np.asarray(db.restoring))[j, j])
    if c <= 0.0:
        return None
    m = float(move(np.asarray(db.mass_matrix))[j, j])
    grid = np.asarray(db.omega_e, dtype=float)
    a_j = move(db.added_mass_at(speed))[:, j, j]
    b_j = move(db.damping_at(speed) + np.asarray(db.viscous_damping)[None])[:, j, j]

    def resid(w: float) -> float:
        return w * w * (m + float(np.interp(w, grid, a_j))) - c

    lo, hi = grid[0], grid[-1]
    if resid(lo) > 0 or resid(hi) < 0:
        raise SeakeepError(f"1-DOF {dof} natural frequency outside the database's "
                           f"encounter-frequency grid [{lo:g}, {hi:g}] rad/s")
    wn = scipy.optimize.brentq(resid, lo, hi, xtol=1e-12, rtol=1e-12)
    a = m + float(np.interp(wn, grid, a_j))
    b = max(float(np.interp(wn, grid, b_j)), 0.0)
    return Oscillator(a=a, b=b, c=c)


def comparison(lin: LinearModel, db, hull=None) -> list[dict]:
    """Coupled ship modes of heave, roll and pitch beside the 1-DOF oscillator estimates (and
    the book's strip estimates of seakeep_model.motion.estimates.natural_periods when a Hull is
    given). Periods s, frequencies rad/s; missing values nan."""
    found = modes(lin)
    book = {}
    if hull is not None:
        from seakeep_model.motion.estimates import natural_periods

        book = natural_periods(hull)
    rows = []
    for dof in ("heave", "roll", "pitch"):
        m = ship_mode(found, dof)
        osc = one_dof_oscillator(db, dof, lin.point.speed)
        rows.append({
            "dof": dof,
            "coupled_period": m.period if m else np.nan,
            "coupled_natural_frequency": m.natural_frequency if m else np.nan,
            "coupled_damping_ratio": m.damping_ratio if m else np.nan,
            "coupled_participation": float(m.participation[DOF_NAMES.index(dof)])
            if m else np.nan,
            "oscillator_period": osc.natural_period if osc else np.nan,
            "oscillator_damping_ratio": osc.damping_factor if osc else np.nan,
            "book_period": float(book.get(f"period_{dof}", np.nan)),
        })
    return rows
