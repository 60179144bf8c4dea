//! Convex hull of points in the plane by Andrew's monotone chain: sort the
//! points by `(x, y)`, then build the lower and the upper chain, popping
//! every vertex that does not make a strict left turn.

use alloc::vec::Vec;

use crate::buffer::with_room;
use crate::Error;

/// `(q - p) x (r - p)`: positive when `p, q, r` turn left.
fn cross(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> f64 {
    (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
}

/// Vertices of the convex hull of the (finite) points `(x[k], y[k])`, in
/// counter-clockwise order, without collinear or repeated vertices. One
/// distinct point gives one vertex, collinear points their two ends.
/// Allocates one buffer of [`hull_room`] vertices, fallibly, and returns it
/// ([`convex_hull_in`] with the caller's buffer allocates nothing).
pub fn convex_hull(x: &[f64], y: &[f64]) -> Result<Vec<[f64; 2]>, Error> {
    let mut buffer = with_room(hull_room(x.len().min(y.len())))?;
    let sorted = convex_hull_in(x, y, &mut buffer)?.len();
    // The hull follows the sorted points: moved to the front in place.
    let start = buffer.len() - sorted;
    buffer.drain(..start);
    Ok(buffer)
}

/// The vertices [`convex_hull_in`] needs room for, for `n` points: `3 n`
/// (the sorted points, then the two chains of at most `n` each); `None` on
/// overflow.
pub fn hull_room(n: usize) -> Option<usize> {
    n.checked_mul(3)
}

/// [`convex_hull`] into `buffer` (its capacity at least [`hull_room`] of the
/// points, else `WorkspaceTooSmall`): the points are sorted at its front,
/// the hull follows them and is returned. Allocates nothing.
pub fn convex_hull_in<'a>(
    x: &[f64],
    y: &[f64],
    buffer: &'a mut Vec<[f64; 2]>,
) -> Result<&'a [[f64; 2]], Error> {
    let n = x.len().min(y.len());
    let needed = hull_room(n).ok_or(Error::OutOfMemory { bytes: None })?;
    if buffer.capacity() < needed {
        return Err(Error::WorkspaceTooSmall {
            needed,
            given: buffer.capacity(),
        });
    }
    buffer.clear();
    buffer.extend(x.iter().zip(y).map(|(&a, &b)| [a, b]));
    // Points equal in both keys are equal bit for bit: their order is moot.
    buffer.sort_unstable_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])));
    buffer.dedup();
    let m = buffer.len();
    if m < 3 {
        buffer.extend_from_within(..);
        return Ok(&buffer[m..]);
    }
    // Each chain has at most `m` vertices: pushing never reallocates.
    chain(buffer, 0..m);
    buffer.pop();
    chain(buffer, (0..m).rev());
    buffer.pop();
    Ok(&buffer[m..])
}

/// Appends to `buffer` one monotone chain through the sorted points
/// `buffer[k]`, `k` from `order` (all before the chain's start): keeps only
/// strict left turns. It ends at the last point, which starts the other
/// chain.
fn chain(buffer: &mut Vec<[f64; 2]>, order: impl Iterator<Item = usize>) {
    let base = buffer.len();
    for k in order {
        let p = buffer[k];
        while buffer.len() >= base + 2
            && cross(buffer[buffer.len() - 2], buffer[buffer.len() - 1], p) <= 0.0
        {
            buffer.pop();
        }
        buffer.push(p);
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
