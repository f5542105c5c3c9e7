//! Stability at the amplitude flown (docs/model.md §23): each mode's
//! damping rate at the arm sizes of the motion, at the start and at the
//! end of the run, beside the zero-amplitude roots that the linear
//! classification reads; and the limit cycle the motion ends at, if any.

use super::ArmSample;
use super::plane::{AmplitudePlane, CriticalPoint, Stability};

/// How near (relative to the equilibrium's size) the arms must end to an
/// equilibrium for the motion to be said to be at it.
pub const AT_EQUILIBRIUM: f64 = 0.01;

/// One mode's damping at the amplitude flown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeAt {
    /// The arm's size (rad).
    pub k_rad: f64,
    /// Its damping rate there (1/s).
    pub lambda_per_s: f64,
}

/// Both modes at one time of the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flown {
    /// t (s).
    pub t_s: f64,
    /// The nutation (fast) and precession (slow) modes.
    pub modes: [ModeAt; 2],
}

impl Flown {
    /// From an arm sample.
    pub fn of(a: &ArmSample) -> Self {
        Self {
            t_s: a.t_s,
            modes: [
                ModeAt {
                    k_rad: a.k1_rad,
                    lambda_per_s: a.roots.m1.re,
                },
                ModeAt {
                    k_rad: a.k2_rad,
                    lambda_per_s: a.roots.m2.re,
                },
            ],
        }
    }

    /// Whether both modes are damped there.
    pub fn damped(&self) -> bool {
        self.modes.iter().all(|m| m.lambda_per_s < 0.0)
    }

    /// "damped", "growing" or "steady" (a rate below 1e-6 of a typical
    /// one, `scale` 1/s): the trend of the motion's size K1 + K2, whose
    /// rate is (lambda_1 K1 + lambda_2 K2)/(K1 + K2).
    pub fn trend(&self, scale: f64) -> &'static str {
        let total: f64 = self.modes.iter().map(|m| m.k_rad).sum();
        let rate = if total > 0.0 {
            self.modes
                .iter()
                .map(|m| m.lambda_per_s * m.k_rad)
                .sum::<f64>()
                / total
        } else {
            0.0
        };
        if rate.abs() <= 1e-6 * scale {
            "steady"
        } else if rate < 0.0 {
            "damped"
        } else {
            "growing"
        }
    }

    /// The stable equilibrium of `plane` (not the origin) the arms are at,
    /// within [`AT_EQUILIBRIUM`] of its size.
    pub fn at_limit<'p>(&self, plane: &'p AmplitudePlane) -> Option<&'p CriticalPoint> {
        let (k1, k2) = (self.modes[0].k_rad, self.modes[1].k_rad);
        plane.stable_limits().find(|p| {
            let size = p.k1_rad + p.k2_rad;
            (k1 - p.k1_rad).abs() + (k2 - p.k2_rad).abs() <= AT_EQUILIBRIUM * size
                && p.stability == Stability::Stable
        })
    }
}

/// The name of a limit cycle in a motion class: "limit cycle, 4.17 deg"
/// for a circular one of one arm, "limit motion, K1 = a deg, K2 = b deg"
/// for one of both.
pub fn limit_name(p: &CriticalPoint) -> String {
    if p.k1_rad == 0.0 || p.k2_rad == 0.0 {
        format!("limit cycle, {:.2} deg", (p.k1_rad + p.k2_rad).to_degrees())
    } else {
        format!(
            "limit motion, K1 = {:.2} deg, K2 = {:.2} deg",
            p.k1_rad.to_degrees(),
            p.k2_rad.to_degrees()
        )
    }
}

/// The total angle of a limit cycle's motion (rad): its arm on an axis;
/// the largest, K1 + K2, of one of both arms.
pub fn limit_yaw_rad(p: &CriticalPoint) -> f64 {
    p.k1_rad + p.k2_rad
}
