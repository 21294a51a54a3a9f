"""Interpolation of the excitation table in omega (seakeep_model.motion.excitation, mirrored by
fmu_src/sk_excitation.c): against strip theory evaluated directly between the table nodes on
the wigley, and the C runtime against the Python reference.

Measured on the product's default grid (0.2..2.0 rad/s, 0.04 apart), where |X| >= 10 % of its
maximum over omega, worst relative error at the midpoints between nodes, speed 0 / Fn 0.2:
                     linear complex (before)     cubic Hermite (now)
  heave  180 deg       0.70 % / 0.82 %           0.022 % / 0.021 %
  heave  135 deg       0.68 % / 0.96 %           0.016 % / 0.016 %
  pitch  180 deg       4.19 % / 3.83 %           0.342 % / 0.189 %
  pitch  135 deg       2.92 % / 2.52 %           0.348 % / 0.156 %
  yaw    135 deg       3.45 % / 3.83 %           0.167 % / 0.234 %
(amplitude + unwrapped phase, also tried, was worse than linear: up to 14 % pitch, 21 % yaw.)
"""

import ctypes
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from seakeep_model.motion.excitation import ExcitationTable
from seakeep_model.strip.build import hydro_database, rao_table

ROOT = Path(__file__).resolve().parents[1]
GCC = shutil.which("gcc")
SPEED = 6.26418390534633  # m/s: Fn = 0.2 on the 100 m wigley, a default table speed
HEADINGS = [135.0, 180.0]
DOFS = {2: "heave", 4: "pitch", 5: "yaw"}


@pytest.fixture(scope="module")
def wigley():
    db = hydro_database("wigley", heading_deg=HEADINGS, speed=[0.0, SPEED])
    mid = 0.5 * (db.omega[1:] + db.omega[:-1])
    direct = rao_table("wigley", omega=mid, heading_deg=HEADINGS, speed=[0.0, SPEED])
    return db, mid, direct["excitation"].values  # (speed, heading, omega, dof)


def _worst_relative(x, ref):
    """Worst |x - ref| / |ref| where |ref| >= 10 % of its maximum (away from the dips, where a
    relative error means nothing)."""
    keep = np.abs(ref) >= 0.1 * np.max(np.abs(ref))
    return np.max(np.abs(x[keep] - ref[keep]) / np.abs(ref[keep]))


@pytest.mark.parametrize("speed_index", [0, 1])
@pytest.mark.parametrize("heading_index", [0, 1])
def test_between_the_nodes_equals_strip_theory_within_half_a_percent(wigley, speed_index,
                                                                      heading_index):
    db, mid, direct = wigley
    table = ExcitationTable.from_database(db)
    mu = HEADINGS[heading_index]
    got = table.interpolate(mid, np.full(len(mid), mu), db.speed[speed_index])
    nodes = db.excitation[speed_index, heading_index]
    linear = 0.5 * (nodes[1:] + nodes[:-1])
    for j in DOFS:
        if mu == 180.0 and j == 5:
            continue  # no yaw moment in head seas (numerical zero)
        ref = direct[speed_index, heading_index, :, j]
        err = _worst_relative(got[:, j], ref)
        # 0.5 %: the target; the cubic's measured worst is 0.35 % (pitch, 135 deg, U = 0)
        assert err <= 0.005, (DOFS[j], mu, err)
        # and the fix matters: linear complex interpolation is off by more (0.7..4.2 %)
        assert _worst_relative(linear[:, j], ref) > 1.5 * err, (DOFS[j], mu)


def test_zero_entries_stay_zero_without_nan(wigley):
    db, mid, _ = wigley
    table = ExcitationTable.from_database(db)
    x = table.interpolate(mid, np.full(len(mid), 180.0), 0.0)
    assert np.all(np.isfinite(x))
    # sway, roll, yaw in head seas: zero to rounding of the strip sums (1e-15 of heave)
    assert np.max(np.abs(x[:, [1, 3, 5]])) <= 1e-12 * np.max(np.abs(x[:, 2]))


SHIM = r"""
#include <string.h>
#include "sk_excitation.h"
void lookup(int nw, int nh, int ns, const double *om, const double *hd, const double *sp,
            const double *re_t, const double *im_t, int n, const double *w, const double *mu,
            double u, double *re, double *im)
{
    sk_model m;
    int i;
    memset(&m, 0, sizeof m);
    m.nw = nw; m.nh = nh; m.ns = ns; m.omega = om; m.heading_deg = hd; m.speed = sp;
    m.exc_re = re_t; m.exc_im = im_t;
    for (i = 0; i < n; i++) sk_excitation_lookup(&m, w[i], mu[i], u, re + 6 * i, im + 6 * i);
}
"""


@pytest.mark.skipif(GCC is None, reason="gcc not available")
def test_c_runtime_equals_the_python_interpolation(wigley, tmp_path):
    src = tmp_path / "shim.c"
    src.write_text(SHIM)
    out = tmp_path / "libshim.so"
    subprocess.run([GCC, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2",
                    "-fPIC", "-shared", f"-I{ROOT / 'fmu_src'}", str(src),
                    str(ROOT / "fmu_src" / "sk_excitation.c"), "-o", str(out), "-lm"],
                   check=True, capture_output=True, text=True)
    so = ctypes.CDLL(str(out))
    db, mid, _ = wigley
    table = ExcitationTable.from_database(db)
    rng = np.random.default_rng(3)
    # between and on nodes, below and above the grid, off-grid headings (incl. the mirror)
    w = np.concatenate([mid, db.omega, rng.uniform(0.1, 2.2, 200)])
    mu = np.concatenate([np.full(len(mid), 135.0), np.full(len(db.omega), 180.0),
                         rng.uniform(-200.0, 400.0, 200)])
    arrays = [np.ascontiguousarray(a, dtype=float) for a in
              (db.omega, db.heading_deg, db.speed, db.excitation.real, db.excitation.imag,
               w, mu)]
    pd = ctypes.POINTER(ctypes.c_double)
    for u in (0.0, 2.0, SPEED, 9.0):
        re = np.zeros((len(w), 6))
        im = np.zeros((len(w), 6))
        so.lookup(ctypes.c_int(len(db.omega)), ctypes.c_int(len(db.heading_deg)),
                  ctypes.c_int(len(db.speed)), *[a.ctypes.data_as(pd) for a in arrays[:5]],
                  ctypes.c_int(len(w)), *[a.ctypes.data_as(pd) for a in arrays[5:]],
                  ctypes.c_double(u), re.ctypes.data_as(pd), im.ctypes.data_as(pd))
        py = table.interpolate(w, mu, u)
        scale = np.max(np.abs(py), axis=0)
        # the same double operations in the same order: only the heading wrap (fmod vs
        # np.mod) may differ in the last bit; 1e-12 of each dof's largest value
        assert np.all(np.abs(re - py.real) <= 1e-12 * scale), u
        assert np.all(np.abs(im - py.imag) <= 1e-12 * scale), u
