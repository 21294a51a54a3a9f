"""Cheap 1-D piecewise-polynomial table lookups for CasADi SX models (exact, cheap Jacobians).

A CasADi "bspline" interpolant evaluates a de Boor recursion per call and its derivatives are
further interpolant calls (~30k instructions per call and output block in the nonlinear
model). Here a table is a piecewise polynomial (a C2 cubic spline: the same not-a-knot
interpolating spline as casadi's "bspline" and scipy's CubicSpline) split in two parts:

* the cell index k = floor(u(x)) of the clamped argument x, u the fractional grid index
  (arithmetic on a uniform grid, a piecewise-linear "linear" interpolant otherwise), and the
  row of per-cell polynomial coefficients looked up AT THE INTEGER k in one vector-valued
  "linear" interpolant over the grid 0, 1, ... (a call node in SX: casadi_interpn, one
  direct index computation and a multiply-add per output; at an integer query it returns
  the row exactly);
* the polynomial in the local coordinate t = u - k (uniform) or (x - x_k) / (x_{k+1} - x_k),
  an ordinary SX expression, so CasADi differentiates it exactly and cheaply.

floor has zero derivative, so the coefficients are constants for differentiation. To keep
CasADi from emitting derivative calls of the interpolant (which it does for any call node,
even with a zero seed), the coefficient interpolant is declared non-differentiable
(is_diff_in False, CasADi then gives NaN derivatives) and each coefficient is passed through
floor once more: floor(m) * 2^e, with the coefficient stored as the integer m = c / 2^e
(exact: 2^e is a fixed power of two per output column so that |m| < 2^52; the stored value
is c rounded to 2^-52 of the column's largest magnitude). floor's derivative is the constant
0, which CasADi's SX simplification multiplies into the NaN to give a structural zero: no
derivative call is generated at all, and floor(m) = m exactly.

Cost in the generated C (-O2, callgrind): ~1 250 instructions for a 56-coefficient row (a
section's Q and 13 moments), nearly all in casadi_interpn's generic per-output loop (~20 per
output) and the 56 floor calls; the polynomial itself is ~6 flops per output. The nonlinear
wigley ODE (21 stations, 69 lookups) went from ~613k to ~138k instructions per evaluation.

The argument is clamped to the grid: beyond it the outputs are held at the end values (zero
derivative), which callers extend (e.g. the linear continuation of the volume function).

station_cubic_splines puts the tables of all stations in one table with the station index as
an input, for a per-station model function written once and called for every station: the
generated straight-line code is then one station long instead of S (the unrolled model's
ODE code, ~0.5 MB of machine code for 21 stations, does not fit the instruction cache: 4.8 %
I1 misses against 0.8 % before, so it runs at ~1 instruction per cycle).
Values at the knots and the polynomial's continuity across them are exact to round-off
(adjacent cells agree at the shared knot to a few ulp of the column's magnitude).
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import scipy.interpolate

from seakeep_model.errors import SeakeepError

_UNIFORM_RTOL = 1e-9      # grid spacings equal to this (relative) count as a uniform grid
_INT_BITS = 52            # stored integers |m| < 2^52: exact in a double, and so is floor(m)


def _encode(columns: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(integers m, scales 2^e) with columns ~= m * scale per column (exact power of two)."""
    peak = np.max(np.abs(columns), axis=0)
    exps = np.array([math.frexp(float(p))[1] - _INT_BITS if p > 0 else 0 for p in peak])
    scale = np.ldexp(1.0, exps)
    return np.rint(columns / scale), scale


def _grid(grid, name: str) -> np.ndarray:
    g = np.asarray(grid, dtype=float).ravel()
    if g.size < 2 or not np.all(np.isfinite(g)) or np.any(np.diff(g) <= 0):
        raise SeakeepError(f"lookup '{name}': the grid needs >= 2 finite, strictly increasing "
                           "values")
    return g


def is_uniform(grid: np.ndarray) -> bool:
    """True when the spacings of `grid` are equal to _UNIFORM_RTOL."""
    d = np.diff(np.asarray(grid, dtype=float))
    return bool(np.all(np.abs(d - d[0]) <= _UNIFORM_RTOL * abs(d[0])))


def piecewise_polynomial(name: str, grid, coefficients) -> ca.Function:
    """SX Function x -> (n_out,) of the piecewise polynomial on `grid` (G,).

    coefficients: (deg+1, G-1, n_out) in scipy.interpolate.PPoly order (highest power first,
    in the physical offset x - grid[k]). x is clamped to [grid[0], grid[-1]].
    """
    c = np.asarray(coefficients, dtype=float)
    return _lookup(name, _grid(grid, name), (c[:, :, None] if c.ndim == 2 else c)[None],
                   station_input=False)


def _lookup(name: str, g: np.ndarray, c: np.ndarray, station_input: bool) -> ca.Function:
    """The lookup of stacked coefficients c (S, deg+1, G-1, n_out); with station_input the
    Function is (i, x) -> y with the integer station index i (floored, clamped to 0..S-1)."""
    n_cells = g.size - 1
    if c.ndim != 4 or c.shape[2] != n_cells or not np.all(np.isfinite(c)):
        raise SeakeepError(f"lookup '{name}': coefficients must be finite, (deg+1, "
                           f"{n_cells}, n_out); got {c.shape[1:]}")
    n_st, deg, n_out = c.shape[0], c.shape[1] - 1, c.shape[3]
    width = np.diff(g)
    uniform = is_uniform(g)
    # coefficients of the local coordinate t in [0, 1]: a_j = c_j width^j; rows (S*C, n_cols)
    cols = [c[:, deg - j] * width[None, :, None] ** j for j in range(deg + 1)]  # (S, C, n)
    if not uniform:
        cols += [np.broadcast_to(g[None, :-1, None], (n_st, n_cells, 1)),
                 np.broadcast_to((1.0 / width)[None, :, None], (n_st, n_cells, 1))]
    rows = np.concatenate(cols, axis=2).reshape(n_st * n_cells, -1)
    ints, scale = _encode(rows)
    cell_grid = np.arange(rows.shape[0], dtype=float)
    if rows.shape[0] == 1:                                    # interpolant needs 2 points
        cell_grid, ints = np.array([0.0, 1.0]), np.vstack([ints, ints])
    table = ca.interpolant(f"{name}_cells", "linear", [cell_grid], ints.ravel().tolist(),
                           {"lookup_mode": ["exact"], "is_diff_in": [False]})
    x = ca.SX.sym("x")
    xc = ca.fmin(ca.fmax(x, float(g[0])), float(g[-1]))
    if uniform:
        u = (xc - float(g[0])) * (n_cells / float(g[-1] - g[0]))
    else:
        index = ca.interpolant(f"{name}_index", "linear", [g], np.arange(g.size, dtype=float),
                               {"lookup_mode": ["binary"], "is_diff_in": [False]})
        u = index(xc)
    k = ca.fmin(ca.fmax(ca.floor(u), 0.0), float(n_cells - 1))
    station = ca.SX.sym("i")
    if station_input:
        row = table(ca.fmin(ca.fmax(ca.floor(station), 0.0), float(n_st - 1)) * n_cells + k)
    else:
        row = table(k)
    coef = [ca.floor(row[i]) * float(scale[i]) for i in range(rows.shape[1])]
    if uniform:
        t = u - k
    else:
        t = (xc - coef[-2]) * coef[-1]
    out = []
    for m in range(n_out):
        val = coef[deg * n_out + m]
        for j in range(deg - 1, -1, -1):
            val = coef[j * n_out + m] + t * val
        out.append(val)
    if station_input:
        return ca.Function(name, [station, x], [ca.vertcat(*out)], ["i", "x"], ["y"])
    return ca.Function(name, [x], [ca.vertcat(*out)], ["x"], ["y"])


def _not_a_knot(name: str, g: np.ndarray, values: np.ndarray) -> np.ndarray:
    """PPoly coefficients (4, G-1, ...) of the not-a-knot cubic splines of values (..., G)."""
    if not np.all(np.isfinite(values)):
        raise SeakeepError(f"lookup '{name}': the values must be finite")
    if g.size < 4:
        raise SeakeepError(f"lookup '{name}': a not-a-knot cubic needs >= 4 grid points")
    return scipy.interpolate.CubicSpline(g, values, axis=-1, bc_type="not-a-knot").c


def station_cubic_splines(name: str, grid, values) -> ca.Function:
    """SX Function (i, x) -> (n_out,): station i's not-a-knot cubic splines of values
    (S, n_out, G) on the common grid (G,), all stations in one table (row i*(G-1) + cell).

    For a per-station model function written once and called for every station (one copy of
    its code: the station index is an input, integer-valued, floored and clamped to 0..S-1,
    zero derivative). Coefficients are stored to 2^-52 of each column's largest magnitude
    over all stations."""
    g = _grid(grid, name)
    v = np.asarray(values, dtype=float)
    if v.ndim == 2:
        v = v[:, None, :]
    if v.ndim != 3 or v.shape[2] != g.size:
        raise SeakeepError(f"lookup '{name}': values must be (stations, n_out, {g.size}); "
                           f"got {v.shape}")
    c = _not_a_knot(name, g, v)                               # (4, G-1, S, n_out)
    return _lookup(name, g, np.moveaxis(c, 2, 0), station_input=True)


def cubic_spline(name: str, grid, values) -> ca.Function:
    """SX Function x -> (n_out,) of the not-a-knot cubic interpolating splines of `values`
    (n_out, G) (or (G,)) on `grid` (G,): the spline casadi's "bspline" interpolant builds,
    C2, exact at the knots; x clamped to the grid."""
    g = _grid(grid, name)
    v = np.asarray(values, dtype=float).reshape(-1, g.size)
    return piecewise_polynomial(name, g, _not_a_knot(name, g, v))
