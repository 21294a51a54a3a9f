"""The irregular sea at the nonlinear model's stations: the internal inputs "wave.station.*".

The nonlinear heave-pitch-roll model (model.py) evaluates its wave terms per strip. For a sea
of n components the per-time work is done ONCE per stage time by the runtime (this module in
the Python simulator, fmu_src/sk_station_waves.c in the FMU, the same formulas), not inside
CasADi per Newton iteration. Component j (amplitude a, frequency w, heading mu, phase eps,
wave number k, kc = k cos mu) at the earth point X = x_i + X_s(t) of station i (on the
centreline; X_s the travelled distance) has the phase

    phi_ij = kc_j (x_i + X_s) - w_j t + eps_j,     zeta_ij = a_j cos(phi_ij)

and, at the station moving with the ship, d phi/dt = -w_e,j = -(w_j - kc_j U).

Basis wave numbers. The Froude-Krylov attenuation e^{-kD}, its section integral and the
Smith factor depend on each component's k. They are analytic in k, so the model evaluates
them at M basis wave numbers kappa_m only: the Chebyshev nodes (first kind) of [k_min, k_max]
of the components, kappa_m = (k_min + k_max)/2 + (k_max - k_min)/2 cos(pi (2m + 1) / (2M)),
and component j is split over the bases with its Lagrange weights
w_m(k_j) = prod_{l != m} (k_j - kappa_l) / (kappa_m - kappa_l) (sum_m w_m = 1): any function
f(k) is then replaced by its degree M-1 interpolant, sum_m w_m(k_j) f(kappa_m). For
f = e^{-k D} on k D in [0, 3] the error is below max|f^(M)| (Delta/2)^M / (2^(M-1) M!) =
0.40 % at M = 5 (measured: 0.12 %; 0.024 % at k D <= 2, bound 0.052 %; M = 4: 0.88 %,
M = 6: 0.015 %; tests/test_nonlinear_irregular.py). With
k_max - k_min <= 1e-9 k_max (one component, or one frequency) all bases are that k and the
weights (1, 0, ..., 0).

Inputs, in this order (one contiguous block of the model's inputs; `input_names`):
    wave.station.kappa.bM          (M) the basis wave numbers, rad/m
    wave.station.energy            sum_j a_j^2, m^2 (0: no sea)
    wave.station.energy_omega      sum_j a_j^2 |w_e,j|, m^2 rad/s
    then per station i (x_i of the model's strips), the NQ = 3 + 5 M quantities
    wave.station.sII.Q, Q in QUANTITIES + per basis BASIS_QUANTITIES (suffix .bM):
      slope         d zeta/dX = -sum a kc sin(phi)                  (1)
      zeta_rate     d zeta/dt at the moving station = sum a w_e sin   m/s
      slope_rate    d slope/dt = sum a kc w_e cos                     1/s
      zeta.bM       sum w_m a cos(phi)                 (sum over m: the elevation zeta_i) m
      vz.bM         sum w_m a w sin(phi): vertical surface velocity (+ up, earth point) m/s
      vx.bM         sum w_m a w cos(mu) cos(phi): horizontal surface velocity along x  m/s
      vz_rate.bM    d vz/dt at the moving station = -sum w_m a w w_e cos(phi)       m/s2
      vx_rate.bM    d vx/dt = sum w_m a w cos(mu) w_e sin(phi)                      m/s2
The station quantities (not kappa, not the energies) are multiplied by the runtime's start-up
ramp r(t) (sea.ramp_time; the rates without the r' term): the nonlinear model feels a sea
growing from calm, as the linear model feels a ramped excitation. The energies give the
representative frequency of the added mass and damping (model.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seakeep_model.errors import SeakeepError

N_BASIS = 5
PREFIX = "wave.station."
QUANTITIES = ("slope", "zeta_rate", "slope_rate")
BASIS_QUANTITIES = ("zeta", "vz", "vx", "vz_rate", "vx_rate")
DEGENERATE = 1e-9   # relative k range below which all bases collapse on one k


def n_quantities(n_basis: int) -> int:
    """Quantities per station, 3 + 5 M."""
    return len(QUANTITIES) + len(BASIS_QUANTITIES) * n_basis


def input_names(n_stations: int, n_basis: int) -> list[str]:
    """The names of the input block, in order (see the module docstring)."""
    names = [f"{PREFIX}kappa.b{m}" for m in range(n_basis)]
    names += [f"{PREFIX}energy", f"{PREFIX}energy_omega"]
    for i in range(n_stations):
        names += [f"{PREFIX}s{i:02d}.{q}" for q in QUANTITIES]
        for m in range(n_basis):
            names += [f"{PREFIX}s{i:02d}.{q}.b{m}" for q in BASIS_QUANTITIES]
    return names


def n_inputs(n_stations: int, n_basis: int) -> int:
    return n_basis + 2 + n_stations * n_quantities(n_basis)


def basis_nodes(k: np.ndarray, n_basis: int) -> np.ndarray:
    """(M,) Chebyshev nodes of [min k, max k] (all equal for a degenerate range)."""
    k = np.asarray(k, dtype=float)
    if n_basis < 1:
        raise SeakeepError(f"station waves: {n_basis} basis wave numbers, expected >= 1")
    if k.size == 0:
        return np.zeros(n_basis)
    lo, hi = float(k.min()), float(k.max())
    if hi - lo <= DEGENERATE * hi:
        return np.full(n_basis, lo)
    m = np.arange(n_basis)
    return 0.5 * (lo + hi) + 0.5 * (hi - lo) * np.cos(math.pi * (2 * m + 1) / (2 * n_basis))


def basis_weights(k: np.ndarray, kappa: np.ndarray) -> np.ndarray:
    """(M, n) Lagrange weights w_m(k_j) on the nodes kappa ((1, 0, ...) if they coincide)."""
    k = np.asarray(k, dtype=float)
    kappa = np.asarray(kappa, dtype=float)
    n_b = len(kappa)
    w = np.ones((n_b, len(k)))
    if n_b == 1 or kappa[0] == kappa[-1]:
        w[1:] = 0.0
        return w
    for m in range(n_b):
        for q in range(n_b):
            if q != m:
                w[m] *= (k - kappa[q]) / (kappa[m] - kappa[q])
    return w


@dataclass(frozen=True)
class StationSea:
    """The sea's station data: components, stations x (S,), basis nodes and weights."""

    amplitude: np.ndarray
    omega: np.ndarray
    heading_deg: np.ndarray
    phase: np.ndarray
    k: np.ndarray
    x: np.ndarray
    kappa: np.ndarray
    weights: np.ndarray   # (M, n)

    @classmethod
    def of(cls, components, x_stations, n_basis: int = N_BASIS) -> StationSea:
        from seakeep_model.motion.excitation import component_arrays

        a, w, mu, eps, k = (np.asarray(v, dtype=float) for v in component_arrays(components))
        kappa = basis_nodes(k, n_basis)
        return cls(a, w, mu, eps, k, np.asarray(x_stations, dtype=float), kappa,
                   basis_weights(k, kappa))

    def values(self, t, travel, speed, scale=1.0, chunk: int = 256) -> np.ndarray:
        """(T, n_inputs) the input block at times t (T,) with travelled distance (T,) m,
        speed (T,) m/s and ramp scale (T,) (scalars broadcast)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        n_t = len(t)
        travel, speed, scale = (np.broadcast_to(np.asarray(v, dtype=float), (n_t,))
                                for v in (travel, speed, scale))
        a, w, eps = self.amplitude, self.omega, self.phase
        cmu = np.cos(np.radians(self.heading_deg))
        kc = self.k * cmu
        n_b, n_s = len(self.kappa), len(self.x)
        nq = n_quantities(n_b)
        out = np.empty((n_t, n_inputs(n_s, n_b)))
        out[:, :n_b] = self.kappa
        for lo in range(0, n_t, chunk):
            sl = slice(lo, min(lo + chunk, n_t))
            u = speed[sl, None]
            we = w[None, :] - kc[None, :] * u                              # (C, n)
            out[sl, n_b] = np.sum(a**2) * np.ones(len(u))
            out[sl, n_b + 1] = np.abs(we) @ a**2
            phi = (kc[None, None, :] * (self.x[None, :, None] + travel[sl, None, None])
                   - (w[None, :] * t[sl, None])[:, None, :] + eps)          # (C, S, n)
            ac = a * np.cos(phi)
            asn = a * np.sin(phi)
            q = np.empty((len(u), n_s, nq))
            q[..., 0] = -(asn @ kc)
            q[..., 1] = np.einsum("csn,cn->cs", asn, we)
            q[..., 2] = np.einsum("csn,cn->cs", ac, kc * we)
            for m in range(n_b):
                wm = self.weights[m]
                b = 3 + 5 * m
                q[..., b] = ac @ wm
                q[..., b + 1] = asn @ (wm * w)
                q[..., b + 2] = ac @ (wm * w * cmu)
                q[..., b + 3] = -np.einsum("csn,cn->cs", ac, wm * w * we)
                q[..., b + 4] = np.einsum("csn,cn->cs", asn, wm * w * cmu * we)
            out[sl, n_b + 2:] = (q * scale[sl, None, None]).reshape(len(u), -1)
        return out
