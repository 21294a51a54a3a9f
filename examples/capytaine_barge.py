"""A box barge from Capytaine to a seakeeping model (and optionally an FMU).

    .venv/bin/python examples/capytaine_barge.py [--out DIR] [--fmu]

1. Capytaine (pip install capytaine) solves a 20 x 8 x 2 m barge (68 hull panels, a lid
   against irregular frequencies) at zero speed, 0.2..2.5 rad/s, beam and bow-quartering
   seas, and saves it with capytaine.export_dataset (netCDF, complex split re/im).
2. seakeep_model.hydro_import.load_hydro reads it into a HydroDatabase (body axes x fwd,
   y stbd, z down; e^{+iwt}; mu = 180 head seas) and says what it did to the data.
3. build_model fits the radiation memory; the fit error per dof pair is printed.
4. The heave and roll RAOs of Capytaine, of the database (frequency domain) and of the fitted
   model are plotted to DIR/capytaine_barge_rao.png; with --fmu the FMU is built too.
Takes about 10 s (20 s with --fmu) on one core.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

S = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])  # Capytaine (z up, y port) -> body dofs


def solve_barge(path: Path, omega: np.ndarray, mu_deg: tuple[float, ...]):
    import capytaine as cpt
    import xarray as xr

    cpt.set_logging("ERROR")
    mesh = cpt.mesh_parallelepiped(size=(20.0, 8.0, 4.0), center=(0, 0, 0),
                                   resolution=(10, 4, 2), name="barge").immersed_part()
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=mesh.generate_lid(z=-0.2),
                            dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, -0.5), name="barge")
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=1025.0)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=1025.0)
    test = xr.Dataset(coords={"omega": np.concatenate([omega, [np.inf]]),
                              "wave_direction": -np.radians(mu_deg),  # beta = -mu (bow +x)
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                              "rho": [1025.0]})
    ds = cpt.BEMSolver().fill_dataset(test, body, progress_bar=False)
    cpt.export_dataset(str(path), ds)
    return ds


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=".", help="output directory")
    p.add_argument("--fmu", action="store_true", help="also build barge.fmu (FMI 2)")
    args = p.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import capytaine as cpt

    from seakeep_model.analysis.transfer import database_rao
    from seakeep_model.hydro_import import load_hydro_with_report
    from seakeep_model.strip.database import DOF_NAMES
    from seakeep_model.symbolic import ModelOptions, build_model

    omega = np.round(np.arange(0.2, 2.51, 0.1), 6)
    mus = (90.0, 135.0)
    nc = out / "capytaine_barge.nc"
    ds = solve_barge(nc, omega, mus)
    db, report = load_hydro_with_report(nc)
    print(f"imported {nc}: {len(db.omega_e)} radiation frequencies, headings "
          f"{db.heading_deg.tolist()} deg\n  {report.text()}")
    model = build_model(db, ModelOptions(fit_max_order=6))
    print(f"radiation fit: {model.radiation.n_states} states")
    print("  pair          order  error(weighted)  error(plain)  passive (diagonals)")
    for f in model.info["radiation"]["pairs"]:
        passive = "yes" if f["min_real_normalised"] >= -1e-9 else "NO"
        print(f"  {DOF_NAMES[f['i']]:>6}-{DOF_NAMES[f['j']]:<6} {f['order']:5d} "
              f"{f['error']:15.3f} {f['error_plain']:13.3f}  "
              f"{passive if f['i'] == f['j'] else '-'}")

    fin = ds.sel(omega=ds.omega[np.isfinite(ds.omega)])
    rao_c = cpt.post_pro.rao(fin)
    rad = model.radiation
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    for col, mu in enumerate(mus):
        ref = np.conj(rao_c.sel(wave_direction=-np.radians(mu), method="nearest")
                      .transpose("omega", "radiating_dof").values) * S
        x_db, _ = database_rao(db, db.omega, mu, 0.0)
        h = list(db.heading_deg).index(mu)
        x_fit = np.array([np.linalg.solve(
            -(w**2) * (db.mass_matrix + rad.a_inf) + 1j * w * rad.kernel(np.array([w]))[0]
            + db.restoring, db.excitation[0, h, k]) for k, w in enumerate(db.omega)])
        for row, (j, unit) in enumerate(((2, "m/m"), (3, "rad/m"))):
            ax = axes[row, col]
            ax.plot(fin.omega, np.abs(ref[:, j]), "k-", label="Capytaine post_pro.rao")
            ax.plot(db.omega, np.abs(x_db[:, j]), "o", mfc="none", label="database (FD)")
            ax.plot(db.omega, np.abs(x_fit[:, j]), "x", label="fitted time-domain model")
            ax.set_title(f"{DOF_NAMES[j]}, mu = {mu:g} deg")
            ax.set_ylabel(f"|RAO| ({unit})")
            ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("omega (rad/s)")
    axes[0, 0].legend(fontsize=8)
    fig.tight_layout()
    png = out / "capytaine_barge_rao.png"
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")
    if args.fmu:
        from build_fmu import build_fmu

        print(f"wrote {build_fmu(model, out / 'barge.fmu', 2)}")


if __name__ == "__main__":
    main()
