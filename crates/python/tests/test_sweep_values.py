"""From Python: a deck file named by `with_values` or a sweep's
axis is read relative to the case's own folder and replaces its deck (it
was accepted and never read), and `tc.sweep` raises SweepError, with the
command line's message, when every point failed, and otherwise returns
the columns with the failed points in them."""

import os
import re
import shutil

import numpy as np
import pytest

import tricyclic_compare as tc
from conftest import CASES, cli


def halve_deck(src, dst):
    """The deck file `src` with every cm halved, written as `dst`."""
    lines = []
    for line in src.read_text().splitlines():
        cells = line.split(",")
        try:
            cells[2] = repr(float(cells[2]) * 0.5)
        except (IndexError, ValueError):
            pass
        lines.append(",".join(cells))
    dst.write_text("\n".join(lines) + "\n")


@pytest.fixture
def decks(tmp_path):
    """A copy of cases/deck_cubic.toml in tmp_path/cases, beside its deck
    and a deck with Cm halved; the case loaded."""
    cases = tmp_path / "cases"
    (cases / "decks").mkdir(parents=True)
    shutil.copy(CASES / "deck_cubic.toml", cases / "deck_cubic.toml")
    shutil.copy(CASES / "decks" / "cubic.csv", cases / "decks" / "cubic.csv")
    halve_deck(CASES / "decks" / "cubic.csv", cases / "decks" / "half.csv")
    text = (cases / "deck_cubic.toml").read_text()
    (cases / "half.toml").write_text(text.replace('file = "decks/cubic.csv"', 'file = "decks/half.csv"'))
    return cases


def test_with_values_reads_a_deck_file_beside_the_cases_own_file(decks, monkeypatch):
    base = tc.Case.load(decks / "deck_cubic.toml")
    half = tc.Case.load(decks / "half.toml")
    # From another folder: the file is the case's folder's, not the current one's.
    monkeypatch.chdir(decks.parent)
    changed = base.with_values({"aero.deck.file": "decks/half.csv"})
    assert changed.to_dict()["aero"]["deck"] == half.to_dict()["aero"]["deck"]
    assert changed.to_dict()["aero"]["deck"] != base.to_dict()["aero"]["deck"]
    assert tc.compare(changed).summary["error"] == tc.compare(half).summary["error"]
    # As a nested dict too, and a cell of the deck set beside it applies to
    # the file's deck.
    nested = base.with_values({"aero": {"deck": {"file": "decks/half.csv"}}, "aero.deck.cm[0][10]": -4.0})
    assert nested.to_dict()["aero"]["deck"]["cm"][0][10] == -4.0
    assert nested.to_dict()["aero"]["deck"]["cm"][0][5] == half.to_dict()["aero"]["deck"]["cm"][0][5]


def test_a_case_loaded_by_a_relative_path_keeps_its_folder_after_a_chdir(decks, monkeypatch):
    monkeypatch.chdir(decks.parent)
    base = tc.Case.load("cases/deck_cubic.toml")
    text = tc.Case.from_toml((decks / "deck_cubic.toml").read_text(), folder="cases")
    monkeypatch.chdir(decks / "decks")
    half = tc.Case.load(decks / "half.toml").to_dict()["aero"]["deck"]
    for case in (base, text):
        changed = case.with_values({"aero.deck.file": "decks/half.csv"})
        assert changed.to_dict()["aero"]["deck"] == half
        # The new case keeps the folder.
        assert changed.with_values({"aero.deck.file": "decks/cubic.csv"}).to_dict()["aero"]["deck"] == base.to_dict()["aero"]["deck"]


def test_with_values_of_a_case_from_text_reads_from_its_folder_and_refuses_a_missing_file(decks):
    text = (decks / "deck_cubic.toml").read_text()
    case = tc.Case.from_toml(text, folder=decks)
    changed = case.with_values({"aero.deck.file": "decks/half.csv"})
    assert changed.to_dict()["aero"]["deck"] == tc.Case.load(decks / "half.toml").to_dict()["aero"]["deck"]
    with pytest.raises(tc.CaseError, match=r"with_values: aero.deck.file: .*none.csv: cannot read the deck"):
        case.with_values({"aero.deck.file": "decks/none.csv"})
    with pytest.raises(tc.CaseError, match=r"aero.deck.file: expected a file name in quotes, got float"):
        case.with_values({"aero.deck.file": 3.0})


def test_a_sweep_over_deck_files_gives_each_files_numbers(decks):
    base = tc.Case.load(decks / "deck_cubic.toml")
    cols = tc.sweep(
        {"name": "files", "base": base, "axes": [{"path": "aero.deck.file", "values": ["decks/cubic.csv", "decks/half.csv"]}]}
    )
    assert list(cols["aero.deck.file"]) == ["decks/cubic.csv", "decks/half.csv"]
    assert list(cols["status"]) == ["ok", "ok"]
    assert cols["exact_rel_max"][0] == tc.compare(base).summary["error"]["rel_max"]
    assert cols["exact_rel_max"][1] == tc.compare(tc.Case.load(decks / "half.toml")).summary["error"]["rel_max"]


def test_a_sweep_raises_the_command_lines_message_only_when_every_point_failed(tmp_path):
    base = tc.Case.load(CASES / "vaughn1968_tricyclic_nogravity.toml")
    spec = {"name": "all-fail", "base": base, "axes": [{"path": "aero.deck.alpha_deg", "values": [[0.0, 5.0], [0.0, 10.0]]}]}
    with pytest.raises(tc.SweepError) as e:
        tc.sweep(spec, out=tmp_path / "py")
    message = str(e.value)
    assert message.startswith("every point failed, 2 of 2 (the first: point 0: aero.deck.mach must be given (or aero.deck.file)")
    # The command line's message, word for word but for the folder.
    sweep_file = tmp_path / "all-fail.toml"
    sweep_file.write_text(
        f'name = "all-fail"\nbase = "{CASES / "vaughn1968_tricyclic_nogravity.toml"}"\n'
        '[[axes]]\npath = "aero.deck.alpha_deg"\nvalues = [[0.0, 5.0], [0.0, 10.0]]\n'
    )
    out = cli("sweep", str(sweep_file), "--out", str(tmp_path / "cli"), ok=False)
    assert out.returncode == 1
    assert out.stderr.strip() == "tricyclic-compare: error: " + message.replace(str(tmp_path / "py"), str(tmp_path / "cli"))
    # With some points failed, the columns, the failed points in them.
    cols = tc.sweep({"name": "one-fails", "base": base, "axes": [{"path": "vehicle.ix", "values": [3.37, -1.0, 2.0]}]})
    assert list(cols["status"]) == ["ok", "failed", "ok"]
    assert np.isnan(cols["exact_rel_max"][1])
    assert "vehicle.ix must be finite and > 0" in cols["message"][1]


def test_with_values_refuses_a_deck_file_that_is_no_deck_at_once(decks):
    base = tc.Case.load(decks / "deck_cubic.toml")
    os.mkfifo(decks / "fifo")
    with open(decks / "big.csv", "wb") as f:
        f.truncate(17 << 20)
    (decks / "latin1.csv").write_bytes(b"mach,alpha_deg,cm\n4,0,caf\xe9\n")
    for name, why in [
        ("fifo", "not a regular file (it is a FIFO)"),
        ("/dev/zero", "not a regular file (it is a device)"),
        ("decks", "not a regular file (it is a directory)"),
        ("big.csv", "larger than the 16 MiB limit"),
        ("latin1.csv", "not UTF-8 text"),
        # No name: the case's own folder.
        ("", "not a regular file (it is a directory)"),
    ]:
        with pytest.raises(tc.CaseError, match="aero.deck.file: .*" + re.escape(why)):
            base.with_values({"aero.deck.file": name})
