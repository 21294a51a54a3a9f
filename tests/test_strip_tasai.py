"""Tasai (1971): sway, yaw and roll of the full-form "N-ship" model in three-node waves.

The paper's model (Table 4: L 3 m, B 0.5012 m, d 0.1686 m, 206.48 kg, GM 0.072 m,
T0 = 1.244 s) is the built-in hull "lewis" (its particulars on a parametric Lewis form;
the real body plan is not tabulated). As in the paper (section 5.1): the virtual roll
inertia J_x + I_x comes from the measured T0 (eq. 5.1: 5.717 kg m^2), a33 = W GM, and the
roll damping is equivalent-linear from Bertin's N (eq. 5.7), iterated to 0.1 %. Table 5's
N values are illegible in the scan; the Watanabe zero-speed estimate N = 0.0064 1/deg
(quoted in the paper) stands in for all speeds, with H/lambda0 = 1/50.

Three-node head waves on the node line (section 2.3) are two oblique waves at
mu = 180 +- theta3, sin(theta3) = 3 lambda0 / (2 B0), B0 = 8 m, each of amplitude za/2; for
a ship symmetric about its centre plane their lateral effects add and the vertical ones
cancel, so the lateral response per nodal amplitude za is the oblique-wave RAO at
mu = 180 - theta3 (with k = k0), and heave/pitch vanish.

What the paper measured, and how we compare: the measured points of Figs 11-22 are not
legible; the paper states that the computed (O.S.M.) resonant roll is 10-20 % ABOVE the
measured one, that the peak grows with Fn, that O.S.M. and N.S.M. differ only a little and
only in yaw, and that sway shows a hollow (yaw a hump) at roll resonance. Our computation
gives resonant roll/(k za) = 3.69, 4.21, 4.65, 5.12 at lambda0/L = 1.15, 1.225, 1.275, 1.35
for Fn = 0.10, 0.13, 0.16, 0.20 (the paper's Fig. 10 scale is 0-6), so by the paper's
10-20 % the measured peaks would be about 3.1-4.7; the peak positions match the uncoupled
w_e = w0 estimates (1.13, 1.20, 1.26, 1.33) within the 0.025 lambda0/L grid step.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from seakeep_model.hull import RollDamping, load_hull
from seakeep_model.strip.build import strip_model_for
from seakeep_model.strip.model import strip_model
from seakeep_model.strip.rao import solve_rao
from seakeep_model.strip.roll_damping import ViscousRoll

L, B0, W_KG, GM, T0 = 3.0, 8.0, 206.48, 0.072, 1.244
N_BERTIN = 0.0064          # 1/deg (Watanabe et al., zero speed, theta_m = 10 deg)
FN = (0.10, 0.13, 0.16, 0.20)
LAM = np.linspace(0.95, 1.6, 27) * L   # lambda0, m: around the roll resonances


def test_equivalent_linear_constant_of_eq_5_7():
    # (2/pi)(J_x + I_x) Theta with J+I = 0.5828 kgf m s^2 and Theta = 3.6 deg = 1.3356
    inertia = 0.5828 * 9.80665                       # kg m^2 (5.715)
    b_rad = N_BERTIN * 180 / math.pi                 # Bertin N per rad
    visc = ViscousRoll(0.0, 0.75 * inertia * b_rad, 5.05, inertia, "")
    theta_bar, we = 2.5, 5.0
    phi_a = theta_bar * math.radians(3.6)            # theta_a = theta_bar * Theta
    a32_kgf = visc.equivalent_linear(we, phi_a) / 9.80665
    # the paper's constant to its 5 printed digits
    assert a32_kgf == pytest.approx(1.3356 * N_BERTIN * we * theta_bar, rel=1e-4)


@pytest.fixture(scope="module")
def models():
    hull = load_hull("lewis")
    spec = RollDamping(extinction_b=N_BERTIN * 180 / math.pi)
    base = strip_model_for(hull, "stf", (2.0, 12.0), roll_damping=None)
    ship = base.ship
    c = ship.restoring.copy()
    c[3, 3] = W_KG * ship.g * GM                                    # a33 = W GM
    w0 = 2 * math.pi / T0
    virtual = c[3, 3] / w0**2                                       # eq. 5.1: 5.717 kg m^2
    added = base.roll_inertia_about_g(w0)[0] - ship.inertia[0, 0]
    inertia = ship.inertia.copy()
    inertia[0, 0] = virtual - added
    ship = dataclasses.replace(ship, restoring=c, inertia=inertia)
    return {m: strip_model(ship, v, lat, roll_damping=spec)
            for m, (v, lat) in {"nsm": ("stf", "nsm"), "osm": ("osm", "osm")}.items()}


def _three_node(model, fn):
    g = model.ship.g
    k0 = 2 * np.pi / LAM
    w = np.sqrt(g * k0)
    theta3 = np.degrees(np.arcsin(3 * LAM / (2 * B0)))
    order = np.argsort(180 - theta3)
    ds = solve_rao(model, w, (180 - theta3)[order], [fn * math.sqrt(g * L)],
                   wave_amplitude=LAM / 100)                         # H/lambda0 = 1/50
    x = ds["rao"].values[0][np.argsort(order), np.arange(len(LAM))]  # heading i <-> lam i
    return {"sway": np.abs(x[:, 1]), "yaw": np.abs(x[:, 5]) / k0, "roll": np.abs(x[:, 3]) / k0,
            "heave": np.abs(x[:, 2])}


def test_three_node_wave_roll_resonance_grows_with_speed(models):
    peaks, where = [], []
    for fn in FN:
        r = _three_node(models["osm"], fn)
        j = int(np.argmax(r["roll"]))
        peaks.append(r["roll"][j])
        where.append(LAM[j] / L)
    # paper, section 5.2 (2): the resonant roll grows with ship speed
    assert np.all(np.diff(peaks) > 0)
    # the peaks lie on the paper's Fig. 10 scale (0-6) ...
    assert 2.0 < peaks[0] and peaks[-1] < 6.0
    # ... where w_e = w0: lambda0/L = 1.13, 1.20, 1.26, 1.33 (notes, derived), shifted by the
    # sway-yaw coupling; grid step 0.025 plus a coupling shift of about one step
    np.testing.assert_allclose(where, [1.13, 1.20, 1.26, 1.33], atol=0.04)


def test_osm_and_nsm_differ_little_and_only_in_yaw(models):
    for fn in (0.10, 0.20):
        o, n = _three_node(models["osm"], fn), _three_node(models["nsm"], fn)
        droll = np.max(np.abs(o["roll"] - n["roll"])) / np.max(o["roll"])
        dsway = np.max(np.abs(o["sway"] - n["sway"])) / np.max(o["sway"])
        dyaw = np.max(np.abs(o["yaw"] - n["yaw"])) / np.max(o["yaw"])
        # paper, section 5.2 (3): nearly identical sway and roll, a small difference in yaw
        assert droll < 0.01 and dsway < 0.01
        assert dyaw > 2 * max(droll, dsway)
        assert dyaw < 0.15


def test_sway_hollow_at_roll_resonance(models):
    r = _three_node(models["osm"], 0.16)
    j = int(np.argmax(r["roll"]))
    # paper, section 5.2 (1): a hollow in sway near the roll resonance (roll coupling)
    lo = max(j - 4, 0)
    window = r["sway"][lo:j + 5]
    k = lo + int(np.argmin(window))
    assert 0 < k < len(LAM) - 1 and r["sway"][k] < r["sway"][k - 1] and \
        r["sway"][k] < r["sway"][k + 1]
