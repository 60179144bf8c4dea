//! After setup, a step performs no heap allocation (serial build): a counting
//! global allocator proves it. With the `rayon` feature the kernel's own code
//! still allocates nothing, but rayon's scheduler may, so the test is serial.
#![cfg(not(feature = "rayon"))]

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Options, Particles, Simulation};
use janus::Params;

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
fn steps_do_not_allocate() {
    let c = random_box(8, 14.0, 14.0, 1.25, 0.5, 11).unwrap();
    let (b, r) = (vec![1.0; 8], vec![1.25; 8]);
    let particles = Particles {
        x: &c.x,
        y: &c.y,
        theta: &c.theta,
        b: &b,
        radius: &r,
    };
    for flow in [
        Flow::None,
        Flow::Shear { rate: 0.05 },
        Flow::TaylorGreen {
            amplitude: 0.1,
            length: 2.0,
        },
    ] {
        let mut sim =
            Simulation::new(Params::default(), Options::default(), flow, particles).unwrap();
        sim.step(0.2).unwrap();
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        for _ in 0..3 {
            let report = sim.step(0.2).unwrap();
            assert!(report.hydrophobic.is_some() && report.mobility.is_some());
        }
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(after - before, 0, "allocations during steps");
    }
}
