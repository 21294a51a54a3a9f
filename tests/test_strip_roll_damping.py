"""Viscous roll damping from the hull file's [roll_damping] table."""

from __future__ import annotations

import math

import numpy as np
import pytest

from seakeep_model.errors import SeakeepError
from seakeep_model.hull import BilgeKeels, RollDamping
from seakeep_model.strip.build import hydro_database, strip_model_for
from seakeep_model.strip.model import strip_model


@pytest.fixture(scope="module")
def box():
    # the built-in box barge carries [roll_damping] fraction_of_critical = 0.05
    return strip_model_for("box", "stf", (0.1, 4.0))


@pytest.fixture(scope="module")
def wigley():
    return strip_model_for("wigley", "stf", (0.1, 4.0), roll_damping=None)


def _total_at_w0(model):
    """(virtual inertia about G, total linear damping about G) at the natural frequency;
    StripModel.matrices already includes the viscous linear part."""
    return model.roll_inertia_about_g(model.viscous.omega0)


def test_fraction_of_critical_is_the_total_at_the_natural_frequency(wigley):
    m = strip_model(wigley.ship, roll_damping=RollDamping(fraction_of_critical=0.05))
    inertia, total = _total_at_w0(m)
    c44 = m.ship.restoring[3, 3]
    # the figure is the TOTAL damping at the natural frequency (exact by construction)
    assert total == pytest.approx(2 * 0.05 * math.sqrt(c44 * inertia), rel=1e-9)
    assert m.viscous.omega0 == pytest.approx(math.sqrt(c44 / inertia), rel=1e-9)
    assert m.viscous.linear > 0


def test_hull_file_table_is_used(box):
    # the built-in box barge's [roll_damping] fraction_of_critical = 0.05
    inertia, total = _total_at_w0(box)
    assert total == pytest.approx(2 * 0.05 * math.sqrt(box.ship.restoring[3, 3] * inertia),
                                  rel=1e-9)
    assert "0.05 of critical" in box.viscous.source and box.viscous.linear > 0
    db = hydro_database("box", model=box, heading_deg=[90.0], speed=[0.0])
    assert db.viscous_damping[3, 3] == box.viscous.linear
    assert np.count_nonzero(db.viscous_damping) == 1


def test_viscous_extra_is_never_negative(wigley):
    # a figure below the potential damping adds nothing (the decay test measures the total)
    m = strip_model(wigley.ship, roll_damping=RollDamping(fraction_of_critical=1e-4))
    assert m.viscous.linear == 0.0


def test_extinction_coefficients_give_tasai_equivalent_damping(wigley):
    a, b = 0.12, 0.5          # per swing: d_phi = a phi + b phi^2 (phi in rad)
    m = strip_model(wigley.ship, roll_damping=RollDamping(extinction_a=a, extinction_b=b))
    inertia, total = _total_at_w0(m)
    w0 = m.viscous.omega0
    # Tasai eq. 5.2: B_eq = (2/pi) I' (a w0 + b we phi_a); linear part at w0 exact
    assert total == pytest.approx(2 / math.pi * inertia * a * w0, rel=1e-9)
    phi_a = math.radians(10)
    assert m.viscous.equivalent_linear(w0, phi_a) - m.viscous.linear == pytest.approx(
        2 / math.pi * inertia * b * w0 * phi_a, rel=1e-9)


def test_bilge_keels_scale_as_ikeda(box):
    def visc(span):
        keels = BilgeKeels(span=span, length=20.0, position=np.array([0.0, 6.0, 3.0]))
        return strip_model(box.ship, roll_damping=RollDamping(bilge_keels=keels)).viscous
    v1, v2 = visc(0.3), visc(0.6)
    # Ikeda's normal-force component: linear part ~ span^2, quadratic part ~ span
    assert v2.linear / v1.linear == pytest.approx(4.0, rel=1e-9)
    assert v2.quadratic / v1.quadratic == pytest.approx(2.0, rel=1e-9)


def test_negative_extinction_is_rejected(box):
    with pytest.raises(SeakeepError, match="extinction"):
        strip_model(box.ship, roll_damping=RollDamping(extinction_a=-0.1))
