"""Hydrodynamic databases from 3-D panel codes (Capytaine, WAMIT) -> HydroDatabase.

    db = load_hydro(path_or_dataset, **options)                 # -> HydroDatabase
    db, report = load_hydro_with_report(path_or_dataset, **options)

Dispatch: an xarray.Dataset or a `.nc` file -> Capytaine (capytaine.read_capytaine);
a WAMIT `.1`, `.3`, `.hst` or the sidecar `.toml` of a WAMIT run -> wamit.read_wamit
(the other files are found beside it by the same stem). Options are passed to the reader
(bow, mass_matrix, restoring, symmetric, irregular, tail, name; Capytaine: time; WAMIT:
length_scale, rho, g, first_column, mass_file). Conventions are converted explicitly, once
(conventions.py); the data are cleaned for the radiation fit (radiation_prep.py:
irregular-frequency detection and truncation, A_inf from the data or a 1/w^2 tail, a tail
beyond the last frequency) and assembled (assemble.py). The ImportReport says what was done
(also appended to HydroDatabase.source).

Not done: forward speed (panel data at U > 0), multi-body and generalised modes, WAMIT's
.frc mass file (a TOML sidecar instead), reading the water depth into the model (finite
depth is reported in ImportReport.notes: pass ModelOptions(depth=...)), viscous roll damping
(panel data have none: add it with dataclasses.replace(db, viscous_damping=...)).
"""

from __future__ import annotations

from pathlib import Path

from seakeep_model.errors import SeakeepError
from seakeep_model.hydro_import.assemble import ImportReport
from seakeep_model.strip.database import HydroDatabase

WAMIT_SUFFIXES = (".1", ".3", ".hst", ".toml")


def load_hydro_with_report(source, **options) -> tuple[HydroDatabase, ImportReport]:
    """(HydroDatabase, ImportReport) from a Capytaine dataset/netCDF file or WAMIT output."""
    import xarray as xr

    if isinstance(source, xr.Dataset):
        from seakeep_model.hydro_import.capytaine import read_capytaine

        return read_capytaine(source, **options)
    path = Path(source)
    suffix = path.suffix.lower()
    if suffix in (".nc", ".nc4", ".netcdf"):
        from seakeep_model.hydro_import.capytaine import read_capytaine

        return read_capytaine(path, **options)
    if suffix in WAMIT_SUFFIXES:
        from seakeep_model.hydro_import.wamit import read_wamit

        return read_wamit(path, **options)
    raise SeakeepError(f"hydro file '{path}': unknown type '{suffix}' (expected a Capytaine "
                       f".nc file or WAMIT output {', '.join(WAMIT_SUFFIXES)})")


def load_hydro(source, **options) -> HydroDatabase:
    """HydroDatabase from a Capytaine dataset/netCDF file or WAMIT output (see the module)."""
    return load_hydro_with_report(source, **options)[0]


__all__ = ["ImportReport", "load_hydro", "load_hydro_with_report"]
