//! The hydrophobic attraction solve against closed forms, finite differences of
//! the energy, invariants and convergence in N (issue 2).

mod common;

use common::*;
use janus::simulation::DEFAULT_SERIES_TOL;
use janus::solve::GmresParams;
use janus::special::{k0, k1};
use janus::yukawa::ScreenedLaplace;
use janus::{Error, Params};

/// Isolated disk: `F/gamma = [2 b^2 K1/K0 + K0/K1 + 1/z] / (2 b^2 + 1)` at `z = c/rho`
/// (DESIGN.md), and `u = a b K0(r/rho)/K0(z) + a K1(r/rho)/K1(z) cos alpha`.
#[test]
fn isolated_disk_matches_closed_form() {
    let p = Params::default();
    for (c, b) in [
        (1.25, 0.0),
        (1.25, 1.0),
        (1.25, 2.0),
        (0.8, 1.0),
        (3.0, 0.5),
    ] {
        let z = c / p.rho;
        let cfg = Config {
            x: vec![0.3],
            y: vec![-0.2],
            theta: vec![0.7],
            radius: vec![c],
            b: vec![b],
        };
        let h = hydrophobic(&cfg, 16, &p, tight());
        let exact =
            p.gamma * (2.0 * b * b * k1(z) / k0(z) + k0(z) / k1(z) + 1.0 / z) / (2.0 * b * b + 1.0);
        assert!(
            (h.energy - exact).abs() <= 1e-12 * exact,
            "b {b}: {} vs {exact}",
            h.energy
        );
        assert!(h.fx[0].abs() < 1e-13 && h.fy[0].abs() < 1e-13 && h.torque[0].abs() < 1e-13);

        let mut s = ScreenedLaplace::new(16, 1, tight()).unwrap();
        s.solve(&cfg.disks(), &cfg.b, p.rho).unwrap();
        let a = 1.0 / (std::f64::consts::PI * c * (2.0 * b * b + 1.0)).sqrt();
        for (r, alpha) in [
            (c, 0.4),
            (1.04 * c, 2.0),
            (1.6 * c, -1.0),
            (4.0 * c, 3.0),
            (32.0 * c, 1.0),
        ] {
            let phi = alpha + 0.7;
            let (tx, ty) = (0.3 + r * f64::cos(phi), -0.2 + r * f64::sin(phi));
            let mut u = [0.0];
            s.evaluate(&[tx], &[ty], &mut u, None).unwrap();
            let exact = a * b * k0(r / p.rho) / k0(z) + a * k1(r / p.rho) / k1(z) * alpha.cos();
            assert!(
                (u[0] - exact).abs() <= 1e-12 * exact.abs().max(1e-300),
                "r {r}: {} vs {exact}",
                u[0]
            );
        }
    }
}

/// `u` evaluated right up to the circles: at off-node boundary points of a
/// cluster it equals the boundary data `g` to the pointwise truncation error,
/// which decays like `q^{N/2}` with `q = 0.507` for the closest pairs (gap 0.6;
/// the images converge to points at that relative distance from the centres),
/// and just outside (1e-9 nm) it joins continuously.
#[test]
fn field_is_accurate_up_to_the_boundaries() {
    for n in [64, 96] {
        let worst = boundary_error(n);
        // Floor: round-off of the N/2-term ratio recurrences, ~N eps ~ 1e-14.
        let bound = 0.507f64.powi(n as i32 / 2).max(1e-13);
        println!("max |u - g| / a on the circles, N = {n}: {worst:.2e} (q^(N/2) = {bound:.2e})");
        assert!(worst < bound, "N = {n}: {worst:e}");
    }
}

fn boundary_error(n: usize) -> f64 {
    let p = Params::default();
    let cfg = six_cluster();
    let mut s = ScreenedLaplace::new(n, cfg.len(), tight()).unwrap();
    s.solve(&cfg.disks(), &cfg.b, p.rho).unwrap();
    let mut worst: f64 = 0.0;
    for i in 0..cfg.len() {
        let (c, b) = (cfg.radius[i], cfg.b[i]);
        let a = 1.0 / (std::f64::consts::PI * c * (2.0 * b * b + 1.0)).sqrt();
        for k in 0..97 {
            let alpha = 2.0 * std::f64::consts::PI * (k as f64 + 0.37) / 97.0;
            let phi = cfg.theta[i] + alpha;
            let mut u = [0.0; 2];
            let r = [c, c + 1e-9];
            let tx: Vec<f64> = r.iter().map(|r| cfg.x[i] + r * phi.cos()).collect();
            let ty: Vec<f64> = r.iter().map(|r| cfg.y[i] + r * phi.sin()).collect();
            s.evaluate(&tx, &ty, &mut u, None).unwrap();
            let g = a * (b + alpha.cos());
            worst = worst.max((u[0] - g).abs() / a);
            assert!((u[1] - u[0]).abs() < 1e-8 * a, "jump off the circle");
        }
    }
    worst
}

/// Fourth-order central difference of `f` at step `h`.
fn derivative(f: impl Fn(f64) -> f64, h: f64) -> f64 {
    (-f(2.0 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2.0 * h)) / (12.0 * h)
}

/// `F_i = -dF/da_i` and `T_i = -dF/dtheta_i`, 1e-7 relative at `n` points.
fn check_energy_gradient(cfg: &Config, n: usize) {
    let p = Params::default();
    let h0 = hydrophobic(cfg, n, &p, tight());
    let fscale = h0
        .fx
        .iter()
        .zip(&h0.fy)
        .map(|(a, b)| a.hypot(*b))
        .fold(0.0, f64::max);
    let tscale = h0.torque.iter().map(|t| t.abs()).fold(0.0, f64::max);
    let step = 1e-3;
    for i in 0..cfg.len() {
        let energy_x = |d: f64| {
            let mut c = cfg.clone();
            c.x[i] += d;
            hydrophobic(&c, n, &p, tight()).energy
        };
        let energy_y = |d: f64| {
            let mut c = cfg.clone();
            c.y[i] += d;
            hydrophobic(&c, n, &p, tight()).energy
        };
        let energy_t = |d: f64| {
            let mut c = cfg.clone();
            c.theta[i] += d;
            hydrophobic(&c, n, &p, tight()).energy
        };
        let (gx, gy, gt) = (
            derivative(energy_x, step),
            derivative(energy_y, step),
            derivative(energy_t, step),
        );
        let ef = (h0.fx[i] + gx).hypot(h0.fy[i] + gy) / fscale;
        let et = (h0.torque[i] + gt).abs() / tscale;
        assert!(
            ef < 1e-7,
            "particle {i}: force {:?} vs -grad {:?}: {ef:e}",
            (h0.fx[i], h0.fy[i]),
            (-gx, -gy)
        );
        assert!(
            et < 1e-7,
            "particle {i}: torque {} vs {}: {et:e}",
            h0.torque[i],
            -gt
        );
    }
}

#[test]
fn pair_forces_are_minus_energy_gradient() {
    for (gap, t0, t1, b) in [
        (0.5, 0.2, 2.9, 1.0),
        (1.0, 1.0, -0.5, 2.0),
        (1.5, -0.3, 0.4, 0.0),
        (2.5, 2.0, 1.0, 1.0),
    ] {
        check_energy_gradient(&pair(gap, t0, t1, b), 32);
    }
    // Radius and shift per particle: a small disk (c = 0.8, b = 2) at gap 0.7
    // from a large one (c = 1.6, b = 0.5). The large disk sees its neighbour at
    // c/d = 0.52, so N = 32 matches the gradient to 4e-7 only; N = 48 within 1e-7.
    let mut unequal = pair(0.7, 0.5, -2.0, 0.5);
    unequal.radius = vec![1.6, 0.8];
    unequal.b = vec![0.5, 2.0];
    unequal.x[1] = 1.6 + 0.8 + 0.7;
    check_energy_gradient(&unequal, 48);
}

#[test]
fn six_cluster_forces_are_minus_energy_gradient() {
    check_energy_gradient(&six_cluster(), 32);
}

/// The Parseval sums of the forces equal a trapezoid rule of the stress
/// tensor of the directly evaluated field (every disk's series at every
/// point): a fine rule, exact to round-off for these band-limited integrands.
#[test]
fn spectral_forces_equal_the_trapezoid_rule_of_the_direct_stress() {
    use janus::yukawa::stress::{bandwidths, stress_tensor};
    let p = Params::default();
    let unequal = Config {
        radius: vec![1.25, 0.7],
        x: vec![0.0, 2.05],
        ..pair(0.0, 0.3, 2.0, 1.0)
    };
    for (cfg, n) in [
        (six_cluster(), 16),
        (pair(0.05, 0.3, 2.0, 1.0), 32),
        (unequal, 16),
    ] {
        let mut solver = ScreenedLaplace::new(n, cfg.len(), tight()).unwrap();
        solver.solve(&cfg.disks(), &cfg.b, p.rho).unwrap();
        let h = hydrophobic(&cfg, n, &p, tight());
        let scale =
            h.fx.iter()
                .chain(&h.fy)
                .fold(0.0_f64, |m, v| m.max(v.abs()));
        let tscale = h.torque.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let mut energy = 0.0;
        let mut bands = vec![0; cfg.len()];
        bandwidths(&solver, DEFAULT_SERIES_TOL, &mut bands).unwrap();
        for (i, band) in bands.iter().enumerate() {
            let m = 4 * (band + n);
            let c = cfg.radius[i];
            let ds = 2.0 * std::f64::consts::PI * c / m as f64;
            let (mut fx, mut fy, mut t) = (0.0, 0.0, 0.0);
            for k in 0..m {
                let psi = 2.0 * std::f64::consts::PI * k as f64 / m as f64;
                let (f, _, [nx, ny]) = solver.boundary_field(i, psi);
                let s = stress_tensor(f.u, f.gx, f.gy, p.gamma, p.rho);
                let (tx, ty) = (s[0][0] * nx + s[0][1] * ny, s[1][0] * nx + s[1][1] * ny);
                fx += tx * ds;
                fy += ty * ds;
                t += c * (-ny * tx + nx * ty) * ds;
                energy -= p.gamma * p.rho * f.u * (f.gx * nx + f.gy * ny) * ds;
            }
            assert!(
                (fx - h.fx[i]).abs() < 1e-12 * scale,
                "{i}: fx {fx} vs {}",
                h.fx[i]
            );
            assert!(
                (fy - h.fy[i]).abs() < 1e-12 * scale,
                "{i}: fy {fy} vs {}",
                h.fy[i]
            );
            assert!(
                (t - h.torque[i]).abs() < 1e-12 * tscale,
                "{i}: torque {t} vs {}",
                h.torque[i]
            );
        }
        assert!(
            (energy - h.energy).abs() < 1e-13 * h.energy,
            "{energy} vs {}",
            h.energy
        );
    }
}

#[test]
fn forces_and_torques_balance() {
    let p = Params::default();
    for cfg in [six_cluster(), pair(0.05, 0.3, 2.0, 1.0)] {
        let h = hydrophobic(&cfg, 32, &p, tight());
        let fscale =
            h.fx.iter()
                .zip(&h.fy)
                .map(|(a, b)| a.hypot(*b))
                .fold(0.0, f64::max);
        let (sx, sy): (f64, f64) = (h.fx.iter().sum(), h.fy.iter().sum());
        assert!(
            sx.hypot(sy) < 1e-12 * fscale,
            "sum F = {sx:e}, {sy:e} (scale {fscale})"
        );
        let moment: f64 = (0..cfg.len())
            .map(|i| h.torque[i] + cfg.x[i] * h.fy[i] - cfg.y[i] * h.fx[i])
            .sum();
        let mscale: f64 = (0..cfg.len())
            .map(|i| h.torque[i].abs() + cfg.x[i].hypot(cfg.y[i]) * h.fx[i].hypot(h.fy[i]))
            .fold(0.0, f64::max);
        assert!(
            moment.abs() < 1e-12 * mscale,
            "sum of moments {moment:e} (scale {mscale})"
        );
    }
}

#[test]
fn translation_rotation_permutation_equivariance() {
    let p = Params::default();
    let cfg = six_cluster();
    let n = 16;
    let h = hydrophobic(&cfg, n, &p, tight());
    let fscale =
        h.fx.iter()
            .zip(&h.fy)
            .map(|(a, b)| a.hypot(*b))
            .fold(0.0, f64::max);
    let tol = 1e-12;

    let mut moved = cfg.clone();
    moved.x.iter_mut().for_each(|x| *x += 7.3);
    moved.y.iter_mut().for_each(|y| *y -= 2.1);
    let hm = hydrophobic(&moved, n, &p, tight());
    assert!(max_rel_diff(&hm, &h) < tol);
    assert!((hm.energy - h.energy).abs() < tol * h.energy);

    let phi: f64 = 0.83;
    let (s, c) = phi.sin_cos();
    let mut rot = cfg.clone();
    for i in 0..cfg.len() {
        rot.x[i] = c * cfg.x[i] - s * cfg.y[i];
        rot.y[i] = s * cfg.x[i] + c * cfg.y[i];
        rot.theta[i] += phi;
    }
    let hr = hydrophobic(&rot, n, &p, tight());
    for i in 0..cfg.len() {
        let (ex, ey) = (c * h.fx[i] - s * h.fy[i], s * h.fx[i] + c * h.fy[i]);
        assert!((hr.fx[i] - ex).hypot(hr.fy[i] - ey) < tol * fscale);
        assert!((hr.torque[i] - h.torque[i]).abs() < tol * fscale);
    }
    assert!((hr.energy - h.energy).abs() < tol * h.energy);

    let perm = [3, 0, 5, 1, 4, 2];
    let pick = |v: &Vec<f64>| perm.iter().map(|&k| v[k]).collect::<Vec<_>>();
    let pc = Config {
        x: pick(&cfg.x),
        y: pick(&cfg.y),
        theta: pick(&cfg.theta),
        radius: pick(&cfg.radius),
        b: pick(&cfg.b),
    };
    let hp = hydrophobic(&pc, n, &p, tight());
    for (k, &i) in perm.iter().enumerate() {
        assert!((hp.fx[k] - h.fx[i]).hypot(hp.fy[k] - h.fy[i]) < tol * fscale);
        assert!((hp.torque[k] - h.torque[i]).abs() < tol * fscale);
    }
}

/// Convergence in N for the six-particle cluster (README table): forces and
/// torques within 3e-4 of the converged values at N = 16, 1e-7 at N = 32.
#[test]
fn six_cluster_converges_spectrally() {
    let p = Params::default();
    let cfg = six_cluster();
    let reference = hydrophobic(&cfg, 160, &p, tight());
    println!("N  rel. error (forces, torques)  energy error  GMRES iterations");
    let mut errors = Vec::new();
    for n in [8, 12, 16, 24, 32, 48, 64, 96, 128] {
        let h = hydrophobic(&cfg, n, &p, tight());
        let e = max_rel_diff(&h, &reference);
        println!(
            "{n:4} {e:10.2e} {:10.2e} {}",
            (h.energy - reference.energy).abs() / reference.energy,
            h.iterations
        );
        errors.push((n, e, h.iterations));
    }
    let at = |n: usize| errors.iter().find(|e| e.0 == n).unwrap().1;
    assert!(at(16) <= 3e-4, "N = 16: {:e}", at(16));
    assert!(at(32) <= 1e-7, "N = 32: {:e}", at(32));
    let iters: Vec<usize> = errors.iter().map(|e| e.2).collect();
    assert!(
        iters.iter().max().unwrap() - iters.iter().min().unwrap() <= 3,
        "iterations {iters:?}"
    );
}

/// Near contact (gap 0.05 nm): errors fall geometrically with N; README states
/// the N reaching 1e-6.
#[test]
fn near_contact_pair_converges() {
    let p = Params::default();
    let cfg = pair(0.05, 0.4, 2.8, 1.0);
    let reference = hydrophobic(&cfg, 256, &p, tight());
    println!("gap 0.05 nm: N  rel. error");
    let mut prev = f64::INFINITY;
    let mut first_1e6 = None;
    for n in [16, 32, 48, 64, 80, 96, 128] {
        let e = max_rel_diff(&hydrophobic(&cfg, n, &p, tight()), &reference);
        println!("{n:4} {e:10.2e}");
        assert!(e < prev || e < 1e-12, "N = {n}: {e:e} after {prev:e}");
        if e < 1e-6 && first_1e6.is_none() {
            first_1e6 = Some(n);
        }
        prev = e;
    }
    assert!(first_1e6.is_some(), "1e-6 not reached by N = 128");
    println!("N for 1e-6: {}", first_1e6.unwrap());
}

/// Large screening length rho/c = 100: converges, with GMRES iterations bounded
/// and flat in N.
#[test]
fn large_screening_length_converges() {
    let p = Params {
        rho: 125.0,
        ..Params::default()
    };
    let cfg = six_cluster();
    let reference = hydrophobic(&cfg, 96, &p, tight());
    let mut iters = Vec::new();
    for n in [16, 32, 64] {
        let h = hydrophobic(&cfg, n, &p, tight());
        iters.push(h.iterations);
        println!(
            "rho/c = 100, N = {n}: error {:e}, iterations {}",
            max_rel_diff(&h, &reference),
            h.iterations
        );
        if n == 32 {
            assert!(max_rel_diff(&h, &reference) < 1e-6);
        }
    }
    assert!(iters.iter().all(|&k| k <= 40), "{iters:?}");
    assert!(
        iters.iter().max().unwrap() - iters.iter().min().unwrap() <= 3,
        "{iters:?}"
    );
}

/// GMRES iterations stay flat as the number of disks grows (random clusters at
/// one density), for the paper's rho and for rho/c = 100: the exact block
/// inverse and the coarse space of modes 0, 1 (module doc of `yukawa::solve`).
#[test]
fn iterations_stay_flat_as_the_cluster_grows() {
    for rho in [5.0, 125.0] {
        let mut iters = Vec::new();
        for nb in [6, 20, 60, 120] {
            let side = (nb as f64 * 16.0).sqrt();
            let c = janus::config::random_box::random_box(nb, side, side, 1.25, 0.5, 7).unwrap();
            let cfg = Config {
                x: c.x,
                y: c.y,
                theta: c.theta,
                radius: c.radius,
                b: vec![1.0; nb],
            };
            let mut s = ScreenedLaplace::new(16, nb, tight()).unwrap();
            iters.push(s.solve(&cfg.disks(), &cfg.b, rho).unwrap().iterations);
        }
        println!("rho = {rho}: iterations for 6, 20, 60, 120 disks: {iters:?}");
        assert!(
            iters.iter().max().unwrap() - iters.iter().min().unwrap() <= 4,
            "{iters:?}"
        );
    }
}

#[test]
fn gmres_non_convergence_is_an_error() {
    let cfg = six_cluster();
    let mut s = ScreenedLaplace::new(
        16,
        6,
        GmresParams {
            tol: 1e-14,
            restart: 2,
            max_iters: 3,
        },
    )
    .unwrap();
    match s.solve(&cfg.disks(), &cfg.b, 5.0) {
        Err(Error::NoConvergence {
            iterations,
            residual,
        }) => {
            assert!(iterations <= 3 && residual > 1e-14);
        }
        other => panic!("expected NoConvergence, got {other:?}"),
    }
}

#[test]
fn bad_input_is_rejected() {
    for n in [0, 6, 7, 15] {
        assert_eq!(
            ScreenedLaplace::new(n, 2, tight()).unwrap_err(),
            Error::BadPointCount { n }
        );
    }
    // Too large to allocate: an error, not an abort (2^20 disks: 8 PB
    // reserved and refused; 2^40: the size overflows).
    assert!(matches!(
        ScreenedLaplace::new(1024, 1 << 20, tight()),
        Err(Error::OutOfMemory { bytes: Some(_) })
    ));
    assert_eq!(
        ScreenedLaplace::new(1024, 1 << 40, tight()).unwrap_err(),
        Error::OutOfMemory { bytes: None }
    );
    let mut s = ScreenedLaplace::new(16, 2, tight()).unwrap();
    let mut u0 = [0.0];
    assert!(
        s.evaluate(&[10.0], &[3.0], &mut u0, None).is_err(),
        "no solution yet"
    );
    let good = pair(0.5, 0.0, 1.0, 1.0);
    s.solve(&good.disks(), &good.b, 5.0).unwrap();
    let before = s.field_at(10.0, 3.0);
    let mut bad = good.clone();
    bad.x[1] = 2.4;
    assert_eq!(
        s.solve(&bad.disks(), &bad.b, 5.0),
        Err(Error::Overlap { i: 0, j: 1 })
    );
    let mut bad = good.clone();
    bad.y[0] = f64::NAN;
    assert!(matches!(
        s.solve(&bad.disks(), &bad.b, 5.0),
        Err(Error::NonFinite {
            what: "y",
            index: 0
        })
    ));
    let mut bad = good.clone();
    bad.theta[1] = f64::INFINITY;
    assert!(matches!(
        s.solve(&bad.disks(), &bad.b, 5.0),
        Err(Error::NonFinite {
            what: "theta",
            index: 1
        })
    ));
    let mut bad = good.clone();
    bad.radius[0] = 0.0;
    assert!(matches!(
        s.solve(&bad.disks(), &bad.b, 5.0),
        Err(Error::NonPositive {
            what: "radius",
            index: 0
        })
    ));
    for rho in [0.0, -2.0] {
        assert!(matches!(
            s.solve(&good.disks(), &good.b, rho),
            Err(Error::NonPositive { what: "rho", .. })
        ));
    }
    assert!(matches!(
        s.solve(&good.disks(), &[1.0], 5.0),
        Err(Error::LengthMismatch { .. })
    ));
    // Validation failures happen before anything is written: the solution stands.
    assert_eq!(s.field_at(10.0, 3.0), before);
    let mut u = [0.0];
    assert!(s.evaluate(&[0.1], &[0.0], &mut u, None).is_err());
    assert_eq!(u[0], 0.0);
}

/// A small disk almost touching a large one puts the large disk's circle
/// within the small one's convergence radius ratio ~1: more modes than the
/// force stage keeps, reported as an error rather than a silent truncation;
/// so are an unsolved workspace, a bad point count and mismatched sizes.
#[test]
fn too_many_force_modes_and_bad_workspaces_are_errors() {
    use janus::yukawa::{hydrophobic_forces, ForceWorkspace, VALUES_PER_DISK};
    let cfg = Config {
        radius: vec![1.25, 0.05],
        x: vec![0.0, 1.3001],
        ..pair(0.0, 0.3, 2.0, 1.0)
    };
    let p = Params::default();
    let mut solver = ScreenedLaplace::new(16, 2, tight()).unwrap();
    solver.solve(&cfg.disks(), &cfg.b, p.rho).unwrap();
    let mut work = ForceWorkspace::new(16, 2, DEFAULT_SERIES_TOL).unwrap();
    let mut out = vec![0.0; 2 * VALUES_PER_DISK];
    let err = hydrophobic_forces(&solver, p.gamma, &mut work, &mut out).unwrap_err();
    assert!(matches!(err, Error::InvalidParameter { .. }), "{err:?}");
    let unsolved = ScreenedLaplace::new(16, 2, tight()).unwrap();
    assert!(matches!(
        hydrophobic_forces(&unsolved, p.gamma, &mut work, &mut out),
        Err(Error::InvalidParameter { .. })
    ));
    assert!(matches!(
        ForceWorkspace::new(7, 2, DEFAULT_SERIES_TOL),
        Err(Error::BadPointCount { n: 7 })
    ));
    let mut small = ForceWorkspace::new(16, 3, DEFAULT_SERIES_TOL).unwrap();
    assert!(matches!(
        hydrophobic_forces(&solver, p.gamma, &mut small, &mut out),
        Err(Error::LengthMismatch { .. })
    ));
}
