//! With the `rayon` feature, results do not depend on the thread count: the
//! kernel's parallel loops fill disjoint outputs, each by the same sequence of
//! operations, so one and two threads agree bit for bit.
#![cfg(feature = "rayon")]

mod common;

use common::state_bits;
use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Options, Simulation};
use janus::Params;

/// `f` run inside a pool of `threads` threads.
fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

fn run(threads: usize, options: Options) -> Vec<u64> {
    on_threads(threads, || {
        let c = random_box(12, 16.0, 16.0, 1.25, 0.5, 21).unwrap();
        let b = vec![1.0; 12];
        let particles = c.particles(&b);
        let mut sim = Simulation::new(
            Params::default(),
            options,
            Flow::Shear { rate: 0.05 },
            particles,
        )
        .unwrap();
        for _ in 0..5 {
            sim.step(0.2).unwrap();
        }
        let d = sim.dynamics().unwrap().clone();
        let s = sim.state();
        s.x.iter()
            .chain(&s.y)
            .chain(&s.theta)
            .chain(&d.fx)
            .chain(&d.fy)
            .chain(&d.torque)
            .chain(&d.vx)
            .chain(&d.vy)
            .chain(&d.omega)
            .chain([d.energy.hydrophobic, d.energy.repulsion].iter())
            .map(|v| v.to_bits())
            .collect()
    })
}

#[test]
fn one_and_two_threads_agree_bit_for_bit() {
    assert_eq!(run(1, Options::default()), run(2, Options::default()));
}

/// With the warm start too, on both paths: the guesses are the solutions,
/// which agree.
#[test]
fn warm_steps_agree_bit_for_bit_on_one_and_two_threads() {
    use janus::simulation::interactions::Interactions;
    for interactions in [Interactions::Direct, Interactions::Tree] {
        let warm = Options {
            warm_start: true,
            interactions,
            ..Options::default()
        };
        assert_eq!(run(1, warm), run(2, warm), "{interactions:?}");
    }
}

/// The thermal parts (`janus::brownian`) on `threads` threads: noise and
/// drift velocities of three draws, as bits.
fn thermal(threads: usize) -> Vec<u64> {
    on_threads(threads, || {
        let c = random_box(12, 16.0, 16.0, 1.25, 0.5, 21).unwrap();
        let b = vec![1.0; 12];
        let mut sim = Simulation::new(
            Params::default(),
            Options::default(),
            Flow::None,
            c.particles(&b),
        )
        .unwrap();
        let mut ws = janus::brownian::workspace::ThermalWorkspace::new(12, 72).unwrap();
        let mut bits = Vec::new();
        for step in 0..3 {
            let (mut vx, mut vy, mut om) = (vec![0.0; 12], vec![0.0; 12], vec![0.0; 12]);
            sim.thermal_velocities(4.11, 0.2, (8, step), &mut ws, &mut vx, &mut vy, &mut om)
                .unwrap();
            bits.extend(vx.iter().chain(&vy).chain(&om).map(|v| v.to_bits()));
            sim.thermal_drift(4.11, (8, step), &mut ws, &mut vx, &mut vy, &mut om)
                .unwrap();
            bits.extend(vx.iter().chain(&vy).chain(&om).map(|v| v.to_bits()));
        }
        bits
    })
}

#[test]
fn thermal_parts_agree_bit_for_bit_on_one_and_two_threads() {
    assert_eq!(thermal(1), thermal(2));
}

/// Thermal steps (`Params::kbt > 0`, Euler–Maruyama) on `threads` threads:
/// the states after four steps, as bits.
fn thermal_steps(threads: usize) -> Vec<u64> {
    on_threads(threads, || {
        let c = random_box(12, 16.0, 16.0, 1.25, 0.5, 21).unwrap();
        let b = vec![1.0; 12];
        let params = Params {
            kbt: 4.11,
            ..Params::default()
        };
        let options = Options {
            thermal_seed: 9,
            ..Options::default()
        };
        let mut sim = Simulation::new(params, options, Flow::None, c.particles(&b)).unwrap();
        for _ in 0..4 {
            sim.step(0.05).unwrap();
        }
        state_bits(&sim)
    })
}

#[test]
fn thermal_steps_agree_bit_for_bit_on_one_and_two_threads() {
    assert_eq!(thermal_steps(1), thermal_steps(2));
}

/// The screened-Laplace solve through the tree (`ScreenedLaplace::new_tree`)
/// and its forces on `threads` threads, as bits: 300 disks, so that the
/// tree has far pairs, several coarse blocks and boxes to spread.
fn tree_solve(threads: usize) -> Vec<u64> {
    use janus::solve::GmresParams;
    use janus::yukawa::{hydrophobic_forces, ForceWorkspace, ScreenedLaplace, VALUES_PER_DISK};
    on_threads(threads, || {
        let c = random_box(300, 70.0, 70.0, 1.25, 0.1, 4).unwrap();
        let disks = janus::geometry::Disks {
            x: &c.x,
            y: &c.y,
            theta: &c.theta,
            radius: &c.radius,
        };
        let gmres = GmresParams {
            tol: 1e-8,
            ..GmresParams::default()
        };
        let mut s = ScreenedLaplace::new_tree(16, 300, gmres, 1e-8).unwrap();
        s.solve(&disks, &vec![1.0; 300], 5.0).unwrap();
        let mut out = vec![0.0; VALUES_PER_DISK * 300];
        let mut work = ForceWorkspace::new(16, 300, 1e-15).unwrap();
        hydrophobic_forces(&s, 4.1, &mut work, &mut out).unwrap();
        (0..300)
            .flat_map(|j| s.coefficients(j).to_vec())
            .chain(out)
            .map(|v| v.to_bits())
            .collect()
    })
}

#[test]
fn tree_solves_agree_bit_for_bit_on_one_and_two_threads() {
    assert_eq!(tree_solve(1), tree_solve(2));
}

/// A mobility solve through the quadtree on `threads` threads: velocities
/// and the solved densities, as bits.
fn tree_mobility(threads: usize) -> Vec<u64> {
    use janus::solve::GmresParams;
    use janus::stokes::{solve_mobility, MobilityInput, MobilityWorkspace};
    on_threads(threads, || {
        let c = random_box(150, 50.0, 50.0, 1.25, 0.5, 4).unwrap();
        let nb = c.x.len();
        let wave = |a: f64| (0..nb).map(|i| (a * i as f64).sin()).collect::<Vec<_>>();
        let (fx, fy, torque) = (wave(1.1), wave(0.6), wave(2.3));
        let input = MobilityInput {
            disks: janus::geometry::Disks {
                x: &c.x,
                y: &c.y,
                theta: &c.theta,
                radius: &c.radius,
            },
            mu: 1.0,
            fx: &fx,
            fy: &fy,
            torque: &torque,
            background: None,
        };
        let mut ws = MobilityWorkspace::new_tree(16, nb, GmresParams::default(), 1e-8).unwrap();
        let (mut vx, mut vy, mut om) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
        solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
        let (mut yx, mut yy) = (vec![0.0; 16], vec![0.0; 16]);
        let mut bits: Vec<u64> = vx
            .iter()
            .chain(&vy)
            .chain(&om)
            .map(|v| v.to_bits())
            .collect();
        for i in 0..nb {
            ws.density(i, &mut yx, &mut yy).unwrap();
            bits.extend(yx.iter().chain(&yy).map(|v| v.to_bits()));
        }
        bits
    })
}

#[test]
fn tree_mobility_agrees_bit_for_bit_on_one_and_two_threads() {
    assert_eq!(tree_mobility(1), tree_mobility(2));
}

/// Steps of a simulation through the tree (`Interactions::Tree`) on
/// `threads` threads, as bits of the state.
fn tree_steps(threads: usize) -> Vec<u64> {
    on_threads(threads, || {
        let c = random_box(80, 36.0, 36.0, 1.25, 0.3, 6).unwrap();
        let b = vec![1.0; 80];
        let options = Options {
            interactions: janus::simulation::interactions::Interactions::Tree,
            ..Options::default()
        };
        let flow = Flow::Shear { rate: 0.05 };
        let mut sim = Simulation::new(Params::default(), options, flow, c.particles(&b)).unwrap();
        for _ in 0..2 {
            sim.step(0.2).unwrap();
        }
        state_bits(&sim)
    })
}

#[test]
fn tree_steps_agree_bit_for_bit_on_one_and_two_threads() {
    assert_eq!(tree_steps(1), tree_steps(2));
}
