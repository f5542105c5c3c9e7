//! The tricyclic motion fitted to an angle history, and the coefficients it
//! implies beside the case's (docs/model.md §19): what `fit` prints and
//! writes, and the `fit` of every compared case in summary.json.
//!
//! # JSON (`fit --json`, `fit.json`, the `fit` key of summary.json)
//!
//! | key | meaning |
//! |---|---|
//! | `case`, `history`, `model` | the case, the history fitted (a file, or `6-DOF`), the model inverted (`vaughn1968` or `extended`) |
//! | `points`, `angles` | points fitted and the angles they hold (two per complete point) |
//! | `t_start_s`, `t_end_s`, `epoch_s` | the span fitted; the arms are those at the epoch, its first time |
//! | `spin` | `value_rad_s`, `se`, `fitted` (`--fit-spin`) |
//! | `modes` | `nutation`, `precession`: each `lambda_per_s`, `omega_rad_s` and their `_se` |
//! | `arms` | `K1`, `K2`, `K3`, `K0` (null when left out): each `a_deg` (alpha part), `b_deg` (beta part), `magnitude_deg`, `phase_deg` and their `_se` |
//! | `coefficients` | `cm_alpha`, `cm_q_plus_alphadot`, `cm_pbeta`, `cm_delta_times_delta`, `phi_delta_deg`, `path_turn_rad_s`: each `{value, se, case}` (null where the fit does not determine it) |
//! | `gyroscopic_check` | `fitted` = Im (m1 + m2), its `se`, and the `case`'s p Ix / I (rad/s) |
//! | `residual_rms_deg`, `noise_deg` | the fit's residual and the data's noise level (docs/model.md §19) |
//! | `condition_number` | of the column-scaled Jacobian (null: singular) |
//! | `iterations`, `start` | Levenberg-Marquardt iterations; `case` or `data` (the frequency estimate) |
//! | `warnings` | short history, correlated parameters, a failed gyroscopic check |
//!
//! A standard error that is undefined is null. `fit --json` and `fit.json`
//! also hold `ok` and `failure` ([`FitVerdict`]): a fit whose own checks fail
//! ([`FitReport::failure`]) is reported as failed, and `fit` exits 1; the
//! harness's fit of every compared case (summary.json) keeps its warnings.
//!
//! # Text (`fit`'s table, `table.rs`)
//!
//! The case, the history and the span fitted; the residual, the noise, the
//! condition number and the iterations; each mode's root, each arm, each
//! coefficient beside the case's, the gyroscopic check and the warnings.
//!
//! # CSV (`fit.csv`)
//!
//! `t_s,alpha_deg,beta_deg,alpha_fit_deg,beta_fit_deg,alpha_residual_deg,beta_residual_deg`
//! on the history's own times: data, fit, data - fit (empty where the data
//! has no angle).

use super::cells::{cell, opt_cell, real};
use super::theory::ArmReport;
use case::ValidCase;
use flight::Num;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;
use tricyclic::budget::Model;
use tricyclic::fit::{Fit, FitError, FitOptions, Observation, Parameter, Start, fit_from};
use tricyclic::identify::{Estimate, Scales, identify};
use tricyclic::{FlightCondition, Roots};

mod table;

/// Above this size a correlation of two fitted parameters is warned of.
pub(crate) const CORRELATION_WARNING: f64 = 0.99;

/// One mode's fitted root.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct ModeReport {
    /// lambda (1/s).
    #[serde(deserialize_with = "real")]
    pub(crate) lambda_per_s: f64,
    /// Its standard error.
    pub(crate) lambda_per_s_se: Option<f64>,
    /// omega (rad/s).
    #[serde(deserialize_with = "real")]
    pub(crate) omega_rad_s: f64,
    /// Its standard error.
    pub(crate) omega_rad_s_se: Option<f64>,
}

/// The two modes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct Modes {
    /// m1, the faster.
    pub(crate) nutation: ModeReport,
    /// m2.
    pub(crate) precession: ModeReport,
}

/// A fitted coefficient beside the case's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FittedCoefficient {
    /// The fitted value.
    #[serde(deserialize_with = "real")]
    pub value: f64,
    /// Its standard error.
    pub se: Option<f64>,
    /// The case's value (at launch).
    pub case: Option<f64>,
}

impl FittedCoefficient {
    /// The coefficient, or `None` when its value is not finite (a
    /// degenerate fit).
    fn new(e: Estimate, case: Option<f64>) -> Option<Self> {
        e.value.is_finite().then(|| Self {
            value: e.value,
            se: e.se.filter(|v| v.is_finite()),
            case: case.filter(|v| v.is_finite()),
        })
    }

    /// value / case - 1 (`None` when the case's value is 0 or missing).
    pub fn relative_difference(&self) -> Option<f64> {
        let c = self.case?;
        (c != 0.0)
            .then(|| self.value / c - 1.0)
            .filter(|v| v.is_finite())
    }
}

/// The coefficients of the fit (each null where the fit does not
/// determine it, or where it is degenerate).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FittedCoefficients {
    pub cm_alpha: Option<FittedCoefficient>,
    /// Cm_q + Cm_alphadot.
    pub cm_q_plus_alphadot: Option<FittedCoefficient>,
    /// Cm_pbeta (null with p = 0).
    pub cm_pbeta: Option<FittedCoefficient>,
    /// |Cm_delta delta| (null without the trim arm).
    pub(crate) cm_delta_times_delta: Option<FittedCoefficient>,
    /// phi_delta (deg).
    pub(crate) phi_delta_deg: Option<FittedCoefficient>,
    /// G (rad/s), the turn of the path (null without the repose arm).
    pub(crate) path_turn_rad_s: Option<FittedCoefficient>,
}

impl FittedCoefficients {
    /// Every coefficient with its key in summary.json and fit.json, in the
    /// order of the keys' names.
    pub(crate) fn by_name(&self) -> [(&'static str, Option<FittedCoefficient>); 6] {
        [
            ("cm_alpha", self.cm_alpha),
            ("cm_delta_times_delta", self.cm_delta_times_delta),
            ("cm_pbeta", self.cm_pbeta),
            ("cm_q_plus_alphadot", self.cm_q_plus_alphadot),
            ("path_turn_rad_s", self.path_turn_rad_s),
            ("phi_delta_deg", self.phi_delta_deg),
        ]
    }
}

/// Im (m1 + m2) beside the case's p Ix / I.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GyroscopicCheck {
    /// Im (m1 + m2) (rad/s).
    #[serde(deserialize_with = "real")]
    pub fitted: f64,
    /// Its standard error.
    pub(crate) se: Option<f64>,
    /// p Ix / I of the case (rad/s).
    #[serde(deserialize_with = "real")]
    pub case: f64,
}

/// The spin of the fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct Spin {
    /// p (rad/s).
    #[serde(deserialize_with = "real")]
    pub(crate) value_rad_s: f64,
    /// Its standard error (0 when held).
    pub(crate) se: Option<f64>,
    /// Whether it was fitted.
    pub(crate) fitted: bool,
}

/// Everything `fit` reports (module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// Case name.
    pub(crate) case: String,
    /// The history fitted.
    pub(crate) history: String,
    /// The model inverted.
    #[serde(deserialize_with = "super::foreign::model")]
    pub(crate) model: Model,
    /// Points fitted.
    pub(crate) points: usize,
    /// Angles fitted.
    pub(crate) angles: usize,
    /// First time (s).
    #[serde(deserialize_with = "real")]
    pub(crate) t_start_s: f64,
    /// Last time (s).
    #[serde(deserialize_with = "real")]
    pub(crate) t_end_s: f64,
    /// The arms' epoch (s).
    #[serde(deserialize_with = "real")]
    pub(crate) epoch_s: f64,
    pub(crate) spin: Spin,
    pub(crate) modes: Modes,
    /// The arms, keyed `K1`, `K2`, `K3`, `K0`.
    pub(crate) arms: BTreeMap<String, Option<ArmReport>>,
    pub coefficients: FittedCoefficients,
    /// Im (m1 + m2) against p Ix / I.
    pub gyroscopic_check: GyroscopicCheck,
    /// RMS of |xi_data - xi_fit| (deg).
    #[serde(deserialize_with = "real")]
    pub residual_rms_deg: f64,
    /// The data's noise per angle (deg).
    pub(crate) noise_deg: Option<f64>,
    /// Condition number of the column-scaled Jacobian.
    pub(crate) condition_number: Option<f64>,
    pub iterations: usize,
    /// `case` or `data`.
    pub(crate) start: String,
    /// What the reader should know.
    pub warnings: Vec<String>,
}

/// A fit of a history: what is reported of it, and the fitted motion
/// itself, which fit.csv and fit.svg draw on.
#[derive(Debug, Clone, PartialEq)]
pub struct Fitted {
    /// The report (`fit --json`).
    pub report: FitReport,
    /// The fitted motion.
    pub(crate) fit: Fit,
}

impl Fitted {
    /// The fitted motion.
    pub(crate) fn fit(&self) -> &Fit {
        &self.fit
    }
}

/// Why a history could not be fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{history}: {reason}")]
pub struct FitFailure {
    /// The history (a file, or `6-DOF`).
    pub(crate) history: String,
    /// Why.
    pub(crate) reason: FitError,
}

/// The fit of a compared case's truth, or why it failed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum FitOutcome {
    /// The fit.
    Fitted(Box<FitReport>),
    /// Why there is none.
    Failed {
        /// Why.
        error: String,
    },
}

/// The case's roots as the fit's start: those of the model's (76) at launch
/// (`None` when they are not finite).
pub(crate) fn start(case: &ValidCase, model: Model) -> Option<(Complex64, Complex64)> {
    let t = case.theory();
    let modified;
    let c = match model {
        Model::Vaughn1968 => t.coefficients(),
        Model::Extended => {
            modified = t.path_turn().coefficients(t.coefficients()).ok()?;
            &modified
        }
    };
    let r = Roots::exact(c);
    let ok = |z: Complex64| z.re.is_finite() && z.im.is_finite();
    (ok(r.m1) && ok(r.m2)).then_some((r.m1, r.m2))
}

/// Fits `obs` (named `history` in messages) with the case's spin and
/// inverts the `model` at the case's launch condition.
pub fn fit_case(
    case: &ValidCase,
    history: &str,
    obs: &[Observation],
    model: Model,
    options: FitOptions,
) -> Result<Fitted, FitFailure> {
    let failure = |reason| FitFailure {
        history: history.to_owned(),
        reason,
    };
    let t = case.theory();
    let p = t.spin_rad_s();
    let fit = fit_from(obs, p, start(case, model), options).map_err(failure)?;
    let body = t.airframe().symmetric_body();
    let i = body.i;
    let q = t.flight().launch_dynamic_pressure();
    let speed = t.flight().launch.speed;
    let turn = t.path_turn();
    let lift = match model {
        Model::Vaughn1968 => 0.0,
        Model::Extended => turn.lift_per_s,
    };
    let scales = Scales {
        body,
        flight: FlightCondition {
            dynamic_pressure: q,
            speed,
            spin_rad_s: p,
        },
        lift_per_s: lift,
    };
    let id = identify(&fit, &scales);
    // The case's values at launch, as the theory reads them.
    let c = Some(t.coefficients());
    let (qsd, rate) = {
        let (s, d) = (body.reference_area, body.reference_length);
        (q * s * d, q * s * d * d / (2.0 * speed))
    };
    let d = c.map(|c| *c.derivatives());
    let trim_moment = c.map(|c| Complex64::new(0.0, -i) * c.n3() / qsd);
    let deg = |e: Estimate| Estimate {
        value: e.value.to_degrees(),
        se: e.se.map(f64::to_degrees),
    };
    let coefficients = FittedCoefficients {
        cm_alpha: FittedCoefficient::new(id.cm_alpha, d.map(|d| d.m_alpha / qsd)),
        cm_q_plus_alphadot: FittedCoefficient::new(id.cm_q_plus_alphadot, d.map(|d| d.m_qa / rate)),
        cm_pbeta: id
            .cm_pbeta
            .and_then(|e| FittedCoefficient::new(e, d.map(|d| d.m_pb / rate))),
        cm_delta_times_delta: id
            .cm_delta_times_delta
            .and_then(|e| FittedCoefficient::new(e, trim_moment.map(Complex64::norm))),
        phi_delta_deg: id.phi_delta_rad.and_then(|e| {
            FittedCoefficient::new(
                deg(e),
                trim_moment
                    .filter(|m| m.norm() > 0.0)
                    .map(|m| m.arg().to_degrees()),
            )
        }),
        path_turn_rad_s: id
            .path_turn_rad_s
            .and_then(|e| FittedCoefficient::new(e, Some(turn.gravity_rad_s))),
    };
    let gyroscopic_check = GyroscopicCheck {
        fitted: id.gyroscopic.value,
        se: id.gyroscopic.se,
        case: p * body.ix / i,
    };
    let mode = |lambda: Parameter, omega: Parameter, m: Complex64| ModeReport {
        lambda_per_s: m.re,
        lambda_per_s_se: fit.se(lambda),
        omega_rad_s: m.im,
        omega_rad_s_se: fit.se(omega),
    };
    let modes = Modes {
        nutation: mode(Parameter::Lambda1, Parameter::Omega1, fit.m1),
        precession: mode(Parameter::Lambda2, Parameter::Omega2, fit.m2),
    };
    let arm = |n: usize| -> Option<ArmReport> {
        let (re, im) = (5 + 2 * n, 6 + 2 * n);
        if !fit.free[re] {
            return None;
        }
        let k = fit.arms[n];
        let se = |f: &dyn Fn(Complex64) -> f64| {
            fit.propagate(|x| f(Complex64::new(x[re], x[im])))
                .map(f64::to_degrees)
        };
        Some(ArmReport {
            a_deg_se: Some(se(&|z| z.im)),
            b_deg_se: Some(se(&|z| z.re)),
            magnitude_deg_se: Some(se(&|z| z.norm())),
            phase_deg_se: Some(se(&|z| z.im.atan2(z.re))),
            ..ArmReport::new(k)
        })
    };
    let arms = BTreeMap::from([
        ("K1".to_owned(), arm(0)),
        ("K2".to_owned(), arm(1)),
        ("K3".to_owned(), arm(2)),
        ("K0".to_owned(), arm(3)),
    ]);
    let (t_start, t_end) = (
        obs.first().map_or(0.0, |o| o.t_s),
        obs.last().map_or(0.0, |o| o.t_s),
    );
    let warnings = warnings(&fit, t_end - t_start, &gyroscopic_check);
    let report = FitReport {
        case: case.name().to_owned(),
        history: history.to_owned(),
        model,
        points: fit.points,
        angles: fit.angles,
        t_start_s: t_start,
        t_end_s: t_end,
        epoch_s: fit.epoch_s,
        spin: Spin {
            value_rad_s: fit.p_rad_s,
            se: fit.se(Parameter::Spin),
            fitted: fit.free[Parameter::Spin.index()],
        },
        modes,
        arms,
        coefficients,
        gyroscopic_check,
        residual_rms_deg: fit.residual_rms.to_degrees(),
        noise_deg: tricyclic::fit::noise_level(obs).map(f64::to_degrees),
        condition_number: fit.condition_number,
        iterations: fit.iterations,
        start: match fit.start {
            Start::Given => "case",
            Start::Data => "data",
        }
        .to_owned(),
        warnings,
    };
    Ok(Fitted { report, fit })
}

/// Above this many times the data's noise, a fit's residual says the
/// tricyclic motion does not represent the history.
pub(crate) const RESIDUAL_OVER_NOISE: f64 = 3.0;

impl GyroscopicCheck {
    /// Whether Im (m1 + m2) differs from p Ix / I by more than three of its
    /// standard errors and 1 % of p Ix / I: the history's two modes are not
    /// those of one linear body of the case's spin and inertias.
    pub(crate) fn fails(&self) -> bool {
        self.se.is_some_and(|se| {
            (self.fitted - self.case).abs() > (3.0 * se).max(0.01 * self.case.abs())
        })
    }
}

/// A fit as `fit` reports it: the fit itself and whether it passed its own
/// checks ([`FitReport::failure`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitVerdict<'a> {
    /// Whether the fit passed its checks.
    pub ok: bool,
    /// Why not (null when it did).
    pub failure: Option<String>,
    #[serde(flatten)]
    pub report: &'a FitReport,
}

impl<'a> FitVerdict<'a> {
    /// The outcome of `report`.
    pub fn of(report: &'a FitReport) -> Self {
        let failure = report.failure();
        Self {
            ok: failure.is_none(),
            failure,
            report,
        }
    }
}

impl FitReport {
    /// Why the fit is not to be believed, by its own checks, or `None`:
    /// the gyroscopic check fails (the modes are not those of one linear
    /// body with the case's spin and inertias, so the coefficients they
    /// imply are not the history's), or the residual is more than
    /// 3 times the data's noise (the tricyclic
    /// motion does not represent the history: a limit cycle, a motion
    /// whose coefficients change along it).
    pub fn failure(&self) -> Option<String> {
        let mut why = Vec::new();
        let g = &self.gyroscopic_check;
        if g.fails() {
            why.push(format!(
                "the gyroscopic check fails: Im(m1 + m2) = {:.6} rad/s is not the case's p Ix/I = {:.6} rad/s ({:.1}% off), so the modes are not those of one linear body with the case's spin and inertias and the coefficients they imply are not the history's",
                Num(g.fitted),
                Num(g.case),
                Num(100.0 * (g.fitted / g.case - 1.0))
            ));
        }
        if let Some(noise) = self.noise_deg.filter(|n| *n > 0.0)
            && self.residual_rms_deg > RESIDUAL_OVER_NOISE * noise
        {
            why.push(format!(
                "the residual ({:.6} deg rms) is {:.1} times the data's noise ({:.6} deg): the tricyclic motion does not represent this history (a limit cycle, or coefficients that change along it)",
                Num(self.residual_rms_deg),
                Num(self.residual_rms_deg / noise),
                Num(noise)
            ));
        }
        (!why.is_empty()).then(|| why.join("; and "))
    }
}

/// The warnings of a fit over `span` seconds.
fn warnings(fit: &Fit, span: f64, gyro: &GyroscopicCheck) -> Vec<String> {
    let mut out = Vec::new();
    let slow = fit.m1.im.abs().min(fit.m2.im.abs());
    if slow > 0.0 {
        let period = 2.0 * std::f64::consts::PI / slow;
        if span < period {
            out.push(format!(
                "the history ({:.4} s) is shorter than one period of the slower mode ({:.4} s): its frequency and damping are poorly determined",
                Num(span),
                Num(period)
            ));
        }
    }
    if fit.covariance.is_none() {
        out.push("the fit's Jacobian is singular: the standard errors are undefined".to_owned());
    }
    for (a, b, r) in fit.correlated(CORRELATION_WARNING) {
        out.push(format!(
            "{} and {} are correlated by {:.4}: the history does not tell them apart well",
            a.name(),
            b.name(),
            Num(r)
        ));
    }
    if gyro.fails() {
        out.push(format!(
            "Im(m1 + m2) = {:.6} rad/s is not the case's p Ix/I = {:.6} rad/s: the spin or the inertias of the case are not those of the history, or the motion is not linear (at large amplitude the two modes feel different static moments)",
            Num(gyro.fitted),
            Num(gyro.case)
        ));
    }
    if fit.start == Start::Data {
        out.push(
            "the case's roots did not fit the history; the fit started from the data's own frequencies"
                .to_owned(),
        );
    }
    out
}

impl Fitted {
    /// Writes `fit.csv` for the history `obs` (module docs).
    pub(crate) fn write_csv(&self, obs: &[Observation], out: impl Write) -> std::io::Result<()> {
        let mut w = csv::Writer::from_writer(out);
        w.write_record([
            "t_s",
            "alpha_deg",
            "beta_deg",
            "alpha_fit_deg",
            "beta_fit_deg",
            "alpha_residual_deg",
            "beta_residual_deg",
        ])?;
        for o in obs {
            let z = self.fit.xi(o.t_s);
            let (a, b) = (z.im.to_degrees(), z.re.to_degrees());
            let alpha = o.alpha_rad.map(f64::to_degrees);
            let beta = o.beta_rad.map(f64::to_degrees);
            w.write_record([
                cell(o.t_s),
                opt_cell(alpha),
                opt_cell(beta),
                cell(a),
                cell(b),
                opt_cell(alpha.map(|v| v - a)),
                opt_cell(beta.map(|v| v - b)),
            ])?;
        }
        w.flush()
    }
}

/// The options the harness fits a compared case's 6-DOF history with: the
/// trim arm when the case has a trim and a spin (with p = 0 it would be
/// the constant arm), the repose arm when gravity turns the path; the spin
/// held.
pub(crate) fn harness_options(case: &ValidCase, has_trim: bool) -> FitOptions {
    let t = case.theory();
    FitOptions {
        terms: tricyclic::fit::FitTerms {
            trim: has_trim && t.spin_rad_s() != 0.0,
            repose: t.path_turn().gravity_rad_s != 0.0,
        },
        fit_spin: false,
    }
}
