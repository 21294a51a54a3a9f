"""hydro_import: a real Capytaine dataset (coarse box barge) -> HydroDatabase -> model / FMU.

One Capytaine run per session (module fixture, ~4 s): a 20 x 8 x 2 m box barge, 68 panels,
no lid, 14 frequencies 0.3..2.25 rad/s plus omega = inf, two wave directions; then the same
data through Capytaine's own netCDF and WAMIT writers.
"""

from __future__ import annotations

import numpy as np
import pytest

cpt = pytest.importorskip("capytaine")
xr = pytest.importorskip("xarray")

from seakeep_model.analysis.transfer import database_rao  # noqa: E402
from seakeep_model.errors import SeakeepError  # noqa: E402
from seakeep_model.hydro_import import load_hydro, load_hydro_with_report  # noqa: E402

RHO, L, B, T = 1025.0, 20.0, 8.0, 2.0
OMEGA = np.round(np.arange(0.3, 2.26, 0.15), 6)
MU = (90.0, 135.0)                       # DESIGN headings; Capytaine beta = -mu (bow +x)
S = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])   # Capytaine dofs -> body dofs


def barge_dataset(omega=OMEGA, mu=MU) -> xr.Dataset:
    cpt.set_logging("ERROR")
    mesh = cpt.mesh_parallelepiped(size=(L, B, 2 * T), center=(0, 0, 0), resolution=(10, 4, 2),
                                   name="barge")
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, -0.5), name="barge").immersed_part()
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=RHO)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO)
    test = xr.Dataset(coords={"omega": np.concatenate([omega, [np.inf]]),
                              "wave_direction": -np.radians(mu),
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                              "rho": [RHO]})
    return cpt.BEMSolver().fill_dataset(test, body, progress_bar=False)


@pytest.fixture(scope="module")
def ds():
    return barge_dataset()


@pytest.fixture(scope="module")
def db(ds):
    return load_hydro(ds)


def capytaine_rao(ds, mu: float) -> np.ndarray:
    """Capytaine's own RAO (post_pro.rao) at beta = -mu, in body axes and e^{+iwt}: (W, 6)."""
    fin = ds.sel(omega=ds.omega[np.isfinite(ds.omega)])
    rao = cpt.post_pro.rao(fin).sel(wave_direction=-np.radians(mu), method="nearest")
    return np.conj(rao.transpose("omega", "radiating_dof").values) * S


# ---- conventions: physics of the long-wave limit ----------------------------------------

def test_long_wave_limit_signs_and_phases(db):
    """In long waves (w = 0.3 rad/s, k = 0.0092 rad/m, kL = 0.18) the barge follows the
    surface: heave (+ down) = -zeta, roll (+ stbd down) = -d zeta/dy, pitch (+ bow up) =
    +d zeta/dx, sway/surge = the particles' horizontal excursion (phase -90 deg along the
    direction of travel). zeta = cos(k(x cos mu + y sin mu) - w t) gives at mu = 90:
    sway -i, roll +i k; at mu = 135: surge +i sqrt(1/2)... (x component -cos 45), pitch
    k sin 45 phase +90. Tolerance 3 %: the residual dynamics at kL = 0.18 (|RAO| departs
    from the quasi-static value by ~1 %) and the coarse mesh."""
    w = OMEGA[:1]
    k = w[0] ** 2 / 9.81
    x90, _ = database_rao(db, w, 90.0, 0.0)
    np.testing.assert_allclose(x90[0, [1, 2, 3]], [-1j, -1.0, 1j * k], rtol=0.03)
    x135, _ = database_rao(db, w, 135.0, 0.0)
    c = np.sqrt(0.5)
    np.testing.assert_allclose(x135[0, [0, 1, 2, 4]], [1j * c, -1j * c, -1.0, 1j * k * c],
                               rtol=0.03)


def test_database_rao_equals_capytaine_rao(ds, db):
    """The frequency-domain solve of the imported database equals Capytaine's own RAO after
    the documented conversion (conjugate, dof signs), at every frequency and heading; 1e-9:
    the same linear algebra on the same numbers."""
    for mu in MU:
        x, _ = database_rao(db, db.omega, mu, 0.0)
        ref = capytaine_rao(ds, mu)
        scale = np.max(np.abs(ref), axis=0)
        assert np.all(np.abs(x - ref) <= 1e-9 * scale + 1e-12)


def test_infinite_frequency_and_heading_grid(ds, db):
    a_inf = ds["added_mass"].sel(omega=np.inf).transpose("influenced_dof", "radiating_dof")
    np.testing.assert_allclose(db.added_mass_inf[0], S[:, None] * a_inf.values * S[None, :])
    assert db.heading_deg.tolist() == [90.0, 135.0]
    assert db.speed.tolist() == [0.0]
    assert np.all(db.added_mass[1:] == 0) and np.all(db.damping[1:] == 0)


# ---- one file in each convention gives the same motions -----------------------------------

def _symmetrised(ds):
    """A and B made symmetric: Capytaine's WAMIT writer puts the radiating dof in column I
    (WAMIT: I = force), so only symmetric matrices survive the round trip unchanged. The
    coarse mesh's B24 and B42 differ by up to 90 % of B24."""
    out = ds.copy()
    for key in ("added_mass", "radiation_damping"):
        da = ds[key]
        tr = da.rename(influenced_dof="radiating_dof", radiating_dof="influenced_dof")
        out[key] = 0.5 * (da + tr.transpose(*da.dims))
    return out


def test_netcdf_and_wamit_files_give_the_same_motions(ds, tmp_path):
    """The same data written by Capytaine's netCDF writer (complex split on a 're'/'im'
    dimension) and by its WAMIT writer (.1/.3/.hst nondimensional, e^{+iwt}, BETA in deg)
    plus our mass TOML read back to the same RAOs. 1e-4: WAMIT's text files keep 7
    significant digits (the period column too); netCDF is exact (1e-12)."""
    from capytaine.io.wamit import export_to_wamit

    sym = _symmetrised(ds)
    db = load_hydro(sym)
    nc = tmp_path / "barge.nc"
    cpt.export_dataset(str(nc), sym)
    db_nc = load_hydro(nc)
    export_to_wamit(sym, str(tmp_path / "barge"), exports=("1", "3", "hst"))
    (tmp_path / "barge.toml").write_text(
        "[wamit]\nname = 'barge'\nlength_scale = 1.0\nrho = 1025.0\ng = 9.81\n"
        "[mass]\nmatrix = " + str(db.mass_matrix.tolist()) + "\n")
    db_w, rep = load_hydro_with_report(tmp_path / "barge.1")
    assert rep.added_mass_inf.startswith("from the data")   # the PER = 0 rows
    for mu in MU:
        x, _ = database_rao(db, db.omega, mu, 0.0)
        x_nc, _ = database_rao(db_nc, db.omega, mu, 0.0)
        x_w, _ = database_rao(db_w, db_w.omega, mu, 0.0)
        scale = np.max(np.abs(x), axis=0) + 1e-12
        assert np.all(np.abs(x_nc - x) <= 1e-12 * scale + 1e-15)
        assert np.all(np.abs(x_w - x) <= 1e-4 * scale)
