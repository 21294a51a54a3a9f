"""Hydrodynamic databases from 3-D panel codes (Capytaine, WAMIT) -> HydroDatabase.

    db = load_hydro(path_or_dataset, **options)                 # -> HydroDatabase
    db, report = load_hydro_with_report(path_or_dataset, **options)

Dispatch: an xarray.Dataset or a `.nc` file -> Capytaine (capytaine.read_capytaine);
a WAMIT `.1`, `.3`, `.hst` or the sidecar `.toml` of a WAMIT run -> wamit.read_wamit
(the other files are found beside it by the same stem). Options are passed to the reader
(bow, mass_matrix, restoring, symmetric, irregular, tail, name; WAMIT: length_scale,
rho, g, first_column, mass_file). Conventions are converted explicitly (conventions.py);
zero speed only.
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
