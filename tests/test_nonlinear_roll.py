"""Nonlinear roll of seakeep_model.motion.nonlinear: GZ restoring, decay-test damping, and
parametric roll from the GM variation in head seas."""

from __future__ import annotations

import math

import numpy as np
import pytest

from seakeep_model.hull import loads_hull
from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear
from seakeep_model.motion.nonlinear.analysis import equilibrium
from seakeep_model.motion.timedomain import simulate

G = 9.81


def flared_hull(extinction: tuple[float, float] | None = None):
    """A 100 m hull with flared chined sections (waterline half-breadth
    y = 6 (1 - 0.9 (2x/L)^2), half of it at the keel, 1.4 times it at the deck 4 m above
    the waterline, draft 5 m): its waterline beam changes with immersion, so GM varies as a
    wave passes (a wall-sided Wigley hull hardly shows it). G 1 m below the waterline: GM
    0.98 m."""
    length, draft, free = 100.0, 5.0, 4.0
    stations = []
    for x in np.linspace(-length / 2, length / 2, 21):
        y = 6.0 * (1 - 0.9 * (2 * x / length) ** 2)
        stations.append(f"[[geometry.stations]]\nx = {x}\npoints = [[{0.5 * y:.6f}, {draft}], "
                        f"[{y:.6f}, 0.0], [{1.4 * y:.6f}, {-free}]]")
    damping = "" if extinction is None else \
        f"[roll_damping]\nextinction_a = {extinction[0]}\nextinction_b = {extinction[1]}\n"
    return loads_hull('[ship]\nname = "flared"\n[geometry]\nkind = "offsets"\n'
                      + "\n".join(stations)
                      + "\n[mass]\ncog = [0.0, 0.0, 1.0]\ngyradius = [4.5, 25.0, 25.0]\n"
                      + damping)


@pytest.fixture(scope="module")
def flared():
    hull = flared_hull(extinction=(0.04, 0.2))
    return hull, build_nonlinear(hull, NonlinearOptions(sections_method="lewis", n_coarse=10))


def test_gz_restoring_is_the_hull_gz_curve(flared):
    """In calm water the model's righting lever is the hull's GZ curve (a cubic B-spline of
    its integral at 2 deg spacing: 2e-4 m) and its slope at 0 is GM (2e-3 relative, at
    0.5 deg: the flare term of GZ there is ~1e-4)."""
    hull, nl = flared
    m = nl.model
    u, p = m.defaults("inputs"), m.defaults("parameters")
    heel = np.array([0.5, 11.0, 25.0, 41.0])
    got = []
    for deg in heel:
        x = np.zeros(m.nx)
        x[m.index("states", "motion.roll")] = math.radians(deg)
        got.append(float(np.asarray(m.out(x, u, p)).ravel()[m.index("outputs", "roll.gz")]))
    assert np.max(np.abs(np.array(got) - hull.gz(heel))) < 2e-4
    assert got[0] / math.sin(math.radians(0.5)) == pytest.approx(hull.hydrostatics.gm_t,
                                                                 rel=2e-3)
    assert nl.info["gm0"] == pytest.approx(hull.hydrostatics.gm_t, rel=1e-9)
    # the GM(t) of the spline tables in calm water: within 0.5 % (b = Q'' is smoothed at
    # the chine-like knuckle of these sections at the waterline)
    assert nl.info["gm_reference"] == pytest.approx(hull.hydrostatics.gm_t, rel=5e-3)


def test_roll_decay_follows_the_extinction_curve(flared):
    """Free roll decay from 15 deg with the hull's extinction coefficients a = 0.04,
    b = 0.2 1/rad (B1 = (2/pi) I' a w0, Bq = (3/4) I' b): the measured decrement per swing
    between successive extremes matches a phi_m + b phi_m^2 at the swing's mean amplitude
    within 10 % (the equivalence holds for light damping; GZ is nonlinear at 15 deg).
    The GM-variation coupling is switched off: this hull's heave period is half its roll
    period, and the 2:1 heave-roll exchange (radiation-damped) would add to the decay."""
    hull, nl = flared
    m = nl.model
    w0 = nl.info["roll_natural_frequency"]
    x0 = equilibrium(m)
    x0[m.index("states", "motion.roll")] = math.radians(15.0)
    ds = simulate(m, 6 * 2 * math.pi / w0, 0.1, x0=x0, params={"model.roll.wave_gm": 0.0})
    r = ds["motion.roll"].values
    ext = [i for i in range(1, len(r) - 1) if abs(r[i]) >= abs(r[i - 1]) and
           abs(r[i]) >= abs(r[i + 1]) and abs(r[i]) > 1e-3]
    peaks = np.abs(r[ext])
    # one extreme per half period: keep the first sample of each cluster
    keep = [0] + [j for j in range(1, len(ext)) if ext[j] - ext[j - 1] > 5]
    peaks = peaks[keep]
    assert len(peaks) >= 6
    for p0, p1 in zip(peaks[:-1], peaks[1:], strict=True):
        phi_m = 0.5 * (p0 + p1)
        assert p0 - p1 == pytest.approx(0.04 * phi_m + 0.2 * phi_m**2, rel=0.10)


def test_parametric_roll_at_twice_the_natural_frequency(flared):
    """Head seas, lambda = L, a = 1.5 m, zero speed (w_e = w = 0.785 rad/s): GM varies by
    about +-25 % as crest and trough pass. With the roll natural frequency tuned to w_e / 2
    (roll inertia parameter) a 0.01 rad disturbance grows (Mathieu instability; > 3x in
    120 s, linear damping 1 % of critical); with w_e / w_phi = 2 / 1.4, outside the
    principal instability tongue, it dies out (< 1x)."""
    hull, nl = flared
    m = nl.model
    gm0 = nl.info["gm0"]
    k = 2 * math.pi / hull.length
    w = math.sqrt(G * k)
    x0 = equilibrium(m)
    x0[m.index("states", "motion.roll")] = 0.01
    growth = {}
    for ratio in (1.0, 1.4):
        w_phi = 0.5 * w * ratio
        inertia = hull.mass * G * gm0 / w_phi**2
        b1 = 2 * 0.01 * math.sqrt(hull.mass * G * gm0 * inertia)
        ds = simulate(m, 120.0, 0.25, x0=x0,
                      inputs={"wave.amplitude": 1.5, "wave.omega": w, "wave.heading": 180.0},
                      params={"model.roll.inertia": inertia, "model.roll_damping.linear": b1,
                              "model.roll_damping.quadratic": 0.0})
        t = ds["time"].values
        r = np.abs(ds["motion.roll"].values)
        growth[ratio] = r[t > 90].max() / 0.01
        gm = ds["roll.gm"].values[t > 20]
    assert (gm.max() - gm.min()) / (2 * gm0) > 0.2
    assert growth[1.0] > 3.0
    assert growth[1.4] < 1.0
