//! Thermal fluctuations (issue 16, `janus::brownian`): the property the noise
//! relies on (the grand mobility projected on zero net force is positive
//! semi-definite where the full one is not; with the free-draining `m Q` on
//! the net-force modes, `A = P M P + m Q` is positive definite), the Lanczos
//! square root against a dense eigen-decomposition, fluctuation–dissipation
//! for a single disk, a pair and six disks, reproducibility and bad input.

mod common;

use common::*;
use janus::brownian::centre::centre_mobility;
use janus::brownian::eigen::symmetric_eigen;
use janus::brownian::projection::{project_net_force, square_root_tolerance};
use janus::brownian::stream::{fill_normal, Stream};
use janus::brownian::workspace::ThermalWorkspace;
use janus::flow::Flow;
use janus::simulation::{Options, Particles, Simulation};
use janus::{Error, Params};
use std::f64::consts::PI;

const KBT: f64 = 4.11;

fn simulation(c: &Config, n: usize) -> Simulation {
    simulation_with(c, points(n))
}

/// The options with `n` points per particle.
fn points(n: usize) -> Options {
    Options {
        points: n,
        ..Options::default()
    }
}

fn simulation_with(c: &Config, options: Options) -> Simulation {
    let particles = Particles {
        x: &c.x,
        y: &c.y,
        theta: &c.theta,
        b: &c.b,
        radius: &c.radius,
    };
    Simulation::new(Params::default(), options, Flow::None, particles).unwrap()
}

/// The grand mobility, row-major `3 nb x 3 nb` in the layout
/// `[x.., y.., theta..]`, column by column through `Simulation::mobility`.
fn grand_mobility(sim: &mut Simulation) -> Vec<f64> {
    let nb = sim.len();
    let n = 3 * nb;
    let mut m = vec![0.0; n * n];
    for col in 0..n {
        let mut f = vec![0.0; n];
        f[col] = 1.0;
        let mut u = vec![0.0; n];
        let (ux, rest) = u.split_at_mut(nb);
        let (uy, om) = rest.split_at_mut(nb);
        sim.mobility(&f[..nb], &f[nb..2 * nb], &f[2 * nb..], ux, uy, om)
            .unwrap();
        for row in 0..n {
            m[row * n + col] = u[row];
        }
    }
    m
}

/// `P M P` (the projector applied to columns, then rows), symmetrised.
fn projected(m: &[f64], n: usize) -> Vec<f64> {
    let mut a = m.to_vec();
    let mut col = vec![0.0; n];
    for j in 0..n {
        (0..n).for_each(|i| col[i] = a[i * n + j]);
        project_net_force(&mut col);
        (0..n).for_each(|i| a[i * n + j] = col[i]);
    }
    for i in 0..n {
        project_net_force(&mut a[i * n..(i + 1) * n]);
    }
    symmetrised(&a, n)
}

/// `A = a + m Q` for `a = P M P` of the configuration `c`: `m / nb` added to
/// every entry of the `x-x` and of the `y-y` block.
fn with_centre(mut a: Vec<f64>, c: &Config) -> Vec<f64> {
    let nb = c.len();
    let n = 3 * nb;
    let q = centre_mobility(&c.radius, Params::default().mu).unwrap() / nb as f64;
    for block in 0..2 {
        for i in block * nb..(block + 1) * nb {
            for j in block * nb..(block + 1) * nb {
                a[i * n + j] += q;
            }
        }
    }
    a
}

fn symmetrised(a: &[f64], n: usize) -> Vec<f64> {
    let mut s = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            s[i * n + j] = 0.5 * (a[i * n + j] + a[j * n + i]);
        }
    }
    s
}

/// Eigenvalues, ascending, of a symmetric matrix.
fn eigenvalues(a: &[f64], n: usize) -> Vec<f64> {
    let (mut d, mut v) = (a.to_vec(), vec![0.0; n * n]);
    symmetric_eigen(n, &mut d, &mut v);
    let mut lambda: Vec<f64> = (0..n).map(|i| d[i * n + i]).collect();
    lambda.sort_by(f64::total_cmp);
    lambda
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Issue 16: a six-disk cluster's 18 x 18 mobility has two negative
/// eigenvalues beside 16 positive ones (the issue quotes -0.55 and -0.44 for
/// its cluster; this one, `six_cluster`, has -0.414 and -0.397); on the
/// zero-net-force subspace it is positive semi-definite: its two null
/// directions (the net-force modes) at round-off, the 16 others positive;
/// the noise's `A = P M P + m Q` has the eigenvalue `m` (the free-draining
/// mobility, 0.022) on those two and is positive definite.
#[test]
fn projected_mobility_of_six_disks_is_positive_semidefinite() {
    let c = six_cluster();
    let mut sim = simulation(&c, 32);
    let n = 18;
    let m = grand_mobility(&mut sim);
    let full = eigenvalues(&symmetrised(&m, n), n);
    println!("full M eigenvalues {full:.3?}");
    assert!(full[0] < 0.0 && full[1] < 0.0 && full[2] > 0.0, "{full:?}");
    let proj = eigenvalues(&projected(&m, n), n);
    println!("P M P eigenvalues {proj:.3?}");
    let round_off = 1e3 * f64::EPSILON * proj[n - 1];
    assert!(
        proj[0].abs() <= round_off && proj[1].abs() <= round_off,
        "{proj:?}"
    );
    assert!(proj[2] > 1e3 * round_off, "{proj:?}");
    let m0 = centre_mobility(&c.radius, 1.0).unwrap();
    let a = eigenvalues(&with_centre(projected(&m, n), &c), n);
    println!("P M P + m Q eigenvalues {a:.3?}, m = {m0:.4}");
    assert!(a[0] > 0.0, "{a:?}");
    let at_m = a.iter().filter(|l| (*l - m0).abs() <= round_off).count();
    assert!(at_m >= 2, "{a:?}");
}

/// The Lanczos square root through the mobility solve against the dense
/// `(P M P)^{1/2} P W` of the matrix built column by column and symmetrised
/// (Lanczos takes the root of the symmetric part: `src/brownian/lanczos.rs`).
/// Bound: the Lanczos stop (`square_root_tolerance`), amplified by at most
/// `sqrt(kappa)` (`|A^{1/2} - B^{1/2}| <= |A - B| / (2 sqrt(lambda_min))`),
/// `kappa` the condition number on the subspace; times 10 for the stop's
/// estimate. `M`'s asymmetry `e` (measured) is printed: it no longer enters.
fn lanczos_square_root_matches_the_dense_one(c: &Config, options: Options) {
    let mut sim = simulation_with(c, options);
    let nb = c.len();
    let n = 3 * nb;
    let m = grand_mobility(&mut sim);
    let a = projected(&m, n);
    let asym =
        (0..n * n).fold(0.0f64, |e, k| e.max((m[k] - m[(k % n) * n + k / n]).abs())) / max_abs(&m);
    let (mut d, mut v) = (a.clone(), vec![0.0; n * n]);
    symmetric_eigen(n, &mut d, &mut v);
    let lambda: Vec<f64> = (0..n).map(|i| d[i * n + i].max(0.0)).collect();
    let mut sorted = lambda.clone();
    sorted.sort_by(f64::total_cmp);
    let kappa = sorted[n - 1] / sorted[2];
    let (dt, seed, step) = (0.5, 42, 7);
    let mut w = vec![0.0; n];
    fill_normal(seed, step, Stream::Noise, &mut w);
    let means = project_net_force(&mut w);
    let scale = (2.0 * KBT / dt).sqrt();
    // `sqrt(m) Q W`: the centre's part, `sqrt(m)` times the means removed.
    let centre = means.map(|q| scale * centre_mobility(&c.radius, 1.0).unwrap().sqrt() * q);
    let dense: Vec<f64> = (0..n)
        .map(|i| {
            scale
                * (0..n)
                    .map(|l| {
                        v[i * n + l]
                            * lambda[l].sqrt()
                            * (0..n).map(|j| v[j * n + l] * w[j]).sum::<f64>()
                    })
                    .sum::<f64>()
                + centre.get(i / nb).unwrap_or(&0.0)
        })
        .collect();
    let mut ws = ThermalWorkspace::new(nb, 60).unwrap();
    let mut u = vec![0.0; n];
    let (ux, rest) = u.split_at_mut(nb);
    let (uy, om) = rest.split_at_mut(nb);
    let report = sim
        .thermal_velocities(KBT, dt, (seed, step), &mut ws, ux, uy, om)
        .unwrap();
    let err = u
        .iter()
        .zip(&dense)
        .fold(0.0f64, |e, (a, b)| e.max((a - b).abs()))
        / max_abs(&dense);
    let knob = sim.options().accuracy.map(|a| a.tolerance);
    let tol = square_root_tolerance(sim.options().gmres.tol, knob);
    // With the knob, the root stopped at the knob's tolerance (its last
    // change above `10 t`, where it would have stopped without the knob)
    // and is as accurate as the rule claims for this case: within a tenth
    // of the requested accuracy (module doc of `janus::brownian`; the
    // analysis bound `10 tol sqrt(kappa)` is the looser one here).
    if knob.is_some() {
        let t = sim.options().gmres.tol;
        assert!(
            report.change <= tol && report.change > 10.0 * t,
            "{report:?}, tolerance {tol:e}, 10 t = {:e}",
            10.0 * t
        );
    }
    let bound = knob.map_or(10.0 * tol * kappa.sqrt(), |a| {
        (0.1 * a).min(10.0 * tol * kappa.sqrt())
    });
    println!("Lanczos: {report:?}, error {err:.2e}, bound {bound:.2e} (asymmetry {asym:.1e}, kappa {kappa:.1})");
    assert!(err <= bound, "error {err:e} > {bound:e}");
    // Rank 3 nb - 2; the products are exact only to the GMRES tolerance, so the
    // last basis vector may be noise: with full re-orthogonalisation the
    // space is exhausted at the dimension at the latest.
    assert!(
        report.products <= n,
        "{} products in dimension {n}",
        report.products
    );
    // The mean velocity is the centre's part alone, to round-off.
    for (part, q) in [&u[..nb], &u[nb..2 * nb]].into_iter().zip(centre) {
        let mean = part.iter().sum::<f64>() / nb as f64;
        assert!((mean - q).abs() <= 1e-13 * max_abs(&u), "mean velocity");
    }
}

/// The six-disk cluster at `N = 32` (asymmetry 3e-9).
#[test]
fn lanczos_root_of_six_disks_matches_the_dense_one() {
    lanczos_square_root_matches_the_dense_one(&six_cluster(), points(32));
}

/// The six-disk cluster with the accuracy knob at 1e-2 (it picks `N` and
/// GMRES 1e-6): the root stops at a tenth of the requested accuracy, 1e-3
/// (not at `10 t` = 1e-5), and lies within that of the dense root of the
/// same discretisation's `M`.
#[test]
fn lanczos_root_with_the_knob_is_within_a_tenth_of_its_accuracy() {
    let options = Options {
        accuracy: Some(janus::Accuracy::of(1e-2)),
        ..Options::default()
    };
    lanczos_square_root_matches_the_dense_one(&six_cluster(), options);
    // (t, knob) -> tolerance, to the rounding of `10 t` and `a / 10`; never
    // tighter than its products allow, nor than the floor.
    for (t, knob, tol) in [
        (1e-6, Some(1e-2), 1e-3),
        (1e-3, Some(1e-2), 1e-2),
        (1e-13, Some(1e-9), 1e-6),
        (1e-13, None, 1e-6),
        (1e-6, None, 1e-5),
    ] {
        let got = square_root_tolerance(t, knob);
        assert!((got - tol).abs() <= 1e-15 * tol, "{t} {knob:?}: {got}");
    }
}

/// A pair at a 0.05 nm gap with `N = 16`: the asymmetry (3e-3 of `max|M|`)
/// is of the order of the squeeze mode's eigenvalue (8e-3 of the largest).
/// The tridiagonal of `alpha, beta` alone missed this bound (its root is off
/// by `O(e sqrt(kappa))`) and could turn a Ritz value negative (steps
/// refused, "a negative eigenvalue"); the root of the symmetric part is
/// found to the Lanczos tolerance.
#[test]
fn lanczos_root_of_a_close_pair_at_few_points_matches_the_dense_one() {
    lanczos_square_root_matches_the_dense_one(&pair(0.05, 0.3, 2.0, 1.0), points(16));
}

/// Sample covariance of `samples` draws of one step's thermal velocities.
fn sample_covariance(sim: &mut Simulation, dt: f64, samples: u64) -> Vec<f64> {
    let nb = sim.len();
    let n = 3 * nb;
    let mut ws = ThermalWorkspace::new(nb, 40).unwrap();
    let mut cov = vec![0.0; n * n];
    let mut u = vec![0.0; n];
    for s in 0..samples {
        let (ux, rest) = u.split_at_mut(nb);
        let (uy, om) = rest.split_at_mut(nb);
        sim.thermal_velocities(KBT, dt, (5, s), &mut ws, ux, uy, om)
            .unwrap();
        for i in 0..n {
            for j in 0..n {
                cov[i * n + j] += u[i] * u[j];
            }
        }
    }
    cov.iter_mut().for_each(|c| *c /= samples as f64);
    cov
}

/// Fluctuation–dissipation: every entry of the sample covariance of the
/// thermal velocities equals `2 kBT A_ij / dt`, `A = P M P + m Q`, within 5
/// standard errors, `se_ij = sqrt((S_ii S_jj + S_ij^2) / samples)` (the variance of
/// a product of two jointly normal variables).
fn check_covariance(c: &Config, samples: u64) {
    let mut sim = simulation(c, 16);
    let n = 3 * c.len();
    let dt = 0.2;
    let target: Vec<f64> = with_centre(projected(&grand_mobility(&mut sim), n), c)
        .iter()
        .map(|a| 2.0 * KBT * a / dt)
        .collect();
    let cov = sample_covariance(&mut sim, dt, samples);
    for i in 0..n {
        for j in 0..n {
            let s = (target[i * n + i] * target[j * n + j] + target[i * n + j].powi(2))
                / samples as f64;
            let (got, want) = (cov[i * n + j], target[i * n + j]);
            assert!(
                (got - want).abs() <= 5.0 * s.sqrt() + 1e-12 * max_abs(&target),
                "C[{i}][{j}] = {got:e}, 2 kBT M/dt = {want:e}, se {:e}",
                s.sqrt()
            );
        }
    }
}

/// A pair at gap 0.5 nm, 4000 samples.
#[test]
fn covariance_of_a_pair_is_2_kbt_m_over_dt() {
    check_covariance(&pair(0.5, 0.3, 2.0, 1.0), 4000);
}

/// The six-disk cluster (18 x 18, 324 entries), 600 samples (17 mobility
/// solves each).
#[test]
fn covariance_of_six_disks_is_2_kbt_m_over_dt() {
    check_covariance(&six_cluster(), 600);
}

/// An isolated disk has only net-force translational modes: it translates
/// with variance `2 kBT m / dt` in `x` and in `y`, `m = (1/2 - ln c)/(4 pi
/// mu)`, and rotates with `2 kBT / (4 pi mu c^2 dt)`, each within 5 standard
/// errors (`var sqrt(2 / samples)`); the three are uncorrelated (5 standard
/// errors `sqrt(var_i var_j / samples)` of a product of independent normals).
#[test]
fn isolated_disk_diffuses_at_its_mobility() {
    let c = Config {
        x: vec![0.0],
        y: vec![0.0],
        theta: vec![0.4],
        radius: vec![1.25],
        b: vec![1.0],
    };
    let mut sim = simulation(&c, 16);
    let dt = 0.2;
    let samples = 4000;
    let cov = sample_covariance(&mut sim, dt, samples);
    let mu = Params::default().mu;
    let m = (0.5 - 1.25f64.ln()) / (4.0 * PI * mu);
    let rotation = 1.0 / (4.0 * PI * mu * 1.25 * 1.25);
    let want = [m, m, rotation].map(|a| 2.0 * KBT * a / dt);
    let sf = samples as f64;
    for i in 0..3 {
        for j in 0..3 {
            let (target, se) = match i == j {
                true => (want[i], want[i] * (2.0 / sf).sqrt()),
                false => (0.0, (want[i] * want[j] / sf).sqrt()),
            };
            let got = cov[i * 3 + j];
            assert!(
                (got - target).abs() <= 5.0 * se,
                "C[{i}][{j}] = {got} want {target} se {se}"
            );
        }
    }
}

/// Same `(seed, step)`, same velocities bit for bit; another step, others.
#[test]
fn thermal_velocities_repeat_bit_for_bit() {
    let c = pair(0.5, 0.3, 2.0, 1.0);
    let mut sim = simulation(&c, 16);
    let mut ws = ThermalWorkspace::new(2, 20).unwrap();
    let mut draw = |step| {
        let (mut vx, mut vy, mut om) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        sim.thermal_velocities(KBT, 0.2, (9, step), &mut ws, &mut vx, &mut vy, &mut om)
            .unwrap();
        [vx, vy, om].map(|v| v.map(f64::to_bits))
    };
    let a = draw(3);
    assert_eq!(a, draw(3));
    assert_ne!(a, draw(4));
}

/// Negative, NaN, infinite and huge temperatures, a bad `dt`, wrong lengths
/// and a square root that cannot converge in its budget: refused naming the
/// parameter, nothing written, the state unchanged.
#[test]
fn bad_input_is_refused_and_changes_nothing() {
    let c = six_cluster();
    let mut sim = simulation(&c, 16);
    let before = sim.state();
    let mut ws = ThermalWorkspace::new(6, 40).unwrap();
    let (mut vx, mut vy, mut om) = ([7.0; 6], [7.0; 6], [7.0; 6]);
    let mut call = |sim: &mut Simulation, ws: &mut ThermalWorkspace, kbt: f64, dt: f64| {
        sim.thermal_velocities(kbt, dt, (1, 1), ws, &mut vx, &mut vy, &mut om)
    };
    for kbt in [-1.0, -1e-300, f64::NAN, f64::INFINITY, 101.0, 1e300] {
        let e = call(&mut sim, &mut ws, kbt, 0.2).unwrap_err();
        assert!(e.to_string().contains("kBT"), "{kbt}: {e}");
    }
    for dt in [0.0, -1.0, f64::NAN, 1e300] {
        let e = call(&mut sim, &mut ws, KBT, dt).unwrap_err();
        assert!(e.to_string().contains("dt"), "{dt}: {e}");
    }
    let mut short = ThermalWorkspace::new(6, 2).unwrap();
    let e = call(&mut sim, &mut short, KBT, 0.2).unwrap_err();
    let tol = square_root_tolerance(sim.options().gmres.tol, None);
    let Error::SquareRootNoConvergence {
        products,
        change,
        tolerance,
    } = e
    else {
        panic!("expected SquareRootNoConvergence: {e}");
    };
    assert_eq!((products, tolerance), (2, tol));
    assert!(change > tol, "{e}");
    let message = e.to_string();
    for part in ["square root", "after 2 mobility products", "tolerance"] {
        assert!(message.contains(part), "{message}");
    }
    let mut wrong = ThermalWorkspace::new(5, 40).unwrap();
    let e = call(&mut sim, &mut wrong, KBT, 0.2).unwrap_err();
    assert!(matches!(e, Error::LengthMismatch { .. }), "{e}");
    assert_eq!([vx, vy, om], [[7.0; 6]; 3]);
    assert_eq!(sim.state(), before);
}

/// `kBT div (P M P)` by central differences of the dense `P M P` (built
/// column by column) in each coordinate, step `h`: error `O(h^2)`.
fn divergence(c: &Config, points: usize, h: f64) -> Vec<f64> {
    let nb = c.len();
    let n = 3 * nb;
    let mut div = vec![0.0; n];
    for j in 0..n {
        let at = |s: f64| {
            let mut d = c.clone();
            [&mut d.x, &mut d.y, &mut d.theta][j / nb][j % nb] += s;
            projected(&grand_mobility(&mut simulation(&d, points)), n)
        };
        let (plus, minus) = (at(h), at(-h));
        for i in 0..n {
            div[i] += KBT * (plus[i * n + j] - minus[i * n + j]) / (2.0 * h);
        }
    }
    div
}

/// The drift: the mean of the random finite differences over 8000 samples
/// equals `kBT div (P M P)` from central differences (`h = 1e-3`, error
/// ~1e-6 relative) within 5 standard errors (from the samples' own
/// variance), for a pair at gap 0.4 nm whose mobility changes with the gap;
/// the relative components are at least 10 standard errors from zero (so the
/// test sees the drift, not only noise).
#[test]
fn random_finite_differences_average_to_kbt_div_m() {
    let c = pair(0.4, 0.3, 2.0, 1.0);
    let (nb, n) = (2, 6);
    let div = divergence(&c, 16, 1e-3);
    let mut sim = simulation(&c, 16);
    let before = sim.state();
    let mut ws = ThermalWorkspace::new(nb, 20).unwrap();
    let samples = 8000;
    let (mut sum, mut sq) = (vec![0.0; n], vec![0.0; n]);
    for s in 0..samples {
        let (mut vx, mut vy, mut om) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        sim.thermal_drift(KBT, (11, s), &mut ws, &mut vx, &mut vy, &mut om)
            .unwrap();
        for (k, v) in [vx, vy, om].concat().iter().enumerate() {
            sum[k] += v;
            sq[k] += v * v;
        }
    }
    assert_eq!(sim.state(), before, "the state is restored bit for bit");
    let sf = samples as f64;
    let mut se0 = 0.0;
    for k in 0..n {
        let mean = sum[k] / sf;
        let se = ((sq[k] / sf - mean * mean) / sf).sqrt();
        println!(
            "drift[{k}]: {mean:.4e} (se {se:.1e}), kBT div A {:.4e}",
            div[k]
        );
        assert!(
            (mean - div[k]).abs() <= 5.0 * se + 1e-5 * max_abs(&div),
            "component {k}"
        );
        if k == 0 {
            se0 = se;
        }
    }
    // The pair lies along x: the drift of its gap, opposite on the two.
    assert!(
        div[0].abs() > 10.0 * se0,
        "drift {} against se {se0}",
        div[0]
    );
    assert!((div[0] + div[1]).abs() <= 1e-9 * div[0].abs());
}

/// Resume: the thermal parts depend on the state and `(seed, step)` only, so
/// a simulation restored from a saved state (the counter `steps` included)
/// draws the same noise and drift, bit for bit, as the one that ran on.
#[test]
fn a_restored_state_draws_the_same_noise() {
    let c = pair(0.5, 0.3, 2.0, 1.0);
    let mut ran = simulation(&c, 16);
    for _ in 0..3 {
        ran.step(0.2).unwrap();
    }
    let saved = ran.state();
    let mut resumed = simulation(&c, 16);
    resumed.set_state(&saved).unwrap();
    let draw = |sim: &mut Simulation| {
        let mut ws = ThermalWorkspace::new(2, 20).unwrap();
        let step = sim.state().steps;
        let (mut a, mut b) = ([[0.0; 2]; 3], [[0.0; 2]; 3]);
        let [vx, vy, om] = &mut a;
        sim.thermal_velocities(KBT, 0.2, (3, step), &mut ws, vx, vy, om)
            .unwrap();
        let [dx, dy, dom] = &mut b;
        sim.thermal_drift(KBT, (3, step), &mut ws, dx, dy, dom)
            .unwrap();
        [a, b].map(|v| v.map(|w| w.map(f64::to_bits)))
    };
    assert_eq!(draw(&mut ran), draw(&mut resumed));
}
