//! `solve_mobility` allocates nothing once its workspace exists: a counting
//! global allocator sees no allocation during repeated solves.

mod stokes_common;

mod counting;

use counting::{allocations_in, bytes_in};
use janus::solve::GmresParams;
use janus::stokes::{solve_mobility, MobilityInput, MobilityWorkspace};
use stokes_common::*;

#[test]
fn solve_allocates_nothing() {
    let scene = cluster();
    let n = 16;
    let nb = scene.len();
    let (bx, by) = sample_at_nodes(&scene, n, Some(&taylor_green));
    let ws = MobilityWorkspace::new(n, nb, GmresParams::default()).unwrap();
    assert_solves_allocate_nothing(&scene, ws, (&bx, &by), 3, "solve_mobility");
}

/// `repeats` solves of `scene` in the background flow `(bx, by)` with the
/// workspace `ws` allocate nothing.
fn assert_solves_allocate_nothing(
    scene: &Scene,
    mut ws: MobilityWorkspace,
    (bx, by): (&[f64], &[f64]),
    repeats: usize,
    what: &str,
) {
    let nb = scene.len();
    let input = MobilityInput {
        disks: scene.disks(),
        mu: 1.0,
        fx: &scene.fx,
        fy: &scene.fy,
        torque: &scene.torque,
        background: Some((bx, by)),
    };
    let (mut vx, mut vy, mut om) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
    let (allocations, ()) = allocations_in(|| {
        for _ in 0..repeats {
            let info = solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
            assert!(info.iterations > 0);
        }
    });
    assert_eq!(allocations, 0, "allocations during {what}");
}

#[test]
fn tree_solve_allocates_nothing() {
    // 120 disks: many leaves, far boxes on every level
    let c = janus::config::random_box::random_box(120, 45.0, 45.0, C, 0.5, 7).unwrap();
    let nb = c.x.len();
    let scene = Scene {
        fx: (0..nb).map(|i| (i as f64).sin()).collect(),
        fy: (0..nb).map(|i| (2.0 * i as f64).cos()).collect(),
        torque: (0..nb).map(|i| (0.5 * i as f64).sin()).collect(),
        x: c.x,
        y: c.y,
        theta: c.theta,
        radius: c.radius,
    };
    let n = 16;
    let (bx, by) = sample_at_nodes(&scene, n, Some(&taylor_green));
    let ws = MobilityWorkspace::new_tree(n, nb, GmresParams::default(), 1e-13).unwrap();
    // A clone made before the first solve keeps the reserved room of its
    // tree and cell lists (`Vec::clone` would keep only their lengths).
    let twin = ws.clone();
    assert_solves_allocate_nothing(&scene, ws, (&bx, &by), 2, "a tree solve_mobility");
    assert_solves_allocate_nothing(&scene, twin, (&bx, &by), 2, "a clone's tree solve");
}

#[test]
fn tree_footprint_is_what_new_tree_reserves() {
    let g = GmresParams::default();
    for (n, nb, tol) in [
        (8, 1, 1e-2),
        (16, 60, 1e-6),
        (16, 2000, 1e-13),
        (32, 500, 1e-10),
    ] {
        let (bytes, ws) = bytes_in(|| MobilityWorkspace::new_tree(n, nb, g, tol).unwrap());
        let want = MobilityWorkspace::footprint_tree(n, nb, g.restart, tol).unwrap();
        assert_eq!(bytes, want.bytes, "n {n}, nb {nb}, tol {tol:e}");
        assert!(ws.tree_order().is_some());
    }
    // linear in Nb: at N = 16 and tolerance 1e-2, about 16 KB a disk (order 21
    // at theta = 0.6: hierarchy.rs, memory)
    let per_disk = |nb: usize| {
        MobilityWorkspace::footprint_tree(16, nb, g.restart, 1e-2)
            .unwrap()
            .bytes
            / nb
    };
    assert!(per_disk(100_000) <= per_disk(1_000) && per_disk(100_000) < 18_000);
    assert_eq!(MobilityWorkspace::footprint_tree(16, 10, 40, 1e-17), None);
}
