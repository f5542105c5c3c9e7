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

/// A quantity derived from the inputs (a model's `Q` names them): its
/// formula and the inputs it comes from, so that an error about it can
/// name the inputs at fault, e.g. `M_alpha/I (from Cm_alpha, q', S, d, I)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Derived<Q> {
    /// The quantity and its formula, e.g. `M_alpha/I = Cm_alpha q'S d / I`.
    pub formula: &'static str,
    /// The inputs it comes from, each once, in the formula's order.
    pub inputs: Vec<Q>,
}

impl<Q: PartialEq + Copy + 'static> Derived<Q> {
    /// The quantity `formula` of `inputs` (repeats dropped).
    pub fn new(formula: &'static str, inputs: &[Q]) -> Self {
        let mut out = Self {
            formula,
            inputs: Vec::with_capacity(inputs.len()),
        };
        out.add(inputs);
        out
    }

    /// `inputs` added to the list (repeats dropped).
    pub fn add(&mut self, inputs: &[Q]) {
        for &q in inputs {
            if !self.inputs.contains(&q) {
                self.inputs.push(q);
            }
        }
    }

    /// Each input replaced by what `expand` says it comes from (itself
    /// when `expand` returns nothing): a derived input replaced by the
    /// inputs behind it.
    pub fn expanded(&self, expand: impl Fn(Q) -> Option<&'static [Q]>) -> Self {
        let mut out = Self::new(self.formula, &[]);
        for &q in &self.inputs {
            match expand(q) {
                Some(behind) => out.add(behind),
                None => out.add(&[q]),
            }
        }
        out
    }
}

impl<Q: std::fmt::Display> std::fmt::Display for Derived<Q> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.formula)?;
        f.write_str(" (from ")?;
        for (k, q) in self.inputs.iter().enumerate() {
            if k > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{q}")?;
        }
        f.write_str(")")
    }
}

/// The rule of a derived quantity's size.
pub(crate) const DERIVED_RULE: &str = "at most 1e150 in size (flight::check::DERIVED_MAX)";

/// A rule a number breaks: the rule, phrased to follow "must be", and the
/// number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Broken {
    /// The rule, e.g. `finite and > 0`.
    pub(crate) rule: &'static str,
    /// The offending value.
    pub(crate) value: f64,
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
