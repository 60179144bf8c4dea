//! The thermal drift `kBT div A = kBT div (P M P)` (the constant `m Q` of
//! `A` has no divergence), by a random finite difference (Delong, Usabiaga, Donev, "Brownian dynamics without Green's functions",
//! J. Chem. Phys. 140, 134110, 2014):
//!
//! `D = (kBT / delta) [A(q + delta/2 W~) - A(q - delta/2 W~)] W~`,
//! `W~_k = normal(seed, step, Drift, k)` (not projected: `E[W~ W~^T] = I`),
//!
//! so `E[D] = kBT sum_j d_j A_ij + O(delta^2)`. `delta` = [`RFD_STEP`] times
//! the smallest radius (nm for the translations, rad for the angles): the
//! bias is about `(delta / l)^2` relative, `l` the length on which `M`
//! varies (the smallest gap: 1e-7 at a gap of 0.4 nm), while the solves'
//! relative error `t` (GMRES tolerance) enters as `t l / delta` (3e-10 there
//! at the default `t = 1e-13`). Two mobility solves.

use crate::check::{length, within};
use crate::numerics::geometry::Disks;
use crate::physics::brownian::projection::{KBT, KBT_RANGE};
use crate::physics::brownian::stream::{fill_normal, Stream};
use crate::physics::brownian::workspace::ThermalWorkspace;
use crate::simulation::Simulation;
use crate::Error;

/// The random finite difference's step, relative to the smallest radius.
pub const RFD_STEP: f64 = 1e-4;

/// The random finite difference's step `delta` (nm) for disks of radii
/// `radius`: [`RFD_STEP`] times the smallest.
pub fn rfd_delta(radius: &[f64]) -> f64 {
    RFD_STEP * radius.iter().fold(f64::INFINITY, |m, &r| m.min(r))
}

/// The gap (nm) from which the random finite difference's displaced
/// configurations cannot overlap: each disk moves by `delta/2 |W~|`, and a
/// component of `W~` is at most 8.57 in magnitude (the stream's bound,
/// [`crate::physics::brownian::stream`]), so a pair's gap shrinks by at most
/// `2 (delta / 2) sqrt(2) 8.57 = 12.1 delta`; this is `13 delta`
/// (1.6e-3 nm for `c` = 1.25 nm). The thermal step's hard core is never
/// closer ([`crate::simulation::step`]).
pub fn rfd_clearance(radius: &[f64]) -> f64 {
    13.0 * rfd_delta(radius)
}

impl Simulation {
    /// One sample of the thermal drift velocities `(vx, vy, omega)` at
    /// temperature `kbt` (pN nm) from the stream `(seed, step)` (module doc);
    /// its mean is `kBT div (P M P)`. The state is displaced and restored bit
    /// for bit. Errors: `NonFinite`/`OutOfRange` naming `kBT`,
    /// `LengthMismatch`, `Overlap` (a displaced configuration overlaps),
    /// `NoConvergence`; nothing is written on error, the state unchanged.
    /// Allocates nothing.
    pub fn thermal_drift(
        &mut self,
        kbt: f64,
        (seed, step): (u64, u64),
        ws: &mut ThermalWorkspace,
        vx: &mut [f64],
        vy: &mut [f64],
        omega: &mut [f64],
    ) -> Result<(), Error> {
        within("kBT", 0, kbt, KBT, KBT_RANGE)?;
        let nb = self.len();
        length(3 * nb, ws.direction.len())?;
        for v in [&*vx, &*vy, &*omega] {
            length(nb, v.len())?;
        }
        self.fresh = false;
        fill_normal(seed, step, Stream::Drift, &mut ws.direction);
        let delta = rfd_delta(&self.radius);
        for (part, s) in
            ws.saved
                .chunks_mut(nb)
                .zip([&self.state.x, &self.state.y, &self.state.theta])
        {
            part.copy_from_slice(s);
        }
        let mut sampled = self.displaced_product(ws, 0.5 * delta, false);
        if sampled.is_ok() {
            sampled = self.displaced_product(ws, -0.5 * delta, true);
        }
        for (part, s) in
            ws.saved
                .chunks(nb)
                .zip([&mut self.state.x, &mut self.state.y, &mut self.state.theta])
        {
            s.copy_from_slice(part);
        }
        sampled?;
        let scale = kbt / delta;
        for (k, out) in [vx, vy, omega].into_iter().enumerate() {
            for (i, o) in out.iter_mut().enumerate() {
                let j = k * nb + i;
                *o = scale * (ws.plus[j] - ws.root[j]);
            }
        }
        Ok(())
    }

    /// `A(q_saved + h W~) W~` into `ws.plus` (`minus` false) or `ws.root`.
    fn displaced_product(
        &mut self,
        ws: &mut ThermalWorkspace,
        h: f64,
        minus: bool,
    ) -> Result<(), Error> {
        let nb = self.len();
        let coordinates = [&mut self.state.x, &mut self.state.y, &mut self.state.theta];
        for ((s, saved), w) in coordinates
            .into_iter()
            .zip(ws.saved.chunks(nb))
            .zip(ws.direction.chunks(nb))
        {
            for i in 0..nb {
                s[i] = saved[i] + h * w[i];
            }
        }
        let disks = Disks {
            x: &self.state.x,
            y: &self.state.y,
            theta: &self.state.theta,
            radius: &self.radius,
        };
        disks.validate_in(&mut self.cells)?;
        let out = if minus { &mut ws.root } else { &mut ws.plus };
        self.projected_mobility(&mut ws.input, &ws.direction, out)
    }
}
