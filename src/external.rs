//! External forces and torques per particle, set by a host code (walls,
//! fields, potentials of its own): held until changed, zero at creation, and
//! added to the computed ones by every step,
//! `F_i = (F_hyd,i + F_rep,i) + F_ext,i`, `T_i = T_hyd,i + T_ext,i` (the
//! repulsion is central: no torque). Part of the state ([`State::external`]),
//! so that a checkpoint saves them.

use alloc::vec;
use alloc::vec::Vec;

use crate::check::finite_of_length;
use crate::simulation::{Simulation, State};
use crate::Error;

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
    /// Zero forces and torques on `nb` particles.
    pub fn zeros(nb: usize) -> Self {
        External {
            fx: vec![0.0; nb],
            fy: vec![0.0; nb],
            torque: vec![0.0; nb],
        }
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
    /// Checks lengths `nb` and finite values, naming the array.
    pub(crate) fn validate(&self, nb: usize) -> Result<(), Error> {
        finite_of_length("external fx", self.fx, nb)?;
        finite_of_length("external fy", self.fy, nb)?;
        finite_of_length("external torque", self.torque, nb)
    }
}

impl Simulation {
    /// Sets the external forces and torques the next steps add to the
    /// computed ones (module doc); held until changed. Errors: a length other
    /// than the particle count (`LengthMismatch`), a non-finite value
    /// (`NonFinite`, naming the array); on error nothing changes. Allocates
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
