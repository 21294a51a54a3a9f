"""Shared helpers for tests/test_robustness*.py and bench/bench_fuzz.py (no tests here):
compile the C fuzzing/threads drivers of fmu_src/fuzz/ against the sources packaged in the
synthetic FMUs (fmi2.c and fmi3.c over the same model_data.c), with sanitizers."""

from __future__ import annotations

import atexit
import functools
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

from build_fmu.build import FMU_SRC

FUZZ_SRC = FMU_SRC / "fuzz"
SANITIZE = ("-fsanitize=address,undefined,float-cast-overflow", "-fno-sanitize-recover=all")


def have_gcc() -> bool:
    return shutil.which("gcc") is not None


def _run(cmd: list[str]) -> None:
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}\n{res.stderr[-4000:]}")


def unpack_sources(fmus: dict[int, str], out: Path) -> tuple[Path, Path]:
    """Unzip sources/ of the FMI 2 and FMI 3 FMUs into out/s2 and out/s3."""
    dirs = []
    for v in (2, 3):
        d = out / f"s{v}"
        with zipfile.ZipFile(fmus[v]) as z:
            for name in z.namelist():
                if name.startswith("sources/"):
                    z.extract(name, d)
        dirs.append(d / "sources")
    return dirs[0], dirs[1]


@functools.cache
def _generated_objects(fmu2: str, fmu3: str) -> tuple[Path, Path, tuple[str, ...],
                                                      tuple[str, ...]]:
    """Unpacked sources and the plain -O1 objects of the generated model code (large), once
    per process: (s2, s3, hand-written file names, object paths)."""
    out = Path(tempfile.mkdtemp(prefix="seakeep_robustness_"))
    atexit.register(shutil.rmtree, out, True)
    s2, s3 = unpack_sources({2: fmu2, 3: fmu3}, out)
    hand = tuple(sorted(f.name for f in s2.glob("*.c") if (FMU_SRC / f.name).exists()))
    objs = []
    for f in sorted(f.name for f in s2.glob("*.c") if f.name not in hand):
        obj = out / (f + ".o")
        _run(["gcc", "-std=c99", "-O1", "-w", "-fPIC", "-c", str(s2 / f), "-o", str(obj)])
        objs.append(str(obj))
    return s2, s3, hand, tuple(objs)


def build_driver(fmus: dict[int, str], out: Path, driver: str, *, sanitize: bool = True,
                 extra: tuple[str, ...] = ()) -> Path:
    """Compile fmu_src/fuzz/<driver>.c with both FMI versions' wrappers and the hand-written
    core of the packaged sources (sanitizers by default) into out/<driver>; the generated
    model code is compiled once per process, plain."""
    s2, s3, hand, objs = _generated_objects(str(fmus[2]), str(fmus[3]))
    out.mkdir(parents=True, exist_ok=True)
    exe = out / driver
    flags = list(SANITIZE) if sanitize else []
    _run(["gcc", "-std=c99", "-g", "-O1", "-Wall", "-Wextra", "-Werror", *flags, *extra,
          "-DSK_HAVE_WAVES", "-I", str(s2), "-I", str(s3), str(FUZZ_SRC / f"{driver}.c"),
          *[str(s2 / f) for f in hand], str(s3 / "fmi3.c"), *objs,
          "-o", str(exe), "-lm", "-lpthread"])
    return exe


def parse_summary(stdout: str) -> dict[str, float]:
    """The 'calls N ok N ...' line of sk_fuzz as a dict."""
    line = next(ln for ln in stdout.splitlines() if ln.startswith("calls "))
    words = line.split()
    return {words[i]: float(words[i + 1]) for i in range(0, len(words), 2)}
