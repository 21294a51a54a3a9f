"""Bad values for every input and parameter of the model description, through FMPy's
low-level FMU2Slave / FMU3Slave, in each FMI state (instantiated, initialization mode,
stepping): NaN, +Inf, -Inf, a negative and a huge value. A legal value (finite, within the
declared min/max, > 0 where the FMU documents it, settable in that state) returns OK; any
other returns Error or Discard with a log message naming the variable. After an accepted value
in step mode, a doStep either succeeds with finite outputs or is refused with a message: the
FMU never crashes."""

from __future__ import annotations

import math
import shutil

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

STATES = ("instantiated", "init", "step")
REAL_BAD = (math.nan, math.inf, -math.inf, -1.0, 1e300)
INT_BAD = (-1, 2**31 - 1)
POSITIVE = {"sea.Tp", "solver.max_step"}    # the FMU's documented "> 0" checks (sk_instance.c)


@pytest.fixture(scope="module")
def fmus():
    out = {v: (read_model_description(p), extract(p)) for v, p in synthetic_fmus().items()}
    yield out
    for _, unzipped in out.values():
        shutil.rmtree(unzipped, ignore_errors=True)


class Instance:
    """One FMPy CS instance of FMI `version`, brought to `state`, recording its log."""

    def __init__(self, fmus, version: int, state: str):
        md, unzipped = fmus[version]
        self.version = version
        self.messages: list[str] = []
        kw = dict(guid=md.guid, unzipDirectory=unzipped,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
        if version == 2:
            cb = fmi2CallbackFunctions()
            cb.logger = fmi2CallbackLoggerTYPE(
                lambda env, name, status, cat, msg: self.messages.append(msg.decode()))
            cb.allocateMemory = defaultCallbacks.allocateMemory
            cb.freeMemory = defaultCallbacks.freeMemory
            self._cb = cb
            self.fmu = FMU2Slave(**kw)
            self.fmu.instantiate(callbacks=cb)
        else:
            self.fmu = FMU3Slave(**kw)
            self.fmu.instantiate(
                logMessage=lambda env, status, cat, msg: self.messages.append(msg.decode()))
        if state in ("init", "step"):
            if version == 2:
                self.fmu.setupExperiment(startTime=0.0)
                self.fmu.enterInitializationMode()
            else:
                self.fmu.enterInitializationMode(startTime=0.0)
        if state == "step":
            self.fmu.exitInitializationMode()
        self.time = 0.0

    def set(self, var, value) -> None:
        f = self.fmu
        vr = [var.valueReference]
        if var.type in ("Real", "Float64"):
            (f.setReal if self.version == 2 else f.setFloat64)(vr, [float(value)])
        elif var.type in ("Integer", "Int32"):
            (f.setInteger if self.version == 2 else f.setInt32)(vr, [int(value)])
        else:
            f.setBoolean(vr, [bool(value)])

    def outputs(self, md):
        vrs = [v.valueReference for v in md.modelVariables
               if v.causality == "output" and v.type in ("Real", "Float64")]
        return self.fmu.getReal(vrs) if self.version == 2 else self.fmu.getFloat64(vrs)

    def free(self) -> None:
        self.fmu.freeInstance()


def _bound(x, default):
    return default if x is None else float(x)


def legal(var, value, state: str) -> bool:
    """Whether the FMI standard and the FMU's declared limits allow this set."""
    if not math.isfinite(value):
        return False
    if value < _bound(var.min, -math.inf) or value > _bound(var.max, math.inf):
        return False
    if var.name in POSITIVE and not value > 0:
        return False
    if var.causality == "input":
        return True
    return state != "step" or var.variability == "tunable"


def cases(md):
    for var in md.modelVariables:
        if var.causality not in ("input", "parameter"):
            continue
        if var.type in ("Real", "Float64"):
            yield from ((var, v) for v in REAL_BAD)
        elif var.type in ("Integer", "Int32"):
            yield from ((var, v) for v in INT_BAD)


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("state", STATES)
def test_every_input_and_parameter_with_bad_values(fmus, version, state):
    md = fmus[version][0]
    n_ok = n_refused = 0
    for var, value in cases(md):
        inst = Instance(fmus, version, state)
        try:
            inst.messages.clear()
            expect_ok = legal(var, value, state)
            try:
                inst.set(var, value)
                status = 0
            except FMICallException as err:
                status = err.status
            where = (var.name, value, state, inst.messages)
            if expect_ok:
                assert status == 0, where
                n_ok += 1
                if state == "step":   # the accepted value in use: OK and finite, or refused
                    inst.messages.clear()
                    try:
                        inst.fmu.doStep(0.0, 0.1)
                        assert all(math.isfinite(y) for y in inst.outputs(md)), where
                    except FMICallException as err:
                        assert err.status in (2, 3) and inst.messages, where
            else:
                assert status in (2, 3), where   # Discard or Error
                assert any(var.name in m for m in inst.messages), where
                n_refused += 1
        finally:
            inst.free()
    # both outcomes occur in numbers in every state (synthetic model: 68 legal / 148 refused
    # before stepping, 50 / 166 in step mode where the fixed parameters are refused)
    assert n_refused > 50 and n_ok > 0


def test_tunable_parameter_in_continuous_time_mode_is_refused_as_tunable(fmus):
    """FMI 2 ME: tunable parameters are set in event mode, not in continuous-time mode; the
    message says so (it used to call every parameter 'a fixed parameter')."""
    from fmpy.fmi2 import FMU2Model

    md, unzipped = fmus[2]
    var = next(v for v in md.modelVariables if v.variability == "tunable")
    messages: list[str] = []
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(
        lambda env, name, status, cat, msg: messages.append(msg.decode()))
    cb.allocateMemory = defaultCallbacks.allocateMemory
    cb.freeMemory = defaultCallbacks.freeMemory
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    fmu.instantiate(callbacks=cb)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.setReal([var.valueReference], [float(var.start)])   # allowed in event mode
    fmu.enterContinuousTimeMode()
    with pytest.raises(FMICallException):
        fmu.setReal([var.valueReference], [float(var.start)])
    assert any(var.name in m and "tunable parameter" in m for m in messages), messages
    fmu.freeInstance()
