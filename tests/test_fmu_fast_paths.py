"""The integrator's fast path for affine models (fmu_src/sk_integrator.h, sk_sdirk_set_affine;
build_fmu/codegen.py, affine_zero_parameters): one Newton iteration per stage, taken only when
the model is affine in the state AND the factors are the exact Newton matrix of the step; its
results equal those of iterating to tolerance to rounding; models whose Jacobian depends on
the state (Duffing, the nonlinear part of the combined wigley model) are never taken as
affine."""

from __future__ import annotations

import shutil
import subprocess
import types
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from integrator_harness import FMU_SRC, compile_integrator_harness
from test_fmu_api import Fmu2, built  # noqa: F401  (the module-scoped FMU fixture)
from test_fmu_shared import synthetic_model

from build_fmu.codegen import affine_zero_parameters

# A forced, damped oscillator with a first-order (radiation-like) state, and an optional
# quadratic damping p[0] |v| v that makes the Jacobian depend on v:
#     x' = v,  v' = -k x - c v - p0 |v| v + a r + sin(t),  r' = b v - lam r
# Stiff enough (lam = 200 1/s, h lam = 10) that the L-stable scheme matters.
HARNESS = r"""
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "sk_integrator.h"

static double P[1];
static const int ZERO[1] = {0};

static int rhs(void *ctx, double t, const double *x, double *f)
{
    (void)ctx;
    f[0] = x[1];
    f[1] = -4.0 * x[0] - 0.3 * x[1] - P[0] * fabs(x[1]) * x[1] + 2.0 * x[2] + sin(t);
    f[2] = 50.0 * x[1] - 200.0 * x[2];
    return 0;
}

static int jac(void *ctx, double t, const double *x, double *J)
{
    (void)ctx; (void)t;
    J[0] = 0.0; J[1] = 1.0; J[2] = 0.0;
    J[3] = -4.0; J[4] = -0.3 - 2.0 * P[0] * fabs(x[1]); J[5] = 2.0;
    J[6] = 0.0; J[7] = 50.0; J[8] = -200.0;
    return 0;
}

/* usage: harness NAFFINE P0 STEPS MODE; MODE 0: h = 0.05; 1: h alternating 0.05 / 0.03
 * every 50 steps with an sk_sdirk_invalidate every 70 steps; 2: p0 = 0 for the first half,
 * then P0 (with sk_sdirk_invalidate, as the FMU does on a parameter change) */
int main(int argc, char **argv)
{
    sk_sdirk s;
    double x[3] = {0.1, 0.0, 0.0}, t = 0.0, p0;
    int naffine, steps, mode, i;
    if (argc < 5) return 2;
    naffine = atoi(argv[1]); p0 = atof(argv[2]); steps = atoi(argv[3]); mode = atoi(argv[4]);
    P[0] = mode == 2 ? 0.0 : p0;
    if (sk_sdirk_init(&s, 3)) return 2;
    sk_sdirk_set_affine(&s, naffine, ZERO, P);
    for (i = 0; i < steps; i++) {
        double h = (mode == 1 && (i / 50) % 2) ? 0.03 : 0.05;
        if (mode == 1 && i % 70 == 69) sk_sdirk_invalidate(&s);
        if (mode == 2 && i == steps / 2) { P[0] = p0; sk_sdirk_invalidate(&s); }
        if (sk_sdirk_step(&s, rhs, jac, NULL, t, h, x)) return 3;
        t += h;
    }
    printf("%.17g %.17g %.17g %ld %ld %ld %ld\n", x[0], x[1], x[2], s.n_exact, s.n_rhs,
           s.n_jac, s.n_steps);
    sk_sdirk_free(&s);
    return 0;
}
"""


@pytest.fixture(scope="module")
def harness(tmp_path_factory):
    exe = compile_integrator_harness(tmp_path_factory.mktemp("fast_paths"), HARNESS)

    def run(naffine: int, p0: float, steps: int = 400, mode: int = 0):
        out = subprocess.run([str(exe), str(naffine), repr(p0), str(steps), str(mode)],
                             capture_output=True, text=True, timeout=60)
        assert out.returncode == 0, out.stderr
        w = out.stdout.split()
        return np.array([float(v) for v in w[:3]]), dict(zip(
            ("exact", "rhs", "jac", "steps"), (int(v) for v in w[3:]), strict=True))

    return run


# The one-iteration and the iterated solutions solve the same linear stage equations with
# the same factors; they differ by the rounding of one more correction per stage (~1e-16
# relative), propagated by a stable map over 400 steps: 1e-13 of the amplitude is ample and
# still 1e6 below the error of the scheme itself at h = 0.05 (~1e-4 of the amplitude).
ROUNDING = 1e-13


def test_affine_model_takes_one_iteration_and_matches_the_iterated_result(harness):
    x1, st1 = harness(1, 0.0)          # affine: p0 = 0
    x2, st2 = harness(-1, 0.0)         # the same model, not declared affine
    assert st1["exact"] == 2 * st1["steps"] == 800   # every stage by one iteration
    assert st1["rhs"] == 800                          # one evaluation of f per stage
    assert st2["exact"] == 0 and st2["rhs"] == 1600   # iterated: two per stage
    assert st1["jac"] == st2["jac"] == 1              # the matrix is kept: h is fixed
    scale = np.max(np.abs(x2))
    assert scale > 1e-3                               # forced: a non-trivial state
    assert np.max(np.abs(x1 - x2)) <= ROUNDING * scale


def test_step_size_changes_and_invalidation_refresh_and_stay_exact(harness):
    """Every change of h and every sk_sdirk_invalidate refreshes the matrix; each stage
    afterwards still takes one iteration (the refreshed matrix is exact) and the results
    match the iterated ones."""
    x1, st1 = harness(1, 0.0, mode=1)
    x2, st2 = harness(-1, 0.0, mode=1)
    assert st1["jac"] == st2["jac"] > 8               # 7 step-size changes, 5 invalidations
    assert st1["exact"] == 2 * st1["steps"]
    assert np.max(np.abs(x1 - x2)) <= ROUNDING * np.max(np.abs(x2))


def test_a_jacobian_that_depends_on_the_state_is_iterated(harness):
    """p0 != 0: quadratic damping, J depends on v: never one iteration (Newton to rtol)."""
    _, st = harness(1, 5.0)
    assert st["exact"] == 0 and st["rhs"] > 4 * st["steps"] // 2
    # switched on half way (with the invalidation the FMU makes on a parameter change): the
    # fast path ends at the switch
    _, st = harness(1, 5.0, mode=2)
    assert st["exact"] == 2 * (st["steps"] // 2)


def _toy(ode_expr, x, u, p, inputs=("ship.speed",)):
    f = ca.Function("f", [x, u, p], [ca.jacobian(ode_expr, x)])
    return types.SimpleNamespace(ode_jac_x=f, inputs=[types.SimpleNamespace(name=n)
                                                       for n in inputs])


def test_affine_detection_on_small_models():
    x, u, p = ca.SX.sym("x", 2), ca.SX.sym("u", 2), ca.SX.sym("p", 2)
    speed, force = u[0], u[1]
    # linear with speed-dependent damping: always affine
    lin = ca.vertcat(x[1], -x[0] - (1 + speed) * x[1] + force)
    assert affine_zero_parameters(_toy(lin, x, u, p, ("ship.speed", "force"))) == ()
    # Duffing spring: J depends on x whatever the parameters
    duff = ca.vertcat(x[1], -x[0] - p[0] * x[1] - x[0] ** 3)
    assert affine_zero_parameters(_toy(duff, x, u, p, ("ship.speed", "force"))) is None
    # quadratic damping p1 |v| v: affine when p1 = 0 (p0, linear damping, is not needed)
    quad = ca.vertcat(x[1], -x[0] - p[0] * x[1] - p[1] * ca.fabs(x[1]) * x[1])
    assert affine_zero_parameters(_toy(quad, x, u, p, ("ship.speed", "force"))) == (1,)
    # a Jacobian depending on an input other than ship.speed (its changes do not refresh
    # the FMU's matrix): not affine
    gain = ca.vertcat(x[1], -x[0] - force * x[1])
    assert affine_zero_parameters(_toy(gain, x, u, p, ("ship.speed", "force"))) is None


def test_linear_model_is_affine_without_quadratic_roll_damping():
    """The linear model's only state dependence of J is the quadratic roll damping: the
    detection names it, and J evaluated at two different states is then the same."""
    m = synthetic_model()
    zero = affine_zero_parameters(m)
    assert [m.parameters[i].name for i in zero] == ["model.roll_damping.quadratic"]
    rng = np.random.default_rng(1)
    p = np.array([v.start for v in m.parameters])
    u = np.array([v.start for v in m.inputs])
    xa, xb = rng.normal(size=(2, m.ode.size1_in(0)))
    p[list(zero)] = 0.0
    assert np.array_equal(np.array(m.ode_jac_x(xa, u, p)), np.array(m.ode_jac_x(xb, u, p)))
    p[list(zero)] = 1e8
    assert not np.array_equal(np.array(m.ode_jac_x(xa, u, p)), np.array(m.ode_jac_x(xb, u, p)))


def test_linear_plus_nonlinear_model_is_not_affine():
    """As the combined wigley model (linear Cummins part + nonlinear restoring): J depends on
    x through the nonlinear part whatever the parameters, although zeroing the linear part's
    quadratic damping p1 would remove its own dependence. (The real combined and nonlinear
    wigley models give None too; building them takes ~40 s here, too long for this file.)
    Behind a switch parameter p2 (nonlinear when p2 > 0.5) the model is affine exactly when
    the switch is 0 and p1 = 0: the detection finds both."""
    x, u, p = ca.SX.sym("x", 2), ca.SX.sym("u", 1), ca.SX.sym("p", 3)
    linear = -x[0] - p[0] * x[1] - p[1] * ca.fabs(x[1]) * x[1]
    nonlinear = -0.1 * x[0] * ca.sin(x[0])          # restoring of the immersed hull
    ode = ca.vertcat(x[1], linear + nonlinear)
    assert affine_zero_parameters(_toy(ode, x, u, p)) is None
    switched = ca.vertcat(x[1], linear + ca.if_else(p[2] > 0.5, nonlinear, 0.0))
    assert affine_zero_parameters(_toy(switched, x, u, p)) == (1, 2)


BEAM = {"wave__amplitude": 1.0, "wave__omega": 0.65, "wave__heading": 90.0}


def test_fmu_fast_path_matches_the_iterated_path(built):  # noqa: F811
    """Through the FMU: the default quadratic roll damping 0 runs the one-iteration path;
    1e-300 N m s^2/rad^2 (physically nothing: < 1e-290 N m at any roll rate) makes the model
    non-affine, so the integrator iterates. The two agree to rounding and are not bitwise
    equal (so the paths really differ)."""
    fast = Fmu2(built, "fast").init(**BEAM).steps(0.0, 400, 0.05)
    slow = Fmu2(built, "slow").init(**BEAM, model__roll_damping__quadratic=1e-300).steps(
        0.0, 400, 0.05)
    assert np.ptp(fast[:, 1]) > 0.01                 # rolling (rad)
    # rounding of one correction per stage, 800 stages of a lightly damped system
    assert np.max(np.abs(fast - slow)) <= 1e-11 * np.max(np.abs(slow))
    assert not np.array_equal(fast, slow)


def test_wave_sums_are_bitwise_the_same_with_and_without_sse2(built, tmp_path):  # noqa: F811
    """fmu_src/sk_excitation.c sums the irregular sea two components per SSE2 register (and
    evaluates sin/cos two at a time); its scalar fallback (compilers without SSE2) does the
    same operations in the same order. Through the C driver, 120 s of an irregular sea with
    an even and an odd number of components (the odd one takes the scalar tail): the two
    builds give the same heave trace bit for bit (FNV fingerprint of every step), and so do
    repeated runs."""
    if shutil.which("gcc") is None:
        pytest.skip("needs gcc")
    src = Path(built[2][2]) / "sources"
    objs = []
    for f in ("model_data.c", "skm_casadi.c"):   # generated: compiled once, plainly
        o = tmp_path / (f + ".o")
        res = subprocess.run(["gcc", "-std=c99", "-O0", "-w", "-c", str(src / f), "-o", str(o)],
                             capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        objs.append(str(o))
    hand = [str(src / f) for f in ("fmi2.c", "sk_instance.c", "sk_integrator.c",
                                   "sk_excitation.c", "sk_derivatives.c", "sk_waves.c")]
    hand += [str(p) for p in sorted(src.glob("sk_*.c")) if str(p) not in hand]
    runs = {}
    for label, flags in (("sse2", []), ("scalar", ["-U__SSE2__"])):
        exe = tmp_path / f"driver_{label}"
        res = subprocess.run(["gcc", "-std=c99", "-O2", *flags, "-DSK_HAVE_WAVES", "-I", str(src),
                              str(FMU_SRC / "driver" / "sk_driver.c"), *hand, *objs, "-o",
                              str(exe), "-lm"], capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        for n in (100, 37):
            out = [subprocess.run([str(exe), "bench", "120", "0.05", str(n)], capture_output=True,
                                  text=True, timeout=120, check=True).stdout.split()
                   for _ in range(2 if label == "sse2" else 1)]
            words = out[0]
            runs[label, n] = words[words.index("trace_fnv") + 1]
            assert float(words[-1]) > 0.01            # heave RMS, m: a real sea
            if len(out) == 2:
                assert out[1][out[1].index("trace_fnv") + 1] == runs[label, n]
    for n in (100, 37):
        assert runs["sse2", n] == runs["scalar", n]
    assert runs["sse2", 100] != runs["sse2", 37]
