"""Fuzzing the FMU's C API: fmu_src/fuzz/sk_fuzz.c issues seeded random sequences of FMI 2.0
and FMI 3.0 calls (CS and ME; in and out of order; bad value references, NaN/Inf/huge values,
bad steps, corrupted serialized states, NULL arguments) under ASan + UBSan. The long runs
(>= 100 000 calls) are in bench/bench_fuzz.py."""

from __future__ import annotations

import subprocess

import pytest
from test_fmu_shared import synthetic_fmus
from test_robustness_shared import build_driver, have_gcc, parse_summary

pytestmark = pytest.mark.skipif(not have_gcc(), reason="needs gcc")


@pytest.fixture(scope="module")
def fuzzer(tmp_path_factory):
    return build_driver(synthetic_fmus(), tmp_path_factory.mktemp("fuzz"), "sk_fuzz")


@pytest.mark.parametrize("seed", [1, 2])
def test_random_call_sequences_never_crash_and_every_refusal_is_logged(fuzzer, seed):
    """5 000 calls per seed (10 000 in all): the sanitizers abort on any invalid access or UB
    (exit code != 0, 'runtime error'/'AddressSanitizer' on stderr); the harness counts every
    non-OK status that came without a log message ('unlogged') and every OK getter that
    returned a non-finite value or legal call that was refused ('violations')."""
    res = subprocess.run([str(fuzzer), "5000", str(seed)], capture_output=True, text=True,
                         timeout=60)
    assert "runtime error" not in res.stderr and "Sanitizer" not in res.stderr, res.stderr[-3000:]
    assert res.returncode == 0, res.stdout + res.stderr[-3000:]
    s = parse_summary(res.stdout)
    assert s["calls"] >= 5000 and s["unlogged"] == 0 and s["violations"] == 0
    # the sequences reach deep: many are refused, but most calls (the legal driver) succeed,
    # and both kinds of outcome occur in numbers (these counts are deterministic per seed)
    assert s["ok"] > 0.6 * s["calls"] and s["error"] > 200 and s["discard"] > 0
    deep = {ln.split()[1]: int(ln.split()[2]) for ln in res.stdout.splitlines()
            if ln.startswith("ok ")}
    for fn in ("fmi2DoStep", "fmi3DoStep", "fmi2DeSerializeFMUstate", "fmi3SetFMUState",
               "fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"):
        assert deep[fn] >= 5, (fn, deep)
    # no call hangs: the slowest single call stays far below the harness's 5 s limit
    assert s["max_call_ms"] < 2000


def test_the_fuzzer_is_deterministic(fuzzer):
    """Same seed, same sequence, same outcome counts (a failure is reproducible)."""
    runs = [subprocess.run([str(fuzzer), "1500", "7"], capture_output=True, text=True,
                           timeout=60).stdout for _ in range(2)]
    strip = [[ln for ln in r.splitlines() if "max_call_ms" not in ln] for r in runs]
    assert strip[0] == strip[1]
