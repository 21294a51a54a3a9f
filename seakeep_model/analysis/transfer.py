"""Transfer functions of the linearised ship: wave -> motion RAOs, actuator -> motion,
magnification factors, static gains with free rigid-body modes, roll-rate fin feedback.

Wave -> motion. The excitation inputs `excitation.*` carry the wave force; the runtime fills
them from the complex excitation table X(w, mu, U) (force per unit wave amplitude, phase a lead
over the wave elevation at the origin). For a regular wave of frequency w the force oscillates
at the encounter frequency we = w - k U cos mu, so the motion RAO is

    rao(w) = H_exc->motion(i we) X(w, mu, U),        x(t) = Re{rao za e^{i we t}},

H(s) = C (sI - A)^-1 B + D of the linear model (actuators fixed). With the table's own grid
frequencies no interpolation enters; between them X is interpolated as the runtime does
(seakeep_model.motion.excitation.ExcitationTable.interpolate). A negative we (fast following
seas) uses H(i we) = conj(H(-i we)), consistent with the e^{i we t} convention.

Magnification factor (book eq. 4.8a generalised): |response| / |static response to the same
force amplitude|; for a DOF j with restoring C_jj and force X_j the static amplitude is
|X_j| / C_jj; for an actuator the static response is the DC gain.

Static (DC) gain with free modes: surge, sway and yaw have no restoring, so A is singular and
(-A)^-1 does not exist; the steady response y = C x + D u with A x + B u = 0 is still unique
when the outputs do not see the null space of A (e.g. roll under a fin moment, whose sway and
yaw drift are free). `static_gain` solves it by least squares and checks both conditions.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import control
import numpy as np
import scipy.linalg

from seakeep_model.analysis.linearize import LinearModel, label
from seakeep_model.errors import SeakeepError
from seakeep_model.strip.database import DOF_NAMES
from seakeep_model.strip.excitation import wave_number

EXCITATION_INPUTS = ("excitation.force.x", "excitation.force.y", "excitation.force.z",
                     "excitation.moment.k", "excitation.moment.m", "excitation.moment.n")
MOTION_OUTPUTS = tuple(f"motion.{d}" for d in DOF_NAMES)


def frequency_response(lin: LinearModel, inputs: Sequence[str], outputs: Sequence[str],
                       omega) -> np.ndarray:
    """H(i w) (W, ny, nu) complex from the named inputs to the named outputs at real
    frequencies omega (rad/s, any sign; w = 0 needs a regular A)."""
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    iu = [lin.input_index(n) for n in inputs]
    iy = [lin.output_index(n) for n in outputs]
    a = np.asarray(lin.sys.A)
    b = np.asarray(lin.sys.B)[:, iu]
    c = np.asarray(lin.sys.C)[iy, :]
    d = np.asarray(lin.sys.D)[np.ix_(iy, iu)]
    # one Hessenberg reduction, then a cheap solve per frequency
    hess, q = scipy.linalg.hessenberg(a, calc_q=True)
    bq = q.T @ b
    cq = c @ q
    eye = np.eye(a.shape[0])
    out = np.empty((len(w), len(iy), len(iu)), dtype=complex)
    for k, wk in enumerate(w):
        out[k] = cq @ np.linalg.solve(1j * wk * eye - hess, bq) + d
    return out


def encounter(omega, heading_deg: float, speed: float, g: float = 9.81,
              depth: float = math.inf) -> np.ndarray:
    """we = w - k U cos mu (rad/s), k from the dispersion relation."""
    w = np.asarray(omega, dtype=float)
    k = wave_number(w, g, depth)
    return w - k * speed * math.cos(math.radians(heading_deg))


def wave_rao(lin: LinearModel, omega, heading_deg: float | None = None, g: float = 9.81,
             depth: float = math.inf, outputs: Sequence[str] = MOTION_OUTPUTS
             ) -> tuple[np.ndarray, np.ndarray]:
    """(rao (W, len(outputs)) complex per unit wave amplitude, we (W,)) of the linear model in
    regular waves of frequencies omega (rad/s) at heading mu (deg; default the operating
    point's) and the operating point's speed. m/m for translations, rad/m for rotations."""
    mu = lin.point.heading_deg if heading_deg is None else float(heading_deg)
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    speed = lin.point.speed
    we = encounter(w, mu, speed, g, depth)
    x = lin.model.excitation.interpolate(w, np.full(len(w), mu), speed)      # (W, 6)
    h = frequency_response(lin, EXCITATION_INPUTS, outputs, we)               # (W, ny, 6)
    return np.einsum("wij,wj->wi", h, x), we


def wave_force(lin: LinearModel, omega, heading_deg: float | None = None) -> np.ndarray:
    """X(w, mu, U) (W, 6) complex excitation per unit wave amplitude of the model's table."""
    mu = lin.point.heading_deg if heading_deg is None else float(heading_deg)
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    return lin.model.excitation.interpolate(w, np.full(len(w), mu), lin.point.speed)


def restoring_diagonal(lin: LinearModel) -> np.ndarray:
    """(6,) C_jj(U) of the linear model (N/m, N m/rad): -(M + A_inf) times d nu'/d eta."""
    pos = [lin.states.index(f"motion.{d}") for d in DOF_NAMES]
    vel = [lin.states.index(f"velocity.{d}") for d in DOF_NAMES]
    ext = [lin.input_index(f"force.external.{n}") for n in "xyzkmn"]
    a = np.asarray(lin.sys.A)
    minv = np.asarray(lin.sys.B)[np.ix_(vel, ext)]
    c = -np.linalg.solve(minv, a[np.ix_(vel, pos)])
    return np.diag(c).copy()


def wave_magnification(lin: LinearModel, omega, heading_deg: float | None = None, g=9.81,
                       depth=math.inf) -> np.ndarray:
    """(W, 6) |rao_j| C_jj / |X_j|: the motion over its static value under the same force
    amplitude (nan where C_jj <= 0 or X_j = 0)."""
    rao, _ = wave_rao(lin, omega, heading_deg, g, depth)
    x = wave_force(lin, omega, heading_deg)
    c = restoring_diagonal(lin)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.abs(rao) * c[None, :] / np.abs(x)
    out[:, c <= 0] = np.nan
    return np.where(np.abs(x) > 0, out, np.nan)


def actuator_magnification(lin: LinearModel, inp: str, out: str, omega) -> np.ndarray:
    """(W,) |H(i w)| / |H(0)| of inp -> out (H(0) by static_gain, free drift allowed)."""
    h = frequency_response(lin, [inp], [out], omega)[:, 0, 0]
    dc = static_gain(lin, [inp], [out])[0, 0]
    if dc == 0.0:
        raise SeakeepError(f"{inp} -> {out}: zero static gain (no actuator effect at this "
                           "speed?), no magnification factor")
    return np.abs(h) / abs(dc)


def static_gain(lin: LinearModel, inputs: Sequence[str], outputs: Sequence[str],
                rtol: float = 1e-8) -> np.ndarray:
    """DC gain (ny, nu) with A possibly singular (free rigid-body modes).

    Steady state: nu = 0, the internal (memory) states z at rest for the displacement eta and
    input u, z = -A_zz^-1 (A_z,eta eta + B_z u), and the 6 force balances
        K_r eta = -b_r u,   K_r = A_nu,eta - A_nu,z A_zz^-1 A_z,eta,
                            b_r = B_nu - A_nu,z A_zz^-1 B_z,
    solved by least squares (mass-normalised, so that the free DOFs' zero rows are exact
    zeros, not round-off). Raises SeakeepError if no steady state exists (the input pushes a
    free DOF) or the outputs are not unique (they see a free displacement)."""
    iu = [lin.input_index(n) for n in inputs]
    iy = [lin.output_index(n) for n in outputs]
    a = np.asarray(lin.sys.A)
    b = np.asarray(lin.sys.B)[:, iu]
    c = np.asarray(lin.sys.C)[iy, :]
    d = np.asarray(lin.sys.D)[np.ix_(iy, iu)]
    pos = [lin.states.index(f"motion.{n}") for n in DOF_NAMES]
    vel = [lin.states.index(f"velocity.{n}") for n in DOF_NAMES]
    rest = [k for k in range(a.shape[0]) if k not in pos and k not in vel]
    k_r = a[np.ix_(vel, pos)]
    b_r = b[vel]
    z_eta = np.zeros((len(rest), 6))
    z_u = np.zeros((len(rest), len(iu)))
    if rest:
        a_zz = a[np.ix_(rest, rest)]
        z_eta = -np.linalg.solve(a_zz, a[np.ix_(rest, pos)])
        z_u = -np.linalg.solve(a_zz, b[rest])
        k_r = k_r + a[np.ix_(vel, rest)] @ z_eta
        b_r = b_r + a[np.ix_(vel, rest)] @ z_u
    # scale rows/columns by the DOF masses: K_r ~ (M + A)^-1 K, so M^1/2 K_r M^-1/2 is the
    # mass-normalised stiffness (1/s^2)
    ext = [lin.input_index(f"force.external.{n}") for n in "xyzkmn"]
    sq = np.sqrt(np.abs(1.0 / np.diag(np.asarray(lin.sys.B)[np.ix_(vel, ext)])))
    k_n = sq[:, None] * k_r / sq[None, :]
    b_n = sq[:, None] * b_r
    eta_n, *_ = np.linalg.lstsq(k_n, -b_n, rcond=1e-9)
    resid = np.linalg.norm(k_n @ eta_n + b_n) / max(np.linalg.norm(b_n), 1e-300)
    if resid > rtol:
        raise SeakeepError(f"static gain {list(inputs)} -> {list(outputs)}: no steady state "
                           f"(the input drives a free rigid-body mode; residual {resid:.2g})")
    eta = eta_n / sq[:, None]
    null = scipy.linalg.null_space(k_n, rcond=1e-9) / sq[:, None]

    def full(eta_part: np.ndarray, z_part: np.ndarray) -> np.ndarray:
        x = np.zeros((a.shape[0], eta_part.shape[1]))
        x[pos] = eta_part
        x[rest] = z_part
        return x

    if null.size:
        x_null = full(null, z_eta @ null)
        # the output must not depend on the free direction: c . x_null zero up to round-off
        # against the size of its terms (|c| . |x_null|)
        if np.any(np.abs(c @ x_null) > 1e-8 * (np.abs(c) @ np.abs(x_null)) + 1e-300):
            raise SeakeepError(f"static gain -> {list(outputs)}: not unique, the outputs see "
                               "a free rigid-body mode (surge, sway or yaw position)")
    return c @ full(eta, z_eta @ eta + z_u) + d


def siso(lin: LinearModel, inp: str, out: str) -> control.StateSpace:
    """The single-input single-output StateSpace inp -> out (python-control labels)."""
    return lin.subsystem([inp], [out])


def roll_rate_feedback(lin: LinearModel, derivative_time: float = 0.0) -> control.StateSpace:
    """Open loop L(s) = (1 + T_d s) G(s) with G = fin.angle -> velocity.roll, for the fin law
    fin.angle = -K (p + T_d p') (negative feedback of a PD controller on the roll rate p; T_d
    s): root_locus over K >= 0 gives the closed-loop poles."""
    g = siso(lin, "fin.angle", "velocity.roll")
    if derivative_time < 0 or not math.isfinite(derivative_time):
        raise SeakeepError(f"derivative time {derivative_time}: must be finite and >= 0 s")
    if derivative_time == 0.0:
        return g
    # (1 + T s) G(s) for strictly proper G = C (sI-A)^-1 B: C' = C + T C A, D' = T C B
    a, b, c = np.asarray(g.A), np.asarray(g.B), np.asarray(g.C)
    return control.ss(a, b, c + derivative_time * c @ a, derivative_time * c @ b,
                      states=list(g.state_labels), inputs=list(g.input_labels),
                      outputs=[label("fin.pd_roll_rate")], name=g.name)


def closed_loop_poles(open_loop: control.StateSpace, gains) -> np.ndarray:
    """(K, nx) poles of u = -K y around a SISO open loop (A - K B (1 + K D)^-1 C)."""
    a, b, c, d = (np.asarray(m) for m in (open_loop.A, open_loop.B, open_loop.C,
                                         open_loop.D))
    out = []
    for k in np.atleast_1d(np.asarray(gains, dtype=float)):
        f = k / (1.0 + k * float(d[0, 0]))
        out.append(np.linalg.eigvals(a - f * b @ c))
    return np.array(out)


def _follow(open_loop: control.StateSpace, gains: np.ndarray, start: complex) -> np.ndarray:
    """The closed-loop pole that starts at `start` (K = gains[0]), followed along `gains` by
    nearest neighbour (gains increasing, finely spaced)."""
    path = []
    pole = start
    for row in closed_loop_poles(open_loop, gains):
        pole = row[np.argmin(np.abs(row - pole))]
        path.append(pole)
    return np.array(path)


def gain_for_roll_damping(lin: LinearModel, zeta: float, derivative_time: float = 0.0,
                          k_max: float = 1e4) -> float:
    """Smallest K >= 0 of fin.angle = -K (p + T_d p') (s) that gives the roll ship mode a
    damping ratio >= zeta. The roll pole is followed from its open-loop position along a fine
    geometric grid of K (nearest neighbour), then the crossing is refined by bisection (to
    1e-9 relative). Raises SeakeepError if not reached for K <= k_max."""
    from seakeep_model.analysis.eigen import modes, ship_mode

    if not 0.0 < zeta < 1.0:
        raise SeakeepError(f"target damping ratio {zeta}: must be in (0, 1)")
    roll = ship_mode(modes(lin), "roll")
    if roll is None:
        raise SeakeepError("no oscillatory roll ship mode in the linear model")
    if roll.damping_ratio >= zeta:
        return 0.0
    ol = roll_rate_feedback(lin, derivative_time)
    dc = abs(static_gain(lin, ["fin.angle"], ["motion.roll"])[0, 0])
    if dc == 0.0:
        raise SeakeepError("the fins have no effect at this operating point (speed 0?)")
    k_ref = 2.0 / (roll.natural_frequency * dc)  # critical damping of the 1-DOF roll
    grid = np.concatenate([[0.0], np.geomspace(1e-6 * k_ref, min(k_max, 1e3 * k_ref), 600)])
    path = _follow(ol, grid, roll.eigenvalue)
    z = -path.real / np.abs(path)
    hit = np.nonzero(z >= zeta)[0]
    if hit.size == 0:
        raise SeakeepError(f"roll damping ratio {zeta} not reached with K <= {grid[-1]:.3g} s")
    i = int(hit[0])
    lo, hi, p_lo = grid[i - 1], grid[i], path[i - 1]
    while hi - lo > 1e-9 * hi:
        mid = 0.5 * (lo + hi)
        p_mid = _follow(ol, np.linspace(lo, mid, 4), p_lo)[-1]
        if -p_mid.real / abs(p_mid) >= zeta:
            hi = mid
        else:
            lo, p_lo = mid, p_mid
    return float(hi)


def _interp_table(grid: np.ndarray, table: np.ndarray, w: np.ndarray) -> np.ndarray:
    flat = table.reshape(len(grid), -1)
    return np.stack([np.interp(w, grid, col) for col in flat.T], axis=-1).reshape(
        (len(w),) + table.shape[1:])


def database_rao(db, omega, heading_deg: float, speed: float, g: float = 9.81,
                 depth: float = math.inf) -> tuple[np.ndarray, np.ndarray]:
    """(rao (W, 6), we) solved in the frequency domain from the database itself:
    [-we^2 (M + A(we, U)) + i we (B(we, U) + B_visc) + C] x = X, A and B interpolated
    linearly in |we| on db.omega_e, X from the excitation table (interpolated as the runtime
    does). The reference the linear model's response approximates."""
    from seakeep_model.motion.excitation import ExcitationTable

    w = np.atleast_1d(np.asarray(omega, dtype=float))
    we = encounter(w, heading_deg, speed, g, depth)
    x = ExcitationTable.from_database(db).interpolate(w, np.full(len(w), heading_deg), speed)
    awe = np.abs(we)
    a = _interp_table(db.omega_e, db.added_mass_at(speed), awe)
    b = _interp_table(db.omega_e, db.damping_at(speed), awe) + db.viscous_damping
    z = (-(we**2)[:, None, None] * (db.mass_matrix + a) + 1j * we[:, None, None] * b
         + db.restoring)
    return np.linalg.solve(z, x[..., None])[..., 0], we


def radiation_fit_rao_error(lin: LinearModel, db, omega, heading_deg: float | None = None,
                            g: float = 9.81, depth: float = math.inf) -> dict[str, np.ndarray]:
    """What the zero-speed radiation-memory fit alone does to the RAO, to first order.

    dK(i we) = K_fit - K_db (all 36 pairs, the dropped ones included; the memory is fitted at
    zero speed and enters at every speed). The memory force -K nu = -i we K x is part of the
    impedance Z(we) x = X, so dx = -Z^-1 (i we dK) x with Z and x from the database at the
    operating speed (database_rao). Returns {"kernel_error": (W,) ||dK||/||K|| (Frobenius,
    per frequency), "rao_error": (W, 6) |dx| per unit wave amplitude, "rao": (W, 6) database
    RAO x, "we": (W,)}. The speed-term fits (if any) are not included.
    """
    from seakeep_model.motion.radiation import k_from

    mu = lin.point.heading_deg if heading_deg is None else float(heading_deg)
    speed = lin.point.speed
    x, we = database_rao(db, omega, mu, speed, g, depth)
    awe = np.abs(we)
    a0 = _interp_table(db.omega_e, db.added_mass[0], awe)
    b0 = _interp_table(db.omega_e, db.damping[0], awe)
    k_db = k_from(a0, b0, awe[:, None, None], db.added_mass_inf[0][None])
    rad = lin.model.radiation
    eye = np.eye(rad.n_states)
    k_fit = np.array([rad.c @ np.linalg.solve(1j * wk * eye - rad.a, rad.b) for wk in awe])
    dk = k_fit - k_db
    dk = np.where(we[:, None, None] < 0, np.conj(dk), dk)
    a_w = _interp_table(db.omega_e, db.added_mass_at(speed), awe)
    b_w = _interp_table(db.omega_e, db.damping_at(speed), awe) + db.viscous_damping
    z = (-(we**2)[:, None, None] * (db.mass_matrix + a_w) + 1j * we[:, None, None] * b_w
         + db.restoring)
    dx = -np.linalg.solve(z, (1j * we[:, None, None] * dk) @ x[..., None])[..., 0]
    rel = np.linalg.norm(dk, axis=(1, 2)) / np.maximum(np.linalg.norm(k_db, axis=(1, 2)),
                                                       1e-300)
    return {"kernel_error": rel, "rao_error": np.abs(dx), "rao": x, "we": we}
