//! The exterior Dirichlet problem `-rho^2 Lap u + u = 0` outside the disks,
//! `u = g` on them, `u -> 0` at infinity (paper eqs. SL, SLbc).
//!
//! Representation: `u = sum_j D_j[sigma_j]`, the double layer of a density on
//! each circle (eq. SL_BIE), with the boundary equation `g = (1/2 + D)[sigma]`
//! (eq. SL_BIE2). Each density is a trigonometric polynomial of degree `N/2`
//! (the interpolant of its values at the `N` nodes); its own double layer is the
//! diagonal multiplier `lambda_n` of [`super::layer`] on the exterior basis of
//! [`super::basis`], and its field on every other circle is the exact
//! Fourier–Bessel series, however close the circles are (no quadrature).
//!
//! Preconditioning: the block-diagonal self-interaction is inverted exactly
//! (right preconditioning, `w_j = lambda . sigma_j`). The unknown is then the
//! trace `w_j` of each disk's own field at its nodes, and the collocated system
//!
//! ```text
//! w_i(x_k) + sum_{j != i} u_j[w_j](x_k) = g_i(x_k),   x_k node k of disk i,
//! ```
//!
//! is identity plus the interactions, solved by GMRES; its iteration count does
//! not grow with `N` and stays bounded as `rho / c` grows (mode 0 of
//! `1/2 + D` is no longer small after preconditioning).
//!
//! A second level makes the iteration count nearly independent of the number
//! of disks too: the slowest error components are each disk's lowest Fourier
//! modes (0 and 1: its charge and dipole, which every neighbour feels), so
//! GMRES is also right-preconditioned with an exact solve in that coarse space,
//! `B = (I - P R) + P A_c^{-1} R`, `R` taking each disk's modes 0, 1 and `P`
//! putting them back, `A_c = R A P` (`3 Nb x 3 Nb`, LU-factored once per solve).
//! GMRES solves `A B y = g` and `w = B y`.
//!
//! The interactions are assembled once per solve into a dense matrix `E`
//! (`N Nb x N Nb`, zero diagonal blocks): row `(i, k)`, column `(j, m)` holds
//! basis function `m` of disk `j` at node `k` of disk `i`. A GMRES iteration is
//! then a Fourier analysis of each disk's trace and one matrix-vector product.
//! Memory: `8 (N Nb)^2` bytes (7.4 MB for 60 disks at `N = 16`).
//!
//! The tree path ([`ScreenedLaplace::new_tree`]) forms neither `E` nor the
//! dense coarse matrix: the product `E c` goes through the tree
//! ([`super::hierarchy`]: near leaves exact, far boxes by multipole and
//! local expansions to a tolerance, boxes beyond the drop-out gap skipped),
//! and the coarse space is solved exactly only within blocks of nearby disks
//! ([`super::coarse`]). Memory `O(Nb)`: about 37 KB a disk at `N = 16` with
//! the far field at `1e-6` (the knob's `1e-2`: the block coarse space 18.5,
//! the hierarchy 11.8 and its tree 0.8, the Krylov basis 5.2; printed by
//! `examples/footprint.rs`, closed form [`ScreenedLaplace::footprint_tree`]);
//! without the Krylov basis, which a simulation with hydrodynamics lends
//! from the mobility workspace ([`ScreenedLaplace::new_tree_lent`]), 31.7 KB.
//! The direct path is unchanged.

use alloc::vec::Vec;

use super::basis::{basis_values, bessel_k_ratios, field, FieldValue, SourceDisk};
use super::boundary_data::hydrophobicity;
use super::coarse::BlockCoarse;
use super::hierarchy::Hierarchy;
use crate::buffer::{filled, zeros, Footprint};
use crate::check::{finite_field, finite_of_length, length, targets};
use crate::numerics::geometry::cells::Cells;
use crate::numerics::geometry::disks::strictly_inside;
use crate::numerics::geometry::{Disks, Fourier};
use crate::numerics::solve::vector::dot;
use crate::numerics::solve::{
    gmres, gmres_scratch, lu_factor, lu_solve, GmresInfo, GmresParams, Guess, LinOp, Start,
};
use crate::parallel::for_each_chunk;
use crate::Error;

/// Workspace and result of one screened-Laplace solve for `Nb` disks with `N`
/// nodes each. All memory is allocated by [`ScreenedLaplace::new`] (or
/// [`ScreenedLaplace::new_tree`]); a solve allocates nothing.
#[derive(Debug)]
pub struct ScreenedLaplace {
    fourier: Fourier,
    nb: usize,
    rho: f64,
    gmres: GmresParams,
    sources: Vec<SourceDisk>,
    /// `q_n(z_j)` for `n = 1..=N/2 + 1`, disk after disk.
    qz: Vec<f64>,
    /// The unknown `w`: node values of each disk's own field, disk after disk.
    trace: Vec<f64>,
    /// Fourier coefficients of `trace` (real layout), disk after disk.
    coeffs: Vec<f64>,
    rhs: Vec<f64>,
    /// The last solution `y` of the solves from [`Start::Previous`].
    guess: Guess,
    /// The interaction matrix `E` (module doc), row-major; empty with the tree.
    matrix: Vec<f64>,
    /// The hierarchical interactions and the block coarse space (instead of
    /// `E` and the dense coarse space).
    hierarchy: Option<Hierarchy>,
    blocks: Option<BlockCoarse>,
    /// LU factors of the coarse matrix `A_c` and its pivots.
    coarse: Vec<f64>,
    pivots: Vec<usize>,
    /// Coarse-space scratch (`3 Nb`).
    coarse_work: Vec<f64>,
    work: Vec<f64>,
    /// Screened-Laplace kernel evaluations (one exterior-basis field at one
    /// point) since the workspace was made.
    evaluations: u64,
    /// Whether the workspace holds a converged solution.
    solved: bool,
    /// The cell list of the overlap check ([`Disks::validate_in`]).
    cells: Cells,
}

/// The values of the Krylov basis of a screened-Laplace solve for `nb`
/// disks of `n` nodes with GMRES restart `restart` (`gmres_scratch(N Nb,
/// restart)`); `OutOfMemory` when the count overflows.
pub fn krylov_len(n: usize, nb: usize, restart: usize) -> Result<usize, Error> {
    let dim = nb
        .checked_mul(n)
        .ok_or(Error::OutOfMemory { bytes: None })?;
    Ok(gmres_scratch(dim, restart))
}

impl ScreenedLaplace {
    /// A workspace for `nb` disks with `n` nodes each (`n` even, `>= 8`).
    pub fn new(n: usize, nb: usize, gmres: GmresParams) -> Result<Self, Error> {
        gmres.validate()?;
        let fourier = Fourier::new(n)?;
        if nb == 0 {
            return Err(Error::NoParticles);
        }
        let (dim, coarse) = (nb.checked_mul(n), nb.checked_mul(COARSE));
        // The largest buffer first: an oversized problem fails here, cleanly.
        let matrix = zeros(dim.and_then(|d| d.checked_mul(d)))?;
        Ok(ScreenedLaplace {
            fourier,
            nb,
            rho: 1.0,
            gmres,
            sources: filled(Some(nb), SourceDisk::default())?,
            qz: zeros(nb.checked_mul(n / 2 + 1))?,
            trace: zeros(dim)?,
            coeffs: zeros(dim)?,
            rhs: zeros(dim)?,
            guess: Guess::new(dim)?,
            matrix,
            hierarchy: None,
            blocks: None,
            coarse: zeros(coarse.and_then(|c| c.checked_mul(c)))?,
            pivots: filled(coarse, 0)?,
            coarse_work: zeros(coarse)?,
            work: zeros(dim.map(|d| gmres_scratch(d, gmres.restart)))?,
            evaluations: 0,
            solved: false,
            cells: Cells::new(nb)?,
        })
    }

    /// A workspace for `nb` disks with `n` nodes each whose interactions go
    /// through the tree ([`super::hierarchy`]), far field to tolerance `tol`
    /// in `(0, 1)`, with the block coarse space of [`super::coarse`]: memory
    /// `O(Nb)` ([`ScreenedLaplace::footprint_tree`]).
    pub fn new_tree(n: usize, nb: usize, gmres: GmresParams, tol: f64) -> Result<Self, Error> {
        let mut s = Self::new_tree_lent(n, nb, gmres, tol)?;
        s.work = zeros(Some(krylov_len(n, nb, gmres.restart)?))?;
        Ok(s)
    }

    /// [`ScreenedLaplace::new_tree`] without a Krylov basis of its own: its
    /// solves take one lent by the caller ([`ScreenedLaplace::solve_in`]),
    /// as the simulation lends the mobility workspace's, unused while the
    /// screened side solves; [`ScreenedLaplace::solve`] refuses
    /// (`WorkspaceTooSmall`). Memory [`ScreenedLaplace::footprint_tree_lent`].
    pub fn new_tree_lent(n: usize, nb: usize, gmres: GmresParams, tol: f64) -> Result<Self, Error> {
        gmres.validate()?;
        let fourier = Fourier::new(n)?;
        if nb == 0 {
            return Err(Error::NoParticles);
        }
        let dim = nb.checked_mul(n);
        let hierarchy = Hierarchy::new(n, nb, tol)?;
        Ok(ScreenedLaplace {
            fourier,
            nb,
            rho: 1.0,
            gmres,
            sources: filled(Some(nb), SourceDisk::default())?,
            qz: zeros(nb.checked_mul(n / 2 + 1))?,
            trace: zeros(dim)?,
            coeffs: zeros(dim)?,
            rhs: zeros(dim)?,
            guess: Guess::new(dim)?,
            matrix: Vec::new(),
            hierarchy: Some(hierarchy),
            blocks: Some(BlockCoarse::new(n, nb)?),
            coarse: Vec::new(),
            pivots: Vec::new(),
            coarse_work: zeros(nb.checked_mul(COARSE))?,
            work: Vec::new(),
            evaluations: 0,
            solved: false,
            cells: Cells::new(nb)?,
        })
    }

    /// The memory of [`ScreenedLaplace::new_tree`] (closed form).
    pub fn footprint_tree(n: usize, nb: usize, restart: usize, tol: f64) -> Option<Footprint> {
        Footprint::total([
            Self::footprint_tree_lent(n, nb, tol),
            Footprint::of::<f64>(krylov_len(n, nb, restart).ok()?),
        ])
    }

    /// The memory of [`ScreenedLaplace::new_tree_lent`] (closed form).
    pub fn footprint_tree_lent(n: usize, nb: usize, tol: f64) -> Option<Footprint> {
        let dim = nb.checked_mul(n)?;
        Footprint::total([
            Fourier::footprint(n),
            Footprint::of::<SourceDisk>(nb),
            Footprint::of::<f64>(nb.checked_mul(n / 2 + 1)?),
            Footprint::of::<f64>(dim),
            Footprint::of::<f64>(dim),
            Footprint::of::<f64>(dim),
            Guess::footprint(dim),
            Hierarchy::footprint(n, nb, tol),
            BlockCoarse::footprint(n, nb),
            Footprint::of::<f64>(nb.checked_mul(COARSE)?),
            Cells::footprint(nb),
        ])
    }

    /// False for a workspace of [`ScreenedLaplace::new_tree_lent`], whose
    /// solves need a lent Krylov basis ([`ScreenedLaplace::solve_in`]).
    pub fn owns_krylov(&self) -> bool {
        !self.work.is_empty()
    }

    /// The hierarchical interactions, on the tree path.
    pub fn hierarchy(&self) -> Option<&Hierarchy> {
        self.hierarchy.as_ref()
    }

    /// The memory of [`ScreenedLaplace::new`] (closed form; `8 (N Nb)^2`
    /// bytes of it the interaction matrix).
    pub fn footprint(n: usize, nb: usize, restart: usize) -> Option<Footprint> {
        let (dim, coarse) = (nb.checked_mul(n)?, nb.checked_mul(COARSE)?);
        Footprint::total([
            Fourier::footprint(n),
            Footprint::of::<SourceDisk>(nb),
            Footprint::of::<f64>(nb.checked_mul(n / 2 + 1)?),
            Footprint::of::<f64>(dim),
            Footprint::of::<f64>(dim),
            Footprint::of::<f64>(dim),
            Guess::footprint(dim),
            Footprint::of::<f64>(dim.checked_mul(dim)?),
            Footprint::of::<f64>(coarse.checked_mul(coarse)?),
            Footprint::of::<usize>(coarse),
            Footprint::of::<f64>(coarse),
            Footprint::of::<f64>(gmres_scratch(dim, restart)),
            Cells::footprint(nb),
        ])
    }

    /// Points per disk `N`.
    pub fn points(&self) -> usize {
        self.fourier.len()
    }

    /// Number of disks `Nb`.
    pub fn disks(&self) -> usize {
        self.nb
    }

    /// Screened-Laplace kernel evaluations by solves so far (forces count
    /// theirs separately, see [`super::hydrophobic_forces`]).
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Whether the workspace holds a converged solution.
    pub fn is_solved(&self) -> bool {
        self.solved
    }

    /// The kept solution of the solves from [`Start::Previous`], and room
    /// to set it ([`Guess`]).
    pub fn guess_mut(&mut self) -> &mut Guess {
        &mut self.guess
    }

    /// The kept solution ([`ScreenedLaplace::guess_mut`]).
    pub fn guess(&self) -> &Guess {
        &self.guess
    }

    /// Screening length of the last solve.
    pub fn rho(&self) -> f64 {
        self.rho
    }

    /// Solves for the disks `disks` with shifts `b` (eq. bc-type) and screening
    /// length `rho`. On error the previous solution is lost but nothing else
    /// changes.
    pub fn solve(&mut self, disks: &Disks, b: &[f64], rho: f64) -> Result<GmresInfo, Error> {
        self.solve_from(disks, b, rho, Start::RightHandSide)
    }

    /// [`ScreenedLaplace::solve`] started from `start`
    /// ([`ScreenedLaplace::solve_in`]).
    pub fn solve_from(
        &mut self,
        disks: &Disks,
        b: &[f64],
        rho: f64,
        start: Start,
    ) -> Result<GmresInfo, Error> {
        let mut krylov = core::mem::take(&mut self.work);
        let result = self.solve_in_from(disks, b, rho, &mut krylov, start);
        self.work = krylov;
        result
    }

    /// [`ScreenedLaplace::solve`] with the Krylov basis `krylov`, at least
    /// [`krylov_len`] values (their content is not read): the same result,
    /// bit for bit. Errors: those of `solve`, and `WorkspaceTooSmall` (before
    /// anything changes) for a shorter `krylov`.
    pub fn solve_in(
        &mut self,
        disks: &Disks,
        b: &[f64],
        rho: f64,
        krylov: &mut [f64],
    ) -> Result<GmresInfo, Error> {
        self.solve_in_from(disks, b, rho, krylov, Start::RightHandSide)
    }

    /// [`ScreenedLaplace::solve_in`] with GMRES started from `start`
    /// ([`crate::numerics::solve::guess`]; from the right-hand side it is
    /// `solve_in`'s result, bit for bit); the kept guess changes only on
    /// success.
    pub fn solve_in_from(
        &mut self,
        disks: &Disks,
        b: &[f64],
        rho: f64,
        krylov: &mut [f64],
        start: Start,
    ) -> Result<GmresInfo, Error> {
        let needed = gmres_scratch(self.coeffs.len(), self.gmres.restart);
        if krylov.len() < needed {
            return Err(Error::WorkspaceTooSmall {
                needed,
                given: krylov.len(),
            });
        }
        length(self.nb, disks.len())?;
        disks.validate_in(&mut self.cells)?;
        finite_of_length("b", b, self.nb)?;
        crate::params::shifts(b)?;
        crate::params::screening(rho, disks.radius)?;
        self.solved = false;
        let n = self.fourier.len();
        let h1 = n / 2 + 1;
        self.rho = rho;
        let per_disk = self
            .sources
            .iter_mut()
            .zip(self.qz.chunks_mut(h1))
            .zip(self.rhs.chunks_mut(n))
            .zip(b);
        for (i, (((source, qz), rhs), &b)) in per_disk.enumerate() {
            let s = SourceDisk::new(disks.x[i], disks.y[i], disks.theta[i], disks.radius[i], rho);
            bessel_k_ratios(s.z, qz);
            *source = s;
            for (k, g) in rhs.iter_mut().enumerate() {
                let (cos_k, _) = self.fourier.node(k);
                *g = hydrophobicity(b, s.radius, cos_k);
            }
        }
        self.guess.start(start, &self.rhs, &mut self.trace);
        let product = match (&mut self.hierarchy, &mut self.blocks) {
            (Some(h), Some(blocks)) => {
                h.prepare(disks, &self.sources, rho)?;
                blocks.assemble(h, &self.sources, &self.qz, rho)?;
                Product::Tree {
                    hierarchy: h,
                    blocks,
                    sources: &self.sources,
                    qz: &self.qz,
                    rho,
                    evaluations: 0,
                }
            }
            _ => {
                self.assemble();
                self.assemble_coarse()?;
                Product::Dense {
                    matrix: &self.matrix,
                    coarse: &self.coarse,
                    pivots: &self.pivots,
                }
            }
        };
        let mut op = Interactions {
            fourier: &self.fourier,
            product,
            delta: &mut self.coarse_work,
            coeffs: &mut self.coeffs,
        };
        let result = gmres(&mut op, &self.rhs, &mut self.trace, &self.gmres, krylov);
        if result.is_ok() {
            self.guess.keep(start, &self.trace);
        }
        // w = B y, and the coefficients of w.
        op.correct(&self.trace);
        if let Product::Tree { evaluations, .. } = op.product {
            self.evaluations += evaluations;
        }
        let n = self.fourier.len();
        for (i, w) in self.trace.chunks_mut(n).enumerate() {
            for (k, v) in w.iter_mut().enumerate() {
                *v = op.lifted(*v, i, k);
            }
        }
        if let Some(h) = &mut self.hierarchy {
            // The far field of the solution at each disk, for the forces
            // (Hierarchy::incoming); the node values land in GMRES scratch.
            let dim = self.coeffs.len();
            let (fourier, sources, qz) = (&self.fourier, &self.sources, &self.qz);
            self.evaluations +=
                h.apply(fourier, sources, qz, rho, &self.coeffs, &mut krylov[..dim]);
        }
        self.solved = result.is_ok();
        result
    }

    /// Fills and factors the coarse matrix
    /// `A_c[(i,m),(j,m')] = delta + sum_k F_i[m,k] E[(i,k),(j,m')]`, `F_i` the
    /// analysis weights of modes 0, 1 (`1/N`, `2/N cos`, `2/N sin`).
    fn assemble_coarse(&mut self) -> Result<(), Error> {
        let n = self.fourier.len();
        let nb = self.nb;
        let dim = n * nb;
        let nc = COARSE * nb;
        for i in 0..nb {
            for m in 0..COARSE {
                let row = &mut self.coarse[(COARSE * i + m) * nc..(COARSE * i + m + 1) * nc];
                row.fill(0.0);
                row[COARSE * i + m] = 1.0;
                for k in 0..n {
                    let (c, s) = self.fourier.node(k);
                    let weight = [1.0, 2.0 * c, 2.0 * s][m] / n as f64;
                    let e = &self.matrix[(i * n + k) * dim..(i * n + k + 1) * dim];
                    for j in (0..nb).filter(|&j| j != i) {
                        for mp in 0..COARSE {
                            row[COARSE * j + mp] += weight * e[j * n + mp];
                        }
                    }
                }
            }
        }
        lu_factor(&mut self.coarse, nc, &mut self.pivots)
    }

    /// Fills the interaction matrix `E` for the current sources.
    fn assemble(&mut self) {
        let n = self.fourier.len();
        let nb = self.nb;
        let dim = n * nb;
        let h1 = n / 2 + 1;
        let (fourier, sources, qz, rho) = (&self.fourier, &self.sources, &self.qz, self.rho);
        for_each_chunk(&mut self.matrix, n * dim, |i, rows| {
            let s = &sources[i];
            for (k, row) in rows.chunks_mut(dim).enumerate() {
                let (ck, sk) = fourier.node(k);
                let px = s.x + s.radius * (s.cos_theta * ck - s.sin_theta * sk);
                let py = s.y + s.radius * (s.sin_theta * ck + s.cos_theta * sk);
                for (j, block) in row.chunks_mut(n).enumerate() {
                    if j == i {
                        block.fill(0.0);
                    } else {
                        basis_values(&sources[j], &qz[j * h1..(j + 1) * h1], rho, px, py, block);
                    }
                }
            }
        });
        self.evaluations += (nb * (nb - 1) * n) as u64;
    }

    /// The field of disk `j` alone at `(px, py)` (outside disk `j`).
    fn own_field<const GRAD: bool>(&self, j: usize, px: f64, py: f64) -> FieldValue {
        source_field::<GRAD>(
            &self.fourier,
            &self.sources,
            &self.qz,
            self.rho,
            &self.coeffs,
            j,
            px,
            py,
        )
    }

    /// `u` and its gradient at `(px, py)`, the sum of every disk's field.
    /// The point must not lie inside a disk (on a boundary is fine).
    pub fn field_at(&self, px: f64, py: f64) -> FieldValue {
        (0..self.nb)
            .map(|j| self.own_field::<true>(j, px, py))
            .sum()
    }

    /// `u` and its gradient on the boundary of disk `i` at angle `psi` from its
    /// director, with the outward normal there.
    pub fn boundary_field(&self, i: usize, psi: f64) -> (FieldValue, [f64; 2], [f64; 2]) {
        let s = &self.sources[i];
        let (sp, cp) = libm::sincos(psi);
        let nx = s.cos_theta * cp - s.sin_theta * sp;
        let ny = s.sin_theta * cp + s.cos_theta * sp;
        let p = [s.x + s.radius * nx, s.y + s.radius * ny];
        (self.field_at(p[0], p[1]), p, [nx, ny])
    }

    /// Fourier coefficients (real layout) of disk `j`'s own field on its circle.
    pub fn coefficients(&self, j: usize) -> &[f64] {
        let n = self.fourier.len();
        &self.coeffs[j * n..(j + 1) * n]
    }

    /// `K_n(z_j)/K_{n-1}(z_j)` for `n = 1..=N/2 + 1` (see [`bessel_k_ratios`]).
    pub fn k_ratios(&self, j: usize) -> &[f64] {
        let h1 = self.fourier.len() / 2 + 1;
        &self.qz[j * h1..(j + 1) * h1]
    }

    /// Disk `i` as the solve saw it.
    pub fn source(&self, i: usize) -> &SourceDisk {
        &self.sources[i]
    }

    /// `u` at targets `(tx[k], ty[k])` outside the disks, and optionally its
    /// gradient. A target inside a disk is an error (nothing is written).
    pub fn evaluate(
        &self,
        tx: &[f64],
        ty: &[f64],
        u: &mut [f64],
        mut grad: Option<(&mut [f64], &mut [f64])>,
    ) -> Result<(), Error> {
        if !self.solved {
            return Err(Error::InvalidParameter {
                what: "the screened-Laplace workspace holds no solution",
            });
        }
        let m = tx.len();
        targets(tx, ty)?;
        length(m, u.len())?;
        if let Some((gx, gy)) = &grad {
            length(m, gx.len())?;
            length(m, gy.len())?;
        }
        let inside = tx.iter().zip(ty).any(|(&x, &y)| {
            self.sources
                .iter()
                .any(|s| strictly_inside(x, y, s.x, s.y, s.radius))
        });
        if inside {
            return Err(Error::InvalidParameter {
                what: "target point inside a particle",
            });
        }
        for k in 0..m {
            let f = self.field_at(tx[k], ty[k]);
            u[k] = f.u;
            if let Some((gx, gy)) = &mut grad {
                gx[k] = f.gx;
                gy[k] = f.gy;
            }
        }
        finite_field("order parameter", u, &grad)?;
        Ok(())
    }
}

/// The field of disk `j` with coefficients `coeffs[j*N..]` at `(px, py)`.
#[allow(clippy::too_many_arguments)]
fn source_field<const GRAD: bool>(
    fourier: &Fourier,
    sources: &[SourceDisk],
    qz: &[f64],
    rho: f64,
    coeffs: &[f64],
    j: usize,
    px: f64,
    py: f64,
) -> FieldValue {
    let n = fourier.len();
    let h1 = n / 2 + 1;
    field::<GRAD>(
        &coeffs[j * n..(j + 1) * n],
        &sources[j],
        &qz[j * h1..(j + 1) * h1],
        rho,
        px,
        py,
    )
}

/// Modes 0, 1 of each disk (real layout indices 0, 1, 2) span the coarse space.
const COARSE: usize = 3;

/// How the interactions `E c` are evaluated: the dense matrix with the
/// coarse space's LU factors, or the tree.
enum Product<'a> {
    Dense {
        matrix: &'a [f64],
        coarse: &'a [f64],
        pivots: &'a [usize],
    },
    Tree {
        hierarchy: &'a mut Hierarchy,
        blocks: &'a mut BlockCoarse,
        sources: &'a [SourceDisk],
        qz: &'a [f64],
        rho: f64,
        /// Kernel evaluations of the products so far.
        evaluations: u64,
    },
}

/// The operator `y -> A B y` (module doc), `A w = w + E F w` at the nodes, `F`
/// the Fourier analysis of each disk's trace, `B` the coarse correction
/// (by blocks on the tree path, [`super::coarse`]).
struct Interactions<'a> {
    fourier: &'a Fourier,
    product: Product<'a>,
    /// The coarse correction `A_c^{-1} R y - R y` of the last argument.
    delta: &'a mut [f64],
    /// Fourier coefficients of `B y`.
    coeffs: &'a mut [f64],
}

impl Interactions<'_> {
    /// Sets `coeffs = F B y` and `delta` (module doc) for the argument `y`.
    fn correct(&mut self, y: &[f64]) {
        let n = self.fourier.len();
        let fourier = self.fourier;
        for_each_chunk(self.coeffs, n, |j, c| {
            fourier.analyze_real(&y[j * n..(j + 1) * n], c)
        });
        let (coarse, pivots) = match &mut self.product {
            Product::Dense { coarse, pivots, .. } => (*coarse, *pivots),
            Product::Tree { blocks, .. } => return blocks.correct(n, self.coeffs, self.delta),
        };
        for (j, d) in self.delta.chunks_mut(COARSE).enumerate() {
            d.copy_from_slice(&self.coeffs[j * n..j * n + COARSE]);
        }
        lu_solve(coarse, self.delta.len(), pivots, self.delta);
        for (j, d) in self.delta.chunks_mut(COARSE).enumerate() {
            for (m, dm) in d.iter_mut().enumerate() {
                *dm -= self.coeffs[j * n + m];
                self.coeffs[j * n + m] += *dm;
            }
        }
    }

    /// `(B y)` at node `k` of disk `i`, given `y` there (after [`Self::correct`]).
    fn lifted(&self, y: f64, i: usize, k: usize) -> f64 {
        let (c, s) = self.fourier.node(k);
        let d = &self.delta[COARSE * i..COARSE * (i + 1)];
        y + d[0] + d[1] * c + d[2] * s
    }
}

impl LinOp for Interactions<'_> {
    fn dim(&self) -> usize {
        self.coeffs.len()
    }

    fn apply(&mut self, out: &mut [f64], y: &[f64]) {
        self.correct(y);
        let dim = self.coeffs.len();
        if let Product::Dense { matrix, .. } = &self.product {
            let (matrix, this) = (*matrix, &*self);
            for_each_chunk(out, this.fourier.len(), |i, out_i| {
                let n = out_i.len();
                for (k, o) in out_i.iter_mut().enumerate() {
                    let r = i * n + k;
                    let row = &matrix[r * dim..(r + 1) * dim];
                    let ey = dot(row, this.coeffs);
                    *o = this.lifted(y[r], i, k) + ey;
                }
            });
            return;
        }
        match &mut self.product {
            Product::Dense { .. } => {}
            Product::Tree {
                hierarchy,
                sources,
                qz,
                rho,
                evaluations,
                ..
            } => {
                *evaluations += hierarchy.apply(self.fourier, sources, qz, *rho, self.coeffs, out);
                let n = self.fourier.len();
                for (r, (o, v)) in out.iter_mut().zip(y).enumerate() {
                    *o += self.lifted(*v, r / n, r % n);
                }
            }
        }
    }
}
