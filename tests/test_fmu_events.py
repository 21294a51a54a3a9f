"""Event counters and peaks of the nonlinear FMU (fmu_src/sk_events.c): event.<flag>.count
(rising edges of event.bow_emergence / event.slamming / event.green_water) and the peaks of
seakeep_model.motion.nonlinear.events.PEAK_RULES, sampled at every accepted substep.

One FMU (FMI 2) of the nonlinear model of a Wigley hull of draft 4 m (freeboard 8 m) is built
for the module (~100 s). Head seas lambda = L at 5 m/s, as in
tests/test_nonlinear_heave_pitch.py::test_bow_emergence_and_slamming_grow_with_wave_amplitude:
the forefoot stays wet at a = 1.5 m, emerges and slams at 2 m, and at 2.5 m the bow also
takes green water.
"""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from nonlinear_helpers import shallow_wigley

from build_fmu import build_fmu
from build_fmu.variables import build_table
from seakeep_model.hull import loads_hull
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear_model
from seakeep_model.motion.nonlinear.events import PEAK_RULES, sampled_events

G = 9.81
FLAGS = ["event.bow_emergence", "event.slamming", "event.green_water"]
SOURCES = ["slam.keel_immersion", "slam.relative_velocity", "slam.pressure",
           "bow.relative_motion"]
COUNTS = [f"{f}.count" for f in FLAGS]
PEAKS = [r.name for r in PEAK_RULES]
OMEGA = math.sqrt(G * 2 * math.pi / 100.0)   # lambda = L = 100 m
SPEED = 5.0


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    """The nonlinear FMU of the shallow Wigley with 11 stations (builds in ~50 s against
    ~130 s for 21; the event counts and peaks checked here are the same rules either way)."""
    model = build_nonlinear_model(loads_hull(shallow_wigley(11)),
                                  NonlinearOptions(sections_method="lewis", n_coarse=10))
    path = build_fmu(model, tmp_path_factory.mktemp("events") / "nl.fmu", 2, osp_beside=False)
    md = read_model_description(str(path))
    unzipped = extract(str(path))
    yield model, md, unzipped, str(path)
    shutil.rmtree(unzipped, ignore_errors=True)


class Run:
    """One FMI 2 CS instance in head seas lambda = L at 5 m/s, recording the flags and the
    peak sources after every communication step."""

    def __init__(self, fmu, amplitude, max_step=0.05, heave0=0.0):
        model, md, unzipped, _ = fmu
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.f = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName="ev")
        self.f.instantiate()
        self.values = {"wave.amplitude": amplitude, "wave.omega": OMEGA,
                       "wave.heading": 180.0, "ship.speed": SPEED, "solver.max_step": max_step,
                       "state.motion.heave": heave0}
        self.t = 0.0
        self.init()

    def init(self):
        self.f.setupExperiment(startTime=0.0)
        self.f.enterInitializationMode()
        self.f.setReal([self.vr[n] for n in self.values], list(self.values.values()))
        self.f.exitInitializationMode()
        self.t = 0.0
        self.samples = [self.sample()]

    def sample(self):
        return self.f.getReal([self.vr[n] for n in FLAGS + SOURCES])

    def steps(self, n, h=0.05):
        for _ in range(n):
            self.f.doStep(self.t, h)
            self.t += h
            self.samples.append(self.sample())
        return self

    def events(self) -> dict[str, float]:
        counts = self.f.getInteger([self.vr[n] for n in COUNTS])
        peaks = self.f.getReal([self.vr[n] for n in PEAKS])
        return dict(zip(COUNTS + PEAKS, [float(c) for c in counts] + list(peaks), strict=True))

    def python_events(self, model) -> dict[str, float]:
        arr = np.array(self.samples)
        return sampled_events({n: arr[:, j] for j, n in enumerate(FLAGS + SOURCES)},
                              model.info)

    def close(self):
        self.f.terminate()
        self.f.freeInstance()


def test_model_description_declares_counters_and_peaks(fmu):
    """Every flag output has an Integer counter and the four peaks exist, as discrete outputs
    that say how they are sampled; Model Exchange asks for fmi2CompletedIntegratorStep (the
    sampling point there); a model without flags (the linear one) gets none of them."""
    from test_fmu_shared import synthetic_model

    _, md, _, _ = fmu
    by_name = {v.name: v for v in md.modelVariables}
    for name in COUNTS:
        v = by_name[name]
        assert (v.type, v.causality, v.variability) == ("Integer", "output", "discrete")
        assert "rising edges" in v.description and "substep" in v.description
    units = {"event.bow_emergence.peak": "m", "event.slamming.peak_velocity": "m/s",
             "event.slamming.peak_pressure": "Pa", "event.green_water.peak": "m"}
    for name, unit in units.items():
        v = by_name[name]
        assert (v.type, v.causality, v.variability, v.unit) == ("Real", "output", "discrete",
                                                                unit)
        assert "solver.max_step" in v.description
    assert md.modelExchange.completedIntegratorStepNotNeeded is False
    linear = build_table(synthetic_model())
    assert linear.events is None
    assert not any(v.name.endswith(".count") or v.origin == "events" for v in linear.variables)


def test_counts_and_peaks_equal_python_on_the_same_samples(fmu):
    """solver.max_step = communication step: the FMU's samples are the recorded outputs, so
    count_events' sampled rule (seakeep_model.motion.nonlinear.events.sampled_events) on the
    FMU's own flags and sources gives the FMU's counts and peaks exactly (same doubles, same
    comparisons). At 2.5 m the bow emerges and slams once per encounter (T_e = 5.7 s) and
    takes green water; a slam is a re-entry faster than Ochi's 0.093 sqrt(g L)."""
    model = fmu[0]
    for amplitude in (2.0, 2.5):
        r = Run(fmu, amplitude).steps(800)   # 40 s
        fm, py = r.events(), r.python_events(model)
        r.close()
        assert fm == py
    assert fm["event.bow_emergence.count"] >= 5 and fm["event.slamming.count"] >= 1
    assert fm["event.green_water.count"] >= 1
    assert fm["event.slamming.peak_velocity"] > 0.093 * math.sqrt(G * 100.0)
    assert fm["event.slamming.peak_pressure"] > 0.0


def test_model_exchange_counts_at_completed_integrator_steps(fmu):
    """Model Exchange (FMPy, explicit Euler at 0.01 s, outputs recorded after every step):
    the FMU samples at fmi2CompletedIntegratorStep, which comes right before each recorded
    row, so its counts and peaks equal sampled_events on the recorded flags and sources."""
    model, _, _, path = fmu
    res = simulate_fmu(path, fmi_type="ModelExchange", solver="Euler", step_size=0.01,
                       output_interval=0.01, stop_time=30.0,
                       start_values={"wave.amplitude": 2.5, "wave.omega": OMEGA,
                                     "wave.heading": 180.0, "ship.speed": SPEED},
                       output=FLAGS + SOURCES + COUNTS + PEAKS)
    fm = {n: float(res[n][-1]) for n in COUNTS + PEAKS}
    assert fm == sampled_events({n: res[n] for n in FLAGS + SOURCES}, model.info)
    assert fm["event.bow_emergence.count"] >= 3 and fm["event.green_water.count"] >= 1


def test_no_events_in_calm_water_and_small_waves_more_with_amplitude(fmu):
    """Calm water (heave released from 0.3 m) and waves up to 1.5 m: no counts, peaks 0.
    Larger waves: the bow emerges (about once per encounter) and the emergence and green-water
    peaks grow with the amplitude. max_step 0.01 s: the slamming flag (keel within 5 % of the
    draft of re-entry, faster than the threshold) lasts ~0.2 m / 7 m/s = 0.03 s at 2.5 m, less
    than a 0.05 s substep."""
    quiet = [Run(fmu, 0.0, heave0=0.3)] + [Run(fmu, a) for a in (0.5, 1.5)]
    for r in quiet:
        ev = r.steps(800).events()
        r.close()
        assert all(v == 0.0 for v in ev.values()), ev
    rough = {}
    for a in (2.0, 2.5):
        r = Run(fmu, a, max_step=0.01).steps(600)   # 30 s
        rough[a] = r.events()
        r.close()
    lo, hi = rough[2.0], rough[2.5]
    assert lo["event.bow_emergence.count"] >= 5 and hi["event.bow_emergence.count"] >= 5
    assert hi["event.slamming.count"] >= lo["event.slamming.count"] >= 1
    assert lo["event.green_water.count"] == 0 and hi["event.green_water.count"] >= 1
    assert hi["event.bow_emergence.peak"] > lo["event.bow_emergence.peak"] > 0.0
    assert hi["event.slamming.peak_velocity"] > lo["event.slamming.peak_velocity"]
    assert hi["event.green_water.peak"] > lo["event.green_water.peak"] == 0.0


def test_state_save_restore_continues_the_counters_exactly(fmu):
    """After events have been counted: a state taken (and one serialized and read back into a
    second instance) continues to the same counts and peaks, bit for bit, as the run that
    went on; the counters at the snapshot are restored, not kept from later."""
    a = Run(fmu, 2.5).steps(400)                      # 20 s: some events counted
    at_snapshot = a.events()
    assert at_snapshot["event.bow_emergence.count"] >= 2
    state = a.f.getFMUstate()
    blob = a.f.serializeFMUstate(state)
    t0 = a.t
    first = a.steps(400).events()
    assert first["event.bow_emergence.count"] > at_snapshot["event.bow_emergence.count"]
    a.f.setFMUstate(state)
    assert a.events() == at_snapshot
    a.t = t0
    again = a.steps(400).events()
    b = Run(fmu, 2.5)
    b.f.setFMUstate(b.f.deSerializeFMUstate(blob))
    b.t = t0
    restored = b.steps(400).events()
    a.f.freeFMUstate(state)
    a.close()
    b.close()
    assert again == first and restored == first


def test_reset_zeroes_the_counters_and_a_rerun_repeats_them(fmu):
    """fmi2Reset returns every counter and peak to 0; the same run again gives the same
    counts and peaks."""
    r = Run(fmu, 2.5).steps(400)
    first = r.events()
    assert first["event.bow_emergence.count"] >= 2
    r.f.reset()
    r.init()
    assert all(v == 0.0 for v in r.events().values())
    again = r.steps(400).events()
    r.close()
    assert again == first


def test_events_function_is_the_models_own_outputs(fmu):
    """The small generated functions (build_fmu.codegen.event_functions) give exactly the
    model's flag outputs and the peak quantities of its outputs, at states with the keel wet,
    emerged and re-entering; also with the bow freeboard in info['nonlinear'], where the
    combined (switched) model keeps it."""
    import dataclasses

    from build_fmu.codegen import event_functions, event_rows
    from seakeep_model.motion.nonlinear.events import peak_quantity

    nl = fmu[0]
    as_combined = dataclasses.replace(nl, info={"nonlinear": dict(nl.info)})
    rng = np.random.default_rng(5)
    for model in (nl, as_combined):
        flags, ungated, gated = event_rows(model)
        assert flags == FLAGS and len(ungated) + len(gated) == len(PEAK_RULES)
        ev, ev_gated = event_functions(model)
        names = [v.name for v in model.outputs]
        u = model.defaults("inputs")
        for k, v in {"wave.amplitude": 2.5, "wave.omega": OMEGA, "ship.speed": SPEED}.items():
            u[model.index("inputs", k)] = v
        p = model.defaults("parameters")
        seen = set()
        for _ in range(300):
            x = np.zeros(model.nx)
            x[:6] = rng.normal(0.0, [1.0, 0.05, 0.05, 2.0, 0.1, 0.1])   # m, rad, m/s, rad/s
            x[6] = rng.uniform(0.0, 2 * math.pi)                         # wave phase
            y = np.asarray(model.out(x, u, p)).ravel()
            e = np.asarray(ev(x, u, p)).ravel()
            g = np.asarray(ev_gated(x, u, p)).ravel()
            want = [y[names.index(f)] for f in flags]
            want += [peak_quantity(r, y[names.index(r.source)], model.info) for r in ungated]
            assert list(e) == want
            assert list(g) == [y[names.index(r.source)] for r in gated]
            seen.update(f for f, on in zip(flags, e[:3], strict=True) if on)
        assert seen == set(FLAGS)   # every flag was 1 somewhere: the comparison meant something
