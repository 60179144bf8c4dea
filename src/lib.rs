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
//!    equation (eq. SL_BIE2), solved by [`solve::gmres()`];
//! 2. hydrophobic forces and torques from the stress tensor (eq. FandTdef) and
//!    the steric [`repulsion`];
//! 3. [`stokes`]: the rigid-body mobility problem (eqs. stokes–force);
//! 4. time integration by Adams–Bashforth 2.
//!
//! ```
//! use janus::flow::Flow;
//! use janus::simulation::{Options, Particles, Simulation};
//! use janus::Params;
//!
//! // Two amphiphilic particles (b = 1), tails facing, in a shear flow.
//! let (x, y, theta) = ([0.0, 3.5], [0.0, 0.0], [0.0, core::f64::consts::PI]);
//! let (b, radius) = ([1.0, 1.0], [1.25, 1.25]);
//! let particles = Particles { x: &x, y: &y, theta: &theta, b: &b, radius: &radius };
//! let mut sim = Simulation::new(Params::default(), Options::default(), Flow::Shear { rate: 0.05 }, particles)?;
//! let report = sim.step(0.2)?;
//! assert!(report.hydrophobic.is_some() && report.mobility.is_some());
//! let d = sim.dynamics()?;
//! assert!(d.fx[0] > 0.0 && d.fx[1] < 0.0); // they attract
//! # Ok::<(), janus::Error>(())
//! ```
//!
//! The crate is `#![no_std]` with `alloc`; the `std` feature adds clocks and
//! `std::error::Error`, the `rayon` feature parallel operator application.
#![no_std]
#![forbid(unsafe_code)]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

// The layers, bottom up: numerics (special functions, geometry, solvers, time
// integration), the physics built on them, the simulation that composes the
// physics; infrastructure (errors, parameters, buffers, checks, clocks,
// parallelism) beside them.
pub mod numerics;
pub mod physics;
pub mod simulation;

pub mod buffer;
mod check;
pub mod clock;
pub mod error;
pub mod parallel;
pub mod params;

// The public paths of the first releases (`janus::yukawa`, `janus::step`, ...)
// stay valid: the layered modules are re-exported at the root.
pub use numerics::{geometry, solve, special, timestep};
pub use physics::{brownian, external, flow, repulsion, stokes, yukawa};
pub use simulation::{accuracy, config, diagnostics, observe, parts, refine, step};

pub use accuracy::Accuracy;
pub use error::Error;
pub use params::Params;
pub use simulation::{Effects, Options, Particles, Simulation, SolverGuess, State, StateView};
pub use step::StepReport;
