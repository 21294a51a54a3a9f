"""Lewis fit: admissible range, geometry round trip, closed-form added masses."""

import math

import numpy as np
import pytest

from seakeep_model.sections.lewis import (
    fit_lewis,
    heave_added_mass_inf,
    journee_sigma_bounds,
    roll_added_inertia_inf,
    sway_added_mass_zero,
)
from seakeep_model.sections.multipole import solve_lewis, solve_lewis_infinite

RHO, G = 1025.0, 9.81


def _polygon_area(y: np.ndarray, z: np.ndarray) -> float:
    """Area between the starboard contour (keel on the centreline -> waterline) and y = 0."""
    yy = np.concatenate([y, [0.0]])
    zz = np.concatenate([z, [0.0]])
    return 0.5 * abs(np.sum(yy * np.roll(zz, -1) - np.roll(yy, -1) * zz))


def test_half_immersed_circle_is_the_identity_map():
    fit = fit_lewis(2.0, 1.0, math.pi / 4)
    assert fit.valid
    assert fit.a1 == pytest.approx(0.0, abs=1e-12)
    assert fit.a3 == pytest.approx(0.0, abs=1e-12)
    assert fit.scale == pytest.approx(1.0, rel=1e-12)


@pytest.mark.parametrize("h, sigma", [(0.6, 0.8), (1.0, 0.95), (1.5, 0.6), (2.0, 0.9),
                                      (3.0, 0.7), (1.133, 0.993)])
def test_fit_reproduces_beam_draft_and_area(h, sigma):
    t = 2.0
    b = 2.0 * h * t
    fit = fit_lewis(b, t, sigma)
    assert fit.valid, fit.reason
    y, z = fit.contour(np.linspace(0.0, 0.5 * math.pi, 4001))
    assert 2 * y[-1] == pytest.approx(b, rel=1e-12)
    assert z[0] == pytest.approx(t, rel=1e-12)
    assert abs(z[-1]) < 1e-12
    # polygon of 4000 chords: area error O(1e-7) relative
    assert 2 * _polygon_area(y, z) / (b * t) == pytest.approx(sigma, rel=1e-5)


@pytest.mark.parametrize("h", [0.5, 1.5, 2.0, 3.0, 5.0])
def test_admissible_lower_bound_is_journees(h):
    """Journee (1992): Lewis forms exist for sigma >= 3 pi/32 (2 - 1/H) (H >= 1, 2 - H below);
    below it the contour is re-entrant. Checked on a 0.002 grid in sigma."""
    lo, _ = journee_sigma_bounds(h)
    assert fit_lewis(2 * h, 1.0, lo + 0.004).valid
    bad = fit_lewis(2 * h, 1.0, lo - 0.004)
    assert not bad.valid
    assert "re-entrant" in bad.reason or "conformal" in bad.reason


def test_refusals_name_the_reason():
    assert "sigma" in fit_lewis(2.0, 1.0, 1.2).reason
    assert "beam" in fit_lewis(0.0, 1.0, 0.8).reason
    r = fit_lewis(10.0, 1.0, 0.5)          # shallow V, B/2T = 5: below Journee's 0.530
    assert not r.valid and "B/2T = 5.0000" in r.reason


def test_closed_forms_of_the_circle():
    fit = fit_lewis(2.0, 1.0, math.pi / 4)
    half_circle = RHO * math.pi / 2          # rho pi R^2/2
    assert heave_added_mass_inf(fit, RHO) == pytest.approx(half_circle, rel=1e-12)
    assert sway_added_mass_zero(fit, RHO) == pytest.approx(half_circle, rel=1e-12)
    assert roll_added_inertia_inf(fit, RHO) == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("h, sigma", [(0.6, 0.8), (1.0, 0.95), (1.0, 0.6), (2.0, 0.9)])
def test_closed_forms_agree_with_the_multipole_series(h, sigma):
    """Independent check of the closed forms and of the multipole machinery: the omega -> inf
    least-squares series (phi = 0 on the surface) and the omega -> 0 sway solution.
    Tolerance 2e-3: truncation of 12 multipoles with the waterline-corner singularity."""
    fit = fit_lewis(2 * h, 1.0, sigma)
    lim = solve_lewis_infinite(fit, RHO)
    assert lim.a33 == pytest.approx(heave_added_mass_inf(fit, RHO), rel=2e-3)
    assert lim.a44 == pytest.approx(roll_added_inertia_inf(fit, RHO), rel=2e-3)
    low = solve_lewis(fit, np.array([1e-3]), RHO, G)       # K T = 1e-7
    assert low.a22[0] == pytest.approx(sway_added_mass_zero(fit, RHO), rel=2e-3)


def test_lewis_forms_are_wall_sided_and_box_like_ones_dip_below_the_keel():
    """dy/dtheta = 0 at the waterline for every Lewis form; sigma -> 1 at B/2T = 2 gives
    a3 < -(1 - a1)/9 and a bottom deeper than the centreline draft."""
    for h, sigma in ((1.0, 0.6), (2.0, 0.9), (0.6, 0.8)):
        fit = fit_lewis(2 * h, 1.0, sigma)
        y, _ = fit.contour(np.array([0.5 * math.pi - 1e-4, 0.5 * math.pi]))
        assert abs(y[1] - y[0]) < 1e-7                    # O(dtheta^2): vertical tangent
        assert fit.max_depth == pytest.approx(1.0, abs=1e-9)
    box = fit_lewis(4.0, 1.0, 1.0)
    assert box.valid and box.a3 < -(1 - box.a1) / 9
    assert box.max_depth > 1.01
