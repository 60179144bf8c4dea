//! The screened-Laplace layer potentials of a circle as Fourier multipliers.
//!
//! With `G(x) = K_0(|x|/rho) / (2 pi)` and Graf's addition theorem, a density
//! `e^{i n alpha}` on a circle of radius `c` (`z = c/rho`) gives, for `r >= c`,
//!
//! ```text
//! S[e^{in alpha}](r, psi) = c I_n(z) K_n(r/rho) e^{in psi}            (single layer, eq. SLP)
//! D[e^{in alpha}](r, psi) = z I_n'(z) K_n(r/rho) e^{in psi}           (double layer, eq. SL_BIE)
//! ```
//!
//! so on the exterior basis of [`super::basis`] both are diagonal:
//! `w_n = mu_n sigma_n` with `mu_n = c I_n(z) K_n(z)` for the single layer and
//! `w_n = lambda_n sigma_n` with `lambda_n = z I_n'(z) K_n(z)` for the double layer.
//! `lambda_n` is the eigenvalue of the exterior limit `1/2 + D` (eq. SL_BIE2): the
//! Wronskian `I_n K_n' - I_n' K_n = -1/z` makes the jump across the circle exactly
//! `sigma`. `lambda_n -> 1/2` as `z -> 0` for `n >= 1`, while
//! `lambda_0 = z I_1(z) K_0(z) -> 0`: the small mode that makes large screening
//! lengths hard for an unpreconditioned GMRES.
//!
//! Products `p_n = I_n(z) K_n(z)` are formed from ratios: `p_0 = I0e(z) K0e(z)`,
//! `p_n = p_{n-1} r_n q_n` with `q_n = K_n/K_{n-1}` (upward) and
//! `r_n = I_n/I_{n-1}` (backward recurrence `r_n = 1/(2n/z + r_{n+1})`, started
//! far enough above both `n` and `z` that the start value is forgotten).

use super::basis::bessel_k_ratios;
use crate::numerics::special::{i0e, k0e};

/// Number of backward steps beyond `max(n, 2z)` for the ratio recurrence: the
/// start error is damped by `I_K/K_K` relative to `I_n/K_n`, far below round-off.
const BACKWARD_EXTRA: usize = 60;

/// `r_n = I_n(z)/I_{n-1}(z)` for `n = 1..=r.len()`, by backward recurrence.
pub fn bessel_i_ratios(z: f64, r: &mut [f64]) {
    let top = r.len() + BACKWARD_EXTRA + libm::ceil(2.0 * z) as usize;
    let mut next = 0.0; // r_{top+1}
    for k in (1..=top).rev() {
        let rk = 1.0 / (2.0 * k as f64 / z + next);
        if k <= r.len() {
            r[k - 1] = rk;
        }
        next = rk;
    }
}

/// Fills `lambda[n]` (double layer, exterior trace) and `mu[n]` (single layer)
/// for `n = 0..lambda.len()` on a circle of radius `c`, screening length `rho`.
/// `scratch` needs `2 * lambda.len() + 2` values.
pub fn multipliers(c: f64, rho: f64, lambda: &mut [f64], mu: &mut [f64], scratch: &mut [f64]) {
    let m = lambda.len();
    let z = c / rho;
    let (q, r) = scratch[..2 * m + 2].split_at_mut(m + 1);
    bessel_k_ratios(z, q); // q[k-1] = q_k
    bessel_i_ratios(z, r); // r[k-1] = r_k
    let mut p = i0e(z) * k0e(z);
    for n in 0..m {
        if n > 0 {
            p *= r[n - 1] * q[n - 1];
        }
        mu[n] = c * p;
        lambda[n] = if n == 0 {
            z * p * r[0]
        } else {
            0.5 * z * p * (1.0 / r[n - 1] + r[n])
        };
    }
}
