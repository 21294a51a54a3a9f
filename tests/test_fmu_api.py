"""The FMU's API behaviour through FMPy's low-level classes and a C driver: errors with log
messages naming the variable, the FMI state machine, FMU state round trips, independent
instances, communication steps 0.01-0.5 s, the integrator's order, sanitizers, warnings."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    defaultCallbacks,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Slave
from test_fmu_shared import synthetic_fmus

from build_fmu.build import FMU_SRC, fmi_headers_dir

HAND_WRITTEN = ("sk_instance.c", "sk_integrator.c", "sk_excitation.c", "sk_events.c", "fmi2.c",
                "fmi3.c")


@pytest.fixture(scope="module")
def built():
    out = {v: (p, read_model_description(p), extract(p)) for v, p in synthetic_fmus().items()}
    yield out
    for _, _, unzipped in out.values():
        shutil.rmtree(unzipped, ignore_errors=True)


class Fmu2:
    """An FMI 2 CS instance that records its log messages."""

    def __init__(self, built, name="ship", cs=True):
        path, md, unzipped = built[2]
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.messages: list[tuple[int, str]] = []
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(self._log)
        cb.allocateMemory = defaultCallbacks.allocateMemory
        cb.freeMemory = defaultCallbacks.freeMemory
        self._cb = cb
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(callbacks=cb)

    def _log(self, env, name, status, category, message):
        self.messages.append((status, message.decode()))

    def init(self, **values):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.set(**values)
        self.fmu.exitInitializationMode()
        return self

    def set(self, **values):
        for k, v in values.items():
            name = k.replace("__", ".")
            if isinstance(v, int) and not isinstance(v, bool):
                self.fmu.setInteger([self.vr[name]], [v])
            else:
                self.fmu.setReal([self.vr[name]], [float(v)])

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def steps(self, t0, n, h, names=("motion.heave", "motion.roll")):
        out = []
        for i in range(n):
            self.fmu.doStep(t0 + i * h, h)
            out.append(self.get(*names))
        return np.array(out)

    def expect_error(self, call, *words):
        self.messages.clear()
        with pytest.raises(FMICallException) as err:
            call()
        assert err.value.status >= 2   # Discard or Error
        text = " ".join(m for _, m in self.messages)
        for w in words:
            assert w in text, (w, text)


WAVE = {"wave__amplitude": 1.0, "wave__omega": 0.6, "wave__heading": 150.0}


def test_nan_input_is_an_error_naming_the_variable(built):
    f = Fmu2(built).init(**WAVE)
    f.expect_error(lambda: f.fmu.setReal([f.vr["wave.amplitude"]], [float("nan")]),
                   "wave.amplitude", "not finite")
    f.expect_error(lambda: f.fmu.doStep(0.0, 0.1), "Error state")  # stays in the error state


def test_negative_hs_and_bad_parameters(built):
    f = Fmu2(built)
    f.fmu.setupExperiment(startTime=0.0)
    f.fmu.enterInitializationMode()
    f.expect_error(lambda: f.fmu.setReal([f.vr["sea.Hs"]], [-1.0]), "sea.Hs", "minimum 0")
    g = Fmu2(built)
    g.expect_error(lambda: g.fmu.setReal([g.vr["solver.max_step"]], [0.0]),
                   "solver.max_step", "> 0")
    h = Fmu2(built).init()
    h.expect_error(lambda: h.fmu.setReal([h.vr["sea.Hs"]], [2.0]), "sea.Hs", "cannot be set")
    k = Fmu2(built).init()
    k.expect_error(lambda: k.fmu.setReal([k.vr["motion.heave"]], [1.0]), "motion.heave",
                   "computed")


def test_step_size_unknown_vr_and_wrong_type(built):
    f = Fmu2(built).init()
    f.expect_error(lambda: f.fmu.doStep(0.0, 0.0), "communicationStepSize", "> 0")
    g = Fmu2(built).init()
    g.expect_error(lambda: g.fmu.doStep(0.0, -0.1), "communicationStepSize")
    h = Fmu2(built).init()
    h.expect_error(lambda: h.fmu.getReal([987654]), "unknown value reference 987654")
    k = Fmu2(built).init()
    k.expect_error(lambda: k.fmu.getReal([k.vr["sea.components"]]), "sea.components",
                   "Integer, not Real")
    m = Fmu2(built).init()
    m.expect_error(lambda: m.fmu.doStep(5.0, 0.1), "currentCommunicationPoint")


def test_calls_out_of_order(built):
    f = Fmu2(built)
    f.expect_error(lambda: f.fmu.doStep(0.0, 0.1), "fmi2DoStep", "out of order", "Instantiated")
    g = Fmu2(built)
    g.expect_error(lambda: g.fmu.exitInitializationMode(), "fmi2ExitInitializationMode",
                   "out of order")
    h = Fmu2(built).init()
    h.fmu.terminate()
    h.expect_error(lambda: h.fmu.doStep(0.0, 0.1), "Terminated")


def test_fmi3_errors_are_logged(built):
    path, md, unzipped = built[3]
    vr = {v.name: v.valueReference for v in md.modelVariables}
    messages = []
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="s3")
    fmu.instantiate(logMessage=lambda env, status, cat, msg: messages.append(msg.decode()))
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setFloat64([vr["sea.Hs"]], [-2.0])
    assert any("sea.Hs" in m and "minimum" in m for m in messages)
    fmu.freeInstance()


def test_fmu_state_round_trips_exactly(built):
    f = Fmu2(built).init(sea__spectrum=1, sea__Hs=3.0, sea__components=40, **WAVE)
    f.steps(0.0, 50, 0.1)
    state = f.fmu.getFMUState()
    first = f.steps(5.0, 30, 0.1)
    f.fmu.setFMUState(state)
    again = f.steps(5.0, 30, 0.1)
    assert np.array_equal(first, again)
    blob = f.fmu.serializeFMUState(state)
    restored = f.fmu.deserializeFMUState(blob)
    f.fmu.setFMUState(restored)
    third = f.steps(5.0, 30, 0.1)
    assert np.array_equal(first, third)
    f.expect_error(lambda: f.fmu.deserializeFMUState(blob[:-8]), "not a state")


def test_two_instances_are_independent(built):
    a, b = Fmu2(built, "a").init(**WAVE), Fmu2(built, "b").init(
        wave__amplitude=2.0, wave__omega=0.9, wave__heading=90.0)
    ya, yb = [], []
    for i in range(40):
        ya.append(a.steps(i * 0.1, 1, 0.1)[0])
        yb.append(b.steps(i * 0.1, 1, 0.1)[0])
    solo = Fmu2(built, "solo").init(**WAVE).steps(0.0, 40, 0.1)
    assert np.array_equal(np.array(ya), solo)
    assert not np.allclose(np.array(ya), np.array(yb))


@pytest.mark.parametrize(("h", "tol"), [(0.5, 1e-9), (0.01, 1e-3)])
def test_communication_steps_stable(built, h, tol):
    """Communication steps of 0.5 s (10 substeps of solver.max_step = 0.05 s: the same grid
    as 0.05 s steps, so equal to rounding, 1e-9 of the range) and 0.01 s (substeps of 0.01 s:
    differs from the 0.05 s run by that run's own SDIRK2 error, ~(w h)^2 / 12 ~ 1e-4 of the
    range; 1e-3 allowed) give the same motion at common times."""
    ref = Fmu2(built).init(**WAVE).steps(0.0, 400, 0.05)[9::10]     # every 0.5 s
    n = int(round(20.0 / h))
    y = Fmu2(built).init(**WAVE).steps(0.0, n, h)
    every = int(round(0.5 / h))
    y = y[every - 1::every]
    assert len(y) == len(ref)
    for j in range(2):
        assert np.max(abs(y[:, j] - ref[:, j])) < tol * np.ptp(ref[:, j])


def test_large_internal_step_is_stable(built):
    """solver.max_step = 0.5 s (one SDIRK2 step per communication step): L-stability keeps
    the stiff radiation states bounded; heave within 5 % of the 0.05 s result."""
    fine = Fmu2(built).init(**WAVE).steps(0.0, 1200, 0.05)[9::10]
    coarse = Fmu2(built).init(solver__max_step=0.5, **WAVE).steps(0.0, 120, 0.5)
    assert np.all(np.isfinite(coarse))
    assert np.max(abs(coarse[-40:, 0] - fine[-40:, 0])) < 0.05 * np.ptp(fine[-40:, 0])


def test_sdirk2_second_order(built):
    """Halving solver.max_step divides the error at t = 20 s by 4 (order 2): ratio within
    [3.5, 4.5] (asymptotic regime: w h <= 0.06)."""
    def heave_at_20(max_step):
        f = Fmu2(built).init(solver__max_step=max_step, **WAVE)
        return f.steps(0.0, 20, 1.0)[-1]

    ref = heave_at_20(0.1 / 32)
    e1 = np.linalg.norm(heave_at_20(0.1) - ref)
    e2 = np.linalg.norm(heave_at_20(0.05) - ref)
    assert 3.5 < e1 / e2 < 4.5, e1 / e2


def _compile(args, cwd):
    res = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return res


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
def test_hand_written_c_compiles_without_warnings(tmp_path):
    inc = fmi_headers_dir()
    for f in HAND_WRITTEN + ("sk_waves.c",):
        res = _compile(["gcc", "-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror",
                        "-DSK_HAVE_WAVES", "-I", str(FMU_SRC), "-I", str(inc), "-c",
                        str(FMU_SRC / f), "-o", str(tmp_path / "x.o")], tmp_path)
        assert res.stderr == ""


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
def test_c_driver_under_address_and_undefined_sanitizers(built, tmp_path):
    """fmu_src/driver/sk_driver.c drives the FMI 2 binary's sources (interleaved instances,
    state round trip and serialization, bad values, wrong GUID) with ASan + UBSan."""
    src = Path(built[2][2]) / "sources"
    for f in ("model_data.c", "skm_casadi.c"):   # generated: plain, fast
        _compile(["gcc", "-std=c99", "-O0", "-w", "-c", str(src / f), "-o",
                  str(tmp_path / (f + ".o"))], tmp_path)
    exe = tmp_path / "driver"
    _compile(["gcc", "-std=c99", "-g", "-O1", "-fsanitize=address,undefined",
              "-fno-sanitize-recover=all", "-DSK_HAVE_WAVES", "-I", str(src),
              str(FMU_SRC / "driver" / "sk_driver.c"),
              *[str(src / f) for f in ("fmi2.c", "sk_instance.c", "sk_integrator.c",
                                       "sk_excitation.c", "sk_derivatives.c", "sk_events.c",
                                       "sk_waves.c")],
              str(tmp_path / "model_data.c.o"), str(tmp_path / "skm_casadi.c.o"),
              "-o", str(exe), "-lm"], tmp_path)
    res = subprocess.run([str(exe), "check"], capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "0 failures" in res.stdout and "runtime error" not in res.stderr


def test_rounded_step_sizes_are_not_split(built):
    """An importer at t = 1e4 s passes h = t_{i+1} - t_i, which differs from 0.05 by rounding
    (~1e-12 relative); such steps must not be split into two substeps. Free heave decay is
    time-invariant, so it must match the run from t = 0 to 1e-9 of its range (the old
    behaviour, splitting, differed by the SDIRK2 error, ~1e-5)."""
    def decay(t0):
        f = Fmu2(built)
        f.fmu.setupExperiment(startTime=t0)
        f.fmu.enterInitializationMode()
        f.fmu.setReal([f.vr["state.motion.heave"]], [0.5])
        f.fmu.exitInitializationMode()
        out = []
        for i in range(200):
            a, b = t0 + i * 0.05, t0 + (i + 1) * 0.05
            f.fmu.doStep(a, b - a)
            out.append(f.get("motion.heave"))
        return np.array(out)[:, 0]

    ref, late = decay(0.0), decay(1.0e4)
    assert np.max(abs(late - ref)) < 1e-9 * np.ptp(ref)


def test_speed_change_keeps_the_wave_continuous(built):
    """ship.speed changing at t1 rebases the travelled distance X(t): the elevation at the
    origin is a cos(k X cos mu - w t) with X = U (t - t1) after the change (earth-fixed wave
    seen from the moving ship), continuous at t1; 1e-9 m for rounding."""
    a, w, mu, u, t1 = 1.5, 0.7, 150.0, 8.0, 3.0
    k = w**2 / 9.81
    f = Fmu2(built).init(wave__amplitude=a, wave__omega=w, wave__heading=mu)
    f.steps(0.0, 30, 0.1)
    f.set(ship__speed=u)
    t = t1 + 0.1 * np.arange(1, 41)
    zeta = f.steps(t1, 40, 0.1, names=("wave.elevation",))[:, 0]
    expect = a * np.cos(k * u * (t - t1) * np.cos(np.radians(mu)) - w * t)
    assert np.max(abs(zeta - expect)) < 1e-9


def test_fmi3_state_round_trip(built):
    path, md, unzipped = built[3]
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="s3")
    fmu.instantiate()
    fmu.enterInitializationMode()
    fmu.setFloat64([vr["wave.amplitude"], vr["wave.omega"]], [1.0, 0.6])
    fmu.exitInitializationMode()

    def steps(t0):
        out = []
        for i in range(20):
            fmu.doStep(t0 + 0.1 * i, 0.1)
            out.append(fmu.getFloat64([vr["motion.heave"], 0]))
        return np.array(out)

    steps(0.0)
    blob = fmu.serializeFMUState(fmu.getFMUState())
    first = steps(2.0)
    fmu.setFMUState(fmu.deserializeFMUState(blob))
    assert np.array_equal(first, steps(2.0))
    assert first[-1, 1] == pytest.approx(4.0)   # value reference 0 is time
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.skipif(shutil.which("gcc") is None or shutil.which("nm") is None,
                    reason="needs gcc and nm")
def test_fmi3_rebuilds_from_its_sources_and_build_description(built, tmp_path):
    """sources/ plus sources/buildDescription.xml are enough to rebuild the FMI 3 binary:
    compile exactly the listed files with the listed definitions, link, and find every FMI 3
    function exported (and no runtime symbol leaking: -fvisibility=hidden)."""
    import xml.etree.ElementTree as ET

    src = Path(built[3][2]) / "sources"
    bc = ET.parse(src / "buildDescription.xml").getroot().find("BuildConfiguration")
    files = [e.get("name") for e in bc.iter("SourceFile")]
    defines = [f"-D{e.get('name')}" for e in bc.iter("PreprocessorDefinition")]
    lib = tmp_path / "rebuilt.so"
    _compile(["gcc", "-std=c99", "-O0", "-w", "-shared", "-fPIC", "-fvisibility=hidden",
              *defines, "-I", str(src), *[str(src / f) for f in files], "-o", str(lib),
              "-lm"], tmp_path)
    syms = subprocess.run(["nm", "-D", "--defined-only", str(lib)], capture_output=True,
                          text=True).stdout
    exported = {line.split()[-1] for line in syms.splitlines() if " T " in line}
    header = (fmi_headers_dir() / "fmi3Functions.h").read_text()
    wanted = {w.rstrip(";") for line in header.splitlines() if line.startswith("FMI3_Export")
              for w in line.split()[2:3]}
    assert len(wanted) > 60 and wanted <= exported
    assert not any(s.startswith(("sk_", "skm_")) for s in exported)
