//! Effective viscosity of a particle assembly (paper eq. mu_asm):
//! `mu_asm = gdot mu / E'`, where `E'` is the slope of a least-squares line
//! through the strain curve `E(t)` (eq. SP).

use crate::check::{finite_slices, positive};
use crate::Error;

/// Least-squares line `y ~ intercept + slope t`, returned as
/// `(intercept, slope)`: `slope = sum (t - tm)(y - ym) / sum (t - tm)^2`,
/// `intercept = ym - slope tm`, with `tm`, `ym` the means. Needs at least two
/// distinct abscissae.
pub fn linear_fit(t: &[f64], y: &[f64]) -> Result<(f64, f64), Error> {
    let n = finite_slices(("t", t), &[("y", y)])?;
    if t.iter().all(|&v| v == t[0]) {
        return Err(Error::InvalidParameter {
            what: "linear_fit: needs at least two distinct abscissae",
        });
    }
    let tm = t.iter().sum::<f64>() / n as f64;
    let ym = y.iter().sum::<f64>() / n as f64;
    let (sxx, sxy) = t.iter().zip(y).fold((0.0, 0.0), |(sxx, sxy), (&ti, &yi)| {
        (sxx + (ti - tm) * (ti - tm), sxy + (ti - tm) * (yi - ym))
    });
    let slope = sxy / sxx;
    Ok((ym - slope * tm, slope))
}

/// Effective viscosity `mu_asm = shear_rate mu / E'` (eq. mu_asm), with `E'`
/// the slope of [`linear_fit`]`(t, strain)`. Units are those of `mu` when
/// `shear_rate` and `t` use reciprocal units (e.g. 1/ns and ns).
///
/// A strain that does not grow (`E' <= 0`) means the assembly does not flow:
/// the result is `f64::INFINITY`, the paper's "effectively infinite"
/// viscosity.
pub fn effective_viscosity(
    shear_rate: f64,
    mu: f64,
    t: &[f64],
    strain: &[f64],
) -> Result<f64, Error> {
    positive("shear_rate", shear_rate)?;
    positive("mu", mu)?;
    let (_, slope) = linear_fit(t, strain)?;
    Ok(if slope > 0.0 {
        shear_rate * mu / slope
    } else {
        f64::INFINITY
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;

    const EPS: f64 = f64::EPSILON;

    #[test]
    fn recovers_an_exact_line() {
        let t: Vec<f64> = (0..50).map(|k| 0.2 * k as f64).collect();
        let y: Vec<f64> = t.iter().map(|t| 3.5 - 0.25 * t).collect();
        let (a, b) = linear_fit(&t, &y).unwrap();
        assert!((a - 3.5).abs() < 64.0 * EPS && (b + 0.25).abs() < 64.0 * EPS);
        // a least-squares (not interpolating) case: (0,0), (1,1), (2,0) gives
        // slope 0 and intercept 1/3; (0,0), (1,0), (2,3) gives 3/2 and -1/2
        let (a, b) = linear_fit(&[0.0, 1.0, 2.0], &[0.0, 1.0, 0.0]).unwrap();
        assert!((a - 1.0 / 3.0).abs() < 4.0 * EPS && b.abs() < 4.0 * EPS);
        let (a, b) = linear_fit(&[0.0, 1.0, 2.0], &[0.0, 0.0, 3.0]).unwrap();
        assert!((a + 0.5).abs() < 4.0 * EPS && (b - 1.5).abs() < 4.0 * EPS);
    }

    #[test]
    fn viscosity_of_a_linear_strain() {
        // E(t) = E0 + k t: mu_asm = gdot mu / k
        let t: Vec<f64> = (0..100).map(|k| 0.2 * k as f64).collect();
        for (gdot, k) in [(0.05, 1e-4), (0.1, 3e-3), (0.15, 0.5)] {
            let e: Vec<f64> = t.iter().map(|t| 0.02 + k * t).collect();
            let mu = effective_viscosity(gdot, 1.0, &t, &e).unwrap();
            assert!((mu / (gdot / k) - 1.0).abs() < 1e-12, "{mu}");
        }
        let flat = [0.1; 10];
        assert_eq!(
            effective_viscosity(0.1, 1.0, &t[..10], &flat),
            Ok(f64::INFINITY)
        );
        let falling: Vec<f64> = t.iter().map(|t| 1.0 - t).collect();
        assert_eq!(
            effective_viscosity(0.1, 1.0, &t, &falling),
            Ok(f64::INFINITY)
        );
    }

    #[test]
    fn rejects_bad_input() {
        assert!(matches!(
            linear_fit(&[0.1, 0.1, 0.1], &[1.0, 2.0, 3.0]),
            Err(Error::InvalidParameter { .. })
        ));
        assert!(matches!(
            linear_fit(&[1.0], &[1.0]),
            Err(Error::InvalidParameter { .. })
        ));
        assert_eq!(linear_fit(&[], &[]), Err(Error::NoParticles));
        assert_eq!(
            linear_fit(&[0.0, 1.0], &[1.0]),
            Err(Error::LengthMismatch {
                expected: 2,
                found: 1
            })
        );
        assert_eq!(
            effective_viscosity(0.0, 1.0, &[0.0, 1.0], &[0.0, 1.0]),
            Err(Error::NonPositive {
                what: "shear_rate",
                index: 0
            })
        );
    }
}
