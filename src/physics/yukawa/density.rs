//! The solved double-layer densities: the solve's unknown is each disk's own
//! field on its circle, `w_j = (1/2 + D_jj)[sigma_j]` (see [`super::solve`]);
//! the density of the representation `u = sum_j D_j[sigma_j]` (eq. SL_BIE)
//! follows mode by mode, `sigma_{j,n} = w_{j,n} / lambda_n(c_j / rho)`, with
//! the multipliers `lambda_n` of [`super::layer::multipliers`].

use super::layer::multipliers;
use super::ScreenedLaplace;
use crate::check::length;
use crate::numerics::geometry::Fourier;
use crate::Error;

/// The scratch [`density`] needs for `n` points per disk: the modes (`n`),
/// `lambda` and `mu` (`n/2 + 1` each) and the multipliers' own
/// (`2 (n/2 + 1) + 2`).
pub fn density_scratch(n: usize) -> usize {
    n + 4 * (n / 2 + 1) + 2
}

/// `sigma_j` (module doc) at the `N` nodes of disk `j`
/// (`psi_k = 2 pi k / N` from its director), written to `out`, for the
/// solution `solver` holds; `fourier` has the solver's `N` points. Errors:
/// no solution (`InvalidParameter`), lengths. Allocates nothing.
pub fn density(
    solver: &ScreenedLaplace,
    fourier: &Fourier,
    j: usize,
    scratch: &mut [f64],
    out: &mut [f64],
) -> Result<(), Error> {
    if !solver.is_solved() {
        return Err(Error::InvalidParameter {
            what: "the screened-Laplace workspace holds no solution",
        });
    }
    let n = solver.points();
    length(n, fourier.len())?;
    length(n, out.len())?;
    length(density_scratch(n), scratch.len())?;
    let h1 = n / 2 + 1;
    let (sigma, rest) = scratch.split_at_mut(n);
    let (lambda, rest) = rest.split_at_mut(h1);
    let (mu, rest) = rest.split_at_mut(h1);
    multipliers(solver.source(j).radius, solver.rho(), lambda, mu, rest);
    sigma.copy_from_slice(solver.coefficients(j));
    sigma[0] /= lambda[0];
    for k in 1..n / 2 {
        sigma[2 * k - 1] /= lambda[k];
        sigma[2 * k] /= lambda[k];
    }
    sigma[n - 1] /= lambda[n / 2];
    fourier.synthesize_real(sigma, out);
    Ok(())
}
