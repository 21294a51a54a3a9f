"""The piecewise-polynomial lookups of the nonlinear model (seakeep_model.motion.nonlinear.lookup)
against the CasADi cubic B-spline interpolants they replace.

Tables of the shape the model uses: a section's volume function Q(h) with a flat-keel corner
(b = Q'' jumps there, Q' is continuous) and a smooth multi-output block; a uniform grid
(immersion h) and a geometric one (frequency omega).
"""

from __future__ import annotations

import re

import casadi as ca
import numpy as np
import pytest
import scipy.interpolate

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.nonlinear.lookup import (
    cubic_spline,
    piecewise_polynomial,
    station_cubic_splines,
)


def _table(grid: np.ndarray) -> np.ndarray:
    """(3, G): Q(h) of a box-bottomed section of beam 10 m, draft 6 m with a V-shaped bilge
    (area grows like h^2 from the keel, then linearly), a smooth moment-like curve, and a
    large-magnitude column (added mass, kg/m)."""
    d = grid + 6.0
    area = np.where(d < 0, 0.0, np.where(d < 2, 2.5 * d**2, 10 + 10 * (d - 2)))
    q = np.cumsum(np.r_[0.0, 0.5 * (area[1:] + area[:-1]) * np.diff(grid)])
    return np.vstack([q, np.exp(-0.2 * grid) * np.cos(grid), 4e5 * (1 + np.tanh(grid))])


def _grids():
    return {"uniform": np.linspace(-8.0, 6.0, 57), "geometric": np.geomspace(0.2, 5.0, 40)}


def _bspline(grid, values):
    return ca.interpolant("bs", "bspline", [grid], values.T.ravel().tolist())


def _points(grid, rng):
    """Random points inside, the knots themselves, and points beyond both ends."""
    span = grid[-1] - grid[0]
    return np.concatenate([rng.uniform(grid[0], grid[-1], 300), grid,
                           grid[0] - span * rng.uniform(0, 0.3, 10),
                           grid[-1] + span * rng.uniform(0, 0.3, 10)])


@pytest.mark.parametrize("kind", ["uniform", "geometric"])
def test_values_and_derivative_equal_the_bspline(kind):
    """Values = casadi's cubic B-spline (clamped to the grid beyond it) and the derivative =
    the spline's derivative, to round-off: 1e-13 of each column's largest value (the stored
    coefficients are exact to 2^-52 of the column's largest; the evaluation adds a few ulp)."""
    grid = _grids()[kind]
    vals = _table(grid) if kind == "uniform" else _table(np.log(grid) * 3)
    f = cubic_spline("t", grid, vals)
    bs = _bspline(grid, vals)
    x = _points(grid, np.random.default_rng(3))
    xc = np.clip(x, grid[0], grid[-1])
    ours = np.array(f.map(x.size)(x))
    ref = np.array(bs.map(x.size)(xc))
    col_scale = np.max(np.abs(vals), axis=1, keepdims=True)
    assert np.max(np.abs(ours - ref) / col_scale) < 1e-13
    # derivative: exact polynomial derivative vs the spline's; zero beyond the grid (held)
    h = ca.SX.sym("h")
    jac = ca.Function("j", [h], [ca.jacobian(f(h), h)])
    spline = scipy.interpolate.CubicSpline(grid, vals, axis=1)
    inside = (x > grid[0]) & (x < grid[-1])
    ends = (x == grid[0]) | (x == grid[-1])      # the clamp's tie: fmin/fmax give half slope
    d_ours = np.array(jac.map(x.size)(x))[:, ~ends]
    d_ref = (spline(xc, 1) * inside)[:, ~ends]
    hb = ca.MX.sym("h")
    d_bs = ca.Function("jb", [hb], [ca.jacobian(bs(hb), hb)])
    slope_scale = col_scale / (grid[-1] - grid[0])
    for xi in xc[inside][:20]:                   # the casadi spline's own derivative agrees
        err = np.abs(np.array(d_bs(xi)).ravel() - spline(xi, 1)) / slope_scale.ravel()
        assert np.max(err) < 1e-10               # (its de Boor derivative: a few 1e-12)
    assert np.max(np.abs(d_ours - d_ref) / slope_scale) < 1e-11


@pytest.mark.parametrize("kind", ["uniform", "geometric"])
def test_continuous_at_the_knots(kind):
    """Value, first and second derivative (C2 cubic) agree on both sides of every interior
    knot to round-off (1e-12 of the column scale; one ulp of h moves the value by slope*ulp)."""
    grid = _grids()[kind]
    vals = _table(grid)
    f = cubic_spline("t", grid, vals)
    h = ca.SX.sym("h")
    y = f(h)
    d1 = ca.jacobian(y, h)
    fn = ca.Function("f", [h], [y, d1, ca.jacobian(d1, h)])
    knots = grid[1:-1]
    below = np.nextafter(knots, -np.inf)
    above = np.nextafter(knots, np.inf)
    scale = np.max(np.abs(vals), axis=1, keepdims=True)
    span = grid[-1] - grid[0]
    for order, (lo, hi) in enumerate(zip(fn.map(knots.size)(below), fn.map(knots.size)(above),
                                         strict=True)):
        jump = np.abs(np.array(lo) - np.array(hi)) / (scale / span**order)
        assert np.max(jump) < 1e-10 if order == 2 else np.max(jump) < 1e-12


def test_jacobian_exact_and_free_of_interpolant_derivatives():
    """The SX Jacobian of a model-like expression using the lookup equals central differences
    (relative 1e-7: step 1e-5 in h, O(h^2) truncation ~1e-10, round-off ~1e-11/1e-5), and the
    generated C of the Jacobian and of the second derivative contains no derivative call of
    the coefficient fetch (the table is a constant for differentiation: no jac_/fwd/adj
    function)."""
    grid = _grids()["uniform"]
    f = cubic_spline("t", grid, _table(grid))
    x = ca.SX.sym("x", 2)
    out = f(x[0] + 0.5 * ca.sin(x[1]))
    expr = ca.vertcat(out[0] * x[1], out[1] + out[2] * 1e-5 * x[0] ** 2)
    jac = ca.Function("jx", [x], [ca.jacobian(expr, x)])
    hess = ca.Function("hx", [x], [ca.hessian(ca.sum1(expr), x)[0]])
    fn = ca.Function("fn", [x], [expr])
    rng = np.random.default_rng(5)
    for _ in range(20):
        x0 = np.array([rng.uniform(-7.5, 5.5), rng.uniform(-1, 1)])
        j = np.array(jac(x0))
        fd = np.zeros_like(j)
        for k in range(2):
            dx = np.zeros(2)
            dx[k] = 1e-5
            fd[:, k] = (np.array(fn(x0 + dx)) - np.array(fn(x0 - dx))).ravel() / 2e-5
        scale = np.maximum(np.max(np.abs(fd), axis=1, keepdims=True), 1e-12)
        assert np.max(np.abs(j - fd) / scale) < 1e-7
    gen = ca.CodeGenerator("lookupcheck.c")
    gen.add(jac)
    gen.add(hess)
    code = gen.dump()
    assert "t_cells" in code                             # the coefficient fetch is there
    assert not re.search(r"jac_|fwd\d|adj\d|interpn_grad", code)
    assert not np.any(np.isnan(np.array(hess(np.array([0.3, 0.2])))))


def test_piecewise_polynomial_reproduces_given_coefficients():
    """A piecewise-linear PPoly (hat function) comes back exactly: the lookup is not tied to
    splines (1e-15: exact knots, one multiply-add)."""
    grid = np.array([0.0, 1.0, 3.0, 4.0])
    ys = np.array([0.0, 2.0, 2.0, 0.0])
    coef = np.vstack([np.diff(ys) / np.diff(grid), ys[:-1]])    # PPoly order: slope, value
    f = piecewise_polynomial("hat", grid, coef)
    x = np.linspace(-1, 5, 61)
    assert np.allclose(np.array(f.map(x.size)(x)).ravel(), np.interp(x, grid, ys),
                       rtol=0, atol=1e-15)


def test_bad_tables_are_refused():
    with pytest.raises(SeakeepError, match="strictly increasing"):
        cubic_spline("t", [0.0, 1.0, 1.0, 2.0], [0.0, 1.0, 2.0, 3.0])
    with pytest.raises(SeakeepError, match="finite"):
        cubic_spline("t", [0.0, 1.0, 2.0, 3.0], [0.0, np.nan, 2.0, 3.0])
    with pytest.raises(SeakeepError, match=">= 4 grid points"):
        cubic_spline("t", [0.0, 1.0, 2.0], [0.0, 1.0, 2.0])


def test_station_table_equals_the_single_station_splines():
    """One table for all stations, (i, x) -> station i's splines: equal to each station's own
    lookup to 1e-13 of the largest value over the stations (the coefficients share one
    integer scale per column over all stations), the station index out of range clamped, and
    the Jacobian w.r.t. x free of interpolant derivative calls."""
    grid = _grids()["uniform"]
    base = _table(grid)
    stations = np.stack([base * (0.2 + 0.4 * s) + s for s in range(5)])   # (5, 3, G)
    f_all = station_cubic_splines("st", grid, stations)
    x = _points(grid, np.random.default_rng(11))
    scale = np.max(np.abs(stations), axis=(0, 2))[:, None]
    for i in range(5):
        own = np.array(cubic_spline("own", grid, stations[i]).map(x.size)(x))
        shared = np.array(f_all.map(x.size)(np.full(x.size, float(i)), x))
        assert np.max(np.abs(shared - own) / scale) < 1e-13
    edge = np.array(f_all.map(2)(np.array([-3.0, 9.0]), np.zeros(2)))
    inner = np.array(f_all.map(2)(np.array([0.0, 4.0]), np.zeros(2)))
    assert np.array_equal(edge, inner)
    i, h = ca.SX.sym("i"), ca.SX.sym("h")
    jac = ca.Function("jst", [i, h], [ca.jacobian(f_all(i, h), h)])
    gen = ca.CodeGenerator("lookupcheck.c")
    gen.add(jac)
    assert not re.search(r"jac_|fwd\d|adj\d|interpn_grad", gen.dump())
