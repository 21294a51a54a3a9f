"""Slamming, bow-emergence and green-water counts and peaks from a simulation of the nonlinear
model (an xarray Dataset of `seakeep_model.motion.timedomain.simulate`).

Definitions (outputs of model.py):
* bow emergence: slam.keel_immersion (forefoot keel depth below the local surface) crosses
  from >= 0 to < 0;
* slam: a re-entry, keel immersion crossing from < 0 to >= 0, with the relative velocity at
  the crossing (linear interpolation between samples) above `threshold` (default: the model's
  parameter model.slamming.threshold start value, Ochi's 0.093 sqrt(g L));
* green water: bow.relative_motion crosses the bow freeboard upwards.
Peaks: the largest re-entry velocity, flat-plate keel pressure, green-water height above the
deck and emergence height (most negative keel immersion).

The FMU's own counters and peaks (fmu_src/sk_events.c) follow a simpler rule on the samples it
takes (the 0/1 flag outputs, not the crossings): `PEAK_RULES` defines the peak outputs
(build_fmu makes the FMU variables from them), `sampled_events` is the FMU's rule in numpy
(the same numbers on the same samples), `flag_outputs` / `count_name` the counters'
names event.<flag>.count. The FMU's slamming peaks are gated by event.slamming (the keel
pressure needs the accelerations, i.e. a whole model evaluation, so the FMU evaluates it only
at slamming samples).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class EventSummary:
    """Counts and peaks of one run (SI). rate_* are per hour of simulated time."""

    duration: float
    bow_emergences: int
    slams: int
    green_water: int
    max_reentry_velocity: float
    max_slam_pressure: float
    max_green_water_height: float
    max_emergence: float

    def per_hour(self, count: int) -> float:
        return 3600.0 * count / self.duration if self.duration > 0 else 0.0


def _up_crossings(y: np.ndarray, level: float) -> np.ndarray:
    """Indices i with y[i] < level <= y[i+1]."""
    return np.nonzero((y[:-1] < level) & (y[1:] >= level))[0]


def count_events(ds, model=None, threshold: float | None = None, bow_freeboard: float | None
                 = None, t_start: float = 0.0) -> EventSummary:
    """EventSummary of the samples at t >= t_start. `model` (SymbolicModel) supplies the
    default threshold and bow freeboard (model.info['bow_freeboard'])."""
    t = ds["time"].values
    sel = t >= t_start
    t = t[sel]
    keel = ds["slam.keel_immersion"].values[sel]
    vel = ds["slam.relative_velocity"].values[sel]
    bow = ds["bow.relative_motion"].values[sel]
    if threshold is None:
        threshold = float(model.defaults("parameters")[model.index(
            "parameters", "model.slamming.threshold")]) if model is not None else 0.0
    if bow_freeboard is None:
        bow_freeboard = float(model.info["bow_freeboard"]) if model is not None else np.inf
    emerg = np.nonzero((keel[:-1] >= 0.0) & (keel[1:] < 0.0))[0]
    entry = _up_crossings(keel, 0.0)
    frac = np.where(keel[entry + 1] != keel[entry],
                    -keel[entry] / (keel[entry + 1] - keel[entry]), 0.0)
    v_entry = vel[entry] + frac * (vel[entry + 1] - vel[entry])
    slams = int(np.sum(v_entry > threshold))
    green = _up_crossings(bow, bow_freeboard)
    pressure = ds["slam.pressure"].values[sel]
    return EventSummary(
        duration=float(t[-1] - t[0]) if t.size > 1 else 0.0,
        bow_emergences=len(emerg), slams=slams, green_water=len(green),
        max_reentry_velocity=float(v_entry.max()) if v_entry.size else 0.0,
        max_slam_pressure=float(pressure.max()) if pressure.size else 0.0,
        max_green_water_height=float(max(bow.max() - bow_freeboard, 0.0)) if bow.size else 0.0,
        max_emergence=float(max(-keel.min(), 0.0)) if keel.size else 0.0,
    )


# ---- the FMU runtime's sampled counters and peaks (fmu_src/sk_events.c) ----------------------
#
# The FMU counts and keeps peaks on the samples it takes (every accepted integrator substep in
# Co-Simulation, every completed integrator step and event update in Model Exchange, plus one
# sample at the end of initialisation). `sampled_events` is the same rule in numpy: applied to
# the same samples it gives the same numbers, bit for bit. The rules below are the one place
# that defines them: build_fmu (variables.py, codegen.py) makes the FMU variables from them.

@dataclass(frozen=True)
class PeakRule:
    """One peak output: the largest of sign * y[source] - info[reference] over the samples
    (only those where the flag output `gate` is 1 if given), 0 until the first such sample
    exceeds 0 (so a peak is >= 0). `reference`: a key of the model's info (for the combined
    model also looked up in info['nonlinear'])."""

    name: str
    unit: str
    description: str
    source: str
    sign: float = 1.0
    reference: str | None = None
    gate: str | None = None


SAMPLING = ("sampled at every accepted internal integrator substep (Co-Simulation; substeps "
            "<= solver.max_step, so an event shorter than that can be missed) or every "
            "completed integrator step and event update (Model Exchange), and at the end of "
            "initialisation; reset by fmiReset")

PEAK_RULES = (
    PeakRule("event.bow_emergence.peak", "m", "largest emergence of the forefoot keel above the "
             "local surface so far (-slam.keel_immersion), 0 if it never emerged",
             "slam.keel_immersion", sign=-1.0),
    PeakRule("event.slamming.peak_velocity", "m/s", "largest relative re-entry velocity "
             "(slam.relative_velocity) at a slamming sample so far, 0 before the first slam",
             "slam.relative_velocity", gate="event.slamming"),
    PeakRule("event.slamming.peak_pressure", "Pa", "largest flat-plate keel pressure "
             "(slam.pressure) at a slamming sample so far, 0 before the first slam (the "
             "pressure costs about one model evaluation, so it is evaluated only while "
             "event.slamming = 1)", "slam.pressure", gate="event.slamming"),
    PeakRule("event.green_water.peak", "m", "largest exceedance of the bow freeboard by the "
             "relative bow motion so far (bow.relative_motion - freeboard), 0 if never "
             "exceeded", "bow.relative_motion", reference="bow_freeboard"),
)


def flag_outputs(output_names) -> list[str]:
    """The event flag outputs among `output_names`: names event.<identifier> (0/1 values)."""
    return [n for n in output_names if n.startswith("event.") and n.count(".") == 1]


def count_name(flag: str) -> str:
    """FMU name of the rising-edge counter of flag output `flag`."""
    return f"{flag}.count"


def reference_value(info: dict | None, key: str) -> float | None:
    """info[key], or info['nonlinear'][key] (the combined model), or None."""
    info = info or {}
    for d in (info, info.get("nonlinear") or {}):
        if key in d and d[key] is not None:
            return float(d[key])
    return None


def applicable_peaks(output_names, info: dict | None) -> list[PeakRule]:
    """The PEAK_RULES a model with these outputs and info supports."""
    names = set(output_names)
    return [r for r in PEAK_RULES if r.source in names and (r.gate is None or r.gate in names)
            and (r.reference is None or reference_value(info, r.reference) is not None)]


def peak_quantity(rule: PeakRule, y, info: dict | None):
    """sign * y - reference of `rule` (numpy arrays or CasADi expressions)."""
    q = y if rule.sign == 1.0 else rule.sign * y
    if rule.reference is not None:
        q = q - reference_value(info, rule.reference)
    return q


def sampled_events(series, info: dict | None = None) -> dict[str, float]:
    """The FMU's counters and peaks from its samples: series maps output names to arrays
    over the samples in time order (the first one the initialisation sample). Counts: samples
    where a flag is 1 (> 0.5) and was 0 at the previous sample; peaks: PeakRule. Returns
    {FMU name: value} for every counter and applicable peak."""
    names = list(series)
    out: dict[str, float] = {}
    for flag in flag_outputs(names):
        on = np.asarray(series[flag], dtype=float) > 0.5
        out[count_name(flag)] = float(np.count_nonzero(on[1:] & ~on[:-1]))
    for rule in applicable_peaks(names, info):
        q = peak_quantity(rule, np.asarray(series[rule.source], dtype=float), info)
        if rule.gate is not None:
            q = q[np.asarray(series[rule.gate], dtype=float) > 0.5]
        q = q[q > 0.0]   # as the runtime: a sample raises the peak only if it exceeds it
        out[rule.name] = float(q.max()) if q.size else 0.0
    return out
