"""`seakeep hull HULL [--json] [--heel LIST]`: hydrostatics, mass properties, natural periods, GZ.

JSON contract (all SI; `units` maps every numeric key to its unit):
    name, kind, source, length, beam, draft, moulded_depth, freeboard, n_stations, rho, g,
    water_depth (null = deep water), the Hydrostatics fields (volume, displacement,
    waterplane_area, lcf, lcb, kb, bm_t, bm_l, gm_t, gm_l, c33, c35, c55, c44, kg, km_t,
    km_l, z_b, i_t, i_l, block, prismatic, midship, waterplane), mass, cog [x, y, z],
    gyradius [kxx, kyy, kzz], inertia (3x3 about the cog), mass_over_displacement and
    lcg_minus_lcb (1 and 0 when the hull floats level at its design waterline), period_heave,
    period_pitch,
    period_roll (seakeep_model.motion.estimates.natural_periods), gz {heel_deg: [...],
    gz: [...], free_trim: bool}, units.
Conventions: body axes x forward, y starboard, z down, origin midship in the waterplane;
lcf/lcb are x; kb, kg above the keel; c35 < 0 when the LCF is forward; c55 about midship.
"""

from __future__ import annotations

import argparse
import math

from seakeep_model.errors import SeakeepError

NAME = "hull"
HELP = "hydrostatics, mass properties, natural periods and GZ of a hull (built-in name or file)"

_PARTICULAR_UNITS = {
    "length": "m", "beam": "m", "draft": "m", "moulded_depth": "m", "freeboard": "m",
    "n_stations": "1", "rho": "kg/m3", "g": "m/s2", "water_depth": "m", "mass": "kg",
    "cog": "m", "gyradius": "m", "inertia": "kg.m2", "mass_over_displacement": "1",
    "lcg_minus_lcb": "m", "period_heave": "s",
    "period_pitch": "s", "period_roll": "s", "gz.heel_deg": "deg", "gz.gz": "m",
}


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("hull", metavar="HULL", help="built-in hull name or hull TOML file")
    parser.add_argument("--json", action="store_true", help="machine-readable JSON output")
    parser.add_argument("--heel", default="0,10,20,30,40,50,60", metavar="LIST",
                        help="heel angles for the GZ curve, deg, comma-separated "
                             "(default 0,10,...,60)")
    parser.add_argument("--free-trim", action="store_true",
                        help="GZ with the hull free to trim (default: fixed trim)")


def _heels(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise SeakeepError(f"--heel: expected comma-separated numbers, got {text!r}") from None
    if not values or not all(math.isfinite(v) and -180.0 < v < 180.0 for v in values):
        raise SeakeepError(f"--heel: expected finite angles in (-180, 180) deg, got {text!r}")
    return values


def hull_report(hull, heel_deg: list[float], free_trim: bool = False) -> dict:
    """The report of `seakeep hull` as a dict (the JSON contract of the module docstring)."""
    from seakeep_model.hull.hydrostatics import HYDROSTATICS_UNITS
    from seakeep_model.motion.estimates import natural_periods

    hs = hull.hydrostatics
    periods = natural_periods(hull)
    gz = hull.gz(heel_deg, free_trim=free_trim)
    report = {
        "name": hull.name, "kind": hull.kind, "source": hull.source,
        "length": hull.length, "beam": hull.beam, "draft": hull.draft,
        "moulded_depth": hull.moulded_depth, "freeboard": hull.freeboard,
        "n_stations": len(hull.sections), "rho": hull.rho, "g": hull.g,
        "water_depth": None if math.isinf(hull.depth) else hull.depth,
    }
    report.update(hs.as_dict())
    report.update({
        "mass": hull.mass, "cog": hull.cog, "gyradius": hull.gyradius, "inertia": hull.inertia,
        # equilibrium at the design waterline needs both 1 and 0
        "mass_over_displacement": hull.mass / hs.displacement,
        "lcg_minus_lcb": float(hull.cog[0]) - hs.lcb,
        "period_heave": periods["period_heave"], "period_pitch": periods["period_pitch"],
        "period_roll": periods["period_roll"],
        "gz": {"heel_deg": list(heel_deg), "gz": gz, "free_trim": free_trim},
    })
    report["units"] = {**_PARTICULAR_UNITS, **HYDROSTATICS_UNITS}
    return report


def _text(r: dict) -> str:
    from seakeep_model.cli.output import format_table

    u = r["units"]
    depth = "deep" if r["water_depth"] is None else f"{r['water_depth']:g} m"

    def rows(keys):
        return [(k, float(r[k]), u[k]) for k in keys]

    out = [f"{r['name']}  ({r['kind']}, {r['n_stations']} stations, water {depth}; "
           f"{r['source']})", "", "Main particulars"]
    out.append(format_table(rows(["length", "beam", "draft", "moulded_depth", "freeboard",
                                  "rho", "g"])))
    out += ["", "Hydrostatics (lcf, lcb: x forward of midship; kb, kg above keel; c55 about "
            "midship)"]
    out.append(format_table(rows(["volume", "displacement", "waterplane_area", "lcf", "lcb",
                                  "kb", "kg", "bm_t", "bm_l", "gm_t", "gm_l", "c33", "c35",
                                  "c44", "c55", "block", "prismatic", "midship",
                                  "waterplane"])))
    out += ["", "Mass properties (about the cog)"]
    names = [("mass", r["mass"], "kg")]
    names += [(f"cog_{a}", float(v), "m") for a, v in zip("xyz", r["cog"], strict=True)]
    axes = ("xx", "yy", "zz")
    names += [(f"k_{a}", float(v), "m") for a, v in zip(axes, r["gyradius"], strict=True)]
    names += [("mass_over_displacement", r["mass_over_displacement"], "1"),
              ("lcg_minus_lcb", r["lcg_minus_lcb"], "m")]
    out.append(format_table(names))
    out += ["", "Uncoupled natural periods (seakeep_model.motion.estimates)"]
    out.append(format_table(rows(["period_heave", "period_pitch", "period_roll"])))
    trim = "free trim" if r["gz"]["free_trim"] else "fixed trim"
    out += ["", f"GZ (constant displacement, {trim})"]
    out.append(format_table([(f"heel {h:g} deg", float(v), "m")
                             for h, v in zip(r["gz"]["heel_deg"], r["gz"]["gz"], strict=True)]))
    return "\n".join(out)


def run(args: argparse.Namespace) -> int:
    from seakeep_model.cli.output import dumps_json
    from seakeep_model.hull import load_hull

    heels = _heels(args.heel)
    hull = load_hull(args.hull)
    report = hull_report(hull, heels, free_trim=args.free_trim)
    print(dumps_json(report) if args.json else _text(report))
    return 0
