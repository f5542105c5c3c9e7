//! The figure of one flight of an identification (`identify --out DIR`
//! writes one per flight): on the left alpha against beta, with the measured
//! data as markers, the fitted 6-DOF as a line and, when it exists, the
//! flight's linear-theory (tricyclic) fit as a second line; below it the
//! residual (data minus model) of each angle against time, for the 6-DOF fit
//! and for the linear fit.

use super::style::{BLUE, Dash, GREEN, Look, Marker, ORANGE, PURPLE, SIXDOF, SKY, VERMILION};
use super::{Curve, Panel, Shape, TIME_DESC, angle_desc, square_window, stacked};
use anyhow::{Result, bail};
use num_complex::Complex64;
use tricyclic::fit::Observation;

/// One flight's figure of an identification (`identify --out DIR` writes it).
pub(crate) struct FlightFigure<'a> {
    /// The title, e.g. "flight 1: shot1.csv".
    pub(crate) title: &'a str,
    /// The names of the history's two angles, the first (the `alpha_rad`
    /// of `data`, the imaginary part of the curves) and the second.
    pub(crate) names: [&'a str; 2],
    /// The measured history (angles in rad; either may be missing).
    pub(crate) data: &'a [Observation],
    /// The fitted 6-DOF, densely sampled: (t_s, xi) with xi = beta + i alpha (rad).
    pub(crate) sixdof: &'a [(f64, Complex64)],
    /// The same flight's linear-theory (tricyclic) fit, densely sampled, when it exists.
    pub(crate) linear: Option<&'a [(f64, Complex64)]>,
    /// The 6-DOF fit at each observation, exactly (else the residuals
    /// interpolate `sixdof`).
    pub(crate) sixdof_at_data: Option<&'a [Complex64]>,
    /// The linear fit at each observation, exactly.
    pub(crate) linear_at_data: Option<&'a [Complex64]>,
}

/// The most data markers a figure draws per series.
const MAX_MARKERS: usize = 5000;

/// Dense samples of a model: (t_s, xi).
type Samples = [(f64, Complex64)];

/// The value of `samples` (in time order) at `t`, interpolated linearly;
/// None outside their span.
fn at(samples: &Samples, t: f64) -> Option<Complex64> {
    let (first, last) = (samples.first()?, samples.last()?);
    if !(t >= first.0 && t <= last.0) {
        return None;
    }
    // The first sample at or after t; before it every sample is earlier.
    let k = samples.partition_point(|p| p.0 < t);
    let (t1, z1) = *samples.get(k)?;
    if k == 0 || t1 == t {
        return Some(z1);
    }
    let (t0, z0) = *samples.get(k - 1)?;
    // t0 < t < t1, so the width is positive.
    Some(z0 + (z1 - z0) * ((t - t0) / (t1 - t0)))
}

/// An error unless `samples` are finite, in time order and not empty.
fn check_samples(name: &str, samples: &Samples) -> Result<()> {
    let finite = |(t, z): &(f64, Complex64)| t.is_finite() && z.re.is_finite() && z.im.is_finite();
    let problem = if samples.is_empty() {
        "has no samples"
    } else if !samples.iter().all(finite) {
        "has a sample that is not finite"
    } else if samples.windows(2).any(|w| w[1].0 < w[0].0) {
        "has samples out of time order"
    } else {
        return Ok(());
    };
    bail!("nothing meaningful to draw: the {name} {problem}")
}

/// The residuals (deg) of the data against `model`, (t, alpha) and (t, beta),
/// at the observation times within the model's span.
type Residuals = (Vec<(f64, f64)>, Vec<(f64, f64)>);
/// The model at the observations is `exact` when given (one per
/// observation), else `model` interpolated.
fn residuals(data: &[Observation], model: &Samples, exact: Option<&[Complex64]>) -> Residuals {
    let exact = exact.filter(|e| e.len() == data.len());
    let value = |k: usize, o: &Observation| exact.map_or_else(|| at(model, o.t_s), |e| Some(e[k]));
    let one = |pick: fn(&Observation) -> Option<f64>, part: fn(Complex64) -> f64| {
        data.iter()
            .enumerate()
            .filter_map(|(k, o)| Some((o.t_s, (pick(o)? - part(value(k, o)?)).to_degrees())))
            .collect::<Vec<_>>()
    };
    let alpha = one(|o| o.alpha_rad, |z| z.im);
    (alpha, one(|o| o.beta_rad, |z| z.re))
}

/// (beta, alpha) in degrees; an error if it overflows.
fn deg(z: Complex64) -> Result<(f64, f64)> {
    let p = (z.re.to_degrees(), z.im.to_degrees());
    if !(p.0.is_finite() && p.1.is_finite()) {
        bail!("nothing meaningful to draw: an angle is too large to show in degrees");
    }
    Ok(p)
}

/// The SVG text of a flight's figure.
pub(crate) fn flight(f: &FlightFigure) -> Result<String> {
    check_samples("6-DOF fit", f.sixdof)?;
    f.linear
        .map(|l| check_samples("linear fit", l))
        .transpose()?;
    if f.data.iter().any(|o| {
        !(o.t_s.is_finite()
            && o.alpha_rad.is_none_or(f64::is_finite)
            && o.beta_rad.is_none_or(f64::is_finite))
    }) {
        bail!("nothing meaningful to draw: the data have a value that is not finite");
    }
    let line = |s: &Samples| s.iter().map(|&(_, z)| deg(z)).collect::<Result<Vec<_>>>();
    let sixdof_line = line(f.sixdof)?;
    let linear_line = f.linear.map(line).transpose()?;
    // A point with one angle is drawn on the 6-DOF's other angle; one that
    // cannot be (no angle, or outside the 6-DOF's span) is left out.
    let mut points = Vec::with_capacity(f.data.len());
    // A long history is drawn with every k-th point, so that a figure
    // stays a few MB (identify.csv has them all).
    let stride = f.data.len().div_ceil(MAX_MARKERS).max(1);
    for o in f.data.iter().step_by(stride) {
        let z = match (o.beta_rad, o.alpha_rad) {
            (Some(b), Some(a)) => Complex64::new(b, a),
            (None, None) => continue,
            (b, a) => match at(f.sixdof, o.t_s) {
                Some(m) => Complex64::new(b.unwrap_or(m.re), a.unwrap_or(m.im)),
                None => continue,
            },
        };
        points.push(deg(z)?);
    }
    let thin = |(a, b): Residuals| -> Residuals {
        let every = |v: Vec<(f64, f64)>| v.into_iter().step_by(stride).collect();
        (every(a), every(b))
    };
    let sixdof_res = thin(residuals(f.data, f.sixdof, f.sixdof_at_data));
    let linear_res = f
        .linear
        .map(|l| thin(residuals(f.data, l, f.linear_at_data)));
    let all_lines = sixdof_line.iter().chain(linear_line.iter().flatten());
    let (xr, yr) = square_window(points.iter().chain(all_lines).copied());
    let all_res = [&sixdof_res].into_iter().chain(linear_res.as_ref());
    let r_max = all_res
        .flat_map(|(a, b)| a.iter().chain(b))
        .map(|p| p.1.abs())
        .fold(0.0_f64, f64::max)
        .max(1e-12)
        * 1.1;
    let times = f.sixdof.iter().chain(f.linear.into_iter().flatten());
    let (t0, t1) = times.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
        (a.min(p.0), b.max(p.0))
    });
    let [a, b] = f.names;
    let mut lines = vec![
        Curve::new(
            "data",
            Look::marks(PURPLE, Marker::Dot).marker_size(3),
            points,
        ),
        Curve::dense("6-DOF fit", SIXDOF, sixdof_line),
    ];
    if let Some(l) = linear_line {
        let look = Look::line(VERMILION, Dash::Long);
        lines.push(Curve::dense("linear (tricyclic) fit", look, l));
    }
    // The 6-DOF's residuals as filled markers, the linear fit's as open ones.
    let (alpha, beta) = sixdof_res;
    let small = |color, marker| Look::marks(color, marker).marker_size(3);
    let mut residuals = vec![
        Curve::new(
            format!("{a} residual, 6-DOF"),
            small(BLUE, Marker::Dot),
            alpha,
        ),
        Curve::new(
            format!("{b} residual, 6-DOF"),
            small(GREEN, Marker::Triangle),
            beta,
        ),
    ];
    if let Some((alpha, beta)) = linear_res {
        residuals.push(Curve::new(
            format!("{a} residual, linear"),
            small(ORANGE, Marker::Ring),
            alpha,
        ));
        residuals.push(Curve::new(
            format!("{b} residual, linear"),
            small(SKY, Marker::OpenTriangle),
            beta,
        ));
    }
    let (x_desc, y_desc) = (angle_desc(b), angle_desc(a));
    let motion = Panel {
        title: String::new(),
        x_desc,
        y_desc,
        shape: Shape::Square,
        x: xr,
        y: yr,
        curves: lines,
    };
    let residuals = Panel {
        title: String::new(),
        x_desc: TIME_DESC.to_owned(),
        y_desc: "data - model (deg)".to_owned(),
        shape: Shape::Wide,
        x: t0..t1,
        y: -r_max..r_max,
        curves: residuals,
    };
    stacked(f.title, &[motion, residuals])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dense(amp: f64, t_end: f64) -> Vec<(f64, Complex64)> {
        (0..=(t_end / 0.01).round() as usize)
            .map(|k| {
                let t = k as f64 * 0.01;
                (t, Complex64::from_polar(amp, 6.0 * t))
            })
            .collect()
    }

    #[test]
    fn draws_a_synthetic_flight_with_both_fits() {
        let sixdof = dense(0.1, 3.0);
        let linear = dense(0.102, 3.0);
        let data: Vec<Observation> = (0..=60)
            .map(|k| {
                let t = k as f64 * 0.05;
                let mut o = Observation::complete(t, Complex64::from_polar(0.1, 6.0 * t + 0.01));
                match k % 10 {
                    3 => o.beta_rad = None,
                    7 => o.alpha_rad = None,
                    _ => {}
                }
                o
            })
            .collect();
        let mut fig = FlightFigure {
            names: ["alpha", "beta"],
            title: "flight 1: shot1.csv",
            data: &data,
            sixdof: &sixdof,
            linear: Some(&linear),
            sixdof_at_data: None,
            linear_at_data: None,
        };
        let svg = flight(&fig).unwrap();
        assert!(svg.len() > 10_000, "{} bytes", svg.len());
        let texts = "flight 1: shot1.csv|data|6-DOF fit|linear (tricyclic) fit|alpha residual, 6-DOF|\
            beta residual, 6-DOF|alpha residual, linear|beta residual, linear|beta (deg)|alpha (deg)|time (s)";
        for text in texts.split('|') {
            assert!(svg.contains(text), "missing {text:?}");
        }
        fig.linear = None;
        let svg = flight(&fig).unwrap();
        assert!(svg.contains("6-DOF fit") && !svg.contains("linear (tricyclic) fit"));
    }

    #[test]
    fn figures_that_cannot_be_drawn_are_errors() {
        let data = [Observation::complete(0.0, Complex64::new(0.1, 0.0))];
        let fig = |data, sixdof, linear| FlightFigure {
            names: ["alpha", "beta"],
            title: "t",
            data,
            sixdof,
            linear,
            sixdof_at_data: None,
            linear_at_data: None,
        };
        let mut nan = dense(0.1, 1.0);
        nan[5].1.im = f64::NAN;
        let huge = [(0.0, Complex64::new(1e300, 0.0)), (1.0, Complex64::ONE)];
        let inf_t = [(0.0, Complex64::ONE), (f64::INFINITY, Complex64::ONE)];
        let good = dense(0.1, 1.0);
        let mut bad = [Observation::complete(0.5, Complex64::ONE)];
        bad[0].beta_rad = Some(f64::NAN);
        assert!(flight(&fig(&data, &[], None)).is_err());
        assert!(flight(&fig(&data, &nan, None)).is_err());
        assert!(flight(&fig(&data, &good, Some(&nan))).is_err());
        assert!(flight(&fig(&data, &good, Some(&[]))).is_err());
        assert!(flight(&fig(&data, &huge, None)).is_err());
        assert!(flight(&fig(&data, &inf_t, None)).is_err());
        assert!(flight(&fig(&bad, &good, None)).is_err());
        // One sample, and no data at all, can still be drawn.
        let one = [(1.0, Complex64::new(0.1, 0.2))];
        assert!(flight(&fig(&data, &one, None)).is_ok());
        assert!(flight(&fig(&[], &good, None)).is_ok());
    }

    #[test]
    fn at_interpolates_within_the_span_only() {
        let s = [
            (0.0, Complex64::new(0.0, 1.0)),
            (1.0, Complex64::new(2.0, 3.0)),
            (2.0, Complex64::new(4.0, 3.0)),
        ];
        assert_eq!(at(&s, 0.5), Some(Complex64::new(1.0, 2.0)));
        assert_eq!(at(&s, 1.5), Some(Complex64::new(3.0, 3.0)));
        assert_eq!(at(&s, 0.0), Some(s[0].1));
        assert_eq!(at(&s, 2.0), Some(s[2].1));
        assert_eq!(at(&s, -0.01), None);
        assert_eq!(at(&s, 2.01), None);
        assert_eq!(at(&s, f64::NAN), None);
        assert_eq!(at(&[], 0.0), None);
    }

    /// The residuals take the model's exact values at the observations
    /// when they are given, and interpolate the dense samples otherwise.
    #[test]
    fn residuals_use_the_exact_model_values_when_given() {
        let model = [(0.0, Complex64::ZERO), (1.0, Complex64::new(2.0, 2.0))];
        let data = [Observation::complete(0.5, Complex64::new(1.5, 1.5))];
        let (a, b) = residuals(&data, &model, None);
        assert!((a[0].1 - 0.5_f64.to_degrees()).abs() < 1e-12 && a == b);
        let exact = [Complex64::new(1.25, 1.0)];
        let (a, b) = residuals(&data, &model, Some(&exact));
        assert!((a[0].1 - 0.5_f64.to_degrees()).abs() < 1e-12);
        assert!((b[0].1 - 0.25_f64.to_degrees()).abs() < 1e-12);
    }
}
