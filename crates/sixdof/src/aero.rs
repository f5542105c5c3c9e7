//! Aerodynamic moments and forces in body axes (docs/model.md §11).
//!
//! With the air velocity (u, v, w) in body axes, speed V_s = |(u, v, w)|, the
//! total angle alpha_t = atan2(sqrt(v^2 + w^2), u), the dynamic pressure q'
//! and the reference speed V (both from [`crate::environment::DynamicPressure`]):
//!
//! ```text
//! static     (M_y, M_z) = Cm_alpha(alpha_t) q'S d f(alpha_t) (w, -v)/V_s
//! damping    (M_y, M_z) = (Cm_q + Cm_alphadot) q'S d^2/(2V) (q, r)
//! Magnus     (M_y, M_z) = Cm_pbeta q'S d^2/(2V) p f(alpha_t) (v, w)/V_s
//! asymmetry  (M_y, M_z) = Cm_delta delta q'S d (cos phi_delta, sin phi_delta)
//! roll       L = (Cl_p p d/(2V) + Cl_delta delta_f) q'S d
//! normal     F = -Cn_alpha q'S f(alpha_t) (0, v, w)/V_s
//! axial      F = -C_axial q'S (1, 0, 0)
//! Cm_alpha(alpha_t) = Cm_alpha + Cm_alpha3 alpha_t^2
//! ```
//!
//! With an [`AlphaTable`] ([`Aerodynamics::alpha_table`], docs/model.md
//! §11.2) the static moment is the table's Cm(alpha_t) q'S d along
//! (w, -v)/sqrt(v^2 + w^2), in place of the Cm_alpha, Cm_alpha3 and angle-law
//! terms (which the table replaces: Cm_alpha and Cm_alpha3 must then be 0);
//! the angle law still sets the Magnus and normal-force terms.
//!
//! With a [`flight::MachTable`] (in [`Aerodynamics::tabled`]), each coefficient that
//! has a column takes its value at the current Mach number in place of the
//! scalar (which must then be 0); docs/model.md §11.1 says which Mach number
//! each dynamic-pressure mode uses.
//!
//! With a [`flight::Deck`] (in [`Aerodynamics::tabled`]), each coefficient it tabulates
//! is read at the current Mach number and alpha_t ([`flight::deck`]) in
//! place of its scalar or Mach-table column: `cm` is the static moment
//! coefficient itself, Cm(M, alpha_t) q'S d along (w, -v)/sqrt(v^2 + w^2)
//! (as the alpha table's), `cn` the normal force CN(M, alpha_t) q'S along
//! -(0, v, w)/sqrt(v^2 + w^2), `cm_magnus` the Magnus moment
//! cm_magnus(M, alpha_t) (p d/2V) q'S d along (v, w)/sqrt(v^2 + w^2), and
//! the others the coefficient at (M, alpha_t); the angle law does not
//! apply to the tabulated terms.
//!
//! In the small-angle limit (w, -v)/V_s = (alpha, -beta) and these are the
//! theory's moments -i M_alpha xi + M_qa mu + M_pb p xi + M_delta delta
//! e^{i phi_delta} (docs/model.md §3), term for term.
//!
//! The angle law f sets how the static moment grows with the angle:
//! `linear-total-angle`, f = alpha_t / sin(alpha_t), makes it linear in
//! alpha_t (closest to the theory); `sine`, f = 1, makes it proportional to
//! sin(alpha_t), the usual vector form.

use flight::angles;
use flight::{AlphaTable, Coefficient, DeckColumn, PerCoefficient, TabledCoefficients};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// How the static (and Magnus, and normal-force) terms grow with alpha_t.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AngleLaw {
    /// f = alpha_t / sin(alpha_t): linear in the total angle.
    #[default]
    LinearTotalAngle,
    /// f = 1: proportional to sin(alpha_t).
    Sine,
}

impl AngleLaw {
    /// f(alpha_t), given alpha_t and sin(alpha_t).
    #[inline]
    pub(crate) fn factor(self, alpha_t: f64, sin_alpha_t: f64) -> f64 {
        match self {
            AngleLaw::Sine => 1.0,
            // alpha/sin(alpha) = 1 + alpha^2/6 + 7 alpha^4/360 + ...; the series
            // is exact to rounding below 1e-4 rad, where the ratio loses digits.
            AngleLaw::LinearTotalAngle if alpha_t < 1e-4 => 1.0 + alpha_t * alpha_t / 6.0,
            AngleLaw::LinearTotalAngle => alpha_t / sin_alpha_t,
        }
    }
}

/// Aerodynamic coefficients and the body-fixed asymmetries; all default to 0
/// (and the angle law to `linear-total-angle`, without tables or a deck).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Aerodynamics {
    /// The tabled coefficients: each a scalar, a Mach-table column (its
    /// scalar then 0, docs/model.md §11.1) or a deck column (its scalar and
    /// Mach-table column left out, module docs).
    pub tabled: TabledCoefficients,
    /// Cm_alpha3, per rad^3: Cm_alpha(alpha_t) = Cm_alpha + Cm_alpha3 alpha_t^2.
    pub cm_alpha3: f64,
    /// delta (rad).
    pub delta_rad: f64,
    /// phi_delta (rad).
    pub phi_delta_rad: f64,
    /// delta_f, fin cant (rad).
    pub fin_cant_rad: f64,
    /// The angle law f.
    pub angle_law: AngleLaw,
    /// The static moment coefficient against the total angle, in place of
    /// cm_alpha and cm_alpha3 (module docs).
    #[serde(default)]
    pub alpha_table: Option<AlphaTable>,
}

/// Reference area and length.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    /// S.
    pub area: f64,
    /// d.
    pub length: f64,
}

/// The products of the dynamic pressure q' and the reference speed V with
/// the reference geometry that the loads use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Pressure {
    /// q'S.
    pub(crate) qs: f64,
    /// q'S d.
    pub(crate) qsd: f64,
    /// d/(2V).
    pub(crate) d_over_2v: f64,
    /// q'S d^2/(2V), the damping moments' scale.
    pub(crate) rate: f64,
}

impl Pressure {
    /// The products for q' = `qbar` and V = `v_ref`.
    #[inline]
    pub fn new(qbar: f64, v_ref: f64, reference: &Reference) -> Self {
        let (s, d) = (reference.area, reference.length);
        let qs = qbar * s;
        let qsd = qs * d;
        let d_over_2v = 0.5 * d / v_ref;
        Self {
            qs,
            qsd,
            d_over_2v,
            rate: qsd * d_over_2v,
        }
    }
}

/// Force and moment in body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Loads {
    /// Force (body axes).
    pub(crate) force: Vector3<f64>,
    /// Moment about the centre of mass (body axes).
    pub(crate) moment: Vector3<f64>,
}

impl Aerodynamics {
    /// True when any aerodynamic force is modelled (then the mass matters):
    /// a non-zero cn_alpha or c_axial, or a Mach-table or deck column for
    /// either.
    pub(crate) fn has_forces(&self) -> bool {
        let c = &self.tabled;
        c.scalars.cn_alpha != 0.0
            || c.scalars.c_axial != 0.0
            || c.tabulates(Coefficient::CnAlpha)
            || c.tabulates(Coefficient::CAxial)
    }

    /// (cos phi_delta, sin phi_delta): the direction of the trim moment in
    /// body axes, which the 6-DOF takes once per run.
    pub(crate) fn trim_direction(&self) -> (f64, f64) {
        if self.phi_delta_rad == 0.0 {
            (1.0, 0.0)
        } else {
            let (s, c) = self.phi_delta_rad.sin_cos();
            (c, s)
        }
    }

    /// The static moment's factor of the unit vector (w, -v)/V_s without a
    /// deck's `cm`: an alpha table's Cm(alpha_t) q'S d along (w, -v)/
    /// |(v, w)| (Cm/alpha_t times alpha_t/sin(alpha_t), finite at 0), else
    /// (Cm_alpha + Cm_alpha3 alpha_t^2) q'S d f.
    #[inline(always)]
    fn static_factor(
        &self,
        k: &PerCoefficient<f64>,
        alpha_t: f64,
        sin_alpha_t: f64,
        f: f64,
        qsd: f64,
    ) -> f64 {
        match &self.alpha_table {
            Some(t) => {
                t.cm_over_alpha(alpha_t)
                    * AngleLaw::LinearTotalAngle.factor(alpha_t, sin_alpha_t)
                    * qsd
            }
            None => (k.cm_alpha + self.cm_alpha3 * alpha_t * alpha_t) * qsd * f,
        }
    }

    /// Forces and moments for air velocity `v_b` of size `speed` and body
    /// rates `w` (body axes), the trim's direction (cos phi_delta,
    /// sin phi_delta) given by [`Aerodynamics::trim_direction`], the dynamic pressure's products `pressure` (the 6-DOF takes
    /// them once per run when q' and V are constant) and Mach number `mach`
    /// (used only by a Mach table's or a deck's columns). `v_b` must be
    /// non-zero.
    #[inline(always)]
    pub(crate) fn loads_at(
        &self,
        (v_b, speed): (&Vector3<f64>, f64),
        w: &Vector3<f64>,
        trim_direction: (f64, f64),
        pressure: &Pressure,
        mach: f64,
    ) -> Loads {
        // The scalars themselves without a Mach table (no copy).
        let at_mach;
        let k = if self.tabled.mach_table.is_none() {
            &self.tabled.scalars
        } else {
            at_mach = self.tabled.at_mach(mach);
            &at_mach
        };
        // sqrt, not hypot: the components are far from overflow, and hypot is slow.
        let transverse = (v_b[1] * v_b[1] + v_b[2] * v_b[2]).sqrt();
        // atan is about twice as fast as atan2 and exact here: u > 0 below 90 deg.
        let alpha_t = if v_b[0] > 0.0 {
            angles::atan(transverse / v_b[0])
        } else {
            transverse.atan2(v_b[0])
        };
        let inv_speed = 1.0 / speed;
        let f = self.angle_law.factor(alpha_t, transverse * inv_speed);
        let (vn, wn) = (v_b[1] * inv_speed, v_b[2] * inv_speed);
        let Pressure {
            qs,
            qsd,
            d_over_2v,
            rate,
        } = *pressure;
        // A deck's column at (M, alpha_t), or `scalar`; a deck's force or
        // moment over alpha_t times alpha_t/sin(alpha_t), the factor of the
        // unit vectors along (v, w)/V_s, finite at 0.
        let sin_alpha_t = transverse * inv_speed;
        // The coefficients, and the factors of the unit vectors of the
        // static moment, the Magnus moment and the normal force: the
        // scalars' and tables', or, for what a deck tabulates, the deck's
        // (module docs; one branch for a body without a deck).
        let with_deck;
        let (k, static_, magnus, normal) = match &self.tabled.deck {
            None => (
                k,
                self.static_factor(k, alpha_t, sin_alpha_t, f, qsd),
                k.cm_pbeta * rate * w[0] * f,
                -k.cn_alpha * qs * f,
            ),
            Some(deck) => {
                // Every column at once: one search of the Mach numbers and
                // one of the angles.
                let point = deck.read(mach, alpha_t);
                let tabled = |c, scalar| point.value(c).unwrap_or(scalar);
                // A force or moment over alpha_t times alpha_t/sin(alpha_t).
                let per_sin = |c| {
                    point
                        .over_alpha(c)
                        .map(|r| r * AngleLaw::LinearTotalAngle.factor(alpha_t, sin_alpha_t))
                };
                with_deck = PerCoefficient {
                    cm_q_plus_alphadot: tabled(DeckColumn::CmQPlusAlphadot, k.cm_q_plus_alphadot),
                    cm_delta: tabled(DeckColumn::CmDelta, k.cm_delta),
                    c_axial: tabled(DeckColumn::CAxial, k.c_axial),
                    cl_p: tabled(DeckColumn::ClP, k.cl_p),
                    cl_delta: tabled(DeckColumn::ClDelta, k.cl_delta),
                    ..*k
                };
                let k = &with_deck;
                (
                    k,
                    per_sin(DeckColumn::Cm).map_or_else(
                        || self.static_factor(k, alpha_t, sin_alpha_t, f, qsd),
                        |r| r * qsd,
                    ),
                    per_sin(DeckColumn::CmMagnus).map_or(k.cm_pbeta * f, |r| r) * rate * w[0],
                    -per_sin(DeckColumn::Cn).map_or(k.cn_alpha * f, |r| r) * qs,
                )
            }
        };
        let trim = k.cm_delta * self.delta_rad * qsd;
        let (cos_phi, sin_phi) = trim_direction;
        let moment = Vector3::new(
            (k.cl_p * w[0] * d_over_2v + k.cl_delta * self.fin_cant_rad) * qsd,
            static_ * wn + k.cm_q_plus_alphadot * rate * w[1] + magnus * vn + trim * cos_phi,
            -static_ * vn + k.cm_q_plus_alphadot * rate * w[2] + magnus * wn + trim * sin_phi,
        );
        let force = Vector3::new(-k.c_axial * qs, normal * vn, normal * wn);
        Loads { force, moment }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_law_is_linear_in_the_total_angle() {
        let mut aero = Aerodynamics::default();
        aero.tabled.scalars.cm_alpha = -30.0;
        let r = Reference {
            area: 0.442,
            length: 0.75,
        };
        for deg in [1e-6, 0.1, 10.0, 30.0, 60.0] {
            let a = f64::to_radians(deg);
            let v_b = Vector3::new(a.cos(), 0.0, a.sin()) * 5000.0;
            let m = aero
                .loads_at(
                    (&v_b, v_b.norm()),
                    &Vector3::zeros(),
                    (1.0, 0.0),
                    &Pressure::new(400.35, 5000.0, &r),
                    4.0,
                )
                .moment;
            let want = -30.0 * 400.35 * 0.442 * 0.75 * a;
            assert!((m[1] / want - 1.0).abs() < 1e-14, "{deg} deg");
            let sine = Aerodynamics {
                angle_law: AngleLaw::Sine,
                ..aero.clone()
            };
            let m = sine
                .loads_at(
                    (&v_b, v_b.norm()),
                    &Vector3::zeros(),
                    (1.0, 0.0),
                    &Pressure::new(400.35, 5000.0, &r),
                    4.0,
                )
                .moment;
            assert!((m[1] / (want * a.sin() / a) - 1.0).abs() < 1e-14);
        }
    }

    #[test]
    fn series_and_ratio_agree_at_the_switch() {
        let a: f64 = 1e-4;
        let law = AngleLaw::LinearTotalAngle;
        let series = law.factor(a * (1.0 - 1e-15), a.sin());
        assert_eq!(series, 1.0 + (a * (1.0 - 1e-15)).powi(2) / 6.0);
        assert!((series - law.factor(a, a.sin())).abs() < 1e-15);
    }
}
