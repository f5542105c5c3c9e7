//! The coefficients a deck may tabulate, their names in case files and
//! CSV decks, and the coefficient of the linear model each replaces.

use crate::coefficient::Coefficient;

/// A coefficient a deck may tabulate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum DeckColumn {
    /// `cm`: the static moment coefficient Cm(M, alpha_t) (0 at 0).
    Cm,
    /// `cn`: the normal force coefficient CN(M, alpha_t) (0 at 0).
    Cn,
    /// `cm_q_plus_alphadot`: the damping Cm_q + Cm_alphadot.
    CmQPlusAlphadot,
    /// `cm_magnus`: the Magnus moment per unit p d/2V (0 at 0).
    CmMagnus,
    /// `c_axial`: the axial force coefficient C_A.
    CAxial,
    /// `cl_p`: the roll damping Cl_p.
    ClP,
    /// `cl_delta`: the roll moment of fin cant per rad.
    ClDelta,
    /// `cm_delta`: the trim moment per rad of delta.
    CmDelta,
}

impl DeckColumn {
    /// Every column, in the order of case files and CSV decks.
    pub const ALL: [DeckColumn; 8] = [
        DeckColumn::Cm,
        DeckColumn::Cn,
        DeckColumn::CmQPlusAlphadot,
        DeckColumn::CmMagnus,
        DeckColumn::CAxial,
        DeckColumn::ClP,
        DeckColumn::ClDelta,
        DeckColumn::CmDelta,
    ];

    /// The name in case files and CSV decks.
    pub fn name(self) -> &'static str {
        match self {
            DeckColumn::Cm => "cm",
            DeckColumn::Cn => "cn",
            DeckColumn::CmQPlusAlphadot => "cm_q_plus_alphadot",
            DeckColumn::CmMagnus => "cm_magnus",
            DeckColumn::CAxial => "c_axial",
            DeckColumn::ClP => "cl_p",
            DeckColumn::ClDelta => "cl_delta",
            DeckColumn::CmDelta => "cm_delta",
        }
    }

    /// The column of that name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    /// Whether the column is a force or moment itself, 0 at alpha_t = 0
    /// (`cm`, `cn`, `cm_magnus`), rather than a coefficient of a rate.
    pub fn zero_at_zero(self) -> bool {
        matches!(self, DeckColumn::Cm | DeckColumn::Cn | DeckColumn::CmMagnus)
    }

    /// The coefficient of the linear model that the column replaces: `cm`
    /// Cm_alpha, `cn` Cn_alpha, `cm_magnus` Cm_pbeta, the others their own.
    pub fn coefficient(self) -> Coefficient {
        match self {
            DeckColumn::Cm => Coefficient::CmAlpha,
            DeckColumn::Cn => Coefficient::CnAlpha,
            DeckColumn::CmQPlusAlphadot => Coefficient::CmQPlusAlphadot,
            DeckColumn::CmMagnus => Coefficient::CmPbeta,
            DeckColumn::CAxial => Coefficient::CAxial,
            DeckColumn::ClP => Coefficient::ClP,
            DeckColumn::ClDelta => Coefficient::ClDelta,
            DeckColumn::CmDelta => Coefficient::CmDelta,
        }
    }

    /// The column that replaces `coefficient` (each coefficient has one).
    pub fn of(coefficient: Coefficient) -> Self {
        match coefficient {
            Coefficient::CmAlpha => DeckColumn::Cm,
            Coefficient::CnAlpha => DeckColumn::Cn,
            Coefficient::CmQPlusAlphadot => DeckColumn::CmQPlusAlphadot,
            Coefficient::CmPbeta => DeckColumn::CmMagnus,
            Coefficient::CAxial => DeckColumn::CAxial,
            Coefficient::ClP => DeckColumn::ClP,
            Coefficient::ClDelta => DeckColumn::ClDelta,
            Coefficient::CmDelta => DeckColumn::CmDelta,
        }
    }

    /// The column's place in [`DeckColumn::ALL`].
    pub(super) fn index(self) -> usize {
        self as usize
    }
}
