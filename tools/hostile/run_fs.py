#!/usr/bin/env python3
"""A hostile run of the file-system side of tricyclic-compare: concurrent
writers, kills mid-write, things that are not the tool's where it writes,
and inputs that are not regular files.

Usage: tools/hostile/run_fs.py [--bin target/release/tricyclic-compare]
       [--trials N] [--seed S] [--work DIR]

Each trial is seeded (--seed, default 18, and the trial's index) and one of:

- runs:     2 to 6 `run`s of different bundled cases at once into one --out;
            every one must exit 0 and summary.csv must hold one row per case.
- sweeps:   two `sweep`s (the same or different, with or without --resume)
            at once into one folder; each must succeed or be refused naming
            the folder and the holder, and the folder's points.csv must be
            the sweep that its sweep.json names, complete.
- kill-run: `run` of a bundled case killed after a random time; the case
            folder must be wholly the old one or wholly a new one, and the
            next run must leave no temporary behind.
- kill-sweep: a sweep killed after a random time, then `--resume`d: the
            points.csv must equal an uninterrupted run's, byte for byte.
- tree:     a file, a symlink to a folder, or a folder symlink inside,
            where a case folder goes: refused (or kept as a link), the
            target untouched.
- inputs:   a FIFO, /dev/zero, a directory, an oversized or Latin-1 file
            as a case, history or sweep file: refused within the timeout.

Every command must finish within its timeout, not be killed by a signal, not
panic, exit 0 or 1, and print no `NaN`, `inf` (as a word) or run of more than
40 digits; a sentinel folder outside every output folder must be untouched.
The counts of tried and failed, by class, are printed at the end (and the
exit code is 1 if anything failed).
"""

import argparse
import hashlib
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CASES = sorted((ROOT / "cases").glob("*.toml"))
BAD_TEXT = re.compile(r"\b(nan|NaN|inf|-inf|Infinity)\b|\d{41,}")


def run(binary, args, timeout=60, cwd=None):
    """Runs the binary; returns (code, stdout, stderr, problems)."""
    start = time.time()
    try:
        p = subprocess.run([str(binary), *map(str, args)], capture_output=True,
                           timeout=timeout, cwd=cwd)
    except subprocess.TimeoutExpired:
        return None, "", "", [f"hang: {' '.join(map(str, args))} after {timeout} s"]
    out = p.stdout.decode("utf-8", "replace")
    err = p.stderr.decode("utf-8", "replace")
    return p.returncode, out, err, output_problems(p.returncode, out, err, args, time.time() - start)


def output_problems(code, out, err, args, _elapsed):
    problems = []
    what = " ".join(map(str, args))[:120]
    if code is not None and code < 0:
        problems.append(f"signal {-code}: {what}")
    elif code not in (0, 1):
        problems.append(f"exit code {code}: {what}")
    if "panicked" in err or "internal error" in err:
        problems.append(f"panic: {what}: {err[:300]}")
    for name, text in (("stdout", out), ("stderr", err)):
        m = BAD_TEXT.search(text)
        if m:
            problems.append(f"non-finite or long number `{m.group(0)[:50]}` in {name}: {what}")
    if code == 1 and "error" not in err and "FAIL" not in out:
        problems.append(f"exit 1 without a reason: {what}")
    return problems


def tree_digest(folder):
    """A digest of every path and its bytes under folder (symlinks as links)."""
    h = hashlib.sha256()
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames.sort()
        for name in sorted(filenames + [d for d in dirnames if os.path.islink(os.path.join(dirpath, d))]):
            p = os.path.join(dirpath, name)
            h.update(p.encode())
            if os.path.islink(p):
                h.update(os.readlink(p).encode())
            elif os.path.isfile(p):
                with open(p, "rb") as f:
                    h.update(f.read())
    return h.hexdigest()


def leftovers(folder):
    """Temporary names and lock files left under folder."""
    found = []
    for dirpath, dirnames, filenames in os.walk(folder):
        for name in dirnames + filenames:
            if name.endswith(".tmp") or name == ".tricyclic-compare.lock":
                found.append(os.path.join(dirpath, name))
    return found


def summary_rows(csv):
    lines = Path(csv).read_text().splitlines()
    return [l.split(",", 1)[0] for l in lines[1:]]


def sweep_file(folder, name, points, t_end):
    f = Path(folder) / f"{name}.toml"
    base = ROOT / "cases" / "vaughn1968_epicyclic_nogravity.toml"
    f.write_text(f'name = "{name}"\nbase = "{base}"\n[[axes]]\npath = "initial.alpha_deg"\n'
                 f'linspace = [1.0, 30.0, {points}]\n[[axes]]\npath = "run.t_end_s"\nvalues = [{t_end}]\n')
    return f


def trial_runs(b, rng, work):
    out = work / "out"
    cases = rng.sample(CASES, rng.randint(2, 6))
    procs = [subprocess.Popen([str(b), "run", str(c), "--out", str(out), "--t-end", "0.3"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE) for c in cases]
    problems = []
    for p in procs:
        try:
            o, e = p.communicate(timeout=120)
        except subprocess.TimeoutExpired:
            p.kill()
            problems.append("hang: a concurrent run")
            continue
        problems += output_problems(p.returncode, o.decode(), e.decode(), ["run"], 0)
        if p.returncode != 0:
            problems.append(f"a concurrent run failed: {e.decode()[:200]}")
    rows = summary_rows(out / "summary.csv")
    if len(rows) != len(cases) or len(set(rows)) != len(rows):
        problems.append(f"lost or doubled summary.csv rows: {len(rows)} rows for {len(cases)} cases")
    problems += [f"left behind: {x}" for x in leftovers(out)]
    return problems


def trial_sweeps(b, rng, work):
    out = work / "out"
    a = sweep_file(work, "first", rng.choice([6, 12]), 0.5)
    c = sweep_file(work, "second", rng.choice([6, 12]), 0.5) if rng.random() < 0.7 else a
    args = []
    for f in (a, c):
        x = [str(b), "sweep", str(f), "--out", str(out), "--threads", "1"]
        if rng.random() < 0.6:
            x.append("--resume")
        args.append(x)
    procs = [subprocess.Popen(x, stdout=subprocess.PIPE, stderr=subprocess.PIPE) for x in args]
    problems = []
    ok = 0
    for p in procs:
        o, e = p.communicate(timeout=300)
        e = e.decode()
        problems += output_problems(p.returncode, o.decode(), e, ["sweep"], 0)
        if p.returncode == 0:
            ok += 1
        elif "is writing into this folder" not in e and "interrupted here" not in e \
                and "--resume of another sweep" not in e and "missing, so --resume" not in e:
            problems.append(f"a sweep failed for another reason: {e[:300]}")
    if ok:
        info = (out / "sweep.json").read_text()
        name = re.search(r'"name": "([^"]+)"', info).group(1)
        points = int(re.search(r'"points": (\d+)', info).group(1))
        lines = (out / "points.csv").read_text().splitlines()
        if len(lines) != 1 + points:
            problems.append(f"points.csv of {len(lines) - 1} rows under sweep.json of {points} ({name})")
        # Rerun the named sweep alone: the same bytes.
        ref = work / "ref"
        f = work / f"{name}.toml"
        code, _, err, pr = run(b, ["sweep", f, "--out", ref, "--threads", "1"], timeout=300)
        problems += pr
        if (ref / "points.csv").read_bytes() != (out / "points.csv").read_bytes():
            problems.append(f"points.csv is not sweep {name}'s")
    problems += [f"left behind: {x}" for x in leftovers(out)]
    return problems


def trial_kill_run(b, rng, work):
    out = work / "out"
    case = rng.choice(CASES)
    code, _, err, problems = run(b, ["run", case, "--out", out, "--t-end", "0.5"])
    if code != 0:
        return problems + [f"the first run failed: {err[:200]}"]
    names = [d for d in out.iterdir() if d.is_dir()]
    old = {d.name: tree_digest(d) for d in names}
    p = subprocess.Popen([str(b), "run", str(case), "--out", str(out), "--t-end", "1.5"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(rng.uniform(0.0, 0.4))
    p.send_signal(signal.SIGKILL)
    p.wait()
    for d in names:
        if not d.is_dir():
            problems.append(f"{d}: gone after a kill")
            continue
        files = sorted(x.name for x in d.iterdir())
        if tree_digest(d) != old[d.name] and "summary.json" not in files:
            problems.append(f"{d}: neither the old folder nor a complete new one: {files}")
    code, _, err, pr = run(b, ["run", case, "--out", out, "--t-end", "0.5"])
    problems += pr
    problems += [f"left behind after the next run: {x}" for x in leftovers(out)]
    return problems


def trial_kill_sweep(b, rng, work):
    f = sweep_file(work, "kill", 16, 1.0)
    whole, cut = work / "whole", work / "cut"
    problems = run(b, ["sweep", f, "--out", whole, "--threads", "2"], timeout=300)[3]
    p = subprocess.Popen([str(b), "sweep", str(f), "--out", str(cut), "--threads", "2"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(rng.uniform(0.05, 1.5))
    p.send_signal(signal.SIGKILL)
    p.wait()
    code, _, err, pr = run(b, ["sweep", f, "--out", cut, "--threads", "2", "--resume"], timeout=300)
    problems += pr
    if code != 0:
        problems.append(f"resume failed: {err[:200]}")
    elif (whole / "points.csv").read_bytes() != (cut / "points.csv").read_bytes():
        problems.append("a killed and resumed sweep differs from the whole one")
    problems += [f"left behind: {x}" for x in leftovers(cut)]
    return problems


def trial_tree(b, rng, work):
    out = work / "out"
    out.mkdir()
    case = ROOT / "cases" / "vaughn1968_tricyclic.toml"
    target = out / "vaughn1968-tricyclic"
    elsewhere = work / "elsewhere"
    (elsewhere / "deep").mkdir(parents=True)
    (elsewhere / "deep" / "f").write_text("theirs")
    before = tree_digest(elsewhere)
    kind = rng.choice(["file", "symlink", "inner-symlink"])
    if kind == "file":
        target.write_text("mine")
    elif kind == "symlink":
        target.symlink_to(elsewhere)
    else:
        run(b, ["run", case, "--out", out, "--t-end", "0.2"])
        (target / "link").symlink_to(elsewhere)
    problems = []
    for _ in range(2):
        code, _, err, pr = run(b, ["run", case, "--out", out, "--t-end", "0.2"])
        problems += pr
        if kind != "inner-symlink" and (code != 1 or "is there" not in err):
            problems.append(f"{kind} where a case folder goes: not refused ({code}): {err[:200]}")
    if kind == "file" and (not target.is_file() or target.read_text() != "mine"):
        problems.append("the file where a case folder goes was changed")
    if kind in ("symlink", "inner-symlink"):
        link = target if kind == "symlink" else target / "link"
        if not link.is_symlink():
            problems.append(f"{kind}: the symlink is gone")
    if tree_digest(elsewhere) != before:
        problems.append(f"{kind}: the symlink's target was touched")
    problems += [f"left behind: {x}" for x in leftovers(out)]
    return problems


def trial_inputs(b, rng, work):
    case = ROOT / "cases" / "vaughn1968_tricyclic.toml"
    kind = rng.choice(["fifo", "zero", "dir", "large", "latin1"])
    if kind == "fifo":
        bad = work / "pipe"
        os.mkfifo(bad)
    elif kind == "zero":
        bad = Path("/dev/zero")
    elif kind == "dir":
        bad = work
    elif kind == "large":
        bad = work / "large.toml"
        bad.write_text(case.read_text() + "#" * (1 << 20))
    else:
        bad = work / "latin1.csv"
        bad.write_bytes(b"t_s,alpha_deg,beta_deg\n0,1,0\n0.1,caf\xe9,0\n")
    role = rng.choice(["case", "history", "sweep"])
    args = {"case": ["theory", bad], "history": ["fit", case, "--history", bad],
            "sweep": ["sweep", bad, "--out", work / "out"]}[role]
    code, _, err, problems = run(b, args, timeout=20)
    if code != 1 or str(bad) not in err:
        problems.append(f"{kind} as a {role} file: not refused naming it ({code}): {err[:200]}")
    return problems


TRIALS = {
    "runs": trial_runs,
    "sweeps": trial_sweeps,
    "kill-run": trial_kill_run,
    "kill-sweep": trial_kill_sweep,
    "tree": trial_tree,
    "inputs": trial_inputs,
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "target/release/tricyclic-compare"))
    ap.add_argument("--trials", type=int, default=60)
    ap.add_argument("--seed", type=int, default=18)
    ap.add_argument("--work", default="/tmp/tricyclic-hostile-fs")
    a = ap.parse_args()
    work_root = Path(a.work)
    shutil.rmtree(work_root, ignore_errors=True)
    sentinel = work_root / "sentinel"
    sentinel.mkdir(parents=True)
    (sentinel / "keep").write_text("not the tool's")
    sentinel_digest = tree_digest(sentinel)
    tried = {k: 0 for k in TRIALS}
    failed = {k: 0 for k in TRIALS}
    kinds = list(TRIALS)
    for i in range(a.trials):
        rng = random.Random(a.seed * 1_000_003 + i)
        kind = kinds[i % len(kinds)]
        work = work_root / f"t{i:05d}"
        work.mkdir()
        try:
            problems = TRIALS[kind](a.bin, rng, work)
        except Exception as e:  # a broken expectation is a failure too
            problems = [f"trial raised {type(e).__name__}: {e}"]
        tried[kind] += 1
        if problems:
            failed[kind] += 1
            print(f"FAIL trial {i} ({kind}):", *problems[:5], sep="\n  ", flush=True)
        shutil.rmtree(work, ignore_errors=True)
    if tree_digest(sentinel) != sentinel_digest:
        print("FAIL: the sentinel folder outside every output was touched")
        failed["tree"] += 1
    print("class        tried  failed")
    for k in kinds:
        print(f"{k:<12} {tried[k]:>5}  {failed[k]:>6}")
    sys.exit(1 if any(failed.values()) else 0)


if __name__ == "__main__":
    main()
