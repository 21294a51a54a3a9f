"""`seakeep bode HULL --speed U --out DIR`: Bode, magnification and root-locus plots (PNG).

Writes into DIR (see seakeep_model.analysis.plots): bode_wave_heave/pitch/roll.png (wave ->
motion RAOs of the linear model at the --headings), magnification_wave.png, and at U > 0
bode_fin_roll.png, bode_rudder_yaw.png, bode_rudder_roll.png, magnification_fin_roll.png,
rootlocus_fin_roll_rate.png. A hull file without [fins]/[rudder] gets nominal actuators
(flagged in the plot titles and on stderr). Prints the written paths.
"""

from __future__ import annotations

import argparse
import math
import sys

NAME = "bode"
HELP = "Bode / magnification / root-locus plots of a hull's linear model (PNG files)"


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", help="built-in hull name (e.g. wigley) or a hull file path")
    parser.add_argument("--speed", type=float, required=True, help="ship speed U, m/s")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.add_argument("--headings", default="180,135,90", metavar="DEG,DEG,...",
                        help="wave headings mu for the wave plots, deg (default 180,135,90)")
    parser.add_argument("--derivative-time", type=float, default=0.0, metavar="S",
                        help="T_d of the fin law fin = -K (p + T_d p') for the root locus")


def parse_headings(text: str) -> list[float]:
    from seakeep_model.errors import SeakeepError

    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise SeakeepError(f"--headings '{text}': expected numbers separated by commas") from None
    if not values or not all(math.isfinite(v) for v in values):
        raise SeakeepError(f"--headings '{text}': need at least one finite heading (deg)")
    return values


def run(args: argparse.Namespace) -> int:
    from seakeep_model.analysis.hull_model import cached_hull_model
    from seakeep_model.analysis.plots import write_plots
    from seakeep_model.errors import SeakeepError
    from seakeep_model.hull import load_hull

    if not math.isfinite(args.speed) or args.speed < 0:
        raise SeakeepError(f"--speed {args.speed}: must be a finite speed >= 0 m/s")
    headings = parse_headings(args.headings)
    load_hull(args.hull)  # a bad name or file fails here, before the long build
    print(f"building the model of {args.hull} (strip theory, radiation fit) ...",
          file=sys.stderr)
    hm = cached_hull_model(args.hull)
    notes = [f"nominal {k}" for k, flag in (("fins", hm.nominal_fins),
                                            ("rudder", hm.nominal_rudder)) if flag]
    for n in notes:
        print(f"note: the hull file has no [{n.split()[1]}]; {n} are used", file=sys.stderr)
    if args.speed == 0:
        print("note: U = 0: the fins and rudder give no lift, only the wave plots are written",
              file=sys.stderr)
    paths = write_plots(hm.model, args.speed, args.out, headings, g=hm.hull.g,
                        depth=getattr(hm.hull, "depth", math.inf), note=", ".join(notes),
                        derivative_time=args.derivative_time)
    for p in paths:
        print(p)
    return 0
