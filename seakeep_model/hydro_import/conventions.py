"""Axis, time, phase and heading conventions of panel codes, converted once to DESIGN's.

DESIGN (the target): body axes x forward, y starboard, z down, rotations about those axes
(roll + starboard-down, pitch + bow-up, yaw + bow-to-starboard); x(t) = Re{x^ e^{+i w t}};
the phase of a force is its lead over the wave elevation at the origin; the wave
zeta = za cos(k (x cos mu + y sin mu) - w t + eps) travels in the direction (cos mu, sin mu)
of the body axes: mu = 180 deg head seas, 0 following, 90 towards starboard.

Panel codes (Capytaine, WAMIT) use axes with z UP; the user's mesh decides where x points:
    bow = "+x": source (x, y, z) = (forward, port, up)   -> body = (x, -y, -z)
    bow = "-x": source (x, y, z) = (aft, starboard, up)   -> body = (-x, y, -z)
Both maps are proper rotations (180 deg about x, resp. about y), so a rotation vector maps
like a position vector: the dof sign vector is s = (a, a) with a the axis signs, and
    matrix_body = diag(s) M_src diag(s),   force_body = diag(s) F_src.
A wave travelling in the source direction beta (angle from source +x towards source +y)
travels in the body direction (a_x cos beta, a_y sin beta), so
    mu = atan2(a_y sin beta, a_x cos beta):  bow "+x": mu = -beta;  bow "-x": mu = 180 + beta
(beta = 0 in a "+x" mesh is a following sea, mu = 0).

Time: Capytaine writes x(t) = Re{x^ e^{-i w t}} (its incident wave at the origin is
Re{e^{-i w t}}, airy_waves.py), so its complex amplitudes are the CONJUGATES of DESIGN's;
WAMIT writes Re{x^ e^{+i w t}} with the phase as the lead over the incident wave at the
origin (WAMIT User Manual, ch. 4, "Pha" of the .3 file), like DESIGN: no conjugation.

Reference point: coefficients about a rotation centre r (body axes) are moved to the origin
with the rigid-body map xi_r = T xi_O, T = [[I, -skew(r)], [0, I]]: matrices T^T M T,
forces T^T F (virtual work). The restoring matrix moves the same way for a freely floating
body in equilibrium (weight = buoyancy, zero static moment), which is what panel codes give.
"""

from __future__ import annotations

import numpy as np

from seakeep_model.errors import SeakeepError

BOW_AXES: dict[str, np.ndarray] = {
    "+x": np.array([1.0, -1.0, -1.0]),
    "-x": np.array([-1.0, 1.0, -1.0]),
}
TIME_CONVENTIONS = ("exp(-iwt)", "exp(+iwt)")


def axis_signs(bow: str) -> np.ndarray:
    """(3,) signs mapping source axes (z up) to body axes for a mesh whose bow is at `bow`."""
    if bow not in BOW_AXES:
        raise SeakeepError(f"bow '{bow}': unknown axis convention, use '+x' (source x forward,"
                           " y port, z up) or '-x' (source x aft, y starboard, z up)")
    return BOW_AXES[bow]


def dof_signs(bow: str) -> np.ndarray:
    """(6,) signs of the dofs (surge .. yaw) from the source axes to the body axes."""
    a = axis_signs(bow)
    return np.concatenate([a, a])


def matrix_to_body(m: np.ndarray, bow: str) -> np.ndarray:
    """(..., 6, 6) matrices (added mass, damping, restoring, mass) in body axes."""
    s = dof_signs(bow)
    return s[:, None] * np.asarray(m, dtype=float) * s[None, :]


def force_to_body(f: np.ndarray, bow: str, time: str) -> np.ndarray:
    """(..., 6) complex force amplitudes in body axes and the e^{+i w t} convention."""
    if time not in TIME_CONVENTIONS:
        raise SeakeepError(f"time convention '{time}': use one of {TIME_CONVENTIONS}")
    f = np.asarray(f, dtype=complex)
    if time == "exp(-iwt)":
        f = np.conj(f)
    return f * dof_signs(bow)


def point_to_body(p: np.ndarray, bow: str) -> np.ndarray:
    """(3,) a point (or direction) of the source axes in body axes."""
    return axis_signs(bow) * np.asarray(p, dtype=float)


def wrap_deg(mu: np.ndarray) -> np.ndarray:
    """Angles in degrees wrapped to (-180, 180]."""
    out = 180.0 - np.mod(180.0 - np.asarray(mu, dtype=float), 360.0)
    return np.where(np.isclose(out, -180.0, atol=1e-9), 180.0, out)


def heading_to_mu_deg(beta_rad: np.ndarray, bow: str) -> np.ndarray:
    """DESIGN heading mu (deg, (-180, 180]) of source wave directions beta (rad)."""
    a = axis_signs(bow)
    b = np.asarray(beta_rad, dtype=float)
    mu = np.degrees(np.arctan2(a[1] * np.sin(b), a[0] * np.cos(b)))
    return wrap_deg(np.round(mu, 9))


def skew(r: np.ndarray) -> np.ndarray:
    """skew(r) v = r x v."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def transfer_matrix(r: np.ndarray) -> np.ndarray:
    """T with xi_r = T xi_O: motions about point r (body axes) from motions about the origin."""
    t = np.eye(6)
    t[:3, 3:] = -skew(np.asarray(r, dtype=float))
    return t


def matrix_to_origin(m: np.ndarray, r: np.ndarray) -> np.ndarray:
    """(..., 6, 6) matrices about point r moved to the origin: T^T M T."""
    t = transfer_matrix(r)
    return t.T @ np.asarray(m) @ t


def force_to_origin(f: np.ndarray, r: np.ndarray) -> np.ndarray:
    """(..., 6) forces/moments about point r moved to the origin: T^T F."""
    t = transfer_matrix(r)
    return np.asarray(f) @ t  # row vectors: (T^T F)^T = F^T T
