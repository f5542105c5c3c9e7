//! The case-file schema: one struct per TOML table, each rejecting unknown
//! keys, with the documented defaults. Nothing here depends on the models'
//! results or on the report layer: a case is input only.
//!
//! The enumerated fields (`units`, `sixdof.method`, `sixdof.angle_law`,
//! `sixdof.dynamic_pressure`) are read through [`choice`], so that a value
//! of the wrong type is reported with the allowed values rather than serde's
//! bare "wanted string or table".

use flight::{Coefficient, PerCoefficient};
use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize};
use sixdof::{AngleLaw, IntegratorConfig, Units};
use std::collections::BTreeMap;
use std::fmt;
use tricyclic::Method;

/// An enumerated case field: its allowed spellings in files.
pub(crate) trait Choice: Sized {
    /// Every allowed spelling, in the order the messages list them.
    const NAMES: &'static [&'static str];
}

impl Choice for Units {
    const NAMES: &'static [&'static str] = &["ft-slug-s", "m-kg-s"];
}
impl Choice for sixdof::IntegrationMethod {
    const NAMES: &'static [&'static str] = &["dop853", "dopri5", "rk4"];
}
impl Choice for AngleLaw {
    const NAMES: &'static [&'static str] = &["linear-total-angle", "sine"];
}
impl Choice for sixdof::Frame {
    const NAMES: &'static [&'static str] = &["body", "non-rolling"];
}
impl Choice for DynamicPressureMode {
    const NAMES: &'static [&'static str] = &["constant", "atmosphere"];
}

/// Reads an enumerated field: a string, parsed by the type's own
/// `Deserialize`; anything else is "invalid type: ..., expected one of ...".
pub(crate) fn choice<'de, D, T>(d: D) -> Result<T, D::Error>
where
    D: Deserializer<'de>,
    T: Choice + Deserialize<'de>,
{
    struct V<T>(std::marker::PhantomData<T>);
    impl<'de, T: Choice + Deserialize<'de>> Visitor<'de> for V<T> {
        type Value = T;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            let names: Vec<String> = T::NAMES.iter().map(|n| format!("`{n}`")).collect();
            write!(f, "one of {}", names.join(", "))
        }
        fn visit_str<E: de::Error>(self, s: &str) -> Result<T, E> {
            T::deserialize(de::value::StrDeserializer::<E>::new(s))
        }
    }
    d.deserialize_any(V(std::marker::PhantomData))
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
    pub(crate) iyz: f64,
}

/// `[aero]`: moment coefficients and the body-fixed asymmetry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroSection {
    /// Cm_alpha, per rad: required, unless `[aero.mach_table]` has a
    /// `cm_alpha` column, which then replaces it (and it must be omitted).
    #[serde(default)]
    pub cm_alpha: Option<f64>,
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
    pub(crate) phi_delta_deg: f64,
    /// Cm_alpha3, per rad^3: Cm_alpha(alpha_t) = cm_alpha + cm_alpha3 alpha_t^2 (6-DOF).
    #[serde(default)]
    pub cm_alpha3: f64,
    /// Cl_p, roll damping per unit (p d / 2V) (6-DOF).
    #[serde(default)]
    pub cl_p: f64,
    /// Cl_delta, roll moment per rad of fin cant (6-DOF).
    #[serde(default)]
    pub(crate) cl_delta: f64,
    /// Fin cant delta_f (deg) (6-DOF).
    #[serde(default)]
    pub(crate) fin_cant_deg: f64,
    /// Cn_alpha, normal force per rad (6-DOF; off by default).
    #[serde(default)]
    pub cn_alpha: f64,
    /// C_axial, axial force coefficient (6-DOF; off by default).
    #[serde(default)]
    pub c_axial: f64,
    /// `[aero.mach_table]`: coefficients against the Mach number (6-DOF;
    /// the theory takes their values at the launch Mach number).
    #[serde(default)]
    pub mach_table: Option<MachTableSection>,
    /// `[aero.alpha_table]`: the static moment coefficient against the total
    /// angle, in place of cm_alpha and cm_alpha3 (docs/model.md §11.2).
    #[serde(default)]
    pub(crate) alpha_table: Option<AlphaTableSection>,
    /// `[aero.deck]`: coefficients against the Mach number and the total
    /// angle, in place of their scalars and Mach-table columns
    /// (docs/model.md §11.3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deck: Option<crate::deck::DeckSection>,
}

/// `[aero.alpha_table]`: Cm against the total angle of attack, as
/// aerodynamic databases give it (docs/model.md §11.2). The 6-DOF's static
/// moment is Cm(alpha_t) q'S d (monotone cubic interpolation, the last value
/// beyond the last angle); the linear theories take its slope at 0, the
/// quasi-linear theory averages Cm(delta)/delta over the motion.
///
/// ```toml
/// [aero.alpha_table]
/// alpha_deg = [0.0, 5.0, 10.0, 20.0]   # from 0, strictly increasing, at most 90
/// cm = [0.0, -2.6, -5.1, -9.3]         # Cm(0) = 0
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct AlphaTableSection {
    /// The total angles (deg).
    pub(crate) alpha_deg: Vec<f64>,
    /// Cm at each.
    pub(crate) cm: Vec<f64>,
}

impl AeroSection {
    /// The alpha table, if given and valid.
    pub fn alpha_table(&self) -> Option<flight::AlphaTable> {
        let t = self.alpha_table.as_ref()?;
        flight::AlphaTable::new(t.alpha_deg.clone(), t.cm.clone()).ok()
    }

    /// The scalars as written, as the 6-DOF reads them (0 for an omitted
    /// `cm_alpha`).
    pub(crate) fn scalars(&self) -> PerCoefficient<f64> {
        PerCoefficient {
            cm_alpha: self.cm_alpha.unwrap_or(0.0),
            cm_q_plus_alphadot: self.cm_q_plus_alphadot,
            cm_pbeta: self.cm_pbeta,
            cm_delta: self.cm_delta,
            cn_alpha: self.cn_alpha,
            c_axial: self.c_axial,
            cl_p: self.cl_p,
            cl_delta: self.cl_delta,
        }
    }

    /// The scalars as the linear theories read them: with an alpha table,
    /// Cm_alpha is its slope at 0.
    pub(crate) fn linear_scalars(&self) -> PerCoefficient<f64> {
        let mut scalars = self.scalars();
        if self.alpha_table.is_some() {
            scalars.cm_alpha = self.alpha_table().map_or(0.0, |t| t.slope_at_zero());
        }
        scalars
    }

    /// The scalar of a tabled coefficient as the linear theories read it
    /// ([`AeroSection::linear_scalars`]).
    pub(crate) fn scalar(&self, coef: Coefficient) -> f64 {
        *self.linear_scalars().get(coef)
    }

    /// The Mach-table column of a coefficient, if there is one.
    pub(crate) fn column(&self, coef: Coefficient) -> Option<&[f64]> {
        self.mach_table
            .as_ref()
            .and_then(|t| t.columns.get(coef).as_deref())
    }
}

/// `[aero.mach_table]`: Mach numbers and, for any of the coefficients, one
/// value per Mach number (docs/model.md §11.1), a key per coefficient
/// ([`Coefficient::NAMES`]).
///
/// ```toml
/// [aero.mach_table]
/// mach = [0.5, 1.0, 2.0]          # strictly increasing, >= 0, at least 2
/// cm_alpha = [-28.0, -34.0, -30.0] # one value per Mach number
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MachTableSection {
    /// The Mach numbers.
    pub mach: Vec<f64>,
    /// The columns given.
    pub columns: PerCoefficient<Option<Vec<f64>>>,
}

/// The keys of `[aero.mach_table]`: `mach`, then the coefficients.
const MACH_TABLE_KEYS: [&str; Coefficient::NAMES.len() + 1] = {
    let mut keys = ["mach"; Coefficient::NAMES.len() + 1];
    let mut k = 0;
    while k < Coefficient::NAMES.len() {
        keys[k + 1] = Coefficient::NAMES[k];
        k += 1;
    }
    keys
};

impl Serialize for MachTableSection {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(None)?;
        map.serialize_entry("mach", &self.mach)?;
        for (coef, column) in self.columns.iter() {
            if let Some(column) = column {
                map.serialize_entry(coef.name(), column)?;
            }
        }
        map.end()
    }
}

impl<'de> Deserialize<'de> for MachTableSection {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = MachTableSection;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a table of the Mach numbers and coefficient columns")
            }
            fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
                let mut mach = None;
                let mut columns = PerCoefficient::<Option<Vec<f64>>>::default();
                while let Some(key) = map.next_key::<String>()? {
                    if key == "mach" {
                        if mach.is_some() {
                            return Err(de::Error::duplicate_field("mach"));
                        }
                        mach = Some(map.next_value()?);
                        continue;
                    }
                    let Some(coef) = Coefficient::from_name(&key) else {
                        return Err(de::Error::unknown_field(&key, &MACH_TABLE_KEYS));
                    };
                    let column = columns.get_mut(coef);
                    if column.is_some() {
                        return Err(de::Error::duplicate_field(coef.name()));
                    }
                    *column = Some(map.next_value()?);
                }
                let mach = mach.ok_or_else(|| de::Error::missing_field("mach"))?;
                Ok(MachTableSection { mach, columns })
            }
        }
        d.deserialize_map(V)
    }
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
    /// Launch altitude above sea level, in the case's length unit: sets the
    /// atmosphere in atmosphere mode, and the speed of sound of the Mach
    /// number at which a Mach table is read.
    #[serde(default)]
    pub(crate) altitude: f64,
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
    #[serde(default, deserialize_with = "choice")]
    pub(crate) method: sixdof::IntegrationMethod,
    /// Relative tolerance (default 1e-10).
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Absolute tolerance on the scaled state (default 1e-10).
    #[serde(default = "default_atol")]
    pub(crate) atol: f64,
    /// Most steps (default 100000).
    #[serde(default = "default_max_steps")]
    pub(crate) max_steps: u32,
    /// Rk4 steps per output interval (default 16).
    #[serde(default = "default_rk4_steps")]
    pub(crate) rk4_steps_per_output: u32,
    /// `linear-total-angle` (default) or `sine`.
    #[serde(default, deserialize_with = "choice")]
    pub angle_law: AngleLaw,
    /// `constant` (default) or `atmosphere`.
    #[serde(default, deserialize_with = "choice")]
    pub(crate) dynamic_pressure: DynamicPressureMode,
    /// The frame of the equations of motion: `non-rolling` (default, fewer
    /// steps) or `body` (the reference form); docs/model.md §10.1.
    #[serde(default, deserialize_with = "choice")]
    pub(crate) frame: sixdof::Frame,
}

impl Default for SixdofSection {
    fn default() -> Self {
        Self {
            method: sixdof::IntegrationMethod::default(),
            rtol: default_rtol(),
            atol: default_atol(),
            max_steps: default_max_steps(),
            rk4_steps_per_output: default_rk4_steps(),
            angle_law: AngleLaw::default(),
            dynamic_pressure: DynamicPressureMode::default(),
            frame: sixdof::Frame::default(),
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
    pub(crate) beta_deg: f64,
    /// alpha0' (deg/s).
    #[serde(default)]
    pub(crate) alpha_dot_deg_s: f64,
    /// beta0' (deg/s).
    #[serde(default)]
    pub(crate) beta_dot_deg_s: f64,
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

fn default_segments() -> u32 {
    4
}

/// `[theory]`: how the extended theory runs; every key is optional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TheorySection {
    /// Segments of constant coefficients per output interval in the
    /// piecewise theory (docs/model.md §18) [default 4; 1 to 1000].
    #[serde(default = "default_segments")]
    pub(crate) segments_per_output: u32,
}

impl Default for TheorySection {
    fn default() -> Self {
        Self {
            segments_per_output: default_segments(),
        }
    }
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
    #[serde(deserialize_with = "choice")]
    pub units: Units,
    pub vehicle: VehicleSection,
    pub aero: AeroSection,
    pub flight: FlightSection,
    #[serde(default)]
    pub initial: InitialSection,
    pub run: RunSection,
    #[serde(default)]
    pub sixdof: SixdofSection,
    #[serde(default)]
    pub(crate) theory: TheorySection,
    /// `[check]`: regression limits for `tricyclic-compare check`.
    #[serde(default)]
    pub check: Option<CheckSection>,
}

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

/// `[check]`: regression limits for `tricyclic-compare check`, for the run's
/// method (default exact) and, optionally, per method.
///
/// ```toml
/// [check]
/// agreement_percent = 1.5  # where the theory "holds" [default: 1.5, the report's]
/// max_rel = 0.015          # rel_max limit for the run's method
/// max_abs_deg = 0.2        # optional limit on max_abs_deg
/// [check.methods.vaughn-simplified]
/// max_rel = 0.02           # optional limits per method
/// [check.reference]        # optional: limits for check --reference FILE
/// method = "epicyclic"     # the method they apply to [default: --method]
/// max_abs_deg = 0.07       # and/or max_rel
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckSection {
    /// The agreement (rel_max, percent of the peak angle) at which the
    /// theory is said to hold [default: [`REPORT_AGREEMENT_PERCENT`]]: not
    /// a regression limit, the question the page answers.
    #[serde(default)]
    pub agreement_percent: Option<f64>,
    /// Largest allowed rel_max of the run's method.
    pub max_rel: f64,
    /// Largest allowed max_abs_deg of the run's method.
    #[serde(default)]
    pub max_abs_deg: Option<f64>,
    /// Largest allowed rel_max of the extended theory (exact method).
    #[serde(default)]
    pub max_rel_extended: Option<f64>,
    /// Limits per method.
    #[serde(default)]
    pub(crate) methods: BTreeMap<Method, Limits>,
    /// Limits against a reference history (`check --reference`).
    #[serde(default)]
    pub reference: Option<ReferenceLimits>,
}

/// `[check.reference]`: the limits `check --reference FILE` holds the
/// theory to against that history (at least one of the two).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceLimits {
    /// The method they apply to [default: the command's --method].
    #[serde(default)]
    pub method: Option<Method>,
    /// Largest allowed max_abs_deg.
    #[serde(default)]
    pub max_abs_deg: Option<f64>,
    /// Largest allowed rel_max.
    #[serde(default)]
    pub max_rel: Option<f64>,
}

/// The agreement the report claims between its theory and its 6-DOF:
/// "approximately 1.5 %" of the peak angle (rel_max, percent).
pub const REPORT_AGREEMENT_PERCENT: f64 = 1.5;

impl Case {
    /// The agreement (rel_max, percent) at which the theory is said to
    /// hold: `[check] agreement_percent`, else the report's 1.5 %.
    pub fn agreement_percent(&self) -> f64 {
        self.check
            .as_ref()
            .and_then(|c| c.agreement_percent)
            .unwrap_or(REPORT_AGREEMENT_PERCENT)
    }
}

impl CheckSection {
    /// The limits in the order they are checked: the run's method first.
    pub fn all_limits(&self, method: Method) -> Vec<(Method, Limits)> {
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
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every spelling a message lists is one the type itself reads, and the
    /// type reads no other (its own "unknown variant" error lists the same).
    fn names_match<T: Choice + for<'de> Deserialize<'de> + std::fmt::Debug>() {
        use serde::de::value::{Error, StrDeserializer};
        for name in T::NAMES {
            assert!(
                T::deserialize(StrDeserializer::<Error>::new(name)).is_ok(),
                "{name}"
            );
        }
        let e = T::deserialize(StrDeserializer::<Error>::new("no-such-choice")).unwrap_err();
        let e = e.to_string();
        for name in T::NAMES {
            assert!(e.contains(&format!("`{name}`")), "{e}");
        }
        // The unknown one and the listed ones, nothing else.
        assert_eq!(e.matches('`').count(), 2 * (T::NAMES.len() + 1), "{e}");
    }

    #[test]
    fn choice_names_are_the_types_own_spellings() {
        names_match::<Units>();
        names_match::<sixdof::IntegrationMethod>();
        names_match::<AngleLaw>();
        names_match::<sixdof::Frame>();
        names_match::<DynamicPressureMode>();
    }

    #[test]
    fn a_choice_of_the_wrong_type_lists_the_allowed_values() {
        #[derive(Debug, Deserialize)]
        struct T {
            #[serde(deserialize_with = "choice")]
            #[allow(dead_code)]
            method: sixdof::IntegrationMethod,
        }
        let e = toml::from_str::<T>("method = 3").unwrap_err();
        assert!(
            e.message()
                .contains("expected one of `dop853`, `dopri5`, `rk4`"),
            "{e}"
        );
    }
}
