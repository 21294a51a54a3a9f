"""`seakeep linearize HULL --speed U [--heading DEG] [--json]`: the linear state-space model.

The SymbolicModel of the hull (strip theory -> database -> CasADi model) linearised at speed
U, calm water, fins and rudder at the given angles (seakeep_model.analysis.linearize).

JSON contract (--json):
    {"hull": str, "speed": m/s, "heading_deg": deg, "fin_angle": rad, "rudder_angle": rad,
     "states": [names], "inputs": [names], "outputs": [names],
     "units": {name: unit} for every state, input and output,
     "A": [[...]] (nx x nx), "B": (nx x nu), "C": (ny x nx), "D": (ny x nu),
     "nominal_actuators": {"fins": bool, "rudder": bool},
     "rigid_body_dofs": [names], "modes": [{"dof", "period", "natural_frequency",
       "damping_ratio", "eigenvalue": [re, im], "stable"}] (the heave/roll/pitch ship modes),
     "unstable_eigenvalues": [[re, im], ...],
     "radiation_fit": [{"pair": [i, j], "order": n, "error": normalised L2 fit error}],
     "convention": str}
x' = A x + B u, y = C x + D u, SI units; perturbations about the operating point. The heading
does not enter A..D (waves act through the excitation.* inputs); it is recorded for use with
the excitation table. Nominal actuators: a hull file without [fins]/[rudder] gets the
nominal ones of seakeep_model.analysis.hull_model (flagged).
"""

from __future__ import annotations

import argparse
import math
import sys

NAME = "linearize"
HELP = "linear state-space model (A, B, C, D, names, units) of a hull at a speed"


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", help="built-in hull name (e.g. wigley) or a hull file path")
    parser.add_argument("--speed", type=float, required=True, help="ship speed U, m/s")
    parser.add_argument("--heading", type=float, default=180.0,
                        help="wave heading mu, deg (metadata; 180 head seas; default 180)")
    parser.add_argument("--fin-angle", type=float, default=0.0, help="fin angle, rad")
    parser.add_argument("--rudder-angle", type=float, default=0.0, help="rudder angle, rad")
    parser.add_argument("--json", action="store_true", help="JSON output (stable contract)")


def _check(args) -> None:
    from seakeep_model.errors import SeakeepError

    if not math.isfinite(args.speed) or args.speed < 0:
        raise SeakeepError(f"--speed {args.speed}: must be a finite speed >= 0 m/s")
    if not math.isfinite(args.heading):
        raise SeakeepError(f"--heading {args.heading}: must be finite (deg)")


def linear_summary(hull: str, speed: float, heading: float = 180.0, fin_angle: float = 0.0,
                   rudder_angle: float = 0.0) -> dict:
    """The JSON-ready linear model (see the module docstring)."""
    import numpy as np

    from seakeep_model.analysis.eigen import modes, rigid_body_dofs, ship_mode
    from seakeep_model.analysis.hull_model import cached_hull_model
    from seakeep_model.analysis.linearize import OperatingPoint, linearize

    hm = cached_hull_model(hull)
    lin = linearize(hm.model, OperatingPoint(speed=speed, heading_deg=heading,
                                             fin_angle=fin_angle, rudder_angle=rudder_angle))
    found = modes(lin)
    ship = []
    for dof in ("heave", "roll", "pitch"):
        m = ship_mode(found, dof)
        if m is not None:
            ship.append({"dof": dof, "period": m.period, "natural_frequency": m.natural_frequency,
                         "damping_ratio": m.damping_ratio,
                         "eigenvalue": [m.eigenvalue.real, m.eigenvalue.imag],
                         "stable": m.stable})
    names = (*lin.states, *lin.inputs, *lin.outputs)
    unstable = [[m.eigenvalue.real, m.eigenvalue.imag] for m in found if not m.stable]
    return {
        "hull": getattr(hm.hull, "name", hull), "speed": float(speed),
        "heading_deg": float(heading), "fin_angle": float(fin_angle),
        "rudder_angle": float(rudder_angle),
        "states": list(lin.states), "inputs": list(lin.inputs), "outputs": list(lin.outputs),
        "units": {n: lin.units[n] for n in names},
        "A": np.asarray(lin.sys.A), "B": np.asarray(lin.sys.B), "C": np.asarray(lin.sys.C),
        "D": np.asarray(lin.sys.D),
        "nominal_actuators": {"fins": hm.nominal_fins, "rudder": hm.nominal_rudder},
        "rigid_body_dofs": list(rigid_body_dofs(lin)[0]), "modes": ship,
        "unstable_eigenvalues": unstable,
        "radiation_fit": [{"pair": [f["i"], f["j"]], "order": f["order"], "error": f["error"]}
                          for f in hm.model.radiation.info()["pairs"]],
        "convention": "x' = A x + B u, y = C x + D u about the operating point; SI; body axes "
                      "x fwd, y stbd, z down; heave +down, roll +stbd-down, pitch +bow-up",
    }


def _matrix(name: str, m, rows, cols) -> str:
    import numpy as np

    m = np.asarray(m)
    width = max((len(r) for r in rows), default=1)
    head = f"{name} ({m.shape[0]} x {m.shape[1]}); columns: " + ", ".join(
        f"[{k}] {c}" for k, c in enumerate(cols))
    lines = [head]
    for r, row in zip(rows, m, strict=True):
        lines.append(f"  {r:<{width}}  " + " ".join(f"{v:11.4g}" for v in row))
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from seakeep_model.cli.output import dumps_json
    from seakeep_model.hull import load_hull

    _check(args)
    load_hull(args.hull)  # a bad name or file fails here, before the long build
    print(f"building the model of {args.hull} (strip theory, radiation fit) ...",
          file=sys.stderr)
    s = linear_summary(args.hull, args.speed, args.heading, args.fin_angle, args.rudder_angle)
    for kind, flag in s["nominal_actuators"].items():
        if flag:
            print(f"note: the hull file has no [{kind}]; nominal {kind} are used "
                  "(seakeep_model.analysis.hull_model)", file=sys.stderr)
    if args.json:
        print(dumps_json(s))
        return 0
    u = s["units"]
    print(f"{s['hull']}: linear model at U = {s['speed']:g} m/s, fin {s['fin_angle']:g} rad, "
          f"rudder {s['rudder_angle']:g} rad; x' = A x + B u, y = C x + D u (SI)")
    for group in ("states", "inputs", "outputs"):
        print(f"{group} ({len(s[group])}): " + ", ".join(f"{n} [{u[n]}]" for n in s[group]))
    print(_matrix("A", s["A"], s["states"], s["states"]))
    print(_matrix("B", s["B"], s["states"], s["inputs"]))
    print(_matrix("C", s["C"], s["outputs"], s["states"]))
    print(_matrix("D", s["D"], s["outputs"], s["inputs"]))
    print("rigid-body (free) DOFs: " + (", ".join(s["rigid_body_dofs"]) or "none"))
    for m in s["modes"]:
        print(f"{m['dof']} mode: period {m['period']:.4g} s, damping ratio "
              f"{m['damping_ratio']:.3g}{'' if m['stable'] else ', UNSTABLE'}")
    if s["unstable_eigenvalues"]:
        print("unstable eigenvalues: " + ", ".join(f"{re:.3g}{im:+.3g}j"
                                                  for re, im in s["unstable_eigenvalues"]))
    return 0
