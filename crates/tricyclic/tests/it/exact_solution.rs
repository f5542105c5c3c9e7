//! The exact solution against the equation it solves (76), its initial
//! conditions, the grid recurrence against direct evaluation, the zero-roll
//! limit, and the errors for bad input.
//!
//! (Over 500 lines, on purpose: the exact solution's checks (the equation
//! (76), initial conditions, grid, zero roll, bad input) share the report's
//! vehicle and their helpers.)

use num_complex::Complex64;
use tricyclic::{
    AeroCoefficients, Classification, Coefficients, DimensionalDerivatives, FlightCondition,
    InitialYaw, Method, Shape, Solution, SymmetricBody, TimeGrid, Trend, TricyclicError, Trim,
    reference,
};

fn table1_derivatives() -> DimensionalDerivatives {
    *reference::table1(2.0).derivatives()
}

fn table1() -> Coefficients {
    reference::table1(2.0)
}

fn ic10() -> InitialYaw {
    reference::table1_initial()
}

/// Relative residual of (76) at time t.
fn residual_76(c: &Coefficients, sol: &Solution, t: f64) -> f64 {
    let x0 = sol.xi_derivative(t, 0);
    let x1 = sol.xi_derivative(t, 1);
    let x2 = sol.xi_derivative(t, 2);
    let forcing = c.n3() * Complex64::new(0.0, c.p() * t).exp();
    let terms = [x2, c.n1() * x1, c.n2() * x0, forcing];
    let scale: f64 = terms.iter().map(|z| z.norm()).sum();
    (x2 + c.n1() * x1 + c.n2() * x0 - forcing).norm() / scale
}

#[test]
fn exact_solution_satisfies_eq76() {
    let mut cases = vec![(table1(), ic10())];
    // Magnus, phi_delta, rates and sideslip, a growing mode.
    let mut d = table1_derivatives();
    d.m_pb = 2.5;
    d.phi_delta_rad = 0.7;
    d.m_qa = 3.0;
    cases.push((
        Coefficients::new(d).unwrap(),
        InitialYaw::from_degrees(3.0, -4.0, 20.0, -15.0),
    ));
    for (c, ic) in cases {
        let sol = Solution::new(&c, &ic, Method::Exact).unwrap();
        for k in 0..=60 {
            let t = 0.05 * k as f64;
            let r = residual_76(&c, &sol, t);
            assert!(r < 1e-10, "residual {r:e} at t = {t}");
        }
    }
}

#[test]
fn exact_solution_reproduces_initial_conditions() {
    let ic = InitialYaw::from_degrees(3.0, -4.0, 20.0, -15.0);
    let sol = Solution::new(&table1(), &ic, Method::Exact).unwrap();
    let xi0 = sol.xi_derivative(0.0, 0);
    let xi0_dot = sol.xi_derivative(0.0, 1);
    assert!((xi0 - ic.xi0()).norm() < 1e-15 * ic.xi0().norm().max(1.0));
    assert!((xi0_dot - ic.xi0_dot()).norm() < 1e-13 * ic.xi0_dot().norm());
    let a = sol.angles(0.0);
    assert!((a.alpha_rad - ic.alpha_rad).abs() < 1e-15);
    assert!((a.beta_rad - ic.beta_rad).abs() < 1e-15);
}

#[test]
fn arm_vectors_sum_to_xi() {
    let sol = Solution::new(&table1(), &ic10(), Method::Exact).unwrap();
    for t in [0.0, 0.3, 1.1, 2.9] {
        let [a, b, c] = sol.arm_vectors(t);
        assert_eq!(a + b + c, sol.xi(t));
        // The trim arm keeps its length and turns with the body at p.
        assert!((c.norm() - sol.arms().k3.norm()).abs() < 1e-15);
    }
}

/// The recurrence on a uniform grid agrees with direct evaluation to 1e-12 of
/// the arms' size, over long grids, for decaying and growing motion.
#[test]
fn grid_recurrence_matches_direct_evaluation() {
    let mut growing = table1_derivatives();
    growing.m_qa = 4.0;
    growing.m_pb = 1.0;
    for d in [table1_derivatives(), growing] {
        let c = Coefficients::new(d).unwrap();
        for method in tricyclic::Method::ALL {
            let sol = Solution::new(&c, &ic10(), method).unwrap();
            for (t0, dt, n) in [(0.0, 1e-4, 10_000), (0.0, 0.05, 200), (1.3, 0.0137, 5_000)] {
                let grid = TimeGrid::with_len(t0, dt, n).unwrap();
                let mut out = vec![Complex64::new(0.0, 0.0); n];
                sol.xi_on_grid(&grid, &mut out).unwrap();
                for (k, xi) in out.iter().enumerate() {
                    let t = grid.time(k);
                    let scale: f64 = sol.arm_vectors(t).iter().map(|z| z.norm()).sum();
                    let err = (xi - sol.xi(t)).norm() / scale;
                    assert!(err < 1e-12, "{method}: relative error {err:e} at t = {t}");
                }
            }
        }
    }
}

#[test]
fn angles_on_grid_split_xi() {
    let sol = Solution::new(&table1(), &ic10(), Method::Exact).unwrap();
    let grid = TimeGrid::new(0.0, 1.1, 0.05).unwrap();
    let (mut alpha, mut beta) = (vec![0.0; grid.len()], vec![0.0; grid.len()]);
    sol.angles_on_grid(&grid, &mut alpha, &mut beta).unwrap();
    let mut xi = vec![Complex64::new(0.0, 0.0); grid.len()];
    sol.xi_on_grid(&grid, &mut xi).unwrap();
    let mut streamed = 0;
    sol.for_each_on_grid(&grid, |k, z| {
        assert_eq!(z, xi[k]);
        assert_eq!((alpha[k], beta[k]), (z.im, z.re));
        streamed += 1;
    });
    assert_eq!(streamed, grid.len());
    let mut short = vec![0.0; 3];
    let e = sol
        .angles_on_grid(&grid, &mut short, &mut beta)
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "output buffer has 3 points but the grid has 23"
    );
}

fn zero_roll() -> Coefficients {
    let mut d = table1_derivatives();
    d.p_rad_s = 0.0;
    d.delta_rad = 0.0;
    Coefficients::new(d).unwrap()
}

#[test]
fn zero_roll_frequencies_are_opposite() {
    let c = zero_roll();
    for method in Method::ALL {
        let sol = Solution::new(&c, &ic10(), method).unwrap();
        let r = sol.roots();
        assert_eq!(r.m1.im, -r.m2.im, "{method}");
        assert!(r.m1.im > 0.0);
        assert_eq!(r.m1.re, r.m2.re, "{method}");
    }
}

#[test]
fn zero_roll_in_plane_start_gives_planar_motion() {
    let c = zero_roll();
    let ic = InitialYaw::from_degrees(10.0, 0.0, 30.0, 0.0);
    for method in [Method::Exact, Method::VaughnFull] {
        let sol = Solution::new(&c, &ic, method).unwrap();
        let class = Classification::of(&sol);
        assert_eq!(class.shape, Shape::Planar, "{method}");
        assert_eq!(class.trend, Trend::Decaying);
        // beta stays zero (to rounding) along the whole motion.
        for k in 0..200 {
            assert!(sol.angles(0.01 * k as f64).beta_rad.abs() < 1e-15);
        }
    }
}

#[test]
fn zero_roll_families_of_figure10() {
    // Undamped, non-rolling: beta0' sets the shape, from planar through
    // elliptical to circular (|beta0'| = w alpha0, one arm vanishes).
    let mut d = table1_derivatives();
    d.p_rad_s = 0.0;
    d.delta_rad = 0.0;
    d.m_qa = 0.0;
    let c = Coefficients::new(d).unwrap();
    let w = (-d.m_alpha / d.i).sqrt();
    let shape = |beta_dot_deg_s: f64| {
        let ic = InitialYaw::from_degrees(10.0, 0.0, 0.0, beta_dot_deg_s);
        Classification::of(&Solution::new(&c, &ic, Method::Exact).unwrap())
    };
    assert_eq!(shape(0.0).shape, Shape::Planar);
    assert_eq!(shape(0.3 * w * 10.0).shape, Shape::Elliptical);
    assert_eq!(shape(w * 10.0).shape, Shape::Circular);
    assert_eq!(shape(w * 10.0).trend, Trend::Steady);
}

#[test]
fn rest_and_pure_trim_are_classified() {
    let mut d = table1_derivatives();
    d.delta_rad = 0.0;
    let c = Coefficients::new(d).unwrap();
    let sol = Solution::new(&c, &InitialYaw::default(), Method::Exact).unwrap();
    assert_eq!(Classification::of(&sol).shape, Shape::Rest);
    // Start exactly on the trim arm: xi0 = K3, xi0' = ip K3; only K3 remains.
    let c = table1();
    let k3 = *Solution::new(&c, &InitialYaw::default(), Method::Exact)
        .unwrap()
        .arms();
    let k3 = k3.k3;
    let ic = InitialYaw {
        alpha_rad: k3.im,
        beta_rad: k3.re,
        alpha_dot_rad_s: (Complex64::new(0.0, c.p()) * k3).im,
        beta_dot_rad_s: (Complex64::new(0.0, c.p()) * k3).re,
    };
    let sol = Solution::new(&c, &ic, Method::Exact).unwrap();
    assert_eq!(Classification::of(&sol).shape, Shape::Circular);
}

#[test]
fn statically_unstable_non_rolling_body_is_aperiodic_and_grows() {
    let mut d = table1_derivatives();
    d.p_rad_s = 0.0;
    d.delta_rad = 0.0;
    d.m_alpha = 500.0;
    let c = Coefficients::new(d).unwrap();
    let sol = Solution::new(
        &c,
        &InitialYaw::from_degrees(1.0, 0.5, 0.0, 0.0),
        Method::Exact,
    )
    .unwrap();
    let class = Classification::of(&sol);
    assert_eq!(class.shape, Shape::Aperiodic);
    assert_eq!(class.trend, Trend::Growing);
    // Vaughn's approximations need R^2 > 0.
    let e = Solution::new(&c, &ic10(), Method::VaughnFull).unwrap_err();
    assert!(matches!(e, TricyclicError::ImaginaryRadical { .. }), "{e}");
    assert!(
        e.to_string().contains("R^2 = (p Ix/2I)^2 - M_alpha/I > 0"),
        "{e}"
    );
}

#[test]
fn bad_inertia_is_an_error_naming_it() {
    for (ix, i, msg) in [
        (-3.37, 101.0, "Ix must be finite and > 0, got -3.37"),
        (0.0, 101.0, "Ix must be finite and > 0, got 0"),
        (
            f64::INFINITY,
            101.0,
            "Ix must be finite and > 0, got beyond the range of a double",
        ),
        (3.37, 0.0, "I must be finite and > 0, got 0"),
        (3.37, f64::NAN, "I must be finite and > 0, got not a number"),
    ] {
        let mut d = table1_derivatives();
        d.ix = ix;
        d.i = i;
        assert_eq!(Coefficients::new(d).unwrap_err().to_string(), msg);
    }
}

#[test]
fn nan_coefficients_are_errors_naming_them() {
    type Setter = fn(&mut DimensionalDerivatives);
    let cases: [(&str, Setter); 7] = [
        ("M_alpha", |d| d.m_alpha = f64::NAN),
        ("M_qa", |d| d.m_qa = f64::NAN),
        ("M_pb", |d| d.m_pb = f64::NAN),
        ("M_delta", |d| d.m_delta = f64::NAN),
        ("p", |d| d.p_rad_s = f64::NAN),
        ("delta", |d| d.delta_rad = f64::NAN),
        ("phi_delta", |d| d.phi_delta_rad = f64::NEG_INFINITY),
    ];
    for (name, set) in cases {
        let mut d = table1_derivatives();
        set(&mut d);
        let e = Coefficients::new(d).unwrap_err().to_string();
        assert!(
            e.starts_with(&format!("{name} must be finite, got ")),
            "{e}"
        );
    }
}

#[test]
fn bad_aero_inputs_are_errors_naming_them() {
    let vehicle = SymmetricBody {
        ix: 3.37,
        i: 101.0,
        reference_area: 0.442,
        reference_length: 0.75,
    };
    let aero = AeroCoefficients {
        cm_alpha: -30.0,
        cm_q_plus_alphadot: -1400.0,
        cm_pbeta: 0.0,
        cm_delta: 30.0,
        ..Default::default()
    };
    let flight = FlightCondition {
        dynamic_pressure: 400.35,
        speed: 5000.0,
        spin_rad_s: 37.7,
    };
    let trim = Trim::default();
    let e = |v: SymmetricBody, a: AeroCoefficients, f: FlightCondition| {
        Coefficients::from_aero(&v, &a, &f, &trim)
            .unwrap_err()
            .to_string()
    };
    assert_eq!(
        e(
            vehicle,
            aero,
            FlightCondition {
                speed: 0.0,
                ..flight
            }
        ),
        "speed V must be finite and > 0, got 0"
    );
    assert_eq!(
        e(
            vehicle,
            aero,
            FlightCondition {
                dynamic_pressure: -1.0,
                ..flight
            }
        ),
        "dynamic pressure q' must be finite and > 0, got -1"
    );
    assert_eq!(
        e(
            SymmetricBody {
                reference_area: 0.0,
                ..vehicle
            },
            aero,
            flight
        ),
        "reference area S must be finite and > 0, got 0"
    );
    assert_eq!(
        e(
            SymmetricBody {
                ix: -3.37,
                ..vehicle
            },
            aero,
            flight
        ),
        "Ix must be finite and > 0, got -3.37"
    );
    assert_eq!(
        e(
            vehicle,
            AeroCoefficients {
                cm_alpha: f64::NAN,
                ..aero
            },
            flight
        ),
        "Cm_alpha must be finite, got not a number"
    );
}

#[test]
fn nan_initial_conditions_are_errors() {
    let ic = InitialYaw {
        alpha_rad: f64::NAN,
        ..ic10()
    };
    let e = Solution::new(&table1(), &ic, Method::Exact)
        .unwrap_err()
        .to_string();
    assert_eq!(e, "alpha0 must be finite, got not a number");
}

#[test]
fn double_root_is_an_error() {
    // Non-rolling and critically damped: N1 = 4, N2 = 4, so m1 = m2 = -2.
    let d = DimensionalDerivatives {
        m_alpha: -4.0,
        m_qa: -4.0,
        m_pb: 0.0,
        m_delta: 0.0,
        ix: 0.5,
        i: 1.0,
        p_rad_s: 0.0,
        delta_rad: 0.0,
        phi_delta_rad: 0.0,
    };
    let e = Solution::new(&Coefficients::new(d).unwrap(), &ic10(), Method::Exact).unwrap_err();
    assert!(matches!(e, TricyclicError::DoubleRoot { .. }));
    let msg = e.to_string();
    assert!(
        msg.starts_with("double root of the characteristic equation (77): m1 = -2"),
        "{msg}"
    );
}

#[test]
fn trim_exactly_at_roll_resonance_is_an_error() {
    // Undamped, no Magnus: w1 = p Ix/2I + R equals p when p^2 (I - Ix) = -M_alpha I/I,
    // i.e. p = sqrt(-M_alpha / (I - Ix)).
    let mut d = table1_derivatives();
    d.m_qa = 0.0;
    d.p_rad_s = (-d.m_alpha / (d.i - d.ix)).sqrt();
    let c = Coefficients::new(d).unwrap();
    for method in [Method::Exact, Method::VaughnFull, Method::VaughnSimplified] {
        let e = Solution::new(&c, &ic10(), method).unwrap_err();
        assert!(
            matches!(e, TricyclicError::RollResonance { .. }),
            "{method}: {e}"
        );
        assert!(
            e.to_string()
                .starts_with("roll resonance: the spin i*p = i*"),
            "{e}"
        );
        assert!(e.to_string().contains("nutation (m1)"), "{e}");
    }
    // The epicyclic form has no trim arm and so no resonance.
    assert!(Solution::new(&c, &ic10(), Method::Epicyclic).is_ok());
    // With damping the exact arm is large but finite, and the amplification says so.
    d.m_qa = -13.935;
    let c = Coefficients::new(d).unwrap();
    let sol = Solution::new(&c, &ic10(), Method::Exact).unwrap();
    let st = tricyclic::Stability::new(&c);
    assert!((st.resonance.p_over_omega1 - 1.0).abs() < 1e-3);
    // At p = w1 the amplification is about w1 |w2| / (|lambda1| (w1 - w2)),
    // from |ip - m1| = |lambda1| and |ip - m2| ~ w1 - w2 (Vaughn's roots): ~45.
    let v = tricyclic::Roots::vaughn(&c).unwrap();
    let predicted = v.m1.im * v.m2.im.abs() / (v.m1.re.abs() * (v.m1.im - v.m2.im));
    let amp = st.resonance.trim_amplification;
    assert!(
        (amp / predicted - 1.0).abs() < 1e-2,
        "amplification {amp}, predicted {predicted}"
    );
    assert!(amp > 40.0);
    assert!(sol.arms().k3.norm() > 10.0 * table1_trim_static());
    // Vaughn's w1 = p Ix/2I + R does not depend on the damping, and the
    // simplified arms drop lambda, so they still meet the resonance exactly.
    let e = Solution::new(&c, &ic10(), Method::VaughnSimplified).unwrap_err();
    assert!(matches!(e, TricyclicError::RollResonance { .. }), "{e}");
}

/// |N3/N2|: the static trim of a non-rolling body (rad).
fn table1_trim_static() -> f64 {
    let c = table1();
    (c.n3() / c.n2()).norm()
}

/// The simplified arms (131)-(136), written out in the report's real form,
/// against the complex form the crate uses (m = i w in (83), (88), (89)).
#[test]
fn vaughn1968_eq131_136_real_form() {
    let mut d = table1_derivatives();
    d.m_pb = -1.5;
    let c = Coefficients::new(d).unwrap();
    let v = tricyclic::Roots::vaughn(&c).unwrap();
    let (w1, w2, p) = (v.m1.im, v.m2.im, d.p_rad_s);
    let ic = InitialYaw::from_degrees(4.0, -2.5, 12.0, -7.0);
    let (a0, b0, a0d, b0d) = (
        ic.alpha_rad,
        ic.beta_rad,
        ic.alpha_dot_rad_s,
        ic.beta_dot_rad_s,
    );
    let a3 = (d.m_delta * d.delta_rad / d.i) / (w2 * (p - w1) + p * (w1 - p));
    let a1 = -(b0d + w2 * a0 + (p - w2) * a3) / (w1 - w2);
    let b1 = (a0d - w2 * b0) / (w1 - w2);
    let a2 = (b0d + w1 * a0 + (p - w1) * a3) / (w1 - w2);
    let b2 = -(a0d - w1 * b0) / (w1 - w2);
    let arms = *Solution::new(&c, &ic, Method::VaughnSimplified)
        .unwrap()
        .arms();
    let close = |got: f64, want: f64| (got - want).abs() <= 1e-14 * want.abs().max(1e-3);
    assert!(
        close(arms.k3.im, a3) && arms.k3.re.abs() < 1e-18,
        "K3 {}",
        arms.k3
    );
    assert!(
        close(arms.k1.im, a1) && close(arms.k1.re, b1),
        "K1 {} vs {b1} + i {a1}",
        arms.k1
    );
    assert!(
        close(arms.k2.im, a2) && close(arms.k2.re, b2),
        "K2 {} vs {b2} + i {a2}",
        arms.k2
    );
    // (137)-(140): the same with A3 = 0.
    let epi = *Solution::new(&c, &ic, Method::Epicyclic).unwrap().arms();
    assert!(close(epi.k1.im, -(b0d + w2 * a0) / (w1 - w2)));
    assert!(close(epi.k2.im, (b0d + w1 * a0) / (w1 - w2)));
    assert!(close(epi.k1.re, b1) && close(epi.k2.re, b2));
}

#[test]
fn invalid_input_names_a_typed_quantity_that_prints_as_before() {
    use flight::{Coefficient, InputError, Quantity};
    let mut d = table1_derivatives();
    d.m_pb = f64::NAN;
    let e = Coefficients::new(d).unwrap_err();
    assert!(
        matches!(
            e,
            TricyclicError::Input(InputError::Invalid {
                quantity: Quantity::MPb,
                ..
            })
        ),
        "{e:?}"
    );
    for (q, text) in [
        (Quantity::Ix, "Ix"),
        (Quantity::I, "I"),
        (Quantity::MAlpha, "M_alpha"),
        (Quantity::MQa, "M_qa"),
        (Quantity::MPb, "M_pb"),
        (Quantity::MDelta, "M_delta"),
        (Quantity::Spin, "p"),
        (Quantity::Delta, "delta"),
        (Quantity::PhiDelta, "phi_delta"),
        (Quantity::DynamicPressure, "dynamic pressure q'"),
        (Quantity::Speed, "speed V"),
        (Quantity::ReferenceArea, "reference area S"),
        (Quantity::ReferenceLength, "reference length d"),
        (Quantity::Coefficient(Coefficient::CmAlpha), "Cm_alpha"),
        (
            Quantity::Coefficient(Coefficient::CmQPlusAlphadot),
            "Cm_q + Cm_alphadot",
        ),
        (Quantity::Coefficient(Coefficient::CmPbeta), "Cm_pbeta"),
        (Quantity::Coefficient(Coefficient::CmDelta), "Cm_delta"),
        (Quantity::ExtraMomentRe, "extra moment (real part)"),
        (Quantity::ExtraMomentIm, "extra moment (imaginary part)"),
        (Quantity::Alpha0, "alpha0"),
        (Quantity::Beta0, "beta0"),
        (Quantity::Alpha0Dot, "alpha0'"),
        (Quantity::Beta0Dot, "beta0'"),
    ] {
        assert_eq!(q.to_string(), text);
    }
}

#[test]
fn extreme_values_print_in_exponent_form() {
    let mut d = table1_derivatives();
    d.ix = -1e308;
    assert_eq!(
        Coefficients::new(d).unwrap_err().to_string(),
        "Ix must be finite and > 0, got -1e308"
    );
}

#[test]
fn overflowing_magnus_coefficient_is_refused() {
    use flight::{Coefficient, InputError, Quantity};
    use tricyclic::reference::{TABLE1_AERO, TABLE1_FLIGHT, TABLE1_VEHICLE};
    let (vehicle, flight) = (TABLE1_VEHICLE, TABLE1_FLIGHT);
    let aero = AeroCoefficients {
        cm_pbeta: 1e308,
        ..TABLE1_AERO
    };
    let e = Coefficients::from_aero(&vehicle, &aero, &flight, &Trim::default()).unwrap_err();
    // A derived quantity, named with the coefficient and the flight
    // condition it comes from, and its own value.
    let names = |e: &TricyclicError| match e {
        TricyclicError::Input(InputError::Derived { derived, .. }) => derived.inputs.clone(),
        other => panic!("expected a derived quantity, got {other:?}"),
    };
    assert!(
        names(&e).contains(&Quantity::Coefficient(Coefficient::CmPbeta)),
        "{e:?}"
    );
    assert!(
        e.to_string().starts_with(
            "M_pb = Cm_pbeta q'S d^2/(2V) (from Cm_pbeta, dynamic pressure q', \
             reference area S, reference length d, speed V) must be at most 1e150"
        ),
        "{e}"
    );
    // M_pb = 1e198: finite, but its square is not.
    let aero = AeroCoefficients {
        cm_pbeta: 1e200,
        ..aero
    };
    let e = Coefficients::from_aero(&vehicle, &aero, &flight, &Trim::default()).unwrap_err();
    assert!(
        names(&e).contains(&Quantity::Coefficient(Coefficient::CmPbeta)),
        "{e:?}"
    );
}

#[test]
fn derivatives_with_non_finite_derived_quantities_are_refused() {
    use flight::{InputError, Quantity};
    type Setter = fn(&mut DimensionalDerivatives);
    let cases: [(Quantity, Setter); 6] = [
        (Quantity::I, |d| d.i = 1e-310),
        (Quantity::Spin, |d| d.p_rad_s = 1e308),
        (Quantity::MAlpha, |d| d.m_alpha = -1e300),
        (Quantity::MPb, |d| d.m_pb = 1e307),
        (Quantity::MDelta, |d| d.m_delta = 1e308),
        // N1 is finite, but N1^2/4 overflows.
        (Quantity::MQa, |d| d.m_qa = -1e200),
    ];
    for (want, set) in cases {
        let mut d = table1_derivatives();
        set(&mut d);
        match Coefficients::new(d) {
            Err(TricyclicError::Input(InputError::Derived { derived, .. })) => {
                assert!(derived.inputs.contains(&want), "{want}: {derived:?}")
            }
            other => panic!("{want}: expected a derived quantity, got {other:?}"),
        }
    }
}
