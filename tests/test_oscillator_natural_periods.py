"""natural_periods(hull): uncoupled heave, pitch, roll periods (motion.estimates)."""

import math
import sys
from types import SimpleNamespace

import numpy as np
import pytest

from seakeep_model.motion import estimates
from seakeep_model.motion.estimates import (
    integrate_stations,
    lewis_heave_coefficient,
    natural_period_estimates,
    natural_periods,
    sectional_added_mass,
)


def _stub_hull(c44=4.0e7):
    x = np.linspace(-50.0, 50.0, 11)
    return SimpleNamespace(
        sections=tuple(SimpleNamespace(beam=10.0, draft=4.0, area=36.0) for _ in x),
        stations=x, mass=4.0e6, cog=np.array([1.0, 0.0, 0.0]),
        gyradius=np.array([4.0, 25.0, 25.0]),
        inertia=np.diag(4.0e6 * np.array([4.0, 25.0, 25.0]) ** 2),
        hydrostatics=SimpleNamespace(c33=1.0e7, c35=2.0e6, c55=6.0e9, c44=c44), rho=1025.0, g=9.81,
    )


def test_the_natural_frequency_solves_the_frequency_dependent_equation(monkeypatch):
    # a33(w) = A0 (1 + 0.5/w) per unit length: heave w^2 (M + L A0 (1 + 0.5/w)) = c33
    a0 = 3.0e4
    monkeypatch.setattr(
        estimates, "_sectional_added_mass_function",
        lambda hull, lo, hi: (lambda w: np.full(11, a0 * (1 + 0.5 / w)), "test"),
    )
    hull = _stub_hull()
    est = natural_period_estimates(hull)
    w3 = 2 * np.pi / est["period_heave"]
    added = a0 * (1 + 0.5 / w3) * 100.0  # int over L = 100 m of a constant: exact in Simpson
    assert est["added_mass_heave"] == pytest.approx(added, rel=1e-12)
    assert w3**2 * (hull.mass + added) == pytest.approx(hull.hydrostatics.c33, rel=1e-9)
    # pitch: lever arms from the CG at x = 1 m; Simpson on 11 points integrates x^2 exactly
    w5 = 2 * np.pi / est["period_pitch"]
    lever2 = integrate_stations(hull.stations, (hull.stations - 1.0) ** 2)
    assert lever2 == pytest.approx((51.0**3 + 49.0**3) / 3, rel=1e-12)
    added5 = a0 * (1 + 0.5 / w5) * lever2
    # restoring about the CG: c55 + 2 x_g c35 + x_g^2 c33 (CG 1 m forward of the origin)
    c55_cog = 6.0e9 + 2 * 1.0 * 2.0e6 + 1.0e7
    assert w5**2 * (hull.inertia[1, 1] + added5) == pytest.approx(c55_cog, rel=1e-9)
    # roll: book's virtual inertia, 20 % added: T = 2 pi sqrt(1.2 M kxx^2 / c44)
    assert est["period_roll"] == pytest.approx(2 * np.pi * np.sqrt(1.2 * 4.0e6 * 16 / 4.0e7))
    assert set(natural_periods(hull)) == {"period_heave", "period_pitch", "period_roll"}


def test_unstable_roll_has_no_period(monkeypatch):
    monkeypatch.setattr(estimates, "_sectional_added_mass_function",
                        lambda hull, lo, hi: (lambda w: np.zeros(11), "test"))
    periods = natural_periods(_stub_hull(c44=-1.0e6))
    assert periods["period_roll"] == math.inf
    # no added mass: the dry heave period 2 pi sqrt(M/c33)
    assert periods["period_heave"] == pytest.approx(2 * np.pi * np.sqrt(4.0e6 / 1.0e7))


def test_lewis_fallback_when_sections_are_unavailable(monkeypatch):
    monkeypatch.setitem(sys.modules, "seakeep_model.sections", None)  # import fails
    hull = _stub_hull()
    with pytest.warns(RuntimeWarning, match="Lewis"):
        est = natural_period_estimates(hull)
    coef = lewis_heave_coefficient(10.0, 4.0, 36.0)
    added = sectional_added_mass(10.0, coef, 1025.0) * 100.0
    assert est["added_mass_heave"] == pytest.approx(added, rel=1e-12)
    assert est["added_mass_method"].startswith("Lewis")


def test_lewis_coefficient_is_one_for_every_ellipse():
    # a half-ellipse (sigma = pi/4) of any B/T has the half-circle's added mass rho pi B^2/8
    beam = np.array([1.0, 2.0, 5.0, 10.0])
    draft = np.array([1.0, 3.0, 1.0, 2.0])
    area = np.pi / 4 * beam * draft
    assert lewis_heave_coefficient(beam, draft, area) == pytest.approx(1.0, rel=1e-12)
    assert lewis_heave_coefficient(0.0, 1.0, 0.0) == 0.0  # dry section


def test_box_hull_periods_are_self_consistent():
    hull_module = pytest.importorskip("seakeep_model.hull")
    sections_module = pytest.importorskip("seakeep_model.sections")
    hull = hull_module.load_hull("box")
    est = natural_period_estimates(hull)
    hs = hull.hydrostatics
    w3 = 2 * np.pi / est["period_heave"]
    # the added mass returned is the strip integral of the sections' a33 at w3 itself
    # (within the PCHIP interpolation between 40 log-spaced frequencies: < 1e-3)
    coef = sections_module.compute_sections(hull.sections, np.array([w3]), rho=hull.rho, g=hull.g)
    direct = integrate_stations(hull.stations, coef.a33[:, 0])
    assert est["added_mass_heave"] == pytest.approx(direct, rel=1e-3)
    assert w3**2 * (hull.mass + est["added_mass_heave"]) == pytest.approx(hs.c33, rel=1e-8)
    # added mass lengthens the period beyond the dry one
    assert est["period_heave"] > 2 * np.pi * np.sqrt(hull.mass / hs.c33)
    # roll with the book's 20 % added inertia: T = 2 pi k' / sqrt(g GM), k' = kxx sqrt(1.2)
    k_virtual = hull.gyradius[0] * np.sqrt(1.2)
    expected_roll = 2 * np.pi * k_virtual * np.sqrt(hull.mass / hs.c44)
    assert est["period_roll"] == pytest.approx(expected_roll, rel=1e-12)
