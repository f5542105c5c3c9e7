//! The unknowns of an identification and the 6-DOF's prediction of each
//! flight's measurements at given values of them (docs/model.md §22).
//!
//! The unknowns are the shared coefficients (the fit file's `free`, in its
//! order) followed by each flight's own initial state (its `free_initial`,
//! flight by flight). A flight's prediction at a vector of unknowns is its
//! case table with the shared values and its own initial values set at
//! their paths, validated as any case, run by the 6-DOF at the history's
//! own times (from launch, t = 0) and read in the history's own form: the
//! non-rolling alpha and beta, the total-angle form xi_6, or the body
//! axis's pitch and yaw in the inertial axes (`case::history::AngleForm`),
//! and the position. The residual of a measurement is the measured value
//! minus the predicted one over its channel's noise sigma (angles in rad,
//! positions in the case's length unit): the form's first angle, its
//! second, then X, Y, Z, station by station and flight by flight; a value
//! not measured has no residual. [`Problem::data`] holds the measurements
//! over their sigmas, so that the sum of squares is the weighted one.

use super::channels::{Channel, EXACT_RMS_RAD, Sigmas, measured, predicted, scale};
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

/// The fewest measured values per unknown of a window of the continuation.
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
    /// How many of the history's stations it holds (a window holds the
    /// first ones).
    records: usize,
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
    /// Each flight's noise per channel.
    sigmas: Vec<Sigmas>,
    /// The measurements (rad, length), in residual order.
    raw: Vec<f64>,
    /// Each residual's channel.
    channels: Vec<Channel>,
    /// Each residual's weight 1 / sigma.
    weights: Vec<f64>,
    /// The measurements over their sigmas.
    data: Vec<f64>,
}

impl FlightPart {
    /// Flight `f`'s part over its first `kept` stations, its measurements
    /// and their channels appended to `raw` and `channels`.
    fn new(
        f: &LoadedFlight,
        (raw, channels): (&mut Vec<f64>, &mut Vec<Channel>),
        unknowns: Vec<usize>,
        kept: usize,
    ) -> Result<Self> {
        let records = &f.history.records[..kept];
        let at = f.history.path.display();
        let launch_added = records.first().is_none_or(|r| r.t_s > 0.0);
        let times: Vec<f64> = launch_added
            .then_some(0.0)
            .into_iter()
            .chain(records.iter().map(|r| r.t_s))
            .collect();
        let times = TimeList::new(times).map_err(|e| anyhow::anyhow!("{at}: times: {e}"))?;
        let offset = raw.len();
        for r in records {
            for (c, v) in measured(r) {
                raw.push(v);
                channels.push(c);
            }
        }
        Ok(FlightPart {
            times: OutputTimes::List(times),
            launch_added,
            offset,
            len: raw.len() - offset,
            unknowns,
            records: kept,
        })
    }
}

/// `raw` over the sigma of each residual's channel in its flight: the
/// weights and the weighted data.
fn weigh(
    parts: &[FlightPart],
    sigmas: &[Sigmas],
    raw: &[f64],
    channels: &[Channel],
) -> (Vec<f64>, Vec<f64>) {
    let mut weights = vec![1.0; raw.len()];
    for (p, s) in parts.iter().zip(sigmas) {
        for i in p.offset..p.offset + p.len {
            weights[i] = 1.0 / s[channels[i].index()];
        }
    }
    let data = raw.iter().zip(&weights).map(|(v, w)| v * w).collect();
    (weights, data)
}

/// The natural unit of an initial value (see [`Unknown::floor`]).
fn initial_floor(path: &str) -> f64 {
    match path {
        "initial.alpha_dot_deg_s" | "initial.beta_dot_deg_s" => 10.0,
        // A speed in its unit (ft/s or m/s), an angle in deg, a spin in rad/s.
        _ => 1.0,
    }
}

/// A flight's case with its defaults filled in, as a table.
fn filled(flight: &LoadedFlight) -> Result<toml::Value> {
    Ok(toml::Value::try_from(flight.case.case())?)
}

impl<'a> Problem<'a> {
    /// The problem of `spec` with the shared coefficients starting at
    /// `shared_starts` (`None`: the first flight's case value), each flight's
    /// channels weighted by its `sigmas`.
    pub(crate) fn new(
        spec: &'a Spec,
        shared_starts: &[Option<f64>],
        sigmas: &[Sigmas],
    ) -> Result<Self> {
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
        let (mut raw, mut channels) = (Vec::new(), Vec::new());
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
            let into = (&mut raw, &mut channels);
            parts.push(FlightPart::new(f, into, own, f.history.records.len())?);
        }
        if unknowns.len() > MAX_UNKNOWNS
            || raw.len().saturating_mul(unknowns.len()) > MAX_SENSITIVITIES
        {
            bail!(
                "{} unknowns and {} measured values: the fit holds at most {MAX_UNKNOWNS} unknowns and {MAX_SENSITIVITIES} sensitivities (values times unknowns); fit fewer flights at once, or thin the histories",
                unknowns.len(),
                raw.len()
            );
        }
        if raw.len() <= unknowns.len() {
            let angles = channels.iter().filter(|c| **c == Channel::Angle).count();
            bail!(
                "the flights have {} measured values ({angles} angles, {} position components), too few for the fit's {} unknowns ({} shared, {} initial): give more observations or free fewer values",
                raw.len(),
                raw.len() - angles,
                unknowns.len(),
                shared,
                unknowns.len() - shared
            );
        }
        let (weights, data) = weigh(&parts, sigmas, &raw, &channels);
        Ok(Self {
            spec,
            unknowns,
            shared,
            parts,
            sigmas: sigmas.to_vec(),
            raw,
            channels,
            weights,
            data,
        })
    }

    /// The same problem with each flight's channels weighted by `sigmas`.
    pub(crate) fn reweighted(&self, sigmas: &[Sigmas]) -> Self {
        let (weights, data) = weigh(&self.parts, sigmas, &self.raw, &self.channels);
        Self {
            spec: self.spec,
            unknowns: self.unknowns.clone(),
            shared: self.shared,
            parts: self.parts.clone(),
            sigmas: sigmas.to_vec(),
            raw: self.raw.clone(),
            channels: self.channels.clone(),
            weights,
            data,
        }
    }

    /// The rms of the angles' (rad) and the positions' residuals over every
    /// flight at the weighted predictions `predicted` (`None`: no such
    /// values).
    pub(crate) fn rms(&self, predicted: &[f64]) -> [Option<f64>; 2] {
        Channel::ALL.map(|c| {
            let (sum, n) = (0..self.flights())
                .flat_map(|k| self.residuals(k, c, predicted))
                .fold((0.0, 0usize), |(s, n), r| (s + r * r, n + 1));
            (n > 0).then(|| (sum / n as f64).sqrt())
        })
    }

    /// Whether the predictions `predicted` match the data to the 6-DOF's
    /// own accuracy: the angles' rms below [`EXACT_RMS_RAD`] and each
    /// flight's positions' below that fraction of its largest.
    pub(crate) fn exact(&self, predicted: &[f64]) -> bool {
        let tol = EXACT_RMS_RAD;
        (0..self.flights()).all(|k| {
            Channel::ALL.iter().all(|&c| {
                let r = self.residuals(k, c, predicted);
                let rms = (r.iter().map(|v| v * v).sum::<f64>() / r.len().max(1) as f64).sqrt();
                rms < tol * scale(self.spec, k, c)
            })
        })
    }

    /// Each flight's noise per channel.
    pub(crate) fn sigmas(&self) -> &[Sigmas] {
        &self.sigmas
    }

    /// Flight `k`'s residuals of channel `c` in its units (rad, length) at
    /// the weighted predictions `predicted`.
    pub(crate) fn residuals(&self, k: usize, c: Channel, predicted: &[f64]) -> Vec<f64> {
        self.range(k)
            .filter(|&i| self.channels[i] == c)
            .map(|i| self.raw[i] - predicted[i] / self.weights[i])
            .collect()
    }

    /// The problem over the first `fraction` (in (0, 1]) of each flight's
    /// time span: the observations from its first time to that fraction of
    /// the way to its last, with the same unknowns. `None` when it would
    /// have fewer than [`WINDOW_ANGLES_PER_UNKNOWN`] values per unknown (a
    /// window that short determines little, and its fit can move the
    /// unknowns it does not determine anywhere).
    pub(crate) fn window(&self, fraction: f64) -> Option<Self> {
        let (mut raw, mut channels) = (Vec::new(), Vec::new());
        let mut parts = Vec::with_capacity(self.parts.len());
        for (f, part) in self.spec.flights.iter().zip(&self.parts) {
            let records = &f.history.records;
            let (first, last) = (records.first()?.t_s, records.last()?.t_s);
            let end = first + fraction * (last - first);
            let kept = records.partition_point(|r| r.t_s <= end).max(1);
            let into = (&mut raw, &mut channels);
            parts.push(FlightPart::new(f, into, part.unknowns.clone(), kept).ok()?);
        }
        if raw.len() < WINDOW_ANGLES_PER_UNKNOWN * self.unknowns.len() {
            return None;
        }
        let (weights, data) = weigh(&parts, &self.sigmas, &raw, &channels);
        Some(Self {
            spec: self.spec,
            unknowns: self.unknowns.clone(),
            shared: self.shared,
            parts,
            sigmas: self.sigmas.clone(),
            raw,
            channels,
            weights,
            data,
        })
    }

    /// The number of flights.
    pub(crate) fn flights(&self) -> usize {
        self.parts.len()
    }

    /// The measurements over their sigmas, in residual order.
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

    /// Flight `k`'s predictions at the unknowns `x` over their sigmas, in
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
        let flight = &self.spec.flights[k];
        let records = &flight.history.records[..part.records];
        let mut out = Vec::with_capacity(part.len);
        for (r, s) in records.iter().zip(&samples) {
            out.extend(predicted(flight.history.form, r, s));
        }
        if out.len() != part.len || out.iter().any(|v| !v.is_finite()) {
            return Err(TrialFailure {
                flight: k,
                reason: "the 6-DOF's values are not finite at every station".to_owned(),
            });
        }
        for (v, w) in out.iter_mut().zip(&self.weights[self.range(k)]) {
            *v *= w;
        }
        Ok(Prediction {
            values: out,
            steps: run.steps,
        })
    }

    /// Flight `k`'s 6-DOF samples at the unknowns `x`, at its
    /// stations.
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
        self.spec.cancel.check().map_err(|e| TrialFailure {
            flight: k,
            reason: e.to_string(),
        })?;
        let case = self.case(k, x)?;
        case.simulator()
            .run_with_steps(times, steps)
            .map_err(|e| TrialFailure {
                flight: k,
                reason: format!("the 6-DOF run: {e}"),
            })
    }

    /// Every flight's predictions at `x` (in parallel), in residual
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
        let mut values = Vec::with_capacity(self.data.len());
        let mut steps = Vec::with_capacity(parts.len());
        for p in parts {
            values.extend(p.values);
            steps.push(p.steps);
        }
        Ok((values, steps))
    }
}

/// A flight's predictions (over their sigmas), and the steps of its run when recorded.
#[derive(Debug, Clone)]
pub(crate) struct Prediction {
    /// The predictions over their sigmas, in residual order.
    pub(crate) values: Vec<f64>,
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
