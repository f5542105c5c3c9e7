//! The mean over the relative phase of a law given by a table: Gauss-Legendre
//! quadrature between the phases at which the total angle crosses a knot
//! of the table (docs/model.md §21, Quadrature).
//!
//! A table's interpolant (an alpha table's, a deck's) is a cubic in the
//! angle on each interval between its knots, with a continuous slope only:
//! over the whole period the trapezoid rule converges slowly on it (to 1e-11
//! it needs its cap of 4096 nodes). But on psi in [0, pi] the total angle
//!
//! ```text
//! delta(psi) = sqrt(K1^2 + K2^2 + 2 K1 K2 cos psi)
//! ```
//!
//! falls monotonically from K1 + K2 to |K1 - K2|, so the knots in between
//! cut [0, pi] into pieces at psi_b = acos((d_b^2 - K1^2 - K2^2)/(2 K1 K2)),
//! on each of which the integrand is analytic. An 8-point Gauss-Legendre
//! rule on each piece (cut to at most pi/4; 4 points on a short piece far
//! from the corner below) then gives the mean to rounding. One place needs
//! more: near psi = pi, delta^2 ~ (K1 - K2)^2 + K1 K2 (pi - psi)^2, a
//! corner of width w = |K1 - K2|/sqrt(K1 K2) that is sharp when the arms
//! are nearly equal (a nearly planar motion); the last piece is graded
//! towards pi at pi - w 4^m, so that each sub-piece is smooth on its own
//! scale.

use super::{Sums, add_node};

/// The 8-point Gauss-Legendre nodes on [-1, 1] (positive half) and their
/// weights.
const GAUSS: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// The 4-point rule, for a short piece far from the corner at psi = pi
/// (shorter than [`SHORT_PIECE`] and than a quarter of its distance from
/// pi): there a cubic of the angle is nearly a cubic of psi, which the
/// rule integrates exactly.
const GAUSS_4: [(f64, f64); 2] = [
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
];

/// The longest piece (rad of psi) that takes the 4-point rule.
const SHORT_PIECE: f64 = std::f64::consts::PI / 16.0;

/// The longest piece (rad of psi): the weights 1 + (K_k/K_j) cos psi vary on
/// the scale of the period, and with an arm 1/150 of the other they
/// magnify the rule's error 150 times.
const MAX_PIECE: f64 = std::f64::consts::FRAC_PI_4;

/// Most pieces of the grading towards psi = pi.
const GRADING: usize = 40;

/// Whether the law needs the pieces at arm sizes `k1`, `k2`: a knot lies
/// inside the range of the total angle, or the corner near psi = pi is
/// sharp (module docs). Otherwise the integrand is analytic and periodic
/// in psi, and the trapezoid rule converges faster than any power from a
/// few nodes.
pub(crate) fn needed(k1: f64, k2: f64, knots: &[f64]) -> bool {
    let (k1, k2) = (k1.abs(), k2.abs());
    let (lo, hi) = ((k1 - k2).abs(), k1 + k2);
    if knots.is_empty() {
        return false;
    }
    // The knots are increasing: the first above lo decides.
    let inside = knots
        .get(knots.partition_point(|&d| d <= lo))
        .is_some_and(|&d| d < hi);
    inside || lo < (k1 * k2).sqrt()
}

/// Calls `f(cos psi, weight)` at the nodes of a rule for the mean over
/// psi in [0, pi] (the weights sum to 1) of a law of delta(psi) that is
/// smooth between the `knots` (increasing angles, rad) for arm sizes `k1`,
/// `k2` (module docs). Both arms must be positive and finite. Allocates
/// nothing.
pub(crate) fn for_each_node(k1: f64, k2: f64, knots: &[f64], mut f: impl FnMut(f64, f64)) {
    let (k1, k2) = (k1.abs(), k2.abs());
    let (lo, hi) = ((k1 - k2).abs(), k1 + k2);
    let product = 2.0 * k1 * k2;
    let phase_of = |d: f64| (((d * d - k1 * k1 - k2 * k2) / product).clamp(-1.0, 1.0)).acos();
    let pi = std::f64::consts::PI;
    let mut piece = |a: f64, b: f64| {
        if b <= a {
            return;
        }
        // No longer than MAX_PIECE: the integrand varies with cos psi too.
        let parts = ((b - a) / MAX_PIECE).ceil().max(1.0);
        let width = (b - a) / parts;
        for m in 0..parts as usize {
            let lo = a + width * m as f64;
            let (mid, half) = (lo + 0.5 * width, 0.5 * width);
            let scale = half / pi;
            let short = width < SHORT_PIECE && 4.0 * width < pi - (lo + width);
            let rule: &[(f64, f64)] = if short { &GAUSS_4 } else { &GAUSS };
            // cos(mid -+ half x) by the angle sum: one sine and cosine of
            // the midpoint and one per node pair.
            let (s_mid, c_mid) = mid.sin_cos();
            for &(x, w) in rule {
                let (s, c) = (half * x).sin_cos();
                f(c_mid * c + s_mid * s, w * scale);
                f(c_mid * c - s_mid * s, w * scale);
            }
        }
    };
    let mut start = 0.0;
    // The knots strictly inside (lo, hi), from the largest (the smallest
    // phase) down.
    for &d in knots.iter().rev().filter(|&&d| d > lo && d < hi) {
        let psi = phase_of(d);
        piece(start, psi);
        start = start.max(psi);
    }
    // The last piece, graded towards pi where the corner is sharp.
    let width = lo / (k1 * k2).sqrt();
    let mut cuts = [0.0; GRADING];
    let mut n = 0;
    let mut w = width;
    while n < GRADING && pi - w > start {
        cuts[n] = pi - w;
        n += 1;
        w *= 4.0;
    }
    for &cut in cuts[..n].iter().rev() {
        piece(start, cut);
        start = cut;
    }
    piece(start, pi);
}

/// [`super::half_period`]'s sums (per law, the mean `<h>` and each mode's
/// average `A_1[h]`, `A_2[h]`) by the pieces between the `knots`. Both arms
/// must be positive and finite. Allocates nothing.
pub(crate) fn sums<const L: usize>(
    h: &dyn Fn(f64) -> [f64; L],
    k1: f64,
    k2: f64,
    knots: &[f64],
) -> Sums<L> {
    let (k1, k2) = (k1.abs(), k2.abs());
    let (r12, r21) = (k2 / k1, k1 / k2);
    let mut out: Sums<L> = [[0.0; 3]; L];
    for_each_node(k1, k2, knots, |c, w| {
        add_node(&mut out, h, (k1, k2), (r12, r21), c, w);
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The mean of delta^n (psi) for the cubic's powers, whose closed forms
    /// are <delta^2> = K1^2 + K2^2 and <delta^4> = (K1^2 + K2^2)^2 +
    /// 2 K1^2 K2^2; and of |delta - d| for knots d, a kink at each knot,
    /// against a midpoint sum of 2,000,000 points: to 1e-13 and 1e-10.
    #[test]
    fn gauss_pieces_give_the_mean_over_the_phase() {
        let knots: Vec<f64> = (0..=60).map(|k| (0.5 * k as f64).to_radians()).collect();
        for (k1, k2) in [(0.1, 0.05), (0.07, 0.0701), (0.2, 0.2), (0.003, 0.15)] {
            let mean = |law: &dyn Fn(f64) -> f64| {
                let mut s = 0.0;
                for_each_node(k1, k2, &knots, |c, w| {
                    s += w * law((k1 * k1 + k2 * k2 + 2.0 * k1 * k2 * c).max(0.0).sqrt());
                });
                s
            };
            let s2: f64 = k1 * k1 + k2 * k2;
            assert!((mean(&|d| d * d) - s2).abs() < 1e-13 * s2);
            let s4 = s2 * s2 + 2.0 * k1 * k1 * k2 * k2;
            assert!((mean(&|d| d.powi(4)) - s4).abs() < 1e-13 * s4);
            let kinked = |d: f64| {
                knots
                    .iter()
                    .map(|&x| (d - x).abs() * (1.0 + d))
                    .sum::<f64>()
            };
            let n = 2_000_000;
            let brute = (0..n)
                .map(|i| {
                    let psi = std::f64::consts::PI * (i as f64 + 0.5) / n as f64;
                    kinked((k1 * k1 + k2 * k2 + 2.0 * k1 * k2 * psi.cos()).sqrt())
                })
                .sum::<f64>()
                / n as f64;
            let q = mean(&kinked);
            assert!(
                (q - brute).abs() < 1e-10 * brute,
                "K = ({k1}, {k2}): {q} vs {brute}"
            );
        }
    }
}
