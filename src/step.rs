//! One time step of the HAP mobility problem (paper section II), composed of
//! only the stages the scene switched on:
//!
//! 1. hydrophobic: screened-Laplace solve, forces, torques, energy (eqs. SL–FandTdef);
//! 2. repulsion: pair forces and energy; then the host's external forces
//!    ([`crate::external`]) added;
//! 3. background flow: sampled at the collocation nodes;
//! 4. mobility: rigid velocities from forces, torques and flow (eqs. stokes–force),
//!    the many-body solve with hydrodynamics on, the isolated-disk mobility off;
//! 5. advance: Adams–Bashforth 2 on positions and angles (Euler on the first step).
//!
//! Stages 1, 2 and 4 are the public parts of [`crate::parts`].
//!
//! A step whose solve fails, or whose new positions would overlap, returns the
//! error and leaves the state exactly as it was: the caller may retry with a
//! smaller `dt`.

use crate::check::positive;
use crate::clock::Clock;
use crate::simulation::{Dynamics, Energy, Simulation};
use crate::timestep::adams_bashforth2;
use crate::Error;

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
        let mut report = match self.fresh {
            true => self.last_report,
            false => self.compute(clock)?,
        };
        let mut watch = Stopwatch::new(clock);
        self.advance(dt)?;
        if clock.is_some() {
            // Results computed earlier (by `dynamics`) may carry no timings.
            report
                .seconds
                .get_or_insert_with(StageTimes::default)
                .advance = watch.lap();
        }
        Ok(report)
    }

    /// Proposes the AB2 update into the scratch state, checks it, and accepts it.
    fn advance(&mut self, dt: f64) -> Result<(), Error> {
        let (cur, next, d) = (&self.state, &mut self.scratch.next, &self.dynamics);
        next.x.copy_from_slice(&cur.x);
        next.y.copy_from_slice(&cur.y);
        next.theta.copy_from_slice(&cur.theta);
        let step = |y: &mut [f64], f: &[f64], prev: &[f64]| {
            adams_bashforth2(y, f, cur.previous_dt.map(|p| (prev, p)), dt)
        };
        step(&mut next.x, &d.vx, &cur.vx)?;
        step(&mut next.y, &d.vy, &cur.vy)?;
        step(&mut next.theta, &d.omega, &cur.omega)?;
        let disks = crate::geometry::Disks {
            x: &next.x,
            y: &next.y,
            theta: &next.theta,
            radius: &self.radius,
        };
        disks.validate()?;
        next.vx.copy_from_slice(&d.vx);
        next.vy.copy_from_slice(&d.vy);
        next.omega.copy_from_slice(&d.omega);
        next.previous_dt = Some(dt);
        next.time = cur.time + dt;
        next.steps = cur.steps + 1;
        core::mem::swap(&mut self.state, &mut self.scratch.next);
        self.fresh = false;
        Ok(())
    }

    /// Forces, torques, energy and velocities at the current state, from the
    /// step's parts ([`crate::parts`]). On error the state is unchanged and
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

        let hydrophobic = self.hydrophobic_forces(&mut d.fx, &mut d.fy, &mut d.torque)?;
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
        let (mobility, evaluations) = self.mobility_into(forces, velocities)?;
        report.mobility = mobility;
        report.counts.stokes = evaluations;
        times.mobility = watch.lap();
        if clock.is_some() {
            report.seconds = Some(times);
        }
        Ok(report)
    }
}
