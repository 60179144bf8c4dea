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
//! The integrands hold every disk's field. Mode `n` of disk `j`'s field,
//! `(c_j/zeta)^n` to leading order with `zeta = d_ij + c_i e^{i phi}` on circle `i`,
//! has Fourier coefficients `binom(n+m-1, m) (c_j/d_ij)^n (c_i/d_ij)^m` in `phi`:
//! with `q = max_j c_i/d_ij` and `m*` the first `m` past the peak where
//! `binom(N/2+m-1, m) q^m < 1e-17`, the integrand (a product of two such fields)
//! has no content above `2 m*`, and the trapezoid rule with
//! `M_i = max(2N, 2 m*)` points is exact to round-off.

use super::solve::ScreenedLaplace;
use crate::parallel::for_each_chunk;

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

/// Number of trapezoid points for circle `i` (see the module doc).
pub fn quadrature_points(solver: &ScreenedLaplace, i: usize) -> usize {
    const LN_EPS: f64 = -39.143_946_580_898_78; // ln(1e-17)
    const MAX_POINTS: usize = 1 << 14;
    let si = solver.source(i);
    let q = (0..solver.disks())
        .filter(|&j| j != i)
        .map(|j| {
            let sj = solver.source(j);
            si.radius / libm::hypot(si.x - sj.x, si.y - sj.y)
        })
        .fold(0.0, f64::max);
    let h = solver.points() / 2;
    let mut m_star = 0;
    if q > 0.0 {
        let ln_q = libm::log(q);
        let mut ln_term = 0.0;
        let mut m = 0;
        while m < MAX_POINTS / 2 {
            m += 1;
            let step = libm::log((h + m - 1) as f64 / m as f64) + ln_q;
            ln_term += step;
            if step < 0.0 && ln_term < LN_EPS {
                break;
            }
        }
        m_star = m;
    }
    (2 * m_star).clamp(2 * solver.points(), MAX_POINTS)
}

/// Hydrophobic force `(fx, fy)`, torque and energy share of every disk.
/// `out` has 4 values a disk: `fx, fy, torque, energy` (sum of the last is
/// `F_hyd`). Returns the number of screened-Laplace kernel evaluations.
pub fn hydrophobic_forces(solver: &ScreenedLaplace, gamma: f64, out: &mut [f64]) -> u64 {
    let rho = solver.rho();
    for_each_chunk(out, 4, |i, o| {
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
        o.copy_from_slice(&[fx, fy, t, e]);
    });
    let nb = solver.disks() as u64;
    (0..solver.disks())
        .map(|i| quadrature_points(solver, i) as u64 * nb)
        .sum()
}
