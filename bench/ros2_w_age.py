"""How old ROS2's W may get on the nonlinear model (model.info["w_max_age"]).

ROS2 is a W-method: order 2 for any W, so W's age changes the error only through the
stiff parts and the O(h^3) terms; the nonlinear heave-pitch-roll model has 7 states and no
stiff part (fastest eigenvalues ~1 rad/s, h lambda ~ 0.05 at 0.05 s), while its Jacobian costs
~12 right-hand sides. This runs the Python simulator's ROS2 (the FMU's arithmetic,
seakeep_model.motion.timedomain.ros2_steps) at 0.05 s with w_max_age 20, 100, 400 (and
SDIRK2, the previous scheme) against Radau (rtol 1e-10) on the 11-station shallow Wigley of
the tests (tests/nonlinear_helpers.py; bow emerging in the larger waves) at 5 m/s:
  regular: head wave 1 m and 2.5 m, 0.75 rad/s (lambda = 110 m ~ L), 40 s;
  sea: JONSWAP Hs 4 m, Tp 10 s, from 150 deg, 50 components, seed 1, 20 s ramp, 200 s.
Prints the largest error of heave and pitch over the run relative to the largest |value| of
each (this hull's roll stays 0: its cog is in the waterline, the roll rows are singular).

Measured (2026-12-15, Radau 95 s / 256 s / 932 s on the loaded 2-core machine), max error /
max |value|, heave and pitch:
                       regular 1 m        regular 2.5 m      sea Hs 4 m
    sdirk2             5.28e-4  4.48e-4   5.48e-4  4.57e-4   2.13e-4  3.49e-4
    ros2 w_max_age 20  5.29e-4  4.34e-4   7.20e-4  4.97e-4   2.25e-4  3.30e-4
    ros2 w_max_age 100 5.10e-4  4.15e-4   6.81e-4  5.75e-4   2.13e-4  3.00e-4
    ros2 w_max_age 400 5.20e-4  4.43e-4   7.62e-4  6.20e-4   2.48e-4  3.57e-4
The age moves the error by at most ~25 % of the method's own O(h^2) error (and not
monotonically), all within 1e-3 of the motion.

    .venv/bin/python bench/ros2_w_age.py [--json]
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
AGES = (20, 100, 400)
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
            "sea Hs 4 m 150 deg": (dict(waves=sea, ramp_time=20.0), 200.0)}


def errors(ds, ref, names) -> dict[str, float]:
    return {n: float(np.max(np.abs(ds[n].values - ref[n].values))
                     / np.max(np.abs(ref[n].values))) for n in names}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    from seakeep_model.motion.timedomain import simulate

    base = model()
    out: dict = {}
    for name, (kw, t_end) in cases().items():
        names = ["motion.heave", "motion.pitch"]
        t0 = time.perf_counter()
        ref = simulate(base, t_end, DT, speed=5.0, method="radau", rtol=1e-10, **kw)
        row = {"radau_s": time.perf_counter() - t0,
               "amplitude": {n: float(np.max(np.abs(ref[n].values))) for n in names}}
        row["sdirk2"] = errors(simulate(base, t_end, DT, speed=5.0, method="sdirk2", **kw),
                               ref, names)
        for age in AGES:
            m = dataclasses.replace(base, info={**base.info, "w_max_age": age})
            row[f"ros2 w_max_age {age}"] = errors(
                simulate(m, t_end, DT, speed=5.0, method="ros2", **kw), ref, names)
        out[name] = row
        if not args.json:
            print(f"{name} (Radau {row['radau_s']:.0f} s; max |.|: "
                  + ", ".join(f"{n} {a:.4g}" for n, a in row["amplitude"].items()) + ")")
            for k, v in row.items():
                if isinstance(v, dict) and k != "amplitude":
                    print(f"  {k:22s} " + "  ".join(f"{n} {e:.2e}" for n, e in v.items()))
    if args.json:
        print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
