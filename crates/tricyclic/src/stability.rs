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
//! - McCoy's dynamic stability factor S_d = 2T/H (*Modern Exterior
//!   Ballistics*, 1999) in the report's terms: (76) is his
//!   xi'' + (H - iP) xi' - (M + iPT) xi = 0 with H = -M_qa/I, P = p Ix/I,
//!   T = M_pb/Ix and M = M_alpha/I, so his S_g = P^2/(4M) is the report's S
//!   (102); both modes are damped when 1/S_g < S_d (2 - S_d) (for H > 0).
//!   With the forces' path turn (docs/model.md §17) the modified derivatives
//!   give H + L and T + L.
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
    /// McCoy's dynamic stability factor S_d = 2 T / H, with H = -M_qa/I
    /// and T = M_pb/Ix the damping and Magnus terms of (73), (74) in his
    /// form; `None` when H = 0.
    pub s_d: Option<f64>,
    /// McCoy's criterion for both modes damped, 1/S_g < S_d (2 - S_d);
    /// `None` when S_g or S_d is undefined.
    pub s_d_criterion: Option<bool>,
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
        // McCoy's xi'' + (H - iP) xi' - (M + iPT) xi = 0 is (76) with
        // H - iP = N1 and M + iPT = -N2: H = -M_qa/I, P = p Ix/I, T = M_pb/Ix.
        let h = -d.m_qa / d.i;
        let t = d.m_pb / d.ix;
        let s_d = (h != 0.0).then(|| 2.0 * t / h);
        let s_d_criterion = match (s_g, s_d) {
            (Some(sg), Some(sd)) if sg != 0.0 => Some(1.0 / sg < sd * (2.0 - sd)),
            _ => None,
        };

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
            s_d,
            s_d_criterion,
            statically_stable: d.m_alpha < 0.0,
            gyroscopically_stable: r_squared > 0.0,
            modes,
            dynamically_stable: modes.iter().all(|m| m.damped),
            resonance,
            validity,
        }
    }
}

#[cfg(test)]
mod mccoy_tests {
    use super::*;
    use crate::coefficients::DimensionalDerivatives;

    /// McCoy's criterion 1/S_g < S_d (2 - S_d) says, for H > 0, exactly when
    /// both exact roots are damped: checked over a grid of spin-stabilised
    /// (M_alpha > 0) and fin-stabilised (M_alpha < 0) bodies with Magnus
    /// moments of both signs.
    #[test]
    fn mccoy_criterion_matches_the_exact_roots() {
        let mut checked = 0;
        for &m_alpha in &[-4000.0, -50.0, 5.0, 40.0, 300.0] {
            for &p in &[0.5, 10.0, 37.7, 200.0, 1500.0] {
                for &m_pb in &[-2.0, -0.05, 0.0, 0.05, 2.0] {
                    let d = DimensionalDerivatives {
                        m_alpha,
                        m_qa: -13.9,
                        m_pb,
                        m_delta: 0.0,
                        ix: 3.37,
                        i: 101.0,
                        p_rad_s: p,
                        delta_rad: 0.0,
                        phi_delta_rad: 0.0,
                    };
                    let Ok(c) = Coefficients::new(d) else {
                        continue;
                    };
                    let s = Stability::new(&c);
                    let (Some(criterion), true) = (s.s_d_criterion, s.gyroscopically_stable) else {
                        continue;
                    };
                    // Near the boundary the roots' signs are rounding.
                    let margin = s
                        .modes
                        .iter()
                        .map(|m| m.lambda_per_s.abs())
                        .fold(f64::MAX, f64::min);
                    if margin < 1e-9 {
                        continue;
                    }
                    assert_eq!(
                        criterion, s.dynamically_stable,
                        "M_alpha {m_alpha}, p {p}, M_pb {m_pb}: S_g {:?}, S_d {:?}, modes {:?}",
                        s.s_g, s.s_d, s.modes
                    );
                    checked += 1;
                }
            }
        }
        assert!(checked > 60, "{checked}");
    }
}
