//! The aerodynamic coefficients a fitted motion implies: (73)-(75) read
//! backwards (docs/model.md §19).
//!
//! The roots of (77) are those of m^2 + N1 m + N2 = 0, so
//! m1 + m2 = -N1 and m1 m2 = N2. On a path the forces turn at the rate L
//! (extended theory, docs/model.md §17) the fitted roots are those of the
//! modified (76), m1 + m2 = -(N1 + L) and m1 m2 = N2 + N1 L, so
//!
//! ```text
//! N1 = -(m1 + m2) - L,              N2 = m1 m2 - N1 L
//! M_qa    = -I Re N1                Cm_q + Cm_alphadot = M_qa 2V / (q'S d^2)
//! p Ix/I  = -Im N1 = Im (m1 + m2)   (the gyroscopic check)
//! M_alpha = -I Re N2                Cm_alpha = M_alpha / (q'S d)
//! M_pb    = -I Im N2 / p            Cm_pbeta = M_pb 2V / (q'S d^2)
//! ```
//!
//! (L = 0 is the report's theory). The trim arm is the particular solution
//! K3 = N3 / ((ip)^2 + ip (N1 + L) + N2 + N1 L) = N3 / ((ip - m1)(ip - m2)),
//! and N3 = i M_delta delta e^{i phi_delta} / I (75) gives
//! M_delta delta e^{i phi_delta} = -i I K3 (ip - m1)(ip - m2) (K3 referred
//! back from the fit's epoch to t = 0, where the roll angle is 0). The yaw
//! of repose K0 = i N1 G / (N2 + N1 L) (G' = 0) gives the path's turn rate
//! G = -i K0 m1 m2 / N1.
//!
//! Standard errors are propagated from the fit's covariance
//! ([`Fit::propagate`]).

use crate::coefficients::{FlightCondition, SymmetricBody};
use crate::fit::{Fit, PARAMETERS};
use num_complex::Complex64;
use serde::Serialize;

/// A value and its standard error (`None` when undefined).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    pub value: f64,
    /// Its standard error.
    pub se: Option<f64>,
}

/// The coefficients a fit implies.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Identified {
    /// Cm_alpha (per rad).
    pub cm_alpha: Estimate,
    /// Cm_q + Cm_alphadot.
    pub cm_q_plus_alphadot: Estimate,
    /// Cm_pbeta (`None` with p = 0, where the Magnus moment is not seen).
    pub cm_pbeta: Option<Estimate>,
    /// Cm_delta delta, the size of the trim moment coefficient (`None`
    /// without the trim arm); >= 0, its direction in `phi_delta_rad`.
    pub cm_delta_times_delta: Option<Estimate>,
    /// phi_delta (rad), in (-pi, pi].
    pub phi_delta_rad: Option<Estimate>,
    /// G (rad/s), the path's turn rate the yaw of repose implies (`None`
    /// without the repose arm).
    pub path_turn_rad_s: Option<Estimate>,
    /// Im (m1 + m2) = p Ix / I (rad/s), to set beside the case's.
    pub gyroscopic: Estimate,
}

/// What turns the fitted roots into coefficients: the body, the flight
/// condition (q' and V; p is the fit's) and the forces' turn rate L (1/s; 0
/// for the report's theory).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    pub body: SymmetricBody,
    /// q' and V.
    pub flight: FlightCondition,
    /// L (1/s).
    pub lift_per_s: f64,
}

/// The parameters as the complex quantities of the module docs.
struct Motion {
    m1: Complex64,
    m2: Complex64,
    p: f64,
    k3: Complex64,
    k0: Complex64,
}

impl Motion {
    fn new(x: &[f64; PARAMETERS]) -> Self {
        Self {
            m1: Complex64::new(x[0], x[1]),
            m2: Complex64::new(x[2], x[3]),
            p: x[4],
            k3: Complex64::new(x[9], x[10]),
            k0: Complex64::new(x[11], x[12]),
        }
    }

    fn n1(&self, l: f64) -> Complex64 {
        -(self.m1 + self.m2) - l
    }

    fn n2(&self, l: f64) -> Complex64 {
        self.m1 * self.m2 - self.n1(l) * l
    }
}

/// The coefficients `fit` implies at `scales`.
pub fn identify(fit: &Fit, scales: &Scales) -> Identified {
    let Scales {
        body,
        flight,
        lift_per_s: l,
    } = *scales;
    let i = body.i;
    let (s, d) = (body.reference_area, body.reference_length);
    let qsd = flight.dynamic_pressure * s * d;
    let rate = qsd * d / (2.0 * flight.speed);
    let epoch = fit.epoch_s;
    let estimate = |f: &dyn Fn(&Motion) -> f64| {
        let value = f(&Motion::new(&fit.values()));
        Estimate {
            value,
            se: fit.propagate(|x| f(&Motion::new(x))),
        }
    };
    let trim = fit.free[crate::fit::Parameter::K3Beta.index()];
    let repose = fit.free[crate::fit::Parameter::K0Beta.index()];
    // M_delta delta e^{i phi_delta} at t = 0.
    let trim_moment = move |m: &Motion| {
        let ip = Complex64::new(0.0, m.p);
        Complex64::new(0.0, -i)
            * m.k3
            * Complex64::from_polar(1.0, -m.p * epoch)
            * (ip - m.m1)
            * (ip - m.m2)
    };
    let spin = Motion::new(&fit.values()).p;
    Identified {
        cm_alpha: estimate(&|m| -i * m.n2(l).re / qsd),
        cm_q_plus_alphadot: estimate(&|m| -i * m.n1(l).re / rate),
        cm_pbeta: (spin != 0.0).then(|| estimate(&|m| -i * m.n2(l).im / m.p / rate)),
        cm_delta_times_delta: trim.then(|| estimate(&|m| trim_moment(m).norm() / qsd)),
        phi_delta_rad: trim.then(|| estimate(&|m| trim_moment(m).arg())),
        path_turn_rad_s: repose
            .then(|| estimate(&|m| (Complex64::new(0.0, -1.0) * m.k0 * m.m1 * m.m2 / m.n1(l)).re)),
        gyroscopic: estimate(&|m| (m.m1 + m.m2).im),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coefficients::{AeroCoefficients, Coefficients, Trim};
    use crate::extended::{PathTurn, TurningSolution};
    use crate::fit::{FitOptions, FitTerms, Observation, fit};
    use crate::initial::InitialYaw;
    use crate::method::Method;

    /// A body, aerodynamics and flight like the report's Table I, with
    /// Magnus and a trim at 30 deg of roll.
    fn setup() -> (SymmetricBody, AeroCoefficients, FlightCondition, Trim) {
        (
            SymmetricBody {
                ix: 3.37,
                i: 101.0,
                reference_area: 1.0,
                reference_length: 1.0,
            },
            AeroCoefficients {
                cm_alpha: -30.0,
                cm_q_plus_alphadot: -1400.0,
                cm_pbeta: 40.0,
                cm_delta: 30.0,
                ..Default::default()
            },
            FlightCondition {
                dynamic_pressure: 132.7,
                speed: 1000.0,
                spin_rad_s: 37.7,
            },
            Trim {
                delta_rad: 0.5f64.to_radians(),
                phi_delta_rad: 0.5,
            },
        )
    }

    /// The theory's own history, with gravity and the forces turning the
    /// path, read backwards gives every coefficient it was built from, to
    /// 1e-7 relative, and the gyroscopic check p Ix / I.
    #[test]
    fn round_trip_recovers_every_coefficient_and_the_path_turn() {
        let (body, aero, flight, trim) = setup();
        let c = Coefficients::from_aero(&body, &aero, &flight, &trim).unwrap();
        let turn = PathTurn {
            gravity_rad_s: 0.03,
            lift_per_s: 0.4,
            ..PathTurn::default()
        };
        let ic = InitialYaw::from_degrees(2.0, 0.0, 0.0, 0.0);
        let s = TurningSolution::new(&c, &ic, turn, Method::Exact).unwrap();
        // A history from t = 0.3 s, so that the epoch is not 0.
        let obs: Vec<Observation> = (30..330)
            .map(|k| {
                let t = 0.01 * k as f64;
                Observation::complete(t, s.xi(t))
            })
            .collect();
        let r = s.tricyclic().roots();
        let f = fit(
            &obs,
            flight.spin_rad_s,
            (r.m1 * 1.02, r.m2 * 0.98),
            FitOptions {
                terms: FitTerms::default(),
                fit_spin: false,
            },
        )
        .unwrap();
        let id = identify(
            &f,
            &Scales {
                body,
                flight,
                lift_per_s: turn.lift_per_s,
            },
        );
        let close = |got: f64, want: f64, what: &str| {
            assert!(
                (got / want - 1.0).abs() < 1e-7,
                "{what}: {got} against {want}"
            );
        };
        close(id.cm_alpha.value, aero.cm_alpha, "Cm_alpha");
        close(
            id.cm_q_plus_alphadot.value,
            aero.cm_q_plus_alphadot,
            "Cm_q + Cm_alphadot",
        );
        close(id.cm_pbeta.unwrap().value, aero.cm_pbeta, "Cm_pbeta");
        close(
            id.cm_delta_times_delta.unwrap().value,
            aero.cm_delta * trim.delta_rad,
            "Cm_delta delta",
        );
        close(
            id.phi_delta_rad.unwrap().value,
            trim.phi_delta_rad,
            "phi_delta",
        );
        close(id.path_turn_rad_s.unwrap().value, turn.gravity_rad_s, "G");
        close(
            id.gyroscopic.value,
            flight.spin_rad_s * body.ix / body.i,
            "p Ix/I",
        );
    }

    /// The issue's noise test: Gaussian noise of 0.01 deg on each angle of
    /// 200 points of a 3 s Table I history, 200 seeds: the true Cm_alpha
    /// and Cm_q + Cm_alphadot lie within one propagated standard error in
    /// 60-76 % of the fits and within two in 92-98 %.
    #[test]
    fn propagated_standard_errors_of_cm_alpha_and_damping_cover_the_truth() {
        use crate::reference::{
            TABLE1_AERO, TABLE1_FLIGHT, TABLE1_VEHICLE, table1, table1_initial,
        };
        use crate::solution::Solution;
        use crate::test_support::Gauss;
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let r = *s.roots();
        let times: Vec<f64> = (0..200).map(|k| 3.0 * k as f64 / 199.0).collect();
        let sigma = 0.01f64.to_radians();
        let scales = Scales {
            body: TABLE1_VEHICLE,
            flight: TABLE1_FLIGHT,
            lift_per_s: 0.0,
        };
        let options = FitOptions {
            terms: FitTerms {
                trim: true,
                repose: false,
            },
            fit_spin: false,
        };
        let mut noise = Gauss::new(2026);
        let truth = [TABLE1_AERO.cm_alpha, TABLE1_AERO.cm_q_plus_alphadot];
        let (mut within1, mut within2) = ([0usize; 2], [0usize; 2]);
        let fits = 200;
        for _ in 0..fits {
            let obs: Vec<Observation> = times
                .iter()
                .map(|&t| {
                    let z = s.xi(t) + Complex64::new(noise.next(), noise.next()) * sigma;
                    Observation::complete(t, z)
                })
                .collect();
            let f = fit(&obs, TABLE1_FLIGHT.spin_rad_s, (r.m1, r.m2), options).unwrap();
            let id = identify(&f, &scales);
            for (n, e) in [id.cm_alpha, id.cm_q_plus_alphadot].iter().enumerate() {
                let z = ((e.value - truth[n]) / e.se.unwrap()).abs();
                within1[n] += usize::from(z <= 1.0);
                within2[n] += usize::from(z <= 2.0);
            }
        }
        for n in 0..2 {
            let (p1, p2) = (
                within1[n] as f64 / fits as f64,
                within2[n] as f64 / fits as f64,
            );
            eprintln!("coefficient {n}: {p1} within 1 SE, {p2} within 2 SE");
            assert!(
                (0.60..=0.76).contains(&p1),
                "coefficient {n}: {p1} within 1 SE"
            );
            assert!(
                (0.92..=0.98).contains(&p2),
                "coefficient {n}: {p2} within 2 SE"
            );
        }
    }
}
