//! The fit's tests: round trips of the theory's own histories, irregular
//! and partial histories, the data's own start, the standard errors'
//! coverage, and the histories refused.

use super::solver::far;
use super::start::estimate_roots;
use super::*;
use crate::method::Method;
use crate::reference::{table1, table1_initial};
use crate::solution::Solution;
use crate::test_support::Gauss;
use num_complex::Complex64;

fn history(s: &Solution, n: usize, dt: f64) -> Vec<Observation> {
    (0..n)
        .map(|k| {
            let t = dt * k as f64;
            Observation::complete(t, s.xi(t))
        })
        .collect()
}

fn trim_only() -> FitOptions {
    FitOptions {
        terms: FitTerms {
            trim: true,
            repose: false,
        },
        fit_spin: false,
    }
}

/// The theory's own noiseless history, fitted from roots 5 % off,
/// gives back its roots and arms to 1e-8 relative.
#[test]
fn round_trip_recovers_the_theorys_roots_and_arms() {
    let c = table1(2.0);
    let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
    let obs = history(&s, 200, 0.015);
    let r = s.roots();
    let start = (r.m1 * 1.05, r.m2 * 0.95);
    for (options, p) in [
        (trim_only(), c.p()),
        (
            FitOptions {
                fit_spin: true,
                ..trim_only()
            },
            c.p() * 1.001,
        ),
    ] {
        let f = fit(&obs, p, start, options).unwrap();
        let rel = |a: Complex64, b: Complex64| (a - b).norm() / b.norm();
        assert!(rel(f.m1, r.m1) < 1e-8, "m1 {} vs {}", f.m1, r.m1);
        assert!(rel(f.m2, r.m2) < 1e-8, "m2 {} vs {}", f.m2, r.m2);
        let arms = s.arms();
        assert!(rel(f.arms[0], arms.k1) < 1e-8 && rel(f.arms[1], arms.k2) < 1e-8);
        assert!((f.p_rad_s / c.p() - 1.0).abs() < 1e-8, "p {}", f.p_rad_s);
        assert!(
            rel(f.arms[2], arms.k3) < 1e-8,
            "K3 {} vs {}",
            f.arms[2],
            arms.k3
        );
        assert!(f.residual_rms < 1e-12, "{}", f.residual_rms);
    }
}

/// With the spin held 0.1 % off, the fit cannot be exact; with it
/// fitted, the fit is exact: --fit-spin does what it says.
#[test]
fn fitting_the_spin_removes_the_residual_of_a_wrong_spin() {
    let c = table1(2.0);
    let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
    let obs = history(&s, 200, 0.015);
    let r = s.roots();
    let held = fit(&obs, c.p() * 1.001, (r.m1, r.m2), trim_only()).unwrap();
    let fitted = fit(
        &obs,
        c.p() * 1.001,
        (r.m1, r.m2),
        FitOptions {
            fit_spin: true,
            ..trim_only()
        },
    )
    .unwrap();
    assert!(held.residual_rms > 1e-6, "{}", held.residual_rms);
    assert!(fitted.residual_rms < 1e-12, "{}", fitted.residual_rms);
}

/// The yaw of repose: a constant arm in the data is found, with the
/// trim arm, to 1e-8.
#[test]
fn round_trip_recovers_a_constant_arm() {
    let c = table1(2.0);
    let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
    let k0 = Complex64::new(0.001, -0.002);
    let obs: Vec<Observation> = (0..300)
        .map(|k| {
            let t = 0.01 * k as f64;
            Observation::complete(t, s.xi(t) + k0)
        })
        .collect();
    let r = s.roots();
    let f = fit(&obs, c.p(), (r.m1 * 1.1, r.m2 * 0.9), FitOptions::default()).unwrap();
    assert!((f.arms[3] - k0).norm() < 1e-10, "{}", f.arms[3]);
    assert!((f.m1 - r.m1).norm() / r.m1.norm() < 1e-8);
}

/// Irregular times, a gap, and alpha or beta missing at some points:
/// the fit uses what is there and is still exact.
#[test]
fn irregular_gappy_partial_history_still_fits_exactly() {
    let c = table1(2.0);
    let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
    let mut obs = Vec::new();
    let mut t = 0.0;
    let mut k = 0usize;
    while t < 2.5 {
        if !(1.0..1.4).contains(&t) {
            let z = s.xi(t);
            obs.push(Observation {
                t_s: t,
                beta_rad: (k % 5 != 3).then_some(z.re),
                alpha_rad: (k % 7 != 2).then_some(z.im),
            });
        }
        // Spacing between 0.005 and 0.025 s.
        t += 0.005 + 0.02 * ((k * 37 % 11) as f64 / 10.0);
        k += 1;
    }
    let r = s.roots();
    let f = fit(&obs, c.p(), (r.m1 * 1.05, r.m2 * 0.95), trim_only()).unwrap();
    assert!((f.m1 - r.m1).norm() / r.m1.norm() < 1e-8, "{}", f.m1);
    assert!((f.m2 - r.m2).norm() / r.m2.norm() < 1e-8, "{}", f.m2);
    assert!(f.angles < 2 * f.points);
}

/// The data's own frequency estimate (Prony) lies within 5 % of the
/// truth (2 % with noise), the noise level is estimated, and a fit
/// started from the data alone reaches the truth.
#[test]
fn the_datas_frequencies_start_a_fit_without_one() {
    let c = table1(2.0);
    let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
    let obs = history(&s, 300, 0.01);
    let r = s.roots();
    let (e1, e2) = estimate_roots(&obs, c.p(), FitTerms::default()).unwrap();
    assert!(
        (e1.im - r.m1.im).abs() < 0.05 * r.m1.im.abs(),
        "{e1} vs {}",
        r.m1
    );
    assert!(
        (e2.im - r.m2.im).abs() < 0.05 * r.m2.im.abs(),
        "{e2} vs {}",
        r.m2
    );
    // With noise of 0.01 deg on 1000 points the estimate holds to 2 %,
    // and the noise level is found to 10 %.
    let mut noise = Gauss::new(11);
    let sigma = 0.01f64.to_radians();
    let noisy: Vec<Observation> = (0..1000)
        .map(|k| {
            let t = 0.003 * k as f64;
            let z = s.xi(t) + Complex64::new(noise.next(), noise.next()) * sigma;
            Observation::complete(t, z)
        })
        .collect();
    let (n1, n2) = estimate_roots(&noisy, c.p(), FitTerms::default()).unwrap();
    assert!((n1 - r.m1).norm() < 0.02 * r.m1.norm(), "{n1} vs {}", r.m1);
    assert!((n2 - r.m2).norm() < 0.02 * r.m2.norm(), "{n2} vs {}", r.m2);
    let level = noise_level(&noisy).unwrap();
    assert!((level / sigma - 1.0).abs() < 0.1, "{level} vs {sigma}");
    // Without a start the data's own is used, and reaches the truth.
    let f = fit_from(&obs, c.p(), None, trim_only()).unwrap();
    assert_eq!(f.start, Start::Data);
    assert!((f.m1 - r.m1).norm() / r.m1.norm() < 1e-8, "{}", f.m1);
    assert!(f.residual_rms < 1e-12, "{}", f.residual_rms);
    assert!(far((r.m1 * 1.4, r.m2), (r.m1, r.m2)));
    assert!(!far((r.m1 * 1.2, r.m2 * 0.8), (r.m1, r.m2)));
}

/// The standard errors mean what they say: with Gaussian noise of
/// 0.01 deg on each angle of 200 points over 3 s, the true roots lie
/// within one standard error in about 68 % of 200 seeded fits and within
/// two in about 95 %.
#[test]
fn standard_errors_cover_the_truth_as_often_as_they_should() {
    let c = table1(2.0);
    let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
    let r = *s.roots();
    let truth = [r.m1.re, r.m1.im, r.m2.re, r.m2.im];
    let times: Vec<f64> = (0..200).map(|k| 0.015 * k as f64).collect();
    let sigma = 0.01f64.to_radians();
    let mut noise = Gauss::new(0x5EED);
    let (mut within1, mut within2, mut total) = ([0usize; 4], [0usize; 4], 0);
    for _ in 0..200 {
        let obs: Vec<Observation> = times
            .iter()
            .map(|&t| {
                let z = s.xi(t) + Complex64::new(noise.next(), noise.next()) * sigma;
                Observation::complete(t, z)
            })
            .collect();
        let f = fit(&obs, c.p(), (r.m1, r.m2), trim_only()).unwrap();
        let got = [f.m1.re, f.m1.im, f.m2.re, f.m2.im];
        let se = f.root_se();
        for i in 0..4 {
            let z = ((got[i] - truth[i]) / se[i]).abs();
            within1[i] += usize::from(z <= 1.0);
            within2[i] += usize::from(z <= 2.0);
        }
        total += 1;
    }
    for i in 0..4 {
        let (p1, p2) = (
            within1[i] as f64 / total as f64,
            within2[i] as f64 / total as f64,
        );
        assert!(
            (0.60..=0.76).contains(&p1),
            "parameter {i}: {p1} within 1 SE"
        );
        assert!(
            (0.92..=0.98).contains(&p2),
            "parameter {i}: {p2} within 2 SE"
        );
    }
}

/// Too short a history, NaN, and times that do not increase are errors,
/// not fits.
#[test]
fn bad_histories_are_refused_with_their_reason() {
    let start = (Complex64::new(-0.1, 7.0), Complex64::new(-0.1, -5.0));
    let few: Vec<Observation> = (0..3)
        .map(|k| Observation::complete(0.1 * k as f64, Complex64::new(0.1, 0.0)))
        .collect();
    assert!(matches!(
        fit(&few, 37.7, start, FitOptions::default()),
        Err(FitError::TooFew {
            angles: 6,
            unknowns: 12
        })
    ));
    let mut obs: Vec<Observation> = (0..20)
        .map(|k| Observation::complete(0.1 * k as f64, Complex64::new(0.1, 0.0)))
        .collect();
    obs[4].alpha_rad = Some(f64::NAN);
    assert_eq!(
        fit(&obs, 37.7, start, FitOptions::default()),
        Err(FitError::NotFinite { index: 4 })
    );
    obs[4].alpha_rad = None;
    obs[7].t_s = obs[6].t_s;
    assert_eq!(
        fit(&obs, 37.7, start, FitOptions::default()),
        Err(FitError::NotIncreasing { index: 7 })
    );
}

/// The spin enters only the trim arm: fitting it without that arm is
/// refused, by the options themselves and by the fit.
#[test]
fn fitting_the_spin_without_the_trim_arm_is_refused() {
    let spin_only = FitOptions {
        terms: FitTerms {
            trim: false,
            repose: true,
        },
        fit_spin: true,
    };
    assert_eq!(spin_only.validate(), Err(FitOptionsError::SpinWithoutTrim));
    assert_eq!(
        FitOptions {
            fit_spin: true,
            ..trim_only()
        }
        .validate()
        .map(|o| o.fit_spin),
        Ok(true)
    );
    let obs: Vec<Observation> = (0..20)
        .map(|k| Observation::complete(0.1 * k as f64, Complex64::new(0.1, 0.0)))
        .collect();
    let start = (Complex64::new(-0.1, 7.0), Complex64::new(-0.1, -5.0));
    assert_eq!(
        fit(&obs, 37.7, start, spin_only),
        Err(FitError::Options(FitOptionsError::SpinWithoutTrim))
    );
}
