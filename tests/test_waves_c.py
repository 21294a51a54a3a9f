"""fmu_src/sk_waves.c reproduces seakeep_model.waves (same seed -> same sea), and is clean C99.

Compiled with gcc into a temporary directory and loaded with ctypes. Components must agree to
1e-12 relative: both sides run the same operations in the same order, so the differences are
libm-versus-numpy last-bit rounding (~1e-16) and summation order in the JONSWAP normalisation.
"""

import ctypes
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from seakeep_model.waves import (
    SPECTRUM_CODES,
    SplitMix64,
    elevation,
    elevation_derivatives,
    elevation_earth,
    jonswap_normalisation,
    spectrum,
    synthesize_components,
    wave_number,
)

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "fmu_src" / "sk_waves.c"
CFLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]
GCC = shutil.which("gcc")
pytestmark = pytest.mark.skipif(GCC is None, reason="gcc not available")

D = ctypes.c_double
PD = ctypes.POINTER(ctypes.c_double)

CASES = [
    # spectrum, hs, tp, gamma, direction, spreading, n, seed, depth
    ("jonswap", 4.0, 10.0, 3.3, 180.0, 0.0, 100, 1, math.inf),
    ("jonswap", 2.5, 7.0, 6.0, 30.0, 8.0, 257, 123456789, 25.0),
    ("pm", 6.0, 12.0, 3.3, 90.0, 2.0, 64, 2**63 + 17, math.inf),
    ("ittc", 1.0, 5.0, 3.3, -45.0, 75.0, 40, 0, 4.0),
    ("issc", 3.0, 9.0, 3.3, 359.5, 1.0, 1, 7, 200.0),
]


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    out = tmp_path_factory.mktemp("skwaves") / "libsk_waves.so"
    subprocess.run([GCC, *CFLAGS, "-O2", "-fPIC", "-shared", str(SRC), "-o", str(out), "-lm"],
                   check=True, capture_output=True, text=True)
    so = ctypes.CDLL(str(out))
    so.sk_waves_splitmix64_next.restype = ctypes.c_uint64
    so.sk_waves_splitmix64_next.argtypes = [ctypes.POINTER(ctypes.c_uint64)]
    so.sk_waves_wave_number.restype = D
    so.sk_waves_wave_number.argtypes = [D, D, D]
    so.sk_waves_jonswap_normalisation.restype = D
    so.sk_waves_jonswap_normalisation.argtypes = [D, D, D]
    so.sk_waves_spectrum.restype = D
    so.sk_waves_spectrum.argtypes = [ctypes.c_int, D, D, D, D, D]
    so.sk_waves_synthesize.restype = ctypes.c_int
    so.sk_waves_synthesize.argtypes = [ctypes.c_int, D, D, D, D, D, ctypes.c_int,
                                       ctypes.c_uint64, D, D, D, PD, PD, PD, PD, PD]
    so.sk_waves_elevation.restype = D
    so.sk_waves_elevation.argtypes = [ctypes.c_int, PD, PD, PD, PD, PD, D, D, D, D]
    so.sk_waves_elevation_earth.restype = D
    so.sk_waves_elevation_earth.argtypes = [ctypes.c_int, PD, PD, PD, PD, PD, D, D, D]
    so.sk_waves_elevation_derivatives.restype = None
    so.sk_waves_elevation_derivatives.argtypes = [ctypes.c_int, PD, PD, PD, PD, PD, D, D, D, D,
                                                  PD]
    so.sk_waves_error_message.restype = ctypes.c_char_p
    so.sk_waves_error_message.argtypes = [ctypes.c_int]
    return so


def _c_components(lib, name, hs, tp, gamma, direction, spreading, n, seed, depth):
    arrays = [np.zeros(n) for _ in range(5)]
    ptrs = [a.ctypes.data_as(PD) for a in arrays]
    code = lib.sk_waves_synthesize(SPECTRUM_CODES[name], hs, tp, gamma, direction, spreading, n,
                                   seed & (2**64 - 1), 10800.0, depth, 9.81, *ptrs)
    return code, arrays, ptrs


def test_compiles_cleanly_with_strict_flags(tmp_path):
    # -Werror -pedantic in C99: any warning fails.
    subprocess.run([GCC, *CFLAGS, "-c", str(SRC), "-o", str(tmp_path / "sk_waves.o")],
                   check=True, capture_output=True, text=True)


def test_splitmix64_equal(lib):
    for seed in (0, 1, 1234567, 2**64 - 1):
        state = ctypes.c_uint64(seed)
        r = SplitMix64(seed)
        assert [lib.sk_waves_splitmix64_next(ctypes.byref(state)) for _ in range(50)] == \
            [r.next_u64() for _ in range(50)]


def test_wave_number_and_spectrum_equal(lib):
    w = np.concatenate([np.logspace(-4, 1, 60), [0.0]])
    for depth in (math.inf, 1.0, 30.0, 1e4):
        py = wave_number(w, depth)
        c = np.array([lib.sk_waves_wave_number(x, depth, 9.81) for x in w])
        np.testing.assert_allclose(c, py, rtol=1e-14, atol=0)
    for gamma in (1.0, 2.0, 3.3, 7.0, 20.0):
        assert lib.sk_waves_jonswap_normalisation(gamma, 0.07, 0.09) == pytest.approx(
            jonswap_normalisation(gamma), rel=1e-14)
    wg = np.linspace(0.01, 4.0, 300)
    for name in ("jonswap", "pm", "ittc", "issc"):
        norm = jonswap_normalisation(3.3)
        c = np.array([lib.sk_waves_spectrum(SPECTRUM_CODES[name], 4.0, 10.0, 3.3, norm, x)
                      for x in wg])
        np.testing.assert_allclose(c, spectrum(name, wg, 4.0, 10.0, 3.3), rtol=1e-13, atol=0)


@pytest.mark.parametrize("case", CASES, ids=[f"{c[0]}-s{c[5]}-n{c[6]}" for c in CASES])
def test_components_and_elevation_equal(lib, case):
    name, hs, tp, gamma, direction, spreading, n, seed, depth = case
    py = synthesize_components(name, hs, tp, gamma, direction, spreading, n, seed, depth=depth)
    code, (amp, omega, heading, phase, k), ptrs = _c_components(lib, *case)
    assert code == 0
    np.testing.assert_allclose(omega, py.omega, rtol=1e-15)
    np.testing.assert_allclose(phase, py.phase, rtol=1e-15)
    np.testing.assert_array_equal(heading, py.heading_deg)  # same doubles, same fmod
    np.testing.assert_allclose(amp, py.amplitude, rtol=1e-12)
    np.testing.assert_allclose(k, py.k, rtol=1e-14)
    # Elevation series over an hour at a bow point, moving ship; and at a fixed earth point.
    t = np.linspace(0.0, 3600.0, 721)
    scale = math.sqrt(py.m0)
    c_ship = np.array([lib.sk_waves_elevation(n, *ptrs, ti, 45.0, 3.0, 7.5) for ti in t])
    np.testing.assert_allclose(c_ship, elevation(py, t, 45.0, 3.0, 7.5), rtol=0,
                               atol=1e-12 * scale * n)  # phases ~1e4 rad: 1 ulp ~ 2e-12 rad
    py_d = elevation_derivatives(py, t[::40], 45.0, 3.0, 7.5)
    out = np.zeros(3)
    for j, ti in enumerate(t[::40]):
        lib.sk_waves_elevation_derivatives(n, *ptrs, ti, 45.0, 3.0, 7.5, out.ctypes.data_as(PD))
        for m in range(3):  # each derivative scaled by its own magnitude (w_e^m a)
            size = float(np.sum(np.abs(py.amplitude * py.encounter_omega(7.5) ** m)))
            assert out[m] == pytest.approx(float(py_d[m][j]), abs=1e-12 * size)
    c_earth = np.array([lib.sk_waves_elevation_earth(n, *ptrs, ti, 120.0, -8.0) for ti in t])
    np.testing.assert_allclose(c_earth, elevation_earth(py, t, 120.0, -8.0), rtol=0,
                               atol=1e-12 * scale * n)


def test_bad_arguments_return_codes(lib):
    bad = [("jonswap", -1.0, 10.0, 3.3, 2), ("jonswap", 4.0, 0.0, 3.3, 3),
           ("jonswap", 4.0, 10.0, 0.5, 4)]
    for name, hs, tp, gamma, expect in bad:
        code, _, _ = _c_components(lib, name, hs, tp, gamma, 180.0, 0.0, 10, 1, math.inf)
        assert code == expect
        assert b"must" in lib.sk_waves_error_message(code)
    arrays = [np.zeros(4) for _ in range(5)]
    ptrs = [a.ctypes.data_as(PD) for a in arrays]
    assert lib.sk_waves_synthesize(9, 4.0, 10.0, 3.3, 180.0, 0.0, 4, 1, 1.0, math.inf, 9.81,
                                   *ptrs) == 1
    assert lib.sk_waves_synthesize(1, 4.0, 10.0, 3.3, 180.0, 0.0, 0, 1, 1.0, math.inf, 9.81,
                                   *ptrs) == 7


DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include "sk_waves.h"
int main(void) {
    int n = 60, i, code;
    double *a = malloc(5 * (size_t)n * sizeof(double));
    if (!a) return 3;
    code = sk_waves_synthesize(1, 3.0, 8.0, 3.3, 170.0, 12.0, n, 99u, 3600.0, 40.0, 9.81,
                               a, a + n, a + 2 * n, a + 3 * n, a + 4 * n);
    if (code) { free(a); return 2; }
    for (i = 0; i < 5 * n; i++) printf("%.17g\n", a[i]);
    printf("%.17g\n", sk_waves_elevation(n, a, a + n, a + 2 * n, a + 3 * n, a + 4 * n,
                                         123.4, 10.0, 2.0, 5.0));
    free(a);
    return 0;
}
"""


def test_under_address_and_undefined_sanitizers(tmp_path):
    # One synthesis + elevation run under ASan/UBSan (any report aborts with a non-zero code);
    # its printed numbers must also equal Python's.
    (tmp_path / "driver.c").write_text(DRIVER)
    exe = tmp_path / "driver"
    flags = [*CFLAGS, "-g", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
    build = subprocess.run([GCC, *flags, f"-I{SRC.parent}", str(tmp_path / "driver.c"), str(SRC),
                            "-o", str(exe), "-lm"], capture_output=True, text=True)
    if build.returncode != 0 and "sanitize" in build.stderr:
        pytest.skip(f"sanitizer runtime not available: {build.stderr[:200]}")
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60,
                         env={"ASAN_OPTIONS": "detect_leaks=1"})
    assert run.returncode == 0, run.stderr
    assert "runtime error" not in run.stderr
    values = np.array([float(v) for v in run.stdout.split()])
    py = synthesize_components("jonswap", 3.0, 8.0, 3.3, 170.0, 12.0, 60, 99, 3600.0, 40.0)
    n = 60
    for j, field in enumerate(("amplitude", "omega", "heading_deg", "phase", "k")):
        np.testing.assert_allclose(values[j * n:(j + 1) * n], getattr(py, field), rtol=1e-12)
    assert values[-1] == pytest.approx(float(elevation(py, 123.4, 10.0, 2.0, 5.0)), abs=1e-10)
