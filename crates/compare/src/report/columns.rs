//! The columns that `summary.csv` (one row per case) and a sweep's
//! `points.csv` (one row per point) share, as one typed list, and the one
//! way every output writes a number that may be undefined.
//!
//! # Undefined quantities
//!
//! A quantity that does not exist for a case (S_g when M_alpha = 0, rel_max
//! when the 6-DOF never leaves xi = 0, a method that has no solution, a
//! ratio whose denominator is 0) is written the same way everywhere: an
//! empty cell in CSV ([`cell`], [`defined`]), `null` in JSON (an `Option` or a non-finite
//! `f64`, which serde_json writes as `null`), and `n/a` in tables
//! ([`text`]). No output ever holds `NaN` or `inf`.

use super::comparison::{MethodError, Summary};
use super::metrics::ErrorMetrics;
use sixdof::StepStats;
use tricyclic::Method;

/// A number if it is finite: what a history CSV serializes (an undefined
/// number, `None`, is an empty field).
pub fn defined(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// A number as a CSV cell: its shortest round-trip decimal form, in
/// exponent form only when it would otherwise take more than about 40
/// digits (|x| < 1e-20 or >= 1e21), or empty when it is not finite.
pub fn cell(x: f64) -> String {
    let a = x.abs();
    if !x.is_finite() {
        String::new()
    } else if a != 0.0 && !(1e-20..1e21).contains(&a) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

/// An optional number as a CSV cell (empty for `None` or non-finite).
pub fn opt_cell(x: Option<f64>) -> String {
    x.map_or(String::new(), cell)
}

/// A number in a table, formatted by `f`, or `n/a` when undefined.
pub fn text(x: Option<f64>, f: impl Fn(f64) -> String) -> String {
    x.filter(|v| v.is_finite())
        .map_or_else(|| "n/a".to_owned(), f)
}

/// One error metric of a method ([`ErrorMetrics`]), in column order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    /// `rel_max`.
    RelMax,
    /// `max_abs_deg`.
    MaxAbsDeg,
    /// `rms_deg`.
    RmsDeg,
    /// `t_at_max_s`.
    TAtMaxS,
    /// `alpha_max_abs_deg`.
    AlphaMaxAbsDeg,
    /// `beta_max_abs_deg`.
    BetaMaxAbsDeg,
}

impl Metric {
    /// Every metric, in column order.
    pub const ALL: [Metric; 6] = [
        Metric::RelMax,
        Metric::MaxAbsDeg,
        Metric::RmsDeg,
        Metric::TAtMaxS,
        Metric::AlphaMaxAbsDeg,
        Metric::BetaMaxAbsDeg,
    ];

    /// The column suffix.
    pub fn name(self) -> &'static str {
        match self {
            Metric::RelMax => "rel_max",
            Metric::MaxAbsDeg => "max_abs_deg",
            Metric::RmsDeg => "rms_deg",
            Metric::TAtMaxS => "t_at_max_s",
            Metric::AlphaMaxAbsDeg => "alpha_max_abs_deg",
            Metric::BetaMaxAbsDeg => "beta_max_abs_deg",
        }
    }

    /// Its value in `e` (`None` where undefined).
    pub fn value(self, e: &ErrorMetrics) -> Option<f64> {
        match self {
            Metric::RelMax => e.rel_max,
            Metric::MaxAbsDeg => Some(e.max_abs_deg),
            Metric::RmsDeg => Some(e.rms_deg),
            Metric::TAtMaxS => Some(e.t_at_max_s),
            Metric::AlphaMaxAbsDeg => Some(e.alpha_max_abs_deg),
            Metric::BetaMaxAbsDeg => Some(e.beta_max_abs_deg),
        }
    }
}

/// The column of metric `x` of method `m`: `M_x`, with `-` in M written `_`.
pub fn method_column(m: Method, x: Metric) -> String {
    format!("{}_{}", m.name().replace('-', "_"), x.name())
}

/// One validity indicator of the theory (docs/model.md §6), in column order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Indicator {
    /// `s_g`: the gyroscopic stability factor S (102).
    SG,
    /// `tau` (103).
    Tau,
    /// `s_d`: McCoy's dynamic stability factor (docs/model.md §6).
    SD,
    /// `lambda_over_omega`: what the simplified arms drop.
    LambdaOverOmega,
    /// `damping_in_radical`: [M_qa/2I]^2/R^2, what Vaughn drops under the radical (92).
    DampingInRadical,
    /// `binomial`: F^2/E^2, the first term dropped from the binomial expansion (97).
    Binomial,
    /// `p_over_omega1`: the distance from roll resonance.
    POverOmega1,
    /// `trim_amplification`: |K3| over the static trim.
    TrimAmplification,
}

impl Indicator {
    /// Every indicator, in column order.
    pub const ALL: [Indicator; 8] = [
        Indicator::SG,
        Indicator::Tau,
        Indicator::SD,
        Indicator::LambdaOverOmega,
        Indicator::DampingInRadical,
        Indicator::Binomial,
        Indicator::POverOmega1,
        Indicator::TrimAmplification,
    ];

    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            Indicator::SG => "s_g",
            Indicator::Tau => "tau",
            Indicator::SD => "s_d",
            Indicator::LambdaOverOmega => "lambda_over_omega",
            Indicator::DampingInRadical => "damping_in_radical",
            Indicator::Binomial => "binomial",
            Indicator::POverOmega1 => "p_over_omega1",
            Indicator::TrimAmplification => "trim_amplification",
        }
    }

    /// Its value for a compared case (`None` where undefined).
    pub fn value(self, s: &Summary) -> Option<f64> {
        let st = &s.theory.stability;
        let v = &st.validity;
        let x = match self {
            Indicator::SG => return s.theory.s_g,
            Indicator::Tau => return s.theory.tau,
            Indicator::SD => return st.s_d,
            Indicator::LambdaOverOmega => v.lambda_over_omega,
            Indicator::DampingInRadical => v.damping_in_radical,
            Indicator::Binomial => v.binomial,
            Indicator::POverOmega1 => st.resonance.p_over_omega1,
            Indicator::TrimAmplification => st.resonance.trim_amplification,
        };
        Some(x)
    }
}

/// The 6-DOF's step statistics, in column order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepColumn {
    /// `rhs_evals`.
    RhsEvals,
    /// `accepted_steps`.
    AcceptedSteps,
    /// `rejected_steps`.
    RejectedSteps,
}

impl StepColumn {
    /// Every statistic, in column order.
    pub const ALL: [StepColumn; 3] = [
        StepColumn::RhsEvals,
        StepColumn::AcceptedSteps,
        StepColumn::RejectedSteps,
    ];

    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            StepColumn::RhsEvals => "rhs_evals",
            StepColumn::AcceptedSteps => "accepted_steps",
            StepColumn::RejectedSteps => "rejected_steps",
        }
    }

    /// Its value.
    pub fn value(self, s: &StepStats) -> u64 {
        match self {
            StepColumn::RhsEvals => s.rhs_evals,
            StepColumn::AcceptedSteps => s.accepted_steps,
            StepColumn::RejectedSteps => s.rejected_steps,
        }
    }
}

/// The per-method metric columns: `M_metric` for each method M, in
/// [`Method::ALL`] order and [`Metric::ALL`] order within a method.
pub fn method_columns() -> Vec<String> {
    Method::ALL
        .iter()
        .flat_map(|&m| Metric::ALL.iter().map(move |&x| method_column(m, x)))
        .collect()
}

/// The [`method_columns`] of a compared case: empty where a method does not
/// apply or a metric is undefined.
pub fn method_fields(s: &Summary) -> Vec<String> {
    let mut r = Vec::with_capacity(Method::ALL.len() * Metric::ALL.len());
    for m in Method::ALL {
        match s.error_by_method.get(&m) {
            Some(MethodError::Metrics(e)) => {
                r.extend(Metric::ALL.iter().map(|x| opt_cell(x.value(e))));
            }
            _ => r.extend(std::iter::repeat_n(String::new(), Metric::ALL.len())),
        }
    }
    r
}

/// The extended theory's columns: `extended_<metric>` for every metric,
/// then `budget_<step>_rel_max` for every step of the error budget.
pub fn extended_columns() -> Vec<String> {
    let mut c: Vec<String> = Metric::ALL
        .iter()
        .map(|x| format!("extended_{}", x.name()))
        .collect();
    c.extend(
        super::extended::Step::ALL
            .iter()
            .map(|s| format!("budget_{}_rel_max", s.name())),
    );
    c
}

/// The [`extended_columns`] of a compared case (empty where undefined).
pub fn extended_fields(s: &Summary) -> Vec<String> {
    let mut r: Vec<String> = match &s.error_extended {
        MethodError::Metrics(e) => Metric::ALL.iter().map(|x| opt_cell(x.value(e))).collect(),
        MethodError::NotApplicable { .. } => vec![String::new(); Metric::ALL.len()],
    };
    r.extend(s.error_budget.iter().map(|b| opt_cell(b.rel_max)));
    r
}

/// A coefficient of the fit of the 6-DOF's history (docs/model.md §19), in
/// column order: each value, then its relative difference from the case's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitColumn {
    /// `fit_cm_alpha`.
    CmAlpha,
    /// `fit_cm_alpha_rel`: fitted / case - 1.
    CmAlphaRel,
    /// `fit_cm_q_plus_alphadot`.
    CmQPlusAlphadot,
    /// `fit_cm_q_plus_alphadot_rel`.
    CmQPlusAlphadotRel,
    /// `fit_cm_pbeta`.
    CmPbeta,
    /// `fit_cm_pbeta_rel` (empty when the case's is 0).
    CmPbetaRel,
    /// `fit_residual_rms_deg`.
    ResidualRmsDeg,
}

impl FitColumn {
    /// Every column, in order.
    pub const ALL: [FitColumn; 7] = [
        FitColumn::CmAlpha,
        FitColumn::CmAlphaRel,
        FitColumn::CmQPlusAlphadot,
        FitColumn::CmQPlusAlphadotRel,
        FitColumn::CmPbeta,
        FitColumn::CmPbetaRel,
        FitColumn::ResidualRmsDeg,
    ];

    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            FitColumn::CmAlpha => "fit_cm_alpha",
            FitColumn::CmAlphaRel => "fit_cm_alpha_rel",
            FitColumn::CmQPlusAlphadot => "fit_cm_q_plus_alphadot",
            FitColumn::CmQPlusAlphadotRel => "fit_cm_q_plus_alphadot_rel",
            FitColumn::CmPbeta => "fit_cm_pbeta",
            FitColumn::CmPbetaRel => "fit_cm_pbeta_rel",
            FitColumn::ResidualRmsDeg => "fit_residual_rms_deg",
        }
    }

    /// Its value in a fit report (`None` where undefined).
    pub fn value(self, f: &super::fit::FitReport) -> Option<f64> {
        let c = &f.coefficients;
        match self {
            FitColumn::CmAlpha => c.cm_alpha.map(|v| v.value),
            FitColumn::CmAlphaRel => c.cm_alpha.and_then(|v| v.relative_difference()),
            FitColumn::CmQPlusAlphadot => c.cm_q_plus_alphadot.map(|v| v.value),
            FitColumn::CmQPlusAlphadotRel => {
                c.cm_q_plus_alphadot.and_then(|v| v.relative_difference())
            }
            FitColumn::CmPbeta => c.cm_pbeta.map(|v| v.value),
            FitColumn::CmPbetaRel => c.cm_pbeta.and_then(|v| v.relative_difference()),
            FitColumn::ResidualRmsDeg => Some(f.residual_rms_deg),
        }
    }
}

/// The [`FitColumn`]s of a compared case (empty where the fit failed or a
/// value is undefined).
pub fn fit_fields(s: &Summary) -> Vec<String> {
    match &s.fit {
        super::comparison::FitOutcome::Fitted(f) => FitColumn::ALL
            .iter()
            .map(|c| opt_cell(c.value(f)))
            .collect(),
        super::comparison::FitOutcome::Failed { .. } => vec![String::new(); FitColumn::ALL.len()],
    }
}

/// The validity indicators of a compared case, in [`Indicator::ALL`] order.
pub fn validity_fields(s: &Summary) -> [String; 8] {
    Indicator::ALL.map(|i| opt_cell(i.value(s)))
}

/// The step statistics of a compared case, in [`StepColumn::ALL`] order.
pub fn step_fields(s: &StepStats) -> [String; 3] {
    StepColumn::ALL.map(|c| c.value(s).to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_name_lists_follow_the_enums() {
        // The names are part of the file formats.
        assert_eq!(
            Indicator::ALL.map(Indicator::name),
            [
                "s_g",
                "tau",
                "s_d",
                "lambda_over_omega",
                "damping_in_radical",
                "binomial",
                "p_over_omega1",
                "trim_amplification",
            ]
        );
        assert_eq!(
            Metric::ALL.map(Metric::name),
            [
                "rel_max",
                "max_abs_deg",
                "rms_deg",
                "t_at_max_s",
                "alpha_max_abs_deg",
                "beta_max_abs_deg",
            ]
        );
        assert_eq!(method_columns()[0], "exact_rel_max");
        assert_eq!(method_columns().len(), 24);
    }

    #[test]
    fn undefined_numbers_are_empty_cells_and_n_a() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(cell(x), "");
            assert_eq!(text(Some(x), |v| v.to_string()), "n/a");
        }
        assert_eq!(opt_cell(None), "");
        assert_eq!(cell(0.25), "0.25");
        assert_eq!(cell(1e308), "1e308");
        assert_eq!(cell(5e-324), "5e-324");
        assert_eq!(
            cell(3.1878858520681483e-17),
            "0.000000000000000031878858520681483"
        );
    }
}
