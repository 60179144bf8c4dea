//! The buffers of the thermal parts, made once (fallibly) so that the parts
//! allocate nothing.

use alloc::vec::Vec;

use crate::brownian::lanczos::LanczosWorkspace;
use crate::buffer::zeros;
use crate::Error;
#[cfg(doc)]
use crate::Simulation;

/// The buffers of [`Simulation::thermal_velocities`] and
/// [`Simulation::thermal_drift`] for `nb` particles: a Lanczos workspace of
/// dimension `3 nb` and at most `max` products, and six generalised vectors.
#[derive(Debug, Clone)]
pub struct ThermalWorkspace {
    pub(crate) lanczos: LanczosWorkspace,
    /// `P W`.
    pub(crate) noise: Vec<f64>,
    /// `A^{1/2} P W`.
    pub(crate) root: Vec<f64>,
    /// The projected input of a mobility product.
    pub(crate) input: Vec<f64>,
    /// The random finite difference's `P W~`.
    pub(crate) direction: Vec<f64>,
    /// The positions and angles before a displacement.
    pub(crate) saved: Vec<f64>,
    /// `A(q + delta/2 W~) W~`.
    pub(crate) plus: Vec<f64>,
}

impl ThermalWorkspace {
    /// Buffers for `nb` particles and at most `max >= 1` mobility solves per
    /// square root; allocated fallibly.
    pub fn new(nb: usize, max: usize) -> Result<Self, Error> {
        let n = nb.checked_mul(3);
        Ok(ThermalWorkspace {
            lanczos: LanczosWorkspace::new(n.ok_or(Error::OutOfMemory { bytes: None })?, max)?,
            noise: zeros(n)?,
            root: zeros(n)?,
            input: zeros(n)?,
            direction: zeros(n)?,
            saved: zeros(n)?,
            plus: zeros(n)?,
        })
    }
}
