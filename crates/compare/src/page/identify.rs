//! An identification's page, and its headline on the index of a folder
//! that holds it: the coefficients identified with their standard errors,
//! whether the fit converged and how well it fits, each flight's figure,
//! the warnings and the data files.
//!
//! Both are read back from the folder's identify.json (the file
//! `identify --out` writes, docs/guide.md, Identification), through the
//! few keys they show, so that any command writing the folder's index
//! shows it the same way.

use super::{figure, files_in, href, number, page};
use crate::files::IdentifyFile;
use anyhow::{Context, Result};
use case::input;
use maud::{Markup, html};
use serde::Deserialize;
use std::path::Path;

/// A coefficient as the page shows it.
#[derive(Debug, Clone, Deserialize)]
pub(crate) struct CoefficientShown {
    pub(crate) path: String,
    #[serde(deserialize_with = "crate::report::cells::real")]
    pub(crate) value: f64,
    pub(crate) se: Option<f64>,
    pub(crate) determined: bool,
}

/// A flight as the page shows it.
#[derive(Debug, Clone, Deserialize)]
pub(crate) struct FlightShown {
    pub(crate) history: String,
    pub(crate) residual_rms_deg: Option<f64>,
}

/// What an identification's page shows (module docs).
#[derive(Debug, Clone, Deserialize)]
pub(crate) struct IdentifyShown {
    pub(crate) name: String,
    pub(crate) description: String,
    pub(crate) converged: bool,
    pub(crate) stop_reason: String,
    pub(crate) residual_rms_deg: Option<f64>,
    pub(crate) coefficients: Vec<CoefficientShown>,
    pub(crate) flights: Vec<FlightShown>,
    pub(crate) warnings: Vec<String>,
    /// The files of its folder (not in identify.json).
    #[serde(skip)]
    pub(crate) files: Vec<String>,
}

impl IdentifyShown {
    /// The identification whose identify.json is in `dir`.
    pub(crate) fn read(dir: &Path) -> Result<Self> {
        let file = dir.join(IdentifyFile::Json.name());
        let text = input::read_text(&file, input::DOCUMENT_MAX_BYTES, "an identify.json")
            .with_context(|| format!("{}: cannot read", file.display()))?;
        let mut shown: Self = serde_json::from_str(&text).with_context(|| {
            format!(
                "{}: not the identify.json of an identification",
                file.display()
            )
        })?;
        shown.files = files_in(dir);
        Ok(shown)
    }

    /// Its figure of flight `k`, where the folder holds it.
    fn figure_of(&self, k: usize) -> Option<String> {
        let name = format!("flight-{k}.svg");
        self.files.contains(&name).then_some(name)
    }

    /// The headline: convergence and the coefficients with their standard
    /// errors; `prefix` is the path from the page to the folder.
    pub(crate) fn headline(&self) -> Markup {
        html! {
            p {
                @if self.converged { "Converged" } @else { "Did not converge" }
                " over " (self.flights.len()) " flight" @if self.flights.len() != 1 { "s" }
                "; residual rms " (number(self.residual_rms_deg, 3)) " deg."
            }
            (self.coefficient_table())
        }
    }

    fn coefficient_table(&self) -> Markup {
        html! {
            div.scroll {
                table.coefficients {
                    tr { th { "coefficient" } th.num { "identified" } th.num { "standard error" } }
                    @for c in &self.coefficients {
                        tr {
                            // A path breaks at its dots on a narrow screen.
                            td { code {
                                @for (i, part) in c.path.split('.').enumerate() {
                                    @if i > 0 { "." wbr; }
                                    (part)
                                }
                            } }
                            td.num { (number(Some(c.value), 5)) }
                            td.num {
                                @if c.determined { (number(c.se, 3)) } @else { "undetermined" }
                            }
                        }
                    }
                }
            }
        }
    }
}

/// The page of the identification `s`.
pub(crate) fn render(s: &IdentifyShown) -> String {
    let data: Vec<&String> = s
        .files
        .iter()
        .filter(|f| !f.ends_with(".svg") && !f.ends_with(".html"))
        .collect();
    let body = html! {
        @if !s.description.is_empty() { p { (s.description) } }
        (s.headline())
        p.muted { (s.stop_reason) }
        h2 #flights { "Flights" }
        div.figures {
            @for (k, f) in s.flights.iter().enumerate() {
                @if let Some(svg) = s.figure_of(k) {
                    (figure(
                        &href(&[&svg]),
                        &format!("{}: flight {k}, {}: the identified 6-DOF against the data, and the residuals", s.name, f.history),
                        &format!("flight {k} ({}): residual rms {} deg", f.history, number(f.residual_rms_deg, 3)),
                    ))
                }
            }
        }
        h2 #warnings { "Warnings" }
        @if s.warnings.is_empty() {
            p.muted { "None." }
        } @else {
            ul { @for w in &s.warnings { li.warning { (w) } } }
        }
        h2 #data { "Data" }
        p {
            @if data.is_empty() { "none" }
            @for (i, f) in data.iter().enumerate() {
                @if i > 0 { ", " }
                a href=(href(&[f])) { (f) }
            }
        }
    };
    page(&format!("Identification {}", s.name), body)
}
