"""STF transom-stern terms (Salvesen, Tuck & Faltinsen 1970): the end terms of the strip
integrals at the aft section x_A, in radiation and excitation, behind `transom=True`.

Hull: the built-in `transom_box` (rectangular sections, full-beam transom at x_A = -30 m,
pointed bow). Its sections are taken as Lewis forms here (sections_method="lewis") to keep
the file fast: every assertion below is an identity or a sign of the transom terms, which
hold whatever the 2-D coefficients of the aft section are.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from seakeep_model.cli import main
from seakeep_model.errors import SeakeepError
from seakeep_model.strip.build import hydro_database, rao_table, strip_model_for
from seakeep_model.strip.model import strip_model
from seakeep_model.strip.rao import solve_rao

WE = np.array([0.5, 0.9, 1.3, 2.0])   # rad/s, around the heave resonance (~1.3 rad/s)
U = 5.0                               # m/s, Fn = 0.21 for L = 60 m


@pytest.fixture(scope="module")
def box():
    base = strip_model_for("transom_box", "stf", (0.3, 4.0), n_sections_grid=40,
                           sections_method="lewis", roll_damping=None)
    return base, strip_model(base.ship, "stf", "nsm", roll_damping=None, transom=True)


@pytest.fixture(scope="module")
def wigley():
    base = strip_model_for("wigley", "stf", (0.3, 4.0), n_sections_grid=40, roll_damping=None)
    return base, strip_model(base.ship, "stf", "nsm", roll_damping=None, transom=True)


def _transom_part(pair, speed, we=WE):
    base, tr = pair
    a0, b0 = base.matrices(we, speed)
    a1, b1 = tr.matrices(we, speed)
    return a1 - a0, b1 - b0


def test_transom_terms_are_the_stf_table_entries(box):
    """Every transom entry written out as in STF's table of coefficients (DESIGN signs,
    which equal STF's for heave-pitch; sway-roll couplings are -a24, -b24 of the sections)."""
    da, db = _transom_part(box, U)
    ship = box[0].ship
    xa = ship.x[0]
    s = {k: v[0] for k, v in ship.table.at(WE).items()}
    w2 = WE**2
    a33, b33, a22, b22, a44, b44 = s["a33"], s["b33"], s["a22"], s["b22"], s["a44"], s["b44"]
    q, r = -s["a24"], -s["b24"]
    expect_a = {(2, 2): -U * b33 / w2,
                (2, 4): U * xa * b33 / w2 - U**2 * a33 / w2,
                (4, 2): U * xa * b33 / w2,
                (4, 4): -U * xa**2 * b33 / w2 + U**2 * xa * a33 / w2,
                (1, 1): -U * b22 / w2,
                (1, 5): -U * xa * b22 / w2 + U**2 * a22 / w2,
                (5, 1): -U * xa * b22 / w2,
                (5, 5): -U * xa**2 * b22 / w2 + U**2 * xa * a22 / w2,
                (1, 3): -U * r / w2, (3, 1): -U * r / w2,
                (3, 3): -U * b44 / w2,
                (3, 5): -U * xa * r / w2 + U**2 * q / w2,
                (5, 3): -U * xa * r / w2}
    expect_b = {(2, 2): U * a33,
                (2, 4): -U * xa * a33 - U**2 * b33 / w2,
                (4, 2): -U * xa * a33,
                (4, 4): U * xa**2 * a33 + U**2 * xa * b33 / w2,
                (1, 1): U * a22,
                (1, 5): U * xa * a22 + U**2 * b22 / w2,
                (5, 1): U * xa * a22,
                (5, 5): U * xa**2 * a22 + U**2 * xa * b22 / w2,
                (1, 3): U * q, (3, 1): U * q,
                (3, 3): U * a44,
                (3, 5): U * xa * q + U**2 * r / w2,
                (5, 3): U * xa * q}
    scale_a = np.max(np.abs(da)) + 1.0
    scale_b = np.max(np.abs(db)) + 1.0
    for i in range(6):
        for j in range(6):
            # same sums in another order: rounding only (1e-12 of the largest entry)
            np.testing.assert_allclose(da[:, i, j], expect_a.get((i, j), 0.0), rtol=0,
                                       atol=1e-12 * scale_a, err_msg=f"A{i + 1}{j + 1}")
            np.testing.assert_allclose(db[:, i, j], expect_b.get((i, j), 0.0), rtol=0,
                                       atol=1e-12 * scale_b, err_msg=f"B{i + 1}{j + 1}")
    assert np.all(a33 > 0) and np.all(b33 > 0)   # a real transom: the terms are not zero


def test_transom_terms_vanish_at_zero_speed(box):
    base, tr = box
    a0, b0 = base.matrices(WE, 0.0)
    a1, b1 = tr.matrices(WE, 0.0)
    # exact: every transom term carries a factor U or U^2
    np.testing.assert_array_equal(a1, a0)
    np.testing.assert_array_equal(b1, b0)
    # zero-speed reciprocity is therefore untouched (rounding of the strip sums only)
    np.testing.assert_allclose(a1, np.swapaxes(a1, 1, 2), rtol=0, atol=1e-9 * np.abs(a1).max())
    np.testing.assert_allclose(b1, np.swapaxes(b1, 1, 2), rtol=0, atol=1e-9 * np.abs(b1).max())
    w, mu = np.array([0.6, 1.0]), np.array([150.0, 180.0])
    f0, _ = base.excitation(w, mu, np.array([0.0]))
    f1, _ = tr.excitation(w, mu, np.array([0.0]))
    np.testing.assert_array_equal(f1, f0)


def test_dry_aft_section_gives_exactly_no_transom_terms(wigley):
    # the Wigley hull ends in a point (beam = draft = 0 at x_A): its sectional coefficients
    # and Smith factor there are exactly zero, so transom=True changes nothing, bit for bit
    base, tr = wigley
    for speed in (0.0, 4.0, 8.0):
        a0, b0 = base.matrices(WE, speed)
        a1, b1 = tr.matrices(WE, speed)
        np.testing.assert_array_equal(a1, a0)
        np.testing.assert_array_equal(b1, b0)
    w, mu, u = np.array([0.4, 0.9]), np.array([120.0, 180.0]), np.array([0.0, 6.0])
    np.testing.assert_array_equal(tr.excitation(w, mu, u)[0], base.excitation(w, mu, u)[0])


def test_transom_breaks_timman_newman_symmetry_by_its_end_terms_only(box):
    """Without end terms STF's coefficients satisfy Timman & Newman's A_jk(U) = A_kj(-U);
    the transom terms do not (reversing U would put the separating end at the bow), and the
    defect is exactly the non-reciprocal part of the end terms."""
    base, tr = box
    ship = base.ship
    xa = ship.x[0]
    s = {k: v[0] for k, v in ship.table.at(WE).items()}
    w2 = WE**2
    for model in (base, tr):
        rad = model.radiation(WE)
        a_p, b_p = rad.at(U)
        a_m, b_m = rad.at(-U)
        d_a35 = a_p[:, 2, 4] - a_m[:, 4, 2]
        d_b35 = b_p[:, 2, 4] - b_m[:, 4, 2]
        d_a26 = a_p[:, 1, 5] - a_m[:, 5, 1]
        if model.transom:
            np.testing.assert_allclose(d_a35, 2 * U * xa * s["b33"] / w2 - U**2 * s["a33"] / w2,
                                       rtol=1e-9)
            np.testing.assert_allclose(d_b35, -2 * U * xa * s["a33"] - U**2 * s["b33"] / w2,
                                       rtol=1e-9)
            np.testing.assert_allclose(d_a26, -2 * U * xa * s["b22"] / w2 + U**2 * s["a22"] / w2,
                                       rtol=1e-9)
        else:
            # identity of the strip sums: rounding only
            scale = np.abs(a_p[:, 2, 4]).max()
            np.testing.assert_allclose(d_a35, 0.0, atol=1e-12 * scale)
            np.testing.assert_allclose(d_b35, 0.0, atol=1e-12 * np.abs(b_p[:, 2, 4]).max())
            np.testing.assert_allclose(d_a26, 0.0, atol=1e-12 * np.abs(a_p[:, 1, 5]).max())


def test_transom_force_is_one_section_reacting_to_its_own_velocity(box):
    # K_T = -we^2 A_T + i we B_T = U P Z_A (i we P^T + U D): in heave-pitch it is rank one
    # (one section, one vertical force): its 2x2 determinant vanishes to rounding, while
    # the full heave-pitch K (strip integral over many sections) is far from singular.
    da, db = _transom_part(box, U)
    k = -(WE**2)[:, None, None] * da + 1j * WE[:, None, None] * db
    kv = k[:, [2, 4]][:, :, [2, 4]]
    det = kv[:, 0, 0] * kv[:, 1, 1] - kv[:, 0, 1] * kv[:, 1, 0]
    norm = np.abs(kv[:, 0, 0] * kv[:, 1, 1]) + np.abs(kv[:, 0, 1] * kv[:, 1, 0])
    assert np.max(np.abs(det) / norm) < 1e-12
    # sway-roll-yaw: the section has two local dofs (sway, roll), so the 3x3 block is rank 2
    kl = k[:, [1, 3, 5]][:, :, [1, 3, 5]]
    sv = np.linalg.svd(kl, compute_uv=False)
    assert np.all(sv[:, 2] < 1e-12 * sv[:, 0]) and np.all(sv[:, 1] > 1e-6 * sv[:, 0])


def test_transom_adds_heave_damping_u_a33_and_lowers_the_heave_resonance(box):
    """The transom sheds the strips' added momentum a33 V into the wake at the rate U:
    the hull feels -U a33_A V_A, a damping U a33_A > 0 in heave (power absorbed
    1/2 we^2 U a33_A |eta3|^2 > 0). With it the heave resonance in head seas is lower."""
    base, tr = box
    da, db = _transom_part(box, U)
    a33_aft = base.ship.table.at(WE)["a33"][0]
    np.testing.assert_allclose(db[:, 2, 2], U * a33_aft, rtol=1e-12)
    assert np.all(db[:, 2, 2] > 0) and np.all(db[:, 3, 3] > 0) and np.all(db[:, 1, 1] > 0)
    # roll and sway too: B44 += U a44_A, B22 += U a22_A, both > 0 (same momentum argument)
    w = np.linspace(0.6, 1.2, 25)            # head-seas heave resonance at w ~ 0.9 (we ~ 1.3)
    r0 = np.abs(solve_rao(base, w, [180.0], [U])["rao"].values[0, 0, :, 2])
    r1 = np.abs(solve_rao(tr, w, [180.0], [U])["rao"].values[0, 0, :, 2])
    # measured: peak 1.98 -> 1.69 m/m at U = 5 m/s; asserted: a drop of at least 8 %,
    # which no grid or section-fit detail can produce on its own
    assert r1.max() < 0.92 * r0.max()
    # ... while in long waves the ship still rides the wave (heave -> 1, either way)
    rl = np.abs(solve_rao(tr, [0.1], [180.0], [U])["rao"].values[0, 0, 0, 2])
    assert abs(rl - 1.0) < 2e-2   # O((w/w_n)^2) and O(k T) corrections, ~1 % at w = 0.1


def test_transom_excitation_is_the_end_term_of_the_diffraction_integral(box):
    """F_T = U P Z_A v_A, Z = a + b/(i we): on the rectangular transom the incident
    velocities are closed forms: w_down = -i w h3 E0, E0 = exp(-i k x_A cos mu), with the
    Smith factor of a rectangle h3 = exp(-kT) sin(k sin mu B/2)/(k sin mu B/2); sway
    v = w sin mu exp(-kT/2) E0."""
    base, tr = box
    ship = base.ship
    xa, t = ship.x[0], ship.draft[0]
    w, mu = np.array([0.5, 0.8, 1.1]), np.array([150.0, 180.0])
    f0, we = base.excitation(w, mu, np.array([U]))
    f1, _ = tr.excitation(w, mu, np.array([U]))
    df = (f1 - f0)[0]                                    # (H, W, 6)
    k = w**2 / ship.g
    s = {n: v[0] for n, v in ship.table.at(we[0]).items()}        # (H, W)
    zi = 1.0 / (1j * we[0])
    m = np.deg2rad(mu)[:, None]
    e0 = np.exp(-1j * k * xa * np.cos(m))
    half = ship.beam[0] / 2
    smith = np.exp(-k * t) * np.sinc(k * np.sin(m) * half / np.pi)   # depth and breadth
    w_down = -1j * w * smith * e0
    v_y = w * np.sin(m) * np.exp(-k * t / 2) * e0
    heave = U * (s["a33"] + s["b33"] * zi) * w_down
    sway = U * (s["a22"] + s["b22"] * zi) * v_y
    roll = -U * (s["a24"] + s["b24"] * zi) * v_y
    # Gauss quadrature of a constant pressure on the flat bottom: rounding only
    for dof, value in ((2, heave), (4, -xa * heave), (1, sway), (5, xa * sway), (3, roll)):
        np.testing.assert_allclose(df[..., dof], value, rtol=1e-10, atol=1e-9)
    np.testing.assert_array_equal(df[..., 0], 0.0)
    # head seas: nothing lateral (sin(pi) = 1.2e-16 in floating point: rounding only)
    assert np.max(np.abs(df[1][:, [1, 3, 5]])) < 1e-12 * np.max(np.abs(df[1][:, 2]))


def test_transom_radiation_and_excitation_cancel_for_a_ship_riding_long_waves(box):
    """Relative-motion check of the pair: the transom force is -U P Z_A (V_A - v_A). A ship
    that follows a long wave rigidly (heave = -zeta, pitch = slope) moves with the water at
    the transom to O(kT), so radiation and excitation transom parts cancel to that order."""
    base, tr = box
    ship = base.ship
    t = ship.draft[0]
    for w in (0.05, 0.1):
        k = w**2 / ship.g
        f0, we = base.excitation(np.array([w]), np.array([180.0]), np.array([U]))
        f1, _ = tr.excitation(np.array([w]), np.array([180.0]), np.array([U]))
        f_t = (f1 - f0)[0, 0, 0]
        eta = np.zeros(6, complex)
        eta[2], eta[4] = -1.0, 1j * k            # mu = 180: zeta = exp(i(we t + k x))
        da, db = _transom_part(box, U, we[0, 0])
        k_t = -we[0, 0, 0] ** 2 * da[0] + 1j * we[0, 0, 0] * db[0]
        residual = f_t - k_t @ eta               # F_T(exc) + F_T(rad) = F_T - K_T eta
        rel = np.abs(residual[[2, 4]]) / np.abs(f_t[[2, 4]])
        # leading errors: the Smith factor exp(-kT) ~ 1 - kT and the rigid-body fit of the wave
        # at the transom, (k x_A)^2/2 (< kT for w <= 0.1 here): bound 2 kT
        assert np.all(rel < 2 * k * t)


def test_bad_transom_option_is_a_seakeep_error(box):
    ship = box[0].ship
    for bad in ("yes", 1, None):
        with pytest.raises(SeakeepError, match="transom"):
            strip_model(ship, "stf", "nsm", roll_damping=None, transom=bad)
    with pytest.raises(SeakeepError, match="STF"):
        strip_model(ship, "osm", "osm", roll_damping=None, transom=True)
    with pytest.raises(SeakeepError, match="transom"):
        rao_table("wigley", omega=[0.5], heading_deg=[180.0], speed=[1.0], transom="on")
    with pytest.raises(SeakeepError, match="STF"):
        strip_model_for("wigley", "osm", (0.3, 3.0), transom=True)
    with pytest.raises(SeakeepError, match="given model has transom=False"):
        hydro_database("transom_box", model=box[0], transom=True)


def test_cli_transom_flag(capsys):
    args = ["rao", "wigley", "--speed", "5", "--heading", "150", "--omega", "0.4:1.2:3",
            "--json"]
    assert main(args) == 0
    plain = json.loads(capsys.readouterr().out)
    assert main(args + ["--transom"]) == 0
    with_t = json.loads(capsys.readouterr().out)
    assert plain["transom"] is False and with_t["transom"] is True
    # pointed stern: identical RAOs (the option is threaded, and exact for a dry aft end)
    assert with_t["dofs"] == plain["dofs"]
    assert main(["rao", "wigley", "--transom", "--method", "osm", "--omega", "0.4:1.2:3"]) != 0
    assert "STF" in capsys.readouterr().err
