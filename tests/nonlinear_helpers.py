"""Hull of the nonlinear tests: the Wigley form with a shallow draft and freeboard (L 100 m,
B 10 m, T 4 m, depth 12 m) so that moderate waves emerge the bow; `shallow_wigley(n)` gives
its TOML with n stations (None: the default 21)."""

from __future__ import annotations


def shallow_wigley(n_stations: int | None = None) -> str:
    """TOML text of the shallow Wigley hull (name 'wigley-shallow' or 'wigley-shallow-<n>')."""
    name = "wigley-shallow" if n_stations is None else f"wigley-shallow-{n_stations}"
    stations = "" if n_stations is None else f"n_stations = {n_stations}\n"
    return f"""
[ship]
name = "{name}"
[geometry]
kind = "wigley"
length = 100.0
beam = 10.0
draft = 4.0
depth = 12.0
{stations}[mass]
cog = [0.0, 0.0, 0.0]
gyradius = [3.5, 25.0, 25.0]
"""


SHALLOW_WIGLEY = shallow_wigley()
