//! Coefficients of the linear pitch-yaw equation (76).
//!
//! The report's equation of motion in the non-rolling frame is
//!
//! ```text
//! xi'' + N1 xi' + N2 xi = N3 e^{ipt}                          (76)
//! N1 = -i p Ix/I - M_qa/I                                     (73)
//! N2 = -M_alpha/I - i p M_pb/I                                (74)
//! N3 = i M_delta delta e^{i phi_delta} / I                    (75)
//! ```
//!
//! with the dimensional derivatives (docs/model.md §3; q' dynamic pressure, S
//! reference area, d reference length, V speed)
//!
//! ```text
//! M_alpha = Cm_alpha q' S d                 static moment per rad
//! M_qa    = (Cm_q + Cm_alphadot) q' S d^2/(2V)   pitch damping per rad/s
//! M_pb    = Cm_pbeta q' S d^2/(2V)          Magnus per (rad/s * rad)
//! M_delta = Cm_delta q' S d                 trim moment per rad of delta
//! ```
//!
//! Rotational symmetry (66) gives the yaw derivatives from the pitch ones, so
//! only these four appear. A [`Coefficients`] value is always valid: it is
//! built by [`Coefficients::new`] or [`Coefficients::from_aero`], which check
//! every input.

use crate::error::{Result, TricyclicError, finite, positive};
use flight::{Coefficient, InputError, PerCoefficient, Quantity};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Dimensional derivatives, inertia, spin and trim: everything (76) needs.
///
/// Any consistent unit system works; the report uses ft, slug, s, lbf.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DimensionalDerivatives {
    /// M_alpha, static moment per rad of angle of attack (negative: statically stable).
    pub m_alpha: f64,
    /// M_qa = M_q + M_alphadot, pitch damping moment per rad/s.
    pub m_qa: f64,
    /// M_pb = M_pbeta, Magnus moment per (rad/s of spin times rad of angle).
    pub m_pb: f64,
    /// M_delta, body-fixed asymmetry moment per rad of delta.
    pub m_delta: f64,
    /// Ix, roll moment of inertia.
    pub ix: f64,
    /// I = Iyy = Izz, transverse moment of inertia.
    pub i: f64,
    /// p, roll rate (rad/s), constant.
    pub p_rad_s: f64,
    /// delta, the body-fixed asymmetry angle (rad).
    pub delta_rad: f64,
    /// phi_delta, the roll orientation of the asymmetry moment from the body y axis (rad).
    pub phi_delta_rad: f64,
}

/// SymmetricBody mass properties and reference geometry used by the theory.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SymmetricBody {
    /// Ix, roll moment of inertia.
    pub ix: f64,
    /// I = Iyy = Izz, transverse moment of inertia.
    pub i: f64,
    /// S, aerodynamic reference area.
    pub reference_area: f64,
    /// d, aerodynamic reference length (diameter).
    pub reference_length: f64,
}

/// Non-dimensional aerodynamic coefficients, of which (76) reads the
/// moments': Cm_alpha, Cm_q + Cm_alphadot, Cm_pbeta and Cm_delta.
pub type AeroCoefficients = PerCoefficient<f64>;

/// The flight condition, held constant by the theory.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlightCondition {
    /// q', dynamic pressure.
    pub dynamic_pressure: f64,
    /// V, air speed.
    pub speed: f64,
    /// p, roll rate (rad/s).
    pub spin_rad_s: f64,
}

/// The body-fixed aerodynamic asymmetry (trim).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Trim {
    /// delta, asymmetry angle (rad).
    pub delta_rad: f64,
    /// phi_delta, roll orientation of the asymmetry moment (rad); 0 in the report.
    pub phi_delta_rad: f64,
}

pub use flight::check::DERIVED_MAX;
use flight::check::within_derived_max;

/// Validated coefficients of (76).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coefficients {
    d: DimensionalDerivatives,
}

impl Coefficients {
    /// Builds the coefficients from dimensional derivatives, checking that
    /// every quantity is finite, that both moments of inertia are > 0, and
    /// that the terms of N1, N2, N3 (p Ix/I, M_qa/I, M_alpha/I, p M_pb/I,
    /// M_delta delta/I) are at most [`DERIVED_MAX`] in size, so that they,
    /// their squares, Vaughn's R^2 and the roots of (77) are finite; an
    /// error is [`flight::InputError::Derived`], the term with its inputs.
    pub fn new(d: DimensionalDerivatives) -> Result<Self> {
        positive(Quantity::Ix, d.ix)?;
        positive(Quantity::I, d.i)?;
        finite(Quantity::MAlpha, d.m_alpha)?;
        finite(Quantity::MQa, d.m_qa)?;
        finite(Quantity::MPb, d.m_pb)?;
        finite(Quantity::MDelta, d.m_delta)?;
        finite(Quantity::Spin, d.p_rad_s)?;
        finite(Quantity::Delta, d.delta_rad)?;
        finite(Quantity::PhiDelta, d.phi_delta_rad)?;
        let c = Self { d };
        c.check_derived()?;
        Ok(c)
    }

    /// The same coefficients with the trim's roll orientation phi_delta
    /// turned to `phi_delta_rad`. No derived quantity [`Self::new`] checks
    /// depends on phi_delta (the trim enters them by |M_delta delta|), so
    /// only the new angle is checked; the result is the one [`Self::new`]
    /// would build.
    pub(crate) fn with_trim_phase(&self, phi_delta_rad: f64) -> Result<Self> {
        finite(Quantity::PhiDelta, phi_delta_rad)?;
        Ok(Self {
            d: DimensionalDerivatives {
                phi_delta_rad,
                ..self.d
            },
        })
    }

    /// The derived quantities are at most [`DERIVED_MAX`] in size and the
    /// roots finite (see [`Self::new`]).
    fn check_derived(&self) -> Result<()> {
        use Quantity as Q;
        let d = &self.d;
        let terms: [(&'static str, &[Quantity], f64); 6] = [
            ("Ix/I", &[Q::Ix, Q::I], d.ix / d.i),
            ("p Ix/I", &[Q::Spin, Q::Ix, Q::I], d.p_rad_s * d.ix / d.i),
            ("M_qa/I", &[Q::MQa, Q::I], d.m_qa / d.i),
            ("M_alpha/I", &[Q::MAlpha, Q::I], d.m_alpha / d.i),
            (
                "p M_pb/I and M_pb/Ix (the larger)",
                &[Q::Spin, Q::MPb, Q::I, Q::Ix],
                (d.p_rad_s * d.m_pb / d.i).abs().max((d.m_pb / d.ix).abs()),
            ),
            (
                "M_delta delta/I",
                &[Q::MDelta, Q::Delta, Q::I],
                self.trim_moment_per_inertia(),
            ),
        ];
        for (formula, inputs, derived) in terms {
            if !within_derived_max(derived) {
                return Err(crate::error::too_large(formula, inputs, derived));
            }
        }
        // With every term below 1e150 the radicand N1^2/4 - N2 and the
        // roots are finite; checked all the same, for the error to come
        // from here rather than from a later NaN.
        let [m1, m2] = crate::characteristic::exact_roots(self.n1(), self.n2());
        let finite_c = |z: Complex64| z.re.is_finite() && z.im.is_finite();
        if !(finite_c(m1) && finite_c(m2)) {
            return Err(TricyclicError::Input(InputError::Derived {
                derived: flight::check::Derived::new(
                    "the roots m1, m2 of (77)",
                    &[Q::Spin, Q::Ix, Q::I, Q::MQa, Q::MAlpha, Q::MPb],
                ),
                rule: "finite",
                value: if finite_c(m1) { m2.norm() } else { m1.norm() },
            }));
        }
        Ok(())
    }

    /// What a dimensional derivative comes from when it is built from
    /// aerodynamic coefficients ([`Self::from_aero`]): M_alpha = Cm_alpha q'S d,
    /// M_qa = (Cm_q + Cm_alphadot) q'S d^2/(2V), M_pb = Cm_pbeta q'S d^2/(2V),
    /// M_delta = Cm_delta q'S d.
    pub fn aero_inputs(q: Quantity) -> Option<&'static [Quantity]> {
        use Quantity as Q;
        const Q_S_D: [Quantity; 3] = [Q::DynamicPressure, Q::ReferenceArea, Q::ReferenceLength];
        match q {
            Q::MAlpha => Some(&[
                Q::Coefficient(Coefficient::CmAlpha),
                Q_S_D[0],
                Q_S_D[1],
                Q_S_D[2],
            ]),
            Q::MQa => Some(&[
                Q::Coefficient(Coefficient::CmQPlusAlphadot),
                Q_S_D[0],
                Q_S_D[1],
                Q_S_D[2],
                Q::Speed,
            ]),
            Q::MPb => Some(&[
                Q::Coefficient(Coefficient::CmPbeta),
                Q_S_D[0],
                Q_S_D[1],
                Q_S_D[2],
                Q::Speed,
            ]),
            Q::MDelta => Some(&[
                Q::Coefficient(Coefficient::CmDelta),
                Q_S_D[0],
                Q_S_D[1],
                Q_S_D[2],
            ]),
            _ => None,
        }
    }

    /// Builds the dimensional derivatives from aerodynamic coefficients with
    /// the definitions in the module docs, then validates them as [`Self::new`].
    /// q', S, d and V must be > 0, and q'Sd, q'Sd^2/(2V) and the four
    /// derivatives at most [`DERIVED_MAX`]; an error about a derived
    /// quantity names the coefficients and flight condition behind it
    /// ([`Self::aero_inputs`]).
    pub fn from_aero(
        vehicle: &SymmetricBody,
        aero: &AeroCoefficients,
        flight: &FlightCondition,
        trim: &Trim,
    ) -> Result<Self> {
        let q = positive(Quantity::DynamicPressure, flight.dynamic_pressure)?;
        let v = positive(Quantity::Speed, flight.speed)?;
        let s = positive(Quantity::ReferenceArea, vehicle.reference_area)?;
        let d = positive(Quantity::ReferenceLength, vehicle.reference_length)?;
        finite(Quantity::Coefficient(Coefficient::CmAlpha), aero.cm_alpha)?;
        finite(
            Quantity::Coefficient(Coefficient::CmQPlusAlphadot),
            aero.cm_q_plus_alphadot,
        )?;
        finite(Quantity::Coefficient(Coefficient::CmPbeta), aero.cm_pbeta)?;
        finite(Quantity::Coefficient(Coefficient::CmDelta), aero.cm_delta)?;
        use Quantity as Q;
        let qsd = q * s * d;
        let rate = qsd * d / (2.0 * v);
        if !(within_derived_max(qsd) && within_derived_max(rate)) {
            return Err(crate::error::too_large(
                "q'S d and q'S d^2/(2V) (the larger)",
                &[
                    Q::DynamicPressure,
                    Q::ReferenceArea,
                    Q::ReferenceLength,
                    Q::Speed,
                ],
                qsd.abs().max(rate.abs()),
            ));
        }
        let derivatives = DimensionalDerivatives {
            m_alpha: aero.cm_alpha * qsd,
            m_qa: aero.cm_q_plus_alphadot * rate,
            m_pb: aero.cm_pbeta * rate,
            m_delta: aero.cm_delta * qsd,
            ix: vehicle.ix,
            i: vehicle.i,
            p_rad_s: flight.spin_rad_s,
            delta_rad: trim.delta_rad,
            phi_delta_rad: trim.phi_delta_rad,
        };
        let checks = [
            ("M_alpha = Cm_alpha q'S d", Q::MAlpha, derivatives.m_alpha),
            (
                "M_qa = (Cm_q + Cm_alphadot) q'S d^2/(2V)",
                Q::MQa,
                derivatives.m_qa,
            ),
            ("M_pb = Cm_pbeta q'S d^2/(2V)", Q::MPb, derivatives.m_pb),
            ("M_delta = Cm_delta q'S d", Q::MDelta, derivatives.m_delta),
        ];
        for (formula, quantity, derived) in checks {
            if !within_derived_max(derived) {
                let inputs = Self::aero_inputs(quantity).unwrap_or(&[]);
                return Err(crate::error::too_large(formula, inputs, derived));
            }
        }
        // A derived quantity of (76) names the coefficients and the flight
        // condition behind each derivative.
        Self::new(derivatives).map_err(|e| match e {
            TricyclicError::Input(InputError::Derived {
                derived,
                rule,
                value,
            }) => TricyclicError::Input(InputError::Derived {
                derived: derived.expanded(Self::aero_inputs),
                rule,
                value,
            }),
            other => other,
        })
    }

    /// Adds a body-fixed transverse moment `extra` = M_y + i M_z (for example
    /// the equivalent trim of a principal-axis tilt, p^2 (-Ixz + i Ixy)) to
    /// the trim forcing, so that M_delta delta e^{i phi_delta} becomes
    /// M_delta delta e^{i phi_delta} + extra. The result keeps that form: M_delta
    /// is unchanged when non-zero (delta and phi_delta absorb the sum),
    /// otherwise it becomes 1 per rad and delta the sum's size.
    pub(crate) fn with_body_fixed_moment(&self, extra: Complex64) -> Result<Self> {
        finite(Quantity::ExtraMomentRe, extra.re)?;
        finite(Quantity::ExtraMomentIm, extra.im)?;
        let d = self.d;
        let total = Complex64::from_polar(d.m_delta * d.delta_rad, d.phi_delta_rad) + extra;
        let mut out = d;
        // |total|/|M_delta| overflows when M_delta is tiny (a reference area
        // near the smallest double): then the sum takes the form of M_delta
        // = 0, the same forcing M_delta delta.
        if d.m_delta != 0.0 && (total.norm() / d.m_delta.abs()).is_finite() {
            out.delta_rad = total.norm() / d.m_delta.abs();
            out.phi_delta_rad = total.arg()
                - if d.m_delta < 0.0 {
                    std::f64::consts::PI
                } else {
                    0.0
                };
        } else {
            out.m_delta = 1.0;
            out.delta_rad = total.norm();
            out.phi_delta_rad = total.arg();
        }
        // The trim's terms now hold the added moment too.
        Self::new(out).map_err(|e| match e {
            TricyclicError::Input(InputError::Derived {
                mut derived,
                rule,
                value,
            }) if derived.inputs.contains(&Quantity::Delta) => {
                derived.add(&[Quantity::ExtraMomentRe, Quantity::ExtraMomentIm]);
                TricyclicError::Input(InputError::Derived {
                    derived,
                    rule,
                    value,
                })
            }
            other => other,
        })
    }

    /// The validated dimensional derivatives.
    pub fn derivatives(&self) -> &DimensionalDerivatives {
        &self.d
    }

    /// p, roll rate (rad/s).
    pub fn p(&self) -> f64 {
        self.d.p_rad_s
    }

    /// p Ix / (2I), half the gyroscopic frequency (rad/s): the mean of
    /// Vaughn's two frequencies (130).
    pub fn half_gyro_frequency(&self) -> f64 {
        self.d.p_rad_s * self.d.ix / (2.0 * self.d.i)
    }

    /// N1 = -i p Ix/I - M_qa/I, (73).
    pub fn n1(&self) -> Complex64 {
        Complex64::new(
            -self.d.m_qa / self.d.i,
            -self.d.p_rad_s * self.d.ix / self.d.i,
        )
    }

    /// N2 = -M_alpha/I - i p M_pb/I, (74).
    pub fn n2(&self) -> Complex64 {
        Complex64::new(
            -self.d.m_alpha / self.d.i,
            -self.d.p_rad_s * self.d.m_pb / self.d.i,
        )
    }

    /// N3 = i M_delta delta e^{i phi_delta} / I, (75).
    pub fn n3(&self) -> Complex64 {
        Complex64::i() * Complex64::from_polar(self.trim_moment_per_inertia(), self.d.phi_delta_rad)
    }

    /// M_delta delta / I (1/s^2), the size of the trim forcing.
    pub(crate) fn trim_moment_per_inertia(&self) -> f64 {
        self.d.m_delta * self.d.delta_rad / self.d.i
    }

    /// R^2 = (p Ix/2I)^2 - M_alpha/I, the square of Vaughn's radical (102)-(103).
    pub fn r_squared(&self) -> f64 {
        let a = self.half_gyro_frequency();
        a * a - self.d.m_alpha / self.d.i
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_body_fixed_moment_adds_to_the_trim_forcing() {
        let c = crate::reference::table1(2.0);
        let extra = Complex64::new(-30.0, 45.0);
        let i = c.derivatives().i;
        let with = c.with_body_fixed_moment(extra).unwrap();
        assert!((with.n3() - (c.n3() + Complex64::i() * extra / i)).norm() < 1e-15);
        assert_eq!(with.derivatives().m_delta, c.derivatives().m_delta);
        let none = crate::reference::table1(0.0);
        let mut d = *none.derivatives();
        d.m_delta = 0.0;
        let with = Coefficients::new(d)
            .unwrap()
            .with_body_fixed_moment(extra)
            .unwrap();
        assert!((with.n3() - Complex64::i() * extra / i).norm() < 1e-15);
        let mut d = *c.derivatives();
        d.m_delta = -d.m_delta;
        let neg = Coefficients::new(d).unwrap();
        let with = neg.with_body_fixed_moment(extra).unwrap();
        assert!((with.n3() - (neg.n3() + Complex64::i() * extra / i)).norm() < 1e-14);
    }

    #[test]
    fn n_coefficients_follow_eq73_to_75() {
        let c = crate::reference::table1(2.0);
        let d = c.derivatives();
        assert_eq!(
            c.n1(),
            Complex64::new(-d.m_qa / d.i, -d.p_rad_s * d.ix / d.i)
        );
        assert_eq!(c.n2().re, -d.m_alpha / d.i);
        assert_eq!(c.n2().im, 0.0);
        let n3 = c.n3();
        assert!(n3.re.abs() < 1e-18);
        assert!((n3.im - d.m_delta * d.delta_rad / d.i).abs() < 1e-15);
    }
}
