use super::*;

/// Cubic laws h_i = c0_i + c2_i delta^2 of every law.
const C0: [f64; LAWS] = [-30.0, 2.0, 9.5, -1400.0];
const C2: [f64; LAWS] = [150.0, -40.0, 60.0, -9000.0];

fn cubic(d: f64) -> [f64; LAWS] {
    std::array::from_fn(|i| C0[i] + C2[i] * d * d)
}

/// The quadrature of every law against the cubic closed forms, A_j =
/// c0 + c2 (K_j^2 + 2 K_k^2), <h> = c0 + c2 (K_j^2 + K_k^2), and the damping
/// H_j = c0 + c2 (K_j^2 + (1 + w_k/w_j) K_k^2), for arms of every relative
/// size: 1e-11 (1e-9 for an arm 1e-3 of the other and less, by parts).
#[test]
fn quadrature_of_every_law_matches_the_cubic_closed_forms() {
    let (w1, w2) = (9.1, 5.6);
    for (k1, k2) in [
        (0.1, 0.05),
        (0.05, 0.1),
        (0.2, 0.2),
        (0.3, 1e-3),
        (3e-4, 0.2),
        (0.17, 0.0),
    ] {
        let a = averages(&cubic, [true; LAWS], k1, k2, C0, &[]);
        let tol = if k1.min(k2) < 1e-3 * k1.max(k2) {
            1e-9
        } else {
            1e-11
        };
        let close = |q: f64, closed: f64, what: &str| {
            assert!(
                (q - closed).abs() <= tol * closed.abs(),
                "K = ({k1}, {k2}) {what}: {q} vs {closed}"
            );
        };
        let sizes = [(k1, k2), (k2, k1)];
        let w = [(w1, w2), (w2, w1)];
        for i in 0..LAWS {
            let mean = C0[i] + C2[i] * (k1 * k1 + k2 * k2);
            close(a.mean[i], mean, "mean");
            for (j, (kj, kk)) in sizes.into_iter().enumerate() {
                close(
                    a.mode[i][j],
                    C0[i] + C2[i] * (kj * kj + 2.0 * kk * kk),
                    "A_j",
                );
            }
        }
        for (j, (kj, kk)) in sizes.into_iter().enumerate() {
            let (wj, wk) = w[j];
            let h = damping(a.mean[DAMPING], a.mode[DAMPING][j], wj, wk);
            let closed = C0[DAMPING] + C2[DAMPING] * (kj * kj + (1.0 + wk / wj) * kk * kk);
            close(h, closed, "H_j");
        }
    }
}

/// For a planar motion (K_1 = K_2 = A/2, w_2 = -w_1) the damping each mode
/// feels is the equivalent linear damping of theta = A cos(t) for any law,
/// <H(|theta|) theta'^2> / <theta'^2>: here a law with a quartic term,
/// against a midpoint sum of 100,000 points.
#[test]
fn planar_damping_is_the_equivalent_linear_damping_of_the_oscillation() {
    let law = |d: f64| {
        [
            0.0,
            0.0,
            0.0,
            -1400.0 * (1.0 + 20.0 * d * d + 300.0 * d.powi(4)),
        ]
    };
    let amplitude = 0.35;
    let a = averages(
        &law,
        [false, false, false, true],
        amplitude / 2.0,
        amplitude / 2.0,
        [0.0, 0.0, 0.0, -1400.0],
        &[],
    );
    let n = 100_000;
    let (mut num, mut den) = (0.0, 0.0);
    for k in 0..n {
        let t = std::f64::consts::TAU * (k as f64 + 0.5) / n as f64;
        let rate2 = t.sin().powi(2);
        num += law((amplitude * t.cos()).abs())[DAMPING] * rate2;
        den += rate2;
    }
    let equivalent = num / den;
    for j in 0..2 {
        let h = damping(a.mean[DAMPING], a.mode[DAMPING][j], 7.0, -7.0);
        assert!(
            (h - equivalent).abs() < 1e-9 * equivalent.abs(),
            "{h} vs {equivalent}"
        );
    }
}

/// A law the deck does not give is its constant, exactly; the frequency
/// ratio is bounded where a mode hardly turns.
#[test]
fn constant_laws_are_exact_and_the_frequency_ratio_is_bounded() {
    let a = averages(&cubic, [false, true, false, false], 0.2, 0.1, C0, &[]);
    for i in [STATIC, LIFT, DAMPING] {
        assert_eq!(a.mode[i], [C0[i]; 2]);
        assert_eq!(a.mean[i], C0[i]);
    }
    assert_ne!(a.mode[MAGNUS][0], C0[MAGNUS]);
    let (mean, weighted) = (-1400.0, -1500.0);
    assert_eq!(damping(mean, weighted, 0.0, 0.0), mean);
    let bound = mean + MAX_FREQUENCY_RATIO * (weighted - mean);
    assert_eq!(damping(mean, weighted, 0.0, 3.0), bound);
    assert_eq!(damping(mean, weighted, 1e-9, 3.0), bound);
    assert_eq!(damping(mean, weighted, -1e-9, 3.0), 2.0 * mean - bound);
    assert_eq!(
        damping(mean, weighted, 2.0, 3.0),
        mean + 1.5 * (weighted - mean)
    );
}

/// A deck of the laws at `mach`: every column `delta h(delta)` (or the
/// damping itself) sampled every `step_deg` to 30 deg at Mach 1.5 and
/// 2.5, the second row `scale` times the first.
fn deck_of(law: &dyn Fn(f64) -> [f64; LAWS], step_deg: f64, scale: f64) -> Deck {
    let n = (30.0 / step_deg).round() as usize;
    let alpha_deg: Vec<f64> = (0..=n).map(|k| step_deg * k as f64).collect();
    let rows = |i: usize, times_delta: bool| {
        let row: Vec<f64> = alpha_deg
            .iter()
            .map(|a| {
                let d = a.to_radians();
                law(d)[i] * if times_delta { d } else { 1.0 }
            })
            .collect();
        vec![row.clone(), row.iter().map(|v| v * scale).collect()]
    };
    Deck::new(
        vec![1.5, 2.5],
        alpha_deg.clone(),
        vec![
            (DeckColumn::Cm, rows(STATIC, true)),
            (DeckColumn::CmMagnus, rows(MAGNUS, true)),
            (DeckColumn::Cn, rows(LIFT, true)),
            (DeckColumn::CmQPlusAlphadot, rows(DAMPING, false)),
        ],
    )
    .expect("a valid deck")
}

/// The linear values a [`Laws`] at Mach 2 of [`deck_of`] would have been
/// given by the linear theory (the slopes and values at 0).
fn linear_of(deck: &Deck, mach: f64) -> Linear {
    let at = |c: DeckColumn| deck.linear(c.coefficient(), mach).expect("the column");
    Linear {
        mach,
        qsd: 132.7,
        rate: 0.00995,
        lift: 0.0059,
        coefficients: flight::PerCoefficient {
            cm_alpha: at(DeckColumn::Cm),
            cm_pbeta: at(DeckColumn::CmMagnus),
            cm_q_plus_alphadot: at(DeckColumn::CmQPlusAlphadot),
            cn_alpha: at(DeckColumn::Cn),
            ..Default::default()
        },
    }
}

/// A deck linear in the angle (constant slopes and damping) gives every
/// mode the linear coefficients at every amplitude: to rounding, 1e-12 (to
/// 1e-11 for an arm below 1e-3 of the other, whose form integrated by parts
/// takes the law's derivative by differences).
#[test]
fn a_linear_deck_gives_every_mode_the_linear_coefficients() {
    let deck = deck_of(&|_| C0, 2.0, 1.2);
    let moment = StaticMoment::default();
    let laws = Laws {
        static_moment: &moment,
        deck: Some(&deck),
        linear: linear_of(&deck, 2.0),
    };
    assert_eq!(laws.varying(), [true; LAWS]);
    let linear = laws.linear.values();
    for (i, v) in linear.iter().enumerate() {
        assert!((v - 1.1 * C0[i]).abs() < 1e-12 * C0[i].abs(), "{i}: {v}");
    }
    for (k1, k2) in [(0.3, 0.1), (0.02, 0.2), (1e-5, 0.2), (0.0, 0.0)] {
        let a = laws.effective(k1, k2);
        let tol = if k1 < 1e-3 * k2 { 1e-11 } else { 1e-12 };
        for (i, l) in linear.iter().enumerate() {
            for v in [a.mode[i][0], a.mode[i][1], a.mean[i]] {
                assert!(
                    (v - l).abs() < tol * l.abs(),
                    "K = ({k1}, {k2}), law {i}: {v} vs {l}"
                );
            }
        }
    }
}

/// A deck sampling the cubic laws every 0.5 deg, read between its Mach rows:
/// each column reaches its law (cm the static one, cm_magnus the Magnus
/// one, cn the lift, cm_q_plus_alphadot the damping), to the
/// interpolation's 1e-5 of the law's size (measured 3.5e-6 at most).
#[test]
fn a_deck_of_the_cubic_laws_averages_to_their_closed_forms() {
    let deck = deck_of(&cubic, 0.5, 1.2);
    let moment = StaticMoment::default();
    let laws = Laws {
        static_moment: &moment,
        deck: Some(&deck),
        linear: linear_of(&deck, 2.0),
    };
    let (k1, k2) = (0.15, 0.08);
    let a = laws.effective(k1, k2);
    for i in 0..LAWS {
        for (j, (kj, kk)) in [(k1, k2), (k2, k1)].into_iter().enumerate() {
            let closed = 1.1 * (C0[i] + C2[i] * (kj * kj + 2.0 * kk * kk));
            assert!(
                (a.mode[i][j] - closed).abs() < 1e-5 * closed.abs().max(C0[i].abs()),
                "law {i}, mode {j}: {} vs {closed}",
                a.mode[i][j]
            );
        }
    }
}

/// The Gauss pieces between a deck's knots against the trapezoid rule run
/// to its tolerance on the same deck (which needs its 4096 nodes there):
/// every law, mean and mode average to 1e-10, for arms unequal, nearly
/// equal (a corner near psi = pi) and far apart (to 1e-8 for an arm below
/// 1e-3 of the other, whose form integrated by parts the trapezoid rule
/// stops on at its estimate; measured 2.4e-9).
#[test]
fn gauss_pieces_between_the_knots_are_the_trapezoid_rules_averages() {
    let deck = deck_of(&cubic, 0.5, 1.2);
    let moment = StaticMoment::default();
    let laws = Laws {
        static_moment: &moment,
        deck: Some(&deck),
        linear: linear_of(&deck, 2.0),
    };
    let h = |d: f64| laws.at(d);
    for (k1, k2) in [(0.15, 0.08), (0.0702, 0.07), (0.3, 0.002), (0.01, 0.2)] {
        let fast = averages(&h, [true; LAWS], k1, k2, C0, deck.alpha_rad());
        let slow = averages(&h, [true; LAWS], k1, k2, C0, &[]);
        let tol = if k1.min(k2) < 1e-3 * k1.max(k2) {
            1e-8
        } else {
            1e-10
        };
        for i in 0..LAWS {
            let close = |a: f64, b: f64| (a - b).abs() <= tol * b.abs().max(1.0);
            assert!(
                close(fast.mean[i], slow.mean[i]),
                "K = ({k1}, {k2}) law {i}: {fast:?} vs {slow:?}"
            );
            for j in 0..2 {
                assert!(
                    close(fast.mode[i][j], slow.mode[i][j]),
                    "K = ({k1}, {k2}) law {i} mode {j}: {fast:?} vs {slow:?}"
                );
            }
        }
    }
}
