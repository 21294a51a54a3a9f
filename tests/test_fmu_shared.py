"""Shared, built-once FMUs for tests/test_fmu*.py (no tests here): the synthetic database's
model with a named point "bow", as FMI 2.0 and FMI 3.0 FMUs, built once per test process
into a temporary directory removed at exit."""

from __future__ import annotations

import atexit
import functools
import shutil
import tempfile
from pathlib import Path

from build_fmu import build_fmu
from seakeep_model.symbolic import ModelOptions, build_model
from seakeep_model.symbolic.synthetic import synthetic_database

POINTS = {"bow": (45.0, 0.0, -5.0)}


@functools.cache
def synthetic_db():
    return synthetic_database()


@functools.cache
def synthetic_model():
    return build_model(synthetic_db(), ModelOptions(points=POINTS))


@functools.cache
def synthetic_fmus() -> dict[int, str]:
    """{2: path, 3: path} of the synthetic model's FMUs."""
    d = Path(tempfile.mkdtemp(prefix="seakeep_test_fmu_"))
    atexit.register(shutil.rmtree, d, True)
    return {v: str(build_fmu(synthetic_model(), d / f"ship{v}.fmu", v, osp_beside=False))
            for v in (2, 3)}
