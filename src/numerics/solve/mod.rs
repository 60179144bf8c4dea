//! Iterative solvers for the boundary integral equations.
//!
//! [`gmres()`]: restarted GMRES(m) for `A x = b`, `x` minimising `||b - A x||`
//! over `x0 + K_k(A, r0)`, `K_k = span{r0, A r0, .., A^{k-1} r0}`, with the
//! Krylov basis and the Hessenberg least-squares problem stored in a
//! workspace of [`gmres_scratch`] values.
//!
//! `lu_factor`, `lu_solve` (crate-internal): dense LU with partial pivoting for the small
//! coarse-space systems of the preconditioners.

mod givens;
pub mod gmres;
pub(crate) mod lu;
pub mod vector;

pub use gmres::{gmres, gmres_scratch, FnOp, GmresInfo, GmresParams, LinOp};
pub(crate) use lu::{lu_factor, lu_solve};
