//! Time per mobility solve: 60 random disks of radius 1.25 (surface gaps at
//! least 0.5, the box of the default simulation's density), loads of no
//! symmetry, Taylor–Green background, `N = 16` and `32`.
//!
//! `cargo run --release --example bench_mobility [solves]`

use std::time::Instant;

use janus::config::random_box::random_box;
use janus::geometry::Disks;
use janus::solve::GmresParams;
use janus::stokes::{node_positions, solve_mobility, MobilityInput, MobilityWorkspace};

fn main() {
    let solves: usize = std::env::args().nth(1).map_or(5, |s| s.parse().unwrap());
    let nb = 60;
    let side = (nb as f64 * 16.0).sqrt();
    let conf = random_box(nb, side, side, 1.25, 0.5, 7).unwrap();
    let radius = vec![1.25; nb];
    let disks = Disks {
        x: &conf.x,
        y: &conf.y,
        theta: &conf.theta,
        radius: &radius,
    };
    let fx: Vec<f64> = (0..nb).map(|i| (1.0 + i as f64).sin()).collect();
    let fy: Vec<f64> = (0..nb).map(|i| (2.0 * i as f64).cos()).collect();
    let torque: Vec<f64> = (0..nb).map(|i| (0.5 + 3.0 * i as f64).sin()).collect();
    for n in [16, 32] {
        let (mut bx, mut by) = (vec![0.0; n * nb], vec![0.0; n * nb]);
        node_positions(&disks, n, &mut bx, &mut by).unwrap();
        for (u, v) in bx.iter_mut().zip(by.iter_mut()) {
            let (sx, cx) = (*u / 2.0).sin_cos();
            let (sy, cy) = (*v / 2.0).sin_cos();
            (*u, *v) = (-0.3 * cx * sy, 0.3 * sx * cy);
        }
        let input = MobilityInput {
            disks,
            mu: 1.0,
            fx: &fx,
            fy: &fy,
            torque: &torque,
            background: Some((&bx, &by)),
        };
        let mut ws = MobilityWorkspace::new(n, nb, GmresParams::default()).unwrap();
        let (mut vx, mut vy, mut om) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
        let mut info = solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
        let start = Instant::now();
        for _ in 0..solves {
            info = solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
        }
        let ms = start.elapsed().as_secs_f64() * 1e3 / solves as f64;
        println!(
            "N = {n:3}, Nb = {nb}: {ms:8.2} ms per solve, {} iterations, residual {:.1e}, v[0] = ({:.16e}, {:.16e}, {:.16e})",
            info.iterations, info.residual, vx[0], vy[0], om[0]
        );
    }
}
