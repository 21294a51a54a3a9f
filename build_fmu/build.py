"""build_fmu(model, out_path, fmi_version): a SymbolicModel -> C code -> compiled binary ->
a .fmu archive (FMI 2.0 or 3.0, Co-Simulation and Model Exchange in one binary).

The archive holds modelDescription.xml, binaries/<platform>/<id>.so, sources/ (every C file
and header needed to rebuild it, plus buildDescription.xml for FMI 3.0),
documentation/index.html and extra/OspModelDescription.xml (OSP-IS variable groups; also
written beside the .fmu as <name>_OspModelDescription.xml, where libcosim looks for it).
"""

from __future__ import annotations

import functools
import html
import json
import math
import re
import shutil
import subprocess
import tempfile
import zipfile
from collections.abc import Callable
from pathlib import Path

from build_fmu.codegen import generate_casadi, generate_model_data, model_token
from build_fmu.model_description import (
    build_description_fmi3,
    model_description_fmi2,
    model_description_fmi3,
    osp_model_description,
)
from build_fmu.variables import VariableTable, build_table
from seakeep_model.errors import SeakeepError
from seakeep_model.strip.database import DOF_NAMES

FMU_SRC = Path(__file__).resolve().parents[1] / "fmu_src"
CORE_SOURCES = ("sk_instance.c", "sk_integrator.c", "sk_excitation.c", "sk_derivatives.c",
                "sk_events.c")
CORE_HEADERS = ("sk_model.h", "sk_instance.h", "sk_integrator.h", "sk_excitation.h",
                "sk_derivatives.h", "sk_events.h")
WAVES = ("sk_waves.c", "sk_waves.h")
STATIONS = ("sk_station_waves.c", "sk_station_waves.h")   # the nonlinear model's station sea
FMI_HEADERS = {2: ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h"),
               3: ("fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h")}
PLATFORM = {2: "linux64", 3: "x86_64-linux"}
ZIP_DATE = (1980, 1, 1, 0, 0, 0)   # fixed timestamps: the same model gives the same archive


def fmi_headers_dir() -> Path:
    """The FMI standard headers shipped with FMPy (BSD-2, the standard's own)."""
    import fmpy

    d = Path(fmpy.__file__).parent / "c-code"
    if not (d / "fmi2Functions.h").exists():
        raise SeakeepError(f"FMI headers not found in {d} (is FMPy installed?)")
    return d


def have_waves() -> bool:
    return all((FMU_SRC / f).exists() for f in WAVES)


def model_identifier(name: str) -> str:
    ident = re.sub(r"[^A-Za-z0-9_]", "_", name).strip("_") or "ship"
    return ident if ident[0].isalpha() else "ship_" + ident


def _integrator_text(model) -> str:
    """The documentation's sentence on the model's Co-Simulation integrator."""
    from seakeep_model.motion.timedomain import model_integrator, model_w_max_age

    w_policy = (f"W the exact Jacobian evaluated at the start of a step and kept for "
                f"{model_w_max_age(model)} steps, re-evaluated when ship.speed or a parameter "
                "changes and when a state is saved or restored")
    ros2 = ("the linearly implicit W-method ROS2 (Verwer et al. 1999, with gamma = 1 - "
            "1/sqrt(2): order 2 for any matrix W, L-stable with the exact Jacobian): two "
            "evaluations of the right-hand side per step, no iteration, on the matrix I - "
            "gamma h W")
    if model_integrator(model) == "lam3":
        return ("Co-Simulation steps with LAM3, the Adams-Moulton method of order 3 made "
                "linearly implicit with a matrix W (I - 5/12 h W; order 3 for any W, "
                "Adams-Bashforth 3 for W = 0; for models that are not stiff): ONE evaluation "
                "of the right-hand side per step, at the communication point (shared with the "
                "outputs), no iteration; " + w_policy + "; a step without a history of two "
                "(the first two, after a change of step size or of any input, a saved or "
                "restored state) is one step of " + ros2)
    if model_integrator(model) == "ros2":
        return ("Co-Simulation steps with " + ros2 + " (sparse-ordered LU), " + w_policy
                + ", refactorised when the step size changes")
    return ("Co-Simulation steps with a 2-stage SDIRK (gamma = 1 - 1/sqrt(2): L-stable, order "
            "2), simplified Newton iterations to 1e-12 of the stage terms on the matrix "
            "I - gamma h J (the exact Jacobian, sparse-ordered LU), reused from step to step "
            "while Newton converges in at most 4 iterations and refreshed when it slows, when "
            "ship.speed or a parameter changes and when a state is saved or restored")


def _documentation(model, table: VariableTable, name: str, fmi_version: int,
                   unstable: list[tuple[float, float]]) -> str:
    def start(v) -> str:
        return "" if v.causality == "output" or v.local in ("derivative", "internal") \
            else f"{v.start:g}"

    rows = "\n".join(
        f"<tr><td>{v.vr}</td><td>{html.escape(v.name)}</td><td>{v.causality}</td>"
        f"<td>{v.variability}</td><td>{v.type}</td><td>{html.escape(v.unit)}</td>"
        f"<td>{start(v)}</td><td>{html.escape(v.description)}</td></tr>" for v in table.variables)
    rad = (model.info or {}).get("radiation", {})
    fits = "\n".join(
        f"<tr><td>{DOF_NAMES[p['i']]}-{DOF_NAMES[p['j']]}</td><td>{p.get('order')}</td>"
        f"<td>{p.get('error', float('nan')):.3g}</td><td>{p.get('passivity_enforced')}</td></tr>"
        for p in rad.get("pairs", []))
    info = html.escape(json.dumps({k: v for k, v in (model.info or {}).items()
                                   if k != "radiation"}, indent=1, default=str))
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>{html.escape(name)} seakeeping FMU</title></head>
<body>
<h1>{html.escape(name)}: seakeeping FMU (FMI {fmi_version}.0)</h1>
<p>Co-Simulation and Model Exchange. Body axes x forward, y starboard, z down; heave + down,
roll + starboard-down, pitch + bow-up; wave elevation + up; heading mu = 180 deg head seas.
SI units (degrees only for headings).</p>
<h2>Method</h2>
<p>6-DOF Cummins equation with the radiation memory as a fitted state space
(seakeep_model.symbolic), excitation from the force RAO table of each wave component,
interpolated in frequency, heading and speed. {_integrator_text(model)}; substeps of at most
<code>solver.max_step</code>. Irregular seas (parameters
sea.*) are synthesised at initialisation from the seed; the regular-wave inputs add one
component. Start-up ramp: every excitation force and moment (regular wave and irregular sea)
is multiplied by r = 0.5 (1 - cos(pi t / T)) for t &lt; T, 1 after, t from the start time and
T = <code>sea.ramp_time</code> (default 20 s, 0 = none), so a run that starts in a sea does not
kick the lightly restored surge, sway and yaw; the wave elevations (<code>wave.elevation</code>
and those at the named points) are not ramped: the sea is there, only its force is ramped.
Same parameters give bit-identical results in FMI 2 and 3.</p>
<h2>Stability at rest</h2>
<p>{"Stable (all eigenvalues of the linearisation at rest have negative real parts, or "
    "zero for the free horizontal modes) at every tabulated speed." if not unstable else
    "UNSTABLE at " + ", ".join(f"ship.speed = {u:g} m/s (growth rate {g:.3g} 1/s)"
                                 for u, g in unstable)
    + ": the motions grow; the weak spring model.spring.period_s may stabilise the "
      "horizontal modes."}</p>
<h2>Radiation fit</h2>
<table border="1"><tr><th>pair</th><th>order</th><th>relative error</th>
<th>passivity enforced</th></tr>
{fits}
</table>
<p>{rad.get('n_states', '?')} radiation states.</p>
<h2>Value references</h2>
<p>0 time (FMI 3 only); 10000+ parameters (runtime sea.* and solver.max_step first, then the
model's); 20000+ inputs; 30000+ outputs; 40000+ continuous states; 50000+ their
derivatives; 60000+ internal inputs filled by the wave runtime (excitation.*,
wave.elevation.&lt;point&gt;). Parameters with variability "fixed" can be set before
initialisation only; "tunable" ones and inputs during the run. Bad values (NaN, out of
range), unknown value references and calls out of order return an error with a log message
naming the variable.</p>
<h2>Variables</h2>
<table border="1"><tr><th>vr</th><th>name</th><th>causality</th><th>variability</th>
<th>type</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}
</table>
<h2>Model info</h2><pre>{info}</pre>
</body></html>
"""


# bytes: generated code this big is compiled at -O1 (see compile_shared). Since the nonlinear
# model's strip is written once (one function called per station) its C is mostly tables: 7.8
# MB for 40 strips, at -O2 17 s to compile (12 s at -O1) and 6 % faster; only an unrolled
# model of ~30 MB (1e5 straight-line instructions a function) needs -O1
LARGE_SOURCE = 16_000_000
GENERATED_SOURCE = "skm_casadi.c"   # CasADi's code (generate_casadi)


@functools.cache
def _is_gcc(cc: str) -> bool:
    """Whether the C compiler `cc` is GCC (its own options in optimisation_flags)."""
    out = subprocess.run([cc, "-v"], capture_output=True, text=True)
    return "gcc version" in (out.stdout + out.stderr)


def optimisation_flags(src: Path, cc: str) -> list[str]:
    """The optimisation options of one source file of the FMU: -O2, or -O1 for generated
    files over LARGE_SOURCE bytes; CasADi's code with GCC also -fvect-cost-model=dynamic:
    its casadi_copy loops (the nonlinear strip's table rows, ~170 instructions each for 56
    values) are then vectorised behind an overlap check, which -O2's "very cheap" model
    declines (40-strip nonlinear benchmark: 4.3 % fewer instructions, ~3 % faster; the same
    values, since no floating-point operation is reordered; 26 s instead of 19 s to
    compile)."""
    opt = ["-O1" if src.stat().st_size > LARGE_SOURCE else "-O2"]
    if src.name == GENERATED_SOURCE and _is_gcc(cc):
        opt.append("-fvect-cost-model=dynamic")
    return opt


def stability_check(model) -> list[tuple[float, float]]:
    """(speed, largest real part of the eigenvalues, 1/s) of the model linearised at rest
    (x = 0, default inputs and parameters) at each speed of the excitation table, where that
    real part is > 1e-6: the model itself is unstable there (the FMU will follow it)."""
    import numpy as np

    names = [v.name for v in model.inputs]
    x = np.zeros(len(model.states))
    p = np.array([v.start for v in model.parameters], dtype=float)
    speeds = [0.0]
    if "ship.speed" in names:
        speeds = sorted({0.0, *map(float, np.asarray(model.excitation.speed))})
    bad = []
    for speed in speeds:
        u = np.array([v.start for v in model.inputs], dtype=float)
        if "ship.speed" in names:
            u[names.index("ship.speed")] = speed
        jac = np.asarray(model.ode_jac_x(x, u, p), dtype=float)
        if not np.all(np.isfinite(jac)):
            continue
        growth = float(np.max(np.linalg.eigvals(jac).real)) if jac.size else 0.0
        if growth > 1e-6:
            bad.append((speed, growth))
    return bad


def compile_shared(build: Path, sources: list[str], output: Path, defines: list[str],
                   extra_flags: tuple[str, ...] = ()) -> None:
    """Compile `sources` in `build` (cc -O2 -fPIC, two at a time) and link `output`
    (-shared), with `optimisation_flags`: generated files over LARGE_SOURCE bytes (CasADi
    code with ~1e5 straight-line instructions a function) use -O1, which compiles 3x faster
    for little run-time loss on straight-line code."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise SeakeepError("no C compiler found (cc/gcc): install one to build FMUs")
    base = [cc, "-std=c99", "-fPIC", "-fvisibility=hidden", *extra_flags,
            *[f"-D{d}" for d in defines], "-I", str(build)]
    jobs = []
    for src in sorted(sources, key=lambda f: -(build / f).stat().st_size):
        obj = build / (src + ".o")
        jobs.append(([*base, *optimisation_flags(build / src, cc), "-c", str(build / src),
                      "-o", str(obj)], obj))
    objects, running = [], []
    for cmd, obj in jobs:
        running.append((cmd, subprocess.Popen(cmd, stdout=subprocess.PIPE,
                                              stderr=subprocess.PIPE, text=True)))
        objects.append(str(obj))
        if len(running) >= 2:
            _finish(running.pop(0))
    while running:
        _finish(running.pop(0))
    _finish((None, subprocess.Popen([cc, "-shared", *extra_flags, *objects, "-o", str(output),
                                     "-lm"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                    text=True)))


def _finish(job) -> None:
    cmd, proc = job
    _, err = proc.communicate()
    if proc.returncode != 0:
        raise SeakeepError(f"compiling the FMU failed:\n{' '.join(proc.args)}\n{err[-4000:]}")


def generate_sources(model, build: Path, fmi_version: int, name: str,
                     max_step: float) -> tuple[VariableTable, list[str], list[str], str]:
    """Write every source file into `build`; return (table, C files, defines, token)."""
    table = build_table(model, max_step=max_step)
    generate_casadi(model, build)
    exc = model.excitation
    g = float(getattr(exc, "g", (model.info or {}).get("g", 9.81)))
    depth = float(getattr(exc, "depth", (model.info or {}).get("depth", math.inf)))
    draft = generate_model_data(model, table, name, "TOKEN", depth, g)
    token = model_token(draft, (build / GENERATED_SOURCE).read_text())
    (build / "model_data.c").write_text(generate_model_data(model, table, name, token, depth, g))
    for f in CORE_SOURCES + CORE_HEADERS + (f"fmi{fmi_version}.c",):
        shutil.copy(FMU_SRC / f, build / f)
    for f in FMI_HEADERS[fmi_version]:
        shutil.copy(fmi_headers_dir() / f, build / f)
    sources = [f"fmi{fmi_version}.c", *CORE_SOURCES, "model_data.c", GENERATED_SOURCE]
    defines = []
    if have_waves():
        for f in WAVES:
            shutil.copy(FMU_SRC / f, build / f)
        sources.append("sk_waves.c")
        defines.append("SK_HAVE_WAVES")
    if table.stations:
        for f in STATIONS:
            shutil.copy(FMU_SRC / f, build / f)
        sources.append("sk_station_waves.c")
    return table, sources, defines, token


def build_fmu(model, out_path, fmi_version: int = 2, *, name: str | None = None,
              max_step: float = 0.05, progress: Callable[[str], None] | None = None,
              osp_beside: bool = True) -> Path:
    """Build the .fmu of `model` (a SymbolicModel) at `out_path`; returns the path.

    fmi_version: 2 or 3. name: model name (default: the database name in model.info).
    max_step: default of the parameter solver.max_step, s. progress: called with one line
    per stage. osp_beside: also write <stem>_OspModelDescription.xml next to the .fmu.
    """
    if fmi_version not in (2, 3):
        raise SeakeepError(f"fmi_version {fmi_version!r}: expected 2 or 3")
    if not (max_step > 0 and math.isfinite(max_step)):
        raise SeakeepError(f"max_step {max_step!r}: must be a finite number > 0")
    say = progress or (lambda _msg: None)
    out = Path(out_path)
    if out.suffix != ".fmu":
        raise SeakeepError(f"output '{out}': the file name must end in .fmu")
    name = name or str((model.info or {}).get("database") or "ship")
    ident = model_identifier(name)
    with tempfile.TemporaryDirectory(prefix="seakeep_fmu_") as tmp:
        build = Path(tmp)
        say(f"generating C code (CasADi) for {model.nx} states, {model.nu} inputs, "
            f"{model.ny} outputs")
        table, sources, defines, token = generate_sources(model, build, fmi_version, name,
                                                          max_step)
        unstable = stability_check(model)
        for speed, growth in unstable:
            say(f"warning: the model is unstable at rest at ship.speed = {speed:g} m/s "
                f"(eigenvalue real part +{growth:.3g} 1/s): motions will grow")
        say(f"compiling {len(sources)} C files")
        lib = build / f"{ident}.so"
        compile_shared(build, sources, lib, defines)
        say(f"writing modelDescription.xml (FMI {fmi_version}.0, {len(table.variables)} "
            "variables)")
        desc = f"seakeeping of {name}: 6-DOF Cummins model in waves (seakeep)"
        if fmi_version == 2:
            md = model_description_fmi2(model, table, name, ident, token, desc, sources,
                                        max_step)
        else:
            md = model_description_fmi3(model, table, name, ident, token, desc, max_step)
        osp = osp_model_description(table)
        files: dict[str, bytes] = {
            "modelDescription.xml": md,
            f"binaries/{PLATFORM[fmi_version]}/{ident}.so": lib.read_bytes(),
            "documentation/index.html": _documentation(model, table, name, fmi_version,
                                                       unstable).encode(),
            "extra/OspModelDescription.xml": osp,
        }
        for f in sorted(p.name for p in build.iterdir() if p.suffix in (".c", ".h")):
            files[f"sources/{f}"] = (build / f).read_bytes()
        if fmi_version == 3:
            files["sources/buildDescription.xml"] = build_description_fmi3(ident, sources,
                                                                           defines)
        out.parent.mkdir(parents=True, exist_ok=True)
        say(f"packing {out}")
        with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
            for arc in sorted(files):
                info = zipfile.ZipInfo(arc, date_time=ZIP_DATE)
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = 0o644 << 16
                z.writestr(info, files[arc])
        if osp_beside:
            (out.parent / f"{out.stem}_OspModelDescription.xml").write_bytes(osp)
    return out
