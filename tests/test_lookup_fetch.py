"""The coefficient fetch of the piecewise-polynomial lookups (seakeep_model.motion.nonlinear.
lookup._row_fetch): the row of the cell is read from a constant table cut into blocks (a
CasADi Switch over MX parametric slices), exact, a constant for differentiation, the same in
CasADi's own evaluation and in the generated C, and cheap in CasADi's evaluation (it does not
copy the whole table at every call).
"""

from __future__ import annotations

import ctypes
import re
import shutil
import subprocess

import casadi as ca
import numpy as np
import pytest

from seakeep_model.motion.nonlinear import lookup
from seakeep_model.motion.nonlinear.lookup import piecewise_polynomial, station_cubic_splines

N_OUT = 20      # values per cell: 2048 // 20 -> blocks of 64 cells


def _integer_columns(n_cells: int, rng) -> np.ndarray:
    """(n_cells, N_OUT) exactly storable values: integers up to 2^51 in magnitude (the peak
    of a column fixes its scale; the peak 2^51 - 1 gives scale 1), some scaled by powers of
    two, zeros of both signs, and the extremes of the range."""
    m = rng.integers(-2**51 + 1, 2**51, size=(n_cells, N_OUT)).astype(float)
    m[0] = 2.0**51 - 1.0                                  # each column's peak: scale 1
    m[1, :5] = -(2.0**51 - 1.0)
    m[2, :5], m[3, :5] = 0.0, -0.0
    m[4:40, 5] = rng.integers(-3, 4, size=36)              # small integers beside the peak
    return m * np.ldexp(1.0, np.arange(N_OUT) - 10)[None, :]   # exact column scales 2^e


def test_every_row_comes_back_bit_for_bit_across_the_blocks():
    """A piecewise-constant table (degree 0: the output is the fetched coefficient itself) of
    300 cells x 20 values (5 blocks of 64 cells, the last one short): at every cell's middle
    the lookup returns the stored values exactly, zeros as +0 (as the interpolant fetch did),
    both in CasADi's evaluation and clamped beyond the grid."""
    rng = np.random.default_rng(7)
    n_cells = 300
    vals = _integer_columns(n_cells, rng)
    grid = np.linspace(-3.0, 12.0, n_cells + 1)
    f = piecewise_polynomial("pc", grid, vals[None, :, :])
    mid = 0.5 * (grid[1:] + grid[:-1])
    got = np.array(f.map(n_cells)(mid)).T
    assert np.array_equal(got, vals + 0.0)                  # bit for bit; -0 stored as +0
    assert not np.any(np.signbit(got[vals == 0.0]))
    ends = np.array(f.map(2)(np.array([grid[0] - 5.0, grid[-1] + 5.0]))).T
    assert np.array_equal(ends, vals[[0, -1]])


def test_a_block_of_one_value_is_a_constant_row_not_a_filled_block():
    """A block whose stored values are all equal (a dry block of the section tables: all
    coefficients zero) is emitted by CasADi's C as a fill of the whole block into the work
    vector at every call (the 40-strip benchmark: ~200 instructions a strip evaluation more);
    such a block is a constant row instead. Rows still come back exactly (zeros as +0), and
    the generated C fills no block of 64 cells x 20 values."""
    rng = np.random.default_rng(5)
    n_cells = 300
    vals = _integer_columns(n_cells, rng)
    vals[64:128] = 0.0                                     # block 1: one stored value
    vals[70, 3] = -0.0
    grid = np.linspace(0.0, 30.0, n_cells + 1)
    f = piecewise_polynomial("pz", grid, vals[None, :, :])
    got = np.array(f.map(n_cells)(0.5 * (grid[1:] + grid[:-1]))).T
    assert np.array_equal(got, vals + 0.0) and not np.any(np.signbit(got[vals == 0.0]))
    gen = ca.CodeGenerator("pz.c")
    gen.add(f)
    code = gen.dump()
    assert not re.search(r"casadi_fill\(w\d*, 1280,", code)


def test_fetch_is_a_constant_for_differentiation():
    """The fetched coefficients have a structurally zero derivative (the Jacobian of the
    piecewise-constant table is empty, not NaN), and the generated C of a cubic lookup's
    first and second derivatives calls no derivative of the fetch (no fwd/adj/jac function)
    and no interpolant (a uniform grid needs none)."""
    grid = np.linspace(0.0, 10.0, 201)
    vals = np.random.default_rng(1).normal(size=(1, 200, N_OUT))
    x = ca.SX.sym("x")
    jac = ca.jacobian(piecewise_polynomial("pc", grid, vals)(x), x)
    assert jac.nnz() == 0
    f = station_cubic_splines("st", grid, np.random.default_rng(2).normal(size=(3, 4, 201)))
    i = ca.SX.sym("i")
    d1 = ca.jacobian(f(i, x), x)
    fn = ca.Function("d", [i, x], [d1, ca.jacobian(d1, x)])
    gen = ca.CodeGenerator("fetchcheck.c")
    gen.add(fn)
    code = gen.dump()
    assert not re.search(r"jac_|fwd\d|adj\d|interpn", code)
    assert not np.any(np.isnan(np.array(fn(1.0, 3.3)[1])))


def test_python_evaluation_does_not_copy_the_whole_table():
    """The 40-station section table of the nonlinear model (40 x 113 cells x 56 values,
    253 120 values) needs a work vector of at most a block (2048 values) plus the row in
    CasADi's evaluation, which copies an MX constant into it at every call: one slice of the
    whole table made each call ~100x dearer than the interpolant fetch."""
    grid = np.linspace(-8.0, 6.0, 114)
    vals = np.random.default_rng(3).normal(size=(40, 14, grid.size))
    f = station_cubic_splines("sec", grid, vals)
    assert f.sz_w() < lookup._BLOCK_VALUES + 400     # the block, the row, the polynomial
    assert 40 * 113 * 56 > 100 * lookup._BLOCK_VALUES


@pytest.mark.skipif(shutil.which("cc") is None, reason="needs a C compiler")
def test_generated_c_equals_casadi_evaluation_bit_for_bit(tmp_path):
    """Value, first and second derivative of a 6-station cubic table (6 x 60 cells x 12
    values: blocks of 32 cells, so 12 blocks, crossing stations) compiled from CasADi's C
    (cc -O2) equal CasADi's own evaluation bit for bit at random points, at the knots,
    beyond the grid and for station indices out of range (clamped): the fetch (Switch
    over slices, pointer offsets) reads the same rows in both."""
    grid = np.linspace(-2.0, 4.0, 61)
    rng = np.random.default_rng(11)
    vals = rng.normal(size=(6, 3, grid.size)) * np.array([1.0, 1e3, 1e-4])[None, :, None]
    f = station_cubic_splines("cst", grid, vals)
    i, x = ca.SX.sym("i"), ca.SX.sym("x")
    y = f(i, x)
    d1 = ca.jacobian(y, x)
    fn = ca.Function("fetchc", [i, x], [ca.vertcat(y, d1, ca.jacobian(d1, x))])
    src = tmp_path / "fetchc.c"
    gen = ca.CodeGenerator(src.name, {"casadi_int": "long long int"})
    gen.add(fn)
    gen.generate(str(tmp_path) + "/")
    lib = tmp_path / "fetchc.so"
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", str(src), "-o", str(lib), "-lm"],
                   check=True, capture_output=True)
    c = ctypes.CDLL(str(lib))
    n_out = fn.size1_out(0)
    sz = [ctypes.c_longlong() for _ in range(4)]
    c.fetchc_work(*[ctypes.byref(s) for s in sz])
    iw = (ctypes.c_longlong * max(1, sz[2].value))()
    w = (ctypes.c_double * max(1, sz[3].value))()
    xi, ii = ctypes.c_double(), ctypes.c_double()
    out = (ctypes.c_double * n_out)()
    arg = (ctypes.POINTER(ctypes.c_double) * max(2, sz[0].value))(
        ctypes.cast(ctypes.pointer(ii), ctypes.POINTER(ctypes.c_double)),
        ctypes.cast(ctypes.pointer(xi), ctypes.POINTER(ctypes.c_double)))
    res = (ctypes.POINTER(ctypes.c_double) * max(1, sz[1].value))(
        ctypes.cast(out, ctypes.POINTER(ctypes.c_double)))
    xs = np.concatenate([rng.uniform(-2.5, 4.5, 200), grid])
    stations = np.concatenate([rng.integers(-1, 8, 200), np.arange(grid.size) % 6]) * 1.0
    ref = np.array(fn.map(xs.size)(stations, xs))
    for k in range(xs.size):
        ii.value, xi.value = stations[k], xs[k]
        assert c.fetchc(arg, res, iw, w, 0) == 0
        assert np.array_equal(np.array(out[:]), ref[:, k]), (stations[k], xs[k])
