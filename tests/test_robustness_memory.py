"""valgrind memcheck over instantiate / initialise / step / state round trip / free cycles of
FMI 2 CS, FMI 2 ME and FMI 3 CS (fmu_src/fuzz/sk_stress.c). The 1 000-cycle run is in
bench/bench_fuzz.py; CI runs 60 (20 of each kind)."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from test_fmu_shared import synthetic_fmus
from test_robustness_shared import build_driver, have_gcc

pytestmark = pytest.mark.skipif(not have_gcc() or shutil.which("valgrind") is None,
                                reason="needs gcc and valgrind")

VALGRIND = ["valgrind", "--leak-check=full", "--show-leak-kinds=all",
            "--errors-for-leak-kinds=all", "--error-exitcode=9"]


def test_no_leak_and_no_invalid_access_over_instance_cycles(tmp_path):
    exe = build_driver(synthetic_fmus(), tmp_path, "sk_stress", sanitize=False)
    res = subprocess.run([*VALGRIND, str(exe), "cycles", "60"], capture_output=True, text=True,
                         timeout=300)
    # exit 9 = valgrind found an error or a leak of any kind (definite, indirect, possible,
    # still reachable); exit 1 = an FMI call in a cycle did not return OK
    assert res.returncode == 0, res.stderr[-4000:]
    assert "cycles 60 bad 0" in res.stdout
    assert "ERROR SUMMARY: 0 errors" in res.stderr
    assert "All heap blocks were freed -- no leaks are possible" in res.stderr
