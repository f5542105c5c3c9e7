//! The uncertainty of an identification: the covariance s^2 (J^T J)^{-1}
//! of the unknowns at the solution, their correlations, the condition
//! number, and which unknowns the flights cannot determine at all
//! (docs/model.md §22).
//!
//! With J scaled to unit columns, J S^{-1} = U Sigma V^T (S the columns'
//! norms), (J^T J)^{-1} = S^{-1} V Sigma^{-2} V^T S^{-1} and the condition
//! number is sigma_max / sigma_min, as `fit` reports it. A singular value
//! below 1e-10 sigma_max is a direction the data do not see: an unknown
//! with more than 0.1 of its unit vector in such directions (or with no
//! effect on any angle) is undetermined and has no standard error; the
//! others' covariance is taken on the rest (the pseudo-inverse). The
//! residual variance is s^2 = SSR / (m - n).

use super::solver::column_scaled;
use nalgebra::DMatrix;

/// Singular values below this fraction of the largest are a null space.
const NULL: f64 = 1e-10;

/// The uncertainty of the unknowns.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Statistics {
    /// s^2 (rad^2).
    pub(crate) residual_variance: f64,
    /// Each unknown's standard error (`None`: undetermined).
    pub(crate) se: Vec<Option<f64>>,
    /// The correlations (`None` where an unknown is undetermined).
    pub(crate) correlation: Vec<Vec<Option<f64>>>,
    /// sigma_max / sigma_min of the unit-column J (`None` when singular).
    pub(crate) condition_number: Option<f64>,
    /// Whether each unknown is in the data's null space.
    pub(crate) undetermined: Vec<bool>,
}

/// The statistics of a solution with sensitivities `jac` and `ssr`.
pub(crate) fn statistics(jac: &DMatrix<f64>, ssr: f64) -> Statistics {
    let (m, n) = jac.shape();
    let residual_variance = ssr / (m.saturating_sub(n).max(1)) as f64;
    let no_effect: Vec<bool> = jac
        .column_iter()
        .map(|c| !(c.norm() > 0.0 && c.norm().is_finite()))
        .collect();
    let (scaled, norms) = column_scaled(jac);
    let finite = scaled.iter().all(|v| v.is_finite());
    let svd = finite.then(|| scaled.svd(false, true));
    let undefined = || Statistics {
        residual_variance,
        se: vec![None; n],
        correlation: vec![vec![None; n]; n],
        condition_number: None,
        undetermined: vec![true; n],
    };
    let Some(svd) = svd else { return undefined() };
    // V^T is requested above.
    let Some(vt) = svd.v_t else {
        return undefined();
    };
    let sv = &svd.singular_values;
    let top = sv.max();
    let bottom = sv.min();
    let condition_number = (bottom > 0.0 && top.is_finite()).then(|| top / bottom);
    let kept: Vec<usize> = (0..sv.len()).filter(|&i| sv[i] > NULL * top).collect();
    let undetermined: Vec<bool> = (0..n)
        .map(|j| {
            let in_null: f64 = (0..sv.len())
                .filter(|i| !kept.contains(i))
                .map(|i| vt[(i, j)].powi(2))
                .sum();
            no_effect[j] || in_null > 0.01
        })
        .collect();
    // C = S^-1 V Sigma^-2 V^T S^-1 over the kept directions.
    let mut c = DMatrix::<f64>::zeros(n, n);
    for &i in &kept {
        let w = 1.0 / (sv[i] * sv[i]);
        for a in 0..n {
            for b in 0..n {
                c[(a, b)] += w * vt[(i, a)] * vt[(i, b)];
            }
        }
    }
    for a in 0..n {
        for b in 0..n {
            c[(a, b)] /= norms[a] * norms[b];
        }
    }
    let se: Vec<Option<f64>> = (0..n)
        .map(|j| {
            let v = (residual_variance * c[(j, j)]).sqrt();
            (!undetermined[j] && v.is_finite()).then_some(v)
        })
        .collect();
    let correlation = (0..n)
        .map(|a| {
            (0..n)
                .map(|b| {
                    let ok = !undetermined[a] && !undetermined[b];
                    let r = c[(a, b)] / (c[(a, a)] * c[(b, b)]).sqrt();
                    (ok && r.is_finite()).then_some(r.clamp(-1.0, 1.0))
                })
                .collect()
        })
        .collect();
    Statistics {
        residual_variance,
        se,
        correlation,
        condition_number,
        undetermined,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A straight line y = a + b t fitted to points with known scatter:
    /// the textbook standard errors s sqrt(sum t^2 / (n Sxx)) and
    /// s / sqrt(Sxx).
    #[test]
    fn straight_line_standard_errors_are_the_textbook_ones() {
        let t: Vec<f64> = (0..10).map(f64::from).collect();
        let jac = DMatrix::from_fn(10, 2, |i, j| if j == 0 { 1.0 } else { t[i] });
        let ssr = 8.0;
        let s = statistics(&jac, ssr);
        let s2 = ssr / 8.0;
        let mean = 4.5;
        let sxx: f64 = t.iter().map(|v| (v - mean) * (v - mean)).sum();
        let st2: f64 = t.iter().map(|v| v * v).sum();
        let se_a = (s2 * st2 / (10.0 * sxx)).sqrt();
        let se_b = (s2 / sxx).sqrt();
        assert!((s.se[0].unwrap() - se_a).abs() < 1e-12 * se_a);
        assert!((s.se[1].unwrap() - se_b).abs() < 1e-12 * se_b);
        let r = s.correlation[0][1].unwrap();
        let expected = -mean / (st2 / 10.0).sqrt();
        assert!((r - expected).abs() < 1e-12, "{r} {expected}");
        assert!(s.undetermined.iter().all(|u| !u));
    }

    /// Two equal columns cannot be separated: both are undetermined, and
    /// an unrelated third keeps its standard error.
    #[test]
    fn equal_columns_are_undetermined_and_a_third_is_not() {
        let jac = DMatrix::from_fn(10, 3, |i, j| match j {
            0 | 1 => 1.0 + i as f64,
            _ => (i as f64).sin(),
        });
        let s = statistics(&jac, 1.0);
        assert_eq!(s.undetermined, vec![true, true, false]);
        assert_eq!(s.se[0], None);
        assert!(s.se[2].is_some());
        assert!(s.condition_number.is_none_or(|c| c > 1e10));
    }

    /// A column of zeros (a coefficient no angle depends on) is
    /// undetermined.
    #[test]
    fn a_coefficient_without_effect_is_undetermined() {
        let jac = DMatrix::from_fn(6, 2, |i, j| if j == 0 { i as f64 } else { 0.0 });
        let s = statistics(&jac, 1.0);
        assert_eq!(s.undetermined, vec![false, true]);
    }
}
