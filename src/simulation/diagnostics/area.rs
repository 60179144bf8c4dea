//! Solid area fraction `phi` of a particle assembly (paper Table I: "the sum
//! of the rigid particle areas divided by the total area of the solvent and
//! particle region") and its centre of mass.
//!
//! Our reading of "the solvent and particle region": the convex hull of the
//! disks. For equal radii `c` it is the hull `H` of the centres offset by
//! `c` (the Minkowski sum of `H` and a disk), whose area is
//! `|H| + perimeter(H) c + pi c^2` (Steiner's formula). For unequal radii we
//! offset by the largest radius, a region that contains every disk.

use alloc::vec::Vec;

use super::hull::{convex_hull_in, hull_room};
use super::polygon::{perimeter, signed_area};
use crate::buffer::with_room;
use crate::check::finite_slices;
use crate::Error;
use core::f64::consts::PI;

/// `phi = sum_i pi c_i^2 / (|H| + perimeter(H) c_max + pi c_max^2)`, with `H`
/// the convex hull of the centres and `c_max` the largest radius (see the
/// module notes). One disk gives 1. Allocates the hull's buffer
/// ([`solid_area_fraction_in`] with the caller's allocates nothing).
pub fn solid_area_fraction(x: &[f64], y: &[f64], radius: &[f64]) -> Result<f64, Error> {
    let mut buffer = with_room(hull_room(x.len().min(y.len())))?;
    solid_area_fraction_in(x, y, radius, &mut buffer)
}

/// [`solid_area_fraction`] with the hull built in `buffer` (capacity at
/// least [`hull_room`] of the particles: [`convex_hull_in`]).
pub fn solid_area_fraction_in(
    x: &[f64],
    y: &[f64],
    radius: &[f64],
    buffer: &mut Vec<[f64; 2]>,
) -> Result<f64, Error> {
    finite_slices(("x", x), &[("y", y), ("radius", radius)])?;
    for (index, &c) in radius.iter().enumerate() {
        if c <= 0.0 {
            return Err(Error::NonPositive {
                what: "radius",
                index,
            });
        }
    }
    let c_max = radius.iter().copied().fold(0.0, f64::max);
    let hull = convex_hull_in(x, y, buffer)?;
    let region = signed_area(hull) + perimeter(hull) * c_max + PI * c_max * c_max;
    let solid: f64 = radius.iter().map(|c| PI * c * c).sum();
    Ok(solid / region)
}

/// Centre of mass `(1/N) sum_i a_i` with equal weights (the paper's
/// particles all have the same radius and so the same mass).
pub fn center_of_mass(x: &[f64], y: &[f64]) -> Result<[f64; 2], Error> {
    let n = finite_slices(("x", x), &[("y", y)])? as f64;
    Ok([x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n])
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;
    use alloc::vec::Vec;

    const EPS: f64 = f64::EPSILON;

    #[test]
    fn one_and_two_disks() {
        assert!((solid_area_fraction(&[3.0], &[4.0], &[1.25]).unwrap() - 1.0).abs() < 4.0 * EPS);
        // two disks at distance d: a stadium of area 2 d c + pi c^2
        let (c, d) = (1.25, 3.0);
        let phi = solid_area_fraction(&[0.0, 0.0], &[0.0, d], &[c, c]).unwrap();
        let want = 2.0 * PI * c * c / (2.0 * d * c + PI * c * c);
        assert!((phi - want).abs() < 4.0 * EPS);
    }

    #[test]
    fn square_lattice_is_a_rounded_rectangle() {
        // nx x ny lattice of spacing s: hull (nx-1)s x (ny-1)s
        let (nx, ny, s, c) = (7usize, 4usize, 2.6, 1.25);
        let (x, y): (Vec<f64>, Vec<f64>) = (0..nx * ny)
            .map(|k| (s * (k % nx) as f64, s * (k / nx) as f64))
            .unzip();
        let (w, h) = (s * (nx - 1) as f64, s * (ny - 1) as f64);
        let region = w * h + 2.0 * (w + h) * c + PI * c * c;
        let want = (nx * ny) as f64 * PI * c * c / region;
        let phi = solid_area_fraction(&x, &y, &vec![c; nx * ny]).unwrap();
        assert!((phi - want).abs() < 16.0 * EPS, "{phi} vs {want}");
    }

    #[test]
    fn centre_of_mass_and_errors() {
        assert_eq!(
            center_of_mass(&[0.0, 2.0, 4.0], &[1.0, 1.0, 4.0]),
            Ok([2.0, 2.0])
        );
        assert_eq!(center_of_mass(&[], &[]), Err(Error::NoParticles));
        assert_eq!(
            solid_area_fraction(&[0.0, 5.0], &[0.0, 0.0], &[1.0, 0.0]),
            Err(Error::NonPositive {
                what: "radius",
                index: 1
            })
        );
    }
}
