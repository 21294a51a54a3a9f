"""Floquet analysis of the periodic motion in a regular wave: parametric-roll stability.

The model (a SymbolicModel with a state `wave.phase` whose rate is the encounter frequency
w_e, such as `seakeep_model.motion.nonlinear`) is autonomous in (x, phase); in a regular wave
its steady motion is periodic with the encounter period T_e = 2 pi / w_e.

1. Flow map. x(T) = F(x0, u, p, T) over one period, either a fixed-step classical Runge-Kutta
   RK4 chain built from CasADi Functions (`method="rk4"`, `n_steps` steps; `mapaccum`) or
   CasADi's CVODES integrator (`method="cvodes"`, BDF with forward sensitivities; tolerances
   rtol/atol). Both are differentiated by CasADi (the RK4 chain by algorithmic
   differentiation through the steps, CVODES by its forward sensitivity equations), so the
   Jacobian dF/dx0 is exact to the integration error, no finite differences.
2. Periodic orbit (shooting). With the roll states held at 0 (the upright orbit: the model's
   roll acceleration vanishes at roll = roll rate = 0, so the orbit stays upright) and the
   phase started at 0 (it advances by exactly 2 pi), Newton's method on the periodicity
   condition r(z) = F(z)_free - z_free = 0 for the free states (heave, pitch and their rates),
   Jacobian dF/dx0 - I, with a halving line search on |r|. Start: the given guess or the
   model's calm-water equilibrium, integrated over `settle` periods first (the radiation
   damping pulls it towards the orbit).
3. Monodromy and multipliers. Phi = dF/dx0 at the orbit (all states). The phase row is
   (0 ... 0, 1): the Floquet multipliers of the periodic (non-autonomous) mechanical system
   are the eigenvalues of Phi without the phase row and column. About the upright orbit the
   roll states decouple from heave-pitch in the linearisation (the heave-pitch forces of the
   model depend on roll through 1 - cos(roll) and the GZ curve is odd), so the roll block
   Phi_rr (2 x 2) of the states motion.roll, velocity.roll gives the roll multipliers mu_1, mu_2
   (the coupling blocks are returned for checking: `roll_coupling`). Liouville:
   mu_1 mu_2 = det Phi_rr = exp(-B1 T / I') for linear roll damping B1. |mu| > 1: the upright
   orbit is unstable, roll grows by |mu| per encounter period (parametric roll); growth rate
   sigma = ln|mu| / T_e (1/s). Real negative mu < -1 is the principal (period-2, w_e ~ 2 w_roll)
   resonance; real positive mu > 1 the fundamental one (w_e ~ w_roll).

Stability map (`parametric_roll_map`): max |mu| over encounter-frequency ratio w_e / w_roll
and wave amplitude. How the ratio is set (`vary`):
* "wave": the wave frequency w is chosen so that w_e = ratio * w_roll at the given speed and
  heading (w_e = w - w^2 U cos(mu) / g; the root continuous with U -> 0); the wave length
  changes along the ratio axis, and with it the GM variation;
* "speed": the wave (w) is fixed and the speed U = (w - w_e) / (k cos mu) gives the ratio;
* "inertia": wave and speed fixed, the roll natural frequency is tuned to w_e / ratio by the
  parameter model.roll.inertia (I' = C44 / w_roll^2, C44 = I'_0 w_roll,0^2 of the model),
  keeping the linear roll damping at the model's fraction of critical
  (B1 = 2 zeta sqrt(C44 I')): a Mathieu-like chart of one wave (the heave-pitch orbit does
  not depend on the roll inertia).
At each ratio the amplitudes are solved in increasing order, each orbit from the previous one
(continuation).

Limitations: only the roll block is classified (heave-pitch multipliers are returned as
`multipliers` and are < 1 in modulus when radiation damping is on); quadratic roll damping does
not enter the linearisation about roll = 0 (it limits the amplitude of parametric roll, not its
onset); a Newton failure (e.g. deck immersion or bow emergence at large amplitude, where the
flow is only piecewise smooth: the flared test hull at 1.5 m near its heave resonance, where
Newton stalls at a residual ~1e-3 and the response may not be simply periodic) is reported as
a SeakeepError naming the point, or as NaN in the map. Stability of the orbit itself (period
doubling of heave-pitch) is not classified. RK4 with n_steps = 32 per encounter period gives
|mu| to ~1e-4 (Liouville check of the roll block), 64 steps ~1e-7 on the Mathieu equation.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np
import xarray as xr

from seakeep_model.errors import SeakeepError

PHASE = "wave.phase"
ROLL = ("motion.roll", "velocity.roll")


def _state_index(model, name: str) -> int:
    return model.index("states", name)


def _jacobian_function(model) -> ca.Function:
    """(x, u, p) -> d xdot / dx: the model's ode_jac_x, or built from its ode."""
    if getattr(model, "ode_jac_x", None) is not None:
        return model.ode_jac_x
    xs, us, ps = ca.SX.sym("x", model.nx), ca.SX.sym("u", model.nu), ca.SX.sym("p", model.np)
    return ca.Function("ode_jac_x", [xs, us, ps], [ca.jacobian(model.ode(xs, us, ps), xs)])


def flow_function(model, n_steps: int = 64, method: str = "rk4", rtol: float = 1e-10,
                  atol: float = 1e-12, sensitivities: bool = True) -> ca.Function:
    """CasADi Function flow(x0, u, p, T) -> (xT, Phi, traj): the state after time T (s) from
    x0 at fixed inputs u and parameters p, its Jacobian Phi = dxT/dx0 (nx x nx), and
    (method "rk4") the states at the n_steps + 1 times k T / n_steps (nx x (n_steps + 1);
    for "cvodes" only the two ends).

    "rk4": each step carries the state and the derivative of the RK4 step itself (the RK4
    stages of the variational equation with the model's Jacobian at the stage states), so Phi
    is the exact Jacobian of the discrete flow map. "cvodes": Phi by CasADi's forward
    sensitivities of the CVODES integrator. sensitivities=False: Phi is not computed (a zero
    matrix; several times cheaper)."""
    nx, nu, npar = model.nx, model.nu, model.np
    if method not in ("rk4", "cvodes"):
        raise SeakeepError(f"flow_function: method '{method}' is not 'rk4' or 'cvodes'")
    if int(n_steps) < 1:
        raise SeakeepError(f"flow_function: n_steps = {n_steps} must be >= 1")
    x0 = ca.MX.sym("x0", nx)
    u = ca.MX.sym("u", nu)
    p = ca.MX.sym("p", npar)
    t_end = ca.MX.sym("T")
    if method == "rk4":
        jac = _jacobian_function(model)
        xs, phis = ca.SX.sym("x", nx), ca.SX.sym("phi", nx, nx)
        us, ps, hs = ca.SX.sym("u", nu), ca.SX.sym("p", npar), ca.SX.sym("h")
        if not sensitivities:
            def jac(xx, uu, pp):  # noqa: ARG001 - no variational part
                return ca.SX(nx, nx)
        k1, d1 = model.ode(xs, us, ps), jac(xs, us, ps) @ phis
        x2 = xs + 0.5 * hs * k1
        k2, d2 = model.ode(x2, us, ps), jac(x2, us, ps) @ (phis + 0.5 * hs * d1)
        x3 = xs + 0.5 * hs * k2
        k3, d3 = model.ode(x3, us, ps), jac(x3, us, ps) @ (phis + 0.5 * hs * d2)
        x4 = xs + hs * k3
        k4, d4 = model.ode(x4, us, ps), jac(x4, us, ps) @ (phis + hs * d3)
        step = ca.Function("rk4_step", [xs, phis, us, ps, hs],
                           [xs + hs / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4),
                            phis + hs / 6.0 * (d1 + 2 * d2 + 2 * d3 + d4)])
        n = int(n_steps)
        chain = step.mapaccum("rk4_chain", n, 2)
        traj, phi_all = chain(x0, ca.MX.eye(nx), ca.repmat(u, 1, n), ca.repmat(p, 1, n),
                              ca.repmat(t_end / n, 1, n))
        x_end = traj[:, -1]
        phi = phi_all[:, -nx:]
        traj = ca.horzcat(x0, traj)
    else:
        xs, ws, ts = ca.MX.sym("x", nx), ca.MX.sym("w", nu + npar), ca.MX.sym("T")
        # time scaled to s in [0, 1]: dx/ds = T f(x, u, p)
        rhs = ts * model.ode(xs, ws[:nu], ws[nu:])
        integ = ca.integrator("flow_cvodes", "cvodes",
                              {"x": xs, "p": ca.vertcat(ws, ts), "ode": rhs}, 0.0, 1.0,
                              {"abstol": atol, "reltol": rtol})
        x_end = integ(x0=x0, p=ca.vertcat(u, p, t_end))["xf"]
        phi = ca.jacobian(x_end, x0) if sensitivities else ca.MX(nx, nx)
        traj = ca.horzcat(x0, x_end)
    return ca.Function("flow", [x0, u, p, t_end], [x_end, phi, traj], ["x0", "u", "p", "T"],
                       ["xT", "Phi", "traj"])


@dataclass(frozen=True)
class FloquetResult:
    """The periodic orbit and its Floquet multipliers.

    x0: (nx,) state on the orbit at phase 0; period: T_e (s); omega_e: rad/s;
    u, p: the model inputs and parameters (model order); monodromy: (nx, nx) dx(T)/dx0;
    multipliers: eigenvalues of the mechanical block (all states but the phase), by |mu|
    descending; roll_multipliers: the two of the roll block; roll_coupling: max |entry| of the
    blocks coupling roll with the other mechanical states (0 up to round-off about an upright
    orbit); residual: max |x(T) - x0| of the free states (SI, m and rad); iterations: Newton
    steps."""

    x0: np.ndarray
    period: float
    omega_e: float
    u: np.ndarray
    p: np.ndarray
    monodromy: np.ndarray
    multipliers: np.ndarray
    roll_multipliers: np.ndarray
    roll_coupling: float
    residual: float
    iterations: int

    @property
    def max_roll_multiplier(self) -> float:
        """max |mu| of the roll block (> 1: parametric roll)."""
        return float(np.max(np.abs(self.roll_multipliers)))

    @property
    def roll_growth_rate(self) -> float:
        """ln(max |mu|) / T_e (1/s): the exponential growth (> 0) or decay rate of roll."""
        return math.log(self.max_roll_multiplier) / self.period

    @property
    def roll_unstable(self) -> bool:
        return self.max_roll_multiplier > 1.0


class FloquetSolver:
    """Shooting and monodromy for one model; the CasADi flow and its Jacobian are built once.

    roll: names of the roll angle and rate states (held at 0 on the orbit); phase: the state
    whose rate is w_e. n_steps, method, rtol, atol: see `flow_function`.
    """

    def __init__(self, model, *, n_steps: int = 64, method: str = "rk4",
                 roll: Sequence[str] = ROLL, phase: str = PHASE, rtol: float = 1e-10,
                 atol: float = 1e-12):
        self.model = model
        self.flow = flow_function(model, n_steps, method, rtol, atol)
        self.advance = flow_function(model, n_steps, method, rtol, atol, sensitivities=False)
        self.i_phase = _state_index(model, phase)
        self.i_roll = [_state_index(model, n) for n in roll]
        self.i_mech = [i for i in range(model.nx) if i != self.i_phase]
        self.i_free = [i for i in self.i_mech if i not in self.i_roll]

    def vectors(self, inputs: Mapping[str, float] | None = None,
                params: Mapping[str, float] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(u, p): model defaults overridden by name."""
        m = self.model
        u, p = m.defaults("inputs"), m.defaults("parameters")
        for key, val in (inputs or {}).items():
            u[m.index("inputs", key)] = float(val)
        for key, val in (params or {}).items():
            p[m.index("parameters", key)] = float(val)
        return u, p

    def encounter_frequency(self, u: np.ndarray, p: np.ndarray) -> float:
        """w_e = d phase / dt of the model at (u, p) (rad/s)."""
        xdot = np.asarray(self.model.ode(np.zeros(self.model.nx), u, p)).ravel()
        return float(xdot[self.i_phase])

    def _start(self, u, p, x_guess):
        if x_guess is not None:
            x = np.array(x_guess, dtype=float)
            if x.shape != (self.model.nx,):
                raise SeakeepError(f"periodic orbit: x_guess needs {self.model.nx} values")
            return x
        if self.i_free:
            from seakeep_model.motion.nonlinear.analysis import equilibrium

            names = [v.name for v in self.model.states]
            if "motion.heave" in names and "motion.pitch" in names:
                return equilibrium(self.model)
        return np.zeros(self.model.nx)

    def solve(self, inputs: Mapping[str, float] | None = None,
              params: Mapping[str, float] | None = None, *, x_guess: np.ndarray | None = None,
              settle: int = 0, tol: float = 1e-10, max_iter: int = 20) -> FloquetResult:
        """Upright periodic orbit at (inputs, params) by Newton shooting, and its multipliers.

        settle: encounter periods integrated from the start before Newton; tol: on the
        largest free-state residual (m, rad, m/s, rad/s)."""
        u, p = self.vectors(inputs, params)
        w_e = self.encounter_frequency(u, p)
        if not (math.isfinite(w_e) and abs(w_e) > 1e-9):
            raise SeakeepError(f"periodic orbit: encounter frequency {w_e:g} rad/s must be "
                               "non-zero (a regular wave: wave.omega > 0)")
        period = 2 * math.pi / abs(w_e)
        x = self._start(u, p, x_guess)
        x[self.i_roll] = 0.0
        x[self.i_phase] = 0.0
        for _ in range(int(settle)):
            x = np.asarray(self.advance(x, u, p, period)[0]).ravel()
            x[self.i_phase] = 0.0
        free = self.i_free
        eye = np.eye(len(free))

        def residual(xx):
            x_end, phi, _ = self.flow(xx, u, p, period)
            x_end, phi = np.asarray(x_end).ravel(), np.asarray(phi)
            return x_end[free] - xx[free], phi

        r, phi = residual(x)
        it = 0
        while free and np.max(np.abs(r)) > tol:
            if it >= max_iter or not np.all(np.isfinite(r)):
                raise SeakeepError(f"periodic orbit: Newton did not converge at w_e = {w_e:.4g}"
                                   f" rad/s (residual {np.max(np.abs(r)):.3g} after {it} steps)")
            dz = np.linalg.solve(phi[np.ix_(free, free)] - eye, -r)
            lam, norm = 1.0, np.max(np.abs(r))
            while True:
                xt = x.copy()
                xt[free] += lam * dz
                rt, phit = residual(xt)
                if np.all(np.isfinite(rt)) and np.max(np.abs(rt)) < norm or lam < 1e-3:
                    break
                lam *= 0.5
            x, r, phi = xt, rt, phit
            it += 1
        mech, roll = self.i_mech, self.i_roll
        others = [i for i in mech if i not in roll]
        block = phi[np.ix_(mech, mech)]
        mults = np.linalg.eigvals(block)
        mults = mults[np.argsort(-np.abs(mults))]
        rmults = np.linalg.eigvals(phi[np.ix_(roll, roll)])
        rmults = rmults[np.argsort(-np.abs(rmults))]
        coupling = 0.0
        if others:
            coupling = float(max(np.max(np.abs(phi[np.ix_(roll, others)])),
                                 np.max(np.abs(phi[np.ix_(others, roll)]))))
        res = float(np.max(np.abs(r))) if free else 0.0
        return FloquetResult(x0=x, period=period, omega_e=abs(w_e), u=u, p=p, monodromy=phi,
                             multipliers=mults, roll_multipliers=rmults, roll_coupling=coupling,
                             residual=res, iterations=it)

    def trajectory(self, result: FloquetResult) -> tuple[np.ndarray, np.ndarray]:
        """(t (K,), states (K, nx)) along one period of the orbit (RK4: the step points)."""
        traj = np.asarray(self.advance(result.x0, result.u, result.p, result.period)[2]).T
        return np.linspace(0.0, result.period, traj.shape[0]), traj


def floquet(model, inputs: Mapping[str, float] | None = None,
            params: Mapping[str, float] | None = None, **options) -> FloquetResult:
    """One-shot `FloquetSolver(model, n_steps=, method=).solve(inputs, params, ...)`."""
    solver_keys = ("n_steps", "method", "roll", "phase", "rtol", "atol")
    solver = FloquetSolver(model, **{k: options.pop(k) for k in solver_keys if k in options})
    return solver.solve(inputs, params, **options)


def wave_omega_for_encounter(omega_e: float, speed: float, heading_deg: float,
                             g: float = 9.81) -> float:
    """Deep-water wave frequency w (rad/s) with w - w^2 U cos(mu) / g = omega_e (> 0): the root
    continuous with the zero-speed one (w = omega_e)."""
    a = -speed * math.cos(math.radians(heading_deg)) / g
    if abs(a * omega_e) < 1e-12:
        return float(omega_e)
    disc = 1.0 + 4.0 * a * omega_e
    if disc < 0:
        raise SeakeepError(f"no wave meets encounter frequency {omega_e:.4g} rad/s at speed "
                           f"{speed:g} m/s, heading {heading_deg:g} deg (following seas limit "
                           f"g / (4 U |cos mu|) = {-1 / (4 * a):.4g} rad/s)")
    return float((-1.0 + math.sqrt(disc)) / (2.0 * a))


def parametric_roll_map(model, ratios: Sequence[float], amplitudes: Sequence[float], *,
                        vary: str = "wave", speed: float = 0.0, heading_deg: float = 180.0,
                        wave_omega: float | None = None, params: Mapping[str, float] | None = None,
                        n_steps: int = 32, settle: int = 4, tol: float = 1e-9,
                        g: float = 9.81) -> xr.Dataset:
    """Floquet stability map of the upright orbit over ratio = w_e / w_roll and wave amplitude.

    model: a SymbolicModel with wave inputs and roll (the nonlinear model); vary: "wave",
    "speed" or "inertia" (module docstring); wave_omega: the fixed wave (rad/s) for "speed"
    and "inertia" (default: wave length = model length, from model.info or 2 pi g / L);
    params: parameter overrides (all points); n_steps: RK4 steps per encounter period;
    settle: periods integrated before the first Newton solve; tol: Newton tolerance (SI).
    Each point starts from the orbit at the same amplitude in the previous ratio column (or
    the next smaller amplitude). Returns an xarray Dataset over (amplitude, ratio)
    with max_multiplier (max |mu| of roll), growth_rate (1/s), multiplier_real/imag (of the
    largest roll multiplier), unstable (bool), heave_range and pitch_range (max - min along the
    orbit, m / rad), orbit (the state on the orbit at phase 0, over a "state" dimension named
    by the model's states), gm_range and gm_mean (max - min and mean over the period of the
    output roll.gm if the model has it, m), and
    coordinates omega_e, wave_omega, speed, roll_frequency along ratio. Points where Newton
    fails are NaN.
    """
    if vary not in ("wave", "speed", "inertia"):
        raise SeakeepError(f"parametric_roll_map: vary = '{vary}' is not 'wave', 'speed' or "
                           "'inertia'")
    ratios = np.asarray(ratios, dtype=float)
    amps = np.asarray(amplitudes, dtype=float)
    if ratios.ndim != 1 or amps.ndim != 1 or ratios.size == 0 or amps.size == 0 \
            or np.any(ratios <= 0) or np.any(amps < 0):
        raise SeakeepError("parametric_roll_map: ratios must be > 0 and amplitudes >= 0 "
                           "(non-empty 1-D)")
    solver = FloquetSolver(model, n_steps=n_steps)
    base = dict(params or {})
    _, p0 = solver.vectors(None, base)
    w_roll0 = float(model.info["roll_natural_frequency"])
    i_inertia = model.index("parameters", "model.roll.inertia")
    i_b1 = model.index("parameters", "model.roll_damping.linear")
    inertia0, b1_0 = float(p0[i_inertia]), float(p0[i_b1])
    c44 = inertia0 * w_roll0**2
    zeta = b1_0 / (2 * math.sqrt(c44 * inertia0))
    if wave_omega is None:
        length = float(model.info.get("length", 0.0)) or float(
            np.ptp(model.info.get("stations", [0.0, 100.0])))
        wave_omega = math.sqrt(g * 2 * math.pi / length)
    cos_mu = math.cos(math.radians(heading_deg))
    out_names = [v.name for v in model.outputs]
    i_gm = out_names.index("roll.gm") if "roll.gm" in out_names else None
    i_z, i_t = _state_index(model, "motion.heave"), _state_index(model, "motion.pitch")
    shape = (amps.size, ratios.size)
    fields = {n: np.full(shape, np.nan) for n in (
        "max_multiplier", "growth_rate", "multiplier_real", "multiplier_imag", "heave_range",
        "pitch_range", "gm_range", "gm_mean")}
    coords = {n: np.zeros(ratios.size) for n in ("omega_e", "wave_omega", "speed",
                                                 "roll_frequency")}
    orbit = np.full(shape + (model.nx,), np.nan)
    order = np.argsort(amps)
    previous: dict[int, np.ndarray] = {}      # orbit at each amplitude in the previous column
    for j, ratio in enumerate(ratios):
        prm = dict(base)
        if vary == "inertia":
            w, us = float(wave_omega), float(speed)
            w_e = abs(w - w**2 / g * us * cos_mu)
            w_roll = w_e / ratio
            inertia = c44 / w_roll**2
            prm["model.roll.inertia"] = inertia
            prm["model.roll_damping.linear"] = 2 * zeta * math.sqrt(c44 * inertia)
        elif vary == "wave":
            w_roll, us = w_roll0, float(speed)
            w_e = ratio * w_roll
            w = wave_omega_for_encounter(w_e, us, heading_deg, g)
        else:
            w_roll, w = w_roll0, float(wave_omega)
            w_e = ratio * w_roll
            if abs(cos_mu) < 1e-9:
                raise SeakeepError("parametric_roll_map: vary='speed' needs a heading with "
                                   "cos(mu) != 0")
            us = (w - w_e) / (w**2 / g * cos_mu)
        coords["omega_e"][j], coords["wave_omega"][j] = w_e, w
        coords["speed"][j], coords["roll_frequency"][j] = us, w_roll
        below = None                            # orbit at the next smaller amplitude
        current: dict[int, np.ndarray] = {}
        for i in order:
            inputs = {"wave.amplitude": float(amps[i]), "wave.omega": w, "wave.heading":
                      heading_deg, "ship.speed": us}
            guess = previous.get(i, below)
            try:
                res = solver.solve(inputs, prm, x_guess=guess,
                                   settle=settle if guess is None else 0, tol=tol)
            except SeakeepError:
                continue
            below = current[i] = orbit[i, j] = res.x0
            mu = res.roll_multipliers[0]
            fields["max_multiplier"][i, j] = res.max_roll_multiplier
            fields["growth_rate"][i, j] = res.roll_growth_rate
            fields["multiplier_real"][i, j], fields["multiplier_imag"][i, j] = mu.real, mu.imag
            _, traj = solver.trajectory(res)
            fields["heave_range"][i, j] = np.ptp(traj[:, i_z])
            fields["pitch_range"][i, j] = np.ptp(traj[:, i_t])
            if i_gm is not None:
                ys = np.asarray(model.out.map(traj.shape[0])(traj.T, res.u, res.p))
                fields["gm_range"][i, j] = np.ptp(ys[i_gm])
                fields["gm_mean"][i, j] = np.mean(ys[i_gm][:-1])   # periodic: drop the end
        previous = current
    data = {n: (("amplitude", "ratio"), v) for n, v in fields.items()}
    data["unstable"] = (("amplitude", "ratio"), fields["max_multiplier"] > 1.0)
    data["orbit"] = (("amplitude", "ratio", "state"), orbit)
    ds = xr.Dataset(data, coords={"amplitude": amps, "ratio": ratios,
                                  "state": [v.name for v in model.states],
                                  **{n: ("ratio", v) for n, v in coords.items()}})
    ds.attrs.update(vary=vary, heading_deg=heading_deg, roll_damping_ratio=zeta,
                    roll_frequency_model=w_roll0, n_steps=n_steps)
    units = {"amplitude": "m", "ratio": "1", "omega_e": "rad/s", "wave_omega": "rad/s",
             "speed": "m/s", "roll_frequency": "rad/s", "max_multiplier": "1",
             "growth_rate": "1/s", "heave_range": "m", "pitch_range": "rad", "gm_range": "m",
             "gm_mean": "m"}
    for name, unit in units.items():
        ds[name].attrs["units"] = unit
    return ds
