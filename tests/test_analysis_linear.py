"""Linear analysis on databases with known answers: 1-DOF limits, rigid-body modes, fin DC gain,
the linear model against its own frequency-domain equations, static gains, root locus."""

import numpy as np
import pytest

from seakeep_model.analysis.eigen import modes, one_dof_oscillator, rigid_body_dofs, ship_mode
from seakeep_model.analysis.linearize import (
    OperatingPoint,
    fin_moment_coefficient,
    linearize,
)
from seakeep_model.analysis.transfer import (
    EXCITATION_INPUTS,
    MOTION_OUTPUTS,
    actuator_magnification,
    closed_loop_poles,
    frequency_response,
    gain_for_roll_damping,
    roll_rate_feedback,
    static_gain,
    wave_rao,
)
from seakeep_model.errors import SeakeepError
from seakeep_model.motion.oscillator import Oscillator, magnification
from seakeep_model.strip.database import DOF_NAMES, HydroDatabase
from seakeep_model.symbolic import FinOptions, ModelOptions, build_model
from seakeep_model.symbolic.synthetic import KERNELS, kernel_response, synthetic_database

FINS = FinOptions(area=2.0, lift_slope=3.0, lever=8.0, max_angle=np.radians(25.0))

# the 1-DOF database: 100 m ship with G at the origin (no rigid-body coupling), constant added
# mass (A = A_inf: no memory), linear damping only in heave, roll, pitch and surge
MASS = 5.0e6
GYR = np.array([4.0, 25.0, 25.0])
A_INF = np.diag([0.05 * MASS, 0.9 * MASS, 0.8 * MASS, 0.1 * MASS * 16.0, 0.8 * MASS * 625.0,
                 0.6 * MASS * 625.0])
C_DIAG = np.array([0.0, 0.0, 1.2e7, 3.0e7, 8.0e9, 0.0])
B_DIAG = np.array([0.02 * MASS, 0.0, 1.5e6, 2.0e6, 1.0e9, 0.0])


def one_dof_database(heave_kernel=False) -> HydroDatabase:
    w_e = np.geomspace(0.05, 5.0, 120)
    n = len(w_e)
    a = np.zeros((3, n, 6, 6))
    b = np.zeros((3, n, 6, 6))
    a[0] = A_INF
    if heave_kernel:
        k = kernel_response(KERNELS[(2, 2)], w_e)
        a[0, :, 2, 2] += k.imag / w_e
        b[0, :, 2, 2] = k.real
    a_inf = np.zeros((3, 6, 6))
    a_inf[0] = A_INF
    m = np.diag(np.concatenate([[MASS] * 3, MASS * GYR**2]))
    return HydroDatabase(
        name="one-dof", rho=1025.0, g=9.81, ref=np.zeros(3), mass_matrix=m,
        restoring=np.diag(C_DIAG), omega_e=w_e, added_mass=a, damping=b, added_mass_inf=a_inf,
        omega=np.array([0.5, 1.0]), heading_deg=np.array([180.0]), speed=np.array([0.0]),
        excitation=np.zeros((1, 1, 2, 6), dtype=complex), viscous_damping=np.diag(B_DIAG))


@pytest.fixture(scope="module")
def one_dof():
    return build_model(one_dof_database(), ModelOptions(fins=FINS))


@pytest.fixture(scope="module")
def synthetic():
    db = synthetic_database()
    return db, build_model(db, ModelOptions(fins=FINS))


def test_linear_model_names_units_and_sizes(synthetic):
    _, model = synthetic
    lin = linearize(model, OperatingPoint(speed=5.0))
    assert lin.inputs[:2] == ("fin.angle", "rudder.angle")
    assert set(EXCITATION_INPUTS) <= set(lin.inputs) and "ship.speed" not in lin.inputs
    assert lin.outputs[:6] == MOTION_OUTPUTS
    assert lin.sys.nstates == model.nx and lin.sys.ninputs == len(lin.inputs)
    assert list(lin.sys.input_labels)[0] == "fin_angle"  # python-control labels: '.' -> '_'
    assert lin.units["motion.roll"] == "rad" and lin.units["acceleration.heave"] == "m/s2"
    assert lin.units["excitation.moment.k"] == "N.m"


def test_one_dof_limit_eigenvalues_equal_the_analytic_oscillator(one_dof):
    # heave, roll and pitch are uncoupled 1-DOF oscillators (G at the origin, diagonal
    # matrices, no memory): lambda = -nu +- i wd exactly, nu = b/2a, wn = sqrt(c/a)
    lin = linearize(one_dof)
    found = modes(lin)
    for j, dof in ((2, "heave"), (3, "roll"), (4, "pitch")):
        a = np.concatenate([[MASS] * 3, MASS * GYR**2])[j] + A_INF[j, j]
        wn = np.sqrt(C_DIAG[j] / a)
        zeta = B_DIAG[j] / (2 * np.sqrt(a * C_DIAG[j]))
        m = ship_mode(found, dof)
        # eigenvalues of a 12x12 real matrix whose oscillatory eigenvalues are simple and
        # well separated: backward-stable QR gives ~1e-13 relative; 1e-10 leaves margin
        assert m.natural_frequency == pytest.approx(wn, rel=1e-10)
        assert m.damping_ratio == pytest.approx(zeta, rel=1e-10)
        assert m.participation[j] == pytest.approx(1.0, abs=1e-12)
        # and the 1-DOF estimate of eigen.py (database diagonal about G) is the same oscillator
        osc = one_dof_oscillator(one_dof_database(), dof)
        assert osc.natural_frequency == pytest.approx(wn, rel=1e-9)  # brentq xtol 1e-12
        assert osc.damping_factor == pytest.approx(zeta, rel=1e-9)


def test_rigid_body_modes_are_flagged_not_reported_as_oscillations(one_dof):
    lin = linearize(one_dof)
    found = modes(lin)
    rigid = [m for m in found if m.kind == "rigid-body"]
    assert [m.dominant for m in rigid] == ["surge", "sway", "yaw"]
    # zero eigenvalues: surge position (its velocity is damped), sway and yaw position and
    # velocity (no restoring, no damping): 5
    assert rigid_body_dofs(lin) == (("surge", "sway", "yaw"), 5)
    assert all(np.isnan(m.natural_frequency) and m.period == np.inf for m in rigid)
    # surge velocity decays at b11 / (m + a11): an aperiodic mode, exact
    surge = [m for m in found if m.kind == "aperiodic"]
    assert len(surge) == 1 and surge[0].dominant == "surge"
    assert -surge[0].eigenvalue.real == pytest.approx(B_DIAG[0] / (MASS + A_INF[0, 0]),
                                                      rel=1e-10)
    assert all(m.stable for m in found)


def test_heave_with_memory_eigenvalues_are_the_roots_of_the_characteristic_polynomial():
    # heave kernel K(s) = sum k s / (s^2 + 2 z w0 s + w0^2) (exact rational, 2 terms): the
    # heave modes solve (m + A_inf) s^2 + (b + K(s)) s + c = 0; times Q(s) a degree-6
    # polynomial. Asked for a tight fit, the fit recovers the exact rational (order 4).
    db = one_dof_database(heave_kernel=True)
    model = build_model(db, ModelOptions(fit_tol=1e-9))
    fit = [f for f in model.radiation.fits if (f.i, f.j) == (2, 2)][0]
    assert fit.error < 1e-6
    terms = KERNELS[(2, 2)]
    qs = [np.array([1.0, 2 * z * w0, w0**2]) for _, z, w0 in terms]
    q = np.polymul(qs[0], qs[1])
    num = sum(k * np.polymul([1.0, 0.0], qs[1 - i]) for i, (k, _, _) in enumerate(terms))
    a = MASS + A_INF[2, 2]
    poly = np.polyadd(np.polymul([a, B_DIAG[2], C_DIAG[2]], q), np.polymul([1.0, 0.0], num))
    expect = np.sort_complex(np.roots(poly))
    lam = np.linalg.eigvals(linearize(model).sys.A)
    got = np.array([lam[np.argmin(np.abs(lam - e))] for e in expect])
    # fit error 1e-6 of the kernel perturbs simple roots by about that much relative
    np.testing.assert_allclose(got, expect, rtol=1e-5)


def test_fin_to_roll_dc_gain_is_fin_moment_coefficient_over_c44(synthetic):
    db, model = synthetic
    u = 6.0
    lin = linearize(model, OperatingPoint(speed=u))
    k_fin = 2 * 0.5 * 1025.0 * u**2 * FINS.area * FINS.lift_slope * FINS.lever
    assert fin_moment_coefficient(model, OperatingPoint(speed=u)) == pytest.approx(k_fin,
                                                                                    rel=1e-12)
    # the synthetic roll row of C(U) is C44 alone (no roll speed terms) and the sway/yaw
    # drift is free or decoupled, so the steady heel is K_fin / C44 exactly
    assert np.all(db.added_mass[1:, :, 3, :] == 0) and np.all(db.damping[1:, :, 3, :] == 0)
    gain = static_gain(lin, ["fin.angle"], ["motion.roll"])[0, 0]
    assert gain == pytest.approx(k_fin / db.restoring[3, 3], rel=1e-9)  # lstsq round-off
    # fin effectiveness scales with U^2: the linear model is only valid at its own speed
    lin2 = linearize(model, OperatingPoint(speed=2 * u))
    assert static_gain(lin2, ["fin.angle"], ["motion.roll"])[0, 0] == pytest.approx(
        4 * gain, rel=1e-9)
    # the frequency response tends to the same value
    h = frequency_response(lin, ["fin.angle"], ["motion.roll"], [1e-7])[0, 0, 0]
    assert h.real == pytest.approx(gain, rel=1e-5)  # O(w) terms of the drift coupling


def test_fin_roll_magnification_is_the_book_magnification_factor(one_dof):
    # decoupled roll (G at the origin): fin -> roll is K_fin / (c - a w^2 + i b w), so
    # |H| / H(0) = mu(Lambda, kappa) of book eq. 4.8a exactly
    lin = linearize(one_dof, OperatingPoint(speed=6.0))
    a = MASS * GYR[0] ** 2 + A_INF[3, 3]
    osc = Oscillator(a=a, b=B_DIAG[3], c=C_DIAG[3])
    w = np.linspace(0.05, 3.0, 60)
    expect = magnification(osc.tuning(w), osc.damping_factor)
    # rounding only: a 12-state solve per frequency
    np.testing.assert_allclose(actuator_magnification(lin, "fin.angle", "motion.roll", w),
                               expect, rtol=1e-9)


def test_static_gain_refuses_outputs_that_see_a_free_mode(synthetic):
    _, model = synthetic
    lin = linearize(model, OperatingPoint(speed=0.0))
    with pytest.raises(SeakeepError, match="free rigid-body mode"):
        static_gain(lin, ["force.external.y"], ["motion.sway"])


def test_operating_point_outside_the_fin_limit_is_refused(synthetic):
    _, model = synthetic
    with pytest.raises(SeakeepError, match="fin.angle"):
        linearize(model, OperatingPoint(speed=5.0, fin_angle=np.radians(30.0)))


def test_wave_rao_equals_the_models_own_frequency_domain_equations(synthetic):
    # independent of CasADi: at zero speed Z(we) = -we^2 (M + A_inf) + i we B_visc + C +
    # i we K_fit(i we), K_fit the model's fitted memory; the linear wave RAO must be Z^-1 X
    db, model = synthetic
    rad = model.radiation
    for mu in (180.0, 120.0, 90.0):
        lin = linearize(model, OperatingPoint(speed=0.0, heading_deg=mu))
        rao, we = wave_rao(lin, db.omega)
        x = model.excitation.interpolate(db.omega, np.full(len(db.omega), mu), 0.0)
        for k in range(0, len(we), 5):
            w = we[k]
            kfit = rad.c @ np.linalg.solve(1j * w * np.eye(rad.n_states) - rad.a, rad.b)
            z = (-(w**2) * (db.mass_matrix + db.added_mass_inf[0])
                 + 1j * w * db.viscous_damping + db.restoring + 1j * w * kfit)
            ref = np.linalg.solve(z, x[k])
            # the same linear system solved in two forms (6x6 impedance vs the full state
            # space); condition numbers ~1e6 leave ~1e-10 agreement, 1e-7 is safe
            np.testing.assert_allclose(rao[k], ref, rtol=1e-7,
                                       atol=1e-8 * np.max(np.abs(ref)))


def test_roll_rate_feedback_adds_roll_damping(synthetic):
    _, model = synthetic
    lin = linearize(model, OperatingPoint(speed=8.0))
    roll = ship_mode(modes(lin), "roll")
    ol = roll_rate_feedback(lin)
    poles = closed_loop_poles(ol, [0.0, 0.5])
    np.testing.assert_allclose(np.sort_complex(poles[0]),
                               np.sort_complex(np.linalg.eigvals(lin.sys.A)), rtol=1e-9)
    # small-gain perturbation: d lambda / dK = -(residue of fin -> roll rate at the roll pole)
    # is a shift to the left for positive fin moment per positive angle
    moved = poles[1][np.argmin(np.abs(poles[1] - roll.eigenvalue))]
    assert moved.real < roll.eigenvalue.real
    k = gain_for_roll_damping(lin, 0.2)
    cl = closed_loop_poles(ol, [k])[0]
    near = cl[np.argmin(np.abs(cl - roll.eigenvalue))]
    assert -near.real / abs(near) == pytest.approx(0.2, abs=1e-6)


def test_dof_names_are_the_database_order():
    assert MOTION_OUTPUTS == tuple(f"motion.{d}" for d in DOF_NAMES)
