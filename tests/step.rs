//! The time step (issue 3): relaxation, AB2 order, effects and their
//! counters, hard cases, resume, errors leaving the state untouched.

use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Effects, Options, Particles, Simulation};
use janus::{Error, Params};

fn simulation(
    x: &[f64],
    y: &[f64],
    theta: &[f64],
    b: f64,
    options: Options,
    flow: Flow,
) -> Simulation {
    let n = x.len();
    let (bs, rs) = (vec![b; n], vec![1.25; n]);
    let particles = Particles {
        x,
        y,
        theta,
        b: &bs,
        radius: &rs,
    };
    Simulation::new(Params::default(), options, flow, particles).unwrap()
}

fn random(n: usize, side: f64, seed: u64, options: Options, flow: Flow) -> Simulation {
    let c = random_box(n, side, side, 1.25, 0.5, seed).unwrap();
    simulation(&c.x, &c.y, &c.theta, 1.0, options, flow)
}

/// A quiescent relaxation of 20 particles, 1000 steps of dt = 0.2: the free
/// energy never rises by more than 1e-6 relative and ends clearly lower.
#[test]
fn quiescent_relaxation_lowers_the_energy() {
    let mut sim = random(20, 18.0, 7, Options::default(), Flow::None);
    let e0 = sim.dynamics().unwrap().energy.total();
    let mut prev = e0;
    let mut worst_rise: f64 = 0.0;
    for _ in 0..1000 {
        sim.step(0.2).unwrap();
        let e = sim.dynamics().unwrap().energy.total();
        worst_rise = worst_rise.max((e - prev) / prev.abs());
        prev = e;
    }
    println!("energy {e0} -> {prev}, worst relative rise {worst_rise:e}");
    assert!(worst_rise <= 1e-6, "energy rose by {worst_rise:e}");
    assert!(prev < 0.9 * e0, "energy {e0} -> {prev}");
}

/// End positions of a short run of the six-particle cluster.
fn short_run(dt: f64, t_end: f64) -> Vec<f64> {
    let x = [0.0, 3.1, 0.9, -2.6, -2.4, 1.1];
    let y = [0.0, 0.3, 3.2, 1.9, -2.2, -3.1];
    let theta = [0.3, 2.0, -1.0, 3.5, 0.9, -2.6];
    let mut sim = simulation(
        &x,
        &y,
        &theta,
        1.0,
        Options::default(),
        Flow::Shear { rate: 0.05 },
    );
    let steps = (t_end / dt).round() as usize;
    for _ in 0..steps {
        sim.step(dt).unwrap();
    }
    let s = sim.state();
    s.x.iter().chain(&s.y).chain(&s.theta).copied().collect()
}

/// AB2 is second order: halving dt cuts the error of the end positions about
/// fourfold. The error of a run with step dt is estimated by its difference to
/// the run with dt/2 (the two differ by 3/4 of the error of the coarser one).
#[test]
fn adams_bashforth_is_second_order() {
    let t = 2.0;
    let runs: Vec<Vec<f64>> = [0.2, 0.1, 0.05, 0.025]
        .iter()
        .map(|&dt| short_run(dt, t))
        .collect();
    let diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(u, v)| (u - v).abs())
            .fold(0.0, f64::max)
    };
    let d: Vec<f64> = (0..3).map(|k| diff(&runs[k], &runs[k + 1])).collect();
    println!(
        "AB2 differences {d:?}, ratios {} {}",
        d[0] / d[1],
        d[1] / d[2]
    );
    for r in [d[0] / d[1], d[1] / d[2]] {
        assert!((3.5..4.5).contains(&r), "ratio {r}");
    }
}

/// An effect that is off costs nothing: its kernels are never evaluated.
#[test]
fn effects_that_are_off_are_not_evaluated() {
    let x = [0.0, 3.0, 6.2];
    let y = [0.0, 0.5, 0.0];
    let theta = [0.0, 3.0, 1.0];
    let off = Options {
        effects: Effects {
            hydrophobic: false,
            ..Effects::default()
        },
        ..Options::default()
    };
    let mut sim = simulation(&x, &y, &theta, 1.0, off, Flow::Shear { rate: 0.1 });
    let r = sim.step(0.2).unwrap();
    assert_eq!(r.counts.screened_laplace, 0);
    assert!(r.hydrophobic.is_none());
    assert!(r.flow && r.counts.flow_samples > 0);
    assert!(r.mobility.is_some());

    let mut sim = simulation(&x, &y, &theta, 1.0, Options::default(), Flow::None);
    let r = sim.step(0.2).unwrap();
    assert!(r.counts.screened_laplace > 0 && r.hydrophobic.is_some());
    assert!(!r.flow);
    assert_eq!(r.counts.flow_samples, 0);

    // Nothing switched on: nothing moves and no kernel runs.
    let none = Options {
        effects: Effects {
            hydrophobic: false,
            repulsion: false,
            hydrodynamics: false,
        },
        ..Options::default()
    };
    let mut sim = simulation(&x, &y, &theta, 1.0, none, Flow::None);
    let r = sim.step(0.2).unwrap();
    assert_eq!(r.counts, Default::default());
    assert!(r.mobility.is_none() && !r.repulsion);
    assert_eq!(sim.state().x, x.to_vec());

    // Hydrodynamics off: isolated-disk mobility, no many-body solve.
    let free = Options {
        effects: Effects {
            hydrodynamics: false,
            ..Effects::default()
        },
        ..Options::default()
    };
    let mut sim = simulation(&x, &y, &theta, 1.0, free, Flow::None);
    let r = sim.step(0.2).unwrap();
    assert!(r.mobility.is_none() && r.counts.stokes == 0);
    assert!(sim.state().x != x.to_vec());

    // Free draining with a radius whose isolated mobility (1/2 - ln c)/(4 pi mu)
    // is not positive is refused.
    let (b, r) = ([1.0; 3], [1.25, 1.7, 1.25]);
    let particles = Particles {
        x: &x,
        y: &y,
        theta: &theta,
        b: &b,
        radius: &r,
    };
    assert!(matches!(
        Simulation::new(Params::default(), free, Flow::None, particles),
        Err(Error::InvalidParameter { .. })
    ));
}

/// Two amphiphilic particles with tails facing: attraction with repulsion on
/// settles at a finite gap; with repulsion off the step reports the overlap
/// before anything becomes NaN.
#[test]
fn attracting_pair_with_and_without_repulsion() {
    let x = [0.0, 3.5];
    let y = [0.0, 0.0];
    let theta = [0.0, std::f64::consts::PI];
    let mut sim = simulation(&x, &y, &theta, 1.0, Options::default(), Flow::None);
    let mut gaps = Vec::new();
    for _ in 0..600 {
        sim.step(0.2).unwrap();
        gaps.push(sim.disks().gap(0, 1));
    }
    let last = *gaps.last().unwrap();
    let drift = (gaps[gaps.len() - 100] - last).abs();
    println!("settled gap {last}, drift over last 100 steps {drift:e}");
    assert!(last > 0.05 && last < 0.5, "gap {last}");
    assert!(drift < 1e-4, "still moving: {drift:e}");

    // Without repulsion and with free draining the pair is driven into contact
    // in a few dozen steps, and the step reports the overlap before anything
    // becomes NaN.
    let free = Options {
        effects: Effects {
            repulsion: false,
            hydrodynamics: false,
            ..Effects::default()
        },
        ..Options::default()
    };
    let mut sim = simulation(&x, &y, &theta, 1.0, free, Flow::None);
    let mut overlap = None;
    for k in 0..1000 {
        let before = sim.state();
        match sim.step(0.2) {
            Ok(_) => {
                let s = sim.state();
                assert!(s
                    .x
                    .iter()
                    .chain(&s.y)
                    .chain(&s.theta)
                    .all(|v| v.is_finite()));
            }
            Err(e) => {
                assert_eq!(sim.state(), before, "a failed step changed the state");
                overlap = Some((k, e));
                break;
            }
        }
    }
    let (k, e) = overlap.expect("the pair never reached contact");
    println!("free draining: overlap reported at step {k}: {e}");
    assert_eq!(e, Error::Overlap { i: 0, j: 1 });

    // With hydrodynamics, lubrication slows the approach: the gap keeps
    // shrinking below 0.1 nm, never NaN. (At N = 16 the pair then lingers near
    // 0.05 nm, where N = 16 resolves the forces only to about 1e-2: README.)
    let lubricated = Options {
        effects: Effects {
            repulsion: false,
            ..Effects::default()
        },
        ..Options::default()
    };
    let mut sim = simulation(&x, &y, &theta, 1.0, lubricated, Flow::None);
    let mut gap = sim.disks().gap(0, 1);
    for _ in 0..1000 {
        sim.step(0.2).unwrap();
        let g = sim.disks().gap(0, 1);
        assert!(
            g.is_finite() && g > 0.0 && g <= gap + 1e-12,
            "gap {gap} -> {g}"
        );
        gap = g;
    }
    println!("hydrodynamics: gap after 1000 steps {gap}");
    assert!(gap < 0.1, "gap {gap}");
}

/// A run saved after k steps and resumed continues bit for bit.
#[test]
fn resume_continues_bit_for_bit() {
    let mk = || {
        random(
            8,
            12.0,
            3,
            Options::default(),
            Flow::TaylorGreen {
                amplitude: 0.1,
                length: 2.0,
            },
        )
    };
    let mut a = mk();
    for _ in 0..5 {
        a.step(0.2).unwrap();
    }
    let saved = a.state();
    for _ in 0..5 {
        a.step(0.2).unwrap();
    }
    let mut b = mk();
    b.set_state(&saved).unwrap();
    for _ in 0..5 {
        b.step(0.2).unwrap();
    }
    let (sa, sb) = (a.state(), b.state());
    for (u, v) in
        sa.x.iter()
            .chain(&sa.y)
            .chain(&sa.theta)
            .zip(sb.x.iter().chain(&sb.y).chain(&sb.theta))
    {
        assert_eq!(u.to_bits(), v.to_bits());
    }
    assert_eq!(sa, sb);
}

/// Errors leave the state exactly as it was.
#[test]
fn failed_steps_change_nothing() {
    let mut sim = random(6, 10.0, 5, Options::default(), Flow::None);
    sim.step(0.2).unwrap();
    let before = sim.state();
    for dt in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert!(sim.step(dt).is_err());
        assert_eq!(sim.state(), before);
    }
    let mut bad = before.clone();
    bad.x[1] = bad.x[0];
    bad.y[1] = bad.y[0] + 1.0;
    assert!(matches!(sim.set_state(&bad), Err(Error::Overlap { .. })));
    assert_eq!(sim.state(), before);

    let strict = Options {
        gmres: janus::solve::GmresParams {
            tol: 1e-14,
            restart: 2,
            max_iters: 2,
        },
        ..Options::default()
    };
    let s = before.clone();
    let mut sim = random(6, 10.0, 5, strict, Flow::None);
    sim.set_state(&s).unwrap();
    assert!(matches!(sim.step(0.2), Err(Error::NoConvergence { .. })));
    assert_eq!(sim.state(), s);
}
