//! Iterative solvers for the boundary integral equations.
//!
//! [`gmres()`]: restarted GMRES(m) for `A x = b`, `x` minimising `||b - A x||`
//! over `x0 + K_k(A, r0)`, `K_k = span{r0, A r0, .., A^{k-1} r0}`, with the
//! Krylov basis and the Hessenberg least-squares problem stored in a
//! workspace of [`gmres_scratch`] values.
//!
//! [`Guess`]: where each of a sequence of solves starts ([`Start`]: the
//! right-hand side, or the previous solution, a warm start).
//!
//! `lu_factor`, `lu_solve` (crate-internal): dense LU with partial pivoting for the small
//! coarse-space systems of the preconditioners.

mod givens;
pub mod gmres;
pub mod guess;
pub(crate) mod lu;
pub mod vector;

pub use gmres::{gmres, gmres_scratch, FnOp, GmresInfo, GmresParams, LinOp};
pub use guess::{Guess, Start};
pub(crate) use lu::{lu_factor, lu_solve};
