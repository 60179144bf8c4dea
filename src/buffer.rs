//! The kernel's buffers: allocated fallibly, and sized in closed form.
//!
//! Every buffer a simulation holds is allocated once, by a reservation that
//! can fail ([`filled`], [`copied`]): a problem too large for the address
//! space or for the memory at hand is [`Error::OutOfMemory`], never an abort.
//! Beside each constructor sits its `footprint`, the same buffers counted
//! from the sizes alone (constant time, nothing allocated), so that a size
//! can be asked before anything is made.
//!
//! A buffer of `len` values of type `T` takes `len size_of::<T>()` bytes in
//! one allocation aligned to `align_of::<T>()`; an empty one allocates
//! nothing. Carved one after the other from memory of any alignment, the
//! buffers of a [`Footprint`] need at most `bytes + slack` bytes, `slack` the
//! sum of `align_of::<T>() - 1` over the allocations.

use alloc::vec::Vec;

use crate::Error;

/// The memory of a set of buffers (module doc).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Footprint {
    /// Bytes of the buffers.
    pub bytes: usize,
    /// The sum over the allocations of their alignment less one.
    pub slack: usize,
}

impl Footprint {
    /// One buffer of `len` values of `T`; `None` when its size overflows.
    pub fn of<T>(len: usize) -> Option<Footprint> {
        let bytes = len.checked_mul(core::mem::size_of::<T>())?;
        let slack = match bytes {
            0 => 0,
            _ => core::mem::align_of::<T>() - 1,
        };
        Some(Footprint { bytes, slack })
    }

    /// The sum of `parts`; `None` when one of them or the sum overflows.
    pub fn total(parts: impl IntoIterator<Item = Option<Footprint>>) -> Option<Footprint> {
        parts
            .into_iter()
            .try_fold(Footprint::default(), |sum, part| {
                let part = part?;
                Some(Footprint {
                    bytes: sum.bytes.checked_add(part.bytes)?,
                    slack: sum.slack.checked_add(part.slack)?,
                })
            })
    }

    /// `bytes + slack`: what carving the buffers needs at any alignment.
    pub fn carved(&self) -> Option<usize> {
        self.bytes.checked_add(self.slack)
    }
}

/// A buffer of `len` copies of `value` (`None`: the size overflowed), or
/// [`Error::OutOfMemory`] when the memory cannot be had.
pub fn filled<T: Clone>(len: Option<usize>, value: T) -> Result<Vec<T>, Error> {
    let len = len.ok_or(Error::OutOfMemory { bytes: None })?;
    let mut v = with_room(Some(len))?;
    v.resize(len, value);
    Ok(v)
}

/// A buffer of zeros (see [`filled`]).
pub fn zeros(len: Option<usize>) -> Result<Vec<f64>, Error> {
    filled(len, 0.0)
}

/// A copy of `values` in a buffer of its own (see [`filled`]).
pub fn copied<T: Clone>(values: &[T]) -> Result<Vec<T>, Error> {
    let mut v = with_room(Some(values.len()))?;
    v.extend_from_slice(values);
    Ok(v)
}

/// An empty vector with room for exactly `len` values, in one allocation
/// (see [`filled`]): pushing up to `len` values never reallocates.
pub fn with_room<T>(len: Option<usize>) -> Result<Vec<T>, Error> {
    let len = len.ok_or(Error::OutOfMemory { bytes: None })?;
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| Error::OutOfMemory {
        bytes: len.checked_mul(core::mem::size_of::<T>()),
    })?;
    Ok(v)
}

/// A copy of `v` with the room `v` has reserved, not only its length (what
/// `Vec::clone` keeps): the clone of a workspace whose buffers grow into
/// reserved room within a step must not allocate there either. Aborts on
/// exhaustion, as `Vec::clone` does.
pub fn clone_with_room<T: Clone>(v: &Vec<T>) -> Vec<T> {
    let mut c = Vec::with_capacity(v.capacity());
    c.extend_from_slice(v);
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn footprints_add_and_refuse_overflow() {
        let f = Footprint::of::<f64>(10).unwrap();
        assert_eq!(
            f,
            Footprint {
                bytes: 80,
                slack: 7
            }
        );
        assert_eq!(Footprint::of::<f64>(0), Some(Footprint::default()));
        assert_eq!(Footprint::of::<f64>(usize::MAX / 4), None);
        let sum = Footprint::total([Footprint::of::<u8>(3), Some(f)]).unwrap();
        assert_eq!(
            sum,
            Footprint {
                bytes: 83,
                slack: 7
            }
        );
        assert_eq!(sum.carved(), Some(90));
        assert_eq!(Footprint::total([Some(f), None]), None);
        let half = Footprint::of::<u8>(usize::MAX / 2 + 1);
        assert_eq!(Footprint::total([half, half]), None);
    }

    #[test]
    fn buffers_are_exact_and_failures_are_errors() {
        let v = filled(Some(5), 2.0).unwrap();
        assert_eq!((v.len(), v.capacity()), (5, 5));
        assert_eq!(v, [2.0; 5]);
        let c = copied(&[1.0, 2.0, 3.0]).unwrap();
        assert_eq!((c.len(), c.capacity()), (3, 3));
        assert_eq!(zeros(None), Err(Error::OutOfMemory { bytes: None }));
        // More than the address space holds: refused by the reservation.
        assert_eq!(
            zeros(Some(usize::MAX / 8)),
            Err(Error::OutOfMemory {
                bytes: Some(usize::MAX / 8 * 8)
            })
        );
    }
}
