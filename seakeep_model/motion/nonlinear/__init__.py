"""seakeep_model.motion.nonlinear: large-amplitude heave-pitch (Chu 1963) with nonlinear roll.

    from seakeep_model.motion.nonlinear import build_nonlinear, build_nonlinear_model
    nl = build_nonlinear("wigley")          # NonlinearModel: .model (SymbolicModel), .strips,
                                            # .energy, .tables
    ds = simulate(nl.model, 120.0, 0.05, inputs={"wave.amplitude": 2.0, "wave.omega": 0.8})

Modules: tables (section functions of the local immersion), model (the CasADi equations),
events (slamming / emergence / green-water counts and peaks from a simulation), analysis
(equilibrium, steady amplitudes, the linear heave-pitch reference, hull-girder loads),
combine (one SymbolicModel with the linear model, switched by model.nonlinear).
"""

from seakeep_model.motion.nonlinear.combine import combine_with_linear
from seakeep_model.motion.nonlinear.model import (
    NonlinearModel,
    NonlinearOptions,
    build_nonlinear,
    build_nonlinear_model,
)
from seakeep_model.motion.nonlinear.tables import ImmersionTables, build_tables

__all__ = ["ImmersionTables", "NonlinearModel", "NonlinearOptions", "build_nonlinear",
           "build_nonlinear_model", "build_tables", "combine_with_linear"]
