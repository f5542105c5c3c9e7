#!/usr/bin/env python3
"""Hostile run over the bundled cases: one numeric key at a time set to an
extreme value, every reading command run on the result, every message judged.

For each case file `cases/*.toml` and each numeric key in it (a scalar
`key = number` line of any table; the arrays of the Mach and alpha tables
are left alone), the key is set in turn to each of

    0, -1, 1e-300, 5e-324, 1e300, -1e300, 1e150, nan, inf

and the mutant is written to a temporary directory. The release binary then
runs `theory CASE --json`, `sixdof CASE --json`, `check CASE` and
`theory CASE --model extended --json` on it,
each under a time limit. A run is flagged, with the reason, when

* it panics, aborts, is killed by a signal, times out, or says
  "internal error" (the panic guard's wording);
* its output (stdout or stderr) holds the text NaN or inf (as a word, any
  case), or a message (any line but the JSON objects of `--json`, whose
  numbers are data in serde_json's shortest round-trip form) holds a run
  of more than 20 digits;
* a message says "FIELD must be" for a case field FIELD other than the
  mutated one, unless the message names the mutated field as an input of a
  derived quantity ("... (from a.b, c.d, ...) must be ...").

With `--run` it also runs `run CASE --out TMP` and judges the text of
the summary.json it writes (its errors and warnings) by the same rules.

Usage (from the repository root, after
`cargo build --release --bin tricyclic-compare`):

    python3 tools/hostile/mutate_cases.py [--bin PATH] [--jobs N]
        [--cases GLOB] [--show N] [--timeout S] [--run] [--values V,V,...]

It prints one line per flagged mutant (the first --show of them, grouped by
reason) and the counts: mutants, runs, flagged mutants by class. The exit
code is 1 when any mutant is flagged. Nothing in the repository is written.
"""

import argparse
import concurrent.futures as cf
import glob
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
from collections import Counter, defaultdict

VALUES = ["0", "-1", "1e-300", "5e-324", "1e300", "-1e300", "1e150", "nan", "inf"]
COMMANDS = [
    ["theory", "--json"],
    ["sixdof", "--json"],
    ["check"],
    ["theory", "--model", "extended", "--json"],
]

SECTION = re.compile(r"^\s*\[([A-Za-z0-9_.-]+)\]\s*(#.*)?$")
NUMERIC = re.compile(
    r"^(\s*)([A-Za-z_][A-Za-z0-9_]*)(\s*=\s*)"
    r"([-+]?(?:\d[\d_]*\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|nan|inf))"
    r"(\s*(?:#.*)?)$"
)
FIELD_MUST = re.compile(r"([A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z0-9_\[\]-]+)+) must be")
FROM_LIST = re.compile(r"\(from ([^)]*)\)")
NON_FINITE = re.compile(r"(?i)\b(nan|inf|infinity)\b")
LONG_DIGITS = re.compile(r"\d{21,}")


def numeric_keys(lines):
    """(line index, dotted field, prefix, suffix) of each scalar numeric key."""
    section = ""
    out = []
    for k, line in enumerate(lines):
        m = SECTION.match(line)
        if m:
            section = m.group(1)
            continue
        m = NUMERIC.match(line)
        if m:
            field = f"{section}.{m.group(2)}" if section else m.group(2)
            out.append((k, field, m.group(1) + m.group(2) + m.group(3), m.group(5)))
    return out


def judge(field, text):
    """The reasons a run's output is flagged (empty when it is fine)."""
    reasons = []
    if "internal error" in text or "panicked" in text:
        reasons.append("panic")
    if NON_FINITE.search(text):
        reasons.append("non-finite text")
    # JSON lines are data, written by serde_json's shortest round-trip form
    # (the results' format): the digit rule is for messages.
    if any(LONG_DIGITS.search(l) for l in text.splitlines() if not l.startswith("{")):
        reasons.append("long number")
    for line in text.splitlines():
        froms = [f.strip() for m in FROM_LIST.finditer(line) for f in m.group(1).split(",")]
        for m in FIELD_MUST.finditer(line):
            named = m.group(1)
            base = re.sub(r"\[\d+\]$", "", named)
            if base == field or named == field:
                continue
            if field in froms:
                continue
            reasons.append(f"blames {named}")
            break
    return reasons


def strings(value):
    """Every string in a JSON value."""
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for v in value.values():
            yield from strings(v)
    elif isinstance(value, list):
        for v in value:
            yield from strings(v)


def excerpt(reason, text):
    """The first line of the output that shows `reason`."""
    lines = [l for l in text.splitlines() if l.strip()]
    if reason.startswith("blames "):
        want = lambda l: reason[len("blames "):] + " must be" in l
    elif reason == "non-finite text":
        want = lambda l: NON_FINITE.search(l)
    elif reason == "long number":
        want = lambda l: LONG_DIGITS.search(l) and not l.startswith("{")
    elif reason == "panic":
        want = lambda l: "internal error" in l or "panicked" in l
    else:
        want = lambda l: False
    return next((l for l in lines if want(l)), lines[-1] if lines else "")


def run_one(binary, path, field, value, timeout, with_run):
    flagged = []
    commands = COMMANDS + ([["run", "--out"]] if with_run else [])
    for cmd in commands:
        out = None
        if cmd[0] == "run":
            out = tempfile.mkdtemp(prefix="mutate_run.")
            args = [binary, "run", path, "--out", out]
        else:
            args = [binary, cmd[0], path] + cmd[1:]
        try:
            p = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            flagged.append((" ".join(cmd), ["timeout"], ""))
            continue
        text = p.stdout + p.stderr
        if out is not None:
            # The summaries' text (their errors and warnings, every string
            # value; the numbers are data) is judged too, and a NaN or inf
            # written anywhere in them.
            for summary in glob.glob(os.path.join(out, "*", "summary.json")):
                with open(summary) as f:
                    raw = f.read()
                if NON_FINITE.search(re.sub(r'"(?:[^"\\]|\\.)*"', '""', raw)):
                    text += "\nsummary.json holds NaN or inf as a number"
                try:
                    text += "\n" + "\n".join(strings(json.loads(raw)))
                except ValueError:
                    text += "\nsummary.json is not JSON"
            shutil.rmtree(out, ignore_errors=True)
        reasons = judge(field, text)
        if p.returncode < 0:
            reasons.append(f"signal {signal.Signals(-p.returncode).name}")
        if reasons:
            flagged.append((" ".join(cmd), reasons, excerpt(reasons[0], text)[:300]))
    return flagged


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", default="target/release/tricyclic-compare")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--cases", default="cases/*.toml")
    ap.add_argument("--show", type=int, default=400)
    ap.add_argument("--timeout", type=float, default=30.0)
    ap.add_argument(
        "--values",
        default=",".join(VALUES),
        help="comma-separated values each key is set to (default: %(default)s)",
    )
    ap.add_argument(
        "--run",
        action="store_true",
        help="also run `run CASE --out TMP` and judge its summary.json",
    )
    a = ap.parse_args()
    if not os.path.exists(a.bin):
        sys.exit(f"{a.bin}: build it with cargo build --release --bin tricyclic-compare")
    binary = os.path.abspath(a.bin)
    tmp = tempfile.mkdtemp(prefix="mutate_cases.")
    jobs = []
    for case in sorted(glob.glob(a.cases)):
        with open(case) as f:
            lines = f.read().split("\n")
        stem = os.path.splitext(os.path.basename(case))[0]
        for k, field, prefix, suffix in numeric_keys(lines):
            for value in a.values.split(","):
                mutant = list(lines)
                mutant[k] = prefix + value + suffix
                name = f"{stem}__{len(jobs)}.toml"
                path = os.path.join(tmp, name)
                with open(path, "w") as f:
                    f.write("\n".join(mutant))
                jobs.append((case, field, value, path))
    results = []
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futures = {
            ex.submit(run_one, binary, path, field, value, a.timeout, a.run): (case, field, value)
            for case, field, value, path in jobs
        }
        for fut in cf.as_completed(futures):
            results.append((futures[fut], fut.result()))
    results.sort()
    by_class = Counter()
    flagged_mutants = 0
    shown = 0
    groups = defaultdict(list)
    for (case, field, value), flagged in results:
        if not flagged:
            continue
        flagged_mutants += 1
        classes = set()
        for cmd, reasons, excerpt in flagged:
            for r in reasons:
                cls = "blames another field" if r.startswith("blames") else r
                classes.add(cls)
                groups[cls].append(f"{case} {field} = {value} [{cmd}] {r}: {excerpt}")
        for c in classes:
            by_class[c] += 1
    for cls in sorted(groups):
        print(f"== {cls} ({by_class[cls]} mutants)")
        for line in groups[cls]:
            if shown < a.show:
                print("  " + line)
                shown += 1
    runs = len(jobs) * (len(COMMANDS) + (1 if a.run else 0))
    print(f"mutants: {len(jobs)}, runs: {runs}, flagged mutants: {flagged_mutants}")
    for cls, n in sorted(by_class.items()):
        print(f"  {cls}: {n}")
    for _, _, _, path in jobs:
        os.remove(path)
    os.rmdir(tmp)
    return 1 if flagged_mutants else 0


if __name__ == "__main__":
    sys.exit(main())
