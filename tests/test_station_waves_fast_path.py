"""fmu_src/sk_station_waves.c: its kernels (sk_station_waves_kernel) against each other and
against the Python module (seakeep_model.motion.nonlinear.station_waves).

- "sse2" (the fallback, forced by SK_STATION_WAVES_NO_AVX2=1) and "scalar" (compilers without
  SSE2) give the same station values bit for bit;
- "avx2-fma" (chosen at run time on CPUs with AVX2 and FMA) agrees with the fallback within
  the round-off bound of the fused multiply-adds (derived at `_fma_bound`);
- all give the Python module's values to round-off,

for the shapes that take the code's other paths: station counts that are not a multiple of
the 8 stations (two quads) or 2 (a pair) of a kernel step (padded lanes, a lone last quad),
odd and tiny component counts, no sea at all, and basis counts whose row blocks are not the
M = 5 ones (M = 1, 2, 3, 4, 16: every row block of either kernel). Compiled with -Wall
-Wextra -Werror -pedantic under AddressSanitizer and UndefinedBehaviorSanitizer (the avx2
kernel's aligned loads fault on a misaligned table); -DSK_SW_NO_AVX2 leaves the avx2 kernel
out."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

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
SHAPES = ((50, 40, 5), (37, 21, 5), (1, 11, 5), (0, 7, 5), (13, 1, 3), (20, 4, 1), (9, 6, 16),
          (25, 13, 2), (16, 9, 4), (50, 5, 5))
NO_AVX2 = "SK_STATION_WAVES_NO_AVX2"
EPS = np.finfo(float).eps / 2   # unit round-off u = 2^-53

KERNEL_PROBE = r"""
#include <stdio.h>
#include "sk_station_waves.h"
int main(void)
{
    double one = 1.0, zero = 0.0;
    sk_station_waves *sw = NULL;
    if (sk_station_waves_setup(&sw, 1, &one, &one, &zero, &zero, &one, 1, &zero, 5)) return 2;
    printf("%s\n", sk_station_waves_kernel(sw));
    sk_station_waves_free(&sw);
    printf("%s\n", sk_station_waves_kernel(sw));
    return 0;
}
"""


def _cpu_has_avx2_fma() -> bool:
    try:
        flags = Path("/proc/cpuinfo").read_text().split("flags", 2)[1].split("\n", 1)[0].split()
    except (OSError, IndexError):
        return False
    return "avx2" in flags and "fma" in flags


@pytest.fixture(scope="module")
def builds(tmp_path_factory):
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    d = tmp_path_factory.mktemp("station_waves_fast_path")
    (d / "harness.c").write_text(HARNESS)
    (d / "probe.c").write_text(KERNEL_PROBE)
    exes = {}
    for label, flags, progs in (("simd", [], ("harness", "probe")),
                                ("scalar", ["-U__SSE2__"], ("harness", "probe")),
                                ("no_avx2", ["-DSK_SW_NO_AVX2"], ("probe",))):
        for prog in progs:
            exe = d / f"{prog}_{label}"
            res = subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic",
                                  "-g", "-O1", *flags, "-fsanitize=address,undefined",
                                  "-fno-sanitize-recover=all", "-I", str(FMU_SRC),
                                  str(d / f"{prog}.c"), str(FMU_SRC / "sk_station_waves.c"),
                                  str(FMU_SRC / "sk_excitation.c"), "-o", str(exe), "-lm"],
                                 capture_output=True, text=True)
            assert res.returncode == 0 and res.stderr == "", res.stderr
            exes[prog, label] = exe
    return exes


def _env(no_avx2: str | None) -> dict:
    env = {k: v for k, v in os.environ.items() if k != NO_AVX2}
    if no_avx2 is not None:
        env[NO_AVX2] = no_avx2
    return env


def _kernel(builds, label: str, no_avx2: str | None = None) -> list[str]:
    out = subprocess.run([str(builds["probe", label])], capture_output=True, text=True,
                         check=True, env=_env(no_avx2))
    return out.stdout.split()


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


def _run(exe, comps, x, nb, times, no_avx2: str | None = None) -> np.ndarray:
    n, nt = len(comps[0]), len(times[0])
    data = np.concatenate([[n, len(x), nb, nt], *comps, x, np.column_stack(times).ravel()])
    out = subprocess.run([str(exe)], input=data.tobytes(), capture_output=True, check=True,
                         env=_env(no_avx2))
    return np.frombuffer(out.stdout).reshape(nt, n_inputs(len(x), nb))


def _fma_bound(comps, ns: int, nb: int, times) -> np.ndarray:
    """(times, inputs) bound of |avx2 - fallback|.

    Both kernels share psi_j, its sin/cos and the tables ac, as (the same code); they differ in
    the phasor p = ac cos psi + as sin psi (|p| <= a_j; rounding <= 2 sqrt(2) u a_j unfused,
    less fused) and in the sum of c_j p_j over the n components in the order of j (products
    rounded or not, n - 1 rounded additions: <= (n + 1) u sum |c_j| |p_j| to first order).
    Each kernel is thus within (n + 4) u B of the exact sum, B = sum_j |c_j| a_j, and the two
    within 2 (n + 4) u B; the final product with the ramp factor r adds 2 u r B. So the bound
    is 2 (n + 5) u r B per quantity: c = the quantity's coefficient (station_waves.py
    docstring), the same at every station. It is a worst case, ~sqrt(n) above the typical
    difference, and ~1e-14 of the values: any indexing or lane mistake is O(B) and fails."""
    a, w, mu_deg, _, k = comps
    n = len(a)
    kappa = basis_nodes(k, nb)
    wm = np.abs(basis_weights(k, kappa))              # (M, n)
    cmu = np.cos(np.radians(mu_deg))
    kc = k * cmu
    out = np.zeros((len(times[0]), n_inputs(ns, nb)))
    for it, (speed, scale) in enumerate(zip(times[2], times[3], strict=True)):
        we = np.abs(w - kc * speed)
        per = [np.sum(np.abs(kc) * a), np.sum(we * a), np.sum(np.abs(kc) * we * a)]
        for m in range(nb):
            per += [np.sum(wm[m] * a), np.sum(wm[m] * w * a), np.sum(wm[m] * w * np.abs(cmu) * a),
                    np.sum(wm[m] * w * we * a), np.sum(wm[m] * w * np.abs(cmu) * we * a)]
        out[it, nb + 2:] = np.tile(2 * (n + 5) * EPS * scale * np.array(per), ns)
    return out


def test_kernel_choice_and_the_switch_to_the_fallback(builds):
    # the probe reports the kernel of its instance, then "none" after freeing it
    assert _kernel(builds, "scalar") == ["scalar", "none"]          # no SSE2: never avx2
    assert _kernel(builds, "simd", "1") == ["sse2", "none"]          # forced fallback
    assert _kernel(builds, "no_avx2") == ["sse2", "none"]            # compiled out
    expect = "avx2-fma" if _cpu_has_avx2_fma() else "sse2"
    assert _kernel(builds, "simd") == [expect, "none"]
    assert _kernel(builds, "simd", "0") == [expect, "none"]          # "0" and "": not forced
    assert _kernel(builds, "simd", "") == [expect, "none"]


@pytest.mark.parametrize("shape", SHAPES, ids=lambda s: f"n{s[0]}-s{s[1]}-m{s[2]}")
def test_kernels_agree_with_each_other_and_with_python(builds, shape):
    n, ns, nb = shape
    comps, x, times = _case(n, ns, seed=n + 100 * ns + nb)
    fallback = _run(builds["harness", "simd"], comps, x, nb, times, no_avx2="1")
    scalar = _run(builds["harness", "scalar"], comps, x, nb, times)
    fast = _run(builds["harness", "simd"], comps, x, nb, times)
    # sse2 lanes do the scalar code's operations in its order: no rounding difference at all
    assert fallback.tobytes() == scalar.tobytes()
    # kappa and the energies are computed by the same code on every kernel
    assert fast[:, :nb + 2].tobytes() == fallback[:, :nb + 2].tobytes()
    assert np.all(np.abs(fast - fallback) <= _fma_bound(comps, ns, nb, times))
    if n == 0:   # no sea: the basis at k = 0, no energy, every station quantity exactly 0
        assert not np.any(fast) and not np.any(fallback)
        return
    kappa = basis_nodes(comps[4], nb)
    py = StationSea(*comps, x, kappa, basis_weights(comps[4], kappa)).values(*times)
    assert np.max(np.abs(py[:, nb + 2:])) > 0.1          # a real sea at the stations
    assert not np.any(fast[2, nb + 2:])                  # ramp factor 0: the quantities vanish
    # round-off: the phases reach w t ~ 6000 rad, whose rounding is ~1e-12 rad; 1e-11 of the
    # largest value as tests/test_nonlinear_irregular.py
    for values in (fast, fallback):
        assert np.max(np.abs(values - py)) <= 1e-11 * np.max(np.abs(py))
