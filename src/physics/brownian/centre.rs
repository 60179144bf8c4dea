//! The net-force modes: the centre of the particles diffuses with the
//! free-draining mobility (module doc of [`crate::physics::brownian`]).
//!
//! With `Q = I - P` on the translations (`Q v` = the means of `v_x` and of
//! `v_y`, repeated on every particle; torques not touched) and `D` the
//! free-draining mobility, `D_ii = m_i = (1/2 - ln c_i) / (4 pi mu)`
//! ([`crate::physics::stokes::isolated`]), the noise's mobility on the net-force modes
//! is
//!
//! `Q D Q = m Q`, `m = mean_i m_i`,
//!
//! so a net force `F` (spread evenly) moves the centre at `m F / Nb`: the
//! centre diffuses with `kBT m / Nb`, an isolated disk with `kBT m`. `m > 0`
//! needs every radius below `e^{1/2}` = 1.6487 nm (2D Stokes paradox;
//! [`crate::physics::stokes::isolated::check_radii`]). Its noise needs no square root:
//! `(m Q)^{1/2} W = sqrt(m) Q W`, the means of `W` that `P W` removed.

use core::f64::consts::PI;

use crate::physics::stokes::isolated::check_radii;
use crate::Error;

/// `m = mean_i (1/2 - ln c_i) / (4 pi mu)`, nm/(pN ns), the mobility of the
/// net-force modes. Errors: `InvalidParameter` when a radius is at least
/// `e^{1/2}` nm (then `m_i <= 0`).
pub fn centre_mobility(radius: &[f64], mu: f64) -> Result<f64, Error> {
    check_radii(radius).map_err(|_| Error::InvalidParameter {
        what: "kbt: thermal noise needs radii below e^(1/2) = 1.6487 nm (the net-force modes \
               take the isolated-disk mobility; 2D Stokes paradox)",
    })?;
    let sum = radius.iter().map(|&c| 0.5 - libm::log(c)).sum::<f64>();
    Ok(sum / (4.0 * PI * mu * radius.len() as f64))
}

/// Adds `s Q W` to the generalised vector `v` (length `3 nb`): `s mean_x` to
/// every `v_x`, `s mean_y` to every `v_y`, `[mean_x, mean_y]` the means of
/// `W`'s translations ([`super::projection::project_net_force`] returns them).
pub fn add_net_force_part(v: &mut [f64], s: f64, means: [f64; 2]) {
    let nb = v.len() / 3;
    for (part, mean) in v[..2 * nb].chunks_mut(nb).zip(means) {
        for x in part {
            *x += s * mean;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mobility_is_the_mean_isolated_one_and_refuses_large_radii() {
        let m = centre_mobility(&[1.0, 1.0], 1.0).unwrap();
        assert_eq!(m, 0.5 / (4.0 * PI));
        let m2 = centre_mobility(&[1.0, 1.25], 2.0).unwrap();
        let want = (1.0 - libm::log(1.25)) / (2.0 * 8.0 * PI);
        assert!((m2 - want).abs() <= 4.0 * f64::EPSILON * want);
        let e = centre_mobility(&[1.25, 1.65], 1.0).unwrap_err();
        assert!(
            matches!(e, Error::InvalidParameter { what } if what.starts_with("kbt")),
            "{e:?}"
        );
    }

    #[test]
    fn the_net_force_part_adds_the_means() {
        let mut v = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        add_net_force_part(&mut v, 2.0, [0.5, -1.0]);
        assert_eq!(v, [2.0, 3.0, 1.0, 2.0, 5.0, 6.0]);
    }
}
