//! The numerics the physics is built on: special functions, disk geometry and
//! trigonometric interpolation, linear solvers, time integration, and the adaptive quadtree of the
//! hierarchical interactions.

pub mod geometry;
pub mod solve;
pub mod special;
pub mod timestep;
pub mod tree;
