//! The interactions of the screened-Laplace solve through the tree: the
//! fields of all other disks at every node, in `O(Nb)` memory.
//!
//! For the coefficients `w_j` of every disk's own field (exterior basis of
//! [`super::basis`]) this evaluates, at node `k` of disk `i`,
//!
//! ```text
//! v_i(x_k) = sum_{j != i} u_j[w_j](x_k),
//! ```
//!
//! the product `E w` of the dense interaction matrix of [`super::solve`],
//! without forming `E`:
//!
//! 1. *multipoles*: each box `s` that is a source of some far pair gets the
//!    multipole of its disks about its centre, normalised on its circle
//!    `R_s` (each disk's field translated `K -> K`, [`super::multipole`]);
//! 2. *multipole to local*: each box `t` sums the multipoles of its far list
//!    as a local expansion about its centre, normalised on `R_t` (`K -> I`),
//!    each pair at the order its own ratio `(R_s + R_t)/d <= theta` needs
//!    ([`super::multipole::order`]); pairs at least the drop-out gap apart
//!    are skipped ([`super::dropout`]);
//! 3. *local to local*: top-down, each box adds its parent's local
//!    expansion (`I -> I`);
//! 4. *to the disks*: each disk `i` gets its leaf's local expansion on its
//!    own circle (`I -> I`); the disks `j` of its near leaves far enough
//!    apart, `(c_i + c_j)/d_ij <= theta`, are translated onto the same
//!    circle (`K -> I`, Graf, at the order of the pair's own ratio: the
//!    bound of [`super::multipole`] with the disks' circles as the boxes');
//!    the sum, rotated to the director frame, is summed at the nodes. The
//!    closer pairs are added exactly, node by node, by the Fourier–Bessel
//!    series (as the dense path does), however close. The incoming far
//!    field of the forces ([`Hierarchy::incoming`]) is the leaf's part
//!    only: the forces translate every near disk themselves.
//!
//! Every (source, target) disk pair is covered once (near leaf pair or one
//! far box pair, [`crate::numerics::tree`]). Expansion order `p` from the
//! tolerance and the opening criterion `theta` ([`super::multipole::order`]),
//! drop-out gap from the tolerance: the result agrees with `E w` to
//! `tol max|w|` per source box pair and per translated near pair (module
//! docs there).
//!
//! Steps 1, 2 and 4 run over boxes or disks in parallel
//! ([`crate::parallel`]), each output summed in a fixed order; step 3 is
//! sequential: results do not depend on the thread count. Nothing is
//! allocated after [`Hierarchy::new`].
//!
//! Memory (closed form [`Hierarchy::footprint`]): the tree (about 0.8 KB a
//! disk), and for at most `2 Nb - 1` boxes `18 p + 15` values each (ladders
//! with their values, multipole, local, translation scratch; `p >= N/2`),
//! for `Nb` disks `14 p + 2 N + 15` values each (ladders with their values,
//! lab-frame coefficients, incoming and near sums, translation scratch):
//! about `50 p + 2 N + 45` values a disk, so at `N = 16` 11.8 KB a disk at
//! `p = 28` (tolerance `1e-6`, the knob's `1e-2`), 12.6 KB with the tree
//! (10.4 KB before the near pairs were translated and the ladder values
//! stored), 25.4 KB with the tree at `p = 60`
//! (`1e-13`). The near pairs are evaluated at every product, not stored
//! (stored they would take `8 N^2` bytes per pair, about 60 KB a disk at 30
//! near disks).
//!
//! Cost, measured in instructions (callgrind, `examples/yukawa_matvec.rs`:
//! one product on a random box of 2 000 disks at 15 nm^2 a disk, `rho = 5`,
//! `N = 16`, tolerance `1e-6`, serial), each row on top of the previous:
//!
//! | change | one product |
//! |---|---:|
//! | before (near leaves node by node, `p` for every pair, `exp` per mode) | 2 152 M |
//! | near pairs at ratio `<= theta` translated (29.5 → 2.9 kernel evaluations a node), M2L order per pair, ladder values stored | 1 268 M |
//! | Toeplitz and Hankel rows of the plain product read upward | 851 M |
//! | the plain product also when a shift function underflows ([`super::multipole`]) | 711 M |
//! | closer pairs summed source by source | 662 M |
//! | `K` shifts by the upward recurrence, plain product four rows at once, orders from a table ([`super::multipole`]) | 580 M |
//! | `K_0`, `K_1` of a `K` shift unscaled (`special::k0_k1`: a logarithm and an exponential fewer a shift) | 572 M |
//!
//! 3.8x fewer in all. The product error against the direct sum (2 000 disks,
//! `tests/yukawa_tree.rs`) grew with the translated near pairs, within the
//! tolerance: `1.4e-3`, `7.6e-6`, `1.4e-8`, `1.1e-10`, `1.1e-12`, `1.6e-14`
//! at `1e-2` ... `1e-10` and `1e-13` (before `2.2e-4`, `3.6e-7`, `1.1e-9`,
//! `3.0e-12`, `1.2e-14`, `1.2e-14`). `theta` and the leaf size were re-tuned
//! by the same count: leaf 4 and `theta = 0.6` stay best (leaf 8: 1 412 M,
//! leaf 16: 1 585 M, leaf 2: 1 399 M at the second row's code; `theta = 0.5`:
//! 721 M, `0.7`: 856 M at the last row's code).
//!
//! The whole hydrophobic stage (`yukawa_matvec NB 1e-6 solve`: prepare,
//! block coarse space, GMRES at `1e-6`, the final product and the forces)
//! at 1 000 disks: 24.30 G → 9.77 G instructions (2.5x; 17 iterations):
//! now 66 % the 19 products, 19 % the coarse space's assembly and LU
//! ([`super::coarse`], then `m^2 N` basis evaluations a block of `m` disks
//! with its halo; since issue 12's fourth session `m^2` closed-form pair
//! blocks, [`Hierarchy::coarse_block`], not re-measured at 1 000), 9 % the
//! forces ([`super::stress`]); the whole process (callgrind without a
//! toggle: the solve 89 %, the forces 10 %; the example's toggle on
//! `*ScreenedLaplace*solve*` collects only the forces) 8.04 G at the
//! table's sixth row, 7.20 G at its seventh, 7.11 G at its last. Not
//! measured at 10 000
//! disks by instruction counts; the serial solve there took 23 s of CPU
//! (load average 7 to 11 during the run), short of the issue's 1 s a step.

use alloc::vec::Vec;

use super::basis::{field, SourceDisk};
use super::dropout::{drop_gap, drops};
use super::ladder::{fill, values, Kind};
use super::multipole::{
    disk_coefficients, order, order_table, plain, table_order, to_director_frame, translate,
    translate_scratch, Source, Translation,
};
use crate::buffer::{filled, zeros, Footprint};
use crate::numerics::geometry::{Disks, Fourier};
use crate::numerics::tree::{Tree, TreeBox, NONE};
use crate::parallel::{for_each_chunk, for_each_chunk_pair};
use crate::Error;

/// The opening criterion of the screened-Laplace tree: boxes are far when
/// `R_s + R_t <= theta d`.
pub const THETA: f64 = 0.6;
/// Disks per leaf of the screened-Laplace tree.
pub const LEAF: usize = 4;

/// Workspace of the hierarchical interactions for `Nb` disks of `N` nodes
/// (module doc).
pub struct Hierarchy {
    tree: Tree,
    n: usize,
    p: usize,
    tol: f64,
    /// Drop-out gap of the current screening length.
    gap: f64,
    /// Per box: `ln K_k(R/rho)`, `K_{k+1}/K_k`, `K_k`, `ln I_k(R/rho)`,
    /// `I_{k+1}/I_k`, `I_k`, `k = 0..=p`.
    ladders: Vec<f64>,
    multipoles: Vec<f64>,
    locals: Vec<f64>,
    box_scratch: Vec<f64>,
    /// Per box: source of some far pair kept; holder of a local expansion.
    source_active: Vec<bool>,
    local_active: Vec<bool>,
    /// Per disk: `ln K_n(z)` and `K_n(z)`, `n = 0..=N/2`, and `ln I_m(z)`
    /// and `I_m(z)`, `m = 0..=p`.
    disk_k: Vec<f64>,
    disk_i: Vec<f64>,
    /// Per disk: the lab-frame coefficients `C_n`, `n = 0..=N/2`, of the
    /// last product's argument ([`disk_coefficients`]).
    lab: Vec<f64>,
    disk_scratch: Vec<f64>,
    /// The squared separation ratios at which the order steps
    /// ([`order_table`]), `q = 1..p`.
    reach: Vec<f64>,
    /// Kernel evaluations of the near pairs in one product.
    near_evaluations: u64,
    /// Far pairs of the tree, and those kept (not dropped out).
    far_pairs: [usize; 2],
}

impl core::fmt::Debug for Hierarchy {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Hierarchy")
            .field("order", &self.p)
            .field("tol", &self.tol)
            .field("gap", &self.gap)
            .finish_non_exhaustive()
    }
}

/// Per-box and per-disk lengths: ladders, expansion, scratch.
struct Lengths {
    ladder: usize,
    expansion: usize,
    box_scratch: usize,
    disk_scratch: usize,
}

impl Lengths {
    fn of(n: usize, p: usize) -> Lengths {
        let h = n / 2;
        let expansion = 2 * (p + 1);
        Lengths {
            ladder: 6 * (p + 1),
            expansion,
            box_scratch: translate_scratch(h.max(p), p),
            // The incoming far field, the near pairs' sum, and the scratch
            // of one translation: box to disk, or disk to disk.
            disk_scratch: 2 * expansion + translate_scratch(h.max(p), p),
        }
    }
}

impl Hierarchy {
    /// A workspace for `nb` disks of `n` nodes, far field to tolerance `tol`
    /// in `(0, 1)` (module doc).
    pub fn new(n: usize, nb: usize, tol: f64) -> Result<Self, Error> {
        check_tolerance(tol)?;
        let p = order(tol, THETA);
        let l = Lengths::of(n, p);
        let tree = Tree::new(nb, LEAF)?;
        let boxes = 2 * nb - 1;
        let per_box = |len: usize| boxes.checked_mul(len);
        let mut reach = zeros(Some(p - 1))?;
        order_table(tol, &mut reach);
        Ok(Hierarchy {
            tree,
            n,
            p,
            tol,
            gap: 0.0,
            ladders: zeros(per_box(l.ladder))?,
            multipoles: zeros(per_box(l.expansion))?,
            locals: zeros(per_box(l.expansion))?,
            box_scratch: zeros(per_box(l.box_scratch))?,
            source_active: filled(Some(boxes), false)?,
            local_active: filled(Some(boxes), false)?,
            disk_k: zeros(nb.checked_mul(2 * (n / 2 + 1)))?,
            disk_i: zeros(nb.checked_mul(2 * (p + 1)))?,
            lab: zeros(nb.checked_mul(2 * (n / 2 + 1)))?,
            disk_scratch: zeros(nb.checked_mul(l.disk_scratch))?,
            reach,
            near_evaluations: 0,
            far_pairs: [0, 0],
        })
    }

    /// The memory of [`Hierarchy::new`] (closed form, module doc).
    pub fn footprint(n: usize, nb: usize, tol: f64) -> Option<Footprint> {
        check_tolerance(tol).ok()?;
        let p = order(tol, THETA);
        let l = Lengths::of(n, p);
        let boxes = nb.checked_mul(2)?.checked_sub(1)?;
        let of = |count: usize, len: usize| Footprint::of::<f64>(count.checked_mul(len)?);
        Footprint::total([
            Tree::footprint(nb, LEAF),
            of(boxes, l.ladder),
            of(boxes, l.expansion),
            of(boxes, l.expansion),
            of(boxes, l.box_scratch),
            Footprint::of::<bool>(boxes),
            Footprint::of::<bool>(boxes),
            of(nb, 2 * (n / 2 + 1)),
            of(nb, 2 * (p + 1)),
            of(nb, 2 * (n / 2 + 1)),
            of(nb, l.disk_scratch),
            Footprint::of::<f64>(p - 1),
        ])
    }

    /// The expansion order `p`.
    pub fn order(&self) -> usize {
        self.p
    }

    /// The tree of the last [`Hierarchy::prepare`].
    pub fn tree(&self) -> &Tree {
        &self.tree
    }

    /// The far pairs of the tree of the last [`Hierarchy::prepare`], and how
    /// many of them are kept (the others are dropped out, [`super::dropout`]).
    pub fn far_pairs(&self) -> [usize; 2] {
        self.far_pairs
    }

    /// The far field on disk `i`'s circle for the coefficients of the last
    /// [`Hierarchy::apply`]: its local expansion there, `U_m`, `m = 0..=p`
    /// (complex interleaved, director frame of the disk: the field is
    /// `sum_{m=-p}^{p} U_m e^{i m psi}` with `U_{-m} = conj U_m`); zero when
    /// no far box acts on the disk.
    pub fn incoming(&self, i: usize) -> &[f64] {
        let l = Lengths::of(self.n, self.p);
        &self.disk_scratch[i * l.disk_scratch..i * l.disk_scratch + l.expansion]
    }

    /// The disks whose fields reach disk `i` directly (its near leaves'
    /// disks that are not dropped out), `i` itself included.
    pub fn near_disks(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        near_sources(&self.tree, self.gap, self.tree.leaf_of(i) as usize)
    }

    /// The coupling of disk `j`'s field onto disk `i`'s circle (`i != j`,
    /// after [`Hierarchy::prepare`] for the same `sources`, `qz` and `rho`)
    /// in the coarse space of modes 0 and 1: `block[m][m']` is the
    /// real-layout coefficient `m` (`1`, `cos psi`, `sin psi` in disk `i`'s
    /// director frame) on disk `i`'s circle of disk `j`'s basis function
    /// `m'` (`K_0(r/rho)/K_0(z)`, `K_1(r/rho)/K_1(z) cos psi`,
    /// `K_1(r/rho)/K_1(z) sin psi` in its own frame). Exact, not
    /// truncated: with sources and targets of modes `|n|, |k| <= 1` only,
    /// Graf's `K -> I` series ([`super::multipole`]) has finitely many
    /// terms, `D_k = (-1)^k S_k e^{-ik gamma} sum_{|n| <= 1} C_n
    /// K_{|n-k|}(d/rho) e^{in gamma} / K_{|n|}(z_j)`, `S_k = I_k(z_i)`,
    /// valid for every pair of disjoint disks (`c_i < d`). `scratch` has
    /// at least [`COARSE_SCRATCH`] values.
    pub fn coarse_block(
        &self,
        sources: &[SourceDisk],
        qz: &[f64],
        rho: f64,
        i: usize,
        j: usize,
        scratch: &mut [f64],
    ) -> [[f64; 3]; 3] {
        let (n, p) = (self.n, self.p);
        let h1 = n / 2 + 1;
        let (si, sj) = (&sources[i], &sources[j]);
        let (k_ln, k_value) = self.disk_k[2 * j * h1..2 * (j + 1) * h1].split_at(h1);
        let (i_ln, i_value) = self.disk_i[2 * i * (p + 1)..2 * (i + 1) * (p + 1)].split_at(p + 1);
        let source = Source {
            center: [sj.x, sj.y],
            ln: &k_ln[..2],
            ratio: &qz[j * h1..(j + 1) * h1],
            value: &k_value[..2],
        };
        let (c, rest) = scratch.split_at_mut(6);
        let (out, rest) = rest.split_at_mut(4);
        let units = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        let mut block = [[0.0; 3]; 3];
        // The shift (b - a, from disk j to disk i) and its ladder, once for
        // the three sources: F_l = K_l(d/rho), l = 0..=2.
        let (dx, dy) = (si.x - sj.x, si.y - sj.y);
        let d = libm::hypot(dx, dy);
        let gamma = [dx / d, dy / d];
        let (mut f_ln, mut f_ratio, mut f) = ([0.0; 1], [0.0; 3], [0.0; 3]);
        fill(Kind::Exterior, d / rho, &mut f_ln, &mut f_ratio);
        if plain(&k_ln[..2], &i_ln[..2], f_ln[0], &f_ratio, &mut f) {
            // translate's plain path at p_in = p_out = 1 (super::multipole):
            // G_n = C_n e^{i n gamma} / B_n, D_k = S_k (-1)^k e^{-ik gamma}
            // [G_0 F_k + G_1 F_{|1-k|} + conj(G_1) F_{1+k}].
            for (m, unit) in units.iter().enumerate() {
                disk_coefficients(unit, sj.cos_theta, sj.sin_theta, c);
                let g0 = [c[0] / k_value[0], c[1] / k_value[0]];
                let g1 = [
                    (c[2] * gamma[0] - c[3] * gamma[1]) / k_value[1],
                    (c[2] * gamma[1] + c[3] * gamma[0]) / k_value[1],
                ];
                // k = 0: F_1 (G_1 + conj G_1); k = 1: F_0 G_1 + F_2 conj G_1.
                let d0 = [g0[0] * f[0] + 2.0 * g1[0] * f[1], g0[1] * f[0]];
                let s1 = [
                    g0[0] * f[1] + g1[0] * (f[0] + f[2]),
                    g0[1] * f[1] + g1[1] * (f[0] - f[2]),
                ];
                // (-1) e^{-i gamma} = (-gamma_x, gamma_y)
                let phase = [-gamma[0], gamma[1]];
                out[0] = i_value[0] * d0[0];
                out[1] = i_value[0] * d0[1];
                out[2] = i_value[1] * (phase[0] * s1[0] - phase[1] * s1[1]);
                out[3] = i_value[1] * (phase[0] * s1[1] + phase[1] * s1[0]);
                to_director_frame(out, si.cos_theta, si.sin_theta);
                // On the circle: U_0 + 2 Re(U_1 e^{i psi}).
                block[0][m] = out[0];
                block[1][m] = 2.0 * out[2];
                block[2][m] = -2.0 * out[3];
            }
            return block;
        }
        // Normalisers or shift beyond plain doubles: translate walks the
        // terms by ratios.
        for (m, unit) in units.iter().enumerate() {
            disk_coefficients(unit, sj.cos_theta, sj.sin_theta, c);
            out.fill(0.0);
            translate(
                Translation::MultipoleToLocal,
                &c[..4],
                &source,
                [si.x, si.y],
                &i_ln[..2],
                &i_value[..2],
                rho,
                rest,
                out,
            );
            to_director_frame(out, si.cos_theta, si.sin_theta);
            block[0][m] = out[0];
            block[1][m] = 2.0 * out[2];
            block[2][m] = -2.0 * out[3];
        }
        block
    }

    /// Builds the tree for `disks` and the ladders of boxes and disks for
    /// screening length `rho` (`sources`, `qz` as in [`super::solve`]).
    pub fn prepare(
        &mut self,
        disks: &Disks,
        sources: &[SourceDisk],
        rho: f64,
    ) -> Result<(), Error> {
        self.tree.build(disks.x, disks.y, disks.radius, THETA)?;
        let (n, p) = (self.n, self.p);
        let h1 = n / 2 + 1;
        self.gap = drop_gap(self.tol, rho, n, sources.len());
        self.source_active.fill(false);
        let boxes = self.tree.boxes();
        // Activity: a far pair kept makes a source and a local; a local
        // passes down.
        self.far_pairs = [0, 0];
        for (t, bx) in boxes.iter().enumerate() {
            let mut local = bx.parent != NONE && self.local_active[bx.parent as usize];
            for &s in self.tree.far(t) {
                self.far_pairs[0] += 1;
                if !drops(circle(&boxes[s as usize]), circle(bx), self.gap) {
                    self.source_active[s as usize] = true;
                    self.far_pairs[1] += 1;
                    local = true;
                }
            }
            self.local_active[t] = local;
        }
        let lad = 6 * (p + 1);
        for (b, bx) in boxes.iter().enumerate() {
            let x = bx.radius / rho;
            let ladder = &mut self.ladders[b * lad..(b + 1) * lad];
            let (ext, reg) = ladder.split_at_mut(3 * (p + 1));
            for (kind, active, ladder) in [
                (Kind::Exterior, self.source_active[b], ext),
                (Kind::Regular, self.local_active[b], reg),
            ] {
                if active {
                    let (ln, rest) = ladder.split_at_mut(p + 1);
                    let (ratio, value) = rest.split_at_mut(p + 1);
                    fill(kind, x, ln, ratio);
                    values(ln, value);
                }
            }
        }
        let l = Lengths::of(n, p);
        for (i, s) in sources.iter().enumerate() {
            let scratch = &mut self.disk_scratch[i * l.disk_scratch..(i + 1) * l.disk_scratch];
            let (ln_k, k) = self.disk_k[2 * i * h1..2 * (i + 1) * h1].split_at_mut(h1);
            fill(Kind::Exterior, s.z, ln_k, &mut scratch[..h1]);
            values(ln_k, k);
            let (ln_i, v) = self.disk_i[2 * i * (p + 1)..2 * (i + 1) * (p + 1)].split_at_mut(p + 1);
            fill(Kind::Regular, s.z, ln_i, &mut scratch[..p + 1]);
            values(ln_i, v);
        }
        // Kernel evaluations of the near pairs summed node by node, per
        // product (the others are translated).
        let mut evaluations = 0;
        for (i, si) in sources.iter().enumerate() {
            for j in self.near_disks(i).filter(|&j| j != i) {
                if !translated(si, &sources[j]) {
                    evaluations += n as u64;
                }
            }
        }
        self.near_evaluations = evaluations;
        Ok(())
    }

    /// Sets `out` (`N` values per disk) to `E w` at every node (module doc),
    /// for `coeffs` the real-layout coefficients of every disk (`N` each),
    /// after [`Hierarchy::prepare`] for the same `sources`, `qz` and `rho`.
    /// Returns the number of kernel evaluations of the near pairs.
    pub fn apply(
        &mut self,
        fourier: &Fourier,
        sources: &[SourceDisk],
        qz: &[f64],
        rho: f64,
        coeffs: &[f64],
        out: &mut [f64],
    ) -> u64 {
        let (n, p) = (self.n, self.p);
        let h1 = n / 2 + 1;
        let l = Lengths::of(n, p);
        let (e, lad) = (l.expansion, l.ladder);
        let tree = &self.tree;
        let boxes = tree.boxes();
        let nbox = boxes.len();
        let ladders = &self.ladders;
        // A box's ladder (ln, ratio, value) of either kind.
        let ladder_of = |b: usize, kind: Kind| {
            let at = b * lad
                + if kind == Kind::Exterior {
                    0
                } else {
                    3 * (p + 1)
                };
            let lb = &ladders[at..at + 3 * (p + 1)];
            let (ln, rest) = lb.split_at(p + 1);
            let (ratio, value) = rest.split_at(p + 1);
            (ln, ratio, value)
        };
        let ext_of = |b: usize| ladder_of(b, Kind::Exterior);
        let reg_of = |b: usize| ladder_of(b, Kind::Regular);
        // A disk's ladders (ln, value): K_n(z), n = 0..=N/2, and I_m(z), m = 0..=p.
        let (disk_k, disk_i) = (&self.disk_k, &self.disk_i);
        let k_of = |j: usize| disk_k[2 * j * h1..2 * (j + 1) * h1].split_at(h1);
        let i_of = |j: usize| disk_i[2 * j * (p + 1)..2 * (j + 1) * (p + 1)].split_at(p + 1);
        // Disk `j`'s own field as the source of a translation.
        let disk_source = |j: usize| {
            let (ln, value) = k_of(j);
            Source {
                center: [sources[j].x, sources[j].y],
                ln,
                ratio: &qz[j * h1..(j + 1) * h1],
                value,
            }
        };
        let (source_active, local_active) = (&self.source_active, &self.local_active);
        // 0. Every disk's coefficients in the lab frame.
        for_each_chunk(&mut self.lab, 2 * h1, |j, c| {
            let s = &sources[j];
            disk_coefficients(&coeffs[j * n..(j + 1) * n], s.cos_theta, s.sin_theta, c);
        });
        let lab = &self.lab;
        // 1. Multipoles.
        let multipoles = &mut self.multipoles[..nbox * e];
        for_each_chunk_pair(
            multipoles,
            e,
            &mut self.box_scratch,
            l.box_scratch,
            |b, m, scratch| {
                m.fill(0.0);
                if !source_active[b] {
                    return;
                }
                let bx = &boxes[b];
                let (target_ln, _, target) = ext_of(b);
                for &j in &tree.order()[bx.first as usize..(bx.first + bx.count) as usize] {
                    let j = j as usize;
                    let c = &lab[j * 2 * h1..(j + 1) * 2 * h1];
                    let src = disk_source(j);
                    let kind = Translation::MultipoleToMultipole;
                    let to = bx.center;
                    translate(kind, c, &src, to, target_ln, target, rho, scratch, m);
                }
            },
        );
        // 2. Multipole to local.
        let (multipoles, gap, reach) = (&self.multipoles, self.gap, &self.reach);
        let locals = &mut self.locals[..nbox * e];
        for_each_chunk_pair(
            locals,
            e,
            &mut self.box_scratch,
            l.box_scratch,
            |t, loc, scratch| {
                loc.fill(0.0);
                let bt = &boxes[t];
                for &s in tree.far(t) {
                    let bs = &boxes[s as usize];
                    if drops(circle(bs), circle(bt), gap) {
                        continue;
                    }
                    // The order this pair needs at its own ratio (module doc).
                    let q = pair_order(reach, circle(bs), circle(bt));
                    let s = s as usize;
                    let (ln, ratio, value) = ext_of(s);
                    let src = Source {
                        center: bs.center,
                        ln: &ln[..=q],
                        ratio,
                        value,
                    };
                    let (target_ln, _, target) = reg_of(t);
                    let kind = Translation::MultipoleToLocal;
                    translate(
                        kind,
                        &multipoles[s * e..s * e + 2 * (q + 1)],
                        &src,
                        bt.center,
                        &target_ln[..=q],
                        target,
                        rho,
                        scratch,
                        &mut loc[..2 * (q + 1)],
                    );
                }
            },
        );
        // 3. Local to local, top-down (parents come first).
        let scratch = &mut self.box_scratch[..l.box_scratch];
        for (t, bt) in boxes.iter().enumerate().skip(1) {
            let parent = bt.parent as usize;
            if !local_active[parent] {
                continue;
            }
            let (done, rest) = self.locals.split_at_mut(t * e);
            let (ln, ratio, value) = reg_of(parent);
            let src = Source {
                center: boxes[parent].center,
                ln,
                ratio,
                value,
            };
            let (target_ln, _, target) = reg_of(t);
            let kind = Translation::LocalToLocal;
            translate(
                kind,
                &done[parent * e..(parent + 1) * e],
                &src,
                bt.center,
                target_ln,
                target,
                rho,
                scratch,
                &mut rest[..e],
            );
        }
        // 4. To the disks: the leaf's local expansion, the near disks far
        // enough apart for Graf's theorem translated onto the disk's circle,
        // the closer ones summed node by node, however close.
        let locals = &self.locals;
        for_each_chunk_pair(
            out,
            n,
            &mut self.disk_scratch,
            l.disk_scratch,
            |i, o, scratch| {
                let si = &sources[i];
                let leaf = tree.leaf_of(i) as usize;
                let (u, scratch) = scratch.split_at_mut(e);
                let (v, scratch) = scratch.split_at_mut(e);
                u.fill(0.0);
                let (target_ln, target) = i_of(i);
                if local_active[leaf] {
                    let bl = &boxes[leaf];
                    let (ln, ratio, value) = reg_of(leaf);
                    let src = Source {
                        center: bl.center,
                        ln,
                        ratio,
                        value,
                    };
                    let kind = Translation::LocalToLocal;
                    translate(
                        kind,
                        &locals[leaf * e..(leaf + 1) * e],
                        &src,
                        [si.x, si.y],
                        target_ln,
                        target,
                        rho,
                        scratch,
                        u,
                    );
                }
                v.copy_from_slice(u);
                for j in near_sources(tree, gap, leaf).filter(|&j| j != i) {
                    let sj = &sources[j];
                    let Some(q) = pair_translation(reach, si, sj) else {
                        continue;
                    };
                    translate(
                        Translation::MultipoleToLocal,
                        &lab[j * 2 * h1..(j + 1) * 2 * h1],
                        &disk_source(j),
                        [si.x, si.y],
                        &target_ln[..=q],
                        target,
                        rho,
                        scratch,
                        &mut v[..2 * (q + 1)],
                    );
                }
                to_director_frame(u, si.cos_theta, si.sin_theta);
                to_director_frame(v, si.cos_theta, si.sin_theta);
                for (k, ok) in o.iter_mut().enumerate() {
                    let (ck, sk) = fourier.node(k);
                    // sum_m V_m e^{i m psi_k}, real: V_0 + 2 Re sum_{m >= 1}.
                    let (mut c, mut s) = (1.0, 0.0);
                    let mut value = v[0];
                    for m in 1..=p {
                        (c, s) = (c * ck - s * sk, s * ck + c * sk);
                        value += 2.0 * (v[2 * m] * c - v[2 * m + 1] * s);
                    }
                    *ok = value;
                }
                // The closer pairs node by node (each node's sum in the
                // order of the sources).
                for j in near_sources(tree, gap, leaf).filter(|&j| j != i) {
                    let sj = &sources[j];
                    if translated(si, sj) {
                        continue;
                    }
                    let (w, q) = (&coeffs[j * n..(j + 1) * n], &qz[j * h1..(j + 1) * h1]);
                    for (k, ok) in o.iter_mut().enumerate() {
                        let (ck, sk) = fourier.node(k);
                        let px = si.x + si.radius * (si.cos_theta * ck - si.sin_theta * sk);
                        let py = si.y + si.radius * (si.sin_theta * ck + si.cos_theta * sk);
                        *ok += field::<false>(w, sj, q, rho, px, py).u;
                    }
                }
            },
        );
        self.near_evaluations
    }
}

/// The disks acting directly on the disks of leaf `leaf`: those of its near
/// leaves less than `gap` away, in list order (the leaf's own included).
fn near_sources(tree: &Tree, gap: f64, leaf: usize) -> impl Iterator<Item = usize> + '_ {
    let boxes = tree.boxes();
    let bl = &boxes[leaf];
    tree.near(leaf)
        .iter()
        .map(move |&t| &boxes[t as usize])
        .filter(move |bt| !drops(circle(bt), circle(bl), gap))
        .flat_map(move |bt| tree.order()[bt.first as usize..(bt.first + bt.count) as usize].iter())
        .map(|&j| j as usize)
}

/// The expansion order that meets the tolerance for source and target
/// circles `s`, `t` at their own separation ratio `(R_s + R_t)/d`
/// ([`super::multipole::order`], from its table `reach`: at most `p`).
/// The squared ratio `(R_s + R_t)^2/|d|^2` is rounded otherwise than
/// `(R_s + R_t)/hypot(d)` squared: a pair within a few ulps of a step may
/// get the order next to the one of the ratio by `hypot`, which meets
/// the bound to round-off.
fn pair_order(reach: &[f64], s: ([f64; 2], f64), t: ([f64; 2], f64)) -> usize {
    let (dx, dy, c) = (s.0[0] - t.0[0], s.0[1] - t.0[1], s.1 + t.1);
    table_order(reach, c * c / (dx * dx + dy * dy))
}

/// The order of the translation of disk `sj`'s field onto disk `si`'s
/// circle (Graf, `K -> I`), when their ratio `(c_i + c_j)/d` is at most
/// [`THETA`]: the order that meets the tolerance at that ratio (from the
/// table `reach` of orders up to `p`, [`order_table`]), at most `p`; `None`
/// for a closer pair (summed node by node).
fn pair_translation(reach: &[f64], si: &SourceDisk, sj: &SourceDisk) -> Option<usize> {
    let circles = |s: &SourceDisk| ([s.x, s.y], s.radius);
    translated(si, sj).then(|| pair_order(reach, circles(si), circles(sj)))
}

/// Whether disks `si`, `sj` are far enough apart for
/// [`pair_translation`]: `c_i + c_j <= THETA d`.
fn translated(si: &SourceDisk, sj: &SourceDisk) -> bool {
    let (dx, dy, c) = (si.x - sj.x, si.y - sj.y, si.radius + sj.radius);
    c * c <= THETA * THETA * (dx * dx + dy * dy)
}

/// The circle of a box: centre and radius.
fn circle(b: &TreeBox) -> ([f64; 2], f64) {
    (b.center, b.radius)
}

/// Scratch values of [`Hierarchy::coarse_block`]: the lab coefficients
/// of one unit source (modes 0 ..= 2), the translated modes 0, 1 and
/// [`translate_scratch`]`(1, 1)`.
pub const COARSE_SCRATCH: usize = 6 + 4 + 13;

/// The far-field tolerance must lie in `(0, 1)`.
pub fn check_tolerance(tol: f64) -> Result<(), Error> {
    match tol > 0.0 && tol < 1.0 {
        true => Ok(()),
        false => Err(Error::InvalidParameter {
            what: "tree tolerance must lie in (0, 1)",
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::super::basis::{basis_values, bessel_k_ratios};
    use super::*;
    use alloc::vec;

    /// The closed-form coarse blocks equal the projection of each source's
    /// modes 0, 1 onto the target's modes 0, 1 by a 4096-point quadrature
    /// (whose aliasing is below round-off), for pairs from a gap of 0.01 nm
    /// to 40 nm, disks of three radii at any angle, `rho / c` from 0.002
    /// (the normalisers beyond plain doubles: the translations walked by
    /// ratios) to 50.
    #[test]
    fn coarse_blocks_are_the_projection_of_the_fields() {
        let (n, quad) = (16, 4096);
        let x = [0.0, 2.51, -1.3, 9.0, 42.0];
        let y = [0.0, 0.0, 2.6, -4.0, 7.0];
        let theta = [0.3, 2.2, -1.1, 4.0, 0.9];
        let radius = [1.25, 1.25, 0.9, 1.25, 2.0];
        let disks = Disks {
            x: &x,
            y: &y,
            theta: &theta,
            radius: &radius,
        };
        for rho in [0.004, 0.5, 5.0, 50.0] {
            let nb = x.len();
            let h1 = n / 2 + 1;
            let mut qz = vec![0.0; nb * h1];
            let sources: Vec<SourceDisk> = (0..nb)
                .map(|i| SourceDisk::new(x[i], y[i], theta[i], radius[i], rho))
                .collect();
            for (s, q) in sources.iter().zip(qz.chunks_mut(h1)) {
                bessel_k_ratios(s.z, q);
            }
            let mut h = Hierarchy::new(n, nb, 1e-6).unwrap();
            h.prepare(&disks, &sources, rho).unwrap();
            let mut scratch = [0.0; COARSE_SCRATCH];
            assert!(COARSE_SCRATCH >= 10 + super::super::multipole::translate_scratch(1, 1));
            for i in 0..nb {
                for j in (0..nb).filter(|&j| j != i) {
                    let got = h.coarse_block(&sources, &qz, rho, i, j, &mut scratch);
                    let mut want = [[0.0; 3]; 3];
                    let si = &sources[i];
                    for k in 0..quad {
                        let a = 2.0 * core::f64::consts::PI * k as f64 / quad as f64;
                        let (ck, sk) = (libm::cos(a), libm::sin(a));
                        let px = si.x + si.radius * (si.cos_theta * ck - si.sin_theta * sk);
                        let py = si.y + si.radius * (si.sin_theta * ck + si.cos_theta * sk);
                        let mut values = [0.0; 4];
                        let q = &qz[j * h1..(j + 1) * h1];
                        basis_values(&sources[j], q, rho, px, py, &mut values);
                        for (m, w) in [1.0, 2.0 * ck, 2.0 * sk].iter().enumerate() {
                            for mp in 0..3 {
                                want[m][mp] += w * values[mp] / quad as f64;
                            }
                        }
                    }
                    for m in 0..3 {
                        for mp in 0..3 {
                            let err = (got[m][mp] - want[m][mp]).abs();
                            assert!(
                                err <= 1e-14 + 1e-12 * want[m][mp].abs(),
                                "rho {rho} ({i}, {j}) [{m}][{mp}]: {} vs {}",
                                got[m][mp],
                                want[m][mp]
                            );
                        }
                    }
                }
            }
        }
    }
}
