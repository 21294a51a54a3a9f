"""`seakeep bench [--quick] [--out DIR] [--only NAME ...]`: run the benchmarks of bench/.

Every `bench/bench_<name>.py` of the source checkout defines `run(quick: bool) -> dict`; the
dict has `ratios` ({label: number}) and may have `goals` ({label: minimum}, for labels of
`ratios`) and `notes` (list of str).  A bench whose run() takes no `quick` is run without
arguments, and skipped under --quick (said so in the report); a result without `ratios` is
kept in bench.json and noted in bench.md.  This command runs each (or those named by
--only), then writes DIR/bench.json (machine, date, every result in full, errors) and
DIR/bench.md (the machine, then one Markdown table of every ratio with its goal and whether
it is met).  A benchmark that fails is reported (stderr, bench.json, bench.md) and the exit
code is 1; the others still run.  --quick: short smoke runs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

NAME = "bench"
HELP = "run the benchmarks in bench/ and write bench.json and bench.md (ratios, machine)"

BENCH_DIR = Path(__file__).resolve().parents[2] / "bench"


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--quick", action="store_true", help="short smoke runs")
    parser.add_argument("--out", default=".", metavar="DIR",
                        help="directory for bench.json and bench.md (default: .)")
    parser.add_argument("--only", nargs="+", default=None, metavar="NAME",
                        help="run only these benchmarks (bench_NAME.py), e.g. --only fmu")
    parser.add_argument("--bench-dir", default=None, metavar="DIR",
                        help="directory of the bench_*.py files (default: the checkout's bench/)")


def discover(directory: Path) -> dict[str, Path]:
    """{name: path} of directory/bench_<name>.py, sorted by name."""
    return {p.stem.removeprefix("bench_"): p for p in sorted(directory.glob("bench_*.py"))}


def load(path: Path):
    """Import a bench file as a module (bench/ is not a package)."""
    import importlib.util

    from seakeep_model.errors import SeakeepError

    spec = importlib.util.spec_from_file_location(f"seakeep_bench_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    if not callable(getattr(module, "run", None)):
        raise SeakeepError(f"benchmark {path}: no function run(quick) -> dict")
    return module


def machine() -> dict:
    """CPU model (/proc/cpuinfo), cores, Python and numpy versions, UTC date."""
    import datetime
    import os
    import platform

    import numpy as np

    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "numpy": np.__version__, "platform": platform.platform(),
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}


def _number(v) -> str:
    if not isinstance(v, int | float):
        return str(v)
    v = float(v)
    if v != v:
        return "nan"
    return f"{v:,.0f}" if abs(v) >= 100 else f"{v:.3g}"


def markdown(results: dict[str, dict], errors: dict[str, str], info: dict,
             quick: bool, skipped: dict[str, str] | None = None) -> str:
    """bench.md: the machine, then | benchmark | ratio | value | goal | met | rows."""
    lines = ["# seakeep benchmarks" + (" (quick smoke run)" if quick else ""), "",
             f"Machine: {info['cpu']}, {info['cores']} cores; Python {info['python']}, "
             f"numpy {info['numpy']}; {info['date']}.", "",
             "| benchmark | ratio | value | goal | met |", "|---|---|---:|---:|---|"]
    for name, res in results.items():
        goals = res.get("goals", {})
        for label, value in res.get("ratios", {}).items():
            goal = goals.get(label)
            met = "" if goal is None else ("yes" if value >= goal else "**no**")
            lines.append(f"| {name} | {label} | {_number(value)} | "
                         f"{'' if goal is None else '>= ' + _number(goal)} | {met} |")
    for name, res in results.items():
        if not res.get("ratios"):
            lines.append(f"| {name} | (no ratios: see bench.json) |  |  |  |")
    for name, msg in (skipped or {}).items():
        lines.append(f"| {name} | skipped: {msg} |  |  |  |")
    for name, msg in errors.items():
        lines.append(f"| {name} | FAILED: {msg} |  |  |  |")
    notes = [(n, note) for n, r in results.items() for note in r.get("notes", [])]
    if notes:
        lines += ["", "Notes:", ""] + [f"- {n}: {note}" for n, note in notes]
    return "\n".join(lines) + "\n"


def write_report(out: Path, results: dict[str, dict], errors: dict[str, str], quick: bool,
                 info: dict | None = None,
                 skipped: dict[str, str] | None = None) -> tuple[Path, Path]:
    """Write out/bench.json and out/bench.md; returns their paths."""
    import json

    from seakeep_model.cli.output import dumps_json

    info = info or machine()
    out.mkdir(parents=True, exist_ok=True)
    js, md = out / "bench.json", out / "bench.md"
    payload = {"machine": info, "quick": quick, "results": results, "errors": errors,
               "skipped": skipped or {}}
    try:
        text = dumps_json(payload)
    except (TypeError, ValueError):   # a result with objects or infinities: keep going
        text = json.dumps(payload, indent=2, default=str)
    js.write_text(text if text.endswith("\n") else text + "\n")
    md.write_text(markdown(results, errors, info, quick, skipped))
    return js, md


def run(args: argparse.Namespace) -> int:
    import inspect
    import time
    import traceback

    from seakeep_model.errors import SeakeepError

    directory = Path(args.bench_dir) if args.bench_dir else BENCH_DIR
    found = discover(directory)
    if not found:
        raise SeakeepError(f"no bench_*.py in {directory} (benchmarks live in the source "
                           "checkout's bench/; use --bench-dir)")
    names = args.only or list(found)
    unknown = [n for n in names if n not in found]
    if unknown:
        raise SeakeepError(f"--only {' '.join(unknown)}: unknown benchmark(s); there are "
                           f"{', '.join(found)}")
    results: dict[str, dict] = {}
    errors: dict[str, str] = {}
    skipped: dict[str, str] = {}
    for name in names:
        t0 = time.perf_counter()
        print(f"[bench] {name} ({found[name].name}){' --quick' if args.quick else ''} ...",
              file=sys.stderr, flush=True)
        try:
            fn = load(found[name]).run
            if "quick" in inspect.signature(fn).parameters:
                res = fn(quick=args.quick)
            elif args.quick:
                skipped[name] = "its run() has no quick mode"
                continue
            else:
                res = fn()
            if not isinstance(res, dict):
                raise SeakeepError(f"run() returned {type(res).__name__}, not a dict")
            if not isinstance(res.get("ratios", {}), dict):
                raise SeakeepError("'ratios' of the result is not a dict")
            results[name] = res
        except Exception as exc:   # noqa: BLE001 - one failing benchmark must not stop the rest
            errors[name] = f"{type(exc).__name__}: {exc}"
            traceback.print_exc(file=sys.stderr)
        print(f"[bench] {name}: {time.perf_counter() - t0:.1f} s", file=sys.stderr, flush=True)
    js, md = write_report(Path(args.out), results, errors, args.quick, skipped=skipped)
    print(md.read_text(), end="")
    print(f"wrote {js} and {md}", file=sys.stderr)
    return 1 if errors else 0
