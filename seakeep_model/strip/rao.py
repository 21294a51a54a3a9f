"""RAOs by solving the coupled strip-theory equations, as labelled xarray data.

    [-we^2 (M + A(we, U)) + i we (B(we, U) + B_visc) + C] x = F(w, mu, U)

per unit wave amplitude, x(t) = Re{x e^{i we t}}, phases are leads over the wave
elevation at the origin (DESIGN). Translations m/m, rotations rad/m. Note the DESIGN
signs: heave is positive DOWN, so in very long waves heave -> -zeta (amplitude 1, phase
180 deg); pitch (bow-up) -> the wave slope (amplitude k, phase +90 deg in head seas).

Result: an xarray.Dataset with dims (speed, heading, omega, dof):
    rao (complex), excitation (complex, N/m or N m/m), omega_e (speed, heading, omega),
    coords omega (rad/s), heading (deg, mu), speed (m/s), dof (names), k (omega) rad/m.
netCDF (engine "scipy", NETCDF3): complex variables are stored as pairs `<name>_real`,
`<name>_imag` with attribute complex_pair = "<name>"; `load_rao` rebuilds them.

With `wave_amplitude` given, the quadratic viscous roll damping is linearised at the roll
amplitude it produces (Tasai's iteration, to 0.1 %), independently per frequency.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from seakeep_model.errors import SeakeepError
from seakeep_model.strip.database import DOF_NAMES
from seakeep_model.strip.excitation import wave_number
from seakeep_model.strip.model import StripModel

DOF_UNITS = {"surge": "m/m", "sway": "m/m", "heave": "m/m", "roll": "rad/m",
             "pitch": "rad/m", "yaw": "rad/m"}


def _grid(values, name: str, positive: bool = False) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    if arr.ndim != 1 or len(arr) == 0:
        raise SeakeepError(f"{name}: expected a non-empty 1-D array")
    if not np.all(np.isfinite(arr)):
        raise SeakeepError(f"{name}: contains NaN or Inf ({arr.tolist()})")
    if positive and np.any(arr <= 0):
        raise SeakeepError(f"{name}: values must be > 0, got {arr.min():g}")
    return arr


def solve_rao(model: StripModel, omega, heading_deg, speed=0.0,
              wave_amplitude=None, max_iter: int = 50) -> xr.Dataset:
    """RAO table over wave frequency omega (rad/s), heading mu (deg) and speed (m/s).

    wave_amplitude: None (linear damping only), or m, scalar or (W,) per wave frequency,
    for the equivalent linearisation of the quadratic viscous roll damping.
    """
    omega = _grid(omega, "omega (wave frequencies, rad/s)", positive=True)
    heading = _grid(heading_deg, "heading_deg")
    speed = _grid(speed, "speed (m/s)")
    if np.any(speed < 0):
        raise SeakeepError(f"speed must be >= 0, got {speed.min():g} m/s")
    f, we = model.excitation(omega, heading, speed)                   # (S,H,W,6), (S,H,W)
    u = np.broadcast_to(speed[:, None, None], we.shape)
    a, b = model.matrices(we, u)                                      # (S,H,W,6,6)
    m = model.mass_matrix()
    c = model.ship.restoring
    wes = we[..., None, None]
    base = -wes**2 * (m + a) + 1j * wes * b + c
    x = np.linalg.solve(base, f[..., None])[..., 0]
    visc = model.viscous
    if wave_amplitude is not None and visc is not None and visc.quadratic > 0:
        za = np.broadcast_to(np.asarray(wave_amplitude, dtype=float), omega.shape)
        if not (np.all(np.isfinite(za)) and np.all(za > 0)):
            raise SeakeepError(f"wave_amplitude must be > 0 m, got {wave_amplitude}")
        for _ in range(max_iter):
            phi_a = np.abs(x[..., 3]) * za
            extra = visc.equivalent_linear(we, phi_a) - visc.linear
            z = base.copy()
            z[..., 3, 3] += 1j * we * extra
            x_new = np.linalg.solve(z, f[..., None])[..., 0]
            done = np.allclose(np.abs(x_new[..., 3]), np.abs(x[..., 3]), rtol=1e-3, atol=0)
            x = x_new
            if done:
                break
    k = wave_number(omega, model.ship.g, model.ship.depth)
    dims = ("speed", "heading", "omega", "dof")
    ds = xr.Dataset(
        {
            "rao": (dims, x),
            "excitation": (dims, f),
            "omega_e": (dims[:3], we),
        },
        coords={"speed": speed, "heading": heading, "omega": omega, "dof": list(DOF_NAMES),
                "k": ("omega", k)},
        attrs={"ship": model.ship.name, "vertical_method": model.vertical,
               "lateral_method": model.lateral,
               "viscous_roll": model.viscous.source if model.viscous else "none",
               "wave_amplitude": "none" if wave_amplitude is None else
               str(np.round(np.asarray(wave_amplitude, dtype=float), 6).tolist()),
               "convention": "x(t) = Re{rao * za * exp(i we t)}; phase = lead over the wave "
                             "elevation at the origin; heave +down, roll +stbd-down, pitch "
                             "+bow-up, yaw +bow-to-stbd; mu = 180 head seas"},
    )
    ds["rao"].attrs["units"] = "m/m (surge, sway, heave), rad/m (roll, pitch, yaw)"
    ds["excitation"].attrs["units"] = "N/m (forces), N m/m (moments)"
    ds["omega_e"].attrs["units"] = "rad/s"
    ds["omega"].attrs["units"] = "rad/s"
    ds["heading"].attrs["units"] = "deg"
    ds["speed"].attrs["units"] = "m/s"
    ds["k"].attrs["units"] = "rad/m"
    return ds


def amplitude_phase(rao: xr.DataArray) -> tuple[xr.DataArray, xr.DataArray]:
    """|rao| and its phase in degrees in (-180, 180] (atan2; -180 mapped to +180)."""
    amp = np.abs(rao)
    ph = xr.apply_ufunc(lambda v: np.rad2deg(np.angle(v)), rao)
    ph = ph.where(ph > -180.0 + 1e-12, 180.0)
    return amp, ph


def point_motion(ds: xr.Dataset, point) -> xr.Dataset:
    """Motion of a body point (x, y, z) per unit wave amplitude: displacement (3 components,
    m/m, body axes), velocity and acceleration (i we and -we^2 times), the vertical
    displacement z (down) and the relative motion r = zeta_local + z_point (m/m: the
    water's rise relative to the point, positive when the point immerses; the ship's own
    wave disturbance is not included), with its velocity."""
    p = np.asarray(point, dtype=float)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise SeakeepError(f"point must be 3 finite coordinates (x, y, z), got {point!r}")
    r = ds["rao"]
    t = r.sel(dof=["surge", "sway", "heave"]).values
    rot = r.sel(dof=["roll", "pitch", "yaw"]).values
    disp = t + np.cross(rot, np.broadcast_to(p, rot.shape))
    we = ds["omega_e"].values[..., None]
    mu = np.deg2rad(ds["heading"].values)[None, :, None]
    k = ds["k"].values[None, None, :]
    zeta = np.exp(-1j * k * (p[0] * np.cos(mu) + p[1] * np.sin(mu)))
    zeta = np.broadcast_to(zeta, ds["omega_e"].shape)
    rel = zeta + disp[..., 2]
    dims3 = ("speed", "heading", "omega", "axis")
    out = xr.Dataset(
        {"displacement": (dims3, disp), "velocity": (dims3, 1j * we * disp),
         "acceleration": (dims3, -(we**2) * disp),
         "relative_motion": (dims3[:3], rel),
         "relative_velocity": (dims3[:3], 1j * ds["omega_e"].values * rel),
         "wave_elevation": (dims3[:3], zeta)},
        coords={"speed": ds["speed"], "heading": ds["heading"], "omega": ds["omega"],
                "axis": ["x", "y", "z"]},
        attrs={"point": p.tolist(), "relative_motion": "zeta_local + z_point (z down): "
               "positive when the point goes under water"},
    )
    return out


def save_rao(ds: xr.Dataset, path) -> None:
    """Write a result Dataset to netCDF (scipy engine), complex as _real/_imag pairs."""
    out = xr.Dataset(coords={c: ds.coords[c] for c in ds.coords}, attrs=dict(ds.attrs))
    for name, var in ds.data_vars.items():
        if np.iscomplexobj(var.values):
            for part, fn in (("real", np.real), ("imag", np.imag)):
                v = xr.DataArray(fn(var.values), dims=var.dims, attrs=dict(var.attrs))
                v.attrs["complex_pair"] = name
                out[f"{name}_{part}"] = v
        else:
            out[name] = var
    out.to_netcdf(path, engine="scipy")


def load_rao(path) -> xr.Dataset:
    """Read a file written by `save_rao`, rebuilding the complex variables."""
    with xr.open_dataset(path, engine="scipy") as src:
        ds = src.load()
    for name in list(ds.data_vars):
        if name.endswith("_real") and "complex_pair" in ds[name].attrs:
            base = ds[name].attrs["complex_pair"]
            attrs = {k: v for k, v in ds[name].attrs.items() if k != "complex_pair"}
            ds[base] = ds[name] + 1j * ds[f"{base}_imag"]
            ds[base].attrs = attrs
            ds = ds.drop_vars([name, f"{base}_imag"])
    return ds
