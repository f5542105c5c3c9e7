//! The table `fit` prints: a [`FitReport`] as text, each number that may
//! be undefined in words ([`text`]).

use super::FitReport;
use crate::report::cells::text;
use crate::text::Shown;
use flight::Num;
use std::fmt::Write as _;

impl FitReport {
    /// The table `fit` prints.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let pm = |se: Option<f64>, f: &dyn Fn(f64) -> String| text(se, f);
        // Writing to a String cannot fail.
        let _ = writeln!(
            s,
            "{}: fit of {} ({} model), {} points, {} angles, t = {} to {} s",
            Shown(&self.case),
            Shown(&self.history),
            self.model.name(),
            self.points,
            self.angles,
            Num(self.t_start_s),
            Num(self.t_end_s)
        );
        let _ = writeln!(
            s,
            "  residual rms {:.6} deg (data noise at most {}), condition number {}, {} iterations from the {}'s roots",
            Num(self.residual_rms_deg),
            text(self.noise_deg, |v| format!("{:.6} deg", Num(v))),
            text(self.condition_number, |v| format!("{v:.4e}")),
            self.iterations,
            self.start
        );
        let _ = writeln!(
            s,
            "  {:<11} {:>13} {:>11} {:>13} {:>11}",
            "mode", "lambda (1/s)", "+-", "omega (rad/s)", "+-"
        );
        for (name, m) in [
            ("nutation", &self.modes.nutation),
            ("precession", &self.modes.precession),
        ] {
            let _ = writeln!(
                s,
                "  {:<11} {:>13.6} {:>11} {:>13.6} {:>11}",
                name,
                Num(m.lambda_per_s),
                pm(m.lambda_per_s_se, &|v| format!("{v:.2e}")),
                Num(m.omega_rad_s),
                pm(m.omega_rad_s_se, &|v| format!("{v:.2e}"))
            );
        }
        let _ = writeln!(
            s,
            "  {:<4} {:>11} {:>11} {:>11} {:>11} (deg, at t = {} s)",
            "arm",
            "a",
            "b",
            "magnitude",
            "phase",
            Num(self.epoch_s)
        );
        for name in ["K1", "K2", "K3", "K0"] {
            match self.arms.get(name).copied().flatten() {
                Some(k) => {
                    let _ = writeln!(
                        s,
                        "  {:<4} {:>11.6} {:>11.6} {:>11.6} {:>11.4}  +- {}",
                        name,
                        Num(k.a_deg),
                        Num(k.b_deg),
                        Num(k.magnitude_deg),
                        Num(k.phase_deg),
                        pm(k.magnitude_deg_se.flatten(), &|v| format!("{v:.2e}"))
                    );
                }
                None => {
                    let _ = writeln!(s, "  {name:<4} (not fitted)");
                }
            }
        }
        let _ = writeln!(
            s,
            "  {:<22} {:>14} {:>11} {:>14} {:>10}",
            "coefficient", "fitted", "+-", "case", "rel diff"
        );
        let c = &self.coefficients;
        for (name, v) in [
            ("Cm_alpha", c.cm_alpha),
            ("Cm_q + Cm_alphadot", c.cm_q_plus_alphadot),
            ("Cm_pbeta", c.cm_pbeta),
            ("Cm_delta delta", c.cm_delta_times_delta),
            ("phi_delta (deg)", c.phi_delta_deg),
            ("path turn G (rad/s)", c.path_turn_rad_s),
        ] {
            match v {
                Some(v) => {
                    let _ = writeln!(
                        s,
                        "  {:<22} {:>14.6} {:>11} {:>14} {:>10}",
                        name,
                        Num(v.value),
                        pm(v.se, &|x| format!("{x:.2e}")),
                        text(v.case, |x| format!("{:.6}", Num(x))),
                        text(v.relative_difference(), |x| format!(
                            "{:.4}%",
                            Num(100.0 * x)
                        ))
                    );
                }
                None => {
                    let _ = writeln!(s, "  {name:<22} (not determined)");
                }
            }
        }
        let g = &self.gyroscopic_check;
        let _ = writeln!(
            s,
            "  gyroscopic check: Im(m1 + m2) = {:.6} +- {} rad/s, case p Ix/I = {:.6} rad/s",
            Num(g.fitted),
            text(g.se, |v| format!("{v:.2e}")),
            Num(g.case)
        );
        for w in &self.warnings {
            let _ = writeln!(s, "  warning: {}", Shown(w));
        }
        s
    }
}
