"""build_from_hull: a hull (built-in name, path or Hull) -> strip-theory database ->
SymbolicModel -> .fmu."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from build_fmu.build import build_fmu

MODELS = ("linear", "nonlinear", "combined")

# Defaults of the FMU parameters model.spring.period_s (s) and model.spring.damping_ratio.
# Strip theory gives sway and yaw no restoring and, at forward speed, a destabilising Munk
# yaw moment (the wigley's free linear model has a real sway-yaw eigenvalue of +0.05 1/s at
# 3 m/s), so a free FMU drifts or diverges in a long co-simulation. The weak spring keeps it
# bounded (the spring also cancels the negative static yaw stiffness). Measured on the wigley
# (seakeep_model.analysis, mu = 120 deg, 0-9.4 m/s): 300 s with damping ratio 0.1 is stable at
# every speed (slowest mode -0.0005..-0.0013 1/s) and changes roll and sway by at most 3 % at
# the (potential-damped, very sharp) roll resonance and < 1 % elsewhere; a stiffer 60 s / 0.7
# spring cut the resonant roll by half through the sway-roll coupling. Set the period to 0 in
# the FMU, or pass spring_period_s=0, for the free ship. The analysis tools keep it off.
FMU_SPRING_PERIOD_S = 300.0
FMU_SPRING_DAMPING_RATIO = 0.1


def model_from_hull(hull, progress: Callable[[str], None] | None = None,
                    kind: str = "linear", spring_period_s: float = FMU_SPRING_PERIOD_S,
                    sea_basis: int | None = None):
    """The SymbolicModel of a hull.

    kind "linear": strip theory (seakeep_model.strip.build.hydro_database), the 6-DOF Cummins
    model with ModelOptions.from_hull (the hull's named points, fins and rudder); regular and
    irregular seas. kind "nonlinear": the large-amplitude heave-pitch-roll model of
    seakeep_model.motion.nonlinear (one regular wave; its generated C is large, the build
    takes minutes). kind "combined": both in one FMU, switched by the Boolean parameter
    model.nonlinear (seakeep_model.motion.nonlinear.combine_with_linear; default linear).
    sea_basis: the nonlinear model's number of basis wave numbers for the irregular sea
    (NonlinearOptions.wave_basis; None: its default 5; 0: no internal sea, the regular-wave
    inputs only, a smaller and faster model).
    """
    from seakeep_model.errors import SeakeepError
    from seakeep_model.hull import load_hull

    if kind not in MODELS:
        raise SeakeepError(f"model kind '{kind}': expected one of {', '.join(MODELS)}")
    if sea_basis is not None and kind == "linear":
        raise SeakeepError("sea_basis: the linear model has no station sea (nonlinear or "
                           "combined only)")
    say = progress or (lambda _msg: None)
    if isinstance(hull, str | Path):
        say(f"loading hull {hull}")
        hull = load_hull(str(hull))
    nonlinear = None
    if kind in ("nonlinear", "combined"):
        from seakeep_model.motion.nonlinear import NonlinearOptions, build_nonlinear_model

        say(f"nonlinear heave-pitch-roll model of {hull.name} (immersion tables, CasADi)")
        opt = NonlinearOptions() if sea_basis is None else NonlinearOptions(
            wave_basis=int(sea_basis))
        nonlinear = build_nonlinear_model(hull, opt)
        if kind == "nonlinear":
            return nonlinear
    from seakeep_model.strip.build import hydro_database
    from seakeep_model.symbolic import ModelOptions, build_model

    say(f"strip theory for {hull.name} (sections, radiation, excitation)")
    db = hydro_database(hull)
    say("fitting the radiation state space and building the CasADi model")
    linear = build_model(db, ModelOptions.from_hull(hull, spring_period_s=spring_period_s,
                                                       spring_damping_ratio=FMU_SPRING_DAMPING_RATIO))
    if nonlinear is None:
        return linear
    from seakeep_model.motion.nonlinear import combine_with_linear

    return combine_with_linear(linear, nonlinear)


def build_from_hull(hull, out_path, fmi_version: int = 2,
                    progress: Callable[[str], None] | None = None, kind: str = "linear",
                    spring_period_s: float = FMU_SPRING_PERIOD_S, sea_basis: int | None = None,
                    **kwargs) -> Path:
    """Build the .fmu of `hull` (built-in name such as "wigley", a hull file path, or a Hull);
    kind "linear", "nonlinear" or "combined" and sea_basis as in model_from_hull;
    spring_period_s the default of model.spring.period_s (0 = off); kwargs go to build_fmu."""
    model = model_from_hull(hull, progress, kind, spring_period_s, sea_basis)
    return build_fmu(model, out_path, fmi_version, progress=progress, **kwargs)


def build_from_hydro(hull, hydro, out_path, fmi_version: int = 2,
                     progress: Callable[[str], None] | None = None,
                     spring_period_s: float = FMU_SPRING_PERIOD_S, **kwargs) -> Path:
    """Build the .fmu from a panel code's database instead of strip theory.

    hydro: a Capytaine dataset (netCDF) or a WAMIT output set (.1/.3/.hst + mass TOML); see
    seakeep_model.hydro_import. The hull file still gives the named points, fins, rudder and
    water depth. Zero speed only (panel-code data carry no forward-speed terms).
    """
    from seakeep_model.hull import load_hull
    from seakeep_model.hydro_import import load_hydro_with_report
    from seakeep_model.symbolic import ModelOptions, build_model

    say = progress or (lambda _msg: None)
    if isinstance(hull, str | Path):
        say(f"loading hull {hull}")
        hull = load_hull(str(hull))
    say(f"importing the hydrodynamic database {hydro}")
    db, report = load_hydro_with_report(hydro, name=hull.name)
    say(f"imported: {report.text()}")
    say("fitting the radiation state space and building the CasADi model")
    model = build_model(db, ModelOptions.from_hull(hull, spring_period_s=spring_period_s,
                                                       spring_damping_ratio=FMU_SPRING_DAMPING_RATIO))
    return build_fmu(model, out_path, fmi_version, progress=progress, **kwargs)
