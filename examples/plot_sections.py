"""Nondimensional 2-D added mass and damping of a few sections by both methods.

    python examples/plot_sections.py [OUT_DIR]      (default out/)

Writes one PNG per section (sections_<name>.png: heave, sway, roll, the levers l_eta and l_w,
Lewis/multipole against close-fit Frank) and sections_overview.png, against
omega^2 B/(2g). Nondimensional as in Vugts (1968): a/(rho A), b/(rho A omega) for heave and
sway, a44/(rho A B^2), b44/(rho A B^2 omega) for roll about O1, levers over the draft T.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seakeep_model.sections import compute_sections  # noqa: E402
from seakeep_model.sections.lewis import fit_lewis  # noqa: E402

RHO, G = 1025.0, 9.81


def lewis_section(beam: float, draft: float, sigma: float) -> SimpleNamespace:
    """A section whose offsets are exactly the Lewis form (so both methods apply)."""
    fit = fit_lewis(beam, draft, sigma)
    y, z = fit.contour(np.linspace(0.0, 0.5 * math.pi, 400))
    z[-1] = 0.0
    keep = np.concatenate([[True], np.diff(z) < 0.0])
    y, z = np.append(y[keep], y[-1]), np.append(np.maximum(z[keep], 0.0), -1.0)
    return SimpleNamespace(beam=beam, draft=draft, area=sigma * beam * draft, y=y, z=z)


def box_section(beam: float, draft: float) -> SimpleNamespace:
    return SimpleNamespace(beam=beam, draft=draft, area=beam * draft,
                           y=np.full(3, beam / 2), z=np.array([draft, 0.0, -1.0]))


SECTIONS = {
    "circle": lewis_section(10.0, 5.0, math.pi / 4),
    "rectangle_like_lewis": lewis_section(12.0, 5.0, 0.92),
    "triangle_like_lewis": lewis_section(10.0, 5.0, 0.6),
    "wide_lewis_H2_s09": lewis_section(16.0, 4.0, 0.9),
    "box_B3T": box_section(15.0, 5.0),
}


def main(argv: list[str]) -> int:
    out = Path(argv[1] if len(argv) > 1 else "out")
    out.mkdir(parents=True, exist_ok=True)
    xi = np.linspace(0.02, 3.0, 120)                    # omega^2 B / 2g
    fig_o, ax_o = plt.subplots(1, 2, figsize=(11, 4))
    for name, sec in SECTIONS.items():
        om = np.sqrt(xi * 2 * G / sec.beam)
        res = {m: compute_sections([sec], om, RHO, G, method=m) for m in ("lewis", "frank")}
        a = sec.area
        scale = {"a33": RHO * a, "b33": RHO * a * om, "a22": RHO * a, "b22": RHO * a * om,
                 "a44": RHO * a * sec.beam**2, "b44": RHO * a * sec.beam**2 * om,
                 "l_eta": sec.draft, "l_w": sec.draft}
        fig, axes = plt.subplots(2, 4, figsize=(16, 7))
        for ax, (key, s) in zip(axes.T.ravel(), scale.items(), strict=True):
            for m, style in (("lewis", "-"), ("frank", "--")):
                ax.plot(xi, getattr(res[m], key)[0] / s, style, label=m)
            ax.set_title(key)
            ax.set_xlabel("omega^2 B / 2g")
            ax.grid(True, alpha=0.3)
        axes[0, 0].legend()
        dev = res["frank"].lewis_deviation[0]
        fig.suptitle(f"{name}: B = {sec.beam} m, T = {sec.draft} m, "
                     f"sigma = {sec.area / (sec.beam * sec.draft):.3f}, "
                     f"Lewis contour off the offsets by {100 * dev:.1f} % of max(B/2, T)")
        fig.tight_layout()
        fig.savefig(out / f"sections_{name}.png", dpi=90)
        plt.close(fig)
        c33 = res["frank"].a33[0] / (RHO * math.pi * sec.beam**2 / 8)
        ax_o[0].plot(xi, c33, label=name)
        ax_o[1].plot(xi, res["frank"].heave_wave_ratio[0], label=name)
    ax_o[0].set_ylabel("C33 = a33 / (rho pi B^2/8)")
    ax_o[1].set_ylabel("heave radiated-wave amplitude ratio")
    for ax in ax_o:
        ax.set_xlabel("omega^2 B / 2g")
        ax.grid(True, alpha=0.3)
        ax.set_ylim(bottom=0.0)
    ax_o[0].set_ylim(0.0, 2.5)
    ax_o[0].legend(fontsize=8)
    fig_o.suptitle("Close-fit (Frank) heave coefficients")
    fig_o.tight_layout()
    fig_o.savefig(out / "sections_overview.png", dpi=90)
    plt.close(fig_o)
    print(f"wrote {len(SECTIONS) + 1} PNG files to {out}/")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
