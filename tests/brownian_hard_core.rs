//! The hard core of the thermal step (issue 16; `Params::contact_gap`, the
//! module doc of `janus::simulation::step`): with the temperature on, a move
//! that would bring a pair closer than the contact gap (or into overlap) is
//! rejected — the particles stay where they are and time advances.
//!
//! The rule is the Metropolis one for a hard core: a rejected move counts as
//! a stay, it is not redrawn. For a symmetric proposal it keeps the
//! equilibrium density exactly, up to the wall; redrawing until a move is
//! accepted instead would deplete the density within about one step's
//! displacement of the wall (the chain's transition density would be the
//! proposal's divided by its acceptance probability, which falls to 1/2 at
//! the wall).
//!
//! The tests: two disks with only a host-side force on their gap (the
//! hydrophobic, repulsion and hydrodynamic interactions off: the mobility is
//! the isolated disks', constant, so the noise needs no drift), the hard
//! core at `g = delta` = 0.5 nm, and the gap's density
//! `p(g) ~ (2c + g) exp(-U(g) / kBT)` for `g >= delta`, zero below (the
//! factor `2c + g = d` is the polar Jacobian of the relative position); its
//! bins are integrated by the midpoint rule, in closed form but for that.
//!
//! - *The free wall*: a spring `U = (k/2) (g - g_s)^2` for `g > g_s` = 1 nm
//!   and nothing below: between `delta` and `g_s` the pair diffuses freely
//!   and the proposal is symmetric where it meets the wall.
//! - *A force on the wall*: a constant 20 pN pressing the pair together,
//!   `U = F g` (the density's scale `kBT / F` = 0.21 nm): the proposal is
//!   Euler–Maruyama's, not symmetric, where the rule rejects. The error of
//!   rejection schemes at such a wall can be `O(dt^{1/2})`; measured here
//!   at `dt` = 0.01 and 0.0025 ns (10 000 ns each, one run each) the three
//!   bins within 0.1 nm of the wall agree with the density within 0.5 %
//!   and 0.8 %, the open bin beyond 1.3 nm within 5.5 % (its sampling
//!   error): no boundary layer above the sampling error.
//!
//! Statistics: batch means, 40 batches of 250 ns (1 000 000 steps, about
//! 4 s), each at least 5 integrated autocorrelation times of the gap long
//! (asserted; about 1.4 ns); each bin's batch mean within 5 standard errors
//! (Student's t, 39 degrees of freedom: two-sided probability about 1e-5
//! per bin) plus 3 % of the probability for Euler–Maruyama's bias: in the
//! spring `O(lambda dt)` with `lambda = 2 m k` (the relative mobility `2 m`,
//! `m = (1/2 - ln c) / (4 pi mu)` = 0.022 nm/(pN ns), times the spring's
//! 30 pN/nm: 1.3 % at `dt` = 0.01 ns); at the pressed wall measured (above)
//! within 0.5 %. No sum of `z^2` over the bins: neighbouring
//! bins move together (one excursion of the gap fills several), so the
//! sum's spread is not that of independent bins. In the free wall's test
//! the two bins next to the wall are each about 0.8 steps' relative
//! displacement (`sqrt(2 (2 m kBT)
//! dt)` = 0.060 nm per component) wide: a wall rule that depletes or piles
//! up density there
//! moves them. Measured with an independent model of the same chain (numpy,
//! 20 000 walkers, the end gap checked): the stay rule gives 0.0448 in the
//! first bin (equilibrium 0.0447), the redraw rule 0.0302, about 12 of this
//! run's standard errors (0.0012) below. Measured with the kernel over 32
//! seeds (`JANUS_HARD_CORE_SEED` sets this test's; 1 by default), 1 000 000
//! steps each: the first bin's mean 0.0451, its spread between seeds 0.0011
//! (0.0432 to 0.0485); every other bin's mean within 2 % of equilibrium.

mod batch_means;

use batch_means::{autocorrelation_time, mean_and_error};
use janus::external::ExternalView;
use janus::flow::Flow;
use janus::simulation::{Effects, Options, Particles, Simulation};
use janus::Params;

const KBT: f64 = 4.11;
const RADIUS: f64 = 1.25;
/// The hard core `delta`, nm.
const CONTACT_GAP: f64 = 0.5;
/// The spring's start `g_s` (nm) and stiffness `k` (pN/nm).
const SPRING_GAP: f64 = 1.0;
const SPRING: f64 = 30.0;
/// The force pressing the pair on the wall, pN.
const PRESS: f64 = 20.0;
const DT: f64 = 0.01;
/// Samples every `THIN` steps.
const THIN: usize = 10;

/// A host force on the pair's gap: its energy `U(g)` (pN nm), the force
/// `-U'(g)` pulling the two together (pN), and the bins' edges (nm; the
/// last bin open).
struct Setting {
    energy: fn(f64) -> f64,
    pull: fn(f64) -> f64,
    edges: &'static [f64],
}

/// The free wall (module doc): the spring beyond 1 nm; the last bin's
/// probability is 4e-3.
const FREE_WALL: Setting = Setting {
    energy: |g| 0.5 * SPRING * (g - SPRING_GAP).max(0.0).powi(2),
    pull: |g| SPRING * (g - SPRING_GAP).max(0.0),
    edges: &[0.5, 0.55, 0.6, 0.7, 0.85, 1.0, 1.2, 1.5, 2.0, f64::INFINITY],
};

/// The pressed wall (module doc): 20 pN at every gap.
const PRESSED_WALL: Setting = Setting {
    energy: |g| PRESS * g,
    pull: |_| PRESS,
    edges: &[0.5, 0.52, 0.55, 0.6, 0.7, 0.85, 1.0, 1.3, f64::INFINITY],
};

/// The free pair: no forces of the kernel's, no hydrodynamics.
fn pair(gap: f64, seed: u64, contact_gap: f64) -> Simulation {
    let params = Params {
        kbt: KBT,
        contact_gap,
        ..Params::default()
    };
    let options = Options {
        thermal_seed: seed,
        effects: Effects {
            hydrophobic: false,
            repulsion: false,
            hydrodynamics: false,
        },
        ..Options::default()
    };
    pair_with(gap, params, options)
}

/// Two b = 1 disks on the x axis `gap` apart.
fn pair_with(gap: f64, params: Params, options: Options) -> Simulation {
    let (x, y, theta) = ([0.0, 2.0 * RADIUS + gap], [0.0, 0.0], [0.0, 0.0]);
    let particles = Particles {
        x: &x,
        y: &y,
        theta: &theta,
        b: &[1.0, 1.0],
        radius: &[RADIUS, RADIUS],
    };
    Simulation::new(params, options, Flow::None, particles).unwrap()
}

/// The gap and the unit vector from disk 0 to disk 1.
fn gap(sim: &Simulation) -> (f64, [f64; 2]) {
    let s = sim.state_view();
    let (dx, dy) = (s.x[1] - s.x[0], s.y[1] - s.y[0]);
    let d = dx.hypot(dy);
    (d - 2.0 * RADIUS, [dx / d, dy / d])
}

/// One thermal step of `dt` with the host force `pull` (pN, pulling the
/// two together along their line of centres) set for the current state;
/// whether the hard core rejected it.
fn step(sim: &mut Simulation, pull: fn(f64) -> f64, dt: f64) -> bool {
    let (g, [ux, uy]) = gap(sim);
    let f = pull(g);
    let external = ExternalView {
        fx: &[f * ux, -f * ux],
        fy: &[f * uy, -f * uy],
        torque: &[0.0, 0.0],
    };
    sim.set_external_forces(external).unwrap();
    sim.step(dt).unwrap().rejected
}

fn bin(edges: &[f64], g: f64) -> Option<usize> {
    edges.windows(2).position(|w| g >= w[0] && g < w[1])
}

/// The equilibrium probability of every bin: the density of the module doc
/// by the midpoint rule, 1e-5 nm apart up to a gap of 6 nm (where either
/// energy exceeds 18 kBT).
fn equilibrium(s: &Setting) -> Vec<f64> {
    let h = 1e-5;
    let mut p = vec![0.0; s.edges.len() - 1];
    let nodes = ((6.0 - CONTACT_GAP) / h).round() as usize;
    for k in 0..nodes {
        let g = CONTACT_GAP + (k as f64 + 0.5) * h;
        p[bin(s.edges, g).unwrap()] += (2.0 * RADIUS + g) * (-(s.energy)(g) / KBT).exp();
    }
    let total: f64 = p.iter().sum();
    p.iter_mut().for_each(|v| *v /= total);
    p
}

/// The run of the module doc for `setting`: 20 ns of burn-in, 40 batches of
/// 250 ns at `dt` = 0.01 ns from a gap of 0.8 nm (the seed from
/// `JANUS_HARD_CORE_SEED`, default 1); asserts the batches' length, that
/// the wall was met, and every bin against its bound.
fn check(setting: &Setting) {
    let (burn_ns, batch_ns, batches) = (20.0, 250.0, 40);
    let seed = std::env::var("JANUS_HARD_CORE_SEED").map_or(1, |s| s.parse().unwrap());
    let mut sim = pair(0.8, seed, CONTACT_GAP);
    let bins = setting.edges.len() - 1;
    let (mut rejected, mut steps) = (0usize, 0usize);
    for _ in 0..(burn_ns / DT).round() as usize {
        step(&mut sim, setting.pull, DT);
    }
    let per_batch = (batch_ns / DT).round() as usize / THIN;
    let mut series = vec![];
    let fractions: Vec<Vec<f64>> = (0..batches)
        .map(|_| {
            let mut h = vec![0.0; bins];
            for _ in 0..per_batch {
                for _ in 0..THIN {
                    rejected += step(&mut sim, setting.pull, DT) as usize;
                    steps += 1;
                }
                let g = gap(&sim).0;
                assert!(g >= CONTACT_GAP, "gap {g} within the hard core");
                h[bin(setting.edges, g).unwrap()] += 1.0 / per_batch as f64;
                series.push(g);
            }
            h
        })
        .collect();
    let tau = autocorrelation_time(&series) * THIN as f64 * DT;
    println!("gap autocorrelation time {tau:.2} ns; {rejected} of {steps} steps rejected");
    assert!(
        batch_ns >= 5.0 * tau,
        "batches of {batch_ns} ns, tau {tau} ns"
    );
    // The wall is met: a rule that never rejected would not be tested.
    assert!(rejected * 100 > steps, "{rejected} of {steps} rejected");

    let p = equilibrium(setting);
    let mut failed = vec![];
    for (b, (&want, edge)) in p.iter().zip(setting.edges.windows(2)).enumerate() {
        let (mean, se) = mean_and_error(&fractions, b);
        println!(
            "gaps [{}, {}): sampled {mean:.4} (se {se:.4}), equilibrium {want:.4}",
            edge[0], edge[1]
        );
        if (mean - want).abs() > 5.0 * se + 0.03 * want {
            failed.push(b);
        }
    }
    assert!(failed.is_empty(), "bins off: {failed:?}");
}

#[test]
fn a_free_pair_with_a_hard_core_samples_its_equilibrium() {
    check(&FREE_WALL);
}

#[test]
fn a_pair_pressed_on_the_hard_core_samples_its_equilibrium() {
    check(&PRESSED_WALL);
}

/// A pair that starts within the hard core (gap 0.3 nm against 0.5): every
/// rejected step keeps positions and angles bit for bit and advances the
/// time and the count; no accepted step ends closer than the smaller of the
/// gap before and the contact gap; the pair leaves the core and is not
/// stuck. With the temperature off the contact gap changes nothing: the
/// deterministic step is bit for bit the one without it.
#[test]
fn rejected_moves_keep_the_configuration_and_a_pair_within_the_core_only_separates() {
    let mut sim = pair(0.3, 7, CONTACT_GAP);
    let mut rejected = 0;
    for _ in 0..2000 {
        let s = sim.state_view();
        let (x, y, theta, time, steps) = (
            s.x.to_vec(),
            s.y.to_vec(),
            s.theta.to_vec(),
            s.time,
            s.steps,
        );
        let g0 = gap(&sim).0;
        let r = step(&mut sim, FREE_WALL.pull, DT);
        let s = sim.state_view();
        assert_eq!((s.time, s.steps), (time + DT, steps + 1));
        match r {
            true => {
                assert_eq!((s.x, s.y, s.theta), (&x[..], &y[..], &theta[..]));
                rejected += 1;
            }
            false => assert!(
                gap(&sim).0 >= g0.min(CONTACT_GAP),
                "{g0} -> {}",
                gap(&sim).0
            ),
        }
    }
    assert!(rejected > 0);
    assert!(gap(&sim).0 >= CONTACT_GAP, "gap {}", gap(&sim).0);

    let deterministic = |contact_gap: f64| {
        let params = Params {
            contact_gap,
            ..Params::default()
        };
        let mut sim = pair_with(0.3, params, Options::default());
        for _ in 0..3 {
            assert!(!sim.step(0.2).unwrap().rejected);
        }
        let s = sim.state_view();
        [s.x.to_vec(), s.y.to_vec(), s.theta.to_vec()]
    };
    assert_eq!(deterministic(0.0), deterministic(CONTACT_GAP));
}

/// With the contact gap at 0, a pair pressed together (a host force of
/// 40 pN along the line of centres: the gap's density `exp(-F g / kBT)`
/// has the scale 0.1 nm, so many proposals land at the wall) never comes
/// closer than the drift's clearance (`brownian::drift::rfd_clearance`,
/// 1.6e-3 nm here), below which the random finite difference's displaced
/// configurations could overlap and a step fail: 5000 steps, none refused.
#[test]
fn a_pair_pressed_together_stops_at_the_drifts_clearance() {
    let clearance = janus::brownian::drift::rfd_clearance(&[RADIUS, RADIUS]);
    assert!((clearance - 13e-4 * RADIUS).abs() < 1e-15);
    let mut sim = pair(0.05, 2, 0.0);
    let (mut closest, mut rejected) = (f64::INFINITY, 0);
    for _ in 0..5000 {
        rejected += step(&mut sim, |_| 40.0, DT) as usize;
        closest = closest.min(gap(&sim).0);
    }
    println!("closest gap {closest:.2e} nm, {rejected} of 5000 rejected");
    assert!(closest >= clearance, "closest {closest}");
    assert!(
        closest < 10.0 * clearance,
        "closest {closest}: the wall was not met"
    );
    assert!(rejected > 500, "{rejected} rejected");
}
