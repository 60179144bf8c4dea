//! Square lattice of particles: `nx * ny` disks at `(ix s, iy s)`, numbered
//! row by row (`i = iy nx + ix`), with directors set per site. In the paper's
//! striated (bipolar, BC iii) structures the directors are nearly parallel
//! with alternating sign, e.g. by row: `|_, iy| if iy % 2 == 0 { t } else { t + PI }`.

use super::Configuration;
use crate::check::positive;
use crate::Error;

/// `nx * ny` disks of radius `radius` at spacing `spacing > 2 radius`, the
/// director of site `(ix, iy)` being `theta(ix, iy)`.
pub fn square_lattice(
    nx: usize,
    ny: usize,
    spacing: f64,
    radius: f64,
    theta: impl Fn(usize, usize) -> f64,
) -> Result<Configuration, Error> {
    if nx == 0 || ny == 0 {
        return Err(Error::NoParticles);
    }
    positive("spacing", spacing)?;
    positive("radius", radius)?;
    if spacing <= 2.0 * radius {
        return Err(Error::InvalidParameter {
            what: "square_lattice: spacing must exceed the disk diameter",
        });
    }
    let mut c = Configuration::with_room(nx.checked_mul(ny))?;
    for iy in 0..ny {
        for ix in 0..nx {
            let t = theta(ix, iy);
            if !t.is_finite() {
                return Err(Error::NonFinite {
                    what: "theta",
                    index: c.len(),
                });
            }
            c.push([spacing * ix as f64, spacing * iy as f64], t, radius);
        }
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn a_count_that_overflows_is_an_error() {
        assert_eq!(
            square_lattice(usize::MAX, 2, 3.0, 1.25, |_, _| 0.0),
            Err(Error::OutOfMemory { bytes: None })
        );
    }

    #[test]
    fn striated_lattice() {
        let c =
            square_lattice(5, 4, 2.75, 1.25, |_, iy| if iy % 2 == 0 { 0.0 } else { PI }).unwrap();
        assert_eq!(c.len(), 20);
        assert!(c.disks().validate().is_ok());
        assert_eq!([c.x[7], c.y[7], c.theta[7]], [2.0 * 2.75, 2.75, PI]);
        assert_eq!(c.theta[12], 0.0);
        assert!((c.disks().gap(0, 1) - 0.25).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_input() {
        let flat = |_, _| 0.0;
        assert_eq!(
            square_lattice(0, 3, 3.0, 1.0, flat),
            Err(Error::NoParticles)
        );
        assert!(matches!(
            square_lattice(3, 3, 2.0, 1.0, flat),
            Err(Error::InvalidParameter { .. })
        ));
        assert_eq!(
            square_lattice(3, 3, 3.0, -1.0, flat),
            Err(Error::NonPositive {
                what: "radius",
                index: 0
            })
        );
        assert_eq!(
            square_lattice(2, 2, 3.0, 1.0, |ix, iy| if ix + iy == 2 {
                f64::NAN
            } else {
                0.0
            }),
            Err(Error::NonFinite {
                what: "theta",
                index: 3
            })
        );
    }
}
