//! The step with the temperature on (issue 16): `Params::kbt > 0` switches
//! the step to Euler–Maruyama with the noise and drift of `janus::brownian`.
//! The temperature's range (and the radii it needs), reproducibility (same
//! seed, resumed from a state), the centre moving by the net-force modes'
//! noise alone, and a refused step leaving the state unchanged (free
//! diffusion: `tests/brownian_diffusion.rs`). `kbt = 0` giving today's results
//! bit for bit is checked by every other test (they run at the default 0).

mod common;

use common::*;
use janus::brownian::centre::centre_mobility;
use janus::brownian::stream::{fill_normal, Stream};
use janus::flow::Flow;
use janus::simulation::{Effects, Options, Particles, Simulation, State};
use janus::{Error, Params};
use std::f64::consts::PI;

const KBT: f64 = 4.11;

fn particles(c: &Config) -> Particles<'_> {
    Particles {
        x: &c.x,
        y: &c.y,
        theta: &c.theta,
        b: &c.b,
        radius: &c.radius,
    }
}

fn thermal(c: &Config, kbt: f64, seed: u64, effects: Effects) -> Simulation {
    let params = Params {
        kbt,
        ..Params::default()
    };
    let options = Options {
        thermal_seed: seed,
        effects,
        ..Options::default()
    };
    Simulation::new(params, options, Flow::None, particles(c)).unwrap()
}

fn bits(s: &State) -> Vec<u64> {
    s.x.iter()
        .chain(&s.y)
        .chain(&s.theta)
        .map(|v| v.to_bits())
        .collect()
}

fn run(sim: &mut Simulation, steps: usize) -> Vec<u64> {
    for _ in 0..steps {
        let report = sim.step(0.05).unwrap();
        let on = sim.params().kbt > 0.0;
        assert_eq!(report.thermal.is_some_and(|t| t.products >= 1), on);
    }
    bits(&sim.state())
}

#[test]
fn the_temperature_is_checked() {
    let c = pair(0.6, 0.0, PI, 1.0);
    for (kbt, what) in [
        (f64::NAN, "NonFinite"),
        (-0.1, "OutOfRange"),
        (100.5, "OutOfRange"),
    ] {
        let params = Params {
            kbt,
            ..Params::default()
        };
        let e = Simulation::new(params, Options::default(), Flow::None, particles(&c))
            .err()
            .unwrap();
        match (e, what) {
            (Error::NonFinite { what: "kbt", .. }, "NonFinite")
            | (Error::OutOfRange { what: "kbt", .. }, "OutOfRange") => {}
            (e, _) => panic!("kbt = {kbt}: {e:?}"),
        }
        let f = Simulation::footprint(&params, &Options::default(), &Flow::None, 2);
        assert!(f.is_err(), "footprint at kbt = {kbt}");
    }
    for kbt in [0.0, 100.0] {
        thermal(&c, kbt, 1, Effects::default());
    }
    // The net-force modes' mobility `(1/2 - ln c)/(4 pi mu)` needs radii
    // below e^(1/2) = 1.6487 nm: refused with the temperature on only.
    let mut large = c.clone();
    large.radius[1] = 1.65;
    let p = Params {
        kbt: KBT,
        ..Params::default()
    };
    let e = Simulation::new(p, Options::default(), Flow::None, particles(&large))
        .err()
        .unwrap();
    assert!(
        matches!(e, Error::InvalidParameter { what } if what.starts_with("kbt")),
        "{e:?}"
    );
    thermal(&large, 0.0, 1, Effects::default());
}

/// Same seed, same run bit for bit; another seed, another run; the seed
/// and the step count are the whole stream, so a state taken mid-run and
/// set into a fresh simulation continues bit for bit.
#[test]
fn thermal_runs_are_reproducible_and_resume_bit_for_bit() {
    let c = six_cluster();
    let e = Effects::default();
    let reference = run(&mut thermal(&c, KBT, 7, e), 6);
    assert_eq!(reference, run(&mut thermal(&c, KBT, 7, e), 6));
    assert_ne!(reference, run(&mut thermal(&c, KBT, 8, e), 6));
    let mut first = thermal(&c, KBT, 7, e);
    run(&mut first, 3);
    let mid = first.state();
    let mut resumed = thermal(&c, KBT, 7, e);
    resumed.set_state(&mid).unwrap();
    assert_eq!(resumed.steps(), 3);
    assert_eq!(reference, run(&mut resumed, 3));
    // The noise moves the particles: the deterministic run differs.
    assert_ne!(reference, run(&mut thermal(&c, 0.0, 7, e), 6));
}

/// Without forces the displacement is `dt (D + U)`: `D` and the square
/// root's part of `U` have zero mean over the particles (`P`'s range), so
/// the mean centre moves by the net-force modes' noise alone, `sqrt(2 kBT m
/// dt)` times the mean of the step's normals `W_x` (and `W_y`), to
/// round-off; each particle moves by about `sqrt(2 kBT m_rel dt)`.
#[test]
fn the_mean_centre_moves_by_its_own_noise() {
    let c = six_cluster();
    let none = Effects {
        hydrophobic: false,
        repulsion: false,
        hydrodynamics: true,
    };
    let (seed, steps, dt) = (3, 4, 0.05);
    let mut sim = thermal(&c, KBT, seed, none);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let m = centre_mobility(&c.radius, 1.0).unwrap();
    let mut centre = [mean(&c.x), mean(&c.y)];
    let mut w = vec![0.0; 18];
    for step in 0..steps {
        fill_normal(seed, step, Stream::Noise, &mut w);
        for (k, q) in centre.iter_mut().enumerate() {
            *q += (2.0 * KBT * m * dt).sqrt() * mean(&w[6 * k..6 * (k + 1)]);
        }
    }
    run(&mut sim, steps as usize);
    let s = sim.state();
    let moved =
        s.x.iter()
            .zip(&c.x)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
    // sqrt(2 kBT m dt) with m ~ 0.02 nm/(pN ns): 0.09 nm per step.
    assert!(moved > 0.01, "moved {moved}");
    // Round-off of sums of O(1) coordinates over O(10) operations.
    for (got, want) in [mean(&s.x), mean(&s.y)].into_iter().zip(centre) {
        assert!((got - want).abs() < 1e-13, "centre {got}, want {want}");
    }
}

/// A thermal move that would carry particles through each other (here: the
/// noise of a huge step, relative displacements of `sqrt(2 kBT m dt)` ~
/// 40 nm, in a cluster) is not an error but rejected by the hard core
/// (`Params::contact_gap`, the module doc of `simulation::step`): positions
/// and angles stay bit for bit, time and the step count advance, the report
/// says so; a small step then moves the particles.
#[test]
fn a_thermal_move_through_a_neighbour_is_rejected() {
    let c = six_cluster();
    let mut rejected = 0;
    for seed in 0..4 {
        let mut sim = thermal(&c, 100.0, seed, Effects::default());
        let before = bits(&sim.state());
        let report = sim.step(500.0).unwrap();
        assert_eq!(report.rejected, bits(&sim.state()) == before, "seed {seed}");
        if report.rejected {
            assert_eq!((sim.steps(), sim.state().time), (1, 500.0));
            rejected += 1;
            assert!(!sim.step(1e-4).unwrap().rejected);
            assert_ne!(bits(&sim.state()), before);
        }
    }
    assert!(rejected >= 3, "rejected {rejected} of 4");
}

fn bounded(c: &Config, sqrt_max_products: usize) -> Result<Simulation, Error> {
    let params = Params {
        kbt: KBT,
        ..Params::default()
    };
    let options = Options {
        thermal_seed: 5,
        sqrt_max_products,
        ..Options::default()
    };
    Simulation::new(params, options, Flow::None, particles(c))
}

/// `Options::sqrt_max_products` in `[1, 1000]`: 0 and 1001 refused at
/// creation (and by the size query), naming it; the bounds accepted.
#[test]
fn the_square_roots_bound_is_checked() {
    let c = six_cluster();
    for max in [0, 1001, usize::MAX] {
        let e = bounded(&c, max).err().unwrap();
        assert!(
            matches!(e, Error::OutOfRange { what: "sqrt_max_products", value, .. } if value == max as f64),
            "{max}: {e:?}"
        );
        let options = Options {
            sqrt_max_products: max,
            ..Options::default()
        };
        let p = Params {
            kbt: KBT,
            ..Params::default()
        };
        assert!(Simulation::footprint(&p, &options, &Flow::None, 6).is_err());
    }
    for max in [1, 1000] {
        bounded(&c, max).unwrap();
    }
}

/// A real step whose Lanczos square root needs more products than the
/// option allows (six disks take 17 at the default options; the bound here
/// is 4) is refused as `SquareRootNoConvergence { products: 4, .. }`, with
/// the message naming the products and the tolerance, and changes nothing:
/// the state taken after the refusal (positions, time, step count, the AB2
/// history: the stream is `(seed, steps)`) and continued at the default
/// bound equals the run that was never refused, bit for bit.
#[test]
fn a_square_root_beyond_its_bound_refuses_the_step_and_changes_nothing() {
    let c = six_cluster();
    let mut reference = bounded(&c, 100).unwrap();
    let products = reference.step(0.05).unwrap().thermal.unwrap().products;
    assert!(products > 4, "the first step's square root took {products}");
    let after_one = reference.state();
    reference.step(0.05).unwrap();

    let mut short = bounded(&c, 100).unwrap();
    short.step(0.05).unwrap();
    let mut short = {
        let mut s = bounded(&c, 4).unwrap();
        s.set_state(&short.state()).unwrap();
        s
    };
    let e = short.step(0.05).err().unwrap();
    let Error::SquareRootNoConvergence {
        products: 4,
        change,
        tolerance,
    } = e
    else {
        panic!("expected SquareRootNoConvergence after 4 products: {e:?}");
    };
    assert!(change > tolerance, "change {change}, tolerance {tolerance}");
    let message = e.to_string();
    assert!(
        message.contains("did not converge") && message.contains("after 4 mobility products"),
        "{message}"
    );
    assert_eq!(short.state(), after_one);
    assert_eq!(short.steps(), 1);

    let mut resumed = bounded(&c, 100).unwrap();
    resumed.set_state(&short.state()).unwrap();
    resumed.step(0.05).unwrap();
    assert_eq!(bits(&resumed.state()), bits(&reference.state()));
    assert_eq!(resumed.state(), reference.state());
}

/// A pair 0.05 nm apart at `N = 16` with the default GMRES tolerance: the
/// symmetrised discretised `P M P` has a negative eigenvalue that the first
/// step's Krylov space finds (at the default seed 16, for every one of 8 x 8
/// orientations scanned; not for every seed), and the step is refused as
/// `IndefiniteMobility`, naming the closest pair, its gap and the remedies,
/// the state unchanged; the remedy named, the accuracy knob (here at 1e-2,
/// which picks `N = 48` for this gap), steps.
#[test]
fn an_indefinite_projected_mobility_names_the_pair_and_the_remedy() {
    let c = pair(0.05, 0.0, 0.0, 1.0);
    let mut sim = thermal(&c, KBT, 16, Effects::default());
    let before = sim.state();
    let e = sim.step(1e-4).err().unwrap();
    let Error::IndefiniteMobility {
        pair: Some((0, 1, gap)),
    } = e
    else {
        panic!("expected IndefiniteMobility naming disks 0 and 1: {e:?}");
    };
    assert!((gap - 0.05).abs() < 1e-12, "gap {gap}");
    let message = e.to_string();
    for part in [
        "negative eigenvalue",
        "disks 0 and 1, gap 5.00e-2 nm",
        "raise the points per particle N or use the accuracy knob with refine",
    ] {
        assert!(message.contains(part), "{message}");
    }
    assert_eq!(sim.state(), before);
    let options = Options {
        accuracy: Some(janus::Accuracy {
            tolerance: 1e-2,
            design_gap: None,
        }),
        ..Options::default()
    };
    let params = Params {
        kbt: KBT,
        ..Params::default()
    };
    let mut knob = Simulation::new(params, options, Flow::None, particles(&c)).unwrap();
    knob.step(1e-4).unwrap();
}
