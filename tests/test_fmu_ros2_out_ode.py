"""The ROS2 FMU's one model evaluation per communication point (build_fmu/codegen.py
`out_ode_function`, fmu_src/sk_instance.c `rhs_first_cb`): the outputs after a doStep and the
next step's first stage, both at (t_{n+1}, x_{n+1}), come from one evaluation of skm_out_ode
(outputs and derivatives together), so a 0.05 s step costs 1 out_ode + 1 ode (+ W every
w_max_age steps) instead of 2 ode + 1 out.

Checked on the generated sources of the 11-station nonlinear model (tests/nonlinear_helpers.py,
model.info["integrator"] = "ros2", and model.info["w_max_age"] = 50: the per-model age of
ROS2's W, sk_model.w_max_age) driven by a C harness through the FMI 2 API under
ASan + UBSan: states and outputs bit for bit the same whether the outputs are read after
every step or not, and when the cache is defeated (an input set to another value and back before
every step: the first stage then evaluates out_ode itself; setting an input to the value it
has is a no-op and keeps the cache); the evaluation counts of the statistics
logged at fmi2Terminate; Model Exchange derivatives and outputs equal to the Python model's;
skm_out_ode's values equal to those of ode and out; w_max_age from model.info into model_data.c
(default 20) and into the Python simulator's ROS2.
"""

from __future__ import annotations

import dataclasses
import re
import shutil
import subprocess

import casadi as ca
import numpy as np
import pytest
from nonlinear_helpers import shallow_wigley

from build_fmu.codegen import generate_model_data, has_out_ode, out_ode_function
from build_fmu.variables import build_table
from seakeep_model.errors import SeakeepError
from seakeep_model.motion.timedomain import (
    ROS2_W_MAX_AGE,
    InputBuilder,
    model_integrator,
    model_w_max_age,
    regular_wave,
    simulate,
)

N_STEPS, DT = 200, 0.05
W_AGE = 50   # the harness model's info["w_max_age"] (not the default 20)
WAVE = (1.0, 0.75, 180.0)   # amplitude m, omega rad/s, heading deg: lambda = 110 m ~ L
SPEED = 5.0

HARNESS = r"""
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "sk_model.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    (void)env; (void)name; (void)category;
    if (strncmp(message, "integrator ", 11) == 0 || status >= fmi2Error)
        printf("LOG %s\n", message);
}

static const fmi2CallbackFunctions CALLBACKS = {logger, calloc, free, NULL, NULL};

static fmi2ValueReference vr_of(const char *name)
{
    int k;
    for (k = 0; k < SK_MODEL.nvars; k++)
        if (strcmp(SK_MODEL.vars[k].name, name) == 0) return SK_MODEL.vars[k].vr;
    fprintf(stderr, "no variable %s\n", name);
    exit(2);
}

/* every Real output and state, name=value with the value an exact hexadecimal double */
static void print_values(fmi2Component c, const char *tag)
{
    int k;
    printf("%s", tag);
    for (k = 0; k < SK_MODEL.nvars; k++) {
        const sk_var *v = &SK_MODEL.vars[k];
        fmi2Real y;
        if (v->type != SK_T_REAL || !(v->causality == SK_C_OUTPUT || v->local == SK_L_STATE))
            continue;
        if (fmi2GetReal(c, &v->vr, 1, &y) != fmi2OK) exit(3);
        printf(" %s=%a", v->name, y);
    }
    printf("\n");
}

static fmi2Component start(fmi2Type type, int sea, double amp, double omega, double heading,
                           double speed)
{
    fmi2Component c = fmi2Instantiate("h", type, SK_MODEL.token, "", &CALLBACKS, fmi2False,
                                      fmi2True);
    fmi2ValueReference vr[4];
    fmi2Real val[4];
    if (!c) exit(2);
    fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    fmi2EnterInitializationMode(c);
    vr[0] = vr_of("wave.amplitude"); vr[1] = vr_of("wave.omega"); vr[2] = vr_of("wave.heading");
    vr[3] = vr_of("ship.speed");
    val[0] = amp; val[1] = omega; val[2] = heading; val[3] = speed;
    if (fmi2SetReal(c, vr, 4, val) != fmi2OK) exit(2);
    if (sea) {   /* JONSWAP Hs 3 m, Tp 9 s from 150 deg, 30 components */
        fmi2ValueReference ivr[3], rvr[3];
        fmi2Integer ival[3] = {1, 30, 7};
        fmi2Real rval[3] = {3.0, 9.0, 150.0};
        ivr[0] = vr_of("sea.spectrum"); ivr[1] = vr_of("sea.components");
        ivr[2] = vr_of("sea.seed");
        rvr[0] = vr_of("sea.Hs"); rvr[1] = vr_of("sea.Tp"); rvr[2] = vr_of("sea.direction");
        if (fmi2SetInteger(c, ivr, 3, ival) != fmi2OK || fmi2SetReal(c, rvr, 3, rval) != fmi2OK)
            exit(2);
    }
    if (fmi2ExitInitializationMode(c) != fmi2OK) exit(2);
    return c;
}

/* usage: harness cs SEA MODE N STEP AMP OMEGA HEADING SPEED
 *   MODE 0: doStep only; 1: read every output after each doStep; 2: also set wave.amplitude
 *   to amp + 1 and back to amp before each doStep (invalidates the cached point); 3: set it
 *   to its own value (a no-op) before each doStep
 * prints the final values, then the statistics at fmi2Terminate
 *        harness me T AMP OMEGA HEADING SPEED X0 ... X(nx-1)
 * prints the derivatives then every output and state (derivatives asked first), and the
 * same with the outputs asked first */
int main(int argc, char **argv)
{
    if (argc == 10 && strcmp(argv[1], "cs") == 0) {
        int sea = atoi(argv[2]), mode = atoi(argv[3]), k;
        long n = atol(argv[4]), i;
        double h = atof(argv[5]), amp = atof(argv[6]);
        fmi2Component c = start(fmi2CoSimulation, sea, amp, atof(argv[7]), atof(argv[8]),
                                atof(argv[9]));
        fmi2ValueReference avr = vr_of("wave.amplitude");
        double other = amp + 1.0;
        for (i = 0; i < n; i++) {
            if (mode == 2 && fmi2SetReal(c, &avr, 1, &other) != fmi2OK) return 3;
            if (mode >= 2 && fmi2SetReal(c, &avr, 1, &amp) != fmi2OK) return 3;
            if (fmi2DoStep(c, (double)i * h, h, fmi2True) != fmi2OK) return 4;
            if (mode >= 1)
                for (k = 0; k < SK_MODEL.nvars; k++) {
                    fmi2Real y;
                    if (SK_MODEL.vars[k].causality != SK_C_OUTPUT
                        || SK_MODEL.vars[k].type != SK_T_REAL) continue;
                    if (fmi2GetReal(c, &SK_MODEL.vars[k].vr, 1, &y) != fmi2OK) return 5;
                }
        }
        print_values(c, "VALUES");
        fmi2Terminate(c);
        fmi2FreeInstance(c);
        return 0;
    }
    if (argc >= 7 && strcmp(argv[1], "me") == 0) {
        double t = atof(argv[2]), x[64], dx[64];
        size_t nx = (size_t)SK_MODEL.nx, k;
        int order;
        fmi2Component c = start(fmi2ModelExchange, 0, atof(argv[3]), atof(argv[4]),
                                atof(argv[5]), atof(argv[6]));
        if ((size_t)argc != 7 + nx || nx > 64) return 2;
        for (k = 0; k < nx; k++) x[k] = atof(argv[7 + k]);
        if (fmi2EnterContinuousTimeMode(c) != fmi2OK) return 3;
        for (order = 0; order < 2; order++) {
            if (fmi2SetTime(c, t) != fmi2OK || fmi2SetContinuousStates(c, x, nx) != fmi2OK)
                return 3;
            if (order == 1) print_values(c, "VALUES");
            if (fmi2GetDerivatives(c, dx, nx) != fmi2OK) return 4;
            printf("DERIVATIVES");
            for (k = 0; k < nx; k++) printf(" %a", dx[k]);
            printf("\n");
            if (order == 0) print_values(c, "VALUES");
        }
        fmi2Terminate(c);
        fmi2FreeInstance(c);
        return 0;
    }
    return 2;
}
"""


@pytest.fixture(scope="module")
def model():
    from seakeep_model.hull import loads_hull
    from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear_model

    nl = build_nonlinear_model(loads_hull(shallow_wigley(11)),
                               NonlinearOptions(sections_method="lewis", n_coarse=10))
    sm = getattr(nl, "model", nl)
    # ROS2 here (the nonlinear model's own is LAM3, whose one evaluation a step is the same
    # out_ode at the communication point: tests/test_integrator_lam3.py)
    sm = dataclasses.replace(sm, info={**sm.info, "integrator": "ros2"})
    assert model_integrator(sm) == "ros2"
    return sm


@pytest.fixture(scope="module")
def harness(model, tmp_path_factory):
    """The harness linked with the model's generated FMI 2 sources: the generated files
    plain (-O0, no sanitizers: 5.8 MB of CasADi code, 9 s to compile, 110 s at -O1), the
    hand-written ones and the harness under ASan + UBSan with -Wall -Wextra -Werror."""
    from build_fmu.build import generate_sources

    cc = shutil.which("gcc")
    if cc is None:
        pytest.skip("needs gcc")
    d = tmp_path_factory.mktemp("outode")
    aged = dataclasses.replace(model, info={**model.info, "w_max_age": W_AGE})
    _, sources, defines, _ = generate_sources(aged, d, 2, "outode", DT)
    (d / "harness.c").write_text(HARNESS)
    generated = ("model_data.c", "skm_casadi.c")
    objects = []
    for f in generated:
        obj = d / (f + ".o")
        subprocess.run([cc, "-std=c99", "-O0", "-w", "-c", str(d / f), "-o", str(obj)],
                       check=True, capture_output=True)
        objects.append(str(obj))
    exe = d / "harness"
    res = subprocess.run([cc, "-std=c99", "-g", "-O1", "-Wall", "-Wextra", "-Werror",
                          "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
                          *[f"-D{x}" for x in defines], "-I", str(d), str(d / "harness.c"),
                          *[str(d / f) for f in sources if f not in generated], *objects,
                          "-o", str(exe), "-lm"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr

    def run(*args) -> tuple[list[str], dict[str, int]]:
        out = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                             timeout=120)
        assert out.returncode == 0, out.stdout + out.stderr
        assert "runtime error" not in out.stderr, out.stderr
        lines = out.stdout.splitlines()
        stats = [s for s in lines if s.startswith("LOG integrator ")]
        counts = {}
        if stats:
            counts = {k: int(v) for v, k in re.findall(
                r"(\d+) (steps|right-hand sides|Jacobians|factorisations|wave fills|out_ode|"
                r"ode|out|first stages)", stats[0])}
        return lines, counts

    return run


def _values(lines: list[str], tag: str = "VALUES") -> list:
    """The harness's lines starting with tag: {name: value} (VALUES) or [values]."""
    rows = [s.split()[1:] for s in lines if s.startswith(tag)]
    if tag != "VALUES":
        return [[float.fromhex(v) for v in r] for r in rows]
    return [{k: float.fromhex(v) for k, v in (w.split("=") for w in r)} for r in rows]


def test_out_ode_is_out_and_ode_in_one_function(model):
    """skm_out_ode(x, u, p) gives exactly (bit for bit) out's outputs and ode's derivatives at
    random states in a regular wave (the same SX operations, shared), and costs about out
    alone: under 1.1 times out's operations (measured 1747 against 1740), where out + ode
    would be 1.8 times."""
    assert has_out_ode(model)
    f = out_ode_function(model)
    build = InputBuilder(model, inputs=dict(zip(("wave.amplitude", "wave.omega",
                                                 "wave.heading"), WAVE, strict=True)),
                         speed=SPEED)
    p = model.defaults("parameters")
    rng = np.random.default_rng(3)
    scale = np.array([0.5, 0.05, 0.1, 0.5, 0.05, 0.1, 1.0])[:model.nx]
    for t in rng.uniform(0.0, 30.0, 4):
        x = rng.normal(size=model.nx) * scale
        u = build(t)[0]
        y, dx = (np.asarray(v).ravel() for v in f(x, u, p))
        assert np.array_equal(y, np.asarray(model.out(x, u, p)).ravel())
        assert np.array_equal(dx, np.asarray(model.ode(x, u, p)).ravel())
    sx = [ca.SX.sym(n, model.out.size1_in(i)) for i, n in enumerate("xup")]
    n_out = ca.Function("o", sx, [model.out(*sx)], {"cse": True}).n_instructions()
    n_ode = ca.Function("d", sx, [model.ode(*sx)], {"cse": True}).n_instructions()
    assert f.n_instructions() < 1.1 * n_out < n_out + n_ode


@pytest.mark.parametrize("sea", [0, 1], ids=["regular", "irregular"])
def test_results_do_not_depend_on_reading_outputs_and_counts(harness, sea):
    """200 steps of 0.05 s (= solver.max_step) at 5 m/s in a regular head wave or a JONSWAP
    sea: every output and state at the end bit for bit the same with and without reading every
    output after each step; per step exactly 1 out_ode and 1 ode evaluation (plus the
    start's out_ode at fmi2ExitInitializationMode), every first stage from the cache, no
    evaluation of out alone, 2 right-hand sides, a Jacobian every W_AGE = 50 steps (the
    model's w_max_age: at steps 0, 50, 100, 150), one wave fill per step plus the start's."""
    base, st = harness("cs", sea, 0, N_STEPS, DT, *WAVE, SPEED)
    read, st_read = harness("cs", sea, 1, N_STEPS, DT, *WAVE, SPEED)
    v0, v1 = _values(base), _values(read)
    assert len(v0) == 1 and v0 == v1
    assert st == st_read
    n = N_STEPS
    assert st["steps"] == n and st["right-hand sides"] == 2 * n
    assert st["out_ode"] == n + 1 and st["ode"] == n and st["out"] == 0
    assert st["first stages"] == n
    assert st["Jacobians"] == -(-n // W_AGE) == 4
    assert st["wave fills"] == n + 1
    assert abs(v0[0]["motion.heave"]) > 1e-3   # a real motion (heave amplitude ~0.5 m)


def test_defeated_cache_gives_the_same_bits(harness):
    """wave.amplitude set to another value and back before every step invalidates the point
    (as any change does): every first stage evaluates out_ode itself (2 out_ode per step, none
    from the cache) and the run is bit for bit that of the cached path (regular wave: its fill
    is the same whether kept or recomputed). Set to the value it has (importers set every
    input every step), it is a no-op: the cache serves every first stage."""
    base, st0 = harness("cs", 0, 0, N_STEPS, DT, *WAVE, SPEED)
    defeated, st = harness("cs", 0, 2, N_STEPS, DT, *WAVE, SPEED)
    assert _values(defeated) == _values(base)
    assert st["out_ode"] == 2 * N_STEPS + 1 and st["first stages"] == 0
    assert st["ode"] == N_STEPS
    same, st3 = harness("cs", 0, 3, N_STEPS, DT, *WAVE, SPEED)
    assert _values(same) == _values(base)
    assert st3 == st0


def test_model_exchange_derivatives_and_outputs_equal_the_python_model(harness, model):
    """Model Exchange at t = 3.7 s and a moving state: fmi2GetDerivatives and the outputs the
    same bits whether the derivatives or the outputs are asked first (one out_ode serves both),
    and equal to the Python model's ode and out at the same inputs to 1e-12 relative (the
    C and Python station seas and CasADi's C and virtual-machine arithmetic differ by
    rounding)."""
    t = 3.7
    x = np.array([0.3, 0.02, 0.05, -0.4, 0.01, 0.02, 0.0])[:model.nx]
    lines, _ = harness("me", t, *WAVE, SPEED, *(repr(float(v)) for v in x))
    d = _values(lines, "DERIVATIVES")
    v = _values(lines)
    assert len(d) == 2 and d[0] == d[1] and len(v) == 2 and v[0] == v[1]
    build = InputBuilder(model, inputs=dict(zip(("wave.amplitude", "wave.omega",
                                                 "wave.heading"), WAVE, strict=True)),
                         speed=SPEED)
    u, p = build(t)[0], model.defaults("parameters")
    dx = np.asarray(model.ode(x, u, p)).ravel()
    np.testing.assert_allclose(d[0], dx, rtol=1e-12, atol=1e-12 * np.max(np.abs(dx)))
    y = np.asarray(model.out(x, u, p)).ravel()
    y_fmu = np.array([v[0][o.name] for o in model.outputs])
    np.testing.assert_allclose(y_fmu, y, rtol=1e-12, atol=1e-12 * np.max(np.abs(y)))


def test_w_max_age_from_the_model_info(model):
    """model.info["w_max_age"]: default 20 (ROS2_W_MAX_AGE) when absent, written into
    sk_model.w_max_age; anything but an integer >= 1 is a SeakeepError naming the key. The
    Python ROS2 takes it too: with w_max_age 400 its heave differs from that of 20 (a W of
    another state), by far less than the method's own error (5e-4 of the amplitude against
    Radau at 0.05 s, bench/nonlinear_integrators.py): below 1e-4 of the amplitude."""
    info = {k: v for k, v in model.info.items() if k != "w_max_age"}
    plain = dataclasses.replace(model, info=info)
    assert model_w_max_age(plain) == ROS2_W_MAX_AGE == 20
    table = build_table(plain, max_step=DT)
    assert ".w_max_age = 20,\n" in generate_model_data(plain, table, "m", "T", 1e9, 9.81)
    aged = dataclasses.replace(model, info={**info, "w_max_age": 400})
    assert ".w_max_age = 400,\n" in generate_model_data(aged, table, "m", "T", 1e9, 9.81)
    for bad in (0, 2.5, "20", True):
        with pytest.raises(SeakeepError, match="w_max_age"):
            model_w_max_age(dataclasses.replace(model, info={**info, "w_max_age": bad}))
    kw = dict(waves=regular_wave(*WAVE), speed=SPEED)
    h20 = simulate(plain, 20.0, DT, **kw)["motion.heave"].values
    h400 = simulate(aged, 20.0, DT, **kw)["motion.heave"].values
    amp = np.max(np.abs(h20))
    assert 0.0 < np.max(np.abs(h400 - h20)) < 1e-4 * amp
