"""The worked roll-fin design of examples/roll_fin_stabiliser.py, shortened: designed on the
linear model (python-control), verified in closed loop with the FMU in 5 minutes of an
irregular short-crested beam sea at 6 m/s (FMPy, FMI 2 Co-Simulation).

To stay fast the strip model is taken on reduced grids (speeds 0 and 6 m/s, headings 45, 90,
135 deg, 27 wave frequencies 0.3-1.6 rad/s, which hold the sea's energy: Tp 8.5 s) instead of
the example's default ones; the design method and the sea are the example's.
"""

from __future__ import annotations

import importlib.util
import math
import sys
import tempfile
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "roll_fin_stabiliser.py"


def _example():
    spec = importlib.util.spec_from_file_location("roll_fin_stabiliser", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod     # dataclasses look their module up there
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def setup():
    from seakeep_model.analysis import hull_model

    ex = _example()
    hm = hull_model(ex.HULL, speed=[0.0, ex.SPEED], heading_deg=[45.0, 90.0, 135.0],
                    omega=np.linspace(0.3, 1.6, 27))
    lin = ex.linear_model(hm)
    design = ex.design(lin)
    with tempfile.TemporaryDirectory() as tmp:
        fmu = ex.build(hm, Path(tmp))
        runs = {"free": ex.simulate_fmpy(fmu, None, 300.0),
                "fins": ex.simulate_fmpy(fmu, design, 300.0)}
        # the FMU lives until the module's tests are done
        yield SimpleNamespace(ex=ex, d=design, runs=runs, fmu=fmu, lin=lin)


def test_design_on_the_linear_model(setup):
    ex, d = setup.ex, setup.d
    assert hm_nominal_fins_used(d)
    # the lightly damped roll mode (potential damping only: a few per cent of critical)
    assert d.open_loop_zeta < 0.1
    # the root-locus gain reaches the target; the small roll-angle term changes the damping
    # by a few per cent of itself (it stiffens roll by K_phi K_fin / C44 ~ 5 %)
    assert d.closed_loop_zeta == pytest.approx(ex.ZETA_TARGET, rel=0.1)
    # rate feedback through a minimum-phase roll response: ample margins, even after the
    # zero-order hold's half-step delay
    assert d.phase_margin_deg - d.hold_phase_loss_deg > 45.0
    assert d.gain_margin > 2.0


def hm_nominal_fins_used(d) -> bool:
    """The nominal fins' 25 deg limit (the Wigley hull file has no [fins])."""
    return d.max_angle == pytest.approx(math.radians(25.0))


def test_fins_at_least_halve_the_significant_roll(setup):
    ex, d, runs = setup.ex, setup.d, setup.runs
    free, fins = (ex.statistics(runs[k], d) for k in ("free", "fins"))
    # the sea excites roll near resonance: several degrees without fins
    assert free["roll_significant_deg"] > 3.0
    assert fins["roll_significant_deg"] <= 0.5 * free["roll_significant_deg"]


def test_fin_angle_within_its_limits(setup):
    d, runs = setup.d, setup.runs
    fin = runs["fins"].fin
    assert np.max(np.abs(fin)) <= d.max_angle
    # the fins work: not idle, not saturated most of the time
    assert 0.2 * d.max_angle < np.sqrt(np.mean(fin**2)) < d.max_angle


def test_open_simulation_platform_runs_the_same_loop(setup):
    """The same controller stepping a libcosim execution (observer + override manipulator)
    gives the FMPy loop's trajectory: the first OSP step runs with the fins at 0, which is
    what the FMPy loop commands from the calm start (roll 0), then both set fin.angle from the
    outputs at each communication point before the next step."""
    pytest.importorskip("libcosimpy")
    ex, d, runs, fmu = setup.ex, setup.d, setup.runs, setup.fmu
    osp = ex.simulate_osp(fmu, d, 60.0)
    n = len(osp.t)
    fmpy_roll = runs["fins"].roll[1:n + 1]     # the FMPy run at t = 0.1, 0.2, ... s
    # same binary, same inputs: equal to round-off
    np.testing.assert_allclose(osp.roll, fmpy_roll, rtol=0, atol=1e-12)


def test_simulated_roll_reduction_agrees_with_the_linear_prediction(setup):
    """The same wave components through the linear model (no saturation) predict the roll
    reduction; the simulated one is a little smaller (the fins saturate part of the time).
    (The absolute roll of a 4-minute record of this narrow-band, lightly damped roll is only
    known to +-30 %, ~10 envelope correlation times of 1/(zeta w_n) = 25 s; the ratio of two
    records of the same sea is much better determined.)"""
    ex, d, runs, lin = setup.ex, setup.d, setup.runs, setup.lin
    free, fins = (ex.statistics(runs[k], d) for k in ("free", "fins"))
    ratio_lin = (ex.predicted_roll_sigma(ex.closed_loop(lin, d.k_p, d.k_phi))
                 / ex.predicted_roll_sigma(lin))
    ratio_sim = fins["roll_significant_deg"] / free["roll_significant_deg"]
    assert ratio_lin < ratio_sim < ratio_lin + 0.1
