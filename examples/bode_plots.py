"""Bode, magnification-factor and root-locus plots of the built-in Wigley hull's linear model.

    python examples/bode_plots.py [OUT_DIR] [--speed U]      (default out/, U = 6 m/s)

Builds the strip-theory database and the CasADi model of `wigley` (tens of seconds, mostly the
radiation fit), linearises it at U, prints the heave/roll/pitch modes beside the 1-DOF
estimates, the fin -> roll DC gain and the roll-rate gain for 20 % roll damping, and writes
the PNGs of seakeep_model.analysis.plots. The Wigley hull file has no fins or rudder: nominal
ones are used (seakeep_model.analysis.hull_model) and the plots say so.
"""

from __future__ import annotations

import argparse
import sys


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", default="out", help="output folder (default out/)")
    parser.add_argument("--speed", type=float, default=6.0, help="ship speed, m/s (default 6)")
    args = parser.parse_args(argv)

    from seakeep_model.analysis.eigen import comparison
    from seakeep_model.analysis.hull_model import hull_model
    from seakeep_model.analysis.linearize import OperatingPoint, linearize
    from seakeep_model.analysis.plots import write_plots
    from seakeep_model.analysis.transfer import gain_for_roll_damping, static_gain

    print("building the wigley model (strip theory, radiation fit) ...", file=sys.stderr)
    hm = hull_model("wigley")
    lin = linearize(hm.model, OperatingPoint(speed=args.speed))
    print(f"{hm.hull.name} at U = {args.speed:g} m/s"
          + (" (nominal fins and rudder)" if hm.nominal_fins else ""))
    print(f"{'dof':6} {'coupled T (s)':>14} {'zeta':>7} {'1-DOF T (s)':>12} {'zeta':>7} "
          f"{'book T (s)':>11}")
    for r in comparison(lin, hm.database, hm.hull):
        print(f"{r['dof']:6} {r['coupled_period']:14.3f} {r['coupled_damping_ratio']:7.3f} "
              f"{r['oscillator_period']:12.3f} {r['oscillator_damping_ratio']:7.3f} "
              f"{r['book_period']:11.3f}")
    dc = static_gain(lin, ["fin.angle"], ["motion.roll"])[0, 0]
    print(f"fin -> roll DC gain: {dc:.4g} rad/rad")
    k = gain_for_roll_damping(lin, 0.2)
    print(f"fin = -K p for a roll damping ratio of 0.2: K = {k:.4g} s")
    for p in write_plots(hm.model, args.speed, args.out, g=hm.hull.g,
                         note="nominal fins/rudder" if hm.nominal_fins else ""):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
