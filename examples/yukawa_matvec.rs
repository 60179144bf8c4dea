//! The screened-Laplace tree (`yukawa::hierarchy`) on a random box, for
//! instruction counts of the hydrophobic stage through the tree:
//!
//! ```sh
//! cargo build --release --example yukawa_matvec
//! # one product (after the prepare)
//! valgrind --tool=callgrind --toggle-collect='*Hierarchy*apply*' \
//!     target/release/examples/yukawa_matvec NB TOL product
//! # one full solve (prepare, coarse space, GMRES) and the forces
//! valgrind --tool=callgrind --toggle-collect='*ScreenedLaplace*solve*' \
//!     --toggle-collect='*hydrophobic_forces*' \
//!     target/release/examples/yukawa_matvec NB TOL solve
//! ```
//!
//! `NB` disks of radius 1.25 at the default scene's area fraction (15 nm^2 a
//! disk, `bench_step`'s boxes, seed 5), `b = 1`, `rho = 5`, `N = 16`, tree
//! tolerance `TOL` and GMRES at `TOL` (the knob's 1e-2 gives both 1e-6).
//! Prints the order, the near evaluations, the far pairs and the iterations.

use janus::config::random_box::random_box;
use janus::geometry::{Disks, Fourier};
use janus::simulation::DEFAULT_SERIES_TOL;
use janus::solve::GmresParams;
use janus::yukawa::basis::{bessel_k_ratios, SourceDisk};
use janus::yukawa::hierarchy::Hierarchy;
use janus::yukawa::{hydrophobic_forces, ForceWorkspace, ScreenedLaplace, VALUES_PER_DISK};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |k: usize| args.get(k).map(|a| a.parse::<f64>().expect("a number"));
    let (nb, tol) = (arg(0).unwrap_or(2000.0) as usize, arg(1).unwrap_or(1e-6));
    let solve = args.get(2).map(String::as_str) == Some("solve");
    let (n, radius, rho) = (16, 1.25, 5.0);
    let side = (nb as f64 * 15.0).sqrt();
    let c = random_box(nb, side, side, radius, 0.5, 5).unwrap();
    let disks = Disks {
        x: &c.x,
        y: &c.y,
        theta: &c.theta,
        radius: &c.radius,
    };
    if solve {
        let gmres = GmresParams {
            tol,
            ..GmresParams::default()
        };
        let mut s = ScreenedLaplace::new_tree(n, nb, gmres, tol).unwrap();
        let info = s.solve(&disks, &vec![1.0; nb], rho).unwrap();
        let mut work = ForceWorkspace::new(n, nb, DEFAULT_SERIES_TOL).unwrap();
        let mut out = vec![0.0; VALUES_PER_DISK * nb];
        hydrophobic_forces(&s, 1.0, &mut work, &mut out).unwrap();
        let h = s.hierarchy().unwrap();
        println!(
            "nb {nb} tol {tol:e}: order {}, far pairs {:?}, {} iterations, \
             {} evaluations, force checksum {:e}",
            h.order(),
            h.far_pairs(),
            info.iterations,
            s.evaluations(),
            out.iter().map(|v| v.abs()).sum::<f64>()
        );
        return;
    }
    let h1 = n / 2 + 1;
    let sources: Vec<SourceDisk> = (0..nb)
        .map(|i| SourceDisk::new(c.x[i], c.y[i], c.theta[i], radius, rho))
        .collect();
    let mut qz = vec![0.0; nb * h1];
    for (s, q) in sources.iter().zip(qz.chunks_mut(h1)) {
        bessel_k_ratios(s.z, q);
    }
    let coeffs: Vec<f64> = (0..nb * n).map(|k| (0.37 * k as f64).sin()).collect();
    let fourier = Fourier::new(n).unwrap();
    let mut h = Hierarchy::new(n, nb, tol).unwrap();
    h.prepare(&disks, &sources, rho).unwrap();
    let mut out = vec![0.0; nb * n];
    let near = h.apply(&fourier, &sources, &qz, rho, &coeffs, &mut out);
    println!(
        "nb {nb} tol {tol:e}: order {}, far pairs {:?}, {} near evaluations a node, checksum {:e}",
        h.order(),
        h.far_pairs(),
        near as f64 / (nb * n) as f64,
        out.iter().map(|v| v.abs()).sum::<f64>()
    );
}
