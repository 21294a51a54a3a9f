"""Operability of a hull under NORDFORSK 1987 (merchant ships) in the illustrative North
Atlantic scatter diagram, with polar plots, on a local Dask cluster.

    .venv/bin/python examples/operability_polar.py [HULL] [OUTDIR] [--serial]

Writes OUTDIR/operability_polar.png, OUTDIR/limiting_hs_polar_speed<i>.png and
OUTDIR/operability.nc (every array of the result, netCDF); prints the operability table.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from seakeep_model.hull import load_hull
from seakeep_model.operability import load_criteria, load_scatter, run_operability
from seakeep_model.operability.plots import write_plots
from seakeep_model.operability.sweep import stderr_progress


def main(hull_name: str = "wigley", outdir: str = "operability_plots",
         serial: bool = False) -> None:
    hull = load_hull(hull_name)
    speeds = np.array([0.0, 0.15, 0.3]) * math.sqrt(hull.g * hull.length)   # Fn 0, .15, .3
    res = run_operability(hull, load_scatter("north_atlantic_illustrative"),
                          load_criteria("nordforsk_1987_merchant"), speeds=speeds,
                          headings_deg=np.arange(0.0, 181.0, 15.0),
                          scheduler="serial" if serial else "local", workers=2,
                          progress=stderr_progress())
    for path in write_plots(res, outdir):
        print(f"wrote {path}")
    ds = res.to_dataset()
    ds["operable"] = ds["operable"].astype("i1")          # netCDF3 has no booleans
    ds.to_netcdf(f"{outdir}/operability.nc", engine="scipy")
    print(f"wrote {outdir}/operability.nc")
    print("operability (%), headings mu (deg) across, speeds (m/s) down")
    print("        " + " ".join(f"{h:5.0f}" for h in res.headings) + "   all")
    for u, row, tot in zip(res.speeds, res.operability, res.operability_by_speed, strict=True):
        print(f"{u:6.2f}  " + " ".join(f"{v:5.1f}" for v in row) + f" {tot:5.1f}")


if __name__ == "__main__":
    argv = [a for a in sys.argv[1:] if a != "--serial"]
    main(*argv[:2], serial="--serial" in sys.argv[1:])
