//! DOP853 along a given sequence of steps, without error control: the
//! steps an adaptive run of nearby parameters accepted (its
//! [`super::StepSequence`]), taken again with the same Runge-Kutta formula
//! and the same continuous extension ([`super::dense`]).
//!
//! An adaptive integrator's step sequence changes with the parameters in
//! jumps (a step rejected or not), so its solution is a function of the
//! parameters with noise at the level of its tolerance and, where the
//! right-hand side is only C1 (a deck's PCHIP at every tabulated angle, its
//! linear Mach interpolation, the end of a table), far above it: the
//! solution jumps each time a node falls into another step. Along one fixed
//! sequence the solution is a smooth function of the parameters, so a
//! difference quotient of two runs on it is the derivative of the
//! discretised solution to rounding (Bock's internal numerical
//! differentiation), whatever the right-hand side's smoothness. The
//! sequence is that of an adaptive run near by: a run on it is as accurate
//! as that run for parameters close to its own.
//!
//! The coefficients are those of Hairer's `dop853.f` (Hairer, Nørsett &
//! Wanner, *Solving Ordinary Differential Equations I*, §II.5): stages 2 to
//! 12 and the weights of the eighth-order solution; the nodes are those of
//! [`super::dense`].

// The coefficients are written with the digits they are published with;
// the compiler rounds each to the nearest f64.
#![allow(clippy::excessive_precision)]

use super::dense::{C, GridOutput};
use super::failure::IntegrationFailure;
use super::scaled::Scaled;
use super::{Dynamics, Solved, StepStats};
use flight::OutputTimes;
use nalgebra::SVector;
use ode_solvers::dop_shared::System;
use std::cell::RefCell;

/// The rows a_i,j (i = 2..12, j = 1..i-1, zero beyond) of DOP853's stages.
const A: [[f64; 11]; 11] = [
    [
        5.26001519587677318785587544488e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        1.97250569845378994544595329183e-2,
        5.91751709536136983633785987549e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.95875854768068491816892993775e-2,
        0.0,
        8.87627564304205475450678981324e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.41365134159266685502369798665e-1,
        0.0,
        -8.84549479328286085344864962717e-1,
        9.24834003261792003115737966543e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.7037037037037037037037037037e-2,
        0.0,
        0.0,
        1.70828608729473871279604482173e-1,
        1.25467687566822425016691814123e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.7109375e-2,
        0.0,
        0.0,
        1.70252211019544039314978060272e-1,
        6.02165389804559606850219397283e-2,
        -1.7578125e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.70920001185047927108779319836e-2,
        0.0,
        0.0,
        1.70383925712239993810214054705e-1,
        1.07262030446373284651809199168e-1,
        -1.53194377486244017527936158236e-2,
        8.27378916381402288758473766002e-3,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        6.24110958716075717114429577812e-1,
        0.0,
        0.0,
        -3.36089262944694129406857109825e0,
        -8.68219346841726006818189891453e-1,
        2.75920996994467083049415600797e1,
        2.01540675504778934086186788979e1,
        -4.34898841810699588477366255144e1,
        0.0,
        0.0,
        0.0,
    ],
    [
        4.77662536438264365890433908527e-1,
        0.0,
        0.0,
        -2.48811461997166764192642586468e0,
        -5.90290826836842996371446475743e-1,
        2.12300514481811942347288949897e1,
        1.52792336328824235832596922938e1,
        -3.32882109689848629194453265587e1,
        -2.03312017085086261358222928593e-2,
        0.0,
        0.0,
    ],
    [
        -9.3714243008598732571704021658e-1,
        0.0,
        0.0,
        5.18637242884406370830023853209e0,
        1.09143734899672957818500254654e0,
        -8.14978701074692612513997267357e0,
        -1.85200656599969598641566180701e1,
        2.27394870993505042818970056734e1,
        2.49360555267965238987089396762e0,
        -3.0467644718982195003823669022e0,
        0.0,
    ],
    [
        2.27331014751653820792359768449e0,
        0.0,
        0.0,
        -1.05344954667372501984066689879e1,
        -2.00087205822486249909675718444e0,
        -1.79589318631187989172765950534e1,
        2.79488845294199600508499808837e1,
        -2.85899827713502369474065508674e0,
        -8.87285693353062954433549289258e0,
        1.23605671757943030647266201528e1,
        6.43392746015763530355970484046e-1,
    ],
];
/// The weights b_j (j = 1..12) of the eighth-order solution.
const B: [f64; 12] = [
    5.42937341165687622380535766363e-2,
    0.0,
    0.0,
    0.0,
    0.0,
    4.45031289275240888144113950566e0,
    1.89151789931450038304281599044e0,
    -5.8012039600105847814672114227e0,
    3.1116436695781989440891606237e-1,
    -1.52160949662516078556178806805e-1,
    2.01365400804030348374776537501e-1,
    4.47106157277725905176885569043e-2,
];

/// DOP853 from `z0` at the grid's first time along the step ends `ends`
/// (in the system's time), filling the grid from the continuous extension
/// after each step. A failed evaluation or state check ends the run with
/// its reason (no step is retried); steps that end before the grid's last
/// time leave the rest of it unfilled, which is an error.
pub(super) fn along<D: Dynamics<N>, const N: usize>(
    system: Scaled<'_, D, N>,
    z0: SVector<f64, N>,
    grid: &OutputTimes,
    output: &RefCell<GridOutput<N>>,
    ends: &[f64],
) -> Solved<N, D::Failure> {
    let mut system = system;
    let mut stats = StepStats::default();
    let finish = |error: Result<(), IntegrationFailure<D::Failure>>, stats: StepStats| {
        let mut out = output.borrow_mut();
        let mut stats = stats;
        stats.rhs_evals += out.extra_evals;
        Solved {
            zs: std::mem::take(&mut out.zs),
            stats,
            error,
        }
    };
    if grid.len() == 1 {
        return finish(Ok(()), stats);
    }
    let t0 = grid.t0_s();
    let mut k1 = match system.rate(t0, &z0) {
        Ok(rate) => rate,
        Err(failure) => {
            let error = Err(IntegrationFailure::Dynamics {
                t_s: t0,
                failure,
                stats,
            });
            return finish(error, stats);
        }
    };
    stats.rhs_evals += 1;
    output.borrow_mut().start(k1);
    let (mut t, mut z) = (t0, z0);
    let mut k = [SVector::<f64, N>::zeros(); 12];
    for &t1 in ends.iter().skip_while(|&&e| e <= t0) {
        let h = t1 - t;
        k[0] = k1;
        for s in 1..12 {
            let mut y = z;
            for (kj, &a) in k.iter().zip(&A[s - 1]).take(s) {
                if a != 0.0 {
                    y += kj * (h * a);
                }
            }
            let mut dz = SVector::zeros();
            system.system(t + C[s] * h, &y, &mut dz);
            k[s] = dz;
        }
        let mut z1 = z;
        for (kj, &b) in k.iter().zip(&B) {
            if b != 0.0 {
                z1 += kj * (h * b);
            }
        }
        let mut k13 = SVector::zeros();
        system.system(t1, &z1, &mut k13);
        stats.rhs_evals += 12;
        stats.accepted_steps += 1;
        if let Some((t_s, failure)) = system.failure.get() {
            // No smaller step is tried: the run along these steps fails.
            let error = Err(IntegrationFailure::Dynamics {
                t_s,
                failure,
                stats,
            });
            return finish(error, stats);
        }
        let stop = system.solout(t1, &z1, &k13);
        output.borrow_mut().steps_in_solve = 0;
        if system.stopped.get() {
            return finish(Ok(()), stats);
        }
        if system.stage_order.get() || (stop && !output.borrow().complete()) {
            return finish(Err(IntegrationFailure::SolverStages { t_s: t1 }), stats);
        }
        if output.borrow().complete() {
            return finish(Ok(()), stats);
        }
        (t, z, k1) = (t1, z1, k13);
    }
    finish(Err(IntegrationFailure::StepsEnded { t_s: t }), stats)
}
