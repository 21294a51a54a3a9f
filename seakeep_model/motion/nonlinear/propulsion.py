"""Thrust and profile drag of the nonlinear heave-pitch model (Chu 1963, items (g), (h)).

Notes: shared/reference/nonlinear_heave_pitch_and_roll_periods.md B.4.6 (eqs 22-24), B.4.7
(eqs 25, 25a), B.7 (36f), audit B.12. DESIGN axes: x forward, z down, origin O midship in
the calm waterplane, pitch theta + bow up; the ship advances at U = ship.speed along earth +X.

Profile drag (Chu (25a): constant coefficient, "approximately parallel to x", i.e. horizontal,
opposing the motion): a pressure C_D 1/2 rho U|U| on the wetted centreplane (C_D per unit area
of the wetted centreplane, dimensionless). With the strips, the wetted centreline of station i
runs along the body z axis from the local surface (z = -h_i, h_i the local immersion of the
model, capped at the deck edge) down to the keel (z = draft_i), wetted depth
l_i = clamp(draft_i + h_i, 0, draft_i + deck_i). A body point (x, z) lies
(z - z_G) cos(theta) - (x - x_G) sin(theta) below G (earth vertical), so

    D   = C_D q sum_i w_i l_i          (horizontal drag, N, + aft; q = 1/2 rho U|U|)
    M_D = -C_D q sum_i w_i l_i [(draft_i - l_i/2 - z_G) cos(theta) - (x_i - x_G) sin(theta)]

(Chu's M_D = -int C_D q l(z) z dz with z the depth below G: the strip form integrates the
same centreplane area station by station instead of depth by depth). No vertical force
(B.4: "drag acts roughly horizontally"). Unlike Chu, who takes l(z) "neglecting surface
wave", the wetted centreline follows the local wave surface.

Thrust (Chu (22)-(24); surge neglected, thrust constant and parallel to the body x axis):
T = the calm-water drag C_D q A_0 at the design waterline (A_0 = sum w_i draft_i, Chu's
D(z_0, 0) 1/2 rho U^2 with D = int C_D l dz), or the parameter model.thrust.force. The body x
axis points (cos(theta), -sin(theta)) in earth (X forward, D down), so the vertical (+ down)
component is F_T = -T sin(theta) (a bow-up ship is lifted); a thrust line z_T below G
(z_T = z_line - z_G) gives the moment M_T = T z_T about G (bow up for z_T > 0).

Generalized forces in the model's coordinates (heave Z of O, pitch theta). Surge is not
modelled: the horizontal imbalance T cos(theta) - D is taken by the surge inertia, i.e. at G
(as in Chu, whose axes translate with the c.g.), so the moments are taken about G. The
vertical component acts at G too, and its moment about O adds -F_T X_G with
X_G = x_G cos(theta) + z_G sin(theta) (as the weight's -m g X_G in model.py):

    Q_Z = -T sin(theta),     Q_theta = T z_T + M_D + T sin(theta) X_G.

Thrust along x' has no load per unit length along body z (Chu (36f)) and Chu neglects the drag
loading, so the section loads of model.py are unchanged.

Signs (the OCR of (23), (24) is illegible), settled by physical tests
(tests/test_nonlinear_propulsion.py, Wigley hull L = 100 m, T = 6.25 m, z_G = 2 m):
* M_T = +T z_T: 1 MN at zero speed on a line 1.75 m below G trims the ship bow up by
  T z_T / C55 = 5.24e-4 rad (measured to 3e-5), bow down with the lever reversed.
* F_T = -T sin(theta): at an imposed bow-up trim of 0.02 rad, 1 MN through G raises the ship
  by T sin(theta) / C33 = 3.0 mm (measured to 0.25 %) relative to the same trim without it.
* M_D: the drag below G (centreplane centroid 3.125 m deep, 1.125 m below G) trims the bow
  down: at 5 m/s by 1.93e-5 rad, 0.7 % more than M_D / C55 (the Munk moment U^2 s0 lowers
  the pitch stiffness), exactly as the same moment applied externally; it reverses when
  G is below the centroid. All on (default C_D, z_T): +1.07e-5 rad at 5 m/s.

Defaults (all options off: model.thrust.on = model.drag.on = 0, terms exactly 0):
* C_D = C_T S / A_0 with C_T = 3.0e-3, S the wetted surface at the design waterline (girth of
  the offsets): the total calm-water resistance R = C_T 1/2 rho U^2 S of a moderate-speed
  displacement ship (ITTC-57 friction ~1.5e-3 at Re ~ 1e9, plus form and wave resistance).
  The whole resistance is put on the centreplane, at the depth distribution of the profile.
* thrust line 0.6 x the design draft below the waterline (propeller axis of a single-screw
  ship: diameter ~0.7 T, tip clearance ~0.05 T above the keel), z_T = 0.6 T - z_G.
* thrust held at the calm-water drag (model.thrust.hold_drag = 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.symbolic.model import Variable

TYPICAL_RESISTANCE_COEFFICIENT = 3.0e-3   # C_T = R / (1/2 rho U^2 S), see the docstring
PROPELLER_AXIS_DEPTH = 0.6                # thrust line depth / design draft


@dataclass(frozen=True)
class PropulsionGeometry:
    """What the thrust and drag need of the hull (SI, DESIGN axes).

    x, weights, draft, deck: (S,) stations, quadrature weights, keel depth and deck-edge
    height above the design waterline (as ImmersionTables); x_g, z_g: centre of gravity;
    area0: wetted centreplane area at the design waterline, m^2; wetted_surface: m^2;
    draft_max: design draft, m.
    """

    x: np.ndarray
    weights: np.ndarray
    draft: np.ndarray
    deck: np.ndarray
    x_g: float
    z_g: float
    area0: float
    wetted_surface: float
    draft_max: float

    @property
    def drag_coefficient(self) -> float:
        """Default C_D (per unit wetted centreplane area): C_T S / A_0."""
        return TYPICAL_RESISTANCE_COEFFICIENT * self.wetted_surface / self.area0

    @property
    def thrust_lever(self) -> float:
        """Default z_T: a thrust line at 0.6 x the draft below the waterline, less z_G (m)."""
        return PROPELLER_AXIS_DEPTH * self.draft_max - self.z_g


def _half_girth(section) -> float:
    """Wetted girth of the starboard half of a section at the design waterline, m."""
    sub = section.submerged(0.0)
    if sub.y.size < 2:
        return 0.0
    return float(sub.y[0] + np.sum(np.hypot(np.diff(sub.y), np.diff(sub.z))))


def propulsion_geometry(hull, tables) -> PropulsionGeometry:
    """PropulsionGeometry of a Hull and its ImmersionTables (same stations)."""
    if len(hull.sections) != len(tables.x):
        raise SeakeepError("propulsion: the tables do not belong to this hull's sections")
    w = np.asarray(tables.weights, float)
    draft = np.asarray(tables.draft, float)
    area0 = float(w @ draft)
    if area0 <= 0:
        raise SeakeepError("propulsion: the hull has no wetted centreplane")
    girth = np.array([2.0 * _half_girth(s) for s in hull.sections])
    return PropulsionGeometry(
        x=np.asarray(tables.x, float), weights=w, draft=draft,
        deck=np.asarray(tables.deck, float), x_g=float(hull.cog[0]), z_g=float(hull.cog[2]),
        area0=area0, wetted_surface=float(w @ girth), draft_max=float(draft.max()))


def propulsion_parameters(geom: PropulsionGeometry) -> list[Variable]:
    """The model parameters of thrust and drag (options off by default)."""
    return [
        Variable("model.thrust.on", "1", "thrust along the body x axis on (1) / off (0)",
                 0.0, "parameter", "tunable", 0.0, 1.0),
        Variable("model.thrust.hold_drag", "1", "1: thrust = calm-water profile drag "
                 "C_D A_0 1/2 rho U|U| (Chu 22); 0: thrust = model.thrust.force", 1.0,
                 "parameter", "tunable", 0.0, 1.0),
        Variable("model.thrust.force", "N", "thrust when model.thrust.hold_drag = 0", 0.0,
                 "parameter", "tunable"),
        Variable("model.thrust.lever", "m", "thrust line below the centre of gravity z_T "
                 "(default: 0.6 draft below the waterline)", geom.thrust_lever, "parameter",
                 "tunable"),
        Variable("model.drag.on", "1", "profile-drag pitch moment on (1) / off (0)", 0.0,
                 "parameter", "tunable", 0.0, 1.0),
        Variable("model.drag.coefficient", "1", "profile drag per unit wetted centreplane "
                 f"area C_D (default C_T S / A_0, C_T = {TYPICAL_RESISTANCE_COEFFICIENT:g})",
                 geom.drag_coefficient, "parameter", "tunable", 0.0),
    ]


# (output name, unit, description, key of propulsion_terms)
PROPULSION_OUTPUTS = (
    ("propulsion.thrust", "N", "thrust along the body x axis (0 when off)", "thrust"),
    ("propulsion.drag", "N", "horizontal profile drag of the wetted centreplane (+ aft)",
     "drag"),
    ("load.thrust.z", "N", "vertical thrust component -T sin(theta) (+ down)", "force_z"),
    ("load.thrust.m", "N.m", "thrust moment about G, T z_T (+ bow up)", "moment_thrust"),
    ("load.drag.m", "N.m", "profile-drag moment about G (+ bow up)", "moment_drag"),
)


def propulsion_terms(geom: PropulsionGeometry, h: list, theta, speed, params: dict,
                     rho: float) -> dict:
    """Thrust and drag of the model's state (CasADi expressions or numbers).

    h: per-station local immersions h_i (m, the model's); theta: pitch (rad); speed: U (m/s);
    params: the model's parameter symbols by name (propulsion_parameters). Returns the heave
    force Q_Z ("force_z", N, + down) and the pitch moment Q_theta ("moment", N.m, + bow up, in
    the model's coordinates), and the outputs "thrust", "drag" (N), "moment_thrust",
    "moment_drag" (N.m, about G).
    """
    c, s = ca.cos(theta), ca.sin(theta)
    q = 0.5 * rho * speed * ca.fabs(speed)
    cd = params["model.drag.coefficient"]
    depth_sum, moment_sum = 0.0, 0.0
    for i in range(len(geom.x)):
        t_i, w_i = float(geom.draft[i]), float(geom.weights[i])
        wet = ca.fmin(ca.fmax(t_i + h[i], 0.0), t_i + float(geom.deck[i]))
        lever = (t_i - 0.5 * wet - geom.z_g) * c - (float(geom.x[i]) - geom.x_g) * s
        depth_sum = depth_sum + w_i * wet
        moment_sum = moment_sum + w_i * wet * lever
    drag_on = params["model.drag.on"]
    drag = cd * q * depth_sum
    moment_drag = -drag_on * cd * q * moment_sum
    hold = params["model.thrust.hold_drag"]
    thrust = params["model.thrust.on"] * (hold * cd * q * geom.area0
                                          + (1.0 - hold) * params["model.thrust.force"])
    force_z = -thrust * s
    moment_thrust = thrust * params["model.thrust.lever"]
    x_g_earth = geom.x_g * c + geom.z_g * s
    return {"force_z": force_z,
            "moment": moment_thrust + moment_drag - force_z * x_g_earth,
            "thrust": thrust, "drag": drag_on * drag, "moment_thrust": moment_thrust,
            "moment_drag": moment_drag}
