"""Deep-water free-surface wave functions shared by the multipole and close-fit methods.

Complex *spatial* coordinate w = z + i y (z down, y to starboard); the calm free surface is
Re w = 0 and the fluid is Re w >= 0. Time dependence e^{+i omega t}; K = omega^2/g.

The regular principal-value integral

    F(u) = PV int_0^inf e^{-k u} / (k - K) dk,   Re u >= 0,

is analytic in the right half plane (the pole only makes the integral a PV). In closed form,
with x = -K u and the principal-branch exponential integral E1 (scipy.special.exp1, complex
argument),

    F(u) = e^{x} [ E1(x) + i pi sgn(Im x) ]      (= -e^{-Ku} Ei(K u), continued),

the i pi term cancelling the 2 pi i jump of E1 across its cut (x < 0 real, i.e. u > 0 real),
where F is real (= -e^{-Ku} Ei(Ku)). It satisfies F' = -1/u - K F, so
(K + d/dz) Re F(w) = Re(-1/w) = 0 on the free surface w = i y: Re F(w) is the free-surface
source at the origin (~ -ln r near it). Far away, Re F(w) -> -pi e^{-Kz} sin(K|y|); adding
-i pi e^{-Kz} cos(K y) (temporal i) makes the outgoing source

    G0(w) = Re F(w) - i pi Re e^{-K w}  ~  -i pi e^{-Kz} e^{-i K |y|}   (|y| -> inf).

An antiderivative is A(u) = -(F(u) + ln u)/K (principal ln, analytic for Re u > 0).
"""

from __future__ import annotations

import numpy as np
from scipy.special import exp1


def pv_wave_integral(u: np.ndarray, k: np.ndarray | float) -> np.ndarray:
    """F(u) = PV int_0^inf e^{-k' u}/(k' - K) dk' (complex analytic in u), K = k > 0."""
    x = -np.asarray(k) * np.asarray(u, dtype=complex)
    e1 = exp1(x)
    s = np.sign(x.imag)
    bracket = e1 + 1j * np.pi * s
    # on the cut (Im x == 0) the PV value is the real part
    bracket = np.where(x.imag == 0.0, e1.real + 0j, bracket)
    return np.exp(x) * bracket


def pv_wave_antiderivative(u: np.ndarray, k: np.ndarray | float) -> np.ndarray:
    """A(u) with A' = F: A = -(F(u) + ln u)/K."""
    u = np.asarray(u, dtype=complex)
    return -(pv_wave_integral(u, k) + np.log(u)) / k
