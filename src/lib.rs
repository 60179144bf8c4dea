//! # janus
//!
//! A numerical kernel for two-dimensional suspensions of Janus particles: rigid
//! disks with a hydrophobic and a hydrophilic side in a viscous solvent, after
//! Fu, Ryham, Quaife and Young, *Effects of tunable hydrophobicity on the
//! collective hydrodynamics of Janus particles under flows* (`paper.tex`).
//!
//! One step of the hydrophobic-attraction-potential (HAP) mobility problem:
//!
//! 1. [`yukawa`]: the screened Laplace problem `-rho^2 Lap u + u = 0` outside the
//!    disks, `u = g` on them (paper eqs. SL, SLbc), as a second-kind double-layer
//!    equation (eq. SL_BIE2), solved by [`solve::gmres`];
//! 2. hydrophobic forces and torques from the stress tensor (eq. FandTdef) and
//!    the steric [`repulsion`];
//! 3. [`stokes`]: the rigid-body mobility problem (eqs. stokes–force);
//! 4. time integration by Adams–Bashforth 2.
//!
//! The crate is `#![no_std]` with `alloc`; the `std` feature adds clocks and
//! `std::error::Error`, the `rayon` feature parallel operator application.
#![no_std]
#![forbid(unsafe_code)]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod clock;
pub mod config;
pub mod diagnostics;
pub mod error;
pub mod flow;
pub mod geometry;
pub mod observe;
pub mod parallel;
pub mod params;
pub mod repulsion;
pub mod simulation;
pub mod solve;
pub mod special;
pub mod step;
pub mod stokes;
pub mod timestep;
pub mod yukawa;

pub use error::Error;
pub use params::Params;
pub use simulation::{Effects, Options, Particles, Simulation, State};
pub use step::StepReport;
