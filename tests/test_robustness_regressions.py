"""Directed regression tests of the bugs the fuzzer (fmu_src/fuzz/sk_fuzz.c) found, through
FMPy's FMU2Slave, so that each stays fixed even where only a sanitizer saw the failure."""

from __future__ import annotations

import math
import shutil
import struct

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    defaultCallbacks,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2DoStepStatus,
)
from test_fmu_shared import synthetic_fmus

HEADER = 40   # bytes of sk_instance.c's sk_state_header before the value array


@pytest.fixture(scope="module")
def fmu2():
    path = synthetic_fmus()[2]
    md = read_model_description(path)
    unzipped = extract(path)
    yield md, unzipped
    shutil.rmtree(unzipped, ignore_errors=True)


class Logged:
    def __init__(self, fmu2, start: dict[str, float] | None = None):
        md, unzipped = fmu2
        self.vars = {v.name: v for v in md.modelVariables}
        self.messages: list[str] = []
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(
            lambda env, name, status, cat, msg: self.messages.append(msg.decode()))
        cb.allocateMemory = defaultCallbacks.allocateMemory
        cb.freeMemory = defaultCallbacks.freeMemory
        self._cb = cb
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName="r")
        self.fmu.instantiate(callbacks=cb)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in (start or {}).items():
            self.fmu.setReal([self.vars[name].valueReference], [value])
        self.fmu.exitInitializationMode()


def test_huge_step_is_an_error_not_an_overflow(fmu2):
    """h / solver.max_step = 2e301 substeps: refused with a message (it was cast to long)."""
    f = Logged(fmu2)
    with pytest.raises(FMICallException) as err:
        f.fmu.doStep(0.0, 1e300)
    assert err.value.status == 3 and any("substeps" in m for m in f.messages), f.messages
    f.fmu.freeInstance()


def test_step_needing_more_than_a_million_substeps_is_refused_at_once(fmu2):
    """A 0.2 s step at solver.max_step = 1e-7 s (2e6 substeps) is refused at once with a
    message (it used to run up to 1e8 substeps, minutes in one call; the limit is
    SK_MAX_SUBSTEPS = 1e6 in fmu_src/sk_instance.c)."""
    f = Logged(fmu2, start={"solver.max_step": 1e-7})
    with pytest.raises(FMICallException) as err:
        f.fmu.doStep(0.0, 0.2)
    assert err.value.status == 3 and any("substeps" in m for m in f.messages), f.messages
    f.fmu.freeInstance()


def test_get_status_discard_is_logged(fmu2):
    f = Logged(fmu2)
    with pytest.raises(FMICallException) as err:
        f.fmu.getStatus(fmi2DoStepStatus)
    assert err.value.status == 2 and any("fmi2GetStatus" in m for m in f.messages)
    f.fmu.freeInstance()


@pytest.mark.parametrize("name, value", [("sea.components", 1e300), ("sea.seed", 4.5e15),
                                         ("sea.Hs", math.nan), ("state.motion.heave", math.inf)])
def test_deserialized_state_with_impossible_values_is_refused(fmu2, name, value):
    """A serialized state with one value slot overwritten (NaN / Inf / an Integer beyond
    int32) is refused with a message naming the variable; the intact bytes deserialize."""
    f = Logged(fmu2)
    state = f.fmu.getFMUstate()
    data = bytearray(f.fmu.serializeFMUstate(state))
    f.fmu.freeFMUstate(state)
    restored = f.fmu.deSerializeFMUstate(bytes(data))   # the intact bytes are accepted
    f.fmu.freeFMUstate(restored)
    # the value array starts after the header; each variable sits at its offset, which the
    # model description does not give: find the slot by writing a marker through the API
    offset = _slot_of(f, name, 12345.678)
    bad = data[:]
    bad[HEADER + 8 * offset: HEADER + 8 * offset + 8] = struct.pack("<d", value)
    f.messages.clear()
    with pytest.raises(FMICallException) as err:
        f.fmu.deSerializeFMUstate(bytes(bad))
    assert err.value.status == 3
    assert any(name in m for m in f.messages), f.messages
    f.fmu.freeInstance()


def _slot_of(f: Logged, name: str, marker: float) -> int:
    """The slot index of variable `name` in a serialized state: serialize before and after a
    set in a fresh instance (Reset -> Instantiated, where every input/parameter is settable)
    and find the one 8-byte slot that changed."""
    f.fmu.reset()
    s0 = f.fmu.getFMUstate()
    a = f.fmu.serializeFMUstate(s0)
    v = f.vars[name]
    if v.type == "Real":
        f.fmu.setReal([v.valueReference], [marker])
    else:
        f.fmu.setInteger([v.valueReference], [7])
    s1 = f.fmu.getFMUstate()
    b = f.fmu.serializeFMUstate(s1)
    f.fmu.freeFMUstate(s0)
    f.fmu.freeFMUstate(s1)
    changed = [i for i in range((len(a) - HEADER) // 8)
               if a[HEADER + 8 * i: HEADER + 8 * i + 8] != b[HEADER + 8 * i: HEADER + 8 * i + 8]]
    assert len(changed) == 1, changed
    return changed[0]
