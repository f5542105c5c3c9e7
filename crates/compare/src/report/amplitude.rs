//! The amplitude plane of a case and the stability at the amplitude flown
//! (docs/model.md §23), as `summary.json` and `theory --model extended
//! --json` give them under `amplitude_plane`:
//!
//! - `launch`: the plane at the launch conditions, `end` at the end of the
//!   flight where the conditions vary (null otherwise): its equilibria
//!   (`critical_points`, each `{"k1_deg", "k2_deg", "stability",
//!   "eigenvalues_per_s"}`), where each mode's damping changes sign along
//!   either axis (`damping_sign_changes`) and a `verdict` in words;
//! - `flown`: each mode's arm and damping rate at the start and at the end
//!   of the run, the motion's trend there, and whether both modes are damped
//!   (null where every coefficient is linear: the zero-amplitude roots are
//!   then the whole story);
//! - `limit_cycle_deg`: the total angle of the stable limit cycle the
//!   motion ends at, or else of the smallest stable one (null without one).

use case::{CaseError, ValidCase};
use serde::{Deserialize, Serialize};
use tricyclic::TimeGrid;
use tricyclic::amplitude::flown::{self, Flown};
use tricyclic::amplitude::plane::{AmplitudePlane, CriticalPoint};
use tricyclic::budget::{self, Step};

/// One equilibrium of the amplitude equations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct PointReport {
    pub(crate) k1_deg: f64,
    pub(crate) k2_deg: f64,
    /// `stable`, `unstable`, `saddle` or `neutral`.
    pub(crate) stability: String,
    /// The real parts of the Jacobian's two eigenvalues, increasing.
    pub(crate) eigenvalues_per_s: [f64; 2],
}

/// Where one mode's damping rate changes sign along one axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct SignChangeReport {
    /// `nutation` or `precession`.
    pub(crate) mode: String,
    /// The arm that is not zero along the axis: `K1` or `K2`.
    pub(crate) along: String,
    /// That arm's size there.
    pub(crate) k_deg: f64,
    /// Whether the mode is damped below that size (and grows above it).
    pub(crate) damped_below: bool,
}

/// The amplitude plane at one flight state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct PlaneReport {
    /// The largest arm examined.
    pub(crate) k_max_deg: f64,
    pub(crate) critical_points: Vec<PointReport>,
    pub(crate) damping_sign_changes: Vec<SignChangeReport>,
    /// What the plane says, in one sentence.
    pub(crate) verdict: String,
}

impl PlaneReport {
    fn of(p: &AmplitudePlane) -> Self {
        let mode = |m: u8| if m == 1 { "nutation" } else { "precession" };
        Self {
            k_max_deg: p.k_max_rad.to_degrees(),
            critical_points: p
                .critical_points
                .iter()
                .map(|c| PointReport {
                    k1_deg: c.k1_rad.to_degrees(),
                    k2_deg: c.k2_rad.to_degrees(),
                    stability: c.stability.name().to_owned(),
                    eigenvalues_per_s: c.eigenvalues_per_s,
                })
                .collect(),
            damping_sign_changes: p
                .sign_changes
                .iter()
                .map(|c| SignChangeReport {
                    mode: mode(c.mode).to_owned(),
                    along: format!("K{}", c.axis),
                    k_deg: c.k_rad.to_degrees(),
                    damped_below: c.damped_below,
                })
                .collect(),
            verdict: p.verdict(),
        }
    }
}

/// Both modes at one time of the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct AtAmplitudeReport {
    pub(crate) t_s: f64,
    pub(crate) k1_deg: f64,
    pub(crate) k2_deg: f64,
    pub(crate) lambda1_per_s: f64,
    pub(crate) lambda2_per_s: f64,
    /// The trend of the motion's size there (`damped`, `growing`,
    /// `steady`), or the limit cycle it is at ("limit cycle, 4.17 deg").
    pub(crate) motion: String,
    /// Whether both modes are damped at these arms.
    pub(crate) dynamically_stable: bool,
}

impl AtAmplitudeReport {
    fn of(f: &Flown, plane: &AmplitudePlane, scale: f64) -> Self {
        let motion = match f.at_limit(plane) {
            Some(p) => flown::limit_name(p),
            None => f.trend(scale).to_owned(),
        };
        Self {
            t_s: f.t_s,
            k1_deg: f.modes[0].k_rad.to_degrees(),
            k2_deg: f.modes[1].k_rad.to_degrees(),
            lambda1_per_s: f.modes[0].lambda_per_s,
            lambda2_per_s: f.modes[1].lambda_per_s,
            motion,
            dynamically_stable: f.damped(),
        }
    }
}

/// The motion at the start and at the end of the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct FlownReport {
    pub(crate) start: AtAmplitudeReport,
    pub(crate) end: AtAmplitudeReport,
}

/// `amplitude_plane` (module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct AmplitudeReport {
    pub(crate) launch: PlaneReport,
    pub(crate) end: Option<PlaneReport>,
    pub(crate) flown: Option<FlownReport>,
    pub(crate) limit_cycle_deg: Option<f64>,
}

impl AmplitudeReport {
    /// The report of `case` flown on `grid`.
    pub(crate) fn of(case: &ValidCase, grid: &TimeGrid) -> Result<Self, CaseError> {
        let theory = |e| case.theory_error(e);
        let t = case.theory();
        let launch = budget::amplitude_plane(t, &t.launch_state()).map_err(theory)?;
        if !Step::Nonlinear.applies(t) {
            return Ok(Self {
                launch: PlaneReport::of(&launch),
                end: None,
                flown: None,
                limit_cycle_deg: None,
            });
        }
        let run = budget::amplitude(t, grid, case.segments()).map_err(theory)?;
        let end_plane = if Step::Varying.applies(t) {
            Some(budget::amplitude_plane(t, &run.end).map_err(theory)?)
        } else {
            None
        };
        let last_plane = end_plane.as_ref().unwrap_or(&launch);
        let scale = launch
            .origin_rates
            .iter()
            .fold(0.0_f64, |m, l| m.max(l.abs()))
            .max(1e-300);
        let flown = match (run.arms.first(), run.arms.last()) {
            (Some(a), Some(b)) => Some((Flown::of(a), Flown::of(b))),
            _ => None,
        };
        let limit: Option<&CriticalPoint> = flown
            .as_ref()
            .and_then(|(_, end)| end.at_limit(last_plane))
            .or_else(|| {
                last_plane
                    .stable_limits()
                    .min_by(|a, b| flown::limit_yaw_rad(a).total_cmp(&flown::limit_yaw_rad(b)))
            });
        Ok(Self {
            launch: PlaneReport::of(&launch),
            flown: flown.map(|(a, b)| FlownReport {
                start: AtAmplitudeReport::of(&a, &launch, scale),
                end: AtAmplitudeReport::of(&b, last_plane, scale),
            }),
            end: end_plane.as_ref().map(PlaneReport::of),
            limit_cycle_deg: limit.map(|p| flown::limit_yaw_rad(p).to_degrees()),
        })
    }

    /// The lines the readable tables print.
    pub(crate) fn lines(&self) -> Vec<String> {
        let mut out = vec![format!("amplitude   {}", self.launch.verdict)];
        if let Some(end) = &self.end {
            out.push(format!(
                "            at the end of the flight: {}",
                end.verdict
            ));
        }
        if let Some(f) = &self.flown {
            for (when, a) in [("start", &f.start), ("end", &f.end)] {
                out.push(format!(
                    "flown       at the {when} (t = {:.3} s): K1 = {:.4} deg (lambda1 = {:.6} 1/s), K2 = {:.4} deg (lambda2 = {:.6} 1/s): {}, dynamically stable: {}",
                    a.t_s,
                    a.k1_deg,
                    a.lambda1_per_s,
                    a.k2_deg,
                    a.lambda2_per_s,
                    a.motion,
                    if a.dynamically_stable { "yes" } else { "no" }
                ));
            }
        }
        out
    }
}
