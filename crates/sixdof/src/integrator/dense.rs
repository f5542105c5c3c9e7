//! DOP853's continuous extension of order 7, rebuilt from the stages that
//! ode_solvers evaluates, so that one solve covers the whole output grid.
//!
//! ode_solvers 0.6.2 computes DOP853's steps correctly but its dense output
//! is not accurate (see the parent module). Hairer's continuous extension
//! (Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*,
//! §II.6, with the coefficients of Hairer's `dop853.f`) needs only what the
//! step already computed — the twelve stage derivatives k1..k12 and the
//! derivative k13 = f(y1) at the step's end — and three more evaluations
//! k14..k16 at interior points of the step:
//!
//! y(t0 + θh) = y0 + θ (F0 + (1-θ) (F1 + θ (F2 + (1-θ) (F3 + θ (F4 + (1-θ) (F5 + θ F6))))))
//!
//! with F0 = Δy, F1 = h k1 - Δy, F2 = 2Δy - h (k1 + k13) and
//! F3..F6 = h Σ_j d_ij k_j. The error of this polynomial is of order h^8 on
//! the step, like the step's own, so grid points between step ends are as
//! accurate as the ends.
//!
//! The wrapper sees every evaluation the solver asks for (they pass through
//! its right-hand side) and every accepted step (through `solout`). In
//! ode_solvers 0.6.2 an attempted step evaluates stages 2 to 12 in order, and
//! an accepted one then evaluates k13 at its end before calling `solout`; so
//! at `solout` the last twelve evaluations are stages 2..12 and k13, and k1
//! is the k13 of the step before. [`StageLog`] keeps the last twelve; each
//! accepted step checks their times against t0 + c_i h before using them, so
//! a solver that evaluated in another order would be reported, never
//! interpolated silently.

// The coefficients are written with the digits they are published with;
// the compiler rounds each to the nearest f64.
#![allow(clippy::excessive_precision)]

use flight::OutputTimes;
use nalgebra::SVector;

/// The nodes c_i of stages 1 to 16 (stages 14-16 are the continuous
/// extension's).
pub(super) const C: [f64; 16] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
];

/// The rows a_14,j, a_15,j and a_16,j (j = 1..15) of the extra stages.
const A_EXTRA: [[f64; 15]; 3] = [
    [
        5.61675022830479523392909219681e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        2.53500210216624811088794765333e-1,
        -2.46239037470802489917441475441e-1,
        -1.24191423263816360469010140626e-1,
        1.5329179827876569731206322685e-1,
        8.20105229563468988491666602057e-3,
        7.56789766054569976138603589584e-3,
        -8.298e-3,
        0.0,
        0.0,
    ],
    [
        3.18346481635021405060768473261e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        2.83009096723667755288322961402e-2,
        5.35419883074385676223797384372e-2,
        -5.49237485713909884646569340306e-2,
        0.0,
        0.0,
        -1.08347328697249322858509316994e-4,
        3.82571090835658412954920192323e-4,
        -3.40465008687404560802977114492e-4,
        1.41312443674632500278074618366e-1,
        0.0,
    ],
    [
        -4.28896301583791923408573538692e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        -4.69762141536116384314449447206,
        7.68342119606259904184240953878,
        4.06898981839711007970213554331,
        3.56727187455281109270669543021e-1,
        0.0,
        0.0,
        0.0,
        -1.39902416515901462129418009734e-3,
        2.9475147891527723389556272149,
        -9.15095847217987001081870187138,
    ],
];

/// The coefficients d_ij (i = 4..7, j = 1..16) of F3..F6.
const D: [[f64; 16]; 4] = [
    [
        -0.84289382761090128651353491142e1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.56671495351937776962531783590,
        -0.30689499459498916912797304727e1,
        0.23846676565120698287728149680e1,
        0.21170345824450282767155149946e1,
        -0.87139158377797299206789907490,
        0.22404374302607882758541771650e1,
        0.63157877876946881815570249290,
        -0.88990336451333310820698117400e-1,
        0.18148505520854727256656404962e2,
        -0.91946323924783554000451984436e1,
        -0.44360363875948939664310572000e1,
    ],
    [
        0.10427508642579134603413151009e2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.24228349177525818288430175319e3,
        0.16520045171727028198505394887e3,
        -0.37454675472269020279518312152e3,
        -0.22113666853125306036270938578e2,
        0.77334326684722638389603898808e1,
        -0.30674084731089398182061213626e2,
        -0.93321305264302278729567221706e1,
        0.15697238121770843886131091075e2,
        -0.31139403219565177677282850411e2,
        -0.93529243588444783865713862664e1,
        0.35816841486394083752465898540e2,
    ],
    [
        0.19985053242002433820987653617e2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.38703730874935176555105901742e3,
        -0.18917813819516756882830838328e3,
        0.52780815920542364900561016686e3,
        -0.11573902539959630126141871134e2,
        0.68812326946963000169666922661e1,
        -0.10006050966910838403183860980e1,
        0.77771377980534432092869265740,
        -0.27782057523535084065932004339e1,
        -0.60196695231264120758267380846e2,
        0.84320405506677161018159903784e2,
        0.11992291136182789328035130030e2,
    ],
    [
        -0.25693933462703749003312586129e2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.15418974869023643374053993627e3,
        -0.23152937917604549567536039109e3,
        0.35763911791061412378285349910e3,
        0.93405324183624310003907691704e2,
        -0.37458323136451633156875139351e2,
        0.10409964950896230045147246184e3,
        0.29840293426660503123344363579e2,
        -0.43533456590011143754432175058e2,
        0.96324553959188282948394950600e2,
        -0.39177261675615439165231486172e2,
        -0.14972683625798562581422125276e3,
    ],
];

/// The last twelve right-hand-side evaluations the solver asked for, as
/// (time, derivative), in a ring.
#[derive(Debug, Clone)]
pub(super) struct StageLog<const N: usize> {
    times: [f64; 12],
    rates: [SVector<f64, N>; 12],
    /// Where the next evaluation goes (the oldest entry).
    next: usize,
}

impl<const N: usize> StageLog<N> {
    pub(super) fn new() -> Self {
        Self {
            times: [f64::NAN; 12],
            rates: [SVector::zeros(); 12],
            next: 0,
        }
    }

    pub(super) fn push(&mut self, t: f64, rate: &SVector<f64, N>) {
        self.times[self.next] = t;
        self.rates[self.next] = *rate;
        self.next = (self.next + 1) % 12;
    }

    /// The i-th oldest of the twelve (0 the oldest).
    fn get(&self, i: usize) -> (f64, &SVector<f64, N>) {
        let j = (self.next + i) % 12;
        (self.times[j], &self.rates[j])
    }
}

/// The stages did not come in the order this module was written for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct StageOrder;

/// Checks that the log holds the stages of the step [t0, t1]: the times of
/// its first eleven entries are the stage times t0 + c_i h of stages 2..12
/// (stage 12 may be logged at t0: ode_solvers 0.6.2 has c12 = 0, which an
/// autonomous system does not feel), and its last entry is k13 = `rate1`
/// at t1.
fn check_log<const N: usize>(
    log: &StageLog<N>,
    t0: f64,
    (t1, rate1): (f64, &SVector<f64, N>),
) -> Result<(), StageOrder> {
    let h = t1 - t0;
    let close = |t: f64, expected: f64| (t - expected).abs() <= 1e-12 * (t0.abs() + h.abs());
    for i in 0..11 {
        let (t, _) = log.get(i);
        let stage = i + 1;
        if !(close(t, t0 + C[stage] * h) || (stage == 11 && close(t, t0))) {
            return Err(StageOrder);
        }
    }
    let (t, rate) = log.get(11);
    if t != t1 || rate != rate1 {
        return Err(StageOrder);
    }
    Ok(())
}

/// One accepted step, [t0, t0 + h], with everything its continuous extension
/// needs: filled in place (the run keeps one), so that no step copies its
/// stages unless it holds a grid point.
pub(super) struct Step<const N: usize> {
    pub(super) t0: f64,
    pub(super) h: f64,
    pub(super) y0: SVector<f64, N>,
    pub(super) y1: SVector<f64, N>,
    /// k1 .. k13 (k13 = f(y1)); k14 .. k16 once [`Step::extend`] ran.
    k: [SVector<f64, N>; 16],
}

impl<const N: usize> Step<N> {
    fn empty() -> Self {
        Self {
            t0: 0.0,
            h: 0.0,
            y0: SVector::zeros(),
            y1: SVector::zeros(),
            k: [SVector::zeros(); 16],
        }
    }

    /// The step from (t0, y0, k1 = f(y0)) to (t1, y1, k13 = f(y1)), its
    /// stages 2..12 from the log (checked by [`check_log`]).
    fn fill(
        &mut self,
        log: &StageLog<N>,
        (t0, y0, rate0): (f64, &SVector<f64, N>, &SVector<f64, N>),
        (t1, y1, rate1): (f64, &SVector<f64, N>, &SVector<f64, N>),
    ) {
        self.t0 = t0;
        self.h = t1 - t0;
        self.y0 = *y0;
        self.y1 = *y1;
        self.k[0] = *rate0;
        for i in 0..11 {
            self.k[i + 1] = *log.get(i).1;
        }
        self.k[12] = *rate1;
    }

    /// The three extra stages k14..k16, evaluated by `rate`, and the
    /// continuous extension, written into `out`.
    pub(super) fn extend<E>(
        &mut self,
        mut rate: impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
        out: &mut Interpolant<N>,
    ) -> Result<(), E> {
        for (row, a) in A_EXTRA.iter().enumerate() {
            let stage = 13 + row;
            let mut sum = SVector::<f64, N>::zeros();
            for (kj, &aj) in self.k.iter().zip(a).take(stage) {
                if aj != 0.0 {
                    sum += kj * aj;
                }
            }
            self.k[stage] = rate(self.t0 + C[stage] * self.h, &(self.y0 + sum * self.h))?;
        }
        let dy = self.y1 - self.y0;
        let h = self.h;
        let f = &mut out.f;
        f[0] = dy;
        f[1] = self.k[0] * h - dy;
        f[2] = dy * 2.0 - (self.k[0] + self.k[12]) * h;
        for (fi, d) in f[3..].iter_mut().zip(&D) {
            let mut sum = SVector::<f64, N>::zeros();
            for (kj, &dj) in self.k.iter().zip(d) {
                if dj != 0.0 {
                    sum += kj * dj;
                }
            }
            *fi = sum * h;
        }
        out.t0 = self.t0;
        out.h = h;
        out.y0 = self.y0;
        Ok(())
    }
}

/// The continuous extension on one step.
pub(super) struct Interpolant<const N: usize> {
    t0: f64,
    h: f64,
    y0: SVector<f64, N>,
    f: [SVector<f64, N>; 7],
}

impl<const N: usize> Interpolant<N> {
    fn empty() -> Self {
        Self {
            t0: 0.0,
            h: 0.0,
            y0: SVector::zeros(),
            f: [SVector::zeros(); 7],
        }
    }

    /// y(t), t in the step.
    pub(super) fn at(&self, t: f64) -> SVector<f64, N> {
        let theta = (t - self.t0) / self.h;
        let theta1 = 1.0 - theta;
        let f = &self.f;
        let inner = f[5] + f[6] * theta;
        let inner = f[4] + inner * theta1;
        let inner = f[3] + inner * theta;
        let inner = f[2] + inner * theta1;
        let inner = f[1] + inner * theta;
        let inner = f[0] + inner * theta1;
        self.y0 + inner * theta
    }
}

/// Most accepted steps in one ode_solvers solve: it keeps every step's state
/// (its sparse output), so a long run is solved in pieces of this many steps,
/// each restarted from the last one's end with its last step size. That
/// bounds the solver's memory at about 8192 states whatever `max_steps` is.
pub(super) const STEPS_PER_SOLVE: u32 = 8192;

/// Why the output could not follow an accepted step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Stop<E> {
    /// The stages were not those of the step (see [`StageOrder`]).
    StageOrder,
    /// An extra stage could not be evaluated.
    Rate(f64, E),
}

/// The grid output of a run under way: the last accepted point and the
/// states on the grid points reached so far.
pub(super) struct GridOutput<const N: usize> {
    pub(super) log: StageLog<N>,
    /// The last accepted (t, y, f(y)).
    last: (f64, SVector<f64, N>, SVector<f64, N>),
    grid: OutputTimes,
    /// One state per grid point reached.
    pub(super) zs: Vec<SVector<f64, N>>,
    /// Evaluations for the extra stages.
    pub(super) extra_evals: u64,
    /// Accepted steps in the current solve.
    pub(super) steps_in_solve: u32,
    /// The last accepted step's size.
    pub(super) last_h: f64,
    /// The step being interpolated and its continuous extension (kept, so
    /// that no step moves them).
    step: Step<N>,
    interpolant: Interpolant<N>,
    /// Every accepted step's end, when the run records its steps.
    pub(super) record: Option<Vec<f64>>,
}

impl<const N: usize> GridOutput<N> {
    /// Starts at the grid's first point with y0 (f(y0) is given by
    /// [`Self::start`]).
    pub(super) fn new(grid: &OutputTimes, y0: SVector<f64, N>) -> Self {
        let mut zs = Vec::with_capacity(grid.len());
        zs.push(y0);
        Self {
            log: StageLog::new(),
            last: (grid.t0_s(), y0, SVector::zeros()),
            grid: grid.clone(),
            zs,
            extra_evals: 0,
            steps_in_solve: 0,
            last_h: 0.0,
            step: Step::empty(),
            interpolant: Interpolant::empty(),
            record: None,
        }
    }

    /// f(y0), the first step's k1.
    pub(super) fn start(&mut self, rate0: SVector<f64, N>) {
        self.last.2 = rate0;
    }

    /// The last accepted time and state.
    pub(super) fn last(&self) -> (f64, SVector<f64, N>) {
        (self.last.0, self.last.1)
    }

    /// Whether every grid point has its state.
    pub(super) fn complete(&self) -> bool {
        self.zs.len() == self.grid.len()
    }

    /// Takes the accepted step to (t1, y1, f(y1)): fills the grid points in
    /// (t0, t1] from the continuous extension (a point within a few
    /// rounding errors of t1 takes y1 itself), evaluating the extra stages
    /// by `rate` only if the step holds a grid point.
    pub(super) fn accept<E>(
        &mut self,
        (t1, y1, rate1): (f64, &SVector<f64, N>, &SVector<f64, N>),
        mut rate: impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
    ) -> Result<(), Stop<E>> {
        let t0 = self.last.0;
        check_log(&self.log, t0, (t1, rate1)).map_err(|StageOrder| Stop::StageOrder)?;
        let h = t1 - t0;
        let at_end = 4.0 * f64::EPSILON * t1.abs().max(h.abs());
        let mut extended = false;
        while self.zs.len() < self.grid.len() {
            let t = self.grid.time(self.zs.len());
            if (t - t1).abs() <= at_end {
                self.zs.push(*y1);
            } else if t < t1 {
                if !extended {
                    let (_, y0, rate0) = &self.last;
                    self.step.fill(&self.log, (t0, y0, rate0), (t1, y1, rate1));
                    let mut last_t = t0;
                    let counted = |t: f64, y: &SVector<f64, N>| {
                        last_t = t;
                        rate(t, y)
                    };
                    self.extra_evals += 3;
                    self.step
                        .extend(counted, &mut self.interpolant)
                        .map_err(|e| Stop::Rate(last_t, e))?;
                    extended = true;
                }
                self.zs.push(self.interpolant.at(t));
            } else {
                break;
            }
        }
        self.last = (t1, *y1, *rate1);
        self.last_h = h;
        if let Some(ends) = &mut self.record {
            ends.push(t1);
        }
        self.steps_in_solve += 1;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On a quadrature y' = g(t) the stages are k_i = g(t0 + c_i h), and a
    /// continuous extension of order 7 integrates every polynomial g of
    /// degree up to 6 exactly at every θ (its quadrature conditions
    /// Σ b_i(θ) c_i^(q-1) = θ^q / q for q = 1..7).
    #[test]
    fn dop853_continuous_extension_is_exact_for_degree_six_quadratures() {
        let (t0, h) = (0.3, 0.7);
        for degree in 0..=6 {
            let g = |t: f64| SVector::<f64, 1>::new((t - t0).powi(degree));
            let y = |t: f64| (t - t0).powi(degree + 1) / f64::from(degree + 1);
            let mut k = [SVector::<f64, 1>::zeros(); 16];
            for (i, ki) in k.iter_mut().enumerate().take(13) {
                *ki = g(t0 + C[i] * h);
            }
            let mut step = Step {
                t0,
                h,
                y0: SVector::<f64, 1>::new(y(t0)),
                y1: SVector::<f64, 1>::new(y(t0 + h)),
                k,
            };
            let mut interp = Interpolant::empty();
            step.extend(|t, _y| Ok::<_, ()>(g(t)), &mut interp).unwrap();
            for i in 0..=10 {
                let t = t0 + h * f64::from(i) / 10.0;
                let err = (interp.at(t)[0] - y(t)).abs();
                assert!(err < 1e-14, "degree {degree}, t = {t}: error {err:e}");
            }
        }
    }

    /// Degree 7 is the first the extension does not integrate exactly: the
    /// test above could fail.
    #[test]
    fn dop853_continuous_extension_is_not_exact_for_degree_seven() {
        let (t0, h) = (0.0, 1.0);
        let g = |t: f64| SVector::<f64, 1>::new(t.powi(7));
        let mut k = [SVector::<f64, 1>::zeros(); 16];
        for (i, ki) in k.iter_mut().enumerate().take(13) {
            *ki = g(C[i]);
        }
        let mut step = Step {
            t0,
            h,
            y0: SVector::<f64, 1>::new(0.0),
            y1: SVector::<f64, 1>::new(1.0 / 8.0),
            k,
        };
        let mut interp = Interpolant::empty();
        step.extend(|t, _y| Ok::<_, ()>(g(t)), &mut interp).unwrap();
        let err = (interp.at(0.5)[0] - 0.5f64.powi(8) / 8.0).abs();
        assert!(err > 1e-8, "error {err:e}");
    }
}
