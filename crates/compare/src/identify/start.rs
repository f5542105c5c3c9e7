//! Each flight's linear-theory reduction, judged, and the start of the
//! shared coefficients it gives (docs/model.md §22).
//!
//! Every flight's history, in the theory's form (`report::range`), is
//! fitted with the tricyclic motion exactly as `fit --model extended` fits
//! it (docs/model.md §19), which identifies Cm_alpha, Cm_q + Cm_alphadot
//! and Cm_pbeta. A flight's fit is left out of the start when it failed,
//! when its gyroscopic check fails (Im(m1 + m2) is not the case's p Ix/I:
//! the history is not the linear motion of the case's spin and inertias),
//! or, among three or more flights, when one of its coefficients lies far
//! from the others' (more than 3 of its standard errors and 5 robust
//! spreads, 1.4826 x the median absolute deviation, from their median); each
//! such flight is named, with its history file, in a warning. A free
//! coefficient that is one of these starts from the median of the kept
//! fits' values that are determined (a standard error below the value); any
//! other, or one no kept flight determines, starts from the first flight's
//! case value. The fits are also the report's side-by-side linear
//! reduction, so that the bias of the linear theory at the flights'
//! amplitudes is in the report.

use super::spec::Spec;
use crate::report::fit::{FitReport, Fitted, FittedCoefficient, fit_case};
use rayon::prelude::*;
use tricyclic::budget::Model;
use tricyclic::fit::{FitOptions, Observation};

/// The model of the linear reductions.
pub(crate) const LINEAR_MODEL: Model = Model::Extended;

/// A flight's linear fit, or why there is none.
pub(crate) type LinearFit = Result<Box<Fitted>, String>;

/// The coefficients a linear fit gives.
const FITTED_PATHS: [&str; 3] = ["aero.cm_alpha", "aero.cm_q_plus_alphadot", "aero.cm_pbeta"];

/// Every flight's linear fit, in the file's order.
pub(crate) fn linear_fits(spec: &Spec) -> Vec<LinearFit> {
    spec.flights
        .par_iter()
        .map(|f| {
            let name = f.history.path.display().to_string();
            let data = f.theory_data.as_ref().map_err(Clone::clone)?;
            let obs: Vec<Observation> = data.iter().map(|(_, o)| *o).collect();
            fit_case(&f.case, &name, &obs, LINEAR_MODEL, FitOptions::default())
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

/// The median of `values` (not empty).
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

/// Why each flight's linear fit is left out of the start (`None`: it is
/// kept); module docs.
pub(crate) fn judge(fits: &[LinearFit]) -> Vec<Option<String>> {
    let mut out: Vec<Option<String>> = fits
        .iter()
        .map(|f| match f {
            Err(e) => Some(format!("its linear fit failed ({e})")),
            Ok(f) => {
                let g = &f.report.gyroscopic_check;
                let off = g.se.is_some_and(|se| {
                    (g.fitted - g.case).abs() > (3.0 * se).max(0.01 * g.case.abs())
                });
                off.then(|| {
                    format!(
                        "its gyroscopic check fails (Im(m1 + m2) = {} rad/s against the case's p Ix/I = {} rad/s)",
                        flight::Num(g.fitted),
                        flight::Num(g.case)
                    )
                })
            }
        })
        .collect();
    for path in FITTED_PATHS {
        let values: Vec<Option<FittedCoefficient>> = fits
            .iter()
            .zip(&out)
            .map(|(f, why)| {
                let f = f.as_ref().ok().filter(|_| why.is_none())?;
                fitted(&f.report, path).filter(|c| c.se.is_some())
            })
            .collect();
        let mut all: Vec<f64> = values.iter().flatten().map(|c| c.value).collect();
        if all.len() < 3 {
            continue;
        }
        let m = median(&mut all);
        let mut deviations: Vec<f64> = all.iter().map(|v| (v - m).abs()).collect();
        let spread = 1.4826 * median(&mut deviations);
        for (k, c) in values.iter().enumerate() {
            let Some(c) = c else { continue };
            let d = (c.value - m).abs();
            if d > 5.0 * spread && c.se.is_some_and(|se| d > 3.0 * se) && out[k].is_none() {
                out[k] = Some(format!(
                    "its {path} = {} lies far from the other flights' (median {})",
                    flight::Num(c.value),
                    flight::Num(m)
                ));
            }
        }
    }
    out
}

/// The start of each free coefficient: the median of the kept linear fits'
/// determined values, or `None` (the case's value).
pub(crate) fn shared_starts(
    spec: &Spec,
    fits: &[LinearFit],
    left_out: &[Option<String>],
) -> Vec<Option<f64>> {
    spec.file
        .free
        .iter()
        .map(|path| {
            let mut values: Vec<f64> = fits
                .iter()
                .zip(left_out)
                .filter(|(_, why)| why.is_none())
                .filter_map(|(f, _)| f.as_ref().ok())
                .filter_map(|f| fitted(&f.report, path))
                .filter(|c| c.se.is_some_and(|se| se < c.value.abs()))
                .map(|c| c.value)
                .collect();
            (!values.is_empty()).then(|| median(&mut values))
        })
        .collect()
}
