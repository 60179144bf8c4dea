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
//!
//! With a hard core of gap `g >= 0` (the thermal step's
//! [`crate::Params::contact_gap`]) the pair *comes within* `g` when
//!
//! ```text
//! |d(t*)| <= c_i + c_j   or   |d(t*)| < min(c_i + c_j + g, |d_0|):
//! ```
//!
//! it overlaps, or it approaches closer than the gap `g` — a pair that
//! starts within `g` may stay or move apart but not come closer. At `g = 0`
//! the second condition implies the first: the overlap check.

use core::ops::ControlFlow;

use super::cells::Cells;
use super::Disks;
use crate::Error;

/// The first pair `(i, j)`, `i < j`, of `before` (centres at `t = 0`) that
/// overlaps or touches at some moment of the straight-line motion to the
/// centres `(x, y)` (at `t = 1`; the same radii). `None` when no pair does.
/// `O(Nb^2)`; allocates nothing. [`swept_overlap_in`] is the same in `O(Nb)`.
pub fn swept_overlap(before: &Disks, x: &[f64], y: &[f64]) -> Option<(usize, usize)> {
    swept_within(before, x, y, 0.0)
}

/// The first pair `(i, j)`, `i < j`, of `before` that comes within the gap
/// `gap` (module doc) during the straight-line motion to `(x, y)`; `None`
/// when no pair does. [`swept_overlap`] at `gap = 0`. `O(Nb^2)`; allocates
/// nothing. [`swept_within_in`] is the same in `O(Nb)`.
pub fn swept_within(before: &Disks, x: &[f64], y: &[f64], gap: f64) -> Option<(usize, usize)> {
    let n = before.len();
    (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .find(|&(i, j)| swept(before, x, y, gap, i, j))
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
    swept_within_in(before, x, y, 0.0, cells)
}

/// [`swept_within`] through `cells`, the same pair: as
/// [`swept_overlap_in`], the cells built for `2 max c + gap + 2 max |a' - a|`.
pub fn swept_within_in(
    before: &Disks,
    x: &[f64],
    y: &[f64],
    gap: f64,
    cells: &mut Cells,
) -> Result<Option<(usize, usize)>, Error> {
    let moved = (0..before.len()).fold(0.0, |m: f64, k| {
        m.max(libm::hypot(x[k] - before.x[k], y[k] - before.y[k]))
    });
    let range = 2.0 * (before.largest_radius() + moved) + gap;
    cells.build(before.x, before.y, range)?;
    let first = cells.pairs(before.x, before.y, |i, j| {
        match swept(before, x, y, gap, i, j) {
            true => ControlFlow::Break((i, j)),
            false => ControlFlow::Continue(()),
        }
    });
    Ok(match first {
        ControlFlow::Break(pair) => Some(pair),
        ControlFlow::Continue(()) => None,
    })
}

/// True when disks `i` and `j` come within `gap` (overlap or touch at
/// `gap = 0`) at some moment of the motion (module doc).
fn swept(before: &Disks, x: &[f64], y: &[f64], gap: f64, i: usize, j: usize) -> bool {
    let (d0x, d0y) = (before.x[i] - before.x[j], before.y[i] - before.y[j]);
    let (ex, ey) = (x[i] - x[j] - d0x, y[i] - y[j] - d0y);
    let ee = ex * ex + ey * ey;
    let t = match ee > 0.0 {
        true => (-(d0x * ex + d0y * ey) / ee).clamp(0.0, 1.0),
        false => 0.0,
    };
    let closest = libm::hypot(d0x + t * ex, d0y + t * ey);
    let contact = before.radius[i] + before.radius[j];
    closest <= contact || closest < (contact + gap).min(libm::hypot(d0x, d0y))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `check` of disk 0 at the origin and disk 1 at `from` (radii 1)
    /// moving to the centres `(x1, y1)`.
    fn moved<R>(
        from: [f64; 2],
        x1: [f64; 2],
        y1: [f64; 2],
        check: impl Fn(&Disks, &[f64], &[f64]) -> R,
    ) -> R {
        let (x, y, theta, radius) = ([0.0, from[0]], [0.0, from[1]], [0.0; 2], [1.0; 2]);
        let before = Disks {
            x: &x,
            y: &y,
            theta: &theta,
            radius: &radius,
        };
        check(&before, &x1, &y1)
    }

    /// Disk 1 (radius 1) jumps from x = 3 to x = -3 across disk 0 (radius 1)
    /// at the origin: apart at both ends, overlapping at t = 1/2. Stopping at
    /// x = 2.5 never overlaps; passing disk 0 sideways at a height of 2.5
    /// does not either, at 1.9 it does; only the relative motion counts.
    #[test]
    fn a_jump_through_a_neighbour_is_seen() {
        let sweep = |from: [f64; 2], to: [f64; 2], x0_to: f64| {
            moved(from, [x0_to, to[0]], [0.0, to[1]], swept_overlap)
        };
        assert_eq!(sweep([3.0, 0.0], [-3.0, 0.0], 0.0), Some((0, 1)));
        assert_eq!(sweep([3.0, 0.0], [2.5, 0.0], 0.0), None);
        assert_eq!(sweep([3.0, 0.0], [3.0, 0.0], 0.0), None);
        assert_eq!(sweep([3.0, 2.5], [-3.0, 2.5], 0.0), None);
        assert_eq!(sweep([3.0, 1.9], [-3.0, 1.9], 0.0), Some((0, 1)));
        assert_eq!(sweep([3.0, 0.0], [6.0, 0.0], 3.0), None);
        assert_eq!(sweep([3.0, 0.0], [-1.0, 0.0], 2.0), Some((0, 1)));
    }

    /// The hard core: disk 1 (radius 1) approaching disk 0 at the origin
    /// from x = 3 (gap 1) to 2.5 (gap 0.5) comes within a gap of 0.6, not
    /// of 0.4; passing sideways at a height of 2.3 comes within 0.5 on the
    /// way. From x = 2.3 (already within 0.5) it may stay or move apart, not
    /// approach; at gap 0 every case is the overlap check's.
    #[test]
    fn a_pair_may_not_approach_within_the_gap() {
        let within = |from: [f64; 2], to: [f64; 2], gap: f64| {
            moved(from, [0.0, to[0]], [0.0, to[1]], |before, x1, y1| {
                let found = swept_within(before, x1, y1, gap);
                if gap == 0.0 {
                    assert_eq!(found, swept_overlap(before, x1, y1));
                }
                found
            })
        };
        assert_eq!(within([3.0, 0.0], [2.5, 0.0], 0.6), Some((0, 1)));
        assert_eq!(within([3.0, 0.0], [2.5, 0.0], 0.4), None);
        assert_eq!(within([3.0, 2.3], [-3.0, 2.3], 0.5), Some((0, 1)));
        assert_eq!(within([3.0, 2.3], [-3.0, 2.3], 0.0), None);
        assert_eq!(within([2.3, 0.0], [2.3, 0.0], 0.5), None);
        assert_eq!(within([2.3, 0.0], [2.4, 0.0], 0.5), None);
        assert_eq!(within([2.3, 0.0], [2.2, 0.0], 0.5), Some((0, 1)));
        assert_eq!(within([2.3, 0.0], [2.2, 0.0], 0.0), None);
        assert_eq!(within([3.0, 0.0], [-3.0, 0.0], 0.0), Some((0, 1)));
    }
}
