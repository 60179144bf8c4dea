//! A long run of a dense random cluster: 60 particles, 2000 steps of
//! dt = 0.2 ns at the paper's N = 16, every effect on: no NaN, no overlap, the
//! free energy lower at the end. It runs in the `rayon` build of the test
//! command, on all cores (results do not depend on the thread count).
#![cfg(feature = "rayon")]

use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Options, Simulation};
use janus::Params;

#[test]
fn sixty_particles_two_thousand_steps() {
    let nb = 60;
    let side = 30.0;
    let c = random_box(nb, side, side, 1.25, 0.5, 2024).unwrap();
    let b = vec![1.0; nb];
    let particles = c.particles(&b);
    let mut sim =
        Simulation::new(Params::default(), Options::default(), Flow::None, particles).unwrap();
    let e0 = sim.dynamics().unwrap().energy.total();
    let steps: usize = std::env::var("JANUS_LONG_RUN_STEPS").map_or(2000, |s| s.parse().unwrap());
    let mut min_gap = f64::INFINITY;
    let mut max_iterations = 0;
    for _ in 0..steps {
        let report = sim.step(0.2).expect("step failed");
        max_iterations = max_iterations.max(
            report
                .hydrophobic
                .unwrap()
                .iterations
                .max(report.mobility.unwrap().iterations),
        );
        let d = sim.disks();
        for i in 0..nb {
            for j in i + 1..nb {
                min_gap = min_gap.min(d.gap(i, j));
            }
        }
        let s = sim.state();
        assert!(s
            .x
            .iter()
            .chain(&s.y)
            .chain(&s.theta)
            .all(|v| v.is_finite()));
    }
    let e1 = sim.dynamics().unwrap().energy.total();
    println!("{steps} steps: energy {e0:.3} -> {e1:.3} pN, smallest gap {min_gap:.3} nm, most GMRES iterations {max_iterations}");
    assert!(min_gap > 0.0);
    assert!(e1 < e0);
}
