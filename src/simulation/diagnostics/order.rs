//! Orientational order of the directors `d_i = (cos theta_i, sin theta_i)`
//! (paper eqs. S2 and localS2).
//!
//! The nematic axis `theta_bar` is the orientation of the principal
//! eigenvector of `M = sum_i d_i d_i^T`. Since
//! `M = (N/2) I + (1/2) [[C, S], [S, -C]]` with `C = sum cos 2 theta_i`,
//! `S = sum sin 2 theta_i`, that eigenvector has angle
//! `theta_bar = atan2(S, C) / 2`, and then
//! `sum_i cos 2(theta_i - theta_bar) = |sum_i e^{2 i theta_i}| = hypot(C, S)`.
//!
//! **The paper's `S2` in two dimensions.** Eq. S2 is the three-dimensional
//! form `(3 cos^2 - 1)/2`. In the plane `(3 cos^2 phi - 1)/2 = 1/4 +
//! (3/4) cos 2 phi`, so eq. S2 as printed equals `1/4 + (3/4) S` with
//! `S = |<e^{2 i theta}>|` the two-dimensional nematic order parameter
//! ([`nematic_order`]). Eq. S2 therefore lies in `[1/4, 1]`, not in `[0, 1]`
//! as the paper states: uniformly spread directors give `1/4`. [`s2`] and
//! [`local_s2`] evaluate the equations as printed; [`nematic_order`] is the
//! quantity that is `0` for complete disorder.

use core::ops::ControlFlow;

use crate::check::{finite_slice, finite_slices, positive};
use crate::numerics::geometry::cells::Cells;
use crate::Error;

/// `(C, S) = (sum cos 2 theta_i, sum sin 2 theta_i)` over `theta`.
fn double_angle_sums(theta: impl Iterator<Item = f64>) -> (f64, f64) {
    theta.fold((0.0, 0.0), add_double_angle)
}

/// `(C + cos 2t, S + sin 2t)`: one term of [`double_angle_sums`].
fn add_double_angle((c, s): (f64, f64), t: f64) -> (f64, f64) {
    let (sin, cos) = libm::sincos(2.0 * t);
    (c + cos, s + sin)
}

/// Nematic axis `theta_bar = atan2(sum sin 2 theta_i, sum cos 2 theta_i) / 2`
/// in `(-pi/2, pi/2]`: the orientation of the principal eigenvector of
/// `sum d_i d_i^T` (the circular mean of eq. S2). When the directors have no
/// preferred axis (`C = S = 0`) every axis is principal and this returns 0.
pub fn nematic_axis(theta: &[f64]) -> Result<f64, Error> {
    finite_slice("theta", theta)?;
    let (c, s) = double_angle_sums(theta.iter().copied());
    Ok(0.5 * libm::atan2(s, c))
}

/// Two-dimensional nematic order parameter
/// `S = (1/N) sum_i cos 2(theta_i - theta_bar) = |(1/N) sum_i e^{2 i theta_i}|`,
/// in `[0, 1]`: 1 when all directors share an axis, 0 for no preferred axis.
pub fn nematic_order(theta: &[f64]) -> Result<f64, Error> {
    let n = finite_slice("theta", theta)?;
    let (c, s) = double_angle_sums(theta.iter().copied());
    Ok(libm::hypot(c, s) / n as f64)
}

/// Scalar order parameter, paper eq. S2:
/// `S2 = (1/N) sum_i (3 cos^2(theta_i - theta_bar) - 1) / 2`,
/// evaluated as `1/4 + (3/4) nematic_order(theta)` (an identity, see the
/// module notes), in `[1/4, 1]`.
pub fn s2(theta: &[f64]) -> Result<f64, Error> {
    Ok(0.25 + 0.75 * nematic_order(theta)?)
}

/// Local order parameter, paper eq. localS2:
/// `S2~ = (1/N') sum_i (3 cos^2(theta_i - theta_bar_i) - 1) / 2`,
/// where `theta_bar_i` is the nematic axis of the particles `j` with
/// `|a_i - a_j| < cutoff` (`j = i` included; the paper takes
/// `cutoff = 4c`).
///
/// Our reading of the paper's rule for isolated particles: a particle with no
/// neighbour other than itself within the cutoff is left out of the sum, and
/// the average is over the `N'` particles kept (the paper prints `1/N_b`
/// but excludes isolated particles "from the sum"; dividing by `N_b` would
/// let isolated particles count as disorder). Returns `None` when every
/// particle is isolated.
pub fn local_s2(x: &[f64], y: &[f64], theta: &[f64], cutoff: f64) -> Result<Option<f64>, Error> {
    let n = finite_slices(("x", x), &[("y", y), ("theta", theta)])?;
    positive("cutoff", cutoff)?;
    let mut sum = 0.0;
    let mut kept = 0usize;
    for i in 0..n {
        if let Some(s) = particle_local_s2(x, y, theta, cutoff, i).0 {
            sum += s;
            kept += 1;
        }
    }
    Ok((kept > 0).then(|| sum / kept as f64))
}

/// Particle `i`'s term of [`local_s2`],
/// `(3 cos^2(theta_i - theta_bar_i) - 1) / 2` in `[-1/2, 1]`, and its
/// neighbours within the cutoff (`j != i`); `None` for an isolated particle
/// (no neighbour). Arrays of equal lengths, finite, `cutoff > 0` (checked by
/// the callers).
pub fn particle_local_s2(
    x: &[f64],
    y: &[f64],
    theta: &[f64],
    cutoff: f64,
    i: usize,
) -> (Option<f64>, usize) {
    let near = (0..x.len()).filter(|&j| libm::hypot(x[i] - x[j], y[i] - y[j]) < cutoff);
    let sums = (
        near.clone().count(),
        double_angle_sums(near.map(|j| theta[j])),
    );
    local_term(theta[i], sums)
}

/// [`local_s2`] through `cells` (room for the particles; rebuilt here for
/// the cutoff): the same value in `O(Nb)`, the neighbours within the cutoff
/// summed in increasing index as there. Errors: those of [`local_s2`] and of
/// [`Cells::build`].
pub fn local_s2_in(
    x: &[f64],
    y: &[f64],
    theta: &[f64],
    cutoff: f64,
    cells: &mut Cells,
) -> Result<Option<f64>, Error> {
    let n = finite_slices(("x", x), &[("y", y), ("theta", theta)])?;
    positive("cutoff", cutoff)?;
    cells.build(x, y, cutoff)?;
    let mut sum = 0.0;
    let mut kept = 0usize;
    for i in 0..n {
        if let Some(s) = particle_local_s2_in(x, y, theta, cutoff, cells, i).0 {
            sum += s;
            kept += 1;
        }
    }
    Ok((kept > 0).then(|| sum / kept as f64))
}

/// [`particle_local_s2`] through `cells` built from `x, y` for a range of at
/// least `cutoff` ([`Cells::build`]): the same term and count, bit for bit
/// (the neighbours summed in increasing index), in `O(1)` for a bounded
/// density instead of `O(Nb)`.
pub fn particle_local_s2_in(
    x: &[f64],
    y: &[f64],
    theta: &[f64],
    cutoff: f64,
    cells: &Cells,
    i: usize,
) -> (Option<f64>, usize) {
    let mut sums = (0usize, (0.0, 0.0));
    let _ = cells.around([x[i], y[i]], |j| -> ControlFlow<()> {
        if libm::hypot(x[i] - x[j], y[i] - y[j]) < cutoff {
            sums = (sums.0 + 1, add_double_angle(sums.1, theta[j]));
        }
        ControlFlow::Continue(())
    });
    local_term(theta[i], sums)
}

/// Particle `i`'s term from the `count` particles within the cutoff (itself
/// included) and their double-angle sums `(C, S)` (see
/// [`particle_local_s2`]).
fn local_term(theta_i: f64, (count, (c, s)): (usize, (f64, f64))) -> (Option<f64>, usize) {
    if count < 2 {
        return (None, count.saturating_sub(1));
    }
    let cos = libm::cos(theta_i - 0.5 * libm::atan2(s, c));
    (Some(0.5 * (3.0 * cos * cos - 1.0)), count - 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;
    use core::f64::consts::PI;

    const EPS: f64 = f64::EPSILON;

    /// Angle of the principal eigenvector of `sum d d^T`, from the 2x2
    /// eigenproblem directly: for `M = [[a, b], [b, d]]` with largest
    /// eigenvalue `l`, `(b, l - a)` is an eigenvector.
    fn principal_angle(theta: &[f64]) -> f64 {
        let (mut a, mut b, mut d) = (0.0, 0.0, 0.0);
        for &t in theta {
            let (s, c) = libm::sincos(t);
            a += c * c;
            b += c * s;
            d += s * s;
        }
        let l = 0.5 * (a + d) + libm::hypot(0.5 * (a - d), b);
        if (l - a).abs() < (l - d).abs() {
            libm::atan2(b, l - d)
        } else {
            libm::atan2(l - a, b)
        }
    }

    /// Difference of two axes modulo pi, in [0, pi/2].
    fn axis_distance(a: f64, b: f64) -> f64 {
        let d = (a - b).rem_euclid(PI);
        d.min(PI - d)
    }

    #[test]
    fn axis_is_the_principal_eigenvector() {
        let theta = [0.3, 0.5 + PI, -0.1, 2.0, 0.4];
        let axis = nematic_axis(&theta).unwrap();
        assert!(axis_distance(axis, principal_angle(&theta)) < 8.0 * EPS);
        let axis = nematic_axis(&[0.3, 0.3 + PI, 0.3 - PI]).unwrap();
        assert!(axis_distance(axis, 0.3) < 4.0 * EPS);
    }

    #[test]
    fn parallel_and_antiparallel_directors_are_ordered() {
        for base in [0.0, 0.7, -2.0, PI / 2.0] {
            let theta = [base, base + PI, base, base - PI, base + 2.0 * PI];
            assert!((s2(&theta).unwrap() - 1.0).abs() < 8.0 * EPS);
            assert!((nematic_order(&theta).unwrap() - 1.0).abs() < 8.0 * EPS);
        }
    }

    #[test]
    fn equally_spaced_axes_have_no_order() {
        // sum_j e^{2 pi i j / k} = 0 for k >= 2: the nematic order vanishes and
        // eq. S2 takes its floor 1/4. Round-off: k terms of size 1.
        for k in [2usize, 3, 4, 7, 16, 100] {
            let theta: Vec<f64> = (0..k).map(|j| 0.2 + PI * j as f64 / k as f64).collect();
            let order = nematic_order(&theta).unwrap();
            assert!(order < 4.0 * EPS * k as f64, "k = {k}: {order}");
            assert!((s2(&theta).unwrap() - 0.25).abs() < 4.0 * EPS * k as f64);
        }
    }

    #[test]
    fn s2_matches_its_definition_and_is_rotation_invariant() {
        let theta = [0.1, 0.4, -0.3, 1.2, 2.9, -1.7];
        let axis = principal_angle(&theta);
        let direct: f64 = theta
            .iter()
            .map(|&t| 0.5 * (3.0 * libm::cos(t - axis).powi(2) - 1.0))
            .sum::<f64>()
            / theta.len() as f64;
        let value = s2(&theta).unwrap();
        assert!((value - direct).abs() < 16.0 * EPS);
        let turned: Vec<f64> = theta.iter().map(|t| t + 1.234).collect();
        assert!((s2(&turned).unwrap() - value).abs() < 16.0 * EPS);
        // two directors at angle delta: S = |cos delta|
        let delta: f64 = 0.6;
        let order = nematic_order(&[1.0, 1.0 + delta]).unwrap();
        assert!((order - libm::cos(delta)).abs() < 4.0 * EPS);
    }

    #[test]
    fn bilayer_strip_is_locally_ordered() {
        // two rows of 10, centre spacing 2.6 along the rows and between them;
        // lower row tails up, upper row tails down: facing each other.
        let c = 1.25;
        let (mut x, mut y, mut theta) = (Vec::new(), Vec::new(), Vec::new());
        for row in 0..2 {
            for k in 0..10 {
                x.push(2.6 * k as f64);
                y.push(2.6 * row as f64);
                theta.push(if row == 0 { PI / 2.0 } else { -PI / 2.0 });
            }
        }
        let local = local_s2(&x, &y, &theta, 4.0 * c).unwrap().unwrap();
        assert!((local - 1.0).abs() < 8.0 * EPS, "{local}");
    }

    #[test]
    fn isolated_particles_are_left_out() {
        // a parallel pair plus one far particle perpendicular to it
        let x = [0.0, 2.6, 100.0];
        let y = [0.0, 0.0, 0.0];
        let theta = [0.0, PI, PI / 2.0];
        let local = local_s2(&x, &y, &theta, 5.0).unwrap().unwrap();
        assert!((local - 1.0).abs() < 8.0 * EPS);
        // a perpendicular pair: axis of {0, pi/2} is degenerate, but each term
        // averages to (1 + (-1/2))/2 or (1/4 + 1/4)/2: both 1/4
        let local = local_s2(&x[..2], &y[..2], &[0.0, PI / 2.0], 5.0)
            .unwrap()
            .unwrap();
        assert!((local - 0.25).abs() < 8.0 * EPS);
        assert_eq!(local_s2(&x, &y, &theta, 1.0), Ok(None));
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(s2(&[]), Err(Error::NoParticles));
        assert_eq!(
            nematic_axis(&[f64::NAN]),
            Err(Error::NonFinite {
                what: "theta",
                index: 0
            })
        );
        assert_eq!(
            local_s2(&[0.0], &[0.0, 1.0], &[0.0], 5.0),
            Err(Error::LengthMismatch {
                expected: 1,
                found: 2
            })
        );
        assert_eq!(
            local_s2(&[0.0], &[0.0], &[0.0], 0.0),
            Err(Error::NonPositive {
                what: "cutoff",
                index: 0
            })
        );
    }
}
