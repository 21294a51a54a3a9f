"""Magnification factor and phase lag of the 1-DOF oscillator against the tuning factor.

    python examples/plot_magnification.py [OUT_DIR]      (default: out/)

Writes magnification.png and phase_lag.png (book Figs. 4.3 and 4.36): mu(Lambda) and
eps(Lambda) for several damping factors kappa, with the peaks at Lambda = sqrt(1 - 2 kappa^2)
marked. Phase by atan2 (0..180 deg lag of the motion behind the force).
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep_model.motion.oscillator import (  # noqa: E402
    magnification,
    peak_magnification,
    peak_tuning,
    phase_lag_deg,
)

DAMPING_FACTORS = (0.05, 0.1, 0.2, 0.3, 0.5, 0.707, 1.0)


def main(argv: list[str]) -> int:
    out = Path(argv[1]) if len(argv) > 1 else Path("out")
    out.mkdir(parents=True, exist_ok=True)
    tuning = np.linspace(0.0, 3.0, 1201)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for kappa in DAMPING_FACTORS:
        (line,) = ax.plot(tuning, magnification(tuning, kappa), label=f"kappa = {kappa:g}")
        if kappa < 1 / np.sqrt(2):
            ax.plot(peak_tuning(kappa), peak_magnification(kappa), "o", color=line.get_color())
    ax.set(xlabel="tuning factor Lambda = omega_e / omega_n", ylabel="magnification factor mu",
           ylim=(0, 10.5), xlim=(0, 3), title="Magnification of a damped 1-DOF oscillator")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "magnification.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for kappa in DAMPING_FACTORS:
        ax.plot(tuning, phase_lag_deg(tuning, kappa), label=f"kappa = {kappa:g}")
    ax.set(xlabel="tuning factor Lambda = omega_e / omega_n",
           ylabel="phase lag of motion behind force (deg)", ylim=(0, 180), xlim=(0, 3),
           yticks=range(0, 181, 30), title="Phase lag (atan2): 90 deg at resonance")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "phase_lag.png", dpi=120)
    plt.close(fig)
    print(f"wrote {out / 'magnification.png'} and {out / 'phase_lag.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
