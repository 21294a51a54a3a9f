"""seakeep_model.analysis: linear analysis of the ship for naval architects and control
engineers, all from the one SymbolicModel (seakeep_model.symbolic).

    from seakeep_model.analysis import hull_model, linearize, OperatingPoint, modes
    hm = hull_model("wigley")                                  # strip model, database, model
    lin = linearize(hm.model, OperatingPoint(speed=6.0))       # lin.sys: control.StateSpace
    modes(lin); comparison(lin, hm.database, hm.hull)          # eigen-analysis vs 1-DOF
    wave_rao(lin, omega, 90.0); static_gain(lin, ["fin.angle"], ["motion.roll"])
    write_plots(hm.model, 6.0, "out/")                         # Bode, magnification, locus

Modules: hull_model (hull -> strip model, database, SymbolicModel; nominal actuators),
linearize (Jacobians -> named StateSpace), eigen (modes, rigid-body DOFs, 1-DOF estimates),
transfer (frequency responses, wave RAOs, magnification, static gains, fin feedback, fit-error
prediction), plots (PNG files), floquet (periodic orbits of the nonlinear model in regular
waves, monodromy by CasADi sensitivities, the parametric-roll stability map; imported from
seakeep_model.analysis.floquet, it pulls in the nonlinear model's tooling).
"""

from seakeep_model.analysis.eigen import Mode, comparison, modes, rigid_body_dofs, ship_mode
from seakeep_model.analysis.hull_model import HullModel, cached_hull_model, hull_model
from seakeep_model.analysis.linearize import LinearModel, OperatingPoint, linearize
from seakeep_model.analysis.plots import write_plots
from seakeep_model.analysis.transfer import (
    actuator_magnification,
    frequency_response,
    gain_for_roll_damping,
    static_gain,
    wave_magnification,
    wave_rao,
)

__all__ = [
    "HullModel",
    "LinearModel",
    "Mode",
    "OperatingPoint",
    "actuator_magnification",
    "cached_hull_model",
    "comparison",
    "frequency_response",
    "gain_for_roll_damping",
    "hull_model",
    "linearize",
    "modes",
    "rigid_body_dofs",
    "ship_mode",
    "static_gain",
    "wave_magnification",
    "wave_rao",
    "write_plots",
]
