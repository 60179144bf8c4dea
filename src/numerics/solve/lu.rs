//! Dense LU factorisation with partial pivoting, `P A = L U`, in place on a
//! row-major `n x n` matrix, and the solve with its factors. Used for the small
//! coarse-space systems of the preconditioners (size `3 Nb`, or `3` times a
//! block with its halo), so an `O(n^3)` textbook algorithm is what the job
//! needs.

use super::vector::dot;
use crate::Error;

/// Factors `a` (row-major, `n x n`) in place: afterwards its strict lower
/// triangle holds `L` (unit diagonal) and its upper triangle `U`; `pivots[k]`
/// is the row swapped with row `k` at step `k`. A zero pivot is an error.
pub fn lu_factor(a: &mut [f64], n: usize, pivots: &mut [usize]) -> Result<(), Error> {
    for k in 0..n {
        let p = (k..n)
            .max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))
            .unwrap_or(k);
        pivots[k] = p;
        if a[p * n + k] == 0.0 || !a[p * n + k].is_finite() {
            return Err(Error::InvalidParameter {
                what: "singular coarse-space matrix",
            });
        }
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
        }
        let inv = 1.0 / a[k * n + k];
        // Rows below k minus l times row k, on disjoint slices (the update
        // of each element is the same as indexed, so it vectorises with
        // the same results bit for bit).
        let (top, below) = a[..n * n].split_at_mut((k + 1) * n);
        let pivot_row = &top[k * n + k + 1..];
        for row in below.chunks_exact_mut(n) {
            let l = row[k] * inv;
            row[k] = l;
            if l != 0.0 {
                for (x, &u) in row[k + 1..].iter_mut().zip(pivot_row) {
                    *x -= l * u;
                }
            }
        }
    }
    Ok(())
}

/// Solves `A x = b` in place (`b` becomes `x`) with the factors of
/// [`lu_factor`].
pub fn lu_solve(a: &[f64], n: usize, pivots: &[usize], b: &mut [f64]) {
    for (k, &p) in pivots.iter().enumerate().take(n) {
        b.swap(k, p);
    }
    // Each row's sum as a dot product (four partial sums in a fixed order,
    // [`dot`]: it vectorises, and the bits do not depend on the thread count).
    for i in 0..n {
        let (done, rest) = b.split_at_mut(i);
        rest[0] -= dot(&a[i * n..i * n + i], done);
    }
    for i in (0..n).rev() {
        let (head, done) = b[..n].split_at_mut(i + 1);
        head[i] = (head[i] - dot(&a[i * n + i + 1..(i + 1) * n], done)) / a[i * n + i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;
    use alloc::vec::Vec;

    /// A fixed pseudo-random matrix with a weak diagonal (pivoting matters).
    fn matrix(n: usize) -> Vec<f64> {
        let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
        (0..n * n)
            .map(|k| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                let v = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                if k % (n + 1) == 0 {
                    0.01 * v
                } else {
                    v
                }
            })
            .collect()
    }

    #[test]
    fn solves_known_systems() {
        for n in [1, 5, 30, 120] {
            let a0 = matrix(n);
            let x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 / n as f64).collect();
            let mut b: Vec<f64> = (0..n)
                .map(|i| (0..n).map(|j| a0[i * n + j] * x[j]).sum())
                .collect();
            let mut a = a0.clone();
            let mut piv = vec![0; n];
            lu_factor(&mut a, n, &mut piv).unwrap();
            lu_solve(&a, n, &piv, &mut b);
            // Backward stable: residual ~ n eps |A| |x|; these matrices have
            // condition numbers below 1e4 (checked by the error itself).
            let err = b
                .iter()
                .zip(&x)
                .map(|(u, v)| (u - v).abs())
                .fold(0.0, f64::max);
            assert!(err < 1e-10, "n = {n}: {err:e}");
        }
    }

    /// The elimination on row slices gives the factors of the indexed
    /// textbook loop bit for bit (same operations on every element).
    #[test]
    fn factors_are_those_of_the_indexed_loop_bit_for_bit() {
        for n in [1, 7, 64, 193] {
            let mut a = matrix(n);
            let mut b = a.clone();
            let (mut pa, mut pb) = (vec![0; n], vec![0; n]);
            lu_factor(&mut a, n, &mut pa).unwrap();
            for k in 0..n {
                let p = (k..n)
                    .max_by(|&i, &j| b[i * n + k].abs().total_cmp(&b[j * n + k].abs()))
                    .unwrap_or(k);
                pb[k] = p;
                for c in 0..n {
                    b.swap(k * n + c, p * n + c);
                }
                let inv = 1.0 / b[k * n + k];
                for i in k + 1..n {
                    let l = b[i * n + k] * inv;
                    b[i * n + k] = l;
                    for c in k + 1..n {
                        b[i * n + c] -= l * b[k * n + c];
                    }
                }
            }
            assert_eq!(pa, pb);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&a), bits(&b), "n = {n}");
        }
    }

    #[test]
    fn singular_is_an_error() {
        let mut a = vec![1.0, 2.0, 2.0, 4.0];
        let mut piv = vec![0; 2];
        assert!(lu_factor(&mut a, 2, &mut piv).is_err());
    }
}
