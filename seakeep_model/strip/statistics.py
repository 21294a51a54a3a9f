"""Responses in irregular seas: response spectra, significant amplitudes, exceedance,
deck wetness and slamming (Ochi), from an RAO Dataset (rao.solve_rao).

Linear, Gaussian, narrow-band responses. For a transfer function H(w, mu) per unit wave
amplitude and a directional sea S(w) D(theta - theta0) (seakeep_model.waves spectra and
cos-2s spreading; spreading = 0 is long-crested):

    S_r(w)   = int |H(w, theta)|^2 S(w) D(theta - theta0) dtheta      (per wave frequency)
    m_n      = int |we(w, theta)|^n |H|^2 S D dtheta dw                 (encounter moments)
    significant amplitude  2 sqrt(m0)   (significant double amplitude 4 sqrt(m0))
    P(amplitude > a) = exp(-a^2 / (2 m0))                                (Rayleigh)
    mean encounter rate of up-crossings  (1 / 2 pi) sqrt(m2 / m0)

Deck wetness at a point: the relative motion r exceeds the freeboard F there:
    P = exp(-F^2 / (2 m0_r)).
Slamming (Ochi 1964): the relative motion exceeds the local draft T AND the relative
velocity exceeds a threshold v_th at that moment:
    P = exp(-T^2 / (2 m0_r) - v_th^2 / (2 m2_r)),   v_th = 0.093 sqrt(g L)
(Ochi's 12 ft/s for a 520 ft ship, Froude-scaled). Rates per hour multiply P by the
up-crossing rate of the relative motion times 3600.

Short-crested seas need |H| over the directions around theta0: headings outside the RAO
table are taken from their mirror image (mu -> 360 - mu), which is exact in |H| for a
ship symmetric about its centre plane; |H|^2 is interpolated linearly in heading.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from seakeep_model.errors import SeakeepError


def _sea(omega: np.ndarray, spectrum: str, hs: float, tp: float, gamma: float) -> np.ndarray:
    from seakeep_model.waves.spectra import spectrum_function

    return spectrum_function(spectrum, hs, tp, gamma)(omega)


def _directions(direction_deg: float, spreading: float, n: int = 73):
    """(theta_deg (D,), weights (D,) summing to 1) for the spreading quadrature."""
    if spreading == 0:
        return np.array([float(direction_deg)]), np.array([1.0])
    from seakeep_model.waves.spreading import cos2s

    d = np.linspace(-180.0, 180.0, n)
    dens = cos2s(np.deg2rad(d), spreading)
    w = dens * np.deg2rad(d[1] - d[0])
    w[0] *= 0.5
    w[-1] *= 0.5
    return direction_deg + d, w / w.sum()


def _abs2_at_heading(h2: np.ndarray, table_mu: np.ndarray, mu_deg: np.ndarray) -> np.ndarray:
    """|H|^2 (S, H, W, ...) interpolated at headings mu_deg (D,) -> (S, D, W, ...)."""
    mu = np.mod(mu_deg, 360.0)
    lo, hi = table_mu.min(), table_mu.max()
    out = []
    for m in mu:
        if not (lo - 1e-9 <= m <= hi + 1e-9):
            m = 360.0 - m                       # mirror image (symmetric ship)
            if not (lo - 1e-9 <= m <= hi + 1e-9):
                raise SeakeepError(f"heading {m:g} deg is outside the RAO table "
                                   f"[{lo:g}, {hi:g}] deg and so is its mirror image")
        j = int(np.clip(np.searchsorted(table_mu, m) - 1, 0, max(len(table_mu) - 2, 0)))
        if len(table_mu) == 1:
            out.append(h2[:, 0])
            continue
        t = np.clip((m - table_mu[j]) / (table_mu[j + 1] - table_mu[j]), 0.0, 1.0)
        out.append(h2[:, j] * (1 - t) + h2[:, j + 1] * t)
    return np.stack(out, axis=1)


def response_statistics(transfer: xr.DataArray, omega_e: xr.DataArray, hs: float, tp: float,
                        spectrum: str = "jonswap", gamma: float = 3.3,
                        direction_deg: float = 180.0, spreading: float = 0.0) -> xr.Dataset:
    """Response spectra and statistics of `transfer` (dims speed, heading, omega, [...]).

    Returns a Dataset with response_spectrum (speed, omega, ...) per wave frequency,
    m0, m2, m4 (encounter moments), significant_amplitude = 2 sqrt(m0),
    significant_double_amplitude = 4 sqrt(m0), tz = 2 pi sqrt(m0/m2) (encounter, s).
    """
    for name in ("speed", "heading", "omega"):
        if name not in transfer.dims:
            raise SeakeepError(f"transfer function needs a '{name}' dimension")
    tr = transfer.transpose("speed", "heading", "omega", ...)
    we = omega_e.transpose("speed", "heading", "omega").values
    omega = tr["omega"].values
    if len(omega) < 3:
        raise SeakeepError("response statistics need at least 3 wave frequencies")
    mu_tab = tr["heading"].values
    extra = tr.shape[3:]
    h2 = np.abs(tr.values) ** 2
    theta, wts = _directions(direction_deg, spreading)
    h2d = _abs2_at_heading(h2, mu_tab, theta)                         # (S, D, W, ...)
    wed = _abs2_at_heading(np.abs(we), mu_tab, theta)                 # |we| interp (S, D, W)
    sea = _sea(omega, spectrum, hs, tp, gamma)                        # (W,)
    dens = h2d * sea.reshape(1, 1, -1, *([1] * len(extra))) * wts.reshape(1, -1, 1,
                                                                         *([1] * len(extra)))
    spec = dens.sum(axis=1)                                           # (S, W, ...)
    from scipy.integrate import simpson

    wed_b = wed.reshape(wed.shape + (1,) * len(extra))
    moments = {n: simpson((wed_b**n * dens).sum(axis=1), x=omega, axis=1) for n in (0, 2, 4)}
    rest = list(tr.dims[3:])
    coords = {"speed": tr["speed"].values}
    for d in rest:
        coords[d] = tr[d].values
    out = xr.Dataset(
        {"response_spectrum": (["speed", "omega", *rest], spec),
         "m0": (["speed", *rest], moments[0]), "m2": (["speed", *rest], moments[2]),
         "m4": (["speed", *rest], moments[4])},
        coords={**coords, "omega": omega},
        attrs={"spectrum": spectrum, "hs": hs, "tp": tp, "gamma": gamma,
               "direction_deg": direction_deg, "spreading": spreading},
    )
    out["significant_amplitude"] = 2.0 * np.sqrt(out["m0"])
    out["significant_double_amplitude"] = 4.0 * np.sqrt(out["m0"])
    out["tz"] = 2 * math.pi * np.sqrt(out["m0"] / out["m2"].where(out["m2"] > 0))
    return out


def exceedance_probability(m0, level) -> np.ndarray:
    """Rayleigh probability that an amplitude exceeds `level`: exp(-level^2 / (2 m0))."""
    m0 = np.asarray(m0, dtype=float)
    level = np.asarray(level, dtype=float)
    return np.where(m0 > 0, np.exp(-(level**2) / (2 * np.where(m0 > 0, m0, 1.0))), 0.0)


def ochi_threshold_velocity(length: float, g: float = 9.81) -> float:
    """Ochi's slamming threshold relative velocity 0.093 sqrt(g L) (m/s; 12 ft/s at 520 ft)."""
    return 0.093 * math.sqrt(g * length)


def deck_wetness_and_slamming(rao: xr.Dataset, point, freeboard: float, draft: float,
                              hs: float, tp: float, length: float, spectrum: str = "jonswap",
                              gamma: float = 3.3, direction_deg: float = 180.0,
                              spreading: float = 0.0, g: float = 9.81,
                              threshold_velocity: float | None = None) -> xr.Dataset:
    """Probabilities and rates per hour of deck wetness (relative motion > freeboard) and
    slamming (Ochi: relative motion > draft and relative velocity > threshold) at a point.

    freeboard, draft: m at that station; length: ship length for Ochi's threshold.
    """
    from seakeep_model.strip.rao import point_motion

    if freeboard < 0 or draft < 0:
        raise SeakeepError("freeboard and draft must be >= 0 m")
    pm = point_motion(rao, point)
    st = response_statistics(pm["relative_motion"], rao["omega_e"], hs, tp, spectrum, gamma,
                             direction_deg, spreading)
    v_th = ochi_threshold_velocity(length, g) if threshold_velocity is None \
        else float(threshold_velocity)
    m0, m2 = st["m0"], st["m2"]
    rate = np.sqrt(m2 / m0.where(m0 > 0)) / (2 * math.pi) * 3600.0
    wet = exceedance_probability(m0, freeboard)
    slam = np.where(m0 > 0, np.exp(-(draft**2) / (2 * m0.where(m0 > 0, 1.0)) -
                                   v_th**2 / (2 * m2.where(m2 > 0, 1.0))), 0.0)
    return xr.Dataset(
        {"relative_motion_m0": m0, "relative_velocity_m0": m2,
         "p_deck_wetness": (m0.dims, np.asarray(wet)),
         "p_slamming": (m0.dims, np.asarray(slam)),
         "deck_wetness_per_hour": (m0.dims, np.asarray(wet * rate)),
         "slamming_per_hour": (m0.dims, np.asarray(slam * rate))},
        attrs={"point": list(map(float, point)), "freeboard": freeboard, "draft": draft,
               "threshold_velocity": v_th, **st.attrs},
    )


def realisation_significant_amplitudes(hull, components, speed: float = 0.0,
                                       method: str = "stf") -> dict[str, float]:
    """Significant amplitudes 2 sqrt(m0) of the linear response to exactly these wave
    components (m or rad; m0 = sum_i |RAO(w_i, mu_i, U)|^2 a_i^2 / 2, strip theory at each
    component's own frequency and heading).

    This is what a linear time-domain run with these components must give, whatever the
    discretisation: compare a simulation with it to test the simulator, and with the
    continuous-spectrum prediction (`response_statistics`) to see the sampling effect of a
    finite number of components (large for a lightly damped roll resonance).
    components: anything with `omega` (rad/s), `heading_deg` and `amplitude` (m) arrays,
    e.g. seakeep_model.waves.WaveComponents.
    """
    from seakeep_model.strip.build import rao_table

    omega = np.asarray(components.omega, dtype=float)
    order = np.argsort(omega)
    headings, which = np.unique(np.asarray(components.heading_deg, dtype=float),
                                return_inverse=True)
    table = rao_table(hull, omega=omega[order], heading_deg=headings, speed=[speed],
                      method=method)
    rank = np.empty(len(order), dtype=int)
    rank[order] = np.arange(len(order))
    rao = table["rao"].values[0][which, rank, :]                           # (n, dof)
    amp = np.asarray(components.amplitude, dtype=float)
    m0 = np.sum(np.abs(rao) ** 2 * amp[:, None] ** 2 / 2, axis=0)
    return dict(zip(table["dof"].values.tolist(), (2 * np.sqrt(m0)).tolist(), strict=True))
