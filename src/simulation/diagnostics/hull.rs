//! Convex hull of points in the plane by Andrew's monotone chain: sort the
//! points by `(x, y)`, then build the lower and the upper chain, popping
//! every vertex that does not make a strict left turn.

use alloc::vec::Vec;

use crate::buffer::filled;
use crate::Error;

/// `(q - p) x (r - p)`: positive when `p, q, r` turn left.
fn cross(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> f64 {
    (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
}

/// Vertices of the convex hull of the (finite) points `(x[k], y[k])`, in
/// counter-clockwise order, without collinear or repeated vertices. One
/// distinct point gives one vertex, collinear points their two ends.
/// Allocates one buffer of `2 len` vertices, fallibly (a sort in place).
pub fn convex_hull(x: &[f64], y: &[f64]) -> Result<Vec<[f64; 2]>, Error> {
    let mut points = filled(Some(x.len().min(y.len())), [0.0; 2])?;
    for (p, (&a, &b)) in points.iter_mut().zip(x.iter().zip(y)) {
        *p = [a, b];
    }
    // Points equal in both keys are equal bit for bit: their order is moot.
    points.sort_unstable_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])));
    points.dedup();
    if points.len() < 3 {
        return Ok(points);
    }
    // Each chain has at most `len` vertices: pushing never reallocates.
    let mut hull = filled(points.len().checked_mul(2), [0.0; 2])?;
    hull.clear();
    chain(points.iter().copied(), &mut hull);
    hull.pop();
    chain(points.iter().rev().copied(), &mut hull);
    hull.pop();
    Ok(hull)
}

/// Appends to `out` one monotone chain through sorted points: keeps only
/// strict left turns. It ends at the last point, which starts the other
/// chain.
fn chain(points: impl Iterator<Item = [f64; 2]>, out: &mut Vec<[f64; 2]>) {
    let base = out.len();
    for p in points {
        while out.len() >= base + 2 && cross(out[out.len() - 2], out[out.len() - 1], p) <= 0.0 {
            out.pop();
        }
        out.push(p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::diagnostics::polygon::signed_area;

    #[test]
    fn square_with_interior_and_edge_points() {
        let x = [0.0, 2.0, 2.0, 0.0, 1.0, 1.0, 2.0, 0.5];
        let y = [0.0, 0.0, 2.0, 2.0, 1.0, 0.0, 1.0, 1.5];
        let hull = convex_hull(&x, &y).unwrap();
        assert_eq!(hull, [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]);
        assert_eq!(signed_area(&hull), 4.0);
    }

    #[test]
    fn degenerate_sets() {
        assert_eq!(convex_hull(&[], &[]).unwrap(), Vec::<[f64; 2]>::new());
        assert_eq!(convex_hull(&[1.0, 1.0], &[2.0, 2.0]).unwrap(), [[1.0, 2.0]]);
        let hull = convex_hull(&[0.0, 3.0, 1.0, 2.0], &[0.0, 3.0, 1.0, 2.0]).unwrap();
        assert_eq!(hull, [[0.0, 0.0], [3.0, 3.0]]);
    }

    #[test]
    fn points_on_a_circle_are_all_vertices() {
        let n = 25;
        let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|k| libm::sincos(2.0 * core::f64::consts::PI * (7 * k % n) as f64 / n as f64))
            .map(|(s, c)| (c, s))
            .unzip();
        let hull = convex_hull(&x, &y).unwrap();
        assert_eq!(hull.len(), n);
        assert!(signed_area(&hull) > 0.0);
    }
}
