"""`seakeep sea --spectrum NAME --hs HS --tp TP [--gamma G] [--speed U --heading MU] [--json]`.

Moments and statistics of a sea spectrum (seakeep_model.waves). JSON contract (SI; `units`
maps every numeric key to its unit):
    spectrum, hs_input, tp_input, gamma (null unless JONSWAP), m0, m1, m2, m4, hs, tz, t1, tp,
    omega_peak, epsilon, omega_cutoff (m4 and epsilon are integrated up to it, 4 wp: the
    w^-5 tail makes m4 diverge), amplitude_mean, amplitude_significant, amplitude_1_10,
    height_mean, height_significant, height_1_10 (Rayleigh, narrow band), duration,
    n_waves (duration / Tz), height_max_expected (expected largest of n_waves), and, when
    --speed is given, encounter {speed, heading_deg, m0, m2, m4, tz}: moments over |w_e|;
    m0 is the sea's m0 (the transformation keeps it); m2 and m4 are integrated over wave
    frequencies up to omega_cutoff (with speed they grow without bound with the cutoff, as
    |w_e|^n S(w) ~ w^(2n-5)), units.
PM without --tp is the fully developed sea (Tp from Hs); ITTC and ISSC accept --t1 instead
of --tp.
"""

from __future__ import annotations

import argparse
import math

from seakeep_model.errors import SeakeepError

NAME = "sea"
HELP = "moments and statistics of a wave spectrum (JONSWAP, PM, ITTC, ISSC)"

_UNITS = {
    "hs_input": "m", "tp_input": "s", "gamma": "1", "m0": "m2", "m1": "m2.rad/s",
    "m2": "m2.rad2/s2", "m4": "m2.rad4/s4", "hs": "m", "tz": "s", "t1": "s", "tp": "s",
    "omega_peak": "rad/s", "epsilon": "1", "omega_cutoff": "rad/s", "amplitude_mean": "m",
    "amplitude_significant": "m", "amplitude_1_10": "m", "height_mean": "m",
    "height_significant": "m", "height_1_10": "m", "duration": "s", "n_waves": "1",
    "height_max_expected": "m", "encounter.speed": "m/s", "encounter.heading_deg": "deg",
    "encounter.m0": "m2", "encounter.m2": "m2.rad2/s2", "encounter.m4": "m2.rad4/s4",
    "encounter.tz": "s",
}


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--spectrum", required=True, metavar="NAME",
                        help="jonswap | pm | ittc | issc")
    parser.add_argument("--hs", type=float, required=True, help="significant wave height, m")
    parser.add_argument("--tp", type=float, default=None, help="peak period, s")
    parser.add_argument("--t1", type=float, default=None,
                        help="mean period T1, s (ittc, issc; instead of --tp)")
    parser.add_argument("--gamma", type=float, default=3.3,
                        help="JONSWAP peak enhancement, >= 1 (default 3.3)")
    parser.add_argument("--duration", type=float, default=10800.0,
                        help="record length for the expected maximum, s (default 3 h)")
    parser.add_argument("--speed", type=float, default=None,
                        help="ship speed, m/s: also give encounter-frequency moments")
    parser.add_argument("--heading", type=float, default=180.0,
                        help="wave heading mu, deg (180 head seas, 0 following; default 180)")
    parser.add_argument("--json", action="store_true", help="machine-readable JSON output")


def _peak_period(args: argparse.Namespace, name: str) -> float:
    from seakeep_model.waves import spectra

    if args.tp is not None and args.t1 is not None:
        raise SeakeepError("give --tp or --t1, not both")
    if args.t1 is not None:
        if name not in ("ittc", "issc"):
            raise SeakeepError(f"--t1 applies to ittc and issc only, not {name}")
        if not args.t1 > 0.0:
            raise SeakeepError(f"--t1 must be > 0 s, got {args.t1}")
        ratio = spectra.T1_OVER_TP if name == "ittc" else spectra.ISSC_T1_OVER_TP
        return args.t1 / ratio
    if args.tp is None:
        if name == "pm":
            return spectra.fully_developed_peak_period(_hs(args.hs))
        raise SeakeepError(f"--tp is required for {name}")
    if not (args.tp > 0.0 and math.isfinite(args.tp)):
        raise SeakeepError(f"--tp must be a finite value > 0 s, got {args.tp}")
    return args.tp


def _hs(hs: float) -> float:
    if not (hs > 0.0 and math.isfinite(hs)):
        raise SeakeepError(f"--hs must be a finite value > 0 m, got {hs}")
    return hs


def sea_report(args: argparse.Namespace) -> dict:
    """The report of `seakeep sea` (the JSON contract of the module docstring)."""
    import numpy as np

    from seakeep_model.waves import spectra, statistics
    from seakeep_model.waves.encounter import encounter_spectral_moments

    name = spectra.canonical_spectrum_name(args.spectrum)
    hs = _hs(args.hs)
    tp = _peak_period(args, name)
    if name == "jonswap":
        spectra.check_gamma(args.gamma)
    if not args.duration > 0.0:
        raise SeakeepError(f"--duration must be > 0 s, got {args.duration}")
    st = statistics.sea_state_statistics(name, hs, tp, args.gamma)
    e_amp, e_h = statistics.amplitude_mean_square(st.m0), statistics.height_mean_square(st.m0)
    n_waves = statistics.number_of_waves(args.duration, st.tz)
    report = {"spectrum": name, "hs_input": hs, "tp_input": tp,
              "gamma": args.gamma if name == "jonswap" else None}
    report.update({k: v for k, v in st.as_dict().items() if k != "spectrum"})
    report.update({
        "amplitude_mean": statistics.rayleigh_mean_of_highest(1.0, e_amp),
        "amplitude_significant": statistics.rayleigh_mean_of_highest(1 / 3, e_amp),
        "amplitude_1_10": statistics.rayleigh_mean_of_highest(0.1, e_amp),
        "height_mean": statistics.rayleigh_mean_of_highest(1.0, e_h),
        "height_significant": statistics.rayleigh_mean_of_highest(1 / 3, e_h),
        "height_1_10": statistics.rayleigh_mean_of_highest(0.1, e_h),
        "duration": args.duration, "n_waves": n_waves,
        "height_max_expected": statistics.rayleigh_expected_max(max(1, int(n_waves)), e_h),
    })
    if args.speed is not None:
        wp = 2.0 * math.pi / tp
        fn = spectra.spectrum_function(name, hs, tp, args.gamma)
        w = np.linspace(0.2 * wp, st.omega_cutoff, 8001)
        m = encounter_spectral_moments(w, fn(w), args.speed, args.heading, orders=(2, 4))
        report["encounter"] = {"speed": args.speed, "heading_deg": args.heading, "m0": st.m0,
                               "m2": m[2], "m4": m[4],
                               "tz": statistics.zero_crossing_period(st.m0, m[2])}
    report["units"] = dict(_UNITS)
    return report


def run(args: argparse.Namespace) -> int:
    from seakeep_model.cli.output import dumps_json, format_table

    report = sea_report(args)
    if args.json:
        print(dumps_json(report))
        return 0
    units = report["units"]
    title = f"{report['spectrum']} spectrum, Hs = {report['hs_input']:g} m, " \
            f"Tp = {report['tp_input']:g} s"
    if report["gamma"] is not None:
        title += f", gamma = {report['gamma']:g}"
    rows = [(key, value, units[key]) for key, value in report.items()
            if key in units and isinstance(value, float) and key not in ("hs_input", "tp_input",
                                                                           "gamma")]
    print(title)
    print(format_table(rows))
    if "encounter" in report:
        enc = report["encounter"]
        print(f"encounter (speed {enc['speed']:g} m/s, heading {enc['heading_deg']:g} deg):")
        print(format_table([(f"encounter.{k}", v, units[f"encounter.{k}"])
                            for k, v in enc.items() if k not in ("speed", "heading_deg")]))
    return 0
