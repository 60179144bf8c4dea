//! Special functions the kernels need, written for `no_std`.
//!
//! * [`bessel_k`]: `K0`, `K1` and the scaled `e^x K0`, `e^x K1`, the kernels of the
//!   screened Laplace (Yukawa) layer potentials;
//! * [`bessel_i`]: `I0`, `I1` and the scaled `e^-|x| I0`, `e^-|x| I1`.
//!
//! Each is accurate to `2e-15` relative on `(0, 700]` against mpmath
//! (`scripts/bessel_reference.py`, table in `data/`).

pub mod bessel_i;
pub mod bessel_k;
#[cfg(test)]
mod reference;
mod series;

pub use bessel_i::{i0, i0e, i1, i1e};
pub use bessel_k::{k0, k0_k1, k0e, k0e_k1e, k1, k1e};
