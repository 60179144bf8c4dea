//! After setup, the screened-Laplace solve and the force evaluation perform no
//! heap allocation: a counting global allocator proves it.

mod common;
mod counting;

use common::*;
use counting::allocations_in;
use janus::simulation::DEFAULT_SERIES_TOL;
use janus::yukawa::{hydrophobic_forces, ForceWorkspace, ScreenedLaplace, VALUES_PER_DISK};

#[test]
fn solve_and_forces_do_not_allocate() {
    let cfg = six_cluster();
    let mut solver = ScreenedLaplace::new(16, cfg.len(), tight()).unwrap();
    let mut out = vec![0.0; VALUES_PER_DISK * cfg.len()];
    let mut work = ForceWorkspace::new(16, cfg.len(), DEFAULT_SERIES_TOL).unwrap();
    let disks = cfg.disks();
    let (allocations, ()) = allocations_in(|| {
        for _ in 0..3 {
            solver.solve(&disks, &cfg.b, 5.0).unwrap();
            hydrophobic_forces(&solver, 4.1, &mut work, &mut out).unwrap();
        }
    });
    assert_eq!(allocations, 0, "allocations during solve");
    assert!(out.iter().all(|v| v.is_finite()));
}

/// The same through the tree (`ScreenedLaplace::new_tree`, forces from its
/// local expansions): 200 disks, so that the product has far pairs and the
/// coarse space several blocks.
#[test]
fn tree_solves_do_not_allocate() {
    let c = janus::config::random_box::random_box(200, 60.0, 60.0, 1.25, 0.1, 9).unwrap();
    let disks = janus::geometry::Disks {
        x: &c.x,
        y: &c.y,
        theta: &c.theta,
        radius: &c.radius,
    };
    let b = vec![1.0; 200];
    let mut solver = ScreenedLaplace::new_tree(16, 200, tight(), 1e-10).unwrap();
    let mut out = vec![0.0; VALUES_PER_DISK * 200];
    let mut work = ForceWorkspace::new(16, 200, DEFAULT_SERIES_TOL).unwrap();
    let (allocations, ()) = allocations_in(|| {
        for _ in 0..2 {
            solver.solve(&disks, &b, 5.0).unwrap();
            hydrophobic_forces(&solver, 4.1, &mut work, &mut out).unwrap();
        }
    });
    assert_eq!(allocations, 0, "allocations during tree solves");
    let tree = solver.hierarchy().unwrap().tree();
    assert!((0..tree.boxes().len()).any(|t| !tree.far(t).is_empty()));
    assert!(solver.is_solved() && out.iter().all(|v| v.is_finite()));
}
