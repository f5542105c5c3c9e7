//! The columns that `summary.csv` (one row per case) and a sweep's
//! `points.csv` (one row per point) share, as typed [`Group`]s: each file
//! lists its groups once, and its header and its rows are both built from
//! that list. Every number is written by [`super::cells`].

use super::cells::opt_cell;
use super::fit::{FitOutcome, FitReport};
use super::metrics::{ErrorMetrics, MethodError};
use super::summary::CaseSummary;
use sixdof::StepStats;
use tricyclic::Method;
use tricyclic::budget::Step;

/// One error metric of a method ([`ErrorMetrics`]), in column order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Metric {
    RelMax,
    MaxAbsDeg,
    RmsDeg,
    /// `t_at_max_s`.
    TAtMaxS,
    AlphaMaxAbsDeg,
    BetaMaxAbsDeg,
    /// `rel_envelope_max`: the total angle's error alone.
    RelEnvelopeMax,
    /// `omega1_rel_error`: the nutation's frequency error.
    Omega1RelError,
    /// `omega2_rel_error`: the precession's frequency error.
    Omega2RelError,
}

impl Metric {
    /// Every metric, in column order.
    pub(crate) const ALL: [Metric; 9] = [
        Metric::RelMax,
        Metric::MaxAbsDeg,
        Metric::RmsDeg,
        Metric::TAtMaxS,
        Metric::AlphaMaxAbsDeg,
        Metric::BetaMaxAbsDeg,
        Metric::RelEnvelopeMax,
        Metric::Omega1RelError,
        Metric::Omega2RelError,
    ];

    /// The column suffix.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Metric::RelMax => "rel_max",
            Metric::MaxAbsDeg => "max_abs_deg",
            Metric::RmsDeg => "rms_deg",
            Metric::TAtMaxS => "t_at_max_s",
            Metric::AlphaMaxAbsDeg => "alpha_max_abs_deg",
            Metric::BetaMaxAbsDeg => "beta_max_abs_deg",
            Metric::RelEnvelopeMax => "rel_envelope_max",
            Metric::Omega1RelError => "omega1_rel_error",
            Metric::Omega2RelError => "omega2_rel_error",
        }
    }

    /// Its value in `e` (`None` where undefined).
    pub(crate) fn value(self, e: &ErrorMetrics) -> Option<f64> {
        match self {
            Metric::RelMax => e.rel_max,
            Metric::MaxAbsDeg => Some(e.max_abs_deg),
            Metric::RmsDeg => Some(e.rms_deg),
            Metric::TAtMaxS => Some(e.t_at_max_s),
            Metric::AlphaMaxAbsDeg => Some(e.alpha_max_abs_deg),
            Metric::BetaMaxAbsDeg => Some(e.beta_max_abs_deg),
            Metric::RelEnvelopeMax => e.rel_envelope_max,
            Metric::Omega1RelError => e.omega1_rel_error,
            Metric::Omega2RelError => e.omega2_rel_error,
        }
    }
}

/// A method's name in column names: its name with `-` written `_`
/// (`vaughn_full`).
pub(crate) fn method_stem(m: Method) -> &'static str {
    match m {
        Method::Exact => "exact",
        Method::VaughnFull => "vaughn_full",
        Method::VaughnSimplified => "vaughn_simplified",
        Method::Epicyclic => "epicyclic",
    }
}

/// The column of metric `x` of method `m`: `M_x`, M its [`method_stem`].
pub(crate) fn method_column(m: Method, x: Metric) -> String {
    format!("{}_{}", method_stem(m), x.name())
}

/// One validity indicator of the theory (docs/model.md §6), in column order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Indicator {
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
    pub(crate) const ALL: [Indicator; 8] = [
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
    pub(crate) fn name(self) -> &'static str {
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
    pub(crate) fn value(self, s: &CaseSummary) -> Option<f64> {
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
pub(crate) enum StepColumn {
    RhsEvals,
    AcceptedSteps,
    RejectedSteps,
}

impl StepColumn {
    /// Every statistic, in column order.
    pub(crate) const ALL: [StepColumn; 3] = [
        StepColumn::RhsEvals,
        StepColumn::AcceptedSteps,
        StepColumn::RejectedSteps,
    ];

    /// The column name.
    pub(crate) fn name(self) -> &'static str {
        match self {
            StepColumn::RhsEvals => "rhs_evals",
            StepColumn::AcceptedSteps => "accepted_steps",
            StepColumn::RejectedSteps => "rejected_steps",
        }
    }

    pub(crate) fn value(self, s: &StepStats) -> u64 {
        match self {
            StepColumn::RhsEvals => s.rhs_evals,
            StepColumn::AcceptedSteps => s.accepted_steps,
            StepColumn::RejectedSteps => s.rejected_steps,
        }
    }
}

/// A coefficient of the fit of the 6-DOF's history (docs/model.md §19), in
/// column order: each value, then its relative difference from the case's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FitColumn {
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
    pub(crate) const ALL: [FitColumn; 7] = [
        FitColumn::CmAlpha,
        FitColumn::CmAlphaRel,
        FitColumn::CmQPlusAlphadot,
        FitColumn::CmQPlusAlphadotRel,
        FitColumn::CmPbeta,
        FitColumn::CmPbetaRel,
        FitColumn::ResidualRmsDeg,
    ];

    /// The column name.
    pub(crate) fn name(self) -> &'static str {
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
    pub(crate) fn value(self, f: &FitReport) -> Option<f64> {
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

/// A group of columns (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Group {
    /// The validity indicators, [`Indicator::ALL`].
    Indicators,
    /// The 6-DOF's step statistics, [`StepColumn::ALL`].
    Steps,
    /// `M_metric` for each method M in [`Method::ALL`] order and each
    /// metric in [`Metric::ALL`] order within a method (empty where the
    /// method does not apply or the metric is undefined).
    Methods,
    /// `extended_<metric>` for every metric, then `budget_<step>_rel_max`
    /// for every step of the error budget.
    Extended,
    /// The fit's coefficients, [`FitColumn::ALL`] (empty where the fit
    /// failed or was not run).
    Fit,
    /// `limit_cycle_deg`, the theory's stable limit cycle (docs/model.md
    /// §23), and `settled_yaw_6dof_deg`, the 6-DOF's total angle over the
    /// last tenth of the run (empty where undefined).
    Amplitude,
}

impl Group {
    /// The column names.
    pub(crate) fn names(self) -> Vec<String> {
        match self {
            Group::Indicators => Indicator::ALL.map(|i| i.name().to_owned()).to_vec(),
            Group::Steps => StepColumn::ALL.map(|c| c.name().to_owned()).to_vec(),
            Group::Methods => Method::ALL
                .iter()
                .flat_map(|&m| Metric::ALL.iter().map(move |&x| method_column(m, x)))
                .collect(),
            Group::Extended => Metric::ALL
                .iter()
                .map(|x| format!("extended_{}", x.name()))
                .chain(
                    Step::ALL
                        .iter()
                        .map(|s| format!("budget_{}_rel_max", s.name())),
                )
                .collect(),
            Group::Fit => FitColumn::ALL.map(|c| c.name().to_owned()).to_vec(),
            Group::Amplitude => vec![
                "limit_cycle_deg".to_owned(),
                "settled_yaw_6dof_deg".to_owned(),
            ],
        }
    }

    /// How many columns.
    pub(crate) fn width(self) -> usize {
        match self {
            Group::Indicators => Indicator::ALL.len(),
            Group::Steps => StepColumn::ALL.len(),
            Group::Methods => Method::ALL.len() * Metric::ALL.len(),
            Group::Extended => Metric::ALL.len() + Step::ALL.len(),
            Group::Fit => FitColumn::ALL.len(),
            Group::Amplitude => 2,
        }
    }

    /// The cells of a compared case, appended to `out` (empty where
    /// undefined).
    pub(crate) fn fields(self, s: &CaseSummary, out: &mut Vec<String>) {
        let metrics = |e: Option<&ErrorMetrics>, out: &mut Vec<String>| match e {
            Some(e) => out.extend(Metric::ALL.iter().map(|x| opt_cell(x.value(e)))),
            None => out.extend(std::iter::repeat_n(String::new(), Metric::ALL.len())),
        };
        match self {
            Group::Indicators => out.extend(Indicator::ALL.map(|i| opt_cell(i.value(s)))),
            Group::Steps => match &s.sixdof {
                Some(stats) => out.extend(StepColumn::ALL.map(|c| c.value(stats).to_string())),
                None => out.extend(std::iter::repeat_n(String::new(), StepColumn::ALL.len())),
            },
            Group::Methods => {
                for m in Method::ALL {
                    metrics(
                        s.error_by_method.get(&m).and_then(MethodError::metrics),
                        out,
                    );
                }
            }
            Group::Extended => {
                metrics(s.error_extended.metrics(), out);
                out.extend(s.error_budget.iter().map(|b| opt_cell(b.rel_max)));
            }
            Group::Fit => match &s.fit {
                Some(FitOutcome::Fitted(f)) => {
                    out.extend(FitColumn::ALL.iter().map(|c| opt_cell(c.value(f))));
                }
                _ => out.extend(std::iter::repeat_n(String::new(), FitColumn::ALL.len())),
            },
            Group::Amplitude => {
                let limit = s.amplitude_plane.as_ref().and_then(|a| a.limit_cycle_deg);
                out.push(opt_cell(limit));
                out.push(opt_cell(s.settled_yaw_6dof_deg));
            }
        }
    }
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
                "rel_envelope_max",
                "omega1_rel_error",
                "omega2_rel_error",
            ]
        );
        assert_eq!(Group::Methods.names()[0], "exact_rel_max");
        assert_eq!(Group::Methods.names()[9], "vaughn_full_rel_max");
        for g in [
            Group::Indicators,
            Group::Steps,
            Group::Methods,
            Group::Extended,
            Group::Fit,
        ] {
            assert_eq!(g.names().len(), g.width(), "{g:?}");
        }
    }
}
