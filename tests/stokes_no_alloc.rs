//! `solve_mobility` allocates nothing once its workspace exists: a counting
//! global allocator sees no allocation during repeated solves.

mod stokes_common;

mod counting;

use counting::allocations_in;
use janus::solve::GmresParams;
use janus::stokes::{solve_mobility, MobilityInput, MobilityWorkspace};
use stokes_common::*;

#[test]
fn solve_allocates_nothing() {
    let scene = cluster();
    let n = 16;
    let nb = scene.len();
    let (bx, by) = sample_at_nodes(&scene, n, Some(&taylor_green));
    let mut ws = MobilityWorkspace::new(n, nb, GmresParams::default()).unwrap();
    let input = MobilityInput {
        disks: scene.disks(),
        mu: 1.0,
        fx: &scene.fx,
        fy: &scene.fy,
        torque: &scene.torque,
        background: Some((&bx, &by)),
    };
    let (mut vx, mut vy, mut om) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
    let (allocations, ()) = allocations_in(|| {
        for _ in 0..3 {
            let info = solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
            assert!(info.iterations > 0);
        }
    });
    assert_eq!(allocations, 0, "allocations during solve_mobility");
}
