//! Uniform time grids t_k = t0 + k dt.
//!
//! Times are always computed by multiplication, never by accumulating dt, so
//! that the theory, the 6-DOF and every report agree on the same instants to
//! the last bit.

use crate::fmt::Num;
use serde::Serialize;
use std::fmt;

/// Most points a grid may have.
pub const MAX_POINTS: usize = 10_000_000;

/// The quantity of a grid that broke a rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum GridQuantity {
    /// The first time, `t0_s`.
    T0,
    /// The last time, `t_end_s`.
    TEnd,
    /// The spacing, `dt_s`.
    Dt,
    /// The number of points, `len`.
    Len,
}

impl fmt::Display for GridQuantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            GridQuantity::T0 => "t0_s",
            GridQuantity::TEnd => "t_end_s",
            GridQuantity::Dt => "dt_s",
            GridQuantity::Len => "len",
        })
    }
}

/// A time grid that cannot be built.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("time grid: {quantity} must be {rule}, got {}", Num(*.value))]
pub struct GridError {
    pub quantity: GridQuantity,
    /// The rule broken, phrased to follow "must be".
    pub(crate) rule: &'static str,
    /// The offending value (a length as a float).
    pub(crate) value: f64,
}

/// A uniform grid of `len` times starting at `t0_s` with spacing `dt_s`.
///
/// Always valid: t0 and dt finite, dt > 0, 1 <= len <= [`MAX_POINTS`], and
/// every time t0 + k dt finite.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TimeGrid {
    t0_s: f64,
    dt_s: f64,
    len: usize,
}

/// How far past an integer (t_end - t0)/dt may fall, relative, and still
/// count as landing on it: 1.1/0.05 is 22.000000000000004 in floating point,
/// and the grid should then end at 1.1, not 1.05.
const END_SNAP_REL: f64 = 1e-9;

const LEN_RULE: &str = "between 1 and 10000000 (flight::MAX_POINTS)";

fn bad<T>(quantity: GridQuantity, rule: &'static str, value: f64) -> Result<T, GridError> {
    Err(GridError {
        quantity,
        rule,
        value,
    })
}

fn check_start(t0_s: f64, dt_s: f64) -> Result<(), GridError> {
    if !t0_s.is_finite() {
        return bad(GridQuantity::T0, "finite", t0_s);
    }
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return bad(GridQuantity::Dt, "finite and > 0", dt_s);
    }
    Ok(())
}

impl TimeGrid {
    /// The grid from `t0_s` to `t_end_s` inclusive (when t_end - t0 is a
    /// whole number of steps, to within a relative 1e-9; otherwise the last
    /// point is the last one before t_end). At most [`MAX_POINTS`] points.
    pub fn new(t0_s: f64, t_end_s: f64, dt_s: f64) -> Result<Self, GridError> {
        check_start(t0_s, dt_s)?;
        if !(t_end_s.is_finite() && t_end_s >= t0_s) {
            return bad(GridQuantity::TEnd, "finite and >= t0_s", t_end_s);
        }
        let steps = (t_end_s - t0_s) / dt_s;
        let nearest = steps.round();
        let whole = if (steps - nearest).abs() <= END_SNAP_REL * nearest.max(1.0) {
            nearest
        } else {
            steps.floor()
        };
        // Also catches an infinite count (t_end - t0 overflowed).
        if whole.is_nan() || whole >= MAX_POINTS as f64 {
            return bad(
                GridQuantity::Dt,
                "large enough for at most 10000000 points (flight::MAX_POINTS)",
                dt_s,
            );
        }
        // 0 <= whole < MAX_POINTS: exact as an integer.
        Self::with_len(t0_s, dt_s, whole as usize + 1)
    }

    /// A grid of exactly `len` points, 1 <= len <= [`MAX_POINTS`].
    pub fn with_len(t0_s: f64, dt_s: f64, len: usize) -> Result<Self, GridError> {
        check_start(t0_s, dt_s)?;
        if !(1..=MAX_POINTS).contains(&len) {
            return bad(GridQuantity::Len, LEN_RULE, len as f64);
        }
        let grid = Self { t0_s, dt_s, len };
        if !grid.t_end_s().is_finite() {
            return bad(
                GridQuantity::Dt,
                "small enough that the last time is finite",
                dt_s,
            );
        }
        Ok(grid)
    }

    /// t_k = t0 + k dt.
    #[inline]
    pub fn time(&self, k: usize) -> f64 {
        self.t0_s + k as f64 * self.dt_s
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Always false: a grid has at least one point.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// First time.
    pub fn t0_s(&self) -> f64 {
        self.t0_s
    }

    /// Spacing.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Last time.
    pub fn t_end_s(&self) -> f64 {
        self.time(self.len.saturating_sub(1))
    }

    /// The times, in order.
    pub fn times(&self) -> impl ExactSizeIterator<Item = f64> + '_ {
        (0..self.len).map(|k| self.time(k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn report_window_has_23_points_ending_at_1_1() {
        let g = TimeGrid::new(0.0, 1.1, 0.05).unwrap();
        assert_eq!(g.len(), 23);
        assert_eq!(g.t_end_s(), 22.0 * 0.05);
        assert!((g.t_end_s() - 1.1).abs() < 1e-15);
    }

    #[test]
    fn times_are_multiplied_not_accumulated() {
        let g = TimeGrid::new(0.0, 1000.0, 0.1).unwrap();
        assert_eq!(g.len(), 10_001);
        let mut accumulated = 0.0;
        for k in 0..g.len() {
            assert_eq!(g.time(k), k as f64 * 0.1);
            if k + 1 < g.len() {
                accumulated += 0.1;
            }
        }
        // The grid lands on 1000 exactly; a running sum of dt drifts off it.
        assert_eq!(g.t_end_s(), 1000.0);
        assert!((accumulated - 1000.0_f64).abs() > 1e-11);
    }

    #[test]
    fn partial_last_step_is_dropped() {
        let g = TimeGrid::new(0.0, 1.0, 0.3).unwrap();
        assert_eq!(g.len(), 4);
    }

    #[test]
    fn bad_grids_name_the_field() {
        let e = TimeGrid::new(0.0, 1.0, 0.0).unwrap_err().to_string();
        assert_eq!(e, "time grid: dt_s must be finite and > 0, got 0");
        let e = TimeGrid::new(0.0, -1.0, 0.1).unwrap_err().to_string();
        assert_eq!(e, "time grid: t_end_s must be finite and >= t0_s, got -1");
        let e = TimeGrid::new(f64::NAN, 1.0, 0.1).unwrap_err().to_string();
        assert_eq!(e, "time grid: t0_s must be finite, got not a number");
    }

    #[test]
    fn grid_rules_are_checked() {
        let q = |r: Result<TimeGrid, GridError>| r.unwrap_err().quantity;
        assert_eq!(q(TimeGrid::new(f64::INFINITY, 1.0, 0.1)), GridQuantity::T0);
        assert_eq!(q(TimeGrid::new(0.0, 1.0, -0.1)), GridQuantity::Dt);
        assert_eq!(q(TimeGrid::new(0.0, 1.0, f64::NAN)), GridQuantity::Dt);
        assert_eq!(q(TimeGrid::new(0.0, f64::NAN, 0.1)), GridQuantity::TEnd);
        // Too many points, and a span that overflows.
        assert_eq!(q(TimeGrid::new(0.0, 1.0, 1e-7)), GridQuantity::Dt);
        assert_eq!(q(TimeGrid::new(-1e308, 1e308, 1.0)), GridQuantity::Dt);
        assert_eq!(
            TimeGrid::new(0.0, 9_999_999.0, 1.0).unwrap().len(),
            MAX_POINTS
        );
        assert_eq!(q(TimeGrid::new(0.0, 10_000_000.0, 1.0)), GridQuantity::Dt);
        assert_eq!(q(TimeGrid::with_len(0.0, 0.1, 0)), GridQuantity::Len);
        assert_eq!(
            q(TimeGrid::with_len(0.0, 0.1, MAX_POINTS + 1)),
            GridQuantity::Len
        );
        assert_eq!(q(TimeGrid::with_len(f64::NAN, 0.1, 3)), GridQuantity::T0);
        assert_eq!(q(TimeGrid::with_len(0.0, 0.0, 3)), GridQuantity::Dt);
        assert_eq!(q(TimeGrid::with_len(0.0, 1e308, 3)), GridQuantity::Dt);
        assert_eq!(
            TimeGrid::with_len(2.0, 0.1, MAX_POINTS).unwrap().len(),
            MAX_POINTS
        );
        let g = TimeGrid::with_len(2.0, 0.1, 1).unwrap();
        assert_eq!((g.len(), g.t_end_s()), (1, 2.0));
        assert_eq!(
            TimeGrid::with_len(0.0, 0.1, 0).unwrap_err().to_string(),
            "time grid: len must be between 1 and 10000000 (flight::MAX_POINTS), got 0"
        );
        assert_eq!(
            TimeGrid::new(0.0, 1.0, 1e-300).unwrap_err().to_string(),
            "time grid: dt_s must be large enough for at most 10000000 points \
             (flight::MAX_POINTS), got 1e-300"
        );
    }
}
