//! The noise of each flight's channels, which weighs its residuals
//! (docs/model.md §22, "Weights"): the angles' and the positions' standard
//! deviations, as the fit file gives them (`sigma = { angles_deg, position
//! }`) or estimated.
//!
//! A channel without a given sigma starts from the data's own scatter: each
//! value against the straight line through its neighbours in time, whose
//! difference has variance sigma^2 (1 + w^2 + (1 - w)^2) for white noise
//! (w the neighbours' interpolation weight; an upper bound where the
//! sampling is coarse against the motion). After the fit it is the rms of
//! the channel's residuals, sqrt(m / (m - n)) times, m the fit's values and
//! n its unknowns; the fit is repeated from its solution while an estimate
//! moves by more than 10 %, at most three times. A sigma below 1e-9 of its
//! channel's scale (1 rad; the largest position measured) is held there:
//! data without noise.

use super::channels::{Channel, Sigmas, scale};
use super::problem::Problem;
use super::solver::{self, Options, Solution};
use super::spec::Spec;

/// The relative change of an estimated sigma that repeats the fit.
const CHANGE: f64 = 0.1;
/// The most repeated fits.
const ROUNDS: usize = 3;
/// The smallest sigma, relative to its channel's scale.
const FLOOR: f64 = 1e-9;

/// Each flight's given sigmas: the angles' (rad) and the positions'.
pub(crate) fn given(spec: &Spec) -> Vec<[Option<f64>; 2]> {
    spec.flights
        .iter()
        .map(|f| [f.sigma.angles_deg.map(f64::to_radians), f.sigma.position])
        .collect()
}

/// The white-noise sigma of the series `(t, v)` (module docs), `None` with
/// fewer than three values.
fn scatter(series: &[(f64, f64)]) -> Option<f64> {
    let mut sum = 0.0;
    let mut n = 0usize;
    for w in series.windows(3) {
        let span = w[2].0 - w[0].0;
        if span <= 0.0 || span.is_nan() {
            continue;
        }
        let a = (w[2].0 - w[1].0) / span;
        let d = w[1].1 - (w[0].1 * a + w[2].1 * (1.0 - a));
        sum += d * d / (1.0 + a * a + (1.0 - a) * (1.0 - a));
        n += 1;
    }
    (n > 0).then(|| (sum / n as f64).sqrt())
}

/// The sigmas the fit starts with: the given ones, the others from the
/// data's scatter (module docs); 1 where a channel has no values.
pub(crate) fn provisional(spec: &Spec, given: &[[Option<f64>; 2]]) -> Vec<Sigmas> {
    spec.flights
        .iter()
        .zip(given)
        .enumerate()
        .map(|(k, (f, g))| {
            let records = &f.history.records;
            let series = |value: &dyn Fn(&case::history::RangeRecord) -> Option<f64>| {
                records
                    .iter()
                    .filter_map(|r| Some((r.t_s, value(r)?)))
                    .collect::<Vec<_>>()
            };
            let pooled = |sigmas: Vec<Option<f64>>| {
                let s: Vec<f64> = sigmas.into_iter().flatten().collect();
                (!s.is_empty())
                    .then(|| (s.iter().map(|v| v * v).sum::<f64>() / s.len() as f64).sqrt())
            };
            let angles = pooled(
                (0..2)
                    .map(|i| scatter(&series(&|r| r.angles_rad[i])))
                    .collect(),
            );
            let position = pooled(
                (0..3)
                    .map(|i| scatter(&series(&|r| r.position[i])))
                    .collect(),
            );
            let pick = |c: Channel, estimate: Option<f64>| {
                let floor = FLOOR * scale(spec, k, c);
                g[c.index()].or(estimate).map_or(1.0, |s| s.max(floor))
            };
            [
                pick(Channel::Angle, angles),
                pick(Channel::Position, position),
            ]
        })
        .collect()
}

/// The sigmas the residuals at `predicted` give, the given ones kept.
fn from_residuals(problem: &Problem, predicted: &[f64], given: &[[Option<f64>; 2]]) -> Vec<Sigmas> {
    let m = problem.data().len() as f64;
    let n = problem.unknowns.len() as f64;
    let dof = (m / (m - n).max(1.0)).sqrt();
    (0..problem.flights())
        .map(|k| {
            let mut out = problem.sigmas()[k];
            for c in Channel::ALL {
                if given[k][c.index()].is_some() {
                    continue;
                }
                let r = problem.residuals(k, c, predicted);
                if r.is_empty() {
                    continue;
                }
                let rms = (r.iter().map(|v| v * v).sum::<f64>() / r.len() as f64).sqrt();
                out[c.index()] = (rms * dof).max(FLOOR * scale(problem.spec, k, c));
            }
            out
        })
        .collect()
}

/// The converged fit `sol` of `problem`, repeated with the sigmas its
/// residuals give while they move (module docs), within the one iteration
/// limit; the counts of every repetition added.
pub(crate) fn reestimated<'a>(
    mut problem: Problem<'a>,
    mut sol: Solution,
    given: &[[Option<f64>; 2]],
    options: Options,
) -> (Problem<'a>, Solution) {
    for _ in 0..ROUNDS {
        // The repetitions share the fit's one iteration limit.
        let left = options.max_iterations.saturating_sub(sol.iterations);
        if left == 0 || !sol.stop.converged() {
            break;
        }
        let options = Options {
            max_iterations: left,
            ..options
        };
        let new = from_residuals(&problem, &sol.predicted, given);
        let moved = new
            .iter()
            .zip(problem.sigmas())
            .any(|(a, b)| a.iter().zip(b).any(|(x, y)| (x / y - 1.0).abs() > CHANGE));
        if !moved {
            break;
        }
        let again = problem.reweighted(&new);
        let Ok(mut next) = solver::refine(&again, &sol.x, options) else {
            break;
        };
        next.runs += sol.runs;
        next.iterations += sol.iterations;
        next.rejected_steps += sol.rejected_steps;
        next.failed_trials.0 += sol.failed_trials.0;
        if next.failed_trials.1.is_none() {
            next.failed_trials.1 = sol.failed_trials.1;
        }
        next.start_rms = sol.start_rms;
        next.start_ssr = sol.start_ssr;
        (problem, sol) = (again, next);
    }
    (problem, sol)
}
