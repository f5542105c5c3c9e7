"""What calling the tool from Python costs (docs/guide.md, From Python):

1. ``compare`` of the report's Table I case (0-3 s) from Python, against the
   same Rust call in the same process (``_native.time_compare``), the two
   interleaved, 600 calls each, medians. The Python call includes parsing summary.json
   into Python objects and the history's columns into arrays.
2. A 2,000-point sweep from Python against the same sweep by the command
   line (``tricyclic-compare sweep``), wall-clock, best of three.

Run from the repository's folder after ``pip install ./crates/python`` and
``cargo build --release``:  python crates/python/bench/overhead.py
"""

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import tricyclic_compare as tc
from tricyclic_compare import _native

ROOT = Path(__file__).resolve().parents[3]


def main() -> int:
    case = tc.Case.load(ROOT / "cases" / "vaughn1968_tricyclic_3s.toml")
    n = 600
    tc.compare(case)  # warm up
    # Interleaved, so that both see the same machine: a Python call, then
    # one in-process Rust call, n times; the medians.
    python_times, rust_times = [], []
    for _ in range(n):
        start = time.perf_counter()
        tc.compare(case)
        python_times.append(time.perf_counter() - start)
        rust_times.append(_native.time_compare(case._native, "exact", 1))
    python, rust = statistics.median(python_times), statistics.median(rust_times)
    print(f"compare, Table I 0-3 s: Python {python * 1e3:.3f} ms, Rust in-process {rust * 1e3:.3f} ms, ratio {python / rust:.3f}")

    binary = ROOT / "target" / "release" / "tricyclic-compare"
    with tempfile.TemporaryDirectory() as tmp:
        sweep = Path(tmp) / "sweep.toml"
        sweep.write_text(
            "name = \"overhead\"\n"
            f"base = \"{ROOT / 'cases' / 'vaughn1968_tricyclic_nogravity.toml'}\"\n"
            "[[axes]]\npath = \"sixdof.angle_law\"\nvalues = [\"linear-total-angle\", \"sine\"]\n"
            "[[axes]]\npath = \"initial.alpha_deg\"\nlinspace = [1.0, 40.0, 1000]\n"
        )
        cli_times, py_times = [], []
        for k in range(3):
            out = Path(tmp) / f"cli{k}"
            start = time.perf_counter()
            subprocess.run([str(binary), "sweep", str(sweep), "--out", str(out)], check=True,
                           capture_output=True)
            cli_times.append(time.perf_counter() - start)
            start = time.perf_counter()
            points = tc.sweep(sweep)
            py_times.append(time.perf_counter() - start)
        assert len(points["index"]) == 2000
        print(f"sweep, 2,000 points: Python {min(py_times):.3f} s, command line {min(cli_times):.3f} s, ratio {min(py_times) / min(cli_times):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
