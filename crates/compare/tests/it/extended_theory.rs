//! The extended linear theory (a flight path turned by gravity and the
//! aerodynamic forces, constant coefficients; docs/model.md §17) against
//! the 6-DOF, both built from one case by the bridge.

use case::{Case, ValidCase};
use std::path::Path;
use tricyclic::piecewise;
use tricyclic::trajectory::FlightState;
use tricyclic::{Method, Solution, TimeGrid, TurningSolution};

fn bundled(name: &str) -> Case {
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases")
        .join(name);
    ValidCase::load(&file)
        .expect("the bundled case loads")
        .into_case()
}

/// The case validated and built.
fn valid(case: &Case) -> ValidCase {
    ValidCase::new(case.clone()).expect("a valid case")
}

/// rel_max of the report's theory and of the extended theory (exact
/// method) against the 6-DOF on the case's grid.
fn rel_max(case: &Case) -> (f64, f64) {
    let case = valid(case);
    let grid = TimeGrid::new(0.0, case.run.t_end_s, case.run.dt_s).unwrap();
    let run = case.simulator().run(&grid).expect("the run completes");
    let t = case.theory();
    let (c, ic) = (t.coefficients(), t.initial_yaw());
    let plain = Solution::new(c, ic, Method::Exact).unwrap();
    let turning = TurningSolution::new(c, ic, t.path_turn(), Method::Exact).unwrap();
    let (mut e_plain, mut e_turning, mut max_xi) = (0.0_f64, 0.0_f64, 0.0_f64);
    for s in &run.samples {
        e_plain = e_plain.max((plain.xi(s.t_s) - s.xi).norm());
        e_turning = e_turning.max((turning.xi(s.t_s) - s.xi).norm());
        max_xi = max_xi.max(s.xi.norm());
    }
    (e_plain / max_xi, e_turning / max_xi)
}

/// The report's Table I run, launched 1 deg above the horizontal with
/// gravity on: most of the report's "approximately 1.5%" (0.62% here) is
/// the gravity turn, which the extended theory carries.
#[test]
fn gravity_turn_explains_most_of_the_table1_discrepancy() {
    for (name, plain_about, bound) in [
        // Measured: 0.0251 % and 0.0801 % (an independent implementation of
        // the same terms gave about 0.025 % and 0.08 %).
        ("vaughn1968_tricyclic.toml", 0.0062, 0.0003),
        ("vaughn1968_epicyclic.toml", 0.0065, 0.0009),
    ] {
        let case = bundled(name);
        let (plain, extended) = rel_max(&case);
        eprintln!("{name}: vaughn1968 {plain:.5}, extended {extended:.6}");
        assert!((plain - plain_about).abs() < 0.0005, "{name}: {plain}");
        assert!(extended < bound, "{name}: extended rel_max {extended}");
        assert!(extended < plain / 5.0, "{name}: {extended} vs {plain}");
    }
}

/// The spin-stabilised shell: gravity's yaw of repose is most of its 4.7 %.
#[test]
fn yaw_of_repose_of_the_spin_stabilised_shell() {
    let case = bundled("spin_stabilised_shell.toml");
    let (plain, extended) = rel_max(&case);
    eprintln!("shell: vaughn1968 {plain:.5}, extended {extended:.5}");
    // Measured 4.75 % -> 0.869 % (independently: 0.87 %); what remains is
    // nonlinear, quadratic in the initial angle.
    assert!(plain > 0.04, "{plain}");
    assert!(extended < 0.0095, "{extended}");
    // Its repose arm is sideways for a spinning body, K0 ~ p Ix G/(I N2):
    // with N2 < 0 (statically unstable) and p > 0, beta < 0, the nose to the
    // right of the path, the classical yaw of repose of a right-hand spin.
    let t = valid(&case).theory().clone();
    let k0 = t.path_turn().repose(t.coefficients());
    assert!(k0.re < 0.0 && k0.re.abs() > 10.0 * k0.im.abs(), "K0 = {k0}");
}

/// The Table I vehicle with a mass and a normal force, gravity off: the
/// forces turn the path towards the body axis, which the modified
/// coefficients N1 + L, N2 + N1 L carry.
#[test]
fn normal_force_turns_the_path_as_the_modified_coefficients_say() {
    let mut case = bundled("vaughn1968_tricyclic_nogravity.toml");
    case.vehicle.mass = Some(10.0);
    case.aero.cn_alpha = 10.0;
    let turn = valid(&case).theory().path_turn();
    assert!((turn.lift_per_s - 10.0 * 400.35 * 0.442 / (10.0 * 5000.0)).abs() < 1e-15);
    let (plain, extended) = rel_max(&case);
    eprintln!("normal force: vaughn1968 {plain:.5}, extended {extended:.6}");
    // Measured 1.71 % -> 0.0323 % (independently: 1.71 % and 0.034 %).
    assert!(plain > 0.015, "{plain}");
    assert!(extended < 0.0004, "{extended}");
}

/// In the small-angle limit, with gravity and a normal force, the extended
/// theory and the 6-DOF agree to 1e-3 of the angle.
#[test]
fn small_angle_limit_with_gravity_and_forces() {
    let mut case = bundled("vaughn1968_tricyclic.toml");
    case.initial.alpha_deg = 0.1;
    case.vehicle.mass = Some(10.0);
    case.aero.cn_alpha = 10.0;
    case.run.t_end_s = 3.0;
    let (plain, extended) = rel_max(&case);
    eprintln!("0.1 deg with gravity and forces: vaughn1968 {plain:.4}, extended {extended:.2e}");
    // Measured 5.9e-5 (the report's theory: 16 %, the repose arm being as
    // large as the motion at this angle).
    assert!(extended < 1e-3, "{extended}");
    assert!(plain > 10.0 * extended, "{plain}");
    // At 37.7 rad/s the gyroscopic term dominates N1, so even this
    // fin-stabilised rocket's yaw of repose is mostly sideways: beta > 0
    // (beta = v/V: the nose to the left of the path) for N2 > 0, p > 0.
    let t = valid(&case).theory().clone();
    let k0 = t.path_turn().repose(t.coefficients());
    assert!(k0.re > 5.0 * k0.im.abs(), "K0 = {k0}");
}

/// The constant-coefficient sweep's worst point (the Table I vehicle in the
/// ISA atmosphere, drag C_axial = 0.5, a 45 deg climb, roll damping
/// Cl_p = -10): the report's theory with the launch coefficients misses by
/// 53 %; the piecewise theory (docs/model.md §18), 4 segments per output
/// with midpoint coefficients, follows the 6-DOF.
#[test]
fn piecewise_theory_follows_coefficients_that_change_along_the_flight() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps/bases/varying_flight.toml");
    let mut case = ValidCase::load(&file).unwrap().into_case();
    case.aero.c_axial = 0.5;
    case.flight.flight_path_deg = 45.0;
    case.aero.cl_p = -10.0;
    let (plain, _) = rel_max(&case);
    let case = valid(&case);
    let grid = TimeGrid::new(0.0, case.run.t_end_s, case.run.dt_s).unwrap();
    let run = case.simulator().run(&grid).unwrap();
    let t = case.theory();
    let conditions = t.along();
    let path = piecewise::Path {
        trajectory: t.trajectory(),
        launch: t.launch_state(),
        conditions: |s: &FlightState| conditions.at(s),
        turn: |s: &FlightState| conditions.turn(s),
    };
    let settings = piecewise::Settings {
        grid: &grid,
        segments: 4,
        method: Method::Exact,
    };
    let piecewise = piecewise::solve(&path, t.initial_yaw(), settings).unwrap();
    let (mut e, mut m) = (0.0_f64, 0.0_f64);
    for (x, s) in piecewise.xi.iter().zip(&run.samples) {
        e = e.max((x - s.xi).norm());
        m = m.max(s.xi.norm());
    }
    let rel = e / m;
    eprintln!("varying flight: vaughn1968 {plain:.4}, piecewise extended {rel:.2e}");
    // The flight the theory followed is the 6-DOF's: speed and roll rate.
    let (last, six) = (
        piecewise.flight.last().unwrap(),
        run.samples.last().unwrap(),
    );
    eprintln!(
        "speed {} vs {}, p {} vs {}",
        last.speed, six.speed, last.p_rad_s, six.rates_rad_s[0]
    );
    assert!(plain > 0.4, "{plain}");
    assert!(rel < 5e-4, "{rel}");
}

/// The extended theory (the budget's last step) against the 6-DOF.
fn extended_rel_max(case: &Case) -> f64 {
    let case = valid(case);
    let grid = TimeGrid::new(0.0, case.run.t_end_s, case.run.dt_s).unwrap();
    let run = case.simulator().run(&grid).unwrap();
    let xi =
        tricyclic::budget::extended(case.theory(), &grid, Method::Exact, case.segments()).unwrap();
    let (mut e, mut m) = (0.0_f64, 0.0_f64);
    for (x, s) in xi.iter().zip(&run.samples) {
        e = e.max((x - s.xi).norm());
        m = m.max(s.xi.norm());
    }
    e / m
}

/// What the extended theory leaves of the spin-stabilised shell is
/// nonlinear: it falls with the square of the initial angle (0.87 % at
/// 3 deg, about 0.009 % at 0.3 deg).
#[test]
fn shell_remainder_is_quadratic_in_the_initial_angle() {
    let mut case = bundled("spin_stabilised_shell.toml");
    let at_3 = extended_rel_max(&case);
    case.initial.alpha_deg = 0.3;
    let at_03 = extended_rel_max(&case);
    eprintln!("shell: extended {at_3:.3e} at 3 deg, {at_03:.3e} at 0.3 deg");
    assert!(at_03 < 1.5e-4, "{at_03}");
    let order = (at_3 / at_03).log10();
    assert!((1.7..2.3).contains(&order), "order {order}");
}

/// In the small-angle limit, with gravity, a normal force, drag, roll
/// damping and the atmosphere (so the coefficients vary), the piecewise
/// extended theory and the 6-DOF agree to 1e-3 of the angle.
#[test]
fn small_angle_limit_with_varying_coefficients() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps/bases/varying_flight.toml");
    let mut case = ValidCase::load(&file).unwrap().into_case();
    case.initial.alpha_deg = 0.1;
    case.aero.c_axial = 0.3;
    case.aero.cn_alpha = 10.0;
    case.aero.cl_p = -2.0;
    case.flight.gravity = true;
    let rel = extended_rel_max(&case);
    eprintln!("0.1 deg, varying: extended {rel:.2e}");
    // Measured 6.6e-5; without the rates G' and L' of the path turn in each
    // segment (docs/model.md §17) it was 1.6e-3, growing with the climb.
    assert!(rel < 1e-3, "{rel}");
}

/// The Table I vehicle, light (3 slug), launched at Mach 2.2 (2130 ft/s at
/// 50,000 ft) on a 30 deg climb with gravity, in the ISA atmosphere, 0-5 s:
/// the drag `drag` (a scalar or a Mach table) slows it to about Mach 1.9.
fn decelerating(drag: &str) -> Case {
    let text = format!(
        r#"
name = "decelerating"
units = "ft-slug-s"

[vehicle]
ix = 3.37
i = 101.0
reference_area = 0.442
reference_length = 0.75
mass = 3.0

[aero]
cm_alpha = -30.0
cm_q_plus_alphadot = -1400.0
cm_delta = 30.0
delta_deg = 2.0
{drag}

[flight]
altitude = 50000.0
speed = 2130.0
spin_rad_s = 37.7
flight_path_deg = 30.0
gravity = true

[initial]
alpha_deg = 5.0

[run]
t_end_s = 5.0
dt_s = 0.05

[sixdof]
dynamic_pressure = "atmosphere"
"#
    );
    ValidCase::parse(&text, "decelerating.toml")
        .expect("a valid case")
        .into_case()
}

/// rel_max against the 6-DOF of the piecewise extended theory whose
/// point-mass flight is `trajectory` of the case's conditions.
fn piecewise_rel_max(
    case: &Case,
    trajectory: impl for<'a> Fn(
        &'a tricyclic::conditions::Conditions,
    ) -> tricyclic::trajectory::Trajectory<'a>,
) -> f64 {
    let case = valid(case);
    let grid = TimeGrid::new(0.0, case.run.t_end_s, case.run.dt_s).unwrap();
    let run = case.simulator().run(&grid).unwrap();
    let t = case.theory();
    let along = t.along();
    let path = piecewise::Path {
        trajectory: trajectory(t),
        launch: t.launch_state(),
        conditions: |s: &FlightState| along.at(s),
        turn: |s: &FlightState| along.turn(s),
    };
    let settings = piecewise::Settings {
        grid: &grid,
        segments: case.segments(),
        method: Method::Exact,
    };
    let xi = piecewise::solve(&path, t.initial_yaw(), settings)
        .unwrap()
        .xi;
    let (mut e, mut m) = (0.0_f64, 0.0_f64);
    for (x, s) in xi.iter().zip(&run.samples) {
        e = e.max((x - s.xi).norm());
        m = m.max(s.xi.norm());
    }
    e / m
}

/// A Mach table's drag, C_A falling 0.60 -> 0.48 over Mach 1.8-2.2: the
/// point-mass flight of the extended theory takes it at the Mach number of
/// its state, as the 6-DOF does, and the theory then meets the 6-DOF as
/// closely as with a constant drag that flies similarly. Measured: 0.0861 %
/// (0.0886 % with C_A = 0.54 throughout); with the drag held at its
/// launch-Mach value, 0.48, as the point mass flew it before, 4.45 %.
#[test]
fn tabled_drag_along_the_flight_meets_the_sixdof_as_a_constant_drag_does() {
    let table = "[aero.mach_table]\nmach = [1.8, 2.2]\nc_axial = [0.60, 0.48]";
    let tabled = decelerating(table);
    let state = piecewise_rel_max(&tabled, |t| t.trajectory());
    let launch = piecewise_rel_max(&tabled, |t| t.point_mass().constant());
    let constant = piecewise_rel_max(&decelerating("c_axial = 0.54"), |t| t.trajectory());
    let extended = extended_rel_max(&tabled);
    eprintln!(
        "tabled drag: state's Mach {state:.3e} (budget {extended:.3e}), launch Mach {launch:.3e}; constant 0.54: {constant:.3e}"
    );
    assert_eq!(state, extended);
    assert!(state < 0.5 * launch, "{state} vs {launch}");
    assert!(state < 1.1 * constant, "{state} vs {constant}");
}
