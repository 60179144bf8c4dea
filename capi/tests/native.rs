//! The C entries against the kernel's Rust API: same results bit for bit,
//! for every thread count, across checkpoints, concurrently, and for old
//! callers.

mod common;

use std::ptr::null_mut;

use common::*;
use janus::*;

const STEPS: usize = 4;

/// Steps through the C entries and the Rust API agree bit for bit after every
/// step, with one thread, two threads, and with hydrodynamics off.
#[test]
fn matches_the_rust_api_bit_for_bit() {
    for (threads, hydrodynamics) in [(1, true), (2, true), (1, false)] {
        let sim = create(&options(threads, hydrodynamics));
        let mut native = native(hydrodynamics);
        for _ in 0..STEPS {
            assert_bits(&observe(sim), &observe_native(&mut native));
            step(sim);
            native.step(DT).unwrap();
        }
        assert_bits(&observe(sim), &observe_native(&mut native));
        unsafe { janus_simulation_free(sim) };
    }
}

/// A checkpoint written by get_state after two steps and read by set_state
/// into a fresh handle continues the run bit for bit (AB2 included).
#[test]
fn checkpoint_and_resume_bit_for_bit() {
    let a = create(&options(1, true));
    step(a);
    step(a);
    let (mut time, mut steps, mut has, mut pdt) = (0.0, 0, 0, 0.0);
    let mut s = [0.0; 18];
    let p = s.as_mut_ptr();
    let status = unsafe {
        janus_simulation_get_state(
            a,
            &mut time,
            &mut steps,
            p,
            p.add(3),
            p.add(6),
            &mut has,
            &mut pdt,
            p.add(9),
            p.add(12),
            p.add(15),
        )
    };
    assert_eq!(status, janus_status::Ok);
    assert_eq!((steps, has, pdt), (2, 1, DT));
    let b = create(&options(1, true));
    let status = unsafe {
        janus_simulation_set_state(
            b,
            time,
            steps,
            p,
            p.add(3),
            p.add(6),
            has,
            pdt,
            p.add(9),
            p.add(12),
            p.add(15),
        )
    };
    assert_eq!(status, janus_status::Ok);
    for _ in 0..2 {
        step(a);
        step(b);
    }
    assert_bits(&observe(a), &observe(b));
    unsafe {
        janus_simulation_free(a);
        janus_simulation_free(b);
    }
}

/// Two handles stepped at the same time from two threads end exactly where
/// they end when stepped one after the other.
#[test]
fn concurrent_handles_match_sequential_ones() {
    let run = |threads: i64| {
        let sim = create(&options(threads, true));
        for _ in 0..STEPS {
            step(sim);
        }
        let out = observe(sim);
        unsafe { janus_simulation_free(sim) };
        out
    };
    let sequential = [run(1), run(2)];
    let concurrent = std::thread::scope(|s| {
        let a = s.spawn(|| run(1));
        let b = s.spawn(|| run(2));
        [a.join().unwrap(), b.join().unwrap()]
    });
    for (c, s) in concurrent.iter().zip(&sequential) {
        assert_bits(c, s);
    }
}

/// An options struct from a shorter, older header (no flow, no threads
/// fields) is accepted: the missing fields take their defaults. A size
/// between fields, too small or too large is refused.
#[test]
fn an_old_caller_gets_defaults_for_missing_fields() {
    #[repr(C)]
    struct OldOptions {
        struct_size: usize,
        points: i64,
        gmres_tol: f64,
        gmres_restart: i64,
        gmres_max_iters: i64,
        hydrophobic: i64,
        repulsion: i64,
        hydrodynamics: i64,
    }
    let old = OldOptions {
        struct_size: std::mem::size_of::<OldOptions>(),
        points: 16,
        gmres_tol: 1e-13,
        gmres_restart: 40,
        gmres_max_iters: 1000,
        hydrophobic: 1,
        repulsion: 1,
        hydrodynamics: 1,
    };
    let (s, sim) = try_create((&old as *const OldOptions).cast());
    assert_eq!(s, janus_status::Ok);
    let mut quiescent = options(1, true);
    quiescent.flow = janus_flow::None as i64;
    let reference = create(&quiescent);
    step(sim);
    step(reference);
    assert_bits(&observe(sim), &observe(reference));
    for size in [
        0,
        8,
        std::mem::size_of::<OldOptions>() + 4,
        std::mem::size_of::<janus_options>() + 8,
    ] {
        let mut o = options(1, true);
        o.struct_size = size;
        assert_eq!(try_create(&o).0, janus_status::BadStructSize, "size {size}");
    }
    unsafe {
        janus_simulation_free(sim);
        janus_simulation_free(reference);
    }
}

/// A handle in caller memory lies in the caller's buffer and gives the same
/// results as one on the heap; a too small buffer (half the query, or less
/// than its header) and NULL memory are refused; after the free the buffer
/// holds a new handle.
#[test]
fn caller_memory_handle_matches_the_heap_handle() {
    let o = options(1, true);
    let mut bytes = 0;
    assert_eq!(
        unsafe { janus_simulation_workspace_size(&params(), &o, 3, &mut bytes) },
        janus_status::Ok
    );
    let mut memory = vec![0u8; bytes];
    let create_in = |memory: *mut u8, bytes: usize| try_create_in(&o, memory, bytes);
    assert_eq!(
        create_in(memory.as_mut_ptr(), bytes / 2).0,
        janus_status::BufferTooSmall
    );
    assert_eq!(
        create_in(memory.as_mut_ptr(), 8).0,
        janus_status::BufferTooSmall
    );
    assert_eq!(create_in(null_mut(), bytes).0, janus_status::NullPointer);
    let (s, carved) = create_in(memory.as_mut_ptr(), bytes);
    assert_eq!(s, janus_status::Ok);
    let range = memory.as_ptr() as usize..memory.as_ptr() as usize + bytes;
    assert!(range.contains(&(carved as usize)));
    let heap = create(&o);
    for _ in 0..STEPS {
        step(carved);
        step(heap);
    }
    assert_bits(&observe(carved), &observe(heap));
    // refinement would reallocate outside the caller's buffer: refused
    let mut points = -1;
    assert_eq!(
        unsafe { janus_simulation_refine(carved, &mut points) },
        janus_status::InvalidParameter
    );
    assert_eq!(points, -1);
    assert_eq!(
        unsafe { janus_simulation_adapt(carved, &mut points) },
        janus_status::InvalidParameter
    );
    assert_eq!(points, -1);
    unsafe {
        janus_simulation_free(carved);
        janus_simulation_free(heap);
    }
    // The buffer is the caller's again: a second handle fits in it.
    let (s, again) = create_in(memory.as_mut_ptr(), bytes);
    assert_eq!(s, janus_status::Ok);
    unsafe { janus_simulation_free(again) };
}

/// The layer potentials through the C entries equal the kernel's bit for
/// bit; an unknown layer kind and a target inside a disk are refused.
#[test]
fn layer_potentials_match_the_kernel() {
    use kernel::geometry::Disks;
    let n = 16;
    let disks = Disks {
        x: &X,
        y: &Y,
        theta: &THETA,
        radius: &R,
    };
    let density: Vec<f64> = (0..3 * n).map(|k| (0.37 * k as f64).sin()).collect();
    let other: Vec<f64> = (0..3 * n).map(|k| (0.11 * k as f64).cos()).collect();
    let (tx, ty) = ([5.0, -2.0, 1.4], [1.0, 0.5, 4.0]);
    for (kind, layer) in [
        (0, kernel::yukawa::potential::Layer::Single),
        (1, kernel::yukawa::potential::Layer::Double),
    ] {
        let (mut want, mut gx, mut gy) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        kernel::yukawa::potential::layer_potential(
            layer,
            &disks,
            5.0,
            n,
            &density,
            &tx,
            &ty,
            &mut want,
            Some((&mut gx, &mut gy)),
        )
        .unwrap();
        let (mut got, mut hx, mut hy) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        let s = unsafe {
            janus_screened_laplace_layer(
                kind,
                3,
                X.as_ptr(),
                Y.as_ptr(),
                THETA.as_ptr(),
                R.as_ptr(),
                5.0,
                n as i64,
                density.as_ptr(),
                3,
                tx.as_ptr(),
                ty.as_ptr(),
                got.as_mut_ptr(),
                hx.as_mut_ptr(),
                hy.as_mut_ptr(),
            )
        };
        assert_eq!(s, janus_status::Ok);
        assert_bits(&[got, hx, hy].concat(), &[want, gx, gy].concat());
    }
    let (mut wx, mut wy, mut ux, mut uy) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    kernel::stokes::layer::double_layer(&disks, n, &density, &other, &tx, &ty, &mut wx, &mut wy)
        .unwrap();
    let s = unsafe {
        janus_stokes_double_layer(
            3,
            X.as_ptr(),
            Y.as_ptr(),
            THETA.as_ptr(),
            R.as_ptr(),
            n as i64,
            density.as_ptr(),
            other.as_ptr(),
            3,
            tx.as_ptr(),
            ty.as_ptr(),
            ux.as_mut_ptr(),
            uy.as_mut_ptr(),
        )
    };
    assert_eq!(s, janus_status::Ok);
    assert_bits(&[ux, uy].concat(), &[wx, wy].concat());
    kernel::stokes::layer::single_layer(
        &disks, n, 1.0, &density, &other, &tx, &ty, &mut wx, &mut wy,
    )
    .unwrap();
    let s = unsafe {
        janus_stokes_single_layer(
            3,
            X.as_ptr(),
            Y.as_ptr(),
            THETA.as_ptr(),
            R.as_ptr(),
            n as i64,
            1.0,
            density.as_ptr(),
            other.as_ptr(),
            3,
            tx.as_ptr(),
            ty.as_ptr(),
            ux.as_mut_ptr(),
            uy.as_mut_ptr(),
        )
    };
    assert_eq!(s, janus_status::Ok);
    assert_bits(&[ux, uy].concat(), &[wx, wy].concat());
    let inside = [0.1];
    let mut one = [0.0];
    let bad = |kind: i64, t: &[f64; 1], out: &mut [f64; 1]| unsafe {
        janus_screened_laplace_layer(
            kind,
            3,
            X.as_ptr(),
            Y.as_ptr(),
            THETA.as_ptr(),
            R.as_ptr(),
            5.0,
            n as i64,
            density.as_ptr(),
            1,
            t.as_ptr(),
            t.as_ptr(),
            out.as_mut_ptr(),
            null_mut(),
            null_mut(),
        )
    };
    assert_eq!(bad(2, &[9.0], &mut one), janus_status::InvalidParameter);
    assert_eq!(bad(0, &inside, &mut one), janus_status::InvalidParameter);
}

/// Fields at targets and the diagnostics through the C entries equal the
/// Rust API's bit for bit, after two steps.
#[test]
fn fields_and_diagnostics_match_the_rust_api() {
    let sim = create(&options(2, true));
    let mut native = native(true);
    for _ in 0..2 {
        step(sim);
        native.step(DT).unwrap();
    }
    let (tx, ty) = ([5.0, -2.5, 1.4, 0.0], [1.0, 0.5, 4.5, 0.1]);
    let (mut u, mut ux, mut uy) = ([0.0; 3], [0.0; 4], [0.0; 4]);
    let s = unsafe {
        janus_simulation_order_parameter(sim, 3, tx.as_ptr(), ty.as_ptr(), u.as_mut_ptr())
    };
    assert_eq!(s, janus_status::Ok);
    let mut want = [0.0; 3];
    native
        .order_parameter(&tx[..3], &ty[..3], &mut want)
        .unwrap();
    assert_bits(&u, &want);
    let s = unsafe {
        janus_simulation_fluid_velocity(
            sim,
            4,
            tx.as_ptr(),
            ty.as_ptr(),
            ux.as_mut_ptr(),
            uy.as_mut_ptr(),
        )
    };
    assert_eq!(s, janus_status::Ok);
    let (mut wx, mut wy) = ([0.0; 4], [0.0; 4]);
    native.fluid_velocity(&tx, &ty, &mut wx, &mut wy).unwrap();
    assert_bits(&[ux, uy].concat(), &[wx, wy].concat());
    let mut d = sized();
    assert_eq!(
        unsafe { janus_diagnostics_default(&mut d) },
        janus_status::Ok
    );
    assert_eq!(
        unsafe { janus_simulation_diagnostics(sim, &mut d) },
        janus_status::Ok
    );
    let n = native.diagnostics().unwrap();
    let got = [
        d.energy_hydrophobic,
        d.energy_repulsion,
        d.s2,
        d.area_fraction,
        d.center_x,
        d.center_y,
        d.closest_gap,
        d.predicted_error,
    ];
    let want = [
        n.energy.hydrophobic,
        n.energy.repulsion,
        n.s2,
        n.area_fraction,
        n.center_of_mass[0],
        n.center_of_mass[1],
        n.closest_gap,
        n.predicted_error,
    ];
    assert_bits(&got, &want);
    assert_eq!(
        d.local_s2.to_bits(),
        n.local_s2.unwrap_or(f64::NAN).to_bits()
    );
    unsafe { janus_simulation_free(sim) };
}

/// `options.tolerance` picks the same resolution as the Rust API's accuracy
/// knob, and the two give the same forces and velocities bit for bit; a
/// tolerance outside (0, 1) is refused (NaN as not finite); the read-back
/// refuses NULL.
#[test]
fn the_accuracy_knob_matches_the_rust_api() {
    let mut o = options(1, true);
    o.tolerance = 1e-6;
    o.design_gap = 0.2;
    let sim = create(&o);
    let mut native = native_with(kernel::Options {
        accuracy: Some(kernel::Accuracy {
            tolerance: 1e-6,
            design_gap: Some(0.2),
        }),
        ..Default::default()
    });
    let (mut points, mut gmres_tol, mut series_tol) = (0, 0.0, 0.0);
    let s =
        unsafe { janus_simulation_resolution(sim, &mut points, &mut gmres_tol, &mut series_tol) };
    assert_eq!(s, janus_status::Ok);
    let chosen = native.options();
    assert_eq!(points as usize, chosen.points);
    assert!(
        points > 16,
        "a 0.2 nm design gap at 1e-6 needs more than the default N"
    );
    assert_eq!(
        (gmres_tol, series_tol),
        (chosen.gmres.tol, chosen.series_tol)
    );
    assert_bits(&observe(sim), &observe_native(&mut native));
    let s = unsafe {
        janus_simulation_resolution(sim, std::ptr::null_mut(), &mut gmres_tol, &mut series_tol)
    };
    assert_eq!(s, janus_status::NullPointer);
    unsafe { janus_simulation_free(sim) };
    o.tolerance = 0.0;
    let (s, sim) = try_create(&o);
    assert_eq!(
        s,
        janus_status::InvalidParameter,
        "a design gap without a tolerance"
    );
    assert!(sim.is_null());
    for (bad, status) in [
        (1.5, janus_status::InvalidParameter),
        (-1e-3, janus_status::InvalidParameter),
        (f64::NAN, janus_status::NonFinite),
    ] {
        o.tolerance = bad;
        let (s, sim) = try_create(&o);
        assert_eq!(s, status, "tolerance {bad}");
        assert!(sim.is_null());
    }
}

/// Moves the scene's particles to `x` (no Adams–Bashforth history).
fn set_x(sim: *mut janus_simulation, x: &[f64; 3]) {
    let s = unsafe {
        janus_simulation_set_state(
            sim,
            0.0,
            0,
            x.as_ptr(),
            Y.as_ptr(),
            THETA.as_ptr(),
            0,
            0.0,
            std::ptr::null(),
            std::ptr::null(),
            std::ptr::null(),
        )
    };
    assert_eq!(s, janus_status::Ok);
}

/// A C handle and the Rust API's simulation of the same disks, both with the
/// accuracy knob at `tolerance` and no design gap.
fn knob_pair(tolerance: f64) -> (*mut janus_simulation, kernel::Simulation) {
    let mut o = options(1, true);
    o.tolerance = tolerance;
    let native = native_with(kernel::Options {
        accuracy: Some(kernel::Accuracy {
            tolerance,
            design_gap: None,
        }),
        ..Default::default()
    });
    (create(&o), native)
}

/// `janus_simulation_refine` raises the points as the Rust API's
/// `Simulation::refine` does when a pair closes, and the two continue bit for
/// bit; with the points sufficient it reports 0; NULL is refused.
#[test]
fn refinement_matches_the_rust_api() {
    let (sim, mut native) = knob_pair(1e-6);
    let mut points = -1;
    assert_eq!(
        unsafe { janus_simulation_refine(sim, &mut points) },
        janus_status::Ok
    );
    assert_eq!(points, 0, "resolved at creation");
    // particle 1 moved to a 0.07 nm gap from particle 0
    let x = [X[0], 2.56, X[2]];
    set_x(sim, &x);
    let mut state = native.state();
    state.x = x.to_vec();
    native.set_state(&state).unwrap();
    let before = native.options().points;
    assert_eq!(
        unsafe { janus_simulation_refine(sim, &mut points) },
        janus_status::Ok
    );
    let refined = native.refine().unwrap().expect("refined");
    assert_eq!(points as usize, refined);
    assert!(refined > before);
    step(sim);
    native.step(DT).unwrap();
    assert_bits(&observe(sim), &observe_native(&mut native));
    assert_eq!(
        unsafe { janus_simulation_refine(sim, std::ptr::null_mut()) },
        janus_status::NullPointer
    );
    // a 1e-9 nm gap would need more than 1024 points: refused, N kept
    let x = [X[0], ((2.5f64 + 1e-9).powi(2) - Y[1] * Y[1]).sqrt(), X[2]];
    set_x(sim, &x);
    assert_eq!(
        unsafe { janus_simulation_refine(sim, &mut points) },
        janus_status::InvalidParameter
    );
    let (mut n, mut gmres_tol, mut series_tol) = (0, 0.0, 0.0);
    let s = unsafe { janus_simulation_resolution(sim, &mut n, &mut gmres_tol, &mut series_tol) };
    assert_eq!((s, n as usize), (janus_status::Ok, refined));
    unsafe { janus_simulation_free(sim) };
}

/// `janus_simulation_adapt` refines as a pair closes and coarsens as it opens
/// again, as the Rust API's `Simulation::adapt` does, and the two continue
/// bit for bit; with nothing to change it reports 0; NULL and an unresolvable
/// gap are refused, the points kept.
#[test]
fn adaptation_matches_the_rust_api() {
    let (sim, mut native) = knob_pair(1e-6);
    let n0 = native.options().points;
    let mut points = -1;
    let adapt = |sim, points: &mut i64| unsafe { janus_simulation_adapt(sim, points) };
    assert_eq!(adapt(sim, &mut points), janus_status::Ok);
    assert_eq!(points, 0, "resolved at creation");
    let moved = |x: [f64; 3], native: &mut kernel::Simulation| {
        set_x(sim, &x);
        let mut state = native.state();
        state.x = x.to_vec();
        native.set_state(&state).unwrap();
    };
    // particle 1 moved to a 0.07 nm gap from particle 0: refined
    moved([X[0], 2.56, X[2]], &mut native);
    assert_eq!(adapt(sim, &mut points), janus_status::Ok);
    let refined = native.adapt().unwrap().expect("refined");
    assert_eq!(points as usize, refined);
    assert!(refined > n0);
    // and back: coarsened
    moved(X, &mut native);
    assert_eq!(adapt(sim, &mut points), janus_status::Ok);
    let coarsened = native.adapt().unwrap().expect("coarsened");
    assert_eq!(points as usize, coarsened);
    assert!(coarsened < refined);
    step(sim);
    native.step(DT).unwrap();
    assert_bits(&observe(sim), &observe_native(&mut native));
    assert_eq!(adapt(sim, &mut points), janus_status::Ok);
    assert_eq!(points, 0, "nothing more to do");
    assert_eq!(
        unsafe { janus_simulation_adapt(sim, std::ptr::null_mut()) },
        janus_status::NullPointer
    );
    // a 1e-9 nm gap would need more than 1024 points: refused, N kept
    let x = [X[0], ((2.5f64 + 1e-9).powi(2) - Y[1] * Y[1]).sqrt(), X[2]];
    set_x(sim, &x);
    points = -1;
    assert_eq!(adapt(sim, &mut points), janus_status::InvalidParameter);
    assert_eq!(points, -1);
    let (mut n, mut gmres_tol, mut series_tol) = (0, 0.0, 0.0);
    let s = unsafe { janus_simulation_resolution(sim, &mut n, &mut gmres_tol, &mut series_tol) };
    assert_eq!((s, n as usize), (janus_status::Ok, coarsened));
    unsafe { janus_simulation_free(sim) };
}

/// With the temperature on (`janus_params.kbt`, `janus_options.thermal_seed`)
/// C steps and Rust steps agree bit for bit, on one and on two threads, and
/// differ from the deterministic ones.
#[test]
fn thermal_steps_match_the_rust_api_bit_for_bit() {
    let hot = janus_params {
        kbt: 4.11,
        ..params()
    };
    let cold = {
        let mut native = native(true);
        for _ in 0..STEPS {
            native.step(DT).unwrap();
        }
        observe_native(&mut native)
    };
    for threads in [1, 2] {
        let o = janus_options {
            thermal_seed: 3,
            ..options(threads, true)
        };
        let sim = create_with_params(&hot, &o);
        let particles = kernel::Particles {
            x: &X,
            y: &Y,
            theta: &THETA,
            b: &B,
            radius: &R,
        };
        let options = kernel::Options {
            thermal_seed: 3,
            ..Default::default()
        };
        let params = kernel::Params {
            kbt: 4.11,
            ..Default::default()
        };
        let flow = kernel::flow::Flow::Shear { rate: SHEAR };
        let mut native = kernel::Simulation::new(params, options, flow, particles).unwrap();
        for _ in 0..STEPS {
            step(sim);
            native.step(DT).unwrap();
            assert_bits(&observe(sim), &observe_native(&mut native));
        }
        assert_ne!(observe(sim), cold);
        unsafe { janus_simulation_free(sim) };
    }
}

/// The thermal step's hard core (`janus_params.contact_gap`): with pair 1-2
/// of the scene already closer (0.384 nm) than the contact gap (0.45 nm),
/// about half the moves are rejected; C and Rust reject the same steps
/// (`janus_step_report.rejected`) and agree bit for bit after every step.
#[test]
fn the_hard_core_rejects_the_same_moves_in_c_and_rust() {
    let hot = janus_params {
        kbt: 4.11,
        contact_gap: 0.45,
        ..params()
    };
    let o = janus_options {
        thermal_seed: 3,
        ..options(1, true)
    };
    let sim = create_with_params(&hot, &o);
    let params = kernel::Params {
        kbt: 4.11,
        contact_gap: 0.45,
        ..Default::default()
    };
    let options = kernel::Options {
        thermal_seed: 3,
        ..Default::default()
    };
    let mut native = native_at(params, options);
    let mut rejected = 0;
    for _ in 0..20 {
        let mut report: janus_step_report = sized();
        let s = unsafe { janus_simulation_step(sim, DT, &mut report) };
        assert_eq!(s, janus_status::Ok);
        let r = native.step(DT).unwrap();
        assert_eq!(report.rejected, r.rejected as i64);
        rejected += r.rejected as usize;
        assert_bits(&observe(sim), &observe_native(&mut native));
    }
    assert!((1..20).contains(&rejected), "rejected {rejected} of 20");
    unsafe { janus_simulation_free(sim) };
}

/// `janus_options.warm_start`: steps through C match the Rust API's warm
/// steps bit for bit; the guesses read through C are the Rust API's, and set
/// back into a fresh handle after its state they continue the run bit for
/// bit. Bad guesses (NULL, non-finite, a solve the handle does not make)
/// are refused and change nothing.
#[test]
fn warm_steps_and_their_guesses_match_the_rust_api() {
    let mut o = options(1, true);
    o.warm_start = 1;
    let sim = create(&o);
    let mut native = native_with(kernel::Options {
        warm_start: true,
        ..Default::default()
    });
    for _ in 0..STEPS {
        step(sim);
        native.step(DT).unwrap();
    }
    assert_bits(&observe(sim), &observe_native(&mut native));
    let n = 16 * 3;
    let (mut y, mut t) = (vec![0.0; n], vec![0.0; 2 * n]);
    let (mut has_y, mut has_t) = (0, 0);
    let get = |sim, y: &mut [f64], t: &mut [f64], has_y: &mut i64, has_t: &mut i64| unsafe {
        let (ny, nt) = (y.len() as i64, t.len() as i64);
        janus_simulation_get_solver_guess(sim, y.as_mut_ptr(), ny, has_y, t.as_mut_ptr(), nt, has_t)
    };
    let status = get(sim, &mut y, &mut t, &mut has_y, &mut has_t);
    assert_eq!((status, has_y, has_t), (janus_status::Ok, 1, 1));
    let g = native.solver_guess();
    assert_bits(&y, g.hydrophobic.unwrap());
    assert_bits(&t, g.mobility.unwrap());
    // A fresh handle at the saved state, with and then without the guesses.
    let state = native.state();
    let resumed = create(&o);
    let set_state = |h| {
        let p = state.previous.as_ref().unwrap();
        unsafe {
            janus_simulation_set_state(
                h,
                state.time,
                state.steps as i64,
                state.x.as_ptr(),
                state.y.as_ptr(),
                state.theta.as_ptr(),
                1,
                p.dt,
                p.vx.as_ptr(),
                p.vy.as_ptr(),
                p.omega.as_ptr(),
            )
        }
    };
    assert_eq!(set_state(resumed), janus_status::Ok);
    let set = |h, y: &[f64], t: *const f64, t_len: usize| unsafe {
        let (ny, nt) = (y.len() as i64, t_len as i64);
        janus_simulation_set_solver_guess(h, 1, y.as_ptr(), ny, 1, t, nt)
    };
    assert_eq!(set(resumed, &y, t.as_ptr(), 2 * n), janus_status::Ok);
    // refused, nothing changed: NULL, a wrong length, a non-finite value,
    // each beside a valid other guess (so that a partial update would show)
    let other = vec![0.5; n];
    let mut spoiled = t.clone();
    spoiled[5] = f64::NAN;
    for (mobility, len, status) in [
        (std::ptr::null(), 2 * n, janus_status::NullPointer),
        (t.as_ptr(), 2 * n - 1, janus_status::LengthMismatch),
        (spoiled.as_ptr(), 2 * n, janus_status::NonFinite),
    ] {
        assert_eq!(set(resumed, &other, mobility, len), status);
    }
    // negative and overflowing lengths, each a mismatch
    for len in [-1, i64::MAX, i64::MIN] {
        let status = unsafe {
            janus_simulation_set_solver_guess(
                resumed,
                1,
                other.as_ptr(),
                len,
                0,
                std::ptr::null(),
                0,
            )
        };
        assert_eq!(status, janus_status::LengthMismatch, "length {len}");
    }
    let (mut y2, mut t2) = (vec![0.0; n], vec![0.0; 2 * n]);
    let status = get(resumed, &mut y2, &mut t2, &mut has_y, &mut has_t);
    assert_eq!(status, janus_status::Ok);
    assert_bits(&y2, &y);
    assert_bits(&t2, &t);
    // a reader's short array is refused; NULL arrays are skipped, the flags set
    let short = get(resumed, &mut y2[1..], &mut t2, &mut has_y, &mut has_t);
    assert_eq!(short, janus_status::LengthMismatch);
    let (null, flags) = (std::ptr::null_mut(), (&mut has_y, &mut has_t));
    let status =
        unsafe { janus_simulation_get_solver_guess(resumed, null, 0, flags.0, null, 0, flags.1) };
    assert_eq!((status, has_y, has_t), (janus_status::Ok, 1, 1));
    for _ in 0..2 {
        step(sim);
        step(resumed);
    }
    assert_bits(&observe(resumed), &observe(sim));
    // set_state drops the guesses: flags 0, arrays zeros
    assert_eq!(set_state(resumed), janus_status::Ok);
    let status = get(resumed, &mut y2, &mut t2, &mut has_y, &mut has_t);
    assert_eq!((status, has_y, has_t), (janus_status::Ok, 0, 0));
    assert!(y2.iter().chain(&t2).all(|&v| v == 0.0));
    // without hydrodynamics there is no mobility solve to start, and
    // without the warm start no guess at all
    let mut dry_options = options(1, false);
    dry_options.warm_start = 1;
    let (dry, cold) = (create(&dry_options), create(&options(1, true)));
    for h in [dry, cold] {
        let nt = 2 * n as i64;
        let status = unsafe {
            janus_simulation_set_solver_guess(h, 0, std::ptr::null(), 0, 1, t.as_ptr(), nt)
        };
        assert_eq!(status, janus_status::InvalidParameter);
    }
    unsafe {
        for h in [sim, resumed, dry, cold] {
            janus_simulation_free(h);
        }
    }
}
