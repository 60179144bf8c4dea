//! After setup, a step performs no heap allocation: a counting global
//! allocator proves it (see `counting` for how it counts under `rayon`).

mod counting;

use counting::allocations_in;
use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Options, Simulation};
use janus::Params;

#[test]
fn steps_do_not_allocate() {
    let c = random_box(8, 14.0, 14.0, 1.25, 0.5, 11).unwrap();
    let b = vec![1.0; 8];
    let particles = c.particles(&b);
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
        let (allocations, ()) = allocations_in(|| {
            for _ in 0..3 {
                let report = sim.step(0.2).unwrap();
                assert!(report.hydrophobic.is_some() && report.mobility.is_some());
            }
        });
        assert_eq!(allocations, 0, "allocations during steps");
    }
}
