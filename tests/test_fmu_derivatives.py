"""Directional and adjoint derivatives of the FMU (fmu_src/sk_derivatives.c) through FMPy,
against central finite differences of the FMU's own derivatives and outputs.

The point is chosen away from the model's kinks, so that a central difference is exact to
round-off: roll rate p = 0.05 rad/s (|p| p is smooth there and quadratic, which a central
difference differentiates exactly), actuators inside their clip limits, and the wave runtime's
linear interpolation of the excitation table between its nodes (ship.speed 3 m/s between 0 and
5, wave.omega 0.62 between 0.60 and 0.65 rad/s, wave.heading 100 deg between 90 and 120).
"""

from __future__ import annotations

import ctypes
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model
from test_fmu_shared import synthetic_fmus

INPUTS = {"ship.speed": 3.0, "fin.angle": 0.05, "rudder.angle": -0.03,
          "force.external.k": 2.0e5, "force.external.y": 1.0e4,
          "wave.amplitude": 0.8, "wave.omega": 0.62, "wave.heading": 100.0}
TUNABLE = ("model.damping.extra.roll", "model.restoring.extra.heave",
           "model.roll_damping.quadratic")
QUADRATIC_ROLL_DAMPING = 5.0e7   # N.m.s2/rad2 (the synthetic database has none)
TIME = 3.7   # s: wave phases away from 0


@pytest.fixture(scope="module")
def built():
    out = {v: (read_model_description(p), extract(p)) for v, p in synthetic_fmus().items()}
    yield out
    for _, d in out.values():
        shutil.rmtree(d, ignore_errors=True)


def _vrs(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def _state_start(nx: int) -> np.ndarray:
    """A state away from kinks: roll rate 0.05 rad/s, small motions, radiation states."""
    rng = np.random.default_rng(3)
    x = 0.01 * rng.standard_normal(nx)
    x[9] = 0.05      # velocity.roll
    return x


class MeInstance:
    """An FMI 2 or 3 Model Exchange instance in continuous-time mode at the test point."""

    def __init__(self, built, version: int, parameters: dict[str, float] | None = None):
        md, d = built[version]
        self.md, self.vr = md, _vrs(md)
        cls = FMU2Model if version == 2 else FMU3Model
        self.fmu = cls(guid=md.guid, unzipDirectory=d,
                       modelIdentifier=md.modelExchange.modelIdentifier, instanceName="dd")
        self.version = version
        f = self.fmu
        if version == 2:
            f.instantiate()
            f.setupExperiment(startTime=0.0)
        else:
            f.instantiate()
        f.enterInitializationMode()
        self.set_real(self.vr["model.roll_damping.quadratic"], QUADRATIC_ROLL_DAMPING)
        for name, value in (parameters or {}).items():
            self.set_real(self.vr[name], value)
        f.exitInitializationMode()
        if version == 2:
            f.newDiscreteStates()
        else:
            f.updateDiscreteStates()
        f.enterContinuousTimeMode()
        f.setTime(TIME)
        self.nx = md.numberOfContinuousStates
        self.x = _state_start(self.nx)
        self.set_states(self.x)
        for n, value in INPUTS.items():
            self.set_real(self.vr[n], value)
        self.ders = [v for v in md.modelVariables if v.name.startswith("der(")]
        self.states = [v for v in md.modelVariables
                       if any(d.derivative is v for d in self.ders)]
        self.outs = [v for v in md.modelVariables if v.causality == "output"]

    def set_states(self, x):
        self.fmu.setContinuousStates((ctypes.c_double * len(x))(*x), len(x))

    def unknown_values(self) -> np.ndarray:
        f = self.fmu
        dx = (ctypes.c_double * self.nx)()
        if self.version == 2:
            f.getDerivatives(dx, self.nx)
        else:
            f.getContinuousStateDerivatives(dx, self.nx)
        y = f.getReal([v.valueReference for v in self.outs]) if self.version == 2 else \
            f.getFloat64([v.valueReference for v in self.outs])
        return np.concatenate([np.asarray(dx), np.asarray(y)])

    def set_real(self, vr, value):
        if self.version == 2:
            self.fmu.setReal([vr], [value])
        else:
            self.fmu.setFloat64([vr], [value])

    def get_real(self, vr):
        return (self.fmu.getReal([vr]) if self.version == 2 else self.fmu.getFloat64([vr]))[0]

    def finite_difference(self, known) -> np.ndarray:
        """Central difference of (der(x), outputs) w.r.t. one known (a state or a real)."""
        if known in self.states:
            k = self.states.index(known)
            h = 1e-6
            vals = []
            for sgn in (1, -1):
                x = self.x.copy()
                x[k] += sgn * h
                self.set_states(x)
                vals.append(self.unknown_values())
            self.set_states(self.x)
        else:
            v0 = self.get_real(known.valueReference)
            h = 1e-6 * max(1.0, abs(v0))
            vals = []
            tunable = known.causality == "parameter"
            if tunable:      # tunable parameters change in event mode only
                self.fmu.enterEventMode()
            for sgn in (1, -1):
                self.set_real(known.valueReference, v0 + sgn * h)
                vals.append(self.unknown_values())
            self.set_real(known.valueReference, v0)
            if tunable:
                self.fmu.enterContinuousTimeMode()
        return (vals[0] - vals[1]) / (2 * h)

    def directional(self, unknowns, knowns, seed) -> np.ndarray:
        u = [v.valueReference for v in unknowns]
        k = [v.valueReference for v in knowns]
        return np.asarray(self.fmu.getDirectionalDerivative(u, k, list(seed)))

    def jacobian(self, knowns) -> np.ndarray:
        """dz/dk by directional derivatives with unit seeds, z = (der(x), outputs)."""
        unknowns = self.ders + self.outs
        return np.column_stack([self.directional(unknowns, knowns, np.eye(len(knowns))[j])
                                for j in range(len(knowns))])


def _knowns(inst):
    by_name = {v.name: v for v in inst.md.modelVariables}
    return inst.states + [by_name[n] for n in (*INPUTS, *TUNABLE)]


def _assert_close(jac, fd, names):
    # per entry: relative 1e-6 (the brief's bound; the central difference is exact here up to
    # round-off, ~1e-9 relative), with a floor of 1e-9 of the row's largest entry (entries
    # below it are round-off of a zero derivative in the difference of two large numbers)
    row_scale = np.max(np.abs(jac), axis=1, keepdims=True)
    bad = np.abs(jac - fd) > 1e-6 * np.abs(jac) + 1e-9 * row_scale + 1e-300
    if bad.any():
        i, j = np.argwhere(bad)[0]
        raise AssertionError(f"{bad.sum()} entries differ; first: d {names[0][i]} / d "
                             f"{names[1][j]} = {jac[i, j]!r}, finite difference {fd[i, j]!r}")


@pytest.mark.parametrize("version", [2, 3])
def test_model_exchange_directional_derivative_equals_finite_differences(built, version):
    inst = MeInstance(built, version)
    knowns = _knowns(inst)
    jac = inst.jacobian(knowns)
    fd = np.column_stack([inst.finite_difference(k) for k in knowns])
    names = ([v.name for v in inst.ders + inst.outs], [k.name for k in knowns])
    _assert_close(jac, fd, names)
    # the check is not vacuous: the roll moment drives the roll acceleration, the speed and
    # the wave frequency move the excitation, the extra roll damping acts on the roll rate
    col = {k.name: j for j, k in enumerate(knowns)}
    row = {n: i for i, n in enumerate(names[0])}
    assert jac[row["acceleration.roll"], col["force.external.k"]] > 0
    assert jac[row["wave.elevation"], col["wave.omega"]] != 0
    assert jac[row["load.moment.k"], col["ship.speed"]] != 0
    assert jac[row["acceleration.roll"], col["model.damping.extra.roll"]] < 0


def test_adjoint_is_the_transpose_of_the_directional_derivative(built):
    inst = MeInstance(built, 3)
    knowns = _knowns(inst)
    unknowns = inst.ders + inst.outs
    jac = inst.jacobian(knowns)
    u = [v.valueReference for v in unknowns]
    k = [v.valueReference for v in knowns]
    # (FMPy's default nSensitivity is len(unknowns); for the adjoint it is len(knowns))
    adj = np.column_stack([inst.fmu.getAdjointDerivative(u, k, list(np.eye(len(u))[i]), len(k))
                           for i in range(len(u))])
    # same Jacobian entries, so unit seeds give them exactly
    np.testing.assert_array_equal(adj, jac.T)
    rng = np.random.default_rng(7)
    w, v = rng.standard_normal(len(u)), rng.standard_normal(len(k))
    lhs = np.dot(w, inst.fmu.getDirectionalDerivative(u, k, list(v)))
    rhs = np.dot(inst.fmu.getAdjointDerivative(u, k, list(w), len(k)), v)
    # w . (J v) = (J^T w) . v up to the summation order of ~1e4 products (round-off)
    assert lhs == pytest.approx(rhs, rel=1e-10)


def test_co_simulation_outputs_wrt_inputs_at_a_communication_point(built):
    md, d = built[2]
    vr = _vrs(md)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cs")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr[n] for n in INPUTS], list(INPUTS.values()))
    fmu.exitInitializationMode()
    t = 0.0
    for _ in range(40):
        fmu.doStep(t, 0.1)
        t += 0.1
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    ins = [vr[n] for n in INPUTS]
    jac = np.column_stack([fmu.getDirectionalDerivative(outs, ins, list(np.eye(len(ins))[j]))
                           for j in range(len(ins))])
    fd = []
    for k, name in zip(ins, INPUTS, strict=True):
        h = 1e-6 * max(1.0, abs(INPUTS[name]))
        fmu.setReal([k], [INPUTS[name] + h])
        yp = np.array(fmu.getReal(outs))
        fmu.setReal([k], [INPUTS[name] - h])
        ym = np.array(fmu.getReal(outs))
        fmu.setReal([k], [INPUTS[name]])
        fd.append((yp - ym) / (2 * h))
    _assert_close(jac, np.column_stack(fd), (outs, list(INPUTS)))
    # the accelerations feed through from the external forces
    assert np.abs(jac).max() > 0
    # in Co-Simulation a state is not a known (an Error: the instance is unusable after it)
    with pytest.raises(FMICallException):
        fmu.getDirectionalDerivative(outs[:1], [vr["state.motion.heave"]], [1.0])
    fmu.freeInstance()


def test_model_structure_dependencies_agree_with_the_jacobian(built):
    """At the generic test point (speed, waves, rolling, the horizontal spring on so that its
    terms are not multiplied by 0) every nonzero partial derivative is a declared dependency
    and every declared dependency is nonzero: the ModelStructure is the Jacobian's sparsity
    pattern."""
    inst = MeInstance(built, 2, {"model.spring.period_s": 60.0})
    md = inst.md
    knowns = inst.states + [v for v in md.modelVariables if v.causality == "input"]
    jac = inst.jacobian(knowns)
    index = {v.valueReference: k for k, v in enumerate(md.modelVariables, start=1)}
    declared = {u.variable.name: {index[d.valueReference] for d in (u.dependencies or [])}
                for u in (*md.outputs, *md.derivatives)}
    names = {index[v.valueReference]: v.name for v in md.modelVariables}
    extra = {}
    for i, unk in enumerate(inst.ders + inst.outs):
        nonzero = {index[knowns[j].valueReference] for j in np.flatnonzero(jac[i])}
        assert nonzero <= declared[unk.name], (unk.name, nonzero - declared[unk.name])
        extra[unk.name] = {names[k] for k in declared[unk.name] - nonzero}
    # declared but zero at this point, each for a reason of the synthetic model or the point:
    # its fins and rudder have zero area; it has no heave damping at infinite frequency; the
    # ship's travel is 0 at the test time (speed set then), so the wave elevations do not
    # depend on speed or heading there
    structural_zeros = {"fin.angle", "rudder.angle", "state.velocity.heave", "ship.speed",
                        "wave.heading"}
    assert set().union(*extra.values()) <= structural_zeros
    assert extra["load.moment.k"] == {"fin.angle", "rudder.angle"}


def test_declared_in_the_model_description(built):
    md2 = built[2][0]
    assert md2.modelExchange.providesDirectionalDerivative
    assert md2.coSimulation.providesDirectionalDerivative
    # FMPy 0.3 reads FMI 3's attribute under its FMI 2 name: read the XML itself
    root = ET.parse(Path(built[3][1]) / "modelDescription.xml").getroot()
    for kind in ("ModelExchange", "CoSimulation"):
        el = root.find(kind)
        assert el.get("providesDirectionalDerivatives") == "true"
        assert el.get("providesAdjointDerivatives") == "true"


def test_large_models_do_not_get_derivatives(monkeypatch):
    """Above the instruction limit (the nonlinear model: ~4e5) the Jacobians are not generated
    and the FMU says so."""
    from test_fmu_shared import synthetic_model

    import build_fmu.codegen as codegen

    assert codegen.provides_derivatives(synthetic_model())
    monkeypatch.setattr(codegen, "DERIVATIVE_INSTRUCTION_LIMIT", 100)
    assert not codegen.provides_derivatives(synthetic_model())


@pytest.mark.parametrize("case", ["fixed parameter", "state as unknown", "no such vr"])
def test_bad_knowns_and_unknowns_are_errors(built, case):
    inst = MeInstance(built, 2)
    vr = inst.vr
    d = inst.ders[0].valueReference
    unknowns, knowns = {"fixed parameter": ([d], [vr["fin.area"]]),
                        "state as unknown": ([vr["state.motion.heave"]], [vr["fin.angle"]]),
                        "no such vr": ([d], [99999])}[case]
    with pytest.raises(FMICallException):
        inst.fmu.getDirectionalDerivative(unknowns, knowns, [1.0])
