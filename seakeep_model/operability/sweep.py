"""Operability sweeps over speed x heading x scatter diagram, serial or on Dask.

    from seakeep_model.operability import run_operability, load_criteria, load_scatter
    res = run_operability("wigley", load_scatter("north_atlantic_illustrative"),
                          load_criteria("nordforsk_1987_merchant"),
                          speeds=[0, 5], headings_deg=range(0, 181, 15),
                          scheduler="local", workers=2)
    res.operability            # (S, H) % of the time within all criteria

The sweep is split into cells, one per (speed, heading) (cell.evaluate_cell); each solves
its RAOs once and returns the limiting Hs of every criterion at every Tp. The StripModel
(section hydrodynamics) is built once, on the calling side, on a frequency range covering
every encounter frequency of the sweep, and shipped to the cells, so a cell's numbers do
not depend on where it runs. `scheduler`:
    "serial"         the cells in this process, in order;
    "local"          a dask.distributed.LocalCluster of `workers` processes (1 thread each),
                     started and closed here;
    "tcp://host:port" (any scheduler address) an existing Dask cluster;
    a distributed.Client.
Serial and Dask runs execute the same function on the same inputs, so the results are
bit-identical (tests/test_operability_dask.py compares the arrays exactly).
Assembly (`assemble`, always on the calling side): the limiting Hs per Tp is the minimum
over the criteria; a sea state (Hs_i, Tp_j) is operable when Hs_i <= that minimum (Hs is
the class's representative value in the scatter table); the operability is the occurrence
-weighted share of operable sea states, in %.
"""

from __future__ import annotations

import math
import os
import sys
import time
from collections.abc import Callable, Sequence

import numpy as np

from seakeep_model.errors import SeakeepError
from seakeep_model.operability.cell import CellResult, evaluate_cell
from seakeep_model.operability.criteria import CriteriaSet, resolve
from seakeep_model.operability.result import OperabilityResult
from seakeep_model.operability.scatter import ScatterDiagram

SPREAD_DIRECTIONS = 37  #: cos-2s quadrature points over the full circle (10 deg steps)


def spreading_quadrature(spreading: float, n: int = SPREAD_DIRECTIONS
                         ) -> tuple[np.ndarray, np.ndarray]:
    """(offsets_deg (D,), weights (D,) summing to 1) of the sea's directions about the mean:
    [0], [1] for a long-crested sea; a trapezoidal cos-2s rule over (-180, 180] otherwise."""
    if spreading == 0:
        return np.array([0.0]), np.array([1.0])
    from seakeep_model.waves.spreading import cos2s

    d = np.linspace(-180.0, 180.0, n)[1:]          # -180 and 180 are the same direction
    w = cos2s(np.deg2rad(d), spreading)
    return d, w / w.sum()


def default_omega(scatter: ScatterDiagram, n: int = 80) -> np.ndarray:
    """Wave frequencies (rad/s) for the sweep: n values, linear, from 0.5 wp of the longest
    Tp to 3.5 wp of the shortest (>= 99 % of every JONSWAP/ITTC sea's m0 and most of the
    acceleration spectrum: the w^-5 tail beyond 3.5 wp holds < 0.3 % of m0)."""
    lo = 0.5 * 2 * math.pi / float(scatter.tp.max())
    hi = 3.5 * 2 * math.pi / float(scatter.tp.min())
    return np.linspace(lo, hi, n)


def _grid(values, name: str, lo: float | None = None) -> np.ndarray:
    try:
        arr = np.atleast_1d(np.asarray(list(values) if not np.isscalar(values) else values,
                                       dtype=float))
    except (TypeError, ValueError):
        raise SeakeepError(f"{name}: expected numbers, got {values!r}") from None
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr)):
        raise SeakeepError(f"{name}: expected a non-empty list of finite numbers")
    if lo is not None and np.any(arr < lo):
        raise SeakeepError(f"{name}: values must be >= {lo:g}, got {arr.min():g}")
    if len(np.unique(arr)) != len(arr):
        raise SeakeepError(f"{name}: repeated values {arr.tolist()}")
    return arr


def stderr_progress(prefix: str = "operability") -> Callable[[int, int, float], None]:
    """A progress callback printing `prefix: done/total cells (pct %), t s, ~eta s left` to
    stderr about every 10 % (and at the end)."""
    state = {"last": -1}

    def report(done: int, total: int, elapsed: float) -> None:
        step = int(10 * done / total)
        if step == state["last"] and done != total:
            return
        state["last"] = step
        eta = elapsed / done * (total - done) if done else float("nan")
        print(f"{prefix}: {done}/{total} cells ({100 * done / total:.0f} %), "
              f"{elapsed:.1f} s, ~{eta:.0f} s left", file=sys.stderr, flush=True)

    return report


def prepare(hull, scatter: ScatterDiagram, criteria: CriteriaSet, speeds=None,
            headings_deg=None, omega=None, method: str = "stf"):
    """Everything the cells need: (hull, speeds, headings, omega, offsets, weights,
    resolved criteria, unit spectra (T, W), StripModel)."""
    from seakeep_model.hull import load_hull
    from seakeep_model.strip.build import (
        _table_model,  # the encounter-range logic of rao_table, reused as is
        default_grids,
    )

    hull = load_hull(hull) if isinstance(hull, (str, os.PathLike)) else hull
    d = default_grids(hull)
    speeds = d["speed"] if speeds is None else _grid(speeds, "speeds (m/s)", lo=0.0)
    headings = np.arange(0.0, 181.0, 15.0) if headings_deg is None else _grid(
        headings_deg, "headings (deg)")
    omega = default_omega(scatter) if omega is None else _grid(omega, "omega (rad/s)", 1e-9)
    offsets, weights = spreading_quadrature(scatter.spreading)
    resolved = resolve(criteria, hull)
    spectra = scatter.unit_spectra(omega)
    all_dirs = (headings[:, None] + offsets[None, :]).ravel()
    model = _table_model(hull, omega, all_dirs, speeds, None, method, "auto", "hull")
    return hull, speeds, headings, omega, offsets, weights, resolved, spectra, model


def _cells(speeds: np.ndarray, headings: np.ndarray) -> list[tuple[int, int]]:
    return [(i, j) for i in range(len(speeds)) for j in range(len(headings))]


def run_cells_serial(model, omega, speeds, headings, offsets, weights, resolved, spectra,
                     progress=None) -> list[CellResult]:
    """Every cell in this process, in order."""
    cells = _cells(speeds, headings)
    out = []
    t0 = time.perf_counter()
    for n, (i, j) in enumerate(cells, start=1):
        out.append(evaluate_cell(model, omega, float(speeds[i]), float(headings[j]), offsets,
                                 weights, resolved, spectra, i, j))
        if progress:
            progress(n, len(cells), time.perf_counter() - t0)
    return out


def run_cells_dask(client, model, omega, speeds, headings, offsets, weights, resolved,
                   spectra, progress=None) -> list[CellResult]:
    """Every cell as a Dask task on `client`; results returned in cell order."""
    from distributed import as_completed

    cells = _cells(speeds, headings)
    t0 = time.perf_counter()
    # hash=False: fresh keys, so a second sweep on the same client never refers to data that
    # the first one's futures are releasing ("lost dependencies")
    model_f, spectra_f, omega_f = client.scatter([model, spectra, omega], broadcast=True,
                                                 hash=False)
    futures = [client.submit(evaluate_cell, model_f, omega_f, float(speeds[i]),
                             float(headings[j]), offsets, weights, resolved, spectra_f, i, j,
                             pure=False) for i, j in cells]
    for n, _ in enumerate(as_completed(futures), start=1):
        if progress:
            progress(n, len(cells), time.perf_counter() - t0)
    return client.gather(futures)


def local_cluster_client(n_workers: int, local_cluster=None, client=None):
    """(Client, LocalCluster) of `n_workers` processes, 1 thread each, no dashboard port
    clash, and without the workers' statistical profiler (it samples the compute thread's
    stack every 10 ms under the GIL; on a loaded machine that slowed cells 2-3x)."""
    import logging

    import dask

    if local_cluster is None:
        from distributed import Client as client
        from distributed import LocalCluster as local_cluster
    with dask.config.set({"distributed.worker.profile.enabled": False}):
        cluster = local_cluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                dashboard_address=":0", silence_logs=logging.ERROR)
    return client(cluster), cluster


def open_client(scheduler, workers: int | None):
    """(client, cluster or None) for "local" (a LocalCluster of `workers` processes) or a
    scheduler address; the caller closes both."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - a declared dependency
        raise SeakeepError("Dask sweeps need dask[distributed] (pip install "
                           "'dask[distributed]')") from None

    if scheduler == "local":
        n = workers or os.cpu_count() or 1
        if n < 1:
            raise SeakeepError(f"--workers {n}: need at least 1 worker")
        return local_cluster_client(n, LocalCluster, Client)
    if not isinstance(scheduler, str) or "://" not in scheduler:
        raise SeakeepError(f"scheduler {scheduler!r}: expected 'serial', 'local' or an address "
                           "such as tcp://127.0.0.1:8786")
    try:
        return Client(scheduler, timeout=10), None
    except (OSError, TimeoutError) as exc:
        raise SeakeepError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None


def run_operability(hull, scatter: ScatterDiagram, criteria: CriteriaSet,
                    speeds: Sequence[float] | None = None,
                    headings_deg: Sequence[float] | None = None, omega=None,
                    method: str = "stf", scheduler="serial", workers: int | None = None,
                    progress: Callable[[int, int, float], None] | None = None
                    ) -> OperabilityResult:
    """Operability of `hull` in the `scatter` sea under `criteria` (see the module doc).

    speeds m/s (default: the hull's sweep speeds), headings_deg mu (default 0..180 by 15),
    omega rad/s (default `default_omega`); method "stf" or "osm"; progress(done, total, s).
    """
    t0 = time.perf_counter()
    hull, speeds, headings, omega, offsets, weights, resolved, spectra, model = prepare(
        hull, scatter, criteria, speeds, headings_deg, omega, method)
    t_model = time.perf_counter() - t0
    n_workers = 1
    if isinstance(scheduler, str) and scheduler == "serial":
        cells = run_cells_serial(model, omega, speeds, headings, offsets, weights, resolved,
                                 spectra, progress)
        where = "serial"
    elif hasattr(scheduler, "submit"):            # a distributed.Client
        cells = run_cells_dask(scheduler, model, omega, speeds, headings, offsets, weights,
                               resolved, spectra, progress)
        where = f"dask client {scheduler.scheduler.address}"
        n_workers = len(scheduler.scheduler_info().get("workers", {}))
    else:
        client, cluster = open_client(scheduler, workers)
        try:
            n_workers = len(client.scheduler_info().get("workers", {}))
            cells = run_cells_dask(client, model, omega, speeds, headings, offsets, weights,
                                   resolved, spectra, progress)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        where = "dask local cluster" if scheduler == "local" else f"dask {scheduler}"
    timing = {"model_s": t_model, "total_s": time.perf_counter() - t0}
    return assemble(hull, scatter, criteria, resolved, speeds, headings, omega, cells,
                    {"scheduler": where, "workers": n_workers, "method": method, **timing})


def heading_weights(headings: np.ndarray) -> np.ndarray:
    """Share of each heading in a uniform heading distribution (sum 1): its Voronoi cell on
    the circle, headings within [0, 180] standing for their mirror images (symmetric ship);
    headings 0, 15, ..., 180 give 7.5/180 at the ends and 15/180 between."""
    h = np.asarray(headings, dtype=float)
    if np.all((h >= 0) & (h <= 180)):
        order = np.argsort(h)
        s = h[order]
        edges = np.concatenate([[0.0], 0.5 * (s[1:] + s[:-1]), [180.0]])
        w = np.empty_like(s)
        w[order] = np.diff(edges)
    else:
        s = np.mod(h, 360.0)
        order = np.argsort(s)
        t = s[order]
        gaps = np.diff(np.concatenate([t, [t[0] + 360.0]]))
        w = np.empty_like(t)
        w[order] = 0.5 * (gaps + np.roll(gaps, 1))
    if w.sum() <= 0:
        return np.full(len(h), 1.0 / len(h))
    return w / w.sum()


def assemble(hull, scatter: ScatterDiagram, criteria: CriteriaSet, resolved, speeds, headings,
             omega, cells: list[CellResult], info: dict) -> OperabilityResult:
    """The OperabilityResult from the cells (any order)."""
    ns, nh, nc, nt = len(speeds), len(headings), len(resolved), len(scatter.tp)
    hs_lim = np.full((ns, nh, nc, nt), np.nan)
    unit = np.full_like(hs_lim, np.nan)
    for c in cells:
        hs_lim[c.speed_index, c.heading_index] = c.hs_limit
        unit[c.speed_index, c.heading_index] = c.unit_value
    if np.isnan(hs_lim).any():
        raise SeakeepError("operability sweep: some cells returned no result")
    limiting = hs_lim.min(axis=2)                                           # (S, H, T)
    governing = hs_lim.argmin(axis=2)
    hs = scatter.hs
    p = scatter.probability
    operable = hs[None, None, :, None] <= limiting[:, :, None, :]           # (S, H, Hs, T)
    operability = 100.0 * np.einsum("shit,it->sh", operable, p)
    ok_c = hs[None, None, None, :, None] <= hs_lim[:, :, :, None, :]        # (S,H,C,Hs,T)
    by_crit = 100.0 * np.einsum("shcit,it->shc", ok_c, p)
    hw = heading_weights(headings)
    return OperabilityResult(
        hull=hull.name, length=float(hull.length), scatter=scatter, criteria=criteria,
        resolved=tuple(resolved), speeds=np.asarray(speeds), headings=np.asarray(headings),
        omega=np.asarray(omega), hs_limit_by_criterion=hs_lim, unit_value=unit,
        limiting_hs=limiting, governing=governing, operable=operable,
        operability=operability, operability_by_criterion=by_crit,
        operability_by_speed=operability @ hw, heading_weights=hw, info=dict(info))
