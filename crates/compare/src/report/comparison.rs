//! The theory against one truth, the 6-DOF's run or an external history
//! ([`super::truth`]), on the truth's times (docs/model.md §16, §20).
//!
//! Every history is evaluated once: each method's xi at the times (on a
//! grid by [`Solution::for_each_on_grid`], the exponentials advanced by
//! multiplication; at a reference's own times by [`Solution::xi`]), and
//! each step of the error budget ([`tricyclic::budget`]) on the grid. The
//! metrics, `history.csv` and the figures read those arrays. The fit of the
//! truth ([`Comparison::fit`]) runs only where its result is written or
//! asked for; the figures' finer 6-DOF line (`Comparison::fine_run`) only
//! where the figures are drawn (docs/model.md §16).

use super::budget::{BudgetEntry, StepHistory, entries};
use super::fit::{FitFailure, FitOutcome, Fitted, fit_case, harness_options, start as fit_start};
use super::metrics::{ErrorMetrics, MethodError};
use super::truth::{Reference, Truth, common_grid};
use super::windows::{self, WindowFit};
use case::{CaseError, ValidCase};
use num_complex::Complex64;
use std::collections::BTreeMap;
use tricyclic::Roots;
use tricyclic::budget::{self, Model, Step};
use tricyclic::fit::FitOptions;
use tricyclic::{Method, Solution, TimeGrid, TricyclicError};

/// One method's solution and its xi at the compared times (rad).
#[derive(Debug, Clone)]
pub(crate) struct MethodHistory {
    pub(crate) solution: Solution,
    /// xi at the compared times.
    pub(crate) xi: Vec<Complex64>,
}

/// A finished comparison of one case with one truth.
#[derive(Debug, Clone)]
pub struct Comparison<'a> {
    pub(crate) case: &'a ValidCase,
    /// The chosen method.
    pub(crate) method: Method,
    /// What the theory is compared with.
    pub(crate) truth: Truth,
    /// The grid the theory's report names: the 6-DOF's, or for a reference
    /// the case's own.
    pub(crate) grid: TimeGrid,
    /// The times compared.
    pub(crate) times: Vec<f64>,
    /// The truth's xi at those times (rad).
    pub(crate) truth_xi: Vec<Complex64>,
    /// Every method's history, or why it has no solution.
    pub(crate) methods: BTreeMap<Method, Result<MethodHistory, TricyclicError>>,
    /// Every step of the error budget at the times ([`Step::ALL`] order).
    pub(crate) budget: Vec<(Step, StepHistory)>,
}

/// Points of the figures' finer 6-DOF line, per grid step.
const PLOT_REFINEMENT: usize = 10;
/// Most points in a figure's line.
const PLOT_MAX_POINTS: usize = 20_000;

/// Every method's solution of `case`; an error when the `chosen` one has
/// none.
fn solutions(
    case: &ValidCase,
    chosen: Method,
) -> Result<BTreeMap<Method, Result<Solution, TricyclicError>>, CaseError> {
    let solutions: BTreeMap<_, _> = Method::ALL.map(|m| (m, case.solve(m))).into();
    if let Some(Err(reason)) = solutions.get(&chosen) {
        return Err(CaseError::Theory {
            reason: reason.clone(),
        });
    }
    Ok(solutions)
}

/// The budget of `case` at every point of `grid`.
fn budget_on(case: &ValidCase, grid: &TimeGrid) -> Vec<(Step, StepHistory)> {
    budget::budget(case.theory(), grid, case.segments())
        .into_iter()
        .map(|(step, r)| (step, r.map_err(|e| e.to_string())))
        .collect()
}

/// The budget of `case` on `grid`, each step taken at the grid indices
/// `index`.
fn budget_at(case: &ValidCase, grid: &TimeGrid, index: &[usize]) -> Vec<(Step, StepHistory)> {
    budget_on(case, grid)
        .into_iter()
        .map(|(step, r)| (step, r.map(|xi| index.iter().map(|&k| xi[k]).collect())))
        .collect()
}

impl<'a> Comparison<'a> {
    /// The theory (every method, every budget step) against the 6-DOF on
    /// `grid`. Fails when the chosen method or the 6-DOF fails.
    pub fn sixdof(case: &'a ValidCase, method: Method, grid: TimeGrid) -> Result<Self, CaseError> {
        let solutions = solutions(case, method)?;
        let run = super::sixdof::run(case, &grid)?;
        let methods = solutions
            .into_iter()
            .map(|(m, s)| {
                let s = s.map(|solution| {
                    let mut xi = vec![Complex64::new(0.0, 0.0); grid.len()];
                    solution.for_each_on_grid(&grid, |k, z| xi[k] = z);
                    MethodHistory { solution, xi }
                });
                (m, s)
            })
            .collect();
        Ok(Self {
            case,
            method,
            times: grid.times().collect(),
            truth_xi: run.samples.iter().map(|s| s.xi).collect(),
            truth: Truth::Sixdof(run),
            methods,
            budget: budget_on(case, &grid),
            grid,
        })
    }

    /// The theory (every method, every budget step) against `reference` at
    /// its own times. Fails when the chosen method has no solution.
    pub(crate) fn reference(
        case: &'a ValidCase,
        reference: Reference,
        method: Method,
    ) -> Result<Self, CaseError> {
        let solutions = solutions(case, method)?;
        let times = reference.times.clone();
        let methods = solutions
            .into_iter()
            .map(|(m, s)| {
                let s = s.map(|solution| MethodHistory {
                    xi: times.iter().map(|&t| solution.xi(t)).collect(),
                    solution,
                });
                (m, s)
            })
            .collect();
        let budget = match common_grid(&times) {
            Some((grid, index)) => budget_at(case, &grid, &index),
            None => Step::ALL
                .map(|step| {
                    (
                        step,
                        Err("the reference's times are not on one uniform grid from t = 0, which the extended theory's piecewise scheme steps on".to_owned()),
                    )
                })
                .to_vec(),
        };
        Ok(Self {
            case,
            method,
            grid: *case.grid(),
            truth_xi: reference.xi.clone(),
            times,
            truth: Truth::Reference(reference),
            methods,
            budget,
        })
    }

    /// The chosen method's history (it exists: the constructors check it).
    pub(crate) fn chosen(&self) -> &MethodHistory {
        match self.methods.get(&self.method) {
            Some(Ok(h)) => h,
            _ => unreachable!("a comparison fails when the chosen method has no solution"),
        }
    }

    /// The chosen method's solution.
    pub(crate) fn solution(&self) -> &Solution {
        &self.chosen().solution
    }

    /// Every method's error against the truth.
    pub(crate) fn error_by_method(&self) -> BTreeMap<Method, MethodError> {
        self.methods
            .iter()
            .map(|(&m, h)| {
                let e = match h {
                    Ok(h) => MethodError::of(&self.times, &h.xi, &self.truth_xi),
                    Err(why) => MethodError::NotApplicable {
                        error: why.to_string(),
                    },
                };
                (m, e)
            })
            .collect()
    }

    /// Every budget step's error against the truth, with its metrics.
    pub(crate) fn budget_entries(&self) -> Vec<(BudgetEntry, Option<ErrorMetrics>)> {
        entries(&self.budget, &self.times, &self.truth_xi)
    }

    /// The extended theory's xi at the times (the budget's last step), if
    /// it has a solution.
    pub(crate) fn extended_xi(&self) -> Option<&[Complex64]> {
        // The budget has every step.
        self.budget[self.budget.len() - 1].1.as_deref().ok()
    }

    /// The fit of the truth's history with the extended model
    /// (`harness_options`).
    pub fn fit(&self) -> FitOutcome {
        Self::outcome(self.fitted())
    }

    /// [`Comparison::fit`]'s report of `fitted`.
    pub(crate) fn outcome(fitted: Result<Fitted, FitFailure>) -> FitOutcome {
        match fitted {
            Ok(fitted) => FitOutcome::Fitted(Box::new(fitted.report)),
            Err(e) => FitOutcome::Failed {
                error: e.to_string(),
            },
        }
    }

    /// The fit of the truth's history with the extended model, and the
    /// fitted motion.
    pub(crate) fn fitted(&self) -> Result<Fitted, FitFailure> {
        let obs = self.truth.observations();
        fit_case(
            self.case,
            &self.truth.name(),
            &obs,
            Model::Extended,
            self.fit_options(),
        )
    }

    /// The options the truth's history is fitted with (`harness_options`).
    fn fit_options(&self) -> FitOptions {
        let has_trim = self.solution().arms().k3.norm() > 0.0;
        harness_options(self.case, has_trim)
    }

    /// The 6-DOF's modes along the flight by windowed fits
    /// (`super::windows`), with the reason of each window that failed; `None`
    /// against a reference.
    /// `whole` is the fit of the whole history ([`Comparison::fitted`]), the
    /// one window's of a short one.
    pub(crate) fn mode_windows(
        &self,
        whole: Option<&Fitted>,
    ) -> Option<(Vec<WindowFit>, Vec<String>)> {
        let run = self.truth.run()?;
        let obs = super::truth::sixdof_observations(run);
        Some(windows::windows(
            &obs,
            self.case.theory().spin_rad_s(),
            fit_start(self.case, Model::Extended),
            self.fit_options(),
            whole.map(Fitted::fit),
        ))
    }

    /// Each method's roots at the middles of `windows` (the constant roots
    /// of its solution), and the extended theory's along the flight
    /// (`None` where it has none).
    pub(crate) fn window_roots(
        &self,
        windows: &[WindowFit],
    ) -> (BTreeMap<Method, Vec<Roots>>, Option<Vec<Roots>>) {
        let methods = self
            .methods
            .iter()
            .filter_map(|(&m, h)| {
                h.as_ref()
                    .ok()
                    .map(|h| (m, vec![*h.solution.roots(); windows.len()]))
            })
            .collect();
        let times: Vec<f64> = windows.iter().map(|w| w.t_s).collect();
        let extended =
            budget::extended_roots(self.case.theory(), &self.grid, self.case.segments(), &times)
                .ok();
        (methods, extended)
    }

    /// The Mach numbers the 6-DOF flew (with a Mach table or a deck): V/a(h)
    /// at each grid point in the atmosphere, the fixed launch Mach number
    /// with constant q' (`flight::air`'s rule).
    pub(crate) fn mach_range_flown(&self) -> Option<[f64; 2]> {
        let theory = self.case.theory();
        if !theory.aero().tabled.needs_mach() {
            return None;
        }
        let run = self.truth.run()?;
        let (units, air) = (theory.flight().units, theory.air());
        let machs = run.samples.iter().map(|s| {
            air.mach(units, s.speed, air.datum() - s.position[2])
                .unwrap_or(f64::NAN)
        });
        let (lo, hi) = machs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), m| {
            (a.min(m), b.max(m))
        });
        (lo.is_finite() && hi.is_finite()).then_some([lo, hi])
    }

    /// What the reader should know: a reference's notes and its points left
    /// out; a 6-DOF flight (its Mach numbers `range`) that leaves its Mach
    /// table, whose end values then hold, or whose total angle goes beyond
    /// its alpha table's last angle.
    pub(crate) fn warnings(&self, range: Option<[f64; 2]>) -> Vec<String> {
        let run = match &self.truth {
            Truth::Reference(r) => {
                let mut out = r.history.notes.clone();
                let skipped = r.skipped();
                if skipped > 0 {
                    out.push(format!(
                        "{skipped} points of the reference have one angle only and are left out of the error"
                    ));
                }
                return out;
            }
            Truth::Sixdof(run) => run,
        };
        let mut out = Vec::new();
        let aero = self.case.theory().aero();
        if let (Some([lo, hi]), Some(t)) = (range, &aero.tabled.mach_table)
            && let (Some(first), Some(last)) = (t.mach().first(), t.mach().last())
            && (lo < *first || hi > *last)
        {
            out.push(format!(
                "the flight's Mach number, {:.3} to {:.3}, leaves the Mach table's {} to {}: beyond its ends the coefficients are held at the end values",
                flight::Num(lo),
                flight::Num(hi),
                flight::Num(*first),
                flight::Num(*last)
            ));
        }
        if let Some(deck) = &aero.tabled.deck {
            let (mach, alpha) = (deck.mach(), deck.alpha_deg());
            // A deck of one Mach number holds at every Mach number by design.
            if let (Some([lo, hi]), [first, .., last]) = (range, mach)
                && (lo < *first || hi > *last)
            {
                out.push(format!(
                    "the flight's Mach number, {:.3} to {:.3}, leaves the deck's {} to {}: beyond its ends the deck's values at the end Mach number hold",
                    flight::Num(lo),
                    flight::Num(hi),
                    flight::Num(*first),
                    flight::Num(*last)
                ));
            }
            let top = run
                .samples
                .iter()
                .map(|s| s.total_angle_rad)
                .fold(0.0_f64, f64::max);
            let last = alpha.last().copied().unwrap_or(0.0);
            if top.to_degrees() > last {
                out.push(format!(
                    "the flight's total angle reaches {:.3} deg, beyond the deck's last angle {} deg: its values at {} deg hold there",
                    flight::Num(top.to_degrees()),
                    flight::Num(last),
                    flight::Num(last)
                ));
            }
        }
        if let Some(t) = &aero.static_moment.table {
            let top = run
                .samples
                .iter()
                .map(|s| s.total_angle_rad)
                .fold(0.0_f64, f64::max);
            if top > t.alpha_max_rad() {
                out.push(format!(
                    "the flight's total angle reaches {:.3} deg, beyond the alpha table's last angle {} deg: Cm is held at its last value there",
                    flight::Num(top.to_degrees()),
                    flight::Num(t.alpha_max_rad().to_degrees())
                ));
            }
        }
        out
    }

    /// The 6-DOF on a grid ten times finer than the comparison's (at most
    /// 20,000 points), for the figures' smooth lines (docs/model.md §16):
    /// run once, where the figures are drawn.
    pub(crate) fn fine_run(&self) -> Result<(TimeGrid, sixdof::Run), CaseError> {
        let grid = &self.grid;
        let n = ((grid.len() - 1) * PLOT_REFINEMENT).clamp(1, PLOT_MAX_POINTS - 1);
        let fine = TimeGrid::with_len(
            grid.t0_s(),
            (grid.t_end_s() - grid.t0_s()) / n as f64,
            n + 1,
        )
        .map_err(|source| CaseError::Theory {
            reason: source.into(),
        })?;
        let run = super::sixdof::run(self.case, &fine)?;
        Ok((fine, run))
    }
}
