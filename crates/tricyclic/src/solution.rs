//! The closed-form solution xi(t) (84) and its real form (121), (122).
//!
//! ```text
//! xi(t) = K1 e^{m1 t} + K2 e^{m2 t} + K3 e^{ipt}                 (84)
//! alpha = Im xi,  beta = Re xi                                    (121), (122)
//! ```
//!
//! On a uniform grid each arm advances by a constant complex factor
//! e^{m dt} per step, so [`Solution::for_each_on_grid`] multiplies instead of calling
//! three complex exponentials per point; it re-anchors every
//! [`ANCHOR_INTERVAL`] points by direct evaluation so that rounding cannot
//! build up (the error stays below 1e-13 of the arm sizes; see the tests).

use crate::arms::Arms;
use crate::coefficients::Coefficients;
use crate::error::{Result, TricyclicError};
use crate::initial::InitialYaw;
use crate::memo::RootsMemo;
use crate::method::Method;
use crate::roots::Roots;
use flight::TimeGrid;
use num_complex::Complex64;
use serde::Serialize;

/// Points between direct re-evaluations of the arms in [`Solution::for_each_on_grid`].
pub(crate) const ANCHOR_INTERVAL: usize = 64;

/// Pitch and yaw angles (rad): alpha = Im xi, beta = Re xi.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Angles {
    /// Angle of attack alpha (rad).
    pub alpha_rad: f64,
    /// Angle of sideslip beta (rad).
    pub beta_rad: f64,
}

impl Angles {
    /// Splits xi = beta + i alpha.
    #[inline]
    pub(crate) fn from_xi(xi: Complex64) -> Self {
        Self {
            alpha_rad: xi.im,
            beta_rad: xi.re,
        }
    }
}

/// A closed-form solution: the method, its roots and its arms.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Solution {
    method: Method,
    p_rad_s: f64,
    roots: Roots,
    arms: Arms,
}

impl Solution {
    /// Solves (76) for the given coefficients and initial conditions by
    /// `method` (see [`Method`] for what each form does).
    pub fn new(c: &Coefficients, ic: &InitialYaw, method: Method) -> Result<Self> {
        Self::new_with(c, ic, method, &mut RootsMemo::default())
    }

    /// [`Self::new`], the exact roots taken from `memo` (the same roots, solved
    /// once for a run of coefficients with the same N1 and N2).
    pub(crate) fn new_with(
        c: &Coefficients,
        ic: &InitialYaw,
        method: Method,
        memo: &mut RootsMemo,
    ) -> Result<Self> {
        ic.validate()?;
        let p = c.p();
        let (roots, arms) = match method {
            Method::Exact => {
                let roots = memo.exact(c);
                (roots, memo.arms(&roots, c.n3(), p, ic)?)
            }
            Method::VaughnFull => {
                let roots = Roots::vaughn(c)?;
                (roots, Arms::solve(&roots, c.n3(), p, ic)?)
            }
            Method::VaughnSimplified | Method::Epicyclic => {
                let roots = Roots::vaughn(c)?;
                let undamped = Roots {
                    m1: Complex64::new(0.0, roots.m1.im),
                    m2: Complex64::new(0.0, roots.m2.im),
                };
                let n3 = if method == Method::Epicyclic {
                    Complex64::new(0.0, 0.0)
                } else {
                    c.n3()
                };
                (roots, Arms::solve(&undamped, n3, p, ic)?)
            }
        };
        Ok(Self {
            method,
            p_rad_s: p,
            roots,
            arms,
        })
    }

    /// The solution with given roots and trim arm, from the initial yaw `ic`
    /// (the free arms by (88), (89)): the quasi-linear theory's segments,
    /// whose modes have roots of different quadratics
    /// (crate::quasilinear). Reported as the exact method.
    pub(crate) fn from_roots(
        roots: Roots,
        k3: Complex64,
        p_rad_s: f64,
        ic: &InitialYaw,
    ) -> Result<Self> {
        ic.validate()?;
        roots.check_distinct()?;
        let (k1, k2) = crate::arms::free_arms(&roots, k3, p_rad_s, ic);
        Ok(Self {
            method: Method::Exact,
            p_rad_s,
            roots,
            arms: Arms { k1, k2, k3 },
        })
    }

    /// The method that produced this solution.
    pub fn method(&self) -> Method {
        self.method
    }

    /// The roots m1, m2 used in the time evolution.
    pub fn roots(&self) -> &Roots {
        &self.roots
    }

    /// The arms K1, K2, K3 (rad).
    pub fn arms(&self) -> &Arms {
        &self.arms
    }

    /// Roll rate p (rad/s).
    pub fn p(&self) -> f64 {
        self.p_rad_s
    }

    /// The exponents [m1, m2, ip] of the three arms.
    #[inline]
    pub fn exponents(&self) -> [Complex64; 3] {
        [
            self.roots.m1,
            self.roots.m2,
            Complex64::new(0.0, self.p_rad_s),
        ]
    }

    /// Each arm's vector at time t, [K1 e^{m1 t}, K2 e^{m2 t}, K3 e^{ipt}]
    /// (rad): the report's arm diagram (Figure 9) draws them head to tail.
    #[inline]
    pub fn arm_vectors(&self, t_s: f64) -> [Complex64; 3] {
        let k = self.arms.as_array();
        let m = self.exponents();
        [
            k[0] * (m[0] * t_s).exp(),
            k[1] * (m[1] * t_s).exp(),
            k[2] * (m[2] * t_s).exp(),
        ]
    }

    /// xi(t) = beta + i alpha (rad), (84).
    #[inline]
    pub fn xi(&self, t_s: f64) -> Complex64 {
        let [a, b, c] = self.arm_vectors(t_s);
        a + b + c
    }

    /// The n-th time derivative of xi (rad/s^n): sum of K_j m_j^n e^{m_j t}.
    pub fn xi_derivative(&self, t_s: f64, n: i32) -> Complex64 {
        let v = self.arm_vectors(t_s);
        let m = self.exponents();
        (0..3).map(|j| v[j] * m[j].powi(n)).sum()
    }

    /// xi(t) and xi'(t) together, from one evaluation of the arm vectors
    /// (each as [`Self::xi`] and [`Self::xi_derivative`] give it), the
    /// exponentials e^{m t} taken from `memo`.
    pub(crate) fn xi_and_rate(&self, t_s: f64, memo: &mut RootsMemo) -> (Complex64, Complex64) {
        let k = self.arms.as_array();
        let m = self.exponents();
        let e = memo.exponentials(&m, t_s);
        let v = [k[0] * e[0], k[1] * e[1], k[2] * e[2]];
        (v[0] + v[1] + v[2], (0..3).map(|j| v[j] * m[j]).sum())
    }

    /// (alpha, beta)(t), (121), (122).
    #[inline]
    pub fn angles(&self, t_s: f64) -> Angles {
        Angles::from_xi(self.xi(t_s))
    }

    /// Fills `out` with xi on `grid`; `out` must have `grid.len()` points.
    pub fn xi_on_grid(&self, grid: &TimeGrid, out: &mut [Complex64]) -> Result<()> {
        check_len(grid, out.len())?;
        self.for_each_on_grid(grid, |k, xi| out[k] = xi);
        Ok(())
    }

    /// Fills `alpha` and `beta` (rad) on `grid`; both must have `grid.len()` points.
    pub fn angles_on_grid(
        &self,
        grid: &TimeGrid,
        alpha: &mut [f64],
        beta: &mut [f64],
    ) -> Result<()> {
        check_len(grid, alpha.len())?;
        check_len(grid, beta.len())?;
        self.for_each_on_grid(grid, |k, xi| {
            alpha[k] = xi.im;
            beta[k] = xi.re;
        });
        Ok(())
    }

    /// Calls `f(k, xi(t_k))` for every point of `grid` in order, without
    /// allocation.
    ///
    /// Between anchors the arm vectors obey z_j(t + dt) = z_j(t) e^{m_j dt},
    /// so a point costs three complex multiplications. Every
    /// `ANCHOR_INTERVAL` points the vectors are recomputed from
    /// K_j e^{m_j t_k} directly, so rounding cannot build up.
    pub fn for_each_on_grid(&self, grid: &TimeGrid, mut f: impl FnMut(usize, Complex64)) {
        let arms = self.arms.as_array();
        let exponents = self.exponents();
        let step = exponents.map(|m| (m * grid.dt_s()).exp());
        let n = grid.len();
        let mut start = 0;
        while start < n {
            let t = grid.time(start);
            let mut z = [0, 1, 2].map(|j| arms[j] * (exponents[j] * t).exp());
            let end = (start + ANCHOR_INTERVAL).min(n);
            for k in start..end {
                f(k, z[0] + z[1] + z[2]);
                for j in 0..3 {
                    z[j] *= step[j];
                }
            }
            start = end;
        }
    }
}

fn check_len(grid: &TimeGrid, got: usize) -> Result<()> {
    if got == grid.len() {
        Ok(())
    } else {
        Err(TricyclicError::BufferLength {
            expected: grid.len(),
            got,
        })
    }
}
