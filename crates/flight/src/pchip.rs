//! The monotone piecewise cubic Hermite interpolant of Fritsch and Carlson
//! (PCHIP, as SciPy's `PchipInterpolator`), which the alpha table and each
//! Mach row of a deck read their coefficient by (docs/model.md §11.2).
//!
//! The slopes at the nodes are the weighted harmonic means of the
//! neighbouring secant slopes (0 where they differ in sign), so the curve is
//! continuous with a continuous slope, and monotone wherever the data are,
//! without the overshoot of a cubic spline. The end slopes use the
//! three-point formula, clipped the same way. Beyond the last node the last
//! value holds, before the first the first.

/// A PCHIP curve through nodes `(x_k, y_k)`, x strictly increasing, at least
/// two (its builders check the data; this type only interpolates).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    d: Vec<f64>,
}

/// The PCHIP slope at an interior node from the secants on either side
/// (widths h0, h1, slopes s0, s1): 0 where they differ in sign, their
/// weighted harmonic mean otherwise.
fn interior_slope(h0: f64, s0: f64, h1: f64, s1: f64) -> f64 {
    if s0 * s1 <= 0.0 {
        return 0.0;
    }
    let (w1, w2) = (2.0 * h1 + h0, h1 + 2.0 * h0);
    (w1 + w2) / (w1 / s0 + w2 / s1)
}

/// The PCHIP end slope from the first two secants (widths h0, h1, slopes s0,
/// s1): the three-point estimate, set to 0 when its sign is not s0's and
/// limited to 3 s0 when the secants change sign.
fn end_slope(h0: f64, s0: f64, h1: f64, s1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    if d * s0 <= 0.0 {
        0.0
    } else if s0 * s1 <= 0.0 && d.abs() > 3.0 * s0.abs() {
        3.0 * s0
    } else {
        d
    }
}

impl Pchip {
    /// The curve through `x` (strictly increasing, finite, at least two)
    /// and `y` (finite, as many).
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Self {
        let n = x.len();
        debug_assert!(n >= 2 && y.len() == n, "checked by the builders");
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let s: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        let d = if n == 2 {
            vec![s[0], s[0]]
        } else {
            let mut d = vec![0.0; n];
            d[0] = end_slope(h[0], s[0], h[1], s[1]);
            d[n - 1] = end_slope(h[n - 2], s[n - 2], h[n - 3], s[n - 3]);
            for k in 1..n - 1 {
                d[k] = interior_slope(h[k - 1], s[k - 1], h[k], s[k]);
            }
            d
        };
        Self { x, y, d }
    }

    /// Node `k`'s value.
    #[inline]
    pub(crate) fn y(&self, k: usize) -> f64 {
        self.y[k]
    }

    /// The slope at node `k`.
    #[inline]
    pub(crate) fn slope(&self, k: usize) -> f64 {
        self.d[k]
    }

    /// The values at the nodes.
    pub(crate) fn values(&self) -> &[f64] {
        &self.y
    }

    /// The abscissae.
    pub(crate) fn knots(&self) -> &[f64] {
        &self.x
    }

    /// The last abscissa.
    #[inline]
    pub(crate) fn x_max(&self) -> f64 {
        self.x[self.x.len() - 1]
    }

    /// The curve at `x`: the first value before the first node, the last
    /// beyond the last, NaN at NaN (which no comparison places anywhere).
    /// Does not allocate.
    #[inline]
    pub fn value(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x.is_nan() {
            return f64::NAN;
        }
        if x >= self.x[n - 1] {
            return self.y[n - 1];
        }
        if x <= self.x[0] {
            return self.y[0];
        }
        // The interval [x_k, x_{k+1}] holding x: here x_0 < x < x_{n-1}, so
        // the first node above it is one of 1..n-1 (the clamp only keeps an
        // index in range should that ever not hold).
        let k = self.x.partition_point(|&a| a <= x).clamp(1, n - 1) - 1;
        let h = self.x[k + 1] - self.x[k];
        let t = (x - self.x[k]) / h;
        let (y0, y1) = (self.y[k], self.y[k + 1]);
        let (d0, d1) = (self.d[k] * h, self.d[k + 1] * h);
        let t2 = t * t;
        let t3 = t2 * t;
        (2.0 * t3 - 3.0 * t2 + 1.0) * y0
            + (t3 - 2.0 * t2 + t) * d0
            + (-2.0 * t3 + 3.0 * t2) * y1
            + (t3 - t2) * d1
    }
}

impl Pchip {
    /// value(x)/x for a curve through (0, 0), for x >= 0 (the slope of the
    /// secant from 0: a force or moment's effective slope at that angle);
    /// its limit, the slope at 0, at x = 0. NaN at NaN.
    #[inline]
    pub(crate) fn over_x(&self, x: f64) -> f64 {
        // Within the first interval value(x)/x is the Hermite cubic divided
        // by x, which with y0 = 0 (and x0 = 0) is a quadratic in t: exact,
        // and free of the 0/0 at x = 0. With y0 = 0,
        // y = h t [d0 + (3 y1 - 2 d0 - d1) t + (d0 + d1 - 2 y1) t^2] / h
        // (d0, d1 the slopes times h).
        let h = self.x[1];
        if x.is_nan() {
            return f64::NAN;
        }
        if x < h {
            let t = x.max(0.0) / h;
            let (y1, d0, d1) = (self.y[1], self.d[0] * h, self.d[1] * h);
            return (d0 + (3.0 * y1 - 2.0 * d0 - d1) * t + (d0 + d1 - 2.0 * y1) * t * t) / h;
        }
        self.value(x) / x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Through the nodes; a straight line's data give the line itself
    /// (every slope is the line's), and the ends hold.
    #[test]
    fn pchip_of_a_line_is_the_line_and_holds_its_ends() {
        let x = vec![0.0, 0.1, 0.25, 0.4];
        let y: Vec<f64> = x.iter().map(|v| 2.0 - 3.0 * v).collect();
        let c = Pchip::new(x.clone(), y.clone());
        for (a, b) in x.iter().zip(&y) {
            assert_eq!(c.value(*a), *b);
        }
        for k in 0..=100 {
            let v = 0.4 * k as f64 / 100.0;
            assert!((c.value(v) - (2.0 - 3.0 * v)).abs() < 1e-14, "{v}");
        }
        assert_eq!(c.value(1.0), y[3]);
        assert_eq!(c.value(-1.0), y[0]);
        assert!(c.value(f64::NAN).is_nan());
        assert!((c.slope(0) + 3.0).abs() < 1e-12);
    }
}
