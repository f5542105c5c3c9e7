//! The sweep file's schema: [`SweepFile`], its [`AxisSpec`]s (a path and one
//! [`Axis`]) and [`Sampling`], with the checks that need no base case.

use super::{MAX_POINTS, MAX_SAMPLE_VALUES, MAX_SAMPLES};
use flight::Num;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use tricyclic::Method;

/// How one axis sets its field: exactly one of the sweep file's `values`,
/// `linspace`, `logspace`, `random` or `latin` keys.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Axis {
    /// `values = [...]`: explicit values (numbers, strings or booleans).
    Values(Vec<toml::Value>),
    /// `linspace = [start, stop, num]`: evenly spaced, both ends included.
    Linspace {
        /// First value.
        start: f64,
        /// Last value.
        stop: f64,
        /// Number of values, 1 to [`MAX_POINTS`].
        num: usize,
    },
    /// `logspace = [start, stop, num]`: geometrically spaced, start and stop > 0.
    Logspace {
        /// First value.
        start: f64,
        /// Last value.
        stop: f64,
        /// Number of values, 1 to [`MAX_POINTS`].
        num: usize,
    },
    /// `random = [low, high]`: uniform samples (needs `[sampling]`).
    Random {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// `latin = [low, high]`: Latin-hypercube samples (needs `[sampling]`).
    Latin {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
}

impl Axis {
    /// The key of this kind in the sweep file.
    pub(crate) fn kind(&self) -> &'static str {
        match self {
            Axis::Values(_) => "values",
            Axis::Linspace { .. } => "linspace",
            Axis::Logspace { .. } => "logspace",
            Axis::Random { .. } => "random",
            Axis::Latin { .. } => "latin",
        }
    }

    /// Whether the axis is drawn per sample (random or Latin hypercube).
    pub(crate) fn is_sampled(&self) -> bool {
        matches!(self, Axis::Random { .. } | Axis::Latin { .. })
    }
}

/// What the figures divide an axis's values by (`per = "..."`): the axis
/// is drawn in multiples of it, while points.csv and sweep.json keep the
/// axis's own values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Per {
    /// `per = "omega1"`: the base case's nutation frequency w1 (rad/s),
    /// from its exact roots at its own spin, for an axis in rad/s: a spin
    /// is then drawn as p/w1, roll resonance at 1.
    Omega1,
}

impl Per {
    /// The key's value in the sweep file.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Per::Omega1 => "omega1",
        }
    }
}

/// The suffix of a case path in rad/s, which `per = "omega1"` needs.
const RAD_S: &str = "_rad_s";

/// One axis of a sweep file: the case field it sets and how.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(try_from = "RawAxis", into = "RawAxis")]
pub(crate) struct AxisSpec {
    /// Dotted path of the case field, e.g. `initial.alpha_deg`.
    pub(crate) path: String,
    /// Its values.
    pub(crate) axis: Axis,
    /// What the figures draw the axis over (`per`), if anything.
    pub(crate) per: Option<Per>,
}

/// An axis table as written: a path and one of five optional keys.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawAxis {
    path: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    values: Option<Vec<toml::Value>>,
    // The ranges as arrays of any values, so that a range of the wrong
    // length or with a value of the wrong type is refused with the axis and
    // the rule named ([`range`]), not a parser's message about tuples.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    linspace: Option<Vec<toml::Value>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    logspace: Option<Vec<toml::Value>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    random: Option<Vec<toml::Value>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    latin: Option<Vec<toml::Value>>,
    // Any string, so that a wrong one is refused naming the axis and the
    // values allowed ([`per`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    per: Option<String>,
}

/// The shape of a `linspace` or `logspace`.
const SPACE_SHAPE: [&str; 3] = ["start", "stop", "num"];
/// The shape of a `random` or `latin` range.
const SAMPLED_SHAPE: [&str; 2] = ["low", "high"];

/// A range of the shape `names` (`[start, stop, num]` or `[low, high]`):
/// its bounds as numbers (an integer counts) and, for three names, its
/// count as a whole number >= 0.
fn range(
    path: &str,
    kind: &'static str,
    values: &[toml::Value],
    names: &[&'static str],
) -> Result<(f64, f64, u64), SpecError> {
    if values.len() != names.len() {
        return Err(SpecError::Shape {
            path: path.to_owned(),
            kind,
            shape: format!("[{}]", names.join(", ")),
            got: values.len(),
        });
    }
    let bad = |i: usize, rule: &'static str| SpecError::RangeValue {
        path: path.to_owned(),
        kind,
        name: names[i],
        rule,
        got: shorten_value(&values[i]),
    };
    let number = |i: usize| match &values[i] {
        toml::Value::Float(x) => Ok(*x),
        toml::Value::Integer(n) => Ok(*n as f64),
        _ => Err(bad(i, "a number")),
    };
    let (a, b) = (number(0)?, number(1)?);
    let num = match values.get(2) {
        None => 0,
        Some(toml::Value::Integer(n)) if *n >= 0 => *n as u64,
        Some(_) => return Err(bad(2, "a whole number >= 1")),
    };
    Ok((a, b, num))
}

/// A value as a message quotes it, extreme numbers in their short form.
fn shorten_value(v: &toml::Value) -> String {
    case::shorten_numbers(&v.to_string())
}

/// Why a sweep file's axes or sampling are refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum SpecError {
    /// A range's `num` outside 1 to [`MAX_POINTS`].
    #[error("axis `{path}`: {kind} num must be between 1 and {MAX_POINTS}, got {num}")]
    Count {
        /// The axis path.
        path: String,
        /// `linspace` or `logspace`.
        kind: &'static str,
        /// The count given.
        num: u64,
    },
    /// A range bound, or the span between the bounds, is not finite.
    #[error(
        "axis `{path}`: {kind} bounds and the span between them must be finite, got {} and {}",
        Num(*.low),
        Num(*.high)
    )]
    NotFinite {
        /// The axis path.
        path: String,
        /// The kind of range.
        kind: &'static str,
        /// The first bound.
        low: f64,
        /// The second bound.
        high: f64,
    },
    /// A range of the wrong length.
    #[error("axis `{path}`: {kind} must be {shape}, got {got} values")]
    Shape {
        /// The axis path.
        path: String,
        /// The kind of range.
        kind: &'static str,
        /// Its shape, e.g. `[start, stop, num]`.
        shape: String,
        /// How many values were given.
        got: usize,
    },
    /// A range's value of the wrong type.
    #[error("axis `{path}`: {kind} {name} must be {rule}, got {got}")]
    RangeValue {
        /// The axis path.
        path: String,
        /// The kind of range.
        kind: &'static str,
        /// Which value: `start`, `stop`, `num`, `low` or `high`.
        name: &'static str,
        /// What it must be.
        rule: &'static str,
        /// The value given.
        got: String,
    },
    /// Not exactly one of the five kinds.
    #[error("axis `{path}`: give exactly one of values, linspace, logspace, random, latin")]
    OneKind {
        /// The axis path.
        path: String,
    },
    /// `values = []`.
    #[error("axis `{path}`: values is empty")]
    EmptyValues {
        /// The axis path.
        path: String,
    },
    /// A value that is not finite.
    #[error("axis `{path}`: every value must be finite, got {}", Num(*.value))]
    ValueNotFinite {
        /// The axis path.
        path: String,
        value: f64,
    },
    /// A logspace bound <= 0.
    #[error(
        "axis `{path}`: logspace start and stop must be > 0, got {} and {}",
        Num(*.start),
        Num(*.stop)
    )]
    LogspaceNotPositive {
        /// The axis path.
        path: String,
        start: f64,
        stop: f64,
    },
    /// `per` with a value other than `omega1`.
    #[error(
        "axis `{path}`: per must be \"omega1\" (the axis over the base case's nutation frequency), got {got:?}"
    )]
    UnknownPer {
        /// The axis path.
        path: String,
        /// The value given.
        got: String,
    },
    /// `per = "omega1"` on an axis that is not in rad/s.
    #[error(
        "axis `{path}`: per = \"omega1\" draws the axis over the nutation frequency w1 (rad/s), \
         so it needs an axis in rad/s, a path ending in {RAD_S} such as flight.spin_rad_s"
    )]
    PerNotRadS {
        /// The axis path.
        path: String,
    },
    /// A sampled range with low >= high.
    #[error("axis `{path}`: {kind} needs low < high, got [{}, {}]", Num(*.low), Num(*.high))]
    NotIncreasing {
        /// The axis path.
        path: String,
        /// `random` or `latin`.
        kind: &'static str,
        low: f64,
        high: f64,
    },
    /// A name that is not one plain path component.
    #[error(
        "name `{name}` must be 1 to 255 letters, digits, '.', '_' or '-', not starting with '.'"
    )]
    UnsafeName { name: String },
    /// `axes = []`.
    #[error("axes must have at least one axis")]
    NoAxes,
    /// One path on two axes.
    #[error("axis `{path}` is given twice")]
    Twice { path: String },
    /// One axis's path inside another's.
    #[error("axes `{first}` and `{second}`: one is inside the other")]
    Nested {
        /// The earlier axis.
        first: String,
        /// The later axis.
        second: String,
    },
    /// Sampled axes without `[sampling]`.
    #[error("random and latin axes need a [sampling] table with num and seed")]
    NoSampling,
    /// `[sampling]` with no axis to sample.
    #[error(
        "[sampling] is given but no axis is random or latin; remove it, or give an axis random or latin"
    )]
    SamplingUnused,
    /// `sampling.num` outside 1 to [`MAX_SAMPLES`].
    #[error("sampling.num must be between 1 and {MAX_SAMPLES}, got {num}")]
    SamplingNum {
        /// The count given.
        num: u64,
    },
    /// More sampled values than [`MAX_SAMPLE_VALUES`].
    #[error(
        "sampling.num ({num}) times the {sampled} random and latin axes exceeds \
         {MAX_SAMPLE_VALUES} sampled values"
    )]
    TooManySamples {
        /// `sampling.num`.
        num: u64,
        /// The number of sampled axes.
        sampled: u64,
    },
}

/// A range's `num`, 1 to [`MAX_POINTS`].
fn count(path: &str, kind: &'static str, num: u64) -> Result<usize, SpecError> {
    if num == 0 || num > MAX_POINTS as u64 {
        return Err(SpecError::Count {
            path: path.to_owned(),
            kind,
            num,
        });
    }
    Ok(num as usize)
}

/// A range's bounds: finite, and so is the span between them (a range from
/// -1e308 to 1e308 has an infinite span, and its values would not be finite).
fn finite(path: &str, kind: &'static str, a: f64, b: f64) -> Result<(), SpecError> {
    if !(a.is_finite() && b.is_finite() && (b - a).is_finite()) {
        return Err(SpecError::NotFinite {
            path: path.to_owned(),
            kind,
            low: a,
            high: b,
        });
    }
    Ok(())
}

/// The axis `path`'s `per`, if given: a known value, on an axis in rad/s.
fn per(path: &str, per: Option<String>) -> Result<Option<Per>, SpecError> {
    let Some(got) = per else {
        return Ok(None);
    };
    if got != Per::Omega1.name() {
        return Err(SpecError::UnknownPer {
            path: path.to_owned(),
            got,
        });
    }
    if !path.ends_with(RAD_S) {
        return Err(SpecError::PerNotRadS {
            path: path.to_owned(),
        });
    }
    Ok(Some(Per::Omega1))
}

impl TryFrom<RawAxis> for AxisSpec {
    type Error = SpecError;

    fn try_from(raw: RawAxis) -> Result<Self, SpecError> {
        let per = per(&raw.path, raw.per)?;
        let path = raw.path;
        let given = [
            raw.values.is_some(),
            raw.linspace.is_some(),
            raw.logspace.is_some(),
            raw.random.is_some(),
            raw.latin.is_some(),
        ];
        if given.iter().filter(|g| **g).count() != 1 {
            return Err(SpecError::OneKind { path });
        }
        let axis = if let Some(v) = raw.values {
            if v.is_empty() {
                return Err(SpecError::EmptyValues { path });
            }
            if let Some(x) = v
                .iter()
                .find_map(|x| x.as_float().filter(|x| !x.is_finite()))
            {
                return Err(SpecError::ValueNotFinite { path, value: x });
            }
            Axis::Values(v)
        } else if let Some(v) = raw.linspace {
            let (start, stop, num) = range(&path, "linspace", &v, &SPACE_SHAPE)?;
            finite(&path, "linspace", start, stop)?;
            let num = count(&path, "linspace", num)?;
            Axis::Linspace { start, stop, num }
        } else if let Some(v) = raw.logspace {
            let (start, stop, num) = range(&path, "logspace", &v, &SPACE_SHAPE)?;
            finite(&path, "logspace", start, stop)?;
            if !(start > 0.0 && stop > 0.0) {
                return Err(SpecError::LogspaceNotPositive { path, start, stop });
            }
            let num = count(&path, "logspace", num)?;
            Axis::Logspace { start, stop, num }
        } else {
            let (kind, v) = match (raw.random, raw.latin) {
                (Some(r), _) => ("random", r),
                (_, Some(l)) => ("latin", l),
                _ => unreachable!("exactly one kind is given"),
            };
            let (low, high, _) = range(&path, kind, &v, &SAMPLED_SHAPE)?;
            finite(&path, kind, low, high)?;
            if low >= high {
                return Err(SpecError::NotIncreasing {
                    path,
                    kind,
                    low,
                    high,
                });
            }
            if kind == "random" {
                Axis::Random { low, high }
            } else {
                Axis::Latin { low, high }
            }
        };
        Ok(Self { path, axis, per })
    }
}

impl From<AxisSpec> for RawAxis {
    fn from(spec: AxisSpec) -> Self {
        let mut raw = RawAxis {
            path: spec.path,
            per: spec.per.map(|p| p.name().to_owned()),
            ..RawAxis::default()
        };
        let space = |start, stop, num: usize| {
            Some(vec![
                toml::Value::Float(start),
                toml::Value::Float(stop),
                toml::Value::Integer(i64::try_from(num).unwrap_or(i64::MAX)),
            ])
        };
        let sampled = |low, high| Some(vec![toml::Value::Float(low), toml::Value::Float(high)]);
        match spec.axis {
            Axis::Values(v) => raw.values = Some(v),
            Axis::Linspace { start, stop, num } => raw.linspace = space(start, stop, num),
            Axis::Logspace { start, stop, num } => raw.logspace = space(start, stop, num),
            Axis::Random { low, high } => raw.random = sampled(low, high),
            Axis::Latin { low, high } => raw.latin = sampled(low, high),
        }
        raw
    }
}

/// `[sampling]`: how many random or Latin-hypercube samples, from which seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Sampling {
    /// Number of samples, 1 to [`MAX_SAMPLES`].
    pub(crate) num: u64,
    /// Seed of the generator.
    pub(crate) seed: u64,
}

#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SweepFile {
    /// Short name: the default output directory `results/sweeps/<name>`, so
    /// a [safe name](is_safe_name).
    pub(crate) name: String,
    /// What the sweep maps.
    #[serde(default)]
    pub(crate) description: String,
    /// The base case, relative to the sweep file (empty where the sweep
    /// is given its base case as a case, [`super::Sweep::from_table`]).
    #[serde(default)]
    pub(crate) base: PathBuf,
    /// The method whose error the plots show.
    #[serde(default = "default_method")]
    pub(crate) method: Method,
    pub(crate) axes: Vec<AxisSpec>,
    /// Sampling of random and Latin-hypercube axes.
    #[serde(default)]
    pub(crate) sampling: Option<Sampling>,
}

fn default_method() -> Method {
    Method::Exact
}

/// The line (from 1) of the sweep file `text` that an error of
/// [`SweepFile::check`] is about: the axis's `path = "..."` line (the later
/// axis's, for two), the `[sampling]` header, or the `name` line; `None`
/// for an error about the whole file (no axes).
pub(crate) fn line_of(text: &str, e: &SpecError) -> Option<usize> {
    let find = |want: &dyn Fn(&str) -> bool| {
        text.lines()
            .enumerate()
            .filter(|(_, l)| want(l.split('#').next().unwrap_or("").trim()))
            .map(|(i, _)| i + 1)
            .last()
    };
    let key_is = |key: &'static str| {
        move |l: &str| {
            l.split_once('=')
                .is_some_and(|(k, _)| k.trim().trim_matches('"') == key)
        }
    };
    let path_line = |path: &str| {
        let quoted = format!("{path:?}");
        find(&|l: &str| key_is("path")(l) && l.contains(&quoted))
    };
    match e {
        SpecError::Twice { path } => path_line(path),
        SpecError::Nested { second, .. } => path_line(second),
        SpecError::UnsafeName { .. } => find(&key_is("name")),
        SpecError::NoSampling => text
            .lines()
            .position(|l| {
                let l = l.split('#').next().unwrap_or("").trim();
                key_is("random")(l) || key_is("latin")(l)
            })
            .map(|i| i + 1),
        SpecError::SamplingUnused
        | SpecError::SamplingNum { .. }
        | SpecError::TooManySamples { .. } => find(&|l: &str| l == "[sampling]"),
        _ => None,
    }
}

/// A name that is one plain path component: 1 to 255 letters, digits, `.`,
/// `_` and `-`, not starting with `.`.
pub(crate) fn is_safe_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= 255
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
}

impl SweepFile {
    /// The checks of the file alone: a safe name, at least one axis, no path
    /// twice (or inside another axis's path), a `[sampling]` table when
    /// needed and within [`MAX_SAMPLES`] (and [`MAX_SAMPLE_VALUES`] over all
    /// sampled axes).
    pub(crate) fn check(&self) -> Result<(), SpecError> {
        if !is_safe_name(&self.name) {
            return Err(SpecError::UnsafeName {
                name: self.name.clone(),
            });
        }
        if self.axes.is_empty() {
            return Err(SpecError::NoAxes);
        }
        for (i, a) in self.axes.iter().enumerate() {
            for b in &self.axes[..i] {
                // `aero.deck.cm[0][1]` is inside `aero.deck.cm` too.
                let nested = case::table::inside;
                if a.path == b.path {
                    return Err(SpecError::Twice {
                        path: a.path.clone(),
                    });
                }
                if nested(&a.path, &b.path) || nested(&b.path, &a.path) {
                    return Err(SpecError::Nested {
                        first: b.path.clone(),
                        second: a.path.clone(),
                    });
                }
            }
        }
        if self.axes.iter().any(|a| a.axis.is_sampled()) {
            let Some(s) = self.sampling else {
                return Err(SpecError::NoSampling);
            };
            if s.num == 0 || s.num > MAX_SAMPLES as u64 {
                return Err(SpecError::SamplingNum { num: s.num });
            }
            let sampled = self.axes.iter().filter(|a| a.axis.is_sampled()).count() as u64;
            if s.num.saturating_mul(sampled) > MAX_SAMPLE_VALUES as u64 {
                return Err(SpecError::TooManySamples {
                    num: s.num,
                    sampled,
                });
            }
        } else if self.sampling.is_some() {
            return Err(SpecError::SamplingUnused);
        }
        Ok(())
    }
}
