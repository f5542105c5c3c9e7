//! The input rules both models apply to a number: finite, finite and > 0,
//! and the bound on the quantities derived from the inputs. Each model
//! names the quantity a rule is broken for in its own error type; the rule
//! and its wording are here, once.

/// Largest size accepted for a quantity derived from the inputs (the
/// theory's M_alpha/I or p Ix/I, the 6-DOF's moment over the inertia or
/// force over the mass): the formulas square such quantities (N1^2/4 in the
/// roots (78), R^2, the error control's sums of squares), so each must stay
/// below sqrt(f64::MAX) = 1.3e154, with margin. Real bodies are many orders
/// of magnitude below it.
pub const DERIVED_MAX: f64 = 1e150;

/// |x| <= [`DERIVED_MAX`] (false for NaN).
#[inline]
pub fn within_derived_max(x: f64) -> bool {
    x.abs() <= DERIVED_MAX
}

/// A rule a number breaks: the rule, phrased to follow "must be", and the
/// number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Broken {
    /// The rule, e.g. `finite and > 0`.
    pub rule: &'static str,
    /// The offending value.
    pub value: f64,
}

/// `value` if it is finite.
#[inline]
pub fn finite(value: f64) -> Result<f64, Broken> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Broken {
            rule: "finite",
            value,
        })
    }
}

/// `value` if it is finite and > 0.
#[inline]
pub fn positive(value: f64) -> Result<f64, Broken> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Broken {
            rule: "finite and > 0",
            value,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rules_refuse_what_they_say() {
        assert_eq!(finite(-3.0), Ok(-3.0));
        assert_eq!(finite(f64::INFINITY).unwrap_err().rule, "finite");
        assert!(finite(f64::NAN).unwrap_err().value.is_nan());
        assert_eq!(positive(2.0), Ok(2.0));
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(positive(bad).unwrap_err().rule, "finite and > 0");
        }
        assert!(within_derived_max(-1e150) && !within_derived_max(1.01e150));
        assert!(!within_derived_max(f64::NAN));
    }
}
