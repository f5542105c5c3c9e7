"""Errors carry the command line's messages and never take the interpreter
down; arrays have the documented shapes and dtypes; work runs in threads."""

import threading

import numpy as np
import pytest

import tricyclic_compare as tc
from conftest import CASES, ROOT, cli


def test_errors_are_value_errors_with_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.toml"
    text = (CASES / "vaughn1968_tricyclic.toml").read_text().replace("ix = 3.37", "ix = -3.37")
    bad.write_text(text)
    out = cli("theory", str(bad), ok=False)
    with pytest.raises(tc.CaseError) as e:
        tc.Case.load(bad)
    assert isinstance(e.value, ValueError) and isinstance(e.value, tc.TricyclicError)
    assert str(e.value) in out.stderr
    assert "vehicle.ix must be" in str(e.value) and "-3.37" in str(e.value)


@pytest.mark.parametrize(
    "make",
    [
        lambda: tc.Case.load("no/such/case.toml"),
        lambda: tc.Case.from_toml("name = 3"),
        lambda: tc.Case.from_dict({"name": "x"}),
        lambda: tc.Case.load(CASES / "vaughn1968_tricyclic.toml").with_values({"vehicle.ix": float("nan")}),
        lambda: tc.Case.load(CASES / "vaughn1968_tricyclic.toml").with_values({"aero.nonsense": 1.0}),
        lambda: tc.theory(tc.Case.load(CASES / "vaughn1968_tricyclic.toml"), model="nope"),
        lambda: tc.theory(tc.Case.load(CASES / "vaughn1968_tricyclic.toml"), method="nope"),
        lambda: tc.theory(tc.Case.load(CASES / "vaughn1968_tricyclic.toml"), model="extended").xi([0.0, 0.1, 0.1 * 2**0.5]),
        lambda: tc.theory(tc.Case.load(CASES / "vaughn1968_tricyclic.toml")).xi([float("inf")]),
    ],
)
def test_bad_cases_raise_case_error(make):
    with pytest.raises(tc.CaseError) as e:
        make()
    assert str(e.value)


def test_bad_fits_sweeps_and_fit_files_raise_their_errors(table_i):
    with pytest.raises(tc.FitError, match="one length"):
        tc.fit(table_i, [0.0, 1.0], [1.0], [1.0, 2.0])
    with pytest.raises(tc.FitError, match="increasing"):
        tc.fit(table_i, [0.0, 0.0], [1.0, 1.0], [1.0, 1.0])
    with pytest.raises(tc.FitError, match="finite"):
        tc.fit(table_i, [0.0, 1.0], [np.inf, 1.0], [1.0, 1.0])
    with pytest.raises(tc.FitError, match="cannot determine"):
        tc.fit(table_i, [0.0, 1.0], [1.0, 1.0], [1.0, 1.0])
    with pytest.raises(tc.SweepError):
        tc.sweep("no/such/sweep.toml")
    with pytest.raises(tc.SweepError):
        tc.sweep({"name": "x"})
    with pytest.raises(tc.IdentifyError):
        tc.identify("no/such/fit.toml")


def test_arrays_have_their_shapes_and_dtypes(table_i):
    t = tc.theory(table_i)
    n = len(t.history["t_s"])
    assert n == 61 and all(v.dtype == np.float64 and v.shape == (n,) for v in t.history.values())
    assert t.xi(np.zeros((2, 3))).shape == (2, 3)
    assert t.alpha_deg([0.0]).dtype == np.float64
    run = tc.sixdof(table_i)
    assert run["t_s"].shape == (n,) and run.report["accepted_steps"] > 0
    r = tc.compare(table_i)
    assert set(r.history) >= {"t_s", "alpha_theory_deg", "alpha_6dof_deg", "err_deg"}
    points = tc.sweep(ROOT / "sweeps" / "small_angle.toml")
    assert points["sixdof.angle_law"].dtype == object and points["initial.alpha_deg"].dtype == np.float64


def test_to_pandas_when_pandas_is_installed(table_i):
    pd = pytest.importorskip("pandas")
    frame = tc.compare(table_i).to_pandas()
    assert isinstance(frame, pd.DataFrame) and len(frame) == 61


def test_threads_run_at_once_and_agree(table_i):
    want = tc.compare(table_i).summary
    results, errors = [], []

    def work():
        try:
            results.append(tc.compare(table_i).summary)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(8)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not errors and len(results) == 8 and all(r == want for r in results)
