//! Moving, turning or relabelling the whole configuration (and its
//! background flow) moves, turns or relabels the rigid velocities, to
//! round-off: the discretisation is attached to the particles.

mod stokes_common;

use stokes_common::*;

const N: usize = 16;

fn close(a: &[[f64; 3]], b: &[[f64; 3]]) {
    let e = rel_err(a, b);
    assert!(e <= 1e-12, "relative difference {e:e}");
}

#[test]
fn translation() {
    let base = cluster();
    let want = solve(&base, N, Some(&taylor_green)).v;
    let (dx, dy) = (7.3, -4.1);
    let mut moved = base.clone();
    moved.x.iter_mut().for_each(|x| *x += dx);
    moved.y.iter_mut().for_each(|y| *y += dy);
    let flow = |x: f64, y: f64| taylor_green(x - dx, y - dy);
    close(&solve(&moved, N, Some(&flow)).v, &want);
}

#[test]
fn rotation() {
    let base = cluster();
    let want = solve(&base, N, Some(&taylor_green)).v;
    let beta: f64 = 0.83;
    let (s, c) = beta.sin_cos();
    let turn = |x: f64, y: f64| [c * x - s * y, s * x + c * y];
    let mut turned = base.clone();
    for i in 0..base.len() {
        [turned.x[i], turned.y[i]] = turn(base.x[i], base.y[i]);
        [turned.fx[i], turned.fy[i]] = turn(base.fx[i], base.fy[i]);
        turned.theta[i] += beta;
    }
    // u'(x) = Q u(Q^T x)
    let flow = |x: f64, y: f64| {
        let [u, v] = taylor_green(c * x + s * y, -s * x + c * y);
        turn(u, v)
    };
    let got = solve(&turned, N, Some(&flow)).v;
    let want: Vec<[f64; 3]> = want
        .iter()
        .map(|&[u, v, w]| {
            let [u, v] = turn(u, v);
            [u, v, w]
        })
        .collect();
    close(&got, &want);
}

#[test]
fn permutation() {
    let base = cluster();
    let want = solve(&base, N, Some(&taylor_green)).v;
    let perm = [3, 0, 5, 1, 4, 2];
    let mut p = base.clone();
    for (new, &old) in perm.iter().enumerate() {
        for (dst, src) in [
            (&mut p.x, &base.x),
            (&mut p.y, &base.y),
            (&mut p.theta, &base.theta),
            (&mut p.fx, &base.fx),
            (&mut p.fy, &base.fy),
            (&mut p.torque, &base.torque),
        ] {
            dst[new] = src[old];
        }
    }
    let got = solve(&p, N, Some(&taylor_green)).v;
    let want: Vec<[f64; 3]> = perm.iter().map(|&old| want[old]).collect();
    close(&got, &want);
}
