//! Tick labels without rounding noise: never `-1.11e-16`, `-0`, `-0.0` or
//! `0.30000000000000004`.
//!
//! A linear axis's ticks are multiples of a step of 1, 2 or 5 times a power
//! of ten, of at least the axis's span over the number of ticks (plotters'
//! rule). [`TickFormat`] prints each with the decimals of a step ten times
//! finer than that (trailing zeros dropped), so every tick shows exactly,
//! and a value within 1e-9 of the span of zero is `0`; one axis in one
//! notation, fixed-point unless its ends are below 0.001 or from 1e5 on. A logarithmic axis's
//! ticks are powers of ten and their multiples: [`short`] prints them.

/// The labels of a linear axis from `lo` to `hi` with about `n` ticks.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TickFormat {
    /// The axis's span, |hi - lo|.
    span: f64,
    /// The decimal exponent of the finest step a tick can lie on.
    step_exp: i32,
    /// Whether the axis's labels are in the `2e-8` form.
    scientific: bool,
}

impl TickFormat {
    pub(crate) fn new(lo: f64, hi: f64, n: usize) -> Self {
        let span = (hi - lo).abs();
        let finest = span / (10.0 * n.max(1) as f64);
        let step_exp = if finest > 0.0 && finest.is_finite() {
            finest.log10().floor() as i32
        } else {
            0
        };
        let size = lo.abs().max(hi.abs());
        let scientific = size.is_finite() && size > 0.0 && !(1e-3..1e5).contains(&size);
        Self {
            span,
            step_exp,
            scientific,
        }
    }

    /// The label of the tick at `v`, rounded to the finest step: `0.25`,
    /// or on an axis in the scientific form `2e-8`, `1.5e7`.
    pub(crate) fn label(&self, v: f64) -> String {
        if !v.is_finite() {
            return v.to_string();
        }
        if v == 0.0 || v.abs() <= 1e-9 * self.span {
            return "0".to_owned();
        }
        let exp = v.abs().log10().floor() as i32;
        if !self.scientific {
            let decimals = (-self.step_exp).clamp(0, 15) as usize;
            let text = trim_zeros(&format!("{v:.decimals$}"));
            if text == "-0" { "0".to_owned() } else { text }
        } else {
            let digits = (exp - self.step_exp).clamp(0, 15) as usize;
            scientific(v, digits)
        }
    }
}

/// `v` as `m e x` with `digits` decimals of the mantissa, zeros dropped.
fn scientific(v: f64, digits: usize) -> String {
    let text = format!("{v:.digits$e}");
    match text.split_once('e') {
        Some((mantissa, exp)) => format!("{}e{exp}", trim_zeros(mantissa)),
        None => text,
    }
}

/// A decimal number's text without trailing zeros after its point (nor
/// the point itself when nothing follows it).
fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text.to_owned()
    }
}

/// A label of at most four significant digits, without trailing zeros:
/// `200`, `0.015`, `1.235e5`, `2.5e-5` (a logarithmic axis's ticks, a
/// heat map's cell values).
pub(crate) fn short(v: &f64) -> String {
    significant(*v, 4)
}

/// `v` to `digits` (at least 1) significant digits, without trailing zeros,
/// fixed-point from 1e-4 to 10^digits.
pub(crate) fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 {
        return "0".to_owned();
    }
    if !v.is_finite() {
        return v.to_string();
    }
    let decimals = digits.max(1) - 1;
    // Rounded to its digits first, so that the exponent is the rounded
    // value's (9999.9 is 1.000e4 to four).
    let sci = format!("{v:.decimals$e}");
    let Some((mantissa, exp)) = sci.split_once('e') else {
        return sci;
    };
    let Ok(exp) = exp.parse::<i32>() else {
        return sci;
    };
    if (-4..decimals as i32 + 1).contains(&exp) {
        let rounded: f64 = sci.parse().unwrap_or(v);
        trim_zeros(&format!(
            "{rounded:.*}",
            (decimals as i32 - exp).max(0) as usize
        ))
    } else {
        format!("{}e{exp}", trim_zeros(mantissa))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_labels_have_at_most_four_significant_digits() {
        let cases = [
            (200.0, "200"),
            (-175.0, "-175"),
            (0.015, "0.015"),
            (2.0, "2"),
            (12346.0, "1.235e4"),
            (9999.9, "1e4"),
            (0.123456, "0.1235"),
            (2.5e-5, "2.5e-5"),
            (0.0, "0"),
            (-0.0, "0"),
            (0.30000000000000004, "0.3"),
        ];
        for (v, text) in cases {
            assert_eq!(short(&v), text, "{v}");
        }
        assert_eq!(significant(6.3849, 3), "6.38");
        assert_eq!(significant(1234.0, 3), "1.23e3");
        assert_eq!(significant(0.5, 1), "0.5");
    }

    /// Every tick of plotters' own choosing, for the range and tick count,
    /// as the figures ask for them.
    fn ticks_of(lo: f64, hi: f64, n: usize) -> Vec<String> {
        use plotters::prelude::*;
        let coord: plotters::coord::types::RangedCoordf64 = (lo..hi).into();
        let format = TickFormat::new(lo, hi, n);
        coord
            .key_points(n)
            .iter()
            .map(|&v| format.label(v))
            .collect()
    }

    fn noisy(label: &str) -> bool {
        label == "-0"
            || label.starts_with("-0.0")
            || label.contains("0000")
            || label.contains("9999")
            || label.contains("e-16")
            || label.contains("e-17")
    }

    #[test]
    fn tick_labels_have_no_rounding_noise() {
        for (lo, hi, n) in [
            (-0.3, 0.3, 5),
            (-0.3, 0.3, 7),
            (0.0, 1e-7, 5),
            (-1e-7, 1e-7, 5),
            (0.0, 1.1, 5),
            (-1.0, 2.0, 5),
            (3.19 / 6.38, 9.56 / 6.38, 5),
            (-200.0, 200.0, 5),
            (0.1, 0.7, 5),
            (1e5, 1e6, 5),
            (1000.0, 1000.001, 5),
        ] {
            let labels = ticks_of(lo, hi, n);
            assert!(labels.len() >= 2, "{lo}..{hi}: {labels:?}");
            for l in &labels {
                assert!(!noisy(l), "{lo}..{hi}: {l:?} in {labels:?}");
            }
            let mut unique = labels.clone();
            unique.dedup();
            assert_eq!(unique, labels, "{lo}..{hi}: two ticks print alike");
        }
        // The step of 0.1 from -0.3 to 0.3 prints as it reads.
        let format = TickFormat::new(-0.3, 0.3, 7);
        let step: Vec<String> = (-3..=3).map(|k| format.label(f64::from(k) * 0.1)).collect();
        assert_eq!(step, ["-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3"]);
        assert_eq!(format.label(-1.11e-16), "0");
        assert_eq!(format.label(-0.0), "0");
        assert_eq!(format.label(0.1 + 0.2), "0.3");
        let tiny = TickFormat::new(0.0, 1e-7, 5);
        assert_eq!(tiny.label(2e-8), "2e-8");
        assert_eq!(tiny.label(3.0000000000000004e-8), "3e-8");
        assert_eq!(tiny.label(1e-7), "1e-7");
        assert_eq!(tiny.label(1e-24), "0");
    }
}
