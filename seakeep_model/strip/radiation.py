"""Strip-theory radiation coefficients: global added mass and damping at speed U.

Derivation (DESIGN axes about the origin: x forward, y starboard, z down; heave down,
roll starboard-down, pitch bow-up, yaw bow-to-starboard). A section at x moves vertically
by s3 = eta3 - x eta5 (down), laterally by s2 = eta2 + x eta6 and rolls by eta4 about its
waterline point. A strip fixed in the water sees the relative velocity
V = (d/dt - U d/dx) s. Its 2-D force per unit length is

    O.S.M. (ordinary strip method):   f = -(d/dt - U d/dx)[a V] - b V
    N.S.M. (Takagi's new strip method; equal to Salvesen-Tuck-Faltinsen without end terms):
                                      f = -(d/dt - U d/dx)[(a + b/(i we)) V]

Integrating along the hull with the sectional force vanishing at both ends
([U a V]_ends = 0) gives the matrices below; with `transom=True` the STF end term at the
aft section x_A is added (`transom_terms`; the bow is taken as pointed).
Speed-proportional restoring terms (e.g. OSM heave C35 = U int b33) are folded into the
added mass as -C/we^2, so that everything fits A(we, U) = A0 + U A1 + U^2 A2 and
B(we, U) = B0 + U B1 + U^2 B2 of the HydroDatabase.

Heave-pitch (indices 2, 4): ordinary strip method ("osm") or STF ("stf"); the two agree
in the heave equation and differ in the pitch equation only (B53, A53, A55/B55 terms).
Sway-yaw-roll (indices 1, 3, 5): Tasai's O.S.M. ("osm") and N.S.M. ("nsm" == "stf"); they
differ only in the yaw equation (Tasai's a22, a23, b23, c23).

`tasai_table` gives the same sway-yaw-roll coefficients in the paper's own symbols
(a11 ... c33 of Table 2, about G with O1G, the paper's roll sign) and `tasai_to_dof` is
the one conversion between the two layouts.

Settled signs (the reference notes flag them as uncertain):
  * O.S.M. a23 = -V int N x dx - V^2 int m' dx: follows from the O.S.M. force above, and
    mirrors the heave-pitch O.S.M. (C55 = -U int x b33 - U^2 int a33); the N.S.M. has no
    -V int N x dx term. Tested: NSM/OSM differ only in a22, a23, b23, c23; NSM == STF.
  * The paper's roll theta is positive port-down relative to its sway/yaw (its sway-roll
    coupling c11 = +int m'(l_eta - O1G) dx has the opposite sign to the right-handed
    DESIGN roll, where A24 = -int m' l_eta dx about the waterline): theta_paper = -eta4.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep_model.errors import SeakeepError

VERTICAL_METHODS = ("osm", "stf")
LATERAL_METHODS = ("osm", "nsm", "stf")


@dataclass(frozen=True)
class Radiation:
    """Added mass and damping split by powers of U: arrays (3, N, 6, 6) [U^0, U^1, U^2]."""

    added_mass: np.ndarray
    damping: np.ndarray

    def at(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """(A, B) at speed U, each (N, 6, 6)."""
        p = np.array([1.0, speed, speed**2])
        return (np.tensordot(p, self.added_mass, axes=1), np.tensordot(p, self.damping, axes=1))


def radiation_coefficients(x: np.ndarray, weights: np.ndarray, sec: dict[str, np.ndarray],
                           omega_e: np.ndarray, vertical: str = "stf",
                           lateral: str = "nsm", transom: bool = False) -> Radiation:
    """Global radiation coefficients about the origin from sectional arrays.

    x, weights: (S,) stations (m) and quadrature weights; sec: dict of (S, N) sectional
    coefficients at the N encounter frequencies omega_e (rad/s, != 0) with keys a33, b33,
    a22, b22, a44, b44, a24, b24 (signs of seakeep_model.sections); vertical: "osm" | "stf";
    lateral: "osm" | "nsm" | "stf" ("stf" is "nsm"); transom: add STF's end terms at the
    aft station x[0] (`transom_terms`; STF/N.S.M. only). Surge entries are left zero.
    """
    if vertical not in VERTICAL_METHODS:
        raise SeakeepError(f"heave-pitch method '{vertical}': expected one of {VERTICAL_METHODS}")
    if lateral not in LATERAL_METHODS:
        raise SeakeepError(f"sway-yaw-roll method '{lateral}': expected one of {LATERAL_METHODS}")
    check_transom(transom, vertical, lateral)
    we = np.asarray(omega_e, dtype=float)
    if np.any(we == 0) or not np.all(np.isfinite(we)):
        raise SeakeepError("radiation coefficients: encounter frequencies must be finite and != 0")
    n = we.shape[0]
    w0, w1, w2 = weights, weights * x, weights * x**2

    def integ(w: np.ndarray, q: np.ndarray) -> np.ndarray:
        return w @ q  # (N,)

    a = np.zeros((3, n, 6, 6))
    b = np.zeros((3, n, 6, 6))
    inv2 = 1.0 / we**2

    # --- heave-pitch (2 heave, 4 pitch) ---
    ia, ixa, ix2a = integ(w0, sec["a33"]), integ(w1, sec["a33"]), integ(w2, sec["a33"])
    ib, ixb, ix2b = integ(w0, sec["b33"]), integ(w1, sec["b33"]), integ(w2, sec["b33"])
    a[0, :, 2, 2], a[0, :, 2, 4], a[0, :, 4, 2], a[0, :, 4, 4] = ia, -ixa, -ixa, ix2a
    b[0, :, 2, 2], b[0, :, 2, 4], b[0, :, 4, 2], b[0, :, 4, 4] = ib, -ixb, -ixb, ix2b
    b[1, :, 2, 4] = ia                       # B35 = -int x b33 + U int a33
    b[1, :, 4, 2] = -ia                      # B53 = -int x b33 - U int a33
    a[1, :, 2, 4] = -ib * inv2               # A35 -= U B33/we^2  (OSM: C35 = U int b33)
    a[2, :, 4, 4] = ia * inv2                # A55 += U^2 A33/we^2 (OSM: C55 -= U^2 int a33)
    if vertical == "osm":
        a[1, :, 4, 4] = ixb * inv2           # C55 -= U int x b33  (O.S.M. only)
    else:
        a[1, :, 4, 2] = ib * inv2            # A53 += U B33/we^2
        b[2, :, 4, 4] = ib * inv2            # B55 += U^2 B33/we^2

    # --- sway-yaw-roll (1 sway, 3 roll, 5 yaw), roll about the waterline ---
    q, r = -sec["a24"], -sec["b24"]          # DESIGN-sign sway-roll couplings (see docstring)
    sa, sxa, sx2a = integ(w0, sec["a22"]), integ(w1, sec["a22"]), integ(w2, sec["a22"])
    sb, sxb, sx2b = integ(w0, sec["b22"]), integ(w1, sec["b22"]), integ(w2, sec["b22"])
    qa, qxa = integ(w0, q), integ(w1, q)
    rb, rxb = integ(w0, r), integ(w1, r)
    a[0, :, 1, 1], a[0, :, 1, 5], a[0, :, 5, 1], a[0, :, 5, 5] = sa, sxa, sxa, sx2a
    a[0, :, 1, 3], a[0, :, 3, 1], a[0, :, 3, 5], a[0, :, 5, 3] = qa, qa, qxa, qxa
    a[0, :, 3, 3] = integ(w0, sec["a44"])
    b[0, :, 1, 1], b[0, :, 1, 5], b[0, :, 5, 1], b[0, :, 5, 5] = sb, sxb, sxb, sx2b
    b[0, :, 1, 3], b[0, :, 3, 1], b[0, :, 3, 5], b[0, :, 5, 3] = rb, rb, rxb, rxb
    b[0, :, 3, 3] = integ(w0, sec["b44"])
    b[1, :, 1, 5] = -sa                      # b12 = int N x - V int m'
    b[1, :, 5, 1] = sa                       # c22 = int N x + V int m'
    b[1, :, 3, 5] = -qa                      # c32 = ... - V int m'(l - O1G)
    b[1, :, 5, 3] = qa                       # b22 = ... + V int m'(l - O1G)
    a[1, :, 1, 5] = sb * inv2                # b13 = -V int N          -> -C/we^2
    a[1, :, 3, 5] = rb * inv2                # c33 = -V int N(l - O1G) -> -C/we^2
    a[2, :, 5, 5] = sa * inv2                # a23 contains -V^2 int m'
    if lateral == "osm":
        a[1, :, 5, 5] = sxb * inv2           # a23 (O.S.M.) contains -V int N x
    else:
        b[2, :, 5, 5] = sb * inv2            # a22 (N.S.M.) += V^2/we^2 int N
        a[1, :, 5, 1] = -sb * inv2           # c23 (N.S.M.) = V int N
        a[1, :, 5, 3] = -rb * inv2           # b23 (N.S.M.) = V int N(l - O1G)
    if transom:
        end = transom_terms(float(x[0]), {k: v[0] for k, v in sec.items()}, we)
        a += end.added_mass
        b += end.damping
    return Radiation(added_mass=a, damping=b)


def check_transom(transom: object, vertical: str, lateral: str) -> None:
    """SeakeepError unless `transom` is a bool, and True only with STF/N.S.M. methods."""
    if not isinstance(transom, (bool, np.bool_)):
        raise SeakeepError(f"transom option {transom!r}: expected True or False")
    if transom and (vertical == "osm" or lateral == "osm"):
        raise SeakeepError("transom terms are defined for the STF / N.S.M. strip method only "
                           f"(got heave-pitch '{vertical}', sway-yaw-roll '{lateral}')")


def transom_local(sec_a: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """(a, b) (N, 3, 3) of the aft section in the local coordinates (vertical s3 down,
    lateral s2 starboard, roll about the waterline point): DESIGN signs, so the sway-roll
    coupling is -a24 / -b24 of seakeep_model.sections."""
    n = np.asarray(sec_a["a33"]).shape[0]
    loc = []
    for k in ("a", "b"):
        m = np.zeros((n, 3, 3))
        m[:, 0, 0] = sec_a[f"{k}33"]
        m[:, 1, 1] = sec_a[f"{k}22"]
        m[:, 1, 2] = m[:, 2, 1] = -np.asarray(sec_a[f"{k}24"])
        m[:, 2, 2] = sec_a[f"{k}44"]
        loc.append(m)
    return loc[0], loc[1]


def transom_lever(x_a: float) -> np.ndarray:
    """(6, 3) P: generalised force of a local (vertical, lateral, roll) sectional force at
    x_A; its transpose gives the local displacement (s3, s2, roll) = P^T eta."""
    p = np.zeros((6, 3))
    p[2, 0], p[4, 0] = 1.0, -x_a        # heave, pitch (bow-up) of a downward force
    p[1, 1], p[5, 1] = 1.0, x_a         # sway, yaw (bow-to-starboard) of a lateral force
    p[3, 2] = 1.0                       # roll
    return p


def transom_terms(x_a: float, sec_a: dict[str, np.ndarray], omega_e: np.ndarray) -> Radiation:
    """STF (1970) transom end terms of the radiation coefficients, by powers of U.

    x_a: x of the aft (transom) section, m; sec_a: its sectional coefficients, (N,) each;
    omega_e: (N,) rad/s != 0. Derivation: with the N.S.M./STF sectional force
    f = -(d/dt - U d/dx)[Z V], Z = a + b/(i we) (3x3 local), integrating U d/dx[Z V] over
    the hull leaves -U [Z V]_{x_A}^{x_F} = +U Z_A V_A (pointed bow): the hull is pushed
    by the rate U Z_A V_A at which the added momentum of the strips leaves it into the wake.
    The transom's relative velocity is V_A = i we P^T eta + U D eta (D eta = (eta5, -eta6,
    0): -U d/dx of the local displacement), so F = -K eta with the rank-one-per-mode
    K = U P Z_A (i we P^T + U D) = -we^2 A_T + i we B_T:

        A_T = -(U / we^2) P b_A P^T - (U^2 / we^2) P a_A D
        B_T =   U P a_A P^T        - (U^2 / we^2) P b_A D

    e.g. A33 += -U b33_A/we^2, B33 += U a33_A, A35 += U x_A b33_A/we^2 - U^2 a33_A/we^2,
    B35 += -U x_A a33_A - U^2 b33_A/we^2, A53 += U x_A b33_A/we^2, B53 += -U x_A a33_A,
    A55 += -U x_A^2 b33_A/we^2 + U^2 x_A a33_A/we^2, B55 += U x_A^2 a33_A + U^2 x_A b33_A/we^2:
    STF's Table of heave-pitch coefficients, whose heave/pitch signs (z up, pitch bow-down)
    equal DESIGN's (both flip together). Sway-yaw-roll likewise with a22, a24, a44 (yaw
    terms = pitch terms with x_A -> -x_A, e.g. A26 += -U x_A b22_A/we^2 + U^2 a22_A/we^2).
    """
    we = np.asarray(omega_e, dtype=float)
    n = we.shape[0]
    a_loc, b_loc = transom_local(sec_a)
    p = transom_lever(x_a)
    d = np.zeros((3, 6))
    d[0, 4], d[1, 5] = 1.0, -1.0
    inv2 = (1.0 / we**2)[:, None, None]
    pap = p @ a_loc @ p.T
    pbp = p @ b_loc @ p.T
    a = np.zeros((3, n, 6, 6))
    b = np.zeros((3, n, 6, 6))
    a[1] = -pbp * inv2
    b[1] = pap
    a[2] = -(p @ a_loc @ d) * inv2
    b[2] = -(p @ b_loc @ d) * inv2
    return Radiation(added_mass=a, damping=b)


def infinite_frequency_added_mass(x: np.ndarray, weights: np.ndarray,
                                  inf: dict[str, np.ndarray]) -> np.ndarray:
    """(3, 6, 6) limits of A0, A1, A2 as we -> inf (A1, A2 are O(1/we^2) here: zero).

    inf: (S,) sectional a33_inf, a22_inf, a44_inf, a24_inf.
    """
    a = np.zeros((3, 6, 6))
    w0, w1, w2 = weights, weights * x, weights * x**2
    a[0, 2, 2], a[0, 2, 4], a[0, 4, 4] = w0 @ inf["a33_inf"], -(w1 @ inf["a33_inf"]), \
        w2 @ inf["a33_inf"]
    a[0, 4, 2] = a[0, 2, 4]
    a[0, 1, 1], a[0, 1, 5], a[0, 5, 5] = w0 @ inf["a22_inf"], w1 @ inf["a22_inf"], \
        w2 @ inf["a22_inf"]
    a[0, 5, 1] = a[0, 1, 5]
    a[0, 1, 3] = a[0, 3, 1] = -(w0 @ inf["a24_inf"])
    a[0, 3, 5] = a[0, 5, 3] = -(w1 @ inf["a24_inf"])
    a[0, 3, 3] = w0 @ inf["a44_inf"]
    return a


# ----------------------------------------------------------------------------------------
# Tasai (1971) Table 2 in the paper's own symbols, and the one conversion to DESIGN axes.
# ----------------------------------------------------------------------------------------

TASAI_NAMES = ("a11", "a12", "a13", "b11", "b12", "b13", "c11", "c12", "c13",
               "a21", "a22", "a23", "b21", "b22", "b23", "c21", "c22", "c23",
               "a31", "a32", "a33", "b31", "b32", "b33", "c31", "c32", "c33")


def tasai_table(x_b: np.ndarray, weights: np.ndarray, sec: dict[str, np.ndarray],
                omega_e: np.ndarray, speed: float, o1g: float, mass: float = 0.0,
                jz: float = 0.0, jx: float = 0.0, w_gm: float = 0.0,
                method: str = "osm") -> dict[str, np.ndarray]:
    """Tasai's Table 2 (sway-yaw-roll coefficients of eq. 3.8), per encounter frequency.

    x_b: (S,) stations measured from O1 (the vertical through G), m; sec: (S, N) sectional
    a22 (m'), b22 (N), a24 (m' l_eta), b24 (N l_w), a44 (I'_x about O1), b44 (N_theta);
    o1g: depth of G below the waterline, m; mass (m0), jz, jx (J_z, J_x about G) and
    w_gm (W GM, N m) enter a11, a21, a31 and a33 (pass 0 for hydrodynamic parts only).
    Returns dict name -> (N,) arrays in the paper's sign convention (its roll theta is
    -eta4 of DESIGN); a31 and a32 are the potential-theory values (the paper replaces
    them by the measured T0 and the decay-test damping in its computations).
    """
    if method not in ("osm", "nsm"):
        raise SeakeepError(f"Tasai method '{method}': expected 'osm' or 'nsm'")
    we = np.asarray(omega_e, dtype=float)
    v = float(speed)
    w0, w1, w2 = weights, weights * x_b, weights * x_b**2
    m_, n_ = sec["a22"], sec["b22"]
    ml = sec["a24"] - o1g * m_                  # m'(l_eta - O1G)
    nl = sec["b24"] - o1g * n_                  # N(l_w - O1G)
    ix = sec["a44"] - 2 * o1g * sec["a24"] + o1g**2 * m_
    nth = sec["b44"] - 2 * o1g * sec["b24"] + o1g**2 * n_   # = N(l_w - O1G)^2 if b44 = N l_w^2
    zero = np.zeros_like(we)
    t = {
        "a11": mass + w0 @ m_, "a12": w0 @ n_, "a13": zero,
        "b11": w1 @ m_, "b12": w1 @ n_ - v * (w0 @ m_), "b13": -v * (w0 @ n_),
        "c11": w0 @ ml, "c12": w0 @ nl, "c13": zero,
        "a21": jz + w2 @ m_, "b21": w1 @ ml, "b22": w1 @ nl + v * (w0 @ ml),
        "c21": w1 @ m_, "c22": w1 @ n_ + v * (w0 @ m_),
        "a31": jx + w0 @ ix, "a32": w0 @ nth, "a33": w_gm + zero,
        "b31": w0 @ ml, "b32": w0 @ nl, "b33": zero,
        "c31": w1 @ ml, "c32": w1 @ nl - v * (w0 @ ml), "c33": -v * (w0 @ nl),
    }
    if method == "osm":
        t["a22"] = w2 @ n_
        t["a23"] = -v * (w1 @ n_) - v**2 * (w0 @ m_)
        t["b23"], t["c23"] = zero, zero
    else:
        t["a22"] = w2 @ n_ + (v / we) ** 2 * (w0 @ n_)
        t["a23"] = -(v**2) * (w0 @ m_)
        t["b23"] = v * (w0 @ nl)
        t["c23"] = v * (w0 @ n_)
    return {k: np.broadcast_to(np.asarray(t[k], dtype=float), we.shape).copy()
            for k in TASAI_NAMES}


# Rows: sway, yaw, roll equations; columns: the (acc, vel, disp) triplet letters for
# eta (sway), phi (yaw), theta (roll) in each row (Tasai's cyclic naming).
_TASAI_LETTERS = {1: ("a1", "b1", "c1"), 2: ("c2", "a2", "b2"), 3: ("b3", "c3", "a3")}


def tasai_to_dof(table: dict[str, np.ndarray], omega_e: np.ndarray, x_g: float,
                 o1g: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Convert Tasai's Table 2 (about G, paper signs) to DESIGN 6x6 about the origin.

    Returns (M+A, B, C) (N, 6, 6) with only the sway/roll/yaw block filled, speed restoring
    kept in C (not folded). Generalized coordinates: paper q = (eta_G, phi, theta) relate
    to DESIGN p = (eta2, eta4, eta6) about the origin by eta_G = eta2 + x_g eta6 - o1g eta4,
    theta = -eta4, phi = eta6 (G at x = x_g, depth o1g; rows transform with the same T).
    """
    we = np.asarray(omega_e, dtype=float)
    n = we.shape[0]
    # paper coefficient matrices K[i, j] for rows (sway, yaw, roll), cols (eta, phi, theta)
    k = {kind: np.zeros((n, 3, 3)) for kind in "abc"}
    for row, letters in _TASAI_LETTERS.items():
        for col, prefix in enumerate(letters):
            for order, kind in zip((1, 2, 3), "abc", strict=True):
                k[kind][:, row - 1, col] = table[f"{prefix}{order}"]
    # q = T p with p = (eta2, eta4, eta6)
    tmat = np.array([[1.0, -o1g, x_g],     # eta_G
                     [0.0, 0.0, 1.0],      # phi
                     [0.0, -1.0, 0.0]])    # theta
    out = []
    idx = [1, 3, 5]
    for kind in "abc":
        block = tmat.T @ k[kind] @ tmat
        full = np.zeros((n, 6, 6))
        for i, pi in enumerate(idx):
            for j, pj in enumerate(idx):
                full[:, pi, pj] = block[:, i, j]
        out.append(full)
    return out[0], out[1], out[2]
