//! The building blocks far from the origin: one two-disk scene, shifted to
//! centres from 1e2 to 1e6 nm, evaluated at the nodes of its circles
//! (computed as `a + c (cos t, sin t)`, as a caller would) and at targets off
//! them; shared by the Rust-API test (`tests/far_from_origin.rs`) and the
//! C-ABI test (`capi/tests/far_from_origin.rs`), which pass their own
//! evaluation of each block.
//!
//! The bound. Every coordinate of the shifted scene (centres, nodes, targets)
//! is the origin's plus the shift, rounded: each within `eps/2 M` of the exact
//! value, `M` the largest coordinate magnitude. So every vector `t - a_j` a
//! block depends on differs from the origin's by at most `eps M` in each
//! component, `sqrt(2) eps M` in length, and a field `u` by at most
//! `sqrt(2) eps M max|grad u|`. `max|grad u|` is estimated at the origin by
//! forward differences (outward from the nearest circle and along it, so
//! that the difference never crosses a circle, where the double layers jump)
//! of step `h = 1e-5`: the bound asserted is `4 eps M G + 4 N eps U`, with
//! `G` that estimate (times `4 / sqrt(2)`, room for the difference
//! underestimating the largest slope between the two points), and `4 N eps
//! U` the round-off of the evaluation itself (sums over `N` modes, `U` the
//! largest value of the component). A target on a circle taken for one
//! inside it gets the interior field, off by the density (order one here):
//! `1e6` times the bound at `M = 1e6`.

#![allow(dead_code)]

use core::f64::consts::PI;

/// Points per circle.
pub const N: usize = 16;

/// Disks and targets.
#[derive(Debug, Clone)]
pub struct Scene {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
    pub radius: Vec<f64>,
    pub tx: Vec<f64>,
    pub ty: Vec<f64>,
}

/// A block evaluated on a scene at its targets: every output component
/// (`component * m + k`), or the error's message.
pub type Block<'a> = &'a dyn Fn(&Scene) -> Result<Vec<f64>, String>;

const CENTRES: [(f64, f64); 2] = [(-1.6, 0.3), (1.5, -0.2)];
const RADII: [f64; 2] = [1.25, 1.0];
const THETAS: [f64; 2] = [0.4, -1.1];
/// Targets off the circles, relative to the shift: in the gap, beside, far.
const OFF: [(f64, f64); 4] = [(-0.05, 0.05), (0.0, 2.5), (-1.6, 1.925), (4.0, 1.0)];

/// The shifts tried: about 1e2, 1e3, 1e4, 1e5 and 1e6 nm from the origin, in
/// several directions; the last puts coordinates within 1 nm of the bound
/// `1e6`.
pub const SHIFTS: [(f64, f64); 6] = [
    (76.5, 64.4),
    (-857.0, 515.0),
    (-5885.0, -8085.0),
    (62160.0, -78330.0),
    (-6.0e5, 7.9e5),
    (999_995.0, -3.0),
];

/// The scene shifted by `(sx, sy)`: the nodes `a + c (cos t, sin t)`, `t =
/// theta + 2 pi k / N`, of both circles, then the targets off them.
pub fn scene((sx, sy): (f64, f64)) -> Scene {
    let x: Vec<f64> = CENTRES.iter().map(|c| sx + c.0).collect();
    let y: Vec<f64> = CENTRES.iter().map(|c| sy + c.1).collect();
    let (mut tx, mut ty) = (Vec::new(), Vec::new());
    for j in 0..2 {
        for k in 0..N {
            let t = THETAS[j] + 2.0 * PI * k as f64 / N as f64;
            tx.push(x[j] + RADII[j] * t.cos());
            ty.push(y[j] + RADII[j] * t.sin());
        }
    }
    for (ox, oy) in OFF {
        tx.push(sx + ox);
        ty.push(sy + oy);
    }
    Scene {
        x,
        y,
        theta: THETAS.to_vec(),
        radius: RADII.to_vec(),
        tx,
        ty,
    }
}

/// A smooth density on both circles, node `k` of disk `j` at `j N + k`
/// (`phase` varies it between components).
pub fn density(phase: f64) -> Vec<f64> {
    (0..2 * N)
        .map(|i| {
            let a = 2.0 * PI * (i % N) as f64 / N as f64 + phase;
            1.0 + 0.5 * a.cos() + 0.3 * (2.0 * a).sin() - 0.2 * (3.0 * a).cos()
        })
        .collect()
}

/// The largest forward-difference slope of every component at every target
/// of the scene at the origin (see the module doc).
fn slopes(block: Block, at_origin: &Scene, reference: &[f64]) -> Vec<f64> {
    const H: f64 = 1e-5;
    let m = at_origin.tx.len();
    let components = reference.len() / m;
    let mut slope = vec![0.0f64; components];
    for k in 0..m {
        let (px, py) = (at_origin.tx[k], at_origin.ty[k]);
        let j = (0..2)
            .min_by(|&a, &b| {
                let d = |j: usize| (px - at_origin.x[j]).hypot(py - at_origin.y[j]);
                d(a).total_cmp(&d(b))
            })
            .unwrap();
        let (rx, ry) = (px - at_origin.x[j], py - at_origin.y[j]);
        let r = rx.hypot(ry);
        let diffs: Vec<Vec<f64>> = [(rx / r, ry / r), (-ry / r, rx / r)]
            .iter()
            .map(|&(ex, ey)| {
                let mut moved = at_origin.clone();
                moved.tx = vec![px + H * ex];
                moved.ty = vec![py + H * ey];
                let v = block(&moved).expect("a point beside a target");
                (0..components)
                    .map(|c| (v[c] - reference[c * m + k]) / H)
                    .collect()
            })
            .collect();
        for (c, s) in slope.iter_mut().enumerate() {
            *s = s.max(diffs[0][c].hypot(diffs[1][c]));
        }
    }
    slope
}

/// Checks `block` at every shift against the origin within the module doc's
/// bound, and its refusal of a scene beyond `|v| <= 1e6`.
pub fn check(name: &str, block: Block) {
    let at_origin = scene((0.0, 0.0));
    let reference = block(&at_origin).unwrap_or_else(|e| panic!("{name} at the origin: {e}"));
    let m = at_origin.tx.len();
    let slope = slopes(block, &at_origin, &reference);
    for shift in SHIFTS {
        let far = scene(shift);
        let magnitude = [&far.x, &far.y, &far.tx, &far.ty]
            .iter()
            .flat_map(|v| v.iter())
            .fold(0.0f64, |a, v| a.max(v.abs()));
        let values = block(&far).unwrap_or_else(|e| panic!("{name} at {shift:?}: {e}"));
        for (c, g) in slope.iter().enumerate() {
            let values = &values[c * m..(c + 1) * m];
            let want = &reference[c * m..(c + 1) * m];
            let largest = want.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let bound = 4.0 * f64::EPSILON * (magnitude * g + N as f64 * largest);
            for k in 0..m {
                let err = (values[k] - want[k]).abs();
                assert!(
                    err <= bound,
                    "{name} at {shift:?}, component {c}, target {k}: {} vs {} at the origin, \
                     error {err:e} > bound {bound:e}",
                    values[k],
                    want[k]
                );
            }
        }
    }
    for (what, beyond) in [
        ("disks", beyond_range(true)),
        ("targets", beyond_range(false)),
    ] {
        let message = match block(&beyond) {
            Ok(_) => panic!("{name}: {what} beyond 1e6 nm accepted"),
            Err(message) => message,
        };
        assert!(
            message.contains("outside [-1e6, 1e6]"),
            "{name}, {what} beyond 1e6 nm: {message}"
        );
    }
}

/// The scene just beyond the range: all of it (`disks`), or its disks within
/// and one target at `x = 1e6 + 1` nm.
fn beyond_range(disks: bool) -> Scene {
    let mut s = scene((999_995.0, -3.0));
    match disks {
        true => s.x.iter_mut().for_each(|x| *x += 5.0),
        false => s.tx[2 * N + 3] = 1e6 + 1.0,
    }
    s
}
