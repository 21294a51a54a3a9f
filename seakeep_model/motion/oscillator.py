"""The linear one-degree-of-freedom oscillator of heave, pitch and roll.

    a x'' + b x' + c x = F0 cos(we t + psi)

with a the virtual mass (or virtual moment of inertia), b the linear damping coefficient and
c the restoring coefficient (Bhattacharyya, *Dynamics of Marine Vehicles*, Ch. 4, eqs 4.1-4.8;
the same equation serves heave, pitch 4.18-4.19 and roll 4.22-4.34). Units are consistent (SI
in the project; the book's ft-lb-s in the validation tests): for heave kg, N s/m, N/m and N;
for a rotation kg m^2, N m s/rad, N m/rad and N m.

Names used throughout (the book's):

* natural frequency  wn = sqrt(c/a), natural period Tn = 2 pi / wn;
* decaying constant  nu = b / (2a)  (1/s);
* damping factor     kappa = nu / wn  (the damping ratio, fraction of critical);
* damped frequency   wd = sqrt(wn^2 - nu^2), damped period Td = 2 pi / wd;
* tuning factor      Lambda = we / wn;
* magnification      mu = 1 / sqrt((1 - Lambda^2)^2 + 4 kappa^2 Lambda^2), the ratio of the
  steady amplitude to the static amplitude F0/c;
* phase lag          eps = atan2(2 kappa Lambda, 1 - Lambda^2) in [0, 180] deg: the motion
  x = x_a cos(we t + psi - eps) lags the force by eps. In the project's convention of phase
  *leads* the phase of the motion relative to the force is -eps. The book's worked examples
  (4.8, 4.18) take the principal value of arctan, which is negative above resonance; that is
  available only through ``principal_value=True``.

Free responses cover every damping regime (under-, critically and over-damped, and c = 0,
the non-oscillatory sway/yaw case), in one closed form that is continuous across the regimes.
All functions broadcast over numpy arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep_model.errors import SeakeepError

ArrayLike = float | np.ndarray

__all__ = [
    "Oscillator",
    "Response",
    "damping_from_half_power",
    "free_response",
    "half_power_tunings",
    "magnification",
    "peak_magnification",
    "peak_tuning",
    "phase_lag_deg",
    "receptance",
]


def _require_nonnegative(name: str, value: ArrayLike) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise SeakeepError(f"{name} must be finite, got {value!r}")
    if np.any(arr < 0.0):
        raise SeakeepError(f"{name} must be >= 0, got {value!r}")
    return arr


# --------------------------------------------------------------------------------------------
# Frequency response in nondimensional form (tuning factor, damping factor)
# --------------------------------------------------------------------------------------------


def magnification(tuning: ArrayLike, damping_factor: ArrayLike) -> np.ndarray:
    """Magnification factor mu = 1/sqrt((1 - L^2)^2 + 4 k^2 L^2) (book eq. 4.8a, 4.31).

    tuning: Lambda = we/wn >= 0; damping_factor: kappa >= 0. Returns inf at Lambda = 1 when
    kappa = 0 (undamped resonance).
    """
    lam = _require_nonnegative("tuning", tuning)
    kap = _require_nonnegative("damping_factor", damping_factor)
    radicand = (1.0 - lam**2) ** 2 + 4.0 * kap**2 * lam**2
    with np.errstate(divide="ignore"):
        return 1.0 / np.sqrt(radicand)


def phase_lag_deg(
    tuning: ArrayLike, damping_factor: ArrayLike, *, principal_value: bool = False
) -> np.ndarray:
    """Phase lag eps of the steady motion behind the exciting force, degrees.

    Default: eps = atan2(2 kappa Lambda, 1 - Lambda^2), in [0, 180]: 0 for slow forcing,
    90 at resonance for any damping, -> 180 for fast forcing.
    principal_value=True: the book's arctan(2 kappa Lambda / (1 - Lambda^2)) in (-90, 90],
    which is negative above resonance (Examples 4.8, 4.18). Physically wrong above resonance;
    only for reproducing the book's printed numbers.
    """
    lam = _require_nonnegative("tuning", tuning)
    kap = _require_nonnegative("damping_factor", damping_factor)
    num = 2.0 * kap * lam
    den = 1.0 - lam**2
    if principal_value:
        with np.errstate(divide="ignore", invalid="ignore"):
            eps = np.degrees(np.arctan(num / den))
        # at Lambda = 1 the ratio is +inf (or nan when also kappa = 0): the book's 90 deg
        return np.where(den == 0.0, 90.0, eps)
    return np.degrees(np.arctan2(num, den))


def peak_tuning(damping_factor: ArrayLike) -> np.ndarray:
    """Tuning factor of the largest magnification: sqrt(1 - 2 kappa^2) (book eq. 4.33).

    For kappa >= 1/sqrt(2) the magnification falls monotonically from mu(0) = 1 and there is
    no resonance peak; the maximum then lies at Lambda = 0, which is returned.
    """
    kap = _require_nonnegative("damping_factor", damping_factor)
    return np.sqrt(np.clip(1.0 - 2.0 * kap**2, 0.0, None))


def peak_magnification(damping_factor: ArrayLike) -> np.ndarray:
    """Largest magnification 1/(2 kappa sqrt(1 - kappa^2)) (book eq. 4.34); 1 if kappa >= 1/sqrt 2.

    inf for kappa = 0.
    """
    kap = _require_nonnegative("damping_factor", damping_factor)
    with np.errstate(divide="ignore", invalid="ignore"):
        peak = 1.0 / (2.0 * kap * np.sqrt(1.0 - kap**2))
    return np.where(kap**2 >= 0.5, 1.0, peak)


def half_power_tunings(
    damping_factor: ArrayLike, *, level: str = "peak"
) -> tuple[np.ndarray, np.ndarray]:
    """Tuning factors (Lambda2 < Lambda1) where mu falls to 1/sqrt(2) of a reference value.

    level="peak": the reference is the true maximum 1/(2 kappa sqrt(1 - kappa^2)); then
        Lambda^2 = 1 - 2 kappa^2 -/+ 2 kappa sqrt(1 - kappa^2).
    level="resonance": the reference is mu(Lambda = 1) = 1/(2 kappa), as the book draws the
        line at sqrt(2)/(4 kappa) (p. 45); then
        Lambda^2 = 1 - 2 kappa^2 -/+ 2 kappa sqrt(1 + kappa^2).
    Lambda2 is nan where the lower crossing does not exist (heavy damping).
    """
    kap = _require_nonnegative("damping_factor", damping_factor)
    if level == "peak":
        half = 2.0 * kap * np.sqrt(np.clip(1.0 - kap**2, 0.0, None))
    elif level == "resonance":
        half = 2.0 * kap * np.sqrt(1.0 + kap**2)
    else:
        raise SeakeepError(f"level must be 'peak' or 'resonance', got {level!r}")
    centre = 1.0 - 2.0 * kap**2
    low_sq = centre - half
    with np.errstate(invalid="ignore"):
        low = np.where(low_sq >= 0.0, np.sqrt(np.where(low_sq >= 0.0, low_sq, 0.0)), np.nan)
    return low, np.sqrt(centre + half)


def damping_from_half_power(
    tuning_low: ArrayLike, tuning_high: ArrayLike, *, method: str = "exact"
) -> np.ndarray:
    """Damping factor kappa from the two half-power tuning factors Lambda2 < Lambda1.

    method="exact": the crossings of mu = mu_max/sqrt(2) (the true peak):
        kappa sqrt(1 - kappa^2) = (Lambda1^2 - Lambda2^2)/4.
    method="resonance": the crossings of mu = sqrt(2)/(4 kappa), the book's line, without the
        book's further approximation: kappa sqrt(1 + kappa^2) = (Lambda1^2 - Lambda2^2)/4.
    method="book": the book's small-damping formula kappa = (Lambda1 - Lambda2)/2 (p. 46),
        which assumes Lambda1 + Lambda2 = 2; crude above kappa ~ 0.1.
    """
    lo = _require_nonnegative("tuning_low", tuning_low)
    hi = _require_nonnegative("tuning_high", tuning_high)
    if np.any(hi <= lo):
        raise SeakeepError("the upper half-power tuning factor must exceed the lower one")
    if method == "book":
        return (hi - lo) / 2.0
    r = (hi**2 - lo**2) / 4.0
    if method == "exact":
        disc = 1.0 - 4.0 * r**2
        if np.any(disc < 0.0):
            raise SeakeepError(
                "half-power band too wide for a resonance peak (needs Lambda1^2 - Lambda2^2 <= 2)"
            )
        # small root of kappa^4 - kappa^2 + r^2 = 0, written without cancellation
        return np.sqrt(2.0 * r**2 / (1.0 + np.sqrt(disc)))
    if method == "resonance":
        # positive root of kappa^4 + kappa^2 - r^2 = 0
        return np.sqrt(2.0 * r**2 / (1.0 + np.sqrt(1.0 + 4.0 * r**2)))
    raise SeakeepError(f"method must be 'exact', 'resonance' or 'book', got {method!r}")


# --------------------------------------------------------------------------------------------
# Free response, any damping
# --------------------------------------------------------------------------------------------


def _decay_kernels(t: np.ndarray, nu: np.ndarray, wn: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """e^{-nu t} C(t) and e^{-nu t} S(t), where C'' = -q C, C(0)=1, C'(0)=0 and S = int C,
    with q = wn^2 - nu^2: cos/sin (q>0), 1/t (q=0), cosh/sinh (q<0). Overflow-free."""
    q = wn**2 - nu**2
    under = q > 0.0
    over = q < 0.0
    wd = np.sqrt(np.where(under, q, 0.0))
    s = np.sqrt(np.where(over, -q, 0.0))
    with np.errstate(over="ignore", invalid="ignore"):
        decay = np.exp(-nu * t)
        ec_under = decay * np.cos(wd * t)
        es_under = decay * t * np.sinc(wd * t / np.pi)  # sin(wd t)/wd, -> t as wd -> 0
        slow = np.exp(-(nu - s) * t)  # nu - s >= 0 since wn >= 0
        fast = np.exp(-(nu + s) * t)
        ec_over = 0.5 * (slow + fast)
        small = s * t < 0.5
        s_safe = np.where(s > 0.0, s, 1.0)
        es_over = np.where(
            small,
            fast * t * np.where(s > 0.0, np.expm1(2.0 * s * t) / (2.0 * s_safe * t), 1.0),
            (slow - fast) / (2.0 * s_safe),
        )
        es_over = np.where(t == 0.0, 0.0, es_over)
    ec = np.where(under, ec_under, np.where(over, ec_over, decay))
    es = np.where(under, es_under, np.where(over, es_over, decay * t))
    return ec, es


def free_response(
    t: ArrayLike,
    natural_frequency: ArrayLike,
    decay_constant: ArrayLike,
    x0: ArrayLike = 1.0,
    v0: ArrayLike = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Displacement and velocity of x'' + 2 nu x' + wn^2 x = 0 from x(0)=x0, x'(0)=v0.

    Valid for every regime: under-damped (nu < wn, book eq. 4.4 with C1 = x0,
    C2 = (v0 + nu x0)/wd), critical (nu = wn), over-damped (nu > wn, "aperiodic") and
    wn = 0 (no restoring). t: s (>= 0 expected); wn: rad/s; nu: 1/s. Broadcasts.
    """
    t = np.asarray(t, dtype=float)
    wn = _require_nonnegative("natural_frequency", natural_frequency)
    nu = _require_nonnegative("decay_constant", decay_constant)
    x0 = np.asarray(x0, dtype=float)
    v0 = np.asarray(v0, dtype=float)
    ec, es = _decay_kernels(t, nu, wn)
    x = x0 * ec + (v0 + nu * x0) * es
    v = v0 * ec - (nu * v0 + wn**2 * x0) * es
    return x, v


# --------------------------------------------------------------------------------------------
# Dimensional oscillator
# --------------------------------------------------------------------------------------------


def receptance(a: ArrayLike, b: ArrayLike, c: ArrayLike, omega: ArrayLike) -> np.ndarray:
    """Complex receptance H = 1/(c - a w^2 + i b w): x^ = H F^ for x = Re{x^ e^{i w t}}."""
    w = np.asarray(omega, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return 1.0 / (np.asarray(c) - np.asarray(a) * w**2 + 1j * np.asarray(b) * w)


@dataclass(frozen=True)
class Response:
    """A time response: displacement = steady + transient, with velocity and acceleration."""

    t: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    steady: np.ndarray
    transient: np.ndarray


@dataclass(frozen=True)
class Oscillator:
    """a x'' + b x' + c x = F(t): virtual mass/inertia a > 0, damping b >= 0, restoring c >= 0.

    Units consistent (SI: kg, N s/m, N/m for heave; kg m^2, N m s/rad, N m/rad for rotations).
    c = 0 is allowed (sway/yaw: no natural frequency, no magnification).
    """

    a: float
    b: float
    c: float

    def __post_init__(self) -> None:
        for name in ("a", "b", "c"):
            value = getattr(self, name)
            if not np.isfinite(value):
                raise SeakeepError(f"oscillator coefficient {name} must be finite, got {value!r}")
        if self.a <= 0.0:
            raise SeakeepError(f"virtual mass/inertia a must be > 0, got {self.a!r}")
        if self.b < 0.0:
            raise SeakeepError(f"damping coefficient b must be >= 0, got {self.b!r}")
        if self.c < 0.0:
            raise SeakeepError(f"restoring coefficient c must be >= 0 (stable), got {self.c!r}")

    @classmethod
    def from_damping_factor(
        cls, a: float, c: float, damping_factor: float
    ) -> Oscillator:
        """Oscillator with b = 2 kappa sqrt(a c) (kappa = fraction of critical damping)."""
        if damping_factor < 0.0:
            raise SeakeepError(f"damping_factor must be >= 0, got {damping_factor!r}")
        return cls(a=a, b=2.0 * damping_factor * np.sqrt(a * c), c=c)

    # -- characteristic numbers -------------------------------------------------------------
    @property
    def natural_frequency(self) -> float:
        """wn = sqrt(c/a), rad/s."""
        return float(np.sqrt(self.c / self.a))

    @property
    def natural_period(self) -> float:
        """Tn = 2 pi sqrt(a/c), s (inf when c = 0)."""
        wn = self.natural_frequency
        return float(2.0 * np.pi / wn) if wn > 0.0 else float("inf")

    @property
    def decay_constant(self) -> float:
        """nu = b/(2a), 1/s (the book's decaying constant)."""
        return self.b / (2.0 * self.a)

    @property
    def critical_damping(self) -> float:
        """b_crit = 2 sqrt(a c)."""
        return float(2.0 * np.sqrt(self.a * self.c))

    @property
    def damping_factor(self) -> float:
        """kappa = nu/wn = b/b_crit (inf when c = 0 and b > 0)."""
        wn = self.natural_frequency
        if wn == 0.0:
            return float("inf") if self.b > 0.0 else 0.0
        return self.decay_constant / wn

    @property
    def regime(self) -> str:
        """'undamped', 'underdamped', 'critical', 'overdamped' or 'no restoring'."""
        if self.c == 0.0:
            return "no restoring"
        if self.b == 0.0:
            return "undamped"
        kap = self.damping_factor
        if np.isclose(kap, 1.0, rtol=1e-12, atol=0.0):
            return "critical"
        return "underdamped" if kap < 1.0 else "overdamped"

    @property
    def damped_frequency(self) -> float:
        """wd = sqrt(wn^2 - nu^2), rad/s; nan unless under-damped (book eq. 4.6a)."""
        q = self.natural_frequency**2 - self.decay_constant**2
        return float(np.sqrt(q)) if q > 0.0 else float("nan")

    @property
    def damped_period(self) -> float:
        """Td = 2 pi/wd = Tn/sqrt(1 - kappa^2), s (book eq. 4.6b); nan unless under-damped."""
        return float(2.0 * np.pi / self.damped_frequency)

    # -- frequency response -----------------------------------------------------------------
    def tuning(self, omega_e: ArrayLike) -> np.ndarray:
        """Tuning factor Lambda = we/wn."""
        if self.c == 0.0:
            raise SeakeepError("no tuning factor without a restoring coefficient (c = 0)")
        return np.asarray(omega_e, dtype=float) / self.natural_frequency

    def static_amplitude(self, f0: ArrayLike) -> np.ndarray:
        """x_st = F0/c (book eq. 4.8)."""
        if self.c == 0.0:
            raise SeakeepError("no static amplitude without a restoring coefficient (c = 0)")
        return np.asarray(f0, dtype=float) / self.c

    def receptance(self, omega_e: ArrayLike) -> np.ndarray:
        """Complex x^/F^ = 1/(c - a w^2 + i b w)."""
        return receptance(self.a, self.b, self.c, omega_e)

    def steady_amplitude(self, f0: ArrayLike, omega_e: ArrayLike) -> np.ndarray:
        """Steady amplitude |F0 H(we)| (= x_st mu when c > 0)."""
        return np.abs(np.asarray(f0, dtype=float) * self.receptance(omega_e))

    def phase_lag_deg(self, omega_e: ArrayLike, *, principal_value: bool = False) -> np.ndarray:
        """Phase lag of the steady motion behind the force, degrees (see module docstring)."""
        if principal_value:
            return phase_lag_deg(self.tuning(omega_e), self.damping_factor, principal_value=True)
        return -np.degrees(np.angle(self.receptance(omega_e)))

    # -- time responses ---------------------------------------------------------------------
    def free_response(self, t: ArrayLike, x0: float = 1.0, v0: float = 0.0) -> Response:
        """Free motion from x(0) = x0, x'(0) = v0 (any damping regime)."""
        t = np.asarray(t, dtype=float)
        x, v = free_response(t, self.natural_frequency, self.decay_constant, x0, v0)
        acc = -(self.b * v + self.c * x) / self.a
        return Response(t, x, v, acc, np.zeros_like(x), x)

    def forced_response(
        self,
        t: ArrayLike,
        f0: float,
        omega_e: float,
        *,
        x0: float = 0.0,
        v0: float = 0.0,
        force_phase_deg: float = 0.0,
    ) -> Response:
        """Response to F = F0 cos(we t + psi) from x(0) = x0, x'(0) = v0 (book eq. 4.7b, 4.28).

        steady: x_p = Re{F0 e^{i psi} H(we) e^{i we t}}; transient: the free response that
        makes the total meet the initial conditions. psi = -90 deg gives F0 sin(we t).
        omega_e = 0 is a constant force F0 cos(psi).
        """
        if omega_e < 0.0 or not np.isfinite(omega_e):
            raise SeakeepError(f"omega_e must be finite and >= 0, got {omega_e!r}")
        t = np.asarray(t, dtype=float)
        with np.errstate(invalid="ignore"):
            amp = f0 * np.exp(1j * np.radians(force_phase_deg)) * self.receptance(omega_e)
        if not np.isfinite(amp):
            raise SeakeepError(
                "undamped resonance (or constant force without restoring): no steady state"
            )
        rot = np.exp(1j * omega_e * t)
        xp = np.real(amp * rot)
        vp = np.real(1j * omega_e * amp * rot)
        ap = np.real(-(omega_e**2) * amp * rot)
        xt, vt = free_response(
            t,
            self.natural_frequency,
            self.decay_constant,
            x0 - np.real(amp),
            v0 - np.real(1j * omega_e * amp),
        )
        at = -(self.b * vt + self.c * xt) / self.a
        return Response(t, xp + xt, vp + vt, ap + at, xp, xt)

    def energy(self, x: ArrayLike, v: ArrayLike) -> np.ndarray:
        """Mechanical energy a v^2/2 + c x^2/2 (J for SI heave; dissipation rate is b v^2)."""
        return 0.5 * self.a * np.asarray(v) ** 2 + 0.5 * self.c * np.asarray(x) ** 2
