//! Uniform time grids t_k = t0 + k dt.
//!
//! Times are always computed by multiplication, never by accumulating dt, so
//! that the theory, the 6-DOF and every report agree on the same instants to
//! the last bit.

use crate::error::{Result, TricyclicError};
use serde::Serialize;

/// A uniform grid of `len` times starting at `t0_s` with spacing `dt_s`.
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

impl TimeGrid {
    /// The grid from `t0_s` to `t_end_s` inclusive (when t_end - t0 is a
    /// whole number of steps, to within a relative 1e-9; otherwise the last
    /// point is the last one before t_end).
    pub fn new(t0_s: f64, t_end_s: f64, dt_s: f64) -> Result<Self> {
        let bad = |quantity, rule, value| {
            Err(TricyclicError::InvalidGrid {
                quantity,
                rule,
                value,
            })
        };
        if !t0_s.is_finite() {
            return bad("t0_s", "finite", t0_s);
        }
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return bad("dt_s", "finite and > 0", dt_s);
        }
        if !(t_end_s.is_finite() && t_end_s >= t0_s) {
            return bad("t_end_s", "finite and >= t0_s", t_end_s);
        }
        let steps = (t_end_s - t0_s) / dt_s;
        let nearest = steps.round();
        let whole = if (steps - nearest).abs() <= END_SNAP_REL * nearest.max(1.0) {
            nearest
        } else {
            steps.floor()
        };
        if whole >= (usize::MAX / 2) as f64 || whole >= 1e12 {
            return bad("dt_s", "large enough for at most 1e12 steps", dt_s);
        }
        Ok(Self {
            t0_s,
            dt_s,
            len: whole as usize + 1,
        })
    }

    /// A grid of exactly `len` points.
    pub fn with_len(t0_s: f64, dt_s: f64, len: usize) -> Result<Self> {
        if !t0_s.is_finite() {
            return Err(TricyclicError::InvalidGrid {
                quantity: "t0_s",
                rule: "finite",
                value: t0_s,
            });
        }
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(TricyclicError::InvalidGrid {
                quantity: "dt_s",
                rule: "finite and > 0",
                value: dt_s,
            });
        }
        Ok(Self { t0_s, dt_s, len })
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

    /// True when the grid has no points.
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

    /// Last time (t0 for an empty grid).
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
        assert_eq!(e, "time grid: t0_s must be finite, got NaN");
    }
}
