//! Aerodynamic decks in case files (`[aero.deck]`, docs/model.md §11.3):
//! the inline and file forms give the same bytes; every broken rule is one
//! error naming the file, the column, the row and the rule; a deck and the
//! same coefficient elsewhere is an error naming both; a deck linear in the
//! angle flies as the Mach table of its slopes; the cubic deck flies as the
//! cubic case it samples; sweeps scale a column by its path.

use crate::common::{bin, case, s, scratch, stderr};
use case::ValidCase;
use std::path::Path;
use tricyclic::TimeGrid;

/// The largest |xi_a - xi_b| of two 6-DOF runs of `a` and `b` on `grid`,
/// over the largest |xi_b|.
fn sixdof_gap(a: &ValidCase, b: &ValidCase, grid: &TimeGrid) -> f64 {
    let (ra, rb) = (
        a.simulator().run(grid).unwrap(),
        b.simulator().run(grid).unwrap(),
    );
    let scale = rb.samples.iter().map(|x| x.xi.norm()).fold(0.0, f64::max);
    ra.samples
        .iter()
        .zip(&rb.samples)
        .map(|(x, y)| (x.xi - y.xi).norm())
        .fold(0.0, f64::max)
        / scale
}

/// The deck file's rows, as the inline form writes them.
fn inline_from_csv(csv_path: &Path) -> String {
    let text = std::fs::read_to_string(csv_path).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let alpha: Vec<String> = rows.iter().map(|r| format!("{:?}", r[1])).collect();
    let cm: Vec<String> = rows.iter().map(|r| format!("{:?}", r[2])).collect();
    format!(
        "[aero.deck]\nmach = [4.0]\nalpha_deg = [{}]\ncm = [[{}]]\n",
        alpha.join(", "),
        cm.join(", ")
    )
}

/// The bundled cubic deck, read from its CSV file and written inline: the
/// `run` command writes the same bytes for both (history.csv and
/// summary.json).
#[test]
fn inline_and_file_decks_give_byte_identical_results() {
    let dir = scratch("deck_inline_file");
    let text = std::fs::read_to_string(case("deck_cubic.toml")).unwrap();
    let inline = inline_from_csv(&case("decks/cubic.csv"));
    let start = text.find("[aero.deck]").unwrap();
    let end = text.find("[flight]").unwrap();
    let inline_text = format!("{}{inline}\n{}", &text[..start], &text[end..]);
    std::fs::create_dir_all(dir.join("inline")).unwrap();
    let inline_case = dir.join("inline/deck_cubic.toml");
    std::fs::write(&inline_case, inline_text).unwrap();
    for (which, path) in [("file", case("deck_cubic.toml")), ("inline", inline_case)] {
        let out = dir.join(format!("out_{which}"));
        let o = bin()
            .args(["run", s(&path), "--out", s(&out)])
            .output()
            .unwrap();
        assert!(o.status.success(), "{which}: {}", stderr(&o));
    }
    for file in ["history.csv", "summary.json"] {
        let a = std::fs::read(dir.join("out_file/deck-cubic").join(file)).unwrap();
        let b = std::fs::read(dir.join("out_inline/deck-cubic").join(file)).unwrap();
        assert!(a == b, "{file} differs between the file and inline decks");
    }
}

/// On one Mach row the deck is read by the alpha table's monotone cubic: the
/// deck case's 6-DOF run is the alpha-table case's to the bit, and within
/// 1e-5 of the cubic case whose law both sample (measured 2.6e-6).
#[test]
fn the_cubic_deck_flies_as_the_cubic_case_it_samples() {
    let deck = ValidCase::load(case("deck_cubic.toml")).unwrap();
    let table = ValidCase::load(case("alpha_table_cubic.toml")).unwrap();
    let cubic = ValidCase::load(case("cubic_static_moment.toml")).unwrap();
    let grid = TimeGrid::new(0.0, 1.1, 0.01).unwrap();
    assert_eq!(sixdof_gap(&deck, &table, &grid), 0.0);
    let gap = sixdof_gap(&deck, &cubic, &grid);
    eprintln!("6-DOF deck vs cubic: {gap:e}");
    assert!(gap < 1e-5, "{gap}");
}

/// The Mach-table climb with its Cm_alpha(M) and C_A(M) columns written
/// as a deck linear in alpha_t (cm = Cm_alpha(M) alpha_t, c_axial the same at
/// every angle): the 6-DOF runs agree to 1e-9 of the motion. The extended
/// theory of the deck is its quasi-linear step, the amplitude equations
/// (docs/model.md §23), whose laws here are the deck's slopes at 0; that of
/// the table is the linear piecewise scheme (§18). The two solve the same
/// linear equation, the first with arms carried to first order in the
/// roots' rates: they agree to 3e-4 of the motion (measured 1.43e-4), and
/// meet the 6-DOF to 3.86e-4 and 3.73e-4.
#[test]
fn a_deck_linear_in_alpha_gives_the_mach_table_case() {
    let text = std::fs::read_to_string(case("mach_table_climb.toml")).unwrap();
    let table = ValidCase::parse(&text, case("mach_table_climb.toml")).unwrap();
    let t = table.aero.mach_table.clone().unwrap();
    let alpha = [0.0, 2.0, 5.0, 10.0, 20.0];
    let rows = |f: &dyn Fn(usize, f64) -> f64| {
        let r: Vec<String> = (0..t.mach.len())
            .map(|i| {
                let v: Vec<String> = alpha
                    .iter()
                    .map(|&a: &f64| format!("{:?}", f(i, a.to_radians())))
                    .collect();
                format!("[{}]", v.join(", "))
            })
            .collect();
        format!("[{}]", r.join(", "))
    };
    let cm = t.columns.cm_alpha.clone().unwrap();
    let ca = t.columns.c_axial.clone().unwrap();
    let deck = format!(
        "[aero.deck]\nmach = {:?}\nalpha_deg = {:?}\ncm = {}\nc_axial = {}\n",
        t.mach,
        alpha,
        rows(&|i, a| cm[i] * a),
        rows(&|i, _| ca[i])
    );
    let start = text.find("[aero.mach_table]").unwrap();
    let end = text.find("[flight]").unwrap();
    let deck_text = format!("{}{deck}\n{}", &text[..start], &text[end..]);
    let deck = ValidCase::parse(&deck_text, case("mach_table_climb.toml")).unwrap();
    let grid = *table.grid();
    let gap = sixdof_gap(&deck, &table, &grid);
    eprintln!("6-DOF linear deck vs Mach table: {gap:e}");
    assert!(gap < 1e-9, "{gap}");
    let extended = |c: &ValidCase| {
        tricyclic::budget::extended(c.theory(), &grid, tricyclic::Method::Exact, c.segments())
            .unwrap()
    };
    let (a, b) = (extended(&deck), extended(&table));
    let scale = b.iter().map(|x| x.norm()).fold(0.0, f64::max);
    let theory_gap = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
        / scale;
    eprintln!("extended theory, linear deck vs Mach table: {theory_gap:e}");
    assert!(theory_gap < 3e-4, "{theory_gap}");
}

/// The rocket case with its `[aero.deck]` (to `[flight]`) replaced, and a
/// scalar Cm_alpha when the new deck has no `cm`.
fn with_deck(deck: &str) -> String {
    let mut text = std::fs::read_to_string(case("deck_rocket.toml")).unwrap();
    if !deck.contains("\ncm = ") {
        text = text.replacen("[aero]\n", "[aero]\ncm_alpha = -30.0\n", 1);
    }
    let start = text.find("[aero.deck]").unwrap();
    let end = text.find("[flight]").unwrap();
    format!("{}{deck}\n{}", &text[..start], &text[end..])
}

fn parse_err(text: &str) -> String {
    crate::common::case_error_without_line(text)
}

#[test]
fn bad_inline_decks_name_the_field_the_row_and_the_rule() {
    let cases = [
        (
            "mach = [2.0, 3.0]\nalpha_deg = [0.0, 10.0]\ncm = [[0.0, -5.0], [0.1, -4.0]]",
            "cases/x.toml: aero.deck.cm[1][0] must be 0 at alpha_t = 0",
        ),
        (
            "mach = [2.0, 3.0]\nalpha_deg = [0.0, 10.0]\ncn = [[0.0, 2.0], [0.0, nan]]",
            "cases/x.toml: aero.deck.cn[1][1] must be finite, got not a number",
        ),
        (
            "mach = [2.0, 3.0]\nalpha_deg = [0.0, 10.0]\nc_axial = [[0.4, 0.5]]",
            "cases/x.toml: aero.deck.c_axial must be one row per Mach number, got 1 values",
        ),
        (
            "mach = [3.0, 2.0]\nalpha_deg = [0.0, 10.0]\nc_axial = [[0.4, 0.5], [0.4, 0.5]]",
            "cases/x.toml: aero.deck.mach[1] must be greater than the entry before it",
        ),
        (
            "mach = [2.0]\nalpha_deg = [0.0, 95.0]\nc_axial = [[0.4, 0.5]]",
            "cases/x.toml: aero.deck.alpha_deg[1] must be at most 90 deg, got 95",
        ),
        (
            "mach = [2.0]\nalpha_deg = [0.0, 10.0]\nc_axial = [[0.4, 0.5]]\n[aero.deck.scale]\ncn = 2.0",
            "cases/x.toml: aero.deck.scale.cn: the deck has no cn column to scale",
        ),
        (
            "mach = [2.0]\nalpha_deg = [0.0, 10.0]\nc_axial = [[0.4, 0.5]]\nfile = \"d.csv\"",
            "cases/x.toml: aero.deck.file and aero.deck.mach: give the deck inline or from a file, not both",
        ),
    ];
    for (deck, want) in cases {
        let e = parse_err(&with_deck(&format!("[aero.deck]\n{deck}")));
        assert!(e.starts_with(want), "{deck}:\n{e}");
    }
    // A misspelt key, a file that is not a name: the key and the table.
    for (deck, want) in [
        (
            "mach = [2.0]\nalpha_deg = [0.0, 10.0]\ncm_magus = [[0.0, 0.1]]",
            "unknown field `cm_magus`, expected one of `mach`",
        ),
        (
            "file = 3",
            "in [aero.deck]: file: expected a file name in quotes",
        ),
    ] {
        let e = parse_err(&with_deck(&format!("[aero.deck]\n{deck}")));
        assert!(e.contains(want), "{deck}:\n{e}");
        assert!(!e.contains("DeckData"), "{e}");
    }
}

/// A deck column beside its coefficient's scalar, Mach-table column, cubic
/// term, alpha table or the sine law is one error naming both fields.
#[test]
fn a_deck_column_and_the_same_coefficient_elsewhere_is_an_error_naming_both() {
    let rocket = std::fs::read_to_string(case("deck_rocket.toml")).unwrap();
    let edits: [(&str, &str, &[&str]); 5] = [
        (
            "[aero]\n",
            "[aero]\ncm_alpha = -30.0\n",
            &["aero.cm_alpha", "aero.deck.cm"],
        ),
        (
            "[aero]\n",
            "[aero]\ncm_alpha3 = -100.0\n",
            &["aero.cm_alpha3", "aero.deck.cm"],
        ),
        (
            "[aero]\n",
            "[aero]\nc_axial = 0.3\n",
            &["aero.c_axial", "aero.deck.c_axial"],
        ),
        (
            "[flight]\n",
            "[aero.mach_table]\nmach = [1.0, 2.0]\ncm_q_plus_alphadot = [-1400.0, -1300.0]\n\n[flight]\n",
            &[
                "aero.mach_table.cm_q_plus_alphadot",
                "aero.deck.cm_q_plus_alphadot",
            ],
        ),
        (
            "[sixdof]\n",
            "[sixdof]\nangle_law = \"sine\"\n",
            &["sixdof.angle_law", "aero.deck.cm", "angle law"],
        ),
    ];
    for (from, to, names) in edits {
        let e = parse_err(&rocket.replacen(from, to, 1));
        for n in names {
            assert!(e.contains(n), "{to}: `{n}` not in {e}");
        }
    }
}

/// A deck file's errors name the case, the deck file, its line, the column
/// and the rule.
#[test]
fn bad_deck_files_name_the_file_the_line_the_column_and_the_rule() {
    let dir = scratch("deck_files");
    let base = std::fs::read_to_string(case("deck_cubic.toml")).unwrap();
    let case_path = dir.join("c.toml");
    std::fs::write(&case_path, base.replace("decks/cubic.csv", "d.csv")).unwrap();
    let cases = [
        (
            "mach,alpha_deg,cm\n4,0,0\n4,10,abc\n",
            "d.csv: line 3: column cm: `abc` is not a number",
        ),
        (
            "mach,alpha_deg,cm\n4,0,0\n4,10,-5\n5,0,0\n",
            "d.csv: no row for mach 5, alpha_deg 10",
        ),
        (
            "mach,alpha_deg,cm\n4,0,0\n4,10,-5\n4,10,-5\n",
            "d.csv: line 4: repeats mach 4, alpha_deg 10 of line 3",
        ),
        (
            "# provenance\nmach,alpha_deg,cm\n4,0,0.5\n4,10,-5\n",
            "d.csv: line 3: column cm: must be 0 at alpha_t = 0 (a symmetric body has no force or moment there), got 0.5 (at mach 4, alpha_deg 0)",
        ),
        (
            "mach,alpha_deg,cm_magus\n4,0,0\n",
            "d.csv: line 1: column `cm_magus` is not a deck column",
        ),
    ];
    for (csv, want) in cases {
        std::fs::write(dir.join("d.csv"), csv).unwrap();
        let e = ValidCase::load(&case_path).unwrap_err().to_string();
        assert!(e.contains("c.toml: line"), "{e}");
        assert!(e.contains("aero.deck.file: "), "{e}");
        assert!(e.contains(want), "{csv}:\n{e}");
    }
    std::fs::remove_file(dir.join("d.csv")).unwrap();
    let e = ValidCase::load(&case_path).unwrap_err().to_string();
    assert!(e.contains("d.csv: cannot read the deck"), "{e}");
}

/// A sweep scales a deck column by its path, `aero.deck.scale.cm`, over a
/// base whose deck is a file: a stiffer static moment lowers the
/// gyroscopic stability factor S_g = P^2/(4 M_alpha) in proportion, and
/// every point runs.
#[test]
fn a_sweep_scales_a_deck_column_by_its_path() {
    let dir = scratch("deck_sweep");
    let sweep = dir.join("s.toml");
    std::fs::write(
        &sweep,
        format!(
            "name = \"deck-scale\"\nbase = \"{}\"\n[[axes]]\npath = \"aero.deck.scale.cm\"\nvalues = [0.5, 1.0, 2.0]\n",
            s(&case("deck_cubic.toml"))
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let o = crate::common::sweep(&sweep, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let points = std::fs::read_to_string(out.join("points.csv")).unwrap();
    let rows: Vec<&str> = points.lines().collect();
    assert_eq!(rows.len(), 4, "{points}");
    let header: Vec<&str> = rows[0].split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (status, sg) = (col("status"), col("s_g"));
    let s_g: Vec<f64> = rows[1..]
        .iter()
        .map(|r| {
            let f: Vec<&str> = r.split(',').collect();
            assert_eq!(f[status], "ok", "{r}");
            f[sg].parse().unwrap()
        })
        .collect();
    // S_g is 1/scale times the base's (the slope at 0 scales with cm).
    assert!((s_g[0] / s_g[1] - 2.0).abs() < 1e-9, "{s_g:?}");
    assert!((s_g[2] / s_g[1] - 0.5).abs() < 1e-9, "{s_g:?}");
}

/// A flight that leaves the deck's Mach numbers or goes beyond its last
/// angle is warned of, with the range flown; the bundled deck rocket, inside
/// both (Mach 1.99-2.07 in a deck of 1.5-3, 10 deg of motion in 20), is not.
#[test]
fn leaving_the_deck_is_a_warning_with_the_range_flown() {
    use compare::report::comparison::Comparison;
    use compare::report::summary::CaseSummary;
    let warnings = |case: &ValidCase| {
        let cmp = Comparison::sixdof(case, tricyclic::Method::Exact, *case.grid()).unwrap();
        CaseSummary::new(&cmp).warnings
    };
    let rocket = ValidCase::load(case("deck_rocket.toml")).unwrap();
    assert!(warnings(&rocket).is_empty(), "{:?}", warnings(&rocket));
    let narrow = with_deck(
        "[aero.deck]\nmach = [2.02, 2.05]\nalpha_deg = [0.0, 5.0]\n\
         cm = [[0.0, -2.7], [0.0, -2.6]]\nc_axial = [[0.45, 0.46], [0.44, 0.45]]",
    );
    let narrow = ValidCase::parse(&narrow, case("deck_rocket.toml")).unwrap();
    let w = warnings(&narrow);
    assert!(
        w.iter()
            .any(|w| w.contains("leaves the deck's 2.02 to 2.05")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|w| w.contains("beyond the deck's last angle 5 deg")),
        "{w:?}"
    );
}
