//! The `sixdof` report: one case run by the nonlinear 6-DOF, as a readable
//! table, a JSON object, and a time history.
//!
//! # JSON (`sixdof --json`)
//!
//! | key | meaning |
//! |---|---|
//! | `case`, `description` | the case |
//! | `method`, `rtol`, `atol` | the integrator |
//! | `rhs_evals`, `accepted_steps`, `rejected_steps` | step statistics |
//! | `final` | the last grid point: `t_s`, `alpha_deg`, `beta_deg`, `total_angle_deg`, `p_rad_s`, `q_rad_s`, `r_rad_s`, `speed`, `dynamic_pressure`, `x`, `y`, `z`, `phi_deg` |
//! | `max_total_angle_deg`, `t_at_max_total_angle_s` | the largest total angle on the grid and when |
//! | `grid` | `t0_s`, `t_end_s`, `dt_s`, `points` |
//!
//! # CSV (`sixdof --csv FILE`)
//!
//! `t_s,alpha_deg,beta_deg,total_angle_deg,p_rad_s,q_rad_s,r_rad_s,speed,dynamic_pressure,x,y,z,xi_beta_deg,xi_alpha_deg,phi_deg,theta_deg,psi_deg`:
//! alpha and beta in the non-rolling frame (alpha = atan2(w_nr, u),
//! beta = asin(v_nr / V)), body rates, air speed, dynamic pressure, inertial
//! position (Z down), the complex yaw in total-angle form xi_6 (its beta and
//! alpha parts), the non-rolling roll angle, and the body axis's pitch and
//! yaw in the inertial axes (theta = asin(-e_Z), psi = atan2(e_Y, e_X), e
//! the nose's unit vector: the angles a spark range reports). Units are the
//! case's.

use super::cells::defined;
use super::theory::GridReport;
use crate::text::Shown;
use case::{CaseError, Units, ValidCase};
use flight::Num;
use serde::Serialize;
use sixdof::{Run, Sample};
use std::fmt::Write as _;
use std::io::Write;
use tricyclic::TimeGrid;

/// The state at one grid point, in degrees and the case's units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub(crate) struct PointReport {
    /// t (s).
    pub(crate) t_s: f64,
    /// alpha, non-rolling frame (deg).
    pub(crate) alpha_deg: f64,
    /// beta, non-rolling frame (deg).
    pub(crate) beta_deg: f64,
    /// Total angle of attack (deg).
    pub(crate) total_angle_deg: f64,
    /// p (rad/s).
    pub(crate) p_rad_s: f64,
    /// q (rad/s).
    pub(crate) q_rad_s: f64,
    /// r (rad/s).
    pub(crate) r_rad_s: f64,
    /// Air speed.
    pub(crate) speed: f64,
    pub(crate) dynamic_pressure: f64,
    /// X, downrange.
    pub(crate) x: f64,
    /// Y, right.
    pub(crate) y: f64,
    /// Z, down.
    pub(crate) z: f64,
    /// Non-rolling roll angle (deg).
    pub(crate) phi_deg: f64,
}

impl From<&Sample> for PointReport {
    fn from(s: &Sample) -> Self {
        Self {
            t_s: s.t_s,
            alpha_deg: s.alpha_rad.to_degrees(),
            beta_deg: s.beta_rad.to_degrees(),
            total_angle_deg: s.total_angle_rad.to_degrees(),
            p_rad_s: s.rates_rad_s[0],
            q_rad_s: s.rates_rad_s[1],
            r_rad_s: s.rates_rad_s[2],
            speed: s.speed,
            dynamic_pressure: s.dynamic_pressure,
            x: s.position[0],
            y: s.position[1],
            z: s.position[2],
            phi_deg: s.phi_rad.to_degrees(),
        }
    }
}

/// Everything `sixdof` reports for one case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct SixdofReport {
    /// Case name.
    pub(crate) case: String,
    /// Case description.
    pub(crate) description: String,
    /// Integration method.
    pub(crate) method: sixdof::IntegrationMethod,
    /// The frame of the equations of motion (`non-rolling` or `body`).
    pub(crate) frame: sixdof::Frame,
    /// Relative tolerance.
    pub(crate) rtol: f64,
    /// Absolute tolerance (scaled state).
    pub(crate) atol: f64,
    /// Right-hand-side evaluations.
    pub(crate) rhs_evals: u64,
    pub(crate) accepted_steps: u64,
    pub(crate) rejected_steps: u64,
    /// The last grid point.
    #[serde(rename = "final")]
    pub(crate) final_point: PointReport,
    /// Largest total angle on the grid (deg).
    pub(crate) max_total_angle_deg: f64,
    /// When it occurs (s).
    pub(crate) t_at_max_total_angle_s: f64,
    /// Output grid.
    pub(crate) grid: GridReport,
}

impl SixdofReport {
    /// Builds the report of a finished run.
    pub(crate) fn new(case: &ValidCase, run: &Run, grid: &TimeGrid) -> Self {
        let sim = case.simulator();
        let (config, frame) = (*sim.integrator(), sim.frame());
        let case = case.case();
        // A run has one sample per grid point, and a grid at least one point.
        let last = run.samples.last().expect("a run has at least one sample");
        let peak = run
            .samples
            .iter()
            .max_by(|a, b| a.total_angle_rad.total_cmp(&b.total_angle_rad))
            .expect("a run has at least one sample");
        Self {
            case: case.name.clone(),
            description: case.description.clone(),
            method: config.method,
            frame,
            rtol: config.rtol,
            atol: config.atol,
            rhs_evals: run.stats.rhs_evals,
            accepted_steps: run.stats.accepted_steps,
            rejected_steps: run.stats.rejected_steps,
            final_point: PointReport::from(last),
            max_total_angle_deg: peak.total_angle_rad.to_degrees(),
            t_at_max_total_angle_s: peak.t_s,
            grid: GridReport::of(grid),
        }
    }

    /// The readable table that `sixdof` prints by default.
    pub(crate) fn table(&self) -> String {
        let mut s = String::new();
        let f = &self.final_point;
        // Writing to a String cannot fail.
        let _ = writeln!(s, "case        {}", Shown(&self.case));
        if !self.description.is_empty() {
            let _ = writeln!(s, "            {}", Shown(&self.description));
        }
        let _ = writeln!(
            s,
            "integrator  {}  rtol = {:e}  atol = {:e}  frame {}",
            self.method, self.rtol, self.atol, self.frame
        );
        let _ = writeln!(
            s,
            "steps       {} accepted, {} rejected, {} right-hand-side evaluations",
            self.accepted_steps, self.rejected_steps, self.rhs_evals
        );
        let _ = writeln!(
            s,
            "grid        {} points, t = {} .. {} s, dt = {} s",
            self.grid.points,
            Num(self.grid.t0_s),
            Num(self.grid.t_end_s),
            Num(self.grid.dt_s)
        );
        let _ = writeln!(
            s,
            "peak        total angle {:.6} deg at t = {} s",
            Num(self.max_total_angle_deg),
            Num(self.t_at_max_total_angle_s)
        );
        let _ = writeln!(s);
        let _ = writeln!(s, "final state at t = {} s", Num(f.t_s));
        let _ = writeln!(
            s,
            "  alpha = {:.6} deg  beta = {:.6} deg  total angle = {:.6} deg  phi = {:.3} deg",
            Num(f.alpha_deg),
            Num(f.beta_deg),
            Num(f.total_angle_deg),
            Num(f.phi_deg)
        );
        let _ = writeln!(
            s,
            "  p = {:.6}  q = {:.6}  r = {:.6} rad/s",
            Num(f.p_rad_s),
            Num(f.q_rad_s),
            Num(f.r_rad_s)
        );
        let _ = writeln!(
            s,
            "  speed = {:.6}  dynamic pressure = {:.6}",
            Num(f.speed),
            Num(f.dynamic_pressure)
        );
        let _ = writeln!(
            s,
            "  position X = {:.6}  Y = {:.6}  Z = {:.6}",
            Num(f.x),
            Num(f.y),
            Num(f.z)
        );
        s
    }
}

/// The CSV header of the 6-DOF history, each name carrying its unit: the
/// angles in deg, the rates in rad/s, and the speed, dynamic pressure and
/// position in the case's `units` (`speed_fps`, `dynamic_pressure_psf`,
/// `x_ft` in ft-slug-s; `speed_mps`, `dynamic_pressure_pa`, `x_m` in
/// m-kg-s).
pub(crate) fn history_columns(units: Units) -> [&'static str; 17] {
    let (speed, pressure, [x, y, z]) = match units {
        Units::FtSlugS => (
            "speed_fps",
            "dynamic_pressure_psf",
            ["x_ft", "y_ft", "z_ft"],
        ),
        Units::MKgS => ("speed_mps", "dynamic_pressure_pa", ["x_m", "y_m", "z_m"]),
    };
    [
        "t_s",
        "alpha_deg",
        "beta_deg",
        "total_angle_deg",
        "p_rad_s",
        "q_rad_s",
        "r_rad_s",
        speed,
        pressure,
        x,
        y,
        z,
        "xi_beta_deg",
        "xi_alpha_deg",
        "phi_deg",
        "theta_deg",
        "psi_deg",
    ]
}

/// Writes the 6-DOF time history of a case in `units` as CSV (columns
/// [`history_columns`]).
pub(crate) fn write_history_csv(run: &Run, units: Units, out: impl Write) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(history_columns(units))?;
    for s in &run.samples {
        let p = PointReport::from(s);
        let row = [
            p.t_s,
            p.alpha_deg,
            p.beta_deg,
            p.total_angle_deg,
            p.p_rad_s,
            p.q_rad_s,
            p.r_rad_s,
            p.speed,
            p.dynamic_pressure,
            p.x,
            p.y,
            p.z,
            s.xi.re.to_degrees(),
            s.xi.im.to_degrees(),
            p.phi_deg,
            s.pitch_rad().to_degrees(),
            s.yaw_rad().to_degrees(),
        ]
        .map(defined);
        w.serialize(row)?;
    }
    w.flush()
}

/// Runs the 6-DOF of `case` on `grid` (its failure named "the 6-DOF run").
pub fn run(case: &ValidCase, grid: &TimeGrid) -> Result<Run, CaseError> {
    case.simulator()
        .run(grid)
        .map_err(|reason| CaseError::Sixdof {
            context: "the 6-DOF run",
            reason,
        })
}
