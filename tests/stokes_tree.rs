//! The mobility solve through the quadtree (`MobilityWorkspace::new_tree`)
//! against the direct path: the hard cases of the accuracy study (the relaxed
//! and striated 60-particle clusters, a pair at a 0.05 nm gap) and a
//! 300-disk random box at tree tolerances 1e-2 ... 1e-10 and the default
//! 1e-13; one operator application on a 2 000-disk random box; the fluid
//! velocity; the closed forms of one disk; GMRES iterations against `Nb`
//! (random boxes, tiled clusters). (`rho/c = 100` is a screened-Laplace
//! case: the Stokes solve has no screening length.)

mod stokes_common;

use janus::config::random_box::random_box;
use janus::solve::GmresParams;
use janus::stokes::MobilityWorkspace;
use janus_scene::checkpoint::Checkpoint;
use stokes_common::*;

/// A scene with loads of no symmetry on the disks of a configuration.
fn loaded(x: Vec<f64>, y: Vec<f64>, theta: Vec<f64>, radius: Vec<f64>) -> Scene {
    let nb = x.len();
    let wave = |a: f64, b: f64| (0..nb).map(|i| (a * i as f64 + b).sin()).collect();
    Scene {
        x,
        y,
        theta,
        radius,
        fx: wave(1.3, 0.2),
        fy: wave(0.7, 1.1),
        torque: wave(2.1, -0.4),
    }
}

fn from_checkpoint(file: &str) -> Scene {
    let cp = Checkpoint::read(std::path::Path::new(file)).unwrap();
    loaded(cp.state.x, cp.state.y, cp.state.theta, cp.radius)
}

fn random(count: usize, seed: u64) -> Scene {
    // the default scene's area fraction, about 0.22 (60 disks of radius
    // 1.25 in a 30 x 30 box)
    let side = (count as f64 * std::f64::consts::PI * C * C / 0.218).sqrt();
    let c = random_box(count, side, side, C, 0.5, seed).unwrap();
    loaded(c.x, c.y, c.theta, c.radius)
}

/// The tree solve at tree tolerance `tol` (GMRES at its default 1e-13, so
/// that the difference from the direct solve is the tree's).
fn tree(scene: &Scene, n: usize, tol: f64) -> Motion {
    let mut ws = MobilityWorkspace::new_tree(n, scene.len(), GmresParams::default(), tol).unwrap();
    solve_in(&mut ws, scene, Some(&taylor_green))
}

/// Tree against direct (GMRES 1e-13) for every tolerance of the sweep: the
/// velocities within the tolerance, relative to the largest.
fn sweep(scene: &Scene, n: usize) {
    let direct = solve_in(
        &mut MobilityWorkspace::new(n, scene.len(), GmresParams::default()).unwrap(),
        scene,
        Some(&taylor_green),
    );
    for tol in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10] {
        let t = tree(scene, n, tol);
        let err = rel_err(&t.v, &direct.v);
        println!(
            "tol {tol:e}: error {err:.2e}, {} iterations (direct {})",
            t.info.iterations, direct.info.iterations
        );
        assert!(err <= tol, "tol {tol:e}: velocities off by {err:e}");
    }
    // default tolerance: the direct result to round-off
    let t = tree(scene, n, 1e-13);
    let err = rel_err(&t.v, &direct.v);
    println!("tol 1e-13: error {err:.2e}");
    assert!(err <= 1e-11, "default tolerance: {err:e}");
}

#[test]
fn relaxed_cluster() {
    sweep(&from_checkpoint("benches/data/relaxed_60.toml"), 16);
}

#[test]
fn striated_cluster() {
    sweep(&from_checkpoint("benches/data/striated_60.toml"), 16);
}

#[test]
fn pair_at_a_twentieth_of_a_nanometre() {
    // two disks are one leaf: the tree path is the direct one, bit for bit
    let scene = pair(0.05, [0.3, -1.0]);
    let d = solve_in(
        &mut MobilityWorkspace::new(32, 2, GmresParams::default()).unwrap(),
        &scene,
        None,
    );
    let mut ws = MobilityWorkspace::new_tree(32, 2, GmresParams::default(), 1e-13).unwrap();
    let t = solve_in(&mut ws, &scene, None);
    assert_eq!(t.v, d.v);
}

#[test]
fn random_box_of_300() {
    sweep(&random(300, 3), 16);
}

#[test]
fn one_disk_closed_forms() {
    let scene = loaded(vec![3.0], vec![-2.0], vec![0.4], vec![C]);
    let mut ws = MobilityWorkspace::new_tree(16, 1, GmresParams::default(), 1e-13).unwrap();
    let m = solve_in(&mut ws, &scene, None);
    assert_eq!(m.info.iterations, 0);
    let k = 1.0 / (4.0 * std::f64::consts::PI);
    let s = (0.5 - C.ln()) * k;
    let want = [
        scene.fx[0] * s,
        scene.fy[0] * s,
        scene.torque[0] * k / (C * C),
    ];
    for (g, w) in m.v[0].iter().zip(want) {
        assert!(
            (g - w).abs() <= 1e-14 * (1.0 + w.abs()),
            "{:?} vs {want:?}",
            m.v[0]
        );
    }
}

#[test]
fn one_disk_far_from_the_origin_is_the_direct_path() {
    // the tree's only box is the disk's leaf: nothing goes through expansions
    let scene = loaded(vec![3.0e5], vec![-2.0e5], vec![0.4], vec![C]);
    let mut ws = MobilityWorkspace::new_tree(16, 1, GmresParams::default(), 1e-13).unwrap();
    let t = solve_in(&mut ws, &scene, Some(&taylor_green));
    let d = solve(&scene, 16, Some(&taylor_green));
    assert_eq!(t.v, d.v);
}

/// One application of `I + C`, direct and through the tree at each
/// tolerance, on a 2 000-disk random box: within the tolerance relative to
/// the largest trace value.
#[test]
fn operator_on_a_random_box_of_2000() {
    use janus::geometry::Fourier;
    use janus::solve::LinOp;
    use janus::stokes::complex::Complex;
    use janus::stokes::exterior::horner_len;
    use janus::stokes::frames::Frames;
    use janus::stokes::hierarchy::{Hierarchy, TreeInteraction};
    use janus::stokes::interaction::Interaction;
    use std::time::Instant;

    let scene = random(2000, 5);
    let (n, nb) = (16, scene.len());
    let fourier = Fourier::new(n).unwrap();
    let mut frames = Frames::new(n, nb).unwrap();
    frames.set(&scene.disks(), &fourier);
    let x: Vec<f64> = (0..2 * n * nb)
        .map(|k| (0.37 * k as f64).sin() * (1.0 + (k % 7) as f64) / 8.0)
        .collect();
    let (mut modes, mut tables) = (
        vec![0.0; 2 * n * nb],
        vec![Complex::ZERO; nb * horner_len(n)],
    );
    let mut direct = vec![0.0; x.len()];
    let clock = Instant::now();
    Interaction {
        fourier: &fourier,
        frames: &frames,
        modes: &mut modes,
        tables: &mut tables,
        evaluations: 0,
    }
    .apply(&mut direct, &x);
    let direct_time = clock.elapsed().as_secs_f64();
    let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for tol in [1e-2, 1e-6, 1e-10, 1e-13] {
        let mut h = Hierarchy::new(n, nb, tol).unwrap();
        h.build(&scene.disks()).unwrap();
        let mut tree = vec![0.0; x.len()];
        let clock = Instant::now();
        TreeInteraction {
            fourier: &fourier,
            frames: &frames,
            modes: &mut modes,
            tables: &mut tables,
            hierarchy: &mut h,
            evaluations: 0,
        }
        .apply(&mut tree, &x);
        let tree_time = clock.elapsed().as_secs_f64();
        let err = tree
            .iter()
            .zip(&direct)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
            / scale;
        println!(
            "tol {tol:e}: order {}, error {err:.2e}, tree {tree_time:.3} s, direct {direct_time:.3} s, \
             {} near disks a disk",
            h.order(),
            h.near_pairs / nb as u64
        );
        assert!(err <= tol.max(1e-14), "tol {tol:e}: {err:e}");
    }
}

/// The fluid velocity after a tree solve against the direct one's, at
/// points between, beside and far from the disks of a 300-disk box (and
/// inside some: the rigid motion).
#[test]
fn fluid_velocity_through_the_tree() {
    use janus::stokes::fluid_velocity;
    let scene = random(300, 8);
    let side = scene.x.iter().fold(0.0f64, |m, v| m.max(*v));
    let (tx, ty): (Vec<f64>, Vec<f64>) = (0..400)
        .map(|k| {
            let s = 1.6 * side * ((k as f64 * 0.618).fract() - 0.2);
            let t = 1.6 * side * ((k as f64 * 0.377).fract() - 0.2);
            (s, t)
        })
        .chain(
            scene
                .x
                .iter()
                .zip(&scene.y)
                .take(20)
                .map(|(x, y)| (x + 0.3, *y)),
        )
        .unzip();
    let field = |ws: &MobilityWorkspace| {
        let (mut ux, mut uy) = (vec![0.0; tx.len()], vec![0.0; tx.len()]);
        fluid_velocity(ws, &tx, &ty, None, &mut ux, &mut uy).unwrap();
        (ux, uy)
    };
    let mut direct = MobilityWorkspace::new(16, scene.len(), GmresParams::default()).unwrap();
    solve_in(&mut direct, &scene, None);
    let (dx, dy) = field(&direct);
    let scale = dx.iter().chain(&dy).fold(0.0f64, |m, v| m.max(v.abs()));
    for tol in [1e-2, 1e-6, 1e-10] {
        let mut ws =
            MobilityWorkspace::new_tree(16, scene.len(), GmresParams::default(), tol).unwrap();
        solve_in(&mut ws, &scene, None);
        let (ux, uy) = field(&ws);
        let err = ux
            .iter()
            .chain(&uy)
            .zip(dx.iter().chain(&dy))
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
            / scale;
        println!("tol {tol:e}: fluid velocity off by {err:.2e}");
        assert!(err <= tol, "tol {tol:e}: {err:e}");
    }
}

/// GMRES iterations of the tree solve do not grow with the number of
/// disks (random boxes at the default area fraction, GMRES and tree at
/// 1e-6; measured 12, 13, 12 at 60, 600, 2 000 disks, and 27, 32, 34, 33
/// at 60, 600, 2 000, 5 000 disks at 1e-13): no coarse space is needed.
#[test]
fn iterations_do_not_grow_with_the_box() {
    let gmres = GmresParams {
        tol: 1e-6,
        ..GmresParams::default()
    };
    let counts: Vec<usize> = [60, 600, 2000]
        .into_iter()
        .map(|nb| {
            let scene = random(nb, 3);
            let mut ws = MobilityWorkspace::new_tree(16, nb, gmres, 1e-6).unwrap();
            solve_in(&mut ws, &scene, Some(&taylor_green))
                .info
                .iterations
        })
        .collect();
    println!("iterations at 60, 600, 2000 disks: {counts:?}");
    let (lo, hi) = (counts.iter().min().unwrap(), counts.iter().max().unwrap());
    assert!(hi - lo <= 2 && *hi <= 20, "{counts:?}");
}

/// Copies of the relaxed 60-particle cluster on a square lattice
/// (`tiles x tiles`, 8 nm apart at the closest).
fn tiled(tiles: usize) -> Scene {
    let one = from_checkpoint("benches/data/relaxed_60.toml");
    let span = |v: &[f64]| {
        v.iter().fold(f64::MIN, |m, a| m.max(*a)) - v.iter().fold(f64::MAX, |m, a| m.min(*a))
    };
    let pitch = span(&one.x).max(span(&one.y)) + 2.0 * C + 8.0;
    let (mut x, mut y, mut theta, mut radius) = (vec![], vec![], vec![], vec![]);
    for a in 0..tiles {
        for b in 0..tiles {
            x.extend(one.x.iter().map(|v| v + a as f64 * pitch));
            y.extend(one.y.iter().map(|v| v + b as f64 * pitch));
            theta.extend(&one.theta);
            radius.extend(&one.radius);
        }
    }
    loaded(x, y, theta, radius)
}

/// GMRES iterations of the tree solve on tiled relaxed clusters do not grow
/// with the number of tiles (measured at 1, 4, 16, 36 tiles: 21 at 1e-6,
/// 52 at 1e-13 every time): the count is the cluster's, not `Nb`'s.
#[test]
fn iterations_on_tiled_clusters_do_not_grow() {
    let gmres = GmresParams {
        tol: 1e-6,
        ..GmresParams::default()
    };
    let counts: Vec<usize> = [1, 2, 4]
        .into_iter()
        .map(|tiles| {
            let scene = tiled(tiles);
            let mut ws = MobilityWorkspace::new_tree(16, scene.len(), gmres, 1e-6).unwrap();
            solve_in(&mut ws, &scene, Some(&taylor_green))
                .info
                .iterations
        })
        .collect();
    println!("iterations at 60, 240, 960 disks: {counts:?}");
    let (lo, hi) = (counts.iter().min().unwrap(), counts.iter().max().unwrap());
    assert!(hi - lo <= 2 && *hi <= 25, "{counts:?}");
}
