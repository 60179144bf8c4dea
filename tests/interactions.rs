//! The interaction switch (`Options::interactions`): `auto` below the
//! crossover is the direct path bit for bit; the tree path agrees with the
//! direct one within the accuracy knob's tolerance; its memory per particle
//! at 100 000 particles.

mod common;
mod counting;

use common::state_bits;
use counting::bytes_in;
use janus::accuracy::dynamics_errors;
use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::interactions::{Interactions, TREE_CROSSOVER};
use janus::simulation::{Dynamics, Options, Simulation};
use janus::solve::GmresParams;
use janus::{Accuracy, Params};

fn simulation(nb: usize, options: Options) -> Simulation {
    let side = (nb as f64 * 15.0).sqrt();
    let c = random_box(nb, side, side, 1.25, 0.3, 5).unwrap();
    let b = vec![1.0; nb];
    Simulation::new(
        Params::default(),
        options,
        Flow::Shear { rate: 0.05 },
        c.particles(&b),
    )
    .unwrap()
}

#[test]
fn auto_below_the_crossover_is_the_direct_path_bit_for_bit() {
    const { assert!(60 < TREE_CROSSOVER) };
    let run = |interactions| {
        let mut sim = simulation(
            60,
            Options {
                interactions,
                ..Options::default()
            },
        );
        for _ in 0..2 {
            sim.step(0.2).unwrap();
        }
        state_bits(&sim)
    };
    assert_eq!(run(Interactions::Auto), run(Interactions::Direct));
}

/// With the knob at `t`, forces, torques and velocities through the tree
/// are within `t` of the direct path's (relative to the largest): both
/// resolve the same points; the tree adds a far-field error at the GMRES
/// tolerance (`1e-4 t`, the knob's rule), which acts as a residual.
#[test]
fn the_tree_path_agrees_with_the_direct_path() {
    for tolerance in [1e-2, 1e-6, 1e-10] {
        let options = |interactions| Options {
            accuracy: Some(Accuracy {
                tolerance,
                design_gap: None,
            }),
            interactions,
            ..Options::default()
        };
        let dynamics = |interactions| -> Dynamics {
            let mut sim = simulation(100, options(interactions));
            sim.dynamics().unwrap().clone()
        };
        let (direct, tree) = (dynamics(Interactions::Direct), dynamics(Interactions::Tree));
        let (forces, velocities) = dynamics_errors(&tree, &direct);
        println!("tolerance {tolerance:e}: forces {forces:.1e}, velocities {velocities:.1e}");
        assert!(
            forces <= tolerance && velocities <= tolerance,
            "{tolerance:e}: {forces:e}, {velocities:e}"
        );
    }
}

/// Memory through the tree at `N = 16` with the knob at 1e-2 (GMRES and far
/// field at 1e-6, the series at 1e-4), in closed form: linear in `Nb` (the
/// same per particle at 10 000 and 100 000 within 10 %). The issue asks for
/// at most 64 KB a particle; the whole simulation takes 48.2 KB (printed;
/// the breakdown: `cargo run --release --example footprint`). The direct
/// path would need `8 (N Nb)^2` bytes for its matrix alone.
fn memory_options() -> Options {
    Options {
        points: 16,
        gmres: GmresParams {
            tol: 1e-6,
            ..GmresParams::default()
        },
        series_tol: 1e-4,
        interactions: Interactions::Auto,
        ..Options::default()
    }
}

#[test]
fn the_tree_path_takes_linear_memory() {
    let nb = 100_000;
    let options = memory_options();
    let of = |options: &Options, nb| {
        Simulation::footprint(&Params::default(), options, &Flow::None, nb)
            .unwrap()
            .bytes
    };
    let f = |nb| of(&options, nb);
    let per_particle = f(nb) / nb;
    println!("{per_particle} bytes a particle through the tree at 100 000 particles");
    assert!(per_particle <= 64 * 1024, "{per_particle}");
    // Linear: the same per particle at 10 000 within 10 %.
    let at_10k = f(10_000) / 10_000;
    assert!(
        (per_particle as f64 / at_10k as f64 - 1.0).abs() < 0.1,
        "{at_10k} vs {per_particle}"
    );
    let direct = Options {
        interactions: Interactions::Direct,
        ..options
    };
    let dense = Simulation::footprint(&Params::default(), &direct, &Flow::None, 10_000)
        .unwrap()
        .bytes;
    assert!(dense >= 8 * (16 * 10_000usize).pow(2));
}

/// What `Simulation::new` allocates through the tree is its closed-form
/// footprint, to the byte, with and without the hydrophobic stage.
#[test]
fn creation_through_the_tree_allocates_the_footprint() {
    for hydrophobic in [true, false] {
        let mut options = Options {
            interactions: Interactions::Tree,
            ..memory_options()
        };
        options.effects.hydrophobic = hydrophobic;
        let nb = 500;
        let side = (nb as f64 * 15.0).sqrt();
        let c = random_box(nb, side, side, 1.25, 0.3, 5).unwrap();
        let b = vec![1.0; nb];
        let (bytes, sim) = bytes_in(|| {
            Simulation::new(Params::default(), options, Flow::None, c.particles(&b)).unwrap()
        });
        let want = Simulation::footprint(&Params::default(), &options, &Flow::None, nb).unwrap();
        assert_eq!(bytes, want.bytes, "hydrophobic {hydrophobic}");
        drop(sim);
    }
}
