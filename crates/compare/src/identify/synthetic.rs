//! Synthetic range data: a case's own 6-DOF angles (in any of the history
//! forms, `case::history::AngleForm`) and, if asked, positions at irregular
//! times, with seeded Gaussian noise and missing angles, written in the
//! history format that `fit` and `identify` read. An identification of such flights must
//! give back the case's coefficients within their standard errors: the
//! coverage test and the benchmark are built on it.
//!
//! The times are t_k = (k + u_k jitter) dt for k = 0, 1, ... while t_k <=
//! t_end, u_k uniform in [0, 1) (so they are strictly increasing for jitter
//! below 1); each angle gets noise N(0, noise_deg^2) (Box-Muller from
//! [`SplitMix64`]), and each observation loses its alpha or its beta with
//! probability `missing` (either with equal odds).

use crate::sweep::points::SplitMix64;
use anyhow::{Result, bail};
use case::ValidCase;
use case::history::AngleForm;
use flight::{OutputTimes, TimeList};
use std::fmt::Write as _;

/// How to sample a synthetic flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// The last time (s).
    pub t_end_s: f64,
    /// The mean spacing (s).
    pub dt_s: f64,
    /// The jitter, a fraction of dt in [0, 1).
    pub jitter: f64,
    /// The noise's standard deviation (deg).
    pub noise_deg: f64,
    /// The probability that an observation misses one angle.
    pub missing: f64,
    pub seed: u64,
    /// The angles written.
    pub form: AngleForm,
    /// The positions' noise (the case's length unit), `None` for a
    /// history without positions.
    pub position_noise: Option<f64>,
}

impl Sampling {
    /// Aerodynamic angles without positions, as `sixdof --csv` gives them.
    pub fn angles(
        t_end_s: f64,
        dt_s: f64,
        jitter: f64,
        noise_deg: f64,
        missing: f64,
        seed: u64,
    ) -> Self {
        Self {
            t_end_s,
            dt_s,
            jitter,
            noise_deg,
            missing,
            seed,
            form: AngleForm::Aerodynamic,
            position_noise: None,
        }
    }
}

/// One standard normal number.
fn normal(rng: &mut SplitMix64) -> f64 {
    // 1 - u is in (0, 1]: its logarithm is finite.
    let u = 1.0 - rng.next_f64();
    let v = rng.next_f64();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// The history CSV (`t_s` and the form's two angle columns, then `x,y,z`
/// with positions) of `case`'s 6-DOF sampled as `s` says.
pub fn history(case: &ValidCase, s: &Sampling) -> Result<String> {
    let ok = s.t_end_s.is_finite()
        && s.dt_s > 0.0
        && s.t_end_s / s.dt_s <= 1e6
        && (0.0..1.0).contains(&s.jitter)
        && s.noise_deg >= 0.0
        && (0.0..=1.0).contains(&s.missing)
        && s.position_noise.is_none_or(|n| n >= 0.0 && n.is_finite());
    if !ok {
        bail!("synthetic sampling out of range: {s:?}");
    }
    let mut rng = SplitMix64(s.seed);
    let mut times = Vec::new();
    for k in 0.. {
        let t = (k as f64 + rng.next_f64() * s.jitter) * s.dt_s;
        if t > s.t_end_s {
            break;
        }
        times.push(t);
    }
    if times.is_empty() {
        bail!("synthetic sampling gives no time: {s:?}");
    }
    // The run starts at its first time: launch, t = 0.
    let launch_added = times[0] > 0.0;
    if launch_added {
        times.insert(0, 0.0);
    }
    let run = case
        .simulator()
        .run_on(&OutputTimes::List(TimeList::new(times)?))?;
    let [first, second] = s.form.columns();
    let mut csv = format!("t_s,{first},{second}");
    if s.position_noise.is_some() {
        csv.push_str(",x,y,z");
    }
    csv.push('\n');
    for sample in &run.samples[usize::from(launch_added)..] {
        let (a, b) = match s.form {
            AngleForm::Aerodynamic => (sample.alpha_rad, sample.beta_rad),
            AngleForm::Total => (sample.xi.im, sample.xi.re),
            AngleForm::Body => (sample.pitch_rad(), sample.yaw_rad()),
        };
        let sign = if s.form == AngleForm::Body { -1.0 } else { 1.0 };
        let alpha = a.to_degrees() + s.noise_deg * normal(&mut rng);
        let beta = b.to_degrees() + sign * s.noise_deg * normal(&mut rng);
        let (a, b) = if rng.next_f64() < s.missing {
            if rng.next_f64() < 0.5 {
                (String::new(), beta.to_string())
            } else {
                (alpha.to_string(), String::new())
            }
        } else {
            (alpha.to_string(), beta.to_string())
        };
        // Writing to a String cannot fail.
        let _ = write!(csv, "{},{a},{b}", sample.t_s);
        if let Some(noise) = s.position_noise {
            for p in sample.position {
                let _ = write!(csv, ",{}", p + noise * normal(&mut rng));
            }
        }
        csv.push('\n');
    }
    Ok(csv)
}
