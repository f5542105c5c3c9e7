//! The figures of the quasi-linear theory's amplitudes (docs/model.md §23):
//! the amplitude plane, K2 against K1, with the theory's path, the 6-DOF's
//! arm sizes from windowed fits, the equilibria with their stability and a
//! few flow lines of the amplitude equations; and the arm sizes against
//! time with the 6-DOF's total angle, whose envelope they bound.

use super::style::{BLUE, Dash, GREEN, GREY, Look, Marker, ORANGE, PURPLE, SIXDOF, SKY, VERMILION};
use super::{Curve, Frame, Shape, TIME_DESC};
use crate::report::comparison::Comparison;
use crate::report::summary::CaseSummary;
use anyhow::{Result, anyhow};
use tricyclic::amplitude::AmplitudeRun;
use tricyclic::budget;

/// The flow lines' starts, as fractions of the plane's window in K1 and K2.
const FLOW_STARTS: [(f64, f64); 10] = [
    (0.05, 0.3),
    (0.05, 0.9),
    (0.3, 0.05),
    (0.9, 0.05),
    (0.3, 0.3),
    (0.6, 0.6),
    (0.9, 0.9),
    (0.3, 0.9),
    (0.9, 0.3),
    (0.6, 0.15),
];

/// Steps of each flow line.
const FLOW_STEPS: usize = 400;

/// The look of the flow lines: thin grey, context.
const FLOW: Look = Look::line(GREY, Dash::Solid).width(1);
/// The look of the theory's path and arms (dashed: a theory).
const THEORY: Look = Look::line(BLUE, Dash::Long);
/// The look of the theory's envelope of the arms.
const ENVELOPE: Look = Look::line(PURPLE, Dash::Long).width(1);
/// The look of the 6-DOF's arms from windowed fits.
const FITS: Look = Look::marks(PURPLE, Marker::Ring);

/// The look of an equilibrium of `stability`: each its own marker.
fn point_look(stability: &str) -> Look {
    let look = match stability {
        "stable" => Look::marks(GREEN, Marker::Dot),
        "unstable" => Look::marks(VERMILION, Marker::Ring),
        "saddle" => Look::marks(ORANGE, Marker::Square),
        _ => Look::marks(plotters::style::BLACK, Marker::OpenTriangle),
    };
    look.marker_size(7)
}

/// The amplitude plane of `summary`'s case (module docs). `run` is the
/// theory's run of the amplitude equations.
pub(crate) fn plane(
    cmp: &Comparison<'_>,
    summary: &CaseSummary,
    run: &AmplitudeRun,
) -> Result<String> {
    let report = summary
        .amplitude_plane
        .as_ref()
        .ok_or_else(|| anyhow!("the case has no amplitude plane"))?;
    let plane = report.end.as_ref().unwrap_or(&report.launch);
    let path: Vec<(f64, f64)> = run
        .arms
        .iter()
        .map(|a| (a.k1_rad.to_degrees(), a.k2_rad.to_degrees()))
        .collect();
    let windows: Vec<(f64, f64)> = summary
        .mode_windows_6dof
        .iter()
        .map(|w| (w.k1_deg.unwrap_or(0.0), w.k2_deg.unwrap_or(0.0)))
        .collect();
    // The window: the path, the fits and the equilibria inside the plane
    // examined, with room around them.
    let extent = path
        .iter()
        .chain(&windows)
        .map(|&(a, b)| a.max(b))
        .chain(
            plane
                .critical_points
                .iter()
                .map(|p| p.k1_deg.max(p.k2_deg))
                .filter(|&k| k < plane.k_max_deg),
        )
        .filter(|k| k.is_finite())
        .fold(0.0_f64, f64::max);
    let r = (1.2 * extent).min(plane.k_max_deg).max(1e-6);
    // Flow lines at the launch conditions (the end's where they vary).
    let t = cmp.case.theory();
    let state = if report.end.is_some() {
        run.end
    } else {
        t.launch_state()
    };
    let rates = [summary.theory.lambda1_per_s, summary.theory.lambda2_per_s];
    let fastest = rates.iter().fold(0.0_f64, |m, l| m.max(l.abs())).max(1e-3);
    let starts: Vec<(f64, f64)> = FLOW_STARTS
        .iter()
        .map(|&(a, b)| ((a * r).to_radians(), (b * r).to_radians()))
        .collect();
    let flow = budget::amplitude_flow(
        t,
        &state,
        &starts,
        0.1 / fastest,
        FLOW_STEPS,
        (2.0 * r).to_radians(),
    )
    .unwrap_or_default();
    let mut curves = Vec::new();
    for line in &flow {
        let pts: Vec<(f64, f64)> = line
            .iter()
            .map(|&(a, b)| (a.to_degrees(), b.to_degrees()))
            .filter(|&(a, b)| a <= r && b <= r)
            .collect();
        // A marker at each line's end shows which way it flows.
        if let Some(&end) = pts.last() {
            curves.push(Curve::new(
                "",
                Look::marks(GREY, Marker::Triangle),
                vec![end],
            ));
        }
        curves.push(Curve::new("flow of the amplitude equations", FLOW, pts));
    }
    curves.push(Curve::new("theory (amplitude equations)", THEORY, path));
    curves.push(Curve::new("6-DOF, windowed fits", FITS, windows));
    for p in &plane.critical_points {
        if p.k1_deg <= r && p.k2_deg <= r {
            let label = format!("{} equilibrium", p.stability);
            let point = vec![(p.k1_deg, p.k2_deg)];
            curves.push(Curve::new(label, point_look(&p.stability), point));
        }
    }
    let frame = Frame {
        title: cmp.case.name(),
        x_desc: "K1, the nutation arm (deg)",
        y_desc: "K2, the precession arm (deg)",
        shape: Shape::Square,
    };
    frame.draw(0.0..r, 0.0..r, curves)
}

/// The arm sizes against time (module docs): the theory's K1 and K2 and its
/// envelope K1 + K2, |K1 - K2|; the 6-DOF's total angle and its windowed
/// fits' arm sizes.
pub(crate) fn arms(
    cmp: &Comparison<'_>,
    summary: &CaseSummary,
    run: &AmplitudeRun,
) -> Result<String> {
    let deg = f64::to_degrees;
    let k1: Vec<(f64, f64)> = run.arms.iter().map(|a| (a.t_s, deg(a.k1_rad))).collect();
    let k2: Vec<(f64, f64)> = run.arms.iter().map(|a| (a.t_s, deg(a.k2_rad))).collect();
    let outer: Vec<(f64, f64)> = run
        .arms
        .iter()
        .map(|a| (a.t_s, deg(a.k1_rad + a.k2_rad)))
        .collect();
    let inner: Vec<(f64, f64)> = run
        .arms
        .iter()
        .map(|a| (a.t_s, deg((a.k1_rad - a.k2_rad).abs())))
        .collect();
    let total: Vec<(f64, f64)> = cmp
        .times
        .iter()
        .zip(&cmp.truth_xi)
        .map(|(&t, z)| (t, deg(z.norm())))
        .collect();
    let y_max = outer
        .iter()
        .chain(&total)
        .map(|p| p.1)
        .filter(|v| v.is_finite())
        .fold(0.0_f64, f64::max)
        .max(1e-9)
        * 1.08;
    let fits = |j: usize| -> Vec<(f64, f64)> {
        summary
            .mode_windows_6dof
            .iter()
            .filter_map(|w| [w.k1_deg, w.k2_deg][j].map(|k| (w.t_s, k)))
            .collect()
    };
    let curves = vec![
        Curve::new("6-DOF total angle |xi|", SIXDOF.width(1), total),
        Curve::new(
            "theory K1 + K2 and |K1 - K2|, the envelope",
            ENVELOPE,
            outer,
        ),
        Curve::new("", ENVELOPE, inner),
        Curve::new("theory K1", Look::line(VERMILION, Dash::Short), k1),
        Curve::new("theory K2", Look::line(GREEN, Dash::Dotted), k2),
        Curve::new(
            "6-DOF K1, windowed fits",
            Look::marks(ORANGE, Marker::Ring),
            fits(0),
        ),
        Curve::new(
            "6-DOF K2, windowed fits",
            Look::marks(SKY, Marker::OpenTriangle),
            fits(1),
        ),
    ];
    let frame = Frame {
        title: cmp.case.name(),
        x_desc: TIME_DESC,
        y_desc: "angle (deg)",
        shape: Shape::Wide,
    };
    frame.draw(cmp.grid.t0_s()..cmp.grid.t_end_s(), 0.0..y_max, curves)
}
