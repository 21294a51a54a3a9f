"""Wave excitation of the time-domain model from the force RAOs: the Python reference of the
FMU runtime (fmu_src) that fills the internal inputs `excitation.force.*`/`excitation.moment.*`
and `wave.elevation.<point>`.

Wave components (amplitude a_i m, frequency w_i rad/s, heading mu_i deg, phase eps_i rad,
wave number k_i 1/m) follow DESIGN.md: in axes moving with the ship, with x_s(t) the distance
the ship has travelled along its course (x_s = U t at constant speed),

    zeta(x, y, t) = sum_i a_i cos(k_i ((x + x_s) cos mu_i + y sin mu_i) - w_i t + eps_i),

so at the origin zeta_0 = Re{ a e^{i theta_i} }, theta_i = w_i t - k_i x_s cos mu_i - eps_i,
which is w_e,i t - eps_i at constant speed (w_e = w - k U cos mu). The excitation table holds
complex force per unit amplitude with phase as a lead over zeta_0, so

    F_j(t) = sum_i Re{ a_i X_j(w_i, mu_i, U) e^{i theta_i(t)} }.

Using the travelled distance instead of U t keeps the phase continuous when the speed changes
during a run (the runtime integrates x_s' = U).

Interpolation of X (the C runtime must do exactly this):
  * omega: cubic Hermite between grid points, with the three-point (parabolic) slope at
    interior nodes, dX/dw_i = (d_i h_{i-1} + d_{i-1} h_i) / (h_{i-1} + h_i), d_i = (X_{i+1} -
    X_i)/h_i, h_i = w_{i+1} - w_i (on a uniform grid: Catmull-Rom), and the secant slope at
    the two end nodes; real and imaginary parts separately. Between nodes t = (w - w_i)/h_i,
    X = h00 X_i + h10 (h_i X'_i) + h01 X_{i+1} + h11 (h_i X'_{i+1}) with h00 = 2t^3 - 3t^2
    + 1, h10 = t^3 - 2t^2 + t, h01 = 3t^2 - 2t^3, h11 = t^3 - t^2, summed in this order.
    Why: between the table nodes (0.04 rad/s apart on the default grid) the excitation's
    amplitude curves strongly on the shoulders of its cancellation dips (pitch, yaw) and
    its phase turns there; linear interpolation of the complex values was off by up to
    1.0 % heave, 4.2 % pitch, 3.8 % yaw at 135 deg (wigley, where |X| >= 10 % of its max;
    tests/test_excitation_interpolation.py); the cubic is within 0.02 %, 0.35 %, 0.23 %.
    Amplitude + unwrapped-phase interpolation was tried and is WORSE (1.3 %, 14 %, 21 %):
    on this midship-origin table the phase is nearly constant except through the near-zero
    dips, where it jumps by ~pi and a polar blend fails while a complex one does not. The
    cubic is exact at the nodes and zero entries stay zero.
    Below the first grid frequency the first value is held (long waves: the force tends to
    its quasi-static value); above the last grid frequency the force is zero (short waves:
    forces decay; holding the end value would add spurious energy).
  * heading: if the table spans a full circle (last - first >= 360 deg, e.g. 0..360) mu is
    wrapped into [first, first + 360) and interpolated directly. Otherwise mu is wrapped to
    (-180, 180]; if the table starts at >= 0 deg (a half circle 0..180) a negative mu uses
    the port-starboard symmetry X(-mu) = diag(1,-1,1,-1,1,-1) X(mu). Then linear between
    grid headings, the end values held outside the table.
  * speed: linear between grid speeds, the end values held outside the table.
The omega-interpolated values at the two headings and two speeds are summed with the
bilinear weights (speed weight * heading weight), real and imaginary parts separately.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from seakeep_model.errors import SeakeepError

SYMMETRY_SIGN = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])  # X(-mu) = S X(mu)


@dataclass(frozen=True)
class ExcitationTable:
    """Complex excitation per unit wave amplitude (N/m, N*m/m) over (speed, heading, omega, dof).

    omega (W,) rad/s, heading_deg (H,) deg, speed (S,) m/s, rao (S, H, W, 6) complex.
    """

    omega: np.ndarray
    heading_deg: np.ndarray
    speed: np.ndarray
    rao: np.ndarray

    @classmethod
    def from_database(cls, db) -> ExcitationTable:
        return cls(
            omega=np.asarray(db.omega, dtype=float),
            heading_deg=np.asarray(db.heading_deg, dtype=float),
            speed=np.asarray(db.speed, dtype=float),
            rao=np.asarray(db.excitation, dtype=complex),
        )

    @cached_property
    def _parts(self):
        """Re X, Im X and their omega slopes dX/dw (see the module docstring), (S, H, W, 6)."""
        re = np.ascontiguousarray(self.rao.real)
        im = np.ascontiguousarray(self.rao.imag)
        return re, im, _omega_slope(self.omega, re), _omega_slope(self.omega, im)

    def interpolate(self, omega, heading_deg, speed: float) -> np.ndarray:
        """X(w_i, mu_i, U) for component arrays omega, heading_deg (n,), shape (n, 6) complex."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        mu = np.atleast_1d(np.asarray(heading_deg, dtype=float))
        if w.shape != mu.shape:
            raise SeakeepError("excitation: omega and heading_deg must have the same shape")
        sign = np.ones((len(mu), 6))
        h0 = self.heading_deg[0]
        if self.heading_deg[-1] - h0 >= 360.0 - 1e-9:  # full circle: wrap into the table
            mu = h0 + np.mod(mu - h0, 360.0)
        else:
            mu = 180.0 - np.mod(180.0 - mu, 360.0)  # wrap to (-180, 180]
            if h0 >= 0.0:
                neg = mu < 0.0
                sign[neg] = SYMMETRY_SIGN
                mu = np.abs(mu)
        iw0, iw1, fw = _bracket(self.omega, w)
        ih0, ih1, fh = _bracket(self.heading_deg, mu)
        is0, is1, fs = _bracket(self.speed, np.array([float(speed)]))
        above = w > self.omega[-1]
        re, im, sre, sim = self._parts
        h = self.omega[iw1] - self.omega[iw0]
        t = fw
        t2 = t * t
        t3 = t2 * t
        b00 = (2.0 * t3 - 3.0 * t2 + 1.0)[:, None]
        b10 = (t3 - 2.0 * t2 + t)[:, None]
        b01 = (3.0 * t2 - 2.0 * t3)[:, None]
        b11 = (t3 - t2)[:, None]
        hh = h[:, None]
        out_re = np.zeros((len(w), 6))
        out_im = np.zeros((len(w), 6))
        for si, ws in ((is0[0], 1.0 - fs[0]), (is1[0], fs[0])):
            if ws == 0.0:
                continue
            for hi, wh in ((ih0, 1.0 - fh), (ih1, fh)):
                wt = (ws * wh)[:, None]
                for part, slope, acc in ((re, sre, out_re), (im, sim, out_im)):
                    x0, x1 = part[si, hi, iw0], part[si, hi, iw1]
                    m0, m1 = slope[si, hi, iw0], slope[si, hi, iw1]
                    acc += wt * (b00 * x0 + b10 * (hh * m0) + b01 * x1 + b11 * (hh * m1))
        out = out_re + 1j * out_im
        out[above] = 0.0
        return out * sign


def _omega_slope(om: np.ndarray, x: np.ndarray) -> np.ndarray:
    """dx/dw at the nodes of x (S, H, W, 6): three-point slope inside, secant at the ends."""
    out = np.zeros_like(x)
    n = len(om)
    if n == 1:
        return out
    out[:, :, 0] = (x[:, :, 1] - x[:, :, 0]) / (om[1] - om[0])
    out[:, :, -1] = (x[:, :, -1] - x[:, :, -2]) / (om[-1] - om[-2])
    if n > 2:
        hl = (om[1:-1] - om[:-2])[None, None, :, None]
        hr = (om[2:] - om[1:-1])[None, None, :, None]
        dr = (x[:, :, 2:] - x[:, :, 1:-1]) / hr
        dl = (x[:, :, 1:-1] - x[:, :, :-2]) / hl
        out[:, :, 1:-1] = (dr * hl + dl * hr) / (hl + hr)
    return out


def _bracket(grid: np.ndarray, x: np.ndarray):
    """Indices (i0, i1) and fraction f of linear interpolation on `grid`, ends held."""
    if len(grid) == 1:
        zeros = np.zeros(len(x), dtype=int)
        return zeros, zeros, np.zeros(len(x))
    xc = np.clip(x, grid[0], grid[-1])
    i0 = np.clip(np.searchsorted(grid, xc, side="right") - 1, 0, len(grid) - 2)
    f = (xc - grid[i0]) / (grid[i0 + 1] - grid[i0])
    return i0, i0 + 1, f


def _components(amplitude, omega, heading_deg, phase, k):
    arrays = [np.atleast_1d(np.asarray(v, dtype=float)) for v in
              (amplitude, omega, heading_deg, phase, k)]
    if len({a.shape for a in arrays}) != 1 or arrays[0].ndim != 1:
        raise SeakeepError("wave components: amplitude, omega, heading_deg, phase, k must be "
                           "1-D arrays of one length")
    return arrays


def component_arrays(components):
    """(amplitude, omega, heading_deg, phase, k) from a WaveComponents-like object or a tuple."""
    if hasattr(components, "amplitude"):
        return _components(components.amplitude, components.omega, components.heading_deg,
                           components.phase, components.k)
    return _components(*components)


def excitation_force(
    table: ExcitationTable,
    components,
    t,
    speed: float,
    distance=None,
) -> np.ndarray:
    """Excitation force/moment at times t (T,), shape (T, 6), N and N*m, body axes.

    components: WaveComponents or a tuple (amplitude, omega, heading_deg, phase, k).
    speed: ship speed U (m/s) used for the RAO interpolation.
    distance: travelled distance x_s(t) (T,) m; default U t (constant speed).
    """
    a, w, mu, eps, k = component_arrays(components)
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    xs = speed * tt if distance is None else np.atleast_1d(np.asarray(distance, dtype=float))
    x = table.interpolate(w, mu, speed) * a[:, None]  # (n, 6)
    theta = (np.outer(tt, w) - np.outer(xs, k * np.cos(np.radians(mu)))) - eps[None, :]
    return (np.exp(1j * theta) @ x).real


def wave_elevation(components, t, x: float = 0.0, y: float = 0.0, speed: float = 0.0,
                   distance=None) -> np.ndarray:
    """zeta(x, y, t) (T,), m, + up, in axes moving with the ship (see the module docstring)."""
    a, w, mu, eps, k = component_arrays(components)
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    xs = speed * tt if distance is None else np.atleast_1d(np.asarray(distance, dtype=float))
    mr = np.radians(mu)
    arg = (np.outer(x + xs, k * np.cos(mr)) + (y * k * np.sin(mr))[None, :]
           - np.outer(tt, w) + eps[None, :])
    return np.cos(arg) @ a
