"""The FMU build's optimisation options per source file (build_fmu.build.optimisation_flags)."""

from __future__ import annotations

import shutil

import pytest

from build_fmu.build import GENERATED_SOURCE, LARGE_SOURCE, _is_gcc, optimisation_flags


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
def test_generated_code_is_vectorised_behind_overlap_checks_with_gcc(tmp_path):
    """CasADi's file gets -O2 and, with GCC, -fvect-cost-model=dynamic (its row copies are
    vectorised: ~3 % of the nonlinear benchmark); a hand-written file only -O2; a generated
    file over LARGE_SOURCE bytes -O1 (an unrolled model: 3x faster to compile)."""
    cc = shutil.which("gcc")
    assert _is_gcc(cc)
    gen, own, big = tmp_path / GENERATED_SOURCE, tmp_path / "sk_instance.c", tmp_path / "big"
    gen.write_text("int f(void) { return 0; }\n")
    own.write_text("int g(void) { return 0; }\n")
    big.mkdir()
    with open(big / GENERATED_SOURCE, "wb") as fh:
        fh.truncate(LARGE_SOURCE + 1)          # sparse: the size is what counts
    assert optimisation_flags(gen, cc) == ["-O2", "-fvect-cost-model=dynamic"]
    assert optimisation_flags(own, cc) == ["-O2"]
    assert optimisation_flags(big / GENERATED_SOURCE, cc) == ["-O1",
                                                              "-fvect-cost-model=dynamic"]


def test_a_compiler_that_is_not_gcc_gets_only_the_level(tmp_path):
    """Other compilers (clang rejects GCC's cost-model option) get the optimisation level
    alone: `true -v` prints no "gcc version"."""
    gen = tmp_path / GENERATED_SOURCE
    gen.write_text("int f(void) { return 0; }\n")
    true = shutil.which("true")
    assert not _is_gcc(true)
    assert optimisation_flags(gen, true) == ["-O2"]
