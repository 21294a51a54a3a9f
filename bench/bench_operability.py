"""Benchmark: a full operability sweep, serial and on a local Dask cluster, in one run.

    .venv/bin/python bench/bench_operability.py [--hull wigley] [--workers 2]
                                                [--out bench_operability.json]

Sweep: the shipped 12 Tp x 12 Hs scatter diagram (north_atlantic_illustrative) x 13 headings
(0..180 deg) x 4 speeds (Fn 0, 0.1, 0.2, 0.3) under NORDFORSK 1987 (merchant ships); 52
cells (speed x heading), each solving its RAOs once and evaluating 6 criteria at 12 Tp (the
Hs dimension follows from linear scaling). Timed: the serial run; the same sweep on an
already started LocalCluster of --workers processes (1 thread each); the cluster start-up
separately. Reported: wall times, the serial / Dask ratio for the whole sweep and for the
cells alone (the StripModel is built once on the calling side in both), and whether the
results are bit-identical. Prints a table and writes JSON. The machine may be shared: the
numbers are what this run saw.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hull", default="wigley")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", default="bench_operability.json")
    args = parser.parse_args()

    from seakeep_model.hull import load_hull
    from seakeep_model.operability import load_criteria, load_scatter, run_operability
    from seakeep_model.operability.sweep import local_cluster_client

    hull = load_hull(args.hull)
    scatter = load_scatter("north_atlantic_illustrative")
    criteria = load_criteria("nordforsk_1987_merchant")
    speeds = np.array([0.0, 0.1, 0.2, 0.3]) * math.sqrt(hull.g * hull.length)
    headings = np.arange(0.0, 181.0, 15.0)
    kw = {"speeds": speeds, "headings_deg": headings}

    serial = run_operability(hull, scatter, criteria, scheduler="serial", **kw)
    t0 = time.perf_counter()
    client, cluster = local_cluster_client(args.workers)     # as `--scheduler local` does
    client.run(lambda: __import__("seakeep_model.operability.cell"))   # warm the workers
    startup = time.perf_counter() - t0
    try:
        dask = run_operability(hull, scatter, criteria, scheduler=client, **kw)
    finally:
        client.close()
        cluster.close()
    identical = all(np.array_equal(getattr(serial, n), getattr(dask, n), equal_nan=True)
                    for n in ("hs_limit_by_criterion", "limiting_hs", "operability"))
    s, d = serial.info, dask.info
    report = {
        "hull": hull.name, "cells": len(speeds) * len(headings),
        "sweep": {"tp": len(scatter.tp), "hs": len(scatter.hs), "headings": len(headings),
                  "speeds": len(speeds), "criteria": len(criteria.criteria),
                  "omega": len(serial.omega)},
        "workers": args.workers, "cpu_count": os.cpu_count(),
        "serial_s": s["total_s"], "serial_cells_s": s["total_s"] - s["model_s"],
        "dask_s": d["total_s"], "dask_cells_s": d["total_s"] - d["model_s"],
        "model_s": s["model_s"], "cluster_startup_s": startup,
        "ratio_total": s["total_s"] / d["total_s"],
        "ratio_cells": (s["total_s"] - s["model_s"]) / (d["total_s"] - d["model_s"]),
        "bit_identical": bool(identical),
        "operability_by_speed": serial.operability_by_speed.tolist(),
        "load_average": list(os.getloadavg()),
    }
    print(f"operability sweep, {hull.name}: {report['cells']} cells (13 headings x 4 speeds), "
          f"12 Tp x 12 Hs, {len(criteria.criteria)} criteria, {len(serial.omega)} frequencies")
    rows = [("serial, total", report["serial_s"]), ("serial, cells", report["serial_cells_s"]),
            (f"dask {args.workers} workers, total", report["dask_s"]),
            (f"dask {args.workers} workers, cells", report["dask_cells_s"]),
            ("strip model (once)", report["model_s"]),
            ("cluster start-up (not in dask)", report["cluster_startup_s"])]
    for name, value in rows:
        print(f"  {name:<34} {value:8.2f} s")
    print(f"  {'ratio serial/dask, total':<34} {report['ratio_total']:8.2f}")
    print(f"  {'ratio serial/dask, cells':<34} {report['ratio_cells']:8.2f}")
    print(f"  {'bit-identical':<34} {report['bit_identical']!s:>8}")
    print(f"  load average {report['load_average'][0]:.1f} on {os.cpu_count()} CPUs")
    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(report, f, indent=2)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
