"""`seakeep linearize` and `seakeep bode`: JSON contract, plots, clean errors.

The model build (strip theory + radiation fit) is shared with test_analysis_wigley.py through
seakeep_model.analysis.hull_model.cached_hull_model when both run in one process; the JSON
and plot tests therefore call the CLI's main() in-process, and only the error paths (which
fail before any model is built) run as subprocesses.
"""

import json
import subprocess
import sys

import numpy as np
import pytest

from seakeep_model.cli import main

SPEED = 6.264183905  # m/s: Fn = 0.2 on the default speed grid of the 100 m wigley


def _run(*argv):
    return subprocess.run([sys.executable, "-m", "seakeep_model.cli", *argv],
                          capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("argv", [
    ("linearize", "no-such-hull", "--speed", "5"),
    ("bode", "no-such-hull", "--speed", "5", "--out", "unused"),
    ("linearize", "wigley", "--speed", "-1"),
    ("bode", "wigley", "--speed", "5", "--out", "unused", "--headings", "x"),
])
def test_user_mistakes_exit_2_without_traceback(argv):
    res = _run(*argv)
    assert res.returncode == 2, res.stderr
    assert "Traceback" not in res.stderr
    assert res.stderr.strip().splitlines()[-1].startswith(f"seakeep {argv[0]}: error:")
    assert res.stdout == ""


def test_linearize_json_contract(capsys):
    assert main(["linearize", "wigley", "--speed", f"{SPEED}", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    for key in ("A", "B", "C", "D", "states", "inputs", "outputs", "units", "speed"):
        assert key in data
    nx, nu, ny = len(data["states"]), len(data["inputs"]), len(data["outputs"])
    assert np.shape(data["A"]) == (nx, nx) and np.shape(data["B"]) == (nx, nu)
    assert np.shape(data["C"]) == (ny, nx) and np.shape(data["D"]) == (ny, nu)
    assert data["speed"] == pytest.approx(SPEED)
    assert data["states"][:12] == [f"{g}.{d}" for g in ("motion", "velocity") for d in
                                   ("surge", "sway", "heave", "roll", "pitch", "yaw")]
    assert "fin.angle" in data["inputs"] and "excitation.moment.k" in data["inputs"]
    assert "ship.speed" not in data["inputs"]
    assert "point.bow.acceleration" in data["outputs"]  # wigley.toml names a bow point
    assert set(data["units"]) == set(data["states"] + data["inputs"] + data["outputs"])
    assert data["units"]["fin.angle"] == "rad" and data["units"]["motion.heave"] == "m"
    assert data["nominal_actuators"] == {"fins": True, "rudder": True}
    # the matrices are the linearisation: eta' = nu rows of A
    a = np.array(data["A"])
    i_roll, i_p = data["states"].index("motion.roll"), data["states"].index("velocity.roll")
    assert a[i_roll, i_p] == 1.0 and np.count_nonzero(a[i_roll]) == 1
    assert {m["dof"] for m in data["modes"]} == {"heave", "roll", "pitch"}
    # at speed: surge position meets no static force; yaw meets the Munk moment (a negative
    # stiffness) and sway-yaw is directionally unstable. (Sway is free in principle, but the
    # fitted speed memories leave it a small static stiffness of fit-error size.)
    assert "surge" in data["rigid_body_dofs"] and "yaw" not in data["rigid_body_dofs"]
    assert data["unstable_eigenvalues"]


def test_bode_writes_the_plots(tmp_path, capsys):
    out = tmp_path / "plots"
    assert main(["bode", "wigley", "--speed", f"{SPEED}", "--out", str(out)]) == 0
    written = capsys.readouterr().out.split()
    names = {p.rsplit("/", 1)[-1] for p in written}
    assert {"bode_wave_heave.png", "bode_wave_pitch.png", "bode_wave_roll.png",
            "bode_fin_roll.png", "bode_rudder_yaw.png", "magnification_wave.png",
            "magnification_fin_roll.png", "rootlocus_fin_roll_rate.png"} <= names
    for p in written:
        with open(p, "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n"
