//! The variable projection of one history (docs/model.md §19): for given
//! roots and spin theta = (lambda1, w1, lambda2, w2, p) the arms are the
//! linear least-squares solution, so the fit's residual is a function of
//! theta alone. [`Problem`] holds the history; it evaluates the basis at
//! every point, solves for the arms ([`arms`] at fixed roots), and sums the
//! residual and the Jacobian's products that Levenberg-Marquardt and the
//! covariance need (Kaufman's Gauss-Newton matrix P(D)^T P(D)).

use super::model::{FitOptions, FitTerms, Linear, Observation, PARAMETERS, Theta, basis};
use nalgebra::{SMatrix, SVector};
use num_complex::Complex64;

/// How often [`Problem::fill_basis`] takes the exponentials afresh.
const BASIS_ANCHOR: usize = 16;

/// The linear least-squares arms K1, K2, K3, K0 of `xi` at `times` for
/// fixed roots `m1`, `m2` and spin `p` (0 where `terms` leaves an arm
/// out; arms at t = `times[0]`), or `None` when they are not determined.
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

/// The least-squares problem of one history.
pub(super) struct Problem<'a> {
    pub(super) obs: &'a [Observation],
    pub(super) epoch: f64,
    options: FitOptions,
    /// Which of the eight linear unknowns are in the model.
    linear_used: [bool; 8],
    /// Sum of the squared angles: the data's scale.
    pub(super) scale: f64,
}

/// The model's sums at one theta: what an iteration and the covariance need.
pub(super) struct Evaluation {
    /// Arms.
    pub(super) c: Linear,
    /// Sum of squared residuals.
    pub(super) ssr: f64,
    /// B^T B.
    pub(super) gram: SMatrix<f64, 8, 8>,
    /// D^T D.
    pub(super) dd: SMatrix<f64, 5, 5>,
    /// B^T D.
    pub(super) bd: SMatrix<f64, 8, 5>,
    /// D^T r.
    pub(super) dr: Theta,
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
    pub(super) fn new(obs: &'a [Observation], options: FitOptions) -> Self {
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
    /// wherever the step changes by more than the rounding of the times
    /// (four units in the last place of tau: the steps of a grid
    /// t_k = t0 + k dt differ in their last bits, and would otherwise each
    /// take their own exponentials). The products' error then stays below
    /// 16 roundings and 16 |m| 4 eps |tau| (2e-15 and 3e-13 of each
    /// function on Table I's 3 s), far inside any fit's uncertainty, for a
    /// third of the exponentials' cost.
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
                        Some((d, f)) if (d - dtau).abs() <= 4.0 * f64::EPSILON * tau.abs() => f,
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

    pub(super) fn arms_of(&self, c: &Linear) -> [Complex64; 4] {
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
    pub(super) fn evaluate(
        &self,
        theta: &Theta,
        basis: &mut Vec<[Complex64; 4]>,
    ) -> Option<Evaluation> {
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
    pub(super) fn normal(&self, e: &Evaluation) -> Option<(SMatrix<f64, 5, 5>, Theta)> {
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

    pub(super) fn free(&self) -> [bool; PARAMETERS] {
        let mut f = [false; PARAMETERS];
        f[..4].fill(true);
        f[4] = self.spin_free();
        f[5..].copy_from_slice(&self.linear_used);
        f
    }

    pub(super) fn unknowns(&self) -> usize {
        self.free().iter().filter(|&&f| f).count()
    }
}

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
