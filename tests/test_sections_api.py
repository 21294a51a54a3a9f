"""compute_sections: the interface of INTERFACES.md, method choice, dry sections, errors,
the Tasai-sign levers and the consistency of the two methods through the API."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from seakeep_model.errors import SeakeepError
from seakeep_model.sections import SectionCoefficients, compute_sections
from seakeep_model.sections.lewis import fit_lewis

RHO, G = 1025.0, 9.81
OMEGA = np.array([0.3, 0.6, 1.0, 1.5])


def _lewis_section(beam: float, draft: float, sigma: float) -> SimpleNamespace:
    fit = fit_lewis(beam, draft, sigma)
    y, z = fit.contour(np.linspace(0.0, 0.5 * math.pi, 300))
    z[-1] = 0.0
    y = np.concatenate([y, [y[-1]]])             # wall-sided above the waterline
    z = np.concatenate([np.maximum(z, 0.0), [-1.0]])
    z[:-2] = np.maximum(z[:-2], 1e-9)
    keep = np.concatenate([[True], np.diff(z) < 0])   # strictly decreasing
    return SimpleNamespace(beam=beam, draft=draft, area=sigma * beam * draft,
                           y=y[keep], z=z[keep])


def _box(beam: float, draft: float) -> SimpleNamespace:
    return SimpleNamespace(beam=beam, draft=draft, area=beam * draft,
                           y=np.full(3, beam / 2), z=np.array([draft, 0.0, -1.0]))


def test_shapes_names_and_method_record():
    secs = [_lewis_section(10.0, 5.0, math.pi / 4), _box(12.0, 3.0),
            SimpleNamespace(beam=0.0, draft=0.0, area=0.0, y=np.zeros(2),
                            z=np.array([1.0, 0.0]))]
    c = compute_sections(secs, OMEGA, rho=RHO, g=G)
    assert isinstance(c, SectionCoefficients)
    assert c.method == ("lewis", "frank", "dry")      # the box is 8 % off its Lewis form
    assert c.lewis_deviation[1] > 0.05 > c.lewis_deviation[0]
    for name in ("a33", "b33", "a22", "b22", "a44", "b44", "a24", "b24", "l_eta", "l_w"):
        assert getattr(c, name).shape == (3, OMEGA.size), name
        assert np.all(getattr(c, name)[2] == 0.0), name           # dry section
    for name in ("a33_inf", "a22_inf", "a44_inf", "a24_inf"):
        assert getattr(c, name).shape == (3,)
        assert getattr(c, name)[2] == 0.0
    np.testing.assert_array_equal(c.omega, OMEGA)


def test_levers_are_tasai_sign_and_consistent():
    """a24 = a22 l_eta, b24 = b22 l_w, levers from O1 downward positive (INTERFACES.md);
    Tasai's H0 = 2, sigma = 0.9 Lewis section has l_eta = -0.8 T at low frequency (the sway
    force acts above the waterline for such a wide form); b44 = b22 l_w^2."""
    sec = SimpleNamespace(beam=4.0, draft=1.0, area=0.9 * 4.0)
    c = compute_sections([sec], np.array([0.05, 1.0, 2.0]), rho=RHO, g=G)
    assert c.method == ("lewis",)
    np.testing.assert_allclose(c.a24, c.a22 * c.l_eta, rtol=1e-12)
    np.testing.assert_allclose(c.b24, c.b22 * c.l_w, rtol=1e-12)
    assert c.l_eta[0, 0] == pytest.approx(-0.8, abs=0.05)
    np.testing.assert_allclose(c.b44, c.b22 * c.l_w**2, rtol=2e-3)   # truncation


def test_deep_section_sway_force_acts_below_the_waterline():
    """A deep narrow section (B/2T = 0.3, sigma = 0.9) is plate-like in sway: the sway force
    acts well below O1 (0 < l_eta < T), unlike the wide form above."""
    c = compute_sections([SimpleNamespace(beam=1.2, draft=2.0, area=0.9 * 2.4)],
                         np.array([0.3]), rho=RHO, g=G)
    assert 0.0 < c.l_eta[0, 0] < 2.0


def test_lewis_and_frank_agree_through_the_api():
    """Lewis-shaped offsets: both methods, within 1 % (Frank discretisation, measured
    < 0.3 %), and the roll lever within 0.01 T."""
    sec = _lewis_section(8.0, 4.0, 0.8)
    a = compute_sections([sec], OMEGA, RHO, G, method="lewis")
    b = compute_sections([sec], OMEGA, RHO, G, method="frank")
    assert a.method == ("lewis",) and b.method == ("frank",)
    for name in ("a33", "b33", "a22", "b22", "a44"):
        x, y = getattr(a, name), getattr(b, name)
        assert np.max(np.abs(x - y)) < 0.01 * np.max(np.abs(x)), name
    assert np.max(np.abs(a.l_eta - b.l_eta)) < 0.01 * 4.0
    assert b.a33_inf[0] == pytest.approx(a.a33_inf[0], rel=5e-3)


def test_identical_sections_give_identical_rows():
    secs = [_box(10.0, 4.0), _box(10.0, 4.0), _lewis_section(6.0, 3.0, 0.7)]
    c = compute_sections(secs, OMEGA, RHO, G)
    np.testing.assert_array_equal(c.a33[0], c.a33[1])
    np.testing.assert_array_equal(c.l_w[0], c.l_w[1])


def test_auto_falls_back_to_frank_where_lewis_is_refused():
    """A shallow V, B/2T = 5, sigma = 0.5: below Journee's Lewis bound 0.530."""
    v = SimpleNamespace(beam=10.0, draft=1.0, area=5.0, y=np.array([0.0, 5.0, 5.0]),
                        z=np.array([1.0, 0.0, -1.0]))
    c = compute_sections([v], OMEGA, RHO, G)
    assert c.method == ("frank",)
    assert not c.lewis[0].valid
    assert np.all(c.b33 > 0) and np.all(c.a33 > 0)
    with pytest.raises(SeakeepError, match="section 0"):
        compute_sections([v], OMEGA, RHO, G, method="lewis")


@pytest.mark.parametrize("sec, omega, match", [
    (SimpleNamespace(beam=float("nan"), draft=1.0, area=1.0), OMEGA, "section 0: beam"),
    (SimpleNamespace(beam=2.0, draft=-1.0, area=1.0), OMEGA, "section 0: draft"),
    (SimpleNamespace(beam=2.0, draft=1.0, area=2.5), OMEGA, "sigma = 1.2500 outside"),
    (SimpleNamespace(beam=2.0, draft=1.0, area=1.5), np.array([0.5, 0.0]), r"omega\[1\]"),
    (SimpleNamespace(beam=2.0, draft=1.0, area=1.5), np.array([0.5, np.nan]), r"omega\[1\]"),
])
def test_bad_input_raises_with_the_index_and_value(sec, omega, match):
    with pytest.raises(SeakeepError, match=match):
        compute_sections([SimpleNamespace(beam=2.0, draft=1.0, area=1.5), sec][1:], omega)


def test_bad_method_and_constants():
    sec = SimpleNamespace(beam=2.0, draft=1.0, area=1.5)
    with pytest.raises(SeakeepError, match="method"):
        compute_sections([sec], OMEGA, method="strip")
    with pytest.raises(SeakeepError, match="rho"):
        compute_sections([sec], OMEGA, rho=-1.0)
    with pytest.raises(SeakeepError, match="close-fit"):
        compute_sections([sec], OMEGA, method="frank")


def test_auto_falls_back_to_frank_where_the_multipoles_do_not_converge():
    """B/2T = 0.05 (a deep fin-like Lewis form): the series does not converge, offsets are
    given, so "auto" takes the close-fit result and records why."""
    sec = _lewis_section(0.2, 2.0, 0.787)
    c = compute_sections([sec], np.array([1.0, 3.0]), RHO, G)
    assert c.method == ("frank",)
    assert c.lewis[0].valid and not c.lewis_converged[0] and c.multipoles[0] == 96
    assert np.all(c.b22 > 0) and np.all(c.a22 > 0)
