//! Range histories: what `identify` fits. A spark range measures, at each
//! station, the body axis's attitude and the position; a 6-DOF history or a
//! telemetry reduction gives aerodynamic angles. The header's names say
//! which (module docs of the parent):
//!
//! | columns | [`AngleForm`] | the angles |
//! |---|---|---|
//! | `alpha_deg`, `beta_deg` | `Aerodynamic` | the non-rolling aerodynamic angles, alpha = atan2(w_nr, u), beta = asin(v_nr / V) (docs/model.md §14) |
//! | `xi_alpha_deg`, `xi_beta_deg` | `Total` | the total-angle form xi_6: its size the total angle, its direction the transverse air velocity's in the non-rolling frame |
//! | `theta_deg`, `psi_deg` | `Body` | the body axis's pitch and yaw in the inertial axes (X downrange, Y right, Z down): with e the nose's unit vector, theta = asin(-e_Z), nose up positive, psi = atan2(e_Y, e_X), nose right positive |
//!
//! and the optional columns `x`, `y`, `z` are the position in the same
//! inertial axes from the launch point, in the case's length unit, or, as
//! `sixdof --csv` writes them, `x_ft`, `y_ft`, `z_ft` or `x_m`, `y_m`,
//! `z_m`, in the unit they name (converted to the case's). Every
//! cell may be empty (not measured at that station); a row with nothing
//! measured is skipped. A header with more than one pair of angle columns
//! (a `sixdof --csv` file has all three) must be told which one to read.

use super::{HistoryError, Table, Wanted};
use crate::Units;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};

/// Which angles a range history holds (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AngleForm {
    /// `alpha_deg`, `beta_deg`: the non-rolling aerodynamic angles.
    Aerodynamic,
    /// `xi_alpha_deg`, `xi_beta_deg`: the total-angle form xi_6.
    Total,
    /// `theta_deg`, `psi_deg`: the body axis's pitch and yaw in the
    /// inertial axes.
    Body,
}

impl AngleForm {
    /// Every form, in the order a header is searched.
    pub const ALL: [AngleForm; 3] = [AngleForm::Aerodynamic, AngleForm::Total, AngleForm::Body];

    /// Its two columns: the pitch-plane angle's, then the yaw-plane's.
    pub fn columns(self) -> [&'static str; 2] {
        match self {
            AngleForm::Aerodynamic => ["alpha_deg", "beta_deg"],
            AngleForm::Total => ["xi_alpha_deg", "xi_beta_deg"],
            AngleForm::Body => ["theta_deg", "psi_deg"],
        }
    }

    /// Its name in a fit file (`angles = "body"`).
    pub fn name(self) -> &'static str {
        match self {
            AngleForm::Aerodynamic => "aerodynamic",
            AngleForm::Total => "total",
            AngleForm::Body => "body",
        }
    }
}

impl fmt::Display for AngleForm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b] = self.columns();
        write!(f, "{} ({a}, {b})", self.name())
    }
}

/// The position columns, X, Y, Z, in the case's length unit.
pub const POSITION_COLUMNS: [&str; 3] = ["x", "y", "z"];

/// The position columns that name their unit, as `sixdof --csv` writes
/// them: in ft and in m.
pub const POSITION_COLUMNS_IN: [(Units, [&str; 3]); 2] = [
    (Units::FtSlugS, ["x_ft", "y_ft", "z_ft"]),
    (Units::MKgS, ["x_m", "y_m", "z_m"]),
];

/// One station of a range history.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeRecord {
    /// t (s).
    pub t_s: f64,
    /// The form's two angles (rad): alpha, xi_alpha or theta; then beta,
    /// xi_beta or psi. `None` where not measured.
    pub angles_rad: [Option<f64>; 2],
    /// X, Y, Z in the case's length unit. `None` where not measured.
    pub position: [Option<f64>; 3],
}

impl RangeRecord {
    /// How many values it holds.
    pub fn values(&self) -> usize {
        self.angles_rad.iter().flatten().count() + self.position.iter().flatten().count()
    }
}

/// A range history read from CSV (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct RangeHistory {
    /// The file.
    pub path: PathBuf,
    /// The angles it holds.
    pub form: AngleForm,
    /// Whether its header has position columns.
    pub has_positions: bool,
    /// The unit its position columns name (`x_ft`: ft-slug-s, `x_m`:
    /// m-kg-s), or `None` for `x`, `y`, `z` in the case's unit; see
    /// [`RangeHistory::in_units`].
    pub position_units: Option<Units>,
    /// The stations, in time order.
    pub records: Vec<RangeRecord>,
    /// Each station's line in the file.
    pub lines: Vec<u64>,
}

impl RangeHistory {
    /// Reads the range history in `path`; `form` chooses the angles when
    /// the header has more than one pair.
    pub fn read(path: &Path, form: Option<AngleForm>) -> Result<Self, HistoryError> {
        let text = crate::input::read_bytes(path, crate::input::HISTORY_MAX_BYTES, "a history")
            .map_err(|reason| HistoryError::Read {
                path: path.to_owned(),
                reason,
            })?;
        Self::parse(&text, path, form)
    }

    /// Parses range history text; `path` names it in errors.
    pub fn parse(text: &[u8], path: &Path, form: Option<AngleForm>) -> Result<Self, HistoryError> {
        // The header alone first, to find the form.
        let probe = Table::read(text, path, ("t_s", "a t_s column"), &[])?;
        let present: Vec<AngleForm> = AngleForm::ALL
            .into_iter()
            .filter(|f| f.columns().iter().all(|c| probe.has(c)))
            .collect();
        let form = match (form, present.as_slice()) {
            (Some(f), _) if present.contains(&f) => f,
            (Some(f), _) => {
                let [a, b] = f.columns();
                return Err(HistoryError::Form {
                    path: path.to_owned(),
                    line: probe.header_line,
                    reason: format!(
                        "the fit file says its angles are {}, but the header has no columns {a} and {b} (it has {})",
                        f.name(),
                        probe.header.join(", ")
                    ),
                });
            }
            (None, [f]) => *f,
            (None, []) => {
                return Err(HistoryError::Form {
                    path: path.to_owned(),
                    line: probe.header_line,
                    reason: format!(
                        "no pair of angle columns in the header (it has {}): a range history gives {}",
                        probe.header.join(", "),
                        AngleForm::ALL
                            .map(|f| f.columns().join(" and "))
                            .join(", or ")
                    ),
                });
            }
            (None, several) => {
                return Err(HistoryError::Form {
                    path: path.to_owned(),
                    line: probe.header_line,
                    reason: format!(
                        "the header has the angle columns of {}: say which the range measured with angles = {} in the fit file's [[flight]]",
                        several
                            .iter()
                            .map(ToString::to_string)
                            .collect::<Vec<_>>()
                            .join(" and "),
                        several
                            .iter()
                            .map(|f| format!("\"{}\"", f.name()))
                            .collect::<Vec<_>>()
                            .join(" or ")
                    ),
                });
            }
        };
        // Which names the positions go by: plain, or each with its unit
        // (never two kinds in one file).
        let kinds: Vec<(Option<Units>, [&'static str; 3])> =
            std::iter::once((None, POSITION_COLUMNS))
                .chain(POSITION_COLUMNS_IN.iter().map(|(u, c)| (Some(*u), *c)))
                .filter(|(_, names)| names.iter().any(|c| probe.has(c)))
                .collect();
        let (position_units, names) = match kinds.as_slice() {
            [] => (None, POSITION_COLUMNS),
            [one] => *one,
            _ => {
                return Err(HistoryError::Form {
                    path: path.to_owned(),
                    line: probe.header_line,
                    reason: format!(
                        "the header has position columns of two kinds ({}): give x, y, z in the case's unit, or x_ft, y_ft, z_ft, or x_m, y_m, z_m",
                        kinds
                            .iter()
                            .map(|(_, n)| n.join(", "))
                            .collect::<Vec<_>>()
                            .join("; ")
                    ),
                });
            }
        };
        let [a, b] = form.columns();
        let position = |name| Wanted {
            name,
            option: "a position column",
            required: false,
            limit: (1e12, "a position of at most 1e12 in size"),
        };
        let wanted = [
            Wanted::angle(a, "an angle column"),
            Wanted::angle(b, "an angle column"),
            position(names[0]),
            position(names[1]),
            position(names[2]),
        ];
        let table = Table::read(text, path, ("t_s", "a t_s column"), &wanted)?;
        let has_positions = names.iter().any(|c| table.has(c));
        let mut records = Vec::new();
        let mut lines = Vec::new();
        for row in &table.rows {
            let v = &row.values;
            let record = RangeRecord {
                t_s: row.t_s,
                angles_rad: [v[0].map(f64::to_radians), v[1].map(f64::to_radians)],
                position: [v[2], v[3], v[4]],
            };
            if record.values() > 0 {
                records.push(record);
                lines.push(row.line);
            }
        }
        if records.is_empty() {
            return Err(HistoryError::Window {
                path: path.to_owned(),
                reason: format!(
                    "no row with a measured value in columns {a}, {b}, {}",
                    names.join(", ")
                ),
            });
        }
        Ok(Self {
            path: path.to_owned(),
            form,
            has_positions,
            position_units,
            records,
            lines,
        })
    }

    /// The history with its positions in `units`' length unit (the case's):
    /// columns that name ft or m converted, plain ones taken as they are.
    pub fn in_units(mut self, units: Units) -> Self {
        if let Some(from) = self.position_units.filter(|u| *u != units) {
            let factor = from.metres_per_length() / units.metres_per_length();
            for r in &mut self.records {
                for x in r.position.iter_mut().flatten() {
                    *x *= factor;
                }
            }
            self.position_units = Some(units);
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str, form: Option<AngleForm>) -> Result<RangeHistory, HistoryError> {
        RangeHistory::parse(text.as_bytes(), Path::new("r.csv"), form)
    }

    #[test]
    fn positions_that_name_their_unit_are_converted_to_the_cases() {
        // 1 ft = 0.3048 m exactly.
        let h = parse(
            "t_s,theta_deg,psi_deg,x_ft,y_ft,z_ft\n0.1,1,2,1000,10,-1\n",
            None,
        )
        .unwrap();
        assert_eq!(h.position_units, Some(Units::FtSlugS));
        let si = h.clone().in_units(Units::MKgS);
        assert_eq!(
            si.records[0].position,
            [Some(304.8), Some(3.048), Some(-0.3048)]
        );
        assert_eq!(h.clone().in_units(Units::FtSlugS), h);
        let plain = parse("t_s,theta_deg,psi_deg,x\n0.1,1,2,5\n", None).unwrap();
        assert_eq!(plain.position_units, None);
        assert_eq!(plain.clone().in_units(Units::MKgS), plain);
        let e = parse("t_s,theta_deg,psi_deg,x,x_m\n0.1,1,2,5,5\n", None).unwrap_err();
        assert!(
            e.to_string()
                .contains("position columns of two kinds (x, y, z; x_m, y_m, z_m)"),
            "{e}"
        );
    }

    #[test]
    fn the_header_says_which_angles_and_positions_are_optional() {
        let h = parse(
            "t_s,theta_deg,psi_deg,x,z\n0.1,2,1,10,\n0.2,,,20,-1\n0.3,,,,\n",
            None,
        )
        .unwrap();
        assert_eq!(h.form, AngleForm::Body);
        assert!(h.has_positions);
        assert_eq!(h.records.len(), 2);
        assert_eq!(h.lines, vec![2, 3]);
        assert_eq!(h.records[0].position, [Some(10.0), None, None]);
        assert_eq!(h.records[1].angles_rad, [None, None]);
        assert_eq!(h.records[1].position, [Some(20.0), None, Some(-1.0)]);
        assert!((h.records[0].angles_rad[0].unwrap() - 2f64.to_radians()).abs() < 1e-15);
        let h = parse("t_s,xi_alpha_deg,xi_beta_deg\n0,1,2\n", None).unwrap();
        assert_eq!(h.form, AngleForm::Total);
        assert!(!h.has_positions);
    }

    #[test]
    fn several_pairs_need_the_fit_file_to_choose_and_none_is_an_error() {
        let text = "t_s,alpha_deg,beta_deg,theta_deg,psi_deg\n0,1,2,3,4\n";
        let e = parse(text, None).unwrap_err().to_string();
        assert!(e.starts_with("r.csv:1:"), "{e}");
        assert!(e.contains("angles = \"aerodynamic\" or \"body\""), "{e}");
        let h = parse(text, Some(AngleForm::Body)).unwrap();
        assert_eq!(h.records[0].angles_rad[0], Some(3f64.to_radians()));
        let e = parse(text, Some(AngleForm::Total)).unwrap_err().to_string();
        assert!(e.contains("no columns xi_alpha_deg and xi_beta_deg"), "{e}");
        let e = parse("t_s,theta_deg,x\n0,1,2\n", None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("no pair of angle columns"), "{e}");
        assert!(e.contains("theta_deg and psi_deg"), "{e}");
    }

    #[test]
    fn a_bad_position_cell_names_its_line_and_column() {
        let e = parse("t_s,alpha_deg,beta_deg,y\n0,1,1,2\n0.1,1,1,abc\n", None)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("r.csv:3: column y: a number"), "{e}");
    }
}
