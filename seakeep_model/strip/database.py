"""The hydrodynamic database: what strip theory (or a panel code) hands to the time domain.

This is the one contract between the producers of coefficients (`seakeep_model.strip`,
later Capytaine/WAMIT readers) and their consumers (`seakeep_model.motion`,
`seakeep_model.symbolic`, `build_fmu`). All arrays are SI, in body axes (x forward,
y starboard, z down) about the reference point `ref` (the origin: midship, centreplane,
calm waterline, unless the hull file says otherwise). Degrees of freedom are indexed

    0 surge, 1 sway, 2 heave, 3 roll, 4 pitch, 5 yaw      (DOF_NAMES)

Forward-speed dependence is kept explicit so the FMU can change `ship.speed` in a run:
added mass and damping are stored at zero speed over the *encounter* frequency, plus the
speed-dependent strip-theory terms as the coefficients of U and U**2 (Salvesen-Tuck-
Faltinsen / Tasai form), so that

    A(we, U) = A0(we) + U * A1(we) + U**2 * A2(we)
    B(we, U) = B0(we) + U * B1(we) + U**2 * B2(we)

Excitation is the complex force/moment per unit wave amplitude (N/m, N*m/m), phase as a
lead over the wave elevation at `ref`, e^{+i we t} time convention, tabulated over wave
frequency, heading mu (deg, 180 = head seas) and speed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from seakeep_model.errors import SeakeepError

DOF_NAMES: tuple[str, ...] = ("surge", "sway", "heave", "roll", "pitch", "yaw")


@dataclass(frozen=True)
class HydroDatabase:
    """Frequency-domain coefficients of one ship, ready for the time domain.

    Attributes (shapes with N = len(omega_e), H = len(heading_deg), S = len(speed)):
        name: ship name.
        rho, g: water density (kg/m^3) and gravity (m/s^2).
        ref: (3,) reference point of all matrices, body axes, m.
        mass_matrix: (6, 6) rigid-body mass matrix about `ref`, kg, kg*m, kg*m^2.
        restoring: (6, 6) hydrostatic restoring about `ref` (N/m, N, N*m/rad).
        omega_e: (N,) encounter frequencies of the radiation coefficients, rad/s, increasing.
        added_mass: (3, N, 6, 6) A0, A1, A2 (coefficients of U**0, U**1, U**2).
        damping: (3, N, 6, 6) B0, B1, B2.
        added_mass_inf: (3, 6, 6) the infinite-frequency limits of A0, A1, A2.
        omega: (W,) wave frequencies of the excitation table, rad/s, increasing.
        heading_deg: (H,) headings mu of the excitation table, deg, increasing.
        speed: (S,) speeds of the excitation table, m/s, increasing.
        excitation: (S, H, W, 6) complex excitation per unit wave amplitude.
        viscous_damping: (6, 6) extra linear damping (e.g. roll, from decay tests), N*s/m ...
        quadratic_roll_damping: quadratic roll damping coefficient, N*m*s^2/rad^2.
        source: text saying where the numbers came from (method, hull file, options).
    """

    name: str
    rho: float
    g: float
    ref: np.ndarray
    mass_matrix: np.ndarray
    restoring: np.ndarray
    omega_e: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    added_mass_inf: np.ndarray
    omega: np.ndarray
    heading_deg: np.ndarray
    speed: np.ndarray
    excitation: np.ndarray
    viscous_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    quadratic_roll_damping: float = 0.0
    source: str = ""

    def __post_init__(self) -> None:
        n, w = len(self.omega_e), len(self.omega)
        h, s = len(self.heading_deg), len(self.speed)
        expect = {
            "ref": (3,),
            "mass_matrix": (6, 6),
            "restoring": (6, 6),
            "added_mass": (3, n, 6, 6),
            "damping": (3, n, 6, 6),
            "added_mass_inf": (3, 6, 6),
            "excitation": (s, h, w, 6),
            "viscous_damping": (6, 6),
        }
        for key, shape in expect.items():
            value = np.asarray(getattr(self, key))
            if value.shape != shape:
                raise SeakeepError(f"hydro database '{key}': shape {value.shape}, expected {shape}")
            if not np.all(np.isfinite(value)):
                raise SeakeepError(f"hydro database '{key}': contains NaN or Inf")
        for key in ("omega_e", "omega", "heading_deg", "speed"):
            grid = np.asarray(getattr(self, key), dtype=float)
            if grid.ndim != 1 or len(grid) == 0 or np.any(np.diff(grid) <= 0):
                raise SeakeepError(f"hydro database '{key}': must be a non-empty increasing grid")
        if np.any(np.asarray(self.omega_e) <= 0) or np.any(np.asarray(self.omega) <= 0):
            raise SeakeepError("hydro database: frequencies must be > 0")

    def added_mass_at(self, speed: float) -> np.ndarray:
        """A(we, U), shape (N, 6, 6), kg ..."""
        a = self.added_mass
        return a[0] + speed * a[1] + speed**2 * a[2]

    def damping_at(self, speed: float) -> np.ndarray:
        """B(we, U), shape (N, 6, 6), N*s/m ..."""
        b = self.damping
        return b[0] + speed * b[1] + speed**2 * b[2]
