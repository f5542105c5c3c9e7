//! The quasi-linear theory as equations for the arms: their sizes and
//! phases obey, after C. H. Murphy (docs/model.md §23),
//!
//! ```text
//! dK_j/dt = lambda_j(K_1, K_2) K_j,    dphi_j/dt = omega_j(K_1, K_2),
//! ```
//!
//! with m_j = lambda_j + i omega_j the root of mode j's modified (76) with
//! its own averages of the coefficients that vary with the angle (the
//! static moment, the Magnus moment, the normal force, the damping: §21).
//!
//! [`budget::amplitude`](crate::budget::amplitude()) integrates them by the
//! exponential midpoint rule along the point-mass flight of §18. On a step
//! [a, b] the flight's midpoint state gives the coefficients; the arm sizes
//! predicted at the midpoint (with the last step's exponents) give each
//! mode's averages and root m_j; and each free arm turns as K_j e^{e_j tau}
//! across the step. The arms are carried from step to step (not solved
//! again from xi and xi'), with the two terms of the variation of
//! parameters of the slowly varying equation xi'' + A xi' + B xi = F that
//! first order in the roots' rates m_j' keeps:
//!
//! - the adiabatic change of each arm, d ln K_1/dt = -m_1'/(m_1 - m_2) and
//!   d ln K_2/dt = +m_2'/(m_1 - m_2), in the exponents
//!   e_j = m_j -+ m_j'/(m_1 - m_2), its sum exact at each step's midpoint;
//! - the part of the other arm that each forces and that turns with it,
//!   m_j'/(m_1 - m_2)^2 of arm j, in the motion (and taken out of the arms
//!   of (xi0, xi0') at launch).
//!
//! The particular arms, the yaw of repose K0 and the trim arm K3, are those
//! of the step's midpoint, varied linearly across it at their rates and
//! lagged as their equation has them: K0 - A K0'/B, and
//! K3 - ((2ip + A) K3' + i p' K3)/((ip)^2 + ip A + B) for the arm
//! K3 e^{i phi} (A, B the means of the two modes' modified N1, N2). The
//! step is set by how fast the roots, the particular arms and the roll rate
//! change ([`STEP_TOLERANCE`]), not by the output grid: long where the
//! motion settles, never shorter than the fixed scheme's segment (the output
//! interval over `segments_per_output`). The motion at each output time is
//! the step's that covers it, the exponentials advanced by multiplication.
//! At t = 0 the averages and the arm sizes are iterated to their fixed
//! point at the launch conditions.

pub mod flown;
pub mod plane;

use crate::error::{Result, TricyclicError};
use crate::extended::QuasiLinearParts;
use crate::extended::TurningSolution;
use crate::initial::InitialYaw;
use crate::method::Method;
use crate::piecewise::{
    FIXED_POINT_ITERATIONS, Nonlinear, Path, quasi_linear_modes, quasi_linear_segment,
    segment_conditions_mid, sizes_at, with_trim_phase,
};
use crate::quasilinear::modes::Laws;
use crate::roots::Roots;
use crate::trajectory::FlightState;
use crate::{Coefficients, extended::PathTurn};
use flight::TimeGrid;
use flight::check::Derived;
use flight::{InputError, Quantity};
use num_complex::Complex64;

/// The arm sizes at the end of a step, and the roots of that step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmSample {
    /// t (s).
    pub t_s: f64,
    /// |K1| (rad).
    pub k1_rad: f64,
    /// |K2| (rad).
    pub k2_rad: f64,
    /// The roots of the step that ends here (at t = 0: of the fixed point
    /// of arms and averages at launch).
    pub roots: Roots,
}

/// The quasi-linear theory on a grid: the motion, and the arms along it.
#[derive(Debug, Clone, PartialEq)]
pub struct AmplitudeRun {
    /// xi at each grid point (rad).
    pub xi: Vec<Complex64>,
    /// The modes at launch (the fixed point of arms and averages) and of the
    /// last step (`None` on a one-point grid).
    pub modes: Option<(Roots, Roots)>,
    /// The arm sizes at the start and at the end of each step.
    pub arms: Vec<ArmSample>,
    /// The flight state at the last step's end (the launch on a one-point
    /// grid).
    pub end: FlightState,
}

/// The largest error, relative to the size of the motion, that one step
/// may make in the phases (rad): of each arm by the change of its root
/// across the step (|K_j| |dm_j/dt| h^2, which the midpoint rule cancels to
/// first order), of the trim arm by the roll angle's curvature
/// (|K3| |p'| h^2/8), and in the yaw of repose's change |K0'| h.
pub const STEP_TOLERANCE: f64 = 3e-6;

/// The longest step (s): the point-mass flight takes two Runge-Kutta steps
/// across it.
pub const MAX_STEP_S: f64 = 1.0;

/// How much larger than the tolerance the first-order measure of the roots'
/// change, |K_j| |m_j'| h^2, may be (the midpoint rule cancels it).
const SAFETY: f64 = 30.0;

/// How much longer a step may be than the one before.
const GROWTH: f64 = 2.0;

/// How the steps are chosen: the tolerance of each step's phase errors
/// (relative to the size of the motion) and the longest step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepControl {
    /// The largest phase error of a step (rad), [`STEP_TOLERANCE`] by
    /// default.
    pub tolerance: f64,
    /// The longest step (s), [`MAX_STEP_S`] by default.
    pub max_step_s: f64,
}

impl Default for StepControl {
    fn default() -> Self {
        Self {
            tolerance: STEP_TOLERANCE,
            max_step_s: MAX_STEP_S,
        }
    }
}

/// The step before: its midpoint time, its roots, its particular arms (the
/// yaw of repose, and the trim arm as a vector at the next step's start)
/// and their rates.
#[derive(Debug, Clone, Copy)]
struct Previous {
    t_mid_s: f64,
    roots: Roots,
    k0: Complex64,
    k3_at_end: Complex64,
    k0_rate: Complex64,
    k3_rate: Complex64,
    exponents: [Complex64; 2],
    m_rate: Option<[Complex64; 2]>,
    factor: Option<[Complex64; 2]>,
}

/// One step's motion (module docs): from its start, at tau into it,
///
/// ```text
/// xi = K0 + K0' (tau - h/2) + f1 K1 e^{e1 tau} + f2 K2 e^{e2 tau}
///    + (K3 + K3' (tau - h/2)) e^{i p tau},
/// ```
///
/// with e_j the roots with the adiabatic change and f_j the free arms'
/// factors.
#[derive(Debug, Clone, Copy)]
struct Step {
    h_s: f64,
    k: [Complex64; 2],
    /// Each free arm's part of the motion, 1 + m_j'/(m1 - m2)^2: with the
    /// other arm's forced part that turns with it (module docs), at the
    /// step's midpoint, and its rate across the step.
    factor: [Complex64; 2],
    factor_rate: [Complex64; 2],
    exponents: [Complex64; 2],
    k0: Complex64,
    k0_rate: Complex64,
    k3: Complex64,
    k3_rate: Complex64,
    p_rad_s: f64,
}

impl Step {
    /// Calls `f(xi)` at tau = `tau0` + i `dt` for i in 0..`count`, the
    /// exponentials advanced by multiplication from an anchor every 64
    /// points. Allocates nothing.
    fn for_each(&self, tau0: f64, dt: f64, count: usize, mut f: impl FnMut(Complex64)) {
        let ip = Complex64::new(0.0, self.p_rad_s);
        let m = [self.exponents[0], self.exponents[1], ip];
        let advance = m.map(|m| (m * dt).exp());
        // Each free arm's part at the midpoint and its rate.
        let arm = [0, 1].map(|j| self.factor[j] * self.k[j]);
        let arm_rate = [0, 1].map(|j| self.factor_rate[j] * self.k[j]);
        let mut i = 0;
        while i < count {
            let tau = tau0 + dt * i as f64;
            let mut z = m.map(|m| (m * tau).exp());
            let end = (i + 64).min(count);
            for j in i..end {
                let tau = tau0 + dt * j as f64;
                let from_mid = tau - 0.5 * self.h_s;
                f(self.k0
                    + self.k0_rate * from_mid
                    + (arm[0] + arm_rate[0] * from_mid) * z[0]
                    + (arm[1] + arm_rate[1] * from_mid) * z[1]
                    + (self.k3 + self.k3_rate * from_mid) * z[2]);
                for (z, a) in z.iter_mut().zip(advance) {
                    *z *= a;
                }
            }
            i = end;
        }
    }

    /// The free arms at the step's end.
    fn arms_at_end(&self) -> [Complex64; 2] {
        [0, 1].map(|j| self.k[j] * (self.exponents[j] * self.h_s).exp())
    }
}

/// The error of arms that grow beyond any angle within the run.
fn unbounded(value: f64) -> TricyclicError {
    TricyclicError::Input(InputError::Derived {
        derived: Derived::new(
            "the arms K1, K2 of the quasi-linear theory along the flight",
            &[
                Quantity::Alpha0,
                Quantity::Beta0,
                Quantity::Alpha0Dot,
                Quantity::Beta0Dot,
                Quantity::MAlpha,
                Quantity::MQa,
                Quantity::MPb,
                Quantity::Spin,
                Quantity::Ix,
                Quantity::I,
            ],
        ),
        rule: "finite (the motion grows beyond any angle within the run)",
        value,
    })
}

/// The quasi-linear theory `nl` along `path` from the initial yaw `ic`, at
/// the points of `grid` (module docs), with the steps chosen by `control`
/// and never shorter than the output interval over `segments`.
pub(crate) fn solve<C, T>(
    path: &Path<'_, C, T>,
    ic: &InitialYaw,
    grid: &TimeGrid,
    segments: usize,
    nl: &Nonlinear<'_>,
    control: StepControl,
) -> Result<AmplitudeRun>
where
    C: Fn(&FlightState) -> Result<(Coefficients, PathTurn)>,
    T: Fn(&FlightState) -> Result<PathTurn>,
{
    ic.validate()?;
    let n = grid.len();
    let mut out = AmplitudeRun {
        xi: Vec::with_capacity(n),
        modes: None,
        arms: Vec::new(),
        end: path.launch,
    };
    let mut state = path.launch;
    let mut turn_a = (path.turn)(&state)?;
    let (xi0, rate0) = (ic.xi0(), turn_a.initial_rate(ic));
    let mut k = 0;
    while k < n && grid.time(k) <= state.t_s {
        out.xi.push(xi0);
        k += 1;
    }
    if k == n {
        return Ok(out);
    }
    let t_end = grid.time(n - 1);
    let h_min = (grid.dt_s() / segments.max(1) as f64).min(control.max_step_s);
    let mut h = h_min;
    // The free arms at the current step's start; the same without the
    // adiabatic change, and that change (of their logarithms) at the last
    // step's midpoint; and the step before.
    let mut arms = [Complex64::new(0.0, 0.0); 2];
    let mut base = arms;
    let mut correction = [Complex64::new(0.0, 0.0); 2];
    let mut previous: Option<Previous> = None;
    while k < n {
        let remaining = t_end - state.t_s;
        // The last step ends at the last output time exactly; one a little
        // longer than the step is taken whole rather than leave a sliver.
        let hs = if remaining <= 1.25 * h { remaining } else { h };
        let b = if hs == remaining {
            t_end
        } else {
            state.t_s + hs
        };
        let (c, turn, mid, end) = segment_conditions_mid(path, &state, &mut turn_a, hs)?;
        let laws = Laws {
            static_moment: nl.moment,
            deck: nl.deck,
            linear: (nl.linear)(&mid)?,
        };
        let parts_at = |sz: (f64, f64)| -> Result<QuasiLinearParts> {
            let [n1, n2] = quasi_linear_modes(&c, &laws, turn, sz)?;
            QuasiLinearParts::new([(&n1.0, n1.1), (&n2.0, n2.1)])
        };
        let before = match previous {
            Some(p) => p,
            None => {
                // t = 0: the fixed point of averages and arm sizes at the
                // launch conditions (the first step's rates of the path
                // turn), from the linear solution's arms, as the step before
                // the first.
                let (c0, at_launch) = (path.conditions)(&state)?;
                let c0 = with_trim_phase(&c0, state.phi_rad)?;
                let turn0 = PathTurn {
                    gravity_rate: turn.gravity_rate,
                    lift_rate: turn.lift_rate,
                    ..at_launch
                };
                let laws0 = Laws {
                    linear: (nl.linear)(&state)?,
                    ..laws
                };
                let segment = |sz| quasi_linear_segment(&c0, &laws0, xi0, rate0, turn0, sz);
                let linear = TurningSolution::from_state(&c0, xi0, rate0, turn0, Method::Exact)?;
                let mut sz = sizes_at(&linear, 0.0);
                let mut s = segment(sz)?;
                for _ in 0..FIXED_POINT_ITERATIONS {
                    let next = sizes_at(&s, 0.0);
                    let change = (next.0 - sz.0).abs() + (next.1 - sz.1).abs();
                    sz = next;
                    s = segment(sz)?;
                    if change <= 1e-14 * (sz.0 + sz.1) {
                        break;
                    }
                }
                let a = s.tricyclic().arms();
                arms = [a.k1, a.k2];
                base = arms;
                let roots = *s.tricyclic().roots();
                out.arms.push(ArmSample {
                    t_s: state.t_s,
                    k1_rad: sz.0,
                    k2_rad: sz.1,
                    roots,
                });
                Previous {
                    t_mid_s: state.t_s,
                    roots,
                    k0: s.k0(),
                    k3_at_end: a.k3,
                    k0_rate: Complex64::new(0.0, 0.0),
                    k3_rate: Complex64::new(0.0, 0.0),
                    exponents: [roots.m1, roots.m2],
                    m_rate: None,
                    factor: None,
                }
            }
        };
        // The roots at the arm sizes the step predicts at its midpoint.
        let at_mid = |j: usize| arms[j].norm() * (0.5 * before.exponents[j].re * hs).exp();
        let parts = parts_at((at_mid(0), at_mid(1)))?;
        let roots = parts.roots;
        roots.check_distinct()?;
        let t_mid = state.t_s + 0.5 * hs;
        let dt = t_mid - before.t_mid_s;
        let m_rate = [
            (roots.m1 - before.roots.m1) / dt,
            (roots.m2 - before.roots.m2) / dt,
        ];
        let separation = roots.m1 - roots.m2;
        let factor = [0, 1].map(|j| 1.0 + m_rate[j] / (separation * separation));
        if out.arms.len() == 1 {
            // The first step: the arms of (xi0, xi0') are the free arms and
            // the forced parts that turn with the other (module docs).
            let free = [
                arms[0] - m_rate[1] * arms[1] / (separation * separation),
                arms[1] - m_rate[0] * arms[0] / (separation * separation),
            ];
            base = free;
        }
        // The adiabatic change of the variation of parameters (module
        // docs), as a correction to each arm's logarithm: its sum exact at
        // the step's midpoint, its rate across the step.
        let sign = [-1.0, 1.0];
        let rate = [0, 1].map(|j| sign[j] * m_rate[j] / separation);
        for j in 0..2 {
            correction[j] += rate[j] * dt;
        }
        // The particular arms follow their coefficients with a lag: for
        // xi'' + A xi' + B xi = F slowly varying, xi_p = F/B - A (F/B)'/B,
        // and for the trim arm K3 e^{i phi}, with D = (ip)^2 + ip A + B,
        // K3 - ((2ip + A) K3' + i p' K3)/D (module docs).
        let k0_rate = (parts.k0 - before.k0) / dt;
        let k3_rate = (parts.k3 - before.k3_at_end) / dt;
        let ip = Complex64::new(0.0, parts.p_rad_s);
        let p_dot = (end.p_rad_s - state.p_rad_s) / hs;
        let (a_mean, b_mean) = (parts.n1_mean, parts.n2_mean);
        let k0 = if parts.k0 == Complex64::new(0.0, 0.0) && k0_rate == Complex64::new(0.0, 0.0) {
            parts.k0
        } else {
            parts.k0 - a_mean * k0_rate / b_mean
        };
        let k3 = if parts.k3 == Complex64::new(0.0, 0.0) {
            parts.k3
        } else {
            let d = ip * ip + ip * a_mean + b_mean;
            parts.k3 - ((2.0 * ip + a_mean) * k3_rate + Complex64::new(0.0, p_dot) * parts.k3) / d
        };
        let step = Step {
            h_s: hs,
            k: [0, 1].map(|j| base[j] * (correction[j] - rate[j] * 0.5 * hs).exp()),
            factor,
            factor_rate: match before.factor {
                Some(f) => [0, 1].map(|j| (factor[j] - f[j]) / dt),
                None => [Complex64::new(0.0, 0.0); 2],
            },
            exponents: [roots.m1 + rate[0], roots.m2 + rate[1]],
            k0,
            k0_rate,
            k3,
            k3_rate,
            p_rad_s: parts.p_rad_s,
        };
        // The outputs the step covers, (a, b].
        let first = k;
        while k < n && (grid.time(k) <= b || b == t_end) {
            k += 1;
        }
        if k > first {
            let tau0 = grid.time(first) - state.t_s;
            step.for_each(tau0, grid.dt_s(), k - first, |xi| out.xi.push(xi));
        }
        // The modes at the start are the fixed point's at launch.
        let start = out.arms.first().map_or(roots, |a| a.roots);
        out.modes = Some((start, roots));
        arms = step.arms_at_end();
        base = [
            base[0] * (roots.m1 * hs).exp(),
            base[1] * (roots.m2 * hs).exp(),
        ];
        let sz = (arms[0].norm(), arms[1].norm());
        if !(sz.0.is_finite()
            && sz.1.is_finite()
            && out.xi[first..k]
                .iter()
                .all(|z| z.re.is_finite() && z.im.is_finite()))
        {
            return Err(unbounded(sz.0 + sz.1));
        }
        out.arms.push(ArmSample {
            t_s: b,
            k1_rad: sz.0,
            k2_rad: sz.1,
            roots,
        });
        // The next step, from how fast the roots, the particular arms and
        // the roll rate change (module docs, STEP_TOLERANCE).
        let k3 = parts.k3.norm();
        let size = sz.0 + sz.1 + k3 + parts.k0.norm();
        let mut bound = control.max_step_s.min(GROWTH * hs);
        let root_rate = sz.0 * m_rate[0].norm() + sz.1 * m_rate[1].norm();
        if root_rate > 0.0 {
            bound = bound.min((SAFETY * control.tolerance * size / root_rate).sqrt());
        }
        // The midpoint rule's phase error, |K_j| |m_j''| h^3/24 a step,
        // once the step before gives a second difference.
        if let Some(before_rate) = before.m_rate {
            let curvature = [0, 1].map(|j| (m_rate[j] - before_rate[j]).norm() / dt);
            let phase = (sz.0 * curvature[0] + sz.1 * curvature[1]) / 24.0;
            if phase > 0.0 {
                bound = bound.min((control.tolerance * size / phase).cbrt());
            }
        }
        let curvature =
            ((step.k0_rate - before.k0_rate).norm() + (step.k3_rate - before.k3_rate).norm()) / dt;
        if curvature > 0.0 {
            bound = bound.min((8.0 * control.tolerance * size / curvature).sqrt());
        }
        let p_dot = (end.p_rad_s - state.p_rad_s).abs() / hs;
        if k3 > 0.0 && p_dot > 0.0 {
            bound = bound.min((8.0 * control.tolerance * size / (k3 * p_dot)).sqrt());
        }
        if !(bound.is_finite() && bound > 0.0) {
            bound = h_min;
        }
        h = bound.max(h_min);
        previous = Some(Previous {
            t_mid_s: t_mid,
            roots,
            k0: parts.k0,
            k3_at_end: parts.k3 * Complex64::new(0.0, parts.p_rad_s * hs).exp(),
            k0_rate: step.k0_rate,
            k3_rate: step.k3_rate,
            exponents: step.exponents,
            m_rate: Some(m_rate),
            factor: Some(factor),
        });
        state = FlightState { t_s: b, ..end };
        out.end = state;
    }
    Ok(out)
}
