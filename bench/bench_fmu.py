"""Benchmark of the seakeeping FMU against the same model in Python, on ONE scenario.

Scenario: the built-in wigley hull's linear model (strip theory -> 6-DOF Cummins model with
the fitted radiation states), an irregular sea JONSWAP Hs 4 m, Tp 10 s, gamma 3.3, mu 150 deg,
long-crested, 100 components, seed 1, communication step 0.05 s (= solver.max_step), 3 hours,
run by

  1. a minimal C driver linked with the FMU's sources (fmu_src/driver/sk_driver.c, -O2),
  2. FMPy (simulate_fmu, Co-Simulation, output every step),
  3. the Python model, seakeep_model.motion.timedomain.simulate: "sdirk2" (the FMU's scheme in
     numpy/CasADi) and "radau" (scipy.integrate.solve_ivp(method="Radau"), rtol 1e-6, the
     CasADi Jacobian).

The C driver and FMPy run the whole duration; the Python runs cover a shorter window from
t = 0 (--python-window, --scipy-window) and their times are scaled linearly to the whole
duration (fixed steps for SDIRK2; Radau's step size is set by the stationary sea, so its cost
is also linear in the duration): the output says so.  Times are CPU seconds of the process
(time.process_time; the C driver's clock() around its stepping loop), which a shared machine
disturbs less than wall time; wall times are reported beside them.  With valgrind present, the
C driver is also run under callgrind for 60 s of sea: instructions per step, a repeatable
measure independent of the machine's load.

Goals (issue "The seakeeping FMU"): C driver >= 20 000 x real time; >= 100 x faster than
scipy's solve_ivp on the same model.

Also (not with --quick or --no-nonlinear): the nonlinear wigley FMU (large-amplitude
heave-pitch-roll, seakeep_model.motion.nonlinear, 21 stations; built in ~20 s) through the
same driver in one regular wave (amplitude 2 m, omega 0.6 rad/s, head seas, no irregular
sea), 300 s at 0.05 s: x real time (goal of the issue: >= 2000 x, stated there for 40 strips
and 50 components: bench/bench_nonlinear.py). Measured 2026-12-15: 3 686 x (05:23 UTC; 2 853 x
and 3 188 x earlier that day, before the strip's G-rate identity, the immersion placeholder
and the vectorised row copies; 1 288 x with ROS2, 87.5 x before the strip function).

    .venv/bin/python bench/bench_fmu.py [--quick] [--duration 10800] [--components 100]
                                        [--model wigley|synthetic] [--no-nonlinear] [--json]

`run(quick)` returns the report as a dict (used by `seakeep bench`).  --quick: the synthetic
model (no strip theory), 120 s of sea, Python windows of 30 s and 10 s: a smoke run.
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SEA = dict(spectrum="jonswap", hs=4.0, tp=10.0, gamma=3.3, direction_deg=150.0, spreading=0.0,
           seed=1)
REALTIME_GOAL = 20000.0   # x real time, C driver
SCIPY_GOAL = 100.0        # scipy solve_ivp time / C driver time
CALLGRIND_SEA_S = 60.0
NONLINEAR_GOAL = 2000.0   # x real time, nonlinear FMU
NONLINEAR_WAVE = (2.0, 0.6, 180.0)   # amplitude m, omega rad/s, heading deg
NONLINEAR_SEA_S = 300.0


def _model(kind: str):
    if kind == "wigley":
        from build_fmu.hull import model_from_hull

        return model_from_hull("wigley")
    if kind == "synthetic":
        from seakeep_model.symbolic import build_model
        from seakeep_model.symbolic.synthetic import synthetic_database

        return build_model(synthetic_database())
    raise ValueError(f"model '{kind}': wigley or synthetic")


def compile_driver(fmu: Path, tmp: Path) -> Path:
    """The C driver linked with every C source the FMU ships (FMI 2 adapter), -O2 as the FMU."""
    src = tmp / "unzipped"
    with zipfile.ZipFile(fmu) as z:
        z.extractall(src)
    s = src / "sources"
    sources = sorted(str(f) for f in s.glob("*.c") if f.name != "fmi3.c")
    exe = tmp / "sk_driver"
    subprocess.run(["cc", "-std=c99", "-O2", "-DSK_HAVE_WAVES", "-I", str(s),
                    str(ROOT / "fmu_src" / "driver" / "sk_driver.c"), *sources, "-o", str(exe),
                    "-lm"], check=True, capture_output=True)
    return exe


def _driver(exe: Path, duration: float, step: float, components: int,
            prefix: tuple[str, ...] = ()) -> tuple[float, float, str, str]:
    """(CPU s of the stepping loop, heave RMS, stderr, fingerprint of the heave trace) of one
    driver run."""
    proc = subprocess.run([*prefix, str(exe), "bench", repr(duration), repr(step),
                           str(components)], check=True, capture_output=True, text=True)
    words = proc.stdout.split()
    return (float(words[words.index("wall_s") + 1]), float(words[-1]), proc.stderr,
            words[words.index("trace_fnv") + 1])


def callgrind_instructions(exe: Path, step: float, components: int, tmp: Path) -> float | None:
    """Instructions per step of the whole driver run (set-up included, amortised over
    CALLGRIND_SEA_S of sea) under valgrind --tool=callgrind; None without valgrind."""
    if not shutil.which("valgrind"):
        return None
    out = tmp / "callgrind.out"
    _, _, err, _ = _driver(exe, CALLGRIND_SEA_S, step, components,
                           ("valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"))
    refs = [line for line in err.splitlines() if "refs:" in line]
    if not refs:
        return None
    return float(refs[-1].split()[-1].replace(",", "")) / round(CALLGRIND_SEA_S / step)


def nonlinear_run(step: float, tmp: Path) -> dict:
    """The nonlinear wigley FMU through the C driver in one regular wave."""
    from build_fmu import build_fmu
    from build_fmu.hull import model_from_hull

    sym = model_from_hull("wigley", kind="nonlinear")
    t0 = time.perf_counter()
    fmu = build_fmu(sym, tmp / "nonlinear.fmu", 2, osp_beside=False, max_step=step)
    build_s = time.perf_counter() - t0
    d = tmp / "nl"
    d.mkdir()
    exe = compile_driver(fmu, d)
    amp, omega, heading = NONLINEAR_WAVE
    proc = subprocess.run([str(exe), "bench-regular", repr(NONLINEAR_SEA_S), repr(step),
                           repr(amp), repr(omega), repr(heading)], check=True,
                          capture_output=True, text=True)
    words = proc.stdout.split()
    cpu = float(words[words.index("wall_s") + 1])
    return {"states": sym.nx, "sea_s": NONLINEAR_SEA_S, "wave": NONLINEAR_WAVE,
            "build_s": build_s, "cpu_s": cpu, "realtime_factor": NONLINEAR_SEA_S / cpu,
            "heave_rms_m": float(words[-1])}


def _timed(fn):
    c0, w0 = time.process_time(), time.perf_counter()
    out = fn()
    return time.process_time() - c0, time.perf_counter() - w0, out


def run(quick: bool = False, *, model: str | None = None, duration: float | None = None,
        step: float = 0.05, components: int = 100, python_window: float | None = None,
        scipy_window: float | None = None, repeats: int = 3,
        nonlinear: bool | None = None) -> dict:
    """The benchmark report (see the module docstring): scenario, one row per runner with CPU
    and wall seconds (scaled to the whole duration where a window was run), real-time
    factors, ratios to the C driver, heave RMS, callgrind instructions per step, goals."""
    from fmpy import simulate_fmu

    from build_fmu import build_fmu
    from seakeep_model.motion.timedomain import simulate
    from seakeep_model.waves import synthesize_components

    model = model or ("synthetic" if quick else "wigley")
    nonlinear = (not quick) if nonlinear is None else nonlinear
    duration = duration or (120.0 if quick else 10800.0)
    python_window = min(duration, python_window or (30.0 if quick else 1800.0))
    scipy_window = min(duration, scipy_window or (10.0 if quick else 600.0))
    sym = _model(model)
    start = {"sea.spectrum": 1, "sea.Hs": SEA["hs"], "sea.Tp": SEA["tp"],
             "sea.gamma": SEA["gamma"], "sea.direction": SEA["direction_deg"],
             "sea.components": components, "sea.seed": SEA["seed"], "solver.max_step": step}
    rows: list[dict] = []

    def row(name, cpu, wall, window, rms):
        scale = duration / window
        rows.append({"run": name, "window_s": window, "scaled": window < duration,
                     "cpu_s": cpu * scale, "wall_s": wall * scale, "heave_rms_m": rms,
                     "realtime_factor": duration / (cpu * scale)})

    with tempfile.TemporaryDirectory(prefix="seakeep_bench_") as tmp:
        tmp = Path(tmp)
        fmu = build_fmu(sym, tmp / "bench.fmu", 2, osp_beside=False, max_step=step)
        exe = compile_driver(fmu, tmp)
        best, prints = None, []
        for _ in range(1 if quick else repeats):   # best of `repeats`: the machine is shared
            w0 = time.perf_counter()
            cpu, rms, _, fnv = _driver(exe, duration, step, components)
            wall = time.perf_counter() - w0
            best = min(best or (cpu, wall, rms), (cpu, wall, rms))
            prints.append(fnv)
        row("C driver (FMI 2 CS)", best[0], best[1], duration, best[2])
        rows[-1]["trace_fnv"] = prints   # all equal: the repeated runs are bitwise equal
        instructions = None if quick else callgrind_instructions(exe, step, components, tmp)

        cpu, wall, res = _timed(lambda: simulate_fmu(
            str(fmu), stop_time=duration, output_interval=step, start_values=start,
            output=["motion.heave"]))
        row("FMPy simulate_fmu (CS)", cpu, wall, duration,
            float(np.sqrt(np.mean(res["motion.heave"][1:] ** 2))))
        nl = nonlinear_run(step, tmp) if nonlinear else None

    comps = synthesize_components(**SEA, n=components)
    for method, window, label in (("sdirk2", python_window, "Python simulate, SDIRK2"),
                                  ("radau", scipy_window, "scipy solve_ivp Radau rtol 1e-6")):
        cpu, wall, ds = _timed(lambda m=method, w=window: simulate(
            sym, w, step, waves=comps, method=m, rtol=1e-6))
        row(label, cpu, wall, window, float(np.sqrt(np.mean(ds["motion.heave"].values[1:] ** 2))))

    c_cpu = rows[0]["cpu_s"]
    for r in rows:
        r["ratio_to_c"] = r["cpu_s"] / c_cpu
    by = {r["run"]: r for r in rows}
    scipy_ratio = by["scipy solve_ivp Radau rtol 1e-6"]["ratio_to_c"]
    ratios = {
        "C driver, x real time": rows[0]["realtime_factor"],
        "FMPy / C driver (CPU time)": by["FMPy simulate_fmu (CS)"]["ratio_to_c"],
        "Python SDIRK2 / C driver": by["Python simulate, SDIRK2"]["ratio_to_c"],
        "scipy Radau / C driver": scipy_ratio,
    }
    goals = {"C driver, x real time": REALTIME_GOAL, "scipy Radau / C driver": SCIPY_GOAL}
    if nl:
        ratios["nonlinear FMU (regular wave), x real time"] = nl["realtime_factor"]
        goals["nonlinear FMU (regular wave), x real time"] = NONLINEAR_GOAL
    return {
        "name": "fmu",
        "scenario": {"model": model, "states": sym.nx, "duration_s": duration, "step_s": step,
                     "steps": int(round(duration / step)), "components": components,
                     "sea": SEA, "python_window_s": python_window,
                     "scipy_window_s": scipy_window, "quick": quick},
        "runs": rows,
        "callgrind_instructions_per_step": instructions,
        "nonlinear": nl,
        "ratios": ratios,
        "goals": goals,
        "notes": [f"Python SDIRK2 timed over {python_window:g} s, scipy Radau over "
                  f"{scipy_window:g} s, both scaled linearly to {duration:g} s"
                  if python_window < duration or scipy_window < duration else
                  "every runner over the whole duration",
                  "ratios of CPU times (best of the C driver runs)",
                  "C driver runs bitwise identical (heave trace fingerprints): "
                  + ("yes" if len(set(rows[0]["trace_fnv"])) == 1 else "NO")],
    }


def print_report(rep: dict) -> None:
    sc = rep["scenario"]
    print(f"{sc['model']} linear model, {sc['states']} states; {sc['duration_s']:g} s of sea, "
          f"{sc['components']} components, step {sc['step_s']:g} s ({sc['steps']} steps)")
    print(f"{'run':34s} {'window s':>9s} {'CPU s':>10s} {'wall s':>10s} {'x C':>8s} "
          f"{'x real time':>12s} {'heave rms m':>12s}")
    for r in rep["runs"]:
        mark = "*" if r["scaled"] else " "
        print(f"{r['run']:34s} {r['window_s']:9g} {r['cpu_s']:9.3f}{mark} {r['wall_s']:9.3f}{mark}"
              f" {r['ratio_to_c']:8.1f} {r['realtime_factor']:12.0f} {r['heave_rms_m']:12.6f}")
    if any(r["scaled"] for r in rep["runs"]):
        print("* timed over the window from t = 0 and scaled linearly to the whole duration")
    if rep["callgrind_instructions_per_step"]:
        print(f"callgrind: {rep['callgrind_instructions_per_step']:,.0f} instructions per step "
              f"(C driver, {CALLGRIND_SEA_S:g} s of sea)")
    fnv = rep["runs"][0].get("trace_fnv", [])
    same = len(set(fnv)) == 1
    print(f"C driver heave-trace fingerprint: {', '.join(sorted(set(fnv)))} "
          + (f"({len(fnv)} runs, bitwise equal)" if same else f"({len(fnv)} runs DIFFER)"))
    if rep["nonlinear"]:
        nl = rep["nonlinear"]
        print(f"nonlinear wigley FMU, {nl['states']} states, regular wave {nl['wave']}: "
              f"{nl['sea_s']:g} s in {nl['cpu_s']:.2f} s CPU (build {nl['build_s']:.0f} s)")
    for k, goal in rep["goals"].items():
        v = rep["ratios"][k]
        print(f"goal {k} >= {goal:g}: {v:,.0f} -> {'met' if v >= goal else 'NOT met'}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="short smoke run")
    ap.add_argument("--model", choices=("wigley", "synthetic"), default=None)
    ap.add_argument("--duration", type=float, default=None, help="s (default 3 h)")
    ap.add_argument("--step", type=float, default=0.05, help="communication step, s")
    ap.add_argument("--components", type=int, default=100)
    ap.add_argument("--python-window", type=float, default=None, help="s (default 1800)")
    ap.add_argument("--scipy-window", type=float, default=None, help="s (default 600)")
    ap.add_argument("--no-nonlinear", action="store_true", help="skip the nonlinear FMU")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    rep = run(a.quick, model=a.model, duration=a.duration, step=a.step,
              components=a.components, python_window=a.python_window,
              scipy_window=a.scipy_window, nonlinear=False if a.no_nonlinear else None)
    if a.json:
        print(json.dumps(rep, indent=2, default=float))
    else:
        print_report(rep)
    return 0 if all(math.isfinite(r["cpu_s"]) for r in rep["runs"]) else 1


if __name__ == "__main__":
    raise SystemExit(main())
