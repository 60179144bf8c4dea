//! The disks as local frames: disk `j` has centre `a_j`, phase `e^{i theta_j}`
//! (its director) and radius `c_j`; its `N` collocation nodes sit at
//! `x_k = a_j + c_j e^{i (theta_j + 2 pi k / N)}`. Fields of disk `j` are
//! written in its frame, at the scaled local position
//! `z = e^{-i theta_j} (x - a_j) / c_j` (`|z| = 1` on its circle), and velocities
//! in the frame of the disk they are imposed on: `U_loc = e^{-i theta_i} U`.
//! A rigid rotation of the whole configuration leaves every local quantity
//! unchanged, so results turn with the configuration to round-off.

use alloc::vec::Vec;

use super::complex::Complex;
use crate::buffer::{filled, zeros, Footprint};
use crate::numerics::geometry::{Disks, Fourier};
use crate::Error;

/// Frames of `Nb` disks and their node positions, sized once.
#[derive(Debug, Clone)]
pub struct Frames {
    pub center: Vec<Complex>,
    pub phase: Vec<Complex>,
    pub radius: Vec<f64>,
    /// Node `k` of disk `i` at index `i N + k`.
    pub nodes: Vec<Complex>,
}

impl Frames {
    /// Room for `n_disks` disks of `n_points` nodes.
    pub fn new(n_points: usize, n_disks: usize) -> Result<Self, Error> {
        Ok(Frames {
            center: filled(Some(n_disks), Complex::ZERO)?,
            phase: filled(Some(n_disks), Complex::ZERO)?,
            radius: zeros(Some(n_disks))?,
            nodes: filled(n_points.checked_mul(n_disks), Complex::ZERO)?,
        })
    }

    /// The memory of [`Frames::new`].
    pub fn footprint(n_points: usize, n_disks: usize) -> Option<Footprint> {
        Footprint::total([
            Footprint::of::<Complex>(n_disks),
            Footprint::of::<Complex>(n_disks),
            Footprint::of::<f64>(n_disks),
            Footprint::of::<Complex>(n_points.checked_mul(n_disks)?),
        ])
    }

    /// Fills the frames from `disks` (which must have the size given to
    /// [`Frames::new`]) and the node tables of `fourier`.
    pub fn set(&mut self, disks: &Disks, fourier: &Fourier) {
        let n = fourier.len();
        for i in 0..disks.len() {
            self.center[i] = Complex::new(disks.x[i], disks.y[i]);
            self.phase[i] = Complex::expi(disks.theta[i]);
            self.radius[i] = disks.radius[i];
            for k in 0..n {
                let (c, s) = fourier.node(k);
                let [x, y] = disks.node(i, c, s);
                self.nodes[i * n + k] = Complex::new(x, y);
            }
        }
    }

    /// Number of disks.
    pub fn len(&self) -> usize {
        self.center.len()
    }

    /// Always false: a workspace holds at least one disk.
    pub fn is_empty(&self) -> bool {
        self.center.is_empty()
    }

    /// `x - a_j`, in the global frame.
    pub fn offset(&self, j: usize, x: Complex) -> Complex {
        x - self.center[j]
    }

    /// Scaled local position `e^{-i theta_j} (x - a_j) / c_j`.
    pub fn local(&self, j: usize, x: Complex) -> Complex {
        (self.phase[j].conj() * self.offset(j, x)).scale(1.0 / self.radius[j])
    }
}

/// Positions of the `n` collocation nodes of every disk, node `k` of disk `i`
/// at index `i n + k` of `out_x`, `out_y` (the layout of a background flow
/// sampled for [`super::MobilityInput`]).
pub fn node_positions(
    disks: &Disks,
    n: usize,
    out_x: &mut [f64],
    out_y: &mut [f64],
) -> Result<(), Error> {
    disks.validate()?;
    let fourier = Fourier::new(n)?;
    let len = n * disks.len();
    for out in [&*out_x, &*out_y] {
        if out.len() != len {
            return Err(Error::LengthMismatch {
                expected: len,
                found: out.len(),
            });
        }
    }
    let mut frames = Frames::new(n, disks.len())?;
    frames.set(disks, &fourier);
    for (m, p) in frames.nodes.iter().enumerate() {
        out_x[m] = p.re;
        out_y[m] = p.im;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;

    #[test]
    fn nodes_follow_the_director_and_local_positions_are_unit() {
        let (x, y, t, r) = ([0.5, 4.0], [-1.0, 2.0], [0.3, -2.0], [1.25, 0.8]);
        let disks = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        let n = 8;
        let (mut px, mut py) = (vec![0.0; 2 * n], vec![0.0; 2 * n]);
        node_positions(&disks, n, &mut px, &mut py).unwrap();
        let fourier = Fourier::new(n).unwrap();
        let mut frames = Frames::new(n, 2).unwrap();
        frames.set(&disks, &fourier);
        for i in 0..2 {
            // node 0 lies along the director
            assert!((px[i * n] - x[i] - r[i] * libm::cos(t[i])).abs() < 1e-15);
            assert!((py[i * n] - y[i] - r[i] * libm::sin(t[i])).abs() < 1e-15);
            for k in 0..n {
                let z = frames.local(i, Complex::new(px[i * n + k], py[i * n + k]));
                let want = Complex::expi(2.0 * core::f64::consts::PI * k as f64 / n as f64);
                assert!((z - want).abs() < 1e-15);
            }
        }
        assert_eq!(
            node_positions(&disks, n, &mut px[1..], &mut py),
            Err(Error::LengthMismatch {
                expected: 16,
                found: 15
            })
        );
    }
}
