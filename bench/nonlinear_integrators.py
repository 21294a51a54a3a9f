"""Accuracy of the fixed-step integrators on the nonlinear model, and how old their W may get.

The nonlinear heave-pitch-roll model (7 states, no stiff part: |eigenvalues| of its Jacobian
<= 3.6 1/s even with the keel 15 m out of the water, h lambda <= 0.18 at 0.05 s) is costly to
evaluate and its Jacobian costs ~8 evaluations. This runs the Python simulator's schemes (the
FMU's arithmetic, seakeep_model.motion.timedomain) at 0.05 s on the 11-station shallow Wigley
of the tests (tests/nonlinear_helpers.py; bow emerging in the larger waves) at 5 m/s:
  regular: head wave 1 m and 2.5 m, 0.75 rad/s (lambda = 110 m ~ L), 40 s;
  sea: JONSWAP Hs 4 m, Tp 10 s, from 150 deg, 50 components, seed 1, 20 s ramp, 100 s;
SDIRK2 (2 stages, Newton), ROS2 (2 evaluations a step) and LAM3 (one a step) with W kept
20 ... 1600 steps, against a reference: ROS2 at h / 10 (default; its error is 1/100 of ROS2's
at h: it reproduces the Radau errors of ROS2 at h to 1 %) or Radau at rtol 1e-10 (--radau;
~10 minutes on this machine). Prints the largest error of heave and pitch over the run
relative to the largest |value| of each (this hull's roll stays 0: its cog is in the
waterline).

Measured (2026-12-15, after the strip's G-rate identity), max error / max |value|, heave and
pitch, reference ROS2 at h / 10:
                       regular 1 m        regular 2.5 m      sea Hs 4 m (100 s)
    sdirk2             5.23e-4  4.44e-4   5.43e-4  4.53e-4   1.79e-4  2.60e-4
    ros2 w_max_age 100 5.05e-4  4.11e-4   6.76e-4  5.73e-4   2.12e-4  2.64e-4
    lam3 w_max_age 20  8.60e-5  8.36e-5   1.13e-4  1.26e-4   7.46e-5  7.03e-5
    lam3 w_max_age 100 8.70e-5  7.91e-5   1.11e-4  1.15e-4   8.04e-5  7.13e-5
    lam3 w_max_age 400 8.67e-5  8.51e-5   1.11e-4  1.45e-4   7.51e-5  6.75e-5
    lam3 w_max_age 1600 and never again (these runs are <= 2000 steps)
                       8.67e-5  8.51e-5   1.08e-4  1.34e-4   7.77e-5  7.14e-5
(Radau, the previous session: ROS2 w_max_age 100 5.10e-4 4.15e-4 / 6.81e-4 5.75e-4.)
LAM3 (order 3) is 4-6 times more accurate than ROS2 with half the evaluations; its W's age
moves its error by < 30 %, so the nonlinear model keeps W 1600 steps (model.info["w_max_age"];
400 until 2026-12-15).
The bow-emergence case was tried first with BDF2 in the same one-evaluation form (7.7e-3)
and the trapezoidal rule with the same extrapolation (1.1e-3): hence Adams-Moulton 3.

    .venv/bin/python bench/nonlinear_integrators.py [--radau] [--json]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
RUNS = (("sdirk2", None), ("ros2", 100), ("lam3", 20), ("lam3", 100), ("lam3", 400),
        ("lam3", 1600), ("lam3", 10**9))
DT = 0.05


def model():
    sys.path.insert(0, str(ROOT / "tests"))
    from nonlinear_helpers import shallow_wigley

    from seakeep_model.hull import loads_hull
    from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear_model

    nl = build_nonlinear_model(loads_hull(shallow_wigley(11)),
                               NonlinearOptions(sections_method="lewis", n_coarse=10))
    return getattr(nl, "model", nl)


def cases():
    from seakeep_model.motion.timedomain import regular_wave
    from seakeep_model.waves import synthesize_components

    sea = synthesize_components(hs=4.0, tp=10.0, direction_deg=150.0, n=50, seed=1)
    return {"regular 1 m": (dict(waves=regular_wave(1.0, 0.75, 180.0)), 40.0),
            "regular 2.5 m": (dict(waves=regular_wave(2.5, 0.75, 180.0)), 40.0),
            "sea Hs 4 m 150 deg": (dict(waves=sea, ramp_time=20.0), 100.0)}


def errors(ds, ref, names) -> dict[str, float]:
    return {n: float(np.max(np.abs(ds[n].values - ref[n].values))
                     / np.max(np.abs(ref[n].values))) for n in names}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--radau", action="store_true", help="Radau reference (slow)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    from seakeep_model.motion.timedomain import simulate

    base = model()
    out: dict = {}
    names = ["motion.heave", "motion.pitch"]
    for name, (kw, t_end) in cases().items():
        t0 = time.perf_counter()
        if args.radau:
            ref = simulate(base, t_end, DT, speed=5.0, method="radau", rtol=1e-10, **kw)
        else:
            ref = simulate(base, t_end, DT / 10, speed=5.0, method="ros2",
                           **kw).isel(time=slice(None, None, 10))
        row = {"reference_s": time.perf_counter() - t0,
               "amplitude": {n: float(np.max(np.abs(ref[n].values))) for n in names}}
        for method, age in RUNS:
            m = base if age is None else dataclasses.replace(
                base, info={**base.info, "w_max_age": age})
            label = method if age is None else f"{method} w_max_age {age}"
            row[label] = errors(simulate(m, t_end, DT, speed=5.0, method=method, **kw), ref,
                                names)
        out[name] = row
        if not args.json:
            print(f"{name} (reference {row['reference_s']:.0f} s; max |.|: "
                  + ", ".join(f"{n} {a:.4g}" for n, a in row["amplitude"].items()) + ")")
            for k, v in row.items():
                if isinstance(v, dict) and k != "amplitude":
                    print(f"  {k:26s} " + "  ".join(f"{n} {e:.2e}" for n, e in v.items()))
    if args.json:
        print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
