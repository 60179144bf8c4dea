//! Holding the accuracy knob's tolerance along a run: the points per
//! particle are chosen once, from the gaps at creation ([`crate::simulation::accuracy`]),
//! and pairs that later close further are computed less accurately (the error
//! grows like `r^(0.85 N)` with the pair's limit-point ratio `r`). Refinement
//! rebuilds the simulation with more points when the accuracy model says the
//! current closest pair needs them.

use crate::numerics::geometry::Disks;
use crate::physics::flow::Flow;
use crate::simulation::accuracy::predicted_error_in;
use crate::simulation::{Options, Particles, Simulation};
use crate::{Accuracy, Error};

/// The fraction of the current closest gap that [`Simulation::refine`]
/// resolves for: headroom, so that a pair closing slowly does not rebuild the
/// simulation at every step.
pub const REFINE_GAP_FRACTION: f64 = 0.8;

impl Simulation {
    /// With the accuracy knob (`Options::accuracy`): when the accuracy
    /// model's estimate for the current configuration
    /// ([`crate::simulation::accuracy::predicted_error`]) exceeds the tolerance,
    /// re-resolves the knob for a design gap of [`REFINE_GAP_FRACTION`] of
    /// the closest gap and rebuilds the workspaces for the new points
    /// (allocating: call it between steps), keeping the state, the
    /// Adams–Bashforth history, the external forces and the strain reference. Returns the new
    /// points per particle; `None` when the points suffice or without the
    /// knob. Errors: a gap that needs more than 1024 points, memory; on error
    /// nothing changes.
    pub fn refine(&mut self) -> Result<Option<usize>, Error> {
        let Some(accuracy) = self.options.accuracy else {
            return Ok(None);
        };
        let disks = Disks {
            x: &self.state.x,
            y: &self.state.y,
            theta: &self.state.theta,
            radius: &self.radius,
        };
        if predicted_error_in(&disks, self.options.points, &mut self.cells)? <= accuracy.tolerance {
            return Ok(None);
        }
        let options = Options {
            accuracy: Some(Accuracy {
                design_gap: Some(REFINE_GAP_FRACTION * disks.min_gap_in(&mut self.cells)?),
                ..accuracy
            }),
            ..self.options
        };
        let particles = Particles {
            x: &self.state.x,
            y: &self.state.y,
            theta: &self.state.theta,
            b: &self.b,
            radius: &self.radius,
        };
        let mut next = Simulation::build(self.params, options, &self.flow, particles)?;
        next.set_state_view(self.state_view())?;
        next.external.clone_from(&self.external);
        next.reference_x.copy_from_slice(&self.reference_x);
        next.reference_y.copy_from_slice(&self.reference_y);
        next.flow = core::mem::replace(&mut self.flow, Flow::None);
        let points = next.options.points;
        *self = next;
        Ok(Some(points))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::accuracy::predicted_error;
    use crate::simulation::{Previous, State};
    use crate::Params;
    use alloc::vec;
    use alloc::vec::Vec;

    const TOL: f64 = 1e-3;

    /// Two amphiphilic disks in shear, the knob at `TOL`, `gap` apart.
    fn pair(gap: f64, accuracy: Option<Accuracy>) -> Result<Simulation, Error> {
        let (x, y, theta) = ([0.0, 2.5 + gap], [0.0, 0.0], [0.3, 2.9]);
        let particles = Particles {
            x: &x,
            y: &y,
            theta: &theta,
            b: &[1.0, 1.0],
            radius: &[1.25, 1.25],
        };
        let options = Options {
            accuracy,
            ..Options::default()
        };
        Simulation::new(
            Params::default(),
            options,
            Flow::Shear { rate: 0.1 },
            particles,
        )
    }

    fn knob(design_gap: Option<f64>) -> Option<Accuracy> {
        Some(Accuracy {
            tolerance: TOL,
            design_gap,
        })
    }

    /// The pair moved to `gap` after 15 steps, with an Adams–Bashforth history.
    fn closed(sim: &Simulation, gap: f64) -> State {
        let mut s = sim.state();
        s.x[1] = 2.5 + gap;
        s.time = 3.0;
        s.steps = 15;
        s.previous = Some(Previous {
            dt: 0.2,
            vx: vec![0.01, -0.02],
            vy: vec![0.0, 0.003],
            omega: vec![0.1, -0.1],
        });
        s
    }

    fn bits(s: &State) -> Vec<u64> {
        s.x.iter()
            .chain(&s.y)
            .chain(&s.theta)
            .map(|v| v.to_bits())
            .collect()
    }

    #[test]
    fn a_closing_pair_gets_the_points_its_gap_needs() {
        let mut sim = pair(0.5, knob(None)).unwrap();
        let n0 = sim.options().points;
        assert_eq!(sim.refine(), Ok(None), "resolved at creation");
        let state = closed(&sim, 0.05);
        sim.set_state(&state).unwrap();
        assert!(predicted_error(&sim.disks(), n0) > TOL);
        let n = sim.refine().unwrap().expect("refined");
        assert!(n > n0);
        assert_eq!(sim.state(), state, "state and history kept");
        assert!(predicted_error(&sim.disks(), n) <= TOL);
        let gap = sim.options().accuracy.unwrap().design_gap.unwrap();
        assert!((gap - REFINE_GAP_FRACTION * 0.05).abs() < 1e-12);
        assert_eq!(sim.refine(), Ok(None), "nothing more to do");
        assert_eq!(sim.reference_x, [0.0, 3.0], "the strain reference is kept");
        assert!(matches!(sim.flow(), Flow::Shear { rate } if *rate == 0.1));
        // the same as a simulation created for that design gap
        let mut fresh = pair(0.5, knob(Some(gap))).unwrap();
        fresh.set_state(&state).unwrap();
        assert_eq!(fresh.options(), sim.options());
        sim.step(0.2).unwrap();
        fresh.step(0.2).unwrap();
        assert_eq!(bits(&sim.state()), bits(&fresh.state()));
    }

    #[test]
    fn an_unresolvable_gap_changes_nothing() {
        let mut sim = pair(0.5, knob(None)).unwrap();
        let before = *sim.options();
        let state = closed(&sim, 1e-9);
        sim.set_state(&state).unwrap();
        assert!(sim.refine().is_err(), "more than 1024 points");
        assert_eq!(*sim.options(), before);
        assert_eq!(sim.state(), state);
        assert!(matches!(sim.flow(), Flow::Shear { .. }));
    }

    #[test]
    fn without_the_knob_nothing_is_refined() {
        let mut sim = pair(0.01, None).unwrap();
        assert_eq!(sim.refine(), Ok(None));
        assert_eq!(sim.options().points, 16);
    }
}
