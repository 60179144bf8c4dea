//! The buffers of the thermal parts, made once (fallibly) so that the parts
//! allocate nothing.

use alloc::vec::Vec;

use crate::buffer::{zeros, Footprint};
use crate::physics::brownian::lanczos::LanczosWorkspace;
use crate::Error;
#[cfg(doc)]
use crate::Simulation;

/// The most mobility products one square root of a step may take
/// ([`thermal_products`]).
pub const THERMAL_PRODUCTS_MAX: usize = 100;

/// The products a step's square root may take for `nb` particles:
/// `min(3 nb, THERMAL_PRODUCTS_MAX)`. Lanczos is exact after `rank A <= 3 nb`
/// products; beyond 100 a square root that has not converged is
/// `SquareRootNoConvergence` (the step is refused).
pub fn thermal_products(nb: usize) -> usize {
    nb.saturating_mul(3).clamp(1, THERMAL_PRODUCTS_MAX)
}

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

    /// The memory [`ThermalWorkspace::new`] allocates; `None` on overflow.
    pub fn footprint(nb: usize, max: usize) -> Option<Footprint> {
        let n = nb.checked_mul(3)?;
        let v = || Footprint::of::<f64>(n);
        Footprint::total([
            LanczosWorkspace::footprint(n, max),
            v(),
            v(),
            v(),
            v(),
            v(),
            v(),
        ])
    }
}

/// What the Euler–Maruyama step needs beyond the deterministic one: the
/// workspace of the thermal parts (at most [`thermal_products`] products),
/// and the step's noise velocities `U` and drift `D`, generalised vectors of
/// `3 nb` values.
#[derive(Debug, Clone)]
pub struct ThermalStep {
    pub(crate) workspace: ThermalWorkspace,
    pub(crate) noise: Vec<f64>,
    pub(crate) drift: Vec<f64>,
}

impl ThermalStep {
    /// Buffers for `nb` particles, allocated fallibly.
    pub fn new(nb: usize) -> Result<Self, Error> {
        let n = nb.checked_mul(3);
        Ok(ThermalStep {
            workspace: ThermalWorkspace::new(nb, thermal_products(nb))?,
            noise: zeros(n)?,
            drift: zeros(n)?,
        })
    }

    /// The memory [`ThermalStep::new`] allocates; `None` on overflow.
    pub fn footprint(nb: usize) -> Option<Footprint> {
        let v = || Footprint::of::<f64>(nb.checked_mul(3)?);
        Footprint::total([
            ThermalWorkspace::footprint(nb, thermal_products(nb)),
            v(),
            v(),
        ])
    }
}
