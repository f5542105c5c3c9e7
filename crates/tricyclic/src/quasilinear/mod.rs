//! Beyond the small-angle limit: the quasi-linear static moment, after
//! C. H. Murphy (BRL, 1957), that lets each arm of the motion feel the
//! static moment at the amplitude of the motion (docs/model.md §21).
//!
//! With the static moment M = M_alpha(delta) delta along the total angle
//! delta, an epicyclic motion xi = K1 e^{i phi1} + K2 e^{i phi2} has
//! delta = |K_j + K_k e^{i psi}| with psi = phi_k - phi_j the relative phase.
//! The moment's component at mode j's phase, per unit K_j, averaged over
//! psi, is the slope that mode feels:
//!
//! ```text
//! M_j = (1/2 pi) \int_0^{2 pi} M_alpha(|K_j + K_k e^{i psi}|) (1 + (K_k/K_j) cos psi) d psi
//! ```
//!
//! (the moment M_alpha(delta) (K_j + K_k e^{i psi}) e^{i phi_j}, projected on
//! e^{i phi_j}, is M_alpha(delta) (K_j + K_k cos psi)). For a cubic,
//! M_alpha(delta) = M_alpha (1 + k delta^2) with delta^2 = K_j^2 + K_k^2 +
//! 2 K_j K_k cos psi, the average of (1 + k delta^2)(1 + (K_k/K_j) cos psi)
//! is 1 + k (K_j^2 + K_k^2) + k 2 K_j K_k (K_k/K_j) / 2, so
//!
//! ```text
//! M_j = M_alpha (1 + k (K_j^2 + 2 K_k^2)),
//! ```
//!
//! used in closed form. Otherwise (the sine law, whose moment is
//! Cm_alpha(delta) sin(delta), and tables of Cm(delta)) the trapezoid rule
//! on the period, which converges faster than any power for a smooth
//! periodic integrand: the nodes are doubled from 8 until two estimates
//! agree to 1e-13 of the slope (1e-11 for a table, whose interpolant has a
//! continuous slope only), at most 4096. Both modes share the nodes (delta
//! is the same for both) and only the half period is evaluated (the
//! integrands are even in psi). Below K_j = 1e-3 K_k the weight
//! K_k/K_j would cost digits, and the average is taken in its form
//! integrated by parts, <M_alpha(delta)> + K_k^2 <M_alpha'(delta) sin^2 psi /
//! delta>, which tends to M_alpha(K_k) + K_k M_alpha'(K_k)/2 as K_j -> 0.
//!
//! The slope here is the static moment coefficient's, Cm(delta)/delta; the
//! caller scales it by q'S d.
//!
//! `modes` averages the other coefficients a deck gives against the total
//! angle (the Magnus moment, the normal force, the damping) and the static
//! moment of a deck's `cm` in the same way, the damping with the modes'
//! frequencies (docs/model.md §21).

use flight::AlphaTable;

pub(crate) mod modes;
mod pieces;

/// How the static moment's slope Cm(delta)/delta varies with the total
/// angle delta. The default is linear: the slope is Cm_alpha at every angle.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StaticMoment {
    /// Cm_alpha3 (per rad^3): the slope is Cm_alpha + Cm_alpha3 delta^2.
    pub cm_alpha3: f64,
    /// The sine law: the moment is that slope times sin(delta) rather than
    /// delta, so the slope is multiplied by sin(delta)/delta.
    pub sine: bool,
    /// A table of Cm(delta), in place of both: the slope is Cm(delta)/delta.
    pub table: Option<AlphaTable>,
}

/// Smallest and largest numbers of quadrature nodes.
pub(crate) const NODES: (usize, usize) = (8, 4096);

/// sin(x)/x, exact to rounding near 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

impl StaticMoment {
    /// Whether the slope is the same at every angle (the linear theory is
    /// then the whole story).
    pub(crate) fn is_linear(&self) -> bool {
        self.table.is_none() && self.cm_alpha3 == 0.0 && !self.sine
    }

    /// Cm(delta)/delta (per rad) at total angle `delta` (rad), with
    /// `cm_alpha0` the slope at 0 (ignored with a table, which has its own).
    pub(crate) fn slope(&self, cm_alpha0: f64, delta: f64) -> f64 {
        if let Some(t) = &self.table {
            return t.cm_over_alpha(delta.abs());
        }
        let s = cm_alpha0 + self.cm_alpha3 * delta * delta;
        if self.sine { s * sinc(delta) } else { s }
    }

    /// The slopes the nutation and precession modes feel (module docs), for
    /// arm sizes `k1` and `k2` (rad).
    pub(crate) fn effective(&self, cm_alpha0: f64, k1: f64, k2: f64) -> [f64; 2] {
        if self.is_linear() {
            return [cm_alpha0, cm_alpha0];
        }
        if self.table.is_none() && !self.sine {
            let c3 = self.cm_alpha3;
            return [
                cm_alpha0 + c3 * (k1 * k1 + 2.0 * k2 * k2),
                cm_alpha0 + c3 * (k2 * k2 + 2.0 * k1 * k1),
            ];
        }
        let tol = if self.table.is_some() { 1e-11 } else { 1e-13 };
        let h = |d: f64| self.slope(cm_alpha0, d);
        let (small, large) = (k1.abs().min(k2.abs()), k1.abs().max(k2.abs()));
        if large == 0.0 {
            // No motion (a body at rest, without trim): the total angle stays
            // 0, and each mode feels the slope there.
            return [h(0.0), h(0.0)];
        }
        let knots = self.table.as_ref().map_or(&[][..], |t| t.alpha_rad());
        if small >= 1e-3 * large {
            if pieces::needed(k1, k2, knots) {
                let e = pieces::sums(&|d| [h(d)], k1, k2, knots);
                return [e[0][1], e[0][2]];
            }
            return mode_averages(&h, k1, k2, tol);
        }
        [
            mode_average(&h, k1, k2, tol, knots),
            mode_average(&h, k2, k1, tol, knots),
        ]
    }
}

/// (1/2 pi) \int h(|kj + kk e^{i psi}|) (1 + (kk/kj) cos psi) d psi for arm
/// sizes kj, kk >= 0: for a law smooth between `knots` (a table's angles,
/// rad) by Gauss-Legendre pieces between them ([`pieces`]); for a smooth
/// law (no knots) by the trapezoid rule with the nodes doubled until two
/// estimates agree to `tol` of the result's size (module docs).
pub(crate) fn mode_average(
    h: &dyn Fn(f64) -> f64,
    kj: f64,
    kk: f64,
    tol: f64,
    knots: &[f64],
) -> f64 {
    let (kj, kk) = (kj.abs(), kk.abs());
    if kk == 0.0 || !(kj.is_finite() && kk.is_finite()) {
        return h(kj);
    }
    // The integrand at cos psi = c. Integrated by parts, (kk/kj) \int
    // h(delta) cos psi = kk^2 \int h'(delta) sin^2 psi / delta, free of
    // 1/kj: below kj = 1e-3 kk, where the direct form would lose digits to
    // the weight kk/kj, this form is used, with h' by central differences.
    let by_parts = kj < 1e-3 * kk;
    let ratio = kk / kj;
    let f = |c: f64| {
        let delta = (kj * kj + kk * kk + 2.0 * kj * kk * c).max(0.0).sqrt();
        if by_parts {
            let e = 1e-5 * delta.max(1e-300);
            let dh = (h(delta + e) - h(delta - e)) / (2.0 * e);
            h(delta) + kk * kk * dh * (1.0 - c * c) / delta
        } else {
            h(delta) * (1.0 + ratio * c)
        }
    };
    if kj > 0.0 && pieces::needed(kj, kk, knots) {
        let mut sum = 0.0;
        pieces::for_each_node(kj, kk, knots, |c, w| sum += w * f(c));
        return sum;
    }
    // The integrand is even in psi: the trapezoid rule on [0, 2 pi) with n
    // nodes is the mean over psi = 2 pi m / n, m = 0..n, of which the nodes
    // in (pi, 2 pi) mirror those in (0, pi).
    let at = |psi: f64| f(psi.cos());
    let mut n = NODES.0;
    let mut sum = {
        let step = std::f64::consts::TAU / n as f64;
        (0..n).map(|m| at(step * m as f64)).sum::<f64>()
    };
    let mut estimate = sum / n as f64;
    while n < NODES.1 {
        // Doubling adds the midpoints.
        let step = std::f64::consts::TAU / (2 * n) as f64;
        sum += (0..n).map(|m| at(step * (2 * m + 1) as f64)).sum::<f64>();
        n *= 2;
        let next = sum / n as f64;
        let converged = (next - estimate).abs() <= tol * next.abs().max(1e-300);
        estimate = next;
        if converged {
            break;
        }
    }
    estimate
}

/// Both modes' averages at once ([`mode_average`] for (k1, k2) and for
/// (k2, k1)), on the shared nodes of [`half_period`]. Both arms must be
/// non-zero, within a factor 1e3 of each other.
fn mode_averages(h: &dyn Fn(f64) -> f64, k1: f64, k2: f64, tol: f64) -> [f64; 2] {
    let e = half_period(&|d| [h(d)], k1, k2, &|estimate, next| {
        (1..3).all(|q| (next[0][q] - estimate[0][q]).abs() <= tol * next[0][q].abs().max(1e-300))
    });
    [e[0][1], e[0][2]]
}

/// Per law, `(<h>, A_1[h], A_2[h])` ([`half_period`]).
pub(crate) type Sums<const L: usize> = [[f64; 3]; L];

/// Adds the laws `h` at the node cos psi = `c`, with weight `weight`, to
/// `sums` (`sums[i]` = (mean, mode 1, mode 2) of law i) for arm sizes
/// (`k1`, `k2`), the modes' weights 1 + (K_k/K_j) cos psi taking the
/// ratios (`r12`, `r21`) = (K2/K1, K1/K2).
pub(crate) fn add_node<const L: usize>(
    sums: &mut Sums<L>,
    h: &dyn Fn(f64) -> [f64; L],
    (k1, k2): (f64, f64),
    (r12, r21): (f64, f64),
    c: f64,
    weight: f64,
) {
    let delta = (k1 * k1 + k2 * k2 + 2.0 * k1 * k2 * c).max(0.0).sqrt();
    for (s, v) in sums.iter_mut().zip(h(delta)) {
        let hv = v * weight;
        s[0] += hv;
        s[1] += hv * (1.0 + r12 * c);
        s[2] += hv * (1.0 + r21 * c);
    }
}

/// For each of the laws `h` at arm sizes `k1`, `k2`: `(<h>, A_1[h], A_2[h])`,
/// the plain mean over psi and each mode's average (module docs). delta =
/// |k1 + k2 e^{i psi}| is the same for both modes, so each node costs one
/// h(delta); and the integrands are even in psi, so the nodes of (pi, 2 pi)
/// mirror those of (0, pi) and only [0, pi] is evaluated. The nodes are
/// doubled from 8 until `converged(estimate, next)`, at most 4096. An arm
/// of size 0 weighs the other's term by 0 (its average is the caller's, by
/// parts). Allocates nothing.
pub(crate) fn half_period<const L: usize>(
    h: &dyn Fn(f64) -> [f64; L],
    k1: f64,
    k2: f64,
    converged: &dyn Fn(&Sums<L>, &Sums<L>) -> bool,
) -> Sums<L> {
    let (k1, k2) = (k1.abs(), k2.abs());
    let ratio = |kj: f64, kk: f64| if kj > 0.0 { kk / kj } else { 0.0 };
    let (r12, r21) = (ratio(k1, k2), ratio(k2, k1));
    // Each node's integrands, with its weight in the full-period sum.
    let f = |psi: f64, weight: f64, sums: &mut Sums<L>| {
        add_node(sums, h, (k1, k2), (r12, r21), psi.cos(), weight);
    };
    let tau = std::f64::consts::TAU;
    let mut n = NODES.0;
    // The full-period sum over psi = 2 pi m / n: psi = 0 and pi once, the
    // others of (0, pi) twice.
    let mut sums: Sums<L> = [[0.0; 3]; L];
    f(0.0, 1.0, &mut sums);
    f(std::f64::consts::PI, 1.0, &mut sums);
    for m in 1..n / 2 {
        f(tau * m as f64 / n as f64, 2.0, &mut sums);
    }
    let scaled = |sums: &Sums<L>, n: usize| sums.map(|s| s.map(|v| v / n as f64));
    let mut estimate = scaled(&sums, n);
    while n < NODES.1 {
        // Doubling adds the midpoints, each of (0, pi) twice.
        for m in 0..n / 2 {
            f(tau * (2 * m + 1) as f64 / (2 * n) as f64, 2.0, &mut sums);
        }
        n *= 2;
        let next = scaled(&sums, n);
        let done = converged(&estimate, &next);
        estimate = next;
        if done {
            break;
        }
    }
    estimate
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With both arms 0 (a body at rest) every law gives the slope at 0,
    /// not 0/0.
    #[test]
    fn body_at_rest_feels_the_slope_at_zero_under_every_law() {
        let table =
            AlphaTable::new(vec![0.0, 5.0, 10.0], vec![0.0, -2.6, -5.8]).expect("a valid table");
        let laws = [
            StaticMoment {
                sine: true,
                ..StaticMoment::default()
            },
            StaticMoment {
                cm_alpha3: 150.0,
                ..StaticMoment::default()
            },
            StaticMoment {
                table: Some(table.clone()),
                ..StaticMoment::default()
            },
        ];
        for m in laws {
            let [a, b] = m.effective(-30.0, 0.0, 0.0);
            let at_zero = m.slope(-30.0, 0.0);
            assert_eq!((a, b), (at_zero, at_zero), "{m:?}");
            assert!(at_zero.is_finite());
        }
    }

    /// The quadrature against the cubic's closed form, for arms of every
    /// relative size: 1e-12 (to 1e-9 for an arm 1e-7 of the other, in the
    /// form integrated by parts).
    #[test]
    fn quadrature_matches_the_cubic_closed_form() {
        let m = StaticMoment {
            cm_alpha3: 150.0,
            ..StaticMoment::default()
        };
        for (k1, k2) in [
            (0.1, 0.05),
            (0.05, 0.1),
            (0.2, 0.2),
            (0.3, 1e-3),
            (3e-4, 0.2),
            (0.17, 0.0),
        ] {
            let closed = m.effective(-30.0, k1, k2);
            let h = |d: f64| m.slope(-30.0, d);
            for (j, (kj, kk)) in [(k1, k2), (k2, k1)].into_iter().enumerate() {
                let q = mode_average(&h, kj, kk, 1e-15, &[]);
                let tol = if kj < 1e-3 * kk { 1e-9 } else { 1e-12 };
                assert!(
                    (q - closed[j]).abs() <= tol * closed[j].abs(),
                    "K = ({kj}, {kk}): {q} vs {}",
                    closed[j]
                );
            }
        }
        let tiny = m.effective(-30.0, 2e-8, 0.2);
        let h = |d: f64| m.slope(-30.0, d);
        let q = mode_average(&h, 2e-8, 0.2, 1e-15, &[]);
        assert!(
            (q - tiny[0]).abs() <= 1e-9 * tiny[0].abs(),
            "{q} vs {}",
            tiny[0]
        );
    }

    /// The sine law's average against a brute-force midpoint sum of 200,000
    /// points, and its small-amplitude limit Cm_alpha (1 - (K_j^2 + 2 K_k^2)/6),
    /// the cubic closed form with k = -1/6.
    #[test]
    fn sine_law_average_is_its_integral_and_tends_to_the_cubic_form() {
        let m = StaticMoment {
            sine: true,
            ..StaticMoment::default()
        };
        let (kj, kk) = (0.3, 0.2);
        let h = |d: f64| m.slope(-30.0, d);
        let n = 200_000;
        let brute: f64 = (0..n)
            .map(|i| {
                let psi = std::f64::consts::TAU * (i as f64 + 0.5) / n as f64;
                let d = (kj * kj + kk * kk + 2.0 * kj * kk * psi.cos()).sqrt();
                h(d) * (1.0 + kk / kj * psi.cos())
            })
            .sum::<f64>()
            / n as f64;
        let q = m.effective(-30.0, kj, kk)[0];
        assert!((q - brute).abs() < 1e-10 * brute.abs(), "{q} vs {brute}");
        let (a, b) = (0.01, 0.005);
        let small = m.effective(-30.0, a, b);
        let cubic = -30.0 * (1.0 - (a * a + 2.0 * b * b) / 6.0);
        assert!(
            (small[0] - cubic).abs() < 1e-7 * 30.0,
            "{} vs {cubic}",
            small[0]
        );
    }

    /// Both modes on shared half-period nodes give what each mode's own
    /// quadrature gives, to 1e-12.
    #[test]
    fn joint_quadrature_of_both_modes_is_each_modes_own() {
        let m = StaticMoment {
            cm_alpha3: -80.0,
            sine: true,
            ..StaticMoment::default()
        };
        let h = |d: f64| m.slope(-30.0, d);
        for (k1, k2) in [(0.3, 0.2), (0.05, 0.4), (0.1, 0.1)] {
            let joint = mode_averages(&h, k1, k2, 1e-14);
            let own = [
                mode_average(&h, k1, k2, 1e-14, &[]),
                mode_average(&h, k2, k1, 1e-14, &[]),
            ];
            for j in 0..2 {
                assert!(
                    (joint[j] - own[j]).abs() <= 1e-12 * own[j].abs(),
                    "{joint:?} {own:?}"
                );
            }
        }
    }

    /// A linear moment is the same for both modes at every amplitude; a mode
    /// of size 0 feels the limit h(K_k) + K_k h'(K_k)/2.
    #[test]
    fn linear_moment_and_the_limit_of_a_vanishing_arm() {
        let linear = StaticMoment::default();
        assert_eq!(linear.effective(-30.0, 0.3, 0.1), [-30.0, -30.0]);
        let m = StaticMoment {
            cm_alpha3: 100.0,
            ..StaticMoment::default()
        };
        // h = -30 + 100 d^2: h(kk) + kk h'(kk)/2 = -30 + 200 kk^2 = the closed form at kj = 0.
        let h = |d: f64| m.slope(-30.0, d);
        let limit = mode_average(&h, 0.0, 0.1, 1e-15, &[]);
        assert!((limit - (-30.0 + 2.0)).abs() < 1e-8, "{limit}");
    }
}
