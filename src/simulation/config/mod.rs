//! Initial configurations: random boxes ([`random_box`]), bilayer vesicles
//! ([`vesicle`]), square lattices ([`lattice`]) and tiled copies of a
//! cluster ([`tiled`]), built from a small seeded
//! generator ([`rng`]). Each builder returns an owned [`Configuration`] that
//! passes [`Disks::validate`].

use crate::buffer::with_room;
use crate::numerics::geometry::Disks;
use crate::simulation::Particles;
use crate::Error;
use alloc::vec::Vec;

pub mod lattice;
pub mod random_box;
pub mod rng;
pub mod tiled;
pub mod vesicle;

/// `Nb` particles as separate arrays: centres `(x[i], y[i])`, director angles
/// `theta[i]`, radii `radius[i]`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Configuration {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
    pub radius: Vec<f64>,
}

impl Configuration {
    /// No particles yet, with room for `n` (reserved fallibly: `None`, an
    /// overflowed count, or a count too large for memory is
    /// [`Error::OutOfMemory`]).
    fn with_room(n: Option<usize>) -> Result<Self, Error> {
        Ok(Configuration {
            x: with_room(n)?,
            y: with_room(n)?,
            theta: with_room(n)?,
            radius: with_room(n)?,
        })
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// A borrowed [`Disks`] view of the particles.
    pub fn disks(&self) -> Disks<'_> {
        Disks {
            x: &self.x,
            y: &self.y,
            theta: &self.theta,
            radius: &self.radius,
        }
    }

    /// The particles of a simulation with boundary shifts `b` (one per
    /// particle).
    pub fn particles<'a>(&'a self, b: &'a [f64]) -> Particles<'a> {
        Particles {
            x: &self.x,
            y: &self.y,
            theta: &self.theta,
            b,
            radius: &self.radius,
        }
    }

    /// Appends one particle (within the room of [`Configuration::with_room`]:
    /// no allocation).
    fn push(&mut self, center: [f64; 2], theta: f64, radius: f64) {
        self.x.push(center[0]);
        self.y.push(center[1]);
        self.theta.push(theta);
        self.radius.push(radius);
    }
}
