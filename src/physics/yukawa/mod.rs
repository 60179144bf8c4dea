//! The screened Laplace (Yukawa) problem of the hydrophobic attraction
//! potential: `-rho^2 Lap u + u = 0` outside the disks, `u = g` on them
//! (paper eqs. SL, SLbc), its layer potentials, the hydrophobic stress, forces,
//! torques and free energy (eqs. FandTdef, free_energy2).

pub mod basis;
pub mod boundary_data;
pub mod coarse;
pub mod density;
pub mod dropout;
pub mod hierarchy;
pub mod ladder;
pub mod layer;
pub mod multipole;
pub mod potential;
pub mod solve;
pub mod stress;
pub mod translation;

pub use solve::ScreenedLaplace;
pub use stress::{hydrophobic_forces, ForceWorkspace, VALUES_PER_DISK};
