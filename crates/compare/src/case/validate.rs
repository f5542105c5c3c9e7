//! The rules of every case field. Each error names the file, the dotted
//! field and the rule broken, e.g.
//! `cases/x.toml: vehicle.ix must be > 0, got -3.37`.

use super::{Case, CaseError, DynamicPressureMode, bridge};
use std::fmt;
use std::path::Path;

impl Case {
    /// Checks every field against its rule.
    pub fn validate(&self, path: &Path) -> Result<(), CaseError> {
        let v = Validator::new(path);
        if self.name.is_empty()
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
            || self.name.starts_with('.')
        {
            return Err(v.invalid(
                "name",
                "non-empty, of letters, digits, '.', '_' and '-', not starting with '.'",
                format!("{:?}", self.name),
            ));
        }
        let ve = &self.vehicle;
        v.positive("vehicle.ix", ve.ix)?;
        v.positive("vehicle.i", ve.i)?;
        if ve.ix > 2.0 * ve.i {
            return Err(v.invalid(
                "vehicle.ix",
                &format!(
                    "<= 2 * vehicle.i = {} (triangle inequality of the inertia tensor)",
                    2.0 * ve.i
                ),
                ve.ix,
            ));
        }
        v.positive("vehicle.reference_area", ve.reference_area)?;
        v.positive("vehicle.reference_length", ve.reference_length)?;
        if let Some(mass) = ve.mass {
            v.positive("vehicle.mass", mass)?;
        }
        if let Some(iyy) = ve.iyy {
            v.positive("vehicle.iyy", iyy)?;
        }
        if let Some(izz) = ve.izz {
            v.positive("vehicle.izz", izz)?;
        }
        v.finite("vehicle.ixy", ve.ixy)?;
        v.finite("vehicle.ixz", ve.ixz)?;
        v.finite("vehicle.iyz", ve.iyz)?;
        bridge::inertia(self).validate().map_err(|source| CaseError::Sixdof {
            path: path.to_owned(),
            context: "vehicle: the 6-DOF inertia tensor (ix, iyy, izz, ixy, ixz, iyz) is not physical",
            source,
        })?;
        let a = &self.aero;
        v.finite("aero.cm_alpha", a.cm_alpha)?;
        v.finite("aero.cm_q_plus_alphadot", a.cm_q_plus_alphadot)?;
        v.finite("aero.cm_pbeta", a.cm_pbeta)?;
        v.finite("aero.cm_delta", a.cm_delta)?;
        v.within("aero.delta_deg", a.delta_deg, -90.0, 90.0)?;
        v.finite("aero.phi_delta_deg", a.phi_delta_deg)?;
        v.finite("aero.cm_alpha3", a.cm_alpha3)?;
        v.finite("aero.cl_p", a.cl_p)?;
        v.finite("aero.cl_delta", a.cl_delta)?;
        v.within("aero.fin_cant_deg", a.fin_cant_deg, -90.0, 90.0)?;
        v.finite("aero.cn_alpha", a.cn_alpha)?;
        v.finite("aero.c_axial", a.c_axial)?;
        if (a.cn_alpha != 0.0 || a.c_axial != 0.0) && ve.mass.is_none() {
            return Err(v.invalid(
                "vehicle.mass",
                "given (> 0) when aero.cn_alpha or aero.c_axial is non-zero",
                "nothing",
            ));
        }
        let f = &self.flight;
        v.positive("flight.speed", f.speed)?;
        v.finite("flight.spin_rad_s", f.spin_rad_s)?;
        v.within("flight.flight_path_deg", f.flight_path_deg, -90.0, 90.0)?;
        v.finite("flight.altitude", f.altitude)?;
        match (self.sixdof.dynamic_pressure, f.dynamic_pressure) {
            (DynamicPressureMode::Constant, Some(q)) => v.positive("flight.dynamic_pressure", q)?,
            (DynamicPressureMode::Constant, None) => {
                return Err(v.invalid(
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
            (DynamicPressureMode::Atmosphere, None) => {
                let h_m = f.altitude * self.units.metres_per_length();
                if !(sixdof::atmosphere::H_MIN_M..=sixdof::atmosphere::H_MAX_M).contains(&h_m) {
                    return Err(v.invalid(
                        "flight.altitude",
                        "within the ISA 1976 model's -1000 m to 20000 m",
                        f.altitude,
                    ));
                }
            }
        }
        bridge::integrator(self).validate().map_err(|e| match e {
            sixdof::SixdofError::InvalidInput {
                quantity,
                rule,
                value,
            } => v.invalid(&format!("sixdof.{quantity}"), rule, value),
            other => CaseError::Sixdof {
                path: path.to_owned(),
                context: "[sixdof]",
                source: other,
            },
        })?;
        let ic = &self.initial;
        v.within("initial.alpha_deg", ic.alpha_deg, -90.0, 90.0)?;
        v.within("initial.beta_deg", ic.beta_deg, -90.0, 90.0)?;
        v.finite("initial.alpha_dot_deg_s", ic.alpha_dot_deg_s)?;
        v.finite("initial.beta_dot_deg_s", ic.beta_dot_deg_s)?;
        if let Some(check) = &self.check {
            v.positive("check.max_rel", check.max_rel)?;
            if let Some(limit) = check.max_abs_deg {
                v.positive("check.max_abs_deg", limit)?;
            }
            for (method, limits) in &check.methods {
                v.positive(&format!("check.methods.{method}.max_rel"), limits.max_rel)?;
                if let Some(limit) = limits.max_abs_deg {
                    v.positive(&format!("check.methods.{method}.max_abs_deg"), limit)?;
                }
            }
        }
        self.grid_with(path, None, None)?;
        Ok(())
    }
}

pub(crate) struct Validator<'a> {
    path: &'a Path,
}

impl<'a> Validator<'a> {
    pub(crate) fn new(path: &'a Path) -> Self {
        Self { path }
    }

    pub(crate) fn invalid(&self, field: &str, rule: &str, value: impl fmt::Display) -> CaseError {
        CaseError::Invalid {
            path: self.path.to_owned(),
            field: field.to_owned(),
            rule: rule.to_owned(),
            value: value.to_string(),
        }
    }

    pub(crate) fn finite(&self, field: &str, value: f64) -> Result<(), CaseError> {
        if value.is_finite() {
            Ok(())
        } else {
            Err(self.invalid(field, "finite", value))
        }
    }

    pub(crate) fn positive(&self, field: &str, value: f64) -> Result<(), CaseError> {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(self.invalid(field, "> 0", value))
        }
    }

    pub(crate) fn within(
        &self,
        field: &str,
        value: f64,
        lo: f64,
        hi: f64,
    ) -> Result<(), CaseError> {
        if value.is_finite() && value > lo && value < hi {
            Ok(())
        } else {
            Err(self.invalid(field, &format!("strictly between {lo} and {hi}"), value))
        }
    }
}
