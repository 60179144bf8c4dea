//! Graf's addition theorem: the field of one disk as a regular expansion
//! about another disk's centre.
//!
//! With `D = a_i - a_j` (length `d`, lab angle `beta`), `a = d/rho`, and a
//! point `x = a_i + r e^{i phi}` with `r < d`,
//!
//! ```text
//! K_n(|x - a_j|/rho) e^{i n phi_j} = sum_m (-1)^m K_{n-m}(a) e^{i (n-m) beta} I_m(r/rho) e^{i m phi},
//! ```
//!
//! `phi_j` the lab angle of `x - a_j` (`K_{-k} = K_k`, `I_{-m} = I_m`). Disk
//! `j`'s field `sum_n W_n K_n(r_j/rho)/K_n(z_j) e^{i n psi_j}` (basis of
//! [`super::basis`], `psi_j = phi_j - theta_j`) is therefore, on the circle
//! `r = c_i` of disk `i` at angle `psi = phi - theta_i`,
//! `sum_m U_m e^{i m psi}` with
//!
//! ```text
//! U_m = (-1)^m e^{i m (theta_i - beta)} I_m(z_i) sum_n W_n e^{i n (beta - theta_j)} K_{n-m}(a) / K_n(z_j),
//! ```
//!
//! and its radial derivative there has coefficients `U_m I_m'(z_i) / (rho I_m(z_i))`.
//!
//! Nothing is formed that could overflow: with the scaled functions
//! (`K_k = Ke_k e^{-x}`, `I_m = Ie_m e^{x}`) the exponentials combine into
//! `e^{z_i + z_j - a} <= 1` (the disks do not overlap);
//! `nu_m = Ie_m(z_i) Ke_m(a)` decays like `(c_i/d)^m` and is built from ratios,
//! `nu_m = nu_{m-1} (I_m/I_{m-1})(z_i) (K_m/K_{m-1})(a)`; and the remaining factor
//! of each term, `K_{|n-m|}(a) / (K_m(a) Ke_n(z_j))`, is built by walking `n`
//! away from 0, one ratio of `K(a)` against one ratio of `K(z_j)` at a step, so
//! every intermediate stays of the size of the term itself.

use super::basis::{bessel_k_ratios, SourceDisk};
use crate::numerics::geometry::fourier::complex_mode;
use crate::numerics::special::i0e;

/// Scratch values [`add_translated`] needs for `modes` target modes and `N`
/// source basis functions.
pub fn translation_scratch(modes: usize, n: usize) -> usize {
    2 * (modes + n / 2 + 1) + 3 * (n / 2 + 1)
}

/// Adds to `u = (Re U_m, Im U_m)`, `m = 0..` their length, the coefficients on
/// target circle `i` of source disk `j`'s field with real-layout coefficients
/// `w` (module doc). `ir[m-1] = I_m(z_i)/I_{m-1}(z_i)` and
/// `qz[n-1] = K_n(z_j)/K_{n-1}(z_j)` for `n = 1..=N/2 + 1`. `scratch` has at
/// least [`translation_scratch`] values. Only `m >= 0` is stored: the field is
/// real, `U_{-m} = conj(U_m)`.
#[allow(clippy::too_many_arguments)]
pub fn add_translated(
    target: &SourceDisk,
    ir: &[f64],
    source: &SourceDisk,
    qz: &[f64],
    w: &[f64],
    rho: f64,
    scratch: &mut [f64],
    u: (&mut [f64], &mut [f64]),
) {
    let n = w.len();
    let h = n / 2;
    let (u_re, u_im) = u;
    let modes = u_re.len();
    let (dx, dy) = (target.x - source.x, target.y - source.y);
    let d = libm::hypot(dx, dy);
    let a = d / rho;
    let (cb, sb) = (dx / d, dy / d);
    let (qa, rest) = scratch.split_at_mut(modes + h + 1);
    let (inv_qa, rest) = rest.split_at_mut(modes + h + 1);
    let (wt, rest) = rest.split_at_mut(2 * (h + 1));
    let inv_qz = &mut rest[..h + 1];
    // qa[k-1] = q_k(a) = K_k(a)/K_{k-1}(a)
    let k0e_a = bessel_k_ratios(a, qa);
    for (v, q) in inv_qa.iter_mut().zip(qa.iter()) {
        *v = 1.0 / q;
    }
    for (v, q) in inv_qz.iter_mut().zip(qz) {
        *v = 1.0 / q;
    }
    // Wt_n = W_n e^{i n (beta - theta_j)}, n = 0..=h, with W_0 = w_0,
    // W_n = (a_n - i b_n)/2, W_h = a_h/2 (real layout of `Fourier`).
    let rot = [
        cb * source.cos_theta + sb * source.sin_theta,
        sb * source.cos_theta - cb * source.sin_theta,
    ];
    let mut p = [1.0, 0.0];
    for s in 0..=h {
        let ws = complex_mode(w, s);
        wt[2 * s] = ws[0] * p[0] - ws[1] * p[1];
        wt[2 * s + 1] = ws[0] * p[1] + ws[1] * p[0];
        p = [p[0] * rot[0] - p[1] * rot[1], p[0] * rot[1] + p[1] * rot[0]];
    }
    // e^{i (theta_i - beta)}, with the sign (-1)^m folded in as a rotation by pi.
    let step = [
        -(target.cos_theta * cb + target.sin_theta * sb),
        -(target.sin_theta * cb - target.cos_theta * sb),
    ];
    let scale = libm::exp(target.z + source.z - a) / source.k0e_z;
    let mut nu = i0e(target.z) * k0e_a * scale;
    let mut phase = [1.0, 0.0];
    for (m, (ur, ui)) in u_re.iter_mut().zip(u_im.iter_mut()).enumerate() {
        if m > 0 {
            nu *= ir[m - 1] * qa[m - 1];
            phase = [
                phase[0] * step[0] - phase[1] * step[1],
                phase[0] * step[1] + phase[1] * step[0],
            ];
        }
        // g_plus: K_{|m-s|}(a)/(K_m(a) Ke_s(z_j)) k0e(z_j); g_minus: K_{m+s}(a)/(...).
        let (mut gp, mut gm) = (1.0, 1.0);
        let (mut sr, mut si) = (wt[0], wt[1]);
        for s in 1..=h {
            gp *= inv_qz[s - 1] * if s <= m { inv_qa[m - s] } else { qa[s - m - 1] };
            gm *= qa[m + s - 1] * inv_qz[s - 1];
            let (wr, wi) = (wt[2 * s], wt[2 * s + 1]);
            // Wt_s gp + conj(Wt_s) gm
            sr += wr * (gp + gm);
            si += wi * (gp - gm);
        }
        *ur += nu * (phase[0] * sr - phase[1] * si);
        *ui += nu * (phase[0] * si + phase[1] * sr);
    }
}

/// `I_m'(z)/I_m(z)` from `ir[m-1] = I_m(z)/I_{m-1}(z)`: `I_1/I_0` for
/// `m = 0`, `I_{m-1}/I_m - m/z` above.
pub fn log_derivative_i(m: usize, z: f64, ir: &[f64]) -> f64 {
    match m {
        0 => ir[0],
        _ => 1.0 / ir[m - 1] - m as f64 / z,
    }
}

/// `K_m'(z)/K_m(z)` from `qz[m-1] = K_m(z)/K_{m-1}(z)`: `-K_1/K_0` for `m = 0`,
/// `-K_{m-1}/K_m - m/z` above.
pub fn log_derivative_k(m: usize, z: f64, qz: &[f64]) -> f64 {
    match m {
        0 => -qz[0],
        _ => -1.0 / qz[m - 1] - m as f64 / z,
    }
}

#[cfg(test)]
mod tests {
    use super::super::basis::field;
    use super::super::layer::bessel_i_ratios;
    use super::*;
    use alloc::vec;

    /// The translated coefficients reproduce the directly evaluated field of
    /// the source and its radial derivative on the target circle.
    #[test]
    fn translated_field_equals_the_direct_field_on_the_target_circle() {
        let n = 16;
        let h1 = n / 2 + 1;
        let w: vec::Vec<f64> = (0..n).map(|k| libm::sin(0.7 + 1.3 * k as f64)).collect();
        for (rho, ci, cj, gap) in [
            (5.0, 1.25, 1.25, 0.3),
            (5.0, 1.25, 0.8, 4.0),
            (125.0, 1.25, 1.25, 0.05),
            (0.4, 1.0, 1.5, 0.2),
        ] {
            let d = ci + cj + gap;
            let (ax, ay) = (d * libm::cos(0.6), d * libm::sin(0.6));
            let target = SourceDisk::new(ax, ay, -2.1, ci, rho);
            let source = SourceDisk::new(0.0, 0.0, 0.9, cj, rho);
            let mut qz = vec![0.0; h1];
            bessel_k_ratios(source.z, &mut qz);
            let modes = 160;
            let mut ir = vec![0.0; modes];
            bessel_i_ratios(target.z, &mut ir);
            let mut scratch = vec![0.0; translation_scratch(modes, n)];
            let (mut u_re, mut u_im) = (vec![0.0; modes], vec![0.0; modes]);
            let u = (&mut u_re[..], &mut u_im[..]);
            add_translated(&target, &ir, &source, &qz, &w, rho, &mut scratch, u);
            for psi in [0.0, 1.0, 2.5, 3.9, 5.5] {
                let (e, er) = (0..modes).fold((0.0, 0.0), |(e, er), m| {
                    let (s, c) = libm::sincos(m as f64 * psi);
                    let f = if m == 0 { 1.0 } else { 2.0 };
                    let re = f * (u_re[m] * c - u_im[m] * s);
                    (e + re, er + re * log_derivative_i(m, target.z, &ir) / rho)
                });
                let phi = psi - 2.1;
                let (nx, ny) = (libm::cos(phi), libm::sin(phi));
                let f = field::<true>(&w, &source, &qz, rho, ax + ci * nx, ay + ci * ny);
                let scale = w.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
                assert!(
                    (e - f.u).abs() < 1e-13 * scale,
                    "{rho} {gap}: {e} vs {}",
                    f.u
                );
                let dr = f.gx * nx + f.gy * ny;
                assert!(
                    (er - dr).abs() < 1e-12 * scale * (1.0 + 1.0 / rho),
                    "{rho} {gap}: {er} vs {dr}"
                );
            }
        }
    }

    #[test]
    fn log_derivatives_match_the_recurrences() {
        let z = 0.37;
        let mut ir = [0.0; 4];
        bessel_i_ratios(z, &mut ir);
        let mut q = [0.0; 4];
        bessel_k_ratios(z, &mut q);
        let (i0, i1) = (
            crate::numerics::special::i0(z),
            crate::numerics::special::i1(z),
        );
        let (k0, k1) = (
            crate::numerics::special::k0(z),
            crate::numerics::special::k1(z),
        );
        assert!((log_derivative_i(0, z, &ir) - i1 / i0).abs() < 1e-15);
        assert!((log_derivative_i(1, z, &ir) - (i0 - i1 / z) / i1).abs() < 1e-14);
        assert!((log_derivative_k(0, z, &q) + k1 / k0).abs() < 1e-15);
        assert!((log_derivative_k(1, z, &q) - (-k0 - k1 / z) / k1).abs() < 1e-14);
    }
}
