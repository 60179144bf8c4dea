//! `A^{1/2} b` for a symmetric positive semi-definite operator `A` given only
//! through products `A v`, by the Lanczos method (module doc of
//! [`crate::physics::brownian`]): with `v_1 = b/|b|`, the recurrence
//! `beta_j v_{j+1} = A v_j - sum_{i <= j} h_ij v_i`, `h_ij = v_i^T A v_j`
//! (full re-orthogonalisation against every earlier `v_i`, so the basis stays
//! orthonormal to round-off; for a symmetric `A` only `h_jj = alpha_j` and
//! `h_{j-1,j} = beta_{j-1}` are nonzero, the three-term recurrence),
//! `T_k` the symmetric part of the projection `H_k = V_k^T A V_k`
//! (`H_k` has `h_ij` above its diagonal and `beta` below), and
//!
//! `y_k = |b| V_k T_k^{1/2} e_1`,
//!
//! `T_k^{1/2} = Q diag(sqrt(lambda)) Q^T` from [`symmetric_eigen`]. For a
//! symmetric `A`, `T_k = tridiag(beta, alpha, beta)`. For an `A` symmetric
//! only to a discretisation error (the grand mobility), `T_k = V_k^T ((A +
//! A^T)/2) V_k`: a Galerkin projection of the symmetric part, positive
//! semi-definite whenever that is, so `y_k` converges to `((A + A^T)/2)^{1/2}
//! b` and the asymmetry can no longer make a Ritz value negative (the
//! tridiagonal of `alpha, beta` alone could: at a 0.05 nm gap with `N = 16`
//! the asymmetry, 5e-3 of `max|M|`, exceeds the squeeze mode's eigenvalue,
//! and the square root refused every step). Exact once
//! the Krylov space is invariant (`beta_k = 0`, at most `rank A` products;
//! taken as `beta_k <= tol max|alpha|`); otherwise stopped when
//! `|y_k - y_{k-1}| <= tol |y_k|`.

use alloc::vec::Vec;

use crate::buffer::{zeros, Footprint};
use crate::numerics::solve::vector::{dot, norm};
use crate::physics::brownian::eigen::symmetric_eigen;
use crate::Error;

/// What a square root took.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LanczosReport {
    /// Products `A v`.
    pub products: usize,
    /// `|y_k - y_{k-1}| / |y_k|` at the stop (0 when the space was invariant).
    pub change: f64,
}

/// The buffers of square roots of dimension `n` with at most `max` products.
#[derive(Debug, Clone)]
pub struct LanczosWorkspace {
    n: usize,
    max: usize,
    /// `v_1 .. v_{max+1}`, `n` values each.
    basis: Vec<f64>,
    /// `h_ij = v_i^T A v_j`, `i <= j`, at `i max + j` (`max^2`).
    h: Vec<f64>,
    /// `T_k`, then its eigenvalues on the diagonal (`max^2`).
    t: Vec<f64>,
    /// The eigenvectors of `T_k` (`max^2`).
    q: Vec<f64>,
    /// `T_k^{1/2} e_1` (`max`).
    coef: Vec<f64>,
    /// The product `A v_j`, then the next basis vector.
    w: Vec<f64>,
    current: Vec<f64>,
    previous: Vec<f64>,
    alpha: Vec<f64>,
    beta: Vec<f64>,
}

impl LanczosWorkspace {
    /// Buffers for vectors of length `n` and at most `max >= 1` products,
    /// allocated fallibly (`OutOfMemory`).
    pub fn new(n: usize, max: usize) -> Result<Self, Error> {
        if max == 0 {
            return Err(Error::InvalidParameter {
                what: "lanczos: max products must be at least 1",
            });
        }
        let square = max.checked_mul(max);
        let basis = n.checked_mul(max + 1);
        Ok(LanczosWorkspace {
            n,
            max,
            basis: zeros(basis)?,
            h: zeros(square)?,
            t: zeros(square)?,
            q: zeros(square)?,
            coef: zeros(Some(max))?,
            w: zeros(Some(n))?,
            current: zeros(Some(n))?,
            previous: zeros(Some(n))?,
            alpha: zeros(Some(max))?,
            beta: zeros(Some(max))?,
        })
    }

    /// The memory [`LanczosWorkspace::new`] allocates for `n` and `max`:
    /// the basis `n (max + 1)`, `H`, `T` and its eigenvectors `max^2` each, four
    /// vectors of `max` and three of `n` values; `None` on overflow.
    pub fn footprint(n: usize, max: usize) -> Option<Footprint> {
        let square = || Footprint::of::<f64>(max.checked_mul(max)?);
        let of_max = || Footprint::of::<f64>(max);
        let of_n = || Footprint::of::<f64>(n);
        Footprint::total([
            Footprint::of::<f64>(n.checked_mul(max.checked_add(1)?)?),
            square(),
            square(),
            square(),
            of_max(),
            of_n(),
            of_n(),
            of_n(),
            of_max(),
            of_max(),
        ])
    }

    /// The vector length.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether the vectors are empty.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
}

/// An operator given by its products: `apply(v, Av)`.
pub type Operator<'a> = dyn FnMut(&[f64], &mut [f64]) -> Result<(), Error> + 'a;

/// `out = A^{1/2} b` to relative change `tol` in `(0, 1)`, `A` applied by
/// `apply(v, Av)`. Errors: `LengthMismatch`; `SquareRootNoConvergence` after
/// the workspace's `max` products; `IndefiniteMobility` (no pair) when a Ritz value is below
/// `-tol` times the largest (`A` is not semi-definite); any error of `apply`.
/// `out` is written only on success; allocates nothing.
pub fn lanczos_sqrt(
    ws: &mut LanczosWorkspace,
    b: &[f64],
    out: &mut [f64],
    tol: f64,
    apply: &mut Operator<'_>,
) -> Result<LanczosReport, Error> {
    let n = ws.n;
    crate::check::length(n, b.len())?;
    crate::check::length(n, out.len())?;
    if !(tol > 0.0 && tol < 1.0) {
        return Err(Error::InvalidParameter {
            what: "lanczos: tol must be in (0, 1)",
        });
    }
    let beta0 = norm(b);
    if beta0 == 0.0 {
        out.fill(0.0);
        return Ok(LanczosReport::default());
    }
    for (v, x) in ws.basis[..n].iter_mut().zip(b) {
        *v = x / beta0;
    }
    let mut change = f64::INFINITY;
    for j in 0..ws.max {
        let done = &ws.basis[..(j + 1) * n];
        let vj = &done[j * n..];
        apply(vj, &mut ws.w)?;
        ws.alpha[j] = dot(vj, &ws.w);
        for i in 0..=j {
            ws.h[i * ws.max + j] = 0.0;
        }
        // Full re-orthogonalisation (twice is enough: Giraud et al. 2005);
        // the coefficients of both passes sum to `h_ij`.
        for _ in 0..2 {
            for i in 0..=j {
                let vi = &done[i * n..(i + 1) * n];
                let c = dot(vi, &ws.w);
                for (w, v) in ws.w.iter_mut().zip(vi) {
                    *w -= c * v;
                }
                ws.h[i * ws.max + j] += c;
            }
        }
        ws.beta[j] = norm(&ws.w);
        ritz_sqrt(ws, j + 1, tol)?;
        let k = j + 1;
        ws.current.fill(0.0);
        for l in 0..k {
            let c = beta0 * ws.coef[l];
            for (y, v) in ws.current.iter_mut().zip(&ws.basis[l * n..(l + 1) * n]) {
                *y += c * v;
            }
        }
        let size = norm(&ws.current);
        // The next basis vector's weight below the tolerance: the space is
        // invariant to the accuracy of the products.
        let largest = ws.alpha[..k].iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let invariant = ws.beta[j] <= tol * largest;
        if j > 0 {
            let d: f64 = ws
                .current
                .iter()
                .zip(&ws.previous)
                .map(|(a, b)| (a - b) * (a - b))
                .sum();
            change = libm::sqrt(d) / size;
        }
        if invariant || change <= tol {
            out.copy_from_slice(&ws.current);
            return Ok(LanczosReport {
                products: k,
                change: if invariant { 0.0 } else { change },
            });
        }
        core::mem::swap(&mut ws.current, &mut ws.previous);
        let next = &mut ws.basis[(j + 1) * n..(j + 2) * n];
        for (v, w) in next.iter_mut().zip(&ws.w) {
            *v = w / ws.beta[j];
        }
    }
    Err(Error::SquareRootNoConvergence {
        products: ws.max,
        change,
        tolerance: tol,
    })
}

/// `coef = T_k^{1/2} e_1` for `T_k = (H_k + H_k^T) / 2`, `H_k` the projection
/// of `h` (above and on the diagonal) and `beta` (below it).
fn ritz_sqrt(ws: &mut LanczosWorkspace, k: usize, tol: f64) -> Result<(), Error> {
    let t = &mut ws.t[..k * k];
    for i in 0..k {
        t[i * k + i] = ws.h[i * ws.max + i];
        for j in i + 1..k {
            let below = if j == i + 1 { ws.beta[i] } else { 0.0 };
            let v = 0.5 * (ws.h[i * ws.max + j] + below);
            t[i * k + j] = v;
            t[j * k + i] = v;
        }
    }
    symmetric_eigen(k, t, &mut ws.q);
    let largest = (0..k).fold(0.0f64, |m, i| m.max(t[i * k + i].abs()));
    for l in 0..k {
        ws.coef[l] = 0.0;
    }
    for m in 0..k {
        let lambda = t[m * k + m];
        if lambda < -tol * largest {
            return Err(Error::IndefiniteMobility { pair: None });
        }
        let s = libm::sqrt(lambda.max(0.0)) * ws.q[m];
        for l in 0..k {
            ws.coef[l] += ws.q[l * k + m] * s;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::config::rng::Rng;
    use alloc::vec;

    /// `A^{1/2} b` of a dense symmetric matrix through its eigen-decomposition.
    fn dense_sqrt(k: usize, a: &[f64], b: &[f64]) -> Vec<f64> {
        let (mut d, mut v) = (a.to_vec(), vec![0.0; k * k]);
        symmetric_eigen(k, &mut d, &mut v);
        (0..k)
            .map(|i| {
                (0..k)
                    .map(|l| {
                        let c: f64 = (0..k).map(|j| v[j * k + l] * b[j]).sum();
                        v[i * k + l] * libm::sqrt(d[l * k + l].max(0.0)) * c
                    })
                    .sum()
            })
            .collect()
    }

    /// Random `B B^T` (full rank, and rank `k/2`), condition up to ~1e3:
    /// Lanczos at `tol = 1e-12` within `1e-9` of the dense root (the stop
    /// estimates the error of the previous iterate; convergence is
    /// geometric, so the error is below the last change), plus, for a
    /// singular `A`, `sqrt(k eps |A|) |b|`.
    #[test]
    fn matches_the_dense_root_of_random_semidefinite_matrices() {
        let mut rng = Rng::new(17);
        for (k, rank) in [(12, 12), (30, 30), (30, 15)] {
            let bm: Vec<f64> = (0..k * rank).map(|_| rng.uniform() - 0.5).collect();
            let mut a = vec![0.0; k * k];
            for i in 0..k {
                for j in 0..k {
                    a[i * k + j] = (0..rank).map(|l| bm[i * rank + l] * bm[j * rank + l]).sum();
                }
            }
            let b: Vec<f64> = (0..k).map(|_| rng.uniform() - 0.5).collect();
            let want = dense_sqrt(k, &a, &b);
            let mut ws = LanczosWorkspace::new(k, k).unwrap();
            let mut out = vec![0.0; k];
            let mut apply = |v: &[f64], av: &mut [f64]| {
                for i in 0..k {
                    av[i] = (0..k).map(|j| a[i * k + j] * v[j]).sum();
                }
                Ok(())
            };
            let report = lanczos_sqrt(&mut ws, &b, &mut out, 1e-12, &mut apply).unwrap();
            let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let err = out
                .iter()
                .zip(&want)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            // The square root is not Lipschitz at 0: eigenvalues at round-off
            // `k eps |A|` (rank-deficient `A`) give roots of its square root.
            let lambda_max = k as f64 * a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let floor = libm::sqrt(k as f64 * f64::EPSILON * lambda_max) * norm(&b);
            assert!(
                err <= 1e-9 * scale + floor,
                "k {k} rank {rank}: {err:e} ({report:?})"
            );
            assert!(report.products <= k);
        }
    }

    /// A nonsymmetric `A = S + E`, `S` positive definite with eigenvalues
    /// from 1e-3 to 2 and `E` antisymmetric with entries up to 5e-3 (beyond
    /// `S`'s smallest eigenvalue, as the grand mobility's asymmetry at a
    /// close gap with few points): the root is that of the symmetric part
    /// `S`, within 1e-9 (the Krylov space is exhausted at `k` products, where
    /// `T_k` is `S` in the basis `V_k`), and no Ritz value is negative.
    #[test]
    fn a_nonsymmetric_operator_gives_the_root_of_its_symmetric_part() {
        let mut rng = Rng::new(5);
        let k = 8;
        let mut s = vec![0.0; k * k];
        for i in 0..k {
            s[i * k + i] = [1e-3, 0.05, 0.2, 0.4, 0.7, 1.0, 1.5, 2.0][i];
        }
        let mut a = s.clone();
        for i in 0..k {
            for j in i + 1..k {
                let e = 1e-2 * (rng.uniform() - 0.5);
                a[i * k + j] += e;
                a[j * k + i] -= e;
            }
        }
        let b: Vec<f64> = (0..k).map(|_| rng.uniform() - 0.5).collect();
        let want = dense_sqrt(k, &s, &b);
        let mut ws = LanczosWorkspace::new(k, k).unwrap();
        let mut out = vec![0.0; k];
        let mut apply = |v: &[f64], av: &mut [f64]| {
            for i in 0..k {
                av[i] = (0..k).map(|j| a[i * k + j] * v[j]).sum();
            }
            Ok(())
        };
        lanczos_sqrt(&mut ws, &b, &mut out, 1e-12, &mut apply).unwrap();
        let err = out
            .iter()
            .zip(&want)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(err <= 1e-9 * norm(&want), "{err:e}");
    }

    /// An indefinite operator is refused, a budget too small is
    /// `SquareRootNoConvergence` naming its products and tolerance, a zero vector gives zero; `out` untouched on error.
    #[test]
    fn refuses_indefinite_operators_and_short_budgets() {
        let diag = [1.0, -1.0, 0.5, 2.0];
        let mut apply = |v: &[f64], av: &mut [f64]| {
            for i in 0..4 {
                av[i] = diag[i] * v[i];
            }
            Ok(())
        };
        let mut out = [9.0; 4];
        let mut ws = LanczosWorkspace::new(4, 4).unwrap();
        let e = lanczos_sqrt(&mut ws, &[1.0; 4], &mut out, 1e-12, &mut apply).unwrap_err();
        assert!(matches!(e, Error::IndefiniteMobility { pair: None }), "{e}");
        let mut positive = |v: &[f64], av: &mut [f64]| {
            for i in 0..4 {
                av[i] = diag[i].abs() * (i + 1) as f64 * v[i];
            }
            Ok(())
        };
        let mut short = LanczosWorkspace::new(4, 2).unwrap();
        let e = lanczos_sqrt(&mut short, &[1.0; 4], &mut out, 1e-12, &mut positive).unwrap_err();
        let Error::SquareRootNoConvergence {
            products,
            tolerance,
            ..
        } = e
        else {
            panic!("expected SquareRootNoConvergence: {e}");
        };
        assert_eq!((products, tolerance), (2, 1e-12));
        assert_eq!(out, [9.0; 4]);
        lanczos_sqrt(&mut ws, &[0.0; 4], &mut out, 1e-12, &mut positive).unwrap();
        assert_eq!(out, [0.0; 4]);
    }
}
