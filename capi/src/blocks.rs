//! The kernel's building blocks on their own: layer potentials, GMRES with a
//! caller's operator and workspace, one Adams–Bashforth step. They run on
//! the calling thread (the layer potentials spread over rayon's global pool).

use core::ffi::c_void;

use kernel::geometry::Disks;
use kernel::solve::{gmres, gmres_scratch, FnOp, GmresParams};
use kernel::timestep::adams_bashforth2;
use kernel::yukawa::potential::{layer_potential, Layer};
use kernel::Error;

use crate::boundary::{count, guard, input, output, positive_count, store};
use crate::status::{fail, fail_with, janus_status};
use crate::structs::{self, janus_gmres_info, janus_gmres_params};

/// The kind of layer potential, for the `layer` argument of
/// `janus_screened_laplace_layer`.
#[repr(i64)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum janus_layer {
    /// The single layer `S`.
    Single = 0,
    /// The double layer `D`.
    Double = 1,
}

/// A caller's linear operator: writes `y = A x` for vectors of length `n`.
/// `user` is passed through untouched. Must not unwind or `longjmp` out.
pub type janus_matvec_fn =
    Option<unsafe extern "C" fn(n: i64, x: *const f64, y: *mut f64, user: *mut c_void)>;

/// A caller's linear operator that can fail: writes `y = A x` for vectors of
/// length `n` and returns 0, or returns any other value to report a failure
/// (then `y` is ignored and GMRES stops at once: `janus_gmres_checked`).
/// `user` is passed through untouched. Must not unwind or `longjmp` out.
pub type janus_matvec_status_fn =
    Option<unsafe extern "C" fn(n: i64, x: *const f64, y: *mut f64, user: *mut c_void) -> i32>;

/// The disks of `nb` separate arrays.
///
/// # Safety
/// Each pointer must be NULL or readable for `nb` doubles.
unsafe fn disks<'a>(
    nb: i64,
    x: *const f64,
    y: *const f64,
    theta: *const f64,
    radius: *const f64,
) -> Result<Disks<'a>, janus_status> {
    let nb = positive_count(nb, "nb")?;
    // SAFETY: the caller's contract, forwarded.
    unsafe {
        Ok(Disks {
            x: input(x, nb, "x")?,
            y: input(y, nb, "y")?,
            theta: input(theta, nb, "theta")?,
            radius: input(radius, nb, "radius")?,
        })
    }
}

/// `nb * n`, the length of a density on `nb` disks with `n` nodes each.
fn nodes(nb: i64, n: i64) -> Result<usize, janus_status> {
    let (nb, n) = (positive_count(nb, "nb")?, count(n, "n")?);
    nb.checked_mul(n).ok_or_else(|| {
        fail(
            janus_status::InvalidParameter,
            format_args!("nb * n overflows"),
        )
    })
}

/// The screened-Laplace layer potential of a density on `nb` circles at `m`
/// targets:
///
/// `S[sigma](x) = sum_j int G(x - y) sigma_j(y) ds_y` (eq. SLP),
/// `D[sigma](x) = sum_j int dG(x - y)/dnu_y sigma_j(y) ds_y` (eq. SL_BIE),
/// `G(x) = K_0(|x| / rho) / (2 pi)`,
///
/// each `sigma_j` the trigonometric interpolant of its values at the `n`
/// nodes of disk `j` (node `k` at angle `theta_j + 2 pi k / n`). Disks: `nb`
/// separate arrays `x, y, theta, radius` (nm, radians). `density` holds
/// `n * nb` values, node `k` of disk `j` at index `j n + k`. Targets `(tx[k],
/// ty[k])` on or outside the circles (on circle `j`: the exterior limit, for
/// `D` `sigma/2 + PV D[sigma]`); values go to `out[k]`, and the gradient to
/// `grad_x[k], grad_y[k]` unless both are NULL. `layer` is a `janus_layer`.
/// `nu` is the outward unit normal of each circle. On-circle rule (every
/// layer-potential entry): a target `t` counts as on circle `j` (centre `a`,
/// radius `c`) when `| |t - a| - c | <= 16 eps max(|a_x|, |a_y|, |t_x|,
/// |t_y|, c)`, `eps = DBL_EPSILON`: the rounding of the coordinates, however
/// far from the origin (a node computed as `a + c (cos t, sin t)` is within
/// `4.6 eps` of that magnitude); closer to the centre than that it is
/// inside.
///
/// Ranges as for `janus_simulation_create`: coordinates (disks and targets)
/// and angles within `|v| <= 1e6`, radii in [1e-3, 1e3] nm, `rho / c` in
/// [1e-4, 1e6] for every radius `c` (below, the Bessel ratio recurrence runs
/// about `2 c / rho` steps: unbounded time).
///
/// Errors: NULL_POINTER, NO_PARTICLES, BAD_POINT_COUNT, NON_FINITE (an input,
/// or a result that is not finite: never returned with success),
/// NON_POSITIVE (`rho`, radii), OVERLAP, INVALID_PARAMETER (a value out of
/// range, a target inside a disk, an unknown `layer`). Allocates
/// temporarily, fallibly (OUT_OF_MEMORY).
///
/// # Safety
/// Arrays must be NULL or valid for their stated lengths; outputs must not
/// overlap inputs.
#[no_mangle]
pub unsafe extern "C" fn janus_screened_laplace_layer(
    layer: i64,
    nb: i64,
    x: *const f64,
    y: *const f64,
    theta: *const f64,
    radius: *const f64,
    rho: f64,
    n: i64,
    density: *const f64,
    m: i64,
    tx: *const f64,
    ty: *const f64,
    out: *mut f64,
    grad_x: *mut f64,
    grad_y: *mut f64,
) -> janus_status {
    guard(|| {
        let layer = match layer {
            0 => Layer::Single,
            1 => Layer::Double,
            _ => {
                return Err(fail(
                    janus_status::InvalidParameter,
                    format_args!("layer = {layer} is not a janus_layer value"),
                ))
            }
        };
        // SAFETY: the caller's contract, forwarded.
        unsafe {
            let d = disks(nb, x, y, theta, radius)?;
            let density = input(density, nodes(nb, n)?, "density")?;
            let m = count(m, "m")?;
            let (tx, ty, out) = (
                input(tx, m, "tx")?,
                input(ty, m, "ty")?,
                output(out, m, "out")?,
            );
            let grad = match (grad_x.is_null(), grad_y.is_null()) {
                (true, true) => None,
                _ => Some((output(grad_x, m, "grad_x")?, output(grad_y, m, "grad_y")?)),
            };
            layer_potential(layer, &d, rho, n as usize, density, tx, ty, out, grad)
                .map_err(fail_with)
        }
    })
}

/// The Stokes double layer `D[eta](x) = (1/pi) int ((r . nu) / |r|^2)
/// (r r^T / |r|^2) eta(y) ds_y`, `r = x - y` (the paper's `DDD`, eq.
/// velocity), of a density `(eta_x, eta_y)` on `nb` circles at `m` targets,
/// into `(ux[k], uy[k])`. Disks and density layout as for
/// `janus_screened_laplace_layer` (each density component `n * nb` values).
/// `nu` is the outward unit normal. On a circle (the on-circle rule of
/// `janus_screened_laplace_layer`: to `16 eps` of the coordinates'
/// magnitude): the exterior limit `eta/2 + D[eta]`; inside a disk by more:
/// the interior field.
///
/// Errors: NULL_POINTER, NO_PARTICLES, BAD_POINT_COUNT, NON_FINITE (an input,
/// or a result that is not finite: never returned with success),
/// NON_POSITIVE, OVERLAP, LENGTH_MISMATCH, INVALID_PARAMETER (coordinates,
/// angles or radii outside the ranges of `janus_simulation_create`, targets
/// beyond `|t| <= 1e6` nm). Allocates temporarily, fallibly (OUT_OF_MEMORY).
///
/// # Safety
/// Arrays must be NULL or valid for their stated lengths; outputs must not
/// overlap inputs.
#[no_mangle]
pub unsafe extern "C" fn janus_stokes_double_layer(
    nb: i64,
    x: *const f64,
    y: *const f64,
    theta: *const f64,
    radius: *const f64,
    n: i64,
    eta_x: *const f64,
    eta_y: *const f64,
    m: i64,
    tx: *const f64,
    ty: *const f64,
    ux: *mut f64,
    uy: *mut f64,
) -> janus_status {
    guard(|| {
        // SAFETY: the caller's contract, forwarded.
        unsafe {
            let d = disks(nb, x, y, theta, radius)?;
            let len = nodes(nb, n)?;
            let (ex, ey) = (input(eta_x, len, "eta_x")?, input(eta_y, len, "eta_y")?);
            let m = count(m, "m")?;
            let (tx, ty) = (input(tx, m, "tx")?, input(ty, m, "ty")?);
            let (ux, uy) = (output(ux, m, "ux")?, output(uy, m, "uy")?);
            kernel::stokes::layer::double_layer(&d, n as usize, ex, ey, tx, ty, ux, uy)
                .map_err(fail_with)
        }
    })
}

/// The Stokes single layer `S[f](x) = (1/(4 pi mu)) int (-log|r| I + r r^T /
/// |r|^2) f(y) ds_y` of a density `(f_x, f_y)` (pN/nm) on `nb` circles at
/// `m` targets, into `(ux[k], uy[k])` (nm/ns), viscosity `mu` (pN ns/nm^2).
/// Layout as for `janus_stokes_double_layer`; continuous across the circles
/// (a target on a circle by the on-circle rule of
/// `janus_screened_laplace_layer` gets the exterior expansion's value).
///
/// Errors: those of `janus_stokes_double_layer`, and NON_FINITE,
/// NON_POSITIVE or INVALID_PARAMETER (outside [1e-6, 1e6]) for `mu`.
/// Allocates temporarily, fallibly (OUT_OF_MEMORY).
///
/// # Safety
/// Arrays must be NULL or valid for their stated lengths; outputs must not
/// overlap inputs.
#[no_mangle]
pub unsafe extern "C" fn janus_stokes_single_layer(
    nb: i64,
    x: *const f64,
    y: *const f64,
    theta: *const f64,
    radius: *const f64,
    n: i64,
    mu: f64,
    f_x: *const f64,
    f_y: *const f64,
    m: i64,
    tx: *const f64,
    ty: *const f64,
    ux: *mut f64,
    uy: *mut f64,
) -> janus_status {
    guard(|| {
        // SAFETY: the caller's contract, forwarded.
        unsafe {
            let d = disks(nb, x, y, theta, radius)?;
            let len = nodes(nb, n)?;
            let (fx, fy) = (input(f_x, len, "f_x")?, input(f_y, len, "f_y")?);
            let m = count(m, "m")?;
            let (tx, ty) = (input(tx, m, "tx")?, input(ty, m, "ty")?);
            let (ux, uy) = (output(ux, m, "ux")?, output(uy, m, "uy")?);
            kernel::stokes::layer::single_layer(&d, n as usize, mu, fx, fy, tx, ty, ux, uy)
                .map_err(fail_with)
        }
    })
}

/// The workspace `janus_gmres` needs, in doubles, for dimension `n` and
/// restart length `restart`: with `k = min(restart, n)`,
/// `(k + 1) n + (k + 1) k + 2 k + (k + 1)`. Written to `*len`.
///
/// Errors: NO_PARTICLES (`n <= 0`), INVALID_PARAMETER (`restart < 1`, or a
/// size beyond `int64_t`), NULL_POINTER.
///
/// # Safety
/// `len` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn janus_gmres_workspace_size(
    n: i64,
    restart: i64,
    len: *mut i64,
) -> janus_status {
    guard(|| {
        let n = positive_count(n, "n")?;
        let restart = positive_count(restart, "restart").map_err(|_| {
            fail(
                janus_status::InvalidParameter,
                format_args!("restart must be at least 1"),
            )
        })?;
        let needed = i64::try_from(gmres_scratch(n, restart)).map_err(|_| {
            fail(
                janus_status::InvalidParameter,
                format_args!("the GMRES workspace size overflows int64_t"),
            )
        })?;
        // SAFETY: the caller's contract.
        unsafe { store(len, needed, "len") }
    })
}

/// Solves `A x = b` by restarted GMRES(m) (modified Gram–Schmidt applied
/// twice, Givens rotations; convergence declared on the true residual
/// `||b - A x|| <= tol ||b||`, `tol` in (0, 1)). The iteration runs on the
/// problem scaled by a power of two, exactly: as given when the largest
/// `|b_i|` lies in [2^-200, 2^200), else scaled so that it lies in [1, 2);
/// so any finite right-hand side, subnormal to `DBL_MAX`, is solved without
/// overflow or underflow of a norm. An all-zero `b` gives `x = 0` at once. `matvec(n, v, w, user)` writes `w = A v`;
/// `b` and `x` hold `n` doubles, `x` the initial guess on entry and the
/// solution on exit; `work` holds `work_len` doubles, at least
/// `janus_gmres_workspace_size`. Allocates nothing. `info` may be NULL; else
/// its `struct_size` must be set (`sizeof(janus_gmres_info)`, or an older
/// header's), and its first `struct_size` bytes receive the iterations and
/// true relative residual, also on NO_CONVERGENCE (then `x` holds the last
/// iterate).
///
/// Errors: NULL_POINTER, BAD_STRUCT_SIZE, NO_PARTICLES (`n <= 0`),
/// BUFFER_TOO_SMALL, INVALID_PARAMETER (tolerance outside (0, 1), restart,
/// `max_iters < 0`, an initial guess beyond about `DBL_MAX` times the
/// largest `|b_i|`, which only a right-hand side below 2^-200 can meet),
/// NON_FINITE (the right-hand
/// side `b`, the initial guess `x`, `A x`, or a solution beyond `DBL_MAX`),
/// NO_CONVERGENCE. On an error `x` is as given, bit for bit, unless the
/// iteration had begun: NO_CONVERGENCE and a non-finite `A x` after the
/// first product leave the last finite iterate, a solution beyond
/// `DBL_MAX` the overflowed one.
///
/// # Safety
/// `b` must be readable and `x` writable for `n` doubles, `work` writable
/// for `work_len`, none overlapping; `matvec` must behave as documented.
#[no_mangle]
pub unsafe extern "C" fn janus_gmres(
    n: i64,
    matvec: janus_matvec_fn,
    user: *mut c_void,
    b: *const f64,
    x: *mut f64,
    params: *const janus_gmres_params,
    work: *mut f64,
    work_len: i64,
    info: *mut janus_gmres_info,
) -> janus_status {
    guard(|| {
        let Some(matvec) = matvec else {
            return Err(fail(
                janus_status::NullPointer,
                format_args!("matvec is NULL"),
            ));
        };
        let apply = |out: &mut [f64], v: &[f64]| {
            // SAFETY: the caller's contract: `matvec` reads and writes `n` doubles.
            unsafe { matvec(n, v.as_ptr(), out.as_mut_ptr(), user) }
        };
        let arrays = GmresArrays {
            n,
            b,
            x,
            params,
            work,
            work_len,
            info,
        };
        // SAFETY: the caller's contract, forwarded.
        unsafe { solve(arrays, false, apply) }
    })
}

/// `janus_gmres` with a matrix–vector callback that returns a status: the
/// same solve, but `matvec(n, v, w, user)` returns 0 after writing `w = A v`,
/// and any other value stops GMRES at that call with CALLBACK_FAILED, whose
/// detail (`janus_last_error_message`) gives the callback's code and the
/// number of the call (1 is the product of the initial residual); the
/// callback is not called again. `work` holds at least
/// `janus_gmres_workspace_size(n, restart) + n` doubles: the iteration runs
/// on a copy of `x` in the last `n` of them, so that `x` is unchanged on
/// every error (CALLBACK_FAILED, NON_FINITE `A x`, ...) except
/// NO_CONVERGENCE, which, as in `janus_gmres`, leaves the last iterate in
/// `x` and writes `info`. On other errors `info` is not written.
///
/// Errors: those of `janus_gmres` (BUFFER_TOO_SMALL for a `work` below the
/// size above), and CALLBACK_FAILED.
///
/// # Safety
/// As for `janus_gmres`.
#[no_mangle]
pub unsafe extern "C" fn janus_gmres_checked(
    n: i64,
    matvec: janus_matvec_status_fn,
    user: *mut c_void,
    b: *const f64,
    x: *mut f64,
    params: *const janus_gmres_params,
    work: *mut f64,
    work_len: i64,
    info: *mut janus_gmres_info,
) -> janus_status {
    guard(|| {
        let Some(matvec) = matvec else {
            return Err(fail(
                janus_status::NullPointer,
                format_args!("matvec is NULL"),
            ));
        };
        let (mut calls, mut failure) = (0u64, None);
        let apply = |out: &mut [f64], v: &[f64]| {
            calls += 1;
            // SAFETY: the caller's contract: `matvec` reads and writes `n` doubles.
            let code = unsafe { matvec(n, v.as_ptr(), out.as_mut_ptr(), user) };
            if code != 0 {
                failure = Some((code, calls));
                // A non-finite product stops the kernel's GMRES at once: the
                // callback is not called again.
                out.fill(f64::NAN);
            }
        };
        let arrays = GmresArrays {
            n,
            b,
            x,
            params,
            work,
            work_len,
            info,
        };
        // SAFETY: the caller's contract, forwarded.
        let result = unsafe { solve(arrays, true, apply) };
        match failure {
            Some((code, call)) => Err(fail(
                janus_status::CallbackFailed,
                format_args!(
                    "the matvec callback returned {code} at call {call}: GMRES stopped there, x unchanged"
                ),
            )),
            None => result,
        }
    })
}

/// The caller's arguments of a GMRES entry, unchecked.
struct GmresArrays {
    n: i64,
    b: *const f64,
    x: *mut f64,
    params: *const janus_gmres_params,
    work: *mut f64,
    work_len: i64,
    info: *mut janus_gmres_info,
}

/// The GMRES entries' solve with `apply` as `A`: checks the arguments, runs
/// the kernel's GMRES, writes `info` (on success and NO_CONVERGENCE). With
/// `keep_x`, `work` holds `n` more doubles, the iteration runs on a copy of
/// `x` there, and `x` receives the result only on success and
/// NO_CONVERGENCE.
///
/// # Safety
/// The contract of `janus_gmres` on `arrays`.
unsafe fn solve(
    arrays: GmresArrays,
    keep_x: bool,
    apply: impl FnMut(&mut [f64], &[f64]),
) -> Result<(), janus_status> {
    let dim = positive_count(arrays.n, "n")?;
    // SAFETY: the caller's contract, forwarded.
    unsafe {
        let p = structs::read(arrays.params, "params")?;
        if !arrays.info.is_null() {
            structs::check(arrays.info, "info")?;
        }
        let (b, x) = (input(arrays.b, dim, "b")?, output(arrays.x, dim, "x")?);
        let work = output(arrays.work, count(arrays.work_len, "work_len")?, "work")?;
        let params = GmresParams {
            tol: p.tol,
            restart: count(p.restart, "params.restart")?,
            max_iters: count(p.max_iters, "params.max_iters")?,
        };
        let mut op = FnOp { dim, f: apply };
        let result = match keep_x {
            false => gmres(&mut op, b, x, &params, work),
            true => {
                let needed = gmres_scratch(dim, params.restart).saturating_add(dim);
                if work.len() < needed {
                    return Err(fail(
                        janus_status::BufferTooSmall,
                        format_args!(
                            "work holds {} doubles; janus_gmres_checked needs {needed} (janus_gmres_workspace_size + n)",
                            work.len()
                        ),
                    ));
                }
                let (work, copy) = work[..needed].split_at_mut(needed - dim);
                copy.copy_from_slice(x);
                let result = gmres(&mut op, b, copy, &params, work);
                if matches!(result, Ok(_) | Err(Error::NoConvergence { .. })) {
                    x.copy_from_slice(copy);
                }
                result
            }
        };
        let (iterations, residual) = match result {
            Ok(i) => (i.iterations, i.residual),
            Err(Error::NoConvergence {
                iterations,
                residual,
            }) => (iterations, residual),
            Err(e) => return Err(fail_with(e)),
        };
        if !arrays.info.is_null() {
            let value = janus_gmres_info {
                struct_size: 0,
                iterations: iterations as i64,
                residual,
            };
            structs::write(arrays.info, value, "info")?;
        }
        result.map(|_| ()).map_err(fail_with)
    }
}

/// One Adams–Bashforth 2 step of `y' = f` in place on `n` values:
/// `y += dt ((1 + r/2) f - (r/2) f_prev)`, `r = dt / dt_prev` (variable-step
/// AB2, second order); with `f_prev` NULL, forward Euler `y += dt f` and
/// `dt_prev` is ignored.
///
/// Errors, with `y` untouched: NULL_POINTER (`y`, `f`), NO_PARTICLES
/// (`n <= 0`), NON_FINITE (an entry of `y`, `f` or `f_prev`, or an update
/// that is not finite: the rates times `dt` overflow), NON_FINITE or
/// NON_POSITIVE (`dt`, or `dt_prev` when `f_prev` is given),
/// INVALID_PARAMETER (`dt / dt_prev` above 1e6: the previous rates enter
/// with weight `r/2`, so their rounding would dominate the update).
///
/// # Safety
/// `y` must be writable and `f`, `f_prev` (unless NULL) readable for `n`
/// doubles, `y` overlapping neither.
#[no_mangle]
pub unsafe extern "C" fn janus_adams_bashforth2(
    n: i64,
    y: *mut f64,
    f: *const f64,
    f_prev: *const f64,
    dt_prev: f64,
    dt: f64,
) -> janus_status {
    guard(|| {
        let n = positive_count(n, "n")?;
        // SAFETY: the caller's contract, forwarded.
        unsafe {
            let (y, f) = (output(y, n, "y")?, input(f, n, "f")?);
            let previous = match f_prev.is_null() {
                true => None,
                false => Some((input(f_prev, n, "f_prev")?, dt_prev)),
            };
            adams_bashforth2(y, f, previous, dt).map_err(fail_with)
        }
    })
}
