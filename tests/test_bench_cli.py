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
NO_QUICK = '''
def run(calls=10):
    return {"calls": calls}
'''


def test_report_table_goals_and_failures(tmp_path, capsys):
    bench = tmp_path / "bench"
    bench.mkdir()
    (bench / "bench_fake.py").write_text(textwrap.dedent(FAKE))
    (bench / "bench_broken.py").write_text(textwrap.dedent(BROKEN))
    (bench / "bench_slow.py").write_text(textwrap.dedent(NO_QUICK))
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
    assert "| slow | skipped: its run() has no quick mode |" in md   # no quick mode
    assert "cores; Python" in md and "(quick smoke run)" in md
    assert "- fake: scipy timed over 600 s, scaled" in md
    data = json.loads((out / "bench.json").read_text())
    assert data["quick"] is True and data["results"]["fake"]["quick_seen"] is True
    assert data["results"]["fake"]["ratios"]["FMPy / C driver"] == 3.25
    assert data["errors"] == {"broken": "RuntimeError: boom"}
    assert "slow" in data["skipped"] and "slow" not in data["results"]
    assert data["machine"]["cores"] >= 1 and data["machine"]["cpu"]
    assert capsys.readouterr().out == md             # the table is also printed


def test_only_selects_and_unknown_names_are_refused(tmp_path, capsys):
    bench = tmp_path / "bench"
    bench.mkdir()
    (bench / "bench_fake.py").write_text(textwrap.dedent(FAKE))
    (bench / "bench_broken.py").write_text(textwrap.dedent(BROKEN))
    (bench / "bench_slow.py").write_text(textwrap.dedent(NO_QUICK))
    assert main(["bench", "--bench-dir", str(bench), "--out", str(tmp_path), "--only",
                 "fake", "slow"]) == 0
    data = json.loads((tmp_path / "bench.json").read_text())
    assert list(data["results"]) == ["fake", "slow"] and data["quick"] is False
    assert data["results"]["slow"] == {"calls": 10}      # run() without arguments
    assert "| slow | (no ratios: see bench.json) |" in (tmp_path / "bench.md").read_text()
    assert main(["bench", "--bench-dir", str(bench), "--only", "nope"]) == 2
    assert "nope" in capsys.readouterr().err


def test_markdown_formats_large_and_small_values():
    info = {"cpu": "X", "cores": 2, "python": "3", "numpy": "2", "date": "d"}
    md = markdown({"b": {"ratios": {"r": 1234567.8, "s": 0.012345}}}, {}, info, False)
    assert "| b | r | 1,234,568 |  |  |" in md and "| b | s | 0.0123 |  |  |" in md


def test_shipped_benchmarks_have_run_quick():
    found = discover(BENCH_DIR)
    for name in ("fmu", "strip", "operability"):
        params = inspect.signature(load(found[name]).run).parameters
        assert "quick" in params, name
