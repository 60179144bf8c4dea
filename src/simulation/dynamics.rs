//! What a step computes at the current state: forces, torques, velocities
//! and the free energy.

use alloc::vec::Vec;

use crate::buffer::zeros;
use crate::Error;

/// The free energy at the current state (eq. free_energy), pN (= pN nm / nm:
/// the energy of a 2D system is a force).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Energy {
    pub hydrophobic: f64,
    pub repulsion: f64,
}

impl Energy {
    /// `hydrophobic + repulsion`.
    pub fn total(&self) -> f64 {
        self.hydrophobic + self.repulsion
    }
}

/// Forces, torques and velocities at the current state (forces and torques
/// include the external ones).
#[derive(Debug, Clone, Default)]
pub struct Dynamics {
    pub fx: Vec<f64>,
    pub fy: Vec<f64>,
    pub torque: Vec<f64>,
    pub vx: Vec<f64>,
    pub vy: Vec<f64>,
    pub omega: Vec<f64>,
    pub energy: Energy,
}

impl Dynamics {
    pub(crate) fn zeros(nb: usize) -> Result<Self, Error> {
        Ok(Dynamics {
            fx: zeros(Some(nb))?,
            fy: zeros(Some(nb))?,
            torque: zeros(Some(nb))?,
            vx: zeros(Some(nb))?,
            vy: zeros(Some(nb))?,
            omega: zeros(Some(nb))?,
            energy: Energy::default(),
        })
    }
}
