"""Shared by the tests that drive fmu_src/sk_integrator.c from a small C harness (no tests
here): compile the harness with the integrator, C99, warnings as errors, ASan and UBSan."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

FMU_SRC = Path(__file__).resolve().parents[1] / "fmu_src"


def compile_integrator_harness(directory: Path, source: str) -> Path:
    """The executable of harness C `source` linked with sk_integrator.c (skips without gcc;
    the compiler's errors fail the test)."""
    if shutil.which("gcc") is None:
        pytest.skip("needs gcc")
    (directory / "harness.c").write_text(source)
    exe = directory / "harness"
    res = subprocess.run(["gcc", "-std=c99", "-O1", "-Wall", "-Wextra", "-Werror", "-g",
                          "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                          "-I", str(FMU_SRC), str(directory / "harness.c"),
                          str(FMU_SRC / "sk_integrator.c"), "-o", str(exe), "-lm"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return exe
