"""The seakeeping FMU (build_fmu + fmu_src): FMI 2.0 and 3.0, Co-Simulation and Model
Exchange, against the frequency-domain solution of the same database.

The FMUs are built once per session from the synthetic database of
seakeep_model.symbolic.synthetic (a 100 m, 5.9e6 kg ship whose radiation kernels are exact
rational functions, so the radiation fit is exact to ~1e-15 and any disagreement with the
frequency domain is the FMU's own: runtime excitation, integrator, packaging).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from test_fmu_shared import synthetic_db, synthetic_fmus, synthetic_model

from seakeep_model.motion.excitation import ExcitationTable


@pytest.fixture(scope="module")
def db():
    return synthetic_db()


@pytest.fixture(scope="module")
def model():
    return synthetic_model()


@pytest.fixture(scope="module")
def fmus():
    return synthetic_fmus()


def fd_response(db, omega: float, heading: float) -> np.ndarray:
    """Complex RAOs (6,) at zero speed: [-w^2 (M + A) + i w (B + Bv) + C] x = X, with A, B at
    the grid frequency omega (must be a point of db.omega_e)."""
    k = int(np.argmin(abs(db.omega_e - omega)))
    assert abs(db.omega_e[k] - omega) < 1e-12
    a, b = db.added_mass[0, k], db.damping[0, k]
    x = ExcitationTable.from_database(db).interpolate([omega], [heading], 0.0)[0]
    h = -(omega**2) * (db.mass_matrix + a) + 1j * omega * (b + db.viscous_damping) + db.restoring
    return np.linalg.solve(h, x)


def harmonic_fit(t, y, omega):
    """Complex amplitude c of y ~ Re{c e^{i w t}} + offset + drift (least squares)."""
    basis = np.column_stack([np.cos(omega * t), -np.sin(omega * t), np.ones_like(t), t])
    coef = np.linalg.lstsq(basis, y, rcond=None)[0]
    return coef[0] + 1j * coef[1]


MOTIONS = ["motion.surge", "motion.sway", "motion.heave", "motion.roll", "motion.pitch",
           "motion.yaw"]


def run(path, fmi_type="CoSimulation", stop=60.0, step=0.1, start=None, output=None, **kw):
    return simulate_fmu(path, fmi_type=fmi_type, stop_time=stop, output_interval=step,
                        start_values=start or {}, output=output or MOTIONS + ["wave.elevation"],
                        **kw)


@pytest.mark.parametrize("version", [2, 3])
def test_fmpy_validation_reports_no_problem(fmus, version):
    assert validate_fmu(fmus[version]) == []


def test_model_description_layout(fmus, model):
    md = read_model_description(fmus[2])
    by_name = {v.name: v for v in md.modelVariables}
    # runtime variables with their units and value-reference blocks (build_fmu.variables)
    assert by_name["sea.Hs"].unit == "m" and by_name["sea.Hs"].valueReference // 10000 == 1
    assert by_name["wave.amplitude"].causality == "input"
    assert by_name["wave.amplitude"].valueReference // 10000 == 2
    assert by_name["motion.heave"].causality == "output"
    assert by_name["motion.heave"].valueReference // 10000 == 3
    # states renamed where the model's output has the same name; derivatives point at them
    assert by_name["state.motion.heave"].causality == "local"
    der = by_name["der(state.motion.heave)"]
    assert der.derivative is by_name["state.motion.heave"]
    assert by_name["acceleration.heave"].unit == "m/s2"
    assert len(md.modelExchange.modelIdentifier) and md.coSimulation.canGetAndSetFMUstate
    assert len(md.derivatives) == model.nx
    # heave acceleration depends on the wave inputs (through the excitation) and the states
    out = {u.variable.name: u for u in md.outputs}
    deps = {d.name for d in out["acceleration.heave"].dependencies}
    assert {"wave.amplitude", "wave.omega", "state.motion.heave"} <= deps
    assert "fin.angle" not in {d.name for d in out["motion.heave"].dependencies}


def test_archive_contents(fmus):
    import zipfile

    with zipfile.ZipFile(fmus[3]) as z:
        names = set(z.namelist())
        osp = z.read("extra/OspModelDescription.xml").decode()
    assert "sources/buildDescription.xml" in names
    assert any(n.startswith("binaries/x86_64-linux/") for n in names)
    assert "documentation/index.html" in names and "sources/sk_instance.c" in names
    assert "LinearMechanicalPort" in osp and 'ref="velocity.heave"' in osp


@pytest.mark.parametrize("heading", [180.0, 120.0])
def test_regular_wave_steady_state_matches_frequency_domain(fmus, db, heading):
    """Steady amplitude and phase of heave, roll, pitch in a regular wave (zero speed) equal
    the frequency-domain solution of the same database; 2 % covers SDIRK2 at 0.05 s
    (relative phase error ~ (w h)^2 / 12 ~ 1e-4) and the fit of the last 120 s."""
    omega = float(db.omega_e[np.argmin(abs(db.omega_e - 0.6))])
    res = run(fmus[2], stop=500.0, step=0.1,
              start={"wave.amplitude": 1.0, "wave.omega": omega, "wave.heading": heading})
    t = res["time"]
    tail = t > 380.0
    zeta = harmonic_fit(t[tail], res["wave.elevation"][tail], omega)
    assert abs(zeta - 1.0) < 1e-6   # the elevation at the origin is a cos(w t)
    rao = fd_response(db, omega, heading)
    for j, name in ((2, "motion.heave"), (3, "motion.roll"), (4, "motion.pitch")):
        if abs(rao[j]) < 1e-6:   # roll in head seas: zero by symmetry
            assert np.max(abs(res[name])) < 1e-9
            continue
        c = harmonic_fit(t[tail], res[name][tail], omega)
        assert abs(c - rao[j]) < 0.02 * abs(rao[j]), (name, c, rao[j])


@pytest.mark.parametrize("version", [2, 3])
def test_cs_and_me_agree(fmus, version):
    """Model Exchange (FMPy's CVode) and Co-Simulation (internal SDIRK2) give the same motion
    within 1 % of its range (different integrators and tolerances)."""
    start = {"wave.amplitude": 1.0, "wave.omega": 0.7, "wave.heading": 135.0}
    cs = run(fmus[version], stop=40.0, start=start)
    me = run(fmus[version], fmi_type="ModelExchange", stop=40.0, start=start)
    for name in ("motion.heave", "motion.roll", "motion.pitch"):
        assert np.max(abs(cs[name] - me[name])) < 0.01 * np.ptp(cs[name])


IRREGULAR = {"sea.spectrum": 1, "sea.Hs": 4.0, "sea.Tp": 9.0, "sea.direction": 150.0,
             "sea.components": 60, "sea.seed": 7}


def test_repeatable_and_fmi2_equals_fmi3_bit_for_bit(fmus):
    a = run(fmus[2], stop=30.0, start=IRREGULAR)
    b = run(fmus[2], stop=30.0, start=IRREGULAR)
    c = run(fmus[3], stop=30.0, start=IRREGULAR)
    for name in MOTIONS + ["wave.elevation"]:
        assert np.array_equal(a[name], b[name]) and np.array_equal(a[name], c[name])
    assert np.std(a["motion.heave"]) > 0.05   # a real sea state, not zeros


def test_irregular_sea_elevation_matches_python_synthesis(fmus):
    """The FMU's sea (sk_waves.c) is the Python synthesis of the same seed; 1e-9 m covers
    rounding of the 60-term sum."""
    from seakeep_model.waves import elevation, synthesize_components

    comps = synthesize_components(spectrum="jonswap", hs=4.0, tp=9.0, gamma=3.3,
                                  direction_deg=150.0, spreading=0.0, n=60, seed=7)
    res = run(fmus[2], stop=20.0, start=IRREGULAR)
    assert np.max(abs(res["wave.elevation"] - elevation(comps, res["time"]))) < 1e-9


def test_elevation_at_speed_uses_encounter_frequency(fmus, db):
    """At speed U the elevation at the origin is a cos(we t), we = w - k U cos mu."""
    w, mu, u = 0.8, 150.0, 6.0
    we = w - w**2 / db.g * u * math.cos(math.radians(mu))
    res = run(fmus[2], stop=20.0, start={"wave.amplitude": 2.0, "wave.omega": w,
                                         "wave.heading": mu, "ship.speed": u})
    assert np.max(abs(res["wave.elevation"] - 2.0 * np.cos(we * res["time"]))) < 1e-9


def test_fmu_equals_python_time_domain_simulator(fmus, model):
    """The FMU (C: sk_waves, sk_excitation, SDIRK2) and seakeep_model.motion.timedomain
    (numpy/CasADi, the same scheme) in the same irregular sea at the same 0.05 s step agree
    to rounding: 1e-12 of the motion range (measured ~2e-15; summation order differs)."""
    from seakeep_model.motion.timedomain import simulate
    from seakeep_model.waves import synthesize_components

    comps = synthesize_components(spectrum="jonswap", hs=4.0, tp=9.0, gamma=3.3,
                                  direction_deg=150.0, spreading=0.0, n=60, seed=7)
    # the same start-up ramp as the FMU's default sea.ramp_time (20 s)
    py = simulate(model, 30.0, 0.05, waves=comps, ramp_time=20.0)
    fm = run(fmus[2], stop=30.0, step=0.05, start=IRREGULAR)
    assert np.allclose(fm["time"], py["time"].values)
    for name in ("motion.heave", "motion.roll", "motion.pitch", "motion.sway"):
        ref = py[name].values
        assert np.max(abs(fm[name] - ref)) < 1e-12 * np.ptp(ref), name


def test_nonlinear_roll_damping_matches_python_simulator(fmus, model):
    """Quadratic roll damping (the model's nonlinearity: Newton iterations really iterate) in
    beam seas near roll resonance: the FMU equals the Python SDIRK2 simulator to 1e-7 of the
    roll range (measured 8e-9: the Python simulator stops Newton at 1e-10 of the norm of the
    whole state, which the radiation states dominate; the FMU per component at 1e-12), and
    the damping halves the roll."""
    from seakeep_model.motion.timedomain import regular_wave, simulate

    b44q = 5.0e8   # N m s^2/rad^2: comparable to the linear roll damping at 0.05 rad/s
    wave = {"wave.amplitude": 1.0, "wave.omega": 0.65, "wave.heading": 90.0}
    fm = run(fmus[2], stop=60.0, step=0.05, output=["motion.roll"],
             start={**wave, "model.roll_damping.quadratic": b44q})
    lin = run(fmus[2], stop=60.0, step=0.05, output=["motion.roll"], start=wave)
    py = simulate(model, 60.0, 0.05, waves=regular_wave(1.0, 0.65, 90.0), ramp_time=20.0,
                  params={"model.roll_damping.quadratic": b44q})["motion.roll"].values
    assert np.max(abs(fm["motion.roll"] - py)) < 1e-7 * np.ptp(py)
    assert np.ptp(fm["motion.roll"][-400:]) < 0.6 * np.ptp(lin["motion.roll"][-400:])


def test_short_crested_sea_at_speed_equals_python_simulator(fmus, model):
    """Short-crested sea (cos-2s, s = 4: headings all round, the port/starboard mirror of the
    half-circle table) at 5 m/s (encounter frequencies, speed interpolation of the table,
    speed terms): FMU and Python simulator agree to rounding (1e-12 of the range)."""
    from seakeep_model.motion.timedomain import simulate
    from seakeep_model.waves import synthesize_components

    comps = synthesize_components(spectrum="jonswap", hs=3.0, tp=8.0, gamma=3.3,
                                  direction_deg=120.0, spreading=4.0, n=50, seed=11)
    py = simulate(model, 20.0, 0.05, waves=comps, speed=5.0, ramp_time=20.0)
    start = {"sea.spectrum": 1, "sea.Hs": 3.0, "sea.Tp": 8.0, "sea.direction": 120.0,
             "sea.spreading": 4.0, "sea.components": 50, "sea.seed": 11, "ship.speed": 5.0}
    fm = run(fmus[3], stop=20.0, step=0.05, start=start)
    assert np.min(comps.heading_deg) < 60.0 and np.max(comps.heading_deg) > 180.0
    for name in ("motion.heave", "motion.roll", "motion.pitch", "motion.sway", "motion.yaw"):
        ref = py[name].values
        assert np.max(abs(fm[name] - ref)) < 1e-12 * np.ptp(ref), name


def test_build_reports_an_unstable_model(fmus, model):
    """The builder linearises the model at rest at each tabulated speed and reports growth.
    The synthetic model is stable at U = 0 and, without a rudder or the weak spring, has a
    real sway-yaw eigenvalue > 0 ahead (strip-theory speed terms: the directional
    instability of a bare hull); the FMU's documentation says so."""
    import zipfile

    from build_fmu.build import stability_check

    bad = dict(stability_check(model))
    assert 0.0 not in bad and bad.get(5.0, 0.0) > 0.0
    with zipfile.ZipFile(fmus[2]) as z:
        assert "UNSTABLE at ship.speed = 5 m/s" in z.read("documentation/index.html").decode()
