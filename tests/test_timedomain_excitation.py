"""Excitation from wave components: the Python reference of the FMU runtime."""

import numpy as np
import pytest

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.excitation import ExcitationTable, excitation_force, wave_elevation
from seakeep_model.motion.timedomain import regular_wave
from seakeep_model.symbolic.synthetic import synthetic_database


@pytest.fixture(scope="module")
def table():
    return ExcitationTable.from_database(synthetic_database())


def test_grid_points_are_reproduced_cubic_in_omega_bilinear_in_heading_speed(table):
    x = table.interpolate(table.omega[[3, 10]], table.heading_deg[[2, 5]], table.speed[1])
    np.testing.assert_allclose(x[0], table.rao[1, 2, 3])
    np.testing.assert_allclose(x[1], table.rao[1, 5, 10])
    # midway in heading and speed at a grid frequency: the mean of the 4 corners (bilinear)
    mu = 0.5 * (table.heading_deg[2] + table.heading_deg[3])
    u = 0.5 * (table.speed[0] + table.speed[1])
    corners = table.rao[0:2, 2:4, 3].reshape(-1, 6).mean(axis=0)
    np.testing.assert_allclose(table.interpolate([table.omega[3]], [mu], u)[0], corners)
    # midway in omega on the uniform synthetic grid: Catmull-Rom, (-x0 + 9 x1 + 9 x2 - x3)/16
    w = 0.5 * (table.omega[3] + table.omega[4])
    r = table.rao[1, 2, 2:6]
    np.testing.assert_allclose(table.interpolate([w], [table.heading_deg[2]], table.speed[1])[0],
                               (-r[0] + 9.0 * r[1] + 9.0 * r[2] - r[3]) / 16.0,
                               rtol=1e-12, atol=1e-12 * np.abs(r).max())
    # a quadratic in omega is reproduced exactly away from the end intervals (the three-point
    # slope is exact for it), on a non-uniform grid too
    om = np.concatenate([np.linspace(0.3, 0.9, 7), np.linspace(1.0, 1.5, 6) ** 1.1])
    quad = (2.0 - 3.0 * om + om**2) * (1.0 + 0.5j)
    rao = np.zeros((1, 1, 13, 6), dtype=complex)
    rao[0, 0, :, 2] = quad
    tab = ExcitationTable(om, np.array([180.0]), np.array([0.0]), rao)
    wq = np.array([0.55, 0.83, 1.01, 1.27])
    exact = (2.0 - 3.0 * wq + wq**2) * (1.0 + 0.5j)
    # rounding only: values of order 1
    np.testing.assert_allclose(tab.interpolate(wq, np.full(4, 180.0), 0.0)[:, 2], exact,
                               atol=1e-12)


def test_outside_the_table(table):
    lo = table.interpolate([0.01], [180.0], 0.0)[0]
    np.testing.assert_allclose(lo, table.rao[0, -1, 0])  # long waves: first value held
    hi = table.interpolate([table.omega[-1] * 1.01], [180.0], 0.0)[0]
    assert np.all(hi == 0)  # short waves: no force
    fast = table.interpolate([1.0], [120.0], 99.0)
    np.testing.assert_allclose(fast, table.interpolate([1.0], [120.0], table.speed[-1]))


def test_port_starboard_symmetry_of_negative_headings(table):
    stbd = table.interpolate([0.9], [60.0], 0.0)[0]
    port = table.interpolate([0.9], [-60.0], 0.0)[0]
    np.testing.assert_allclose(port, stbd * np.array([1, -1, 1, -1, 1, -1]))
    np.testing.assert_allclose(table.interpolate([0.9], [300.0], 0.0)[0], port)  # wrap


def test_regular_wave_force_is_the_rao_times_the_elevation_phasor(table):
    a, w, mu, eps = 1.5, 0.8, 150.0, 0.4
    comps = regular_wave(a, w, mu, eps)
    k = comps[4][0]
    t = np.linspace(0, 30, 301)
    speed = 5.0
    f = excitation_force(table, comps, t, speed)
    we = w - k * speed * np.cos(np.radians(mu))
    x = table.interpolate([w], [mu], speed)[0]
    expect = np.real(a * x[None, :] * np.exp(1j * (we * t[:, None] - eps)))
    np.testing.assert_allclose(f, expect, atol=1e-9 * np.max(np.abs(expect)))
    # the elevation at the origin is Re{a e^{i(we t - eps)}}: the force leads it by arg X
    zeta = wave_elevation(comps, t, speed=speed)
    np.testing.assert_allclose(zeta, a * np.cos(we * t - eps), atol=1e-12)


def test_elevation_agrees_with_the_waves_package():
    from seakeep_model.waves import elevation, synthesize_components

    comps = synthesize_components("jonswap", hs=2.0, tp=8.0, direction_deg=135.0,
                                  spreading=4.0, n=30, seed=2, duration=600.0)
    t = np.linspace(0.0, 100.0, 501)
    np.testing.assert_allclose(wave_elevation(comps, t, 30.0, -4.0, speed=6.0),
                               elevation(comps, t, 30.0, -4.0, speed=6.0), atol=1e-12)


def test_travelled_distance_gives_the_same_phase_at_constant_speed(table):
    comps = regular_wave(1.0, 0.9, 170.0)
    t = np.linspace(0, 20, 51)
    f1 = excitation_force(table, comps, t, 4.0)
    f2 = excitation_force(table, comps, t, 4.0, distance=4.0 * t)
    np.testing.assert_allclose(f1, f2, atol=1e-9 * np.max(np.abs(f1)))


def test_mismatched_components_are_a_clear_error(table):
    with pytest.raises(SeakeepError, match="components"):
        excitation_force(table, (np.ones(2), np.ones(3), np.ones(2), np.ones(2), np.ones(2)),
                         np.zeros(1), 0.0)


def test_full_circle_table_is_wrapped_not_mirrored():
    # a table over 0..360 deg whose values are not port-starboard symmetric
    heading = np.arange(0.0, 361.0, 90.0)
    rao = np.zeros((1, 5, 2, 6), dtype=complex)
    rao[0, :, :, 1] = np.array([0.0, 1.0, 2.0, 3.0, 0.0])[:, None]
    tab = ExcitationTable(np.array([0.5, 1.0]), heading, np.array([0.0]), rao)
    # -45 deg = 315 deg: midway between 270 (3) and 360 (0) -> 1.5, no sign flip
    assert tab.interpolate([0.7], [-45.0], 0.0)[0, 1] == pytest.approx(1.5)
    assert tab.interpolate([0.7], [405.0], 0.0)[0, 1] == pytest.approx(0.5)
