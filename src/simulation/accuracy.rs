//! The accuracy knob: from a requested relative accuracy of the forces,
//! torques and velocities to the points per particle `N`, the GMRES tolerance
//! and the force stage's series tolerance.
//!
//! The error of the spectral discretisation is set by the closest pair of
//! circles. The densities on two circles of radii `c_1, c_2` whose centres are
//! `d` apart are analytic up to the pair's limit points (the common inverse
//! points of both circles), at the fraction
//!
//! ```text
//! r_1 = 2 c_1 / (s + sqrt(s^2 - 4 c_1^2)),   s = (d^2 + c_1^2 - c_2^2) / d,
//! ```
//!
//! of the radius from the centre of circle 1 (and `r_2` likewise), so their
//! Fourier coefficients decay like `r^n`, `r = max(r_1, r_2)`; `r = 0.58` at a
//! 0.39 nm gap between disks of radius 1.25, `0.82` at 0.05 nm. The measured
//! errors (`examples/accuracy_vs_time.rs`: a relaxed and a striated
//! 60-particle cluster, a pair at a 0.05 nm gap, `rho/c = 100`) follow
//! `C r^(0.85 N)` with `C` between 0.5 and 30 for the velocities (the larger
//! error): the rule below takes `C = 30`, the worst case.
//!
//! GMRES stops on the residual relative to the right-hand side; in dense
//! clusters the velocities are small beside the forces that drive them and the
//! measured velocity error reached 2500 times the GMRES tolerance (striated
//! cluster): the rule asks GMRES for `1e-4` of the requested accuracy. The
//! force stage's series are cut at `1e-2` of it (they cost little either way).

use core::ops::ControlFlow;

use crate::check::positive;
use crate::numerics::geometry::cells::Cells;
use crate::numerics::geometry::fourier::MAX_POINTS;
use crate::numerics::geometry::Disks;
use crate::simulation::dynamics::Dynamics;
use crate::Error;

/// A requested accuracy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accuracy {
    /// Relative accuracy of forces, torques and velocities (each relative to
    /// its largest value), in `(0, 1)`.
    pub tolerance: f64,
    /// The smallest surface gap the run must resolve, nm: `None` takes the
    /// configuration's own closest pair. Particles that later come closer
    /// than the gap the points were chosen for are computed less accurately
    /// (the error grows like `r^(0.85 N)` with their `r`).
    pub design_gap: Option<f64>,
}

impl Accuracy {
    /// `tolerance` for the configuration's own closest pair (no design gap).
    pub fn of(tolerance: f64) -> Accuracy {
        Accuracy {
            tolerance,
            design_gap: None,
        }
    }
}

/// The parameters [`resolve`] picks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolution {
    pub points: usize,
    pub gmres_tol: f64,
    pub series_tol: f64,
}

/// Error model constants (module doc).
const SCALE: f64 = 30.0;
const RATE: f64 = 0.85;
const GMRES_FACTOR: f64 = 1e-4;
const SERIES_FACTOR: f64 = 1e-2;
/// GMRES cannot reach residuals much below round-off.
const GMRES_FLOOR: f64 = 1e-14;

/// The limit-point ratio `r_1` of circle 1 (radius `c1`) facing circle 2
/// (radius `c2`) at centre distance `d > c1 + c2` (module doc).
pub fn limit_point_ratio(c1: f64, c2: f64, d: f64) -> f64 {
    let s = (d * d + c1 * c1 - c2 * c2) / d;
    2.0 * c1 / (s + libm::sqrt((s * s - 4.0 * c1 * c1).max(0.0)))
}

/// The largest ratio `r` over all pairs, each pair's gap taken no larger than
/// `design_gap` when one is given; 0 for one disk. `O(Nb^2)`:
/// [`convergence_ratio_in`] is the same in `O(Nb)`.
pub fn convergence_ratio(disks: &Disks, design_gap: Option<f64>) -> f64 {
    let mut worst: f64 = 0.0;
    for i in 0..disks.len() {
        for j in 0..i {
            worst = worst.max(pair_ratio(disks, design_gap, i, j));
        }
    }
    worst
}

/// The larger of the two limit-point ratios of disks `i > j`, the gap
/// capped at `design_gap`.
fn pair_ratio(disks: &Disks, design_gap: Option<f64>, i: usize, j: usize) -> f64 {
    let (ci, cj) = (disks.radius[i], disks.radius[j]);
    let mut gap = libm::hypot(disks.x[i] - disks.x[j], disks.y[i] - disks.y[j]) - ci - cj;
    if let Some(g) = design_gap {
        gap = gap.min(g);
    }
    let d = ci + cj + gap;
    limit_point_ratio(ci, cj, d).max(limit_point_ratio(cj, ci, d))
}

/// [`convergence_ratio`] through `cells` (room for the disks, which must be
/// valid): the same value. The ratio grows with either radius and falls with
/// the distance (`d r_1 / d c_1 > 0`, `d r_1 / d c_2 > 0`, `d r_1 / d d < 0`
/// for `d > c_1 + c_2`), so a pair at least `h` apart has at most
/// `r(C, C, h)`, `C` the largest radius. The pairs closer than `h` (from
/// `4 C`, times 4 until decided) are tried: their largest ratio is the
/// answer when it exceeds that bound (with `1e-9` of room for rounding), or
/// when `h` spans the centres. With a design gap `g` below every untried
/// pair's gap and equal radii, each untried pair has exactly the ratio of
/// `(c, c, c + c + g)`, which joins the maximum when some pair was not
/// tried; with a design gap and unequal radii, the `O(Nb^2)` scan.
pub fn convergence_ratio_in(
    disks: &Disks,
    design_gap: Option<f64>,
    cells: &mut Cells,
) -> Result<f64, Error> {
    let n = disks.len();
    let largest = disks.largest_radius();
    let equal = disks.radius.iter().all(|&r| r == disks.radius[0]);
    if design_gap.is_some() && !equal {
        return Ok(convergence_ratio(disks, design_gap));
    }
    let extent = disks.extent();
    let pairs = n * n.saturating_sub(1) / 2;
    let mut range = 4.0 * largest;
    loop {
        cells.build(disks.x, disks.y, range)?;
        let (mut worst, mut tried) = (0.0f64, 0usize);
        let _ = cells.pairs(disks.x, disks.y, |i, j| -> ControlFlow<()> {
            worst = worst.max(pair_ratio(disks, design_gap, j, i));
            tried += 1;
            ControlFlow::Continue(())
        });
        if tried == pairs || range > extent {
            return Ok(worst);
        }
        let untried_gap = range * (1.0 - 1e-9) - 2.0 * largest;
        match design_gap {
            None => {
                let bound =
                    limit_point_ratio(largest, largest, range * (1.0 - 1e-9)) * (1.0 + 1e-9);
                if worst > bound {
                    return Ok(worst);
                }
            }
            Some(g) if g < untried_gap => {
                let c = disks.radius[0];
                let d = c + c + g;
                return Ok(worst.max(limit_point_ratio(c, c, d)));
            }
            Some(_) => {}
        }
        range *= 4.0;
    }
}

/// The parameters for `accuracy` on `disks` (module doc). Errors: a
/// tolerance that is not finite (`NonFinite`) or outside `(0, 1)`, a design gap that is not finite
/// (`NonFinite`) or not positive (`NonPositive`), and an
/// accuracy that would need more than [`MAX_POINTS`] points. Allocates a
/// cell list for the pair scan ([`resolve_in`] takes the caller's).
pub fn resolve(accuracy: &Accuracy, disks: &Disks) -> Result<Resolution, Error> {
    resolve_in(accuracy, disks, &mut Cells::new(disks.len())?)
}

/// [`resolve`] with the pair scans through `cells` (room for the disks):
/// `O(Nb)`, nothing allocated.
pub fn resolve_in(
    accuracy: &Accuracy,
    disks: &Disks,
    cells: &mut Cells,
) -> Result<Resolution, Error> {
    let tol = accuracy.tolerance;
    if !tol.is_finite() {
        return Err(Error::NonFinite {
            what: "tolerance",
            index: 0,
        });
    }
    if !(tol > 0.0 && tol < 1.0) {
        return Err(Error::InvalidParameter {
            what: "tolerance must lie in (0, 1)",
        });
    }
    if let Some(g) = accuracy.design_gap {
        positive("design gap", g)?;
    }
    disks.validate_in(cells)?;
    let r = convergence_ratio_in(disks, accuracy.design_gap, cells)?;
    if r.is_nan() || r >= 1.0 {
        return Err(Error::InvalidParameter {
            what: "tolerance unreachable: two particles touch to round-off",
        });
    }
    // smallest even N >= 8 with SCALE r^(RATE N) <= tol
    let needed = if r > 0.0 && tol < SCALE {
        libm::ceil(libm::log(tol / SCALE) / (RATE * libm::log(r)))
    } else {
        0.0
    };
    if needed.is_nan() || needed > MAX_POINTS as f64 {
        return Err(Error::InvalidParameter {
            what: "tolerance unreachable: the closest pair would need more than 1024 points",
        });
    }
    let mut points = (needed as usize).max(8);
    points += points % 2;
    Ok(Resolution {
        points,
        gmres_tol: (GMRES_FACTOR * tol).max(GMRES_FLOOR),
        series_tol: SERIES_FACTOR * tol,
    })
}

/// The error model's prediction `SCALE r^(RATE N)` (module doc) for `disks`
/// at `points` nodes per particle, `r` the worst pair's ratio as it is now
/// (the closest pair's, for equal radii):
/// an estimate of the relative error of the velocities, conservative by up to
/// the spread of the fitted constant (a factor 60). Large (above 1: nothing
/// resolved) as a pair closes; 0 for one disk.
pub fn predicted_error(disks: &Disks, points: usize) -> f64 {
    error_model(convergence_ratio(disks, None), points)
}

/// [`predicted_error`] through `cells` ([`convergence_ratio_in`]): the same
/// value in `O(Nb)`.
pub fn predicted_error_in(disks: &Disks, points: usize, cells: &mut Cells) -> Result<f64, Error> {
    Ok(error_model(
        convergence_ratio_in(disks, None, cells)?,
        points,
    ))
}

/// `SCALE r^(RATE N)`.
fn error_model(r: f64, points: usize) -> f64 {
    SCALE * libm::pow(r, RATE * points as f64)
}

/// The error measure the tolerance bounds: the largest difference between
/// `values` and `reference` (arrays taken together) over the largest magnitude
/// in `reference`.
pub fn relative_error(values: &[&[f64]], reference: &[&[f64]]) -> f64 {
    let scale = reference
        .iter()
        .flat_map(|r| r.iter())
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    let diff = values
        .iter()
        .zip(reference)
        .flat_map(|(v, r)| v.iter().zip(r.iter()))
        .fold(0.0_f64, |m, (v, r)| m.max((v - r).abs()));
    diff / scale
}

/// The errors of `d` against `reference`: of the forces and torques together,
/// and of the velocities and angular velocities together.
pub fn dynamics_errors(d: &Dynamics, reference: &Dynamics) -> (f64, f64) {
    let r = reference;
    (
        relative_error(&[&d.fx, &d.fy, &d.torque], &[&r.fx, &r.fy, &r.torque]),
        relative_error(&[&d.vx, &d.vy, &d.omega], &[&r.vx, &r.vy, &r.omega]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_error_is_scaled_by_the_reference() {
        let (a, b) = ([1.0, -2.0], [3.5]);
        let (ra, rb) = ([1.0, -2.5], [4.0]);
        assert_eq!(relative_error(&[&a, &b], &[&ra, &rb]), 0.5 / 4.0);
        assert_eq!(relative_error(&[&ra, &rb], &[&ra, &rb]), 0.0);
    }

    #[test]
    fn limit_points_are_inverse_in_both_circles() {
        for (c1, c2, d) in [(1.25, 1.25, 2.55), (1.0, 0.4, 1.7), (0.5, 2.0, 3.0)] {
            let x1 = c1 * limit_point_ratio(c1, c2, d); // from centre 1 towards 2
            let x2 = d - c2 * limit_point_ratio(c2, c1, d); // the other limit point
            assert!((x1 * x2 - c1 * c1).abs() < 1e-12, "inverse in circle 1");
            assert!(
                ((d - x1) * (d - x2) - c2 * c2).abs() < 1e-12,
                "inverse in circle 2"
            );
            assert!(x1 < c1 && d - x2 < c2);
        }
        // equal radii: r = (d/2 - sqrt(d^2/4 - c^2)) / c
        let (c, d) = (1.25, 2.55_f64);
        let want = (d / 2.0 - (d * d / 4.0 - c * c).sqrt()) / c;
        assert!((limit_point_ratio(c, c, d) - want).abs() < 1e-15);
    }

    #[test]
    fn points_grow_as_the_tolerance_tightens_and_the_gap_closes() {
        let (x, y, t, r) = ([0.0, 2.8], [0.0, 0.0], [0.0, 0.0], [1.25, 1.25]);
        let disks = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        let at = |tolerance, design_gap| {
            resolve(
                &Accuracy {
                    tolerance,
                    design_gap,
                },
                &disks,
            )
            .unwrap()
        };
        let loose = at(1e-2, None);
        let tight = at(1e-8, None);
        assert!(loose.points < tight.points);
        assert!(at(1e-8, Some(0.05)).points > tight.points);
        assert_eq!(
            at(1e-8, Some(1.0)),
            tight,
            "a wider design gap changes nothing"
        );
        assert!(tight.points % 2 == 0 && loose.points >= 8);
        // the rule: SCALE r^(RATE N) <= tol at N, not at N - 2
        let err = |n: usize| predicted_error(&disks, n);
        assert!(err(tight.points) <= 1e-8 && err(tight.points - 2) > 1e-8);
        assert_eq!(tight.gmres_tol, 1e-12);
        for bad in [0.0, 1.0, f64::NAN, -1e-3] {
            let a = Accuracy {
                tolerance: bad,
                design_gap: None,
            };
            assert!(resolve(&a, &disks).is_err());
        }
        let unreachable = Accuracy {
            tolerance: 1e-12,
            design_gap: Some(1e-6),
        };
        assert!(resolve(&unreachable, &disks).is_err());
        let gap = |g| {
            resolve(
                &Accuracy {
                    tolerance: 1e-6,
                    design_gap: Some(g),
                },
                &disks,
            )
        };
        assert!(matches!(
            gap(f64::NAN),
            Err(Error::NonFinite {
                what: "design gap",
                ..
            })
        ));
        assert!(matches!(gap(f64::INFINITY), Err(Error::NonFinite { .. })));
        assert!(matches!(
            gap(-0.1),
            Err(Error::NonPositive {
                what: "design gap",
                ..
            })
        ));
    }

    #[test]
    fn the_predicted_error_grows_as_a_pair_closes() {
        let (y, t, r) = ([0.0, 0.0], [0.0, 0.0], [1.25, 1.25]);
        let at = |gap: f64, n| {
            let x = [0.0, 2.5 + gap];
            let disks = Disks {
                x: &x,
                y: &y,
                theta: &t,
                radius: &r,
            };
            predicted_error(&disks, n)
        };
        assert!(at(0.05, 34) > at(0.09, 34) && at(0.09, 34) > at(0.5, 34));
        assert!(at(0.05, 48) < at(0.05, 34));
        // equal radii: r = (d/2 - sqrt(d^2/4 - c^2)) / c = 0.819 at 0.05 nm
        let (c, d) = (1.25, 2.55_f64);
        let r = (d / 2.0 - (d * d / 4.0 - c * c).sqrt()) / c;
        let want = 30.0 * r.powf(0.85 * 34.0);
        assert!(
            (at(0.05, 34) / want - 1.0).abs() < 1e-12,
            "{}",
            at(0.05, 34)
        );
        let one = Disks {
            x: &[0.0],
            y: &[0.0],
            theta: &[0.0],
            radius: &[1.0],
        };
        assert_eq!(predicted_error(&one, 16), 0.0);
    }
}
