//! Random suspension in a box by random sequential addition: each disk's
//! centre is drawn uniformly in `[c, W - c] x [c, H - c]` (so the disk lies in
//! `[0, W] x [0, H]`) and its director uniformly in `[0, 2 pi)`; a draw whose
//! surface gap to an already placed disk is below `min_gap` is rejected and
//! redrawn, at most [`ATTEMPTS_PER_DISK`] times per disk.

use super::rng::Rng;
use super::Configuration;
use crate::check::positive;
use crate::Error;
use core::f64::consts::PI;

/// Draws allowed for one disk before the packing counts as impossible.
pub const ATTEMPTS_PER_DISK: usize = 10_000;

/// `n` disks of radius `radius` in the box `[0, width] x [0, height]`, every
/// pair at surface gap `>= min_gap > 0`, from the generator seeded with
/// `seed`: the same seed gives the same configuration. Disks are numbered
/// in the order they were placed.
pub fn random_box(
    n: usize,
    width: f64,
    height: f64,
    radius: f64,
    min_gap: f64,
    seed: u64,
) -> Result<Configuration, Error> {
    if n == 0 {
        return Err(Error::NoParticles);
    }
    positive("width", width)?;
    positive("height", height)?;
    positive("radius", radius)?;
    positive("min_gap", min_gap)?;
    let (free_w, free_h) = (width - 2.0 * radius, height - 2.0 * radius);
    if free_w < 0.0 || free_h < 0.0 {
        return Err(Error::InvalidParameter {
            what: "random_box: the box is smaller than one disk",
        });
    }
    let min_distance = 2.0 * radius + min_gap;
    let mut rng = Rng::new(seed);
    let mut c = Configuration::with_room(Some(n))?;
    while c.len() < n {
        let placed = (0..ATTEMPTS_PER_DISK).find_map(|_| {
            let p = [
                radius + free_w * rng.uniform(),
                radius + free_h * rng.uniform(),
            ];
            let clear =
                (0..c.len()).all(|j| libm::hypot(p[0] - c.x[j], p[1] - c.y[j]) >= min_distance);
            let theta = 2.0 * PI * rng.uniform();
            clear.then_some((p, theta))
        });
        let (p, theta) = placed.ok_or(Error::InvalidParameter {
            what: "random_box: cannot place every disk with the required gap (box too small or too crowded)",
        })?;
        c.push(p, theta, radius);
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_count_too_large_for_memory_is_an_error() {
        assert!(matches!(
            random_box(usize::MAX / 16, 40.0, 30.0, 1.25, 0.5, 7),
            Err(Error::OutOfMemory { .. })
        ));
    }

    #[test]
    fn reproducible_separated_and_inside() {
        let (w, h, r, gap) = (40.0, 30.0, 1.25, 0.5);
        let a = random_box(60, w, h, r, gap, 7).unwrap();
        assert_eq!(a, random_box(60, w, h, r, gap, 7).unwrap());
        assert_ne!(a, random_box(60, w, h, r, gap, 8).unwrap());
        assert_eq!(a.len(), 60);
        let d = a.disks();
        assert!(d.validate().is_ok());
        for i in 0..a.len() {
            assert!(a.x[i] >= r && a.x[i] <= w - r && a.y[i] >= r && a.y[i] <= h - r);
            assert!((0.0..2.0 * PI).contains(&a.theta[i]));
            for j in i + 1..a.len() {
                assert!(d.gap(i, j) >= gap);
            }
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(
            random_box(0, 10.0, 10.0, 1.0, 0.1, 1),
            Err(Error::NoParticles)
        );
        for (w, h, r, g, what) in [
            (0.0, 10.0, 1.0, 0.1, "width"),
            (10.0, -1.0, 1.0, 0.1, "height"),
            (10.0, 10.0, 0.0, 0.1, "radius"),
            (10.0, 10.0, 1.0, 0.0, "min_gap"),
        ] {
            assert_eq!(
                random_box(3, w, h, r, g, 1),
                Err(Error::NonPositive { what, index: 0 })
            );
        }
        assert!(matches!(
            random_box(1, 1.0, 10.0, 1.0, 0.1, 1),
            Err(Error::InvalidParameter { .. })
        ));
        // 5 x 5 box: centres in a 3 x 3 square at distance >= 2.1; at most 5 fit
        // (the best spacing of 6 points in that square is 3 * 0.6009 = 1.80)
        assert!(matches!(
            random_box(10, 5.0, 5.0, 1.0, 0.1, 1),
            Err(Error::InvalidParameter { .. })
        ));
        assert_eq!(
            random_box(2, f64::NAN, 5.0, 1.0, 0.1, 1),
            Err(Error::NonFinite {
                what: "width",
                index: 0
            })
        );
    }
}
