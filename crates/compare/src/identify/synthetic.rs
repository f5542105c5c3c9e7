//! Synthetic range data: a case's own 6-DOF angles at irregular times, with
//! seeded Gaussian noise and missing angles, written in the history format
//! that `fit` and `identify` read. An identification of such flights must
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
}

/// One standard normal number.
fn normal(rng: &mut SplitMix64) -> f64 {
    // 1 - u is in (0, 1]: its logarithm is finite.
    let u = 1.0 - rng.next_f64();
    let v = rng.next_f64();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// The history CSV (`t_s,alpha_deg,beta_deg`) of `case`'s 6-DOF sampled
/// as `s` says; alpha and beta are the non-rolling angles of a
/// `sixdof --csv` history.
pub fn history(case: &ValidCase, s: &Sampling) -> Result<String> {
    let ok = s.t_end_s.is_finite()
        && s.dt_s > 0.0
        && s.t_end_s / s.dt_s <= 1e6
        && (0.0..1.0).contains(&s.jitter)
        && s.noise_deg >= 0.0
        && (0.0..=1.0).contains(&s.missing);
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
    let mut csv = String::from("t_s,alpha_deg,beta_deg\n");
    for sample in &run.samples[usize::from(launch_added)..] {
        let alpha = sample.alpha_rad.to_degrees() + s.noise_deg * normal(&mut rng);
        let beta = sample.beta_rad.to_degrees() + s.noise_deg * normal(&mut rng);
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
        let _ = writeln!(csv, "{},{a},{b}", sample.t_s);
    }
    Ok(csv)
}
