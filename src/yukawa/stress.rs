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
//! and the forces sum to zero up to the quadrature of these circle integrals.
//! The integrands hold every disk's field. Mode `n` of disk `j`'s field is
//! bounded by `(c_j/|zeta|)^n` (since `x^n K_n(x)` decreases), and on circle `i`,
//! `zeta = d_ij + c_i e^{i phi}`, `(c_j/zeta)^n` has Fourier coefficients
//! `binom(n+m-1, m) (c_j/d_ij)^n (c_i/d_ij)^m` in `phi`. With the solved
//! coefficients `w_jn`, the neighbours' field on circle `i` thus has no content
//! above the first `m1` where `sum_j sum_n |w_jn| (c_j/d_ij)^max(n,1)
//! binom(n+m-1, m) (c_i/d_ij)^m < 1e-17 max|w|` (mode 0, logarithmic for large
//! `rho`, is bounded like mode 1: its content on circle `i` decays like
//! `(c_i/d_ij)^m / m`). The integrands are products of that field with itself
//! and with the circle's own (band-limited to `N/2`); the neighbours' content
//! decays geometrically, so a product's content at mode `M` is of the order of
//! that at `M` itself, and the trapezoid rule with `M_i = max(N + 2, m1 + N/2)`
//! points (even) is exact to round-off. The force balance of the tests (1e-12)
//! checks this rule.

use super::solve::ScreenedLaplace;
use crate::check::length;
use crate::parallel::for_each_chunk;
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

/// Number of trapezoid points for circle `i` (see the module doc). Each term
/// `t_jn(m)` is driven below `1e-17 max|w| / (Nb (N/2 + 1))`, so their sum is
/// below `1e-17 max|w|`.
pub fn quadrature_points(solver: &ScreenedLaplace, i: usize) -> usize {
    const EPS: f64 = 1e-17;
    const MAX_POINTS: usize = 1 << 14;
    let n = solver.points();
    let h = n / 2;
    let nb = solver.disks();
    let si = solver.source(i);
    let scale = (0..nb)
        .flat_map(|j| solver.coefficients(j).iter())
        .fold(0.0, |a: f64, w| a.max(w.abs()));
    let threshold = EPS * scale / (nb * (h + 1)) as f64;
    let mut m1 = 0;
    for j in (0..nb).filter(|&j| j != i) {
        let sj = solver.source(j);
        let d = libm::hypot(si.x - sj.x, si.y - sj.y);
        let (p, q) = (sj.radius / d, si.radius / d);
        let w = solver.coefficients(j);
        let mut pk = p;
        for k in 0..=h {
            let wk = match k {
                0 => w[0].abs(),
                _ if k == h => w[n - 1].abs(),
                _ => w[2 * k - 1].abs() + w[2 * k].abs(),
            };
            if k > 1 {
                pk *= p;
            }
            // t(m) = wk p^k' binom(k'+m-1, m) q^m, k' = max(k, 1), by
            // t(m) = t(m-1) (k'+m-1)/m q, until past its peak and below threshold.
            let kk = k.max(1) as f64;
            let mut t = wk * pk;
            let mut m = 0;
            while m < MAX_POINTS {
                let ratio = (kk + m as f64) / (m + 1) as f64 * q;
                if t < threshold && ratio < 1.0 {
                    break;
                }
                t *= ratio;
                m += 1;
            }
            m1 = m1.max(m);
        }
    }
    let mut points = (m1 + h).max(n + 2).min(MAX_POINTS);
    points += points % 2;
    points
}

/// Values per disk written by [`hydrophobic_forces`]: `fx, fy, torque,
/// energy` (the energies sum to `F_hyd`) and the number of quadrature points.
pub const VALUES_PER_DISK: usize = 5;

/// Hydrophobic force `(fx, fy)`, torque and energy share of every disk, into
/// `out` ([`VALUES_PER_DISK`] values a disk). Returns the number of
/// screened-Laplace kernel evaluations.
pub fn hydrophobic_forces(
    solver: &ScreenedLaplace,
    gamma: f64,
    out: &mut [f64],
) -> Result<u64, Error> {
    length(VALUES_PER_DISK * solver.disks(), out.len())?;
    let rho = solver.rho();
    for_each_chunk(out, VALUES_PER_DISK, |i, o| {
        let m = quadrature_points(solver, i);
        let c = solver.source(i).radius;
        let ds = 2.0 * core::f64::consts::PI * c / m as f64;
        let (mut fx, mut fy, mut t, mut e) = (0.0, 0.0, 0.0, 0.0);
        for k in 0..m {
            let psi = 2.0 * core::f64::consts::PI * k as f64 / m as f64;
            let (f, _, [nx, ny]) = solver.boundary_field(i, psi);
            let s = stress_tensor(f.u, f.gx, f.gy, gamma, rho);
            let tx = s[0][0] * nx + s[0][1] * ny;
            let ty = s[1][0] * nx + s[1][1] * ny;
            fx += tx * ds;
            fy += ty * ds;
            // (x - a)^perp = c (-ny, nx)
            t += c * (-ny * tx + nx * ty) * ds;
            e -= gamma * rho * f.u * (f.gx * nx + f.gy * ny) * ds;
        }
        o.copy_from_slice(&[fx, fy, t, e, m as f64]);
    });
    let nb = solver.disks() as u64;
    Ok(out.chunks(VALUES_PER_DISK).map(|o| o[4] as u64 * nb).sum())
}
