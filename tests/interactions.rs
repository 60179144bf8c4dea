//! The interaction switch (`Options::interactions`): `auto` below the
//! crossover is the direct path bit for bit; the tree path agrees with the
//! direct one within the accuracy knob's tolerance (a random box in shear,
//! the accuracy study's hard cases; a 2 000-disk box, `--ignored`); its
//! memory per particle at 100 000 particles.

mod common;
mod counting;

use common::{from_checkpoint, pair, state_bits, Config};
use counting::bytes_in;
use janus::accuracy::dynamics_errors;
use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::interactions::{Interactions, TREE_CROSSOVER, TREE_CROSSOVER_TIGHT};
use janus::simulation::{Dynamics, Options, Simulation, DEFAULT_SERIES_TOL};
use janus::solve::GmresParams;
use janus::{Accuracy, Params};

/// A random box of `nb` disks, `b = 1`.
fn random(nb: usize) -> Config {
    let side = (nb as f64 * 15.0).sqrt();
    let c = random_box(nb, side, side, 1.25, 0.3, 5).unwrap();
    Config {
        b: vec![1.0; nb],
        x: c.x,
        y: c.y,
        theta: c.theta,
        radius: c.radius,
    }
}

fn simulation(nb: usize, options: Options) -> Simulation {
    let c = random(nb);
    Simulation::new(
        Params::default(),
        options,
        Flow::Shear { rate: 0.05 },
        c.particles(),
    )
    .unwrap()
}

/// Between the two crossovers `auto` follows the GMRES tolerance: at the
/// default 1e-13 (high far-field orders) 120 particles go directly, with
/// the knob at 1e-2 (GMRES 1e-6) through the tree, bit for bit each.
#[test]
fn auto_between_the_crossovers_follows_the_tolerance() {
    const { assert!(TREE_CROSSOVER <= 120 && 120 < TREE_CROSSOVER_TIGHT) };
    let run = |interactions, accuracy| {
        let mut sim = simulation(
            120,
            Options {
                interactions,
                accuracy,
                ..Options::default()
            },
        );
        sim.step(0.2).unwrap();
        state_bits(&sim)
    };
    let knob = Some(Accuracy::of(1e-2));
    assert_eq!(
        run(Interactions::Auto, None),
        run(Interactions::Direct, None)
    );
    assert_eq!(run(Interactions::Auto, knob), run(Interactions::Tree, knob));
    assert_ne!(
        run(Interactions::Tree, knob),
        run(Interactions::Direct, knob)
    );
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

/// The knob at `tolerance` on one path.
fn knob(tolerance: f64, interactions: Interactions) -> Options {
    Options {
        accuracy: Some(Accuracy::of(tolerance)),
        interactions,
        ..Options::default()
    }
}

/// The errors (forces and torques; velocities and angular velocities) of
/// the tree path's dynamics against the direct path's, the knob at
/// `tolerance` on both (so both take the same `N`).
fn tree_against_direct(
    params: Params,
    flow: impl Fn() -> Flow,
    c: &Config,
    tolerance: f64,
) -> (f64, f64) {
    let dynamics = |interactions| -> Dynamics {
        let mut sim =
            Simulation::new(params, knob(tolerance, interactions), flow(), c.particles()).unwrap();
        sim.dynamics().unwrap().clone()
    };
    dynamics_errors(
        &dynamics(Interactions::Tree),
        &dynamics(Interactions::Direct),
    )
}

/// With the knob at `t`, forces, torques and velocities through the tree
/// are within `t` of the direct path's (relative to the largest): both
/// resolve the same points; the tree adds a far-field error at the GMRES
/// tolerance (`1e-4 t`, the knob's rule), which acts as a residual.
#[test]
fn the_tree_path_agrees_with_the_direct_path() {
    let c = random(100);
    for tolerance in [1e-2, 1e-6, 1e-10] {
        let flow = || Flow::Shear { rate: 0.05 };
        let (forces, velocities) = tree_against_direct(Params::default(), flow, &c, tolerance);
        println!("tolerance {tolerance:e}: forces {forces:.1e}, velocities {velocities:.1e}");
        assert!(
            forces <= tolerance && velocities <= tolerance,
            "{tolerance:e}: {forces:e}, {velocities:e}"
        );
    }
}

/// The same on the hard cases of the accuracy study, the whole step's
/// outputs (forces and torques of the hydrophobic and repulsion stages, the
/// rigid velocities of the mobility solve under them), no background flow
/// (a shear would dominate the velocities' scale): the relaxed and the
/// striated 60-particle clusters (closest gaps 0.39 and 0.094 nm), a pair at
/// 0.05 nm and the relaxed cluster at `rho/c = 100`. The bound is the
/// request: the GMRES and far-field tolerance is `1e-4 t`, and the study
/// measured the velocity error at up to 2 500 times the GMRES tolerance in
/// dense clusters (README, "Error against time"), i.e. `0.25 t`.
#[test]
fn the_tree_path_agrees_with_the_direct_path_on_the_hard_cases() {
    let screening = Params {
        rho: 125.0,
        ..Params::default()
    };
    let relaxed = from_checkpoint("benches/data/relaxed_60.toml");
    let cases = [
        ("relaxed", Params::default(), relaxed.clone()),
        (
            "striated",
            Params::default(),
            from_checkpoint("benches/data/striated_60.toml"),
        ),
        ("pair 0.05 nm", Params::default(), pair(0.05, 0.4, 2.8, 1.0)),
        ("rho/c = 100", screening, relaxed),
    ];
    for (name, params, c) in &cases {
        for tolerance in [1e-2, 1e-6, 1e-10] {
            let (forces, velocities) = tree_against_direct(*params, || Flow::None, c, tolerance);
            println!(
                "{name}, tolerance {tolerance:e}: forces {forces:.1e}, velocities {velocities:.1e}"
            );
            assert!(
                forces <= tolerance && velocities <= tolerance,
                "{name} {tolerance:e}: {forces:e}, {velocities:e}"
            );
        }
    }
}

/// A random box of 2 000 disks (the default scene's area fraction 0.33,
/// closest gap 0.3 nm), the knob at 1e-2 through the tree, against the
/// tree at the same `N` with GMRES, far field and series at round-off
/// (1e-13, 1e-17): the direct path itself would need `8 (N Nb)^2` bytes,
/// 10 GB and more, for its matrix, while the tree's products at 1e-13 are
/// the direct sums to round-off at 2 000 disks (`tests/yukawa_tree.rs`,
/// `tests/stokes_tree.rs`), so the reference is the direct result to about
/// 1e-12. Too long for CI on this machine (two evaluations of a 2 000-disk
/// step through the tree): `--ignored`.
#[test]
#[ignore]
fn the_tree_path_meets_the_knob_on_2000_disks() {
    let (c, tolerance) = (random(2000), 1e-2);
    let run = |options: Options| -> (Dynamics, Options) {
        let mut sim =
            Simulation::new(Params::default(), options, Flow::None, c.particles()).unwrap();
        (sim.dynamics().unwrap().clone(), *sim.options())
    };
    let (tree, chosen) = run(knob(tolerance, Interactions::Tree));
    let (reference, _) = run(Options {
        points: chosen.points,
        gmres: GmresParams {
            tol: 1e-13,
            ..chosen.gmres
        },
        series_tol: DEFAULT_SERIES_TOL,
        interactions: Interactions::Tree,
        ..Options::default()
    });
    let (forces, velocities) = dynamics_errors(&tree, &reference);
    println!(
        "2 000 disks, tolerance {tolerance:e}, N = {}: forces {forces:.1e}, velocities {velocities:.1e}",
        chosen.points
    );
    assert!(
        forces <= tolerance && velocities <= tolerance,
        "{forces:e}, {velocities:e}"
    );
}

/// Memory through the tree at `N = 16` with the knob at 1e-2 (GMRES and far
/// field at 1e-6, the series at 1e-4), in closed form: linear in `Nb` (the
/// same per particle at 10 000 and 100 000 within 10 %). The issue asks for
/// at most 64 KB a particle; the whole simulation takes 50.4 KB (printed;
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
