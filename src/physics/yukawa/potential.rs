//! The screened-Laplace layer potentials of densities on a set of circles,
//! evaluated at arbitrary targets on or outside the circles (the building
//! block the C ABI exposes):
//!
//! ```text
//! S[sigma](x) = sum_j int_{Gamma_j} G(x - y) sigma_j(y) ds_y                 (eq. SLP)
//! D[sigma](x) = sum_j int_{Gamma_j} dG(x - y)/dnu_y sigma_j(y) ds_y          (eq. SL_BIE)
//! G(x) = K_0(|x|/rho) / (2 pi),
//! ```
//!
//! each `sigma_j` the trigonometric interpolant of its values at the `N` nodes
//! of disk `j`. Both are exact Fourier–Bessel series ([`super::layer`]), so a
//! target may sit arbitrarily close to a circle; on circle `j` itself the value
//! is the exterior limit (for `D`: `sigma/2 + PV D[sigma]`, eq. SL_BIE2; `S` is
//! continuous), `nu` the outward normal. A target counts as on circle `j`
//! when `| |x - a_j| - c_j | <= 16 eps max(|a_j|, |x|, c_j)` (the rounding
//! of the coordinates: [`crate::numerics::geometry::disks::on_circle_band`]); targets
//! inside a disk by more are an error.

use super::basis::{bessel_k_ratios, field, FieldValue, SourceDisk};
use super::layer::multipliers;
use crate::buffer::{filled, zeros};
use crate::check::{finite_field, finite_of_length, length, targets};
use crate::numerics::geometry::{Disks, Fourier};
use crate::Error;

/// Which layer potential.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layer {
    /// The single layer `S`.
    Single,
    /// The double layer `D` (exterior limit on the circles).
    Double,
}

/// Multiplies real Fourier coefficients (layout of [`crate::numerics::geometry::fourier`])
/// by the mode multipliers `m[n]`.
pub fn scale_modes(coeffs: &mut [f64], m: &[f64]) {
    let n = coeffs.len();
    coeffs[0] *= m[0];
    for k in 1..n / 2 {
        coeffs[2 * k - 1] *= m[k];
        coeffs[2 * k] *= m[k];
    }
    coeffs[n - 1] *= m[n / 2];
}

/// `S[sigma]` or `D[sigma]` (see the module doc) at the targets `(tx, ty)`,
/// written to `out`, and its gradient if `grad` is given. `density` holds
/// `sigma_j` at node `k` of disk `j` at index `j N + k`. Allocates `O(N Nb)`
/// temporaries.
#[allow(clippy::too_many_arguments)]
pub fn layer_potential(
    layer: Layer,
    disks: &Disks,
    rho: f64,
    n: usize,
    density: &[f64],
    tx: &[f64],
    ty: &[f64],
    out: &mut [f64],
    mut grad: Option<(&mut [f64], &mut [f64])>,
) -> Result<(), Error> {
    let fourier = Fourier::new(n)?;
    disks.validate()?;
    // The backward recurrence of the I_n ratios takes O(c/rho) steps.
    crate::params::screening(rho, disks.radius)?;
    let nb = disks.len();
    finite_of_length("density", density, nb * n)?;
    let m = tx.len();
    targets(tx, ty)?;
    length(m, out.len())?;
    if let Some((gx, gy)) = &grad {
        length(m, gx.len())?;
        length(m, gy.len())?;
    }
    if tx
        .iter()
        .zip(ty)
        .any(|(&x, &y)| disks.containing(x, y).is_some())
    {
        return Err(Error::InvalidParameter {
            what: "target point inside a particle",
        });
    }

    let h1 = n / 2 + 1;
    let mut coeffs = zeros(nb.checked_mul(n))?;
    let mut qz = zeros(nb.checked_mul(h1))?;
    let mut sources = filled(Some(nb), SourceDisk::default())?;
    let (mut lambda, mut mu) = (zeros(Some(h1))?, zeros(Some(h1))?);
    let mut scratch = zeros(Some(2 * h1 + 2))?;
    for j in 0..nb {
        let s = SourceDisk::new(disks.x[j], disks.y[j], disks.theta[j], disks.radius[j], rho);
        bessel_k_ratios(s.z, &mut qz[j * h1..(j + 1) * h1]);
        multipliers(s.radius, rho, &mut lambda, &mut mu, &mut scratch);
        let c = &mut coeffs[j * n..(j + 1) * n];
        fourier.analyze_real(&density[j * n..(j + 1) * n], c);
        scale_modes(c, if layer == Layer::Single { &mu } else { &lambda });
        sources[j] = s;
    }
    for k in 0..m {
        let total: FieldValue = (0..nb)
            .map(|j| {
                field::<true>(
                    &coeffs[j * n..(j + 1) * n],
                    &sources[j],
                    &qz[j * h1..(j + 1) * h1],
                    rho,
                    tx[k],
                    ty[k],
                )
            })
            .sum();
        out[k] = total.u;
        if let Some((gx, gy)) = &mut grad {
            gx[k] = total.gx;
            gy[k] = total.gy;
        }
    }
    finite_field("layer potential", out, &grad)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::special::{k0, k1};
    use alloc::vec::Vec;
    use core::f64::consts::PI;

    /// Direct trapezoid rule (`m` points a circle) of the pointwise kernels;
    /// exponentially accurate for targets well away from the circles.
    fn quadrature(
        layer: Layer,
        disks: &Disks,
        rho: f64,
        sigma: &dyn Fn(usize, f64) -> f64,
        x: f64,
        y: f64,
    ) -> f64 {
        let m = 2048;
        let mut s = 0.0;
        for j in 0..disks.len() {
            let c = disks.radius[j];
            for k in 0..m {
                let psi = 2.0 * PI * k as f64 / m as f64;
                let a = disks.theta[j] + psi;
                let (nx, ny) = (libm::cos(a), libm::sin(a));
                let (px, py) = (disks.x[j] + c * nx, disks.y[j] + c * ny);
                let (dx, dy) = (x - px, y - py);
                let r = libm::hypot(dx, dy);
                let kernel = match layer {
                    Layer::Single => k0(r / rho) / (2.0 * PI),
                    Layer::Double => k1(r / rho) / (2.0 * PI * rho) * (dx * nx + dy * ny) / r,
                };
                s += kernel * sigma(j, psi) * 2.0 * PI * c / m as f64;
            }
        }
        s
    }

    #[test]
    fn matches_quadrature_of_the_kernels_away_from_the_circles() {
        let (x, y, t, r) = ([0.0, 4.0], [0.0, 1.0], [0.4, -1.2], [1.25, 0.9]);
        let disks = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        let rho = 2.0;
        let n = 16;
        // A trigonometric polynomial of degree 5 per disk: exact at N = 16.
        let sigma = |j: usize, psi: f64| {
            1.0 + j as f64 + 0.5 * libm::cos(psi) - 0.3 * libm::sin(2.0 * psi)
                + 0.2 * libm::cos(5.0 * psi + j as f64)
        };
        let density: Vec<f64> = (0..2)
            .flat_map(|j| (0..n).map(move |k| sigma(j, 2.0 * PI * k as f64 / n as f64)))
            .collect();
        let (tx, ty) = ([2.0, -3.0, 6.5, 1.0], [3.0, 0.5, -1.0, -2.5]);
        for layer in [Layer::Single, Layer::Double] {
            let mut out = [0.0; 4];
            layer_potential(layer, &disks, rho, n, &density, &tx, &ty, &mut out, None).unwrap();
            for k in 0..4 {
                let q = quadrature(layer, &disks, rho, &sigma, tx[k], ty[k]);
                assert!(
                    (out[k] - q).abs() <= 1e-13 * q.abs().max(1e-3),
                    "{layer:?} target {k}: {} vs {q}",
                    out[k]
                );
            }
        }
    }

    #[test]
    fn double_layer_of_a_constant_on_one_circle() {
        // D[1] outside a circle is lambda_0 K0(r/rho)/K0(z) (mode 0 only); its
        // exterior limit is lambda_0 = z I1(z) K0(z) -> 0 as z -> 0.
        let (x, y, t, r) = ([0.0], [0.0], [0.0], [1.25]);
        let disks = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        let rho = 5.0;
        let z = 1.25 / rho;
        let density = [1.0; 16];
        let mut out = [0.0; 2];
        layer_potential(
            Layer::Double,
            &disks,
            rho,
            16,
            &density,
            &[1.25, 3.0],
            &[0.0, 0.0],
            &mut out,
            None,
        )
        .unwrap();
        let lambda0 = z * crate::numerics::special::i1(z) * k0(z);
        assert!((out[0] - lambda0).abs() < 1e-15, "{} vs {lambda0}", out[0]);
        assert!((out[1] - lambda0 * k0(3.0 / rho) / k0(z)).abs() < 1e-15);
        // DESIGN.md quotes three digits: 0.0486 (lambda_0 = 0.048549...).
        assert!((lambda0 - 0.0486).abs() < 1e-4, "{lambda0}");
    }

    #[test]
    fn rejects_targets_inside_and_bad_sizes() {
        let (x, y, t, r) = ([0.0], [0.0], [0.0], [1.25]);
        let disks = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        let mut out = [0.0];
        let d = [1.0; 16];
        let mut single = |rho: f64, n: usize, density: &[f64], tx: f64| {
            layer_potential(
                Layer::Single,
                &disks,
                rho,
                n,
                density,
                &[tx],
                &[0.0],
                &mut out,
                None,
            )
        };
        assert!(single(5.0, 16, &d, 0.5).is_err(), "target inside");
        assert!(single(5.0, 15, &d[..15], 3.0).is_err(), "odd N");
        assert!(single(5.0, 16, &d[..8], 3.0).is_err(), "short density");
        assert!(single(0.0, 16, &d, 3.0).is_err(), "rho = 0");
        assert_eq!(out[0], 0.0);
    }
}
