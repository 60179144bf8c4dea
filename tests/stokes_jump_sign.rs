//! The paper's eq. vel_BLM_rep on one disk, discretised directly (Nyström,
//! trapezoid rule) with either jump term, `+1/2 eta` or the printed
//! `-1/2 eta`. With `+1/2` the system reproduces the single-disk laws; with
//! `-1/2` it is singular: the normal density `eta = nu` (with `v = 0`,
//! `omega = 0`) solves the homogeneous system, because `-1/2 + D` is the
//! interior limit of the double layer, which annihilates `nu`, and `nu` has
//! no force or torque moment.
//!
//! On a circle of radius `c` the kernel of the paper's double layer is smooth:
//! `(x - y) . nu_y = -|x - y|^2 / (2c)` for `x, y` on the circle, so
//! `D[eta](x) = -(1/(2 pi c)) int rhat rhat^T eta ds_y`, `rhat = (x - y)/|x - y|`,
//! with the unit tangent as `rhat` at `y = x`; the trapezoid rule is spectrally
//! accurate. Unknowns: `eta` at the nodes, `v`, `omega`; equations: eq.
//! vel_BLM_rep at the nodes and the moment conditions eq. vel_BLM_rep2.

use janus::stokes::complex::Complex;
use janus::stokes::singularity::{rotlet, stokeslet};
use std::f64::consts::PI;

const C: f64 = 1.25;

/// Gaussian elimination with partial pivoting; `None` for a numerically
/// singular matrix.
fn dense_solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    let scale = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    for col in 0..n {
        let p = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[p][col].abs() < 1e-12 * scale {
            return None;
        }
        a.swap(col, p);
        b.swap(col, p);
        let (top, rest) = a.split_at_mut(col + 1);
        let pivot = &top[col];
        for (r, row) in rest.iter_mut().enumerate() {
            let f = row[col] / pivot[col];
            for (x, p) in row[col..].iter_mut().zip(&pivot[col..]) {
                *x -= f * p;
            }
            b[col + 1 + r] -= f * b[col];
        }
    }
    for col in (0..n).rev() {
        let s: f64 = (col + 1..n).map(|k| a[col][k] * b[k]).sum();
        b[col] = (b[col] - s) / a[col][col];
    }
    Some(b)
}

const N: usize = 32;

/// A background flow.
type Flow<'a> = &'a dyn Fn(Complex) -> Complex;

/// Matrix and right-hand side of eq. vel_BLM_rep–vel_BLM_rep2 for a disk at
/// the origin under force `f`, torque `t` and background `u_inf`, with jump
/// term `jump * eta`. Unknowns `[eta_x(x_0), eta_y(x_0), .., v_x, v_y, omega]`.
fn paper_system(jump: f64, f: Complex, t: f64, u_inf: Flow) -> (Vec<Vec<f64>>, Vec<f64>) {
    let n = N;
    let dim = 2 * n + 3;
    let (mut a, mut b) = (vec![vec![0.0; dim]; dim], vec![0.0; dim]);
    let x: Vec<Complex> = (0..n).map(node).collect();
    let w = 2.0 * PI * C / n as f64;
    for k in 0..n {
        let (rx, ry) = (2 * k, 2 * k + 1);
        // v + omega x^perp
        a[rx][2 * n] = 1.0;
        a[ry][2 * n + 1] = 1.0;
        a[rx][2 * n + 2] = -x[k].im;
        a[ry][2 * n + 2] = x[k].re;
        // - jump eta - D eta
        a[rx][2 * k] -= jump;
        a[ry][2 * k + 1] -= jump;
        for l in 0..n {
            let r = if l == k {
                Complex::I * x[k].scale(1.0 / C)
            } else {
                x[k] - x[l]
            };
            let r = r.scale(1.0 / r.abs());
            let kern = -w / (2.0 * PI * C);
            a[rx][2 * l] -= kern * r.re * r.re;
            a[rx][2 * l + 1] -= kern * r.re * r.im;
            a[ry][2 * l] -= kern * r.im * r.re;
            a[ry][2 * l + 1] -= kern * r.im * r.im;
        }
        let rhs = u_inf(x[k]) + stokeslet(f, 1.0, x[k]) + rotlet(t, 1.0, x[k]);
        b[rx] = rhs.re;
        b[ry] = rhs.im;
        // moments: int eta = F, int x^perp . eta = T
        a[2 * n][2 * k] = w;
        a[2 * n + 1][2 * k + 1] = w;
        a[2 * n + 2][2 * k] = -x[k].im * w;
        a[2 * n + 2][2 * k + 1] = x[k].re * w;
    }
    b[2 * n] = f.re;
    b[2 * n + 1] = f.im;
    b[2 * n + 2] = t;
    (a, b)
}

/// Node `k` of the disk.
fn node(k: usize) -> Complex {
    Complex::expi(2.0 * PI * k as f64 / N as f64).scale(C)
}

#[test]
fn plus_half_gives_the_single_disk_laws() {
    let gdot = 0.4;
    let shear = |z: Complex| Complex::new(gdot * z.im, 0.0);
    let rest = |_: Complex| Complex::ZERO;
    let f = Complex::new(0.7, -0.2);
    let (t, s) = (0.3, (0.5 - C.ln()) / (4.0 * PI));
    let cases: [(Complex, f64, Flow, [f64; 3]); 3] = [
        (f, 0.0, &rest, [f.re * s, f.im * s, 0.0]),
        (Complex::ZERO, t, &rest, [0.0, 0.0, t / (4.0 * PI * C * C)]),
        (Complex::ZERO, 0.0, &shear, [0.0, 0.0, -gdot / 2.0]),
    ];
    for (f, t, u, want) in cases {
        let (a, b) = paper_system(0.5, f, t, u);
        let x = dense_solve(a, b).expect("+1/2: nonsingular");
        let got = &x[2 * N..];
        for q in 0..3 {
            assert!((got[q] - want[q]).abs() < 1e-12, "{got:?} vs {want:?}");
        }
    }
}

#[test]
fn minus_half_as_printed_is_singular() {
    // z = (eta = nu, v = 0, omega = 0)
    let mut z = vec![0.0; 2 * N + 3];
    for k in 0..N {
        let nu = node(k).scale(1.0 / C);
        z[2 * k] = nu.re;
        z[2 * k + 1] = nu.im;
    }
    let image = |jump: f64| {
        let (a, _) = paper_system(jump, Complex::ZERO, 0.0, &|_| Complex::ZERO);
        a.iter()
            .map(|row| row.iter().zip(&z).map(|(p, q)| p * q).sum::<f64>().abs())
            .fold(0.0f64, f64::max)
    };
    let (minus, plus) = (image(-0.5), image(0.5));
    println!("max |A z|: -1/2 {minus:.1e}, +1/2 {plus:.1e}");
    assert!(minus < 1e-14, "-1/2: {minus:e}");
    assert!(plus > 0.5, "+1/2: {plus:e}");
    let (a, b) = paper_system(-0.5, Complex::new(1.0, 0.0), 0.0, &|_| Complex::ZERO);
    assert!(dense_solve(a, b).is_none());
}
