//! The quasi-linear theory as amplitude equations (docs/model.md §23)
//! against the 6-DOF and against the closed form of the amplitude plane,
//! on the bundled limit-cycle shell (`cases/limit_cycle_shell.toml`: a
//! Magnus moment cubic in the angle, cm_magnus = -0.05 a + 40 a^3, from a
//! deck sampled every 0.25 deg). Every number quoted was measured on this
//! file.

use case::{Case, ValidCase};
use num_complex::Complex64;
use std::path::Path;
use tricyclic::TimeGrid;
use tricyclic::amplitude::StepControl;
use tricyclic::amplitude::flown::Flown;
use tricyclic::amplitude::plane::Stability;
use tricyclic::budget;

fn bundled(name: &str) -> ValidCase {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../cases/{name}.toml"));
    ValidCase::load(&file).expect("the bundled case loads")
}

fn with(case: &ValidCase, edit: impl FnOnce(&mut Case)) -> ValidCase {
    let mut c = case.case().clone();
    edit(&mut c);
    ValidCase::new(c).expect("a valid case")
}

/// The 6-DOF's total angle averaged over the last second, and at the end
/// (deg).
fn settled_sixdof_deg(case: &ValidCase) -> (f64, f64) {
    let grid = *case.grid();
    let run = case.simulator().run(&grid).expect("the 6-DOF runs");
    let tail: Vec<f64> = run
        .samples
        .iter()
        .filter(|s| s.t_s >= grid.t_end_s() - 1.0)
        .map(|s| s.xi.norm().to_degrees())
        .collect();
    let last = run.samples.last().expect("samples").xi.norm().to_degrees();
    (tail.iter().sum::<f64>() / tail.len() as f64, last)
}

/// The closed form of the plane (the cubic law's averages, no deck):
/// lambda_2(0, K2) is the precession root of (76) with Cm_pbeta =
/// -0.05 + 40 K2^2, which vanishes at K2* = 4.1705 deg (an independent
/// bisection of that root, the number); the deck's interpolant of
/// the law puts the plane's stable point within 2e-3 deg of it (measured
/// 4.17045 deg), stable, with eigenvalues lambda_1(0, K2*) = -0.998 /s and
/// K2* d lambda_2/dK2 = -0.398 /s; the fast mode's damping vanishes along
/// the K2 axis at 7.81 deg.
#[test]
fn cubic_magnus_plane_matches_the_closed_form_limit_cycle() {
    let case = bundled("limit_cycle_shell");
    let t = case.theory();
    let plane = budget::amplitude_plane(t, &t.launch_state()).expect("the plane");
    let stable: Vec<_> = plane.stable_limits().collect();
    assert_eq!(stable.len(), 1, "{plane:?}");
    let p = stable[0];
    assert_eq!(p.k1_rad, 0.0);
    let k2 = p.k2_rad.to_degrees();
    assert!((k2 - 4.1705).abs() < 2e-3, "K2* = {k2} deg");
    let [e1, e2] = p.eigenvalues_per_s;
    assert!(
        (e1 + 0.998).abs() < 2e-3 && (e2 + 0.398).abs() < 2e-3,
        "{e1}, {e2}"
    );
    assert_eq!(plane.critical_points[0].stability, Stability::Saddle);
    let fast = plane
        .sign_changes
        .iter()
        .find(|c| c.mode == 1 && c.axis == 2)
        .expect("the fast mode's damping changes sign along the K2 axis");
    assert!((fast.k_rad.to_degrees() - 7.81).abs() < 0.01, "{fast:?}");
    let verdict = plane.verdict();
    assert!(
        verdict.starts_with(
            "the slow mode grows at small angles, settles into a limit cycle of 4.17 deg"
        ),
        "{verdict}"
    );
    assert!(
        verdict.contains("grows once the slow arm exceeds 7.81 deg"),
        "{verdict}"
    );
}

/// The 6-DOF settles into the limit cycle from above (7 deg) and from
/// below (0.5 deg): its total angle over the last second of 30 s is
/// 4.1701 and 4.1692 deg (the start from below still rising), within 1 %
/// of the plane's stable point, 4.1704 deg (measured 0.008 % and 0.03 %);
/// the theory's total angle at 30 s is within 4e-4 deg of the 6-DOF's. The 7 deg start
/// grows at zero amplitude (the linear class) and is damped at the
/// amplitude flown; both end at the limit cycle.
#[test]
fn limit_cycle_shell_settles_at_the_planes_stable_point_from_either_side() {
    let case = bundled("limit_cycle_shell");
    for alpha0 in [7.0, 0.5] {
        let case = with(&case, |c| c.initial.alpha_deg = alpha0);
        let t = case.theory();
        let plane = budget::amplitude_plane(t, &t.launch_state()).expect("the plane");
        let limit = plane.stable_limits().next().expect("a stable limit cycle");
        let (settled, last) = settled_sixdof_deg(&case);
        let k2 = limit.k2_rad.to_degrees();
        eprintln!("{alpha0} deg: 6-DOF settled at {settled:.6} deg, plane {k2:.6} deg");
        assert!((settled - k2).abs() < 0.01 * k2, "{settled} vs {k2}");
        let run = budget::amplitude(t, case.grid(), case.segments()).expect("the theory runs");
        let end = Flown::of(run.arms.last().expect("steps"));
        let theory_deg = run.xi.last().expect("points").norm().to_degrees();
        eprintln!("   at 30 s: theory {theory_deg:.6} deg, 6-DOF {last:.6} deg");
        assert!((theory_deg - last).abs() < 4e-4, "{theory_deg} vs {last}");
        assert!(end.at_limit(&plane).is_some(), "{end:?}");
        let start = Flown::of(&run.arms[0]);
        if alpha0 == 7.0 {
            assert_eq!(start.trend(1.0), "damped", "{start:?}");
            assert!(
                plane.origin_rates[1] > 0.0,
                "the slow mode grows at zero amplitude"
            );
        } else {
            assert_eq!(start.trend(1.0), "growing", "{start:?}");
        }
    }
}

/// The amplitude equations at fixed steps h = dt/m against m = 256 on the
/// limit-cycle shell (30 s): the error falls by 4 when the step halves from
/// m = 2 to 4 (measured 4.5e-7, 1.0e-7 of the motion), the order of the
/// exponential midpoint rule, down to a remainder below 5e-8 that falls as
/// the step (4.3e-8, 2.1e-8 at m = 8, 16: the rates of the roots are taken
/// from their differences across steps); and the default steps (about 200
/// for 30 s) meet the converged motion to 1e-4 of it (measured 2.5e-5).
#[test]
fn amplitude_equations_converge_at_second_order() {
    let case = bundled("limit_cycle_shell");
    let (t, grid) = (case.theory(), *case.grid());
    let fixed = |m: usize| {
        let control = StepControl {
            tolerance: 1e-12,
            max_step_s: grid.dt_s() / m as f64,
        };
        budget::amplitude_with(t, &grid, m, control)
            .expect("runs")
            .xi
            .clone()
    };
    let reference = fixed(256);
    let size = reference.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let distance = |xi: &[Complex64]| {
        xi.iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max)
            / size
    };
    let errors: Vec<f64> = [2, 4, 8, 16].map(|m| distance(&fixed(m))).to_vec();
    eprintln!("fixed steps: {errors:?}");
    let order = (errors[0] / errors[1]).log2();
    assert!((1.8..2.5).contains(&order), "{errors:?}: order {order}");
    assert!(errors[2] < 5e-8 && errors[3] < errors[2], "{errors:?}");
    let adaptive = budget::amplitude(t, &grid, case.segments()).expect("runs");
    let e = distance(&adaptive.xi);
    eprintln!("default steps: {} steps, {e:.3e}", adaptive.arms.len());
    assert!(e < 1e-4 && adaptive.arms.len() < 1000, "{e}");
}

/// A 60 s flight of the limit-cycle shell on a 0.001 s grid (60,001
/// points): no segment cap, the limit cycle held.
#[test]
fn sixty_second_flight_at_a_millisecond_grid_runs() {
    let case = bundled("limit_cycle_shell");
    let grid = TimeGrid::new(0.0, 60.0, 0.001).unwrap();
    let run = budget::amplitude(case.theory(), &grid, case.segments()).expect("runs");
    assert_eq!(run.xi.len(), 60_001);
    let last = run.xi.last().unwrap().norm().to_degrees();
    assert!((last - 4.1705).abs() < 2e-3, "{last}");
}

/// Where the coefficients vary along the flight (the Mach-table climb:
/// drag, the atmosphere, gravity, roll damping, a trim), the amplitude
/// equations with linear laws solve the linear piecewise theory's equation
/// (§18) with their arms carried: they agree to 3e-4 of the motion
/// (measured 1.4e-4; without the forced parts of the other arm 2.2e-3,
/// without the adiabatic change 2.8e-2).
#[test]
fn amplitude_equations_meet_the_piecewise_theory_on_varying_coefficients() {
    let case = bundled("mach_table_climb");
    let (t, grid) = (case.theory(), *case.grid());
    let amplitude = budget::amplitude(t, &grid, case.segments()).expect("runs");
    let piecewise = budget::piecewise(t, &grid, tricyclic::Method::Exact, 64).expect("runs");
    let size = piecewise.xi.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let d = amplitude
        .xi
        .iter()
        .zip(&piecewise.xi)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max)
        / size;
    eprintln!("amplitude vs piecewise: {d:.3e}");
    assert!(d < 3e-4, "{d}");
}

/// The limit-cycle shell's comparison splits its error into amplitude and
/// phase (docs/model.md §16, Frequencies): the extended theory's total
/// angle is right to 1.03 % of the peak (rel_envelope_max) where its
/// rel_max is 49 %, because its precession turns 0.199 % faster than the
/// 6-DOF's once settled (the "coning rate 0.2 % high"), as the
/// windowed fits of the 6-DOF measure it; their arm sizes follow the
/// theory's to 1 % and settle at the plane's 4.170 deg; the amplitude
/// figures are written, with the plane's stable and saddle equilibria.
#[test]
fn limit_cycle_shell_is_right_in_amplitude_and_off_in_phase() {
    use crate::common::{case as case_file, run, scratch, stderr};
    let out = scratch("limit-cycle-frequencies");
    let o = run(&[
        "run",
        case_file("limit_cycle_shell.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let dir = out.join("limit-cycle-shell");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let e = &summary["error_extended"];
    let (rel, envelope) = (
        e["rel_max"].as_f64().unwrap(),
        e["rel_envelope_max"].as_f64().unwrap(),
    );
    assert!(rel > 0.4 && envelope < 0.011, "{e}");
    // Largest in the first window (0.58 %), where the arm falls fastest.
    let w2 = e["omega2_rel_error"].as_f64().unwrap();
    assert!(w2 > 0.0019 && w2 < 0.007, "{e}");
    let windows = summary["mode_windows_6dof"].as_array().unwrap();
    assert_eq!(windows.len(), 24);
    let theory = case_theory_omega2_settled();
    let last = windows.last().unwrap();
    let omega2 = last["omega2_rad_s"].as_f64().unwrap();
    let settled = (theory - omega2) / omega2;
    assert!((settled - 0.00199).abs() < 2e-5, "{settled}");
    assert!(
        (last["k2_deg"].as_f64().unwrap() - 4.1701).abs() < 1e-3,
        "{last}"
    );
    // The nutation decays below what a window can resolve.
    assert!(last["omega1_rad_s"].is_null(), "{last}");
    let plane = std::fs::read_to_string(dir.join("amplitude_plane.svg")).unwrap();
    assert!(plane.contains("stable equilibrium") && plane.contains("saddle equilibrium"));
    assert!(dir.join("arms.svg").is_file());
    // The case's page says it in words: the motion, and why neither theory holds.
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(
        page.contains(
            "growing at zero amplitude; flown: damped at the start, limit cycle, 4.17 deg at the end"
        ),
        "{page}"
    );
    assert!(
        page.contains(
            "not even the extended theory holds (49.021% with every term); it is right in amplitude \
             (the total angle within 1.034%) and off in phase; the amplitude plane has a limit cycle at 4.17 deg"
        ),
        "{page}"
    );
    assert!(page.contains("right in amplitude, off in phase"), "{page}");
}

/// The extended theory's precession frequency at the end of the
/// limit-cycle shell's flight (rad/s).
fn case_theory_omega2_settled() -> f64 {
    let case = bundled("limit_cycle_shell");
    let grid = *case.grid();
    let roots = budget::extended_roots(case.theory(), &grid, case.segments(), &[grid.t_end_s()])
        .expect("the roots");
    roots[0].m2.im
}
