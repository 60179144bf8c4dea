//! Configurations and a one-call mobility solve shared by the Stokes tests.
#![allow(dead_code)] // each test binary uses part of this module

use janus::geometry::Disks;
use janus::solve::GmresParams;
use janus::stokes::{
    node_positions, solve_mobility, MobilityInfo, MobilityInput, MobilityWorkspace,
};

pub const C: f64 = 1.25;

/// A background flow `u_inf(x, y)`.
pub type Flow<'a> = &'a dyn Fn(f64, f64) -> [f64; 2];

/// Owned disk arrays, forces and torques.
#[derive(Debug, Clone)]
pub struct Scene {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
    pub radius: Vec<f64>,
    pub fx: Vec<f64>,
    pub fy: Vec<f64>,
    pub torque: Vec<f64>,
}

impl Scene {
    pub fn disks(&self) -> Disks<'_> {
        Disks {
            x: &self.x,
            y: &self.y,
            theta: &self.theta,
            radius: &self.radius,
        }
    }

    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Smallest surface gap.
    pub fn min_gap(&self) -> f64 {
        self.disks().min_gap()
    }
}

/// Six disks of radius 1.25 with surface gaps from 0.6 (three pairs) to 4.5,
/// directors and loads of no symmetry.
pub fn cluster() -> Scene {
    Scene {
        x: vec![0.0, 3.1, 1.55, 4.9, -1.85, 1.2],
        y: vec![0.0, 0.0, 2.6847, 2.75, 2.9, -3.25],
        theta: vec![0.3, -1.2, 2.5, 0.9, -2.8, 1.7],
        radius: vec![C; 6],
        fx: vec![1.0, -0.4, 0.7, -1.3, 0.2, 0.5],
        fy: vec![-0.6, 0.9, 0.3, 0.8, -1.1, 0.4],
        torque: vec![0.5, -0.8, 0.2, 1.1, -0.3, 0.6],
    }
}

/// Two disks at surface gap `gap` along the x axis, pushed together.
pub fn pair(gap: f64, theta: [f64; 2]) -> Scene {
    Scene {
        x: vec![-(C + gap / 2.0), C + gap / 2.0],
        y: vec![0.0, 0.0],
        theta: theta.to_vec(),
        radius: vec![C; 2],
        fx: vec![1.0, -1.0],
        fy: vec![0.0, 0.0],
        torque: vec![0.0, 0.0],
    }
}

/// Rigid velocities `[vx, vy, omega]` of every disk.
pub struct Motion {
    pub v: Vec<[f64; 3]>,
    pub info: MobilityInfo,
}

/// Solves the mobility problem of `scene` with `n` points per disk (mu = 1).
pub fn solve(scene: &Scene, n: usize, background: Option<Flow>) -> Motion {
    let mut ws = MobilityWorkspace::new(n, scene.len(), GmresParams::default()).unwrap();
    solve_in(&mut ws, scene, background)
}

/// As [`solve`], in a given workspace.
pub fn solve_in(ws: &mut MobilityWorkspace, scene: &Scene, background: Option<Flow>) -> Motion {
    let n = ws.n_points();
    let nb = scene.len();
    let (bx, by) = sample_at_nodes(scene, n, background);
    let input = MobilityInput {
        disks: scene.disks(),
        mu: 1.0,
        fx: &scene.fx,
        fy: &scene.fy,
        torque: &scene.torque,
        background: background.map(|_| (&bx[..], &by[..])),
    };
    let (mut vx, mut vy, mut om) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
    let info = solve_mobility(ws, &input, &mut vx, &mut vy, &mut om).unwrap();
    let v = (0..nb).map(|i| [vx[i], vy[i], om[i]]).collect();
    Motion { v, info }
}

/// The background flow sampled at the nodes (zeros without one).
pub fn sample_at_nodes(scene: &Scene, n: usize, background: Option<Flow>) -> (Vec<f64>, Vec<f64>) {
    let len = n * scene.len();
    let (mut px, mut py) = (vec![0.0; len], vec![0.0; len]);
    node_positions(&scene.disks(), n, &mut px, &mut py).unwrap();
    let (mut bx, mut by) = (vec![0.0; len], vec![0.0; len]);
    if let Some(u) = background {
        for m in 0..len {
            [bx[m], by[m]] = u(px[m], py[m]);
        }
    }
    (bx, by)
}

/// `max |a - b| / max |b|` over all velocities.
pub fn rel_err(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    diff / scale
}

/// Taylor–Green flow `V0 (-cos(x/l) sin(y/l), sin(x/l) cos(y/l))`, `V0 = 0.3`, `l = 2`.
pub fn taylor_green(x: f64, y: f64) -> [f64; 2] {
    let (sx, cx) = (x / 2.0).sin_cos();
    let (sy, cy) = (y / 2.0).sin_cos();
    [-0.3 * cx * sy, 0.3 * sx * cy]
}
