"""`seakeep rao HULL --speed U --heading DEG`: strip-theory RAOs at one speed and heading.

JSON contract (--json):
    {"hull": str, "method": str, "transom": bool, "speed": m/s, "heading_deg": deg,
     "omega": [rad/s], "omega_e": [rad/s], "k": [rad/m],
     "dofs": {"surge"|"sway"|"heave"|"roll"|"pitch"|"yaw":
              {"amplitude": [...], "phase_deg": [...]}},
     "points": {name: {"position": [x, y, z], "vertical_amplitude": [m/m],
                       "vertical_phase_deg": [...], "vertical_acceleration": [m/s2 per m],
                       "relative_motion_amplitude": [m/m], "relative_motion_phase_deg": [...],
                       "relative_velocity_amplitude": [m/s per m]}},   (the hull's [points])
     "units": {"omega": "rad/s", ..., "surge": "m/m", "roll": "rad/m", ...},
     "convention": str}
Point motions are body-axis z (down); the relative motion is zeta_local + z_point, positive
when the point goes under water (the ship's own waves are not included).
Amplitudes per unit wave amplitude (m/m, rad/m); phases are leads over the wave elevation
at the origin in degrees, (-180, 180]; heave positive down, roll starboard-down, pitch
bow-up, yaw bow-to-starboard; heading mu = 180 head seas, 90 waves towards starboard.
--csv writes one row per frequency: omega, omega_e, then <dof>_amp, <dof>_phase_deg.
"""

from __future__ import annotations

import argparse
import math
import sys

NAME = "rao"
HELP = "strip-theory RAOs (amplitude, phase) of a hull at one speed and heading"

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", help="built-in hull name (e.g. wigley) or a hull file path")
    parser.add_argument("--speed", type=float, default=0.0, help="ship speed, m/s (default 0)")
    parser.add_argument("--heading", type=float, default=180.0,
                        help="wave heading mu, deg (180 head seas, 90 beam from port; "
                             "default 180)")
    parser.add_argument("--omega", default=None, metavar="MIN:MAX:N",
                        help="wave frequencies, rad/s (default: the hull's table)")
    parser.add_argument("--method", choices=("stf", "osm"), default="stf",
                        help="strip method: stf (STF heave-pitch + Tasai N.S.M.) or osm")
    parser.add_argument("--transom", action="store_true",
                        help="add the Salvesen-Tuck-Faltinsen transom-stern end terms at the "
                             "aft section (method stf only)")
    parser.add_argument("--wave-amplitude", type=float, default=None, metavar="M",
                        help="wave amplitude for the equivalent-linear quadratic roll damping")
    out = parser.add_mutually_exclusive_group()
    out.add_argument("--json", action="store_true", help="JSON output (stable contract)")
    out.add_argument("--csv", action="store_true", help="CSV output")
    parser.add_argument("--plot", metavar="DIR", default=None,
                        help="write amplitude/phase (Bode-style) PNGs into DIR")


def parse_omega(text: str):
    """'MIN:MAX:N' -> N equally spaced frequencies (rad/s)."""
    import numpy as np

    from seakeep_model.errors import SeakeepError

    parts = text.split(":")
    try:
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
        if len(parts) != 3:
            raise ValueError
    except (ValueError, IndexError):
        raise SeakeepError(f"--omega '{text}': expected MIN:MAX:N, e.g. 0.2:2.0:46") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo <= 0 or hi <= lo or n < 2:
        raise SeakeepError(f"--omega '{text}': need 0 < MIN < MAX and N >= 2")
    return np.linspace(lo, hi, n)


def rao_summary(hull_name: str, speed: float, heading: float, omega=None,
                method: str = "stf", wave_amplitude: float | None = None,
                transom: bool = False) -> dict:
    """The JSON-ready RAO summary (see module docstring)."""
    from seakeep_model.errors import SeakeepError
    from seakeep_model.hull import load_hull
    from seakeep_model.strip.build import rao_table
    from seakeep_model.strip.rao import DOF_UNITS, amplitude_phase, point_motion

    if not math.isfinite(speed) or speed < 0:
        raise SeakeepError(f"--speed {speed}: must be a finite speed >= 0 m/s")
    if not math.isfinite(heading):
        raise SeakeepError(f"--heading {heading}: must be finite (deg)")
    hull = load_hull(hull_name)
    ds = rao_table(hull, omega=omega, heading_deg=[heading], speed=[speed], method=method,
                   wave_amplitude=wave_amplitude, transom=transom)
    amp, ph = amplitude_phase(ds["rao"].isel(speed=0, heading=0))
    units = {"omega": "rad/s", "omega_e": "rad/s", "k": "rad/m", "speed": "m/s",
             "heading_deg": "deg", "phase_deg": "deg", "position": "m",
             "vertical_amplitude": "m/m", "vertical_acceleration": "m/s2/m",
             "relative_motion_amplitude": "m/m", "relative_velocity_amplitude": "m/s/m",
             **DOF_UNITS}
    points = {}
    for name, pos in (getattr(hull, "points", None) or {}).items():
        pm = point_motion(ds, pos).isel(speed=0, heading=0)
        za, zp = amplitude_phase(pm["displacement"].sel(axis="z"))
        ra, rp = amplitude_phase(pm["relative_motion"])
        points[name] = {
            "position": [float(v) for v in pos],
            "vertical_amplitude": za.values, "vertical_phase_deg": zp.values,
            "vertical_acceleration": abs(pm["acceleration"].sel(axis="z")).values,
            "relative_motion_amplitude": ra.values, "relative_motion_phase_deg": rp.values,
            "relative_velocity_amplitude": abs(pm["relative_velocity"]).values,
        }
    return {
        "hull": hull.name, "method": method, "transom": bool(transom), "speed": float(speed),
        "heading_deg": float(heading),
        "omega": ds["omega"].values, "omega_e": ds["omega_e"].isel(speed=0, heading=0).values,
        "k": ds["k"].values,
        "dofs": {d: {"amplitude": amp.sel(dof=d).values, "phase_deg": ph.sel(dof=d).values}
                 for d in DOFS},
        "points": points,
        "units": units,
        "convention": ds.attrs["convention"],
    }


def plot_summary(summary: dict, directory: str) -> list[str]:
    """Bode-style amplitude/phase PNGs, one per dof; returns the paths."""
    import os

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(directory, exist_ok=True)
    paths = []
    w = summary["omega"]
    for d in DOFS:
        fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(6, 5))
        ax1.plot(w, summary["dofs"][d]["amplitude"])
        ax1.set_ylabel(f"|{d}| ({summary['units'][d]})")
        ax1.grid(True, alpha=0.3)
        ax2.plot(w, summary["dofs"][d]["phase_deg"], ".-", ms=3)
        ax2.set_ylabel("phase (deg)")
        ax2.set_ylim(-180, 180)
        ax2.set_yticks(range(-180, 181, 90))
        ax2.set_xlabel("wave frequency (rad/s)")
        ax2.grid(True, alpha=0.3)
        fig.suptitle(f"{summary['hull']}: {d} RAO, U = {summary['speed']:g} m/s, "
                     f"mu = {summary['heading_deg']:g} deg")
        path = os.path.join(directory, f"rao_{d}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


def run(args: argparse.Namespace) -> int:
    from seakeep_model.cli.output import dumps_json

    omega = parse_omega(args.omega) if args.omega else None
    summary = rao_summary(args.hull, args.speed, args.heading, omega, args.method,
                          args.wave_amplitude, transom=args.transom)
    if args.plot:
        for p in plot_summary(summary, args.plot):
            print(f"wrote {p}", file=sys.stderr)
    if args.json:
        print(dumps_json(summary))
        return 0
    cols = ["omega", "omega_e"] + [f"{d}_{q}" for d in DOFS for q in ("amp", "phase_deg")]
    rows = []
    for i in range(len(summary["omega"])):
        row = [summary["omega"][i], summary["omega_e"][i]]
        for d in DOFS:
            row += [summary["dofs"][d]["amplitude"][i], summary["dofs"][d]["phase_deg"][i]]
        rows.append(row)
    if args.csv:
        print(",".join(cols))
        for row in rows:
            print(",".join(f"{v:.6g}" for v in row))
        return 0
    print(f"{summary['hull']}: U = {summary['speed']:g} m/s, mu = {summary['heading_deg']:g} "
          f"deg, method {summary['method']}{' + transom' if summary['transom'] else ''}; "
          "amplitudes m/m (surge, sway, heave), rad/m (roll, pitch, yaw); "
          "phase deg (lead over the wave at the origin)")
    short = ["omega", "omega_e"] + [f"{d[:5]}" for d in DOFS for _ in (0, 1)]
    print("  ".join(f"{c:>9}" for c in short))
    print("  ".join(f"{'':>9}" for _ in range(2)) + "  " +
          "  ".join(f"{q:>9}" for _ in DOFS for q in ("amp", "phase")))
    for row in rows:
        print("  ".join(f"{v:9.4g}" for v in row))
    return 0
