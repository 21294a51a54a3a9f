"""Benchmark of the seakeeping FMU: one irregular sea (JONSWAP Hs 4 m, Tp 10 s, mu 150 deg,
100 components, seed 1), 0.05 s steps, by

  1. a minimal C driver linked with the FMU's sources (fmu_src/driver/sk_driver.c, -O2),
  2. FMPy (simulate_fmu, Co-Simulation, output every step),
  3. the Python model: seakeep_model.motion.timedomain.simulate, "sdirk2" (the same scheme in
     numpy/CasADi) and "radau" (scipy.integrate.solve_ivp, Radau, rtol 1e-8, CasADi Jacobian),

and prints wall times, ratios to the C driver and the heave RMS of each (they must agree).

    .venv/bin/python bench/bench_fmu.py [--duration 10800] [--components 100] [--skip-radau]
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=10800.0, help="s (default 3 h)")
    ap.add_argument("--step", type=float, default=0.05, help="communication step, s")
    ap.add_argument("--components", type=int, default=100)
    ap.add_argument("--skip-radau", action="store_true", help="skip solve_ivp (slowest)")
    args = ap.parse_args()

    from fmpy import simulate_fmu

    from build_fmu import build_fmu
    from seakeep_model.motion.timedomain import simulate
    from seakeep_model.symbolic import build_model
    from seakeep_model.symbolic.synthetic import synthetic_database
    from seakeep_model.waves import synthesize_components

    model = build_model(synthetic_database())
    sea = dict(spectrum="jonswap", hs=4.0, tp=10.0, gamma=3.3, direction_deg=150.0,
               spreading=0.0, n=args.components, seed=1)
    start = {"sea.spectrum": 1, "sea.Hs": 4.0, "sea.Tp": 10.0, "sea.direction": 150.0,
             "sea.components": args.components, "sea.seed": 1,
             "solver.max_step": args.step}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        fmu = build_fmu(model, tmp / "bench.fmu", 2, osp_beside=False)
        src = tmp / "src"
        with zipfile.ZipFile(fmu) as z:
            z.extractall(src)
        s = src / "sources"
        exe = tmp / "driver"
        subprocess.run(["cc", "-std=c99", "-O2", "-DSK_HAVE_WAVES", "-I", str(s),
                        str(ROOT / "fmu_src" / "driver" / "sk_driver.c"),
                        *[str(s / f) for f in ("fmi2.c", "sk_instance.c", "sk_integrator.c",
                                               "sk_excitation.c", "sk_derivatives.c",
                                               "sk_waves.c", "model_data.c",
                                               "skm_casadi.c")], "-o", str(exe), "-lm"],
                       check=True)
        t0 = time.perf_counter()
        out = subprocess.run([str(exe), "bench", str(args.duration), str(args.step),
                              str(args.components)], check=True, capture_output=True,
                             text=True).stdout.split()
        rows.append(("C driver (FMI 2 CS)", time.perf_counter() - t0, float(out[-1])))

        t0 = time.perf_counter()
        res = simulate_fmu(str(fmu), stop_time=args.duration, output_interval=args.step,
                           start_values=start, output=["motion.heave"])
        rows.append(("FMPy simulate_fmu (CS)", time.perf_counter() - t0,
                     float(np.sqrt(np.mean(res["motion.heave"][1:] ** 2)))))

    comps = synthesize_components(**sea)
    for method in ("sdirk2",) + (() if args.skip_radau else ("radau",)):
        t0 = time.perf_counter()
        ds = simulate(model, args.duration, args.step, waves=comps, method=method)
        heave = ds["motion.heave"].values[1:]
        rows.append((f"Python simulate ({method})", time.perf_counter() - t0,
                     float(np.sqrt(np.mean(heave**2)))))

    base = rows[0][1]
    print(f"{args.duration:g} s of sea, {args.components} components, step {args.step:g} s, "
          f"{int(round(args.duration / args.step))} steps, {model.nx} states")
    print(f"{'run':30s} {'wall s':>10s} {'x C':>8s} {'heave rms m':>14s}")
    for name, wall, rms in rows:
        print(f"{name:30s} {wall:10.3f} {wall / base:8.1f} {rms:14.8f}")


if __name__ == "__main__":
    main()
