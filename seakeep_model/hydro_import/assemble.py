"""Body-axes panel-code arrays -> a validated zero-speed HydroDatabase (shared by the readers).

The readers (capytaine.py, wamit.py) convert units, axes, time and heading conventions
(conventions.py) and hand SI body-axes arrays about the origin to `assemble_database`, which
  * checks them (finite, >= 3 distinct positive frequencies, shapes) with errors naming
    the quantity;
  * removes irregular frequencies, by default with everything above 0.9 x the first
    (from the radiation AND the excitation grids: the diffraction problem has the same
    spurious resonances) and finds/extrapolates A_inf
    (radiation_prep.py);
  * builds the heading grid: headings wrapped to (-180, 180], sorted; a table that covers
    only one side (all mu in [-180, 0] or in [0, 180]) is stored on the [0, 180] side,
    using the port-starboard symmetry X(-mu) = diag(1,-1,1,-1,1,-1) X(mu) when `symmetric`
    (the excitation runtime applies the same symmetry for negative mu); otherwise a closing
    -180 copy of the 180 deg column is added so the runtime interpolates across the back;
  * zero speed only: A1 = A2 = B1 = B2 = 0, speed grid [0].
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.hydro_import import radiation_prep
from seakeep_model.hydro_import.conventions import wrap_deg
from seakeep_model.motion.excitation import SYMMETRY_SIGN
from seakeep_model.strip.database import DOF_NAMES, HydroDatabase


@dataclass(frozen=True)
class ImportReport:
    """What the import did: removed frequencies (rad/s), how A_inf was obtained, the tail."""

    removed_omega: tuple[float, ...] = ()
    added_mass_inf: str = "data"
    tail_omega: tuple[float, ...] = ()
    headings_mirrored: bool = False
    notes: tuple[str, ...] = field(default=())

    def text(self) -> str:
        parts = [f"A_inf: {self.added_mass_inf}"]
        if self.removed_omega:
            parts.append("irregular frequencies removed at omega = "
                         + ", ".join(f"{w:.4g}" for w in self.removed_omega) + " rad/s")
        if self.tail_omega:
            parts.append("radiation tail extrapolated to omega = "
                         + ", ".join(f"{w:.4g}" for w in self.tail_omega) + " rad/s")
        if self.headings_mirrored:
            parts.append("headings mirrored to 0..180 deg by port-starboard symmetry")
        return "; ".join(parts + list(self.notes))


def _finite(label: str, value: np.ndarray, omega: np.ndarray | None = None) -> None:
    bad = ~np.isfinite(value)
    if np.any(bad):
        where = ""
        if omega is not None and value.ndim >= 1 and value.shape[0] == len(omega):
            rows = np.flatnonzero(np.any(bad.reshape(len(omega), -1), axis=1))
            where = " at omega = " + ", ".join(f"{omega[r]:.4g}" for r in rows[:6]) + " rad/s"
        raise SeakeepError(f"{label}: contains NaN or Inf{where}")


def _headings(mu_deg: np.ndarray, exc: np.ndarray, symmetric: bool):
    mu = wrap_deg(mu_deg)
    order = np.argsort(mu, kind="stable")
    mu, exc = mu[order], exc[:, order]
    if np.any(np.diff(mu) <= 1e-9):
        raise SeakeepError(f"excitation: duplicate headings {mu.tolist()} deg after wrapping")
    one_side_neg = np.all((mu <= 1e-9) | np.isclose(mu, 180.0))
    mirrored = False
    if symmetric and one_side_neg and np.any(mu < -1e-9):
        mu = np.abs(mu)
        exc = exc * SYMMETRY_SIGN
        mirrored = True
        order = np.argsort(mu)
        mu, exc = mu[order], exc[:, order]
    elif not (symmetric and np.all(mu >= -1e-9)) and np.isclose(mu[-1], 180.0) and mu[0] > -180:
        mu = np.concatenate([[-180.0], mu])
        exc = np.concatenate([exc[:, -1:], exc], axis=1)
    return mu, exc, mirrored


def assemble_database(
    *,
    name: str,
    rho: float,
    g: float,
    omega: np.ndarray,
    added_mass: np.ndarray,
    damping: np.ndarray,
    heading_deg: np.ndarray,
    excitation: np.ndarray,
    mass_matrix: np.ndarray,
    restoring: np.ndarray,
    added_mass_inf: np.ndarray | None = None,
    source: str = "",
    symmetric: bool = True,
    irregular: str = "truncate",
    spike_tol: float = radiation_prep.SPIKE_TOL,
    tail: bool = True,
) -> tuple[HydroDatabase, ImportReport]:
    """The database and what was done to the data.

    omega (W,) rad/s; added_mass, damping (W, 6, 6); heading_deg (H,) mu; excitation
    (W, H, 6) complex per unit wave amplitude (e^{+iwt}, lead over the wave at the origin);
    mass_matrix, restoring (6, 6); added_mass_inf (6, 6) or None (tail estimate); all SI,
    body axes, about the origin. irregular: "truncate" (drop the irregular frequencies and
    everything above 0.9 times the first), "remove" (only the detected ones) or "keep".
    """
    w = np.asarray(omega, dtype=float)
    am = np.asarray(added_mass, dtype=float)
    bd = np.asarray(damping, dtype=float)
    exc = np.asarray(excitation, dtype=complex)
    mu = np.asarray(heading_deg, dtype=float)
    if irregular not in ("truncate", "remove", "keep"):
        raise SeakeepError(f"irregular '{irregular}': use 'truncate', 'remove' or 'keep'")
    if w.ndim != 1 or len(w) == 0:
        raise SeakeepError("radiation data: no frequencies")
    _finite("frequencies (omega)", w)
    if np.any(w <= 0):
        raise SeakeepError("radiation data: frequencies must be > 0 (zero and infinite "
                           "frequency are handled separately)")
    shapes = {"added mass": (am, (len(w), 6, 6)), "radiation damping": (bd, (len(w), 6, 6)),
              "excitation": (exc, (len(w), len(mu), 6)), "mass matrix": (mass_matrix, (6, 6)),
              "restoring": (restoring, (6, 6))}
    for label, (val, shape) in shapes.items():
        if np.shape(val) != shape:
            raise SeakeepError(f"{label}: shape {np.shape(val)}, expected {shape}")
    order = np.argsort(w)
    w, am, bd, exc = w[order], am[order], bd[order], exc[order]
    if np.any(np.diff(w) <= 0):
        raise SeakeepError("radiation data: duplicate frequencies")
    for label, val in (("added mass", am), ("radiation damping", bd), ("excitation", exc)):
        _finite(label, val, w)
    _finite("heading", mu)
    _finite("mass matrix", np.asarray(mass_matrix))
    _finite("restoring", np.asarray(restoring))
    if len(w) < 3:
        raise SeakeepError(f"radiation data: {len(w)} frequenc{'y' if len(w) == 1 else 'ies'}"
                           " (omega = " + ", ".join(f"{x:.4g}" for x in w) + " rad/s); the "
                           "radiation state-space fit needs at least 3, better 15 or more")
    m = np.asarray(mass_matrix, dtype=float)
    if np.any(np.diag(m) <= 0):
        bad = [DOF_NAMES[i] for i in range(6) if m[i, i] <= 0]
        raise SeakeepError(f"mass matrix: diagonal must be > 0 (missing mass/inertia for "
                           f"{', '.join(bad)})")

    removed: list[int] = []
    if irregular != "keep" and len(w) >= 5:
        removed = radiation_prep.find_irregular(w, am, bd, spike_tol,
                                                truncate=irregular == "truncate")
        if len(w) - len(removed) < 3:
            raise SeakeepError("radiation data: fewer than 3 frequencies left below the first "
                               f"irregular frequency ({w[removed[0]]:.4g} rad/s)")
    keep = np.setdiff1d(np.arange(len(w)), removed)
    w_r, am_r, bd_r = w[keep], am[keep], bd[keep]
    if added_mass_inf is None:
        a_inf = radiation_prep.tail_added_mass_inf(w_r, am_r)
        how = (f"estimated from the tail A = A_inf + c/w^2 over the last "
               f"{radiation_prep.TAIL_POINTS} frequencies")
    else:
        a_inf = np.asarray(added_mass_inf, dtype=float)
        _finite("infinite-frequency added mass", a_inf)
        how = "from the data (infinite frequency)"
    tail_w: tuple[float, ...] = ()
    if tail:
        n0 = len(w_r)
        w_r, am_r, bd_r = radiation_prep.extend_tail(w_r, am_r, bd_r, a_inf)
        tail_w = tuple(float(x) for x in w_r[n0:])
    mu_s, exc_s, mirrored = _headings(mu, exc, symmetric)
    report = ImportReport(removed_omega=tuple(float(w[k]) for k in removed),
                          added_mass_inf=how, tail_omega=tail_w, headings_mirrored=mirrored)
    n = len(w_r)
    zeros = np.zeros((2, n, 6, 6))
    db = HydroDatabase(
        name=name, rho=float(rho), g=float(g), ref=np.zeros(3), mass_matrix=m,
        restoring=np.asarray(restoring, dtype=float),
        omega_e=w_r, added_mass=np.concatenate([am_r[None], zeros]),
        damping=np.concatenate([bd_r[None], zeros]),
        added_mass_inf=np.concatenate([a_inf[None], np.zeros((2, 6, 6))]),
        omega=w[keep], heading_deg=mu_s, speed=np.array([0.0]),
        excitation=np.transpose(exc_s[keep], (1, 0, 2))[None],
        source=f"{source}; zero speed only; {report.text()}",
    )
    return db, report
