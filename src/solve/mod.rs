//! Iterative solvers for the boundary integral equations.
