"""Viscous roll damping added to the potential (wave) damping of strip theory.

Driven by the hull file's [roll_damping] table (`seakeep_model.hull.RollDamping`):

* decay-test extinction curve  d_phi = a phi_m + b phi_m^2 per single swing (phi in rad).
  As in Tasai (1971, eq. 5.2) the equivalent linear damping is
      B_eq = (2/pi) I' (a w0 + b we phi_a),   I' = J_x + I_x (virtual inertia about G),
  w0 the natural roll frequency. The linear part measured in the decay test is the TOTAL
  roll damping at w0: the viscous extra is B_lin = (2/pi) I' a w0 - B44,pot(w0) (>= 0),
  added at every frequency; the quadratic part is stored as the coefficient B_q of
  M = -B_q phi' |phi'| with the same energy per cycle: (8/(3 pi)) B_q we phi_a =
  (2/pi) I' b we phi_a, i.e. B_q = (3/4) I' b.
* fraction of critical z: total linear damping 2 z sqrt(c44 I') at w0, extra as above.
* bilge keels: Ikeda's normal-force component (Ikeda, Himeno & Tanaka 1978), for the pair:
      B = 2 (8/(3 pi)) rho r^3 l b_k f^2 w phi_a C_D,  C_D = 22.5 b_k/(pi r f phi_a) + 2.4,
  f = 1 + 0.3 exp(-160 (1 - sigma)) (sigma: midship area coefficient), r: distance from
  the roll axis (through G) to the keel. Its phi_a-free part gives a linear damping
  (evaluated at w0), the 2.4 part a quadratic coefficient. The keels' hull-pressure
  component (Ikeda's B_BH) and the skin-friction and eddy components are NOT included.
  The factor 2 for the pair follows the usual reading of Ikeda's per-keel formula.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep_model.errors import SeakeepError


@dataclass(frozen=True)
class ViscousRoll:
    """Viscous roll damping: linear extra (N m s/rad) and quadratic coefficient (N m s^2/rad^2).

    omega0: natural roll frequency used (rad/s); inertia: virtual roll inertia about G
    (kg m^2); source: what it came from.
    """

    linear: float
    quadratic: float
    omega0: float
    inertia: float
    source: str

    def equivalent_linear(self, omega_e: np.ndarray, roll_amplitude: np.ndarray) -> np.ndarray:
        """Linear + (8/(3 pi)) B_q |we| phi_a (N m s/rad), elementwise."""
        return self.linear + 8.0 / (3.0 * math.pi) * self.quadratic * np.abs(omega_e) * \
            np.asarray(roll_amplitude)


NONE = ViscousRoll(0.0, 0.0, 0.0, 0.0, "none")


def viscous_roll(spec, c44: float, inertia_at, damping_at, geometry: dict | None = None,
                 rho: float = 1025.0) -> ViscousRoll:
    """ViscousRoll from a RollDamping-like `spec` (or None).

    c44: roll restoring (N m/rad); inertia_at(w) -> virtual roll inertia about G at w
    (J_x + A44,G, kg m^2); damping_at(w) -> potential roll damping about G (N m s/rad);
    geometry: for bilge keels, dict with 'cog' (3,) and 'sigma' (midship area coefficient).
    """
    if spec is None:
        return NONE
    if not (math.isfinite(c44) and c44 > 0):
        raise SeakeepError(f"roll damping: roll restoring c44 = {c44:g} N m/rad must be > 0 "
                           "(negative GM?)")
    w0 = math.sqrt(c44 / inertia_at(1.0))
    for _ in range(20):  # natural frequency with the frequency-dependent added inertia
        w_new = math.sqrt(c44 / inertia_at(w0))
        if abs(w_new - w0) < 1e-10 * w0:
            break
        w0 = w_new
    inertia = inertia_at(w0)
    b_pot = float(damping_at(w0))
    a = getattr(spec, "extinction_a", None)
    b = getattr(spec, "extinction_b", None)
    zeta = getattr(spec, "fraction_of_critical", None)
    keels = getattr(spec, "bilge_keels", None)
    linear, quad, parts = 0.0, 0.0, []
    if a is not None or b is not None:
        a, b = float(a or 0.0), float(b or 0.0)
        if a < 0 or b < 0:
            raise SeakeepError(f"roll damping: extinction coefficients must be >= 0 (a={a}, b={b})")
        linear += max(2.0 / math.pi * inertia * a * w0 - b_pot, 0.0)
        quad += 0.75 * inertia * b
        parts.append(f"extinction a={a:g}, b={b:g} 1/rad")
    if zeta is not None:
        zeta = float(zeta)
        if not (0 <= zeta < 1):
            raise SeakeepError(f"roll damping: fraction_of_critical {zeta} must be in [0, 1)")
        linear += max(2.0 * zeta * math.sqrt(c44 * inertia) - b_pot, 0.0)
        parts.append(f"{zeta:g} of critical")
    if keels is not None:
        geometry = geometry or {}
        cog = np.asarray(geometry.get("cog", np.zeros(3)), dtype=float)
        sigma = float(geometry.get("sigma", 0.98))
        pos = np.asarray(keels.position, dtype=float)
        r = math.hypot(pos[1] - cog[1], pos[2] - cog[2])
        f = 1.0 + 0.3 * math.exp(-160.0 * (1.0 - min(sigma, 1.0)))
        span, length = float(keels.span), float(keels.length)
        common = 2.0 * 8.0 / (3.0 * math.pi) * rho * r**3 * length * span * f**2
        linear += common * 22.5 * span / (math.pi * r * f) * w0
        quad += common * 2.4 * 3.0 * math.pi / 8.0
        parts.append(f"bilge keels (Ikeda normal force) span {span:g} m, length {length:g} m")
    return ViscousRoll(linear=linear, quadratic=quad, omega0=w0, inertia=inertia,
                       source="; ".join(parts) if parts else "none")
