//! Hydrophobic stress, forces, torques and free energy from a solved `u`.
//!
//! Stress tensor (paper, after eq. FandTdef):
//!
//! ```text
//! T = gamma [ u^2/rho I + rho (|grad u|^2 I - 2 grad u grad u^T) ],
//! F_i = int_{Gamma_i} T nu ds,   T_i = int_{Gamma_i} (x - a_i)^perp . (T nu) ds   (eq. FandTdef)
//! ```
//!
//! and the hydrophobic part of the free energy, by integration by parts of
//! eq. free_energy with eq. SL (eq. free_energy2),
//!
//! ```text
//! F_hyd = gamma int_Omega (rho |grad u|^2 + u^2/rho) dx = -gamma rho sum_i int_{Gamma_i} u du/dnu ds,
//! ```
//!
//! `nu` the disk's outward normal. The computed `u` is an exact solution of
//! eq. SL in the fluid (a sum of exact exterior fields), so `div T = 0` there
//! and the forces sum to zero up to round-off and the truncation below.
//!
//! On circle `i` (angle `psi` from the director, local frame) the field is
//! `u = sum_m U_m e^{i m psi}`: disk `i`'s own coefficients plus every
//! neighbour's, translated by Graf's theorem ([`super::translation`]); the
//! radial derivative `u_r` has coefficients `R_m` (the own part times
//! `K_m'(z)/(rho K_m(z))`, the neighbours' times `I_m'(z)/(rho I_m(z))`) and the
//! tangential one `u_t = (1/c) du/dpsi` has `(i m / c) U_m`. With
//! `nu = e^{i psi}` and `V = u_r + i u_t` the traction is
//! `T nu = gamma e^{i psi} [u^2/rho - rho V^2]`, so, by Parseval, exactly for
//! the truncated series (sums over `m >= 0`, `U_{-m} = conj U_m`):
//!
//! ```text
//! F_local = 4 pi gamma c [ (1/rho) sum U_m conj(U_{m+1}) - rho sum V_m conj(V'_{m+1}) ],
//!           V_m = R_m - (m/c) U_m,  V'_m = R_m + (m/c) U_m,
//! T_i     = -8 pi gamma rho c sum_{m>=1} m Im(R_m conj(U_m)),
//! E_i     = -2 pi gamma rho c [ U_0 R_0 + 2 sum_{m>=1} Re(U_m conj(R_m)) ],
//! ```
//!
//! and `F = e^{i theta_i} F_local` in the lab frame.
//!
//! Truncation: mode `n` of disk `j`'s field is bounded by `(c_j/|zeta|)^n`
//! (since `x^n K_n(x)` decreases), and on circle `i`,
//! `zeta = d_ij + c_i e^{i phi}`, `(c_j/zeta)^n` has Fourier coefficients
//! `binom(n+m-1, m) (c_j/d_ij)^n (c_i/d_ij)^m` in `phi`. With the solved
//! coefficients `w_jn`, neighbour `j` contributes nothing above the first
//! `L_ij` where every `|w_jn| (c_j/d_ij)^max(n,1) binom(n+m-1, m) (c_i/d_ij)^m`
//! is below `eps max|w| / (Nb (N/2 + 1))`, `eps` the series tolerance
//! (`1e-17` by default: round-off) (mode 0, logarithmic for large
//! `rho`, is bounded like mode 1: its content on circle `i` decays like
//! `(c_i/d_ij)^m / m`). The force balance of the tests (1e-12) checks this
//! rule.
//!
//! On the tree path ([`super::ScreenedLaplace::new_tree`]) only the near
//! disks ([`super::hierarchy::Hierarchy::near_disks`]) are translated so;
//! the far field arrives as the local expansion the hierarchy leaves on each
//! circle ([`super::hierarchy::Hierarchy::incoming`], modes `0..=p`, accurate
//! to the far-field tolerance), added to the `U_m` before the Parseval sums.

use alloc::vec::Vec;

use super::layer::bessel_i_ratios;
use super::solve::ScreenedLaplace;
use super::translation::{add_translated, log_derivative_i, log_derivative_k, translation_scratch};
use crate::buffer::{zeros, Footprint};
use crate::check::length;
use crate::numerics::geometry::fourier::{check_points, complex_mode};
use crate::parallel::for_each_chunk_pair;
use crate::Error;

/// The stress tensor `T` (symmetric) at a boundary point with value `u` and
/// gradient `(gx, gy)`.
pub fn stress_tensor(u: f64, gx: f64, gy: f64, gamma: f64, rho: f64) -> [[f64; 2]; 2] {
    let iso = u * u / rho + rho * (gx * gx + gy * gy);
    [
        [
            gamma * (iso - 2.0 * rho * gx * gx),
            -2.0 * gamma * rho * gx * gy,
        ],
        [
            -2.0 * gamma * rho * gx * gy,
            gamma * (iso - 2.0 * rho * gy * gy),
        ],
    ]
}

/// The most modes of a neighbour's field kept on a circle. A neighbour
/// needs modes up to where its bound terms fall below the threshold: about
/// 100 for equal radii at contact (series ratio 1/2) at `N = 16`; more for a
/// small disk beside a large one (ratio `c_i/(c_i + c_j)` near 1) or with
/// many significant modes; beyond the cap the force stage reports an error.
pub const MAX_FORCE_MODES: usize = 512;

/// Values per disk written by [`hydrophobic_forces`]: `fx, fy, torque,
/// energy` (the energies sum to `F_hyd`) and the number of translated modes.
pub const VALUES_PER_DISK: usize = 5;

/// Runs of disks the force stage works in, each with one share of the
/// scratch ([`ForceWorkspace`]): the force stage's parallelism is capped at
/// 64 runs (below `JANUS_MAX_THREADS`, 256). 64
/// shares take 1.3 MB at `N = 16`, 13 bytes a disk at 100 000 disks (a
/// share a disk took 20.9 KB a disk).
pub const FORCE_LANES: usize = 64;

/// Scratch of [`hydrophobic_forces`] for `Nb` disks of `N` nodes, allocated
/// once: `min(Nb, FORCE_LANES)` shares, each the incoming coefficients, the
/// `I_m` ratios and a translation's scratch.
#[derive(Debug, Clone)]
pub struct ForceWorkspace {
    nb: usize,
    n: usize,
    tol: f64,
    work: Vec<f64>,
}

/// Length of one share of the scratch: incoming coefficients (real
/// and imaginary parts, `L + 2` each), `I_m/I_{m-1}` (`L + 2`) and the
/// translation's scratch.
fn per_disk(n: usize) -> usize {
    let modes = MAX_FORCE_MODES + 2;
    3 * modes + translation_scratch(modes, n)
}

impl ForceWorkspace {
    /// Scratch for `nb` disks of `n` nodes, truncating the translated series
    /// at `tol` relative to the largest coefficient (module doc; `1e-17` is
    /// round-off), `0 < tol < 1`.
    pub fn new(n: usize, nb: usize, tol: f64) -> Result<Self, Error> {
        check_points(n)?;
        check_series_tol(tol)?;
        if nb == 0 {
            return Err(Error::NoParticles);
        }
        let work = zeros(per_disk(n).checked_mul(nb.min(FORCE_LANES)))?;
        Ok(ForceWorkspace { nb, n, tol, work })
    }

    /// The memory of [`ForceWorkspace::new`]: `min(Nb, FORCE_LANES)` shares
    /// of the scratch.
    pub fn footprint(n: usize, nb: usize) -> Option<Footprint> {
        Footprint::of::<f64>(per_disk(n).checked_mul(nb.min(FORCE_LANES))?)
    }
}

/// A series tolerance must lie in `(0, 1)`.
pub fn check_series_tol(tol: f64) -> Result<(), Error> {
    match tol > 0.0 && tol < 1.0 {
        true => Ok(()),
        false => Err(Error::InvalidParameter {
            what: "series tolerance must lie in (0, 1)",
        }),
    }
}

/// The threshold of the module doc for the solved coefficients, relative
/// tolerance `eps`.
fn threshold(solver: &ScreenedLaplace, eps: f64) -> f64 {
    let (nb, h) = (solver.disks(), solver.points() / 2);
    let scale = (0..nb)
        .flat_map(|j| solver.coefficients(j).iter())
        .fold(0.0, |a: f64, w| a.max(w.abs()));
    eps * scale / (nb * (h + 1)) as f64
}

/// `L_ij` of the module doc: the highest mode of disk `j`'s field kept on
/// circle `i`, capped at `cap + 1` (which the caller reports as an error).
fn pair_modes(solver: &ScreenedLaplace, i: usize, j: usize, threshold: f64, cap: usize) -> usize {
    let h = solver.points() / 2;
    let (si, sj) = (solver.source(i), solver.source(j));
    let d = libm::hypot(si.x - sj.x, si.y - sj.y);
    let (p, q) = (sj.radius / d, si.radius / d);
    let w = solver.coefficients(j);
    let mut modes = 0;
    let mut pk = p;
    // sum_m binom(k'+m-1, m) q^m = (1-q)^-k': no term exceeds wk (p/(1-q))^k'
    let (sp, mut spk) = (p / (1.0 - q), p / (1.0 - q));
    for k in 0..=h {
        // the amplitude of mode k, |a_k cos + b_k sin| <= 2 |W_k| (|W_0| for k = 0)
        let [re, im] = complex_mode(w, k);
        let wk = if k == 0 {
            re.abs()
        } else {
            2.0 * libm::hypot(re, im)
        };
        if k > 1 {
            pk *= p;
            spk *= sp;
        }
        if wk * spk < threshold {
            continue;
        }
        // t(m) = wk p^k' binom(k'+m-1, m) q^m, k' = max(k, 1), by
        // t(m) = t(m-1) (k'+m-1)/m q, until past its peak and below threshold.
        let kk = k.max(1) as f64;
        let mut t = wk * pk;
        let mut m = 0;
        while m <= cap {
            let ratio = (kk + m as f64) / (m + 1) as f64 * q;
            if t < threshold && ratio < 1.0 {
                break;
            }
            t *= ratio;
            m += 1;
        }
        modes = modes.max(m);
    }
    modes
}

/// The highest mode kept on every circle (module doc) at relative
/// tolerance `eps`, at least `N/2`, into `out` (one a disk): a trapezoid
/// rule with `2 (out[i] + N/2) + 2` points integrates the products of the
/// traction on circle `i` exactly. The modes the force stage keeps
/// ([`hydrophobic_forces`]): of every other disk on the direct path; on the
/// tree path of the near disks and of the far field's local expansion
/// (order `p`), `O(Nb)` in all. Errors: `out` not of length `Nb`.
pub fn bandwidths(solver: &ScreenedLaplace, eps: f64, out: &mut [usize]) -> Result<(), Error> {
    length(solver.disks(), out.len())?;
    let t = threshold(solver, eps);
    for (i, m) in out.iter_mut().enumerate() {
        *m = top_mode(solver, i, t);
    }
    Ok(())
}

/// The disks whose fields are translated onto circle `i`: every other
/// disk, or on the tree path the near ones (the far field comes as the
/// local expansion of [`super::hierarchy`], modes `0..=p`).
fn neighbours(solver: &ScreenedLaplace, i: usize) -> impl Iterator<Item = usize> + '_ {
    let (near, all) = match solver.hierarchy() {
        Some(h) => (Some(h.near_disks(i)), None),
        None => (None, Some(0..solver.disks())),
    };
    let every = near.into_iter().flatten().chain(all.into_iter().flatten());
    every.filter(move |&j| j != i)
}

/// The highest mode on circle `i` at threshold `t`: of its neighbours'
/// fields ([`pair_modes`], capped at `MAX_FORCE_MODES + 1`) and of the far
/// field, at least `N/2`.
fn top_mode(solver: &ScreenedLaplace, i: usize, t: f64) -> usize {
    let far = solver.hierarchy().map(|h| h.incoming(i));
    let n = solver.points();
    neighbours(solver, i)
        .map(|j| pair_modes(solver, i, j, t, MAX_FORCE_MODES))
        .fold(
            far.map_or(n / 2, |u| (u.len() / 2 - 1).max(n / 2)),
            usize::max,
        )
}

/// Hydrophobic force `(fx, fy)`, torque and energy share of every disk, into
/// `out` ([`VALUES_PER_DISK`] values a disk), by the Parseval sums of the
/// module doc. Returns the number of translated modes (pair by pair), the
/// count of screened-Laplace kernel evaluations of this stage.
///
/// Errors: `LengthMismatch` (workspace or `out` of other sizes),
/// `InvalidParameter` when the solver holds no solution or a neighbour needs
/// more than [`MAX_FORCE_MODES`].
pub fn hydrophobic_forces(
    solver: &ScreenedLaplace,
    gamma: f64,
    work: &mut ForceWorkspace,
    out: &mut [f64],
) -> Result<u64, Error> {
    let nb = solver.disks();
    let n = solver.points();
    length(VALUES_PER_DISK * nb, out.len())?;
    length(nb, work.nb)?;
    length(n, work.n)?;
    if !solver.is_solved() {
        return Err(Error::InvalidParameter {
            what: "the screened-Laplace workspace holds no solution",
        });
    }
    let t = threshold(solver, work.tol);
    if t == 0.0 {
        // no field at all (every coefficient zero): no force, torque or energy
        out.fill(0.0);
        return Ok(0);
    }
    // Disks in `lanes` consecutive runs, one scratch share each: a disk's
    // values do not depend on which share it used (each is written before
    // it is read), so results do not depend on the lanes or the threads.
    let share = per_disk(n);
    let per_lane = nb.div_ceil(work.work.len() / share);
    for_each_chunk_pair(
        out,
        VALUES_PER_DISK * per_lane,
        &mut work.work,
        share,
        |lane, run, w| {
            for (k, o) in run.chunks_mut(VALUES_PER_DISK).enumerate() {
                disk_forces(solver, lane * per_lane + k, t, gamma, w, o);
            }
        },
    );
    if out.chunks(VALUES_PER_DISK).any(|o| o[4].is_nan()) {
        return Err(Error::InvalidParameter {
            what: "particles too close for their radius ratio: a neighbour's field needs more than MAX_FORCE_MODES modes",
        });
    }
    Ok(out.chunks(VALUES_PER_DISK).map(|o| o[4] as u64).sum())
}

/// Disk `i`'s values of [`hydrophobic_forces`] into `o`, with threshold `t`
/// and one share `w` of the scratch; `o[4] = NaN` when a neighbour needs more
/// than [`MAX_FORCE_MODES`].
fn disk_forces(
    solver: &ScreenedLaplace,
    i: usize,
    t: f64,
    gamma: f64,
    w: &mut [f64],
    o: &mut [f64],
) {
    let rho = solver.rho();
    const LEN: usize = MAX_FORCE_MODES + 2;
    let (u_re, rest) = w.split_at_mut(LEN);
    let (u_im, rest) = rest.split_at_mut(LEN);
    let (ir, scratch) = rest.split_at_mut(LEN);
    let target = solver.source(i);
    o.fill(0.0);
    let far = solver.hierarchy().map(|h| h.incoming(i));
    let top = top_mode(solver, i, t);
    if top > MAX_FORCE_MODES {
        o[4] = f64::NAN;
        return;
    }
    u_re.fill(0.0);
    u_im.fill(0.0);
    if let Some(u) = far {
        for (m, c) in u.chunks(2).enumerate() {
            u_re[m] = c[0];
            u_im[m] = c[1];
        }
    }
    bessel_i_ratios(target.z, &mut ir[..top + 2]);
    for j in neighbours(solver, i) {
        let modes = pair_modes(solver, i, j, t, MAX_FORCE_MODES) + 1;
        add_translated(
            target,
            ir,
            solver.source(j),
            solver.k_ratios(j),
            solver.coefficients(j),
            rho,
            scratch,
            (&mut u_re[..modes], &mut u_im[..modes]),
        );
        o[4] += modes as f64;
    }
    // Modes 0..=top + 1 of the totals (U_{top+1} closes the force sum).
    let totals = Totals {
        own: solver.coefficients(i),
        own_ratios: solver.k_ratios(i),
        incoming: (&u_re[..top + 2], &u_im[..top + 2]),
        ir,
        z: target.z,
        rho,
    };
    let c = target.radius;
    let (mut f, mut torque, mut energy) = ([0.0; 2], 0.0, 0.0);
    let mut prev = totals.at(0);
    for m in 0..=top {
        let next = totals.at(m + 1);
        let ([ur, ui], [rr, ri]) = prev;
        let mf = m as f64;
        // U_m conj(U_{m+1}) / rho - rho V_m conj(V'_{m+1})
        let (vr, vi) = (rr - mf / c * ur, ri - mf / c * ui);
        let m1 = mf + 1.0;
        let (wr, wi) = (
            next.1[0] + m1 / c * next.0[0],
            next.1[1] + m1 / c * next.0[1],
        );
        let (u1r, u1i) = (next.0[0], next.0[1]);
        f[0] += (ur * u1r + ui * u1i) / rho - rho * (vr * wr + vi * wi);
        f[1] += (ui * u1r - ur * u1i) / rho - rho * (vi * wr - vr * wi);
        torque += mf * (ri * ur - rr * ui);
        energy += if m == 0 {
            ur * rr
        } else {
            2.0 * (ur * rr + ui * ri)
        };
        prev = next;
    }
    let pi = core::f64::consts::PI;
    let fl = [4.0 * pi * gamma * c * f[0], 4.0 * pi * gamma * c * f[1]];
    o[0] = target.cos_theta * fl[0] - target.sin_theta * fl[1];
    o[1] = target.sin_theta * fl[0] + target.cos_theta * fl[1];
    o[2] = -8.0 * pi * gamma * rho * c * torque;
    o[3] = -2.0 * pi * gamma * rho * c * energy;
}

/// The total coefficients `U_m` and `R_m` on one circle (module doc).
struct Totals<'a> {
    own: &'a [f64],
    own_ratios: &'a [f64],
    incoming: (&'a [f64], &'a [f64]),
    ir: &'a [f64],
    z: f64,
    rho: f64,
}

impl Totals<'_> {
    /// `([Re U_m, Im U_m], [Re R_m, Im R_m])`.
    fn at(&self, m: usize) -> ([f64; 2], [f64; 2]) {
        let h = self.own.len() / 2;
        let own = complex_mode(self.own, m);
        let inc = [self.incoming.0[m], self.incoming.1[m]];
        let ko = if m <= h {
            log_derivative_k(m, self.z, self.own_ratios) / self.rho
        } else {
            0.0
        };
        let ki = log_derivative_i(m, self.z, self.ir) / self.rho;
        (
            [own[0] + inc[0], own[1] + inc[1]],
            [own[0] * ko + inc[0] * ki, own[1] * ko + inc[1] * ki],
        )
    }
}
