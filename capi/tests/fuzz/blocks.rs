//! The building blocks on drawn arguments: the screened-Laplace and Stokes
//! layer potentials, GMRES (its size query and a solve whose true residual
//! is checked), one Adams–Bashforth step, the `*_default` functions and the
//! messages. A failure must leave the caller's outputs as they were; an OK
//! call must write only finite values, and GMRES's `x` must meet its
//! tolerance.

use core::ffi::c_void;
use core::mem::{offset_of, size_of};
use std::ffi::CStr;
use std::ptr::null_mut;

use janus::status::{janus_last_error_message, janus_status_message};
use janus::*;

use super::draw::{Draw, HOSTILE_COUNTS, NON_POSITIVE_COUNTS};
use super::findings::{finite, Call, Tally, Violation};
use super::handle::{OPTIONS_PREFIXES, PARAMS_PREFIXES};

/// At most this many disks in a layer potential.
const DISKS: usize = 3;

/// At most this many GMRES unknowns or AB2 values.
const UNKNOWNS: usize = 16;

/// Node counts tried in place of a valid one; the density arrays are
/// allocated for the largest (a count beyond what the caller allocated
/// breaks the header's contract, so it is not tried).
const HOSTILE_NODES: [i64; 7] = [0, -2, 6, 7, 9, 1026, i64::MIN];
const MAX_NODES: usize = 1026;

/// One fuzz input: one of the building blocks.
pub fn run(d: &mut Draw, t: &mut Tally) {
    match d.below(7) {
        0 | 1 => layer(d, t),
        2 => gmres_solve(d, t, Matvec::Void),
        6 => gmres_solve(d, t, Matvec::Checked),
        3 => gmres_size(d, t),
        4 => adams_bashforth(d, t),
        _ => defaults_and_messages(d, t),
    }
}

fn call(d: &mut Draw, entry: &'static str, input: String) -> Call {
    Call {
        entry,
        hostile: d.take_hostile(),
        input,
    }
}

/// Checks a call whose outputs are `outputs` (all `before` before it).
fn check(t: &mut Tally, c: &Call, status: janus_status, outputs: &[f64], before: &[f64]) {
    let same = outputs
        .iter()
        .zip(before)
        .all(|(a, b)| a.to_bits() == b.to_bits());
    match status {
        janus_status::Ok if !finite(outputs) => t.flag(c, Violation::NonFiniteOk),
        janus_status::Ok => {}
        _ if !same => t.flag(c, Violation::ChangedOnError),
        _ => {}
    }
}

/// A layer potential: screened Laplace (single or double) or Stokes
/// (double or single), on up to three disks in a row, at up to four
/// targets.
fn layer(d: &mut Draw, t: &mut Tally) {
    let nb = d.int("nb", &[1, 2, 3], &NON_POSITIVE_COUNTS);
    let n = d.int("n", &[8, 16], &HOSTILE_NODES);
    let mut disks: [Vec<f64>; 4] = Default::default();
    for i in 0..DISKS {
        let valid = [
            3.0 * i as f64,
            d.uniform(-0.3, 0.3),
            d.uniform(-3.2, 3.2),
            1.25,
        ];
        for (k, name) in ["x", "y", "theta", "radius"].into_iter().enumerate() {
            disks[k].push(d.real(name, valid[k]));
        }
    }
    let density: Vec<Vec<f64>> = (0..2)
        .map(|_| {
            let valid: Vec<f64> = (0..DISKS * MAX_NODES)
                .map(|_| d.uniform(-1.0, 1.0))
                .collect();
            d.reals_sparse("density", &valid)
        })
        .collect();
    let m = d.int("m", &[0, 1, 4], &NON_POSITIVE_COUNTS);
    let tx: Vec<f64> = (0..4).map(|_| d.real_in("tx", -5.0, 12.0)).collect();
    let ty: Vec<f64> = (0..4).map(|_| d.real_in("ty", 2.0, 5.0)).collect();
    let rho = d.real_in("rho", 1.0, 10.0);
    let mu = d.real_in("mu", 0.5, 2.0);
    let kind = d.int("layer", &[0, 1, 2, 3], &[4, -1, i64::MIN]);
    let mut out = vec![0.0; 12];
    let before = out.clone();
    let [x, y, theta, radius] = &disks;
    let ptr = |d: &mut Draw, v: &[f64]| d.pointer("array", v.as_ptr() as *mut f64) as *const f64;
    let (px, py, pt, pr) = (ptr(d, x), ptr(d, y), ptr(d, theta), ptr(d, radius));
    let (p0, p1) = (ptr(d, &density[0]), ptr(d, &density[1]));
    let (ptx, pty) = (ptr(d, &tx), ptr(d, &ty));
    let o = out.as_mut_ptr();
    let (o0, o1, o2) = unsafe { (o, o.add(4), o.add(8)) };
    let (o0, o1) = (d.pointer("out", o0), d.pointer("out", o1));
    let o2 = match d.chance(0.5) {
        true => null_mut(),
        false => o2,
    };
    let (g1, g2) = match o2.is_null() {
        true => (null_mut(), null_mut()),
        false => (o1, o2),
    };
    let entry = match kind {
        2 => "janus_stokes_double_layer",
        3 => "janus_stokes_single_layer",
        _ => "janus_screened_laplace_layer",
    };
    let input = format!(
        "layer {kind}, nb {nb}, n {n}, disks {disks:?}, rho {rho:e}, mu {mu:e}, m {m}, tx {tx:?}, ty {ty:?}"
    );
    let c = call(d, entry, input);
    let status = t.call(&c, || unsafe {
        match kind {
            2 => janus_stokes_double_layer(nb, px, py, pt, pr, n, p0, p1, m, ptx, pty, o0, o1),
            3 => janus_stokes_single_layer(nb, px, py, pt, pr, n, mu, p0, p1, m, ptx, pty, o0, o1),
            _ => janus_screened_laplace_layer(
                kind, nb, px, py, pt, pr, rho, n, p0, m, ptx, pty, o0, g1, g2,
            ),
        }
    });
    let m = m.clamp(0, 4) as usize;
    let written: Vec<f64> = [0, 4, 8]
        .iter()
        .flat_map(|&k| out[k..k + m].to_vec())
        .collect();
    let was: Vec<f64> = [0, 4, 8]
        .iter()
        .flat_map(|&k| before[k..k + m].to_vec())
        .collect();
    check(t, &c, status, &written, &was);
}

/// A diagonally dominant operator: `A = D + E`, `D` in [1, 2], every row of
/// `|E|` summing to at most 1/2, so `||A||_2 <= 5/2` and `||A^-1||_2 <= 2`.
struct Operator {
    n: usize,
    a: Vec<f64>,
    /// Write NaN instead of `A x` (a hostile operator).
    nan: bool,
    /// With `janus_gmres_checked`: the call (from 1) at which the callback
    /// returns a failure, if any, and the calls made so far.
    fail_at: Option<usize>,
    calls: std::cell::Cell<usize>,
}

/// Which GMRES entry a fuzz input calls.
#[derive(Clone, Copy, PartialEq)]
enum Matvec {
    /// `janus_gmres`, whose callback returns nothing.
    Void,
    /// `janus_gmres_checked`, whose callback returns a status.
    Checked,
}

/// The checked callback: `A x`, or the code 7 at the call `fail_at`.
unsafe extern "C" fn apply_checked(n: i64, x: *const f64, y: *mut f64, user: *mut c_void) -> i32 {
    let op = unsafe { &*(user as *const Operator) };
    op.calls.set(op.calls.get() + 1);
    if op.fail_at == Some(op.calls.get()) {
        return 7;
    }
    unsafe { apply(n, x, y, user) };
    0
}

unsafe extern "C" fn apply(n: i64, x: *const f64, y: *mut f64, user: *mut c_void) {
    let op = unsafe { &*(user as *const Operator) };
    let n = n as usize;
    let (x, y) = unsafe {
        (
            std::slice::from_raw_parts(x, n),
            std::slice::from_raw_parts_mut(y, n),
        )
    };
    for (i, yi) in y.iter_mut().enumerate() {
        *yi = match op.nan {
            true => f64::NAN,
            false => (0..n).map(|j| op.a[i * op.n + j] * x[j]).sum(),
        };
    }
}

/// The true relative residual `||b - A x|| / ||b||` of `x`, computed after
/// scaling `b` and `x` by the same power of two (exact), so that neither
/// tiny nor huge vectors under- or overflow; infinity for `b = 0` unless `x
/// = 0`.
fn true_residual(op: &Operator, b: &[f64], x: &[f64]) -> f64 {
    let top = b.iter().chain(x).fold(0.0f64, |m, v| m.max(v.abs()));
    if top == 0.0 {
        return 0.0;
    }
    let scale = 2f64.powi(-(top.log2().ceil() as i32));
    let (sb, sx): (Vec<f64>, Vec<f64>) =
        b.iter().zip(x).map(|(b, x)| (b * scale, x * scale)).unzip();
    let mut ax = vec![0.0; op.n];
    unsafe {
        apply(
            op.n as i64,
            sx.as_ptr(),
            ax.as_mut_ptr(),
            op as *const _ as *mut c_void,
        );
    }
    let norm = |v: &mut dyn Iterator<Item = f64>| v.map(|e| e * e).sum::<f64>().sqrt();
    let r = norm(&mut sb.iter().zip(&ax).map(|(b, a)| b - a));
    r / norm(&mut sb.iter().copied())
}

/// `janus_gmres` (or `janus_gmres_checked`, whose callback may fail at a
/// drawn call) on a drawn right-hand side, start, parameters and workspace;
/// an OK `x` must meet the tolerance, a failed callback must stop GMRES at
/// once with `x` unchanged.
fn gmres_solve(d: &mut Draw, t: &mut Tally, entry: Matvec) {
    let n = 1 + d.below(UNKNOWNS);
    let mut a = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            a[i * n + j] = match i == j {
                true => d.uniform(1.0, 2.0),
                false => d.uniform(-0.5, 0.5) / n as f64,
            };
        }
    }
    let op = Operator {
        n,
        a,
        nan: d.hostile("matvec"),
        fail_at: match entry == Matvec::Checked && d.chance(0.3) {
            true => Some(1 + d.below(8)),
            false => None,
        },
        calls: std::cell::Cell::new(0),
    };
    let scale = d.real("b scale", 1.0);
    let b: Vec<f64> = (0..n).map(|_| d.uniform(-1.0, 1.0) * scale).collect();
    let b = d.reals_sparse("b", &b);
    let x0: Vec<f64> = (0..n)
        .map(|_| match d.chance(0.3) {
            true => d.uniform(-1.0, 1.0),
            false => 0.0,
        })
        .collect();
    let x0 = d.reals_sparse("x", &x0);
    let mut x = x0.clone();
    let mut p: janus_gmres_params = unsafe { std::mem::zeroed() };
    p.struct_size = size_of::<janus_gmres_params>();
    unsafe { janus_gmres_params_default(&mut p) };
    p.struct_size = d.struct_size("params.struct_size", size_of::<janus_gmres_params>(), &[16]);
    p.tol = d.real_of("params.tol", &[1e-13, 1e-10, 1e-6]);
    p.restart = d.int("params.restart", &[1, 5, 40], &HOSTILE_COUNTS);
    // A cost parameter: at most 1000 iterations of at most 16 unknowns.
    p.max_iters = d.int("params.max_iters", &[100, 1000], &[0, 1, -1, i64::MIN]);
    let k = (p.restart.clamp(1, n as i64)) as usize;
    let needed = (k + 1) * n
        + (k + 1) * k
        + 2 * k
        + (k + 1)
        + match entry {
            // the checked entry solves on a copy of x at the end of work
            Matvec::Checked => n,
            Matvec::Void => 0,
        };
    let work_len = d.int(
        "work_len",
        &[needed as i64, needed as i64 + 8],
        &[0, -1, i64::MIN, needed as i64 - 1],
    );
    let mut work = vec![0.0; needed + 8];
    let mut info: janus_gmres_info = unsafe { std::mem::zeroed() };
    info.struct_size = size_of::<janus_gmres_info>();
    unsafe { janus_gmres_info_default(&mut info) };
    info.struct_size = d.struct_size("info.struct_size", size_of::<janus_gmres_info>(), &[16]);
    let null_matvec = d.hostile("matvec pointer");
    let user = &op as *const Operator as *mut c_void;
    let pb = d.pointer("b", b.as_ptr() as *mut f64) as *const f64;
    let px = d.pointer("x", x.as_mut_ptr());
    let pp = d.pointer("params", &mut p as *mut janus_gmres_params) as *const janus_gmres_params;
    let pw = d.pointer("work", work.as_mut_ptr());
    let pi = match d.chance(0.3) {
        true => null_mut(),
        false => &mut info as *mut janus_gmres_info,
    };
    let input = format!(
        "n {n}, b {b:?}, x0 {x0:?}, tol {:e}, restart {}, max_iters {}, work_len {work_len} (needs {needed}), nan matvec {}, failing call {:?}",
        p.tol, p.restart, p.max_iters, op.nan, op.fail_at
    );
    let (name, status) = match entry {
        Matvec::Void => {
            let matvec: janus_matvec_fn = (!null_matvec).then_some(apply);
            let c = call(d, "janus_gmres", input);
            let s = t.call(&c, || unsafe {
                janus_gmres(n as i64, matvec, user, pb, px, pp, pw, work_len, pi)
            });
            (c, s)
        }
        Matvec::Checked => {
            let matvec: janus_matvec_status_fn = (!null_matvec).then_some(apply_checked);
            let c = call(d, "janus_gmres_checked", input);
            let s = t.call(&c, || unsafe {
                janus_gmres_checked(n as i64, matvec, user, pb, px, pp, pw, work_len, pi)
            });
            (c, s)
        }
    };
    let c = name;
    // A failed callback stops GMRES at that call, and only then is the
    // status CALLBACK_FAILED.
    let failed = op.fail_at.is_some_and(|k| op.calls.get() >= k);
    if failed != (status == janus_status::CallbackFailed)
        || (failed && op.calls.get() != op.fail_at.unwrap())
    {
        t.flag(&c, Violation::WrongResult);
    }
    let mut outputs = x.clone();
    outputs.push(info.residual);
    let mut before = x0.clone();
    before.push(0.0);
    match status {
        // On NO_CONVERGENCE `x` is the last iterate, and info is written.
        janus_status::NoConvergence => {}
        _ => check(t, &c, status, &outputs, &before),
    }
    // The tolerance is met by the returned x, up to rounding in both
    // residual evaluations: each is within gamma_{n+1} (||b|| + ||A|| ||x||)
    // <= 11 (n + 1) eps ||b|| of the exact one (||A|| <= 5/2, ||x|| <=
    // 2 (1 + tol) ||b||).
    let slack = 2.0 * 11.0 * (n + 1) as f64 * f64::EPSILON;
    if status == janus_status::Ok && finite(&x) && true_residual(&op, &b, &x) > p.tol + slack {
        t.flag(&c, Violation::WrongResult);
    }
}

/// `janus_gmres_workspace_size` on drawn counts: OK only with the closed
/// form's value.
fn gmres_size(d: &mut Draw, t: &mut Tally) {
    let big = [1 << 20, 1 << 31, 1 << 40, 1 << 61, i64::MAX];
    let n = d.int(
        "n",
        &[1, 5, 16, 1000],
        &[&HOSTILE_COUNTS[..], &big].concat(),
    );
    let restart = d.int(
        "restart",
        &[1, 5, 40],
        &[&HOSTILE_COUNTS[..], &big].concat(),
    );
    let mut len = i64::MIN;
    let p = d.pointer("len", &mut len as *mut i64);
    let c = call(
        d,
        "janus_gmres_workspace_size",
        format!("n {n}, restart {restart}"),
    );
    let status = t.call(&c, || unsafe { janus_gmres_workspace_size(n, restart, p) });
    let want = (n >= 1 && restart >= 1).then(|| {
        let (n, k) = (n as i128, restart.min(n) as i128);
        (k + 1) * n + (k + 1) * k + 2 * k + (k + 1)
    });
    let fits = want.is_some_and(|w| w <= i64::MAX as i128);
    match status {
        janus_status::Ok if !fits || want != Some(len as i128) => {
            t.flag(&c, Violation::WrongResult)
        }
        janus_status::Ok => {}
        _ if len != i64::MIN => t.flag(&c, Violation::ChangedOnError),
        _ => {}
    }
}

/// `janus_adams_bashforth2` on drawn values and steps.
fn adams_bashforth(d: &mut Draw, t: &mut Tally) {
    let n = d.int("n", &[1, 4, 16], &NON_POSITIVE_COUNTS);
    let draw = |d: &mut Draw, name| {
        let v: Vec<f64> = (0..UNKNOWNS).map(|_| d.uniform(-1.0, 1.0)).collect();
        d.reals_sparse(name, &v)
    };
    let (y0, f, fp) = (draw(d, "y"), draw(d, "f"), draw(d, "f_prev"));
    let dt_prev = d.real_in("dt_prev", 0.001, 0.05);
    let dt = d.real_in("dt", 0.001, 0.05);
    let mut y = y0.clone();
    let py = d.pointer("y", y.as_mut_ptr());
    let pf = d.pointer("f", f.as_ptr() as *mut f64) as *const f64;
    let pfp = match d.chance(0.3) {
        true => std::ptr::null(),
        false => fp.as_ptr(),
    };
    let input = format!(
        "n {n}, y {y0:?}, f {f:?}, f_prev {:?}, dt_prev {dt_prev:e}, dt {dt:e}",
        (!pfp.is_null()).then_some(&fp)
    );
    let c = call(d, "janus_adams_bashforth2", input);
    let status = t.call(&c, || unsafe {
        janus_adams_bashforth2(n, py, pf, pfp, dt_prev, dt)
    });
    let m = n.clamp(0, UNKNOWNS as i64) as usize;
    check(t, &c, status, &y[..m], &y0[..m]);
}

/// Each `*_default` (on a struct, or NULL), a status message, and the last
/// error into a drawn buffer. ABI 2: `*_default` reads the caller's
/// `struct_size`; a valid one (the struct's size or an older prefix's) gets
/// exactly that prefix of the defaults written, every other byte kept; any
/// other size is BAD_STRUCT_SIZE with nothing written.
fn defaults_and_messages(d: &mut Draw, t: &mut Tally) {
    macro_rules! default_of {
        ($t:ty, $f:ident, $prefixes:expr) => {{
            const SIZE: usize = size_of::<$t>();
            // The defaults, from a struct of this library's size.
            let mut full = [0u8; SIZE];
            full[..8].copy_from_slice(&SIZE.to_ne_bytes());
            let status = unsafe { $f(full.as_mut_ptr().cast::<$t>()) };
            assert_eq!(status, janus_status::Ok);
            // The caller's struct: a pattern, then its drawn size.
            let size = d.struct_size(concat!(stringify!($t), ".struct_size"), SIZE, $prefixes);
            let mut v = [0xa5u8; SIZE];
            v[..8].copy_from_slice(&size.to_ne_bytes());
            let before = v;
            let p = d.pointer(stringify!($f), v.as_mut_ptr().cast::<$t>());
            let c = call(
                d,
                stringify!($f),
                format!("struct_size {size}, NULL: {}", p.is_null()),
            );
            let status = t.call(&c, || unsafe { $f(p) });
            let valid = size == SIZE || $prefixes.contains(&size);
            let wrong = match (p.is_null(), valid) {
                (true, _) => status != janus_status::NullPointer || v != before,
                (false, false) => status != janus_status::BadStructSize || v != before,
                (false, true) => {
                    status != janus_status::Ok
                        || v[..8] != before[..8]
                        || v[8..size] != full[8..size]
                        || v[size..] != before[size..]
                }
            };
            if wrong {
                t.flag(&c, Violation::WrongResult);
            }
        }};
    }
    match d.below(7) {
        0 => default_of!(janus_params, janus_params_default, &PARAMS_PREFIXES),
        1 => default_of!(janus_options, janus_options_default, &OPTIONS_PREFIXES),
        2 => default_of!(
            janus_gmres_params,
            janus_gmres_params_default,
            &[offset_of!(janus_gmres_params, restart)]
        ),
        3 => default_of!(janus_gmres_info, janus_gmres_info_default, &[16]),
        4 => default_of!(
            janus_step_report,
            janus_step_report_default,
            &[offset_of!(janus_step_report, seconds_hydrophobic)]
        ),
        5 => default_of!(
            janus_diagnostics,
            janus_diagnostics_default,
            &[offset_of!(janus_diagnostics, closest_gap)]
        ),
        _ => {
            let status = d.pick(&[0, 3, 13, 14, -1, i32::MIN, i32::MAX]);
            let text = unsafe { CStr::from_ptr(janus_status_message(status)) };
            let len = d.pick(&[0usize, 1, 5, 300]);
            let mut buf = vec![1 as core::ffi::c_char; len.max(1)];
            let p = match len {
                0 => null_mut(),
                _ => buf.as_mut_ptr(),
            };
            let full = unsafe { janus_last_error_message(p, len) };
            let c = call(
                d,
                "janus_last_error_message",
                format!("status {status}, len {len}"),
            );
            t.count("janus_status_message");
            t.count("janus_last_error_message");
            let cut = len > 0
                && unsafe { CStr::from_ptr(buf.as_ptr()) }.to_bytes().len() != full.min(len - 1);
            if text.to_bytes().is_empty() || cut {
                t.flag(&c, Violation::WrongResult);
            }
            for entry in [
                "janus_simulation_free",
                "janus_version",
                "janus_abi_version",
            ] {
                t.count(entry);
            }
            unsafe { janus_simulation_free(null_mut()) };
            let version = unsafe { CStr::from_ptr(janus_version()) };
            if version.to_bytes().is_empty() || janus_abi_version() != JANUS_ABI_VERSION {
                t.flag(&c, Violation::WrongResult);
            }
        }
    }
}
