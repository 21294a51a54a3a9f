"""`seakeep build HULL -o ship.fmu [--fmi 2|3]`: build the seakeeping FMU of a hull.

Strip theory -> HydroDatabase -> radiation fit and CasADi model -> generated C -> compiled
binary -> .fmu (Co-Simulation and Model Exchange). Progress lines go to stderr; the path of
the FMU is printed on stdout.
"""

from __future__ import annotations

import argparse
import sys
import time

NAME = "build"
HELP = "build the seakeeping FMU (FMI 2.0 or 3.0, Co-Simulation + Model Exchange) of a hull"


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", help="built-in hull name (e.g. wigley) or a hull file path")
    parser.add_argument("-o", "--output", default=None, metavar="FILE.fmu",
                        help="output file (default: <hull name>.fmu)")
    parser.add_argument("--fmi", type=int, choices=(2, 3), default=2,
                        help="FMI version (default 2, what the Open Simulation Platform reads)")
    parser.add_argument("--max-step", type=float, default=0.05, metavar="S",
                        help="default of the parameter solver.max_step, s (default 0.05)")
    parser.add_argument("--model", choices=("linear", "nonlinear", "combined"),
                        default="linear",
                        help="linear: 6-DOF Cummins model, regular and irregular seas "
                             "(default); nonlinear: large-amplitude heave-pitch-roll with bow "
                             "emergence, regular and irregular seas; combined: both, "
                             "switched by the parameter model.nonlinear")
    parser.add_argument("--sea-basis", type=int, default=None, metavar="M",
                        help="nonlinear/combined: basis wave numbers of the irregular sea at "
                             "the stations (default 5: <= 0.4 %% error of the depth "
                             "attenuation for kD <= 3; 0 = regular-wave inputs only, a "
                             "smaller, faster model; at most 16)")
    parser.add_argument("--spring-period", type=float, default=None, metavar="S",
                        help="default of model.spring.period_s, the weak surge/sway/yaw "
                             "spring that keeps a co-simulated ship from drifting (default "
                             "300 s, damping ratio 0.1; 0 = off: the free ship, unstable in "
                             "yaw at speed)")
    parser.add_argument("--hydro", default=None, metavar="FILE",
                        help="take the hydrodynamics from a panel code instead of strip "
                             "theory: a Capytaine dataset (.nc) or WAMIT output (.1/.3/.hst "
                             "with a mass .toml); zero speed; linear model only")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress lines")


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from build_fmu.hull import FMU_SPRING_PERIOD_S, build_from_hull
    from seakeep_model.errors import SeakeepError

    if not (args.max_step > 0):
        raise SeakeepError(f"--max-step {args.max_step}: must be > 0")
    out = args.output or f"{Path(str(args.hull)).stem}.fmu"
    if not out.endswith(".fmu"):
        raise SeakeepError(f"-o {out}: the file name must end in .fmu")
    spring = FMU_SPRING_PERIOD_S if args.spring_period is None else args.spring_period
    if not (spring >= 0 and spring < float("inf")):
        raise SeakeepError(f"--spring-period {args.spring_period}: must be >= 0 s")
    t0 = time.perf_counter()

    def progress(msg: str) -> None:
        if not args.quiet:
            print(f"[{time.perf_counter() - t0:6.1f} s] {msg}", file=sys.stderr, flush=True)

    if args.hydro is not None:
        from build_fmu.hull import build_from_hydro

        if args.model != "linear":
            raise SeakeepError(f"--hydro with --model {args.model}: panel-code databases "
                               "feed the linear model only")
        if args.sea_basis is not None:
            raise SeakeepError("--sea-basis with --hydro: the linear model has no station "
                               "sea")
        if not Path(args.hydro).exists():
            raise SeakeepError(f"--hydro {args.hydro}: no such file")
        path = build_from_hydro(args.hull, args.hydro, out, args.fmi, progress=progress,
                                spring_period_s=spring, max_step=args.max_step)
    else:
        if args.sea_basis is not None and args.model == "linear":
            raise SeakeepError(f"--sea-basis {args.sea_basis}: only with --model nonlinear "
                               "or combined (the linear model takes the sea directly)")
        path = build_from_hull(args.hull, out, args.fmi, progress=progress, kind=args.model,
                               spring_period_s=spring, max_step=args.max_step,
                               sea_basis=args.sea_basis)
    progress(f"done: {path} (FMI {args.fmi}.0)")
    print(path)
    return 0
