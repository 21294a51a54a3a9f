"""build_from_hull: a hull (built-in name, path or Hull) -> strip-theory database ->
SymbolicModel -> .fmu."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from build_fmu.build import build_fmu


def model_from_hull(hull, progress: Callable[[str], None] | None = None):
    """The SymbolicModel of a hull: strip theory (seakeep_model.strip.build.hydro_database)
    and ModelOptions.from_hull (the hull's named points, fins and rudder)."""
    from seakeep_model.hull import load_hull
    from seakeep_model.strip.build import hydro_database
    from seakeep_model.symbolic import ModelOptions, build_model

    say = progress or (lambda _msg: None)
    if isinstance(hull, str | Path):
        say(f"loading hull {hull}")
        hull = load_hull(str(hull))
    say(f"strip theory for {hull.name} (sections, radiation, excitation)")
    db = hydro_database(hull)
    say("fitting the radiation state space and building the CasADi model")
    return build_model(db, ModelOptions.from_hull(hull))


def build_from_hull(hull, out_path, fmi_version: int = 2,
                    progress: Callable[[str], None] | None = None, **kwargs) -> Path:
    """Build the .fmu of `hull` (built-in name such as "wigley", a hull file path, or a Hull)."""
    model = model_from_hull(hull, progress)
    return build_fmu(model, out_path, fmi_version, progress=progress, **kwargs)
