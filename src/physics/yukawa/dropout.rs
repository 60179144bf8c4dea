//! Drop-out of far boxes: the screened kernel decays like `exp(-r/rho)`.
//!
//! Every basis function of a disk (radius `c`, `z = c/rho`) obeys, at a
//! distance `r >= c` from its centre,
//!
//! ```text
//! K_n(r/rho)/K_n(z) <= exp(-(r - c)/rho),
//! ```
//!
//! because `e^x K_n(x) = int_0^inf e^{-x (cosh t - 1)} cosh(n t) dt` decreases
//! in `x`. A disk's field with real-layout coefficients `w` (`N` of them) is
//! therefore at most `N max|w| exp(-g/rho)` at points a gap `g` from its
//! circle. A source box (disks inside its circle of radius `R_s`) and a target
//! box (radius `R_t`) whose centres are `d` apart leave every target point at
//! least `g = d - R_s - R_t` from every source circle, so if every box pair
//! skipped has `g >= g_drop` with
//!
//! ```text
//! g_drop = rho ln(N Nb / tol),
//! ```
//!
//! the skipped sources (at most `Nb` disks) change each target value by at
//! most `tol max|w|`. For `rho` small against the boxes the operator is so
//! local: a box interacts only with boxes within `g_drop` (about `40 rho` at
//! `N = 16`, `Nb = 10^4`, `tol = 1e-13`).

/// `g_drop` of the module doc for `N` points per disk, `Nb` disks, screening
/// length `rho` and tolerance `tol` in `(0, 1)`.
pub fn drop_gap(tol: f64, rho: f64, n: usize, nb: usize) -> f64 {
    rho * libm::log(n as f64 * nb as f64 / tol)
}

/// Whether the boxes (centre, radius) `s` and `t` are at least `gap` apart.
pub fn drops(s: ([f64; 2], f64), t: ([f64; 2], f64), gap: f64) -> bool {
    let d = libm::hypot(s.0[0] - t.0[0], s.0[1] - t.0[1]);
    d - s.1 - t.1 >= gap
}

#[cfg(test)]
mod tests {
    use super::super::basis::{bessel_k_ratios, field, SourceDisk};
    use super::*;

    /// The bound of the module doc holds for a disk's field at gaps from
    /// `0.1 rho` to `60 rho`, for every mode, at `rho/c` from `1e-4` to `1e6`.
    #[test]
    fn a_disk_field_is_below_the_exponential_bound() {
        let (c, n) = (1.25, 16);
        for rho in [1.25e-4, 0.5, 5.0, 125.0, 1.25e6] {
            let d = SourceDisk::new(0.0, 0.0, 0.3, c, rho);
            let mut qz = [0.0; 9];
            bessel_k_ratios(d.z, &mut qz);
            for m in 0..n {
                let mut w = [0.0; 16];
                w[m] = 1.0;
                for g in [0.1, 1.0, 5.0, 20.0, 60.0] {
                    let r = c + g * rho;
                    for phi in [0.0, 0.7, 2.0] {
                        let u = field::<false>(
                            &w,
                            &d,
                            &qz,
                            rho,
                            r * libm::cos(phi),
                            r * libm::sin(phi),
                        )
                        .u;
                        assert!(
                            u.abs() <= libm::exp(-g) * (1.0 + 1e-14),
                            "rho {rho} mode {m} gap {g}: {u}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn the_drop_gap_meets_the_tolerance() {
        let (n, nb, tol, rho) = (16, 1000, 1e-10, 2.0);
        let g = drop_gap(tol, rho, n, nb);
        assert!(((n * nb) as f64 * libm::exp(-g / rho) - tol).abs() < 1e-12 * tol);
        assert!(drops(([0.0, 0.0], 1.0), ([2.0 + g, 0.0], 1.0), g));
        assert!(!drops(([0.0, 0.0], 1.0), ([1.9 + g, 0.0], 1.0), g));
    }
}
