"""C code of one model: the CasADi functions (skm_casadi.c/.h) and the model data
(model_data.c: dimensions, the variable table, the excitation table, the runtime roles, and
SK_JACOBIANS: the dense Jacobians of xdot and y w.r.t. x, u and p for the directional and
adjoint derivatives, fmu_src/sk_derivatives.h).

Numbers are written as C99 hexadecimal floating constants, so the FMU holds exactly the
doubles of the Python model."""

from __future__ import annotations

import hashlib
import math
import uuid
from pathlib import Path

import casadi as ca
import numpy as np

from build_fmu.variables import ROLES, VariableTable
from seakeep_model.motion.timedomain import model_integrator, model_w_max_age

# sk_model.integrator (fmu_src/sk_model.h) of each model.info["integrator"]
_INTEGRATOR_C = {"sdirk2": "SK_INT_SDIRK2", "ros2": "SK_INT_ROS2", "lam3": "SK_INT_LAM3"}

PREFIX = "skm_"
FUNCTIONS = ("ode", "ode_jac_x", "out")
# the Jacobian blocks of fmu_src/sk_derivatives.h, in the order of sk_jacobians
JACOBIANS = ("ode_jac_x", "ode_jac_u", "ode_jac_p", "out_jac_x", "out_jac_u", "out_jac_p")
_CAUSALITY = {"parameter": "SK_C_PARAMETER", "input": "SK_C_INPUT", "output": "SK_C_OUTPUT",
              "local": "SK_C_LOCAL"}
_VARIABILITY = {"continuous": "SK_V_CONTINUOUS", "fixed": "SK_V_FIXED",
                "tunable": "SK_V_TUNABLE", "discrete": "SK_V_DISCRETE"}
_TYPE = {"Real": "SK_T_REAL", "Integer": "SK_T_INTEGER", "Boolean": "SK_T_BOOLEAN"}
_LOCAL = {"": "SK_L_NONE", "state": "SK_L_STATE", "derivative": "SK_L_DERIVATIVE",
          "internal": "SK_L_INTERNAL"}


def _functions(model) -> tuple[str, ...]:
    """Names of the model functions generated as C."""
    return tuple(dict.fromkeys(FUNCTIONS + (JACOBIANS if provides_derivatives(model) else ())))


def c_double(x: float) -> str:
    """An exact C99 literal of x (HUGE_VAL for infinities)."""
    x = float(x)
    if math.isinf(x):
        return "HUGE_VAL" if x > 0 else "-HUGE_VAL"
    if x == 0.0:
        return "-0.0" if math.copysign(1.0, x) < 0 else "0.0"
    return x.hex()


def c_string(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _array(name: str, values, ctype: str = "double") -> str:
    vals = list(values)
    if not vals:
        vals = [0]
    fmt = c_double if ctype == "double" else str
    body = ",\n    ".join(", ".join(fmt(v) for v in vals[i:i + 6]) for i in range(0, len(vals), 6))
    return f"static const {ctype} {name}[{len(vals)}] = {{\n    {body}\n}};\n"


def _expression(model, name: str, x, u, p):
    """The symbolic output of model function `name` at (x, u, p): the model's own function
    where it has one, else (ode_jac_p, out_jac_p) the CasADi Jacobian of ode/out w.r.t. p."""
    f = getattr(model, name, None)
    if f is not None:
        return f(x, u, p)
    base, wrt = name.split("_jac_")
    return ca.jacobian(getattr(model, base)(x, u, p), {"x": x, "u": u, "p": p}[wrt])


# Directional derivatives are generated only where the Jacobians are cheap: the linear
# model's ode_jac_u + out_jac_x + out_jac_u are ~1e4 instructions, the nonlinear model's
# (instantaneous wetted sections) ~4e5, which would triple its code (7 -> 19 MB of C) and its
# build time. Such an FMU says providesDirectionalDerivative="false".
DERIVATIVE_INSTRUCTION_LIMIT = 60_000


def instruction_cost(f) -> int:
    """Operations of one evaluation of CasADi Function f, the functions it calls included
    (n_instructions counts a call node as one: the nonlinear model calls its strip function
    once per station, station.py)."""
    if not (f.is_a("SXFunction") or f.is_a("MXFunction")):
        return 1   # an interpolant's lookup or another leaf: counted as one operation
    n = int(f.n_instructions())
    names = list(f.get_function()) if f.is_a("SXFunction") else []
    if names:
        text = str(f.instructions_sx())
        for name in names:
            calls = text.count(f"={name}(")
            if calls:
                n += calls * instruction_cost(f.get_function(name))
    return n


def provides_derivatives(model) -> bool:
    """Whether the FMU of `model` gets the directional/adjoint derivatives (SX functions whose
    Jacobians w.r.t. u and of the outputs w.r.t. x, u are below the instruction limit, the
    functions they call included)."""
    names = ("ode", "ode_jac_u", "out_jac_x", "out_jac_u")
    funcs = [getattr(model, n, None) for n in names]
    if any(f is None or not f.is_a("SXFunction") for f in funcs):
        return False
    total = 0
    for f in funcs[1:]:
        total += instruction_cost(f)
        if total > DERIVATIVE_INSTRUCTION_LIMIT:
            return False
    return True


def affine_zero_parameters(model) -> tuple[int, ...] | None:
    """When the model is affine in the state: the indices i of the parameters p[i] that must
    be 0 for it (the linear model's quadratic roll damping), () if it always is, None if
    never. Affine means ode_jac_x independent of x and of every input but ship.speed (whose
    changes make the FMU refresh its Newton matrix, as parameter changes do), so that one
    Newton iteration with the matrix of the step is exact (fmu_src/sk_integrator.c).

    Exact and structural, on the SX expression: casadi.depends_on after substituting 0 for
    the parameters of the set, which CasADi simplifies away (0 * a -> 0). The set is minimal:
    from every parameter the Jacobian depends on, each is dropped if the rest still suffice.
    Non-SX (MX) Jacobians are never taken as affine."""
    f = getattr(model, "ode_jac_x", None)
    if f is None or not f.is_a("SXFunction"):
        return None
    x, u, p = (ca.SX.sym(n, f.size1_in(i)) for i, n in enumerate("xup"))
    jac = f(x, u, p)
    names = [v.name for v in model.inputs]
    if any(names[i] != "ship.speed" and ca.depends_on(jac, u[i]) for i in range(u.numel())):
        return None

    def free_of_x(zero: list[int]) -> bool:
        if not zero:
            return not ca.depends_on(jac, x)
        sub = ca.substitute(jac, ca.vertcat(*[p[i] for i in zero]), ca.DM.zeros(len(zero)))
        return not ca.depends_on(sub, x)

    zero = [i for i in range(p.numel()) if ca.depends_on(jac, p[i])]
    if not free_of_x(zero):
        return None
    for i in list(zero):
        if free_of_x([k for k in zero if k != i]):
            zero.remove(i)
    return tuple(zero)


def event_rows(model) -> tuple[list[str], list, list]:
    """(flag output names, ungated PeakRules, gated PeakRules) of the model's event counters
    and peaks (seakeep_model.motion.nonlinear.events), in the order of the rows of
    skm_events (flags, then the ungated peak quantities) and skm_events_gated."""
    from seakeep_model.motion.nonlinear.events import applicable_peaks, flag_outputs

    names = [v.name for v in model.outputs]
    flags = flag_outputs(names)
    if not flags:
        return [], [], []
    peaks = applicable_peaks(names, model.info)
    return flags, [r for r in peaks if r.gate is None], [r for r in peaks if r.gate is not None]


def event_functions(model) -> list:
    """skm_events(x, u, p) -> [flags | ungated peak quantities] and skm_events_gated (the
    gated ones; only if there are any), for fmu_src/sk_events.c: the rows of the model's
    output expression those need, and nothing else (an SX graph keeps only what they depend
    on: ~100 operations for the nonlinear model's flags, keel immersion, immersion rate and
    bow motion, against ~2e4 for its ode; the keel pressure needs the accelerations, i.e. the
    whole ode, hence gated). [] for a model without event flags."""
    from seakeep_model.motion.nonlinear.events import peak_quantity

    flags, ungated, gated = event_rows(model)
    if not flags:
        return []
    f = model.out
    sym = ca.SX if f.is_a("SXFunction") else ca.MX
    x, u, p = (sym.sym(n, f.size1_in(i)) for i, n in enumerate("xup"))
    y = f(x, u, p)
    idx = {v.name: k for k, v in enumerate(model.outputs)}
    opts = {"cse": True} if sym is ca.SX else {}
    rows_e = [y[idx[n]] for n in flags] + [peak_quantity(r, y[idx[r.source]], model.info)
                                           for r in ungated]
    out = [("events", rows_e)]
    if gated:
        out.append(("events_gated", [peak_quantity(r, y[idx[r.source]], model.info)
                                     for r in gated]))
    funcs = []
    for name, rows in out:
        w = ca.Function(PREFIX + name, [x, u, p], [ca.densify(ca.vertcat(*rows))],
                        ["x", "u", "p"], ["r"], opts)
        if sym is ca.MX:
            try:
                w = w.expand()
            except RuntimeError:
                pass
        funcs.append(w)
    return funcs


def events_y_function(model):
    """skm_events_y(y) -> the rows of skm_events then those of skm_events_gated, from the
    outputs y (the same expressions of the same outputs; sk_model.events_y), for the out_ode
    models, whose Co-Simulation samples the events from the outputs it computes at the
    communication point anyway; None without event flags or out_ode."""
    from seakeep_model.motion.nonlinear.events import peak_quantity

    flags, ungated, gated = event_rows(model)
    if not flags or not has_out_ode(model):
        return None
    idx = {v.name: k for k, v in enumerate(model.outputs)}
    y = ca.SX.sym("y", len(model.outputs))
    rows = [y[idx[n]] for n in flags] + [peak_quantity(r, y[idx[r.source]], model.info)
                                         for r in ungated + gated]
    return ca.Function(PREFIX + "events_y", [y], [ca.densify(ca.vertcat(*rows))], ["y"], ["r"])


def has_out_ode(model) -> bool:
    """Whether the FMU of `model` gets skm_out_ode (`out_ode_function`): the ROS2 and LAM3
    models (their step's first evaluation is at the communication point)."""
    return model_integrator(model) in ("ros2", "lam3")


def has_out_ode_zero(model) -> bool:
    """Whether the FMU of `model` gets skm_out_ode_zero: an out_ode model with a
    `ZeroInputVariant` (the nonlinear model with the sea's bases)."""
    return has_out_ode(model) and getattr(model, "zero_input_variant", None) is not None


def out_ode_function(model, variant: bool = False):
    """skm_out_ode(x, u, p) -> (y, xdot): the outputs and the derivatives in one function, with
    common-subexpression elimination across both (SX), so it costs about what out alone does
    when the outputs hold the accelerations (the nonlinear model: 1747 operations against 1740
    for out and 1444 for ode at 11 stations). The same operations as out and ode, so the same
    values bit for bit. The FMU evaluates it for the outputs at a communication point and for
    the next ROS2 step's first stage at that point (fmu_src/sk_instance.c, rhs_first_cb).
    variant: skm_out_ode_zero, the same of model.zero_input_variant (its ode and out, for its
    input = 0: the runtime evaluates it instead while that input is 0)."""
    f, g = model.out, model.ode
    if variant:
        f, g = model.zero_input_variant.out, model.zero_input_variant.ode
    sym = ca.SX if f.is_a("SXFunction") and g.is_a("SXFunction") else ca.MX
    x, u, p = (sym.sym(n, f.size1_in(i)) for i, n in enumerate("xup"))
    opts = {"cse": True} if sym is ca.SX else {}
    w = ca.Function(PREFIX + ("out_ode_zero" if variant else "out_ode"), [x, u, p],
                    [ca.densify(f(x, u, p)), ca.densify(g(x, u, p))],
                    ["x", "u", "p"], ["y", "xdot"], opts)
    if sym is ca.MX:
        try:
            w = w.expand()
        except RuntimeError:  # not expandable (e.g. external calls): keep the MX code
            pass
    return w


def generate_casadi(model, directory: Path) -> None:
    """skm_casadi.c/.h with skm_ode, skm_out and the Jacobians skm_ode_jac_x/u/p,
    skm_out_jac_x/u/p (dense outputs), and for ROS2 and LAM3 models skm_out_ode (and
    skm_out_ode_zero with a zero-input variant). SX functions are re-built with
    common-subexpression elimination (identical operations, so identical results, ~30 % less
    code); other functions are wrapped as MX and expanded if possible."""
    gen = ca.CodeGenerator("skm_casadi.c", {"with_header": True, "prefix": PREFIX,
                                            "with_export": False, "casadi_int": "long long int",
                                            "casadi_real": "double"})
    for name in _functions(model):
        f = model.ode if name.startswith("ode") else model.out
        sym = ca.SX if f.is_a("SXFunction") else ca.MX
        x, u, p = (sym.sym(n, f.size1_in(i)) for i, n in enumerate("xup"))
        opts = {"cse": True} if sym is ca.SX else {}
        w = ca.Function(PREFIX + name, [x, u, p], [ca.densify(_expression(model, name, x, u, p))],
                        ["x", "u", "p"], ["r"], opts)
        if sym is ca.MX:
            try:
                w = w.expand()
            except RuntimeError:  # not expandable (e.g. external calls): keep the MX code
                pass
        gen.add(w)
    for w in event_functions(model):
        gen.add(w)
    if events_y_function(model) is not None:
        gen.add(events_y_function(model))
    if has_out_ode(model):
        gen.add(out_ode_function(model))
    if has_out_ode_zero(model):
        gen.add(out_ode_function(model, variant=True))
    cwd = Path.cwd()
    try:
        import os
        os.chdir(directory)
        gen.generate()
    finally:
        os.chdir(cwd)


def model_token(model_data_c: str, casadi_c: str) -> str:
    """A deterministic GUID / instantiationToken of the generated code."""
    digest = hashlib.sha256((model_data_c + casadi_c).encode()).hexdigest()
    return "{" + str(uuid.UUID(digest[:32])) + "}"


def generate_model_data(model, table: VariableTable, model_name: str, token: str,
                        depth: float, g: float) -> str:
    """The text of model_data.c."""
    exc = model.excitation
    rao = np.asarray(exc.rao, dtype=complex)
    omega = np.asarray(exc.omega, dtype=float)
    heading = np.asarray(exc.heading_deg, dtype=float)
    speed = np.asarray(exc.speed, dtype=float)
    if rao.shape != (len(speed), len(heading), len(omega), 6):
        raise ValueError(f"excitation table shape {rao.shape}")
    lines = [
        "/* model_data.c -- GENERATED by build_fmu for model "
        f"{model_name}: do not edit. */",
        "#include <math.h>",
        '#include "sk_model.h"',
        '#include "sk_derivatives.h"',
        '#include "skm_casadi.h"',
        *(['#include "sk_station_waves.h"'] if table.stations else []),
        "",
    ]
    rows = []
    for v in table.variables:
        lo = c_double(-math.inf if v.min is None else v.min)
        hi = c_double(math.inf if v.max is None else v.max)
        rows.append(f"    {{{v.vr}u, {c_string(v.name)}, {_CAUSALITY[v.causality]}, "
                    f"{_VARIABILITY[v.variability]}, {_TYPE[v.type]}, {_LOCAL[v.local]}, "
                    f"{v.offset}, {c_double(v.start)}, {lo}, {hi}}}")
    lines.append(f"static const sk_var VARS[{len(rows)}] = {{\n" + ",\n".join(rows) + "\n};\n")
    pts = table.points
    lines.append(_array("POINT_OFFSET", [p[1] for p in pts], "int"))
    lines.append(_array("POINT_XY", [c for p in pts for c in (p[2], p[3])]))
    lines.append(_array("OMEGA", omega))
    lines.append(_array("HEADING", heading))
    lines.append(_array("SPEED", speed))
    lines.append(_array("EXC_RE", rao.real.ravel()))
    lines.append(_array("EXC_IM", rao.imag.ravel()))
    for name in _functions(model):
        lines.append(f"static const long long *{name}_sp(long long i) "
                     f"{{ return {PREFIX}{name}_sparsity_out(i); }}")
    if has_out_ode(model):
        lines.append(f"static const long long *out_ode_sp(long long i) "
                     f"{{ return {PREFIX}out_ode_sparsity_out(i); }}")
    if has_out_ode_zero(model):
        lines.append(f"static const long long *out_ode_zero_sp(long long i) "
                     f"{{ return {PREFIX}out_ode_zero_sparsity_out(i); }}")
    lines.extend(_event_arrays(model, table))
    if table.stations:
        lines.append(_array("STATION_X", station_layout(model, table)[0]))
    affine = affine_zero_parameters(model)
    lines.append(_array("AFFINE_ZERO", affine or (), "int"))
    roles = ", ".join(str(table.roles.get(r, -1)) for r in ROLES)
    out_ode = (f"{{{PREFIX}out_ode, {PREFIX}out_ode_work, out_ode_sp}}" if has_out_ode(model)
               else "{0, 0, 0}")
    zero = model.zero_input_variant if has_out_ode_zero(model) else None
    out_ode_zero = (f"{{{PREFIX}out_ode_zero, {PREFIX}out_ode_zero_work, out_ode_zero_sp}}"
                    if zero else "{0, 0, 0}")
    zero_input = table.by_name(zero.input).offset if zero else -1
    events_y = (f"{{{PREFIX}events_y, {PREFIX}events_y_work, events_y_sp}}"
                if events_y_function(model) is not None else "{0, 0, 0}")
    excs = ", ".join(str(o) for o in table.excitation_offsets)
    lines.append(f"""
const sk_model SK_MODEL = {{
    {c_string(model_name)}, {c_string(token)},
    {table.nx}, {table.nu}, {table.np}, {table.ny}, {table.nr}, {table.nvalues},
    {len(table.variables)}, VARS,
    {{{roles}}},
    {{{excs}}},
    {len(pts)}, POINT_OFFSET, POINT_XY,
    {len(omega)}, {len(heading)}, {len(speed)}, OMEGA, HEADING, SPEED, EXC_RE, EXC_IM,
    {c_double(g)}, {c_double(depth)},
    {{{PREFIX}ode, {PREFIX}ode_work, ode_sp}},
    {{{PREFIX}ode_jac_x, {PREFIX}ode_jac_x_work, ode_jac_x_sp}},
    {{{PREFIX}out, {PREFIX}out_work, out_sp}},
    {-1 if affine is None else len(affine)}, AFFINE_ZERO,
{_event_initializers(model, table)},
{_station_initializers(model, table)},
    .integrator = {_INTEGRATOR_C[model_integrator(model)]},
    .out_ode = {out_ode},
    .w_max_age = {model_w_max_age(model)},
    .out_ode_zero = {out_ode_zero},
    .zero_input = {zero_input},
    .events_y = {events_y}
}};
""")
    if provides_derivatives(model):
        blocks = ",\n    ".join(f"{{{PREFIX}{n}, {PREFIX}{n}_work, {n}_sp}}" for n in JACOBIANS)
    else:   # NULL functions: sk_derivatives.c reports "not provided"
        blocks = ", ".join("{0, 0, 0}" for _ in JACOBIANS)
    lines.append(f"const sk_jacobians SK_JACOBIANS = {{\n    {blocks}\n}};\n")
    return "\n".join(lines)


def _event_arrays(model, table: VariableTable) -> list[str]:
    """The C arrays of the event counters and peaks (names EV_*), and the sparsity
    accessors of skm_events / skm_events_gated."""
    ev = table.events
    flags, ungated, gated = event_rows(model)
    if ev is None or not flags:
        return []
    if [f for f, *_ in ev.flags] != flags:
        raise ValueError("event flags of the variable table and the model differ")
    rows = {r.name: len(flags) + k for k, r in enumerate(ungated)}
    rows.update({r.name: k for k, r in enumerate(gated)})
    peak_offsets = {r.name: off for r, off in ev.peaks}
    peaks = ungated + gated
    lines = [_array("EV_COUNT_OFFSET", [c for _, _, c, _ in ev.flags], "int"),
             _array("EV_PREV_OFFSET", [q for _, _, _, q in ev.flags], "int"),
             _array("EV_PEAK_OFFSET", [peak_offsets[r.name] for r in peaks], "int"),
             _array("EV_PEAK_GATE", [flags.index(r.gate) if r.gate else -1 for r in peaks],
                    "int"),
             _array("EV_PEAK_ROW", [rows[r.name] for r in peaks], "int")]
    names = ("events", "events_gated")[:1 + bool(gated)]
    for name in names + (("events_y",) if has_out_ode(model) else ()):
        lines.append(f"static const long long *{name}_sp(long long i) "
                     f"{{ return {PREFIX}{name}_sparsity_out(i); }}")
    return lines


def _event_initializers(model, table: VariableTable) -> str:
    """The designated initializers of sk_model's event fields (fmu_src/sk_model.h)."""
    ev = table.events
    flags, ungated, gated = event_rows(model)
    if ev is None or not flags:
        return "    .nev_flags = 0"

    def fn(n: str) -> str:
        return f"{{{PREFIX}{n}, {PREFIX}{n}_work, {n}_sp}}"

    return (f"    .events = {fn('events')},\n"
            f"    .events_gated = {fn('events_gated') if gated else '{0, 0, 0}'},\n"
            f"    .nev_flags = {len(flags)}, .nev_peaks = {len(ungated) + len(gated)},\n"
            "    .ev_count_offset = EV_COUNT_OFFSET, .ev_prev_offset = EV_PREV_OFFSET,\n"
            "    .ev_peak_offset = EV_PEAK_OFFSET, .ev_peak_gate = EV_PEAK_GATE,\n"
            "    .ev_peak_row = EV_PEAK_ROW,\n"
            f"    .ev_block = {ev.block[0]}, .ev_nblock = {ev.block[1]}")


def station_layout(model, table: VariableTable) -> tuple[list[float], int]:
    """(station x, number of basis wave numbers) of the model's hidden wave.station.* block
    (seakeep_model.motion.nonlinear.station_waves), checked against the table's block."""
    from seakeep_model.motion.nonlinear.station_waves import n_inputs

    info = model.info or {}
    spec = info.get("station_waves") or (info.get("nonlinear") or {}).get("station_waves")
    if not spec or table.stations is None:
        raise ValueError("the model has no station sea")
    x, nb = list(spec["x"]), int(spec["n_basis"])
    if n_inputs(len(x), nb) != table.stations[1]:
        raise ValueError("station sea: the block size does not match its layout")
    return x, nb


def _station_initializers(model, table: VariableTable) -> str:
    """The designated initializers of sk_model's station-sea fields (fmu_src/sk_model.h)."""
    if not table.stations:
        return "    .station_offset = -1"
    x, nb = station_layout(model, table)
    return (f"    .station_offset = {table.stations[0]}, .station_n = {len(x)},\n"
            f"    .station_nbasis = {nb}, .station_x = STATION_X,\n"
            "    .stations_fill = sk_station_waves_fill,\n"
            "    .stations_release = sk_station_waves_release")
