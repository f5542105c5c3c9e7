//! The extended linear theory of a flight and its error budget: the terms
//! the report left out, added one at a time (docs/model.md §17, §18, §21).
//!
//! | step | the theory with | applies when |
//! |---|---|---|
//! | `vaughn1968` | the report's (76), constant launch coefficients, straight path | always |
//! | `gravity` | + the gravity turn G and the yaw of repose K0 | gravity is on |
//! | `forces` | + the forces' turn L (N1 + L, N2 + N1 L) | a mass is given and Cn_alpha or C_axial is non-zero |
//! | `varying` | + coefficients that follow the flight, piecewise | gravity, drag, the atmosphere, roll damping or fin cant change them |
//! | `nonlinear` | + the quasi-linear averages: each mode's static slope, Magnus moment, normal force and damping at the motion's amplitude (docs/model.md §21) | a cubic static term, the sine law, an alpha table, or a deck with `cm`, `cn`, `cm_magnus` or `cm_q_plus_alphadot` |
//!
//! Each step is cumulative; a step whose term does not apply repeats the
//! previous step. The last step that applies is the extended theory: what
//! is left after it is what the linear theory cannot do (nonlinearity
//! beyond the quasi-linear average, and the 6-DOF's own error, far
//! smaller).

use crate::amplitude::plane::AmplitudePlane;
use crate::amplitude::{self, AmplitudeRun, StepControl};
use crate::conditions::Conditions;
use crate::error::Result;
use crate::extended::{PathTurn, TurningSolution};
use crate::method::Method;
use crate::piecewise::quasi_linear_modes;
use crate::piecewise::{self, Nonlinear, PiecewiseRun};
use crate::quasilinear::modes::Laws;
use crate::roots::Roots;
use crate::solution::Solution;
use crate::trajectory::FlightState;
use flight::Coefficient;
use flight::TimeGrid;
use flight::{DeckColumn, DynamicPressure};
use num_complex::Complex64;
use serde::Serialize;
use std::sync::Arc;

/// Which linear theory: the report's, or the one with every term that
/// applies to the flight.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The report's theory: (76) with constant launch coefficients on a
    /// straight path.
    #[default]
    Vaughn1968,
    /// With gravity, the forces and the coefficients along the flight.
    Extended,
}

impl Model {
    /// The name on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Model::Vaughn1968 => "vaughn1968",
            Model::Extended => "extended",
        }
    }
}

/// A model name that is neither `vaughn1968` nor `extended`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown model `{0}`: expected `vaughn1968` or `extended`")]
pub struct UnknownModel(pub String);

impl std::str::FromStr for Model {
    type Err = UnknownModel;

    fn from_str(s: &str) -> std::result::Result<Self, UnknownModel> {
        match s {
            "vaughn1968" => Ok(Model::Vaughn1968),
            "extended" => Ok(Model::Extended),
            _ => Err(UnknownModel(s.to_owned())),
        }
    }
}

impl std::fmt::Display for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One step of the error budget.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Step {
    /// The report's theory.
    Vaughn1968,
    /// + gravity.
    Gravity,
    /// + aerodynamic forces.
    Forces,
    /// + coefficients along the flight.
    Varying,
    /// + the quasi-linear averages of the nonlinear coefficients.
    Nonlinear,
}

impl Step {
    /// Every step, in the order they are added.
    pub const ALL: [Step; 5] = [
        Step::Vaughn1968,
        Step::Gravity,
        Step::Forces,
        Step::Varying,
        Step::Nonlinear,
    ];

    /// The name in files.
    pub fn name(self) -> &'static str {
        match self {
            Step::Vaughn1968 => "vaughn1968",
            Step::Gravity => "gravity",
            Step::Forces => "forces",
            Step::Varying => "varying",
            Step::Nonlinear => "nonlinear",
        }
    }

    /// Whether the step's term applies to the flight `c` (module docs).
    pub fn applies(self, c: &Conditions) -> bool {
        let coef = |k| c.coefficient(k);
        let mass = c.airframe().mass.is_some();
        match self {
            Step::Vaughn1968 => true,
            Step::Gravity => c.gravity(),
            Step::Forces => {
                mass && (coef(Coefficient::CnAlpha) != 0.0 || coef(Coefficient::CAxial) != 0.0)
            }
            Step::Varying => {
                c.gravity()
                    || (mass && coef(Coefficient::CAxial) != 0.0)
                    || matches!(c.air(), DynamicPressure::Atmosphere { .. })
                    || coef(Coefficient::ClP) != 0.0
                    || (coef(Coefficient::ClDelta) != 0.0 && c.aero().fin_cant_rad != 0.0)
            }
            Step::Nonlinear => {
                let deck = c.aero().tabled.deck.as_ref();
                !c.static_moment().is_linear()
                    || deck.is_some_and(|d| {
                        [
                            DeckColumn::Cm,
                            DeckColumn::Cn,
                            DeckColumn::CmMagnus,
                            DeckColumn::CmQPlusAlphadot,
                        ]
                        .into_iter()
                        .any(|k| d.has(k))
                    })
            }
        }
    }

    /// The last step that applies to `c`: the extended theory.
    pub(crate) fn last_applying(c: &Conditions) -> Step {
        Step::ALL
            .iter()
            .rev()
            .copied()
            .find(|s| s.applies(c))
            .unwrap_or(Step::Vaughn1968)
    }
}

/// One step's xi on the grid, or why the theory could not run.
pub(crate) type StepResult = Result<Vec<Complex64>>;

/// xi on `grid` of every step (cumulative, [`Step::ALL`] order; exact
/// method), the piecewise ones with `segments` segments per output
/// interval.
pub fn budget(c: &Conditions, grid: &TimeGrid, segments: usize) -> Vec<(Step, StepResult)> {
    let mut previous = step_xi(c, grid, Step::Vaughn1968, Method::Exact, segments);
    let mut out = vec![(Step::Vaughn1968, previous.clone())];
    for step in &Step::ALL[1..] {
        if step.applies(c) {
            previous = step_xi(c, grid, *step, Method::Exact, segments);
        }
        out.push((*step, previous.clone()));
    }
    out
}

/// The extended theory of `c` on `grid` by `method`: the budget's last step
/// that applies (piecewise when the coefficients vary).
pub fn extended(c: &Conditions, grid: &TimeGrid, method: Method, segments: usize) -> StepResult {
    step_xi(c, grid, Step::last_applying(c), method, segments)
}

/// xi on `grid` of the theory with the terms up to `step` that apply.
pub(crate) fn step_xi(
    c: &Conditions,
    grid: &TimeGrid,
    step: Step,
    method: Method,
    segments: usize,
) -> StepResult {
    // The closed forms on the grid by Solution::for_each_on_grid (the
    // exponentials advanced by multiplication), plus the yaw of repose of a
    // turning path.
    let on_grid = |s: &Solution, k0: Option<Complex64>| {
        let mut xi = vec![Complex64::new(0.0, 0.0); grid.len()];
        s.for_each_on_grid(grid, |k, z| xi[k] = k0.map_or(z, |k0| k0 + z));
        xi
    };
    let coefficients = c.coefficients();
    let ic = c.initial_yaw();
    let full = c.path_turn();
    match step {
        Step::Vaughn1968 => {
            let s = Solution::new(coefficients, ic, method)?;
            Ok(on_grid(&s, None))
        }
        Step::Gravity | Step::Forces => {
            let turn = PathTurn {
                gravity_rad_s: if Step::Gravity.applies(c) {
                    full.gravity_rad_s
                } else {
                    0.0
                },
                lift_per_s: if step == Step::Forces {
                    full.lift_per_s
                } else {
                    0.0
                },
                ..PathTurn::default()
            };
            let s = TurningSolution::new(coefficients, ic, turn, method)?;
            Ok(on_grid(s.tricyclic(), Some(s.k0())))
        }
        Step::Varying => Ok(piecewise(c, grid, method, segments)?.xi.clone()),
        Step::Nonlinear => Ok(amplitude(c, grid, segments)?.xi.clone()),
    }
}

/// The piecewise theory of `c` on `grid`: the linear theory with
/// coefficients along the flight (the `varying` step). The conditions keep
/// their last run: asked again with the same grid, segments and method, it
/// is not solved again.
pub fn piecewise(
    c: &Conditions,
    grid: &TimeGrid,
    method: Method,
    segments: usize,
) -> Result<Arc<PiecewiseRun>> {
    c.piecewise_memo().get_or((*grid, segments, method), || {
        piecewise_run(c, grid, method, segments)
    })
}

/// [`piecewise()`], solved.
fn piecewise_run(
    c: &Conditions,
    grid: &TimeGrid,
    method: Method,
    segments: usize,
) -> Result<PiecewiseRun> {
    let along = c.along();
    let path = piecewise::Path {
        trajectory: c.trajectory(),
        launch: c.launch_state(),
        conditions: |s: &FlightState| along.at(s),
        turn: |s: &FlightState| along.turn(s),
    };
    let settings = piecewise::Settings {
        grid,
        segments,
        method,
    };
    piecewise::solve(&path, c.initial_yaw(), settings)
}

/// The extended theory's modes at each of `times` (s, on `grid`'s span):
/// the roots of the step of the amplitude equations that covers the time
/// (the quasi-linear step), those of the modified (76) at the flight state
/// of the last grid point at or before it (varying coefficients), or the
/// launch's modified roots (constant coefficients).
pub fn extended_roots(
    c: &Conditions,
    grid: &TimeGrid,
    segments: usize,
    times: &[f64],
) -> Result<Vec<Roots>> {
    let launch =
        || -> Result<Roots> { Ok(Roots::exact(&c.path_turn().coefficients(c.coefficients())?)) };
    match Step::last_applying(c) {
        Step::Nonlinear => {
            let run = amplitude(c, grid, segments)?;
            if run.arms.is_empty() {
                return Ok(vec![launch()?; times.len()]);
            }
            // Sample i > 0 holds the roots of the step over (t_{i-1}, t_i].
            Ok(times
                .iter()
                .map(|&t| {
                    let i = run.arms.partition_point(|a| a.t_s < t);
                    run.arms[i.min(run.arms.len() - 1)].roots
                })
                .collect())
        }
        Step::Varying => {
            let run = piecewise(c, grid, Method::Exact, segments)?;
            let along = c.along();
            times
                .iter()
                .map(|&t| {
                    let k = run.flight.partition_point(|s| s.t_s <= t).saturating_sub(1);
                    let Some(state) = run.flight.get(k) else {
                        return launch();
                    };
                    let (coefficients, turn) = along.at(state)?;
                    Ok(Roots::exact(&turn.coefficients(&coefficients)?))
                })
                .collect()
        }
        _ => Ok(vec![launch()?; times.len()]),
    }
}

/// The quasi-linear theory of `c` on `grid` as the amplitude equations
/// ([`mod@amplitude`]): the motion and the arm sizes along it, the steps never
/// shorter than the output interval over `segments`. The conditions keep
/// their last run, as [`piecewise()`]'s.
pub fn amplitude(c: &Conditions, grid: &TimeGrid, segments: usize) -> Result<Arc<AmplitudeRun>> {
    amplitude_with(c, grid, segments, StepControl::default())
}

/// [`amplitude()`] with the steps chosen by `control`.
pub fn amplitude_with(
    c: &Conditions,
    grid: &TimeGrid,
    segments: usize,
    control: StepControl,
) -> Result<Arc<AmplitudeRun>> {
    let along = c.along();
    let linear = |s: &FlightState| along.linear(s);
    let nonlinear = Nonlinear {
        moment: c.static_moment(),
        deck: c.aero().tabled.deck.as_ref(),
        linear: &linear,
    };
    let path = piecewise::Path {
        trajectory: c.trajectory(),
        launch: c.launch_state(),
        conditions: |s: &FlightState| along.at(s),
        turn: |s: &FlightState| along.turn(s),
    };
    c.amplitude_memo().get_or((*grid, segments, control), || {
        amplitude::solve(&path, c.initial_yaw(), grid, segments, &nonlinear, control)
    })
}

/// The amplitude plane of `c` at flight state `s` ([`AmplitudePlane`]):
/// each mode's damping rate at arm sizes (K1, K2) from its quasi-linear
/// root there, over arms up to the largest angle the deck or the alpha
/// table covers (30 deg for a law of the angle); the origin alone when
/// every coefficient is linear.
pub fn amplitude_plane(c: &Conditions, s: &FlightState) -> Result<AmplitudePlane> {
    let lambdas = plane_rates(c, s)?;
    let deck = c.aero().tabled.deck.as_ref();
    let covered = [
        deck.and_then(|d| d.alpha_rad().last().copied()),
        c.static_moment().table.as_ref().map(|t| t.alpha_max_rad()),
    ]
    .into_iter()
    .flatten()
    .fold(None, |m: Option<f64>, a| Some(m.map_or(a, |m| m.max(a))));
    let k_max = covered.unwrap_or(PLANE_K_MAX_DEG.to_radians());
    AmplitudePlane::new(&lambdas, k_max, !Step::Nonlinear.applies(c))
}

/// Each mode's damping rate (lambda1, lambda2, 1/s) at arm sizes (K1, K2)
/// (rad) at flight state `s`: the real parts of the quasi-linear roots
/// there, each mode's from its own averages (docs/model.md §23).
fn plane_rates<'c>(
    c: &'c Conditions,
    s: &FlightState,
) -> Result<impl Fn(f64, f64) -> Result<[f64; 2]> + 'c> {
    let along = c.along();
    let (coefficients, turn) = along.at(s)?;
    let laws = Laws {
        static_moment: c.static_moment(),
        deck: c.aero().tabled.deck.as_ref(),
        linear: along.linear(s)?,
    };
    Ok(move |k1: f64, k2: f64| -> Result<[f64; 2]> {
        let [a, b] = quasi_linear_modes(&coefficients, &laws, turn, (k1, k2))?;
        Ok([
            Roots::exact(&a.1.coefficients(&a.0)?).m1.re,
            Roots::exact(&b.1.coefficients(&b.0)?).m2.re,
        ])
    })
}

/// Flow lines of the amplitude equations dK_j/dt = lambda_j(K1, K2) K_j at
/// flight state `s` (the conditions held), from each of `starts` (K1, K2 in
/// rad, both > 0): `steps` steps of `dt_s` of the classical Runge-Kutta
/// rule on ln K_j, each line ending early where an arm leaves
/// (1e-4 `k_max_rad`, `k_max_rad`). The points are (K1, K2) in rad.
pub fn amplitude_flow(
    c: &Conditions,
    s: &FlightState,
    starts: &[(f64, f64)],
    dt_s: f64,
    steps: usize,
    k_max_rad: f64,
) -> Result<Vec<Vec<(f64, f64)>>> {
    let lambdas = plane_rates(c, s)?;
    let rate = |u: [f64; 2]| lambdas(u[0].exp(), u[1].exp());
    let inside = |k: f64| k.is_finite() && k > 1e-4 * k_max_rad && k < k_max_rad;
    starts
        .iter()
        .map(|&(k1, k2)| {
            let mut u = [k1.ln(), k2.ln()];
            let mut line = vec![(k1, k2)];
            for _ in 0..steps {
                let add = |u: [f64; 2], d: [f64; 2], h: f64| [u[0] + h * d[0], u[1] + h * d[1]];
                let a = rate(u)?;
                let b = rate(add(u, a, 0.5 * dt_s))?;
                let c = rate(add(u, b, 0.5 * dt_s))?;
                let d = rate(add(u, c, dt_s))?;
                u = [0, 1].map(|j| u[j] + dt_s / 6.0 * (a[j] + 2.0 * b[j] + 2.0 * c[j] + d[j]));
                let k = (u[0].exp(), u[1].exp());
                line.push(k);
                if !(inside(k.0) && inside(k.1)) {
                    break;
                }
            }
            Ok(line)
        })
        .collect()
}

/// The largest arm of the amplitude plane of laws that no table bounds
/// (deg).
pub const PLANE_K_MAX_DEG: f64 = 30.0;
