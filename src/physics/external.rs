//! External forces and torques per particle, set by a host code (walls,
//! fields, potentials of its own): held until changed, zero at creation, and
//! added to the computed ones by every step,
//! `F_i = (F_hyd,i + F_rep,i) + F_ext,i`, `T_i = T_hyd,i + T_ext,i` (the
//! repulsion is central: no torque). Part of the state ([`State::external`]),
//! so that a checkpoint saves them.

use alloc::vec::Vec;

use crate::buffer::zeros;

use crate::check::{all_within, length, within};
use crate::simulation::{Simulation, State};
use crate::Error;

/// The range of every external force component, pN: `[-1e6, 1e6]`. The
/// model's own forces are far below it (hydrophobic forces of a few pN to
/// tens of pN, repulsion at contact about `M` times a radius); a force of
/// 1e6 pN drives an isolated disk at about 2e4 nm/ns, past the coordinate
/// range (1e6 nm) within 50 ns, so larger values are input errors, refused
/// rather than left to overflow a step's velocities.
pub const FORCES: (f64, f64) = (-1e6, 1e6);
/// [`FORCES`] as the error message quotes it.
pub const FORCE_RANGE: &str = "[-1e6, 1e6] pN";
/// The range of every external torque, pN nm: `[-1e6, 1e6]` ([`FORCES`]'s
/// reason, for the rotation).
pub const TORQUES: (f64, f64) = (-1e6, 1e6);
/// [`TORQUES`] as the error message quotes it.
pub const TORQUE_RANGE: &str = "[-1e6, 1e6] pN nm";

/// One external force component `v`, named `what`, finite and in
/// [`FORCES`] (for callers that check a value before they have an array,
/// such as the scene runner).
pub fn check_force(what: &'static str, v: f64) -> Result<(), Error> {
    within(what, 0, v, FORCES, FORCE_RANGE)
}

/// One external torque `v`, named `what`, finite and in [`TORQUES`].
pub fn check_torque(what: &'static str, v: f64) -> Result<(), Error> {
    within(what, 0, v, TORQUES, TORQUE_RANGE)
}

/// External forces `(fx[i], fy[i])` (pN) and torques `torque[i]` (pN nm),
/// one entry per particle.
#[derive(Debug, Clone, PartialEq)]
pub struct External {
    pub fx: Vec<f64>,
    pub fy: Vec<f64>,
    pub torque: Vec<f64>,
}

/// External forces and torques, borrowed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExternalView<'a> {
    pub fx: &'a [f64],
    pub fy: &'a [f64],
    pub torque: &'a [f64],
}

impl External {
    /// Zero forces and torques on `nb` particles, allocated fallibly
    /// ([`crate::buffer::zeros`]).
    pub fn zeros(nb: usize) -> Result<Self, Error> {
        Ok(External {
            fx: zeros(Some(nb))?,
            fy: zeros(Some(nb))?,
            torque: zeros(Some(nb))?,
        })
    }

    /// The forces, borrowed.
    pub fn view(&self) -> ExternalView<'_> {
        ExternalView {
            fx: &self.fx,
            fy: &self.fy,
            torque: &self.torque,
        }
    }

    /// Whether every value is `+0.0` (bit for bit: `-0.0` counts as set).
    pub(crate) fn is_zero(&self) -> bool {
        [&self.fx, &self.fy, &self.torque]
            .iter()
            .all(|v| v.iter().all(|f| f.to_bits() == 0))
    }

    /// Copies `e` in; lengths checked by the caller.
    fn copy_from(&mut self, e: ExternalView) {
        self.fx.copy_from_slice(e.fx);
        self.fy.copy_from_slice(e.fy);
        self.torque.copy_from_slice(e.torque);
    }
}

impl ExternalView<'_> {
    /// Checks lengths `nb`, then finite values in [`FORCES`] and
    /// [`TORQUES`], naming the array.
    pub(crate) fn validate(&self, nb: usize) -> Result<(), Error> {
        for s in [self.fx, self.fy, self.torque] {
            length(nb, s.len())?;
        }
        all_within("external fx", self.fx, FORCES, FORCE_RANGE)?;
        all_within("external fy", self.fy, FORCES, FORCE_RANGE)?;
        all_within("external torque", self.torque, TORQUES, TORQUE_RANGE)
    }
}

impl Simulation {
    /// Sets the external forces and torques the next steps add to the
    /// computed ones (module doc); held until changed. Errors: a length other
    /// than the particle count (`LengthMismatch`), a non-finite value
    /// (`NonFinite`, naming the array), a value outside [`FORCES`] or
    /// [`TORQUES`] (`OutOfRange`); on error nothing changes. Allocates
    /// nothing.
    pub fn set_external_forces(&mut self, external: ExternalView) -> Result<(), Error> {
        external.validate(self.len())?;
        self.external.copy_from(external);
        self.fresh = false;
        Ok(())
    }

    /// The external forces and torques in effect (zero unless set).
    pub fn external_forces(&self) -> ExternalView<'_> {
        self.external.view()
    }

    /// `state.external` checked, for [`Simulation::set_state`].
    pub(crate) fn check_external(&self, state: &State) -> Result<(), Error> {
        match &state.external {
            Some(e) => e.view().validate(self.len()),
            None => Ok(()),
        }
    }

    /// Sets `state.external` (zeros for `None`), once checked.
    pub(crate) fn restore_external(&mut self, state: &State) {
        match &state.external {
            Some(e) => self.external.copy_from(e.view()),
            None => {
                for v in [
                    &mut self.external.fx,
                    &mut self.external.fy,
                    &mut self.external.torque,
                ] {
                    v.fill(0.0);
                }
            }
        }
    }

    /// The external forces for [`State::external`]: `None` when all zero.
    pub(crate) fn saved_external(&self) -> Option<External> {
        (!self.external.is_zero()).then(|| self.external.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::flow::Flow;
    use crate::{Accuracy, Options, Params, Particles};
    use alloc::vec;

    /// Three particles in shear, the accuracy knob on (so that `refine` can
    /// rebuild), at spacing `d`.
    fn three(d: f64) -> Simulation {
        let (x, y, theta) = ([0.0, d, 0.5 * d], [0.0, 0.0, 0.9 * d], [0.3, 2.0, -1.2]);
        let particles = Particles {
            x: &x,
            y: &y,
            theta: &theta,
            b: &[1.0; 3],
            radius: &[1.25; 3],
        };
        let options = Options {
            accuracy: Some(Accuracy {
                tolerance: 1e-3,
                design_gap: None,
            }),
            ..Options::default()
        };
        Simulation::new(
            Params::default(),
            options,
            Flow::Shear { rate: 0.05 },
            particles,
        )
        .unwrap()
    }

    const FX: [f64; 3] = [0.4, -1.1, 0.25];
    const FY: [f64; 3] = [-0.7, 0.3, 0.9];
    const T: [f64; 3] = [0.2, 0.6, -0.5];

    fn view() -> ExternalView<'static> {
        ExternalView {
            fx: &FX,
            fy: &FY,
            torque: &T,
        }
    }

    fn bits(sim: &mut Simulation) -> Vec<u64> {
        let d = sim.dynamics().unwrap().clone();
        [d.fx, d.fy, d.torque, d.vx, d.vy, d.omega]
            .concat()
            .iter()
            .chain(&sim.state().x)
            .map(|v| v.to_bits())
            .collect()
    }

    /// The forces are added to the step's, saved by `state`, restored by
    /// `set_state` (zeros for `None`), kept by `refine`; bad ones are refused
    /// with nothing changed.
    #[test]
    fn held_saved_restored_and_checked() {
        let mut sim = three(3.0);
        let plain = sim.dynamics().unwrap().fx.clone();
        assert_eq!(sim.state().external, None);
        sim.set_external_forces(view()).unwrap();
        let d = sim.dynamics().unwrap();
        for i in 0..3 {
            assert_eq!(d.fx[i].to_bits(), (plain[i] + FX[i]).to_bits());
        }
        sim.step(0.01).unwrap();
        let saved = sim.state();
        assert_eq!(saved.external.as_ref().unwrap().view(), view());
        let mut resumed = three(3.0);
        resumed.set_state(&saved).unwrap();
        sim.step(0.01).unwrap();
        resumed.step(0.01).unwrap();
        assert_eq!(bits(&mut resumed), bits(&mut sim));

        // refused: NaN, inf, wrong lengths; nothing changes
        let before = bits(&mut sim);
        let nan = [0.0, f64::NAN, 0.0];
        for bad in [
            ExternalView { fy: &nan, ..view() },
            ExternalView {
                torque: &[f64::INFINITY, 0.0, 0.0],
                ..view()
            },
            ExternalView {
                fx: &FX[..2],
                ..view()
            },
        ] {
            assert!(sim.set_external_forces(bad).is_err());
        }
        // finite but beyond the ranges (1e300 once overflowed a step's
        // velocities); the bounds themselves are accepted
        for (huge, what) in [
            (
                ExternalView {
                    fx: &[0.0, 0.0, 1e300],
                    ..view()
                },
                "external fx",
            ),
            (
                ExternalView {
                    fy: &[-1.000001e6, 0.0, 0.0],
                    ..view()
                },
                "external fy",
            ),
            (
                ExternalView {
                    torque: &[0.0, 2e6, 0.0],
                    ..view()
                },
                "external torque",
            ),
        ] {
            assert!(matches!(
                sim.set_external_forces(huge),
                Err(Error::OutOfRange { what: w, .. }) if w == what
            ));
        }
        assert_eq!(bits(&mut sim), before);
        let bounds = ExternalView {
            fx: &[1e6, -1e6, 0.0],
            fy: &[0.0; 3],
            torque: &[-1e6, 1e6, 0.0],
        };
        let mut edge = three(3.0);
        edge.set_external_forces(bounds).unwrap();
        assert_eq!(edge.external_forces(), bounds);
        let mut spoiled = sim.state();
        spoiled.external.as_mut().unwrap().fx[1] = f64::NAN;
        assert!(matches!(
            sim.set_state(&spoiled),
            Err(Error::NonFinite {
                what: "external fx",
                index: 1
            })
        ));
        assert_eq!(bits(&mut sim), before);
        assert_eq!(sim.external_forces(), view());

        // a state without external forces zeroes them
        let mut cleared = sim.state();
        cleared.external = None;
        sim.set_state(&cleared).unwrap();
        assert_eq!(sim.state().external, None);

        // refinement keeps them
        let mut close = three(2.56);
        close.set_external_forces(view()).unwrap();
        let mut packed = close.state();
        (packed.x, packed.y) = (vec![0.0, 2.52, 1.26], vec![0.0, 0.0, 2.2]);
        close.set_state(&packed).unwrap();
        assert!(close.refine().unwrap().is_some());
        assert_eq!(close.external_forces(), view());
    }
}
