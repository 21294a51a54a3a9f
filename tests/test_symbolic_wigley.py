"""The symbolic model of a real strip-theory database (built-in Wigley hull): its linear
response equals strip theory's frequency-domain solution of the same database."""

import numpy as np
import pytest

from seakeep_model.motion.timedomain import harmonic_response
from seakeep_model.symbolic import ModelOptions, build_model


@pytest.fixture(scope="module")
def wigley():
    from seakeep_model.hull import load_hull
    from seakeep_model.strip.build import hydro_database

    hull = load_hull("wigley")
    db = hydro_database(hull)
    return db, build_model(db, ModelOptions.from_hull(hull))


def _worst(model, db, speed, heading, dofs):
    u = model.defaults("inputs")
    u[model.index("inputs", "ship.speed")] = speed
    p = model.defaults("parameters")
    jx = np.asarray(model.ode_jac_x(np.zeros(model.nx), u, p))
    ju = np.asarray(model.ode_jac_u(np.zeros(model.nx), u, p))
    cols = [model.index("inputs", f"excitation.{n}") for n in
            ("force.x", "force.y", "force.z", "moment.k", "moment.m", "moment.n")]
    worst = dict.fromkeys(dofs, 0.0)
    for w in np.linspace(0.4, 1.6, 13):
        w_e = w - w * w / db.g * speed * np.cos(np.radians(heading))
        if not db.omega_e[0] <= w_e <= db.omega_e[-1]:
            continue  # beyond the radiation table: no reference
        force = model.excitation.interpolate([w], [heading], speed)[0]
        x = np.linalg.solve(1j * w_e * np.eye(model.nx) - jx, ju[:, cols] @ force)[:6]
        ref = harmonic_response(db, w_e, force, speed=speed)
        for d in dofs:
            worst[d] = max(worst[d], abs(x[d] - ref[d]) / abs(ref[d]))
    return worst


def test_heave_pitch_match_strip_theory_at_zero_and_forward_speed(wigley):
    db, model = wigley
    for speed in (0.0, float(db.speed[2])):  # Fn 0 and 0.2
        worst = _worst(model, db, speed, 180.0, (2, 4))
        # 3 %: the radiation fits' response-weighted errors are ~2 % (heave, pitch) and the
        # speed terms' 0.5 %; measured 1-1.5 %
        assert max(worst.values()) < 0.03, (speed, worst)


def test_beam_sea_roll_and_sway_match_strip_theory_at_the_roll_resonance(wigley):
    db, model = wigley
    worst = _worst(model, db, 0.0, 90.0, (1, 3))
    # 2 %: the strip-theory A, B of this hull ARE a causal pair (Kramers-Kronig to 2e-4 once
    # the damping above the table's 3.13 rad/s is included; without that tail a KK check
    # is off by ~5 % in sway/yaw and ~1 % in roll, which is what was once taken for
    # non-causal data). The lightly damped roll resonance (potential damping only, no
    # [roll_damping] in wigley.toml, peak 20 k za) needs the kernel fit tolerance 0.005
    # (ModelOptions.fit_tol): at 0.02 sway and roll were off by 9-13 %. Measured 0.6 % in
    # both (part of it the linear interpolation of the reference between the database's
    # frequencies).
    assert max(worst.values()) < 0.02, worst
    info = model.info["radiation"]
    assert all(p["max_pole_real"] < 0 for p in info["pairs"])


def test_wigley_model_is_stable_with_the_spring_at_every_table_speed(wigley):
    db, model = wigley
    p = model.defaults("parameters")
    p[model.index("parameters", "model.spring.period_s")] = 60.0
    for speed in db.speed:
        u = model.defaults("inputs")
        u[model.index("inputs", "ship.speed")] = speed
        lam = np.linalg.eigvals(np.asarray(model.ode_jac_x(np.zeros(model.nx), u, p)))
        assert lam.real.max() < 0.0, speed
