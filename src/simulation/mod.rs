//! A simulation: the particles, the physics switched on, the time-stepping
//! state, and every buffer a step needs, allocated by [`Simulation::new`]
//! (and again by [`Simulation::refine`], between steps).
//! [`Simulation::step`] (in [`crate::simulation::step`]) allocates nothing.

pub mod accuracy;
pub mod config;
pub mod diagnostics;
mod dynamics;
pub mod guess;
pub mod interactions;
pub mod observe;
pub mod parts;
pub mod refine;
pub mod step;

pub use dynamics::{Dynamics, Energy};
pub use guess::SolverGuess;

use alloc::vec::Vec;

use crate::buffer::{copied, with_room, zeros, Footprint};
use crate::check::{finite_of_length, length, positive, within};
use crate::numerics::geometry::cells::Cells;
use crate::numerics::geometry::fourier::check_points;
use crate::numerics::geometry::{Disks, Fourier};
use crate::numerics::solve::GmresParams;
use crate::physics::brownian::workspace::{
    check_sqrt_max_products, ThermalStep, THERMAL_PRODUCTS_MAX,
};
use crate::physics::external::External;
use crate::physics::flow::Flow;
use crate::physics::stokes::MobilityWorkspace;
use crate::physics::yukawa::{ForceWorkspace, ScreenedLaplace, VALUES_PER_DISK};
use crate::simulation::accuracy::{resolve_in, Accuracy};
use crate::simulation::diagnostics::hull::hull_room;
use crate::simulation::interactions::Interactions;
use crate::{Error, Params};

/// Which physics a step simulates. An effect that is off costs nothing: its
/// kernels are never evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Effects {
    /// Hydrophobic attraction: the screened-Laplace solve and its forces.
    pub hydrophobic: bool,
    /// Steric repulsion between near particles.
    pub repulsion: bool,
    /// Hydrodynamic interactions: the many-body Stokes mobility solve. When
    /// off, each particle moves with the exact mobility of an isolated disk
    /// (free draining), still advected by the background flow; that mobility,
    /// `(1/2 - ln c)/(4 pi mu)`, is positive only for radii below
    /// `e^{1/2}` nm (the 2D Stokes paradox; see `stokes::isolated`).
    pub hydrodynamics: bool,
}

impl Default for Effects {
    fn default() -> Self {
        Effects {
            hydrophobic: true,
            repulsion: true,
            hydrodynamics: true,
        }
    }
}

/// The force stage's default series truncation: round-off.
pub const DEFAULT_SERIES_TOL: f64 = 1e-17;

/// Numerical options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Collocation points per particle `N` (even, `>= 8`); the paper used 16.
    pub points: usize,
    /// GMRES parameters of both solves.
    pub gmres: GmresParams,
    /// The physics switched on.
    pub effects: Effects,
    /// Truncation of the neighbours' translated series in the force stage,
    /// relative to the largest solved coefficient (`yukawa::stress`); in
    /// `(0, 1)`, default `1e-17` (round-off).
    pub series_tol: f64,
    /// The one accuracy knob: when set, [`Simulation::new`] picks `points`,
    /// `gmres.tol` and `series_tol` from it and the particles
    /// ([`crate::simulation::accuracy`]), replacing the values given here;
    /// [`Simulation::options`] then shows the chosen ones. Default `None`.
    pub accuracy: Option<Accuracy>,
    /// The seed of the thermal noise's counter-based stream
    /// ([`crate::physics::brownian::stream`]): step `n`'s normals are a function of
    /// `(thermal_seed, n)` alone. Used only when `Params::kbt > 0`; default
    /// [`DEFAULT_THERMAL_SEED`].
    pub thermal_seed: u64,
    /// How both solves sum the particles' interactions: directly, through
    /// the quadtree (far field to `gmres.tol`), or by size (default
    /// [`Interactions::Auto`]: the tree from
    /// [`interactions::crossover`] particles on).
    pub interactions: Interactions,
    /// The most mobility products the thermal noise's Lanczos square root
    /// may take in one step (used only when `Params::kbt > 0`), in
    /// [`crate::physics::brownian::workspace::SQRT_MAX_PRODUCTS`] (`[1,
    /// 1000]`, else `OutOfRange` at creation); the workspace holds
    /// `min(3 Nb, sqrt_max_products)` Krylov vectors. A step whose square
    /// root has not converged within them is refused as
    /// `Error::SquareRootNoConvergence`, the state unchanged. Default
    /// [`crate::physics::brownian::workspace::THERMAL_PRODUCTS_MAX`] (100).
    pub sqrt_max_products: usize,
    /// Whether a step's two GMRES solves start from the previous step's
    /// solutions (the screened-Laplace trace `y` and the Stokes traces)
    /// instead of from their right-hand sides. The stopping rule is the same
    /// (relative residual `gmres.tol`), so results agree with a cold start
    /// to the solves' tolerance, in fewer iterations ([`SolverGuess`]). The
    /// guesses are part of what continues a run bit for bit:
    /// [`Simulation::solver_guess`] and [`Simulation::set_solver_guess`]
    /// beside the [`State`]. Only the step's evaluation reads them, and
    /// they change only when a step advances ([`crate::simulation::guess`]:
    /// observing a run leaves it as it was); the parts
    /// ([`Simulation::hydrophobic_forces`], [`Simulation::mobility`], the
    /// thermal noise's products) start cold and keep nothing. Default
    /// `false`.
    pub warm_start: bool,
}

/// The default [`Options::thermal_seed`].
pub const DEFAULT_THERMAL_SEED: u64 = 16;

impl Options {
    /// These options with the accuracy knob's choice for `disks`
    /// ([`crate::simulation::accuracy::resolve`]: `points`, `gmres.tol` and `series_tol`
    /// replaced); unchanged without the knob. Checks the disks first (with
    /// the knob; `O(Nb)`, through a cell list).
    pub fn resolved(&self, disks: &Disks) -> Result<Options, Error> {
        match self.accuracy {
            Some(_) => self.resolved_in(disks, &mut Cells::new(disks.len())?),
            None => Ok(*self),
        }
    }

    /// [`Options::resolved`] with the pair scans through `cells` (room for
    /// the disks): nothing allocated.
    pub fn resolved_in(&self, disks: &Disks, cells: &mut Cells) -> Result<Options, Error> {
        let Some(accuracy) = &self.accuracy else {
            return Ok(*self);
        };
        let chosen = resolve_in(accuracy, disks, cells)?;
        let mut options = *self;
        options.points = chosen.points;
        options.gmres.tol = chosen.gmres_tol;
        options.series_tol = chosen.series_tol;
        Ok(options)
    }
}

impl Default for Options {
    fn default() -> Self {
        Options {
            points: 16,
            gmres: GmresParams::default(),
            effects: Effects::default(),
            series_tol: DEFAULT_SERIES_TOL,
            accuracy: None,
            thermal_seed: DEFAULT_THERMAL_SEED,
            interactions: Interactions::Auto,
            sqrt_max_products: THERMAL_PRODUCTS_MAX,
            warm_start: false,
        }
    }
}

/// The particles a simulation starts from: centres, director angles, boundary
/// shifts `b` (eq. bc-type) and radii, one entry per particle.
#[derive(Debug, Clone, Copy)]
pub struct Particles<'a> {
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub theta: &'a [f64],
    pub b: &'a [f64],
    pub radius: &'a [f64],
}

impl Particles<'_> {
    /// The geometric part.
    pub fn disks(&self) -> Disks<'_> {
        Disks {
            x: self.x,
            y: self.y,
            theta: self.theta,
            radius: self.radius,
        }
    }
}

/// Everything that evolves: positions, angles, time, what AB2 needs from
/// the previous step, and the host's external forces. Saving a `State` after
/// step `k` and restoring it continues the run bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub time: f64,
    pub steps: u64,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
    /// Velocities of the previous step and its `dt`; `None` before the first
    /// step (which is then forward Euler).
    pub previous: Option<Previous>,
    /// The external forces and torques in effect ([`crate::physics::external`]);
    /// `None` when they are all zero (the default).
    pub external: Option<External>,
}

impl State {
    /// The state, borrowed.
    pub fn view(&self) -> StateView<'_> {
        StateView {
            time: self.time,
            steps: self.steps,
            x: &self.x,
            y: &self.y,
            theta: &self.theta,
            previous: self.previous.as_ref().map(|p| PreviousView {
                dt: p.dt,
                vx: &p.vx,
                vy: &p.vy,
                omega: &p.omega,
            }),
        }
    }
}

/// The state borrowed from a simulation, without copying (see
/// [`Simulation::state_view`]); the external forces are borrowed apart
/// ([`Simulation::external_forces`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateView<'a> {
    pub time: f64,
    pub steps: u64,
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub theta: &'a [f64],
    /// The previous step's `dt` and rates, if any.
    pub previous: Option<PreviousView<'a>>,
}

/// The previous step's rates, borrowed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreviousView<'a> {
    pub dt: f64,
    pub vx: &'a [f64],
    pub vy: &'a [f64],
    pub omega: &'a [f64],
}

/// The previous step's rates, for Adams–Bashforth 2.
#[derive(Debug, Clone, PartialEq)]
pub struct Previous {
    pub dt: f64,
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub omega: Vec<f64>,
}

/// The state as the simulation holds it: every vector allocated once, the
/// previous rates valid when `previous_dt` is `Some`.
#[derive(Debug, Clone)]
pub(crate) struct StateBuffers {
    pub time: f64,
    pub steps: u64,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
    pub previous_dt: Option<f64>,
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub omega: Vec<f64>,
}

impl StateBuffers {
    fn new(particles: &Particles) -> Result<Self, Error> {
        let nb = Some(particles.x.len());
        Ok(StateBuffers {
            time: 0.0,
            steps: 0,
            x: copied(particles.x)?,
            y: copied(particles.y)?,
            theta: copied(particles.theta)?,
            previous_dt: None,
            vx: zeros(nb)?,
            vy: zeros(nb)?,
            omega: zeros(nb)?,
        })
    }

    fn view(&self) -> StateView<'_> {
        StateView {
            time: self.time,
            steps: self.steps,
            x: &self.x,
            y: &self.y,
            theta: &self.theta,
            previous: self.previous_dt.map(|dt| PreviousView {
                dt,
                vx: &self.vx,
                vy: &self.vy,
                omega: &self.omega,
            }),
        }
    }

    fn copy_from(&mut self, s: StateView) {
        self.time = s.time;
        self.steps = s.steps;
        self.x.copy_from_slice(s.x);
        self.y.copy_from_slice(s.y);
        self.theta.copy_from_slice(s.theta);
        self.previous_dt = s.previous.map(|p| p.dt);
        if let Some(p) = s.previous {
            self.vx.copy_from_slice(p.vx);
            self.vy.copy_from_slice(p.vy);
            self.omega.copy_from_slice(p.omega);
        }
    }
}

/// Buffers of one step.
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    /// The hydrophobic stage's values per disk (`yukawa::VALUES_PER_DISK`).
    pub hydrophobic: Vec<f64>,
    /// The force stage's scratch (with the hydrophobic effect on).
    pub forces: Option<ForceWorkspace>,
    pub repulsion_x: Vec<f64>,
    pub repulsion_y: Vec<f64>,
    /// Background velocity at the nodes, index `i N + k`.
    pub flow_x: Vec<f64>,
    pub flow_y: Vec<f64>,
    /// Scratch of the screened-Laplace density (`yukawa::density`).
    pub density: Vec<f64>,
    /// The state after the step, before it is accepted.
    pub next: StateBuffers,
}

/// The checks of a simulation's setup that need no particles: the
/// parameters' and options' ranges and the flow.
fn check_setup(params: &Params, options: &Options, flow: &Flow) -> Result<(), Error> {
    params.validate()?;
    check_points(options.points)?;
    options.gmres.validate()?;
    crate::physics::yukawa::stress::check_series_tol(options.series_tol)?;
    check_sqrt_max_products(options.sqrt_max_products)?;
    flow.validate()
}

/// The length of the background-flow buffers: `N Nb` with a flow, else 0.
fn flow_len(flow: &Flow, n: usize, nb: usize) -> Option<usize> {
    match flow.is_none() {
        true => Some(0),
        false => n.checked_mul(nb),
    }
}

/// A suspension of Janus particles and the means to advance it.
pub struct Simulation {
    pub(crate) params: Params,
    pub(crate) options: Options,
    pub(crate) flow: Flow,
    pub(crate) b: Vec<f64>,
    pub(crate) radius: Vec<f64>,
    pub(crate) state: StateBuffers,
    /// The host's forces and torques, added by every step.
    pub(crate) external: External,
    /// Reference positions of the strain parameter.
    pub(crate) reference_x: Vec<f64>,
    pub(crate) reference_y: Vec<f64>,
    /// Forces and velocities at `state`, when `fresh`.
    pub(crate) dynamics: Dynamics,
    pub(crate) fresh: bool,
    /// The report of the computation behind `dynamics`.
    pub(crate) last_report: crate::simulation::step::StepReport,
    pub(crate) fourier: Fourier,
    pub(crate) yukawa: Option<ScreenedLaplace>,
    pub(crate) mobility: Option<MobilityWorkspace>,
    /// The Euler–Maruyama step's buffers, when `params.kbt > 0`.
    pub(crate) thermal: Option<ThermalStep>,
    pub(crate) scratch: Scratch,
    /// The cell list of the pair checks and the repulsion (`O(Nb)` each).
    pub(crate) cells: Cells,
    /// The diagnostics' convex hull: room for
    /// [`crate::simulation::diagnostics::hull::hull_room`]`(Nb)` vertices.
    pub(crate) hull: Vec<[f64; 2]>,
}

impl Simulation {
    /// A simulation of `particles` under `params`, `options` and `flow`,
    /// allocating every buffer its steps need. Checks everything: the
    /// particles (finite, coordinates and radii within their ranges, no
    /// overlap: `Disks::validate`), the parameters against them
    /// ([`Params::validate_for`]: `rho / c`, `b`, the radius ratio, `gamma`,
    /// `M`, `rho0`, `mu`), the options (`GmresParams::validate`: GMRES
    /// tolerance in `(0, 1)`; the series tolerance; the accuracy knob), the
    /// point count and the flow. Each range and its reason:
    /// [`crate::params`], [`crate::numerics::geometry::disks::COORDINATES`].
    pub fn new(
        params: Params,
        options: Options,
        flow: Flow,
        particles: Particles,
    ) -> Result<Self, Error> {
        let mut sim = Simulation::build(params, options, &flow, particles)?;
        sim.flow = flow;
        Ok(sim)
    }

    /// [`Simulation::new`] with its buffers sized for `flow` but the flow
    /// itself left `None`, for the caller to move in (so that a caller who
    /// keeps the flow on failure can).
    pub(crate) fn build(
        params: Params,
        options: Options,
        flow: &Flow,
        particles: Particles,
    ) -> Result<Self, Error> {
        let disks = particles.disks();
        // The pair checks' cell list, first: the knob's scan uses it too
        // (no particles are refused below, after the setup's checks).
        let mut cells = Cells::new(disks.len().max(1))?;
        let options = match options.accuracy {
            // The knob needs valid disks to choose from.
            Some(_) => options.resolved_in(&disks, &mut cells)?,
            None => options,
        };
        check_setup(&params, &options, flow)?;
        let nb = disks.len();
        if nb == 0 {
            return Err(Error::NoParticles);
        }
        let n = options.points;
        let effects = options.effects;
        // Every buffer before the pairwise checks, the largest first: a
        // problem too large for memory fails at once, before O(Nb^2) work.
        let tol = options.gmres.tol;
        let tree = options.interactions.uses_tree(nb, tol);
        let (yukawa, forces) = match effects.hydrophobic {
            true => (
                // Through the tree with hydrodynamics the screened solve
                // borrows the mobility workspace's Krylov basis (the larger,
                // `2 N Nb` unknowns against `N Nb`; the two never solve at
                // once).
                Some(match (tree, effects.hydrodynamics) {
                    (true, true) => ScreenedLaplace::new_tree_lent(n, nb, options.gmres, tol)?,
                    (true, false) => ScreenedLaplace::new_tree(n, nb, options.gmres, tol)?,
                    (false, _) => ScreenedLaplace::new(n, nb, options.gmres)?,
                }),
                Some(ForceWorkspace::new(n, nb, options.series_tol)?),
            ),
            false => (None, None),
        };
        let mobility = match effects.hydrodynamics {
            true => Some(match tree {
                true => MobilityWorkspace::new_tree(n, nb, options.gmres, tol)?,
                false => MobilityWorkspace::new(n, nb, options.gmres)?,
            }),
            false => None,
        };
        let thermal = match params.kbt > 0.0 {
            true => Some(ThermalStep::new(nb, options.sqrt_max_products)?),
            false => None,
        };
        let flow_len = flow_len(flow, n, nb);
        let mut sim = Simulation {
            params,
            options,
            flow: Flow::None,
            b: copied(particles.b)?,
            radius: copied(particles.radius)?,
            reference_x: copied(particles.x)?,
            reference_y: copied(particles.y)?,
            state: StateBuffers::new(&particles)?,
            external: External::zeros(nb)?,
            dynamics: Dynamics::zeros(nb)?,
            fresh: false,
            last_report: Default::default(),
            fourier: Fourier::new(n)?,
            yukawa,
            mobility,
            thermal,
            scratch: Scratch {
                hydrophobic: zeros(nb.checked_mul(VALUES_PER_DISK))?,
                forces,
                repulsion_x: zeros(Some(nb))?,
                repulsion_y: zeros(Some(nb))?,
                flow_x: zeros(flow_len)?,
                flow_y: zeros(flow_len)?,
                density: zeros(Some(crate::physics::yukawa::density::density_scratch(n)))?,
                next: StateBuffers::new(&particles)?,
            },
            cells,
            hull: with_room(hull_room(nb))?,
        };
        disks.validate_in(&mut sim.cells)?;
        finite_of_length("b", particles.b, nb)?;
        params.validate_for(particles.b, particles.radius)?;
        if !effects.hydrodynamics {
            crate::physics::stokes::isolated::check_radii(particles.radius)?;
        }
        if params.kbt > 0.0 {
            crate::physics::brownian::centre::centre_mobility(particles.radius, params.mu)?;
        }
        Ok(sim)
    }

    /// The memory [`Simulation::new`] allocates for `nb` particles under
    /// `params`, `options` and `flow`, from the counts alone: closed form,
    /// constant time, nothing allocated. Exact: every buffer is one
    /// allocation of the size counted here (the tables of the screened
    /// Laplace solve, `8 (N Nb)^2` bytes of its interaction matrix, and of the
    /// force stage, with hydrophobic attraction; the mobility solve's with
    /// hydrodynamics; the state and the step's scratch). With the accuracy
    /// knob the points depend on the particles: pass the options
    /// [`Options::resolved`] for them. Errors: those of [`Simulation::new`]
    /// that need no particles, and [`Error::OutOfMemory`] with no size when
    /// the size overflows. With `params.kbt > 0`, the thermal step's
    /// buffers too ([`ThermalStep`]).
    pub fn footprint(
        params: &Params,
        options: &Options,
        flow: &Flow,
        nb: usize,
    ) -> Result<Footprint, Error> {
        check_setup(params, options, flow)?;
        if nb == 0 {
            return Err(Error::NoParticles);
        }
        let (n, effects, restart) = (options.points, options.effects, options.gmres.restart);
        let tol = options.gmres.tol;
        let tree = options.interactions.uses_tree(nb, tol);
        let of_nb = || Footprint::of::<f64>(nb);
        let state = || Footprint::total([of_nb(), of_nb(), of_nb(), of_nb(), of_nb(), of_nb()]);
        let flow_buffer = || Footprint::of::<f64>(flow_len(flow, n, nb)?);
        let total = Footprint::total([
            match effects.hydrophobic {
                true => Footprint::total([
                    match (tree, effects.hydrodynamics) {
                        (true, true) => ScreenedLaplace::footprint_tree_lent(n, nb, tol),
                        (true, false) => ScreenedLaplace::footprint_tree(n, nb, restart, tol),
                        (false, _) => ScreenedLaplace::footprint(n, nb, restart),
                    },
                    ForceWorkspace::footprint(n, nb),
                ]),
                false => Some(Footprint::default()),
            },
            match effects.hydrodynamics {
                true => match tree {
                    true => MobilityWorkspace::footprint_tree(n, nb, restart, tol),
                    false => MobilityWorkspace::footprint(n, nb, restart),
                },
                false => Some(Footprint::default()),
            },
            match params.kbt > 0.0 {
                true => ThermalStep::footprint(nb, options.sqrt_max_products),
                false => Some(Footprint::default()),
            },
            // b, radius, the reference positions, the state, the dynamics
            Footprint::total([of_nb(), of_nb(), of_nb(), of_nb()]),
            state(),
            state(),
            Fourier::footprint(n),
            // the external forces and torques
            Footprint::total([of_nb(), of_nb(), of_nb()]),
            // the scratch: hydrophobic values, repulsion, flow, the density
            // evaluation's scratch, next state
            nb.checked_mul(VALUES_PER_DISK)
                .and_then(Footprint::of::<f64>),
            Footprint::total([of_nb(), of_nb(), flow_buffer(), flow_buffer()]),
            Footprint::of::<f64>(crate::physics::yukawa::density::density_scratch(n)),
            state(),
            Cells::footprint(nb),
            // the diagnostics' hull
            hull_room(nb).and_then(Footprint::of::<[f64; 2]>),
        ]);
        total.ok_or(Error::OutOfMemory { bytes: None })
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.b.len()
    }

    /// Always false: a simulation has at least one particle.
    pub fn is_empty(&self) -> bool {
        self.b.is_empty()
    }

    /// The physical parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The numerical options.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// The background flow.
    pub fn flow(&self) -> &Flow {
        &self.flow
    }

    /// Boundary shifts `b`.
    pub fn shifts(&self) -> &[f64] {
        &self.b
    }

    /// Radii.
    pub fn radii(&self) -> &[f64] {
        &self.radius
    }

    /// A copy of the current state (allocates; not for inner loops).
    pub fn state(&self) -> State {
        let v = self.state.view();
        State {
            time: v.time,
            steps: v.steps,
            x: v.x.to_vec(),
            y: v.y.to_vec(),
            theta: v.theta.to_vec(),
            previous: v.previous.map(|p| Previous {
                dt: p.dt,
                vx: p.vx.to_vec(),
                vy: p.vy.to_vec(),
                omega: p.omega.to_vec(),
            }),
            external: self.saved_external(),
        }
    }

    /// The current state, borrowed (allocates nothing); the external forces
    /// are not part of the view ([`Simulation::external_forces`]).
    pub fn state_view(&self) -> StateView<'_> {
        self.state.view()
    }

    /// Time of the current state.
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.state.steps
    }

    /// The disks at the current state.
    pub fn disks(&self) -> Disks<'_> {
        Disks {
            x: &self.state.x,
            y: &self.state.y,
            theta: &self.state.theta,
            radius: &self.radius,
        }
    }

    /// Replaces the state (e.g. from a checkpoint), external forces included
    /// (`None`: zeros). Checked first: lengths, finite values within their
    /// ranges (`Disks::validate`), no overlap, a step count within
    /// [`crate::simulation::step::STEP_COUNT_MAX`], a previous `dt` within
    /// [`crate::simulation::step::TIME_STEPS`]; on error nothing changes.
    /// Drops the solutions kept for a warm start ([`crate::simulation::guess`]).
    pub fn set_state(&mut self, state: &State) -> Result<(), Error> {
        self.check_external(state)?;
        self.set_state_view(state.view())?;
        self.restore_external(state);
        Ok(())
    }

    /// [`Simulation::set_state`] from borrowed arrays (allocates nothing),
    /// leaving the external forces as they are.
    pub fn set_state_view(&mut self, state: StateView) -> Result<(), Error> {
        let nb = self.len();
        for len in [state.x.len(), state.y.len(), state.theta.len()] {
            length(nb, len)?;
        }
        let disks = Disks {
            x: state.x,
            y: state.y,
            theta: state.theta,
            radius: &self.radius,
        };
        disks.validate()?;
        crate::simulation::step::step_count(state.steps)?;
        if !state.time.is_finite() {
            return Err(Error::NonFinite {
                what: "time",
                index: 0,
            });
        }
        if let Some(p) = &state.previous {
            positive("previous dt", p.dt)?;
            within(
                "previous dt",
                0,
                p.dt,
                crate::simulation::step::TIME_STEPS,
                crate::simulation::step::TIME_STEP_RANGE,
            )?;
            finite_of_length("previous vx", p.vx, nb)?;
            finite_of_length("previous vy", p.vy, nb)?;
            finite_of_length("previous omega", p.omega, nb)?;
        }
        self.state.copy_from(state);
        self.fresh = false;
        self.drop_solver_guess();
        Ok(())
    }

    /// Forces, torques, velocities and energy at the current state, computing
    /// them if the state changed since they were last computed.
    pub fn dynamics(&mut self) -> Result<&Dynamics, Error> {
        if !self.fresh {
            self.compute(None)?;
        }
        Ok(&self.dynamics)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The footprint checks what sizes depend on and refuses an overflow; a
    /// switched-off effect or flow takes nothing.
    #[test]
    fn the_footprint_checks_and_refuses_overflow() {
        let (p, o) = (Params::default(), Options::default());
        let at = |o: &Options, flow: &Flow, nb| Simulation::footprint(&p, o, flow, nb);
        assert_eq!(
            at(&o, &Flow::None, usize::MAX / 2),
            Err(Error::OutOfMemory { bytes: None })
        );
        assert_eq!(at(&o, &Flow::None, 0), Err(Error::NoParticles));
        let odd = Options { points: 7, ..o };
        assert_eq!(at(&odd, &Flow::None, 3), Err(Error::BadPointCount { n: 7 }));
        let all = at(&o, &Flow::None, 3).unwrap();
        let sheared = at(&o, &Flow::Shear { rate: 0.1 }, 3).unwrap();
        // two flow buffers of N Nb values
        assert_eq!(sheared.bytes - all.bytes, 2 * 8 * 16 * 3);
        let none = Options {
            effects: Effects {
                hydrophobic: false,
                repulsion: false,
                hydrodynamics: false,
            },
            ..o
        };
        let bare = at(&none, &Flow::None, 3).unwrap();
        let matrix = 8 * (16 * 3) * (16 * 3);
        assert!(bare.bytes + matrix < all.bytes);
    }
}
