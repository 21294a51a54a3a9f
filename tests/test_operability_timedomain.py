"""Time-domain check of operability: the estimators on signals with known statistics, and the
FMU of the Wigley hull against the frequency domain at the limiting Hs.

The FMU test builds one FMU (about 15-25 s on this machine) and simulates 3 sea states of
30 min each; it is the only end-to-end comparison of the linear frequency-domain criteria
with the time-domain model.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from seakeep_model.operability import load_criteria, load_scatter, motion_sickness_incidence
from seakeep_model.operability.criteria import ResolvedCriterion
from seakeep_model.operability.timedomain import fmu_points, measure, point_key, up_crossings


def _rc(**kw) -> ResolvedCriterion:
    base = {"name": "c", "quantity": "roll", "statistic": "rms", "limit": 1.0, "unit": "rad",
            "unit_factor": 1.0}
    return ResolvedCriterion(**{**base, **kw})


def test_amplitude_statistics_of_a_sinusoid():
    """std of A cos(w t) over whole periods is A/sqrt(2): rms, significant (x2), double (x4);
    lateral specific force a_y + x a_yaw - z a_roll - g roll, exactly as composed."""
    dt = 0.05
    t = np.arange(0, 200.0 + dt / 2, dt)[:-1]      # 20 whole periods of 10 s
    x = 0.1 * np.cos(2 * math.pi * t / 10.0)
    for stat, c in (("rms", 1), ("significant_amplitude", 2),
                    ("significant_double_amplitude", 4)):
        got = measure(_rc(statistic=stat), {"motion.roll": x}, dt)
        assert got == pytest.approx(c * 0.1 / math.sqrt(2), rel=1e-12)
    rc = _rc(quantity="lateral_acceleration", point=(10.0, 0.0, -5.0), g=9.81)
    series = {"acceleration.sway": x, "acceleration.yaw": 0.5 * x, "acceleration.roll": -x,
              "motion.roll": 0.01 * x}
    expect = np.std(x + 10 * 0.5 * x + 5.0 * (-x) - 9.81 * 0.01 * x)
    assert measure(rc, series, dt) == pytest.approx(expect, rel=1e-12)


def test_exceedance_counting_follows_rice():
    """For any Gaussian process the rate of up-crossings of a level a is exp(-a^2 / 2 m0)
    times the zero up-crossing rate (Rice), the deck-wetness probability of the frequency
    domain. A 3 h JONSWAP record (Hs 4 m, Tp 10 s: ~1300 cycles) at a = 1.55 sqrt(m0)
    (P = 0.30): the count's standard error is ~0.013, so 0.05 is ~4 sigma."""
    from seakeep_model.waves import elevation, synthesize_components

    comps = synthesize_components("jonswap", hs=4.0, tp=10.0, n=400, seed=7)
    dt = 0.2
    t = np.arange(0.0, 10800.0, dt)
    r = elevation(comps, t)
    m0 = 1.0
    level = 1.55 * math.sqrt(m0)
    rc = _rc(quantity="deck_wetness", statistic="probability", point=(0.0, 0.0, 0.0),
             freeboard=level, unit="1")
    p = measure(rc, {f"point.{point_key((0.0, 0.0, 0.0))}.relative_motion": r}, dt)
    assert p == pytest.approx(math.exp(-level**2 / (2 * m0)), abs=0.05)
    per_hour = measure(dataclasses.replace(rc, statistic="per_hour"),
                       {f"point.{point_key((0.0, 0.0, 0.0))}.relative_motion": r}, dt)
    cycles = len(up_crossings(r - r.mean(), 0.0))
    hours = (len(r) - 1) * dt / 3600.0
    assert per_hour == pytest.approx(p * cycles / hours, rel=1e-12)   # same counts, per hour


def test_msi_estimator_on_a_sinusoid():
    """Vertical motion Z cos(w t) (Z = 0.8 m): mean |a| = (2/pi) Z w^2 and sqrt(var a / var v) = w,
    the inputs of the O'Hanlon & McCauley formula."""
    dt = 0.01
    w = 1.2
    t = np.arange(0, 100 * 2 * math.pi / w, dt)
    v = -0.8 * w * np.sin(w * t)
    a = -0.8 * w**2 * np.cos(w * t)
    key = point_key((1.0, 0.0, 0.0))
    rc = _rc(quantity="msi", statistic="percent", unit="%", point=(1.0, 0.0, 0.0))
    got = measure(rc, {f"point.{key}.acceleration": a, f"point.{key}.velocity": v}, dt)
    expect = float(motion_sickness_incidence(2 / math.pi * 0.8 * w**2, w))
    assert got == pytest.approx(expect, abs=0.05)     # sampling of |a| and the variances


@pytest.fixture(scope="module")
def fd_and_fmu(tmp_path_factory):
    from build_fmu.hull import build_from_hull
    from seakeep_model.hull import load_hull
    from seakeep_model.operability import run_operability

    hull = load_hull("wigley")
    crit = load_criteria("nordforsk_1987_merchant")
    res = run_operability(hull, load_scatter("north_atlantic_illustrative"), crit,
                          speeds=[0.0], headings_deg=[90.0, 135.0, 180.0])
    hull = dataclasses.replace(hull, points={**hull.points, **fmu_points(res.resolved)})
    path = build_from_hull(hull, tmp_path_factory.mktemp("fmu") / "wigley_check.fmu")
    return res, str(path)


def test_fmu_matches_frequency_domain_at_the_limiting_hs(fd_and_fmu):
    """Zero speed, Tp 9 s, Hs = the FD limiting Hs (beam, bow-quartering, head seas).
    Vertical accelerations at the FP and the bridge: broad-band responses, ~200 cycles in
    30 min, sampling error of an rms ~ 1/sqrt(2 N) ~ 5 %, plus the 200-component sea: within
    5 % (seen: 0.7-1.8 %). Roll and the lateral acceleration at the bridge: the undamped
    Wigley's roll is a narrow resonance (damping ~ 2-4 % of critical), N_eff ~ T dw / pi
    ~ 20 independent cycles in 30 min, 1 sigma ~ 15 %: within 25 % (seen: 6-15 % HIGH in
    the time domain, the same sign at both headings; see the operability report)."""
    from seakeep_model.operability.timedomain import time_domain_check

    res, path = fd_and_fmu
    chk = time_domain_check(res, path, duration=1800.0)
    assert chk["errors"] == {}
    names = res.criterion_names
    r = chk["ratio"][0]                                         # (heading, criterion)
    for name, tol, rows in (("vertical acceleration FP", 0.05, [0, 1, 2]),
                            ("vertical acceleration bridge", 0.05, [0, 1, 2]),
                            ("roll", 0.25, [0, 1]), ("lateral acceleration bridge", 0.25, [0, 1])):
        k = names.index(name)
        np.testing.assert_allclose(r[rows, k], 1.0, atol=tol, err_msg=name)
    # head seas: no roll, no lateral acceleration in either domain (no ratio is formed)
    assert np.isnan(r[2, names.index("roll")])
    assert abs(chk["td"][0, 2, names.index("roll")]) < 1e-6
