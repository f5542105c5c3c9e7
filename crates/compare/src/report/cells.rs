//! The one way every output writes a number that may be undefined.
//!
//! A quantity that does not exist for a case (S_g when M_alpha = 0, rel_max
//! when the 6-DOF never leaves xi = 0, a method that has no solution, a
//! ratio whose denominator is 0) is written the same way everywhere: an
//! empty cell in CSV ([`cell`], [`defined`]), `null` in JSON (an `Option` or
//! a non-finite `f64`, which serde_json writes as `null`), and `n/a` in
//! tables ([`text`]). No output ever holds `NaN` or `inf`. Reading JSON
//! back, `null` is the undefined number again: NaN for an `f64` ([`real`]),
//! and for an optional value that is left out where absent, `Some(None)`
//! ([`present`]).

use serde::{Deserialize, Deserializer};

/// A number if it is finite: what a history CSV serializes (an undefined
/// number, `None`, is an empty field).
pub(crate) fn defined(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// A number as a CSV cell: its shortest round-trip decimal form, in
/// exponent form only when it would otherwise take more than about 40
/// digits (|x| < 1e-20 or >= 1e21), or empty when it is not finite.
pub(crate) fn cell(x: f64) -> String {
    let a = x.abs();
    if !x.is_finite() {
        String::new()
    } else if a != 0.0 && !(1e-20..1e21).contains(&a) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

/// An optional number as a CSV cell (empty for `None` or non-finite).
pub(crate) fn opt_cell(x: Option<f64>) -> String {
    x.map_or(String::new(), cell)
}

/// A number in a table, formatted by `f`, or `n/a` when undefined.
pub(crate) fn text(x: Option<f64>, f: impl Fn(f64) -> String) -> String {
    x.filter(|v| v.is_finite())
        .map_or_else(|| "n/a".to_owned(), f)
}

/// A rel_max in a table (summary.md, the HTML page): percent with 3
/// decimals, or `n/a` when undefined.
pub(crate) fn percent(x: Option<f64>) -> String {
    text(x, |v| format!("{:.3}%", flight::Num(100.0 * v)))
}

/// A signed fraction as a percentage with its sign (`+0.199%`), as
/// [`percent`] otherwise.
pub(crate) fn signed_percent(x: Option<f64>) -> String {
    text(x, |v| {
        let s = format!("{:.3}%", flight::Num(100.0 * v));
        if s.starts_with('-') {
            s
        } else {
            format!("+{s}")
        }
    })
}

/// An `f64` as JSON gives it back: `null`, which a non-finite number was
/// written as, is NaN (undefined wherever it is shown), for
/// `#[serde(deserialize_with = "real")]`.
pub(crate) fn real<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// A value that is left out where it is `None` and written as `null` where
/// it is `Some(None)`: present, it is `Some` of what it holds, for
/// `#[serde(default, deserialize_with = "present")]` (absent, the default
/// `None`).
pub(crate) fn present<'de, D, T>(d: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    T::deserialize(d).map(Some)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undefined_numbers_are_empty_cells_and_n_a() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(cell(x), "");
            assert_eq!(text(Some(x), |v| v.to_string()), "n/a");
        }
        assert_eq!(opt_cell(None), "");
        assert_eq!(cell(0.25), "0.25");
        assert_eq!(cell(1e308), "1e308");
        assert_eq!(cell(5e-324), "5e-324");
        assert_eq!(
            cell(3.1878858520681483e-17),
            "0.000000000000000031878858520681483"
        );
    }
}
