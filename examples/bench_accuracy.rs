//! Accuracy against cost: for a random cluster, the relative error of the
//! hydrophobic forces/torques and of the velocities against a converged
//! reference (N = 128), and the wall time of each solve, as N grows.
//!
//! `cargo run --release --example bench_accuracy [-- NB]` (default 20 disks).

use std::time::Instant;

use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Dynamics, Effects, Options, Particles, Simulation};
use janus::Params;

fn dynamics(particles: Particles, points: usize, effects: Effects) -> (Dynamics, f64) {
    let options = Options {
        points,
        effects,
        ..Options::default()
    };
    let mut sim = Simulation::new(Params::default(), options, Flow::None, particles).unwrap();
    sim.dynamics().unwrap();
    // Time the median of five evaluations.
    let mut times: Vec<f64> = (0..5)
        .map(|_| {
            let state = sim.state();
            let t = Instant::now();
            sim.set_state(&state).unwrap();
            sim.dynamics().unwrap();
            t.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (sim.dynamics().unwrap().clone(), times[2])
}

fn rel(a: &[&[f64]], b: &[&[f64]]) -> f64 {
    let scale = b
        .iter()
        .flat_map(|s| s.iter())
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y.iter()))
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

fn main() {
    let nb: usize = std::env::args()
        .nth(1)
        .map_or(20, |s| s.parse().expect("number of disks"));
    let side = (nb as f64 * 16.0).sqrt();
    let c = random_box(nb, side, side, 1.25, 0.5, 7).unwrap();
    let b = vec![1.0; nb];
    let particles = c.particles(&b);
    let hydrophobic_only = Effects {
        hydrophobic: true,
        repulsion: false,
        hydrodynamics: false,
    };
    let all = Effects::default();
    let (h_ref, _) = dynamics(particles, 128, hydrophobic_only);
    let (v_ref, _) = dynamics(particles, 128, all);
    println!("{nb} random disks (gaps >= 0.5 nm), reference N = 128");
    println!("   N  force/torque error  time(hydrophobic)  velocity error  time(all stages)");
    for n in [8, 12, 16, 24, 32, 48, 64] {
        let (h, th) = dynamics(particles, n, hydrophobic_only);
        let (v, tv) = dynamics(particles, n, all);
        let eh = rel(
            &[&h.fx, &h.fy, &h.torque],
            &[&h_ref.fx, &h_ref.fy, &h_ref.torque],
        );
        let ev = rel(
            &[&v.vx, &v.vy, &v.omega],
            &[&v_ref.vx, &v_ref.vy, &v_ref.omega],
        );
        println!(
            "{n:4} {eh:19.2e} {:15.1} ms {ev:15.2e} {:14.1} ms",
            th * 1e3,
            tv * 1e3
        );
    }
}
