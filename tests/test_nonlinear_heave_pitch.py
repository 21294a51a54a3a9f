"""Nonlinear heave-pitch model (Chu 1963, seakeep_model.motion.nonlinear): physics tests.

Notes: shared/reference/nonlinear_heave_pitch_and_roll_periods.md part B (sign audit B.12).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from nonlinear_helpers import SHALLOW_WIGLEY

from seakeep_model.hull import load_hull, loads_hull
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear
from seakeep_model.motion.nonlinear.analysis import (
    equilibrium,
    linear_heave_pitch,
    steady_amplitudes,
)
from seakeep_model.motion.nonlinear.events import count_events
from seakeep_model.motion.timedomain import simulate

G = 9.81



@pytest.fixture(scope="module")
def wigley():
    hull = load_hull("wigley")
    return hull, build_nonlinear(hull, NonlinearOptions(sections_method="lewis",
                                                        energy_form=True))


def _uvec(model, **values):
    u = model.defaults("inputs")
    for k, v in values.items():
        u[model.index("inputs", k.replace("_", "."))] = v
    return u


def _regular(a, w, mu=180.0, ramp=0.0):
    amp = (lambda t: a * min(t / ramp, 1.0)) if ramp > 0 else a
    return {"wave.amplitude": amp, "wave.omega": w, "wave.heading": mu}


def test_tables_reproduce_the_hydrostatics(wigley):
    """At the design waterline the spline tables give the hull's volume, centre of buoyancy
    and waterplane. The volume function Q is sampled exactly at the knot h = 0; A = Q' and
    b = Q'' are cubic-spline derivatives (step T/48): tolerance 1e-6 for A (measured 8e-8),
    2e-3 for b and GM."""
    hull, nl = wigley
    m = nl.model
    hs = hull.hydrostatics
    x = np.zeros(m.nx)
    strips = np.asarray(nl.strips(x, m.defaults("inputs"), m.defaults("parameters")))
    w = nl.tables.weights
    vol = w @ strips[:, 1]
    assert vol == pytest.approx(hs.volume, rel=1e-6)
    assert (w @ strips[:, 2]) / vol == pytest.approx(hs.z_b, rel=1e-6)
    assert w @ strips[:, 3] == pytest.approx(hs.waterplane_area, rel=2e-3)
    y = np.asarray(m.out(x, m.defaults("inputs"), m.defaults("parameters"))).ravel()
    assert y[m.index("outputs", "roll.gm")] == pytest.approx(hs.gm_t, rel=2e-3)


def test_calm_water_equilibrium_and_still_water_forces(wigley):
    """Calm water: the equilibrium is the design waterline (to the spline error of the
    volume, < 1e-5 m), Froude-Krylov force 0 and buoyancy -rho g V (audit B.12, 'still
    water'); started there the ship stays put to round-off for 30 s."""
    hull, nl = wigley
    m = nl.model
    x0 = equilibrium(m)
    assert abs(x0[0]) < 1e-5 and abs(x0[1]) < 1e-9
    y = np.asarray(m.out(x0, m.defaults("inputs"), m.defaults("parameters"))).ravel()
    assert y[m.index("outputs", "load.froude_krylov.z")] == 0.0
    assert y[m.index("outputs", "load.buoyancy.z")] == pytest.approx(
        -hull.rho * G * hull.hydrostatics.volume, rel=1e-5)
    ds = simulate(m, 30.0, 0.25, x0=x0)
    assert np.max(np.abs(ds["motion.heave"].values - x0[0])) < 1e-9
    assert np.max(np.abs(ds["motion.pitch"].values)) < 1e-12


def test_small_amplitude_equals_linear_strip_theory(wigley):
    """a = 1 cm regular head waves at zero speed: the steady heave and pitch of the nonlinear
    model equal the linear strip theory's heave-pitch response (database matrices, STF = OSM
    at U = 0) within 0.5 % (heave) and 3 % (pitch: the linear Froude-Krylov pitch moment also
    has the surge force's lever, neglected here), phases within 2 deg. Doubling a doubles
    the response to 1e-3 (linear regime)."""
    from seakeep_model.strip import hydro_database

    hull, nl = wigley
    m = nl.model
    db = hydro_database(hull)
    x0 = equilibrium(m)
    for w in (0.6, 1.0):
        lin = linear_heave_pitch(db, w, 180.0)
        t_end = 20.0 + 6 * 2 * math.pi / w
        res = {}
        for a in ((0.01, 0.02) if w == 0.6 else (0.01,)):
            ds = simulate(m, t_end, 0.1, inputs=_regular(a, w, ramp=20.0), x0=x0)
            res[a] = steady_amplitudes(ds, w)
        heave, pitch = res[0.01]["motion.heave"], res[0.01]["motion.pitch"]
        assert heave[1] / 0.01 == pytest.approx(abs(lin[0]), rel=5e-3)
        assert pitch[1] / 0.01 == pytest.approx(abs(lin[1]), rel=3e-2)
        for got, want in ((heave[2], lin[0]), (pitch[2], lin[1])):
            assert abs(np.angle(np.exp(1j * got) / want, deg=True)) < 2.0
        if 0.02 in res:
            assert res[0.02]["motion.heave"][1] / heave[1] == pytest.approx(2.0, rel=1e-3)


def test_very_long_wave_ship_follows_the_surface(wigley):
    """lambda = 20 L (w = 0.18 rad/s, far below the heave-pitch resonances ~1.3 rad/s): the
    ship rides the surface: heave -> -zeta(0) (DESIGN heave + down, zeta + up) and pitch ->
    the wave slope d zeta / dx (bow up when the surface rises forward). Quasi-static error
    ~ (w / w_n)^2 ~ 2 %: tolerance 3 % of a and of k a."""
    hull, nl = wigley
    m = nl.model
    a, lam = 1.0, 20.0 * hull.length
    k = 2 * math.pi / lam
    w = math.sqrt(G * k)
    period = 2 * math.pi / w
    ds = simulate(m, 2 * period, 0.5, inputs=_regular(a, w, ramp=0.5 * period),
                  x0=equilibrium(m))
    sel = ds["time"].values > period
    zeta0 = ds["wave.elevation.origin"].values[sel]
    phase = ds["state"].values[sel, m.index("states", "wave.phase")]
    slope = -a * k * math.cos(math.pi) * np.sin(-phase)     # d/dX of a cos(k X cos mu - phase)
    assert np.max(np.abs(ds["motion.heave"].values[sel] + zeta0)) < 0.03 * a
    assert np.max(np.abs(ds["motion.pitch"].values[sel] - slope)) < 0.03 * k * a
    assert np.max(np.abs(zeta0)) > 0.99 * a     # the sample covers crest and trough


def test_sign_audit_lid_term_by_the_long_wave_test(wigley):
    """Audit B.12: Chu's buoyancy (5)/(36a) F_B = -rho g A(Z) [+-] rho g zeta b plus his
    surface-integrated impulsive pressure F_w = -rho g zeta int e^{-k D} dy (12) must give,
    in a long wave, the hydrostatic force of the area below the ACTUAL surface, -rho g A.
    Only the + sign (zeta up) does; the OCR's - misses it by -2 rho g zeta b. The model's
    volume form f_B + f_FK equals the + form to O(k zeta^2) at any k."""
    hull, nl = wigley
    m = nl.model
    rg = hull.rho * G
    p = m.defaults("parameters")
    for lam, tol in ((50.0 * hull.length, 0.02), (hull.length, None)):
        k = 2 * math.pi / lam
        a = 1.0
        for phase in (0.0, 2.0):            # crest at the origin, and elsewhere
            x = np.zeros(m.nx)
            x[m.index("states", "wave.phase")] = phase
            u = _uvec(m, wave_amplitude=a, wave_omega=math.sqrt(G * k))
            s = np.asarray(nl.strips(x, u, p))
            h, area, b, f_b, f_fk = s[:, 0], s[:, 1], s[:, 3], s[:, 4], s[:, 5]
            zeta = h                                  # Z = theta = 0: h is the elevation
            wet = b > 0
            g_int = f_fk / (rg * k * zeta)            # int int e^{-k z} dA (decay = 1 here)
            f_w = -rg * zeta * (b * np.exp(k * h) - k * g_int)
            chu_plus = -rg * area + rg * zeta * b + f_w
            chu_minus = -rg * area - rg * zeta * b + f_w
            scale = rg * a * b[wet]
            assert np.max(np.abs(chu_plus - (f_b + f_fk))[wet] / scale) < 1.5 * k * a
            if tol is not None:   # long wave: the + form is the hydrostatics of -rho g A
                assert np.max(np.abs(chu_plus + rg * area)[wet] / scale) < tol
                assert np.max(np.abs(chu_minus + rg * area + 2 * rg * zeta * b)[wet]
                              / scale) < tol


def test_froude_krylov_decays_with_depth(wigley):
    """Exponent sign of (12a,b): the model's G = int int e^{-k z} dA (moment series, from the
    Froude-Krylov force of a 1 micron crest at midship) equals a direct integration over
    the offsets (1e-5: trapezoid rule and the 1e-6 m immersion), and F1 = b - k G, the
    contour integral of e^{-k z(y)}, is below the waterline width (pressure decays)."""
    hull, nl = wigley
    m = nl.model
    sec = hull.sections[10]
    assert sec.x == 0.0
    k, a = 2 * math.pi / 40.0, 1e-6
    u = _uvec(m, wave_amplitude=a, wave_omega=math.sqrt(G * k))
    s = np.asarray(nl.strips(np.zeros(m.nx), u, m.defaults("parameters")))[10]
    g_model = s[5] / (hull.rho * G * k * a)
    zz = np.linspace(0.0, sec.draft, 20001)
    yy = np.array([sec.half_breadth(z) for z in zz])
    g_direct = np.trapezoid(2 * yy * np.exp(-k * zz), zz)
    assert g_model == pytest.approx(g_direct, rel=1e-5)
    f1 = sec.beam - k * g_direct
    assert 0.0 < f1 < sec.beam
    assert f1 / sec.beam < math.exp(-k * 0.25 * sec.draft)   # a Wigley section is deep


def test_jacobian_equals_finite_differences(wigley):
    """ode_jac_x and ode_jac_u against central differences at random states in a wave at
    speed (relative error 1e-5 of each row's scale: step 1e-6 relative, O(h^2) truncation and
    round-off ~1e-9 of the row scale)."""
    hull, nl = wigley
    m = nl.model
    rng = np.random.default_rng(7)
    p = m.defaults("parameters")
    for _ in range(3):
        x = np.array([rng.uniform(-1, 1), rng.uniform(-0.05, 0.05), rng.uniform(-0.3, 0.3),
                      rng.uniform(-1, 1), rng.uniform(-0.05, 0.05), rng.uniform(-0.2, 0.2),
                      rng.uniform(0, 6)])
        u = _uvec(m, ship_speed=5.0, wave_amplitude=1.5, wave_omega=0.8, wave_heading=160.0)
        jx = np.asarray(m.ode_jac_x(x, u, p))
        ju = np.asarray(m.ode_jac_u(x, u, p))
        for jac, vec, which in ((jx, x, "x"), (ju, u, "u")):
            fd = np.zeros_like(jac)
            for j in range(len(vec)):
                step = 1e-6 * max(1.0, abs(vec[j]))
                vp, vm = vec.copy(), vec.copy()
                vp[j] += step
                vm[j] -= step
                args_p = (vp, u, p) if which == "x" else (x, vp, p)
                args_m = (vm, u, p) if which == "x" else (x, vm, p)
                fd[:, j] = (np.asarray(m.ode(*args_p)).ravel()
                            - np.asarray(m.ode(*args_m)).ravel()) / (2 * step)
            scale = np.maximum(np.max(np.abs(fd), axis=1, keepdims=True), 1e-12)
            assert np.max(np.abs(jac - fd) / scale) < 1e-5


def _power(nl, x, u, p):
    """dE/dt along the model's own xdot (central differences of the energy function)."""
    m = nl.model
    f = np.asarray(m.ode(x, u, p)).ravel()
    eps = 1e-6 / max(np.linalg.norm(f), 1e-12)
    e = nl.energy
    return (float(e(x + eps * f, u, p)) - float(e(x - eps * f, u, p))) / (2 * eps)


def test_energy_conserved_without_damping_and_excitation(wigley):
    """Calm water, U = 0, radiation and roll damping off: with the energy-conserving
    (Lagrangian) added-mass form, dE/dt = 0 at random states (E kinetic + added-mass kinetic +
    buoyancy potential + weight + roll; relative to the exchanged power |Z' F_hydro| ~ 1e7 W:
    1e-6, the finite-difference error); Chu's momentum form instead loses exactly
    -1/2 sum m'_t w^2 (the impact loss, m'_t = dm'/dt)."""
    hull, nl = wigley
    m = nl.model
    rng = np.random.default_rng(3)
    u = m.defaults("inputs")
    p = m.defaults("parameters")
    for name in ("model.radiation_damping", "model.roll_damping.linear",
                 "model.roll_damping.quadratic"):
        p[m.index("parameters", name)] = 0.0
    p_energy = p.copy()
    p_energy[m.index("parameters", "model.added_mass.energy_form")] = 1.0
    w = nl.tables.weights
    for _ in range(4):
        x = np.array([rng.uniform(-2, 2), rng.uniform(-0.06, 0.06), rng.uniform(-0.4, 0.4),
                      rng.uniform(-1.5, 1.5), rng.uniform(-0.06, 0.06), rng.uniform(-0.2, 0.2),
                      0.0])
        scale = abs(x[3]) * hull.rho * G * hull.hydrostatics.waterplane_area * 2.0
        assert abs(_power(nl, x, u, p_energy)) < 1e-6 * scale
        f = np.asarray(m.ode(x, u, p)).ravel()
        eps = 1e-6
        s_p = np.asarray(nl.strips(x + eps * f, u, p))
        s_m = np.asarray(nl.strips(x - eps * f, u, p))
        s_0 = np.asarray(nl.strips(x, u, p))
        mdot = (s_p[:, 7] - s_m[:, 7]) / (2 * eps)
        c = math.cos(x[1])
        w_rel = x[3] * c - nl.tables.x * x[4]
        loss = -0.5 * np.sum(w * mdot * w_rel**2)
        assert np.max(np.abs(s_0[:, 7])) > 0
        assert _power(nl, x, u, p) == pytest.approx(loss, abs=1e-6 * scale)


def test_bow_emergence_and_slamming_grow_with_wave_amplitude():
    """Head seas lambda = L at 5 m/s on a Wigley hull of draft 4 m: at a = 1 m the forefoot
    stays wet; at a = 2 m it emerges and re-enters above Ochi's threshold every few
    encounters, and the motions are no longer proportional to a (>= 5 % change of the
    heave ratio)."""
    hull = loads_hull(SHALLOW_WIGLEY)
    nl = build_nonlinear(hull, NonlinearOptions(sections_method="lewis", n_coarse=10))
    m = nl.model
    k = 2 * math.pi / hull.length
    w = math.sqrt(G * k)
    speed = 5.0
    we = w + k * speed
    x0 = equilibrium(m)
    out = {}
    for a in (1.0, 2.0):
        ds = simulate(m, 40.0, 0.1, speed=speed, inputs=_regular(a, w, ramp=10.0), x0=x0)
        out[a] = (count_events(ds, m, t_start=15.0), steady_amplitudes(ds, we))
    calm, rough = out[1.0][0], out[2.0][0]
    assert calm.bow_emergences == 0 and calm.slams == 0
    assert rough.bow_emergences >= 3 and rough.slams >= 1
    assert rough.max_reentry_velocity > 0.093 * math.sqrt(G * hull.length)
    ratio = [out[a][1]["motion.heave"][1] / a for a in (1.0, 2.0)]
    assert ratio[1] / ratio[0] > 1.05


def test_hull_girder_bending_in_calm_water(wigley):
    """Calm water at equilibrium: with the default (displacement-like) mass distribution the
    net load and bending moment vanish (1e-6 of rho g V L); with a uniform mass m/L the
    parabolic buoyancy of the Wigley hull (A ~ 1 - (2x/L)^2) hogs it by exactly
    M(0) = rho g V L / 32 (1 %: Simpson over 21 stations) and the moment closes at the bow
    (1 % of M(0))"""
    from seakeep_model.motion.nonlinear.analysis import hull_girder_loads

    hull, nl = wigley
    m = nl.model
    ds = simulate(m, 0.2, 0.1, x0=equilibrium(m))
    scale = hull.rho * G * hull.hydrostatics.volume * hull.length
    x, _, moment = hull_girder_loads(ds, m)
    assert np.max(np.abs(moment)) < 1e-6 * scale
    uniform = np.full(len(x), hull.mass / hull.length)
    x, _, moment = hull_girder_loads(ds, m, uniform)
    mid = int(np.argmin(np.abs(x)))
    assert moment[0, mid] == pytest.approx(scale / 32.0, rel=0.01)
    assert abs(moment[0, -1]) < 0.01 * scale / 32.0


def test_switched_model_selects_linear_or_nonlinear(wigley):
    """combine_with_linear: with model.nonlinear = 0 the switched model's derivatives and
    outputs are the linear model's (nonlinear states frozen), with 1 the nonlinear model's
    (linear states frozen); bit-identical, as the same CasADi expressions are evaluated."""
    from seakeep_model.motion.nonlinear.combine import combine_with_linear
    from seakeep_model.strip import hydro_database
    from seakeep_model.symbolic import build_model

    hull, nl = wigley
    lin = build_model(hydro_database(hull))
    sw = combine_with_linear(lin, nl.model)
    rng = np.random.default_rng(5)
    x = rng.normal(size=sw.nx) * 0.01
    u = sw.defaults("inputs")
    u[sw.index("inputs", "wave.amplitude")] = 1.0
    u[sw.index("inputs", "wave.omega")] = 0.7
    u[sw.index("inputs", "excitation.force.z")] = 1e5
    p = sw.defaults("parameters")
    nxl = lin.nx

    def sub(model, vec, group):
        return np.array([vec[sw.index(group, v.name)] for v in getattr(model, group)])

    for flag, model, xs in ((0.0, lin, x[:nxl]), (1.0, nl.model, x[nxl:])):
        p[sw.index("parameters", "model.nonlinear")] = flag
        f = np.asarray(sw.ode(x, u, p)).ravel()
        want = np.asarray(model.ode(xs, sub(model, u, "inputs"),
                                    sub(model, p, "parameters"))).ravel()
        got, frozen = (f[:nxl], f[nxl:]) if flag == 0 else (f[nxl:], f[:nxl])
        assert np.array_equal(got, want) and not np.any(frozen)
        y = np.asarray(sw.out(x, u, p)).ravel()
        y_want = np.asarray(model.out(xs, sub(model, u, "inputs"),
                                      sub(model, p, "parameters"))).ravel()
        for k, v in enumerate(model.outputs):
            assert y[sw.index("outputs", v.name)] == y_want[k]
