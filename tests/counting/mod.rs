//! The counting global allocator of the no-allocation tests: the system
//! allocator, counting the allocations made by the current thread (other
//! threads — the test harness's, rayon's start-up — do not disturb the count).
//! With the `rayon` feature the measured code runs on the worker of a
//! one-thread pool (`install`), so that the kernel's parallel loops run on
//! the thread being counted and rayon's job injection from outside a pool
//! (which allocates) stays out of the count.
#![allow(dead_code)] // each test binary uses part of this module

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

pub struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    static BYTES: Cell<usize> = const { Cell::new(0) };
}

fn count(bytes: usize) {
    // `try_with` fails only during thread teardown, when nothing is measured.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
    let _ = BYTES.try_with(|c| c.set(c.get() + bytes));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count(layout.size());
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count(layout.size());
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count(new_size);
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by this thread so far.
pub fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// The bytes `f` allocates on this thread (a reallocation counts its new
/// size), run here (not inside a pool).
pub fn bytes_in<R>(f: impl FnOnce() -> R) -> (usize, R) {
    let before = BYTES.with(Cell::get);
    let r = f();
    (BYTES.with(Cell::get) - before, r)
}

/// The number of allocations `f` makes on the thread that runs it, after
/// checking that the counter sees an allocation made there.
fn measure<R>(f: impl FnOnce() -> R) -> (usize, R) {
    let probe = allocations();
    drop(std::hint::black_box(Vec::<f64>::with_capacity(1)));
    assert_eq!(
        allocations() - probe,
        1,
        "the counter does not see this thread"
    );
    let before = allocations();
    let r = f();
    (allocations() - before, r)
}

/// The number of allocations `f` makes (see the module doc).
#[cfg(not(feature = "rayon"))]
pub fn allocations_in<R>(f: impl FnOnce() -> R) -> (usize, R) {
    measure(f)
}

/// The number of allocations `f` makes (see the module doc).
#[cfg(feature = "rayon")]
pub fn allocations_in<R: Send>(f: impl FnOnce() -> R + Send) -> (usize, R) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    pool.install(|| measure(f))
}
