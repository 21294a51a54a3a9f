"""The product end to end: `seakeep build wigley` -> FMU -> FMPy in an irregular sea.

The FMU is built from the built-in hull through the command line (strip theory, radiation
fit, CasADi C), then simulated with FMPy in a short-crested JONSWAP sea at forward speed with
its own internal sea. Its significant amplitudes must equal the frequency-domain prediction
(strip-theory RAOs x the same directional spectrum) within 10 % (the issue's criterion).
"""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from seakeep_model.cli import main
from seakeep_model.hull import load_hull
from seakeep_model.strip.build import rao_table
from seakeep_model.strip.statistics import response_statistics

HS, TP, GAMMA, MU, SPREAD, U = 3.0, 9.0, 3.3, 150.0, 4.0, 5.0


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    path = tmp_path_factory.mktemp("wigley") / "wigley.fmu"
    assert main(["build", "wigley", "-o", str(path), "-q"]) == 0
    return path


def test_spring_is_on_by_default_in_the_hull_fmu(fmu):
    """Strip theory leaves sway-yaw unstable at speed (Munk moment, no restoring); the FMU
    built for co-simulation carries the weak 60 s spring by default (build_fmu.hull)."""
    md = read_model_description(str(fmu))
    start = {v.name: v.start for v in md.modelVariables}
    assert float(start["model.spring.period_s"]) == 60.0


def test_irregular_sea_at_speed_matches_the_spectral_prediction(fmu):
    """One hour (~450 encounter cycles of heave/pitch, 300 components): the sampling
    scatter of a significant amplitude is then ~3 % (1/sqrt(2 N_eff) with N_eff ~ 50 wave
    groups), well inside the issue's 10 %."""
    res = simulate_fmu(str(fmu), stop_time=3700.0, output_interval=0.1,
                       start_values={"sea.spectrum": 1, "sea.Hs": HS, "sea.Tp": TP,
                                     "sea.gamma": GAMMA, "sea.direction": MU,
                                     "sea.spreading": SPREAD, "sea.components": 300,
                                     "sea.seed": 7, "ship.speed": U},
                       output=["motion.heave", "motion.pitch", "motion.roll",
                               "wave.elevation"])
    keep = res["time"] >= 100.0
    hull = load_hull("wigley")
    omega = np.linspace(0.5, 4.0, 160) * 2 * np.pi / TP
    table = rao_table(hull, omega=omega, heading_deg=np.arange(0.0, 361.0, 15.0), speed=[U])
    stats = response_statistics(table["rao"], table["omega_e"], HS, TP, "jonswap", GAMMA,
                                MU, SPREAD)
    assert 2 * np.std(res["wave.elevation"][keep]) == pytest.approx(HS / 2, rel=0.10)
    for dof, tol in (("heave", 0.10), ("pitch", 0.10)):
        td = 2 * np.std(res[f"motion.{dof}"][keep])
        fd = float(stats["significant_amplitude"].sel(dof=dof).values.squeeze())
        assert td == pytest.approx(fd, rel=tol), dof
