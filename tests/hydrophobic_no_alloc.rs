//! After setup, the screened-Laplace solve and the force evaluation perform no
//! heap allocation: a counting global allocator proves it.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use common::*;
use janus::yukawa::{hydrophobic_forces, ScreenedLaplace};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn solve_and_forces_do_not_allocate() {
    let cfg = six_cluster();
    let mut solver = ScreenedLaplace::new(16, cfg.len(), tight()).unwrap();
    let mut out = vec![0.0; 4 * cfg.len()];
    let disks = cfg.disks();
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for _ in 0..3 {
        solver.solve(&disks, &cfg.b, 5.0).unwrap();
        hydrophobic_forces(&solver, 4.1, &mut out);
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(after - before, 0, "allocations during solve");
    assert!(out.iter().all(|v| v.is_finite()));
}
