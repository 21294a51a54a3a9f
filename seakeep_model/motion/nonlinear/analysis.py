"""Helpers around the nonlinear model: calm-water equilibrium, steady harmonic amplitudes,
the linear heave-pitch response of the same hull for comparison."""

from __future__ import annotations

import numpy as np
from scipy.integrate import cumulative_simpson

from seakeep_model.errors import SeakeepError


def equilibrium(model, inputs: dict | None = None, params: dict | None = None,
                tol: float = 1e-12) -> np.ndarray:
    """State (heave, pitch at rest, everything else 0) where the accelerations vanish, by
    Newton on the model's exact Jacobian (calm water unless `inputs` say otherwise)."""
    u = model.defaults("inputs")
    for k, v in (inputs or {}).items():
        u[model.index("inputs", k)] = float(v)
    p = model.defaults("parameters")
    for k, v in (params or {}).items():
        p[model.index("parameters", k)] = float(v)
    x = np.zeros(model.nx)
    i_z, i_t = model.index("states", "motion.heave"), model.index("states", "motion.pitch")
    a_z, a_t = model.index("states", "velocity.heave"), model.index("states", "velocity.pitch")
    for _ in range(50):
        f = np.asarray(model.ode(x, u, p)).ravel()[[a_z, a_t]]
        jac = np.asarray(model.ode_jac_x(x, u, p))[np.ix_([a_z, a_t], [i_z, i_t])]
        dx = np.linalg.solve(jac, -f)
        x[[i_z, i_t]] += dx
        if np.max(np.abs(dx)) < tol:
            return x
    raise SeakeepError("nonlinear model: no calm-water equilibrium found")


def harmonic_fit(t: np.ndarray, y: np.ndarray, omega: float) -> tuple[float, float, float]:
    """(mean, amplitude, phase rad) of y ~ mean + amp cos(omega t + phase) by least squares."""
    a = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)])
    c, *_ = np.linalg.lstsq(a, y, rcond=None)
    return float(c[0]), float(np.hypot(c[1], c[2])), float(np.arctan2(-c[2], c[1]))


def steady_amplitudes(ds, omega_e: float, names=("motion.heave", "motion.pitch"),
                      periods: int = 3) -> dict[str, tuple[float, float, float]]:
    """harmonic_fit over the last `periods` encounter periods of each output in `names`."""
    t = ds["time"].values
    sel = t >= t[-1] - periods * 2 * np.pi / omega_e
    return {n: harmonic_fit(t[sel], ds[n].values[sel], omega_e) for n in names}


def linear_heave_pitch(db, omega: float, heading_deg: float, speed: float = 0.0
                       ) -> np.ndarray:
    """Complex heave (m/m) and pitch (rad/m) amplitudes of the linear strip theory's heave-pitch
    block (database matrices at w_e; surge coupling left out as in the nonlinear model)."""
    from seakeep_model.motion.excitation import ExcitationTable

    k = omega**2 / db.g
    we = abs(omega - k * speed * np.cos(np.radians(heading_deg)))
    idx = [2, 4]
    a = np.array([[np.interp(we, db.omega_e, db.added_mass_at(speed)[:, i, j]) for j in idx]
                  for i in idx])
    b = np.array([[np.interp(we, db.omega_e, db.damping_at(speed)[:, i, j]) for j in idx]
                  for i in idx])
    mm = db.mass_matrix[np.ix_(idx, idx)]
    c = db.restoring[np.ix_(idx, idx)]
    f = ExcitationTable.from_database(db).interpolate(np.array([omega]),
                                                      np.array([heading_deg]), speed)[0, idx]
    z = -(we**2) * (mm + a) + 1j * we * b + c
    return np.linalg.solve(z, f)


def hull_girder_loads(ds, model, mass_per_length: np.ndarray | None = None,
                      g: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Shear force and bending moment along the hull from a simulation (Chu's nonuniform beam).

    The net load per unit length along body z (+ down) is the model's hydrodynamic output
    section.sNN.load plus the inertia and weight of the hull's mass distribution,
        q(x, t) = load(x, t) + m_s(x) (g cos(theta) - (Z'' cos(theta) - x theta'')),
    integrated from the aft end: V(x) = int_{x_aft}^{x} q, M(x) = int_{x_aft}^{x} V
    (cumulative Simpson over the stations). M > 0 is hogging (ends pushed down, midship up).
    mass_per_length (S,) kg/m: default the calm-water displacement distribution scaled to the
    model's mass, m A0(x) / V (then the still-water moment is zero and M is the wave-induced
    part). Returns (x (S,), shear (T, S) N, moment (T, S) N m). The closure V, M -> 0 at the
    bow holds only for a mass distribution with the model's mass, centre and pitch inertia.
    """
    x = np.asarray(model.info["stations"], dtype=float)
    g = float(model.info.get("g", 9.81)) if g is None else float(g)
    names = [f"section.s{i:02d}.load" for i in range(len(x))]
    load = np.column_stack([ds[n].values for n in names])                 # (T, S)
    if mass_per_length is None:
        mass_per_length = np.asarray(model.info["mass_distribution"], dtype=float)
    ms = np.asarray(mass_per_length, dtype=float)
    if ms.shape != x.shape:
        raise SeakeepError(f"hull_girder_loads: mass_per_length needs {len(x)} values (one per "
                           "station)")
    th = ds["motion.pitch"].values[:, None]
    az = ds["acceleration.heave"].values[:, None] * np.cos(th) \
        - x[None, :] * ds["acceleration.pitch"].values[:, None]
    q = load + ms[None, :] * (g * np.cos(th) - az)
    shear = cumulative_simpson(q, x=x, axis=1, initial=0.0)
    moment = cumulative_simpson(shear, x=x, axis=1, initial=0.0)
    return x, shear, moment
