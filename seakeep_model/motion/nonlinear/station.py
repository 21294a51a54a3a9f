"""One strip of the nonlinear model as one CasADi Function, written once, called per station.

model.py's physics per station (its docstring: local immersion, buoyancy, Froude-Krylov with
the Smith effect, apparent mass in momentum form, radiation damping, and the irregular sea's
basis terms) is built here as the SX Function `station(i, cst, glob, kap, bet, sea, kb)` and
called for every station as a CasADi call node (never inlined). The generated C then holds
the strip's code once and a loop of calls, instead of S unrolled copies: for 40 stations the
unrolled ODE was ~30 MB of C that took ~15 minutes to compile and ran at about one
instruction per cycle (instruction-cache misses). The station index selects the station's
rows of the shared immersion tables (lookup.station_cubic_splines); the station constants
come in `cst`.

Inputs (all scalars or column vectors):
* i: station index (integer valued).
* cst (cst_size): x_i (m), the fully submerged area a_full_i (m^2), the deck cap h_cap_i (m:
  the deck-edge immersion less two grid steps) and the section at the cap: Q, A, b and the
  higher moments M_n / n!, n >= 2 (the Smith factor is frozen at its deck-edge value above
  the cap).
* glob (GLOB_SIZE, the same for every station): Z, Z', cos(theta), sin(theta), theta', the
  wave phase, U, the regular wave's a, w, k, k cos(mu), cos(mu), w_e, and the radiation
  damping switch.
* kap, bet: the station's added-mass and damping scale factors at the representative
  frequency (model.py).
* sea (n_sea = len(QUANTITIES) + len(BASIS_QUANTITIES) M) and kb (M): the station's
  irregular-sea inputs and the basis wave numbers (absent when M = 0).

Outputs, OUT_NAMES in order: the station's generalized-force terms and the columns of
model.py, plus the partial derivatives of the fluid kinetic energy (only when built with
the energy form), the waterline inertia, the area and the first moment with respect to Z
and theta, which the outer model needs for its energy-form and GM-potential gradients, and
db/dh for the forefoot's slamming pressure (computed here so that neither the ODE nor the
outputs need a derivative through the call: a forward derivative of this Function costs
about a strip evaluation; only the Newton Jacobian differentiates through it).

Against the unrolled form (before this module), these changed, all exact in the
quantities: the Smith factor below the cap uses the same moment series as the Froude-Krylov
G (it did already, through a second table lookup at min(h, cap) = h); above the cap its
frozen section values are constants of the station, and the frozen factors are computed in
a CasADi Switch (`_frozen_smith`) only while the deck is under water (an SX if_else
evaluates both cases: they were a quarter of the strip); the series is Horner's rule on
moments divided by n!; the time derivatives use d/dt cos = -sin theta', d/dt sin =
cos theta' on cos and sin as inputs. The ODE, its Jacobian and the outputs agree with the
unrolled model to 1e-13, 4e-13 and 3e-10 relative (rounding; measured at random states).

The orbital velocity's rate (wdot, in the momentum form d/dt(m' w)) takes the rate of each
depth integral G = int int e^{-k' z} dA (z about the design waterline, wet where z >= -h)
from the identity dG/dh = b e^{k' h} (the strip added at the surface) plus dG/dk' from the
series, instead of differentiating the series through the moment tables: the Smith factors
are built on placeholders of G, as on those of the frozen factors. The tables satisfy the
identity to their spline error (the rates equal central differences in time to 1e-6,
tests/test_nonlinear_station.py); the ODE is the model with this rate, and its Jacobian
stays the exact derivative of it. ~190 operations a strip fewer (11 %). The section's
quantities (the table values at h) are likewise built on a placeholder of the immersion h:
their rates and their partials in (Z, cos, sin) follow by the chain rule through h, so each
derivative passes the splines once instead of once a direction (~90 operations fewer).
Cost: ~1 400 SX operations a strip with 5 sea bases (calm-variant strip; ~3 100 machine
instructions, with the two table lookups and 10 exp; the unrolled form was ~4 240
operations a station).
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.motion.nonlinear.station_waves import BASIS_QUANTITIES, QUANTITIES

GLOB_NAMES = ("Z", "Zd", "c", "s", "thd", "wph", "U", "amp", "om", "k", "kc", "cosmu",
              "omega_e", "rad_on")
GLOB_SIZE = len(GLOB_NAMES)
OUT_NAMES = ("qz", "qt", "mp", "t_fluid", "i_t", "A", "S", "h", "b", "db_dh", "fB", "fFK",
             "fm", "w", "hd", "wdot", "dT_dz", "dT_dth", "dI_dz", "dI_dth", "dA_dz", "dA_dth",
             "dS_dz",
             "dS_dth")


def cst_size(n_higher: int) -> int:
    """Length of a station's constant vector with n_higher higher moments M_2.."""
    return 6 + n_higher


def clamp(v, lo, hi):
    """v clamped to [lo, hi] (fmin of fmax: the clamp of the nonlinear model's expressions)."""
    return ca.fmin(ca.fmax(v, lo), hi)


def series(area, first, scaled: list, kz, zs: float):
    """G = int int e^{-k' z} dA = sum_n (kz)^n / n! M_n, kz = -k' z_scale, from the area, the
    first moment and the higher nondimensional moments M_2.. (tables.py) already divided by
    n! (`scaled`, as the tables store them), by Horner's rule (two operations a term)."""
    total = 0.0
    for m_n in reversed(scaled):
        total = m_n + kz * total
    return area + kz * (first / zs + kz * total)


def series_dkz(first, scaled: list, kz, zs: float):
    """dG/d(kz) of `series` (the same arguments but the area): first / zs + d/dkz of the
    higher terms, by Horner's rule on the derivative's coefficients (n M_n / n!)."""
    total = 0.0
    for n, m_n in reversed(list(enumerate(scaled, start=2))):
        total = n * m_n + kz * total
    return first / zs + kz * total


def _smith(kc_, width, h, big_g, b_floor: float):
    """Smith factor of a section: the contour average F1/b of e^{-k D}, F1 = b e^{k'h} -
    k'G (k' = k cos(theta) = kc_, G its depth integral), clamped to [0, e^{k'h}]."""
    e_top = ca.exp(kc_ * h)
    return clamp((width * e_top - kc_ * big_g) / ca.fmax(width, b_floor), 0.0, e_top)


def _frozen_smith(n_k: int, n_higher: int, zs: float, b_floor: float,
                  suffix: str = "") -> ca.Function:
    """(flag, cos(theta), wave numbers (n_k), section at the cap [Q, A, b, h_cap, M_n/n!])
    -> the n_k Smith factors of the section at the cap and their derivatives with respect to
    cos(theta) (2 n_k), or zeros when flag = 0: a CasADi Switch in an MX Function, so that the
    generated code evaluates only the case taken (an SX conditional evaluates both; the
    frozen factors cost a quarter of the strip). The derivatives let the strip form its time
    derivatives without differentiating through the Switch (a forward-derivative call of it,
    ~290 instructions a strip even when the deck is dry)."""
    c, kv = ca.SX.sym("c"), ca.SX.sym("k", n_k)
    cap_v = ca.SX.sym("cap", 4 + n_higher)
    q_cap, a_cap, b_cap, cap = (cap_v[j] for j in range(4))
    higher = [cap_v[4 + j] for j in range(n_higher)]
    first_cap = q_cap - cap * a_cap
    vals = ca.vertcat(*[_smith(kv[m] * c, b_cap, cap,
                               series(a_cap, first_cap, higher, -kv[m] * c * zs, zs), b_floor)
                        for m in range(n_k)])
    f_on = ca.Function("nl_smith_cap_on" + suffix, [c, kv, cap_v],
                       [ca.vertcat(vals, ca.jacobian(vals, c))])
    f_off = ca.Function("nl_smith_cap_off" + suffix, [c, kv, cap_v], [ca.SX.zeros(2 * n_k)])
    switch = ca.Function.conditional("nl_smith_cap_switch" + suffix, [f_off], f_on)
    flag, cm, km, capm = (ca.MX.sym("flag"), ca.MX.sym("c"), ca.MX.sym("k", n_k),
                          ca.MX.sym("cap", 4 + n_higher))
    return ca.Function("nl_smith_cap" + suffix, [flag, cm, km, capm],
                       [switch(flag, cm, km, capm)])


def station_function(f_section: ca.Function, f_am: ca.Function, *, n_higher: int,
                     n_basis: int, rho: float, g: float, zs: float, b_floor: float,
                     h_am: tuple[float, float], energy_form: bool,
                     regular_wave: bool = True) -> ca.Function:
    """The SX Function of one strip (module docstring).

    f_section(i, a_full, h) -> (Q, A, b, [M_n / n!, n >= 2]): station i's section at
    immersion h;
    f_am(i, h) -> a33_inf; n_higher: number of M_2..; zs: the moments' z scale (m);
    b_floor: width below which the Smith factor is not used (m); h_am: the added-mass grid's
    range (m); energy_form: compute the partials of the fluid kinetic energy (dT_dz,
    dT_dth; 0 otherwise: they cost ~40 % of the strip, through the orbital velocity's
    gradient, and only the energy-conserving form needs them); regular_wave False: the strip
    with the regular wave's amplitude the constant 0 (its input ignored), so its terms are
    not in the code at all (the FMU's variant for wave.amplitude = 0: the same values).
    """
    if not (regular_wave or n_basis):
        raise SeakeepError("station_function: a strip without the regular wave needs the "
                           "sea's bases (n_basis >= 1)")
    i = ca.SX.sym("i")
    cst = ca.SX.sym("cst", cst_size(n_higher))
    glob = ca.SX.sym("glob", GLOB_SIZE)
    kap, bet = ca.SX.sym("kap"), ca.SX.sym("bet")
    n_sea = len(QUANTITIES) + len(BASIS_QUANTITIES) * n_basis
    sea_v = ca.SX.sym("sea", n_sea if n_basis else 0)
    kb = ca.SX.sym("kb", n_basis)
    xi, a_full, cap, q_cap, a_cap, b_cap = (cst[j] for j in range(6))
    geo_cap = [cst[6 + j] for j in range(n_higher)]
    zz, zd, c, s, thd, wph, speed, amp, om, k, kc, cosmu, omega_e, rad_on = (
        glob[j] for j in range(GLOB_SIZE))
    if not regular_wave:
        amp = ca.SX(0.0)

    def zeta_at(xe):
        return amp * ca.cos(kc * xe - wph)

    sea = {}
    if n_basis:
        sea = {q: sea_v[j] for j, q in enumerate(QUANTITIES)}
        for j, q in enumerate(BASIS_QUANTITIES):
            sea[q] = [sea_v[len(QUANTITIES) + len(BASIS_QUANTITIES) * m + j]
                      for m in range(n_basis)]
        zeta_nom = sum(sea["zeta"][1:], sea["zeta"][0])

        def sea_zeta(xe_):
            return zeta_nom + sea["slope"] * (xe_ - xi)
    else:
        def sea_zeta(xe_):
            return 0.0

    # the local surface: one fixed-point pass of Chu's (7)+(8), then the immersion
    h0 = (zz + (zeta_at(xi * c) + sea_zeta(xi * c)) - xi * s) / c
    xe = xi * c - h0 * s
    zeta_reg = zeta_at(xe)
    h_expr = (zz + (zeta_reg + sea_zeta(xe)) - xi * s) / c
    # the section's quantities are functions of h alone: built on a placeholder of h (its
    # rate and its partials in Z, c, s joined by the chain rule; substituted at the end), so
    # that each derivative goes through the section's splines once
    h = ca.SX.sym("h")
    sec = f_section(i, a_full, h)
    qv, area, width = sec[0], sec[1], sec[2]
    geo_hi = [sec[3][j] for j in range(n_higher)]
    first = qv - h * area
    r0 = zz - xi * s
    capped = h > cap
    # the Smith factors frozen at the deck edge, one per wave number, computed only while
    # the deck is under water (a Switch: its other case is zeros)
    kappas = ([k] if regular_wave else []) + [kb[mb] for mb in range(n_basis)]
    n_k = len(kappas)
    suffix = "" if regular_wave else "_calm"
    frozen_call = _frozen_smith(n_k, n_higher, zs, b_floor, suffix).call(
        [ca.if_else(capped, 1.0, 0.0), c, ca.vertcat(*kappas),
         ca.vertcat(q_cap, a_cap, b_cap, cap, *geo_cap)], False, True)[0]
    # the strip is built on a placeholder of the frozen factors (independent of the
    # positions), their rates added by hand from the Switch's d/dc, then substituted
    frozen_all = ca.SX.sym("frozen", n_k)
    # likewise the depth integrals G in the Smith factors: their rates come from the exact
    # identity dG/dh = b e^{k' h} and the series' d/dkz (below), not through the tables
    g_all = ca.SX.sym("g", n_k)
    g_values, g_rates = [], []
    # the motion's and the sea's states and their rates, for the directional derivatives
    # (h depends on the sea's elevation through its total only: its rate on basis 0)
    pos = [zz, c, s, wph]
    posd = [zd, -s * thd, c * thd, omega_e]
    if n_basis:
        pos += [sea["zeta"][0], sea["slope"], *sea["vz"], *sea["vx"]]
        posd += [sea["zeta_rate"], sea["slope_rate"], *sea["vz_rate"], *sea["vx_rate"]]
    hdot = ca.jtimes(h_expr, ca.vertcat(*pos), ca.vertcat(*posd))
    pos_v, posd_v = ca.vertcat(*pos, h), ca.vertcat(*posd, hdot)

    def wave_k(kk, m):
        """(decay e^{-k r0}, G, Smith factor) of the section for wave number kk, slot m of
        kappas: the one place of the k-dependent wave terms (the regular wave's k, the sea's
        bases)."""
        kz = -kk * c * zs
        big_g = series(area, first, geo_hi, kz, zs)   # int int exp(-k cos(th) z) dA
        g_values.append(big_g)
        g_rates.append(width * ca.exp(kk * c * h) * hdot
                       + series_dkz(first, geo_hi, kz, zs) * (-kk * zs) * (-s * thd))
        decay = ca.exp(-kk * r0)
        return decay, big_g, ca.if_else(capped, frozen_all[m],
                                        _smith(kk * c, width, h, g_all[m], b_floor))

    f_b = -rho * g * area
    f_fk, v_w = ca.SX(0.0), ca.SX(0.0)
    if regular_wave:
        decay, big_g, smith = wave_k(k, 0)
        f_fk = rho * g * k * zeta_reg * decay * big_g
        psi = kc * xe - wph
        v_w = amp * om * decay * smith * (cosmu * ca.cos(psi) * s - ca.sin(psi) * c)
    k0 = 1 if regular_wave else 0     # the bases' slots in kappas
    if n_basis:   # each basis m: the same terms at k = kappa_m (station_waves.py)
        for mb in range(n_basis):
            d_m, g_m, s_m = wave_k(kb[mb], k0 + mb)
            f_fk = f_fk + rho * g * kb[mb] * sea["zeta"][mb] * d_m * g_m
            v_w = v_w + d_m * s_m * (sea["vx"][mb] * s - sea["vz"][mb] * c)
    mp_inf = f_am(i, clamp(h, h_am[0], h_am[1]))
    mprime = mp_inf * kap
    bprime = mp_inf * bet * rad_on
    w_rel = zd * c - xi * thd + speed * s - v_w
    mdot = ca.jtimes(mprime, pos_v, posd_v)
    # d/dt of the frozen factors: d/dc times dc/dt = -sin(theta) theta'
    frozen_rate = frozen_call[n_k:] * (-s * thd)
    vdot = ca.jtimes(v_w, pos_v, posd_v) + ca.jtimes(v_w, frozen_all, frozen_rate) \
        + ca.jtimes(v_w, g_all, ca.vertcat(*g_rates))
    f_m = -(mprime * (-zd * thd * s + speed * c * thd - vdot) + w_rel * mdot) - bprime * w_rel
    qz = f_b + f_fk + c * f_m
    qt = rho * g * (xi * c * area + s * first) - xi * c * f_fk - xi * f_m + speed * mprime * w_rel
    t_fluid = 0.5 * mprime * w_rel**2
    i_t = width**3 / 12.0
    # partials w.r.t. (Z, theta) of the quantities the outer model differentiates
    quantities = ca.vertcat(ca.substitute(t_fluid, g_all, ca.vertcat(*g_values)), i_t, area,
                            first) if energy_form else ca.vertcat(i_t, area, first)
    zcs = ca.vertcat(zz, c, s)
    jac = ca.jacobian(quantities, zcs) + ca.mtimes(ca.jacobian(quantities, h),
                                                    ca.jacobian(h_expr, zcs))
    jac_c = jac[:, 1] + ca.mtimes(ca.jacobian(quantities, frozen_all), frozen_call[n_k:])
    d_th = jac_c * (-s) + jac[:, 2] * c
    partials = [v for j in range(quantities.numel()) for v in (jac[j, 0], d_th[j])]
    if not energy_form:
        partials = [ca.SX(0.0), ca.SX(0.0)] + partials
    # d b / d h, the waterline width's rate with immersion (the forefoot's flat-plate
    # pressure)
    db_dh = ca.jacobian(width, h)
    outs = ca.substitute([qz, qt, mprime, t_fluid, i_t, area, first, h, width, db_dh, f_b,
                          f_fk, f_m, w_rel, hdot, vdot, *partials], [frozen_all, g_all],
                         [frozen_call[:n_k], ca.vertcat(*g_values)])
    outs = ca.substitute(outs, [h], [h_expr])
    return ca.Function("nl_station" + suffix, [i, cst, glob, kap, bet, sea_v, kb],
                       [ca.vertcat(*outs)],
                       ["i", "cst", "glob", "kap", "bet", "sea", "kb"], ["r"], {"cse": True})


def station_constants(f_section: ca.Function, xs: np.ndarray, a_full: np.ndarray,
                      caps: np.ndarray) -> np.ndarray:
    """(S, cst_size) constant vectors: x_i, a_full_i, cap_i and the section at the cap."""
    rows = []
    for i, (xi, af, cap) in enumerate(zip(xs, a_full, caps, strict=True)):
        q, a, b, hi = (np.asarray(v, dtype=float).ravel() for v in f_section(i, af, cap))
        rows.append(np.concatenate([[xi, af, cap], q, a, b, hi]))
    return np.array(rows)


def call_station(f_station: ca.Function, i: int, cst_row: np.ndarray, glob, kap, bet, sea,
                 kb) -> dict:
    """{OUT_NAMES: SX} of station i as a call node (not inlined)."""
    args = [ca.SX(float(i)), ca.SX(ca.DM(cst_row)), glob, kap, bet, ca.SX(sea), ca.SX(kb)]
    r = f_station.call(args, False, True)[0]
    return {n: r[j] for j, n in enumerate(OUT_NAMES)}
