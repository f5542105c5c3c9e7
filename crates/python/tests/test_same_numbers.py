"""Every function gives what the command line gives on the same inputs, to
the bit: the reports equal the command's JSON, the arrays its CSV columns."""

import json

import numpy as np

import tricyclic_compare as tc
from conftest import CASES, ROOT, assert_same_columns, cli, read_csv


def test_theory_is_theory_json_and_csv(tmp_path):
    case_file = CASES / "vaughn1968_tricyclic_3s.toml"
    for model, method in [("vaughn1968", "exact"), ("vaughn1968", "epicyclic"), ("extended", "exact")]:
        out = cli("theory", str(case_file), "--model", model, "--method", method, "--json",
                  "--csv", str(tmp_path / "t.csv"))
        t = tc.theory(tc.Case.load(case_file), model=model, method=method)
        assert t.report == json.loads(out.stdout)
        assert_same_columns(t.history, read_csv(tmp_path / "t.csv"))


def test_theory_xi_at_the_grid_is_the_closed_form():
    case = tc.Case.load(CASES / "vaughn1968_tricyclic_3s.toml")
    t = tc.theory(case)
    xi = t.xi(t.history["t_s"])
    assert xi.dtype == np.complex128 and xi.shape == t.history["t_s"].shape
    # The grid's recurrence and the direct closed form agree to rounding.
    assert np.max(np.abs(np.degrees(xi.imag) - t.history["alpha_deg"])) < 1e-9
    ext = tc.theory(case, model="extended")
    # On the grid the times lie on (its spacing from their smallest gap).
    got = np.degrees(ext.xi(ext.history["t_s"]).imag)
    assert np.max(np.abs(got - ext.history["alpha_deg"])) < 1e-9


def test_sixdof_is_sixdof_json_and_csv(tmp_path):
    case_file = CASES / "mass_asymmetry.toml"
    out = cli("sixdof", str(case_file), "--json", "--csv", str(tmp_path / "s.csv"))
    run = tc.sixdof(tc.Case.load(case_file))
    assert run.report == json.loads(out.stdout)
    assert_same_columns(dict(run), read_csv(tmp_path / "s.csv"))


def test_compare_is_runs_summary_and_history(tmp_path):
    for name in ["vaughn1968_tricyclic_3s.toml", "deck_rocket.toml"]:
        case = tc.Case.load(CASES / name)
        cli("run", str(CASES / name), "--out", str(tmp_path))
        folder = tmp_path / case.name
        r = tc.compare(case)
        assert r.summary == json.loads((folder / "summary.json").read_text())
        assert_same_columns(r.history, read_csv(folder / "history.csv"))


def test_fit_is_fit_json_with_gaps(tmp_path):
    history = tmp_path / "h.csv"
    rows = ["t_s,alpha_deg,beta_deg"]
    t = np.arange(0.0, 3.0, 0.013)
    case = tc.Case.load(CASES / "vaughn1968_tricyclic_3s.toml")
    xi = tc.theory(case).xi(t)
    a, b = np.degrees(xi.imag), np.degrees(xi.real)
    rng = np.random.default_rng(5)
    a = a + rng.normal(0, 0.01, a.shape)
    b = b + rng.normal(0, 0.01, b.shape)
    a[10:14] = np.nan
    b[40] = np.nan
    keep = np.ones(t.shape, bool)
    keep[100:120] = False  # a gap
    for ti, ai, bi in zip(t[keep], a[keep], b[keep]):
        cell = lambda v: "" if np.isnan(v) else repr(float(v))
        rows.append(f"{float(ti)!r},{cell(ai)},{cell(bi)}")
    history.write_text("\n".join(rows) + "\n")
    out = cli("fit", str(CASES / "vaughn1968_tricyclic_3s.toml"), "--history", str(history), "--json")
    got = tc.fit(case, t[keep], a[keep], b[keep]).report
    want = json.loads(out.stdout)
    # The history's name is the only difference: a file there, arrays here.
    assert want.pop("history") == str(history) and got.pop("history") == "the arrays t_s, alpha_deg, beta_deg"
    assert got == want


def test_sweep_is_points_csv(tmp_path):
    sweep_file = ROOT / "sweeps" / "small_angle.toml"
    cli("sweep", str(sweep_file), "--out", str(tmp_path / "cli"))
    for threads in (1, 2):
        cols = tc.sweep(sweep_file, threads=threads)
        assert_same_columns(cols, read_csv(tmp_path / "cli" / "points.csv"))


def test_sweep_from_a_dict_is_the_files():
    sweep_file = ROOT / "sweeps" / "small_angle.toml"
    spec = {
        "name": "small-angle",
        "description": "Table I vehicle, gravity off: rel_max against alpha0 from 1 to 40 deg, both angle laws",
        "base": str(ROOT / "cases" / "vaughn1968_tricyclic_nogravity.toml"),
        "axes": [
            {"path": "sixdof.angle_law", "values": ["linear-total-angle", "sine"]},
            {"path": "initial.alpha_deg", "linspace": [1.0, 40.0, 40]},
        ],
    }
    assert_same_columns(tc.sweep(spec), tc.sweep(sweep_file))


def test_identify_is_identify_json():
    fit_file = CASES / "reference" / "vaughn1968_appendix_a_fit.toml"
    out = cli("identify", "cases/reference/vaughn1968_appendix_a_fit.toml", "--json")
    got = tc.identify(fit_file).report
    want = json.loads(out.stdout)
    assert want.pop("fit_file") == "cases/reference/vaughn1968_appendix_a_fit.toml"
    got.pop("fit_file")
    assert got == want and got["converged"]


def test_a_case_with_values_is_the_sweeps_point():
    base = tc.Case.load(CASES / "vaughn1968_tricyclic_nogravity.toml")
    case = base.with_values({"initial.alpha_deg": 12.0, "sixdof.angle_law": "sine"})
    points = tc.sweep(ROOT / "sweeps" / "small_angle.toml")
    k = int(np.flatnonzero((points["initial.alpha_deg"] == 12.0) & (points["sixdof.angle_law"] == "sine"))[0])
    rel = tc.compare(case).summary["error"]["rel_max"]
    assert points["exact_rel_max"][k] == rel


def test_a_case_round_trips_through_toml_and_dict():
    case = tc.Case.load(CASES / "deck_cubic.toml")
    again = tc.Case.from_toml(case.to_toml())
    assert again.to_dict() == case.to_dict()
    assert tc.Case.from_dict(case.to_dict()).to_dict() == case.to_dict()
    assert tc.compare(again).summary == tc.compare(case).summary
