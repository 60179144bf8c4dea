//! The step's parts through the C entries: they add up to the step's
//! internals bit for bit, a step with external forces equals the Rust API's,
//! the mobility entry meets the closed forms of one disk and gives a
//! symmetric grand mobility, and bad input changes nothing.

mod common;

use std::f64::consts::PI;
use std::ptr::null_mut;

use common::*;
use janus::*;

/// External forces and torques of no symmetry, for the three particles.
const EXT: [[f64; 3]; 3] = [[0.4, -1.1, 0.25], [-0.7, 0.3, 0.9], [0.2, 0.6, -0.5]];

fn info() -> janus_gmres_info {
    let mut i = common::sized();
    assert_eq!(
        unsafe { janus_gmres_info_default(&mut i) },
        janus_status::Ok
    );
    i
}

fn set_external(sim: *mut janus_simulation) {
    let s = unsafe {
        janus_simulation_set_external_forces(sim, EXT[0].as_ptr(), EXT[1].as_ptr(), EXT[2].as_ptr())
    };
    assert_eq!(s, janus_status::Ok);
}

/// `[f, energy, iterations]` of the hydrophobic and repulsion entries.
fn parts(sim: *mut janus_simulation) -> ([[f64; 3]; 3], f64, [[f64; 3]; 3], f64, i64) {
    let (mut h, mut r) = ([[0.0; 3]; 3], [[0.0; 3]; 3]);
    let (mut eh, mut er, mut i) = (0.0, 0.0, info());
    let [hx, hy, ht] = &mut h;
    let s = unsafe {
        janus_simulation_hydrophobic_forces(
            sim,
            hx.as_mut_ptr(),
            hy.as_mut_ptr(),
            ht.as_mut_ptr(),
            &mut eh,
            &mut i,
        )
    };
    assert_eq!(s, janus_status::Ok);
    let [rx, ry, rt] = &mut r;
    let s = unsafe {
        janus_simulation_repulsion_forces(
            sim,
            rx.as_mut_ptr(),
            ry.as_mut_ptr(),
            rt.as_mut_ptr(),
            &mut er,
        )
    };
    assert_eq!(s, janus_status::Ok);
    (h, eh, r, er, i.iterations)
}

/// The mobility entry: velocities and the GMRES iterations.
fn mobility(sim: *mut janus_simulation, f: &[[f64; 3]; 3]) -> ([[f64; 3]; 3], janus_gmres_info) {
    let (mut v, mut i) = ([[0.0; 3]; 3], info());
    let [vx, vy, om] = &mut v;
    let s = unsafe {
        janus_simulation_mobility(
            sim,
            f[0].as_ptr(),
            f[1].as_ptr(),
            f[2].as_ptr(),
            vx.as_mut_ptr(),
            vy.as_mut_ptr(),
            om.as_mut_ptr(),
            &mut i,
        )
    };
    assert_eq!(s, janus_status::Ok);
    (v, i)
}

/// Hydrophobic + repulsion + external forces -> mobility gives the forces,
/// energies and velocities of janus_simulation_dynamics bit for bit (one
/// thread), with each effect on and off.
#[test]
fn the_parts_add_up_to_the_dynamics_bit_for_bit() {
    for (hydrophobic, repulsion, hydrodynamics) in [
        (true, true, true),
        (true, true, false),
        (false, true, true),
        (true, false, true),
    ] {
        let mut o = options(1, hydrodynamics);
        o.hydrophobic = hydrophobic as i64;
        o.repulsion = repulsion as i64;
        let sim = create(&o);
        step(sim);
        set_external(sim);
        let (h, eh, r, er, hyd_iterations) = parts(sim);
        assert_eq!(hyd_iterations > 0, hydrophobic);
        assert_eq!(r[2], [0.0; 3], "central forces: no torque");
        // F = (F_hyd + F_rep) + F_ext, T = T_hyd + T_ext
        let total: [[f64; 3]; 3] = std::array::from_fn(|c| {
            std::array::from_fn(|i| match c {
                2 => h[c][i] + EXT[c][i],
                _ => (h[c][i] + r[c][i]) + EXT[c][i],
            })
        });
        let (v, mob) = mobility(sim, &total);
        assert_eq!(mob.iterations > 0, hydrodynamics);
        if !hydrodynamics {
            assert_eq!((mob.iterations, mob.residual), (-1, 0.0));
        }
        let full = observe(sim);
        let parts: Vec<f64> = total
            .iter()
            .chain(&v)
            .flatten()
            .copied()
            .chain([eh, er])
            .collect();
        assert_bits(&full[..20], &parts);
        unsafe { janus_simulation_free(sim) };
    }
}

/// Steps with external forces through the C entries equal Rust-API steps
/// with the same forces, bit for bit; the forces are held, read back
/// exactly, and saved and restored with the Rust state.
#[test]
fn a_step_with_external_forces_equals_the_rust_api() {
    let sim = create(&options(1, true));
    set_external(sim);
    let mut without = native(true);
    let mut native = native(true);
    native
        .set_external_forces(kernel::external::ExternalView {
            fx: &EXT[0],
            fy: &EXT[1],
            torque: &EXT[2],
        })
        .unwrap();
    for _ in 0..4 {
        step(sim);
        native.step(DT).unwrap();
        without.step(DT).unwrap();
        assert_bits(&observe(sim), &observe_native(&mut native));
    }
    assert_ne!(observe_native(&mut native), observe_native(&mut without));
    let mut back = [[f64::NAN; 3]; 3];
    let [bx, by, bt] = &mut back;
    let s = unsafe {
        janus_simulation_get_external_forces(sim, bx.as_mut_ptr(), by.as_mut_ptr(), bt.as_mut_ptr())
    };
    assert_eq!(s, janus_status::Ok);
    assert_bits(&back.concat(), &EXT.concat());
    // a Rust checkpoint carries them: a resumed run continues bit for bit
    let saved = native.state();
    assert!(saved.external.is_some());
    let mut resumed = native_with(Default::default());
    resumed.set_state(&saved).unwrap();
    native.step(DT).unwrap();
    resumed.step(DT).unwrap();
    assert_bits(&observe_native(&mut resumed), &observe_native(&mut native));
    unsafe { janus_simulation_free(sim) };
}

/// One disk of radius `C`, all effects but hydrodynamics off, `points`
/// points, the flow set by `flow`.
fn one_disk(points: i64, flow: impl Fn(&mut janus_options)) -> *mut janus_simulation {
    let mut o = options(1, true);
    (o.points, o.hydrophobic, o.repulsion) = (points, 0, 0);
    flow(&mut o);
    let (s, sim) = try_create_of(&o, [&[0.9], &[-0.4], &[2.2], &[0.0], &[C]]);
    assert_eq!(s, janus_status::Ok);
    sim
}

const C: f64 = 1.25;

/// The mobility entry's `(vx, vy, omega)` of the one disk under `(f, t)`.
fn one_disk_motion(sim: *mut janus_simulation, f: [f64; 2], t: f64) -> [f64; 3] {
    let (mut v, mut i) = ([0.0; 3], info());
    let s = unsafe {
        janus_simulation_mobility(
            sim, &f[0], &f[1], &t, &mut v[0], &mut v[1], &mut v[2], &mut i,
        )
    };
    assert_eq!(
        (s, i.iterations),
        (janus_status::Ok, 0),
        "one disk: no iteration"
    );
    v
}

fn close(got: [f64; 3], want: [f64; 3]) {
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g - w).abs() <= 1e-14 * (1.0 + w.abs()),
            "{got:?} vs {want:?}"
        );
    }
}

/// One disk (mu = 1): under a force, `v = F (1/2 - ln c) / (4 pi mu)`; under
/// a torque, `omega = T / (4 pi mu c^2)`; force-free in shear, the flow's
/// velocity at the centre and half its vorticity; force-free in
/// Taylor–Green, the circle means of `u_inf` and of `(x - a)^perp . u_inf / c^2`
/// (the 2D Faxén laws; trapezoid sums exact to round-off for these entire
/// integrands). To 1e-14.
#[test]
fn the_mobility_entry_meets_the_closed_forms() {
    let sim = one_disk(16, |o| o.flow = janus_flow::None as i64);
    let f = [0.8, -1.7];
    let s = (0.5 - C.ln()) / (4.0 * PI);
    close(one_disk_motion(sim, f, 0.0), [f[0] * s, f[1] * s, 0.0]);
    close(
        one_disk_motion(sim, [0.0; 2], 0.55),
        [0.0, 0.0, 0.55 / (4.0 * PI * C * C)],
    );
    unsafe { janus_simulation_free(sim) };

    let gdot = 0.37;
    let sim = one_disk(16, |o| {
        (o.flow, o.shear_rate) = (janus_flow::Shear as i64, gdot)
    });
    close(
        one_disk_motion(sim, [0.0; 2], 0.0),
        [gdot * -0.4, 0.0, -gdot / 2.0],
    );
    unsafe { janus_simulation_free(sim) };

    let (v0, l) = (0.3, 2.0);
    let sim = one_disk(32, |o| {
        o.flow = janus_flow::TaylorGreen as i64;
        (o.taylor_green_amplitude, o.taylor_green_length) = (v0, l);
    });
    let tg = |x: f64, y: f64| {
        let ((sx, cx), (sy, cy)) = ((x / l).sin_cos(), (y / l).sin_cos());
        [-v0 * cx * sy, v0 * sx * cy]
    };
    let m = 400;
    let mut want = [0.0; 3];
    for q in 0..m {
        let (s, c) = (2.0 * PI * q as f64 / m as f64).sin_cos();
        let [u, v] = tg(0.9 + C * c, -0.4 + C * s);
        want[0] += u / m as f64;
        want[1] += v / m as f64;
        want[2] += (-C * s * u + C * c * v) / (m as f64 * C * C);
    }
    close(one_disk_motion(sim, [0.0; 2], 0.0), want);
    unsafe { janus_simulation_free(sim) };
}

/// The six-disk cluster of tests/stokes_common (gaps >= 0.6 nm): its grand
/// mobility `M` (18 x 18), built column by column through the mobility
/// entry, is symmetric up to the discretisation error at N = 48 (measured
/// 1.1e-13 in tests/stokes_cluster.rs, which bounds it by 1e-12).
#[test]
fn the_grand_mobility_of_six_disks_is_symmetric() {
    let x = [0.0, 3.1, 1.55, 4.9, -1.85, 1.2];
    let y = [0.0, 0.0, 2.6847, 2.75, 2.9, -3.25];
    let theta = [0.3, -1.2, 2.5, 0.9, -2.8, 1.7];
    let (b, r) = ([0.0; 6], [C; 6]);
    let mut o = options(1, true);
    (o.points, o.hydrophobic, o.repulsion, o.flow) = (48, 0, 0, janus_flow::None as i64);
    let (s, sim) = try_create_of(&o, [&x, &y, &theta, &b, &r]);
    assert_eq!(s, janus_status::Ok);
    // column q: the velocities under unit load q (force x, force y, torque
    // of disk q / 3), flattened like the loads
    let cols: Vec<[f64; 18]> = (0..18)
        .map(|q| {
            let mut load = [[0.0; 6]; 3];
            load[q % 3][q / 3] = 1.0;
            let mut v = [[0.0; 6]; 3];
            let [vx, vy, om] = &mut v;
            let s = unsafe {
                janus_simulation_mobility(
                    sim,
                    load[0].as_ptr(),
                    load[1].as_ptr(),
                    load[2].as_ptr(),
                    vx.as_mut_ptr(),
                    vy.as_mut_ptr(),
                    om.as_mut_ptr(),
                    null_mut(),
                )
            };
            assert_eq!(s, janus_status::Ok);
            std::array::from_fn(|p| v[p % 3][p / 3])
        })
        .collect();
    let scale = cols.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    let asym = (0..18)
        .flat_map(|p| (0..18).map(move |q| (p, q)))
        .fold(0.0f64, |a, (p, q)| a.max((cols[q][p] - cols[p][q]).abs()));
    println!(
        "six disks, N = 48: max |M - M^T| / max |M| = {:.2e}",
        asym / scale
    );
    assert!(asym <= 1e-12 * scale, "{:e}", asym / scale);
    unsafe { janus_simulation_free(sim) };
}

/// Every new entry refuses bad input with a status and changes nothing: the
/// dynamics, state and external forces read the same bits afterwards, and
/// outputs keep their sentinels.
#[test]
fn bad_input_at_every_new_entry_changes_nothing() {
    let sim = create(&options(1, true));
    step(sim);
    set_external(sim);
    let before = observe(sim);
    let ok = [1.0; 3];
    let nan = [0.0, f64::NAN, 0.0];
    let inf = [f64::INFINITY, 0.0, 0.0];
    let huge = [0.0, 0.0, 1e300]; // finite, beyond [-1e6, 1e6]
    let mut out = [[7.0; 3]; 6];
    let [a, b, c, d, e, f] = &mut out;
    let (a, b, c) = (a.as_mut_ptr(), b.as_mut_ptr(), c.as_mut_ptr());
    let (d, e, f) = (d.as_mut_ptr(), e.as_mut_ptr(), f.as_mut_ptr());
    let null = null_mut::<f64>();
    let mut energy = 7.0;
    let mut bad_info = info();
    bad_info.struct_size = 3;
    let mut points = 0i64;
    let (mut gtol, mut stol) = (0.0, 0.0);
    unsafe { janus_simulation_resolution(sim, &mut points, &mut gtol, &mut stol) };
    let per_node = 3 * points as usize;
    let mut nodes = vec![7.0; 3 * per_node];
    let (n0, n1, n2) = (
        nodes.as_mut_ptr(),
        nodes[per_node..].as_mut_ptr(),
        nodes[2 * per_node..].as_mut_ptr(),
    );
    let mut counts = [7i64; 3];
    let (tx, ty) = ([10.0, 0.0], [10.0, 0.0]); // the second inside a particle
    use janus_status::*;
    let cases: Vec<(&str, janus_status, janus_status)> = unsafe {
        vec![
            (
                "set NaN",
                janus_simulation_set_external_forces(sim, ok.as_ptr(), nan.as_ptr(), ok.as_ptr()),
                NonFinite,
            ),
            (
                "set inf",
                janus_simulation_set_external_forces(sim, ok.as_ptr(), ok.as_ptr(), inf.as_ptr()),
                NonFinite,
            ),
            (
                "set a huge force",
                janus_simulation_set_external_forces(sim, huge.as_ptr(), ok.as_ptr(), ok.as_ptr()),
                InvalidParameter,
            ),
            (
                "set a huge torque",
                janus_simulation_set_external_forces(sim, ok.as_ptr(), ok.as_ptr(), huge.as_ptr()),
                InvalidParameter,
            ),
            (
                "set NULL",
                janus_simulation_set_external_forces(sim, ok.as_ptr(), null, ok.as_ptr()),
                NullPointer,
            ),
            (
                "set no handle",
                janus_simulation_set_external_forces(
                    null_mut(),
                    ok.as_ptr(),
                    ok.as_ptr(),
                    ok.as_ptr(),
                ),
                NullPointer,
            ),
            (
                "get NULL",
                janus_simulation_get_external_forces(sim, a, b, null),
                NullPointer,
            ),
            (
                "hydrophobic NULL",
                janus_simulation_hydrophobic_forces(sim, a, null, c, &mut energy, null_mut()),
                NullPointer,
            ),
            (
                "hydrophobic energy NULL",
                janus_simulation_hydrophobic_forces(sim, a, b, c, null, null_mut()),
                NullPointer,
            ),
            (
                "hydrophobic info size",
                janus_simulation_hydrophobic_forces(sim, a, b, c, &mut energy, &mut bad_info),
                BadStructSize,
            ),
            (
                "repulsion NULL",
                janus_simulation_repulsion_forces(sim, a, b, null, &mut energy),
                NullPointer,
            ),
            (
                "repulsion no handle",
                janus_simulation_repulsion_forces(null_mut(), a, b, c, &mut energy),
                NullPointer,
            ),
            (
                "mobility NaN fx",
                janus_simulation_mobility(
                    sim,
                    nan.as_ptr(),
                    ok.as_ptr(),
                    ok.as_ptr(),
                    d,
                    e,
                    f,
                    null_mut(),
                ),
                NonFinite,
            ),
            (
                "mobility inf torque",
                janus_simulation_mobility(
                    sim,
                    ok.as_ptr(),
                    ok.as_ptr(),
                    inf.as_ptr(),
                    d,
                    e,
                    f,
                    null_mut(),
                ),
                NonFinite,
            ),
            (
                "mobility NULL out",
                janus_simulation_mobility(
                    sim,
                    ok.as_ptr(),
                    ok.as_ptr(),
                    ok.as_ptr(),
                    d,
                    null,
                    f,
                    null_mut(),
                ),
                NullPointer,
            ),
            (
                "mobility info size",
                janus_simulation_mobility(
                    sim,
                    ok.as_ptr(),
                    ok.as_ptr(),
                    ok.as_ptr(),
                    d,
                    e,
                    f,
                    &mut bad_info,
                ),
                BadStructSize,
            ),
            (
                "grad u inside",
                janus_simulation_order_parameter_gradient(
                    sim,
                    2,
                    tx.as_ptr(),
                    ty.as_ptr(),
                    a,
                    b,
                    c,
                ),
                InvalidParameter,
            ),
            (
                "grad u m < 0",
                janus_simulation_order_parameter_gradient(
                    sim,
                    -1,
                    tx.as_ptr(),
                    ty.as_ptr(),
                    a,
                    b,
                    c,
                ),
                InvalidParameter,
            ),
            (
                "grad u NULL",
                janus_simulation_order_parameter_gradient(
                    sim,
                    1,
                    tx.as_ptr(),
                    ty.as_ptr(),
                    a,
                    b,
                    null,
                ),
                NullPointer,
            ),
            (
                "grad v NaN",
                janus_simulation_fluid_velocity_gradient(
                    sim,
                    3,
                    nan.as_ptr(),
                    ok.as_ptr(),
                    a,
                    b,
                    c,
                    d,
                    e,
                    f,
                ),
                NonFinite,
            ),
            (
                "grad v NULL",
                janus_simulation_fluid_velocity_gradient(
                    sim,
                    1,
                    tx.as_ptr(),
                    ty.as_ptr(),
                    a,
                    b,
                    c,
                    null,
                    e,
                    f,
                ),
                NullPointer,
            ),
            (
                "du/dn NULL",
                janus_simulation_boundary_normal_derivative(sim, null),
                NullPointer,
            ),
            (
                "densities one of yx, yy",
                janus_simulation_densities(sim, n0, n1, null),
                InvalidParameter,
            ),
            (
                "local order NULL",
                janus_simulation_local_order(sim, a, null_mut()),
                NullPointer,
            ),
            (
                "local order no handle",
                janus_simulation_local_order(null_mut(), a, counts.as_mut_ptr()),
                NullPointer,
            ),
        ]
    };
    for (what, got, want) in cases {
        assert_eq!(got, want, "{what}");
    }
    assert!(
        out.iter().flatten().all(|&v| v == 7.0),
        "an output was written: {out:?}"
    );
    assert!(nodes.iter().all(|&v| v == 7.0) && counts == [7; 3] && energy == 7.0);
    let _ = n2;
    assert_bits(&observe(sim), &before);
    let mut back = [[0.0; 3]; 3];
    let [bx, by, bt] = &mut back;
    unsafe {
        janus_simulation_get_external_forces(sim, bx.as_mut_ptr(), by.as_mut_ptr(), bt.as_mut_ptr())
    };
    assert_bits(&back.concat(), &EXT.concat());
    unsafe { janus_simulation_free(sim) };

    // an effect that is off: the fields that need it refuse, naming it
    let mut o = options(1, false);
    o.hydrophobic = 0;
    let sim = create(&o);
    let cases = unsafe {
        [
            janus_simulation_boundary_normal_derivative(sim, n0),
            janus_simulation_densities(sim, n0, null, null),
            janus_simulation_densities(sim, null, n1, n2),
            janus_simulation_order_parameter_gradient(sim, 1, tx.as_ptr(), ty.as_ptr(), a, b, c),
            janus_simulation_fluid_velocity_gradient(
                sim,
                1,
                tx.as_ptr(),
                ty.as_ptr(),
                a,
                b,
                c,
                d,
                e,
                f,
            ),
        ]
    };
    assert_eq!(cases, [InvalidParameter; 5]);
    assert!(nodes.iter().all(|&v| v == 7.0));
    unsafe { janus_simulation_free(sim) };
}
