//! Trigonometric interpolation on `N` equispaced nodes `psi_k = 2 pi k / N`
//! (angles relative to the disk's director): discrete Fourier analysis and
//! synthesis, evaluation of the interpolant and of its derivative anywhere.
//!
//! Real layout, `h = N/2`: `[a_0, a_1, b_1, ..., a_{h-1}, b_{h-1}, a_h]` for
//! `f(psi) = a_0 + sum_{n=1}^{h-1} (a_n cos n psi + b_n sin n psi) + a_h cos h psi`.
//!
//! Complex layout (FFT order): index `m` holds the mode `k = m` for `m <= h`
//! and `k = m - N` for `m > h`, for `f(psi) = sum_k f_k e^{i k psi}`.
//!
//! The transforms are direct `O(N^2)` sums over a table of `N` roots of unity:
//! `N` is small (8 to [`MAX_POINTS`]) and the sums are exact in the sense of round-off.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::buffer::{zeros, Footprint};
use crate::Error;

/// The largest node count `N` accepted: far beyond any accuracy need (N = 128
/// reaches round-off at a 0.05 nm gap), and it bounds the workspaces.
pub const MAX_POINTS: usize = 1024;

/// `Ok` when `n` is an accepted node count: even, at least 8 and at most
/// [`MAX_POINTS`].
pub fn check_points(n: usize) -> Result<(), Error> {
    match (8..=MAX_POINTS).contains(&n) && n.is_multiple_of(2) {
        true => Ok(()),
        false => Err(Error::BadPointCount { n }),
    }
}

/// Tables for one node count `N`.
#[derive(Debug, Clone)]
pub struct Fourier {
    n: usize,
    cos: Vec<f64>,
    sin: Vec<f64>,
}

impl Fourier {
    /// Tables for `n` nodes; `n` must be even, at least 8 and at most [`MAX_POINTS`].
    pub fn new(n: usize) -> Result<Self, Error> {
        check_points(n)?;
        let (mut cos, mut sin) = (zeros(Some(n))?, zeros(Some(n))?);
        for (m, (c, s)) in cos.iter_mut().zip(sin.iter_mut()).enumerate() {
            (*s, *c) = libm::sincos(2.0 * PI * m as f64 / n as f64);
        }
        Ok(Fourier { n, cos, sin })
    }

    /// The memory of [`Fourier::new`]`(n)`: two tables of `n` values.
    pub fn footprint(n: usize) -> Option<Footprint> {
        Footprint::total([Footprint::of::<f64>(n), Footprint::of::<f64>(n)])
    }

    /// Number of nodes `N`.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Always false: `N >= 8`.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// `cos(2 pi k / N)` and `sin(2 pi k / N)` for node `k` (any integer, taken mod N).
    pub fn node(&self, k: usize) -> (f64, f64) {
        let m = k % self.n;
        (self.cos[m], self.sin[m])
    }

    /// Real coefficients (layout above) of the interpolant of `values`.
    pub fn analyze_real(&self, values: &[f64], coeffs: &mut [f64]) {
        let n = self.n;
        let h = n / 2;
        let scale = 2.0 / n as f64;
        coeffs[0] = values.iter().sum::<f64>() / n as f64;
        for m in 1..h {
            let (mut a, mut b) = (0.0, 0.0);
            for (k, &v) in values.iter().enumerate() {
                let (c, s) = self.node(m * k);
                a += v * c;
                b += v * s;
            }
            coeffs[2 * m - 1] = a * scale;
            coeffs[2 * m] = b * scale;
        }
        let alt: f64 = values
            .iter()
            .enumerate()
            .map(|(k, &v)| if k % 2 == 0 { v } else { -v })
            .sum();
        coeffs[n - 1] = alt / n as f64;
    }

    /// Values at the nodes of the real interpolant with `coeffs`.
    pub fn synthesize_real(&self, coeffs: &[f64], values: &mut [f64]) {
        for (k, v) in values.iter_mut().enumerate() {
            let mut s = coeffs[0];
            for m in 1..self.n / 2 {
                let (c, sn) = self.node(m * k);
                s += coeffs[2 * m - 1] * c + coeffs[2 * m] * sn;
            }
            s += if k % 2 == 0 {
                coeffs[self.n - 1]
            } else {
                -coeffs[self.n - 1]
            };
            *v = s;
        }
    }

    /// Complex Fourier coefficients (FFT order) of the interpolant of
    /// `re + i im`.
    pub fn analyze_complex(&self, re: &[f64], im: &[f64], out_re: &mut [f64], out_im: &mut [f64]) {
        let n = self.n;
        for m in 0..n {
            let (mut sr, mut si) = (0.0, 0.0);
            for k in 0..n {
                // e^{-i 2 pi m k / N}
                let (c, s) = self.node(m * k);
                sr += re[k] * c + im[k] * s;
                si += im[k] * c - re[k] * s;
            }
            out_re[m] = sr / n as f64;
            out_im[m] = si / n as f64;
        }
    }

    /// The signed mode number of complex index `m` (FFT order).
    pub fn mode(&self, m: usize) -> i64 {
        if m <= self.n / 2 {
            m as i64
        } else {
            m as i64 - self.n as i64
        }
    }
}

/// Value at angle `psi` of the real interpolant with `coeffs` (layout above).
/// The complex coefficient `f_m` (`m >= 0`) of `f(psi) = sum_k f_k e^{i k psi}`
/// for real-layout coefficients `coeffs` (length `N`), as `[re, im]`:
/// `a_0`, `(a_m - i b_m)/2`, `a_h/2` at the Nyquist mode, 0 above it
/// (`f_{-m} = conj f_m`).
pub fn complex_mode(coeffs: &[f64], m: usize) -> [f64; 2] {
    let n = coeffs.len();
    let h = n / 2;
    match m {
        0 => [coeffs[0], 0.0],
        _ if m < h => [0.5 * coeffs[2 * m - 1], -0.5 * coeffs[2 * m]],
        _ if m == h => [0.5 * coeffs[n - 1], 0.0],
        _ => [0.0, 0.0],
    }
}

pub fn eval_real(coeffs: &[f64], psi: f64) -> f64 {
    let n = coeffs.len();
    let (s1, c1) = libm::sincos(psi);
    let (mut c, mut s) = (1.0, 0.0);
    let mut f = coeffs[0];
    for m in 1..n / 2 {
        (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
        f += coeffs[2 * m - 1] * c + coeffs[2 * m] * s;
    }
    let (_, ch) = (s * c1 + c * s1, c * c1 - s * s1);
    f + coeffs[n - 1] * ch
}

/// Derivative `df/dpsi` at angle `psi` of the real interpolant with `coeffs`.
/// The Nyquist term `a_h cos h psi` is differentiated too, so this is the exact
/// derivative of the function [`eval_real`] evaluates.
pub fn eval_real_derivative(coeffs: &[f64], psi: f64) -> f64 {
    let n = coeffs.len();
    let h = n / 2;
    let (s1, c1) = libm::sincos(psi);
    let (mut c, mut s) = (1.0, 0.0);
    let mut f = 0.0;
    for m in 1..h {
        (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
        f += m as f64 * (coeffs[2 * m] * c - coeffs[2 * m - 1] * s);
    }
    let sh = s * c1 + c * s1;
    f - h as f64 * coeffs[n - 1] * sh
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;

    fn sample(n: usize, f: impl Fn(f64) -> f64) -> Vec<f64> {
        (0..n).map(|k| f(2.0 * PI * k as f64 / n as f64)).collect()
    }

    #[test]
    fn rejects_bad_counts() {
        for n in [0, 6, 7, 9, 17, 1026] {
            assert_eq!(Fourier::new(n).unwrap_err(), Error::BadPointCount { n });
        }
    }

    #[test]
    fn real_round_trip_and_exact_modes() {
        for n in [8, 16, 32, 64] {
            let t = Fourier::new(n).unwrap();
            let f = |p: f64| {
                0.3 + 2.0 * libm::cos(3.0 * p) - 0.7 * libm::sin(p)
                    + 0.1 * libm::cos(n as f64 / 2.0 * p)
            };
            let v = sample(n, f);
            let mut c = vec![0.0; n];
            t.analyze_real(&v, &mut c);
            assert!((c[0] - 0.3).abs() < 1e-15);
            assert!((c[5] - 2.0).abs() < 1e-14);
            assert!((c[2] + 0.7).abs() < 1e-14);
            assert!((c[n - 1] - 0.1).abs() < 1e-14);
            let mut w = vec![0.0; n];
            t.synthesize_real(&c, &mut w);
            for k in 0..n {
                assert!((w[k] - v[k]).abs() < 1e-14);
            }
            for psi in [0.1, 1.7, 4.0] {
                assert!((eval_real(&c, psi) - f(psi)).abs() < 1e-13);
            }
        }
    }

    #[test]
    fn spectral_derivative_of_exp_sin() {
        // f = exp(sin psi): f' = cos psi exp(sin psi); Fourier coefficients decay
        // like I_n(1) ~ 1/(2^n n!), so N = 32 is exact to round-off.
        let n = 32;
        let t = Fourier::new(n).unwrap();
        let v = sample(n, |p| libm::exp(libm::sin(p)));
        let mut c = vec![0.0; n];
        t.analyze_real(&v, &mut c);
        for psi in [0.0, 0.3, 2.5, 5.9] {
            let exact = libm::cos(psi) * libm::exp(libm::sin(psi));
            assert!((eval_real_derivative(&c, psi) - exact).abs() < 1e-14);
            assert!((eval_real(&c, psi) - libm::exp(libm::sin(psi))).abs() < 1e-14);
        }
    }

    #[test]
    fn complex_modes_in_fft_order() {
        let n = 16;
        let t = Fourier::new(n).unwrap();
        // f = 2 e^{3i psi} + (1 - i) e^{-2 i psi}
        let re = sample(n, |p| {
            2.0 * libm::cos(3.0 * p) + libm::cos(2.0 * p) - libm::sin(2.0 * p)
        });
        let im = sample(n, |p| {
            2.0 * libm::sin(3.0 * p) - libm::sin(2.0 * p) - libm::cos(2.0 * p)
        });
        let (mut fr, mut fi) = (vec![0.0; n], vec![0.0; n]);
        t.analyze_complex(&re, &im, &mut fr, &mut fi);
        for m in 0..n {
            let (er, ei) = match t.mode(m) {
                3 => (2.0, 0.0),
                -2 => (1.0, -1.0),
                _ => (0.0, 0.0),
            };
            assert!(
                (fr[m] - er).abs() < 1e-14 && (fi[m] - ei).abs() < 1e-14,
                "mode {}",
                t.mode(m)
            );
        }
    }
}
