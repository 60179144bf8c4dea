//! The parts of a step, each callable alone, for a host code that owns its
//! integrator or adds forces of its own: the hydrophobic forces, torques and
//! free energy (screened-Laplace solve + stress, eqs. SL_BIE2, FandTdef,
//! free_energy2), the steric repulsion, and the mobility solve (given forces
//! and torques, the rigid velocities; eqs. stokes–force). A step
//! ([`Simulation::step`]) is made of these same functions:
//!
//! `F = (F_hyd + F_rep) + F_ext`, `T = T_hyd + T_ext`, `(v, omega) = M(F, T; u_inf)`,
//!
//! so each part equals the step's internal result bit for bit. Every part
//! uses the simulation's own buffers and allocates nothing. A part whose
//! effect is switched off writes zeros (the mobility of an isolated disk when
//! hydrodynamics are off, as in the step).

use crate::check::{finite_of_length, length};
use crate::numerics::geometry::Disks;
use crate::numerics::solve::Start;
use crate::physics::repulsion::repulsion_in;
use crate::physics::stokes::{isolated_mobility, solve_mobility_from, MobilityInput};
use crate::physics::yukawa::{hydrophobic_forces, VALUES_PER_DISK};
use crate::simulation::step::SolveReport;
use crate::simulation::Simulation;
use crate::Error;

/// What the hydrophobic part computed besides the forces.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct HydrophobicPart {
    /// Hydrophobic free energy (eq. free_energy2), pN; 0 when the effect is off.
    pub energy: f64,
    /// The screened-Laplace GMRES solve; `None` when the effect is off.
    pub solve: Option<SolveReport>,
    /// Screened-Laplace kernel evaluations (solve and force stage).
    pub evaluations: u64,
}

/// What the mobility part did besides the velocities.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MobilityPart {
    /// The many-body Stokes GMRES solve; `None` with hydrodynamics off.
    pub solve: Option<SolveReport>,
    /// Stokes kernel evaluations.
    pub evaluations: u64,
    /// Background-flow samples (0 without a flow).
    pub flow_samples: u64,
}

/// `Err(LengthMismatch)` unless every array has `nb` entries.
fn lengths(nb: usize, arrays: [&[f64]; 3]) -> Result<(), Error> {
    arrays.iter().try_for_each(|a| length(nb, a.len()))
}

impl Simulation {
    /// The hydrophobic forces `(fx, fy)` (pN) and torques (pN nm) on each
    /// particle at the current state, written to the arrays (length `Nb`),
    /// and the free energy with the solve's report. Zeros with hydrophobic
    /// attraction off. Errors: `LengthMismatch`, `NoConvergence`; nothing is
    /// written on error.
    pub fn hydrophobic_forces(
        &mut self,
        fx: &mut [f64],
        fy: &mut [f64],
        torque: &mut [f64],
    ) -> Result<HydrophobicPart, Error> {
        self.hydrophobic_into(fx, fy, torque, Start::RightHandSide)
    }

    /// [`Simulation::hydrophobic_forces`] with the solve started from
    /// `start` (the step's: [`Simulation::step_start`]).
    pub(crate) fn hydrophobic_into(
        &mut self,
        fx: &mut [f64],
        fy: &mut [f64],
        torque: &mut [f64],
        start: Start,
    ) -> Result<HydrophobicPart, Error> {
        lengths(self.len(), [fx, fy, torque])?;
        let (Some(solver), Some(work)) = (&mut self.yukawa, &mut self.scratch.forces) else {
            for v in [fx, fy, torque] {
                v.fill(0.0);
            }
            return Ok(HydrophobicPart::default());
        };
        let disks = Disks {
            x: &self.state.x,
            y: &self.state.y,
            theta: &self.state.theta,
            radius: &self.radius,
        };
        let before = solver.evaluations();
        let info = match (&mut self.mobility, solver.owns_krylov()) {
            (Some(ws), false) => {
                solver.solve_in_from(&disks, &self.b, self.params.rho, ws.krylov(), start)?
            }
            _ => solver.solve_from(&disks, &self.b, self.params.rho, start)?,
        };
        let out = &mut self.scratch.hydrophobic;
        let force_evaluations = hydrophobic_forces(solver, self.params.gamma, work, out)?;
        let mut energy = 0.0;
        for (i, o) in out.chunks(VALUES_PER_DISK).enumerate() {
            fx[i] = o[0];
            fy[i] = o[1];
            torque[i] = o[2];
            energy += o[3];
        }
        Ok(HydrophobicPart {
            energy,
            solve: Some(SolveReport {
                iterations: info.iterations,
                residual: info.residual,
            }),
            evaluations: solver.evaluations() - before + force_evaluations,
        })
    }

    /// The steric repulsion forces (pN) at the current state and its energy
    /// (pN); `torque` receives zeros (central forces). Zeros with repulsion
    /// off. Errors: `LengthMismatch`; nothing is written on error.
    pub fn repulsion_forces(
        &mut self,
        fx: &mut [f64],
        fy: &mut [f64],
        torque: &mut [f64],
    ) -> Result<f64, Error> {
        lengths(self.len(), [fx, fy, torque])?;
        let energy = self.repulsion_into(fx, fy)?;
        torque.fill(0.0);
        Ok(energy)
    }

    /// The repulsion forces into `fx, fy` (zeros when off), its energy.
    pub(crate) fn repulsion_into(&mut self, fx: &mut [f64], fy: &mut [f64]) -> Result<f64, Error> {
        if !self.options.effects.repulsion {
            fx.fill(0.0);
            fy.fill(0.0);
            return Ok(0.0);
        }
        let p = &self.params;
        let disks = Disks {
            x: &self.state.x,
            y: &self.state.y,
            theta: &self.state.theta,
            radius: &self.radius,
        };
        repulsion_in(
            &disks,
            p.repulsion_modulus,
            p.repulsion_distance,
            (fx, fy),
            &mut self.cells,
        )
    }

    /// The mobility solve at the current state: given forces `(fx, fy)` (pN)
    /// and torques (pN nm) on each particle and the background flow at the
    /// current time, the rigid velocities `(vx, vy)` (nm/ns) and angular
    /// velocities `omega` (1/ns); the external forces are *not* added (pass
    /// them in). With hydrodynamics off, each particle's isolated mobility.
    /// Errors: `LengthMismatch`, `NonFinite` (naming `fx`, `fy` or
    /// `torque`), `NoConvergence`; nothing is written on error. A later
    /// [`Simulation::dynamics`] or field evaluation recomputes the step's own
    /// forces.
    #[allow(clippy::too_many_arguments)]
    pub fn mobility(
        &mut self,
        fx: &[f64],
        fy: &[f64],
        torque: &[f64],
        vx: &mut [f64],
        vy: &mut [f64],
        omega: &mut [f64],
    ) -> Result<MobilityPart, Error> {
        let nb = self.len();
        finite_of_length("fx", fx, nb)?;
        finite_of_length("fy", fy, nb)?;
        finite_of_length("torque", torque, nb)?;
        lengths(nb, [vx, vy, omega])?;
        // The Stokes workspace will hold this solve, not the step's.
        self.fresh = false;
        let flow_samples = self.sample_flow();
        let (solve, evaluations) =
            self.mobility_into([fx, fy, torque], [vx, vy, omega], Start::RightHandSide)?;
        Ok(MobilityPart {
            solve,
            evaluations,
            flow_samples,
        })
    }

    /// The background velocity at every node into the scratch buffers;
    /// returns the samples taken (0 without a flow).
    pub(crate) fn sample_flow(&mut self) -> u64 {
        if self.flow.is_none() {
            return 0;
        }
        let (nb, n) = (self.len(), self.options.points);
        let disks = Disks {
            x: &self.state.x,
            y: &self.state.y,
            theta: &self.state.theta,
            radius: &self.radius,
        };
        let (bx, by) = (&mut self.scratch.flow_x, &mut self.scratch.flow_y);
        for i in 0..nb {
            for k in 0..n {
                let (c, s) = self.fourier.node(k);
                let [px, py] = disks.node(i, c, s);
                let [u, v] = self.flow.velocity(px, py);
                bx[i * n + k] = u;
                by[i * n + k] = v;
            }
        }
        (nb * n) as u64
    }

    /// The mobility solve of `forces` with the sampled background (see
    /// [`Simulation::sample_flow`]) into `velocities`: the GMRES report and
    /// the Stokes evaluations.
    pub(crate) fn mobility_into(
        &mut self,
        forces: [&[f64]; 3],
        velocities: [&mut [f64]; 3],
        start: Start,
    ) -> Result<(Option<SolveReport>, u64), Error> {
        let with_flow = !self.flow.is_none();
        self.grand_mobility_into(forces, velocities, with_flow, start)
    }

    /// [`Simulation::mobility_into`], with the sampled background flow only
    /// if `with_flow` (without it: the grand mobility `M` alone, applied to
    /// the forces).
    pub(crate) fn grand_mobility_into(
        &mut self,
        forces: [&[f64]; 3],
        velocities: [&mut [f64]; 3],
        with_flow: bool,
        start: Start,
    ) -> Result<(Option<SolveReport>, u64), Error> {
        let [fx, fy, torque] = forces;
        let [vx, vy, omega] = velocities;
        let input = MobilityInput {
            disks: Disks {
                x: &self.state.x,
                y: &self.state.y,
                theta: &self.state.theta,
                radius: &self.radius,
            },
            mu: self.params.mu,
            fx,
            fy,
            torque,
            background: match with_flow {
                false => None,
                true => Some((&self.scratch.flow_x[..], &self.scratch.flow_y[..])),
            },
        };
        match &mut self.mobility {
            Some(ws) => {
                let info = solve_mobility_from(ws, &input, vx, vy, omega, start)?;
                let report = SolveReport {
                    iterations: info.iterations,
                    residual: info.residual,
                };
                Ok((Some(report), info.evaluations))
            }
            None => {
                isolated_mobility(&input, &self.fourier, vx, vy, omega)?;
                Ok((None, 0))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::external::ExternalView;
    use crate::physics::flow::Flow;
    use crate::{Effects, Options, Params, Particles};
    use alloc::vec;
    use alloc::vec::Vec;

    fn three(effects: Effects) -> Simulation {
        let (x, y, theta) = ([0.0, 2.9, 1.4], [0.0, 0.2, 2.6], [0.3, 2.0, -1.2]);
        let particles = Particles {
            x: &x,
            y: &y,
            theta: &theta,
            b: &[1.0, 0.5, 0.0],
            radius: &[1.25; 3],
        };
        let options = Options {
            effects,
            ..Options::default()
        };
        let flow = Flow::TaylorGreen {
            amplitude: 0.1,
            length: 2.0,
        };
        Simulation::new(Params::default(), options, flow, particles).unwrap()
    }

    /// `(F_hyd + F_rep) + F_ext`, `T_hyd + T_ext` through `mobility` are the
    /// step's forces and velocities bit for bit, for every combination of
    /// effects (an effect that is off gives zeros).
    #[test]
    fn the_parts_are_the_steps_stages() {
        let ext = [[0.3, -0.2, 0.1], [0.05, 0.4, -0.6], [0.2, 0.0, -0.1]];
        for bits in 0..8 {
            let effects = Effects {
                hydrophobic: bits & 1 != 0,
                repulsion: bits & 2 != 0,
                hydrodynamics: bits & 4 != 0,
            };
            let mut sim = three(effects);
            let external = ExternalView {
                fx: &ext[0],
                fy: &ext[1],
                torque: &ext[2],
            };
            sim.set_external_forces(external).unwrap();
            let (mut h, mut r) = ([[9.0; 3]; 3], [[9.0; 3]; 3]);
            let [hx, hy, ht] = &mut h;
            let hyd = sim.hydrophobic_forces(hx, hy, ht).unwrap();
            let [rx, ry, rt] = &mut r;
            let rep = sim.repulsion_forces(rx, ry, rt).unwrap();
            assert_eq!(hyd.solve.is_some(), effects.hydrophobic);
            if !effects.hydrophobic {
                assert_eq!((h, hyd.energy), ([[0.0; 3]; 3], 0.0));
            }
            assert_eq!(r[2], [0.0; 3]);
            let f: [[f64; 3]; 3] = core::array::from_fn(|c| {
                core::array::from_fn(|i| match c {
                    2 => h[2][i] + ext[2][i],
                    _ => (h[c][i] + r[c][i]) + ext[c][i],
                })
            });
            let mut v = [[0.0; 3]; 3];
            let [vx, vy, om] = &mut v;
            let part = sim.mobility(&f[0], &f[1], &f[2], vx, vy, om).unwrap();
            assert_eq!(part.solve.is_some(), effects.hydrodynamics);
            assert_eq!(part.flow_samples, 3 * 16);
            let d = sim.dynamics().unwrap();
            let got = [&d.fx, &d.fy, &d.torque, &d.vx, &d.vy, &d.omega];
            let want = [&f[0], &f[1], &f[2], &v[0], &v[1], &v[2]];
            for (g, w) in got.iter().zip(want) {
                let bits = |s: &[f64]| s.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(g), bits(w), "{effects:?}");
            }
            assert_eq!(d.energy.hydrophobic.to_bits(), hyd.energy.to_bits());
            assert_eq!(d.energy.repulsion.to_bits(), rep.to_bits());
        }
    }

    /// Wrong lengths and non-finite forces are refused by name; nothing is
    /// written, and the step's results are unchanged.
    #[test]
    fn bad_input_writes_nothing() {
        let mut sim = three(Effects::default());
        let before = sim.dynamics().unwrap().vx.clone();
        let (ok, short, nan) = ([1.0; 3], [1.0; 2], [0.0, f64::NAN, 0.0]);
        let mut out = [vec![7.0; 3], vec![7.0; 3], vec![7.0; 3], vec![7.0; 2]];
        let [a, b, c, s] = &mut out;
        assert_eq!(
            sim.hydrophobic_forces(a, s, c),
            Err(Error::LengthMismatch {
                expected: 3,
                found: 2
            })
        );
        assert!(sim.repulsion_forces(a, b, s).is_err());
        assert!(sim.mobility(&ok, &short, &ok, a, b, c).is_err());
        assert!(sim.mobility(&ok, &ok, &ok, a, b, s).is_err());
        assert_eq!(
            sim.mobility(&ok, &ok, &nan, a, b, c),
            Err(Error::NonFinite {
                what: "torque",
                index: 1
            })
        );
        assert!(out[..3].iter().flatten().all(|&v| v == 7.0));
        assert_eq!(sim.dynamics().unwrap().vx, before);
    }
}
