"""Bode / magnification-factor plots and the fin root locus of a linearised ship (PNG files,
matplotlib Agg backend, never windows).

Files written by `write_plots(lin, directory, ...)`:
    bode_wave_heave.png, bode_wave_pitch.png, bode_wave_roll.png
        wave -> motion RAO (amplitude per unit wave amplitude, phase lead over the wave at the
        origin, deg) against the encounter frequency, one curve per heading (curves that are
        identically zero, e.g. roll in head seas of a symmetric hull, are left out);
    magnification_wave.png
        |rao_j| C_jj / |X_j| of heave, roll and pitch: the motion over its static value under
        the same force amplitude (book eq. 4.8a generalised to the coupled ship);
    bode_fin_roll.png, bode_rudder_yaw.png, bode_rudder_roll.png
        actuator -> motion (rad/rad) by control.bode_plot;
    magnification_fin_roll.png
        |H(i w)| / H(0) of fin -> roll (H(0) = K_fin / C44 for a ship with free drift);
    rootlocus_fin_roll_rate.png
        closed-loop poles of fin.angle = -K (p + T_d p') over K >= 0 (control.root_locus_map),
        zoomed on the motion modes.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np

from seakeep_model.analysis.linearize import LinearModel, OperatingPoint, linearize
from seakeep_model.analysis.transfer import (
    actuator_magnification,
    restoring_diagonal,
    roll_rate_feedback,
    static_gain,
    wave_force,
    wave_rao,
)
from seakeep_model.errors import SeakeepError
from seakeep_model.strip.database import DOF_NAMES

WAVE_DOFS = ("heave", "pitch", "roll")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _phase_deg(h: np.ndarray) -> np.ndarray:
    ph = np.rad2deg(np.angle(h))
    return np.where(ph <= -180.0 + 1e-12, 180.0, ph)


def _title(lin: LinearModel, what: str, note: str = "") -> str:
    ship = lin.model.info.get("database", "ship")
    extra = f" ({note})" if note else ""
    return f"{ship}: {what}, U = {lin.point.speed:g} m/s{extra}"


def wave_plots(model, speed: float, headings: Sequence[float], omega, directory: str,
               g: float = 9.81, depth: float = np.inf) -> list[str]:
    """Wave -> heave/pitch/roll Bode plots and the wave magnification plot; returns paths."""
    plt = _pyplot()
    lins = [linearize(model, OperatingPoint(speed=speed, heading_deg=mu)) for mu in headings]
    data = []
    for lin in lins:
        rao, we = wave_rao(lin, omega, g=g, depth=depth)
        x = wave_force(lin, omega)
        data.append((lin.point.heading_deg, rao, we, x))
    c = restoring_diagonal(lins[0])
    paths = []
    for dof in WAVE_DOFS:
        j = DOF_NAMES.index(dof)
        unit = "m/m" if j < 3 else "rad/m"
        fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
        drawn = 0
        top = max(np.max(np.abs(rao[:, j])) for _mu, rao, _we, _x in data)
        for mu, rao, we, _x in data:
            if np.max(np.abs(rao[:, j])) <= 1e-9 * top:  # zero up to round-off
                continue
            order = np.argsort(we)
            ax1.semilogy(we[order], np.abs(rao[order, j]), label=f"mu = {mu:g} deg")
            ax2.plot(we[order], _phase_deg(rao[order, j]), ".-", ms=3)
            drawn += 1
        ax1.set_ylabel(f"|{dof}| / wave amplitude ({unit})")
        ax1.grid(True, which="both", alpha=0.3)
        if drawn:
            ax1.legend(fontsize=8)
        ax2.set_ylabel("phase lead over wave (deg)")
        ax2.set_ylim(-180, 180)
        ax2.set_yticks(range(-180, 181, 90))
        ax2.set_xlabel("encounter frequency (rad/s)")
        ax2.grid(True, alpha=0.3)
        fig.suptitle(_title(lins[0], f"wave -> {dof} (linear model)"))
        path = os.path.join(directory, f"bode_wave_{dof}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    fig, axes = plt.subplots(len(WAVE_DOFS), 1, sharex=True, figsize=(7, 8))
    for ax, dof in zip(axes, WAVE_DOFS, strict=True):
        j = DOF_NAMES.index(dof)
        top = max(np.max(np.abs(rao[:, j])) for _mu, rao, _we, _x in data)
        for mu, rao, we, x in data:
            if np.max(np.abs(rao[:, j])) <= 1e-9 * top or c[j] <= 0:
                continue
            with np.errstate(divide="ignore", invalid="ignore"):
                mag = np.abs(rao[:, j]) * c[j] / np.abs(x[:, j])
            order = np.argsort(we)
            ax.plot(we[order], mag[order], label=f"mu = {mu:g} deg")
        ax.set_ylabel(f"{dof} magnification")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("encounter frequency (rad/s)")
    fig.suptitle(_title(lins[0], "magnification factor |x| C / |F|"))
    path = os.path.join(directory, "magnification_wave.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    paths.append(path)
    return paths


def actuator_plots(lin: LinearModel, omega, directory: str, note: str = "",
                   derivative_time: float = 0.0, gains=None) -> list[str]:
    """Actuator Bode plots, fin magnification and the fin root locus; returns paths."""
    import control

    plt = _pyplot()
    if lin.point.speed == 0.0:
        raise SeakeepError("actuator transfer functions at zero speed are zero (lift ~ U^2): "
                           "give a speed > 0")
    paths = []
    for inp, out, name in (("fin.angle", "motion.roll", "fin_roll"),
                           ("rudder.angle", "motion.yaw", "rudder_yaw"),
                           ("rudder.angle", "motion.roll", "rudder_roll")):
        sys = lin.subsystem([inp], [out])
        resp = control.frequency_response(sys, np.asarray(omega, dtype=float))
        cp = control.bode_plot(resp, dB=False, deg=True, title="")
        cp.figure.suptitle(_title(lin, f"{inp} -> {out} (rad/rad)", note), fontsize=9)
        path = os.path.join(directory, f"bode_{name}.png")
        cp.figure.savefig(path, dpi=110)
        plt.close(cp.figure)
        paths.append(path)
    dc = static_gain(lin, ["fin.angle"], ["motion.roll"])[0, 0]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(omega, actuator_magnification(lin, "fin.angle", "motion.roll", omega))
    ax.set_xlabel("frequency (rad/s)")
    ax.set_ylabel("|H(i w)| / H(0)")
    ax.grid(True, alpha=0.3)
    ax.set_title(_title(lin, f"fin -> roll magnification, H(0) = {dc:.3g} rad/rad", note),
                 fontsize=9)
    path = os.path.join(directory, "magnification_fin_roll.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    paths.append(path)
    paths.append(root_locus_plot(lin, directory, note, derivative_time, gains))
    return paths


def root_locus_plot(lin: LinearModel, directory: str, note: str = "",
                    derivative_time: float = 0.0, gains=None) -> str:
    """Root locus of the roll-rate fin feedback (control.root_locus_map); returns the path."""
    import control

    from seakeep_model.analysis.eigen import modes, ship_mode

    plt = _pyplot()
    ol = roll_rate_feedback(lin, derivative_time)
    roll = ship_mode(modes(lin), "roll")
    if gains is None:
        # up to twice the gain that alone makes the 1-DOF roll critically damped:
        # K K_fin = 2 C44 / wn, i.e. K = 2 / (wn H(0)) with H(0) = K_fin / C44
        wn = roll.natural_frequency if roll else 1.0
        dc = abs(static_gain(lin, ["fin.angle"], ["motion.roll"])[0, 0])
        k_top = 4.0 / max(wn * dc, 1e-12)
        gains = np.concatenate([[0.0], np.geomspace(1e-3 * k_top, k_top, 120)])
    rl = control.root_locus_map(ol, np.asarray(gains, dtype=float))
    fig, ax = plt.subplots(figsize=(7, 6))
    loci = rl.loci  # (K, n): the ordering of poles within a row is not continuous -> points
    kk = np.broadcast_to(np.asarray(gains, dtype=float)[:, None], loci.shape)
    sc = ax.scatter(loci.real.ravel(), loci.imag.ravel(), c=np.log10(np.maximum(kk.ravel(),
                    gains[1] if len(gains) > 1 else 1.0)), s=3, cmap="viridis")
    fig.colorbar(sc, ax=ax, label="log10 K (s)")
    ax.plot(np.real(rl.poles), np.imag(rl.poles), "x", color="C3", label="open-loop poles")
    if roll is not None:
        span = 2.0 * roll.natural_frequency
        ax.set_xlim(-span, 0.25 * span)
        ax.set_ylim(-0.1 * span, span)
    ax.axvline(0.0, color="k", lw=0.6)
    ax.set_xlabel("Re (1/s)")
    ax.set_ylabel("Im (rad/s)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    law = "-K p" if derivative_time == 0 else f"-K (p + {derivative_time:g} p')"
    ax.set_title(_title(lin, f"root locus, fin = {law}", note), fontsize=9)
    path = os.path.join(directory, "rootlocus_fin_roll_rate.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_plots(model, speed: float, directory: str, headings: Sequence[float] = (180.0, 135.0,
                                                                                  90.0),
                omega=None, g: float = 9.81, depth: float = np.inf, note: str = "",
                derivative_time: float = 0.0) -> list[str]:
    """Every plot of the module docstring for `model` at `speed` into `directory`."""
    os.makedirs(directory, exist_ok=True)
    if omega is None:
        # fine grid: H(i we) is exact at any frequency, X is interpolated linearly between
        # the table's frequencies as the runtime does; resolves lightly damped roll peaks
        table = np.asarray(model.excitation.omega, dtype=float)
        omega = np.linspace(table[0], table[-1], 400)
    w_wave = np.asarray(omega, dtype=float)
    paths = wave_plots(model, speed, headings, w_wave, directory, g, depth)
    if speed > 0:
        lin = linearize(model, OperatingPoint(speed=speed))
        w_act = np.geomspace(0.05, 5.0, 300)
        paths += actuator_plots(lin, w_act, directory, note, derivative_time)
    return paths
