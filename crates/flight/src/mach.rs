//! Aerodynamic coefficients tabulated against the Mach number
//! (docs/model.md §11.1).
//!
//! A [`MachTable`] holds strictly increasing Mach numbers and, for any of
//! the [`Coefficient`]s, one value per Mach number. Between two Mach numbers
//! a coefficient is interpolated linearly; below the first and above the
//! last it keeps the end value:
//!
//! ```text
//! C(M) = C_0                                          M <= M_0
//! C(M) = C_k + (C_{k+1} - C_k) (M - M_k)/(M_{k+1} - M_k)   M_k <= M <= M_{k+1}
//! C(M) = C_{n-1}                                      M >= M_{n-1}
//! ```

use crate::coefficient::Coefficient;
use crate::fmt::Num;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The column of a table that broke a rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum MachColumn {
    /// The Mach numbers.
    Mach,
    /// A coefficient's values.
    Coefficient(Coefficient),
}

impl fmt::Display for MachColumn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MachColumn::Mach => f.write_str("mach"),
            MachColumn::Coefficient(c) => c.fmt(f),
        }
    }
}

/// A Mach table that cannot be built: the column, the element (none when
/// the rule is about the whole column, such as its length), the rule and
/// the offending value (a length as a float for the length rules).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
#[error(
    "Mach table: {column}{} must be {rule}, got {}",
    .index.map_or(String::new(), |k| format!("[{k}]")),
    Num(*.value)
)]
pub struct MachTableError {
    pub column: MachColumn,
    /// The element, when the rule is about one element.
    pub index: Option<usize>,
    /// The rule broken.
    pub rule: MachRule,
    /// The offending value.
    pub value: f64,
}

/// A rule of a [`MachTable`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum MachRule {
    /// The table has at least two Mach numbers.
    MinPoints,
    /// Every Mach number is finite and >= 0.
    MachRange,
    /// The Mach numbers increase strictly.
    Increasing,
    /// A column has one value per Mach number.
    Length,
    /// Every value of a column is finite.
    Finite,
    /// A coefficient has one column at most.
    Once,
}

impl MachRule {
    /// The rule, phrased to follow "must be".
    pub fn phrase(self) -> &'static str {
        match self {
            MachRule::MinPoints => "at least 2 Mach numbers long",
            MachRule::MachRange => "finite and >= 0",
            MachRule::Increasing => "greater than the Mach number before it (strictly increasing)",
            MachRule::Length => "as long as mach",
            MachRule::Finite => "finite",
            MachRule::Once => "given once",
        }
    }
}

impl fmt::Display for MachRule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.phrase())
    }
}

/// Coefficients against the Mach number: always valid (at least two finite,
/// non-negative, strictly increasing Mach numbers; each column as long, of
/// finite values).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "MachTableData", into = "MachTableData")]
pub struct MachTable {
    mach: Vec<f64>,
    columns: [Option<Vec<f64>>; 8],
}

/// The serialized form of a [`MachTable`]: Mach numbers and named columns,
/// checked by [`MachTable::new`] when read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct MachTableData {
    /// The Mach numbers.
    pub(crate) mach: Vec<f64>,
    pub(crate) columns: Vec<(Coefficient, Vec<f64>)>,
}

impl TryFrom<MachTableData> for MachTable {
    type Error = MachTableError;
    fn try_from(d: MachTableData) -> Result<Self, Self::Error> {
        MachTable::new(d.mach, d.columns)
    }
}

impl From<MachTable> for MachTableData {
    fn from(t: MachTable) -> Self {
        let columns = Coefficient::ALL
            .iter()
            .zip(t.columns)
            .filter_map(|(&c, v)| v.map(|v| (c, v)))
            .collect();
        MachTableData {
            mach: t.mach,
            columns,
        }
    }
}

fn bad<T>(
    column: MachColumn,
    index: Option<usize>,
    rule: MachRule,
    value: f64,
) -> Result<T, MachTableError> {
    Err(MachTableError {
        column,
        index,
        rule,
        value,
    })
}

impl MachTable {
    /// Checks and builds a table from Mach numbers and named columns.
    pub fn new(
        mach: Vec<f64>,
        columns: Vec<(Coefficient, Vec<f64>)>,
    ) -> Result<Self, MachTableError> {
        for (k, &m) in mach.iter().enumerate() {
            if !(m.is_finite() && m >= 0.0) {
                return bad(MachColumn::Mach, Some(k), MachRule::MachRange, m);
            }
            if k > 0 && m <= mach[k - 1] {
                return bad(MachColumn::Mach, Some(k), MachRule::Increasing, m);
            }
        }
        if mach.len() < 2 {
            return bad(
                MachColumn::Mach,
                None,
                MachRule::MinPoints,
                mach.len() as f64,
            );
        }
        let mut table = MachTable {
            mach,
            columns: Default::default(),
        };
        for (c, values) in columns {
            let column = MachColumn::Coefficient(c);
            if table.columns[c.index()].is_some() {
                return bad(column, None, MachRule::Once, values.len() as f64);
            }
            if values.len() != table.mach.len() {
                return bad(column, None, MachRule::Length, values.len() as f64);
            }
            if let Some(k) = values.iter().position(|v| !v.is_finite()) {
                return bad(column, Some(k), MachRule::Finite, values[k]);
            }
            table.columns[c.index()] = Some(values);
        }
        Ok(table)
    }

    /// The Mach numbers.
    pub fn mach(&self) -> &[f64] {
        &self.mach
    }

    /// The values of a coefficient, if the table has its column.
    pub(crate) fn column(&self, coef: Coefficient) -> Option<&[f64]> {
        self.columns[coef.index()].as_deref()
    }

    /// True when the table has the coefficient's column.
    pub fn has(&self, coef: Coefficient) -> bool {
        self.columns[coef.index()].is_some()
    }

    /// The coefficient at Mach number `mach`, interpolated linearly and
    /// constant beyond the ends (NaN for a NaN Mach number); `None` when the
    /// table has no column for it. Does not allocate.
    #[inline]
    pub fn value(&self, coef: Coefficient, mach: f64) -> Option<f64> {
        let c = self.columns[coef.index()].as_deref()?;
        let m = &self.mach;
        let last = m.len() - 1;
        if mach.is_nan() {
            return Some(f64::NAN);
        }
        if mach <= m[0] {
            return Some(c[0]);
        }
        if mach >= m[last] {
            return Some(c[last]);
        }
        // m[0] < mach < m[last]: the first k with m[k] > mach is in 1..=last.
        let k = m.partition_point(|&x| x <= mach);
        let (m0, m1, c0, c1) = (m[k - 1], m[k], c[k - 1], c[k]);
        if mach == m0 {
            return Some(c0);
        }
        let t = (mach - m0) / (m1 - m0);
        let step = c1 - c0;
        Some(if step.is_finite() {
            c0 + step * t
        } else {
            // Values of opposite sign near f64::MAX: weigh them instead.
            c0 * (1.0 - t) + c1 * t
        })
    }

    /// The largest |value| of a coefficient's column (`None` without one).
    pub fn max_abs(&self, coef: Coefficient) -> Option<f64> {
        self.column(coef)
            .map(|c| c.iter().fold(0.0_f64, |a, v| a.max(v.abs())))
    }
}

/// A coefficient at Mach number `mach`: its column of `table` when the
/// table has one, else `scalar` (the rule both models read a coefficient
/// by, docs/model.md §11.1). Does not allocate.
#[inline]
pub(crate) fn tabled_or(
    table: Option<&MachTable>,
    coef: Coefficient,
    mach: f64,
    scalar: f64,
) -> f64 {
    table.and_then(|t| t.value(coef, mach)).unwrap_or(scalar)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> MachTable {
        MachTable::new(
            vec![0.5, 1.0, 2.0],
            vec![
                (Coefficient::CmAlpha, vec![-10.0, -20.0, -5.0]),
                (Coefficient::ClP, vec![1.0, 1.0, 1.0]),
            ],
        )
        .unwrap()
    }

    #[test]
    fn interpolation_returns_the_nodes_at_the_nodes() {
        let t = table();
        for (m, c) in [(0.5, -10.0), (1.0, -20.0), (2.0, -5.0)] {
            assert_eq!(t.value(Coefficient::CmAlpha, m), Some(c));
        }
    }

    #[test]
    fn interpolation_is_linear_between_nodes() {
        let t = table();
        assert_eq!(t.value(Coefficient::CmAlpha, 0.75), Some(-15.0));
        assert_eq!(t.value(Coefficient::CmAlpha, 1.5), Some(-12.5));
        assert_eq!(t.value(Coefficient::CmAlpha, 1.25), Some(-16.25));
    }

    #[test]
    fn interpolation_is_constant_beyond_the_ends() {
        let t = table();
        assert_eq!(t.value(Coefficient::CmAlpha, 0.0), Some(-10.0));
        assert_eq!(t.value(Coefficient::CmAlpha, 0.1), Some(-10.0));
        assert_eq!(t.value(Coefficient::CmAlpha, 3.0), Some(-5.0));
        assert_eq!(t.value(Coefficient::CmAlpha, f64::INFINITY), Some(-5.0));
        assert!(t.value(Coefficient::CmAlpha, f64::NAN).unwrap().is_nan());
    }

    #[test]
    fn interpolation_between_extreme_values_stays_finite() {
        let t = MachTable::new(
            vec![0.0, f64::MAX],
            vec![(Coefficient::CmAlpha, vec![-f64::MAX, f64::MAX])],
        )
        .unwrap();
        for m in [1.0, 1e300, f64::MAX / 2.0, f64::MAX * 0.999] {
            let c = t.value(Coefficient::CmAlpha, m).unwrap();
            assert!(c.is_finite(), "M = {m}: {c}");
        }
        assert_eq!(t.value(Coefficient::CmAlpha, f64::MAX / 2.0), Some(0.0));
    }

    #[test]
    fn a_coefficient_without_a_column_has_no_value() {
        let t = table();
        assert_eq!(t.value(Coefficient::CnAlpha, 1.0), None);
        assert!(t.has(Coefficient::ClP) && !t.has(Coefficient::CAxial));
        assert_eq!(t.max_abs(Coefficient::CmAlpha), Some(20.0));
    }

    #[test]
    fn bad_tables_name_the_column_index_and_rule() {
        let e = MachTable::new(vec![0.5, 1.0, 1.0], vec![]).unwrap_err();
        assert_eq!(
            (e.column, e.index, e.rule, e.value),
            (MachColumn::Mach, Some(2), MachRule::Increasing, 1.0)
        );
        assert_eq!(
            e.to_string(),
            "Mach table: mach[2] must be greater than the Mach number before it \
             (strictly increasing), got 1"
        );
        let e = MachTable::new(vec![-0.5, 1.0], vec![]).unwrap_err();
        assert_eq!((e.index, e.rule), (Some(0), MachRule::MachRange));
        let e = MachTable::new(vec![f64::NAN, 1.0], vec![]).unwrap_err();
        assert_eq!((e.index, e.rule), (Some(0), MachRule::MachRange));
        let e = MachTable::new(vec![1.0], vec![]).unwrap_err();
        assert_eq!((e.index, e.rule, e.value), (None, MachRule::MinPoints, 1.0));
        let e = MachTable::new(vec![1.0, 2.0], vec![(Coefficient::CAxial, vec![0.3])]).unwrap_err();
        assert_eq!(
            (e.column, e.index, e.rule, e.value),
            (
                MachColumn::Coefficient(Coefficient::CAxial),
                None,
                MachRule::Length,
                1.0
            )
        );
        assert_eq!(
            e.to_string(),
            "Mach table: c_axial must be as long as mach, got 1"
        );
        let e = MachTable::new(
            vec![1.0, 2.0],
            vec![(Coefficient::ClDelta, vec![0.3, f64::INFINITY])],
        )
        .unwrap_err();
        assert_eq!((e.index, e.rule), (Some(1), MachRule::Finite));
        let e = MachTable::new(
            vec![1.0, 2.0],
            vec![
                (Coefficient::ClP, vec![0.3, 0.2]),
                (Coefficient::ClP, vec![0.3, 0.2]),
            ],
        )
        .unwrap_err();
        assert_eq!(e.rule, MachRule::Once);
    }

    #[test]
    fn serialized_tables_are_checked_when_read() {
        let t = table();
        let data = MachTableData::from(t.clone());
        assert_eq!(MachTable::try_from(data.clone()), Ok(t));
        let bad = MachTableData {
            mach: vec![2.0, 1.0],
            ..data
        };
        assert!(MachTable::try_from(bad).is_err());
    }
}
