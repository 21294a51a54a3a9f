"""Test helpers for the strip-theory tests: a ship from the hull geometry with simple,
smooth, physically-shaped sectional coefficients (used where the assertion does not
depend on the 2-D hydrodynamics: symmetries, method differences, conversions, limits)."""

from __future__ import annotations

import numpy as np

from seakeep_model.strip.ship import SectionTable, StripShip, submerged_contour


def synthetic_table(beam, draft, omega, rho=1025.0, g=9.81) -> SectionTable:
    """Smooth analytic stand-ins: heave a33 = C rho pi b^2/8, b33 from a radiated-wave
    ratio that peaks at moderate w^2 b/2g; sway and roll alike; levers below O1."""
    b, t, w = np.asarray(beam)[:, None], np.asarray(draft)[:, None], np.asarray(omega)[None]
    nu = w**2 * b / (2 * g)
    a33 = rho * np.pi * b**2 / 8 * (1.0 + 0.4 * np.exp(-3 * nu))
    b33 = rho * g**2 / w**3 * (np.tanh(2 * nu) * np.exp(-nu)) ** 2 * 0.5 * np.ones_like(b)
    b33 = np.where(b > 0, b33, 0.0)
    a22 = rho * np.pi * t**2 / 2 * (1.0 + 0.2 * np.exp(-2 * nu))
    b22 = rho * g**2 / w**3 * (np.tanh(nu * t / np.maximum(b, 1e-9)) * np.exp(-nu)) ** 2
    b22 = np.where(b > 0, b22, 0.0)
    l_eta, l_w = 0.45 * t + 0.1 * t * np.exp(-nu), 0.55 * t
    a44 = rho * np.pi * b**4 / 256 * np.ones_like(w)
    return SectionTable(omega=np.asarray(omega, float), a33=a33, b33=b33, a22=a22, b22=b22,
                        a44=a44, b44=b22 * l_w**2, a24=a22 * l_eta, b24=b22 * l_w,
                        a33_inf=a33[:, -1].copy(), a22_inf=a22[:, -1].copy(),
                        a44_inf=a44[:, -1].copy(), a24_inf=(a22 * l_eta)[:, -1].copy())


def synthetic_ship(hull, omega=None, table=None) -> StripShip:
    omega = np.linspace(0.05, 6.0, 120) if omega is None else omega
    secs = hull.sections
    beam = np.array([s.beam for s in secs])
    draft = np.array([s.draft for s in secs])
    table = table or synthetic_table(beam, draft, omega, hull.rho, hull.g)
    hs = hull.hydrostatics
    c = np.zeros((6, 6))
    c[2, 2], c[2, 4], c[4, 2], c[3, 3], c[4, 4] = hs.c33, hs.c35, hs.c35, hs.c44, hs.c55
    return StripShip(
        name=hull.name, rho=hull.rho, g=hull.g, x=np.array([s.x for s in secs]), beam=beam,
        draft=draft, area=np.array([s.area for s in secs]),
        contours=tuple(submerged_contour(s.y, s.z) for s in secs), table=table,
        mass=hull.mass, cog=np.asarray(hull.cog), inertia=np.asarray(hull.inertia),
        restoring=c, length=hull.length)
