//! The unknowns of an identification and the 6-DOF's prediction of each
//! flight's measured angles at given values of them (docs/model.md §22).
//!
//! The unknowns are the shared coefficients (the fit file's `free`, in its
//! order) followed by each flight's own initial state (its `free_initial`,
//! flight by flight). A flight's prediction at a vector of unknowns is its
//! case table with the shared values and its own initial values set at
//! their paths, validated as any case, run by the 6-DOF at the history's
//! own times (from launch, t = 0) and read as the non-rolling alpha and
//! beta that a `sixdof --csv` history holds. The residual of an
//! observation is the measured angle minus the predicted one, in rad,
//! alpha before beta, observation by observation and flight by flight;
//! a missing angle has no residual.

use super::spec::{LoadedFlight, Spec, value_at};
use anyhow::{Result, bail};
use case::ValidCase;
use case::table::{schema_check, set_path};
use flight::{OutputTimes, TimeList};
use rayon::prelude::*;
use sixdof::{StepSequence, Steps};
use std::fmt;

/// The most unknowns a fit holds.
pub(crate) const MAX_UNKNOWNS: usize = 200;
/// The most entries of the sensitivity matrix (160 MB).
pub(crate) const MAX_SENSITIVITIES: usize = 20_000_000;

/// The fewest angles per unknown of a window of the continuation.
pub(crate) const WINDOW_ANGLES_PER_UNKNOWN: usize = 10;

/// One unknown of the fit.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Unknown {
    /// Its name in reports: the path of a shared coefficient, or
    /// `flight[k].alpha_deg` for an initial value.
    pub(crate) name: String,
    /// The case path it sets.
    pub(crate) path: String,
    /// Its flight (`None` for a shared coefficient).
    pub(crate) flight: Option<usize>,
    /// The value the iteration starts from.
    pub(crate) start: f64,
    /// Where the start comes from.
    pub(crate) start_from: StartFrom,
    /// The size below which its difference step does not shrink (its
    /// natural unit: 1 for a coefficient, 1 deg, 10 deg/s, 1 rad/s).
    pub(crate) floor: f64,
}

/// Where an unknown's start value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum StartFrom {
    /// The mean of the flights' linear-theory fits.
    LinearFit,
    /// The (first) flight's case.
    Case,
}

impl StartFrom {
    /// Its name in reports.
    pub(crate) fn name(self) -> &'static str {
        match self {
            StartFrom::LinearFit => "linear fit",
            StartFrom::Case => "case",
        }
    }
}

/// Why the 6-DOF could not predict a flight at a trial point.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TrialFailure {
    /// The flight (its index in the fit file).
    pub(crate) flight: usize,
    /// Why: the case rule broken or the 6-DOF's failure.
    pub(crate) reason: String,
}

impl fmt::Display for TrialFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "flight[{}]: {}", self.flight, self.reason)
    }
}

impl std::error::Error for TrialFailure {}

/// One flight's part of the problem.
#[derive(Debug, Clone)]
struct FlightPart {
    /// The 6-DOF's output times: the observations' times, after t = 0.
    times: OutputTimes,
    /// Whether t = 0 was put before the observations (and its sample is
    /// not one).
    launch_added: bool,
    /// The first residual of the flight in the whole vector.
    offset: usize,
    /// How many residuals it has.
    len: usize,
    /// The unknowns it depends on: the shared ones, then its own.
    unknowns: Vec<usize>,
}

/// The least-squares problem: the unknowns and every flight's data.
#[derive(Debug)]
pub(crate) struct Problem<'a> {
    /// The loaded fit file.
    pub(crate) spec: &'a Spec,
    /// The unknowns, shared ones first.
    pub(crate) unknowns: Vec<Unknown>,
    /// How many are shared.
    pub(crate) shared: usize,
    parts: Vec<FlightPart>,
    data: Vec<f64>,
}

impl FlightPart {
    /// Flight `f`'s part over its first `kept` observations, its angles
    /// appended to `data`.
    fn new(
        f: &LoadedFlight,
        data: &mut Vec<f64>,
        unknowns: Vec<usize>,
        kept: usize,
    ) -> Result<Self> {
        let obs = &f.history.observations[..kept];
        let at = f.history.path.display();
        let launch_added = obs.first().is_none_or(|o| o.t_s > 0.0);
        let times: Vec<f64> = launch_added
            .then_some(0.0)
            .into_iter()
            .chain(obs.iter().map(|o| o.t_s))
            .collect();
        let times = TimeList::new(times).map_err(|e| anyhow::anyhow!("{at}: times: {e}"))?;
        let offset = data.len();
        for o in obs {
            data.extend(o.alpha_rad);
            data.extend(o.beta_rad);
        }
        Ok(FlightPart {
            times: OutputTimes::List(times),
            launch_added,
            offset,
            len: data.len() - offset,
            unknowns,
        })
    }
}

/// The natural unit of an initial value (see [`Unknown::floor`]).
fn initial_floor(path: &str) -> f64 {
    match path {
        "initial.alpha_dot_deg_s" | "initial.beta_dot_deg_s" => 10.0,
        _ => 1.0,
    }
}

/// A flight's case with its defaults filled in, as a table.
fn filled(flight: &LoadedFlight) -> Result<toml::Value> {
    Ok(toml::Value::try_from(flight.case.case())?)
}

impl<'a> Problem<'a> {
    /// The problem of `spec` with the shared coefficients starting at
    /// `shared_starts` (`None`: the first flight's case value).
    pub(crate) fn new(spec: &'a Spec, shared_starts: &[Option<f64>]) -> Result<Self> {
        let first = filled(&spec.flights[0])?;
        let mut unknowns = Vec::new();
        for (path, start) in spec.file.free.iter().zip(shared_starts) {
            let (start, start_from) = match start {
                Some(v) => (*v, StartFrom::LinearFit),
                // The load probed it as a number field; absent, it is 0.
                None => (value_at(&first, path).unwrap_or(0.0), StartFrom::Case),
            };
            unknowns.push(Unknown {
                name: path.clone(),
                path: path.clone(),
                flight: None,
                start,
                start_from,
                floor: 1.0,
            });
        }
        let shared = unknowns.len();
        let mut parts = Vec::new();
        let mut data = Vec::new();
        for (k, f) in spec.flights.iter().enumerate() {
            let case = filled(f)?;
            let own: Vec<usize> = f
                .free_initial
                .iter()
                .map(|q| {
                    unknowns.push(Unknown {
                        name: format!("flight[{k}].{}", q.name()),
                        path: q.path().to_owned(),
                        flight: Some(k),
                        start: value_at(&case, q.path()).unwrap_or(0.0),
                        start_from: StartFrom::Case,
                        floor: initial_floor(q.path()),
                    });
                    unknowns.len() - 1
                })
                .collect();
            let own: Vec<usize> = (0..shared).chain(own).collect();
            parts.push(FlightPart::new(
                f,
                &mut data,
                own,
                f.history.observations.len(),
            )?);
        }
        if unknowns.len() > MAX_UNKNOWNS
            || data.len().saturating_mul(unknowns.len()) > MAX_SENSITIVITIES
        {
            bail!(
                "{} unknowns and {} measured angles: the fit holds at most {MAX_UNKNOWNS} unknowns and {MAX_SENSITIVITIES} sensitivities (angles times unknowns); fit fewer flights at once, or thin the histories",
                unknowns.len(),
                data.len()
            );
        }
        if data.len() <= unknowns.len() {
            bail!(
                "the flights have {} measured angles, too few for the fit's {} unknowns ({} shared, {} initial): give more observations or free fewer values",
                data.len(),
                unknowns.len(),
                shared,
                unknowns.len() - shared
            );
        }
        Ok(Self {
            spec,
            unknowns,
            shared,
            parts,
            data,
        })
    }

    /// The problem over the first `fraction` (in (0, 1]) of each flight's
    /// time span: the observations from its first time to that fraction of
    /// the way to its last, with the same unknowns. `None` when it would
    /// have fewer than [`WINDOW_ANGLES_PER_UNKNOWN`] angles per unknown (a
    /// window that short determines little, and its fit can move the
    /// unknowns it does not determine anywhere).
    pub(crate) fn window(&self, fraction: f64) -> Option<Self> {
        let mut data = Vec::new();
        let mut parts = Vec::with_capacity(self.parts.len());
        for (f, part) in self.spec.flights.iter().zip(&self.parts) {
            let obs = &f.history.observations;
            let (first, last) = (obs.first()?.t_s, obs.last()?.t_s);
            let end = first + fraction * (last - first);
            let kept = obs.partition_point(|o| o.t_s <= end).max(1);
            parts.push(FlightPart::new(f, &mut data, part.unknowns.clone(), kept).ok()?);
        }
        (data.len() >= WINDOW_ANGLES_PER_UNKNOWN * self.unknowns.len()).then(|| Self {
            spec: self.spec,
            unknowns: self.unknowns.clone(),
            shared: self.shared,
            parts,
            data,
        })
    }

    /// The number of flights.
    pub(crate) fn flights(&self) -> usize {
        self.parts.len()
    }

    /// The measured angles (rad), in residual order.
    pub(crate) fn data(&self) -> &[f64] {
        &self.data
    }

    /// The residual range of flight `k`.
    pub(crate) fn range(&self, k: usize) -> std::ops::Range<usize> {
        let p = &self.parts[k];
        p.offset..p.offset + p.len
    }

    /// The unknowns flight `k` depends on.
    pub(crate) fn unknowns_of(&self, k: usize) -> &[usize] {
        &self.parts[k].unknowns
    }

    /// The starting vector.
    pub(crate) fn start(&self) -> Vec<f64> {
        self.unknowns.iter().map(|u| u.start).collect()
    }

    /// Flight `k`'s case at the unknowns `x`, validated.
    pub(crate) fn case(&self, k: usize, x: &[f64]) -> Result<ValidCase, TrialFailure> {
        let fail = |reason: String| TrialFailure { flight: k, reason };
        let mut v = self.spec.flights[k].base.clone();
        for &j in &self.parts[k].unknowns {
            let u = &self.unknowns[j];
            set_path(&mut v, &u.path, toml::Value::Float(x[j]))
                .map_err(|e| fail(format!("{}: {e}", u.path)))?;
        }
        let case = schema_check(v).map_err(|e| fail(e.to_string()))?;
        ValidCase::new(case).map_err(|e| fail(e.to_string()))
    }

    /// Flight `k`'s predicted angles (rad) at the unknowns `x`, in
    /// residual order, and the 6-DOF's steps when `steps` records them.
    pub(crate) fn predict(
        &self,
        k: usize,
        x: &[f64],
        steps: Steps<'_>,
    ) -> Result<Prediction, TrialFailure> {
        let part = &self.parts[k];
        let run = self.run(k, x, &part.times, steps)?;
        let mut samples = run.samples;
        // The launch point the run starts from is not an observation.
        if part.launch_added {
            samples.remove(0);
        }
        let part = &self.parts[k];
        let mut out = Vec::with_capacity(part.len);
        for (o, s) in self.spec.flights[k]
            .history
            .observations
            .iter()
            .zip(&samples)
        {
            if o.alpha_rad.is_some() {
                out.push(s.alpha_rad);
            }
            if o.beta_rad.is_some() {
                out.push(s.beta_rad);
            }
        }
        if out.len() != part.len || out.iter().any(|v| !v.is_finite()) {
            return Err(TrialFailure {
                flight: k,
                reason: "the 6-DOF's angles are not finite at every observation".to_owned(),
            });
        }
        Ok(Prediction {
            angles: out,
            steps: run.steps,
        })
    }

    /// Flight `k`'s 6-DOF samples at the unknowns `x`, at its
    /// observations.
    pub(crate) fn samples_at_data(
        &self,
        k: usize,
        x: &[f64],
    ) -> Result<Vec<sixdof::Sample>, TrialFailure> {
        let part = &self.parts[k];
        let mut samples = self.run(k, x, &part.times, Steps::Adaptive)?.samples;
        // The launch point the run starts from is not an observation.
        if part.launch_added {
            samples.remove(0);
        }
        Ok(samples)
    }

    /// Flight `k`'s 6-DOF samples at the unknowns `x`, at `times` from
    /// launch.
    pub(crate) fn samples_at(
        &self,
        k: usize,
        x: &[f64],
        times: &OutputTimes,
    ) -> Result<Vec<sixdof::Sample>, TrialFailure> {
        Ok(self.run(k, x, times, Steps::Adaptive)?.samples)
    }

    /// Flight `k`'s 6-DOF run at the unknowns `x`, sampled at `times`,
    /// its steps chosen as `steps` says.
    fn run(
        &self,
        k: usize,
        x: &[f64],
        times: &OutputTimes,
        steps: Steps<'_>,
    ) -> Result<sixdof::Run, TrialFailure> {
        let case = self.case(k, x)?;
        case.simulator()
            .run_with_steps(times, steps)
            .map_err(|e| TrialFailure {
                flight: k,
                reason: format!("the 6-DOF run: {e}"),
            })
    }

    /// Every flight's predicted angles at `x` (in parallel), in residual
    /// order: adaptive runs whose steps are recorded when `along` is
    /// `None`, or runs along each flight's given steps.
    pub(crate) fn predict_all(
        &self,
        x: &[f64],
        along: Option<&[Option<StepSequence>]>,
    ) -> Result<(Vec<f64>, Vec<Option<StepSequence>>), TrialFailure> {
        let parts: Vec<Prediction> = (0..self.flights())
            .into_par_iter()
            .map(|k| self.predict(k, x, steps_of(along, k)))
            .collect::<Result<_, _>>()?;
        let mut angles = Vec::with_capacity(self.data.len());
        let mut steps = Vec::with_capacity(parts.len());
        for p in parts {
            angles.extend(p.angles);
            steps.push(p.steps);
        }
        Ok((angles, steps))
    }
}

/// A flight's predicted angles, and the steps of its run when recorded.
#[derive(Debug, Clone)]
pub(crate) struct Prediction {
    /// The angles (rad), in residual order.
    pub(crate) angles: Vec<f64>,
    /// The run's steps (recorded runs of DOP853 only).
    pub(crate) steps: Option<StepSequence>,
}

/// How flight `k` is run: along its steps in `along` where it has some,
/// else adaptively with its steps recorded.
pub(crate) fn steps_of(along: Option<&[Option<StepSequence>]>, k: usize) -> Steps<'_> {
    match along.and_then(|a| a.get(k)).and_then(Option::as_ref) {
        Some(sequence) => Steps::Along(sequence),
        None => Steps::Record,
    }
}
