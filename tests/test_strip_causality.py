"""Strip-theory added mass and damping are a causal (Kramers-Kronig) pair, per 2-D section
and summed over the hull: the time-domain radiation fit may rely on it.

    A(w) - A_inf = (2/pi) PV int_0^inf B(x) / (x^2 - w^2) dx

evaluated exactly for B piecewise linear on a wide geometric grid (B = 0 at x = 0). The grid
must reach far above the frequencies of interest: wall-sided sections (Wigley) still radiate
in sway at 3 rad/s (B22 ~ w^-3), and a check on the database's 0.03-3.13 rad/s alone is off
by ~5 % in sway and yaw and ~1 % in roll, an artefact of the missing tail, not of the data.
"""

import numpy as np
import pytest

from seakeep_model.hull import load_hull
from seakeep_model.sections import compute_sections
from seakeep_model.strip import strip_model_for

W_GRID = np.geomspace(0.01, 10.0, 500)          # rad/s; B at 10 rad/s < 0.5 % of its peak
W_CHECK = np.array([0.2, 0.4, 0.6, 0.8, 1.0, 1.5, 2.0, 3.0])


def kk_added_mass(w: np.ndarray, b: np.ndarray, wq: np.ndarray) -> np.ndarray:
    """(2/pi) PV int B/(x^2 - W^2) dx for B piecewise linear through (0, 0) and (w, b)."""
    x = np.concatenate([[0.0], w])
    y = np.concatenate([[0.0], b])
    q = np.diff(y) / np.diff(x)                  # B = p + q x on each segment
    p = y[:-1] - q * x[:-1]
    wq = np.asarray(wq, dtype=float)[:, None]

    def antiderivative(xx):
        lm = np.log(np.abs(xx - wq))
        lp = np.log(xx + wq)
        return p / (2 * wq) * (lm - lp) + q / 2 * (lm + lp)

    return 2 / np.pi * np.sum(antiderivative(x[1:]) - antiderivative(x[:-1]), axis=1)


@pytest.fixture(scope="module")
def hull():
    return load_hull("wigley")


def test_sections_are_causal_and_their_limits_are_the_high_frequency_limits(hull):
    """Midship, quarter-length and near-end Wigley sections: sway, roll and sway-roll about
    O1, and heave. 0.2 % of max |A - A_inf|: ten times the measured 0.004-0.02 % (the
    piecewise-linear B on this grid and the truncation at 10 rad/s)."""
    secs = [hull.sections[i] for i in (10, 5, 2)]
    c = compute_sections(secs, W_GRID, rho=hull.rho, g=hull.g)
    for name in ("22", "44", "24", "33"):
        a, b = getattr(c, f"a{name}"), getattr(c, f"b{name}")
        a_inf = getattr(c, f"a{name}_inf")
        for s in range(len(secs)):
            lhs = np.interp(W_CHECK, W_GRID, a[s]) - a_inf[s]
            rhs = kk_added_mass(W_GRID, b[s], W_CHECK)
            scale = np.max(np.abs(lhs))
            assert np.max(np.abs(lhs - rhs)) < 2e-3 * scale, (name, s, lhs, rhs)


def test_hull_sums_are_causal_and_the_database_tail_matters(hull):
    """Zero-speed A0, B0 of the strip model (sway, roll, sway-roll, yaw, heave, pitch) obey KK
    with their infinite-frequency limits to 0.2 % (measured <= 0.02 %); cut at the database's
    3.13 rad/s, the same sway check is off by > 1 % (measured 2.2 % up to 2 rad/s, 5 % near
    3 rad/s): a KK test of a truncated table shows an inconsistency that is not in the data."""
    model = strip_model_for(hull, omega_range=(0.009, 10.5), n_sections_grid=300)
    rad = model.radiation(W_GRID)
    a0, b0 = rad.added_mass[0], rad.damping[0]
    a_inf = model.added_mass_inf()[0]
    for i, j in ((1, 1), (3, 3), (1, 3), (5, 5), (2, 2), (4, 4)):
        lhs = np.interp(W_CHECK, W_GRID, a0[:, i, j]) - a_inf[i, j]
        rhs = kk_added_mass(W_GRID, b0[:, i, j], W_CHECK)
        assert np.max(np.abs(lhs - rhs)) < 2e-3 * np.max(np.abs(lhs)), (i, j)
    cut = W_GRID <= 3.13
    lhs = np.interp(W_CHECK[:-1], W_GRID, a0[:, 1, 1]) - a_inf[1, 1]
    rhs = kk_added_mass(W_GRID[cut], b0[cut, 1, 1], W_CHECK[:-1])
    assert np.max(np.abs(lhs - rhs)) > 0.01 * np.max(np.abs(lhs))
