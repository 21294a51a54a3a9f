"""OperabilityResult: the arrays of a sweep, their JSON form and an xarray Dataset.

Shapes: S speeds, H headings, C criteria, T Tp classes, I Hs classes of the scatter table.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from seakeep_model.operability.criteria import CriteriaSet, ResolvedCriterion
from seakeep_model.operability.scatter import ScatterDiagram


def value_unit(rc: ResolvedCriterion) -> str:
    """SI unit of `unit_value` for one criterion."""
    if rc.statistic == "probability":
        return "1"
    if rc.statistic == "per_hour":
        return "1/h"
    if rc.statistic == "percent":
        return "%"
    return {"roll": "rad", "pitch": "rad", "heave": "m"}.get(rc.quantity, "m/s2")


@dataclass(eq=False)
class OperabilityResult:
    """Result of run_operability.

    hs_limit_by_criterion (S, H, C, T) m: limiting Hs of each criterion (inf = never
        exceeded); unit_value (S, H, C, T): each criterion's measure at Hs = 1 m (SI, see
        value_unit; amplitudes scale with Hs, probabilities and MSI do not);
    limiting_hs (S, H, T) m: min over the criteria; governing (S, H, T): index of the
        criterion giving it (meaningless where limiting_hs is inf: see governing_names);
        operable (S, H, I, T) bool;
    operability (S, H) %: occurrence-weighted share of operable sea states;
    operability_by_criterion (S, H, C) %: the same for each criterion alone;
    operability_by_speed (S,) %: over all headings with heading_weights (H,) (a uniform
        heading distribution); info: scheduler, workers, timings (s), method.
    """

    hull: str
    length: float
    scatter: ScatterDiagram
    criteria: CriteriaSet
    resolved: tuple[ResolvedCriterion, ...]
    speeds: np.ndarray
    headings: np.ndarray
    omega: np.ndarray
    hs_limit_by_criterion: np.ndarray
    unit_value: np.ndarray
    limiting_hs: np.ndarray
    governing: np.ndarray
    operable: np.ndarray
    operability: np.ndarray
    operability_by_criterion: np.ndarray
    operability_by_speed: np.ndarray
    heading_weights: np.ndarray
    info: dict = field(default_factory=dict)

    @property
    def criterion_names(self) -> tuple[str, ...]:
        return tuple(rc.name for rc in self.resolved)

    def governing_names(self) -> list:
        """[speed][heading][tp] name of the governing criterion, None where no criterion
        can ever be exceeded (limiting Hs infinite)."""
        names = self.criterion_names
        return [[[names[k] if np.isfinite(h) else None for k, h in zip(row, hrow, strict=True)]
                 for row, hrow in zip(gs, hs, strict=True)]
                for gs, hs in zip(self.governing, self.limiting_hs, strict=True)]

    def to_json(self) -> dict:
        """The JSON contract of `seakeep operability --json` (see cmd_operability)."""
        def finite(a):
            a = np.asarray(a, dtype=float)
            return np.where(np.isfinite(a), a, np.nan)   # inf -> null in JSON

        names = self.criterion_names
        return {
            "hull": self.hull, "length": self.length,
            "scatter": {"name": self.scatter.name, "source": self.scatter.source,
                        "spectrum": self.scatter.spectrum, "gamma": self.scatter.gamma,
                        "spreading": self.scatter.spreading, "hs": self.scatter.hs,
                        "tp": self.scatter.tp, "probability": self.scatter.probability},
            "criteria": {"name": self.criteria.name, "source": self.criteria.source,
                         "items": [{"name": rc.name, "quantity": rc.quantity,
                                    "statistic": rc.statistic, "limit": rc.limit / rc.unit_factor,
                                    "unit": rc.unit, "limit_si": rc.limit,
                                    "point": list(rc.point),
                                    "value_unit": value_unit(rc)} for rc in self.resolved]},
            "speeds": self.speeds, "headings_deg": self.headings,
            "operability": self.operability,
            "operability_by_speed": self.operability_by_speed,
            "heading_weights": self.heading_weights,
            "limiting_hs": finite(self.limiting_hs),
            "governing": self.governing_names(),
            "by_criterion": {
                n: {"hs_limit": finite(self.hs_limit_by_criterion[:, :, c]),
                    "operability": self.operability_by_criterion[:, :, c],
                    "value_at_unit_hs": self.unit_value[:, :, c]}
                for c, n in enumerate(names)},
            "units": {"speeds": "m/s", "headings_deg": "deg", "operability": "%",
                      "limiting_hs": "m", "hs": "m", "tp": "s"},
            "shapes": {"operability": "[speed][heading]",
                       "limiting_hs": "[speed][heading][tp]",
                       "hs_limit": "[speed][heading][tp]"},
            "info": self.info,
        }

    def to_dataset(self):
        """The arrays as an xarray.Dataset (coords speed, heading, criterion, tp, hs)."""
        import xarray as xr

        dims4 = ("speed", "heading", "criterion", "tp")
        return xr.Dataset(
            {"hs_limit_by_criterion": (dims4, self.hs_limit_by_criterion),
             "unit_value": (dims4, self.unit_value),
             "limiting_hs": (("speed", "heading", "tp"), self.limiting_hs),
             "operable": (("speed", "heading", "hs", "tp"), self.operable),
             "operability": (("speed", "heading"), self.operability),
             "operability_by_criterion": (("speed", "heading", "criterion"),
                                          self.operability_by_criterion),
             "probability": (("hs", "tp"), self.scatter.probability)},
            coords={"speed": self.speeds, "heading": self.headings,
                    "criterion": list(self.criterion_names), "tp": self.scatter.tp,
                    "hs": self.scatter.hs},
            attrs={"hull": self.hull, "scatter": self.scatter.name,
                   "criteria": self.criteria.name},
        )
