//! The cost of a thermal pair that opens from a close gap, with
//! `Simulation::refine` (the points stay at what the closest gap needed) or
//! `Simulation::adapt` (they fall again as the pair opens): two b = 1 disks
//! 0.01 nm apart, the repulsion of `tests/brownian_boltzmann.rs` (`M` = 40
//! pN, `rho0` = 1 nm), `kBT` = 4.11, the default seed, the knob at 1e-3, `--steps` steps
//! (default 300) of 0.01 ns, the rebuild before each. Prints the points
//! after every 10 steps and the gap at the end. Meant for instruction
//! counts, the two side by side in one session:
//!
//! ```text
//! cargo build --release --example adapt_cost
//! valgrind --tool=callgrind target/release/examples/adapt_cost -- refine
//! valgrind --tool=callgrind target/release/examples/adapt_cost -- adapt
//! ```

use janus::flow::Flow;
use janus::simulation::{Options, Particles, Simulation};
use janus::{Accuracy, Params};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--").collect();
    let adapt = match args.first().map(String::as_str) {
        Some("adapt") => true,
        Some("refine") => false,
        _ => {
            eprintln!("usage: adapt_cost refine|adapt [--steps K]");
            std::process::exit(2);
        }
    };
    let steps = match args.iter().position(|a| a == "--steps") {
        Some(i) => args
            .get(i + 1)
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| {
                eprintln!("--steps needs a count");
                std::process::exit(2)
            }),
        None => 300usize,
    };
    let params = Params {
        kbt: 4.11,
        repulsion_modulus: 40.0,
        repulsion_distance: 1.0,
        ..Params::default()
    };
    let options = Options {
        accuracy: Some(Accuracy::of(1e-3)),
        ..Options::default()
    };
    let particles = Particles {
        x: &[0.0, 2.51],
        y: &[0.0, 0.0],
        theta: &[1.5, 1.5],
        b: &[1.0, 1.0],
        radius: &[1.25, 1.25],
    };
    let mut sim = Simulation::new(params, options, Flow::None, particles).unwrap();
    let mut points = vec![sim.options().points];
    let mut rebuilds = 0;
    for k in 1..=steps {
        let rebuilt = if adapt { sim.adapt() } else { sim.refine() };
        rebuilds += usize::from(rebuilt.unwrap().is_some());
        sim.step(0.01).unwrap();
        if k % 10 == 0 {
            points.push(sim.options().points);
        }
    }
    println!(
        "{}: {steps} steps, {rebuilds} rebuilds, points every 10 steps {points:?}, final gap {:.4} nm",
        if adapt { "adapt" } else { "refine" },
        sim.disks().min_gap()
    );
}
