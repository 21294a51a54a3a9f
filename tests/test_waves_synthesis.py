"""Irregular-sea synthesis: reproducibility, Hs and spectrum of long records, spreading."""

import math

import numpy as np
import pytest
from scipy import signal

from seakeep_model.errors import SeakeepError
from seakeep_model.waves import (
    SplitMix64,
    elevation,
    elevation_derivatives,
    elevation_earth,
    spectrum_function,
    synthesize_components,
)


def test_splitmix64_reference_sequence():
    # Published SplitMix64 outputs for seed 1234567 (Vigna's reference implementation).
    r = SplitMix64(1234567)
    assert [r.next_u64() for _ in range(5)] == [
        6457827717110365317, 3203168211198807973, 9817491932198370423,
        4593380528125082431, 16408922859458223821]
    # Doubles are the top 53 bits: in [0, 1), and a negative seed is taken mod 2**64.
    assert SplitMix64(-1).state == 2**64 - 1
    u = [SplitMix64(5).next_double() for _ in range(3)]
    assert all(0.0 <= x < 1.0 for x in u)


def test_same_seed_same_components_other_seed_other_sea():
    a = synthesize_components("jonswap", 3.0, 9.0, 3.3, spreading=5.0, n=64, seed=42)
    b = synthesize_components("jonswap", 3.0, 9.0, 3.3, spreading=5.0, n=64, seed=42)
    c = synthesize_components("jonswap", 3.0, 9.0, 3.3, spreading=5.0, n=64, seed=43)
    for field in ("amplitude", "omega", "heading_deg", "phase", "k"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    assert not np.allclose(a.phase, c.phase)
    # The duration does not change the sea (the FMU has no duration).
    d = synthesize_components("jonswap", 3.0, 9.0, 3.3, spreading=5.0, n=64, seed=42,
                              duration=600.0)
    np.testing.assert_array_equal(a.omega, d.omega)


def test_components_follow_the_bin_layout():
    comps = synthesize_components("pm", 4.0, 10.0, n=50, seed=3)
    wp = 2 * math.pi / 10.0
    edges = 0.5 * wp + np.arange(51) * comps.d_omega
    assert comps.d_omega == pytest.approx(3.5 * wp / 50)
    # One frequency strictly inside each bin, phases in [0, 2 pi), long-crested headings.
    assert np.all((comps.omega >= edges[:-1]) & (comps.omega < edges[1:]))
    assert np.all((comps.phase >= 0) & (comps.phase < 2 * np.pi))
    np.testing.assert_array_equal(comps.heading_deg, 180.0)
    np.testing.assert_allclose(comps.amplitude,
                               np.sqrt(2 * spectrum_function("pm", 4.0, 10.0)(comps.omega)
                                       * comps.d_omega))
    np.testing.assert_allclose(comps.k, comps.omega**2 / 9.81)


@pytest.mark.parametrize("spectrum,gamma,seed", [("jonswap", 3.3, 1), ("jonswap", 1.0, 2),
                                                 ("pm", 3.3, 3), ("ittc", 3.3, 4)])
def test_long_record_reproduces_hs_within_3_percent(spectrum, gamma, seed):
    # 3-hour record at 0.5 s (well below the Nyquist limit of 4 wp = 2.5 rad/s vs 6.3 rad/s).
    # The tail truncation above 4 wp costs 0.25 % of Hs, random bin positions ~0.3 %, and the
    # finite record ~1 %: 3 % is the brief's criterion and holds with margin.
    comps = synthesize_components(spectrum, 4.0, 10.0, gamma, n=200, seed=seed)
    t = np.arange(0.0, 10800.0, 0.5)
    zeta = elevation(comps, t)
    assert 4.0 * zeta.std() == pytest.approx(4.0, rel=0.03)
    assert 4.0 * math.sqrt(comps.m0) == pytest.approx(4.0, rel=0.01)  # the discrete variance
    assert abs(zeta.mean()) < 0.05  # zero-mean sea (std of the mean over 3 h << 0.05 m)


def test_record_spectrum_matches_target_spectrum():
    # Welch PSD of a 3-hour record (segments of 1024 s: resolution 0.006 rad/s) integrated over
    # 0.1 rad/s bands (10 components each) against the target. Each band's synthesised energy
    # carries the random-phase beating of ~10 components over a 3-h record and the random
    # frequency placement: 15 % for bands holding >= 5 % of m0.
    comps = synthesize_components("jonswap", 4.0, 10.0, 3.3, n=350, seed=11)
    dt = 0.5
    t = np.arange(0.0, 10800.0, dt)
    zeta = elevation(comps, t)
    f, pxx = signal.welch(zeta, fs=1 / dt, nperseg=2048)
    w, s_est = 2 * np.pi * f, pxx / (2 * np.pi)  # one-sided, per rad/s
    spec = spectrum_function("jonswap", 4.0, 10.0, 3.3)
    edges = np.arange(0.35, 2.0, 0.1)
    checked = 0
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        sel = (w >= lo) & (w < hi)
        est = np.sum(s_est[sel]) * (w[1] - w[0])  # each Welch bin stands for its width
        wf = np.linspace(lo, hi, 201)
        target = np.trapezoid(spec(wf), wf)
        if target >= 0.05:
            checked += 1
            assert est == pytest.approx(target, rel=0.15), (lo, hi)
    assert checked >= 3
    # The peak of the estimate is at the target's peak (within one band).
    assert abs(w[np.argmax(s_est)] - 2 * np.pi / 10.0) < 0.05


def test_short_crested_directions_follow_cos2s():
    # Mean resultant length of cos-2s is s/(s+1); with 4000 components its standard error is
    # ~0.002: tolerance 0.01. The energy does not depend on spreading (same frequencies).
    s = 10.0
    comps = synthesize_components("jonswap", 4.0, 10.0, spreading=s, direction_deg=30.0,
                                  n=4000, seed=5)
    d = np.radians(comps.heading_deg - 30.0)
    assert np.mean(np.cos(d)) == pytest.approx(s / (s + 1), abs=0.01)
    assert abs(np.mean(np.sin(d))) < 0.01  # symmetric about the mean direction
    assert np.all((comps.heading_deg >= 0) & (comps.heading_deg < 360))
    assert comps.m0 == pytest.approx(1.0, rel=0.01)


def test_ship_axes_elevation_equals_earth_elevation_at_moving_point():
    comps = synthesize_components("jonswap", 2.0, 8.0, spreading=4.0, n=80, seed=9, depth=30.0)
    t = np.linspace(0, 300, 301)
    u, x, y = 6.0, 40.0, -5.0
    ship = elevation(comps, t, x=x, y=y, speed=u)
    earth = np.array([float(elevation_earth(comps, ti, x + u * ti, y)) for ti in t])
    np.testing.assert_allclose(ship, earth, atol=1e-9)  # phase rounding ~1e-13 rad x sum(a)
    # Zero speed at the origin: the plain sum of a cos(eps - w t).
    plain = (comps.amplitude * np.cos(comps.phase - comps.omega * t[:, None])).sum(axis=1)
    np.testing.assert_allclose(elevation(comps, t), plain, atol=1e-12)


def test_bad_synthesis_inputs():
    with pytest.raises(SeakeepError, match="components"):
        synthesize_components(n=0)
    with pytest.raises(SeakeepError, match="seed"):
        synthesize_components(seed=1.5)
    with pytest.raises(SeakeepError, match="spreading"):
        synthesize_components(spreading=-1.0)
    with pytest.raises(SeakeepError, match="Hs"):
        synthesize_components(hs=0.0)
    with pytest.raises(SeakeepError, match="gamma"):
        synthesize_components(gamma=0.9)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_record_does_not_repeat_within_three_hours(seed):
    # The autocorrelation envelope |sum a^2/2 e^{i w tau}| / m0 of the synthesised sea (exact
    # for a sum of sinusoids) stays at the n-component noise floor (~0.45 for n = 200 on a
    # peaked JONSWAP) for all lags from T/2 to 3 h, T = 2 pi / dw; an equal-grid sea with the
    # same bins has envelope exactly 1 at tau = T: it repeats.
    comps = synthesize_components("jonswap", 4.0, 10.0, 3.3, n=200, seed=seed)
    period = 2 * np.pi / comps.d_omega
    tau = np.linspace(0.5 * period, 10800.0, 8000)
    weights = 0.5 * comps.amplitude**2 / comps.m0
    envelope = np.abs(np.exp(1j * np.outer(tau, comps.omega)) @ weights)
    assert envelope.max() < 0.6
    grid = 0.5 * 2 * np.pi / 10.0 + (np.arange(200) + 0.5) * comps.d_omega
    assert abs(np.exp(1j * grid * period) @ weights) == pytest.approx(1.0, rel=1e-9)


def test_elevation_derivatives_are_the_time_derivatives_seen_by_the_moving_point():
    comps = synthesize_components("jonswap", 3.0, 9.0, spreading=6.0, n=120, seed=21, depth=50.0)
    t = np.linspace(10.0, 200.0, 97)
    x, y, u = 30.0, 4.0, 7.0
    zeta, rate, accel = elevation_derivatives(comps, t, x, y, u)
    np.testing.assert_allclose(zeta, elevation(comps, t, x, y, u), atol=1e-12)
    h = 1e-3  # central differences: error h^2 w^3 a ~ 1e-6 m/s
    zp, zm = elevation(comps, t + h, x, y, u), elevation(comps, t - h, x, y, u)
    np.testing.assert_allclose(rate, (zp - zm) / (2 * h), atol=1e-5)
    np.testing.assert_allclose(accel, (zp - 2 * zeta + zm) / h**2, atol=1e-4)
