//! The extended linear theory of a case and its error budget: the terms the
//! report left out, added one at a time (docs/model.md §17, §18).
//!
//! | step | the theory with | applies when |
//! |---|---|---|
//! | `vaughn1968` | the report's (76), constant launch coefficients, straight path | always |
//! | `gravity` | + the gravity turn G and the yaw of repose K0 | gravity is on |
//! | `forces` | + the forces' turn L (N1 + L, N2 + N1 L) | a mass is given and Cn_alpha or C_axial is non-zero |
//! | `varying` | + coefficients that follow the flight, piecewise | gravity, drag, the atmosphere, roll damping or fin cant change them |
//! | `nonlinear` | + the quasi-linear static moment: each mode's slope at the motion's amplitude (docs/model.md §21) | a cubic static term, the sine law or an alpha table |
//!
//! Each step is cumulative and uses the exact method; a step whose term does
//! not apply repeats the previous step. The last step is the extended
//! theory: what is left after it is what the linear theory cannot do
//! (nonlinearity, and the 6-DOF's own error, far smaller).

use super::metrics::ErrorMetrics;
use crate::case::{Case, DynamicPressureMode, bridge};
use num_complex::Complex64;
use serde::Serialize;
use tricyclic::{Method, PathTurn, Solution, TimeGrid, TricyclicError, TurningSolution};

/// Which linear theory: the report's, or the one with every term that
/// applies to the case.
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

    fn from_str(s: &str) -> Result<Self, UnknownModel> {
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
    /// + the quasi-linear static moment.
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

    /// Whether the step's term applies to `case`.
    pub fn applies(self, case: &Case) -> bool {
        use flight::mach::Coefficient;
        let (a, f) = (&case.aero, &case.flight);
        let coef = |c| bridge::launch_coefficient(case, c);
        let forces = case.vehicle.mass.is_some()
            && (coef(Coefficient::CnAlpha) != 0.0 || coef(Coefficient::CAxial) != 0.0);
        match self {
            Step::Vaughn1968 => true,
            Step::Gravity => f.gravity,
            Step::Forces => forces,
            Step::Varying => {
                f.gravity
                    || (case.vehicle.mass.is_some() && coef(Coefficient::CAxial) != 0.0)
                    || case.sixdof.dynamic_pressure == DynamicPressureMode::Atmosphere
                    || coef(Coefficient::ClP) != 0.0
                    || (coef(Coefficient::ClDelta) != 0.0 && a.fin_cant_deg != 0.0)
            }
            Step::Nonlinear => !bridge::static_moment(case).is_linear(),
        }
    }
}

/// One step's xi on the grid, or why the theory could not run.
pub type StepResult = Result<Vec<Complex64>, TricyclicError>;

/// xi on `grid` of every step (cumulative; [`Step::ALL`] order).
pub fn budget(case: &Case, grid: &TimeGrid) -> Vec<(Step, StepResult)> {
    let mut previous = step_xi(case, grid, Step::Vaughn1968);
    let mut out = vec![(Step::Vaughn1968, previous.clone())];
    for step in &Step::ALL[1..] {
        if step.applies(case) {
            previous = step_xi(case, grid, *step);
        }
        out.push((*step, previous.clone()));
    }
    out
}

fn step_xi(case: &Case, grid: &TimeGrid, step: Step) -> StepResult {
    step_xi_by(case, grid, step, Method::Exact)
}

fn step_xi_by(case: &Case, grid: &TimeGrid, step: Step, method: Method) -> StepResult {
    // The closed forms on the grid by Solution::for_each_on_grid (the
    // exponentials advanced by multiplication, as the comparison's own
    // theory history is), plus the yaw of repose of a turning path.
    let on_grid = |s: &Solution, k0: Option<Complex64>| {
        let mut xi = vec![Complex64::new(0.0, 0.0); grid.len()];
        s.for_each_on_grid(grid, |k, z| xi[k] = k0.map_or(z, |k0| k0 + z));
        xi
    };
    let c = bridge::coefficients(case)?;
    let ic = bridge::initial_yaw(case);
    let full = bridge::path_turn(case);
    match step {
        Step::Vaughn1968 => {
            let s = Solution::new(&c, &ic, method)?;
            Ok(on_grid(&s, None))
        }
        Step::Gravity | Step::Forces => {
            let turn = PathTurn {
                gravity_rad_s: if Step::Gravity.applies(case) {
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
            let s = TurningSolution::new(&c, &ic, turn, method)?;
            Ok(on_grid(s.tricyclic(), Some(s.k0())))
        }
        Step::Varying | Step::Nonlinear => Ok(piecewise(case, grid, method, step)?.xi),
    }
}

/// The piecewise theory of a case on `grid`: with coefficients along the
/// flight (`varying`), and with the quasi-linear static moment too
/// (`nonlinear`).
pub fn piecewise(
    case: &Case,
    grid: &TimeGrid,
    method: Method,
    step: Step,
) -> Result<tricyclic::piecewise::PiecewiseRun, TricyclicError> {
    let conditions = bridge::conditions(case);
    let moment = bridge::static_moment(case);
    let scale = |s: &tricyclic::trajectory::FlightState| conditions.static_scale(s);
    let nonlinear = tricyclic::piecewise::Nonlinear {
        moment: &moment,
        scale: &scale,
    };
    tricyclic::piecewise::solve_with(
        &bridge::point_mass(case),
        bridge::launch(case),
        |s| conditions.at(s),
        |s| conditions.turn(s),
        &bridge::initial_yaw(case),
        method,
        grid,
        case.theory.segments_per_output as usize,
        (step == Step::Nonlinear).then_some(&nonlinear),
    )
}

/// The extended theory of a case on `grid` by `method`: the budget's last
/// step that applies (piecewise when the coefficients vary).
pub fn solve(case: &Case, grid: &TimeGrid, method: Method) -> StepResult {
    let last = Step::ALL
        .iter()
        .rev()
        .copied()
        .find(|s| s.applies(case))
        .unwrap_or(Step::Vaughn1968);
    step_xi_by(case, grid, last, method)
}

/// One step's error against the 6-DOF, as `summary.json` writes it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BudgetEntry {
    /// The step.
    pub step: Step,
    /// rel_max (null where undefined or the step has no solution).
    pub rel_max: Option<f64>,
    /// max_abs_deg.
    pub max_abs_deg: Option<f64>,
    /// rms_deg.
    pub rms_deg: Option<f64>,
    /// Why the step has no solution, if it has none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// The metrics of every step against `sixdof` at `times`.
pub fn entries(
    budget: &[(Step, StepResult)],
    times: &[f64],
    sixdof: &[Complex64],
) -> Vec<(BudgetEntry, Option<ErrorMetrics>)> {
    budget
        .iter()
        .map(|(step, r)| {
            match r
                .as_ref()
                .map_err(|e| e.to_string())
                .and_then(|xi| ErrorMetrics::checked(times, xi, sixdof))
            {
                Ok(m) => (
                    BudgetEntry {
                        step: *step,
                        rel_max: m.rel_max,
                        max_abs_deg: Some(m.max_abs_deg),
                        rms_deg: Some(m.rms_deg),
                        error: None,
                    },
                    Some(m),
                ),
                Err(e) => (
                    BudgetEntry {
                        step: *step,
                        rel_max: None,
                        max_abs_deg: None,
                        rms_deg: None,
                        error: Some(e),
                    },
                    None,
                ),
            }
        })
        .collect()
}
