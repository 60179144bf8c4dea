//! A step allocates nothing, for a handle on the heap and one in caller
//! memory, with one and with two threads. The library's allocator counts
//! every allocation on every thread; this binary holds one test so that
//! nothing else allocates meanwhile. The step's parts, the external forces
//! and the fields at the nodes allocate nothing either.

mod common;

use common::*;
use janus::*;
use std::ptr::null_mut;

#[test]
fn steps_allocate_nothing() {
    for threads in [1, 2] {
        let o = options(threads, true);
        let heap = create(&o);
        let mut bytes = 0;
        assert_eq!(
            unsafe { janus_simulation_workspace_size(&params(), &o, 3, &mut bytes) },
            janus_status::Ok
        );
        let mut memory = vec![0u8; bytes];
        let (s, carved) = try_create_in(&o, memory.as_mut_ptr(), bytes);
        assert_eq!(s, janus_status::Ok);
        let mut report = sized();
        assert_eq!(
            unsafe { janus_step_report_default(&mut report) },
            janus_status::Ok
        );
        for sim in [heap, carved] {
            step(sim); // the first step may warm the pool up
            let before = janus::arena::allocations();
            for _ in 0..200 {
                assert_eq!(
                    unsafe { janus_simulation_step(sim, 1e-4, &mut report) },
                    janus_status::Ok
                );
            }
            let during = janus::arena::allocations() - before;
            assert_eq!(
                during, 0,
                "{threads} threads: {during} allocations in 200 steps"
            );
            assert!(report.mobility_iterations > 0 && report.hydrophobic_iterations > 0);

            // A checkpoint round trip allocates nothing either.
            let (mut x, mut y, mut t) = ([0.0; 3], [0.0; 3], [0.0; 3]);
            let (mut vx, mut vy, mut om) = ([0.0; 3], [0.0; 3], [0.0; 3]);
            let (mut time, mut steps, mut has, mut dt) = (0.0, 0i64, 0i64, 0.0);
            let before = janus::arena::allocations();
            let got = unsafe {
                janus_simulation_get_state(
                    sim,
                    &mut time,
                    &mut steps,
                    x.as_mut_ptr(),
                    y.as_mut_ptr(),
                    t.as_mut_ptr(),
                    &mut has,
                    &mut dt,
                    vx.as_mut_ptr(),
                    vy.as_mut_ptr(),
                    om.as_mut_ptr(),
                )
            };
            let set = unsafe {
                janus_simulation_set_state(
                    sim,
                    time,
                    steps,
                    x.as_ptr(),
                    y.as_ptr(),
                    t.as_ptr(),
                    has,
                    dt,
                    vx.as_ptr(),
                    vy.as_ptr(),
                    om.as_ptr(),
                )
            };
            assert_eq!((got, set), (janus_status::Ok, janus_status::Ok));
            assert_eq!(has, 1);
            assert_eq!(
                janus::arena::allocations() - before,
                0,
                "get/set state allocated"
            );
            parts_allocate_nothing(sim, threads);
        }
        unsafe {
            janus_simulation_free(heap);
            janus_simulation_free(carved);
        }
    }
}

/// The parts' and the per-node fields' entries on `sim` allocate nothing.
fn parts_allocate_nothing(sim: *mut janus_simulation, threads: i64) {
    let ext = [[0.5; 3], [-0.25; 3], [0.125; 3]];
    let (mut f, mut v) = ([[0.0; 3]; 3], [[0.0; 3]; 3]);
    let (mut e, mut info) = (0.0, common::sized());
    assert_eq!(
        unsafe { janus_gmres_info_default(&mut info) },
        janus_status::Ok
    );
    let mut nodes = vec![0.0; 3 * 3 * 16];
    let (mut s2, mut near) = ([0.0; 3], [0i64; 3]);
    let (tx, ty) = ([20.0, -20.0, 0.0], [0.0, 5.0, -30.0]);
    let before = janus::arena::allocations();
    let [fx, fy, ft] = &mut f;
    let [vx, vy, om] = &mut v;
    let (fx, fy, ft) = (fx.as_mut_ptr(), fy.as_mut_ptr(), ft.as_mut_ptr());
    let (vx, vy, om) = (vx.as_mut_ptr(), vy.as_mut_ptr(), om.as_mut_ptr());
    let p = nodes.as_mut_ptr();
    let statuses = unsafe {
        [
            janus_simulation_set_external_forces(
                sim,
                ext[0].as_ptr(),
                ext[1].as_ptr(),
                ext[2].as_ptr(),
            ),
            janus_simulation_get_external_forces(sim, vx, vy, om),
            janus_simulation_hydrophobic_forces(sim, fx, fy, ft, &mut e, &mut info),
            janus_simulation_repulsion_forces(sim, fx, fy, ft, &mut e),
            janus_simulation_mobility(sim, fx, fy, ft, vx, vy, om, &mut info),
            janus_simulation_step(sim, 1e-4, null_mut()),
            janus_simulation_boundary_normal_derivative(sim, p),
            janus_simulation_densities(sim, p, p.add(48), p.add(96)),
            janus_simulation_local_order(sim, s2.as_mut_ptr(), near.as_mut_ptr()),
            janus_simulation_order_parameter_gradient(sim, 3, tx.as_ptr(), ty.as_ptr(), vx, vy, om),
            janus_simulation_fluid_velocity_gradient(
                sim,
                3,
                tx.as_ptr(),
                ty.as_ptr(),
                fx,
                fy,
                vx,
                vy,
                om,
                ft,
            ),
            janus_simulation_order_parameter(sim, 3, tx.as_ptr(), ty.as_ptr(), vx),
            janus_simulation_fluid_velocity(sim, 3, tx.as_ptr(), ty.as_ptr(), vx, vy),
        ]
    };
    let during = janus::arena::allocations() - before;
    assert_eq!(statuses, [janus_status::Ok; 13]);
    assert_eq!(
        during, 0,
        "{threads} threads: {during} allocations in the parts"
    );
}
