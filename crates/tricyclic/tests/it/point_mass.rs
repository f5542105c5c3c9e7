//! The point-mass flight (docs/model.md §18) with a coefficient from a Mach
//! table, against an independent fine integration of its equations: the
//! flight takes the drag at the Mach number of its current state, as the
//! 6-DOF does, not at the launch Mach number.

use flight::{
    Coefficient, DynamicPressure, MachTable, PerCoefficient, TabledCoefficients, Units, atmosphere,
};
use tricyclic::conditions::{Aerodynamics, Airframe, Conditions, Flight, Launch};
use tricyclic::quasilinear::StaticMoment;
use tricyclic::reference::TABLE1_AERO;
use tricyclic::{InitialYaw, Trim};

const MASS: f64 = 3.0;
const LAUNCH_ALTITUDE_FT: f64 = 50_000.0;
const SPEED: f64 = 2130.0;
const GAMMA_DEG: f64 = 30.0;

/// C_A falling from 0.60 at Mach 1.8 to 0.48 at Mach 2.2, constant beyond,
/// written out here independently of `flight::mach`.
fn c_axial(mach: f64) -> f64 {
    let w = ((mach - 1.8) / 0.4).clamp(0.0, 1.0);
    0.60 + (0.48 - 0.60) * w
}

/// The Table I vehicle with a light mass, launched at Mach 2.2 at 50,000 ft
/// on a 30 deg climb in the ISA atmosphere, its drag from the table: the
/// drag slows it to Mach 1.87 in 5 s.
fn flight() -> Flight {
    let table = MachTable::new(
        vec![1.8, 2.2],
        vec![(Coefficient::CAxial, vec![0.60, 0.48])],
    )
    .expect("a valid table");
    Flight {
        airframe: table1_airframe(MASS),
        aero: Aerodynamics {
            tabled: TabledCoefficients {
                scalars: PerCoefficient {
                    cm_alpha: TABLE1_AERO.cm_alpha,
                    cm_q_plus_alphadot: TABLE1_AERO.cm_q_plus_alphadot,
                    ..PerCoefficient::default()
                },
                mach_table: Some(table),
                deck: None,
            },
            trim: Trim {
                delta_rad: 0.0,
                phi_delta_rad: 0.0,
            },
            fin_cant_rad: 0.0,
            static_moment: StaticMoment::default(),
        },
        units: Units::FtSlugS,
        air: DynamicPressure::Atmosphere {
            launch_altitude: LAUNCH_ALTITUDE_FT,
        },
        gravity: true,
        launch: Launch {
            speed: SPEED,
            flight_path_rad: GAMMA_DEG.to_radians(),
            spin_rad_s: 37.7,
            yaw: InitialYaw::from_degrees(1.0, 0.0, 0.0, 0.0),
        },
    }
}

/// (V, gamma, h) after `t_end` s by the classical Runge-Kutta method in
/// steps of `dt`, of V' = -C_A(M) q'S/m - g sin(gamma), gamma' =
/// -g cos(gamma)/V, h' = V sin(gamma), with M = V/a(h), q' = rho(h) V^2/2.
fn independent(t_end: f64, dt: f64) -> [f64; 3] {
    let units = Units::FtSlugS;
    let g = units.gravity();
    let rates = |y: [f64; 3]| {
        let [v, gamma, h] = y;
        let rho = atmosphere::density(units, h).expect("inside the atmosphere");
        let a = atmosphere::speed_of_sound(units, h).expect("inside the atmosphere");
        let q = 0.5 * rho * v * v;
        [
            -c_axial(v / a) * q * 0.442 / MASS - g * gamma.sin(),
            -g * gamma.cos() / v,
            v * gamma.sin(),
        ]
    };
    let mut y = [SPEED, GAMMA_DEG.to_radians(), LAUNCH_ALTITUDE_FT];
    let n = (t_end / dt).round() as usize;
    for _ in 0..n {
        let add = |y: [f64; 3], k: [f64; 3], f: f64| std::array::from_fn(|i| y[i] + f * k[i]);
        let k1 = rates(y);
        let k2 = rates(add(y, k1, 0.5 * dt));
        let k3 = rates(add(y, k2, 0.5 * dt));
        let k4 = rates(add(y, k3, dt));
        y = std::array::from_fn(|i| y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    y
}

/// The speed after 5 s in steps of 0.00625 s (the piecewise theory's two
/// steps per segment of 0.0125 s) against the independent integration in
/// steps of 1e-4 s: within 1e-8 of the speed (measured 2.2e-9, the kink of
/// the table at the launch Mach number costing the Runge-Kutta steps their
/// order), down from Mach 2.2 to 1.87. The drag held at its launch-Mach
/// value (0.48, the old rule) misses by 20 ft/s.
#[test]
fn tabled_drag_follows_the_states_mach_number_as_an_independent_integration() {
    let c = Conditions::new(flight()).expect("a valid flight");
    let trajectory = c.trajectory();
    assert!(trajectory.aero.is_some());
    let (mut s, mut held) = (c.launch_state(), c.launch_state());
    for _ in 0..800 {
        s = trajectory.step(&s, 0.00625).expect("the flight steps");
        held = c
            .point_mass()
            .step(&held, 0.00625)
            .expect("the flight steps");
    }
    let [v, gamma, h] = independent(5.0, 1e-4);
    let mach = s.speed / atmosphere::speed_of_sound(Units::FtSlugS, s.altitude).unwrap();
    eprintln!(
        "after 5 s: V {} (independent {v}, launch-Mach drag {}), Mach {mach:.3}",
        s.speed, held.speed
    );
    assert!(mach < 1.9, "the flight crossed the table: Mach {mach}");
    assert!((s.speed / v - 1.0).abs() < 1e-8, "{} vs {v}", s.speed);
    assert!(
        (s.gamma_rad - gamma).abs() < 1e-9,
        "{} vs {gamma}",
        s.gamma_rad
    );
    assert!((s.altitude / h - 1.0).abs() < 1e-9, "{} vs {h}", s.altitude);
    assert!((held.speed - v).abs() > 10.0, "{} vs {v}", held.speed);
}

/// The Table I vehicle's airframe (Ix, I, S, d) with a mass.
pub(crate) fn table1_airframe(mass: f64) -> Airframe {
    Airframe {
        ix: 3.37,
        iyy: 101.0,
        izz: 101.0,
        ixy: 0.0,
        ixz: 0.0,
        reference_area: 0.442,
        reference_length: 0.75,
        mass: Some(mass),
    }
}
