"""The nonlinear heave-pitch-roll model in an irregular sea: the station inputs wave.station.*
(seakeep_model.motion.nonlinear.station_waves, fmu_src/sk_station_waves.c) in Python and in
the FMU (model.nonlinear = 1 with the sea.* parameters).

One coarse hull (the built-in Wigley with 11 stations) and one combined FMU (linear +
nonlinear, ~2 minutes to build) for the module.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from seakeep_model.motion.nonlinear.station_waves import (
    StationSea,
    basis_nodes,
    basis_weights,
    n_inputs,
)
from seakeep_model.motion.timedomain import regular_wave, simulate
from seakeep_model.waves import elevation, synthesize_components

ROOT = Path(__file__).resolve().parents[1]
FMU_SRC = ROOT / "fmu_src"
SEA = dict(spectrum="jonswap", gamma=3.3, direction_deg=180.0, spreading=0.0, n=50, seed=7)


def _hull_file(tmp: Path, n_stations: int = 11) -> Path:
    text = (ROOT / "seakeep_model" / "hull" / "builtin" / "wigley.toml").read_text()
    text = text.replace("# n_stations = 21", f"n_stations = {n_stations}  #")
    path = tmp / f"wigley{n_stations}.toml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def combined(tmp_path_factory):
    """The combined (linear + nonlinear) model of the coarse Wigley hull."""
    from build_fmu.hull import model_from_hull

    return model_from_hull(_hull_file(tmp_path_factory.mktemp("hull")), kind="combined")


@pytest.fixture(scope="module")
def fmu(combined, tmp_path_factory):
    from build_fmu import build_fmu

    return build_fmu(combined, tmp_path_factory.mktemp("fmu") / "wigley11.fmu", 2,
                     osp_beside=False, max_step=0.05)


def _sea(hs: float, tp: float, **kw):
    return synthesize_components(hs=hs, tp=tp, **{**SEA, **kw})


def _fmu_run(fmu, hs, tp, nonlinear, stop, outputs=("motion.heave", "motion.pitch"), **extra):
    from fmpy import simulate_fmu

    start = {"sea.spectrum": 1 if hs > 0 else 0, "sea.Hs": hs, "sea.Tp": tp,
             "sea.components": SEA["n"], "sea.seed": SEA["seed"], "sea.ramp_time": 20.0,
             "model.nonlinear": bool(nonlinear), **extra}
    return simulate_fmu(str(fmu), stop_time=stop, output_interval=0.05, start_values=start,
                        output=list(outputs))


def test_basis_interpolation_error_bound():
    """M = 5 Chebyshev nodes in k: the interpolant of e^{-kD} (the Froude-Krylov attenuation)
    is within 0.4 % for k D <= 3 (the bound max|f^(5)| (Delta/2)^5 / (2^4 5!) = 0.40 %; measured
    0.12 %) and 0.03 % for k D <= 2 (bound 0.053 %); the weights sum to 1 and reproduce
    polynomials of degree <= 4 to round-off (Lagrange interpolation is exact there)."""
    k = np.linspace(0.0, 1.0, 1001)
    kappa = basis_nodes(k, 5)
    w = basis_weights(k, kappa)
    assert np.allclose(w.sum(axis=0), 1.0, atol=1e-12)
    assert np.allclose(w.T @ kappa**4, k**4, atol=1e-12)
    for kd, bound in ((3.0, 4.0e-3), (2.0, 3.0e-4)):
        err = np.max(np.abs(w.T @ np.exp(-kappa * kd) - np.exp(-k * kd)))
        assert err < bound
    # one component (or one frequency): every basis is that k, all weight on the first
    one = basis_nodes(np.array([0.3]), 5)
    assert np.all(one == 0.3)
    assert basis_weights(np.array([0.3]), one)[:, 0].tolist() == [1.0, 0, 0, 0, 0]


def test_station_values_are_the_sea():
    """The station quantities are the sea's own: the elevation summed over the bases equals
    waves.elevation at the station's earth point; the slope, the rates (at the station moving
    with the ship) and the vertical surface velocity (d zeta/dt at the earth point) equal
    central finite differences of the elevation (h = 1e-4: error ~ h^2 zeta''' ~ 1e-8)."""
    comps = _sea(4.0, 9.0, direction_deg=160.0, spreading=4.0)
    x = np.linspace(-50.0, 50.0, 7)
    nb, u, h = 5, 5.0, 1e-4
    ss = StationSea.of(comps, x, nb)
    t = np.array([13.7, 250.3])
    v = ss.values(t, u * t, u)
    q = v[:, nb + 2:].reshape(len(t), len(x), 3 + 5 * nb)
    zeta = q[..., 3::5].sum(axis=-1)

    def earth(tt, xe):   # elevation at earth x (along the course), centreline
        return np.array([elevation(comps, ti, x=xx, speed=0.0) for ti, xx in zip(tt, xe,
                                                                                strict=True)])

    for j, xj in enumerate(x):
        ref = earth(t, xj + u * t).ravel()
        assert np.allclose(zeta[:, j], ref, atol=1e-12)
        slope = (earth(t, xj + u * t + h) - earth(t, xj + u * t - h)).ravel() / (2 * h)
        moving = (earth(t + h, xj + u * (t + h)) - earth(t - h, xj + u * (t - h))).ravel() / (2 * h)
        fixed = (earth(t + h, xj + u * t) - earth(t - h, xj + u * t)).ravel() / (2 * h)
        assert np.allclose(q[:, j, 0], slope, atol=1e-7)
        assert np.allclose(q[:, j, 1], moving, atol=1e-7)
        assert np.allclose(q[:, j, 4::5].sum(axis=-1), fixed, atol=1e-7)
    assert v[0, nb] == pytest.approx(np.sum(comps.amplitude**2))


def test_station_values_c_equals_python_under_sanitizers(tmp_path):
    """fmu_src/sk_station_waves.c gives the Python module's values to round-off (1e-11 of the
    largest value: the phases reach w t ~ 3000 rad, whose rounding is ~1e-13), compiled with
    -Wall -Wextra -Werror under AddressSanitizer and UndefinedBehaviorSanitizer, for a
    short-crested sea at forward speed, a ramp factor, and a one-component sea."""
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    harness = tmp_path / "harness.c"
    harness.write_text(HARNESS)
    exe = tmp_path / "harness"
    subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-g", "-O1",
                    "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                    "-I", str(FMU_SRC), str(harness), str(FMU_SRC / "sk_station_waves.c"),
                    str(FMU_SRC / "sk_excitation.c"), "-o", str(exe), "-lm"], check=True,
                   capture_output=True)
    x = np.linspace(-50.0, 50.0, 21)
    for comps in (_sea(4.0, 9.0, direction_deg=160.0, spreading=4.0),
                  regular_wave(1.5, 0.7, 180.0, phase=0.3)):
        nb = 5
        t = np.array([0.0, 1.3, 500.7, 3000.2])
        travel, speed, scale = 5.0 * t, np.full(4, 5.0), np.array([0.0, 0.3, 1.0, 1.0])
        py = StationSea.of(comps, x, nb).values(t, travel, speed, scale)
        a, w, mu, eps, k = (np.atleast_1d(np.asarray(c, dtype=float)) for c in (
            comps if isinstance(comps, tuple) else (comps.amplitude, comps.omega,
                                                     comps.heading_deg, comps.phase, comps.k)))
        data = np.concatenate([[len(a), len(x), nb, len(t)], a, w, mu, eps, k, x,
                               np.column_stack([t, travel, speed, scale]).ravel()])
        out = subprocess.run([str(exe)], input=data.tobytes(), capture_output=True, check=True)
        c_vals = np.frombuffer(out.stdout).reshape(py.shape)
        assert py.shape[1] == n_inputs(len(x), nb)
        assert np.max(np.abs(c_vals - py)) <= 1e-11 * np.max(np.abs(py))


def test_one_component_sea_equals_the_regular_wave_input(combined):
    """A sea of one component (amplitude, frequency, phase 0, head seas, 5 m/s) through the
    station inputs moves the ship as the regular-wave inputs of the same wave (exact in
    CasADi). They differ only by the sea's first-order treatment of the section's horizontal
    displacement X_i - x_i under pitch (the slope in the immersion only), a relative error
    O(k (X_i - x_i)) with X_i - x_i ~ x_i theta^2 / 2 + h theta: second order in the amplitude.
    Measured 7.8e-4 (heave) and 3.9e-4 (pitch) of the amplitude at a = 1.5 m (lambda = 126 m),
    3.5e-6 at a = 0.1 m (the ratio 225 = (1.5 / 0.1)^2); asserted: < 2e-3 at 1.5 m and at
    least 50 times smaller at a 10 times smaller wave (second order, with margin)."""
    w = 0.7
    par = {"model.nonlinear": 1.0}
    err = {}
    for a in (1.5, 0.15):
        ds_s = simulate(combined, 30.0, 0.05, waves=regular_wave(a, w, 180.0), speed=5.0,
                        params=par)
        ds_r = simulate(combined, 30.0, 0.05, speed=5.0, params=par,
                        inputs={"wave.amplitude": a, "wave.omega": w, "wave.heading": 180.0})
        for name in ("motion.heave", "motion.pitch"):
            s, r = ds_s[name].values, ds_r[name].values
            assert np.max(np.abs(r)) > 0.3 * (a if name == "motion.heave" else w**2 / 9.81 * a)
            err[a, name] = np.max(np.abs(s - r)) / np.max(np.abs(r))
    for name in ("motion.heave", "motion.pitch"):
        assert err[1.5, name] < 2e-3
        assert err[0.15, name] < err[1.5, name] / 50.0


def test_fmu_nonlinear_equals_python_in_the_sea(combined, fmu):
    """The FMU (model.nonlinear = 1, sea.* parameters: JONSWAP Hs 3 m, Tp 9 s, 50 components)
    responds to the sea (it did not before the station inputs) and gives the Python
    simulator's motions (the same model, the same components, ramp and SDIRK2 steps) to 1e-9
    of their amplitude (measured 1e-14 m over 20 s): the C and numpy station values differ by
    round-off only, which the stable dynamics do not amplify."""
    r = _fmu_run(fmu, 3.0, 9.0, True, 30.0)
    ds = simulate(combined, 30.0, 0.05, waves=_sea(3.0, 9.0), params={"model.nonlinear": 1.0},
                  ramp_time=20.0)
    for name in ("motion.heave", "motion.pitch"):
        ref = ds[name].values
        assert np.std(ref[200:]) > (0.05 if name == "motion.heave" else 1e-3)
        assert np.max(np.abs(r[name] - ref)) < 1e-9 * np.max(np.abs(ref))
    calm = _fmu_run(fmu, 0.0, 9.0, True, 10.0)
    assert np.max(np.abs(calm["motion.heave"])) < 1e-5   # equilibrium (trim/sinkage ~ 1e-6 m)


def _significant(x):
    return 4.0 * np.std(x)


def test_small_sea_nonlinear_equals_linear(fmu):
    """In a small head sea (JONSWAP Hs 0.5 m, Tp 9 s, 50 components: H/lambda = 0.4 %) the
    nonlinear model equals the linear Cummins model in the same sea (the same FMU,
    model.nonlinear 1 vs 0, zero speed, 500 s after the 20 s ramp): significant heave and
    pitch within 1 % (measured 0.16 % and 0.13 %) and the time series correlated > 0.999
    (measured 0.9998, 0.9995). The residual is the same at Hs 0.1 m (0.14 %, 0.10 %): not an
    amplitude effect but the models' treatment of the frequency dependence (the nonlinear one
    takes the added mass and damping at one representative frequency, the energy-mean
    encounter frequency; the linear one the fitted radiation memory). At Hs 4 m the
    difference has grown to 0.9 % and 1.6 % (nonlinear lower)."""
    stop = 520.0
    nl = _fmu_run(fmu, 0.5, 9.0, True, stop)
    li = _fmu_run(fmu, 0.5, 9.0, False, stop)
    sel = nl["time"] >= 20.0
    for name in ("motion.heave", "motion.pitch"):
        a, b = nl[name][sel], li[name][sel]
        assert _significant(a) == pytest.approx(_significant(b), rel=0.01)
        assert np.corrcoef(a, b)[0, 1] > 0.999


def test_steep_sea_bow_emergence(fmu):
    """Bow emergence where it should be: in a steep head sea (Hs 8 m, Tp 8 s, lambda_p = 100 m
    = L, at 7.7 m/s) the forefoot keel leaves the water (measured: 6.7 % of the time, keel up
    to 5.6 m out; at Hs 4 m 2.3 %), in a moderate one (Hs 2 m) it never does (keel at least
    1.0 m under)."""
    out = ("event.bow_emergence", "slam.keel_immersion")
    steep = _fmu_run(fmu, 8.0, 8.0, True, 200.0, out, **{"ship.speed": 7.7})
    mild = _fmu_run(fmu, 2.0, 8.0, True, 200.0, out, **{"ship.speed": 7.7})
    assert np.max(steep["event.bow_emergence"]) == 1.0
    assert np.min(steep["slam.keel_immersion"]) < 0.0
    assert np.max(mild["event.bow_emergence"]) == 0.0
    assert np.min(mild["slam.keel_immersion"]) > 0.0


HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include "sk_station_waves.h"
static double *rd(size_t n)
{
    double *p = malloc((n ? n : 1) * sizeof *p);
    if (!p || fread(p, sizeof *p, n, stdin) != n) exit(2);
    return p;
}
int main(void)
{
    double *hdr = rd(4), *a, *w, *mu, *eps, *k, *x, *tt, *out;
    int n = (int)hdr[0], ns = (int)hdr[1], nb = (int)hdr[2], nt = (int)hdr[3], i;
    size_t len = (size_t)(nb + 2 + ns * (3 + 5 * nb));
    sk_station_waves *sw = NULL;
    a = rd((size_t)n); w = rd((size_t)n); mu = rd((size_t)n); eps = rd((size_t)n);
    k = rd((size_t)n); x = rd((size_t)ns); tt = rd(4 * (size_t)nt);
    out = malloc(len * sizeof *out);
    if (!out) return 2;
    for (i = 0; i < nt; i++) {   /* setup each time: kept (the same data) after the first */
        if (sk_station_waves_setup(&sw, n, a, w, mu, eps, k, ns, x, nb)) return 3;
        sk_station_waves_eval(sw, tt[4 * i], tt[4 * i + 1], tt[4 * i + 2], tt[4 * i + 3], out);
        fwrite(out, sizeof *out, len, stdout);
    }
    sk_station_waves_free(&sw);
    free(hdr); free(a); free(w); free(mu); free(eps); free(k); free(x); free(tt); free(out);
    return 0;
}
"""
