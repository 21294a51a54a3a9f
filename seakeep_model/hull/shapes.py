"""Section shapes: Wigley, box, Lewis forms, and the parametric Lewis hull.

Every builder returns `Section`s (starboard half, keel first, z down, z = 0 the waterline).
Above the waterline all parametric sections are wall-sided up to the deck at
z = -(depth - draft): the waterline half-breadth is continued vertically. (The Wigley
formula continued above z = 0 would give tumblehome, which no real hull has.)

Lewis form (Lewis 1929; e.g. Journee, "Quick strip theory calculations", TU Delft 1992):
the section is the conformal image of a half circle,

    y(theta) = M [(1 + a1) sin(theta) - a3 sin(3 theta)]      half-breadth
    z(theta) = M [(1 - a1) cos(theta) + a3 cos(3 theta)]      depth below the waterline
    theta = 0 at the keel, pi/2 at the waterline,

with H0 = B/(2T) = (1 + a1 + a3)/(1 - a1 + a3) and sectional area coefficient
sigma = S/(B T) = (pi/4) (1 - a1^2 - 3 a3^2)/((1 + a3)^2 - a1^2). Conventional (not
re-entrant) forms exist for sigma_min(H0) < sigma < sigma_max(H0) (`lewis_sigma_range`).
Full forms (a3 < -(1 - a1)/9, e.g. sigma > ~0.98 at B/T ~ 2) dip below the keel depth off
the centreline (by 1-3 % of T); such bottoms are capped flat at z = T and the Lewis sigma is
raised until the capped section has the requested area, so every section built here has
exactly the requested beam, draft and area (`lewis_points`).

Parametric Lewis hull (geometry kind "lewis"), xi = 2x/L in [-1, 1]:

    waterline half-breadth   b(xi) = B/2 (1 - |xi|^nw),     nw = Cwp/(1 - Cwp)
    sectional area           S(xi) = Cm B T (1 - |xi|^np),  np = Cp/(1 - Cp),  Cp = Cb/Cm

so that the waterplane coefficient is exactly Cwp, the prismatic Cp, the block Cb and the
midship Cm (mean of 1 - |xi|^n over [-1, 1] is n/(n + 1)). An optional LCB gives the fore
and aft bodies different exponents np (same Cp, centroid at the LCB). Each station is the Lewis form
with beam 2 b(xi), draft T and sigma = S/(2 b T), which tends to Cm np/nw at the ends. Where
sigma leaves the Lewis range or exceeds 1 (only in the ends) it is clamped, which
changes the area there, and the prismatic coefficient of the area curve is then corrected
until the block coefficient is met (and the LCB, by the fore/aft exponents); a request
that the clamped family cannot meet is an error naming the coefficient, not a different hull.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from seakeep_model.hull.hydrostatics import integrate
from seakeep_model.hull.section import Section

_LEWIS_MARGIN = 1e-3  # keep sigma this fraction inside the Lewis range (avoid cusped forms)


def wigley_section(x: float, length: float, beam: float, draft: float, depth: float,
                   n_points: int = 41) -> Section:
    """Wigley section y = B/2 (1 - (2x/L)^2)(1 - (z/T)^2) below the waterline, wall-sided above.

    Points are cosine-spaced in z (dense near the keel where y varies fastest).
    """
    fx = max(1.0 - (2.0 * x / length) ** 2, 0.0)
    z = draft * np.cos(np.linspace(0.0, 0.5 * np.pi, n_points))  # T ... 0
    z[-1] = 0.0
    y = 0.5 * beam * fx * (1.0 - (z / draft) ** 2)
    return _with_deck(x, y, z, draft, depth)


def box_section(x: float, beam: float, draft: float, depth: float) -> Section:
    """Rectangular section of beam B, draft T and depth D (keel to deck)."""
    half = 0.5 * beam
    return Section(x, np.array([half, half, half]), np.array([draft, 0.0, draft - depth]))


def lewis_sigma_range(h0: float) -> tuple[float, float]:
    """(sigma_min, sigma_max) of conventional Lewis forms for H0 = B/(2T) (Journee 1992)."""
    h0 = max(h0, 1e-12)
    lo = 3.0 * math.pi / 32.0 * (2.0 - (h0 if h0 < 1.0 else 1.0 / h0))
    hi = math.pi / 32.0 * (10.0 + h0 + 1.0 / h0)
    return lo, hi


def lewis_coefficients(beam: float, draft: float, sigma: float) -> tuple[float, float, float]:
    """Lewis parameters (a1, a3, M) of the form with this beam, draft and area coefficient.

    M is the scale (m). Raises ValueError outside the range of real Lewis solutions.
    """
    if beam <= 0.0 or draft <= 0.0:
        raise ValueError("Lewis form needs beam > 0 and draft > 0")
    h0 = beam / (2.0 * draft)
    r = (h0 - 1.0) / (h0 + 1.0)
    c1 = (3.0 + 4.0 * sigma / math.pi) + (1.0 - 4.0 * sigma / math.pi) * r * r
    disc = 9.0 - 2.0 * c1
    if disc < 0.0:
        raise ValueError(f"no Lewis form with B/T = {beam / draft:.4g} and sigma = {sigma:.4g}")
    a3 = (-c1 + 3.0 + math.sqrt(disc)) / c1
    a1 = r * (a3 + 1.0)
    scale = 0.5 * beam / (1.0 + a1 + a3)
    return a1, a3, scale


def _lewis_curve(a1: float, a3: float, scale: float, theta: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
    y = scale * ((1.0 + a1) * np.sin(theta) - a3 * np.sin(3.0 * theta))
    z = scale * ((1.0 - a1) * np.cos(theta) + a3 * np.cos(3.0 * theta))
    return y, z


def _capped_points(beam: float, draft: float, sigma_lewis: float, n_points: int
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Lewis points keel -> waterline; a bottom dipping below z = draft is capped flat there.

    The bottom dips iff (1 - a1) + 9 a3 < 0 (then z'' > 0 at the keel). With c = cos(theta),
    z = draft is the cubic M[(1 - a1) c + a3 (4c^3 - 3c)] = M(1 - a1 + a3), whose root c = 1
    is the keel; the other positive root c0 = (-1 + sqrt(1 - (1 - a1 + a3)/a3))/2 is where
    the contour rises back through z = draft.
    """
    a1, a3, scale = lewis_coefficients(beam, draft, sigma_lewis)
    theta0 = 0.0
    if (1.0 - a1) + 9.0 * a3 < 0.0:  # implies a3 < 0
        c0 = 0.5 * (-1.0 + math.sqrt(1.0 - (1.0 - a1 + a3) / a3))
        theta0 = math.acos(min(max(c0, 0.0), 1.0))
    theta = np.linspace(theta0, 0.5 * np.pi, n_points)
    y, z = _lewis_curve(a1, a3, scale, theta)
    z[0], y[-1], z[-1] = draft, 0.5 * beam, 0.0
    if theta0 == 0.0:
        y[0] = 0.0
    return y, z


def _polyline_area(y: np.ndarray, z: np.ndarray) -> float:
    """Both-sides area below z = 0 of a keel-to-waterline half-breadth polyline."""
    return float(2.0 * np.sum(0.5 * (y[1:] + y[:-1]) * -np.diff(z)) + 0.0)


def lewis_points(beam: float, draft: float, sigma: float, n_points: int = 41
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Points (y, z) of a Lewis-type form from the keel to the waterline (z = 0).

    Beam, draft and the area S = sigma B T of the polyline are honoured. Full Lewis forms
    whose bottom dips below z = draft off the centreline (a3 < -(1 - a1)/9) are capped
    flat at z = draft (first point then has y > 0), and the Lewis sigma is raised until
    the capped polyline has the requested area. ValueError if no such form exists.
    """
    lo, hi = lewis_sigma_range(beam / (2.0 * draft))
    if not lo <= sigma <= hi:
        raise ValueError(
            f"sigma = {sigma:.4g} is outside the Lewis range [{lo:.4g}, {hi:.4g}] "
            f"for B/T = {beam / draft:.4g}"
        )
    target = sigma * beam * draft

    def area_error(s: float) -> float:
        return _polyline_area(*_capped_points(beam, draft, s, n_points)) - target

    sigma_lewis = sigma
    if area_error(sigma) < -1e-9 * target:  # capped: raise sigma to restore the area
        top = hi * (1.0 - _LEWIS_MARGIN)
        if area_error(top) < 0.0:
            raise ValueError(f"no capped Lewis form reaches sigma = {sigma:.4g}")
        sigma_lewis = brentq(area_error, sigma, top, xtol=1e-14, rtol=1e-13)
    y, z = _capped_points(beam, draft, sigma_lewis, n_points)
    if np.any(y < -1e-12 * beam) or np.any(np.diff(z) >= 0.0):
        raise ValueError(
            f"the Lewis form with B/T = {beam / draft:.4g}, sigma = {sigma:.4g} is re-entrant"
        )
    return np.maximum(y, 0.0), z


def clamp_lewis_sigma(beam: float, draft: float, sigma: float) -> float:
    """sigma moved (if needed) just inside the conventional Lewis range for this B/T and
    below 1 (a section fuller than its B x T rectangle would bulge beyond the waterline
    beam, which strip-theory section methods reject)."""
    lo, hi = lewis_sigma_range(beam / (2.0 * draft))
    hi = min(hi, 1.0)
    return min(max(sigma, lo * (1.0 + _LEWIS_MARGIN)), hi * (1.0 - _LEWIS_MARGIN))


def lewis_section(x: float, beam: float, draft: float, sigma: float, depth: float,
                  n_points: int = 41) -> Section:
    """Lewis-form section (exact sigma; ValueError if not a conventional form), wall-sided above.

    A zero beam gives a zero-width (dry) section.
    """
    if beam <= 0.0:
        return Section(x, np.zeros(2), np.array([draft, draft - depth]))
    y, z = lewis_points(beam, draft, sigma, n_points)
    return _with_deck(x, y, z, draft, depth)


def area_curve_exponents(prismatic: float, lcb_fraction: float) -> tuple[float, float]:
    """Exponents (n_aft, n_fwd) of S(xi) = Smax (1 - |xi|^n) aft / forward of midship with
    prismatic coefficient `prismatic` and centre at xi = lcb_fraction (= LCB / (L/2)).

    Each half-body of exponent n has mean n/(n+1) and first moment n/(2(n+2)); with the
    half-body prismatics p_aft = Cp - d, p_fwd = Cp + d, d is found by bisection.
    ValueError if that LCB cannot be reached with this prismatic.
    """

    def n_of(p: float) -> float:
        return p / (1.0 - p)

    def lcb_of(d: float) -> float:
        na, nf = n_of(prismatic - d), n_of(prismatic + d)
        return (nf / (2.0 * (nf + 2.0)) - na / (2.0 * (na + 2.0))) / (2.0 * prismatic)

    if lcb_fraction == 0.0:
        n = n_of(prismatic)
        return n, n
    d_max = min(prismatic, 1.0 - prismatic) * (1.0 - 1e-9)
    sign = 1.0 if lcb_fraction > 0.0 else -1.0
    if abs(lcb_of(sign * d_max)) < abs(lcb_fraction):
        raise ValueError(f"an LCB of {lcb_fraction:.4g} L/2 is out of reach with a prismatic "
                         f"coefficient of {prismatic:.4g} (at most {abs(lcb_of(d_max)):.4g})")
    lo, hi = 0.0, sign * d_max
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if abs(lcb_of(mid)) < abs(lcb_fraction):
            lo = mid
        else:
            hi = mid
    d = 0.5 * (lo + hi)
    return n_of(prismatic - d), n_of(prismatic + d)


def parametric_lewis_sections(length: float, beam: float, draft: float, depth: float,
                              block: float, midship: float, waterplane: float,
                              n_stations: int, lcb: float = 0.0) -> tuple[Section, ...]:
    """The parametric Lewis hull of the module docstring, `n_stations` equally spaced.

    `lcb` (m, forward +) moves the centre of the sectional-area curve by giving the fore
    and aft bodies different exponents (`area_curve_exponents`); the waterline stays
    symmetric (LCF at midship). Clamping sigma in the ends changes their area, so the
    prismatic coefficient fed to the area curve is corrected (Brent's method) until the
    stations, integrated by Simpson's rule as the hydrostatics do, give the block
    coefficient asked for, and the LCB fed to it by a secant iteration until the stations'
    LCB is the one asked for (1e-7 L). ValueError naming the block or the LCB when no such
    hull is in the family (`_check_reached`: a waterplane too fine for the fullness).
    """
    xs = np.linspace(-0.5 * length, 0.5 * length, n_stations)
    target = block * length * beam * draft

    def build(prismatic: float, lcb_in: float) -> tuple[Section, ...]:
        return _lewis_stations(xs, length, beam, draft, depth, midship, waterplane,
                               prismatic, lcb_in)

    def fit_block(lcb_in: float, cp: float, widths: tuple[float, ...]) -> float:
        def excess(prismatic: float) -> float:
            areas = np.array([sec.area for sec in build(prismatic, lcb_in)])
            return integrate(areas, xs) - target

        for width in widths:  # brackets about the last prismatic; skip unbuildable ones
            lo, hi = max(0.05, cp - width), min(0.995, cp + width)
            try:
                if excess(lo) < 0.0 < excess(hi):
                    return float(brentq(excess, lo, hi, xtol=1e-10))
            except ValueError:  # the LCB is out of reach at a trial prismatic
                continue
        return cp

    def lcb_of(cp: float, lcb_in: float) -> float:
        areas = np.array([sec.area for sec in build(cp, lcb_in)])
        return integrate(areas * xs, xs) / integrate(areas, xs)

    cp, lcb_in = fit_block(lcb, block / midship, (0.25, 0.1, 0.03, 0.01)), lcb
    if lcb != 0.0:  # the clamped ends also move the LCB: secant iteration on the input LCB
        prev: tuple[float, float] | None = None
        for _ in range(20):
            try:
                got = lcb_of(cp, lcb_in)
            except ValueError:
                break
            error = lcb - got
            if abs(error) < 1e-7 * length:
                break
            gain = 1.0
            if prev is not None and abs(lcb_in - prev[0]) > 1e-12 * length:
                gain = (got - prev[1]) / (lcb_in - prev[0])
                gain = gain if 0.2 < gain < 5.0 else 1.0
            prev = (lcb_in, got)
            lcb_in += error / gain
            cp = fit_block(lcb_in, cp, (0.01, 0.03, 0.1, 0.25))
    try:
        sections = build(cp, lcb_in)
    except ValueError:
        sections = build(block / midship, lcb)
    _check_reached(sections, xs, target, lcb, length, beam, draft, block, midship, waterplane)
    return sections


# the parametric hull's block coefficient and LCB must be met to these (the solves above
# reach 1e-10 on the prismatic and 1e-7 L): otherwise the request is out of the family's reach
_BLOCK_RTOL, _LCB_TOL = 1e-7, 1e-6


def _check_reached(sections, xs: np.ndarray, target: float, lcb: float, length: float,
                   beam: float, draft: float, block: float, midship: float,
                   waterplane: float) -> None:
    """ValueError naming the block coefficient or the LCB when the stations (integrated by
    Simpson's rule, as the hydrostatics do) miss them: where the Lewis sigma of the ends is
    clamped (a waterplane too fine for so full an area curve) the clamping takes away area
    that no prismatic of the area curve gives back, together with an LCB far from midship."""
    areas = np.array([sec.area for sec in sections])
    volume = integrate(areas, xs)
    got_block = volume / (length * beam * draft)
    got_lcb = integrate(areas * xs, xs) / volume if volume > 0.0 else 0.0
    hint = (f"with midship {midship:g} and waterplane {waterplane:g} the parametric Lewis "
            "hull's end sections are clamped to the Lewis-form range; a larger waterplane "
            "coefficient, a smaller block or an LCB nearer midship is within reach")
    if abs(got_block - block) > _BLOCK_RTOL * block:
        raise ValueError(f"block {block:g} (with an LCB of {lcb:g} m) is out of reach: the "
                         f"nearest hull has block {got_block:.6g}; {hint}")
    if abs(got_lcb - lcb) > _LCB_TOL * length:
        raise ValueError(f"lcb {lcb:g} m (with block {block:g}) is out of reach: the nearest "
                         f"hull has its LCB at {got_lcb:.6g} m; {hint}")


def _lewis_stations(xs: np.ndarray, length: float, beam: float, draft: float, depth: float,
                    midship: float, waterplane: float, prismatic: float, lcb: float
                    ) -> tuple[Section, ...]:
    nw = waterplane / (1.0 - waterplane)
    n_aft, n_fwd = area_curve_exponents(prismatic, 2.0 * lcb / length)
    sections = []
    for x in xs:
        xi = min(abs(2.0 * x / length), 1.0)
        n_p = n_fwd if x > 0.0 else n_aft
        bx = beam * (1.0 - xi**nw)
        area = midship * beam * draft * (1.0 - xi**n_p)
        if bx <= 1e-9 * beam or area <= 0.0:
            sections.append(Section(x, np.zeros(2), np.array([draft, draft - depth])))
            continue
        sigma = clamp_lewis_sigma(bx, draft, area / (bx * draft))
        sections.append(lewis_section(x, bx, draft, sigma, depth))
    return tuple(sections)


def _with_deck(x: float, y: np.ndarray, z: np.ndarray, draft: float, depth: float) -> Section:
    """Append the wall-sided part from the waterline (last point) up to the deck."""
    if depth > draft:
        y = np.append(y, y[-1])
        z = np.append(z, draft - depth)
    return Section(x, y, z)
