//! The boundary between C and Rust: a panic never unwinds into the caller,
//! and raw pointers become references or slices only after a NULL check.

use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::status::{fail, janus_status};

/// Runs the body of an entry point. `Err(status)` and a caught panic both
/// become a status; a panic also records its message as the last error.
pub(crate) fn guard<F>(body: F) -> janus_status
where
    F: FnOnce() -> Result<(), janus_status>,
{
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => janus_status::Ok,
        Ok(Err(status)) => status,
        Err(payload) => {
            let text = payload
                .downcast_ref::<&str>()
                .copied()
                .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
                .unwrap_or("(no message)");
            fail(janus_status::Panic, format_args!("panic: {text}"))
        }
    }
}

/// `Err(NullPointer)` when `p` is NULL.
pub(crate) fn non_null<T>(p: *const T, what: &str) -> Result<(), janus_status> {
    match p.is_null() {
        true => Err(fail(
            janus_status::NullPointer,
            format_args!("{what} is NULL"),
        )),
        false => Ok(()),
    }
}

/// The `len` values at `p`.
///
/// # Safety
/// `p` must be NULL or point to `len` initialised values that nothing writes
/// during the returned lifetime.
pub(crate) unsafe fn input<'a>(
    p: *const f64,
    len: usize,
    what: &str,
) -> Result<&'a [f64], janus_status> {
    non_null(p, what)?;
    // SAFETY: non-NULL, and the caller guarantees `len` readable values.
    Ok(unsafe { core::slice::from_raw_parts(p, len) })
}

/// The `len` writable values at `p`.
///
/// # Safety
/// `p` must be NULL or point to `len` writable values that nothing else
/// accesses during the returned lifetime.
pub(crate) unsafe fn output<'a>(
    p: *mut f64,
    len: usize,
    what: &str,
) -> Result<&'a mut [f64], janus_status> {
    non_null(p, what)?;
    // SAFETY: non-NULL, and the caller guarantees `len` exclusive values.
    Ok(unsafe { core::slice::from_raw_parts_mut(p, len) })
}

/// Writes `value` through `p`.
///
/// # Safety
/// `p` must be NULL or valid for a write of `T`.
pub(crate) unsafe fn store<T>(p: *mut T, value: T, what: &str) -> Result<(), janus_status> {
    non_null(p, what)?;
    // SAFETY: non-NULL and writable by the caller's contract.
    unsafe { p.write(value) };
    Ok(())
}

/// A C count as a `usize`: `Err(NoParticles)` unless positive.
pub(crate) fn positive_count(n: i64, what: &str) -> Result<usize, janus_status> {
    match usize::try_from(n) {
        Ok(k) if k > 0 => Ok(k),
        _ => Err(fail(
            janus_status::NoParticles,
            format_args!("{what} must be positive (got {n})"),
        )),
    }
}

/// A C count as a `usize`: `Err(InvalidParameter)` when negative.
pub(crate) fn count(n: i64, what: &str) -> Result<usize, janus_status> {
    usize::try_from(n).map_err(|_| {
        fail(
            janus_status::InvalidParameter,
            format_args!("{what} must not be negative (got {n})"),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_a_status_with_its_message() {
        let status = guard(|| panic!("deliberate"));
        assert_eq!(status, janus_status::Panic);
        let mut buf = [0 as core::ffi::c_char; 64];
        unsafe { crate::status::janus_last_error_message(buf.as_mut_ptr(), buf.len()) };
        let text = unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) };
        assert_eq!(text.to_str(), Ok("panic: deliberate"));
        let formatted = guard(|| panic!("index {}", 3));
        assert_eq!(formatted, janus_status::Panic);
    }

    #[test]
    fn errors_and_success_pass_through() {
        assert_eq!(guard(|| Ok(())), janus_status::Ok);
        assert_eq!(guard(|| Err(janus_status::Overlap)), janus_status::Overlap);
        assert_eq!(
            non_null(core::ptr::null::<f64>(), "x"),
            Err(janus_status::NullPointer)
        );
        assert_eq!(positive_count(0, "nb"), Err(janus_status::NoParticles));
        assert_eq!(positive_count(-3, "nb"), Err(janus_status::NoParticles));
        assert_eq!(count(-1, "m"), Err(janus_status::InvalidParameter));
        assert_eq!(count(0, "m"), Ok(0));
    }
}
