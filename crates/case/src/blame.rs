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

use crate::bridge;
use crate::{Case, CaseError, DynamicPressureMode};
use flight::check::Derived;
use flight::{Coefficient, DeckColumn, InputError, Num, Quantity};
use std::sync::OnceLock;
use tricyclic::conditions::Flight;

/// Which model read a quantity: the 6-DOF reads the fields as written, the
/// theory a tabled coefficient at the launch Mach number and q' at launch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Reader {
    /// The 6-DOF.
    Sixdof,
    /// The tricyclic theory.
    Theory,
}

/// `prefix` followed by each coefficient's name, built once: the case
/// fields of the coefficients in one table.
fn coefficient_fields(
    cell: &'static OnceLock<[String; Coefficient::NAMES.len()]>,
    prefix: &str,
    coef: Coefficient,
) -> &'static str {
    &cell.get_or_init(|| Coefficient::NAMES.map(|name| format!("{prefix}{name}")))[coef.index()]
}

/// The `[aero]` field of a tabled coefficient's scalar, `aero.cm_alpha`.
pub(super) fn scalar_field(coef: Coefficient) -> &'static str {
    static FIELDS: OnceLock<[String; Coefficient::NAMES.len()]> = OnceLock::new();
    coefficient_fields(&FIELDS, "aero.", coef)
}

/// The `[aero.mach_table]` field of a coefficient's column,
/// `aero.mach_table.cm_alpha`.
pub(super) fn column_field(coef: Coefficient) -> &'static str {
    static FIELDS: OnceLock<[String; Coefficient::NAMES.len()]> = OnceLock::new();
    coefficient_fields(&FIELDS, "aero.mach_table.", coef)
}

impl Case {
    /// The field of a tabled coefficient with its value: the column (its
    /// largest size) when tabled, else the scalar.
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
            return (d.field_of(column), d.max_abs(column));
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
        let deck = self
            .aero
            .deck
            .as_ref()
            .filter(|d| d.has(DeckColumn::of(coef)));
        let field = if let Some(d) = deck {
            d.field_of(DeckColumn::of(coef))
        } else if coef == Coefficient::CmAlpha && self.aero.alpha_table.is_some() {
            "aero.alpha_table.cm"
        } else if self.aero.column(coef).is_some() {
            column_field(coef)
        } else {
            scalar_field(coef)
        };
        (field, flight.coefficient(coef))
    }

    /// The case field of a quantity, with the value `reader` reads: as
    /// written for the 6-DOF; for the theory a tabled coefficient (and the
    /// dimensional derivative made of it) at the launch Mach number, and q'
    /// at launch (in the atmosphere, the altitude it comes from).
    fn field(&self, q: Quantity, reader: Reader) -> (&'static str, f64) {
        use Quantity as Q;
        let (ve, a, f, i, s) = (
            &self.vehicle,
            &self.aero,
            &self.flight,
            &self.initial,
            &self.sixdof,
        );
        let launch = |coef| self.launch_coefficient_field(&bridge::flight(self), coef);
        match q {
            Q::Mass => ("vehicle.mass", ve.mass.unwrap_or(f64::NAN)),
            Q::Ix => ("vehicle.ix", ve.ix),
            Q::I => ("vehicle.i", bridge::flight(self).airframe.transverse()),
            Q::Iyy => ve.iyy.map_or(("vehicle.i", ve.i), |x| ("vehicle.iyy", x)),
            Q::Izz => ve.izz.map_or(("vehicle.i", ve.i), |x| ("vehicle.izz", x)),
            Q::Ixy => ("vehicle.ixy", ve.ixy),
            Q::Ixz => ("vehicle.ixz", ve.ixz),
            Q::Iyz => ("vehicle.iyz", ve.iyz),
            Q::ReferenceArea => ("vehicle.reference_area", ve.reference_area),
            Q::ReferenceLength => ("vehicle.reference_length", ve.reference_length),
            Q::DynamicPressure => match (reader, s.dynamic_pressure) {
                (Reader::Sixdof, _) => (
                    "flight.dynamic_pressure",
                    f.dynamic_pressure.unwrap_or(f64::NAN),
                ),
                (Reader::Theory, DynamicPressureMode::Constant) => (
                    "flight.dynamic_pressure",
                    bridge::flight(self).launch_dynamic_pressure(),
                ),
                // rho(flight.altitude) V^2/2.
                (Reader::Theory, DynamicPressureMode::Atmosphere) => {
                    ("flight.altitude", f.altitude)
                }
            },
            Q::Speed | Q::InitialSpeed => ("flight.speed", f.speed),
            Q::LaunchAltitude => ("flight.altitude", f.altitude),
            Q::Spin => ("flight.spin_rad_s", f.spin_rad_s),
            Q::Coefficient(coef) => match reader {
                Reader::Sixdof => self.coefficient_field(coef),
                Reader::Theory => launch(coef),
            },
            Q::CmAlpha3 => ("aero.cm_alpha3", a.cm_alpha3),
            Q::MAlpha => launch(Coefficient::CmAlpha),
            Q::MQa => launch(Coefficient::CmQPlusAlphadot),
            Q::MPb => launch(Coefficient::CmPbeta),
            Q::MDelta => launch(Coefficient::CmDelta),
            Q::Delta => ("aero.delta_deg", a.delta_deg),
            Q::PhiDelta => ("aero.phi_delta_deg", a.phi_delta_deg),
            Q::FinCant => ("aero.fin_cant_deg", a.fin_cant_deg),
            // The equivalent trim p^2 (-Ixz + i Ixy) of the products of inertia.
            Q::ExtraMomentRe => ("vehicle.ixz", ve.ixz),
            Q::ExtraMomentIm => ("vehicle.ixy", ve.ixy),
            Q::FlightPathAngle => ("flight.flight_path_deg", f.flight_path_deg),
            Q::Alpha0 => ("initial.alpha_deg", i.alpha_deg),
            Q::Beta0 => ("initial.beta_deg", i.beta_deg),
            Q::Alpha0Dot => ("initial.alpha_dot_deg_s", i.alpha_dot_deg_s),
            Q::Beta0Dot => ("initial.beta_dot_deg_s", i.beta_dot_deg_s),
            Q::Gravity => (
                "flight.gravity",
                bridge::flight(self).path_turn().gravity_rad_s,
            ),
            Q::Lift => launch(Coefficient::CnAlpha),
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

    /// An input error of either model as a case error naming the fields.
    /// The 6-DOF's derived quantity is named by its formula and the fields
    /// of its inputs; the theory's names the fields behind each input
    /// ([`Case::theory_input_fields`]), and a dimensional derivative, a path
    /// turn or q' in the atmosphere, which the theory forms from several
    /// fields, is named by its formula and those fields.
    pub(crate) fn input_error(&self, e: InputError, reader: Reader) -> CaseError {
        use Quantity as Q;
        match (e, reader) {
            (
                InputError::Invalid {
                    quantity,
                    rule,
                    value,
                },
                Reader::Theory,
            ) => {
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
                        let (field, value) = self.field(quantity, Reader::Theory);
                        Validator.invalid(field, rule, value)
                    }
                }
            }
            (InputError::Invalid { quantity, rule, .. }, Reader::Sixdof) => {
                let (field, value) = self.field(quantity, Reader::Sixdof);
                Validator.invalid(field, rule, value)
            }
            (
                InputError::Derived {
                    derived,
                    rule,
                    value,
                },
                reader,
            ) => Validator.invalid(&self.derived_fields(&derived, reader), rule, value),
        }
    }

    /// A derived quantity named by its formula and the fields it comes from.
    fn derived_fields(&self, derived: &Derived<Quantity>, reader: Reader) -> String {
        match reader {
            Reader::Sixdof => {
                let fields = derived.inputs.iter().map(|&q| self.field(q, reader).0);
                named_inputs(derived.formula, fields)
            }
            Reader::Theory => {
                let fields = self.theory_input_fields(&derived.inputs);
                named_inputs(derived.formula, fields.into_iter())
            }
        }
    }

    /// A 6-DOF validation error as a case error naming the field.
    pub(crate) fn sixdof_error(&self, e: sixdof::SixdofError) -> CaseError {
        use Quantity as Q;
        use sixdof::SixdofError as E;
        let v = Validator;
        match e {
            E::Input(e) => self.input_error(e, Reader::Sixdof),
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
                            crate::deck::column_field(c)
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
                match self.units {
                    crate::Units::FtSlugS => "within the ISA 1976 model's -3281 ft to 65617 ft",
                    crate::Units::MKgS => "within the ISA 1976 model's -1000 m to 20000 m",
                },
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
                    (Q::Ix, j.ixx, j.iyy + j.izz),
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
                let (field, value) = self.field(q, Reader::Sixdof);
                let others_fields: Vec<&str> = [Q::Ix, Q::Iyy, Q::Izz]
                    .into_iter()
                    .filter(|&o| o != q)
                    .map(|o| self.field(o, Reader::Sixdof))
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
    fn theory_input_fields(&self, quantities: &[Quantity]) -> Vec<&'static str> {
        use Quantity as Q;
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
                        add(self.field(Q::Lift, Reader::Theory).0);
                        add(self
                            .launch_coefficient_field(&bridge::flight(self), Coefficient::CAxial)
                            .0);
                        add(self.field(Q::DynamicPressure, Reader::Theory).0);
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
                    other => add(self.field(other, Reader::Theory).0),
                }
            }
        }
        fields
    }

    /// A theory error as a case error: an input rule names its field; any
    /// other (double root, resonance) says the theory has no solution.
    pub fn theory_error(&self, e: tricyclic::TricyclicError) -> CaseError {
        match e {
            tricyclic::TricyclicError::Input(e) => self.input_error(e, Reader::Theory),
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
