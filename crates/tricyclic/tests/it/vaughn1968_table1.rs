//! The report's Table I example and every number it prints (docs/model.md §8).
//!
//! How the report prints its numbers, found by reproducing them:
//!
//! - tau and the tricyclic arms are rounded to the printed digits.
//! - M_alpha = q' S d Cm_alpha = -3981.48 is printed as -3982, within one unit
//!   of the last digit but not its rounding; the difference (1.3e-4 relative)
//!   is too small to matter anywhere else in the table.
//! - M_q + M_alphadot = -13.9352 is printed as -13.93 and lambda1 = -0.075862
//!   as -0.0758: the damping quantities are truncated (or carried from the
//!   rounded -13.93 and tau = 0.0997: M_qa/(2I)(1 + tau) = -0.075836). Both
//!   are checked to the printed digits by truncation, and from the printed
//!   intermediates by rounding.
//! - The report prints R = 6.307, but its own inputs give R = 6.3100, so
//!   w1,2 = p Ix/(2I) +- R = 6.9390, -5.6811 rather than the printed 6.936,
//!   -5.678. The tests check the frequencies from the inputs, and check that
//!   the printed ones are exactly what R = 6.307 gives.
//! - The tricyclic arms (A1 = 4.705, A2 = 5.354, A3 = -0.0591) agree with the
//!   frequencies from the inputs to the printed digits (with R = 6.307, A2
//!   would print 5.355). The epicyclic arms (4.501, 5.499) were evidently
//!   computed with the slipped R: from the inputs they are 4.5016 and 5.4984,
//!   one unit off in the last digit, and with w1,2 = 6.936, -5.678 they round
//!   to the printed values. Both facts are checked.

use num_complex::Complex64;
use tricyclic::{
    Classification, Coefficients, InitialYaw, Method, Roots, Shape, Solution, Stability, Trend,
    reference,
};

fn table1(delta_deg: f64) -> Coefficients {
    reference::table1(delta_deg)
}

fn ic() -> InitialYaw {
    reference::table1_initial()
}

/// `value` rounds to `printed` at `decimals` decimal places.
fn assert_rounds_to(what: &str, value: f64, printed: f64, decimals: i32) {
    let unit = 10f64.powi(-decimals);
    assert!(
        (value - printed).abs() <= 0.5 * unit * (1.0 + 1e-9),
        "{what}: {value} does not round to the printed {printed}"
    );
}

/// `value` truncates (towards zero) to `printed` at `decimals` decimal places.
fn assert_truncates_to(what: &str, value: f64, printed: f64, decimals: i32) {
    let scale = 10f64.powi(decimals);
    let truncated = (value * scale).trunc() / scale;
    assert!(
        (truncated - printed).abs() < 1e-9,
        "{what}: {value} does not truncate to the printed {printed}"
    );
}

fn deg(z: Complex64) -> Complex64 {
    z * 180.0 / std::f64::consts::PI
}

#[test]
fn vaughn1968_table1_inputs() {
    let (v, a, f) = (
        reference::TABLE1_VEHICLE,
        reference::TABLE1_AERO,
        reference::TABLE1_FLIGHT,
    );
    assert_eq!(
        (v.ix, v.i, v.reference_area, v.reference_length),
        (3.37, 101.0, 0.442, 0.75)
    );
    assert_eq!(
        (a.cm_alpha, a.cm_q_plus_alphadot, a.cm_pbeta, a.cm_delta),
        (-30.0, -1400.0, 0.0, 30.0)
    );
    assert_eq!(
        (f.dynamic_pressure, f.speed, f.spin_rad_s),
        (400.35, 5000.0, 37.7)
    );
    assert_eq!(table1(2.0).derivatives().delta_rad, 2f64.to_radians());
    assert_eq!(ic(), InitialYaw::from_degrees(10.0, 0.0, 0.0, 0.0));
}

#[test]
fn vaughn1968_table1_dimensional_derivatives() {
    let d = *table1(2.0).derivatives();
    // q' S d Cm_alpha = -3981.48 from the inputs; the report prints -3982,
    // within one unit of its last digit (it does not round or truncate to it).
    assert!((d.m_alpha - (-3_981.480_75)).abs() < 1e-9);
    assert!((d.m_alpha - (-3982.0)).abs() <= 1.0);
    assert_truncates_to("M_q + M_alphadot", d.m_qa, -13.93, 2);
    assert!((d.m_qa - (-13.935_182_625)).abs() < 1e-9);
}

#[test]
fn vaughn1968_table1_tau() {
    let s = Stability::new(&table1(2.0));
    assert_rounds_to("tau", s.tau.unwrap(), 0.0997, 4);
    // S = (p Ix/2I)^2/(M_alpha/I) < 0: statically stable, stable at any spin.
    assert!(s.s_g.unwrap() < 0.0 && s.statically_stable && s.gyroscopically_stable);
}

#[test]
fn vaughn1968_table1_damping_rates() {
    let r = Roots::vaughn(&table1(2.0)).unwrap();
    assert_truncates_to("lambda1", r.m1.re, -0.0758, 4);
    assert_truncates_to("lambda2", r.m2.re, -0.0621, 4);
    assert_rounds_to("lambda2", r.m2.re, -0.0621, 4);
    // From the printed intermediates M_qa = -13.93 and tau = 0.0997, (129)
    // gives the printed values by rounding.
    let b = -13.93 / (2.0 * 101.0);
    assert_rounds_to(
        "lambda1 from printed M_qa, tau",
        b * (1.0 + 0.0997),
        -0.0758,
        4,
    );
    assert_rounds_to(
        "lambda2 from printed M_qa, tau",
        b * (1.0 - 0.0997),
        -0.0621,
        4,
    );
    // The exact roots agree with Vaughn's to 1e-5 1/s here.
    let e = Roots::exact(&table1(2.0));
    assert!((e.m1.re - r.m1.re).abs() < 1e-5 && (e.m2.re - r.m2.re).abs() < 1e-5);
}

#[test]
fn vaughn1968_table1_frequencies() {
    let c = table1(2.0);
    let r = Roots::vaughn(&c).unwrap();
    // From the inputs: R = 6.3100, w1,2 = 6.9390, -5.6811.
    assert_rounds_to("R", c.r_squared().sqrt(), 6.3100, 4);
    assert_rounds_to("w1 from inputs", r.m1.im, 6.9390, 4);
    assert_rounds_to("w2 from inputs", r.m2.im, -5.6811, 4);
    // The printed 6.936, -5.678 are p Ix/(2I) +- the printed R = 6.307.
    let a = c.half_gyro_frequency();
    assert_rounds_to("printed w1", a + 6.307, 6.936, 3);
    assert_rounds_to("printed w2", a - 6.307, -5.678, 3);
    // The exact frequencies differ from Vaughn's by about b^2/(2R) ~ 4e-4.
    let e = Roots::exact(&c);
    assert_rounds_to("exact w1", e.m1.im, 6.9386, 4);
    assert_rounds_to("exact w2", e.m2.im, -5.6807, 4);
}

#[test]
fn vaughn1968_table1_tricyclic_arms() {
    let c = table1(2.0);
    for method in [Method::Exact, Method::VaughnFull, Method::VaughnSimplified] {
        let arms = *Solution::new(&c, &ic(), method).unwrap().arms();
        let (k1, k2, k3) = (deg(arms.k1), deg(arms.k2), deg(arms.k3));
        assert_rounds_to(&format!("{method} A1"), k1.im, 4.705, 3);
        assert_rounds_to(&format!("{method} A2"), k2.im, 5.354, 3);
        assert_rounds_to(&format!("{method} A3"), k3.im, -0.0591, 4);
        // The report prints B1 = B2 = B3 = 0 for the simplified arms; the
        // exact arms have small beta parts, of the size lambda/w times A.
        let b_bound = if method == Method::VaughnSimplified {
            1e-15
        } else {
            0.06
        };
        for (name, b) in [("B1", k1.re), ("B2", k2.re), ("B3", k3.re)] {
            assert!(b.abs() <= b_bound, "{method} {name} = {b}");
        }
    }
}

#[test]
fn vaughn1968_table1_epicyclic_arms() {
    let c = table1(0.0);
    for method in [Method::Exact, Method::VaughnSimplified, Method::Epicyclic] {
        let arms = *Solution::new(&c, &ic(), method).unwrap().arms();
        let (a1, a2) = (deg(arms.k1).im, deg(arms.k2).im);
        // From the inputs: one unit off the printed 4.501 and 5.499.
        assert!((a1 - 4.501).abs() <= 1e-3, "{method} A1 = {a1}");
        assert!((a2 - 5.499).abs() <= 1e-3, "{method} A2 = {a2}");
        assert_eq!(arms.k3, Complex64::new(0.0, 0.0));
    }
    // With the printed frequencies, (137)-(140) give the printed arms:
    // A1 = -w2 alpha0/(w1 - w2), A2 = w1 alpha0/(w1 - w2).
    let (w1, w2) = (6.936, -5.678);
    assert_rounds_to("A1 with printed w", -w2 * 10.0 / (w1 - w2), 4.501, 3);
    assert_rounds_to("A2 with printed w", w1 * 10.0 / (w1 - w2), 5.499, 3);
}

#[test]
fn vaughn1968_table1_motion_classes() {
    let tri = Solution::new(&table1(2.0), &ic(), Method::Exact).unwrap();
    let epi = Solution::new(&table1(0.0), &ic(), Method::Exact).unwrap();
    assert_eq!(
        Classification::of(&tri),
        Classification {
            shape: Shape::Tricyclic,
            trend: Trend::Decaying
        }
    );
    assert_eq!(
        Classification::of(&epi),
        Classification {
            shape: Shape::Epicyclic,
            trend: Trend::Decaying
        }
    );
}

#[test]
fn vaughn1968_table1_epicyclic_beta_first_grows_positive() {
    // docs/model.md §2: from alpha = 10 deg, beta = 0, beta first grows positive.
    // With xi0 = i alpha0, xi0' = 0 and M_pb = 0, (76) gives
    //   xi''(0)  = -N2 xi0 + N3 = i c,  c = (M_alpha alpha0 + M_delta delta)/I,
    //   xi'''(0) = -N1 xi''(0) + i p N3,
    //   Re xi'''(0) = -(p Ix/I) c - p M_delta delta/I.
    // Without trim this is -(p Ix/I)(M_alpha/I) alpha0 > 0, so beta ~ t^3 > 0.
    let epi = Solution::new(&table1(0.0), &ic(), Method::Exact).unwrap();
    for k in 1..=10 {
        let t = 0.005 * k as f64;
        assert!(epi.angles(t).beta_rad > 0.0, "beta({t}) <= 0");
    }
    // With the 2 deg trim the body-fixed moment turning at p dominates, so
    // Re xi'''(0) < 0 and beta first goes negative.
    let c = table1(2.0);
    let tri = Solution::new(&c, &ic(), Method::Exact).unwrap();
    let d = c.derivatives();
    let cc = (d.m_alpha * 10f64.to_radians() + d.m_delta * d.delta_rad) / d.i;
    let predicted = -(d.p_rad_s * d.ix / d.i) * cc - d.p_rad_s * d.m_delta * d.delta_rad / d.i;
    assert!((tri.xi_derivative(0.0, 3).re - predicted).abs() < 1e-12 * predicted.abs());
    assert!(predicted < 0.0);
    assert!(tri.angles(0.01).beta_rad < 0.0);
}
