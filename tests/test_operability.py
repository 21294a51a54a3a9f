"""Operability: criteria and scatter files, MSI, closed-form limiting Hs, operability sums.

Physics checked: the limiting Hs scales exactly with a limit (linear responses), a response
at the limiting Hs equals the limit when recomputed by the strip.statistics module (another
code path), a criterion never exceeded gives 100 %, operability is monotone in a limit, roll
limits bite in beam seas and not in head seas, the MSI formula's published constants, and
the occurrence weighting. Bad files give errors naming the key.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from seakeep_model.cli import main
from seakeep_model.errors import SeakeepError
from seakeep_model.operability import (
    CriteriaFileError,
    ScatterFileError,
    heading_weights,
    load_criteria,
    load_scatter,
    loads_criteria,
    loads_scatter,
    loads_scatter_csv,
    motion_sickness_incidence,
    msi_limit_acceleration,
    resolve,
)
from seakeep_model.operability.cell import CellResult, evaluate_cell
from seakeep_model.operability.sweep import assemble, prepare

SMALL_SCATTER = """
[scatter]
name = "test sea"
source = "made up for the tests"
spectrum = "jonswap"
hs = [1.0, 3.0, 5.0]
tp = [7.0, 9.0, 11.0, 13.0]
occurrence = [[10, 20, 5, 0], [5, 20, 20, 5], [0, 5, 5, 5]]
"""

CRITERIA = """
[set]
name = "test set"
source = "tests"
[[criterion]]
name = "roll"
quantity = "roll"
statistic = "rms"
unit = "deg"
limit = 6.0
[[criterion]]
name = "pitch"
quantity = "pitch"
statistic = "significant_amplitude"
unit = "deg"
limit = 3.0
[[criterion]]
name = "acc bow"
quantity = "vertical_acceleration"
point = "bow"
statistic = "rms"
unit = "g"
limit = 0.2
[[criterion]]
name = "slamming"
quantity = "slamming"
point = { from_fp = 0.1 }
statistic = "probability"
unit = "1"
limit = 0.03
[[criterion]]
name = "wetness per hour"
quantity = "deck_wetness"
point = "fp"
statistic = "per_hour"
unit = "1/h"
limit = 30.0
[[criterion]]
name = "msi"
quantity = "msi"
point = "bridge"
statistic = "percent"
unit = "%"
limit = 20.0
"""

SPEEDS = [0.0, 5.0]
HEADINGS = [90.0, 180.0]


@pytest.fixture(scope="module")
def setup():
    """The wigley hull, a small sea and the sweep pieces, prepared once (StripModel)."""
    scatter = loads_scatter(SMALL_SCATTER)
    criteria = loads_criteria(CRITERIA)
    omega = np.linspace(0.25, 2.5, 46)
    hull, speeds, headings, omega, offsets, weights, resolved, spectra, model = prepare(
        "wigley", scatter, criteria, SPEEDS, HEADINGS, omega)
    return {"hull": hull, "scatter": scatter, "criteria": criteria, "speeds": speeds,
            "headings": headings, "omega": omega, "offsets": offsets, "weights": weights,
            "resolved": resolved, "spectra": spectra, "model": model}


def _cell(s, speed_index, heading_index, resolved=None):
    return evaluate_cell(s["model"], s["omega"], float(s["speeds"][speed_index]),
                         float(s["headings"][heading_index]), s["offsets"], s["weights"],
                         s["resolved"] if resolved is None else resolved, s["spectra"],
                         speed_index, heading_index)


def _sweep(s, criteria=None):
    resolved = s["resolved"] if criteria is None else resolve(criteria, s["hull"])
    cells = [_cell(s, i, j, resolved) for i in range(len(s["speeds"]))
             for j in range(len(s["headings"]))]
    return assemble(s["hull"], s["scatter"], criteria or s["criteria"], resolved, s["speeds"],
                    s["headings"], s["omega"], cells, {})


# -- closed-form limiting Hs ---------------------------------------------------------------
def test_doubling_a_limit_doubles_the_limiting_hs_exactly(setup):
    """Responses are linear in Hs, so Hs_lim = limit / response(1 m): doubling the limit
    doubles Hs_lim. Scaling by 2 is exact in IEEE arithmetic, so the comparison is exact."""
    base = _cell(setup, 1, 0)
    crit2 = setup["criteria"].replace_limit("roll", 12.0).replace_limit("acc bow", 0.4)
    doubled = _cell(setup, 1, 0, resolve(crit2, setup["hull"]))
    for name in ("roll", "acc bow"):
        k = setup["criteria"].names.index(name)
        assert np.all(np.isfinite(base.hs_limit[k]))
        assert np.array_equal(doubled.hs_limit[k], 2.0 * base.hs_limit[k])
    # a factor 3 is not exact in binary: one rounding in each of two divisions (2 ulp)
    crit3 = setup["criteria"].replace_limit("roll", 18.0)
    tripled = _cell(setup, 1, 0, resolve(crit3, setup["hull"]))
    np.testing.assert_allclose(tripled.hs_limit[0], 3.0 * base.hs_limit[0], rtol=4e-16)


def test_response_at_the_limiting_hs_equals_the_limit_by_strip_statistics(setup):
    """Recompute roll rms, bow acceleration and Ochi slamming at Hs = Hs_lim with
    strip.statistics (xarray code path, its own heading handling): they equal the limits.
    Same Simpson rule on the same grid, so agreement to rounding (1e-9)."""
    from seakeep_model.strip.rao import point_motion, solve_rao
    from seakeep_model.strip.statistics import (
        deck_wetness_and_slamming,
        response_statistics,
    )

    s = setup
    cell = _cell(s, 1, 0)                                  # U = 5 m/s, beam seas
    ds = solve_rao(s["model"], s["omega"], [90.0], [5.0])
    names = s["criteria"].names
    by = {rc.name: rc for rc in s["resolved"]}
    for t, tp in enumerate(s["scatter"].tp):
        hs = cell.hs_limit[names.index("roll"), t]
        st = response_statistics(ds["rao"].sel(dof="roll"), ds["omega_e"], hs, tp,
                                 "jonswap", 3.3, direction_deg=90.0)
        assert math.isclose(float(np.sqrt(st["m0"]).squeeze()), math.radians(6.0),
                            rel_tol=1e-9)
        hs = cell.hs_limit[names.index("acc bow"), t]
        acc = point_motion(ds, by["acc bow"].point)["acceleration"].sel(axis="z")
        st = response_statistics(acc, ds["omega_e"], hs, tp, "jonswap", 3.3, 90.0)
        assert math.isclose(float(np.sqrt(st["m0"]).squeeze()), 0.2 * 9.81, rel_tol=1e-9)
        rc = by["slamming"]
        hs = cell.hs_limit[names.index("slamming"), t]
        sl = deck_wetness_and_slamming(ds, rc.point, 3.75, rc.draft, hs, tp, rc.length,
                                       "jonswap", 3.3, 90.0)
        assert math.isclose(float(sl["p_slamming"].squeeze()), 0.03, rel_tol=1e-9)
        rc = by["wetness per hour"]
        hs = cell.hs_limit[names.index("wetness per hour"), t]
        if np.isfinite(hs):
            wet = deck_wetness_and_slamming(ds, rc.point, rc.freeboard, 1.0, hs, tp,
                                            rc.length, "jonswap", 3.3, 90.0)
            assert math.isclose(float(wet["deck_wetness_per_hour"].squeeze()), 30.0,
                                rel_tol=1e-9)


def test_msi_at_the_limiting_hs_equals_the_limit(setup):
    """MSI recomputed from the moments at Hs_lim is the 20 % limit (round trip of the
    closed form; 1e-9: floating point only)."""
    from seakeep_model.operability.cell import _transfer, moments
    from seakeep_model.strip.rao import solve_rao

    s = setup
    k = s["criteria"].names.index("msi")
    rc = s["resolved"][k]
    cell = _cell(s, 0, 1)                                 # U = 0, head seas
    ds = solve_rao(s["model"], s["omega"], [180.0], [0.0])
    m = moments(_transfer(rc, ds, {}), ds["omega_e"].values[0], s["weights"], s["omega"],
                s["spectra"])
    hs = cell.hs_limit[k]
    a = math.sqrt(2 / math.pi) * np.sqrt(m[4]) * hs
    we = np.sqrt(m[4] / m[2])
    np.testing.assert_allclose(motion_sickness_incidence(a, we), 20.0, rtol=1e-9)


def test_a_criterion_never_exceeded_gives_100_percent(setup):
    """Roll in head seas at zero speed (a symmetric ship does not roll: RAO ~ 1e-16) and a
    huge limit elsewhere: operability 100 % of the time."""
    s = setup
    only_roll = s["criteria"].subset(["roll"])
    res = _sweep(s, only_roll)
    assert res.operability[0, 1] == 100.0                      # U = 0, head seas
    huge = only_roll.replace_limit("roll", 1e9)
    res = _sweep(s, huge)
    assert np.all(res.operability == 100.0)
    assert np.all(res.operable)
    # an all-zero response (no energy in the sea at all) is never exceeded: inf, governing None
    zero = {**s, "spectra": np.zeros_like(s["spectra"])}
    cell = _cell(zero, 0, 1)
    assert np.all(np.isinf(cell.hs_limit))
    res = assemble(s["hull"], s["scatter"], s["criteria"], s["resolved"], np.array([0.0]),
                   np.array([180.0]), s["omega"], [replace(cell, speed_index=0,
                                                           heading_index=0)], {})
    assert res.operability[0, 0] == 100.0
    assert res.governing_names()[0][0] == [None] * len(s["scatter"].tp)


def test_operability_is_monotone_in_the_limit(setup):
    """Raising a limit can only add operable sea states; over 1..20 deg rms roll in beam
    seas operability rises from (near) 0 towards 100 % and never falls."""
    s = setup
    crit = s["criteria"].subset(["roll"])
    values = []
    for lim in np.linspace(0.25, 20.0, 12):
        values.append(_sweep(s, crit.replace_limit("roll", lim)).operability[1, 0])
    values = np.array(values)
    assert np.all(np.diff(values) >= 0)
    assert values[-1] > values[0]


def test_roll_limits_bite_in_beam_seas_not_head_seas(setup):
    """With a roll criterion only: limiting Hs in beam seas is below head seas at every Tp
    and speed, and operability is lower."""
    res = _sweep(setup, setup["criteria"].subset(["roll"]))
    beam, head = 0, 1
    assert np.all(res.limiting_hs[:, beam] < res.limiting_hs[:, head])
    assert np.all(res.operability[:, beam] < res.operability[:, head])


def test_operability_is_the_occurrence_weighted_share(setup):
    """Hand-made cells: limiting Hs 2 m at every Tp for one criterion, 4 m / inf for the
    other; sea states with Hs <= limit count with their probability."""
    s = setup
    sc = s["scatter"]
    p = sc.probability                                         # hs = 1, 3, 5 m
    crit = s["criteria"].subset(["roll", "pitch"])
    resolved = resolve(crit, s["hull"])
    nt = len(sc.tp)
    lim = np.array([[2.0] * nt, [4.0, 4.0, np.inf, np.inf]])
    cells = [CellResult(0, 0, lim, np.zeros_like(lim))]
    res = assemble(s["hull"], sc, crit, resolved, np.array([0.0]), np.array([180.0]),
                   s["omega"], cells, {})
    assert res.operability[0, 0] == pytest.approx(100 * p[0].sum(), rel=1e-12)
    expect_pitch = 100 * (p[:2].sum() + p[2, 2:].sum())
    assert res.operability_by_criterion[0, 0, 1] == pytest.approx(expect_pitch, rel=1e-12)
    assert np.all(res.governing == 0)


def test_heading_weights_uniform_circle():
    """0..180 by 15 deg stand for 24 equal sectors of the circle: ends 1/24, others 2/24."""
    w = heading_weights(np.arange(0.0, 181.0, 15.0))
    np.testing.assert_allclose(w, np.r_[1, [2] * 11, 1] / 24.0, rtol=1e-14)


def test_short_crested_sea_rolls_the_ship_in_head_seas(setup):
    """With cos-2s spreading (s = 2) energy arrives off the bow, so roll in head seas
    becomes finite; a long-crested head sea gives (numerically) none."""
    s = setup
    crest = replace(s["scatter"], spreading=2.0)
    hull, sp, hd, om, off, wts, res_c, spec, model = prepare(
        s["hull"], crest, s["criteria"].subset(["roll"]), [0.0], [180.0], s["omega"])
    assert len(off) > 1 and math.isclose(wts.sum(), 1.0, rel_tol=1e-12)
    cell = evaluate_cell(model, om, 0.0, 180.0, off, wts, res_c, spec)
    long = _cell(s, 0, 1)
    assert np.all(cell.hs_limit[0] < 1e3)                # finite roll in a spread sea
    assert np.all(long.hs_limit[0] > 1e6)                # ~no roll in long-crested head seas


# -- MSI ------------------------------------------------------------------------------------
def test_msi_published_constants():
    """Lloyd (1989, p. 335) form of O'Hanlon & McCauley (1974): mu = -0.819 + 2.32 (log we)^2,
    sigma = 0.4 decades. At we = 1 rad/s MSI = 50 % at 10^-0.819 g = 0.1517 g, and 84.13 %
    (Phi(1)) one sigma higher; the most provocative frequency is 1 rad/s = 0.159 Hz, the
    1/6 Hz O'Hanlon & McCauley found. Values to 4 decimals (table values of Phi)."""
    g = 9.81
    a50 = g * 10**-0.819
    assert a50 / g == pytest.approx(0.1517, abs=1e-4)
    assert float(motion_sickness_incidence(a50, 1.0, g)) == pytest.approx(50.0, abs=1e-9)
    assert float(motion_sickness_incidence(a50 * 10**0.4, 1.0, g)) == pytest.approx(
        84.1345, abs=1e-4)
    we = np.linspace(0.3, 3.0, 2701)
    best = we[np.argmax(motion_sickness_incidence(0.1 * g, we, g))]
    assert best == pytest.approx(1.0, abs=1e-3)
    assert best / (2 * math.pi) == pytest.approx(1 / 6, abs=0.01)
    assert float(motion_sickness_incidence(0.0, 1.0)) == 0.0
    a = msi_limit_acceleration(20.0, np.array([0.5, 1.0, 2.0]), g)
    np.testing.assert_allclose(motion_sickness_incidence(a, [0.5, 1.0, 2.0], g), 20.0,
                               rtol=1e-12)


# -- shipped files ---------------------------------------------------------------------------
def test_nordforsk_limits_as_published():
    """NORDFORSK 1987 merchant column: 0.275 g (L <= 100 m) to 0.05 g (L >= 330 m) at the FP,
    linear between (our assumption); 0.15 g, 0.12 g at the bridge; 6 deg rms roll;
    slamming 0.03 .. 0.01; deck wetness 0.05."""
    c = load_criteria("nordforsk_1987_merchant")
    by = {x.name: x for x in c.criteria}
    fp = by["vertical acceleration FP"]
    assert fp.limit_for_length(80.0) == 0.275
    assert fp.limit_for_length(400.0) == 0.05
    assert fp.limit_for_length(215.0) == pytest.approx(0.1625, rel=1e-12)
    assert by["vertical acceleration bridge"].limit == 0.15
    assert by["lateral acceleration bridge"].limit == 0.12
    assert (by["roll"].limit, by["roll"].unit, by["roll"].statistic) == (6.0, "deg", "rms")
    assert by["slamming"].limit_for_length(300.0) == 0.01
    assert by["deck wetness"].limit == 0.05
    naval = load_criteria("naval_general")
    assert {"pitch", "MSI bridge"} <= set(naval.names)


def test_shipped_scatter_and_csv_equivalent():
    sc = load_scatter("north_atlantic_illustrative")
    assert sc.probability.shape == (12, 12)
    assert sc.probability.sum() == pytest.approx(1.0, abs=1e-12)
    csv = "# name = x\n# source = y\n# spectrum = ittc\nhs\\tp," + ",".join(
        f"{t:g}" for t in sc.tp) + "\n" + "\n".join(
        f"{h:g}," + ",".join(f"{v:.17g}" for v in row)
        for h, row in zip(sc.hs, sc.probability, strict=True))
    sc2 = loads_scatter_csv(csv)
    assert sc2.spectrum == "ittc"
    np.testing.assert_allclose(sc2.probability, sc.probability, rtol=1e-12)


# -- bad input ---------------------------------------------------------------------------------
def _crit(body: str) -> str:
    return '[set]\nname = "x"\nsource = "y"\n[[criterion]]\nname = "c"\n' + body


@pytest.mark.parametrize("body, message", [
    ('quantity = "rol"\nlimit = 1.0\nunit = "deg"', r"quantity.*did you mean \"roll\""),
    ('quantity = "roll"\nunit = "deg"\nstatistic = "rms"', "exactly one of 'limit'"),
    ('quantity = "roll"\nunit = "m"\nstatistic = "rms"\nlimit = 1', "key 'unit'"),
    ('quantity = "roll"\nunit = "deg"\nstatistic = "rms"\nlimit = -1', "key 'limit'.*> 0"),
    ('quantity = "roll"\nunit = "deg"\nstatistic = "rms"\nlimt = 1', 'did you mean "limit"'),
    ('quantity = "slamming"\nstatistic = "probability"\nlimit = 1.5\npoint = "fp"',
     r"probability limit must be in \(0, 1\)"),
    ('quantity = "vertical_acceleration"\nstatistic = "rms"\nunit = "g"\nlimit = 0.1',
     "key 'point': required"),
    ('quantity = "roll"\nstatistic = "rms"\nunit = "deg"\nlimit = 1\npoint = "fp"',
     "remove 'point'"),
    ('quantity = "roll"\nstatistic = "rms"\nunit = "deg"\n'
     'limit_by_length = [[200.0, 1.0], [100.0, 2.0]]', "lengths must increase"),
])
def test_bad_criteria_name_the_key(body, message):
    with pytest.raises(CriteriaFileError, match=message):
        loads_criteria(_crit(body), source="bad.toml")


def test_bad_criteria_file_structure():
    with pytest.raises(CriteriaFileError, match=r"\[set\].*source"):
        loads_criteria('[set]\nname = "x"\n[[criterion]]\nname = "a"')
    with pytest.raises(CriteriaFileError, match="more than once"):
        loads_criteria(_crit('quantity = "roll"\nunit = "deg"\nlimit = 1\nstatistic = "rms"\n'
                             '[[criterion]]\nname = "c"\nquantity = "pitch"\nunit = "deg"\n'
                             'limit = 1\nstatistic = "rms"'))
    with pytest.raises(CriteriaFileError, match="key 'statistic': required for roll"):
        loads_criteria(_crit('quantity = "roll"\nunit = "deg"\nlimit = 1'))
    with pytest.raises(CriteriaFileError, match="not valid TOML"):
        loads_criteria("[set\n")


def test_unknown_point_on_the_hull_is_a_clear_error():
    crit = loads_criteria(_crit('quantity = "vertical_acceleration"\nstatistic = "rms"\n'
                                'unit = "g"\nlimit = 0.1\npoint = "wheelhouse"'))
    from seakeep_model.hull import load_hull

    with pytest.raises(SeakeepError, match=r"'wheelhouse' is not in the hull's \[points\]"):
        resolve(crit, load_hull("wigley"))


@pytest.mark.parametrize("edit, message", [
    (("occurrence = [[10, 20, 5, 0],", "occurrence = [[10, 20, 5],"), "row 1.*4 numbers"),
    (("hs = [1.0, 3.0, 5.0]", "hs = [1.0, 5.0, 3.0]"), "key 'hs': values must increase"),
    (("[0, 5, 5, 5]]", "[0, 5, -5, 5]]"), "finite and >= 0"),
    (('spectrum = "jonswap"', 'spectrum = "jonswop"'), "unknown wave spectrum"),
    (('spectrum = "jonswap"', 'spectrum = "jonswap"\ngama = 3.3'), 'did you mean "gamma"'),
    (('source = "made up for the tests"', ""), "key 'source': required"),
])
def test_bad_scatter_names_the_key(edit, message):
    with pytest.raises(ScatterFileError, match=message):
        loads_scatter(SMALL_SCATTER.replace(*edit), source="bad.toml")


def test_bad_scatter_csv():
    with pytest.raises(ScatterFileError, match="line 3: 'x' is not a number"):
        loads_scatter_csv("# name = a\nhs\\tp,5,6\n1,x,2\n")
    with pytest.raises(ScatterFileError, match="line 2: 2 columns"):
        loads_scatter_csv("hs\\tp,5,6\n1,2\n")


# -- CLI ----------------------------------------------------------------------------------------
def test_cli_json_contract(tmp_path, capsys):
    crit = tmp_path / "c.toml"
    crit.write_text(CRITERIA)
    sea = tmp_path / "s.toml"
    sea.write_text(SMALL_SCATTER)
    rc = main(["operability", "wigley", "--scatter", str(sea), "--criteria", str(crit),
               "--speeds", "0", "--headings", "90,180", "--scheduler", "serial", "--json",
               "--plot", str(tmp_path / "plots")])
    out = capsys.readouterr()
    assert rc == 0
    data = json.loads(out.out)
    assert data["headings_deg"] == [90.0, 180.0]
    assert len(data["operability"]) == 1 and len(data["operability"][0]) == 2
    assert len(data["limiting_hs"][0][0]) == 4
    assert set(data["by_criterion"]) == set(loads_criteria(CRITERIA).names)
    assert data["operability"][0][0] <= data["operability"][0][1]    # beam worse than head
    assert "cells (100 %)" in out.err                                 # progress lines
    assert (tmp_path / "plots" / "operability_polar.png").stat().st_size > 1000


def test_cli_bad_criteria_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(_crit('quantity = "roll"\nunit = "deg"\nlimit = 0\nstatistic = "rms"'))
    rc = main(["operability", "wigley", "--scatter", "north_atlantic_illustrative",
               "--criteria", str(bad), "--scheduler", "serial"])
    err = capsys.readouterr().err
    assert rc == 2
    assert "key 'limit'" in err and "bad.toml" in err and "Traceback" not in err


def test_cli_missing_point_and_point_option(capsys):
    """The shipped NORDFORSK set needs a 'bridge' point: a hull without one is a clear
    error; --point supplies it."""
    args = ["operability", "box", "--scatter", "north_atlantic_illustrative", "--criteria",
            "nordforsk_1987_merchant", "--scheduler", "serial", "--speeds", "0",
            "--headings", "90,180", "--quiet", "--json"]
    assert main(args) == 2
    assert "point 'bridge' is not in the hull's [points]" in capsys.readouterr().err
    assert main([*args, "--point", "bridge=10,0,-8"]) == 0
    data = json.loads(capsys.readouterr().out)
    bridge = [c for c in data["criteria"]["items"] if c["name"] == "vertical acceleration bridge"]
    assert bridge[0]["point"] == [10.0, 0.0, -8.0]
