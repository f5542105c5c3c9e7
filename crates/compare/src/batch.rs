//! The batch report `summary.csv`: one row per case with every error metric
//! of every method, the theory's validity indicators and the 6-DOF's step
//! statistics. The file a batch user opens first.
//!
//! Columns: `case`, `method`, `shape`, `trend`, `s_g`, `tau`,
//! `lambda_over_omega`, `damping_in_radical`, `binomial`, `p_over_omega1`,
//! `trim_amplification`, `rhs_evals`, `accepted_steps`, `rejected_steps`, then
//! for each method M (with `-` written `_`) `M_rel_max`, `M_max_abs_deg`,
//! `M_rms_deg`, `M_t_at_max_s`, `M_alpha_max_abs_deg`, `M_beta_max_abs_deg`
//! (empty where the method does not apply).

use crate::comparison::{MethodError, Summary};
use std::io::Write;
use tricyclic::Method;

/// The names of [`validity_fields`], in order.
pub const VALIDITY_COLUMNS: [&str; 7] = [
    "s_g",
    "tau",
    "lambda_over_omega",
    "damping_in_radical",
    "binomial",
    "p_over_omega1",
    "trim_amplification",
];

/// The names of [`method_fields`]: `M_metric` for each method M (`-` as `_`).
pub fn method_columns() -> Vec<String> {
    Method::ALL
        .iter()
        .flat_map(|m| {
            let m = m.name().replace('-', "_");
            METRICS.iter().map(move |x| format!("{m}_{x}"))
        })
        .collect()
}

/// The header of `summary.csv`.
pub fn header() -> Vec<String> {
    let mut h: Vec<String> = ["case", "method", "shape", "trend"]
        .map(String::from)
        .to_vec();
    h.extend(VALIDITY_COLUMNS.map(String::from));
    h.extend(["rhs_evals", "accepted_steps", "rejected_steps"].map(String::from));
    h.extend(method_columns());
    h
}

fn opt(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| v.to_string())
}

/// One row of `summary.csv`.
pub fn row(s: &Summary) -> Vec<String> {
    let mut r = vec![
        s.case.clone(),
        s.method.to_string(),
        s.theory.classification.shape.to_string(),
        s.theory.classification.trend.to_string(),
    ];
    r.extend(validity_fields(s));
    r.extend([
        s.sixdof.rhs_evals.to_string(),
        s.sixdof.accepted_steps.to_string(),
        s.sixdof.rejected_steps.to_string(),
    ]);
    r.extend(method_fields(s));
    r
}

/// The names of the per-method metrics, in column order.
pub const METRICS: [&str; 6] = [
    "rel_max",
    "max_abs_deg",
    "rms_deg",
    "t_at_max_s",
    "alpha_max_abs_deg",
    "beta_max_abs_deg",
];

/// The [`METRICS`] of every method, in [`Method::ALL`] order; empty fields
/// where a method does not apply.
pub fn method_fields(s: &Summary) -> Vec<String> {
    let mut r = Vec::new();
    for m in Method::ALL {
        match s.error_by_method.get(&m) {
            Some(MethodError::Metrics(e)) => r.extend(
                [
                    e.rel_max,
                    e.max_abs_deg,
                    e.rms_deg,
                    e.t_at_max_s,
                    e.alpha_max_abs_deg,
                    e.beta_max_abs_deg,
                ]
                .map(|x| x.to_string()),
            ),
            _ => r.extend(std::iter::repeat_n(String::new(), METRICS.len())),
        }
    }
    r
}

/// The validity indicators: `s_g`, `tau`, `lambda_over_omega`,
/// `damping_in_radical`, `binomial`, `p_over_omega1`, `trim_amplification`.
pub fn validity_fields(s: &Summary) -> [String; 7] {
    let st = &s.theory.stability;
    let v = &st.validity;
    [
        opt(s.theory.s_g),
        opt(s.theory.tau),
        v.lambda_over_omega.to_string(),
        v.damping_in_radical.to_string(),
        v.binomial.to_string(),
        st.resonance.p_over_omega1.to_string(),
        st.resonance.trim_amplification.to_string(),
    ]
}

/// Writes `summary.csv` for `summaries`, in the order given.
pub fn write_summary_csv(summaries: &[Summary], out: impl Write) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(header())?;
    for s in summaries {
        w.write_record(row(s))?;
    }
    w.flush()
}

/// The Markdown table of `results/summary.md` (and of README.md): one row
/// per case, the rel_max of every method in percent, the exact method's
/// `[check]` limit, and the 6-DOF's steps.
pub fn markdown_table(summaries: &[Summary], limits: &[Option<f64>]) -> String {
    let mut s = String::from(
        "| case | motion | exact | vaughn-full | vaughn-simplified | epicyclic | check (exact) | 6-DOF steps |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for (sum, limit) in summaries.iter().zip(limits) {
        let cell = |m: Method| match sum.error_by_method.get(&m) {
            Some(MethodError::Metrics(e)) => format!("{:.3}%", 100.0 * e.rel_max),
            _ => "n/a".to_owned(),
        };
        let limit = limit.map_or("-".to_owned(), |l| format!("{}%", 100.0 * l));
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} |\n",
            sum.case,
            sum.theory.classification,
            cell(Method::Exact),
            cell(Method::VaughnFull),
            cell(Method::VaughnSimplified),
            cell(Method::Epicyclic),
            limit,
            sum.sixdof.accepted_steps
        ));
    }
    s
}

/// The markers between which README.md holds the generated table.
pub const README_START: &str =
    "<!-- results table: generated by `tricyclic-compare run-all --readme README.md` -->";
/// End marker.
pub const README_END: &str = "<!-- end of results table -->";

/// `readme` with the text between the markers replaced by `table`, or
/// `None` when the markers are missing.
pub fn replace_readme_table(readme: &str, table: &str) -> Option<String> {
    let start = readme.find(README_START)? + README_START.len();
    let end = start + readme[start..].find(README_END)?;
    Some(format!("{}\n{}{}", &readme[..start], table, &readme[end..]))
}
