//! The six-disk cluster (gaps >= 0.6): reciprocity, spectral convergence,
//! mesh-independent GMRES iterations, and the fluid velocity on the circles.

mod stokes_common;

use janus::solve::GmresParams;
use janus::stokes::{fluid_velocity, MobilityWorkspace};
use stokes_common::*;

#[test]
fn cluster_has_the_stated_gaps() {
    let g = cluster().min_gap();
    assert!((0.6..0.6 + 1e-4).contains(&g), "min gap {g}");
}

#[test]
fn grand_mobility_matrix_is_symmetric() {
    let base = cluster();
    println!("grand mobility of the six-disk cluster: max |M - M^T| / max |M|");
    for n in [16, 24, 32, 40, 48] {
        let asym = asymmetry(&base, n);
        println!("{n:>5} {asym:>12.2e}");
        // the defect is a discretisation error, O(rho^N) like the velocities'
        // (rho = 0.507 at gap 0.6; see the convergence test)
        match n {
            40 => assert!(asym <= 1e-10, "N = 40: {asym:e}"),
            48 => assert!(asym <= 1e-12, "N = 48: {asym:e}"),
            _ => {}
        }
    }
}

/// The same six disks spread to surface gaps >= 1 nm (centres scaled about
/// disk 0): the asymmetry, a discretisation error, is below 1e-10 at N = 32.
#[test]
fn grand_mobility_matrix_of_a_looser_cluster_is_symmetric_at_32_points() {
    let mut spread = cluster();
    let scale = 3.5 / 3.1; // the closest pairs move from gap 0.6 to gap >= 1.0
    for k in 0..spread.len() {
        spread.x[k] *= scale;
        spread.y[k] *= scale;
    }
    assert!(
        spread.min_gap() >= 1.0 - 1e-9,
        "min gap {}",
        spread.min_gap()
    );
    let asym = asymmetry(&spread, 32);
    println!("gaps >= 1.0 nm, N = 32: max |M - M^T| / max |M| = {asym:.2e}");
    assert!(asym <= 1e-10, "N = 32: {asym:e}");
}

/// `max |M - M^T| / max |M|` of the grand mobility matrix `M` (3 Nb x 3 Nb,
/// (F, T) -> (v, omega)) of `base` at `n` points per disk.
fn asymmetry(base: &Scene, n: usize) -> f64 {
    let nb = base.len();
    let mut ws = MobilityWorkspace::new(n, nb, GmresParams::default()).unwrap();
    // column q: the velocities under unit load q (force x, force y, torque of
    // disk q / 3), flattened like the loads
    let cols: Vec<Vec<f64>> = (0..3 * nb)
        .map(|q| {
            let mut s = base.clone();
            for l in [&mut s.fx, &mut s.fy, &mut s.torque] {
                l.fill(0.0);
            }
            [&mut s.fx, &mut s.fy, &mut s.torque][q % 3][q / 3] = 1.0;
            solve_in(&mut ws, &s, None).v.concat()
        })
        .collect();
    let scale = cols.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    let asym = cols
        .iter()
        .enumerate()
        .flat_map(|(q, col)| col.iter().enumerate().map(move |(p, &x)| (p, q, x)))
        .fold(0.0f64, |a, (p, q, x)| a.max((x - cols[p][q]).abs()));
    asym / scale
}

#[test]
fn velocities_converge_spectrally_and_iterations_stay_flat() {
    let scene = cluster();
    let reference = solve(&scene, 160, None);
    println!("six-disk cluster, gaps >= 0.6: error vs N = 160");
    println!("{:>5} {:>12} {:>6}", "N", "rel. error", "iters");
    let mut iters = Vec::new();
    for n in [8, 12, 16, 24, 32, 48, 64, 96, 128] {
        let m = solve(&scene, n, None);
        let e = rel_err(&m.v, &reference.v);
        println!("{n:>5} {e:>12.2e} {:>6}", m.info.iterations);
        iters.push((n, m.info.iterations));
        match n {
            16 => assert!(e <= 3e-4, "N = 16: {e:e}"),
            32 => assert!(e <= 1e-7, "N = 32: {e:e}"),
            _ => {}
        }
    }
    println!(
        "{:>5} {:>12} {:>6}",
        160, "reference", reference.info.iterations
    );
    let at = |n: usize| iters.iter().find(|p| p.0 == n).unwrap().1;
    assert!(at(128) <= at(16) + 3, "iterations {iters:?}");
}

#[test]
fn fluid_velocity_on_each_circle_is_the_rigid_motion() {
    let scene = cluster();
    // The trace on a circle of the other disks' fields has Fourier modes
    // decaying like rho^n, so its N-point interpolant is off by O(rho^(N/2))
    // between the nodes: 3.6e-10 at N = 64, 7e-15 at N = 96.
    for (n, tol) in [(64, 1e-9), (96, 1e-12)] {
        let shear = |_x: f64, y: f64| [0.2 * y, 0.0];
        for background in [None, Some(&shear as Flow)] {
            let mut ws = MobilityWorkspace::new(n, scene.len(), GmresParams::default()).unwrap();
            let m = solve_in(&mut ws, &scene, background);
            // off-node points just outside each circle, so the exterior sum is used
            let (mut tx, mut ty) = (Vec::new(), Vec::new());
            for i in 0..scene.len() {
                for q in 0..37 {
                    let a = 0.1 + 2.0 * std::f64::consts::PI * q as f64 / 37.0;
                    tx.push(scene.x[i] + C * (1.0 + 1e-13) * a.cos());
                    ty.push(scene.y[i] + C * (1.0 + 1e-13) * a.sin());
                }
            }
            let (bx, by): (Vec<f64>, Vec<f64>) = tx
                .iter()
                .zip(&ty)
                .map(|(&x, &y)| background.map_or([0.0; 2], |u| u(x, y)).into())
                .unzip();
            let (mut ux, mut uy) = (vec![0.0; tx.len()], vec![0.0; tx.len()]);
            let bg = background.map(|_| (&bx[..], &by[..]));
            fluid_velocity(&ws, &tx, &ty, bg, &mut ux, &mut uy).unwrap();
            let scale = m.v.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
            let mut worst: f64 = 0.0;
            for (p, (&x, &y)) in tx.iter().zip(&ty).enumerate() {
                let [vx, vy, om] = m.v[p / 37];
                let (dx, dy) = (x - scene.x[p / 37], y - scene.y[p / 37]);
                worst = worst
                    .max((ux[p] - (vx - om * dy)).abs())
                    .max((uy[p] - (vy + om * dx)).abs());
            }
            println!(
                "N = {n}: max |u - rigid| on the circles / max |v| = {:.2e}",
                worst / scale
            );
            assert!(worst <= tol * scale);
        }
    }
}
