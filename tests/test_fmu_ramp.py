"""The FMU's start-up ramp of the wave excitation (parameter sea.ramp_time, fmu_src/
sk_instance.c): r(t) = 0.5 (1 - cos(pi t / T)) for t < T, 1 after, on the excitation only
(the wave elevations are the sea's own), so a run that starts in a sea does not kick the
lightly restored horizontal modes. Uses the synthetic-database FMUs of test_fmu_shared."""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from test_fmu_shared import synthetic_fmus

from seakeep_model.motion.timedomain import excitation_ramp

EXC = ["excitation.force.y", "excitation.force.z", "excitation.moment.k"]
BEAM = {"wave.amplitude": 1.0, "wave.omega": 0.7, "wave.heading": 90.0}


@pytest.fixture(scope="module")
def fmus():
    return synthetic_fmus()


def run(path, start, stop, step=0.05, output=None, **kw):
    return simulate_fmu(path, stop_time=stop, output_interval=step, start_values=start,
                        output=output or EXC + ["wave.elevation"], **kw)


def test_ramp_function_values():
    """r(0) = 0, r(T/2) = 1/2, r(T) = 1 exactly (the sin form), monotone, 1 without ramp."""
    t = np.linspace(0.0, 20.0, 401)
    r = excitation_ramp(t, 20.0)
    assert r[0] == 0.0 and r[200] == 0.5 and r[-1] == 1.0
    assert np.all(np.diff(r) > 0)
    # the cos form: equal up to the rounding of the two arguments (a few 1e-16 rad)
    assert np.allclose(r, 0.5 * (1 - np.cos(np.pi * t / 20.0)), rtol=0, atol=1e-15)
    assert np.all(excitation_ramp(t, 0.0) == 1.0)


@pytest.mark.parametrize("version", [2, 3])
def test_half_force_at_half_ramp_time_and_elevation_unramped(fmus, version):
    """At t = T/2 the excitation is exactly half the unramped one (r = 1/2 exactly: a
    multiplication by 0.5 is exact), after T equal, before it r(t) times; the elevation at the
    origin is not ramped (bit-identical with and without the ramp)."""
    ramped = run(fmus[version], {**BEAM, "sea.ramp_time": 20.0}, 30.0)
    plain = run(fmus[version], {**BEAM, "sea.ramp_time": 0.0}, 30.0)
    t = ramped["time"]
    half = int(np.flatnonzero(t == 10.0)[0])
    after = t >= 20.0
    r = excitation_ramp(t, 20.0)
    for name in EXC:
        assert ramped[name][half] == 0.5 * plain[name][half] != 0.0, name
        assert np.array_equal(ramped[name][after], plain[name][after]), name
        # r(t) F: one rounding of the product (the ramp, C sin vs numpy sin: 1 ulp)
        assert np.allclose(ramped[name], r * plain[name], rtol=1e-15,
                           atol=1e-15 * np.max(abs(plain[name]))), name
    assert np.array_equal(ramped["wave.elevation"], plain["wave.elevation"])


def test_ramp_starts_at_the_experiment_start_time(fmus):
    """t is measured from the start time: starting at 100 s, r(105 s) = r(5 s of T = 10 s)."""
    ramped = run(fmus[2], {**BEAM, "sea.ramp_time": 10.0}, 120.0, start_time=100.0)
    plain = run(fmus[2], {**BEAM, "sea.ramp_time": 0.0}, 120.0, start_time=100.0)
    k = int(np.flatnonzero(ramped["time"] == 105.0)[0])
    assert ramped["excitation.force.y"][k] == 0.5 * plain["excitation.force.y"][k]
    assert ramped["excitation.force.y"][0] == 0.0


def _low_frequency(t, y, period=60.0):
    """y averaged over a sliding window of `period` s: the waves (T < 15 s) average out,
    the slow surge/sway drift stays."""
    n = int(round(period / (t[1] - t[0])))
    return np.convolve(y, np.ones(n) / n, mode="valid")


def test_ramp_removes_the_slow_surge_sway_transient(fmus):
    """Irregular sea (JONSWAP Hs 4 m, Tp 9 s, 150 deg): the slow (> 60 s) surge and sway over
    the first 600 s from rest, with the 20 s default ramp, are a tenth of those of the sudden
    start or less (measured: surge 0.116 m vs 3.42 m, 3.4 %; sway 1.26 m vs 53.1 m, 2.4 %;
    the limit 10 % leaves room for other seeds' luck, the kick itself is a factor ~30);
    the heave is unchanged once its start is forgotten."""
    sea = {"sea.spectrum": 1, "sea.Hs": 4.0, "sea.Tp": 9.0, "sea.direction": 150.0,
           "sea.components": 60, "sea.seed": 7}
    out = ["motion.surge", "motion.sway", "motion.heave"]
    on = run(fmus[2], {**sea, "sea.ramp_time": 20.0}, 600.0, step=0.2, output=out)
    off = run(fmus[2], {**sea, "sea.ramp_time": 0.0}, 600.0, step=0.2, output=out)
    t = on["time"]
    for name in ("motion.surge", "motion.sway"):
        a_on = np.ptp(_low_frequency(t, on[name]))
        a_off = np.ptp(_low_frequency(t, off[name]))
        assert a_on < 0.1 * a_off, (name, a_on, a_off)
    late = t > 300.0   # heave is well damped: the start is forgotten after 300 s (1e-3 m)
    assert np.max(abs(on["motion.heave"][late] - off["motion.heave"][late])) < 1e-3


@pytest.mark.parametrize("value, why", [(float("nan"), "not finite"), (-1.0, "minimum")])
def test_bad_ramp_time_is_refused_naming_it(fmus, value, why):
    """NaN or a negative sea.ramp_time: Error, the message names the variable and why."""
    messages = []

    def logger(_c, _n, _s, _cat, msg):
        messages.append(msg.decode() if isinstance(msg, bytes) else str(msg))

    with pytest.raises(FMICallException) as err:
        simulate_fmu(fmus[2], stop_time=1.0, start_values={"sea.ramp_time": value},
                     logger=logger, debug_logging=True)
    assert err.value.status >= 3   # Error
    assert any("sea.ramp_time" in m and why in m for m in messages), messages
