//! What a caller reads off a simulation besides positions: the fields at
//! arbitrary points and the diagnostics of paper section IV.

use crate::check::{finite_result, length, targets};
use crate::numerics::geometry::Disks;
use crate::physics::stokes::{fluid_velocity, fluid_velocity_gradient};
use crate::physics::yukawa::density::density;
use crate::simulation::accuracy::predicted_error_in;
use crate::simulation::diagnostics::order::{particle_local_s2, particle_local_s2_in};
use crate::simulation::diagnostics::{area, order, strain};
use crate::simulation::{Energy, Simulation};
use crate::Error;

const NO_HYDROPHOBIC: Error = Error::InvalidParameter {
    what: "the order parameter needs hydrophobic attraction switched on",
};

const NO_HYDRODYNAMICS: Error = Error::InvalidParameter {
    what: "the fluid velocity needs hydrodynamics switched on",
};

/// Diagnostics of the current state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diagnostics {
    /// Free energy, hydrophobic and repulsion parts (eq. free_energy).
    pub energy: Energy,
    /// Orientational order `S2` (eq. S2, as printed: 1/4 for isotropic directors).
    pub s2: f64,
    /// Local order `S2~` with neighbours within `4c` (eq. localS2); `None`
    /// when every particle is isolated.
    pub local_s2: Option<f64>,
    /// Strain parameter `E` (eq. SP) against the reference configuration,
    /// weights with length `4c`; `None` when it is undefined (fewer than
    /// three particles, or collinear neighbours).
    pub strain: Option<f64>,
    /// Solid area fraction of the assembly.
    pub area_fraction: f64,
    /// Centre of mass (equal weights).
    pub center_of_mass: [f64; 2],
    /// The smallest surface gap over all pairs, nm (infinite for one
    /// particle).
    pub closest_gap: f64,
    /// The accuracy model's error estimate at the current points per
    /// particle and the worst pair ([`crate::simulation::accuracy::predicted_error`]): above
    /// a run's requested tolerance, pairs have come closer than its points
    /// resolve.
    pub predicted_error: f64,
}

impl Simulation {
    /// The length `c` of the diagnostics' cut-offs: the largest radius.
    fn diagnostic_radius(&self) -> f64 {
        self.radius.iter().copied().fold(0.0, f64::max)
    }

    /// Makes the current positions the reference configuration of the strain
    /// parameter `E` (by default, the initial positions).
    pub fn set_reference(&mut self) {
        self.reference_x.copy_from_slice(&self.state.x);
        self.reference_y.copy_from_slice(&self.state.y);
    }

    /// The diagnostics of the current state (computing the energy if needed).
    /// Allocates nothing (the convex hull of the area fraction is built in
    /// a buffer reserved at creation); `O(Nb log Nb)` for the hull's sort
    /// and `O(Nb^2)` for the strain (README).
    pub fn diagnostics(&mut self) -> Result<Diagnostics, Error> {
        let energy = self.dynamics()?.energy;
        let c = self.diagnostic_radius();
        let s = &self.state;
        let disks = Disks {
            x: &s.x,
            y: &s.y,
            theta: &s.theta,
            radius: &self.radius,
        };
        Ok(Diagnostics {
            energy,
            s2: order::s2(&s.theta)?,
            local_s2: order::local_s2_in(&s.x, &s.y, &s.theta, 4.0 * c, &mut self.cells)?,
            strain: strain::strain(&self.reference_x, &self.reference_y, &s.x, &s.y, 4.0 * c).ok(),
            area_fraction: area::solid_area_fraction_in(&s.x, &s.y, &self.radius, &mut self.hull)?,
            center_of_mass: area::center_of_mass(&s.x, &s.y)?,
            closest_gap: disks.min_gap_in(&mut self.cells)?,
            predicted_error: predicted_error_in(&disks, self.options.points, &mut self.cells)?,
        })
    }

    /// The water order parameter `u` at targets outside the particles, for the
    /// current state. Errors: hydrophobic attraction switched off
    /// (`InvalidParameter`), a target inside a particle, length mismatch,
    /// targets not finite or beyond [`crate::numerics::geometry::disks::COORDINATES`],
    /// a value that is not finite (never returned with success).
    pub fn order_parameter(&mut self, tx: &[f64], ty: &[f64], u: &mut [f64]) -> Result<(), Error> {
        if self.yukawa.is_none() {
            return Err(NO_HYDROPHOBIC);
        }
        self.dynamics()?;
        self.yukawa
            .as_ref()
            .ok_or(NO_HYDROPHOBIC)?
            .evaluate(tx, ty, u, None)
    }

    /// The fluid velocity at targets, for the current state; a target inside a
    /// particle gets its rigid velocity. Errors: hydrodynamics switched off
    /// (`InvalidParameter`), length mismatch, targets not finite
    /// (`NonFinite`) or beyond [`crate::numerics::geometry::disks::COORDINATES`]
    /// (`OutOfRange`), a velocity that is not finite (`NonFinite`, never
    /// returned with success).
    pub fn fluid_velocity(
        &mut self,
        tx: &[f64],
        ty: &[f64],
        ux: &mut [f64],
        uy: &mut [f64],
    ) -> Result<(), Error> {
        if self.mobility.is_none() {
            return Err(NO_HYDRODYNAMICS);
        }
        let m = tx.len();
        targets(tx, ty)?;
        length(m, ux.len())?;
        length(m, uy.len())?;
        self.dynamics()?;
        let ws = self.mobility.as_ref().ok_or(NO_HYDRODYNAMICS)?;
        fluid_velocity(ws, tx, ty, None, ux, uy)?;
        if !self.flow.is_none() {
            let disks = Disks {
                x: &self.state.x,
                y: &self.state.y,
                theta: &self.state.theta,
                radius: &self.radius,
            };
            for k in 0..m {
                if disks.containing(tx[k], ty[k]).is_none() {
                    let [u, v] = self.flow.velocity(tx[k], ty[k]);
                    ux[k] += u;
                    uy[k] += v;
                }
            }
        }
        finite_result("fluid velocity x", ux)?;
        finite_result("fluid velocity y", uy)
    }
}

impl Simulation {
    /// `u` and its gradient `(gx, gy)` (1/nm) at targets outside the
    /// particles, for the current state. Errors as
    /// [`Simulation::order_parameter`]; nothing is written on error.
    pub fn order_parameter_gradient(
        &mut self,
        tx: &[f64],
        ty: &[f64],
        u: &mut [f64],
        gx: &mut [f64],
        gy: &mut [f64],
    ) -> Result<(), Error> {
        if self.yukawa.is_none() {
            return Err(NO_HYDROPHOBIC);
        }
        self.dynamics()?;
        self.yukawa
            .as_ref()
            .ok_or(NO_HYDROPHOBIC)?
            .evaluate(tx, ty, u, Some((gx, gy)))
    }

    /// The fluid velocity `(ux, uy)` and its gradient at targets, for the
    /// current state, background flow included: `grad[0] = du/dx`,
    /// `grad[1] = du/dy`, `grad[2] = dv/dx`, `grad[3] = dv/dy` (1/ns), each of
    /// the targets' length; in closed form ([`crate::physics::stokes::gradient`]); a
    /// target inside a particle gets its rigid motion's. Errors:
    /// hydrodynamics off, or a caller's background flow (whose gradient is
    /// unknown) (`InvalidParameter`), lengths, non-finite targets; nothing is
    /// written on error.
    pub fn fluid_velocity_gradient(
        &mut self,
        tx: &[f64],
        ty: &[f64],
        ux: &mut [f64],
        uy: &mut [f64],
        grad: [&mut [f64]; 4],
    ) -> Result<(), Error> {
        if self.flow.gradient(0.0, 0.0).is_none() {
            return Err(Error::InvalidParameter {
                what: "the velocity gradient needs a background flow of known gradient (not a caller's field)",
            });
        }
        let m = tx.len();
        for g in &grad {
            length(m, g.len())?;
        }
        self.fluid_velocity(tx, ty, ux, uy)?;
        let ws = self.mobility.as_ref().ok_or(NO_HYDRODYNAMICS)?;
        let [a, b, c, d] = grad;
        fluid_velocity_gradient(ws, tx, ty, [&mut *a, &mut *b, &mut *c, &mut *d])?;
        let disks = self.disks();
        for k in 0..m {
            if disks.containing(tx[k], ty[k]).is_some() {
                continue;
            }
            if let Some(g) = self.flow.gradient(tx[k], ty[k]) {
                for (out, g) in [&mut a[k], &mut b[k], &mut c[k], &mut d[k]]
                    .into_iter()
                    .zip(g)
                {
                    *out += g;
                }
            }
        }
        Ok(())
    }

    /// The normal derivative `du/dnu = grad u . nu` (outward normal `nu`,
    /// 1/nm) on every particle's boundary at its `N` nodes
    /// (`psi_k = 2 pi k / N` from the director), `out[i N + k]`, for the
    /// current state: the exterior field's Fourier–Bessel series
    /// differentiated exactly. Errors: hydrophobic attraction off
    /// (`InvalidParameter`), `out` not of length `Nb N`.
    pub fn boundary_normal_derivative(&mut self, out: &mut [f64]) -> Result<(), Error> {
        if self.yukawa.is_none() {
            return Err(NO_HYDROPHOBIC);
        }
        let n = self.options.points;
        length(self.len() * n, out.len())?;
        self.dynamics()?;
        let solver = self.yukawa.as_ref().ok_or(NO_HYDROPHOBIC)?;
        for (i, row) in out.chunks_mut(n).enumerate() {
            let s = solver.source(i);
            for (k, v) in row.iter_mut().enumerate() {
                let (c, sn) = self.fourier.node(k);
                let (nx, ny) = (
                    s.cos_theta * c - s.sin_theta * sn,
                    s.sin_theta * c + s.cos_theta * sn,
                );
                let f = solver.field_at(s.x + s.radius * nx, s.y + s.radius * ny);
                *v = f.gx * nx + f.gy * ny;
            }
        }
        Ok(())
    }

    /// The screened-Laplace double-layer density `sigma` of the current
    /// state (`u = sum_j D_j[sigma_j]`, [`crate::physics::yukawa::density`]) at every
    /// particle's `N` nodes, `out[i N + k]`. Errors: hydrophobic attraction
    /// off (`InvalidParameter`), `out` not of length `Nb N`.
    pub fn screened_laplace_density(&mut self, out: &mut [f64]) -> Result<(), Error> {
        if self.yukawa.is_none() {
            return Err(NO_HYDROPHOBIC);
        }
        let n = self.options.points;
        length(self.len() * n, out.len())?;
        self.dynamics()?;
        let solver = self.yukawa.as_ref().ok_or(NO_HYDROPHOBIC)?;
        for (j, row) in out.chunks_mut(n).enumerate() {
            density(solver, &self.fourier, j, &mut self.scratch.density, row)?;
        }
        Ok(())
    }

    /// The Stokes solve's density of the current state: the trace `Y` of
    /// the second-kind mobility system
    /// ([`crate::physics::stokes::MobilityWorkspace::density`]) at every particle's
    /// `N` nodes, global frame, `(yx[i N + k], yy[i N + k])` (nm/ns).
    /// Errors: hydrodynamics off (`InvalidParameter`), lengths other than
    /// `Nb N`.
    pub fn stokes_density(&mut self, yx: &mut [f64], yy: &mut [f64]) -> Result<(), Error> {
        if self.mobility.is_none() {
            return Err(NO_HYDRODYNAMICS);
        }
        let n = self.options.points;
        length(self.len() * n, yx.len())?;
        length(self.len() * n, yy.len())?;
        self.dynamics()?;
        let ws = self.mobility.as_ref().ok_or(NO_HYDRODYNAMICS)?;
        for (i, (x, y)) in yx.chunks_mut(n).zip(yy.chunks_mut(n)).enumerate() {
            ws.density(i, x, y)?;
        }
        Ok(())
    }

    /// Particle `i`'s local order, its term of `S2~` (eq. localS2, cut-off
    /// `4c` as in [`Diagnostics::local_s2`], which is the mean of these
    /// terms), `(3 cos^2(theta_i - theta_bar_i) - 1) / 2` in `[-1/2, 1]`
    /// (`None` for an isolated particle, left out of the mean), and its
    /// neighbours within the cut-off. Errors: `i` not a particle
    /// (`InvalidParameter`). Allocates nothing.
    pub fn local_order(&self, i: usize) -> Result<(Option<f64>, usize), Error> {
        if i >= self.len() {
            return Err(Error::InvalidParameter {
                what: "particle index out of range",
            });
        }
        let cutoff = 4.0 * self.diagnostic_radius();
        let s = &self.state;
        Ok(particle_local_s2(&s.x, &s.y, &s.theta, cutoff, i))
    }

    /// Every particle's [`Simulation::local_order`], `visit(i, term,
    /// neighbours)` in increasing `i`, the same values bit for bit, through
    /// the cell list: `O(Nb)` for all of them (instead of `O(Nb)` each).
    /// Allocates nothing.
    pub fn local_orders(
        &mut self,
        mut visit: impl FnMut(usize, Option<f64>, usize),
    ) -> Result<(), Error> {
        let cutoff = 4.0 * self.diagnostic_radius();
        let s = &self.state;
        self.cells.build(&s.x, &s.y, cutoff)?;
        for i in 0..s.x.len() {
            let (term, near) = particle_local_s2_in(&s.x, &s.y, &s.theta, cutoff, &self.cells, i);
            visit(i, term, near);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::physics::flow::Flow;
    use crate::{Accuracy, Options, Params, Particles, Simulation};

    /// Three disks of radius 1 on a 3-4-5 triangle of centres: gaps 1, 2 and
    /// 3; the knob's points keep the predicted error within its tolerance.
    #[test]
    fn closest_gap_and_predicted_error_of_a_triangle() {
        let (x, y) = ([0.0, 3.0, 0.0], [0.0, 0.0, 4.0]);
        let (theta, b, radius) = ([0.0; 3], [1.0; 3], [1.0; 3]);
        let particles = Particles {
            x: &x,
            y: &y,
            theta: &theta,
            b: &b,
            radius: &radius,
        };
        let tolerance = 1e-6;
        let options = Options {
            accuracy: Some(Accuracy {
                tolerance,
                design_gap: None,
            }),
            ..Options::default()
        };
        let mut sim = Simulation::new(Params::default(), options, Flow::None, particles).unwrap();
        let d = sim.diagnostics().unwrap();
        assert!((d.closest_gap - 1.0).abs() < 1e-15, "{}", d.closest_gap);
        assert!(d.predicted_error > 0.0 && d.predicted_error <= tolerance);
        assert_eq!(d.center_of_mass, [1.0, 4.0 / 3.0]);
    }
}
