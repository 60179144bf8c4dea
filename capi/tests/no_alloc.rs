//! A step allocates nothing, for a handle on the heap and one in caller
//! memory, with one and with two threads. The library's allocator counts
//! every allocation on every thread; this binary holds one test so that
//! nothing else allocates meanwhile.

mod common;

use common::*;
use janus::*;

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
        }
        unsafe {
            janus_simulation_free(heap);
            janus_simulation_free(carved);
        }
    }
}
