//! `solve_mobility` allocates nothing once its workspace exists: a counting
//! global allocator sees no allocation during repeated solves.

mod stokes_common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use janus::solve::GmresParams;
use janus::stokes::{solve_mobility, MobilityInput, MobilityWorkspace};
use stokes_common::*;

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
fn solve_allocates_nothing() {
    let scene = cluster();
    let n = 16;
    let nb = scene.len();
    let (bx, by) = sample_at_nodes(&scene, n, Some(&taylor_green));
    let mut ws = MobilityWorkspace::new(n, nb, GmresParams::default()).unwrap();
    let input = MobilityInput {
        disks: scene.disks(),
        mu: 1.0,
        fx: &scene.fx,
        fy: &scene.fy,
        torque: &scene.torque,
        background: Some((&bx, &by)),
    };
    let (mut vx, mut vy, mut om) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for _ in 0..3 {
        let info = solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
        assert!(info.iterations > 0);
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(after - before, 0, "allocations during solve_mobility");
}
