//! The quasi-linear averages of every coefficient that varies with the
//! total angle (docs/model.md §21): the static moment, the Magnus moment,
//! the normal force and the damping, as a deck gives them at a flight
//! state's Mach number M.
//!
//! With xi = (K_j + K_k e^{i psi}) e^{i phi_j}, psi = phi_k - phi_j and
//! delta = |K_j + K_k e^{i psi}|, each coefficient c(M, delta) enters the
//! linear form through a law of the total angle:
//!
//! | term | in the linear form | law h(delta) | each mode feels |
//! |---|---|---|---|
//! | static moment | -i M_alpha xi | cm(M, delta)/delta | `A_j[h]` |
//! | Magnus moment | M_pb p xi | cm_magnus(M, delta)/delta | `A_j[h]` |
//! | normal force | L xi (the path turn, §17) | cn(M, delta)/delta - c_axial(M, delta) | `A_j[h]` |
//! | damping | M_qa mu, mu ~ -i xi' | cm_q_plus_alphadot(M, delta) | H_j (below) |
//!
//! The first three are proportional to xi: the projection on e^{i phi_j}
//! per unit K_j, averaged over psi, is the slope average of the static
//! moment ([`super`]),
//!
//! ```text
//! A_j[h] = (1/2 pi) \int_0^{2 pi} h(delta) (1 + (K_k/K_j) cos psi) d psi.
//! ```
//!
//! The damping multiplies the rate, xi' ~ i (w_j K_j e^{i phi_j} + w_k K_k
//! e^{i phi_k}) with w the modes' frequencies (the imaginary parts of their
//! roots). Its projection on e^{i phi_j} is `i w_j K_j <H> + i w_k K_k
//! <H cos psi>` (H is even in psi), and per unit i w_j K_j
//!
//! ```text
//! H_j = <H> + (w_k/w_j)(K_k/K_j) <H cos psi> = <H> + (w_k/w_j) (A_j[H] - <H>),
//! ```
//!
//! `<.>` the mean over psi. For a cubic law h = c0 + c2 delta^2
//! (delta^2 = K_j^2 + K_k^2 + 2 K_j K_k cos psi): `<h> = c0 + c2 (K_j^2 +
//! K_k^2)`, `<h cos psi> = c2 K_j K_k`, so `A_j[h] = c0 + c2 (K_j^2 + 2 K_k^2)`
//! and H_j = c0 + c2 (K_j^2 + (1 + w_k/w_j) K_k^2): a planar motion (w_k =
//! -w_j, K_j = K_k = A/2) gets c0 + c2 A^2/4, the equivalent linear damping
//! of an oscillation of amplitude A, and a circular one (K_k = 0) the law at
//! its angle.
//!
//! Where a mode's frequency vanishes its rate is not i w_j K_j e^{i phi_j}
//! and the projection per unit of it breaks down: the ratio w_k/w_j is
//! bounded to [`MAX_FREQUENCY_RATIO`] in size (its sign kept), beyond which
//! the damping is taken as at that ratio.
//!
//! The averages are taken on shared nodes, one reading of the deck
//! ([`flight::Deck::read`]) per node for every law, by the trapezoid rule
//! of [`super`] (the half period; nodes doubled from 8 until every average
//! agrees to 1e-11, at most 4096; below K_j = 1e-3 K_k the form integrated
//! by parts, [`super::mode_average`]). A law the deck does not give is
//! constant, the linear coefficient, and is not integrated: its average is
//! that constant exactly. Without a deck's `cm` the static moment is the
//! [`StaticMoment`]'s, as before (closed form for a cubic).

use super::{StaticMoment, half_period, mode_average, pieces};
use flight::{Deck, DeckAtMach, DeckColumn, PerCoefficient};

/// The number of laws, in the order [`STATIC`], [`MAGNUS`], [`LIFT`],
/// [`DAMPING`].
pub(crate) const LAWS: usize = 4;
/// The static moment's slope Cm/delta.
pub(crate) const STATIC: usize = 0;
/// The Magnus moment's slope cm_magnus/delta (as Cm_pbeta).
pub(crate) const MAGNUS: usize = 1;
/// The lift's slope CN/delta - C_axial (as Cn_alpha - C_axial).
pub(crate) const LIFT: usize = 2;
/// The damping Cm_q + Cm_alphadot.
pub(crate) const DAMPING: usize = 3;

/// The largest size of the frequency ratio w_k/w_j in the damping (module
/// docs). The Table I modes turn in opposite senses, with ratios of -0.82
/// and -1.22.
pub(crate) const MAX_FREQUENCY_RATIO: f64 = 10.0;

/// Below this ratio of the smaller arm to the larger, the smaller mode's
/// averages are their limit for a vanishing arm, h(K) + K h'(K)/2 at the
/// larger arm's size K (and the larger mode's h(K)): the next terms are of
/// order the ratio squared, 1e-8.
pub(crate) const SERIES_RATIO: f64 = 1e-4;

/// Convergence of the quadrature, relative to each average: the deck's
/// interpolant has a continuous slope only (as an alpha table's).
const TOLERANCE: f64 = 1e-11;

/// The linear coefficients at one flight state, as the linear theory took
/// them there, and the scales from a coefficient to its derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Linear {
    /// The state's Mach number (where the deck is read).
    pub(crate) mach: f64,
    /// q'S d: from Cm_alpha to M_alpha.
    pub(crate) qsd: f64,
    /// q'S d^2/(2V): from Cm_pbeta to M_pb and from Cm_q + Cm_alphadot to
    /// M_qa.
    pub(crate) rate: f64,
    /// q'S/(m V): from Cn_alpha - C_axial to the lift L; 0 without a mass.
    pub(crate) lift: f64,
    /// Each coefficient as the linear theory took it there.
    pub(crate) coefficients: PerCoefficient<f64>,
}

impl Linear {
    /// The linear value of each law.
    pub(crate) fn values(&self) -> [f64; LAWS] {
        let k = &self.coefficients;
        [
            k.cm_alpha,
            k.cm_pbeta,
            k.cn_alpha - k.c_axial,
            k.cm_q_plus_alphadot,
        ]
    }
}

/// Each mode's average of each law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Averages {
    /// `A_j[h]` of each law for the nutation (j = 0) and precession (1) modes.
    pub(crate) mode: [[f64; 2]; LAWS],
    /// `<h>`, the plain mean over psi, of each law (used for the damping).
    pub(crate) mean: [f64; LAWS],
}

impl Averages {
    /// Every law at the constants `values`, for both modes.
    fn constant(values: [f64; LAWS]) -> Self {
        Self {
            mode: values.map(|v| [v, v]),
            mean: values,
        }
    }
}

/// The laws at one flight state (module docs).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Laws<'a> {
    /// The static moment when the deck has no `cm`.
    pub(crate) static_moment: &'a StaticMoment,
    /// The deck, read at `linear.mach`.
    pub(crate) deck: Option<&'a Deck>,
    /// The linear coefficients and scales at the state.
    pub(crate) linear: Linear,
}

impl Laws<'_> {
    /// Which laws the deck makes vary with the angle (the lift only with a
    /// mass, without which it is 0).
    pub(crate) fn varying(&self) -> [bool; LAWS] {
        varying(self.deck, self.linear.lift != 0.0)
    }

    /// Each law at total angle `delta` (rad): the deck's columns at the
    /// state's Mach number, the linear values where it has none.
    #[cfg(test)]
    pub fn at(&self, delta: f64) -> [f64; LAWS] {
        self.read(self.reader().as_ref(), delta)
    }

    /// The deck at the state's Mach number, to read at many angles.
    fn reader(&self) -> Option<DeckAtMach<'_>> {
        self.deck.map(|d| d.at_mach(self.linear.mach))
    }

    /// Each law at total angle `delta` through `reader`, [`Laws::reader`]'s.
    fn read(&self, reader: Option<&DeckAtMach<'_>>, delta: f64) -> [f64; LAWS] {
        let l = &self.linear;
        let Some(deck) = reader else {
            return l.values();
        };
        let p = deck.read(delta);
        [
            p.over_alpha(DeckColumn::Cm)
                .unwrap_or(l.coefficients.cm_alpha),
            p.over_alpha(DeckColumn::CmMagnus)
                .unwrap_or(l.coefficients.cm_pbeta),
            p.over_alpha(DeckColumn::Cn)
                .unwrap_or(l.coefficients.cn_alpha)
                - p.value(DeckColumn::CAxial)
                    .unwrap_or(l.coefficients.c_axial),
            p.value(DeckColumn::CmQPlusAlphadot)
                .unwrap_or(l.coefficients.cm_q_plus_alphadot),
        ]
    }

    /// The averages each mode feels at arm sizes `k1`, `k2` (rad): the
    /// deck's laws by quadrature, the static moment by the
    /// [`StaticMoment`] unless the deck has `cm`, the others constant.
    pub(crate) fn effective(&self, k1: f64, k2: f64) -> Averages {
        let varying = self.varying();
        let mut a = if varying.iter().any(|&v| v) {
            let knots = self.deck.map_or(&[][..], |d| d.alpha_rad());
            let reader = self.reader();
            averages(
                &|d| self.read(reader.as_ref(), d),
                varying,
                k1,
                k2,
                self.linear.values(),
                knots,
            )
        } else {
            Averages::constant(self.linear.values())
        };
        if !varying[STATIC] {
            a.mode[STATIC] =
                self.static_moment
                    .effective(self.linear.coefficients.cm_alpha, k1, k2);
        }
        a
    }
}

/// Which laws a deck makes vary with the angle (`with_mass`: whether the
/// lift enters at all).
pub(crate) fn varying(deck: Option<&Deck>, with_mass: bool) -> [bool; LAWS] {
    let has = |c| deck.is_some_and(|d| d.has(c));
    [
        has(DeckColumn::Cm),
        has(DeckColumn::CmMagnus),
        with_mass && (has(DeckColumn::Cn) || has(DeckColumn::CAxial)),
        has(DeckColumn::CmQPlusAlphadot),
    ]
}

/// `H_j = <H> + (w_k/w_j)(A_j[H] - <H>)`, the damping mode j feels (module
/// docs), with `mean` = `<H>`, `weighted` = `A_j[H]`, `w_j` and `w_k` the
/// modes' frequencies; the ratio bounded by [`MAX_FREQUENCY_RATIO`] in size.
pub(crate) fn damping(mean: f64, weighted: f64, w_j: f64, w_k: f64) -> f64 {
    let ratio = if w_k.abs() <= MAX_FREQUENCY_RATIO * w_j.abs() {
        w_k / w_j
    } else {
        // |w_k/w_j| > the bound (or w_j = 0 with w_k != 0): the bound, with
        // the ratio's sign (w_j = +-0 taken with its sign bit).
        MAX_FREQUENCY_RATIO.copysign(w_k) * 1f64.copysign(w_j)
    };
    if ratio.is_finite() {
        mean + ratio * (weighted - mean)
    } else {
        // w_j = w_k = 0: no motion in either mode's phase; the mean.
        mean
    }
}

/// The averages of the laws `h` (each law's value at a total angle) for
/// arm sizes `k1`, `k2`: those marked `varying` on shared nodes (module
/// docs; Gauss-Legendre pieces between the `knots` of a table, the
/// trapezoid rule for a smooth law without them), the others at
/// `constants` exactly.
pub(crate) fn averages(
    h: &dyn Fn(f64) -> [f64; LAWS],
    varying: [bool; LAWS],
    k1: f64,
    k2: f64,
    constants: [f64; LAWS],
    knots: &[f64],
) -> Averages {
    let (k1, k2) = (k1.abs(), k2.abs());
    let (small, large) = (k1.min(k2), k1.max(k2));
    let mut out = if large == 0.0 || !large.is_finite() {
        // No motion: the total angle stays at the larger arm (0 for a body
        // at rest), and each mode feels the laws there.
        Averages::constant(h(large))
    } else if small < SERIES_RATIO * large {
        // The limit of a vanishing arm (super::mode_average): its mode feels
        // h + K h'/2 at the other's size K, the other mode and the mean h.
        let v = h(large);
        let e = 1e-5 * large;
        let (up, down) = (h(large + e), h(large - e));
        let mut a = Averages::constant(v);
        let j = usize::from(k1 > k2);
        for i in 0..LAWS {
            a.mode[i][j] = v[i] + 0.25 * large * (up[i] - down[i]) / e;
        }
        a
    } else {
        let mut a = if pieces::needed(k1, k2, knots) {
            let s = pieces::sums(h, k1, k2, knots);
            Averages {
                mode: s.map(|s| [s[1], s[2]]),
                mean: s.map(|s| s[0]),
            }
        } else {
            joint(h, varying, k1, k2)
        };
        if small < 1e-3 * large {
            // The weight K_k/K_j of the smaller mode would cost digits: its
            // average of each varying law by the form integrated by parts.
            let j = usize::from(k1 > k2);
            let (kj, kk) = if j == 0 { (k1, k2) } else { (k2, k1) };
            for i in (0..LAWS).filter(|&i| varying[i]) {
                let law = |d: f64| h(d)[i];
                a.mode[i][j] = mode_average(&law, kj, kk, TOLERANCE, knots);
            }
        }
        a
    };
    for i in (0..LAWS).filter(|&i| !varying[i]) {
        out.mode[i] = [constants[i]; 2];
        out.mean[i] = constants[i];
    }
    out
}

/// `<h>`, `A_1[h]` and `A_2[h]` of every law on the shared nodes of
/// [`half_period`], doubled until those of the `varying` laws agree to
/// [`TOLERANCE`]. Allocates nothing.
fn joint(h: &dyn Fn(f64) -> [f64; LAWS], varying: [bool; LAWS], k1: f64, k2: f64) -> Averages {
    let estimate = half_period(h, k1, k2, &|estimate, next| {
        (0..LAWS).filter(|&i| varying[i]).all(|i| {
            (0..3).all(|q| {
                (next[i][q] - estimate[i][q]).abs() <= TOLERANCE * next[i][q].abs().max(1e-300)
            })
        })
    });
    Averages {
        mode: estimate.map(|s| [s[1], s[2]]),
        mean: estimate.map(|s| s[0]),
    }
}

#[cfg(test)]
mod tests;
