"""Benchmark: a full operability sweep, serial and on a local Dask cluster, in one run.

    .venv/bin/python bench/bench_operability.py [--hull wigley] [--workers 2]
                                                [--out bench_operability.json] [--quick]

`run(quick)` returns the report with `ratios` for `seakeep bench` (quick: 6 cells).

Sweep: the shipped 12 Tp x 12 Hs scatter diagram (north_atlantic_illustrative) x 13 headings
(0..180 deg) x 4 speeds (Fn 0, 0.1, 0.2, 0.3) under NORDFORSK 1987 (merchant ships); 52
cells (speed x heading), each solving its RAOs once and evaluating 6 criteria at 12 Tp (the
Hs dimension follows from linear scaling). The StripModel (section hydrodynamics) is built
once and shared, as run_operability does on the calling side; then the 52 cells are run
serially and on an already started LocalCluster of --workers processes (1 thread each),
alternately, twice each, best of each kept; the cluster start-up is timed separately.
Reported: wall times, the serial / Dask ratio for the cells and for the whole sweep
(model + cells), and whether the results are bit-identical. Prints a table and writes JSON.
The machine may be shared: the numbers are what this run saw.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time

import numpy as np


def run(quick: bool = False, hull: str = "wigley", workers: int = 2) -> dict:
    """The sweep report (see the module docstring), with `ratios` for `seakeep bench`.
    quick: 3 headings x 2 speeds (6 cells) instead of 13 x 4."""
    from seakeep_model.hull import load_hull
    from seakeep_model.operability import load_criteria, load_scatter
    from seakeep_model.operability.sweep import (
        assemble,
        local_cluster_client,
        prepare,
        run_cells_dask,
        run_cells_serial,
    )

    hull = load_hull(hull)
    scatter = load_scatter("north_atlantic_illustrative")
    criteria = load_criteria("nordforsk_1987_merchant")
    froude = [0.0, 0.2] if quick else [0.0, 0.1, 0.2, 0.3]
    speeds = np.array(froude) * math.sqrt(hull.g * hull.length)
    headings = np.arange(0.0, 181.0, 90.0 if quick else 15.0)

    t0 = time.perf_counter()
    hull, speeds, headings, omega, offsets, weights, resolved, spectra, model = prepare(
        hull, scatter, criteria, speeds, headings)
    model_s = time.perf_counter() - t0
    args_cells = (model, omega, speeds, headings, offsets, weights, resolved, spectra)

    def timed(fn, *a):
        t = time.perf_counter()
        out = fn(*a)
        return time.perf_counter() - t, out

    t0 = time.perf_counter()
    client, cluster = local_cluster_client(workers)     # as `--scheduler local` does
    client.run(lambda: __import__("seakeep_model.operability.cell"))   # warm the workers
    startup = time.perf_counter() - t0
    try:   # alternate serial and Dask twice, keep the best of each (the machine is shared)
        s1, serial_cells = timed(run_cells_serial, *args_cells)
        d1, dask_cells = timed(run_cells_dask, client, *args_cells)
        s2, _ = timed(run_cells_serial, *args_cells)
        d2, _ = timed(run_cells_dask, client, *args_cells)
    finally:
        client.close()
        cluster.close()
    serial_s, dask_s = min(s1, s2), min(d1, d2)
    serial = assemble(hull, scatter, criteria, resolved, speeds, headings, omega, serial_cells,
                      {})
    dask = assemble(hull, scatter, criteria, resolved, speeds, headings, omega, dask_cells, {})
    identical = all(np.array_equal(getattr(serial, n), getattr(dask, n), equal_nan=True)
                    for n in ("hs_limit_by_criterion", "unit_value", "limiting_hs",
                              "operability"))
    report = {
        "hull": hull.name, "cells": len(speeds) * len(headings),
        "sweep": {"tp": len(scatter.tp), "hs": len(scatter.hs), "headings": len(headings),
                  "speeds": len(speeds), "criteria": len(criteria.criteria),
                  "omega": len(omega)},
        "workers": workers, "cpu_count": os.cpu_count(),
        "model_s": model_s, "serial_cells_s": serial_s, "dask_cells_s": dask_s,
        "serial_s": model_s + serial_s, "dask_s": model_s + dask_s,
        "cluster_startup_s": startup,
        "ratio_total": (model_s + serial_s) / (model_s + dask_s),
        "ratio_cells": serial_s / dask_s,
        "runs_s": {"serial": [s1, s2], "dask": [d1, d2]},
        "bit_identical": bool(identical),
        "operability_by_speed": serial.operability_by_speed.tolist(),
        "load_average": list(os.getloadavg()),
    }
    report["ratios"] = {f"serial / Dask {workers} workers, total": report["ratio_total"],
                        f"serial / Dask {workers} workers, cells": report["ratio_cells"]}
    report["notes"] = [f"{report['cells']} cells; results bit-identical: "
                       f"{report['bit_identical']}; cluster start-up "
                       f"{report['cluster_startup_s']:.2f} s not included"]
    return report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hull", default="wigley")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", default="bench_operability.json")
    parser.add_argument("--quick", action="store_true", help="6 cells instead of 52")
    args = parser.parse_args()
    report = run(args.quick, args.hull, args.workers)
    print(f"operability sweep, {report['hull']}: {report['cells']} cells "
          f"({report['sweep']['headings']} headings x {report['sweep']['speeds']} speeds), "
          f"{report['sweep']['tp']} Tp x {report['sweep']['hs']} Hs, "
          f"{report['sweep']['criteria']} criteria, {report['sweep']['omega']} frequencies")
    rows = [("strip model (once, shared)", report["model_s"]),
            ("serial, cells (best of 2)", report["serial_cells_s"]),
            (f"dask {args.workers} workers, cells (best of 2)", report["dask_cells_s"]),
            ("serial, total", report["serial_s"]),
            (f"dask {args.workers} workers, total", report["dask_s"]),
            ("cluster start-up (not in dask)", report["cluster_startup_s"])]
    for name, value in rows:
        print(f"  {name:<40} {value:8.2f} s")
    print(f"  {'ratio serial/dask, total':<40} {report['ratio_total']:8.2f}")
    print(f"  {'ratio serial/dask, cells':<40} {report['ratio_cells']:8.2f}")
    print(f"  {'bit-identical':<40} {report['bit_identical']!s:>8}")
    print(f"  load average {report['load_average'][0]:.1f} on {os.cpu_count()} CPUs")
    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(report, f, indent=2)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
