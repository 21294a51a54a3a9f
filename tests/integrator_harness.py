"""Shared by the tests that drive fmu_src/sk_integrator.c from a small C harness (no tests
here): compile the harness with the integrator, C99, warnings as errors, ASan and UBSan; and
their test problem, in C (PROBLEM_C: rhs and jac callbacks, globals problem, wmode, LAMBDA)
and in Python (f_problem, jac_problem, its exact solution `exact`):
problem 0, n = 3: y0' = -y1 r^2, y1' = y0 r^2 (r^2 = y0^2 + y1^2: a nonlinear rotation,
exact cos t, sin t from (1, 0)), y2' = -y2^2 + g^2 + cos 2t (g = 1 + sin(2t)/2, exact g from
1); problem 1, n = 1: y' = LAMBDA y. wmode 0: the exact Jacobian, 1: zero."""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

FMU_SRC = Path(__file__).resolve().parents[1] / "fmu_src"

PROBLEM_C = r"""
/* problem 0: the module's test problem (n = 3); 1: y' = LAMBDA y (n = 1), LAMBDA h = -1e4 */
static int problem, wmode;
static double LAMBDA;

static int rhs(void *ctx, double t, const double *y, double *f)
{
    (void)ctx;
    if (problem == 1) { f[0] = LAMBDA * y[0]; return 0; }
    {
        double r2 = y[0] * y[0] + y[1] * y[1], g = 1.0 + 0.5 * sin(2.0 * t);
        f[0] = -y[1] * r2;
        f[1] = y[0] * r2;
        f[2] = -y[2] * y[2] + g * g + cos(2.0 * t);
    }
    return 0;
}

/* wmode 0: the exact Jacobian; 1: zero */
static int jac(void *ctx, double t, const double *y, double *J)
{
    (void)ctx; (void)t;
    if (problem == 1) { J[0] = wmode ? 0.0 : LAMBDA; return 0; }
    memset(J, 0, 9 * sizeof(double));
    if (wmode) return 0;
    J[0] = -2.0 * y[0] * y[1];  J[1] = -(y[0] * y[0] + 3.0 * y[1] * y[1]);
    J[3] = 3.0 * y[0] * y[0] + y[1] * y[1];  J[4] = 2.0 * y[0] * y[1];
    J[8] = -2.0 * y[2];
    return 0;
}

"""


def harness_source(step: str, reset: str, lambda_h: float) -> str:
    """The C source of a harness driving `step` (sk_ros2_step or sk_lam3_step) on the test
    problem, `reset` (sk_sdirk_invalidate or sk_sdirk_forget_history) before every
    RESET_EVERY-th step, LAMBDA = lambda_h / h:
    usage: harness PROBLEM WMODE MAXAGE H STEPS [RESET_EVERY [HALF_H_EVERY [GAMMA]]]
    (HALF_H_EVERY > 0: h / 2 every other HALF_H_EVERY steps; < 0: h (1 + 4e-16), an ulp
    off; GAMMA: ROS2's gamma); prints the final state, then steps rhs jac lu starts."""
    return r"""
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sk_integrator.h"
""" + PROBLEM_C + r"""
int main(int argc, char **argv)
{
    sk_sdirk s;
    double y[3] = {1.0, 0.0, 1.0}, t = 0.0, h;
    int n, steps, i, reset = 0, alt = 0, rc;
    if (argc < 6) return 2;
    problem = atoi(argv[1]); wmode = atoi(argv[2]);
    h = atof(argv[4]); steps = atoi(argv[5]);
    if (argc > 6) reset = atoi(argv[6]);
    if (argc > 7) alt = atoi(argv[7]);
    LAMBDA = """ + repr(float(lambda_h)) + r""" / h;
    n = problem == 1 ? 1 : 3;
    if (sk_sdirk_init(&s, n)) return 2;
    s.w_max_age = atoi(argv[3]);
    if (argc > 8) s.ros2_gamma = atof(argv[8]);
    for (i = 0; i < steps; i++) {
        double hi = (alt > 0 && (i / alt) % 2) ? 0.5 * h
                  : (alt < 0 && (i / -alt) % 2) ? h * (1.0 + 4e-16) : h;
        if (reset && i % reset == reset - 1) """ + reset + r"""(&s);
        rc = """ + step + r"""(&s, rhs, rhs, jac, NULL, t, hi, t + hi, y);
        if (rc) { printf("rc %d\n", rc); return 3; }
        t += hi;
    }
    for (i = 0; i < n; i++) printf("%.17g ", y[i]);
    printf("%ld %ld %ld %ld %ld\n", s.n_steps, s.n_rhs, s.n_jac, s.n_lu, s.n_start);
    sk_sdirk_free(&s);
    return 0;
}
"""


def harness_runner(exe: Path):
    """run(problem, wmode, max_age, h, steps, *extra) -> (final state, {steps, rhs, jac, lu,
    starts}) of the compiled harness_source executable."""
    def run(problem: int, wmode: int, max_age: int, h: float, steps: int, *extra):
        out = subprocess.run([str(exe), str(problem), str(wmode), str(max_age), repr(h),
                              str(steps), *map(str, extra)],
                             capture_output=True, text=True, timeout=60)
        assert out.returncode == 0, out.stdout + out.stderr
        w = out.stdout.split()
        n = 1 if problem == 1 else 3
        return np.array([float(v) for v in w[:n]]), dict(zip(
            ("steps", "rhs", "jac", "lu", "starts"), (int(v) for v in w[n:]), strict=True))

    return run


def exact(t: float) -> np.ndarray:
    return np.array([math.cos(t), math.sin(t), 1.0 + 0.5 * math.sin(2.0 * t)])


def f_problem(t: float, y: np.ndarray) -> np.ndarray:
    r2 = y[0] ** 2 + y[1] ** 2
    g = 1.0 + 0.5 * math.sin(2.0 * t)
    return np.array([-y[1] * r2, y[0] * r2, -y[2] * y[2] + g * g + math.cos(2.0 * t)])


def jac_problem(y: np.ndarray) -> np.ndarray:
    return np.array([[-2.0 * y[0] * y[1], -(y[0] ** 2 + 3.0 * y[1] ** 2), 0.0],
                     [3.0 * y[0] ** 2 + y[1] ** 2, 2.0 * y[0] * y[1], 0.0],
                     [0.0, 0.0, -2.0 * y[2]]])


def compile_integrator_harness(directory: Path, source: str) -> Path:
    """The executable of harness C `source` linked with sk_integrator.c (skips without gcc;
    the compiler's errors fail the test)."""
    if shutil.which("gcc") is None:
        pytest.skip("needs gcc")
    (directory / "harness.c").write_text(source)
    exe = directory / "harness"
    res = subprocess.run(["gcc", "-std=c99", "-O1", "-Wall", "-Wextra", "-Werror", "-g",
                          "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                          "-I", str(FMU_SRC), str(directory / "harness.c"),
                          str(FMU_SRC / "sk_integrator.c"), "-o", str(exe), "-lm"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return exe
