//! The static moment coefficient tabulated against the total angle of
//! attack, Cm(alpha_t), as aerodynamic databases give it (docs/model.md
//! §11.2).
//!
//! An [`AlphaTable`] holds angles from 0, strictly increasing, up to at most
//! 90 deg, and Cm at each, with Cm(0) = 0 (a symmetric body has no moment at
//! zero angle). Between the angles it interpolates by the monotone
//! piecewise cubic Hermite interpolant of Fritsch and Carlson
//! ([`crate::pchip`]: a continuous slope, monotone wherever the data are).
//! Beyond the last angle Cm keeps its last value.
//!
//! Both models read it: the 6-DOF's static moment is Cm(alpha_t) q'S d,
//! and the theory's slope is Cm(delta)/delta (its linear forms take the
//! slope at 0, [`AlphaTable::slope_at_zero`]).

use crate::fmt::Num;
use crate::pchip::Pchip;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A rule an alpha table breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AlphaRule {
    /// At least two angles.
    MinPoints,
    /// The first angle is 0.
    StartsAtZero,
    /// The angles increase strictly.
    Increasing,
    /// No angle above 90 deg.
    AtMost90,
    /// Every value is finite.
    Finite,
    /// As many Cm values as angles.
    Length,
    /// Cm(0) = 0.
    ZeroAtZero,
}

impl AlphaRule {
    /// The rule, phrased to follow "must be".
    pub fn phrase(self) -> &'static str {
        match self {
            AlphaRule::MinPoints => "at least 2 angles long",
            AlphaRule::StartsAtZero => "0 at its first entry (the table starts at alpha_t = 0)",
            AlphaRule::Increasing => "greater than the angle before it (strictly increasing)",
            AlphaRule::AtMost90 => "at most 90 deg",
            AlphaRule::Finite => "finite",
            AlphaRule::Length => "as long as alpha_deg",
            AlphaRule::ZeroAtZero => "0 at alpha_t = 0 (a symmetric body has no moment there)",
        }
    }
}

impl fmt::Display for AlphaRule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.phrase())
    }
}

/// Which list of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AlphaColumn {
    AlphaDeg,
    Cm,
}

impl AlphaColumn {
    /// The name in case files.
    pub fn name(self) -> &'static str {
        match self {
            AlphaColumn::AlphaDeg => "alpha_deg",
            AlphaColumn::Cm => "cm",
        }
    }
}

/// Why a table is refused: the list, the entry (from 0; `None` for the list
/// as a whole), the rule and the offending value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{} must be {rule}, got {}", column.name(), index.map_or(String::new(), |i| format!("[{i}]")), Num(*value))]
pub struct AlphaTableError {
    /// The list.
    pub column: AlphaColumn,
    /// The entry.
    pub index: Option<usize>,
    pub rule: AlphaRule,
    /// The value (the length for a length rule).
    pub value: f64,
}

/// Cm against the total angle: always valid (module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "AlphaTableData", into = "AlphaTableData")]
pub struct AlphaTable {
    /// Cm against the angle (rad).
    curve: Pchip,
    /// The angles as given (deg), for serialization.
    alpha_deg: Vec<f64>,
}

/// The serialized form of an [`AlphaTable`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct AlphaTableData {
    /// The angles (deg).
    pub(crate) alpha_deg: Vec<f64>,
    /// Cm at each.
    pub(crate) cm: Vec<f64>,
}

impl TryFrom<AlphaTableData> for AlphaTable {
    type Error = AlphaTableError;
    fn try_from(d: AlphaTableData) -> Result<Self, Self::Error> {
        AlphaTable::new(d.alpha_deg, d.cm)
    }
}

impl From<AlphaTable> for AlphaTableData {
    fn from(t: AlphaTable) -> Self {
        AlphaTableData {
            cm: t.curve.values().to_vec(),
            alpha_deg: t.alpha_deg,
        }
    }
}

fn refuse<T>(
    column: AlphaColumn,
    index: Option<usize>,
    rule: AlphaRule,
    value: f64,
) -> Result<T, AlphaTableError> {
    Err(AlphaTableError {
        column,
        index,
        rule,
        value,
    })
}

impl AlphaTable {
    /// Checks and builds a table from angles (deg) and Cm values.
    pub fn new(alpha_deg: Vec<f64>, cm: Vec<f64>) -> Result<Self, AlphaTableError> {
        use AlphaColumn::{AlphaDeg, Cm};
        for (k, &a) in alpha_deg.iter().enumerate() {
            if !a.is_finite() {
                return refuse(AlphaDeg, Some(k), AlphaRule::Finite, a);
            }
            if k == 0 && a != 0.0 {
                return refuse(AlphaDeg, Some(0), AlphaRule::StartsAtZero, a);
            }
            if k > 0 && a <= alpha_deg[k - 1] {
                return refuse(AlphaDeg, Some(k), AlphaRule::Increasing, a);
            }
            if a > 90.0 {
                return refuse(AlphaDeg, Some(k), AlphaRule::AtMost90, a);
            }
        }
        if alpha_deg.len() < 2 {
            return refuse(AlphaDeg, None, AlphaRule::MinPoints, alpha_deg.len() as f64);
        }
        if cm.len() != alpha_deg.len() {
            return refuse(Cm, None, AlphaRule::Length, cm.len() as f64);
        }
        for (k, &c) in cm.iter().enumerate() {
            if !c.is_finite() {
                return refuse(Cm, Some(k), AlphaRule::Finite, c);
            }
        }
        if cm[0] != 0.0 {
            return refuse(Cm, Some(0), AlphaRule::ZeroAtZero, cm[0]);
        }
        let alpha: Vec<f64> = alpha_deg.iter().map(|a| a.to_radians()).collect();
        Ok(Self {
            curve: Pchip::new(alpha, cm),
            alpha_deg,
        })
    }

    /// The angles (deg).
    pub fn alpha_deg(&self) -> &[f64] {
        &self.alpha_deg
    }

    #[cfg(test)]
    fn cm_values(&self) -> &[f64] {
        self.curve.values()
    }

    /// The angles (rad): the knots between which the interpolant is one
    /// cubic.
    pub fn alpha_rad(&self) -> &[f64] {
        self.curve.knots()
    }

    /// The last angle (rad).
    pub fn alpha_max_rad(&self) -> f64 {
        self.curve.x_max()
    }

    /// dCm/dalpha at 0 (per rad): the slope the linear theories use.
    pub fn slope_at_zero(&self) -> f64 {
        self.curve.slope(0)
    }

    /// Cm at total angle `alpha_rad` (>= 0; the last value beyond the
    /// table; NaN for a NaN angle, which no comparison places in the
    /// table). Does not allocate.
    #[inline]
    #[cfg(test)]
    pub(crate) fn cm(&self, alpha_rad: f64) -> f64 {
        if alpha_rad <= 0.0 {
            return 0.0;
        }
        self.curve.value(alpha_rad)
    }

    /// Cm(alpha) / alpha (per rad), the slope of the secant from 0: the
    /// static moment's effective slope at that angle; its limit, the slope at
    /// 0, at alpha = 0.
    #[inline]
    pub fn cm_over_alpha(&self, alpha_rad: f64) -> f64 {
        self.curve.over_x(alpha_rad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples of Cm = -30 alpha + 40 alpha^3 (per rad) every 2 deg to 30.
    fn cubic_table() -> AlphaTable {
        let alpha: Vec<f64> = (0..=15).map(|k| 2.0 * k as f64).collect();
        let cm = alpha
            .iter()
            .map(|a: &f64| {
                let r = a.to_radians();
                -30.0 * r + 40.0 * r * r * r
            })
            .collect();
        AlphaTable::new(alpha, cm).unwrap()
    }

    /// The interpolant passes through the data, keeps the slope continuous,
    /// and follows a smooth monotone law between the nodes to 2e-3 of it
    /// (Cm there is about -4; the error grows towards the law's minimum at
    /// 28.6 deg, where PCHIP flattens, as it does at every extremum of the
    /// data, so the check stops at 24 deg).
    #[test]
    fn pchip_interpolates_a_smooth_law_with_a_continuous_slope() {
        let t = cubic_table();
        for (a, c) in t.alpha_deg().iter().zip(t.cm_values()) {
            assert!((t.cm(a.to_radians()) - c).abs() < 1e-14);
        }
        let law = |r: f64| -30.0 * r + 40.0 * r * r * r;
        let mut worst = 0.0_f64;
        for k in 0..=2400 {
            let r = (24.0 * k as f64 / 2400.0).to_radians();
            worst = worst.max((t.cm(r) - law(r)).abs());
        }
        assert!(worst < 2e-3, "{worst}");
        // The slope is continuous at an interior node.
        let node = 10f64.to_radians();
        let h = 1e-7;
        let left = (t.cm(node) - t.cm(node - h)) / h;
        let right = (t.cm(node + h) - t.cm(node)) / h;
        assert!((left - right).abs() < 1e-4, "{left} {right}");
        // The slope at 0 is close to the law's -30, and Cm/alpha tends to it.
        assert!(
            (t.slope_at_zero() + 30.0).abs() < 0.2,
            "{}",
            t.slope_at_zero()
        );
        assert!((t.cm_over_alpha(0.0) - t.slope_at_zero()).abs() < 1e-12);
        let r = 1e-9;
        assert!((t.cm_over_alpha(r) - t.cm(r) / r).abs() < 1e-6);
    }

    /// Monotone data give a monotone curve (no overshoot between nodes).
    #[test]
    fn monotone_data_give_a_monotone_curve() {
        let t = AlphaTable::new(
            vec![0.0, 5.0, 10.0, 30.0, 60.0],
            vec![0.0, -1.0, -1.1, -1.1, -3.0],
        )
        .unwrap();
        let mut last = 0.0;
        for k in 0..=6000 {
            let c = t.cm((60.0 * k as f64 / 6000.0).to_radians());
            assert!(c <= last + 1e-15, "{c} after {last}");
            last = c;
        }
        assert_eq!(t.cm(80f64.to_radians()), -3.0);
    }

    /// A NaN angle (a 6-DOF state gone non-finite) reads NaN, never an
    /// index out of the table; so do the slopes, and infinite angles read
    /// the ends.
    #[test]
    fn a_non_finite_angle_never_indexes_out_of_the_table() {
        let t = cubic_table();
        assert!(t.cm(f64::NAN).is_nan());
        assert!(t.cm_over_alpha(f64::NAN).is_nan());
        assert!(t.cm(-f64::NAN).is_nan());
        assert_eq!(t.cm(f64::INFINITY), *t.cm_values().last().unwrap());
        assert_eq!(t.cm(f64::NEG_INFINITY), 0.0);
        assert_eq!(t.cm_over_alpha(f64::INFINITY), 0.0);
    }

    /// Every bad table is one error naming the list, the entry and the rule.
    #[test]
    fn bad_tables_name_the_list_the_entry_and_the_rule() {
        let cases: [(Vec<f64>, Vec<f64>, &str); 7] = [
            (
                vec![1.0, 2.0],
                vec![0.0, 1.0],
                "alpha_deg[0] must be 0 at its first entry",
            ),
            (
                vec![0.0, 5.0, 5.0],
                vec![0.0, 1.0, 2.0],
                "alpha_deg[2] must be greater",
            ),
            (
                vec![0.0, 10.0, 5.0],
                vec![0.0, 1.0, 2.0],
                "alpha_deg[2] must be greater",
            ),
            (
                vec![0.0, 95.0],
                vec![0.0, 1.0],
                "alpha_deg[1] must be at most 90 deg",
            ),
            (
                vec![0.0, 5.0],
                vec![0.0],
                "cm must be as long as alpha_deg, got 1",
            ),
            (
                vec![0.0, 5.0],
                vec![0.1, 1.0],
                "cm[0] must be 0 at alpha_t = 0",
            ),
            (
                vec![0.0, f64::NAN],
                vec![0.0, 1.0],
                "alpha_deg[1] must be finite",
            ),
        ];
        for (a, c, want) in cases {
            let e = AlphaTable::new(a, c).unwrap_err().to_string();
            assert!(e.starts_with(want), "{e}");
        }
        let e = AlphaTable::new(vec![0.0, 5.0], vec![0.0, f64::NAN]).unwrap_err();
        assert_eq!(e.to_string(), "cm[1] must be finite, got not a number");
        let e = AlphaTable::new(vec![0.0], vec![0.0]).unwrap_err();
        assert!(e.to_string().starts_with("alpha_deg must be at least 2"));
    }
}
