//! Fitting the tricyclic motion to an angle history: the modes and arms
//! that best explain measured angles (docs/model.md §19).
//!
//! The model is
//!
//! ```text
//! xi(t) = K1 e^{m1 tau} + K2 e^{m2 tau} + K3 e^{i p tau} + K0,
//! m_j = lambda_j + i w_j,    tau = t - t_epoch
//! ```
//!
//! (the arms are those at the epoch, the first time of the history). Each
//! observation gives beta = Re xi, alpha = Im xi or both, so a history in
//! which one angle is missing at some times is fitted on what is there.
//!
//! The arms enter linearly once the roots are fixed, so for given
//! theta = (lambda1, w1, lambda2, w2, p) they are the linear least-squares
//! solution (variable projection); only theta is iterated, by
//! Levenberg-Marquardt on the projected residual with Kaufman's Jacobian
//! -P(D) (the derivative of the model with the arms held, projected off the
//! arms' columns). Everything is written on fixed-size nalgebra matrices:
//! five nonlinear and eight linear unknowns do not need a least-squares
//! crate, and the fit allocates nothing per iteration. p is held at the
//! given spin unless [`FitOptions::fit_spin`]. The trim arm K3 and the
//! constant K0 can each be left out.
//!
//! Uncertainties: at the solution the covariance of all thirteen parameters
//! is s^2 (J^T J)^{-1} with the full Jacobian J = -[D, B] and the residual
//! variance s^2 = SSR / (angles - unknowns); its root block is the variable
//! projection's. The condition number is that of J with its columns scaled
//! to unit length.

use nalgebra::{SMatrix, SVector, SymmetricEigen};
use num_complex::Complex64;
use thiserror::Error;

/// What the fit includes besides the two modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FitTerms {
    /// The trim arm K3 e^{ipt}.
    pub trim: bool,
    /// The constant arm K0 (yaw of repose).
    pub repose: bool,
}

impl Default for FitTerms {
    fn default() -> Self {
        Self {
            trim: true,
            repose: true,
        }
    }
}

/// How to fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FitOptions {
    /// The arms besides the modes.
    pub terms: FitTerms,
    /// Fit the spin p too (with the trim arm only: p enters nothing else).
    pub fit_spin: bool,
}

/// One measured point of an angle history: the time and whichever of the
/// two angles were measured (rad, non-rolling frame, xi = beta + i alpha).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// t (s).
    pub t_s: f64,
    /// beta = Re xi (rad), if measured.
    pub beta_rad: Option<f64>,
    /// alpha = Im xi (rad), if measured.
    pub alpha_rad: Option<f64>,
}

impl Observation {
    /// Both angles of xi at t.
    pub fn complete(t_s: f64, xi: Complex64) -> Self {
        Self {
            t_s,
            beta_rad: Some(xi.re),
            alpha_rad: Some(xi.im),
        }
    }

    /// How many angles the point holds (0 to 2).
    pub fn angles(&self) -> usize {
        usize::from(self.beta_rad.is_some()) + usize::from(self.alpha_rad.is_some())
    }
}

/// Number of fitted parameters when everything is free.
pub const PARAMETERS: usize = 13;

/// A fitted parameter, in the order of [`Fit::values`] and
/// [`Fit::covariance`]: the root parameters, the spin, then each arm's
/// beta (real) and alpha (imaginary) part.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Parameter {
    /// lambda1 = Re m1 (1/s).
    Lambda1,
    /// w1 = Im m1 (rad/s).
    Omega1,
    /// lambda2 = Re m2 (1/s).
    Lambda2,
    /// w2 = Im m2 (rad/s).
    Omega2,
    /// p (rad/s).
    Spin,
    /// Re K1 (rad).
    K1Beta,
    /// Im K1 (rad).
    K1Alpha,
    /// Re K2 (rad).
    K2Beta,
    /// Im K2 (rad).
    K2Alpha,
    /// Re K3 (rad).
    K3Beta,
    /// Im K3 (rad).
    K3Alpha,
    /// Re K0 (rad).
    K0Beta,
    /// Im K0 (rad).
    K0Alpha,
}

impl Parameter {
    /// Every parameter, in index order.
    pub const ALL: [Parameter; PARAMETERS] = [
        Parameter::Lambda1,
        Parameter::Omega1,
        Parameter::Lambda2,
        Parameter::Omega2,
        Parameter::Spin,
        Parameter::K1Beta,
        Parameter::K1Alpha,
        Parameter::K2Beta,
        Parameter::K2Alpha,
        Parameter::K3Beta,
        Parameter::K3Alpha,
        Parameter::K0Beta,
        Parameter::K0Alpha,
    ];

    /// The index in [`Fit::values`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            Parameter::Lambda1 => "lambda1",
            Parameter::Omega1 => "w1",
            Parameter::Lambda2 => "lambda2",
            Parameter::Omega2 => "w2",
            Parameter::Spin => "p",
            Parameter::K1Beta => "Re K1",
            Parameter::K1Alpha => "Im K1",
            Parameter::K2Beta => "Re K2",
            Parameter::K2Alpha => "Im K2",
            Parameter::K3Beta => "Re K3",
            Parameter::K3Alpha => "Im K3",
            Parameter::K0Beta => "Re K0",
            Parameter::K0Alpha => "Im K0",
        }
    }
}

/// Where the iteration started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// The roots the caller gave (the case's theory).
    Given,
    /// The roots estimated from the data ([`estimate_roots`]).
    Data,
}

/// Why a history cannot be fitted.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitError {
    /// Fewer angles than unknowns.
    #[error(
        "{angles} measured angles cannot determine the fit's {unknowns} unknowns: give more points than half that"
    )]
    TooFew {
        /// Angles (beta and alpha values) in the history.
        angles: usize,
        /// Unknowns of the fit.
        unknowns: usize,
    },
    /// A time or angle is NaN or infinite.
    #[error("point {index} of the history is not finite")]
    NotFinite {
        /// Index of the point (from 0).
        index: usize,
    },
    /// Times do not increase.
    #[error("the history's times must increase: point {index} is not later than the one before")]
    NotIncreasing {
        /// Index of the point (from 0).
        index: usize,
    },
    /// The spin is not finite.
    #[error("the spin p must be finite, got {0}")]
    Spin(f64),
    /// No start: none given and none estimated from the data.
    #[error(
        "no start for the roots: none was given and the data are too few or too irregular for a frequency estimate"
    )]
    NoStart,
    /// The arms are not determined.
    #[error(
        "the history does not determine the arms (their least squares is singular: two modes at one frequency, or with p = 0 the trim and repose arms are one constant; leave one out)"
    )]
    Degenerate,
}

/// The fitted motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// m1 = lambda1 + i w1 (1/s): the faster mode, nutation.
    pub m1: Complex64,
    /// m2 = lambda2 + i w2 (1/s): the slower mode, precession.
    pub m2: Complex64,
    /// p (rad/s): fitted or as given.
    pub p_rad_s: f64,
    /// The arms K1, K2, K3, K0 at the epoch (rad; 0 where left out).
    pub arms: [Complex64; 4],
    /// The epoch t_epoch (s): the first time of the history.
    pub epoch_s: f64,
    /// Covariance of the parameters in [`Parameter`] order (zero rows for
    /// those held or left out); `None` when J^T J is singular.
    pub covariance: Option<SMatrix<f64, PARAMETERS, PARAMETERS>>,
    /// Which parameters were fitted.
    pub free: [bool; PARAMETERS],
    /// Root mean square over the points of |xi_data - xi_fit| (rad).
    pub residual_rms: f64,
    /// Points fitted.
    pub points: usize,
    /// Angles fitted (two per complete point).
    pub angles: usize,
    /// Condition number of the column-scaled Jacobian (`None`: singular).
    pub condition_number: Option<f64>,
    /// Levenberg-Marquardt iterations taken.
    pub iterations: usize,
    /// Where the iteration started.
    pub start: Start,
    /// Sum of squared residuals (rad^2).
    pub ssr: f64,
}

impl Fit {
    /// Every parameter's value, in [`Parameter`] order.
    pub fn values(&self) -> [f64; PARAMETERS] {
        let [k1, k2, k3, k0] = self.arms;
        [
            self.m1.re,
            self.m1.im,
            self.m2.re,
            self.m2.im,
            self.p_rad_s,
            k1.re,
            k1.im,
            k2.re,
            k2.im,
            k3.re,
            k3.im,
            k0.re,
            k0.im,
        ]
    }

    /// A parameter's standard error (0 for one held; `None` when the
    /// covariance is undefined).
    pub fn se(&self, p: Parameter) -> Option<f64> {
        let c = self.covariance.as_ref()?;
        let v = c[(p.index(), p.index())];
        (v >= 0.0 && v.is_finite()).then(|| v.sqrt())
    }

    /// Standard errors of (lambda1, w1, lambda2, w2) (NaN when undefined).
    pub fn root_se(&self) -> [f64; 4] {
        [
            Parameter::Lambda1,
            Parameter::Omega1,
            Parameter::Lambda2,
            Parameter::Omega2,
        ]
        .map(|p| self.se(p).unwrap_or(f64::NAN))
    }

    /// The correlation of two fitted parameters.
    pub fn correlation(&self, a: Parameter, b: Parameter) -> Option<f64> {
        let c = self.covariance.as_ref()?;
        let (i, j) = (a.index(), b.index());
        let den = (c[(i, i)] * c[(j, j)]).sqrt();
        (self.free[i] && self.free[j] && den > 0.0 && den.is_finite()).then(|| c[(i, j)] / den)
    }

    /// The pairs of fitted parameters correlated beyond `threshold` in
    /// size, with their correlation, in index order.
    pub fn correlated(&self, threshold: f64) -> Vec<(Parameter, Parameter, f64)> {
        let mut out = Vec::new();
        for (n, &a) in Parameter::ALL.iter().enumerate() {
            for &b in &Parameter::ALL[n + 1..] {
                if let Some(r) = self.correlation(a, b)
                    && r.abs() > threshold
                {
                    out.push((a, b, r));
                }
            }
        }
        out
    }

    /// The fitted xi at time t (rad).
    pub fn xi(&self, t_s: f64) -> Complex64 {
        let b = basis(t_s - self.epoch_s, self.m1, self.m2, self.p_rad_s);
        (0..4).map(|j| b[j] * self.arms[j]).sum()
    }

    /// The propagated standard error of a function `f` of the parameters:
    /// sqrt(g^T C g) with g its gradient by central differences (`None`
    /// when the covariance or f is undefined).
    pub fn propagate(&self, f: impl Fn(&[f64; PARAMETERS]) -> f64) -> Option<f64> {
        let c = self.covariance.as_ref()?;
        let x = self.values();
        let mut g = SVector::<f64, PARAMETERS>::zeros();
        for i in 0..PARAMETERS {
            if !self.free[i] {
                continue;
            }
            let se = c[(i, i)].max(0.0).sqrt();
            let h = (1e-4 * se).max(1e-9 * x[i].abs()).max(1e-300);
            let (mut up, mut down) = (x, x);
            up[i] += h;
            down[i] -= h;
            g[i] = (f(&up) - f(&down)) / (2.0 * h);
        }
        let v = (g.transpose() * c * g)[(0, 0)];
        (v.is_finite() && v >= 0.0).then(|| v.sqrt())
    }
}

/// How often [`Problem::fill_basis`] takes the exponentials afresh.
const BASIS_ANCHOR: usize = 16;

/// The basis functions at tau = t - t_epoch: e^{m1 tau}, e^{m2 tau},
/// e^{i p tau}, 1.
fn basis(tau: f64, m1: Complex64, m2: Complex64, p: f64) -> [Complex64; 4] {
    [
        (m1 * tau).exp(),
        (m2 * tau).exp(),
        Complex64::from_polar(1.0, p * tau),
        Complex64::new(1.0, 0.0),
    ]
}

/// The linear least-squares arms K1, K2, K3, K0 of `xi` at `times` for
/// fixed roots `m1`, `m2` and spin `p` (0 where `terms` leaves an arm
/// out; arms at t = times[0]), or `None` when they are not determined.
pub fn arms(
    times: &[f64],
    xi: &[Complex64],
    (m1, m2): (Complex64, Complex64),
    p: f64,
    terms: FitTerms,
) -> Option<[Complex64; 4]> {
    let obs: Vec<Observation> = times
        .iter()
        .zip(xi)
        .map(|(&t, &z)| Observation::complete(t, z))
        .collect();
    let problem = Problem::new(
        &obs,
        FitOptions {
            terms,
            fit_spin: false,
        },
    );
    let theta = Theta::new(m1.re, m1.im, m2.re, m2.im, p);
    problem
        .project(&theta, &mut Vec::with_capacity(obs.len()))
        .map(|(c, _)| problem.arms_of(&c))
}

/// theta = (lambda1, w1, lambda2, w2, p).
type Theta = SVector<f64, 5>;
/// The arms as eight reals: (Re K1, Im K1, ..., Re K0, Im K0).
type Linear = SVector<f64, 8>;

/// The least-squares problem of one history.
struct Problem<'a> {
    obs: &'a [Observation],
    epoch: f64,
    options: FitOptions,
    /// Which of the eight linear unknowns are in the model.
    linear_used: [bool; 8],
    /// Sum of the squared angles: the data's scale.
    scale: f64,
}

/// The model's sums at one theta: what an iteration and the covariance need.
struct Evaluation {
    /// Arms.
    c: Linear,
    /// Sum of squared residuals.
    ssr: f64,
    /// B^T B.
    gram: SMatrix<f64, 8, 8>,
    /// D^T D.
    dd: SMatrix<f64, 5, 5>,
    /// B^T D.
    bd: SMatrix<f64, 8, 5>,
    /// D^T r.
    dr: Theta,
}

/// The rows of the design matrix for one observation's basis: the beta
/// (real part) row and the alpha (imaginary part) row.
fn rows(b: &[Complex64; 4]) -> (Linear, Linear) {
    let mut beta = Linear::zeros();
    let mut alpha = Linear::zeros();
    for j in 0..4 {
        beta[2 * j] = b[j].re;
        beta[2 * j + 1] = -b[j].im;
        alpha[2 * j] = b[j].im;
        alpha[2 * j + 1] = b[j].re;
    }
    (beta, alpha)
}

impl<'a> Problem<'a> {
    fn new(obs: &'a [Observation], options: FitOptions) -> Self {
        let t = options.terms;
        Self {
            obs,
            epoch: obs.first().map_or(0.0, |o| o.t_s),
            options,
            linear_used: [true, true, true, true, t.trim, t.trim, t.repose, t.repose],
            scale: obs
                .iter()
                .map(|o| o.beta_rad.unwrap_or(0.0).powi(2) + o.alpha_rad.unwrap_or(0.0).powi(2))
                .sum(),
        }
    }

    fn spin_free(&self) -> bool {
        self.options.fit_spin && self.options.terms.trim
    }

    /// The basis at every observation, with the unused arms' functions 0,
    /// into `out`.
    ///
    /// Between observations a constant time step apart (the usual grid) the
    /// exponentials advance by multiplication, e^{m tau_k} = e^{m tau_k-1}
    /// e^{m dtau}, and are taken afresh every [`BASIS_ANCHOR`] points and
    /// wherever the step changes: the products' rounding then stays below
    /// 16 roundings (2e-15 of each function), far inside any fit's
    /// uncertainty, for a third of the exponentials' cost.
    fn fill_basis(&self, theta: &Theta, out: &mut Vec<[Complex64; 4]>) {
        let m1 = Complex64::new(theta[0], theta[1]);
        let m2 = Complex64::new(theta[2], theta[3]);
        let p = theta[4];
        let zero = Complex64::new(0.0, 0.0);
        out.clear();
        let mut last: Option<(f64, [Complex64; 4])> = None;
        // The step's factors, for the step they were taken for.
        let mut step: Option<(f64, [Complex64; 4])> = None;
        for (k, o) in self.obs.iter().enumerate() {
            let tau = o.t_s - self.epoch;
            let b = match last {
                Some((prev, b)) if k % BASIS_ANCHOR != 0 => {
                    let dtau = tau - prev;
                    let factors = match step {
                        Some((d, f)) if d.to_bits() == dtau.to_bits() => f,
                        _ => {
                            let f = basis(dtau, m1, m2, p);
                            step = Some((dtau, f));
                            f
                        }
                    };
                    [
                        b[0] * factors[0],
                        b[1] * factors[1],
                        b[2] * factors[2],
                        b[3],
                    ]
                }
                _ => basis(tau, m1, m2, p),
            };
            last = Some((tau, b));
            let mut used = b;
            if !self.options.terms.trim {
                used[2] = zero;
            }
            if !self.options.terms.repose {
                used[3] = zero;
            }
            out.push(used);
        }
    }

    fn arms_of(&self, c: &Linear) -> [Complex64; 4] {
        std::array::from_fn(|j| Complex64::new(c[2 * j], c[2 * j + 1]))
    }

    /// The arms at theta by linear least squares, and B^T B; `None` when
    /// they are not determined or not finite. `basis` receives each
    /// observation's basis functions, for [`Self::evaluate`].
    ///
    /// A complete point's two real rows add up to the complex products
    /// conj(b_i) b_j and conj(b_j) y (module docs), so those are summed in
    /// complex form (ten products instead of 128) and expanded at the end;
    /// a point with one angle adds its real row.
    fn project(
        &self,
        theta: &Theta,
        basis: &mut Vec<[Complex64; 4]>,
    ) -> Option<(Linear, SMatrix<f64, 8, 8>)> {
        let zero = Complex64::new(0.0, 0.0);
        let mut h = [[zero; 4]; 4];
        let mut hy = [zero; 4];
        let mut gram = SMatrix::<f64, 8, 8>::zeros();
        let mut bty = Linear::zeros();
        self.fill_basis(theta, basis);
        for (o, &b) in self.obs.iter().zip(basis.iter()) {
            match (o.beta_rad, o.alpha_rad) {
                (Some(beta), Some(alpha)) => {
                    let y = Complex64::new(beta, alpha);
                    for i in 0..4 {
                        let ci = b[i].conj();
                        hy[i] += ci * y;
                        for j in i..4 {
                            h[i][j] += ci * b[j];
                        }
                    }
                }
                (beta, alpha) => {
                    let (beta_row, alpha_row) = rows(&b);
                    if let Some(y) = beta {
                        gram.ger(1.0, &beta_row, &beta_row, 1.0);
                        bty.axpy(y, &beta_row, 1.0);
                    }
                    if let Some(y) = alpha {
                        gram.ger(1.0, &alpha_row, &alpha_row, 1.0);
                        bty.axpy(y, &alpha_row, 1.0);
                    }
                }
            }
        }
        for i in 0..4 {
            for j in 0..4 {
                let z = if i <= j { h[i][j] } else { h[j][i].conj() };
                gram[(2 * i, 2 * j)] += z.re;
                gram[(2 * i, 2 * j + 1)] -= z.im;
                gram[(2 * i + 1, 2 * j)] += z.im;
                gram[(2 * i + 1, 2 * j + 1)] += z.re;
            }
            bty[2 * i] += hy[i].re;
            bty[2 * i + 1] += hy[i].im;
        }
        for (i, &used) in self.linear_used.iter().enumerate() {
            if !used {
                gram[(i, i)] = 1.0;
            }
        }
        let c = solve_scaled(&gram, &bty)?;
        c.iter().all(|v| v.is_finite()).then_some((c, gram))
    }

    /// Everything at theta: arms, residual, and the sums of the Jacobian
    /// (complete points in complex form, as in [`Self::project`]:
    /// D^T D = sum Re(conj(d_k) d_l), B^T D from sum conj(b_j) d_k,
    /// D^T r = sum Re(conj(d_k) r)).
    fn evaluate(&self, theta: &Theta, basis: &mut Vec<[Complex64; 4]>) -> Option<Evaluation> {
        let (c, gram) = self.project(theta, basis)?;
        let k = self.arms_of(&c);
        let spin_free = self.spin_free();
        let zero = Complex64::new(0.0, 0.0);
        let mut e = Evaluation {
            c,
            ssr: 0.0,
            gram,
            dd: SMatrix::zeros(),
            bd: SMatrix::zeros(),
            dr: Theta::zeros(),
        };
        let mut bdc = [[zero; 5]; 4];
        let mut dd = [[0.0; 5]; 5];
        let i = Complex64::new(0.0, 1.0);
        for (o, b) in self.obs.iter().zip(basis.iter()) {
            let tau = o.t_s - self.epoch;
            let model: Complex64 = (0..4).map(|j| b[j] * k[j]).sum();
            // d(model)/d theta with the arms held.
            let d1 = tau * b[0] * k[0];
            let d2 = tau * b[1] * k[1];
            let dp = if spin_free {
                i * tau * b[2] * k[2]
            } else {
                zero
            };
            let d = [d1, i * d1, d2, i * d2, dp];
            match (o.beta_rad, o.alpha_rad) {
                (Some(beta), Some(alpha)) => {
                    let r = Complex64::new(beta, alpha) - model;
                    e.ssr += r.norm_sqr();
                    for n in 0..5 {
                        let cn = d[n].conj();
                        e.dr[n] += (cn * r).re;
                        for m in n..5 {
                            dd[n][m] += (cn * d[m]).re;
                        }
                    }
                    for j in 0..4 {
                        let cj = b[j].conj();
                        for n in 0..5 {
                            bdc[j][n] += cj * d[n];
                        }
                    }
                }
                (beta, alpha) => {
                    let (beta_row, alpha_row) = rows(b);
                    for (y, row, im) in [(beta, &beta_row, false), (alpha, &alpha_row, true)] {
                        let Some(y) = y else { continue };
                        let part = |z: Complex64| if im { z.im } else { z.re };
                        let r = y - part(model);
                        let dk = Theta::from_fn(|n, _| part(d[n]));
                        e.ssr += r * r;
                        e.dd.ger(1.0, &dk, &dk, 1.0);
                        e.bd.ger(1.0, row, &dk, 1.0);
                        e.dr.axpy(r, &dk, 1.0);
                    }
                }
            }
        }
        e.dd += SMatrix::<f64, 5, 5>::from_fn(|n, m| dd[n.min(m)][n.max(m)]);
        e.bd += SMatrix::<f64, 8, 5>::from_fn(|row, n| {
            let z = bdc[row / 2][n];
            if row % 2 == 0 { z.re } else { z.im }
        });
        e.ssr.is_finite().then_some(e)
    }

    /// Kaufman's Gauss-Newton matrix P(D)^T P(D) = D^T D - (B^T D)^T G^-1
    /// (B^T D) and gradient side D^T r, with a held spin's row made inert.
    fn normal(&self, e: &Evaluation) -> Option<(SMatrix<f64, 5, 5>, Theta)> {
        let mut ginv_bd = SMatrix::<f64, 8, 5>::zeros();
        for col in 0..5 {
            let x = solve_scaled(&e.gram, &e.bd.column(col).into_owned())?;
            ginv_bd.set_column(col, &x);
        }
        let mut jtj = e.dd - e.bd.transpose() * ginv_bd;
        let mut g = e.dr;
        if !self.spin_free() {
            jtj.row_mut(4).fill(0.0);
            jtj.column_mut(4).fill(0.0);
            jtj[(4, 4)] = 1.0;
            g[4] = 0.0;
        }
        Some((jtj, g))
    }

    fn free(&self) -> [bool; PARAMETERS] {
        let mut f = [false; PARAMETERS];
        f[..4].fill(true);
        f[4] = self.spin_free();
        f[5..].copy_from_slice(&self.linear_used);
        f
    }

    fn unknowns(&self) -> usize {
        self.free().iter().filter(|&&f| f).count()
    }

    /// Levenberg-Marquardt from `start`.
    fn solve(&self, start: Theta, origin: Start) -> Result<Fit, FitError> {
        let mut theta = start;
        let mut basis = Vec::with_capacity(self.obs.len());
        let mut e = self
            .evaluate(&theta, &mut basis)
            .ok_or(FitError::Degenerate)?;
        let mut mu = 1e-3;
        let mut iterations = 0;
        'outer: for _ in 0..MAX_ITERATIONS {
            iterations += 1;
            let Some((jtj, g)) = self.normal(&e) else {
                break;
            };
            if e.ssr == 0.0 || g.iter().all(|&v| v == 0.0) {
                break;
            }
            for _ in 0..40 {
                let mut a = jtj;
                for n in 0..5 {
                    a[(n, n)] += mu * jtj[(n, n)].max(1e-300);
                }
                let Some(step) = a.cholesky().map(|ch| ch.solve(&g)) else {
                    mu *= 10.0;
                    continue;
                };
                // The decrease the linearised model predicts for this step:
                // once it is below 1e-10 of the cost, the cost is at its
                // minimum to well within the standard errors.
                let predicted = 2.0 * step.dot(&g) - (step.transpose() * jtj * step)[(0, 0)];
                if predicted <= 1e-10 * e.ssr.max(1e-30 * self.scale) {
                    break 'outer;
                }
                let next = theta + step;
                if let Some(next_e) = self.evaluate(&next, &mut basis)
                    && next_e.ssr < e.ssr
                {
                    let converged = (e.ssr - next_e.ssr) <= 1e-15 * e.ssr
                        || step.norm() <= 1e-14 * (1.0 + theta.norm());
                    theta = next;
                    e = next_e;
                    mu = (mu / 10.0).max(1e-15);
                    if converged {
                        break 'outer;
                    }
                    continue 'outer;
                }
                mu *= 10.0;
                if mu > 1e30 {
                    break;
                }
            }
            // No step lowers the cost: a minimum to rounding.
            break;
        }
        Ok(self.finish(theta, &e, iterations, origin))
    }

    /// The fit's report at the solution, with the modes in order (the
    /// faster first).
    fn finish(&self, theta: Theta, e: &Evaluation, iterations: usize, start: Start) -> Fit {
        let free = self.free();
        let n = PARAMETERS;
        // The full J^T J = [[D^T D, D^T B], [B^T D, B^T B]].
        let mut m = SMatrix::<f64, PARAMETERS, PARAMETERS>::zeros();
        m.fixed_view_mut::<5, 5>(0, 0).copy_from(&e.dd);
        m.fixed_view_mut::<8, 5>(5, 0).copy_from(&e.bd);
        m.fixed_view_mut::<5, 8>(0, 5).copy_from(&e.bd.transpose());
        m.fixed_view_mut::<8, 8>(5, 5).copy_from(&e.gram);
        for i in 0..n {
            if !free[i] {
                m.row_mut(i).fill(0.0);
                m.column_mut(i).fill(0.0);
                m[(i, i)] = 1.0;
            }
        }
        let scale = SVector::<f64, PARAMETERS>::from_fn(|i, _| {
            let d = m[(i, i)];
            if d > 0.0 { 1.0 / d.sqrt() } else { 1.0 }
        });
        let scaled =
            SMatrix::<f64, PARAMETERS, PARAMETERS>::from_fn(|i, j| m[(i, j)] * scale[i] * scale[j]);
        let eigen = SymmetricEigen::new(scaled);
        let (lo, hi) = eigen
            .eigenvalues
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        let regular = lo > 1e-14 * hi && lo.is_finite() && hi.is_finite();
        let points = self.obs.iter().filter(|o| o.angles() > 0).count();
        let angles: usize = self.obs.iter().map(Observation::angles).sum();
        let dof = angles.saturating_sub(self.unknowns()).max(1) as f64;
        let variance = e.ssr / dof;
        let covariance = regular.then(|| {
            let inv_diag = eigen.eigenvalues.map(|v| 1.0 / v);
            let inv = eigen.eigenvectors
                * SMatrix::<f64, PARAMETERS, PARAMETERS>::from_diagonal(&inv_diag)
                * eigen.eigenvectors.transpose();
            SMatrix::<f64, PARAMETERS, PARAMETERS>::from_fn(|i, j| {
                if free[i] && free[j] {
                    variance * inv[(i, j)] * scale[i] * scale[j]
                } else {
                    0.0
                }
            })
        });
        let k = self.arms_of(&e.c);
        let mut fit = Fit {
            m1: Complex64::new(theta[0], theta[1]),
            m2: Complex64::new(theta[2], theta[3]),
            p_rad_s: theta[4],
            arms: k,
            epoch_s: self.epoch,
            covariance,
            free,
            residual_rms: (e.ssr / points.max(1) as f64).sqrt(),
            points,
            angles,
            condition_number: regular.then(|| (hi / lo).sqrt()),
            iterations,
            start,
            ssr: e.ssr,
        };
        if fit.m2.im.abs() > fit.m1.im.abs() {
            swap_modes(&mut fit);
        }
        fit
    }
}

/// Relabels the modes: m1 <-> m2, K1 <-> K2, and their covariance.
fn swap_modes(fit: &mut Fit) {
    std::mem::swap(&mut fit.m1, &mut fit.m2);
    fit.arms.swap(0, 1);
    let perm = |i: usize| match i {
        0 => 2,
        1 => 3,
        2 => 0,
        3 => 1,
        5 => 7,
        6 => 8,
        7 => 5,
        8 => 6,
        other => other,
    };
    if let Some(c) = fit.covariance {
        fit.covariance = Some(SMatrix::from_fn(|i, j| c[(perm(i), perm(j))]));
    }
}

/// Most Levenberg-Marquardt iterations.
const MAX_ITERATIONS: usize = 200;

/// Solves the symmetric positive definite system G x = b after scaling G to
/// a unit diagonal; `None` when G is singular to about 1e-14.
fn solve_scaled<const N: usize>(
    g: &SMatrix<f64, N, N>,
    b: &SVector<f64, N>,
) -> Option<SVector<f64, N>> {
    let s = SVector::<f64, N>::from_fn(|i, _| {
        let d = g[(i, i)];
        if d > 0.0 && d.is_finite() {
            1.0 / d.sqrt()
        } else {
            0.0
        }
    });
    if s.iter().any(|&v| v == 0.0) {
        return None;
    }
    let scaled = SMatrix::<f64, N, N>::from_fn(|i, j| g[(i, j)] * s[i] * s[j]);
    let ch = scaled.cholesky()?;
    let l = ch.l_dirty();
    if (0..N).any(|i| l[(i, i)] * l[(i, i)] <= 1e-14 || l[(i, i)].is_nan()) {
        return None;
    }
    let y = ch.solve(&b.component_mul(&s));
    Some(y.component_mul(&s))
}

/// Checks a history: finite times and angles, increasing times, more
/// angles than the fit's unknowns.
fn check(obs: &[Observation], unknowns: usize) -> Result<(), FitError> {
    for (index, o) in obs.iter().enumerate() {
        let finite = o.t_s.is_finite()
            && o.beta_rad.is_none_or(f64::is_finite)
            && o.alpha_rad.is_none_or(f64::is_finite);
        if !finite {
            return Err(FitError::NotFinite { index });
        }
        if index > 0 && o.t_s <= obs[index - 1].t_s {
            return Err(FitError::NotIncreasing { index });
        }
    }
    let angles: usize = obs.iter().map(Observation::angles).sum();
    if angles <= unknowns {
        return Err(FitError::TooFew { angles, unknowns });
    }
    Ok(())
}

/// Fits the motion to a history with spin `p` (rad/s; the start when it is
/// fitted), from the roots `start`.
pub fn fit(
    obs: &[Observation],
    p: f64,
    start: (Complex64, Complex64),
    options: FitOptions,
) -> Result<Fit, FitError> {
    fit_from(obs, p, Some(start), options)
}

/// Fits the motion to a history, from the roots `given` (the case's theory)
/// and, when none are given or their fit leaves a residual well above the
/// data's noise ([`noise_level`]: more than three times it, and more than
/// 1 % of the angles' RMS), also from the data's own estimate
/// ([`estimate_roots`]), keeping the better fit.
pub fn fit_from(
    obs: &[Observation],
    p: f64,
    given: Option<(Complex64, Complex64)>,
    options: FitOptions,
) -> Result<Fit, FitError> {
    if !p.is_finite() {
        return Err(FitError::Spin(p));
    }
    let problem = Problem::new(obs, options);
    check(obs, problem.unknowns())?;
    let theta = |(m1, m2): (Complex64, Complex64)| Theta::new(m1.re, m1.im, m2.re, m2.im, p);
    let first = given.map(|g| problem.solve(theta(g), Start::Given));
    if let Some(Ok(f)) = &first {
        let angles = f.angles.max(1) as f64;
        let rms = (f.ssr / angles).sqrt();
        let data_rms = (problem.scale / angles).sqrt();
        let noise = noise_level(obs).unwrap_or(0.0);
        if rms <= (3.0 * noise).max(0.01 * data_rms) {
            return Ok(f.clone());
        }
    }
    let second = estimate_roots(obs, p, options.terms)
        .filter(|&e| given.is_none_or(|g| far(g, e)))
        .map(|e| problem.solve(theta(e), Start::Data));
    match (first, second) {
        (Some(Ok(a)), Some(Ok(b))) => Ok(if b.ssr < a.ssr { b } else { a }),
        (Some(Ok(a)), _) => Ok(a),
        (_, Some(Ok(b))) => Ok(b),
        (Some(Err(e)), _) => Err(e),
        (None, Some(Err(e))) => Err(e),
        (None, None) => Err(FitError::NoStart),
    }
}

/// The noise of a history's angles, per angle (rad): each complete point
/// against the straight line through its neighbours, whose difference is,
/// for white noise of deviation s and a smooth motion sampled finely,
/// s^2 (1 + w^2 + (1 - w)^2) per angle (w the interpolation weight). An
/// upper bound when the sampling is coarse. `None` with fewer than three
/// complete points.
pub fn noise_level(obs: &[Observation]) -> Option<f64> {
    let pts: Vec<(f64, Complex64)> = obs
        .iter()
        .filter_map(|o| Some((o.t_s, Complex64::new(o.beta_rad?, o.alpha_rad?))))
        .collect();
    let mut sum = 0.0;
    let mut n = 0usize;
    for w in pts.windows(3) {
        let (t0, z0) = w[0];
        let (t1, z1) = w[1];
        let (t2, z2) = w[2];
        let span = t2 - t0;
        if span <= 0.0 || span.is_nan() {
            continue;
        }
        let a = (t2 - t1) / span;
        let d = z1 - (z0 * a + z2 * (1.0 - a));
        sum += d.norm_sqr() / (2.0 * (1.0 + a * a + (1.0 - a) * (1.0 - a)));
        n += 1;
    }
    (n > 0).then(|| (sum / n as f64).sqrt())
}

/// Whether two pairs of roots are far apart: either mode's frequency (the
/// modes ordered by |w|) off by more than 25 % of the larger.
fn far(a: (Complex64, Complex64), b: (Complex64, Complex64)) -> bool {
    let order = |(x, y): (Complex64, Complex64)| {
        if x.im.abs() >= y.im.abs() {
            (x, y)
        } else {
            (y, x)
        }
    };
    let (a, b) = (order(a), order(b));
    let off = |u: Complex64, v: Complex64| (u.im - v.im).abs() > 0.25 * u.im.abs().max(v.im.abs());
    off(a.0, b.0) || off(a.1, b.1)
}

/// Most points of the uniform resampling behind [`estimate_roots`].
const ESTIMATE_MAX_POINTS: usize = 20_000;

/// The two modes' roots as the data show them (Prony's method): the
/// complete points resampled on a uniform grid at their median spacing dt,
/// the trim (e^{ip L dt}) and constant arms filtered out by differences at
/// a lag of L samples, and the two-term linear recurrence of what remains
/// fitted by least squares; its characteristic roots z give
/// m = ln(z) / (L dt). Differences amplify noise most at short lags and
/// alias fast modes at long ones, so the lags L = 1, 2, 4, ... (up to a
/// sixth of the history) are each tried and the pair whose fitted arms
/// leave the smallest residual is kept. `None` when there are too few
/// points or every recurrence is degenerate.
pub fn estimate_roots(
    obs: &[Observation],
    p: f64,
    terms: FitTerms,
) -> Option<(Complex64, Complex64)> {
    let pts: Vec<(f64, Complex64)> = obs
        .iter()
        .filter_map(|o| Some((o.t_s, Complex64::new(o.beta_rad?, o.alpha_rad?))))
        .filter(|(t, z)| t.is_finite() && z.re.is_finite() && z.im.is_finite())
        .collect();
    if pts.len() < 8 {
        return None;
    }
    let mut gaps: Vec<f64> = pts.windows(2).map(|w| w[1].0 - w[0].0).collect();
    gaps.sort_by(f64::total_cmp);
    let span = pts[pts.len() - 1].0 - pts[0].0;
    let dt = gaps[gaps.len() / 2].max(span / ESTIMATE_MAX_POINTS as f64);
    if !(dt > 0.0 && span > 0.0) {
        return None;
    }
    let n = ((span / dt).floor() as usize + 1).min(ESTIMATE_MAX_POINTS);
    if n < 8 {
        return None;
    }
    // Linear interpolation on the uniform grid.
    let mut x = Vec::with_capacity(n);
    let mut j = 0;
    for k in 0..n {
        let t = pts[0].0 + k as f64 * dt;
        while j + 2 < pts.len() && pts[j + 1].0 < t {
            j += 1;
        }
        let (t0, z0) = pts[j];
        let (t1, z1) = pts[j + 1];
        let w = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
        x.push(z0 + (z1 - z0) * w);
    }
    let problem = Problem::new(
        obs,
        FitOptions {
            terms,
            fit_spin: false,
        },
    );
    let mut basis = Vec::with_capacity(obs.len());
    let mut best: Option<((Complex64, Complex64), f64)> = None;
    let mut lag = 1;
    while 6 * lag < n {
        if let Some(roots) = prony(&x, lag, dt, p, terms) {
            let theta = Theta::new(roots.0.re, roots.0.im, roots.1.re, roots.1.im, p);
            if let Some(e) = problem.evaluate(&theta, &mut basis)
                && best.is_none_or(|(_, ssr)| e.ssr < ssr)
            {
                best = Some((roots, e.ssr));
            }
        }
        lag *= 2;
    }
    best.map(|(roots, _)| roots)
}

/// Prony's estimate at one lag (see [`estimate_roots`]), the faster mode
/// first.
fn prony(
    x: &[Complex64],
    lag: usize,
    dt: f64,
    p: f64,
    terms: FitTerms,
) -> Option<(Complex64, Complex64)> {
    let h = lag as f64 * dt;
    let mut y: Vec<Complex64> = x.to_vec();
    if terms.trim {
        let zp = Complex64::from_polar(1.0, p * h);
        y = (lag..y.len()).map(|k| y[k] - zp * y[k - lag]).collect();
    }
    if terms.repose {
        y = (lag..y.len()).map(|k| y[k] - y[k - lag]).collect();
    }
    // y[k + 2 lag] = c1 y[k + lag] + c0 y[k] by least squares.
    let zero = Complex64::new(0.0, 0.0);
    let (mut a11, mut a12, mut a22) = (0.0, zero, 0.0);
    let (mut b1, mut b2) = (zero, zero);
    for k in 2 * lag..y.len() {
        let (u, v, target) = (y[k - lag], y[k - 2 * lag], y[k]);
        a11 += u.norm_sqr();
        a12 += u.conj() * v;
        a22 += v.norm_sqr();
        b1 += u.conj() * target;
        b2 += v.conj() * target;
    }
    let det = a11 * a22 - a12.norm_sqr();
    if !(det > 1e-12 * a11 * a22 && det.is_finite()) {
        return None;
    }
    let c1 = (b1 * a22 - a12 * b2) / det;
    let c0 = (b2 * a11 - a12.conj() * b1) / det;
    // z^2 - c1 z - c0 = 0.
    let disc = (c1 * c1 + 4.0 * c0).sqrt();
    let (z1, z2) = ((c1 + disc) / 2.0, (c1 - disc) / 2.0);
    if z1.norm() == 0.0 || z2.norm() == 0.0 {
        return None;
    }
    let (m1, m2) = (z1.ln() / h, z2.ln() / h);
    let ok = |m: Complex64| m.re.is_finite() && m.im.is_finite();
    (ok(m1) && ok(m2)).then(|| {
        if m1.im.abs() >= m2.im.abs() {
            (m1, m2)
        } else {
            (m2, m1)
        }
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::method::Method;
    use crate::reference::{table1, table1_initial};
    use crate::solution::Solution;

    fn history(s: &Solution, n: usize, dt: f64) -> Vec<Observation> {
        (0..n)
            .map(|k| {
                let t = dt * k as f64;
                Observation::complete(t, s.xi(t))
            })
            .collect()
    }

    fn trim_only() -> FitOptions {
        FitOptions {
            terms: FitTerms {
                trim: true,
                repose: false,
            },
            fit_spin: false,
        }
    }

    /// The theory's own noiseless history, fitted from roots 5 % off,
    /// gives back its roots and arms to 1e-8 relative.
    #[test]
    fn round_trip_recovers_the_theorys_roots_and_arms() {
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let obs = history(&s, 200, 0.015);
        let r = s.roots();
        let start = (r.m1 * 1.05, r.m2 * 0.95);
        for (options, p) in [
            (trim_only(), c.p()),
            (
                FitOptions {
                    fit_spin: true,
                    ..trim_only()
                },
                c.p() * 1.001,
            ),
        ] {
            let f = fit(&obs, p, start, options).unwrap();
            let rel = |a: Complex64, b: Complex64| (a - b).norm() / b.norm();
            assert!(rel(f.m1, r.m1) < 1e-8, "m1 {} vs {}", f.m1, r.m1);
            assert!(rel(f.m2, r.m2) < 1e-8, "m2 {} vs {}", f.m2, r.m2);
            let arms = s.arms();
            assert!(rel(f.arms[0], arms.k1) < 1e-8 && rel(f.arms[1], arms.k2) < 1e-8);
            assert!((f.p_rad_s / c.p() - 1.0).abs() < 1e-8, "p {}", f.p_rad_s);
            assert!(
                rel(f.arms[2], arms.k3) < 1e-8,
                "K3 {} vs {}",
                f.arms[2],
                arms.k3
            );
            assert!(f.residual_rms < 1e-12, "{}", f.residual_rms);
        }
    }

    /// With the spin held 0.1 % off, the fit cannot be exact; with it
    /// fitted, the fit is exact: --fit-spin does what it says.
    #[test]
    fn fitting_the_spin_removes_the_residual_of_a_wrong_spin() {
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let obs = history(&s, 200, 0.015);
        let r = s.roots();
        let held = fit(&obs, c.p() * 1.001, (r.m1, r.m2), trim_only()).unwrap();
        let fitted = fit(
            &obs,
            c.p() * 1.001,
            (r.m1, r.m2),
            FitOptions {
                fit_spin: true,
                ..trim_only()
            },
        )
        .unwrap();
        assert!(held.residual_rms > 1e-6, "{}", held.residual_rms);
        assert!(fitted.residual_rms < 1e-12, "{}", fitted.residual_rms);
    }

    /// The yaw of repose: a constant arm in the data is found, with the
    /// trim arm, to 1e-8.
    #[test]
    fn round_trip_recovers_a_constant_arm() {
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let k0 = Complex64::new(0.001, -0.002);
        let obs: Vec<Observation> = (0..300)
            .map(|k| {
                let t = 0.01 * k as f64;
                Observation::complete(t, s.xi(t) + k0)
            })
            .collect();
        let r = s.roots();
        let f = fit(&obs, c.p(), (r.m1 * 1.1, r.m2 * 0.9), FitOptions::default()).unwrap();
        assert!((f.arms[3] - k0).norm() < 1e-10, "{}", f.arms[3]);
        assert!((f.m1 - r.m1).norm() / r.m1.norm() < 1e-8);
    }

    /// Irregular times, a gap, and alpha or beta missing at some points:
    /// the fit uses what is there and is still exact.
    #[test]
    fn irregular_gappy_partial_history_still_fits_exactly() {
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let mut obs = Vec::new();
        let mut t = 0.0;
        let mut k = 0usize;
        while t < 2.5 {
            if !(1.0..1.4).contains(&t) {
                let z = s.xi(t);
                obs.push(Observation {
                    t_s: t,
                    beta_rad: (k % 5 != 3).then_some(z.re),
                    alpha_rad: (k % 7 != 2).then_some(z.im),
                });
            }
            // Spacing between 0.005 and 0.025 s.
            t += 0.005 + 0.02 * ((k * 37 % 11) as f64 / 10.0);
            k += 1;
        }
        let r = s.roots();
        let f = fit(&obs, c.p(), (r.m1 * 1.05, r.m2 * 0.95), trim_only()).unwrap();
        assert!((f.m1 - r.m1).norm() / r.m1.norm() < 1e-8, "{}", f.m1);
        assert!((f.m2 - r.m2).norm() / r.m2.norm() < 1e-8, "{}", f.m2);
        assert!(f.angles < 2 * f.points);
    }

    /// The data's own frequency estimate (Prony) lies within 5 % of the
    /// truth (2 % with noise), the noise level is estimated, and a fit
    /// started from the data alone reaches the truth.
    #[test]
    fn the_datas_frequencies_start_a_fit_without_one() {
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let obs = history(&s, 300, 0.01);
        let r = s.roots();
        let (e1, e2) = estimate_roots(&obs, c.p(), FitTerms::default()).unwrap();
        assert!(
            (e1.im - r.m1.im).abs() < 0.05 * r.m1.im.abs(),
            "{e1} vs {}",
            r.m1
        );
        assert!(
            (e2.im - r.m2.im).abs() < 0.05 * r.m2.im.abs(),
            "{e2} vs {}",
            r.m2
        );
        // With noise of 0.01 deg on 1000 points the estimate holds to 2 %,
        // and the noise level is found to 10 %.
        let mut noise = Gauss::new(11);
        let sigma = 0.01f64.to_radians();
        let noisy: Vec<Observation> = (0..1000)
            .map(|k| {
                let t = 0.003 * k as f64;
                let z = s.xi(t) + Complex64::new(noise.next(), noise.next()) * sigma;
                Observation::complete(t, z)
            })
            .collect();
        let (n1, n2) = estimate_roots(&noisy, c.p(), FitTerms::default()).unwrap();
        assert!((n1 - r.m1).norm() < 0.02 * r.m1.norm(), "{n1} vs {}", r.m1);
        assert!((n2 - r.m2).norm() < 0.02 * r.m2.norm(), "{n2} vs {}", r.m2);
        let level = noise_level(&noisy).unwrap();
        assert!((level / sigma - 1.0).abs() < 0.1, "{level} vs {sigma}");
        // Without a start the data's own is used, and reaches the truth.
        let f = fit_from(&obs, c.p(), None, trim_only()).unwrap();
        assert_eq!(f.start, Start::Data);
        assert!((f.m1 - r.m1).norm() / r.m1.norm() < 1e-8, "{}", f.m1);
        assert!(f.residual_rms < 1e-12, "{}", f.residual_rms);
        assert!(far((r.m1 * 1.4, r.m2), (r.m1, r.m2)));
        assert!(!far((r.m1 * 1.2, r.m2 * 0.8), (r.m1, r.m2)));
    }

    /// The standard errors mean what they say: with Gaussian noise of
    /// 0.01 deg on each angle of 200 points over 3 s, the true roots lie
    /// within one standard error in about 68 % of 200 seeded fits and within
    /// two in about 95 %.
    #[test]
    fn standard_errors_cover_the_truth_as_often_as_they_should() {
        let c = table1(2.0);
        let s = Solution::new(&c, &table1_initial(), Method::Exact).unwrap();
        let r = *s.roots();
        let truth = [r.m1.re, r.m1.im, r.m2.re, r.m2.im];
        let times: Vec<f64> = (0..200).map(|k| 0.015 * k as f64).collect();
        let sigma = 0.01f64.to_radians();
        let mut noise = Gauss::new(0x5EED);
        let (mut within1, mut within2, mut total) = ([0usize; 4], [0usize; 4], 0);
        for _ in 0..200 {
            let obs: Vec<Observation> = times
                .iter()
                .map(|&t| {
                    let z = s.xi(t) + Complex64::new(noise.next(), noise.next()) * sigma;
                    Observation::complete(t, z)
                })
                .collect();
            let f = fit(&obs, c.p(), (r.m1, r.m2), trim_only()).unwrap();
            let got = [f.m1.re, f.m1.im, f.m2.re, f.m2.im];
            let se = f.root_se();
            for i in 0..4 {
                let z = ((got[i] - truth[i]) / se[i]).abs();
                within1[i] += usize::from(z <= 1.0);
                within2[i] += usize::from(z <= 2.0);
            }
            total += 1;
        }
        for i in 0..4 {
            let (p1, p2) = (
                within1[i] as f64 / total as f64,
                within2[i] as f64 / total as f64,
            );
            assert!(
                (0.60..=0.76).contains(&p1),
                "parameter {i}: {p1} within 1 SE"
            );
            assert!(
                (0.92..=0.98).contains(&p2),
                "parameter {i}: {p2} within 2 SE"
            );
        }
    }

    /// Seeded standard normal deviates (splitmix64 and Box-Muller).
    pub(crate) struct Gauss {
        state: u64,
        spare: Option<f64>,
    }

    impl Gauss {
        pub(crate) fn new(seed: u64) -> Self {
            Self {
                state: seed,
                spare: None,
            }
        }

        fn uniform(&mut self) -> f64 {
            self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        }

        pub(crate) fn next(&mut self) -> f64 {
            if let Some(v) = self.spare.take() {
                return v;
            }
            let (u1, u2) = (self.uniform().max(1e-300), self.uniform());
            let radius = (-2.0 * u1.ln()).sqrt();
            let angle = 2.0 * std::f64::consts::PI * u2;
            self.spare = Some(radius * angle.sin());
            radius * angle.cos()
        }
    }

    /// Too short a history, NaN, and times that do not increase are errors,
    /// not fits.
    #[test]
    fn bad_histories_are_refused_with_their_reason() {
        let start = (Complex64::new(-0.1, 7.0), Complex64::new(-0.1, -5.0));
        let few: Vec<Observation> = (0..3)
            .map(|k| Observation::complete(0.1 * k as f64, Complex64::new(0.1, 0.0)))
            .collect();
        assert!(matches!(
            fit(&few, 37.7, start, FitOptions::default()),
            Err(FitError::TooFew {
                angles: 6,
                unknowns: 12
            })
        ));
        let mut obs: Vec<Observation> = (0..20)
            .map(|k| Observation::complete(0.1 * k as f64, Complex64::new(0.1, 0.0)))
            .collect();
        obs[4].alpha_rad = Some(f64::NAN);
        assert_eq!(
            fit(&obs, 37.7, start, FitOptions::default()),
            Err(FitError::NotFinite { index: 4 })
        );
        obs[4].alpha_rad = None;
        obs[7].t_s = obs[6].t_s;
        assert_eq!(
            fit(&obs, 37.7, start, FitOptions::default()),
            Err(FitError::NotIncreasing { index: 7 })
        );
    }
}
