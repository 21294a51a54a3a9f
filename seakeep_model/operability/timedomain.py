"""Time-domain check of an operability result: simulate the ship's FMU in the sea state where
the frequency domain says the criteria are just met, and measure the criteria there.

For every (speed, heading) of an OperabilityResult, at one Tp (default: the scatter's most
probable Tp) and Hs = the frequency-domain limiting Hs there, the FMU (FMI 2.0
Co-Simulation, as `seakeep build` makes it; it must carry every criterion's point as a named
point, see `fmu_points`) is run with sea.spectrum/Hs/Tp/gamma/direction/spreading and
ship.speed for `duration` s (the first `transient` s discarded), and each criterion's measure
is estimated from the time series:

    amplitude statistics   c * std(x)  (c = 1, 2, 4 as in the frequency domain)
        roll, pitch, heave: motion.*; vertical acceleration: point.<p>.acceleration;
        lateral acceleration: acceleration.sway + x acceleration.yaw - z acceleration.roll
        (- g motion.roll with include_gravity), the rigid-body kinematics of the FD side
    deck wetness           (up-crossings of r = freeboard) / (zero up-crossings of r), or per
                           hour; r = point.<p>.relative_motion
    slamming (Ochi)        re-entries of the keel (r up-crossing -draft) with dr/dt above the
                           threshold velocity, per zero up-crossing of r (or per hour)
    MSI                    mean |a| and we = sqrt(var(a)/var(v)) of the point's vertical
                           acceleration and velocity, in the O'Hanlon & McCauley formula
Ratio td/fd near 1 for the amplitude criteria (sampling error of a std over N cycles is about
1/sqrt(2N), a few % for 30 min) and for the governing criterion (FD value = its limit there).
Event estimates from counts are much noisier (a 3 % probability in 30 min is ~ 10 events).
The cells run serially or on Dask like the frequency-domain sweep (sweep.open_client); the
FMU file must be readable by every worker (a local cluster shares the file system).
NOT done: time-domain cells over the whole scatter diagram (a check, not a replacement).
"""

from __future__ import annotations

import atexit
import math
import shutil
from dataclasses import dataclass

import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.operability.criteria import AMPLITUDE_FACTOR, ResolvedCriterion
from seakeep_model.operability.msi import motion_sickness_incidence

_EXTRACTED: dict[str, tuple] = {}


def fmu_points(resolved: tuple[ResolvedCriterion, ...]) -> dict[str, tuple[float, float, float]]:
    """Named points an FMU needs for the criteria: {"op<i>": point} for every criterion with a
    point (to add to the hull's [points] before building the FMU)."""
    out = {}
    for rc in resolved:
        if rc.quantity in ("roll", "pitch", "heave"):
            continue
        key = point_key(rc.point)
        out.setdefault(key, rc.point)
    return out


def point_key(point) -> str:
    """The FMU point name seakeep uses for a criterion point."""
    return "op_" + "_".join(f"{v:+.3f}".replace(".", "p").replace("+", "").replace("-", "m")
                            for v in point)


def _open(fmu_path: str):
    from fmpy import extract, read_model_description

    if fmu_path not in _EXTRACTED:
        md = read_model_description(fmu_path)
        if md.fmiVersion != "2.0" or md.coSimulation is None:
            raise SeakeepError(f"{fmu_path}: the time-domain check needs an FMI 2.0 "
                               "Co-Simulation FMU (seakeep build --fmi 2)")
        unzipdir = extract(fmu_path)
        atexit.register(shutil.rmtree, unzipdir, True)
        _EXTRACTED[fmu_path] = (md, unzipdir)
    return _EXTRACTED[fmu_path]


def simulate_sea_state(fmu_path: str, outputs: list[str], start: dict, duration: float,
                       step: float) -> dict[str, np.ndarray]:
    """Co-simulate the FMU for `duration` s at communication step `step` s with parameters
    and inputs `start` (name -> value); {"time": (N,), output: (N,)}. A step the FMU refuses
    (Discard or Error) raises SeakeepError naming the time, instead of retrying forever."""
    from fmpy.fmi2 import FMU2Slave

    md, unzipdir = _open(fmu_path)
    by = {v.name: v for v in md.modelVariables}
    missing = [n for n in [*outputs, *start] if n not in by]
    if missing:
        raise SeakeepError(f"{fmu_path}: the FMU has no variable {missing[0]!r}")
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="operability")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        for name, value in start.items():
            v = by[name]
            if v.type == "Integer" or v.type == "Enumeration":
                fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                fmu.setReal([v.valueReference], [float(value)])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        vrs = [by[n].valueReference for n in outputs]
        n = int(round(duration / step))
        data = np.empty((n + 1, len(outputs)))
        data[0] = fmu.getReal(vrs)
        for i in range(n):
            try:
                fmu.doStep(currentCommunicationPoint=i * step, communicationStepSize=step)
            except Exception as exc:  # FMPy raises on Discard / Error
                raise SeakeepError(f"FMU step refused at t = {i * step:.2f} s ({exc})") from None
            data[i + 1] = fmu.getReal(vrs)
        fmu.terminate()
    finally:
        fmu.freeInstance()
    out = {"time": step * np.arange(n + 1)}
    out.update({name: data[:, k] for k, name in enumerate(outputs)})
    return out


def _outputs(rc: ResolvedCriterion) -> list[str]:
    p = point_key(rc.point)
    return {"roll": ["motion.roll"], "pitch": ["motion.pitch"], "heave": ["motion.heave"],
            "vertical_acceleration": [f"point.{p}.acceleration"],
            "lateral_acceleration": ["acceleration.sway", "acceleration.yaw",
                                     "acceleration.roll", "motion.roll"],
            "slamming": [f"point.{p}.relative_motion"],
            "deck_wetness": [f"point.{p}.relative_motion"],
            "msi": [f"point.{p}.acceleration", f"point.{p}.velocity"]}[rc.quantity]


def up_crossings(x: np.ndarray, level: float) -> np.ndarray:
    """Indices i where x[i] < level <= x[i + 1]."""
    return np.nonzero((x[:-1] < level) & (x[1:] >= level))[0]


def measure(rc: ResolvedCriterion, series: dict[str, np.ndarray], dt: float) -> float:
    """The criterion's measure (SI, as OperabilityResult.unit_value) from time series."""
    if rc.statistic in AMPLITUDE_FACTOR:
        c = AMPLITUDE_FACTOR[rc.statistic]
        if rc.quantity == "lateral_acceleration":
            x, _, z = rc.point
            a = (series["acceleration.sway"] + x * series["acceleration.yaw"]
                 - z * series["acceleration.roll"])
            if rc.include_gravity:
                a = a - rc.g * series["motion.roll"]
            return c * float(np.std(a))
        (name,) = _outputs(rc)
        return c * float(np.std(series[name]))
    hours = (len(next(iter(series.values()))) - 1) * dt / 3600.0
    if rc.quantity in ("slamming", "deck_wetness"):
        (name,) = _outputs(rc)
        r = series[name] - np.mean(series[name])
        cycles = len(up_crossings(r, 0.0))
        if rc.quantity == "deck_wetness":
            events = len(up_crossings(r, rc.freeboard))
        else:
            idx = up_crossings(r, -rc.draft)           # keel re-enters the water
            rdot = np.gradient(r, dt)
            events = int(np.sum(rdot[idx + 1] > rc.threshold_velocity))
        if rc.statistic == "per_hour":
            return events / hours
        return events / cycles if cycles else 0.0
    if rc.quantity == "msi":
        acc, vel = (series[n] for n in _outputs(rc))
        acc = acc - np.mean(acc)
        vel = vel - np.mean(vel)
        if np.var(vel) == 0:
            return 0.0
        we = math.sqrt(np.var(acc) / np.var(vel))
        return float(motion_sickness_incidence(np.mean(np.abs(acc)), we, rc.g))
    raise ValueError(rc.quantity)  # pragma: no cover


@dataclass(frozen=True)
class TimeDomainCell:
    """td_value (C,) measured, nan where not simulated; error: why the run failed, or ''."""

    speed_index: int
    heading_index: int
    hs: float
    tp: float
    td_value: np.ndarray
    error: str = ""


def time_domain_cell(fmu_path: str, resolved: tuple[ResolvedCriterion, ...], speed: float,
                     heading_deg: float, hs: float, tp: float, spectrum_code: int,
                     gamma: float, spreading: float, duration: float, step: float, seed: int,
                     components: int, transient: float, speed_index: int = 0,
                     heading_index: int = 0) -> TimeDomainCell:
    """Simulate one sea state with the FMU and measure every criterion (see module doc)."""
    outputs = sorted({n for rc in resolved for n in _outputs(rc)})
    start = {"sea.spectrum": spectrum_code, "sea.Hs": hs, "sea.Tp": tp, "sea.gamma": gamma,
             "sea.direction": heading_deg, "sea.spreading": spreading,
             "sea.components": components, "sea.seed": seed, "ship.speed": speed}
    values = np.full(len(resolved), np.nan)
    try:
        res = simulate_sea_state(fmu_path, outputs, start, transient + duration, step)
    except SeakeepError as exc:
        return TimeDomainCell(speed_index, heading_index, hs, tp, values, str(exc))
    keep = res["time"] >= transient
    series = {k: v[keep] for k, v in res.items() if k != "time"}
    for i, rc in enumerate(resolved):
        values[i] = measure(rc, series, step)
    return TimeDomainCell(speed_index, heading_index, hs, tp, values)


def fd_values_at(res, speed_index: int, heading_index: int, tp_index: int, hs: float
                 ) -> np.ndarray:
    """(C,) frequency-domain measures at Hs: amplitude criteria scale with Hs; every other
    criterion is given only at its own limiting Hs (where it equals its limit), else nan."""
    out = np.full(len(res.resolved), np.nan)
    for c, rc in enumerate(res.resolved):
        if rc.statistic in AMPLITUDE_FACTOR:
            out[c] = res.unit_value[speed_index, heading_index, c, tp_index] * hs
        elif math.isclose(res.hs_limit_by_criterion[speed_index, heading_index, c, tp_index],
                          hs, rel_tol=1e-12):
            out[c] = rc.limit
    return out


def time_domain_check(res, fmu_path: str, tp: float | None = None, duration: float = 1800.0,
                      step: float = 0.1, seed: int = 1, components: int = 200,
                      transient: float = 100.0, max_hs: float | None = None,
                      scheduler="serial", workers: int | None = None, progress=None) -> dict:
    """Simulate every (speed, heading) of `res` at Tp = `tp` (default: the most probable Tp)
    and Hs = the limiting Hs there (capped at max_hs, default the scatter's largest Hs);
    returns {"tp", "hs" (S, H), "fd" (S, H, C), "td" (S, H, C), "ratio" td/fd, "errors"}.
    The FMU must have the points of `fmu_points(res.resolved)` (build_fmu_for_check)."""
    import time

    from seakeep_model.waves.spectra import SPECTRUM_CODES

    sc = res.scatter
    t_index = int(np.argmax(sc.probability.sum(axis=0))) if tp is None else \
        int(np.argmin(np.abs(sc.tp - tp)))
    tp = float(sc.tp[t_index])
    cap = float(sc.hs.max()) if max_hs is None else float(max_hs)
    code = SPECTRUM_CODES[sc.spectrum]
    jobs = []
    for i, u in enumerate(res.speeds):
        for j, h in enumerate(res.headings):
            hs = float(min(res.limiting_hs[i, j, t_index], cap))
            jobs.append((fmu_path, res.resolved, float(u), float(h), hs, tp, code, sc.gamma,
                         sc.spreading, duration, step, seed, components, transient, i, j))
    t0 = time.perf_counter()
    cells = []
    if isinstance(scheduler, str) and scheduler == "serial":
        for n, job in enumerate(jobs, start=1):
            cells.append(time_domain_cell(*job))
            if progress:
                progress(n, len(jobs), time.perf_counter() - t0)
    else:
        from distributed import as_completed

        from seakeep_model.operability.sweep import open_client

        client, cluster = (scheduler, None) if hasattr(scheduler, "submit") else \
            open_client(scheduler, workers)
        try:
            futures = [client.submit(time_domain_cell, *job, pure=False) for job in jobs]
            for n, _ in enumerate(as_completed(futures), start=1):
                if progress:
                    progress(n, len(jobs), time.perf_counter() - t0)
            cells = client.gather(futures)
        finally:
            if cluster is not None:
                client.close()
                cluster.close()
    ns, nh, nc = len(res.speeds), len(res.headings), len(res.resolved)
    hs_grid = np.full((ns, nh), np.nan)
    fd = np.full((ns, nh, nc), np.nan)
    td = np.full((ns, nh, nc), np.nan)
    errors = {}
    for c in cells:
        hs_grid[c.speed_index, c.heading_index] = c.hs
        fd[c.speed_index, c.heading_index] = fd_values_at(res, c.speed_index, c.heading_index,
                                                          t_index, c.hs)
        td[c.speed_index, c.heading_index] = c.td_value
        if c.error:
            errors[f"{res.speeds[c.speed_index]:g} m/s, {res.headings[c.heading_index]:g} deg"] \
                = c.error
    with np.errstate(divide="ignore", invalid="ignore"):
        # no ratio where the FD measure is round-off (e.g. roll in head seas, ~1e-17)
        ratio = np.where(np.abs(fd) > 1e-9, td / fd, np.nan)
    return {"tp": tp, "hs": hs_grid, "fd": fd, "td": td, "ratio": ratio, "errors": errors,
            "duration_s": duration, "step_s": step, "seed": seed, "components": components}
