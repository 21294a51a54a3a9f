"""Polar plots of an OperabilityResult: operability and limiting Hs over heading, per speed.

Headings are drawn as the DESIGN's mu, at the side the waves come FROM, bow up: 180 deg
(head seas) at the top, 0 (following) at the bottom, 90 (waves travelling to starboard,
so coming from port) on the left. Results for headings in [0, 180] are mirrored to
[180, 360] (a ship symmetric about its centre plane).
"""

from __future__ import annotations

import os

import numpy as np

from seakeep_model.operability.result import OperabilityResult


def _closed_circle(headings: np.ndarray, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Angles (rad) and values around the full circle, mirrored if within [0, 180]."""
    h = np.asarray(headings, dtype=float)
    order = np.argsort(h)
    h, v = h[order], np.asarray(values)[order]
    if np.all((h >= 0) & (h <= 180)):
        m = h[::-1] if h[-1] < 180 else h[-2::-1]
        mv = v[::-1] if h[-1] < 180 else v[-2::-1]
        h = np.concatenate([h, 360.0 - m])
        v = np.concatenate([v, mv])
    return np.deg2rad(np.append(h, h[0] + 360.0)), np.append(v, v[0])


def _axes(fig, position=111):
    ax = fig.add_subplot(position, projection="polar")
    ax.set_theta_zero_location("S")      # mu = 0 (following seas) at the bottom
    ax.set_theta_direction(-1)
    return ax


def plot_operability_polar(res: OperabilityResult, path: str) -> str:
    """Operability (%) against heading, one line per speed; returns the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(6.5, 6.5))
    ax = _axes(fig)
    for i, u in enumerate(res.speeds):
        th, v = _closed_circle(res.headings, res.operability[i])
        ax.plot(th, v, marker="o", ms=3, label=f"U = {u:.3g} m/s "
                f"({res.operability_by_speed[i]:.1f} % all headings)")
    ax.set_ylim(0, 100)
    ax.set_title(f"{res.hull}: operability (%)\n{res.criteria.name}; {res.scatter.name}",
                 fontsize=9)
    ax.legend(loc="lower left", bbox_to_anchor=(-0.1, -0.15), fontsize=8)
    fig.text(0.98, 0.02, "mu = 180 deg: head seas (top)", ha="right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_limiting_hs_polar(res: OperabilityResult, path: str, speed_index: int) -> str:
    """Limiting Hs (m) against heading at one speed, one line per Tp; returns the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(6.5, 6.5))
    ax = _axes(fig)
    lim = res.limiting_hs[speed_index]                      # (H, T)
    top = float(res.scatter.hs.max()) * 1.1
    cmap = plt.get_cmap("viridis")
    nt = len(res.scatter.tp)
    for k, tp in enumerate(res.scatter.tp):
        th, v = _closed_circle(res.headings, np.minimum(lim[:, k], top))
        ax.plot(th, v, color=cmap(k / max(nt - 1, 1)), lw=1.2, label=f"Tp = {tp:g} s")
    ax.set_ylim(0, top)
    ax.set_title(f"{res.hull}: limiting Hs (m), U = {res.speeds[speed_index]:.3g} m/s\n"
                 f"{res.criteria.name}", fontsize=9)
    ax.legend(loc="center left", bbox_to_anchor=(1.05, 0.5), fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_plots(res: OperabilityResult, directory: str) -> list[str]:
    """operability_polar.png and limiting_hs_polar_<i>.png (one per speed) in `directory`."""
    os.makedirs(directory, exist_ok=True)
    paths = [plot_operability_polar(res, os.path.join(directory, "operability_polar.png"))]
    for i in range(len(res.speeds)):
        paths.append(plot_limiting_hs_polar(
            res, os.path.join(directory, f"limiting_hs_polar_speed{i}.png"), i))
    return paths
