//! One time step of the HAP mobility problem (paper section II), composed of
//! only the stages the scene switched on:
//!
//! 1. hydrophobic: screened-Laplace solve, forces, torques, energy (eqs. SL–FandTdef);
//! 2. repulsion: pair forces and energy; then the host's external forces
//!    ([`crate::physics::external`]) added;
//! 3. background flow: sampled at the collocation nodes;
//! 4. mobility: rigid velocities from forces, torques and flow (eqs. stokes–force),
//!    the many-body solve with hydrodynamics on, the isolated-disk mobility off;
//! 5. thermal, only when `Params::kbt > 0`: the noise velocities
//!    `U = sqrt(2 kBT / dt) A^{1/2} W`, `A = P M P + m Q` (the grand
//!    mobility on the zero-net-force subspace, the free-draining one on the
//!    net-force modes), and one random-finite-difference sample `D` of the
//!    drift `kBT div A = kBT div (P M P)`, from the stream `(Options::thermal_seed,
//!    steps)` ([`crate::physics::brownian`]; `3 + L` mobility solves, `L <=`
//!    `min(3 Nb, Options::sqrt_max_products)` (default 100) the Lanczos
//!    products, reported in [`StepReport::thermal`]);
//! 6. advance: with `kbt = 0`, Adams–Bashforth 2 on positions and angles
//!    (Euler on the first step), second order; with `kbt > 0`,
//!    Euler–Maruyama, `q_{n+1} = q_n + dt (M F + D) + dt U`, **weak order 1**
//!    (AB2 would correlate consecutive steps' noise). With `kbt = 0` nothing
//!    of stage 5 runs and the step is bit for bit the deterministic one.
//!    The state keeps the deterministic velocities `M F` as the previous
//!    step's, as without noise.
//!
//! Stages 1, 2 and 4 are the public parts of [`crate::simulation::parts`]. The thermal
//! stage's random numbers depend on `(seed, steps)` only, so a run is
//! reproducible bit for bit, independent of the thread count, and a state
//! saved and restored (`set_state`, which carries `steps`) continues the
//! same stream.
//!
//! A step whose solve fails, or whose new positions would overlap, returns the
//! error and leaves the state exactly as it was: the caller may retry with a
//! smaller `dt`. The new state is computed into scratch and accepted only if
//!
//! - every force, torque, velocity and energy of the stages is finite (else
//!   `NonFinite` naming it: never returned by `dynamics` either);
//! - the step count stays within [`STEP_COUNT_MAX`] (else
//!   `InvalidParameter`, before anything is computed);
//! - `dt` lies in [`TIME_STEPS`] and, after a first step of AB2 (the
//!   temperature off; Euler–Maruyama has no step ratio), `dt / dt_prev` is
//!   at most [`crate::numerics::timestep::MAX_STEP_RATIO`] (else `OutOfRange`);
//! - with the temperature on, the square root converges (else
//!   `SquareRootNoConvergence`) and the drift's solves do (else
//!   `NoConvergence`), `P M P` has no negative Ritz value
//!   beyond its tolerance (else `InvalidParameter`), the drift's displaced
//!   configurations do not overlap (else `Overlap`), and the noise and drift
//!   are finite (else `NonFinite`);
//! - every new position and angle is finite and within
//!   [`crate::numerics::geometry::disks::COORDINATES`] (else `NonFinite`, `OutOfRange`);
//! - no pair overlaps at the end of the step (else `Overlap`), nor at any
//!   moment of the straight-line motion from the old centres to the new
//!   ones (else `StepTooLarge`: the step would carry particles through each
//!   other; [`crate::numerics::geometry::sweep`]). Refused, not split: splitting would
//!   change the results of the steps it splits; a caller retries with a
//!   smaller `dt`. These checks change nothing in an accepted step. With
//!   the temperature on, these two are not errors: the move is rejected
//!   (below).
//!
//! **The hard core** (temperature on). A proposed move that overlaps at its
//! end, or at any moment of the straight-line motion, or brings a pair
//! closer than [`crate::Params::contact_gap`] (a pair already closer may stay
//! or move apart, not approach; [`crate::numerics::geometry::sweep`]) — or
//! than the drift's clearance, if that is larger
//! ([`crate::physics::brownian::drift::rfd_clearance`], 1.6e-3 nm at
//! `c` = 1.25 nm: closer, the drift's displaced configurations could
//! overlap and the next step would fail) — is
//! *rejected*: positions and angles stay, time and the step count advance
//! (the next step draws the next step's noise), and
//! [`StepReport::rejected`] says so. This is the Metropolis rule for a hard
//! core: a rejected move is a stay, not a redraw, so for a symmetric
//! proposal (free diffusion) the chain keeps the equilibrium density
//! exactly up to the wall (redrawing until a move is accepted would deplete
//! it within about one step's displacement of the wall:
//! `tests/brownian_hard_core.rs` measures the first and cites an
//! independent model's measurement of the second). With forces and the
//! drift the proposal is Euler–Maruyama's and the rule adds no Metropolis
//! correction (it would need the energy and the mobility at the proposal):
//! away from the wall the invariant density carries the scheme's `O(dt)`
//! error; at a wall with a constant force pressing on it (free-draining)
//! the tests measure no boundary layer above 1 % (rejection schemes can
//! have an `O(dt^{1/2})` one); with the many-body mobility varying near the
//! wall it is **not measured**. A rejection holds every particle for the step,
//! so the dynamics slow by the fraction of steps rejected
//! (`StepReport::rejected`; the runner counts them).
//! Why it is needed: the paper's repulsion
//! `M P(s)` is bounded at contact, so the noise carries pairs into contact
//! with a probability that no finite `M` removes, and a pair at a gap of
//! 1e-3 nm needs hundreds of points per disk (the accuracy knob's
//! `refine`); the contact gap keeps the noise out of that region.

use crate::check::{finite_result, positive, within};
use crate::clock::Clock;
use crate::numerics::geometry::sweep::{swept_overlap_in, swept_within_in};
use crate::numerics::timestep::adams_bashforth2;
use crate::physics::brownian::drift::rfd_clearance;
use crate::physics::brownian::lanczos::LanczosReport;
use crate::simulation::dynamics::{Dynamics, Energy};
use crate::simulation::Simulation;
use crate::Error;

/// The three components `x`, `y`, `theta` of a generalised vector of `3 nb`
/// values.
fn thirds(v: &mut [f64], nb: usize) -> [&mut [f64]; 3] {
    let (x, rest) = v.split_at_mut(nb);
    let (y, theta) = rest.split_at_mut(nb);
    [x, y, theta]
}

/// The valid range of a time step, ns: `[1e-6, 1e6]`. Below: `dt = 5e-324`
/// was accepted, moved nothing and made the next step's ratio `dt / dt_prev`
/// overflow, so that every later step failed; with the bound, any step up
/// to 1 ns may follow the shortest one within AB2's
/// [`crate::numerics::timestep::MAX_STEP_RATIO`]. Above: `dt = 1e300` sent particles
/// beyond every coordinate; up to the bound, what a step may do is limited by
/// the swept check and the coordinate range instead (the module doc).
pub const TIME_STEPS: (f64, f64) = (1e-6, 1e6);
/// [`TIME_STEPS`] in words, for errors.
pub const TIME_STEP_RANGE: &str = "[1e-6, 1e6] ns";

/// The largest step count a state may hold: `2^53`, the largest up to which
/// every count is exact as a double (as tables and JSON readers hold it).
/// `Simulation::set_state` refuses more (`OutOfRange` naming `steps`), and a
/// step that would count past it is refused (`InvalidParameter` naming
/// `steps`); a run reaches it after 285 years of one step per microsecond.
/// (The C ABI's `int64_t steps` wrapped negative past `2^63 - 1`.)
pub const STEP_COUNT_MAX: u64 = 1 << 53;
/// `[0, STEP_COUNT_MAX]` in words, for errors.
pub const STEP_COUNT_RANGE: &str = "[0, 2^53]";

/// `OutOfRange` naming `steps` when `steps` exceeds [`STEP_COUNT_MAX`].
pub(crate) fn step_count(steps: u64) -> Result<(), Error> {
    match steps <= STEP_COUNT_MAX {
        true => Ok(()),
        false => Err(Error::OutOfRange {
            what: "steps",
            index: 0,
            value: steps as f64,
            range: STEP_COUNT_RANGE,
        }),
    }
}

/// Iterations and final relative residual of one GMRES solve.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SolveReport {
    pub iterations: usize,
    pub residual: f64,
}

/// Seconds spent in each stage, when a clock was available.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimes {
    pub hydrophobic: f64,
    pub repulsion: f64,
    pub flow: f64,
    pub mobility: f64,
    pub advance: f64,
}

/// Counts of kernel evaluations in one step: a stage that did not run counts
/// zero.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct KernelCounts {
    /// Screened-Laplace work: exterior fields evaluated at a point (the
    /// solve's matrix) plus modes of neighbours' fields translated onto a
    /// circle (the force stage).
    pub screened_laplace: u64,
    /// Stokes exterior fields evaluated at a point.
    pub stokes: u64,
    /// Background-flow samples.
    pub flow_samples: u64,
}

/// What a step did.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepReport {
    /// The hydrophobic solve, if it ran.
    pub hydrophobic: Option<SolveReport>,
    /// Whether the repulsion stage ran.
    pub repulsion: bool,
    /// Whether a background flow was sampled.
    pub flow: bool,
    /// The many-body Stokes solve, if it ran (`None` with hydrodynamics off).
    pub mobility: Option<SolveReport>,
    /// The thermal square root (its mobility products), if the temperature
    /// is on; the drift takes two more products.
    pub thermal: Option<LanczosReport>,
    /// With the temperature on, whether the step's move was rejected by the
    /// hard core ([`crate::Params::contact_gap`]; module doc): the
    /// configuration stayed, time advanced. Always `false` with it off.
    pub rejected: bool,
    pub counts: KernelCounts,
    /// Per-stage wall time, if a clock was available.
    pub seconds: Option<StageTimes>,
}

/// Times stages against an optional clock.
struct Stopwatch<'a> {
    clock: Option<&'a dyn Clock>,
    last: f64,
}

impl<'a> Stopwatch<'a> {
    fn new(clock: Option<&'a dyn Clock>) -> Self {
        let last = clock.map_or(0.0, |c| c.seconds());
        Stopwatch { clock, last }
    }

    /// Seconds since the previous lap.
    fn lap(&mut self) -> f64 {
        match self.clock {
            Some(c) => {
                let now = c.seconds();
                let dt = now - self.last;
                self.last = now;
                dt
            }
            None => 0.0,
        }
    }
}

impl Simulation {
    /// Advances the suspension by `dt` (ns), timing the stages with the
    /// standard clock when the `std` feature is on.
    pub fn step(&mut self, dt: f64) -> Result<StepReport, Error> {
        #[cfg(feature = "std")]
        {
            let clock = crate::clock::StdClock::default();
            self.step_with_clock(dt, Some(&clock))
        }
        #[cfg(not(feature = "std"))]
        {
            self.step_with_clock(dt, None)
        }
    }

    /// Advances the suspension by `dt`, timing the stages with `clock`.
    pub fn step_with_clock(
        &mut self,
        dt: f64,
        clock: Option<&dyn Clock>,
    ) -> Result<StepReport, Error> {
        positive("dt", dt)?;
        within("dt", 0, dt, TIME_STEPS, TIME_STEP_RANGE)?;
        if self.state.steps >= STEP_COUNT_MAX {
            return Err(Error::InvalidParameter {
                what: "steps: the step count is at its largest, 2^53; set_state a smaller one",
            });
        }
        let mut report = match self.fresh {
            true => self.last_report,
            false => self.compute(clock)?,
        };
        let mut watch = Stopwatch::new(clock);
        report.thermal = self.thermal_stage(dt)?;
        report.rejected = self.advance(dt)?;
        if clock.is_some() {
            // Results computed earlier (by `dynamics`) may carry no timings.
            report
                .seconds
                .get_or_insert_with(StageTimes::default)
                .advance = watch.lap();
        }
        Ok(report)
    }

    /// Stage 5 (module doc): the noise and drift velocities of this step into
    /// the thermal buffers, when the temperature is on; `None` otherwise.
    /// The state is unchanged on error.
    fn thermal_stage(&mut self, dt: f64) -> Result<Option<LanczosReport>, Error> {
        let Some(mut t) = self.thermal.take() else {
            return Ok(None);
        };
        let (kbt, key) = (
            self.params.kbt,
            (self.options.thermal_seed, self.state.steps),
        );
        let nb = self.len();
        let result = (|| {
            let [u, v, w] = thirds(&mut t.noise, nb);
            let report = self.thermal_velocities(kbt, dt, key, &mut t.workspace, u, v, w)?;
            let [u, v, w] = thirds(&mut t.drift, nb);
            self.thermal_drift(kbt, key, &mut t.workspace, u, v, w)?;
            finite_result("thermal velocity", &t.noise)?;
            finite_result("thermal drift", &t.drift)?;
            Ok(report)
        })();
        self.thermal = Some(t);
        result.map(Some)
    }

    /// Proposes the AB2 update (Euler–Maruyama with the temperature on) into
    /// the scratch state, checks it, and accepts it; `Ok(true)` when the
    /// temperature is on and the hard core rejected the move (the state then
    /// advances in time only).
    fn advance(&mut self, dt: f64) -> Result<bool, Error> {
        let (cur, next, d) = (&self.state, &mut self.scratch.next, &self.dynamics);
        next.x.copy_from_slice(&cur.x);
        next.y.copy_from_slice(&cur.y);
        next.theta.copy_from_slice(&cur.theta);
        let targets = [&mut next.x, &mut next.y, &mut next.theta];
        let velocities = [(&d.vx, &cur.vx), (&d.vy, &cur.vy), (&d.omega, &cur.omega)];
        for (k, (y, (f, prev))) in targets.into_iter().zip(velocities).enumerate() {
            match &self.thermal {
                None => adams_bashforth2(y, f, cur.previous_dt.map(|p| (&prev[..], p)), dt)?,
                Some(t) => {
                    let part = k * y.len()..(k + 1) * y.len();
                    let (u, drift) = (&t.noise[part.clone()], &t.drift[part]);
                    for i in 0..y.len() {
                        y[i] += dt * (f[i] + drift[i] + u[i]);
                    }
                }
            }
        }
        let disks = crate::numerics::geometry::Disks {
            x: &next.x,
            y: &next.y,
            theta: &next.theta,
            radius: &self.radius,
        };
        let before = crate::numerics::geometry::Disks {
            x: &cur.x,
            y: &cur.y,
            theta: &cur.theta,
            radius: &self.radius,
        };
        let rejected = match self.thermal {
            None => {
                disks.validate_in(&mut self.cells)?;
                if let Some((i, j)) = swept_overlap_in(&before, &next.x, &next.y, &mut self.cells)?
                {
                    return Err(Error::StepTooLarge { i, j });
                }
                false
            }
            Some(_) => match disks.validate_in(&mut self.cells) {
                Err(Error::Overlap { .. }) => true,
                Err(e) => return Err(e),
                Ok(()) => {
                    let gap = self.params.contact_gap.max(rfd_clearance(&self.radius));
                    swept_within_in(&before, &next.x, &next.y, gap, &mut self.cells)?.is_some()
                }
            },
        };
        // A rejected move keeps the configuration (module doc): the new state
        // is the old one's positions and angles.
        if rejected {
            next.x.copy_from_slice(&cur.x);
            next.y.copy_from_slice(&cur.y);
            next.theta.copy_from_slice(&cur.theta);
        }
        next.vx.copy_from_slice(&d.vx);
        next.vy.copy_from_slice(&d.vy);
        next.omega.copy_from_slice(&d.omega);
        next.previous_dt = Some(dt);
        next.time = cur.time + dt;
        next.steps = cur.steps + 1;
        core::mem::swap(&mut self.state, &mut self.scratch.next);
        self.fresh = false;
        self.commit_solver_guess();
        Ok(rejected)
    }

    /// Forces, torques, energy and velocities at the current state, from the
    /// step's parts ([`crate::simulation::parts`]). On error the state is unchanged and
    /// the results are marked stale.
    pub(crate) fn compute(&mut self, clock: Option<&dyn Clock>) -> Result<StepReport, Error> {
        self.fresh = false;
        let mut d = core::mem::take(&mut self.dynamics);
        let result = self.compute_into(&mut d, clock);
        self.dynamics = d;
        let report = result?;
        self.fresh = true;
        self.last_report = report;
        Ok(report)
    }

    /// [`Simulation::compute`] into `d`.
    fn compute_into(
        &mut self,
        d: &mut Dynamics,
        clock: Option<&dyn Clock>,
    ) -> Result<StepReport, Error> {
        let mut report = StepReport::default();
        let mut times = StageTimes::default();
        let mut watch = Stopwatch::new(clock);
        let nb = self.len();

        let start = self.step_start();
        let hydrophobic = self.hydrophobic_into(&mut d.fx, &mut d.fy, &mut d.torque, start)?;
        d.energy = Energy {
            hydrophobic: hydrophobic.energy,
            repulsion: 0.0,
        };
        report.hydrophobic = hydrophobic.solve;
        report.counts.screened_laplace = hydrophobic.evaluations;
        times.hydrophobic = watch.lap();

        if self.options.effects.repulsion {
            let (mut rx, mut ry) = (
                core::mem::take(&mut self.scratch.repulsion_x),
                core::mem::take(&mut self.scratch.repulsion_y),
            );
            let energy = self.repulsion_into(&mut rx, &mut ry);
            if energy.is_ok() {
                for i in 0..nb {
                    d.fx[i] += rx[i];
                    d.fy[i] += ry[i];
                }
            }
            (self.scratch.repulsion_x, self.scratch.repulsion_y) = (rx, ry);
            d.energy.repulsion = energy?;
            report.repulsion = true;
        }
        times.repulsion = watch.lap();

        if !self.external.is_zero() {
            let e = &self.external;
            for i in 0..nb {
                d.fx[i] += e.fx[i];
                d.fy[i] += e.fy[i];
                d.torque[i] += e.torque[i];
            }
        }

        report.counts.flow_samples = self.sample_flow();
        report.flow = report.counts.flow_samples > 0;
        times.flow = watch.lap();

        let forces = [&d.fx[..], &d.fy[..], &d.torque[..]];
        let velocities = [&mut d.vx[..], &mut d.vy[..], &mut d.omega[..]];
        let (mobility, evaluations) = self.mobility_into(forces, velocities, start)?;
        report.mobility = mobility;
        report.counts.stokes = evaluations;
        times.mobility = watch.lap();
        // Within the parameters' ranges these are finite; never returned
        // otherwise (nor stepped with).
        let energy = [d.energy.hydrophobic, d.energy.repulsion];
        for (what, v) in [
            ("force x", &d.fx[..]),
            ("force y", &d.fy),
            ("torque", &d.torque),
            ("velocity x", &d.vx),
            ("velocity y", &d.vy),
            ("angular velocity", &d.omega),
            ("free energy", &energy),
        ] {
            finite_result(what, v)?;
        }
        if clock.is_some() {
            report.seconds = Some(times);
        }
        Ok(report)
    }
}
