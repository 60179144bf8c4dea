//! The physics of one step: the screened Laplace problem of the hydrophobic
//! attraction and its forces ([`yukawa`]), the Stokes mobility problem
//! ([`stokes`]), steric [`repulsion`], background [`flow`]s, [`external`]
//! forces from a host code, and thermal fluctuations ([`brownian`]).

pub mod brownian;
pub mod external;
pub mod flow;
pub mod repulsion;
pub mod stokes;
pub mod yukawa;
