//! The three arms of the tricyclic motion (83), (88), (89) and the report's
//! simplified forms (131)-(140).
//!
//! The solution of (76) is xi(t) = K1 e^{m1 t} + K2 e^{m2 t} + K3 e^{ipt} (84),
//! with
//!
//! ```text
//! K3 = N3 / ((ip - m1)(ip - m2))                                  (83)
//! K1 = (xi0' - m2 xi0 - (ip - m2) K3) / (m1 - m2)                 (88)
//! K2 = (m1 xi0 - xi0' + (ip - m1) K3) / (m1 - m2)                 (89)
//! ```
//!
//! K3 is the particular solution of the forcing N3 e^{ipt}; K1 and K2 then
//! make xi(0) = xi0 and xi'(0) = xi0'. Each arm K = B + i A carries its alpha
//! component A and beta component B (118).
//!
//! # Simplified arms (131)-(136)
//!
//! Dropping the damping inside the arms (lambda << w) means putting m = i w
//! into (83), (88), (89). For phi_delta = 0 that gives, with real arithmetic,
//!
//! ```text
//! A3 = (M_delta delta / I) / (w2 (p - w1) + p (w1 - p)),  B3 = 0
//! A1 = -(beta0' + w2 alpha0 + (p - w2) A3) / (w1 - w2)
//! B1 =  (alpha0' - w2 beta0) / (w1 - w2)
//! A2 =  (beta0' + w1 alpha0 + (p - w1) A3) / (w1 - w2)
//! B2 = -(alpha0' - w1 beta0) / (w1 - w2)
//! ```
//!
//! since (ip - i w1)(ip - i w2) = -(p - w1)(p - w2) = w2 (p - w1) + p (w1 - p).
//! The complex form used here also covers phi_delta != 0 (it turns K3 by
//! phi_delta); the test `vaughn1968_eq131_136_real_form` checks it against the
//! real formulas above. The epicyclic arms (137)-(140) are the same with
//! A3 = B3 = 0.

use crate::error::{Result, TricyclicError};
use crate::initial::InitialYaw;
use crate::roots::Roots;
use num_complex::Complex64;
use serde::Serialize;

/// Relative distance |ip - m| / max(|p|, |m|) below which the trim forcing
/// counts as exactly at resonance with a mode (K3 unbounded). A few hundred
/// rounding errors: anything farther is a large but finite, valid arm, and
/// [`crate::stability::Resonance`] reports how large.
pub(crate) const RESONANCE_REL: f64 = 1e-12;

/// The three complex arms (rad): K1 nutation, K2 precession, K3 trim.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Arms {
    /// Nutation arm K1 = B1 + i A1.
    pub k1: Complex64,
    /// Precession arm K2 = B2 + i A2.
    pub k2: Complex64,
    /// Trim arm K3 = B3 + i A3.
    pub k3: Complex64,
}

impl Arms {
    /// The arms as an array [K1, K2, K3].
    pub fn as_array(&self) -> [Complex64; 3] {
        [self.k1, self.k2, self.k3]
    }

    /// Solves (83), (88), (89) for the given roots, forcing N3 and spin p.
    ///
    /// Errors when the roots coincide or when the forcing (N3 != 0) is exactly
    /// at resonance with a root.
    pub fn solve(roots: &Roots, n3: Complex64, p_rad_s: f64, ic: &InitialYaw) -> Result<Self> {
        roots.check_distinct()?;
        let k3 = trim_arm(roots, n3, p_rad_s)?;
        let (k1, k2) = free_arms(roots, k3, p_rad_s, ic);
        Ok(Self { k1, k2, k3 })
    }
}

/// K3 = N3 / ((ip - m1)(ip - m2)), (83). Zero when there is no forcing.
pub(crate) fn trim_arm(roots: &Roots, n3: Complex64, p_rad_s: f64) -> Result<Complex64> {
    if n3 == Complex64::new(0.0, 0.0) {
        return Ok(n3);
    }
    let ip = Complex64::new(0.0, p_rad_s);
    for (mode, m) in [("nutation (m1)", roots.m1), ("precession (m2)", roots.m2)] {
        let distance = (ip - m).norm();
        if distance <= RESONANCE_REL * p_rad_s.abs().max(m.norm()) {
            return Err(TricyclicError::RollResonance {
                p_rad_s,
                mode,
                root: m,
                distance,
            });
        }
    }
    Ok(trim_arm_of_checked_roots(roots, n3, p_rad_s))
}

/// K3 = N3 / ((ip - m1)(ip - m2)), (83), for roots that [`trim_arm`] has
/// found clear of roll resonance at this p.
pub(crate) fn trim_arm_of_checked_roots(roots: &Roots, n3: Complex64, p_rad_s: f64) -> Complex64 {
    let ip = Complex64::new(0.0, p_rad_s);
    n3 / ((ip - roots.m1) * (ip - roots.m2))
}

/// K1 and K2 from (88), (89) for a given K3. The roots must be distinct.
pub(crate) fn free_arms(
    roots: &Roots,
    k3: Complex64,
    p_rad_s: f64,
    ic: &InitialYaw,
) -> (Complex64, Complex64) {
    let ip = Complex64::new(0.0, p_rad_s);
    let (m1, m2) = (roots.m1, roots.m2);
    let (xi0, xi0_dot) = (ic.xi0(), ic.xi0_dot());
    let k1 = (xi0_dot - m2 * xi0 - (ip - m2) * k3) / (m1 - m2);
    let k2 = (m1 * xi0 - xi0_dot + (ip - m1) * k3) / (m1 - m2);
    (k1, k2)
}
