//! Property tests of the exact solution and of Vaughn's approximations over
//! random coefficients around the report's Table I vehicle (Ix 3.37, I 101,
//! M_alpha -3981, M_qa -13.9, M_pb 0, M_delta delta ~139, p 37.7).
//!
//! Three families of coefficients are drawn:
//!
//! - statically stable, M_alpha in [-8000, -100] (the report's fin-stabilised
//!   rocket; S < 0, stable at any spin);
//! - statically unstable but gyroscopically stable, M_alpha > 0 derived from a
//!   gyroscopic stability factor S in [1.2, 5] (102), so that
//!   R^2 = (p Ix/2I)^2 - M_alpha/I = (p Ix/2I)^2 (1 - 1/S) > 0 with margin;
//! - gyroscopically unstable, S in [0.2, 0.9] (R^2 < 0): only the exact method
//!   applies, and one mode always grows.
//!
//! Damping M_qa in [-40, 5] (positive: dynamically unstable), Magnus M_pb in
//! [-5, 5], trim M_delta delta up to ~400 (a quarter of the cases untrimmed),
//! phi_delta in [-pi, pi], initial angles up to 0.3 rad and rates up to 2 rad/s.
//! Cases near roll resonance (with trim, the spin within 5 % of a modal
//! frequency; in the convergence tests, within 5 % of the largest modal
//! frequency) or near a double root (|m1 - m2| < 5 % of |m1| + |m2|) are
//! skipped.
//!
//! The identities (arms sum to xi0, xi'(0) = xi0', Vieta, (130), (129)) hold to
//! rounding. The convergence tests measure observed orders of the neglected
//! terms from three step sizes eps, eps/2, eps/4; run them with `--nocapture`
//! to see the range of observed orders over the random cases.
//!
//! Failure persistence is off, so a failing case leaves no regression file;
//! the failing input is printed in the panic message.
//!
//! (Over 500 lines, on purpose: the property tests of the four forms share
//! their generators and the convergence-order helper, and are read as one
//! table of orders.)

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::f64::consts::PI;

use num_complex::Complex64;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use tricyclic::{
    Arms, Classification, Coefficients, DimensionalDerivatives, InitialYaw, Method, Roots,
    Solution, Trend, TricyclicError,
};

/// Skip a trimmed case when |p - w| is below this fraction of the frequency.
const RESONANCE_MARGIN: f64 = 0.05;
/// Skip a case when |m1 - m2| is below this fraction of |m1| + |m2|.
const DOUBLE_ROOT_MARGIN: f64 = 0.05;
/// Size of the small parameter at the largest step of the convergence tests,
/// relative to the smaller of R and the distance of the spin from the modes.
const TARGET: f64 = 4e-3;
/// Accepted observed orders for a method of order 2 and of order 1.
const ORDER_2: (f64, f64) = (1.8, 2.2);
const ORDER_1: (f64, f64) = (0.8, 1.2);

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Family {
    /// M_alpha < 0: stable at any spin.
    StaticallyStable,
    /// M_alpha > 0 with S in [1.2, 5]: a spin-stabilised body.
    GyroscopicallyStable,
    /// M_alpha > 0 with S in [0.2, 0.9]: R^2 < 0.
    GyroscopicallyUnstable,
}

const VAUGHN_FAMILIES: &[Family] = &[Family::StaticallyStable, Family::GyroscopicallyStable];
const ALL_FAMILIES: &[Family] = &[
    Family::StaticallyStable,
    Family::GyroscopicallyStable,
    Family::GyroscopicallyUnstable,
];

#[derive(Debug, Clone, Copy)]
struct Case {
    family: Family,
    d: DimensionalDerivatives,
    ic: InitialYaw,
}

impl Case {
    fn coefficients(&self) -> Coefficients {
        Coefficients::new(self.d).expect("generated derivatives are finite with Ix, I > 0")
    }

    fn with(&self, change: impl FnOnce(&mut DimensionalDerivatives)) -> Self {
        let mut case = *self;
        change(&mut case.d);
        case
    }

    fn has_trim(&self) -> bool {
        self.d.m_delta * self.d.delta_rad != 0.0
    }

    fn solve(&self, c: &Coefficients, method: Method) -> Solution {
        Solution::new(c, &self.ic, method)
            .unwrap_or_else(|e| panic!("{method} failed on a regular case: {e}"))
    }
}

fn case_strategy(families: &'static [Family]) -> impl Strategy<Value = Case> {
    let inertia = (0.5f64..10.0, 20.0f64..300.0);
    let spin = (0.0f64..60.0, any::<bool>());
    let statics = (-8000.0f64..-100.0, 1.2f64..5.0, 0.2f64..0.9);
    let damping = (-40.0f64..5.0, -5.0f64..5.0);
    let trim = (
        0.0f64..12_000.0,
        prop_oneof![1 => Just(0.0), 3 => -0.035f64..0.035],
        -PI..PI,
    );
    let ic = (-0.3f64..0.3, -0.3f64..0.3, -2.0f64..2.0, -2.0f64..2.0);
    (
        prop::sample::select(families),
        inertia,
        spin,
        statics,
        damping,
        trim,
        ic,
    )
        .prop_map(
            |(
                family,
                (ix, i),
                (p_mag, negative),
                (m_alpha_stable, s_stable, s_unstable),
                (m_qa, m_pb),
                (m_delta, delta_rad, phi_delta_rad),
                (alpha_rad, beta_rad, alpha_dot_rad_s, beta_dot_rad_s),
            )| {
                // The spin-stabilised families need some spin: |p| in [5, 60].
                let p_mag = match family {
                    Family::StaticallyStable => p_mag,
                    _ => 5.0 + p_mag * (55.0 / 60.0),
                };
                let p = if negative { -p_mag } else { p_mag };
                let a = p * ix / (2.0 * i);
                // S = (p Ix/2I)^2 / (M_alpha/I) (102), so M_alpha = I a^2 / S.
                let m_alpha = match family {
                    Family::StaticallyStable => m_alpha_stable,
                    Family::GyroscopicallyStable => i * a * a / s_stable,
                    Family::GyroscopicallyUnstable => i * a * a / s_unstable,
                };
                Case {
                    family,
                    d: DimensionalDerivatives {
                        m_alpha,
                        m_qa,
                        m_pb,
                        m_delta,
                        ix,
                        i,
                        p_rad_s: p,
                        delta_rad,
                        phi_delta_rad,
                    },
                    ic: InitialYaw {
                        alpha_rad,
                        beta_rad,
                        alpha_dot_rad_s,
                        beta_dot_rad_s,
                    },
                }
            },
        )
}

/// Whether every |p - w| is at least [`RESONANCE_MARGIN`] of |w| (`strict`:
/// of the largest |w|).
fn clear_of_resonance(p: f64, omegas: &[f64], strict: bool) -> bool {
    let largest = omegas.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    omegas.iter().all(|&w| {
        let reference = if strict { largest } else { w.abs() };
        (p - w).abs() >= RESONANCE_MARGIN * reference
    })
}

/// Not near a double root and, with trim, not near roll resonance with any
/// exact or Vaughn frequency.
fn regular(c: &Coefficients, trim: bool, strict: bool) -> bool {
    let exact = Roots::exact(c);
    if (exact.m1 - exact.m2).norm() < DOUBLE_ROOT_MARGIN * (exact.m1.norm() + exact.m2.norm()) {
        return false;
    }
    if !trim {
        return true;
    }
    let mut omegas = exact.omegas().to_vec();
    if let Ok(v) = Roots::vaughn(c) {
        omegas.extend(v.omegas());
    }
    clear_of_resonance(c.p(), &omegas, strict)
}

/// sum_j |K_j^approx - K_j^exact| / sum_j |K_j^exact|.
fn arm_error(approx: &Arms, exact: &Arms) -> f64 {
    let diff: f64 = approx
        .as_array()
        .iter()
        .zip(exact.as_array())
        .map(|(a, e)| (a - e).norm())
        .sum();
    let size: f64 = exact.as_array().iter().map(|k| k.norm()).sum();
    diff / size
}

/// (|m1^approx - m1^exact| + |m2^approx - m2^exact|) / (|m1^exact| + |m2^exact|).
fn root_error(approx: &Roots, exact: &Roots) -> f64 {
    ((approx.m1 - exact.m1).norm() + (approx.m2 - exact.m2).norm())
        / (exact.m1.norm() + exact.m2.norm())
}

/// Observed orders log2(e(eps)/e(eps/2)) and log2(e(eps/2)/e(eps/4)).
fn observed_orders(errors: [f64; 3]) -> [f64; 2] {
    [
        (errors[0] / errors[1]).log2(),
        (errors[1] / errors[2]).log2(),
    ]
}

/// Min and max of each observed quantity over the random cases.
#[derive(Default)]
struct Observed(RefCell<BTreeMap<&'static str, (f64, f64, usize)>>);

impl Observed {
    fn record(&self, name: &'static str, values: &[f64]) {
        let mut map = self.0.borrow_mut();
        let entry = map
            .entry(name)
            .or_insert((f64::INFINITY, f64::NEG_INFINITY, 0));
        for &v in values {
            entry.0 = entry.0.min(v);
            entry.1 = entry.1.max(v);
            entry.2 += 1;
        }
    }

    fn report(&self, test: &str) {
        for (name, (lo, hi, n)) in self.0.borrow().iter() {
            eprintln!("{test}: {name}: observed in [{lo:.4}, {hi:.4}] over {n} values");
        }
    }
}

fn check_order(
    name: &str,
    errors: [f64; 3],
    bounds: (f64, f64),
) -> Result<[f64; 2], TestCaseError> {
    let orders = observed_orders(errors);
    for order in orders {
        prop_assert!(
            order >= bounds.0 && order <= bounds.1,
            "{name}: observed order {order} outside [{}, {}]; errors {errors:?}",
            bounds.0,
            bounds.1
        );
    }
    Ok(orders)
}

/// A fixed seed keeps CI reproducible; set PROPTEST_RNG_SEED to explore others.
fn config() -> Config {
    let default = Config::default();
    let rng_seed = match default.rng_seed {
        RngSeed::Random => RngSeed::Fixed(1968),
        seed => seed,
    };
    Config {
        failure_persistence: None,
        rng_seed,
        ..default
    }
}

/// Runs `test` over random cases of `families` and prints the observed ranges.
fn run_convergence(
    name: &str,
    families: &'static [Family],
    test: impl Fn(Case, &Observed) -> Result<(), TestCaseError>,
) {
    let observed = Observed::default();
    let result =
        TestRunner::new(config()).run(&case_strategy(families), |case| test(case, &observed));
    observed.report(name);
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
}

/// |m| of both roots, [|m1|, |m2|].
fn root_sizes(r: &Roots) -> [f64; 2] {
    [r.m1.norm(), r.m2.norm()]
}

proptest! {
    #![proptest_config(config())]

    /// xi(0) = K1 + K2 + K3 = xi0 for every method: (88) + (89) give
    /// K1 + K2 = xi0 - K3 whatever roots are used, so this holds for the
    /// damped (exact, vaughn-full) and undamped (simplified) roots alike; the
    /// epicyclic form has K3 = 0 and K1 + K2 = xi0.
    #[test]
    fn arms_sum_to_initial_yaw_k1_k2_k3_eq_xi0(case in case_strategy(ALL_FAMILIES)) {
        let c = case.coefficients();
        prop_assume!(regular(&c, case.has_trim(), false));
        let xi0 = case.ic.xi0();
        let xi0_dot = case.ic.xi0_dot();
        let methods: &[Method] = if case.family == Family::GyroscopicallyUnstable {
            for m in [Method::VaughnFull, Method::VaughnSimplified, Method::Epicyclic] {
                let got = Solution::new(&c, &case.ic, m);
                prop_assert!(
                    matches!(got, Err(TricyclicError::ImaginaryRadical { .. })),
                    "{m} with R^2 = {} < 0 gave {got:?}", c.r_squared()
                );
            }
            &[Method::Exact]
        } else {
            &Method::ALL
        };
        for &method in methods {
            let sol = case.solve(&c, method);
            let k = sol.arms();
            let [m1, m2] = root_sizes(sol.roots());
            let separation = (sol.roots().m1 - sol.roots().m2).norm();
            // Rounding of (88), (89): their numerators over m1 - m2.
            let scale = xi0.norm()
                + k.k3.norm()
                + (xi0_dot.norm()
                    + (m1 + m2) * xi0.norm()
                    + (c.p().abs() + m1 + m2) * k.k3.norm())
                    / separation;
            if method == Method::Epicyclic {
                prop_assert_eq!(k.k3, Complex64::new(0.0, 0.0));
            }
            let sum = k.k1 + k.k2 + k.k3;
            prop_assert!(
                (sum - xi0).norm() <= 1e-12 * scale,
                "{method}: K1 + K2 + K3 = {sum}, xi0 = {xi0}, scale {scale}"
            );
            let at_zero = sol.xi(0.0);
            prop_assert!(
                (at_zero - xi0).norm() <= 1e-12 * scale,
                "{method}: xi(0) = {at_zero}, xi0 = {xi0}"
            );
        }
    }

    /// xi'(0) = K1 m1 + K2 m2 + K3 ip = xi0' when the arms (88), (89) are
    /// formed with the roots the solution turns with (exact, vaughn-full).
    #[test]
    fn exact_solution_reproduces_xi0_dot(case in case_strategy(ALL_FAMILIES)) {
        let c = case.coefficients();
        prop_assume!(regular(&c, case.has_trim(), false));
        let methods: &[Method] = if case.family == Family::GyroscopicallyUnstable {
            &[Method::Exact]
        } else {
            &[Method::Exact, Method::VaughnFull]
        };
        let xi0 = case.ic.xi0();
        let xi0_dot = case.ic.xi0_dot();
        for &method in methods {
            let sol = case.solve(&c, method);
            let k = sol.arms();
            let [m1, m2] = root_sizes(sol.roots());
            let p = c.p().abs();
            let scale = xi0_dot.norm()
                + (m1 + m2) * xi0.norm()
                + (p + m1 + m2) * k.k3.norm()
                + m1 * k.k1.norm()
                + m2 * k.k2.norm()
                + p * k.k3.norm();
            let got = sol.xi_derivative(0.0, 1);
            prop_assert!(
                (got - xi0_dot).norm() <= 1e-10 * scale,
                "{method}: xi'(0) = {got}, xi0' = {xi0_dot}, scale {scale}"
            );
        }
    }

    /// The simplified arms are formed with m = i w but turn with
    /// m = lambda + i w, so xi'(0) misses xi0' by exactly the dropped damping:
    /// xi'(0) - xi0' = lambda1 K1 + lambda2 K2 (the trim arm turns at ip in
    /// both).
    #[test]
    fn simplified_arms_miss_xi0_dot_by_lambda1_k1_plus_lambda2_k2(
        case in case_strategy(VAUGHN_FAMILIES)
    ) {
        let c = case.coefficients();
        prop_assume!(regular(&c, case.has_trim(), false));
        for method in [Method::VaughnSimplified, Method::Epicyclic] {
            let sol = case.solve(&c, method);
            let k = sol.arms();
            let r = sol.roots();
            let expected = r.m1.re * k.k1 + r.m2.re * k.k2;
            let got = sol.xi_derivative(0.0, 1) - case.ic.xi0_dot();
            let [m1, m2] = root_sizes(r);
            let scale = case.ic.xi0_dot().norm()
                + m1 * k.k1.norm()
                + m2 * k.k2.norm()
                + c.p().abs() * k.k3.norm();
            prop_assert!(
                (got - expected).norm() <= 1e-10 * scale,
                "{method}: xi'(0) - xi0' = {got}, lambda1 K1 + lambda2 K2 = {expected}"
            );
        }
    }

    /// (130): w1 + w2 = (a + R) + (a - R) = 2a = p Ix/I.
    #[test]
    fn vaughn_frequencies_sum_to_p_ix_over_i(case in case_strategy(VAUGHN_FAMILIES)) {
        let c = case.coefficients();
        let v = Roots::vaughn(&c).expect("R^2 > 0 in these families");
        let [w1, w2] = v.omegas();
        let expected = c.p() * case.d.ix / case.d.i;
        prop_assert!(
            (w1 + w2 - expected).abs() <= 1e-12 * (w1.abs() + w2.abs()),
            "w1 + w2 = {}, p Ix/I = {expected}", w1 + w2
        );
        prop_assert!(w1 > w2, "w1 = {w1} must exceed w2 = {w2} (nutation first)");
    }

    /// (129): lambda1 + lambda2 = M_qa/(2I) [(1 + tau) + (1 - tau)] = M_qa/I;
    /// the Magnus terms +-tau M_pb/Ix cancel.
    #[test]
    fn vaughn_damping_rates_sum_to_m_qa_over_i(case in case_strategy(VAUGHN_FAMILIES)) {
        let c = case.coefficients();
        let v = Roots::vaughn(&c).expect("R^2 > 0 in these families");
        let [l1, l2] = v.lambdas();
        let expected = case.d.m_qa / case.d.i;
        prop_assert!(
            (l1 + l2 - expected).abs() <= 1e-12 * (l1.abs() + l2.abs()),
            "lambda1 + lambda2 = {}, M_qa/I = {expected}", l1 + l2
        );
    }

    /// The exact roots (78) satisfy m1 + m2 = -N1 and m1 m2 = N2 (77), with m1
    /// the root of larger frequency.
    #[test]
    fn exact_roots_satisfy_vieta(case in case_strategy(ALL_FAMILIES)) {
        let c = case.coefficients();
        let r = Roots::exact(&c);
        let [m1, m2] = root_sizes(&r);
        prop_assert!(
            (r.m1 + r.m2 + c.n1()).norm() <= 1e-13 * (m1 + m2),
            "m1 + m2 = {}, -N1 = {}", r.m1 + r.m2, -c.n1()
        );
        prop_assert!(
            (r.m1 * r.m2 - c.n2()).norm() <= 1e-13 * m1 * m2,
            "m1 m2 = {}, N2 = {}", r.m1 * r.m2, c.n2()
        );
        prop_assert!(r.m1.im >= r.m2.im);
    }

    /// The exact solution satisfies (76) at every time, also when a mode grows
    /// (M_qa > 0, Magnus, or R^2 < 0): the residual is below 1e-10 of
    /// |xi''| + |N1 xi'| + |N2 xi| + |N3 e^{ipt}|. Each arm's residual is
    /// K e^{mt} (m^2 + N1 m + N2), zero for the roots and matched to N3 for
    /// the trim arm, so rounding is bounded by the arm-wise sum of the term
    /// magnitudes (which stays meaningful even where the arms cancel in xi);
    /// the residual is also checked to 1e-12 of that (observed: ~2e-16, and
    /// ~3e-15 of the plain sum).
    #[test]
    fn exact_solution_satisfies_eq76_for_unstable_coefficients(
        case in case_strategy(ALL_FAMILIES),
        t_random in 0.0f64..3.0,
    ) {
        let c = case.coefficients();
        prop_assume!(regular(&c, case.has_trim(), false));
        let sol = case.solve(&c, Method::Exact);
        let (n1, n2, n3) = (c.n1(), c.n2(), c.n3());
        for t in [0.0, 0.4, 1.3, 2.2, 3.0, t_random] {
            let x0 = sol.xi_derivative(t, 0);
            let x1 = sol.xi_derivative(t, 1);
            let x2 = sol.xi_derivative(t, 2);
            let forcing = n3 * Complex64::new(0.0, c.p() * t).exp();
            let residual = (x2 + n1 * x1 + n2 * x0 - forcing).norm();
            let scale: f64 = sol
                .arm_vectors(t)
                .iter()
                .zip(sol.exponents())
                .map(|(v, m)| v.norm() * (m.norm_sqr() + n1.norm() * m.norm() + n2.norm()))
                .sum::<f64>()
                + forcing.norm();
            let terms = x2.norm() + (n1 * x1).norm() + (n2 * x0).norm() + forcing.norm();
            prop_assert!(
                residual <= 1e-10 * terms,
                "t = {t}: residual {residual:e}, sum of |terms| {terms:e}"
            );
            prop_assert!(
                residual <= 1e-12 * scale,
                "t = {t}: residual {residual:e}, arm-wise scale {scale:e}"
            );
        }
    }

    /// Classification::of reports `Growing` whenever a free arm that is
    /// clearly present has a clearly positive damping rate, and `Decaying`
    /// when both rates are clearly negative and a free arm is present.
    /// "Clearly" is 1e-6 relative, three orders above the classifier's own
    /// thresholds (1e-9).
    #[test]
    fn growing_modes_are_classified_growing(case in case_strategy(ALL_FAMILIES)) {
        let c = case.coefficients();
        prop_assume!(regular(&c, case.has_trim(), false));
        let sol = case.solve(&c, Method::Exact);
        let r = sol.roots();
        let k = sol.arms();
        let total = k.k1.norm() + k.k2.norm() + k.k3.norm();
        let scale = r.m1.norm() + r.m2.norm() + c.p().abs();
        let free = [(k.k1, r.m1.re), (k.k2, r.m2.re)];
        let present = |kj: Complex64| kj.norm() > 1e-6 * total;
        let trend = Classification::of(&sol).trend;
        if case.family == Family::GyroscopicallyUnstable {
            prop_assert!(
                r.m1.re.max(r.m2.re) > 0.0,
                "R^2 = {} < 0 but no root grows: {r:?}", c.r_squared()
            );
        }
        if free.iter().any(|&(kj, l)| present(kj) && l > 1e-6 * scale) {
            prop_assert_eq!(trend, Trend::Growing, "roots {:?}, arms {:?}", r, k);
        }
        if free.iter().all(|&(_, l)| l < -1e-6 * scale) && free.iter().any(|&(kj, _)| present(kj)) {
            prop_assert_eq!(trend, Trend::Decaying, "roots {:?}, arms {:?}", r, k);
        }
    }
}

/// The smallest distance that sets the sensitivity of the arms to the roots:
/// |w1 - w2| (the divisor of (88), (89)) and, with trim, |p - w1|, |p - w2|
/// (the factors of (83)). Vaughn's frequencies do not depend on M_qa or M_pb.
fn arm_distance(c: &Coefficients, v: &Roots, trim: bool) -> f64 {
    let [w1, w2] = v.omegas();
    let mut d = (w1 - w2).abs();
    if trim {
        d = d.min((c.p() - w1).abs()).min((c.p() - w2).abs());
    }
    d
}

/// Skip a convergence case when the first-order sensitivity of the arms to the
/// root error nearly cancels (ratio below this; see [`leading_coefficient_ratio`]).
const DEGENERATE_LEAD: f64 = 0.1;

/// The error of approximate arms is, to leading order, the change of the arms
/// (83), (88), (89) when the roots move by a small (v1, v2): J v, with J the
/// sensitivity of the arms to the roots. In general |J v| is of the size of
/// sum|K| max|v| / distance (the divisors of (83), (88), (89)); for special
/// initial conditions it cancels (for example without trim
/// dK1 = -(K1 v1 + K2 v2)/(m1 - m2), which vanishes when K1 v1 = -K2 v2), the
/// next order then dominates at any finite step and an observed order says
/// nothing. This returns |J v| over that natural size, J v by central
/// differences of `Arms::solve`.
fn leading_coefficient_ratio(
    roots: &Roots,
    n3: Complex64,
    p: f64,
    ic: &InitialYaw,
    v: [Complex64; 2],
    distance: f64,
) -> f64 {
    let v_max = v[0].norm().max(v[1].norm());
    let h = 1e-4 * distance / v_max;
    let arms = |s: f64| {
        let moved = Roots {
            m1: roots.m1 + s * h * v[0],
            m2: roots.m2 + s * h * v[1],
        };
        Arms::solve(&moved, n3, p, ic).expect("regular case")
    };
    let (plus, minus) = (arms(1.0), arms(-1.0));
    let lead: f64 = plus
        .as_array()
        .iter()
        .zip(minus.as_array())
        .map(|(a, b)| (a - b).norm())
        .sum::<f64>()
        / (2.0 * h);
    let size: f64 = arms(0.0).as_array().iter().map(|k| k.norm()).sum();
    lead / (size * v_max / distance)
}

/// Convergence of vaughn-full to exact as M_qa -> 0 with M_pb = 0: order 2.
///
/// Derivation (module docs of `roots`). With a = p Ix/2I, b = M_qa/2I,
/// E = R^2 = a^2 - M_alpha/I and F = (M_qa/I) a + p M_pb/I the exact roots are
/// m = b + i a +- sqrt(-R^2 + z) with z = b^2 + i F, and
///
/// ```text
/// sqrt(-R^2 + z) = i R sqrt(1 - z/R^2)
///                = i R [1 - z/(2R^2) - z^2/(8R^4) - z^3/(16R^6) - ...]
/// ```
///
/// Vaughn keeps i R - i R (iF)/(2R^2) = i R + F/(2R). The rest is the dropped
/// b^2 under the radical (92) and the binomial remainder (97):
///
/// ```text
/// m1_exact - m1_vaughn = i (F^2/(4R^2) - b^2)/(2R) + O(eps^3)
/// m2_exact - m2_vaughn = -(the same)
/// ```
///
/// (z^2 = -F^2 + O(eps^3)). With M_pb = 0, F = 2ab and F^2/(4R^2) = tau^2 b^2,
/// so the error is i b^2 (tau^2 - 1)/(2R) = i b^2 (M_alpha/I)/(2R^3): second
/// order in M_qa, purely a frequency error, and (since the O(eps^3) term is
/// -(F/4R^3) times the same bracket) its relative correction is of size
/// tau b/R. The arms (83), (88), (89) are smooth in the roots away from
/// resonance and double roots, so their error is also O(M_qa^2), with a
/// relative correction of size b / min(|w1 - w2|, |p - w1|, |p - w2|).
///
/// The largest step puts |b| at TARGET times the smaller of R and that
/// distance. The measured root error is also checked against the prediction
/// above to 2 % at every step. The arm order is not checked (and the case is
/// reported as skipped) when the arms' first-order sensitivity to this root
/// error nearly cancels ([`leading_coefficient_ratio`]).
#[test]
fn vaughn_full_converges_at_order_2_as_m_qa_vanishes() {
    run_convergence(
        "vaughn_full_converges_at_order_2_as_m_qa_vanishes",
        VAUGHN_FAMILIES,
        |case, observed| {
            prop_assume!(case.d.m_qa.abs() > 0.1);
            let base = case.with(|d| d.m_pb = 0.0);
            let c0 = base.coefficients();
            let v0 = Roots::vaughn(&c0).expect("R^2 > 0 in these families");
            let r = c0.r_squared().sqrt();
            prop_assume!(clear_of_resonance(c0.p(), &v0.omegas(), true) || !base.has_trim());
            let eps0 = TARGET * r.min(arm_distance(&c0, &v0, base.has_trim())) * 2.0 * base.d.i
                / base.d.m_qa.abs();
            let mut root_errors = [0.0; 3];
            let mut arm_errors = [0.0; 3];
            let mut lead_ratio = 0.0;
            for (k, eps) in [eps0, eps0 / 2.0, eps0 / 4.0].into_iter().enumerate() {
                let case_k = base.with(|d| d.m_qa *= eps);
                let c = case_k.coefficients();
                prop_assume!(regular(&c, case_k.has_trim(), true));
                let exact = case_k.solve(&c, Method::Exact);
                let full = case_k.solve(&c, Method::VaughnFull);
                root_errors[k] = root_error(full.roots(), exact.roots());
                arm_errors[k] = arm_error(full.arms(), exact.arms());

                let b = case_k.d.m_qa / (2.0 * case_k.d.i);
                let tau = c.half_gyro_frequency() / r;
                let predicted = Complex64::new(0.0, b * b * (tau * tau - 1.0) / (2.0 * r));
                let d1 = exact.roots().m1 - full.roots().m1;
                let d2 = exact.roots().m2 - full.roots().m2;
                prop_assert!(
                    (d1 - predicted).norm() <= 0.02 * predicted.norm()
                        && (d2 + predicted).norm() <= 0.02 * predicted.norm(),
                    "eps {eps}: m_exact - m_vaughn = ({d1}, {d2}), predicted +-{predicted}"
                );
                observed.record(
                    "root error / predicted i b^2 (tau^2 - 1)/(2R)",
                    &[d1.norm() / predicted.norm()],
                );
                if k == 0 {
                    lead_ratio = leading_coefficient_ratio(
                        exact.roots(),
                        c.n3(),
                        c.p(),
                        &case_k.ic,
                        [-predicted, predicted],
                        arm_distance(&c0, &v0, base.has_trim()),
                    );
                }
            }
            let orders = check_order("roots", root_errors, ORDER_2)?;
            observed.record("order of vaughn-full roots", &orders);
            if lead_ratio >= DEGENERATE_LEAD {
                let orders = check_order("arms", arm_errors, ORDER_2)?;
                observed.record("order of vaughn-full arms", &orders);
            } else {
                observed.record("skipped arms, leading coefficient ratio", &[lead_ratio]);
            }
            Ok(())
        },
    );
}

/// Scales M_qa and M_pb of `case` by eps, with eps0 chosen so that
/// max(|b|, |F|/(2R)) (the size of lambda, (129)) is TARGET times the smaller
/// of R and the arm distance. Returns the three cases eps0, eps0/2, eps0/4.
fn damping_ladder(case: &Case) -> Option<[Case; 3]> {
    let c0 = case.coefficients();
    let v0 = Roots::vaughn(&c0).ok()?;
    if case.has_trim() && !clear_of_resonance(c0.p(), &v0.omegas(), true) {
        return None;
    }
    let r = c0.r_squared().sqrt();
    let b = case.d.m_qa / (2.0 * case.d.i);
    let f = (case.d.m_qa / case.d.i) * c0.half_gyro_frequency() + c0.p() * case.d.m_pb / case.d.i;
    let size = b.abs().max(f.abs() / (2.0 * r));
    if size < 1e-6 * r {
        return None;
    }
    let eps0 = TARGET * r.min(arm_distance(&c0, &v0, case.has_trim())) / size;
    let ladder = [eps0, eps0 / 2.0, eps0 / 4.0].map(|eps| {
        case.with(|d| {
            d.m_qa *= eps;
            d.m_pb *= eps;
        })
    });
    ladder
        .iter()
        .all(|k| regular(&k.coefficients(), k.has_trim(), true))
        .then_some(ladder)
}

/// [`leading_coefficient_ratio`] for the simplified arms: they are the arms
/// at the undamped roots i w, the exact ones are (to first order) those at
/// i w + lambda, so the roots move by (lambda1, lambda2).
fn damping_lead_ratio(case: &Case, c: &Coefficients, n3: Complex64) -> f64 {
    let v = Roots::vaughn(c).expect("R^2 > 0 in these families");
    let undamped = Roots {
        m1: Complex64::new(0.0, v.m1.im),
        m2: Complex64::new(0.0, v.m2.im),
    };
    leading_coefficient_ratio(
        &undamped,
        n3,
        c.p(),
        &case.ic,
        [Complex64::from(v.m1.re), Complex64::from(v.m2.re)],
        arm_distance(c, &v, n3 != Complex64::new(0.0, 0.0)),
    )
}

/// As lambda/w -> 0 (M_qa and M_pb scaled together by eps) the simplified
/// arms (131)-(136), which put m = i w into (83), (88), (89), differ from the
/// exact arms by the dropped lambda = O(eps): order 1. For delta = 0, (88)
/// and (89) give K1_exact - K1_simplified = -(K2_exact - K2_simplified)
/// = -(K1 lambda1 + K2 lambda2)/(m1 - m2) + O(eps^2). The largest step puts
/// max(|b|, |F|/2R) at TARGET times the smaller of R and the arm distance;
/// cases whose leading coefficient nearly cancels are skipped
/// ([`leading_coefficient_ratio`]).
#[test]
fn simplified_arms_converge_at_order_1_as_damping_vanishes() {
    run_convergence(
        "simplified_arms_converge_at_order_1_as_damping_vanishes",
        VAUGHN_FAMILIES,
        |case, observed| {
            let ladder = damping_ladder(&case);
            prop_assume!(ladder.is_some());
            let mut errors = [0.0; 3];
            for (k, case_k) in ladder.unwrap().iter().enumerate() {
                let c = case_k.coefficients();
                let exact = case_k.solve(&c, Method::Exact);
                let simplified = case_k.solve(&c, Method::VaughnSimplified);
                errors[k] = arm_error(simplified.arms(), exact.arms());
                if k == 0 {
                    let ratio = damping_lead_ratio(case_k, &c, c.n3());
                    observed.record("leading coefficient ratio (below 0.1 skipped)", &[ratio]);
                    prop_assume!(ratio >= DEGENERATE_LEAD);
                }
            }
            let orders = check_order("simplified arms", errors, ORDER_1)?;
            observed.record("order of vaughn-simplified arms", &orders);
            Ok(())
        },
    );
}

/// With M_qa and M_pb both scaled by eps, F = O(eps) and b = O(eps), so
/// Vaughn's root error i (F^2/(4R^2) - b^2)/(2R) (derivation above
/// `vaughn_full_converges_at_order_2_as_m_qa_vanishes`) is O(eps^2). When
/// F^2 = 4 R^2 b^2 the radicand is exactly -(R -+ i b)^2 and Vaughn's roots
/// are exact, so cases within 5 % of that are skipped (the leading term
/// vanishes and the observed order is higher).
#[test]
fn vaughn_full_roots_converge_at_order_2_as_damping_vanishes() {
    run_convergence(
        "vaughn_full_roots_converge_at_order_2_as_damping_vanishes",
        VAUGHN_FAMILIES,
        |case, observed| {
            let ladder = damping_ladder(&case);
            prop_assume!(ladder.is_some());
            let ladder = ladder.unwrap();
            let mut errors = [0.0; 3];
            for (k, case_k) in ladder.iter().enumerate() {
                let c = case_k.coefficients();
                let r = c.r_squared().sqrt();
                let b = case_k.d.m_qa / (2.0 * case_k.d.i);
                let f = (case_k.d.m_qa / case_k.d.i) * c.half_gyro_frequency()
                    + c.p() * case_k.d.m_pb / case_k.d.i;
                let bracket = f * f / (4.0 * r * r) - b * b;
                prop_assume!(bracket.abs() > 0.05 * (f * f / (4.0 * r * r) + b * b));
                let exact = Roots::exact(&c);
                let full = Roots::vaughn(&c).expect("R^2 > 0 in these families");
                errors[k] = root_error(&full, &exact);
                let predicted = Complex64::new(0.0, bracket / (2.0 * r));
                let d1 = exact.m1 - full.m1;
                prop_assert!(
                    (d1 - predicted).norm() <= 0.02 * predicted.norm(),
                    "m1_exact - m1_vaughn = {d1}, predicted {predicted}"
                );
            }
            let orders = check_order("vaughn-full roots", errors, ORDER_2)?;
            observed.record("order of vaughn-full roots (M_qa, M_pb -> 0)", &orders);
            Ok(())
        },
    );
}

/// With delta = 0 the epicyclic arms (137)-(140) are the simplified arms and
/// approach the exact arms at order 1 in eps, like the simplified ones.
#[test]
fn epicyclic_arms_converge_at_order_1_without_trim() {
    run_convergence(
        "epicyclic_arms_converge_at_order_1_without_trim",
        VAUGHN_FAMILIES,
        |case, observed| {
            let ladder = damping_ladder(&case.with(|d| d.delta_rad = 0.0));
            prop_assume!(ladder.is_some());
            let mut errors = [0.0; 3];
            for (k, case_k) in ladder.unwrap().iter().enumerate() {
                let c = case_k.coefficients();
                let exact = case_k.solve(&c, Method::Exact);
                let epicyclic = case_k.solve(&c, Method::Epicyclic);
                prop_assert_eq!(exact.arms().k3, Complex64::new(0.0, 0.0));
                errors[k] = arm_error(epicyclic.arms(), exact.arms());
                if k == 0 {
                    let ratio = damping_lead_ratio(case_k, &c, Complex64::new(0.0, 0.0));
                    observed.record("leading coefficient ratio (below 0.1 skipped)", &[ratio]);
                    prop_assume!(ratio >= DEGENERATE_LEAD);
                }
            }
            let orders = check_order("epicyclic arms", errors, ORDER_1)?;
            observed.record("order of epicyclic arms (delta = 0)", &orders);
            Ok(())
        },
    );
}
