//! Evaluation of the truncated series the special functions are built from.
//!
//! * [`power`]: `c_0 + c_1 t + ... + c_n t^n` by Horner's rule. Used only where
//!   every term is non-negative for the arguments in use (the power series of
//!   `I0`, `I1` and of the regular parts of `K0`, `K1`), so the rounding error is
//!   at most about `(n + 1)` half-ulps of the sum and in practice about one.
//! * [`chebyshev`]: `c_0 + c_1 T_1(s) + ... + c_n T_n(s)` on `|s| <= 1` by
//!   Clenshaw's recurrence. Used for series whose `c_0` dominates and whose
//!   coefficients decay geometrically, where the error is a few ulps of `c_0`.

/// `sum_k c[k] t^k` by Horner's rule; `c` must not be empty.
pub(crate) fn power(c: &[f64], t: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * t + ck)
}

/// `sum_k c[k] T_k(s)` by Clenshaw's recurrence, `T_k` the Chebyshev
/// polynomials of the first kind; `c` must not be empty.
pub(crate) fn chebyshev(c: &[f64], s: f64) -> f64 {
    let two_s = 2.0 * s;
    let (b1, b2) = c[1..]
        .iter()
        .rev()
        .fold((0.0, 0.0), |(b1, b2), &ck| (ck + two_s * b1 - b2, b1));
    c[0] + s * b1 - b2
}

/// Two Chebyshev series at the same `s`, their Clenshaw recurrences run
/// side by side (independent, so they overlap in the pipeline). The shorter
/// one is padded with leading zero coefficients, which leave its recurrence
/// exactly zero until its own coefficients start: each result equals
/// [`chebyshev`] of its series bit for bit.
pub(crate) fn chebyshev2(a: &[f64], b: &[f64], s: f64) -> (f64, f64) {
    let two_s = 2.0 * s;
    let top = a.len().max(b.len());
    let (mut a1, mut a2, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0);
    for k in (1..top).rev() {
        let (ak, bk) = (
            a.get(k).copied().unwrap_or(0.0),
            b.get(k).copied().unwrap_or(0.0),
        );
        (a1, a2) = (ak + two_s * a1 - a2, a1);
        (b1, b2) = (bk + two_s * b1 - b2, b1);
    }
    (a[0] + s * a1 - a2, b[0] + s * b1 - b2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_evaluates_a_cubic() {
        // 1 + 2t + 3t^2 + 4t^3 at t = 0.5 is 1 + 1 + 0.75 + 0.5, exact in binary.
        assert_eq!(power(&[1.0, 2.0, 3.0, 4.0], 0.5), 3.25);
        assert_eq!(power(&[7.0], 123.0), 7.0);
    }

    #[test]
    fn chebyshev_matches_the_explicit_polynomials() {
        // T_2(s) = 2s^2 - 1, T_3(s) = 4s^3 - 3s.
        for s in [-1.0, -0.75, -0.25, 0.0, 0.5, 1.0] {
            let explicit =
                0.5 + 0.25 * s + 3.0 * (2.0 * s * s - 1.0) - 2.0 * (4.0 * s * s * s - 3.0 * s);
            let clenshaw = chebyshev(&[0.5, 0.25, 3.0, -2.0], s);
            assert!(
                (clenshaw - explicit).abs() <= 1e-15,
                "s = {s}: {clenshaw} vs {explicit}"
            );
        }
        assert_eq!(chebyshev(&[7.0], 0.3), 7.0);
    }

    #[test]
    fn paired_chebyshev_equals_two_single_ones_bit_for_bit() {
        let a = [0.5, 0.25, 3.0, -2.0, 0.125];
        let b = [1.5, -0.75, 0.3];
        for s in [-1.0, -0.3, 0.0, 0.41, 1.0] {
            assert_eq!(chebyshev2(&a, &b, s), (chebyshev(&a, s), chebyshev(&b, s)));
            assert_eq!(chebyshev2(&b, &a, s), (chebyshev(&b, s), chebyshev(&a, s)));
        }
    }
}
