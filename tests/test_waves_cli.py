"""`seakeep sea`: the JSON contract, its numbers, and clean errors."""

import json

import pytest

from seakeep_model.cli import main


def _json(capsys, *argv):
    assert main(["sea", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_sea_json_contract_and_values(capsys):
    r = _json(capsys, "--spectrum", "jonswap", "--hs", "4", "--tp", "10", "--gamma", "3.3")
    for key in ("m0", "m1", "m2", "m4", "hs", "tz", "t1", "tp", "epsilon", "units"):
        assert key in r
    # Every numeric key has a unit.
    for key, value in r.items():
        if isinstance(value, float):
            assert key in r["units"], key
    assert r["m0"] == pytest.approx(1.0, rel=1e-9)  # Hs^2/16; quadrature 1e-11
    assert r["hs"] == pytest.approx(4.0, rel=1e-9)
    assert r["tp"] == pytest.approx(10.0, rel=1e-6)  # bounded Brent on the flat peak
    assert r["t1"] < r["tp"] and r["tz"] < r["t1"]  # always Tz < T1 < Tp for these spectra
    assert r["height_significant"] == pytest.approx(4.0 * 1.001, rel=1e-3)  # 4.004 sqrt(m0)
    assert r["gamma"] == 3.3


def test_sea_pm_and_ittc_same_function_given_hs_tp(capsys):
    pm = _json(capsys, "--spectrum", "pm", "--hs", "3", "--tp", "8")
    it = _json(capsys, "--spectrum", "ittc", "--hs", "3", "--tp", "8")
    assert pm["m1"] == it["m1"] and pm["m4"] == it["m4"]
    # PM without Tp is the fully developed sea: Hs = 4 m <-> Tp = 10.0 s.
    fd = _json(capsys, "--spectrum", "pm", "--hs", "4")
    assert fd["tp"] == pytest.approx(10.0, abs=0.01)
    # ITTC from T1: T1 comes back.
    t1 = _json(capsys, "--spectrum", "ittc", "--hs", "4", "--t1", "7.0")
    assert t1["t1"] == pytest.approx(7.0, rel=1e-7)


def test_sea_encounter_periods_order(capsys):
    # Head seas shorten the apparent zero-crossing period, following seas lengthen it.
    args = ["--spectrum", "jonswap", "--hs", "4", "--tp", "10", "--speed", "6"]
    head = _json(capsys, *args, "--heading", "180")
    follow = _json(capsys, *args, "--heading", "0")
    assert head["encounter"]["tz"] < head["tz"] < follow["encounter"]["tz"]
    assert head["encounter"]["m0"] == head["m0"]


@pytest.mark.parametrize("argv,message", [
    (["--spectrum", "jonswap", "--hs", "0", "--tp", "10"], "--hs"),
    (["--spectrum", "jonswap", "--hs", "4", "--tp", "-1"], "--tp"),
    (["--spectrum", "jonswap", "--hs", "4", "--tp", "10", "--gamma", "0.8"], "gamma"),
    (["--spectrum", "neumann", "--hs", "4", "--tp", "10"], "unknown wave spectrum"),
    (["--spectrum", "jonswap", "--hs", "4"], "--tp is required"),
])
def test_sea_errors_are_clean(capsys, argv, message):
    assert main(["sea", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_sea_table_output(capsys):
    assert main(["sea", "--spectrum", "issc", "--hs", "2", "--tp", "7"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("issc spectrum, Hs = 2 m, Tp = 7 s")
    assert "height_significant" in out
