//! The buffers of the thermal parts, made once (fallibly) so that the parts
//! allocate nothing.

use alloc::vec::Vec;

use crate::buffer::{zeros, Footprint};
use crate::physics::brownian::lanczos::LanczosWorkspace;
use crate::Error;
#[cfg(doc)]
use crate::Simulation;

/// The default of [`crate::Options::sqrt_max_products`], the most mobility
/// products one square root of a step may take ([`thermal_products`]):
/// 100. Measured: 17 products for six disks, 38 and 46 for 36 and 49 disks
/// 0.3 nm apart, about 35 for 60 particles at a square-root tolerance of
/// 1e-5 to 1e-6 (README, thermal section).
pub const THERMAL_PRODUCTS_MAX: usize = 100;

/// The valid range of [`crate::Options::sqrt_max_products`]: `[1, 1000]`.
/// At least one product is needed to start the Krylov space (with 1 only a
/// noise whose Krylov space is invariant after one product converges: the
/// convergence check compares two successive roots, so any other step is
/// refused); above 1000 the
/// Lanczos workspace (`8 (3 nb + 1) max + 8 max^2` bytes: 8 MB of its
/// projection alone at 1000) and its full re-orthogonalisation (`O(max^2
/// nb)` a step) outgrow any use: a square root that has not converged in
/// 1000 products is not converging.
pub const SQRT_MAX_PRODUCTS: (usize, usize) = (1, 1000);

/// [`SQRT_MAX_PRODUCTS`] as the error names it.
pub const SQRT_MAX_PRODUCTS_RANGE: &str = "[1, 1000]";

/// Checks `max` against [`SQRT_MAX_PRODUCTS`]: else `OutOfRange` naming
/// `sqrt_max_products`.
pub fn check_sqrt_max_products(max: usize) -> Result<(), Error> {
    let (lo, hi) = SQRT_MAX_PRODUCTS;
    match (lo..=hi).contains(&max) {
        true => Ok(()),
        false => Err(Error::OutOfRange {
            what: "sqrt_max_products",
            index: 0,
            value: max as f64,
            range: SQRT_MAX_PRODUCTS_RANGE,
        }),
    }
}

/// The products a step's square root may take for `nb` particles and the
/// option's bound `max` ([`crate::Options::sqrt_max_products`]):
/// `min(3 nb, max)`, at least 1. Lanczos is exact after `rank A <= 3 nb`
/// products; a square root that has not converged within `max` is
/// `SquareRootNoConvergence` (the step is refused).
pub fn thermal_products(nb: usize, max: usize) -> usize {
    nb.saturating_mul(3).min(max).max(1)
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
    /// Buffers for `nb` particles and square roots of at most `max`
    /// products ([`thermal_products`]), allocated fallibly.
    pub fn new(nb: usize, max: usize) -> Result<Self, Error> {
        let n = nb.checked_mul(3);
        Ok(ThermalStep {
            workspace: ThermalWorkspace::new(nb, thermal_products(nb, max))?,
            noise: zeros(n)?,
            drift: zeros(n)?,
        })
    }

    /// The memory [`ThermalStep::new`] allocates; `None` on overflow.
    pub fn footprint(nb: usize, max: usize) -> Option<Footprint> {
        let v = || Footprint::of::<f64>(nb.checked_mul(3)?);
        Footprint::total([
            ThermalWorkspace::footprint(nb, thermal_products(nb, max)),
            v(),
            v(),
        ])
    }
}
