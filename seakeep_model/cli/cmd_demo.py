"""`seakeep demo`: the main job, end to end, on a built-in hull.

1. Build the seakeeping FMU of the hull (strip theory -> radiation fit -> CasADi C -> .fmu).
2. Simulate an irregular short-crested sea with FMPy (Co-Simulation), using the FMU's own
   internal sea (`sea.*` parameters: JONSWAP, cos-2s spreading, seeded components).
3. Print the significant amplitudes of the time series (2 x standard deviation) beside the
   frequency-domain prediction (strip-theory RAOs x the same directional spectrum,
   2 sqrt(m0)), and write plots: time series, spectra, RAOs.

The FMU's weak horizontal spring (`model.spring.period_s`, 300 s by default in FMUs built
from a hull) is left on: strip theory has no sway/yaw restoring and a destabilising Munk yaw
moment at speed, so a free linear model diverges in yaw in a long run. Surge, sway and yaw
statistics are therefore indicative (the spring and the slow start-up drift enter them);
heave, roll and pitch are the comparison.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

NAME = "demo"
HELP = "build the FMU of a built-in hull, simulate an irregular sea with FMPy, compare"

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
COMPARED = ("heave", "roll", "pitch")
UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "deg", "pitch": "deg", "yaw": "deg"}


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--hull", default="wigley", help="hull name or file (default wigley)")
    parser.add_argument("--out", default="out/demo", help="folder for the FMU, data and plots")
    parser.add_argument("--hs", type=float, default=3.0, help="significant wave height, m")
    parser.add_argument("--tp", type=float, default=9.0, help="peak period, s")
    parser.add_argument("--gamma", type=float, default=3.3, help="JONSWAP gamma")
    parser.add_argument("--heading", type=float, default=135.0,
                        help="mean wave heading mu, deg (180 head seas, 90 beam)")
    parser.add_argument("--spreading", type=float, default=4.0,
                        help="cos-2s spreading exponent s (0 = long-crested)")
    parser.add_argument("--speed", type=float, default=3.0, help="ship speed, m/s")
    parser.add_argument("--duration", type=float, default=1200.0, help="simulated time, s")
    parser.add_argument("--components", type=int, default=200, help="wave components")
    parser.add_argument("--seed", type=int, default=1, help="seed of the wave components")
    parser.add_argument("--step", type=float, default=0.1, help="communication step, s")
    parser.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="FMI version")


def _check(args: argparse.Namespace) -> None:
    from seakeep_model.errors import SeakeepError

    positive = {"--hs": args.hs, "--tp": args.tp, "--duration": args.duration,
                "--step": args.step}
    for name, value in positive.items():
        if not (math.isfinite(value) and value > 0):
            raise SeakeepError(f"{name} {value}: must be a finite number > 0")
    if not (math.isfinite(args.speed) and args.speed >= 0):
        raise SeakeepError(f"--speed {args.speed}: must be >= 0 m/s")
    if not (args.gamma >= 1):
        raise SeakeepError(f"--gamma {args.gamma}: must be >= 1")
    if not (args.spreading >= 0):
        raise SeakeepError(f"--spreading {args.spreading}: must be >= 0")
    if args.components < 1:
        raise SeakeepError(f"--components {args.components}: must be >= 1")
    if args.duration < 300:
        raise SeakeepError(f"--duration {args.duration}: use at least 300 s for statistics")


def run(args: argparse.Namespace) -> int:
    _check(args)
    import numpy as np
    from fmpy import simulate_fmu

    from build_fmu.hull import build_from_hull
    from seakeep_model.hull import load_hull
    from seakeep_model.strip.build import rao_table
    from seakeep_model.strip.statistics import response_statistics

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()

    def say(msg: str) -> None:
        print(f"[{time.perf_counter() - t0:6.1f} s] {msg}", file=sys.stderr, flush=True)

    hull = load_hull(args.hull)
    fmu = build_from_hull(hull, out / f"{Path(hull.name).name}.fmu", args.fmi, progress=say)
    say(f"simulating {args.duration:g} s of a short-crested JONSWAP sea with FMPy")
    outputs = [f"motion.{d}" for d in DOFS] + ["wave.elevation"]
    start = {"sea.spectrum": 1, "sea.Hs": args.hs, "sea.Tp": args.tp, "sea.gamma": args.gamma,
             "sea.direction": args.heading, "sea.spreading": args.spreading,
             "sea.components": args.components, "sea.seed": args.seed,
             "ship.speed": args.speed}
    res = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=args.duration,
                       output_interval=args.step, start_values=start, output=outputs)
    t = res["time"]
    settle = min(100.0, 0.2 * args.duration)          # let the start-up transient die out
    keep = t >= settle
    say("frequency-domain prediction (strip-theory RAOs x directional spectrum)")
    omega = np.linspace(0.5, 4.0, 120) * (2 * np.pi / args.tp)
    headings = np.arange(0.0, 361.0, 15.0)
    table = rao_table(hull, omega=omega, heading_deg=headings, speed=[args.speed])
    stats = response_statistics(table["rao"], table["omega_e"], args.hs, args.tp, "jonswap",
                                args.gamma, args.heading, args.spreading)
    from seakeep_model.strip.statistics import realisation_significant_amplitudes
    from seakeep_model.waves import synthesize_components

    comps = synthesize_components(spectrum="jonswap", hs=args.hs, tp=args.tp, gamma=args.gamma,
                                  direction_deg=args.heading, spreading=args.spreading,
                                  n=args.components, seed=args.seed, g=hull.g)
    real = realisation_significant_amplitudes(hull, comps, args.speed)
    rows = []
    for dof in DOFS + ("elevation",):
        series = res["wave.elevation"] if dof == "elevation" else res[f"motion.{dof}"]
        x = np.asarray(series)[keep]
        scale = 180 / np.pi if UNITS.get(dof) == "deg" else 1.0
        td = 2.0 * np.std(x) * scale
        if dof == "elevation":
            fd = args.hs / 2.0
            rd = 2.0 * float(np.sqrt(np.sum(comps.amplitude**2) / 2.0))
        else:
            fd = float(stats["significant_amplitude"].sel(dof=dof).values.squeeze()) * scale
            rd = real[dof] * scale
        rows.append((dof, td, fd, rd))
    _print_table(rows, args)
    _plots(out, res, keep, table, stats, args)
    np.savez(out / "timeseries.npz", **{n: res[n] for n in res.dtype.names})
    say(f"done: FMU {fmu}, plots and time series in {out}/")
    return 0


def _print_table(rows, args) -> None:
    print(f"\nSignificant amplitudes (2 sqrt m0): {args.hull}, JONSWAP Hs {args.hs:g} m, "
          f"Tp {args.tp:g} s, gamma {args.gamma:g}, heading {args.heading:g} deg, "
          f"spreading s = {args.spreading:g}, speed {args.speed:g} m/s, "
          f"{args.components} components")
    print("  FMU: the time series (after the start-up); spectrum: strip-theory RAOs x the "
          "continuous directional spectrum;\n  components: strip-theory RAOs at exactly the "
          "FMU's wave components (what a linear model must give for this realisation)")
    print(f"{'quantity':<16}{'FMU':>10}{'spectrum':>10}{'ratio':>8}{'components':>12}"
          f"{'ratio':>8}")
    for dof, td, fd, rd in rows:
        unit = "m" if dof == "elevation" else UNITS[dof]
        r1 = td / fd if fd > 0 else float("nan")
        r2 = td / rd if rd > 0 else float("nan")
        mark = "" if dof in COMPARED or dof == "elevation" else "  (spring, drift: indicative)"
        print(f"{dof + ' [' + unit + ']':<16}{td:>10.4g}{fd:>10.4g}{r1:>8.3f}{rd:>12.4g}"
              f"{r2:>8.3f}{mark}")


def _plots(out: Path, res, keep, table, stats, args) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from scipy.signal import welch

    from seakeep_model.waves import jonswap

    t = res["time"]
    fig, axes = plt.subplots(4, 1, figsize=(10, 9), sharex=True)
    for ax, name, scale, unit in zip(
        axes, ("wave.elevation", "motion.heave", "motion.roll", "motion.pitch"),
        (1.0, 1.0, 180 / np.pi, 180 / np.pi), ("m", "m", "deg", "deg"), strict=True):
        ax.plot(t, res[name] * scale, lw=0.6)
        ax.set_ylabel(f"{name}\n[{unit}]")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"{args.hull}: FMU in a short-crested sea (Hs {args.hs:g} m, Tp {args.tp:g} s)")
    fig.tight_layout()
    fig.savefig(out / "timeseries.png", dpi=110)
    plt.close(fig)

    dt = float(t[1] - t[0])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    w = np.linspace(0.05, 3.0, 400)
    axes[0].plot(w, jonswap(w, args.hs, args.tp, args.gamma), label="JONSWAP S(w)")
    axes[0].set_xlabel("wave frequency w [rad/s]")
    axes[0].set_ylabel("S [m^2 s/rad]")
    axes[0].legend()
    axes[0].grid(alpha=0.3)
    for name, scale in (("motion.heave", 1.0), ("motion.roll", 180 / np.pi),
                        ("motion.pitch", 180 / np.pi)):
        f, p = welch(np.asarray(res[name])[keep] * scale, fs=1.0 / dt, nperseg=2048)
        axes[1].plot(2 * np.pi * f, p / (2 * np.pi), label=name)
    axes[1].set_xlim(0, 3)
    axes[1].set_xlabel("encounter frequency we [rad/s]")
    axes[1].set_ylabel("response spectrum [unit^2 s/rad] (m, deg)")
    axes[1].set_title("time-series spectra (Welch)")
    axes[1].legend()
    axes[1].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "spectra.png", dpi=110)
    plt.close(fig)

    rao = table["rao"].sel(speed=args.speed, heading=args.heading, method="nearest")
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, dof, unit in zip(axes, ("heave", "roll", "pitch"), ("m/m", "rad/m", "rad/m"),
                             strict=True):
        ax.plot(table["omega"], np.abs(rao.sel(dof=dof)))
        ax.set_title(f"{dof} RAO, mu {float(rao['heading']):g} deg, U {args.speed:g} m/s")
        ax.set_xlabel("wave frequency w [rad/s]")
        ax.set_ylabel(f"|{dof}| [{unit}]")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "rao.png", dpi=110)
    plt.close(fig)
