//! Plane (Givens) rotations, used by GMRES to reduce the Hessenberg matrix to
//! upper triangular form one column at a time.
//!
//! The rotation `G = [c s; -s c]` with `c = a / r`, `s = b / r`,
//! `r = hypot(a, b)` maps `(a, b)` to `(r, 0)`.

/// The rotation `(x, y) -> (c x + s y, -s x + c y)`, with `c^2 + s^2 = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Givens {
    pub c: f64,
    pub s: f64,
}

impl Givens {
    /// The rotation that maps `(a, b)` to `(r, 0)`, and `r = hypot(a, b) >= 0`.
    /// For `a = b = 0` it is the identity and `r = 0`, so no division by zero
    /// occurs.
    pub fn zeroing(a: f64, b: f64) -> (Self, f64) {
        let r = libm::hypot(a, b);
        if r == 0.0 {
            (Givens { c: 1.0, s: 0.0 }, 0.0)
        } else {
            (Givens { c: a / r, s: b / r }, r)
        }
    }

    /// `(c x + s y, -s x + c y)`.
    pub fn rotate(self, x: f64, y: f64) -> (f64, f64) {
        (self.c * x + self.s * y, -self.s * x + self.c * y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zeroes_the_second_component_and_keeps_the_norm() {
        for (a, b) in [(3.0, 4.0), (-1.0, 1e-20), (0.0, -2.0), (1e300, 1e300)] {
            let (g, r) = Givens::zeroing(a, b);
            let (x, y) = g.rotate(a, b);
            assert!((x - r).abs() <= 2.0 * f64::EPSILON * r);
            assert!(y.abs() <= 2.0 * f64::EPSILON * r);
            assert!((g.c * g.c + g.s * g.s - 1.0).abs() <= 4.0 * f64::EPSILON);
        }
    }

    #[test]
    fn zero_vector_gives_the_identity() {
        let (g, r) = Givens::zeroing(0.0, 0.0);
        assert_eq!(r, 0.0);
        assert_eq!(g.rotate(2.0, -5.0), (2.0, -5.0));
    }
}
