"""Operability sweeps on a real Dask cluster give the serial results bit for bit.

A LocalCluster of two worker processes is used by address (`scheduler="tcp://..."`, as
`--scheduler` does), and the "local" path (the CLI default, which starts its own
LocalCluster of two workers) is run once too. Arrays are compared with array_equal: the
cells run the same function on the same (pickled) inputs wherever they run, so any
difference is a bug.
The sweep is small (2 speeds x 3 headings x 3 Tp) to keep this quick.
"""

from __future__ import annotations

import logging

import numpy as np
import pytest

from seakeep_model.operability import load_criteria, loads_scatter, run_operability

distributed = pytest.importorskip("distributed")

SEA = """
[scatter]
name = "small"
source = "tests"
spectrum = "ittc"
hs = [1.0, 2.5, 4.0]
tp = [7.0, 9.0, 12.0]
occurrence = [[3, 5, 1], [1, 6, 4], [0, 2, 3]]
"""
KW = {"speeds": [0.0, 5.0], "headings_deg": [90.0, 150.0, 180.0],
      "omega": np.linspace(0.25, 2.5, 40)}
ARRAYS = ("hs_limit_by_criterion", "unit_value", "limiting_hs", "governing", "operable",
          "operability", "operability_by_criterion", "operability_by_speed")


@pytest.fixture(scope="module")
def inputs():
    return loads_scatter(SEA), load_criteria("nordforsk_1987_merchant")


@pytest.fixture(scope="module")
def prepared(inputs):
    from seakeep_model.operability.sweep import prepare

    return prepare("wigley", *inputs, KW["speeds"], KW["headings_deg"], KW["omega"])


@pytest.fixture(scope="module")
def serial(inputs, prepared):
    from seakeep_model.operability.sweep import assemble, run_cells_serial

    hull, speeds, headings, omega, offsets, weights, resolved, spectra, model = prepared
    cells = run_cells_serial(model, omega, speeds, headings, offsets, weights, resolved,
                             spectra)
    return assemble(hull, *inputs, resolved, speeds, headings, omega, cells, {})


@pytest.fixture(scope="module")
def cluster():
    c = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                 dashboard_address=":0", silence_logs=logging.ERROR)
    yield c
    c.close()


def _assert_identical(a, b):
    for name in ARRAYS:
        x, y = getattr(a, name), getattr(b, name)
        assert x.shape == y.shape, name
        assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), name


def test_existing_cluster_by_address_is_bit_identical(inputs, serial, cluster):
    res = run_operability("wigley", *inputs, scheduler=cluster.scheduler_address, **KW)
    assert res.info["workers"] == 2
    _assert_identical(serial, res)
    op = serial.operability
    assert np.any((op > 0) & (op < 100))           # a sweep with something to compare


def test_two_sweeps_on_one_client(prepared, serial, cluster):
    """A client reused for a second sweep of the same model (same data scattered again)
    gives the same cells (a regression: hashed scatter keys made the second sweep lose its
    dependencies)."""
    from seakeep_model.operability.sweep import run_cells_dask

    hull, speeds, headings, omega, offsets, weights, resolved, spectra, model = prepared
    args = (model, omega, speeds, headings, offsets, weights, resolved, spectra)
    with distributed.Client(cluster) as client:
        first = run_cells_dask(client, *args)
        second = run_cells_dask(client, *args)
    k = 0
    for a, b in zip(first, second, strict=True):
        assert np.array_equal(a.hs_limit, b.hs_limit)
        i, j = a.speed_index, a.heading_index
        assert np.array_equal(a.hs_limit, serial.hs_limit_by_criterion[i, j])
        k += 1
    assert k == len(speeds) * len(headings)


def test_local_cluster_is_bit_identical(inputs, serial):
    res = run_operability("wigley", *inputs, scheduler="local", workers=2, **KW)
    assert res.info["scheduler"] == "dask local cluster" and res.info["workers"] == 2
    _assert_identical(serial, res)


def test_unreachable_scheduler_is_a_clear_error(inputs):
    from seakeep_model.errors import SeakeepError

    with pytest.raises(SeakeepError, match="scheduler"):
        run_operability("wigley", *inputs, scheduler="not-an-address", **KW)
