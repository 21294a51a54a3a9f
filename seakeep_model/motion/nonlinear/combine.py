"""One SymbolicModel holding the linear (Cummins) model and the nonlinear heave-pitch-roll model,
switched by the Boolean parameter model.nonlinear (DESIGN: "model.nonlinear (Boolean)").

    model = combine_with_linear(build_model(db), build_nonlinear_model(hull))

* states: the linear model's, then the nonlinear model's renamed "nonlinear.<name>" (both
  have motion.heave, ...). The inactive model's states are frozen (derivative 0).
* inputs: the union by name; shared names (ship.speed, force.external.*) are one input. The
  linear model's internal excitation inputs stay; the nonlinear model's wave.amplitude,
  wave.omega, wave.heading become model inputs (the FMU runtime already reads them by role).
* parameters: the union by name, plus model.nonlinear (fixed; start `nonlinear`).
* outputs: the union by name; an output both models have is the active model's; one that
  only one model has is that model's value (frozen states of the inactive one: constant).
* excitation, radiation and any other field: the linear model's (the runtime needs them).
Waves: the regular wave inputs reach both models; the irregular sea (sea.* parameters) reaches
the linear model through its excitation.* inputs and the nonlinear model through its hidden
internal inputs wave.station.* (the sea at its stations, station_waves.py; filled by the
runtime once per stage time), so with model.nonlinear = 1 the nonlinear model feels the sea
and the regular wave together, as the linear model does.
"""

from __future__ import annotations

import dataclasses

import casadi as ca
import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.symbolic.model import SymbolicModel, Variable


def combine_with_linear(linear: SymbolicModel, nonlinear: SymbolicModel,
                        nonlinear_on: bool = False) -> SymbolicModel:
    """The switched model (see the module docstring)."""
    if any(v.name == "model.nonlinear" for v in linear.parameters + nonlinear.parameters):
        raise SeakeepError("combine_with_linear: a model already has model.nonlinear")
    nl_states = tuple(dataclasses.replace(v, name=f"nonlinear.{v.name}")
                      for v in nonlinear.states)
    states = tuple(linear.states) + nl_states

    def union(a, b):
        names = {v.name for v in a}
        return tuple(a) + tuple(v for v in b if v.name not in names)

    inputs = union(linear.inputs, nonlinear.inputs)
    flag = Variable("model.nonlinear", "1", "1: large-amplitude heave-pitch-roll model "
                    "(regular wave and irregular sea); 0: linear 6-DOF model",
                    float(bool(nonlinear_on)), "parameter", "fixed", 0.0, 1.0)
    params = union(linear.parameters, nonlinear.parameters) + (flag,)
    outputs = union(linear.outputs, nonlinear.outputs)

    x = ca.SX.sym("x", len(states))
    u = ca.SX.sym("u", len(inputs))
    p = ca.SX.sym("p", len(params))
    u_of = {v.name: u[k] for k, v in enumerate(inputs)}
    p_of = {v.name: p[k] for k, v in enumerate(params)}
    nxl = linear.nx
    xl, xn = x[:nxl], x[nxl:]
    ul = ca.vertcat(*[u_of[v.name] for v in linear.inputs])
    un = ca.vertcat(*[u_of[v.name] for v in nonlinear.inputs])
    pl = ca.vertcat(*[p_of[v.name] for v in linear.parameters])
    pn = ca.vertcat(*[p_of[v.name] for v in nonlinear.parameters])
    on = p_of["model.nonlinear"] > 0.5
    f_l = linear.ode(xl, ul, pl)
    f_n = nonlinear.ode(xn, un, pn)
    xdot = ca.vertcat(ca.if_else(on, ca.SX.zeros(nxl), f_l),
                      ca.if_else(on, f_n, ca.SX.zeros(nonlinear.nx)))
    y_l = linear.out(xl, ul, pl)
    y_n = nonlinear.out(xn, un, pn)
    idx_l = {v.name: k for k, v in enumerate(linear.outputs)}
    idx_n = {v.name: k for k, v in enumerate(nonlinear.outputs)}
    ys = []
    for v in outputs:
        if v.name in idx_l and v.name in idx_n:
            ys.append(ca.if_else(on, y_n[idx_n[v.name]], y_l[idx_l[v.name]]))
        elif v.name in idx_l:
            ys.append(y_l[idx_l[v.name]])
        else:
            ys.append(y_n[idx_n[v.name]])
    y = ca.vertcat(*ys)

    def fun(name, expr):
        return ca.Function(name, [x, u, p], [expr], ["x", "u", "p"], ["out"])

    def jac(name, expr, wrt):
        return ca.Function(name, [x, u, p], [ca.densify(ca.jacobian(expr, wrt))],
                           ["x", "u", "p"], ["d"])

    info = dict(linear.info or {})
    info["nonlinear"] = {k: v for k, v in (nonlinear.info or {}).items() if k != "points"}
    info["switch"] = "model.nonlinear (parameter, fixed)"
    return dataclasses.replace(
        linear, states=states, inputs=inputs, parameters=params, outputs=outputs,
        ode=fun("ode", xdot), ode_jac_x=jac("ode_jac_x", xdot, x),
        ode_jac_u=jac("ode_jac_u", xdot, u), out=fun("out", y),
        out_jac_x=jac("out_jac_x", y, x), out_jac_u=jac("out_jac_u", y, u), info=info)


def split_state(model: SymbolicModel, x: np.ndarray) -> dict[str, float]:
    """{state name: value} of a state vector (handy with the 'nonlinear.' prefixes)."""
    return {v.name: float(x[k]) for k, v in enumerate(model.states)}
