//! Every layer potential of the Rust API on circles centred 1e2 to 1e6 nm from
//! the origin equals its value at the origin to the round-off of the
//! coordinates, at the circles' nodes and off them; beyond `|v| <= 1e6` it is
//! refused (the bound: `far_from_origin/harness.rs`).

#[path = "far_from_origin/harness.rs"]
mod harness;

use harness::{check, density, Scene, N};
use janus::geometry::Disks;
use janus::stokes::layer::{double_layer, single_layer};
use janus::yukawa::potential::{layer_potential, Layer};

fn disks(s: &Scene) -> Disks<'_> {
    Disks {
        x: &s.x,
        y: &s.y,
        theta: &s.theta,
        radius: &s.radius,
    }
}

fn screened_laplace(layer: Layer) -> impl Fn(&Scene) -> Result<Vec<f64>, String> {
    move |s: &Scene| {
        let m = s.tx.len();
        let (mut u, mut gx, mut gy) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        let grad = Some((&mut gx[..], &mut gy[..]));
        layer_potential(
            layer,
            &disks(s),
            2.0,
            N,
            &density(0.0),
            &s.tx,
            &s.ty,
            &mut u,
            grad,
        )
        .map_err(|e| e.to_string())?;
        Ok([u, gx, gy].concat())
    }
}

fn stokes(single: bool) -> impl Fn(&Scene) -> Result<Vec<f64>, String> {
    move |s: &Scene| {
        let m = s.tx.len();
        let (mut ux, mut uy) = (vec![0.0; m], vec![0.0; m]);
        let (ex, ey) = (density(0.0), density(1.3));
        let d = disks(s);
        match single {
            true => single_layer(&d, N, 0.7, &ex, &ey, &s.tx, &s.ty, &mut ux, &mut uy),
            false => double_layer(&d, N, &ex, &ey, &s.tx, &s.ty, &mut ux, &mut uy),
        }
        .map_err(|e| e.to_string())?;
        Ok([ux, uy].concat())
    }
}

#[test]
fn the_screened_laplace_single_layer_far_from_the_origin() {
    check("S (screened Laplace)", &screened_laplace(Layer::Single));
}

#[test]
fn the_screened_laplace_double_layer_far_from_the_origin() {
    check("D (screened Laplace)", &screened_laplace(Layer::Double));
}

#[test]
fn the_stokes_double_layer_far_from_the_origin() {
    check("Stokes double layer", &stokes(false));
}

#[test]
fn the_stokes_single_layer_far_from_the_origin() {
    check("Stokes single layer", &stokes(true));
}
