//! Two disks near contact (gap 0.05 nm): convergence in N, and the symmetry
//! of a pair pushed together along its line of centres.

mod stokes_common;

use stokes_common::*;

#[test]
fn near_contact_pair_converges() {
    let mut scene = pair(0.05, [0.4, -1.9]);
    // forces with a transverse part, and torques, so every velocity is nonzero
    scene.fy = vec![0.3, 0.5];
    scene.torque = vec![0.2, -0.7];
    let ns = [16, 24, 32, 48, 64, 80, 96, 112, 128, 160, 192, 256];
    // the rate is rho^N with rho = p / c = 0.819, p = d/2 - sqrt(d^2/4 - c^2) the
    // limit point of the images of one disk in the other
    let reference = solve(&scene, 320, None);
    println!("pair at gap 0.05: error vs N = 320");
    println!("{:>5} {:>12} {:>6}", "N", "rel. error", "iters");
    let mut errors = Vec::new();
    for n in ns {
        let m = solve(&scene, n, None);
        let e = rel_err(&m.v, &reference.v);
        println!("{n:>5} {e:>12.2e} {:>6}", m.info.iterations);
        errors.push(e);
    }
    // doubling N at least halves the error, until round-off
    let at = |n: usize| errors[ns.iter().position(|&m| m == n).unwrap()];
    for n in [16, 24, 32, 48, 64, 96, 128] {
        let (e, e2) = (at(n), at(2 * n));
        assert!(e2 < 0.5 * e || e2 < 1e-13, "N = {n}: {e:e}, 2N: {e2:e}");
    }
    let needed = ns
        .iter()
        .zip(&errors)
        .find(|(_, &e)| e <= 1e-6)
        .map(|(n, _)| *n);
    println!("N needed for 1e-6: {needed:?}");
    assert!(needed.is_some());
}

#[test]
fn pair_pushed_together_moves_symmetrically() {
    // directors related by the half turn about the midpoint: the discrete
    // problem has that symmetry too, so to round-off the translations are
    // opposite and the spins equal, even where N is far too small
    // Round-off is relative to the single-disk mobility: near contact the
    // velocities (0.0008) are a small difference of terms of that size (0.022).
    let s0 = (0.5 - C.ln()) / (4.0 * std::f64::consts::PI);
    let m = solve(&pair(0.05, [0.4, 0.4 + std::f64::consts::PI]), 64, None);
    let [a, b] = [m.v[0], m.v[1]];
    assert!(a[0] > 0.0, "the disks move towards each other: {a:?}");
    assert!((a[0] + b[0]).abs() <= 1e-12 * s0, "{a:?} {b:?}");
    assert!((a[1] + b[1]).abs() <= 1e-12 * s0, "{a:?} {b:?}");
    assert!((a[2] - b[2]).abs() <= 1e-12 * s0, "{a:?} {b:?}");
    // arbitrary directors, converged N (error 3e-13 at N = 192): the mirror
    // symmetry about the line of centres holds too, no drift and no spin
    let m = solve(&pair(0.05, [0.4, -1.9]), 192, None);
    let [a, b] = [m.v[0], m.v[1]];
    assert!((a[0] + b[0]).abs() <= 1e-12 * s0, "{a:?} {b:?}");
    for q in 1..3 {
        assert!(a[q].abs().max(b[q].abs()) <= 1e-12 * s0, "{a:?} {b:?}");
    }
}
