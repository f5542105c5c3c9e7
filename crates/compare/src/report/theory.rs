//! The `theory` report: the closed-form solution of one case by one method,
//! as a readable table, a JSON object, and a time history.
//!
//! # JSON (`theory --json`)
//!
//! One object per case with the keys below (docs/reference/outputs.md lists them too, and
//! the test `readme_formats` holds the two to what is written); an
//! undefined number is `null`.
//!
//! | key | meaning |
//! |---|---|
//! | `case`, `description`, `method`, `equations` | what was solved, and by which report equations |
//! | `lambda1_per_s`, `lambda2_per_s` | damping rates of the nutation and precession arms (1/s) |
//! | `omega1_rad_s`, `omega2_rad_s`, `p_rad_s` | their frequencies and the roll rate (rad/s) |
//! | `s_g`, `tau`, `r_squared_per_s2` | gyroscopic stability factor (102), tau (103), R^2 (null when undefined) |
//! | `classification` | `{shape, trend}`: shape `rest`, `planar`, `elliptical`, `circular`, `epicyclic`, `tricyclic` or `aperiodic`; trend `decaying`, `steady` or `growing` |
//! | `arms` | `{K1, K2, K3}`, each `{a_deg, b_deg, magnitude_deg, phase_deg}`: K = B + i A, phase = atan2(A, B) |
//! | `stability` | from the exact roots: `s_g`, `tau`, `r_squared`; static, gyroscopic and dynamic stability; each mode's damping (`modes`); `resonance` (`p_over_omega1`, `trim_amplification`); `validity` (`lambda_over_omega`, `damping_in_radical`, `binomial`: sizes of the neglected terms) |
//! | `derivatives` | `m_alpha`, `m_qa`, `m_pb`, `m_delta` in the case's units |
//! | `grid` | `t0_s`, `t_end_s`, `dt_s`, `points` |
//!
//! # CSV (`theory --csv FILE`)
//!
//! `t_s,alpha_deg,beta_deg,total_angle_deg`: one row per grid point
//! t_k = k dt, with total_angle_deg = |xi|.

use super::cells::{defined, present, real, text};
use super::foreign::{ClassificationDef, StabilityDef};
use crate::text::Shown;
use case::{CaseError, ValidCase};
use flight::Num;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::io::Write;
use tricyclic::TurningSolution;
use tricyclic::budget::{self, Model, Step};
use tricyclic::{Classification, Coefficients, Method, Solution, Stability, TimeGrid};

/// A standard error (`null` where undefined).
pub(crate) type StandardError = Option<f64>;

/// One arm K = B + i A in degrees, with the standard errors of a fitted
/// arm (absent from the theory's arms, which are not estimates).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct ArmReport {
    /// A, the alpha component (deg).
    #[serde(deserialize_with = "real")]
    pub(crate) a_deg: f64,
    /// Its standard error.
    #[serde(
        skip_serializing_if = "Option::is_none",
        default,
        deserialize_with = "present"
    )]
    pub(crate) a_deg_se: Option<StandardError>,
    /// B, the beta component (deg).
    #[serde(deserialize_with = "real")]
    pub(crate) b_deg: f64,
    /// Its standard error.
    #[serde(
        skip_serializing_if = "Option::is_none",
        default,
        deserialize_with = "present"
    )]
    pub(crate) b_deg_se: Option<StandardError>,
    /// |K| (deg).
    #[serde(deserialize_with = "real")]
    pub(crate) magnitude_deg: f64,
    /// Its standard error.
    #[serde(
        skip_serializing_if = "Option::is_none",
        default,
        deserialize_with = "present"
    )]
    pub(crate) magnitude_deg_se: Option<StandardError>,
    /// atan2(A, B) (deg).
    #[serde(deserialize_with = "real")]
    pub(crate) phase_deg: f64,
    /// Its standard error.
    #[serde(
        skip_serializing_if = "Option::is_none",
        default,
        deserialize_with = "present"
    )]
    pub(crate) phase_deg_se: Option<StandardError>,
}

impl ArmReport {
    /// The arm `k` (rad), without standard errors.
    pub(crate) fn new(k: Complex64) -> Self {
        Self {
            a_deg: k.im.to_degrees(),
            a_deg_se: None,
            b_deg: k.re.to_degrees(),
            b_deg_se: None,
            magnitude_deg: k.norm().to_degrees(),
            magnitude_deg_se: None,
            phase_deg: k.im.atan2(k.re).to_degrees(),
            phase_deg_se: None,
        }
    }
}

/// The three arms, keyed as the report names them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[allow(non_snake_case)]
pub(crate) struct ArmsReport {
    /// Nutation arm.
    pub K1: ArmReport,
    /// Precession arm.
    pub K2: ArmReport,
    /// Trim arm.
    pub K3: ArmReport,
    /// Yaw of repose (the extended model's constant arm; 0 in the report's).
    pub K0: ArmReport,
}

/// Dimensional derivatives in the case's units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct DerivativesReport {
    #[serde(deserialize_with = "real")]
    pub(crate) m_alpha: f64,
    /// M_q + M_alphadot.
    #[serde(deserialize_with = "real")]
    pub(crate) m_qa: f64,
    /// M_pbeta.
    #[serde(deserialize_with = "real")]
    pub(crate) m_pb: f64,
    #[serde(deserialize_with = "real")]
    pub(crate) m_delta: f64,
}

/// The grid the history is given on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct GridReport {
    /// First time (s).
    #[serde(deserialize_with = "real")]
    pub(crate) t0_s: f64,
    /// Last time (s).
    #[serde(deserialize_with = "real")]
    pub(crate) t_end_s: f64,
    /// Spacing (s).
    #[serde(deserialize_with = "real")]
    pub(crate) dt_s: f64,
    /// Number of points.
    pub(crate) points: usize,
}

impl GridReport {
    /// The report of a grid.
    pub(crate) fn of(grid: &TimeGrid) -> Self {
        Self {
            t0_s: grid.t0_s(),
            t_end_s: grid.t_end_s(),
            dt_s: grid.dt_s(),
            points: grid.len(),
        }
    }
}

/// Everything `theory` reports for one case and method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct TheoryReport {
    /// Case name.
    pub(crate) case: String,
    /// Case description.
    pub(crate) description: String,
    /// Method name.
    pub(crate) method: Method,
    /// The report equations the method implements.
    pub(crate) equations: String,
    /// `vaughn1968` (the report's theory) or `extended`.
    #[serde(deserialize_with = "super::foreign::model")]
    pub(crate) model: Model,
    /// The extensions that applied (`gravity`, `forces`, `varying`; none
    /// in the report's model).
    #[serde(deserialize_with = "super::foreign::steps")]
    pub(crate) terms: Vec<Step>,
    /// lambda1 (1/s).
    #[serde(deserialize_with = "real")]
    pub(crate) lambda1_per_s: f64,
    /// lambda2 (1/s).
    #[serde(deserialize_with = "real")]
    pub(crate) lambda2_per_s: f64,
    /// w1 (rad/s).
    #[serde(deserialize_with = "real")]
    pub(crate) omega1_rad_s: f64,
    /// w2 (rad/s).
    #[serde(deserialize_with = "real")]
    pub(crate) omega2_rad_s: f64,
    /// p (rad/s).
    #[serde(deserialize_with = "real")]
    pub(crate) p_rad_s: f64,
    /// S (102).
    pub(crate) s_g: Option<f64>,
    /// tau (103).
    pub(crate) tau: Option<f64>,
    /// McCoy's dynamic stability factor S_d (docs/model.md §6).
    pub(crate) s_d: Option<f64>,
    /// R^2 (1/s^2).
    #[serde(deserialize_with = "real")]
    pub(crate) r_squared_per_s2: f64,
    /// Shape and trend.
    #[serde(deserialize_with = "ClassificationDef::deserialize")]
    pub(crate) classification: Classification,
    pub(crate) arms: ArmsReport,
    /// Stability indicators (from the exact roots).
    #[serde(deserialize_with = "StabilityDef::deserialize")]
    pub(crate) stability: Stability,
    /// Dimensional derivatives.
    pub(crate) derivatives: DerivativesReport,
    /// Output grid.
    pub(crate) grid: GridReport,
    /// The extended model's modes at the start and the end of the run, as
    /// its segments take them (with the quasi-linear static moment, each
    /// mode at the motion's amplitude; docs/model.md §21); null for the
    /// report's model.
    pub(crate) effective_modes: Option<EffectiveModes>,
    /// The amplitude plane and the stability at the amplitude flown
    /// (docs/model.md §23); null for the report's model.
    #[serde(default)]
    pub(crate) amplitude_plane: Option<super::amplitude::AmplitudeReport>,
}

/// One pair of modes: lambda (1/s) and w (rad/s) of each.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct ModePair {
    /// lambda1.
    #[serde(deserialize_with = "real")]
    pub(crate) lambda1_per_s: f64,
    /// w1.
    #[serde(deserialize_with = "real")]
    pub(crate) omega1_rad_s: f64,
    /// lambda2.
    #[serde(deserialize_with = "real")]
    pub(crate) lambda2_per_s: f64,
    /// w2.
    #[serde(deserialize_with = "real")]
    pub(crate) omega2_rad_s: f64,
}

impl ModePair {
    fn of(r: &tricyclic::Roots) -> Self {
        Self {
            lambda1_per_s: r.m1.re,
            omega1_rad_s: r.m1.im,
            lambda2_per_s: r.m2.re,
            omega2_rad_s: r.m2.im,
        }
    }
}

/// The effective modes at t = 0 and at the end of the run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct EffectiveModes {
    /// At t = 0.
    pub(crate) start: ModePair,
    /// At the end.
    pub(crate) end: ModePair,
}

impl TheoryReport {
    /// Builds the report of an already-solved case.
    pub(crate) fn new(
        case: &ValidCase,
        coefficients: &Coefficients,
        solution: &Solution,
        grid: &TimeGrid,
    ) -> Self {
        let case = case.case();
        let roots = solution.roots();
        let arms = solution.arms();
        let stability = Stability::new(coefficients);
        let d = coefficients.derivatives();
        Self {
            case: case.name.clone(),
            description: case.description.clone(),
            method: solution.method(),
            equations: solution.method().equations().to_owned(),
            model: Model::Vaughn1968,
            terms: Vec::new(),
            lambda1_per_s: roots.m1.re,
            lambda2_per_s: roots.m2.re,
            omega1_rad_s: roots.m1.im,
            omega2_rad_s: roots.m2.im,
            p_rad_s: solution.p(),
            s_g: stability.s_g,
            tau: stability.tau,
            s_d: stability.s_d,
            r_squared_per_s2: stability.r_squared,
            classification: Classification::of(solution),
            arms: ArmsReport {
                K1: ArmReport::new(arms.k1),
                K2: ArmReport::new(arms.k2),
                K3: ArmReport::new(arms.k3),
                K0: ArmReport::new(Complex64::new(0.0, 0.0)),
            },
            stability,
            derivatives: DerivativesReport {
                m_alpha: d.m_alpha,
                m_qa: d.m_qa,
                m_pb: d.m_pb,
                m_delta: d.m_delta,
            },
            grid: GridReport::of(grid),
            effective_modes: None,
            amplitude_plane: None,
        }
    }

    /// The report of the extended model (docs/model.md §17, §18) at launch:
    /// the roots and arms of the modified (76) with the path turn at t = 0,
    /// the yaw of repose K0, and the terms that apply to the case.
    pub(crate) fn extended(
        case: &ValidCase,
        method: Method,
        grid: &TimeGrid,
    ) -> Result<Self, CaseError> {
        let theory = |e| case.theory_error(e);
        let t = case.theory();
        let c = t.coefficients();
        let turn = t.path_turn();
        let s = TurningSolution::new(c, t.initial_yaw(), turn, method).map_err(theory)?;
        let modified = turn.coefficients(c).map_err(theory)?;
        let mut report = Self::new(case, &modified, s.tricyclic(), grid);
        report.model = Model::Extended;
        report.terms = Step::ALL[1..]
            .iter()
            .copied()
            .filter(|step| step.applies(t))
            .collect();
        report.arms.K0 = ArmReport::new(s.k0());
        let piecewise = [Step::Nonlinear, Step::Varying]
            .into_iter()
            .find(|step| step.applies(t));
        let modes = match piecewise {
            Some(Step::Nonlinear) => {
                budget::amplitude(t, grid, case.segments())
                    .map_err(theory)?
                    .modes
            }
            Some(_) => {
                budget::piecewise(t, grid, method, case.segments())
                    .map_err(theory)?
                    .modes
            }
            None => {
                let m = *s.tricyclic().roots();
                Some((m, m))
            }
        };
        report.effective_modes = modes.map(|(start, end)| EffectiveModes {
            start: ModePair::of(&start),
            end: ModePair::of(&end),
        });
        report.amplitude_plane = Some(super::amplitude::AmplitudeReport::of(case, grid)?);
        Ok(report)
    }

    /// The `theory` command's report of `case` by `model` and `method`, and
    /// its xi on `grid`.
    pub(crate) fn with_history(
        case: &ValidCase,
        model: Model,
        method: Method,
        grid: &TimeGrid,
    ) -> Result<(Self, Vec<Complex64>), CaseError> {
        match model {
            Model::Vaughn1968 => {
                let solution = case
                    .solve(method)
                    .map_err(|reason| CaseError::Theory { reason })?;
                let mut xi = Vec::with_capacity(grid.len());
                solution.for_each_on_grid(grid, |_, z| xi.push(z));
                let c = case.theory().coefficients();
                Ok((Self::new(case, c, &solution, grid), xi))
            }
            Model::Extended => {
                let report = Self::extended(case, method, grid)?;
                let xi = tricyclic::budget::extended(case.theory(), grid, method, case.segments())
                    .map_err(|e| case.theory_error(e))?;
                Ok((report, xi))
            }
        }
    }

    /// The readable table that `theory` prints by default.
    pub(crate) fn table(&self) -> String {
        let mut s = String::new();
        let yes = |b: bool| if b { "yes" } else { "no" };
        let opt = |x: Option<f64>, prec: usize| text(x, |v| format!("{:.prec$}", Num(v)));
        let st = &self.stability;
        let d = &self.derivatives;
        // Writing to a String cannot fail.
        let _ = writeln!(s, "case        {}", Shown(&self.case));
        if !self.description.is_empty() {
            let _ = writeln!(s, "            {}", Shown(&self.description));
        }
        let _ = writeln!(s, "method      {}  {}", self.method, self.equations);
        let terms: Vec<&str> = self.terms.iter().map(|t| t.name()).collect();
        let _ = writeln!(
            s,
            "model       {}{}",
            self.model.name(),
            if terms.is_empty() {
                String::new()
            } else {
                format!("  (+{})", terms.join(", +"))
            }
        );
        let _ = writeln!(
            s,
            "derivatives M_alpha = {:.6}  M_qa = {:.6}  M_pb = {:.6}  M_delta = {:.6}",
            Num(d.m_alpha),
            Num(d.m_qa),
            Num(d.m_pb),
            Num(d.m_delta)
        );
        let _ = writeln!(s);
        let _ = writeln!(s, "mode              lambda (1/s)      w (rad/s)   damped");
        let _ = writeln!(
            s,
            "  nutation   m1  {:>12.6}  {:>13.6}   {}",
            Num(self.lambda1_per_s),
            Num(self.omega1_rad_s),
            yes(self.lambda1_per_s < 0.0)
        );
        let _ = writeln!(
            s,
            "  precession m2  {:>12.6}  {:>13.6}   {}",
            Num(self.lambda2_per_s),
            Num(self.omega2_rad_s),
            yes(self.lambda2_per_s < 0.0)
        );
        let _ = writeln!(
            s,
            "  trim       ip  {:>12.6}  {:>13.6}",
            Num(0.0),
            Num(self.p_rad_s)
        );
        if let Some(e) = &self.effective_modes {
            for (when, m) in [("at t = 0", &e.start), ("at the end", &e.end)] {
                let _ = writeln!(
                    s,
                    "  effective {when:<10}  m1 = {:.6} {:+.6}i   m2 = {:.6} {:+.6}i",
                    Num(m.lambda1_per_s),
                    Num(m.omega1_rad_s),
                    Num(m.lambda2_per_s),
                    Num(m.omega2_rad_s)
                );
            }
        }
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "arm         A (deg)      B (deg)    |K| (deg)  phase (deg)"
        );
        for (name, arm) in [
            ("K1", &self.arms.K1),
            ("K2", &self.arms.K2),
            ("K3", &self.arms.K3),
            ("K0", &self.arms.K0),
        ] {
            let _ = writeln!(
                s,
                "  {name}  {:>11.6}  {:>11.6}  {:>11.6}  {:>11.4}",
                Num(arm.a_deg),
                Num(arm.b_deg),
                Num(arm.magnitude_deg),
                Num(arm.phase_deg)
            );
        }
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "stability   S_g = {}  tau = {}  R^2 = {:.6} 1/s^2",
            opt(self.s_g, 6),
            opt(self.tau, 6),
            Num(self.r_squared_per_s2)
        );
        let _ = writeln!(
            s,
            "            statically stable: {}  gyroscopically stable: {}  dynamically stable: {}",
            yes(st.statically_stable),
            yes(st.gyroscopically_stable),
            yes(st.dynamically_stable)
        );
        let _ = writeln!(
            s,
            "resonance   p/w1 = {}  trim amplification |K3|/(static trim) = {}",
            opt(Some(st.resonance.p_over_omega1), 4),
            opt(Some(st.resonance.trim_amplification), 4)
        );
        let v = &st.validity;
        let sci = |x: f64| text(Some(x), |v| format!("{v:.3e}"));
        let _ = writeln!(
            s,
            "validity    lambda/w = {} (simplified arms)  [M_qa/2I]^2/R^2 = {} (92)  F^2/E^2 = {} (97)",
            sci(v.lambda_over_omega),
            sci(v.damping_in_radical),
            sci(v.binomial)
        );
        match self.amplitude_plane.as_ref() {
            Some(a) if a.flown.is_some() => {
                let _ = writeln!(s, "motion      {} (at zero amplitude)", self.classification);
                for line in a.lines() {
                    let _ = writeln!(s, "{line}");
                }
            }
            _ => {
                let _ = writeln!(s, "motion      {}", self.classification);
            }
        }
        s
    }
}

/// Writes a time history xi on `grid` as CSV: `t_s,alpha_deg,beta_deg,total_angle_deg`.
pub(crate) fn write_xi_csv(
    grid: &TimeGrid,
    xi: &[Complex64],
    out: impl Write,
) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(["t_s", "alpha_deg", "beta_deg", "total_angle_deg"])?;
    for (k, z) in xi.iter().enumerate() {
        w.serialize(
            [
                grid.time(k),
                z.im.to_degrees(),
                z.re.to_degrees(),
                z.norm().to_degrees(),
            ]
            .map(defined),
        )?;
    }
    w.flush()
}
