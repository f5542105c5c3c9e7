use tricyclic::*;
fn main() {
    for delta in [2.0f64, 0.0] {
        let c = Coefficients::from_aero(
            &Vehicle {
                ix: 3.37,
                i: 101.0,
                reference_area: 0.442,
                reference_length: 0.75,
            },
            &AeroCoefficients {
                cm_alpha: -30.0,
                cm_q_plus_alphadot: -1400.0,
                cm_pbeta: 0.0,
                cm_delta: 30.0,
            },
            &FlightCondition {
                dynamic_pressure: 400.35,
                speed: 5000.0,
                spin_rad_s: 37.7,
            },
            &Trim {
                delta_rad: delta.to_radians(),
                phi_delta_rad: 0.0,
            },
        )
        .unwrap();
        println!("{:?}", c.derivatives());
        let st = Stability::new(&c);
        println!("{:?}", st);
        let ic = InitialConditions::from_degrees(10.0, 0.0, 0.0, 0.0);
        for m in Method::ALL {
            let s = Solution::new(&c, &ic, m).unwrap();
            let a = s.arms();
            println!(
                "{m}: m1={:.6} m2={:.6} K1={:.5} K2={:.5} K3={:.5} {}",
                s.roots().m1,
                s.roots().m2,
                a.k1 * 57.29577951308232,
                a.k2 * 57.29577951308232,
                a.k3 * 57.29577951308232,
                Classification::of(&s)
            );
            let xi = s.xi(0.05);
            println!("   xi(0.05) deg = {:.5}", xi * 57.29577951308232);
        }
    }
}
