"""The FMU's variable table: the SymbolicModel's variables plus the runtime's own, with value
references, storage offsets and the runtime roles (see fmu_src/sk_model.h).

Value-reference layout (stable for a given model; FMI 2 and FMI 3 use the same numbers):

    0            time (FMI 3 only: the independent variable)
    10000 + i    parameters: the runtime's (sea.*, solver.max_step) first, then the model's
    20000 + i    inputs: the runtime's (wave.amplitude, wave.omega, wave.heading) first, then
                 the model's (ship.speed, fin.angle, rudder.angle, force.external.*, ...)
    30000 + i    outputs: the model's (motion.*, velocity.*, ...), then wave.elevation
    40000 + i    continuous states (causality local), in model order, named "state.<name>"
                 when the model's state name is also an output's name
    50000 + i    their derivatives "der(<state name>)"
    60000 + i    internal inputs filled by the wave runtime (excitation.*, wave.elevation.<p>),
                 causality local
                 (the nonlinear model's wave.station.* block is filled by
                 fmu_src/sk_station_waves.c and is not an FMU variable: no value reference)
    70000 + i    event counters and peaks (runtime outputs, variability discrete; only for a
                 model with event flag outputs event.<name>: the nonlinear one), see
                 seakeep_model.motion.nonlinear.events (PEAK_RULES) and fmu_src/sk_events.h

Storage offsets: [x | xdot | u | p | y | r], r the runtime-only variables; the event
counters, peaks and (hidden, not FMU variables) the flags at the last sample are one
contiguous block at the end of r.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from seakeep_model.errors import SeakeepError

VR_PARAMETER, VR_INPUT, VR_OUTPUT, VR_STATE, VR_DERIVATIVE, VR_INTERNAL = (
    10000, 20000, 30000, 40000, 50000, 60000)
VR_EVENT = 70000
EVENTS_MAX = 64  # SK_EVENTS_MAX of fmu_src/sk_events.h: slots of the event block
MAX_POINTS = 64  # fmu_src/sk_excitation.c
STATION_PREFIX = "wave.station."   # the nonlinear model's station sea: hidden internal inputs
EXCITATION_NAMES = ("excitation.force.x", "excitation.force.y", "excitation.force.z",
                    "excitation.moment.k", "excitation.moment.m", "excitation.moment.n")
BOOLEAN_NAMES = frozenset({"model.nonlinear"})
ROLES = ("wave.amplitude", "wave.omega", "wave.heading", "ship.speed", "sea.spectrum",
         "sea.Hs", "sea.Tp", "sea.gamma", "sea.direction", "sea.spreading", "sea.components",
         "sea.seed", "sea.duration", "solver.max_step", "wave.elevation",
         "sea.ramp_time")  # order of sk_model.h
_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


@dataclass
class FmuVariable:
    """One FMU scalar. causality: parameter | input | output | local; variability: fixed |
    tunable | continuous; type: Real | Integer | Boolean; local: '' | state | derivative |
    internal; offset: slot in the instance's value array; derivative_of: the state's vr."""

    name: str
    unit: str
    description: str
    causality: str
    variability: str
    type: str
    start: float
    min: float | None
    max: float | None
    local: str = ""
    offset: int = -1
    vr: int = -1
    derivative_of: int | None = None
    origin: str = "model"   # model | runtime | events


def _runtime_variables(max_step: float, integrator: str = "sdirk2") -> list[FmuVariable]:
    def rt(name, unit, desc, causality, variability, typ, start, lo=None, hi=None):
        return FmuVariable(name, unit, desc, causality, variability, typ, float(start), lo, hi,
                           origin="runtime")

    return [
        rt("sea.spectrum", "1", "irregular sea: 0 none, 1 JONSWAP, 2 Pierson-Moskowitz, "
           "3 ITTC/Bretschneider, 4 ISSC", "parameter", "fixed", "Integer", 0, 0, 4),
        rt("sea.Hs", "m", "significant wave height", "parameter", "fixed", "Real", 0.0, 0.0),
        rt("sea.Tp", "s", "peak period (> 0)", "parameter", "fixed", "Real", 10.0, 0.0),
        rt("sea.gamma", "1", "JONSWAP peak enhancement factor", "parameter", "fixed", "Real",
           3.3, 1.0, 20.0),
        rt("sea.direction", "deg", "mean wave heading mu (180 head seas, 90 waves to "
           "starboard)", "parameter", "fixed", "Real", 180.0, -360.0, 360.0),
        rt("sea.spreading", "1", "cos-2s spreading exponent s (0 = long-crested)", "parameter",
           "fixed", "Real", 0.0, 0.0, 1000.0),
        rt("sea.components", "1", "number of wave components", "parameter", "fixed", "Integer",
           100, 1, 100000),
        rt("sea.seed", "1", "random seed of the wave phases and frequencies", "parameter",
           "fixed", "Integer", 1, 0, 2147483647),
        rt("sea.ramp_time", "s", "start-up ramp T of the wave excitation (>= 0, 0 = none): "
           "every excitation force and moment (regular wave and irregular sea) is multiplied "
           "by 0.5 (1 - cos(pi t / T)) for t < T after the start time, 1 after; the wave "
           "elevations (output and at the named points) are not ramped: the sea is there, "
           "only its force is ramped", "parameter", "fixed", "Real", 20.0, 0.0),
        rt("solver.max_step", "s", f"largest internal step of the model's "
           f"{integrator.upper()} integrator (> 0)",
           "parameter", "tunable", "Real", max_step, 0.0),
        rt("wave.amplitude", "m", "regular wave amplitude (0 = none)", "input", "continuous",
           "Real", 0.0, 0.0),
        rt("wave.omega", "rad/s", "regular wave frequency (0 = none)", "input", "continuous",
           "Real", 0.0, 0.0),
        rt("wave.heading", "deg", "regular wave heading mu (180 head seas)", "input",
           "continuous", "Real", 180.0),
        rt("ship.speed", "m/s", "ship speed ahead", "input", "continuous", "Real", 0.0),
        rt("wave.elevation", "m", "wave elevation (+ up) at the origin", "output", "continuous",
           "Real", 0.0),
    ]


def _from_model(v, causality: str, local: str = "") -> FmuVariable:
    variability = v.variability if causality == "parameter" else "continuous"
    if causality == "parameter" and variability not in ("fixed", "tunable"):
        variability = "fixed"
    typ = "Boolean" if v.name in BOOLEAN_NAMES else "Real"
    start = float(v.start)
    if not math.isfinite(start):
        raise SeakeepError(f"model variable '{v.name}': start value {start} is not finite")
    return FmuVariable(v.name, v.unit, v.description, causality, variability, typ, start,
                       v.min, v.max, local=local)


@dataclass
class EventLayout:
    """Where the runtime's event counters and peaks live (fmu_src/sk_events.h).

    flags: (flag output name, its row in model.out, offset of its counter, offset of the
    hidden slot holding the flag at the last sample); peaks: (PeakRule, offset); block:
    (first offset, number of slots) of the contiguous block holding all of them."""

    flags: list[tuple[str, int, int, int]]
    peaks: list[tuple[object, int]]
    block: tuple[int, int]


def _event_variables(model, start_vr: int) -> tuple[list[FmuVariable], list, list]:
    """The counters (Integer) and peaks (Real) of the model's event flag outputs, with
    value references from start_vr; ([variables], [(flag, row)], [PeakRule])."""
    from seakeep_model.motion.nonlinear.events import (
        SAMPLING,
        applicable_peaks,
        count_name,
        flag_outputs,
    )

    names = [v.name for v in model.outputs]
    flags = flag_outputs(names)
    if not flags:
        return [], [], []
    peaks = applicable_peaks(names, getattr(model, "info", None))
    out = []
    for f in flags:
        out.append(FmuVariable(count_name(f), "1", f"number of rising edges (0 -> 1) of {f} "
                               f"since the start of the run, {SAMPLING}", "output", "discrete",
                               "Integer", 0.0, 0.0, None, origin="events"))
    for r in peaks:
        out.append(FmuVariable(r.name, r.unit, f"{r.description}; {SAMPLING}", "output",
                               "discrete", "Real", 0.0, 0.0, None, origin="events"))
    for k, v in enumerate(out):
        v.vr = start_vr + k
    return out, [(f, names.index(f)) for f in flags], peaks


@dataclass
class VariableTable:
    """All FMU variables (sorted by value reference) and what the generator needs."""

    variables: list[FmuVariable]
    nx: int
    nu: int
    np: int
    ny: int
    nr: int
    roles: dict[str, int]           # role name -> offset (missing: absent)
    excitation_offsets: list[int]   # 6 offsets or -1
    points: list[tuple[str, int, float, float]]   # (name, offset, x, y)
    events: EventLayout | None = None   # counters and peaks (None: the model has no flags)
    stations: tuple[int, int] | None = None   # (offset, size) of the hidden wave.station.*

    @property
    def nvalues(self) -> int:
        return 2 * self.nx + self.nu + self.np + self.ny + self.nr

    def by_name(self, name: str) -> FmuVariable:
        for v in self.variables:
            if v.name == name:
                return v
        raise KeyError(name)


def _point_coordinates(model) -> dict[str, tuple[float, float]]:
    points = dict((getattr(model, "info", None) or {}).get("points", {}) or {})
    return {str(k): (float(v[0]), float(v[1])) for k, v in points.items()}


def build_table(model, max_step: float = 0.05) -> VariableTable:
    """The variable table of `model` (a SymbolicModel) plus the runtime variables."""
    nx, nu, np_, ny = (len(model.states), len(model.inputs), len(model.parameters),
                       len(model.outputs))
    out_names = {v.name for v in model.outputs}
    variables: list[FmuVariable] = []
    names: set[str] = set()

    def add(var: FmuVariable) -> None:
        if not var.name or any(not _IDENT.match(part) for part in
                               var.name.removeprefix("der(").removesuffix(")").split(".")):
            raise SeakeepError(f"FMU variable name '{var.name}' is not a structured FMI name")
        if var.name in names:
            raise SeakeepError(f"FMU variable name '{var.name}' is used twice")
        names.add(var.name)
        variables.append(var)

    # states and derivatives
    for i, v in enumerate(model.states):
        s = _from_model(v, "local", "state")
        if s.name in out_names:
            s.name = f"state.{s.name}"
        s.offset, s.vr = i, VR_STATE + i
        add(s)
        d = FmuVariable(f"der({s.name})", _derivative_unit(v.unit), f"time derivative of "
                        f"{s.name}", "local", "continuous", "Real", 0.0, None, None,
                        local="derivative", offset=nx + i, vr=VR_DERIVATIVE + i,
                        derivative_of=s.vr)
        add(d)
    # model inputs
    n_in = n_int = n_par = n_out = 0
    from seakeep_model.motion.timedomain import model_integrator

    runtime = _runtime_variables(max_step, model_integrator(model))
    rt_names = {r.name for r in runtime}
    rt_inputs = [r for r in runtime if r.causality == "input" and r.name not in
                 {v.name for v in model.inputs}]
    # the irregular sea only where the model takes the runtime's excitation (a model with its
    # own wave forces, e.g. the nonlinear one, gets no sea.* parameters)
    uses_sea = any(v.causality == "internal" for v in model.inputs)
    rt_params = [r for r in runtime if r.causality == "parameter" and r.name not in
                 {v.name for v in model.parameters}
                 and (uses_sea or not r.name.startswith("sea."))]
    rt_outputs = [r for r in runtime if r.causality == "output" and r.name not in out_names]
    for r in rt_params:
        r.vr = VR_PARAMETER + n_par
        n_par += 1
    for r in rt_inputs:
        r.vr = VR_INPUT + n_in
        n_in += 1
    stations = []
    for i, v in enumerate(model.inputs):
        if v.causality == "internal" and v.name.startswith(STATION_PREFIX):
            stations.append(2 * nx + i)   # hidden: filled by fmu_src/sk_station_waves.c
            continue
        if v.causality == "internal":
            var = _from_model(v, "local", "internal")
            var.vr = VR_INTERNAL + n_int
            n_int += 1
        elif v.causality == "input":
            var = _from_model(v, "input")
            var.vr = VR_INPUT + n_in
            n_in += 1
        else:
            raise SeakeepError(f"model input '{v.name}': causality '{v.causality}', expected "
                               "'input' or 'internal'")
        var.offset = 2 * nx + i
        add(var)
    for i, v in enumerate(model.parameters):
        var = _from_model(v, "parameter")
        var.offset = 2 * nx + nu + i
        var.vr = VR_PARAMETER + n_par
        n_par += 1
        add(var)
    for i, v in enumerate(model.outputs):
        var = _from_model(v, "output")
        var.offset = 2 * nx + nu + np_ + i
        var.vr = VR_OUTPUT + n_out
        n_out += 1
        add(var)
    for r in rt_outputs:
        r.vr = VR_OUTPUT + n_out
        n_out += 1
    base_r = 2 * nx + nu + np_ + ny
    ev_vars, ev_flags, ev_peaks = _event_variables(model, VR_EVENT)
    extra = rt_params + rt_inputs + rt_outputs + ev_vars
    for k, r in enumerate(extra):
        r.offset = base_r + k
        add(r)
    events = None
    n_hidden = 0
    if ev_flags:   # counters, peaks, then one hidden slot per flag: its value at the last sample
        first = base_r + len(extra) - len(ev_vars)
        n_hidden = len(ev_flags)
        if len(ev_vars) + n_hidden > EVENTS_MAX:
            raise SeakeepError(f"{len(ev_flags)} event flags and {len(ev_peaks)} peaks: the FMU "
                               f"runtime holds at most {EVENTS_MAX} event slots")
        prev0 = base_r + len(extra)
        events = EventLayout(
            flags=[(f, row, first + k, prev0 + k) for k, (f, row) in enumerate(ev_flags)],
            peaks=[(r, first + len(ev_flags) + k) for k, r in enumerate(ev_peaks)],
            block=(first, len(ev_vars) + n_hidden))
    variables.sort(key=lambda v: v.vr)

    offsets = {v.name: v.offset for v in variables}
    roles = {name: offsets[name] for name in ROLES if name in offsets}
    roles = {k: v for k, v in roles.items() if k in rt_names or k in offsets}
    exc = [offsets.get(n, -1) for n in EXCITATION_NAMES]
    coords = _point_coordinates(model)
    points = []
    for v in variables:
        if v.local == "internal" and v.name.startswith("wave.elevation."):
            pname = v.name.removeprefix("wave.elevation.")
            if pname not in coords:
                raise SeakeepError(f"internal input '{v.name}': point '{pname}' has no "
                                   "coordinates in model.info['points']")
            points.append((pname, v.offset, *coords[pname]))
        elif v.local == "internal" and v.name not in EXCITATION_NAMES:
            raise SeakeepError(f"internal input '{v.name}': the FMU runtime does not know how "
                               "to fill it")
    if len(points) > MAX_POINTS:
        raise SeakeepError(f"{len(points)} named points: the FMU runtime supports {MAX_POINTS}")
    if stations and stations != list(range(stations[0], stations[0] + len(stations))):
        raise SeakeepError("the model's wave.station.* inputs must be one contiguous block")
    return VariableTable(variables, nx, nu, np_, ny, len(extra) + n_hidden, roles, exc, points,
                         events, (stations[0], len(stations)) if stations else None)


def _derivative_unit(unit: str) -> str:
    """Unit of d/dt of a quantity in `unit` (m -> m/s, m/s -> m/s2, 1 -> 1/s)."""
    if unit in ("", "1"):
        return "1/s"
    m = re.match(r"^(.*)/s(\d*)$", unit)
    if m:
        return f"{m.group(1)}/s{int(m.group(2) or 1) + 1}"
    if "/" in unit:
        num, den = unit.split("/", 1)
        return f"{num}/{den}.s"
    return unit + "/s"
