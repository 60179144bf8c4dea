//! The exterior Fourier–Bessel basis of one disk.
//!
//! Outside disk `j` (centre `a_j`, radius `c_j`, director `theta_j`) every decaying
//! solution of `-rho^2 Lap u + u = 0` is
//!
//! ```text
//! u(x) = sum_n w_n K_n(r/rho) / K_n(z) e^{i n psi},   z = c_j / rho,
//! ```
//!
//! with `r = |x - a_j|` and `psi` the polar angle of `x - a_j` measured from the
//! director. On the circle `r = c_j` the basis function is `e^{i n psi}` itself,
//! so the coefficients `w_n` are the Fourier coefficients of the trace. This is
//! the form both layer potentials take on a circle (see [`super::layer`]).
//!
//! The radial factors are computed as products of ratios, never as `K_n`
//! themselves (which overflow for large `n` and small argument): with
//! `q_n(x) = K_n(x)/K_{n-1}(x)`, `q_1 = K_1/K_0` and the stable upward recurrence
//! `q_n = 2(n-1)/x + 1/q_{n-1}` (from `K_n = K_{n-2} + 2(n-1)/x K_{n-1}`),
//!
//! ```text
//! K_n(x)/K_n(z) = e^{-(x-z)} [K0e(x)/K0e(z)] prod_{k=1}^n q_k(x)/q_k(z),
//! K_n'(x)       = -(K_{n-1}(x) + K_{n+1}(x))/2,  K_0' = -K_1,
//! ```
//!
//! every factor positive and at most 1 for `x >= z`.

use crate::numerics::special::{k0e, k0e_k1e};

/// A source disk with what its basis needs: centre, director, radius and
/// `z = c / rho` with `K0e(z)`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SourceDisk {
    pub x: f64,
    pub y: f64,
    pub cos_theta: f64,
    pub sin_theta: f64,
    pub radius: f64,
    pub z: f64,
    pub k0e_z: f64,
}

impl SourceDisk {
    /// The disk at `(x, y)` with director `theta` and radius `radius`, for
    /// screening length `rho`.
    pub fn new(x: f64, y: f64, theta: f64, radius: f64, rho: f64) -> Self {
        let (sin_theta, cos_theta) = libm::sincos(theta);
        let z = radius / rho;
        SourceDisk {
            x,
            y,
            cos_theta,
            sin_theta,
            radius,
            z,
            k0e_z: k0e(z),
        }
    }
}

/// Fills `q[n-1] = q_n(x) = K_n(x)/K_{n-1}(x)` for `n = 1..=q.len()`, and
/// returns `K0e(x)`, which the recurrence starts from.
pub fn bessel_k_ratios(x: f64, q: &mut [f64]) -> f64 {
    let (k0, k1) = k0e_k1e(x);
    let mut prev = k1 / k0;
    for (k, qk) in q.iter_mut().enumerate() {
        if k > 0 {
            prev = 2.0 * k as f64 / x + 1.0 / prev;
        }
        *qk = prev;
    }
    k0
}

/// Value and Cartesian gradient of a field at a point.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FieldValue {
    pub u: f64,
    pub gx: f64,
    pub gy: f64,
}

impl core::iter::Sum for FieldValue {
    /// The superposition of fields, added in order.
    fn sum<I: Iterator<Item = FieldValue>>(iter: I) -> Self {
        iter.fold(FieldValue::default(), |a, f| FieldValue {
            u: a.u + f.u,
            gx: a.gx + f.gx,
            gy: a.gy + f.gy,
        })
    }
}

/// Visits every basis function of one disk at `(px, py)`, `r >= c`: calls
/// `visit(index, value, d_dx, d_dpsi)` for each real-layout index (`cos` and
/// `sin` of each mode, `N` in all), with `x = r/rho`; the derivatives are
/// computed only if `GRAD`. Returns `(r, e^{i psi})` as `(r, cos psi, sin psi)`.
/// `n` is the number of basis functions `N`; `qz` holds `q_m(z)`,
/// `m = 1..=N/2 + 1`.
#[inline(always)]
fn visit_modes<const GRAD: bool>(
    n: usize,
    disk: &SourceDisk,
    qz: &[f64],
    rho: f64,
    px: f64,
    py: f64,
    mut visit: impl FnMut(usize, f64, f64, f64),
) -> (f64, f64, f64) {
    let h = n / 2;
    let (dx, dy) = (px - disk.x, py - disk.y);
    let r = libm::hypot(dx, dy);
    let x = r / rho;
    // Angle from the director: e^{i psi} = (dx + i dy) e^{-i theta} / r.
    let c1 = (dx * disk.cos_theta + dy * disk.sin_theta) / r;
    let s1 = (dy * disk.cos_theta - dx * disk.sin_theta) / r;

    let inv_x = 1.0 / x;
    let (k0e_x, k1e_x) = k0e_k1e(x);
    let mut ratio = libm::exp(disk.z - x) * k0e_x / disk.k0e_z;
    let mut q = k1e_x / k0e_x; // q_1(x)
    let (mut c, mut s) = (1.0, 0.0);
    // Mode 0: d/dx K_0(x)/K_0(z) = -ratio q_1.
    visit(0, ratio, -ratio * q, 0.0);
    for m in 1..=h {
        // Here q = q_m(x); ratio_m = ratio_{m-1} q_m(x) / q_m(z).
        ratio *= q / qz[m - 1];
        let inv_q = 1.0 / q;
        let q_next = 2.0 * m as f64 * inv_x + inv_q; // q_{m+1}(x)
        (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
        let dratio = if GRAD {
            -0.5 * ratio * (inv_q + q_next)
        } else {
            0.0
        };
        let mf = m as f64;
        if m < h {
            visit(2 * m - 1, ratio * c, dratio * c, -mf * ratio * s);
            visit(2 * m, ratio * s, dratio * s, mf * ratio * c);
        } else {
            visit(n - 1, ratio * c, dratio * c, -mf * ratio * s);
        }
        q = q_next;
    }
    (r, c1, s1)
}

/// The `N` basis functions of one disk at `(px, py)`, `r >= c`, in the real
/// layout: `out[2m-1] = K_m(r/rho)/K_m(z) cos m psi`, and so on.
pub fn basis_values(disk: &SourceDisk, qz: &[f64], rho: f64, px: f64, py: f64, out: &mut [f64]) {
    visit_modes::<false>(out.len(), disk, qz, rho, px, py, |i, v, _, _| out[i] = v);
}

/// The field `u(x) = sum_n w_n K_n(r/rho)/K_n(z) e^{i n psi}` of one disk at
/// `(px, py)`, `r >= c`, and (if `GRAD`) its gradient.
///
/// `coeffs`: the real Fourier layout of [`crate::numerics::geometry::fourier`] (length
/// `N`); `qz`: `q_n(z)` for `n = 1..=N/2 + 1` from [`bessel_k_ratios`].
pub fn field<const GRAD: bool>(
    coeffs: &[f64],
    disk: &SourceDisk,
    qz: &[f64],
    rho: f64,
    px: f64,
    py: f64,
) -> FieldValue {
    let (mut u, mut ur, mut upsi) = (0.0, 0.0, 0.0);
    let (r, c1, s1) = visit_modes::<GRAD>(coeffs.len(), disk, qz, rho, px, py, |i, v, dv, dpsi| {
        u += coeffs[i] * v;
        if GRAD {
            ur += coeffs[i] * dv;
            upsi += coeffs[i] * dpsi;
        }
    });
    if !GRAD {
        return FieldValue {
            u,
            ..FieldValue::default()
        };
    }
    // du/dr = ur / rho, (1/r) du/dpsi = upsi / r; e_r and e_psi in the lab
    // frame, e_r = e^{i theta} e^{i psi}.
    let er_x = disk.cos_theta * c1 - disk.sin_theta * s1;
    let er_y = disk.sin_theta * c1 + disk.cos_theta * s1;
    let dudr = ur / rho;
    let dudt = upsi / r;
    FieldValue {
        u,
        gx: dudr * er_x - dudt * er_y,
        gy: dudr * er_y + dudt * er_x,
    }
}
