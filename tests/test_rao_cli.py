"""`seakeep rao`: the JSON contract, CSV, plots and user errors."""

from __future__ import annotations

import json

import numpy as np

from seakeep_model.cli import main


def test_json_contract_and_long_wave_values(capsys):
    assert main(["rao", "wigley", "--speed", "0", "--heading", "180", "--omega",
                 "0.05:0.6:4", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    for key in ("hull", "method", "speed", "heading_deg", "omega", "omega_e", "k", "dofs",
                "units"):
        assert key in data
    assert set(data["dofs"]) == {"surge", "sway", "heave", "roll", "pitch", "yaw"}
    assert data["units"]["heave"] == "m/m" and data["units"]["pitch"] == "rad/m"
    heave = data["dofs"]["heave"]
    # long head waves: heave (+down) = -zeta: amplitude 1 within 1 %, phase 180 deg
    assert abs(heave["amplitude"][0] - 1.0) < 1e-2
    assert abs(abs(heave["phase_deg"][0]) - 180.0) < 1.0
    np.testing.assert_allclose(data["omega_e"], data["omega"])  # zero speed
    # the hull's [points]: in long waves the bow rides the wave, relative motion ~ 0
    bow = data["points"]["bow"]
    assert bow["position"] == [50.0, 0.0, -3.75]
    assert abs(bow["vertical_amplitude"][0] - 1.0) < 1e-2
    assert bow["relative_motion_amplitude"][0] < 1e-2


def test_csv_and_plots(tmp_path, capsys):
    assert main(["rao", "wigley", "--speed", "5", "--heading", "150", "--omega", "0.3:1.2:4",
                 "--csv", "--plot", str(tmp_path)]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0].split(",")[:4] == ["omega", "omega_e", "surge_amp", "surge_phase_deg"]
    assert len(lines) == 5
    row = [float(v) for v in lines[1].split(",")]
    k = 0.3**2 / 9.81
    assert row[1] == __import__("pytest").approx(0.3 - k * 5 * np.cos(np.deg2rad(150)))
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        f"rao_{d}.png" for d in ("surge", "sway", "heave", "roll", "pitch", "yaw"))


def test_bad_input_is_a_clean_error(capsys):
    assert main(["rao", "wigley", "--omega", "0:1:5"]) == 2
    assert "--omega" in capsys.readouterr().err
    assert main(["rao", "wigley", "--speed", "nan"]) == 2
    assert "--speed" in capsys.readouterr().err
