//! The report's remedy for coefficients that change along the flight: split
//! the flight into short intervals of constant coefficients
//! (docs/model.md §18).
//!
//! Each output interval is cut into `segments` equal segments. On a
//! segment [a, b] the point-mass flight ([`crate::trajectory`]) gives the
//! state at its midpoint, whose coefficients and path turn (from the
//! caller's `conditions`) are held over the segment; the closed form
//! ([`TurningSolution`], any [`Method`]) runs from xi(a), xi'(a), so xi and
//! xi' are continuous across segments. The trim arm turns with the body:
//! its phase on the segment is the flight's roll angle, phi(a + tau) ~
//! phi_mid + p_mid (tau - h/2). The first segment starts from the initial
//! yaw with the path turn at t = 0 (`PathTurn::initial_rate`).
//!
//! Midpoint coefficients make the scheme second order in the segment
//! length; with constant coefficients any number of segments gives the
//! single closed form.

use crate::coefficients::{Coefficients, DimensionalDerivatives};
use crate::error::Result;
use crate::extended::{PathTurn, TurningSolution};
use crate::initial::InitialYaw;
use crate::memo::RootsMemo;
use crate::method::Method;
use crate::quasilinear::StaticMoment;
use crate::quasilinear::modes::{self, DAMPING, LIFT, Laws, Linear, MAGNUS, STATIC};
use crate::roots::Roots;
use crate::trajectory::{FlightState, Trajectory};
use flight::{Deck, TimeGrid};
use num_complex::Complex64;

/// The piecewise solution on a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct PiecewiseRun {
    /// xi at each grid point (rad).
    pub xi: Vec<Complex64>,
    /// The flight at each grid point.
    pub flight: Vec<FlightState>,
    /// The roots of the first and of the last segment: the effective modes
    /// at the start and at the end of the run (`None` on a one-point grid).
    pub modes: Option<(Roots, Roots)>,
}

/// The quasi-linear theory in the piecewise scheme (docs/model.md §21):
/// each segment's modes take the averages [`Laws::effective`] gives at the
/// arm sizes of the segment's start (at t = 0, the fixed point of averages
/// and arms), and its arms are solved from (xi, xi') with those roots
/// ([`TurningSolution::quasi_linear`]).
pub(crate) struct Nonlinear<'a> {
    /// How the static slope varies with the total angle (without a deck's
    /// `cm`).
    pub(crate) moment: &'a StaticMoment,
    /// The deck whose columns vary with the total angle, if any.
    pub(crate) deck: Option<&'a Deck>,
    /// The linear coefficients and their scales at a flight state (those
    /// `conditions` used there).
    pub(crate) linear: &'a dyn Fn(&FlightState) -> Result<Linear>,
}

/// Most iterations of the fixed point at t = 0.
pub(crate) const FIXED_POINT_ITERATIONS: usize = 100;

/// `c` with the static slope `cm`, the Magnus coefficient `cm_pbeta` and
/// the damping `damping` in place of the linear ones of `l` (unchanged, bit
/// for bit, where they are equal).
fn with_mode(
    c: &Coefficients,
    l: &Linear,
    cm: f64,
    cm_pbeta: f64,
    damping: f64,
) -> Result<Coefficients> {
    if cm == l.coefficients.cm_alpha
        && cm_pbeta == l.coefficients.cm_pbeta
        && damping == l.coefficients.cm_q_plus_alphadot
    {
        return Ok(*c);
    }
    let d = c.derivatives();
    let shift = |base: f64, value: f64, linear: f64, scale: f64| {
        if value == linear {
            base
        } else {
            base + (value - linear) * scale
        }
    };
    Coefficients::new(DimensionalDerivatives {
        m_alpha: shift(d.m_alpha, cm, l.coefficients.cm_alpha, l.qsd),
        m_pb: shift(d.m_pb, cm_pbeta, l.coefficients.cm_pbeta, l.rate),
        m_qa: shift(d.m_qa, damping, l.coefficients.cm_q_plus_alphadot, l.rate),
        ..*d
    })
}

/// Each mode's coefficients and path turn at the arm sizes `sizes` (|K1|,
/// |K2|, rad), for the coefficients `c` and path turn `turn` of the linear
/// theory at the state of `laws` (docs/model.md §21): each mode with its
/// static slope, Magnus coefficient and lift, then (when the damping varies
/// with the angle) its damping from the modes' frequencies at those.
pub(crate) fn quasi_linear_modes(
    c: &Coefficients,
    laws: &Laws<'_>,
    turn: PathTurn,
    sizes: (f64, f64),
) -> Result<[(Coefficients, PathTurn); 2]> {
    let a = laws.effective(sizes.0, sizes.1);
    let l = &laws.linear;
    let lift0 = l.values()[LIFT];
    let mode = |j: usize, damping: f64| -> Result<(Coefficients, PathTurn)> {
        let lift = a.mode[LIFT][j];
        let turn = if lift == lift0 {
            turn
        } else {
            PathTurn {
                lift_per_s: turn.lift_per_s + (lift - lift0) * l.lift,
                ..turn
            }
        };
        Ok((
            with_mode(c, l, a.mode[STATIC][j], a.mode[MAGNUS][j], damping)?,
            turn,
        ))
    };
    let h0 = l.coefficients.cm_q_plus_alphadot;
    let (mut nutation, mut precession) = (mode(0, h0)?, mode(1, h0)?);
    if laws.varying()[DAMPING] {
        // The modes' frequencies with the other averages, then each mode's
        // damping from them.
        let w1 = Roots::exact(&nutation.1.coefficients(&nutation.0)?).m1.im;
        let w2 = Roots::exact(&precession.1.coefficients(&precession.0)?)
            .m2
            .im;
        let mean = a.mean[DAMPING];
        nutation = mode(0, modes::damping(mean, a.mode[DAMPING][0], w1, w2))?;
        precession = mode(1, modes::damping(mean, a.mode[DAMPING][1], w2, w1))?;
    }
    Ok([nutation, precession])
}

/// One quasi-linear segment from (xi, rate) with the arm sizes `sizes`
/// (|K1|, |K2|, rad): the modes of [`quasi_linear_modes`], the arms from
/// (xi, rate) with their roots.
pub(crate) fn quasi_linear_segment(
    c: &Coefficients,
    laws: &Laws<'_>,
    xi: Complex64,
    rate: Complex64,
    turn: PathTurn,
    sizes: (f64, f64),
) -> Result<TurningSolution> {
    let [nutation, precession] = quasi_linear_modes(c, laws, turn, sizes)?;
    TurningSolution::quasi_linear(
        [(&nutation.0, nutation.1), (&precession.0, precession.1)],
        xi,
        rate,
    )
}

/// The arm sizes (|K1|, |K2|) of a segment's solution at time `t` into it.
pub(crate) fn sizes_at(s: &TurningSolution, t: f64) -> (f64, f64) {
    let v = s.tricyclic().arm_vectors(t);
    (v[0].norm(), v[1].norm())
}

/// The coefficients with the trim's roll phase moved by `offset_rad`.
pub(crate) fn with_trim_phase(c: &Coefficients, offset_rad: f64) -> Result<Coefficients> {
    if offset_rad == 0.0 {
        return Ok(*c);
    }
    c.with_trim_phase(c.derivatives().phi_delta_rad + offset_rad)
}

/// The flight the scheme follows: the point-mass flight from `launch`,
/// with `conditions` giving the coefficients and the path turn at a flight
/// state, and `turn` the path turn alone (taken at the segment ends for its
/// rates G', L'; it must agree with `conditions`).
pub struct Path<'a, C, T>
where
    C: Fn(&FlightState) -> Result<(Coefficients, PathTurn)>,
    T: Fn(&FlightState) -> Result<PathTurn>,
{
    /// The point-mass flight.
    pub trajectory: Trajectory<'a>,
    /// Its state at launch.
    pub launch: FlightState,
    /// The coefficients and the path turn at a flight state.
    pub conditions: C,
    /// The path turn at a flight state.
    pub turn: T,
}

/// The scheme's settings: the output grid (which starts at or after the
/// launch time), the segments per output interval (>= 1; 0 is taken as 1)
/// and the method of each segment's closed form.
#[derive(Debug, Clone, Copy)]
pub struct Settings<'a> {
    /// The output grid.
    pub grid: &'a TimeGrid,
    /// Segments per output interval.
    pub segments: usize,
    /// Each segment's closed form.
    pub method: Method,
}

/// Solves the motion along `path` piecewise with `settings`, from the
/// initial yaw `ic`.
pub fn solve<C, T>(
    path: &Path<'_, C, T>,
    ic: &InitialYaw,
    settings: Settings<'_>,
) -> Result<PiecewiseRun>
where
    C: Fn(&FlightState) -> Result<(Coefficients, PathTurn)>,
    T: Fn(&FlightState) -> Result<PathTurn>,
{
    let Settings {
        grid,
        segments,
        method,
    } = settings;
    ic.validate()?;
    let segments = segments.max(1);
    let launch = &path.launch;
    let turn0 = (path.turn)(launch)?;
    // The path turn at the current state: a segment's end is the next one's
    // start, so each state's conditions are taken once.
    let mut turn_at_state = turn0;
    let mut state = *launch;
    let mut xi = ic.xi0();
    let mut rate = turn0.initial_rate(ic);
    let mut out = PiecewiseRun {
        xi: Vec::with_capacity(grid.len()),
        flight: Vec::with_capacity(grid.len()),
        modes: None,
    };
    let mut modes: Option<(Roots, Roots)> = None;
    // At constant coefficients the segments share N1 and N2: their roots
    // are solved once.
    let mut memo = RootsMemo::default();
    // Advance over [t_from, t_to] in `segments` segments.
    let mut advance = |state: &mut FlightState,
                       turn_a: &mut PathTurn,
                       xi: &mut Complex64,
                       rate: &mut Complex64,
                       t_to: f64|
     -> Result<()> {
        let t_from = state.t_s;
        for j in 0..segments {
            let b = t_from + (t_to - t_from) * (j + 1) as f64 / segments as f64;
            let h = b - state.t_s;
            let (c, turn, _, end) = segment_conditions_mid(path, state, turn_a, h)?;
            let s = TurningSolution::from_state_with(&c, *xi, *rate, turn, method, &mut memo)?;
            let roots = *s.tricyclic().roots();
            modes = Some(modes.map_or((roots, roots), |(first, _)| (first, roots)));
            (*xi, *rate) = s.xi_and_rate(h, &mut memo);
            *state = FlightState { t_s: b, ..end };
        }
        Ok(())
    };
    for k in 0..grid.len() {
        let t = grid.time(k);
        if t > state.t_s {
            advance(&mut state, &mut turn_at_state, &mut xi, &mut rate, t)?;
        }
        out.xi.push(xi);
        out.flight.push(state);
    }
    out.modes = modes;
    Ok(out)
}

/// The conditions of the segment of length `h` from `state` along `path`
/// (module docs), as [`solve`] takes them: the coefficients at its
/// midpoint with the trim's phase from the roll angle, the path turn there
/// with the rates G', L' across it (from `turn_a`, the turn at `state`,
/// which becomes the turn at its end), the midpoint state and the flight
/// state at its end.
pub(crate) fn segment_conditions_mid<C, T>(
    path: &Path<'_, C, T>,
    state: &FlightState,
    turn_a: &mut PathTurn,
    h: f64,
) -> Result<(Coefficients, PathTurn, FlightState, FlightState)>
where
    C: Fn(&FlightState) -> Result<(Coefficients, PathTurn)>,
    T: Fn(&FlightState) -> Result<PathTurn>,
{
    let (mid, end) = path.trajectory.halves(state, h)?;
    let (c, at_mid) = (path.conditions)(&mid)?;
    // G' and L' across the segment, from its two ends (central).
    let at_b = (path.turn)(&end)?;
    let turn = PathTurn {
        gravity_rate: (at_b.gravity_rad_s - turn_a.gravity_rad_s) / h,
        lift_rate: (at_b.lift_per_s - turn_a.lift_per_s) / h,
        ..at_mid
    };
    *turn_a = at_b;
    let c = with_trim_phase(&c, mid.phi_rad - mid.p_rad_s * 0.5 * h)?;
    Ok((c, turn, mid, end))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coefficients::{AeroCoefficients, FlightCondition, Trim};
    use crate::reference::{TABLE1_AERO, TABLE1_VEHICLE, table1_initial};
    use crate::trajectory::{DynamicPressure, PointMass};
    use flight::Units;

    /// The Table I vehicle (10 slug, Cn_alpha = 10) in `air`, with drag
    /// `c_axial`, roll damping `cl_p` and gravity `g`.
    fn vehicle(air: DynamicPressure, c_axial: f64, cl_p: f64, g: f64) -> PointMass {
        PointMass {
            mass: Some(10.0),
            reference_area: TABLE1_VEHICLE.reference_area,
            reference_length: TABLE1_VEHICLE.reference_length,
            ix: TABLE1_VEHICLE.ix,
            coefficients: flight::PerCoefficient {
                c_axial,
                cl_p,
                ..Default::default()
            },
            fin_cant_rad: 0.0,
            g,
            units: Units::FtSlugS,
            air,
        }
    }

    fn turn_of(f: &PointMass, cn_alpha: f64) -> impl Fn(&FlightState) -> Result<PathTurn> + '_ {
        move |s: &FlightState| {
            let (q, _) = f.air(s)?;
            let mass = f.mass.unwrap_or(1.0);
            Ok(PathTurn {
                gravity_rad_s: f.g * s.gamma_rad.cos() / s.speed,
                lift_per_s: (cn_alpha - f.coefficients.c_axial) * q * f.reference_area
                    / (mass * s.speed),
                ..PathTurn::default()
            })
        }
    }

    fn conditions(
        f: &PointMass,
        aero: AeroCoefficients,
        cn_alpha: f64,
    ) -> impl Fn(&FlightState) -> Result<(Coefficients, PathTurn)> + '_ {
        move |s: &FlightState| {
            let (q, v_c) = f.air(s)?;
            let c = Coefficients::from_aero(
                &TABLE1_VEHICLE,
                &aero,
                &FlightCondition {
                    dynamic_pressure: q,
                    speed: v_c,
                    spin_rad_s: s.p_rad_s,
                },
                &Trim {
                    delta_rad: 2f64.to_radians(),
                    phi_delta_rad: 0.0,
                },
            )?;
            let mass = f.mass.unwrap_or(1.0);
            let turn = PathTurn {
                gravity_rad_s: f.g * s.gamma_rad.cos() / s.speed,
                lift_per_s: (cn_alpha - f.coefficients.c_axial) * q * f.reference_area
                    / (mass * s.speed),
                ..PathTurn::default()
            };
            Ok((c, turn))
        }
    }

    /// The piecewise solution of the Table I vehicle in flight `f`.
    fn piecewise(
        f: &PointMass,
        launch: FlightState,
        ic: &InitialYaw,
        method: Method,
        grid: &TimeGrid,
        segments: usize,
    ) -> PiecewiseRun {
        let path = Path {
            trajectory: f.constant(),
            launch,
            conditions: conditions(f, TABLE1_AERO, 10.0),
            turn: turn_of(f, 10.0),
        };
        let settings = Settings {
            grid,
            segments,
            method,
        };
        solve(&path, ic, settings).unwrap()
    }

    /// Constant coefficients (constant air, no gravity, drag or roll
    /// damping): one segment and many give the single closed form.
    #[test]
    fn constant_coefficients_give_the_closed_form_whatever_the_segments() {
        let air = DynamicPressure::Constant {
            dynamic_pressure: 400.35,
            speed: 5000.0,
            launch_altitude: 0.0,
        };
        let f = vehicle(air, 0.0, 0.0, 0.0);
        let launch = f.launch(5000.0, 0.0, 37.7);
        let cond = conditions(&f, TABLE1_AERO, 10.0);
        let ic = table1_initial();
        let grid = TimeGrid::new(0.0, 3.0, 0.05).unwrap();
        let (c, turn) = cond(&launch).unwrap();
        let closed = TurningSolution::new(&c, &ic, turn, Method::Exact).unwrap();
        for segments in [1, 4, 16] {
            let run = piecewise(&f, launch, &ic, Method::Exact, &grid, segments);
            for (k, xi) in run.xi.iter().enumerate() {
                let exact = closed.xi(grid.time(k));
                assert!(
                    (xi - exact).norm() < 1e-12 * exact.norm().max(1e-3),
                    "{segments} segments, t = {}: {xi} vs {exact}",
                    grid.time(k)
                );
            }
        }
    }

    /// Varying coefficients (a climb through the atmosphere with drag and
    /// roll damping): the error against a fine solution falls by 4 when the
    /// segments halve, the order of the midpoint rule.
    #[test]
    fn varying_coefficients_converge_at_second_order() {
        let air = DynamicPressure::Atmosphere {
            launch_altitude: 0.0,
        };
        let f = vehicle(air, 0.5, -20.0, 32.174);
        let launch = f.launch(3000.0, 45f64.to_radians(), 37.7);
        let ic = table1_initial();
        let grid = TimeGrid::new(0.0, 2.0, 0.1).unwrap();
        let fine = piecewise(&f, launch, &ic, Method::Exact, &grid, 256);
        let error = |segments| {
            let run = piecewise(&f, launch, &ic, Method::Exact, &grid, segments);
            run.xi
                .iter()
                .zip(&fine.xi)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0_f64, f64::max)
        };
        let errors: Vec<f64> = [2, 4, 8, 16].map(error).to_vec();
        for w in errors.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(
                (1.8..2.3).contains(&order),
                "errors {errors:?}: order {order}"
            );
        }
        // The flight itself: the climb slows the body and thins the air.
        let last = fine.flight.last().unwrap();
        assert!(last.speed < 3000.0 && last.altitude > 1000.0, "{last:?}");
    }

    /// Every method runs piecewise. Vaughn's roots in the exact arms stay
    /// within 1e-2 of the motion of the exact form (measured 7e-5 rad of a
    /// 10 deg motion); the simplified and epicyclic arms, which drop the
    /// damping from the initial-value relations, make that error again at
    /// every restart, so it grows with the number of segments (measured
    /// 0.074 rad over 88 segments, against 0.003 rad for one closed form):
    /// piecewise runs should use the exact or vaughn-full form.
    #[test]
    fn every_method_runs_piecewise() {
        let air = DynamicPressure::Constant {
            dynamic_pressure: 400.35,
            speed: 5000.0,
            launch_altitude: 0.0,
        };
        let f = vehicle(air, 0.2, -10.0, 32.174);
        let launch = f.launch(5000.0, 1f64.to_radians(), 37.7);
        let grid = TimeGrid::new(0.0, 1.1, 0.05).unwrap();
        let exact = piecewise(&f, launch, &table1_initial(), Method::Exact, &grid, 4);
        let distance = |m: Method, segments: usize| {
            let run = piecewise(&f, launch, &table1_initial(), m, &grid, segments);
            let reference = piecewise(
                &f,
                launch,
                &table1_initial(),
                Method::Exact,
                &grid,
                segments,
            );
            run.xi
                .iter()
                .zip(&reference.xi)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0_f64, f64::max)
        };
        let motion = 10f64.to_radians();
        assert!(exact.xi.iter().all(|x| x.norm().is_finite()));
        assert!(distance(Method::VaughnFull, 4) < 1e-2 * motion);
        for m in [Method::VaughnSimplified, Method::Epicyclic] {
            let (few, many) = (distance(m, 1), distance(m, 8));
            assert!(
                few.is_finite() && many > 2.0 * few,
                "{m}: {few} with 1, {many} with 8"
            );
        }
    }
}
