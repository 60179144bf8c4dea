//! Holding the accuracy knob's tolerance along a run: the points per
//! particle are chosen once, from the gaps at creation ([`crate::simulation::accuracy`]),
//! and pairs that later close further are computed less accurately (the error
//! grows like `r^(0.85 N)` with the pair's limit-point ratio `r`). Refinement
//! ([`Simulation::refine`]) rebuilds the simulation with more points when the
//! accuracy model says the current closest pair needs them; adaptation
//! ([`Simulation::adapt`]) also rebuilds it with fewer when the pair has
//! separated enough (with hysteresis, [`COARSEN_FRACTION`]).

use crate::numerics::geometry::Disks;
use crate::physics::flow::Flow;
use crate::simulation::accuracy::{predicted_error_in, resolve_in};
use crate::simulation::{Options, Particles, Simulation};
use crate::{Accuracy, Error};

/// The fraction of the current closest gap that [`Simulation::refine`]
/// resolves for: headroom, so that a pair closing slowly does not rebuild the
/// simulation at every step.
pub const REFINE_GAP_FRACTION: f64 = 0.8;

/// [`Simulation::adapt`] coarsens only when the points it would choose (the
/// knob's design for [`REFINE_GAP_FRACTION`] of the closest gap, what
/// [`Simulation::refine`] would pick there) are at most this fraction of the
/// current ones. The hysteresis: at small gaps `N` grows like `g^(-a)`,
/// `a = 1/2` (`-ln r ~ 2 sqrt(g / c)` for equal radii; the knob's formula
/// gives `N(0.05 nm) = 62` and `N(0.1 nm) = 44` at 1e-3, `a = 0.49`), so
/// once the points are those of a design gap `g_d`, the next rebuild needs
/// the pair to close below about `g_d` (to refine) or to open beyond about
/// `g_d COARSEN_FRACTION^(-1/a) / REFINE_GAP_FRACTION` = `2.2 g_d` to
/// coarsen (between 2.0 and 2.6 `g_d` for design gaps from 0.004 to 0.3 nm
/// at 1e-3, from the rounding to even `N`): a pair moving within that band
/// does not rebuild at all (`tests::a_slowly_oscillating_pair_...`). A
/// step's cost grows faster than `N` (`N^1.7` between 38 and 206 points on
/// the thermal pair of `tests/brownian_boltzmann.rs`: 0.9 and 15 ms), so
/// the points kept above what the gap needs cost, just before a
/// coarsening, `(1/0.75)^1.7` = 1.6 times the step at the points for 0.8
/// of the gap (what `refine` would pick) and about
/// `(1 / (0.75 * 0.8^a))^1.7` = 2.0 times (1.8 to 2.1 over those design
/// gaps) the step of a pair resolved at its actual gap, while a wider band
/// (a smaller fraction) would cost more per step and a narrower one more
/// rebuilds.
pub const COARSEN_FRACTION: f64 = 0.75;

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
        let gap = REFINE_GAP_FRACTION * disks.min_gap_in(&mut self.cells)?;
        self.rebuild(accuracy, gap).map(Some)
    }

    /// [`Simulation::refine`], and otherwise coarsening: with the accuracy
    /// knob, when the current points resolve the configuration
    /// (`SCALE r^(0.85 N) <= tolerance`, [`crate::simulation::accuracy::predicted_error`])
    /// and the knob's design for a gap of [`REFINE_GAP_FRACTION`] `g_min`
    /// (`g_min` the closest gap now) needs `N' <= ` [`COARSEN_FRACTION`] `N`
    /// points, rebuilds the simulation at that design gap with the `N'`
    /// points. Since `r` grows as the gap closes, `N'` resolves the current
    /// pair at the tolerance: the predicted error after coarsening is at
    /// most the tolerance. Keeps what `refine` keeps (the state, the
    /// Adams–Bashforth history, the external forces, the strain reference,
    /// the flow; the thermal noise's stream is a function of the seed and
    /// the step count, both kept, so a run stays reproducible). The design
    /// gap follows the closest pair: a design gap given at creation is
    /// replaced when the pair separates (it is not a floor). Allocating:
    /// call it between steps. Returns the new points per particle; `None`
    /// when nothing changed or without the knob (also when the design for
    /// the closest gap is out of the knob's reach, over 1024 points: the
    /// current points resolve the pair, `refine` said so). Errors: those of
    /// `refine`; on error nothing changes. Not calling it leaves every run as it was:
    /// `refine` never coarsens.
    pub fn adapt(&mut self) -> Result<Option<usize>, Error> {
        let Some(accuracy) = self.options.accuracy else {
            return Ok(None);
        };
        if let Some(points) = self.refine()? {
            return Ok(Some(points));
        }
        let disks = Disks {
            x: &self.state.x,
            y: &self.state.y,
            theta: &self.state.theta,
            radius: &self.radius,
        };
        let closest = disks.min_gap_in(&mut self.cells)?;
        if !closest.is_finite() {
            // one disk: the knob's 8 points from creation on
            return Ok(None);
        }
        let gap = REFINE_GAP_FRACTION * closest;
        let design = Accuracy {
            design_gap: Some(gap),
            ..accuracy
        };
        let coarse = match resolve_in(&design, &disks, &mut self.cells) {
            Ok(coarse) => coarse,
            // a design beyond the knob's reach (more than 1024 points) is
            // finer than the current points, which resolve the pair (refine
            // said so): nothing to coarsen
            Err(Error::InvalidParameter { .. }) => return Ok(None),
            Err(e) => return Err(e),
        };
        if coarse.points as f64 > COARSEN_FRACTION * self.options.points as f64 {
            return Ok(None);
        }
        self.rebuild(accuracy, gap).map(Some)
    }

    /// The simulation rebuilt for the knob `accuracy` at design gap `gap`,
    /// keeping the state, history, external forces, strain reference and
    /// flow; its points per particle. On error nothing changes.
    fn rebuild(&mut self, accuracy: Accuracy, gap: f64) -> Result<usize, Error> {
        let options = Options {
            accuracy: Some(Accuracy {
                design_gap: Some(gap),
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
        Ok(points)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::external::External;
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
        assert_eq!(sim.adapt(), Ok(None));
        assert_eq!(sim.options().points, 16);
    }

    /// `sim` with its second disk moved to `gap` (the rest of `state` kept).
    fn at_gap(sim: &mut Simulation, state: &State, gap: f64) -> State {
        let mut s = state.clone();
        s.x[1] = 2.5 + gap;
        sim.set_state(&s).unwrap();
        s
    }

    #[test]
    fn a_separating_pair_is_coarsened_and_keeps_its_state() {
        let mut sim = pair(0.5, knob(None)).unwrap();
        let n0 = sim.options().points;
        let close = closed(&sim, 0.005);
        sim.set_state(&close).unwrap();
        let n1 = sim.adapt().unwrap().expect("refined as the pair closed");
        assert!(n1 > n0);
        // refine alone never lowers the points
        let open = at_gap(&mut sim, &close, 0.5);
        let fx = [0.5, -0.5];
        let external = crate::external::ExternalView {
            fx: &fx,
            fy: &[0.0, 0.0],
            torque: &[0.1, 0.0],
        };
        sim.set_external_forces(external).unwrap();
        assert_eq!(sim.refine(), Ok(None));
        assert_eq!(sim.options().points, n1);
        let n2 = sim
            .adapt()
            .unwrap()
            .expect("coarsened as the pair separated");
        assert!(
            n2 as f64 <= COARSEN_FRACTION * n1 as f64,
            "{n2} against {n1}"
        );
        std::println!("N: {n0} at 0.5 nm, {n1} at 0.005 nm, {n2} at 0.5 nm again");
        assert!(
            predicted_error(&sim.disks(), n2) <= TOL,
            "the tolerance holds"
        );
        let mut kept = open.clone();
        kept.external = Some(External {
            fx: fx.to_vec(),
            fy: vec![0.0, 0.0],
            torque: vec![0.1, 0.0],
        });
        assert_eq!(sim.state(), kept, "state, history and external forces kept");
        assert_eq!(sim.reference_x, [0.0, 3.0], "the strain reference is kept");
        assert_eq!(sim.external.fx, fx, "the external forces are kept");
        assert_eq!(sim.external.torque, [0.1, 0.0]);
        assert!(matches!(sim.flow(), Flow::Shear { rate } if *rate == 0.1));
        let gap = sim.options().accuracy.unwrap().design_gap.unwrap();
        assert!((gap - REFINE_GAP_FRACTION * 0.5).abs() < 1e-12);
        assert_eq!(sim.adapt(), Ok(None), "nothing more to do");
        // the same as a simulation created for that design gap, step for step
        let mut fresh = pair(0.5, knob(Some(gap))).unwrap();
        fresh.set_state(&open).unwrap();
        fresh.set_external_forces(external).unwrap();
        fresh.reference_x.copy_from_slice(&sim.reference_x);
        fresh.reference_y.copy_from_slice(&sim.reference_y);
        assert_eq!(fresh.options(), sim.options());
        sim.step(0.2).unwrap();
        fresh.step(0.2).unwrap();
        assert_eq!(bits(&sim.state()), bits(&fresh.state()));
    }

    #[test]
    fn coarsening_never_breaks_the_tolerance() {
        let mut sim = pair(0.5, knob(None)).unwrap();
        let start = closed(&sim, 0.5);
        // closing and opening in jumps of every size
        let gaps = [
            0.004, 0.006, 0.01, 0.3, 0.02, 0.05, 0.011, 2.0, 0.007, 0.9, 0.1, 0.15, 0.2, 0.04, 5.0,
            0.003, 0.0035, 0.008, 1.0,
        ];
        let mut coarsened = 0;
        for gap in gaps {
            at_gap(&mut sim, &start, gap);
            let before = sim.options().points;
            let after = sim.adapt().unwrap().unwrap_or(before);
            coarsened += usize::from(after < before);
            assert!(
                predicted_error(&sim.disks(), after) <= TOL,
                "gap {gap}: N = {after}"
            );
            if after < before {
                assert!(after as f64 <= COARSEN_FRACTION * before as f64);
            }
        }
        assert!(coarsened >= 4, "coarsened {coarsened} times");
    }

    #[test]
    fn a_slowly_oscillating_pair_does_not_rebuild_at_every_step() {
        // between 0.06 and 0.1 nm (a factor 1.7, inside the hysteresis band:
        // COARSEN_FRACTION's doc) in 400 steps of four periods, from 0.06
        let mut sim = pair(0.06, knob(None)).unwrap();
        let n0 = sim.options().points;
        let start = closed(&sim, 0.06);
        let (mut rebuilds, mut without_hysteresis) = (0, 0);
        for step in 0..400 {
            let phase = core::f64::consts::TAU * step as f64 / 100.0;
            let gap = 0.08 - 0.02 * libm::cos(phase);
            at_gap(&mut sim, &start, gap);
            // what the knob would pick for the gap as it is now
            let now = Accuracy {
                design_gap: Some(gap),
                tolerance: TOL,
            };
            let points = crate::simulation::accuracy::resolve(&now, &sim.disks())
                .unwrap()
                .points;
            without_hysteresis += usize::from(points != sim.options().points);
            rebuilds += usize::from(sim.adapt().unwrap().is_some());
            assert!(predicted_error(&sim.disks(), sim.options().points) <= TOL);
        }
        assert_eq!(rebuilds, 0, "N stays at {n0}");
        assert_eq!(sim.options().points, n0);
        assert!(
            without_hysteresis > 100,
            "a rule without the band would rebuild at {without_hysteresis} steps"
        );
        // between 0.005 and 0.5 nm (a factor 100): as the pair closes, a
        // refinement each time the gap falls below 0.8 of the last one's (at
        // most ln 100 / ln 1.25 < 21 a period), as it opens a coarsening each
        // time it grows by the band's factor (at least 1.6 at these gaps: at
        // most 10 a period); both at least once a period
        let (mut refined, mut coarsened) = (0, 0);
        for step in 0..400 {
            let phase = core::f64::consts::TAU * step as f64 / 100.0;
            let gap = libm::exp(libm::log(0.05) + libm::log(10.0) * libm::cos(phase));
            at_gap(&mut sim, &start, gap);
            let before = sim.options().points;
            if let Some(n) = sim.adapt().unwrap() {
                refined += usize::from(n > before);
                coarsened += usize::from(n < before);
            }
            assert!(predicted_error(&sim.disks(), sim.options().points) <= TOL);
        }
        assert!((4..=4 * 21).contains(&refined), "refined {refined} times");
        assert!(
            (4..=4 * 10).contains(&coarsened),
            "coarsened {coarsened} times"
        );
        std::println!("over 400 steps of a pair between 0.005 and 0.5 nm: refined {refined}, coarsened {coarsened} times");
    }

    /// A pair resolved near the cap of 1024 points, whose coarsening design
    /// (0.8 of its gap) would need more: already resolved, so nothing to do,
    /// not an error.
    #[test]
    fn a_resolved_pair_near_the_cap_is_left_alone() {
        let resolve_at = |gap: f64, design_gap: Option<f64>| {
            let (x, y, theta, radius) = ([0.0, 2.5 + gap], [0.0; 2], [0.3, 2.9], [1.25; 2]);
            let disks = Disks {
                x: &x,
                y: &y,
                theta: &theta,
                radius: &radius,
            };
            crate::simulation::accuracy::resolve(&knob(design_gap).unwrap(), &disks)
        };
        // the widest gap (in steps of 1%) whose 0.8 needs more than 1024
        // points: the least points for which the bug showed
        let gap = (0..400)
            .map(|k| 1e-4 * libm::pow(1.01, k as f64))
            .rev()
            .find(|&g| {
                resolve_at(g, None).is_ok() && resolve_at(g, Some(REFINE_GAP_FRACTION * g)).is_err()
            })
            .expect("a gap near the cap");
        let mut sim = pair(gap, knob(None)).unwrap();
        let before = *sim.options();
        assert!(before.points > 900, "N = {}", before.points);
        assert!(predicted_error(&sim.disks(), before.points) <= TOL);
        let state = sim.state();
        assert_eq!(sim.adapt(), Ok(None), "gap {gap}: N = {}", before.points);
        std::println!(
            "N = {} at {gap} nm, 0.8 of it beyond 1024 points",
            before.points
        );
        assert_eq!(*sim.options(), before);
        assert_eq!(sim.state(), state);
    }

    #[test]
    fn a_failed_adaptation_changes_nothing() {
        let mut sim = pair(0.5, knob(None)).unwrap();
        let before = *sim.options();
        let state = closed(&sim, 1e-9);
        sim.set_state(&state).unwrap();
        assert!(sim.adapt().is_err(), "more than 1024 points");
        assert_eq!(*sim.options(), before);
        assert_eq!(sim.state(), state);
        assert!(matches!(sim.flow(), Flow::Shear { .. }));
    }
}
