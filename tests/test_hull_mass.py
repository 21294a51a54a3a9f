"""Mass properties (seakeep_model.hull.mass) against Bhattacharyya Examples 4.9-4.11, 4.20b.

Book units: tons (long), ft, s, g = 32.2 ft/s^2; masses in ton s^2/ft. Frame for Example 4.11:
x forward of midship, y to starboard, z above the keel (any right-handed frame will do).
"""

import math

import numpy as np
import pytest

from seakeep_model.errors import SeakeepError
from seakeep_model.hull.mass import (
    MassProperties,
    Weight,
    ballast_offset_for_gyradius,
    kato_virtual_roll_gyradius,
    virtual_roll_gyradius,
)

G = 32.2


def box_inertia(mass, a, b, c):
    """Own inertia of a homogeneous block a x b x c (x, y, z extents)."""
    return mass / 12.0 * np.diag([b**2 + c**2, a**2 + c**2, a**2 + b**2])


def blocks(L, B, H, nx, ny, nz, mass, own=True):
    m = mass / (nx * ny * nz)
    out = []
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                pos = [(i + 0.5) * L / nx - L / 2, (j + 0.5) * B / ny - B / 2,
                       (k + 0.5) * H / nz - H / 2]
                inertia = box_inertia(m, L / nx, B / ny, H / nz) if own else np.zeros((3, 3))
                out.append(Weight(m, pos, inertia))
    return out


def test_example_4_9_block_barge_method():
    """Example 4.9 (grade C: the barge's block layout is illegible in the scan, so the
    method is tested, not the printed numbers): radii of gyration of a homogeneous barge
    from 12 uniform blocks of 50 tons, own inertia neglected, and the continuous limit
    k_yy = k_zz -> L/sqrt(12) = 0.289 L quoted by the book."""
    L, B, H, delta = 100.0, 40.0, 10.0, 600.0
    mp = MassProperties.from_weights(blocks(L, B, H, 6, 2, 1, delta / G, own=False))
    assert mp.mass == pytest.approx(delta / G)
    np.testing.assert_allclose(mp.cog, 0.0, atol=1e-12)
    # hand sums: x = +-L/12, +-L/4, +-5L/12; y = +-B/4; z = 0
    kxx2 = (B / 4) ** 2
    kyy2 = (L**2 / 144 + L**2 / 16 + 25 * L**2 / 144) / 3
    np.testing.assert_allclose(mp.gyradius ** 2, [kxx2, kyy2, kyy2 + kxx2], rtol=1e-12)
    # own block inertias included -> exactly the homogeneous box, whatever the subdivision
    exact = np.sqrt(np.array([B**2 + H**2, L**2 + H**2, L**2 + B**2]) / 12)
    full = MassProperties.from_weights(blocks(L, B, H, 6, 2, 1, delta / G, own=True))
    np.testing.assert_allclose(full.gyradius, exact, rtol=1e-12)
    # point masses converge to it as the subdivision gets finer (error ~ 1/(2 n^2) relative)
    fine = MassProperties.from_weights(blocks(L, B, H, 60, 20, 10, delta / G, own=False))
    np.testing.assert_allclose(fine.gyradius, exact, rtol=2e-3)
    # the book's 0.289 L is the slender-barge limit (H << L): sqrt(sum w x^2 / W) -> L/sqrt(12)
    flat = MassProperties.from_weights(blocks(L, B, 0.0, 60, 1, 1, delta / G, own=False))
    assert flat.gyradius[1] / L == pytest.approx(0.289, abs=5e-4)  # 0.28864 at n = 60


def test_example_4_10_ballasting_a_model():
    """Example 4.10: 11.5 lb model, k = 12 in with two 2 lb weights 10 in from the CG; to get
    k = 0.25 L = 15 in the weights go to r = 18.3 in (book; exact arithmetic 18.24 in)."""
    r = ballast_offset_for_gyradius(11.5, 12.0, 0.25 * 60.0, 2.0, 10.0)
    assert r == pytest.approx(18.24, abs=0.01)
    # the book rounds the required increase (935 -> I 1335) and prints 18.3: within 0.1 in
    assert r == pytest.approx(18.3, abs=0.1)
    # and the model with the moved pair really has the target gyradius
    rest = 11.5 * 12.0**2 - 2 * 2.0 * 10.0**2
    assert math.sqrt((rest + 2 * 2.0 * r**2) / 11.5) == pytest.approx(15.0, rel=1e-12)
    with pytest.raises(SeakeepError):
        ballast_offset_for_gyradius(11.5, 12.0, 5.0, 2.0, 10.0)  # unreachable target


@pytest.fixture()
def ship_4_11():
    # L = 500 ft, B = 70 ft, 13,000 tons, CG 10 ft aft of midship, 30 ft above keel;
    # k_xx = 0.40 B = 28 ft, k_yy = k_zz = 0.25 L = 125 ft
    return MassProperties.from_gyradius(13000.0 / G, [-10.0, 0.0, 30.0], [28.0, 125.0, 125.0])


def test_example_4_11_weight_shift(ship_4_11):
    """Example 4.11: a 200 ton weight moves from 100 ft fwd, 5 ft stbd, 50 ft above keel to
    50 ft fwd, 10 ft stbd, 20 ft above keel. Book values to its printed digits."""
    w = Weight(200.0 / G, [100.0, 5.0, 50.0])
    removed = ship_4_11.remove(w)
    # CG after removal: 261.72 ft from FP (= 11.72 aft), 0.08 ft port, 29.69 ft above BL
    np.testing.assert_allclose(removed.cog, [-11.72, -0.078, 29.69], atol=0.005)
    # about the old CG: I_xx 313,882, I_yy 6,230,590, I_zz 6,232,919 (book, to 1 unit)
    np.testing.assert_allclose(np.diag(removed.inertia_about(ship_4_11.cog)),
                               [313882, 6230590, 6232919], atol=1.0)
    # transferred to the new CG: 313,841 / 6,229,376 / 6,231,740 (book rounds; 3 units)
    np.testing.assert_allclose(np.diag(removed.inertia), [313841, 6229376, 6231740], atol=3.0)
    final = ship_4_11.shift(w, [50.0, 10.0, 20.0])
    # final CG 10.77 ft aft of midship, 0.08 ft stbd, 29.54 ft above BL
    np.testing.assert_allclose(final.cog, [-10.77, 0.077, 29.54], atol=0.005)
    # final I_xx 315,036, I_zz 6,255,657 (book); I_yy printed 6,253,267 is an OCR slip for
    # 6,253,247, the value the book's own steps give (notes, Example 4.11 CHECK)
    np.testing.assert_allclose(np.diag(final.inertia), [315036, 6253247, 6255657], atol=3.0)
    # k_zz = 124.48 ft (book); k_xx and k_yy are illegible, CHECK 27.93 and 124.45 ft
    np.testing.assert_allclose(final.gyradius, [27.93, 124.45, 124.48], atol=0.005)


def test_shift_round_trip_and_parallel_axis(ship_4_11):
    w = Weight(200.0 / G, [100.0, 5.0, 50.0], np.diag([10.0, 20.0, 30.0]))
    back = ship_4_11.add(w).remove(w)
    np.testing.assert_allclose(back.cog, ship_4_11.cog, atol=1e-10)
    np.testing.assert_allclose(back.inertia, ship_4_11.inertia, rtol=1e-12, atol=1e-6)
    # parallel axis: about a point d away, I_xx grows by m (d_y^2 + d_z^2)
    d = np.array([3.0, 4.0, 12.0])
    about = ship_4_11.inertia_about(ship_4_11.cog + d)
    assert about[0, 0] - ship_4_11.inertia[0, 0] == pytest.approx(ship_4_11.mass * (16 + 144))
    assert about[0, 1] == pytest.approx(-ship_4_11.mass * 3.0 * 4.0)  # product of inertia


def test_example_4_20b_weight_removal_changes_roll_period():
    """Unnumbered example after 4.20: 20,000 tons, GM 4 ft, T = 20 s; removing 60 tons from
    40 ft above the CG (GM unchanged, 20 % added inertia) gives T = 19.98 s."""
    delta, gm = 20000.0, 4.0
    i_virtual = (20.0 / (2 * math.pi)) ** 2 * delta * gm  # ton s^2 ft; book 810,000
    assert i_virtual == pytest.approx(810000, rel=1e-3)  # the book rounds 810,569
    ship = MassProperties.from_gyradius(delta / G, [0.0, 0.0, 0.0],
                                        [math.sqrt(i_virtual / 1.2 / (delta / G))] * 3)
    after = ship.remove(Weight(60.0 / G, [0.0, 0.0, 40.0]))
    assert after.cog[2] == pytest.approx(-0.12, abs=0.005)  # CG 0.12 ft down
    k_virtual = virtual_roll_gyradius(after.gyradius[0])  # sqrt(1.2) k
    period = 2 * math.pi * k_virtual / math.sqrt(G * gm)
    # book 19.98 s from the rounded 810,000; unrounded 19.986 s
    assert period == pytest.approx(19.98, abs=0.01)


def test_kato_virtual_roll_gyradius_notes_example():
    """Notes, Section 4.5: Cb 0.7, Cu 0.85, H0/d 1.6, H0/B 0.8 give a bracket of 1.07 and,
    with f = 0.125, k'/B = 0.37 (the realistic value that fixes the squared form)."""
    B = 20.0
    k = kato_virtual_roll_gyradius(B, draft=0.8 * B / 1.6, block=0.7, deck_coefficient=0.85,
                                   effective_depth=0.8 * B, f="cargo")
    assert k / B == pytest.approx(math.sqrt(0.125 * 1.0667), rel=1e-4)
    assert k / B == pytest.approx(0.37, abs=0.005)
    with pytest.raises(SeakeepError):
        kato_virtual_roll_gyradius(B, 8.0, 0.7, 0.85, 16.0, f="submarine")


def test_hull_weight_shift_lowers_gm_by_w_dz_over_m():
    """Raising a weight w by dz raises G by w dz / m: GM_T and GM_L fall by that, and the
    hydrostatics of the copy are recomputed (the original hull is unchanged)."""
    from seakeep_model.hull import load_hull

    hull = load_hull("wigley")
    w = Weight(0.01 * hull.mass, [10.0, 0.0, 2.0])
    moved = hull.with_mass_properties(hull.mass_properties.shift(w, [10.0, 0.0, -3.0]))
    drop = 0.01 * 5.0
    assert hull.hydrostatics.gm_t - moved.hydrostatics.gm_t == pytest.approx(drop, rel=1e-12)
    assert hull.hydrostatics.gm_l - moved.hydrostatics.gm_l == pytest.approx(drop, rel=1e-12)
    assert moved.cog[2] == pytest.approx(2.0 - drop) and hull.cog[2] == 2.0
    # I_xx: the weight goes from G's height to 5 m above it (+ w 5^2 about the old G), then
    # the transfer to the new G removes m (0.05)^2 (parallel axis)
    i_xx = hull.inertia[0, 0] + w.mass * 25.0 - hull.mass * drop**2
    assert moved.inertia[0, 0] == pytest.approx(i_xx, rel=1e-12)
