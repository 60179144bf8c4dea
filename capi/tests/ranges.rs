//! Issue 11 through the C ABI: each input the hostile-input audit found
//! accepted and then hanging, overflowing or answering wrongly with
//! JANUS_STATUS_OK is now refused with a status and a message naming the
//! parameter, or answered correctly. Every case is refused (or solved)
//! before any long computation starts: bounded in time by construction.

mod common;

use std::ffi::c_void;
use std::ptr::null_mut;

use common::*;
use janus::*;

/// The detail of the last failure on this thread.
fn last_error() -> String {
    let mut buf = [0 as std::ffi::c_char; 256];
    unsafe { janus::status::janus_last_error_message(buf.as_mut_ptr(), buf.len()) };
    unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

/// Creation of the common scene with `params`, `options` and shifts `b`.
fn create_with(p: &janus_params, o: &janus_options, b: &[f64; 3]) -> janus_status {
    create_at(p, o, b, [&X, &Y, &R])
}

/// [`create_with`] at the centres and radii `[x, y, radius]`.
fn create_at(
    p: &janus_params,
    o: &janus_options,
    b: &[f64; 3],
    [x, y, r]: [&[f64; 3]; 3],
) -> janus_status {
    let mut sim = null_mut();
    let s = unsafe {
        janus_simulation_create(
            p,
            o,
            3,
            x.as_ptr(),
            y.as_ptr(),
            THETA.as_ptr(),
            b.as_ptr(),
            r.as_ptr(),
            &mut sim,
        )
    };
    unsafe { janus_simulation_free(sim) };
    s
}

/// Asserts `status` is `expected` and the message mentions `name`.
fn refused(status: janus_status, expected: janus_status, name: &str) {
    assert_eq!(status, expected, "{name}: {}", last_error());
    let message = last_error();
    assert!(message.contains(name), "{name}: {message}");
}

/// The audit's hang (`rho <= 1e-9` nm: the first step ran for minutes to
/// hours) and its silent wrong answers at creation: `b` from 1e154, `mu`
/// tiny with hydrodynamics off, `gmres_tol` of 1 or 2, `design_gap` NaN.
#[test]
fn out_of_range_parameters_are_refused_at_creation() {
    let o = options(1, true);
    for rho in [1e-9, 1e-12, 1e300] {
        let p = janus_params { rho, ..params() };
        refused(
            create_with(&p, &o, &B),
            janus_status::InvalidParameter,
            "rho / radius",
        );
    }
    refused(
        create_with(&params(), &o, &[0.0, 1e154, 0.0]),
        janus_status::InvalidParameter,
        "b[1]",
    );
    let free = janus_options {
        hydrodynamics: 0,
        ..o
    };
    for mu in [1e-310, 1e-7] {
        let p = janus_params { mu, ..params() };
        refused(
            create_with(&p, &free, &B),
            janus_status::InvalidParameter,
            "mu",
        );
    }
    for gmres_tol in [1.0, 2.0] {
        let bad = janus_options { gmres_tol, ..o };
        refused(
            create_with(&params(), &bad, &B),
            janus_status::InvalidParameter,
            "GMRES tol",
        );
    }
    let knob = janus_options {
        tolerance: 1e-4,
        design_gap: f64::NAN,
        ..o
    };
    refused(
        create_with(&params(), &knob, &B),
        janus_status::NonFinite,
        "design gap",
    );
    for (kbt, status) in [
        (-0.5, janus_status::InvalidParameter),
        (100.5, janus_status::InvalidParameter),
        (f64::NAN, janus_status::NonFinite),
    ] {
        let p = janus_params { kbt, ..params() };
        refused(create_with(&p, &o, &B), status, "kbt");
    }
    for (contact_gap, status) in [
        (-1e-3, janus_status::InvalidParameter),
        (1.1e3, janus_status::InvalidParameter),
        (f64::NAN, janus_status::NonFinite),
    ] {
        let p = janus_params {
            contact_gap,
            ..params()
        };
        refused(create_with(&p, &o, &B), status, "contact_gap");
    }
    let unseeded = janus_options {
        thermal_seed: -1,
        ..o
    };
    refused(
        create_with(&params(), &unseeded, &B),
        janus_status::InvalidParameter,
        "options.thermal_seed",
    );
    let hot = janus_params {
        kbt: 4.11,
        ..params()
    };
    assert_eq!(create_with(&hot, &o, &B), janus_status::Ok);
    assert_eq!(create_with(&params(), &o, &B), janus_status::Ok);
    // Radii from e^(1/2) nm on: the net-force modes' free-draining mobility
    // would not be positive; refused with the temperature on only.
    let large = [&[0.0, 4.0, 8.0], &[0.0; 3], &[1.7; 3]];
    refused(
        create_at(&hot, &o, &B, large),
        janus_status::InvalidParameter,
        "kbt",
    );
    assert_eq!(create_at(&params(), &o, &B, large), janus_status::Ok);
}

/// The state as one vector: time, steps, positions, angles.
fn state(sim: *mut janus_simulation) -> Vec<f64> {
    let (mut time, mut steps, mut has, mut pdt) = (0.0, 0, 0, 0.0);
    let (mut s, mut prev) = ([0.0; 9], [0.0; 9]);
    let (q, pp) = (s.as_mut_ptr(), prev.as_mut_ptr());
    let status = unsafe {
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
    assert_eq!(status, janus_status::Ok);
    [time, steps as f64, pdt].into_iter().chain(s).collect()
}

/// `dt = 1e300` and `5e-324` left a state on which every later step failed;
/// `dt = 1e6` moved particles by 2e5 nm with OK. Each is refused, the state
/// bit for bit unchanged, and the run goes on.
#[test]
fn bad_time_steps_are_refused_and_the_run_goes_on() {
    let sim = create(&options(1, true));
    step(sim);
    let before = state(sim);
    for dt in [1e300, 5e-324] {
        let s = unsafe { janus_simulation_step(sim, dt, null_mut()) };
        refused(s, janus_status::InvalidParameter, "dt");
        assert_bits(&state(sim), &before);
    }
    let s = unsafe { janus_simulation_step(sim, 1e6, null_mut()) };
    assert_eq!(s, janus_status::InvalidParameter, "{}", last_error());
    assert!(last_error().contains("dt / dt_prev"), "{}", last_error());
    assert_bits(&state(sim), &before);
    step(sim);
    unsafe { janus_simulation_free(sim) };

    // From a fresh state (no ratio), the shear carries the particles through
    // each other within 1e6 ns.
    let sim = create(&options(1, true));
    let before = state(sim);
    let s = unsafe { janus_simulation_step(sim, 1e6, null_mut()) };
    assert_eq!(s, janus_status::Overlap, "{}", last_error());
    assert_bits(&state(sim), &before);
    step(sim);
    unsafe { janus_simulation_free(sim) };
}

/// Sets the state of `sim` to its own with the step count `steps`.
fn set_steps(sim: *mut janus_simulation, steps: i64) -> janus_status {
    let s = state(sim);
    unsafe {
        janus_simulation_set_state(
            sim,
            s[0],
            steps,
            s[3..].as_ptr(),
            s[6..].as_ptr(),
            s[9..].as_ptr(),
            0,
            0.0,
            null_mut(),
            null_mut(),
            null_mut(),
        )
    }
}

/// Found by the fuzz: `set_state` accepted `steps = INT64_MAX`, and the
/// next step's counter wrapped negative. Counts beyond 2^53 are refused
/// naming `steps`, the state unchanged; at 2^53 the state is accepted and
/// the step that would count past it refused, the state unchanged.
#[test]
fn step_counts_beyond_two_to_the_53_are_refused() {
    let sim = create(&options(1, true));
    step(sim);
    let before = state(sim);
    for steps in [i64::MAX, i64::MAX - 1, (1 << 53) + 1] {
        refused(
            set_steps(sim, steps),
            janus_status::InvalidParameter,
            "steps",
        );
        assert_bits(&state(sim), &before);
    }
    assert_eq!(set_steps(sim, 1 << 53), janus_status::Ok);
    let at_max = state(sim);
    assert_eq!(at_max[1], (1u64 << 53) as f64);
    let s = unsafe { janus_simulation_step(sim, 0.01, null_mut()) };
    refused(s, janus_status::InvalidParameter, "steps");
    assert!(last_error().contains("2^53"), "{}", last_error());
    assert_bits(&state(sim), &at_max);
    assert_eq!(set_steps(sim, (1 << 53) - 1), janus_status::Ok);
    step(sim);
    assert_eq!(state(sim)[1], (1u64 << 53) as f64);
    unsafe { janus_simulation_free(sim) };
}

/// The fluid velocity at a target of 1.7e308 was NaN with OK.
#[test]
fn field_targets_beyond_the_coordinate_range_are_refused() {
    let sim = create(&options(1, true));
    let (tx, ty) = ([10.0, 1.7e308], [0.0, 0.0]);
    let (mut ux, mut uy) = ([0.0; 2], [0.0; 2]);
    let s = unsafe {
        janus_simulation_fluid_velocity(
            sim,
            2,
            tx.as_ptr(),
            ty.as_ptr(),
            ux.as_mut_ptr(),
            uy.as_mut_ptr(),
        )
    };
    refused(s, janus_status::InvalidParameter, "target x[1]");
    let mut u = [0.0; 2];
    let s = unsafe {
        janus_simulation_order_parameter(sim, 2, ty.as_ptr(), tx.as_ptr(), u.as_mut_ptr())
    };
    refused(s, janus_status::InvalidParameter, "target y[1]");
    let s = unsafe {
        janus_screened_laplace_layer(
            0,
            3,
            X.as_ptr(),
            Y.as_ptr(),
            THETA.as_ptr(),
            R.as_ptr(),
            1e-12,
            16,
            [1.0; 48].as_ptr(),
            1,
            tx.as_ptr(),
            ty.as_ptr(),
            u.as_mut_ptr(),
            null_mut(),
            null_mut(),
        )
    };
    refused(s, janus_status::InvalidParameter, "rho / radius");
    unsafe { janus_simulation_free(sim) };
}

/// `janus_adams_bashforth2` with `dt_prev = 1e-300, dt = 1e300`, or a NaN
/// rate, returned NaN with OK; now refused with `y` untouched.
#[test]
fn adams_bashforth_refuses_what_would_not_be_finite() {
    let mut y = [1.0, 2.0];
    let (f, f_prev) = ([0.5, -1.0], [0.25, 3.0]);
    let s = unsafe {
        janus_adams_bashforth2(
            2,
            y.as_mut_ptr(),
            f.as_ptr(),
            f_prev.as_ptr(),
            1e-300,
            1e300,
        )
    };
    refused(s, janus_status::InvalidParameter, "dt / dt_prev");
    let nan = [0.5, f64::NAN];
    let s =
        unsafe { janus_adams_bashforth2(2, y.as_mut_ptr(), nan.as_ptr(), null_mut(), 0.0, 0.1) };
    refused(s, janus_status::NonFinite, "f[1]");
    let s =
        unsafe { janus_adams_bashforth2(2, y.as_mut_ptr(), f.as_ptr(), nan.as_ptr(), 0.1, 0.1) };
    refused(s, janus_status::NonFinite, "f_prev[1]");
    let huge = [1e300, 1e300];
    let s =
        unsafe { janus_adams_bashforth2(2, y.as_mut_ptr(), huge.as_ptr(), null_mut(), 0.0, 1e10) };
    refused(s, janus_status::NonFinite, "AB2 update");
    assert_eq!(y, [1.0, 2.0]);
    let s =
        unsafe { janus_adams_bashforth2(2, y.as_mut_ptr(), f.as_ptr(), f_prev.as_ptr(), 0.2, 0.2) };
    assert_eq!(s, janus_status::Ok);
    // y + dt (3/2 f - 1/2 f_prev) for a constant step, to rounding
    let expected = [1.0 + 0.2 * (0.75 - 0.125), 2.0 + 0.2 * (-1.5 - 1.5)];
    assert!((y[0] - expected[0]).abs() < 1e-15 && (y[1] - expected[1]).abs() < 1e-15);
}

/// `y = D x` for the diagonal `D = diag(1, 2, .., n)`.
unsafe extern "C" fn diagonal(n: i64, x: *const f64, y: *mut f64, _user: *mut c_void) {
    for i in 0..n as usize {
        unsafe { *y.add(i) = (i + 1) as f64 * *x.add(i) };
    }
}

/// Runs `janus_gmres` on the diagonal operator for `b`, from `x = 0`.
fn solve(b: &[f64], tol: f64) -> (janus_status, Vec<f64>, janus_gmres_info) {
    let n = b.len() as i64;
    let mut p: janus_gmres_params = sized();
    let mut info: janus_gmres_info = sized();
    unsafe {
        assert_eq!(janus_gmres_params_default(&mut p), janus_status::Ok);
        assert_eq!(janus_gmres_info_default(&mut info), janus_status::Ok);
    }
    p.tol = tol;
    let mut len = 0;
    assert_eq!(
        unsafe { janus_gmres_workspace_size(n, p.restart, &mut len) },
        janus_status::Ok
    );
    let mut work = vec![0.0; len as usize];
    let mut x = vec![0.0; b.len()];
    let s = unsafe {
        janus_gmres(
            n,
            Some(diagonal),
            null_mut(),
            b.as_ptr(),
            x.as_mut_ptr(),
            &p,
            work.as_mut_ptr(),
            len,
            &mut info,
        )
    };
    (s, x, info)
}

/// `janus_gmres` returned `x = 0` and residual 0 for `|b| <~ 1e-162` and
/// NON_FINITE "norm of b" for `|b| >~ 1e154`, though every value was finite;
/// `tol = 1` was accepted. Now every finite magnitude is solved: the
/// solution of the diagonal system is `b_i / (i + 1)`, each to round-off
/// (GMRES on a diagonal with 4 distinct entries is exact after 4 steps up to
/// rounding; 1e-12 is generous), with an honest residual.
#[test]
fn gmres_solves_right_hand_sides_of_any_magnitude() {
    for scale in [1e-320, 1e-300, 1e-170, 1.0, 1e154, 1e200, 1e307] {
        let b = [1.0 * scale, -2.0 * scale, 0.5 * scale, 3.0 * scale];
        let (s, x, info) = solve(&b, 1e-13);
        assert_eq!(s, janus_status::Ok, "{scale:e}: {}", last_error());
        assert!(
            info.residual <= 1e-13 && info.iterations > 0,
            "{scale:e}: {info:?}"
        );
        for (i, (&xi, &bi)) in x.iter().zip(&b).enumerate() {
            let exact = bi / (i + 1) as f64;
            assert!(
                (xi - exact).abs() <= 1e-12 * exact.abs() + 1e-323,
                "{scale:e}: x[{i}] = {xi:e}, not {exact:e}"
            );
        }
    }
    let (s, x, info) = solve(&[0.0; 4], 1e-13);
    assert_eq!(
        (s, x, info.iterations, info.residual),
        (janus_status::Ok, vec![0.0; 4], 0, 0.0)
    );
    refused(
        solve(&[1.0, f64::NAN, 0.0, 0.0], 1e-13).0,
        janus_status::NonFinite,
        "right-hand side b[1]",
    );
    for tol in [1.0, 2.0] {
        refused(
            solve(&[1.0; 4], tol).0,
            janus_status::InvalidParameter,
            "GMRES tol",
        );
    }
}
