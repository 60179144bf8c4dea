//! `gmres` takes all its storage from the caller's workspace: a counting
//! global allocator sees no allocation during a converging solve, a restarted
//! one, or one that fails to converge.

mod counting;

use counting::allocations;
use janus::solve::{gmres, gmres_scratch, FnOp, GmresParams};
use janus::Error;

#[test]
fn gmres_allocates_nothing() {
    let n = 64;
    // A tridiagonal nonsymmetric operator 3 I + shift up - 0.5 shift down.
    let apply = |out: &mut [f64], x: &[f64]| {
        for i in 0..n {
            let up = if i + 1 < n { x[i + 1] } else { 0.0 };
            let down = if i > 0 { x[i - 1] } else { 0.0 };
            out[i] = 3.0 * x[i] + up - 0.5 * down;
        }
    };
    let b: Vec<f64> = (0..n).map(|i| 1.0 + (i % 7) as f64).collect();
    let converging = GmresParams::default();
    let restarted = GmresParams {
        restart: 4,
        ..converging
    };
    let failing = GmresParams {
        max_iters: 3,
        ..converging
    };
    // The counter sees an allocation made here.
    let probe = allocations();
    drop(std::hint::black_box(Vec::<f64>::with_capacity(1)));
    assert_eq!(allocations() - probe, 1);
    for (params, converges) in [(converging, true), (restarted, true), (failing, false)] {
        let mut op = FnOp { dim: n, f: apply };
        let mut x = vec![0.0; n];
        let mut work = vec![0.0; gmres_scratch(n, params.restart)];
        let before = allocations();
        let result = gmres(&mut op, &b, &mut x, &params, &mut work);
        assert_eq!(allocations() - before, 0, "{params:?}: {result:?}");
        match result {
            Ok(info) => assert!(converges && info.residual <= params.tol),
            Err(e) => {
                assert!(!converges && matches!(e, Error::NoConvergence { iterations: 3, .. }))
            }
        }
    }
}
