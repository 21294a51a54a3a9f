"""Strip theory with the real section hydrodynamics: long-wave limits, excitation by
pressure integration, the book's 19.2 ft model (Bhattacharyya Ch. 4) and database packing."""

from __future__ import annotations

import numpy as np
import pytest

from seakeep_model import units
from seakeep_model.hull import load_hull
from seakeep_model.strip.build import hydro_database, strip_model_for
from seakeep_model.strip.excitation import froude_krylov_sections
from seakeep_model.strip.rao import amplitude_phase, load_rao, point_motion, save_rao, solve_rao

MIRROR = np.array([1, -1, 1, -1, 1, -1])  # port/starboard reflection of the 6 dofs


@pytest.fixture(scope="module")
def wigley():
    return strip_model_for("wigley", "stf", (0.02, 4.0), roll_damping=None)


def test_long_waves_head_seas_heave_follows_wave_pitch_follows_slope(wigley):
    w = np.array([0.03, 0.05])
    ds = solve_rao(wigley, w, [180.0], [0.0, 5.0])
    amp, ph = amplitude_phase(ds["rao"])
    k = ds["k"].values
    # Heave is +down: the ship rides the wave, heave = -zeta (amplitude 1, phase 180 deg).
    # Corrections are O((w/w_heave)^2) ~ 0.3 % at w = 0.05 rad/s; 1 % allows for that.
    np.testing.assert_allclose(amp.sel(dof="heave").values, 1.0, rtol=1e-2)
    np.testing.assert_allclose(np.abs(ph.sel(dof="heave").values), 180.0, atol=1.0)
    # Pitch (bow-up) follows the slope: amplitude k, leading the elevation by 90 deg.
    np.testing.assert_allclose(amp.sel(dof="pitch").values / k, 1.0, rtol=1e-2)
    np.testing.assert_allclose(ph.sel(dof="pitch").values, 90.0, atol=1.0)
    # head seas excite nothing lateral on a symmetric hull (exactly zero up to rounding)
    assert np.max(amp.sel(dof=["sway", "roll", "yaw"]).values) < 1e-12


def test_long_waves_beam_seas_roll_follows_wave_slope(wigley):
    w = np.array([0.03, 0.05])
    ds = solve_rao(wigley, w, [90.0], [0.0])
    amp, ph = amplitude_phase(ds["rao"])
    k = ds["k"].values
    # Roll (stbd-down) -> the wave slope k za: waves travelling to starboard lower the
    # starboard side a quarter period ahead (phase +90). O((w/w_roll)^2) ~ 0.4 %: 1.5 %.
    np.testing.assert_allclose(amp.sel(dof="roll").values / k, 1.0, rtol=1.5e-2)
    np.testing.assert_allclose(ph.sel(dof="roll").values, 90.0, atol=1.5)
    # Sway follows the orbital displacement: amplitude 1, phase -90 deg.
    np.testing.assert_allclose(amp.sel(dof="sway").values, 1.0, rtol=1.5e-2)
    np.testing.assert_allclose(ph.sel(dof="sway").values, -90.0, atol=1.5)
    # ... and the relative motion at any point vanishes in very long waves.
    pm = point_motion(ds, [40.0, 4.0, -3.0])
    assert np.max(np.abs(pm["relative_motion"].values)) < 2e-2


def test_excitation_mirrors_port_and_starboard(wigley):
    w = np.linspace(0.3, 1.5, 7)
    f, _ = wigley.excitation(w, np.array([30.0, 120.0, 240.0, 330.0]), np.array([4.0]))
    # mu and 360 - mu are mirror images for a ship symmetric about its centre plane
    np.testing.assert_allclose(f[0, 3], f[0, 0] * MIRROR, rtol=1e-10, atol=1e-6)
    np.testing.assert_allclose(f[0, 2], f[0, 1] * MIRROR, rtol=1e-10, atol=1e-6)


def test_froude_krylov_of_a_box_section_matches_closed_form():
    model = strip_model_for("box", "stf", (0.1, 3.0), roll_damping=None)
    ship = model.ship
    rho_g = ship.rho * ship.g
    k = np.array([0.05, 0.3, 1.0])
    fk = froude_krylov_sections(ship, k, np.ones(3), np.zeros(3))   # beam seas
    i = len(ship.x) // 2
    a, t = 6.0, 3.0                                                  # half beam, draft
    fz = -2 * rho_g * np.exp(-k * t) * np.sin(k * a) / k
    fy = 2j * rho_g * np.sin(k * a) * (1 - np.exp(-k * t)) / k
    bottom = np.exp(-k * t) * (np.sin(k * a) / k**2 - a * np.cos(k * a) / k)
    side = -np.sin(k * a) * (1 / k**2 - np.exp(-k * t) * (t / k + 1 / k**2))
    mx = 2j * rho_g * (bottom + side)
    # Gauss quadrature on straight segments of length <= 0.3/k: errors ~ 1e-8 relative
    np.testing.assert_allclose(fk["fz"][i], fz, rtol=1e-6)
    np.testing.assert_allclose(fk["fy"][i], fy, rtol=1e-6)
    np.testing.assert_allclose(fk["mx"][i], mx, rtol=1e-6)
    # long-wave limits: heave force -rho g b, sway force i rho g k S (= rho S a_y)
    kk = np.array([1e-5])
    small = froude_krylov_sections(ship, kk, np.ones(1), np.zeros(1))
    np.testing.assert_allclose(small["fz"][i], -rho_g * 12.0, rtol=1e-4)
    np.testing.assert_allclose(small["fy"][i], 1j * rho_g * kk * 36.0, rtol=1e-4)


@pytest.fixture(scope="module")
def book():
    return strip_model_for("book_model", "stf", (3.0, 6.0), roll_damping=None)


def test_book_model_heave_pitch_coefficients(book):
    """Examples 4.1, 4.2, 4.12, 4.13 (19.2 ft model, we = 4.811 rad/s, lb-s-ft units).

    The book reads C from Fig. 4.4 and A-bar from Fig. 4.6 to two digits: C +-0.02..0.03
    (2-4 %), A-bar +-0.015 (A-bar^2, hence damping, +-5 %). Our Lewis sections give
    sectional a_x 4.98 / 4.13 vs the book's 5.011 / 4.295 and b_x 5.57 / 7.66 vs
    5.866 / 7.869; the integrals below agree within those reading accuracies.
    """
    a, b = book.matrices(np.array([4.811]), 0.0)
    slug_ft = units.SLUG                         # lb s^2/ft = slug -> kg
    lbs_ft = units.LB_FORCE / units.FT           # lb s/ft -> N s/m
    # Example 4.1: added mass 75.6 lb s^2/ft (0.86 of the model mass)
    assert a[0, 2, 2] / slug_ft == pytest.approx(75.6, rel=0.03)
    # Example 4.2: damping 106.67 lb s/ft
    assert b[0, 2, 2] / lbs_ft == pytest.approx(106.67, rel=0.06)
    # Examples 4.12 / 4.13 about the LCG (0.48 ft forward of midship): transfer from the
    # origin, A55' = A55 + 2 x_g A35 + x_g^2 A33 (A35 = -int x a33)
    xg = 0.48 * units.FT
    a55 = a[0, 4, 4] + 2 * xg * a[0, 2, 4] + xg**2 * a[0, 2, 2]
    b55 = b[0, 4, 4] + 2 * xg * b[0, 2, 4] + xg**2 * b[0, 2, 2]
    assert a55 / (slug_ft * units.FT**2) == pytest.approx(1368.5, rel=0.03)
    assert b55 / (lbs_ft * units.FT**2) == pytest.approx(2108.9, rel=0.06)


def test_database_packs_the_same_equations_as_the_rao_solver(wigley):
    hull = load_hull("wigley")
    db = hydro_database(hull, model=wigley, heading_deg=[90.0, 180.0], speed=[0.0])
    assert db.excitation.shape == (1, 2, len(db.omega), 6)
    # at zero speed we = w: take a wave frequency on the radiation grid and solve by hand
    j = 40
    w = db.omega_e[j]
    ds = solve_rao(wigley, [w], [90.0, 180.0], [0.0])
    f = db.excitation  # on db.omega, so recompute the excitation at w through the model
    f, _ = wigley.excitation(np.array([w]), np.array([90.0, 180.0]), np.array([0.0]))
    z = -w**2 * (db.mass_matrix + db.added_mass_at(0.0)[j]) + 1j * w * (
        db.damping_at(0.0)[j] + db.viscous_damping) + db.restoring
    x = np.linalg.solve(z, f[0, :, 0, :].T).T
    np.testing.assert_allclose(x, ds["rao"].values[0, :, 0, :], rtol=1e-9, atol=1e-14)
    # at speed: in beam seas we = w for any U, so the U and U^2 terms of the database
    # must give the solver's equations at the same grid frequency
    u = 5.0
    db_u = hydro_database(hull, model=wigley, heading_deg=[90.0], speed=[u])
    ds_u = solve_rao(wigley, [w], [90.0], [u])
    f_u, _ = wigley.excitation(np.array([w]), np.array([90.0]), np.array([u]))
    z_u = -w**2 * (db_u.mass_matrix + db_u.added_mass_at(u)[j]) + 1j * w * (
        db_u.damping_at(u)[j] + db_u.viscous_damping) + db_u.restoring
    np.testing.assert_allclose(np.linalg.solve(z_u, f_u[0, 0, 0]), ds_u["rao"].values[0, 0, 0],
                               rtol=1e-9, atol=1e-14)
    assert np.any(db_u.added_mass[1] != 0) and np.any(db_u.damping[1] != 0)
    # zero-speed added mass and damping are symmetric (reciprocity)
    np.testing.assert_allclose(db.added_mass[0], np.swapaxes(db.added_mass[0], 1, 2),
                               rtol=1e-10, atol=1e-6)


def test_netcdf_round_trip_keeps_complex_values(wigley, tmp_path):
    ds = solve_rao(wigley, [0.4, 0.8], [150.0], [0.0, 3.0])
    path = tmp_path / "rao.nc"
    save_rao(ds, path)
    back = load_rao(path)
    np.testing.assert_array_equal(back["rao"].values, ds["rao"].values)
    np.testing.assert_array_equal(back["omega_e"].values, ds["omega_e"].values)
    assert list(back["dof"].values) == list(ds["dof"].values)


def test_exciting_forces_of_the_methods_differ_only_in_pitch_and_yaw(wigley):
    from seakeep_model.strip.model import strip_model
    osm = strip_model(wigley.ship, "osm", "osm", roll_damping=None)
    w, mu, u = np.linspace(0.3, 1.5, 5), np.array([120.0, 150.0]), np.array([0.0, 6.0])
    fo, _ = osm.excitation(w, mu, u)
    fs, _ = wigley.excitation(w, mu, u)
    # Tasai section 3.4 / STF: only the yaw (and, longitudinally, pitch) moment gets the
    # extra U/(i we) int b v term; all others identical; nothing differs at zero speed
    same = [0, 1, 2, 3]
    np.testing.assert_allclose(fo[..., same], fs[..., same], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(fo[0], fs[0], rtol=1e-12, atol=1e-9)
    for dof in (4, 5):
        assert np.max(np.abs(fo[1, ..., dof] - fs[1, ..., dof])) > 1e-3 * np.max(
            np.abs(fs[1, ..., dof]))


def test_point_motion_is_rigid_body_kinematics(wigley):
    ds = solve_rao(wigley, [0.5, 0.9], [150.0], [4.0])
    p = np.array([45.0, 3.0, -4.0])
    pm = point_motion(ds, p)
    r = ds["rao"].values
    heave, roll, pitch = r[..., 2], r[..., 3], r[..., 4]
    # z (down) of a body point: heave + roll * y - pitch * x  (small rotations)
    np.testing.assert_allclose(pm["displacement"].values[..., 2],
                               heave + roll * p[1] - pitch * p[0], rtol=1e-12)
    we = ds["omega_e"].values
    np.testing.assert_allclose(pm["acceleration"].values[..., 2],
                               -(we**2) * pm["displacement"].values[..., 2], rtol=1e-12)
