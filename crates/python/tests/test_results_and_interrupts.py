"""What the package hands back, as numpy, scipy and Jupyter users expect it:
a fit's curve, results that print and show as tables, frames indexed by the
time, the 6-DOF's report apart from its columns, the bundled cases, a
sweep's base given as a Case and its errors named by the user's keys, and
Ctrl-C that stops long work."""

import os
import re
import shutil
import signal
import threading
import time
from contextlib import contextmanager

import numpy as np
import pytest

import tricyclic_compare as tc
from conftest import CASES, ROOT, read_csv
from tricyclic_compare import CaseError, FitError, SweepError


# --- a fit returns its curve -------------------------------------------------


def test_a_fit_returns_the_fitted_angles_at_the_datas_times(table_i):
    theory = tc.theory(table_i)
    t = np.linspace(0.0, 3.0, 301)
    a, b = theory.alpha_deg(t), theory.beta_deg(t)
    fit = tc.fit(table_i, t, a, b)
    assert isinstance(fit, tc.Fit)
    assert set(fit.history) == {"t_s", "alpha_deg", "beta_deg"}
    np.testing.assert_array_equal(fit.history["t_s"], t)
    # The theory's own motion is a tricyclic motion: the fit lies on it.
    assert np.max(np.abs(fit.history["alpha_deg"] - a)) < 1e-6
    assert np.max(np.abs(fit.history["beta_deg"] - b)) < 1e-6
    # ... and between the data's times too, as Theory evaluates it.
    between = np.array([0.123, 1.5, 2.99])
    assert np.max(np.abs(fit.alpha_deg(between) - theory.alpha_deg(between))) < 1e-6
    assert np.max(np.abs(fit.beta_deg(between) - theory.beta_deg(between))) < 1e-6
    assert fit.xi(np.zeros((2, 2))).shape == (2, 2)
    # The report is fit --json's: the case's Cm_alpha comes back.
    assert fit["coefficients"]["cm_alpha"] == fit.coefficients["cm_alpha"]
    assert abs(fit.coefficients["cm_alpha"]["value"] - fit.coefficients["cm_alpha"]["case"]) < 1e-3
    assert fit["history"] == "the arrays t_s, alpha_deg, beta_deg"


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_fits_curve_refuses_a_non_finite_time(table_i, bad):
    t = np.linspace(0.0, 3.0, 61)
    theory = tc.theory(table_i)
    fit = tc.fit(table_i, t, theory.alpha_deg(t), theory.beta_deg(t))
    with pytest.raises(FitError, match=r"t_s must be finite, got .* at index 1"):
        fit.alpha_deg([0.0, bad])
    assert issubclass(FitError, ValueError)


# --- results print and show as tables ---------------------------------------


def test_every_result_has_a_repr_that_says_what_it_is_and_a_small_html_table(table_i):
    t = np.linspace(0.0, 3.0, 61)
    theory = tc.theory(table_i)
    results = [
        (table_i, r"^Case\('vaughn1968-tricyclic-3s'\)$"),
        (theory, r"^Theory\('vaughn1968-tricyclic-3s', model='vaughn1968', method='exact'\)$"),
        (tc.compare(table_i), r"^Comparison\('vaughn1968-tricyclic-3s': the report's theory holds \(0\.644%\)\)$"),
        (tc.fit(table_i, t, theory.alpha_deg(t), theory.beta_deg(t)), r"^Fit\('vaughn1968-tricyclic-3s': 61 points, Cm_alpha -30(\.0+\d*)?, "),
        (tc.identify(CASES / "reference" / "vaughn1968_appendix_a_fit.toml"), r"^Identification\('vaughn1968-appendix-a', converged: aero\.cm_alpha = -30\.00"),
        (tc.sixdof(table_i), r"^SixdofRun\('vaughn1968-tricyclic-3s': 61 samples, "),
    ]
    for obj, pattern in results:
        assert re.search(pattern, repr(obj)), repr(obj)
        page = obj._repr_html_()
        assert page.startswith("<table>") and page.endswith("</table>"), type(obj)
        assert "0x" not in repr(obj)
    assert "holds (0.644%)" in results[2][0]._repr_html_()
    assert "nutation" in theory._repr_html_() and "6.9" in theory._repr_html_()


def test_html_tables_escape_what_a_case_says(table_i):
    case = table_i.with_values({"description": "<script>alert(1)</script> & more"})
    page = case._repr_html_()
    assert "<script>" not in page and "&lt;script&gt;" in page


# --- frames -------------------------------------------------------------------


def test_to_pandas_is_indexed_by_the_time(table_i):
    pd = pytest.importorskip("pandas")
    result = tc.compare(table_i)
    frame = result.to_pandas()
    assert frame.index.name == "t_s" and "t_s" not in frame.columns
    np.testing.assert_array_equal(frame.index.to_numpy(), result.history["t_s"])
    assert frame.loc[0.0, "alpha_6dof_deg"] == pytest.approx(10.0)
    assert tc.theory(table_i).to_pandas().index.name == "t_s"
    run = tc.sixdof(table_i)
    assert run.to_pandas().index.name == "t_s"
    # The 6-DOF's columns are a mapping of arrays, its report apart.
    frame = pd.DataFrame(run)
    assert "report" not in frame.columns and len(frame) == 61
    assert list(frame.columns) == list(run.history)


def test_the_sixdof_report_is_apart_from_its_columns(table_i):
    run = tc.sixdof(table_i)
    assert "report" not in run and "report" not in list(run)
    assert all(isinstance(run[k], np.ndarray) for k in run)
    assert run.report["accepted_steps"] > 0


# --- the bundled cases ------------------------------------------------------------


def test_the_bundled_cases_are_the_repositorys():
    names = tc.cases.names()
    assert names == sorted(p.stem for p in CASES.glob("*.toml"))
    for name in names:
        assert tc.cases.load(name).to_dict() == tc.Case.load(CASES / f"{name}.toml").to_dict(), name
    # The case's own name, with dashes, finds it too.
    assert tc.cases.load("vaughn1968-tricyclic").name == "vaughn1968-tricyclic"
    # Files other files name come along: a deck, a fit file's histories.
    assert tc.cases.load("deck_rocket").to_dict() == tc.Case.load(CASES / "deck_rocket.toml").to_dict()
    got = tc.identify(tc.cases.path("reference/vaughn1968_appendix_a_fit.toml"))
    want = tc.identify(CASES / "reference" / "vaughn1968_appendix_a_fit.toml")
    got.report.pop("fit_file"), want.report.pop("fit_file")
    assert got.report == want.report


def test_an_unknown_bundled_case_is_named_with_the_list():
    with pytest.raises(CaseError, match=r"no bundled case or file 'tricyclic'.*vaughn1968_tricyclic"):
        tc.cases.load("tricyclic")
    with pytest.raises(TypeError, match="cases.path: name must be a str"):
        tc.cases.load(3)


# --- sweeps given as dicts ----------------------------------------------------------


def small_sweep(base):
    return {
        "name": "alpha",
        "base": base,
        "axes": [{"path": "initial.alpha_deg", "values": np.linspace(2.0, 10.0, 3)}],
    }


def test_a_case_is_a_sweeps_base():
    case = tc.Case.load(CASES / "vaughn1968_tricyclic.toml")
    from_case = tc.sweep(small_sweep(case))
    from_path = tc.sweep(small_sweep(str(CASES / "vaughn1968_tricyclic.toml")))
    for k in from_path:
        a, b = from_case[k], from_path[k]
        if a.dtype == object:
            assert list(a) == list(b), k
        else:
            np.testing.assert_array_equal(a, b, err_msg=k)
    # ... and a case changed in Python, not in any file.
    changed = tc.sweep(small_sweep(case.with_values({"aero.cm_alpha": -20.0})))
    assert not np.array_equal(changed["exact_rel_max"], from_case["exact_rel_max"])


@pytest.mark.parametrize(
    "change, words",
    [
        (lambda s: s["axes"][0].update(values=[1.0, "a"]), r'^sweep: axes\[0\] = "a": initial\.alpha_deg: invalid type: string "a", expected f64$'),
        (lambda s: s["axes"][0].update(valuez=[1.0]), r"^sweep: axes\[0\]\.valuez: unknown field `valuez`"),
        (lambda s: s["axes"][0].update(values=[None]), r"^sweep\.axes\[0\]\.values\[0\]: None is not a value"),
        (lambda s: s["axes"][0].update(values=[np.nan]), r"^sweep: axes\[0\]: axis `initial\.alpha_deg`: every value must be finite, got not a number$"),
        (lambda s: s.update(name=7), r"^sweep: name: invalid type: integer `7`, expected a string$"),
        (lambda s: s.update(base="no/such/case.toml"), r"^sweep: the base case: .*no/such/case\.toml: cannot read the case file"),
        (lambda s: s.pop("base"), r"^sweep: base must be given \(a case, or a case file's path\)$"),
    ],
)
def test_sweep_dict_errors_are_sweep_errors_naming_the_users_keys(change, words):
    spec = small_sweep(tc.Case.load(CASES / "vaughn1968_tricyclic.toml"))
    spec["axes"] = [dict(spec["axes"][0])]
    spec["axes"][0]["values"] = list(spec["axes"][0]["values"])
    change(spec)
    with pytest.raises(SweepError) as e:
        tc.sweep(spec)
    message = str(e.value)
    assert re.search(words, message), message
    # Never the text the package made of the dict.
    assert "<dict>" not in message and "line " not in message


def test_sweep_arguments_of_the_wrong_type_are_type_errors():
    with pytest.raises(TypeError, match="sweep: spec must be a sweep file's path or a dict"):
        tc.sweep(42)
    with pytest.raises(TypeError, match="sweep: base must be a Case or a case file's path, got int"):
        tc.sweep({"name": "x", "base": 3, "axes": []})
    with pytest.raises(TypeError, match="resume=True needs out"):
        tc.sweep(ROOT / "sweeps" / "small_angle.toml", resume=True)


# --- Ctrl-C -------------------------------------------------------------------


@contextmanager
def ctrl_c_after(seconds):
    """SIGINT to this process (as Ctrl-C sends it) after ``seconds``; yields
    a dict that holds, once sent, the time it was sent."""
    sent = {}

    def fire():
        sent["t"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(seconds, fire)
    timer.start()
    try:
        yield sent
    finally:
        timer.cancel()


def interrupted_within_half_a_second(work, after=0.3):
    """``work()`` is interrupted by Ctrl-C sent ``after`` s into it,
    raising KeyboardInterrupt within 0.5 s of the signal."""
    with ctrl_c_after(after) as sent:
        with pytest.raises(KeyboardInterrupt):
            work()
        waited = time.monotonic() - sent["t"]
    assert waited < 0.5, f"KeyboardInterrupt {waited:.3f} s after Ctrl-C"


def long_sweep(points):
    n = int(np.sqrt(points))
    return {
        "name": "long",
        "base": str(CASES / "vaughn1968_tricyclic.toml"),
        "axes": [
            {"path": "initial.alpha_deg", "linspace": [1.0, 10.0, n]},
            {"path": "flight.spin_rad_s", "linspace": [20.0, 40.0, n]},
        ],
    }


def test_ctrl_c_stops_a_sweep_which_resumes_to_the_uninterrupted_points(tmp_path):
    spec = long_sweep(20_000)
    interrupted_within_half_a_second(lambda: tc.sweep(spec, out=tmp_path / "cut", threads=2))
    # What it had done is kept, as an interrupted command's journal.
    journal = (tmp_path / "cut" / "points.journal.csv").read_text().splitlines()
    assert 10 < len(journal) < 20_000
    assert not (tmp_path / "cut" / "points.csv").exists()
    resumed = tc.sweep(spec, out=tmp_path / "cut", threads=2, resume=True)
    whole = tc.sweep(spec, out=tmp_path / "whole", threads=2)
    assert len(resumed["index"]) == 19_881
    assert (tmp_path / "cut" / "points.csv").read_bytes() == (tmp_path / "whole" / "points.csv").read_bytes()
    np.testing.assert_array_equal(resumed["exact_rel_max"], whole["exact_rel_max"])


def test_ctrl_c_stops_a_sweep_without_out_and_leaves_no_scratch_folder():
    scratch = lambda: {p for p in os.listdir(os.environ.get("TMPDIR", "/tmp")) if p.startswith(f"tricyclic-compare-py-{os.getpid()}-")}
    before = scratch()
    interrupted_within_half_a_second(lambda: tc.sweep(long_sweep(20_000), threads=2))
    assert scratch() == before


def test_ctrl_c_stops_a_long_comparison(table_i):
    case = table_i.with_values({"run.t_end_s": 600.0, "run.dt_s": 0.01})
    interrupted_within_half_a_second(lambda: tc.compare(case))


def test_ctrl_c_stops_a_long_fit(table_i):
    t = np.linspace(0.0, 3.0, 3_000_001)
    theory = tc.theory(table_i)
    a, b = theory.alpha_deg(t), theory.beta_deg(t)
    interrupted_within_half_a_second(lambda: tc.fit(table_i, t, a, b), after=0.1)


def test_ctrl_c_stops_an_identification(tmp_path):
    # The synthetic range flights, each 6-DOF run made slow by fixed
    # RK4 steps, so that the identification takes many seconds.
    shutil.copytree(CASES / "range", tmp_path / "range")
    fit_file = tmp_path / "range" / "shell_fit.toml"
    text = fit_file.read_text().replace('set = { "initial.alpha_deg"', 'set = { "sixdof.method" = "rk4", "sixdof.rk4_steps_per_output" = 300, "initial.alpha_deg"')
    fit_file.write_text(text)
    interrupted_within_half_a_second(lambda: tc.identify(fit_file))


@pytest.mark.parametrize(
    "name, units",
    [("vaughn1968_tricyclic", ["speed_fps", "dynamic_pressure_psf", "x_ft", "y_ft", "z_ft"]),
     ("spin_stabilised_shell", ["speed_mps", "dynamic_pressure_pa", "x_m", "y_m", "z_m"])],
)
def test_the_sixdof_columns_carry_their_units_by_the_cases_units(name, units):
    run = tc.sixdof(tc.cases.load(name))
    assert [c for c in run if c.startswith(("speed", "dynamic_pressure", "x_", "y_", "z_"))] == units
    # Every other column names its unit as a suffix too.
    assert all(c.endswith(("_s", "_deg", "_rad_s", "_fps", "_mps", "_psf", "_pa", "_ft", "_m")) for c in run), list(run)


def test_a_fit_that_fails_its_own_checks_raises_with_the_report():
    # The limit-cycle shell's 6-DOF: a motion the tricyclic form has no
    # limit cycle for; `fit` exits 1 on it, Python raises.
    case = tc.cases.load("limit_cycle_shell")
    run = tc.sixdof(case)
    with pytest.raises(FitError, match=r"^the fit failed: the gyroscopic check fails: .*times the data's noise") as e:
        tc.fit(case, run["t_s"], run["xi_alpha_deg"], run["xi_beta_deg"])
    assert e.value.report["ok"] is False
    assert abs(e.value.report["coefficients"]["cm_alpha"]["value"] - 3.0) > 1.0
