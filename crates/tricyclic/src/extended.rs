//! The linear theory with the flight path turning: gravity and the
//! aerodynamic forces, the terms the report's (76) leaves out
//! (docs/model.md §17).
//!
//! On a straight path xi' = i mu. When the velocity itself turns, at the
//! rate gravity and the forces give it, the angle between body and velocity
//! changes by that turn too:
//!
//! ```text
//! xi' = i mu - L xi + i G,    G = g cos(gamma) / V,    L = (Cn_alpha - C_axial) q'S / (m V)
//! ```
//!
//! (gravity turns the velocity down, so alpha grows; the normal force turns
//! it towards the body axis, the axial force's transverse part away from
//! it). With mu = -i (xi' + L xi - i G), the moment equation
//! I mu' - i Ix p mu = M~ of (76) becomes
//!
//! ```text
//! xi'' + (N1 + L) xi' + (N2 + N1 L + L') xi = N3 e^{ipt} + i (N1 G + G')
//! ```
//!
//! (G' and L' are the rates at which G and L change: 0 on a turn of
//! constant rate, the piecewise theory's segment values otherwise).
//!
//! which is (76) with modified coefficients, N1 + L and N2 + N1 L, plus a
//! constant forcing. In the report's derivatives that is
//!
//! ```text
//! M_qa -> M_qa - I L,    M_alpha -> M_alpha + M_qa L - I L',    M_pb -> M_pb + Ix L
//! ```
//!
//! (N1 = -i p Ix/I - M_qa/I and N2 = -M_alpha/I - i p M_pb/I of (73),
//! (74)), so every form of the solution, exact or Vaughn's, carries over;
//! and the constant forcing adds a fourth, constant arm, the yaw of repose
//!
//! ```text
//! K0 = i (N1 G + G') / (N2 + N1 L + L').
//! ```
//!
//! The initial rate follows from the same kinematics: a body released with
//! body rates mu0 = -i (beta_dot0 + i alpha_dot0) (the 6-DOF's q0 =
//! alpha_dot0, r0 = -beta_dot0) on a path that already turns has
//!
//! ```text
//! xi'(0) = (beta_dot0 + i alpha_dot0) + i G - L xi0.
//! ```
//!
//! [`TurningSolution`] is xi(t) = K0 + the solution of the modified (76)
//! from xi0 - K0 and xi'(0).

use crate::coefficients::{Coefficients, DimensionalDerivatives};
use crate::error::TricyclicError;
use crate::error::{Result, finite};
use crate::initial::InitialYaw;
use crate::memo::RootsMemo;
use crate::method::Method;
use crate::solution::Solution;
use flight::{InputError, Quantity};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// How fast the flight path turns, as the linear theory sees it.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PathTurn {
    /// G = g cos(gamma) / V (rad/s): gravity's turn of the velocity.
    pub gravity_rad_s: f64,
    /// L = (Cn_alpha - C_axial) q'S / (m V) (1/s): the forces' turn of the
    /// velocity towards the body axis, per rad of angle of attack.
    pub lift_per_s: f64,
    /// G' (rad/s^2): how fast G changes (the piecewise theory's segments;
    /// 0 for a constant turn).
    pub(crate) gravity_rate: f64,
    /// L' (1/s^2): how fast L changes.
    pub(crate) lift_rate: f64,
}

impl PathTurn {
    /// G = g cos(gamma) / V for gravity g, flight-path angle gamma (rad) and
    /// speed V.
    pub fn gravity(g: f64, gamma_rad: f64, speed: f64) -> Self {
        Self {
            gravity_rad_s: g * gamma_rad.cos() / speed,
            ..Self::default()
        }
    }

    /// The coefficients of the modified (76): N1 + L and N2 + N1 L + L', as
    /// modified derivatives (module docs).
    pub fn coefficients(&self, c: &Coefficients) -> Result<Coefficients> {
        finite(Quantity::Lift, self.lift_per_s)?;
        finite(Quantity::Lift, self.lift_rate)?;
        let (l, l_dot) = (self.lift_per_s, self.lift_rate);
        if l == 0.0 && l_dot == 0.0 {
            return Ok(*c);
        }
        let d = c.derivatives();
        Coefficients::new(DimensionalDerivatives {
            m_alpha: d.m_alpha + d.m_qa * l - d.i * l_dot,
            m_qa: d.m_qa - d.i * l,
            m_pb: d.m_pb + d.ix * l,
            ..*d
        })
    }

    /// xi'(0) = (beta_dot0 + i alpha_dot0) + i G - L xi0: the rate the body
    /// rates give on a path that turns.
    pub(crate) fn initial_rate(&self, ic: &InitialYaw) -> Complex64 {
        ic.xi0_dot() + Complex64::new(0.0, self.gravity_rad_s) - self.lift_per_s * ic.xi0()
    }

    /// The yaw of repose K0 = i (N1 G + G') / (N2 + N1 L + L'), with N1 and
    /// N2 of the unmodified (76).
    pub fn repose(&self, c: &Coefficients) -> Complex64 {
        if self.gravity_rad_s == 0.0 && self.gravity_rate == 0.0 {
            return Complex64::new(0.0, 0.0);
        }
        let n1 = c.n1();
        Complex64::new(0.0, 1.0) * (n1 * self.gravity_rad_s + self.gravity_rate)
            / (c.n2() + n1 * self.lift_per_s + self.lift_rate)
    }
}

/// What the yaw of repose K0 comes from: the path turn by gravity and the
/// forces, and the coefficients of (76) through N1 and N2.
const REPOSE_INPUTS: [Quantity; 8] = [
    Quantity::Gravity,
    Quantity::MAlpha,
    Quantity::MQa,
    Quantity::MPb,
    Quantity::Spin,
    Quantity::Ix,
    Quantity::I,
    Quantity::Lift,
];

/// The start of the tricyclic part about the yaw of repose `k0`:
/// xi(0) - K0 and xi'(0); an error when K0 is not finite (N2 + N1 L = 0: no
/// static stiffness to hold a yaw of repose).
fn shifted_start(xi0: Complex64, xi0_dot: Complex64, k0: Complex64) -> Result<InitialYaw> {
    if !(k0.re.is_finite() && k0.im.is_finite()) {
        // The yaw of repose is derived: from the path turn and the static
        // stiffness that would hold it.
        return Err(TricyclicError::Input(InputError::Derived {
            derived: flight::check::Derived::new(
                "the yaw of repose K0 = i (N1 G + G')/(N2 + N1 L + L')",
                &REPOSE_INPUTS,
            ),
            rule: "finite (a path turned by gravity needs a static stiffness N2 + N1 L != 0 to hold the body at a yaw of repose)",
            value: k0.norm(),
        }));
    }
    let y0 = xi0 - k0;
    if !(y0.re.is_finite() && y0.im.is_finite()) {
        return Err(TricyclicError::Input(InputError::Derived {
            derived: flight::check::Derived::new(
                "the start about the yaw of repose xi(0) - K0",
                &[&[Quantity::Alpha0, Quantity::Beta0][..], &REPOSE_INPUTS].concat(),
            ),
            rule: "finite",
            value: y0.norm(),
        }));
    }
    Ok(InitialYaw {
        alpha_rad: y0.im,
        beta_rad: y0.re,
        alpha_dot_rad_s: xi0_dot.im,
        beta_dot_rad_s: xi0_dot.re,
    })
}

/// What the two quasi-linear modes give besides the free arms: the
/// nutation root of the modified (76) of the first mode, the precession
/// root of that of the second (each mode with its own coefficients and path
/// turn: the static slope, the Magnus moment, the damping and the lift
/// averaged over the motion; the gravity turn is the same), and the trim
/// arm and the yaw of repose of the mean: with the means N1m, N2m of the
/// two modified N1 and N2 (N2 is linear in M_alpha) and N1u of the
/// unmodified N1, K3 = N3 / ((ip)^2 + ip N1m + N2m) and
/// K0 = i (N1u G + G') / N2m. Exact roots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct QuasiLinearParts {
    /// m1 and m2.
    pub(crate) roots: crate::roots::Roots,
    /// K3 (rad).
    pub(crate) k3: Complex64,
    /// K0 (rad).
    pub(crate) k0: Complex64,
    /// p (rad/s).
    pub(crate) p_rad_s: f64,
    /// N1m and N2m, the means of the two modes' modified N1 and N2.
    pub(crate) n1_mean: Complex64,
    pub(crate) n2_mean: Complex64,
}

impl QuasiLinearParts {
    /// The parts of the modes `modes` (type docs).
    pub(crate) fn new(modes: [(&Coefficients, PathTurn); 2]) -> Result<Self> {
        let [(nutation, turn), (precession, turn2)] = modes;
        for t in [turn, turn2] {
            finite(Quantity::Gravity, t.gravity_rad_s)?;
            finite(Quantity::Gravity, t.gravity_rate)?;
        }
        let (a, b) = (
            turn.coefficients(nutation)?,
            turn2.coefficients(precession)?,
        );
        let roots = crate::roots::Roots {
            m1: crate::roots::Roots::exact(&a).m1,
            m2: crate::roots::Roots::exact(&b).m2,
        };
        // The mean of two equal numbers is that number, bit for bit.
        let mean = |x: Complex64, y: Complex64| if x == y { x } else { 0.5 * (x + y) };
        let n2_mean = 0.5 * (a.n2() + b.n2());
        let p = nutation.p();
        let ip = Complex64::new(0.0, p);
        let n3 = a.n3();
        let n1_mean = mean(a.n1(), b.n1());
        let k3 = if n3 == Complex64::new(0.0, 0.0) {
            n3
        } else {
            let den = ip * ip + ip * n1_mean + n2_mean;
            if den.norm() <= crate::arms::RESONANCE_REL * (p * p).max(n2_mean.norm()) {
                return Err(crate::error::TricyclicError::RollResonance {
                    p_rad_s: p,
                    mode: "the mean of the quasi-linear modes",
                    root: roots.m1,
                    distance: den.norm(),
                });
            }
            n3 / den
        };
        let k0 = if turn.gravity_rad_s == 0.0 && turn.gravity_rate == 0.0 {
            Complex64::new(0.0, 0.0)
        } else {
            Complex64::new(0.0, 1.0)
                * (mean(nutation.n1(), precession.n1()) * turn.gravity_rad_s + turn.gravity_rate)
                / n2_mean
        };
        Ok(Self {
            roots,
            k3,
            k0,
            p_rad_s: p,
            n1_mean,
            n2_mean,
        })
    }
}

/// The closed-form solution on a turning path: the yaw of repose K0 plus
/// the tricyclic solution of the modified (76).
#[derive(Debug, Clone)]
pub struct TurningSolution {
    solution: Solution,
    k0: Complex64,
}

impl TurningSolution {
    /// Solves the modified (76) by `method` from the initial yaw `ic` (the
    /// angles and their rates as the body rates give them on a straight
    /// path; `PathTurn::initial_rate` adds the turn).
    pub fn new(c: &Coefficients, ic: &InitialYaw, turn: PathTurn, method: Method) -> Result<Self> {
        ic.validate()?;
        Self::from_state(c, ic.xi0(), turn.initial_rate(ic), turn, method)
    }

    /// Solves the modified (76) by `method` from xi(0) = `xi0` and the
    /// actual rate xi'(0) = `xi0_dot` (the piecewise theory's segment start).
    pub(crate) fn from_state(
        c: &Coefficients,
        xi0: Complex64,
        xi0_dot: Complex64,
        turn: PathTurn,
        method: Method,
    ) -> Result<Self> {
        Self::from_state_with(c, xi0, xi0_dot, turn, method, &mut RootsMemo::default())
    }

    /// [`Self::from_state`], the exact roots taken from `memo` (see
    /// [`RootsMemo`]).
    pub(crate) fn from_state_with(
        c: &Coefficients,
        xi0: Complex64,
        xi0_dot: Complex64,
        turn: PathTurn,
        method: Method,
        memo: &mut RootsMemo,
    ) -> Result<Self> {
        finite(Quantity::Gravity, turn.gravity_rad_s)?;
        finite(Quantity::Gravity, turn.gravity_rate)?;
        let modified = turn.coefficients(c)?;
        let k0 = turn.repose(c);
        let start = shifted_start(xi0, xi0_dot, k0)?;
        let solution = Solution::new_with(&modified, &start, method, memo)?;
        Ok(Self { solution, k0 })
    }

    /// The quasi-linear solution from xi(0) = `xi0`, xi'(0) = `xi0_dot`
    /// (docs/model.md §21): the roots, trim arm and yaw of repose of
    /// [`QuasiLinearParts::new`], the free arms from (xi0, xi0_dot) with
    /// those roots.
    pub(crate) fn quasi_linear(
        modes: [(&Coefficients, PathTurn); 2],
        xi0: Complex64,
        xi0_dot: Complex64,
    ) -> Result<Self> {
        let parts = QuasiLinearParts::new(modes)?;
        let solution = Solution::from_roots(
            parts.roots,
            parts.k3,
            parts.p_rad_s,
            &shifted_start(xi0, xi0_dot, parts.k0)?,
        )?;
        Ok(Self {
            solution,
            k0: parts.k0,
        })
    }

    /// xi(t) = K0 + K1 e^{m1 t} + K2 e^{m2 t} + K3 e^{ipt} (rad).
    pub fn xi(&self, t_s: f64) -> Complex64 {
        self.k0 + self.solution.xi(t_s)
    }

    /// xi(t) ([`Self::xi`]) and xi'(t) together, from one
    /// evaluation of the arm vectors, the exponentials taken from `memo`.
    pub(crate) fn xi_and_rate(&self, t_s: f64, memo: &mut RootsMemo) -> (Complex64, Complex64) {
        let (xi, rate) = self.solution.xi_and_rate(t_s, memo);
        (self.k0 + xi, rate)
    }

    /// The yaw of repose K0 (rad).
    pub fn k0(&self) -> Complex64 {
        self.k0
    }

    /// The tricyclic part: the solution of the modified (76).
    pub fn tricyclic(&self) -> &Solution {
        &self.solution
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::{table1, table1_initial};

    /// With the path straight, the turning solution is the report's.
    #[test]
    fn a_straight_path_is_the_reports_theory() {
        let c = table1(2.0);
        let ic = table1_initial();
        let plain = Solution::new(&c, &ic, Method::Exact).unwrap();
        let turning = TurningSolution::new(&c, &ic, PathTurn::default(), Method::Exact).unwrap();
        for k in 0..50 {
            let t = 0.06 * k as f64;
            assert_eq!(turning.xi(t), plain.xi(t));
        }
    }

    /// The solution satisfies the modified (76) with its constant forcing,
    /// and the initial conditions (module docs), to rounding.
    #[test]
    fn turning_solution_solves_its_equation_and_initial_conditions() {
        let c = table1(2.0);
        let ic = table1_initial();
        let turn = PathTurn {
            gravity_rad_s: 32.174 * 1f64.to_radians().cos() / 5000.0,
            lift_per_s: 0.35,
            gravity_rate: 1e-4,
            lift_rate: 0.02,
        };
        let s = TurningSolution::new(&c, &ic, turn, Method::Exact).unwrap();
        let (n1, n2) = (
            c.n1() + turn.lift_per_s,
            c.n2() + c.n1() * turn.lift_per_s + turn.lift_rate,
        );
        let forcing = Complex64::new(0.0, 1.0) * (c.n1() * turn.gravity_rad_s + turn.gravity_rate);
        let sol = s.tricyclic();
        for k in 0..40 {
            let t = 0.075 * k as f64;
            let (x, x1, x2) = (s.xi(t), sol.xi_derivative(t, 1), sol.xi_derivative(t, 2));
            let phase = Complex64::from_polar(1.0, c.p() * t);
            let residual = x2 + n1 * x1 + n2 * x - c.n3() * phase - forcing;
            assert!(residual.norm() < 1e-9, "t = {t}: residual {residual}");
        }
        assert!((s.xi(0.0) - ic.xi0()).norm() < 1e-15);
        assert!((sol.xi_derivative(0.0, 1) - turn.initial_rate(&ic)).norm() < 1e-12);
    }

    /// The yaw of repose: without spin, K0 = i (-M_qa/I) G / (-M_alpha/I)
    /// holds the nose above the path (alpha > 0, as gravity pulls the path
    /// down); with a fast spin the gyroscopic -i p Ix/I dominates N1 and K0
    /// turns sideways: K0 ~ p Ix G / (I N2), beta > 0 (the nose to the left,
    /// beta being v/V) for this statically stable body with p > 0.
    #[test]
    fn yaw_of_repose_is_up_without_spin_and_sideways_with_it() {
        let turn = PathTurn::gravity(32.174, 0.0, 5000.0);
        let mut d = *table1(0.0).derivatives();
        d.p_rad_s = 0.0;
        let still = Coefficients::new(d).unwrap();
        let k0 = turn.repose(&still);
        let expected = turn.gravity_rad_s * d.m_qa / d.m_alpha;
        assert!(
            k0.re.abs() < 1e-18 && (k0.im - expected).abs() < 1e-15,
            "{k0}"
        );
        assert!(k0.im > 0.0);
        let spinning = table1(0.0);
        let k0 = turn.repose(&spinning);
        assert!(k0.re > 5.0 * k0.im.abs(), "{k0}");
    }
}
