//! The binary's global allocator: it forwards to the system allocator and,
//! on a thread that is measuring ([`measure`]), counts the allocations and
//! records the largest. The counts are per thread: the tests of this binary
//! run in parallel threads, and the harness's own threads allocate too, so
//! only the allocations of the code under test are counted.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    /// Set on the thread under test while it measures.
    static MEASURING: Cell<bool> = const { Cell::new(false) };
    /// Allocations (and reallocations) while measuring.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    /// The largest size allocated while measuring (bytes).
    static LARGEST: Cell<usize> = const { Cell::new(0) };
}

/// Counts one allocation of `size` bytes on this thread, if it measures.
fn record(size: usize) {
    if MEASURING.with(Cell::get) {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        LARGEST.with(|l| l.set(l.get().max(size)));
    }
}

// SAFETY: forwards to the system allocator unchanged, only counting calls
// and recording sizes (in const thread-locals, which do not allocate).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        record(layout.size());
        // SAFETY: the caller upholds `GlobalAlloc::alloc`'s contract.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` above with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        record(new_size);
        // SAFETY: the caller upholds `GlobalAlloc::realloc`'s contract.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// What [`measure`] saw.
#[derive(Debug, Clone, Copy)]
pub struct Measured {
    /// Allocations and reallocations.
    pub allocations: usize,
    /// The largest size allocated (bytes).
    pub largest: usize,
}

/// Runs `f` on this thread, counting its allocations.
pub fn measure<R>(f: impl FnOnce() -> R) -> (R, Measured) {
    ALLOCATIONS.with(|n| n.set(0));
    LARGEST.with(|l| l.set(0));
    MEASURING.with(|m| m.set(true));
    let result = f();
    MEASURING.with(|m| m.set(false));
    let measured = Measured {
        allocations: ALLOCATIONS.with(Cell::get),
        largest: LARGEST.with(Cell::get),
    };
    (result, measured)
}

/// The counter sees this thread's allocations, and not another thread's
/// made while it measures: the allocation tests mean what they say.
#[test]
fn measure_counts_the_allocations_of_its_own_thread_only() {
    let (v, measured) = measure(|| Vec::<u64>::with_capacity(1000));
    assert_eq!(measured.allocations, 1);
    assert_eq!(measured.largest, 8000);
    drop(v);
    let ((), measured) = measure(|| {
        std::thread::spawn(|| drop(std::hint::black_box(vec![0u8; 1 << 20])))
            .join()
            .unwrap_or_else(|_| panic!("the other thread panicked"));
    });
    assert!(measured.largest < 1 << 20, "{measured:?}");
}
