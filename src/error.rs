//! The one error type of the kernel. Every fallible entry point returns
//! `Result<_, Error>`; an `Err` leaves the caller's state untouched.

use core::fmt;

/// What went wrong. Each variant is one kind of failure; the C ABI maps each to
/// its own status code.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Error {
    /// The number of collocation points per particle is odd, below 8 or above
    /// 1024.
    BadPointCount { n: usize },
    /// A configuration with no particles.
    NoParticles,
    /// Arrays that describe the same particles have different lengths.
    LengthMismatch { expected: usize, found: usize },
    /// A coordinate, angle or parameter is NaN or infinite.
    NonFinite { what: &'static str, index: usize },
    /// A radius, length or modulus that must be positive is not.
    NonPositive { what: &'static str, index: usize },
    /// A parameter outside its admissible range (the name says which).
    InvalidParameter { what: &'static str },
    /// A finite value outside its documented valid range: `what[index]` is
    /// `value`, the range is `range` (inputs outside it would hang, overflow
    /// or lose accuracy; each range's reason is documented where it is
    /// defined).
    OutOfRange {
        what: &'static str,
        index: usize,
        value: f64,
        range: &'static str,
    },
    /// Disks `i` and `j` overlap or touch.
    Overlap { i: usize, j: usize },
    /// A step's straight-line motion would bring disks `i` and `j` into
    /// overlap at some moment of the step although they are apart at its end
    /// (they would pass through each other): the step was refused.
    StepTooLarge { i: usize, j: usize },
    /// An iterative solve stopped before reaching its tolerance.
    NoConvergence { iterations: usize, residual: f64 },
    /// The Lanczos square root of the thermal noise's mobility `P M P`
    /// (`janus::brownian`) stopped after `products` mobility products, its
    /// most allowed, with the relative change of its last iterate `change`
    /// above `tolerance`: the thermal step was refused.
    SquareRootNoConvergence {
        products: usize,
        change: f64,
        tolerance: f64,
    },
    /// The Lanczos square root met a negative eigenvalue of the thermal
    /// noise's projected mobility `P M P` (below `-tol` times the largest):
    /// the discretisation does not resolve the configuration, in practice
    /// its closest pair, `pair = (i, j, gap)` (nm) when the caller knows
    /// it. The thermal step was refused.
    IndefiniteMobility { pair: Option<(usize, usize, f64)> },
    /// A caller-provided workspace is smaller than the size query asked for.
    WorkspaceTooSmall { needed: usize, given: usize },
    /// Memory for a buffer could not be reserved: `bytes` of it (`None`: its
    /// size overflows the address space). Nothing was made.
    OutOfMemory { bytes: Option<usize> },
    /// A tree's `what` (its disks, or the pairs of its far or near lists)
    /// needs `needed` entries where `reserved` were reserved at its creation:
    /// the configuration is too large or too crowded for it. The tree is left
    /// empty.
    TreeStorage {
        what: &'static str,
        needed: usize,
        reserved: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::BadPointCount { n } => write!(
                f,
                "points per particle must be even, at least 8 and at most 1024 (got {n})"
            ),
            Error::NoParticles => write!(f, "the configuration has no particles"),
            Error::LengthMismatch { expected, found } => {
                write!(f, "array length {found} does not match {expected}")
            }
            Error::NonFinite { what, index } => write!(f, "{what}[{index}] is not finite"),
            Error::NonPositive { what, index } => write!(f, "{what}[{index}] must be positive"),
            Error::InvalidParameter { what } => write!(f, "invalid parameter: {what}"),
            Error::OutOfRange {
                what,
                index,
                value,
                range,
            } => write!(f, "{what}[{index}] = {value:e} is outside {range}"),
            Error::Overlap { i, j } => write!(f, "particles {i} and {j} overlap"),
            Error::StepTooLarge { i, j } => write!(
                f,
                "the step moves particles {i} and {j} through each other (they would overlap during it): use a smaller dt"
            ),
            Error::NoConvergence {
                iterations,
                residual,
            } => write!(
                f,
                "GMRES did not converge: relative residual {residual:e} after {iterations} iterations"
            ),
            Error::SquareRootNoConvergence {
                products,
                change,
                tolerance,
            } => write!(
                f,
                "the thermal noise's Lanczos square root of the mobility P M P did not converge: relative change {change:e} after {products} mobility products, tolerance {tolerance:e} (the bound on the products: option sqrt_max_products)"
            ),
            Error::IndefiniteMobility { pair } => {
                write!(
                    f,
                    "the thermal noise's projected mobility P M P has a negative eigenvalue: \
                     its discretisation does not resolve the closest pair"
                )?;
                if let Some((i, j, gap)) = pair {
                    write!(f, " (disks {i} and {j}, gap {gap:.2e} nm)")?;
                }
                write!(
                    f,
                    "; raise the points per particle N or use the accuracy knob with refine"
                )
            }
            Error::WorkspaceTooSmall { needed, given } => write!(
                f,
                "workspace too small: {needed} values needed, {given} given"
            ),
            Error::OutOfMemory { bytes: Some(bytes) } => {
                write!(f, "out of memory: {bytes} bytes could not be reserved")
            }
            Error::OutOfMemory { bytes: None } => write!(
                f,
                "out of memory: the problem's size overflows the address space"
            ),
            Error::TreeStorage {
                what,
                needed,
                reserved,
            } => write!(
                f,
                "the tree's {what} need {needed} entries but {reserved} were reserved at its creation"
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}
