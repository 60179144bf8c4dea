//! The Stokes mobility problem of rigid disks in a viscous solvent.

pub mod complex;
pub mod exterior;
pub mod singularity;
