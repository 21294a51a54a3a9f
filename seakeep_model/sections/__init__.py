"""2-D section hydrodynamics: Lewis/multipole and close-fit (Frank) added mass and damping.

    coef = compute_sections(sections, omega, rho=1025.0, g=9.81, method="auto")

Per unit length, SI, deep water, zero speed, time e^{+i omega t}, body axes (y starboard,
z down, roll positive starboard down), moments about O1 (the waterline point on the
centreplane). The hydrodynamic force on the section is F_i = -a_ij x_j'' - b_ij x_j'.

  a33, b33  heave                 a22, b22  sway
  a44, b44  roll about O1 (sign-free: F4 = -a44 phi'' - b44 phi')
  a24, b24  sway-roll coupling about O1 in Tasai's sign: a24 = m' l_eta = a22 l_eta,
            b24 = N l_w = b22 l_w, with l_eta = a24/a22, l_w = b24/b22 Tasai's levers from
            O1, downward positive (the depth at which the sway added-mass / damping force
            acts). In body axes (y starboard, z down, roll + starboard down) the coupling
            coefficient of F_i = -a_ij x_j'' is A24 = A42 = -a24 (and B24 = -b24), because a
            starboard force acting below O1 heels the section port-down.
            Shift to G at depth d = O1G below O1: m'(l_eta - d) = a24 - d a22,
            I'_G = a44 - 2 d a24 + d^2 a22. N_theta = b44 = b22 l_w^2 exactly in 2-D.
  a33_inf, a22_inf, a44_inf, a24_inf: omega -> infinity (phi = 0 on the free surface).

method: "lewis" (Lewis form fitted to B, T, sigma = A/(B T); Ursell-Tasai multipoles),
"frank" (close-fit pulsating sources on the offsets, irregular frequencies removed by a
waterline lid), "auto" (Lewis where the fit is admissible AND, when offsets are given, the
Lewis contour lies within lewis_tolerance x max(B/2, T) of them, default 5 %; Frank
otherwise: a box section (8 % off its Lewis form) gets Frank, Wigley sections (<= 4 %)
Lewis; the Lewis roll coefficients of a box are 25-300 % off; and Frank too where the
multipole series does not converge, e.g. B/2T ~ 0.05). The method used per section is
recorded in coef.method ("lewis", "frank" or "dry"); dry sections (beam, draft or area 0)
give zero coefficients (also a fully submerged bulb section with zero waterline beam: not
modelled). Identical sections are solved once. Not done: finite water depth, forward speed
(strip theory adds it), zero-thickness centreplane appendages (refused with an error: the
Frank panels on both sides of y = 0 would coincide).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import SeakeepError
from .frank import solve_frank, solve_frank_infinite, wetted_contour
from .lewis import (
    LewisFit,
    fit_lewis,
    heave_added_mass_inf,
    lewis_deviation,
    roll_added_inertia_inf,
)
from .multipole import solve_lewis, solve_lewis_infinite

__all__ = ["SectionCoefficients", "compute_sections", "fit_lewis", "LewisFit"]

_METHODS = ("auto", "lewis", "frank")


@dataclass(frozen=True)
class SectionCoefficients:
    """Sectional added mass and damping of S sections at W frequencies (see module doc)."""

    omega: np.ndarray            # (W,) rad/s
    method: tuple[str, ...]      # (S,) "lewis" | "frank" | "dry"
    a33: np.ndarray              # (S, W) kg/m
    b33: np.ndarray              # (S, W) N s/m^2
    a22: np.ndarray
    b22: np.ndarray
    a44: np.ndarray              # kg m^2/m about O1
    b44: np.ndarray              # N m s/m
    a24: np.ndarray              # kg m/m about O1, Tasai sign a22*l_eta (see module doc)
    b24: np.ndarray              # N s/m
    l_eta: np.ndarray            # (S, W) m, from O1, downward positive
    l_w: np.ndarray
    a33_inf: np.ndarray          # (S,)
    a22_inf: np.ndarray
    a44_inf: np.ndarray
    a24_inf: np.ndarray
    heave_wave_ratio: np.ndarray  # (S, W) radiated wave amplitude / heave amplitude
    sway_wave_ratio: np.ndarray   # (S, W) radiated wave amplitude / sway amplitude
    lewis: tuple[LewisFit | None, ...]  # (S,) the Lewis fit tried (None for dry sections)
    lewis_deviation: np.ndarray   # (S,) Lewis contour vs offsets / max(B/2, T) (nan: n/a)
    multipoles: np.ndarray        # (S,) multipoles used (0: not a Lewis section)
    lewis_converged: np.ndarray   # (S,) bool: the multipole series met its tolerances


def _check_omega(omega: Any) -> np.ndarray:
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    if w.ndim != 1 or w.size == 0:
        raise SeakeepError("omega must be a non-empty 1-D array of frequencies (rad/s)")
    bad = np.flatnonzero(~np.isfinite(w) | (w <= 0.0))
    if bad.size:
        i = int(bad[0])
        raise SeakeepError(f"omega[{i}] = {w[i]!r}: frequencies must be finite and > 0 rad/s")
    return w


def _section_numbers(i: int, sec: Any) -> tuple[float, float, float]:
    try:
        beam, draft, area = float(sec.beam), float(sec.draft), float(sec.area)
    except (AttributeError, TypeError, ValueError) as exc:
        raise SeakeepError(f"section {i}: needs numeric beam, draft and area ({exc})") from exc
    for name, v in (("beam", beam), ("draft", draft), ("area", area)):
        if not math.isfinite(v):
            raise SeakeepError(f"section {i}: {name} = {v!r} is not a finite number")
        if v < 0.0:
            raise SeakeepError(f"section {i}: {name} = {v!r} m must be >= 0")
    # area > B T is legitimate (beam below the waterline wider than at it): Lewis refuses
    # sigma > 1, the close-fit method takes it
    return beam, draft, area


def _offsets(i: int, sec: Any) -> tuple[np.ndarray, np.ndarray] | None:
    y, z = getattr(sec, "y", None), getattr(sec, "z", None)
    if y is None or z is None:
        return None
    y, z = np.asarray(y, dtype=float), np.asarray(z, dtype=float)
    if y.shape != z.shape or y.ndim != 1 or y.size < 2:
        raise SeakeepError(f"section {i}: offsets y and z must be 1-D arrays of equal length")
    if not (np.all(np.isfinite(y)) and np.all(np.isfinite(z))):
        raise SeakeepError(f"section {i}: offsets contain NaN or infinite values")
    if np.any(y < 0.0):
        raise SeakeepError(f"section {i}: half-breadths y must be >= 0")
    return y, z


def compute_sections(sections: Sequence[Any], omega: Any, rho: float = 1025.0,
                     g: float = 9.81, method: str = "auto",
                     lewis_tolerance: float = 0.05) -> SectionCoefficients:
    """Added mass and damping of each section at each frequency (see module docstring).

    sections: hull.Section objects (or anything with beam, draft, area and, for the
    close-fit method, offsets y, z from the keel up). omega: (W,) rad/s > 0.
    Raises SeakeepError for bad input, naming the section index or the value.
    """
    if method not in _METHODS:
        raise SeakeepError(f"method {method!r} unknown; use one of {', '.join(_METHODS)}")
    if not (math.isfinite(rho) and rho > 0.0):
        raise SeakeepError(f"rho = {rho!r} kg/m^3 must be finite and > 0")
    if not (math.isfinite(g) and g > 0.0):
        raise SeakeepError(f"g = {g!r} m/s^2 must be finite and > 0")
    w = _check_omega(omega)
    secs = list(sections)
    ns, nw = len(secs), w.size
    keys = ("a33", "b33", "a22", "b22", "a44", "b44", "a24", "b24", "l_eta", "l_w",
            "heave_wave_ratio", "sway_wave_ratio")
    out = {k: np.zeros((ns, nw)) for k in keys}
    inf = {k: np.zeros(ns) for k in ("a33_inf", "a22_inf", "a44_inf", "a24_inf")}
    used: list[str] = []
    fits: list[LewisFit | None] = []
    done: dict[tuple, int] = {}      # identical sections (parallel middle body) solved once
    deviation = np.full(ns, np.nan)
    n_mult = np.zeros(ns, dtype=int)
    conv = np.zeros(ns, dtype=bool)
    for i, sec in enumerate(secs):
        beam, draft, area = _section_numbers(i, sec)
        offsets = _offsets(i, sec)
        if beam == 0.0 or draft == 0.0 or area == 0.0:
            used.append("dry")
            fits.append(None)
            continue
        fit = fit_lewis(beam, draft, area / (beam * draft))
        fits.append(fit)
        wetted = None
        if offsets is not None and method != "lewis":
            wetted = wetted_contour(*offsets, index=i)
            if fit.valid:
                deviation[i] = lewis_deviation(fit, *wetted)
        choice = method
        if method == "auto":
            good = fit.valid and not deviation[i] > lewis_tolerance
            choice = "lewis" if good or wetted is None else "frank"
        key = (choice, beam, draft, area) + (
            (wetted[0].tobytes(), wetted[1].tobytes()) if wetted is not None else ())
        if key in done:
            j = done[key]
            for arr in (*out.values(), *inf.values(), n_mult, conv):
                arr[i] = arr[j]
            used.append(used[j])
            continue
        done[key] = i
        if choice == "lewis":
            if not fit.valid:
                raise SeakeepError(f"section {i}: {fit.reason}; use method 'frank' or 'auto' "
                                   "with offsets")
            n_mult[i], conv[i] = _fill_lewis(i, fit, w, rho, g, out, inf)
            if not conv[i] and method == "auto" and wetted is not None:
                choice = "frank"        # near-plate form: the series did not converge
        if choice == "frank":
            if wetted is None:
                raise SeakeepError(f"section {i}: the close-fit method needs offsets y, z")
            _fill_frank(i, wetted, w, rho, g, out, inf)
        used.append(choice)
    return SectionCoefficients(omega=w, method=tuple(used), lewis=tuple(fits),
                               lewis_deviation=deviation, multipoles=n_mult,
                               lewis_converged=conv, **out, **inf)


def _levers(out: dict[str, np.ndarray], i: int) -> None:
    a22, b22 = out["a22"][i], out["b22"][i]
    with np.errstate(divide="ignore", invalid="ignore"):
        out["l_eta"][i] = np.where(a22 != 0.0, out["a24"][i] / a22, 0.0)
        out["l_w"][i] = np.where(b22 > 0.0, out["b24"][i] / b22, 0.0)


def _fill_lewis(i: int, fit: LewisFit, w: np.ndarray, rho: float, g: float,
                out: dict[str, np.ndarray], inf: dict[str, np.ndarray]) -> tuple[int, bool]:
    r = solve_lewis(fit, w, rho, g)
    out["a33"][i], out["b33"][i] = r.a33, r.b33
    out["a22"][i], out["b22"][i] = r.a22, r.b22
    out["a44"][i], out["b44"][i] = r.a44, r.b44
    # body-axis reciprocity A24 = A42 holds to the truncation error; the mean, Tasai sign
    out["a24"][i] = -0.5 * (r.a24 + r.a42)
    out["b24"][i] = -0.5 * (r.b24 + r.b42)
    out["heave_wave_ratio"][i] = r.heave_wave_ratio
    out["sway_wave_ratio"][i] = r.sway_wave_ratio
    _levers(out, i)
    lim = solve_lewis_infinite(fit, rho, max(r.n_multipoles, 24))
    inf["a33_inf"][i] = heave_added_mass_inf(fit, rho)      # closed form (exact)
    inf["a44_inf"][i] = roll_added_inertia_inf(fit, rho)    # closed form (exact)
    inf["a22_inf"][i] = lim.a22
    inf["a24_inf"][i] = -lim.a42
    return r.n_multipoles, r.converged


def _fill_frank(i: int, wetted: tuple[np.ndarray, np.ndarray], w: np.ndarray, rho: float,
                g: float, out: dict[str, np.ndarray], inf: dict[str, np.ndarray]) -> None:
    y, z = wetted
    r = solve_frank(y, z, w, rho, g)
    for k in ("a33", "b33", "a22", "b22", "a44", "b44", "heave_wave_ratio",
              "sway_wave_ratio"):
        out[k][i] = getattr(r, k)
    out["a24"][i] = -0.5 * (r.a24 + r.a42)
    out["b24"][i] = -0.5 * (r.b24 + r.b42)
    _levers(out, i)
    lim = solve_frank_infinite(y, z, rho)
    inf["a33_inf"][i], inf["a22_inf"][i] = lim.a33, lim.a22
    inf["a44_inf"][i], inf["a24_inf"][i] = lim.a44, -lim.a42
