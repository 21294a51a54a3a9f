"""Benchmark of the nonlinear FMU in an irregular sea (issue "Nonlinear motions").

Scenario: the built-in Wigley hull with 40 stations (its TOML with n_stations = 40), the
nonlinear heave-pitch-roll FMU (seakeep_model.motion.nonlinear, with the sea at its stations
from fmu_src/sk_station_waves.c) and the linear FMU of the same hull, both through the minimal
C driver (fmu_src/driver/sk_driver.c `bench`: JONSWAP Hs 4 m, Tp 10 s, mu 150 deg,
long-crested, seed 1) with 50 components at 0.05 s communication steps (= solver.max_step),
in one run (the driver compiled from the generated sources with the FMU's own flags).
Reported: x real time of each (CPU time of the stepping loop, the driver's clock()), the
ratio nonlinear / linear time, and the cost of one station-sea fill (sk_station_waves_eval
alone; ROS2 fills once a step, SDIRK2 twice). Goal (issue): the nonlinear FMU >= 2000 x real
time.

quick=True: 11 stations, 60 s of sea (a smoke run). Full: 40 stations, 600 s of sea (the
build takes ~55 s: one strip function called per station keeps the generated C small).

Measured (2026-12-15 05:23 and 05:30 UTC, this 2-core machine, best of 9 runs; the VM's
speed drifts by up to 40 % over minutes): 40 strips: nonlinear 2 302 x and 2 315 x real time
in two runs (21.6 us a step; the linear FMU 28 700 x and 29 400 x beside them); one
station-sea fill 4.8 us in those runs (3.2 us in a faster machine state); heave RMS 0.626 m
nonlinear, 0.628 m linear. Goal 2000 x: met. Callgrind (stable): 239k instructions a step
(the 600 s run, 2.87e9 in all). History: 27 x (1.85 ms a step) with the unrolled 30 MB model
and SDIRK2 (7.8 evaluations a step, ~15 min to compile); 510-633 x with the strip written
once (station.py) and ROS2 (2 evaluations, 889k instructions a step); 1 294-1 856 x (303k)
with LAM3 (one evaluation a step, the one that gives the outputs), the AVX2 station sums
(7.5 -> 3.2 us), the table rows fetched by parametric slices instead of an interpolant, the
frozen Smith factors' rate without a derivative call, the wave.amplitude = 0 variant and
the generated C at -O2; now (239k) the orbital velocity's rate from dG/dh = b e^{k'h}, the
strip on a placeholder of the immersion, the events sampled from the outputs, the row
copies vectorised (-fvect-cost-model=dynamic), the table decode without copysign and W
kept 1 600 steps.

    .venv/bin/python bench/bench_nonlinear.py [--quick] [--json]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOAL = 2000.0           # x real time, nonlinear FMU, 40 strips, 50 components, 0.05 s
REPEATS = 9             # runs of each driver, the best reported (this VM's timings vary ~30 %)
STEP = 0.05
COMPONENTS = 50


def compile_driver(model, directory: Path) -> Path:
    """The C driver linked with the FMU's generated and hand-written sources (FMI 2 adapter),
    compiled as the FMU's binary is (build_fmu.build.optimisation_flags; two at a time): the
    same code without building the archive first (one compile of the large generated file
    instead of two)."""
    from build_fmu.build import generate_sources, optimisation_flags

    _, sources, defines, _ = generate_sources(model, directory, 2, "bench", STEP)
    sources = [f for f in sources if f != "fmi3.c"]
    flags = ["-std=c99", *[f"-D{d}" for d in defines], "-I", str(directory)]
    jobs, objects = [], []
    files = [(ROOT / "fmu_src" / "driver" / "sk_driver.c")] + [directory / f for f in sources]
    for src in sorted(files, key=lambda f: -f.stat().st_size):
        obj = directory / (src.name + ".o")
        objects.append(str(obj))
        jobs.append(subprocess.Popen(["cc", *optimisation_flags(src, "cc"), *flags, "-c",
                                      str(src), "-o", str(obj)]))
        if len(jobs) >= 2:
            if jobs.pop(0).wait():
                raise RuntimeError(f"compiling for the driver failed ({src.name})")
    for job in jobs:
        if job.wait():
            raise RuntimeError("compiling for the driver failed")
    exe = directory / "sk_driver"
    subprocess.run(["cc", *objects, "-o", str(exe), "-lm"], check=True, capture_output=True)
    return exe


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


FILL_HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "sk_station_waves.h"
int main(int argc, char **argv)
{
    int ns = atoi(argv[1]), n = atoi(argv[2]), nb = 5, j, i, reps = 4000;
    double *a = malloc(5 * (size_t)n * sizeof *a), *x = malloc((size_t)ns * sizeof *x);
    double *out = malloc((size_t)(nb + 2 + ns * (3 + 5 * nb)) * sizeof *out), acc = 0.0;
    sk_station_waves *sw = NULL;
    clock_t t0;
    for (j = 0; j < n; j++) {
        double w = 0.3 + 1.8 * j / n;
        a[j] = 0.1; a[n + j] = w; a[2 * n + j] = 150.0; a[3 * n + j] = j;
        a[4 * n + j] = w * w / 9.81;
    }
    for (i = 0; i < ns; i++) x[i] = -50.0 + 100.0 * i / (ns - 1);
    if (sk_station_waves_setup(&sw, n, a, a + n, a + 2 * n, a + 3 * n, a + 4 * n, ns, x, nb))
        return 2;
    t0 = clock();
    for (i = 0; i < reps; i++) {
        sk_station_waves_eval(sw, 0.05 * i, 0.25 * i, 5.0, 1.0, out);
        acc += out[nb + 2];
    }
    printf("us %.6f %g\n", 1e6 * (double)(clock() - t0) / CLOCKS_PER_SEC / reps, acc);
    sk_station_waves_free(&sw);
    free(a); free(x); free(out);
    return 0;
}
"""


def fill_cost_us(n_stations: int, tmp: Path) -> float:
    """CPU microseconds of one sk_station_waves_eval (M = 5, COMPONENTS components), -O2."""
    src = tmp / "fill.c"
    src.write_text(FILL_HARNESS)
    exe = tmp / "fill"
    fmu_src = ROOT / "fmu_src"
    subprocess.run(["cc", "-std=c99", "-O2", "-I", str(fmu_src), str(src),
                    str(fmu_src / "sk_station_waves.c"), str(fmu_src / "sk_excitation.c"),
                    "-o", str(exe), "-lm"], check=True, capture_output=True)
    out = subprocess.run([str(exe), str(n_stations), str(COMPONENTS)], check=True,
                         capture_output=True, text=True).stdout.split()
    return float(out[1])


def report(n_stations: int = 40, sea_s: float = 600.0) -> dict:
    from build_fmu.hull import model_from_hull

    out: dict = {"stations": n_stations, "components": COMPONENTS, "step_s": STEP,
                 "sea_s": sea_s}
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        hull = hull_file(tmp, n_stations)
        exes = {}
        for kind in ("nonlinear", "linear"):
            t0 = time.perf_counter()
            sym = model_from_hull(hull, kind=kind)
            d = tmp / kind
            d.mkdir()
            exes[kind] = compile_driver(sym, d)
            out[kind] = {"states": sym.nx, "inputs": sym.nu,
                         "build_s": time.perf_counter() - t0,
                         "integrator": sym.info.get("integrator", "sdirk2")}
        runs: dict[str, list] = {kind: [] for kind in exes}
        for _ in range(REPEATS):        # interleaved: both see the same machine load
            for kind, exe in exes.items():
                runs[kind].append(_drive(exe, sea_s))
        for kind, rows in runs.items():
            cpu, rms = min(rows)          # best of REPEATS (the runs are bitwise equal)
            out[kind].update(cpu_s=cpu, cpu_s_runs=[r[0] for r in rows],
                             realtime_factor=sea_s / cpu, heave_rms_m=rms)
        out["station_fill_us"] = fill_cost_us(n_stations, tmp)
    steps = sea_s / STEP
    out["nonlinear_us_per_step"] = 1e6 * out["nonlinear"]["cpu_s"] / steps
    # station fills per step: SDIRK2's stages are at t + gamma h and t + h (two); ROS2's and
    # LAM3's evaluations at the step's ends (the end's fill is the next step's start: one)
    out["station_fills_per_step"] = 2 if out["nonlinear"]["integrator"] == "sdirk2" else 1
    out["station_fill_share"] = (out["station_fills_per_step"] * out["station_fill_us"]
                                 / out["nonlinear_us_per_step"])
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
    rep["notes"] = [f"nonlinear FMU {rep['nonlinear_us_per_step']:.1f} us per step, of which "
                    f"the station sea ({rep['station_fills_per_step']} fill(s) of "
                    f"{rep['station_fill_us']:.1f} us) "
                    f"{100 * rep['station_fill_share']:.0f} %",
                    f"C driver, JONSWAP Hs 4 m Tp 10 s mu 150 deg, {rep['sea_s']:g} s of sea at "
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
