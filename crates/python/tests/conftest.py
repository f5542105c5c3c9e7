"""Shared pieces of the package's tests: the repository's paths and the
command line, run as a release binary (built by cargo when missing)."""

import csv
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]
CASES = ROOT / "cases"


def binary() -> Path:
    """The tricyclic-compare binary: $TRICYCLIC_COMPARE_BIN, or the
    repository's release build (built here when it is not there)."""
    given = os.environ.get("TRICYCLIC_COMPARE_BIN")
    if given:
        return Path(given)
    path = ROOT / "target" / "release" / "tricyclic-compare"
    if not path.exists():
        subprocess.run(
            ["cargo", "build", "--release", "--bin", "tricyclic-compare"], cwd=ROOT, check=True
        )
    return path


def cli(*args: str, ok: bool = True) -> subprocess.CompletedProcess:
    """The command line with `args`, in the repository's folder."""
    out = subprocess.run([str(binary()), *args], cwd=ROOT, capture_output=True, text=True)
    if ok:
        assert out.returncode == 0, out.stderr
    return out


def read_csv(path: Path) -> dict:
    """A CSV's columns as the package gives them: numbers as float arrays
    (an empty cell NaN), text as object arrays."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    out = {}
    for k, name in enumerate(header):
        cells = [r[k] for r in body]
        try:
            out[name] = np.array([math.nan if c == "" else float(c) for c in cells])
        except ValueError:
            out[name] = np.array(cells, dtype=object)
    return out


def assert_same_columns(a: dict, b: dict) -> None:
    """Two sets of columns with the same names, in order, and the same
    values to the bit (NaN where NaN)."""
    assert list(a) == list(b)
    for name in a:
        x, y = a[name], b[name]
        assert x.shape == y.shape, name
        if x.dtype == object or y.dtype == object:
            assert list(x) == list(y), name
        else:
            assert np.array_equal(x, y, equal_nan=True), name
            # To the bit, not merely equal (0.0 and -0.0 too).
            assert x.tobytes() == y.tobytes(), name


@pytest.fixture
def table_i():
    import tricyclic_compare as tc

    return tc.Case.load(CASES / "vaughn1968_tricyclic_3s.toml")


def json_of(text: str):
    return json.loads(text)
