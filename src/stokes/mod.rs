//! The Stokes mobility problem of rigid disks in a viscous solvent.

pub mod complex;
pub mod exterior;
pub mod field;
pub mod frames;
pub mod interaction;
pub mod mobility;
pub mod singularity;

pub use field::fluid_velocity;
pub use frames::node_positions;
pub use mobility::{solve_mobility, MobilityInfo, MobilityInput, MobilityWorkspace};
