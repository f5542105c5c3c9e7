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

/// What repeats along a run of solutions at constant N1 and N2 (the
/// piecewise theory at constant coefficients, where only the trim's phase,
/// the path turn and the start change from segment to segment), computed
/// once: the exact roots (78), the checks the arms make of them, and the
/// exponentials e^{m t} of the segment ends. Each is a function of the
/// inputs it is keyed on, bit for bit, so the memo returns exactly what the
/// computation would.
#[derive(Debug, Clone, Copy, Default)]
pub struct RootsMemo {
    /// (N1, N2) and their exact roots.
    roots: Option<(Complex64, Complex64, Roots)>,
    /// Roots and p that passed the distinct-root and roll-resonance checks
    /// of [`crate::arms::Arms::solve`].
    checked: Option<(Roots, f64)>,
    /// The last exponentials: the bits of (m1, m2, ip, t) and
    /// [e^{m1 t}, e^{m2 t}, e^{ipt}].
    exponentials: [Option<([u64; 7], [Complex64; 3])>; EXPONENTIALS_KEPT],
    /// Where the next exponentials go.
    next: usize,
}

/// How many sets of exponentials the memo keeps: the segment lengths of a
/// uniform grid take a few values that differ in their last bits.
const EXPONENTIALS_KEPT: usize = 8;

impl RootsMemo {
    /// [`Roots::exact`] of `c`, reused when N1 and N2 are those of the last
    /// call.
    pub fn exact(&mut self, c: &Coefficients) -> Roots {
        let (n1, n2) = (c.n1(), c.n2());
        if let Some((a, b, roots)) = self.roots
            && a == n1
            && b == n2
        {
            return roots;
        }
        let roots = Roots::exact(c);
        self.roots = Some((n1, n2, roots));
        roots
    }

    /// [`crate::arms::Arms::solve`], its checks of the roots skipped when
    /// these roots and p passed them before (they depend on nothing else).
    pub fn arms(
        &mut self,
        roots: &Roots,
        n3: Complex64,
        p_rad_s: f64,
        ic: &crate::initial::InitialYaw,
    ) -> Result<crate::arms::Arms> {
        use crate::arms::{Arms, free_arms, trim_arm_of_checked_roots};
        let same = |(r, p): (Roots, f64)| r == *roots && p.to_bits() == p_rad_s.to_bits();
        if n3 != Complex64::new(0.0, 0.0) && self.checked.is_some_and(same) {
            let k3 = trim_arm_of_checked_roots(roots, n3, p_rad_s);
            let (k1, k2) = free_arms(roots, k3, p_rad_s, ic);
            return Ok(Arms { k1, k2, k3 });
        }
        let arms = Arms::solve(roots, n3, p_rad_s, ic)?;
        if n3 != Complex64::new(0.0, 0.0) {
            // Both checks ran and passed.
            self.checked = Some((*roots, p_rad_s));
        }
        Ok(arms)
    }

    /// [e^{m1 t}, e^{m2 t}, e^{ipt}] for the exponents `m` = [m1, m2, ip],
    /// reused when the exponents and t are those of a recent call.
    pub fn exponentials(&mut self, m: &[Complex64; 3], t_s: f64) -> [Complex64; 3] {
        let key = [m[0].re, m[0].im, m[1].re, m[1].im, m[2].re, m[2].im, t_s].map(f64::to_bits);
        if let Some((_, e)) = self.exponentials.iter().flatten().find(|(k, _)| *k == key) {
            return *e;
        }
        let e = [(m[0] * t_s).exp(), (m[1] * t_s).exp(), (m[2] * t_s).exp()];
        self.exponentials[self.next] = Some((key, e));
        self.next = (self.next + 1) % EXPONENTIALS_KEPT;
        e
    }
}

impl Roots {
    /// The exact roots (78), ordered as described in the module docs.
    pub fn exact(c: &Coefficients) -> Self {
        let half_n1 = 0.5 * c.n1();
        let n2 = c.n2();
        let s = (half_n1 * half_n1 - n2).sqrt();
        // Choose the sign that adds magnitudes: |(-N1/2) + s| >= |(-N1/2) - s|.
        let s = if (-half_n1 * s.conj()).re >= 0.0 {
            s
        } else {
            -s
        };
        let big = -half_n1 + s;
        let direct = -half_n1 - s;
        // Without cancellation (|direct| comparable to |big|, e.g. the
        // complex-conjugate roots of a non-rolling body, which then stay
        // exact conjugates) the formula is used as it is; otherwise the
        // product rule. Both roots zero (N1 = N2 = 0) also takes the formula.
        let small = if direct.norm() >= 0.5 * big.norm() {
            direct
        } else {
            n2 / big
        };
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
    /// within [`DOUBLE_ROOT_REL`] of their size.
    pub fn check_distinct(&self) -> Result<()> {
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
pub const DOUBLE_ROOT_REL: f64 = 1e-7;
