"""The one CasADi model of the ship: x' = f(x, u, p), y = g(x, u, p), and their Jacobians.

Equations (body axes at the database reference point, perturbations about steady forward
motion at speed U in axes moving with the ship):

    eta' = nu
    (M + dM + A_inf(U)) nu' = tau_exc + tau_fin + tau_rudder + tau_ext
                              - (B_visc + B_extra + D(U)) nu - b44q |p| p e_roll
                              - (C0 x0 + U C1 x1 + U^2 C2 x2)
                              - (C + C_extra + S(U)) eta - tau_spring
    x0' = A0 x0 + B0 nu,   x1' = A1 x1 + B1 eta,   x2' = A2 x2 + B2 eta
    A_inf(U) = sum_n U^n A_n,inf,  D(U) = U D1 + U^2 D2,  S(U) = U S1 + U^2 S2

* Radiation memory C0 x0: the zero-speed retardation kernel fitted by
  `seakeep_model.motion.radiation` (Cummins; stable, diagonals passive; the fit error is
  weighted by the response it causes, radiation.response_weights).
* Speed dependence. The database gives A(w, U) = A0 + U A1 + U^2 A2 and
  B(w, U) = B0 + U B1 + U^2 B2 (strip-theory form). For harmonic motion the radiation force
  is F = -H x with H = -w^2 A + i w B, so the coefficient of U^n (n = 1, 2) is
  H_n = -w^2 A_n + i w B_n = s^2 A_n,inf + G_n(s), s = i w, and each significant G_n,ij is
  fitted as G = S + D s + R(s), R strictly proper and stable
  (`radiation.fit_speed_terms`): a stiffness S, a damping D and a memory R driven by the
  DISPLACEMENT eta_j. In the time domain
      F_n = -U^n (A_n,inf nu' + D_n nu + S_n eta + c_n x_n),   x_n' = a_n x_n + b_n eta.
  This is exact for strip theory's structure: e.g. STF B35 = B35^0 + U A33, A35 = A35^0 -
  U B33/w^2 give G_1,35 = A33,inf s + K33(s) (the heave memory driven by pitch), and
  A55 += U^2 A33/w^2, B55 += U^2 B33/w^2 give G_2,55 = -A33,inf - K33(s)/s (the Munk
  moment and its memory). The memory states are driven by eta and nu only, never by U, and
  U multiplies only their outputs, so `ship.speed` may change during a run without a jump
  in any state; at every constant speed the model reproduces the database's A(w, U),
  B(w, U) to the fit errors in `info`. `ModelOptions(speed_terms="high-frequency")` keeps
  only the high-frequency limits instead (Perez & Fossen 2007, MIC 28(1); Fossen 2011
  ch. 5: memory at U = 0; D_n = B_n(w_max), S_n = -w_max^2 (A_n(w_max) - A_n,inf)), which
  misses the frequency dependence of the speed terms (e.g. U B33(w) eta5).
  CAUTION: at speed, strip theory's sway-yaw has no restoring and a destabilising Munk
  moment (S_2,66 ~ -A22); without the viscous hull lift of manoeuvring theory the linear
  sway-yaw model is directionally unstable at speed (growth rate ~0.1-0.2 /s on a 100 m
  hull at 3-9 m/s). Close the loop with the rudder (an autopilot) or use the spring.
* Rigid body: the database mass matrix about the reference point; no Coriolis terms since
  the axes translate steadily (Newton's law holds in them).
* Fins (roll stabilisers, an antisymmetric pair): lift per fin L = 0.5 rho U|U| A CL_a d,
  d = fin.angle hard-clipped to +-fin.max_angle (exact linear behaviour inside the limits;
  the Jacobian is zero beyond them); roll moment K = 2 L fin.lever. Convention: a POSITIVE
  fin.angle gives a POSITIVE (starboard-down) roll moment. U|U| (= U^2 ahead) makes the
  moment reverse astern.
* Rudder: lift Y = 0.5 rho U|U| A CL_a d_r (d_r hard-clipped at +-rudder.max_angle), acting
  in +y (to starboard) for a positive rudder.angle at the centre of pressure
  (rudder.x, 0, rudder.z): sway force Y, roll moment -rudder.z Y, yaw moment rudder.x Y
  (rudder aft, x < 0: a positive angle turns the bow to port).
* External force/moment force.external.* in body axes at the origin, added as is.
* Optional weak horizontal spring on surge, sway and yaw (keeps a drifting ship near its
  mean position and on its course in long runs; a stand-in for mooring/DP/autopilot):
  k_j = m_j w_s^2 + max(0, -S_jj(U)), d_j = 2 zeta_s m_j w_s, w_s = 2 pi /
  model.spring.period_s, m_j the diagonal of M + A_inf(U), S(U) the static (s = 0) speed
  stiffness of the radiation terms: the spring first cancels a negative static stiffness
  (the Munk yaw moment) and then adds m_j w_s^2, which makes the linear model stable at any
  speed. Period 0 = off (the default: the spring changes the low-frequency response, leave
  it off for analysis, and on for long runs at speed without an autopilot).
* Quadratic roll damping b44q |p| p: the only nonlinearity (b44q defaults to the database's
  quadratic_roll_damping, 0 for a purely linear model).

Outputs: motions, velocities, accelerations (nu', direct feed-through of the inputs), the
hydrodynamic load (excitation + radiation + restoring + viscous damping: everything except
actuators, external forces and the artificial spring; so M nu' = load + actuators +
external - spring), actuator forces, and per named point P = (xp, yp, zp):
vertical displacement z_P = heave + yp roll - xp pitch (m, + down, small angles), its
velocity and acceleration, and the relative motion r_P = zeta_P + z_P (m): the rise of the
local water surface relative to the point (+ = deeper immersion; green water when r_P
exceeds the freeboard, emergence when r_P < -draft at P), zeta_P the internal input
wave.elevation.<point>.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.excitation import ExcitationTable
from seakeep_model.motion.radiation import (
    DEFAULT_MAX_ORDER,
    DEFAULT_THRESHOLD,
    RadiationStateSpace,
    SpeedStateSpace,
    fit_radiation,
    fit_speed_terms,
    response_weights,
)
from seakeep_model.strip.database import DOF_NAMES, HydroDatabase

AXIS_FORCE = ("force.x", "force.y", "force.z", "moment.k", "moment.m", "moment.n")
MOTION_UNITS = ("m", "m", "m", "rad", "rad", "rad")
VELOCITY_UNITS = ("m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s")
ACCEL_UNITS = ("m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2")
FORCE_UNITS = ("N", "N", "N", "N.m", "N.m", "N.m")
DAMPING_UNITS = ("N.s/m", "N.s/m", "N.s/m", "N.m.s/rad", "N.m.s/rad", "N.m.s/rad")
EXTERNAL_NAMES = ("x", "y", "z", "k", "m", "n")


@dataclass(frozen=True)
class Variable:
    """One scalar of the model, as it appears in the FMU (see INTERFACES.md)."""

    name: str
    unit: str
    description: str
    start: float
    causality: str
    variability: str = "continuous"
    min: float | None = None
    max: float | None = None


@dataclass(frozen=True)
class FinOptions:
    """An antisymmetric pair of roll-stabiliser fins.

    area: plan area of ONE fin, m^2; lift_slope: CL_alpha, 1/rad; lever: roll lever arm of each
    fin's lift about the x axis, m; max_angle: saturation angle, rad.
    """

    area: float
    lift_slope: float
    lever: float
    max_angle: float


@dataclass(frozen=True)
class RudderOptions:
    """A rudder: area m^2, lift_slope 1/rad, centre of pressure x, z (body axes, m), max_angle
    rad."""

    area: float
    lift_slope: float
    x: float
    z: float
    max_angle: float


# Zero-speed kernel fit tolerance (normalised, response-weighted L2 error). The response
# weights are compressed (radiation.WEIGHT_EXPONENT), so the error at a lightly damped
# resonance counts less than the response error it causes: on the Wigley hull (potential
# roll damping only) tol 0.02 stopped sway and roll at order 4 and left 9-13 % response
# errors at roll resonance (the sway kernel enters the roll mode about the waterline); 0.005
# gives <= 0.4 % in sway/roll/yaw/heave and 1 % in pitch for 8 more states (36 in all).
MODEL_FIT_TOL = 0.005


@dataclass(frozen=True)
class ModelOptions:
    """Options of build_model.

    fins, rudder: actuator data (None: the inputs exist but act with zero area).
    points: named points for local motions, name -> (x, y, z) body axes, m.
    speed: start value of the input ship.speed, m/s.
    spring_period_s, spring_damping_ratio: the weak horizontal spring (period 0 = off).
    radiation: a pre-fitted RadiationStateSpace (None: fitted from the database with fit_tol
    (normalised, response-weighted error), fit_max_order, fit_threshold); speed_fit_tol: the
    tolerance of the speed-term fits (uniform weights; the smaller of it and fit_tol).
    speed_terms: "fitted" (speed terms as fitted displacement-driven memories, the default)
    or "high-frequency" (their high-frequency limits only); speed_fit: a pre-fitted
    SpeedStateSpace for "fitted".
    depth: water depth, m (inf = deep), passed to the runtime for the wave numbers.
    """

    fins: FinOptions | None = None
    rudder: RudderOptions | None = None
    points: Mapping[str, tuple[float, float, float]] = field(default_factory=dict)
    speed: float = 0.0
    spring_period_s: float = 0.0
    spring_damping_ratio: float = 0.7
    radiation: RadiationStateSpace | None = None
    speed_terms: str = "fitted"
    speed_fit: SpeedStateSpace | None = None
    depth: float = float("inf")
    fit_tol: float = MODEL_FIT_TOL
    speed_fit_tol: float = 0.005
    fit_max_order: int = DEFAULT_MAX_ORDER
    fit_threshold: float = DEFAULT_THRESHOLD

    @classmethod
    def from_hull(cls, hull, **overrides) -> ModelOptions:
        """Options from a loaded Hull: its [fins], [rudder] and [points] tables.

        Fin lever = distance of the starboard fin's centre of pressure from the x axis,
        hypot(y, z) (the lift acts normal to a radial fin). Rudder x, z from its position.
        Keyword overrides replace any field (e.g. speed=, spring_period_s=).
        """
        fins = rudder = None
        if getattr(hull, "fins", None) is not None:
            f = hull.fins
            fins = FinOptions(area=float(f.area), lift_slope=float(f.lift_slope),
                              lever=float(np.hypot(f.position[1], f.position[2])),
                              max_angle=float(f.max_angle))
        if getattr(hull, "rudder", None) is not None:
            r = hull.rudder
            rudder = RudderOptions(area=float(r.area), lift_slope=float(r.lift_slope),
                                   x=float(r.position[0]), z=float(r.position[2]),
                                   max_angle=float(r.max_angle))
        points = {k: tuple(float(c) for c in v) for k, v in getattr(hull, "points", {}).items()}
        values = {"fins": fins, "rudder": rudder, "points": points,
                  "depth": float(getattr(hull, "depth", float("inf")))}
        values.update(overrides)
        return cls(**values)


@dataclass(frozen=True)
class ZeroInputVariant:
    """The model's ode and out specialised to one input being 0 (`input`, by name): the same
    values there (to rounding), fewer operations (the nonlinear model without its regular-wave
    terms when wave.amplitude = 0). The FMU evaluates it instead of the full functions while
    that input is 0 (build_fmu/codegen.py, skm_out_ode_zero)."""

    input: str
    ode: ca.Function
    out: ca.Function


@dataclass(frozen=True)
class SymbolicModel:
    """The model as CasADi functions plus the named variables (order = vector order).
    zero_input_variant: optional `ZeroInputVariant` (None: none)."""

    states: tuple[Variable, ...]
    inputs: tuple[Variable, ...]
    parameters: tuple[Variable, ...]
    outputs: tuple[Variable, ...]
    ode: ca.Function
    ode_jac_x: ca.Function
    ode_jac_u: ca.Function
    out: ca.Function
    out_jac_x: ca.Function
    out_jac_u: ca.Function
    excitation: ExcitationTable
    radiation: RadiationStateSpace
    speed: SpeedStateSpace | None
    info: dict
    zero_input_variant: ZeroInputVariant | None = None

    @property
    def nx(self) -> int:
        return len(self.states)

    @property
    def nu(self) -> int:
        return len(self.inputs)

    @property
    def np(self) -> int:
        return len(self.parameters)

    @property
    def ny(self) -> int:
        return len(self.outputs)

    def index(self, group: str, name: str) -> int:
        """Position of a variable by name in 'states', 'inputs', 'parameters' or 'outputs'."""
        for k, v in enumerate(getattr(self, group)):
            if v.name == name:
                return k
        raise SeakeepError(f"model has no {group[:-1]} named '{name}'")

    def defaults(self, group: str) -> np.ndarray:
        """Start values of a group as an array."""
        return np.array([v.start for v in getattr(self, group)], dtype=float)


def _validate(db: HydroDatabase, opt: ModelOptions) -> None:
    for name, (x, y, z) in opt.points.items():
        if not name or not name.replace("_", "").isalnum():
            raise SeakeepError(f"model point '{name}': name must be alphanumeric/underscore")
        if not all(np.isfinite([x, y, z])):
            raise SeakeepError(f"model point '{name}': coordinates must be finite")
    for label, obj in (("fins", opt.fins), ("rudder", opt.rudder)):
        if obj is not None:
            if obj.area < 0 or obj.max_angle <= 0:
                raise SeakeepError(f"model {label}: area must be >= 0 and max_angle > 0")
    if opt.speed_terms not in ("fitted", "high-frequency"):
        raise SeakeepError(f"model speed_terms '{opt.speed_terms}': use 'fitted' or "
                           "'high-frequency'")
    if opt.spring_period_s < 0 or opt.spring_damping_ratio < 0:
        raise SeakeepError("model spring: period and damping ratio must be >= 0")


def speed_terms(db: HydroDatabase) -> dict[str, np.ndarray]:
    """High-frequency speed matrices (3, 6, 6) A_n,inf, B_n,inf, C_n,inf (n = 0, 1, 2), for
    speed_terms="high-frequency".

    n = 0 entries of B and C are zero (the zero-speed damping is in the memory kernel).
    """
    w_max = float(db.omega_e[-1])
    a_inf = np.array(db.added_mass_inf, dtype=float)
    b_inf = np.array(db.damping[:, -1], dtype=float)
    c_inf = -(w_max**2) * (np.array(db.added_mass[:, -1]) - a_inf)
    b_inf[0] = 0.0
    c_inf[0] = 0.0
    return {"A_inf": a_inf, "B_inf": b_inf, "C_inf": c_inf}


def build_model(db: HydroDatabase, options: ModelOptions | None = None) -> SymbolicModel:
    """The coupled 6-DOF Cummins model of `db` as CasADi functions (see the module docstring)."""
    opt = options or ModelOptions()
    _validate(db, opt)
    rad = opt.radiation
    # response weighting of the fits: an error counts as the relative response error it
    # causes (radiation.response_weights), i.e. most at the resonances
    wts = response_weights(db.omega_e, db.mass_matrix, db.added_mass[0],
                           db.damping[0] + db.viscous_damping[None], db.restoring)
    if rad is None:
        rad = fit_radiation(db.omega_e, db.added_mass[0], db.damping[0], db.added_mass_inf[0],
                            tol=opt.fit_tol, max_order=opt.fit_max_order,
                            threshold=opt.fit_threshold, weights=wts)
    nr0 = rad.n_states
    spd = None
    if opt.speed_terms == "fitted":
        spd = opt.speed_fit
        if spd is None:
            spd = fit_speed_terms(db.omega_e, db.added_mass, db.damping, db.added_mass_inf,
                                  speed_ref=max(float(db.speed[-1]), 1.0),
                                  tol=min(opt.speed_fit_tol, opt.fit_tol),
                                  max_order=opt.fit_max_order, threshold=opt.fit_threshold)
        sp = {"A_inf": np.array(db.added_mass_inf, dtype=float), "B_inf": spd.damping,
              "C_inf": spd.stiffness}
        nr1, nr2 = spd.n_states(1), spd.n_states(2)
    else:
        sp = speed_terms(db)
        nr1 = nr2 = 0
    nr = nr0 + nr1 + nr2
    points = dict(opt.points)

    # ---- variables -------------------------------------------------------------------
    states = [Variable(f"motion.{d}", MOTION_UNITS[k], f"{d} displacement (body axes)", 0.0,
                       "local") for k, d in enumerate(DOF_NAMES)]
    states += [Variable(f"velocity.{d}", VELOCITY_UNITS[k], f"{d} velocity", 0.0, "local")
               for k, d in enumerate(DOF_NAMES)]
    pair_of = []
    for f in rad.fits:
        pair_of += [(f.i, f.j, m) for m in range(f.order)]
    labels = [f"zero-speed radiation memory state {m} of pair {DOF_NAMES[i]}-{DOF_NAMES[j]}"
              for i, j, m in pair_of]
    for f in (spd.fits if spd is not None else ()):
        labels += [f"U^{f.power} radiation memory state {m} of pair {DOF_NAMES[f.i]}-"
                   f"{DOF_NAMES[f.j]} (driven by displacement)" for m in range(f.order)]
    states += [Variable(f"radiation.x{k}", "1", text, 0.0, "local")
               for k, text in enumerate(labels)]

    inputs = [
        Variable("ship.speed", "m/s", "ship speed ahead", float(opt.speed), "input"),
        Variable("fin.angle", "rad", "fin angle (antisymmetric pair; + gives + roll moment)",
                 0.0, "input"),
        Variable("rudder.angle", "rad", "rudder angle (+ gives a starboard force at the rudder)",
                 0.0, "input"),
    ]
    inputs += [Variable(f"force.external.{n}", FORCE_UNITS[k],
                        f"external {'force' if k < 3 else 'moment'} {n}, body axes, at the origin",
                        0.0, "input") for k, n in enumerate(EXTERNAL_NAMES)]
    inputs += [Variable(f"excitation.{AXIS_FORCE[k]}", FORCE_UNITS[k],
                        f"wave excitation {DOF_NAMES[k]} (filled by the runtime)", 0.0,
                        "internal") for k in range(6)]
    inputs += [Variable(f"wave.elevation.{n}", "m",
                        f"wave elevation (+ up) at point {n} (filled by the runtime)", 0.0,
                        "internal") for n in points]

    fins = opt.fins or FinOptions(0.0, 0.0, 0.0, np.radians(25.0))
    rud = opt.rudder or RudderOptions(0.0, 0.0, 0.0, 0.0, np.radians(35.0))
    params = [Variable(f"model.damping.extra.{d}", DAMPING_UNITS[k],
                       f"added linear {d} damping", 0.0, "parameter", "tunable")
              for k, d in enumerate(DOF_NAMES)]
    params += [
        Variable("model.roll_damping.quadratic", "N.m.s2/rad2", "quadratic roll damping b44q",
                 float(db.quadratic_roll_damping), "parameter", "tunable", min=0.0),
    ]
    params += [Variable(f"model.inertia.extra.{d}", "kg.m2", f"added {d} moment of inertia",
                        0.0, "parameter", "tunable") for d in ("roll", "pitch", "yaw")]
    params += [Variable(f"model.restoring.extra.{d}", u, f"added {d} restoring", 0.0,
                        "parameter", "tunable")
               for d, u in (("heave", "N/m"), ("roll", "N.m/rad"), ("pitch", "N.m/rad"))]
    params += [
        Variable("model.spring.period_s", "s", "period of the weak surge/sway/yaw spring (0 off)",
                 float(opt.spring_period_s), "parameter", "tunable", min=0.0),
        Variable("model.spring.damping_ratio", "1", "damping ratio of the spring",
                 float(opt.spring_damping_ratio), "parameter", "tunable", min=0.0),
        Variable("fin.area", "m2", "plan area of one fin", float(fins.area), "parameter",
                 "fixed", min=0.0),
        Variable("fin.lift_slope", "1/rad", "fin lift slope CL_alpha", float(fins.lift_slope),
                 "parameter", "fixed"),
        Variable("fin.lever", "m", "roll lever of each fin's lift", float(fins.lever),
                 "parameter", "fixed"),
        Variable("fin.max_angle", "rad", "fin saturation angle", float(fins.max_angle),
                 "parameter", "fixed", min=0.0),
        Variable("rudder.area", "m2", "rudder area", float(rud.area), "parameter", "fixed",
                 min=0.0),
        Variable("rudder.lift_slope", "1/rad", "rudder lift slope CL_alpha",
                 float(rud.lift_slope), "parameter", "fixed"),
        Variable("rudder.x", "m", "x of the rudder centre of pressure", float(rud.x),
                 "parameter", "fixed"),
        Variable("rudder.z", "m", "z (down) of the rudder centre of pressure", float(rud.z),
                 "parameter", "fixed"),
        Variable("rudder.max_angle", "rad", "rudder saturation angle", float(rud.max_angle),
                 "parameter", "fixed", min=0.0),
    ]

    # ---- symbols ---------------------------------------------------------------------
    nx, nu_, np_ = 12 + nr, len(inputs), len(params)
    x = ca.SX.sym("x", nx)
    u = ca.SX.sym("u", nu_)
    p = ca.SX.sym("p", np_)
    pi = {v.name: p[k] for k, v in enumerate(params)}
    ui = {v.name: u[k] for k, v in enumerate(inputs)}
    eta, nu = x[0:6], x[6:12]
    xr0 = x[12:12 + nr0]
    xr1 = x[12 + nr0:12 + nr0 + nr1]
    xr2 = x[12 + nr0 + nr1:]
    speed = ui["ship.speed"]

    def poly(mats: np.ndarray) -> ca.SX:
        return ca.DM(mats[0]) + speed * ca.DM(mats[1]) + speed**2 * ca.DM(mats[2])

    rho = float(db.rho)
    a_inf_u = poly(sp["A_inf"])
    b_inf_u = poly(sp["B_inf"])
    c_inf_u = poly(sp["C_inf"])
    d_inertia = ca.diag(ca.vertcat(0, 0, 0, pi["model.inertia.extra.roll"],
                                   pi["model.inertia.extra.pitch"],
                                   pi["model.inertia.extra.yaw"]))
    m_total = ca.DM(db.mass_matrix) + d_inertia + a_inf_u
    b_lin = ca.DM(db.viscous_damping) + ca.diag(
        ca.vertcat(*[pi[f"model.damping.extra.{d}"] for d in DOF_NAMES])) + b_inf_u
    c_total = ca.DM(db.restoring) + ca.diag(ca.vertcat(
        0, 0, pi["model.restoring.extra.heave"], pi["model.restoring.extra.roll"],
        pi["model.restoring.extra.pitch"], 0)) + c_inf_u

    mu_rad = ca.SX.zeros(6)
    xr_dots = []
    if nr0:
        mu_rad += ca.DM(rad.c) @ xr0
        xr_dots.append(ca.DM(rad.a) @ xr0 + ca.DM(rad.b) @ nu)
    for power, xs, n_s in ((1, xr1, nr1), (2, xr2, nr2)):
        if n_s:
            mu_rad += speed**power * (ca.DM(spd.c[power]) @ xs)
            xr_dots.append(ca.DM(spd.a[power]) @ xs + ca.DM(spd.b[power]) @ eta)
    xr_dot = ca.vertcat(*xr_dots) if xr_dots else ca.SX.zeros(0)

    quad = ca.vertcat(0, 0, 0, pi["model.roll_damping.quadratic"] * ca.fabs(nu[3]) * nu[3], 0, 0)
    tau_exc = ca.vertcat(*[ui[f"excitation.{AXIS_FORCE[k]}"] for k in range(6)])
    tau_ext = ca.vertcat(*[ui[f"force.external.{n}"] for n in EXTERNAL_NAMES])

    q_dyn = 0.5 * rho * speed * ca.fabs(speed)
    fin_angle = ca.fmin(ca.fmax(ui["fin.angle"], -pi["fin.max_angle"]), pi["fin.max_angle"])
    fin_lift = q_dyn * pi["fin.area"] * pi["fin.lift_slope"] * fin_angle
    fin_moment = 2.0 * fin_lift * pi["fin.lever"]
    rud_angle = ca.fmin(ca.fmax(ui["rudder.angle"], -pi["rudder.max_angle"]),
                        pi["rudder.max_angle"])
    rud_force = q_dyn * pi["rudder.area"] * pi["rudder.lift_slope"] * rud_angle
    tau_act = ca.vertcat(0, rud_force, 0, fin_moment - pi["rudder.z"] * rud_force, 0,
                         pi["rudder.x"] * rud_force)

    period = pi["model.spring.period_s"]
    w_s = ca.if_else(period > 0, 2 * np.pi / ca.fmax(period, 1e-12), 0.0)
    m_diag = ca.diag(m_total)
    sel = ca.DM([1, 1, 0, 0, 0, 1])
    # static speed stiffness (stiffness + memory at s = 0) of the horizontal modes; a
    # negative diagonal (the Munk yaw moment) is cancelled by the spring when it is on
    s_static = ca.diag(c_inf_u)
    if spd is not None:
        for power in (1, 2):
            if spd.n_states(power):
                dc = -spd.c[power] @ np.linalg.solve(spd.a[power], spd.b[power])
                s_static += speed**power * ca.DM(np.diag(dc))
    k_comp = ca.if_else(period > 0, ca.fmax(-s_static, 0.0), ca.DM.zeros(6))
    tau_spring = sel * ((m_diag * w_s**2 + k_comp) * eta
                        + 2 * pi["model.spring.damping_ratio"] * m_diag * w_s * nu)

    load_hydro_wo_inertia = tau_exc - b_lin @ nu - quad - mu_rad - c_total @ eta
    rhs = load_hydro_wo_inertia + tau_act + tau_ext - tau_spring
    nu_dot = ca.solve(m_total, rhs)
    load = load_hydro_wo_inertia - a_inf_u @ nu_dot
    xdot = ca.vertcat(nu, nu_dot, xr_dot)

    # ---- outputs ---------------------------------------------------------------------
    outputs = [Variable(f"motion.{d}", MOTION_UNITS[k], f"{d} displacement", 0.0, "output")
               for k, d in enumerate(DOF_NAMES)]
    outputs += [Variable(f"velocity.{d}", VELOCITY_UNITS[k], f"{d} velocity", 0.0, "output")
                for k, d in enumerate(DOF_NAMES)]
    outputs += [Variable(f"acceleration.{d}", ACCEL_UNITS[k], f"{d} acceleration", 0.0,
                         "output") for k, d in enumerate(DOF_NAMES)]
    outputs += [Variable(f"load.{AXIS_FORCE[k]}", FORCE_UNITS[k],
                         f"hydrodynamic load {DOF_NAMES[k]} (excitation+radiation+restoring+"
                         "damping)", 0.0, "output") for k in range(6)]
    outputs += [
        Variable("fin.roll_moment", "N.m", "roll moment of the fins", 0.0, "output"),
        Variable("rudder.sway_force", "N", "sway force of the rudder", 0.0, "output"),
    ]
    y_exprs = [eta, nu, nu_dot, load, fin_moment, rud_force]
    for name, (xp, yp, _zp) in points.items():
        zeta = ui[f"wave.elevation.{name}"]
        z_p = eta[2] + yp * eta[3] - xp * eta[4]
        v_p = nu[2] + yp * nu[3] - xp * nu[4]
        a_p = nu_dot[2] + yp * nu_dot[3] - xp * nu_dot[4]
        outputs += [
            Variable(f"point.{name}.displacement", "m", f"vertical displacement (+ down) at "
                     f"{name}", 0.0, "output"),
            Variable(f"point.{name}.velocity", "m/s", f"vertical velocity (+ down) at {name}",
                     0.0, "output"),
            Variable(f"point.{name}.acceleration", "m/s2",
                     f"vertical acceleration (+ down) at {name}", 0.0, "output"),
            Variable(f"point.{name}.relative_motion", "m",
                     f"local wave elevation + vertical displacement at {name} (+ = immersion)",
                     0.0, "output"),
        ]
        y_exprs += [z_p, v_p, a_p, zeta + z_p]
    y = ca.vertcat(*y_exprs)

    ode = ca.Function("ode", [x, u, p], [xdot], ["x", "u", "p"], ["xdot"])
    out = ca.Function("out", [x, u, p], [y], ["x", "u", "p"], ["y"])

    def jac(name, expr, wrt, wrt_name):
        return ca.Function(name, [x, u, p], [ca.densify(ca.jacobian(expr, wrt))],
                           ["x", "u", "p"], [f"d_{wrt_name}"])

    info = {
        "radiation": rad.info(),
        "speed_terms": {k: v.tolist() for k, v in sp.items()},
        "speed_terms_method": opt.speed_terms,
        "speed_fit": spd.info() if spd is not None else None,
        "state_blocks": {"eta": [0, 6], "nu": [6, 12], "radiation_u0": [12, 12 + nr0],
                         "radiation_u1": [12 + nr0, 12 + nr0 + nr1],
                         "radiation_u2": [12 + nr0 + nr1, 12 + nr]},
        "fin_saturation": "hard clip",
        "points": {k: list(v) for k, v in points.items()},
        "database": db.name,
        "g": float(db.g),
        "rho": float(db.rho),
        "depth": float(opt.depth),
        "source": db.source,
    }
    return SymbolicModel(
        states=tuple(states), inputs=tuple(inputs), parameters=tuple(params),
        outputs=tuple(outputs), ode=ode,
        ode_jac_x=jac("ode_jac_x", xdot, x, "x"), ode_jac_u=jac("ode_jac_u", xdot, u, "u"),
        out=out, out_jac_x=jac("out_jac_x", y, x, "x"), out_jac_u=jac("out_jac_u", y, u, "u"),
        excitation=ExcitationTable.from_database(db), radiation=rad, speed=spd, info=info,
    )
