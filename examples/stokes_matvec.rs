//! One application of the Stokes tree operator (`TreeInteraction`) on a
//! random box, for instruction counts of the tree path:
//!
//! ```sh
//! cargo build --release --example stokes_matvec
//! valgrind --tool=callgrind --toggle-collect='*TreeInteraction*apply*' \
//!     target/release/examples/stokes_matvec NB TOL [LEAF THETA [NEAR]]
//! ```
//!
//! With `SOLVE=1` in the environment it runs one whole tree mobility solve
//! instead (right-hand side, GMRES at 1e-6, velocities; collect
//! `'*solve_mobility*'`), with forces and torques on every disk.
//!
//! `NB` disks of radius 1.25 at the default scene's area fraction (seed 5),
//! `N = 16`, tree tolerance `TOL`; `LEAF`, `THETA` and `NEAR` override the
//! tree of `Opening::for_tolerance`. Prints the order, the near disks per
//! disk and of those the disks translated disk to disk.

use janus::config::random_box::random_box;
use janus::geometry::{Disks, Fourier};
use janus::solve::{GmresParams, LinOp};
use janus::stokes::complex::Complex;
use janus::stokes::exterior::horner_len;
use janus::stokes::frames::Frames;
use janus::stokes::hierarchy::{Hierarchy, Opening, TreeInteraction};
use janus::stokes::{solve_mobility, MobilityInput, MobilityWorkspace};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |k: usize| args.get(k).map(|a| a.parse::<f64>().expect("a number"));
    let (nb, tol) = (arg(0).unwrap_or(2000.0) as usize, arg(1).unwrap_or(1e-2));
    let mut opening = Opening::for_tolerance(tol);
    if let (Some(leaf), Some(theta)) = (arg(2), arg(3)) {
        opening = Opening {
            leaf: leaf as usize,
            theta,
            near: arg(4).unwrap_or(theta),
        };
    }
    let (n, radius) = (16, 1.25);
    let side = (nb as f64 * std::f64::consts::PI * radius * radius / 0.218).sqrt();
    let c = random_box(nb, side, side, radius, 0.5, 5).unwrap();
    let disks = Disks {
        x: &c.x,
        y: &c.y,
        theta: &c.theta,
        radius: &c.radius,
    };
    if std::env::var("SOLVE").is_ok_and(|v| v == "1") {
        let load = |k: f64| -> Vec<f64> { (0..nb).map(|i| (k * i as f64).sin()).collect() };
        let (fx, fy, torque) = (load(0.7), load(1.3), load(2.1));
        let gmres = GmresParams {
            tol: 1e-6,
            ..GmresParams::default()
        };
        let mut ws = MobilityWorkspace::new_tree(n, nb, gmres, tol).unwrap();
        let input = MobilityInput {
            disks,
            mu: 1.0,
            fx: &fx,
            fy: &fy,
            torque: &torque,
            background: None,
        };
        let (mut vx, mut vy, mut om) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
        let info = solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
        println!(
            "nb {nb} tol {tol:e}: solve in {} iterations, checksum {:e}",
            info.iterations,
            vx.iter()
                .chain(&vy)
                .chain(&om)
                .map(|v| v.abs())
                .sum::<f64>()
        );
        return;
    }
    let fourier = Fourier::new(n).unwrap();
    let mut frames = Frames::new(n, nb).unwrap();
    frames.set(&disks, &fourier);
    let x: Vec<f64> = (0..2 * n * nb)
        .map(|k| (0.37 * k as f64).sin() * (1.0 + (k % 7) as f64) / 8.0)
        .collect();
    let mut modes = vec![0.0; 2 * n * nb];
    let mut tables = vec![Complex::ZERO; nb * horner_len(n)];
    let mut h = Hierarchy::with_opening(n, nb, tol, opening).unwrap();
    h.build(&disks).unwrap();
    let mut out = vec![0.0; x.len()];
    TreeInteraction {
        fourier: &fourier,
        frames: &frames,
        modes: &mut modes,
        tables: &mut tables,
        hierarchy: &mut h,
        evaluations: 0,
    }
    .apply(&mut out, &x);
    let bytes = Hierarchy::footprint(n, nb, tol).unwrap().bytes as f64 / nb as f64;
    println!(
        "nb {nb} tol {tol:e} leaf {} theta {} near {}: order {}, {} near disks a disk ({} translated), \
         hierarchy {bytes:.0} bytes a disk, checksum {:e}",
        opening.leaf,
        opening.theta,
        opening.near,
        h.order(),
        h.near_pairs as f64 / nb as f64,
        h.translated_pairs as f64 / nb as f64,
        out.iter().map(|v| v.abs()).sum::<f64>()
    );
}
