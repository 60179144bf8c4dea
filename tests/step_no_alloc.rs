//! After setup, a step performs no heap allocation: a counting global
//! allocator proves it. It counts the allocations of the threads that run
//! the kernel: the test's own thread in the serial build; with the `rayon`
//! feature, the worker of a one-thread pool the steps run in (`install`), so
//! that neither pool start-up nor the test harness's other threads count.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Options, Particles, Simulation};
use janus::Params;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Whether this thread's allocations are counted.
    static COUNTED: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if COUNTED.with(|c| c.get()) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[cfg(not(feature = "rayon"))]
fn run<R>(f: impl FnOnce() -> R) -> R {
    f()
}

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
    #[cfg(feature = "rayon")]
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .start_handler(|_| COUNTED.with(|c| c.set(true)))
        .build()
        .unwrap();
    #[cfg(not(feature = "rayon"))]
    COUNTED.with(|c| c.set(true));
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
        let steps = || {
            // The counter sees this thread's allocations.
            let probe = ALLOCATIONS.load(Ordering::SeqCst);
            drop(std::hint::black_box(vec![0u8; 8]));
            assert!(ALLOCATIONS.load(Ordering::SeqCst) > probe);
            sim.step(0.2).unwrap();
            let before = ALLOCATIONS.load(Ordering::SeqCst);
            for _ in 0..3 {
                let report = sim.step(0.2).unwrap();
                assert!(report.hydrophobic.is_some() && report.mobility.is_some());
            }
            ALLOCATIONS.load(Ordering::SeqCst) - before
        };
        #[cfg(feature = "rayon")]
        let allocations = pool.install(steps);
        #[cfg(not(feature = "rayon"))]
        let allocations = run(steps);
        assert_eq!(allocations, 0, "allocations during steps");
    }
}
