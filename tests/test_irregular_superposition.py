"""Irregular seas: the time-domain response is the superposition of the regular-wave responses
of the wave components, roll included (beam seas around the roll resonance, wigley, U = 0).

Regression of "FMU roll in an irregular sea ~30 % below linear superposition" (Hs 3 m, Tp 9 s
JONSWAP, 200 components, seed 3, beam seas: 2 std roll 0.443 rad against 0.626 from the
strip-theory RAOs). The wave runtime was right: the FMU's excitation moment equals
seakeep_model.motion.excitation to 2e-8 N m, and with model.spring.period_s = 0 the FMU's roll
equals the RAO superposition (std 0.3241 vs 0.3247, rms error 0.6 %). The 30 % was the
horizontal spring (60 s, damping ratio 0.7, the default of FMUs built from a hull in commit
5f6dde2, and set explicitly by the check script): its dashpot 2 zeta m w_s nu acts at every
frequency, ~18 % of the sway inertia force at 0.8 rad/s, and through the sway-roll coupling it
damps the potential-damping-only roll resonance (beam seas: |roll RAO| at 0.8 rad/s 1.32 ->
0.675 rad/m; FMU 0.675). The response WITH a spring is still the superposition of the model's
own transfer function (spring included), which is what a linear model must do; it is the
strip-theory RAO only without the spring, and the spring's default must stay small at wave
frequencies (last test).

Runs use the Python simulator (SDIRK2, the FMU's scheme; tests/test_fmu.py shows FMU and
simulator equal to 1e-7 of the range in irregular seas), started on the sea's own periodic
steady state x0 = Re sum a_i x^_i e^{-i eps_i}, so no transient of the lightly damped roll
(decay time ~50 s) has to die out and a 150 s window holds ~19 roll cycles.
"""

import numpy as np
import pytest

from seakeep_model.motion.timedomain import simulate
from seakeep_model.strip import solve_rao, strip_model_for
from seakeep_model.strip.build import hydro_database
from seakeep_model.symbolic import ModelOptions, build_model
from seakeep_model.waves import synthesize_components

DOFS = {"sway": 1, "heave": 2, "roll": 3}
EXC = ("force.x", "force.y", "force.z", "moment.k", "moment.m", "moment.n")
MU = 90.0           # beam seas: the roll resonance (0.80 rad/s) is inside the spectrum
T_END, DT = 150.0, 0.05   # 19 roll periods; SDIRK2 at w dt = 0.04: 0.1 % amplitude error
BAD_SPRING = (60.0, 0.7)  # the spring of the bug report


@pytest.fixture(scope="module")
def ship():
    from importlib import resources

    from seakeep_model.hull import loads_hull

    # the wigley with potential-flow roll damping only (its [roll_damping] table removed):
    # the sharp resonance is what makes roll sensitive to the spring (the defect's setting)
    text = (resources.files("seakeep_model.hull") / "builtin" / "wigley.toml").read_text()
    hull = loads_hull(text.split("[roll_damping]")[0], source="wigley, potential damping")
    assert hull.roll_damping is None
    model = build_model(hydro_database(hull), ModelOptions.from_hull(hull))
    strip = strip_model_for(hull, omega_range=(0.02, 6.0))
    # 100 components over 0.35-2.8 rad/s (bins 0.024 rad/s): seed 3 puts one at 0.8005 rad/s,
    # on the roll resonance peak (half-power width ~0.04 rad/s), so roll is resonant
    comps = synthesize_components(spectrum="jonswap", hs=3.0, tp=9.0, gamma=3.3,
                                  direction_deg=MU, spreading=0.0, n=100, seed=3)
    return model, strip, comps


def _params(model, spring):
    p = model.defaults("parameters")
    p[model.index("parameters", "model.spring.period_s")] = spring[0]
    p[model.index("parameters", "model.spring.damping_ratio")] = spring[1]
    return p


def _state_responses(model, comps, spring):
    """x^_i (n, nx): the model's steady complex state per unit amplitude of each component
    (its own transfer function (i w I - J)^-1 J_u X(w_i), U = 0)."""
    u = model.defaults("inputs")
    p = _params(model, spring)
    x = np.zeros(model.nx)
    jx = np.asarray(model.ode_jac_x(x, u, p))
    ju = np.asarray(model.ode_jac_u(x, u, p))[:, [model.index("inputs", f"excitation.{n}")
                                                 for n in EXC]]
    force = model.excitation.interpolate(comps.omega, comps.heading_deg, 0.0)
    eye = np.eye(model.nx)
    return np.array([np.linalg.solve(1j * w * eye - jx, ju @ f)
                     for w, f in zip(comps.omega, force, strict=True)])


def _superpose(comps, xhat, t):
    """sum_i Re{a_i xhat_i e^{i (w_i t - eps_i)}} over t (T,) -> (T, m)."""
    return (np.exp(1j * (np.outer(t, comps.omega) - comps.phase)) @
            (comps.amplitude[:, None] * xhat)).real


def _simulate(model, comps, spring, xhat):
    x0 = _superpose(comps, xhat, np.array([0.0]))[0]
    return simulate(model, T_END, DT, waves=comps, x0=x0,
                    params={"model.spring.period_s": spring[0],
                            "model.spring.damping_ratio": spring[1]})


def _strip_rao(strip, comps, omega_max=np.inf):
    """Strip-theory RAOs (n, 6) at the component frequencies (solve_rao, no spring), zero above
    omega_max (the runtime gives components beyond the excitation table no force)."""
    ds = solve_rao(strip, comps.omega, [MU], [0.0])
    rao = np.asarray(ds["rao"].values).reshape(len(comps.omega), 6)
    rao[comps.omega > omega_max] = 0.0
    return rao


def test_the_sea_excites_the_roll_resonance(ship):
    """The test below is about resonant roll: over half the roll variance of the strip
    superposition comes from components within 0.05 rad/s of the 0.80 rad/s resonance."""
    _, strip, comps = ship
    var = np.abs(_strip_rao(strip, comps)[:, 3] * comps.amplitude) ** 2
    near = np.abs(comps.omega - 0.80) < 0.05
    assert var[near].sum() > 0.5 * var.sum()


def test_irregular_response_equals_superposition_of_strip_raos(ship):
    """Without the spring: sway, heave and ROLL time series equal sum Re{a_i RAO_i e^{i theta_i}}
    with the strip-theory RAOs (zero beyond the excitation table's 2.0 rad/s, where the runtime
    gives no force: that cut alone is 2.3 % of the sway rms in this sea), rms error < 1 % of
    the response's rms. Budget: the model's transfer function equals the RAO to 0.4 % at the
    resonance (tests/test_timedomain_vs_rao.py), the excitation table's interpolation between
    nodes and SDIRK2 (0.15 %) add less; measured 0.18 % sway, 0.04 % heave, 0.27 % roll.
    (With the reported 60 s / 0.7 spring the roll error is 53 %: the assertion has teeth.)"""
    model, strip, comps = ship
    off = (0.0, 0.0)
    ds = _simulate(model, comps, off, _state_responses(model, comps, off))
    t = ds.time.values
    ref = _superpose(comps, _strip_rao(strip, comps, model.excitation.omega[-1]), t)
    for name, d in DOFS.items():
        y = ds[f"motion.{name}"].values
        err = np.sqrt(np.mean((y - ref[:, d]) ** 2)) / np.sqrt(np.mean(ref[:, d] ** 2))
        assert err < 0.01, (name, err)


def test_response_with_the_spring_is_the_superposition_of_its_own_transfer_function(ship):
    """With the reported spring (60 s, damping ratio 0.7) the simulated roll is still linear
    superposition, of the model's transfer function WITH the spring (rms error < 0.5 %: SDIRK2
    and nothing else, measured 0.15 %), and that roll is far below the strip RAO's (the bug
    report's finding; here the roll std ratio is 0.76)."""
    model, strip, comps = ship
    xhat = _state_responses(model, comps, BAD_SPRING)
    ds = _simulate(model, comps, BAD_SPRING, xhat)
    t = ds.time.values
    ref = _superpose(comps, xhat[:, :6], t)
    for name, d in DOFS.items():
        y = ds[f"motion.{name}"].values
        err = np.sqrt(np.mean((y - ref[:, d]) ** 2)) / np.sqrt(np.mean(ref[:, d] ** 2))
        assert err < 0.005, (name, err)
    strip_roll = _superpose(comps, _strip_rao(strip, comps), t)[:, 3]
    assert np.std(ds["motion.roll"].values) < 0.8 * np.std(strip_roll)


def test_default_fmu_spring_leaves_wave_frequency_roll_alone(ship):
    """The spring FMUs built from a hull carry by default (build_fmu.hull) may change the
    significant roll in beam seas by at most 3 % (discrete spectral sums over the same
    components with and without it). 3 %: a third of the ~10 % sampling scatter of a 1-hour
    roll estimate, so a comparison with the spectral prediction cannot mistake the spring for
    scatter or hide a real error behind it; the 60 s / 0.7 spring of the bug report changed
    it by 29 %. Its dashpot 2 zeta m w_s nu is what reaches wave frequencies (the stiffness
    m w_s^2 is (w_s / w)^2 of the inertia, < 0.1 % at 300 s): at 300 s / 0.1 the dashpot is
    0.5 % of the sway inertia force at 0.8 rad/s and lowers the significant roll by 1.8 %
    (the roll peak by 3 %)."""
    from build_fmu import hull as fmu_hull

    model, _, comps = ship
    period = fmu_hull.FMU_SPRING_PERIOD_S
    # a build_fmu.hull without its own damping-ratio default uses ModelOptions'
    zeta = getattr(fmu_hull, "FMU_SPRING_DAMPING_RATIO", ModelOptions().spring_damping_ratio)
    free = _state_responses(model, comps, (0.0, 0.0))[:, 3]
    sprung = _state_responses(model, comps, (period, zeta))[:, 3]
    bad = _state_responses(model, comps, BAD_SPRING)[:, 3]

    def sig(x):
        return 2.0 * np.sqrt(np.sum(np.abs(x * comps.amplitude) ** 2 / 2))

    assert sig(bad) < 0.8 * sig(free)   # the check itself can see the reported defect
    assert sig(sprung) == pytest.approx(sig(free), rel=0.03), (period, zeta)
