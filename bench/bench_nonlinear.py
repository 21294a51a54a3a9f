"""Benchmark of the nonlinear FMU in an irregular sea (issue "Nonlinear motions").

Scenario: the built-in Wigley hull with 40 stations (its TOML with n_stations = 40), the
nonlinear heave-pitch-roll FMU (seakeep_model.motion.nonlinear, with the sea at its stations
from fmu_src/sk_station_waves.c) and the linear FMU of the same hull, both through the minimal
C driver (fmu_src/driver/sk_driver.c `bench`: JONSWAP Hs 4 m, Tp 10 s, mu 150 deg,
long-crested, seed 1) with 50 components at 0.05 s communication steps (= solver.max_step),
in one run. Reported: x real time of each (CPU time of the stepping loop, the driver's
clock()) and the ratio nonlinear / linear time. Goal (issue): the nonlinear FMU >= 2000 x
real time.

quick=True: 11 stations, 60 s of sea (a smoke run; the nonlinear FMU still takes about a
minute to compile). Full: 40 stations, 600 s of sea (the nonlinear build takes minutes).

    .venv/bin/python bench/bench_nonlinear.py [--quick] [--json]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOAL = 2000.0           # x real time, nonlinear FMU, 40 strips, 50 components, 0.05 s
STEP = 0.05
COMPONENTS = 50


def _compile_driver():
    """bench_fmu.compile_driver (the driver linked with every C source the FMU ships, -O2)."""
    spec = importlib.util.spec_from_file_location("seakeep_bench_fmu_helpers",
                                                  ROOT / "bench" / "bench_fmu.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.compile_driver


def hull_file(directory: Path, n_stations: int) -> Path:
    """The built-in Wigley TOML with n_stations stations."""
    text = (ROOT / "seakeep_model" / "hull" / "builtin" / "wigley.toml").read_text()
    text = text.replace("# n_stations = 21", f"n_stations = {n_stations}  #")
    path = directory / f"wigley{n_stations}.toml"
    path.write_text(text)
    return path


def _drive(exe: Path, sea_s: float) -> tuple[float, float]:
    proc = subprocess.run([str(exe), "bench", repr(sea_s), repr(STEP), str(COMPONENTS)],
                          check=True, capture_output=True, text=True)
    words = proc.stdout.split()
    return float(words[words.index("wall_s") + 1]), float(words[-1])


def report(n_stations: int = 40, sea_s: float = 600.0) -> dict:
    from build_fmu import build_fmu
    from build_fmu.hull import model_from_hull

    compile_driver = _compile_driver()
    out: dict = {"stations": n_stations, "components": COMPONENTS, "step_s": STEP,
                 "sea_s": sea_s}
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        hull = hull_file(tmp, n_stations)
        for kind in ("nonlinear", "linear"):
            t0 = time.perf_counter()
            sym = model_from_hull(hull, kind=kind)
            fmu = build_fmu(sym, tmp / f"{kind}.fmu", 2, osp_beside=False, max_step=STEP)
            build_s = time.perf_counter() - t0
            d = tmp / kind
            d.mkdir()
            exe = compile_driver(fmu, d)
            cpu, rms = _drive(exe, sea_s)
            out[kind] = {"states": sym.nx, "inputs": sym.nu, "build_s": build_s, "cpu_s": cpu,
                         "realtime_factor": sea_s / cpu, "heave_rms_m": rms}
    out["nonlinear_over_linear_time"] = out["nonlinear"]["cpu_s"] / out["linear"]["cpu_s"]
    return out


def run(quick: bool = False) -> dict:
    """For `seakeep bench`: the report plus `ratios`, `goals` and `notes`."""
    rep = report(11, 60.0) if quick else report(40, 600.0)
    nl, li = rep["nonlinear"], rep["linear"]
    label = f"nonlinear FMU ({rep['stations']} strips, {COMPONENTS} components), x real time"
    rep["ratios"] = {label: nl["realtime_factor"],
                     "linear FMU (same hull and sea), x real time": li["realtime_factor"],
                     "nonlinear / linear FMU time": rep["nonlinear_over_linear_time"]}
    rep["goals"] = {label: GOAL}
    rep["notes"] = [f"C driver, JONSWAP Hs 4 m Tp 10 s mu 150 deg, {rep['sea_s']:g} s of sea at "
                    f"{STEP} s steps; nonlinear {nl['states']} states, built in "
                    f"{nl['build_s']:.0f} s; heave RMS nonlinear {nl['heave_rms_m']:.3f} m, "
                    f"linear {li['heave_rms_m']:.3f} m"]
    return rep


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    rep = run(a.quick)
    if a.json:
        print(json.dumps(rep, indent=2))
        return
    for key, val in rep["ratios"].items():
        print(f"{key}: {val:.4g}")
    for note in rep["notes"]:
        print(note)


if __name__ == "__main__":
    main()
