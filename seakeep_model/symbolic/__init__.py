"""seakeep_model.symbolic: the one CasADi model of the ship (see model.py)."""

from seakeep_model.symbolic.model import (
    FinOptions,
    ModelOptions,
    RudderOptions,
    SymbolicModel,
    Variable,
    build_model,
    speed_terms,
)

__all__ = [
    "FinOptions",
    "ModelOptions",
    "RudderOptions",
    "SymbolicModel",
    "Variable",
    "build_model",
    "speed_terms",
]
