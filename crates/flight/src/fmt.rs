//! Numbers in error messages.
//!
//! Rust prints an `f64` with `{}` in positional form, so 1e308 becomes 309
//! digits. [`Num`] prints the shortest form that reads back to the same
//! value, switching to exponent form far from 1.

use std::fmt;

/// An `f64` for a message: the shortest round-trip form, positional for
/// 1e-4 <= |x| < 1e15 (and 0), exponent form (`{:e}`) otherwise; `NaN`,
/// `inf` and `-inf` as Rust prints them.
///
/// With a precision (`{:.3}`) it prints that many decimals, positional
/// below 1e15 and in exponent form (`{:.3e}`) from there on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

/// |x| from which on exponent form is used.
const EXP_ABOVE: f64 = 1e15;
/// |x| below which (and above 0) exponent form is used.
const EXP_BELOW: f64 = 1e-4;

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        if let Some(p) = f.precision() {
            return if a.is_finite() && a >= EXP_ABOVE {
                write!(f, "{x:.p$e}")
            } else {
                write!(f, "{x:.p$}")
            };
        }
        if a.is_finite() && (a >= EXP_ABOVE || (a > 0.0 && a < EXP_BELOW)) {
            write!(f, "{x:e}")
        } else {
            write!(f, "{x}")
        }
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
        assert_eq!(Num(f64::NAN).to_string(), "NaN");
        assert_eq!(Num(f64::INFINITY).to_string(), "inf");
        assert_eq!(Num(f64::NEG_INFINITY).to_string(), "-inf");
    }

    #[test]
    fn a_precision_gives_fixed_decimals() {
        assert_eq!(format!("{:.1}", Num(-1000.04)), "-1000.0");
        assert_eq!(format!("{:.6}", Num(1e-9)), "0.000000");
        assert_eq!(format!("{:.1}", Num(1e308)), "1.0e308");
        assert_eq!(format!("{:.3}", Num(f64::NAN)), "NaN");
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
