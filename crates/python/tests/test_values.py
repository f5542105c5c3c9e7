"""Values as numpy and scipy users give them: nested dicts merge into the
case's tables, NumPy numbers and arrays are numbers and lists, what no
case can hold is the command line's message at its field, never a JSON or
encoding error, and a path where a Case is expected says how to make one."""

import math

import numpy as np
import pytest

import tricyclic_compare as tc
from conftest import CASES
from tricyclic_compare import CaseError


def test_a_nested_dict_merges_into_the_table_and_keeps_the_rest(table_i):
    before = table_i.to_dict()["aero"]
    after = table_i.with_values({"aero": {"cm_alpha": -20.0}}).to_dict()["aero"]
    assert after["cm_alpha"] == -20.0
    # Every other aero value is the case's: the report's Table I damping, not 0.
    for key in ("cm_q_plus_alphadot", "cm_delta", "delta_deg"):
        assert after[key] == before[key], key
    assert before["cm_q_plus_alphadot"] != 0.0
    dotted = table_i.with_values({"aero.cm_alpha": -20.0}).to_dict()
    assert table_i.with_values({"aero": {"cm_alpha": -20.0}}).to_dict() == dotted


@pytest.mark.parametrize(
    "value", [np.float64(-20.0), np.float32(-20.0), np.int64(-20), np.array(-20.0), np.array([-20.0])[0]]
)
def test_numpy_numbers_are_numbers(table_i, value):
    c = table_i.with_values({"aero.cm_alpha": value})
    assert c.to_dict()["aero"]["cm_alpha"] == -20.0


def test_numpy_arrays_are_lists_in_from_dict(table_i):
    d = table_i.to_dict()
    d["run"]["t_end_s"] = np.float32(2.0)
    d["vehicle"]["ix"] = np.array(3.37)
    c = tc.Case.from_dict(d)
    assert c.to_dict()["run"]["t_end_s"] == 2.0
    assert math.isclose(c.to_dict()["vehicle"]["ix"], 3.37)


@pytest.mark.parametrize(
    "value, words",
    [
        (math.nan, "vehicle.ix must be finite and > 0, got not a number"),
        (math.inf, "vehicle.ix must be finite and > 0, got beyond the range of a double"),
        (np.float64("nan"), "vehicle.ix must be finite and > 0, got not a number"),
    ],
)
def test_non_finite_values_get_the_command_lines_message(table_i, value, words):
    with pytest.raises(CaseError, match=words.replace(".", r"\.")):
        table_i.with_values({"vehicle.ix": value})
    d = table_i.to_dict()
    d["vehicle"]["ix"] = value
    with pytest.raises(CaseError, match=words.replace(".", r"\.")):
        tc.Case.from_dict(d)


def test_what_no_case_holds_is_named_at_its_path(table_i):
    with pytest.raises(CaseError, match=r"vehicle\.ix: None is not a value"):
        table_i.with_values({"vehicle.ix": None})
    with pytest.raises(CaseError, match=r"lone surrogate"):
        table_i.with_values({"name": "a\udc80b"})
    with pytest.raises(CaseError, match=r"beyond a 64-bit integer"):
        table_i.with_values({"vehicle.ix": 10**30})
    deep = [0.0]
    for _ in range(100):
        deep = [deep]
    with pytest.raises(CaseError, match=r"nested more than 32"):
        table_i.with_values({"aero.cm_alpha": deep})
    with pytest.raises(TypeError, match=r"a path must be a str"):
        table_i.with_values({3: 1.0})
    with pytest.raises(TypeError, match=r"with_values: values must be a mapping"):
        table_i.with_values([("aero.cm_alpha", 1.0)])
    with pytest.raises(TypeError, match=r"is not a case value"):
        table_i.with_values({"aero.cm_alpha": object()})


@pytest.mark.parametrize("function", ["theory", "sixdof", "compare"])
def test_a_path_where_a_case_is_expected_says_use_case_load(function):
    with pytest.raises(TypeError, match=r"use Case\.load\(path\)"):
        getattr(tc, function)("cases/vaughn1968_tricyclic.toml")
    with pytest.raises(TypeError, match=r"case must be a Case, got int"):
        getattr(tc, function)(3)


def test_a_sweep_dict_takes_numpy_values():
    spec = {
        "name": "np",
        "base": str(CASES / "vaughn1968_tricyclic_nogravity.toml"),
        "axes": [{"path": "initial.alpha_deg", "values": np.linspace(1.0, 3.0, 3)}],
    }
    cols = tc.sweep(spec, threads=1)
    assert list(cols["initial.alpha_deg"]) == [1.0, 2.0, 3.0]


def test_the_package_says_its_version_and_shows_its_api_only():
    assert tc.__version__ == "0.1.0"
    names = dir(tc)
    for hidden in ("Any", "Dict", "json", "np", "os"):
        assert hidden not in names
    for api in ("Case", "compare", "sweep", "CaseError", "__version__"):
        assert api in names
    assert all(hasattr(tc, n) for n in tc.__all__)


def test_objects_print_what_they_are(table_i):
    r = tc.compare(table_i)
    assert repr(r) == "Comparison('vaughn1968-tricyclic-3s': the report's theory holds (0.644%))"
    assert repr(tc.theory(table_i)) == "Theory('vaughn1968-tricyclic-3s', model='vaughn1968', method='exact')"
    assert repr(table_i) == "Case('vaughn1968-tricyclic-3s')"


def test_method_names_in_either_spelling(table_i):
    a = tc.compare(table_i, method="vaughn_full").summary
    b = tc.compare(table_i, method="vaughn-full").summary
    assert a == b and a["method"] == "vaughn-full"
    assert tc.theory(table_i, method="vaughn_simplified").method == "vaughn-simplified"


def test_threads_are_judged_as_the_command_line_judges_them():
    spec = {
        "name": "t",
        "base": str(CASES / "vaughn1968_tricyclic_nogravity.toml"),
        "axes": [{"path": "initial.alpha_deg", "values": [1.0]}],
    }
    for bad in (-1, 0, 257):
        with pytest.raises(tc.SweepError, match=r"--threads must be between 1 and 256, got " + str(bad)):
            tc.sweep(spec, threads=bad)
    with pytest.raises(TypeError, match=r"threads must be an int"):
        tc.sweep(spec, threads=1.5)
    assert len(tc.sweep(spec, threads=np.int64(1))["index"]) == 1


def test_the_theory_is_not_evaluated_before_the_start(table_i):
    th = tc.theory(table_i)
    for t in ([-1e4], [0.0, -0.1], [np.nan]):
        with pytest.raises(CaseError, match=r"t_s must be finite and >= 0"):
            th.xi(t)
    assert np.isfinite(th.xi([0.0, 1.0])).all()
