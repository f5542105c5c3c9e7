//! Reading back the types of the model crates that `summary.json` holds
//! (`tricyclic`'s stability indicators, motion class, budget step and
//! model, `sixdof`'s step statistics), which serialize themselves but are
//! not `Deserialize`: each is read by serde's remote derive on its own
//! definition (the compiler holds every field and variant to the type's),
//! or by its name where the type lists its names.
//!
//! The types are written by their own `Serialize`; these are only the
//! readers, for `#[serde(deserialize_with = "...")]`.

use super::cells::real;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer};
use sixdof::StepStats;
use tricyclic::budget::{Model, Step};
use tricyclic::{Classification, ModeStability, Resonance, Shape, Stability, Trend, Validity};

/// A budget step by its name ([`Step::name`]).
pub(crate) fn step<'de, D: Deserializer<'de>>(d: D) -> Result<Step, D::Error> {
    let name = String::deserialize(d)?;
    Step::ALL
        .into_iter()
        .find(|s| s.name() == name)
        .ok_or_else(|| D::Error::custom(format!("unknown budget step `{name}`")))
}

/// A budget step by its name, or null.
pub(crate) fn optional_step<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Step>, D::Error> {
    #[derive(Deserialize)]
    struct Named(#[serde(deserialize_with = "step")] Step);
    Ok(Option::<Named>::deserialize(d)?.map(|n| n.0))
}

/// Budget steps by their names.
pub(crate) fn steps<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Step>, D::Error> {
    #[derive(Deserialize)]
    struct Named(#[serde(deserialize_with = "step")] Step);
    Ok(Vec::<Named>::deserialize(d)?
        .into_iter()
        .map(|n| n.0)
        .collect())
}

/// A model by its name ([`Model::name`]).
pub(crate) fn model<'de, D: Deserializer<'de>>(d: D) -> Result<Model, D::Error> {
    String::deserialize(d)?.parse().map_err(D::Error::custom)
}

/// [`StepStats`].
#[derive(Deserialize)]
#[serde(remote = "StepStats")]
pub(crate) struct StepStatsDef {
    rhs_evals: u64,
    accepted_steps: u64,
    rejected_steps: u64,
}

/// Optional [`StepStats`], for a key left out where there are none.
pub(crate) fn step_stats<'de, D: Deserializer<'de>>(d: D) -> Result<Option<StepStats>, D::Error> {
    #[derive(Deserialize)]
    struct Stats(#[serde(with = "StepStatsDef")] StepStats);
    Ok(Some(Stats::deserialize(d)?.0))
}

#[derive(Deserialize)]
#[serde(remote = "Shape", rename_all = "kebab-case")]
enum ShapeDef {
    Rest,
    Planar,
    Elliptical,
    Circular,
    Epicyclic,
    Tricyclic,
    Aperiodic,
}

#[derive(Deserialize)]
#[serde(remote = "Trend", rename_all = "kebab-case")]
enum TrendDef {
    Decaying,
    Steady,
    Growing,
}

/// [`Classification`].
#[derive(Deserialize)]
#[serde(remote = "Classification")]
pub(crate) struct ClassificationDef {
    #[serde(with = "ShapeDef")]
    shape: Shape,
    #[serde(with = "TrendDef")]
    trend: Trend,
}

#[derive(Deserialize)]
#[serde(remote = "ModeStability")]
struct ModeStabilityDef {
    #[serde(deserialize_with = "real")]
    lambda_per_s: f64,
    #[serde(deserialize_with = "real")]
    omega_rad_s: f64,
    damped: bool,
}

/// The two modes of [`Stability::modes`].
fn modes<'de, D: Deserializer<'de>>(d: D) -> Result<[ModeStability; 2], D::Error> {
    #[derive(Deserialize)]
    struct Mode(#[serde(with = "ModeStabilityDef")] ModeStability);
    let [a, b] = <[Mode; 2]>::deserialize(d)?;
    Ok([a.0, b.0])
}

#[derive(Deserialize)]
#[serde(remote = "Resonance")]
struct ResonanceDef {
    #[serde(deserialize_with = "real")]
    p_over_omega1: f64,
    #[serde(deserialize_with = "real")]
    trim_amplification: f64,
}

#[derive(Deserialize)]
#[serde(remote = "Validity")]
struct ValidityDef {
    #[serde(deserialize_with = "real")]
    lambda_over_omega: f64,
    #[serde(deserialize_with = "real")]
    damping_in_radical: f64,
    #[serde(deserialize_with = "real")]
    binomial: f64,
}

/// [`Stability`].
#[derive(Deserialize)]
#[serde(remote = "Stability")]
pub(crate) struct StabilityDef {
    s_g: Option<f64>,
    #[serde(deserialize_with = "real")]
    r_squared: f64,
    tau: Option<f64>,
    s_d: Option<f64>,
    s_d_criterion: Option<bool>,
    statically_stable: bool,
    gyroscopically_stable: bool,
    #[serde(deserialize_with = "modes")]
    modes: [ModeStability; 2],
    dynamically_stable: bool,
    #[serde(with = "ResonanceDef")]
    resonance: Resonance,
    #[serde(with = "ValidityDef")]
    validity: Validity,
}
