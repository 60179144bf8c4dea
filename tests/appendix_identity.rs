//! The appendix identity of the paper (eq. normal_deriv), used there to avoid
//! the hypersingular normal derivative of the double layer:
//!
//! `du/dnu = -(1/rho^2) t . S[sigma t] + d/ds S[d sigma/ds]`  on the circles,
//!
//! with `u = D[sigma]`. Our solver differentiates the Fourier–Bessel series
//! directly; here the identity, evaluated with the single layer of the solved
//! densities, must give the same normal derivative (to round-off: both sides
//! are exact for the trigonometric densities) and so the same free energy
//! (eq. free_energy2). `Simulation::boundary_normal_derivative` (at the
//! nodes) and `Simulation::screened_laplace_density` are checked here too.

mod common;

use std::f64::consts::PI;

use common::*;
use janus::flow::Flow;
use janus::geometry::fourier::{eval_real, eval_real_derivative};
use janus::simulation::DEFAULT_SERIES_TOL;
use janus::simulation::{Effects, Options, Particles, Simulation};
use janus::yukawa::layer::multipliers;
use janus::yukawa::potential::{layer_potential, Layer};
use janus::yukawa::stress::bandwidths;
use janus::yukawa::{hydrophobic_forces, ForceWorkspace, ScreenedLaplace, VALUES_PER_DISK};
use janus::Params;

/// The normal derivative on every circle at `m` angles, by the identity and
/// directly, and the energy `-gamma rho sum int u du/dnu` by both.
fn compare(cfg: &Config, n: usize) {
    let p = Params::default();
    let rho = p.rho;
    let mut solver = ScreenedLaplace::new(n, cfg.len(), tight()).unwrap();
    solver.solve(&cfg.disks(), &cfg.b, rho).unwrap();
    let nb = cfg.len();
    let h1 = n / 2 + 1;
    // The simulation's normal derivative and density at the nodes, checked
    // below against the identity and against sigma = w / lambda.
    let mut sim = Simulation::new(
        p,
        Options {
            points: n,
            gmres: tight(),
            effects: Effects {
                hydrophobic: true,
                repulsion: false,
                hydrodynamics: false,
            },
            ..Options::default()
        },
        Flow::None,
        Particles {
            x: &cfg.x,
            y: &cfg.y,
            theta: &cfg.theta,
            b: &cfg.b,
            radius: &cfg.radius,
        },
    )
    .unwrap();
    let (mut sim_dudn, mut sim_sigma) = (vec![0.0; nb * n], vec![0.0; nb * n]);
    sim.boundary_normal_derivative(&mut sim_dudn).unwrap();
    sim.screened_laplace_density(&mut sim_sigma).unwrap();
    let mut worst_sigma: f64 = 0.0;

    // Densities sigma_j = w_j / lambda, sampled on 4N nodes so that sigma t is
    // represented exactly.
    let fine = 4 * n;
    let (mut sig_tx, mut sig_ty, mut dsig) = (
        vec![0.0; nb * fine],
        vec![0.0; nb * fine],
        vec![0.0; nb * fine],
    );
    for j in 0..nb {
        let (mut lambda, mut mu, mut scratch) =
            (vec![0.0; h1], vec![0.0; h1], vec![0.0; 2 * h1 + 2]);
        multipliers(cfg.radius[j], rho, &mut lambda, &mut mu, &mut scratch);
        let mut sigma = solver.coefficients(j).to_vec();
        sigma[0] /= lambda[0];
        for k in 1..n / 2 {
            sigma[2 * k - 1] /= lambda[k];
            sigma[2 * k] /= lambda[k];
        }
        sigma[n - 1] /= lambda[n / 2];
        for k in 0..n {
            let at_node = eval_real(&sigma, 2.0 * PI * k as f64 / n as f64);
            worst_sigma = worst_sigma.max((sim_sigma[j * n + k] - at_node).abs());
        }
        for k in 0..fine {
            let psi = 2.0 * PI * k as f64 / fine as f64;
            let a = cfg.theta[j] + psi;
            let s = eval_real(&sigma, psi);
            sig_tx[j * fine + k] = -s * a.sin();
            sig_ty[j * fine + k] = s * a.cos();
            dsig[j * fine + k] = eval_real_derivative(&sigma, psi) / cfg.radius[j];
        }
    }

    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    let (mut e_direct, mut e_identity) = (0.0, 0.0);
    let mut bands = vec![0; nb];
    bandwidths(&solver, DEFAULT_SERIES_TOL, &mut bands).unwrap();
    for (i, band) in bands.iter().enumerate() {
        // a multiple of N, so that the nodes are among the angles
        let m = (2 * (band + n / 2) + 2).div_ceil(n) * n;
        let (mut tx, mut ty, mut direct, mut u) =
            (vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        let mut normals = vec![[0.0; 2]; m];
        for k in 0..m {
            let (f, p, nu) = solver.boundary_field(i, 2.0 * PI * k as f64 / m as f64);
            (tx[k], ty[k]) = (p[0], p[1]);
            direct[k] = f.gx * nu[0] + f.gy * nu[1];
            u[k] = f.u;
            normals[k] = nu;
        }
        let (mut sx, mut sy, mut sd) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        let (mut gdx, mut gdy) = (vec![0.0; m], vec![0.0; m]);
        let single = |density: &[f64], out: &mut [f64], grad: Option<(&mut [f64], &mut [f64])>| {
            layer_potential(
                Layer::Single,
                &cfg.disks(),
                rho,
                fine,
                density,
                &tx,
                &ty,
                out,
                grad,
            )
            .unwrap()
        };
        single(&sig_tx, &mut sx, None);
        single(&sig_ty, &mut sy, None);
        single(&dsig, &mut sd, Some((&mut gdx, &mut gdy)));
        let ds = 2.0 * PI * cfg.radius[i] / m as f64;
        for k in 0..m {
            let [nx, ny] = normals[k];
            let (tnx, tny) = (-ny, nx);
            let identity =
                -(tnx * sx[k] + tny * sy[k]) / (rho * rho) + (tnx * gdx[k] + tny * gdy[k]);
            worst = worst.max((identity - direct[k]).abs());
            if k % (m / n) == 0 {
                let node = sim_dudn[i * n + k / (m / n)];
                worst = worst.max((identity - node).abs());
            }
            scale = scale.max(direct[k].abs());
            e_direct -= p.gamma * rho * u[k] * direct[k] * ds;
            e_identity -= p.gamma * rho * u[k] * identity * ds;
        }
    }
    let mut out = vec![0.0; VALUES_PER_DISK * nb];
    let mut work = ForceWorkspace::new(n, nb, DEFAULT_SERIES_TOL).unwrap();
    hydrophobic_forces(&solver, p.gamma, &mut work, &mut out).unwrap();
    let reported: f64 = out.iter().skip(3).step_by(VALUES_PER_DISK).sum();
    println!("N = {n}: max |identity - direct| / max |du/dnu| = {:e}; energies {e_direct} {e_identity} {reported}", worst / scale);
    assert!(
        worst <= 1e-12 * scale,
        "identity off by {:e}",
        worst / scale
    );
    assert!((e_identity - e_direct).abs() <= 1e-12 * e_direct);
    // the same arithmetic on the same coefficients, up to the node angles'
    // round-off (the density's modes are O(1), its values O(1/lambda))
    assert!(worst_sigma <= 1e-13, "density off by {worst_sigma:e}");
    assert!((reported - e_direct).abs() <= 1e-13 * e_direct);
}

#[test]
fn identity_holds_on_a_cluster() {
    compare(&six_cluster(), 32);
}

#[test]
fn identity_holds_near_contact() {
    compare(&pair(0.05, 0.4, 2.8, 2.0), 16);
}
