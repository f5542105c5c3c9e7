//! Which case fields an error of a model comes from: each library's typed
//! error mapped to the case field it came from, by an exhaustive `match` on
//! the library's `Quantity` (and on flight's `MachColumn` and `MachRule`),
//! never by reading error text. A quantity a library derives from several
//! inputs (`Derived`: M_alpha/I, a moment over the inertia, the yaw of
//! repose) is named by its formula and the fields of its inputs, with its
//! own value: `Cm_alpha q'S d |J^-1| (...) (from aero.cm_alpha,
//! flight.dynamic_pressure, ...) must be at most 1e150 in size (...), got
//! 3.9e301`. Two fields that break a rule together (dt > t_end, the
//! triangle inequality of the moments) are both named with their values.
//! [`Validator`] builds the errors.

use super::bridge;
use super::{Case, CaseError, DynamicPressureMode};
use flight::mach::Coefficient;
use flight::{DeckColumn, Num};
use tricyclic::conditions::Flight;

/// The `[aero]` field of a coefficient a Mach table may tabulate.
pub(super) fn scalar_field(coef: Coefficient) -> &'static str {
    match coef {
        Coefficient::CmAlpha => "aero.cm_alpha",
        Coefficient::CmQPlusAlphadot => "aero.cm_q_plus_alphadot",
        Coefficient::CmPbeta => "aero.cm_pbeta",
        Coefficient::CmDelta => "aero.cm_delta",
        Coefficient::CnAlpha => "aero.cn_alpha",
        Coefficient::CAxial => "aero.c_axial",
        Coefficient::ClP => "aero.cl_p",
        Coefficient::ClDelta => "aero.cl_delta",
    }
}

/// The `[aero.mach_table]` field of a coefficient's column.
pub(super) fn column_field(coef: Coefficient) -> &'static str {
    match coef {
        Coefficient::CmAlpha => "aero.mach_table.cm_alpha",
        Coefficient::CmQPlusAlphadot => "aero.mach_table.cm_q_plus_alphadot",
        Coefficient::CmPbeta => "aero.mach_table.cm_pbeta",
        Coefficient::CmDelta => "aero.mach_table.cm_delta",
        Coefficient::CnAlpha => "aero.mach_table.cn_alpha",
        Coefficient::CAxial => "aero.mach_table.c_axial",
        Coefficient::ClP => "aero.mach_table.cl_p",
        Coefficient::ClDelta => "aero.mach_table.cl_delta",
    }
}

impl Case {
    /// The field of a coefficient a Mach table may tabulate, with its
    /// value: the column (its largest size) when tabled, else the scalar.
    pub(super) fn coefficient_field(&self, coef: Coefficient) -> (&'static str, f64) {
        if coef == Coefficient::CmAlpha && self.aero.alpha_table.is_some() {
            // The alpha table gives the static moment (its largest slope).
            let slope = self.aero.alpha_table().map_or(0.0, |t| t.slope_at_zero());
            return ("aero.alpha_table.cm", slope);
        }
        if let Some(d) = self
            .aero
            .deck
            .as_ref()
            .filter(|d| d.has(DeckColumn::of(coef)))
        {
            // The deck gives the coefficient (its largest value).
            let column = DeckColumn::of(coef);
            return (super::deck::column_field(column), d.max_abs(column));
        }
        match self.aero.column(coef) {
            Some(c) => (
                column_field(coef),
                c.iter().fold(0.0_f64, |m, x| m.max(x.abs())),
            ),
            None => (scalar_field(coef), self.aero.scalar(coef)),
        }
    }

    /// The field of a coefficient the theory reads, with the value it
    /// reads: the column's at the launch Mach number when tabled.
    pub(super) fn launch_coefficient_field(
        &self,
        flight: &Flight,
        coef: Coefficient,
    ) -> (&'static str, f64) {
        let field = if self
            .aero
            .deck
            .as_ref()
            .is_some_and(|d| d.has(DeckColumn::of(coef)))
        {
            super::deck::column_field(DeckColumn::of(coef))
        } else if coef == Coefficient::CmAlpha && self.aero.alpha_table.is_some() {
            "aero.alpha_table.cm"
        } else if self.aero.column(coef).is_some() {
            column_field(coef)
        } else {
            scalar_field(coef)
        };
        (field, flight.coefficient(coef))
    }

    /// The case field (and its value as written) of a 6-DOF quantity.
    fn sixdof_field(&self, q: sixdof::Quantity) -> (&'static str, f64) {
        use sixdof::Quantity as Q;
        let (ve, a, f, i, s) = (
            &self.vehicle,
            &self.aero,
            &self.flight,
            &self.initial,
            &self.sixdof,
        );
        match q {
            Q::Mass => ("vehicle.mass", ve.mass.unwrap_or(f64::NAN)),
            Q::Ixx => ("vehicle.ix", ve.ix),
            Q::Iyy => ve.iyy.map_or(("vehicle.i", ve.i), |x| ("vehicle.iyy", x)),
            Q::Izz => ve.izz.map_or(("vehicle.i", ve.i), |x| ("vehicle.izz", x)),
            Q::Ixy => ("vehicle.ixy", ve.ixy),
            Q::Ixz => ("vehicle.ixz", ve.ixz),
            Q::Iyz => ("vehicle.iyz", ve.iyz),
            Q::ReferenceArea => ("vehicle.reference_area", ve.reference_area),
            Q::ReferenceLength => ("vehicle.reference_length", ve.reference_length),
            Q::DynamicPressure => (
                "flight.dynamic_pressure",
                f.dynamic_pressure.unwrap_or(f64::NAN),
            ),
            Q::Speed | Q::InitialSpeed => ("flight.speed", f.speed),
            Q::LaunchAltitude => ("flight.altitude", f.altitude),
            Q::CmAlpha => self.coefficient_field(Coefficient::CmAlpha),
            Q::CmAlpha3 => ("aero.cm_alpha3", a.cm_alpha3),
            Q::CmQPlusAlphadot => self.coefficient_field(Coefficient::CmQPlusAlphadot),
            Q::CmPbeta => self.coefficient_field(Coefficient::CmPbeta),
            Q::CmDelta => self.coefficient_field(Coefficient::CmDelta),
            Q::Delta => ("aero.delta_deg", a.delta_deg),
            Q::PhiDelta => ("aero.phi_delta_deg", a.phi_delta_deg),
            Q::ClP => self.coefficient_field(Coefficient::ClP),
            Q::ClDelta => self.coefficient_field(Coefficient::ClDelta),
            Q::FinCant => ("aero.fin_cant_deg", a.fin_cant_deg),
            Q::CnAlpha => self.coefficient_field(Coefficient::CnAlpha),
            Q::CAxial => self.coefficient_field(Coefficient::CAxial),
            Q::FlightPathAngle => ("flight.flight_path_deg", f.flight_path_deg),
            Q::Alpha0 => ("initial.alpha_deg", i.alpha_deg),
            Q::Beta0 => ("initial.beta_deg", i.beta_deg),
            Q::Alpha0Dot => ("initial.alpha_dot_deg_s", i.alpha_dot_deg_s),
            Q::Beta0Dot => ("initial.beta_dot_deg_s", i.beta_dot_deg_s),
            Q::Spin => ("flight.spin_rad_s", f.spin_rad_s),
            Q::Rtol => ("sixdof.rtol", s.rtol),
            Q::Atol => ("sixdof.atol", s.atol),
            Q::MaxSteps => ("sixdof.max_steps", f64::from(s.max_steps)),
            Q::Rk4StepsPerOutput => (
                "sixdof.rk4_steps_per_output",
                f64::from(s.rk4_steps_per_output),
            ),
        }
    }

    /// The value as written of a moment-of-inertia field.
    fn sixdof_field_value(&self, field: &str) -> f64 {
        let ve = &self.vehicle;
        match field {
            "vehicle.ix" => ve.ix,
            "vehicle.iyy" => ve.iyy.unwrap_or(ve.i),
            "vehicle.izz" => ve.izz.unwrap_or(ve.i),
            _ => ve.i,
        }
    }

    /// The case field (and its value as written) of a theory quantity. The
    /// dimensional derivatives are named by the coefficient they come from.
    fn theory_field(&self, q: tricyclic::Quantity) -> (&'static str, f64) {
        use tricyclic::Quantity as Q;
        let (ve, a, f, i) = (&self.vehicle, &self.aero, &self.flight, &self.initial);
        let flight = bridge::flight(self);
        let launch = |coef| self.launch_coefficient_field(&flight, coef);
        match q {
            Q::Ix => ("vehicle.ix", ve.ix),
            Q::I => ("vehicle.i", flight.airframe.transverse()),
            Q::MAlpha | Q::CmAlpha => launch(Coefficient::CmAlpha),
            Q::MQa | Q::CmQPlusAlphadot => launch(Coefficient::CmQPlusAlphadot),
            Q::MPb | Q::CmPbeta => launch(Coefficient::CmPbeta),
            Q::MDelta | Q::CmDelta => launch(Coefficient::CmDelta),
            Q::P => ("flight.spin_rad_s", f.spin_rad_s),
            Q::Delta => ("aero.delta_deg", a.delta_deg),
            Q::PhiDelta => ("aero.phi_delta_deg", a.phi_delta_deg),
            Q::DynamicPressure => match self.sixdof.dynamic_pressure {
                DynamicPressureMode::Constant => {
                    ("flight.dynamic_pressure", flight.launch_dynamic_pressure())
                }
                // rho(flight.altitude) V^2/2.
                DynamicPressureMode::Atmosphere => ("flight.altitude", f.altitude),
            },
            Q::Speed => ("flight.speed", f.speed),
            Q::ReferenceArea => ("vehicle.reference_area", ve.reference_area),
            Q::ReferenceLength => ("vehicle.reference_length", ve.reference_length),
            // The equivalent trim p^2 (-Ixz + i Ixy) of the products of inertia.
            Q::ExtraMomentRe => ("vehicle.ixz", ve.ixz),
            Q::ExtraMomentIm => ("vehicle.ixy", ve.ixy),
            Q::Alpha0 => ("initial.alpha_deg", i.alpha_deg),
            Q::Beta0 => ("initial.beta_deg", i.beta_deg),
            Q::Alpha0Dot => ("initial.alpha_dot_deg_s", i.alpha_dot_deg_s),
            Q::Beta0Dot => ("initial.beta_dot_deg_s", i.beta_dot_deg_s),
            Q::Gravity => ("flight.gravity", flight.path_turn().gravity_rad_s),
            Q::Lift => launch(Coefficient::CnAlpha),
            Q::ClP => launch(Coefficient::ClP),
            Q::ClDelta => launch(Coefficient::ClDelta),
            Q::FinCant => ("aero.fin_cant_deg", a.fin_cant_deg),
            Q::CAxial => launch(Coefficient::CAxial),
            Q::Mass => ("vehicle.mass", ve.mass.unwrap_or(f64::NAN)),
        }
    }

    /// A 6-DOF validation error as a case error naming the field.
    pub(crate) fn sixdof_error(&self, e: sixdof::SixdofError) -> CaseError {
        use sixdof::{Quantity as Q, SixdofError as E};
        let v = Validator;
        match e {
            E::InvalidInput { quantity, rule, .. } => {
                let (field, value) = self.sixdof_field(quantity);
                v.invalid(field, rule, value)
            }
            E::Derived {
                derived,
                rule,
                value,
            } => {
                let fields = derived.inputs.iter().map(|&q| self.sixdof_field(q).0);
                v.invalid(&named_inputs(derived.formula, fields), rule, value)
            }
            E::ForcesNeedMass { .. } => {
                let forces = [Coefficient::CnAlpha, Coefficient::CAxial];
                let in_deck = forces
                    .into_iter()
                    .map(DeckColumn::of)
                    .find(|&c| self.aero.deck.as_ref().is_some_and(|d| d.has(c)));
                let tabled = forces.into_iter().find(|&c| self.aero.column(c).is_some());
                match (in_deck, tabled) {
                    (Some(c), _) => v.invalid_text(
                        "vehicle.mass",
                        &format!(
                            "given (> 0) when the deck gives a force ({} is a force coefficient)",
                            super::deck::column_field(c)
                        ),
                        "nothing",
                    ),
                    (None, Some(c)) => v.invalid_text(
                        "vehicle.mass",
                        &format!("given (> 0) when {} is given", column_field(c)),
                        "nothing",
                    ),
                    (None, None) => v.invalid_text(
                        "vehicle.mass",
                        "given (> 0) when aero.cn_alpha or aero.c_axial is non-zero",
                        "nothing",
                    ),
                }
            }
            E::LaunchAltitude {
                launch_altitude, ..
            } => v.invalid(
                "flight.altitude",
                "within the ISA 1976 model's -1000 m to 20000 m",
                launch_altitude,
            ),
            E::TriangleInequality(_)
                if self.vehicle.ixy == 0.0
                    && self.vehicle.ixz == 0.0
                    && self.vehicle.iyz == 0.0 =>
            {
                // Without products the principal moments are ix, iyy, izz:
                // name the one that exceeds the sum of the other two.
                let j = bridge::inertia(self);
                let named = [
                    (Q::Ixx, j.ixx, j.iyy + j.izz),
                    (Q::Iyy, j.iyy, j.ixx + j.izz),
                    (Q::Izz, j.izz, j.ixx + j.iyy),
                ];
                let (q, _, others) = named
                    .into_iter()
                    .max_by(|a, b| (a.1 - a.2).total_cmp(&(b.1 - b.2)))
                    .unwrap_or(named[0]);
                // The moment that exceeds the others' sum, or the others,
                // too small: the case cannot say which is wrong, so the
                // message names the moment and the fields of the others.
                let (field, value) = self.sixdof_field(q);
                let others_fields: Vec<&str> = [Q::Ixx, Q::Iyy, Q::Izz]
                    .into_iter()
                    .filter(|&o| o != q)
                    .map(|o| self.sixdof_field(o))
                    .filter(|(f, _)| *f != field)
                    .map(|(f, _)| f)
                    .fold(Vec::new(), |mut acc, f| {
                        if !acc.contains(&f) {
                            acc.push(f);
                        }
                        acc
                    });
                let (second, second_value) = match others_fields.as_slice() {
                    [one] => (
                        one.to_string(),
                        Num(self.sixdof_field_value(one)).to_string(),
                    ),
                    _ => (
                        others_fields.join(" and "),
                        format!("a sum of {}", Num(others)),
                    ),
                };
                CaseError::Together {
                    fields: format!("{field} = {} and {second} = {second_value}", Num(value)),
                    rule: format!(
                        "each principal moment of inertia must be at most the sum of the other two (the triangle inequality of the inertia tensor), and {field} is more than {}",
                        Num(others)
                    ),
                }
            }
            E::NotPositiveDefinite(_) | E::TriangleInequality(_) | E::NearSingularInertia(_) => {
                CaseError::Sixdof {
                    context: "vehicle: the 6-DOF inertia tensor (ix, iyy, izz, ixy, ixz, iyz) is not physical",
                    reason: e,
                }
            }
            E::Run(_) => CaseError::Sixdof {
                context: "the 6-DOF run",
                reason: e,
            },
            E::DeckConflict { .. } => CaseError::Sixdof {
                context: "aero.deck",
                reason: e,
            },
        }
    }

    /// The case fields behind theory quantities, each once: a dimensional
    /// derivative's coefficient and flight condition (M_alpha = Cm_alpha
    /// q'S d, ...), the path turns' inputs (G from the gravity switch, the
    /// launch angle and the speed; L from the force coefficients, q', S,
    /// the mass and the speed), and q' in the atmosphere from the altitude
    /// and the speed; any other quantity its own field.
    fn theory_input_fields(&self, quantities: &[tricyclic::Quantity]) -> Vec<&'static str> {
        use tricyclic::Quantity as Q;
        let mut fields = Vec::new();
        let mut add = |f: &'static str| {
            if !fields.contains(&f) {
                fields.push(f);
            }
        };
        for &q in quantities {
            let behind =
                tricyclic::Coefficients::aero_inputs(q).unwrap_or(std::slice::from_ref(&q));
            for &b in behind {
                match b {
                    Q::Gravity => {
                        add("flight.gravity");
                        add("flight.flight_path_deg");
                        add("flight.speed");
                    }
                    // Without a mass L = 0: no input of it is at fault.
                    Q::Lift if self.vehicle.mass.is_none() => {}
                    Q::Lift => {
                        add(self.theory_field(Q::Lift).0);
                        add(self
                            .launch_coefficient_field(&bridge::flight(self), Coefficient::CAxial)
                            .0);
                        add(self.theory_field(Q::DynamicPressure).0);
                        add("vehicle.reference_area");
                        add("vehicle.mass");
                        add("flight.speed");
                    }
                    Q::DynamicPressure
                        if self.sixdof.dynamic_pressure == DynamicPressureMode::Atmosphere =>
                    {
                        add("flight.altitude");
                        add("flight.speed");
                    }
                    other => add(self.theory_field(other).0),
                }
            }
        }
        fields
    }

    /// A theory error as a case error: an input rule names its field; any
    /// other (double root, resonance) says the theory has no solution.
    pub(crate) fn theory_error(&self, e: tricyclic::TricyclicError) -> CaseError {
        use tricyclic::Quantity as Q;
        match e {
            tricyclic::TricyclicError::InvalidInput {
                quantity,
                rule,
                value,
            } => {
                // A quantity the theory derives from the case's fields is
                // named by its formula and those fields, with its own value.
                let formula = match quantity {
                    Q::MAlpha | Q::MQa | Q::MPb | Q::MDelta => Some(quantity.name()),
                    Q::DynamicPressure
                        if self.sixdof.dynamic_pressure == DynamicPressureMode::Atmosphere =>
                    {
                        Some("q' = rho(h) V^2/2")
                    }
                    Q::Gravity => Some("G = g cos(gamma)/V, the path turn by gravity"),
                    Q::Lift => {
                        Some("L = (Cn_alpha - C_axial) q'S/(m V), the path turn by the forces")
                    }
                    _ => None,
                };
                match formula {
                    Some(formula) => {
                        let fields = self.theory_input_fields(&[quantity]);
                        Validator.invalid(&named_inputs(formula, fields.into_iter()), rule, value)
                    }
                    None => {
                        let (field, value) = self.theory_field(quantity);
                        Validator.invalid(field, rule, value)
                    }
                }
            }
            tricyclic::TricyclicError::Derived {
                derived,
                rule,
                value,
            } => {
                let fields = self.theory_input_fields(&derived.inputs);
                Validator.invalid(
                    &named_inputs(derived.formula, fields.into_iter()),
                    rule,
                    value,
                )
            }
            tricyclic::TricyclicError::TableSegments { segments, max } => Validator.invalid_text(
                &named_inputs(
                    "the quasi-linear theory's segments over aero.alpha_table",
                    ["run.t_end_s", "run.dt_s", "theory.segments_per_output"].into_iter(),
                ),
                &format!(
                    "at most {max} (each averages the table at up to 4096 angles; give a \
                     coarser run.dt_s or --dt, or fewer theory.segments_per_output)"
                ),
                segments,
            ),
            other => CaseError::Theory { reason: other },
        }
    }
}

/// A derived quantity named by its formula and the fields it comes from,
/// each once: `M_alpha/I (from aero.cm_alpha, flight.dynamic_pressure, ...)`.
fn named_inputs<'a>(formula: &str, fields: impl Iterator<Item = &'a str>) -> String {
    let mut seen: Vec<&str> = Vec::new();
    for f in fields {
        if !seen.contains(&f) {
            seen.push(f);
        }
    }
    format!("{formula} (from {})", seen.join(", "))
}

/// Builds [`CaseError::Invalid`].
pub(crate) struct Validator;

impl Validator {
    /// `field must be rule, got value`, the value in its shortest form (in
    /// exponent form when extreme, never hundreds of digits).
    pub(crate) fn invalid(&self, field: &str, rule: &str, value: f64) -> CaseError {
        self.invalid_text(field, rule, Num(value))
    }

    /// `field must be rule, got value` for a value that is not a number.
    pub(crate) fn invalid_text(
        &self,
        field: &str,
        rule: &str,
        value: impl std::fmt::Display,
    ) -> CaseError {
        CaseError::Invalid {
            field: field.to_owned(),
            rule: rule.to_owned(),
            value: value.to_string(),
        }
    }

    pub(crate) fn positive(&self, field: &str, value: f64) -> Result<(), CaseError> {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(self.invalid(field, "> 0", value))
        }
    }
}
