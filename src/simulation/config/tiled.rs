//! Copies of one cluster on a square lattice: the clustered configurations
//! of the large benchmarks (a relaxed assembly tiled, dense clusters in
//! empty space).
//!
//! Copy `m` (`m = 0 .. copies`) sits at lattice site `(m mod k, m div k)`,
//! `k = ceil(sqrt(copies))`, shifted by `spacing` per site: disk `j` of the
//! cluster becomes disk `m n + j` at `a_j + spacing (m mod k, m div k)`, with
//! its director and radius. Copies are apart when `spacing` exceeds the
//! cluster's extent (the larger side of the bounding box of its disks,
//! radii included), which is required.

use super::Configuration;
use crate::check::positive;
use crate::Error;

/// `copies` copies of `cluster` on a square lattice of spacing `spacing`
/// (module doc). Errors: no disks or no copies (`NoParticles`), a spacing
/// not finite or not positive, or not above the cluster's extent
/// (`InvalidParameter`: the copies would overlap), a count too large for
/// memory (`OutOfMemory`).
pub fn tiled(cluster: &Configuration, copies: usize, spacing: f64) -> Result<Configuration, Error> {
    if cluster.is_empty() || copies == 0 {
        return Err(Error::NoParticles);
    }
    positive("spacing", spacing)?;
    if spacing <= extent(cluster) {
        return Err(Error::InvalidParameter {
            what: "tiled: the spacing must exceed the cluster's extent (the copies would overlap)",
        });
    }
    let per_row = libm::ceil(libm::sqrt(copies as f64)) as usize;
    let mut c = Configuration::with_room(cluster.len().checked_mul(copies))?;
    for m in 0..copies {
        let shift = [
            spacing * (m % per_row) as f64,
            spacing * (m / per_row) as f64,
        ];
        for j in 0..cluster.len() {
            c.push(
                [cluster.x[j] + shift[0], cluster.y[j] + shift[1]],
                cluster.theta[j],
                cluster.radius[j],
            );
        }
    }
    Ok(c)
}

/// The larger side of the bounding box of the cluster's disks.
pub fn extent(cluster: &Configuration) -> f64 {
    let side = |v: &[f64]| {
        let (lo, hi) = v
            .iter()
            .zip(&cluster.radius)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (&a, &r)| {
                (lo.min(a - r), hi.max(a + r))
            });
        hi - lo
    };
    side(&cluster.x).max(side(&cluster.y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::config::random_box::random_box;

    #[test]
    fn copies_are_shifted_and_apart() {
        let cluster = random_box(12, 14.0, 12.0, 1.25, 0.1, 3).unwrap();
        let e = extent(&cluster);
        assert!(e <= 14.0);
        let t = tiled(&cluster, 7, e + 0.05).unwrap();
        assert_eq!(t.len(), 84);
        assert!(t.disks().validate().is_ok());
        // Copy 4 is at site (1, 1) of a 3-wide lattice.
        let j = 4 * 12 + 5;
        assert_eq!(t.x[j], cluster.x[5] + (e + 0.05));
        assert_eq!(t.y[j], cluster.y[5] + (e + 0.05));
        assert_eq!(
            (t.theta[j], t.radius[j]),
            (cluster.theta[5], cluster.radius[5])
        );
        assert_eq!(tiled(&cluster, 1, e + 1.0).unwrap(), cluster);
    }

    #[test]
    fn rejects_bad_input() {
        let cluster = random_box(5, 10.0, 10.0, 1.0, 0.1, 1).unwrap();
        assert_eq!(tiled(&cluster, 0, 20.0), Err(Error::NoParticles));
        assert_eq!(
            tiled(&Configuration::default(), 3, 20.0),
            Err(Error::NoParticles)
        );
        assert!(matches!(
            tiled(&cluster, 3, extent(&cluster)),
            Err(Error::InvalidParameter { .. })
        ));
        assert_eq!(
            tiled(&cluster, 3, f64::NAN),
            Err(Error::NonFinite {
                what: "spacing",
                index: 0
            })
        );
        assert!(matches!(
            tiled(&cluster, usize::MAX / 2, 20.0),
            Err(Error::OutOfMemory { .. })
        ));
    }
}
