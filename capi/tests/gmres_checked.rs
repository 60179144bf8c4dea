//! `janus_gmres_checked`: a matrix–vector callback that returns a status. A
//! failure at call `k` stops GMRES there (the callback is called exactly `k`
//! times), `x` and `info` keep their values, the status is CALLBACK_FAILED
//! and the detail gives the code and the call; without failures the result
//! equals `janus_gmres`'s bit for bit.

mod common;

use std::ffi::c_void;
use std::ptr::null_mut;

use janus::*;

const N: usize = 6;

/// The callback's state: calls so far, the call that fails (0: none) and
/// the code it returns then.
struct Counter {
    calls: u64,
    fail_at: u64,
    code: i32,
}

/// `y = A x`, `A` upper bidiagonal with diagonal `1 .. N` and `0.5` above
/// (GMRES needs `N` products after the first residual); returns
/// `Counter::code` at call `Counter::fail_at`.
unsafe extern "C" fn counted(n: i64, x: *const f64, y: *mut f64, user: *mut c_void) -> i32 {
    let c = unsafe { &mut *user.cast::<Counter>() };
    c.calls += 1;
    if c.calls == c.fail_at {
        return c.code;
    }
    let (x, y) = unsafe {
        (
            std::slice::from_raw_parts(x, n as usize),
            std::slice::from_raw_parts_mut(y, n as usize),
        )
    };
    for i in 0..n as usize {
        y[i] = (i + 1) as f64 * x[i]
            + if i + 1 < n as usize {
                0.5 * x[i + 1]
            } else {
                0.0
            };
    }
    0
}

/// The same operator as a `void` callback, for `janus_gmres`.
unsafe extern "C" fn plain(n: i64, x: *const f64, y: *mut f64, _user: *mut c_void) {
    let mut c = Counter {
        calls: 0,
        fail_at: 0,
        code: 0,
    };
    unsafe { counted(n, x, y, (&mut c as *mut Counter).cast()) };
}

const B: [f64; N] = [1.0, -2.0, 0.5, 3.0, -1.25, 0.75];
const GUESS: [f64; N] = [0.1, 0.2, -0.3, 0.4, 0.5, -0.6];

fn params() -> janus_gmres_params {
    let mut p: janus_gmres_params = common::sized();
    assert_eq!(
        unsafe { janus_gmres_params_default(&mut p) },
        janus_status::Ok
    );
    p
}

/// The workspace `janus_gmres_checked` needs: the size query plus `N`.
fn checked_len(p: &janus_gmres_params) -> usize {
    let mut len = 0;
    assert_eq!(
        unsafe { janus_gmres_workspace_size(N as i64, p.restart, &mut len) },
        janus_status::Ok
    );
    len as usize + N
}

/// A sentinel report, to see whether a call wrote it.
fn sentinel() -> janus_gmres_info {
    let mut info: janus_gmres_info = common::sized();
    info.iterations = -99;
    info.residual = -1.5;
    info
}

/// `janus_gmres_checked` from `GUESS` with a workspace of `len` doubles.
fn run(c: &mut Counter, len: usize) -> (janus_status, [f64; N], janus_gmres_info) {
    let p = params();
    let mut work = vec![0.0; len];
    let (mut x, mut info) = (GUESS, sentinel());
    let s = unsafe {
        janus_gmres_checked(
            N as i64,
            Some(counted),
            (c as *mut Counter).cast(),
            B.as_ptr(),
            x.as_mut_ptr(),
            &p,
            work.as_mut_ptr(),
            len as i64,
            &mut info,
        )
    };
    (s, x, info)
}

fn last_error() -> String {
    let mut buf = [0 as std::ffi::c_char; 256];
    unsafe { janus::status::janus_last_error_message(buf.as_mut_ptr(), buf.len()) };
    unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

#[test]
fn a_callback_failing_at_call_k_stops_gmres_there_and_leaves_x_unchanged() {
    let len = checked_len(&params());
    // call 1 is the initial residual's product; the solve takes N + 1
    for (fail_at, code) in [(1, -7), (2, 3), (5, 1), (N as u64 + 1, i32::MIN)] {
        let mut c = Counter {
            calls: 0,
            fail_at,
            code,
        };
        let (s, x, info) = run(&mut c, len);
        assert_eq!(s, janus_status::CallbackFailed, "failure at call {fail_at}");
        assert_eq!(c.calls, fail_at, "GMRES went on after the failure");
        assert_eq!(x.map(f64::to_bits), GUESS.map(f64::to_bits), "x changed");
        assert_eq!(
            (info.iterations, info.residual),
            (-99, -1.5),
            "info written"
        );
        let detail = last_error();
        assert_eq!(
            detail,
            format!(
                "the matvec callback returned {code} at call {fail_at}: GMRES stopped there, x unchanged"
            )
        );
    }
}

#[test]
fn without_failures_the_checked_entry_equals_janus_gmres_bit_for_bit() {
    let p = params();
    let len = checked_len(&p);
    let mut c = Counter {
        calls: 0,
        fail_at: 0,
        code: 0,
    };
    let (s, x, info) = run(&mut c, len);
    assert_eq!(s, janus_status::Ok);
    let mut work = vec![0.0; len - N];
    let (mut want, mut want_info) = (GUESS, sentinel());
    let s = unsafe {
        janus_gmres(
            N as i64,
            Some(plain),
            null_mut(),
            B.as_ptr(),
            want.as_mut_ptr(),
            &p,
            work.as_mut_ptr(),
            (len - N) as i64,
            &mut want_info,
        )
    };
    assert_eq!(s, janus_status::Ok);
    assert_eq!(x.map(f64::to_bits), want.map(f64::to_bits));
    assert_eq!(info.iterations, want_info.iterations);
    assert_eq!(info.residual.to_bits(), want_info.residual.to_bits());
    assert!(info.residual <= p.tol && info.iterations >= 1);
}

#[test]
fn a_short_workspace_or_a_null_callback_is_refused_and_changes_nothing() {
    let p = params();
    let len = checked_len(&p);
    let mut c = Counter {
        calls: 0,
        fail_at: 0,
        code: 0,
    };
    // the size janus_gmres takes is one vector short
    let (s, x, info) = run(&mut c, len - N);
    assert_eq!(s, janus_status::BufferTooSmall);
    assert_eq!(c.calls, 0);
    assert_eq!(x.map(f64::to_bits), GUESS.map(f64::to_bits));
    assert_eq!((info.iterations, info.residual), (-99, -1.5));
    assert!(last_error().contains(&format!("janus_gmres_checked needs {len}")));

    let mut work = vec![0.0; len];
    let mut x = GUESS;
    let s = unsafe {
        janus_gmres_checked(
            N as i64,
            None,
            null_mut(),
            B.as_ptr(),
            x.as_mut_ptr(),
            &p,
            work.as_mut_ptr(),
            len as i64,
            null_mut(),
        )
    };
    assert_eq!(s, janus_status::NullPointer);
    assert_eq!(last_error(), "matvec is NULL");
    assert_eq!(x.map(f64::to_bits), GUESS.map(f64::to_bits));
}
