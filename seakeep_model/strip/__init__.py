"""seakeep_model.strip: strip theory - coefficients, excitation, RAOs, statistics.

    from seakeep_model.strip import hydro_database, rao_table, strip_model_for
    db = hydro_database("wigley")                      # HydroDatabase (time domain / FMU)
    ds = rao_table("wigley", speed=[0, 5], heading_deg=[180, 150])   # xarray Dataset
    model = strip_model_for("wigley", method="stf")    # StripModel: matrices(), excitation()

Modules: ship (StripShip, SectionTable: plain sectional arrays; ship_from_hull),
radiation (OSM/STF heave-pitch, Tasai OSM/NSM sway-yaw-roll; Tasai Table 2 and its
conversion to the 6x6 DOF layout), excitation (Froude-Krylov + diffraction), roll_damping
(viscous roll damping from the [roll_damping] table), model (StripModel), rao (solve,
point motions, netCDF), statistics (response spectra, exceedance, deck wetness, slamming),
build (hull -> model/database/RAO table, default grids), database (HydroDatabase).
"""

from seakeep_model.strip.build import default_grids, hydro_database, rao_table, strip_model_for
from seakeep_model.strip.database import DOF_NAMES, HydroDatabase
from seakeep_model.strip.model import StripModel, strip_model
from seakeep_model.strip.rao import (
    amplitude_phase,
    load_rao,
    point_motion,
    save_rao,
    solve_rao,
)
from seakeep_model.strip.ship import SectionTable, StripShip, ship_from_hull
from seakeep_model.strip.statistics import (
    deck_wetness_and_slamming,
    exceedance_probability,
    response_statistics,
)

__all__ = [
    "DOF_NAMES", "HydroDatabase", "SectionTable", "StripModel", "StripShip", "amplitude_phase",
    "deck_wetness_and_slamming", "default_grids", "exceedance_probability", "hydro_database",
    "load_rao", "point_motion", "rao_table", "response_statistics", "save_rao",
    "ship_from_hull", "solve_rao", "strip_model", "strip_model_for",
]
