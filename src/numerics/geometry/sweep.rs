//! Overlap during a straight-line motion of disks (the swept check of a time
//! step).
//!
//! When disks `i` and `j` move linearly from centres `a_i, a_j` to `a_i',
//! a_j'` over `t in [0, 1]`, their centre difference is
//! `d(t) = d_0 + t e`, `d_0 = a_i - a_j`, `e = (a_i' - a_j') - d_0`, and
//!
//! ```text
//! min_{t in [0,1]} |d(t)| = |d(t*)|,   t* = clamp(-(d_0 . e) / (e . e), 0, 1)
//! ```
//!
//! (the minimum of a convex quadratic). The pair overlaps during the motion
//! when that minimum is at most `c_i + c_j`, although both end points may be
//! apart: a step that carries one disk through another.

use core::ops::ControlFlow;

use super::cells::Cells;
use super::Disks;
use crate::Error;

/// The first pair `(i, j)`, `i < j`, of `before` (centres at `t = 0`) that
/// overlaps or touches at some moment of the straight-line motion to the
/// centres `(x, y)` (at `t = 1`; the same radii). `None` when no pair does.
/// `O(Nb^2)`; allocates nothing. [`swept_overlap_in`] is the same in `O(Nb)`.
pub fn swept_overlap(before: &Disks, x: &[f64], y: &[f64]) -> Option<(usize, usize)> {
    let n = before.len();
    (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .find(|&(i, j)| swept(before, x, y, i, j))
}

/// [`swept_overlap`] through `cells` (room for the disks; finite centres),
/// the same pair. A pair that meets during the motion starts closer than
/// `c_i + c_j + |a_i' - a_i| + |a_j' - a_j|` (`|d_0| <= |d(t*)| + t* |e|`),
/// so the cells are built on the starting centres for
/// `2 max c + 2 max |a' - a|`. `O(Nb)` while the largest displacement is of
/// the order of the spacing. Errors: those of [`Cells::build`].
pub fn swept_overlap_in(
    before: &Disks,
    x: &[f64],
    y: &[f64],
    cells: &mut Cells,
) -> Result<Option<(usize, usize)>, Error> {
    let moved = (0..before.len()).fold(0.0, |m: f64, k| {
        m.max(libm::hypot(x[k] - before.x[k], y[k] - before.y[k]))
    });
    cells.build(before.x, before.y, 2.0 * (before.largest_radius() + moved))?;
    let first = cells.pairs(before.x, before.y, |i, j| match swept(before, x, y, i, j) {
        true => ControlFlow::Break((i, j)),
        false => ControlFlow::Continue(()),
    });
    Ok(match first {
        ControlFlow::Break(pair) => Some(pair),
        ControlFlow::Continue(()) => None,
    })
}

/// True when disks `i` and `j` overlap or touch at some moment of the
/// motion (module doc).
fn swept(before: &Disks, x: &[f64], y: &[f64], i: usize, j: usize) -> bool {
    let (d0x, d0y) = (before.x[i] - before.x[j], before.y[i] - before.y[j]);
    let (ex, ey) = (x[i] - x[j] - d0x, y[i] - y[j] - d0y);
    let ee = ex * ex + ey * ey;
    let t = match ee > 0.0 {
        true => (-(d0x * ex + d0y * ey) / ee).clamp(0.0, 1.0),
        false => 0.0,
    };
    let closest = libm::hypot(d0x + t * ex, d0y + t * ey);
    closest <= before.radius[i] + before.radius[j]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Disk 1 (radius 1) jumps from x = 3 to x = -3 across disk 0 (radius 1)
    /// at the origin: apart at both ends, overlapping at t = 1/2. Stopping at
    /// x = 2.5 never overlaps; passing disk 0 sideways at a height of 2.5
    /// does not either, at 1.9 it does; only the relative motion counts.
    #[test]
    fn a_jump_through_a_neighbour_is_seen() {
        let sweep = |from: [f64; 2], to: [f64; 2], x0_to: f64| {
            let (x, y, theta, radius) = ([0.0, from[0]], [0.0, from[1]], [0.0; 2], [1.0; 2]);
            let before = Disks {
                x: &x,
                y: &y,
                theta: &theta,
                radius: &radius,
            };
            swept_overlap(&before, &[x0_to, to[0]], &[0.0, to[1]])
        };
        assert_eq!(sweep([3.0, 0.0], [-3.0, 0.0], 0.0), Some((0, 1)));
        assert_eq!(sweep([3.0, 0.0], [2.5, 0.0], 0.0), None);
        assert_eq!(sweep([3.0, 0.0], [3.0, 0.0], 0.0), None);
        assert_eq!(sweep([3.0, 2.5], [-3.0, 2.5], 0.0), None);
        assert_eq!(sweep([3.0, 1.9], [-3.0, 1.9], 0.0), Some((0, 1)));
        assert_eq!(sweep([3.0, 0.0], [6.0, 0.0], 3.0), None);
        assert_eq!(sweep([3.0, 0.0], [-1.0, 0.0], 2.0), Some((0, 1)));
    }
}
