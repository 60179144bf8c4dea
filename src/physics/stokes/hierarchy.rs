//! The disk–disk sums of the mobility solve through an adaptive quadtree: the
//! free fields of the operator `I + C` ([`super::interaction`]) and the
//! Stokeslets and rotlets of the right-hand side ([`super::singularity`]), in
//! `O(Nb)` per application.
//!
//! Each solve builds the tree ([`crate::numerics::tree`], leaves and
//! opening criterion `theta` of [`Opening::for_tolerance`]) from the disks. A sum over the
//! sources `j` at the nodes of disk `i` splits, pair by pair and exactly once,
//! into
//!
//! - near: the disks of the leaves of `near(leaf_of(i))`. A pair of disks
//!   closer than [`Opening::near`] (`(c_i + c_j) / |a_i - a_j| > near`) is
//!   evaluated exactly as the direct path does (the Laurent series by
//!   Horner's rule, the Stokeslet and rotlet in closed form), however close;
//!   the others go from disk `j`'s own multipole straight into a local
//!   expansion about disk `i` (M2L at the pair's order, as a far pair of
//!   boxes), evaluated once at the nodes of `i` for all of them;
//! - far: every source's own multipole ([`super::multipole`]) moved into its
//!   leaf's (M2M), up the tree (M2M), across to the boxes of each box's far
//!   list (M2L), down to the leaves (L2L), and evaluated at the leaf's nodes.
//!
//! The expansion order follows the tolerance ([`super::multipole::order_for`]),
//! so the far part of every sum is within `tol` of the direct one relative to
//! its sources' strength; each M2L pair is translated at the least order
//! that meets `tol` at its own separation ratio `(r_s + r_t) / d <= theta`
//! ([`super::multipole::reach`]), so far pairs cost less than the criterion's
//! edge. Every box's multipole and local expansion is
//! summed in a fixed order (children, far list, then the node loop of each
//! target disk), so the result does not depend on the thread count; the
//! stages over boxes and disks run on [`crate::parallel`], the two tree walks
//! (M2M up, L2L down) serially, `O(boxes p^2)`.
//!
//! Memory ([`Hierarchy::footprint`], all reserved by [`Hierarchy::new`]):
//! the tree's (about 2 000 bytes a disk), per disk its own multipole
//! (`N + 4` complex values, 320 bytes at `N = 16`), and per box (room for
//! `2 Nb - 1`) a multipole, a local expansion and a scale,
//! `(8 (p + 1) + 1) 8` bytes: in all about `2 000 + 16 (N + 4) + 16 (8 p + 9)`
//! bytes a disk, 5.2 KB at `N = 16` and tolerance 1e-2 (`p = 21` at
//! `theta = 0.6`; `Hierarchy::footprint` gives 5 153 bytes a disk at
//! 2 000 disks), 7.6 KB at 1e-6 (`p = 40`), 9.1 KB at 1e-13 (`p = 52` at
//! 0.5); the disk-to-disk translations of near pairs take only stack room;
//! beside the GMRES
//! basis of the workspace (`8 (restart + 1) 2 N` bytes a disk, 10.5 KB at
//! `N = 16`).
//!
//! # Cost
//!
//! Instructions of one operator application (callgrind, `examples/stokes_matvec.rs`:
//! a random box at the default area fraction, `N = 16`, serial), at
//! tolerances 1e-2 / 1e-6, 2 000 disks:
//!
//! | change | 1e-2 | 1e-6 |
//! |---|---|---|
//! | leaves of 8, `theta = 0.5` (start) | 987 M | 1 136 M |
//! | M2L scratch once per target box, not zeroed per pair | 813 M | 1 085 M |
//! | M2L order per pair from its ratio | 640 M | 835 M |
//! | opening of [`Opening::for_tolerance`] (4 and 0.6; 8 and 0.6) | 482 M | 801 M |
//! | the same, rebuilt and measured again (issue 12, third session) | 517 M | 888 M |
//! | stack room zeroed once per run of `RUN` (16) boxes or disks (memset 70 M -> 4 M) | 451 M | |
//! | near disk pairs at `(c_i + c_j) / d <= 0.4` translated disk to disk | 427 M | |
//! | M2L in blocks of 4 orders, `phi` and `chi` in one pass | 289 M | |
//! | M2M rotated so the shift is real, locals evaluated 8 nodes at a time | 263 M | |
//! | L2L rotated likewise | 248 M | 508 M |
//!
//! At 10 000 disks, 1e-2: 2 737 M -> 1 296 M (31 of 36 near disks a
//! disk translated); at 3 000 disks, 1e-6: 1 317 M -> 728 M. Wall-clock
//! (`bench_step`, box, knob 1e-2, serial, tree; load average 2.3–4.2 on 2
//! cores, so indicative only): mobility stage 505 ms at 1 000 disks (1 093
//! ms before, idle machine), 2 611–2 681 ms at 3 000 (2 813 ms before):
//! the 3 000-disk time did not follow the instruction count, not
//! explained (load or memory traffic; not measured).
//!
//! The near-pair threshold `near` was swept before the L2L rotation
//! (2 000 disks, M instructions): at 1e-2 (leaves of 4, 0.6) `near` 0.3,
//! 0.4, 0.5: 271, 263, 261, leaves of 6 or `theta = 0.5` at 0.4: 261, 259,
//! leaves of 8: 279; at 1e-6 (leaves of 8, 0.6) none, 0.3, 0.4, 0.5: 665,
//! 533, 536, 542, leaves of 12 or `theta = 0.5`: 600, 578. At the final
//! opening, 1e-2: M2L 106 M (43 %, boxes and disk pairs), M2M 32 M,
//! the shift of `chi` 25 M, the Fourier analysis of the traces 17 M, the
//! remaining direct pairs 21 M (4.5 of 27 near disks a disk); 1e-6: M2L
//! 290 M (57 %). One whole tree mobility solve (`SOLVE=1`: forces and
//! torques on every disk, GMRES 1e-6, 11 iterations, right-hand side and
//! velocities included): 7 618 M -> 3 797 M instructions at tree tolerance
//! 1e-2, 12 910 M -> 7 393 M at 1e-6; of the 3 797 M, `Disks::validate`'s
//! `O(Nb^2)` overlap check takes 168 M (its own, not the tree's).

use alloc::vec::Vec;

use super::complex::Complex;
use super::exterior::horner_len;
use super::frames::Frames;
use super::interaction::{add_free_field, add_identity, analyze_traces, GROUP};
use super::multipole::{
    self, disk_free_field, disk_loads, disk_order, expansion_len, local_to_local, local_velocities,
    local_velocity, multipole_to_local, multipole_to_multipole, multipole_velocity, order_for,
    Binomials, Centre, TranslationScratch, MAX_ORDER, THETA,
};
use super::singularity::Loads;
use crate::buffer::{filled, zeros, Footprint};
use crate::numerics::geometry::disks::strictly_inside;
use crate::numerics::geometry::{Disks, Fourier};
use crate::numerics::solve::LinOp;
use crate::numerics::tree::workspace::THETA_RESERVED;
use crate::numerics::tree::{Tree, TreeBox, NONE};
use crate::parallel::for_each_chunk;
use crate::Error;

/// The shape of the tree: at most `leaf` disks a leaf (at least 1), boxes
/// well separated when `r_s + r_t <= theta |c_s - c_t|`, `theta` in
/// `[THETA_RESERVED, 1)` (the tree's reserved lists are sized for it); and
/// which near disk pairs are translated (`near`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Opening {
    pub leaf: usize,
    pub theta: f64,
    /// Near disk pairs with `(c_i + c_j) / |a_i - a_j| <= near` (at most
    /// `theta`) are translated disk to disk (M2L), the others evaluated
    /// at every node.
    pub near: f64,
}

impl Opening {
    /// The opening of [`Hierarchy::new`] at tolerance `tol`: the least
    /// instruction count of one operator application (module doc) among
    /// leaves of 2 to 16 disks and `theta` from 0.4 to 0.7, measured at 1e-2
    /// (leaves of 4, `theta = 0.6`, used down to 1e-4) and 1e-6 (8 and 0.6,
    /// down to 1e-8); below, 8 and [`THETA`] (0.6 would need orders above
    /// [`MAX_ORDER`] from about 1e-11). Near pairs translated at `near =
    /// 0.4`, within 1 % of the least count of the sweep at 1e-2 (0.5) and
    /// at 1e-6 (0.3) (module doc); not measured below 1e-6.
    pub fn for_tolerance(tol: f64) -> Opening {
        let (leaf, theta) = if tol >= 1e-4 {
            (4, 0.6)
        } else if tol >= 1e-8 {
            (8, 0.6)
        } else {
            (8, THETA)
        };
        Opening {
            leaf,
            theta,
            near: 0.4,
        }
    }
}

/// One expansion on the stack.
type Scratch = [Complex; expansion_len(MAX_ORDER)];

const EMPTY: Scratch = [Complex::ZERO; expansion_len(MAX_ORDER)];

/// Boxes or disks handled by one call of [`for_each_chunk`], which zeroes
/// its stack room once for all of them.
const RUN: usize = 16;

/// Adds to `u` (per node `[Re.., Im..]`) the velocity of the local
/// expansion `local` about `centre` at `nodes`, [`GROUP`] nodes at a time
/// (then one by one).
fn add_local(local: &[Complex], centre: Centre, nodes: &[Complex], u: &mut [f64]) {
    let n = nodes.len();
    let mut add = |k: usize, v: Complex| {
        u[k] += v.re;
        u[n + k] += v.im;
    };
    let groups = nodes.chunks_exact(GROUP);
    let rest = groups.remainder();
    for (g, x) in groups.enumerate() {
        let x: [Complex; GROUP] = core::array::from_fn(|l| x[l]);
        for (l, v) in local_velocities(local, centre, x).into_iter().enumerate() {
            add(g * GROUP + l, v);
        }
    }
    for (k, &x) in rest.iter().enumerate() {
        add(n - rest.len() + k, local_velocity(local, centre, x));
    }
}

/// The tree, the expansions of its boxes and the disks' own multipoles.
#[derive(Debug, Clone)]
pub struct Hierarchy {
    tree: Tree,
    theta: f64,
    order: usize,
    /// `reach[q]` ([`super::multipole::reach`]) for `q <= order`: each
    /// M2L pair is translated at the least order that reaches its
    /// separation ratio.
    reach: [f64; MAX_ORDER + 1],
    binomials: Binomials,
    /// Per box the scale `R` of its expansions: its radius, raised to
    /// `|c_child - c| + R_child` for each child, so that every M2M and L2L
    /// power has modulus at most 1.
    scale: Vec<f64>,
    /// Per box its multipole, then its local expansion: `expansion_len(p)`
    /// complex values each, as `[re, im]` pairs.
    multipole: Vec<f64>,
    local: Vec<f64>,
    /// Per disk its own multipole, `expansion_len(disk_order(N))` values
    /// (the loads use the first `expansion_len(1)`).
    sources: Vec<Complex>,
    stride: usize,
    /// Coefficients filled per disk by the last [`Hierarchy::pass`].
    source_len: usize,
    /// Near disk pairs `i != j` with `(c_i + c_j) / |a_i - a_j| <=
    /// near_theta` go from disk `j`'s own multipole into a local expansion
    /// about disk `i` (M2L at the pair's order, at most `near_order`)
    /// instead of being evaluated at every node.
    near_theta: f64,
    near_order: usize,
    /// Ordered (source, target) disk pairs of near leaves, self pairs
    /// included.
    pub near_pairs: u64,
    /// Of those, the pairs translated (`near_theta`); the others, but the
    /// self pairs, are evaluated directly.
    pub translated_pairs: u64,
}

/// At most `2 Nb - 1` boxes (the tree's bound: every box that is not a leaf
/// has two children or more).
fn max_boxes(n_disks: usize) -> usize {
    n_disks.saturating_mul(2).saturating_sub(1)
}

fn load(src: &[f64], out: &mut [Complex]) {
    for (o, c) in out.iter_mut().zip(src.chunks_exact(2)) {
        *o = Complex::new(c[0], c[1]);
    }
}

fn store(src: &[Complex], out: &mut [f64]) {
    for (c, o) in src.iter().zip(out.chunks_exact_mut(2)) {
        (o[0], o[1]) = (c.re, c.im);
    }
}

impl Hierarchy {
    /// Room for `n_disks` disks of `n_points` nodes, expansions of the order
    /// that meets `tol`, the tree of [`Opening::for_tolerance`]. Errors:
    /// `InvalidParameter` (tolerance), `OutOfMemory`.
    pub fn new(n_points: usize, n_disks: usize, tol: f64) -> Result<Self, Error> {
        Self::with_opening(n_points, n_disks, tol, Opening::for_tolerance(tol))
    }

    /// As [`Hierarchy::new`] with the tree of `opening`. Errors as there,
    /// and `InvalidParameter` for an opening out of range.
    pub fn with_opening(
        n_points: usize,
        n_disks: usize,
        tol: f64,
        opening: Opening,
    ) -> Result<Self, Error> {
        if !(opening.theta >= THETA_RESERVED && opening.theta < 1.0) {
            return Err(Error::InvalidParameter {
                what: "theta: the Stokes tree's opening criterion must lie in [0.25, 1)",
            });
        }
        let order = order_for(tol, opening.theta)?;
        let tree = Tree::new(n_disks, opening.leaf)?;
        let boxes = max_boxes(n_disks);
        let per_box = boxes.checked_mul(2 * expansion_len(order));
        let stride = expansion_len(disk_order(n_points));
        let mut reach = [0.0; MAX_ORDER + 1];
        for (q, r) in reach.iter_mut().enumerate().take(order + 1).skip(1) {
            *r = multipole::reach(q, tol);
        }
        let near_theta = opening.near.min(opening.theta);
        let near_order = order_at(&reach[1..=order], near_theta);
        Ok(Hierarchy {
            tree,
            theta: opening.theta,
            order,
            reach,
            binomials: Binomials::new(order)?,
            scale: zeros(Some(boxes))?,
            multipole: zeros(per_box)?,
            local: zeros(per_box)?,
            sources: filled(n_disks.checked_mul(stride), Complex::ZERO)?,
            stride,
            source_len: 0,
            near_theta,
            near_order,
            near_pairs: 0,
            translated_pairs: 0,
        })
    }

    /// The memory of [`Hierarchy::new`] (closed form); `None` for a
    /// tolerance out of reach or sizes that overflow.
    pub fn footprint(n_points: usize, n_disks: usize, tol: f64) -> Option<Footprint> {
        let opening = Opening::for_tolerance(tol);
        let order = order_for(tol, opening.theta).ok()?;
        let boxes = max_boxes(n_disks);
        let per_box = boxes.checked_mul(2 * expansion_len(order))?;
        let stride = expansion_len(disk_order(n_points));
        Footprint::total([
            Tree::footprint(n_disks, opening.leaf),
            Binomials::footprint(order),
            Footprint::of::<f64>(boxes),
            Footprint::of::<f64>(per_box),
            Footprint::of::<f64>(per_box),
            Footprint::of::<Complex>(n_disks.checked_mul(stride)?),
        ])
    }

    /// The expansion order.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Rebuilds the tree for `disks` and the boxes' scales. Errors: the
    /// tree's (a configuration that needs more boxes than reserved).
    pub fn build(&mut self, disks: &Disks) -> Result<(), Error> {
        self.tree
            .build(disks.x, disks.y, disks.radius, self.theta)?;
        let boxes = self.tree.boxes();
        for (s, b) in self.scale.iter_mut().zip(boxes) {
            *s = b.radius;
        }
        for b in (1..boxes.len()).rev() {
            let p = boxes[b].parent as usize;
            let reach = (centre_of(&boxes[b]) - centre_of(&boxes[p])).abs() + self.scale[b];
            self.scale[p] = self.scale[p].max(reach);
        }
        let centre = |i: usize| (Complex::new(disks.x[i], disks.y[i]), disks.radius[i]);
        let (mut near, mut translated) = (0, 0);
        for &t in self.tree.leaves() {
            let sources: u32 = self
                .tree
                .near(t as usize)
                .iter()
                .map(|&s| boxes[s as usize].count)
                .sum();
            near += u64::from(boxes[t as usize].count) * u64::from(sources);
            for i in self.disks_of(&boxes[t as usize]) {
                let pairs = self
                    .near(t as usize)
                    .filter(|&j| j != i && self.near_order_of(centre(i), centre(j)).is_some());
                translated += pairs.count() as u64;
            }
        }
        (self.near_pairs, self.translated_pairs) = (near, translated);
        Ok(())
    }

    fn centre(&self, b: usize) -> Centre {
        Centre {
            at: centre_of(&self.tree.boxes()[b]),
            scale: self.scale[b],
        }
    }

    /// The disks of box `b`.
    fn disks_of(&self, b: &TreeBox) -> impl Iterator<Item = usize> + '_ {
        self.tree.order()[b.first as usize..(b.first + b.count) as usize]
            .iter()
            .map(|&j| j as usize)
    }

    /// The disks whose fields act on the disks of leaf `leaf` directly, in a
    /// fixed order.
    pub fn near(&self, leaf: usize) -> impl Iterator<Item = usize> + '_ {
        let boxes = self.tree.boxes();
        self.tree
            .near(leaf)
            .iter()
            .flat_map(move |&s| self.disks_of(&boxes[s as usize]))
    }

    /// The leaf of disk `i`.
    pub fn leaf_of(&self, i: usize) -> usize {
        self.tree.leaf_of(i) as usize
    }

    /// Fills the disks' own multipoles (`fill(j, out)`, `out` of length
    /// `expansion_len(q)`, about the centre of disk `j` of `frames` at the
    /// scale of its radius), then every box's local expansion of its far
    /// sources (module doc).
    pub fn pass(&mut self, frames: &Frames, q: usize, fill: impl Fn(usize, &mut [Complex])) {
        self.gather(frames, q, fill);
        self.across();
        self.downward();
    }

    /// The disks' own multipoles as in [`Hierarchy::pass`], and every box's
    /// multipole.
    fn gather(&mut self, frames: &Frames, q: usize, fill: impl Fn(usize, &mut [Complex])) {
        let len = expansion_len(q);
        self.source_len = len;
        for (j, s) in self.sources.chunks_exact_mut(self.stride).enumerate() {
            fill(j, &mut s[..len]);
        }
        self.upward(frames, len);
    }

    /// After a solve: every box's multipole of the solved free fields (modes
    /// per disk `[Re, Im]` of `N` values) and of the loads, for
    /// [`Hierarchy::velocity_at`].
    pub fn gather_solution(&mut self, frames: &Frames, modes: &[f64], loads: &Loads) {
        let n = modes.len() / frames.len() / 2;
        let q = disk_order(n);
        self.gather(frames, q, |j, out| {
            let m = &modes[2 * n * j..2 * n * (j + 1)];
            disk_free_field(&m[..n], &m[n..], frames.phase[j], out);
            let mut l = [Complex::ZERO; expansion_len(1)];
            disk_loads(
                loads.force[j],
                loads.torque[j],
                loads.mu,
                frames.radius[j],
                &mut l,
            );
            for (k, v) in [0, 1, q + 1, q + 2].into_iter().zip(l) {
                out[k] += v;
            }
        });
    }

    /// Where `x` lies after [`Hierarchy::gather_solution`]: inside a disk,
    /// or outside all with the velocity of every source there, `direct(j)`
    /// the exact velocity of disk `j` at `x` for the disks of the leaves that
    /// are not well separated from `x`, the boxes' multipoles for the others
    /// (a box `b` is well separated from the point when
    /// `r_b <= theta |x - c_b|`). A stackless walk of the tree (children,
    /// then the next sibling up the parents), in a fixed order.
    pub fn velocity_at(
        &self,
        frames: &Frames,
        x: Complex,
        direct: impl Fn(usize) -> Complex,
    ) -> Site {
        let (boxes, e, c) = (self.tree.boxes(), self.box_len(), expansion_len(self.order));
        let (mut u, mut m) = (Complex::ZERO, EMPTY);
        let mut b = 0;
        loop {
            let t = &boxes[b];
            if t.radius <= self.theta * (x - centre_of(t)).abs() {
                load(&self.multipole[b * e..(b + 1) * e], &mut m[..c]);
                u += multipole_velocity(&m[..c], self.centre(b), x);
            } else if t.is_leaf() {
                for j in self.disks_of(t) {
                    let a = frames.center[j];
                    if strictly_inside(x.re, x.im, a.re, a.im, frames.radius[j]) {
                        return Site::Inside(j);
                    }
                    u += direct(j);
                }
            } else if let Some(first) = t.kids().next() {
                b = first as usize;
                continue;
            }
            // the next box: a later sibling of `b` or of an ancestor
            loop {
                if b == 0 {
                    return Site::Outside(u);
                }
                let p = boxes[b].parent as usize;
                if let Some(s) = boxes[p].kids().skip_while(|&s| s as usize != b).nth(1) {
                    b = s as usize;
                    break;
                }
                b = p;
            }
        }
    }

    /// The least order (at most the expansion order) within the tolerance
    /// at separation ratio `rho`.
    fn order_at(&self, rho: f64) -> usize {
        order_at(&self.reach[1..=self.order], rho)
    }

    /// The order at which the near pair of target disk `(a_i, c_i)` and
    /// source disk `(a_j, c_j)` is translated, or `None` when it is
    /// evaluated directly.
    fn near_order_of(&self, (ai, ci): (Complex, f64), (aj, cj): (Complex, f64)) -> Option<usize> {
        let rho = (ci + cj) / (ai - aj).abs();
        (rho <= self.near_theta).then(|| self.order_at(rho))
    }

    /// Values of one box's expansion in `multipole` and `local`.
    fn box_len(&self) -> usize {
        2 * expansion_len(self.order)
    }

    /// Sources into their leaves' multipoles (P2M as M2M), then up the tree.
    fn upward(&mut self, frames: &Frames, len: usize) {
        let (e, c) = (self.box_len(), expansion_len(self.order));
        let nbox = self.tree.boxes().len();
        let mut multipole = core::mem::take(&mut self.multipole);
        let this = &*self;
        let leaf_multipoles = |r: usize, out: &mut [f64]| {
            let (mut m, mut scratch) = (EMPTY, TranslationScratch::new());
            for (k, out) in out.chunks_exact_mut(e).enumerate() {
                let b = r * RUN + k;
                let t = &this.tree.boxes()[b];
                m[..c].fill(Complex::ZERO);
                if t.children == [NONE; 4] {
                    let to = this.centre(b);
                    for j in this.disks_of(t) {
                        let from = Centre {
                            at: frames.center[j],
                            scale: frames.radius[j],
                        };
                        let src = &this.sources[j * this.stride..j * this.stride + len];
                        let (b, dst) = (&this.binomials, &mut m[..c]);
                        multipole_to_multipole(b, src, from, dst, to, &mut scratch);
                    }
                }
                store(&m[..c], out);
            }
        };
        for_each_chunk(&mut multipole[..nbox * e], RUN * e, leaf_multipoles);
        let (mut child, mut parent, mut scratch) = (EMPTY, EMPTY, TranslationScratch::new());
        for b in (1..nbox).rev() {
            let p = self.tree.boxes()[b].parent as usize;
            load(&multipole[b * e..(b + 1) * e], &mut child[..c]);
            load(&multipole[p * e..(p + 1) * e], &mut parent[..c]);
            let (from, to) = (self.centre(b), self.centre(p));
            let (src, dst) = (&child[..c], &mut parent[..c]);
            multipole_to_multipole(&self.binomials, src, from, dst, to, &mut scratch);
            store(&parent[..c], &mut multipole[p * e..(p + 1) * e]);
        }
        self.multipole = multipole;
    }

    /// Every box's far list into its local expansion (M2L), in list order.
    fn across(&mut self) {
        let (e, c) = (self.box_len(), expansion_len(self.order));
        let nbox = self.tree.boxes().len();
        let mut local = core::mem::take(&mut self.local);
        let this = &*self;
        for_each_chunk(&mut local[..nbox * e], RUN * e, |r, run| {
            let (mut l, mut m, mut scratch) = (EMPTY, EMPTY, TranslationScratch::new());
            for (k, out) in run.chunks_exact_mut(e).enumerate() {
                let t = r * RUN + k;
                l[..c].fill(Complex::ZERO);
                let to = this.centre(t);
                let target = &this.tree.boxes()[t];
                for &s in this.tree.far(t) {
                    let s = s as usize;
                    let source = &this.tree.boxes()[s];
                    let rho = (source.radius + target.radius) / (to.at - centre_of(source)).abs();
                    let q = this.order_at(rho);
                    load(&this.multipole[s * e..(s + 1) * e], &mut m[..c]);
                    let from = this.centre(s);
                    let (b, dst) = (&this.binomials, &mut l[..c]);
                    multipole_to_local(b, &m[..c], from, dst, to, q, &mut scratch);
                }
                store(&l[..c], out);
            }
        });
        self.local = local;
    }

    /// Every box's local expansion down to its children (L2L), top-down.
    fn downward(&mut self) {
        let (e, c) = (self.box_len(), expansion_len(self.order));
        let (mut parent, mut child, mut scratch) = (EMPTY, EMPTY, TranslationScratch::new());
        for b in 1..self.tree.boxes().len() {
            let p = self.tree.boxes()[b].parent as usize;
            load(&self.local[p * e..(p + 1) * e], &mut parent[..c]);
            load(&self.local[b * e..(b + 1) * e], &mut child[..c]);
            let (from, to) = (self.centre(p), self.centre(b));
            let (src, dst) = (&parent[..c], &mut child[..c]);
            local_to_local(&self.binomials, src, from, dst, to, &mut scratch);
            store(&child[..c], &mut self.local[b * e..(b + 1) * e]);
        }
    }

    /// Adds to `local` (about `to`) disk `j`'s own multipole of the last
    /// [`Hierarchy::pass`], translated at order `q` (M2L).
    fn translate_disk(
        &self,
        frames: &Frames,
        j: usize,
        local: &mut [Complex],
        to: Centre,
        q: usize,
        scratch: &mut TranslationScratch,
    ) {
        let from = Centre {
            at: frames.center[j],
            scale: frames.radius[j],
        };
        let src = &self.sources[j * self.stride..j * self.stride + self.source_len];
        multipole_to_local(&self.binomials, src, from, local, to, q, scratch);
    }

    /// Adds to `u` (per node `[Re.., Im..]`, global frame) the far field at
    /// `nodes`, all inside leaf `leaf`, from its local expansion, with room
    /// `l` for it.
    fn add_far(&self, leaf: usize, nodes: &[Complex], u: &mut [f64], l: &mut Scratch) {
        let (e, c) = (self.box_len(), expansion_len(self.order));
        load(&self.local[leaf * e..(leaf + 1) * e], &mut l[..c]);
        add_local(&l[..c], self.centre(leaf), nodes, u);
    }

    /// After [`Hierarchy::pass_loads`]: writes into `b` (per node `[Re..,
    /// Im..]`, global frame) the velocity of every disk's Stokeslet and
    /// rotlet at `nodes`, those of disk `i`: the near disks in closed form
    /// (disk `i` itself included) or, when well separated from disk `i`
    /// (`near_theta`), through a local expansion about it, and the far ones
    /// through the leaf's.
    pub fn put_loads(
        &self,
        frames: &Frames,
        loads: &Loads,
        i: usize,
        nodes: &[Complex],
        b: &mut [f64],
    ) {
        let leaf = self.leaf_of(i);
        let to = Centre {
            at: frames.center[i],
            scale: frames.radius[i],
        };
        let n = nodes.len();
        b.fill(0.0);
        let (mut local, mut scratch) = (EMPTY, TranslationScratch::new());
        let cl = expansion_len(self.near_order);
        for j in self.near(leaf) {
            let from = (frames.center[j], frames.radius[j]);
            match self.near_order_of((to.at, to.scale), from) {
                Some(q) => self.translate_disk(frames, j, &mut local[..cl], to, q, &mut scratch),
                None => {
                    for (k, &x) in nodes.iter().enumerate() {
                        let v = loads.of_disk(frames, j, x);
                        (b[k], b[n + k]) = (b[k] + v.re, b[n + k] + v.im);
                    }
                }
            }
        }
        add_local(&local[..cl], to, nodes, b);
        self.add_far(leaf, nodes, b, &mut local);
    }

    /// The Stokeslets and rotlets of `loads` through the tree, for
    /// [`Hierarchy::put_loads`].
    pub fn pass_loads(&mut self, frames: &Frames, loads: &Loads) {
        self.pass(frames, 1, |j, out| {
            disk_loads(
                loads.force[j],
                loads.torque[j],
                loads.mu,
                frames.radius[j],
                out,
            )
        });
    }
}

/// Where a point lies ([`Hierarchy::velocity_at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Site {
    /// Strictly inside disk `i`.
    Inside(usize),
    /// Outside every disk, with the velocity of all sources there.
    Outside(Complex),
}

/// `I + C` ([`super::interaction`]) with the other disks' free fields
/// through the tree; `modes` and `tables` as there.
pub struct TreeInteraction<'a> {
    pub fourier: &'a Fourier,
    pub frames: &'a Frames,
    pub modes: &'a mut [f64],
    pub tables: &'a mut [Complex],
    pub hierarchy: &'a mut Hierarchy,
    /// Free fields evaluated at a point so far, near pairs only.
    pub evaluations: u64,
}

impl LinOp for TreeInteraction<'_> {
    fn dim(&self) -> usize {
        2 * self.fourier.len() * self.frames.len()
    }

    fn apply(&mut self, out: &mut [f64], x: &[f64]) {
        let (fourier, frames) = (self.fourier, self.frames);
        let n = fourier.len();
        analyze_traces(fourier, x, self.modes, self.tables);
        let modes = &*self.modes;
        self.hierarchy.pass(frames, disk_order(n), |j, out| {
            let m = &modes[2 * n * j..2 * n * (j + 1)];
            disk_free_field(&m[..n], &m[n..], frames.phase[j], out);
        });
        let (h, tables) = (&*self.hierarchy, &*self.tables);
        let len = horner_len(n);
        let direct = h.near_pairs - h.translated_pairs - frames.len() as u64;
        self.evaluations += direct * n as u64;
        let cl = expansion_len(h.near_order);
        for_each_chunk(out, RUN * 2 * n, |r, run| {
            let (mut near, mut far, mut scratch) = (EMPTY, EMPTY, TranslationScratch::new());
            for (k, o) in run.chunks_exact_mut(2 * n).enumerate() {
                let i = r * RUN + k;
                let nodes = &frames.nodes[i * n..(i + 1) * n];
                let to = Centre {
                    at: frames.center[i],
                    scale: frames.radius[i],
                };
                o.fill(0.0);
                near[..cl].fill(Complex::ZERO);
                let leaf = h.leaf_of(i);
                for j in h.near(leaf).filter(|&j| j != i) {
                    let from = (frames.center[j], frames.radius[j]);
                    match h.near_order_of((to.at, to.scale), from) {
                        Some(q) => {
                            h.translate_disk(frames, j, &mut near[..cl], to, q, &mut scratch)
                        }
                        None => {
                            add_free_field(frames, j, &tables[j * len..(j + 1) * len], nodes, o)
                        }
                    }
                }
                add_local(&near[..cl], to, nodes, o);
                h.add_far(leaf, nodes, o, &mut far);
                add_identity(frames, i, &x[2 * n * i..2 * n * (i + 1)], o);
            }
        });
    }
}

/// The least order `q` with `rho <= reach[q - 1]` (`reach` from order 1),
/// or the last.
fn order_at(reach: &[f64], rho: f64) -> usize {
    reach
        .iter()
        .position(|&r| rho <= r)
        .map_or(reach.len(), |q| q + 1)
}

fn centre_of(b: &TreeBox) -> Complex {
    Complex::new(b.center[0], b.center[1])
}
