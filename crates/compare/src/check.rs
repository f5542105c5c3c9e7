//! Regression checks: each case's error against the limits in its `[check]`
//! table.
//!
//! ```toml
//! [check]
//! max_rel = 0.015          # rel_max limit for the run's method (default exact)
//! max_abs_deg = 0.2        # optional limit on max_abs_deg
//! [check.methods.vaughn-simplified]
//! max_rel = 0.02           # optional limits per method
//! ```

use crate::comparison::{MethodError, Summary};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use tricyclic::Method;

/// Limits on one method's error.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// Largest allowed rel_max.
    pub max_rel: f64,
    /// Largest allowed max_abs_deg.
    #[serde(default)]
    pub max_abs_deg: Option<f64>,
}

/// `[check]`: limits for the chosen method and, optionally, per method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckSection {
    /// Largest allowed rel_max of the run's method.
    pub max_rel: f64,
    /// Largest allowed max_abs_deg of the run's method.
    #[serde(default)]
    pub max_abs_deg: Option<f64>,
    /// Limits per method.
    #[serde(default)]
    pub methods: BTreeMap<Method, Limits>,
}

/// One line of a check's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// Whether the limit holds.
    pub pass: bool,
    /// `PASS case method metric value <= limit` or `FAIL ...`.
    pub line: String,
}

impl CheckSection {
    /// The limits in the order they are checked: the run's method first.
    fn all_limits(&self, method: Method) -> Vec<(Method, Limits)> {
        let mut out = vec![(
            method,
            Limits {
                max_rel: self.max_rel,
                max_abs_deg: self.max_abs_deg,
            },
        )];
        out.extend(self.methods.iter().map(|(m, l)| (*m, l.clone())));
        out
    }

    /// Checks a comparison's summary against these limits.
    pub fn verdicts(&self, summary: &Summary) -> Vec<Verdict> {
        let mut out = Vec::new();
        for (method, limits) in self.all_limits(summary.method) {
            let name = &summary.case;
            match summary.error_by_method.get(&method) {
                Some(MethodError::Metrics(m)) => {
                    let mut one = |metric: &str, value: f64, limit: f64| {
                        let pass = value <= limit;
                        let word = if pass { "PASS" } else { "FAIL" };
                        let op = if pass { "<=" } else { ">" };
                        out.push(Verdict {
                            pass,
                            line: format!(
                                "{word} {name} {method} {metric} {value:.6e} {op} {limit:e}"
                            ),
                        });
                    };
                    one("rel_max", m.rel_max, limits.max_rel);
                    if let Some(limit) = limits.max_abs_deg {
                        one("max_abs_deg", m.max_abs_deg, limit);
                    }
                }
                Some(MethodError::NotApplicable { error }) => out.push(Verdict {
                    pass: false,
                    line: format!("FAIL {name} {method} has no solution: {error}"),
                }),
                None => out.push(Verdict {
                    pass: false,
                    line: format!("FAIL {name} {method} was not run"),
                }),
            }
        }
        out
    }
}
