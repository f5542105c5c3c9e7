//! The trigonometric functions both models take at every evaluation or
//! step, without a call into the system's libm: sin and cos of the roll
//! angle phi, which turns the 6-DOF's non-rolling frame into body axes
//! (docs/model.md §10.1), atan of its total angle alpha_t = atan(sqrt(v^2 +
//! w^2) / u) (§11), and the point mass's flight-path angle
//! (`atan2`, [`sin_cos`]) along the theory's trajectory (§17).
//!
//! **sin and cos.** The angle phi is reduced by the nearest multiple n of pi/2 in two parts
//! (Cody & Waite): r = (phi - n P1) - n P1t, with P1 the first 33 bits of
//! pi/2, so that n P1 is exact for |n| < 2^20, and P1t the rest; then sin r
//! and cos r on |r| <= pi/4 are the polynomials of fdlibm's `__kernel_sin`
//! and `__kernel_cos` (errors below one unit in the last place), and the
//! quadrant n mod 4 picks and signs them. Beyond |phi| = 1e5 rad (a run of
//! hours at 30 rad/s) the library's sin_cos is used.
//!
//! **atan.** fdlibm's `atan`: x >= 0 is reduced to |x'| <= 7/16 by one of
//! atan x = atan c + atan((x - c)/(1 + c x)) for c = 1/2, 1, 3/2 (or
//! pi/2 - atan(1/x) beyond 39/16), atan c held as a head and a tail; then
//! atan x' = x' - x'^3 P(x'^2), P of degree 10 split in its odd and even
//! terms (error below one unit in the last place).
//!
//! The results agree with the library's to a unit or two in the last place
//! (`sin_cos_agrees_with_the_library`, `atan_agrees_with_the_library`), and
//! are the same on every machine: plain multiplications, divisions and
//! additions, no fused operations.

// fdlibm's coefficients, with the digits they are published with.
#![allow(clippy::excessive_precision)]

/// Beyond this |phi| (rad) the library's sin_cos is used.
const REDUCED_MAX: f64 = 1e5;
/// 2/pi.
const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
/// The first 33 bits of pi/2, and pi/2 less them.
const PIO2_1: f64 = 1.57079632673412561417e+00;
const PIO2_1T: f64 = 6.07710050650619224932e-11;
/// 1.5 2^52: x + ROUNDER - ROUNDER is x rounded to the nearest integer
/// (ties to even) for |x| < 2^51, without a call to `round`.
const ROUNDER: f64 = 6755399441055744.0;

const S1: f64 = -1.66666666666666324348e-01;
const S2: f64 = 8.33333333332248946124e-03;
const S3: f64 = -1.98412698298579493134e-04;
const S4: f64 = 2.75573137070700676789e-06;
const S5: f64 = -2.50507602534068634195e-08;
const S6: f64 = 1.58969099521155010221e-10;

const C1: f64 = 4.16666666666666019037e-02;
const C2: f64 = -1.38888888888741095749e-03;
const C3: f64 = 2.48015872894767294178e-05;
const C4: f64 = -2.75573143513906633035e-07;
const C5: f64 = 2.08757232129817482790e-09;
const C6: f64 = -1.13596475577881948265e-11;

/// sin r for |r| <= pi/4.
#[inline(always)]
fn kernel_sin(r: f64) -> f64 {
    let z = r * r;
    let v = z * r;
    let p = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    r + v * (S1 + z * p)
}

/// cos r for |r| <= pi/4: 1 - z/2 + z^2 C(z), with 1 - z/2 summed so that
/// its rounding is kept.
#[inline(always)]
fn kernel_cos(r: f64) -> f64 {
    let z = r * r;
    let w = z * z;
    let p = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_less = 1.0 - hz;
    one_less + (((1.0 - one_less) - hz) + z * p)
}

/// atan(c) for c = 1/2, 1, 3/2 and infinity, as head + tail.
const ATAN_HI: [f64; 4] = [
    4.63647609000806093515e-01,
    std::f64::consts::FRAC_PI_4,
    9.82793723247329054082e-01,
    std::f64::consts::FRAC_PI_2,
];
const ATAN_LO: [f64; 4] = [
    2.26987774529616870924e-17,
    3.06161699786838301793e-17,
    1.39033110312309984516e-17,
    6.12323399573676603587e-17,
];
/// The coefficients of atan x = x - x^3 P(x^2) on |x| <= 7/16.
const AT: [f64; 11] = [
    3.33333333333329318027e-01,
    -1.99999999998764832476e-01,
    1.42857142725034663711e-01,
    -1.11111104054623557880e-01,
    9.09088713343650656196e-02,
    -7.69187620504482999495e-02,
    6.66107313738753120669e-02,
    -5.83357013379057348645e-02,
    4.97687799461593236017e-02,
    -3.65315727442169155270e-02,
    1.62858201153657823623e-02,
];

/// atan x (rad), for every x (NaN for NaN).
#[inline(always)]
pub fn atan(x: f64) -> f64 {
    let a = x.abs();
    // Beyond 2^66 atan is pi/2 to rounding; below 2^-27, x itself; NaN to
    // the library.
    if !(7.450580596923828e-9..7.378697629483821e19).contains(&a) {
        return x.atan();
    }
    // The reduction: a' and which atan c to add (none below 7/16).
    let (reduced, c) = if a < 0.4375 {
        (a, None)
    } else if a < 0.6875 {
        ((2.0 * a - 1.0) / (2.0 + a), Some(0))
    } else if a < 1.1875 {
        ((a - 1.0) / (a + 1.0), Some(1))
    } else if a < 2.4375 {
        ((a - 1.5) / (1.0 + 1.5 * a), Some(2))
    } else {
        (-1.0 / a, Some(3))
    };
    let z = reduced * reduced;
    let w = z * z;
    let odd = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let even = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    let r = match c {
        None => reduced - reduced * (odd + even),
        Some(i) => ATAN_HI[i] - ((reduced * (odd + even) - ATAN_LO[i]) - reduced),
    };
    r.copysign(x)
}

/// atan2(y, x) (rad): atan(y / x) for x > 0, where the division's rounding
/// moves the angle by less than one unit in the last place; elsewhere the
/// library's.
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    if x > 0.0 && x.is_finite() && y.is_finite() {
        atan(y / x)
    } else {
        y.atan2(x)
    }
}

/// (sin phi, cos phi).
#[inline(always)]
pub fn sin_cos(phi: f64) -> (f64, f64) {
    // NaN goes to the library too, which returns NaN.
    if phi.is_nan() || phi.abs() >= REDUCED_MAX {
        return phi.sin_cos();
    }
    let n = (phi * TWO_OVER_PI + ROUNDER) - ROUNDER;
    let r = (phi - n * PIO2_1) - n * PIO2_1T;
    let (s, c) = (kernel_sin(r), kernel_cos(r));
    // |n| < 2^17, exact as an integer.
    match (n as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Uniform numbers in [0, 1) from a xorshift generator seeded `seed`.
    fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut x = seed;
        move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Against the library's sin_cos at angles across the reduced range,
    /// near multiples of pi/2 (where the reduction cancels) and at the
    /// switch: within 2.5e-16 absolute (about one unit in the last place of
    /// a value near 1).
    #[test]
    fn sin_cos_agrees_with_the_library() {
        let mut next = uniform(0x9e37_79b9_7f4a_7c15);
        let mut angles: Vec<f64> = Vec::new();
        for _ in 0..200_000 {
            let u = next();
            angles.push((2.0 * u - 1.0) * 10.0);
            angles.push((2.0 * next() - 1.0) * REDUCED_MAX);
        }
        for k in -2000..2000 {
            let m = f64::from(k) * std::f64::consts::FRAC_PI_2;
            for d in [0.0, 1e-12, -1e-9, 1e-6, 0.3, -0.78] {
                angles.push(m + d);
            }
        }
        angles.extend([
            0.0,
            -0.0,
            1e-300,
            0.3,
            0.78125,
            REDUCED_MAX * (1.0 - 1e-16),
            2e5,
        ]);
        let mut worst: f64 = 0.0;
        for &phi in &angles {
            let (s, c) = sin_cos(phi);
            let (s_lib, c_lib) = phi.sin_cos();
            worst = worst.max((s - s_lib).abs()).max((c - c_lib).abs());
            assert!(
                (s - s_lib).abs() <= 2.5e-16 && (c - c_lib).abs() <= 2.5e-16,
                "phi = {phi:e}: ({s:e}, {c:e}) against ({s_lib:e}, {c_lib:e})"
            );
        }
        // The kernel is its own: it differs from the library somewhere.
        assert!(worst > 0.0);
    }

    /// Against the library's atan across the reduction's ranges and their
    /// edges: within one unit in the last place of the result.
    #[test]
    fn atan_agrees_with_the_library() {
        let mut next = uniform(0x2545_f491_4f6c_dd1d);
        let mut args: Vec<f64> = Vec::new();
        for _ in 0..200_000 {
            args.push(next() * 3.0);
            args.push((2.0 * next() - 1.0) * 1e3);
            args.push(next() * 0.4375);
        }
        for edge in [
            0.4375,
            0.6875,
            1.1875,
            2.4375,
            7.450580596923828e-9,
            7.378697629483821e19,
        ] {
            for f in [1.0 - 1e-16, 1.0, 1.0 + 2e-16] {
                args.push(edge * f);
                args.push(-edge * f);
            }
        }
        args.extend([0.0, -0.0, 1e-300, 1e300, f64::INFINITY, -f64::INFINITY]);
        let mut differ = 0;
        for &a in &args {
            let (got, want) = (atan(a), a.atan());
            let ulp = want.abs() * f64::EPSILON;
            assert!(
                (got - want).abs() <= ulp.max(f64::MIN_POSITIVE),
                "atan({a:e}) = {got:e}, library {want:e}"
            );
            differ += usize::from(got != want);
        }
        // The kernel is its own: it differs from the library somewhere.
        assert!(differ > 0);
        assert!(atan(f64::NAN).is_nan());
    }

    /// atan2 in the right half-plane and elsewhere: within two units in the
    /// last place of the library's.
    #[test]
    fn atan2_agrees_with_the_library() {
        let points = [
            (1.0, 2.0),
            (-3.0, 0.5),
            (1e-300, 1.0),
            (5.0, 1e-300),
            (0.0, 1.0),
            (1.0, -1.0),
            (-1.0, -1.0),
            (0.0, 0.0),
            (f64::INFINITY, 1.0),
        ];
        for (y, x) in points {
            let (got, want) = (atan2(y, x), y.atan2(x));
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want.abs(),
                "atan2({y}, {x})"
            );
        }
        for i in 1..2000 {
            let (y, x) = (f64::from(i).sin() * 7.0, f64::from(i) * 0.013);
            let (got, want) = (atan2(y, x), y.atan2(x));
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON * want.abs(),
                "atan2({y}, {x})"
            );
        }
    }

    /// sin^2 + cos^2 = 1, and the quadrants: sin and cos of the multiples
    /// of pi/2 are 0, 1 and -1 to rounding.
    #[test]
    fn quadrants_and_the_unit_circle() {
        for k in -8i32..=8 {
            let (s, c) = sin_cos(f64::from(k) * std::f64::consts::FRAC_PI_2);
            let (s_want, c_want) = match k.rem_euclid(4) {
                0 => (0.0, 1.0),
                1 => (1.0, 0.0),
                2 => (0.0, -1.0),
                _ => (-1.0, 0.0),
            };
            assert!(
                (s - s_want).abs() < 1e-15 && (c - c_want).abs() < 1e-15,
                "k = {k}"
            );
        }
        for i in 0..1000 {
            let (s, c) = sin_cos(f64::from(i) * 0.7391);
            assert!((s * s + c * c - 1.0).abs() < 4.5e-16, "i = {i}");
        }
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
    }
}
