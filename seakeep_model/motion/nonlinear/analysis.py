"""Helpers around the nonlinear model: calm-water equilibrium, steady harmonic amplitudes,
the linear heave-pitch response of the same hull for comparison."""

from __future__ import annotations

import numpy as np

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
