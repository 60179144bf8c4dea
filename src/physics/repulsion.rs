//! Steric repulsion between particle surfaces (paper eqs. free_energy, FandTdef):
//!
//! ```text
//! E_rep = (M/2) sum_{j != i} P(s_ij),   s_ij = (|a_i - a_j| - c_i - c_j) / rho0,
//! P(s) = 1 - sin(pi s / 2) for 0 <= s < 1,   P(s) = 0 for s >= 1,
//! F_i = -(M/rho0) sum_{j != i} (a_i - a_j)/|a_i - a_j| P'(s_ij) = -dE_rep/da_i.
//! ```
//!
//! (The paper writes `2c` for equal radii.) The repulsion is central and adds no
//! torque. `P` is continuous with `P(1) = 0` and `P'(1) = 0`, so the force is
//! continuous at the cut-off.

use core::cmp::Ordering;
use core::f64::consts::FRAC_PI_2;
use core::ops::ControlFlow;

use crate::check::{length, positive};
use crate::numerics::geometry::cells::Cells;
use crate::numerics::geometry::Disks;
use crate::Error;

/// The repulsion profile `P(s)`.
pub fn profile(s: f64) -> f64 {
    if s < 1.0 {
        1.0 - libm::sin(FRAC_PI_2 * s)
    } else {
        0.0
    }
}

/// Its derivative `P'(s) = -(pi/2) cos(pi s / 2)` for `s < 1`, else 0.
pub fn profile_derivative(s: f64) -> f64 {
    if s < 1.0 {
        -FRAC_PI_2 * libm::cos(FRAC_PI_2 * s)
    } else {
        0.0
    }
}

/// Writes the repulsion forces into `fx, fy` (overwriting) and returns the
/// repulsion energy. `modulus` is `M` (`>= 0`), `distance` is `rho0` (`> 0`).
/// The disks must not overlap (see [`Disks::validate`]). Errors (nothing
/// written): output lengths other than the number of disks, bad parameters.
/// `O(Nb^2)`: [`repulsion_in`] is the same in `O(Nb)`.
pub fn repulsion(
    disks: &Disks,
    modulus: f64,
    distance: f64,
    fx: &mut [f64],
    fy: &mut [f64],
) -> Result<f64, Error> {
    check(disks, modulus, distance, fx, fy)?;
    fx.fill(0.0);
    fy.fill(0.0);
    let mut energy = 0.0;
    for i in 0..disks.len() {
        for j in i + 1..disks.len() {
            let Some((e, scale)) = pair(disks, modulus, distance, i, j) else {
                continue;
            };
            energy += e;
            let (dx, dy) = (disks.x[i] - disks.x[j], disks.y[i] - disks.y[j]);
            fx[i] += scale * dx;
            fy[i] += scale * dy;
            fx[j] -= scale * dx;
            fy[j] -= scale * dy;
        }
    }
    Ok(energy)
}

/// [`repulsion`] through `cells` (room for the disks): only the pairs closer
/// than `2 max c + rho0` can repel, and those are visited per particle in
/// increasing partner index, each pair's terms computed as in
/// [`repulsion`] (`i < j`), so every force and the energy are the same bit
/// for bit (particle `k` gets its partners' terms in that order there too).
/// `O(Nb)`. Errors: those of [`repulsion`] and of [`Cells::build`].
pub fn repulsion_in(
    disks: &Disks,
    modulus: f64,
    distance: f64,
    (fx, fy): (&mut [f64], &mut [f64]),
    cells: &mut Cells,
) -> Result<f64, Error> {
    check(disks, modulus, distance, fx, fy)?;
    cells.build(disks.x, disks.y, 2.0 * disks.largest_radius() + distance)?;
    fx.fill(0.0);
    fy.fill(0.0);
    let mut energy = 0.0;
    for k in 0..disks.len() {
        let _ = cells.around([disks.x[k], disks.y[k]], |j| -> ControlFlow<()> {
            let (i, j, sign) = match j.cmp(&k) {
                Ordering::Equal => return ControlFlow::Continue(()),
                Ordering::Less => (j, k, -1.0),
                Ordering::Greater => (k, j, 1.0),
            };
            if let Some((e, scale)) = pair(disks, modulus, distance, i, j) {
                let (dx, dy) = (disks.x[i] - disks.x[j], disks.y[i] - disks.y[j]);
                if sign > 0.0 {
                    energy += e;
                    fx[k] += scale * dx;
                    fy[k] += scale * dy;
                } else {
                    fx[k] -= scale * dx;
                    fy[k] -= scale * dy;
                }
            }
            ControlFlow::Continue(())
        });
    }
    Ok(energy)
}

/// The parameters and lengths checked.
fn check(disks: &Disks, modulus: f64, distance: f64, fx: &[f64], fy: &[f64]) -> Result<(), Error> {
    positive("repulsion distance", distance)?;
    if !(modulus.is_finite() && modulus >= 0.0) {
        return Err(Error::InvalidParameter {
            what: "repulsion modulus must be finite and >= 0",
        });
    }
    length(disks.len(), fx.len())?;
    length(disks.len(), fy.len())
}

/// The energy `M P(s_ij)` and force scale `-(M / rho0) P'(s_ij) / |a_i - a_j|`
/// of the pair `i < j`; `None` beyond the cut-off (`s_ij >= 1`).
fn pair(disks: &Disks, modulus: f64, distance: f64, i: usize, j: usize) -> Option<(f64, f64)> {
    let s = disks.gap(i, j) / distance;
    if s >= 1.0 {
        return None;
    }
    let d = disks.distance(i, j);
    Some((
        modulus * profile(s),
        -modulus / distance * profile_derivative(s) / d,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profile_values() {
        assert_eq!(profile(0.0), 1.0);
        assert!(profile(1.0) == 0.0 && profile(3.0) == 0.0);
        assert!((profile(0.5) - (1.0 - libm::sqrt(0.5))).abs() < 1e-15);
        assert!((profile_derivative(0.0) + FRAC_PI_2).abs() < 1e-15);
        assert!(profile_derivative(0.999999).abs() < 1e-5);
    }

    #[test]
    fn force_is_minus_energy_gradient() {
        let mut x = [0.0, 2.7, 1.3, 5.3];
        let mut y = [0.0, 0.1, 2.4, 0.0];
        let t = [0.0; 4];
        let r = [1.25, 1.25, 1.1, 1.25];
        let (m, rho0) = (2.0, 0.5);
        let energy = |x: &[f64], y: &[f64]| {
            let d = Disks {
                x,
                y,
                theta: &t,
                radius: &r,
            };
            let (mut a, mut b) = ([0.0; 4], [0.0; 4]);
            repulsion(&d, m, rho0, &mut a, &mut b).unwrap()
        };
        let (mut fx, mut fy) = ([0.0; 4], [0.0; 4]);
        let d = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        assert!(d.validate().is_ok());
        let e0 = repulsion(&d, m, rho0, &mut fx, &mut fy).unwrap();
        assert!(e0 > 0.0);
        let h = 1e-6;
        for i in 0..4 {
            for (axis, f) in [(0, fx[i]), (1, fy[i])] {
                let c = if axis == 0 { &mut x } else { &mut y };
                c[i] += h;
                let ep = energy(&x, &y);
                let c = if axis == 0 { &mut x } else { &mut y };
                c[i] -= 2.0 * h;
                let em = energy(&x, &y);
                let c = if axis == 0 { &mut x } else { &mut y };
                c[i] += h;
                // Central difference error ~ h^2 |E'''| ~ 1e-12 (M pi^3/(8 rho0^3) ~ 62).
                assert!(
                    (f + (ep - em) / (2.0 * h)).abs() < 1e-8,
                    "i {i} axis {axis}"
                );
            }
        }
        assert!(fx.iter().sum::<f64>().abs() < 1e-14 && fy.iter().sum::<f64>().abs() < 1e-14);
    }
}
