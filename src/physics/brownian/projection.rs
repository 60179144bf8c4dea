//! The zero-net-force projector and the thermal velocities of a simulation
//! (module doc of [`crate::physics::brownian`]):
//!
//! `P F = (fx - mean(fx), fy - mean(fy), torque)`, `Q = I - P` on the
//! translations, `A = P M P + m Q` ([`crate::physics::brownian::centre`]),
//! `U = sqrt(2 kBT / dt) [(P M P)^{1/2} P W + sqrt(m) Q W]`,
//! `W_k = normal(seed, step, Noise, k)`,
//!
//! so `E[U U^T] = 2 kBT A / dt` (`P M P` and `Q` act on orthogonal
//! subspaces, so the bracket is `A^{1/2} W`), and the mean of `U_x` and of
//! `U_y` is `sqrt(2 kBT m / dt)` times that of `W_x`, `W_y`.
//! Generalised vectors are laid out `[x_0..x_{Nb-1}, y_0.., theta_0..]`.

use crate::check::{length, positive, within};
use crate::numerics::geometry::Disks;
use crate::numerics::solve::Start;
use crate::physics::brownian::centre::{add_net_force_part, centre_mobility};
use crate::physics::brownian::lanczos::{lanczos_sqrt, LanczosReport};
use crate::physics::brownian::stream::{fill_normal, Stream};
use crate::physics::brownian::workspace::ThermalWorkspace;
use crate::simulation::Simulation;
use crate::Error;

/// The valid range of `kBT`, pN nm: `[0, 100]`. Room temperature is 4.11;
/// 100 is 24 times it (7300 K), beyond any liquid solvent. Within it,
/// `2 kBT / dt` is finite for every valid `dt`.
pub const KBT: (f64, f64) = (0.0, 100.0);
/// [`KBT`] in words, for errors.
pub const KBT_RANGE: &str = "[0, 100] pN nm";

/// The floor of the square root's tolerance ([`square_root_tolerance`]).
pub const SQUARE_ROOT_TOL_MIN: f64 = 1e-6;

/// The Lanczos square root's relative tolerance for the mobility's GMRES
/// tolerance `t` and the accuracy knob's requested accuracy `a` (when the
/// knob is on): `max(a / 10, 10 t)`, without the knob `10 t`; at least
/// 1e-6, at most 0.5 (module doc of [`crate::physics::brownian`]).
pub fn square_root_tolerance(t: f64, accuracy: Option<f64>) -> f64 {
    let products = 10.0 * t;
    let wanted = accuracy.map_or(products, |a| (0.1 * a).max(products));
    wanted.clamp(SQUARE_ROOT_TOL_MIN, 0.5)
}

/// Removes the mean of the `x` and of the `y` components of the generalised
/// vector `v` (length `3 nb`): `v <- P v`. The torques are untouched.
/// Returns the means removed, `[mean_x, mean_y]` (`Q v`).
pub fn project_net_force(v: &mut [f64]) -> [f64; 2] {
    let nb = v.len() / 3;
    let mut means = [0.0; 2];
    for (part, m) in v[..2 * nb].chunks_mut(nb).zip(&mut means) {
        let mean = part.iter().sum::<f64>() / nb as f64;
        for x in part {
            *x -= mean;
        }
        *m = mean;
    }
    means
}

impl Simulation {
    /// The thermal velocities `(vx, vy, omega)` of one step of length `dt`
    /// (ns) at temperature `kbt` (pN nm) from the stream `(seed, step)`:
    /// `U = sqrt(2 kBT / dt) [(P M P)^{1/2} P W + sqrt(m) Q W]` (module doc),
    /// `M` the grand mobility at the current state without the background
    /// flow (the isolated-disk mobility with hydrodynamics off), `m` the
    /// net-force modes' ([`centre_mobility`]). The square root is
    /// converged to [`square_root_tolerance`] (a tenth of the accuracy
    /// knob's requested accuracy, without the knob 10 times the mobility's
    /// GMRES tolerance; at least 1e-6). Errors:
    /// `NonFinite`/`OutOfRange` naming `kBT` or `dt`, `NonPositive` `dt`,
    /// `LengthMismatch`, `SquareRootNoConvergence` (the square root, after
    /// the workspace's most products), `NoConvergence` (a mobility solve),
    /// `IndefiniteMobility` (a negative eigenvalue of `P M P`, naming the
    /// closest pair and its gap), `InvalidParameter` (a radius of at least
    /// `e^{1/2}` nm, naming `kbt`); nothing is written on error and
    /// the state is unchanged. Allocates nothing.
    #[allow(clippy::too_many_arguments)]
    pub fn thermal_velocities(
        &mut self,
        kbt: f64,
        dt: f64,
        (seed, step): (u64, u64),
        ws: &mut ThermalWorkspace,
        vx: &mut [f64],
        vy: &mut [f64],
        omega: &mut [f64],
    ) -> Result<LanczosReport, Error> {
        within("kBT", 0, kbt, KBT, KBT_RANGE)?;
        positive("dt", dt)?;
        within(
            "dt",
            0,
            dt,
            crate::simulation::step::TIME_STEPS,
            crate::simulation::step::TIME_STEP_RANGE,
        )?;
        let nb = self.len();
        length(3 * nb, ws.noise.len())?;
        for v in [&*vx, &*vy, &*omega] {
            length(nb, v.len())?;
        }
        let m = centre_mobility(&self.radius, self.params.mu)?;
        // The Stokes workspace will hold these solves, not the step's.
        self.fresh = false;
        fill_normal(seed, step, Stream::Noise, &mut ws.noise);
        let means = project_net_force(&mut ws.noise);
        let knob = self.options.accuracy.map(|a| a.tolerance);
        let tol = square_root_tolerance(self.options.gmres.tol, knob);
        let input = &mut ws.input;
        let mut apply = |v: &[f64], av: &mut [f64]| self.projected_mobility(input, v, av);
        let report = match lanczos_sqrt(&mut ws.lanczos, &ws.noise, &mut ws.root, tol, &mut apply) {
            // Name the pair the discretisation most likely fails to resolve.
            Err(Error::IndefiniteMobility { pair: None }) => {
                let disks = Disks {
                    x: &self.state.x,
                    y: &self.state.y,
                    theta: &self.state.theta,
                    radius: &self.radius,
                };
                let pair = disks.closest_pair_in(&mut self.cells)?;
                return Err(Error::IndefiniteMobility { pair });
            }
            report => report?,
        };
        add_net_force_part(&mut ws.root, libm::sqrt(m), means);
        let scale = libm::sqrt(2.0 * kbt / dt);
        for (out, part) in [vx, vy, omega].into_iter().zip(ws.root.chunks(nb)) {
            for (o, r) in out.iter_mut().zip(part) {
                *o = scale * r;
            }
        }
        Ok(report)
    }

    /// `av = P M P v` at the current state (no background flow), `input` a
    /// scratch vector of the same length `3 nb`.
    pub(crate) fn projected_mobility(
        &mut self,
        input: &mut [f64],
        v: &[f64],
        av: &mut [f64],
    ) -> Result<(), Error> {
        let nb = self.len();
        input.copy_from_slice(v);
        project_net_force(input);
        let (f, rest) = input.split_at(nb);
        let (g, t) = rest.split_at(nb);
        let (ux, rest) = av.split_at_mut(nb);
        let (uy, om) = rest.split_at_mut(nb);
        self.grand_mobility_into([f, g, t], [ux, uy, om], false, Start::RightHandSide)?;
        project_net_force(av);
        Ok(())
    }
}
