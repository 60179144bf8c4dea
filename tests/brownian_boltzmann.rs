//! Equilibrium of a pair with the temperature on (issue 16, must show): a
//! long Euler–Maruyama run of two b = 1 disks with the hydrophobic and
//! repulsion forces and hydrodynamics samples the Boltzmann density of their
//! gap and their directors' angles to the line of centres, against the
//! free energy computed on a grid. This checks the drift `kBT div (P M P)`:
//! without it the chain drifts towards where the relative mobility is small
//! (close gaps, lubrication). Measured, with the drift removed by hand from
//! the step: the closest gap bin came out 4 standard errors high (0.064
//! against 0.050) and the gap bins' sum of squared z-scores 32, against 3
//! with the drift; the bound below on that sum (24) fails the first and
//! passes the second. At this run's length the angle bins do not tell the
//! two apart (sums 47 and 21 over all 22 bins).
//!
//! The setting. Energies: the kernel's (hydrophobic and repulsion,
//! `Simulation::dynamics`), plus a host-side spring that confines the gap
//! (the relative coordinate of an unconfined 2D pair is not normalisable):
//! `U_s = (k/2) (g - g_s)^2` for gaps `g > g_s`, set every step as external
//! forces (equal and opposite along the line of centres: zero net force, so
//! the module doc's argument holds). The repulsion is made stronger and
//! wider than the paper's (`M` = 20 pN, `rho0` = 1 nm: 4.9 `kBT` at contact,
//! against 0.5 `kBT` at the paper's 2 pN) so that the pair stays away from
//! contact, where `N = 16` resolves neither the forces nor the positivity of
//! `P M P` (README) and a finite step may carry the disks into each other.
//! The relative coordinates `(d, alpha, phi_0, phi_1)` (`d` the centres'
//! distance, `alpha` the line of centres' angle, `phi_i = theta_i - alpha`):
//! the energy does not depend on `alpha` nor on the centre, so the marginal
//! density is `p(d, phi_0, phi_1) ~ d exp(-(E + U_s) / kBT)`.
//!
//! The statistics: batch means. The run (after a burn-in) is cut into `B`
//! batches, each many correlation times long (asserted: at least 5 times the
//! gap's integrated autocorrelation time, measured); the fraction of samples
//! in each histogram bin is averaged over the batches, its standard error
//! is the batches' standard deviation over `sqrt(B)`, and every bin must lie
//! within 5 standard errors (Student's t with `B - 1` degrees of freedom:
//! two-sided probability below 1e-3 per bin for `B = 10`) plus the
//! quadrature error of the grid (the difference of two resolutions) plus
//! the time step's bias (Euler–Maruyama's invariant density is wrong by
//! `O(lambda dt)`, `lambda` the fastest relaxation rate, `m k` ~ 3/ns: the
//! spring's 30 pN/nm and the repulsion's curvature, at most `M (pi/2)^2 /
//! rho0^2` = 99 pN/nm, times the relative mobility along the line of
//! centres at those gaps, about 0.03: 1.5 % at `dt = 0.01` ns, allowed as
//! 3 % of each probability).
//! And the gap bins' `sum z^2` (`z` the deviation over its standard error):
//! each `z` is about Student's t with 9 degrees of freedom, mean square
//! 9/7 and variance of the square 5.3, so over 6 bins the sum has mean 7.7
//! and standard deviation 5.6 (bins taken as independent): at most 24,
//! three standard deviations above its mean.

mod batch_means;

use batch_means::{autocorrelation_time, mean_and_error};
use janus::external::ExternalView;
use janus::flow::Flow;
use janus::simulation::{Options, Particles, Simulation};
use janus::{Accuracy, Params};
use std::f64::consts::{PI, TAU};

const KBT: f64 = 4.11;
const RADIUS: f64 = 1.25;
/// The spring's start `g_s` (nm) and stiffness `k` (pN/nm).
const SPRING_GAP: f64 = 1.0;
const SPRING: f64 = 30.0;
/// The gap bins' edges, nm; beyond 3 nm the spring's energy exceeds 15 `kBT`.
const GAP_EDGES: [f64; 7] = [0.0, 0.7, 0.9, 1.1, 1.3, 1.6, 3.0];
/// Bins of each director angle `phi_i` (the joint histogram has the square).
const ANGLE_BINS: usize = 4;
const DT: f64 = 0.01;
/// Samples every `THIN` steps.
const THIN: usize = 10;

fn params(kbt: f64) -> Params {
    Params {
        kbt,
        repulsion_modulus: 40.0,
        repulsion_distance: 1.0,
        ..Params::default()
    }
}

fn options(seed: u64) -> Options {
    let mut o = Options {
        points: 16,
        thermal_seed: seed,
        ..Options::default()
    };
    // The noise's bias is O(tolerance), far below the sampling error.
    o.gmres.tol = 1e-8;
    o
}

fn pair(d: f64, phi0: f64, phi1: f64, kbt: f64, options: Options) -> Simulation {
    let (x, y, theta) = ([0.0, d], [0.0, 0.0], [phi0, phi1]);
    let particles = Particles {
        x: &x,
        y: &y,
        theta: &theta,
        b: &[1.0, 1.0],
        radius: &[RADIUS, RADIUS],
    };
    Simulation::new(params(kbt), options, Flow::None, particles).unwrap()
}

/// `U_s(g)`, pN (per nm of thickness, like the kernel's free energy).
fn spring_energy(gap: f64) -> f64 {
    0.5 * SPRING * (gap - SPRING_GAP).max(0.0).powi(2)
}

/// `(d, alpha, phi_0, phi_1)` of the current state, the angles in `[0, 2 pi)`.
fn relative(sim: &Simulation) -> [f64; 4] {
    let s = sim.state_view();
    let (dx, dy) = (s.x[1] - s.x[0], s.y[1] - s.y[0]);
    let alpha = dy.atan2(dx);
    let wrap = |a: f64| a.rem_euclid(TAU);
    [
        dx.hypot(dy),
        alpha,
        wrap(s.theta[0] - alpha),
        wrap(s.theta[1] - alpha),
    ]
}

/// Sets the spring's forces for the current state.
fn set_spring(sim: &mut Simulation) {
    let [d, alpha, ..] = relative(sim);
    let f = SPRING * (d - 2.0 * RADIUS - SPRING_GAP).max(0.0);
    let (ux, uy) = (alpha.cos(), alpha.sin());
    let (fx, fy) = ([f * ux, -f * ux], [f * uy, -f * uy]);
    let external = ExternalView {
        fx: &fx,
        fy: &fy,
        torque: &[0.0, 0.0],
    };
    sim.set_external_forces(external).unwrap();
}

/// The bin of a gap (`None` beyond the last edge) and of an angle.
fn gap_bin(gap: f64) -> Option<usize> {
    GAP_EDGES.windows(2).position(|w| gap >= w[0] && gap < w[1])
}

fn angle_bin(phi: f64) -> usize {
    ((phi / TAU * ANGLE_BINS as f64) as usize).min(ANGLE_BINS - 1)
}

const BINS: usize = GAP_EDGES.len() - 1 + ANGLE_BINS * ANGLE_BINS;

/// The histogram's bin indices of a sample: its gap bin and its joint angle
/// bin (after the gap bins).
fn bins(d: f64, phi0: f64, phi1: f64) -> [Option<usize>; 2] {
    let joint = GAP_EDGES.len() - 1 + angle_bin(phi0) * ANGLE_BINS + angle_bin(phi1);
    [gap_bin(d - 2.0 * RADIUS), Some(joint)]
}

/// The Boltzmann probability of every bin, by the midpoint rule: `per_gap`
/// nodes per 0.1 nm of gap, `per_angle` per angle bin in each angle.
fn boltzmann(per_gap: usize, per_angle: usize) -> Vec<f64> {
    let mut p = vec![0.0; BINS];
    let na = per_angle * ANGLE_BINS;
    let (g_max, hg) = (GAP_EDGES[GAP_EDGES.len() - 1], 0.1 / per_gap as f64);
    let ng = (g_max / hg).round() as usize;
    // The energy with hydrodynamics off: the same forces' energy, no solve.
    let mut o = options(0);
    o.effects.hydrodynamics = false;
    for ig in 0..ng {
        let gap = (ig as f64 + 0.5) * hg;
        let d = 2.0 * RADIUS + gap;
        for i0 in 0..na {
            for i1 in 0..na {
                let (phi0, phi1) = (
                    (i0 as f64 + 0.5) * TAU / na as f64,
                    (i1 as f64 + 0.5) * TAU / na as f64,
                );
                let e = pair(d, phi0, phi1, 0.0, o)
                    .dynamics()
                    .unwrap()
                    .energy
                    .total();
                let w = d * (-(e + spring_energy(gap)) / KBT).exp();
                for b in bins(d, phi0, phi1).into_iter().flatten() {
                    p[b] += w;
                }
            }
        }
    }
    // Each sample falls in one gap bin and one angle bin: normalise each
    // family to one.
    let split = GAP_EDGES.len() - 1;
    let (gaps, angles) = p.split_at_mut(split);
    for part in [gaps, angles] {
        let total: f64 = part.iter().sum();
        part.iter_mut().for_each(|v| *v /= total);
    }
    p
}

/// Runs the chain at time step `dt` for `batches` batches of `batch_ns` after `burn_ns`;
/// returns each batch's bin fractions and the series (one value per sample)
/// of the gap, `cos phi_0` and `cos phi_1`.
/// With a `rebuild` ([`Simulation::refine`], the accuracy knob raising the
/// points as the pair closes, or [`Simulation::adapt`], also lowering them as
/// it opens), it runs before every step, and every tenth of a batch is
/// reported on stderr (the steps, the points, the closest gap so far, the
/// rebuilds and the range of the points since the last report, the
/// wall-clock seconds since the start), and every batch's fractions.
fn sample(
    burn_ns: f64,
    batch_ns: f64,
    batches: usize,
    options: Options,
    rebuild: Option<Rebuild>,
    dt: f64,
) -> (Vec<Vec<f64>>, [Vec<f64>; 3]) {
    let refine = rebuild.is_some();
    let mut sim = pair(2.0 * RADIUS + 0.6, PI / 2.0, PI / 2.0, KBT, options);
    let mut closest = f64::INFINITY;
    // rebuilds and the least and largest points since the last report
    let mut rebuilds = (0usize, usize::MAX, 0usize);
    let started = std::time::Instant::now();
    let mut advance = |sim: &mut Simulation, steps: usize| {
        for _ in 0..steps {
            if let Some(rebuild) = rebuild {
                if rebuild(sim).unwrap().is_some() {
                    rebuilds.0 += 1;
                }
                let n = sim.options().points;
                rebuilds.1 = rebuilds.1.min(n);
                rebuilds.2 = rebuilds.2.max(n);
            }
            set_spring(sim);
            if let Err(e) = sim.step(dt) {
                let s = sim.state_view();
                panic!(
                    "step {} refused at N = {}, gap {:.4} nm (closest so far {closest:.4} nm): {e}",
                    s.steps,
                    sim.options().points,
                    relative(sim)[0] - 2.0 * RADIUS
                );
            }
            closest = closest.min(relative(sim)[0] - 2.0 * RADIUS);
        }
        let since = core::mem::replace(&mut rebuilds, (0, usize::MAX, 0));
        (closest, since)
    };
    advance(&mut sim, (burn_ns / dt).round() as usize);
    let per_batch = (batch_ns / dt).round() as usize / THIN;
    let mut series: [Vec<f64>; 3] = Default::default();
    let fractions = (0..batches)
        .map(|batch| {
            let mut h = vec![0.0; BINS];
            let mut span = (0usize, usize::MAX, 0usize);
            for i in 0..per_batch {
                let (closest, since) = advance(&mut sim, THIN);
                span.0 += since.0;
                span.1 = span.1.min(since.1);
                span.2 = span.2.max(since.2);
                if refine && (i + 1) % (per_batch / 10).max(1) == 0 {
                    eprintln!(
                        "batch {batch}, {} %: step {}, N = {}, closest gap {closest:.4} nm, {} rebuilds, N in [{}, {}] since the last report, {:.0} s",
                        (i + 1) * 100 / per_batch,
                        sim.state_view().steps,
                        sim.options().points,
                        span.0,
                        span.1,
                        span.2,
                        started.elapsed().as_secs_f64()
                    );
                    span = (0, usize::MAX, 0);
                }
                let [d, _, phi0, phi1] = relative(&sim);
                for b in bins(d, phi0, phi1).into_iter().flatten() {
                    h[b] += 1.0 / per_batch as f64;
                }
                for (s, v) in series
                    .iter_mut()
                    .zip([d - 2.0 * RADIUS, phi0.cos(), phi1.cos()])
                {
                    s.push(v);
                }
            }
            if refine {
                eprintln!("batch {batch} fractions {h:?}");
            }
            h
        })
        .collect();
    (fractions, series)
}

/// [`Simulation::refine`] or [`Simulation::adapt`].
type Rebuild = fn(&mut Simulation) -> Result<Option<usize>, janus::Error>;

fn check(batch_ns: f64, batches: usize, options: Options, rebuild: Option<Rebuild>, dt: f64) {
    let (fractions, series) = sample(20.0, batch_ns, batches, options, rebuild, dt);
    let tau = series.map(|s| autocorrelation_time(&s) * THIN as f64 * dt);
    println!(
        "autocorrelation times (gap, cos phi_0, cos phi_1) {tau:.2?} ns, batches of {batch_ns} ns"
    );
    for t in tau {
        assert!(batch_ns >= 5.0 * t, "batches of {batch_ns} ns, tau {t} ns");
    }
    judge(&fractions);
}

/// The bound on the gap bins' `sum z^2` for `batches` batches (module doc):
/// each `z` is Student's t with `nu = batches - 1` degrees of freedom, `z^2`
/// of mean `nu / (nu - 2)` and variance `2 nu^2 (nu - 1) / ((nu - 2)^2 (nu -
/// 4))`; the sum over the gap bins (taken as independent) at most three
/// standard deviations above its mean, rounded down: 24 for 10 batches, 33
/// for 7, 44 for 6; `None` below 6 (the variance is infinite for `nu <= 4`).
fn gap_chi2_bound(batches: usize) -> Option<f64> {
    if batches < 6 {
        return None;
    }
    let nu = (batches - 1) as f64;
    let bins = (GAP_EDGES.len() - 1) as f64;
    let mean = nu / (nu - 2.0);
    let var = 2.0 * nu * nu * (nu - 1.0) / ((nu - 2.0).powi(2) * (nu - 4.0));
    Some((bins * mean + 3.0 * (bins * var).sqrt()).floor())
}

/// Every bin's batch mean against the Boltzmann probability (module doc)
/// and the gap bins' `sum z^2` against [`gap_chi2_bound`] (with fewer than
/// 6 batches, only printed).
fn judge(fractions: &[Vec<f64>]) {
    let fine = boltzmann(2, 6);
    let coarse = boltzmann(1, 4);
    let (mut chi2, mut chi2_gap) = (0.0, 0.0);
    let mut failed = vec![];
    for b in 0..BINS {
        let (mean, se) = mean_and_error(fractions, b);
        let quadrature = (fine[b] - coarse[b]).abs();
        let bound = 5.0 * se + quadrature + 0.03 * fine[b];
        let z2 = ((mean - fine[b]) / se).powi(2);
        chi2 += z2;
        if b < GAP_EDGES.len() - 1 {
            chi2_gap += z2;
        }
        println!(
            "bin {b:2}: sampled {mean:.4} (se {se:.4}), Boltzmann {:.4} (quadrature {quadrature:.1e})",
            fine[b]
        );
        if fine[b] < 0.02 || (mean - fine[b]).abs() > bound {
            failed.push(b);
        }
    }
    let limit = gap_chi2_bound(fractions.len());
    println!(
        "{} batches; sum of z^2 over {BINS} bins: {chi2:.1}, over the gap bins: {chi2_gap:.1} (bound {limit:?})",
        fractions.len()
    );
    assert!(failed.is_empty(), "bins too rare or off: {failed:?}");
    if let Some(limit) = limit {
        assert!(chi2_gap <= limit, "gap bins: sum of z^2 {chi2_gap}");
    }
}

/// 10 batches of 100 ns (100 000 steps, about 50 s; the correlation times
/// are about 0.8 ns for the gap, 7 to 11 ns for the angles). A run ten
/// times longer was refused twice, at `N = 16` and at `N = 24`, before its
/// millionth step: the pair reached a gap where the discretised symmetric
/// `P M P` has a negative eigenvalue for some orientations (scanned over 64
/// orientations: at gaps up to 0.05 nm at `N = 16`, up to 0.03 nm at
/// `N = 24`; README). With the knob and refine (the next test) it was not
/// refused, but reached `N = 206` at a gap of 0.0055 nm and finished only
/// 2 batches in 56 min; with the knob and adapt (the one after) it
/// finished, 619 s, and passed (README).
#[test]
fn a_pair_samples_the_boltzmann_distribution() {
    check(100.0, 10, options(1), None, DT);
}

/// The run ten times longer (1 000 000 steps: 10 batches of 1000 ns; the
/// environment's `JANUS_LONG_BATCHES` sets fewer), with the accuracy knob
/// at 1e-3 (GMRES 1e-7) and [`Simulation::refine`] before every step, so
/// that the points follow the pair's closest gap. Not in CI (`cargo test
/// --release -p janus --test brownian_boltzmann -- --ignored --nocapture`);
/// its result is in the README's thermal section.
#[test]
#[ignore = "1 000 000 thermal steps: run by hand"]
fn a_pair_samples_the_boltzmann_distribution_ten_times_longer_with_refine() {
    let options = Options {
        accuracy: Some(Accuracy {
            tolerance: 1e-3,
            design_gap: None,
        }),
        ..options(1)
    };
    let batches = std::env::var("JANUS_LONG_BATCHES").map_or(10, |b| b.parse().unwrap());
    check(1000.0, batches, options, Some(Simulation::refine), DT);
}

/// [`a_pair_samples_the_boltzmann_distribution_ten_times_longer_with_refine`]
/// with [`Simulation::adapt`] before every step instead: the points rise as
/// the pair closes and fall again as it opens (README's thermal section has
/// its result). Not in CI (`cargo test --release -p janus --test
/// brownian_boltzmann -- --ignored --nocapture ..._with_adapt`; the
/// environment's `JANUS_LONG_BATCHES` sets fewer batches, `JANUS_LONG_DT`
/// another time step, ns, `JANUS_LONG_TOL` another tolerance). Measured: 619 s
/// at `nice 19` beside another job, `N` between 10 and 206, 15 473
/// rebuilds; every bin within its bound, the gap bins' sum of squared
/// z-scores 21.1 (bound 24), the closest gap bin 3.4 standard errors high.
#[test]
#[ignore = "1 000 000 thermal steps: run by hand"]
fn a_pair_samples_the_boltzmann_distribution_ten_times_longer_with_adapt() {
    let tolerance = std::env::var("JANUS_LONG_TOL").map_or(1e-3, |t| t.parse().unwrap());
    let options = Options {
        accuracy: Some(Accuracy {
            tolerance,
            design_gap: None,
        }),
        ..options(1)
    };
    let batches = std::env::var("JANUS_LONG_BATCHES").map_or(10, |b| b.parse().unwrap());
    let dt = std::env::var("JANUS_LONG_DT").map_or(DT, |t| t.parse().unwrap());
    check(1000.0, batches, options, Some(Simulation::adapt), dt);
}

/// [`Simulation::adapt`] on the thermal pair keeps the run reproducible: 3000
/// steps with `adapt` before each (the points both rising and falling)
/// repeat bit for bit, and a simulation created at step 1500's state and
/// design gap continues the run bit for bit (the noise's stream is a
/// function of the seed and the step count, which the rebuilds keep).
#[test]
fn adapting_a_thermal_pair_is_reproducible_and_resumable() {
    let options = Options {
        accuracy: Some(Accuracy {
            tolerance: 1e-3,
            design_gap: None,
        }),
        ..options(7)
    };
    let bits = |sim: &Simulation| {
        let s = sim.state_view();
        let all = s.x.iter().chain(s.y).chain(s.theta);
        all.map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    // `steps` steps with adapt before each; the points after each rebuild
    let run = |sim: &mut Simulation, steps: usize| {
        let mut points = vec![];
        for _ in 0..steps {
            if let Some(n) = sim.adapt().unwrap() {
                points.push(n);
            }
            set_spring(sim);
            sim.step(DT).unwrap();
        }
        points
    };
    let start = || pair(2.0 * RADIUS + 0.6, PI / 2.0, PI / 2.0, KBT, options);
    let mut a = start();
    let first = run(&mut a, 1500);
    let middle = (a.state(), *a.options());
    let second = run(&mut a, 1500);
    let rose = |p: &[usize]| p.windows(2).any(|w| w[1] > w[0]);
    let fell = |p: &[usize]| p.windows(2).any(|w| w[1] < w[0]);
    let all = [first.clone(), second.clone()].concat();
    assert!(
        rose(&all) && fell(&all),
        "points after each rebuild {all:?}"
    );
    let mut b = start();
    assert_eq!(run(&mut b, 3000), all);
    assert_eq!(bits(&a), bits(&b), "repeated bit for bit");
    let (state, o) = middle;
    let [x, y, theta] = [&state.x, &state.y, &state.theta];
    let particles = Particles {
        x,
        y,
        theta,
        b: &[1.0, 1.0],
        radius: &[RADIUS, RADIUS],
    };
    let mut c = Simulation::new(params(KBT), o, Flow::None, particles).unwrap();
    c.set_state(&state).unwrap();
    assert_eq!(c.options(), &o, "the same points at the same design gap");
    assert_eq!(run(&mut c, 1500), second);
    assert_eq!(bits(&a), bits(&c), "resumed bit for bit");
}

/// The statistics of [`a_pair_samples_the_boltzmann_distribution_ten_times_longer_with_refine`]
/// from its stderr (the file `JANUS_LONG_LOG`), for a run stopped before
/// its last batch: the batches it finished, judged as the test judges
/// them (the gap bins' sum only from 6 batches on). The batches' length (1000 ns) is more than 90 times
/// the longest correlation time the CI run measured (11 ns); the log does
/// not hold the series to measure it again.
#[test]
#[ignore = "reads the log of the long run"]
fn the_long_runs_log_samples_the_boltzmann_distribution() {
    let path = std::env::var("JANUS_LONG_LOG").expect("JANUS_LONG_LOG: the long run's stderr");
    let log = std::fs::read_to_string(path).unwrap();
    let fractions: Vec<Vec<f64>> = log
        .lines()
        .filter_map(|l| l.split_once(" fractions ["))
        .map(|(_, list)| {
            list.trim_end_matches(']')
                .split(", ")
                .map(|v| v.parse().unwrap())
                .collect()
        })
        .collect();
    judge(&fractions);
}
