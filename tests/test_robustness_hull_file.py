"""Hull-file fuzzing beyond tests/test_hull_file.py (which covers wrong types of small values
and garbage TOML text): numeric extremes (1e308, 5e-324, -0.0, +-inf, nan, 2**63 - 1), unicode
names and keys, huge and ragged arrays, impossible values, and the whole path through
`seakeep hull FILE`: either a sane hull, or one clear HullFileError / SeakeepError line on
stderr with exit code 2 -- never a traceback, never a hull with impossible particulars."""

from __future__ import annotations

import math

import numpy as np
import pytest
import tomllib
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from seakeep_model.cli import main
from seakeep_model.errors import HullFileError, SeakeepError
from seakeep_model.hull import parse_hull

BOX = """
[ship]
name = "box"

[geometry]
kind = "box"
length = 20.0
beam = 4.0
draft = 1.0

[mass]
cog = [0.0, 0.0, 0.0]
gyradius = [1.5, 5.0, 5.0]
"""
BASE = tomllib.loads(BOX)

EXTREMES = [1e308, -1e308, 5e-324, -5e-324, -0.0, 0.0, math.inf, -math.inf, math.nan,
            2**63 - 1, -(2**63), 1e-300, 1e15, -1.0]
extreme = st.sampled_from(EXTREMES) | st.floats(allow_nan=True, allow_infinity=True)
unicode_text = st.text(st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=40)
# keys and names without control characters (with them: see the xfail test below)
printable_text = st.text(st.characters(codec="utf-8", exclude_categories=("Cc", "Cs")),
                         max_size=40)
value = st.one_of(extreme, unicode_text, st.lists(extreme, max_size=5),
                  st.lists(st.lists(extreme, max_size=3), max_size=3))
TABLE_KEYS = {
    "ship": ["name", "rho", "g", "depth"],
    "geometry": ["kind", "length", "beam", "draft", "block", "midship", "waterplane",
                 "n_stations", "stations"],
    "mass": ["mass", "cog", "gyradius", "inertia"],
    "roll_damping": ["extinction_a", "extinction_b", "fraction_of_critical"],
    "speeds": ["values"], "frequencies": ["values", "omega"], "points": ["bow"],
}
table_key = st.sampled_from([(t, k) for t, ks in TABLE_KEYS.items() for k in ks])


def known_bug(tk, v) -> bool:
    """Values of still-open bugs, skipped in the random tests (none left in parsing: the huge
    n_stations, huge gyradius/inertia, mass far from the displacement and sub-millimetre or
    denormal dimensions found here are now HullFileErrors)."""
    return False


def assert_sane(hull) -> None:
    """A hull that loaded must be physically possible (else the validation missed something)."""
    for x in (hull.length, hull.beam, hull.draft, hull.mass, hull.rho, hull.g):
        assert math.isfinite(x) and x > 0, (hull.name, x)
    assert np.all(np.isfinite(hull.cog)) and np.all(np.isfinite(hull.inertia))
    assert np.all(np.linalg.eigvalsh(hull.inertia) > 0)
    assert hull.hydrostatics.volume > 0 and math.isfinite(hull.hydrostatics.gm_t)


def load_or_error(data: dict) -> None:
    try:
        hull = parse_hull(data, source="fuzz")
    except HullFileError as exc:
        assert str(exc).startswith("fuzz") and "\n" not in str(exc).strip(), str(exc)
        return
    assert_sane(hull)


@settings(max_examples=200, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(tk=table_key, v=value)
def test_extreme_and_unicode_values_are_a_hull_file_error_or_a_sane_hull(tk, v):
    assume(not known_bug(tk, v))
    table, key = tk
    data = tomllib.loads(BOX)
    data.setdefault(table, {})[key] = v
    load_or_error(data)


@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(name=unicode_text, key=printable_text, v=value)
def test_unicode_names_and_unknown_keys(name, key, v):
    data = tomllib.loads(BOX)
    data["ship"]["name"] = name
    data["geometry"][key] = v
    load_or_error(data)


@settings(max_examples=40, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(drop=st.sets(table_key, min_size=1, max_size=4))
def test_missing_values(drop):
    data = tomllib.loads(BOX)
    for table, key in drop:
        data.get(table, {}).pop(key, None)
    load_or_error(data)


def test_unknown_key_with_a_newline_is_one_line():
    """Found by the fuzz test above: an unknown key was echoed raw (now repr-quoted)."""
    data = tomllib.loads(BOX)
    data["geometry"]["bad\nkey"] = 1.0
    load_or_error(data)


def test_huge_n_stations_is_a_hull_file_error():
    """Found by the fuzz test: 2**63 - 1 stations escaped as an IndexError (now bounded)."""
    data = tomllib.loads(BOX)
    data["geometry"]["n_stations"] = 2**63 - 1
    load_or_error(data)


# found by test_seakeep_hull_cli_one_line_no_traceback (300 examples): values that passed the
# hull file's checks but broke `seakeep hull` with a traceback (fixed; kept as regressions)
CLI_BUGS = [
    pytest.param("ship", "g", 5e-324, id="denormal g (now: g must be >= 0.1)"),
    pytest.param("geometry", "beam", 5.8e-234, id="tiny beam (now: >= 1 mm)"),
    pytest.param("mass", "mass", 1.0, id="mass 1 kg << displacement (now: 0.5..2 x)"),
    # a plain slender box (L/B = 82): motion/estimates.py _sectional_added_mass_function
    pytest.param("geometry", "length", 327.0,
                 id="box 327 x 4 x 1 m (pitch frequency above the close-fit range, now held)"),
]


def test_huge_gyradius_is_a_hull_file_error():
    """Found by the extreme-values test: gyradius [1e308]*3 gave an infinite inertia."""
    data = tomllib.loads(BOX)
    data["mass"]["gyradius"] = [1e308, 1e308, 1e308]
    load_or_error(data)


@pytest.mark.parametrize("table, key, v", CLI_BUGS)
def test_known_cli_tracebacks(table, key, v, tmp_path, capsys):
    data = tomllib.loads(BOX)
    data[table][key] = v
    path = tmp_path / "h.toml"
    path.write_text(_dumps(data))
    assert main(["hull", str(path)]) in (0, 2)   # a report, or one clear error


def test_huge_and_ragged_offsets_arrays():
    """10^5 stations of 3 points each, a ragged table and 10^6-element gyradius: each is one
    HullFileError or a sane hull, in bounded time (the test's own runtime)."""
    n = 100_000
    x = np.linspace(-10.0, 10.0, n)
    stations = [{"x": float(xi), "y": [0.0, 2.0, 2.0], "z": [1.0, 0.5, -1.0]} for xi in x]
    data = tomllib.loads(BOX)
    data["geometry"] = {"kind": "offsets", "stations": stations}
    load_or_error(data)
    data["geometry"]["stations"] = [{"x": 0.0, "y": [0.0, 2.0], "z": [1.0, 0.5, -1.0]}]
    load_or_error(data)
    data = tomllib.loads(BOX)
    data["mass"]["gyradius"] = [1.0] * 1_000_000
    load_or_error(data)


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(tk=table_key, v=value)
def test_seakeep_hull_cli_one_line_no_traceback(tk, v, tmp_path_factory, capsys):
    """Through `seakeep hull FILE` (in process): exit 0 with output, or exit 2 with exactly
    one line on stderr; any other exception escapes main() and fails the test."""
    assume(not known_bug(tk, v))
    table, key = tk
    data = tomllib.loads(BOX)
    data.setdefault(table, {})[key] = v
    path = tmp_path_factory.mktemp("hull") / "h.toml"
    path.write_text(_dumps(data), encoding="utf-8")
    code = main(["hull", str(path)])
    out = capsys.readouterr()
    if code == 0:
        assert out.out.strip()
    else:
        assert code == 2 and out.out == "", out
        assert len(out.err.strip().splitlines()) == 1 and "Traceback" not in out.err, out.err


def _dumps(data: dict) -> str:
    """A minimal TOML writer for the fuzzed documents (tables of scalars and arrays)."""
    def scalar(v) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, int):
            return str(v)
        if isinstance(v, float):
            return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) \
                else repr(v)
        if isinstance(v, str):
            return '"' + "".join(f"\\u{ord(c):04x}" if ord(c) < 32 or c in '"\\\x7f'
                                 else c for c in v) + '"'
        if isinstance(v, list):
            return "[" + ", ".join(scalar(x) for x in v) + "]"
        raise TypeError(type(v))
    out = []
    for table, body in data.items():
        out.append(f"[{table}]")
        out += [f'"{k}" = {scalar(v)}' for k, v in body.items()]
    return "\n".join(out) + "\n"


def test_the_toml_writer_round_trips():
    data = tomllib.loads(BOX)
    data["ship"]["name"] = 'é"\\\u2603\x00'
    data["mass"]["cog"] = [5e-324, -0.0, 1e308]
    assert tomllib.loads(_dumps(data)) == data


def test_errors_are_seakeep_errors():
    assert issubclass(HullFileError, SeakeepError)
