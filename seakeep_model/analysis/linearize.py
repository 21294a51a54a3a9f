"""Linearisation of the SymbolicModel at an operating point into a python-control StateSpace.

The CasADi model x' = f(x, u, p), y = g(x, u, p) is differentiated symbolically (its
ode_jac_x/ode_jac_u/out_jac_x/out_jac_u functions, no finite differences):

    A = df/dx,  B = df/du,  C = dg/dx,  D = dg/du   at (x0, u0, p)

Operating point: ship speed U (m/s; an input of the model held fixed here, so it is not an
input of the linear model), fins and rudder at given angles, calm water (the wave-excitation
internal inputs at 0), x0 = 0. The model is linear in x and u except (a) the speed, through
A_inf(U), B_inf(U), C_inf(U) and the actuator gains 1/2 rho U|U| (the fin and rudder
effectiveness scale with U^2: the operating point fixes U), (b) the hard clip of the actuator
angles (an angle at or beyond its limit has zero gain: refused here) and (c) the quadratic roll
damping b44q |p| p, whose derivative at p = 0 is zero (the linear model carries only the linear
roll damping; use the RAO solver's equivalent linearisation for amplitude-dependent damping).
So the Jacobians at x0 = 0 equal those at the trimmed equilibrium of a steady fin or rudder
angle, and the linear model is exact for small motions about it.

The heading does not enter A, B, C, D (waves act through the excitation inputs); it is kept as
metadata for the wave -> motion transfer functions (transfer.py).

Linear-model inputs (default, in this order): fin.angle, rudder.angle, force.external.x..n,
excitation.force.x/.y/.z, excitation.moment.k/.m/.n, wave.elevation.<point>. Outputs:
motion.*, velocity.*, acceleration.*, point.<name>.displacement/.velocity/.acceleration/
.relative_motion. States: the model's (motion.*, velocity.*, radiation.x<k>).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import control
import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.symbolic import SymbolicModel

DEFAULT_OUTPUT_GROUPS = ("motion.", "velocity.", "acceleration.", "point.")


@dataclass(frozen=True)
class OperatingPoint:
    """Where the model is linearised: speed m/s, heading deg (metadata), actuator angles rad,
    parameter overrides (name -> value)."""

    speed: float = 0.0
    heading_deg: float = 180.0
    fin_angle: float = 0.0
    rudder_angle: float = 0.0
    parameters: Mapping[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class LinearModel:
    """A linearised model: the python-control StateSpace (signal labels = the model names
    with '.' -> '_', see `label`), the model names of its states, inputs and outputs, units
    of every named signal, the operating point and the vectors x0, u0, p it was taken at
    (model order)."""

    sys: control.StateSpace
    units: dict[str, str]
    point: OperatingPoint
    x0: np.ndarray
    u0: np.ndarray
    p: np.ndarray
    model: SymbolicModel

    states: tuple[str, ...] = ()
    inputs: tuple[str, ...] = ()
    outputs: tuple[str, ...] = ()

    def input_index(self, name: str) -> int:
        return _position(self.inputs, name, "input")

    def output_index(self, name: str) -> int:
        return _position(self.outputs, name, "output")

    def subsystem(self, inputs: Sequence[str], outputs: Sequence[str]) -> control.StateSpace:
        """The StateSpace from the named inputs to the named outputs (same states)."""
        iu = [self.input_index(n) for n in inputs]
        iy = [self.output_index(n) for n in outputs]
        s = self.sys
        return control.ss(s.A, s.B[:, iu], s.C[iy, :], s.D[np.ix_(iy, iu)],
                          states=list(s.state_labels), inputs=[label(n) for n in inputs],
                          outputs=[label(n) for n in outputs], name=s.name)


def label(name: str) -> str:
    """The python-control signal label of a model variable name ('.' is not allowed there):
    'fin.angle' -> 'fin_angle'."""
    return name.replace(".", "_")


def _position(names: Sequence[str], name: str, what: str) -> int:
    try:
        return list(names).index(name)
    except ValueError:
        raise SeakeepError(f"linear model has no {what} named '{name}' "
                           f"(available: {', '.join(names)})") from None


def default_inputs(model: SymbolicModel) -> list[str]:
    """Every model input except ship.speed (fixed by the operating point)."""
    return [v.name for v in model.inputs if v.name != "ship.speed"]


def default_outputs(model: SymbolicModel) -> list[str]:
    """motion.*, velocity.*, acceleration.* and the point.* outputs."""
    return [v.name for v in model.outputs if v.name.startswith(DEFAULT_OUTPUT_GROUPS)]


def _check_angle(model: SymbolicModel, p: np.ndarray, name: str, angle: float) -> None:
    limit = float(p[model.index("parameters", f"{name}.max_angle")])
    if not math.isfinite(angle) or abs(angle) >= limit:
        raise SeakeepError(f"operating point {name}.angle = {angle:g} rad: must be finite and "
                           f"inside the saturation limit +-{limit:g} rad (zero gain beyond it)")


def operating_vectors(model: SymbolicModel, point: OperatingPoint):
    """(x0, u0, p) of `point` in model order."""
    if not math.isfinite(point.speed):
        raise SeakeepError(f"operating point speed {point.speed}: must be finite (m/s)")
    p = model.defaults("parameters")
    for key, value in point.parameters.items():
        p[model.index("parameters", key)] = float(value)
    _check_angle(model, p, "fin", point.fin_angle)
    _check_angle(model, p, "rudder", point.rudder_angle)
    u0 = np.zeros(model.nu)
    u0[model.index("inputs", "ship.speed")] = point.speed
    u0[model.index("inputs", "fin.angle")] = point.fin_angle
    u0[model.index("inputs", "rudder.angle")] = point.rudder_angle
    return np.zeros(model.nx), u0, p


def linearize(model: SymbolicModel, point: OperatingPoint | None = None, *,
              inputs: Sequence[str] | None = None,
              outputs: Sequence[str] | None = None) -> LinearModel:
    """Linearise `model` at `point` (default: zero speed, head seas, actuators at 0).

    inputs/outputs: names of model inputs/outputs to keep (default: default_inputs/outputs).
    Returns a LinearModel whose .sys is a control.StateSpace with named states, inputs and
    outputs (SI units in .units).
    """
    point = point or OperatingPoint()
    x0, u0, p = operating_vectors(model, point)
    in_names = list(inputs) if inputs is not None else default_inputs(model)
    out_names = list(outputs) if outputs is not None else default_outputs(model)
    if "ship.speed" in in_names:
        raise SeakeepError("ship.speed is fixed by the operating point; it cannot be an input "
                           "of the linear model")
    iu = [model.index("inputs", n) for n in in_names]
    iy = [model.index("outputs", n) for n in out_names]
    a = np.asarray(model.ode_jac_x(x0, u0, p), dtype=float)
    b = np.asarray(model.ode_jac_u(x0, u0, p), dtype=float)[:, iu]
    c = np.asarray(model.out_jac_x(x0, u0, p), dtype=float)[iy, :]
    d = np.asarray(model.out_jac_u(x0, u0, p), dtype=float)[np.ix_(iy, iu)]
    states = [v.name for v in model.states]
    sys = control.ss(a, b, c, d, states=[label(n) for n in states],
                     inputs=[label(n) for n in in_names], outputs=[label(n) for n in out_names],
                     name=label(f"{model.info.get('database', 'ship')}_U{point.speed:g}"))
    units = {v.name: v.unit for v in (*model.states, *model.inputs, *model.outputs)}
    return LinearModel(sys=sys, units=units, point=point, x0=x0, u0=u0, p=p, model=model,
                       states=tuple(states), inputs=tuple(in_names), outputs=tuple(out_names))


def fin_moment_coefficient(model: SymbolicModel, point: OperatingPoint) -> float:
    """dK_fin/d fin.angle = 2 * 1/2 rho U|U| A CL_alpha lever (N.m/rad) of the model at
    `point` (the output fin.roll_moment differentiated by CasADi)."""
    x0, u0, p = operating_vectors(model, point)
    jac = np.asarray(model.out_jac_u(x0, u0, p))
    return float(jac[model.index("outputs", "fin.roll_moment"),
                     model.index("inputs", "fin.angle")])
