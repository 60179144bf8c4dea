//! Configurations and helpers shared by the integration tests.
#![allow(dead_code)]

use janus::geometry::Disks;
use janus::simulation::DEFAULT_SERIES_TOL;
use janus::solve::GmresParams;
use janus::yukawa::{hydrophobic_forces, ForceWorkspace, ScreenedLaplace, VALUES_PER_DISK as V};
use janus::Params;

/// A configuration of disks with their shifts `b`.
#[derive(Debug, Clone)]
pub struct Config {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
    pub radius: Vec<f64>,
    pub b: Vec<f64>,
}

impl Config {
    pub fn disks(&self) -> Disks<'_> {
        Disks {
            x: &self.x,
            y: &self.y,
            theta: &self.theta,
            radius: &self.radius,
        }
    }

    /// The disks with their shifts, as `Simulation::new` takes them.
    pub fn particles(&self) -> janus::simulation::Particles<'_> {
        janus::simulation::Particles {
            x: &self.x,
            y: &self.y,
            theta: &self.theta,
            b: &self.b,
            radius: &self.radius,
        }
    }

    pub fn len(&self) -> usize {
        self.x.len()
    }

    pub fn min_gap(&self) -> f64 {
        self.disks().min_gap()
    }
}

/// The configuration of a scene run's checkpoint (`benches/data/*.toml`).
pub fn from_checkpoint(file: &str) -> Config {
    let cp = janus_scene::checkpoint::Checkpoint::read(std::path::Path::new(file)).unwrap();
    Config {
        x: cp.state.x,
        y: cp.state.y,
        theta: cp.state.theta,
        radius: cp.radius,
        b: cp.b,
    }
}

/// Two disks of radius 1.25 with surface gap `gap`, directors `t0, t1`.
pub fn pair(gap: f64, t0: f64, t1: f64, b: f64) -> Config {
    Config {
        x: vec![0.0, 2.5 + gap],
        y: vec![0.0, 0.0],
        theta: vec![t0, t1],
        radius: vec![1.25; 2],
        b: vec![b; 2],
    }
}

/// Six disks of radius 1.25: one in the middle, five around it, irregular,
/// surface gaps between 0.6 and about 1.6 nm; mixed directors and shifts.
pub fn six_cluster() -> Config {
    let mut x = vec![0.0];
    let mut y = vec![0.0];
    let radii = [3.1, 3.25, 3.4, 3.15, 3.3];
    let offsets = [0.0, 0.15, -0.1, 0.05, -0.12];
    for (k, r) in radii.iter().enumerate() {
        let a = 2.0 * std::f64::consts::PI * k as f64 / 5.0 + offsets[k];
        x.push(r * a.cos());
        y.push(r * a.sin());
    }
    let c = Config {
        x,
        y,
        theta: vec![0.3, 2.0, -1.0, 3.5, 0.9, -2.6],
        radius: vec![1.25; 6],
        b: vec![1.0, 1.0, 0.0, 2.0, 1.0, 0.5],
    };
    assert!(c.min_gap() >= 0.6 - 1e-12, "gap {}", c.min_gap());
    c
}

/// Hydrophobic forces, torques and energy of a configuration.
#[derive(Debug, Clone)]
pub struct Hydrophobic {
    pub fx: Vec<f64>,
    pub fy: Vec<f64>,
    pub torque: Vec<f64>,
    pub energy: f64,
    pub iterations: usize,
}

pub fn tight() -> GmresParams {
    GmresParams {
        tol: 1e-14,
        ..GmresParams::default()
    }
}

pub fn hydrophobic(c: &Config, n: usize, params: &Params, gmres: GmresParams) -> Hydrophobic {
    let mut s = ScreenedLaplace::new(n, c.len(), gmres).unwrap();
    let info = s.solve(&c.disks(), &c.b, params.rho).unwrap();
    let mut out = vec![0.0; V * c.len()];
    let mut work = ForceWorkspace::new(n, c.len(), DEFAULT_SERIES_TOL).unwrap();
    hydrophobic_forces(&s, params.gamma, &mut work, &mut out).unwrap();
    Hydrophobic {
        fx: out.iter().step_by(V).copied().collect(),
        fy: out.iter().skip(1).step_by(V).copied().collect(),
        torque: out.iter().skip(2).step_by(V).copied().collect(),
        energy: out.iter().skip(3).step_by(V).sum(),
        iterations: info.iterations,
    }
}

/// Largest relative difference of two force/torque sets, relative to the
/// largest force (resp. torque) magnitude of `reference`.
pub fn max_rel_diff(a: &Hydrophobic, reference: &Hydrophobic) -> f64 {
    let fscale = reference
        .fx
        .iter()
        .zip(&reference.fy)
        .map(|(x, y)| x.hypot(*y))
        .fold(0.0, f64::max);
    let tscale = reference.torque.iter().map(|t| t.abs()).fold(0.0, f64::max);
    let mut e: f64 = 0.0;
    for i in 0..a.fx.len() {
        e = e.max((a.fx[i] - reference.fx[i]).hypot(a.fy[i] - reference.fy[i]) / fscale);
        e = e.max((a.torque[i] - reference.torque[i]).abs() / tscale);
    }
    e
}

/// The positions and angles of a simulation's state, as bits: what the
/// bit-for-bit comparisons compare.
pub fn state_bits(sim: &janus::Simulation) -> Vec<u64> {
    let s = sim.state_view();
    s.x.iter()
        .chain(s.y)
        .chain(s.theta)
        .map(|v| v.to_bits())
        .collect()
}
