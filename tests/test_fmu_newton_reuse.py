"""The integrator reuses its Newton matrix across steps (fmu_src/sk_integrator.h): with a
nonlinear model (quadratic roll damping: the Jacobian changes every step) the results must
stay exact under state save/restore and independent of what other instances do."""

from __future__ import annotations

import numpy as np
from test_fmu_api import Fmu2, built  # noqa: F401  (the module-scoped FMU fixture)

BEAM = {"wave__amplitude": 1.0, "wave__omega": 0.65, "wave__heading": 90.0,
        "model__roll_damping__quadratic": 5.0e8}   # N m s^2/rad^2: Newton really iterates


def test_state_round_trip_exact_with_a_changing_jacobian(built):  # noqa: F811
    """Saving a state makes both the continuing run and a run restored from it refresh the
    Newton matrix at the next step, so the two take identical steps bit for bit although the
    matrix the continuing run had (from an earlier step) is not part of the state."""
    f = Fmu2(built).init(**BEAM)
    f.steps(0.0, 137, 0.05)                      # a reused matrix from some earlier step
    state = f.fmu.getFMUState()
    first = f.steps(137 * 0.05, 200, 0.05)
    f.fmu.setFMUState(state)
    again = f.steps(137 * 0.05, 200, 0.05)
    assert np.ptp(first[:, 1]) > 0.01            # rolling (rad), not a trivial run
    assert np.array_equal(first, again)


def test_tunable_parameter_change_is_deterministic_and_acts(built):  # noqa: F811
    """A tunable parameter changed during the run (the reused matrix is dropped) gives the
    same steps, bit for bit, when replayed from a state saved just before the change, and
    the new damping reduces the roll."""
    a = Fmu2(built, "a").init(**{**BEAM, "model__roll_damping__quadratic": 0.0})
    a.steps(0.0, 100, 0.05)
    state = a.fmu.getFMUState()
    a.set(model__roll_damping__quadratic=5.0e8)
    changed = a.steps(5.0, 200, 0.05)
    a.fmu.setFMUState(state)
    a.set(model__roll_damping__quadratic=5.0e8)
    again = a.steps(5.0, 200, 0.05)
    assert np.array_equal(changed, again)
    undamped = Fmu2(built, "b").init(**{**BEAM, "model__roll_damping__quadratic": 0.0})
    free = undamped.steps(0.0, 300, 0.05)[100:]
    assert np.ptp(changed[:, 1]) < np.ptp(free[:, 1])   # the new damping acts
