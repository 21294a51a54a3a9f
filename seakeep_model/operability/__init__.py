"""seakeep_model.operability: seakeeping criteria, wave scatter diagrams and operability sweeps.

    from seakeep_model.operability import load_criteria, load_scatter, run_operability
    crit = load_criteria("nordforsk_1987_merchant")      # or a TOML path (criteria.py)
    sea = load_scatter("north_atlantic_illustrative")    # or a TOML / CSV path (scatter.py)
    res = run_operability("wigley", sea, crit, speeds=[0, 5], scheduler="local", workers=2)
    res.operability, res.limiting_hs                     # (S, H) %, (S, H, Tp) m

Frequency domain only: linear strip-theory RAOs (computed once per speed and heading), the
response spectra of each sea state, closed-form limiting Hs per Tp, heading and speed
(responses scale with Hs), operability = occurrence-weighted share of sea states within every
criterion. Roll damping: the linear part of the hull's viscous roll damping only (the
quadratic part would break the linear scaling in Hs; its equivalent linearisation per sea
state is NOT done). Time domain: `timedomain.time_domain_check` simulates the ship's FMU at
the limiting Hs of one Tp per speed/heading as a check of the linear result (not a
time-domain operability over the whole scatter diagram).

Modules: criteria (criteria files, validation, resolution on a hull), msi (O'Hanlon &
McCauley / Lloyd), scatter (scatter diagrams), cell (one speed x heading), sweep (serial and
Dask execution, assembly), result (OperabilityResult, JSON), plots (polar plots),
timedomain (FMU check).
Shipped data (data/): nordforsk_1987_merchant, naval_general (criteria),
scatter_north_atlantic_illustrative (scatter diagram).
"""

from seakeep_model.operability.criteria import (
    CriteriaFileError,
    CriteriaSet,
    Criterion,
    ResolvedCriterion,
    builtin_criteria_names,
    load_criteria,
    loads_criteria,
    resolve,
)
from seakeep_model.operability.msi import motion_sickness_incidence, msi_limit_acceleration
from seakeep_model.operability.result import OperabilityResult
from seakeep_model.operability.scatter import (
    ScatterDiagram,
    ScatterFileError,
    builtin_scatter_names,
    load_scatter,
    loads_scatter,
    loads_scatter_csv,
)
from seakeep_model.operability.sweep import heading_weights, run_operability

__all__ = [
    "CriteriaFileError", "CriteriaSet", "Criterion", "OperabilityResult", "ResolvedCriterion",
    "ScatterDiagram", "ScatterFileError", "builtin_criteria_names", "builtin_scatter_names",
    "heading_weights", "load_criteria", "load_scatter", "loads_criteria", "loads_scatter",
    "loads_scatter_csv", "motion_sickness_incidence", "msi_limit_acceleration", "resolve",
    "run_operability",
]
