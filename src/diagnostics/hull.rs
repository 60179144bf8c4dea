//! Convex hull of points in the plane by Andrew's monotone chain: sort the
//! points by `(x, y)`, then build the lower and the upper chain, popping
//! every vertex that does not make a strict left turn.

use alloc::vec::Vec;

/// `(q - p) x (r - p)`: positive when `p, q, r` turn left.
fn cross(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> f64 {
    (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
}

/// Vertices of the convex hull of the (finite) points `(x[k], y[k])`, in
/// counter-clockwise order, without collinear or repeated vertices. One
/// distinct point gives one vertex, collinear points their two ends.
pub fn convex_hull(x: &[f64], y: &[f64]) -> Vec<[f64; 2]> {
    let mut points: Vec<[f64; 2]> = x.iter().zip(y).map(|(&a, &b)| [a, b]).collect();
    points.sort_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let mut hull = chain(points.iter().copied());
    hull.pop();
    let mut upper = chain(points.iter().rev().copied());
    upper.pop();
    hull.append(&mut upper);
    hull
}

/// One monotone chain through sorted points: keeps only strict left turns.
/// It ends at the last point, which starts the other chain.
fn chain(points: impl Iterator<Item = [f64; 2]>) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::new();
    for p in points {
        while out.len() >= 2 && cross(out[out.len() - 2], out[out.len() - 1], p) <= 0.0 {
            out.pop();
        }
        out.push(p);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostics::polygon::signed_area;

    #[test]
    fn square_with_interior_and_edge_points() {
        let x = [0.0, 2.0, 2.0, 0.0, 1.0, 1.0, 2.0, 0.5];
        let y = [0.0, 0.0, 2.0, 2.0, 1.0, 0.0, 1.0, 1.5];
        let hull = convex_hull(&x, &y);
        assert_eq!(hull, [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]);
        assert_eq!(signed_area(&hull), 4.0);
    }

    #[test]
    fn degenerate_sets() {
        assert_eq!(convex_hull(&[], &[]), Vec::<[f64; 2]>::new());
        assert_eq!(convex_hull(&[1.0, 1.0], &[2.0, 2.0]), [[1.0, 2.0]]);
        let hull = convex_hull(&[0.0, 3.0, 1.0, 2.0], &[0.0, 3.0, 1.0, 2.0]);
        assert_eq!(hull, [[0.0, 0.0], [3.0, 3.0]]);
    }

    #[test]
    fn points_on_a_circle_are_all_vertices() {
        let n = 25;
        let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|k| libm::sincos(2.0 * core::f64::consts::PI * (7 * k % n) as f64 / n as f64))
            .map(|(s, c)| (c, s))
            .unzip();
        let hull = convex_hull(&x, &y);
        assert_eq!(hull.len(), n);
        assert!(signed_area(&hull) > 0.0);
    }
}
