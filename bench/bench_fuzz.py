"""Long robustness runs of the FMU's C API (the short versions are tests/test_robustness*.py).

On the synthetic model's FMI 2 and FMI 3 FMUs (tests/test_fmu_shared.py), built once:

  1. fmu_src/fuzz/sk_fuzz.c under ASan + UBSan (+ float-cast-overflow): --seeds seeds of
     --calls random FMI calls each (default 3 x 100 000): crashes, sanitizer reports,
     refusals without a log message, non-finite OK outputs, calls over 5 s;
  2. valgrind memcheck over --cycles instantiate/initialise/step/state/free cycles (default
     1 000; FMI 2 CS, FMI 2 ME, FMI 3 CS in turn): leaks of any kind, invalid accesses;
  3. --threads instances in as many pthreads under ThreadSanitizer vs serial runs (bitwise);
  4. libFuzzer (clang -fsanitize=fuzzer, when clang with libFuzzer is installed, e.g.
     `apt-get install clang-14 libfuzzer-14-dev`): coverage-guided call sequences for
     --libfuzzer-seconds (default 60).

    .venv/bin/python bench/bench_fuzz.py [--calls 100000] [--seeds 3] [--cycles 1000]
                                         [--threads 8] [--libfuzzer-seconds 60] [--json]
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from test_fmu_shared import synthetic_fmus  # noqa: E402
from test_robustness_shared import (  # noqa: E402
    FUZZ_SRC,
    SANITIZE,
    _generated_objects,
    build_driver,
    parse_summary,
)


def fuzz(exe: Path, calls: int, seeds: int) -> list[dict]:
    out = []
    for seed in range(1, seeds + 1):
        t0 = time.perf_counter()
        res = subprocess.run([str(exe), str(calls), str(seed)], capture_output=True, text=True,
                             timeout=3600)
        summary = parse_summary(res.stdout) if res.stdout.startswith("calls") else {}
        out.append({"seed": seed, "exit": res.returncode, "wall_s": time.perf_counter() - t0,
                    "sanitizer": "runtime error" in res.stderr or "Sanitizer" in res.stderr,
                    **summary, "stderr_tail": res.stderr[-1500:] if res.returncode else ""})
    return out


def valgrind(exe: Path, cycles: int) -> dict:
    t0 = time.perf_counter()
    res = subprocess.run(["valgrind", "--leak-check=full", "--show-leak-kinds=all",
                          "--errors-for-leak-kinds=all", "--error-exitcode=9", str(exe),
                          "cycles", str(cycles)], capture_output=True, text=True, timeout=7200)
    m = re.search(r"ERROR SUMMARY: (\d+) errors", res.stderr)
    heap = re.search(r"total heap usage: ([\d,]+) allocs, ([\d,]+) frees, ([\d,]+) bytes",
                     res.stderr)
    return {"cycles": cycles, "exit": res.returncode, "wall_s": time.perf_counter() - t0,
            "errors": int(m.group(1)) if m else None,
            "no_leaks": "All heap blocks were freed -- no leaks are possible" in res.stderr,
            "allocs": heap.group(1) if heap else None, "frees": heap.group(2) if heap else None,
            "stdout": res.stdout.strip()}


def threads(exe: Path, n: int) -> dict:
    res = subprocess.run([str(exe), "threads", str(n), "300"], capture_output=True, text=True,
                         timeout=1200)
    return {"threads": n, "exit": res.returncode, "stdout": res.stdout.strip(),
            "tsan_reports": res.stderr.count("WARNING: ThreadSanitizer")}


def libfuzzer(fmus, work: Path, seconds: int) -> dict:
    clang = shutil.which("clang") or shutil.which("clang-14")
    if not clang:
        return {"skipped": "no clang (apt-get install clang-14 libfuzzer-14-dev)"}
    s2, s3, hand, objs = _generated_objects(str(fmus[2]), str(fmus[3]))
    work.mkdir(parents=True, exist_ok=True)
    exe = work / "sk_libfuzz"
    res = subprocess.run([clang, "-std=c99", "-g", "-O1", "-fsanitize=fuzzer,address,undefined",
                          *SANITIZE[1:], "-fsanitize=float-cast-overflow", "-DSK_LIBFUZZER",
                          "-DSK_HAVE_WAVES", "-I", str(s2), "-I", str(s3),
                          str(FUZZ_SRC / "sk_fuzz.c"), *[str(s2 / f) for f in hand],
                          str(s3 / "fmi3.c"), *objs, "-o", str(exe), "-lm"],
                         capture_output=True, text=True)
    if res.returncode != 0:
        return {"skipped": f"libFuzzer build failed: {res.stderr[-500:]}"}
    corpus = work / "corpus"
    corpus.mkdir(exist_ok=True)
    res = subprocess.run([str(exe), f"-max_total_time={seconds}", "-max_len=4096", str(corpus)],
                         capture_output=True, text=True, timeout=seconds + 600, cwd=work)
    done = re.search(r"Done (\d+) runs in (\d+) second", res.stderr)
    cov = re.findall(r"cov: (\d+)", res.stderr)
    return {"exit": res.returncode, "runs": int(done.group(1)) if done else None,
            "seconds": int(done.group(2)) if done else None,
            "coverage_edges": int(cov[-1]) if cov else None,
            "corpus_inputs": len(list(corpus.iterdir())),
            "crash": "ERROR:" in res.stderr or "SUMMARY:" in res.stderr,
            "tail": res.stderr[-1500:] if res.returncode else ""}


def run(calls: int = 100_000, seeds: int = 3, cycles: int = 1000, n_threads: int = 8,
        libfuzzer_seconds: int = 60) -> dict:
    fmus = synthetic_fmus()
    with tempfile.TemporaryDirectory(prefix="seakeep_bench_fuzz_") as tmp:
        work = Path(tmp)
        report: dict = {}
        exe = build_driver(fmus, work / "asan", "sk_fuzz")
        report["fuzz"] = fuzz(exe, calls, seeds)
        plain = build_driver(fmus, work / "plain", "sk_stress", sanitize=False)
        report["valgrind"] = valgrind(plain, cycles) if shutil.which("valgrind") else \
            {"skipped": "no valgrind"}
        tsan = build_driver(fmus, work / "tsan", "sk_stress", sanitize=False,
                            extra=("-fsanitize=thread",))
        report["threads"] = threads(tsan, n_threads)
        report["libfuzzer"] = libfuzzer(fmus, work / "libfuzzer", libfuzzer_seconds) \
            if libfuzzer_seconds > 0 else {"skipped": "--libfuzzer-seconds 0"}
    return report


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=100_000)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--cycles", type=int, default=1000)
    ap.add_argument("--threads", type=int, default=8)
    ap.add_argument("--libfuzzer-seconds", type=int, default=60)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    r = run(a.calls, a.seeds, a.cycles, a.threads, a.libfuzzer_seconds)
    if a.json:
        print(json.dumps(r, indent=2))
    else:
        for f in r["fuzz"]:
            print(f"fuzz seed {f['seed']}: {int(f.get('calls', 0))} calls, ok "
                  f"{int(f.get('ok', 0))}, discard {int(f.get('discard', 0))}, error "
                  f"{int(f.get('error', 0))}, unlogged {int(f.get('unlogged', -1))}, violations "
                  f"{int(f.get('violations', -1))}, sanitizer {f['sanitizer']}, exit "
                  f"{f['exit']}, slowest call {f.get('max_call_ms', 0):.1f} ms, "
                  f"{f['wall_s']:.1f} s")
        print("valgrind:", {k: v for k, v in r["valgrind"].items()})
        print("threads:", r["threads"])
        print("libfuzzer:", {k: v for k, v in r["libfuzzer"].items() if k != "tail"})
    ok = all(f["exit"] == 0 for f in r["fuzz"]) and r["valgrind"].get("exit", 0) == 0 \
        and r["threads"]["exit"] == 0 and r["libfuzzer"].get("exit", 0) == 0
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
