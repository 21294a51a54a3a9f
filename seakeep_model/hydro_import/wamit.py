"""Read WAMIT output (.1, .3, .hst) plus a small TOML of mass data into a HydroDatabase.

Files (WAMIT User Manual v7, ch. 3-4; L = ULEN, A = 1 m wave amplitude), found beside the
given path by its stem (run.1, run.3, run.hst, run.toml):

    .1    PER  I  J  Abar [Bbar]     A_ij = Abar rho L^k,  B_ij = Bbar rho w L^k,
          k = 3, 4, 5 for 0, 1, 2 rotational indices; PER = 0: infinite frequency (A_inf),
          PER = -1: zero frequency (ignored); A_ij = force i due to motion j.
    .3    PER  BETA  I  Mod  Pha  Re  Im   X_i = (Re + i Im) rho g A L^m, m = 2 (forces),
          3 (moments); Pha in degrees, BETA in degrees (used only when Re/Im are absent).
    .hst  I  J  Cbar                 C_ij = Cbar rho g L^k, k = 2, 3, 4 (hydrostatic plus
          gravitational restoring, as WAMIT writes it).

PER is the wave period in s by default (IPEROUT = 1); first_column = "omega" reads rad/s
(IPEROUT = 2). Entries WAMIT omits are zero, but every dof must appear on the diagonal of
the .1 file and in the .3 file.

Conventions (WAMIT ch. 3): outputs are Re{(U + iV) e^{+i w t}} with the phase relative to
the incident wave elevation at X = Y = 0 (a lead for Pha > 0) - DESIGN's convention, so no
conjugation; axes z up with (for bow "+x") x forward, y port: dof signs (1,-1,-1,1,-1,-1);
BETA is the direction of propagation from +x towards +y: mu = -BETA (conventions.py). The
body origin is assumed at the global origin (XBODY = 0) on the calm waterplane.

Mass data are not in these files (WAMIT's .frc form 2 holds them; it is not read): give a
TOML file (default: <stem>.toml) or mass_matrix=:

    [wamit]                     # all optional; keyword arguments override
    name = "barge"
    length_scale = 1.0          # ULEN, m (default 1)
    rho = 1025.0                # kg/m^3 (default 1025)
    g = 9.81                    # m/s^2 (default 9.81)
    first_column = "period"     # or "omega"
    bow = "+x"                  # or "-x"
    [mass]                      # BODY axes (x fwd, y stbd, z down), SI
    mass = 328000.0             # kg
    cog = [0.0, 0.0, -0.5]      # m
    gyradius = [2.5, 5.9, 6.2]  # about the cog, m; or inertia = 3x3 about the cog, kg m^2;
                                # or matrix = the 6x6 mass matrix about the origin
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.hydro_import import conventions
from seakeep_model.hydro_import.assemble import ImportReport, assemble_database
from seakeep_model.strip.database import DOF_NAMES, HydroDatabase

try:
    import tomllib
except ModuleNotFoundError:  # Python < 3.11
    import tomli as tomllib  # type: ignore[no-redef]


def _rot(i: int) -> int:
    return int(i >= 3)


def _table(path: Path, min_cols: int, label: str) -> np.ndarray:
    if not path.is_file():
        raise SeakeepError(f"WAMIT {label} file '{path}': not found")
    rows = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        parts = line.split()
        if not parts:
            continue
        try:
            vals = [float(p.replace("D", "E").replace("d", "e")) for p in parts]
        except ValueError as exc:
            raise SeakeepError(f"WAMIT {label} file '{path}' line {n}: not numeric "
                               f"({line.strip()!r})") from exc
        if len(vals) < min_cols:
            raise SeakeepError(f"WAMIT {label} file '{path}' line {n}: {len(vals)} columns, "
                               f"expected at least {min_cols}")
        rows.append(vals[:7] + [np.nan] * (7 - len(vals[:7])))
    if not rows:
        raise SeakeepError(f"WAMIT {label} file '{path}': empty")
    table = np.array(rows)
    if not np.all(np.isfinite(table[:, :min_cols])):
        raise SeakeepError(f"WAMIT {label} file '{path}': contains NaN")
    return table


def _dof(v: float, path: Path) -> int:
    i = int(round(v))
    if not 1 <= i <= 6 or i != v:
        raise SeakeepError(f"WAMIT file '{path}': mode index {v:g} is not a rigid-body mode "
                           "1..6 (generalised modes are not supported)")
    return i - 1


def _omega(col: np.ndarray, first_column: str) -> np.ndarray:
    if first_column == "period":
        with np.errstate(divide="ignore"):
            return 2 * np.pi / col
    if first_column == "omega":
        return col.copy()
    raise SeakeepError(f"WAMIT first_column '{first_column}': use 'period' or 'omega'")


def read_radiation(path: Path, rho: float, length: float, first_column: str):
    """(omega (W,), A (W,6,6), B (W,6,6), A_inf (6,6) or None) SI, WAMIT axes."""
    t = _table(path, 4, ".1")
    per = t[:, 0]
    special_inf = per == 0.0
    special_zero = per == -1.0
    if np.any(per[~(special_inf | special_zero)] <= 0):
        raise SeakeepError(f"WAMIT .1 file '{path}': negative periods other than -1")
    regular = ~(special_inf | special_zero)
    w_all = np.full(len(per), np.nan)
    w_all[regular] = _omega(per[regular], first_column)
    omega = np.unique(w_all[regular])
    am = np.zeros((len(omega), 6, 6))
    bd = np.zeros((len(omega), 6, 6))
    a_inf = np.zeros((6, 6)) if np.any(special_inf) else None
    seen = np.zeros(6, dtype=bool)
    for row, w in zip(t, w_all, strict=True):
        i, j = _dof(row[1], path), _dof(row[2], path)
        scale = rho * length ** (3 + _rot(i) + _rot(j))
        if row[0] == 0.0:
            a_inf[i, j] = row[3] * scale
            continue
        if row[0] == -1.0:
            continue
        if np.isnan(row[4]):
            raise SeakeepError(f"WAMIT .1 file '{path}': no damping column at PER = {row[0]:g}")
        k = int(np.searchsorted(omega, w))
        am[k, i, j] = row[3] * scale
        bd[k, i, j] = row[4] * scale * w
        if i == j:
            seen[i] = True
    if not np.all(seen):
        miss = [DOF_NAMES[i] for i in range(6) if not seen[i]]
        raise SeakeepError(f"WAMIT .1 file '{path}': no added mass/damping for the dof(s) "
                           f"{', '.join(miss)}; all six rigid-body modes are needed")
    return omega, am, bd, a_inf


def read_excitation(path: Path, rho: float, g: float, length: float, first_column: str):
    """(omega (W,), beta_deg (H,), X (W, H, 6) complex) SI, WAMIT axes and phase."""
    t = _table(path, 5, ".3")
    t = t[(t[:, 0] != 0.0) & (t[:, 0] != -1.0)]
    w_all = _omega(t[:, 0], first_column)
    omega = np.unique(w_all)
    beta = np.unique(t[:, 1])
    x = np.zeros((len(omega), len(beta), 6), dtype=complex)
    seen = np.zeros(6, dtype=bool)
    for row, w in zip(t, w_all, strict=True):
        i = _dof(row[2], path)
        if np.isfinite(row[5]) and np.isfinite(row[6]):
            val = row[5] + 1j * row[6]
        else:
            val = row[3] * np.exp(1j * np.radians(row[4]))
        k, h = int(np.searchsorted(omega, w)), int(np.searchsorted(beta, row[1]))
        x[k, h, i] = val * rho * g * length ** (2 + _rot(i))
        seen[i] = True
    if not np.all(seen):
        miss = [DOF_NAMES[i] for i in range(6) if not seen[i]]
        raise SeakeepError(f"WAMIT .3 file '{path}': no exciting force for the dof(s) "
                           f"{', '.join(miss)}")
    return omega, beta, x


def read_restoring(path: Path, rho: float, g: float, length: float) -> np.ndarray:
    """(6, 6) restoring, SI, WAMIT axes."""
    t = _table(path, 3, ".hst")
    c = np.zeros((6, 6))
    for row in t:
        i, j = _dof(row[0], path), _dof(row[1], path)
        c[i, j] = row[2] * rho * g * length ** (2 + _rot(i) + _rot(j))
    return c


def mass_matrix_from_toml(mass: dict, path: Path) -> np.ndarray:
    """6x6 mass matrix about the origin (body axes) from a [mass] table."""
    if "matrix" in mass:
        m = np.asarray(mass["matrix"], dtype=float)
        if m.shape != (6, 6):
            raise SeakeepError(f"WAMIT mass file '{path}': [mass] matrix must be 6x6")
        return m
    for key in ("mass", "cog"):
        if key not in mass:
            raise SeakeepError(f"WAMIT mass file '{path}': [mass] needs '{key}' (or 'matrix')")
    mval = float(mass["mass"])
    cog = np.asarray(mass["cog"], dtype=float)
    if "inertia" in mass:
        ig = np.asarray(mass["inertia"], dtype=float)
    elif "gyradius" in mass:
        ig = np.diag(mval * np.asarray(mass["gyradius"], dtype=float) ** 2)
    else:
        raise SeakeepError(f"WAMIT mass file '{path}': [mass] needs 'gyradius' or 'inertia'")
    if cog.shape != (3,) or ig.shape != (3, 3) or mval <= 0:
        raise SeakeepError(f"WAMIT mass file '{path}': [mass] mass > 0, cog (3), "
                           "gyradius (3) or inertia (3x3) expected")
    s = conventions.skew(cog)
    m = np.zeros((6, 6))
    m[:3, :3] = mval * np.eye(3)
    m[:3, 3:] = -mval * s
    m[3:, :3] = mval * s
    m[3:, 3:] = ig - mval * s @ s
    return m


def read_wamit(
    path,
    *,
    mass_file=None,
    mass_matrix: np.ndarray | None = None,
    restoring: np.ndarray | None = None,
    length_scale: float | None = None,
    rho: float | None = None,
    g: float | None = None,
    first_column: str | None = None,
    bow: str | None = None,
    name: str | None = None,
    symmetric: bool = True,
    irregular: str = "truncate",
    tail: bool = True,
) -> tuple[HydroDatabase, ImportReport]:
    """(HydroDatabase, ImportReport) from <stem>.1, .3, .hst and the mass TOML (see module).

    Keyword values override the TOML's [wamit] table; mass_matrix/restoring (body axes,
    about the origin, SI) replace the [mass] table / the .hst file.
    """
    p = Path(path)
    stem = p.with_suffix("")
    toml_path = Path(mass_file) if mass_file is not None else stem.with_suffix(".toml")
    conf: dict = {}
    if toml_path.is_file():
        try:
            conf = tomllib.loads(toml_path.read_text())
        except tomllib.TOMLDecodeError as exc:
            raise SeakeepError(f"WAMIT mass file '{toml_path}': {exc}") from exc
    elif mass_file is not None:
        raise SeakeepError(f"WAMIT mass file '{toml_path}': not found")
    wc = conf.get("wamit", {})
    length = float(length_scale if length_scale is not None else wc.get("length_scale", 1.0))
    rho_v = float(rho if rho is not None else wc.get("rho", 1025.0))
    g_v = float(g if g is not None else wc.get("g", 9.81))
    fc = first_column or wc.get("first_column", "period")
    bow_v = bow or wc.get("bow", "+x")
    if not (length > 0 and rho_v > 0 and g_v > 0):
        raise SeakeepError("WAMIT: length_scale, rho and g must be > 0")
    omega, am, bd, a_inf = read_radiation(stem.with_suffix(".1"), rho_v, length, fc)
    w3, beta, exc = read_excitation(stem.with_suffix(".3"), rho_v, g_v, length, fc)
    if len(w3) != len(omega) or not np.allclose(w3, omega, rtol=1e-6):
        raise SeakeepError(f"WAMIT: the .3 file's {len(w3)} frequencies differ from the .1 "
                           f"file's {len(omega)}; both must use the same periods")
    if restoring is None:
        c = conventions.matrix_to_body(read_restoring(stem.with_suffix(".hst"), rho_v, g_v,
                                                      length), bow_v)
    else:
        c = np.asarray(restoring, dtype=float)
    if mass_matrix is not None:
        m = np.asarray(mass_matrix, dtype=float)
    elif "mass" in conf:
        m = mass_matrix_from_toml(conf["mass"], toml_path)
    else:
        raise SeakeepError(f"WAMIT: no mass data: write '{toml_path}' with a [mass] table "
                           "(mass, cog, gyradius) or pass mass_matrix=")
    mu = conventions.heading_to_mu_deg(np.radians(beta), bow_v)
    db, report = assemble_database(
        name=name or wc.get("name", stem.name), rho=rho_v, g=g_v, omega=omega,
        added_mass=conventions.matrix_to_body(am, bow_v),
        damping=conventions.matrix_to_body(bd, bow_v), heading_deg=mu,
        excitation=conventions.force_to_body(exc, bow_v, "exp(+iwt)"), mass_matrix=m,
        restoring=c,
        added_mass_inf=None if a_inf is None else conventions.matrix_to_body(a_inf, bow_v),
        source=f"WAMIT {stem}.1/.3/.hst, ULEN {length} m, bow {bow_v}, first column {fc}",
        symmetric=symmetric, irregular=irregular, tail=tail)
    return db, report
