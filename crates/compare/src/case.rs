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
use sixdof::{
    Aerodynamics, AngleLaw, DynamicPressure, Environment, InertiaTensor, IntegratorConfig,
    Reference, Simulation,
};
use std::fmt;
use std::path::{Path, PathBuf};
use thiserror::Error;
use tricyclic::{
    AeroCoefficients, Coefficients, FlightCondition, InitialConditions, Method, Solution, TimeGrid,
    TricyclicError, Trim, Vehicle,
};

pub use sixdof::Units;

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
    /// Mass, for the 6-DOF; needed only when aerodynamic forces are on.
    #[serde(default)]
    pub mass: Option<f64>,
    /// Iyy for the 6-DOF [default: i].
    #[serde(default)]
    pub iyy: Option<f64>,
    /// Izz for the 6-DOF [default: i].
    #[serde(default)]
    pub izz: Option<f64>,
    /// Product of inertia Ixy = sum(m x y), for the 6-DOF.
    #[serde(default)]
    pub ixy: f64,
    /// Product of inertia Ixz = sum(m x z), for the 6-DOF.
    #[serde(default)]
    pub ixz: f64,
    /// Product of inertia Iyz = sum(m y z), for the 6-DOF.
    #[serde(default)]
    pub iyz: f64,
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
    /// Cm_alpha3, per rad^3: Cm_alpha(alpha_t) = cm_alpha + cm_alpha3 alpha_t^2 (6-DOF).
    #[serde(default)]
    pub cm_alpha3: f64,
    /// Cl_p, roll damping per unit (p d / 2V) (6-DOF).
    #[serde(default)]
    pub cl_p: f64,
    /// Cl_delta, roll moment per rad of fin cant (6-DOF).
    #[serde(default)]
    pub cl_delta: f64,
    /// Fin cant delta_f (deg) (6-DOF).
    #[serde(default)]
    pub fin_cant_deg: f64,
    /// Cn_alpha, normal force per rad (6-DOF; off by default).
    #[serde(default)]
    pub cn_alpha: f64,
    /// C_axial, axial force coefficient (6-DOF; off by default).
    #[serde(default)]
    pub c_axial: f64,
}

fn default_true() -> bool {
    true
}

/// `[flight]`: the flight condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightSection {
    /// Dynamic pressure q'; required unless `sixdof.dynamic_pressure =
    /// "atmosphere"`, which computes it from the atmosphere and must not be
    /// given it.
    #[serde(default)]
    pub dynamic_pressure: Option<f64>,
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
    /// Launch altitude above sea level, in the case's length unit (atmosphere mode).
    #[serde(default)]
    pub altitude: f64,
}

/// Where the 6-DOF takes the dynamic pressure from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DynamicPressureMode {
    /// `flight.dynamic_pressure` and `flight.speed` throughout (the report's run).
    #[default]
    Constant,
    /// ISA 1976 density at the current altitude and the current speed.
    Atmosphere,
}

fn default_rtol() -> f64 {
    IntegratorConfig::default().rtol
}
fn default_atol() -> f64 {
    IntegratorConfig::default().atol
}
fn default_max_steps() -> u32 {
    IntegratorConfig::default().max_steps
}
fn default_rk4_steps() -> u32 {
    IntegratorConfig::default().rk4_steps_per_output
}

/// `[sixdof]`: the 6-DOF model and integrator; every key is optional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SixdofSection {
    /// `dop853` (default), `dopri5` or `rk4`.
    #[serde(default)]
    pub method: sixdof::Method,
    /// Relative tolerance (default 1e-10).
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Absolute tolerance on the scaled state (default 1e-10).
    #[serde(default = "default_atol")]
    pub atol: f64,
    /// Most steps (default 100000).
    #[serde(default = "default_max_steps")]
    pub max_steps: u32,
    /// Rk4 steps per output interval (default 16).
    #[serde(default = "default_rk4_steps")]
    pub rk4_steps_per_output: u32,
    /// `linear-total-angle` (default) or `sine`.
    #[serde(default)]
    pub angle_law: AngleLaw,
    /// `constant` (default) or `atmosphere`.
    #[serde(default)]
    pub dynamic_pressure: DynamicPressureMode,
}

impl Default for SixdofSection {
    fn default() -> Self {
        Self {
            method: sixdof::Method::default(),
            rtol: default_rtol(),
            atol: default_atol(),
            max_steps: default_max_steps(),
            rk4_steps_per_output: default_rk4_steps(),
            angle_law: AngleLaw::default(),
            dynamic_pressure: DynamicPressureMode::default(),
        }
    }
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
    /// `[sixdof]`.
    #[serde(default)]
    pub sixdof: SixdofSection,
    /// `[check]`: regression limits for `tricyclic-compare check`.
    #[serde(default)]
    pub check: Option<crate::check::CheckSection>,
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
    /// The 6-DOF model rejected the case or its run failed.
    #[error("{}: {context}", path.display())]
    Sixdof {
        /// The case file.
        path: PathBuf,
        /// What was being done.
        context: &'static str,
        /// Why.
        #[source]
        source: sixdof::SixdofError,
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
        if let Some(mass) = ve.mass {
            v.positive("vehicle.mass", mass)?;
        }
        if let Some(iyy) = ve.iyy {
            v.positive("vehicle.iyy", iyy)?;
        }
        if let Some(izz) = ve.izz {
            v.positive("vehicle.izz", izz)?;
        }
        v.finite("vehicle.ixy", ve.ixy)?;
        v.finite("vehicle.ixz", ve.ixz)?;
        v.finite("vehicle.iyz", ve.iyz)?;
        self.inertia().validate().map_err(|source| CaseError::Sixdof {
            path: path.to_owned(),
            context: "vehicle: the 6-DOF inertia tensor (ix, iyy, izz, ixy, ixz, iyz) is not physical",
            source,
        })?;
        let a = &self.aero;
        v.finite("aero.cm_alpha", a.cm_alpha)?;
        v.finite("aero.cm_q_plus_alphadot", a.cm_q_plus_alphadot)?;
        v.finite("aero.cm_pbeta", a.cm_pbeta)?;
        v.finite("aero.cm_delta", a.cm_delta)?;
        v.within("aero.delta_deg", a.delta_deg, -90.0, 90.0)?;
        v.finite("aero.phi_delta_deg", a.phi_delta_deg)?;
        v.finite("aero.cm_alpha3", a.cm_alpha3)?;
        v.finite("aero.cl_p", a.cl_p)?;
        v.finite("aero.cl_delta", a.cl_delta)?;
        v.within("aero.fin_cant_deg", a.fin_cant_deg, -90.0, 90.0)?;
        v.finite("aero.cn_alpha", a.cn_alpha)?;
        v.finite("aero.c_axial", a.c_axial)?;
        if (a.cn_alpha != 0.0 || a.c_axial != 0.0) && ve.mass.is_none() {
            return Err(v.invalid(
                "vehicle.mass",
                "given (> 0) when aero.cn_alpha or aero.c_axial is non-zero",
                "nothing",
            ));
        }
        let f = &self.flight;
        v.positive("flight.speed", f.speed)?;
        v.finite("flight.spin_rad_s", f.spin_rad_s)?;
        v.within("flight.flight_path_deg", f.flight_path_deg, -90.0, 90.0)?;
        v.finite("flight.altitude", f.altitude)?;
        match (self.sixdof.dynamic_pressure, f.dynamic_pressure) {
            (DynamicPressureMode::Constant, Some(q)) => v.positive("flight.dynamic_pressure", q)?,
            (DynamicPressureMode::Constant, None) => {
                return Err(v.invalid(
                    "flight.dynamic_pressure",
                    "given (> 0) when sixdof.dynamic_pressure = \"constant\" (the default)",
                    "nothing",
                ));
            }
            (DynamicPressureMode::Atmosphere, Some(q)) => {
                return Err(v.invalid(
                    "flight.dynamic_pressure",
                    "omitted when sixdof.dynamic_pressure = \"atmosphere\" (it is rho(flight.altitude) V^2/2)",
                    q,
                ));
            }
            (DynamicPressureMode::Atmosphere, None) => {
                let h_m = f.altitude * self.units.metres_per_length();
                if !(sixdof::atmosphere::H_MIN_M..=sixdof::atmosphere::H_MAX_M).contains(&h_m) {
                    return Err(v.invalid(
                        "flight.altitude",
                        "within the ISA 1976 model's -1000 m to 20000 m",
                        f.altitude,
                    ));
                }
            }
        }
        self.integrator_config().validate().map_err(|e| match e {
            sixdof::SixdofError::InvalidInput {
                quantity,
                rule,
                value,
            } => v.invalid(&format!("sixdof.{quantity}"), rule, value),
            other => CaseError::Sixdof {
                path: path.to_owned(),
                context: "[sixdof]",
                source: other,
            },
        })?;
        let ic = &self.initial;
        v.within("initial.alpha_deg", ic.alpha_deg, -90.0, 90.0)?;
        v.within("initial.beta_deg", ic.beta_deg, -90.0, 90.0)?;
        v.finite("initial.alpha_dot_deg_s", ic.alpha_dot_deg_s)?;
        v.finite("initial.beta_dot_deg_s", ic.beta_dot_deg_s)?;
        if let Some(check) = &self.check {
            v.positive("check.max_rel", check.max_rel)?;
            if let Some(limit) = check.max_abs_deg {
                v.positive("check.max_abs_deg", limit)?;
            }
            for (method, limits) in &check.methods {
                v.positive(&format!("check.methods.{method}.max_rel"), limits.max_rel)?;
                if let Some(limit) = limits.max_abs_deg {
                    v.positive(&format!("check.methods.{method}.max_abs_deg"), limit)?;
                }
            }
        }
        self.grid_with(path, None, None)?;
        Ok(())
    }

    /// The dynamic pressure q' at launch: `flight.dynamic_pressure`, or in
    /// atmosphere mode rho(flight.altitude) V^2 / 2 from ISA 1976.
    pub fn dynamic_pressure(&self) -> f64 {
        match (self.sixdof.dynamic_pressure, self.flight.dynamic_pressure) {
            (DynamicPressureMode::Constant, Some(q)) => q,
            _ => {
                // Validated: the altitude is inside the model.
                let rho = sixdof::atmosphere::density(self.units, self.flight.altitude)
                    .unwrap_or(f64::NAN);
                0.5 * rho * self.flight.speed * self.flight.speed
            }
        }
    }

    /// The 6-DOF inertia tensor: ix, iyy (default i), izz (default i) and the products.
    pub fn inertia(&self) -> InertiaTensor {
        let ve = &self.vehicle;
        InertiaTensor {
            ixx: ve.ix,
            iyy: ve.iyy.unwrap_or(ve.i),
            izz: ve.izz.unwrap_or(ve.i),
            ixy: ve.ixy,
            ixz: ve.ixz,
            iyz: ve.iyz,
        }
    }

    /// The `[sixdof]` integrator settings.
    pub fn integrator_config(&self) -> IntegratorConfig {
        let s = &self.sixdof;
        IntegratorConfig {
            method: s.method,
            rtol: s.rtol,
            atol: s.atol,
            max_steps: s.max_steps,
            rk4_steps_per_output: s.rk4_steps_per_output,
        }
    }

    /// The 6-DOF simulation of this case (SPEC section 6). Without forces the
    /// mass does not enter; a missing `vehicle.mass` is then taken as 1.
    pub fn simulation(&self) -> Simulation {
        let (a, f, i) = (&self.aero, &self.flight, &self.initial);
        let dynamic_pressure = match self.sixdof.dynamic_pressure {
            DynamicPressureMode::Constant => DynamicPressure::Constant {
                dynamic_pressure: self.dynamic_pressure(),
                speed: f.speed,
            },
            DynamicPressureMode::Atmosphere => DynamicPressure::Atmosphere {
                launch_altitude: f.altitude,
            },
        };
        Simulation {
            vehicle: sixdof::Vehicle {
                mass: self.vehicle.mass,
                inertia: self.inertia(),
                reference: Reference {
                    area: self.vehicle.reference_area,
                    length: self.vehicle.reference_length,
                },
            },
            aero: Aerodynamics {
                cm_alpha: a.cm_alpha,
                cm_alpha3: a.cm_alpha3,
                cm_q_plus_alphadot: a.cm_q_plus_alphadot,
                cm_pbeta: a.cm_pbeta,
                cm_delta: a.cm_delta,
                delta_rad: a.delta_deg.to_radians(),
                phi_delta_rad: a.phi_delta_deg.to_radians(),
                cl_p: a.cl_p,
                cl_delta: a.cl_delta,
                fin_cant_rad: a.fin_cant_deg.to_radians(),
                cn_alpha: a.cn_alpha,
                c_axial: a.c_axial,
                angle_law: self.sixdof.angle_law,
            },
            environment: Environment {
                units: self.units,
                gravity: f.gravity,
                dynamic_pressure,
            },
            initial: sixdof::InitialConditions {
                speed: f.speed,
                flight_path_rad: f.flight_path_deg.to_radians(),
                alpha_rad: i.alpha_deg.to_radians(),
                beta_rad: i.beta_deg.to_radians(),
                alpha_dot_rad_s: i.alpha_dot_deg_s.to_radians(),
                beta_dot_rad_s: i.beta_dot_deg_s.to_radians(),
                spin_rad_s: f.spin_rad_s,
            },
            integrator: self.integrator_config(),
        }
    }

    /// Runs the 6-DOF on `grid`, with errors that name the file.
    pub fn run_sixdof(&self, path: &Path, grid: &TimeGrid) -> Result<sixdof::Run, CaseError> {
        self.simulation()
            .run(grid)
            .map_err(|source| CaseError::Sixdof {
                path: path.to_owned(),
                context: "the 6-DOF could not complete the run",
                source,
            })
    }

    /// The theory's coefficients (SPEC section 3). Products of inertia enter
    /// as their equivalent body-fixed trim moment p^2 (-Ixz + i Ixy), added to
    /// the aerodynamic one (derived in `sixdof::inertia`), so the linear theory
    /// sees the same mass asymmetry as the 6-DOF.
    pub fn coefficients(&self) -> Result<Coefficients, TricyclicError> {
        let c = self.aerodynamic_coefficients()?;
        let tilt = self
            .inertia()
            .equivalent_trim_moment(self.flight.spin_rad_s);
        if tilt == num_complex::Complex64::new(0.0, 0.0) {
            Ok(c)
        } else {
            c.with_body_fixed_moment(tilt)
        }
    }

    /// The coefficients from the aerodynamic data alone.
    fn aerodynamic_coefficients(&self) -> Result<Coefficients, TricyclicError> {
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
                dynamic_pressure: self.dynamic_pressure(),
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
            source: source.into(),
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
