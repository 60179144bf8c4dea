//! Input checks shared by every entry point of the kernel: each returns the
//! kernel's [`Error`] for the first offending value, before anything is
//! written.

use crate::Error;

/// `s` is non-empty and every entry finite; returns its length.
pub(crate) fn finite_slice(what: &'static str, s: &[f64]) -> Result<usize, Error> {
    if s.is_empty() {
        return Err(Error::NoParticles);
    }
    finite_result(what, s)?;
    Ok(s.len())
}

/// Every slice in `rest` is finite and as long as `first`; returns that length.
pub(crate) fn finite_slices(
    first: (&'static str, &[f64]),
    rest: &[(&'static str, &[f64])],
) -> Result<usize, Error> {
    let n = finite_slice(first.0, first.1)?;
    for &(what, s) in rest {
        if s.len() != n {
            return Err(Error::LengthMismatch {
                expected: n,
                found: s.len(),
            });
        }
        finite_slice(what, s)?;
    }
    Ok(n)
}

/// `s` has length `n` and every entry finite.
pub(crate) fn finite_of_length(what: &'static str, s: &[f64], n: usize) -> Result<(), Error> {
    length(n, s.len())?;
    finite_result(what, s)
}

/// `found == expected`.
pub(crate) fn length(expected: usize, found: usize) -> Result<(), Error> {
    match found == expected {
        true => Ok(()),
        false => Err(Error::LengthMismatch { expected, found }),
    }
}

/// `v` finite and in `[lo, hi]`: `NonFinite` or `OutOfRange` (naming
/// `what[index]`, its value and `range`, the interval in words) otherwise.
pub(crate) fn within(
    what: &'static str,
    index: usize,
    v: f64,
    (lo, hi): (f64, f64),
    range: &'static str,
) -> Result<(), Error> {
    if !v.is_finite() {
        return Err(Error::NonFinite { what, index });
    }
    match (lo..=hi).contains(&v) {
        true => Ok(()),
        false => Err(Error::OutOfRange {
            what,
            index,
            value: v,
            range,
        }),
    }
}

/// Every entry of `s` finite and in `[lo, hi]` ([`within`]).
pub(crate) fn all_within(
    what: &'static str,
    s: &[f64],
    bounds: (f64, f64),
    range: &'static str,
) -> Result<(), Error> {
    s.iter()
        .enumerate()
        .try_for_each(|(index, &v)| within(what, index, v, bounds, range))
}

/// Target points `(tx[k], ty[k])`: equal lengths, every coordinate finite and
/// within [`crate::numerics::geometry::disks::COORDINATES`].
pub(crate) fn targets(tx: &[f64], ty: &[f64]) -> Result<(), Error> {
    use crate::numerics::geometry::disks::{COORDINATES, COORDINATE_RANGE};
    length(tx.len(), ty.len())?;
    all_within("target x", tx, COORDINATES, COORDINATE_RANGE)?;
    all_within("target y", ty, COORDINATES, COORDINATE_RANGE)
}

/// A computed result that must be finite before it is returned with success:
/// `NonFinite` naming `what` and the first bad index otherwise.
pub(crate) fn finite_result(what: &'static str, s: &[f64]) -> Result<(), Error> {
    match s.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite { what, index }),
        None => Ok(()),
    }
}

/// A computed field `u` and its gradient, if any, finite ([`finite_result`];
/// the gradient is named `"gradient"`).
pub(crate) fn finite_field(
    what: &'static str,
    u: &[f64],
    grad: &Option<(&mut [f64], &mut [f64])>,
) -> Result<(), Error> {
    finite_result(what, u)?;
    match grad {
        Some((gx, gy)) => finite_result("gradient", gx).and(finite_result("gradient", gy)),
        None => Ok(()),
    }
}

/// A scalar that must be finite and strictly positive.
pub(crate) fn positive(what: &'static str, v: f64) -> Result<(), Error> {
    if !v.is_finite() {
        return Err(Error::NonFinite { what, index: 0 });
    }
    if v <= 0.0 {
        return Err(Error::NonPositive { what, index: 0 });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reports_the_first_bad_value() {
        assert_eq!(finite_slice("x", &[]), Err(Error::NoParticles));
        assert_eq!(
            finite_slice("x", &[1.0, f64::INFINITY]),
            Err(Error::NonFinite {
                what: "x",
                index: 1
            })
        );
        assert_eq!(
            finite_slices(("x", &[1.0, 2.0]), &[("y", &[1.0])]),
            Err(Error::LengthMismatch {
                expected: 2,
                found: 1
            })
        );
        assert_eq!(
            finite_slices(("x", &[1.0]), &[("y", &[f64::NAN])]),
            Err(Error::NonFinite {
                what: "y",
                index: 0
            })
        );
        assert_eq!(finite_slices(("x", &[1.0]), &[("y", &[2.0])]), Ok(1));
        assert_eq!(
            positive("c", 0.0),
            Err(Error::NonPositive {
                what: "c",
                index: 0
            })
        );
        assert_eq!(
            positive("c", f64::NAN),
            Err(Error::NonFinite {
                what: "c",
                index: 0
            })
        );
        assert_eq!(positive("c", 1e-300), Ok(()));
        assert_eq!(within("c", 2, 1.0, (0.0, 1.0), "[0, 1]"), Ok(()));
        assert_eq!(
            within("c", 2, 1.5, (0.0, 1.0), "[0, 1]"),
            Err(Error::OutOfRange {
                what: "c",
                index: 2,
                value: 1.5,
                range: "[0, 1]"
            })
        );
        assert!(matches!(
            within("c", 0, f64::NAN, (0.0, 1.0), "[0, 1]"),
            Err(Error::NonFinite { what: "c", .. })
        ));
        assert!(matches!(
            targets(&[0.0, 2e6], &[0.0, 0.0]),
            Err(Error::OutOfRange {
                what: "target x",
                index: 1,
                ..
            })
        ));
        assert!(matches!(
            finite_result("u", &[0.0, f64::INFINITY]),
            Err(Error::NonFinite {
                what: "u",
                index: 1
            })
        ));
    }
}
