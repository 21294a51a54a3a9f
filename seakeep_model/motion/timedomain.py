"""The Python time-domain simulator of the symbolic model (the same model the FMU runs).

Integration: by default the model's own integrator, `model_integrator(model)` =
model.info["integrator"] ("sdirk2" when absent), the scheme its FMU steps with; "sdirk2",
"ros2", "lam3" and "radau" can be chosen by `simulate(method=...)`.

"sdirk2": the two-stage singly diagonally implicit Runge-Kutta method of
Alexander (1977) with gamma = 1 - 1/sqrt(2):

    c = (gamma, 1),  A = [[gamma, 0], [1 - gamma, gamma]],  b = (1 - gamma, gamma)

order 2, L-stable and stiffly accurate (x_{n+1} is the last stage), so the fast radiation
poles and a large co-simulation step are damped instead of ringing; both stages share the
matrix I - h gamma J, J = ode_jac_x (simplified Newton; the model is linear apart from the
roll quadratic damping and the actuator clips, so one or two iterations converge). The LU
factorisation is kept from step to step while the speed is unchanged and Newton converges
within three iterations, and refreshed otherwise. This is the scheme the FMU's C runtime
uses.

"ros2": the linearly implicit W-method ROS2 of Verwer, Spee, Blom & Hundsdorfer (1999, SIAM
J. Sci. Comput. 20) with gamma = 1 - 1/sqrt(2) (`ROS2_GAMMA`; they take the other L-stable root
1 + 1/sqrt(2), whose error on an oscillation is 34 times larger), for models with an expensive
right-hand side (the nonlinear heave-pitch-roll model): two evaluations of f per step, no
iteration,

    (I - gamma h W) k1 = f(t_n, x_n)
    (I - gamma h W) k2 = f(t_n + h, x_n + h k1) - 2 k1
    x_{n+1} = x_n + 1.5 h k1 + 0.5 h k2,

order 2 for any W, L-stable for the exact Jacobian. W = ode_jac_x at the start of a step,
kept for `model_w_max_age(model)` steps (model.info["w_max_age"], default `ROS2_W_MAX_AGE` =
20) and re-evaluated then and when the speed changes: the
policy and the arithmetic of the FMU's fmu_src/sk_integrator.c (sk_ros2_step), so the two
agree to rounding.

"lam3": the Adams-Moulton method of order 3 made linearly implicit with ROS2's W
(`lam3_steps`; derivation in fmu_src/sk_integrator.h), for models that are expensive and not
stiff: ONE evaluation of f per step, at the accepted point,

    (I - 5/12 h W) d = h (23 f_n - 16 f_{n-1} + 5 f_{n-2}) / 12 - 2 D_{n-1} + D_{n-2},
    D_n = 2 D_{n-1} - D_{n-2} + d,   x_{n+1} = x_n + D_n      (D_k = x_{k+1} - x_k),

order 3 for any W (Adams-Bashforth 3 for W = 0, AM3 itself for a linear model with the exact
W). A step without a history of two steps (the first two, after a change of the model's
external inputs or of ship.speed) is one ROS2 step, as in the FMU.

"radau" runs scipy.integrate.solve_ivp(method="Radau") with the CasADi Jacobian, as a
tight-tolerance reference.

Inputs at each stage time: ship.speed from a constant or a piecewise-linear schedule; the
travelled distance x_s = int U dt (exact for piecewise-linear U) for the wave phase; the
excitation and local wave elevations from `seakeep_model.motion.excitation` (what the FMU
runtime computes), the excitation (not the elevations: the sea is there, only its force is
ramped) multiplied by the FMU's start-up ramp `excitation_ramp` over `ramp_time` seconds;
for the nonlinear model, the sea at its stations (`wave.station.*`, from
`seakeep_model.motion.nonlinear.station_waves`, what fmu_src/sk_station_waves.c computes),
ramped the same way;
fin/rudder/external inputs from constants or callables of t.

`harmonic_response` gives the frequency-domain steady state of the same database,
(-we^2 (M + A(we, U)) + i we (B(we, U) + B_visc) + C) x = X, for comparisons.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import numpy as np
import scipy.integrate
import scipy.linalg
import xarray as xr

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.excitation import component_arrays, excitation_force, wave_elevation

GAMMA = 1.0 - 1.0 / np.sqrt(2.0)
# ROS2's gamma: 1 - 1/sqrt(2), the smaller of the two roots of gamma^2 - 2 gamma + 1/2 = 0 that
# make it L-stable; its stability function is SDIRK2's, with a 34 times smaller error on an
# oscillation than Verwer et al.'s 1 + 1/sqrt(2) (chosen there for positivity), which loses 1-7 %
# of the heave and parametric-roll growth at 0.05 s steps (fmu_src/sk_integrator.c)
ROS2_GAMMA = 1.0 - 1.0 / np.sqrt(2.0)
ROS2_GAMMA_VERWER = 1.0 + 1.0 / np.sqrt(2.0)
# ROS2's W is re-evaluated after this many steps unless model.info["w_max_age"] says otherwise
# (fmu_src/sk_integrator.c, w_max_age: 1 s at 0.05 s steps, a fraction of a wave period)
ROS2_W_MAX_AGE = 20
INTEGRATORS = ("sdirk2", "ros2", "lam3")


def model_integrator(model) -> str:
    """The model's own fixed-step integrator, model.info["integrator"]: "sdirk2" (default),
    "ros2" or "lam3" (the scheme its FMU steps with, fmu_src/sk_model.h)."""
    name = (model.info or {}).get("integrator", "sdirk2")
    if name not in INTEGRATORS:
        raise SeakeepError(f"model.info['integrator'] = {name!r}: unknown integrator "
                           f"(expected one of {', '.join(INTEGRATORS)})")
    return name


def model_w_max_age(model) -> int:
    """The steps ROS2 keeps its W for this model: model.info["w_max_age"] (an integer >= 1),
    default `ROS2_W_MAX_AGE`; the FMU's sk_model.w_max_age (build_fmu/codegen.py)."""
    value = (model.info or {}).get("w_max_age", ROS2_W_MAX_AGE)
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise SeakeepError(f"model.info['w_max_age'] = {value!r}: expected an integer >= 1 "
                           "(steps the ROS2 integrator keeps its Jacobian W)")
    return int(value)


def regular_wave(amplitude: float, omega: float, heading_deg: float, phase: float = 0.0,
                 g: float = 9.81):
    """One deep-water regular wave as a component tuple (amplitude, omega, heading, phase, k)."""
    return (np.array([amplitude]), np.array([omega]), np.array([heading_deg]),
            np.array([phase]), np.array([omega**2 / g]))


class SpeedSchedule:
    """Ship speed U(t): a constant or piecewise linear through (times, speeds), held outside."""

    def __init__(self, speed: float | tuple[np.ndarray, np.ndarray]):
        if np.isscalar(speed):
            self.t = np.array([0.0, 1.0])
            self.u = np.array([float(speed), float(speed)])
        else:
            self.t = np.asarray(speed[0], dtype=float)
            self.u = np.asarray(speed[1], dtype=float)
            if self.t.shape != self.u.shape or len(self.t) < 1 or np.any(np.diff(self.t) <= 0):
                raise SeakeepError("speed schedule: times must increase and match the speeds")
            if len(self.t) == 1:
                self.t = np.array([self.t[0], self.t[0] + 1.0])
                self.u = np.repeat(self.u, 2)
        seg = 0.5 * (self.u[1:] + self.u[:-1]) * np.diff(self.t)
        self.x = np.concatenate([[0.0], np.cumsum(seg)])  # distance at the knots from t[0]

    def speed(self, t: np.ndarray) -> np.ndarray:
        return np.interp(t, self.t, self.u)

    def distance(self, t: np.ndarray) -> np.ndarray:
        """int_0^t U dt (m), exact for the piecewise-linear schedule."""
        t = np.asarray(t, dtype=float)
        return self._cum(t) - self._cum(np.zeros(1))[0]

    def _cum(self, t: np.ndarray) -> np.ndarray:
        out = np.empty_like(t, dtype=float)
        before = t <= self.t[0]
        after = t >= self.t[-1]
        mid = ~(before | after)
        out[before] = self.u[0] * (t[before] - self.t[0])
        out[after] = self.x[-1] + self.u[-1] * (t[after] - self.t[-1])
        i = np.clip(np.searchsorted(self.t, t[mid], side="right") - 1, 0, len(self.t) - 2)
        dt = t[mid] - self.t[i]
        slope = (self.u[i + 1] - self.u[i]) / (self.t[i + 1] - self.t[i])
        out[mid] = self.x[i] + self.u[i] * dt + 0.5 * slope * dt**2
        return out


def excitation_ramp(t: np.ndarray, ramp_time: float) -> np.ndarray:
    """Start-up ramp of the wave excitation (the FMU's, fmu_src/sk_instance.c): r(t) =
    0.5 (1 - cos(pi t / T)) for 0 <= t < T, 1 after and for T = 0, 0 before; t and T in s.
    Written as 0.5 + 0.5 sin(pi (t / T - 1/2)) so that r(T/2) = 1/2 exactly."""
    t = np.asarray(t, dtype=float)
    if not (np.isfinite(ramp_time) and ramp_time >= 0):
        raise SeakeepError(f"simulate: ramp_time {ramp_time} s must be finite and >= 0")
    if ramp_time == 0:
        return np.ones_like(t)
    r = 0.5 + 0.5 * np.sin(np.pi * (t / ramp_time - 0.5))
    return np.where(t >= ramp_time, 1.0, np.where(t <= 0.0, 0.0, r))


class InputBuilder:
    """Builds the model's input vectors u(t) (vectorised over times)."""

    def __init__(self, model, waves=None, speed=0.0, inputs: Mapping | None = None,
                 points: Mapping[str, tuple[float, float, float]] | None = None,
                 ramp_time: float = 0.0):
        self.model = model
        self.names = [v.name for v in model.inputs]
        self.waves = None if waves is None else component_arrays(waves)
        self.schedule = SpeedSchedule(speed)
        self.ramp_time = float(ramp_time)
        self.user = dict(inputs or {})
        for key in self.user:
            if key not in self.names or key == "ship.speed" or key.startswith(
                    ("excitation.", "wave.elevation.", "wave.station.")):
                raise SeakeepError(f"simulate: '{key}' is not a settable model input")
        pts = dict(points if points is not None else model.info.get("points", {}))
        self.points = {n[len("wave.elevation."):]: pts[n[len("wave.elevation."):]]
                       for n in self.names if n.startswith("wave.elevation.")}
        # the nonlinear model's sea at its stations (seakeep_model.motion.nonlinear.station_waves)
        info = model.info or {}
        spec = info.get("station_waves") or (info.get("nonlinear") or {}).get("station_waves")
        self.stations = None
        if spec and waves is not None:
            from seakeep_model.motion.nonlinear.station_waves import StationSea

            self.stations = StationSea.of(waves, spec["x"], spec["n_basis"])
            self.i_station = self.names.index(spec["first_input"])
            self.n_station = int(spec["n_inputs"])

    def __call__(self, t) -> np.ndarray:
        """(T, nu) inputs at times t."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        u = np.tile(self.model.defaults("inputs"), (len(t), 1))
        speed = self.schedule.speed(t)
        u[:, self.names.index("ship.speed")] = speed
        for key, val in self.user.items():
            col = self.names.index(key)
            u[:, col] = np.vectorize(val)(t) if callable(val) else float(val)
        if self.waves is not None:
            ramp = excitation_ramp(t, self.ramp_time)
            dist = self.schedule.distance(t)
            has_exc = "excitation.force.x" in self.names
            i0 = self.names.index("excitation.force.x") if has_exc else 0
            # RAOs are interpolated at each time's speed: group equal speeds (usually one)
            for s in np.unique(speed) if has_exc else ():
                sel = speed == s
                f = excitation_force(self.model.excitation, self.waves, t[sel], float(s),
                                     distance=dist[sel])
                u[sel, i0:i0 + 6] = f * ramp[sel, None]
            for name, (xp, yp, _zp) in self.points.items():
                col = self.names.index(f"wave.elevation.{name}")
                u[:, col] = wave_elevation(self.waves, t, xp, yp, distance=dist)
            if self.stations is not None:   # ramped like the excitation (station_waves.py)
                u[:, self.i_station:self.i_station + self.n_station] = self.stations.values(
                    t, dist, speed, ramp)
        return u


def _param_vector(model, params: Mapping[str, float] | None) -> np.ndarray:
    p = model.defaults("parameters")
    for key, val in (params or {}).items():
        p[model.index("parameters", key)] = float(val)
    return p


def simulate(
    model,
    t_end: float,
    dt: float,
    *,
    waves=None,
    speed: float | tuple[np.ndarray, np.ndarray] = 0.0,
    inputs: Mapping[str, float | Callable[[float], float]] | None = None,
    params: Mapping[str, float] | None = None,
    x0: np.ndarray | Mapping[str, float] | None = None,
    ramp_time: float = 0.0,
    method: str | None = None,
    rtol: float = 1e-8,
    newton_tol: float = 1e-10,
) -> xr.Dataset:
    """Simulate the SymbolicModel from t = 0 to t_end with output every dt (s).

    waves: wave components (WaveComponents or tuple, see `regular_wave`) or None (calm water).
    speed: constant m/s or a piecewise-linear schedule (times, speeds).
    inputs: fin.angle, rudder.angle, force.external.* as constants or callables of t.
    params: parameter overrides by name. x0: initial state vector or {state name: value}.
    ramp_time: start-up ramp T of the excitation, s (`excitation_ramp`; 0 = none; the FMU's
    sea.ramp_time defaults to 20 s, pass the same value to compare).
    method: "sdirk2", "ros2" or "lam3" (fixed step dt, the FMU's schemes), "radau" (adaptive
    reference) or None: the model's own, `model_integrator(model)`.
    Returns an xarray.Dataset over "time" with every output (units in attrs) and "state".
    """
    if not (np.isfinite(t_end) and t_end > 0 and np.isfinite(dt) and dt > 0):
        raise SeakeepError("simulate: t_end and dt must be finite and > 0")
    build = InputBuilder(model, waves, speed, inputs, ramp_time=ramp_time)
    p = _param_vector(model, params)
    x = np.zeros(model.nx)
    if isinstance(x0, Mapping):
        for key, val in x0.items():
            x[model.index("states", key)] = float(val)
    elif x0 is not None:
        x = np.array(x0, dtype=float)
        if x.shape != (model.nx,):
            raise SeakeepError(f"simulate: x0 must have {model.nx} entries")
    n = int(round(t_end / dt))
    times = np.arange(n + 1) * dt
    if method is None:
        method = model_integrator(model)
    if method == "sdirk2":
        states = _sdirk2(model, build, p, x, times, newton_tol)
    elif method == "ros2":
        states = _ros2(model, InputChunks(build, times), build.schedule.speed(times), p, x,
                       times)
    elif method == "lam3":
        states = _lam3(model, InputChunks(build, times), build.schedule.speed(times), p, x,
                        times)
    elif method == "radau":
        states = _radau(model, build, p, x, times, rtol)
    else:
        raise SeakeepError(f"simulate: unknown method '{method}' (sdirk2, ros2, lam3 or "
                           "radau)")
    y = np.empty((model.ny, len(times)))
    for lo in range(0, len(times), INPUT_CHUNK):   # the inputs a chunk at a time
        hi = min(lo + INPUT_CHUNK, len(times))
        y[:, lo:hi] = np.asarray(model.out.map(hi - lo)(
            states[lo:hi].T, build(times[lo:hi]).T, np.tile(p, (hi - lo, 1)).T))
    data = {v.name: ("time", y[k], {"units": v.unit, "description": v.description})
            for k, v in enumerate(model.outputs)}
    data["state"] = (("time", "state_index"), states)
    data["ship.speed"] = ("time", build.schedule.speed(times), {"units": "m/s"})
    return xr.Dataset(data, coords={"time": times}, attrs={"method": method, "dt": dt})


def _sdirk2(model, build, p, x, times, newton_tol) -> np.ndarray:
    h = times[1] - times[0]
    t_stage = np.concatenate([times[:-1, None] + GAMMA * h, times[1:, None]], axis=1)
    u_flat = InputChunks(build, t_stage.ravel())   # stage inputs, a chunk at a time

    def u_at(step: int, stage: int) -> np.ndarray:
        return u_flat[2 * step + stage]

    f = model.ode
    jac = model.ode_jac_x
    out = np.empty((len(times), model.nx))
    out[0] = x
    eye = np.eye(model.nx)
    lu = None
    lu_speed = None
    for step in range(len(times) - 1):
        speed = u_at(step, 0)[0]
        if lu is None or speed != lu_speed:
            lu = scipy.linalg.lu_factor(eye - h * GAMMA * np.asarray(jac(x, u_at(step, 0), p)))
            lu_speed = speed
        ks = []
        slow = False
        for stage in range(2):
            known = x if stage == 0 else x + h * (1.0 - GAMMA) * ks[0]
            z = known + h * GAMMA * ks[0] if stage else known.copy()  # X = known + h gamma k
            iterations = 0
            for _ in range(20):
                iterations += 1
                k = np.asarray(f(z, u_at(step, stage), p)).ravel()
                dz = scipy.linalg.lu_solve(lu, -(z - known - h * GAMMA * k))
                z = z + dz
                if np.linalg.norm(dz) <= newton_tol * (1.0 + np.linalg.norm(z)):
                    break
            else:
                raise SeakeepError(f"simulate: Newton did not converge at t = {times[step]:g} s")
            slow = slow or iterations > 3
            ks.append((z - known) / (h * GAMMA))
        if slow:
            lu = None  # the frozen Jacobian is too far off: refresh it next step
        x = z
        out[step + 1] = x
    return out


def ros2_steps(f, jac, x, times, w_max_age: int = ROS2_W_MAX_AGE,
               refresh: Callable[[int], bool] | None = None,
               gamma: float = ROS2_GAMMA) -> np.ndarray:
    """ROS2 over the grid `times` (constant step) from x: f(step, t, x) -> dx/dt with the
    inputs of times[step] (stage 1) or times[step + 1] (stage 2), jac(step, x) -> W at the
    start of `step`. W is re-evaluated at the first step, after `w_max_age` steps and where
    refresh(step) is true. gamma: 1 - 1/sqrt(2) (the FMU's, SDIRK2's stability function) or
    1 + 1/sqrt(2) (Verwer et al.'s; L-stable too). Returns the (len(times), nx) states. The
    FMU's arithmetic (sk_ros2_step), to the rounding of the LU."""
    h = times[1] - times[0]
    out = np.empty((len(times), len(x)))
    out[0] = x
    eye = np.eye(len(x))
    lu = None
    age = 0
    for step in range(len(times) - 1):
        if lu is None or age >= w_max_age or (refresh is not None and refresh(step)):
            lu = scipy.linalg.lu_factor(eye - (gamma * h) * np.asarray(jac(step, x)))
            age = 0
        k1 = scipy.linalg.lu_solve(lu, np.asarray(f(step, times[step], x)).ravel())
        f2 = np.asarray(f(step + 1, times[step + 1], x + h * k1)).ravel()
        k2 = scipy.linalg.lu_solve(lu, f2 - 2.0 * k1)
        x = x + 1.5 * h * k1 + 0.5 * h * k2
        if not np.all(np.isfinite(x)):
            raise SeakeepError(f"simulate: ROS2 gave NaN or Inf at t = {times[step]:g} s")
        age += 1
        out[step + 1] = x
    return out


def lam3_steps(f, jac, x, times, w_max_age: int = ROS2_W_MAX_AGE,
               refresh: Callable[[int], bool] | None = None,
               restart: Callable[[int], bool] | None = None) -> np.ndarray:
    """LAM3 over the grid `times` (constant step) from x (module docstring): f(step, t, x) and
    jac(step, x) as `ros2_steps`; W re-evaluated at the first step, after `w_max_age` steps and
    where refresh(step) is true (which also restarts the history); a step without a history
    of two steps (the first two, and after restart(step) is true: the inputs changed) is one
    ROS2 step. Returns the (len(times), nx) states. The FMU's arithmetic (sk_lam3_step), to
    the rounding of the LUs."""
    h = times[1] - times[0]
    out = np.empty((len(times), len(x)))
    out[0] = x
    eye = np.eye(len(x))
    w = lu_ros2 = lu_am3 = None
    age = 0
    hist: list[tuple[np.ndarray, np.ndarray]] = []    # (f_k, D_k), newest first, at most 2
    for step in range(len(times) - 1):
        moved = restart is not None and restart(step)
        refreshed = refresh is not None and refresh(step)
        if w is None or age >= w_max_age or refreshed:
            w = np.asarray(jac(step, x))
            lu_ros2 = lu_am3 = None
            age = 0
        if moved or refreshed:
            hist = []
        fn = np.asarray(f(step, times[step], x)).ravel()
        if len(hist) < 2:          # one ROS2 step
            if lu_ros2 is None:
                lu_ros2 = scipy.linalg.lu_factor(eye - (ROS2_GAMMA * h) * w)
            k1 = scipy.linalg.lu_solve(lu_ros2, fn)
            f2 = np.asarray(f(step + 1, times[step + 1], x + h * k1)).ravel()
            k2 = scipy.linalg.lu_solve(lu_ros2, f2 - 2.0 * k1)
            x_new = x + 1.5 * h * k1 + 0.5 * h * k2
            d_new = x_new - x
        else:
            if lu_am3 is None:
                lu_am3 = scipy.linalg.lu_factor(eye - ((5.0 / 12.0) * h) * w)
            (f1, d1), (f2, d2) = hist
            d = scipy.linalg.lu_solve(lu_am3, h * (23.0 * fn - 16.0 * f1 + 5.0 * f2) / 12.0
                                      - 2.0 * d1 + d2)
            d_new = d + 2.0 * d1 - d2
            x_new = x + d_new
        if not np.all(np.isfinite(x_new)):
            raise SeakeepError(f"simulate: LAM3 gave NaN or Inf at t = {times[step]:g} s")
        hist = [(fn, d_new)] + hist[:1]
        x = x_new
        age += 1
        out[step + 1] = x
    return out


# Time points whose inputs are held at once (InputChunks, the outputs): the whole run's
# inputs of the 40-strip nonlinear model with a sea (1 134 inputs) are 2 GB for 3 h at
# 0.05 s; 4096 points are 37 MB.
INPUT_CHUNK = 4096


class InputChunks:
    """u(times[k]) by index, built INPUT_CHUNK grid points at a time (only the current chunk
    is held; the same values as building them all, time by time)."""

    def __init__(self, build: InputBuilder, times: np.ndarray, chunk: int | None = None):
        self.build, self.times = build, times
        self.chunk = int(INPUT_CHUNK if chunk is None else chunk)
        self.lo, self.block = -1, None

    def __getitem__(self, k: int) -> np.ndarray:
        lo = (int(k) // self.chunk) * self.chunk
        if lo != self.lo:
            self.block = self.build(self.times[lo:lo + self.chunk])
            self.lo = lo
        return self.block[int(k) - lo]


def _ros2(model, u, speed, p, x, times) -> np.ndarray:
    """ROS2 with the inputs u[k] at the grid times (both stage times are grid times; u
    indexable, e.g. InputChunks) and the speeds `speed` (len(times)); W kept for the model's
    `model_w_max_age` steps and refreshed also when ship.speed changes, as the FMU does."""
    return ros2_steps(lambda k, _t, xx: model.ode(xx, u[k], p),
                      lambda k, xx: model.ode_jac_x(xx, u[k], p), x, times,
                      w_max_age=model_w_max_age(model),
                      refresh=lambda k: k > 0 and speed[k] != speed[k - 1])


def _lam3(model, u, speed, p, x, times) -> np.ndarray:
    """LAM3 with the inputs u[k] at the grid times (as `_ros2`): W kept for the model's
    `model_w_max_age` steps, refreshed (and the history restarted) when ship.speed changes,
    the history restarted where any external input (causality "input", not the runtime's
    internal ones) changes between grid times, as the FMU does when one is set to a new
    value."""
    external = np.array([v.causality == "input" for v in model.inputs], dtype=bool)
    last = {"k": 0, "u": u[0][external]}

    def changed(k: int) -> bool:      # called once per step, k increasing
        now = u[k][external]
        moved = k > last["k"] and bool(np.any(now != last["u"]))
        last["k"], last["u"] = k, now
        return moved

    return lam3_steps(lambda k, _t, xx: model.ode(xx, u[k], p),
                      lambda k, xx: model.ode_jac_x(xx, u[k], p), x, times,
                      w_max_age=model_w_max_age(model),
                      refresh=lambda k: k > 0 and speed[k] != speed[k - 1],
                      restart=changed)


def _radau(model, build, p, x, times, rtol) -> np.ndarray:
    def rhs(t, xx):
        return np.asarray(model.ode(xx, build(t)[0], p)).ravel()

    def jac(t, xx):
        return np.asarray(model.ode_jac_x(xx, build(t)[0], p))

    sol = scipy.integrate.solve_ivp(rhs, (times[0], times[-1]), x, method="Radau",
                                    t_eval=times, jac=jac, rtol=rtol, atol=1e-10,
                                    max_step=(times[1] - times[0]) * 5)
    if not sol.success:
        raise SeakeepError(f"simulate: Radau failed: {sol.message}")
    return sol.y.T


def harmonic_response(db, omega_e: float, force: np.ndarray, speed: float = 0.0,
                      extra_damping: np.ndarray | None = None,
                      extra_stiffness: np.ndarray | None = None) -> np.ndarray:
    """Steady complex amplitudes x (6,) of (-we^2 (M + A) + i we (B + B_visc + B_x) + C + C_x) x
    = force, A and B linearly interpolated in the database's encounter frequencies at speed U."""
    w = float(omega_e)
    a = _interp_matrix(db.omega_e, db.added_mass_at(speed), w)
    b = _interp_matrix(db.omega_e, db.damping_at(speed), w) + db.viscous_damping
    c = np.array(db.restoring, dtype=float)
    if extra_damping is not None:
        b = b + extra_damping
    if extra_stiffness is not None:
        c = c + extra_stiffness
    z = -(w**2) * (db.mass_matrix + a) + 1j * w * b + c
    return np.linalg.solve(z, np.asarray(force, dtype=complex))


def _interp_matrix(grid: np.ndarray, values: np.ndarray, w: float) -> np.ndarray:
    if not grid[0] <= w <= grid[-1]:
        raise SeakeepError(f"harmonic_response: omega_e {w} outside the database grid")
    flat = values.reshape(len(grid), -1)
    return np.array([np.interp(w, grid, col) for col in flat.T]).reshape(6, 6)
