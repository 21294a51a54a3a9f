"""StripModel: a StripShip with its methods chosen; gives A, B, C, M and excitation.

Everything about the origin in DESIGN axes, dofs 0 surge .. 5 yaw (DOF_NAMES of
database.py). Surge: strip theory radiates no waves in surge; the model carries a constant
surge added mass from Soding's estimate A11 = 2.7 rho V^(5/3) / L^2 (a few % of the mass),
no surge wave damping and no restoring, and the Froude-Krylov surge force (excitation.py),
so the 6-DOF equations are well-posed at every we > 0 (a free surge drift mode remains
at we -> 0, as for sway and yaw).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.strip.excitation import _safe, excitation
from seakeep_model.strip.radiation import (
    LATERAL_METHODS,
    VERTICAL_METHODS,
    Radiation,
    check_transom,
    infinite_frequency_added_mass,
    radiation_coefficients,
)
from seakeep_model.strip.roll_damping import ViscousRoll, viscous_roll
from seakeep_model.strip.ship import StripShip, station_weights

WE_FLOOR = 1e-3  # rad/s: |we| is raised to this in 1/we and 1/we^2 terms (following seas)


def soding_surge_added_mass(rho: float, volume: float, length: float) -> float:
    """Surge added mass estimate A11 = 2.7 rho V^(5/3) / L^2 (Soding 1982), kg."""
    return 2.7 * rho * volume ** (5.0 / 3.0) / length**2


@dataclass(frozen=True)
class StripModel:
    """The strip-theory model of one ship: methods, surge added mass, viscous roll damping."""

    ship: StripShip
    vertical: str = "stf"
    lateral: str = "nsm"
    surge_added_mass: float = 0.0
    viscous: ViscousRoll | None = None
    transom: bool = False   # STF transom end terms at the aft station (radiation, excitation)

    @property
    def weights(self) -> np.ndarray:
        return station_weights(self.ship.x)

    def radiation(self, omega_e: np.ndarray) -> Radiation:
        """Radiation split by powers of U at the encounter frequencies (N,), surge included."""
        we = _safe(np.asarray(omega_e, dtype=float).reshape(-1), WE_FLOOR)
        sec = self.ship.table.at(we)
        rad = radiation_coefficients(self.ship.x, self.weights, sec, we, self.vertical,
                                     self.lateral, transom=self.transom)
        rad.added_mass[0, :, 0, 0] = self.surge_added_mass
        return rad

    def matrices(self, omega_e: np.ndarray, speed: np.ndarray | float) -> tuple[np.ndarray,
                                                                                np.ndarray]:
        """(A, B) of shape (*Q, 6, 6) at encounter frequencies omega_e (*Q) and speed
        (scalar or broadcastable to Q); B includes the linear viscous roll damping."""
        we = np.asarray(omega_e, dtype=float)
        u = np.broadcast_to(np.asarray(speed, dtype=float), we.shape).reshape(-1)
        rad = self.radiation(we)
        p = np.stack([np.ones_like(u), u, u**2])            # (3, Q)
        a = np.einsum("pq,pqij->qij", p, rad.added_mass)
        b = np.einsum("pq,pqij->qij", p, rad.damping)
        if self.viscous is not None:
            b[:, 3, 3] += self.viscous.linear
        return a.reshape(we.shape + (6, 6)), b.reshape(we.shape + (6, 6))

    def added_mass_inf(self) -> np.ndarray:
        """(3, 6, 6) infinite-frequency limits of A0, A1, A2."""
        t = self.ship.table
        inf = {n: getattr(t, n) for n in ("a33_inf", "a22_inf", "a44_inf", "a24_inf")}
        a = infinite_frequency_added_mass(self.ship.x, self.weights, inf)
        a[0, 0, 0] = self.surge_added_mass
        return a

    def excitation(self, omega: np.ndarray, heading_deg: np.ndarray,
                   speed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(S, H, W, 6) complex excitation per unit amplitude and omega_e (S, H, W)."""
        return excitation(self.ship, omega, heading_deg, speed, self.vertical, self.lateral,
                          we_floor=WE_FLOOR, transom=self.transom)

    def mass_matrix(self) -> np.ndarray:
        return self.ship.mass_matrix()

    def roll_inertia_about_g(self, omega_e: float) -> tuple[float, float]:
        """(J_x + A44,G, B44,G potential) at omega_e (zero speed), about the cog's axis."""
        a, b = self.matrices(np.array([omega_e]), 0.0)
        zg = float(self.ship.cog[2])
        a44 = a[0, 3, 3] + 2 * zg * a[0, 1, 3] + zg**2 * a[0, 1, 1]
        b44 = b[0, 3, 3] + 2 * zg * b[0, 1, 3] + zg**2 * b[0, 1, 1]
        jx = float(self.ship.inertia[0, 0])
        return jx + a44, b44


def strip_model(ship: StripShip, vertical: str = "stf", lateral: str = "nsm",
                roll_damping: object | None = "hull", transom: bool = False) -> StripModel:
    """A StripModel with Soding's surge added mass and the viscous roll damping of
    `roll_damping` (a RollDamping-like object, None for potential damping only, or "hull"
    for the ship's own [roll_damping] table); `transom` adds STF's transom end terms
    (STF / N.S.M. only; the viscous roll damping is calibrated at zero speed, unaffected)."""
    if vertical not in VERTICAL_METHODS:
        raise SeakeepError(f"heave-pitch method '{vertical}': expected one of {VERTICAL_METHODS}")
    if lateral not in LATERAL_METHODS:
        raise SeakeepError(f"sway-yaw-roll method '{lateral}': expected one of {LATERAL_METHODS}")
    check_transom(transom, vertical, lateral)
    transom = bool(transom)
    a11 = soding_surge_added_mass(ship.rho, ship.mass / ship.rho, ship.ship_length)
    base = StripModel(ship=ship, vertical=vertical, lateral=lateral, surge_added_mass=a11,
                      transom=transom)
    spec = ship.roll_damping if isinstance(roll_damping, str) and roll_damping == "hull" \
        else roll_damping
    if spec is None:
        return base
    mid = int(np.argmax(ship.area))
    sigma = ship.area[mid] / max(ship.beam[mid] * ship.draft[mid], 1e-12)

    def inertia_at(w: float) -> float:
        return base.roll_inertia_about_g(w)[0]

    def damping_at(w: float) -> float:
        return base.roll_inertia_about_g(w)[1]

    visc = viscous_roll(spec, float(ship.restoring[3, 3]), inertia_at, damping_at,
                        geometry={"cog": ship.cog, "sigma": sigma}, rho=ship.rho)
    return StripModel(ship=ship, vertical=vertical, lateral=lateral, surge_added_mass=a11,
                      viscous=visc, transom=transom)
