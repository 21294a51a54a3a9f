"""A synthetic HydroDatabase with known answers, for tests and for building an FMU without
strip theory: a 100 m ship (B 16 m, T 6 m, displacement 5.9e6 kg) whose zero-speed
retardation kernels are known rational functions (sums of passive second-order terms
K(s) = k s / (s^2 + 2 z w0 s + w0^2)), with Salvesen-Tuck-Faltinsen-form speed terms and an
analytic excitation table. Magnitudes are realistic; the numbers are not any real ship's.
"""

from __future__ import annotations

import numpy as np

from seakeep_model.strip.database import HydroDatabase

RHO, G = 1025.0, 9.81
LENGTH, BEAM, DRAFT = 100.0, 16.0, 6.0
MASS = 5.9e6
COG = np.array([0.0, 0.0, -1.0])  # 1 m above the waterline
GYRADIUS = np.array([0.35 * BEAM, 0.25 * LENGTH, 0.25 * LENGTH])

# (dof i, dof j) -> list of second-order terms (k, zeta0, w0): K_ij = sum k s/(s^2+2 z w0 s+w0^2)
KERNELS: dict[tuple[int, int], list[tuple[float, float, float]]] = {
    (0, 0): [(1.0e5, 0.8, 1.0)],
    (1, 1): [(4.0e6, 0.7, 1.0), (1.5e6, 0.5, 2.0)],
    (2, 2): [(8.0e6, 0.6, 1.1), (3.0e6, 0.5, 2.2)],
    (3, 3): [(2.0e6, 0.6, 1.2)],
    (4, 4): [(8.0e6 * 600.0, 0.6, 1.1), (3.0e6 * 600.0, 0.5, 2.2)],
    (5, 5): [(4.0e6 * 600.0, 0.7, 1.0)],
    (1, 3): [(-1.0e6, 0.7, 1.0)],
    (3, 1): [(-1.0e6, 0.7, 1.0)],
}
ADDED_MASS_INF = {(0, 0): 0.05 * MASS, (1, 1): 0.9 * MASS, (2, 2): 0.8 * MASS,
                  (3, 3): 0.1 * MASS * GYRADIUS[0] ** 2, (4, 4): 0.8 * MASS * 600.0,
                  (5, 5): 0.6 * MASS * 600.0, (1, 3): -0.9 * MASS * 1.0,
                  (3, 1): -0.9 * MASS * 1.0}


def kernel_response(terms, omega: np.ndarray) -> np.ndarray:
    """K(iw) of a list of (k, zeta0, w0) second-order terms."""
    s = 1j * np.asarray(omega, dtype=float)
    return sum(k * s / (s**2 + 2 * z * w0 * s + w0**2) for k, z, w0 in terms)


def skew(r: np.ndarray) -> np.ndarray:
    return np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])


def rigid_body_mass(mass: float, cog: np.ndarray, gyradius: np.ndarray) -> np.ndarray:
    """6x6 rigid-body mass matrix about the origin (Fossen 2011, eq. 3.44)."""
    s = skew(cog)
    ig = np.diag(mass * gyradius**2)
    m = np.zeros((6, 6))
    m[:3, :3] = mass * np.eye(3)
    m[:3, 3:] = -mass * s
    m[3:, :3] = mass * s
    m[3:, 3:] = ig - mass * s @ s
    return m


def synthetic_database(n_freq: int = 80, speeds=(0.0, 5.0, 10.0)) -> HydroDatabase:
    """The synthetic database (see the module docstring)."""
    w_e = np.geomspace(0.1, 5.0, n_freq)
    a0 = np.zeros((n_freq, 6, 6))
    b0 = np.zeros((n_freq, 6, 6))
    a_inf = np.zeros((3, 6, 6))
    for (i, j), terms in KERNELS.items():
        k = kernel_response(terms, w_e)
        a_inf[0, i, j] = ADDED_MASS_INF[(i, j)]
        a0[:, i, j] = ADDED_MASS_INF[(i, j)] + k.imag / w_e
        b0[:, i, j] = k.real
    a1 = np.zeros_like(a0)
    b1 = np.zeros_like(b0)
    a2 = np.zeros_like(a0)
    b2 = np.zeros_like(b0)
    w2 = w_e[:, None] ** 2
    # STF speed terms (heave-pitch; sway-yaw), end terms neglected
    a1[:, 2, 4] = -b0[:, 2, 2] / w2[:, 0]
    a1[:, 4, 2] = b0[:, 2, 2] / w2[:, 0]
    b1[:, 2, 4] = a0[:, 2, 2]
    b1[:, 4, 2] = -a0[:, 2, 2]
    a2[:, 4, 4] = a0[:, 2, 2] / w2[:, 0]
    b2[:, 4, 4] = b0[:, 2, 2] / w2[:, 0]
    a1[:, 1, 5] = b0[:, 1, 1] / w2[:, 0]
    a1[:, 5, 1] = -b0[:, 1, 1] / w2[:, 0]
    b1[:, 1, 5] = -a0[:, 1, 1]
    b1[:, 5, 1] = a0[:, 1, 1]
    a2[:, 5, 5] = a0[:, 1, 1] / w2[:, 0]
    b2[:, 5, 5] = b0[:, 1, 1] / w2[:, 0]

    volume = MASS / RHO
    awp = 0.75 * LENGTH * BEAM
    gm_t, gm_l = 1.5, 110.0
    c = np.zeros((6, 6))
    c[2, 2] = RHO * G * awp
    c[3, 3] = RHO * G * volume * gm_t
    c[4, 4] = RHO * G * volume * gm_l
    c[2, 4] = c[4, 2] = -RHO * G * awp * 0.5  # lcf 0.5 m forward

    omega = np.linspace(0.2, 2.5, 47)
    heading = np.arange(0.0, 181.0, 30.0)
    speed = np.asarray(speeds, dtype=float)
    k = omega**2 / G
    mu = np.radians(heading)[:, None]
    att = np.exp(-k * DRAFT / 2)[None, :]
    kl = k[None, :] * LENGTH / 2
    cx = np.cos(mu) * kl
    sx = np.sin(mu) * k[None, :] * BEAM / 2
    exc = np.zeros((len(speed), len(heading), len(omega), 6), dtype=complex)
    for si, u in enumerate(speed):
        f = 1.0 + 0.01 * u  # mild speed dependence, known
        exc[si, :, :, 0] = f * 0.3 * c[2, 2] * att * np.sin(cx) / np.maximum(kl, 1e-9) * 1j
        exc[si, :, :, 1] = f * 0.6 * c[2, 2] * att * np.sin(mu) * np.exp(1j * 0.3 * sx) * -1j
        exc[si, :, :, 2] = f * c[2, 2] * att * np.sinc(cx / np.pi) * np.sinc(sx / np.pi)
        exc[si, :, :, 3] = f * 0.5 * c[3, 3] * k[None, :] * np.sin(mu) * att * 1j
        exc[si, :, :, 4] = f * c[2, 2] * LENGTH / 6 * att * np.sin(cx) * np.cos(sx) * 1j
        exc[si, :, :, 5] = f * 0.3 * c[2, 2] * LENGTH / 6 * att * np.sin(2 * mu) * np.sin(cx)
    visc = np.zeros((6, 6))
    visc[0, 0] = 0.02 * MASS
    visc[3, 3] = 0.05 * 2 * np.sqrt(c[3, 3] * (MASS * GYRADIUS[0] ** 2 + a_inf[0, 3, 3]))
    return HydroDatabase(
        name="synthetic-100", rho=RHO, g=G, ref=np.zeros(3),
        mass_matrix=rigid_body_mass(MASS, COG, GYRADIUS), restoring=c,
        omega_e=w_e, added_mass=np.stack([a0, a1, a2]), damping=np.stack([b0, b1, b2]),
        added_mass_inf=a_inf, omega=omega, heading_deg=heading, speed=speed, excitation=exc,
        viscous_damping=visc, quadratic_roll_damping=0.0,
        source="seakeep_model.symbolic.synthetic: known rational kernels, analytic excitation",
    )
