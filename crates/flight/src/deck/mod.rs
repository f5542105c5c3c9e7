//! An aerodynamic deck: coefficients tabulated against the Mach number and
//! the total angle of attack alpha_t, as wind tunnels, ranges, CFD and
//! semi-empirical codes give them.
//!
//! A [`Deck`] holds a grid of Mach numbers (strictly increasing, at least
//! one) and of angles (from 0, strictly increasing, at most 90 deg, at least
//! two), and for each coefficient it tabulates ([`DeckColumn`]) one row per
//! Mach number of one value per angle. `cm`, `cn` and `cm_magnus` are the
//! static moment, normal force and Magnus moment themselves (not their
//! slopes), so each must be 0 at alpha_t = 0, where a symmetric body has
//! none.
//!
//! A coefficient at (M, alpha_t) is read in two steps:
//! on each of the two Mach rows around M, the monotone cubic of
//! `crate::pchip` in alpha_t (as the alpha table reads Cm), then linearly
//! in M between the two rows. Beyond the last angle, and below the first or
//! beyond the last Mach number, the end values hold. Reading allocates
//! nothing.

mod added;
mod column;
mod data;

pub use added::AddedTerms;
use added::{added, added_list};
pub use column::DeckColumn;
pub use data::DeckData;

use crate::coefficient::Coefficient;
use crate::fmt::Num;
use crate::pchip::Pchip;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A rule a deck breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DeckRule {
    /// At least one Mach number.
    MinMach,
    /// At least two angles.
    MinAngles,
    /// The first angle is 0.
    StartsAtZero,
    /// Strictly increasing.
    Increasing,
    /// No angle above 90 deg.
    AtMost90,
    /// A Mach number > 0.
    PositiveMach,
    Finite,
    /// One row per Mach number.
    Rows,
    /// One value per angle.
    RowLength,
    /// 0 at alpha_t = 0.
    ZeroAtZero,
    /// A column given once.
    Once,
    /// A polynomial of at most [`MAX_ADDED_TERMS`] terms.
    AddedTerms,
}

/// The most terms of a polynomial added to a column.
pub const MAX_ADDED_TERMS: usize = 8;

impl DeckRule {
    /// The rule, phrased to follow "must be".
    pub fn phrase(self) -> &'static str {
        match self {
            DeckRule::MinMach => "at least 1 Mach number long",
            DeckRule::MinAngles => "at least 2 angles long",
            DeckRule::StartsAtZero => "0 at its first entry (the deck starts at alpha_t = 0)",
            DeckRule::Increasing => "greater than the entry before it (strictly increasing)",
            DeckRule::AtMost90 => "at most 90 deg",
            DeckRule::PositiveMach => "> 0",
            DeckRule::Finite => "finite",
            DeckRule::Rows => "one row per Mach number",
            DeckRule::RowLength => "one value per angle of alpha_deg",
            DeckRule::ZeroAtZero => {
                "0 at alpha_t = 0 (a symmetric body has no force or moment there)"
            }
            DeckRule::Once => "given once",
            DeckRule::AddedTerms => "a list of 1 to 8 coefficients",
        }
    }
}

impl fmt::Display for DeckRule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.phrase())
    }
}

/// Why a deck is refused: the list (`mach`, `alpha_deg` or a coefficient's
/// name), the row and entry (from 0, where they apply), the rule and the
/// offending value (the length for a length rule).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{list}{}{} must be {rule}, got {}",
    row.map_or(String::new(), |r| format!("[{r}]")),
    index.map_or(String::new(), |i| format!("[{i}]")),
    Num(*value)
)]
pub struct DeckError {
    /// The list: `mach`, `alpha_deg` or a column's name.
    pub list: &'static str,
    /// The row (the Mach number's index) of a column.
    pub row: Option<usize>,
    /// The entry.
    pub index: Option<usize>,
    pub rule: DeckRule,
    pub value: f64,
}

fn refuse<T>(
    list: &'static str,
    row: Option<usize>,
    index: Option<usize>,
    rule: DeckRule,
    value: f64,
) -> Result<T, DeckError> {
    Err(DeckError {
        list,
        row,
        index,
        rule,
        value,
    })
}

/// Every column of a deck at one Mach number and total angle
/// ([`Deck::read`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DeckPoint {
    present: [bool; 8],
    value: [f64; 8],
    over_alpha: [f64; 8],
}

impl DeckPoint {
    /// The column's value, if the deck tabulates it.
    #[inline]
    pub fn value(&self, column: DeckColumn) -> Option<f64> {
        let i = column.index();
        self.present[i].then_some(self.value[i])
    }

    /// The column's value over alpha_t (for `cm`, `cn` and `cm_magnus`), if
    /// the deck tabulates it.
    #[inline]
    pub fn over_alpha(&self, column: DeckColumn) -> Option<f64> {
        let i = column.index();
        (self.present[i] && column.zero_at_zero()).then_some(self.over_alpha[i])
    }
}

/// Coefficients against Mach number and total angle: always valid (module
/// docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "DeckData", into = "DeckData")]
pub struct Deck {
    mach: Vec<f64>,
    alpha_deg: Vec<f64>,
    /// The angles (rad), which every curve shares.
    alpha_rad: Vec<f64>,
    /// Per column (in [`DeckColumn::ALL`] order), one curve in alpha_t (rad)
    /// per Mach number.
    columns: [Option<Vec<Pchip>>; 8],
    /// The same curves' (value, slope) at each node in one array, for
    /// [`Deck::read`]: row r of a column starts at its offset plus r times
    /// the number of angles.
    nodes: Vec<[f64; 2]>,
    /// Each column's offset in `nodes` (`None` when not tabulated).
    offsets: [Option<usize>; 8],
    /// The polynomial added to each column ([`AddedTerms`]).
    added: [Option<Vec<f64>>; 8],
}

/// Checks a list of increasing values: finite, strictly increasing.
fn increasing(list: &'static str, v: &[f64]) -> Result<(), DeckError> {
    for (k, &x) in v.iter().enumerate() {
        if !x.is_finite() {
            return refuse(list, None, Some(k), DeckRule::Finite, x);
        }
        if k > 0 && x <= v[k - 1] {
            return refuse(list, None, Some(k), DeckRule::Increasing, x);
        }
    }
    Ok(())
}

impl Deck {
    /// Checks and builds a deck from its Mach numbers, its angles (deg) and
    /// its columns, each one row per Mach number of one value per angle.
    pub fn new(
        mach: Vec<f64>,
        alpha_deg: Vec<f64>,
        given: Vec<(DeckColumn, Vec<Vec<f64>>)>,
    ) -> Result<Self, DeckError> {
        increasing("mach", &mach)?;
        if mach.is_empty() {
            return refuse("mach", None, None, DeckRule::MinMach, 0.0);
        }
        if mach[0] <= 0.0 {
            return refuse("mach", None, Some(0), DeckRule::PositiveMach, mach[0]);
        }
        increasing("alpha_deg", &alpha_deg)?;
        if alpha_deg.len() < 2 {
            let n = alpha_deg.len() as f64;
            return refuse("alpha_deg", None, None, DeckRule::MinAngles, n);
        }
        if alpha_deg[0] != 0.0 {
            let a = alpha_deg[0];
            return refuse("alpha_deg", None, Some(0), DeckRule::StartsAtZero, a);
        }
        if let Some(k) = alpha_deg.iter().position(|&a| a > 90.0) {
            return refuse("alpha_deg", None, Some(k), DeckRule::AtMost90, alpha_deg[k]);
        }
        let alpha: Vec<f64> = alpha_deg.iter().map(|a| a.to_radians()).collect();
        let mut columns: [Option<Vec<Pchip>>; 8] = Default::default();
        for (column, rows) in given {
            // (The curves share the angles: one search serves them all,
            // in [`Deck::read`].)
            let name = column.name();
            if columns[column.index()].is_some() {
                return refuse(name, None, None, DeckRule::Once, 2.0);
            }
            if rows.len() != mach.len() {
                return refuse(name, None, None, DeckRule::Rows, rows.len() as f64);
            }
            let mut curves = Vec::with_capacity(rows.len());
            for (r, row) in rows.into_iter().enumerate() {
                if row.len() != alpha.len() {
                    return refuse(name, Some(r), None, DeckRule::RowLength, row.len() as f64);
                }
                if let Some(k) = row.iter().position(|v| !v.is_finite()) {
                    return refuse(name, Some(r), Some(k), DeckRule::Finite, row[k]);
                }
                if column.zero_at_zero() && row[0] != 0.0 {
                    return refuse(name, Some(r), Some(0), DeckRule::ZeroAtZero, row[0]);
                }
                curves.push(Pchip::new(alpha.clone(), row));
            }
            columns[column.index()] = Some(curves);
        }
        let (mut nodes, mut offsets) = (Vec::new(), [None; 8]);
        for (slot, curves) in offsets.iter_mut().zip(&columns) {
            if let Some(curves) = curves {
                *slot = Some(nodes.len());
                for c in curves {
                    nodes.extend((0..alpha.len()).map(|k| [c.y(k), c.slope(k)]));
                }
            }
        }
        Ok(Self {
            mach,
            alpha_deg,
            alpha_rad: alpha,
            columns,
            nodes,
            offsets,
            added: Default::default(),
        })
    }

    /// The deck with the polynomial `a` in the total angle (rad) added to
    /// `column` ([`AddedTerms`]): the column, which the deck must tabulate,
    /// is then its table plus the polynomial, at every angle (beyond the
    /// last one too).
    pub fn with_added(mut self, column: DeckColumn, a: Vec<f64>) -> Result<Self, DeckError> {
        let list = added_list(column);
        if a.is_empty() || a.len() > MAX_ADDED_TERMS {
            return refuse(list, None, None, DeckRule::AddedTerms, a.len() as f64);
        }
        if let Some(k) = a.iter().position(|v| !v.is_finite()) {
            return refuse(list, None, Some(k), DeckRule::Finite, a[k]);
        }
        if !self.has(column) {
            return refuse(list, None, None, DeckRule::Rows, 0.0);
        }
        self.added[column.index()] = Some(a);
        Ok(self)
    }

    /// The polynomial added to `column` at `alpha_rad`: its value and its
    /// value over the angle (0, 0 without one).
    #[inline]
    fn added_at(&self, column: DeckColumn, alpha_rad: f64) -> (f64, f64) {
        match &self.added[column.index()] {
            Some(a) => added(a, column.zero_at_zero(), alpha_rad),
            None => (0.0, 0.0),
        }
    }

    /// The Mach numbers.
    pub fn mach(&self) -> &[f64] {
        &self.mach
    }

    /// The angles (deg).
    pub fn alpha_deg(&self) -> &[f64] {
        &self.alpha_deg
    }

    /// The angles (rad): the knots between which each column is one cubic
    /// in the angle.
    pub fn alpha_rad(&self) -> &[f64] {
        &self.alpha_rad
    }

    /// Whether the deck tabulates `column`.
    pub fn has(&self, column: DeckColumn) -> bool {
        self.columns[column.index()].is_some()
    }

    /// The columns the deck tabulates, in [`DeckColumn::ALL`] order.
    pub fn columns(&self) -> impl Iterator<Item = DeckColumn> + '_ {
        DeckColumn::ALL.into_iter().filter(|c| self.has(*c))
    }

    /// The two Mach rows around `mach` and the weight of the second: the end
    /// row alone beyond the grid (weight 0), NaN weight for a NaN Mach
    /// number.
    #[inline]
    fn rows_around(&self, mach: f64) -> (usize, usize, f64) {
        let n = self.mach.len();
        if mach.is_nan() {
            return (0, 0, f64::NAN);
        }
        if n == 1 || mach <= self.mach[0] {
            return (0, 0, 0.0);
        }
        if mach >= self.mach[n - 1] {
            return (n - 1, n - 1, 0.0);
        }
        // mach[0] < mach < mach[n-1]: the first Mach number above it is
        // one of 1..n-1 (the clamp keeps the index in range regardless).
        let k = self.mach.partition_point(|&m| m <= mach).clamp(1, n - 1) - 1;
        let w = (mach - self.mach[k]) / (self.mach[k + 1] - self.mach[k]);
        (k, k + 1, w)
    }

    /// `column` at Mach number `mach` and total angle `alpha_rad` (module
    /// docs), or `None` when the deck does not tabulate it. NaN for a NaN
    /// argument. Does not allocate.
    #[inline]
    pub fn value(&self, column: DeckColumn, mach: f64, alpha_rad: f64) -> Option<f64> {
        let curves = self.columns[column.index()].as_ref()?;
        let (a, b, w) = self.rows_around(mach);
        let (p, _) = self.added_at(column, alpha_rad);
        let va = curves[a].value(alpha_rad);
        if a == b {
            return Some(if w.is_nan() { f64::NAN } else { va + p });
        }
        let vb = curves[b].value(alpha_rad);
        Some((1.0 - w) * va + w * vb + p)
    }

    /// `column`(M, alpha_t)/alpha_t (per rad) for a column that is 0 at 0
    /// ([`DeckColumn::zero_at_zero`]): the effective slope at that angle,
    /// finite at 0 (where it is the slope there), blended between the Mach
    /// rows as the values are. Does not allocate.
    #[inline]
    pub fn value_over_alpha(&self, column: DeckColumn, mach: f64, alpha_rad: f64) -> Option<f64> {
        let curves = self.columns[column.index()].as_ref()?;
        let (a, b, w) = self.rows_around(mach);
        let (_, p) = self.added_at(column, alpha_rad);
        let va = curves[a].over_x(alpha_rad);
        if a == b {
            return Some(if w.is_nan() { f64::NAN } else { va + p });
        }
        Some((1.0 - w) * va + w * curves[b].over_x(alpha_rad) + p)
    }

    /// Every column at Mach number `mach` and total angle `alpha_rad` at
    /// once, bit for bit as [`Deck::value`] and [`Deck::value_over_alpha`]
    /// give each: the curves share their angles, so one search of the Mach
    /// numbers and one of the angles, and one set of cubic Hermite weights,
    /// serve every column. Does not allocate.
    #[inline]
    pub fn read(&self, mach: f64, alpha_rad: f64) -> DeckPoint {
        self.at_mach(mach).read(alpha_rad)
    }

    /// The deck at one Mach number, to read at many angles
    /// ([`DeckAtMach::read`]): the Mach rows found once, and each read
    /// starting from the last one's interval of angles.
    #[inline]
    pub fn at_mach(&self, mach: f64) -> DeckAtMach<'_> {
        let (a, b, w) = self.rows_around(mach);
        DeckAtMach {
            deck: self,
            rows: (a, b, w),
            interval: std::cell::Cell::new(0),
        }
    }

    /// d`column`/d alpha_t at alpha_t = 0 (per rad) at Mach number `mach`,
    /// blended between the Mach rows as the values are: the slope the
    /// linear theories take.
    pub fn slope_at_zero(&self, column: DeckColumn, mach: f64) -> Option<f64> {
        let curves = self.columns[column.index()].as_ref()?;
        let (a, b, w) = self.rows_around(mach);
        let (sa, sb) = (curves[a].slope(0), curves[b].slope(0));
        // An odd polynomial's slope at 0 is its first coefficient.
        let p = match (&self.added[column.index()], column.zero_at_zero()) {
            (Some(c), true) => c[0],
            _ => 0.0,
        };
        Some(if a == b {
            if w.is_nan() { f64::NAN } else { sa + p }
        } else {
            (1.0 - w) * sa + w * sb + p
        })
    }

    /// The linear model's `coefficient` at Mach number `mach`, when the deck
    /// has its column: the slope at alpha_t = 0 of `cm`, `cn` and
    /// `cm_magnus` (Cm_alpha, Cn_alpha, Cm_pbeta), the value at alpha_t = 0
    /// of the others. This is what the linear theories take.
    pub fn linear(&self, coefficient: Coefficient, mach: f64) -> Option<f64> {
        let column = DeckColumn::of(coefficient);
        if column.zero_at_zero() {
            self.slope_at_zero(column, mach)
        } else {
            self.value(column, mach, 0.0)
        }
    }
}

/// A deck at one Mach number ([`Deck::at_mach`]), read at any angle as
/// [`Deck::read`] reads it, bit for bit.
#[derive(Debug, Clone)]
pub struct DeckAtMach<'a> {
    deck: &'a Deck,
    /// The two Mach rows around the Mach number and the second's weight.
    rows: (usize, usize, f64),
    /// The interval of angles of the last read.
    interval: std::cell::Cell<usize>,
}

impl DeckAtMach<'_> {
    /// Every column at total angle `alpha_rad` (as [`Deck::read`]). Does
    /// not allocate.
    #[inline]
    pub fn read(&self, alpha_rad: f64) -> DeckPoint {
        let mut point = DeckPoint::default();
        let deck = self.deck;
        let (a, b, w) = self.rows;
        let x = &deck.alpha_rad;
        let n = x.len();
        // Where alpha_rad lies: its interval k and the Hermite weights, or
        // an end.
        enum At {
            Nan,
            Last,
            First,
            Inside { k: usize, h: f64, basis: [f64; 4] },
        }
        let at = if alpha_rad.is_nan() {
            At::Nan
        } else if alpha_rad >= x[n - 1] {
            At::Last
        } else if alpha_rad <= x[0] {
            At::First
        } else {
            // The last read's interval when it holds the angle (the same k
            // the search gives: x[k] <= alpha_rad < x[k + 1]), else the
            // search.
            let last = self.interval.get();
            let k = if last + 1 < n && x[last] <= alpha_rad && alpha_rad < x[last + 1] {
                last
            } else {
                x.partition_point(|&v| v <= alpha_rad).clamp(1, n - 1) - 1
            };
            self.interval.set(k);
            let h = x[k + 1] - x[k];
            let t = (alpha_rad - x[k]) / h;
            let t2 = t * t;
            let t3 = t2 * t;
            At::Inside {
                k,
                h,
                basis: [
                    2.0 * t3 - 3.0 * t2 + 1.0,
                    t3 - 2.0 * t2 + t,
                    -2.0 * t3 + 3.0 * t2,
                    t3 - t2,
                ],
            }
        };
        // The first interval's form of value/alpha (as Pchip::over_x).
        let h1 = x[1];
        let t1 = alpha_rad.max(0.0) / h1;
        // A row's (value, slope) at its n nodes.
        let value = |c: &[[f64; 2]]| match at {
            At::Nan => f64::NAN,
            At::Last => c[n - 1][0],
            At::First => c[0][0],
            At::Inside { k, h, basis } => {
                let ([y0, s0], [y1, s1]) = (c[k], c[k + 1]);
                let (d0, d1) = (s0 * h, s1 * h);
                basis[0] * y0 + basis[1] * d0 + basis[2] * y1 + basis[3] * d1
            }
        };
        let over = |c: &[[f64; 2]], v: f64| {
            if alpha_rad.is_nan() {
                f64::NAN
            } else if alpha_rad < h1 {
                let (y1, d0, d1) = (c[1][0], c[0][1] * h1, c[1][1] * h1);
                (d0 + (3.0 * y1 - 2.0 * d0 - d1) * t1 + (d0 + d1 - 2.0 * y1) * t1 * t1) / h1
            } else {
                v / alpha_rad
            }
        };
        for column in DeckColumn::ALL {
            let i = column.index();
            let Some(offset) = deck.offsets[i] else {
                continue;
            };
            let row = |r: usize| &deck.nodes[offset + r * n..offset + (r + 1) * n];
            let row_a = row(a);
            let va = value(row_a);
            let oa = if column.zero_at_zero() {
                over(row_a, va)
            } else {
                f64::NAN
            };
            let (v, o) = if a == b {
                if w.is_nan() {
                    (f64::NAN, f64::NAN)
                } else {
                    (va, oa)
                }
            } else {
                let row_b = row(b);
                let vb = value(row_b);
                let ob = if column.zero_at_zero() {
                    over(row_b, vb)
                } else {
                    f64::NAN
                };
                ((1.0 - w) * va + w * vb, (1.0 - w) * oa + w * ob)
            };
            let (pv, po) = deck.added_at(column, alpha_rad);
            point.present[i] = true;
            point.value[i] = v + pv;
            point.over_alpha[i] = o + po;
        }
        point
    }
}

#[cfg(test)]
mod tests;
