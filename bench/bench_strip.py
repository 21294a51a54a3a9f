"""Benchmark: the full strip-theory RAO table of a 21-station hull, and Capytaine beside it.

    .venv/bin/python bench/bench_strip.py [--hull wigley] [--capytaine-panels 600]
                                          [--no-capytaine] [--json]

`run(quick)` returns the report with `ratios`/`goals` for `seakeep bench` (quick: one repeat,
no Capytaine).

Strip theory: 60 wave frequencies x 13 headings (0..180 deg) x 3 speeds (Fn 0, 0.15, 0.3).
Best of 3 runs (the machine is shared). Timed separately: the 2-D section hydrodynamics
(computed once on a frequency grid, seakeep_model.sections) and the strip integrals +
excitation + coupled solve (seakeep_model.strip). Goal: total under 2 s.

Capytaine (optional; `pip install capytaine` into .venv, NOT a project dependency) solves
the same hull (a Wigley mesh of about --capytaine-panels panels) at zero speed for the same
60 frequencies and 13 headings (radiation in 6 dofs + diffraction); the bench reports the
ratio of its time to the strip-theory time for the zero-speed table and for the whole
table, and the median relative difference of a few coefficients (strip vs panel code, a
plausibility check: strip theory is expected to differ most in low-frequency heave/pitch
added mass, where 3-D effects matter). If Capytaine is not importable the bench says so
and reports the strip time alone.
"""

from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

N_OMEGA, HEADINGS, FROUDE = 60, np.arange(0.0, 181.0, 15.0), (0.0, 0.15, 0.3)


def strip_times(hull_name: str, repeats: int = 3) -> dict:
    from seakeep_model.hull import load_hull
    from seakeep_model.strip.build import encounter_range
    from seakeep_model.strip.model import strip_model
    from seakeep_model.strip.rao import solve_rao
    from seakeep_model.strip.ship import ship_from_hull

    hull = load_hull(hull_name)
    scale = math.sqrt(hull.g / hull.length)
    omega = scale * np.linspace(0.6, 6.0, N_OMEGA)
    speed = np.array(FROUDE) * math.sqrt(hull.g * hull.length)
    lo, hi = encounter_range(omega, HEADINGS, speed, hull.g)
    best = {"sections_s": math.inf, "strip_s": math.inf, "strip_zero_speed_s": math.inf}
    for _ in range(repeats):  # best of `repeats`: the machine is shared
        t0 = time.perf_counter()
        ship = ship_from_hull(hull, np.geomspace(0.98 * min(lo, omega[0]), 1.02 * hi, 100))
        t1 = time.perf_counter()
        model = strip_model(ship, roll_damping=None)
        ds = solve_rao(model, omega, HEADINGS, speed)
        t2 = time.perf_counter()
        solve_rao(model, omega, HEADINGS, speed[:1])
        t3 = time.perf_counter()
        for key, dt in (("sections_s", t1 - t0), ("strip_s", t2 - t1),
                        ("strip_zero_speed_s", t3 - t2)):
            best[key] = min(best[key], dt)
    return {"hull": hull.name, "stations": len(hull.sections), "omega": omega,
            "n_cases": int(ds["rao"].shape[0] * ds["rao"].shape[1] * ds["rao"].shape[2]),
            **best, "total_s": best["sections_s"] + best["strip_s"],
            "zero_speed_total_s": best["sections_s"] + best["strip_zero_speed_s"],
            "repeats": repeats, "hull_obj": hull}


def wigley_mesh(length: float, beam: float, draft: float, n_panels: int):
    """A closed-at-the-keel Wigley hull mesh (Capytaine, z up), about n_panels quads."""
    import capytaine as cpt

    nz = max(4, int(round(math.sqrt(n_panels / 2 / 4))))
    nx = max(8, int(round(n_panels / 2 / nz)))
    x = np.linspace(-length / 2, length / 2, nx + 1)
    z = -draft * (1 - np.cos(np.linspace(0, math.pi / 2, nz + 1)))  # refine near the surface
    xx, zz = np.meshgrid(x, z, indexing="ij")
    yy = beam / 2 * (1 - (2 * xx / length) ** 2) * (1 - (zz / draft) ** 2)
    verts, faces = [], []
    for side in (1.0, -1.0):
        base = len(verts)
        verts += list(np.stack([xx.ravel(), side * yy.ravel(), zz.ravel()], axis=1))
        for i in range(nx):
            for j in range(nz):
                a, b = base + i * (nz + 1) + j, base + (i + 1) * (nz + 1) + j
                quad = [a, b, b + 1, a + 1] if side > 0 else [a, a + 1, b + 1, b]
                faces.append(quad)
    mesh = cpt.Mesh(np.array(verts), np.array(faces), name="wigley")
    return mesh


def capytaine_time(hull, omega: np.ndarray, n_panels: int) -> tuple[dict, object]:
    """Capytaine run time (and its result Dataset) at zero speed, about the origin."""
    import capytaine as cpt
    import xarray as xr

    cpt.set_logging("ERROR")
    mesh = wigley_mesh(hull.length, hull.beam, hull.draft, n_panels)
    cog = (0.0, 0.0, -float(hull.cog[2]))          # Capytaine: z up, y to port
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=cog, mass=hull.mass)
    test = xr.Dataset(coords={"omega": omega, "wave_direction": -np.deg2rad(HEADINGS),
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                              "rho": [hull.rho]})
    solver = cpt.BEMSolver()
    t0 = time.perf_counter()
    res = solver.fill_dataset(test, body, progress_bar=False)
    return {"capytaine_s": time.perf_counter() - t0, "panels": mesh.nb_faces,
            "version": cpt.__version__}, res


def agreement(hull, omega: np.ndarray, res) -> dict:
    """Median |strip - Capytaine| / |Capytaine| over omega of a few coefficients, zero speed.

    Axis conversion: Capytaine's y (port) and sway are minus DESIGN's; its roll, pitch and
    heave (z up) are: roll same sign, heave and pitch opposite (so A33, A55 and A24 * -1).
    Capytaine's wave_direction beta = -mu.
    """
    from seakeep_model.strip.build import strip_model_for

    model = strip_model_for(hull, "stf", (0.5 * omega[0], 1.5 * omega[-1]), roll_damping=None)
    a, b = model.matrices(omega, 0.0)
    f, _ = model.excitation(omega, HEADINGS, np.array([0.0]))
    am, bd, ex = res["added_mass"], res["radiation_damping"], res["excitation_force"]

    def rad(c, i, o):
        return c.sel(radiating_dof=i, influenced_dof=o).values

    def med(x, y):
        return float(np.median(np.abs(x - y) / np.abs(y)))

    h180, h90 = int(np.argmin(np.abs(HEADINGS - 180))), int(np.argmin(np.abs(HEADINGS - 90)))
    return {
        "A33": med(a[:, 2, 2], rad(am, "Heave", "Heave")),
        "B33": med(b[:, 2, 2], rad(bd, "Heave", "Heave")),
        "A55": med(a[:, 4, 4], rad(am, "Pitch", "Pitch")),
        "A22": med(a[:, 1, 1], rad(am, "Sway", "Sway")),
        "A44": med(a[:, 3, 3], rad(am, "Roll", "Roll")),
        "A24": med(a[:, 1, 3], -rad(am, "Sway", "Roll")),
        "|F3| head": med(np.abs(f[0, h180, :, 2]),
                         np.abs(ex.isel(wave_direction=h180).sel(influenced_dof="Heave").values)),
        "|F4| beam": med(np.abs(f[0, h90, :, 3]),
                         np.abs(ex.isel(wave_direction=h90).sel(influenced_dof="Roll").values)),
    }


def report(hull_name: str = "wigley", capytaine: bool = True, panels: int = 600,
           repeats: int = 3) -> dict:
    """The strip-theory timings (best of `repeats`), the 2 s goal, and the Capytaine
    comparison when `capytaine` and it is importable."""
    res = strip_times(hull_name, repeats)
    hull, omega = res.pop("hull_obj"), res.pop("omega")
    report = {k: v for k, v in res.items()}
    report["goal_s"] = 2.0
    report["goal_met"] = res["total_s"] < 2.0
    if capytaine:
        try:
            import capytaine  # noqa: F401
        except ImportError:
            report["capytaine"] = "not installed (pip install capytaine into .venv to compare)"
        else:
            if not hull.name.startswith("wigley"):
                report["capytaine"] = "comparison meshes the Wigley form only"
            else:
                cap, cap_res = capytaine_time(hull, omega, panels)
                report.update(cap)
                report["median_relative_difference_vs_capytaine"] = agreement(hull, omega,
                                                                              cap_res)
                report["ratio_capytaine_over_strip_zero_speed"] = (
                    cap["capytaine_s"] / res["zero_speed_total_s"])
                report["ratio_capytaine_over_strip_full_table"] = (
                    cap["capytaine_s"] / res["total_s"])
    return report


def run(quick: bool = False) -> dict:
    """For `seakeep bench`: the report plus `ratios` and `goals` (quick: one repeat, no
    Capytaine)."""
    rep = report("wigley", capytaine=not quick, repeats=1 if quick else 3)
    ratios = {"goal 2 s / strip-theory RAO table time": rep["goal_s"] / rep["total_s"]}
    for key, label in (("ratio_capytaine_over_strip_zero_speed",
                        "Capytaine / strip theory, zero-speed table"),
                       ("ratio_capytaine_over_strip_full_table",
                        "Capytaine (zero speed) / strip theory, full table")):
        if key in rep:
            ratios[label] = rep[key]
    notes = [f"{rep['n_cases']} cases (60 frequencies x 13 headings x 3 speeds), "
             f"{rep['stations']} stations; strip-theory total {rep['total_s']:.3g} s"]
    if isinstance(rep.get("capytaine"), str):
        notes.append(f"Capytaine: {rep['capytaine']}")
    return {"name": "strip", **rep, "ratios": ratios,
            "goals": {"goal 2 s / strip-theory RAO table time": 1.0}, "notes": notes}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--hull", default="wigley")
    p.add_argument("--capytaine-panels", type=int, default=600)
    p.add_argument("--no-capytaine", action="store_true")
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    rep = report(args.hull, not args.no_capytaine, args.capytaine_panels)
    if args.json:
        print(json.dumps(rep, indent=2))
    else:
        for k, v in rep.items():
            print(f"{k:42s} {v:.4g}" if isinstance(v, float) else f"{k:42s} {v}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
