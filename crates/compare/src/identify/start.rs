//! Each flight's linear-theory reduction, and the start of the shared
//! coefficients it gives (docs/model.md §22).
//!
//! Every flight's history is fitted with the tricyclic motion exactly as
//! `fit --model extended` fits it (docs/model.md §19), which identifies
//! Cm_alpha, Cm_q + Cm_alphadot and Cm_pbeta. A free coefficient that is one
//! of these starts from the mean of the flights' fitted values that are
//! determined (a standard error below the value); any other, or one no
//! flight determines, starts from the first flight's case value. The fits
//! are also the report's side-by-side linear reduction, so that the bias of
//! the linear theory at the flights' amplitudes is in the report.

use super::spec::Spec;
use crate::report::fit::{FitReport, Fitted, FittedCoefficient, fit_case};
use rayon::prelude::*;
use tricyclic::budget::Model;
use tricyclic::fit::FitOptions;

/// The model of the linear reductions.
pub(crate) const LINEAR_MODEL: Model = Model::Extended;

/// A flight's linear fit, or why there is none.
pub(crate) type LinearFit = Result<Box<Fitted>, String>;

/// Every flight's linear fit, in the file's order.
pub(crate) fn linear_fits(spec: &Spec) -> Vec<LinearFit> {
    spec.flights
        .par_iter()
        .map(|f| {
            let name = f.history.path.display().to_string();
            fit_case(
                &f.case,
                &name,
                &f.history.observations,
                LINEAR_MODEL,
                FitOptions::default(),
            )
            .map(Box::new)
            .map_err(|e| e.to_string())
        })
        .collect()
}

/// The linear fit's estimate of the case field `path`, when it gives one.
pub(crate) fn fitted(report: &FitReport, path: &str) -> Option<FittedCoefficient> {
    let c = &report.coefficients;
    match path {
        "aero.cm_alpha" => c.cm_alpha,
        "aero.cm_q_plus_alphadot" => c.cm_q_plus_alphadot,
        "aero.cm_pbeta" => c.cm_pbeta,
        _ => None,
    }
}

/// The start of each free coefficient: the mean of the determined linear
/// fits, or `None` (the case's value).
pub(crate) fn shared_starts(spec: &Spec, fits: &[LinearFit]) -> Vec<Option<f64>> {
    spec.file
        .free
        .iter()
        .map(|path| {
            let values: Vec<f64> = fits
                .iter()
                .filter_map(|f| f.as_ref().ok())
                .filter_map(|f| fitted(&f.report, path))
                .filter(|c| c.se.is_some_and(|se| se < c.value.abs()))
                .map(|c| c.value)
                .collect();
            (!values.is_empty()).then(|| values.iter().sum::<f64>() / values.len() as f64)
        })
        .collect()
}
