//! The tabled aerodynamic coefficients, declared once: which they are
//! ([`Coefficient`]: their names in case files and symbols in the report's
//! notation) and one value of anything per coefficient ([`PerCoefficient`]:
//! the scalars, every coefficient at one Mach number, a table's columns).
//! `crate::tabled` holds a vehicle's coefficients in the forms a case may
//! give them.

use serde::{Deserialize, Serialize};
use std::fmt;

/// A coefficient that a Mach table or a deck may tabulate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Coefficient {
    /// Cm_alpha, per rad.
    CmAlpha,
    /// Cm_q + Cm_alphadot, per unit (q d / 2V).
    CmQPlusAlphadot,
    /// Cm_pbeta, per rad per unit (p d / 2V).
    CmPbeta,
    /// Cm_delta, per rad of delta.
    CmDelta,
    /// Cn_alpha, normal force per rad.
    CnAlpha,
    /// C_axial, axial force coefficient.
    CAxial,
    /// Cl_p, roll damping per unit (p d / 2V).
    ClP,
    /// Cl_delta, roll moment per rad of fin cant.
    ClDelta,
}

impl Coefficient {
    /// Every coefficient, in the order of the enum (and of case files).
    pub const ALL: [Coefficient; 8] = [
        Coefficient::CmAlpha,
        Coefficient::CmQPlusAlphadot,
        Coefficient::CmPbeta,
        Coefficient::CmDelta,
        Coefficient::CnAlpha,
        Coefficient::CAxial,
        Coefficient::ClP,
        Coefficient::ClDelta,
    ];

    /// The names in case files, in the order of [`Coefficient::ALL`].
    pub const NAMES: [&'static str; 8] = [
        "cm_alpha",
        "cm_q_plus_alphadot",
        "cm_pbeta",
        "cm_delta",
        "cn_alpha",
        "c_axial",
        "cl_p",
        "cl_delta",
    ];

    /// The symbols in the report's notation, in the order of
    /// [`Coefficient::ALL`].
    pub(crate) const SYMBOLS: [&'static str; 8] = [
        "Cm_alpha",
        "Cm_q + Cm_alphadot",
        "Cm_pbeta",
        "Cm_delta",
        "Cn_alpha",
        "C_axial",
        "Cl_p",
        "Cl_delta",
    ];

    /// The name in case files (and in the messages about them).
    pub fn name(self) -> &'static str {
        Self::NAMES[self.index()]
    }

    /// The symbol in the report's notation, as the models' messages write it.
    pub(crate) fn symbol(self) -> &'static str {
        Self::SYMBOLS[self.index()]
    }

    /// The coefficient of that name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The position in [`Coefficient::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Coefficient {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One `T` per [`Coefficient`]: the scalars (`PerCoefficient<f64>`), every
/// coefficient at one Mach number, or the columns of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct PerCoefficient<T> {
    /// Cm_alpha, per rad.
    pub cm_alpha: T,
    /// Cm_q + Cm_alphadot, per unit (q d / 2V).
    pub cm_q_plus_alphadot: T,
    /// Cm_pbeta, per rad per unit (p d / 2V).
    pub cm_pbeta: T,
    /// Cm_delta, per rad of delta.
    pub cm_delta: T,
    /// Cn_alpha, normal force per rad.
    pub cn_alpha: T,
    /// C_axial, the axial force (drag) coefficient.
    pub c_axial: T,
    /// Cl_p, roll damping per unit (p d / 2V).
    pub cl_p: T,
    /// Cl_delta, roll moment per rad of fin cant.
    pub cl_delta: T,
}

impl PerCoefficient<f64> {
    /// Every coefficient 0 (usable in constants, where `Default` is not).
    pub const ZERO: Self = Self {
        cm_alpha: 0.0,
        cm_q_plus_alphadot: 0.0,
        cm_pbeta: 0.0,
        cm_delta: 0.0,
        cn_alpha: 0.0,
        c_axial: 0.0,
        cl_p: 0.0,
        cl_delta: 0.0,
    };
}

impl<T> PerCoefficient<T> {
    /// `f` of each coefficient, called in the order of [`Coefficient::ALL`].
    #[inline]
    pub fn from_fn(mut f: impl FnMut(Coefficient) -> T) -> Self {
        Self {
            cm_alpha: f(Coefficient::CmAlpha),
            cm_q_plus_alphadot: f(Coefficient::CmQPlusAlphadot),
            cm_pbeta: f(Coefficient::CmPbeta),
            cm_delta: f(Coefficient::CmDelta),
            cn_alpha: f(Coefficient::CnAlpha),
            c_axial: f(Coefficient::CAxial),
            cl_p: f(Coefficient::ClP),
            cl_delta: f(Coefficient::ClDelta),
        }
    }

    /// The coefficient's value.
    #[inline]
    pub fn get(&self, coef: Coefficient) -> &T {
        match coef {
            Coefficient::CmAlpha => &self.cm_alpha,
            Coefficient::CmQPlusAlphadot => &self.cm_q_plus_alphadot,
            Coefficient::CmPbeta => &self.cm_pbeta,
            Coefficient::CmDelta => &self.cm_delta,
            Coefficient::CnAlpha => &self.cn_alpha,
            Coefficient::CAxial => &self.c_axial,
            Coefficient::ClP => &self.cl_p,
            Coefficient::ClDelta => &self.cl_delta,
        }
    }

    /// The coefficient's value, to change.
    pub fn get_mut(&mut self, coef: Coefficient) -> &mut T {
        match coef {
            Coefficient::CmAlpha => &mut self.cm_alpha,
            Coefficient::CmQPlusAlphadot => &mut self.cm_q_plus_alphadot,
            Coefficient::CmPbeta => &mut self.cm_pbeta,
            Coefficient::CmDelta => &mut self.cm_delta,
            Coefficient::CnAlpha => &mut self.cn_alpha,
            Coefficient::CAxial => &mut self.c_axial,
            Coefficient::ClP => &mut self.cl_p,
            Coefficient::ClDelta => &mut self.cl_delta,
        }
    }

    /// Each coefficient with its value, in the order of [`Coefficient::ALL`].
    pub fn iter(&self) -> impl Iterator<Item = (Coefficient, &T)> {
        Coefficient::ALL.into_iter().map(move |c| (c, self.get(c)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_fields_follow_one_order() {
        for (k, c) in Coefficient::ALL.into_iter().enumerate() {
            assert_eq!(c.index(), k);
            assert_eq!(Coefficient::from_name(c.name()), Some(c));
        }
        let set = PerCoefficient::from_fn(|c| c.index());
        for (c, &k) in set.iter() {
            assert_eq!(c.index(), k);
        }
        assert_eq!(Coefficient::from_name("cm_alpha3"), None);
    }
}
