//! Rk4 keeps only the current state: its memory does not grow with its
//! number of steps, and `max_steps` bounds its work. The largest single
//! allocation is recorded with a global allocator.

use nalgebra::SVector;
use sixdof::integrator::{
    Dynamics, Failure, IntegrationFailure, IntegrationMethod, IntegratorConfig, integrate,
};
use sixdof::{SixdofError, TimeGrid};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Largest;

static LARGEST: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator unchanged, only recording sizes.
unsafe impl GlobalAlloc for Largest {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LARGEST.fetch_max(layout.size(), Ordering::SeqCst);
        // SAFETY: the caller upholds `GlobalAlloc::alloc`'s contract.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` above with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        LARGEST.fetch_max(new_size, Ordering::SeqCst);
        // SAFETY: the caller upholds `GlobalAlloc::realloc`'s contract.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Largest = Largest;

type Y2 = SVector<f64, 2>;

/// y'' = -y.
struct Oscillator;

impl Dynamics<2> for Oscillator {
    fn derivative(&self, _t: f64, y: &Y2) -> Result<Y2, Failure> {
        Ok(Y2::new(y[1], -y[0]))
    }
}

fn rk4(steps_per_output: u32, max_steps: u32) -> IntegratorConfig {
    IntegratorConfig {
        method: IntegrationMethod::Rk4,
        rk4_steps_per_output: steps_per_output,
        max_steps,
        ..Default::default()
    }
}

/// One test, so that no other test allocates while it measures.
#[test]
fn rk4_honours_max_steps_without_allocating() {
    // 100 intervals of 1e6 steps against a limit of 1e5: refused before
    // the first step (the old Rk4 stored all 1e8 steps, 1.6 GB).
    let grid = TimeGrid::with_len(0.0, 0.1, 101).unwrap();
    LARGEST.store(0, Ordering::SeqCst);
    let e = integrate(
        &rk4(1_000_000, 100_000),
        &Oscillator,
        &Y2::new(1.0, 0.0),
        &grid,
    )
    .unwrap_err();
    assert_eq!(
        e,
        IntegrationFailure::Rk4Steps {
            needed: 100_000_000,
            max_steps: 100_000
        }
    );
    assert!(LARGEST.load(Ordering::SeqCst) < 64 * 1024);

    // 4e5 steps that are allowed: only the grid's states are stored (the
    // old Rk4 stored 4e5 states and times, 10 MB).
    let grid = TimeGrid::with_len(0.0, 0.5, 3).unwrap();
    LARGEST.store(0, Ordering::SeqCst);
    let traj = integrate(
        &rk4(200_000, 400_000),
        &Oscillator,
        &Y2::new(1.0, 0.0),
        &grid,
    )
    .unwrap();
    assert!(LARGEST.load(Ordering::SeqCst) < 64 * 1024);
    assert_eq!(traj.stats.accepted_steps, 400_000);
    assert!((traj.states[2][0] - 1f64.cos()).abs() < 1e-9);

    // One step more than allowed.
    assert!(matches!(
        integrate(
            &rk4(200_000, 399_999),
            &Oscillator,
            &Y2::new(1.0, 0.0),
            &grid
        ),
        Err(IntegrationFailure::Rk4Steps {
            needed: 400_000,
            max_steps: 399_999
        })
    ));

    // The setting itself is bounded.
    assert!(matches!(
        rk4(1_000_001, 100).validate(),
        Err(SixdofError::InvalidInput {
            quantity: sixdof::Quantity::Rk4StepsPerOutput,
            ..
        })
    ));
    assert_eq!(
        rk4(u32::MAX, 100).validate().unwrap_err().to_string(),
        "rk4_steps_per_output must be between 1 and 1000000, got 4294967295"
    );
    assert!(rk4(1_000_000, 100).validate().is_ok());
}
