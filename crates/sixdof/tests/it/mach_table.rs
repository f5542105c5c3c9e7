//! Mach tables in the 6-DOF (docs/model.md §11.1): a column equal to the
//! scalar changes nothing, a column that varies with the Mach number sets
//! the pitch frequency sqrt(-M_alpha(M)/I) along a decelerating climb, and
//! a forces column needs a mass.

use crate::common;
use flight::{Coefficient, Quantity, TabledCoefficients};
use sixdof::atmosphere::speed_of_sound;
use sixdof::{
    Aerodynamics, Body, DynamicPressure, Environment, Frame, InertiaTensor, IntegratorConfig,
    Launch, MachTable, Reference, Sample, Simulation, SixdofError, Units,
};

fn table(columns: Vec<(Coefficient, Vec<f64>)>) -> MachTable {
    MachTable::new(vec![0.5, 3.0, 6.0], columns).unwrap()
}

#[test]
fn a_constant_column_equal_to_the_scalar_gives_the_same_run() {
    let grid = common::grid(1.1, 0.01);
    let atmosphere = DynamicPressure::Atmosphere {
        launch_altitude: 30_000.0,
    };
    for dynamic_pressure in [None, Some(atmosphere)] {
        let mut scalar = common::table1(2.0, 10.0, true);
        if let Some(d) = dynamic_pressure {
            scalar.environment.dynamic_pressure = d;
        }
        let mut tabled = scalar.clone();
        tabled.aero.tabled.scalars.cm_alpha = 0.0;
        tabled.aero.tabled.scalars.cm_q_plus_alphadot = 0.0;
        tabled.aero.tabled.mach_table = Some(table(vec![
            (Coefficient::CmAlpha, vec![-30.0; 3]),
            (Coefficient::CmQPlusAlphadot, vec![-1400.0; 3]),
        ]));
        let a = scalar.run(&grid).unwrap().samples;
        let b = tabled.run(&grid).unwrap().samples;
        let diff = common::largest_difference(&a, &b);
        assert!(diff <= 1e-12, "{dynamic_pressure:?}: {diff:e}");
    }
}

/// In constant-q' mode the table is read at V / a(launch altitude): a
/// column through that point gives the scalar's run.
#[test]
fn constant_dynamic_pressure_reads_the_table_at_the_launch_mach_number() {
    let grid = common::grid(1.1, 0.01);
    let scalar = common::table1(2.0, 10.0, true);
    let a = speed_of_sound(Units::FtSlugS, 0.0).unwrap();
    let m = common::V / a;
    // cm_alpha = -30 exactly at the launch Mach number, -10 and -50 beyond.
    let mut tabled = scalar.clone();
    tabled.aero.tabled.scalars.cm_alpha = 0.0;
    tabled.aero.tabled.mach_table = Some(
        MachTable::new(
            vec![m - 1.0, m, m + 1.0],
            vec![(Coefficient::CmAlpha, vec![-10.0, -30.0, -50.0])],
        )
        .unwrap(),
    );
    let diff = common::largest_difference(
        &scalar.run(&grid).unwrap().samples,
        &tabled.run(&grid).unwrap().samples,
    );
    assert!(diff <= 1e-12, "{diff:e}");
}

/// Upward zero crossings of alpha, by linear interpolation.
fn upward_crossings(samples: &[Sample]) -> Vec<f64> {
    samples
        .windows(2)
        .filter(|w| w[0].alpha_rad < 0.0 && w[1].alpha_rad >= 0.0)
        .map(|w| {
            let (a0, a1) = (w[0].alpha_rad, w[1].alpha_rad);
            w[0].t_s + (w[1].t_s - w[0].t_s) * (-a0 / (a1 - a0))
        })
        .collect()
}

/// A non-spinning body without damping climbs at 45 deg and slows under its
/// drag from Mach 2.1 to Mach 1.2; its Cm_alpha halves from Mach 2 to
/// Mach 1. The period between two upward zero crossings of alpha matches
/// 2 pi / sqrt(-Cm_alpha(M) q'S d / I), with M, q' at the middle time, to
/// 1 % at two times (near Mach 1.9 and 1.2; measured 0.01 % and 0.02 %);
/// Cm_alpha frozen at the launch Mach number misses the later one by more
/// than 10 % (measured 29 %).
#[test]
fn a_mach_varying_cm_alpha_sets_the_pitch_frequency_along_a_climb() {
    let (i, s, d) = (1.0, 0.01, 0.1);
    let column = MachTable::new(
        vec![1.0, 2.0, 3.0],
        vec![
            (Coefficient::CmAlpha, vec![-3.0, -6.0, -7.0]),
            (Coefficient::CAxial, vec![0.3, 0.3, 0.3]),
        ],
    )
    .unwrap();
    let sim = Simulation {
        vehicle: Body {
            mass: Some(10.0),
            inertia: InertiaTensor::axisymmetric(0.1, i),
            reference: Reference { area: s, length: d },
        },
        aero: Aerodynamics {
            tabled: TabledCoefficients {
                mach_table: Some(column.clone()),
                ..Default::default()
            },
            ..Default::default()
        },
        environment: Environment {
            units: Units::MKgS,
            gravity: true,
            dynamic_pressure: DynamicPressure::Atmosphere {
                launch_altitude: 0.0,
            },
        },
        initial: Launch {
            speed: 715.0,
            flight_path_rad: 45f64.to_radians(),
            alpha_dot_rad_s: 1.0,
            ..Default::default()
        },
        integrator: IntegratorConfig::default(),
        frame: Frame::default(),
    };
    let run = sim.run(&common::grid(6.0, 0.001)).unwrap();
    let samples = &run.samples;
    let crossings = upward_crossings(samples);
    let mach_at = |k: usize| {
        let x = &samples[k];
        x.speed / speed_of_sound(Units::MKgS, -x.position[2]).unwrap()
    };
    let launch_mach = mach_at(0);
    let mut errors = Vec::new();
    let last = crossings.len() - 2;
    for j in [crossings.iter().position(|&c| c > 0.5).unwrap(), last] {
        let (t0, t1) = (crossings[j], crossings[j + 1]);
        let k = ((t0 + t1) / 2.0 / 0.001).round() as usize;
        let (q, m) = (samples[k].dynamic_pressure, mach_at(k));
        let predicted =
            |cm_alpha: f64| 2.0 * std::f64::consts::PI / (-cm_alpha * q * s * d / i).sqrt();
        let cm = column.value(Coefficient::CmAlpha, m).unwrap();
        let frozen = column.value(Coefficient::CmAlpha, launch_mach).unwrap();
        let period = t1 - t0;
        let rel = period / predicted(cm) - 1.0;
        let rel_frozen = period / predicted(frozen) - 1.0;
        eprintln!(
            "t = {t0:.3}: M = {m:.3}, Cm_alpha = {cm:.3}, period {period:.5} s, \
             predicted {:.5} s ({rel:+.4}), frozen at launch M = {launch_mach:.3}: {:.5} s ({rel_frozen:+.4})",
            predicted(cm),
            predicted(frozen)
        );
        assert!(rel.abs() < 0.01, "t = {t0}: {rel}");
        errors.push((m, rel_frozen));
    }
    assert!(errors[0].0 > 1.9 && errors[1].0 < 1.3, "{errors:?}");
    assert!(errors[1].1.abs() > 0.1, "{errors:?}");
}

#[test]
fn a_forces_column_needs_a_mass() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.vehicle.mass = None;
    assert_eq!(sim.validate(), Ok(()));
    sim.aero.tabled.mach_table = Some(table(vec![(Coefficient::CAxial, vec![0.3; 3])]));
    assert!(matches!(
        sim.validate(),
        Err(SixdofError::ForcesNeedMass { .. })
    ));
}

#[test]
fn a_tabled_coefficient_must_have_a_zero_scalar() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.aero.tabled.mach_table = Some(table(vec![(Coefficient::CmAlpha, vec![-30.0; 3])]));
    assert_eq!(
        sim.validate(),
        Err(SixdofError::Input(flight::InputError::Invalid {
            quantity: Quantity::Coefficient(Coefficient::CmAlpha),
            rule: "0 when the Mach table has its column",
            value: -30.0,
        }))
    );
}

#[test]
fn constant_dynamic_pressure_with_a_table_needs_a_launch_altitude_in_the_atmosphere() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.aero.tabled.scalars.cm_alpha = 0.0;
    sim.aero.tabled.mach_table = Some(table(vec![(Coefficient::CmAlpha, vec![-30.0; 3])]));
    sim.environment.dynamic_pressure = DynamicPressure::Constant {
        dynamic_pressure: common::Q,
        speed: common::V,
        launch_altitude: 1e6,
    };
    assert!(matches!(
        sim.validate(),
        Err(SixdofError::LaunchAltitude { .. })
    ));
    // Without a table the altitude is not used, and not checked.
    sim.aero.tabled.mach_table = None;
    sim.aero.tabled.scalars.cm_alpha = -30.0;
    assert_eq!(sim.validate(), Ok(()));
}

#[test]
fn a_huge_column_is_refused_like_a_huge_scalar() {
    let mut sim = common::table1(2.0, 10.0, true);
    sim.aero.tabled.scalars.cm_alpha = 0.0;
    sim.aero.tabled.mach_table = Some(table(vec![(
        Coefficient::CmAlpha,
        vec![-30.0, -1e300, -30.0],
    )]));
    assert!(matches!(
        sim.validate(),
        Err(SixdofError::Input(flight::InputError::Derived { derived, .. })) if derived.inputs.contains(&Quantity::Coefficient(Coefficient::CmAlpha))
    ));
}
