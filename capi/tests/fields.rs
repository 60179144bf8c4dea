//! The gradient entries against central differences of the point values.
//!
//! Error of the central difference `(f(x+h) - f(x-h)) / 2h`: the truncation
//! `h^2/6 f'''(xi)`, `|xi - x| <= h`, plus the round-off `delta / h` of two
//! values each wrong by at most `delta`. We take `delta = 64 eps M` (`M` the
//! largest value: a value is a sum over 3 disks of `N` terms, each correct to
//! a few ulp of `M`), and `f'''` from the second difference of the exact
//! gradient at the spacing `H = 0.05` (correct to `O((H/d)^2)`, about 1e-3
//! at the distances `d >= 1.66` of the targets below from the particles'
//! centres, where every term of the fields is singular; we allow a factor
//! 2). With `h = 2e-5` both terms are about
//! 1e-9 of the gradient: the bound is
//! `2 h^2/6 |f'''| + 64 eps M / h`. A wrong formula is off by O(1).

mod common;

use common::*;
use janus::*;

const H: f64 = 2e-5;
const COARSE: f64 = 0.05;

/// Targets outside the particles, at gaps 0.4 to 1.5 from them.
const TARGETS: [[f64; 2]; 4] = [[1.5, 0.9], [1.5, -1.8], [-2.0, 2.5], [4.6, 2.4]];

/// `K` values at a point, and their gradients `[d/dx, d/dy]`.
type Values<'a, const K: usize> = dyn Fn(f64, f64) -> [f64; K] + 'a;
type Gradients<'a, const K: usize> = dyn Fn(f64, f64) -> [[f64; 2]; K] + 'a;

/// Checks `grad` against central differences of `value` at every target;
/// returns the worst ratio of error to bound.
fn check<const K: usize>(value: &Values<K>, grad: &Gradients<K>) -> f64 {
    let mut worst: f64 = 0.0;
    for [x, y] in TARGETS {
        let g = grad(x, y);
        for (axis, (dx, dy)) in [(1.0, 0.0), (0.0, 1.0)].into_iter().enumerate() {
            let (p, m) = (value(x + H * dx, y + H * dy), value(x - H * dx, y - H * dy));
            let (gp, gm) = (
                grad(x + COARSE * dx, y + COARSE * dy),
                grad(x - COARSE * dx, y - COARSE * dy),
            );
            let big = p.iter().chain(&m).fold(0.0f64, |a, v| a.max(v.abs()));
            for k in 0..K {
                let fd = (p[k] - m[k]) / (2.0 * H);
                let third = (gp[k][axis] - 2.0 * g[k][axis] + gm[k][axis]) / (COARSE * COARSE);
                let bound = 2.0 * H * H / 6.0 * third.abs() + 64.0 * f64::EPSILON * big / H;
                let err = (fd - g[k][axis]).abs();
                assert!(
                    err <= bound,
                    "({x}, {y}) value {k} axis {axis}: {fd:e} vs {:e}, bound {bound:e}",
                    g[k][axis]
                );
                worst = worst.max(err / bound);
            }
        }
    }
    worst
}

fn u_and_gradient(sim: *mut janus_simulation, x: f64, y: f64) -> (f64, [f64; 2]) {
    let (mut u, mut gx, mut gy) = (0.0, 0.0, 0.0);
    let s = unsafe {
        janus_simulation_order_parameter_gradient(sim, 1, &x, &y, &mut u, &mut gx, &mut gy)
    };
    assert_eq!(s, janus_status::Ok);
    let mut alone = 0.0;
    let s = unsafe { janus_simulation_order_parameter(sim, 1, &x, &y, &mut alone) };
    assert_eq!((s, alone.to_bits()), (janus_status::Ok, u.to_bits()));
    (u, [gx, gy])
}

/// Velocity and `[[du/dx, du/dy], [dv/dx, dv/dy]]`; the velocity equals
/// janus_simulation_fluid_velocity's bit for bit.
fn velocity_and_gradient(sim: *mut janus_simulation, x: f64, y: f64) -> ([f64; 2], [[f64; 2]; 2]) {
    let (mut u, mut g) = ([0.0; 2], [0.0; 4]);
    let s = unsafe {
        let [a, b, c, d] = &mut g;
        janus_simulation_fluid_velocity_gradient(sim, 1, &x, &y, &mut u[0], &mut u[1], a, b, c, d)
    };
    assert_eq!(s, janus_status::Ok);
    let mut alone = [0.0; 2];
    let s =
        unsafe { janus_simulation_fluid_velocity(sim, 1, &x, &y, &mut alone[0], &mut alone[1]) };
    assert_eq!(s, janus_status::Ok);
    assert_bits(&alone, &u);
    (u, [[g[0], g[1]], [g[2], g[3]]])
}

fn check_fields(sim: *mut janus_simulation, name: &str) {
    let u = check(&|x, y| [u_and_gradient(sim, x, y).0], &|x, y| {
        [u_and_gradient(sim, x, y).1]
    });
    let v = check(&|x, y| velocity_and_gradient(sim, x, y).0, &|x, y| {
        velocity_and_gradient(sim, x, y).1
    });
    println!("{name}: worst error / bound: grad u {u:.2e}, velocity gradient {v:.2e}");
}

/// The three-particle scene after a step, in shear and in Taylor–Green flow.
#[test]
fn gradients_match_central_differences() {
    let sim = create(&options(1, true));
    step(sim);
    check_fields(sim, "shear");
    unsafe { janus_simulation_free(sim) };
    let mut o = options(1, true);
    o.flow = janus_flow::TaylorGreen as i64;
    (o.taylor_green_amplitude, o.taylor_green_length) = (0.3, 2.0);
    let sim = create(&o);
    step(sim);
    check_fields(sim, "Taylor-Green");
    unsafe { janus_simulation_free(sim) };
}

/// Inside a particle the velocity gradient is the rigid rotation's:
/// `du/dy = -omega`, `dv/dx = omega`, no strain.
#[test]
fn inside_a_particle_the_gradient_is_the_rotation() {
    let sim = create(&options(1, true));
    step(sim);
    let (_, g) = velocity_and_gradient(sim, X[1] + 0.3, Y[1] - 0.2);
    let d = observe(sim);
    let omega = d[15 + 1];
    assert_bits(
        &[g[0][0], g[0][1], g[1][0], g[1][1]],
        &[0.0, -omega, omega, 0.0],
    );
    unsafe { janus_simulation_free(sim) };
}

/// Per-particle local order: its mean over particles with neighbours is
/// `janus_diagnostics.local_s2`; the counts are those within 4c.
#[test]
fn local_order_averages_to_the_diagnostic() {
    let sim = create(&options(1, true));
    let (mut s2, mut near) = ([0.0; 3], [0i64; 3]);
    assert_eq!(
        unsafe { janus_simulation_local_order(sim, s2.as_mut_ptr(), near.as_mut_ptr()) },
        janus_status::Ok
    );
    let mut d = common::sized();
    unsafe { janus_diagnostics_default(&mut d) };
    assert_eq!(
        unsafe { janus_simulation_diagnostics(sim, &mut d) },
        janus_status::Ok
    );
    // every pair of the scene is closer than 4c = 5 nm
    assert_eq!(near, [2; 3]);
    assert!(s2.iter().all(|s| (-0.5..=1.0).contains(s)));
    assert_eq!(((s2[0] + s2[1]) + s2[2]) / 3.0, d.local_s2);
    unsafe { janus_simulation_free(sim) };
}

/// One disk under an external force and torque in shear: the Stokes
/// density is the right-hand side, `Y = -(u_inf + S F + R T)` at the nodes
/// (the system is solved by it exactly), with `S F = [-F ln c + (F +
/// conj(F) e^{2 i phi}) / 2] / (4 pi mu)` and `R T = i T e^{i phi} / (4 pi mu c)`
/// on the circle, `phi = theta + 2 pi k / N`. To 1e-14.
#[test]
fn the_stokes_density_of_one_disk_is_minus_its_loads_and_the_flow() {
    use std::f64::consts::PI;
    let (a, theta, c, gdot) = ([0.9, -0.4], 2.2, 1.25, 0.37);
    let (f, t) = ([0.8, -1.7], 0.55);
    let mut o = options(1, true);
    (o.hydrophobic, o.repulsion, o.shear_rate) = (0, 0, gdot);
    let mut sim = std::ptr::null_mut();
    let s = unsafe {
        janus_simulation_create(&params(), &o, 1, &a[0], &a[1], &theta, &0.0, &c, &mut sim)
    };
    assert_eq!(s, janus_status::Ok);
    assert_eq!(
        unsafe { janus_simulation_set_external_forces(sim, &f[0], &f[1], &t) },
        janus_status::Ok
    );
    let n = 16;
    let (mut yx, mut yy) = ([0.0; 16], [0.0; 16]);
    let s = unsafe {
        janus_simulation_densities(sim, std::ptr::null_mut(), yx.as_mut_ptr(), yy.as_mut_ptr())
    };
    assert_eq!(s, janus_status::Ok);
    let s4 = 1.0 / (4.0 * PI);
    for k in 0..n {
        let phi = theta + 2.0 * PI * k as f64 / n as f64;
        let (sp, cp) = phi.sin_cos();
        let (s2, c2) = (2.0 * phi).sin_cos();
        // conj(F) e^{2 i phi}
        let (gx, gy) = (f[0] * c2 + f[1] * s2, f[0] * s2 - f[1] * c2);
        let stokeslet = [
            s4 * (-f[0] * c.ln() + 0.5 * (f[0] + gx)),
            s4 * (-f[1] * c.ln() + 0.5 * (f[1] + gy)),
        ];
        let rotlet = [-t * s4 / c * sp, t * s4 / c * cp];
        let flow = [gdot * (a[1] + c * sp), 0.0];
        let want = [
            -(flow[0] + stokeslet[0] + rotlet[0]),
            -(flow[1] + stokeslet[1] + rotlet[1]),
        ];
        assert!(
            (yx[k] - want[0]).abs() <= 1e-14 && (yy[k] - want[1]).abs() <= 1e-14,
            "node {k}: ({}, {}) vs {want:?}",
            yx[k],
            yy[k]
        );
    }
    unsafe { janus_simulation_free(sim) };
}

/// A callback flow gives velocities only: its gradient is refused, naming
/// the reason, and nothing is written.
#[test]
fn the_gradient_of_a_callback_flow_is_refused() {
    unsafe extern "C" fn shear(
        _x: f64,
        y: f64,
        u: *mut f64,
        v: *mut f64,
        _user: *mut std::ffi::c_void,
    ) {
        unsafe { (*u, *v) = (SHEAR * y, 0.0) };
    }
    let mut o = options(1, true);
    o.flow = janus_flow::Callback as i64;
    o.flow_callback = Some(shear);
    let sim = create(&o);
    let mut out = [7.0; 6];
    let [a, b, c, d, e, f] = &mut out;
    let s =
        unsafe { janus_simulation_fluid_velocity_gradient(sim, 1, &5.0, &4.0, a, b, c, d, e, f) };
    assert_eq!(s, janus_status::InvalidParameter);
    let mut text = [0 as std::ffi::c_char; 256];
    unsafe { janus::status::janus_last_error_message(text.as_mut_ptr(), text.len()) };
    let text = unsafe { std::ffi::CStr::from_ptr(text.as_ptr()) }.to_string_lossy();
    assert!(text.contains("caller's field"), "{text}");
    assert_eq!(out, [7.0; 6]);
    unsafe { janus_simulation_free(sim) };
}
