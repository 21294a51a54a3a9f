"""Read a Capytaine result dataset (in memory or netCDF) into a zero-speed HydroDatabase.

Accepted: the xarray.Dataset of `capytaine.assemble_dataset` / `BEMSolver.fill_dataset`,
or a netCDF file of it written by `capytaine.export_dataset` / `save_dataset_as_netcdf`
(complex values split along a dimension `complex` = ["re", "im"], Capytaine's convention),
by `separate_complex_values` then `to_netcdf`, or with `<name>_real`/`<name>_imag` pairs
(seakeep's own netCDF convention). Variables read (Capytaine names):

    added_mass, radiation_damping      (omega, influenced_dof, radiating_dof)  kg.., N s/m..
    excitation_force                   (omega, wave_direction, influenced_dof) N/m, N m/m
        (or Froude_Krylov_force + diffraction_force when it is absent)
    inertia_matrix, hydrostatic_stiffness (influenced_dof, radiating_dof) (present when the
        body had them or `hydrostatics=True` could compute them; else pass mass_matrix= and
        restoring= in body axes about the origin)
    coords rho, g, water_depth, forward_speed (must be 0), rotation_center,
    wave_direction (rad), omega (or period / freq / wavenumber / wavelength as the dimension).

Conventions converted (conventions.py): Capytaine's e^{-i w t} -> conjugate; its axes (z up;
bow "+x": x forward, y port) -> body axes (x fwd, y stbd, z down) by the dof signs
(1, -1, -1, 1, -1, -1); wave_direction beta (rad, towards +x = 0) -> mu = -beta deg (bow
"+x"; 180 + beta for bow "-x"); matrices and forces about the rotation centre -> the origin.
Capytaine's force i due to motion j is A[influenced_dof=i, radiating_dof=j] = DESIGN A_ij.
omega = inf rows give A_inf; omega = 0 rows are dropped. Rigid-body dofs only, all six
(named Surge .. Yaw, or "<body>__Surge" for a one-body Multibody).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from seakeep_model.errors import SeakeepError
from seakeep_model.hydro_import import conventions
from seakeep_model.hydro_import.assemble import ImportReport, assemble_database
from seakeep_model.strip.database import HydroDatabase

CAPYTAINE_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
FREQUENCY_DIMS = ("omega", "period", "freq", "wavenumber", "wavelength")
SCALAR_COORDS = ("g", "rho", "water_depth", "forward_speed", "body")


def open_capytaine(path) -> xr.Dataset:
    """A Capytaine netCDF file as a dataset with complex variables merged."""
    p = Path(path)
    if not p.is_file():
        raise SeakeepError(f"Capytaine file '{p}': not found")
    try:
        with xr.open_dataset(p) as src:
            ds = src.load()
    except Exception as exc:  # netCDF library errors are not SeakeepErrors
        raise SeakeepError(f"Capytaine file '{p}': cannot be read as netCDF ({exc})") from exc
    return ds


def merge_complex(ds: xr.Dataset) -> xr.Dataset:
    """Complex variables rebuilt from a `complex` (re, im) dimension or _real/_imag pairs."""
    ds = ds.copy()
    if "complex" in ds.dims:
        labels = [str(v) for v in ds["complex"].values] if "complex" in ds.coords else []
        if labels and sorted(labels) != ["im", "re"]:
            raise SeakeepError(f"Capytaine dataset: dimension 'complex' has labels {labels}, "
                               "expected ['re', 'im']")
        for name in list(ds.data_vars):
            da = ds[name]
            if "complex" in da.dims:
                if labels:
                    re, im = da.sel(complex="re"), da.sel(complex="im")
                else:
                    re, im = da.isel(complex=0), da.isel(complex=1)
                ds[name] = (re + 1j * im).drop_vars("complex", errors="ignore")
        ds = ds.drop_vars("complex", errors="ignore")
    for name in list(ds.data_vars):
        if name.endswith("_real") and f"{name[:-5]}_imag" in ds.data_vars:
            base = name[:-5]
            ds[base] = ds[name] + 1j * ds[f"{base}_imag"]
            ds = ds.drop_vars([name, f"{base}_imag"])
    return ds


def _scalar(ds: xr.Dataset, key: str, default: float | None = None) -> float:
    if key not in ds.coords and key not in ds.data_vars and key not in ds.attrs:
        if default is None:
            raise SeakeepError(f"Capytaine dataset: no '{key}'")
        return default
    val = ds[key].values if key in ds.variables else np.asarray(ds.attrs[key])
    val = np.atleast_1d(np.asarray(val, dtype=float))
    if len(np.unique(val)) != 1:
        raise SeakeepError(f"Capytaine dataset: '{key}' has several values {val.tolist()}; "
                           f"select one first, e.g. ds.sel({key}=...)")
    return float(val[0])


def _squeeze(ds: xr.Dataset) -> xr.Dataset:
    for key in SCALAR_COORDS:
        if key in ds.dims:
            if ds.sizes[key] != 1:
                raise SeakeepError(f"Capytaine dataset: dimension '{key}' has {ds.sizes[key]} "
                                   f"values; select one first, e.g. ds.sel({key}=...)")
            ds = ds.isel({key: 0})
    return ds


def _dof_index(labels, axis: str) -> list[int]:
    names = [str(v) for v in labels]
    out, missing = [], []
    for dof in CAPYTAINE_DOFS:
        hits = [k for k, n in enumerate(names)
                if n.lower() == dof.lower() or n.lower().endswith("__" + dof.lower())]
        if len(hits) != 1:
            missing.append(dof)
        else:
            out.append(hits[0])
    if missing:
        raise SeakeepError(f"Capytaine dataset: {axis} lacks the rigid-body dof(s) "
                           f"{', '.join(missing)} (has {names}); all six are needed")
    return out


def _omega(ds: xr.Dataset, g: float, depth: float) -> tuple[str, np.ndarray]:
    dims = [d for d in FREQUENCY_DIMS if d in ds.dims]
    if not dims:
        raise SeakeepError(f"Capytaine dataset: no frequency dimension (one of "
                           f"{FREQUENCY_DIMS}); dims are {list(ds.dims)}")
    dim = dims[0]
    if "omega" in ds.coords:
        return dim, np.asarray(ds["omega"].values, dtype=float)
    v = np.asarray(ds[dim].values, dtype=float)
    with np.errstate(divide="ignore"):
        if dim == "period":
            return dim, 2 * np.pi / v
        if dim == "freq":
            return dim, 2 * np.pi * v
        k = v if dim == "wavenumber" else 2 * np.pi / v
    th = np.tanh(k * depth) if np.isfinite(depth) else 1.0
    return dim, np.sqrt(g * k * th)


def _matrix(ds: xr.Dataset, key: str, given, ri: list[int], ii: list[int]):
    if given is not None:
        return np.asarray(given, dtype=float), "given"
    if key not in ds.data_vars:
        return None, "missing"
    da = ds[key].transpose("influenced_dof", "radiating_dof")
    if da.ndim != 2:
        raise SeakeepError(f"Capytaine dataset: '{key}' has extra dimensions {da.dims}")
    return np.asarray(da.values, dtype=float)[np.ix_(ii, ri)], "dataset"


def read_capytaine(
    source,
    *,
    name: str | None = None,
    bow: str = "+x",
    mass_matrix: np.ndarray | None = None,
    restoring: np.ndarray | None = None,
    symmetric: bool = True,
    irregular: str = "truncate",
    tail: bool = True,
    time: str = "exp(-iwt)",
) -> tuple[HydroDatabase, ImportReport]:
    """(HydroDatabase, ImportReport) from a Capytaine Dataset or netCDF path.

    bow: where the mesh's bow points, "+x" (Capytaine's usual) or "-x".
    mass_matrix, restoring: (6, 6) SI in BODY axes about the origin, replacing (or standing
    in for missing) inertia_matrix / hydrostatic_stiffness of the dataset.
    symmetric: the hull is port-starboard symmetric (headings of one side are mirrored).
    irregular: "truncate" (drop irregular-frequency spikes and all above 0.9 x the first),
    "remove" (the spikes only) or "keep".
    tail: extrapolate the radiation coefficients beyond the last frequency for the fit.
    time: the dataset's time convention; Capytaine's is "exp(-iwt)" (override only for data
    produced elsewhere and stored in Capytaine's layout).
    """
    label = "dataset"
    if isinstance(source, xr.Dataset):
        ds = source
    else:
        label = str(source)
        ds = open_capytaine(source)
    ds = _squeeze(merge_complex(ds))
    for key in ("added_mass", "radiation_damping"):
        if key not in ds.data_vars:
            raise SeakeepError(f"Capytaine {label}: no '{key}' (run the radiation problems of "
                               "all six rigid-body dofs)")
    if "excitation_force" in ds.data_vars:
        exc_da = ds["excitation_force"]
    elif "Froude_Krylov_force" in ds.data_vars and "diffraction_force" in ds.data_vars:
        exc_da = ds["Froude_Krylov_force"] + ds["diffraction_force"]
    else:
        raise SeakeepError(f"Capytaine {label}: no 'excitation_force' (nor Froude_Krylov_force"
                           " + diffraction_force): run the diffraction problems")
    if not np.iscomplexobj(exc_da.values):
        raise SeakeepError(f"Capytaine {label}: excitation force is real-valued; its complex "
                           "parts are missing (expected a 'complex' dimension or complex data)")
    speed = _scalar(ds, "forward_speed", 0.0)
    if speed != 0.0:
        raise SeakeepError(f"Capytaine {label}: forward_speed = {speed} m/s; only zero-speed "
                           "data can be imported")
    rho, g = _scalar(ds, "rho"), _scalar(ds, "g")
    depth = _scalar(ds, "water_depth", np.inf)
    fdim, omega = _omega(ds, g, depth)
    if "wave_direction" not in exc_da.dims:
        raise SeakeepError(f"Capytaine {label}: excitation force has no 'wave_direction'")
    expected = {"added_mass": {fdim, "influenced_dof", "radiating_dof"},
                "radiation_damping": {fdim, "influenced_dof", "radiating_dof"},
                "excitation force": {fdim, "wave_direction", "influenced_dof"}}
    for key, dims in expected.items():
        have = set((exc_da if key == "excitation force" else ds[key]).dims)
        if have != dims:
            raise SeakeepError(f"Capytaine {label}: '{key}' has dimensions {sorted(have)}, "
                               f"expected {sorted(dims)}; select single values of the others")
    ri = _dof_index(ds["radiating_dof"].values, "radiating_dof")
    ii = _dof_index(ds["influenced_dof"].values, "influenced_dof")
    am = np.asarray(ds["added_mass"].transpose(fdim, "influenced_dof", "radiating_dof").values,
                    dtype=float)[:, ii][:, :, ri]
    bd = np.asarray(ds["radiation_damping"].transpose(fdim, "influenced_dof",
                                                      "radiating_dof").values,
                    dtype=float)[:, ii][:, :, ri]
    exc = np.asarray(exc_da.transpose(fdim, "wave_direction", "influenced_dof").values,
                     dtype=complex)[:, :, ii]
    beta = np.asarray(ds["wave_direction"].values, dtype=float)
    if np.any(np.abs(beta) > 2 * np.pi + 1e-9):
        raise SeakeepError(f"Capytaine {label}: wave_direction {beta.tolist()} exceeds 2 pi: "
                           "Capytaine's wave_direction is in radians")

    inf = np.isinf(omega)
    zero = omega == 0.0
    a_inf = am[inf][0] if np.any(inf) else None
    fin = ~(inf | zero)
    omega, am, bd, exc = omega[fin], am[fin], bd[fin], exc[fin]

    rc = np.zeros(3)
    if "rotation_center" in ds.coords or "rotation_center" in ds.data_vars:
        rc = np.asarray(ds["rotation_center"].values, dtype=float).reshape(-1)[:3]
    r_body = conventions.point_to_body(rc, bow)
    m, m_src = _matrix(ds, "inertia_matrix", None, ri, ii)
    c, c_src = _matrix(ds, "hydrostatic_stiffness", None, ri, ii)

    def to_body(mat):
        return conventions.matrix_to_origin(conventions.matrix_to_body(mat, bow), r_body)

    am_b, bd_b = to_body(am), to_body(bd)
    a_inf_b = None if a_inf is None else to_body(a_inf)
    exc_b = conventions.force_to_origin(conventions.force_to_body(exc, bow, time), r_body)
    m_b = np.asarray(mass_matrix, dtype=float) if mass_matrix is not None else (
        None if m is None else to_body(m))
    c_b = np.asarray(restoring, dtype=float) if restoring is not None else (
        None if c is None else to_body(c))
    missing = [k for k, v in (("inertia_matrix (or mass_matrix=)", m_b),
                              ("hydrostatic_stiffness (or restoring=)", c_b)) if v is None]
    if missing:
        raise SeakeepError(f"Capytaine {label}: no {' and no '.join(missing)}; give the body "
                           "inertia_matrix/hydrostatic_stiffness before solving, or pass them")
    mu = conventions.heading_to_mu_deg(beta, bow)
    text = (f"Capytaine {ds.attrs.get('capytaine_version', '?')} ({label}); bow {bow}; "
            f"rotation centre {rc.tolist()} (source axes) moved to the origin; inertia "
            f"{'given' if mass_matrix is not None else m_src}, restoring "
            f"{'given' if restoring is not None else c_src}; water depth {depth} m")
    if name is None:
        name = (str(np.asarray(ds["body"].values).reshape(-1)[0]) if "body" in ds.coords
                else "capytaine")
    db, report = assemble_database(
        name=name,
        rho=rho, g=g, omega=omega, added_mass=am_b, damping=bd_b, heading_deg=mu,
        excitation=exc_b, mass_matrix=m_b, restoring=c_b, added_mass_inf=a_inf_b,
        source=text, symmetric=symmetric, irregular=irregular, tail=tail)
    notes = [f"water depth {depth} m: pass ModelOptions(depth=...)"] if np.isfinite(depth) else []
    if np.any(zero):
        notes.append("omega = 0 rows ignored")
    return db, ImportReport(**{**report.__dict__, "notes": tuple(notes)})
