//! A scene onto the kernel: the initial particles, the flow, the options, and
//! the [`Simulation`] (fresh, or restored from a checkpoint).

use std::f64::consts::PI;

use janus::config::lattice::square_lattice;
use janus::config::random_box::random_box;
use janus::config::vesicle::vesicle;
use janus::external::ExternalView;
use janus::flow::Flow;
use janus::simulation::{Options, Particles, Simulation};
use janus::Accuracy;

use crate::checkpoint::{Checkpoint, Guess};
use crate::kernel_error::scene_error;
use crate::scene::{FlowSpec, Initial, Scene};

/// Initial particles as owned arrays.
#[derive(Debug, Clone, PartialEq)]
pub struct Start {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
    pub b: Vec<f64>,
    pub radius: Vec<f64>,
}

impl Start {
    fn uniform(c: janus::config::Configuration, b: f64) -> Start {
        Start {
            b: vec![b; c.len()],
            x: c.x,
            y: c.y,
            theta: c.theta,
            radius: c.radius,
        }
    }

    /// The reference configuration of the run that wrote `checkpoint` (its
    /// strain reference, and what its points were resolved from).
    pub fn reference_of(checkpoint: &Checkpoint) -> Start {
        Start {
            x: checkpoint.reference_x.clone(),
            y: checkpoint.reference_y.clone(),
            theta: checkpoint.state.theta.clone(),
            b: checkpoint.b.clone(),
            radius: checkpoint.radius.clone(),
        }
    }

    fn particles(&self) -> Particles<'_> {
        Particles {
            x: &self.x,
            y: &self.y,
            theta: &self.theta,
            b: &self.b,
            radius: &self.radius,
        }
    }

    /// Translates the particles so that their centre of mass is the origin.
    fn recenter(&mut self) {
        let n = self.x.len() as f64;
        let (cx, cy) = (
            self.x.iter().sum::<f64>() / n,
            self.y.iter().sum::<f64>() / n,
        );
        self.x.iter_mut().for_each(|v| *v -= cx);
        self.y.iter_mut().for_each(|v| *v -= cy);
    }
}

/// The initial particles of `scene`.
pub fn initial_particles(scene: &Scene) -> Result<Start, String> {
    let p = &scene.particles;
    let kernel = |e: janus::Error| scene_error(&e, scene);
    let b = p.b.unwrap_or(1.0);
    let mut start = match &p.initial {
        Initial::RandomBox {
            count,
            width,
            height,
            min_gap,
            seed,
        } => Start::uniform(
            random_box(*count, *width, *height, p.radius, *min_gap, *seed).map_err(kernel)?,
            b,
        ),
        Initial::Vesicle {
            count,
            gap,
            center,
            jitter,
            seed,
        } => {
            let mut c = vesicle(*count, p.radius, *gap, *center).map_err(kernel)?;
            crate::jitter::jitter(&mut c.x, &mut c.y, &mut c.theta, &c.radius, *jitter, *seed);
            Start::uniform(c, b)
        }
        Initial::Lattice {
            nx,
            ny,
            spacing,
            theta,
            alternate,
        } => {
            let director = |_: usize, iy: usize| match *alternate && iy % 2 == 1 {
                true => theta + PI,
                false => *theta,
            };
            Start::uniform(
                square_lattice(*nx, *ny, *spacing, p.radius, director).map_err(kernel)?,
                b,
            )
        }
        Initial::List { x, y, theta } => Start {
            x: x.clone(),
            y: y.clone(),
            theta: theta.clone(),
            b: vec![b; x.len()],
            radius: vec![p.radius; x.len()],
        },
        Initial::Checkpoint { path } => {
            let c = Checkpoint::read(path).map_err(|e| format!("[particles] path: {e}"))?;
            Start {
                b: p.b.map_or(c.b, |b| vec![b; c.state.x.len()]),
                x: c.state.x,
                y: c.state.y,
                theta: c.state.theta,
                radius: c.radius,
            }
        }
    };
    if p.recenter {
        start.recenter();
    }
    Ok(start)
}

/// The kernel's flow for a scene's.
pub fn kernel_flow(flow: FlowSpec) -> Flow {
    match flow {
        FlowSpec::None => Flow::None,
        FlowSpec::Shear { rate } => Flow::Shear { rate },
        FlowSpec::TaylorGreen { amplitude, length } => Flow::TaylorGreen { amplitude, length },
    }
}

/// A simulation of `scene` from `start` (its reference configuration too);
/// the error names the scene key it is about.
pub fn simulation(scene: &Scene, start: &Start) -> Result<Simulation, String> {
    simulation_with(scene, scene.accuracy, start).map_err(|e| scene_error(&e, scene))
}

/// [`simulation`] with `accuracy` in place of the scene's.
fn simulation_with(
    scene: &Scene,
    accuracy: Option<Accuracy>,
    start: &Start,
) -> Result<Simulation, janus::Error> {
    let options = Options {
        points: scene.points,
        gmres: scene.gmres,
        effects: scene.effects,
        accuracy,
        thermal_seed: scene.thermal_seed,
        interactions: scene.interactions,
        warm_start: scene.warm_start,
        ..Options::default()
    };
    let mut sim = Simulation::new(
        scene.params,
        options,
        kernel_flow(scene.flow),
        start.particles(),
    )?;
    set_external(&mut sim, scene)?;
    Ok(sim)
}

/// The scene's constant external force and torque on every particle.
fn set_external(sim: &mut Simulation, scene: &Scene) -> Result<(), janus::Error> {
    let [fx, fy, torque] = scene.external.map(|v| vec![v; sim.len()]);
    let external = ExternalView {
        fx: &fx,
        fy: &fy,
        torque: &torque,
    };
    sim.set_external_forces(external)
}

/// The simulation of `scene` continued from `checkpoint`, at the design gap
/// and the points the checkpoint's run had reached (`Simulation::refine`,
/// `Simulation::adapt`). A run's points are those its last rebuild resolved
/// or, before any, those of its start: resolved from the reference
/// configuration (capped at the scene's design gap). A refining run's
/// rebuilds resolve for a design gap below every gap at the time, so the
/// reference configuration capped at it gives the same points; a coarsening
/// run's design gap can lie above the reference configuration's gaps, and
/// its points are then resolved from the checkpoint's positions (capped at
/// the design gap, as `Simulation::adapt` resolved them at the rebuild:
/// pairs closer than the design gap now are still resolved by the points,
/// else the run would have refined). Which of the two: with `[numerics]
/// coarsen`, the reference configuration when it gives the checkpoint's
/// points (`Checkpoint::points`), else the checkpoint's positions, whose
/// strain reference is then set back to the reference configuration
/// (`Simulation::set_reference`); a checkpoint without the points (written
/// before they were saved) takes the reference configuration when its
/// design gap is the scene's (no rebuild changed it).
pub fn resumed(scene: &Scene, checkpoint: &Checkpoint) -> Result<Simulation, String> {
    let accuracy = scene.accuracy.map(|a| Accuracy {
        design_gap: checkpoint.design_gap.or(a.design_gap),
        ..a
    });
    let restoring = |e| format!("restoring the checkpoint: {e}");
    let reference = Start::reference_of(checkpoint);
    let from_reference = simulation_with(scene, accuracy, &reference);
    let rebuilt = match (&from_reference, checkpoint.points) {
        (Ok(sim), Some(points)) => sim.options().points != points,
        (Ok(_), None) => {
            let bits = |g: Option<f64>| g.map(f64::to_bits);
            let given = scene.accuracy.and_then(|a| a.design_gap);
            bits(checkpoint.design_gap) != bits(given)
        }
        (Err(_), _) => true,
    };
    let mut sim = if scene.coarsen && rebuilt {
        let at_checkpoint = Start {
            x: checkpoint.state.x.clone(),
            y: checkpoint.state.y.clone(),
            ..reference
        };
        let mut sim = simulation_with(scene, accuracy, &at_checkpoint).map_err(restoring)?;
        let mut at_reference = checkpoint.state.clone();
        at_reference.x.clone_from(&checkpoint.reference_x);
        at_reference.y.clone_from(&checkpoint.reference_y);
        sim.set_state(&at_reference).map_err(restoring)?;
        sim.set_reference();
        sim
    } else {
        from_reference.map_err(restoring)?
    };
    sim.set_state(&checkpoint.state).map_err(restoring)?;
    // the solutions the next step's solves start from (after set_state,
    // which drops them), when the scene still asks for the warm start
    if scene.warm_start {
        sim.set_solver_guess(checkpoint.guess.view())
            .map_err(restoring)?;
    }
    // the scene's external force, as at the start (equal to the
    // checkpoint's when the scene is unchanged)
    set_external(&mut sim, scene).map_err(restoring)?;
    Ok(sim)
}

/// The checkpoint of `sim`'s current state.
pub fn checkpoint_of(
    sim: &Simulation,
    reference: &Start,
    scene_file: &str,
    scene_text: &str,
) -> Checkpoint {
    Checkpoint {
        scene_text: scene_text.to_owned(),
        scene_file: scene_file.to_owned(),
        state: sim.state(),
        b: sim.shifts().to_vec(),
        radius: sim.radii().to_vec(),
        reference_x: reference.x.clone(),
        reference_y: reference.y.clone(),
        design_gap: sim.options().accuracy.and_then(|a| a.design_gap),
        points: sim
            .options()
            .accuracy
            .and_then(|a| a.design_gap)
            .map(|_| sim.options().points),
        guess: Guess::of(sim.solver_guess()),
    }
}
