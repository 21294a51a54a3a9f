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
from seakeep_model.strip.statistics import (
    realisation_significant_amplitudes,
    response_statistics,
)
from seakeep_model.waves import synthesize_components

HS, TP, GAMMA, MU, SPREAD, U = 3.0, 9.0, 3.3, 150.0, 4.0, 5.0


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    path = tmp_path_factory.mktemp("wigley") / "wigley.fmu"
    assert main(["build", "wigley", "-o", str(path), "-q"]) == 0
    return path


def test_spring_is_on_by_default_in_the_hull_fmu(fmu):
    """Strip theory leaves sway-yaw unstable at speed (Munk moment, no restoring); the FMU
    built for co-simulation carries the weak 300 s spring by default (build_fmu.hull)."""
    md = read_model_description(str(fmu))
    start = {v.name: v.start for v in md.modelVariables}
    assert float(start["model.spring.period_s"]) == 300.0
    assert float(start["model.spring.damping_ratio"]) == 0.1


def test_irregular_sea_at_speed_matches_the_spectral_prediction(fmu):
    """30 minutes, 300 components of a short-crested sea at 5 m/s.

    Against the continuous spectrum (strip RAOs x directional JONSWAP): heave and pitch
    within the issue's 10 % (their sampling scatter over ~25 wave groups is ~4 %). Roll
    (5 % of critical damping on this hull) has a narrow resonance that a few components
    decide, so a realisation's own linear prediction can differ from the continuous one by
    ~20 %: roll is held against the realisation instead. Against the realisation (the
    same 300 components, exact for a linear model) all three within 5 %: the FMU's linear
    interpolation of the excitation table between its 0.04 rad/s frequency nodes costs up
    to ~3 %, the weak 300 s spring ~2 % at the roll resonance."""
    seed, n = 7, 300
    res = simulate_fmu(str(fmu), stop_time=1900.0, output_interval=0.1,
                       start_values={"sea.spectrum": 1, "sea.Hs": HS, "sea.Tp": TP,
                                     "sea.gamma": GAMMA, "sea.direction": MU,
                                     "sea.spreading": SPREAD, "sea.components": n,
                                     "sea.seed": seed, "ship.speed": U},
                       output=["motion.heave", "motion.pitch", "motion.roll",
                               "wave.elevation"])
    keep = res["time"] >= 100.0
    hull = load_hull("wigley")
    omega = np.linspace(0.5, 4.0, 160) * 2 * np.pi / TP
    table = rao_table(hull, omega=omega, heading_deg=np.arange(0.0, 361.0, 15.0), speed=[U])
    stats = response_statistics(table["rao"], table["omega_e"], HS, TP, "jonswap", GAMMA,
                                MU, SPREAD)
    comps = synthesize_components(spectrum="jonswap", hs=HS, tp=TP, gamma=GAMMA,
                                  direction_deg=MU, spreading=SPREAD, n=n, seed=seed)
    real = realisation_significant_amplitudes(hull, comps, U)
    assert 2 * np.std(res["wave.elevation"][keep]) == pytest.approx(HS / 2, rel=0.10)
    for dof in ("heave", "pitch", "roll"):
        td = 2 * np.std(res[f"motion.{dof}"][keep])
        assert td == pytest.approx(real[dof], rel=0.05), dof
        if dof != "roll":
            fd = float(stats["significant_amplitude"].sel(dof=dof).values.squeeze())
            assert td == pytest.approx(fd, rel=0.10), dof
