//! Stability factors (102), (103), dynamic stability of each mode, distance
//! from roll resonance, and the sizes of the terms Vaughn's approximations
//! neglect.
//!
//! # Stability
//!
//! - S = (p Ix/2I)^2 / (M_alpha/I), the gyroscopic stability factor (102) in
//!   the report's form. With M_alpha < 0 (statically stable, the report's
//!   rocket) S < 0 and the body is stable at any spin; with M_alpha > 0 (a
//!   spin-stabilised shell) it needs S > 1. Both cases are R^2 > 0.
//! - R = sqrt((p Ix/2I)^2 - M_alpha/I) and tau = (p Ix/2I)/R (103).
//! - A mode is dynamically stable when its damping rate lambda (the real part
//!   of its exact root) is negative.
//!
//! # Roll resonance
//!
//! The trim arm is K3 = N3/((ip - m1)(ip - m2)) (83). Relative to the static
//! trim N3/N2 that a non-rolling body would take, its size is the trim
//! amplification |m1 m2 / ((ip - m1)(ip - m2))| (m1 m2 = N2), which grows
//! without bound as p approaches the nutation frequency w1 with little
//! damping. [`Resonance`] reports p/w1 and this factor.
//!
//! # Validity of the approximations
//!
//! - `lambda_over_omega` = max_j |lambda_j / w_j|: the simplified and
//!   epicyclic arms (131)-(140) drop lambda against w; their error in the arms
//!   is of this relative size.
//! - `damping_in_radical` = [M_qa/(2I)]^2 / R^2: the term Vaughn drops under
//!   the radical (92); the error in the frequencies is about R/2 times it.
//! - `binomial` = F^2/E^2 with E = R^2 and F = (M_qa/I)(p Ix/2I) + p M_pb/I:
//!   the first term dropped from the binomial expansion (97) (see
//!   [`crate::roots`] for the derivation).
//!
//! Each is a relative size: below about 1e-2 the corresponding approximation
//! is good to that fraction; near or above 1 it should not be used.

use crate::coefficients::Coefficients;
use crate::roots::Roots;
use serde::Serialize;

/// Damping and frequency of one mode and whether it decays.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeStability {
    /// lambda (1/s).
    pub lambda_per_s: f64,
    /// w (rad/s).
    pub omega_rad_s: f64,
    /// lambda < 0.
    pub damped: bool,
}

/// How close the spin is to roll resonance with the nutation mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Resonance {
    /// p / w1 (exact w1); 1 at resonance. Infinite when w1 = 0.
    pub p_over_omega1: f64,
    /// |m1 m2 / ((ip - m1)(ip - m2))|, the trim arm relative to the static
    /// trim of a non-rolling body; infinite exactly at an undamped resonance.
    pub trim_amplification: f64,
}

/// Sizes of the terms the approximations neglect (relative; see module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Validity {
    /// max |lambda_j / w_j| (exact roots): neglected by the simplified arms.
    pub lambda_over_omega: f64,
    /// [M_qa/2I]^2 / R^2: neglected under the radical (92).
    pub damping_in_radical: f64,
    /// F^2 / E^2: neglected in the binomial step (97).
    pub binomial: f64,
}

/// Stability and validity indicators of a set of coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stability {
    /// Gyroscopic stability factor S (102); `None` when M_alpha = 0.
    pub s_g: Option<f64>,
    /// R^2 = (p Ix/2I)^2 - M_alpha/I (1/s^2).
    pub r_squared: f64,
    /// tau (103); `None` when R^2 <= 0.
    pub tau: Option<f64>,
    /// M_alpha < 0.
    pub statically_stable: bool,
    /// R^2 > 0: both modes oscillate (S < 0 or S > 1).
    pub gyroscopically_stable: bool,
    /// Nutation (m1) and precession (m2) modes, from the exact roots.
    pub modes: [ModeStability; 2],
    /// Both modes damped.
    pub dynamically_stable: bool,
    /// Distance from roll resonance.
    pub resonance: Resonance,
    /// Sizes of the neglected terms.
    pub validity: Validity,
}

impl Stability {
    /// Computes every indicator from the coefficients (using the exact roots).
    pub fn new(c: &Coefficients) -> Self {
        let d = c.derivatives();
        let a = c.half_gyro_frequency();
        let m_alpha_per_i = d.m_alpha / d.i;
        let s_g = (d.m_alpha != 0.0).then(|| a * a / m_alpha_per_i);
        let r_squared = c.r_squared();
        let tau = (r_squared > 0.0).then(|| a / r_squared.sqrt());

        let roots = Roots::exact(c);
        let modes = [roots.m1, roots.m2].map(|m| ModeStability {
            lambda_per_s: m.re,
            omega_rad_s: m.im,
            damped: m.re < 0.0,
        });

        let ip = num_complex::Complex64::new(0.0, c.p());
        let resonance = Resonance {
            p_over_omega1: c.p() / roots.m1.im,
            trim_amplification: ((roots.m1 * roots.m2) / ((ip - roots.m1) * (ip - roots.m2)))
                .norm(),
        };

        let lambda_over_omega = modes
            .iter()
            .map(|m| (m.lambda_per_s / m.omega_rad_s).abs())
            .fold(0.0, f64::max);
        let b = d.m_qa / (2.0 * d.i);
        let f = (d.m_qa / d.i) * a + d.p_rad_s * d.m_pb / d.i;
        let validity = Validity {
            lambda_over_omega,
            damping_in_radical: b * b / r_squared.abs(),
            binomial: (f / r_squared).powi(2),
        };

        Self {
            s_g,
            r_squared,
            tau,
            statically_stable: d.m_alpha < 0.0,
            gyroscopically_stable: r_squared > 0.0,
            modes,
            dynamically_stable: modes.iter().all(|m| m.damped),
            resonance,
            validity,
        }
    }
}
