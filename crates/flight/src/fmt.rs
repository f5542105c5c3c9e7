//! Numbers in error messages.
//!
//! Rust prints an `f64` with `{}` in positional form, so 1e308 becomes 309
//! digits. [`Num`] prints the shortest form that reads back to the same
//! value, switching to exponent form far from 1.

use std::fmt;

/// An `f64` for a message, the one rule every number in a message or a
/// warning is written by: the shortest round-trip form, positional for
/// 1e-4 <= |x| < 1e15 (and 0) when that takes at most `MAX_DIGITS`
/// digits, exponent form (`{:e}`) otherwise, so never more than 20 digits
/// in a row and never hundreds of zeros. A value that is not
/// finite is written in words: `not a number` for NaN, `beyond the range of
/// a double` for +inf and `negative beyond the range of a double` for -inf
/// (no message ever holds `NaN` or `inf`).
///
/// With a precision (`{:.3}`) it prints that many decimals (at most 17),
/// positional when that takes at most `MAX_DIGITS` digits (and below
/// 1e15), in exponent form (`{:.3e}`) otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

/// |x| from which on exponent form is used.
const EXP_ABOVE: f64 = 1e15;
/// |x| below which (and above 0) exponent form is used.
const EXP_BELOW: f64 = 1e-4;
/// Most digits a number in positional form may take: the 17 significant
/// digits of a double and the zeros after the point down to 1e-4 (more
/// go to exponent form).
pub(crate) const MAX_DIGITS: usize = 20;
/// Most decimals a precision gives (the digits a double holds).
const PRECISION_MAX: usize = 17;

/// The words for a value that is not finite.
pub(crate) fn non_finite_words(x: f64) -> &'static str {
    if x.is_nan() {
        "not a number"
    } else if x > 0.0 {
        "beyond the range of a double"
    } else {
        "negative beyond the range of a double"
    }
}

impl Num {
    /// The text of the number, without sign flag or padding.
    fn body(self, precision: Option<usize>) -> String {
        let x = self.0;
        if !x.is_finite() {
            return non_finite_words(x).to_owned();
        }
        let a = x.abs();
        if let Some(p) = precision {
            let p = p.min(PRECISION_MAX);
            // The digits before the point, 1 below 1.
            let whole = if a >= 1.0 {
                a.log10().floor() as usize + 1
            } else {
                1
            };
            return if a >= EXP_ABOVE || whole + p > MAX_DIGITS {
                format!("{x:.p$e}")
            } else {
                format!("{x:.p$}")
            };
        }
        if a >= EXP_ABOVE || (a > 0.0 && a < EXP_BELOW) {
            return format!("{x:e}");
        }
        let positional = x.to_string();
        if positional.bytes().filter(u8::is_ascii_digit).count() > MAX_DIGITS {
            format!("{x:e}")
        } else {
            positional
        }
    }
}

/// Honours the width, fill, alignment (right by default, as for numbers)
/// and `+` flag of the format, as Rust does for an `f64`.
impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut text = self.body(f.precision());
        if f.sign_plus() && self.0.is_finite() && self.0.is_sign_positive() {
            text.insert(0, '+');
        }
        let len = text.chars().count();
        let width = f.width().unwrap_or(0);
        if len >= width {
            return f.write_str(&text);
        }
        let pad = width - len;
        let fill = f.fill();
        let (before, after) = match f.align() {
            Some(fmt::Alignment::Left) => (0, pad),
            Some(fmt::Alignment::Center) => (pad / 2, pad - pad / 2),
            Some(fmt::Alignment::Right) | None => (pad, 0),
        };
        for _ in 0..before {
            write!(f, "{fill}")?;
        }
        f.write_str(&text)?;
        for _ in 0..after {
            write!(f, "{fill}")?;
        }
        Ok(())
    }
}

/// A complex number `re + i im` for a message, each part as [`Num`], in
/// num-complex's form (`1+2i`, `-1-2i`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NumC(pub f64, pub f64);

impl fmt::Display for NumC {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (re, im) = (self.0, self.1);
        let re_sign = if re < 0.0 { "-" } else { "" };
        let im_sign = if im < 0.0 { "-" } else { "+" };
        let abs = |x: f64| if x < 0.0 { -x } else { x };
        write!(f, "{re_sign}{}{im_sign}{}i", Num(abs(re)), Num(abs(im)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_values_print_in_exponent_form() {
        assert_eq!(Num(1e308).to_string(), "1e308");
        assert_eq!(Num(-1.5e300).to_string(), "-1.5e300");
        assert_eq!(Num(1e15).to_string(), "1e15");
        assert_eq!(Num(1e-300).to_string(), "1e-300");
        assert_eq!(Num(-1e-12).to_string(), "-1e-12");
        assert_eq!(Num(5e-324).to_string(), "5e-324");
        assert_eq!(Num(9.9e-5).to_string(), "9.9e-5");
    }

    #[test]
    fn ordinary_values_print_as_rust_prints_them() {
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1e-4,
            400.35,
            999_999_999_999_999.0,
            0.1 + 0.2,
        ] {
            assert_eq!(Num(x).to_string(), x.to_string(), "{x:e}");
        }
    }

    #[test]
    fn non_finite_values_are_words_without_nan_or_inf() {
        assert_eq!(Num(f64::NAN).to_string(), "not a number");
        assert_eq!(
            Num(f64::INFINITY).to_string(),
            "beyond the range of a double"
        );
        assert_eq!(
            Num(f64::NEG_INFINITY).to_string(),
            "negative beyond the range of a double"
        );
        assert_eq!(format!("{:.3}", Num(f64::NAN)), "not a number");
        assert_eq!(NumC(f64::NAN, 1.0).to_string(), "not a number+1i");
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let s = Num(x).to_string().to_lowercase();
            assert!(!s.contains("nan") && !s.contains("inf"), "{s}");
        }
    }

    #[test]
    fn positional_form_never_takes_more_than_20_digits() {
        // 0.00012345678901234567 would take 21 digits positionally.
        let x = 1.234_567_890_123_456_7e-4;
        assert_eq!(Num(x).to_string(), format!("{x:e}"));
        assert_eq!(Num(x).to_string().parse::<f64>().unwrap(), x);
        assert_eq!(format!("{:.300}", Num(1.5)), format!("{:.17}", 1.5));
        assert_eq!(format!("{:.6}", Num(123_456_789_012_345.0)), "1.234568e14");
        assert_eq!(format!("{:.6}", Num(1234.5)), "1234.500000");
        for x in [1.1e-7, 0.1 + 0.2, 123_456.789_012_345_67, 1e-4 + 1e-20] {
            let s = Num(x).to_string();
            assert!(s.bytes().filter(u8::is_ascii_digit).count() <= 20, "{s}");
        }
    }

    #[test]
    fn a_precision_gives_fixed_decimals() {
        assert_eq!(format!("{:.1}", Num(-1000.04)), "-1000.0");
        assert_eq!(format!("{:.6}", Num(1e-9)), "0.000000");
        assert_eq!(format!("{:.1}", Num(1e308)), "1.0e308");
    }

    #[test]
    fn width_alignment_and_sign_are_those_of_an_f64() {
        for x in [0.0, -0.0, 1.5, -1_234.567_891, 6.938_588_925, 1e-9] {
            assert_eq!(format!("{:>12.6}", Num(x)), format!("{x:>12.6}"));
            assert_eq!(format!("{:+.6}", Num(x)), format!("{x:+.6}"));
            assert_eq!(format!("{:<11.4}|", Num(x)), format!("{x:<11.4}|"));
            if x == 0.0 || x.abs() >= 1e-4 {
                assert_eq!(format!("{:>13}", Num(x)), format!("{x:>13}"));
            }
        }
        assert_eq!(format!("{:>7}", Num(1e-9)), "   1e-9");
        assert_eq!(format!("{:>12.6}", Num(1e300)), "1.000000e300");
        assert_eq!(format!("{:>14.2}", Num(f64::NAN)), "  not a number");
    }

    #[test]
    fn complex_numbers_print_as_num_complex_does() {
        assert_eq!(NumC(1.5, -2.0).to_string(), "1.5-2i");
        assert_eq!(NumC(-1.5, 2.0).to_string(), "-1.5+2i");
        assert_eq!(NumC(-0.0, 0.0).to_string(), "-0+0i");
        assert_eq!(NumC(1e150, -1e-150).to_string(), "1e150-1e-150i");
    }

    #[test]
    fn both_forms_round_trip() {
        for x in [
            1e308,
            1.234_567_890_123_456_7e-200,
            0.1 + 0.2,
            123.456,
            7e15,
        ] {
            assert_eq!(Num(x).to_string().parse::<f64>().unwrap(), x);
        }
    }
}
