//! Strain parameter (paper eq. SP):
//! `E = (1/N_b) sum_i || (F_i^T F_i - I) / 2 ||_F`,
//! the mean Frobenius norm of the Green–Lagrange strain of an approximate
//! deformation gradient `F_i` at each particle.
//!
//! `F_i` solves, by weighted least squares over `j != i`,
//! `a_j(t) - a_i(t) = F_i (a_j(0) - a_i(0))` with weights
//! `w_j = exp(-|a_j(0) - a_i(0)| / l)` (the paper: `l = 4c`). With
//! `r_j = a_j(0) - a_i(0)`, `b_j = a_j(t) - a_i(t)`, the normal equations give
//! `F_i = (sum w_j b_j r_j^T) (sum w_j r_j r_j^T)^{-1}`. The weights are
//! scaled by `exp(min_j |r_j| / l)`, which leaves `F_i` unchanged and keeps
//! the nearest weight 1 however large the distances are.
//!
//! Cost `O(Nb^2)`: the weights decay but have no compact support. They
//! underflow to exactly zero (so that a cut-off would change nothing, bit
//! for bit: a sum that starts at `+0` never becomes `-0`) only beyond
//! `min_j |r_j| + 745 l`, 3.7 um at `l = 4c`: more than any assembly
//! simulated. A cut-off within reach (`min_j |r_j| + 40 l`, weights below
//! `e^-40`) changes `F_i` by a relative amount that depends on the current
//! offsets `b_j` of the dropped neighbours, unbounded in general: not done.

use crate::check::{finite_slices, positive};
use crate::Error;

/// The error for a reference neighbourhood that does not determine `F_i`.
const DEGENERATE: Error = Error::InvalidParameter {
    what: "strain: the reference neighbours of a particle are collinear (or absent), so its deformation gradient is undetermined",
};

/// Relative size of `det R` below which the 2x2 normal matrix `R` counts as
/// singular: each product in `det R = R11 R22 - R12^2` carries a rounding
/// error of about `eps tr(R)^2`, so a smaller determinant is round-off.
const SINGULAR: f64 = 16.0 * f64::EPSILON;

/// Approximate deformation gradient `F_i` at particle `i` (row-major), from
/// reference centres `(x0, y0)` and current centres `(x, y)`, weight length
/// `length`. Errors: mismatched or non-finite input, `i` out of range,
/// `length <= 0`, and a collinear or empty neighbourhood (no unique `F_i`).
pub fn deformation_gradient(
    i: usize,
    x0: &[f64],
    y0: &[f64],
    x: &[f64],
    y: &[f64],
    length: f64,
) -> Result<[[f64; 2]; 2], Error> {
    let n = finite_slices(("x0", x0), &[("y0", y0), ("x", x), ("y", y)])?;
    positive("length", length)?;
    if i >= n {
        return Err(Error::InvalidParameter {
            what: "deformation_gradient: particle index out of range",
        });
    }
    gradient(i, [x0, y0], [x, y], length)
}

/// `F_i` for checked input.
fn gradient(
    i: usize,
    a0: [&[f64]; 2],
    a: [&[f64]; 2],
    length: f64,
) -> Result<[[f64; 2]; 2], Error> {
    let n = a0[0].len();
    let offset = |j: usize| {
        let r = [a0[0][j] - a0[0][i], a0[1][j] - a0[1][i]];
        let b = [a[0][j] - a[0][i], a[1][j] - a[1][i]];
        (r, b)
    };
    let nearest = (0..n)
        .filter(|&j| j != i)
        .map(|j| libm::hypot(offset(j).0[0], offset(j).0[1]))
        .fold(f64::INFINITY, f64::min);
    let mut rr = [[0.0; 2]; 2];
    let mut br = [[0.0; 2]; 2];
    for j in (0..n).filter(|&j| j != i) {
        let (r, b) = offset(j);
        let w = libm::exp(-(libm::hypot(r[0], r[1]) - nearest) / length);
        for p in 0..2 {
            for q in 0..2 {
                rr[p][q] += w * r[p] * r[q];
                br[p][q] += w * b[p] * r[q];
            }
        }
    }
    let det = rr[0][0] * rr[1][1] - rr[0][1] * rr[1][0];
    let trace = rr[0][0] + rr[1][1];
    if det.is_nan() || det <= SINGULAR * trace * trace {
        return Err(DEGENERATE);
    }
    let inv = [
        [rr[1][1] / det, -rr[0][1] / det],
        [-rr[1][0] / det, rr[0][0] / det],
    ];
    let mut f = [[0.0; 2]; 2];
    for p in 0..2 {
        for q in 0..2 {
            f[p][q] = br[p][0] * inv[0][q] + br[p][1] * inv[1][q];
        }
    }
    Ok(f)
}

/// `|| (F^T F - I) / 2 ||_F`, the Frobenius norm of the Green–Lagrange strain.
fn green_lagrange_norm(f: [[f64; 2]; 2]) -> f64 {
    let c = |p: usize, q: usize| f[0][p] * f[0][q] + f[1][p] * f[1][q];
    let (e11, e12, e22) = (c(0, 0) - 1.0, c(0, 1), c(1, 1) - 1.0);
    0.5 * libm::sqrt(e11 * e11 + 2.0 * e12 * e12 + e22 * e22)
}

/// Strain parameter `E` of eq. SP between the reference centres `(x0, y0)`
/// and the current centres `(x, y)`, with weight length `length` (the paper:
/// `4c`). Fails, rather than returning NaN, when some particle's
/// neighbourhood is degenerate (see [`deformation_gradient`]); in particular
/// a single particle (`N_b = 1`) has no strain.
pub fn strain(x0: &[f64], y0: &[f64], x: &[f64], y: &[f64], length: f64) -> Result<f64, Error> {
    let n = finite_slices(("x0", x0), &[("y0", y0), ("x", x), ("y", y)])?;
    positive("length", length)?;
    let mut sum = 0.0;
    for i in 0..n {
        sum += green_lagrange_norm(gradient(i, [x0, y0], [x, y], length)?);
    }
    Ok(sum / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;

    /// A 6 x 5 square lattice of spacing 2.6, turned by `angle`.
    fn lattice(angle: f64) -> (Vec<f64>, Vec<f64>) {
        let (s, c) = libm::sincos(angle);
        let mut x = Vec::new();
        let mut y = Vec::new();
        for iy in 0..5 {
            for ix in 0..6 {
                let (px, py) = (2.6 * ix as f64, 2.6 * iy as f64);
                x.push(c * px - s * py);
                y.push(s * px + c * py);
            }
        }
        (x, y)
    }

    /// The affine image `A p + t` of the points.
    fn map(a: [[f64; 2]; 2], t: [f64; 2], x: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>) {
        x.iter()
            .zip(y)
            .map(|(&px, &py)| {
                (
                    a[0][0] * px + a[0][1] * py + t[0],
                    a[1][0] * px + a[1][1] * py + t[1],
                )
            })
            .unzip()
    }

    #[test]
    fn simple_shear_has_its_exact_strain() {
        // F = [[1, s], [0, 1]]: F^T F - I = [[0, s], [s, s^2]], so
        // E = sqrt(2 s^2 + s^4) / 2 at every particle.
        for angle in [0.0, 0.3, 1.0, 2.5] {
            let (x0, y0) = lattice(angle);
            for s in [1e-3, 0.1, 0.5, 1.0, 2.0] {
                let (x, y) = map([[1.0, s], [0.0, 1.0]], [0.7, -3.0], &x0, &y0);
                let e = strain(&x0, &y0, &x, &y, 5.0).unwrap();
                let exact = libm::sqrt(2.0 * s * s + s.powi(4)) / 2.0;
                assert!(
                    (e - exact).abs() < 1e-12,
                    "angle {angle}, s {s}: {e} vs {exact}"
                );
                let f = deformation_gradient(7, &x0, &y0, &x, &y, 5.0).unwrap();
                for (row, want) in f.iter().zip([[1.0, s], [0.0, 1.0]]) {
                    for (v, w) in row.iter().zip(want) {
                        assert!((v - w).abs() < 1e-12);
                    }
                }
            }
        }
    }

    #[test]
    fn rigid_motion_has_no_strain() {
        let (x0, y0) = lattice(0.4);
        for phi in [0.1, 1.0, 3.0] {
            let (s, c) = libm::sincos(phi);
            let (x, y) = map([[c, -s], [s, c]], [12.0, -5.0], &x0, &y0);
            let e = strain(&x0, &y0, &x, &y, 5.0).unwrap();
            assert!(e < 1e-13, "phi {phi}: {e}");
        }
    }

    #[test]
    fn tiny_weight_length_does_not_underflow() {
        // length 1e-3 at spacing 2.6: every weight exp(-2.6 / 1e-3) underflows
        // to 0 unless rescaled; rescaled, the nearest neighbours (weight 1)
        // alone fix F; the diagonal ones (relative weight
        // exp(-(sqrt 2 - 1) 2.6 / 1e-3) = exp(-1077) = 0) drop out.
        let (x0, y0) = lattice(0.2);
        let s = 0.3;
        let (x, y) = map([[1.0, s], [0.0, 1.0]], [0.0, 0.0], &x0, &y0);
        let e = strain(&x0, &y0, &x, &y, 1e-3).unwrap();
        assert!((e - libm::sqrt(2.0 * s * s + s.powi(4)) / 2.0).abs() < 1e-12);
    }

    #[test]
    fn degenerate_neighbourhoods_are_errors() {
        let x0 = [0.0, 2.6, 5.2];
        let y0 = [0.0, 0.0, 0.0];
        assert_eq!(strain(&x0, &y0, &x0, &y0, 5.0), Err(DEGENERATE));
        assert_eq!(strain(&[0.0], &[0.0], &[0.0], &[0.0], 5.0), Err(DEGENERATE));
        assert_eq!(strain(&[], &[], &[], &[], 5.0), Err(Error::NoParticles));
        assert_eq!(
            strain(&x0, &y0, &x0, &y0, -1.0),
            Err(Error::NonPositive {
                what: "length",
                index: 0
            })
        );
        assert!(matches!(
            deformation_gradient(3, &x0, &y0, &x0, &y0, 5.0),
            Err(Error::InvalidParameter { .. })
        ));
    }
}
