//! A simulation checked and built once ([`sixdof::Simulator`]) runs as the
//! simulation does, as often and on whichever grid, and refuses what the
//! simulation refuses.

use crate::common;
use sixdof::{Frame, Quantity, SixdofError};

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
        SixdofError::InvalidInput {
            quantity: Quantity::Rtol,
            ..
        }
    ));
    assert_eq!(e.to_string(), "rtol must be between 1e-14 and 0.1, got 1");
    assert_eq!(sim.validate().unwrap_err(), e);
    assert_eq!(sim.run(&common::grid(1.0, 0.05)).unwrap_err(), e);
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.mass = None;
    sim.aero.cn_alpha = 10.0;
    let e = sim.prepare().unwrap_err();
    assert!(matches!(e, SixdofError::ForcesNeedMass { .. }), "{e}");
    assert_eq!(sim.validate().unwrap_err(), e);
}
