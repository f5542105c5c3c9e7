//! The amplitude plane (docs/model.md §23): the equilibria of the amplitude
//! equations dK_j/dt = lambda_j(K_1, K_2) K_j in the quadrant
//! 0 <= K_1, K_2 <= K_max, their stability, and where each mode's damping
//! changes sign.
//!
//! The equilibria are the origin; points on the K_1 axis where
//! lambda_1(K_1, 0) = 0 (a circular limit cycle of the nutation mode) and
//! on the K_2 axis where lambda_2(0, K_2) = 0 (of the precession mode); and
//! interior points where both vanish (a limit motion of both arms). The
//! stability of each is that of the Jacobian of (lambda_1 K_1,
//! lambda_2 K_2) there,
//!
//! ```text
//! J = [ lambda_1 + K_1 d lambda_1/dK_1     K_1 d lambda_1/dK_2 ]
//!     [ K_2 d lambda_2/dK_1                 lambda_2 + K_2 d lambda_2/dK_2 ]
//! ```
//!
//! which on the K_2 axis is diagonal (lambda_1 depends on K_2 through K_2^2
//! and the cross terms carry K_1 = 0) with eigenvalues lambda_1(0, K_2*)
//! and K_2* d lambda_2/dK_2; both negative is a stable limit cycle. The
//! derivatives are central differences of the lambdas, which are smooth in
//! the arms (averages of the laws over the motion).
//!
//! The sign changes are found on a scan of each axis (the other arm zero;
//! 64 points), refined by bisection to 1e-10 of K_max; the interior points
//! on a 12 x 12 scan of the quadrant, refined by Newton's method, where a
//! rate changes sign on an axis (a rate of one sign along both axes is
//! taken to keep it inside).

use crate::error::Result;

/// The stability of an equilibrium, from the signs of its eigenvalues.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Stability {
    /// Both eigenvalues negative: the arms return to it.
    Stable,
    /// Both positive: the arms leave it.
    Unstable,
    /// One of each.
    Saddle,
    /// An eigenvalue zero (to rounding): the linear test decides nothing.
    Neutral,
}

impl Stability {
    /// From the real parts of the two eigenvalues.
    fn of(e: [f64; 2]) -> Self {
        let scale = e[0].abs().max(e[1].abs()).max(1e-300);
        if e.iter().any(|v| v.abs() <= 1e-9 * scale || *v == 0.0) {
            Stability::Neutral
        } else if e[0] < 0.0 && e[1] < 0.0 {
            Stability::Stable
        } else if e[0] > 0.0 && e[1] > 0.0 {
            Stability::Unstable
        } else {
            Stability::Saddle
        }
    }

    /// The name in files.
    pub fn name(self) -> &'static str {
        match self {
            Stability::Stable => "stable",
            Stability::Unstable => "unstable",
            Stability::Saddle => "saddle",
            Stability::Neutral => "neutral",
        }
    }
}

/// An equilibrium of the amplitude equations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalPoint {
    /// K_1 (rad).
    pub k1_rad: f64,
    /// K_2 (rad).
    pub k2_rad: f64,
    /// From the signs of `eigenvalues_per_s`.
    pub stability: Stability,
    /// The real parts of the Jacobian's eigenvalues (1/s), in increasing
    /// order.
    pub eigenvalues_per_s: [f64; 2],
}

/// Where one mode's damping rate changes sign along one axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignChange {
    /// The mode: 1 (nutation) or 2 (precession).
    pub mode: u8,
    /// The arm that is non-zero along the axis: 1 or 2.
    pub axis: u8,
    /// That arm's size there (rad).
    pub k_rad: f64,
    /// Whether the mode is damped (lambda < 0) below that size.
    pub damped_below: bool,
}

/// The amplitude plane of a flight state.
#[derive(Debug, Clone, PartialEq)]
pub struct AmplitudePlane {
    /// The largest arm size examined (rad).
    pub k_max_rad: f64,
    /// Every equilibrium, the origin first, then those on the K_1 axis,
    /// those on the K_2 axis and the interior ones, each by increasing size.
    pub critical_points: Vec<CriticalPoint>,
    /// Every sign change of each mode's damping along either axis.
    pub sign_changes: Vec<SignChange>,
    /// Whether every coefficient is linear (the plane is the origin alone).
    pub linear: bool,
    /// [lambda_1, lambda_2] at the origin (1/s).
    pub origin_rates: [f64; 2],
}

/// Points of each axis's scan.
const AXIS_SCAN: usize = 64;
/// Points on each side of the quadrant's scan.
const QUADRANT_SCAN: usize = 12;
/// Most Newton iterations for an interior point.
const NEWTON: usize = 40;

impl AmplitudePlane {
    /// The plane of the rates `lambdas(K1, K2) = [lambda_1, lambda_2]`
    /// (1/s) over 0 <= K_1, K_2 <= `k_max_rad`; `linear` when no
    /// coefficient varies with the angle (the origin alone is examined).
    pub fn new(
        lambdas: &dyn Fn(f64, f64) -> Result<[f64; 2]>,
        k_max_rad: f64,
        linear: bool,
    ) -> Result<Self> {
        let origin = lambdas(0.0, 0.0)?;
        let mut plane = AmplitudePlane {
            k_max_rad,
            critical_points: vec![CriticalPoint {
                k1_rad: 0.0,
                k2_rad: 0.0,
                stability: Stability::of(origin),
                eigenvalues_per_s: sorted(origin),
            }],
            sign_changes: Vec::new(),
            linear,
            origin_rates: origin,
        };
        if linear || !(k_max_rad.is_finite() && k_max_rad > 0.0) {
            return Ok(plane);
        }
        let step = k_max_rad / AXIS_SCAN as f64;
        // Each mode along each axis.
        for axis in [1u8, 2] {
            let at = |k: f64| if axis == 1 { (k, 0.0) } else { (0.0, k) };
            let mut last = origin;
            let mut k_last = 0.0;
            for i in 1..=AXIS_SCAN {
                let k = step * i as f64;
                let (k1, k2) = at(k);
                let now = lambdas(k1, k2)?;
                for mode in [0usize, 1] {
                    if (last[mode] < 0.0) != (now[mode] < 0.0) {
                        let f = |k: f64| -> Result<f64> {
                            let (a, b) = at(k);
                            Ok(lambdas(a, b)?[mode])
                        };
                        let root = bisect(&f, k_last, k, last[mode], 1e-10 * k_max_rad)?;
                        plane.sign_changes.push(SignChange {
                            mode: mode as u8 + 1,
                            axis,
                            k_rad: root,
                            damped_below: last[mode] < 0.0,
                        });
                        if mode + 1 == axis as usize {
                            let (k1, k2) = at(root);
                            plane.critical_points.push(critical(lambdas, k1, k2)?);
                        }
                    }
                }
                last = now;
                k_last = k;
            }
        }
        // Both rates vanish inside only where they change sign somewhere:
        // the quadrant is scanned where a rate changes sign on an axis.
        if !plane.sign_changes.is_empty() {
            plane.interior(lambdas)?;
        }
        Ok(plane)
    }

    /// The interior equilibria: cells of the quadrant's scan where both
    /// rates change sign, refined by Newton's method.
    fn interior(&mut self, lambdas: &dyn Fn(f64, f64) -> Result<[f64; 2]>) -> Result<()> {
        let n = QUADRANT_SCAN;
        let step = self.k_max_rad / n as f64;
        let mut values = vec![[0.0; 2]; (n + 1) * (n + 1)];
        for i in 0..=n {
            for j in 0..=n {
                values[i * (n + 1) + j] = lambdas(step * i as f64, step * j as f64)?;
            }
        }
        let mut found: Vec<CriticalPoint> = Vec::new();
        for i in 0..n {
            for j in 0..n {
                let corners = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                    .map(|(a, b)| values[a * (n + 1) + b]);
                let changes = |m: usize| {
                    let neg = corners.iter().filter(|c| c[m] < 0.0).count();
                    neg > 0 && neg < 4
                };
                if !(changes(0) && changes(1)) {
                    continue;
                }
                let start = (step * (i as f64 + 0.5), step * (j as f64 + 0.5));
                if let Some((k1, k2)) = newton(lambdas, start, self.k_max_rad)?
                    && k1 > 1e-6 * self.k_max_rad
                    && k2 > 1e-6 * self.k_max_rad
                    && !found.iter().any(|p| {
                        (p.k1_rad - k1).abs() + (p.k2_rad - k2).abs() < 1e-6 * self.k_max_rad
                    })
                {
                    found.push(critical(lambdas, k1, k2)?);
                }
            }
        }
        found.sort_by(|a, b| (a.k1_rad + a.k2_rad).total_cmp(&(b.k1_rad + b.k2_rad)));
        self.critical_points.extend(found);
        Ok(())
    }

    /// The stable equilibria other than the origin.
    pub fn stable_limits(&self) -> impl Iterator<Item = &CriticalPoint> {
        self.critical_points
            .iter()
            .skip(1)
            .filter(|p| p.stability == Stability::Stable)
    }

    /// The first sign change of `mode`'s damping along either axis: the
    /// smallest arm size at which it changes.
    pub fn first_change(&self, mode: u8) -> Option<&SignChange> {
        self.sign_changes
            .iter()
            .filter(|c| c.mode == mode)
            .min_by(|a, b| a.k_rad.total_cmp(&b.k_rad))
    }
}

/// A mode's name in the verdict.
fn mode_name(mode: u8) -> &'static str {
    if mode == 1 { "fast" } else { "slow" }
}

/// An angle in the verdict: three significant digits (deg).
fn deg(rad: f64) -> String {
    let d = rad.to_degrees();
    if d >= 100.0 {
        format!("{d:.0}")
    } else if d >= 10.0 {
        format!("{d:.1}")
    } else {
        format!("{d:.2}")
    }
}

impl AmplitudePlane {
    /// What the plane says, in one sentence: for each mode whether it grows
    /// or is damped at small angles, the limit cycle it settles into or the
    /// size at which its damping changes sign, and any equilibrium of both
    /// arms (module docs).
    pub fn verdict(&self) -> String {
        let at_zero = self.origin_rates;
        let word = |l: f64| if l < 0.0 { "is damped" } else { "grows" };
        if self.linear {
            return format!(
                "every coefficient is linear: the fast mode {} and the slow mode {} at every amplitude",
                word(at_zero[0]),
                word(at_zero[1])
            );
        }
        let mut parts = Vec::new();
        for mode in [2u8, 1] {
            let j = usize::from(mode - 1);
            let own = |p: &CriticalPoint| if mode == 1 { p.k1_rad } else { p.k2_rad };
            let other = |p: &CriticalPoint| if mode == 1 { p.k2_rad } else { p.k1_rad };
            let on_axis: Vec<&CriticalPoint> = self
                .critical_points
                .iter()
                .skip(1)
                .filter(|p| own(p) > 0.0 && other(p) == 0.0)
                .collect();
            let mut clauses = vec![format!(
                "the {} mode {} at small angles",
                mode_name(mode),
                word(at_zero[j])
            )];
            if let Some(p) = on_axis.iter().find(|p| p.stability == Stability::Stable) {
                clauses.push(format!("settles into a limit cycle of {} deg", deg(own(p))));
            } else if let Some(p) = on_axis.first() {
                clauses.push(format!(
                    "{} above {} deg of its own arm (an unstable limit cycle, a {})",
                    word(-at_zero[j]),
                    deg(own(p)),
                    p.stability.name()
                ));
            }
            let across = self
                .sign_changes
                .iter()
                .filter(|c| c.mode == mode && c.axis != mode)
                .min_by(|a, b| a.k_rad.total_cmp(&b.k_rad));
            if let Some(c) = across {
                let then = if c.damped_below { "grows" } else { "is damped" };
                clauses.push(format!(
                    "{then} once the {} arm exceeds {} deg",
                    mode_name(c.axis),
                    deg(c.k_rad)
                ));
            }
            if clauses.len() == 1 {
                clauses.push(format!(
                    "at every amplitude up to {} deg",
                    deg(self.k_max_rad)
                ));
                parts.push(clauses.join(" and "));
            } else {
                let last = clauses.pop().unwrap_or_default();
                parts.push(format!("{} and {last}", clauses.join(", ")));
            }
        }
        for p in self
            .critical_points
            .iter()
            .filter(|p| p.k1_rad > 0.0 && p.k2_rad > 0.0)
        {
            parts.push(format!(
                "both arms hold still at K1 = {} deg, K2 = {} deg ({})",
                deg(p.k1_rad),
                deg(p.k2_rad),
                p.stability.name()
            ));
        }
        parts.join("; ")
    }
}

/// The two numbers in increasing order.
fn sorted(e: [f64; 2]) -> [f64; 2] {
    if e[0] <= e[1] { e } else { [e[1], e[0]] }
}

/// The root of `f` in [a, b], where f(a) has the sign of `fa` and f(b) the
/// other, to `tol`.
fn bisect(f: &dyn Fn(f64) -> Result<f64>, a: f64, b: f64, fa: f64, tol: f64) -> Result<f64> {
    let (mut a, mut b) = (a, b);
    let negative_at_a = fa < 0.0;
    for _ in 0..200 {
        if b - a <= tol {
            break;
        }
        let m = 0.5 * (a + b);
        if (f(m)? < 0.0) == negative_at_a {
            a = m;
        } else {
            b = m;
        }
    }
    Ok(0.5 * (a + b))
}

/// The Jacobian of (lambda_1 K_1, lambda_2 K_2) at (k1, k2) by central
/// differences (one-sided at an axis, where the rates are even in the
/// other arm and its derivative is 0).
fn jacobian(
    lambdas: &dyn Fn(f64, f64) -> Result<[f64; 2]>,
    k1: f64,
    k2: f64,
) -> Result<([[f64; 2]; 2], [f64; 2])> {
    let l = lambdas(k1, k2)?;
    let scale = (k1 + k2).max(1e-12);
    let e = 1e-5 * scale;
    let d = |dk1: f64, dk2: f64| -> Result<[f64; 2]> {
        let plus = lambdas(k1 + dk1, k2 + dk2)?;
        let minus = lambdas((k1 - dk1).abs(), (k2 - dk2).abs())?;
        let h = 2.0 * (dk1 + dk2);
        Ok([(plus[0] - minus[0]) / h, (plus[1] - minus[1]) / h])
    };
    let d1 = d(e, 0.0)?;
    let d2 = d(0.0, e)?;
    Ok((
        [
            [l[0] + k1 * d1[0], k1 * d2[0]],
            [k2 * d1[1], l[1] + k2 * d2[1]],
        ],
        l,
    ))
}

/// The equilibrium at (k1, k2) with its eigenvalues and stability.
fn critical(
    lambdas: &dyn Fn(f64, f64) -> Result<[f64; 2]>,
    k1: f64,
    k2: f64,
) -> Result<CriticalPoint> {
    let (j, _) = jacobian(lambdas, k1, k2)?;
    let e = if k1 == 0.0 || k2 == 0.0 {
        // On an axis the Jacobian is diagonal (module docs).
        sorted([j[0][0], j[1][1]])
    } else {
        let tr = j[0][0] + j[1][1];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let disc = tr * tr - 4.0 * det;
        if disc >= 0.0 {
            let r = disc.sqrt();
            sorted([0.5 * (tr - r), 0.5 * (tr + r)])
        } else {
            [0.5 * tr, 0.5 * tr]
        }
    };
    Ok(CriticalPoint {
        k1_rad: k1,
        k2_rad: k2,
        stability: Stability::of(e),
        eigenvalues_per_s: e,
    })
}

/// Newton's method for lambda_1 = lambda_2 = 0 from `start`, inside the
/// quadrant of side `k_max`; `None` when it leaves it or does not
/// converge.
fn newton(
    lambdas: &dyn Fn(f64, f64) -> Result<[f64; 2]>,
    start: (f64, f64),
    k_max: f64,
) -> Result<Option<(f64, f64)>> {
    let (mut k1, mut k2) = start;
    for _ in 0..NEWTON {
        let l = lambdas(k1, k2)?;
        let e = 1e-6 * (k1 + k2);
        let a = lambdas(k1 + e, k2)?;
        let b = lambdas(k1, k2 + e)?;
        let j = [
            [(a[0] - l[0]) / e, (b[0] - l[0]) / e],
            [(a[1] - l[1]) / e, (b[1] - l[1]) / e],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det == 0.0 || !det.is_finite() {
            return Ok(None);
        }
        let d1 = (l[0] * j[1][1] - l[1] * j[0][1]) / det;
        let d2 = (l[1] * j[0][0] - l[0] * j[1][0]) / det;
        k1 -= d1;
        k2 -= d2;
        if !(k1 > 0.0 && k2 > 0.0 && k1 <= k_max && k2 <= k_max) {
            return Ok(None);
        }
        if d1.abs() + d2.abs() <= 1e-12 * k_max {
            return Ok(Some((k1, k2)));
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rates of the cubic-Magnus form, lambda_j = a_j + b_j (K_j^2 + 2 K_k^2):
    /// the slow mode's limit cycle at K_2* = sqrt(-a_2/b_2) with
    /// eigenvalues lambda_1(0, K_2*) = a_1 + 2 b_1 K_2*^2 and
    /// K_2* d lambda_2/dK_2 = 2 b_2 K_2*^2 = -2 a_2, and where the fast
    /// mode's damping vanishes along the K_2 axis, sqrt(-a_1/(2 b_1)).
    #[test]
    fn cubic_rates_give_the_closed_form_limit_cycle() {
        let (a1, b1, a2, b2) = (-1.4, 100.0, 0.2, -37.7);
        let lambdas = |k1: f64, k2: f64| -> Result<[f64; 2]> {
            Ok([
                a1 + b1 * (k1 * k1 + 2.0 * k2 * k2),
                a2 + b2 * (k2 * k2 + 2.0 * k1 * k1),
            ])
        };
        let plane = AmplitudePlane::new(&lambdas, 30f64.to_radians(), false).unwrap();
        let k2_star = (-a2 / b2).sqrt();
        let on_k2: Vec<_> = plane
            .critical_points
            .iter()
            .filter(|p| p.k1_rad == 0.0 && p.k2_rad > 0.0)
            .collect();
        assert_eq!(on_k2.len(), 1, "{plane:?}");
        let p = on_k2[0];
        assert!((p.k2_rad - k2_star).abs() < 1e-9 * k2_star, "{p:?}");
        assert_eq!(p.stability, Stability::Stable);
        let expected = sorted([a1 + 2.0 * b1 * k2_star * k2_star, -2.0 * a2]);
        for (e, x) in p.eigenvalues_per_s.iter().zip(expected) {
            assert!(
                (e - x).abs() < 1e-6,
                "{:?} vs {expected:?}",
                p.eigenvalues_per_s
            );
        }
        assert_eq!(plane.critical_points[0].stability, Stability::Saddle);
        let fast = plane
            .sign_changes
            .iter()
            .find(|c| c.mode == 1 && c.axis == 2)
            .expect("the fast mode's damping vanishes along the K_2 axis");
        assert!((fast.k_rad - (-a1 / (2.0 * b1)).sqrt()).abs() < 1e-9);
        assert!(fast.damped_below);
    }

    /// Rates with an interior equilibrium where both vanish, lambda_j =
    /// 0.75 - 200 K_j^2 - 100 K_k^2, at K1 = K2 = 0.05: found, with the
    /// Jacobian's eigenvalues of the closed form.
    #[test]
    fn an_interior_equilibrium_is_found_by_newton() {
        let lambdas = |k1: f64, k2: f64| -> Result<[f64; 2]> {
            Ok([
                0.75 - 200.0 * k1 * k1 - 100.0 * k2 * k2,
                0.75 - 100.0 * k1 * k1 - 200.0 * k2 * k2,
            ])
        };
        let plane = AmplitudePlane::new(&lambdas, 0.2, false).unwrap();
        let inside: Vec<_> = plane
            .critical_points
            .iter()
            .filter(|p| p.k1_rad > 0.0 && p.k2_rad > 0.0)
            .collect();
        assert_eq!(inside.len(), 1, "{plane:?}");
        let p = inside[0];
        assert!((p.k1_rad - 0.05).abs() < 1e-9 && (p.k2_rad - 0.05).abs() < 1e-9);
        // J = [[-400 k1^2, -200 k1 k2], [-200 k1 k2, -400 k2^2]] = [[-1, -0.5], [-0.5, -1]].
        let e = p.eigenvalues_per_s;
        assert!(
            (e[0] + 1.5).abs() < 1e-5 && (e[1] + 0.5).abs() < 1e-5,
            "{e:?}"
        );
        assert_eq!(p.stability, Stability::Stable);
    }
}
