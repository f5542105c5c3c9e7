//! A sweep axis's case path in words, with its unit, for the figures' axes:
//! `initial.alpha_deg` is "initial angle of attack (deg)", `aero.cm_alpha3`
//! "cubic static-moment coefficient Cm_alpha3 (per rad^3)".
//!
//! Every numeric field of a case file has its words here (the schema's
//! tables, the deck's scale factors and added terms, the Mach and alpha
//! tables' values); any other path is turned into words with the unit its
//! suffix says (`_deg` deg, `_rad_s` rad/s, `_s` s, `_m` m, `_kg` kg, ...),
//! never shown as a bare dotted path. Quantities in the case's own unit
//! system (lengths, masses, speeds) take its units' names. An axis with
//! `per = "omega1"` is drawn over the base case's nutation frequency
//! ([`XAxis`]).

use super::BaseFacts;
use super::spec::{AxisSpec, Per};
use super::table::Table;
use crate::plot::ticks::significant;
use case::Units;

/// A numeric axis as the figures draw it: its column, its label in words
/// and what its values are divided by.
pub(super) struct XAxis {
    pub(super) col: usize,
    pub(super) label: String,
    /// The axis's values are drawn divided by it (1, or w1 for `per`).
    pub(super) divisor: f64,
    /// Whether 1 on the drawn axis is roll resonance (a spin over w1).
    pub(super) resonance: bool,
}

impl XAxis {
    /// Column `col` of `table`, an axis of `specs`, over the base case of
    /// `facts`.
    pub(super) fn of(table: &Table, col: usize, specs: &[AxisSpec], facts: &BaseFacts) -> Self {
        let path = table.header[col].as_str();
        let per = specs.iter().find(|a| a.path == path).and_then(|a| a.per);
        let words = axis_label(path, facts.units);
        match per {
            None => Self {
                col,
                label: words,
                divisor: 1.0,
                resonance: false,
            },
            Some(Per::Omega1) => {
                let w1 = facts.omega1_rad_s;
                let spin = path == "flight.spin_rad_s";
                let over = if spin {
                    "spin over the nutation frequency, p/ω1".to_owned()
                } else {
                    format!("{} over the nutation frequency ω1", words)
                };
                Self {
                    col,
                    label: format!("{over} (ω1 = {} rad/s)", significant(w1, 3)),
                    divisor: w1,
                    resonance: spin,
                }
            }
        }
    }

    /// The axis's value in `row`, as drawn.
    pub(super) fn value(&self, table: &Table, row: &[String]) -> Option<f64> {
        table.num(row, self.col).map(|v| v / self.divisor)
    }
}

/// The names of the case's units of length, mass, speed, area, moment of
/// inertia and pressure.
struct UnitNames {
    length: &'static str,
    mass: &'static str,
    speed: &'static str,
    area: &'static str,
    inertia: &'static str,
    pressure: &'static str,
}

fn unit_names(units: Units) -> UnitNames {
    match units {
        Units::FtSlugS => UnitNames {
            length: "ft",
            mass: "slug",
            speed: "ft/s",
            area: "ft^2",
            inertia: "slug ft^2",
            pressure: "lbf/ft^2",
        },
        Units::MKgS => UnitNames {
            length: "m",
            mass: "kg",
            speed: "m/s",
            area: "m^2",
            inertia: "kg m^2",
            pressure: "Pa",
        },
    }
}

/// The axis label of the case field `path` in `units`: its words, and its
/// unit in brackets when it has one.
pub(crate) fn axis_label(path: &str, units: Units) -> String {
    let (words, unit) = describe(path, units);
    match unit {
        Some(unit) => format!("{words} ({unit})"),
        None => words,
    }
}

/// The words and unit of the case field `path`.
fn describe(path: &str, units: Units) -> (String, Option<String>) {
    let u = unit_names(units);
    if let Some(found) = field(path, &u) {
        return (found.0.to_owned(), found.1.map(str::to_owned));
    }
    if let Some(found) = table_value(path) {
        return found;
    }
    fallback(path)
}

/// A field of the schema's tables: its words and unit.
fn field(path: &str, u: &UnitNames) -> Option<(&'static str, Option<&'static str>)> {
    Some(match path {
        "vehicle.ix" => ("roll moment of inertia Ix", Some(u.inertia)),
        "vehicle.i" => ("transverse moment of inertia I", Some(u.inertia)),
        "vehicle.iyy" => ("pitch moment of inertia Iyy", Some(u.inertia)),
        "vehicle.izz" => ("yaw moment of inertia Izz", Some(u.inertia)),
        "vehicle.ixy" => ("product of inertia Ixy", Some(u.inertia)),
        "vehicle.ixz" => ("product of inertia Ixz", Some(u.inertia)),
        "vehicle.iyz" => ("product of inertia Iyz", Some(u.inertia)),
        "vehicle.reference_area" => ("reference area S", Some(u.area)),
        "vehicle.reference_length" => ("reference length d", Some(u.length)),
        "vehicle.mass" => ("mass", Some(u.mass)),
        "flight.dynamic_pressure" => ("dynamic pressure q'", Some(u.pressure)),
        "flight.speed" => ("speed V", Some(u.speed)),
        "flight.altitude" => ("launch altitude", Some(u.length)),
        "flight.spin_rad_s" => ("spin", Some("rad/s")),
        "flight.flight_path_deg" => ("flight-path angle", Some("deg")),
        "flight.gravity" => ("gravity", None),
        "initial.alpha_deg" => ("initial angle of attack", Some("deg")),
        "initial.beta_deg" => ("initial sideslip", Some("deg")),
        "initial.alpha_dot_deg_s" => ("initial rate of the angle of attack", Some("deg/s")),
        "initial.beta_dot_deg_s" => ("initial rate of sideslip", Some("deg/s")),
        "run.t_end_s" => ("end of the run", Some("s")),
        "run.dt_s" => ("output step", Some("s")),
        "sixdof.rtol" => ("6-DOF relative tolerance", None),
        "sixdof.atol" => ("6-DOF absolute tolerance", None),
        "sixdof.max_steps" => ("6-DOF step limit", None),
        "sixdof.rk4_steps_per_output" => ("RK4 steps per output interval", None),
        "sixdof.angle_law" => ("6-DOF static-moment angle law", None),
        "sixdof.method" => ("6-DOF integrator", None),
        "sixdof.dynamic_pressure" => ("6-DOF dynamic pressure", None),
        "sixdof.frame" => ("6-DOF frame", None),
        "theory.segments_per_output" => ("theory segments per output interval", None),
        "aero.delta_deg" => ("asymmetry angle delta", Some("deg")),
        "aero.phi_delta_deg" => ("roll orientation of the asymmetry", Some("deg")),
        "aero.cm_alpha3" => (
            "cubic static-moment coefficient Cm_alpha3",
            Some("per rad^3"),
        ),
        "aero.fin_cant_deg" => ("fin cant", Some("deg")),
        "check.agreement_percent" => ("agreement", Some("%")),
        _ => {
            let name = path.strip_prefix("aero.")?;
            return coefficient(name);
        }
    })
}

/// An aerodynamic coefficient of `[aero]`, a Mach table or a deck column:
/// its words and unit.
fn coefficient(name: &str) -> Option<(&'static str, Option<&'static str>)> {
    Some(match name {
        "cm_alpha" => ("static-moment coefficient Cm_alpha", Some("per rad")),
        "cm_q_plus_alphadot" => ("pitch-damping coefficient Cm_q + Cm_alphadot", None),
        "cm_pbeta" => ("Magnus-moment coefficient Cm_pbeta", Some("per rad")),
        "cm_delta" => ("asymmetry-moment coefficient Cm_delta", Some("per rad")),
        "cn_alpha" => ("normal-force coefficient Cn_alpha", Some("per rad")),
        "c_axial" => ("axial force coefficient C_A", None),
        "cl_p" => ("roll-damping coefficient Cl_p", None),
        "cl_delta" => ("fin-cant roll-moment coefficient Cl_delta", Some("per rad")),
        "cm" => ("static-moment coefficient Cm", None),
        "cn" => ("normal-force coefficient Cn", None),
        "cm_magnus" => ("Magnus-moment coefficient Cm_magnus", None),
        _ => return None,
    })
}

/// `name[k]`: the name and the index, when `name` ends in one.
fn indexed(name: &str) -> Option<(&str, usize)> {
    let (base, rest) = name.split_once('[')?;
    let k = rest.strip_suffix(']')?.parse().ok()?;
    Some((base, k))
}

/// The words of a coefficient column `name`, or the name itself.
fn column_words(name: &str) -> String {
    coefficient(name).map_or_else(|| name.replace('_', " "), |(w, _)| w.to_owned())
}

/// A value of a table in `[aero]`: the deck's scale factors and added
/// terms, the Mach table's and the alpha table's values.
fn table_value(path: &str) -> Option<(String, Option<String>)> {
    let rest = path.strip_prefix("aero.")?;
    if let Some(column) = rest.strip_prefix("deck.scale.") {
        return Some((
            format!("deck scale factor of {}", column_words(column)),
            None,
        ));
    }
    if let Some(term) = rest.strip_prefix("deck.add.") {
        let (column, k) = indexed(term)?;
        // Odd powers for the static, normal-force and Magnus columns, even
        // ones for the others (docs/reference/case-file.md, the deck).
        let odd = matches!(column, "cm" | "cn" | "cm_magnus");
        let power = if odd { 2 * k + 1 } else { 2 * k };
        let unit = (power > 0).then(|| format!("per rad^{power}"));
        let words = format!("alpha_t^{power} term added to {}", column_words(column));
        return Some((words, unit));
    }
    if let Some(entry) = rest.strip_prefix("mach_table.") {
        let (column, k) = indexed(entry)?;
        let words = if column == "mach" {
            format!("Mach table: Mach number {}", k + 1)
        } else {
            format!(
                "{} at the Mach table's number {}",
                column_words(column),
                k + 1
            )
        };
        return Some((words, None));
    }
    if let Some(entry) = rest.strip_prefix("alpha_table.") {
        let (column, k) = indexed(entry)?;
        let (words, unit) = if column == "alpha_deg" {
            (
                format!("alpha table: angle {}", k + 1),
                Some("deg".to_owned()),
            )
        } else {
            (format!("alpha table: Cm at angle {}", k + 1), None)
        };
        return Some((words, unit));
    }
    None
}

/// The unit suffixes a field's name may end in, longest first, and their
/// units.
const SUFFIXES: [(&str, &str); 12] = [
    ("_deg_s", "deg/s"),
    ("_rad_s", "rad/s"),
    ("_percent", "%"),
    ("_deg", "deg"),
    ("_rad", "rad"),
    ("_hz", "Hz"),
    ("_kg", "kg"),
    ("_ft", "ft"),
    ("_ms", "ms"),
    ("_s", "s"),
    ("_m", "m"),
    ("_n", "N"),
];

/// Any other path in words: its parts with spaces for the dots and
/// underscores, the unit its suffix says in brackets.
fn fallback(path: &str) -> (String, Option<String>) {
    let (stem, unit) = SUFFIXES
        .iter()
        .find_map(|(suffix, unit)| {
            path.strip_suffix(suffix)
                .filter(|s| !s.is_empty() && !s.ends_with('.'))
                .map(|s| (s, Some((*unit).to_owned())))
        })
        .unwrap_or((path, None));
    let words = stem.replace(['.', '_'], " ");
    (words.split_whitespace().collect::<Vec<_>>().join(" "), unit)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn label(path: &str) -> String {
        axis_label(path, Units::FtSlugS)
    }

    #[test]
    fn the_bundled_sweeps_axes_read_as_words() {
        let cases = [
            ("initial.alpha_deg", "initial angle of attack (deg)"),
            ("flight.spin_rad_s", "spin (rad/s)"),
            (
                "aero.cm_alpha3",
                "cubic static-moment coefficient Cm_alpha3 (per rad^3)",
            ),
            ("aero.c_axial", "axial force coefficient C_A"),
            ("flight.flight_path_deg", "flight-path angle (deg)"),
            ("aero.cl_p", "roll-damping coefficient Cl_p"),
            ("sixdof.angle_law", "6-DOF static-moment angle law"),
            ("vehicle.mass", "mass (slug)"),
        ];
        for (path, words) in cases {
            assert_eq!(label(path), words, "{path}");
        }
        assert_eq!(axis_label("vehicle.mass", Units::MKgS), "mass (kg)");
    }

    #[test]
    fn table_values_and_unknown_paths_read_as_words_with_their_units() {
        assert_eq!(
            label("aero.deck.add.cm_magnus[1]"),
            "alpha_t^3 term added to Magnus-moment coefficient Cm_magnus (per rad^3)"
        );
        assert_eq!(
            label("aero.deck.scale.cm"),
            "deck scale factor of static-moment coefficient Cm"
        );
        assert_eq!(
            label("aero.mach_table.cm_alpha[0]"),
            "static-moment coefficient Cm_alpha at the Mach table's number 1"
        );
        assert_eq!(label("flight.new_thing_deg"), "flight new thing (deg)");
        assert_eq!(label("flight.burn_s"), "flight burn (s)");
        assert_eq!(label("vehicle.length_m"), "vehicle length (m)");
        assert_eq!(label("vehicle.payload_kg"), "vehicle payload (kg)");
        assert_eq!(label("a.b_rad_s"), "a b (rad/s)");
        assert_eq!(label("odd"), "odd");
        for path in [
            "x.y",
            "aero.deck.add.cm[x]",
            "aero.mach_table.q",
            "_s",
            "a._s",
        ] {
            assert!(!label(path).contains('.'), "{path}: {}", label(path));
        }
    }

    /// Every numeric field of the case schema has words of its own, not
    /// the fallback's.
    #[test]
    fn every_numeric_case_field_has_its_words() {
        let fields = [
            "vehicle.ix",
            "vehicle.i",
            "vehicle.reference_area",
            "vehicle.reference_length",
            "vehicle.mass",
            "vehicle.iyy",
            "vehicle.izz",
            "vehicle.ixy",
            "vehicle.ixz",
            "vehicle.iyz",
            "aero.cm_alpha",
            "aero.cm_q_plus_alphadot",
            "aero.cm_pbeta",
            "aero.cm_delta",
            "aero.delta_deg",
            "aero.phi_delta_deg",
            "aero.cm_alpha3",
            "aero.cl_p",
            "aero.cl_delta",
            "aero.fin_cant_deg",
            "aero.cn_alpha",
            "aero.c_axial",
            "flight.dynamic_pressure",
            "flight.speed",
            "flight.spin_rad_s",
            "flight.flight_path_deg",
            "flight.altitude",
            "initial.alpha_deg",
            "initial.beta_deg",
            "initial.alpha_dot_deg_s",
            "initial.beta_dot_deg_s",
            "run.t_end_s",
            "run.dt_s",
            "sixdof.rtol",
            "sixdof.atol",
            "sixdof.max_steps",
            "sixdof.rk4_steps_per_output",
            "theory.segments_per_output",
        ];
        for path in fields {
            let u = unit_names(Units::MKgS);
            assert!(field(path, &u).is_some(), "{path} has no words");
        }
    }
}
