"""The linearised built-in Wigley hull against strip theory (same StripModel, same database).

The linear model is the SymbolicModel at an operating point; its wave RAO H(i we) X(w) can
differ from the strip-theory RAO only through the time-domain representation: the fitted
radiation memory (zero-speed kernel) and the fitted speed terms. Requirement: within 2 % of
the DOF's peak RAO, except where the radiation fit's own error predicts more; that prediction
is the first-order perturbation dx = -Z^-1 (i we dK) x of the fit's kernel error dK
(transfer.radiation_fit_rao_error), independent of the state-space solution.

Measured on this hull (2026-12-14, with the radiation fit of that day; max error over the
46 table frequencies in % of the DOF's peak, first-order fit prediction in brackets):
head seas U = 0: surge 0.03, heave 0.27 (0.3), pitch 0.48 (0.4); U = 6.26 m/s: surge 0.16,
heave 1.05 (1.3), pitch 0.76 (1.0). Beam seas U = 0: heave 0.97 (1.0), sway 9.6 (9.8), roll
9.2 (9.4); U = 6.26 m/s similar (yaw, tiny, 28 (27)). The roll error sits at the roll
resonance (0.80 rad/s): the roll damping about G, B44 - 2 zG B24 + zG^2 B22 (body-axis
signs aside), is a small difference of large terms, so the few-% errors of the separately
fitted pairs (1,1), (1,3), (3,3) are amplified in it, and the Wigley roll is lightly damped
(zeta 0.02-0.03, no viscous damping in its hull file), so the resonant RAO inherits that
error. An earlier fit of the same pairs gave 52 % (predicted 62 %); fitting the sway-roll
block about G instead gave 5.5 %.
"""

import numpy as np
import pytest

from seakeep_model.analysis.eigen import comparison, modes, ship_mode
from seakeep_model.analysis.hull_model import cached_hull_model
from seakeep_model.analysis.linearize import OperatingPoint, fin_moment_coefficient, linearize
from seakeep_model.analysis.transfer import (
    frequency_response,
    radiation_fit_rao_error,
    static_gain,
    wave_rao,
)
from seakeep_model.strip.rao import solve_rao

SPEED = 6.264183905  # m/s: Fn = 0.2, a speed of the default excitation table (no interpolation)
DOMINANT = {180.0: (0, 2, 4), 90.0: (1, 2, 3)}  # surge heave pitch / sway heave roll


@pytest.fixture(scope="module")
def wigley():
    # the product's default grids (shared with test_analysis_cli.py in one process)
    hm = cached_hull_model("wigley")
    assert np.any(np.isclose(hm.database.speed, SPEED, rtol=1e-9))
    return hm


@pytest.mark.parametrize("speed", [0.0, SPEED])
@pytest.mark.parametrize("heading", [180.0, 90.0])
def test_linear_wave_rao_matches_strip_theory(wigley, speed, heading):
    db = wigley.database
    w = db.omega  # the excitation table's own frequencies: no interpolation of X
    lin = linearize(wigley.model, OperatingPoint(speed=speed, heading_deg=heading))
    rao, we = wave_rao(lin, w)
    ref = solve_rao(wigley.strip, w, [heading], [speed])["rao"].values[0, 0]
    np.testing.assert_allclose(we, solve_rao(wigley.strip, w, [heading], [speed])
                               ["omega_e"].values[0, 0], rtol=1e-12)
    fit = radiation_fit_rao_error(lin, db, w)["rao_error"]
    for j in DOMINANT[heading]:
        peak = np.max(np.abs(ref[:, j]))
        err = np.abs(rao[:, j] - ref[:, j])
        # 2 % of the peak, plus what the radiation fit's error explains; 1.5 x the first-order
        # prediction covers its second-order remainder (measured ratio <= 1.2 at the roll
        # resonance, where the perturbation is ~50 %)
        assert np.all(err <= 0.02 * peak + 1.5 * fit[:, j]), (j, np.max(err) / peak)
        if np.max(fit[:, j]) < 0.01 * peak:  # where the fit is good, 2 % alone must hold
            assert np.max(err) <= 0.02 * peak, (j, np.max(err) / peak)


def test_head_seas_zero_speed_within_two_percent_without_allowance(wigley):
    db = wigley.database
    lin = linearize(wigley.model, OperatingPoint(speed=0.0, heading_deg=180.0))
    rao, _ = wave_rao(lin, db.omega)
    ref = solve_rao(wigley.strip, db.omega, [180.0], [0.0])["rao"].values[0, 0]
    for j in DOMINANT[180.0]:
        peak = np.max(np.abs(ref[:, j]))
        assert np.max(np.abs(rao[:, j] - ref[:, j])) <= 0.02 * peak


def test_modes_of_the_wigley(wigley):
    db = wigley.database
    lin0 = linearize(wigley.model, OperatingPoint(speed=0.0))
    found = modes(lin0)
    # zero speed: surge, sway, yaw have no restoring -> flagged rigid-body modes, never a
    # natural period
    rigid = [m for m in found if m.kind == "rigid-body"]
    assert {m.dominant for m in rigid} == {"surge", "sway", "yaw"}
    assert all(m.stable for m in found)
    rows = {r["dof"]: r for r in comparison(lin0, db, wigley.hull)}
    for dof in ("heave", "pitch", "roll"):
        assert ship_mode(found, dof) is not None
        # the coupled mode and the 1-DOF oscillator about G (same mass, added mass at wn,
        # restoring) agree within 3 %: the memory makes the coupled eigenvalue see A(s) at a
        # complex s, and roll is coupled to sway (measured 2.4 %, 0.2 %, 1.3 %)
        assert rows[dof]["coupled_period"] == pytest.approx(rows[dof]["oscillator_period"],
                                                            rel=0.03)
    # forward speed: strip theory's sway-yaw with the Munk moment and no hull lift is
    # directionally unstable; the analysis must say so, and heave/pitch/roll stay stable
    found5 = modes(linearize(wigley.model, OperatingPoint(speed=SPEED)))
    unstable = [m for m in found5 if not m.stable]
    assert unstable and all(m.participation[[1, 5]].sum() > 0.9 for m in unstable)
    for dof in ("heave", "pitch", "roll"):
        assert ship_mode(found5, dof).stable


def test_fin_to_roll_dc_gain_of_the_wigley(wigley):
    point = OperatingPoint(speed=SPEED)
    lin = linearize(wigley.model, point)
    k_fin = fin_moment_coefficient(wigley.model, point)
    f = wigley.model.parameters
    pv = {v.name: v.start for v in f}
    assert k_fin == pytest.approx(2 * 0.5 * 1025.0 * SPEED**2 * pv["fin.area"]
                                  * pv["fin.lift_slope"] * pv["fin.lever"], rel=1e-12)
    gain = static_gain(lin, ["fin.angle"], ["motion.roll"])[0, 0]
    # K_fin / C44 up to the fitted roll-yaw speed stiffness (U S_1,35 couples the steady heel
    # to the yaw balance, which the Munk moment closes): measured 0.02 %, allowed 0.5 %
    assert gain == pytest.approx(k_fin / wigley.database.restoring[3, 3], rel=5e-3)


def test_point_and_acceleration_outputs_follow_the_motion_rao(wigley):
    # the acceleration outputs carry a direct feed-through D of the excitation (nu' depends on
    # the force at once); in steady harmonic motion they must still be -we^2 times the
    # displacement, and the bow point's vertical motion heave + y roll - x pitch
    lin = linearize(wigley.model, OperatingPoint(speed=SPEED, heading_deg=135.0))
    outs = ("motion.heave", "motion.roll", "motion.pitch", "acceleration.heave",
            "point.bow.displacement", "point.bow.acceleration")
    w = wigley.database.omega[::5]
    rao, we = wave_rao(lin, w, outputs=outs)
    xb, yb, _ = wigley.hull.points["bow"]
    z_bow = rao[:, 0] + yb * rao[:, 1] - xb * rao[:, 2]
    scale = np.max(np.abs(rao), axis=0)
    # identities of the model's algebra: round-off of the state-space solve only
    np.testing.assert_allclose(rao[:, 3], -(we**2) * rao[:, 0], atol=1e-9 * scale[3])
    np.testing.assert_allclose(rao[:, 4], z_bow, atol=1e-9 * scale[4])
    np.testing.assert_allclose(rao[:, 5], -(we**2) * z_bow, atol=1e-9 * scale[5])


def test_rudder_to_roll_high_frequency_limit(wigley):
    # above every mode the response is inertia-dominated, x ~ -(M + A_inf)^-1 tau / w^2 with
    # the rudder's tau = Y (0, 1, 0, -z_R, 0, x_R) at its centre of pressure. The initial
    # roll acceleration (M + A_inf)^-1 tau is to port (< 0) for a positive angle of a rudder
    # below the waterline: the -z_R Y moment outweighs the sway force's roll through the
    # rigid-body and added-mass sway-roll coupling, which opposes it (65 % here); the
    # displacement at high frequency is in antiphase with the acceleration.
    lin = linearize(wigley.model, OperatingPoint(speed=SPEED))
    w = 40.0  # rad/s, 10x the highest radiation-table frequency: memory terms ~ 1/w smaller
    h = frequency_response(lin, ["rudder.angle"], ["motion.roll"], [w])[0, 0, 0]
    pv = {v.name: v.start for v in wigley.model.parameters}
    y = 0.5 * 1025.0 * SPEED**2 * pv["rudder.area"] * pv["rudder.lift_slope"]
    tau = y * np.array([0, 1, 0, -pv["rudder.z"], 0, pv["rudder.x"]])
    m = wigley.database.mass_matrix + wigley.database.added_mass_inf[0]
    acc = np.linalg.solve(m, tau)[3]
    assert acc < 0
    expect = -acc / w**2
    # O(1/w) corrections of the memory and damping at 40 rad/s: a few %; allow 10 %
    assert h.real == pytest.approx(expect, rel=0.1)
    assert abs(h.imag) < 0.1 * abs(h.real)
