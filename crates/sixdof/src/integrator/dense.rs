//! DOP853's continuous extension of order 7 (Hairer, Nørsett & Wanner,
//! *Solving Ordinary Differential Equations I*, §II.6, with the
//! coefficients of Hairer's `dop853.f`), and the grid output it fills.
//!
//! The extension needs what the step already computed — the twelve stage
//! derivatives k1..k12 and the derivative k13 = f(y1) at the step's end —
//! and three more evaluations k14..k16 at interior points of the step:
//!
//! y(t0 + θh) = y0 + θ (F0 + (1-θ) (F1 + θ (F2 + (1-θ) (F3 + θ (F4 + (1-θ) (F5 + θ F6))))))
//!
//! with F0 = Δy, F1 = h k1 - Δy, F2 = 2Δy - h (k1 + k13) and
//! F3..F6 = h Σ_j d_ij k_j. The error of this polynomial is of order h^8 on
//! the step, like the step's own, so grid points between step ends are as
//! accurate as the ends.
//!
//! The extension is built only for a step that holds a grid point. With a
//! few grid points in the step, each is y0 + w_Δ(θ) Δy + h Σ_j w_j(θ) k_j,
//! the same polynomial with its weights taken per point (13 vector terms
//! a point); with more, the F_i are formed once (48 vector terms) and each
//! point costs 7.

use super::failure::IntegrationFailure;
use super::tableau::{A_EXTRA, C, D, EXTENSION_TERMS, S14, S15, S16};
use super::{Solved, StepStats};
use flight::OutputTimes;
use nalgebra::SVector;

/// Grid points in a step up to which each is interpolated with its own
/// weights rather than from the F_i formed once.
const POINTWISE_MAX: usize = 3;

/// The three extra stages k14..k16 of the step (t0, y0, h) into k[13..16],
/// each evaluated by `rate(t, y, into)`; k[0..13] hold k1..k13.
#[inline(always)]
pub(super) fn extra_stages<const N: usize, E>(
    k: &mut [SVector<f64, N>; 16],
    (t0, y0, h): (f64, &SVector<f64, N>, f64),
    mut rate: impl FnMut(f64, &SVector<f64, N>, &mut SVector<f64, N>) -> Result<(), E>,
) -> Result<(), E> {
    for (r, terms) in [S14, S15, S16].into_iter().enumerate() {
        let mut y = *y0;
        for j in terms {
            y += k[j] * (h * A_EXTRA[r][j]);
        }
        rate(t0 + C[13 + r] * h, &y, &mut k[13 + r])?;
    }
    Ok(())
}

/// The polynomial's factors of F0..F6 at θ (the nesting multiplied out).
#[inline(always)]
fn factors(theta: f64) -> [f64; 7] {
    let theta1 = 1.0 - theta;
    let mut c = [0.0; 7];
    c[0] = theta;
    for i in 1..7 {
        c[i] = c[i - 1] * if i % 2 == 1 { theta1 } else { theta };
    }
    c
}

/// y(t0 + θh) from the step's k1..k16, with its own weights:
/// y0 + (c0 - c1 + 2 c2) Δy + h ((c1 - c2) k1 - c2 k13 + Σ_j Σ_r c_{3+r} d_rj k_j).
#[inline(always)]
pub(super) fn pointwise<const N: usize>(
    k: &[SVector<f64, N>; 16],
    (y0, y1, h): (&SVector<f64, N>, &SVector<f64, N>, f64),
    theta: f64,
) -> SVector<f64, N> {
    let c = factors(theta);
    let mut sum = SVector::<f64, N>::zeros();
    for &j in &EXTENSION_TERMS {
        let mut w = c[3] * D[0][j] + c[4] * D[1][j] + c[5] * D[2][j] + c[6] * D[3][j];
        if j == 0 {
            w += c[1] - c[2];
        } else if j == 12 {
            w -= c[2];
        }
        sum += k[j] * w;
    }
    y0 + (y1 - y0) * (c[0] - c[1] + 2.0 * c[2]) + sum * h
}

/// The continuous extension on one step, its F_i formed once.
pub(super) struct Interpolant<const N: usize> {
    y0: SVector<f64, N>,
    f: [SVector<f64, N>; 7],
}

impl<const N: usize> Interpolant<N> {
    /// The F_i of the step (y0, y1, h) from its k1..k16.
    #[inline(always)]
    pub(super) fn new(
        k: &[SVector<f64, N>; 16],
        (y0, y1, h): (&SVector<f64, N>, &SVector<f64, N>, f64),
    ) -> Self {
        let dy = y1 - y0;
        let mut f = [SVector::zeros(); 7];
        f[0] = dy;
        f[1] = k[0] * h - dy;
        f[2] = dy * 2.0 - (k[0] + k[12]) * h;
        for (fi, d) in f[3..].iter_mut().zip(&D) {
            let mut sum = SVector::<f64, N>::zeros();
            for &j in &EXTENSION_TERMS {
                sum += k[j] * d[j];
            }
            *fi = sum * h;
        }
        Self { y0: *y0, f }
    }

    /// y(t0 + θh).
    #[inline(always)]
    pub(super) fn at(&self, theta: f64) -> SVector<f64, N> {
        let theta1 = 1.0 - theta;
        let f = &self.f;
        let inner = f[5] + f[6] * theta;
        let inner = f[4] + inner * theta1;
        let inner = f[3] + inner * theta;
        let inner = f[2] + inner * theta1;
        let inner = f[1] + inner * theta;
        let inner = f[0] + inner * theta1;
        self.y0 + inner * theta
    }
}

/// The grid output of a run under way: the states on the grid points
/// reached so far, and the accepted steps' ends when the run records them.
pub(super) struct GridOutput<const N: usize> {
    grid: OutputTimes,
    /// One state per grid point reached.
    states: Vec<SVector<f64, N>>,
    /// Every accepted step's end, when the run records its steps.
    pub(super) record: Option<Vec<f64>>,
}

impl<const N: usize> GridOutput<N> {
    /// Starts at the grid's first point with y0.
    pub(super) fn new(grid: &OutputTimes, y0: SVector<f64, N>, record: bool) -> Self {
        let mut states = Vec::with_capacity(grid.len());
        states.push(y0);
        Self {
            grid: grid.clone(),
            states,
            record: record.then(Vec::new),
        }
    }

    /// Whether every grid point has its state.
    pub(super) fn complete(&self) -> bool {
        self.states.len() == self.grid.len()
    }

    /// The grid points strictly inside the step (t0, t1]: those the
    /// continuous extension fills (a point within a few rounding errors of
    /// t1 takes y1 itself).
    #[inline(always)]
    pub(super) fn inside(&self, t0: f64, t1: f64) -> usize {
        let at_end = 4.0 * f64::EPSILON * t1.abs().max((t1 - t0).abs());
        (self.states.len()..self.grid.len())
            .take_while(|&i| self.grid.time(i) < t1 - at_end)
            .count()
    }

    /// Takes the accepted step (t0, y0) -> (t1, y1) with its stages `k`:
    /// fills the `inside` grid points in it from the continuous extension
    /// (k14..k16 evaluated when `inside` > 0), then the points at its end
    /// with y1, and records its end when the run records its steps.
    #[inline(always)]
    pub(super) fn accept(
        &mut self,
        k: &[SVector<f64, N>; 16],
        (t0, y0): (f64, &SVector<f64, N>),
        (t1, y1): (f64, &SVector<f64, N>),
        inside: usize,
    ) {
        let h = t1 - t0;
        let first = self.states.len();
        let theta = |i: usize| (self.grid.time(i) - t0) / h;
        if inside <= POINTWISE_MAX {
            for i in first..first + inside {
                self.states.push(pointwise(k, (y0, y1, h), theta(i)));
            }
        } else {
            let interpolant = Interpolant::new(k, (y0, y1, h));
            for i in first..first + inside {
                self.states.push(interpolant.at(theta(i)));
            }
        }
        let at_end = 4.0 * f64::EPSILON * t1.abs().max(h.abs());
        while !self.complete() && (self.grid.time(self.states.len()) - t1).abs() <= at_end {
            self.states.push(*y1);
        }
        if let Some(ends) = &mut self.record {
            ends.push(t1);
        }
    }

    /// The states reached, with the statistics and how the run ended.
    pub(super) fn finish<F>(
        &mut self,
        stats: StepStats,
        error: Result<(), IntegrationFailure<F>>,
    ) -> Solved<N, F> {
        Solved {
            zs: std::mem::take(&mut self.states),
            stats,
            error,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stages of the quadrature y' = g(t) on the step (t0, h): k_i =
    /// g(t0 + c_i h), whatever the state.
    fn quadrature_stages(g: impl Fn(f64) -> f64, t0: f64, h: f64) -> [SVector<f64, 1>; 16] {
        let mut k = [SVector::<f64, 1>::zeros(); 16];
        for (i, ki) in k.iter_mut().enumerate() {
            *ki = SVector::<f64, 1>::new(g(t0 + C[i] * h));
        }
        k
    }

    /// On a quadrature y' = g(t) a continuous extension of order 7
    /// integrates every polynomial g of degree up to 6 exactly at every θ
    /// (its quadrature conditions Σ b_i(θ) c_i^(q-1) = θ^q / q for
    /// q = 1..7), in both of its forms.
    #[test]
    fn dop853_continuous_extension_is_exact_for_degree_six_quadratures() {
        let (t0, h) = (0.3, 0.7);
        for degree in 0..=6 {
            let g = |t: f64| (t - t0).powi(degree);
            let y = |t: f64| (t - t0).powi(degree + 1) / f64::from(degree + 1);
            let k = quadrature_stages(g, t0, h);
            let (y0, y1) = (
                SVector::<f64, 1>::new(y(t0)),
                SVector::<f64, 1>::new(y(t0 + h)),
            );
            let interp = Interpolant::new(&k, (&y0, &y1, h));
            for i in 0..=10 {
                let theta = f64::from(i) / 10.0;
                let t = t0 + h * theta;
                let err = (interp.at(theta)[0] - y(t)).abs();
                assert!(err < 1e-14, "degree {degree}, t = {t}: error {err:e}");
                let err = (pointwise(&k, (&y0, &y1, h), theta)[0] - y(t)).abs();
                assert!(
                    err < 1e-14,
                    "pointwise, degree {degree}, t = {t}: error {err:e}"
                );
            }
        }
    }

    /// Degree 7 is the first the extension does not integrate exactly: the
    /// test above could fail.
    #[test]
    fn dop853_continuous_extension_is_not_exact_for_degree_seven() {
        let g = |t: f64| t.powi(7);
        let k = quadrature_stages(g, 0.0, 1.0);
        let (y0, y1) = (
            SVector::<f64, 1>::new(0.0),
            SVector::<f64, 1>::new(1.0 / 8.0),
        );
        let want = 0.5f64.powi(8) / 8.0;
        let err = (Interpolant::new(&k, (&y0, &y1, 1.0)).at(0.5)[0] - want).abs();
        assert!(err > 1e-8, "error {err:e}");
        let err = (pointwise(&k, (&y0, &y1, 1.0), 0.5)[0] - want).abs();
        assert!(err > 1e-8, "pointwise: error {err:e}");
    }

    /// The extra stages' states are y0 + h Σ a_ij k_j: on y' = 1 with
    /// k_j = 1 each is y0 + c_i h.
    #[test]
    fn extra_stages_are_taken_at_their_nodes() {
        let mut k = [SVector::<f64, 1>::new(1.0); 16];
        let mut seen = Vec::new();
        extra_stages(
            &mut k,
            (2.0, &SVector::<f64, 1>::new(5.0), 0.5),
            |t, y, out| {
                seen.push((t, y[0]));
                *out = SVector::<f64, 1>::new(1.0);
                Ok::<_, ()>(())
            },
        )
        .unwrap();
        for (r, (t, y)) in seen.into_iter().enumerate() {
            assert!((t - (2.0 + C[13 + r] * 0.5)).abs() < 1e-15);
            assert!(
                (y - (5.0 + C[13 + r] * 0.5)).abs() < 1e-14,
                "stage {}",
                14 + r
            );
        }
    }
}
