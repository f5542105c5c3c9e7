//! A vehicle's tabled coefficients in the three forms a case may give them
//! (a scalar, a column against the Mach number, a deck against Mach number
//! and total angle) with the one lookup both models read them by
//! (docs/model.md §11).
//!
//! | form | read at Mach number M by |
//! |---|---|
//! | scalar | itself, whatever M |
//! | [`MachTable`] column (§11.1) | linear interpolation in M, the end values beyond the ends ([`TabledCoefficients::tabled`]) |
//! | [`Deck`] column (§11.3) | the 6-DOF reads it at (M, alpha_t) itself; the linear theories take its slope or value at alpha_t = 0 ([`TabledCoefficients::linear`]) |
//!
//! A coefficient has one form: a column replaces the scalar (which is then
//! 0) and a deck's column replaces both.

use crate::coefficient::{Coefficient, PerCoefficient};
use crate::deck::{Deck, DeckColumn};
use crate::mach::{MachTable, tabled_or};
use serde::{Deserialize, Serialize};

/// A vehicle's tabled coefficients: each a scalar, or a column of the Mach
/// table, or a column of the deck (module docs). All default to 0, without
/// a table or a deck.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TabledCoefficients {
    /// The scalars (0 for a coefficient a table or the deck gives).
    pub scalars: PerCoefficient<f64>,
    /// Coefficients against the Mach number (docs/model.md §11.1).
    #[serde(default)]
    pub mach_table: Option<MachTable>,
    /// Coefficients against the Mach number and the total angle
    /// (docs/model.md §11.3).
    #[serde(default)]
    pub deck: Option<Deck>,
}

impl TabledCoefficients {
    /// Scalar coefficients only.
    pub fn scalars(scalars: PerCoefficient<f64>) -> Self {
        Self {
            scalars,
            mach_table: None,
            deck: None,
        }
    }

    /// The scalar of a coefficient.
    #[inline]
    pub fn scalar(&self, coef: Coefficient) -> f64 {
        *self.scalars.get(coef)
    }

    /// A coefficient at Mach number `mach` without the deck: the Mach
    /// table's value when it has the column, else the scalar. Does not
    /// allocate.
    #[inline]
    pub(crate) fn tabled(&self, coef: Coefficient, mach: f64) -> f64 {
        tabled_or(self.mach_table.as_ref(), coef, mach, self.scalar(coef))
    }

    /// Every coefficient at Mach number `mach` without the deck (the
    /// scalars, whatever `mach`, without a Mach table). Does not allocate.
    #[inline]
    pub fn at_mach(&self, mach: f64) -> PerCoefficient<f64> {
        if self.mach_table.is_none() {
            // The common case, without a lookup per coefficient.
            return self.scalars;
        }
        PerCoefficient::from_fn(|c| self.tabled(c, mach))
    }

    /// A coefficient of the linear model at Mach number `mach`: the deck's
    /// slope or value at alpha_t = 0 when it has the column
    /// ([`Deck::linear`]), else `TabledCoefficients::tabled`.
    #[inline]
    pub fn linear(&self, coef: Coefficient, mach: f64) -> f64 {
        if let Some(v) = self.deck.as_ref().and_then(|d| d.linear(coef, mach)) {
            return v;
        }
        self.tabled(coef, mach)
    }

    /// True when the Mach table has the coefficient's column.
    pub fn has_column(&self, coef: Coefficient) -> bool {
        self.mach_table.as_ref().is_some_and(|t| t.has(coef))
    }

    /// True when the deck tabulates the column.
    pub(crate) fn has_deck_column(&self, column: DeckColumn) -> bool {
        self.deck.as_ref().is_some_and(|d| d.has(column))
    }

    /// Whether the Mach table or the deck gives `coef` (rather than its
    /// scalar).
    pub fn tabulates(&self, coef: Coefficient) -> bool {
        self.has_deck_column(DeckColumn::of(coef)) || self.has_column(coef)
    }

    /// Whether any coefficient depends on the Mach number (a Mach table or
    /// a deck).
    pub fn needs_mach(&self) -> bool {
        self.mach_table.is_some() || self.deck.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coefficient::Coefficient;

    #[test]
    fn a_mach_column_replaces_its_scalar_and_the_others_stay() {
        let mut scalars = PerCoefficient::from_fn(|c| c.index() as f64);
        *scalars.get_mut(Coefficient::CmAlpha) = 0.0;
        let table = MachTable::new(
            vec![1.0, 2.0],
            vec![(Coefficient::CmAlpha, vec![-4.0, -8.0])],
        )
        .unwrap();
        let coefficients = TabledCoefficients {
            mach_table: Some(table),
            ..TabledCoefficients::scalars(scalars)
        };
        let at = coefficients.at_mach(1.5);
        assert_eq!(at.cm_alpha, -6.0);
        assert_eq!(at.cl_delta, 7.0);
        assert!(coefficients.tabulates(Coefficient::CmAlpha));
        assert!(!coefficients.tabulates(Coefficient::ClP));
        assert_eq!(coefficients.linear(Coefficient::CmAlpha, 2.0), -8.0);
        assert_eq!(TabledCoefficients::scalars(scalars).at_mach(9.0), scalars);
    }
}
