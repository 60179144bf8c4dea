//! The Stokeslet and the rotlet of a disk, centred at the disk's centre
//! (paper eq. velocity, after Power and Miranda 1987), in complex form with
//! `zeta = x - a` and velocity `U = u + i v`:
//!
//! - Stokeslet of force `F = F_x + i F_y`:
//!   `S F = (1 / (4 pi mu)) [ -F log|zeta| + (F + conj(F) zeta / conj(zeta)) / 2 ]`,
//!   the complex form of `(1/(4 pi mu)) (-log|r| I + r r^T / |r|^2) F`;
//!   its pressure is `F . r / (2 pi |r|^2)`;
//! - rotlet of torque `T`: `R T = (T / (4 pi mu)) i zeta / |zeta|^2`, the complex
//!   form of `(T/(4 pi mu)) r^perp / |r|^2`; its pressure is zero.
//!
//! The fluid outside a circle around the centre pulls on what is inside with
//! force `-F` and torque `-T` (the traction integrals; tested in
//! [`super::exterior`]): a disk that carries these fields is held in balance by
//! an applied force `F` and torque `T`.

use alloc::vec::Vec;
use core::f64::consts::PI;

use super::complex::Complex;
use super::frames::Frames;
use crate::buffer::{filled, zeros, Footprint};
use crate::Error;

/// Stokeslet velocity at `zeta = x - a` for force `f` in a fluid of viscosity `mu`,
/// from `|zeta|^2` alone (no square root): `zeta / conj(zeta) = zeta^2 / |zeta|^2`,
/// `log|zeta| = log(|zeta|^2) / 2`. `|zeta|^2` neither overflows nor
/// underflows for offsets between points within
/// [`crate::numerics::geometry::disks::COORDINATES`] outside the disks
/// (radii at least 1e-3 nm).
pub fn stokeslet(f: Complex, mu: f64, zeta: Complex) -> Complex {
    let r2 = zeta.norm_sqr();
    let dyad = (f + (f.conj() * zeta * zeta).scale(1.0 / r2)).scale(0.5);
    (dyad - f.scale(0.5 * libm::log(r2))).scale(1.0 / (4.0 * PI * mu))
}

/// Rotlet velocity at `zeta = x - a` for torque `t` in a fluid of viscosity `mu`.
pub fn rotlet(t: f64, mu: f64, zeta: Complex) -> Complex {
    (Complex::I * zeta.conj().recip()).scale(t / (4.0 * PI * mu))
}

/// The forces and torques applied to `Nb` disks and the viscosity: the
/// strengths of their Stokeslets and rotlets.
#[derive(Debug, Clone)]
pub struct Loads {
    pub force: Vec<Complex>,
    pub torque: Vec<f64>,
    pub mu: f64,
}

impl Loads {
    /// Zero loads on `n_disks` disks, `mu = 1`.
    pub fn new(n_disks: usize) -> Result<Self, Error> {
        Ok(Loads {
            force: filled(Some(n_disks), Complex::ZERO)?,
            torque: zeros(Some(n_disks))?,
            mu: 1.0,
        })
    }

    /// The memory of [`Loads::new`].
    pub fn footprint(n_disks: usize) -> Option<Footprint> {
        Footprint::total([
            Footprint::of::<Complex>(n_disks),
            Footprint::of::<f64>(n_disks),
        ])
    }

    /// Copies the loads (slices of the size given to [`Loads::new`]).
    pub fn set(&mut self, fx: &[f64], fy: &[f64], torque: &[f64], mu: f64) {
        for (j, f) in self.force.iter_mut().enumerate() {
            *f = Complex::new(fx[j], fy[j]);
        }
        self.torque.copy_from_slice(torque);
        self.mu = mu;
    }

    /// Velocity at `x` of the Stokeslets and rotlets of all disks, centred at
    /// the centres of `frames`.
    pub fn velocity(&self, frames: &Frames, x: Complex) -> Complex {
        let mut u = Complex::ZERO;
        for j in 0..self.force.len() {
            u += self.of_disk(frames, j, x);
        }
        u
    }

    /// Velocity at `x` of the Stokeslet and rotlet of disk `j` alone.
    pub fn of_disk(&self, frames: &Frames, j: usize, x: Complex) -> Complex {
        let zeta = frames.offset(j, x);
        stokeslet(self.force[j], self.mu, zeta) + rotlet(self.torque[j], self.mu, zeta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_tensor_forms() {
        let mu = 0.7;
        let (fx, fy, t) = (0.3, -1.1, 0.45);
        for (x, y) in [(1.3, 0.2), (-0.4, 2.5), (-3.0, -1.0)] {
            let r2: f64 = x * x + y * y;
            let lr = 0.5 * libm::log(r2);
            let rf = x * fx + y * fy;
            let s = 1.0 / (4.0 * PI * mu);
            let u = s * (-lr * fx + x * rf / r2);
            let v = s * (-lr * fy + y * rf / r2);
            let z = Complex::new(x, y);
            let got = stokeslet(Complex::new(fx, fy), mu, z);
            assert!((got.re - u).abs() < 1e-15 && (got.im - v).abs() < 1e-15);
            let got = rotlet(t, mu, z);
            assert!((got.re + s * t * y / r2).abs() < 1e-15);
            assert!((got.im - s * t * x / r2).abs() < 1e-15);
        }
    }
}
