//! Classification of the motion, after the report's Characteristic Motion
//! section (its Figures 10 and 11).
//!
//! The shape of the alpha-beta curve follows from which arms are present and
//! how their frequencies relate:
//!
//! | shape | arms present | frequencies |
//! |---|---|---|
//! | `rest` | none | - |
//! | `circular` | exactly one arm (coning, or pure trim) | - |
//! | `planar` | K1, K2 of equal size | non-rolling, w1 = -w2 |
//! | `elliptical` | K1, K2 of unequal size | non-rolling, w1 = -w2 |
//! | `epicyclic` | K1 and K2, no K3 | rolling, w1 != -w2 |
//! | `tricyclic` | K3 with K1 and/or K2 | any |
//! | `aperiodic` | K1 and K2 | both w = 0 (non-rolling, statically unstable or overdamped) |
//!
//! A non-rolling body (w1 = -w2) with equal arms swings in a plane through
//! the origin, a sum of two equal counter-rotating vectors; unequal arms trace
//! an ellipse, and one arm alone a circle (Figure 10 as beta0' varies). A
//! rolling body's two arms turn at different speeds and trace cusps, loops or
//! ellipses (Figure 11): the epicyclic motion; the trim arm K3 adds the third
//! cycle.
//!
//! The trend says whether the motion decays or grows: the largest damping rate
//! of the free arms present, `decaying` (< 0), `growing` (> 0) or `steady`
//! (= 0, to the tolerance below). The trim arm neither grows nor decays.
//!
//! # Thresholds
//!
//! With `ARM_REL` = `FREQ_REL` = 1e-9:
//!
//! - An arm is absent when |K_j| <= `ARM_REL` (|K1| + |K2| + |K3|).
//! - Two arms are of equal size when ||K1| - |K2|| <= `ARM_REL` (|K1| + |K2|).
//! - The body is non-rolling when |w1 + w2| <= `FREQ_REL` (|w1| + |w2|), and
//!   a frequency is zero when |w| <= `FREQ_REL` (|w1| + |w2| + |p| + |m1| + |m2|).
//! - A rate is zero when |lambda| <= `FREQ_REL` (|m1| + |m2| + |p|).
//!
//! These are relative tolerances a few orders above rounding: the report's
//! tricyclic trim arm, 0.6 % of the motion, is clearly present.

use crate::solution::Solution;
use serde::Serialize;
use std::fmt;

/// Relative size below which an arm counts as absent, or two arms as equal.
pub(crate) const ARM_REL: f64 = 1e-9;
/// Relative size below which a frequency sum, a frequency or a rate counts as zero.
pub(crate) const FREQ_REL: f64 = 1e-9;

/// The shape of the alpha-beta curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Shape {
    /// No motion at all.
    Rest,
    /// Swinging in a plane through the origin.
    Planar,
    /// An ellipse (non-rolling, unequal arms).
    Elliptical,
    /// A circle (one arm).
    Circular,
    /// Two arms at unrelated frequencies.
    Epicyclic,
    /// Two free arms and the trim arm.
    Tricyclic,
    /// Non-oscillating modes (both frequencies zero).
    Aperiodic,
}

/// Whether the motion decays, stays or grows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Trend {
    /// Every free arm present decays.
    Decaying,
    /// The slowest free arm neither grows nor decays.
    Steady,
    /// Some free arm present grows.
    Growing,
}

/// Shape and trend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Classification {
    /// The curve's shape.
    pub shape: Shape,
    /// Decay or growth.
    pub trend: Trend,
}

impl fmt::Display for Shape {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Shape::Rest => "rest",
            Shape::Planar => "planar",
            Shape::Elliptical => "elliptical",
            Shape::Circular => "circular",
            Shape::Epicyclic => "epicyclic",
            Shape::Tricyclic => "tricyclic",
            Shape::Aperiodic => "aperiodic",
        })
    }
}

impl fmt::Display for Trend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Trend::Decaying => "decaying",
            Trend::Steady => "steady",
            Trend::Growing => "growing",
        })
    }
}

impl fmt::Display for Classification {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}, {}", self.shape, self.trend)
    }
}

impl Classification {
    /// Classifies a solution by the rules in the module docs.
    pub fn of(sol: &Solution) -> Self {
        let arms = sol.arms();
        let [k1, k2, k3] = arms.as_array().map(|k| k.norm());
        let total = k1 + k2 + k3;
        let present = |k: f64| k > ARM_REL * total;
        let (has1, has2, has3) = (present(k1), present(k2), present(k3));
        let count = [has1, has2, has3].iter().filter(|&&h| h).count();

        let roots = sol.roots();
        let (w1, w2) = (roots.m1.im, roots.m2.im);
        let scale = roots.m1.norm() + roots.m2.norm() + sol.p().abs();
        let non_rolling = (w1 + w2).abs() <= FREQ_REL * (w1.abs() + w2.abs());
        let aperiodic = w1.abs() <= FREQ_REL * scale && w2.abs() <= FREQ_REL * scale;

        let shape = match count {
            0 => Shape::Rest,
            1 => Shape::Circular,
            _ if has3 => Shape::Tricyclic,
            _ if aperiodic => Shape::Aperiodic,
            _ if non_rolling => {
                if (k1 - k2).abs() <= ARM_REL * (k1 + k2) {
                    Shape::Planar
                } else {
                    Shape::Elliptical
                }
            }
            _ => Shape::Epicyclic,
        };

        let rates = [(has1, roots.m1.re), (has2, roots.m2.re)];
        let worst = rates
            .iter()
            .filter(|(has, _)| *has)
            .map(|&(_, l)| l)
            .fold(f64::NEG_INFINITY, f64::max);
        let trend = if worst == f64::NEG_INFINITY || worst.abs() <= FREQ_REL * scale {
            Trend::Steady
        } else if worst < 0.0 {
            Trend::Decaying
        } else {
            Trend::Growing
        };
        Self { shape, trend }
    }
}
