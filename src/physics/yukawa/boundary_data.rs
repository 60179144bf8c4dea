//! Boundary data of the water order parameter (paper eq. bc-type):
//!
//! ```text
//! g(x) = a (b + cos alpha),   a = (pi c (2 b^2 + 1))^{-1/2},
//! ```
//!
//! `alpha` the angle between `x - a_i` and the director, `b` the shift of the
//! particle, `c` its radius. The normalisation makes `int_Gamma g^2 ds = 1`.

/// The amplitude `a = (pi c (2 b^2 + 1))^{-1/2}`.
pub fn amplitude(b: f64, c: f64) -> f64 {
    1.0 / libm::sqrt(core::f64::consts::PI * c * (2.0 * b * b + 1.0))
}

/// `g` at angle `alpha` from the director, given `cos alpha`.
pub fn hydrophobicity(b: f64, c: f64, cos_alpha: f64) -> f64 {
    amplitude(b, c) * (b + cos_alpha)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_integral_is_one() {
        // Trapezoid rule is exact for the degree-2 trigonometric polynomial g^2.
        for (b, c) in [(0.0, 1.25), (1.0, 1.25), (2.0, 0.7)] {
            let m = 16;
            let s: f64 = (0..m)
                .map(|k| {
                    let g = hydrophobicity(
                        b,
                        c,
                        libm::cos(2.0 * core::f64::consts::PI * k as f64 / m as f64),
                    );
                    g * g
                })
                .sum::<f64>()
                * 2.0
                * core::f64::consts::PI
                * c
                / m as f64;
            assert!((s - 1.0).abs() < 1e-14, "b = {b}: {s}");
        }
    }
}
