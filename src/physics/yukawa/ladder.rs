//! Bessel ladders: `K_n(x)` or `I_n(x)`, `n = 0..=p`, held as logarithms and
//! ratios, never as values, so that no order or argument overflows.
//!
//! ```text
//! ln K_n(x) = ln K0e(x) - x + sum_{k=1}^n ln q_k(x),   q_k = K_k/K_{k-1}  (upward recurrence, super::basis)
//! ln I_n(x) = ln I0e(x) + x + sum_{k=1}^n ln r_k(x),   r_k = I_k/I_{k-1}  (backward recurrence, super::layer)
//! ```
//!
//! `ratio[k] = B_{k+1}/B_k` is stored beside `ln[k] = ln B_k`. For
//! `x = 0` (a translation by zero) `I_0 = 1` and `I_n = 0` above: the ratios
//! are 0 and the logarithms `-inf`, which [`Product`] handles.
//!
//! A product of ladder entries and ratios (the terms of Graf's addition
//! theorem, [`super::multipole`]) is walked as a [`Product`]: a double with an
//! extra exponent in steps of `2^500`, so that a partial product may pass
//! through the subnormal range and come back without being lost. A value
//! still below `2^-500` when it is used is returned as 0 (it multiplies a
//! coefficient of the size of the field: below round-off by 135 orders).

use super::basis::bessel_k_ratios;
use super::layer::bessel_i_ratios;
use crate::numerics::special::i0e;

/// The two kinds of radial function of an expansion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `K_n`: exterior (multipole) expansions.
    Exterior,
    /// `I_n`: regular (local) expansions.
    Regular,
}

/// Fills `ln[n] = ln B_n(x)` for `n = 0..ln.len()` and `ratio[n] = B_{n+1}(x)/B_n(x)`
/// for `n = 0..ratio.len()` (`ratio.len() + 1 >= ln.len() >= 1`), `B = K` or `I`, `x >= 0`
/// (`x > 0` for `K`).
pub fn fill(kind: Kind, x: f64, ln: &mut [f64], ratio: &mut [f64]) {
    let ln0 = match kind {
        Kind::Exterior => libm::log(bessel_k_ratios(x, ratio)) - x,
        Kind::Regular => {
            bessel_i_ratios(x, ratio);
            libm::log(i0e(x)) + x
        }
    };
    ln[0] = ln0;
    extend(ln, ratio);
}

/// Fills `ln[n] = ln[n-1] + ln ratio[n-1]` for `n = 1..ln.len()` from `ln[0]`.
pub fn extend(ln: &mut [f64], ratio: &[f64]) {
    let mut acc = ln[0];
    for (l, r) in ln[1..].iter_mut().zip(ratio) {
        acc += libm::log(*r);
        *l = acc;
    }
}

/// Fills `value[n] = exp(ln[n])`: the ladder's entries as plain doubles,
/// for the translations whose factors are all normal doubles
/// ([`super::multipole`]); elsewhere they overflow or vanish and are not read.
pub fn values(ln: &[f64], value: &mut [f64]) {
    for (v, l) in value.iter_mut().zip(ln) {
        *v = libm::exp(*l);
    }
}

/// A positive product `value * 2^(-500 shift)`, walked by factors (module doc).
#[derive(Debug, Clone, Copy)]
pub struct Product {
    value: f64,
    shift: i32,
}

/// `2^500` and its inverse: the exponent step of [`Product`].
const BIG: f64 = f64::from_bits((1023 + 500) << 52);
const TINY: f64 = 1.0 / BIG;
const LN_BIG: f64 = 500.0 * core::f64::consts::LN_2;

impl Product {
    /// `exp(ln)`, `ln` possibly `-inf` (then 0).
    pub fn from_ln(ln: f64) -> Product {
        if ln >= -LN_BIG || ln == f64::NEG_INFINITY {
            return Product {
                value: libm::exp(ln),
                shift: 0,
            };
        }
        let shift = libm::ceil((-LN_BIG - ln) / LN_BIG) as i32;
        Product {
            value: libm::exp(ln + shift as f64 * LN_BIG),
            shift,
        }
    }

    /// Multiplies by a finite factor `f >= 0`.
    #[inline(always)]
    pub fn times(&mut self, f: f64) {
        self.value *= f;
        if self.value < TINY && self.value > 0.0 {
            self.value *= BIG;
            self.shift += 1;
        } else if self.shift > 0 && self.value >= 1.0 {
            self.value *= TINY;
            self.shift -= 1;
        }
    }

    /// The value, 0 if still below `2^-500`.
    #[inline(always)]
    pub fn get(&self) -> f64 {
        if self.shift == 0 {
            self.value
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::special::{i0, i1, k0, k1};

    #[test]
    fn ladders_start_at_the_bessel_functions() {
        for x in [1e-6, 0.3, 2.0, 40.0] {
            let (mut ln, mut ratio) = ([0.0; 3], [0.0; 3]);
            fill(Kind::Exterior, x, &mut ln, &mut ratio);
            assert!((ln[0] - libm::log(k0(x))).abs() < 1e-14 * (1.0 + x));
            assert!((ln[1] - libm::log(k1(x))).abs() < 1e-14 * (1.0 + x));
            // K_2 = K_0 + 2/x K_1
            let k2 = k0(x) + 2.0 / x * k1(x);
            assert!((libm::exp(ln[2]) / k2 - 1.0).abs() < 1e-13);
            fill(Kind::Regular, x, &mut ln, &mut ratio);
            assert!((ln[0] - libm::log(i0(x))).abs() < 1e-14 * (1.0 + x));
            assert!((ln[1] - libm::log(i1(x))).abs() < 1e-14 * (1.0 + x));
            // I_2 by its power series (all terms positive)
            let (mut term, mut i2) = (x * x / 8.0, 0.0);
            for k in 0..200 {
                i2 += term;
                term *= x * x / (4.0 * (k + 1) as f64 * (k + 3) as f64);
            }
            assert!((libm::exp(ln[2]) / i2 - 1.0).abs() < 1e-13, "{x}");
        }
        let (mut ln, mut ratio) = ([0.0; 3], [0.0; 3]);
        fill(Kind::Regular, 0.0, &mut ln, &mut ratio);
        assert_eq!(ln, [0.0, f64::NEG_INFINITY, f64::NEG_INFINITY]);
        assert_eq!(ratio, [0.0; 3]);
    }

    /// A product that passes far below the double range comes back exactly
    /// (up to rounding) when the factors bring it back.
    #[test]
    fn products_pass_through_the_subnormal_range() {
        let mut p = Product::from_ln(-1000.0);
        assert_eq!(p.get(), 0.0);
        for _ in 0..10 {
            p.times(libm::exp(99.0));
        }
        assert!((p.get() / libm::exp(-10.0) - 1.0).abs() < 1e-12);
        let mut q = Product::from_ln(0.0);
        for _ in 0..20 {
            q.times(1e-40);
        }
        assert_eq!(q.get(), 0.0);
        for _ in 0..20 {
            q.times(1e40);
        }
        assert!((q.get() - 1.0).abs() < 1e-12);
        assert_eq!(Product::from_ln(f64::NEG_INFINITY).get(), 0.0);
    }
}
