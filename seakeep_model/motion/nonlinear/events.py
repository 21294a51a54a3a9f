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
