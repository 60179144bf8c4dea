//! Input checks shared by every entry point of the kernel: each returns the
//! kernel's [`Error`] for the first offending value, before anything is
//! written.

use crate::Error;

/// `s` is non-empty and every entry finite; returns its length.
pub(crate) fn finite_slice(what: &'static str, s: &[f64]) -> Result<usize, Error> {
    if s.is_empty() {
        return Err(Error::NoParticles);
    }
    match s.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite { what, index }),
        None => Ok(s.len()),
    }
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
    match s.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite { what, index }),
        None => Ok(()),
    }
}

/// `found == expected`.
pub(crate) fn length(expected: usize, found: usize) -> Result<(), Error> {
    match found == expected {
        true => Ok(()),
        false => Err(Error::LengthMismatch { expected, found }),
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
    }
}
