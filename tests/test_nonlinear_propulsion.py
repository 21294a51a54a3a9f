"""Thrust and profile drag of the nonlinear heave-pitch model (Chu 1963 (22)-(25)).

Notes: shared/reference/nonlinear_heave_pitch_and_roll_periods.md B.4.6, B.4.7, audit B.12.
Each sign is settled by the trim or sinkage it causes on the Wigley hull (L = 100 m,
B = 10 m, T = 6.25 m, G 2 m below the waterline, centreplane 100 m x 6.25 m).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from seakeep_model.hull import load_hull
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear
from seakeep_model.motion.nonlinear.analysis import equilibrium
from seakeep_model.motion.nonlinear.propulsion import (
    PROPULSION_OUTPUTS,
    propulsion_geometry,
    propulsion_terms,
)

G = 9.81


@pytest.fixture(scope="module")
def wigley():
    """The model without the irregular-sea station inputs (wave_basis = 0: thrust and drag do
    not read them, and the build is 3x faster; with the energy-form switch for the power
    test), and the same without propulsion."""
    hull = load_hull("wigley")
    nl = build_nonlinear(hull, NonlinearOptions(sections_method="lewis", wave_basis=0,
                                                energy_form=True))
    bare = build_nonlinear(hull, NonlinearOptions(sections_method="lewis", tables=nl.tables,
                                                  wave_basis=0, propulsion=False,
                                                  energy_form=True))
    return hull, nl, bare


def _vec(model, group, values):
    v = model.defaults(group)
    for k, val in values.items():
        v[model.index(group, k)] = val
    return v


def _out(model, x, u, p, name):
    return float(np.asarray(model.out(x, u, p)).ravel()[model.index("outputs", name)])


def test_options_off_leave_the_model_unchanged(wigley):
    """With the default parameters (thrust and drag off) the ode, its Jacobian and every
    output of the model are bitwise those of the model built without propulsion, at random
    states in a wave at speed; the propulsion outputs are exactly 0."""
    _, nl, bare = wigley
    m, m0 = nl.model, bare.model
    names0 = [v.name for v in m0.parameters]
    assert [v.name for v in m.parameters][:len(names0)] == names0
    p, p0 = m.defaults("parameters"), m0.defaults("parameters")
    rng = np.random.default_rng(11)
    for _ in range(3):
        x = np.array([rng.uniform(-1, 1), rng.uniform(-0.05, 0.05), rng.uniform(-0.3, 0.3),
                      rng.uniform(-1, 1), rng.uniform(-0.05, 0.05), rng.uniform(-0.2, 0.2),
                      rng.uniform(0, 6)])
        u = _vec(m, "inputs", {"ship.speed": 6.0, "wave.amplitude": 2.0, "wave.omega": 0.7,
                               "wave.heading": 170.0})
        assert np.array_equal(np.asarray(m.ode(x, u, p)), np.asarray(m0.ode(x, u, p0)))
        assert np.array_equal(np.asarray(m.ode_jac_x(x, u, p)),
                              np.asarray(m0.ode_jac_x(x, u, p0)))
        y, y0 = np.asarray(m.out(x, u, p)).ravel(), np.asarray(m0.out(x, u, p0)).ravel()
        for k, v in enumerate(m0.outputs):
            assert y[m.index("outputs", v.name)] == y0[k]
        for name, *_ in PROPULSION_OUTPUTS:
            assert y[m.index("outputs", name)] == 0.0


def test_thrust_below_g_trims_the_bow_up(wigley):
    """Zero speed (no Munk moment), thrust 1 MN on a line z_T = 1.75 m below G: the trim
    change is T z_T / C55 = +5.2e-4 rad (bow up: Chu's M_T = +T z_T, audit B.12), and it
    reverses with the lever. Tolerance 1e-3: the tables' C55 (b = Q'' of a cubic spline)
    against the exact hydrostatics and second-order trim terms (measured 3e-5)."""
    hull, nl, _ = wigley
    m = nl.model
    c55 = hull.hydrostatics.c55
    thrust, lever = 1.0e6, 1.75
    for sign in (1.0, -1.0):
        x = equilibrium(m, params={"model.thrust.on": 1.0, "model.thrust.hold_drag": 0.0,
                                   "model.thrust.force": thrust,
                                   "model.thrust.lever": sign * lever})
        assert x[1] == pytest.approx(sign * thrust * lever / c55, rel=1e-3)


def test_thrust_lifts_a_bow_up_ship(wigley):
    """Zero speed, an external moment trims the ship 0.02 rad bow up; a thrust of 1 MN along
    the body x axis through G (z_T = 0) then raises it by T sin(theta) / C33 = 3.0 mm
    (F_T = -T sin(theta), + down: the body x axis of a bow-up ship points upward, audit
    B.12). Tolerance 2 %: the waterplane of the trimmed hull differs from the design one at
    second order in theta (measured 0.25 % in all), and the moment of the lift about O
    (T sin(theta)^2 z_G, 1e-5 of the trimming moment) changes the trim by < 1e-4."""
    hull, nl, _ = wigley
    m = nl.model
    hs = hull.hydrostatics
    trim = {"force.external.m": 0.02 * hs.c55}
    thrust = 1.0e6
    x_off = equilibrium(m, trim)
    x_on = equilibrium(m, trim, {"model.thrust.on": 1.0, "model.thrust.hold_drag": 0.0,
                                 "model.thrust.force": thrust, "model.thrust.lever": 0.0})
    assert x_off[1] > 0.019
    lift = x_on[0] - x_off[0]
    assert lift < 0
    assert lift == pytest.approx(-thrust * math.sin(x_on[1]) / hs.c33, rel=2e-2)
    assert x_on[1] == pytest.approx(x_off[1], rel=1e-4)


def test_hold_thrust_is_the_calm_water_drag(wigley):
    """At the design waterline in calm water the held thrust equals the profile drag
    C_D A_0 1/2 rho U|U| (Chu (22), A_0 = 625 m^2; exact: the same quadrature), with the
    default C_D = C_T S / A_0 (C_T = 3e-3, S = Wigley wetted surface ~ 1484 m^2: L (1.7 T
    + C_B B) = 1504 m^2 by Denny-Mumford, 2 %); astern thrust and drag (+ aft) reverse."""
    hull, nl, _ = wigley
    m = nl.model
    p = _vec(m, "parameters", {"model.thrust.on": 1.0, "model.drag.on": 1.0})
    cd = p[m.index("parameters", "model.drag.coefficient")]
    area = hull.length * hull.draft
    assert nl.info["propulsion"]["centreplane_area"] == pytest.approx(area, rel=1e-12)
    c_b = hull.hydrostatics.volume / (hull.length * hull.beam * hull.draft)
    s_dm = hull.length * (1.7 * hull.draft + c_b * hull.beam)
    assert nl.info["propulsion"]["wetted_surface"] == pytest.approx(s_dm, rel=3e-2)
    assert cd == pytest.approx(3e-3 * nl.info["propulsion"]["wetted_surface"] / area)
    x = np.zeros(m.nx)
    for speed in (5.0, -5.0):
        u = _vec(m, "inputs", {"ship.speed": speed})
        expected = cd * area * 0.5 * hull.rho * speed * abs(speed)
        assert _out(m, x, u, p, "propulsion.thrust") == pytest.approx(expected, rel=1e-12)
        assert _out(m, x, u, p, "propulsion.drag") == pytest.approx(expected, rel=1e-12)


def test_drag_below_g_trims_the_bow_down_and_reverses_with_the_lever(wigley):
    """The drag of the wetted centreplane acts at its centroid T/2 = 3.125 m, 1.125 m below
    G: M_D = -C_D q A_0 (T/2 - z_G) (Chu (25a)), bow down. At 5 m/s (Fn 0.16) in calm water
    the trim change from switching the drag on equals that of the same moment applied
    externally (rel 1e-3: M_D changes with the sinkage/trim it causes, ~ 1e-5) and is
    M_D / C55 to 2 % (the Munk moment U^2 s0 lowers the pitch stiffness by 0.7 %, the
    speed-dependent heave-pitch coupling of the damping adds a little). With G 4.5 m below
    the waterline (below the centroid) the moment is bow up (propulsion_terms on the same
    geometry)."""
    hull, nl, _ = wigley
    m = nl.model
    speed = 5.0
    q = 0.5 * hull.rho * speed**2
    p_on = {"model.drag.on": 1.0}
    cd = m.defaults("parameters")[m.index("parameters", "model.drag.coefficient")]
    area = hull.length * hull.draft
    m_d = -cd * q * area * (hull.draft / 2 - hull.cog[2])
    u = {"ship.speed": speed}
    x_off = equilibrium(m, u)
    x_on = equilibrium(m, u, p_on)
    x_ext = equilibrium(m, {**u, "force.external.m": m_d})
    assert _out(m, np.zeros(m.nx), _vec(m, "inputs", u), _vec(m, "parameters", p_on),
                "load.drag.m") == pytest.approx(m_d, rel=1e-12)
    d_theta = x_on[1] - x_off[1]
    assert d_theta < 0
    assert d_theta == pytest.approx(x_ext[1] - x_off[1], rel=1e-3)
    assert d_theta == pytest.approx(m_d / hull.hydrostatics.c55, rel=2e-2)
    # the lever reverses: G below the centroid of the wetted centreplane
    geom = propulsion_geometry(hull, nl.tables)
    h0 = [0.0] * len(geom.x)
    pars = {"model.drag.on": 1.0, "model.drag.coefficient": cd, "model.thrust.on": 0.0,
            "model.thrust.hold_drag": 1.0, "model.thrust.force": 0.0, "model.thrust.lever": 0.0}
    for z_g in (2.0, 4.5):
        g2 = dataclasses.replace(geom, z_g=z_g)
        terms = propulsion_terms(g2, h0, 0.0, speed, pars, hull.rho)
        expected = -cd * q * area * (hull.draft / 2 - z_g)
        assert float(terms["moment_drag"]) == pytest.approx(expected, rel=1e-12)
        assert float(terms["force_z"]) == 0.0
    assert expected > 0


def test_thrust_and_drag_at_speed_give_the_first_order_trim(wigley):
    """Both on, held thrust, default C_D and thrust line (0.6 T below the waterline, z_T =
    1.75 m): Delta theta = (T z_T + M_D) / C55 = (99.8 - 65.0) kN m / C55 = +1.04e-5 rad at
    5 m/s, to 2 % (Munk moment and heave-pitch coupling at speed, as above). Trim and
    sinkage change equal those of the equivalent external moment and vertical force
    -T sin(theta) (0.6 N, but 1 % of the sinkage change, which comes from the speed coupling
    of heave and pitch): rel 1e-3, the change of M_D with the sinkage/trim (~ 1e-5)."""
    hull, nl, _ = wigley
    m = nl.model
    speed = 5.0
    q = 0.5 * hull.rho * speed**2
    p = m.defaults("parameters")
    cd = p[m.index("parameters", "model.drag.coefficient")]
    z_t = p[m.index("parameters", "model.thrust.lever")]
    assert z_t == pytest.approx(0.6 * hull.draft - hull.cog[2])
    area = hull.length * hull.draft
    thrust = cd * q * area
    moment = thrust * z_t - thrust * (hull.draft / 2 - hull.cog[2])
    u = {"ship.speed": speed}
    x_off = equilibrium(m, u)
    x_on = equilibrium(m, u, {"model.thrust.on": 1.0, "model.drag.on": 1.0})
    x_ext = equilibrium(m, {**u, "force.external.m": moment,
                            "force.external.z": -thrust * math.sin(x_on[1])})
    assert x_on[1] - x_off[1] == pytest.approx(moment / hull.hydrostatics.c55, rel=2e-2)
    assert x_on[:2] - x_off[:2] == pytest.approx(x_ext[:2] - x_off[:2], rel=1e-3)


def test_jacobian_equals_finite_differences_with_the_options_on(wigley):
    """ode_jac_x and the ship.speed column of ode_jac_u (the only input thrust and drag
    depend on) with thrust (held) and drag on, large C_D so that the terms matter, at random
    states in a wave at speed: central differences (relative 1e-5 of each row's scale as in
    test_nonlinear_heave_pitch: step 1e-6 relative, O(h^2) truncation)."""
    _, nl, _ = wigley
    m = nl.model
    p = _vec(m, "parameters", {"model.thrust.on": 1.0, "model.drag.on": 1.0,
                               "model.drag.coefficient": 0.2})
    rng = np.random.default_rng(5)
    for _ in range(3):
        x = np.array([rng.uniform(-1, 1), rng.uniform(-0.05, 0.05), rng.uniform(-0.3, 0.3),
                      rng.uniform(-1, 1), rng.uniform(-0.05, 0.05), rng.uniform(-0.2, 0.2),
                      rng.uniform(0, 6)])
        u = _vec(m, "inputs", {"ship.speed": 6.0, "wave.amplitude": 1.5, "wave.omega": 0.8,
                               "wave.heading": 160.0})
        i_u = m.index("inputs", "ship.speed")
        jx = np.asarray(m.ode_jac_x(x, u, p))
        ju = np.asarray(m.ode_jac_u(x, u, p))[:, [i_u]]
        for jac, vec, which, cols in ((jx, x, "x", range(len(x))), (ju, u, "u", [i_u])):
            fd = np.zeros_like(jac)
            for col, j in enumerate(cols):
                step = 1e-6 * max(1.0, abs(vec[j]))
                vp, vm = vec.copy(), vec.copy()
                vp[j] += step
                vm[j] -= step
                fp = m.ode(vp, u, p) if which == "x" else m.ode(x, vp, p)
                fm = m.ode(vm, u, p) if which == "x" else m.ode(x, vm, p)
                fd[:, col] = (np.asarray(fp).ravel() - np.asarray(fm).ravel()) / (2 * step)
            scale = np.maximum(np.max(np.abs(fd), axis=1, keepdims=True), 1e-12)
            assert np.max(np.abs(jac - fd) / scale) < 1e-5


def test_energy_rate_is_the_thrust_power(wigley):
    """Calm water, U = 0, damping off, energy-conserving added-mass form, a fixed thrust of
    1 MN on a line 1.75 m below G: dE/dt = Q_Z Z' + Q_theta theta' with Q_Z = -T sin(theta),
    Q_theta = T z_T + T sin(theta) X_G (a follower force: not conservative). Tolerance 1e-6
    of the exchanged power, as the energy test of test_nonlinear_heave_pitch; the thrust
    power itself is ~ 1e4-1e5 W, well above it."""
    hull, nl, _ = wigley
    m = nl.model
    thrust, z_t = 1.0e6, 1.75
    p = _vec(m, "parameters", {"model.radiation_damping": 0.0,
                               "model.roll_damping.linear": 0.0,
                               "model.roll_damping.quadratic": 0.0,
                               "model.added_mass.energy_form": 1.0,
                               "model.thrust.on": 1.0, "model.thrust.hold_drag": 0.0,
                               "model.thrust.force": thrust, "model.thrust.lever": z_t})
    u = m.defaults("inputs")
    xg, zg = hull.cog[0], hull.cog[2]
    rng = np.random.default_rng(3)
    for _ in range(3):
        x = np.array([rng.uniform(-2, 2), rng.uniform(-0.06, 0.06), rng.uniform(-0.4, 0.4),
                      rng.uniform(-1.5, 1.5), rng.uniform(-0.06, 0.06), rng.uniform(-0.2, 0.2),
                      0.0])
        f = np.asarray(m.ode(x, u, p)).ravel()
        eps = 1e-6 / np.linalg.norm(f)
        power = (float(nl.energy(x + eps * f, u, p)) - float(nl.energy(x - eps * f, u, p))) \
            / (2 * eps)
        th = x[1]
        q_z = -thrust * math.sin(th)
        q_t = thrust * z_t + thrust * math.sin(th) * (xg * math.cos(th) + zg * math.sin(th))
        expected = q_z * x[3] + q_t * x[4]
        scale = abs(x[3]) * hull.rho * G * hull.hydrostatics.waterplane_area * 2.0
        assert abs(expected) > 1e3
        assert power == pytest.approx(expected, abs=1e-6 * scale)


def test_drag_of_a_sunk_and_trimmed_centreplane(wigley):
    """Heave 0.8 m down, trim 0.03 rad bow up, calm water at 6 m/s: the wetted centreplane of
    the Wigley hull is the trapezoid of local depth l(x) = T + (Z - x sin(theta)) /
    cos(theta) (keel to the surface along body z); the drag output is C_D q int l dx and the
    moment is -C_D q int l [(T - l/2 - z_G) cos(theta) - x sin(theta)] dx (Chu (25a) about G,
    the lever the vertical distance below G), by adaptive quadrature of the continuous
    profile (the stations' Simpson rule is exact for these quadratics in x: rel 1e-10).
    The moment stays bow down but is 22 % smaller than at the design waterline: sinking
    0.8 m moves the wetted centroid (midway between surface and keel) 0.4 m up towards G
    (-27 %), the bow-up trim adds 5 % (the deeper stern)."""
    from scipy.integrate import quad

    hull, nl, _ = wigley
    m = nl.model
    speed, heave, trim = 6.0, 0.8, 0.03
    p = _vec(m, "parameters", {"model.drag.on": 1.0})
    cd = p[m.index("parameters", "model.drag.coefficient")]
    u = _vec(m, "inputs", {"ship.speed": speed})
    x = np.zeros(m.nx)
    x[0], x[1] = heave, trim
    q = 0.5 * hull.rho * speed**2
    c, s = math.cos(trim), math.sin(trim)
    t, z_g, half = hull.draft, hull.cog[2], hull.length / 2

    def depth(xx):
        return t + (heave - xx * s) / c

    drag = cd * q * quad(depth, -half, half)[0]
    moment = -cd * q * quad(lambda xx: depth(xx) * ((t - depth(xx) / 2 - z_g) * c - xx * s),
                            -half, half)[0]
    assert _out(m, x, u, p, "propulsion.drag") == pytest.approx(drag, rel=1e-10)
    assert _out(m, x, u, p, "load.drag.m") == pytest.approx(moment, rel=1e-10)
    even_keel = -cd * q * hull.length * t * (t / 2 - z_g)
    assert moment / even_keel == pytest.approx(0.78, abs=0.01)


def test_default_drag_coefficient_of_a_box():
    """Box barge L = 60 m, B = 12 m, T = 3 m: wetted surface (bottom and sides, girth of the
    offsets) L (B + 2T) = 1080 m^2 and centreplane L T = 180 m^2 exactly (Simpson of
    constants), so C_D = 3e-3 x 1080 / 180 = 0.018; thrust line 0.6 T - z_G below G."""
    from types import SimpleNamespace

    from seakeep_model.strip.ship import station_weights

    hull = load_hull("box")
    secs = hull.sections
    x = np.array([s.x for s in secs])
    stations = SimpleNamespace(x=x, weights=station_weights(x),
                               draft=np.array([max(float(s.z[0]), 0.0) for s in secs]),
                               deck=np.array([-float(s.z[-1]) for s in secs]))
    geom = propulsion_geometry(hull, stations)
    length, beam, draft = hull.length, hull.beam, hull.draft
    assert geom.wetted_surface == pytest.approx(length * (beam + 2 * draft), rel=1e-12)
    assert geom.area0 == pytest.approx(length * draft, rel=1e-12)
    assert geom.drag_coefficient == pytest.approx(3e-3 * (beam + 2 * draft) / draft, rel=1e-12)
    assert geom.thrust_lever == pytest.approx(0.6 * draft - hull.cog[2], rel=1e-12)
