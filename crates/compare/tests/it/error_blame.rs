//! Every error names the field or cell at fault and the rule it breaks,
//! not a neighbour: a deck's scale factor that overflows (not the ordinary
//! cell it multiplies), a value of the wrong type inside an inline deck (its
//! cell and its row's line, not the table's header), an angle beyond 90 deg
//! in a deck file (not a "missing grid pair" of the grid it would make), and
//! the atmosphere's bounds in the case's own length unit.

use crate::common::{case, run, s, scratch, stderr};
use std::path::{Path, PathBuf};

/// `text` as `dir/name`, with the bundled decks beside it.
fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let decks = dir.join("decks");
    if !decks.exists() {
        std::fs::create_dir_all(&decks).unwrap();
        for f in ["cubic.csv", "cubic_magnus.csv"] {
            std::fs::copy(case("decks").join(f), decks.join(f)).unwrap();
        }
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// The one error line of `theory FILE`.
fn theory_error(path: &Path) -> String {
    let o = run(&["theory", s(path)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    stderr(&o).trim_end().to_owned()
}

/// The line (from 1) of `text` holding `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

fn bundled(name: &str) -> String {
    std::fs::read_to_string(case(name)).unwrap()
}

#[test]
fn an_overflowing_deck_scale_is_blamed_on_the_scale_not_on_the_cell() {
    let dir = scratch("blame-scale");
    let text = bundled("deck_cubic.toml").replace(
        "file = \"decks/cubic.csv\"      # Cm against Mach and alpha_t, one Mach row",
        "file = \"decks/cubic.csv\"\n\n[aero.deck.scale]\ncm = 1e308",
    );
    let line = line_of(&text, "cm = 1e308");
    let e = theory_error(&write(&dir, "x.toml", &text));
    assert!(
        e.contains(&format!(
            "x.toml: line {line}: aero.deck.scale.cm must be small enough that every scaled value is finite: \
             it takes the deck's cm value -2.128421195 (at mach 4, alpha_deg 4) beyond the range of a double, got 1e308"
        )),
        "{e}"
    );
    // Not the cell, which holds an ordinary number.
    assert!(!e.contains("decks/cubic.csv: line"), "{e}");
}

#[test]
fn a_wrongly_typed_deck_cell_names_its_cell_and_its_rows_line() {
    let dir = scratch("blame-deck-type");
    let text =
        bundled("deck_rocket.toml").replacen("[0.0, 0.4087, 0.8321,", "[0.0, \"x\", 0.8321,", 1);
    let path = write(&dir, "x.toml", &text);
    let line = line_of(&text, "\"x\"");
    let e = theory_error(&path);
    assert!(
        e.ends_with(&format!(
            "x.toml: line {line}, in [aero.deck]: aero.deck.cn[1][1]: invalid type: string \"x\", expected f64"
        )),
        "{e}"
    );
    // A scale factor of the wrong type is named as the scale's key.
    let text = bundled("deck_cubic.toml").replace(
        "file = \"decks/cubic.csv\"      # Cm against Mach and alpha_t, one Mach row",
        "file = \"decks/cubic.csv\"\n\n[aero.deck.scale]\ncm = \"big\"",
    );
    let line = line_of(&text, "cm = \"big\"");
    let e = theory_error(&write(&dir, "y.toml", &text));
    assert!(
        e.ends_with(&format!(
            "y.toml: line {line}, in [aero.deck]: aero.deck.scale.cm: invalid type: string \"big\", expected f64"
        )),
        "{e}"
    );
}

#[test]
fn a_deck_files_angle_beyond_90_deg_is_named_not_a_missing_grid_pair() {
    let dir = scratch("blame-deck-axis");
    std::fs::create_dir_all(dir.join("decks")).unwrap();
    std::fs::write(
        dir.join("decks/two.csv"),
        "mach,alpha_deg,cm\n1.0,0.0,0.0\n1.0,5.0,-1.0\n1.0,10.0,-2.0\n2.0,0.0,0.0\n2.0,1e308,-1.0\n2.0,10.0,-2.0\n",
    )
    .unwrap();
    let text = bundled("deck_cubic.toml").replace("decks/cubic.csv", "decks/two.csv");
    let e = theory_error(&write(&dir, "x.toml", &text));
    assert!(
        e.ends_with("decks/two.csv: line 6: column alpha_deg: must be at most 90 deg, got 1e308"),
        "{e}"
    );
    assert!(!e.contains("no row for"), "{e}");
    std::fs::write(
        dir.join("decks/two.csv"),
        "mach,alpha_deg,cm\n1.0,0.0,0.0\n1.0,5.0,-1.0\n-2.0,0.0,0.0\n-2.0,5.0,-1.0\n",
    )
    .unwrap();
    let e = theory_error(&dir.join("x.toml"));
    assert!(
        e.ends_with("decks/two.csv: line 4: column mach: must be > 0, got -2"),
        "{e}"
    );
}

#[test]
fn the_atmospheres_bounds_are_said_in_the_cases_length_unit() {
    let dir = scratch("blame-altitude");
    // deck-rocket climbs through the ISA atmosphere from 60,000 ft; over
    // 10 s it leaves the model's top, 20 km = 65,617 ft.
    let o = run(&[
        "theory",
        s(&case("deck_rocket.toml")),
        "--model",
        "extended",
        "--t-end",
        "10",
    ]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(
        e.contains("inside the ISA 1976 model (-3281 ft to 65617 ft; altitude in ft), got 656"),
        "{e}"
    );
    assert!(!e.contains("20000 m"), "{e}");
    let _ = dir;
}
