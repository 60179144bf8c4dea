//! A small scene shared by the tests, run through the C entries and through
//! the kernel's Rust API.
#![allow(dead_code)]

use std::ptr::null_mut;

use janus::*;
use kernel::flow::Flow;

/// Three particles of the paper's radius, close enough to interact.
pub const X: [f64; 3] = [0.0, 3.0, 1.4];
pub const Y: [f64; 3] = [0.0, 0.2, 2.6];
pub const THETA: [f64; 3] = [0.3, 2.0, -1.2];
pub const B: [f64; 3] = [0.0, 0.2, -0.1];
pub const R: [f64; 3] = [1.25; 3];
pub const SHEAR: f64 = 0.05;
pub const DT: f64 = 0.01;

/// A zeroed C struct whose leading `struct_size` is its `sizeof`, as a
/// caller prepares it before `janus_*_default` or an output call.
pub fn sized<T>() -> T {
    let mut value = std::mem::MaybeUninit::<T>::zeroed();
    // SAFETY: every struct of the ABI starts with a size_t and accepts zero
    // bytes in every field.
    unsafe {
        value
            .as_mut_ptr()
            .cast::<usize>()
            .write(std::mem::size_of::<T>());
        value.assume_init()
    }
}

pub fn params() -> janus_params {
    let mut p = sized();
    assert_eq!(unsafe { janus_params_default(&mut p) }, janus_status::Ok);
    p
}

/// Default options with `threads` threads, a shear flow and the given effects.
pub fn options(threads: i64, hydrodynamics: bool) -> janus_options {
    let mut o = sized();
    assert_eq!(unsafe { janus_options_default(&mut o) }, janus_status::Ok);
    o.threads = threads;
    o.flow = janus_flow::Shear as i64;
    o.shear_rate = SHEAR;
    o.hydrodynamics = hydrodynamics as i64;
    o
}

/// Creates the scene's simulation from options at `o` (which may point at an
/// older, shorter struct), returning the status and the handle.
pub fn try_create(o: *const janus_options) -> (janus_status, *mut janus_simulation) {
    try_create_of(o, [&X, &Y, &THETA, &B, &R])
}

/// Creates a simulation of the particles `[x, y, theta, b, radius]` (equal
/// lengths) with the default parameters and the options at `o`.
pub fn try_create_of(
    o: *const janus_options,
    particles: [&[f64]; 5],
) -> (janus_status, *mut janus_simulation) {
    try_create_with(&params(), o, particles)
}

/// [`try_create_of`] with the parameters `p`.
pub fn try_create_with(
    p: &janus_params,
    o: *const janus_options,
    [x, y, theta, b, r]: [&[f64]; 5],
) -> (janus_status, *mut janus_simulation) {
    let mut sim = null_mut();
    let s = unsafe {
        janus_simulation_create(
            p,
            o,
            x.len() as i64,
            x.as_ptr(),
            y.as_ptr(),
            theta.as_ptr(),
            b.as_ptr(),
            r.as_ptr(),
            &mut sim,
        )
    };
    (s, sim)
}

/// Creates the scene's simulation in `bytes` of caller memory at `memory`.
pub fn try_create_in(
    o: &janus_options,
    memory: *mut u8,
    bytes: usize,
) -> (janus_status, *mut janus_simulation) {
    let mut sim = null_mut();
    let s = unsafe {
        janus_simulation_create_in(
            &params(),
            o,
            3,
            X.as_ptr(),
            Y.as_ptr(),
            THETA.as_ptr(),
            B.as_ptr(),
            R.as_ptr(),
            memory.cast(),
            bytes,
            &mut sim,
        )
    };
    (s, sim)
}

pub fn create(o: &janus_options) -> *mut janus_simulation {
    create_with_params(&params(), o)
}

/// The scene's simulation with the parameters `p` and the options `o`.
pub fn create_with_params(p: &janus_params, o: &janus_options) -> *mut janus_simulation {
    let (s, sim) = try_create_with(p, o, [&X, &Y, &THETA, &B, &R]);
    assert_eq!(s, janus_status::Ok);
    sim
}

/// The same scene through the Rust API.
pub fn native(hydrodynamics: bool) -> kernel::Simulation {
    native_with(kernel::Options {
        effects: kernel::Effects {
            hydrodynamics,
            ..Default::default()
        },
        ..Default::default()
    })
}

/// The scene through the Rust API with `options`.
pub fn native_with(options: kernel::Options) -> kernel::Simulation {
    native_at(kernel::Params::default(), options)
}

/// The scene through the Rust API with `params` and `options`.
pub fn native_at(params: kernel::Params, options: kernel::Options) -> kernel::Simulation {
    let particles = kernel::Particles {
        x: &X,
        y: &Y,
        theta: &THETA,
        b: &B,
        radius: &R,
    };
    kernel::Simulation::new(params, options, Flow::Shear { rate: SHEAR }, particles).unwrap()
}

/// Forces, torques, velocities, energies, and positions, as one vector.
pub fn observe(sim: *mut janus_simulation) -> Vec<f64> {
    let mut v = vec![0.0; 9 * 3 + 2];
    let (d, rest) = v.split_at_mut(18);
    let (e, pos) = rest.split_at_mut(2);
    let p = d.as_mut_ptr();
    let s = unsafe {
        janus_simulation_dynamics(
            sim,
            p,
            p.add(3),
            p.add(6),
            p.add(9),
            p.add(12),
            p.add(15),
            &mut e[0],
            &mut e[1],
        )
    };
    assert_eq!(s, janus_status::Ok);
    let (mut time, mut steps, mut has, mut pdt) = (0.0, 0, 0, 0.0);
    let mut prev = [0.0; 9];
    let q = pos.as_mut_ptr();
    let pp = prev.as_mut_ptr();
    let s = unsafe {
        janus_simulation_get_state(
            sim,
            &mut time,
            &mut steps,
            q,
            q.add(3),
            q.add(6),
            &mut has,
            &mut pdt,
            pp,
            pp.add(3),
            pp.add(6),
        )
    };
    assert_eq!(s, janus_status::Ok);
    v
}

/// The same observation of the Rust API.
pub fn observe_native(sim: &mut kernel::Simulation) -> Vec<f64> {
    let d = sim.dynamics().unwrap().clone();
    let s = sim.state();
    [d.fx, d.fy, d.torque, d.vx, d.vy, d.omega]
        .concat()
        .into_iter()
        .chain([d.energy.hydrophobic, d.energy.repulsion])
        .chain([s.x, s.y, s.theta].concat())
        .collect()
}

pub fn step(sim: *mut janus_simulation) {
    assert_eq!(
        unsafe { janus_simulation_step(sim, DT, null_mut()) },
        janus_status::Ok
    );
}

/// Bitwise equality, with a message naming the first difference.
pub fn assert_bits(a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len());
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(x.to_bits(), y.to_bits(), "entry {k}: {x:e} vs {y:e}");
    }
}
