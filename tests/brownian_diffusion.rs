//! Free diffusion with the temperature on (issue 16, must show): an isolated
//! disk translates and rotates at the isolated-disk mobility, and a pair's
//! relative motion diffuses at the relative mobility of the kernel's
//! mobility solve. Each over `K` independent runs (seeds `0..K`) of the
//! Euler–Maruyama step with the forces off (no forces: free diffusion), the
//! mean-square displacement at time `t` against `2 kBT m t`, within 5
//! standard errors of its estimator.

use janus::flow::Flow;
use janus::simulation::{Effects, Options, Particles, Simulation};
use janus::Params;
use std::f64::consts::PI;

const KBT: f64 = 4.11;
const RADIUS: f64 = 1.25;

/// No forces: only the mobility solve and the thermal stage run.
const FREE: Effects = Effects {
    hydrophobic: false,
    repulsion: false,
    hydrodynamics: true,
};

fn simulation(x: &[f64], y: &[f64], seed: u64) -> Simulation {
    let nb = x.len();
    let (theta, b, radius) = (vec![0.0; nb], vec![1.0; nb], vec![RADIUS; nb]);
    let particles = Particles {
        x,
        y,
        theta: &theta,
        b: &b,
        radius: &radius,
    };
    let params = Params {
        kbt: KBT,
        ..Params::default()
    };
    let options = Options {
        thermal_seed: seed,
        effects: FREE,
        ..Options::default()
    };
    Simulation::new(params, options, Flow::None, particles).unwrap()
}

/// The displacements `(x, y, theta)` of particle 1 relative to particle 0
/// (of particle 0 itself for one particle) after `steps` steps of `dt`, for
/// each of `runs` seeds.
fn displacements(x: &[f64], y: &[f64], dt: f64, steps: usize, runs: u64) -> Vec<[f64; 3]> {
    let relative = |s: &janus::simulation::StateView| {
        let last = s.x.len() - 1;
        let d = |v: &[f64]| v[last] - if last > 0 { v[0] } else { 0.0 };
        [d(s.x), d(s.y), s.theta[last]]
    };
    (0..runs)
        .map(|seed| {
            let mut sim = simulation(x, y, seed);
            let start = relative(&sim.state_view());
            for _ in 0..steps {
                sim.step(dt).unwrap();
            }
            let end = relative(&sim.state_view());
            [0, 1, 2].map(|k| end[k] - start[k])
        })
        .collect()
}

/// The mean of `d_k^2` over the samples and its standard error (from the
/// samples' own variance of `d_k^2`).
fn msd(d: &[[f64; 3]], k: usize) -> (f64, f64) {
    let n = d.len() as f64;
    let mean = d.iter().map(|v| v[k] * v[k]).sum::<f64>() / n;
    let var = d.iter().map(|v| (v[k] * v[k] - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

/// An isolated disk: each step's displacement is exactly normal (no force,
/// a constant mobility), so over `K` runs the mean of `dx^2` is `2 kBT m t`
/// times a chi-square of `K` degrees of freedom over `K` (relative standard
/// deviation `sqrt(2 / K)`), and likewise `dy^2` (independent of `dx`: their
/// pooled mean has `sqrt(1 / K)`) and `dtheta^2` at `2 kBT t / (4 pi mu
/// c^2)`. Checked at `t` = 5 steps of 0.4 ns, `K` = 20 000: 5 standard
/// deviations are 3.5 % and 5 %.
#[test]
fn an_isolated_disk_diffuses_at_the_isolated_disk_mobility() {
    let (dt, steps, runs) = (0.4, 5, 20_000);
    let d = displacements(&[0.0], &[0.0], dt, steps, runs);
    let t = dt * steps as f64;
    let mu = Params::default().mu;
    let m = (0.5 - RADIUS.ln()) / (4.0 * PI * mu);
    let rotation = 1.0 / (4.0 * PI * mu * RADIUS * RADIUS);
    let k = runs as f64;
    let translation = 0.5 * (msd(&d, 0).0 + msd(&d, 1).0) / (2.0 * KBT * m * t);
    let turning = msd(&d, 2).0 / (2.0 * KBT * rotation * t);
    println!("MSD / (2 kBT m t): translation {translation:.4}, rotation {turning:.4}");
    assert!(
        (translation - 1.0).abs() <= 5.0 * (1.0 / k).sqrt(),
        "{translation}"
    );
    assert!((turning - 1.0).abs() <= 5.0 * (2.0 / k).sqrt(), "{turning}");
    // The mean displacement is zero within 5 standard errors.
    let mean = d.iter().map(|v| v[0]).sum::<f64>() / k;
    assert!(mean.abs() <= 5.0 * (2.0 * KBT * m * t / k).sqrt(), "{mean}");
}

/// `(e_1 - e_0)^T M (e_1 - e_0)` in `x` and in `y`: the relative velocity
/// under unit forces `-e, +e` on particles 0 and 1, through the kernel's
/// mobility solve.
fn relative_mobility(x: &[f64], y: &[f64]) -> [f64; 2] {
    let mut sim = simulation(x, y, 0);
    let (mut vx, mut vy, mut om) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    let (unit, zero) = ([-1.0, 1.0], [0.0; 2]);
    sim.mobility(&unit, &zero, &zero, &mut vx, &mut vy, &mut om)
        .unwrap();
    let along = vx[1] - vx[0];
    sim.mobility(&zero, &unit, &zero, &mut vx, &mut vy, &mut om)
        .unwrap();
    [along, vy[1] - vy[0]]
}

/// A pair 20 nm apart along `x`: the relative displacement's mean squares
/// along and across the line of centres at `t` = 5 steps of 0.1 ns, over
/// `K` = 8000 runs, equal `2 kBT m t` with `m` the relative mobilities at the
/// start (0.36 along, 0.52 across: 2D hydrodynamics makes them grow like
/// `ln d`, 8 and 12 times the free-draining `2 m_0`), within 5 standard
/// errors (about 8 %) plus the bias of the configuration's change: the
/// pair moves by `s ~ sqrt(2 kBT m t)` = 1.4 nm, turning its line of centres
/// by `s / d` and changing `m` by `|m''| s^2 / 2` with `m ~ ln d`; both
/// are `O(s^2 / d^2)` = 0.5 % relative (and the drift `kBT m'` = 0.03 nm/ns
/// adds `(kBT m' t)^2`, 2e-4 nm^2): 2 % allowed.
#[test]
fn a_far_pair_diffuses_at_its_relative_mobility() {
    let (x, y) = ([0.0, 20.0], [0.0, 0.0]);
    let (dt, steps, runs) = (0.1, 5, 8000);
    let m = relative_mobility(&x, &y);
    let d = displacements(&x, &y, dt, steps, runs);
    let t = dt * steps as f64;
    for (k, name) in [(0, "along"), (1, "across")] {
        let (mean, se) = msd(&d, k);
        let want = 2.0 * KBT * m[k] * t;
        println!(
            "relative MSD {name}: {mean:.4} (se {se:.4}), 2 kBT m t = {want:.4} (m {:.4})",
            m[k]
        );
        assert!(
            (mean - want).abs() <= 5.0 * se + 0.02 * want,
            "{name}: {mean} against {want}"
        );
    }
}
