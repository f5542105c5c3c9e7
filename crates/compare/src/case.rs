//! Case files: one vehicle, flight condition, initial state and run window,
//! in TOML.
//!
//! ```toml
//! name = "vaughn1968-tricyclic"          # letters, digits, '.', '_', '-'
//! description = "Vaughn 1968, Table I, tricyclic case"
//! units = "ft-slug-s"                    # or "m-kg-s"; sets g and atmosphere units
//! [vehicle]
//! ix = 3.37                              # roll moment of inertia (> 0)
//! i = 101.0                              # transverse moment of inertia Iyy = Izz (> 0, >= ix/2)
//! reference_area = 0.442                 # S (> 0)
//! reference_length = 0.75                # d (> 0)
//! [aero]
//! cm_alpha = -30.0                       # per rad
//! cm_q_plus_alphadot = -1400.0           # per unit (q d / 2V); default 0
//! cm_pbeta = 0.0                         # Magnus, per rad per unit (p d / 2V); default 0
//! cm_delta = 30.0                        # per rad of delta; default 0
//! delta_deg = 2.0                        # body-fixed asymmetry; default 0
//! phi_delta_deg = 0.0                    # its roll orientation; default 0
//! [flight]
//! dynamic_pressure = 400.35              # q' (> 0)
//! speed = 5000.0                         # V (> 0)
//! spin_rad_s = 37.7                      # p; default 0
//! flight_path_deg = 1.0                  # launch angle above horizontal (6-DOF); default 0
//! gravity = true                         # (6-DOF); default true
//! [initial]                              # all default 0
//! alpha_deg = 10.0
//! beta_deg = 0.0
//! alpha_dot_deg_s = 0.0
//! beta_dot_deg_s = 0.0
//! [run]
//! t_end_s = 1.1                          # (> 0)
//! dt_s = 0.05                            # output grid spacing (> 0, <= t_end_s)
//! ```
//!
//! Every table rejects unknown keys, so a misspelt key is an error that names
//! it. [`Case::load`] reads, parses and validates; each error names the file,
//! the field and the rule it breaks.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};
use thiserror::Error;
use tricyclic::{
    AeroCoefficients, Coefficients, FlightCondition, InitialConditions, Method, Solution, TimeGrid,
    TricyclicError, Trim, Vehicle,
};

/// Standard gravity in SI units (m/s^2).
pub const G_SI: f64 = 9.806_65;
/// Standard gravity in US customary units (ft/s^2): 9.80665 / 0.3048.
pub const G_FT: f64 = G_SI / 0.3048;

/// The unit system of a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Units {
    /// feet, slugs, seconds (lbf, psf): the report's.
    #[serde(rename = "ft-slug-s")]
    FtSlugS,
    /// metres, kilograms, seconds (N, Pa).
    #[serde(rename = "m-kg-s")]
    MKgS,
}

impl Units {
    /// Standard gravity in these units.
    pub fn gravity(self) -> f64 {
        match self {
            Units::FtSlugS => G_FT,
            Units::MKgS => G_SI,
        }
    }
}

impl fmt::Display for Units {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Units::FtSlugS => "ft-slug-s",
            Units::MKgS => "m-kg-s",
        })
    }
}

/// `[vehicle]`: mass properties and reference geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSection {
    /// Roll moment of inertia Ix.
    pub ix: f64,
    /// Transverse moment of inertia I = Iyy = Izz.
    pub i: f64,
    /// Reference area S.
    pub reference_area: f64,
    /// Reference length d.
    pub reference_length: f64,
}

/// `[aero]`: moment coefficients and the body-fixed asymmetry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroSection {
    /// Cm_alpha, per rad.
    pub cm_alpha: f64,
    /// Cm_q + Cm_alphadot, per unit (q d / 2V).
    #[serde(default)]
    pub cm_q_plus_alphadot: f64,
    /// Cm_pbeta, per rad per unit (p d / 2V).
    #[serde(default)]
    pub cm_pbeta: f64,
    /// Cm_delta, per rad of delta.
    #[serde(default)]
    pub cm_delta: f64,
    /// delta, the asymmetry angle (deg).
    #[serde(default)]
    pub delta_deg: f64,
    /// phi_delta, the asymmetry's roll orientation (deg).
    #[serde(default)]
    pub phi_delta_deg: f64,
}

fn default_true() -> bool {
    true
}

/// `[flight]`: the flight condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightSection {
    /// Dynamic pressure q'.
    pub dynamic_pressure: f64,
    /// Speed V.
    pub speed: f64,
    /// Roll rate p (rad/s).
    #[serde(default)]
    pub spin_rad_s: f64,
    /// Launch angle above the horizontal (deg), for the 6-DOF.
    #[serde(default)]
    pub flight_path_deg: f64,
    /// Gravity on or off, for the 6-DOF.
    #[serde(default = "default_true")]
    pub gravity: bool,
}

/// `[initial]`: aeroballistic angles and rates at t = 0.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSection {
    /// alpha0 (deg).
    #[serde(default)]
    pub alpha_deg: f64,
    /// beta0 (deg).
    #[serde(default)]
    pub beta_deg: f64,
    /// alpha0' (deg/s).
    #[serde(default)]
    pub alpha_dot_deg_s: f64,
    /// beta0' (deg/s).
    #[serde(default)]
    pub beta_dot_deg_s: f64,
}

/// `[run]`: the output window and grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSection {
    /// End of the run (s); the grid starts at 0.
    pub t_end_s: f64,
    /// Output grid spacing (s).
    pub dt_s: f64,
}

/// A whole case file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Short name, used for output directories.
    pub name: String,
    /// Where the data come from.
    #[serde(default)]
    pub description: String,
    /// Unit system.
    pub units: Units,
    /// `[vehicle]`.
    pub vehicle: VehicleSection,
    /// `[aero]`.
    pub aero: AeroSection,
    /// `[flight]`.
    pub flight: FlightSection,
    /// `[initial]`.
    #[serde(default)]
    pub initial: InitialSection,
    /// `[run]`.
    pub run: RunSection,
}

/// Most points a run grid may have.
pub const MAX_GRID_POINTS: usize = 10_000_000;

/// Why a case could not be loaded or used. Every message starts with the file.
#[derive(Debug, Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("{}: cannot read the case file", path.display())]
    Read {
        /// The case file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The TOML is malformed or does not fit the schema.
    #[error("{}: {message}", path.display())]
    Parse {
        /// The case file.
        path: PathBuf,
        /// Where and what.
        message: String,
    },
    /// A value breaks a rule.
    #[error("{}: {field} must be {rule}, got {value}", path.display())]
    Invalid {
        /// The case file.
        path: PathBuf,
        /// Dotted field path, e.g. `vehicle.ix`.
        field: String,
        /// The rule, phrased to follow "must be".
        rule: String,
        /// The offending value.
        value: String,
    },
    /// The values are each valid but the theory has no solution for them.
    #[error("{}: the tricyclic theory has no solution for this case", path.display())]
    Theory {
        /// The case file.
        path: PathBuf,
        /// Why.
        #[source]
        source: TricyclicError,
    },
}

impl Case {
    /// Reads, parses and validates a case file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, CaseError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| CaseError::Read {
            path: path.to_owned(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Parses and validates case text; `path` is used in error messages.
    pub fn parse(text: &str, path: &Path) -> Result<Self, CaseError> {
        let case: Case = toml::from_str(text).map_err(|e| CaseError::Parse {
            path: path.to_owned(),
            message: describe_toml_error(text, &e),
        })?;
        case.validate(path)?;
        Ok(case)
    }

    /// Checks every field against its rule.
    pub fn validate(&self, path: &Path) -> Result<(), CaseError> {
        let v = Validator { path };
        if self.name.is_empty()
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
            || self.name.starts_with('.')
        {
            return Err(v.invalid(
                "name",
                "non-empty, of letters, digits, '.', '_' and '-', not starting with '.'",
                format!("{:?}", self.name),
            ));
        }
        let ve = &self.vehicle;
        v.positive("vehicle.ix", ve.ix)?;
        v.positive("vehicle.i", ve.i)?;
        if ve.ix > 2.0 * ve.i {
            return Err(v.invalid(
                "vehicle.ix",
                &format!(
                    "<= 2 * vehicle.i = {} (triangle inequality of the inertia tensor)",
                    2.0 * ve.i
                ),
                ve.ix,
            ));
        }
        v.positive("vehicle.reference_area", ve.reference_area)?;
        v.positive("vehicle.reference_length", ve.reference_length)?;
        let a = &self.aero;
        v.finite("aero.cm_alpha", a.cm_alpha)?;
        v.finite("aero.cm_q_plus_alphadot", a.cm_q_plus_alphadot)?;
        v.finite("aero.cm_pbeta", a.cm_pbeta)?;
        v.finite("aero.cm_delta", a.cm_delta)?;
        v.within("aero.delta_deg", a.delta_deg, -90.0, 90.0)?;
        v.finite("aero.phi_delta_deg", a.phi_delta_deg)?;
        let f = &self.flight;
        v.positive("flight.dynamic_pressure", f.dynamic_pressure)?;
        v.positive("flight.speed", f.speed)?;
        v.finite("flight.spin_rad_s", f.spin_rad_s)?;
        v.within("flight.flight_path_deg", f.flight_path_deg, -90.0, 90.0)?;
        let ic = &self.initial;
        v.within("initial.alpha_deg", ic.alpha_deg, -90.0, 90.0)?;
        v.within("initial.beta_deg", ic.beta_deg, -90.0, 90.0)?;
        v.finite("initial.alpha_dot_deg_s", ic.alpha_dot_deg_s)?;
        v.finite("initial.beta_dot_deg_s", ic.beta_dot_deg_s)?;
        self.grid_with(path, None, None)?;
        Ok(())
    }

    /// The theory's coefficients (SPEC section 3).
    pub fn coefficients(&self) -> Result<Coefficients, TricyclicError> {
        Coefficients::from_aero(
            &Vehicle {
                ix: self.vehicle.ix,
                i: self.vehicle.i,
                reference_area: self.vehicle.reference_area,
                reference_length: self.vehicle.reference_length,
            },
            &AeroCoefficients {
                cm_alpha: self.aero.cm_alpha,
                cm_q_plus_alphadot: self.aero.cm_q_plus_alphadot,
                cm_pbeta: self.aero.cm_pbeta,
                cm_delta: self.aero.cm_delta,
            },
            &FlightCondition {
                dynamic_pressure: self.flight.dynamic_pressure,
                speed: self.flight.speed,
                spin_rad_s: self.flight.spin_rad_s,
            },
            &Trim {
                delta_rad: self.aero.delta_deg.to_radians(),
                phi_delta_rad: self.aero.phi_delta_deg.to_radians(),
            },
        )
    }

    /// The coefficients and the closed-form solution by `method`, with errors
    /// that name the file.
    pub fn solve(
        &self,
        path: &Path,
        method: Method,
    ) -> Result<(Coefficients, Solution), CaseError> {
        let theory = |source| CaseError::Theory {
            path: path.to_owned(),
            source,
        };
        let coefficients = self.coefficients().map_err(theory)?;
        let solution =
            Solution::new(&coefficients, &self.initial_conditions(), method).map_err(theory)?;
        Ok((coefficients, solution))
    }

    /// The initial conditions in radians.
    pub fn initial_conditions(&self) -> InitialConditions {
        let i = &self.initial;
        InitialConditions::from_degrees(
            i.alpha_deg,
            i.beta_deg,
            i.alpha_dot_deg_s,
            i.beta_dot_deg_s,
        )
    }

    /// The run grid 0, dt, 2 dt, ... t_end, with optional overrides of
    /// t_end and dt (named `--t-end`, `--dt` in errors).
    pub fn grid_with(
        &self,
        path: &Path,
        t_end_s: Option<f64>,
        dt_s: Option<f64>,
    ) -> Result<TimeGrid, CaseError> {
        let v = Validator { path };
        let (t_end_name, t_end) = match t_end_s {
            Some(t) => ("--t-end", t),
            None => ("run.t_end_s", self.run.t_end_s),
        };
        let (dt_name, dt) = match dt_s {
            Some(d) => ("--dt", d),
            None => ("run.dt_s", self.run.dt_s),
        };
        v.positive(t_end_name, t_end)?;
        v.positive(dt_name, dt)?;
        if dt > t_end {
            return Err(v.invalid(dt_name, &format!("<= {t_end_name} = {t_end}"), dt));
        }
        if t_end / dt >= MAX_GRID_POINTS as f64 {
            return Err(v.invalid(
                dt_name,
                &format!(
                    "at least {t_end_name}/{MAX_GRID_POINTS} = {}",
                    t_end / MAX_GRID_POINTS as f64
                ),
                dt,
            ));
        }
        // Both are finite, positive and dt <= t_end, so the grid exists.
        TimeGrid::new(0.0, t_end, dt).map_err(|source| CaseError::Theory {
            path: path.to_owned(),
            source,
        })
    }
}

struct Validator<'a> {
    path: &'a Path,
}

impl Validator<'_> {
    fn invalid(&self, field: &str, rule: &str, value: impl fmt::Display) -> CaseError {
        CaseError::Invalid {
            path: self.path.to_owned(),
            field: field.to_owned(),
            rule: rule.to_owned(),
            value: value.to_string(),
        }
    }

    fn finite(&self, field: &str, value: f64) -> Result<(), CaseError> {
        if value.is_finite() {
            Ok(())
        } else {
            Err(self.invalid(field, "finite", value))
        }
    }

    fn positive(&self, field: &str, value: f64) -> Result<(), CaseError> {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(self.invalid(field, "> 0", value))
        }
    }

    fn within(&self, field: &str, value: f64, lo: f64, hi: f64) -> Result<(), CaseError> {
        if value.is_finite() && value > lo && value < hi {
            Ok(())
        } else {
            Err(self.invalid(field, &format!("strictly between {lo} and {hi}"), value))
        }
    }
}

/// Turns a TOML error into one line: where (line, column and the enclosing
/// table) and what (the parser's message, which names an unknown or missing
/// key and lists the expected ones).
fn describe_toml_error(text: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim().replace('\n', " ");
    let Some(span) = e.span() else {
        return message;
    };
    let before = &text[..span.start.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    let table = before
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .and_then(|l| l.split(']').next())
        .map(|l| l.trim_start_matches('[').trim().to_owned());
    match table {
        Some(t) => format!("line {line}, column {column}, in [{t}]: {message}"),
        None => format!("line {line}, column {column}: {message}"),
    }
}
