"""Nonlinear heave and pitch amplitude against wave amplitude, with the linear line.

    python examples/nonlinear_heave_pitch.py [OUT_DIR] [HULL]   (default: out/, a Wigley hull
                                                                  of draft 4 m, 12 m deep)

Head seas, wavelength = ship length, 5 m/s. For each wave amplitude the nonlinear model
(seakeep_model.motion.nonlinear: instantaneous wetted sections, bow emergence) is simulated
for 50 s (10 s amplitude ramp) and the steady first-harmonic heave and pitch amplitudes of the
last three encounter periods are plotted beside the linear strip-theory prediction (the
heave-pitch block of the hull's HydroDatabase, a straight line through 0). Runs in which the
forefoot emerges are marked. Writes nonlinear_heave_pitch.png and prints a table.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep_model.hull import load_hull, loads_hull  # noqa: E402
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear  # noqa: E402
from seakeep_model.motion.nonlinear.analysis import (  # noqa: E402
    equilibrium,
    linear_heave_pitch,
    steady_amplitudes,
)
from seakeep_model.motion.nonlinear.events import count_events  # noqa: E402
from seakeep_model.motion.timedomain import simulate  # noqa: E402
from seakeep_model.strip import hydro_database  # noqa: E402

SHALLOW_WIGLEY = """
[ship]
name = "wigley-100-draft-4"
[geometry]
kind = "wigley"
length = 100.0
beam = 10.0
draft = 4.0
depth = 12.0
[mass]
cog = [0.0, 0.0, 0.0]
gyradius = [3.5, 25.0, 25.0]
"""
AMPLITUDES = (0.25, 0.5, 1.0, 1.5, 2.0, 2.5)
SPEED = 5.0


def main(argv: list[str]) -> int:
    out = Path(argv[1]) if len(argv) > 1 else Path("out")
    out.mkdir(parents=True, exist_ok=True)
    hull = load_hull(argv[2]) if len(argv) > 2 else loads_hull(SHALLOW_WIGLEY)
    nl = build_nonlinear(hull, NonlinearOptions(sections_method="lewis"))
    model = nl.model
    k = 2 * math.pi / hull.length
    w = math.sqrt(hull.g * k)
    we = w + k * SPEED
    lin = linear_heave_pitch(hydro_database(hull), w, 180.0, SPEED)
    x0 = equilibrium(model)
    rows = []
    for a in AMPLITUDES:
        ds = simulate(model, 50.0, 0.1, speed=SPEED, x0=x0,
                      inputs={"wave.amplitude": lambda t, a=a: a * min(t / 10.0, 1.0),
                              "wave.omega": w, "wave.heading": 180.0})
        amp = steady_amplitudes(ds, we)
        ev = count_events(ds, model, t_start=20.0)
        rows.append((a, amp["motion.heave"][1], amp["motion.pitch"][1], ev))
    a_arr = np.array([r[0] for r in rows])
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, col, lin_amp, label, unit in ((axes[0], 1, abs(lin[0]), "heave", "m"),
                                          (axes[1], 2, abs(lin[1]) * 180 / math.pi, "pitch",
                                           "deg")):
        scale = 1.0 if col == 1 else 180 / math.pi
        vals = np.array([r[col] for r in rows]) * scale
        ax.plot([0, a_arr.max()], [0, lin_amp * a_arr.max()], "k--", label="linear strip theory")
        ax.plot(a_arr, vals, "o-", label="nonlinear (Chu)")
        emerged = np.array([r[3].bow_emergences > 0 for r in rows])
        if emerged.any():
            ax.plot(a_arr[emerged], vals[emerged], "rs", mfc="none", ms=10,
                    label="bow emergence")
        ax.set_xlabel("wave amplitude (m)")
        ax.set_ylabel(f"{label} amplitude ({unit})")
        ax.grid(True, alpha=0.3)
        ax.legend()
    fig.suptitle(f"{hull.name}: head seas, lambda = L, U = {SPEED:g} m/s")
    fig.tight_layout()
    path = out / "nonlinear_heave_pitch.png"
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")
    print(" a (m)  heave/a  pitch/(ka)  emergences  slams  green water")
    print(f"linear  {abs(lin[0]):7.3f}  {abs(lin[1]) / k:9.3f}")
    for a, hv, pt, ev in rows:
        print(f"{a:5.2f}  {hv / a:7.3f}  {pt / (k * a):9.3f}  {ev.bow_emergences:10d}  "
              f"{ev.slams:5d}  {ev.green_water:11d}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
