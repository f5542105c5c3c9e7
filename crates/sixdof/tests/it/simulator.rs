//! A simulation checked and built once ([`sixdof::Simulator`]) runs as the
//! simulation does, as often and on whichever grid, and refuses what the
//! simulation refuses.

use crate::common;
use flight::Quantity;
use sixdof::{Frame, SixdofError};

#[test]
fn a_prepared_simulator_runs_like_the_simulation() {
    for frame in [Frame::NonRolling, Frame::Body] {
        let mut sim = common::table1(2.0, 10.0, true);
        sim.frame = frame;
        let simulator = sim.prepare().unwrap();
        assert_eq!(simulator.frame(), frame);
        assert_eq!(simulator.integrator(), &sim.integrator);
        assert_eq!(simulator.body().vehicle(), &sim.vehicle);
        assert_eq!(simulator.body().aero(), &sim.aero);
        assert_eq!(simulator.body().environment(), &sim.environment);
        assert_eq!(simulator.launch_state(), &sim.initial.state());
        for grid in [common::grid(1.0, 0.05), common::grid(0.5, 0.01)] {
            let want = sim.run(&grid).unwrap();
            assert_eq!(simulator.run(&grid).unwrap(), want, "{frame}");
            assert_eq!(simulator.clone().run(&grid).unwrap(), want, "{frame}");
        }
    }
}

#[test]
fn prepare_refuses_what_validate_and_run_refuse() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.integrator.rtol = 1.0;
    let e = sim.prepare().unwrap_err();
    assert!(matches!(
        e,
        SixdofError::Input(flight::InputError::Invalid {
            quantity: Quantity::Rtol,
            ..
        })
    ));
    assert_eq!(e.to_string(), "rtol must be between 1e-14 and 0.1, got 1");
    assert_eq!(sim.validate().unwrap_err(), e);
    assert_eq!(sim.run(&common::grid(1.0, 0.05)).unwrap_err(), e);
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.mass = None;
    sim.aero.tabled.scalars.cn_alpha = 10.0;
    let e = sim.prepare().unwrap_err();
    assert!(matches!(e, SixdofError::ForcesNeedMass { .. }), "{e}");
    assert_eq!(sim.validate().unwrap_err(), e);
}

/// Output at a list of times: a list of the grid's own times gives the grid
/// run bit for bit (DOP853, Dopri5; Rk4 to rounding, its step being each
/// interval's own), in both frames; irregular times, as a range
/// gives them, lie on the converged motion: within 2e-7 of the angle of a
/// run at rtol = atol = 1e-13 on a grid through the same instants (DOP853's
/// continuous extension is of the step's own order), and Dopri5 and Rk4,
/// which end a solve or their steps on each time, as close.
#[test]
fn a_run_at_a_list_of_times_is_the_grid_run_at_those_times() {
    use sixdof::{IntegrationMethod, OutputTimes, TimeList};
    for method in [
        IntegrationMethod::Dop853,
        IntegrationMethod::Dopri5,
        IntegrationMethod::Rk4,
    ] {
        for frame in [Frame::NonRolling, Frame::Body] {
            let mut sim = common::table1(2.0, 10.0, true);
            sim.frame = frame;
            sim.integrator.method = method;
            let grid = common::grid(1.1, 0.05);
            let list = TimeList::new(grid.times().collect()).unwrap();
            let on_grid = sim.prepare().unwrap().run(&grid).unwrap();
            let on_list = sim
                .prepare()
                .unwrap()
                .run_on(&OutputTimes::List(list))
                .unwrap();
            if method == IntegrationMethod::Rk4 {
                // Rk4's step is each interval's t_k - t_(k-1) over n, which
                // differs from dt/n by rounding.
                let gap = common::largest_difference(&on_list.samples, &on_grid.samples);
                assert!(gap < 1e-12, "{frame}: {gap:e}");
            } else {
                assert_eq!(on_list, on_grid, "{method:?} {frame}");
            }
        }
    }
    // Irregular instants: every 0.01 s grid point from 0 to 1.1 s whose index
    // is not a multiple of 3 or 7, plus a few off the grid.
    let fine = common::grid(1.1, 0.01);
    let mut times: Vec<f64> = fine
        .times()
        .enumerate()
        .filter(|(k, _)| *k == 0 || (k % 3 != 0 && k % 7 != 0))
        .map(|(_, t)| t)
        .collect();
    times.extend([0.0137, 0.4441, 1.0999]);
    times.sort_by(f64::total_cmp);
    let list = TimeList::new(times.clone()).unwrap();
    let mut converged = common::table1(2.0, 10.0, true);
    converged.integrator.rtol = 1e-13;
    converged.integrator.atol = 1e-13;
    let truth = converged
        .prepare()
        .unwrap()
        .run_on(&OutputTimes::List(list.clone()))
        .unwrap();
    let scale = truth
        .samples
        .iter()
        .map(|s| s.xi.norm())
        .fold(0.0, f64::max);
    for method in [
        IntegrationMethod::Dop853,
        IntegrationMethod::Dopri5,
        IntegrationMethod::Rk4,
    ] {
        let mut sim = common::table1(2.0, 10.0, true);
        sim.integrator.method = method;
        let run = sim
            .prepare()
            .unwrap()
            .run_on(&OutputTimes::List(list.clone()))
            .unwrap();
        assert_eq!(run.samples.len(), times.len());
        for (s, &t) in run.samples.iter().zip(&times) {
            assert_eq!(s.t_s.to_bits(), t.to_bits());
        }
        let gap = common::largest_difference(&run.samples, &truth.samples) / scale;
        eprintln!("{method:?} at {} irregular times: {gap:e}", times.len());
        assert!(gap < 2e-7, "{method:?}: {gap:e}");
    }
}
