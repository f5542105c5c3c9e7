use case::ValidCase;
use tricyclic::amplitude::StepControl;
use tricyclic::budget;

#[test]
fn scratch_amplitude_convergence() {
    for name in ["limit_cycle_shell", "deck_rocket", "mach_table_climb", "cubic_static_moment", "large_angle_30deg_sine"] {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../cases/{name}.toml"));
        let case = ValidCase::load(&file).unwrap();
        let grid = *case.grid();
        let t = case.theory();
        let fine = budget::amplitude_with(t, &grid, case.segments() * 4, StepControl { tolerance: 1e-9, max_step_s: grid.dt_s() / 16.0 }).unwrap();
        let size = fine.xi.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for tol in [3e-6, 1e-6] {
        let a = budget::amplitude_with(t, &grid, case.segments(), StepControl { tolerance: tol, ..Default::default() }).unwrap();
        let d = a.xi.iter().zip(&fine.xi).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max);
        eprintln!("{name} {tol:e}: steps {} (fine {}), max diff {:.3e} of {:.3e} = {:.3e}", a.arms.len(), fine.arms.len(), d, size, d / size);
        }
    }
}

#[test]
fn scratch_timing() {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/limit_cycle_shell.toml");
    let case = ValidCase::load(&file).unwrap();
    let grid = *case.grid();
    let t = case.theory();
    for tol in [3e-6, 1e-6] {
        let start = std::time::Instant::now();
        let mut steps = 0;
        for _ in 0..20 {
            let a = budget::amplitude_with(t, &grid, case.segments(), StepControl { tolerance: tol, ..Default::default() }).unwrap();
            steps = a.arms.len();
        }
        eprintln!("tol {tol:e}: {steps} steps, {:.3} ms", start.elapsed().as_secs_f64() * 1e3 / 20.0);
    }
    let start = std::time::Instant::now();
    for _ in 0..5 {
        case.simulator().run(&grid).unwrap();
    }
    eprintln!("6-DOF {:.3} ms", start.elapsed().as_secs_f64() * 1e3 / 5.0);
}

#[test]
fn scratch_order() {
    for name in ["vaughn1968_tricyclic_nogravity", "vaughn1968_tricyclic_3s", "spin_stabilised_shell"] {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../cases/{name}.toml"));
        let case = ValidCase::load(&file).unwrap();
        let grid = *case.grid();
        let t = case.theory();
        let run = |m: usize| budget::amplitude_with(t, &grid, m, StepControl { tolerance: 1e-12, max_step_s: grid.dt_s() / m as f64 }).unwrap();
        let reference = run(256);
        let size = reference.xi.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for m in [2usize, 4, 8, 16, 32] {
            let a = run(m);
            let d = a.xi.iter().zip(&reference.xi).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max);
            eprintln!("{name} dt/{m}: {:.3e}", d / size);
        }
    }
}

#[test]
fn scratch_reads() {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/limit_cycle_shell.toml");
    let case = ValidCase::load(&file).unwrap();
    let grid = *case.grid();
    let before = tricyclic::quasilinear::modes::READS.load(std::sync::atomic::Ordering::Relaxed);
    let a = budget::amplitude_with(case.theory(), &grid, case.segments(), StepControl { tolerance: 1e-5, ..Default::default() }).unwrap();
    let after = tricyclic::quasilinear::modes::READS.load(std::sync::atomic::Ordering::Relaxed);
    eprintln!("steps {} reads {} per step {}", a.arms.len(), after - before, (after - before) as f64 / a.arms.len() as f64);
    for s in a.arms.iter().step_by(60) { eprintln!("t {:.3} k1 {:.3e} k2 {:.4} m1 {:.4} m2 {:.5}", s.t_s, s.k1_rad.to_degrees(), s.k2_rad.to_degrees(), s.roots.m1, s.roots.m2); }
}

#[test]
fn scratch_vs_piecewise() {
    for name in ["mach_table_climb", "deck_rocket", "vaughn1968_tricyclic_3s", "spin_stabilised_shell", "cubic_static_moment"] {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../cases/{name}.toml"));
        let case = ValidCase::load(&file).unwrap();
        let grid = *case.grid();
        let t = case.theory();
        let a = budget::amplitude(t, &grid, case.segments()).unwrap();
        let p = budget::piecewise(t, &grid, tricyclic::Method::Exact, 64).unwrap();
        let size = p.xi.iter().map(|z| z.norm()).fold(0.0, f64::max);
        let d = a.xi.iter().zip(&p.xi).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max);
        let run = case.simulator().run(&grid).unwrap();
        let six: Vec<_> = run.samples.iter().map(|s| s.xi).collect();
        let e = |xi: &[num_complex::Complex64]| xi.iter().zip(&six).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max) / size;
        eprintln!("{name}: amplitude vs linear piecewise {:.3e}; vs 6-DOF: amplitude {:.3e}, piecewise {:.3e}", d / size, e(&a.xi), e(&p.xi));
    }
}

#[test]
fn scratch_isolate() {
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mach_table_climb.toml");
    let base = ValidCase::load(&file).unwrap();
    for (label, edit) in [
        ("as is", &(|_c: &mut case::Case| {}) as &dyn Fn(&mut case::Case)),
        ("no gravity", &|c: &mut case::Case| c.flight.gravity = false),
        ("no roll damping", &|c: &mut case::Case| c.aero.cl_p = 0.0),
        ("no trim", &|c: &mut case::Case| c.aero.delta_deg = 0.0),
        ("none", &|c: &mut case::Case| { c.flight.gravity = false; c.aero.cl_p = 0.0; c.aero.delta_deg = 0.0; }),
    ] {
        let mut c = base.case().clone();
        edit(&mut c);
        let case = ValidCase::new(c).unwrap();
        let grid = *case.grid();
        let t = case.theory();
        let a = budget::amplitude(t, &grid, case.segments()).unwrap();
        let p = budget::piecewise(t, &grid, tricyclic::Method::Exact, 64).unwrap();
        let size = p.xi.iter().map(|z| z.norm()).fold(0.0, f64::max);
        let d = a.xi.iter().zip(&p.xi).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max);
        eprintln!("{label}: amplitude vs linear piecewise {:.3e}", d / size);
        if label == "as is" {
            for k in (0..grid.len()).step_by(6) {
                eprintln!("  t {:.2}: |a| {:.5e} |p| {:.5e} diff {:.3e}", grid.time(k), a.xi[k].norm(), p.xi[k].norm(), (a.xi[k] - p.xi[k]).norm() / size);
            }
        }
    }
}

#[test]
fn scratch_plane() {
    for name in ["limit_cycle_shell", "deck_rocket", "cubic_static_moment", "vaughn1968_tricyclic"] {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../cases/{name}.toml"));
        let case = ValidCase::load(&file).unwrap();
        let t = case.theory();
        let start = std::time::Instant::now();
        let plane = budget::amplitude_plane(t, &t.launch_state()).unwrap();
        eprintln!("{name} ({:.2} ms): {}", start.elapsed().as_secs_f64() * 1e3, plane.verdict());
        for p in &plane.critical_points { eprintln!("   ({:.4}, {:.4}) deg {:?} {:?}", p.k1_rad.to_degrees(), p.k2_rad.to_degrees(), p.stability, p.eigenvalues_per_s); }
        for c in &plane.sign_changes { eprintln!("   change mode {} axis {} at {:.4} deg, damped below {}", c.mode, c.axis, c.k_rad.to_degrees(), c.damped_below); }
        let grid = *case.grid();
        let a = budget::amplitude(t, &grid, case.segments()).unwrap();
        let f0 = tricyclic::amplitude::flown::Flown::of(&a.arms[0]);
        let f1 = tricyclic::amplitude::flown::Flown::of(a.arms.last().unwrap());
        eprintln!("   start {:?} {}, end {:?} {} at limit {:?}", f0.modes, f0.trend(1.0), f1.modes, f1.trend(1.0), f1.at_limit(&plane).map(tricyclic::amplitude::flown::limit_name));
    }
}
