"""Parametric-roll stability map of a flared hull in head seas, by Floquet analysis.

    python examples/parametric_roll_map.py [OUT_DIR] [--quick]     (default: out/)

The hull: 100 m, flared chined sections (the hull of tests/test_nonlinear_roll.py: waterline
half-breadth 6 (1 - 0.9 (2x/L)^2) m, half of it at the keel, 1.4 times it at the deck 4 m up,
draft 5 m, G 1 m below the waterline: GM 0.98 m, roll natural frequency 0.646 rad/s, decay
extinction a = 0.04, b = 0.2 1/rad). Head seas of wave length = ship length (w = 0.785
rad/s); the ratio w_e / w_roll from 1.4 to 2.6 is set by the ship speed (1.9 to 14 m/s,
`parametric_roll_map(vary="speed")`), wave amplitudes 0.25 to 1.5 m. At each point the upright
heave-pitch periodic orbit of the nonlinear model (seakeep_model.motion.nonlinear) is found by
Newton shooting and the largest Floquet multiplier |mu| of roll is plotted (|mu| > 1:
parametric roll; contour |mu| = 1 in black). Dashed: the damped-Mathieu estimate of the same
boundary, (h/4)^2 - (eps/2)^2 = zeta^2 about the orbit's mean GM: eps = w_e / w_roll' - 2
with w_roll' = w_roll sqrt(GM_mean / GM0), h = half the peak-to-peak GM variation along the
orbit over GM_mean (a sinusoidal GM). Right: h, and GM_mean / GM0 as contours.
Writes parametric_roll_map.png and .nc. 13 x 6 points, 2-4 s each (about 4 to 10 minutes:
588 s on the shared 2-core machine; --quick: a 5 x 3 grid, about a minute). Points where
Newton fails (x: at 1.5 m near the heave resonance, w_e ~ 2 w_roll, where the motions are
largest) are left blank.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep_model.analysis.floquet import parametric_roll_map  # noqa: E402
from seakeep_model.hull import loads_hull  # noqa: E402
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear  # noqa: E402


def flared_hull_toml(length: float = 100.0, draft: float = 5.0, free: float = 4.0) -> str:
    """The flared-section hull file (21 offset stations)."""
    stations = []
    for x in np.linspace(-length / 2, length / 2, 21):
        y = 6.0 * (1 - 0.9 * (2 * x / length) ** 2)
        stations.append(f"[[geometry.stations]]\nx = {x}\npoints = [[{0.5 * y:.6f}, {draft}], "
                        f"[{y:.6f}, 0.0], [{1.4 * y:.6f}, {-free}]]")
    return ('[ship]\nname = "flared"\n[geometry]\nkind = "offsets"\n' + "\n".join(stations)
            + "\n[mass]\ncog = [0.0, 0.0, 1.0]\ngyradius = [4.5, 25.0, 25.0]\n"
            + "[roll_damping]\nextinction_a = 0.04\nextinction_b = 0.2\n")


def main(argv: list[str]) -> int:
    args = [a for a in argv[1:] if not a.startswith("--")]
    quick = "--quick" in argv
    out = Path(args[0] if args else "out")
    out.mkdir(parents=True, exist_ok=True)
    hull = loads_hull(flared_hull_toml())
    nl = build_nonlinear(hull, NonlinearOptions(sections_method="lewis", n_coarse=10))
    ratios = np.linspace(1.4, 2.6, 5 if quick else 13)
    amps = np.array([0.5, 1.0, 1.5]) if quick else np.arange(0.25, 1.51, 0.25)
    t0 = time.perf_counter()
    ds = parametric_roll_map(nl.model, ratios, amps, vary="speed", heading_deg=180.0,
                             n_steps=32)
    elapsed = time.perf_counter() - t0
    ds.drop_vars("unstable").to_netcdf(out / "parametric_roll_map.nc")

    gm0 = float(nl.info["gm0"])
    zeta = float(ds.attrs["roll_damping_ratio"])
    # Mathieu estimate about the mean GM of the orbit (the roll frequency it implies)
    gm_mean = ds.gm_mean.values
    h = ds.gm_range.values / (2 * gm_mean)
    eps = ratios[None, :] * np.sqrt(gm0 / gm_mean) - 2.0
    mathieu = (h / 4) ** 2 - (eps / 2) ** 2 - zeta**2
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8), constrained_layout=True)
    mesh = ax.pcolormesh(ratios, amps, ds.max_multiplier.values, shading="nearest",
                         cmap="RdBu_r", vmin=0.6, vmax=1.4)
    fig.colorbar(mesh, ax=ax, label="largest roll Floquet multiplier |mu|")
    ax.contour(ratios, amps, ds.max_multiplier.values, levels=[1.0], colors="k",
               linewidths=2)
    ax.contour(ratios, amps, mathieu, levels=[0.0], colors="k", linestyles="--",
               linewidths=1)
    for j in range(len(ratios)):
        for i in range(len(amps)):
            if np.isnan(ds.max_multiplier.values[i, j]):
                ax.plot(ratios[j], amps[i], "kx")
    slope, icpt = np.polyfit(ratios, ds.speed.values, 1)     # U is linear in w_e
    top = ax.secondary_xaxis("top", functions=(lambda r: slope * r + icpt,
                                               lambda u: (u - icpt) / slope))
    top.set_xlabel("ship speed (m/s)")
    ax.set_xlabel("encounter frequency / roll natural frequency  w_e / w_roll")
    ax.set_ylabel("wave amplitude (m)")
    ax.set_title(f"{hull.name}: head seas, lambda = L; solid |mu| = 1 (Floquet), "
                 "dashed: Mathieu estimate", fontsize=9)
    mesh2 = bx.pcolormesh(ratios, amps, h, shading="nearest", cmap="viridis")
    fig.colorbar(mesh2, ax=bx, label="GM variation h = (GM_max - GM_min) / (2 GM_mean)")
    cs = bx.contour(ratios, amps, gm_mean / gm0, colors="w", linewidths=1)
    bx.clabel(cs, fmt="GM_mean/GM0 %.2f", fontsize=7)
    bx.set_xlabel("w_e / w_roll")
    bx.set_ylabel("wave amplitude (m)")
    bx.set_title("GM modulation along the upright orbit", fontsize=9)
    path = out / "parametric_roll_map.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)

    print(f"roll natural frequency {nl.info['roll_natural_frequency']:.4f} rad/s, GM0 "
          f"{gm0:.3f} m, roll damping {zeta:.4f} of critical; {ds.ratio.size} x "
          f"{ds.amplitude.size} points in {elapsed:.0f} s")
    print("max |mu| (rows: amplitude m, columns: w_e / w_roll)")
    print("  a \\ r " + " ".join(f"{r:6.2f}" for r in ratios))
    for i, a in enumerate(amps):
        print(f"  {a:5.2f} " + " ".join(f"{v:6.3f}" for v in ds.max_multiplier.values[i]))
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
