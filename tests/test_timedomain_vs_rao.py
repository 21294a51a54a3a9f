"""Acceptance: the time-domain model reproduces the strip-theory RAO in regular waves.

Built-in Wigley hull: hydro_database -> symbolic.build_model -> motion.timedomain.simulate
(SDIRK2, the FMU's scheme) against strip.solve_rao on the same hull, for heave, pitch, roll,
sway and yaw, at zero and forward speed, in head, beam, oblique and following-quartering seas,
at frequencies near the roll/sway resonance (0.80 rad/s), the heave resonance (1.12) and the
pitch resonance (0.96), plus long waves. Steady amplitude within 2 % and phase within 2 deg.

* The wigley hull has no [roll_damping] table: roll damping is potential only, the beam-sea
  roll RAO peaks at 1.33 rad/m = 20 k za, a magnification of ~20. This is the hardest case
  for the radiation fit (a kernel error dK shifts the response by ~ w dK / (w B44)), and it is
  kept so on purpose: no viscous damping is added to hide fit errors.
* Wave frequencies are nodes of the database's excitation table (0.2 + 0.04 n rad/s) and
  speeds are table speeds (Fn 0.1, 0.2), so the comparison measures the radiation model and
  the integrator, not the linear interpolation of the excitation table between its nodes
  (that is the runtime's documented scheme; its error between nodes, up to ~2-3 % where a
  RAO is small or near a resonance, depends on the table spacing the hull file chooses).
* Forward speed: strip theory's sway-yaw has no restoring and a destabilising Munk moment, so
  without the spring the linear model diverges in yaw (growth 0.05-0.16 /s at Fn 0.1-0.3);
  the runs at speed use the documented spring (model.spring.period_s = 60 s, damping ratio
  0.7) and are compared with the RAO of the same equations with the same spring added (its
  stiffness and damping read from the model's own Jacobians). The spring is NOT negligible at
  wave frequencies: near the roll resonance it changes sway and roll by 40-70 % and yaw by
  8-13 % (its damping is 2 zeta w_s / w_e ~ 18 % of the sway inertia force at 0.8 rad/s, and
  it cancels the Munk moment); heave and pitch change by < 0.3 %. The model WITHOUT the
  spring is checked against the plain RAO at speed in the frequency domain (its transfer
  function), where no steady state is needed.
* The same model inside the FMU (built from the same SymbolicModel, run by FMPy from rest)
  is checked at the roll resonance at U = 0 and at Fn 0.1 with the spring.
* Each Python run starts on the model's own periodic steady state (x0 = Re x^ with
  x^ = (i w_e I - J)^-1 J_u X, the state-space solution, not the RAO) and runs 6 encounter
  periods, so no slow transient of the lightly damped roll or of the undamped sway/yaw drift
  has to die out; one run from rest with a ramp checks that this start changes nothing.
"""

import numpy as np
import pytest

from seakeep_model.motion.timedomain import regular_wave, simulate
from seakeep_model.strip import solve_rao, strip_model_for
from seakeep_model.strip.build import hydro_database
from seakeep_model.symbolic import ModelOptions, build_model

DOFS = {"sway": 1, "heave": 2, "roll": 3, "pitch": 4, "yaw": 5}
LATERAL = ("sway", "heave", "roll")
ALL = ("sway", "heave", "roll", "pitch", "yaw")
SPRING_S = 60.0       # the documented spring period (ModelOptions / model.spring.period_s)
DT = 0.05             # s: w_e dt <= 0.06; SDIRK2 errors measured 0.1 % and 0.2 deg at 0.8 rad/s
AMP_TOL = 0.02        # the 2 % on the steady amplitude
PHASE_TOL_DEG = 2.0   # and 2 deg on the phase

EXC = ("force.x", "force.y", "force.z", "moment.k", "moment.m", "moment.n")
EXT = ("x", "y", "z", "k", "m", "n")


@pytest.fixture(scope="module")
def ship():
    from seakeep_model.hull import load_hull

    hull = load_hull("wigley")
    db = hydro_database(hull)
    model = build_model(db, ModelOptions.from_hull(hull))
    strip = strip_model_for(hull, omega_range=(0.02, 6.0))
    return db, model, strip


def _vectors(model, speed, spring):
    u = model.defaults("inputs")
    u[model.index("inputs", "ship.speed")] = speed
    p = model.defaults("parameters")
    p[model.index("parameters", "model.spring.period_s")] = spring
    return u, p


def _jacobians(model, speed, spring):
    u, p = _vectors(model, speed, spring)
    x = np.zeros(model.nx)
    return np.asarray(model.ode_jac_x(x, u, p)), np.asarray(model.ode_jac_u(x, u, p))


def _spring_matrices(model, speed):
    """(K, D) 6x6 of the model's spring at `speed`: M_total^-1 is d nu'/d force.external."""
    j0, ju = _jacobians(model, speed, 0.0)
    j1, _ = _jacobians(model, speed, SPRING_S)
    ext = [model.index("inputs", f"force.external.{n}") for n in EXT]
    m_total = np.linalg.inv(ju[6:12][:, ext])
    d = j1 - j0
    return -m_total @ d[6:12, 0:6], -m_total @ d[6:12, 6:12]


def _raos(strip, w, mu, speed, spring=None):
    """Strip-theory RAOs (W, 6) and w_e (W,) at wave frequencies w, one heading and speed:
    solve_rao's equations, plus the spring (K, D) when given."""
    f, we = strip.excitation(np.atleast_1d(w), np.array([mu]), np.array([speed]))
    a, b = strip.matrices(we, speed)
    wes = we[..., None, None]
    z = -wes**2 * (strip.mass_matrix() + a) + 1j * wes * b + strip.ship.restoring
    if spring is not None:
        z = z + spring[0] + 1j * wes * spring[1]
    return np.linalg.solve(z, f[..., None])[..., 0].reshape(-1, 6), we.reshape(-1)


def _rao(strip, w, mu, speed, spring=None):
    x, we = _raos(strip, w, mu, speed, spring)
    return x[0], float(we[0])


def _state_space_steady(model, w, mu, speed, spring):
    jx, ju = _jacobians(model, speed, spring)
    we = w - w * w / 9.81 * speed * np.cos(np.radians(mu))
    force = model.excitation.interpolate([w], [mu], speed)[0]
    cols = [model.index("inputs", f"excitation.{n}") for n in EXC]
    return np.linalg.solve(1j * we * np.eye(model.nx) - jx, ju[:, cols] @ force), we


def _steady_amplitudes(t, series, we, window_periods=4):
    """Complex amplitudes z of series["motion.<dof>"] ~ Re{z e^{i we t}} + a + b t over the
    last periods (the linear part absorbs a slow drift of the modes without restoring)."""
    t = np.asarray(t)
    sel = t >= t[-1] - window_periods * 2 * np.pi / we - 1e-9
    ts = t[sel]
    basis = np.stack([np.cos(we * ts), -np.sin(we * ts), np.ones_like(ts), ts], axis=1)
    out = {}
    for name in DOFS:
        y = np.asarray(series[f"motion.{name}"])[sel]
        c, *_ = np.linalg.lstsq(basis, y, rcond=None)
        out[name] = c[0] + 1j * c[1]
    return out


def _compare(sim, ref, dofs, label):
    for name in dofs:
        r, x = ref[DOFS[name]], sim[name]
        amp = abs(x) / abs(r) - 1.0
        phase = np.degrees(np.angle(x / r))
        assert abs(amp) < AMP_TOL, (label, name, f"amplitude {amp:+.4f}")
        assert abs(phase) < PHASE_TOL_DEG, (label, name, f"phase {phase:+.3f} deg")


# (omega rad/s, heading deg, speed index in db.speed, dofs); all omegas are table nodes
CASES = [
    (0.80, 90.0, 0, LATERAL),     # beam seas at the roll/sway resonance (roll 20 k za)
    (1.12, 90.0, 0, LATERAL),     # beam seas at the heave resonance
    (0.40, 90.0, 0, LATERAL),     # beam seas, long waves
    (0.80, 135.0, 0, ALL),        # bow quartering at the roll resonance
    (0.96, 135.0, 0, ALL),        # bow quartering near the pitch resonance
    (0.96, 180.0, 0, ("heave", "pitch")),   # head seas near the pitch resonance
    (0.72, 180.0, 2, ("heave", "pitch")),   # head seas, Fn 0.2, w_e 1.05 (heave/pitch)
    (0.68, 135.0, 1, ALL),        # bow quartering, Fn 0.1, w_e 0.78 (roll resonance)
    (0.68, 120.0, 2, ALL),        # oblique, Fn 0.2, w_e 0.83
    (0.96, 60.0, 1, ALL),         # stern quartering, Fn 0.1, w_e 0.81 (roll resonance)
]


@pytest.mark.parametrize(("w", "mu", "speed_index", "dofs"), CASES)
def test_steady_regular_wave_response_equals_the_rao(ship, w, mu, speed_index, dofs):
    db, model, strip = ship
    speed = float(db.speed[speed_index])
    spring = SPRING_S if speed > 0 else 0.0
    mats = _spring_matrices(model, speed) if spring else None
    ref, we = _rao(strip, w, mu, speed, mats)
    xh, we_model = _state_space_steady(model, w, mu, speed, spring)
    assert we_model == pytest.approx(we, rel=1e-12)
    ds = simulate(model, 6 * 2 * np.pi / we, DT, waves=regular_wave(1.0, w, mu), speed=speed,
                  x0=xh.real, params={"model.spring.period_s": spring})
    _compare(_steady_amplitudes(ds.time.values, ds, we), ref, dofs, (w, mu, speed))


def test_the_reference_is_solve_rao(ship):
    """The RAO helper without a spring is strip.solve_rao (so the spring cases differ from the
    plain RAO only by the spring terms)."""
    _, _, strip = ship
    w = np.array([0.4, 0.8, 1.12])
    for mu, speed in ((90.0, 0.0), (135.0, 3.13)):
        ds = solve_rao(strip, w, [mu], [speed])
        np.testing.assert_allclose(_raos(strip, w, mu, speed)[0], ds["rao"].values[0, 0],
                                   rtol=1e-12, atol=0.0)


def test_run_from_rest_reaches_the_same_roll_resonance_response(ship):
    """Beam seas at the roll resonance from rest with a 60 s ramp: after 540 s the roll and
    sway transients (roll decay time 1/(zeta w) ~ 50 s) have died out to < 1 %."""
    db, model, strip = ship
    ref, we = _rao(strip, 0.80, 90.0, 0.0)
    ds = simulate(model, 600.0, 0.1, waves=regular_wave(1.0, 0.80, 90.0), ramp_time=60.0)
    _compare(_steady_amplitudes(ds.time.values, ds, we), ref, LATERAL, "from rest")


def test_model_without_spring_has_the_rao_as_transfer_function(ship):
    """Frequency domain, every table node 0.4-1.6 rad/s, U = 0 and Fn 0.2 without the spring:
    the model's (i w_e I - J)^-1 J_u X equals the RAO to 1.5 % wherever the RAO is at least
    10 % of its maximum over the band (near a zero of the RAO the relative error means
    nothing); measured 0.9 % pitch, 0.7 % heave (both at Fn 0.2), 0.5 % sway, 0.4 % roll,
    0.1 % yaw, after the fix (it was 9-13 % in sway and roll at the roll resonance)."""
    db, model, strip = ship
    nodes = db.omega[(db.omega >= 0.4 - 1e-9) & (db.omega <= 1.6 + 1e-9)]
    worst = dict.fromkeys(DOFS, 0.0)
    for speed in (0.0, float(db.speed[2])):
        for mu, dofs in ((90.0, LATERAL), (135.0, ALL), (180.0, ("heave", "pitch"))):
            ref = _raos(strip, nodes, mu, speed)[0]
            sim = np.array([_state_space_steady(model, w, mu, speed, 0.0)[0][:6]
                            for w in nodes])
            for name in dofs:
                d = DOFS[name]
                big = np.abs(ref[:, d]) >= 0.1 * np.abs(ref[:, d]).max()
                err = np.abs(sim[big, d] - ref[big, d]) / np.abs(ref[big, d])
                worst[name] = max(worst[name], float(err.max()))
    assert max(worst.values()) < 0.015, worst


@pytest.fixture(scope="module")
def wigley_fmu(ship, tmp_path_factory):
    """The same SymbolicModel as an FMI 2.0 FMU (C code generated from it; 15-45 s)."""
    from build_fmu import build_fmu

    _, model, _ = ship
    return str(build_fmu(model, tmp_path_factory.mktemp("fmu") / "wigley.fmu", 2,
                         osp_beside=False))


@pytest.mark.parametrize(("w", "mu", "speed_index"), [(0.80, 90.0, 0), (0.68, 135.0, 1)])
def test_fmu_from_rest_reproduces_the_rao(ship, wigley_fmu, w, mu, speed_index):
    """The FMU (co-simulation, its own SDIRK2, solver.max_step 0.05 s) from rest in one
    regular wave: beam seas at the roll resonance at U = 0, and bow-quartering seas at Fn 0.1
    (w_e 0.78, with the spring, as above). 600 s at a 0.2 s communication step: the
    transients are gone (900 s, or a 0.1 s step, change no number by 1e-4); the fit over
    the last 4 periods takes a linear drift out. Measured: sway -0.13 %, roll -0.24 %,
    phases -0.24 deg at U = 0; within 0.43 % and 0.16 deg at Fn 0.1."""
    from fmpy import simulate_fmu

    db, model, strip = ship
    speed = float(db.speed[speed_index])
    spring = SPRING_S if speed > 0 else 0.0
    ref, we = _rao(strip, w, mu, speed, _spring_matrices(model, speed) if spring else None)
    res = simulate_fmu(wigley_fmu, stop_time=600.0, output_interval=0.2,
                       start_values={"wave.amplitude": 1.0, "wave.omega": w,
                                     "wave.heading": mu, "ship.speed": speed,
                                     "model.spring.period_s": spring},
                       output=[f"motion.{n}" for n in DOFS])
    _compare(_steady_amplitudes(res["time"], res, we), ref, ALL if mu != 90.0 else LATERAL,
             ("fmu", w, mu, speed))
