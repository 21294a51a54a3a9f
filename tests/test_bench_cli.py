"""`seakeep bench`: discovery of bench/bench_*.py, the run(quick) contract, and the report
(bench.json, bench.md ratio table with goals) -- on fake benchmarks, so it takes < 1 s."""

from __future__ import annotations

import inspect
import json
import textwrap

from seakeep_model.cli import main
from seakeep_model.cli.cmd_bench import BENCH_DIR, discover, load, markdown

FAKE = '''
def run(quick):
    return {"name": "fake", "quick_seen": quick,
            "ratios": {"C driver, x real time": 25000.0, "scipy Radau / C driver": 50.0,
                       "FMPy / C driver": 3.25},
            "goals": {"C driver, x real time": 20000.0, "scipy Radau / C driver": 100.0},
            "notes": ["scipy timed over 600 s, scaled"]}
'''
BROKEN = '''
def run(quick):
    raise RuntimeError("boom")
'''


def test_report_table_goals_and_failures(tmp_path, capsys):
    bench = tmp_path / "bench"
    bench.mkdir()
    (bench / "bench_fake.py").write_text(textwrap.dedent(FAKE))
    (bench / "bench_broken.py").write_text(textwrap.dedent(BROKEN))
    out = tmp_path / "out"
    rc = main(["bench", "--quick", "--bench-dir", str(bench), "--out", str(out)])
    assert rc == 1                                   # one benchmark failed
    md = (out / "bench.md").read_text()
    rows = [line for line in md.splitlines() if line.startswith("| fake")]
    assert rows == [
        "| fake | C driver, x real time | 25,000 | >= 20,000 | yes |",
        "| fake | scipy Radau / C driver | 50 | >= 100 | **no** |",
        "| fake | FMPy / C driver | 3.25 |  |  |",
    ]
    assert "| broken | FAILED: RuntimeError: boom |" in md
    assert "cores; Python" in md and "(quick smoke run)" in md
    assert "- fake: scipy timed over 600 s, scaled" in md
    data = json.loads((out / "bench.json").read_text())
    assert data["quick"] is True and data["results"]["fake"]["quick_seen"] is True
    assert data["results"]["fake"]["ratios"]["FMPy / C driver"] == 3.25
    assert data["errors"] == {"broken": "RuntimeError: boom"}
    assert data["machine"]["cores"] >= 1 and data["machine"]["cpu"]
    assert capsys.readouterr().out == md             # the table is also printed


def test_only_selects_and_unknown_names_are_refused(tmp_path, capsys):
    bench = tmp_path / "bench"
    bench.mkdir()
    (bench / "bench_fake.py").write_text(textwrap.dedent(FAKE))
    (bench / "bench_broken.py").write_text(textwrap.dedent(BROKEN))
    assert main(["bench", "--bench-dir", str(bench), "--out", str(tmp_path), "--only",
                 "fake"]) == 0
    data = json.loads((tmp_path / "bench.json").read_text())
    assert list(data["results"]) == ["fake"] and data["quick"] is False
    assert main(["bench", "--bench-dir", str(bench), "--only", "nope"]) == 2
    assert "nope" in capsys.readouterr().err


def test_markdown_formats_large_and_small_values():
    info = {"cpu": "X", "cores": 2, "python": "3", "numpy": "2", "date": "d"}
    md = markdown({"b": {"ratios": {"r": 1234567.8, "s": 0.012345}}}, {}, info, False)
    assert "| b | r | 1,234,568 |  |  |" in md and "| b | s | 0.0123 |  |  |" in md


def test_every_shipped_benchmark_has_run_quick():
    found = discover(BENCH_DIR)
    assert {"fmu", "strip"} <= set(found)
    for name, path in found.items():
        params = inspect.signature(load(path).run).parameters
        assert "quick" in params, name
