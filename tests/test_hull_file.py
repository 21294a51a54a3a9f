"""The TOML hull file: built-ins, offsets (inline and CSV), optional tables, and validation."""

import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from seakeep_model.errors import HullFileError
from seakeep_model.hull import builtin_names, load_hull, loads_hull, parse_hull
from seakeep_model.units import KNOT

MINIMAL = """
[ship]
name = "wigley-100"

[geometry]
kind = "wigley"
length = 100.0
beam = 10.0
draft = 6.25

[mass]
cog = [0.0, 0.0, 2.0]
gyradius = [3.5, 25.0, 25.0]
"""


def _error(text: str) -> str:
    with pytest.raises(HullFileError) as info:
        loads_hull(text, source="test.toml")
    return str(info.value)


def test_builtins_load_and_follow_the_interface():
    assert set(builtin_names()) >= {"wigley", "box", "lewis", "book_model"}
    for name in builtin_names():
        hull = load_hull(name)
        assert np.all(np.diff(hull.stations) > 0)  # aft -> forward
        assert hull.mass > 0 and hull.cog.shape == (3,) and hull.inertia.shape == (3, 3)
        np.testing.assert_allclose(hull.inertia, np.diag(hull.mass * hull.gyradius**2))
        assert math.isinf(hull.depth) and hull.rho > 0 and hull.g > 0
        for s in hull.sections:
            assert np.all(np.diff(s.z) < 0) and np.all(s.y >= 0)


def test_minimal_file_defaults():
    hull = loads_hull(MINIMAL)
    assert (hull.rho, hull.g, hull.depth) == (1025.0, 9.81, math.inf)
    assert len(hull.sections) == 21 and hull.moulded_depth == pytest.approx(1.6 * 6.25)
    assert hull.mass == pytest.approx(hull.hydrostatics.displacement)
    assert hull.roll_damping is None and hull.fins is None and hull.points == {}


def test_optional_tables():
    text = MINIMAL + """
[roll_damping]
extinction_a = 0.3
extinction_b = 0.01
[roll_damping.bilge_keels]
span = 0.4
length = 25.0
position = [0.0, 4.5, 5.5]
[fins]
area = 2.0
lift_slope = 3.0
position = [10.0, 5.0, 4.0]
max_angle_deg = 25.0
[rudder]
area = 5.0
lift_slope = 2.5
position = [-50.0, 0.0, 4.0]
max_angle_deg = 35
[points]
bow = [50.0, 0.0, -3.0]
[speeds]
knots = [0, 10, 20]
[frequencies]
min = 0.2
max = 2.0
count = 10
"""
    hull = loads_hull(text)
    assert hull.roll_damping.extinction_a == 0.3 and hull.roll_damping.bilge_keels.span == 0.4
    assert hull.fins.max_angle == pytest.approx(math.radians(25.0))
    assert hull.rudder.max_angle_deg == pytest.approx(35.0)
    np.testing.assert_allclose(hull.points["bow"], [50.0, 0.0, -3.0])
    np.testing.assert_allclose(hull.speeds.values, np.array([0, 10, 20]) * KNOT)
    assert hull.frequencies.omega.size == 10 and hull.frequencies.omega[-1] == 2.0


def test_inertia_matrix_instead_of_gyradius():
    inertia = "inertia = [[2.45e7, 0, 0], [0, 1.25e9, 0], [0, 0, 1.25e9]]"
    text = MINIMAL.replace("gyradius = [3.5, 25.0, 25.0]", "mass = 2.0e6\n" + inertia)
    hull = loads_hull(text)
    np.testing.assert_allclose(hull.gyradius, [3.5, 25.0, 25.0])


OFFSETS = """
[ship]
name = "barge-offsets"
[geometry]
kind = "offsets"
{geometry}
[mass]
cog = [0.0, 0.0, 0.0]
gyradius = [2.0, 5.0, 5.0]
"""


def test_offsets_inline_csv_and_box_agree(tmp_path):
    """The same 20 x 4 x 1 m barge (2 m deep) as inline points, as a CSV and as kind = box."""
    xs = [-10.0, 0.0, 10.0]
    inline = "\n".join(
        f"[[geometry.stations]]\nx = {x}\npoints = [[2.0, -1.0], [2.0, 1.0]]"  # deck first
        for x in xs)
    csv_rows = "x,y,z\n# keel first here\n" + "".join(f"{x},2.0,1.0\n{x},2.0,-1.0\n" for x in xs)
    (tmp_path / "barge.csv").write_text(csv_rows)
    (tmp_path / "barge.toml").write_text(OFFSETS.format(geometry='csv = "barge.csv"'))
    a = loads_hull(OFFSETS.format(geometry=inline))
    b = load_hull(tmp_path / "barge.toml")  # CSV path relative to the hull file
    c = loads_hull(MINIMAL.replace('kind = "wigley"', 'kind = "box"')
                   .replace("100.0", "20.0").replace("10.0", "4.0").replace("6.25", "1.0")
                   .replace('draft = 1.0', 'draft = 1.0\ndepth = 2.0\nn_stations = 3'))
    for h in (a, b):
        assert (h.length, h.beam, h.draft, h.moulded_depth) == (20.0, 4.0, 1.0, 2.0)
        assert h.hydrostatics.volume == pytest.approx(80.0, rel=1e-12)
        assert h.hydrostatics.gm_t == pytest.approx(c.hydrostatics.kb + c.hydrostatics.bm_t
                                                    - 1.0, rel=1e-12)  # KG = T
    assert c.hydrostatics.volume == pytest.approx(80.0, rel=1e-12)


def test_offsets_lewis_stations_book_model():
    hull = load_hull("book_model")
    assert len(hull.sections) == 5
    assert hull.sections[0].area == 0.0 and hull.sections[-1].area == 0.0  # AP, FP
    ft2 = 0.3048**2
    assert hull.sections[1].area / ft2 == pytest.approx(2.752, rel=1e-9)  # station 15
    assert hull.sections[2].area / ft2 == pytest.approx(2.944, rel=1e-9)  # midship


@pytest.mark.parametrize("edit, pattern", [
    (("[mass]\ncog", "[mass]\nmass = -1.0\ncog"), r"\[mass\] mass: must be > 0"),
    (('name = "wigley-100"', ""), r"\[ship\] name: missing"),
    (("draft = 6.25", "draft = -6.25"), r"\[geometry\] draft: must be > 0"),
    (("draft = 6.25", "draft = 0"), r"\[geometry\] draft: must be > 0"),
    (("draft = 6.25", 'draft = "deep"'), r"\[geometry\] draft: expected a number, got a string"),
    (("draft = 6.25", "draft = true"), r"\[geometry\] draft: expected a number, got a boolean"),
    (('kind = "wigley"', 'kind = "wigly"'), r'unknown kind "wigly" \(did you mean "wigley"\?\)'),
    (("beam = 10.0", "bream = 10.0"), r'bream: unknown key \(did you mean "beam"\?\)'),
    (("[mass]", "[mas]"), r'\[mas\]: unknown table \(did you mean "mass"\?\)'),
    (("gyradius = [3.5, 25.0, 25.0]", "gyradius = [3.5, 25.0]"), r"expected 3 numbers, got 2"),
    (("gyradius = [3.5, 25.0, 25.0]", ""), r"exactly one of gyradius"),
    (("gyradius = [3.5, 25.0, 25.0]", "gyradius = [0.0, 25.0, 25.0]"), r"must be > 0"),
    (("draft = 6.25", "draft = 6.25\ndepth = 3.0"), r"moulded depth .* less than the draft"),
    (("cog = [0.0, 0.0, 2.0]", "cog = [0.0, 0.0, nan]"), r"\[mass\] cog: must be finite"),
    (("length = 100.0", "length = 100.0\nn_stations = 2"), r"n_stations: must be >= 3"),
])
def test_validation_messages_name_key_and_reason(edit, pattern):
    message = _error(MINIMAL.replace(*edit))
    assert message.startswith("test.toml: ")
    assert re.search(pattern, message), message


def test_bad_toml_reports_the_line():
    message = _error(MINIMAL.replace("beam = 10.0", "beam = = 10.0"))
    assert "invalid TOML" in message and "line 8" in message


def test_non_monotonic_stations():
    geometry = "\n".join(f"[[geometry.stations]]\nx = {x}\npoints = [[1.0, 1.0], [1.0, -1.0]]"
                         for x in (0.0, 5.0, 3.0))
    message = _error(OFFSETS.format(geometry=geometry))
    assert "x must increase strictly" in message and "x = 3" in message


def test_non_monotonic_points():
    geometry = "\n".join(
        f"[[geometry.stations]]\nx = {x}\npoints = [[1.0, 1.0], [1.0, -1.0], [1.0, 0.5]]"
        for x in (0.0, 5.0))
    assert "z must be strictly monotonic" in _error(OFFSETS.format(geometry=geometry))


def test_csv_missing_and_malformed(tmp_path):
    (tmp_path / "h.toml").write_text(OFFSETS.format(geometry='csv = "nothere.csv"'))
    with pytest.raises(HullFileError, match=r"\[geometry\] csv: file not found: .*nothere.csv"):
        load_hull(tmp_path / "h.toml")
    (tmp_path / "bad.csv").write_text("# offsets\nx,y,z\n0,1,1\n0,1,oops\n")
    (tmp_path / "h.toml").write_text(OFFSETS.format(geometry='csv = "bad.csv"'))
    with pytest.raises(HullFileError, match=r"bad.csv line 4: expected three numbers"):
        load_hull(tmp_path / "h.toml")


def test_unknown_builtin_and_missing_path():
    with pytest.raises(HullFileError, match=r'"wiggly" is neither .* \(did you mean "wigley"\?\)'):
        load_hull("wiggly")
    with pytest.raises(HullFileError, match=r"no such hull file"):
        load_hull("/nonexistent/ship.toml")


def test_lewis_midship_outside_range():
    text = MINIMAL.replace('kind = "wigley"', 'kind = "lewis"\nblock = 0.2\nmidship = 0.25\n'
                           'waterplane = 0.7')
    assert "outside the Lewis-form range" in _error(text)


# -- property-based: garbage never escapes as anything but HullFileError ------------------
toml_scalars = st.one_of(st.integers(-10, 10), st.floats(allow_nan=True), st.text(max_size=5),
                         st.booleans())
toml_values = st.recursive(toml_scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=4)),
    max_leaves=12)
keys = st.sampled_from(["name", "rho", "g", "depth", "kind", "length", "beam", "draft",
                        "block", "midship", "waterplane", "stations", "points", "csv", "x",
                        "mass", "cog", "gyradius", "inertia", "n_stations", "area", "omega"])


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(table=st.sampled_from(["ship", "geometry", "mass", "fins", "speeds", "frequencies",
                              "roll_damping", "points"]),
       key=keys, value=toml_values)
def test_wrong_types_give_hull_file_error(table, key, value):
    data = loads_hull.__globals__["tomllib"].loads(MINIMAL)
    data.setdefault(table, {})[key] = value
    try:
        parse_hull(data, source="fuzz")
    except HullFileError:
        pass


@settings(max_examples=150, deadline=None)
@given(text=st.text(max_size=200))
def test_garbage_toml_gives_hull_file_error(text):
    try:
        loads_hull(text, source="fuzz")
    except HullFileError:
        pass


LEWIS = MINIMAL.replace('kind = "wigley"', 'kind = "lewis"\nblock = 0.6\nmidship = 0.98\n'
                        'waterplane = 0.75')


@pytest.mark.parametrize("edit, pattern", [
    (("block = 0.6", "block = 0.99"), r"block: must be less than midship"),
    (("waterplane = 0.75", "waterplane = 1.0"), r"waterplane: must be < 1"),
    (("midship = 0.98", ""), r"\[geometry\] midship: missing"),
    (("waterplane = 0.75", "waterplane = 0.75\nlcb = 30.0"), r"lcb: an LCB of .* out of reach"),
    # fuller than the waterplane allows: the clamped end sections cap the block at 0.745
    # (it used to be built silently with that block)
    (("block = 0.6", "block = 0.8"),
     r"\[geometry\] block 0.8 \(with an LCB of 0 m\) is out of reach: the nearest hull has "
     r"block 0.745\d*; .*a larger waterplane coefficient"),
])
def test_lewis_validation(edit, pattern):
    assert re.search(pattern, _error(LEWIS.replace(*edit)))


@pytest.mark.parametrize("table, pattern", [
    ("[roll_damping]\nextinction_a = 0.3\nfraction_of_critical = 0.05", r"not both"),
    ("[roll_damping]\nextinction_b = 0.01", r"extinction_a: missing"),
    ("[roll_damping]\nfraction_of_critical = 1.0", r"must be < 1"),
    ("[roll_damping]\n", r"\[roll_damping\]: empty"),
    ("[fins]\narea = 1.0\nlift_slope = 3.0\nposition = [0, 1, 2]\nmax_angle = 0.4",
     r'max_angle: unknown key \(did you mean "max_angle_deg"\?\)'),
    ("[speeds]\nvalues = [5.0, 2.0]", r"\[speeds\] values: values must increase"),
    ("[frequencies]\nomega = [0.0, 1.0]", r"frequencies must be > 0"),
    ("[points]\nbow = [1.0, 2.0]", r"\[points\] bow: expected 3 numbers"),
])
def test_optional_table_validation(table, pattern):
    assert re.search(pattern, _error(MINIMAL + table))
