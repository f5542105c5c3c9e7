"""Hostile input from Python: every call either works or raises the
package's errors (or TypeError for a wrong Python type), never a panic,
an OverflowError, a UnicodeEncodeError or a RecursionError."""

import numpy as np
import pytest

import tricyclic_compare as tc
from conftest import CASES, ROOT

ALLOWED = (tc.TricyclicError, TypeError)


def deep(n):
    d = {}
    for _ in range(n):
        d = {"x": d}
    return d


def attempts(case):
    yield lambda: tc.Case.from_dict({"name": "x", "units": "ft-slug-s", "vehicle": [1, 2]})
    yield lambda: tc.Case.from_dict({"name": {"nested": None}})
    yield lambda: tc.Case.from_toml("\x00\x01")
    yield lambda: tc.Case.from_toml("[" * 10000)
    yield lambda: case.with_values({"run.t_end_s": 1e308})
    yield lambda: case.with_values({"run.dt_s": 5e-324})
    yield lambda: case.with_values({"": 1.0})
    yield lambda: case.with_values({"a..b": 1.0})
    yield lambda: case.with_values({"vehicle": 1.0})
    yield lambda: case.with_values({"initial.alpha_deg": 89.9999})
    yield lambda: case.with_values({"flight.speed": 1e300}).to_dict()
    yield lambda: tc.compare(case.with_values({"initial.alpha_deg": 170.0}))
    yield lambda: tc.sixdof(case.with_values({"aero.cm_alpha": 1e6}))
    yield lambda: tc.theory(case).xi(np.array([]))
    yield lambda: tc.theory(case).xi(np.array([1e308, -1e308]))
    yield lambda: tc.theory(case, model="extended").xi(np.array([1e9]))
    yield lambda: tc.fit(case, [], [], [])
    yield lambda: tc.fit(case, np.arange(5.0), np.full(5, np.nan), np.full(5, np.nan))
    yield lambda: tc.fit(case, np.arange(100.0), np.full(100, 1e308), np.zeros(100))
    yield lambda: tc.fit(case, np.arange(10.0), "abc", np.zeros(10))
    yield lambda: tc.sweep({"name": "big", "base": str(CASES / "vaughn1968_tricyclic.toml"),
                            "axes": [{"path": "initial.alpha_deg", "linspace": [1.0, 2.0, 10**12]}]})
    yield lambda: tc.sweep({"name": "../escape", "base": "x.toml"})
    yield lambda: tc.sweep(ROOT)
    yield lambda: tc.identify(ROOT)
    yield lambda: tc.identify("/dev/zero")
    yield lambda: tc.identify(CASES / "range" / "shell_fit.toml", max_iterations=2**70)
    yield lambda: tc.sweep(ROOT / "sweeps" / "small_angle.toml", threads=2**70)
    yield lambda: tc.sweep({"name": "x", "base": case, "axes": [{"path": "initial.alpha_deg", "values": [2**70]}]})
    yield lambda: tc.sweep({"name": "x", "base": case, "axes": "not a list"})
    yield lambda: tc.sweep({"name": "x", "base": case, "axes": [deep(5000)]})
    yield lambda: tc.sweep({"name": "\ud800", "base": case, "axes": []})
    yield lambda: tc.Case.from_dict({"name": "\ud800"})
    yield lambda: tc.Case.from_dict(deep(100_000))
    yield lambda: case.with_values({"description": "\udfff"})
    yield lambda: case.with_values(deep(100_000))
    yield lambda: case.with_values({"initial.alpha_deg": -(2**64)})
    yield lambda: tc.cases.load("../../../etc/passwd")
    yield lambda: tc.cases.path("")
    yield lambda: tc.fit(case, [0.0, 1.0, 2.0], [1.0, 2.0, 3.0], [0.0, 0.0, 0.0]).xi([1e308])
    yield lambda: tc.theory(case).xi([-1e4])


def test_hostile_calls_raise_only_the_packages_errors():
    case = tc.Case.load(CASES / "vaughn1968_tricyclic.toml")
    outcomes = []
    for attempt in attempts(case):
        try:
            attempt()
            outcomes.append("ok")
        except ALLOWED as e:
            assert str(e), "an error without a message"
            assert "panicked" not in str(e)
            outcomes.append(type(e).__name__)
    assert len(outcomes) == 40 and outcomes.count("ok") < len(outcomes)
