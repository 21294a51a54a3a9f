"""hydro_import: a real Capytaine dataset (coarse box barge) -> HydroDatabase -> model / FMU.

One Capytaine run per module (fixture, ~2 s): a 20 x 8 x 2 m box barge, 68 hull panels and a
27-panel lid at z = -0.2 m (irregular-frequency removal), 14 frequencies 0.3..2.25 rad/s
plus omega = inf, two wave directions; then the same data through Capytaine's own netCDF
and WAMIT writers. A second, lid-less run shows the irregular frequency (2.46 rad/s for
this box: omega^2 = g k coth(k T), k = pi sqrt(1/L^2 + 1/B^2)).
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


def barge_dataset(omega=OMEGA, mu=MU, lid: bool = True) -> xr.Dataset:
    cpt.set_logging("ERROR")
    mesh = cpt.mesh_parallelepiped(size=(L, B, 2 * T), center=(0, 0, 0), resolution=(10, 4, 2),
                                   name="barge").immersed_part()
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=mesh.generate_lid(z=-0.1 * T) if lid else None,
                            dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, -0.5), name="barge")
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


# ---- time domain (symbolic model) and FMU against Capytaine's RAO -------------------------

CASES = ((135.0, 0.75), (90.0, 1.35))   # oblique below heave resonance; beam at roll resonance
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")


@pytest.fixture(scope="module")
def model(db):
    from seakeep_model.symbolic import ModelOptions, build_model

    return build_model(db, ModelOptions(fit_max_order=6))


def harmonic_fit(t, y, w):
    """c of y ~ Re{c e^{i w t}} + offset + drift (least squares)."""
    basis = np.column_stack([np.cos(w * t), -np.sin(w * t), np.ones_like(t), t])
    coef = np.linalg.lstsq(basis, y, rcond=None)[0]
    return coef[0] + 1j * coef[1]


def fitted_rao(db, rad, mu, w):
    """Steady state of the fitted model: (-w^2 (M + A_inf) + i w K_fit(iw) + C) x = X."""
    k = rad.kernel(np.array([w]))[0]
    z = -(w**2) * (db.mass_matrix + rad.a_inf) + 1j * w * k + db.restoring
    x_exc = db.excitation[0, list(db.heading_deg).index(mu), list(db.omega).index(w)]
    return np.linalg.solve(z, x_exc)


def significant(ref):
    """DOFs whose response is not zero by symmetry (> 1e-6 of the largest)."""
    return [j for j in range(6) if abs(ref[j]) > 1e-6 * np.max(np.abs(ref))]


def test_time_domain_matches_capytaine_rao(ds, db, model):
    """Regular wave, zero speed, through the symbolic model's Python simulator (SDIRK2,
    100 steps per period, 45 periods, 5-period ramp, amplitude/phase by least squares over the
    last 12 periods): every non-zero dof within 3 % of Capytaine's own RAO (complex error,
    amplitude AND phase). Budget, measured per dof (the two parts hit different dofs):
    the radiation fit changes the steady RAO by at most 2.5 % at these points (asserted
    first, from the fitted kernel in the frequency domain; worst: heave at 1.35 rad/s, 2.2 %,
    roll there 0.1 %); SDIRK2 at 100 steps per period is amplified by the lightly damped roll
    resonance (1.40 rad/s) to 1.5-2.0 % on roll and sway at 1.35 rad/s (0.5 % at 200 steps,
    0.4 % with Radau), < 0.03 % elsewhere. Heave/pitch fits of this coarse data are 5-15 %
    (weighted L2) and reach 4-7 % RAO error near heave resonance (1.5-1.8 rad/s), so the
    cases avoid it: a limitation of motion.radiation's fit, not of the import."""
    from seakeep_model.motion.timedomain import regular_wave, simulate

    for mu, w in CASES:
        ref = capytaine_rao(ds, mu)[list(OMEGA).index(w)]
        pred = fitted_rao(db, model.radiation, mu, w)
        for j in significant(ref):
            assert abs(pred[j] - ref[j]) < 0.025 * abs(ref[j]), (mu, w, DOFS[j])
        period = 2 * np.pi / w
        res = simulate(model, 45 * period, period / 100, waves=regular_wave(1.0, w, mu),
                       ramp_time=5 * period)
        t = res.time.values
        tail = t > 33 * period
        for j in significant(ref):
            c = harmonic_fit(t[tail], res[f"motion.{DOFS[j]}"].values[tail], w)
            assert abs(c - ref[j]) < 0.03 * abs(ref[j]), (mu, w, DOFS[j], c, ref[j])


def test_fmu_matches_capytaine_rao(ds, model, tmp_path):
    """The FMU built from the imported model (FMI 2, Co-Simulation, FMPy) reproduces
    Capytaine's RAO in the beam-sea roll-resonance case within 3 % (the budget of the
    Python-simulator test; the FMU runs the same SDIRK2 scheme at solver.max_step 0.05 s,
    93 steps per period here)."""
    build_fmu = pytest.importorskip("build_fmu").build_fmu
    fmpy = pytest.importorskip("fmpy")
    mu, w = CASES[1]
    path = build_fmu(model, tmp_path / "barge.fmu", 2)
    period = 2 * np.pi / w
    names = [f"motion.{d}" for d in DOFS]
    res = fmpy.simulate_fmu(str(path), stop_time=45 * period, output_interval=period / 50,
                            start_values={"wave.amplitude": 1.0, "wave.omega": w,
                                          "wave.heading": mu}, output=names)
    ref = capytaine_rao(ds, mu)[list(OMEGA).index(w)]
    t = res["time"]
    tail = t > 33 * period
    for j in significant(ref):
        c = harmonic_fit(t[tail], res[names[j]][tail], w)
        assert abs(c - ref[j]) < 0.03 * abs(ref[j]), (DOFS[j], c, ref[j])


# ---- irregular frequencies, A_inf, fit report -----------------------------------------------

@pytest.fixture(scope="module")
def ds_nolid():
    """The same barge without a lid, 0.3..3.0 rad/s every 0.3, head seas only (~1 s)."""
    return barge_dataset(omega=np.round(np.arange(0.3, 3.01, 0.3), 6), mu=(180.0,), lid=False)


def test_irregular_frequency_detected_and_truncated(ds_nolid, ds):
    """Without a lid, heave damping turns negative (-100 % of its peak) at the box's first
    irregular frequency (2.46 rad/s; the grid point 2.4): it is found, and the default
    truncation drops everything above 0.9 x 2.4 = 2.16 rad/s. The lid dataset has none.
    Below the contaminated band the lid-less import agrees with the lid import: heave
    added mass within 2 % at w <= 1.5 (the lid changes the solution only near the
    irregular frequency; 2 % covers the lid's small effect on a 68-panel mesh)."""
    db_n, rep = load_hydro_with_report(ds_nolid)
    assert 2.4 in np.round(rep.removed_omega, 6)
    assert db_n.omega[-1] < 0.9 * 2.4 and np.all(np.round(db_n.omega, 6) <= 2.1)
    _db, rep_lid = load_hydro_with_report(ds)
    assert rep_lid.removed_omega == ()
    db_keep, rep_keep = load_hydro_with_report(ds_nolid, irregular="keep")
    assert rep_keep.removed_omega == () and len(db_keep.omega) == 10
    lid = load_hydro(ds, tail=False)
    for w in (0.6, 0.9, 1.2, 1.5):
        a_n = db_n.added_mass[0][list(np.round(db_n.omega_e, 6)).index(w), 2, 2]
        a_l = lid.added_mass[0][list(np.round(lid.omega_e, 6)).index(w), 2, 2]
        assert abs(a_n - a_l) < 0.02 * abs(a_l), w


def test_added_mass_inf_estimates(ds):
    """Without Capytaine's omega = inf row, A_inf is estimated from the tail A = A_inf +
    c/w^2 over the last three frequencies (1.95..2.25 rad/s). For heave that is poor on
    this range (A33 is still at its dip, far from the asymptote): recorded in the report,
    and the estimate is below the true value. Roll (nearly constant) is within 5 %."""
    fin = ds.sel(omega=ds.omega[np.isfinite(ds.omega)])
    db_est, rep = load_hydro_with_report(fin)
    db_true = load_hydro(ds)
    assert rep.added_mass_inf.startswith("estimated from the tail")
    est, true = np.diag(db_est.added_mass_inf[0]), np.diag(db_true.added_mass_inf[0])
    assert abs(est[3] - true[3]) < 0.05 * true[3]
    assert est[2] < true[2]


def test_fit_error_is_reported_per_pair(model):
    """build_model records the fit of every significant pair (order, normalised error,
    passivity); the diagonal fits are passive (min Re K >= 0 on the dense grid, to 1e-9 of
    max |K|) and every pole is stable."""
    pairs = model.info["radiation"]["pairs"]
    assert {(p["i"], p["j"]) for p in pairs} >= {(k, k) for k in range(6)} | {(1, 3), (3, 1)}
    for p in pairs:
        assert p["max_pole_real"] < 0.0
        assert np.isfinite(p["error"]) and p["order"] >= 2
        if p["i"] == p["j"]:
            assert p["min_real_normalised"] >= -1e-9


# ---- bad or incomplete files -----------------------------------------------------------------

def test_missing_dof_single_frequency_nan_and_unknown_convention(ds):
    with pytest.raises(SeakeepError, match="Roll"):
        load_hydro(ds.sel(radiating_dof=["Surge", "Sway", "Heave", "Pitch", "Yaw"]))
    with pytest.raises(SeakeepError, match="1 frequency"):
        load_hydro(ds.isel(omega=[0]))
    bad = ds.copy(deep=True)
    bad["added_mass"][3, 2, 2] = np.nan
    with pytest.raises(SeakeepError, match=r"added mass: contains NaN.*0\.75"):
        load_hydro(bad)
    with pytest.raises(SeakeepError, match="bow"):
        load_hydro(ds, bow="+y")
    with pytest.raises(SeakeepError, match="time convention"):
        load_hydro(ds, time="exp(iwt)")
    with pytest.raises(SeakeepError, match="excitation"):
        load_hydro(ds.drop_vars(["excitation_force", "diffraction_force"]))
    with pytest.raises(SeakeepError, match="inertia_matrix"):
        load_hydro(ds.drop_vars(["inertia_matrix"]))
    real_only = ds.copy()
    real_only["excitation_force"] = np.real(ds["excitation_force"])
    with pytest.raises(SeakeepError, match="real-valued"):
        load_hydro(real_only)


def test_bad_files(tmp_path, ds):
    with pytest.raises(SeakeepError, match="unknown type"):
        load_hydro(tmp_path / "x.csv")
    with pytest.raises(SeakeepError, match="not found"):
        load_hydro(tmp_path / "missing.nc")
    (tmp_path / "junk.nc").write_text("not netcdf")
    with pytest.raises(SeakeepError, match="cannot be read"):
        load_hydro(tmp_path / "junk.nc")
    from capytaine.io.wamit import export_to_wamit

    export_to_wamit(ds, str(tmp_path / "b"), exports=("1", "3", "hst"))
    with pytest.raises(SeakeepError, match="no mass data"):
        load_hydro(tmp_path / "b.1")
    (tmp_path / "b.toml").write_text("[mass]\nmass = 3.28e5\ncog = [0, 0, -0.5]\n")
    with pytest.raises(SeakeepError, match="gyradius"):
        load_hydro(tmp_path / "b.1")
    (tmp_path / "b.toml").write_text("[mass]\nmass = 3.28e5\ncog = [0, 0, -0.5]\n"
                                     "gyradius = [2.5, 5.8, 6.2]\n")
    lines = (tmp_path / "b.1").read_text().splitlines()
    (tmp_path / "b.1").write_text("\n".join(ln for ln in lines if ln.split()[1:3] != ["4", "4"]))
    with pytest.raises(SeakeepError, match="roll"):
        load_hydro(tmp_path / "b.1")
    (tmp_path / "b.1").write_text("\n".join(lines[:3] + ["0.5 1 x 0.1 0.2"]))
    with pytest.raises(SeakeepError, match="line 4: not numeric"):
        load_hydro(tmp_path / "b.1")


def test_bow_at_minus_x_is_the_half_turn_about_the_vertical(ds, db):
    """The same box data read with bow = "-x" (Capytaine x aft, y starboard) describe the
    ship turned 180 deg about the vertical: beta = -90, -135 deg become mu = 90, 45 deg
    (mu = 180 + beta), and surge, sway, roll, pitch change sign (heave, yaw do not). The box
    is symmetric fore-aft and port-starboard, so RAO_-x(mu) = D RAO_+x(180 - mu) with
    D = diag(-1, 1, 1, 1, -1, -1) (the half turn composed with the port-starboard mirror);
    1e-9: exact algebra."""
    db_m = load_hydro(ds, bow="-x")
    assert db_m.heading_deg.tolist() == [45.0, 90.0]
    d = np.array([-1.0, 1.0, 1.0, 1.0, -1.0, -1.0])
    for mu in (45.0, 90.0):
        x_m, _ = database_rao(db_m, db.omega, mu, 0.0)
        x_p, _ = database_rao(db, db.omega, 180.0 - mu, 0.0)
        scale = np.max(np.abs(x_p), axis=0)
        assert np.all(np.abs(x_m - d * x_p) <= 1e-9 * scale + 1e-12)  # + zeros by symmetry


def test_wamit_nondimensionalisation_with_ulen(db, tmp_path):
    """WAMIT files written by hand from the body-axes database with ULEN = 2.5 m and
    frequencies in the first column (IPEROUT = 2): Abar = A / (rho L^k), Bbar = B / (rho w
    L^k), k = 3 + number of rotational indices; Xbar = X / (rho g L^m), m = 2 + rotational;
    Cbar = C / (rho g L^(2 + rotational)); WAMIT axes (y port, z up) by the dof signs,
    BETA = -mu. Reading them back gives the database's numbers to the 9 digits written."""
    ulen, rho, g = 2.5, 1025.0, 9.81
    rot = np.array([0, 0, 0, 1, 1, 1])
    lines1, lines3, linesh = [], [], []
    a_inf = S[:, None] * db.added_mass_inf[0] * S[None, :]
    for i in range(6):
        for j in range(6):
            k = 3 + rot[i] + rot[j]
            lines1.append(f"0.0 {i + 1} {j + 1} {a_inf[i, j] / (rho * ulen**k):.9e}")
            c = S[i] * db.restoring[i, j] * S[j] / (rho * g * ulen ** (2 + rot[i] + rot[j]))
            linesh.append(f"{i + 1} {j + 1} {c:.9e}")
    n = len(db.omega)  # the excitation grid = the data frequencies (no tail)
    for kw, w in enumerate(db.omega_e[:n]):
        a = S[:, None] * db.added_mass[0, kw] * S[None, :]
        b = S[:, None] * db.damping[0, kw] * S[None, :]
        for i in range(6):
            for j in range(6):
                k = 3 + rot[i] + rot[j]
                lines1.append(f"{w:.9e} {i + 1} {j + 1} {a[i, j] / (rho * ulen**k):.9e} "
                              f"{b[i, j] / (rho * w * ulen**k):.9e}")
        for h, mu in enumerate(db.heading_deg):
            x = S * db.excitation[0, h, kw]
            for i in range(6):
                xb = x[i] / (rho * g * ulen ** (2 + rot[i]))
                lines3.append(f"{w:.9e} {-mu:.6f} {i + 1} {abs(xb):.9e} "
                              f"{np.degrees(np.angle(xb)):.6f} {xb.real:.9e} {xb.imag:.9e}")
    for ext, lines in ((".1", lines1), (".3", lines3), (".hst", linesh)):
        (tmp_path / f"run{ext}").write_text("\n".join(lines) + "\n")
    (tmp_path / "run.toml").write_text(
        f"[wamit]\nlength_scale = {ulen}\nfirst_column = 'omega'\n"
        f"[mass]\nmatrix = {db.mass_matrix.tolist()}\n")
    db_w = load_hydro(tmp_path / "run.3", tail=False)
    np.testing.assert_allclose(db_w.omega, db.omega, rtol=1e-8)
    np.testing.assert_allclose(db_w.added_mass[0], db.added_mass[0, :n], rtol=1e-7,
                               atol=1e-7 * np.max(np.abs(db.added_mass[0])))
    np.testing.assert_allclose(db_w.damping[0], db.damping[0, :n], rtol=1e-7,
                               atol=1e-7 * np.max(np.abs(db.damping[0])))
    np.testing.assert_allclose(db_w.restoring, db.restoring, rtol=1e-7, atol=1e-3)
    np.testing.assert_allclose(db_w.excitation, db.excitation, rtol=1e-7,
                               atol=1e-7 * np.max(np.abs(db.excitation)))
    assert db_w.heading_deg.tolist() == db.heading_deg.tolist()


def test_period_as_frequency_dimension_and_extra_dimensions(ds, db):
    """A dataset indexed by period (Capytaine's other frequency types) reads to the same
    database; a second rho value is refused by name."""
    by_period = ds.swap_dims({"omega": "period"})
    db_p = load_hydro(by_period)
    np.testing.assert_allclose(db_p.omega, db.omega, rtol=1e-12)
    np.testing.assert_allclose(db_p.excitation, db.excitation, rtol=1e-12)
    two_rho = xr.concat([ds, ds.assign_coords(rho=1000.0)], dim="rho")
    with pytest.raises(SeakeepError, match="rho"):
        load_hydro(two_rho)


def test_seakeep_build_hydro_flag_makes_a_valid_fmu(ds, tmp_path):
    """`seakeep build box --hydro barge.nc`: the panel-code database, not strip theory, goes
    into the FMU (its documentation names the import), and FMPy validates it."""
    from fmpy.validation import validate_fmu

    from seakeep_model.cli import main

    nc = tmp_path / "barge.nc"
    cpt.export_dataset(str(nc), ds)
    out = tmp_path / "barge.fmu"
    assert main(["build", "box", "--hydro", str(nc), "-o", str(out), "-q"]) == 0
    assert validate_fmu(str(out)) == []
    import zipfile

    with zipfile.ZipFile(out) as z:
        doc = z.read("documentation/index.html").decode()
    assert "capytaine" in doc.lower() or str(nc) in doc


def test_seakeep_build_hydro_flag_errors(tmp_path, capsys):
    from seakeep_model.cli import main

    assert main(["build", "box", "--hydro", str(tmp_path / "missing.nc"), "-q"]) == 2
    assert "no such file" in capsys.readouterr().err
    assert main(["build", "box", "--hydro", "x.nc", "--model", "nonlinear", "-q"]) == 2
    assert "linear model only" in capsys.readouterr().err
