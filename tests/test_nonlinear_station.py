"""The nonlinear model's strip written once (seakeep_model/motion/nonlinear/station.py).

The strip's physics is one CasADi Function called per station; these tests check the pieces
that changed when it was written so: the depth-attenuation series (Horner on moments divided
by n!), the Smith factor frozen above the deck cap with constants of the station, the
energy-form option, and that the ODE's own code no longer grows with the station count.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from seakeep_model.hull import load_hull
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear
from seakeep_model.motion.nonlinear.station import GLOB_NAMES, OUT_NAMES, series
from seakeep_model.motion.nonlinear.tables import N_MOMENTS, polygon_moments

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
from bench_nonlinear import hull_file  # noqa: E402

G = 9.81


@pytest.fixture(scope="module")
def wigley():
    hull = load_hull("wigley")
    return hull, build_nonlinear(hull, NonlinearOptions(sections_method="lewis"))


@pytest.mark.parametrize("kt", [0.5, 1.5, 2.5])
def test_series_is_the_exact_depth_integral_of_a_box(kt):
    """A box section of beam B, draft T, surface at z = 0: G = int int e^{-k z} dA =
    B (1 - e^{-kT}) / k. The series of N_MOMENTS + 1 terms (moments divided by n!, Horner)
    truncates at (kT)^15 / 15! e^{kT} relative: 2e-6 at kT = 2.5, the tables' design limit;
    tolerance 1e-5 relative."""
    beam, draft = 16.0, 6.0
    py = np.array([-beam / 2, beam / 2, beam / 2, -beam / 2])
    pz = np.array([draft, draft, 0.0, 0.0])
    zs = draft
    mom = polygon_moments(py, pz, N_MOMENTS, zs)
    scaled = [mom[n] / math.factorial(n) for n in range(2, N_MOMENTS + 1)]
    k = kt / draft
    g_series = float(series(mom[0], zs * mom[1], scaled, -k * zs, zs))
    exact = beam * (1.0 - math.exp(-kt)) / k
    assert g_series == pytest.approx(exact, rel=1e-5)


def _station_call(nl, i: int, z: float, amp: float = 1.0, omega: float = 0.6):
    """Station i's outputs {OUT_NAMES} at heave z, pitch 0, a regular head-sea wave at phase
    pi/2 (zeta(x_i) and its time derivative both nonzero), calm sea inputs (M = 5 bases)."""
    f = nl.station
    k = omega**2 / G
    glob = dict.fromkeys(GLOB_NAMES, 0.0)
    glob.update(Z=z, c=1.0, s=0.0, wph=math.pi / 2, amp=amp, om=omega, k=k, kc=-k, cosmu=-1.0,
                omega_e=omega, rad_on=1.0)
    n_sea = f.size1_in(5)
    kb = np.array([0.02, 0.04, 0.06, 0.08, 0.1])
    r = f(float(i), nl.station_constants[i], np.array([glob[n] for n in GLOB_NAMES]), 1.0,
          0.1, np.zeros(n_sea), kb)
    r = np.asarray(r).ravel()
    return {n: r[j] for j, n in enumerate(OUT_NAMES)}


def test_smith_factor_frozen_above_the_deck_cap(wigley):
    """Above the cap (deck edge under water) the Smith factor is the station's constant: the
    orbital velocity v_w = a w e^{-k Z} smith sin(psi) (pitch 0) then scales with heave as
    e^{-k Z} alone, w = -v_w at rest; below the cap smith(h) also varies. Ratios to 1e-12
    (rounding of a few operations); the below-cap variation is O(1e-3), far above it."""
    hull, nl = wigley
    i = len(nl.tables.x) // 2
    cap = float(nl.station_constants[i][2])
    omega = 0.6
    k = omega**2 / G
    # zeta(x_i) at phase pi/2 in head seas: a cos(k x_i cos(mu) - pi/2) (c = 1, s = 0)
    zeta = math.cos(-k * nl.tables.x[i] - math.pi / 2)

    def w_at(h):
        z = h - zeta
        out = _station_call(nl, i, z, omega=omega)
        assert out["h"] == pytest.approx(h, abs=1e-12)
        return out["w"], z

    (w1, z1), (w2, z2) = w_at(cap + 0.3), w_at(cap + 0.6)
    assert w1 / w2 == pytest.approx(math.exp(-k * (z1 - z2)), rel=1e-12)
    (w3, z3), (w4, z4) = w_at(cap - 0.6), w_at(cap - 0.3)
    assert abs(w3 / w4 / math.exp(-k * (z3 - z4)) - 1.0) > 1e-4
    # continuous at the cap
    (wa, _), (wb, _) = w_at(cap - 1e-7), w_at(cap + 1e-7)
    assert wa == pytest.approx(wb, rel=1e-6)


@pytest.mark.parametrize("deck", ["dry", "under water"])
def test_strip_rates_are_the_time_derivatives_of_its_quantities(wigley, deck):
    """The strip's rates along the motion (hd = dh/dt, wdot = the rate of the orbital
    velocity term, with the frozen deck-edge Smith factors' rate formed from the Switch's
    d/dc rather than by differentiating through it) equal central differences in time of h
    and of the relative velocity's wave part, moving Z, theta and the wave phase at their
    rates: pitching (theta' = 0.05 rad/s at theta = 0.04 rad) in a 2 m regular head wave, with
    the deck dry and under water. To 1e-6 relative (dt = 1e-4 s: O(dt^2) ~ 1e-8, rounding
    ~1e-12 / dt)."""
    hull, nl = wigley
    f = nl.station
    i = len(nl.tables.x) // 2
    cap = float(nl.station_constants[i][2])
    omega, amp, zd, thd = 0.6, 2.0, 0.3, 0.05
    k = omega**2 / G
    z0 = (cap + 1.0) if deck == "under water" else 0.2
    kb = np.array([0.02, 0.04, 0.06, 0.08, 0.1])

    def at(t):
        th = 0.04 + thd * t
        glob = dict.fromkeys(GLOB_NAMES, 0.0)
        glob.update(Z=z0 + zd * t, Zd=zd, c=math.cos(th), s=math.sin(th), thd=thd,
                    wph=0.3 + omega * t, amp=amp, om=omega, k=k, kc=-k, cosmu=-1.0,
                    omega_e=omega, rad_on=1.0)
        r = np.asarray(f(float(i), nl.station_constants[i],
                         np.array([glob[n] for n in GLOB_NAMES]), 1.0, 0.1,
                         np.zeros(f.size1_in(5)), kb)).ravel()
        out = {n: r[j] for j, n in enumerate(OUT_NAMES)}
        # w = Z' c - x theta' + U s - v_w: the wave part v_w from w
        out["v_w"] = zd * glob["c"] - float(nl.tables.x[i]) * thd - out["w"]
        return out

    mid, lo, hi = at(0.0), at(-1e-4), at(1e-4)
    assert (mid["h"] > cap) == (deck == "under water")
    for rate, value in (("hd", "h"), ("wdot", "v_w")):
        fd = (hi[value] - lo[value]) / 2e-4
        assert mid[rate] == pytest.approx(fd, rel=1e-6, abs=1e-9), rate
        assert abs(fd) > 1e-3


def test_waterline_width_rate_is_the_slope_of_b(wigley):
    """db_dh (the forefoot's flat-plate pressure term, computed inside the strip so that the
    outputs need no derivative through the call) equals the central difference of b over h
    at three immersions of the forefoot station: to 1e-6 relative (the difference's O(dh^2)
    error on the cubic table, dh = 1e-4 m, and rounding ~1e-12 / dh)."""
    hull, nl = wigley
    i = int(np.argmax(nl.tables.x)) - 1      # near the bow
    rates = []
    for z in (-3.0, 0.0, 2.0):   # the Wigley is wall-sided at the design waterline only
        lo, mid, hi = (_station_call(nl, i, z + d) for d in (-1e-4, 0.0, 1e-4))
        slope = (hi["b"] - lo["b"]) / (hi["h"] - lo["h"])
        assert mid["db_dh"] == pytest.approx(slope, rel=1e-6, abs=1e-9)
        rates.append(abs(mid["db_dh"]))
    assert max(rates) > 1e-2       # the width does change with immersion there


def test_energy_form_option(wigley):
    """Built with energy_form the model has the parameter; at its start value 0 the ODE is
    the default model's (the same equations: to rounding, 1e-12 of the largest rate)."""
    hull, nl = wigley
    assert "model.added_mass.energy_form" not in [v.name for v in nl.model.parameters]
    nl_e = build_nonlinear(hull, NonlinearOptions(sections_method="lewis", tables=nl.tables,
                                                  energy_form=True))
    names_e = [v.name for v in nl_e.model.parameters]
    assert "model.added_mass.energy_form" in names_e
    u = nl.model.defaults("inputs")
    u[nl.model.index("inputs", "wave.amplitude")] = 2.0
    u[nl.model.index("inputs", "wave.omega")] = 0.7
    x = np.array([0.5, 0.03, 0.1, 0.4, -0.02, 0.05, 0.3])
    f0 = np.asarray(nl.model.ode(x, u, nl.model.defaults("parameters"))).ravel()
    f1 = np.asarray(nl_e.model.ode(x, u, nl_e.model.defaults("parameters"))).ravel()
    assert np.max(np.abs(f1 - f0)) < 1e-12 * np.max(np.abs(f0))
    p_on = nl_e.model.defaults("parameters")
    p_on[names_e.index("model.added_mass.energy_form")] = 1.0
    f2 = np.asarray(nl_e.model.ode(x, u, p_on)).ravel()
    assert np.max(np.abs(f2 - f0)) > 1e-6 * np.max(np.abs(f0))   # the terms are there


def test_ode_code_does_not_grow_with_the_stations(tmp_path):
    """The strip is one Function called per station: the ODE's own operations grow by a
    call and a few sums per station (< 150 a station, against ~2400 inside the strip and
    ~4200 a station when it was unrolled), and the strip Function is the same size for 11
    and 21 stations (its tables are shared inputs, not code; constants not counted: CasADi
    stores an equal constant once, and the station count's clamp bound 10 can coincide with
    a series coefficient)."""
    sizes, strip = {}, {}
    for n in (11, 21):
        hull = load_hull(str(hull_file(tmp_path, n)))
        nl = build_nonlinear(hull)
        sizes[n] = nl.model.ode.n_instructions()
        f = nl.station
        strip[n] = sum(f.instruction_id(k) != ca.OP_CONST for k in range(f.n_instructions()))
        calls = str(nl.model.ode.instructions_sx()).count("nl_station(")
        assert calls == n
    assert (sizes[21] - sizes[11]) / 10 < 150
    assert strip[21] == strip[11]
    assert strip[21] > 1000   # the physics is in the strip


def test_build_counts_the_strips_in_the_derivative_limit(wigley):
    """The FMU builder's cost of a model evaluation includes the functions it calls: the
    ODE costs at least S strips (n_instructions alone counts each call as one), so the
    nonlinear FMU's Jacobians w.r.t. inputs stay above the limit and are not generated
    (providesDirectionalDerivative false, as before the strip was written once)."""
    from build_fmu import codegen

    hull, nl = wigley
    n_st = len(nl.tables.x)
    assert nl.model.ode.n_instructions() < n_st * nl.station.n_instructions()
    assert codegen.instruction_cost(nl.model.ode) > n_st * nl.station.n_instructions()
    assert not codegen.provides_derivatives(nl.model)


def test_zero_amplitude_variant_is_the_model_at_zero_amplitude():
    """SymbolicModel.zero_input_variant (the model built without the regular wave's terms,
    which the FMU evaluates while wave.amplitude = 0) gives the full model's derivatives and
    outputs bit for bit at wave.amplitude = 0 in an irregular sea, at random states (some
    with the deck under water): the left-out terms are exact zeros there. Its strip has fewer
    operations, the strips' included (measured 19 237 against 21 561 for the ODE at 11
    stations: the regular wave's decay, series, Smith factor and orbital velocity)."""
    from nonlinear_helpers import shallow_wigley

    from seakeep_model.hull import loads_hull
    from seakeep_model.motion.timedomain import InputBuilder
    from seakeep_model.waves import synthesize_components

    nl = build_nonlinear(loads_hull(shallow_wigley(11)),
                         NonlinearOptions(sections_method="lewis", n_coarse=10))
    m, v = nl.model, nl.model.zero_input_variant
    assert v.input == "wave.amplitude"
    sea = synthesize_components(hs=4.0, tp=10.0, direction_deg=150.0, n=50, seed=1)
    build = InputBuilder(m, sea, 5.0, None)
    p = m.defaults("parameters")
    rng = np.random.default_rng(1)
    for t in rng.uniform(0.0, 100.0, 6):
        u = build(np.array([t]))[0]
        assert u[m.index("inputs", "wave.amplitude")] == 0.0
        x = rng.normal(size=m.nx) * np.array([1.0, 0.05, 0.1, 0.5, 0.05, 0.1, 1.0])
        x[0] += 3.0 * rng.uniform()
        np.testing.assert_array_equal(np.asarray(v.ode(x, u, p)), np.asarray(m.ode(x, u, p)))
        np.testing.assert_array_equal(np.asarray(v.out(x, u, p)), np.asarray(m.out(x, u, p)))
    u[m.index("inputs", "wave.amplitude")] = 0.5     # and it is not the model at a != 0
    assert np.max(np.abs(np.asarray(v.ode(x, u, p)) - np.asarray(m.ode(x, u, p)))) > 1e-6
    # its evaluation costs fewer operations (the strips' included)
    from build_fmu.codegen import instruction_cost

    assert str(v.ode.instructions_sx()).count("nl_station_calm(") == 11
    assert instruction_cost(v.ode) < 0.95 * instruction_cost(m.ode)
