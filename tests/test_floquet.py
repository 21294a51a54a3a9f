"""Floquet analysis (seakeep_model.analysis.floquet): the damped Mathieu equation's first
instability tongue, and parametric roll of the flared hull of tests/test_nonlinear_roll.py
against time-domain runs of the same model."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from scipy.optimize import brentq
from test_nonlinear_roll import flared_hull

from seakeep_model.analysis.floquet import (
    FloquetSolver,
    floquet,
    parametric_roll_map,
    wave_omega_for_encounter,
)
from seakeep_model.errors import SeakeepError
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear
from seakeep_model.motion.timedomain import simulate
from seakeep_model.symbolic.model import SymbolicModel, Variable

G = 9.81


# ---- the Mathieu equation ---------------------------------------------------------------
def mathieu_model() -> SymbolicModel:
    """x'' + 2 zeta w0 x' + w0^2 (1 + h cos(phase)) x = 0, phase' = w_e, as a SymbolicModel
    with the state names the Floquet code expects (roll angle, roll rate, wave.phase);
    inputs wave.amplitude = h, wave.omega = w_e; parameters omega0, zeta."""
    x, u, p = ca.SX.sym("x", 3), ca.SX.sym("u", 2), ca.SX.sym("p", 2)
    w0, zeta = p[0], p[1]
    xdot = ca.vertcat(x[1], -2 * zeta * w0 * x[1] - w0**2 * (1 + u[0] * ca.cos(x[2])) * x[0],
                      u[1])

    def var(name, unit, start, causality):
        return Variable(name, unit, name, start, causality)

    ode = ca.Function("ode", [x, u, p], [xdot])
    none = {n: None for n in ("ode_jac_x", "ode_jac_u", "out", "out_jac_x", "out_jac_u",
                              "excitation", "radiation", "speed")}
    return SymbolicModel(
        states=(var("motion.roll", "rad", 0.0, "local"),
                var("velocity.roll", "rad/s", 0.0, "local"),
                var("wave.phase", "rad", 0.0, "local")),
        inputs=(var("wave.amplitude", "1", 0.0, "input"),
                var("wave.omega", "rad/s", 2.0, "input")),
        parameters=(var("omega0", "rad/s", 1.0, "parameter"),
                    var("zeta", "1", 0.0, "parameter")),
        outputs=(), ode=ode, info={}, **none)


@pytest.fixture(scope="module")
def mathieu():
    return FloquetSolver(mathieu_model(), n_steps=64)


def _at_minus_one(solver, ratio, h, zeta=0.0):
    """Characteristic polynomial of the 2 x 2 monodromy at mu = -1, 1 + tr + det: < 0 inside
    the principal tongue (one real multiplier below -1), > 0 outside; smooth across the
    boundary (|mu| is not), so brentq finds the boundary to round-off."""
    res = solver.solve({"wave.amplitude": h, "wave.omega": ratio}, {"zeta": zeta})
    phi = res.monodromy[:2, :2]
    return 1.0 + np.trace(phi) + np.linalg.det(phi)


def _series_boundary(h, sign):
    """w_e / w0 of the first-tongue boundary from the Mathieu characteristic value
    a = 1 +- q - q^2/8 -+ q^3/64 - q^4/1536 (y'' + (a - 2q cos 2s) y = 0, here s = w_e t / 2,
    a = 4 w0^2 / w_e^2, q = a h / 2; truncation O(q^5) ~ 1e-9 at h = 0.2)."""
    def f(a):
        q = a * h / 2
        return a - (1 + sign * q - q**2 / 8 - sign * q**3 / 64 - q**4 / 1536)
    return 2.0 / math.sqrt(brentq(f, 0.3, 3.0, xtol=1e-15))


@pytest.mark.parametrize("h", [0.05, 0.1, 0.2])
def test_mathieu_first_tongue_boundaries(mathieu, h):
    """Undamped Mathieu, w0 = 1: the principal tongue is 2 - h/2 < w_e/w0 < 2 + h/2 to first
    order in h. Expanding the characteristic value to second order both boundaries move by
    -h^2/32: w_e/w0 = 2 -+ h/2 - h^2/32 + O(h^3). The Floquet boundaries match the first-order
    formula within h^2/16 (twice the h^2/32 shift), the second-order one within h^3/20 (the
    O(h^3) term is measured ~1e-2 h^3), and the fourth-order series within 1e-6 (RK4 with 64
    steps per period gives ~1e-7)."""
    lo = brentq(lambda r: _at_minus_one(mathieu, r, h), 1.5, 2.0, xtol=1e-13)
    hi = brentq(lambda r: _at_minus_one(mathieu, r, h), 2.0, 2.5, xtol=1e-13)
    assert abs(lo - (2 - h / 2)) < h**2 / 16
    assert abs(hi - (2 + h / 2)) < h**2 / 16
    assert abs(lo - (2 - h / 2 - h**2 / 32)) < h**3 / 20
    assert abs(hi - (2 + h / 2 - h**2 / 32)) < h**3 / 20
    assert lo == pytest.approx(_series_boundary(h, +1), abs=1e-6)
    assert hi == pytest.approx(_series_boundary(h, -1), abs=1e-6)
    # inside: a real multiplier below -1 (period doubling); outside: a unit-modulus pair
    inside = mathieu.solve({"wave.amplitude": h, "wave.omega": 2.0})
    outside = mathieu.solve({"wave.amplitude": h, "wave.omega": hi + 0.02})
    assert inside.roll_unstable and inside.roll_multipliers[0].real < -1.0
    assert abs(inside.roll_multipliers[0].imag) < 1e-12
    assert not outside.roll_unstable
    # undamped: |mu| = 1 to the RK4 error (Liouville: det = 1)
    assert outside.max_roll_multiplier == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("zeta", [0.01, 0.02])
def test_mathieu_damping_threshold_at_exact_tuning(mathieu, zeta):
    """At w_e = 2 w0 the damped Mathieu equation is unstable for h > 4 zeta (parametric
    growth rate w0 h / 4 against the damping rate zeta w0). The Floquet threshold matches
    within zeta relative (the correction is measured 0.2 zeta^2)."""
    h_c = brentq(lambda h: _at_minus_one(mathieu, 2.0, h, zeta), 1e-3, 0.5, xtol=1e-13)
    assert h_c == pytest.approx(4 * zeta, rel=zeta)
    below = mathieu.solve({"wave.amplitude": 0.9 * h_c, "wave.omega": 2.0}, {"zeta": zeta})
    above = mathieu.solve({"wave.amplitude": 1.1 * h_c, "wave.omega": 2.0}, {"zeta": zeta})
    assert not below.roll_unstable and above.roll_unstable


def test_mathieu_liouville_and_growth_rate(mathieu):
    """det(monodromy) = exp(-2 zeta w0 T_e) exactly for the linear equation (trace of the
    system matrix is -2 zeta w0): RK4 with 64 steps gets it to 1e-7 relative. At exact tuning
    the averaged growth rate is sigma = w0 (h/4 - zeta): ln|mu| / T_e matches within 5 %
    (h = 0.1, zeta = 0.01: the next order is O(h^2))."""
    h, zeta = 0.1, 0.01
    res = mathieu.solve({"wave.amplitude": h, "wave.omega": 2.0}, {"zeta": zeta})
    det = np.linalg.det(res.monodromy[:2, :2])
    assert det == pytest.approx(math.exp(-2 * zeta * res.period), rel=1e-7)
    assert res.roll_growth_rate == pytest.approx(h / 4 - zeta, rel=0.05)


def test_cvodes_and_rk4_monodromy_agree():
    """The two flow maps (fixed-step RK4 with its exact discrete Jacobian, and CVODES with
    forward sensitivities at rtol 1e-10) give the same monodromy within 1e-6 (the RK4
    discretisation error at 64 steps)."""
    model = mathieu_model()
    args = ({"wave.amplitude": 0.3, "wave.omega": 1.9}, {"zeta": 0.02})
    rk4 = floquet(model, *args, n_steps=64)
    cvodes = floquet(model, *args, method="cvodes")
    assert np.max(np.abs(rk4.monodromy - cvodes.monodromy)) < 1e-6


def test_bad_inputs_are_refused():
    model = mathieu_model()
    with pytest.raises(SeakeepError, match="encounter frequency"):
        floquet(model, {"wave.omega": 0.0})
    with pytest.raises(SeakeepError, match="method"):
        FloquetSolver(model, method="euler")
    with pytest.raises(SeakeepError, match="following seas"):
        wave_omega_for_encounter(2.0, 10.0, 0.0)
    # the encounter-frequency inversion: head seas w_e = w + w^2 U / g
    w = wave_omega_for_encounter(1.2, 8.0, 180.0)
    assert w + w**2 * 8.0 / G == pytest.approx(1.2, rel=1e-12)


# ---- the flared hull ------------------------------------------------------------------
AMPLITUDE = 0.5    # m
SMALL = 0.05       # m: GM variation below the 4 zeta threshold
RATIOS = (1.7, 2.0, 2.3)


@pytest.fixture(scope="module")
def flared_map():
    """Head seas, wave length = ship length (w = 0.785 rad/s), a = 0.05 and 0.5 m; the ratio
    w_e / w_roll set by the speed (vary='speed': 5.0, 8.1, 11.2 m/s)."""
    hull = flared_hull(extinction=(0.04, 0.2))
    nl = build_nonlinear(hull, NonlinearOptions(sections_method="lewis", n_coarse=10))
    ds = parametric_roll_map(nl.model, RATIOS, [SMALL, AMPLITUDE], vary="speed", n_steps=32)
    return nl, ds


def _roll_run(nl, ds, ratio, periods=12):
    """Simulate (the project's SDIRK2 simulator, 40 steps per period) from the Floquet orbit
    with a roll-rate disturbance; per-period peaks of |roll|."""
    m = nl.model
    j = RATIOS.index(ratio)
    x0 = ds.orbit.sel(amplitude=AMPLITUDE).isel(ratio=j).values.copy()
    x0[m.index("states", "velocity.roll")] = 0.01 * nl.info["roll_natural_frequency"]
    period = 2 * math.pi / float(ds.omega_e[j])
    run = simulate(m, periods * period, period / 40, x0=x0, speed=float(ds.speed[j]),
                   inputs={"wave.amplitude": AMPLITUDE, "wave.omega": float(ds.wave_omega[j]),
                           "wave.heading": 180.0})
    t, roll = run["time"].values, np.abs(run["motion.roll"].values)
    peaks = np.array([roll[(t >= k * period - 1e-9) & (t < (k + 1) * period - 1e-9)].max()
                      for k in range(periods)])
    heave = run["motion.heave"].values[::40] - x0[m.index("states", "motion.heave")]
    return peaks, heave


def test_flared_hull_map_unstable_only_near_twice_the_roll_frequency(flared_map):
    """a = 0.5 m: parametric roll appears at w_e = 2 w_roll (principal resonance: real
    multiplier < -1, the roll period is twice the encounter period) and not at 1.7 or 2.3 (a
    complex pair of modulus sqrt(det) = exp(-B1 T / 2 I'), the damping alone). a = 0.05 m:
    stable at 2.0 too, the GM variation h = range / (2 GM) is below the Mathieu damping
    threshold 4 zeta (zeta = a_ext / pi = 0.0127 of critical)."""
    nl, ds = flared_map
    big, small = ds.sel(amplitude=AMPLITUDE), ds.sel(amplitude=SMALL)
    assert list(big.unstable.values) == [False, True, False]
    assert not small.unstable.values.any()
    assert float(big.max_multiplier[1]) > 1.05
    assert float(big.multiplier_real[1]) < -1.0 and float(big.multiplier_imag[1]) == 0.0
    # the GM variation that drives it: > 40 % of GM0 peak to peak at 8 m/s (heave-pitch near
    # resonance), a few % at 5 m/s; at 0.05 m below the threshold
    gm0 = nl.info["gm0"]
    zeta = ds.attrs["roll_damping_ratio"]
    assert zeta == pytest.approx(0.04 / math.pi, rel=1e-6)
    assert float(big.gm_range[1]) > 0.4 * gm0 > float(big.gm_range[0])
    assert float(small.gm_range[1]) / (2 * gm0) < 4 * zeta < float(big.gm_range[1]) / (2 * gm0)
    # off the tongue the multiplier is the damping alone: |mu| = exp(-zeta w_roll T_e)
    w_roll = nl.info["roll_natural_frequency"]
    for j in (0, 2):
        t_e = 2 * math.pi / float(ds.omega_e[j])
        # B1 = 2 zeta I' w_roll: |mu|^2 = det = exp(-B1 T / I') (RK4 error 1e-4)
        assert float(big.max_multiplier[j]) == pytest.approx(math.exp(-zeta * w_roll * t_e),
                                                             rel=1e-4)


def test_flared_hull_floquet_orbit_properties(flared_map):
    """At the unstable point: the orbit is periodic (Newton residual 1e-9), roll decouples
    from heave-pitch in the linearisation (coupling blocks 0), the roll block obeys Liouville
    det = exp(-B1 T_e / I') (within 1e-4: RK4 with 32 steps) and the heave-pitch multipliers
    are inside the unit circle (radiation damping)."""
    nl, ds = flared_map
    m = nl.model
    j = 1
    solver = FloquetSolver(m, n_steps=32)
    res = solver.solve({"wave.amplitude": AMPLITUDE, "wave.omega": float(ds.wave_omega[j]),
                        "ship.speed": float(ds.speed[j]), "wave.heading": 180.0},
                       x_guess=ds.orbit.sel(amplitude=AMPLITUDE).isel(ratio=j).values)
    assert res.iterations == 0 and res.residual < 1e-9
    assert res.roll_coupling < 1e-12
    p = m.defaults("parameters")
    b1, inertia = (p[m.index("parameters", n)] for n in ("model.roll_damping.linear",
                                                         "model.roll.inertia"))
    det = np.linalg.det(res.monodromy[np.ix_(solver.i_roll, solver.i_roll)])
    assert det == pytest.approx(math.exp(-b1 / inertia * res.period), rel=1e-4)
    heave_pitch = np.linalg.eigvals(res.monodromy[np.ix_(solver.i_free, solver.i_free)])
    assert np.max(np.abs(heave_pitch)) < 1.0
    # the mechanical block's multipliers are the union of the roll and heave-pitch ones
    union = np.sort_complex(np.concatenate([heave_pitch, res.roll_multipliers]))
    assert np.allclose(np.sort_complex(res.multipliers), union, atol=1e-9)
    assert res.max_roll_multiplier == pytest.approx(
        float(ds.max_multiplier.sel(amplitude=AMPLITUDE)[j]), rel=1e-9)


@pytest.mark.parametrize("ratio", [2.0, 1.7])
def test_flared_hull_time_domain_growth_matches_multiplier(flared_map, ratio):
    """Time domain (SDIRK2, an independent integrator) from the Floquet orbit with a small
    roll-rate disturbance: roll grows at w_e = 2 w_roll and decays at 1.7, by the largest
    multiplier's modulus per encounter period within 1.5 % (periods 4 to 11, after the other
    Floquet solution has faded; SDIRK2's phase error at 40 steps per period and the onset of
    GZ/quadratic-damping nonlinearity at a few degrees are ~0.5 %). Heave stays on the
    orbit at every period start within 5 mm (SDIRK2's error, 1.5 mm per period, settles)."""
    nl, ds = flared_map
    peaks, heave = _roll_run(nl, ds, ratio)
    per_period = (peaks[11] / peaks[4]) ** (1 / 7)
    mu = float(ds.max_multiplier.sel(amplitude=AMPLITUDE)[RATIOS.index(ratio)])
    assert per_period == pytest.approx(mu, rel=0.015)
    assert (peaks[11] > 2 * peaks[0]) if ratio == 2.0 else (peaks[11] < 0.7 * peaks[0])
    assert np.max(np.abs(heave)) < 5e-3


def test_flared_hull_inertia_and_wave_sweeps(flared_map):
    """The other two ways of setting w_e / w_roll.
    vary='inertia' (zero speed, lambda = L, a = 1.5 m, the roll frequency tuned by the roll
    inertia at the model's fraction of critical damping): unstable at ratio 2, stable at 1.4,
    as the time-domain runs of tests/test_nonlinear_roll.py show for this wave; the GM
    variation (one orbit, both ratios) is the same, h = 0.26 > 4 zeta.
    vary='wave' (zero speed: the wave meeting w_e = 2 w_roll is 1.29 rad/s, lambda = 0.37 L):
    the GM hardly varies in such short waves (h < 4 zeta even at 1 m), so the orbit is
    stable and the multipliers are the damped complex pair, |mu| = exp(-zeta w_roll T_e)."""
    nl, _ = flared_map
    zeta = 0.04 / math.pi
    gm0, w_roll = nl.info["gm0"], nl.info["roll_natural_frequency"]
    tuned = parametric_roll_map(nl.model, [1.4, 2.0], [1.5], vary="inertia")
    assert list(tuned.unstable.values[0]) == [False, True]
    w = math.sqrt(G * 2 * math.pi / 100.0)
    assert np.allclose(tuned.omega_e.values, w, rtol=1e-12)
    assert np.allclose(tuned.roll_frequency.values, w / np.array([1.4, 2.0]), rtol=1e-12)
    h = tuned.gm_range.values[0] / (2 * gm0)
    assert h[0] == pytest.approx(h[1], rel=1e-6) and h[0] > 4 * zeta
    short = parametric_roll_map(nl.model, [2.0], [1.0], vary="wave")
    assert float(short.wave_omega[0]) == pytest.approx(2 * w_roll, rel=1e-12)
    assert float(short.gm_range[0, 0]) / (2 * gm0) < 4 * zeta
    assert not short.unstable.values.any() and float(short.multiplier_imag[0, 0]) != 0.0
    t_e = 2 * math.pi / float(short.omega_e[0])
    assert float(short.max_multiplier[0, 0]) == pytest.approx(
        math.exp(-zeta * w_roll * t_e), rel=1e-4)   # RK4 error of the roll-block determinant
