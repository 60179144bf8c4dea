//! Disk geometry: the particles as circles, their collocation nodes, and the
//! trigonometric (Fourier) representation of functions on each circle.
//!
//! Disk `i` has centre `a_i`, radius `c_i` and director angle `theta_i`. Its
//! `N` collocation nodes sit at the angles `theta_i + 2 pi k / N`, `k = 0..N`,
//! so the discretisation turns with the particle: rotating a configuration
//! rotates every node, and results are rotation-equivariant to round-off.

pub mod cells;
pub mod disks;
pub mod fourier;
pub mod sweep;

pub use disks::Disks;
pub use fourier::Fourier;
