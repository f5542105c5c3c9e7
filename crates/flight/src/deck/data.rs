//! A deck as a case file writes it (`[aero.deck]`), and its conversions to
//! and from the checked [`Deck`].

use super::{AddedTerms, Deck, DeckColumn, DeckError};
use serde::{Deserialize, Serialize};

/// A deck as a case file writes it (`[aero.deck]`): the grid and any of
/// the columns, each one row per Mach number of one value per angle.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeckData {
    /// The Mach numbers (none given: empty).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub mach: Vec<f64>,
    /// The angles (deg) (none given: empty).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub alpha_deg: Vec<f64>,
    /// Cm rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) cm: Option<Vec<Vec<f64>>>,
    /// CN rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) cn: Option<Vec<Vec<f64>>>,
    /// Cm_q + Cm_alphadot rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) cm_q_plus_alphadot: Option<Vec<Vec<f64>>>,
    /// Magnus moment rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) cm_magnus: Option<Vec<Vec<f64>>>,
    /// C_A rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) c_axial: Option<Vec<Vec<f64>>>,
    /// Cl_p rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) cl_p: Option<Vec<Vec<f64>>>,
    /// Cl_delta rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) cl_delta: Option<Vec<Vec<f64>>>,
    /// Cm_delta rows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) cm_delta: Option<Vec<Vec<f64>>>,
    /// Polynomials in the total angle added to columns (`[aero.deck.add]`,
    /// module docs), by column name.
    #[serde(default, skip_serializing_if = "AddedTerms::is_empty")]
    pub add: AddedTerms,
}

impl DeckData {
    /// The rows given for `column`.
    pub fn rows(&self, column: DeckColumn) -> Option<&Vec<Vec<f64>>> {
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

    /// The rows given for `column`, to set or take.
    pub fn rows_mut(&mut self, column: DeckColumn) -> &mut Option<Vec<Vec<f64>>> {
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

impl TryFrom<DeckData> for Deck {
    type Error = DeckError;
    fn try_from(mut d: DeckData) -> Result<Self, DeckError> {
        // A column given by its polynomial alone has a table of zeros.
        for c in DeckColumn::ALL {
            if d.add.get(c).is_some() && d.rows(c).is_none() {
                *d.rows_mut(c) = Some(vec![vec![0.0; d.alpha_deg.len()]; d.mach.len()]);
            }
        }
        let given = DeckColumn::ALL
            .into_iter()
            .filter_map(|c| d.rows_mut(c).take().map(|rows| (c, rows)))
            .collect();
        let mut deck = Deck::new(d.mach, d.alpha_deg, given)?;
        for c in DeckColumn::ALL {
            if let Some(a) = d.add.get_mut(c).take() {
                deck = deck.with_added(c, a)?;
            }
        }
        Ok(deck)
    }
}

impl From<Deck> for DeckData {
    fn from(deck: Deck) -> Self {
        let mut d = DeckData {
            mach: deck.mach,
            alpha_deg: deck.alpha_deg,
            ..DeckData::default()
        };
        for (c, curves) in DeckColumn::ALL.into_iter().zip(deck.columns) {
            *d.rows_mut(c) = curves.map(|rows| rows.iter().map(|p| p.values().to_vec()).collect());
        }
        for (c, a) in DeckColumn::ALL.into_iter().zip(deck.added) {
            *d.add.get_mut(c) = a;
        }
        d
    }
}
