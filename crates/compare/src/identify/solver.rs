//! Output-error least squares by Gauss-Newton with Levenberg-Marquardt
//! damping (docs/model.md §22).
//!
//! The unknowns x minimise SSR(x) = sum of (measured - predicted)^2 over
//! every observed angle of every flight. At each iterate the sensitivities
//! J = d(predicted)/dx come from central differences of 6-DOF runs,
//!
//! ```text
//! J_j = (y(x + h_j e_j) - y(x - h_j e_j)) / (2 h_j),
//! h_j = 1e-6 max(|x_j|, f_j),
//! ```
//!
//! with f_j the unknown's natural unit ([`super::problem::Unknown::floor`]),
//! each run of a flight along the steps that its adaptive run at the
//! iterate accepted (`sixdof::Steps::Along`). An adaptive run's steps
//! change with the parameters in jumps, so its angles are a function of x
//! with noise at the level of its error; where the right-hand side is only
//! C1 (a deck's PCHIP at every tabulated angle, its linear Mach
//! interpolation, the end of a table) that noise is far above the
//! tolerance, tightening it does little, and a difference quotient of two
//! such runs is noise over h (on the limit-cycle shell at 20 deg, a third
//! of the derivative at h = 1e-6). Along one step sequence the angles are a
//! smooth function of x (Bock's internal numerical differentiation): the
//! quotient is the derivative of the discretised solution to h^2 and
//! rounding, and the SSR the iteration compares is one smooth function.
//! Where a flight's method records no steps (Dopri5, Rk4) its runs are
//! adaptive, with h_j = eta^(1/3) max(|x_j|, f_j), eta its tolerance: the
//! truncation error (h^2) and the integrator's noise (eta / h) balance
//! there. Differences rather than variational equations:
//! any numeric case field may be free (a deck value, a mass, a tolerance of
//! the airframe's geometry), and a difference needs only the 6-DOF as it
//! is. A flight's angles depend only on the shared coefficients and its
//! own initial state, so it needs 2 (shared + own) runs; they run in
//! parallel (rayon) and are gathered in a fixed order, so that the result
//! does not depend on the number of threads. A difference whose run fails
//! on one side is taken one-sided.
//!
//! The step solves (J^T J + mu D) dx = J^T r with D the diagonal of J^T J
//! (Marquardt's scaling, which makes the step independent of the
//! unknowns' units). A trial is run along the current steps and compared
//! with the current SSR on them: one that lowers SSR is taken and mu
//! divided by 10; one that does not, or whose 6-DOF fails for any flight
//! (a trial case that breaks a rule, an integration that ends early), is
//! rejected and mu multiplied by 10. A taken step's iterate gets adaptive
//! runs and their steps while the relative offset (below) is above 0.01
//! (and is taken only if they lower SSR too: a trial far off may lie where
//! the current steps are too long for its motion);
//! closer to the solution the steps are kept, so that the last iterations
//! minimise one smooth SSR rather than chase the adaptive runs' noise
//! (which alone would hold the offset near 1e-3). The iteration has converged when the
//! Gauss-Newton step could lower SSR by less than 1e-6 of what the noise
//! allows (Bates and Watts' relative offset sqrt((Q / n) / (SSR / (m - n)))
//! below 1e-3, Q the decrease the step predicts), or when the residual rms
//! is below 1e-8 rad (the 6-DOF's own accuracy: data without noise).
//!
//! The whole flights are fitted last, after a continuation in time: the
//! fit of each flight's first eighth, quarter and half (of its time span),
//! each from the one before and ended at a relative offset of 0.1. A
//! rolling missile's angles are many cycles of two modes whose phases
//! drift apart by (error of a frequency) x t: a start 1.4 % off in Cm_alpha
//! that misses a shell's 3 s flights by 20 deg rms leads Gauss-Newton into
//! a wrong minimum, while on an eighth of them the phases are still close
//! and each window's fit is the next one's good start.

use super::channels::EXACT_RMS_RAD;
use super::problem::{Problem, TrialFailure};
use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;
use sixdof::{StepSequence, Steps};

/// The iteration's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// The most Gauss-Newton iterations (accepted steps).
    pub(crate) max_iterations: usize,
    /// The relative offset below which the iteration has converged.
    pub(crate) offset: f64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            max_iterations: 50,
            offset: RELATIVE_OFFSET,
        }
    }
}

/// Relative offset below which the iteration has converged.
pub(crate) const RELATIVE_OFFSET: f64 = 1e-3;
/// Relative offset below which the iteration keeps its step sequences
/// (see the module docs).
pub(crate) const REFRESH_OFFSET: f64 = 0.01;
/// Damping above which no step is tried.
const MU_MAX: f64 = 1e12;

/// Why the iteration stopped.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Stop {
    /// The relative offset fell below [`RELATIVE_OFFSET`].
    Offset(f64),
    /// The residual rms fell below [`EXACT_RMS_RAD`].
    Exact,
    /// The iteration limit.
    Iterations(usize),
    /// No damped step lowered SSR.
    NoDecrease,
    /// A sensitivity could not be formed: both runs of a difference failed.
    Sensitivity(TrialFailure),
}

impl Stop {
    /// Whether the fit converged.
    pub(crate) fn converged(&self) -> bool {
        matches!(self, Stop::Offset(_) | Stop::Exact)
    }

    /// The reason in words.
    pub(crate) fn reason(&self) -> String {
        match self {
            Stop::Offset(o) => format!(
                "converged: the Gauss-Newton step would move the fit by {o:.1e} of its statistical uncertainty (relative offset below {RELATIVE_OFFSET:.0e})"
            ),
            Stop::Exact => format!(
                "converged: the residual rms is below {EXACT_RMS_RAD:.0e} rad (and {EXACT_RMS_RAD:.0e} of the largest position), the 6-DOF's own accuracy"
            ),
            Stop::Iterations(n) => format!("not converged: the iteration limit of {n} was reached"),
            Stop::NoDecrease => "not converged: no damped step lowers the residual (the sensitivities may be too noisy: tighten sixdof.rtol)".to_owned(),
            Stop::Sensitivity(f) => format!("not converged: a sensitivity cannot be formed: {f}"),
        }
    }
}

/// The iteration's result: the last iterate and what it took.
#[derive(Debug, Clone)]
pub(crate) struct Solution {
    /// The unknowns.
    pub(crate) x: Vec<f64>,
    /// The predicted angles (rad) at `x`, in residual order.
    pub(crate) predicted: Vec<f64>,
    /// SSR at `x` (rad^2).
    pub(crate) ssr: f64,
    /// SSR at the start.
    pub(crate) start_ssr: f64,
    /// The rms of the angles' (rad) and the positions' residuals at the
    /// start (`None`: no such values).
    pub(crate) start_rms: [Option<f64>; 2],
    /// The sensitivities at `x` (rows: residuals, columns: unknowns).
    pub(crate) jacobian: DMatrix<f64>,
    /// Accepted steps.
    pub(crate) iterations: usize,
    /// Rejected trial steps.
    pub(crate) rejected_steps: usize,
    /// Trial points at which a flight's 6-DOF failed: how many, and the
    /// first.
    pub(crate) failed_trials: (usize, Option<TrialFailure>),
    /// 6-DOF runs made.
    pub(crate) runs: usize,
    /// Why the iteration stopped.
    pub(crate) stop: Stop,
}

/// The relative offset of `r` on `j` (Bates and Watts), 0 when SSR is 0.
pub(crate) fn relative_offset(j: &DMatrix<f64>, r: &DVector<f64>) -> f64 {
    let (m, n) = j.shape();
    let ssr = r.norm_squared();
    if ssr == 0.0 || m <= n {
        return 0.0;
    }
    let scaled = column_scaled(j).0;
    let svd = scaled.svd(true, false);
    // U is requested above.
    let Some(u) = svd.u else { return f64::INFINITY };
    let top = svd.singular_values.max();
    let q: f64 = (0..n)
        .filter(|&i| svd.singular_values[i] > 1e-12 * top)
        .map(|i| u.column(i).dot(r).powi(2))
        .sum();
    ((q / n as f64) / (ssr / (m - n) as f64)).sqrt()
}

/// `j` with unit columns, and the columns' norms (a zero column is kept
/// and its norm taken as 1).
pub(crate) fn column_scaled(j: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let norms: Vec<f64> = j
        .column_iter()
        .map(|c| {
            let n = c.norm();
            if n > 0.0 && n.is_finite() { n } else { 1.0 }
        })
        .collect();
    let mut s = j.clone();
    for (mut c, n) in s.column_iter_mut().zip(&norms) {
        c /= *n;
    }
    (s, norms)
}

/// Relative difference step of runs along one step sequence (see the
/// module docs).
pub(crate) const ALONG_STEP: f64 = 1e-6;

/// The difference steps at `x`: [`ALONG_STEP`] of the unknowns' sizes where
/// every flight runs along a recorded step sequence, eta^(1/3) of them
/// where adaptive runs are differenced.
fn steps(problem: &Problem, x: &[f64], along: bool) -> Vec<f64> {
    let eta = problem
        .spec
        .flights
        .iter()
        .map(|f| f.case.case().sixdof.rtol)
        .fold(1e-14_f64, f64::max)
        .min(1e-3);
    let c = if along { ALONG_STEP } else { eta.cbrt() };
    problem
        .unknowns
        .iter()
        .zip(x)
        .map(|(u, v)| {
            let h = c * v.abs().max(u.floor);
            // The step as the floating-point difference it makes.
            (v + h) - v
        })
        .collect()
}

/// The sensitivities at `x`, whose predictions are `center`, each flight
/// run along its steps `along` (adaptively where it has none); and the
/// number of runs.
fn jacobian(
    problem: &Problem,
    x: &[f64],
    center: &[f64],
    along: &[Option<StepSequence>],
) -> Result<(DMatrix<f64>, usize), TrialFailure> {
    let h = steps(problem, x, along.iter().all(Option::is_some));
    let tasks: Vec<(usize, usize, f64)> = (0..problem.flights())
        .flat_map(|k| {
            problem
                .unknowns_of(k)
                .iter()
                .flat_map(move |&j| [(k, j, 1.0), (k, j, -1.0)])
        })
        .collect();
    let runs: Vec<Result<Vec<f64>, TrialFailure>> = tasks
        .par_iter()
        .map(|&(k, j, sign)| {
            let mut xp = x.to_vec();
            xp[j] += sign * h[j];
            let steps = match &along[k] {
                Some(sequence) => Steps::Along(sequence),
                None => Steps::Adaptive,
            };
            problem.predict(k, &xp, steps).map(|p| p.values)
        })
        .collect();
    let mut jac = DMatrix::zeros(problem.data().len(), x.len());
    for (pair, task) in runs.chunks(2).zip(tasks.chunks(2)) {
        let (k, j, _) = task[0];
        let rows = problem.range(k);
        let c = &center[rows.clone()];
        let (column, divisor): (Vec<f64>, f64) = match (&pair[0], &pair[1]) {
            (Ok(p), Ok(m)) => (p.iter().zip(m).map(|(a, b)| a - b).collect(), 2.0 * h[j]),
            (Ok(p), Err(_)) => (p.iter().zip(c).map(|(a, b)| a - b).collect(), h[j]),
            (Err(_), Ok(m)) => (c.iter().zip(m).map(|(a, b)| a - b).collect(), h[j]),
            (Err(e), Err(_)) => return Err(e.clone()),
        };
        for (i, d) in rows.zip(column) {
            jac[(i, j)] = d / divisor;
        }
    }
    Ok((jac, runs.len()))
}

/// The damped step: (A + mu D) dx = g, or `None` when it cannot be solved.
fn damped_step(a: &DMatrix<f64>, g: &DVector<f64>, mu: f64) -> Option<DVector<f64>> {
    let mut m = a.clone();
    for i in 0..a.nrows() {
        let d = a[(i, i)];
        m[(i, i)] += mu * if d > 0.0 && d.is_finite() { d } else { 1.0 };
    }
    let dx = m.cholesky()?.solve(g);
    dx.iter().all(|v| v.is_finite()).then_some(dx)
}

fn ssr_of(data: &[f64], predicted: &[f64]) -> f64 {
    data.iter()
        .zip(predicted)
        .map(|(d, p)| (d - p) * (d - p))
        .sum()
}

/// Minimises SSR from the problem's start. Fails only when the start
/// itself cannot be run.
pub(crate) fn solve(problem: &Problem, options: Options) -> Result<Solution, TrialFailure> {
    let start = problem.start();
    let (at_start, _) = problem.predict_all(&start, None)?;
    let start_rms = problem.rms(&at_start);
    let start_ssr = ssr_of(problem.data(), &at_start);
    let mut x = start.clone();
    let (mut runs, mut iterations, mut rejected_steps) = (problem.flights(), 0, 0);
    let mut failed_trials: (usize, Option<TrialFailure>) = (0, None);
    let windows: Vec<Problem> = WINDOWS.iter().filter_map(|&f| problem.window(f)).collect();
    for (i, window) in windows.iter().enumerate() {
        // The windows' iterations count against the one limit, and leave
        // most of it to the whole flights.
        let budget = (options.max_iterations.saturating_sub(iterations) / 4).min(WINDOW_ITERATIONS);
        if budget == 0 {
            break;
        }
        let stage = Options {
            max_iterations: budget,
            offset: WINDOW_OFFSET,
        };
        // A window whose start cannot be flown or whose fit fails leaves
        // the iterate where it was: the next window starts from it.
        let Ok(sol) = solve_from(window, &x, stage) else {
            continue;
        };
        runs += sol.runs;
        iterations += sol.iterations;
        rejected_steps += sol.rejected_steps;
        failed_trials.0 += sol.failed_trials.0;
        if failed_trials.1.is_none() {
            failed_trials.1 = sol.failed_trials.1;
        }
        // Taken only if it fits the next window (or the whole flights)
        // better too: a window too short to determine an unknown can move
        // it anywhere.
        let next = windows.get(i + 1).unwrap_or(problem);
        let ssr_at = |x: &[f64]| {
            next.predict_all(x, None)
                .map(|(p, _)| ssr_of(next.data(), &p))
        };
        runs += 2 * next.flights();
        if let (Ok(new), Ok(old)) = (ssr_at(&sol.x), ssr_at(&x))
            && new < old
        {
            x = sol.x;
        }
    }
    let last = Options {
        max_iterations: options.max_iterations.saturating_sub(iterations),
        ..options
    };
    let mut sol = solve_from(problem, &x, last)?;
    if let Stop::Iterations(_) = sol.stop {
        sol.stop = Stop::Iterations(options.max_iterations);
    }
    sol.start_ssr = start_ssr;
    sol.start_rms = start_rms;
    sol.runs += runs;
    sol.iterations += iterations;
    sol.rejected_steps += rejected_steps;
    sol.failed_trials.0 += failed_trials.0;
    if sol.failed_trials.1.is_none() {
        sol.failed_trials.1 = failed_trials.1;
    }
    Ok(sol)
}

/// The windows of the continuation, as fractions of each flight's span
/// (the whole flights come last, in [`solve`]).
const WINDOWS: [f64; 3] = [0.125, 0.25, 0.5];
/// The most iterations of one window.
const WINDOW_ITERATIONS: usize = 10;
/// The relative offset at which a window's fit hands on to the next: its
/// step would move it by a tenth of its statistical uncertainty.
const WINDOW_OFFSET: f64 = 0.1;

/// Minimises SSR from `x0`, without the continuation: the fit of a
/// problem whose solution is close to `x0` (its solution with other
/// weights).
pub(crate) fn refine(
    problem: &Problem,
    x0: &[f64],
    options: Options,
) -> Result<Solution, TrialFailure> {
    solve_from(problem, x0, options)
}

/// The steps of each flight's run, where recorded.
type Sequences = Vec<Option<StepSequence>>;
/// A taken trial's predictions, and its runs' steps when they were
/// recorded anew.
type Taken = (Vec<f64>, Option<Sequences>);

/// A trial point's predictions when it lowers SSR below `ssr` (`None`
/// when it does not), with the runs it took. It is run along the current
/// steps `along`, so that its SSR and the current one are the same smooth
/// function's; with `refresh` (far from the solution) its own adaptive
/// runs must lower SSR too (the current steps may be too long for its
/// motion), and their steps are returned for what follows.
fn try_step(
    problem: &Problem,
    trial: &[f64],
    ssr: f64,
    along: &[Option<StepSequence>],
    refresh: bool,
) -> (usize, Result<Option<Taken>, TrialFailure>) {
    let n = problem.flights();
    let data = problem.data();
    let p = match problem.predict_all(trial, Some(along)) {
        Ok((p, _)) => p,
        Err(f) => return (n, Err(f)),
    };
    if ssr_of(data, &p) >= ssr {
        return (n, Ok(None));
    }
    if !refresh {
        return (n, Ok(Some((p, None))));
    }
    let fresh = problem
        .predict_all(trial, None)
        .map(|(p, a)| (ssr_of(data, &p) < ssr).then_some((p, Some(a))));
    (2 * n, fresh)
}

/// Minimises SSR from `x0`. Fails only when `x0` itself cannot be run.
fn solve_from(problem: &Problem, x0: &[f64], options: Options) -> Result<Solution, TrialFailure> {
    let data = problem.data();
    let m = data.len();
    let mut x = x0.to_vec();
    let (mut predicted, mut along) = problem.predict_all(&x, None)?;
    let mut ssr = ssr_of(data, &predicted);
    let start_ssr = ssr;
    let mut runs = problem.flights();
    let mut mu = 1e-3;
    let (mut iterations, mut rejected_steps) = (0, 0);
    let mut failed_trials: (usize, Option<TrialFailure>) = (0, None);
    loop {
        let (jac, n_runs) = match jacobian(problem, &x, &predicted, &along) {
            Ok(j) => j,
            Err(f) => {
                return Ok(Solution {
                    jacobian: DMatrix::zeros(m, x.len()),
                    x,
                    predicted,
                    ssr,
                    start_ssr,
                    start_rms: [None; 2],
                    iterations,
                    rejected_steps,
                    failed_trials,
                    runs,
                    stop: Stop::Sensitivity(f),
                });
            }
        };
        runs += n_runs;
        let r = DVector::from_iterator(m, data.iter().zip(&predicted).map(|(d, p)| d - p));
        let offset = relative_offset(&jac, &r);
        let stop = if problem.exact(&predicted) {
            Some(Stop::Exact)
        } else {
            if offset < options.offset {
                Some(Stop::Offset(offset))
            } else if iterations >= options.max_iterations {
                Some(Stop::Iterations(options.max_iterations))
            } else {
                None
            }
        };
        let a = jac.transpose() * &jac;
        let g = jac.transpose() * &r;
        let accepted = stop.is_none() && {
            let mut taken = false;
            while mu <= MU_MAX {
                let Some(dx) = damped_step(&a, &g, mu) else {
                    mu *= 10.0;
                    continue;
                };
                let trial: Vec<f64> = x.iter().zip(dx.iter()).map(|(a, b)| a + b).collect();
                let refresh = offset >= REFRESH_OFFSET;
                match try_step(problem, &trial, ssr, &along, refresh) {
                    (n, Ok(Some((p, a)))) => {
                        runs += n;
                        ssr = ssr_of(data, &p);
                        (x, predicted) = (trial, p);
                        if let Some(a) = a {
                            along = a;
                        }
                        mu = (mu / 10.0).max(1e-15);
                        taken = true;
                        break;
                    }
                    (n, Ok(None)) => runs += n,
                    (n, Err(f)) => {
                        runs += n;
                        failed_trials.0 += 1;
                        failed_trials.1.get_or_insert(f);
                    }
                }
                rejected_steps += 1;
                mu *= 10.0;
            }
            taken
        };
        if accepted {
            iterations += 1;
            continue;
        }
        return Ok(Solution {
            x,
            predicted,
            ssr,
            start_ssr,
            start_rms: [None; 2],
            jacobian: jac,
            iterations,
            rejected_steps,
            failed_trials,
            runs,
            stop: stop.unwrap_or(Stop::NoDecrease),
        });
    }
}
