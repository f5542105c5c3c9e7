//! The rigid body: its mass properties and reference geometry ([`Body`]),
//! and the body in its aerodynamics and environment ([`RigidBody`]), checked
//! and with the constants its equations of motion use precomputed once: J
//! and J^-1 (the report's (38), docs/model.md §10), g, 1/m, and with
//! constant dynamic pressure the loads' pressure products and the Mach
//! number (docs/model.md §11.1, §12).
//!
//! The equations of motion themselves are `crate::motion`'s.

use crate::aero::{Aerodynamics, Pressure, Reference};
use crate::environment::{DynamicPressure, Environment};
use crate::error::{Result, SixdofError, finite, positive};
use crate::frames::rotation_matrix;
use crate::inertia::InertiaTensor;
use crate::state::{State, attitude, velocity};
use flight::Quantity;
use flight::atmosphere::AtmosphereError;
use flight::{Coefficient, DeckColumn, PerCoefficient, TabledCoefficients};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Mass properties and reference geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Mass (> 0). Enters only through aerodynamic forces, and is needed
    /// only when there are any (a non-zero `cn_alpha` or `c_axial`, or a
    /// Mach-table column for either).
    pub mass: Option<f64>,
    /// Inertia tensor in body axes.
    pub inertia: InertiaTensor,
    /// Reference area S and length d.
    pub reference: Reference,
}

impl Body {
    /// Checks the mass (when given), the inertia tensor and the reference
    /// geometry.
    pub fn validate(&self) -> Result<()> {
        if let Some(mass) = self.mass {
            positive(Quantity::Mass, mass)?;
        }
        self.inertia.validate()?;
        positive(Quantity::ReferenceArea, self.reference.area)?;
        positive(Quantity::ReferenceLength, self.reference.length)?;
        Ok(())
    }
}

/// A rigid body in its environment: the [`crate::integrator::Dynamics`] the
/// integrator solves (in body axes; [`crate::motion::NonRolling`] in the
/// non-rolling frame).
#[derive(Debug, Clone)]
pub struct RigidBody {
    pub(crate) vehicle: Body,
    pub(crate) aero: Aerodynamics,
    pub(crate) environment: Environment,
    /// J (38).
    pub(crate) j: Matrix3<f64>,
    /// J^-1.
    pub(crate) j_inv: Matrix3<f64>,
    /// (0, 0, g), or 0 with gravity off.
    pub(crate) gravity: Vector3<f64>,
    /// 1/m, or 0 without forces.
    pub(crate) inverse_mass: f64,
    /// The fixed Mach number of a constant-q' run with a Mach table.
    constant_mach: Option<f64>,
    /// The loads' pressure products of a constant-q' run (taken once).
    pub(crate) constant_pressure: Option<Pressure>,
    /// The diagonals of J and J^-1 when J is diagonal (no products of
    /// inertia), so that (39) takes three products, not nine.
    principal: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Whether a coefficient is read against the Mach number.
    needs_mach: bool,
    /// The trim moment's direction (cos phi_delta, sin phi_delta).
    pub(crate) trim_direction: (f64, f64),
}

impl RigidBody {
    /// Validates the parts and precomputes J, J^-1 and g. Refuses forces
    /// without a mass ([`SixdofError::ForcesNeedMass`]) and inputs whose
    /// derived constants are not finite (see `check_derived`).
    pub fn new(vehicle: Body, aero: Aerodynamics, environment: Environment) -> Result<Self> {
        vehicle.validate()?;
        validate_aero(&aero)?;
        environment.validate()?;
        let j = vehicle.inertia.matrix();
        let j_inv = vehicle.inertia.inverse()?;
        let inverse_mass = match (aero.has_forces(), vehicle.mass) {
            (false, _) => 0.0,
            (true, Some(mass)) => 1.0 / mass,
            (true, None) => {
                return Err(SixdofError::ForcesNeedMass {
                    cn_alpha: aero.tabled.scalars.cn_alpha,
                    c_axial: aero.tabled.scalars.c_axial,
                });
            }
        };
        if !inverse_mass.is_finite() {
            return Err(crate::error::invalid(
                Quantity::Mass,
                "large enough that 1/mass is finite",
                vehicle.mass.unwrap_or(0.0),
            ));
        }
        check_derived(&vehicle, &aero, &environment, &j_inv, inverse_mass)?;
        let constant_mach = match environment.dynamic_pressure {
            DynamicPressure::Constant {
                launch_altitude, ..
            } if aero.tabled.needs_mach() => {
                finite(Quantity::LaunchAltitude, launch_altitude)?;
                let mach = environment
                    .dynamic_pressure
                    .mach(environment.units, 0.0, launch_altitude)
                    .map_err(|AtmosphereError::OutOfRange { altitude_m }| {
                        SixdofError::LaunchAltitude {
                            launch_altitude,
                            altitude_m,
                        }
                    })?;
                Some(mach)
            }
            _ => None,
        };
        let g = if environment.gravity {
            environment.units.gravity()
        } else {
            0.0
        };
        let diagonal =
            |m: &Matrix3<f64>| (0..3).all(|r| (0..3).all(|c| r == c || m[(r, c)] == 0.0));
        let principal =
            (diagonal(&j) && diagonal(&j_inv)).then(|| (j.diagonal(), j_inv.diagonal()));
        Ok(Self {
            principal,
            needs_mach: aero.tabled.needs_mach(),
            trim_direction: aero.trim_direction(),
            j,
            j_inv,
            gravity: Vector3::new(0.0, 0.0, g),
            inverse_mass,
            constant_mach,
            constant_pressure: match environment.dynamic_pressure {
                DynamicPressure::Constant {
                    dynamic_pressure,
                    speed,
                    ..
                } => Some(Pressure::new(dynamic_pressure, speed, &vehicle.reference)),
                DynamicPressure::Atmosphere { .. } => None,
            },
            vehicle,
            aero,
            environment,
        })
    }

    pub fn vehicle(&self) -> &Body {
        &self.vehicle
    }

    /// The aerodynamics.
    pub fn aero(&self) -> &Aerodynamics {
        &self.aero
    }

    pub fn environment(&self) -> &Environment {
        &self.environment
    }

    /// The Mach number the coefficients are read at (NaN without a Mach
    /// table, where none is needed; see [`Environment::mach`]).
    #[inline]
    pub fn mach(&self, speed: f64, altitude: f64) -> std::result::Result<f64, AtmosphereError> {
        match (self.needs_mach, self.constant_mach) {
            (false, _) => Ok(f64::NAN),
            (true, Some(m)) => Ok(m),
            (true, None) => self.environment.mach(speed, altitude),
        }
    }

    /// w' from the Euler equations (39), J w' = M - w x (J w), for the
    /// moment `moment` and the rates `w` (body axes). With J diagonal the
    /// products by J and J^-1 are taken on the diagonal alone, which gives
    /// the full products' values: their other terms are exact zeros.
    #[inline(always)]
    pub(crate) fn euler(&self, moment: &Vector3<f64>, w: &Vector3<f64>) -> Vector3<f64> {
        match &self.principal {
            Some((j, j_inv)) => (moment - w.cross(&j.component_mul(w))).component_mul(j_inv),
            None => self.j_inv * (moment - w.cross(&(self.j * w))),
        }
    }

    /// Air velocity in body axes (no wind: the inertial velocity).
    #[inline]
    pub(crate) fn air_velocity_body(y: &State) -> Vector3<f64> {
        rotation_matrix(&attitude(y)).tr_mul(&velocity(y))
    }
}

fn validate_aero(a: &Aerodynamics) -> Result<()> {
    let c = &a.tabled;
    for (coef, &v) in c.scalars.iter() {
        finite(Quantity::Coefficient(coef), v)?;
    }
    for (name, v) in [
        (Quantity::CmAlpha3, a.cm_alpha3),
        (Quantity::Delta, a.delta_rad),
        (Quantity::PhiDelta, a.phi_delta_rad),
        (Quantity::FinCant, a.fin_cant_rad),
    ] {
        finite(name, v)?;
    }
    // A tabled coefficient takes the table's value: its scalar must be 0.
    for coef in Coefficient::ALL {
        let v = c.scalar(coef);
        if c.has_column(coef) && v != 0.0 {
            return Err(crate::error::invalid(
                Quantity::Coefficient(coef),
                "0 when the Mach table has its column",
                v,
            ));
        }
    }
    // A coefficient the deck tabulates is the deck's alone: not also a
    // scalar, a Mach-table column, or (for `cm`) a cubic term or an alpha
    // table.
    if let Some(deck) = &c.deck {
        for column in deck.columns() {
            let coef = column.coefficient();
            let other = if c.scalar(coef) != 0.0 {
                Some(coef.name())
            } else if c.has_column(coef) {
                Some("its Mach-table column")
            } else if column == DeckColumn::Cm && a.cm_alpha3 != 0.0 {
                Some(Quantity::CmAlpha3.name())
            } else if column == DeckColumn::Cm && a.alpha_table.is_some() {
                Some("the alpha table")
            } else {
                None
            };
            if let Some(other) = other {
                return Err(SixdofError::DeckConflict {
                    column: column.name(),
                    other,
                });
            }
        }
    }
    // A body-fixed asymmetry or a fin cant of 90 deg or more is not a small
    // deflection of a body that flies nose first.
    for (name, angle) in [
        (Quantity::Delta, a.delta_rad),
        (Quantity::FinCant, a.fin_cant_rad),
    ] {
        if angle.abs() >= std::f64::consts::FRAC_PI_2 {
            return Err(crate::error::invalid(
                name,
                "finite and within +-90 deg",
                angle,
            ));
        }
    }
    Ok(())
}

/// Checks the constant factors of the loads, so that a body whose
/// equations of motion overflow is refused before it runs.
///
/// Each coefficient times its dimensional factor (q'S d, q'S d^2/(2V) or
/// q'S; with constant dynamic pressure its q' and V, in atmosphere mode
/// per unit q' and V, which then vary with the state), and for the moments
/// times the largest element of J^-1 and for the forces times 1/mass, must
/// be at most [`flight::check::DERIVED_MAX`] in size. A tabled coefficient is checked at
/// its column's largest size. The error is [`flight::InputError::Derived`]: the
/// quantity's formula, the inputs it comes from (the coefficient, q', S,
/// d, V and the moments of inertia, or the mass) and its value.
fn check_derived(
    vehicle: &Body,
    aero: &Aerodynamics,
    environment: &Environment,
    j_inv: &Matrix3<f64>,
    inverse_mass: f64,
) -> Result<()> {
    let (qbar, v_ref) = match environment.dynamic_pressure {
        DynamicPressure::Constant {
            dynamic_pressure,
            speed,
            ..
        } => (dynamic_pressure, speed),
        DynamicPressure::Atmosphere { .. } => (1.0, 1.0),
    };
    // Each coefficient at its largest size: the scalar, or the column's,
    // or the deck's (for its force and moments, their largest slope
    // value/alpha_t at the nodes).
    let largest = |coef| {
        let deck = aero.tabled.deck.as_ref().and_then(|d| {
            let column = Some(DeckColumn::of(coef)).filter(|c| d.has(*c))?;
            let size = |m: f64, a: f64| {
                let v = if column.zero_at_zero() {
                    d.value_over_alpha(column, m, a)
                } else {
                    d.value(column, m, a)
                };
                v.map_or(0.0, f64::abs)
            };
            Some(
                d.mach()
                    .iter()
                    .flat_map(|&m| d.alpha_deg().iter().map(move |&a| (m, a.to_radians())))
                    .map(|(m, a)| size(m, a))
                    .fold(0.0, f64::max),
            )
        });
        deck.or_else(|| (aero.tabled.mach_table.as_ref()).and_then(|t| t.max_abs(coef)))
            .unwrap_or_else(|| aero.tabled.scalar(coef))
    };
    // An alpha table's largest slope Cm/alpha_t stands for Cm_alpha.
    let table_slope = aero.alpha_table.as_ref().map_or(0.0, |t| {
        t.alpha_deg()
            .iter()
            .map(|a| t.cm_over_alpha(a.to_radians()).abs())
            .fold(t.slope_at_zero().abs(), f64::max)
    });
    let mut scalars = PerCoefficient::from_fn(largest);
    scalars.cm_alpha = scalars.cm_alpha.abs().max(table_slope);
    let aero = &Aerodynamics {
        tabled: TabledCoefficients::scalars(scalars),
        alpha_table: None,
        ..aero.clone()
    };
    let k = &aero.tabled.scalars;
    use Quantity as Q;
    let (s, d) = (vehicle.reference.area, vehicle.reference.length);
    let within = flight::check::within_derived_max;
    let too_large =
        |formula, inputs: &[Quantity], value| Err(crate::error::too_large(formula, inputs, value));
    // With constant dynamic pressure q' and V are inputs; in atmosphere mode
    // the factors are per unit q' and V, which the state sets.
    let constant = matches!(
        environment.dynamic_pressure,
        DynamicPressure::Constant { .. }
    );
    let (q_in, v_in): (&[Quantity], &[Quantity]) = if constant {
        (&[Q::DynamicPressure], &[Q::Speed])
    } else {
        (&[], &[])
    };
    let qs = qbar * s;
    if !within(qs) {
        return too_large("q'S", &[q_in, &[Q::ReferenceArea]].concat(), qs);
    }
    let qsd = qs * d;
    let d_over_2v = 0.5 * d / v_ref;
    if !within(d_over_2v) {
        return too_large("d/(2V)", &[&[Q::ReferenceLength], v_in].concat(), d_over_2v);
    }
    let rate = qsd * d_over_2v;
    if !(within(qsd) && within(rate)) {
        return too_large(
            "q'S d and q'S d^2/(2V) (the larger)",
            &[q_in, &[Q::ReferenceArea, Q::ReferenceLength], v_in].concat(),
            qsd.abs().max(rate.abs()),
        );
    }
    let j_max = j_inv.amax();
    // The moments of inertia behind J^-1: the products only when given.
    let t = &vehicle.inertia;
    let inertia: Vec<Quantity> = [
        (Q::Ix, 1.0),
        (Q::Iyy, 1.0),
        (Q::Izz, 1.0),
        (Q::Ixy, t.ixy),
        (Q::Ixz, t.ixz),
        (Q::Iyz, t.iyz),
    ]
    .into_iter()
    .filter(|&(_, v)| v != 0.0)
    .map(|(q, _)| q)
    .collect();
    let q_s_d = [q_in, &[Q::ReferenceArea, Q::ReferenceLength]].concat();
    let q_s_d_v = [&q_s_d[..], v_in].concat();
    let moments: [(&'static str, &[Quantity], &[Quantity], f64); 7] = [
        (
            "Cm_alpha q'S d |J^-1| (the static moment over the inertia)",
            &[Q::Coefficient(Coefficient::CmAlpha)],
            &q_s_d,
            k.cm_alpha * qsd,
        ),
        (
            "Cm_alpha3 q'S d |J^-1| (the cubic moment over the inertia)",
            &[Q::CmAlpha3],
            &q_s_d,
            aero.cm_alpha3 * qsd,
        ),
        (
            "(Cm_q + Cm_alphadot) q'S d^2/(2V) |J^-1| (the damping over the inertia)",
            &[Q::Coefficient(Coefficient::CmQPlusAlphadot)],
            &q_s_d_v,
            k.cm_q_plus_alphadot * rate,
        ),
        (
            "Cm_pbeta q'S d^2/(2V) |J^-1| (the Magnus moment over the inertia)",
            &[Q::Coefficient(Coefficient::CmPbeta)],
            &q_s_d_v,
            k.cm_pbeta * rate,
        ),
        (
            "Cm_delta delta q'S d |J^-1| (the trim moment over the inertia)",
            &[Q::Coefficient(Coefficient::CmDelta), Q::Delta],
            &q_s_d,
            k.cm_delta * aero.delta_rad * qsd,
        ),
        (
            "Cl_p q'S d^2/(2V) |J^-1| (the roll damping over the inertia)",
            &[Q::Coefficient(Coefficient::ClP)],
            &q_s_d_v,
            k.cl_p * d_over_2v * qsd,
        ),
        (
            "Cl_delta fin_cant q'S d |J^-1| (the roll driving over the inertia)",
            &[Q::Coefficient(Coefficient::ClDelta), Q::FinCant],
            &q_s_d,
            k.cl_delta * aero.fin_cant_rad * qsd,
        ),
    ];
    for (formula, coefficient, factor, moment) in moments {
        let value = moment * j_max;
        if !within(value) {
            return too_large(formula, &[coefficient, factor, &inertia].concat(), value);
        }
    }
    let q_s = [q_in, &[Q::ReferenceArea]].concat();
    for (formula, quantity, value) in [
        (
            "Cn_alpha q'S/m (the normal force over the mass)",
            Q::Coefficient(Coefficient::CnAlpha),
            k.cn_alpha,
        ),
        (
            "C_axial q'S/m (the axial force over the mass)",
            Q::Coefficient(Coefficient::CAxial),
            k.c_axial,
        ),
    ] {
        let force = value * qs * inverse_mass;
        if !within(force) {
            return too_large(
                formula,
                &[&[quantity], &q_s[..], &[Q::Mass]].concat(),
                force,
            );
        }
    }
    Ok(())
}
