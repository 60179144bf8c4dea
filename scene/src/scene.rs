//! A scene: everything a run needs, typed and checked. Built from a TOML file
//! by [`crate::parse`]; turned into a simulation by [`crate::setup`].

use std::path::PathBuf;

use janus::simulation::interactions::Interactions;
use janus::simulation::Effects;
use janus::solve::GmresParams;
use janus::{Accuracy, Params};

/// Where the particles come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Initial {
    /// Random sequential addition in `[0, width] x [0, height]`.
    RandomBox {
        count: usize,
        width: f64,
        height: f64,
        min_gap: f64,
        seed: u64,
    },
    /// A circular bilayer vesicle, perturbed by `jitter` (nm) with `seed`
    /// ([`crate::jitter`]).
    Vesicle {
        count: usize,
        gap: f64,
        center: [f64; 2],
        jitter: f64,
        seed: u64,
    },
    /// A square lattice with directors `theta`, alternating by row when
    /// `alternate` (the striated pattern).
    Lattice {
        nx: usize,
        ny: usize,
        spacing: f64,
        theta: f64,
        alternate: bool,
    },
    /// Explicit centres and directors.
    List {
        x: Vec<f64>,
        y: Vec<f64>,
        theta: Vec<f64>,
    },
    /// The final state of an earlier run (its `b` and radii unless the scene
    /// overrides `b`).
    Checkpoint { path: PathBuf },
}

/// The particles of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct ParticleSpec {
    pub initial: Initial,
    /// Boundary shift `b` of every particle; `None` keeps a checkpoint's.
    pub b: Option<f64>,
    /// Radius `c` of every particle (ignored for checkpoints).
    pub radius: f64,
    /// Translate the configuration so that its centre of mass is the origin.
    pub recenter: bool,
}

/// The background flow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FlowSpec {
    None,
    Shear { rate: f64 },
    TaylorGreen { amplitude: f64, length: f64 },
}

/// Run length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSpec {
    /// Time step, ns.
    pub dt: f64,
    /// Total steps from `t = 0` (a resumed run stops at the same step).
    pub steps: u64,
}

/// What is written, and how often.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputSpec {
    /// Output folder; `None` means `out/<name>`.
    pub dir: Option<PathBuf>,
    /// Steps between rows of the time series, particle states and checkpoints.
    pub every: u64,
    /// Steps between snapshots (the first and last states always get one).
    pub snapshots: u64,
    /// Paint the water order parameter `u` behind the particles.
    pub field: bool,
    /// Draw streamlines of the fluid velocity.
    pub streamlines: bool,
    /// Measure the vesicle's area and length at each output step.
    pub vesicle: bool,
    /// Snapshot width in pixels.
    pub width: usize,
    /// Fixed view `[xmin, xmax, ymin, ymax]`; `None` frames the particles.
    pub view: Option<[f64; 4]>,
}

/// A whole scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub name: String,
    pub particles: ParticleSpec,
    pub params: Params,
    /// A constant external force `[fx, fy]` (pN) and torque (pN nm) on every
    /// particle, added to the computed ones by every step
    /// (`[physics] external_fx`, `external_fy`, `external_torque`; default 0).
    pub external: [f64; 3],
    pub effects: Effects,
    pub flow: FlowSpec,
    pub points: usize,
    pub gmres: GmresParams,
    /// The accuracy knob; when set the kernel picks `points`, the series
    /// tolerance and the GMRES
    /// tolerance (`[numerics] tolerance`).
    pub accuracy: Option<Accuracy>,
    /// With the knob: more points whenever a pair closes beyond what the
    /// current ones resolve (`janus::Simulation::refine`, `[numerics] refine`).
    pub refine: bool,
    /// With `refine`: fewer points again when the closest pair has opened
    /// enough (`janus::Simulation::adapt`, `[numerics] coarsen`).
    pub coarsen: bool,
    /// The seed of the thermal noise's stream, used when `[physics] kbt > 0`
    /// (`[numerics] thermal_seed`, `janus::Options::thermal_seed`).
    pub thermal_seed: u64,
    /// How both solves sum the interactions (`[numerics] interactions`,
    /// `janus::Options::interactions`).
    pub interactions: Interactions,
    /// Whether each step's solves start from the previous step's solutions
    /// (`[numerics] warm_start`, `janus::Options::warm_start`; the
    /// checkpoint keeps them, so a resume continues bit for bit).
    pub warm_start: bool,
    pub run: RunSpec,
    pub output: OutputSpec,
}

impl Scene {
    /// The output folder.
    pub fn out_dir(&self) -> PathBuf {
        self.output
            .dir
            .clone()
            .unwrap_or_else(|| PathBuf::from("out").join(&self.name))
    }
}
