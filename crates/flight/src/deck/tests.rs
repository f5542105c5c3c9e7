//! The deck's tests: its reads against linear laws and the alpha table,
//! its ends, its case-file form and its rules.

use super::*;
use crate::AlphaTable;

const MACH: [f64; 3] = [2.0, 2.5, 3.0];
const ALPHA: [f64; 5] = [0.0, 2.5, 5.0, 10.0, 20.0];

/// Rows of `slope(M) * alpha_t` (rad).
fn linear_rows(slope: impl Fn(f64) -> f64) -> Vec<Vec<f64>> {
    MACH.iter()
        .map(|&m| ALPHA.iter().map(|a| slope(m) * a.to_radians()).collect())
        .collect()
}

#[test]
fn a_deck_linear_in_alpha_reads_its_slopes_blended_in_mach() {
    let slope = |m: f64| -26.0 - 4.0 * (m - 2.0);
    let deck = Deck::new(
        MACH.to_vec(),
        ALPHA.to_vec(),
        vec![(DeckColumn::Cm, linear_rows(slope))],
    )
    .unwrap();
    for m in [1.5_f64, 2.0, 2.2, 2.5, 2.9, 3.0, 3.5] {
        let m_in = m.clamp(2.0, 3.0);
        for k in 0..=40 {
            let a = (20.0 * k as f64 / 40.0).to_radians();
            let v = deck.value(DeckColumn::Cm, m, a).unwrap();
            assert!((v - slope(m_in) * a).abs() < 1e-12, "M {m} alpha {a}: {v}");
        }
        let s = deck.slope_at_zero(DeckColumn::Cm, m).unwrap();
        assert!((s - slope(m_in)).abs() < 1e-12, "M {m}: {s}");
    }
    assert_eq!(deck.value(DeckColumn::Cn, 2.2, 0.1), None);
    assert!(deck.has(DeckColumn::Cm) && !deck.has(DeckColumn::CAxial));
}

#[test]
fn the_ratio_to_alpha_is_the_slope_of_a_linear_deck_and_finite_at_zero() {
    let slope = |m: f64| -26.0 - 4.0 * (m - 2.0);
    let deck = Deck::new(
        MACH.to_vec(),
        ALPHA.to_vec(),
        vec![(DeckColumn::Cn, linear_rows(slope))],
    )
    .unwrap();
    for m in [2.0_f64, 2.3, 3.0] {
        for a_deg in [0.0, 1e-9, 1.0, 7.5, 19.0, 25.0] {
            let a = f64::to_radians(a_deg);
            let r = deck.value_over_alpha(DeckColumn::Cn, m, a).unwrap();
            let want = if a_deg > 20.0 {
                slope(m) * 20f64.to_radians() / a
            } else {
                slope(m)
            };
            assert!((r - want).abs() < 1e-12, "M {m}, {a_deg} deg: {r}");
        }
    }
}

#[test]
fn a_deck_round_trips_through_its_case_file_form() {
    let text = "mach = [2.0, 3.0]\nalpha_deg = [0.0, 10.0, 20.0]\n\
                cm = [[0.0, -5.0, -11.0], [0.0, -6.0, -13.0]]\n\
                c_axial = [[0.5, 0.55, 0.6], [0.45, 0.5, 0.55]]\n";
    let data: DeckData = toml::from_str(text).unwrap();
    let deck = Deck::try_from(data.clone()).unwrap();
    assert!(deck.has(DeckColumn::Cm) && deck.has(DeckColumn::CAxial));
    assert!(!deck.has(DeckColumn::Cn));
    assert_eq!(DeckData::from(deck), data);
    let e = toml::from_str::<DeckData>(
        "mach = [2.0]\nalpha_deg = [0.0, 1.0]\ncm_alfa = [[0.0, 1.0]]\n",
    )
    .unwrap_err();
    assert!(e.to_string().contains("unknown field `cm_alfa`"), "{e}");
}

#[test]
fn reading_every_column_at_once_gives_each_column_bit_for_bit() {
    let rows = |f: &dyn Fn(f64, f64) -> f64| -> Vec<Vec<f64>> {
        MACH.iter()
            .map(|&m| ALPHA.iter().map(|&a| f(m, a.to_radians())).collect())
            .collect()
    };
    let deck = Deck::new(
        MACH.to_vec(),
        ALPHA.to_vec(),
        vec![
            (
                DeckColumn::Cm,
                rows(&|m, a| -30.0 * a - 80.0 * m * a * a * a),
            ),
            (DeckColumn::Cn, rows(&|m, a| 10.0 * a + m * (3.0 * a).sin())),
            (DeckColumn::CAxial, rows(&|m, a| 0.5 - 0.05 * m + a * a)),
            (
                DeckColumn::CmQPlusAlphadot,
                rows(&|m, a| -1400.0 * m - 900.0 * a),
            ),
        ],
    )
    .unwrap();
    for m in [1.0, 2.0, 2.2, 2.5, 2.99, 3.0, 4.0, f64::NAN] {
        for k in 0..=60 {
            let a = (25.0 * k as f64 / 60.0).to_radians();
            for a in [a, -a, f64::NAN] {
                let p = deck.read(m, a);
                for c in DeckColumn::ALL {
                    let same = |x: Option<f64>, y: Option<f64>| match (x, y) {
                        (Some(x), Some(y)) => {
                            x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan())
                        }
                        (None, None) => true,
                        _ => false,
                    };
                    assert!(same(p.value(c), deck.value(c, m, a)), "{c:?} {m} {a}");
                    if c.zero_at_zero() {
                        assert!(
                            same(p.over_alpha(c), deck.value_over_alpha(c, m, a)),
                            "{c:?} {m} {a}"
                        );
                    } else {
                        assert_eq!(p.over_alpha(c), None);
                    }
                }
            }
        }
    }
}

#[test]
fn one_mach_row_reads_as_the_alpha_table_of_that_row() {
    let cm = vec![0.0, -1.3, -2.68, -5.77, -14.73];
    let table = AlphaTable::new(ALPHA.to_vec(), cm.clone()).unwrap();
    let deck = Deck::new(vec![2.0], ALPHA.to_vec(), vec![(DeckColumn::Cm, vec![cm])]).unwrap();
    for k in 0..=300 {
        let a = (30.0 * k as f64 / 300.0).to_radians();
        for m in [1.0, 2.0, 7.0] {
            assert_eq!(deck.value(DeckColumn::Cm, m, a), Some(table.cm(a)), "{a}");
            assert_eq!(
                deck.value_over_alpha(DeckColumn::Cm, m, a),
                Some(table.cm_over_alpha(a)),
                "{a}"
            );
        }
    }
    assert_eq!(
        deck.slope_at_zero(DeckColumn::Cm, 2.0),
        Some(table.slope_at_zero())
    );
}

#[test]
fn beyond_the_grid_the_end_values_hold_and_nan_reads_nan() {
    let rows = vec![
        vec![0.5, 0.6, 0.7, 0.8, 0.9],
        vec![0.4, 0.5, 0.6, 0.7, 0.8],
        vec![0.3, 0.4, 0.5, 0.6, 0.7],
    ];
    let deck = Deck::new(
        MACH.to_vec(),
        ALPHA.to_vec(),
        vec![(DeckColumn::CAxial, rows)],
    )
    .unwrap();
    let c = |m: f64, a_deg: f64| {
        deck.value(DeckColumn::CAxial, m, a_deg.to_radians())
            .unwrap()
    };
    assert_eq!(c(1.0, 0.0), 0.5);
    assert_eq!(c(9.0, 45.0), 0.7);
    assert_eq!(c(2.0, 30.0), 0.9);
    assert!((c(2.25, 0.0) - 0.45).abs() < 1e-15);
    assert!(
        deck.value(DeckColumn::CAxial, f64::NAN, 0.1)
            .unwrap()
            .is_nan()
    );
    assert!(
        deck.value(DeckColumn::CAxial, 2.2, f64::NAN)
            .unwrap()
            .is_nan()
    );
    assert!(
        deck.slope_at_zero(DeckColumn::CAxial, f64::NAN)
            .unwrap()
            .is_nan()
    );
    assert_eq!(c(f64::INFINITY, 5.0), 0.5);
}

#[test]
fn every_bad_deck_is_one_error_naming_the_list_the_row_the_entry_and_the_rule() {
    let good = || linear_rows(|_| -30.0);
    let row = |v: Vec<f64>| {
        let mut r = good();
        r[1] = v;
        r
    };
    type Columns = Vec<(DeckColumn, Vec<Vec<f64>>)>;
    let cases: Vec<(Vec<f64>, Vec<f64>, Columns, &str)> = vec![
        (
            vec![],
            ALPHA.to_vec(),
            vec![],
            "mach must be at least 1 Mach number long",
        ),
        (
            vec![2.0, 2.0],
            ALPHA.to_vec(),
            vec![],
            "mach[1] must be greater",
        ),
        (
            vec![0.0],
            ALPHA.to_vec(),
            vec![],
            "mach[0] must be > 0, got 0",
        ),
        (
            MACH.to_vec(),
            vec![1.0, 2.0],
            vec![],
            "alpha_deg[0] must be 0 at its first entry",
        ),
        (
            MACH.to_vec(),
            vec![0.0, 95.0],
            vec![],
            "alpha_deg[1] must be at most 90 deg",
        ),
        (
            MACH.to_vec(),
            vec![0.0],
            vec![],
            "alpha_deg must be at least 2 angles long",
        ),
        (
            MACH.to_vec(),
            ALPHA.to_vec(),
            vec![(DeckColumn::Cm, good()[..2].to_vec())],
            "cm must be one row per Mach number, got 2",
        ),
        (
            MACH.to_vec(),
            ALPHA.to_vec(),
            vec![(DeckColumn::Cn, row(vec![0.0, 1.0]))],
            "cn[1] must be one value per angle of alpha_deg, got 2",
        ),
        (
            MACH.to_vec(),
            ALPHA.to_vec(),
            vec![(
                DeckColumn::CmMagnus,
                row(vec![0.0, 1.0, f64::NAN, 2.0, 3.0]),
            )],
            "cm_magnus[1][2] must be finite, got not a number",
        ),
        (
            MACH.to_vec(),
            ALPHA.to_vec(),
            vec![(DeckColumn::Cm, row(vec![0.1, 1.0, 1.5, 2.0, 3.0]))],
            "cm[1][0] must be 0 at alpha_t = 0",
        ),
        (
            MACH.to_vec(),
            ALPHA.to_vec(),
            vec![(DeckColumn::Cm, good()), (DeckColumn::Cm, good())],
            "cm must be given once",
        ),
    ];
    for (mach, alpha, columns, want) in cases {
        let e = Deck::new(mach, alpha, columns).unwrap_err().to_string();
        assert!(e.starts_with(want), "{e}");
    }
    // A coefficient of a rate may be non-zero at 0.
    let damping = vec![vec![-1400.0; 5]; 3];
    Deck::new(
        MACH.to_vec(),
        ALPHA.to_vec(),
        vec![(DeckColumn::CmQPlusAlphadot, damping)],
    )
    .unwrap();
}

/// A polynomial added to a column is read exactly: on a Magnus column of
/// zeros, -0.05 alpha + 40 alpha^3 at every angle, inside the table and
/// beyond it, by every reader; its slope at 0 is the linear term, its value
/// over alpha the even part; on a damping column the even powers.
#[test]
fn a_polynomial_added_to_a_column_is_read_exactly_by_every_reader() {
    let data = DeckData {
        mach: vec![1.5, 2.5],
        alpha_deg: vec![0.0, 5.0, 10.0],
        cm_q_plus_alphadot: Some(vec![vec![-10.0; 3], vec![-12.0; 3]]),
        add: AddedTerms {
            cm_magnus: Some(vec![-0.05, 40.0]),
            cm_q_plus_alphadot: Some(vec![1.0, 300.0]),
            ..AddedTerms::default()
        },
        ..DeckData::default()
    };
    let deck = Deck::try_from(data.clone()).unwrap();
    assert!(deck.has(DeckColumn::CmMagnus));
    for &a_deg in &[0.0, 0.3, 4.0, 7.5, 10.0, 25.0] {
        let a = f64::to_radians(a_deg);
        let magnus = -0.05 * a + 40.0 * a * a * a;
        let damping = -11.0 + 1.0 + 300.0 * a * a;
        let point = deck.read(2.0, a);
        for (got, want) in [
            (deck.value(DeckColumn::CmMagnus, 2.0, a).unwrap(), magnus),
            (point.value(DeckColumn::CmMagnus).unwrap(), magnus),
            (
                deck.value(DeckColumn::CmQPlusAlphadot, 2.0, a).unwrap(),
                damping,
            ),
            (point.value(DeckColumn::CmQPlusAlphadot).unwrap(), damping),
        ] {
            assert!(
                (got - want).abs() < 1e-13 * (1.0 + want.abs()),
                "{a_deg} deg: {got} {want}"
            );
        }
        let over = -0.05 + 40.0 * a * a;
        let got = deck.value_over_alpha(DeckColumn::CmMagnus, 2.0, a).unwrap();
        assert!((got - over).abs() < 1e-13, "{a_deg} deg: {got} {over}");
        assert!((point.over_alpha(DeckColumn::CmMagnus).unwrap() - over).abs() < 1e-13);
    }
    assert_eq!(deck.slope_at_zero(DeckColumn::CmMagnus, 2.0), Some(-0.05));
    assert_eq!(deck.linear(Coefficient::CmQPlusAlphadot, 2.0), Some(-10.0));
    // The case file's form keeps the polynomial.
    let back = DeckData::from(deck.clone());
    assert_eq!(back.add, data.add);
    assert_eq!(Deck::try_from(back).unwrap(), deck);
    // Its rules: finite, 1 to 8 terms.
    let bad = |a: Vec<f64>| {
        let mut d = data.clone();
        d.add.cm_magnus = Some(a);
        let e = Deck::try_from(d).unwrap_err();
        format!(
            "{}{} {}",
            e.list,
            e.index.map_or(String::new(), |i| format!("[{i}]")),
            e.rule.phrase()
        )
    };
    assert_eq!(bad(vec![1.0, f64::INFINITY]), "add.cm_magnus[1] finite");
    assert_eq!(bad(vec![]), "add.cm_magnus a list of 1 to 8 coefficients");
}
