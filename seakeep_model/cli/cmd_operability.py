"""`seakeep operability HULL --scatter FILE --criteria FILE`: percentage operability.

Frequency domain: strip-theory RAOs once per speed and heading, response spectra per sea
state of the scatter diagram, closed-form limiting Hs per Tp, heading and speed, and the
occurrence-weighted share of sea states within all criteria (seakeep_model.operability).
Runs on a local Dask cluster by default (--workers N processes), on an existing one
(--scheduler tcp://host:port) or in this process (--scheduler serial): same numbers.
--scatter and --criteria take a file path or a built-in name (north_atlantic_illustrative;
nordforsk_1987_merchant, naval_general). Progress lines go to stderr.
--time-domain builds the hull's FMU (with the criteria's points) and simulates it at every
speed/heading at the limiting Hs of one Tp (operability.timedomain): a check of the linear
frequency-domain result, reported as time/frequency-domain ratios ("time_domain" in JSON).

JSON contract (--json), arrays nested [speed][heading] or [speed][heading][tp]:
    {"hull", "length" (m),
     "scatter": {"name", "source", "spectrum", "gamma", "spreading", "hs" [m], "tp" [s],
                 "probability" [hs][tp]},
     "criteria": {"name", "source", "items": [{"name", "quantity", "statistic", "limit",
                  "unit", "limit_si", "point" [m], "value_unit"}]},
     "speeds" [m/s], "headings_deg" [deg, mu: 180 head seas],
     "operability" [speed][heading] %, "operability_by_speed" [speed] % (uniform heading
     distribution with "heading_weights"), "limiting_hs" [speed][heading][tp] m (null =
     never limited), "governing" [speed][heading][tp] criterion names,
     "by_criterion": {name: {"hs_limit" [speed][heading][tp] m (null = never exceeded),
                             "operability" [speed][heading] %,
                             "value_at_unit_hs" [speed][heading][tp] (SI, value_unit)}},
     "units", "shapes", "info": {"scheduler", "workers", "method", "model_s", "total_s"}}
"""

from __future__ import annotations

import argparse
import sys

NAME = "operability"
HELP = "percentage operability and limiting Hs over a wave scatter diagram (Dask sweeps)"


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", help="built-in hull name (e.g. wigley) or a hull file path")
    parser.add_argument("--scatter", required=True, metavar="FILE",
                        help="scatter diagram: .toml/.csv path or a built-in name "
                             "(north_atlantic_illustrative)")
    parser.add_argument("--criteria", required=True, metavar="FILE",
                        help="criteria set: .toml path or a built-in name "
                             "(nordforsk_1987_merchant, naval_general)")
    parser.add_argument("--speeds", default=None, metavar="LIST",
                        help="ship speeds, m/s: comma list or MIN:MAX:N (default: the hull's)")
    parser.add_argument("--knots", action="store_true", help="--speeds are in knots")
    parser.add_argument("--headings", default="0:180:13", metavar="LIST",
                        help="headings mu, deg: comma list or MIN:MAX:N (default 0:180:13)")
    parser.add_argument("--point", action="append", default=[], metavar="NAME=X,Y,Z",
                        help="add or override a named point of the hull (body axes, m), e.g. "
                             "--point bridge=30,0,-12 (repeatable)")
    parser.add_argument("--method", choices=("stf", "osm"), default="stf",
                        help="strip method (default stf)")
    parser.add_argument("--scheduler", default="local", metavar="ADDR",
                        help="'local' (a LocalCluster, default), 'serial', or a Dask scheduler "
                             "address tcp://host:port")
    parser.add_argument("--workers", type=int, default=None, metavar="N",
                        help="worker processes of the local cluster (default: CPU count)")
    parser.add_argument("--json", action="store_true", help="JSON output (stable contract)")
    parser.add_argument("--plot", metavar="DIR", default=None,
                        help="write polar plots of operability and limiting Hs into DIR")
    parser.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    td = parser.add_argument_group("time-domain check (builds and simulates the FMU)")
    td.add_argument("--time-domain", action="store_true",
                    help="simulate the FMU at every speed/heading at the limiting Hs of one Tp "
                         "and report time-domain / frequency-domain ratios")
    td.add_argument("--td-tp", type=float, default=None, metavar="S",
                    help="Tp of the check (default: the scatter's most probable Tp)")
    td.add_argument("--td-duration", type=float, default=1800.0, metavar="S",
                    help="simulated time per sea state after a 100 s transient (default 1800)")
    td.add_argument("--fmu-dir", default=None, metavar="DIR",
                    help="where to write the FMU built for the check (default: a temp dir)")


def parse_list(text: str, name: str) -> list[float]:
    """'a,b,c' or 'MIN:MAX:N' (N values, both ends included) -> floats."""
    import numpy as np

    from seakeep_model.errors import SeakeepError

    try:
        if ":" in text:
            lo, hi, n = text.split(":")
            n = int(n)
            if n < 1:
                raise ValueError
            return np.linspace(float(lo), float(hi), n).tolist()
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise SeakeepError(f"{name} '{text}': expected a comma list or MIN:MAX:N") from None


def parse_points(items: list[str]) -> dict:
    """['name=x,y,z', ...] -> {name: (3,) array}."""
    import numpy as np

    from seakeep_model.errors import SeakeepError

    out = {}
    for item in items:
        name, _, coords = item.partition("=")
        try:
            xyz = [float(v) for v in coords.split(",")]
            if not name.strip() or len(xyz) != 3 or not all(np.isfinite(xyz)):
                raise ValueError
        except ValueError:
            raise SeakeepError(f"--point '{item}': expected NAME=X,Y,Z (m, body axes)") from None
        out[name.strip()] = np.array(xyz)
    return out


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from seakeep_model.cli.output import dumps_json
    from seakeep_model.errors import SeakeepError
    from seakeep_model.operability import load_criteria, load_scatter, run_operability
    from seakeep_model.operability.sweep import stderr_progress
    from seakeep_model.units import KNOT

    if args.workers is not None and args.workers < 1:
        raise SeakeepError(f"--workers {args.workers}: need at least 1")
    import dataclasses

    from seakeep_model.hull import load_hull

    hull = load_hull(args.hull)
    if args.point:
        hull = dataclasses.replace(hull, points={**hull.points, **parse_points(args.point)})
    scatter = load_scatter(args.scatter)
    criteria = load_criteria(args.criteria)
    speeds = None
    if args.speeds:
        speeds = parse_list(args.speeds, "--speeds")
        if args.knots:
            speeds = [u * KNOT for u in speeds]
    headings = parse_list(args.headings, "--headings")
    progress = None if args.quiet else stderr_progress()
    res = run_operability(hull, scatter, criteria, speeds=speeds, headings_deg=headings,
                          method=args.method, scheduler=args.scheduler, workers=args.workers,
                          progress=progress)
    check = time_domain(args, hull, res, progress) if args.time_domain else None
    if args.plot:
        from seakeep_model.operability.plots import write_plots

        for p in write_plots(res, args.plot):
            print(f"wrote {p}", file=sys.stderr)
    if args.json:
        data = res.to_json()
        if check is not None:
            data["time_domain"] = {**check, "criteria": list(res.criterion_names),
                                   "shapes": {"hs": "[speed][heading]",
                                              "fd": "[speed][heading][criterion]"}}
        print(dumps_json(data))
        return 0
    print(f"{res.hull}: operability (%) under {criteria.name}")
    gamma = f", gamma {scatter.gamma:g}" if scatter.spectrum == "jonswap" else ""
    crest = ", long-crested" if scatter.spreading == 0 else \
        f", cos-2s s = {scatter.spreading:g}"
    print(f"sea: {scatter.name} ({scatter.spectrum}{gamma}{crest})")
    print("heading mu (deg; 180 = head seas) across, speed (m/s) down")
    print(f"{'U m/s':>7} " + " ".join(f"{h:6.0f}" for h in res.headings) + "    all")
    for i, u in enumerate(res.speeds):
        print(f"{u:7.3g} " + " ".join(f"{v:6.1f}" for v in res.operability[i]) +
              f" {res.operability_by_speed[i]:6.1f}")
    print("governing criterion (most often, over Tp) per speed and heading:")
    for i, u in enumerate(res.speeds):
        gov = []
        for g in res.governing_names()[i]:
            named = [n for n in g if n is not None]
            gov.append(max(set(named), key=named.count) if named else "none")
        print(f"  U = {u:.3g} m/s: " + ", ".join(f"{h:g}: {n}" for h, n in
                                                  zip(res.headings, gov, strict=True)))
    info = res.info
    print(f"({info['scheduler']}, {info['workers']} worker(s), {info['total_s']:.1f} s)")
    if check is not None:
        print(f"time-domain check (FMU, {check['duration_s']:g} s per sea state, Tp = "
              f"{check['tp']:g} s, Hs = the limiting Hs): ratio time / frequency domain")
        print(f"{'U m/s':>7} {'mu':>5} {'Hs m':>6}  " + "  ".join(
            f"{n[:12]:>12}" for n in res.criterion_names))
        for i, u in enumerate(res.speeds):
            for j, h in enumerate(res.headings):
                cells = ["-" if not np.isfinite(r) else f"{r:.4g}" for r in check["ratio"][i, j]]
                print(f"{u:7.3g} {h:5.0f} {check['hs'][i, j]:6.2f}  " +
                      "  ".join(f"{c:>12}" for c in cells))
        for where, err in check["errors"].items():
            print(f"  FMU failed at {where}: {err}")
    return 0


def time_domain(args, hull, res, progress) -> dict:
    """Build the FMU with the criteria's points and run the time-domain check."""
    import dataclasses
    import tempfile
    from pathlib import Path

    from build_fmu.hull import build_from_hull
    from seakeep_model.operability.timedomain import fmu_points, time_domain_check

    hull = dataclasses.replace(hull, points={**hull.points, **fmu_points(res.resolved)})
    folder = Path(args.fmu_dir or tempfile.mkdtemp(prefix="seakeep_operability_"))
    folder.mkdir(parents=True, exist_ok=True)
    say = None if args.quiet else (lambda msg: print(f"build: {msg}", file=sys.stderr))
    fmu = build_from_hull(hull, folder / "operability_check.fmu", progress=say)
    return time_domain_check(res, str(fmu), tp=args.td_tp, duration=args.td_duration,
                             scheduler=args.scheduler, workers=args.workers,
                             progress=progress)
