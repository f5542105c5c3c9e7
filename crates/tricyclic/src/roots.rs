//! Roots of the characteristic equation m^2 + N1 m + N2 = 0 (77).
//!
//! # Exact roots (78)
//!
//! m1,2 = -N1/2 +- sqrt(N1^2/4 - N2). The nutation root m1 is the one with
//! the larger imaginary part (frequency); when the imaginary parts are equal
//! (an aperiodic or gyroscopically unstable body) m1 is the one with the
//! larger real part. Each root is m = lambda + i w: lambda the damping rate
//! (1/s, negative when the mode decays) and w the frequency (rad/s).
//!
//! The quadratic formula is evaluated in its cancellation-free form: the
//! root of larger magnitude, -N1/2 + s with the sign of the square root s
//! chosen to add to -N1/2, is taken from the formula, and the other, when the
//! formula would cancel (it is less than half the size of the first), from
//! the product of the roots, m1 m2 = N2. This keeps the slow precession root
//! of a spin-stabilised shell (w2 << w1) accurate to full precision.
//!
//! # Vaughn's approximations (92)-(97), (129), (130)
//!
//! Write a = p Ix/(2I), b = M_qa/(2I). Then -N1/2 = b + i a and the radicand
//! is
//!
//! ```text
//! N1^2/4 - N2 = -(a^2 - M_alpha/I - b^2) + i (2ab + p M_pb/I) = -(E - b^2) + i F
//! ```
//!
//! with E = R^2 = a^2 - M_alpha/I and F = (M_qa/I)(p Ix/2I) + p M_pb/I.
//! Vaughn drops b^2 against E (92) and keeps two terms of the binomial series
//! sqrt(-E + iF) = i R sqrt(1 - iF/E) ~ i R (1 - iF/(2E)) (97), so
//!
//! ```text
//! m1,2 ~ b + i a +- (i R + F/(2R))
//! w1,2      = p Ix/(2I) +- R                                   (130)
//! lambda1,2 = M_qa/(2I) +- F/(2R)
//!           = M_qa/(2I) (1 +- tau) +- tau M_pb/Ix              (129)
//! ```
//!
//! using tau = a/R (103) and p M_pb/(2 I R) = tau M_pb/Ix. The terms dropped
//! are of relative size b^2/E in the radicand and (F/E)^2 in the binomial
//! step; [`crate::stability::Validity`] reports both.

use crate::characteristic::exact_roots;
use crate::coefficients::Coefficients;
use crate::error::{Result, TricyclicError};
use num_complex::Complex64;
use serde::Serialize;

/// The two roots of (77): m1 (nutation) and m2 (precession).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Roots {
    /// Nutation root m1 = lambda1 + i w1.
    pub m1: Complex64,
    /// Precession root m2 = lambda2 + i w2.
    pub m2: Complex64,
}

impl Roots {
    /// The exact roots (78), ordered as described in the module docs.
    pub fn exact(c: &Coefficients) -> Self {
        let [big, small] = exact_roots(c.n1(), c.n2());
        Self::ordered(big, small)
    }

    /// Vaughn's approximate roots (129), (130). Needs R^2 > 0.
    pub fn vaughn(c: &Coefficients) -> Result<Self> {
        let r_squared = c.r_squared();
        if r_squared.is_nan() || r_squared <= 0.0 {
            return Err(TricyclicError::ImaginaryRadical { r_squared });
        }
        let d = c.derivatives();
        let r = r_squared.sqrt();
        let a = c.half_gyro_frequency();
        let tau = a / r;
        let b = d.m_qa / (2.0 * d.i);
        let magnus = tau * d.m_pb / d.ix;
        let m1 = Complex64::new(b * (1.0 + tau) + magnus, a + r);
        let m2 = Complex64::new(b * (1.0 - tau) - magnus, a - r);
        Ok(Self { m1, m2 })
    }

    /// Orders two roots: larger imaginary part first, then larger real part.
    fn ordered(x: Complex64, y: Complex64) -> Self {
        let x_first = x.im > y.im || (x.im == y.im && x.re >= y.re);
        if x_first {
            Self { m1: x, m2: y }
        } else {
            Self { m1: y, m2: x }
        }
    }

    /// Damping rates (lambda1, lambda2), 1/s.
    pub fn lambdas(&self) -> [f64; 2] {
        [self.m1.re, self.m2.re]
    }

    /// Frequencies (w1, w2), rad/s.
    pub fn omegas(&self) -> [f64; 2] {
        [self.m1.im, self.m2.im]
    }

    /// Fails with [`TricyclicError::DoubleRoot`] when the roots coincide to
    /// within `DOUBLE_ROOT_REL` = 1e-7 of their size.
    pub(crate) fn check_distinct(&self) -> Result<()> {
        let separation = (self.m1 - self.m2).norm();
        let scale = self.m1.norm() + self.m2.norm();
        if separation <= DOUBLE_ROOT_REL * scale || scale == 0.0 {
            Err(TricyclicError::DoubleRoot {
                m1: self.m1,
                m2: self.m2,
                separation,
            })
        } else {
            Ok(())
        }
    }
}

/// Relative separation below which m1 and m2 count as a double root.
///
/// A true double root computed in floating point splits by about
/// sqrt(machine epsilon) ~ 1.5e-8 of its size, because the radicand carries a
/// rounding error of order epsilon; 1e-7 catches such a split with margin.
/// Roots closer than this would anyway lose more than seven digits in the arms
/// (88), (89), which divide by m1 - m2.
pub(crate) const DOUBLE_ROOT_REL: f64 = 1e-7;
