//! A borrowed view of `Nb` disks as separate coordinate arrays (the layout the
//! C ABI uses too), and the checks every solver runs before touching them.

use core::ops::ControlFlow;

use super::cells::Cells;
use crate::check::{all_within, finite_result};
use crate::Error;

/// The valid range of every coordinate (centres, targets: nm) and director
/// angle (radians), `|v| <= 1e6`. Why: a coordinate is rounded to
/// `|v| eps = 1.1e-10` nm (radians) at the bound, 1e-7 of the smallest
/// radius and far below the gaps any resolution resolves, so pair distances
/// and fields keep their accuracy; squared distances cannot overflow and a
/// step that leaves the range is refused instead of drifting towards
/// infinity.
pub const COORDINATES: (f64, f64) = (-1e6, 1e6);
/// [`COORDINATES`] in words, for errors.
pub const COORDINATE_RANGE: &str = "[-1e6, 1e6]";

/// The valid range of a radius, nm: `[1e-3, 1e3]`. Why: with coordinates
/// within [`COORDINATES`] their rounding stays below 1e-7 of every radius;
/// the paper's radius is 1.25 nm, and the free-draining mobility
/// `(1/2 - ln c)` and the Stokeslet's `log` (which fix 1 nm as the unit) stay
/// of order one.
pub const RADII: (f64, f64) = (1e-3, 1e3);
/// [`RADII`] in words, for errors.
pub const RADIUS_RANGE: &str = "[1e-3, 1e3] nm";

/// Units of `eps |coordinates|` within which a point's distance from a
/// circle's centre counts as equal to its radius (see [`strictly_inside`]). Why 16:
/// a node computed as `a + c (cos t, sin t)` is off the exact circle by at
/// most `sqrt(2) (1.5 c + 0.5 M) eps` (`cos`, `sin` within one ulp, the
/// product and the sum rounded once each; `M = max(|a|, |t|, c)` in the max
/// norm), and `hypot(t - a)` adds at most `1.7 eps c`: at most `4.6 eps M`
/// in all. 16 leaves room for a few more roundings of the same size (a node
/// turned by the director first, say) and still lies 1e-7 of the smallest
/// radius below any distance a resolution resolves.
pub const ON_CIRCLE_ULPS: f64 = 16.0;

/// The half-width of the band around the circle of centre `(cx, cy)` and
/// radius `radius` in which `(px, py)` counts as on it:
/// `16 eps max(|cx|, |cy|, |px|, |py|, radius)` ([`ON_CIRCLE_ULPS`]), the
/// rounding of the coordinates, relative to their magnitude (not absolute,
/// not relative to the radius alone: a circle centred at 1e6 nm carries
/// `1e6 eps` of rounding whatever its radius).
pub fn on_circle_band(px: f64, py: f64, cx: f64, cy: f64, radius: f64) -> f64 {
    let magnitude = [cx, cy, px, py]
        .iter()
        .fold(radius.abs(), |m, v| m.max(v.abs()));
    ON_CIRCLE_ULPS * f64::EPSILON * magnitude
}

/// True if `(px, py)` lies inside the circle of centre `(cx, cy)` and radius
/// `radius` by more than the rounding of the coordinates:
/// `|p - a| < c - 16 eps max(|a|, |p|, c)` ([`on_circle_band`]). A point
/// on the circle to that rounding, `| |p - a| - c | <= 16 eps max(|a|, |p|,
/// c)`, counts as outside (the layer potentials give it the exterior
/// limit).
pub fn strictly_inside(px: f64, py: f64, cx: f64, cy: f64, radius: f64) -> bool {
    let distance = libm::hypot(px - cx, py - cy);
    distance < radius - on_circle_band(px, py, cx, cy, radius)
}

/// `Nb` disks: centres `(x[i], y[i])`, director angles `theta[i]`, radii
/// `radius[i]`. All slices have the same length.
#[derive(Debug, Clone, Copy)]
pub struct Disks<'a> {
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub theta: &'a [f64],
    pub radius: &'a [f64],
}

impl Disks<'_> {
    /// Number of disks.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True when there are no disks.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Position of node `k` of `n` on disk `i`, given the node angle tables.
    pub fn node(&self, i: usize, cos_k: f64, sin_k: f64) -> [f64; 2] {
        let (s, c) = libm::sincos(self.theta[i]);
        let r = self.radius[i];
        [
            self.x[i] + r * (c * cos_k - s * sin_k),
            self.y[i] + r * (s * cos_k + c * sin_k),
        ]
    }

    /// Checks lengths, finiteness, coordinates and angles within
    /// [`COORDINATES`], radii positive and within [`RADII`], and that no two
    /// disks overlap or touch (the first such pair `(i, j)`, `i < j`, in
    /// lexicographic order). `O(Nb^2)`: [`Disks::validate_in`] is the same
    /// check in `O(Nb)`.
    pub fn validate(&self) -> Result<(), Error> {
        self.validate_values()?;
        let n = self.len();
        for i in 0..n {
            for j in i + 1..n {
                if self.gap(i, j) <= 0.0 {
                    return Err(Error::Overlap { i, j });
                }
            }
        }
        Ok(())
    }

    /// [`Disks::validate`] with the overlap scan through `cells` (room for
    /// the disks; rebuilt here for pairs closer than `2 max c`, which every
    /// overlapping pair is): the same result, in `O(Nb)`.
    pub fn validate_in(&self, cells: &mut Cells) -> Result<(), Error> {
        self.validate_values()?;
        cells.build(self.x, self.y, 2.0 * self.largest_radius())?;
        let first = cells.pairs(self.x, self.y, |i, j| match self.gap(i, j) <= 0.0 {
            true => ControlFlow::Break(Error::Overlap { i, j }),
            false => ControlFlow::Continue(()),
        });
        match first {
            ControlFlow::Break(e) => Err(e),
            ControlFlow::Continue(()) => Ok(()),
        }
    }

    /// The larger side of the bounding box of the centres (`-inf` for no
    /// disks).
    pub fn extent(&self) -> f64 {
        let span = |v: &[f64]| {
            let (lo, hi) = v
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &a| {
                    (lo.min(a), hi.max(a))
                });
            hi - lo
        };
        span(self.x).max(span(self.y))
    }

    /// The largest radius (0 for no disks).
    pub fn largest_radius(&self) -> f64 {
        self.radius.iter().fold(0.0, |m: f64, &r| m.max(r))
    }

    /// Every check of [`Disks::validate`] but the overlaps.
    fn validate_values(&self) -> Result<(), Error> {
        let n = self.x.len();
        if n == 0 {
            return Err(Error::NoParticles);
        }
        for s in [self.y, self.theta, self.radius] {
            if s.len() != n {
                return Err(Error::LengthMismatch {
                    expected: n,
                    found: s.len(),
                });
            }
        }
        for (what, s) in [("x", self.x), ("y", self.y), ("theta", self.theta)] {
            all_within(what, s, COORDINATES, COORDINATE_RANGE)?;
        }
        finite_result("radius", self.radius)?;
        if let Some(index) = self.radius.iter().position(|&r| r <= 0.0) {
            return Err(Error::NonPositive {
                what: "radius",
                index,
            });
        }
        all_within("radius", self.radius, RADII, RADIUS_RANGE)
    }

    /// The first disk that strictly contains `(px, py)`, if any.
    pub fn containing(&self, px: f64, py: f64) -> Option<usize> {
        (0..self.len()).find(|&j| strictly_inside(px, py, self.x[j], self.y[j], self.radius[j]))
    }

    /// The smallest surface-to-surface gap over all pairs (infinite for one
    /// disk). `O(Nb^2)`: [`Disks::min_gap_in`] is the same in `O(Nb)`.
    pub fn min_gap(&self) -> f64 {
        gap_of(self.closest_pair())
    }

    /// The pair `(i, j, gap)`, `i < j`, of the smallest surface-to-surface
    /// gap (the first in the order of `i`, then `j`, among equal ones);
    /// `None` for one disk. `O(Nb^2)`: [`Disks::closest_pair_in`] finds the
    /// same gap in `O(Nb)`.
    pub fn closest_pair(&self) -> Option<(usize, usize, f64)> {
        let mut closest = None;
        for i in 0..self.len() {
            for j in i + 1..self.len() {
                closer(&mut closest, i, j, self.gap(i, j));
            }
        }
        closest
    }

    /// [`Disks::min_gap`] through `cells` (room for the disks, finite
    /// centres), the same value: [`Disks::closest_pair_in`]'s gap.
    pub fn min_gap_in(&self, cells: &mut Cells) -> Result<f64, Error> {
        Ok(gap_of(self.closest_pair_in(cells)?))
    }

    /// [`Disks::closest_pair`] through `cells`: the same gap (a pair of it:
    /// among equal gaps, the first the cells visit). The least gap of the
    /// pairs closer than a range `h` (from `4 max c`, times 4 until found)
    /// is the least of all when it is below `h - 2 max c` (every other
    /// pair's gap is at least that, less `1e-9 h` for rounding), or when `h`
    /// spans the centres (all pairs are then tried). `O(Nb)` per range.
    /// Errors: those of [`Cells::build`].
    pub fn closest_pair_in(&self, cells: &mut Cells) -> Result<Option<(usize, usize, f64)>, Error> {
        let largest = self.largest_radius();
        let extent = self.extent();
        if !extent.is_finite() {
            // Not a configuration; the direct scan, which ends.
            return Ok(self.closest_pair());
        }
        let mut range = 4.0 * largest;
        loop {
            cells.build(self.x, self.y, range)?;
            let mut closest = None;
            let _ = cells.pairs(self.x, self.y, |i, j| -> ControlFlow<()> {
                let (i, j) = (i.min(j), i.max(j));
                closer(&mut closest, i, j, self.gap(i, j));
                ControlFlow::Continue(())
            });
            if gap_of(closest) < range - 2.0 * largest - 1e-9 * range || range > extent {
                return Ok(closest);
            }
            range *= 4.0;
        }
    }

    /// Distance between the centres of disks `i` and `j`.
    pub fn distance(&self, i: usize, j: usize) -> f64 {
        libm::hypot(self.x[i] - self.x[j], self.y[i] - self.y[j])
    }

    /// Surface-to-surface gap between disks `i` and `j` (negative if they
    /// overlap).
    pub fn gap(&self, i: usize, j: usize) -> f64 {
        self.distance(i, j) - self.radius[i] - self.radius[j]
    }
}

/// The gap of a closest pair, infinite without one.
fn gap_of(pair: Option<(usize, usize, f64)>) -> f64 {
    pair.map_or(f64::INFINITY, |(_, _, gap)| gap)
}

/// Keeps `(i, j, gap)` in `closest` when its gap is smaller (a NaN gap never is).
fn closer(closest: &mut Option<(usize, usize, f64)>, i: usize, j: usize, gap: f64) {
    if gap < gap_of(*closest) {
        *closest = Some((i, j, gap));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two(x1: f64) -> ([f64; 2], [f64; 2], [f64; 2], [f64; 2]) {
        ([0.0, x1], [0.0, 0.0], [0.0, 0.0], [1.25, 1.25])
    }

    #[test]
    fn accepts_separated_disks() {
        let (x, y, t, r) = two(2.6);
        let d = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        assert!(d.validate().is_ok());
        assert!((d.gap(0, 1) - 0.1).abs() < 1e-15);
    }

    #[test]
    fn rejects_overlap_nan_and_bad_radius() {
        let (x, y, t, r) = two(2.4);
        let d = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        assert_eq!(d.validate(), Err(Error::Overlap { i: 0, j: 1 }));
        let x = [0.0, f64::NAN];
        let d = Disks { x: &x, ..d };
        assert_eq!(
            d.validate(),
            Err(Error::NonFinite {
                what: "x",
                index: 1
            })
        );
        let (x, y, t, _) = two(5.0);
        let r = [1.0, -1.0];
        let d = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        assert_eq!(
            d.validate(),
            Err(Error::NonPositive {
                what: "radius",
                index: 1
            })
        );
        for (r, x1, what) in [(1e-4, 5.0, "radius"), (1.0, 2e6, "x")] {
            let (x, r) = ([0.0, x1], [1.0, r]);
            let d = Disks {
                x: &x,
                radius: &r,
                ..d
            };
            assert!(
                matches!(d.validate(), Err(Error::OutOfRange { what: w, index: 1, .. }) if w == what),
                "{what}: {:?}",
                d.validate()
            );
        }
        let t = [0.0];
        let d = Disks { theta: &t, ..d };
        assert_eq!(
            d.validate(),
            Err(Error::LengthMismatch {
                expected: 2,
                found: 1
            })
        );
    }
}
