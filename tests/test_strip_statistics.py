"""Irregular-sea statistics from RAO tables: checked against closed forms of the wave
spectrum itself (a unit transfer function returns the sea) and cos-2s moments."""

from __future__ import annotations

import math

import numpy as np
import pytest
import xarray as xr

from seakeep_model.strip.database import DOF_NAMES
from seakeep_model.strip.statistics import (
    deck_wetness_and_slamming,
    exceedance_probability,
    ochi_threshold_velocity,
    response_statistics,
)
from seakeep_model.waves.spectra import jonswap

OMEGA = np.linspace(0.15, 5.0, 400)
HS, TP = 4.0, 9.0


def _table(h: np.ndarray, heading: np.ndarray) -> tuple[xr.DataArray, xr.DataArray]:
    da = xr.DataArray(h, dims=("speed", "heading", "omega"),
                      coords={"speed": [0.0], "heading": heading, "omega": OMEGA})
    we = xr.DataArray(np.broadcast_to(OMEGA, h.shape).copy(), dims=da.dims, coords=da.coords)
    return da, we


def test_unit_transfer_returns_the_sea_state():
    da, we = _table(np.ones((1, 1, OMEGA.size), complex), np.array([180.0]))
    st = response_statistics(da, we, HS, TP)
    # JONSWAP is normalised to m0 = Hs^2/16; the 0.15-5 rad/s grid misses < 0.5 % of it
    assert float(st["m0"][0]) == pytest.approx(HS**2 / 16, rel=5e-3)
    assert float(st["significant_amplitude"][0]) == pytest.approx(HS / 2, rel=3e-3)
    np.testing.assert_allclose(st["response_spectrum"].values[0], jonswap(OMEGA, HS, TP))


def test_short_crested_spreading_averages_cos2_heading():
    heading = np.arange(0.0, 361.0, 5.0)
    h = np.cos(np.deg2rad(heading))[None, :, None] * np.ones((1, 1, OMEGA.size))
    da, we = _table(h.astype(complex), heading)
    s = 10.0
    st = response_statistics(da, we, HS, TP, direction_deg=0.0, spreading=s)
    long = response_statistics(da, we, HS, TP, direction_deg=0.0, spreading=0.0)
    # cos-2s: E[cos 2theta] = s(s-1)/((s+1)(s+2)), E[cos^2] = (1 + E[cos 2theta]) / 2;
    # 5-deg quadrature and linear interpolation of cos^2 in heading: 0.5 % accuracy
    expect = 0.5 * (1 + s * (s - 1) / ((s + 1) * (s + 2)))
    assert float(st["m0"][0] / long["m0"][0]) == pytest.approx(expect, rel=5e-3)


def test_fixed_point_deck_wetness_and_ochi_slamming():
    # A ship that does not move: the relative motion is the wave itself at the point.
    shape = (1, 1, OMEGA.size, 6)
    ds = xr.Dataset({"rao": (("speed", "heading", "omega", "dof"), np.zeros(shape, complex)),
                     "omega_e": (("speed", "heading", "omega"), OMEGA[None, None, :].copy())},
                    coords={"speed": [0.0], "heading": [180.0], "omega": OMEGA,
                            "dof": list(DOF_NAMES), "k": ("omega", OMEGA**2 / 9.81)})
    out = deck_wetness_and_slamming(ds, [50.0, 0.0, -3.0], freeboard=3.0, draft=2.0, hs=HS,
                                    tp=TP, length=100.0)
    w = OMEGA
    s = jonswap(w, HS, TP)
    from scipy.integrate import simpson
    m0, m2 = simpson(s, x=w), simpson(w**2 * s, x=w)
    # exact for this construction up to the quadrature (same Simpson rule): 1e-9
    assert float(out["p_deck_wetness"][0]) == pytest.approx(math.exp(-9 / (2 * m0)), rel=1e-9)
    v = ochi_threshold_velocity(100.0)
    # 0.093 is Ochi's 12 ft/s / sqrt(g 520 ft) = 0.0927 rounded: 0.3 % apart
    assert v == pytest.approx(12 * 0.3048 * math.sqrt(100 / (520 * 0.3048)), rel=4e-3)
    assert float(out["p_slamming"][0]) == pytest.approx(
        math.exp(-4 / (2 * m0) - v**2 / (2 * m2)), rel=1e-9)
    rate = math.sqrt(m2 / m0) / (2 * math.pi) * 3600
    assert float(out["slamming_per_hour"][0]) == pytest.approx(
        rate * float(out["p_slamming"][0]), rel=1e-9)


def test_rayleigh_exceedance():
    assert exceedance_probability(1.0, math.sqrt(2.0)) == pytest.approx(math.exp(-1.0))
    assert exceedance_probability(0.0, 1.0) == 0.0
