"""Plot wave spectra and an encounter spectrum to PNG files.

    python examples/plot_spectra.py [OUT_DIR] [--hs 4] [--tp 10] [--speed 8]

Writes OUT_DIR/spectra.png (Pierson-Moskowitz = ITTC for the same Hs and Tp, and JONSWAP for
gamma = 1, 2, 3.3, 5, 7, with m0 = Hs^2/16 in the legend) and OUT_DIR/encounter_spectra.png
(the JONSWAP 3.3 sea seen by a ship at --speed in head, beam, bow-quartering and following
seas; following seas fold at w_e,max = g / (4 U cos mu), where S_e is infinite but integrable).
Default OUT_DIR: out/.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep_model.waves import (  # noqa: E402
    encounter_spectrum,
    max_encounter_frequency,
    pierson_moskowitz,
    sea_state_statistics,
    spectrum_function,
)


def plot_spectra(out: Path, hs: float, tp: float) -> Path:
    w = np.linspace(0.05, 2.5, 1500)
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(w, pierson_moskowitz(w, hs, tp), "k", lw=2, label="Pierson-Moskowitz = ITTC")
    for gamma in (2.0, 3.3, 5.0, 7.0):
        m0 = sea_state_statistics("jonswap", hs, tp, gamma).m0
        ax.plot(w, spectrum_function("jonswap", hs, tp, gamma)(w),
                label=f"JONSWAP gamma = {gamma:g} (m0 = {m0:.4f} m^2)")
    ax.axvline(2 * math.pi / tp, color="0.6", ls=":", lw=1)
    ax.set_xlabel("wave frequency omega (rad/s)")
    ax.set_ylabel("S(omega) (m^2 s/rad)")
    ax.set_title(f"Wave spectra, Hs = {hs:g} m, Tp = {tp:g} s (Hs^2/16 = {hs * hs / 16:.4f} m^2)")
    ax.grid(alpha=0.3)
    ax.legend()
    path = out / "spectra.png"
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_encounter(out: Path, hs: float, tp: float, speed: float) -> Path:
    spec = spectrum_function("jonswap", hs, tp, 3.3)
    we = np.linspace(0.02, 3.0, 1200)
    fig, ax = plt.subplots(figsize=(8, 5))
    w = np.linspace(0.02, 3.0, 1200)
    for heading in (180.0, 135.0, 90.0, 30.0):
        se = encounter_spectrum(we, spec, speed, heading)
        ax.plot(we, se, label=f"mu = {heading:g} deg")
        fold = max_encounter_frequency(speed, heading)
        if math.isfinite(fold) and fold > 0:
            ax.axvline(fold, color="0.5", ls="--", lw=1)
            ax.text(fold, 0.0, " fold", rotation=90, va="bottom", fontsize=8)
    ax.plot(w, spec(w), "k:", lw=2, label="sea S(omega) (= beam seas, = zero speed)")
    ax.set_ylim(0, 2.5 * float(np.max(spec(w))))
    ax.set_xlabel("encounter frequency |omega_e| (rad/s)")
    ax.set_ylabel("S_e(omega_e) (m^2 s/rad)")
    ax.set_title(f"Encounter spectra, JONSWAP 3.3, Hs = {hs:g} m, Tp = {tp:g} s, "
                 f"U = {speed:g} m/s")
    ax.grid(alpha=0.3)
    ax.legend()
    path = out / "encounter_spectra.png"
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", nargs="?", default="out", help="output folder (default out/)")
    parser.add_argument("--hs", type=float, default=4.0, help="significant height, m")
    parser.add_argument("--tp", type=float, default=10.0, help="peak period, s")
    parser.add_argument("--speed", type=float, default=8.0, help="ship speed, m/s")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for path in (plot_spectra(out, args.hs, args.tp),
                 plot_encounter(out, args.hs, args.tp, args.speed)):
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
