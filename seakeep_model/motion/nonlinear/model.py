"""Large-amplitude heave-pitch (Chu 1963) with nonlinear roll, as one CasADi SymbolicModel.

Reference: W.-H. Chu, "A Preliminary Analysis of Nonlinear Coupled Pitching and Heaving Motions
in Regular Waves", Schiffstechnik 10 (1963) (notes: shared/reference/
nonlinear_heave_pitch_and_roll_periods.md, part B). Written in the DESIGN axes (x forward,
z down, origin O midship in the calm waterplane); Chu's x' points aft (x_Chu = -x), heave and
pitch signs are the same (heave + down, pitch + bow up).

Coordinates q = (Z, theta, phi): earth-vertical heave of O (+ down), pitch (+ bow up), roll
(+ starboard down); surge, sway and yaw are not modelled (the ship moves at the steady speed
U = ship.speed). A body point (x, z) is at earth X = x cos(theta) + z sin(theta) forward and
depth D = Z - x sin(theta) + z cos(theta).

Wave: one regular deep-water wave, inputs wave.amplitude a, wave.omega w, wave.heading mu
(deg, 180 head seas), k = w^2/g, zeta(X) = a cos(psi), psi = k X cos(mu) - wave.phase, with
the state wave.phase' = w - k U cos(mu) (= w_e; start 0). This is DESIGN's
zeta = a cos(k(x cos mu + y sin mu) - w t + eps) at y = 0 with eps = 0, the travelled distance
in the phase (a speed change keeps the phase continuous). Sectional forces use the centreline
elevation (exact in head and following seas; in oblique seas the variation across the beam is
neglected).

Irregular sea (option wave_basis = M, default 5; 0 leaves it out): the internal inputs
wave.station.* (station_waves.py; filled once per stage time by the runtime: that module in
the Python simulator, fmu_src/sk_station_waves.c in the FMU, from the sea.* components) give
per station the sea's elevation at the nominal earth point x_i (+ travel), its slope
d zeta/dX (the section's surface point X_i moves by X_i - x_i = x_i (cos theta - 1)
- h0 sin theta under pitch: zeta(X_i) ~ zeta_i + slope (X_i - x_i)), and, split over M basis
wave numbers kappa_m (Chebyshev nodes of the components' k range, Lagrange weights in k), the
elevation and the vertical and horizontal surface velocities with their rates. The regular
wave stays exact in CasADi (its k, its own X_i: the regular-wave results are those without
the sea inputs, to the rounding of w_r = a^2 |w_e| / a^2); the sea adds, per basis m, the
same k-dependent terms (`wave_k`: e^{-k r0}, G, the Smith factor, one function used for the
wave's k and each kappa_m):
Froude-Krylov rho g kappa_m zeta_m e^{-kappa_m r0} G(kappa_m) and orbital velocity
e^{-kappa_m r0} smith(kappa_m) (vx_m sin(theta) - vz_m cos(theta)); the inputs' rates enter
the directional time derivatives (m', v_w, h). Approximations of the sea part: the basis
interpolation of the k dependence (M = 5: <= 0.12 % of e^{-kD} for k D <= 3), the
displacement X_i - x_i only through the slope in the immersion h (in the Froude-Krylov term
and the velocities the nominal station values: relative error O(k (X_i - x_i))).
Representative frequency with a sea: the energy-weighted mean encounter frequency
(sum a_j^2 |w_e,j| + a^2 |w_e|) / (sum a_j^2 + a^2) of the sea's components and the wave
(the inputs wave.station.energy, .energy_omega, computed at the current speed).

Per strip x_i, per time step (tables.py for the section functions):
* local immersion h_i = (Z + zeta(X_i) - x_i sin(theta)) / cos(theta), the height of the
  local surface above the design waterline along the section's z axis; the surface point is
  found by one fixed-point pass of Chu's implicit (7)+(8): X_i = x_i cos(theta) - h0 sin(theta)
  with h0 from zeta(x_i cos(theta)). Keel emerges when h_i < -draft_i (bow emergence: A = b =
  m' = 0 there).
* buoyancy (hydrostatic pressure rho g D integrated over the wetted volume up to the local
  surface, with the dynamic pressure integrated as a volume force below): vertical force
      f_B = -rho g A(h),   pitch moment rho g (x cos(theta) A + sin(theta) S)
  (Chu's (5)/(10): the free-surface "lid" terms cancel between his F_B and F_w, see below).
* Froude-Krylov dynamic part ("impulsive pressure", Chu's (12)/(13)): the pressure
  p_w = rho g zeta e^{-k D} (Smith effect) as a volume force -grad p_w: vertical
      f_FK = rho g k zeta(X_i) e^{-k (Z - x sin theta)} G_i,  G_i = int int e^{-k cos(theta) z} dA
  with G_i = sum_n (-k cos(theta) z_scale)^n / n! M_n(h_i) (moment series, N = 14 terms; the
  horizontal variation of the wave across a tilted section, Chu's sin(k z sin alpha) part, is
  neglected). In long waves (k -> 0) f_B + f_FK -> -rho g x (area below the actual surface).
  Sign audit (notes B.12): with Chu's surface-integral F_w = -rho g zeta int e^{-kD} dy over
  the wetted contour, his buoyancy must carry the lid term +rho g zeta b (zeta up): only then
  does F_B + F_w equal the volume form above (tests/test_nonlinear_heave_pitch.py).
* apparent mass in momentum form (Chu's (14)-(20)): the strip force along the body z axis
  f_m = -(d/dt - U d/dx)(m' w) with the relative velocity
      w = Z' cos(theta) - x theta' + U sin(theta) - v_w,
  v_w the wave orbital velocity along body z at the section (Smith factor of the section:
  the contour average F1/b of e^{-kD}, as the linear strip theory's diffraction), and
      m'(x, h, w_r) = a33_inf(x, h) * a33(x, w_r) / a33_inf(x, 0):
  the immersion dependence of the infinite-frequency ("reflected body", Lewis/close-fit)
  added mass, scaled at each station to the 2-D added mass at the representative frequency
  w_r = |w_e| of the input wave (clamped to the table), or the parameter
  model.hydro.omega_ref when wave.omega = 0. The d/dx part is integrated by parts (end terms
  at the first and last station: zero for a hull whose end sections are dry; the transom
  term otherwise). The acceleration terms give the added-mass matrix
  [[cos^2 s0, -cos s1], [-cos s1, s2]] (Chu's s0, s1, s2 with x' = -x).
  Chu's momentum form is not energy conserving when m' changes with immersion (it loses
  1/2 dm'/dt w^2, the impact loss of slamming); built with NonlinearOptions(energy_form=True)
  the model has the parameter model.added_mass.energy_form, whose value 1 adds the terms that
  turn it into the Lagrangian (energy-conserving) form (left out by default: the gradient of
  the fluid kinetic energy costs ~40 % of an evaluation).
* radiation damping (the paper neglects wave-making damping, "conservative"; here a default-on
  option, parameter model.radiation_damping = 1): f_d = -b'(x, h, w_r) w with
  b' = a33_inf(x, h) * b33(x, w_r) / a33_inf(x, 0), the 2-D damping of the ordinary strip
  method at the representative frequency on the relative velocity (so the diffraction damping
  is included). It is exact for steady regular waves, approximate in transients.
* forward speed: U sin(theta) in w, the convective operator (Munk moment U int m' w dx, end
  terms). Thrust and profile drag (Chu's (22)-(25), propulsion.py), options off by default
  (model.thrust.on, model.drag.on = 0): thrust T along the body x axis, held at the
  calm-water drag C_D A_0 1/2 rho U|U| (or model.thrust.force), vertical part -T sin(theta),
  moment T z_T about G (z_T = model.thrust.lever, thrust line below G); the drag
  C_D 1/2 rho U|U| per unit area of the wetted centreplane (each station from the local
  surface to the keel), horizontal, with its moment about G and no vertical force; the surge
  imbalance T cos(theta) - D is taken at G (surge is not modelled). Outputs
  propulsion.thrust/.drag, load.thrust.z/.m, load.drag.m; load.force.z/.moment.m include
  them. Friction in vertical flow and surge are not modelled.
* rigid body: mass matrix [[m, -m X_G], [-m X_G, I_O]] with X_G = x_G cos + z_G sin,
  I_O = I_yy,G + m (x_G^2 + z_G^2), the centripetal term m (z_G cos - x_G sin) theta'^2 in
  heave, weight m g at G.
* roll: I' phi'' = -m g [GZ(phi) + (GM(t) - GM_0) sin(phi)] - B1 phi' - Bq |phi'| phi' + K_ext,
  GZ(phi) the hull's calm-water GZ curve (fixed trim; as a cubic spline of its integral
  Pi(phi), GZ = Pi'), GM(t) = BM + z_G - z_B of the instantaneous wetted sections
  (I_T = sum b(h_i)^3 / 12, the volume and centroid of the wetted sections), GM_0 its calm
  value: the crest/trough passage along the hull varies GM and drives parametric roll. The
  potential m g (GM - GM_0)(1 - cos phi) also acts on heave and pitch (its gradient), so the
  heave-pitch-roll system stays conservative in calm water. I' = I_xx,G + A44 about G at the
  roll natural frequency (sections, zero speed). B1, Bq from the hull's decay-test
  extinction coefficients a, b (dphi = a phi + b phi^2 per swing): B1 = (2/pi) I' a w_phi,
  Bq = (3/4) I' b (equal energy per cycle; Tasai), or a fraction of critical; bilge keels
  are not converted here (set the parameters). Roll has no direct wave excitation in this
  model (head/following seas: none by symmetry): it is excited parametrically and by
  force.external.k; roll does not feed back on the heave-pitch added mass.

Slamming and deck events at the forefoot (the station nearest 0.1 L aft of the forward
perpendicular, Ochi) and the bow (forward perpendicular or the hull point 'bow'):
outputs slam.keel_immersion = h + draft at the forefoot (< 0: keel emerged),
slam.relative_velocity = dh/dt there (+ = entering), slam.pressure = the flat-plate
pressure at the keel, Chu (38) at y = 0: rho (dw/dt b/2 + 1/2 db/dh dh/dt w),
event.bow_emergence = 1 while the forefoot keel is out of the water, event.slamming = 1 while
the keel is within model.slamming.band of re-entry (0 <= keel immersion < band) entering
faster than model.slamming.threshold (default Ochi's 0.093 sqrt(g L): 12 ft/s at 520 ft),
event.green_water = 1 while the relative bow motion h_bow exceeds the bow freeboard.
The FMU runtime counts and keeps peaks at every accepted integrator substep (fmu_src/sk_events.c;
Integer outputs event.<flag>.count, rising edges 0 -> 1 since the start of the run; Real
outputs event.bow_emergence.peak = max(-slam.keel_immersion) m, event.slamming.peak_velocity
and .peak_pressure = max slam.relative_velocity (m/s) and slam.pressure (Pa) at slamming
samples, event.green_water.peak = max(bow.relative_motion - freeboard) m, all >= 0, reset by
fmiReset; the rules: `events.PEAK_RULES`, `events.sampled_events` the same in numpy);
`events.count_events` counts crossings between samples of a simulation. Per station i,
section.sNN.load (NN = 00, 01, ...) is the hydrodynamic loading per unit length along body z
(N/m, + down: buoyancy + Froude-Krylov + apparent mass, its convective U d/dx(m'w) part by
finite differences over the stations, + damping; Chu's (36a-c)); `analysis.hull_girder_loads`
adds the inertia m_s(x)(g cos(theta) - a_z'(x)) of a mass distribution and integrates shear
and bending moment. Green water on deck is not modelled as a load (above the deck edge the
section is fully submerged: buoyancy constant, width 0, added mass held at its deck value).
The wave orbital velocity in w uses the Smith factor of the section frozen at its deck-edge
value once the deck is under water.

Limitations: deep water; long-crested or short-crested seas felt along the centreline only
(no variation across the beam, no sway/yaw/roll excitation); no surge, sway, yaw; roll is
not wave-excited (parametric only); the wave kinematics above the calm level are
extrapolated (e^{-kD}, D < 0 in a crest; no stretching); input rates (a changing wave.omega)
are not differentiated.

Tables are not-a-knot cubic interpolating splines (the splines casadi's "bspline" interpolant
builds, same values) evaluated as piecewise polynomials (lookup.py): the per-cell coefficients
come from one table lookup at the cell index floor((h - h_0)/dh), the cubic in the local
coordinate is SX, so A = Q', b = Q'' and the Jacobian are exact derivatives at a few hundred
instructions per station and table (no interpolant derivative calls). The area, first moment,
width and added mass are C1 or C2 in h, so Newton's Jacobian is continuous except where the
section itself has a corner (flat keel, deck edge).

Implementation: the per-station physics above (immersion, buoyancy, Froude-Krylov, Smith
factor, apparent mass and damping) is one CasADi Function written once (station.py) and
called for every station, with the sections of all stations in shared tables indexed by the
station; this model sums the strips and adds the rigid body, roll and outputs. The model
declares info["integrator"] = "lam3" (the FMU's and the Python simulator's linearly implicit
Adams-Moulton 3: one model evaluation a step, for this model that is not stiff; W kept
info["w_max_age"] steps; ROS2 steps where it has no history: timedomain.py).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
import scipy.interpolate

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.excitation import ExcitationTable
from seakeep_model.motion.nonlinear.lookup import cubic_spline, station_cubic_splines
from seakeep_model.motion.nonlinear.propulsion import (
    PROPULSION_OUTPUTS,
    propulsion_geometry,
    propulsion_parameters,
    propulsion_terms,
)
from seakeep_model.motion.nonlinear.station import (
    OUT_NAMES,
    call_station,
    clamp,
    station_constants,
    station_function,
)
from seakeep_model.motion.nonlinear.station_waves import (
    BASIS_QUANTITIES,
    QUANTITIES,
    input_names,
)
from seakeep_model.motion.nonlinear.tables import N_MOMENTS, ImmersionTables, build_tables
from seakeep_model.motion.radiation import RadiationStateSpace
from seakeep_model.symbolic.model import SymbolicModel, Variable, ZeroInputVariant

OCHI_FACTOR = 0.093   # threshold re-entry velocity / sqrt(g L) (Ochi 1964: 12 ft/s at 520 ft)


@dataclass(frozen=True)
class NonlinearOptions:
    """Options of build_nonlinear_model.

    speed: start value of ship.speed (m/s). omega_ref: representative frequency for the added
    mass and damping when no wave is given (rad/s; None: the heave natural frequency).
    radiation_damping: start value of the switch (1 on, 0 off). slamming_threshold: m/s (None:
    Ochi's 0.093 sqrt(g L)). slamming_band: m (None: 5 % of the forefoot draft).
    roll_linear, roll_quadratic: roll damping (None: from the hull's [roll_damping]).
    gz_max_deg: the GZ table spans +-gz_max_deg (GZ = 0 beyond: capsized).
    n_fine, n_coarse: immersion grid steps T/n (geometry, added mass); sections_method: of the
    added-mass tables ("auto", "lewis", "frank"). tables: prebuilt ImmersionTables.
    propulsion: False leaves Chu's thrust and profile drag (propulsion.py) out of the
    equations and parameters altogether (True: in, switched off by their parameters).
    wave_basis: M, the number of basis wave numbers of the irregular sea's station inputs
    (station_waves.py; 0: no sea inputs, the regular wave only).
    energy_form: True adds the parameter model.added_mass.energy_form (start 0: Chu's form)
    and the terms that switch to the energy-conserving form; False (default) leaves them out
    (they cost ~40 % of the model's evaluation: the gradient of the fluid kinetic energy).
    """

    speed: float = 0.0
    omega_ref: float | None = None
    radiation_damping: float = 1.0
    slamming_threshold: float | None = None
    slamming_band: float | None = None
    roll_linear: float | None = None
    roll_quadratic: float | None = None
    gz_max_deg: float = 80.0
    n_fine: int = 48
    n_coarse: int = 14
    sections_method: str = "auto"
    tables: ImmersionTables | None = None
    propulsion: bool = True
    wave_basis: int = 5
    energy_form: bool = False


@dataclass
class NonlinearModel:
    """What build gives: the SymbolicModel plus diagnostics (CasADi functions of (x, u, p)).

    strips: per-station (S, 8) columns h, A, S, b, f_B, f_FK, f_m + f_d (z'), m'.
    station: the one strip's Function (station.py) and station_constants its (S, cst) rows.
    energy: total mechanical energy (J; exact only in calm water at U = 0).
    """

    model: SymbolicModel
    tables: ImmersionTables
    strips: ca.Function
    energy: ca.Function
    station: ca.Function | None = None
    station_constants: np.ndarray | None = None
    info: dict = field(default_factory=dict)


def _pair_sum(terms: list):
    """Sum of per-station terms, each station first added to its mirror station (i, S-1-i):
    for a fore-aft symmetric hull at rest the pitch terms then cancel to exactly 0, so a state
    that should stay 0 carries no round-off noise (relative Newton tests need that)."""
    n = len(terms)
    total = terms[n // 2] if n % 2 else 0.0
    for i in range(n // 2):
        total = total + (terms[i] + terms[n - 1 - i])
    return total


def _roll_data(hull, tb: ImmersionTables, gm0: float, opt: NonlinearOptions):
    """(I', w_phi, B1, Bq, source) for roll about G."""
    zg = float(hull.cog[2])
    a44g = tb.a44 - 2 * zg * tb.a24 + zg**2 * tb.a22      # (S, W) about G (sections' signs)
    a44g_tot = tb.weights @ a44g                          # (W,)
    ixx = float(hull.inertia[0, 0])
    c44 = hull.mass * hull.g * gm0
    if c44 <= 0:
        raise SeakeepError(f"nonlinear roll: GM = {gm0:.4g} m must be > 0")
    w = math.sqrt(c44 / (ixx + a44g_tot[-1]))
    for _ in range(30):
        w = math.sqrt(c44 / (ixx + float(np.interp(w, tb.omega, a44g_tot))))
    inertia = ixx + float(np.interp(w, tb.omega, a44g_tot))
    rd = getattr(hull, "roll_damping", None)
    b1 = bq = 0.0
    src = "none"
    if rd is not None:
        if rd.extinction_a is not None or rd.extinction_b is not None:
            a, b = float(rd.extinction_a or 0.0), float(rd.extinction_b or 0.0)
            b1, bq = 2 / math.pi * inertia * a * w, 0.75 * inertia * b
            src = f"extinction a={a:g}, b={b:g}"
        elif rd.fraction_of_critical is not None:
            b1 = 2 * float(rd.fraction_of_critical) * math.sqrt(c44 * inertia)
            src = f"{rd.fraction_of_critical:g} of critical"
        elif rd.bilge_keels is not None:
            src = "bilge keels not converted: set model.roll_damping.*"
    if opt.roll_linear is not None:
        b1, src = float(opt.roll_linear), "options"
    if opt.roll_quadratic is not None:
        bq, src = float(opt.roll_quadratic), "options"
    return inertia, w, b1, bq, src


def build_nonlinear(hull, options: NonlinearOptions | None = None) -> NonlinearModel:
    """The nonlinear heave-pitch-roll model of `hull` (a Hull or a built-in name/path). With
    the irregular sea's bases (wave_basis >= 1) its SymbolicModel carries the variant for
    wave.amplitude = 0 (`ZeroInputVariant`: the same model built without the regular wave's
    terms, ~15 % fewer operations a strip), which the FMU evaluates while that input is 0."""
    if isinstance(hull, str):
        from seakeep_model.hull import load_hull

        hull = load_hull(hull)
    opt = options or NonlinearOptions()
    nl = _build(hull, opt, regular_wave=True)
    if int(opt.wave_basis) == 0:
        return nl
    calm = _build(hull, dataclasses.replace(opt, tables=nl.tables), regular_wave=False)
    variant = ZeroInputVariant("wave.amplitude", calm.model.ode, calm.model.out)
    return dataclasses.replace(nl, model=dataclasses.replace(nl.model,
                                                             zero_input_variant=variant))


def _build(hull, opt: NonlinearOptions, regular_wave: bool) -> NonlinearModel:
    """build_nonlinear's model; regular_wave False: wave.amplitude taken as the constant 0
    (its terms left out; the input stays, with no effect)."""
    if not math.isinf(getattr(hull, "depth", math.inf)):
        raise SeakeepError("nonlinear model: deep water only (hull depth is finite)")
    tb = opt.tables or build_tables(hull, opt.n_fine, opt.n_coarse,
                                    sections_method=opt.sections_method)
    rho, g = float(hull.rho), float(hull.g)
    m = float(hull.mass)
    xg, zg = float(hull.cog[0]), float(hull.cog[2])
    i_o = float(hull.inertia[1, 1]) + m * (xg**2 + zg**2)
    length = float(hull.length)
    xs, wq = tb.x, tb.weights
    n_st = len(xs)
    ha_lo, ha_hi = float(tb.h_am[0]), float(tb.h_am[-1])
    w_lo, w_hi = float(tb.omega[0]), float(tb.omega[-1])
    a0 = tb.a33_inf0
    has0 = a0 > 1e-9 * max(float(a0.max()), 1e-300)
    kappa = np.where(has0[:, None], tb.a33 / np.where(has0, a0, 1.0)[:, None], 1.0)
    beta = np.where(has0[:, None], tb.b33 / np.where(has0, a0, 1.0)[:, None], 0.0)
    f_kappa = cubic_spline("nl_kappa", tb.omega, kappa)
    f_beta = cubic_spline("nl_beta", tb.omega, beta)
    # the sections of all stations in shared tables, station index as an input (station.py)
    hs, i_s, af_s = ca.SX.sym("h"), ca.SX.sym("i"), ca.SX.sym("a_full")
    # (the higher moments divided by n!: the series' coefficients, station.series)
    inv_fact = np.array([1.0 / math.factorial(n) for n in range(2, tb.moments.shape[1])])
    geo_s = station_cubic_splines("nl_geo", tb.h, np.concatenate(
        [tb.q[:, None, :], tb.moments[:, 2:] * inv_fact[None, :, None]], axis=1))(i_s, hs)
    q_s = geo_s[0] + af_s * ca.fmax(hs - float(tb.h[-1]), 0.0)   # fully submerged above
    a_s = ca.jacobian(q_s, hs)
    f_section = ca.Function("nl_section", [i_s, af_s, hs],
                            [q_s, a_s, ca.jacobian(a_s, hs), geo_s[1:]])
    f_am_s = station_cubic_splines("nl_am", tb.h_am, tb.a33_inf[:, None, :])
    zs = tb.z_scale
    dh = float(tb.h[1] - tb.h[0])
    b_floor = 1e-3 * float(np.max(tb.b_exact))   # m: below it the Smith factor is not used

    # GZ: spline of its integral Pi, GZ = Pi'
    phi_max = math.radians(opt.gz_max_deg)
    deg = np.linspace(0.0, opt.gz_max_deg, int(round(opt.gz_max_deg / 2.0)) + 1)
    gz_half = np.asarray(hull.gz(deg), dtype=float)
    phis = np.radians(np.concatenate([-deg[:0:-1], deg]))
    gzs = np.concatenate([-gz_half[:0:-1], gz_half])
    pi_vals = scipy.interpolate.CubicSpline(phis, gzs).antiderivative()(phis)
    pi_vals -= pi_vals[len(deg) - 1]
    f_pi = cubic_spline("nl_gz_potential", phis, pi_vals[None, :])

    # ---- variables -------------------------------------------------------------------
    dofs = ("heave", "pitch", "roll")
    mu_ = ("m", "rad", "rad")
    states = [Variable(f"motion.{d}", u, f"{d} (earth-vertical heave of the origin, + down)"
                       if d == "heave" else f"{d} angle", 0.0, "local")
              for d, u in zip(dofs, mu_, strict=True)]
    states += [Variable(f"velocity.{d}", u + "/s", f"{d} velocity", 0.0, "local")
               for d, u in zip(dofs, mu_, strict=True)]
    states += [Variable("wave.phase", "rad", "phase of the regular wave at the origin: "
                        "w t - k x_s cos(mu) (zeta_0 = a cos(-phase))", 0.0, "local")]
    inputs = [
        Variable("ship.speed", "m/s", "ship speed ahead", float(opt.speed), "input"),
        Variable("wave.amplitude", "m", "regular wave amplitude (0 = none)", 0.0, "input",
                 min=0.0),
        Variable("wave.omega", "rad/s", "regular wave frequency (0 = none)", 0.0, "input",
                 min=0.0),
        Variable("wave.heading", "deg", "regular wave heading mu (180 head seas)", 180.0,
                 "input"),
        Variable("force.external.z", "N", "external vertical force at the origin (+ down)",
                 0.0, "input"),
        Variable("force.external.k", "N.m", "external roll moment", 0.0, "input"),
        Variable("force.external.m", "N.m", "external pitch moment (+ bow up)", 0.0, "input"),
    ]
    # the irregular sea at the stations (internal, filled by the runtime: station_waves.py)
    n_basis = int(opt.wave_basis)
    if not 0 <= n_basis <= 16:   # 16: SK_SW_MAX_BASIS of fmu_src/sk_station_waves.h
        raise SeakeepError(f"nonlinear model: wave_basis = {n_basis} must be in 0..16")
    sea_names = input_names(n_st, n_basis) if n_basis else []
    sea_units = {"kappa": "rad/m", "energy": "m2", "energy_omega": "m2.rad/s", "slope": "1",
                 "zeta_rate": "m/s", "slope_rate": "1/s", "zeta": "m", "vz": "m/s",
                 "vx": "m/s", "vz_rate": "m/s2", "vx_rate": "m/s2"}
    i_sea = len(inputs)
    for name in sea_names:
        parts = name.split(".")
        q = parts[2] if parts[2] in ("kappa", "energy", "energy_omega") else parts[3]
        inputs.append(Variable(name, sea_units[q], "irregular sea at the stations "
                               "(station_waves.py)", 0.0, "internal"))
    omega_ref = float(opt.omega_ref) if opt.omega_ref else None
    # calm-water GM from the tables (consistent with the model's GM(t))
    j0 = int(np.argmin(np.abs(tb.h)))
    area_calm = tb.moments[:, 0, j0]
    vol0 = float(wq @ area_calm)
    zb0 = float(wq @ tb.moments[:, 1, j0]) * zs / vol0
    gm0 = float(wq @ tb.b_exact[:, j0] ** 3) / 12.0 / vol0 + zg - zb0
    inertia_r, w_phi, b1, bq, roll_src = _roll_data(hull, tb, gm0, opt)
    if omega_ref is None:
        c33 = rho * g * float(wq @ tb.b_exact[:, j0])
        a33 = float(wq @ a0)
        omega_ref = math.sqrt(c33 / (m + a33))
        for _ in range(20):
            a33 = float(wq @ (np.array([np.interp(omega_ref, tb.omega, r) for r in tb.a33])))
            omega_ref = math.sqrt(c33 / (m + a33))
    i_ff = int(np.argmin(np.abs(xs - (xs[-1] - 0.1 * length))))
    bow = getattr(hull, "points", {}).get("bow") if getattr(hull, "points", None) else None
    x_bow = float(bow[0]) if bow is not None else float(xs[-1])
    fb_bow = float(-bow[2]) if bow is not None else float(hull.moulded_depth - hull.draft)
    thr = opt.slamming_threshold if opt.slamming_threshold is not None else \
        OCHI_FACTOR * math.sqrt(g * length)
    band = opt.slamming_band if opt.slamming_band is not None else 0.05 * float(tb.draft[i_ff])
    params = [
        Variable("model.radiation_damping", "1", "strip-theory radiation damping on (1) / off "
                 "(0, Chu's assumption)", float(opt.radiation_damping), "parameter", "tunable",
                 0.0, 1.0),
        Variable("model.hydro.omega_ref", "rad/s", "frequency of the added mass and damping "
                 "when wave.omega = 0", float(omega_ref), "parameter", "tunable", 0.0),
        Variable("model.roll_damping.linear", "N.m.s/rad", "linear roll damping B1",
                 float(b1), "parameter", "tunable", 0.0),
        Variable("model.roll_damping.quadratic", "N.m.s2/rad2", "quadratic roll damping Bq",
                 float(bq), "parameter", "tunable", 0.0),
        Variable("model.roll.inertia", "kg.m2", "virtual roll inertia about G (I_xx + A44)",
                 float(inertia_r), "parameter", "tunable", 0.0),
        Variable("model.roll.wave_gm", "1", "GM variation in waves on (1) / off (0)", 1.0,
                 "parameter", "tunable", 0.0, 1.0),
        Variable("model.slamming.threshold", "m/s", "re-entry velocity threshold of a slam "
                 "(Ochi 0.093 sqrt(g L))", float(thr), "parameter", "tunable", 0.0),
        Variable("model.slamming.band", "m", "keel-immersion band of the slamming flag",
                 float(band), "parameter", "tunable", 0.0),
    ]
    if opt.energy_form:
        params.append(Variable("model.added_mass.energy_form", "1", "0: Chu's momentum form "
                               "d/dt(m'w); 1: energy-conserving (Lagrangian) form", 0.0,
                               "parameter", "tunable", 0.0, 1.0))
    prop_geom = propulsion_geometry(hull, tb) if opt.propulsion else None
    if prop_geom is not None:
        params += propulsion_parameters(prop_geom)

    # ---- symbols ---------------------------------------------------------------------
    x = ca.SX.sym("x", 7)
    u = ca.SX.sym("u", len(inputs))
    p = ca.SX.sym("p", len(params))
    ui = {v.name: u[k] for k, v in enumerate(inputs)}
    pi = {v.name: p[k] for k, v in enumerate(params)}
    zz, th, ph = x[0], x[1], x[2]
    zd, thd, phd = x[3], x[4], x[5]
    wph = x[6]
    speed = ui["ship.speed"]
    amp, om = ui["wave.amplitude"], ui["wave.omega"]
    if not regular_wave:
        amp = ca.SX(0.0)
    mu = ui["wave.heading"] * (math.pi / 180.0)
    k = om**2 / g
    kc = k * ca.cos(mu)
    omega_e = om - kc * speed
    w_rep = ca.if_else(om > 0, clamp(ca.fabs(omega_e), w_lo, w_hi),
                       clamp(pi["model.hydro.omega_ref"], w_lo, w_hi))
    if n_basis:   # the energy-weighted mean |w_e| of the sea's components and the wave (a
        # wave of amplitude 0 but omega > 0 keeps a tiny weight: |w_e| as without the sea)
        e_sea, e_om = ui["wave.station.energy"], ui["wave.station.energy_omega"]
        a2 = ca.if_else(om > 0, ca.fmax(amp**2, 1e-200), 0.0)
        w_mix = (e_om + a2 * ca.fabs(omega_e)) / ca.fmax(e_sea + a2, 1e-300)
        w_rep = ca.if_else(e_sea + a2 > 0, clamp(w_mix, w_lo, w_hi),
                           clamp(pi["model.hydro.omega_ref"], w_lo, w_hi))
    kb = [ui[f"wave.station.kappa.b{m}"] for m in range(n_basis)]

    def sea_at(i: int) -> dict:
        """Station i's sea inputs: slope, zeta_rate, slope_rate, and lists per basis."""
        if not n_basis:
            return {}
        base = i_sea + n_basis + 2 + i * (len(QUANTITIES) + len(BASIS_QUANTITIES) * n_basis)
        d = {q: u[base + j] for j, q in enumerate(QUANTITIES)}
        b0 = base + len(QUANTITIES)
        for j, q in enumerate(BASIS_QUANTITIES):
            d[q] = [u[b0 + len(BASIS_QUANTITIES) * m + j] for m in range(n_basis)]
        return d
    kap = f_kappa(w_rep)
    bet = f_beta(w_rep)
    c, s = ca.cos(th), ca.sin(th)

    def zeta_at(xe):
        return amp * ca.cos(kc * xe - wph)

    # one strip's physics as one Function, called per station (station.py)
    n_higher = int(tb.moments.shape[1]) - 2
    f_station = station_function(f_section, f_am_s, n_higher=n_higher, n_basis=n_basis,
                                 rho=rho, g=g, zs=zs, b_floor=b_floor, h_am=(ha_lo, ha_hi),
                                 energy_form=opt.energy_form, regular_wave=regular_wave)
    cst = station_constants(f_section, xs, tb.a_full, tb.deck - 2.0 * dh)
    glob = ca.vertcat(zz, zd, c, s, thd, wph, speed, amp, om, k, kc, ca.cos(mu), omega_e,
                      pi["model.radiation_damping"])
    n_sea = len(QUANTITIES) + len(BASIS_QUANTITIES) * n_basis
    kb_v = ca.vertcat(*kb) if n_basis else ca.SX(0, 1)
    cols = {n: [] for n in OUT_NAMES}
    for i in range(n_st):
        if n_basis:
            base = i_sea + n_basis + 2 + i * n_sea
            sea_v = u[base:base + n_sea]
        else:
            sea_v = ca.SX(0, 1)
        r = call_station(f_station, i, cst[i], glob, kap[i], bet[i], sea_v, kb_v)
        for n in OUT_NAMES:
            cols[n].append(r[n])
    # per-station terms, summed mirror-pairwise (_pair_sum)
    acc_terms = {"qz": cols["qz"], "qt": cols["qt"], "s0": cols["mp"],
                 "s1": [float(xs[i]) * cols["mp"][i] for i in range(n_st)],
                 "s2": [float(xs[i]) ** 2 * cols["mp"][i] for i in range(n_st)],
                 "t_fluid": cols["t_fluid"], "i_t": cols["i_t"], "vol": cols["A"],
                 "mom1": cols["S"]}
    acc_terms = {n: [float(wq[i]) * v[i] for i in range(n_st)] for n, v in acc_terms.items()}
    ends = {i: cols["mp"][i] * cols["w"][i] for i in (0, n_st - 1)}

    def grad(name: str) -> list:
        """d/d(Z, theta) of the weighted station sum of quantity `name` (station.py)."""
        return [_pair_sum([float(wq[i]) * cols[f"d{name}_d{q}"][i] for i in range(n_st)])
                for q in ("z", "th")]

    qz, qt, s0, s1, s2, t_fluid, i_t, vol, mom1 = (_pair_sum(acc_terms[n]) for n in (
        "qz", "qt", "s0", "s1", "s2", "t_fluid", "i_t", "vol", "mom1"))
    # convective end terms (integration by parts of U d/dx (m' w))
    x0, x1 = float(xs[0]), float(xs[-1])
    qz = qz + speed * c * (ends[n_st - 1] - ends[0])
    qt = qt - speed * (x1 * ends[n_st - 1] - x0 * ends[0])
    # energy-conserving form: + sum m' w sin(th) th' (heave) + grad_q T_fluid
    if opt.energy_form:
        eform = pi["model.added_mass.energy_form"]
        grad_t = grad("T")
        qz = qz + eform * (s * thd * sum(wq[i] * cols["mp"][i] * cols["w"][i]
                                         for i in range(n_st)) + grad_t[0])
        qt = qt + eform * grad_t[1]
    # weight and rigid-body centripetal term
    x_g = xg * c + zg * s
    qz = qz + m * g + m * (zg * c - xg * s) * thd**2
    qt = qt - m * g * x_g
    # thrust and profile drag (Chu's (22)-(25), propulsion.py; off by default)
    prop = propulsion_terms(prop_geom, cols["h"], th, speed, pi, rho) if prop_geom else {}
    if prop:
        qz = qz + prop["force_z"]
        qt = qt + prop["moment"]
    # roll: GZ + GM variation; its potential also acts on heave and pitch
    gm_t = i_t / vol + zg - mom1 / vol
    # reference: the same expression in calm water at rest (so dgm = 0 there exactly; it
    # differs from the exact-offsets gm0 by the spline error of b = Q'', < 0.5 %)
    u_def = np.array([v.start for v in inputs])
    u_def[[1, 2]] = 0.0
    p_def = np.array([v.start for v in params])
    gm_ref = float(ca.Function("nl_gm", [x, u, p], [gm_t])(np.zeros(7), u_def, p_def))
    dgm = pi["model.roll.wave_gm"] * (gm_t - gm_ref)
    phc = clamp(ph, -phi_max, phi_max)
    pot = 0.5 * (f_pi(phc) + f_pi(-phc))     # exactly even: GZ(0) = 0 to the last bit
    gz = ca.jacobian(pot, ph)
    # gradient of the GM potential m g dgm (1 - cos phi) from the stations' partials
    d_it, d_vol, d_mom = grad("I"), grad("A"), grad("S")
    grad_c = [m * g * (1 - ca.cos(ph)) * pi["model.roll.wave_gm"]
              * ((d_it[j] - d_mom[j]) / vol - (i_t - mom1) * d_vol[j] / vol**2)
              for j in range(2)]
    qz = qz - grad_c[0] + ui["force.external.z"]
    qt = qt - grad_c[1] + ui["force.external.m"]
    k_roll = -m * g * (gz + dgm * ca.sin(ph)) - pi["model.roll_damping.linear"] * phd \
        - pi["model.roll_damping.quadratic"] * ca.fabs(phd) * phd + ui["force.external.k"]
    mass = ca.vertcat(ca.horzcat(m + c**2 * s0, -m * x_g - c * s1),
                      ca.horzcat(-m * x_g - c * s1, i_o + s2))
    acc = ca.solve(mass, ca.vertcat(qz, qt))
    phdd = k_roll / pi["model.roll.inertia"]
    xdot = ca.vertcat(zd, thd, phd, acc[0], acc[1], phdd, omega_e)

    # ---- outputs ---------------------------------------------------------------------
    # hydrodynamic generalized load (everything but weight, externals, rigid-body inertia)
    a_hyd = ca.vertcat(ca.horzcat(c**2 * s0, -c * s1), ca.horzcat(-c * s1, s2)) @ acc
    load_z = qz - m * g - m * (zg * c - xg * s) * thd**2 - ui["force.external.z"] - a_hyd[0]
    load_m = qt + m * g * x_g - ui["force.external.m"] - a_hyd[1]
    load_k = k_roll - ui["force.external.k"]
    f_b_tot = sum(wq[i] * cols["fB"][i] for i in range(n_st))
    f_fk_tot = sum(wq[i] * cols["fFK"][i] for i in range(n_st))
    outputs, ys = [], []

    def out(name, unit, desc, expr):
        outputs.append(Variable(name, unit, desc, 0.0, "output"))
        ys.append(expr)

    for d, un, val in zip(dofs, mu_, (zz, th, ph), strict=True):
        out(f"motion.{d}", un, f"{d}", val)
    for d, un, val in zip(dofs, mu_, (zd, thd, phd), strict=True):
        out(f"velocity.{d}", un + "/s", f"{d} velocity", val)
    for d, un, val in zip(dofs, mu_, (acc[0], acc[1], phdd), strict=True):
        out(f"acceleration.{d}", un + "/s2", f"{d} acceleration", val)
    out("load.force.z", "N", "hydrodynamic vertical force (+ down)", load_z)
    out("load.moment.k", "N.m", "hydrodynamic roll moment (restoring + damping)", load_k)
    out("load.moment.m", "N.m", "hydrodynamic pitch moment (+ bow up)", load_m)
    out("load.buoyancy.z", "N", "buoyancy to the local surface (+ down)", f_b_tot)
    out("load.froude_krylov.z", "N", "Froude-Krylov dynamic force (+ down)", f_fk_tot)
    def sea_near(x_nom: float, xe_):
        """The sea's elevation at earth x = xe_ (+ travel) near body x_nom, from the station
        nearest x_nom by its slope (0 without sea inputs)."""
        if not n_basis:
            return 0.0
        j = int(np.argmin(np.abs(xs - x_nom)))
        sj = sea_at(j)
        return sum(sj["zeta"][1:], sj["zeta"][0]) + sj["slope"] * (xe_ - float(xs[j]))

    out("wave.elevation.origin", "m", "wave elevation at the origin (+ up; the sea's part "
        "from the nearest station by its slope)", zeta_at(0.0) + sea_near(0.0, 0.0))
    out("roll.gm", "m", "instantaneous metacentric height GM(t)", gm_t)
    out("roll.gz", "m", "righting lever GZ(phi) + (GM - GM0) sin(phi)",
        gz + dgm * ca.sin(ph))
    out("hull.wetted_volume", "m3", "instantaneous wetted volume", vol)
    for name, unit, desc, key in (PROPULSION_OUTPUTS if prop else ()):
        out(name, unit, desc, prop[key])
    # forefoot / bow
    hf = cols["h"][i_ff]
    keel = hf + float(tb.draft[i_ff])
    hfd = cols["hd"][i_ff]
    wdot_ff = acc[0] * c - zd * thd * s - float(xs[i_ff]) * acc[1] + speed * c * thd \
        - cols["wdot"][i_ff]
    pressure = rho * (wdot_ff * cols["b"][i_ff] / 2
                      + 0.5 * cols["db_dh"][i_ff] * hfd * cols["w"][i_ff])
    pressure = ca.if_else(keel > 0, pressure, 0.0)
    hb = (zz + (zeta_at(x_bow * c) + sea_near(x_bow, x_bow * c)) - x_bow * s) / c
    out("slam.keel_immersion", "m", f"forefoot (x = {xs[i_ff]:.4g} m) keel depth below the "
        "local surface (< 0: emerged)", keel)
    out("slam.relative_velocity", "m/s", "forefoot immersion rate (+ entering)", hfd)
    out("slam.pressure", "Pa", "flat-plate keel pressure at the forefoot (Chu 38, y = 0)",
        pressure)
    out("bow.relative_motion", "m", f"local surface rise at the bow (x = {x_bow:.4g} m) "
        "relative to the design waterline", hb)
    out("event.bow_emergence", "1", "1 while the forefoot keel is out of the water",
        ca.if_else(keel < 0, 1.0, 0.0))
    out("event.slamming", "1", "1 while the forefoot keel re-enters faster than the threshold",
        ca.if_else(ca.logic_and(ca.logic_and(keel >= 0, keel < pi["model.slamming.band"]),
                                hfd > pi["model.slamming.threshold"]), 1.0, 0.0))
    out("event.green_water", "1", "1 while the relative bow motion exceeds the freeboard",
        ca.if_else(hb > fb_bow, 1.0, 0.0))
    # convective part U d/dx (m' w) of the apparent-mass load per unit length, by second-order
    # finite differences over the stations (one-sided at the ends)
    mw = [cols["mp"][i] * cols["w"][i] for i in range(n_st)]
    for i in range(n_st):
        if i == 0:
            lo, hi = 0, 1
        elif i == n_st - 1:
            lo, hi = n_st - 2, n_st - 1
        else:
            lo, hi = i - 1, i + 1
        d_mw = (mw[hi] - mw[lo]) / float(xs[hi] - xs[lo])
        out(f"section.s{i:02d}.load", "N/m", f"hydrodynamic load per unit length along body z "
            f"at x = {xs[i]:.4g} m (+ down)", cols["fB"][i] * c + cols["fFK"][i] * c
            + cols["fm"][i] - cols["mp"][i] * (acc[0] * c - float(xs[i]) * acc[1])
            + speed * c * d_mw)
    y = ca.vertcat(*ys)

    ode = ca.Function("ode", [x, u, p], [xdot], ["x", "u", "p"], ["xdot"])
    outf = ca.Function("out", [x, u, p], [y], ["x", "u", "p"], ["y"])

    def jac(name, expr, wrt, wrt_name):
        return ca.Function(name, [x, u, p], [ca.densify(ca.jacobian(expr, wrt))],
                           ["x", "u", "p"], [f"d_{wrt_name}"])

    strips = ca.Function("strips", [x, u, p], [ca.horzcat(*[ca.vertcat(*cols[n]) for n in (
        "h", "A", "S", "b", "fB", "fFK", "fm", "mp")])], ["x", "u", "p"], ["strips"])
    kin = 0.5 * ca.vertcat(zd, thd).T @ (
        ca.vertcat(ca.horzcat(m, -m * x_g), ca.horzcat(-m * x_g, i_o)) + ca.vertcat(
            ca.horzcat(c**2 * s0, -c * s1), ca.horzcat(-c * s1, s2))) @ ca.vertcat(zd, thd)
    u_h = rho * g * sum(wq[i] * ((zz - float(xs[i]) * s) * cols["A"][i] + c * cols["S"][i])
                        for i in range(n_st))
    v_g = -m * g * (zz - xg * s + zg * c)
    e_roll = 0.5 * pi["model.roll.inertia"] * phd**2 + m * g * (pot + dgm * (1 - ca.cos(ph)))
    energy = ca.Function("energy", [x, u, p], [kin + u_h + v_g + e_roll], ["x", "u", "p"],
                         ["E"])
    no_rad = RadiationStateSpace(a=np.zeros((0, 0)), b=np.zeros((0, 6)), c=np.zeros((6, 0)),
                                 fits=(), a_inf=np.zeros((6, 6)))
    no_exc = ExcitationTable(omega=np.array([1.0]), heading_deg=np.array([0.0]),
                             speed=np.array([0.0]), rao=np.zeros((1, 1, 1, 6), dtype=complex))
    info = {
        "model": "nonlinear heave-pitch-roll (Chu 1963 strip method, GZ roll)",
        # not stiff (no radiation states; |eigenvalues| of the Jacobian <= 3.6 1/s even with
        # the keel 15 m out of the water) and costly to evaluate: LAM3, the linearly
        # implicit Adams-Moulton 3, ONE evaluation a step (fmu_src/sk_integrator.h,
        # timedomain.py; ROS2 when it has no history), its W (the exact Jacobian, ~8 out_ode
        # evaluations) kept 1600 steps (80 s at 0.05 s; 400 until 2026-12-15, the Jacobian
        # was then 2.6 % of the 40-strip benchmark's time): bench/nonlinear_integrators.py
        # measured errors 6 x below ROS2's (order 3 for any W), ~1e-4 of the motion at
        # 0.05 s, the same within 10 % for W ages 20 to 1600 steps (h lambda <= 0.18 here:
        # W only widens a stability region the model does not need)
        "integrator": "lam3",
        "w_max_age": 1600,
        "database": hull.name,
        "source": getattr(hull, "source", ""),
        "points": {},
        "stations": xs.tolist(),
        "mass_distribution": (m * area_calm / vol0).tolist(),   # kg/m, like the displacement
        "forefoot_station": i_ff, "forefoot_x": float(xs[i_ff]),
        "bow_x": x_bow, "bow_freeboard": fb_bow,
        "gm0": gm0, "gm_reference": gm_ref, "roll_natural_frequency": w_phi,
        "roll_damping_source": roll_src,
        "heave_natural_frequency": float(omega_ref) if opt.omega_ref is None else None,
        "tables": {"immersion_step": float(tb.h[1] - tb.h[0]),
                   "added_mass_step": float(tb.h_am[1] - tb.h_am[0]),
                   "interpolation": "not-a-knot cubic splines as piecewise polynomials "
                                    "(lookup.cubic_spline)", "moment_series": N_MOMENTS},
        "wave": "one regular deep-water wave (wave.amplitude/.omega/.heading inputs, exact "
                "in CasADi)" + (f" plus an irregular sea through the internal station inputs "
                                f"wave.station.* ({n_basis} basis wave numbers, "
                                "station_waves.py)" if n_basis else ""),
        "station_waves": ({"n_basis": n_basis, "x": xs.tolist(), "first_input": sea_names[0],
                           "n_inputs": len(sea_names)} if n_basis else None),
        "added_mass": "a33_inf(x, h) (Lewis/close-fit) scaled to a33(x, |w_e|)",
        "radiation_damping": "ordinary strip b33(x, |w_e|) on the relative velocity "
                             "(default on; Chu neglects it)",
        "propulsion": ("not in the equations" if prop_geom is None else {
            "model": "Chu (22)-(25): thrust along body x, horizontal drag on the wetted "
                     "centreplane, moments about G (off by default)",
            "centreplane_area": prop_geom.area0, "wetted_surface": prop_geom.wetted_surface,
            "drag_coefficient": prop_geom.drag_coefficient,
            "thrust_lever": prop_geom.thrust_lever}),
        "g": g, "depth": math.inf,
    }
    values = dict(
        states=tuple(states), inputs=tuple(inputs), parameters=tuple(params),
        outputs=tuple(outputs), ode=ode,
        ode_jac_x=jac("ode_jac_x", xdot, x, "x"), ode_jac_u=jac("ode_jac_u", xdot, u, "u"),
        out=outf, out_jac_x=jac("out_jac_x", y, x, "x"), out_jac_u=jac("out_jac_u", y, u, "u"),
        excitation=no_exc, radiation=no_rad, info=info)
    # fields the linear model may add (e.g. its speed state space) are absent here: None
    for f in dataclasses.fields(SymbolicModel):
        values.setdefault(f.name, None)
    sm = SymbolicModel(**values)
    return NonlinearModel(model=sm, tables=tb, strips=strips, energy=energy, info=info,
                          station=f_station, station_constants=cst)


def build_nonlinear_model(hull, options: NonlinearOptions | None = None) -> SymbolicModel:
    """The SymbolicModel of `build_nonlinear` (for the FMU builder and the simulator)."""
    return build_nonlinear(hull, options).model
