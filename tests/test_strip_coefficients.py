"""Strip-theory radiation coefficients: symmetries, method differences, the Tasai Table 2
conversion, and bad input. Sectional inputs are smooth analytic stand-ins (strip_helpers)
because these assertions are identities of the strip integrals, whatever the 2-D values."""

from __future__ import annotations

import numpy as np
import pytest
from strip_helpers import synthetic_ship, synthetic_table

from seakeep_model.errors import SeakeepError
from seakeep_model.hull import load_hull
from seakeep_model.strip.radiation import (
    TASAI_NAMES,
    radiation_coefficients,
    tasai_table,
    tasai_to_dof,
)
from seakeep_model.strip.ship import StripShip, station_weights

WE = np.array([0.3, 0.6, 0.9, 1.4])


@pytest.fixture(scope="module")
def ship() -> StripShip:
    return synthetic_ship(load_hull("wigley"))


def _rad(ship, vertical, lateral, we=WE):
    sec = ship.table.at(we)
    return radiation_coefficients(ship.x, station_weights(ship.x), sec, we, vertical, lateral)


@pytest.mark.parametrize("vertical,lateral", [("osm", "osm"), ("stf", "nsm")])
def test_zero_speed_matrices_are_symmetric(ship, vertical, lateral):
    a, b = _rad(ship, vertical, lateral).at(0.0)
    # Reciprocity at U = 0 (Tasai A8, STF): exact identity of the integrals -> rounding only.
    np.testing.assert_allclose(a, np.swapaxes(a, 1, 2), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(b, np.swapaxes(b, 1, 2), rtol=1e-12, atol=1e-9)
    # fore-aft symmetric Wigley: no heave-pitch or sway-yaw coupling at zero speed
    assert np.max(np.abs(a[:, 2, 4])) < 1e-9 * np.max(np.abs(a[:, 2, 2])) * ship.ship_length


def test_speed_terms_are_antisymmetric_cross_couplings(ship):
    # The U-proportional damping (B1) is antisymmetric in heave-pitch and sway-yaw (STF).
    b1 = _rad(ship, "stf", "nsm").damping[1]
    for i, j in ((2, 4), (1, 5), (3, 5)):
        np.testing.assert_allclose(b1[:, i, j], -b1[:, j, i], rtol=1e-12)
        assert np.all(b1[:, i, j] != 0)


def test_tasai_osm_nsm_differ_only_in_the_yaw_coefficients_the_paper_names(ship):
    # x_b from G, 1.7 m forward of midship: the fore-aft symmetric hull would otherwise hide
    # the O.S.M. term -V int N x_b dx of a23
    x, w = ship.x - 1.7, station_weights(ship.x)
    sec = ship.table.at(WE)
    kw = dict(speed=2.5, o1g=0.4, mass=ship.mass, jz=1e9, jx=1e7, w_gm=3e7)
    osm = tasai_table(x, w, sec, WE, method="osm", **kw)
    nsm = tasai_table(x, w, sec, WE, method="nsm", **kw)
    differ = {k for k in TASAI_NAMES if not np.allclose(osm[k], nsm[k], rtol=1e-12, atol=0)}
    assert differ == {"a22", "a23", "b23", "c23"}  # Tasai 1971, section 3.3
    zero = tasai_table(x, w, sec, WE, method="osm", **{**kw, "speed": 0.0})
    zero_n = tasai_table(x, w, sec, WE, method="nsm", **{**kw, "speed": 0.0})
    for k in TASAI_NAMES:  # the methods coincide at zero speed
        np.testing.assert_allclose(zero[k], zero_n[k], rtol=1e-12, atol=1e-12)
    # Tasai A8: at V = 0 these vanish and the cross terms are symmetric
    for k in ("a13", "b13", "c13", "b33", "c33"):
        assert np.all(zero[k] == 0)
    for p, q in (("c21", "b11"), ("c22", "b12"), ("b21", "c31"), ("b22", "c32"),
                 ("b31", "c11"), ("b32", "c12")):
        np.testing.assert_allclose(zero[p], zero[q], rtol=1e-12)


def test_nsm_equals_stf_yaw_without_end_terms(ship):
    # Folded N.S.M. yaw: A66 = int m'x^2 + V^2/we^2 int m', B66 = int N x^2 + V^2/we^2 int N
    u = 3.0
    a, b = _rad(ship, "stf", "nsm").at(u)
    w, x = station_weights(ship.x), ship.x
    sec = ship.table.at(WE)
    np.testing.assert_allclose(a[:, 5, 5], (w * x**2) @ sec["a22"] + u**2 / WE**2 *
                               (w @ sec["a22"]), rtol=1e-12)
    np.testing.assert_allclose(b[:, 5, 5], (w * x**2) @ sec["b22"] + u**2 / WE**2 *
                               (w @ sec["b22"]), rtol=1e-12)
    # STF A26/A62 = int x a22 +- U/we^2 B22, B26/B62 = int x b22 -+ U A22
    np.testing.assert_allclose(a[:, 1, 5], (w * x) @ sec["a22"] + u / WE**2 * (w @ sec["b22"]),
                               rtol=1e-12)
    np.testing.assert_allclose(a[:, 5, 1], (w * x) @ sec["a22"] - u / WE**2 * (w @ sec["b22"]),
                               rtol=1e-12)
    np.testing.assert_allclose(b[:, 1, 5], (w * x) @ sec["b22"] - u * (w @ sec["a22"]),
                               rtol=1e-12)
    # heave-pitch STF: A35 = -int x a33 - U/we^2 B33, A53 = -int x a33 + U/we^2 B33
    np.testing.assert_allclose(a[:, 2, 4], -(w * x) @ sec["a33"] - u / WE**2 * (w @ sec["b33"]),
                               rtol=1e-12)
    np.testing.assert_allclose(a[:, 4, 2], -(w * x) @ sec["a33"] + u / WE**2 * (w @ sec["b33"]),
                               rtol=1e-12)
    np.testing.assert_allclose(b[:, 4, 4], (w * x**2) @ sec["b33"] + u**2 / WE**2 *
                               (w @ sec["b33"]), rtol=1e-12)


def test_osm_and_stf_heave_equation_agree_pitch_differs(ship):
    u = 4.0
    ao, bo = _rad(ship, "osm", "osm").at(u)
    asf, bsf = _rad(ship, "stf", "nsm").at(u)
    np.testing.assert_allclose(ao[:, 2, :], asf[:, 2, :], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(bo[:, 2, :], bsf[:, 2, :], rtol=1e-12, atol=1e-9)
    assert not np.allclose(ao[:, 4, 2], asf[:, 4, 2])
    # sway and roll equations identical in O.S.M. and N.S.M.; yaw differs
    for row in (1, 3):
        np.testing.assert_allclose(ao[:, row, :], asf[:, row, :], rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(bo[:, row, :], bsf[:, row, :], rtol=1e-12, atol=1e-9)
    assert not np.allclose(bo[:, 5, 5], bsf[:, 5, 5])


@pytest.mark.parametrize("method", ["osm", "nsm"])
def test_tasai_table_converts_to_the_dof_layout(ship, method):
    # Table 2 about G (paper's signs) converted by tasai_to_dof must equal the DESIGN
    # matrices about the origin + the rigid-body mass matrix: one conversion, tested here.
    cog = np.array([1.7, 0.0, 0.9])
    inertia = np.diag([3.0e7, 1.7e9, 1.8e9])
    u = 3.0
    w = station_weights(ship.x)
    sec = ship.table.at(WE)
    table = tasai_table(ship.x - cog[0], w, sec, WE, speed=u, o1g=cog[2], mass=ship.mass,
                        jz=inertia[2, 2], jx=inertia[0, 0], method=method)
    ma, b, c = tasai_to_dof(table, WE, x_g=cog[0], o1g=cog[2])
    a_ours, b_ours = _rad(ship, "stf" if method == "nsm" else "osm", method).at(u)
    from seakeep_model.strip.ship import rigid_body_mass_matrix
    m = rigid_body_mass_matrix(ship.mass, cog, inertia)
    lat = np.ix_([1, 3, 5], [1, 3, 5])
    for n in range(len(WE)):
        expect_a = (m + a_ours[n])[lat]
        got_a = (ma[n] - c[n] / WE[n] ** 2)[lat]   # fold the paper's speed restoring
        scale = np.abs(expect_a).max()
        # exact algebra: only rounding (the stations are not shifted, only the lever)
        np.testing.assert_allclose(got_a, expect_a, rtol=1e-9, atol=1e-9 * scale)
        np.testing.assert_allclose(b[n][lat], b_ours[n][lat], rtol=1e-9,
                                   atol=1e-9 * np.abs(b_ours[n][lat]).max())


def test_section_with_beam_but_no_draft_is_rejected():
    hull = load_hull("wigley")
    ship = synthetic_ship(hull)
    beam = ship.beam.copy()
    draft = ship.draft.copy()
    draft[4] = 0.0
    with pytest.raises(SeakeepError, match=r"station 4 .*beam .* draft 0"):
        StripShip(**{**ship.__dict__, "draft": draft, "beam": beam})
    # ... and the reverse: zero beam under a nonzero draft (a section that is not dry)
    beam, draft = ship.beam.copy(), ship.draft.copy()
    beam[7] = 0.0
    with pytest.raises(SeakeepError, match=r"station 7 \(x = -15 m\) has beam 0 m and draft"):
        StripShip(**{**ship.__dict__, "draft": draft, "beam": beam})


@pytest.mark.parametrize("bad", [np.array([0.0, 1.0]), np.array([-1.0, 1.0]),
                                 np.array([0.5, np.nan])])
def test_bad_frequency_grids_are_rejected(ship, bad):
    from seakeep_model.strip.model import strip_model
    from seakeep_model.strip.rao import solve_rao
    from seakeep_model.strip.ship import SectionTable
    t = ship.table
    omega = np.linspace(0.1, 3, t.omega.size)
    omega[: bad.size] = bad
    with pytest.raises(SeakeepError, match=r"omega"):
        SectionTable(**{**t.__dict__, "omega": omega})
    with pytest.raises(SeakeepError, match=r"omega .*(> 0|NaN)"):
        solve_rao(strip_model(ship), bad, [180.0], [0.0])


def test_nan_coefficient_names_the_quantity():
    hull = load_hull("wigley")
    beam = np.array([s.beam for s in hull.sections])
    draft = np.array([s.draft for s in hull.sections])
    t = synthetic_table(beam, draft, np.linspace(0.1, 3, 10))
    a22 = t.a22.copy()
    a22[3, 2] = np.nan
    from seakeep_model.strip.ship import SectionTable
    with pytest.raises(SeakeepError, match=r"a22.*\(3, 2\)"):
        SectionTable(**{**t.__dict__, "a22": a22})
