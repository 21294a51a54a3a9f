"""Hydrostatics, restoring signs and GZ of seakeep_model.hull, against closed forms and the book."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from seakeep_model.hull import Section, load_hull, loads_hull
from seakeep_model.hull.shapes import (
    lewis_coefficients,
    lewis_section,
    lewis_sigma_range,
    wigley_section,
)
from seakeep_model.units import FT, LB_FORCE

# Wigley sections are sampled at 41 cosine-spaced points: the chord polyline under-estimates
# the parabolic section area by ~3e-4 relative, so closed forms are met to 1e-3.
WIGLEY_TOL = 1e-3


@pytest.fixture(scope="module")
def wigley():
    return load_hull("wigley")


@pytest.fixture(scope="module")
def box():
    return load_hull("box")


def test_wigley_closed_forms(wigley):
    L, B, T = 100.0, 10.0, 6.25
    hs = wigley.hydrostatics
    assert hs.volume == pytest.approx(4.0 / 9.0 * L * B * T, rel=WIGLEY_TOL)
    assert hs.waterplane_area == pytest.approx(2.0 / 3.0 * L * B, rel=1e-12)  # Simpson exact
    assert hs.kb == pytest.approx(5.0 / 8.0 * T, rel=WIGLEY_TOL)
    assert hs.bm_t == pytest.approx(3.0 * B**2 / (35.0 * T), rel=WIGLEY_TOL)
    assert hs.bm_l == pytest.approx(3.0 * L**2 / (40.0 * T), rel=WIGLEY_TOL)
    assert hs.lcb == 0.0 and hs.lcf == 0.0 and hs.c35 == 0.0  # fore-aft symmetric
    # GM from the cog 2 m below the waterline: KG = T - 2
    assert hs.gm_t == pytest.approx(hs.kb + hs.bm_t - (T - 2.0), rel=1e-12)
    assert hs.displacement == pytest.approx(1025.0 * hs.volume, rel=1e-12)
    assert wigley.mass == pytest.approx(hs.displacement, rel=1e-12)  # default mass


def test_wigley_section_closed_form():
    s = wigley_section(0.0, 100.0, 10.0, 6.25, 10.0)
    assert s.area == pytest.approx(2.0 / 3.0 * 10.0 * 6.25, rel=WIGLEY_TOL)
    assert s.centroid_depth == pytest.approx(3.0 / 8.0 * 6.25, rel=WIGLEY_TOL)
    assert (s.beam, s.draft) == (10.0, 6.25)
    end = wigley_section(50.0, 100.0, 10.0, 6.25, 10.0)
    assert end.area == 0.0 and end.beam == 0.0 and end.draft == 0.0  # dry (zero-width) end


def test_box_exact(box):
    L, B, T, D, kg = 60.0, 12.0, 3.0, 6.0, 4.0
    hs = box.hydrostatics
    # polygon integration of rectangles and Simpson of constants are exact: round-off only
    assert hs.volume == pytest.approx(L * B * T, rel=1e-12)
    assert hs.kb == pytest.approx(T / 2, rel=1e-12)
    assert hs.bm_t == pytest.approx(B**2 / (12 * T), rel=1e-12)
    assert hs.bm_l == pytest.approx(L**2 / (12 * T), rel=1e-12)
    assert hs.gm_t == pytest.approx(T / 2 + B**2 / (12 * T) - kg, rel=1e-12)
    rg = 1025.0 * 9.81
    assert hs.c33 == pytest.approx(rg * L * B, rel=1e-12)
    assert hs.c44 == pytest.approx(rg * L * B * T * hs.gm_t, rel=1e-12)  # m = rho V
    # c55 is about midship = the LCF here, so it equals Delta g GM_L
    assert hs.c55 == pytest.approx(rg * L * B * T * hs.gm_l, rel=1e-12)
    assert (hs.block, hs.midship, hs.waterplane) == pytest.approx((1.0, 1.0, 1.0), rel=1e-12)
    assert box.moulded_depth == D and box.freeboard == D - T


def test_book_model_restoring_examples_4_3_and_4_14():
    """Bhattacharyya Examples 4.3 (c = 2588 lb/ft) and 4.14 (c = 48,306 ft lb/rad about LCG)."""
    hull = load_hull("book_model")
    hs = hull.hydrostatics
    lb_per_ft = FT / LB_FORCE  # N/m -> lb/ft
    # the book's Simpson sum (1617.8 x 4.8/3) rounds to 2588; our exact arithmetic gives
    # 2588.5: within the book's rounding of rho g B_x to 161.78 (0.02 %)
    assert hs.c33 * lb_per_ft == pytest.approx(2588.0, rel=3e-4)
    assert hs.waterplane_area / FT**2 == pytest.approx(41.47, abs=0.005)  # book A_wp
    # Example 4.14 takes levers from the LCG (0.48 ft forward): rho g I_L about the LCG
    xg = hull.cog[0]
    i_lcg = hs.i_l + hs.waterplane_area * (xg - hs.lcf) ** 2
    c_book = hull.rho * hull.g * i_lcg / (FT * LB_FORCE)  # N m -> ft lb
    # book 48,306.2 from rho g B_x rounded to 161.78; the notes recompute 48,308 (4e-5)
    assert c_book == pytest.approx(48306.2, rel=1e-4)
    # Simpson over the book's stations: V = 4.8/3 (4*2.944 + 2*2.944 + 4*2.752) ft^3
    assert hs.volume / FT**3 == pytest.approx(4.8 / 3 * (6 * 2.944 + 4 * 2.752), rel=1e-9)


def test_lewis_parametric_honours_coefficients():
    hull = load_hull("lewis")
    hs = hull.hydrostatics
    # the block coefficient is solved for (Brent, xtol 1e-10 on the prismatic); the waterline
    # curve is Simpson on 21 stations of 1-|xi|^6.7 (1.1e-4 low)
    assert hs.block == pytest.approx(0.815, rel=1e-8)
    assert hs.waterplane == pytest.approx(0.870, rel=5e-4)
    assert hs.midship == pytest.approx(0.9915, rel=1e-9)  # the midship section is exact
    assert hs.prismatic == pytest.approx(0.815 / 0.9915, rel=1e-8)
    assert hs.lcb == 0.0 and hs.lcf == 0.0
    # with the real model's LCB 0.0655 m forward (Tasai Table 4), from unequal fore/aft
    # exponents corrected by a secant iteration to 1e-7 L
    from pathlib import Path

    text = Path(hull.source).read_text().replace("# lcb = 0.0655", "lcb = 0.0655")
    shifted = loads_hull(text).hydrostatics
    assert shifted.lcb == pytest.approx(0.0655, abs=1e-5) and shifted.lcf == 0.0
    assert shifted.block == pytest.approx(0.815, rel=1e-8)
    # Tasai Table 4: GM = 0.072 m with KG ~ 0.135 m; our symmetric form gets within 5 %
    assert hs.gm_t == pytest.approx(0.072, rel=0.05)


@pytest.mark.parametrize("b_over_t, sigma", [(2.266, 0.993), (2.266, 0.928), (1.0, 0.6),
                                             (0.3, 0.7), (4.0, 0.98), (1.6, 1.05)])
def test_lewis_section_keeps_beam_draft_area(b_over_t, sigma):
    T = 1.0
    s = lewis_section(0.0, b_over_t * T, T, sigma, 2.0 * T)
    assert s.beam == pytest.approx(b_over_t * T, rel=1e-12)
    assert s.draft == pytest.approx(T, rel=1e-12)
    assert s.area == pytest.approx(sigma * b_over_t * T * T, rel=1e-9)  # bisection to 1e-9+
    assert np.all(np.diff(s.z) < 0) and np.all(s.y >= 0)


def test_lewis_circle_and_range():
    a1, a3, scale = lewis_coefficients(2.0, 1.0, math.pi / 4)  # half-immersed circle R = 1
    assert (a1, a3, scale) == pytest.approx((0.0, 0.0, 1.0), abs=1e-12)
    lo, hi = lewis_sigma_range(1.0)
    assert lo == pytest.approx(3 * math.pi / 32) and hi == pytest.approx(12 * math.pi / 32)
    with pytest.raises(ValueError):
        lewis_section(0.0, 2.0, 1.0, 0.2, 2.0)  # below the Lewis range


def _wedge_hull():
    """Asymmetric offsets hull: box sections whose beam grows linearly forward (lcf > 0)."""
    xs = np.linspace(-20.0, 20.0, 9)
    stations = "\n".join(
        f"[[geometry.stations]]\nx = {x}\npoints = [[{2.0 + 0.05 * (x + 20)}, 2.0], "
        f"[{2.0 + 0.05 * (x + 20)}, -2.0]]" for x in xs)
    text = f"""
[ship]
name = "wedge"
[geometry]
kind = "offsets"
{stations}
[mass]
cog = [0.0, 0.0, 0.0]
gyradius = [2.0, 10.0, 10.0]
"""
    return loads_hull(text)


def _wet_volume_and_moment(hull, heave, pitch):
    """Volume and x-moment below the waterline of a hull heaved (down) and pitched (bow up)."""
    from seakeep_model.hull.hydrostatics import integrate

    x = hull.stations
    # a body point at x is immersed deeper by heave - x pitch; the body-frame waterline is
    # at z = -(heave - x pitch)
    areas = np.array([s.submerged(-(heave - s.x * pitch)).area for s in hull.sections])
    return integrate(areas, x), integrate(areas * x, x)


def test_c35_sign_weight_aft_trims_by_the_stern():
    """c35 = -rho g Awp lcf: a weight aft of the LCF trims by the stern (pitch > 0, bow up)."""
    hull = _wedge_hull()
    hs = hull.hydrostatics
    assert hs.lcf > 0.0 and hs.c35 < 0.0
    assert hs.c35 == pytest.approx(-hull.rho * hull.g * hs.waterplane_area * hs.lcf, rel=1e-12)
    c = np.array([[hs.c33, hs.c35], [hs.c35, hs.c55]])
    w = 1000.0 * hull.g  # weight added, N
    rg = hull.rho * hull.g
    v0, m0 = _wet_volume_and_moment(hull, 0.0, 0.0)
    for x_w in (-15.0, hs.lcf, 15.0):
        # weight down (+z) at x_w: force w, pitch moment M5 = -x_w w (bow-up positive)
        heave, pitch = np.linalg.solve(c, [w, -x_w * w])
        assert heave > 0.0  # sinks
        if x_w < hs.lcf:
            assert pitch > 0.0  # bow up: trim by the stern
        elif x_w > hs.lcf:
            assert pitch < 0.0  # trim by the head
        else:
            assert abs(pitch) < 1e-12 * heave / hull.length  # over the LCF: parallel sinkage
        # the hull really floats there. Box sections are wall-sided, so the re-immersed
        # sections are linear in the immersion and these balances are exact (round-off):
        v, mx = _wet_volume_and_moment(hull, heave, pitch)
        assert rg * (v - v0) == pytest.approx(w, rel=1e-9)
        # body-frame moment of the added buoyancy = the weight's moment plus the pitch lever
        # of the upright buoyancy (the -rho g V z_B term of c55)
        assert rg * (mx - m0) == pytest.approx(x_w * w - rg * hs.volume * hs.z_b * pitch,
                                               rel=1e-9)


def test_c55_about_midship_with_gravity_terms(box):
    hs = box.hydrostatics
    rg = box.rho * box.g
    i_l0 = hs.i_l + hs.waterplane_area * hs.lcf**2
    expect = rg * (i_l0 - hs.volume * hs.z_b) + box.mass * box.g * box.cog[2]
    assert hs.c55 == pytest.approx(expect, rel=1e-12)


def test_gz_box_wall_sided_exact(box):
    """GZ = sin(phi)(GM + BM tan^2(phi)/2) until the deck edge immerses (tan phi = 2f/B)."""
    hs = box.hydrostatics
    phi_deck = math.degrees(math.atan(2 * box.freeboard / box.beam))  # 26.57 deg
    heel = np.array([0.5, 5.0, 10.0, 15.0, 20.0, 25.0, 26.0])
    assert heel.max() < phi_deck
    r = np.radians(heel)
    exact = np.sin(r) * (hs.gm_t + hs.bm_t * np.tan(r) ** 2 / 2)
    # exact polygon clipping; brentq on the sinkage to 1e-12 of the hull size
    np.testing.assert_allclose(box.gz(heel), exact, rtol=1e-8, atol=1e-10)
    # beyond deck-edge immersion the wall-sided formula over-predicts
    r40 = math.radians(40.0)
    assert box.gz(40.0) < math.sin(r40) * (hs.gm_t + hs.bm_t * math.tan(r40) ** 2 / 2)
    # on its side (90 deg) the box floats on its starboard half: B T / D = 6 m of its 12 m
    # beam under water over the full depth z = -3..3 m, so z_B = 0 and GZ = -(z_B - z_G) = z_G
    assert box.gz(90.0) == pytest.approx(box.cog[2], abs=1e-9)


def test_gz_small_angle_and_symmetry(wigley):
    gm = wigley.hydrostatics.gm_t
    heel = np.array([0.5, 1.0, 2.0])
    gz = wigley.gz(heel)
    # GZ - GM sin(phi) is O(phi^3) (BM tan^2/2 term): below 2e-3 relative up to 2 deg
    np.testing.assert_allclose(gz, gm * np.sin(np.radians(heel)), rtol=2e-3)
    np.testing.assert_allclose(wigley.gz(-heel), -gz, rtol=1e-9, atol=1e-12)  # port = stbd
    assert wigley.gz(0.0) == pytest.approx(0.0, abs=1e-12)


def test_section_submerged_rereferences_to_the_new_waterline():
    s = Section(0.0, np.array([1.0, 1.0, 1.0]), np.array([2.0, 0.0, -1.0]))
    assert s.area == pytest.approx(4.0)
    deeper = s.submerged(-0.5)  # waterline 0.5 m higher on the hull
    assert deeper.area == pytest.approx(5.0) and deeper.draft == pytest.approx(2.5)
    assert s.submerged(3.0).area == 0.0  # waterline below the keel: dry
    a, cy, cz = s.immersed(0.0, 0.0)
    assert (a, cy, cz) == pytest.approx((4.0, 0.0, 1.0))


@pytest.mark.parametrize("name", ["wigley", "box", "lewis", "book_model"])
def test_gz_slope_equals_gm_for_every_builtin(name):
    """Two methods agree: the heeled-polygon GZ at 0.5 deg and GM_T from the waterplane
    inertia (BM_T = I_T / V). The difference is the O(phi^2) BM tan^2/2 term, < 1e-4 of GM."""
    hull = load_hull(name)
    phi = math.radians(0.5)
    assert hull.gz(0.5) / math.sin(phi) == pytest.approx(hull.hydrostatics.gm_t, rel=1e-3)


def test_gz_free_trim():
    """Free trim: a fore-aft symmetric hull with G over B does not trim (same GZ); the book
    model, whose LCG (0.48 ft fwd) is ahead of its Simpson LCB, trims by the head by the
    small-angle amount theta = -(x_G - x_B)/GM_L."""
    from seakeep_model.hull.hydrostatics import _free_trim_level, _PolygonSet

    wigley = load_hull("wigley")
    heel = np.array([10.0, 30.0, 60.0])
    np.testing.assert_allclose(wigley.gz(heel, free_trim=True), wigley.gz(heel), atol=1e-9)
    book = load_hull("book_model")
    hs = book.hydrostatics
    _, theta = _free_trim_level(_PolygonSet(book.sections), 0.0, hs.volume, book.cog, 0.0,
                                0.0, book.length)
    # linear theory drops terms of order theta^2 and the change of the (wall-sided)
    # waterplane with trim: 3e-4 here, asserted to 2e-3
    assert theta == pytest.approx(-(book.cog[0] - hs.lcb) / hs.gm_l, rel=2e-3)
    # and upright GZ stays zero while the heeled levers change by the trim (a few mm)
    gz_free = book.gz(np.array([0.0, 30.0]), free_trim=True)
    assert gz_free[0] == pytest.approx(0.0, abs=1e-9)
    assert abs(gz_free[1] - book.gz(30.0)) > 1e-4


def test_offsets_of_the_wigley_reproduce_kind_wigley(tmp_path):
    """The same sections written as a CSV offsets file give identical hydrostatics."""
    wig = load_hull("wigley")
    rows = ["x,y,z"] + [f"{s.x!r},{float(y)!r},{float(z)!r}" for s in wig.sections
                        for y, z in zip(s.y, s.z, strict=True)]
    (tmp_path / "wigley.csv").write_text("\n".join(rows) + "\n")
    (tmp_path / "w.toml").write_text(
        '[ship]\nname = "w"\n[geometry]\nkind = "offsets"\ncsv = "wigley.csv"\n'
        "[mass]\ncog = [0.0, 0.0, 2.0]\ngyradius = [3.5, 25.0, 25.0]\n")
    off = load_hull(tmp_path / "w.toml")
    assert (off.length, off.beam, off.draft) == (wig.length, wig.beam, wig.draft)
    a, b = off.hydrostatics.as_dict(), wig.hydrostatics.as_dict()
    for key in a:
        assert a[key] == pytest.approx(b[key], rel=1e-12, abs=1e-9), key  # repr round-trip


@settings(max_examples=25, deadline=None)
@given(L=st.floats(5.0, 300.0), B=st.floats(1.0, 50.0), t_ratio=st.floats(0.05, 0.8),
       f_ratio=st.floats(0.1, 1.0), kg_ratio=st.floats(0.0, 1.0))
def test_random_boxes_are_exact(L, B, t_ratio, f_ratio, kg_ratio):
    """Property: any box barge meets the exact formulas and the wall-sided GZ."""
    T = t_ratio * B
    D = T * (1.0 + f_ratio)
    zg = T - kg_ratio * D  # KG anywhere from the keel to the deck
    text = (f'[ship]\nname = "b"\n[geometry]\nkind = "box"\nlength = {L!r}\nbeam = {B!r}\n'
            f"draft = {T!r}\ndepth = {D!r}\nn_stations = 5\n[mass]\ncog = [0.0, 0.0, {zg!r}]\n"
            "gyradius = [1.0, 1.0, 1.0]\n")
    hull = loads_hull(text)
    hs = hull.hydrostatics
    assert hs.volume == pytest.approx(L * B * T, rel=1e-10)
    assert hs.bm_t == pytest.approx(B**2 / (12 * T), rel=1e-10)
    assert hs.gm_t == pytest.approx(T / 2 + B**2 / (12 * T) - (T - zg), rel=1e-9, abs=1e-9)
    # below deck-edge immersion and bilge emergence: tan(phi) < min(2 f, 2 T) / B
    phi = 0.9 * math.atan(min(2 * (D - T), 2 * T) / B)
    exact = math.sin(phi) * (hs.gm_t + hs.bm_t * math.tan(phi) ** 2 / 2)
    assert hull.gz(math.degrees(phi)) == pytest.approx(exact, rel=1e-7, abs=1e-9 * B)


def test_section_curves():
    """Box sections: area = B (T + h) exactly until the deck (then closed); centroid at half
    the local draft; and for the Wigley dV/dh at h = 0 is the waterplane area."""
    box = load_hull("box")
    h = np.array([-3.5, -1.0, 0.0, 1.0, 3.0, 4.0])  # dry below -3, deck under at +3
    c = box.section_curves(h)
    local = np.clip(3.0 + h, 0.0, 6.0)
    np.testing.assert_allclose(c.area[5], 12.0 * local, rtol=1e-12)
    np.testing.assert_allclose(c.centroid_depth[5][1:5], local[1:5] / 2, rtol=1e-12)
    # beam 0 where the waterline misses the section (dry; deck under water)
    np.testing.assert_allclose(c.beam[5], [0, 12, 12, 12, 12, 0], rtol=1e-12)
    from seakeep_model.hull.hydrostatics import integrate

    wig = load_hull("wigley")
    dh = 1e-3
    c = wig.section_curves(np.array([-dh, dh]))
    dv = integrate(c.area[:, 1] - c.area[:, 0], c.x) / (2 * dh)
    # wall-sided above z = 0; below, the sampled curve's last chord leans in by O(dz^2):
    # 1.6e-6 relative here
    assert dv == pytest.approx(wig.hydrostatics.waterplane_area, rel=1e-5)


@settings(max_examples=20, deadline=None, derandomize=True)
@given(cp=st.floats(0.5, 0.9), cm=st.floats(0.90, 0.995), dw=st.floats(0.05, 0.2),
       b_over_t=st.floats(1.5, 4.5), lcb=st.floats(-0.02, 0.02))
def test_random_lewis_hulls_honour_their_coefficients(cp, cm, dw, b_over_t, lcb):
    """Property: parametric Lewis hulls in the range of merchant ships (prismatic 0.5-0.9;
    waterplane coefficient 0.05-0.2 above it, as on real hulls: C_WP ~ 0.18 + 0.86 C_P, i.e.
    0.06-0.11 above) meet C_B, C_M, C_WP and the LCB, and every section suits strip theory
    (area <= B T, draft T). Finer waterplanes or fuller area curves (C_P > 0.92, or a
    waterplane 0.03 above the prismatic with the LCB 2 % L forward) can be out of the
    family's reach, which is a hull-file error naming the coefficient (test_hull_file.py),
    no longer a hull with another block. Derandomized: the same 20 hulls every run (1 200
    random ones of the old, wider range found 4 out of reach; 800 of this range none)."""
    cb = cp * cm
    cwp = min(0.95, cp + dw)
    L, B = 100.0, 16.0
    T = B / b_over_t
    text = (f'[ship]\nname = "p"\n[geometry]\nkind = "lewis"\nlength = {L}\nbeam = {B}\n'
            f"draft = {T!r}\nblock = {cb!r}\nmidship = {cm!r}\nwaterplane = {cwp!r}\n"
            f"lcb = {lcb * L!r}\n[mass]\ncog = [0.0, 0.0, 0.0]\ngyradius = [6.0, 25.0, 25.0]\n")
    hull = loads_hull(text)
    hs = hull.hydrostatics
    # C_B and the LCB are solved for (1e-10 on the prismatic, 1e-7 L); C_WP is Simpson on
    # 21 stations of 1 - |xi|^n (at most ~0.3 % for these n)
    assert hs.block == pytest.approx(cb, rel=1e-7)
    assert hs.waterplane == pytest.approx(cwp, rel=5e-3)
    assert hs.midship == pytest.approx(cm, rel=1e-9)
    assert hs.lcb == pytest.approx(lcb * L, abs=1e-5 * L)
    for s in hull.sections:
        assert s.area <= s.beam * s.draft * (1 + 1e-12)
        assert s.area == 0.0 or s.draft == pytest.approx(T)
