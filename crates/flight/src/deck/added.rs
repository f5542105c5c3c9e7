//! Polynomials in the total angle added to a deck's columns
//! (`[aero.deck.add]`, docs/model.md §11.3): odd powers for the columns that
//! are 0 at 0 (`cm`, `cn`, `cm_magnus`), even ones for the others.

use super::DeckColumn;
use serde::{Deserialize, Serialize};

/// Polynomials in the total angle (rad) added to deck columns, by column:
/// a_0 alpha + a_1 alpha^3 + ... for `cm`, `cn` and `cm_magnus`,
/// a_0 + a_1 alpha^2 + ... for the others.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AddedTerms {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cn: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm_q_plus_alphadot: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm_magnus: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub c_axial: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cl_p: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cl_delta: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm_delta: Option<Vec<f64>>,
}

impl AddedTerms {
    /// Whether no column has a polynomial.
    pub fn is_empty(&self) -> bool {
        DeckColumn::ALL.iter().all(|&c| self.get(c).is_none())
    }

    /// The polynomial added to `column`.
    pub fn get(&self, column: DeckColumn) -> Option<&Vec<f64>> {
        match column {
            DeckColumn::Cm => self.cm.as_ref(),
            DeckColumn::Cn => self.cn.as_ref(),
            DeckColumn::CmQPlusAlphadot => self.cm_q_plus_alphadot.as_ref(),
            DeckColumn::CmMagnus => self.cm_magnus.as_ref(),
            DeckColumn::CAxial => self.c_axial.as_ref(),
            DeckColumn::ClP => self.cl_p.as_ref(),
            DeckColumn::ClDelta => self.cl_delta.as_ref(),
            DeckColumn::CmDelta => self.cm_delta.as_ref(),
        }
    }

    /// The polynomial added to `column`, to set or take.
    pub fn get_mut(&mut self, column: DeckColumn) -> &mut Option<Vec<f64>> {
        match column {
            DeckColumn::Cm => &mut self.cm,
            DeckColumn::Cn => &mut self.cn,
            DeckColumn::CmQPlusAlphadot => &mut self.cm_q_plus_alphadot,
            DeckColumn::CmMagnus => &mut self.cm_magnus,
            DeckColumn::CAxial => &mut self.c_axial,
            DeckColumn::ClP => &mut self.cl_p,
            DeckColumn::ClDelta => &mut self.cl_delta,
            DeckColumn::CmDelta => &mut self.cm_delta,
        }
    }
}

/// The error list of column `c`'s added polynomial (`add.cm`, ...).
pub(super) fn added_list(c: DeckColumn) -> &'static str {
    match c {
        DeckColumn::Cm => "add.cm",
        DeckColumn::Cn => "add.cn",
        DeckColumn::CmQPlusAlphadot => "add.cm_q_plus_alphadot",
        DeckColumn::CmMagnus => "add.cm_magnus",
        DeckColumn::CAxial => "add.c_axial",
        DeckColumn::ClP => "add.cl_p",
        DeckColumn::ClDelta => "add.cl_delta",
        DeckColumn::CmDelta => "add.cm_delta",
    }
}

/// The polynomial `a` of a column (odd powers when `odd`) at `x`, and its
/// value over x (odd only; else NaN).
#[inline]
pub(super) fn added(a: &[f64], odd: bool, x: f64) -> (f64, f64) {
    let x2 = x * x;
    // Horner in x^2: sum a_k x^(2k).
    let even = a.iter().rev().fold(0.0, |acc, &c| acc * x2 + c);
    if odd {
        (even * x, even)
    } else {
        (even, f64::NAN)
    }
}
