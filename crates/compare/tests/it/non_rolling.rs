//! The 6-DOF in the non-rolling frame (`sixdof.frame = "non-rolling"`,
//! docs/model.md §10.1) against the body-axis reference form, on every
//! bundled case (products of inertia, trims, Mach and alpha tables, the
//! atmosphere included).

use case::ValidCase;
use sixdof::Frame;
use std::path::Path;
use tricyclic::TimeGrid;

fn cases() -> Vec<ValidCase> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|f| ValidCase::load(&f).unwrap())
        .collect()
}

/// At rtol = atol = 1e-13 both forms converge to the same motion: their
/// xi_6 agree to 1e-9 of the angle on every bundled case (over at most its
/// first 3 s), or, where the
/// body form's own integration error at that tolerance is larger (the
/// alpha-table case, whose interpolant has a continuous slope only, so that
/// the eighth-order steps lose order at its nodes: 3.7e-9 rad between 1e-12
/// and 1e-13), to twice that error. At the default 1e-10 the non-rolling
/// form never takes more steps, and is within 2e-7 of the angle of the
/// converged motion (1e-6 across a deck's Mach rows).
#[test]
fn non_rolling_frame_matches_the_body_form_on_every_bundled_case() {
    for case in cases() {
        // At most the first 3 s: the limit-cycle shell flies 30 s, which at
        // 1e-13 the body form would take a million steps for.
        let g = case.grid();
        let grid = TimeGrid::new(g.t0_s(), g.t_end_s().min(3.0), g.dt_s()).unwrap();
        let run = |frame: Frame, tol: Option<f64>| {
            let mut sim = case.simulation().clone();
            sim.frame = frame;
            if let Some(t) = tol {
                sim.integrator.rtol = t;
                sim.integrator.atol = t;
            }
            sim.run(&grid).unwrap()
        };
        let distance = |a: &sixdof::Run, b: &sixdof::Run| {
            a.samples
                .iter()
                .zip(&b.samples)
                .map(|(x, y)| (x.xi - y.xi).norm())
                .fold(0.0, f64::max)
        };
        let (a, b) = (
            run(Frame::Body, Some(1e-13)),
            run(Frame::NonRolling, Some(1e-13)),
        );
        let own = distance(&run(Frame::Body, Some(1e-12)), &a);
        let scale = a.samples.iter().map(|s| s.xi.norm()).fold(0.0, f64::max);
        let worst = distance(&a, &b);
        let (da, db) = (run(Frame::Body, None), run(Frame::NonRolling, None));
        let (ea, eb) = (distance(&da, &a), distance(&db, &a));
        eprintln!(
            "{:<34} |dxi|/|xi| {:.2e} (body's own {:.2e}); at 1e-10 body {:.2e}, non-rolling {:.2e}; steps {} -> {}, rhs {} -> {}",
            case.name,
            worst / scale,
            own / scale,
            ea / scale,
            eb / scale,
            da.stats.accepted_steps,
            db.stats.accepted_steps,
            da.stats.rhs_evals,
            db.stats.rhs_evals
        );
        // The default form (non-rolling) at the default tolerance is within
        // 2e-7 of the angle of the converged motion (measured at most
        // 1.5e-7, on the alpha-table case; the body form's is up to 8.8e-7,
        // on the spin-stabilised shell), and within 1e-6 on a deck of
        // several Mach rows, whose blend is linear in the Mach number and
        // so has a kink at every row the flight crosses (the deck rocket:
        // 8.2e-7 in half the body form's steps).
        let across_mach_rows = case
            .aero
            .deck
            .as_ref()
            .is_some_and(|d| d.data.mach.len() > 1);
        let limit = if across_mach_rows { 1e-6 } else { 2e-7 };
        assert!(eb <= limit * scale, "{}: {eb:e} of {scale:e}", case.name);
        let bound = (1e-9 * scale).max(2.0 * own);
        assert!(worst <= bound, "{}: {worst:e} of {scale:e}", case.name);
        assert!(
            db.stats.accepted_steps <= da.stats.accepted_steps,
            "{}: {:?} vs {:?}",
            case.name,
            db.stats,
            da.stats
        );
    }
}
