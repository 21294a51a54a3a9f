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
