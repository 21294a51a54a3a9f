"""build_fmu: hull -> coefficients -> CasADi C code -> modelDescription.xml -> compile -> .fmu

    build_fmu(model, out_path, fmi_version=2) -> Path       # from a SymbolicModel
    build_from_hull(hull, out_path, fmi_version=2) -> Path  # from a hull name or file
"""

from build_fmu.build import build_fmu
from build_fmu.hull import build_from_hull

__all__ = ["build_fmu", "build_from_hull"]
