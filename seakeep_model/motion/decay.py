"""Decay-test analysis: damping of roll (or heave, pitch) from a free-decay record.

The book's procedure (Bhattacharyya Sec. 4.5, "damping from calm-water extinction curves"):

1. the peaks of the record, port and starboard alternately (`find_peaks`; both signs, each
   refined by a parabola through the three samples around it);
2. the *curve of declining angles*: |peak| against time (`Peaks.amplitudes`);
3. the *curve of extinction*: the loss per single swing (half cycle) delta = |phi_n| - |phi_n+1|
   against the mean angle phi_m = (|phi_n| + |phi_n+1|)/2 (`extinction_curve`);
4. its coefficients by least squares (`fit_extinction`): the book's linear law
   delta = a phi_m (4.20, a = K1), or delta = a phi_m + b phi_m^2 (linear + quadratic damping);
5. from them the damping factor and coefficients (`damping_from_extinction`).

Relations used. For a x'' + b1 x' + b2 x'|x'| + c x = 0 and small damping, the energy lost in a
half swing, c phi_m delta (exact), equals the work of the damping over that half swing at the
mean amplitude: delta = (pi b1/(2 a wn)) phi_m + (4 b2/(3 a)) phi_m^2. For linear damping the
exact half-swing ratio is e^{-nu Td/2}, so delta/phi_m = 2 tanh(h/2), h = pi kappa/sqrt(1-kappa^2)
(the book's approximation a = K1 ~ pi kappa is its small-damping limit). The quadratic
coefficient b and b2 need the record in radians (or metres); the linear a is unit-free.
The declining-angle curve gives nu directly: ln|phi_n| = const - nu t_n (exact for linear
damping), and the peak spacing gives Td/2.
The book warns that decay tests are unreliable for heave and pitch, whose damping is large
(few peaks); the functions work for them but need several clean peaks.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep_model.errors import SeakeepError

__all__ = [
    "DecayAnalysis",
    "ExtinctionFit",
    "Peaks",
    "analyse_decay",
    "damping_factor_from_extinction",
    "damping_from_extinction",
    "equivalent_linear_damping",
    "extinction_coefficient_from_point",
    "extinction_curve",
    "find_peaks",
    "fit_declining_angles",
    "fit_extinction",
]


@dataclass(frozen=True)
class Peaks:
    """Successive extremes of a decay record: times (s) and signed values, alternating in sign."""

    times: np.ndarray
    values: np.ndarray

    @property
    def amplitudes(self) -> np.ndarray:
        """|values|: the curve of declining angles."""
        return np.abs(self.values)


def _vertex(t3: np.ndarray, x3: np.ndarray) -> tuple[float, float]:
    """Vertex of the parabola through three points (any spacing)."""
    t0 = t3[1]
    u = t3 - t0
    coef = np.polyfit(u, x3, 2)
    if coef[0] == 0.0:
        return float(t0), float(x3[1])
    u_v = -coef[1] / (2.0 * coef[0])
    u_v = float(np.clip(u_v, u[0], u[2]))
    return float(t0 + u_v), float(np.polyval(coef, u_v))


def find_peaks(
    t: np.ndarray,
    x: np.ndarray,
    *,
    offset: float = 0.0,
    include_start: bool = False,
    min_amplitude: float = 0.0,
) -> Peaks:
    """Peaks of both signs of a decay record, one per half cycle, parabola-interpolated.

    The record (minus `offset`, the equilibrium) is split at its zero crossings; in each part
    the sample of largest |x| is refined by the parabola through it and its neighbours. A
    largest sample at the very start counts only if include_start (a release from rest);
    one at the very end never counts. Peaks below min_amplitude end the list (noise floor).
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float) - offset
    if t.ndim != 1 or t.shape != x.shape or t.size < 3:
        raise SeakeepError("decay record: t and x must be 1-D arrays of equal length >= 3")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise SeakeepError("decay record contains non-finite values")
    if np.any(np.diff(t) <= 0.0):
        raise SeakeepError("decay record: times must increase strictly")
    positive = x >= 0.0
    cuts = np.flatnonzero(positive[1:] != positive[:-1]) + 1
    bounds = np.concatenate(([0], cuts, [x.size]))
    times: list[float] = []
    values: list[float] = []
    for start, stop in zip(bounds[:-1], bounds[1:], strict=True):
        j = start + int(np.argmax(np.abs(x[start:stop])))
        if j == 0:
            if not include_start:
                continue
            tp, xp = t[0], x[0]
        elif j == x.size - 1:
            continue
        else:
            tp, xp = _vertex(t[j - 1 : j + 2], x[j - 1 : j + 2])
        if abs(xp) < min_amplitude:
            break
        times.append(tp)
        values.append(xp)
    return Peaks(np.array(times), np.array(values) + 0.0)


def extinction_curve(amplitudes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(mean angle, decrement) per single swing from successive amplitudes |phi_n| (Table 4.14)."""
    amp = np.abs(np.asarray(amplitudes, dtype=float))
    if amp.ndim != 1 or amp.size < 2:
        raise SeakeepError("extinction curve needs at least two successive amplitudes")
    return 0.5 * (amp[:-1] + amp[1:]), amp[:-1] - amp[1:]


@dataclass(frozen=True)
class ExtinctionFit:
    """delta = a phi_m + b phi_m^2 (b = 0 for the linear form), fitted by least squares."""

    a: float
    b: float
    form: str
    rms_residual: float

    def decrement(self, mean_amplitude: np.ndarray) -> np.ndarray:
        """Loss per single swing at the mean amplitude."""
        m = np.asarray(mean_amplitude, dtype=float)
        return self.a * m + self.b * m**2


def fit_extinction(
    mean_amplitude: np.ndarray, decrement: np.ndarray, form: str = "linear"
) -> ExtinctionFit:
    """Least-squares extinction coefficients: form "linear" (delta = a phi, through the origin,
    book eq. 4.20) or "quadratic" (delta = a phi + b phi^2)."""
    m = np.asarray(mean_amplitude, dtype=float)
    d = np.asarray(decrement, dtype=float)
    if m.shape != d.shape or m.ndim != 1:
        raise SeakeepError("mean amplitudes and decrements must be 1-D arrays of equal length")
    if form == "linear":
        design = m[:, None]
    elif form == "quadratic":
        design = np.column_stack((m, m**2))
    else:
        raise SeakeepError(f"form must be 'linear' or 'quadratic', got {form!r}")
    if m.size < design.shape[1]:
        raise SeakeepError(f"{form} extinction fit needs at least {design.shape[1]} swings")
    coef, *_ = np.linalg.lstsq(design, d, rcond=None)
    resid = d - design @ coef
    b = float(coef[1]) if form == "quadratic" else 0.0
    return ExtinctionFit(float(coef[0]), b, form, float(np.sqrt(np.mean(resid**2))))


def extinction_coefficient_from_point(mean_amplitude: float, decrement: float) -> float:
    """The book's one-point K1 = delta/phi_m read off the faired curve (text: 2.1/7 = 0.3)."""
    if mean_amplitude <= 0.0:
        raise SeakeepError("mean amplitude must be > 0")
    return decrement / mean_amplitude


def damping_factor_from_extinction(a: float, *, exact: bool = True) -> float:
    """Damping factor kappa from the linear extinction coefficient a (= K1, per single swing).

    exact: inverts a = 2 tanh(h/2), h = pi kappa/sqrt(1 - kappa^2) (linear damping);
    exact=False: the small-damping relation kappa = a/pi.
    """
    if not 0.0 <= a < 2.0:
        raise SeakeepError(f"linear extinction coefficient must be in [0, 2), got {a!r}")
    if not exact:
        return a / np.pi
    h = 2.0 * np.arctanh(a / 2.0)
    return float(h / np.sqrt(np.pi**2 + h**2))


def damping_from_extinction(
    fit: ExtinctionFit, virtual_inertia: float, natural_frequency: float
) -> tuple[float, float]:
    """(b1, b2) of a x'' + b1 x' + b2 x'|x'| + c x = 0 from an extinction fit.

    b1 = 2 a_v wn kappa(fit.a) (exact linear relation), b2 = 3 a_v fit.b / 4 (energy balance;
    the record in rad or m). a_v = virtual mass or inertia, wn = natural frequency (rad/s).
    """
    if virtual_inertia <= 0.0 or natural_frequency <= 0.0:
        raise SeakeepError("virtual inertia and natural frequency must be > 0")
    kappa = damping_factor_from_extinction(fit.a)
    return 2.0 * virtual_inertia * natural_frequency * kappa, 0.75 * virtual_inertia * fit.b


def equivalent_linear_damping(b1: float, b2: float, amplitude: float, omega: float) -> float:
    """b_eq = b1 + (8/(3 pi)) omega x_a b2: same energy per cycle at amplitude x_a, frequency w."""
    return b1 + 8.0 / (3.0 * np.pi) * omega * amplitude * b2


def fit_declining_angles(times: np.ndarray, amplitudes: np.ndarray) -> tuple[float, float]:
    """(nu, A0) of |phi_n| = A0 e^{-nu t_n} by least squares on the logarithm."""
    t = np.asarray(times, dtype=float)
    amp = np.abs(np.asarray(amplitudes, dtype=float))
    if t.size < 2 or np.any(amp <= 0.0):
        raise SeakeepError("declining-angle fit needs at least two non-zero peaks")
    slope, intercept = np.polyfit(t, np.log(amp), 1)
    return float(-slope), float(np.exp(intercept))


@dataclass(frozen=True)
class DecayAnalysis:
    """Everything a decay record gives (frequencies rad/s, nu 1/s, periods s)."""

    peaks: Peaks
    damped_period: float
    damped_frequency: float
    decay_constant: float  # nu from the declining-angle curve
    natural_frequency: float  # sqrt(wd^2 + nu^2)
    damping_factor: float  # nu / wn
    extinction_linear: ExtinctionFit
    extinction_quadratic: ExtinctionFit | None
    damping_linear: float | None  # 2 a_v nu, if virtual_inertia was given
    damping_quadratic: tuple[float, float] | None  # (b1, b2), if virtual_inertia was given


def analyse_decay(
    t: np.ndarray,
    x: np.ndarray,
    *,
    virtual_inertia: float | None = None,
    offset: float = 0.0,
    include_start: bool = False,
    min_amplitude: float = 0.0,
) -> DecayAnalysis:
    """Analyse a free-decay record (x in rad or m, t in s); see the module docstring.

    virtual_inertia: the virtual mass/inertia a (SI), to turn factors into coefficients.
    Needs at least three peaks (four for the quadratic extinction fit).
    """
    peaks = find_peaks(
        t, x, offset=offset, include_start=include_start, min_amplitude=min_amplitude
    )
    n = peaks.times.size
    if n < 3:
        raise SeakeepError(f"decay record has {n} peaks; at least 3 are needed")
    half_period = np.polyfit(np.arange(n), peaks.times, 1)[0]
    td = 2.0 * float(half_period)
    wd = 2.0 * np.pi / td
    nu, _ = fit_declining_angles(peaks.times, peaks.amplitudes)
    wn = float(np.hypot(wd, nu))
    mean, dec = extinction_curve(peaks.amplitudes)
    lin = fit_extinction(mean, dec, "linear")
    quad = fit_extinction(mean, dec, "quadratic") if mean.size >= 3 else None
    b_lin = b_quad = None
    if virtual_inertia is not None:
        b_lin = 2.0 * virtual_inertia * nu
        if quad is not None:
            b_quad = damping_from_extinction(quad, virtual_inertia, wn)
    return DecayAnalysis(peaks, td, wd, nu, wn, nu / wn, lin, quad, b_lin, b_quad)
