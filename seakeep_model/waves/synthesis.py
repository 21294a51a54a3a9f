"""Irregular sea as a sum of wave components: the algorithm, specified exactly.

The FMU's C code (fmu_src/sk_waves.c) implements the SAME algorithm; same parameters and seed
give the same components (to rounding, ~1e-15 relative) in Python and C. The specification:

Inputs: spectrum (code 1 JONSWAP, 2 PM, 3 ITTC, 4 ISSC; see `spectra`), Hs (m), Tp (s),
gamma (JONSWAP only), mean direction mu0 (deg, the heading convention of DESIGN.md), cos-2s
exponent s (0 = long-crested), number of components n >= 1, seed (integer mod 2**64),
depth h (m, inf = deep), g (m/s^2).

1. Frequency range and bins. wp = 2 pi / Tp; w_min = 0.5 wp, w_max = 4.0 wp;
   dw = (w_max - w_min) / n; bin i (i = 0..n-1) is [w_min + i dw, w_min + (i+1) dw].
   For the Bretschneider family the energy outside is below 1e-8 (under 0.5 wp) and
   1 - exp(-5/4 / 4^4) = 0.49 % (over 4 wp; JONSWAP about 0.3 %): Hs comes out 0.25 % low
   (0.15 % for JONSWAP 3.3), a deliberate, stated truncation of the w^-5 tail that ship
   motions do not feel.
2. Normalisation. JONSWAP: C(gamma) = `spectra.jonswap_normalisation(gamma, 0.07, 0.09)`, the
   fixed 2 x 512-interval Simpson rule written there. Others: no normalisation needed.
3. Random numbers: one SplitMix64 stream (`rng.SplitMix64(seed)`, doubles u in [0, 1)),
   drawn in this order, component by component, i = 0..n-1:
     a. u -> frequency   w_i = w_min + (i + u) dw        (uniform within its bin)
     b. u -> phase       eps_i = 2 pi u                  (rad, in [0, 2 pi))
     c. only if s > 0, the direction by rejection sampling from cos-2s:
          repeat: u1, u2 -> d = 180 (2 u1 - 1) deg; accept if u2 < cos(d pi / 360)^(2 s)
        (acceptance probability Gamma(s + 1/2) / (sqrt(pi) Gamma(s + 1)): on average 2 pairs
        at s = 1, 5.7 at s = 10, ~sqrt(pi s) for large s). If s = 0, d = 0 and nothing is drawn.
4. Component i:
     heading_deg_i = fmod(mu0 + d, 360), plus 360 if negative   (in [0, 360))
     amplitude_i   = sqrt(2 S(w_i) dw)                          (m)
     k_i           = wave number of w_i in depth h (deep: w^2/g; finite: Newton as in
                     `dispersion.solve_kh`, initial guess y / sqrt(tanh y), y = w^2 h / g)
   Each direction carries its frequency's full amplitude (single-summation method): the
   directional distribution comes from the density of directions, so no two components share
   a frequency and the short-crested sea is ergodic too.
5. Elevation in ship axes (x fwd, y stbd), ship at constant speed U along its course:
     zeta(t, x, y) = sum a_i cos(k_i (x cos mu_i + y sin mu_i) - w_e,i t + eps_i),
     w_e,i = w_i - k_i (U cos mu_i),  cos mu_i = cos(heading_deg_i * (pi / 180)).
   In earth axes (moving with nothing; origin where the ship's origin is at t = 0, x_e along
   the course): zeta = sum a_i cos(k_i (x_e cos mu_i + y_e sin mu_i) - w_i t + eps_i); use this
   with x_e = travelled distance + x when the speed changes during a run.

Why random frequencies within equal bins: on an equal grid the record repeats after 2 pi / dw
(286 s for Tp = 10 s and n = 100), far shorter than a 3-hour run. With one uniform random
frequency per bin the record has no period at all: at lag 2 pi / dw the autocorrelation
sum of a_i^2/2 cos(2 pi u_i) averages zero, leaving only the ~1/sqrt(n) noise floor that any
n-component sea has (tests: the autocorrelation envelope stays below 0.6 of m0 for all lags
up to 3 h with n = 200, where the equal grid returns to 1). Unlike equal-energy bins it needs
no inverse of the cumulative spectrum (no closed form for JONSWAP), so C repeats it exactly.
The components do not depend on the run duration (a seed must give the same sea whatever the
stop time or duration); `duration` is only checked (> 0) and recorded.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from seakeep_model.errors import SeakeepError
from seakeep_model.units import G
from seakeep_model.waves import dispersion, spectra
from seakeep_model.waves.rng import SplitMix64
from seakeep_model.waves.spreading import check_spreading

OMEGA_MIN_FACTOR = 0.5  #: w_min = 0.5 wp
OMEGA_MAX_FACTOR = 4.0  #: w_max = 4.0 wp
MAX_COMPONENTS = 100_000
_DEG = math.pi / 180.0


@dataclass(frozen=True)
class WaveComponents:
    """The n components of an irregular sea (arrays of shape (n,), SI).

    zeta = sum amplitude cos(k (x cos mu + y sin mu) - w t + phase), mu = heading_deg.
    """

    amplitude: np.ndarray  # m
    omega: np.ndarray  # rad/s, increasing
    heading_deg: np.ndarray  # deg in [0, 360), mu of each component
    phase: np.ndarray  # rad in [0, 2 pi)
    k: np.ndarray  # rad/m
    spectrum: str
    hs: float
    tp: float
    gamma: float
    direction_deg: float
    spreading: float
    seed: int
    depth: float
    g: float
    d_omega: float  # bin width, rad/s
    duration: float  # the record length it was made for, s (does not change the components)

    @property
    def n(self) -> int:
        """Number of components."""
        return int(self.omega.size)

    @property
    def m0(self) -> float:
        """Variance of the synthesised elevation, sum a_i^2 / 2 (m^2)."""
        return float(0.5 * np.sum(self.amplitude**2))

    @property
    def decorrelation_time(self) -> float:
        """2 pi / dw (s): the period an equal-bin grid would repeat with (removed by the
        random frequencies)."""
        return 2.0 * math.pi / self.d_omega

    def encounter_omega(self, speed: float) -> np.ndarray:
        """Signed encounter frequencies w - k U cos(mu) (rad/s) at ship speed U (m/s)."""
        return self.omega - self.k * (float(speed) * np.cos(self.heading_deg * _DEG))


def _check_int(name: str, value: object, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise SeakeepError(f"{name} must be an integer, got {value!r}")
    value = int(value)
    if not lo <= value <= hi:
        raise SeakeepError(f"{name} must be in [{lo}, {hi}], got {value}")
    return value


def synthesize_components(spectrum: str = "jonswap", hs: float = 4.0, tp: float = 10.0,
                          gamma: float = 3.3, direction_deg: float = 180.0,
                          spreading: float = 0.0, n: int = 100, seed: int = 1,
                          duration: float = 10800.0, depth: float = math.inf,
                          g: float = G) -> WaveComponents:
    """Wave components of a sea state by the algorithm of the module docstring (exactly)."""
    name = spectra.canonical_spectrum_name(spectrum)
    fn = spectra.spectrum_function(name, hs, tp, gamma)  # validates hs, tp, gamma
    s = check_spreading(spreading)
    n = _check_int("number of wave components", n, 1, MAX_COMPONENTS)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise SeakeepError(f"seed must be an integer, got {seed!r}")
    direction_deg = float(direction_deg)
    if not math.isfinite(direction_deg):
        raise SeakeepError(f"sea direction must be finite degrees, got {direction_deg}")
    duration = float(duration)
    if not duration > 0.0:
        raise SeakeepError(f"duration must be > 0 s, got {duration}")
    depth, g = dispersion.check_depth(depth), dispersion.check_g(g)

    wp = 2.0 * math.pi / float(tp)
    w_min = OMEGA_MIN_FACTOR * wp
    w_max = OMEGA_MAX_FACTOR * wp
    dw = (w_max - w_min) / n
    rng = SplitMix64(int(seed))
    omega = np.empty(n)
    phase = np.empty(n)
    heading = np.empty(n)
    two_s = 2.0 * s
    for i in range(n):
        omega[i] = w_min + (i + rng.next_double()) * dw
        phase[i] = 2.0 * math.pi * rng.next_double()
        d = 0.0
        if s > 0.0:
            while True:
                d = 180.0 * (2.0 * rng.next_double() - 1.0)
                if rng.next_double() < math.cos(d * (math.pi / 360.0)) ** two_s:
                    break
        h = math.fmod(direction_deg + d, 360.0)
        heading[i] = h + 360.0 if h < 0.0 else h
    amplitude = np.sqrt(2.0 * fn(omega) * dw)
    k = dispersion.wave_number(omega, depth, g)
    return WaveComponents(amplitude=amplitude, omega=omega, heading_deg=heading, phase=phase,
                          k=k, spectrum=name, hs=float(hs), tp=float(tp), gamma=float(gamma),
                          direction_deg=direction_deg, spreading=s, seed=int(seed), depth=depth,
                          g=g, d_omega=dw, duration=duration)


def _sum_cos(comps: WaveComponents, t: np.ndarray, spatial: np.ndarray,
             freq: np.ndarray) -> np.ndarray:
    """sum_i a_i cos(spatial_i - freq_i t + eps_i) for each t, in chunks (memory bound)."""
    out = np.empty(t.size)
    chunk = max(1, 2_000_000 // max(comps.n, 1))
    for start in range(0, t.size, chunk):
        tt = t[start:start + chunk, None]
        out[start:start + chunk] = np.cos(spatial - freq * tt + comps.phase) @ comps.amplitude
    return out


def elevation(comps: WaveComponents, t: ArrayLike, x: float = 0.0, y: float = 0.0,
              speed: float = 0.0) -> np.ndarray:
    """Wave elevation (m, up +) at the point (x, y) of ship axes, ship at constant `speed`
    (m/s) along its course, at times t (s): step 5 of the module docstring."""
    t_arr = np.asarray(t, dtype=float)
    cm = np.cos(comps.heading_deg * _DEG)
    sm = np.sin(comps.heading_deg * _DEG)
    spatial = comps.k * (float(x) * cm + float(y) * sm)
    we = comps.omega - comps.k * (float(speed) * cm)
    return _sum_cos(comps, t_arr.ravel(), spatial, we).reshape(t_arr.shape)


def elevation_derivatives(comps: WaveComponents, t: ArrayLike, x: float = 0.0, y: float = 0.0,
                          speed: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(zeta, d zeta/dt, d2 zeta/dt2) (m, m/s, m/s^2) at the point (x, y) of ship axes moving
    at constant `speed`: with psi_i = k_i (x cos mu_i + y sin mu_i) - w_e,i t + eps_i,
    zeta = sum a cos psi, zeta_t = sum a w_e sin psi, zeta_tt = -sum a w_e^2 cos psi.
    The rates are those seen from the moving point (for motions relative to the wave)."""
    t_arr = np.asarray(t, dtype=float)
    flat = t_arr.ravel()
    cm = np.cos(comps.heading_deg * _DEG)
    sm = np.sin(comps.heading_deg * _DEG)
    spatial = comps.k * (float(x) * cm + float(y) * sm)
    we = comps.omega - comps.k * (float(speed) * cm)
    out = np.empty((3, flat.size))
    chunk = max(1, 2_000_000 // max(comps.n, 1))
    for start in range(0, flat.size, chunk):
        psi = spatial - we * flat[start:start + chunk, None] + comps.phase
        c, s = np.cos(psi), np.sin(psi)
        out[0, start:start + chunk] = c @ comps.amplitude
        out[1, start:start + chunk] = s @ (comps.amplitude * we)
        out[2, start:start + chunk] = -(c @ (comps.amplitude * we * we))
    zeta, rate, accel = (row.reshape(t_arr.shape) for row in out)
    return zeta, rate, accel


def elevation_earth(comps: WaveComponents, t: ArrayLike, x_e: float = 0.0,
                    y_e: float = 0.0) -> np.ndarray:
    """Wave elevation (m) at a fixed earth point (x_e along the ship's course, y_e to its
    starboard), at times t (s)."""
    t_arr = np.asarray(t, dtype=float)
    cm = np.cos(comps.heading_deg * _DEG)
    sm = np.sin(comps.heading_deg * _DEG)
    spatial = comps.k * (float(x_e) * cm + float(y_e) * sm)
    return _sum_cos(comps, t_arr.ravel(), spatial, comps.omega).reshape(t_arr.shape)
