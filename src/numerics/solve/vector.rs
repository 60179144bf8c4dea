//! Dense vector kernels shared by the solvers. The dot product keeps four
//! partial sums in a fixed order, so it vectorises and still gives the same
//! bits on every run and thread count.

/// `sum_i a_i b_i`, four interleaved partial sums added as `(s0 + s1) + (s2 + s3)`.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a4, b4) = (a[..n].chunks_exact(4), b[..n].chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut s = [0.0; 4];
    for (x, y) in a4.zip(b4) {
        for k in 0..4 {
            s[k] += x[k] * y[k];
        }
    }
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}

/// The Euclidean norm `sqrt(v . v)`.
pub fn norm(v: &[f64]) -> f64 {
    libm::sqrt(dot(v, v))
}

/// `y += a x`.
pub fn axpy(y: &mut [f64], a: f64, x: &[f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;

    #[test]
    fn dot_matches_the_exact_sum_of_integers() {
        for n in [0, 1, 3, 4, 5, 17, 64] {
            let a: Vec<f64> = (0..n).map(|i| i as f64).collect();
            let b: Vec<f64> = (0..n).map(|i| (2 * i + 1) as f64).collect();
            let exact: f64 = (0..n).map(|i| (i * (2 * i + 1)) as f64).sum();
            assert_eq!(dot(&a, &b), exact);
        }
        assert_eq!(norm(&[3.0, 4.0]), 5.0);
        let mut y = [1.0, 2.0];
        axpy(&mut y, 2.0, &[0.5, -1.0]);
        assert_eq!(y, [2.0, 0.0]);
    }
}
