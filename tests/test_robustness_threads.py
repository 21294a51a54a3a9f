"""Instances are independent across threads: N instances stepped at once in N threads give
bitwise the outputs of the same N runs one after the other (C pthreads under
ThreadSanitizer, and Python threads through FMPy, whose ctypes calls release the GIL)."""

from __future__ import annotations

import shutil
import subprocess
import threading

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from test_fmu_shared import synthetic_fmus
from test_robustness_shared import build_driver, have_gcc


@pytest.mark.skipif(not have_gcc(), reason="needs gcc")
def test_pthreads_equal_serial_runs_bitwise_under_thread_sanitizer(tmp_path):
    """4 instances (FMI 2 and FMI 3 CS alternately, each its own irregular sea) in 4 threads:
    identical to the serial runs; distinct runs differ (no shared hidden state); TSan sees no
    data race in the hand-written runtime."""
    exe = build_driver(synthetic_fmus(), tmp_path, "sk_stress", sanitize=False,
                       extra=("-fsanitize=thread",))
    res = subprocess.run([str(exe), "threads", "4", "150"], capture_output=True, text=True,
                         timeout=120)
    assert "ThreadSanitizer" not in res.stderr, res.stderr[-4000:]
    assert res.returncode == 0, res.stdout + res.stderr[-2000:]
    assert "threads 4 identical 4 failed 0" in res.stdout


def _run(path, md, unzipped, seed, heading, steps, out):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"t{seed}")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr["sea.spectrum"], vr["sea.components"], vr["sea.seed"]], [1, 30, seed])
    fmu.setReal([vr["sea.Hs"], vr["sea.Tp"], vr["sea.direction"]], [3.0, 9.0, heading])
    fmu.exitInitializationMode()
    ys = [vr["motion.heave"], vr["motion.roll"], vr["motion.pitch"]]
    rows = []
    for i in range(steps):
        fmu.doStep(0.1 * i, 0.1)
        rows.append(fmu.getReal(ys))
    fmu.terminate()
    fmu.freeInstance()
    out[seed] = np.array(rows)


def test_python_threads_through_fmpy_equal_serial_runs_bitwise():
    path = synthetic_fmus()[2]
    md = read_model_description(path)
    unzipped = extract(path)
    try:
        n, steps = 4, 100
        par: dict[int, np.ndarray] = {}
        ser: dict[int, np.ndarray] = {}
        threads = [threading.Thread(target=_run, args=(path, md, unzipped, k + 1, 40.0 * k,
                                                       steps, par)) for k in range(n)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for k in range(n):
            _run(path, md, unzipped, k + 1, 40.0 * k, steps, ser)
        assert sorted(par) == list(range(1, n + 1))
        for k in range(1, n + 1):
            np.testing.assert_array_equal(par[k], ser[k])   # bitwise: same operations
            assert np.all(np.isfinite(ser[k])) and np.abs(ser[k]).max() > 0
        assert not np.array_equal(ser[1], ser[2])            # the runs differ
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
