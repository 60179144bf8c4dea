//! Every layer potential of the C ABI on circles centred 1e2 to 1e6 nm from
//! the origin equals its value at the origin to the round-off of the
//! coordinates, at the circles' nodes and off them; beyond `|v| <= 1e6` it is
//! INVALID_PARAMETER with the range in the detail (the bound:
//! `tests/far_from_origin/harness.rs`).

#[path = "../../tests/far_from_origin/harness.rs"]
mod harness;

use harness::{check, density, Scene, N};
use janus::*;

/// The detail of a failure, or the outputs of an OK call.
fn outcome(s: janus_status, out: Vec<f64>) -> Result<Vec<f64>, String> {
    if s == janus_status::Ok {
        return Ok(out);
    }
    let mut buf = [0 as std::ffi::c_char; 256];
    unsafe { janus::status::janus_last_error_message(buf.as_mut_ptr(), buf.len()) };
    let detail = unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) };
    assert_eq!(s, janus_status::InvalidParameter, "{detail:?}");
    Err(detail.to_string_lossy().into_owned())
}

fn screened_laplace(layer: janus_layer) -> impl Fn(&Scene) -> Result<Vec<f64>, String> {
    move |s: &Scene| {
        let m = s.tx.len();
        let (mut u, mut gx, mut gy) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        let sigma = density(0.0);
        let status = unsafe {
            janus_screened_laplace_layer(
                layer as i64,
                2,
                s.x.as_ptr(),
                s.y.as_ptr(),
                s.theta.as_ptr(),
                s.radius.as_ptr(),
                2.0,
                N as i64,
                sigma.as_ptr(),
                m as i64,
                s.tx.as_ptr(),
                s.ty.as_ptr(),
                u.as_mut_ptr(),
                gx.as_mut_ptr(),
                gy.as_mut_ptr(),
            )
        };
        outcome(status, [u, gx, gy].concat())
    }
}

fn stokes(single: bool) -> impl Fn(&Scene) -> Result<Vec<f64>, String> {
    move |s: &Scene| {
        let m = s.tx.len();
        let (mut ux, mut uy) = (vec![0.0; m], vec![0.0; m]);
        let (ex, ey) = (density(0.0), density(1.3));
        let status = unsafe {
            match single {
                true => janus_stokes_single_layer(
                    2,
                    s.x.as_ptr(),
                    s.y.as_ptr(),
                    s.theta.as_ptr(),
                    s.radius.as_ptr(),
                    N as i64,
                    0.7,
                    ex.as_ptr(),
                    ey.as_ptr(),
                    m as i64,
                    s.tx.as_ptr(),
                    s.ty.as_ptr(),
                    ux.as_mut_ptr(),
                    uy.as_mut_ptr(),
                ),
                false => janus_stokes_double_layer(
                    2,
                    s.x.as_ptr(),
                    s.y.as_ptr(),
                    s.theta.as_ptr(),
                    s.radius.as_ptr(),
                    N as i64,
                    ex.as_ptr(),
                    ey.as_ptr(),
                    m as i64,
                    s.tx.as_ptr(),
                    s.ty.as_ptr(),
                    ux.as_mut_ptr(),
                    uy.as_mut_ptr(),
                ),
            }
        };
        outcome(status, [ux, uy].concat())
    }
}

#[test]
fn janus_screened_laplace_layer_single_far_from_the_origin() {
    check(
        "janus_screened_laplace_layer (S)",
        &screened_laplace(janus_layer::Single),
    );
}

#[test]
fn janus_screened_laplace_layer_double_far_from_the_origin() {
    check(
        "janus_screened_laplace_layer (D)",
        &screened_laplace(janus_layer::Double),
    );
}

#[test]
fn janus_stokes_double_layer_far_from_the_origin() {
    check("janus_stokes_double_layer", &stokes(false));
}

#[test]
fn janus_stokes_single_layer_far_from_the_origin() {
    check("janus_stokes_single_layer", &stokes(true));
}
