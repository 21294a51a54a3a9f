"""`seakeep hull`: JSON contract, text output and clean errors (via subprocess)."""

import json
import subprocess
import sys

import pytest

from seakeep_model.hull import load_hull

KEYS = ["volume", "displacement", "waterplane_area", "lcf", "lcb", "kb", "bm_t", "bm_l",
        "gm_t", "gm_l", "c33", "c35", "c55", "c44", "period_heave", "period_pitch",
        "period_roll"]


def seakeep(*args):
    return subprocess.run([sys.executable, "-m", "seakeep_model.cli", "hull", *args],
                          capture_output=True, text=True, timeout=120)


def test_json_contract_box():
    out = seakeep("box", "--json", "--heel", "0,10,20")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    for key in KEYS:
        assert isinstance(data[key], float), key
        assert key in data["units"], key
    hull = load_hull("box")
    hs = hull.hydrostatics
    assert data["volume"] == pytest.approx(60 * 12 * 3, rel=1e-12)
    assert data["gm_t"] == pytest.approx(hs.gm_t, rel=1e-12)
    assert data["units"]["c44"] == "N.m/rad" and data["units"]["period_roll"] == "s"
    assert data["water_depth"] is None  # deep water
    assert data["mass_over_displacement"] == pytest.approx(1.0) and data["lcg_minus_lcb"] == 0
    assert data["gz"]["heel_deg"] == [0.0, 10.0, 20.0]
    assert data["gz"]["gz"] == pytest.approx(list(hull.gz([0.0, 10.0, 20.0])), rel=1e-12)
    # periods are physical: heave and pitch a few seconds, roll from GM and kxx
    assert 3.0 < data["period_heave"] < 10.0 and 3.0 < data["period_roll"] < 15.0


def test_text_output_lists_everything():
    out = seakeep("wigley")
    assert out.returncode == 0, out.stderr
    for word in ("gm_t", "c35", "period_roll", "k_yy", "heel 30 deg"):
        assert word in out.stdout


@pytest.mark.parametrize("args, needle", [
    (("nosuchhull",), "neither a hull file nor a built-in hull"),
    (("wigley", "--heel", "ten"), "--heel"),
])
def test_errors_are_one_line_exit_2(args, needle):
    out = seakeep(*args)
    assert out.returncode == 2
    assert out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in out.stderr


def test_bad_file_is_one_line_exit_2(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[ship]\nname = "x"\n[geometry]\nkind = "box"\nlength = 10\nbeam = 2\n'
                   "draft = -1\n[mass]\ncog = [0, 0, 0]\ngyradius = [1, 2, 2]\n")
    out = seakeep(str(bad))
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "[geometry] draft: must be > 0" in lines[0]
