"""Plot strip-theory RAOs of a hull over frequency for several headings and speeds.

    .venv/bin/python examples/plot_rao.py [HULL] [OUTDIR]

Writes OUTDIR/rao_<dof>.png (amplitude: m/m or per wave slope; phase in degrees) and
OUTDIR/rao.nc (the full table, netCDF, complex stored as real/imag pairs).
"""

from __future__ import annotations

import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep_model.hull import load_hull  # noqa: E402
from seakeep_model.strip import amplitude_phase, rao_table, save_rao  # noqa: E402


def main(hull_name: str = "wigley", outdir: str = "rao_plots") -> None:
    hull = load_hull(hull_name)
    os.makedirs(outdir, exist_ok=True)
    speeds = np.array([0.0, 0.2]) * math.sqrt(hull.g * hull.length)
    headings = np.array([180.0, 135.0, 90.0, 45.0])
    ds = rao_table(hull, heading_deg=headings, speed=speeds)
    save_rao(ds, os.path.join(outdir, "rao.nc"))
    amp, ph = amplitude_phase(ds["rao"])
    k = ds["k"].values
    for dof in ("heave", "pitch", "sway", "roll", "yaw"):
        rot = dof in ("pitch", "roll", "yaw")
        fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
        for si, u in enumerate(speeds):
            for mu in headings:
                a = amp.sel(dof=dof, heading=mu).isel(speed=si).values
                style = "-" if si == 0 else "--"
                ax1.plot(ds["omega"], a / k if rot else a, style,
                         label=f"mu {mu:g}, U {u:.1f} m/s")
                ax2.plot(ds["omega"], ph.sel(dof=dof, heading=mu).isel(speed=si), style)
        ax1.set_ylabel(f"{dof} / (k za)" if rot else f"{dof} (m/m)")
        ax2.set_ylabel("phase (deg)")
        ax2.set_xlabel("wave frequency (rad/s)")
        ax2.set_ylim(-180, 180)
        ax1.legend(fontsize=7)
        for ax in (ax1, ax2):
            ax.grid(True, alpha=0.3)
        fig.suptitle(f"{hull.name}: {dof} RAO (strip theory, STF / Tasai N.S.M.)")
        fig.savefig(os.path.join(outdir, f"rao_{dof}.png"), dpi=110)
        plt.close(fig)
    print(f"wrote {outdir}/rao_*.png and {outdir}/rao.nc")


if __name__ == "__main__":
    main(*sys.argv[1:3])
