"""The book's strip-integral estimates for uncoupled heave, pitch and roll (Bhattacharyya Ch. 4).

Everything is a strip integral over stations x (any spacing, any order; Simpson's rule, which
with equally spaced odd stations is the book's 1-4-2-4-1 rule). Units are the caller's,
consistent (SI in the project, ft-lb-s in the validation tests); rho and g are arguments.
x is measured from the reference point the caller chooses (the LCG for Examples 4.12-4.14,
midship for 4.6, 4.17, 4.23); positive forward.

Hydrostatics and hydrodynamics of the strips:

* heave restoring     c33 = rho g int 2y dx                                   (4.9a)
* pitch restoring     c55 = rho g int 2y x^2 dx  (~ Delta GM_L)                (4.17f)
* added mass          a_x = C rho pi B_x^2 / 8, C = sectional coefficient       (Ex. 4.1)
* added pitch inertia dI = int a_x x^2 dx                                       (4.17c,d)
* heave wave damping  b_x = rho g^2 A^2 / we^3, A = radiated-wave amplitude ratio (Ex. 4.2)
* pitch wave damping  b = int b_x x^2 dx                                        (Ex. 4.13)
* Froude-Krylov heave F0 = 2 rho g za int y cos(k x cos mu) dx  [x Smith factor] (4.11c, 4.12a)
* pitch moment        M0 = 2 rho g za int y x sin(k x cos mu) dx, 90 deg after the wave (4.19d)
* roll moment         M0 = (2/3) rho g k za sin mu int y^3 cos(k x cos mu) dx    (4.26b)

The sectional coefficients C (Fig. 4.4) and A (Fig. 4.6) are the book's chart readings; they
are inputs here (the project's sections module computes them for real hulls). The roll
wave-damping chart d_phi (Fig. 4.28, Example 4.19) is illegible in the notes and is NOT
implemented. Heading mu follows the project: 180 deg head seas, 90 deg beam seas.

Not here, to keep one place for each piece of logic: the encounter frequency and the heading
for synchronism (seakeep_model.waves.encounter_frequency, heading_for_encounter_frequency:
in deep water exactly the book's we = w - (w^2 U/g) cos mu), mass properties, weight changes,
ballasting and Kato's virtual roll gyradius (seakeep_model.hull.mass).

`natural_periods(hull)` estimates the uncoupled natural periods of a seakeep_model.hull.Hull;
see its docstring for the method.
"""

from __future__ import annotations

import math
import warnings
from typing import Any

import numpy as np
from scipy.integrate import simpson
from scipy.interpolate import PchipInterpolator
from scipy.optimize import brentq

from seakeep_model.errors import SeakeepError
from seakeep_model.hull.mass import virtual_roll_gyradius
from seakeep_model.motion.oscillator import magnification
from seakeep_model.waves import encounter_frequency, wave_number

ArrayLike = float | np.ndarray

#: Natural frequencies are sought down to this fraction of the dry frequency sqrt(c/m).
_LOWEST_FRACTION = 0.15

#: Added roll inertia as a fraction of the dry roll inertia when nothing better is known
#: (book Sec. 4.5: "about 20 %", used in Examples 4.20-4.27).
ROLL_ADDED_INERTIA_FRACTION = 0.20

__all__ = [
    "ROLL_ADDED_INERTIA_FRACTION",
    "froude_scale",
    "heave_added_mass",
    "heave_damping",
    "heave_exciting_force",
    "heave_force_coefficient",
    "heave_period_from_form",
    "heave_restoring",
    "integrate_stations",
    "lewis_heave_coefficient",
    "natural_period_estimates",
    "natural_periods",
    "pitch_added_inertia",
    "pitch_damping",
    "pitch_exciting_moment",
    "pitch_moment_coefficient",
    "pitch_restoring",
    "roll_exciting_moment",
    "roll_moment_coefficient",
    "roll_amplitude_effective_slope",
    "roll_period",
    "sectional_added_mass",
    "sectional_heave_damping",
    "smith_effective_depth",
]


# --------------------------------------------------------------------------------------------
# Strip integration
# --------------------------------------------------------------------------------------------


def _stations(x: ArrayLike, *values: ArrayLike) -> tuple[np.ndarray, ...]:
    xs = np.asarray(x, dtype=float)
    if xs.ndim != 1 or xs.size < 2:
        raise SeakeepError("stations x must be a 1-D array of at least two values")
    out = [np.broadcast_to(np.asarray(v, dtype=float), xs.shape) for v in values]
    for v in (xs, *out):
        if not np.all(np.isfinite(v)):
            raise SeakeepError("station values must be finite")
    order = np.argsort(xs)
    if np.any(np.diff(xs[order]) <= 0.0):
        raise SeakeepError("stations x must be distinct")
    return (xs[order], *(v[order] for v in out))


def integrate_stations(x: ArrayLike, f: ArrayLike) -> float:
    """int f dx over the stations by Simpson's rule (the book's 1-4-2-4-1 for odd equal spacing).

    Stations may be given in any order (the book numbers them from the bow, x decreasing).
    """
    xs, fs = _stations(x, f)
    return float(simpson(fs, x=xs))


# --------------------------------------------------------------------------------------------
# Restoring, added mass, damping
# --------------------------------------------------------------------------------------------


def heave_restoring(x: ArrayLike, half_breadth: ArrayLike, rho: float, g: float) -> float:
    """c33 = rho g int 2 y dx = rho g A_wp (book 4.9a, Example 4.3)."""
    return rho * g * integrate_stations(x, 2.0 * np.asarray(half_breadth, dtype=float))


def pitch_restoring(
    x: ArrayLike, half_breadth: ArrayLike, rho: float, g: float, x_ref: float = 0.0
) -> float:
    """c55 = rho g int 2 y (x - x_ref)^2 dx = rho g I_L about x_ref (book 4.17f, Example 4.14)."""
    xs = np.asarray(x, dtype=float)
    return rho * g * integrate_stations(xs, 2.0 * np.asarray(half_breadth) * (xs - x_ref) ** 2)


def sectional_added_mass(beam: ArrayLike, coefficient: ArrayLike, rho: float) -> np.ndarray:
    """a_x = C rho pi B_x^2 / 8 per unit length (C = section / half circle of diameter B_x)."""
    return np.asarray(coefficient, dtype=float) * rho * np.pi * np.asarray(beam, float) ** 2 / 8.0


def heave_added_mass(x: ArrayLike, beam: ArrayLike, coefficient: ArrayLike, rho: float) -> float:
    """delta M = int C rho pi B_x^2/8 dx (Example 4.1)."""
    return integrate_stations(x, sectional_added_mass(beam, coefficient, rho))


def pitch_added_inertia(
    x: ArrayLike, beam: ArrayLike, coefficient: ArrayLike, rho: float, x_ref: float = 0.0
) -> float:
    """delta I_yy = int a_x (x - x_ref)^2 dx (book 4.17c-d, Example 4.12)."""
    xs = np.asarray(x, dtype=float)
    return integrate_stations(xs, sectional_added_mass(beam, coefficient, rho) * (xs - x_ref) ** 2)


def sectional_heave_damping(
    amplitude_ratio: ArrayLike, omega_e: float, rho: float, g: float
) -> np.ndarray:
    """b_x = rho g^2 A^2 / we^3 per unit length (A = radiated wave / heave amplitude; Ex. 4.2)."""
    if omega_e <= 0.0:
        raise SeakeepError(f"omega_e must be > 0 for wave damping, got {omega_e!r}")
    return rho * g**2 * np.asarray(amplitude_ratio, dtype=float) ** 2 / omega_e**3


def heave_damping(
    x: ArrayLike, amplitude_ratio: ArrayLike, omega_e: float, rho: float, g: float
) -> float:
    """b33 = int rho g^2 A^2/we^3 dx (Example 4.2)."""
    return integrate_stations(x, sectional_heave_damping(amplitude_ratio, omega_e, rho, g))


def pitch_damping(
    x: ArrayLike,
    amplitude_ratio: ArrayLike,
    omega_e: float,
    rho: float,
    g: float,
    x_ref: float = 0.0,
) -> float:
    """b55 = int b_x (x - x_ref)^2 dx (Example 4.13)."""
    xs = np.asarray(x, dtype=float)
    bx = sectional_heave_damping(amplitude_ratio, omega_e, rho, g)
    return integrate_stations(xs, bx * (xs - x_ref) ** 2)


def lewis_heave_coefficient(beam: ArrayLike, draft: ArrayLike, area: ArrayLike) -> np.ndarray:
    """Lewis's high-frequency heave added-mass coefficient C of a Lewis form (Lewis 1929).

    Fits the Lewis mapping (a1, a3) to B/T and beta = S/(B T), then
    C = ((1 + a1)^2 + 3 a3^2) / (1 + a1 + a3)^2 (1 for a circle). This is the omega -> inf limit
    of the book's Fig. 4.4; used only as a fallback when the sections module is unavailable.
    Sections with zero beam or draft give 0; beta is clipped to the Lewis-valid range.
    """
    b = np.asarray(beam, dtype=float)
    t = np.asarray(draft, dtype=float)
    s = np.asarray(area, dtype=float)
    wet = (b > 0.0) & (t > 0.0)
    bb = np.where(wet, b, 1.0)
    tt = np.where(wet, t, 1.0)
    h = bb / (2.0 * tt)
    sigma = np.where(wet, s / (bb * tt), np.pi / 4.0)
    r = (h - 1.0) / (h + 1.0)
    # conventional Lewis limits (no re-entrant contours):
    # 3 pi/32 (2 - min(H, 1/H)) <= sigma <= pi/32 (10 + H + 1/H)
    lower = 3.0 * np.pi / 32.0 * (2.0 - np.minimum(h, 1.0 / h))
    upper = np.pi / 32.0 * (10.0 + h + 1.0 / h)
    sigma = np.clip(sigma, lower, upper)
    c1 = 3.0 + 4.0 * sigma / np.pi + (1.0 - 4.0 * sigma / np.pi) * r**2
    a3 = (-c1 + 3.0 + np.sqrt(np.clip(9.0 - 2.0 * c1, 0.0, None))) / c1
    a1 = (1.0 + a3) * r
    coef = ((1.0 + a1) ** 2 + 3.0 * a3**2) / (1.0 + a1 + a3) ** 2
    return np.where(wet, coef, 0.0)


# --------------------------------------------------------------------------------------------
# Wave excitation (Froude-Krylov, "hydrostatic" in the book)
# --------------------------------------------------------------------------------------------


def smith_effective_depth(half_breadth: ArrayLike, z: ArrayLike, wave_number: float) -> float:
    """Depth d such that rho g za B e^{-k d} is the exact Froude-Krylov heave force of a section.

    half_breadth y(z) >= 0 and z (down +) of the starboard half, as in hull.Section: distinct
    z from the keel (closed to the centreline there) up to at least the waterline z = 0.
    The undisturbed pressure rho g za e^{-k z} integrated over the submerged contour gives,
    per unit length, rho g za [B - k int_0^T b(z) e^{-k z} dz] with b = 2y (piecewise linear,
    integrated exactly; the pressure variation across the beam is neglected, as in the book).
    For a box d is the draft; other sections give less. nan for a dry section.
    """
    y = np.asarray(half_breadth, dtype=float)
    zz = np.asarray(z, dtype=float)
    order = np.argsort(zz)
    zz, y = zz[order], y[order]
    if zz.size < 2 or np.any(np.diff(zz) <= 0.0):
        raise SeakeepError("section z values must be distinct (at least two points)")
    if zz[0] > 0.0 or zz[-1] <= 0.0:
        raise SeakeepError("section must reach the waterline z = 0 and go below it")
    zw = np.concatenate(([0.0], zz[zz > 0.0]))
    bw = 2.0 * np.interp(zw, zz, y)
    beam = bw[0]
    if beam <= 0.0:
        return float("nan")
    k = float(wave_number)
    z0, z1, b0 = zw[:-1], zw[1:], bw[:-1]
    h = z1 - z0
    slope = (bw[1:] - b0) / h
    if k == 0.0:
        return float(np.sum(b0 * h + slope * h**2 / 2.0) / beam)  # limit: area / beam
    e0 = (np.exp(-k * z0) - np.exp(-k * z1)) / k
    integral = np.sum(b0 * e0 + slope * (-h * np.exp(-k * z1) / k + e0 / k))
    return float(-np.log(1.0 - k * integral / beam) / k)


def heave_exciting_force(
    x: ArrayLike,
    half_breadth: ArrayLike,
    wave_number: float,
    heading_deg: float,
    wave_amplitude: float,
    rho: float,
    g: float,
    smith_depth: ArrayLike | None = None,
) -> float:
    """F0 = 2 rho g za int y e^{-k d} cos(k x cos mu) dx, in phase with the wave at x = 0.

    smith_depth: None for the surface wave (book 4.12a, conservative), a scalar for the book's
    single mean depth T_m (4.11c), or one depth per station (section-wise Smith correction,
    e.g. from `smith_effective_depth`). Assumes fore-aft symmetry for the phase to be 0; the
    in-phase part is returned in any case. Force upward (wave crest lifts the hull).
    """
    xs = np.asarray(x, dtype=float)
    y = np.asarray(half_breadth, dtype=float)
    smith = 1.0 if smith_depth is None else np.exp(-wave_number * np.asarray(smith_depth, float))
    kx = wave_number * xs * np.cos(np.radians(heading_deg))
    return 2.0 * rho * g * wave_amplitude * integrate_stations(xs, y * smith * np.cos(kx))


def heave_force_coefficient(
    x: ArrayLike, half_breadth: ArrayLike, wave_number: float, heading_deg: float,
    length: float, beam: float,
) -> float:
    """f0 = F0/(rho g za L B) = (2/(L B)) int y cos(k x cos mu) dx (4.13); C_wp in beam seas."""
    xs = np.asarray(x, dtype=float)
    kx = wave_number * xs * np.cos(np.radians(heading_deg))
    return 2.0 * integrate_stations(xs, np.asarray(half_breadth) * np.cos(kx)) / (length * beam)


def pitch_exciting_moment(
    x: ArrayLike,
    half_breadth: ArrayLike,
    wave_number: float,
    heading_deg: float,
    wave_amplitude: float,
    rho: float,
    g: float,
    smith_depth: ArrayLike | None = None,
) -> float:
    """M0 = 2 rho g za int y x sin(k x cos mu) dx (book 4.19d); M = M0 sin(we t).

    The book's sign (bow-down moment positive in its axes); 0 in beam seas. The book uses
    the surface wave (smith_depth None); smith_depth as in `heave_exciting_force`.
    """
    xs = np.asarray(x, dtype=float)
    kx = wave_number * xs * np.cos(np.radians(heading_deg))
    smith = 1.0 if smith_depth is None else np.exp(-wave_number * np.asarray(smith_depth, float))
    integral = integrate_stations(xs, np.asarray(half_breadth) * smith * xs * np.sin(kx))
    return 2.0 * rho * g * wave_amplitude * integral


def pitch_moment_coefficient(
    x: ArrayLike, half_breadth: ArrayLike, wave_number: float, heading_deg: float,
    length: float, beam: float,
) -> float:
    """f_theta = 4 int y x sin(k x cos mu) dx / (B L^2), M0 = f_theta rho g za B L^2 / 2 (4.19f)."""
    xs = np.asarray(x, dtype=float)
    kx = wave_number * xs * np.cos(np.radians(heading_deg))
    integral = integrate_stations(xs, np.asarray(half_breadth) * xs * np.sin(kx))
    return 4.0 * integral / (beam * length**2)


def roll_exciting_moment(
    x: ArrayLike,
    half_breadth: ArrayLike,
    wave_number: float,
    heading_deg: float,
    wave_amplitude: float,
    rho: float,
    g: float,
) -> float:
    """M0 = (2/3) rho g k za sin mu int y^3 cos(k x cos mu) dx (book 4.26b); M = M0 sin(we t).

    In beam seas this is rho g k za I_T (waterplane transverse inertia). The book's simpler
    model M0 = Delta GM_T k za sin mu (4.26d-f) replaces BM_T by GM_T.
    """
    xs = np.asarray(x, dtype=float)
    mu = np.radians(heading_deg)
    kx = wave_number * xs * np.cos(mu)
    integral = integrate_stations(xs, np.asarray(half_breadth) ** 3 * np.cos(kx))
    return 2.0 / 3.0 * rho * g * wave_number * wave_amplitude * np.sin(mu) * integral


def roll_moment_coefficient(
    x: ArrayLike, half_breadth: ArrayLike, wave_number: float, heading_deg: float,
    length: float, beam: float, draft: float,
) -> float:
    """f_phi = M0/(rho g k za L B^2 T) = 2 sin mu int y^3 cos(k x cos mu) dx/(3 L B^2 T), 4.26c."""
    xs = np.asarray(x, dtype=float)
    mu = np.radians(heading_deg)
    kx = wave_number * xs * np.cos(mu)
    integral = integrate_stations(xs, np.asarray(half_breadth) ** 3 * np.cos(kx))
    return 2.0 * np.sin(mu) * integral / (3.0 * length * beam**2 * draft)


# --------------------------------------------------------------------------------------------
# Scaling and periods
# --------------------------------------------------------------------------------------------


# exponent of the Froude scale ratio lambda for each kind of quantity (model -> ship)
_FROUDE_EXPONENTS = {
    "length": 1.0,
    "area": 2.0,
    "volume": 3.0,
    "time": 0.5,
    "period": 0.5,
    "frequency": -0.5,
    "velocity": 0.5,
    "acceleration": 0.0,
    "angle": 0.0,
    "mass": 3.0,
    "force": 3.0,
    "moment": 4.0,
    "inertia": 5.0,
    "linear_stiffness": 2.0,  # N/m
    "angular_stiffness": 4.0,  # N m / rad
    "linear_damping": 2.5,  # N s/m
    "angular_damping": 4.5,  # N m s/rad
    "power": 3.5,
}


def froude_scale(
    value: ArrayLike,
    quantity: str,
    scale: float,
    *,
    to: str = "ship",
    density_ratio: float = 1.0,
) -> np.ndarray:
    """Scale a model value to the ship (to="ship") or back (to="model") by Froude similarity.

    scale: lambda = L_ship / L_model. Exponents: length 1, time/period 1/2, mass/force 3,
    moment 4, inertia 5, ... (see _FROUDE_EXPONENTS). density_ratio = rho_ship/rho_model
    multiplies quantities that carry mass (mass, force, moment, inertia, stiffness, damping,
    power), e.g. 1.99/1.9384 from fresh-water model to sea-going ship. Example 4.5: periods
    scale as sqrt(lambda); the ship-model correlation proof: T1 = lambda^(1/2) T2.
    """
    if quantity not in _FROUDE_EXPONENTS:
        raise SeakeepError(
            f"unknown quantity {quantity!r}; one of {', '.join(sorted(_FROUDE_EXPONENTS))}"
        )
    if not scale > 0.0 or not density_ratio > 0.0:
        raise SeakeepError("scale and density_ratio must be > 0")
    if to not in ("ship", "model"):
        raise SeakeepError(f"to must be 'ship' or 'model', got {to!r}")
    carries_mass = quantity in {"mass", "force", "moment", "inertia", "linear_stiffness",
                                "angular_stiffness", "linear_damping", "angular_damping", "power"}
    factor = scale ** _FROUDE_EXPONENTS[quantity] * (density_ratio if carries_mass else 1.0)
    return np.asarray(value, dtype=float) * (factor if to == "ship" else 1.0 / factor)


def heave_period_from_form(
    virtual_mass_ratio: float, block: float, draft: float, waterplane: float, g: float
) -> float:
    """T_z = 2 pi sqrt(C C_B T / (g C_wp)), C = (M + dM)/M (book 4.9b, Example 4.5)."""
    return float(2.0 * np.pi * np.sqrt(virtual_mass_ratio * block * draft / (g * waterplane)))


def roll_period(virtual_gyradius: float, gm: float, g: float) -> float:
    """T_phi = 2 pi k'_xx / sqrt(g GM_T) (book 4.25); k' includes the added inertia."""
    if gm <= 0.0:
        raise SeakeepError(f"GM_T must be > 0 for a roll period, got {gm!r}")
    return float(2.0 * np.pi * virtual_gyradius / np.sqrt(g * gm))


def roll_amplitude_effective_slope(
    omega: ArrayLike,
    speed: float,
    heading_deg: float,
    natural_frequency: float,
    damping_factor: float,
    g: float,
    depth: float = math.inf,
) -> np.ndarray:
    """Roll amplitude per unit wave amplitude (rad per unit length) of the book's 1-DOF roll.

    phi_a / za = mu(|we|/wn, kappa) k |sin mu|: the exciting moment c alpha_e sin(we t) with the
    effective wave slope alpha_e = k za sin mu (4.26d-f) and the magnification (4.31). An
    amplitude only (the phase depends on the axes; the strip-theory RAOs carry it). The book
    replaces BM_T by GM_T in the beam-sea moment; use it as the book's estimate.
    """
    w = np.asarray(omega, dtype=float)
    we = np.abs(encounter_frequency(w, speed, heading_deg, depth, g))
    k = wave_number(w, depth, g)
    tuning = we / natural_frequency
    return magnification(tuning, damping_factor) * k * abs(np.sin(np.radians(heading_deg)))


# --------------------------------------------------------------------------------------------
# Natural periods of a hull
# --------------------------------------------------------------------------------------------


def _sectional_added_mass_function(hull: Any, omega_lo: float, omega_hi: float
                                   ) -> tuple[Any, str]:
    """a33(omega) per section (kg/m) on [omega_lo, omega_hi] and the name of the method.

    The sections module is called once on a log-spaced grid of 40 frequencies (its cost is
    mostly per call) and interpolated monotonically (PCHIP) in between; outside the grid the
    end values are held.
    """
    sections = tuple(hull.sections)
    try:
        from seakeep_model.sections import compute_sections
    except ImportError:
        compute_sections = None
    if compute_sections is not None:
        # above K B/2 = 100 (K = w^2/g) a33 is at its infinite-frequency value to < 1 %, and
        # the close-fit Green function loses precision there: hold the end value beyond it
        # (a very slender hull with a small pitch gyradius has a pitch frequency far above)
        half_beam = max(float(hull.beam) / 2.0, 1e-9)
        omega_hi = min(omega_hi, math.sqrt(100.0 * float(hull.g) / half_beam))
        omega_lo = min(omega_lo, 0.5 * omega_hi)
        grid = np.geomspace(omega_lo, omega_hi, 40)
        coef = compute_sections(sections, grid, rho=hull.rho, g=hull.g)
        table = PchipInterpolator(grid, np.asarray(coef.a33, dtype=float), axis=1)

        def a33(omega: float) -> np.ndarray:
            return table(float(np.clip(omega, grid[0], grid[-1])))

        return a33, "sections.compute_sections (2-D heave added mass at the natural frequency)"
    warnings.warn(
        "seakeep_model.sections unavailable: natural periods use Lewis's high-frequency "
        "added-mass coefficient",
        RuntimeWarning,
        stacklevel=3,
    )
    beam = np.array([s.beam for s in sections])
    draft = np.array([s.draft for s in sections])
    area = np.array([s.area for s in sections])
    fixed = sectional_added_mass(beam, lewis_heave_coefficient(beam, draft, area), hull.rho)
    return (lambda omega: fixed), "Lewis high-frequency coefficient (fallback)"


def _solve_natural_frequency(dry: float, added: Any, c: float) -> float:
    """wn with wn^2 (dry + added(wn)) = c, added(w) >= 0."""
    if c <= 0.0:
        return 0.0
    w_dry = math.sqrt(c / dry)

    def residual(w: float) -> float:
        return w * w * (dry + float(added(w))) - c

    hi = w_dry
    if residual(hi) <= 0.0:  # no added mass at all
        return hi
    lo = _LOWEST_FRACTION * w_dry
    if residual(lo) > 0.0:
        raise SeakeepError(
            f"natural period: added mass above {1 / _LOWEST_FRACTION**2 - 1:.0f} times the "
            "dry mass or inertia; the hull's sections or mass look wrong")
    return float(brentq(residual, lo, hi, xtol=1e-10 * w_dry, rtol=1e-10))


def natural_period_estimates(hull: Any) -> dict[str, Any]:
    """Uncoupled natural periods of a Hull with the quantities behind them (SI).

    heave: a = M + int a33(x, wn) dx, c = hydrostatics.c33;
    pitch, about the transverse axis through the cog (levers from the LCG, as Examples
      4.12-4.14): a = I_yy + int a33(x, wn) (x - x_g)^2 dx,
      c = c55 + 2 x_g c35 + x_g^2 c33 (hydrostatics' c55, c35 are about the origin);
      the sectional heave added mass a33 is taken at the mode's own natural frequency (solved
      by root finding), as the book reads the sectional coefficient C at the frequency of
      motion (Examples 4.1, 4.12); from seakeep_model.sections when available, otherwise
      Lewis's high-frequency coefficient (with a RuntimeWarning).
    roll: a = M k'^2 with the virtual roll gyradius k' = k_xx sqrt(1 + 0.20) (the book's
      empirical "about 20 %" added roll inertia; hull.mass.virtual_roll_gyradius),
      c = hydrostatics.c44.
    Heave-pitch coupling (c35, a35) is ignored: these are 1-DOF periods.
    A mode without positive restoring has period inf.
    """
    hs = hull.hydrostatics
    x = np.asarray(hull.stations, dtype=float)
    lever2 = (x - float(hull.cog[0])) ** 2  # pitch about the transverse axis through the cog
    mass = float(hull.mass)
    i_yy = float(hull.inertia[1, 1])
    x_g = float(hull.cog[0])
    c55_cog = float(hs.c55) + 2.0 * x_g * float(hs.c35) + x_g**2 * float(hs.c33)
    dry = [math.sqrt(c / m) for c, m in ((hs.c33, mass), (c55_cog, i_yy)) if c > 0.0]
    w_lo, w_hi = (_LOWEST_FRACTION * min(dry), max(dry)) if dry else (0.1, 1.0)
    added, method = _sectional_added_mass_function(hull, w_lo, w_hi)

    def heave_added(w: float) -> float:
        return integrate_stations(x, added(w))

    def pitch_added(w: float) -> float:
        return integrate_stations(x, added(w) * lever2)

    w3 = _solve_natural_frequency(mass, heave_added, float(hs.c33))
    w5 = _solve_natural_frequency(i_yy, pitch_added, c55_cog)
    a44 = mass * virtual_roll_gyradius(float(hull.gyradius[0]), ROLL_ADDED_INERTIA_FRACTION) ** 2
    w4 = math.sqrt(hs.c44 / a44) if hs.c44 > 0.0 else 0.0

    def period(w: float) -> float:
        return 2.0 * math.pi / w if w > 0.0 else math.inf

    return {
        "period_heave": period(w3),
        "period_pitch": period(w5),
        "period_roll": period(w4),
        "added_mass_heave": heave_added(w3) if w3 > 0.0 else math.nan,
        "added_inertia_pitch": pitch_added(w5) if w5 > 0.0 else math.nan,
        "added_inertia_roll": a44 - mass * float(hull.gyradius[0]) ** 2,
        "added_mass_method": method,
    }


def natural_periods(hull: Any) -> dict[str, float]:
    """{'period_heave', 'period_pitch', 'period_roll'} in s: see `natural_period_estimates`."""
    est = natural_period_estimates(hull)
    return {key: float(est[key]) for key in ("period_heave", "period_pitch", "period_roll")}
