//! The rules of a case. Each error names the dotted field and the rule
//! broken, e.g. `vehicle.ix must be finite and > 0, got -3.37`; the file is
//! added where the case is read (`cases/x.toml: line 7: vehicle.ix ...`).
//!
//! One rule, one place: the physical rules belong to the library that owns
//! the struct (the inertia tensor's positivity and triangle inequality, the
//! launch angles, the atmosphere's range and "aerodynamic forces need a
//! mass" to `sixdof`; the theory's own limits to `tricyclic`; the time grid
//! to `flight`, and the Mach table's own rules). This module checks only
//! what is the case file's own (its name, the choice between a given q' and
//! the atmosphere, a coefficient given as a scalar or as a Mach-table
//! column but not both, the `[check]` limits) and builds both models
//! through the [`bridge`]; [`crate::blame`] maps each library's typed
//! error to the case fields it came from.

use crate::blame::{Validator, column_field, scalar_field};
use crate::deck::{self, DeckSection};
use crate::{Case, CaseError, DynamicPressureMode, bridge};
use flight::{AlphaRule, DeckColumn, Num};
use flight::{Coefficient, MachColumn, MachRule, MachTableError};
use tricyclic::TimeGrid;

/// A number of values for a message: `1 value`, `2 values`.
fn count(n: f64) -> String {
    if n == 1.0 {
        "1 value".to_owned()
    } else {
        format!("{} values", Num(n))
    }
}

impl Case {
    /// Checks every field against its rule and builds both models: the
    /// 6-DOF's simulation (validated) and the theory's conditions, in the
    /// order the rules are checked (the case file's own rules first, then
    /// the 6-DOF's, then the theory's, then `[theory]`, `[check]` and the
    /// grid).
    pub(crate) fn build(&self) -> Result<crate::Built, CaseError> {
        let v = Validator;
        // At most 255 bytes: the name is a folder's name (DIR/<name>/).
        if self.name.is_empty()
            || self.name.len() > 255
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
            || self.name.starts_with('.')
        {
            return Err(v.invalid_text(
                "name",
                "1 to 255 letters, digits, '.', '_' and '-', not starting with '.'",
                format!("{:?}", self.name),
            ));
        }
        match (self.sixdof.dynamic_pressure, self.flight.dynamic_pressure) {
            (DynamicPressureMode::Constant, None) => {
                return Err(v.invalid_text(
                    "flight.dynamic_pressure",
                    "given (> 0) when sixdof.dynamic_pressure = \"constant\" (the default)",
                    "nothing",
                ));
            }
            (DynamicPressureMode::Atmosphere, Some(q)) => {
                return Err(v.invalid(
                    "flight.dynamic_pressure",
                    "omitted when sixdof.dynamic_pressure = \"atmosphere\" (it is rho(flight.altitude) V^2/2)",
                    q,
                ));
            }
            _ => {}
        }
        if !self.flight.altitude.is_finite() {
            return Err(v.invalid("flight.altitude", "finite", self.flight.altitude));
        }
        self.validate_mach_table()?;
        let simulation = bridge::simulation(self);
        let simulator = simulation.prepare().map_err(|e| self.sixdof_error(e))?;
        let theory = tricyclic::conditions::Conditions::new(bridge::flight(self))
            .map_err(|e| self.theory_error(e))?;
        let segments = self.theory.segments_per_output;
        if !(1..=1000).contains(&segments) {
            return Err(v.invalid(
                "theory.segments_per_output",
                "between 1 and 1000",
                f64::from(segments),
            ));
        }
        if let Some(check) = &self.check {
            v.positive("check.max_rel", check.max_rel)?;
            if let Some(agreement) = check.agreement_percent {
                v.positive("check.agreement_percent", agreement)?;
            }
            if let Some(limit) = check.max_rel_extended {
                v.positive("check.max_rel_extended", limit)?;
            }
            if let Some(limit) = check.max_abs_deg {
                v.positive("check.max_abs_deg", limit)?;
            }
            for (method, limits) in &check.methods {
                v.positive(&format!("check.methods.{method}.max_rel"), limits.max_rel)?;
                if let Some(limit) = limits.max_abs_deg {
                    v.positive(&format!("check.methods.{method}.max_abs_deg"), limit)?;
                }
            }
            if let Some(r) = &check.reference {
                if let Some(limit) = r.max_abs_deg {
                    v.positive("check.reference.max_abs_deg", limit)?;
                }
                if let Some(limit) = r.max_rel {
                    v.positive("check.reference.max_rel", limit)?;
                }
                if r.max_abs_deg.is_none() && r.max_rel.is_none() {
                    return Err(CaseError::Parse {
                        message: "check.reference: give max_abs_deg, max_rel or both".to_owned(),
                    });
                }
            }
        }
        let grid = self.grid_with(None, None)?;
        self.check_rk4_budget(&grid)?;
        Ok(crate::Built {
            simulation,
            simulator,
            theory,
            grid,
        })
    }

    /// Rk4 takes (points - 1) rk4_steps_per_output steps, all counted
    /// against `sixdof.max_steps`: a grid and settings that need more are
    /// refused here, before the run allocates its grid's buffer.
    fn check_rk4_budget(&self, grid: &TimeGrid) -> Result<(), CaseError> {
        let s = &self.sixdof;
        if s.method != sixdof::IntegrationMethod::Rk4 {
            return Ok(());
        }
        let needed = (grid.len() as u64 - 1) * u64::from(s.rk4_steps_per_output);
        if needed <= u64::from(s.max_steps) {
            return Ok(());
        }
        Err(CaseError::Together {
            fields: format!(
                "sixdof.rk4_steps_per_output = {} and sixdof.max_steps = {}",
                s.rk4_steps_per_output, s.max_steps
            ),
            rule: format!(
                "Rk4 takes rk4_steps_per_output steps in each of the {} output intervals of run.dt_s = {} over run.t_end_s = {}, {needed} in all, more than max_steps allows",
                grid.len() - 1,
                Num(self.run.dt_s),
                Num(self.run.t_end_s)
            ),
        })
    }

    /// The rules between `[aero.deck]` and the rest of the case
    /// (docs/model.md §11.3): a deck column replaces its coefficient's
    /// scalar and Mach-table column (and for `cm`, Cm_alpha3 and an alpha
    /// table), so giving both is an error naming both; the angle law does
    /// not shape a tabulated term; then the deck's own rules.
    fn validate_deck(&self, d: &DeckSection) -> Result<(), CaseError> {
        let a = &self.aero;
        for column in DeckColumn::ALL.into_iter().filter(|&c| d.has(c)) {
            let coef = column.coefficient();
            let field = deck::column_field(column);
            let given = match coef {
                Coefficient::CmAlpha => a.cm_alpha,
                _ => Some(a.scalar(coef)).filter(|&x| x != 0.0),
            };
            if let Some(value) = given {
                return Err(CaseError::Conflict {
                    first: scalar_field(coef).to_owned(),
                    second: field.to_owned(),
                    value: Num(value).to_string(),
                });
            }
            if a.column(coef).is_some() {
                return Err(CaseError::Parse {
                    message: format!(
                        "{} and {field}: give one (the deck gives the coefficient against Mach number and angle)",
                        column_field(coef)
                    ),
                });
            }
            if column == DeckColumn::Cm {
                if a.cm_alpha3 != 0.0 {
                    return Err(CaseError::Conflict {
                        first: "aero.cm_alpha3".to_owned(),
                        second: field.to_owned(),
                        value: Num(a.cm_alpha3).to_string(),
                    });
                }
                if a.alpha_table.is_some() {
                    return Err(CaseError::Parse {
                        message: "aero.alpha_table and aero.deck.cm: give one (both give the static moment against the angle)".to_owned(),
                    });
                }
            }
            if column.zero_at_zero() && self.sixdof.angle_law == sixdof::AngleLaw::Sine {
                return Err(CaseError::Together {
                    fields: format!("sixdof.angle_law = \"sine\" and {field}"),
                    rule: "the angle law shapes only the scalar static, Magnus and normal-force terms, and a deck column gives its term at every angle itself; use the default law, or put every such term in the deck".to_owned(),
                });
            }
        }
        d.deck().map(|_| ())
    }

    /// The rules between `[aero]` and `[aero.mach_table]` (docs/model.md
    /// §11.1): a coefficient is a scalar or a column, not both; `cm_alpha`
    /// is required unless tabled; the table's own rules (flight's), named
    /// by the field and element that breaks them.
    fn validate_mach_table(&self) -> Result<(), CaseError> {
        let v = Validator;
        let a = &self.aero;
        for coef in Coefficient::ALL {
            let given = match coef {
                Coefficient::CmAlpha => a.cm_alpha,
                _ => Some(a.scalar(coef)).filter(|&x| x != 0.0),
            };
            if let (Some(value), Some(_)) = (given, a.column(coef)) {
                return Err(CaseError::Conflict {
                    first: scalar_field(coef).to_owned(),
                    second: column_field(coef).to_owned(),
                    value: Num(value).to_string(),
                });
            }
        }
        if let Some(t) = &a.alpha_table {
            let conflict = |first: &str, value: f64| CaseError::Conflict {
                first: first.to_owned(),
                second: "aero.alpha_table".to_owned(),
                value: Num(value).to_string(),
            };
            if let Some(c) = a.cm_alpha {
                return Err(conflict("aero.cm_alpha", c));
            }
            if a.cm_alpha3 != 0.0 {
                return Err(conflict("aero.cm_alpha3", a.cm_alpha3));
            }
            if a.column(Coefficient::CmAlpha).is_some() {
                return Err(CaseError::Parse {
                    message: "aero.mach_table.cm_alpha and aero.alpha_table: give one (the alpha table gives the static moment)".to_owned(),
                });
            }
            flight::AlphaTable::new(t.alpha_deg.clone(), t.cm.clone()).map_err(|e| {
                let field = format!(
                    "aero.alpha_table.{}{}",
                    e.column.name(),
                    e.index.map_or(String::new(), |k| format!("[{k}]"))
                );
                match e.rule {
                    AlphaRule::Length => v.invalid_text(
                        &field,
                        &format!(
                            "as long as aero.alpha_table.alpha_deg ({} values)",
                            t.alpha_deg.len()
                        ),
                        count(e.value),
                    ),
                    AlphaRule::MinPoints => v.invalid_text(&field, e.rule.phrase(), count(e.value)),
                    AlphaRule::StartsAtZero
                    | AlphaRule::Increasing
                    | AlphaRule::AtMost90
                    | AlphaRule::Finite
                    | AlphaRule::ZeroAtZero => v.invalid(&field, e.rule.phrase(), e.value),
                }
            })?;
        } else if a.cm_alpha.is_none()
            && a.column(Coefficient::CmAlpha).is_none()
            && !a.deck.as_ref().is_some_and(|d| d.has(DeckColumn::Cm))
        {
            return Err(v.invalid_text(
                "aero.cm_alpha",
                "given (per rad), unless aero.mach_table has a cm_alpha column, aero.alpha_table gives Cm or aero.deck has a cm column",
                "nothing",
            ));
        }
        if let Some(d) = &a.deck {
            self.validate_deck(d)?;
        }
        let Some(t) = &a.mach_table else {
            return Ok(());
        };
        bridge::mach_table(self)
            .map(|_| ())
            .map_err(|e: MachTableError| {
                let field = match e.column {
                    MachColumn::Mach => "aero.mach_table.mach",
                    MachColumn::Coefficient(c) => column_field(c),
                };
                let field = match e.index {
                    Some(k) => format!("{field}[{k}]"),
                    None => field.to_owned(),
                };
                match e.rule {
                    MachRule::Length => v.invalid_text(
                        &field,
                        &format!("as long as aero.mach_table.mach ({} values)", t.mach.len()),
                        count(e.value),
                    ),
                    MachRule::MinPoints => v.invalid_text(&field, e.rule.phrase(), count(e.value)),
                    MachRule::MachRange
                    | MachRule::Increasing
                    | MachRule::Finite
                    | MachRule::Once => v.invalid(&field, e.rule.phrase(), e.value),
                }
            })
    }
}
