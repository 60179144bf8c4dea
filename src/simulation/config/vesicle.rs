//! A circular bilayer vesicle: two concentric rings of particles with their
//! tails (directors, `alpha = 0` of eq. bc-type) facing each other across the
//! midplane of radius `R`.
//!
//! With `d = c + gap/2`, the leaflets have radii `R_in = R - d` and
//! `R_out = R + d`, so facing particles are `2c + gap` apart. Given the
//! inner count `n_in`, `R` is set so that inner neighbours have surface gap
//! `gap`: the chord `2 R_in sin(pi/n_in) = 2d`, i.e. `R_in = d / sin(pi/n_in)`.
//! `n_in` is the integer for which the counts are closest to the ratio of
//! the circumferences, `n_in / n ~ R_in / (R_in + R_out)`, with at least
//! three particles a leaflet. The outer spacing then differs from the inner
//! one by the rounding of `n_in` only (paper's radius and gap 0.5: outer gap
//! 0.527 for `n = 60`, 0.508 for `n = 200`).

use super::Configuration;
use crate::check::positive;
use crate::Error;
use core::f64::consts::PI;

/// `n >= 6` particles of radius `radius` in a bilayer ring centred at
/// `center` (see the module notes). Particles `0..n_in` form the inner
/// leaflet (directors pointing outward, `theta = phi`), the rest the outer
/// leaflet (directors pointing to the centre, `theta = phi + pi`), each
/// counter-clockwise from polar angle `phi = 0`. Fails if the result does not
/// pass [`crate::numerics::geometry::Disks::validate`].
pub fn vesicle(n: usize, radius: f64, gap: f64, center: [f64; 2]) -> Result<Configuration, Error> {
    if n < 6 {
        return Err(Error::InvalidParameter {
            what: "vesicle: needs at least 6 particles (3 a leaflet)",
        });
    }
    positive("radius", radius)?;
    positive("gap", gap)?;
    for (index, v) in center.into_iter().enumerate() {
        if !v.is_finite() {
            return Err(Error::NonFinite {
                what: "center",
                index,
            });
        }
    }
    let d = radius + 0.5 * gap;
    let inner_radius = |n_in: usize| d / libm::sin(PI / n_in as f64);
    let mismatch = |n_in: usize| {
        let r_in = inner_radius(n_in);
        (n_in as f64 - n as f64 * r_in / (2.0 * r_in + 2.0 * d)).abs()
    };
    // n >= 6, so the range is not empty and the fallback never applies
    let n_in = (3..=n - 3)
        .min_by(|&a, &b| mismatch(a).total_cmp(&mismatch(b)))
        .unwrap_or(3);
    let r_in = inner_radius(n_in);
    let mut c = Configuration::with_room(Some(n))?;
    for (count, r, turn) in [(n_in, r_in, 0.0), (n - n_in, r_in + 2.0 * d, PI)] {
        for k in 0..count {
            let phi = 2.0 * PI * k as f64 / count as f64;
            let (s, co) = libm::sincos(phi);
            c.push([center[0] + r * co, center[1] + r * s], phi + turn, radius);
        }
    }
    c.disks().validate()?;
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leaflets_face_each_other_at_the_requested_gap() {
        let (c, gap, center) = (1.25, 0.5, [2.0, 1.0]);
        for n in [6usize, 12, 40, 98, 200] {
            let v = vesicle(n, c, gap, center).unwrap();
            assert_eq!(v.len(), n);
            let d = v.disks();
            // inner leaflet: directors outward, neighbours at gap `gap`
            let n_in = (0..n)
                .take_while(|&i| {
                    let (rx, ry) = (v.x[i] - center[0], v.y[i] - center[1]);
                    libm::cos(v.theta[i]) * rx + libm::sin(v.theta[i]) * ry > 0.0
                })
                .count();
            assert!(n_in >= 3 && n_in <= n - n_in);
            assert!((d.gap(0, 1) - gap).abs() < 1e-12, "n {n}: {}", d.gap(0, 1));
            // facing particles at polar angle 0: centres 2c + gap apart
            assert!((d.gap(0, n_in) - gap).abs() < 1e-12);
            // outer leaflet: directors point at the centre
            for i in n_in..n {
                let (rx, ry) = (center[0] - v.x[i], center[1] - v.y[i]);
                let r = libm::hypot(rx, ry);
                let dot = libm::cos(v.theta[i]) * rx / r + libm::sin(v.theta[i]) * ry / r;
                assert!((dot - 1.0).abs() < 1e-12);
            }
            // counts in proportion to the circumferences, to within rounding
            // (n = 6 is clamped to 3 + 3)
            let r_in = libm::hypot(v.x[0] - center[0], v.y[0] - center[1]);
            let r_out = libm::hypot(v.x[n_in] - center[0], v.y[n_in] - center[1]);
            let ideal = n as f64 * r_in / (r_in + r_out);
            assert!(
                n == 6 || (n_in as f64 - ideal).abs() <= 0.5,
                "n {n}: {n_in} vs {ideal}"
            );
        }
    }

    #[test]
    fn rejects_bad_input() {
        assert!(matches!(
            vesicle(5, 1.25, 0.5, [0.0, 0.0]),
            Err(Error::InvalidParameter { .. })
        ));
        assert_eq!(
            vesicle(20, 1.25, 0.0, [0.0, 0.0]),
            Err(Error::NonPositive {
                what: "gap",
                index: 0
            })
        );
        assert_eq!(
            vesicle(20, -1.0, 0.5, [0.0, 0.0]),
            Err(Error::NonPositive {
                what: "radius",
                index: 0
            })
        );
        assert_eq!(
            vesicle(20, 1.0, 0.5, [0.0, f64::INFINITY]),
            Err(Error::NonFinite {
                what: "center",
                index: 1
            })
        );
    }
}
