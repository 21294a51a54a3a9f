"""Wave excitation by strip theory: Froude-Krylov plus diffraction, any heading.

Incident wave (DESIGN): zeta = Re{za exp(i(we t - k(x cos mu + y sin mu)))}, z down, so
the complex amplitudes (per unit za) at a point are, with E = exp(-k z - i k(x cos mu +
y sin mu)): pressure rho g E, horizontal velocity (u_x, u_y) = w (cos mu, sin mu) E,
downward velocity -i w E, earth-frame accelerations i w times the velocities.

Froude-Krylov: the incident pressure integrated over each section's submerged contour
(both sides, exact for the given offsets): f_y, f_z, roll moment about the waterline
point; surge from the volume integral -int dp/dx dV (Gauss; the waterplane adds nothing
in x) with its pitch moment int z (-dp/dx) dV.

Diffraction (relative-motion / mean-orbital-velocity form). A section held in the flow of
velocity v feels f = (d/dt - U d/dx)[a v] + b v (O.S.M.), or with the N.S.M./STF operator
on (a + b/(i we)) v. Integrated along the hull (ends vanish):
  heave  F3 = int (i we a33 + b33) w dx,    w = -i w h3(x) E0   (down velocity),
         h3 = f_z,FK / (-rho g b): the Smith factor of the section (depth and breadth),
  pitch  F5 = -int x (i we a33 + b33) w dx - U int a33 w dx  [STF: - U/(i we) int b33 w],
  sway   F2 = int (i we a22 + b22) v dx,    v = w sin mu exp(-k T/2) E0  (Tasai eq. 3.12:
         mean orbital velocity at half draft on the centre plane),
  yaw    F6 = int x (i we a22 + b22) v dx + U int a22 v dx  [N.S.M.: + U/(i we) int b22 v],
  roll   F4 = -int (i we a24 + b24) v dx   (DESIGN roll; a24 = m' l_eta about O1).
The i we factor is the earth-frame i w acceleration plus Tasai's -V v dm'/dx term after
integration by parts (the w*we of his eqs 3.13-3.20). E0 = exp(-i k x cos mu).

Transom (`transom=True`, STF/N.S.M. only): the end term of the same integration by parts,
-U [Z v]_{x_A}^{x_F} = +U Z_A v_A at the aft section (pointed bow), Z = a + b/(i we):
  F_T = U P Z_A v_A,   v_A = (w_down, v_y, 0) of the aft section,
i.e. heave U Z33_A w_A, pitch -x_A U Z33_A w_A, sway U Z22_A v_A, yaw x_A U Z22_A v_A,
roll -U (a24_A + b24_A/(i we)) v_A (P, Z as in radiation.transom_terms; the radiation
transom force is -U P Z_A V_A with the body's V_A, so the pair acts on V - v).
Deep-water particle kinematics (exp(-kz)); finite depth only changes k here (an
approximation, fair for k h > 1).
"""

from __future__ import annotations

import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.strip.radiation import check_transom
from seakeep_model.strip.ship import StripShip, station_weights


def wave_number(omega: np.ndarray, g: float, depth: float = np.inf) -> np.ndarray:
    """Wave number k (rad/m): seakeep_model.waves.wave_number (w^2 = g k tanh(k h))."""
    from seakeep_model.waves.dispersion import wave_number as _k

    return _k(omega, depth=depth, g=g)


def froude_krylov_sections(ship: StripShip, k: np.ndarray, sin_mu: np.ndarray,
                           cos_mu: np.ndarray) -> dict[str, np.ndarray]:
    """Sectional Froude-Krylov loads per unit wave amplitude, without the exp(-ikx cos mu).

    k, sin_mu, cos_mu broadcastable to a common shape Q. Returns dict of (S, *Q) complex
    arrays: fx (N/m), fy, fz (down), mx (roll moment about the waterline point, N m/m),
    my_x (pitch moment per unit length of the surge force density, int z dfx, N m/m).
    """
    k, s, c = np.broadcast_arrays(np.asarray(k, float), np.asarray(sin_mu, float),
                                  np.asarray(cos_mu, float))
    shape = (len(ship.x),) + k.shape
    out = {n: np.zeros(shape, dtype=complex) for n in ("fx", "fy", "fz", "mx", "my_x")}
    rg = ship.rho * ship.g
    kmax = float(np.max(k)) if k.size else 0.0
    for i, (y, z) in enumerate(ship.contours):
        if len(y) < 2:
            continue
        if y[0] > 0:  # flat bottom: close the contour to the centre line
            y, z = np.concatenate(([0.0], y)), np.concatenate(([z[0]], z))
        ym, zm, dy, dz = _contour_nodes(y, z, kmax)
        kk, ks = k[..., None], (k * s)[..., None]
        decay = np.exp(-kk * zm)
        cos_, sin_ = np.cos(ks * ym), np.sin(ks * ym)
        out["fz"][i] = -2.0 * rg * np.sum(decay * cos_ * dy, axis=-1)
        out["fy"][i] = -2.0j * rg * np.sum(decay * sin_ * dz, axis=-1)
        out["mx"][i] = 2.0j * rg * np.sum(decay * sin_ * (ym * dy + zm * dz), axis=-1)
        # area integral of the pressure: int_0^T exp(-kz) 2 y sinc(k s y) dz (dz < 0 here)
        width = 2.0 * ym * np.sinc(ks * ym / np.pi)
        area_p = -np.sum(decay * width * dz, axis=-1)
        area_pz = -np.sum(decay * width * zm * dz, axis=-1)
        out["fx"][i] = 1j * k * c * rg * area_p
        out["my_x"][i] = 1j * k * c * rg * area_pz
    return out


_GAUSS_T = 0.5 + 0.5 * np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)])
_GAUSS_W = np.array([5.0, 8.0, 5.0]) / 18.0


def _contour_nodes(y: np.ndarray, z: np.ndarray, kmax: float) -> tuple[np.ndarray, ...]:
    """Quadrature nodes along a polyline: each segment cut into pieces of k*length <= 0.3,
    3-point Gauss-Legendre on each. Returns (y, z, dy-weight, dz-weight) at the nodes."""
    ys, zs, dys, dzs = [], [], [], []
    for j in range(len(y) - 1):
        seg = np.hypot(y[j + 1] - y[j], z[j + 1] - z[j])
        m = int(np.ceil(kmax * seg / 0.3)) + 1
        t0 = np.arange(m)[:, None] / m + _GAUSS_T[None, :] / m           # (m, 3) in (0, 1)
        w = np.broadcast_to(_GAUSS_W[None, :] / m, t0.shape)
        ys.append((y[j] + t0 * (y[j + 1] - y[j])).ravel())
        zs.append((z[j] + t0 * (z[j + 1] - z[j])).ravel())
        dys.append((w * (y[j + 1] - y[j])).ravel())
        dzs.append((w * (z[j + 1] - z[j])).ravel())
    return (np.concatenate(ys), np.concatenate(zs), np.concatenate(dys), np.concatenate(dzs))


def _safe(we: np.ndarray, floor: float) -> np.ndarray:
    """we with |we| raised to `floor`, keeping its sign (0 counts as +)."""
    sign = np.where(we < 0, -1.0, 1.0)
    return sign * np.maximum(np.abs(we), floor)


def excitation(ship: StripShip, omega: np.ndarray, heading_deg: np.ndarray,
               speed: np.ndarray, vertical: str = "stf", lateral: str = "nsm",
               we_floor: float = 1e-3, transom: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Complex wave excitation per unit wave amplitude, (S, H, W, 6), and omega_e (S, H, W).

    omega: (W,) wave frequencies, rad/s > 0; heading_deg: (H,) mu, deg; speed: (S,) m/s.
    vertical "osm" | "stf", lateral "osm" | "nsm" | "stf" choose the speed terms of the
    pitch and yaw diffraction moments. |we| below `we_floor` (rad/s) is raised to it in
    the U/(i we) terms. transom: add the STF end term at the aft station (module doc).
    """
    check_transom(transom, vertical, lateral)
    omega = np.asarray(omega, dtype=float)
    mu = np.deg2rad(np.asarray(heading_deg, dtype=float))
    speed = np.asarray(speed, dtype=float)
    for name, arr in (("omega", omega), ("heading_deg", mu), ("speed", speed)):
        if arr.ndim != 1 or not np.all(np.isfinite(arr)):
            raise SeakeepError(f"excitation: {name} must be a 1-D finite array")
    if np.any(omega <= 0):
        raise SeakeepError(f"excitation: wave frequencies must be > 0, got {omega.min():g} rad/s")
    k = wave_number(omega, ship.g, ship.depth)                       # (W,)
    kg, sg, cg = k[None, :], np.sin(mu)[:, None], np.cos(mu)[:, None]  # (H, W)
    we = omega[None, None, :] - speed[:, None, None] * k[None, None, :] * np.cos(mu)[None, :,
                                                                                        None]
    fk = froude_krylov_sections(ship, kg, sg, cg)                      # (Sec, H, W)
    x = ship.x
    wq = station_weights(x)
    e0 = np.exp(-1j * kg[None] * x[:, None, None] * cg[None])         # (Sec, H, W)

    # Froude-Krylov totals (H, W)
    f = np.zeros((len(speed), len(mu), len(omega), 6), dtype=complex)
    fk_tot = np.zeros((len(mu), len(omega), 6), dtype=complex)
    fk_tot[..., 0] = np.einsum("s,shw->hw", wq, fk["fx"] * e0)
    fk_tot[..., 1] = np.einsum("s,shw->hw", wq, fk["fy"] * e0)
    fk_tot[..., 2] = np.einsum("s,shw->hw", wq, fk["fz"] * e0)
    fk_tot[..., 3] = np.einsum("s,shw->hw", wq, fk["mx"] * e0)
    fk_tot[..., 4] = np.einsum("s,shw->hw", wq, (-x[:, None, None] * fk["fz"] + fk["my_x"]) * e0)
    fk_tot[..., 5] = np.einsum("s,shw->hw", wq, x[:, None, None] * fk["fy"] * e0)
    f += fk_tot[None]

    # Diffraction
    rg = ship.rho * ship.g
    beam = ship.beam[:, None, None]
    h3 = np.where(beam > 0, fk["fz"].real / np.where(beam > 0, -rg * beam, 1.0), 0.0)
    w_down = -1j * omega[None, None, :] * h3 * e0                      # (Sec, H, W)
    v_y = omega[None, None, :] * sg[None] * np.exp(-kg[None] * ship.draft[:, None, None] / 2) * e0
    sec = ship.table.at(we)                                            # (Sec, S, H, W)
    iwe = 1j * we[None]
    z3 = iwe * sec["a33"] + sec["b33"]
    z2 = iwe * sec["a22"] + sec["b22"]
    z24 = iwe * sec["a24"] + sec["b24"]
    u = speed[:, None, None]
    xs = x[:, None, None, None]

    def integ(q: np.ndarray) -> np.ndarray:
        return np.einsum("s,sahw->ahw", wq, q)

    wd, vy = w_down[:, None], v_y[:, None]
    f[..., 2] += integ(z3 * wd)
    f[..., 4] += -integ(xs * z3 * wd) - u * integ(sec["a33"] * wd)
    f[..., 1] += integ(z2 * vy)
    f[..., 5] += integ(xs * z2 * vy) + u * integ(sec["a22"] * vy)
    f[..., 3] += -integ(z24 * vy)
    wes = _safe(we, we_floor)
    if vertical == "stf":
        f[..., 4] += -u / (1j * wes) * integ(sec["b33"] * wd)
    if lateral in ("nsm", "stf"):
        f[..., 5] += u / (1j * wes) * integ(sec["b22"] * vy)
    if transom:
        zi = 1.0 / (1j * wes)
        z33 = sec["a33"][0] + sec["b33"][0] * zi                       # (S, H, W)
        z22 = sec["a22"][0] + sec["b22"][0] * zi
        z42 = -(sec["a24"][0] + sec["b24"][0] * zi)
        xa = float(x[0])
        heave, lateral_v = u * z33 * w_down[0][None], u * v_y[0][None]
        f[..., 2] += heave
        f[..., 4] += -xa * heave
        f[..., 1] += z22 * lateral_v
        f[..., 5] += xa * z22 * lateral_v
        f[..., 3] += z42 * lateral_v
    return f, we
