//! The inertia tensor with products of inertia (mass asymmetry), the report's
//! matrix (38), and the trim moment a principal-axis tilt is equivalent to.
//!
//! Products of inertia are Ixy = sum(m x y), Ixz = sum(m x z),
//! Iyz = sum(m y z) and enter the tensor with minus signs (docs/model.md §10):
//!
//! ```text
//!     [  Ixx  -Ixy  -Ixz ]
//! J = [ -Ixy   Iyy  -Iyz ]
//!     [ -Ixz  -Iyz   Izz ]
//! ```
//!
//! A real mass distribution has a positive definite J whose principal
//! moments A, B, C satisfy the triangle inequalities A <= B + C and so on.
//!
//! # Equivalent trim moment of a principal-axis tilt
//!
//! Take Iyy = Izz = I, Ixx = Ix, and small products Ixy, Ixz (a principal axis
//! tilted from the body x axis by about Ixz/(I - Ix) in the x-z plane and
//! Ixy/(I - Ix) in the x-y plane). With w = (p, q, r), p large and q, r
//! small, the transverse rows of J w' + w x (J w) = M are, to first order in
//! q, r and the products,
//!
//! ```text
//! y:  I q' - (I - Ix) p r + Ixz p^2 = M_y      (J w)_z = -Ixz p + I r, (J w)_x = Ix p - Ixz r - Ixy q
//! z:  I r' + (I - Ix) p q - Ixy p^2 = M_z      (J w)_y = -Ixy p + I q
//! ```
//!
//! (the dropped terms are Ixz r^2, Ixy q^2, Ixz q r, Ixy q r and -Ixy p',
//! -Ixz p'; p' is itself of the order of the products times q, r). These are
//! the axisymmetric equations (44), (45) with an extra moment fixed in the
//! body,
//!
//! ```text
//! M_y + i M_z  (extra)  =  p^2 (-Ixz + i Ixy),
//! ```
//!
//! which is exactly the form of the aerodynamic trim M_delta delta
//! e^{i phi_delta} of docs/model.md §3 (the derivation is §15). So a body with products of inertia
//! behaves, in the linear theory, like a symmetric body with
//! M_delta delta = p^2 sqrt(Ixy^2 + Ixz^2) and phi_delta = atan2(Ixy, -Ixz).
//! The theory adds this complex moment to its trim (its
//! `Airframe::equivalent_trim_moment`), and the test
//! `products_of_inertia_equal_an_equivalent_trim` checks it against this
//! 6-DOF, which integrates the products themselves.

use crate::error::{Result, SixdofError, finite, positive};
use flight::Quantity;
use nalgebra::{Matrix3, SymmetricEigen};
use serde::{Deserialize, Serialize};

/// Moments and products of inertia in body axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InertiaTensor {
    /// Ixx, the roll moment.
    pub ixx: f64,
    pub iyy: f64,
    pub izz: f64,
    /// Ixy = sum(m x y).
    pub ixy: f64,
    /// Ixz = sum(m x z).
    pub ixz: f64,
    /// Iyz = sum(m y z).
    pub iyz: f64,
}

/// Relative slack allowed in the triangle inequality for rounding (a thin
/// rod or disc sits exactly on it).
const TRIANGLE_REL: f64 = 1e-12;

/// Smallest principal moment accepted, relative to the largest. The
/// eigenvalues carry an absolute rounding error of a few 1e-16 of the
/// largest, so below this their sign, and the tensor's definiteness, is
/// decided by rounding. A thin rod (Ixx = 6 (r/L)^2 I) passes down to a
/// radius of 4e-7 of its length.
pub(crate) const MIN_MOMENT_REL: f64 = 1e-12;

impl InertiaTensor {
    /// A rotationally symmetric body: Ixx = ix, Iyy = Izz = i, no products.
    pub fn axisymmetric(ix: f64, i: f64) -> Self {
        Self {
            ixx: ix,
            iyy: i,
            izz: i,
            ixy: 0.0,
            ixz: 0.0,
            iyz: 0.0,
        }
    }

    /// The tensor J of (38).
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.ixx, -self.ixy, -self.ixz, //
            -self.ixy, self.iyy, -self.iyz, //
            -self.ixz, -self.iyz, self.izz,
        )
    }

    /// Principal moments, ascending.
    pub(crate) fn principal_moments(&self) -> [f64; 3] {
        let eigen = SymmetricEigen::new(self.matrix());
        let mut m = [
            eigen.eigenvalues[0],
            eigen.eigenvalues[1],
            eigen.eigenvalues[2],
        ];
        m.sort_by(f64::total_cmp);
        m
    }

    /// Checks finiteness, positive moments, positive definiteness, the
    /// triangle inequalities, and that the tensor is far enough from
    /// singular to invert: smallest principal moment >= `MIN_MOMENT_REL`
    /// times the largest, and a finite inverse.
    pub fn validate(&self) -> Result<()> {
        self.inverse().map(|_| ())
    }

    /// J^-1, after the checks of [`Self::validate`].
    pub(crate) fn inverse(&self) -> Result<Matrix3<f64>> {
        positive(Quantity::Ix, self.ixx)?;
        positive(Quantity::Iyy, self.iyy)?;
        positive(Quantity::Izz, self.izz)?;
        finite(Quantity::Ixy, self.ixy)?;
        finite(Quantity::Ixz, self.ixz)?;
        finite(Quantity::Iyz, self.iyz)?;
        let m = self.principal_moments();
        if m[0] <= 0.0 {
            return Err(SixdofError::NotPositiveDefinite(m));
        }
        if m[2] > (m[0] + m[1]) * (1.0 + TRIANGLE_REL) {
            return Err(SixdofError::TriangleInequality(m));
        }
        if m[0] < MIN_MOMENT_REL * m[2] {
            return Err(SixdofError::NearSingularInertia(m));
        }
        // The determinant of a tiny tensor underflows to 0 (no inverse), that
        // of a huge one overflows (a non-finite inverse).
        match self.matrix().try_inverse() {
            Some(inverse) if inverse.iter().all(|v| v.is_finite()) => Ok(inverse),
            _ => Err(SixdofError::NearSingularInertia(m)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_enter_with_minus_signs() {
        let j = InertiaTensor {
            ixx: 3.0,
            iyy: 100.0,
            izz: 101.0,
            ixy: 0.1,
            ixz: 0.2,
            iyz: 0.3,
        }
        .matrix();
        assert_eq!(j[(0, 1)], -0.1);
        assert_eq!(j[(0, 2)], -0.2);
        assert_eq!(j[(1, 2)], -0.3);
        assert_eq!(j, j.transpose());
    }

    #[test]
    fn thin_rod_is_on_the_triangle_and_valid() {
        // A thin rod: Ixx -> 0 is not allowed (must be > 0), but a thin disc
        // (Ixx = 2 Iyy = 2 Izz) sits exactly on the triangle inequality.
        assert!(InertiaTensor::axisymmetric(2.0, 1.0).validate().is_ok());
        let e = InertiaTensor::axisymmetric(2.1, 1.0)
            .validate()
            .unwrap_err();
        assert!(matches!(e, SixdofError::TriangleInequality(_)), "{e}");
    }

    #[test]
    fn thin_rod_on_the_triangle_inequality_is_valid() {
        // Ixx / I = 1e-9: a rod of radius 1.3e-5 of its length.
        let rod = InertiaTensor::axisymmetric(1e-9, 1.0);
        assert!(rod.validate().is_ok());
        let m = rod.principal_moments();
        // C = A + B to within Ixx: on the triangle inequality.
        assert!((m[0] + m[1] - m[2]).abs() <= 2e-9, "{m:?}");
    }

    #[test]
    fn near_singular_inertia_is_refused() {
        for t in [
            InertiaTensor::axisymmetric(1e-110, 1e-110),
            InertiaTensor::axisymmetric(1e-300, 1e-300),
            InertiaTensor::axisymmetric(1e300, 1e300),
            InertiaTensor::axisymmetric(1e-13, 1.0),
        ] {
            let e = t.validate().unwrap_err();
            assert!(
                matches!(e, SixdofError::NearSingularInertia(_)),
                "{t:?}: {e}"
            );
        }
        // Uniformly small but invertible is a valid (tiny) body.
        assert!(InertiaTensor::axisymmetric(1e-90, 1e-90).validate().is_ok());
    }

    #[test]
    fn large_products_are_not_positive_definite() {
        let t = InertiaTensor {
            ixz: 20.0,
            ..InertiaTensor::axisymmetric(3.37, 101.0)
        };
        let e = t.validate().unwrap_err();
        assert!(matches!(e, SixdofError::NotPositiveDefinite(_)), "{e}");
        assert!(
            e.to_string()
                .starts_with("the inertia tensor must be positive definite")
        );
    }

    #[test]
    fn bad_moments_name_the_component() {
        let t = InertiaTensor {
            iyy: -1.0,
            ..InertiaTensor::axisymmetric(3.37, 101.0)
        };
        assert_eq!(
            t.validate().unwrap_err().to_string(),
            "Iyy must be finite and > 0, got -1"
        );
        let t = InertiaTensor {
            ixy: f64::NAN,
            ..InertiaTensor::axisymmetric(3.37, 101.0)
        };
        assert_eq!(
            t.validate().unwrap_err().to_string(),
            "Ixy must be finite, got not a number"
        );
    }
}
