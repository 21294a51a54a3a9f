"""Cheap 1-D piecewise-polynomial table lookups for CasADi SX models (exact, cheap Jacobians).

A CasADi "bspline" interpolant evaluates a de Boor recursion per call and its derivatives are
further interpolant calls (~30k instructions per call and output block in the nonlinear
model). Here a table is a piecewise polynomial (a C2 cubic spline: the same not-a-knot
interpolating spline as casadi's "bspline" and scipy's CubicSpline) split in two parts:

* the cell index k = floor(u(x)) of the clamped argument x, u the fractional grid index
  (arithmetic on a uniform grid, a piecewise-linear "linear" interpolant otherwise), and the
  row of per-cell polynomial coefficients fetched AT THE INTEGER k from a constant table
  (`_row_fetch`, a call node in the SX graph);
* the polynomial in the local coordinate t = u - k (uniform) or (x - x_k) / (x_{k+1} - x_k),
  an ordinary SX expression, so CasADi differentiates it exactly and cheaply.

The fetch: the table's rows are cut into blocks of 2^p rows (at most _BLOCK_VALUES values);
each block is an MX Function k -> column k - start of the block's transposed rows, CasADi's
parametric slice of a constant (GetNonzerosSliceParam: in the generated C a pointer offset and
a copy of the row), and a CasADi Switch on the block number, wrapped in an MX Function (an SX
graph would inline a bare Switch), picks the block (a C jump table). Blocks, not one slice of
the whole table, because CasADi's own (Python) evaluation copies an MX constant into its work
vector at every call: one slice of the 40-station section table (2 MB) made the Python
evaluation of the 40-strip ODE 20x slower (6.6 ms against 0.30 ms); blocks of 2048 values
cost ~20 % there (0.36 ms: the nested calls and the block's copy; 512 or 1024 values ~15 %,
but CasADi's C comments print a constant of fewer than 1000 values in full: 1024-value blocks
made skm_casadi.c 10.9 MB against 7.4 MB, 6.0 MB with the interpolant).

The coefficients are constants for differentiation. CasADi differentiates a call node of
a non-differentiable function (is_diff_in False) to NaN (even with a zero seed; a
differentiable one would get a derivative call), so each fetched value passes through floor:
its derivative is the constant 0, which CasADi's SX simplification multiplies into the NaN to
give a structural zero: no derivative call is generated at all. Each coefficient c is stored
exactly as an integer m with a power-of-two scale per output column (c = m 2^e, |m| <= 2^51;
the stored value is c rounded to 2^-51 of the column's largest magnitude; one scale for an
output's deg + 1 columns would save deg multiplications an output, but the higher
coefficients of small cells then lose the precision that the second derivative needs), and
the table holds
m + 1.5 2^52 (in [2^52, 2^53], integers exactly representable): floor of it is the value
itself and takes the C floor's fast path (|x| >= 2^52; ~4 instructions against ~15 below
2^52, gcc's inline SSE2 floor), and m = floor(s) - 1.5 2^52 is exact (Sterbenz: both in
[2^52, 2^53]). Until 2026-12-15 the offset was sign(m) 2^52 with |m| <= 2^52, decoded with a
copysign: one operation more a value (60 a strip), for one bit of the coefficients that the
spline's own error (~1e-6 relative) does not need.

Cost in the generated C (-O2, callgrind, the 40-strip nonlinear FMU's C driver, 60 s at
0.05 s, 50 wave components; each strip evaluation fetches a 56-value section row and a
4-value added-mass row). The previous fetch, a vector-valued "linear" interpolant read at the
integer k (casadi_interpn: ~20 instructions per value), cost ~1 600 instructions a strip
evaluation in casadi_interpn alone, and the floors of values below 2^52 ~15 each. With ROS2
(80 strip evaluations a step, 96 000 in the run): 1 012 M instructions in all before, 854 M
with one slice of the whole table (not kept: the Python cost above), 886 M with the blocks
(their Switch and the wrapper's second copy of the row cost ~330 a strip evaluation more
than one slice). With LAM3 (49 441 strip evaluations in the run): 477 M before, 401 M now,
1 547 fewer a strip evaluation. The trajectories are the same bit for bit (the driver's
trace hash). What the fetch costs: ~600 instructions a section row with -O2 (two copies of
the 56 values, ~3 instructions a value each, the Switch and three calls), ~390 since the
generated code is compiled with -fvect-cost-model=dynamic (build_fmu.build.
optimisation_flags: the copies vectorised); the decode ~8 a value. The wigley ODE (21
stations, 69 lookups) went from ~613k to ~138k instructions per evaluation with the
interpolant fetch already.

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
from collections.abc import Callable

import casadi as ca
import numpy as np
import scipy.interpolate

from seakeep_model.errors import SeakeepError

_UNIFORM_RTOL = 1e-9      # grid spacings equal to this (relative) count as a uniform grid
_INT_BITS = 51            # integers |m| <= 2^51, stored m + _OFFSET in [2^52, 2^53]
_BLOCK_VALUES = 2048      # at most this many stored values per block (_row_fetch)
_OFFSET = 1.5 * 2.0**52   # stored m + 1.5 2^52: in [2^52, 2^53], exact (spacing 1)


def _encode(columns: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(integers m, scales 2^e) with columns ~= m * scale per column (exact power of two)."""
    peak = np.max(np.abs(columns), axis=0)
    exps = np.array([math.frexp(float(p))[1] - _INT_BITS if p > 0 else 0 for p in peak])
    scale = np.ldexp(1.0, exps)
    return np.rint(columns / scale), scale


def _row_fetch(name: str, stored: np.ndarray) -> Callable[[ca.SX], ca.SX]:
    """k -> row k of the constant table `stored` (R, n) as call nodes in an SX graph, k
    integer-valued in 0..R-1 (not checked: the callers clamp it).

    The table is cut into blocks of B = 2^p rows (B n <= _BLOCK_VALUES); block b is an MX
    Function (k) -> column k - bB of its transposed rows, CasADi's parametric slice of a
    constant (GetNonzerosSliceParam: in C a pointer offset and a copy of the n values), and a
    Switch on b = floor(k / B) picks the block (in C a jump table). Blocks, because CasADi's
    own evaluation copies an MX constant into its work vector at every call."""
    n_rows, n_cols = stored.shape
    rows_per_block = 2 ** max(0, int(math.floor(math.log2(_BLOCK_VALUES / n_cols))))
    n_blocks = -(-n_rows // rows_per_block)
    blocks = []
    for b in range(n_blocks):
        part = stored[b * rows_per_block:(b + 1) * rows_per_block]
        k = ca.MX.sym("k")
        if np.all(part == part.flat[0]):
            # one value throughout (a dry block: all zeros): CasADi's C would fill the whole
            # block into the work vector at each call; its row is that value
            row = ca.MX(ca.DM(np.full((n_cols, 1), part.flat[0])))
        else:
            table = ca.MX(ca.DM(np.ascontiguousarray(part.T)))
            row = table[:, k - float(b * rows_per_block) if b else k]
        blocks.append(ca.Function(f"{name}_{b}", [k], [row], ["k"], ["row"],
                                  {"is_diff_in": [False]}))
    if n_blocks == 1:
        table = blocks[0]
    else:
        switch = ca.Function.conditional(f"{name}_switch", blocks[:-1], blocks[-1])
        k = ca.MX.sym("k")
        table = ca.Function(name, [k], [switch(ca.floor(k * (1.0 / rows_per_block)), k)],
                            ["k"], ["row"], {"is_diff_in": [False]})
    return lambda k: table.call([k], False, True)[0]


def _decode(stored: ca.SX) -> ca.SX:
    """The integer m from the stored m + 1.5 2^52, with a structurally zero derivative
    (floor). Exact: floor of a double of magnitude >= 2^52 is the double itself (and the fast
    path of the C floor), and the difference of two doubles in [2^52, 2^53] is exact."""
    return ca.floor(stored) - _OFFSET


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
    fetch = _row_fetch(f"{name}_cells", ints + _OFFSET)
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
        row = fetch(ca.fmin(ca.fmax(ca.floor(station), 0.0), float(n_st - 1))
                     * n_cells + k)
    else:
        row = fetch(k)
    coef = [_decode(row[i]) * float(scale[i]) for i in range(rows.shape[1])]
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
    zero derivative). Coefficients are stored to 2^-51 of each column's largest magnitude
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
