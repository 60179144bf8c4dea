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

use super::complex::Complex;
use super::exterior::exterior_velocity;
use super::frames::Frames;
use crate::geometry::Fourier;
use crate::parallel::for_each_chunk;
use crate::solve::LinOp;

/// `I + C` for the disks of `frames`; `modes` is scratch for the `2 N Nb`
/// Fourier coefficients of the argument.
pub struct Interaction<'a> {
    pub fourier: &'a Fourier,
    pub frames: &'a Frames,
    pub modes: &'a mut [f64],
    /// Free fields evaluated at a point so far (one disk's Laurent series at
    /// one target).
    pub evaluations: u64,
}

/// Fills `modes` (per disk `[Re, Im]` of the `N` complex modes, FFT order) with
/// the DFT of the traces `y` (same layout, node values).
pub fn analyze_traces(fourier: &Fourier, y: &[f64], modes: &mut [f64]) {
    let n = fourier.len();
    for_each_chunk(modes, 2 * n, |j, m| {
        let (re, im) = m.split_at_mut(n);
        let yj = &y[2 * n * j..2 * n * (j + 1)];
        fourier.analyze_complex(&yj[..n], &yj[n..], re, im);
    });
}

/// Velocity at `x` (global frame) of the free fields of all disks but `skip`,
/// given their modes.
pub fn free_field(
    frames: &Frames,
    modes: &[f64],
    n: usize,
    x: Complex,
    skip: Option<usize>,
) -> Complex {
    let mut u = Complex::ZERO;
    for j in (0..frames.len()).filter(|&j| Some(j) != skip) {
        let m = &modes[2 * n * j..2 * n * (j + 1)];
        let (re, im) = m.split_at(n);
        u += frames.phase[j] * exterior_velocity(re, im, frames.local(j, x));
    }
    u
}

impl LinOp for Interaction<'_> {
    fn dim(&self) -> usize {
        2 * self.fourier.len() * self.frames.len()
    }

    fn apply(&mut self, out: &mut [f64], x: &[f64]) {
        let (fourier, frames) = (self.fourier, self.frames);
        let n = fourier.len();
        analyze_traces(fourier, x, self.modes);
        let modes = &*self.modes;
        let nb = frames.len() as u64;
        self.evaluations += nb * (nb - 1) * n as u64;
        for_each_chunk(out, 2 * n, |i, o| {
            let xi = &x[2 * n * i..2 * n * (i + 1)];
            let to_local = frames.phase[i].conj();
            for k in 0..n {
                let u = to_local * free_field(frames, modes, n, frames.nodes[i * n + k], Some(i));
                o[k] = xi[k] + u.re;
                o[n + k] = xi[n + k] + u.im;
            }
        });
    }
}
