"""Roll-fin stabiliser: designed on the linear model, verified in closed loop with the FMU.

Ship: the built-in Wigley hull (100 m) at 6 m/s with its NOMINAL fins (the hull file has no
[fins]; seakeep_model.analysis.hull_model: a pair of 5 m^2 fins, CL_alpha 3 /rad, lever B/2,
limit 25 deg), the weak horizontal spring on with the FMU's defaults (build_fmu.hull:
model.spring.period_s 300 s, damping ratio 0.1; the linear sway-yaw model is directionally
unstable at speed without it; a stiffer 60 s / 0.7 spring would halve the resonant roll
through the sway-roll coupling and flatter the ship without fins).

Design (python-control, on seakeep_model.analysis.linearize at 6 m/s, all 6 DOFs coupled):
    fin.angle = -(K_p p + K_phi phi)     (p roll rate rad/s, phi roll angle rad)
  * K_p: the smallest roll-rate gain that moves the roll pole to a damping ratio of
    ZETA_TARGET on its root locus (analysis.gain_for_roll_damping);
  * K_phi = PHI_SHARE K_p w_roll: "a little roll angle" (PHI_SHARE of the rate term at the
    roll frequency; it stiffens roll slightly and adds low-frequency authority);
  * the loop L(s) = K_p G_p(s) + K_phi G_phi(s) (G = fin.angle -> p, phi, the loop broken at
    the fin) gives the gain and phase margins by control.margin; the controller runs at
    CONTROL_PERIOD with a zero-order hold, whose half-period delay costs w_c T/2 of phase
    margin (reported beside it).
Verification: a 20-minute irregular sea (the FMU's internal JONSWAP sea: sea.spectrum = 1,
Hs, Tp near the roll resonance, short-crested beam sea mu = 90 deg), the controller in Python
driving the FMI 2 Co-Simulation FMU through FMPy's low-level API (fin.angle set every
CONTROL_PERIOD from the measured velocity.roll and motion.roll, clipped at the fin limit),
the same seed with fins and without. Reported: significant roll amplitude 2 sigma (and the
double amplitude 4 sigma), the fin angle's statistics and the share of time at the limit, a
PNG, beside the linear prediction of the significant roll in the same wave components
(open and closed loop, no saturation). If libcosimpy is installed the same loop runs in the
Open Simulation Platform (libcosim) too: the controller reads the FMU through a last-value
observer and writes fin.angle through an override manipulator, stepping the execution one
step at a time.

Run:  .venv/bin/python examples/roll_fin_stabiliser.py [--minutes 20] [--out out/]
      [--direction 90]   (60: stern-quartering seas; the design does not depend on it)
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import control
import numpy as np

from build_fmu.hull import FMU_SPRING_DAMPING_RATIO, FMU_SPRING_PERIOD_S

HULL = "wigley"
SPEED = 6.0               # m/s (Fn 0.19)
SPRING = {"model.spring.period_s": FMU_SPRING_PERIOD_S,
          "model.spring.damping_ratio": FMU_SPRING_DAMPING_RATIO}
ZETA_TARGET = 0.35        # closed-loop roll damping ratio of the design
PHI_SHARE = 0.2           # K_phi = PHI_SHARE K_p w_roll
CONTROL_PERIOD = 0.1      # s: controller sample period = communication step
SEA = {"sea.spectrum": 1, "sea.Hs": 2.0, "sea.Tp": 8.5, "sea.gamma": 3.3,
       "sea.direction": 90.0, "sea.spreading": 10.0, "sea.components": 100, "sea.seed": 7}
TRANSIENT = 60.0          # s discarded before the statistics (start-up of the response)


@dataclass(frozen=True)
class Design:
    """The controller fin.angle = -(k_p p + k_phi phi) and what the linear model says of it."""

    k_p: float                  # rad per rad/s
    k_phi: float                # rad per rad
    max_angle: float            # rad, the fin limit
    open_loop_zeta: float       # roll mode damping ratio without fins
    closed_loop_zeta: float     # with the controller (continuous, no saturation)
    roll_frequency: float       # rad/s, open-loop roll natural frequency
    gain_margin: float          # (factor; inf if the loop never crosses -180 deg)
    phase_margin_deg: float     # continuous loop
    crossover: float            # rad/s, gain crossover of the loop
    hold_phase_loss_deg: float  # phase lost to the zero-order hold, w_c T/2


def linear_model(hm):
    from seakeep_model.analysis import OperatingPoint, linearize

    point = OperatingPoint(speed=SPEED, heading_deg=SEA["sea.direction"],
                           parameters=SPRING)
    return linearize(hm.model, point)


def closed_loop(lin, k_p: float, k_phi: float):
    """The LinearModel with fin.angle = -(k_p p + k_phi phi) closed on the full model (p and
    phi are states, so the measurement has no feed-through; no saturation)."""
    sys = lin.sys
    k_row = np.array([[k_p, k_phi]])
    c_meas = sys.C[[lin.output_index("velocity.roll"), lin.output_index("motion.roll")], :]
    b_fin = sys.B[:, [lin.input_index("fin.angle")]]
    d_fin = sys.D[:, [lin.input_index("fin.angle")]]
    closed = control.ss(sys.A - b_fin @ k_row @ c_meas, sys.B, sys.C - d_fin @ k_row @ c_meas,
                        sys.D, states=list(sys.state_labels), inputs=list(sys.input_labels),
                        outputs=list(sys.output_labels))
    return dataclasses.replace(lin, sys=closed)


def predicted_roll_sigma(lin) -> float:
    """Standard deviation of roll (rad) of the linear model `lin` in the FMU's sea: the same
    wave components (waves.synthesize_components with the sea.* parameters, which the FMU's C
    synthesis reproduces), sigma^2 = sum a_i^2 |RAO_roll(w_i, mu_i)|^2 / 2."""
    from seakeep_model.analysis import wave_rao
    from seakeep_model.waves import synthesize_components

    comps = synthesize_components(spectrum="jonswap", hs=SEA["sea.Hs"], tp=SEA["sea.Tp"],
                                  gamma=SEA["sea.gamma"], direction_deg=SEA["sea.direction"],
                                  spreading=SEA["sea.spreading"], n=SEA["sea.components"],
                                  seed=SEA["sea.seed"])
    var = 0.0
    for mu in np.unique(comps.heading_deg):
        sel = comps.heading_deg == mu
        rao, _ = wave_rao(lin, comps.omega[sel], float(mu), outputs=["motion.roll"])
        var += 0.5 * float(np.sum(comps.amplitude[sel] ** 2 * np.abs(rao[:, 0]) ** 2))
    return math.sqrt(var)


def design(lin) -> Design:
    """K_p by root locus to ZETA_TARGET, K_phi = PHI_SHARE K_p w_roll, margins of the loop."""
    from seakeep_model.analysis import gain_for_roll_damping, modes, ship_mode

    roll = ship_mode(modes(lin), "roll")
    k_p = gain_for_roll_damping(lin, ZETA_TARGET)
    k_phi = PHI_SHARE * k_p * roll.natural_frequency
    g = lin.subsystem(["fin.angle"], ["velocity.roll", "motion.roll"])
    loop = control.ss(g.A, g.B, np.array([[k_p, k_phi]]) @ g.C, np.array([[k_p, k_phi]]) @ g.D)
    gm, pm, _wg, wc = control.margin(loop)
    closed_lin = closed_loop(lin, k_p, k_phi)
    roll_cl = ship_mode(modes(closed_lin), "roll")
    max_angle = float(lin.p[lin.model.index("parameters", "fin.max_angle")])
    return Design(k_p=k_p, k_phi=k_phi, max_angle=max_angle,
                  open_loop_zeta=roll.damping_ratio, closed_loop_zeta=roll_cl.damping_ratio,
                  roll_frequency=roll.natural_frequency, gain_margin=float(gm),
                  phase_margin_deg=float(pm), crossover=float(wc),
                  hold_phase_loss_deg=math.degrees(wc * CONTROL_PERIOD / 2))


def build(hm, directory: Path) -> Path:
    from build_fmu import build_fmu

    return build_fmu(hm.model, directory / "wigley_fins.fmu", 2, max_step=0.05)


@dataclass
class Run:
    t: np.ndarray
    roll: np.ndarray       # rad
    fin: np.ndarray        # rad, the commanded (clipped) fin angle
    wall: float            # s of wall-clock time


def _fin_command(d: Design | None, p: float, phi: float) -> float:
    if d is None:
        return 0.0
    return float(np.clip(-(d.k_p * p + d.k_phi * phi), -d.max_angle, d.max_angle))


def simulate_fmpy(fmu_path: Path, d: Design | None, duration: float) -> Run:
    """The closed loop with FMPy's FMI 2 Co-Simulation API (d None: fins held at 0)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    types = {v.name: v.type for v in md.modelVariables}
    unzipped = extract(str(fmu_path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="ship")
    t0 = time.perf_counter()
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        for name, value in {**SEA, **SPRING,
                            "ship.speed": SPEED}.items():
            if types[name] == "Integer":
                fmu.setInteger([vr[name]], [int(value)])
            else:
                fmu.setReal([vr[name]], [float(value)])
        fmu.exitInitializationMode()
        n = int(round(duration / CONTROL_PERIOD))
        ts, roll, fin = np.zeros(n + 1), np.zeros(n + 1), np.zeros(n + 1)
        meas = [vr["velocity.roll"], vr["motion.roll"]]
        fin_vr = [vr["fin.angle"]]
        t = 0.0
        for k in range(n + 1):
            p, phi = fmu.getReal(meas)
            delta = _fin_command(d, p, phi)
            ts[k], roll[k], fin[k] = t, phi, delta
            if k == n:
                break
            fmu.setReal(fin_vr, [delta])
            fmu.doStep(t, CONTROL_PERIOD)
            t = (k + 1) * CONTROL_PERIOD
        fmu.terminate()
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)
    return Run(ts, roll, fin, time.perf_counter() - t0)


def simulate_osp(fmu_path: Path, d: Design | None, duration: float) -> Run:
    """The same loop in libcosim (libcosimpy): a last-value observer reads the roll, an
    override manipulator sets fin.angle, the execution is stepped one step at a time."""
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    md = read_model_description(str(fmu_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    types = {v.name: v.type for v in md.modelVariables}
    t0 = time.perf_counter()
    ex = CosimExecution.from_step_size(step_size=int(round(CONTROL_PERIOD * 1e9)))
    ship = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="ship"))
    for name, value in {**SEA, **SPRING,
                        "ship.speed": SPEED}.items():
        if types[name] == "Integer":
            ex.integer_initial_value(ship, vr[name], int(value))
        else:
            ex.real_initial_value(ship, vr[name], float(value))
    observer = CosimObserver.create_last_value()
    manipulator = CosimManipulator.create_override()
    ex.add_observer(observer)
    ex.add_manipulator(manipulator)
    n = int(round(duration / CONTROL_PERIOD))
    ts, roll, fin = np.zeros(n + 1), np.zeros(n + 1), np.zeros(n + 1)
    meas = [vr["velocity.roll"], vr["motion.roll"]]
    ex.step()    # initialises the execution and takes the first step (fins at 0)
    for k in range(n + 1):
        p, phi = observer.last_real_values(ship, meas)
        delta = _fin_command(d, p, phi)
        ts[k], roll[k], fin[k] = (k + 1) * CONTROL_PERIOD, phi, delta
        if k == n:
            break
        manipulator.slave_real_values(ship, [vr["fin.angle"]], [delta])
        ex.step()
    return Run(ts, roll, fin, time.perf_counter() - t0)


def statistics(run: Run, d: Design) -> dict[str, float]:
    """Significant roll amplitude 2 sigma (deg), fin rms/max (deg), share of time at the
    limit, after the start-up transient."""
    keep = run.t >= TRANSIENT
    roll, fin = run.roll[keep], run.fin[keep]
    sigma = float(np.std(roll))
    return {"roll_significant_deg": math.degrees(2 * sigma),
            "roll_significant_double_deg": math.degrees(4 * sigma),
            "roll_max_deg": math.degrees(float(np.max(np.abs(roll)))),
            "fin_rms_deg": math.degrees(float(np.sqrt(np.mean(fin**2)))),
            "fin_max_deg": math.degrees(float(np.max(np.abs(fin)))),
            "fin_saturated_share": float(np.mean(np.abs(fin) >= d.max_angle * (1 - 1e-12)))}


def plot(free: Run, fins: Run, d: Design, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(10, 6))
    ax1.plot(free.t, np.degrees(free.roll), lw=0.7, label="fins at 0")
    ax1.plot(fins.t, np.degrees(fins.roll), lw=0.7, label="fins on")
    ax1.set_ylabel("roll (deg, + stbd down)")
    ax1.legend(loc="upper right")
    ax1.set_title(f"{HULL} at {SPEED:g} m/s, JONSWAP Hs {SEA['sea.Hs']:g} m Tp "
                  f"{SEA['sea.Tp']:g} s, mu {SEA['sea.direction']:g} deg, s = "
                  f"{SEA['sea.spreading']:g}; fin = -({d.k_p:.3g} p + {d.k_phi:.3g} phi)")
    ax2.plot(fins.t, np.degrees(fins.fin), lw=0.7, color="C1")
    for s in (1, -1):
        ax2.axhline(s * math.degrees(d.max_angle), color="k", ls="--", lw=0.7)
    ax2.set_ylabel("fin angle (deg)")
    ax2.set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=20.0)
    parser.add_argument("--out", type=Path, default=Path("out"))
    parser.add_argument("--direction", type=float, default=SEA["sea.direction"],
                        help="mean wave heading mu, deg (90 beam, 60 stern-quartering seas)")
    args = parser.parse_args(argv)
    SEA["sea.direction"] = args.direction
    from seakeep_model.analysis import cached_hull_model

    args.out.mkdir(parents=True, exist_ok=True)
    hm = cached_hull_model(HULL)
    lin = linear_model(hm)
    d = design(lin)
    sigma_free = predicted_roll_sigma(lin)
    sigma_fins = predicted_roll_sigma(closed_loop(lin, d.k_p, d.k_phi))
    print(f"design at {SPEED:g} m/s (nominal fins: {hm.nominal_fins}): K_p = {d.k_p:.4g} s, "
          f"K_phi = {d.k_phi:.4g}; roll w_n = {d.roll_frequency:.3f} rad/s, damping ratio "
          f"{d.open_loop_zeta:.3f} -> {d.closed_loop_zeta:.3f}")
    print(f"loop margins: gain {d.gain_margin:.3g} ({20 * math.log10(d.gain_margin):.1f} dB)"
          if math.isfinite(d.gain_margin) else "loop margins: gain infinite")
    print(f"  phase {d.phase_margin_deg:.1f} deg at {d.crossover:.3f} rad/s (zero-order hold "
          f"at {CONTROL_PERIOD:g} s costs {d.hold_phase_loss_deg:.1f} deg)")
    print(f"linear prediction in this sea (no saturation): significant roll (2 sigma) "
          f"{math.degrees(2 * sigma_free):.2f} deg without fins, "
          f"{math.degrees(2 * sigma_fins):.2f} deg with (ratio {sigma_fins / sigma_free:.2f})")
    duration = 60.0 * args.minutes
    with tempfile.TemporaryDirectory() as tmp:
        fmu = build(hm, Path(tmp))
        free = simulate_fmpy(fmu, None, duration)
        fins = simulate_fmpy(fmu, d, duration)
        rows = [("FMPy", free, fins)]
        try:
            import libcosimpy  # noqa: F401
            have_osp = True
        except ImportError:
            have_osp = False
        if have_osp:
            rows.append(("OSP", simulate_osp(fmu, None, duration), simulate_osp(fmu, d, duration)))
        else:
            print("libcosimpy is not installed: the OSP run is skipped")
    for name, a, b in rows:
        sa, sb = statistics(a, d), statistics(b, d)
        print(f"{name}: {args.minutes:g} min (wall {a.wall + b.wall:.1f} s): significant roll "
              f"(2 sigma) {sa['roll_significant_deg']:.2f} deg without fins, "
              f"{sb['roll_significant_deg']:.2f} deg with (ratio "
              f"{sb['roll_significant_deg'] / sa['roll_significant_deg']:.2f}); max roll "
              f"{sa['roll_max_deg']:.2f} / {sb['roll_max_deg']:.2f} deg")
        print(f"  fin angle rms {sb['fin_rms_deg']:.2f} deg, max {sb['fin_max_deg']:.2f} deg, "
              f"at the {math.degrees(d.max_angle):.0f} deg limit "
              f"{100 * sb['fin_saturated_share']:.1f} % of the time")
    png = args.out / f"roll_fin_stabiliser_mu{args.direction:g}.png"
    plot(free, fins, d, png)
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
