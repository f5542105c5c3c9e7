//! The characteristic equation m^2 + N1 m + N2 = 0 (77) solved for given
//! N1 and N2: the exact roots (78), m1,2 = -N1/2 +- sqrt(N1^2/4 - N2), in
//! the cancellation-free form of docs/model.md §4 (Numerical safeguards).
//!
//! The root of larger magnitude, -N1/2 + s with the sign of the square root
//! s chosen to add to -N1/2, is taken from the formula, and the other, when
//! the formula would cancel (it is less than half the size of the first),
//! from the product of the roots, m1 m2 = N2. This keeps the slow precession
//! root of a spin-stabilised shell (w2 << w1) accurate to full precision.
//!
//! The roots come unordered; [`crate::roots::Roots::exact`] orders them
//! (nutation first). The coefficients' checks take them from here too, so
//! that neither the coefficients nor the roots module needs the other for
//! the formula.

use num_complex::Complex64;

/// The two roots of m^2 + N1 m + N2 = 0 (78): [the root of larger
/// magnitude, the other].
pub(crate) fn exact_roots(n1: Complex64, n2: Complex64) -> [Complex64; 2] {
    let half_n1 = 0.5 * n1;
    let s = (half_n1 * half_n1 - n2).sqrt();
    // Choose the sign that adds magnitudes: |(-N1/2) + s| >= |(-N1/2) - s|.
    let s = if (-half_n1 * s.conj()).re >= 0.0 {
        s
    } else {
        -s
    };
    let big = -half_n1 + s;
    let direct = -half_n1 - s;
    // Without cancellation (|direct| comparable to |big|, e.g. the
    // complex-conjugate roots of a non-rolling body, which then stay
    // exact conjugates) the formula is used as it is; otherwise the
    // product rule. Both roots zero (N1 = N2 = 0) also takes the formula.
    let small = if direct.norm() >= 0.5 * big.norm() {
        direct
    } else {
        n2 / big
    };
    [big, small]
}
