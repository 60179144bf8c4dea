//! The mobility operator `I + C` on the traces `Y` of all disks.
//!
//! Unknowns: for each disk `i`, `Y_i(x_k) = M_i(x_k) - v_i - omega_i (x_k - a_i)^perp`
//! at its `N` nodes, in its own frame, stored as `[Re Y_i(x_0..), Im Y_i(x_0..)]`
//! (`2N` values per disk). The DFT of `Y_j` gives the free field `M_j` of disk
//! `j` ([`super::exterior`]). On disk `i` it is exactly `Y_i` plus the rigid
//! motion (the self block is the identity); the other disks add
//! `(C Y)_i(x_k) = e^{-i theta_i} sum_{j != i} e^{i theta_j} M_j(z_j(x_k))`,
//! evaluated exactly from the Laurent series at the target nodes however close
//! the disks are.
//!
//! One application costs `O(Nb N^2)` for the DFTs and Horner tables and
//! `O(Nb^2 N^2)` for the evaluations, done source disk by source disk over
//! groups of [`GROUP`] target nodes whose Horner recurrences interleave and
//! vectorise. A
//! dense matrix of `C` would hold `(2 N Nb)^2` values (30 MB at `N = 16`,
//! `Nb = 60`; 118 MB at `N = 32`) and its product streams them all from
//! memory every iteration: measured, no faster than these evaluations at
//! `N = 16` and slower at `N = 32`.

use super::complex::Complex;
use super::exterior::{exterior_velocities, exterior_velocity, horner_len, horner_table};
use super::frames::Frames;
use crate::numerics::geometry::Fourier;
use crate::numerics::solve::LinOp;
use crate::parallel::for_each_chunk;

/// Target nodes evaluated together (a multiple of 2; `N` is even).
pub const GROUP: usize = 8;

/// `I + C` for the disks of `frames`; `modes` and `tables` are scratch for
/// the `2 N Nb` Fourier coefficients of the argument and their Horner tables.
pub struct Interaction<'a> {
    pub fourier: &'a Fourier,
    pub frames: &'a Frames,
    pub modes: &'a mut [f64],
    pub tables: &'a mut [Complex],
    /// Free fields evaluated at a point so far (one disk's Laurent series at
    /// one target).
    pub evaluations: u64,
}

/// Fills `modes` (per disk `[Re, Im]` of the `N` complex modes, FFT order) with
/// the DFT of the traces `y` (same layout, node values), and `tables` with
/// their Horner tables (per disk, [`horner_len`] values).
pub fn analyze_traces(fourier: &Fourier, y: &[f64], modes: &mut [f64], tables: &mut [Complex]) {
    let n = fourier.len();
    for_each_chunk(modes, 2 * n, |j, m| {
        let (re, im) = m.split_at_mut(n);
        let yj = &y[2 * n * j..2 * n * (j + 1)];
        fourier.analyze_complex(&yj[..n], &yj[n..], re, im);
    });
    for (m, t) in modes
        .chunks_exact(2 * n)
        .zip(tables.chunks_exact_mut(horner_len(n)))
    {
        let (re, im) = m.split_at(n);
        horner_table(re, im, t);
    }
}

/// Velocity at `x` (global frame) of the free fields of all disks, given
/// their Horner tables.
pub fn free_field(frames: &Frames, tables: &[Complex], n: usize, x: Complex) -> Complex {
    let len = horner_len(n);
    let mut u = Complex::ZERO;
    for (j, t) in tables.chunks_exact(len).enumerate() {
        u += disk_free_field_at(frames, j, t, x);
    }
    u
}

/// Velocity at `x` (global frame) of the free field of disk `j` with Horner
/// table `table`.
pub fn disk_free_field_at(frames: &Frames, j: usize, table: &[Complex], x: Complex) -> Complex {
    frames.phase[j] * exterior_velocity(table, frames.local(j, x))
}

/// Adds to `u` (per node `[Re.., Im..]`, `2 * nodes.len()` values) the free
/// field of disk `j` with Horner table `table` at `L` consecutive nodes from
/// `k`, in the global frame.
fn add_group<const L: usize>(
    frames: &Frames,
    j: usize,
    table: &[Complex],
    nodes: &[Complex],
    k: usize,
    u: &mut [f64],
) {
    let n = nodes.len();
    let z: [Complex; L] = core::array::from_fn(|l| frames.local(j, nodes[k + l]));
    for (l, v) in exterior_velocities(table, z).into_iter().enumerate() {
        let v = frames.phase[j] * v;
        u[k + l] += v.re;
        u[n + k + l] += v.im;
    }
}

/// Adds to `u` (per node `[Re.., Im..]`) the free field of disk `j` with
/// Horner table `table` at every node of `nodes`, in the global frame, over
/// groups of [`GROUP`] nodes (then pairs).
pub fn add_free_field(
    frames: &Frames,
    j: usize,
    table: &[Complex],
    nodes: &[Complex],
    u: &mut [f64],
) {
    let n = nodes.len();
    let mut k = 0;
    while k + GROUP <= n {
        add_group::<GROUP>(frames, j, table, nodes, k, u);
        k += GROUP;
    }
    while k < n {
        add_group::<2>(frames, j, table, nodes, k, u);
        k += 2;
    }
}

/// Turns `o`, the other disks' fields at the nodes of disk `i` (global
/// frame), into row `i` of `(I + C) x`: `o = x_i + e^{-i theta_i} o`.
pub fn add_identity(frames: &Frames, i: usize, xi: &[f64], o: &mut [f64]) {
    let n = xi.len() / 2;
    let to_local = frames.phase[i].conj();
    for k in 0..n {
        let u = to_local * Complex::new(o[k], o[n + k]);
        o[k] = xi[k] + u.re;
        o[n + k] = xi[n + k] + u.im;
    }
}

impl LinOp for Interaction<'_> {
    fn dim(&self) -> usize {
        2 * self.fourier.len() * self.frames.len()
    }

    fn apply(&mut self, out: &mut [f64], x: &[f64]) {
        let (fourier, frames) = (self.fourier, self.frames);
        let n = fourier.len();
        analyze_traces(fourier, x, self.modes, self.tables);
        let tables = &*self.tables;
        let len = horner_len(n);
        let nb = frames.len() as u64;
        self.evaluations += nb * (nb - 1) * n as u64;
        for_each_chunk(out, 2 * n, |i, o| {
            let nodes = &frames.nodes[i * n..(i + 1) * n];
            o.fill(0.0);
            for (j, table) in tables.chunks_exact(len).enumerate() {
                if j != i {
                    add_free_field(frames, j, table, nodes, o);
                }
            }
            add_identity(frames, i, &x[2 * n * i..2 * n * (i + 1)], o);
        });
    }
}
