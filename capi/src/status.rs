//! Status codes, their static messages, and the thread-local detail of the
//! last failure.
//!
//! Every fallible entry returns a [`janus_status`]; `0` is success. Values are
//! part of the ABI: they never change, and a retired value is never reused.

use core::cell::RefCell;
use core::ffi::c_char;
use core::fmt::Write;

use kernel::Error;

/// The outcome of a call. `JANUS_STATUS_OK` (0) is success; every other value
/// names one kind of failure. After a failure the handle is unchanged and
/// usable, except after `JANUS_STATUS_PANIC`, which poisons it (every later
/// call on it returns `JANUS_STATUS_PANIC`; free it). The detail of the last
/// failure on the calling thread (e.g. which particles overlap) is available
/// from `janus_last_error_message`.
#[repr(i32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum janus_status {
    /// Success.
    Ok = 0,
    /// A required pointer argument is NULL.
    NullPointer = 1,
    /// A struct's `struct_size` is not the size of a known version of it.
    BadStructSize = 2,
    /// A bug inside the library was caught at the boundary (a Rust panic).
    Panic = 3,
    /// A caller-provided buffer or workspace is smaller than its size query asked for.
    BufferTooSmall = 4,
    /// The number of points per particle is odd, below 8 or above 1024.
    BadPointCount = 5,
    /// The number of particles (or of unknowns) is zero or negative.
    NoParticles = 6,
    /// Arrays describing the same objects have different lengths.
    LengthMismatch = 7,
    /// A coordinate, angle, parameter or time step is NaN or infinite.
    NonFinite = 8,
    /// A radius, length, modulus or time step that must be positive is not.
    NonPositive = 9,
    /// A parameter or option outside its admissible range (the detail names
    /// it, its value and the range).
    InvalidParameter = 10,
    /// Two particles overlap or touch, or a step would move two particles
    /// through each other (retry with a smaller `dt`).
    Overlap = 11,
    /// An iterative solve stopped before reaching its tolerance.
    NoConvergence = 12,
    /// The thread pool of a handle could not be created.
    ThreadPool = 13,
    /// Memory could not be had: the size of what was asked overflows the
    /// address space, or the system refused to reserve it. Nothing was made.
    OutOfMemory = 14,
    /// The handle is inside a call that has not returned: a flow callback
    /// called back into its own handle, or two threads used one handle at
    /// once. The call did nothing; the handle stays usable.
    Reentrant = 15,
    /// A caller's callback reported a failure (a non-zero return of the
    /// matrix–vector callback of `janus_gmres_checked`; the detail gives its
    /// code and the call at which it came). The call stopped there.
    CallbackFailed = 16,
}

impl janus_status {
    /// Every status, in order of value.
    pub const ALL: [janus_status; 17] = [
        janus_status::Ok,
        janus_status::NullPointer,
        janus_status::BadStructSize,
        janus_status::Panic,
        janus_status::BufferTooSmall,
        janus_status::BadPointCount,
        janus_status::NoParticles,
        janus_status::LengthMismatch,
        janus_status::NonFinite,
        janus_status::NonPositive,
        janus_status::InvalidParameter,
        janus_status::Overlap,
        janus_status::NoConvergence,
        janus_status::ThreadPool,
        janus_status::OutOfMemory,
        janus_status::Reentrant,
        janus_status::CallbackFailed,
    ];

    /// The static, NUL-terminated message of this status.
    fn message(self) -> &'static str {
        match self {
            janus_status::Ok => "success\0",
            janus_status::NullPointer => "a required pointer argument is NULL\0",
            janus_status::BadStructSize => {
                "struct_size is not the size of a known struct version\0"
            }
            janus_status::Panic => "internal error (a panic was caught at the C boundary)\0",
            janus_status::BufferTooSmall => "a caller-provided buffer or workspace is too small\0",
            janus_status::BadPointCount => {
                "points per particle must be even, at least 8 and at most 1024\0"
            }
            janus_status::NoParticles => "the number of particles or unknowns must be positive\0",
            janus_status::LengthMismatch => "array lengths do not match\0",
            janus_status::NonFinite => "a value is NaN or infinite\0",
            janus_status::NonPositive => "a value that must be positive is not\0",
            janus_status::InvalidParameter => "a parameter or option is out of range\0",
            janus_status::Overlap => "particles overlap\0",
            janus_status::NoConvergence => "an iterative solve did not converge\0",
            janus_status::ThreadPool => "the thread pool could not be created\0",
            janus_status::OutOfMemory => "memory could not be reserved (the size overflows, or the system refused)\0",
            janus_status::Reentrant => "the handle is already inside a call (re-entered from its flow callback, or used by two threads)\0",
            janus_status::CallbackFailed => "a caller's callback reported a failure\0",
        }
    }
}

/// The kernel error's status code.
pub(crate) fn status_of(e: &Error) -> janus_status {
    match e {
        Error::BadPointCount { .. } => janus_status::BadPointCount,
        Error::NoParticles => janus_status::NoParticles,
        Error::LengthMismatch { .. } => janus_status::LengthMismatch,
        Error::NonFinite { .. } => janus_status::NonFinite,
        Error::NonPositive { .. } => janus_status::NonPositive,
        Error::InvalidParameter { .. }
        | Error::OutOfRange { .. }
        | Error::IndefiniteMobility { .. } => janus_status::InvalidParameter,
        Error::Overlap { .. } | Error::StepTooLarge { .. } => janus_status::Overlap,
        Error::NoConvergence { .. } | Error::SquareRootNoConvergence { .. } => {
            janus_status::NoConvergence
        }
        Error::WorkspaceTooSmall { .. } => janus_status::BufferTooSmall,
        Error::OutOfMemory { .. } | Error::TreeStorage { .. } => janus_status::OutOfMemory,
    }
}

/// Capacity of the detail message, bytes including the NUL.
const DETAIL_CAPACITY: usize = 256;

/// The detail of the last failure on this thread: a fixed buffer, so that
/// recording it never allocates.
struct Detail {
    bytes: [u8; DETAIL_CAPACITY],
    len: usize,
}

impl Write for Detail {
    /// Appends what fits, cutting at a character boundary.
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let room = DETAIL_CAPACITY - 1 - self.len;
        let mut take = s.len().min(room);
        while !s.is_char_boundary(take) {
            take -= 1;
        }
        self.bytes[self.len..self.len + take].copy_from_slice(&s.as_bytes()[..take]);
        self.len += take;
        Ok(())
    }
}

std::thread_local! {
    static DETAIL: RefCell<Detail> = const {
        RefCell::new(Detail { bytes: [0; DETAIL_CAPACITY], len: 0 })
    };
}

/// Records `detail` as the last failure of this thread and returns `status`.
pub(crate) fn fail(status: janus_status, detail: core::fmt::Arguments) -> janus_status {
    DETAIL.with(|d| {
        let mut d = d.borrow_mut();
        d.len = 0;
        // Writing into a fixed buffer cannot fail.
        let _ = d.write_fmt(detail);
    });
    status
}

/// Records the kernel error `e` and returns its status.
pub(crate) fn fail_with(e: Error) -> janus_status {
    fail(status_of(&e), format_args!("{e}"))
}

/// The static message of `status`, NUL-terminated; never NULL, never to be freed.
/// An unknown value gives "unknown status".
#[no_mangle]
pub extern "C" fn janus_status_message(status: i32) -> *const c_char {
    let message = janus_status::ALL
        .iter()
        .find(|s| **s as i32 == status)
        .map_or("unknown status\0", |s| s.message());
    message.as_ptr().cast()
}

/// Copies the detail of the last failure on the calling thread (for example
/// "particles 0 and 1 overlap") into `buf`, NUL-terminated and truncated to
/// `len` bytes, like `snprintf`. Returns the length of the full message
/// without its NUL (0 when no call on this thread has failed). `buf` may be
/// NULL when `len` is 0, to query the length.
///
/// # Safety
/// `buf` must be NULL or point to `len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn janus_last_error_message(buf: *mut c_char, len: usize) -> usize {
    DETAIL.with(|d| {
        let d = d.borrow();
        if !buf.is_null() && len > 0 {
            let n = d.len.min(len - 1);
            // SAFETY: the caller provides `len >= n + 1` writable bytes at `buf`.
            unsafe {
                core::ptr::copy_nonoverlapping(d.bytes.as_ptr(), buf.cast::<u8>(), n);
                *buf.add(n) = 0;
            }
        }
        d.len
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    #[test]
    fn every_status_has_its_own_message_and_value() {
        for (k, s) in janus_status::ALL.iter().enumerate() {
            assert_eq!(*s as i32, k as i32);
            let m = unsafe { CStr::from_ptr(janus_status_message(*s as i32)) };
            assert!(!m.to_bytes().is_empty());
            for t in &janus_status::ALL[..k] {
                assert_ne!(t.message(), s.message());
            }
        }
        let unknown = unsafe { CStr::from_ptr(janus_status_message(999)) };
        assert_eq!(unknown.to_str(), Ok("unknown status"));
    }

    #[test]
    fn last_error_is_truncated_like_snprintf() {
        let s = fail_with(Error::Overlap { i: 3, j: 7 });
        assert_eq!(s, janus_status::Overlap);
        let full = "particles 3 and 7 overlap";
        assert_eq!(
            unsafe { janus_last_error_message(core::ptr::null_mut(), 0) },
            full.len()
        );
        let mut buf = [1 as c_char; 10];
        let n = unsafe { janus_last_error_message(buf.as_mut_ptr(), buf.len()) };
        assert_eq!(n, full.len());
        let got = unsafe { CStr::from_ptr(buf.as_ptr()) };
        assert_eq!(got.to_str(), Ok(&full[..9]));
    }

    /// The thermal square root's failure is `NO_CONVERGENCE`, and its
    /// detail (the products, the last change, the tolerance) fits whole.
    #[test]
    fn a_square_root_that_does_not_converge_is_no_convergence_in_full() {
        let e = Error::SquareRootNoConvergence {
            products: 100,
            change: -1.2345678901234567e-300,
            tolerance: 1.0000000000000002e-6,
        };
        assert_eq!(fail_with(e), janus_status::NoConvergence);
        let full = e.to_string();
        let mut buf = [1 as c_char; DETAIL_CAPACITY];
        let n = unsafe { janus_last_error_message(buf.as_mut_ptr(), buf.len()) };
        let got = unsafe { CStr::from_ptr(buf.as_ptr()) };
        assert_eq!((n, got.to_str()), (full.len(), Ok(full.as_str())));
        assert!(full.contains("square root") && full.contains("100 mobility products"));
    }

    #[test]
    fn long_details_are_cut_at_the_capacity() {
        let long = "é".repeat(300);
        fail(janus_status::InvalidParameter, format_args!("{long}"));
        let n = unsafe { janus_last_error_message(core::ptr::null_mut(), 0) };
        assert!(n < DETAIL_CAPACITY && n % 2 == 0, "{n}");
    }
}
