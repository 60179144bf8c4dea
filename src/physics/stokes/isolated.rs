//! The mobility of isolated disks ("free draining"): the velocities when
//! hydrodynamic interactions between particles are switched off. Each disk
//! moves as if alone in the background flow (DESIGN.md's single-disk laws):
//!
//! ```text
//! v_i     = F_i (1/2 - ln c_i) / (4 pi mu) + <u_inf>_i,
//! omega_i = T_i / (4 pi mu c_i^2) + <(x - a_i)^perp . u_inf>_i / c_i^2,
//! ```
//!
//! `<.>_i` the mean over the circle, taken by the trapezoid rule on the `N`
//! nodes: exactly what the many-body solve gives for one disk. No Stokes kernel
//! is evaluated.
//!
//! The translational mobility `(1/2 - ln c)/(4 pi mu)` carries the 2D Stokes
//! paradox: the Stokeslet `-log|r|` of the paper fixes the length unit (1 nm)
//! as the distance at which it vanishes, and the mobility is positive only for
//! `c < e^{1/2} = 1.6487` nm. Larger radii are rejected here, where they would
//! make particles move against their forces. (In the many-body solve the
//! forces of the HAP model sum to zero, and for net-force-free loads the unit
//! drops out.)

use core::f64::consts::PI;

use super::mobility::MobilityInput;
use crate::check::length;
use crate::numerics::geometry::Fourier;
use crate::Error;

/// Radii for which the isolated-disk mobility is positive: `c < e^{1/2}` nm.
pub fn check_radii(radius: &[f64]) -> Result<(), Error> {
    match radius.iter().any(|&c| libm::log(c) >= 0.5) {
        true => Err(Error::InvalidParameter {
            what: "free draining needs radii below e^(1/2) = 1.6487 nm (2D Stokes paradox)",
        }),
        false => Ok(()),
    }
}

/// Writes the isolated-disk velocities for `input`, whose background flow (if
/// any) is sampled at the nodes of `fourier` on each disk.
pub fn isolated_mobility(
    input: &MobilityInput,
    fourier: &Fourier,
    vx: &mut [f64],
    vy: &mut [f64],
    omega: &mut [f64],
) -> Result<(), Error> {
    input.validate(fourier.len())?;
    let disks = &input.disks;
    let nb = disks.len();
    for s in [&*vx, &*vy, &*omega] {
        length(nb, s.len())?;
    }
    check_radii(disks.radius)?;
    let n = fourier.len();
    let mu4pi = 4.0 * PI * input.mu;
    for i in 0..nb {
        let c = disks.radius[i];
        let (mut u, mut v, mut w) = (0.0, 0.0, 0.0);
        if let Some((bx, by)) = input.background {
            for k in 0..n {
                let (ck, sk) = fourier.node(k);
                let [px, py] = disks.node(i, ck, sk);
                let (ux, uy) = (bx[i * n + k], by[i * n + k]);
                u += ux;
                v += uy;
                w += (px - disks.x[i]) * uy - (py - disks.y[i]) * ux;
            }
        }
        let mean = 1.0 / n as f64;
        let mobility = (0.5 - libm::log(c)) / mu4pi;
        vx[i] = input.fx[i] * mobility + u * mean;
        vy[i] = input.fy[i] * mobility + v * mean;
        omega[i] = input.torque[i] / (mu4pi * c * c) + w * mean / (c * c);
    }
    Ok(())
}
