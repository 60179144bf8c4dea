//! Complex numbers `re + i im` for the Goursat (complex-variable) form of 2D
//! Stokes flow: a velocity `(u, v)` is `U = u + i v`, a point `(x, y)` is
//! `z = x + i y`. Only what the Stokes kernels use.

use core::ops::{Add, AddAssign, Mul, Neg, Sub};

/// A complex number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Complex {
    pub re: f64,
    pub im: f64,
}

impl Complex {
    /// Zero.
    pub const ZERO: Complex = Complex { re: 0.0, im: 0.0 };
    /// The imaginary unit.
    pub const I: Complex = Complex { re: 0.0, im: 1.0 };

    /// `re + i im`.
    pub const fn new(re: f64, im: f64) -> Self {
        Complex { re, im }
    }

    /// `e^{i t}`.
    pub fn expi(t: f64) -> Self {
        let (s, c) = libm::sincos(t);
        Complex { re: c, im: s }
    }

    /// Complex conjugate.
    pub fn conj(self) -> Self {
        Complex {
            re: self.re,
            im: -self.im,
        }
    }

    /// `|z|^2`.
    pub fn norm_sqr(self) -> f64 {
        self.re * self.re + self.im * self.im
    }

    /// `|z|`, without overflow.
    pub fn abs(self) -> f64 {
        libm::hypot(self.re, self.im)
    }

    /// `s z` for real `s`.
    pub fn scale(self, s: f64) -> Self {
        Complex {
            re: s * self.re,
            im: s * self.im,
        }
    }

    /// `1 / z`.
    pub fn recip(self) -> Self {
        self.conj().scale(1.0 / self.norm_sqr())
    }
}

impl Add for Complex {
    type Output = Complex;
    fn add(self, o: Complex) -> Complex {
        Complex::new(self.re + o.re, self.im + o.im)
    }
}

impl AddAssign for Complex {
    fn add_assign(&mut self, o: Complex) {
        self.re += o.re;
        self.im += o.im;
    }
}

impl Sub for Complex {
    type Output = Complex;
    fn sub(self, o: Complex) -> Complex {
        Complex::new(self.re - o.re, self.im - o.im)
    }
}

impl Neg for Complex {
    type Output = Complex;
    fn neg(self) -> Complex {
        Complex::new(-self.re, -self.im)
    }
}

impl Mul for Complex {
    type Output = Complex;
    fn mul(self, o: Complex) -> Complex {
        Complex::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_operations() {
        let a = Complex::new(1.5, -2.0);
        let b = Complex::new(-0.25, 3.0);
        assert_eq!(a * b, Complex::new(1.5 * -0.25 + 6.0, 4.5 + 0.5));
        let one = a * a.recip();
        assert!((one.re - 1.0).abs() < 1e-15 && one.im.abs() < 1e-15);
        assert_eq!((a - b) + b, a);
        assert_eq!(a.conj().im, 2.0);
        assert_eq!(Complex::I * Complex::I, Complex::new(-1.0, 0.0));
        assert!((a.abs() - 2.5).abs() < 1e-15);
        let e = Complex::expi(core::f64::consts::FRAC_PI_2);
        assert!(e.re.abs() < 1e-16 && (e.im - 1.0).abs() < 1e-16);
    }
}
