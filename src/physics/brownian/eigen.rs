//! Eigen-decomposition of a small symmetric matrix by the cyclic Jacobi
//! method (Golub and Van Loan, *Matrix Computations*, 4th ed., section
//! 8.5): rotations `J(p, q, phi)` with `tan 2 phi = 2 a_pq / (a_qq - a_pp)`
//! zero each off-diagonal entry in turn, until the off-diagonal norm is at
//! most `eps |A|_F`. Converges quadratically; eigenvalues to a few `eps |A|`.
//! For the Lanczos tridiagonal `T_k` (`k` up to a few hundred) and tests.

/// The largest number of sweeps; Jacobi needs 6 to 10 for round-off.
const MAX_SWEEPS: usize = 60;

/// Overwrites the symmetric `k x k` matrix `a` (row-major, `a.len() == k * k`)
/// with `diag(lambda)` and writes the orthonormal eigenvectors as the
/// columns of `v` (`A = V diag(lambda) V^T`); the eigenvalues are `a[i * k + i]`.
pub fn symmetric_eigen(k: usize, a: &mut [f64], v: &mut [f64]) {
    v[..k * k].fill(0.0);
    for i in 0..k {
        v[i * k + i] = 1.0;
    }
    let total: f64 = a[..k * k].iter().map(|x| x * x).sum();
    let threshold = (f64::EPSILON * f64::EPSILON) * total;
    for _ in 0..MAX_SWEEPS {
        let off: f64 = (0..k)
            .flat_map(|i| (0..k).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i * k + j] * a[i * k + j])
            .sum();
        if off <= threshold {
            return;
        }
        for p in 0..k {
            for q in p + 1..k {
                rotate(k, a, v, p, q);
            }
        }
    }
}

/// One Jacobi rotation zeroing `a[p][q]` (`p < q`), accumulated into `v`.
fn rotate(k: usize, a: &mut [f64], v: &mut [f64], p: usize, q: usize) {
    let apq = a[p * k + q];
    if apq == 0.0 {
        return;
    }
    let theta = (a[q * k + q] - a[p * k + p]) / (2.0 * apq);
    // The smaller root of t^2 + 2 theta t - 1 = 0: |phi| <= pi/4.
    let t = theta.signum() / (theta.abs() + libm::sqrt(theta * theta + 1.0));
    let t = if theta == 0.0 { 1.0 } else { t };
    let c = 1.0 / libm::sqrt(t * t + 1.0);
    let s = t * c;
    for r in 0..k {
        let (arp, arq) = (a[r * k + p], a[r * k + q]);
        a[r * k + p] = c * arp - s * arq;
        a[r * k + q] = s * arp + c * arq;
    }
    for r in 0..k {
        let (apr, aqr) = (a[p * k + r], a[q * k + r]);
        a[p * k + r] = c * apr - s * aqr;
        a[q * k + r] = s * apr + c * aqr;
    }
    for r in 0..k {
        let (vrp, vrq) = (v[r * k + p], v[r * k + q]);
        v[r * k + p] = c * vrp - s * vrq;
        v[r * k + q] = s * vrp + c * vrq;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::config::rng::Rng;
    use alloc::vec;

    /// `V diag(lambda) V^T` reproduces `A` and `V^T V = I` to `16 k eps |A|`,
    /// for random symmetric matrices of several sizes, and a known spectrum.
    #[test]
    fn reconstructs_random_symmetric_matrices() {
        let mut rng = Rng::new(3);
        for k in [1, 2, 5, 18, 40] {
            let mut a = vec![0.0; k * k];
            for i in 0..k {
                for j in 0..=i {
                    let x = rng.uniform() - 0.5;
                    a[i * k + j] = x;
                    a[j * k + i] = x;
                }
            }
            let (orig, mut v) = (a.clone(), vec![0.0; k * k]);
            symmetric_eigen(k, &mut a, &mut v);
            let norm = orig.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let tol = 16.0 * k as f64 * f64::EPSILON * norm.max(1.0);
            for i in 0..k {
                for j in 0..k {
                    let r: f64 = (0..k)
                        .map(|l| v[i * k + l] * a[l * k + l] * v[j * k + l])
                        .sum();
                    assert!((r - orig[i * k + j]).abs() <= tol, "k {k} A[{i}][{j}]");
                    let o: f64 = (0..k).map(|l| v[l * k + i] * v[l * k + j]).sum();
                    let id = if i == j { 1.0 } else { 0.0 };
                    assert!((o - id).abs() <= tol, "k {k} V^T V [{i}][{j}]");
                }
            }
        }
        // [[2, 1], [1, 2]]: eigenvalues 1 and 3.
        let (mut a, mut v) = ([2.0, 1.0, 1.0, 2.0], [0.0; 4]);
        symmetric_eigen(2, &mut a, &mut v);
        let (lo, hi) = (a[0].min(a[3]), a[0].max(a[3]));
        assert!((lo - 1.0).abs() < 4.0 * f64::EPSILON && (hi - 3.0).abs() < 8.0 * f64::EPSILON);
    }
}
