"""`seakeep build`: user mistakes give one clear line and exit code 2 (the full build of a
strip-theory hull takes ~20 s and is exercised by `seakeep demo` and the bench, not here)."""

from __future__ import annotations

from seakeep_model.cli import main


def test_unknown_hull_is_a_clear_error(capsys, tmp_path):
    rc = main(["build", "no_such_hull_xyz", "-o", str(tmp_path / "s.fmu"), "-q"])
    err = capsys.readouterr().err
    assert rc == 2 and "no_such_hull_xyz" in err and "Traceback" not in err


def test_output_must_be_an_fmu(capsys, tmp_path):
    rc = main(["build", "wigley", "-o", str(tmp_path / "ship.zip"), "-q"])
    err = capsys.readouterr().err
    assert rc == 2 and ".fmu" in err


def test_bad_max_step(capsys, tmp_path):
    rc = main(["build", "wigley", "-o", str(tmp_path / "s.fmu"), "--max-step", "0", "-q"])
    assert rc == 2 and "--max-step" in capsys.readouterr().err


def test_sea_basis_only_for_the_nonlinear_models(capsys, tmp_path):
    """--sea-basis names the nonlinear models' station sea: with the linear model it is a
    clear error before any work, and out of range it is the model's own error."""
    rc = main(["build", "wigley", "-o", str(tmp_path / "s.fmu"), "--sea-basis", "3", "-q"])
    assert rc != 0
    assert "--sea-basis 3" in capsys.readouterr().err
    rc = main(["build", "wigley", "-o", str(tmp_path / "s.fmu"), "--model", "nonlinear",
               "--sea-basis", "17", "-q"])
    assert rc != 0
    assert "wave_basis = 17" in capsys.readouterr().err
    assert not (tmp_path / "s.fmu").exists()


def test_sea_basis_zero_is_the_regular_wave_model():
    """sea_basis 0: no internal station inputs (the 7 regular-wave, speed and force
    inputs), the same equations as the default model without a sea: its ODE equals the
    default model's at the same state and regular wave with the sea inputs at zero (to
    rounding, 1e-12 of the largest rate)."""
    import numpy as np

    from build_fmu.hull import model_from_hull

    bare = model_from_hull("wigley", kind="nonlinear", sea_basis=0)
    full = model_from_hull("wigley", kind="nonlinear")
    assert bare.nu == 7 and full.nu > 7
    assert not any(v.name.startswith("wave.station.") for v in bare.inputs)
    x = np.array([0.4, 0.02, 0.05, 0.3, -0.01, 0.02, 0.5])
    u_b = bare.defaults("inputs")
    u_f = full.defaults("inputs")
    for u, m in ((u_b, bare), (u_f, full)):
        u[m.index("inputs", "wave.amplitude")] = 1.5
        u[m.index("inputs", "wave.omega")] = 0.6
    f_b = np.asarray(bare.ode(x, u_b, bare.defaults("parameters"))).ravel()
    f_f = np.asarray(full.ode(x, u_f, full.defaults("parameters"))).ravel()
    assert np.max(np.abs(f_b - f_f)) < 1e-12 * np.max(np.abs(f_f))
