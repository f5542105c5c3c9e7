//! DOP853 (Dormand-Prince 8(5,3), Hairer's `dop853.f`) over the whole
//! output grid in one pass: the step, its error estimate and step-size
//! control as ode_solvers 0.6.2 and `dop853.f` take them, on the state
//! itself with an absolute tolerance per component, and the grid points
//! filled from the continuous extension of order 7 ([`super::dense`]).
//!
//! Everything that does not need to be done per stage is done once per step:
//!
//! - the error norm weighs component i by atol s_i + rtol max(|y0_i|, |y1_i|)
//!   ([`super::Dynamics::scales`] s_i), which is the norm of the scaled
//!   state y_i / s_i under one scalar tolerance, without scaling any stage;
//! - a stage that could not be evaluated, or a rate that is not finite,
//!   makes the step's error estimate fail, and the step is rejected with a
//!   third of its size; only then are the stages searched for the first
//!   non-finite rate, which is recorded as the reason;
//! - the state check runs on each accepted state, the extension only on
//!   steps that hold a grid point.
//!
//! The controller is ode_solvers' and `dop853.f`'s with beta = 0: the new
//! step h (0.9 / err^(1/8)) limited to [h/3, 6h], not above the last
//! accepted step after a rejection, and the first step from Hairer's
//! initial-step estimate; the stiffness test every 1000 accepted steps.

use super::dense::{GridOutput, extra_stages};
use super::failure::{IntegrationFailure, NonFinite};
use super::simd::{self, Width};
use super::tableau::{
    A, B, BHH, C, E, S2, S3, S4, S5, S6, S7, S8, S9, S10, S11, S12, SOLUTION_TERMS,
};
use super::{Dynamics, IntegratorConfig, Solved, StepStats, Steps};
use flight::OutputTimes;
use nalgebra::SVector;

/// The controller's safety factor.
const SAFETY: f64 = 0.9;
/// The smallest factor of a step to the next (0.333, about 1/3) and the
/// largest (6), as ode_solvers takes them.
const FAC_MIN: f64 = 0.333;
const FAC_MAX: f64 = 6.0;
/// Accepted steps between stiffness tests, the test's threshold on
/// h |lambda|, and how many stiff tests in a row end the run.
const STIFF_EVERY: u64 = 1000;
const STIFF_THRESHOLD: f64 = 6.1;
const STIFF_TESTS: u32 = 15;
/// Non-stiff tests in a row that forget the stiff ones.
const NON_STIFF_RESET: u32 = 6;

/// The stages and tolerances of a DOP853 run of `dynamics`.
pub(super) struct Stepper<'a, D: Dynamics<N>, const N: usize> {
    dynamics: &'a D,
    /// atol s_i.
    atol: SVector<f64, N>,
    rtol: f64,
    /// 1 / s_i, for the stiffness test in the scaled units.
    inv_scale: SVector<f64, N>,
    /// k1 .. k13 of the current step (k13 = f(y1) once accepted), and
    /// k14 .. k16 once its continuous extension is built.
    pub(super) k: [SVector<f64, N>; 16],
    /// The state of stage 12 (for the stiffness test).
    y12: SVector<f64, N>,
    /// The first failure since the last accepted step.
    pub(super) failure: Option<(f64, D::Failure)>,
    pub(super) stats: StepStats,
}

/// A step attempted: its end state and its error estimate (<= 1 to accept).
pub(super) struct Attempt<const N: usize> {
    pub(super) y1: SVector<f64, N>,
    pub(super) err: f64,
}

impl<'a, D: Dynamics<N>, const N: usize> Stepper<'a, D, N> {
    pub(super) fn new(config: &IntegratorConfig, dynamics: &'a D, scale: &SVector<f64, N>) -> Self {
        Self {
            dynamics,
            atol: scale * config.atol,
            rtol: config.rtol,
            inv_scale: scale.map(|s| 1.0 / s),
            k: [SVector::zeros(); 16],
            y12: SVector::zeros(),
            failure: None,
            stats: StepStats::default(),
        }
    }

    pub(super) fn dynamics(&self) -> &'a D {
        self.dynamics
    }

    /// f(t, y) into the stage k[s], counted; a failure is recorded (the
    /// first since the last accepted step) and returned as `None`.
    #[inline(always)]
    pub(super) fn rate(&mut self, s: usize, t: f64, y: &SVector<f64, N>) -> Option<()> {
        self.stats.rhs_evals += 1;
        match self.dynamics.derivative_into(t, y, &mut self.k[s]) {
            Ok(()) => Some(()),
            Err(failure) => {
                self.failure.get_or_insert((t, failure));
                None
            }
        }
    }

    /// The failure that a `None` from [`Self::rate`] recorded.
    pub(super) fn recorded(&mut self) -> (f64, D::Failure) {
        // `rate` records a failure before it returns None, and nothing takes
        // it in between.
        self.failure.take().expect("rate records its failure")
    }

    /// Stage `s` (0-based, 1..=11) of the step (t, y, h): its state
    /// y + h sum_j a_sj k_j over the non-zero a_sj (`terms`), and k_s = f
    /// at it.
    #[inline(always)]
    fn stage<const M: usize>(
        &mut self,
        s: usize,
        terms: [usize; M],
        (t, y, h): (f64, &SVector<f64, N>, f64),
    ) -> Option<()> {
        let mut ys = *y;
        for j in terms {
            ys += self.k[j] * (h * A[s - 1][j]);
        }
        self.rate(s, t + C[s] * h, &ys)?;
        if s == 11 {
            self.y12 = ys;
        }
        Some(())
    }

    /// Stages 2 to 12.
    #[inline(always)]
    fn stages(&mut self, step: (f64, &SVector<f64, N>, f64)) -> Option<()> {
        self.stage(1, S2, step)?;
        self.stage(2, S3, step)?;
        self.stage(3, S4, step)?;
        self.stage(4, S5, step)?;
        self.stage(5, S6, step)?;
        self.stage(6, S7, step)?;
        self.stage(7, S8, step)?;
        self.stage(8, S9, step)?;
        self.stage(9, S10, step)?;
        self.stage(10, S11, step)?;
        self.stage(11, S12, step)
    }

    /// Attempts the step of size `h` from (t, y), with k1 = f(t, y) in
    /// `self.k[0]`: stages 2 to 12, the eighth-order solution and the
    /// normalised error estimate, which is not finite when an evaluation
    /// failed or a rate is not finite.
    #[inline(always)]
    pub(super) fn attempt(&mut self, t: f64, y: &SVector<f64, N>, h: f64) -> Attempt<N> {
        if self.stages((t, y, h)).is_none() {
            return Attempt {
                y1: *y,
                err: f64::NAN,
            };
        }
        let k = &self.k;
        let mut increment = SVector::<f64, N>::zeros();
        let mut estimate = SVector::<f64, N>::zeros();
        for &j in &SOLUTION_TERMS {
            increment += k[j] * B[j];
            estimate += k[j] * E[j];
        }
        let low = increment - k[0] * BHH[0] - k[8] * BHH[1] - k[11] * BHH[2];
        let y1 = y + increment * h;
        let (mut err5, mut err3) = (0.0, 0.0);
        for i in 0..N {
            let sc = self.atol[i] + y[i].abs().max(y1[i].abs()) * self.rtol;
            err5 += (estimate[i] / sc) * (estimate[i] / sc);
            err3 += (low[i] / sc) * (low[i] / sc);
        }
        let mut deno = err5 + 0.01 * err3;
        if deno <= 0.0 {
            deno = 1.0;
        }
        let err = h.abs() * err5 * (1.0 / (deno * N as f64)).sqrt();
        Attempt { y1, err }
    }

    /// The step whose error estimate was not finite: records the first rate
    /// of its stages that is not finite as the reason, unless an evaluation
    /// failure is already recorded.
    pub(super) fn record_non_finite(&mut self, t: f64, h: f64) {
        if self.failure.is_some() {
            return;
        }
        if let Some((s, component)) = self.k[..12]
            .iter()
            .enumerate()
            .find_map(|(s, k)| k.iter().position(|v| !v.is_finite()).map(|c| (s, c)))
        {
            self.failure = Some((t + C[s] * h, NonFinite { component }.into()));
        }
    }

    /// The continuous extension's stages k14..k16 of the accepted step
    /// (t0, y0, h), or the time and reason of the evaluation that failed.
    #[inline(always)]
    pub(super) fn extend(
        &mut self,
        t0: f64,
        y0: &SVector<f64, N>,
        h: f64,
    ) -> Result<(), (f64, D::Failure)> {
        let (dynamics, stats) = (self.dynamics, &mut self.stats);
        extra_stages(&mut self.k, (t0, y0, h), |t, y, out| {
            stats.rhs_evals += 1;
            dynamics.derivative_into(t, y, out).map_err(|f| (t, f))
        })
    }

    /// Hairer's initial step for (t, y) with f0 = k1, towards `t_end`: one
    /// more evaluation, at an explicit Euler step.
    fn initial_step(&mut self, t: f64, y: &SVector<f64, N>, h_max: f64) -> Option<f64> {
        let f0 = self.k[0];
        let (atol, rtol) = (self.atol, self.rtol);
        let sc = |i: usize, y: &SVector<f64, N>| atol[i] + y[i].abs() * rtol;
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..N {
            let s = sc(i, y);
            d0 += (y[i] / s) * (y[i] / s);
            d1 += (f0[i] / s) * (f0[i] / s);
        }
        let mut h0 = if d0 < 1e-10 || d1 < 1e-10 {
            1e-6
        } else {
            0.01 * (d0 / d1).sqrt()
        };
        h0 = h0.min(h_max);
        // f at the Euler step, in the stage the first step overwrites.
        self.rate(1, t + h0, &(y + f0 * h0))?;
        let f1 = self.k[1];
        let mut d2 = 0.0;
        for i in 0..N {
            let s = sc(i, y);
            d2 += ((f1[i] - f0[i]) / s) * ((f1[i] - f0[i]) / s);
        }
        d2 = d2.sqrt() / h0;
        let h1 = if d1.sqrt().max(d2.abs()) <= 1e-15 {
            1e-6_f64.max(h0.abs() * 1e-3)
        } else {
            (0.01 / d1.sqrt().max(d2)).sqrt().sqrt().sqrt()
        };
        Some((100.0 * h0.abs()).min(h1.min(h_max)))
    }

    /// The stiffness test of an accepted step (t, y) -> y1 with
    /// k13 = f(y1): whether h |lambda|, estimated from the last stages in
    /// the scaled units, exceeds the threshold.
    fn looks_stiff(&self, h: f64, y1: &SVector<f64, N>) -> bool {
        let dk = (self.k[12] - self.k[11]).component_mul(&self.inv_scale);
        let dy = (y1 - self.y12).component_mul(&self.inv_scale);
        let (num, den) = (dk.norm_squared(), dy.norm_squared());
        den > 0.0 && h * (num / den).sqrt() > STIFF_THRESHOLD
    }
}

/// Takes the accepted step (t0, y0) -> (t1, y1) into `output`, evaluating
/// the continuous extension's stages only when the step holds a grid point.
#[inline(always)]
pub(super) fn accept<D: Dynamics<N>, const N: usize>(
    st: &mut Stepper<'_, D, N>,
    output: &mut GridOutput<N>,
    (t0, y0): (f64, &SVector<f64, N>),
    (t1, y1): (f64, &SVector<f64, N>),
) -> Result<(), IntegrationFailure<D::Failure>> {
    let inside = output.inside(t0, t1);
    if inside > 0 {
        st.extend(t0, y0, t1 - t0)
            .map_err(|(t_s, failure)| IntegrationFailure::Dynamics {
                t_s,
                failure,
                stats: st.stats,
            })?;
    }
    output.accept(&st.k, (t0, y0), (t1, y1), inside);
    Ok(())
}

/// The step-size controller (beta = 0).
struct Controller {
    h_max: f64,
    rejected_last: bool,
}

impl Controller {
    /// The next step after the step `h` with error `err`, and whether `h`
    /// is accepted. A non-finite error rejects the step with a third of it.
    fn next(&mut self, err: f64, h: f64) -> (bool, f64) {
        let facc1 = 1.0 / FAC_MIN;
        let facc2 = 1.0 / FAC_MAX;
        if !err.is_finite() {
            self.rejected_last = true;
            return (false, h / facc1);
        }
        // err^(1/8), as three square roots (each correctly rounded).
        let fac11 = err.sqrt().sqrt().sqrt();
        let fac = facc2.max(facc1.min(fac11 / SAFETY));
        let mut h_new = h / fac;
        if err <= 1.0 {
            if h_new.abs() > self.h_max {
                h_new = self.h_max;
            }
            if self.rejected_last {
                h_new = h_new.abs().min(h.abs());
            }
            self.rejected_last = false;
            (true, h_new)
        } else {
            self.rejected_last = true;
            (false, h / facc1.min(fac11 / SAFETY))
        }
    }
}

/// Dop853 from `y0` over `grid`, adaptive (`steps` is `Adaptive` or
/// `Record`), the grid filled from the continuous extension after each
/// accepted step, its vector arithmetic as wide as `width` allows; the
/// accepted steps' ends when `steps` is `Record`.
pub(super) fn adaptive<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    dynamics: &D,
    scale: &SVector<f64, N>,
    y0: SVector<f64, N>,
    grid: &OutputTimes,
    (steps, width): (Steps<'_>, Width),
) -> (Solved<N, D::Failure>, Option<Vec<f64>>) {
    let mut output = GridOutput::new(grid, y0, steps == Steps::Record);
    let mut st = Stepper::new(config, dynamics, scale);
    let error = solve_widest(config, &mut st, y0, grid, &mut output, width);
    let ends = output.record.take();
    (output.finish(st.stats, error), ends)
}

/// [`solve`] with AVX's vector instructions where the processor has them
/// and `width` allows (see [`simd`]).
pub(super) fn solve_widest<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    st: &mut Stepper<'_, D, N>,
    y0: SVector<f64, N>,
    grid: &OutputTimes,
    output: &mut GridOutput<N>,
    width: Width,
) -> Result<(), IntegrationFailure<D::Failure>> {
    #[cfg(target_arch = "x86_64")]
    if width == Width::Widest && simd::has_avx() {
        // SAFETY: the processor has AVX, checked just above.
        return unsafe { solve_avx(config, st, y0, grid, output) };
    }
    let _ = width;
    solve(config, st, y0, grid, output)
}

/// [`solve`] compiled for AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn solve_avx<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    st: &mut Stepper<'_, D, N>,
    y0: SVector<f64, N>,
    grid: &OutputTimes,
    output: &mut GridOutput<N>,
) -> Result<(), IntegrationFailure<D::Failure>> {
    solve(config, st, y0, grid, output)
}

/// The adaptive run from (t0, y0) over the grid.
#[inline(always)]
fn solve<D: Dynamics<N>, const N: usize>(
    config: &IntegratorConfig,
    st: &mut Stepper<'_, D, N>,
    y0: SVector<f64, N>,
    grid: &OutputTimes,
    output: &mut GridOutput<N>,
) -> Result<(), IntegrationFailure<D::Failure>> {
    if grid.len() == 1 {
        return Ok(());
    }
    let (mut t, mut y) = (grid.t0_s(), y0);
    let t_end = grid.time(grid.len() - 1);
    let dynamics = |t_s, failure, stats| IntegrationFailure::Dynamics {
        t_s,
        failure,
        stats,
    };
    if st.rate(0, t, &y).is_none() {
        let (t_s, f) = st.recorded();
        return Err(dynamics(t_s, f, st.stats));
    }
    let mut control = Controller {
        h_max: t_end - t,
        rejected_last: false,
    };
    let mut h = match st.initial_step(t, &y, control.h_max) {
        Some(h) => h,
        None => {
            let (t_s, f) = st.recorded();
            return Err(dynamics(t_s, f, st.stats));
        }
    };
    let mut attempts: u64 = 0;
    let (mut stiff, mut non_stiff) = (0u32, 0u32);
    loop {
        if attempts >= u64::from(config.max_steps) {
            return Err(IntegrationFailure::MaxSteps {
                t_s: t,
                max_steps: config.max_steps,
            });
        }
        if 0.1 * h.abs() <= f64::EPSILON * t.abs() {
            // A failure recorded by the right-hand side explains an underflow.
            return Err(match st.failure.take() {
                Some((t_s, f)) => dynamics(t_s, f, st.stats),
                None => IntegrationFailure::StepSizeUnderflow { t_s: t },
            });
        }
        let mut last = false;
        if t + 1.01 * h - t_end > 0.0 {
            h = t_end - t;
            last = true;
        }
        attempts += 1;
        let Attempt { y1, err } = st.attempt(t, &y, h);
        if !err.is_finite() {
            st.record_non_finite(t, h);
        }
        let (accepted, h_new) = control.next(err, h);
        if !accepted {
            if st.stats.accepted_steps >= 1 {
                st.stats.rejected_steps += 1;
            }
            h = h_new;
            continue;
        }
        st.stats.accepted_steps += 1;
        let t1 = t + h;
        // The step was accepted: a failure recorded in one of its rejected
        // trials was avoided by the smaller step.
        st.failure = None;
        if let Err(f) = st.dynamics().check_state(t1, &y1) {
            return Err(dynamics(t1, f, st.stats));
        }
        if st.rate(12, t1, &y1).is_none() {
            let (t_s, f) = st.recorded();
            return Err(dynamics(t_s, f, st.stats));
        }
        if let Err(NonFinite { component }) = NonFinite::check(&st.k[12]) {
            return Err(dynamics(t1, NonFinite { component }.into(), st.stats));
        }
        if st.stats.accepted_steps.is_multiple_of(STIFF_EVERY) || stiff > 0 {
            if st.looks_stiff(h, &y1) {
                non_stiff = 0;
                stiff += 1;
                if stiff == STIFF_TESTS {
                    return Err(IntegrationFailure::Stiff { t_s: t1 });
                }
            } else {
                non_stiff += 1;
                if non_stiff == NON_STIFF_RESET {
                    stiff = 0;
                }
            }
        }
        accept(st, output, (t, &y), (t1, &y1))?;
        if last {
            return if output.complete() {
                Ok(())
            } else {
                Err(IntegrationFailure::StepsEnded { t_s: t1 })
            };
        }
        (t, y) = (t1, y1);
        st.k[0] = st.k[12];
        h = h_new;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrator::NonFinite;
    use flight::TimeGrid;

    /// Fourteen coupled nonlinear oscillators (a chain of pendulums with
    /// springs between neighbours, damped): every component moves, every
    /// stage differs.
    struct Chain;

    impl Dynamics<14> for Chain {
        type Failure = NonFinite;

        fn derivative(&self, _t: f64, y: &SVector<f64, 14>) -> Result<SVector<f64, 14>, NonFinite> {
            Ok(SVector::from_fn(|i, _| {
                let (q, v) = (i / 2, i % 2);
                if v == 0 {
                    y[2 * q + 1]
                } else {
                    let x = y[2 * q];
                    let left = if q > 0 { y[2 * q - 2] } else { 0.0 };
                    let right = if q < 6 { y[2 * q + 2] } else { 0.0 };
                    -(1.0 + 0.3 * q as f64) * x.sin() + 0.7 * (left + right - 2.0 * x)
                        - 0.01 * y[2 * q + 1]
                }
            }))
        }
    }

    /// The steps' vector arithmetic compiled for AVX and for the baseline
    /// gives the same bits: the same operations in the same order.
    #[test]
    fn avx_and_baseline_steps_give_the_same_bits() {
        let config = IntegratorConfig::default();
        let y0 = SVector::<f64, 14>::from_fn(|i, _| 0.1 * (i as f64 + 1.0).sin());
        let grid = OutputTimes::Grid(TimeGrid::with_len(0.0, 0.01, 2001).unwrap());
        let scale = SVector::repeat(1.0);
        let run = |width| adaptive(&config, &Chain, &scale, y0, &grid, (Steps::Record, width));
        let ((wide, wide_steps), (base, base_steps)) = (run(Width::Widest), run(Width::Baseline));
        assert!(wide.error.is_ok() && base.error.is_ok());
        assert_eq!(wide.stats, base.stats);
        assert!(wide.stats.accepted_steps > 50, "{:?}", wide.stats);
        assert_eq!(wide_steps, base_steps);
        for (a, b) in wide.zs.iter().zip(&base.zs) {
            for (x, y) in a.iter().zip(b) {
                assert_eq!(x.to_bits(), y.to_bits());
            }
        }
    }
}
