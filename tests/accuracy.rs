//! The accuracy knob on hard cases: for requested tolerances 1e-2 to 1e-10 the
//! achieved relative error of forces/torques and of velocities, against a
//! reference at many more points and GMRES at 1e-14, stays within a small
//! factor of the request.

use janus::accuracy::dynamics_errors;
use janus::config::Configuration;
use janus::flow::Flow;
use janus::simulation::{Dynamics, Options, Simulation};
use janus::solve::GmresParams;
use janus::{Accuracy, Params};
use janus_scene::checkpoint::Checkpoint;

/// The achieved error may exceed the request by at most this factor: the
/// rule's error model has the worst measured constant, and the GMRES part
/// adds at most a quarter of the request (module doc of `janus::accuracy`).
const FACTOR: f64 = 2.0;

struct Case {
    name: &'static str,
    config: Configuration,
    b: Vec<f64>,
    params: Params,
}

impl Case {
    fn dynamics(&self, options: Options) -> (Dynamics, usize) {
        let particles = self.config.particles(&self.b);
        let mut sim = Simulation::new(self.params, options, Flow::None, particles).unwrap();
        let d = sim.dynamics().unwrap().clone();
        (d, sim.options().points)
    }
}

/// The `count` particles of a checkpoint nearest to the one with the
/// closest neighbour.
fn piece(name: &'static str, file: &str, count: usize, params: Params) -> Case {
    let cp = Checkpoint::read(std::path::Path::new(file)).unwrap();
    let (x, y) = (&cp.state.x, &cp.state.y);
    let nb = x.len();
    let dist = |i: usize, j: usize| (x[i] - x[j]).hypot(y[i] - y[j]);
    let centre = (0..nb)
        .min_by(|&i, &j| {
            let near = |k: usize| {
                (0..nb)
                    .filter(|&l| l != k)
                    .map(|l| dist(k, l))
                    .fold(f64::MAX, f64::min)
            };
            near(i).total_cmp(&near(j))
        })
        .unwrap();
    let mut order: Vec<usize> = (0..nb).collect();
    order.sort_by(|&i, &j| dist(centre, i).total_cmp(&dist(centre, j)));
    order.truncate(count);
    let pick = |v: &[f64]| order.iter().map(|&i| v[i]).collect();
    Case {
        name,
        config: Configuration {
            x: pick(x),
            y: pick(y),
            theta: pick(&cp.state.theta),
            radius: pick(&cp.radius),
        },
        b: pick(&cp.b),
        params,
    }
}

fn sweep(case: &Case, reference_points: usize) {
    let reference = Options {
        points: reference_points,
        gmres: GmresParams {
            tol: 1e-14,
            ..GmresParams::default()
        },
        ..Options::default()
    };
    let (r, _) = case.dynamics(reference);
    for tolerance in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10] {
        let options = Options {
            accuracy: Some(Accuracy {
                tolerance,
                design_gap: None,
            }),
            ..Options::default()
        };
        let (d, points) = case.dynamics(options);
        assert!(
            points < reference_points,
            "{}: reference too coarse",
            case.name
        );
        let (ef, ev) = dynamics_errors(&d, &r);
        println!("{}: tolerance {tolerance:.0e}: N = {points}, errors {ef:.1e} (forces) {ev:.1e} (velocities)", case.name);
        assert!(
            ef.max(ev) <= FACTOR * tolerance,
            "{}: tolerance {tolerance:e} gave errors {ef:e}, {ev:e} at N = {points}",
            case.name
        );
    }
}

#[test]
fn near_contact_pair() {
    let case = Case {
        name: "pair at 0.05 nm",
        config: Configuration {
            x: vec![0.0, 2.55],
            y: vec![0.0, 0.0],
            theta: vec![0.4, 2.8],
            radius: vec![1.25, 1.25],
        },
        b: vec![1.0, 1.0],
        params: Params::default(),
    };
    sweep(&case, 320);
}

#[test]
fn dense_striated_piece() {
    let case = piece(
        "striated",
        "benches/data/striated_60.toml",
        10,
        Params::default(),
    );
    sweep(&case, 192);
}

#[test]
fn relaxed_cluster_piece_at_large_screening_length() {
    let params = Params {
        rho: 125.0,
        ..Params::default()
    };
    let case = piece(
        "relaxed, rho/c = 100",
        "benches/data/relaxed_60.toml",
        12,
        params,
    );
    sweep(&case, 128);
}
