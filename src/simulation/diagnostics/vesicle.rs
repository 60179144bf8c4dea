//! Area and length of a bilayer vesicle (paper, Taylor–Green subsection: "by
//! averaging the area and length of the inner and outer leaflets").
//!
//! A particle's director points to its tail (`alpha = 0` in eq. bc-type). In
//! a bilayer ring the tails face each other, so the outer leaflet's directors
//! point towards the centre of mass `m` and the inner leaflet's away from it:
//! particle `i` is outer when `d_i . (m - a_i) > 0`, inner otherwise. Each
//! leaflet, ordered by polar angle about `m`, is a closed polygon through
//! the particle centres; its area is the shoelace area and its length the
//! perimeter. Ordering by angle assumes each leaflet is star-shaped about
//! `m`, as a vesicle near its circular shape is.

use super::area::center_of_mass;
use super::polygon::{perimeter, signed_area};
use crate::check::finite_slices;
use crate::Error;
use alloc::vec::Vec;

/// Area and length of a vesicle and of its two leaflets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VesicleShape {
    /// `(inner_area + outer_area) / 2`.
    pub area: f64,
    /// `(inner_length + outer_length) / 2`.
    pub length: f64,
    pub inner_area: f64,
    pub outer_area: f64,
    pub inner_length: f64,
    pub outer_length: f64,
}

/// Splits the particles into leaflets, orders each by polar angle about the
/// centre of mass and measures the two polygons (see the module notes).
/// Fails when a leaflet has fewer than three particles.
pub fn vesicle_shape(x: &[f64], y: &[f64], theta: &[f64]) -> Result<VesicleShape, Error> {
    finite_slices(("x", x), &[("y", y), ("theta", theta)])?;
    let m = center_of_mass(x, y)?;
    let mut inner = Vec::new();
    let mut outer = Vec::new();
    for ((&px, &py), &t) in x.iter().zip(y).zip(theta) {
        let (s, c) = libm::sincos(t);
        let (rx, ry) = (px - m[0], py - m[1]);
        let leaflet = if c * -rx + s * -ry > 0.0 {
            &mut outer
        } else {
            &mut inner
        };
        leaflet.push((libm::atan2(ry, rx), [px, py]));
    }
    let measure = |mut leaflet: Vec<(f64, [f64; 2])>| {
        if leaflet.len() < 3 {
            return Err(Error::InvalidParameter {
                what: "vesicle_shape: each leaflet needs at least 3 particles",
            });
        }
        leaflet.sort_by(|a, b| a.0.total_cmp(&b.0));
        let polygon: Vec<[f64; 2]> = leaflet.into_iter().map(|(_, p)| p).collect();
        Ok((signed_area(&polygon), perimeter(&polygon)))
    };
    let (inner_area, inner_length) = measure(inner)?;
    let (outer_area, outer_length) = measure(outer)?;
    Ok(VesicleShape {
        area: 0.5 * (inner_area + outer_area),
        length: 0.5 * (inner_length + outer_length),
        inner_area,
        outer_area,
        inner_length,
        outer_length,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::config::vesicle::vesicle;
    use core::f64::consts::PI;

    /// Area and perimeter of the regular `n`-gon of circumradius `r`.
    fn regular(n: usize, r: f64) -> (f64, f64) {
        let n = n as f64;
        (
            0.5 * n * r * r * libm::sin(2.0 * PI / n),
            2.0 * n * r * libm::sin(PI / n),
        )
    }

    /// Circumradius and count of the particles in one leaflet of `c`.
    fn leaflet(
        c: &crate::simulation::config::Configuration,
        centre: [f64; 2],
        outer: bool,
    ) -> (f64, usize) {
        let picked: Vec<f64> = (0..c.len())
            .filter(|&i| {
                let (rx, ry) = (c.x[i] - centre[0], c.y[i] - centre[1]);
                (libm::cos(c.theta[i]) * rx + libm::sin(c.theta[i]) * ry < 0.0) == outer
            })
            .map(|i| libm::hypot(c.x[i] - centre[0], c.y[i] - centre[1]))
            .collect();
        (picked[0], picked.len())
    }

    #[test]
    fn vesicle_leaflets_are_regular_polygons() {
        let centre = [3.0, -1.0];
        for n in [12usize, 40, 98] {
            let c = vesicle(n, 1.25, 0.5, centre).unwrap();
            let shape = vesicle_shape(&c.x, &c.y, &c.theta).unwrap();
            let (r_in, n_in) = leaflet(&c, centre, false);
            let (r_out, n_out) = leaflet(&c, centre, true);
            assert_eq!(n_in + n_out, n);
            let (a_in, l_in) = regular(n_in, r_in);
            let (a_out, l_out) = regular(n_out, r_out);
            let tol = 1e-13 * a_out;
            assert!((shape.inner_area - a_in).abs() < tol, "{shape:?}");
            assert!((shape.outer_area - a_out).abs() < tol);
            assert!((shape.area - 0.5 * (a_in + a_out)).abs() < tol);
            assert!((shape.inner_length - l_in).abs() < 1e-13 * l_out);
            assert!((shape.outer_length - l_out).abs() < 1e-13 * l_out);
            assert!((shape.length - 0.5 * (l_in + l_out)).abs() < 1e-13 * l_out);
        }
    }

    #[test]
    fn needs_two_leaflets() {
        // all directors outward: every particle is "inner"
        let n = 8;
        let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|k| libm::sincos(2.0 * PI * k as f64 / n as f64))
            .map(|(s, c)| (5.0 * c, 5.0 * s))
            .unzip();
        let theta: Vec<f64> = (0..n).map(|k| 2.0 * PI * k as f64 / n as f64).collect();
        assert!(matches!(
            vesicle_shape(&x, &y, &theta),
            Err(Error::InvalidParameter { .. })
        ));
    }
}
