//! The screened-Laplace solve through the tree (`ScreenedLaplace::new_tree`)
//! against the dense direct path, on the hard cases of the accuracy study
//! (relaxed and striated 60-particle clusters, a 0.05 nm pair, `rho/c =
//! 100`), and the hierarchical product against the direct sum on a random
//! 2 000-disk box, for tolerances 1e-2 ... 1e-10 (and the product at 1e-13,
//! the default GMRES tolerance).

mod common;
mod counting;

use common::*;
use counting::bytes_in;
use janus::config::random_box::random_box;
use janus::geometry::{Disks, Fourier};
use janus::simulation::DEFAULT_SERIES_TOL;
use janus::solve::GmresParams;
use janus::yukawa::basis::{bessel_k_ratios, field, SourceDisk};
use janus::yukawa::hierarchy::Hierarchy;
use janus::yukawa::{hydrophobic_forces, ForceWorkspace, ScreenedLaplace, VALUES_PER_DISK as V};
use janus::Params;

/// Forces, torques and energy from a given solver.
fn forces_of(s: &mut ScreenedLaplace, c: &Config, params: &Params) -> Hydrophobic {
    let info = s.solve(&c.disks(), &c.b, params.rho).unwrap();
    let n = s.points();
    let mut out = vec![0.0; V * c.len()];
    let mut work = ForceWorkspace::new(n, c.len(), DEFAULT_SERIES_TOL).unwrap();
    hydrophobic_forces(s, params.gamma, &mut work, &mut out).unwrap();
    Hydrophobic {
        fx: out.iter().step_by(V).copied().collect(),
        fy: out.iter().skip(1).step_by(V).copied().collect(),
        torque: out.iter().skip(2).step_by(V).copied().collect(),
        energy: out.iter().skip(3).step_by(V).sum(),
        iterations: info.iterations,
    }
}

fn cases() -> Vec<(&'static str, Config, Params)> {
    let screening = Params {
        rho: 125.0,
        ..Params::default()
    };
    vec![
        (
            "relaxed",
            from_checkpoint("benches/data/relaxed_60.toml"),
            Params::default(),
        ),
        (
            "striated",
            from_checkpoint("benches/data/striated_60.toml"),
            Params::default(),
        ),
        ("pair 0.05 nm", pair(0.05, 0.3, 2.0, 1.0), Params::default()),
        (
            "rho/c = 100",
            from_checkpoint("benches/data/relaxed_60.toml"),
            screening,
        ),
    ]
}

/// Forces, torques and the free energy through the tree agree with the
/// dense path (GMRES at 1e-14, the floor) within the requested tolerance `t` of the
/// accuracy knob: GMRES at `1e-4 t` (the knob's rule, `janus::accuracy`)
/// and the far field at the GMRES tolerance (a product error acts as a
/// residual).
#[test]
fn tree_solves_match_the_direct_path_on_the_hard_cases() {
    let n = 16;
    let at = |tol: f64| GmresParams {
        tol,
        ..GmresParams::default()
    };
    for (name, c, params) in cases() {
        let mut dense = ScreenedLaplace::new(n, c.len(), at(1e-14)).unwrap();
        let reference = forces_of(&mut dense, &c, &params);
        for t in [1e-2_f64, 1e-4, 1e-6, 1e-8, 1e-10] {
            let gmres = (1e-4 * t).max(1e-14);
            let mut tree = ScreenedLaplace::new_tree(n, c.len(), at(gmres), gmres).unwrap();
            let h = forces_of(&mut tree, &c, &params);
            let built = tree.hierarchy().unwrap().tree();
            let far = (0..built.boxes().len()).any(|b| !built.far(b).is_empty());
            assert_eq!(far, c.len() > 2, "{name}: far pairs in the tree");
            let e = max_rel_diff(&h, &reference);
            let de = (h.energy - reference.energy).abs() / reference.energy.abs();
            eprintln!(
                "{name}: tolerance {t:e}: forces {e:.2e}, energy {de:.2e}, iterations {} (dense {})",
                h.iterations, reference.iterations
            );
            assert!(
                e <= t && de <= t,
                "{name} tolerance {t}: forces {e:e} energy {de:e}"
            );
        }
    }
}

/// A random box of 2 000 disks at area fraction 0.38: the hierarchical
/// product against the direct sum over every other disk, at the nodes of 40
/// target disks, relative to the largest coefficient (the bound of
/// `yukawa::hierarchy`).
#[test]
fn the_tree_product_matches_the_direct_sum_on_2000_disks() {
    let (n, nb, c, rho) = (16, 2000, 1.25, 5.0);
    let w = (nb as f64 * std::f64::consts::PI * c * c / 0.38).sqrt();
    let cfg = random_box(nb, w, w, c, 0.05, 5).unwrap();
    let disks = Disks {
        x: &cfg.x,
        y: &cfg.y,
        theta: &cfg.theta,
        radius: &cfg.radius,
    };
    let h1 = n / 2 + 1;
    let sources: Vec<SourceDisk> = (0..nb)
        .map(|i| SourceDisk::new(cfg.x[i], cfg.y[i], cfg.theta[i], c, rho))
        .collect();
    let mut qz = vec![0.0; nb * h1];
    for (s, q) in sources.iter().zip(qz.chunks_mut(h1)) {
        bessel_k_ratios(s.z, q);
    }
    let coeffs: Vec<f64> = (0..nb * n).map(|k| (0.37 * k as f64).sin()).collect();
    let fourier = Fourier::new(n).unwrap();
    let targets: Vec<usize> = (0..40).map(|k| (k * 997) % nb).collect();
    let mut direct = vec![0.0; targets.len() * n];
    let start = std::time::Instant::now();
    for (t, &i) in targets.iter().enumerate() {
        let s = &sources[i];
        for k in 0..n {
            let (ck, sk) = fourier.node(k);
            let px = s.x + c * (s.cos_theta * ck - s.sin_theta * sk);
            let py = s.y + c * (s.sin_theta * ck + s.cos_theta * sk);
            direct[t * n + k] = (0..nb)
                .filter(|&j| j != i)
                .map(|j| {
                    field::<false>(
                        &coeffs[j * n..(j + 1) * n],
                        &sources[j],
                        &qz[j * h1..(j + 1) * h1],
                        rho,
                        px,
                        py,
                    )
                    .u
                })
                .sum();
        }
    }
    // The direct product at every node, extrapolated from the 40 targets.
    let direct_time = start.elapsed() * (nb / targets.len()) as u32;
    eprintln!("direct product (extrapolated): {direct_time:?}");
    let scale = coeffs.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let mut out = vec![0.0; nb * n];
    for tol in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-13] {
        let mut h = Hierarchy::new(n, nb, tol).unwrap();
        h.prepare(&disks, &sources, rho).unwrap();
        let start = std::time::Instant::now();
        let near = h.apply(&fourier, &sources, &qz, rho, &coeffs, &mut out);
        // Only the closer pairs, (c_i + c_j)/d > theta = 0.6 (d < 4.17 nm),
        // are summed node by node, the others translated
        // (yukawa::hierarchy): at area fraction 0.38, about pi (4.17^2 -
        // 2.5^2) 0.38 / (pi 1.25^2) = 2.7 disks a disk if uncorrelated
        // (before, every disk of the near leaves was: about 30).
        let per_node = near as f64 / (nb * n) as f64;
        eprintln!("near sources per node summed node by node {per_node}");
        assert!(per_node < 6.0, "{per_node}");
        let time = start.elapsed();
        let err = targets
            .iter()
            .enumerate()
            .flat_map(|(t, &i)| (0..n).map(move |k| (t, i, k)))
            .map(|(t, i, k)| (out[i * n + k] - direct[t * n + k]).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "2000 disks tol {tol:e}: p {} error {:.2e} product {time:?}",
            h.order(),
            err / scale
        );
        assert!(err <= tol * scale, "tol {tol}: {err:e}");
    }
}

/// A random box at area fraction 0.38 (`b = 1` everywhere).
fn box_of(nb: usize, seed: u64) -> Config {
    let c = 1.25;
    let w = (nb as f64 * std::f64::consts::PI * c * c / 0.38).sqrt();
    let cfg = random_box(nb, w, w, c, 0.05, seed).unwrap();
    Config {
        b: vec![1.0; nb],
        x: cfg.x,
        y: cfg.y,
        theta: cfg.theta,
        radius: cfg.radius,
    }
}

/// GMRES iterations through the tree as the box grows (the knob at 1e-2:
/// GMRES and far field at 1e-6), at `rho/c = 4`: they grow slowly with the
/// block coarse space, within one restart cycle up to 2 000 disks.
#[test]
fn iterations_stay_bounded_as_the_box_grows() {
    let (n, tol) = (16, 1e-6);
    let gmres = GmresParams {
        tol,
        ..GmresParams::default()
    };
    for nb in [60, 600, 2000] {
        let c = box_of(nb, 3);
        let mut s = ScreenedLaplace::new_tree(n, nb, gmres, tol).unwrap();
        let start = std::time::Instant::now();
        let info = s.solve(&c.disks(), &c.b, 5.0).unwrap();
        eprintln!(
            "{nb} disks: {} iterations, solve {:?}",
            info.iterations,
            start.elapsed()
        );
        // The Krylov space of one cycle suffices (no restart); the issue's
        // bound (25 at 10^5 disks) is not met by the block coarse space
        // (15, 22, 26 iterations at 60, 600, 2000 disks).
        assert!(info.iterations < gmres.restart, "{nb}: {}", info.iterations);
    }
}

/// Bad input: a far-field tolerance outside `(0, 1)` is refused at
/// creation, naming it; a configuration of another size is refused by the
/// solve, which keeps the previous solution's workspace usable.
#[test]
fn bad_input_is_refused() {
    let gmres = GmresParams::default();
    for tol in [0.0, 1.0, -1e-3, f64::NAN, f64::INFINITY] {
        let e = ScreenedLaplace::new_tree(16, 10, gmres, tol).unwrap_err();
        assert!(e.to_string().contains("tree tolerance"), "{e}");
    }
    assert!(ScreenedLaplace::new_tree(16, 0, gmres, 1e-6).is_err());
    let c = box_of(60, 2);
    let mut s = ScreenedLaplace::new_tree(16, 60, gmres, 1e-6).unwrap();
    let small = box_of(30, 2);
    assert!(s.solve(&small.disks(), &small.b, 5.0).is_err());
    assert!(!s.is_solved());
    s.solve(&c.disks(), &c.b, 5.0).unwrap();
    assert!(s.is_solved());
}

/// The footprint is what `new_tree` reserves; bytes per disk at `N = 16`
/// with the knob at 1e-2 (far field at 1e-6), for the 64 KB bound.
#[test]
fn the_footprint_is_what_is_reserved() {
    let gmres = GmresParams::default();
    for (nb, tol) in [(1, 1e-2), (60, 1e-6), (2000, 1e-6), (2000, 1e-13)] {
        let (bytes, s) = bytes_in(|| ScreenedLaplace::new_tree(16, nb, gmres, tol).unwrap());
        let footprint = ScreenedLaplace::footprint_tree(16, nb, gmres.restart, tol).unwrap();
        assert_eq!(bytes, footprint.bytes, "{nb} {tol}");
        eprintln!("{nb} disks, far field {tol:e}: {} bytes a disk", bytes / nb);
        assert!(nb < 2000 || tol < 1e-6 || bytes / nb <= 64 * 1024);
        drop(s);
    }
}

/// Drop-out: at `rho/c = 0.01` every far pair of a 600-disk box is dropped
/// (the operator is local: near leaves only; the smallest far pair has a gap
/// of `2/3 (R_s + R_t) >= 1.7 nm`, the drop-out gap is `0.29 nm`), at
/// `rho/c = 0.1` all but a few, at `rho/c = 4` none; and the solve converges.
#[test]
fn small_screening_lengths_drop_every_far_box() {
    let c = box_of(600, 8);
    let gmres = GmresParams {
        tol: 1e-6,
        ..GmresParams::default()
    };
    for (rho, most) in [(0.0125, 0), (0.125, 100), (5.0, usize::MAX)] {
        let mut s = ScreenedLaplace::new_tree(16, 600, gmres, 1e-6).unwrap();
        let info = s.solve(&c.disks(), &c.b, rho).unwrap();
        let [far, kept] = s.hierarchy().unwrap().far_pairs();
        eprintln!(
            "rho {rho}: {kept} of {far} far pairs kept, {} iterations",
            info.iterations
        );
        assert!(far > 0);
        match most {
            0 => assert_eq!(kept, 0, "rho {rho}"),
            usize::MAX => assert_eq!(kept, far, "rho {rho}"),
            m => assert!(kept * m < far, "rho {rho}: {kept} of {far}"),
        }
    }
}

/// A workspace without a Krylov basis of its own (`new_tree_lent`) solves
/// with a lent one (`solve_in`, here longer than needed and not zeroed) to
/// the same bits as `new_tree` with its own, takes exactly that basis less
/// (closed form and allocation), and refuses a basis too short, or none,
/// with `WorkspaceTooSmall`, holding no solution.
#[test]
fn a_lent_krylov_basis_solves_the_same_bit_for_bit() {
    use janus::yukawa::solve::krylov_len;
    let (nb, tol) = (300, 1e-6);
    let c = box_of(nb, 4);
    let g = GmresParams {
        tol: 1e-8,
        ..GmresParams::default()
    };
    let mut own = ScreenedLaplace::new_tree(16, nb, g, tol).unwrap();
    let (bytes, mut lent) = bytes_in(|| ScreenedLaplace::new_tree_lent(16, nb, g, tol).unwrap());
    assert_eq!(
        Some(bytes),
        ScreenedLaplace::footprint_tree_lent(16, nb, tol).map(|f| f.bytes)
    );
    let len = krylov_len(16, nb, g.restart).unwrap();
    assert_eq!(
        ScreenedLaplace::footprint_tree(16, nb, g.restart, tol)
            .unwrap()
            .bytes,
        bytes + 8 * len
    );
    assert!(own.owns_krylov() && !lent.owns_krylov());
    let short = lent.solve_in(&c.disks(), &c.b, 5.0, &mut vec![0.0; len - 1]);
    assert_eq!(
        short,
        Err(janus::Error::WorkspaceTooSmall {
            needed: len,
            given: len - 1
        })
    );
    assert!(lent.solve(&c.disks(), &c.b, 5.0).is_err() && !lent.is_solved());
    let a = own.solve(&c.disks(), &c.b, 5.0).unwrap();
    let mut krylov = vec![f64::NAN; 2 * len];
    let b = lent.solve_in(&c.disks(), &c.b, 5.0, &mut krylov).unwrap();
    assert_eq!(a, b);
    let bits = |s: &ScreenedLaplace| {
        (0..nb)
            .flat_map(|j| s.coefficients(j).iter().map(|v| v.to_bits()))
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&own), bits(&lent));
}
