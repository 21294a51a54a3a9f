"""The Python simulator builds its inputs a chunk at a time (timedomain.InputChunks and the
output pass), so a long run of a model with many inputs (the nonlinear model's station sea:
1 134 inputs at 40 strips, 2 GB for 3 h at 0.05 s) does not hold them all."""

from __future__ import annotations

import sys
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from seakeep_model.hull import loads_hull
from seakeep_model.motion import timedomain
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear_model
from seakeep_model.waves import synthesize_components

sys.path.insert(0, str(Path(__file__).resolve().parent))
from nonlinear_helpers import shallow_wigley  # noqa: E402

SEA = synthesize_components(hs=3.0, tp=9.0, direction_deg=180.0, n=30, seed=4)


@pytest.fixture(scope="module")
def model():
    return build_nonlinear_model(loads_hull(shallow_wigley(11)),
                                 NonlinearOptions(sections_method="lewis", n_coarse=10))


def test_chunks_give_the_inputs_of_the_whole_run(model):
    """InputChunks[k] equals the inputs built for all times at once, at every index and
    across chunk boundaries (chunk 7; the same vectorised code on fewer times: equal to the
    last bits or to rounding of a BLAS product, 1e-12 of the largest input)."""
    build = timedomain.InputBuilder(model, SEA, 5.0, ramp_time=10.0)
    times = np.arange(60) * 0.05
    full = build(times)
    chunks = timedomain.InputChunks(build, times, chunk=7)
    got = np.array([chunks[k] for k in list(range(60)) + [13, 6, 7, 59, 0]])
    want = full[list(range(60)) + [13, 6, 7, 59, 0]]
    assert np.max(np.abs(got - want)) <= 1e-12 * np.max(np.abs(full))


def test_chunked_run_equals_one_chunk_and_holds_less(model, monkeypatch):
    """A LAM3 run (the nonlinear model's own; ROS2 starts it) with chunks of 16 points gives
    the states and outputs of a run with one chunk (1e-12 of each quantity's range: the inputs
    agree to rounding), and its traced Python/numpy memory peak is lower by at least half the
    run's whole input array (the one-chunk run holds all inputs at once, and their
    temporaries)."""
    t_end, dt = 60.0, 0.05
    full_inputs = (round(t_end / dt) + 1) * model.nu * 8
    timedomain.simulate(model, 1.0, dt, waves=SEA, speed=5.0)   # imports, caches

    def run(chunk):
        monkeypatch.setattr(timedomain, "INPUT_CHUNK", chunk)
        tracemalloc.start()
        ds = timedomain.simulate(model, t_end, dt, waves=SEA, speed=5.0, ramp_time=10.0)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        return ds, peak

    small, peak_small = run(16)
    one, peak_one = run(10_000)
    assert small.attrs["method"] == "lam3"
    for name in ("motion.heave", "motion.pitch", "load.force.z", "slam.keel_immersion"):
        a, b = small[name].values, one[name].values
        assert np.max(np.abs(a - b)) <= 1e-12 * (np.ptp(b) + 1e-300), name
    assert np.ptp(one["motion.heave"].values) > 0.1     # the sea moves the ship
    assert peak_small + 0.5 * full_inputs < peak_one, (peak_small, peak_one, full_inputs)
