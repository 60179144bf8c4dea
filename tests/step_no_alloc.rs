//! After setup, a step performs no heap allocation: a counting global
//! allocator proves it. It counts the allocations of the thread that runs the
//! kernel: the test's own thread in the serial build; with the `rayon`
//! feature, the worker of a one-thread pool the steps run in (`install`), so
//! that neither pool start-up nor other threads count.

mod counting;

use counting::allocations_in;
use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Options, Particles, Simulation};
use janus::Params;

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
        .build()
        .unwrap();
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
            sim.step(0.2).unwrap();
            allocations_in(|| {
                for _ in 0..3 {
                    let report = sim.step(0.2).unwrap();
                    assert!(report.hydrophobic.is_some() && report.mobility.is_some());
                }
            })
            .0
        };
        #[cfg(feature = "rayon")]
        let allocations = pool.install(steps);
        #[cfg(not(feature = "rayon"))]
        let allocations = run(steps);
        assert_eq!(allocations, 0, "allocations during steps");
    }
}
