"""fmu_src/sk_station_waves.c: its SSE2 path (two stations per register) and its scalar
fallback (compilers without SSE2) give the same station values bit for bit, and both give the
Python module's (seakeep_model.motion.nonlinear.station_waves) to round-off, for the shapes
that take the code's other paths: an odd number of stations (the last pair padded), odd and
tiny component counts, no sea at all, and basis counts whose row blocks are not the M = 5
ones (M = 1, 3, 16). Compiled with -Wall -Wextra -Werror under AddressSanitizer and
UndefinedBehaviorSanitizer."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest
from test_nonlinear_irregular import FMU_SRC, HARNESS

from seakeep_model.motion.nonlinear.station_waves import (
    StationSea,
    basis_nodes,
    basis_weights,
    n_inputs,
)

# (components, stations, basis wave numbers)
SHAPES = ((50, 40, 5), (37, 21, 5), (1, 11, 5), (0, 7, 5), (13, 1, 3), (20, 4, 1), (9, 6, 16))


@pytest.fixture(scope="module")
def builds(tmp_path_factory):
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    d = tmp_path_factory.mktemp("station_waves_fast_path")
    (d / "harness.c").write_text(HARNESS)
    exes = {}
    for label, flags in (("sse2", []), ("scalar", ["-U__SSE2__"])):
        exe = d / f"harness_{label}"
        res = subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-g", "-O1", *flags,
                              "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                              "-I", str(FMU_SRC), str(d / "harness.c"),
                              str(FMU_SRC / "sk_station_waves.c"),
                              str(FMU_SRC / "sk_excitation.c"), "-o", str(exe), "-lm"],
                             capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        exes[label] = exe
    return exes


def _case(n: int, ns: int, seed: int):
    """A short-crested sea of n components (all headings) at stations x (ns), and five times
    with changing speed (the coefficients are rebuilt) and ramp factor."""
    rng = np.random.default_rng(seed)
    w = rng.uniform(0.3, 2.0, n)
    comps = (rng.uniform(0.01, 1.0, n), w, rng.uniform(-180.0, 180.0, n),
             rng.uniform(-np.pi, np.pi, n), w * w / 9.81)
    x = np.sort(rng.uniform(-60.0, 60.0, ns))
    t = np.array([0.0, 1.3, 500.7, 1700.0, 3000.2])
    travel = 4.0 * t
    speed = np.array([4.0, 4.0, 0.0, -2.0, 4.0])
    scale = np.array([1.0, 0.3, 0.0, 1.0, 1.0])
    return comps, x, (t, travel, speed, scale)


def _run(exe, comps, x, nb, times) -> np.ndarray:
    n, nt = len(comps[0]), len(times[0])
    data = np.concatenate([[n, len(x), nb, nt], *comps, x, np.column_stack(times).ravel()])
    out = subprocess.run([str(exe)], input=data.tobytes(), capture_output=True, check=True)
    return np.frombuffer(out.stdout).reshape(nt, n_inputs(len(x), nb))


@pytest.mark.parametrize("shape", SHAPES, ids=lambda s: f"n{s[0]}-s{s[1]}-m{s[2]}")
def test_sse2_and_scalar_fallback_agree_bit_for_bit_and_with_python(builds, shape):
    n, ns, nb = shape
    comps, x, times = _case(n, ns, seed=n + 100 * ns + nb)
    fast = _run(builds["sse2"], comps, x, nb, times)
    scalar = _run(builds["scalar"], comps, x, nb, times)
    # both lanes do the scalar code's operations in its order: no rounding difference at all
    assert fast.tobytes() == scalar.tobytes()
    if n == 0:   # no sea: the basis at k = 0, no energy, every station quantity exactly 0
        assert not np.any(fast)
        return
    kappa = basis_nodes(comps[4], nb)
    py = StationSea(*comps, x, kappa, basis_weights(comps[4], kappa)).values(*times)
    assert np.max(np.abs(py[:, nb + 2:])) > 0.1          # a real sea at the stations
    assert not np.any(fast[2, nb + 2:])                  # ramp factor 0: the quantities vanish
    # round-off: the phases reach w t ~ 6000 rad, whose rounding is ~1e-12 rad; 1e-11 of the
    # largest value as tests/test_nonlinear_irregular.py
    assert np.max(np.abs(fast - py)) <= 1e-11 * np.max(np.abs(py))
