//! The mobility solve: given forces, torques and the background flow, the
//! rigid velocities of all disks (paper eqs. stokes–force), as the
//! second-kind system of [`super::interaction`]:
//!
//! `Y_i + (C Y)_i = -e^{-i theta_i} [u_inf + sum_j (S F_j + R T_j)](x_k^{(i)})`,
//!
//! solved by GMRES from the initial guess `Y = right-hand side` (exact for one
//! disk). Then `v_i = -e^{i theta_i} Y_{i,0}`, `omega_i = -Im Y_{i,1} / c_i`.
//!
//! A workspace made by [`MobilityWorkspace::new`] sums over every pair of
//! disks directly (`O(Nb^2)`, the reference); one made by
//! [`MobilityWorkspace::new_tree`] sums the operator's free fields and the
//! right-hand side's Stokeslets and rotlets through an adaptive quadtree
//! ([`super::hierarchy`]: near pairs exactly as the direct path, far boxes
//! through Goursat expansions accurate to the tree tolerance), `O(Nb)`.

use alloc::vec::Vec;

use super::complex::Complex;
use super::exterior::{horner_len, rigid_motion};
use super::frames::Frames;
use super::hierarchy::{Hierarchy, TreeInteraction};
use super::interaction::{analyze_traces, Interaction};
use super::singularity::Loads;
use crate::buffer::{filled, zeros, Footprint};
use crate::check::{finite_of_length, length};
use crate::numerics::geometry::cells::Cells;
use crate::numerics::geometry::{Disks, Fourier};
use crate::numerics::solve::{gmres, gmres_scratch, GmresParams, Guess, Start};
use crate::parallel::for_each_chunk;
use crate::Error;

/// Every buffer of the mobility solve, sized once for `Nb` disks of `N`
/// nodes; after a successful solve it also holds the solution, which
/// [`super::fluid_velocity`] evaluates.
#[derive(Debug, Clone)]
pub struct MobilityWorkspace {
    pub(super) fourier: Fourier,
    pub(super) frames: Frames,
    pub(super) params: GmresParams,
    /// Per disk `[Re, Im]` of the `N` modes of the solved traces.
    pub(super) modes: Vec<f64>,
    /// Per disk the Horner table of the solved traces' free field.
    pub(super) tables: Vec<Complex>,
    pub(super) loads: Loads,
    pub(super) solved: bool,
    /// The tree and its expansions, for a workspace of [`MobilityWorkspace::new_tree`].
    pub(super) hierarchy: Option<Hierarchy>,
    rhs: Vec<f64>,
    traces: Vec<f64>,
    /// The last solution of the solves from [`Start::Previous`].
    guess: Guess,
    gmres_work: Vec<f64>,
    /// The cell list of the overlap check ([`Disks::validate_in`]).
    cells: Cells,
}

impl MobilityWorkspace {
    /// Workspace for `n_disks` disks of `n_points` nodes (even, at least 8),
    /// solved with the GMRES parameters `gmres`.
    pub fn new(n_points: usize, n_disks: usize, gmres: GmresParams) -> Result<Self, Error> {
        gmres.validate()?;
        let fourier = Fourier::new(n_points)?;
        if n_disks == 0 {
            return Err(Error::NoParticles);
        }
        let dim = n_disks.checked_mul(2 * n_points);
        // The largest buffer first: an oversized problem fails here, cleanly.
        let gmres_work = zeros(dim.map(|d| gmres_scratch(d, gmres.restart)))?;
        Ok(MobilityWorkspace {
            fourier,
            frames: Frames::new(n_points, n_disks)?,
            params: gmres,
            modes: zeros(dim)?,
            tables: filled(n_disks.checked_mul(horner_len(n_points)), Complex::ZERO)?,
            loads: Loads::new(n_disks)?,
            solved: false,
            hierarchy: None,
            rhs: zeros(dim)?,
            traces: zeros(dim)?,
            guess: Guess::new(dim)?,
            gmres_work,
            cells: Cells::new(n_disks)?,
        })
    }

    /// The memory of [`MobilityWorkspace::new`] (closed form).
    pub fn footprint(n_points: usize, n_disks: usize, restart: usize) -> Option<Footprint> {
        let dim = n_disks.checked_mul(2 * n_points)?;
        Footprint::total([
            Fourier::footprint(n_points),
            Frames::footprint(n_points, n_disks),
            Footprint::of::<f64>(dim),
            Footprint::of::<Complex>(n_disks.checked_mul(horner_len(n_points))?),
            Loads::footprint(n_disks),
            Footprint::of::<f64>(dim),
            Footprint::of::<f64>(dim),
            Guess::footprint(dim),
            Footprint::of::<f64>(gmres_scratch(dim, restart)),
            Cells::footprint(n_disks),
        ])
    }

    /// Workspace as [`MobilityWorkspace::new`] whose solves sum the disks'
    /// interactions through a quadtree ([`super::hierarchy`]), far boxes
    /// through expansions of the order that meets `tol`
    /// ([`super::multipole::order_for`]: the far field within `tol` relative
    /// to its sources; `tol = gmres.tol` makes the operator as accurate as
    /// the solve). Errors: those of `new`, `InvalidParameter` for a `tol`
    /// outside `(0, 1)` or below 1e-16, `OutOfMemory`.
    pub fn new_tree(
        n_points: usize,
        n_disks: usize,
        gmres: GmresParams,
        tol: f64,
    ) -> Result<Self, Error> {
        let mut ws = Self::new(n_points, n_disks, gmres)?;
        ws.hierarchy = Some(Hierarchy::new(n_points, n_disks, tol)?);
        Ok(ws)
    }

    /// The memory of [`MobilityWorkspace::new_tree`] (closed form).
    pub fn footprint_tree(
        n_points: usize,
        n_disks: usize,
        restart: usize,
        tol: f64,
    ) -> Option<Footprint> {
        Footprint::total([
            Self::footprint(n_points, n_disks, restart),
            Hierarchy::footprint(n_points, n_disks, tol),
        ])
    }

    /// The GMRES Krylov basis, lent to other solves between mobility solves
    /// (its content is not kept from one solve to the next): the screened
    /// Laplace solve of a simulation through the tree
    /// ([`crate::physics::yukawa::ScreenedLaplace::solve_in`]).
    pub fn krylov(&mut self) -> &mut [f64] {
        &mut self.gmres_work
    }

    /// The kept solution of the solves from [`Start::Previous`] (the
    /// traces, `[Re.., Im..]` of each disk's nodes, disk after disk), and
    /// room to set it ([`Guess`]).
    pub fn guess_mut(&mut self) -> &mut Guess {
        &mut self.guess
    }

    /// The kept solution ([`MobilityWorkspace::guess_mut`]).
    pub fn guess(&self) -> &Guess {
        &self.guess
    }

    /// The expansion order of a tree workspace (`None`: direct).
    pub fn tree_order(&self) -> Option<usize> {
        self.hierarchy.as_ref().map(Hierarchy::order)
    }

    /// Points per disk `N`.
    pub fn n_points(&self) -> usize {
        self.fourier.len()
    }

    /// Number of disks `Nb`.
    pub fn n_disks(&self) -> usize {
        self.frames.len()
    }

    /// The solved density of disk `i`: the trace `Y` of the second-kind
    /// system (module doc; [`super::exterior`]: `Y = M - v - omega (x - a)^perp`,
    /// the free field's velocity on the circle minus the rigid motion) at its
    /// `N` nodes, in the global frame, `(yx[k], yy[k])` (nm/ns). Errors: no
    /// successful solve (`InvalidParameter`), lengths. Allocates nothing.
    pub fn density(&self, i: usize, yx: &mut [f64], yy: &mut [f64]) -> Result<(), Error> {
        if !self.solved {
            return Err(Error::InvalidParameter {
                what: "workspace holds no solved mobility problem",
            });
        }
        let n = self.n_points();
        length(n, yx.len())?;
        length(n, yy.len())?;
        let t = &self.traces[2 * n * i..2 * n * (i + 1)];
        for k in 0..n {
            let y = self.frames.phase[i] * Complex::new(t[k], t[n + k]);
            (yx[k], yy[k]) = (y.re, y.im);
        }
        Ok(())
    }
}

/// One mobility problem. Forces `F_i = (fx[i], fy[i])` and torques `torque[i]`
/// are those applied to the disks (the fluid's traction balances them);
/// `background` is `u_inf` sampled at the nodes of
/// [`super::node_positions`], index `i N + k`, or `None` for a fluid at rest.
#[derive(Debug, Clone, Copy)]
pub struct MobilityInput<'a> {
    pub disks: Disks<'a>,
    pub mu: f64,
    pub fx: &'a [f64],
    pub fy: &'a [f64],
    pub torque: &'a [f64],
    pub background: Option<(&'a [f64], &'a [f64])>,
}

/// How the GMRES solve went (no iterations for one disk).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MobilityInfo {
    pub iterations: usize,
    /// True relative residual of the second-kind system.
    pub residual: f64,
    /// Stokes kernel evaluations (one disk's field at one point): the
    /// Stokeslets and rotlets of the right-hand side and the free fields of
    /// every operator application.
    pub evaluations: u64,
}

impl MobilityInput<'_> {
    /// Checks the disks, `mu`, the loads and a background sampled at `n`
    /// nodes per disk.
    pub fn validate(&self, n: usize) -> Result<(), Error> {
        self.disks.validate()?;
        self.validate_loads(n)
    }

    /// [`MobilityInput::validate`] with the overlap check through `cells`
    /// (room for the disks): the same result, in `O(Nb)`.
    pub fn validate_in(&self, n: usize, cells: &mut Cells) -> Result<(), Error> {
        self.disks.validate_in(cells)?;
        self.validate_loads(n)
    }

    /// The checks of [`MobilityInput::validate`] after the disks'.
    fn validate_loads(&self, n: usize) -> Result<(), Error> {
        let nb = self.disks.len();
        crate::params::viscosity(self.mu)?;
        finite_of_length("fx", self.fx, nb)?;
        finite_of_length("fy", self.fy, nb)?;
        finite_of_length("torque", self.torque, nb)?;
        if let Some((bx, by)) = self.background {
            finite_of_length("background x", bx, nb * n)?;
            finite_of_length("background y", by, nb * n)?;
        }
        Ok(())
    }
}

fn validate(ws: &mut MobilityWorkspace, input: &MobilityInput) -> Result<(), Error> {
    length(ws.n_disks(), input.disks.len())?;
    input.validate_in(ws.n_points(), &mut ws.cells)
}

/// Right-hand side `-e^{-i theta_i} [u_inf + sum_j (S F_j + R T_j)](x_k)`,
/// with `loads_at(i, nodes, b)` writing the loads' velocity at the nodes of
/// disk `i` into `b` (`[Re.., Im..]`, global frame).
fn fill_rhs(
    frames: &Frames,
    rhs: &mut [f64],
    background: Option<(&[f64], &[f64])>,
    loads_at: impl Fn(usize, &[Complex], &mut [f64]) + Sync + Send,
) {
    let n = rhs.len() / frames.len() / 2;
    for_each_chunk(rhs, 2 * n, |i, b| {
        loads_at(i, &frames.nodes[i * n..(i + 1) * n], b);
        let to_local = frames.phase[i].conj();
        for k in 0..n {
            let mut u = Complex::new(b[k], b[n + k]);
            if let Some((bx, by)) = background {
                u += Complex::new(bx[i * n + k], by[i * n + k]);
            }
            let u = -(to_local * u);
            b[k] = u.re;
            b[n + k] = u.im;
        }
    });
}

/// Writes `u` at `nodes` into `b` (`[Re.., Im..]`).
fn put(nodes: &[Complex], b: &mut [f64], u: impl Fn(Complex) -> Complex) {
    let n = nodes.len();
    for (k, &x) in nodes.iter().enumerate() {
        let v = u(x);
        (b[k], b[n + k]) = (v.re, v.im);
    }
}

/// Solves the mobility problem `input` and writes the rigid velocities
/// `(vx[i], vy[i])` and angular velocities `omega[i]`.
///
/// Errors: `LengthMismatch` (arrays not of the workspace's sizes),
/// `NonFinite`, `NonPositive` (radius, `mu`), `OutOfRange` (`mu` outside
/// [`crate::params::VISCOSITIES`], coordinates or radii outside theirs),
/// `Overlap`, `NoParticles`, and `NoConvergence` from GMRES. Allocates
/// nothing.
pub fn solve_mobility(
    ws: &mut MobilityWorkspace,
    input: &MobilityInput,
    vx: &mut [f64],
    vy: &mut [f64],
    omega: &mut [f64],
) -> Result<MobilityInfo, Error> {
    solve_mobility_from(ws, input, vx, vy, omega, Start::RightHandSide)
}

/// [`solve_mobility`] with GMRES started from `start`
/// ([`crate::numerics::solve::guess`]; from the right-hand side it is
/// `solve_mobility`'s result, bit for bit; the kept guess changes only on
/// success).
pub fn solve_mobility_from(
    ws: &mut MobilityWorkspace,
    input: &MobilityInput,
    vx: &mut [f64],
    vy: &mut [f64],
    omega: &mut [f64],
    start: Start,
) -> Result<MobilityInfo, Error> {
    ws.solved = false;
    validate(ws, input)?;
    let nb = ws.n_disks();
    for out in [&*vx, &*vy, &*omega] {
        if out.len() != nb {
            return Err(Error::LengthMismatch {
                expected: nb,
                found: out.len(),
            });
        }
    }
    ws.frames.set(&input.disks, &ws.fourier);
    ws.loads.set(input.fx, input.fy, input.torque, input.mu);
    let (frames, loads) = (&ws.frames, &ws.loads);
    let (result, evaluations) = match ws.hierarchy.as_mut() {
        None => {
            fill_rhs(frames, &mut ws.rhs, input.background, |_, nodes, b| {
                put(nodes, b, |x| loads.velocity(frames, x))
            });
            ws.guess.start(start, &ws.rhs, &mut ws.traces);
            let mut op = Interaction {
                fourier: &ws.fourier,
                frames,
                modes: &mut ws.modes,
                tables: &mut ws.tables,
                evaluations: 0,
            };
            let result = gmres(
                &mut op,
                &ws.rhs,
                &mut ws.traces,
                &ws.params,
                &mut ws.gmres_work,
            );
            (result, op.evaluations + (nb * nb * ws.n_points()) as u64)
        }
        Some(h) => {
            h.build(&input.disks)?;
            h.pass_loads(frames, loads);
            let tree = &*h;
            fill_rhs(frames, &mut ws.rhs, input.background, |i, nodes, b| {
                tree.put_loads(frames, loads, i, nodes, b)
            });
            ws.guess.start(start, &ws.rhs, &mut ws.traces);
            let near = h.near_pairs * ws.fourier.len() as u64;
            let mut op = TreeInteraction {
                fourier: &ws.fourier,
                frames,
                modes: &mut ws.modes,
                tables: &mut ws.tables,
                hierarchy: h,
                evaluations: 0,
            };
            let result = gmres(
                &mut op,
                &ws.rhs,
                &mut ws.traces,
                &ws.params,
                &mut ws.gmres_work,
            );
            (result, op.evaluations + near)
        }
    };
    let info = result?;
    ws.guess.keep(start, &ws.traces);
    analyze_traces(&ws.fourier, &ws.traces, &mut ws.modes, &mut ws.tables);
    if let Some(h) = ws.hierarchy.as_mut() {
        h.gather_solution(&ws.frames, &ws.modes, &ws.loads);
    }
    let n = ws.n_points();
    for i in 0..nb {
        let m = &ws.modes[2 * n * i..2 * n * (i + 1)];
        let (v, w) = rigid_motion(&m[..n], &m[n..], ws.frames.radius[i]);
        let v = ws.frames.phase[i] * v;
        vx[i] = v.re;
        vy[i] = v.im;
        omega[i] = w;
    }
    ws.solved = true;
    Ok(MobilityInfo {
        iterations: info.iterations,
        residual: info.residual,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::super::node_positions;
    use super::*;
    use alloc::vec;
    use core::f64::consts::PI;

    const C: f64 = 1.25;

    /// Rigid velocity `(vx, vy, omega)` of one disk at `(x, y)` with director
    /// `theta` under force `f`, torque `t` and background `u_inf`.
    fn one_disk(
        n: usize,
        (x, y, theta): (f64, f64, f64),
        mu: f64,
        (f, t): ([f64; 2], f64),
        u_inf: Option<&dyn Fn(f64, f64) -> [f64; 2]>,
    ) -> [f64; 3] {
        let (xs, ys, ts, rs) = ([x], [y], [theta], [C]);
        let disks = Disks {
            x: &xs,
            y: &ys,
            theta: &ts,
            radius: &rs,
        };
        let (mut px, mut py) = (vec![0.0; n], vec![0.0; n]);
        node_positions(&disks, n, &mut px, &mut py).unwrap();
        let (mut bx, mut by) = (vec![0.0; n], vec![0.0; n]);
        if let Some(u) = u_inf {
            for k in 0..n {
                [bx[k], by[k]] = u(px[k], py[k]);
            }
        }
        let input = MobilityInput {
            disks,
            mu,
            fx: &[f[0]],
            fy: &[f[1]],
            torque: &[t],
            background: u_inf.map(|_| (&bx[..], &by[..])),
        };
        let mut ws = MobilityWorkspace::new(n, 1, GmresParams::default()).unwrap();
        let (mut vx, mut vy, mut om) = ([0.0], [0.0], [0.0]);
        let info = solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
        assert_eq!(
            info.iterations, 0,
            "one disk is solved by its right-hand side"
        );
        [vx[0], vy[0], om[0]]
    }

    fn close(got: [f64; 3], want: [f64; 3], tol: f64) {
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g - w).abs() <= tol * (1.0 + w.abs()),
                "{got:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn force_free_disk_in_shear_moves_with_the_flow_and_spins_at_half_the_vorticity() {
        let gdot = 0.37;
        let shear = |_x: f64, y: f64| [gdot * y, 0.0];
        for n in [8, 16, 32] {
            let got = one_disk(n, (0.3, -0.7, 0.4), 1.0, ([0.0; 2], 0.0), Some(&shear));
            close(got, [gdot * -0.7, 0.0, -gdot / 2.0], 1e-14);
        }
    }

    #[test]
    fn force_and_torque_alone() {
        for mu in [1.0, 0.35] {
            let f = [0.8, -1.7];
            let got = one_disk(16, (2.0, 1.0, -1.1), mu, (f, 0.0), None);
            let s = (0.5 - libm::log(C)) / (4.0 * PI * mu);
            close(got, [f[0] * s, f[1] * s, 0.0], 1e-14);
            let t = 0.55;
            let got = one_disk(16, (2.0, 1.0, -1.1), mu, ([0.0; 2], t), None);
            close(got, [0.0, 0.0, t / (4.0 * PI * mu * C * C)], 1e-14);
        }
    }

    /// `J0(x) = sum_k (-x^2/4)^k / (k!)^2`.
    fn j0(x: f64) -> f64 {
        let (mut term, mut sum) = (1.0, 1.0);
        for k in 1..40 {
            term *= -x * x / (4.0 * (k * k) as f64);
            sum += term;
        }
        sum
    }

    #[test]
    fn free_disk_in_taylor_green_flow() {
        let (v0, l) = (0.3, 2.0);
        let tg = |x: f64, y: f64| {
            let (sx, cx) = libm::sincos(x / l);
            let (sy, cy) = libm::sincos(y / l);
            [-v0 * cx * sy, v0 * sx * cy]
        };
        let (x, y) = (0.9, -0.4);
        let k = core::f64::consts::SQRT_2 / l;
        let [ux, uy] = tg(x, y);
        // omega: mean of (x - a)^perp . u_inf over the circle / c^2, by a
        // trapezoid rule that is exact to round-off for this entire integrand
        let m = 400;
        let spin: f64 = (0..m)
            .map(|q| {
                let (s, c) = libm::sincos(2.0 * PI * q as f64 / m as f64);
                let [u, v] = tg(x + C * c, y + C * s);
                -C * s * u + C * c * v
            })
            .sum::<f64>()
            / (m as f64 * C * C);
        let want = [j0(k * C) * ux, j0(k * C) * uy, spin];
        let got = one_disk(32, (x, y, 2.2), 1.0, ([0.0; 2], 0.0), Some(&tg));
        close(got, want, 1e-14);
    }

    #[test]
    fn rejects_bad_input() {
        let n = 8;
        let mut ws = MobilityWorkspace::new(n, 2, GmresParams::default()).unwrap();
        let (x, y, t, r) = ([0.0, 3.0], [0.0, 0.0], [0.0, 0.0], [C, C]);
        let disks = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        let zero = [0.0, 0.0];
        let good = MobilityInput {
            disks,
            mu: 1.0,
            fx: &zero,
            fy: &zero,
            torque: &zero,
            background: None,
        };
        let (mut vx, mut vy, mut om) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let mut run =
            |input: &MobilityInput| solve_mobility(&mut ws, input, &mut vx, &mut vy, &mut om);
        assert!(run(&good).is_ok());
        let nan = [0.0, f64::NAN];
        let one = [0.0];
        let bg = vec![0.0; 2 * n - 1];
        let xo = [0.0, 2.4];
        let tiny = Error::OutOfRange {
            what: "mu",
            index: 0,
            value: 1e-310,
            range: crate::params::VISCOSITY_RANGE,
        };
        let cases: [(MobilityInput, Error); 7] = [
            (MobilityInput { mu: 1e-310, ..good }, tiny),
            (
                MobilityInput { mu: 0.0, ..good },
                Error::NonPositive {
                    what: "mu",
                    index: 0,
                },
            ),
            (
                MobilityInput {
                    mu: f64::NAN,
                    ..good
                },
                Error::NonFinite {
                    what: "mu",
                    index: 0,
                },
            ),
            (
                MobilityInput { fy: &nan, ..good },
                Error::NonFinite {
                    what: "fy",
                    index: 1,
                },
            ),
            (
                MobilityInput {
                    torque: &one,
                    ..good
                },
                Error::LengthMismatch {
                    expected: 2,
                    found: 1,
                },
            ),
            (
                MobilityInput {
                    background: Some((&bg, &bg)),
                    ..good
                },
                Error::LengthMismatch {
                    expected: 2 * n,
                    found: 2 * n - 1,
                },
            ),
            (
                MobilityInput {
                    disks: Disks { x: &xo, ..disks },
                    ..good
                },
                Error::Overlap { i: 0, j: 1 },
            ),
        ];
        for (input, err) in cases {
            assert_eq!(run(&input), Err(err));
        }
        let (x3, z3) = ([0.0, 3.0, 6.0], [0.0; 3]);
        let three = MobilityInput {
            disks: Disks {
                x: &x3,
                y: &z3,
                theta: &z3,
                radius: &[C; 3],
            },
            fx: &z3,
            fy: &z3,
            torque: &z3,
            ..good
        };
        assert_eq!(
            run(&three),
            Err(Error::LengthMismatch {
                expected: 2,
                found: 3
            })
        );
        assert_eq!(
            MobilityWorkspace::new(10, 0, GmresParams::default()).unwrap_err(),
            Error::NoParticles
        );
        assert_eq!(
            MobilityWorkspace::new(7, 1, GmresParams::default()).unwrap_err(),
            Error::BadPointCount { n: 7 }
        );
        for tol in [0.0, 1.0, f64::NAN, 1e-17] {
            assert!(matches!(
                MobilityWorkspace::new_tree(8, 2, GmresParams::default(), tol),
                Err(Error::InvalidParameter { .. })
            ));
        }
        assert_eq!(
            MobilityWorkspace::new_tree(8, 0, GmresParams::default(), 1e-6).unwrap_err(),
            Error::NoParticles
        );
        // the tree workspace refuses what the direct one refuses
        let mut ws = MobilityWorkspace::new_tree(n, 2, GmresParams::default(), 1e-6).unwrap();
        let mut run =
            |input: &MobilityInput| solve_mobility(&mut ws, input, &mut vx, &mut vy, &mut om);
        assert!(run(&good).is_ok());
        for (input, err) in cases {
            assert_eq!(run(&input), Err(err));
        }
    }
}
