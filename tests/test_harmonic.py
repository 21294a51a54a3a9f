"""Simple harmonic motion, book Ch. 2 examples graded legible (seakeep_model.motion.harmonic)."""

import numpy as np
import pytest

from seakeep_model.motion.harmonic import add_harmonics, phase_shift, shm, shm_energy


def test_example_2_1_shm_diagrams():
    # z = 5 cos 0.5 t (ft): z' = -2.5 sin 0.5 t, z'' = -1.25 cos 0.5 t (exact)
    t = np.linspace(0, 4 * np.pi, 9)
    z, v, a = shm(t, 5.0, 0.5)
    assert np.allclose(z, 5 * np.cos(0.5 * t))
    assert np.allclose(v, -2.5 * np.sin(0.5 * t))
    assert np.allclose(a, -1.25 * np.cos(0.5 * t))
    # velocity leads displacement by 90 deg, acceleration by 180 deg: a = -w^2 z
    assert np.allclose(a, -0.25 * z)


def test_example_2_2_phase_angle_and_phase_shift():
    # zeta = 25 sin(3 theta + pi/4): phase angle pi/4, shift where 3 theta + pi/4 = 0
    assert phase_shift(np.pi / 4, 3.0) == pytest.approx(-np.pi / 12)
    # (b) sin(3 theta + 45 deg): shift -15 deg
    assert phase_shift(45.0, 3.0) == pytest.approx(-15.0)


def test_example_2_4_addition_of_two_shms():
    # 8 sin wt + 7 sin(wt + 45 deg) = 13.86 sin(wt + 20.9 deg) (book: 13.86, 20.9 deg)
    amp, lead = add_harmonics(8.0, 7.0, np.radians(45.0))
    assert float(amp) == pytest.approx(13.86, abs=0.005)
    assert np.degrees(float(lead)) == pytest.approx(20.9, abs=0.05)
    # the book's table cells (3 decimals, truncated: 5.6569 -> 5.656): at wt = 45 deg,
    # 5.656 + 7.0 = 12.656; at 90 deg 8 + 4.949
    for wt, total in ((45.0, 12.656), (90.0, 12.949)):
        w = np.radians(wt)
        assert 8 * np.sin(w) + 7 * np.sin(w + np.pi / 4) == pytest.approx(total, abs=1e-3)
        assert float(amp) * np.sin(w + lead) == pytest.approx(total, abs=1e-3)


def test_addition_is_right_in_every_quadrant():
    # a1 cos + a2 cos(. + delta) against direct sampling, including a resultant behind a1
    t = np.linspace(0, 2 * np.pi, 50)
    for a1, a2, delta in ((1.0, 3.0, 2.5), (2.0, 1.0, -2.0), (1.0, 1.0, np.pi)):
        amp, lead = add_harmonics(a1, a2, delta)
        assert np.allclose(a1 * np.cos(t) + a2 * np.cos(t + delta), amp * np.cos(t + lead),
                           atol=1e-12)


def test_shm_energy_is_constant():
    # E = m w^2 za^2/2 = kinetic + potential at every instant (eq. 2.7)
    m, w, za = 3.0, 1.7, 0.4
    t = np.linspace(0, 10, 101)
    z, v, _ = shm(t, za, w, 0.3)
    assert np.allclose(0.5 * m * v**2 + 0.5 * m * w**2 * z**2, shm_energy(m, w, za))
    assert shm_energy(m, w, za) == pytest.approx(2 * np.pi**2 * m * za**2 / (2 * np.pi / w) ** 2)
