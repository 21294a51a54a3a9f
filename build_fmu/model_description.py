"""modelDescription.xml for FMI 2.0 and 3.0, buildDescription.xml (FMI 3.0) and the OSP
OspModelDescription.xml, from the variable table and the Jacobian sparsity of the model."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from build_fmu.codegen import provides_derivatives
from build_fmu.units import BASE, parse_unit
from build_fmu.variables import FmuVariable, VariableTable

LOG_CATEGORIES = (
    ("logStatusError", "errors: bad values, calls out of order, failures"),
    ("logStatusWarning", "warnings"),
    ("logStatusDiscard", "discarded steps (Newton iterations did not converge)"),
    ("logAll", "everything (debug logging)"),
)
WAVE_INPUTS = ("wave.amplitude", "wave.omega", "wave.heading", "ship.speed")
GENERATION_TOOL = "seakeep build_fmu"


def _fmt(x: float) -> str:
    return repr(float(x))


def dependencies(model, table: VariableTable) -> dict[int, list[int]]:
    """vr of each output and derivative -> sorted vrs of the states and inputs it depends on
    (structural, from the CasADi Jacobian sparsity). Internal inputs (wave excitation and
    local elevations) count as a dependency on the wave inputs and ship.speed."""
    states = [v for v in table.variables if v.local == "state"]
    state_vr = {v.offset: v.vr for v in states}
    u_vars = {v.offset - 2 * table.nx: v for v in table.variables
              if 2 * table.nx <= v.offset < 2 * table.nx + table.nu}
    wave_vrs = [table.by_name(n).vr for n in WAVE_INPUTS
                if any(v.name == n and v.causality == "input" for v in table.variables)]
    deps: dict[int, list[int]] = {}

    def collect(func, row_vars):
        sx = _rows(func.sparsity_jac(0, 0))
        su = _rows(func.sparsity_jac(1, 0))
        for r, var in row_vars:
            d: set[int] = set(state_vr[c] for c in sx.get(r, ()))
            for c in su.get(r, ()):
                uv = u_vars.get(c)   # None: a hidden internal input (the station sea)
                if uv is not None and uv.causality == "input":
                    d.add(uv.vr)
                elif uv is None or uv.local == "internal":
                    d.update(wave_vrs)
            deps[var.vr] = sorted(d)

    ders = sorted((v for v in table.variables if v.local == "derivative"), key=lambda v: v.offset)
    collect(model.ode, [(v.offset - table.nx, v) for v in ders])
    base_y = 2 * table.nx + table.nu + table.np
    outs = [v for v in table.variables if v.causality == "output" and v.origin == "model"]
    collect(model.out, [(v.offset - base_y, v) for v in outs])
    for v in table.variables:
        if v.causality == "output" and v.origin == "runtime":
            deps[v.vr] = sorted(wave_vrs)
        elif v.causality == "output" and v.origin == "events":
            deps[v.vr] = []   # discrete: the history of the samples, no direct dependency
    return deps


def _rows(sp) -> dict[int, list[int]]:
    """row -> columns of its structural nonzeros, for a casadi Sparsity."""
    out: dict[int, list[int]] = {}
    for r, c in zip(*sp.get_triplet(), strict=True):
        out.setdefault(r, []).append(c)
    return out


def _units_element(table: VariableTable) -> ET.Element:
    units = sorted({v.unit for v in table.variables if v.unit})
    el = ET.Element("UnitDefinitions")
    for u in units:
        factor, exps = parse_unit(u)
        ue = ET.SubElement(el, "Unit", name=u)
        attrs = {b: str(exps[b]) for b in BASE if b in exps}
        if factor != 1.0:
            attrs["factor"] = _fmt(factor)
        if attrs:
            ET.SubElement(ue, "BaseUnit", attrs)
    return el


def _log_categories() -> ET.Element:
    el = ET.Element("LogCategories")
    for name, desc in LOG_CATEGORIES:
        ET.SubElement(el, "Category", name=name, description=desc)
    return el


def _initial(v: FmuVariable) -> str | None:
    """The FMI 'initial' attribute (None: leave it out, the default applies)."""
    if v.local == "state":
        return "exact"
    return None


def _has_start(v: FmuVariable) -> bool:
    return v.causality in ("parameter", "input") or v.local == "state"


def _start_text(v: FmuVariable) -> str:
    if v.type == "Boolean":
        return "true" if v.start else "false"
    if v.type == "Integer":
        return str(int(v.start))
    return _fmt(v.start)


def _to_xml(root: ET.Element) -> bytes:
    ET.indent(root, space="  ")
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8")


def model_description_fmi2(model, table: VariableTable, model_name: str, identifier: str,
                           token: str, description: str, sources: list[str],
                           step_size: float) -> bytes:
    root = ET.Element("fmiModelDescription", fmiVersion="2.0", modelName=model_name,
                      guid=token, description=description, generationTool=GENERATION_TOOL,
                      variableNamingConvention="structured", numberOfEventIndicators="0")
    common = {"modelIdentifier": identifier, "canGetAndSetFMUstate": "true",
              "canSerializeFMUstate": "true",
              "providesDirectionalDerivative": "true" if provides_derivatives(model) else "false",
              "canNotUseMemoryManagementFunctions": "true"}
    # the event counters sample at fmi2CompletedIntegratorStep (fmu_src/sk_events.h)
    me = ET.SubElement(root, "ModelExchange", dict(
        common, completedIntegratorStepNotNeeded="false" if table.events else "true"))
    cs = ET.SubElement(root, "CoSimulation", dict(
        common, canHandleVariableCommunicationStepSize="true", canInterpolateInputs="false",
        maxOutputDerivativeOrder="0"))
    for el in (me, cs):
        sf = ET.SubElement(el, "SourceFiles")
        for s in sources:
            ET.SubElement(sf, "File", name=s)
    root.append(_units_element(table))
    root.append(_log_categories())
    ET.SubElement(root, "DefaultExperiment", startTime="0.0", stopTime="100.0",
                  stepSize=_fmt(step_size))
    mv = ET.SubElement(root, "ModelVariables")
    index = {}
    for k, v in enumerate(table.variables, start=1):
        index[v.vr] = k
        attrs = {"name": v.name, "valueReference": str(v.vr), "description": v.description,
                 "causality": v.causality, "variability": v.variability}
        ini = _initial(v)
        if ini:
            attrs["initial"] = ini
        sv = ET.SubElement(mv, "ScalarVariable", attrs)
        t = {}
        if v.type == "Real":
            if v.unit:
                t["unit"] = v.unit
            if v.derivative_of is not None:
                t["derivative"] = str(index[v.derivative_of])
        if v.type in ("Real", "Integer"):
            if v.min is not None:
                t["min"] = _start_text(FmuVariable(**{**v.__dict__, "start": v.min}))
            if v.max is not None:
                t["max"] = _start_text(FmuVariable(**{**v.__dict__, "start": v.max}))
        if _has_start(v):
            t["start"] = _start_text(v)
        ET.SubElement(sv, v.type, t)
    deps = dependencies(model, table)
    ms = ET.SubElement(root, "ModelStructure")
    outs = [v for v in table.variables if v.causality == "output"]
    ders = [v for v in table.variables if v.local == "derivative"]

    def unknown(parent, v, with_deps=True):
        attrs = {"index": str(index[v.vr])}
        if with_deps:
            attrs["dependencies"] = " ".join(str(index[d]) for d in deps[v.vr])
        ET.SubElement(parent, "Unknown", attrs)

    if outs:
        el = ET.SubElement(ms, "Outputs")
        for v in outs:
            unknown(el, v)
    if ders:
        el = ET.SubElement(ms, "Derivatives")
        for v in ders:
            unknown(el, v)
    el = ET.SubElement(ms, "InitialUnknowns")
    for v in sorted(outs + ders, key=lambda v: index[v.vr]):
        unknown(el, v, with_deps=False)
    return _to_xml(root)


_FMI3_TYPE = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


def model_description_fmi3(model, table: VariableTable, model_name: str, identifier: str,
                           token: str, description: str, step_size: float) -> bytes:
    root = ET.Element("fmiModelDescription", fmiVersion="3.0", modelName=model_name,
                      instantiationToken=token, description=description,
                      generationTool=GENERATION_TOOL, variableNamingConvention="structured")
    derivatives = "true" if provides_derivatives(model) else "false"
    common = {"modelIdentifier": identifier, "canGetAndSetFMUState": "true",
              "canSerializeFMUState": "true",
              "providesDirectionalDerivatives": derivatives,
              "providesAdjointDerivatives": derivatives}
    ET.SubElement(root, "ModelExchange", dict(
        common, needsCompletedIntegratorStep="true" if table.events else "false"))
    ET.SubElement(root, "CoSimulation", dict(
        common, canHandleVariableCommunicationStepSize="true", hasEventMode="false",
        providesIntermediateUpdate="false", canReturnEarlyAfterIntermediateUpdate="false"))
    root.append(_units_element(table))
    root.append(_log_categories())
    ET.SubElement(root, "DefaultExperiment", startTime="0.0", stopTime="100.0",
                  stepSize=_fmt(step_size))
    mv = ET.SubElement(root, "ModelVariables")
    ET.SubElement(mv, "Float64", name="time", valueReference="0", causality="independent",
                  variability="continuous", description="simulation time", unit="s")
    for v in table.variables:
        attrs = {"name": v.name, "valueReference": str(v.vr), "description": v.description,
                 "causality": v.causality, "variability": v.variability}
        ini = _initial(v)
        if ini:
            attrs["initial"] = ini
        if v.type == "Real" and v.unit:
            attrs["unit"] = v.unit
        if v.type in ("Real", "Integer"):
            if v.min is not None:
                attrs["min"] = _start_text(FmuVariable(**{**v.__dict__, "start": v.min}))
            if v.max is not None:
                attrs["max"] = _start_text(FmuVariable(**{**v.__dict__, "start": v.max}))
        if _has_start(v):
            attrs["start"] = _start_text(v)
        if v.derivative_of is not None:
            attrs["derivative"] = str(v.derivative_of)
        ET.SubElement(mv, _FMI3_TYPE[v.type], attrs)
    deps = dependencies(model, table)
    ms = ET.SubElement(root, "ModelStructure")
    outs = [v for v in table.variables if v.causality == "output"]
    ders = [v for v in table.variables if v.local == "derivative"]
    for v in outs:
        ET.SubElement(ms, "Output", valueReference=str(v.vr),
                      dependencies=" ".join(str(d) for d in deps[v.vr]))
    for v in ders:
        ET.SubElement(ms, "ContinuousStateDerivative", valueReference=str(v.vr),
                      dependencies=" ".join(str(d) for d in deps[v.vr]))
    for v in sorted(outs + ders, key=lambda v: v.vr):
        ET.SubElement(ms, "InitialUnknown", valueReference=str(v.vr))
    return _to_xml(root)


def build_description_fmi3(identifier: str, sources: list[str], defines: list[str]) -> bytes:
    root = ET.Element("fmiBuildDescription", fmiVersion="3.0")
    bc = ET.SubElement(root, "BuildConfiguration", modelIdentifier=identifier,
                       description="C99; link with the math library")
    sfs = ET.SubElement(bc, "SourceFileSet", language="C99")
    for s in sources:
        ET.SubElement(sfs, "SourceFile", name=s)
    for d in defines:
        ET.SubElement(sfs, "PreprocessorDefinition", name=d)
    ET.SubElement(bc, "Library", name="m")
    return _to_xml(root)


OSP_NS = "https://open-simulation-platform.com/OspModelDescription/1.0.0"
_OSP_GROUPS = (
    ("LinearDisplacement", "linear_displacement", ("motion.surge", "motion.sway", "motion.heave")),
    ("AngularDisplacement", "angular_displacement", ("motion.roll", "motion.pitch", "motion.yaw")),
    ("LinearVelocity", "linear_velocity", ("velocity.surge", "velocity.sway", "velocity.heave")),
    ("AngularVelocity", "angular_velocity", ("velocity.roll", "velocity.pitch", "velocity.yaw")),
    ("LinearAcceleration", "linear_acceleration",
     ("acceleration.surge", "acceleration.sway", "acceleration.heave")),
    ("AngularAcceleration", "angular_acceleration",
     ("acceleration.roll", "acceleration.pitch", "acceleration.yaw")),
    ("Force", "external_force", ("force.external.x", "force.external.y", "force.external.z")),
    ("Torque", "external_torque", ("force.external.k", "force.external.m", "force.external.n")),
    ("Force", "hydrodynamic_force", ("load.force.x", "load.force.y", "load.force.z")),
    ("Torque", "hydrodynamic_torque", ("load.moment.k", "load.moment.m", "load.moment.n")),
)


def osp_model_description(table: VariableTable) -> bytes:
    """OSP-IS variable groups (only those whose variables all exist), and the mechanical
    ports: external force in, velocity out."""
    names = {v.name for v in table.variables}
    ET.register_namespace("", OSP_NS)
    root = ET.Element(f"{{{OSP_NS}}}OspModelDescription", version="1.0")
    groups = ET.SubElement(root, f"{{{OSP_NS}}}VariableGroups")

    def group(parent, kind, name, refs):
        g = ET.SubElement(parent, f"{{{OSP_NS}}}{kind}", name=name)
        for r in refs:
            ET.SubElement(g, f"{{{OSP_NS}}}Variable", ref=r)
        return g

    have = {name: (kind, refs) for kind, name, refs in _OSP_GROUPS if set(refs) <= names}
    for kind, name, refs in _OSP_GROUPS:
        if name in have:
            group(groups, kind, name, refs)
    for port, (f_kind, f_name), (v_kind, v_name) in (
            ("LinearMechanicalPort", ("Force", "external_force"),
             ("LinearVelocity", "linear_velocity")),
            ("AngularMechanicalPort", ("Torque", "external_torque"),
             ("AngularVelocity", "angular_velocity"))):
        if f_name in have and v_name in have:
            p = ET.SubElement(groups, f"{{{OSP_NS}}}{port}",
                              name=port[0].lower() + "".join(
                                  "_" + c.lower() if c.isupper() else c for c in port[1:]))
            group(p, f_kind, f_name.replace("external_", "port_"), have[f_name][1])
            group(p, v_kind, v_name.replace("_velocity", "_port_velocity"), have[v_name][1])
    return _to_xml(root)
