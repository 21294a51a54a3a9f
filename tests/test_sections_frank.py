"""Close-fit (Frank) method: agreement with the multipoles on Lewis shapes, energy,
irregular frequencies and their removal by the waterline lid."""

import math

import numpy as np
import pytest

from seakeep_model.errors import SeakeepError
from seakeep_model.sections.frank import (
    irregular_wavenumbers,
    solve_frank,
    solve_frank_infinite,
    wetted_contour,
)
from seakeep_model.sections.lewis import fit_lewis
from seakeep_model.sections.multipole import solve_lewis, solve_lewis_infinite

RHO, G = 1025.0, 9.81


def _lewis_offsets(h: float, sigma: float, t: float = 1.0):
    fit = fit_lewis(2 * h * t, t, sigma)
    y, z = fit.contour(np.linspace(0.0, 0.5 * math.pi, 600))
    z[-1] = 0.0
    return fit, y, np.maximum(z, 0.0)


@pytest.mark.parametrize("h, sigma, label", [
    (1.0, math.pi / 4, "circle"),
    (1.0, 0.95, "rectangle-like"),
    (1.0, 0.6, "triangle-like"),
    (2.0, 0.9, "wide, Tasai's H0 = 2"),
    (0.6, 0.8, "deep"),
])
def test_frank_agrees_with_multipoles_on_lewis_shapes(h, sigma, label):
    """Same contour, two methods. Tolerance 1 % of each coefficient's largest value over
    omega^2 B/2g = 0.1-2: 60 panels Richardson-extrapolated with 30 (measured 0.01-0.6 %,
    the largest on the dimpled-keel rectangle-like form; without extrapolation 0.5-1.5 %)."""
    fit, y, z = _lewis_offsets(h, sigma)
    om = np.sqrt(np.array([0.1, 0.5, 1.0, 2.0]) * G / h)
    m = solve_lewis(fit, om, RHO, G)
    f = solve_frank(y, z, om, RHO, G)
    names = ["a33", "b33", "a22", "b22"]
    if label != "circle":                       # the circle has no roll about O1
        names += ["a44", "b44", "a42", "b42"]
    for name in names:
        ref = getattr(m, name)
        assert np.max(np.abs(getattr(f, name) - ref)) < 0.01 * np.max(np.abs(ref)), (label,
                                                                                      name)


def test_frank_infinite_frequency_agrees_with_multipoles():
    """phi = 0 on the surface; tolerance 0.5 %: the panel error after extrapolation plus the
    0.1 % truncation of the multipole a22 (measured 0.05-0.2 %)."""
    fit, y, z = _lewis_offsets(2.0, 0.9)
    a = solve_frank_infinite(y, z, RHO)
    b = solve_lewis_infinite(fit, RHO)
    for name in ("a33", "a22", "a42", "a44"):
        assert getattr(a, name) == pytest.approx(getattr(b, name), rel=5e-3), name


def test_frank_energy_relation_and_reciprocity():
    """b = rho g^2 Abar^2/omega^3; A24 = A42. Tolerance 0.5 %: the two routes differ by the
    panel discretisation error (measured 0.1 % on this dimpled-keel form, 0.02-0.08 % on
    others; 1.4 % without the extrapolation)."""
    _, y, z = _lewis_offsets(1.0, 0.95)
    om = np.sqrt(np.array([0.2, 0.8, 1.5]) * G)
    f = solve_frank(y, z, om, RHO, G)
    assert f.b33 == pytest.approx(RHO * G**2 * f.heave_wave_ratio**2 / om**3, rel=5e-3)
    assert f.b22 == pytest.approx(RHO * G**2 * f.sway_wave_ratio**2 / om**3, rel=5e-3)
    assert f.a24 == pytest.approx(f.a42, rel=5e-3)


@pytest.mark.parametrize("beam, draft", [(2.0, 1.0), (10.0, 1.0), (1.0, 2.0)])
def test_irregular_frequencies_of_a_rectangle_and_their_removal(beam, draft):
    """Boxes. The plain Frank system is singular at the interior sloshing frequencies
    K_n = (n pi/B) coth(n pi T/B) (n = 1 heave, n = 2 sway): the condition number there is
    > 10x its median over +-10 %. With the waterline lid, no such spike."""
    y, z = wetted_contour(np.full(3, beam / 2), np.array([draft, 0.0, -0.5]))
    k_irr = irregular_wavenumbers(beam, draft)
    for mode, kn in ((0, k_irr[0]), (1, k_irr[1])):
        k = kn * np.array([0.9, 0.95, 1.0, 1.05, 1.1])
        om = np.sqrt(k * G)
        plain = solve_frank(y, z, om, RHO, G, lid=False).condition[:, mode]
        lidded = solve_frank(y, z, om, RHO, G, lid=True).condition[:, mode]
        assert plain[2] > 10 * np.median(plain)
        assert lidded.max() < 3 * lidded.min()


def test_lid_removes_the_circle_irregular_frequency():
    """Half-immersed circle, heave, at the plain method's first irregular frequency
    (measured K R = 1.829; the rectangle estimate 1.713 is a lower bound): the plain result
    is badly off the multipole value, the lid result within 1 %."""
    fit, y, z = _lewis_offsets(1.0, math.pi / 4)
    kr = np.linspace(1.80, 1.86, 31)
    om = np.sqrt(kr * G)
    ref = solve_lewis(fit, om, RHO, G)
    plain = solve_frank(y, z, om, RHO, G, lid=False)
    lid = solve_frank(y, z, om, RHO, G, lid=True)
    err_plain = np.max(np.abs(plain.a33 - ref.a33)) / np.max(ref.a33)
    err_lid = np.max(np.abs(lid.a33 - ref.a33)) / np.max(ref.a33)
    assert err_plain > 0.2
    assert err_lid < 0.01
    assert irregular_wavenumbers(2.0, 1.0)[0] < 1.829


def test_wetted_contour_cuts_at_the_waterline_and_closes_the_keel():
    y, z = wetted_contour(np.array([2.0, 3.0, 3.0]), np.array([2.0, 1.0, -1.0]))
    assert y[0] == 0.0 and z[0] == 2.0              # keel point added on the centreplane
    assert z[-1] == 0.0 and y[-1] == pytest.approx(3.0)
    with pytest.raises(SeakeepError, match="strictly decreasing"):
        wetted_contour(np.array([1.0, 1.0]), np.array([0.0, 1.0]))
    with pytest.raises(SeakeepError, match="appendage"):         # a skeg of no thickness
        wetted_contour(np.array([0.0, 0.0, 2.0, 2.0]), np.array([3.0, 2.0, 1.0, 0.0]))
