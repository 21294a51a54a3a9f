"""The CasADi model: layout, Jacobians, actuators, loads, frequency-domain consistency."""

import numpy as np
import pytest

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.timedomain import harmonic_response
from seakeep_model.strip.database import DOF_NAMES
from seakeep_model.symbolic import (
    FinOptions,
    ModelOptions,
    RudderOptions,
    build_model,
    speed_terms,
)
from seakeep_model.symbolic.synthetic import synthetic_database

FINS = FinOptions(area=2.0, lift_slope=3.0, lever=8.0, max_angle=np.radians(25.0))
RUDDER = RudderOptions(area=10.0, lift_slope=3.0, x=-48.0, z=4.0, max_angle=np.radians(35.0))
POINTS = {"bow": (45.0, 2.0, -5.0)}


@pytest.fixture(scope="module")
def db():
    return synthetic_database()


@pytest.fixture(scope="module")
def model(db):
    return build_model(db, ModelOptions(fins=FINS, rudder=RUDDER, points=POINTS))


@pytest.fixture(scope="module")
def exact_model(db):
    # tight fit tolerance: the synthetic kernels are exact rationals, so the fits are exact
    return build_model(db, ModelOptions(fit_tol=1e-7))


def _u(model, **values):
    u = model.defaults("inputs")
    for key, val in values.items():
        u[model.index("inputs", key.replace("__", "."))] = val
    return u


def _y(model, x, u, p, name):
    return float(np.asarray(model.out(x, u, p)).ravel()[model.index("outputs", name)])


def test_layout_names_and_sizes(model):
    names = [v.name for v in model.states]
    assert names[:12] == [f"motion.{d}" for d in DOF_NAMES] + [f"velocity.{d}" for d in
                                                               DOF_NAMES]
    assert model.nx == (12 + model.radiation.n_states + model.speed.n_states(1)
                        + model.speed.n_states(2))
    blocks = model.info["state_blocks"]
    assert blocks["radiation_u2"][1] == model.nx
    inputs = [v.name for v in model.inputs]
    assert inputs[:9] == ["ship.speed", "fin.angle", "rudder.angle"] + [
        f"force.external.{n}" for n in "xyzkmn"]
    assert inputs[9:15] == ["excitation.force.x", "excitation.force.y", "excitation.force.z",
                            "excitation.moment.k", "excitation.moment.m",
                            "excitation.moment.n"]
    assert inputs[15:] == ["wave.elevation.bow"]
    assert {v.causality for v in model.inputs[:9]} == {"input"}
    assert {v.causality for v in model.inputs[9:]} == {"internal"}
    outs = [v.name for v in model.outputs]
    for group in ("motion", "velocity", "acceleration"):
        assert [f"{group}.{d}" for d in DOF_NAMES] == [o for o in outs if
                                                       o.startswith(group + ".")]
    assert "point.bow.relative_motion" in outs and "load.moment.k" in outs
    assert all(v.causality == "parameter" for v in model.parameters)
    assert len({v.name for v in model.parameters}) == model.np
    for f in (model.ode, model.ode_jac_x, model.ode_jac_u, model.out, model.out_jac_x,
              model.out_jac_u):
        assert f.n_in() == 3


def test_calm_water_at_rest_is_an_equilibrium(model):
    xdot = np.asarray(model.ode(np.zeros(model.nx), _u(model, ship__speed=7.0),
                                model.defaults("parameters"))).ravel()
    assert np.all(xdot == 0.0)


def test_jacobians_equal_finite_differences(model):
    rng = np.random.default_rng(3)
    x = rng.normal(size=model.nx) * 0.1
    u = model.defaults("inputs") + rng.normal(size=model.nu) * 1e5
    u[model.index("inputs", "ship.speed")] = 6.0
    u[model.index("inputs", "fin.angle")] = 0.1  # inside the clip: differentiable
    u[model.index("inputs", "rudder.angle")] = -0.2
    p = model.defaults("parameters")
    p[model.index("parameters", "model.roll_damping.quadratic")] = 1e8
    p[model.index("parameters", "model.spring.period_s")] = 100.0
    for fun, jac_x, jac_u in ((model.ode, model.ode_jac_x, model.ode_jac_u),
                              (model.out, model.out_jac_x, model.out_jac_u)):
        for vec, jac in ((x, jac_x), (u, jac_u)):
            analytic = np.asarray(jac(x, u, p))
            fd = np.zeros_like(analytic)
            for k in range(len(vec)):
                h = 1e-4 * max(1.0, abs(vec[k]))
                vp, vm = vec.copy(), vec.copy()
                vp[k] += h
                vm[k] -= h
                args_p = (vp, u) if vec is x else (x, vp)
                args_m = (vm, u) if vec is x else (x, vm)
                fd[:, k] = (np.asarray(fun(*args_p, p)).ravel()
                            - np.asarray(fun(*args_m, p)).ravel()) / (2 * h)
            scale = np.max(np.abs(analytic), axis=1, keepdims=True) + 1e-30
            # central differences, h = 1e-4: truncation ~h^2 (only the speed and the quadratic
            # damping are nonlinear), round-off ~eps |f| / h -> 1e-6 of the row scale
            np.testing.assert_allclose(fd / scale, analytic / scale, atol=1e-6)


def test_fins_give_positive_roll_moment_scaling_with_speed_squared(model):
    x = np.zeros(model.nx)
    p = model.defaults("parameters")
    rho = 1025.0
    angle = np.radians(10.0)
    k5 = _y(model, x, _u(model, ship__speed=5.0, fin__angle=angle), p, "fin.roll_moment")
    k10 = _y(model, x, _u(model, ship__speed=10.0, fin__angle=angle), p, "fin.roll_moment")
    # K = 2 * 0.5 rho U^2 A CL_alpha angle * lever, exactly
    assert k10 == pytest.approx(2 * 0.5 * rho * 100.0 * 2.0 * 3.0 * angle * 8.0, rel=1e-12)
    assert k10 == pytest.approx(4.0 * k5, rel=1e-12)
    # positive fin angle -> positive (starboard-down) roll acceleration from rest
    acc = np.asarray(model.ode(x, _u(model, ship__speed=10.0, fin__angle=angle), p)).ravel()
    assert acc[6 + 3] > 0
    # hard clip at the maximum angle
    k_sat = _y(model, x, _u(model, ship__speed=10.0, fin__angle=1.0), p, "fin.roll_moment")
    k_max = _y(model, x, _u(model, ship__speed=10.0, fin__angle=np.radians(25.0)), p,
               "fin.roll_moment")
    assert k_sat == k_max
    # no flow, no lift
    assert _y(model, x, _u(model, ship__speed=0.0, fin__angle=angle), p, "fin.roll_moment") == 0


def test_rudder_force_and_moments(model):
    x = np.zeros(model.nx)
    p = model.defaults("parameters")
    u = _u(model, ship__speed=8.0, rudder__angle=np.radians(5.0))
    y_force = _y(model, x, u, p, "rudder.sway_force")
    assert y_force == pytest.approx(0.5 * 1025.0 * 64.0 * 10.0 * 3.0 * np.radians(5.0))
    # the equations see the rudder as [0, Y, 0, -z Y, 0, x Y] (r x F at (x, 0, z)): with
    # x < 0 (aft) and z > 0 (below the waterline) a positive angle turns the bow to port and
    # heels to port
    acc = np.asarray(model.ode(x, u, p)).ravel()[6:12]
    load_free = np.linalg.solve(_mass(model, u, p), np.array([0, y_force, 0, -4.0 * y_force,
                                                              0, -48.0 * y_force]))
    np.testing.assert_allclose(acc, load_free, rtol=1e-10, atol=1e-14)


def _mass(model, u, p):
    """M + A_inf(U) recovered from the model: d nu'/d (external force) = (M + A_inf)^-1."""
    ju = np.asarray(model.ode_jac_u(np.zeros(model.nx), u, p))
    cols = [model.index("inputs", f"force.external.{n}") for n in "xyzkmn"]
    return np.linalg.inv(ju[6:12, cols])


def test_mass_matrix_is_rigid_body_plus_infinite_frequency_added_mass(model, db):
    u = _u(model, ship__speed=0.0)
    np.testing.assert_allclose(_mass(model, u, model.defaults("parameters")),
                               db.mass_matrix + db.added_mass_inf[0], rtol=1e-9,
                               atol=1e-6 * np.max(np.abs(db.mass_matrix)))


def test_load_balances_newtons_law(model, db):
    rng = np.random.default_rng(5)
    x = rng.normal(size=model.nx) * 0.1
    u = model.defaults("inputs") + rng.normal(size=model.nu) * 1e5
    u[model.index("inputs", "ship.speed")] = 4.0
    u[model.index("inputs", "fin.angle")] = 0.05
    p = model.defaults("parameters")
    y = np.asarray(model.out(x, u, p)).ravel()
    acc = y[[model.index("outputs", f"acceleration.{d}") for d in DOF_NAMES]]
    load = y[[model.index("outputs", n) for n in ("load.force.x", "load.force.y",
                                                  "load.force.z", "load.moment.k",
                                                  "load.moment.m", "load.moment.n")]]
    ext = u[[model.index("inputs", f"force.external.{n}") for n in "xyzkmn"]]
    fin = y[model.index("outputs", "fin.roll_moment")]
    rud = y[model.index("outputs", "rudder.sway_force")]
    act = np.array([0, rud, 0, fin - 4.0 * rud, 0, -48.0 * rud])
    lhs = db.mass_matrix @ acc
    np.testing.assert_allclose(lhs, load + ext + act, rtol=1e-9, atol=1e-9 * np.max(abs(lhs)))


def test_point_outputs_follow_rigid_body_kinematics(model):
    x = np.zeros(model.nx)
    x[2], x[3], x[4] = 0.3, 0.02, -0.01  # heave, roll, pitch
    u = _u(model, wave__elevation__bow=0.7)
    p = model.defaults("parameters")
    z_bow = 0.3 + 2.0 * 0.02 - 45.0 * (-0.01)
    assert _y(model, x, u, p, "point.bow.displacement") == pytest.approx(z_bow)
    assert _y(model, x, u, p, "point.bow.relative_motion") == pytest.approx(0.7 + z_bow)


def test_linear_model_reproduces_the_frequency_domain_solution_at_zero_speed(exact_model, db):
    # (sI - J)^-1 Bu X from the model's Jacobians equals the database's harmonic solution:
    # the kernels are exact rationals, so only the radiation-fit round-off separates them
    model = exact_model
    x0 = np.zeros(model.nx)
    u = _u(model, ship__speed=0.0)
    p = model.defaults("parameters")
    jx = np.asarray(model.ode_jac_x(x0, u, p))
    ju = np.asarray(model.ode_jac_u(x0, u, p))
    exc_cols = [model.index("inputs", f"excitation.{n}") for n in
                ("force.x", "force.y", "force.z", "moment.k", "moment.m", "moment.n")]
    # frequencies on the database grid, so that harmonic_response does not interpolate
    for k, mu in ((30, 180.0), (40, 150.0), (50, 90.0)):
        w = db.omega_e[k]
        force = model.excitation.interpolate([w], [mu], 0.0)[0]
        xs = np.linalg.solve(1j * w * np.eye(model.nx) - jx, ju[:, exc_cols] @ force)[:6]
        ref = harmonic_response(db, w, force)
        np.testing.assert_allclose(xs, ref, rtol=1e-5, atol=1e-9 * np.max(np.abs(ref)))


def test_high_frequency_speed_terms_of_stf_form(db):
    sp = speed_terms(db)
    # STF A55 = A55^0 + U^2/w^2 A33^0  ->  C_2,inf(4, 4) = -A33^0(w_max): the Munk moment
    assert sp["C_inf"][2, 4, 4] == pytest.approx(-db.added_mass[0, -1, 2, 2])
    # STF B35 = B35^0 + U A33^0  ->  B_1,inf(2, 4) = A33^0(w_max)
    assert sp["B_inf"][1, 2, 4] == pytest.approx(db.added_mass[0, -1, 2, 2])
    assert sp["C_inf"][1, 2, 4] == pytest.approx(db.damping[0, -1, 2, 2])
    assert np.all(sp["B_inf"][0] == 0)


def test_fitted_speed_terms_recover_the_stf_structure(exact_model, db):
    spd = exact_model.speed
    a33 = db.added_mass_inf[0, 2, 2]
    # G_1,35 = A33,inf s + K33(s): damping A33,inf, no stiffness, memory = the heave kernel
    assert spd.damping[1, 2, 4] == pytest.approx(a33, rel=1e-6)
    assert abs(spd.stiffness[1, 2, 4]) < 1e-6 * a33
    # G_2,55 = -A33,inf - K33(s)/s: the Munk stiffness -A33,inf
    assert spd.stiffness[2, 4, 4] == pytest.approx(-a33, rel=1e-6)
    assert all(f.error < 1e-6 for f in spd.fits)


def test_linear_model_reproduces_the_frequency_domain_solution_at_speed(exact_model, db):
    model = exact_model
    speed = 5.0
    u = _u(model, ship__speed=speed)
    p = model.defaults("parameters")
    jx = np.asarray(model.ode_jac_x(np.zeros(model.nx), u, p))
    ju = np.asarray(model.ode_jac_u(np.zeros(model.nx), u, p))
    cols = [model.index("inputs", f"excitation.{n}") for n in
            ("force.x", "force.y", "force.z", "moment.k", "moment.m", "moment.n")]
    for k, mu in ((35, 180.0), (45, 135.0)):
        w = db.omega_e[k]  # treated as the encounter frequency; force from the table at w
        force = model.excitation.interpolate([w], [mu], speed)[0]
        xs = np.linalg.solve(1j * w * np.eye(model.nx) - jx, ju[:, cols] @ force)[:6]
        ref = harmonic_response(db, w, force, speed=speed)
        # exact fits (1e-7): the time-domain model equals A(w, U), B(w, U) of the database
        np.testing.assert_allclose(xs, ref, rtol=1e-5, atol=1e-9 * np.max(np.abs(ref)))


def test_spring_makes_the_model_stable_at_speed(exact_model):
    model = exact_model
    u = _u(model, ship__speed=10.0)
    p = model.defaults("parameters")
    lam_free = np.linalg.eigvals(np.asarray(model.ode_jac_x(np.zeros(model.nx), u, p)))
    # strip theory at speed: the Munk yaw moment makes sway-yaw directionally unstable
    assert lam_free.real.max() > 1e-3
    p[model.index("parameters", "model.spring.period_s")] = 100.0
    lam = np.linalg.eigvals(np.asarray(model.ode_jac_x(np.zeros(model.nx), u, p)))
    assert lam.real.max() < 0.0


def test_bad_options_are_clear_errors(db):
    with pytest.raises(SeakeepError, match="point"):
        build_model(db, ModelOptions(points={"bad name": (0.0, 0.0, 0.0)}))
    with pytest.raises(SeakeepError, match="fins"):
        build_model(db, ModelOptions(fins=FinOptions(-1.0, 3.0, 8.0, 0.4)))


def test_high_frequency_speed_option_has_no_speed_states(db):
    m = build_model(db, ModelOptions(speed_terms="high-frequency"))
    assert m.speed is None
    assert m.nx == 12 + m.radiation.n_states
    np.testing.assert_allclose(np.array(m.info["speed_terms"]["C_inf"]),
                               speed_terms(db)["C_inf"])
    with pytest.raises(SeakeepError, match="speed_terms"):
        build_model(db, ModelOptions(speed_terms="exact"))


def test_options_from_hull_take_fins_rudder_points():
    from types import SimpleNamespace

    fin = SimpleNamespace(area=1.5, lift_slope=3.2, position=np.array([10.0, 3.0, 4.0]),
                          max_angle=0.4)
    rudder = SimpleNamespace(area=8.0, lift_slope=2.9, position=np.array([-48.0, 0.0, 4.5]),
                             max_angle=0.6)
    hull = SimpleNamespace(fins=fin, rudder=rudder, points={"bow": np.array([50.0, 0, -3])},
                           depth=200.0)
    opt = ModelOptions.from_hull(hull, speed=3.0)
    assert opt.fins.lever == pytest.approx(5.0)  # hypot(3, 4): the radial lever
    assert (opt.rudder.x, opt.rudder.z) == (-48.0, 4.5)
    assert opt.points == {"bow": (50.0, 0.0, -3.0)} and opt.speed == 3.0 and opt.depth == 200
