//! The exterior Stokes field of one disk whose trace on its circle is a given
//! trigonometric polynomial, in closed form (Goursat representation).
//!
//! Complex notation, in the disk's own frame: `zeta = c z` relative to the
//! centre, `U = u + i v`. Every 2D Stokes velocity is
//! `U = phi(zeta) - zeta conj(phi'(zeta)) - conj(chi(zeta))` with `phi`, `chi`
//! analytic outside the disk (pressure `p = -4 mu Re phi'`). With `w = 1/z`
//! (`|w| <= 1` outside the disk):
//!
//! - `phi = A w^n`, `n >= 1`, gives `U = A w^n + n conj(A) conj(w)^{n+1} / w`;
//! - `chi = B w^n`, `n >= 1`, gives `U = -conj(B) conj(w)^n`.
//!
//! On the circle `w = e^{-i psi}`. A trace `Y(psi) = sum_m Y_m e^{i m psi}`
//! (modes `-N/2+1 ..= N/2`, FFT order as in [`crate::numerics::geometry::fourier`]) is the
//! trace of exactly one field decaying at infinity that carries neither force
//! nor torque, once its rigid modes are set aside:
//!
//! - `m = -n <= -1`: `Y_m w^n + n conj(Y_m) conj(w)^{n+1} (1 - |w|^2) / w`
//!   (`phi = Y_m w^n` plus `chi = n Y_m w^{n+2}`, which cancels the trace of the
//!   `phi` field in mode `n + 2`);
//! - `m = n >= 2`: `Y_m conj(w)^n` (a `chi` field);
//! - `m = 1`: only `Re(Y_1) conj(w)`, a 2D source (force- and torque-free,
//!   nonzero flux); `i Im(Y_1) conj(w)` is the rotlet, which carries torque;
//! - `m = 0`: the constant, which no decaying field has (the Stokes paradox).
//!
//! The rigid motion `v + omega (x - a)^perp` of the disk has trace
//! `v + i omega c e^{i psi}`: modes 0 and `i Im` of mode 1. So a trace `Y`
//! encodes a free field (the sum above) and a rigid motion
//! `v = -Y_0`, `omega = -Im(Y_1) / c` (the rigid motion enters `Y` with a minus
//! sign: `Y = M - v - omega (x - a)^perp` on the circle).
//!
//! The sums are evaluated by Horner's rule in `w` and `conj(w)`, from a table
//! of the trace's coefficients prepared once: every power has modulus at most
//! 1, nothing overflows for any `N`.

use super::complex::Complex;

/// Length of the Horner table of a trace of `n` modes: `3 (n/2 - 1) + 1`.
pub fn horner_len(n: usize) -> usize {
    3 * (n / 2) - 2
}

/// The Horner table of the force- and torque-free field with trace `Y`
/// (modes `re + i im`, FFT order): `Y_h`, then for `k = h-1` down to `1` the
/// triple `Y_{-k}`, `k conj(Y_{-k})`, and `Y_k` (`Re Y_1` for `k = 1`): the
/// coefficients of `P(w) = sum_{k=1}^{h-1} Y_{-k} w^k`,
/// `Q(wb) = sum_{k=1}^{h-1} k conj(Y_{-k}) wb^k` and
/// `R(wb) = Re Y_1 wb + sum_{k=2}^h Y_k wb^k` in the order Horner's rule uses
/// them. `out` has length [`horner_len`].
pub fn horner_table(re: &[f64], im: &[f64], out: &mut [Complex]) {
    let n = re.len();
    let h = n / 2;
    let mode = |m: usize| Complex::new(re[m], im[m]);
    out[0] = mode(h);
    for (t, k) in out[1..].chunks_exact_mut(3).zip((1..h).rev()) {
        t[0] = mode(n - k);
        t[1] = mode(n - k).conj().scale(k as f64);
        t[2] = if k == 1 {
            Complex::new(re[1], 0.0)
        } else {
            mode(k)
        };
    }
}

/// The force- and torque-free field with Horner table `table`
/// ([`horner_table`]) at `L` points `z = zeta / c`, `|z| >= 1`, in the disk's
/// frame. The `L` Horner recurrences are independent and interleave; each
/// point's value does not depend on `L`.
pub fn exterior_velocities<const L: usize>(table: &[Complex], z: [Complex; L]) -> [Complex; L] {
    let w = z.map(Complex::recip);
    // the recurrences on separate real and imaginary arrays, so the `L`
    // points vectorise; the operations are those of `Complex` arithmetic
    let (wr, wi) = (w.map(|w| w.re), w.map(|w| w.im));
    let (mut pr, mut pi, mut qr, mut qi) = ([0.0; L], [0.0; L], [0.0; L], [0.0; L]);
    let (mut rr, mut ri) = ([table[0].re; L], [table[0].im; L]);
    for t in table[1..].chunks_exact(3) {
        for l in 0..L {
            // p w + t0, q conj(w) + t1, r conj(w) + t2
            (pr[l], pi[l]) = (
                (pr[l] * wr[l] - pi[l] * wi[l]) + t[0].re,
                (pr[l] * wi[l] + pi[l] * wr[l]) + t[0].im,
            );
            (qr[l], qi[l]) = (
                (qr[l] * wr[l] - qi[l] * -wi[l]) + t[1].re,
                (qr[l] * -wi[l] + qi[l] * wr[l]) + t[1].im,
            );
            (rr[l], ri[l]) = (
                (rr[l] * wr[l] - ri[l] * -wi[l]) + t[2].re,
                (rr[l] * -wi[l] + ri[l] * wr[l]) + t[2].im,
            );
        }
    }
    core::array::from_fn(|l| {
        let (p, q, r) = (
            Complex::new(pr[l], pi[l]),
            Complex::new(qr[l], qi[l]),
            Complex::new(rr[l], ri[l]),
        );
        let (w, wb) = (w[l], w[l].conj());
        // conj(w) / w = z / conj(z), a unit phase
        let phase = z[l] * z[l].scale(1.0 / z[l].norm_sqr());
        p * w + phase * q * wb.scale(1.0 - w.norm_sqr()) + r * wb
    })
}

/// [`exterior_velocities`] at one point.
pub fn exterior_velocity(table: &[Complex], z: Complex) -> Complex {
    exterior_velocities(table, [z])[0]
}

/// The rigid motion encoded in a trace: `(v, omega)` with `v = -Y_0` (disk's
/// frame) and `omega = -Im(Y_1) / c`.
pub fn rigid_motion(re: &[f64], im: &[f64], radius: f64) -> (Complex, f64) {
    (Complex::new(-re[0], -im[0]), -im[1] / radius)
}

#[cfg(test)]
mod tests {
    use super::super::singularity::{rotlet, stokeslet};
    use super::*;
    use alloc::vec::Vec;
    use core::f64::consts::PI;

    const C: f64 = 1.25;
    const MU: f64 = 0.8;

    /// Velocity field, pressure field.
    type Flow<'a> = (&'a dyn Fn(Complex) -> Complex, &'a dyn Fn(Complex) -> f64);

    /// Fourth-order central difference of `f` at `x` in direction `d`.
    fn d1<T: Fn(Complex) -> Complex>(f: &T, x: Complex, d: Complex, h: f64) -> Complex {
        let at = |s: f64| f(x + d.scale(s * h));
        (at(-2.0) + at(1.0).scale(8.0) - at(-1.0).scale(8.0) - at(2.0)).scale(1.0 / (12.0 * h))
    }

    fn d2(f: &dyn Fn(Complex) -> Complex, x: Complex, d: Complex, h: f64) -> Complex {
        let at = |s: f64| f(x + d.scale(s * h));
        (at(1.0).scale(16.0) + at(-1.0).scale(16.0) - at(0.0).scale(30.0) - at(2.0) - at(-2.0))
            .scale(1.0 / (12.0 * h * h))
    }

    /// Largest residual of `mu Lap u - grad p` and of `div u` over a few points
    /// outside the disk, relative to the size of the field there. A field with
    /// terms up to `zeta^{-order}` varies on the length `|x| / order`; the
    /// difference steps are that length times `eps^(1/6)`, which balances the
    /// fourth-order truncation against round-off.
    fn stokes_residual((u, p): Flow, order: usize) -> f64 {
        let (ex, ey) = (Complex::new(1.0, 0.0), Complex::I);
        let pc = |x: Complex| Complex::new(p(x), 0.0);
        let mut worst: f64 = 0.0;
        for x in [
            Complex::new(1.6, 0.3),
            Complex::new(-0.9, 1.4),
            Complex::new(0.2, -2.7),
        ] {
            let h = 2.5e-3 * x.abs() / order as f64;
            let lap = d2(u, x, ex, h) + d2(u, x, ey, h);
            let grad = Complex::new(d1(&pc, x, ex, h).re, d1(&pc, x, ey, h).re);
            let div = d1(&u, x, ex, h).re + d1(&u, x, ey, h).im;
            // second derivatives of a field of size |u| varying on the scale
            // |x| / order are of size |u| order^2 / |x|^2
            let scale = u(x).abs() * (order * order) as f64 / x.norm_sqr();
            worst = worst.max((lap.scale(MU) - grad).abs() / (MU * scale));
            worst = worst.max(div.abs() * x.abs() / (scale * order as f64));
        }
        worst
    }

    /// Force and torque (about the origin) that the fluid outside the circle
    /// `|x| = r` exerts on what is inside: `int sigma n ds`, `int x^perp . sigma n ds`.
    fn traction((u, p): Flow, r: f64) -> (Complex, f64) {
        let m = 256;
        let h = 1e-3;
        let (mut force, mut torque) = (Complex::ZERO, 0.0);
        for k in 0..m {
            let n = Complex::expi(2.0 * PI * k as f64 / m as f64);
            let x = n.scale(r);
            let ux = d1(&u, x, Complex::new(1.0, 0.0), h);
            let uy = d1(&u, x, Complex::I, h);
            let shear = uy.re + ux.im;
            let t = Complex::new(
                -p(x) * n.re + MU * (2.0 * ux.re * n.re + shear * n.im),
                -p(x) * n.im + MU * (shear * n.re + 2.0 * uy.im * n.im),
            );
            let ds = 2.0 * PI * r / m as f64;
            force += t.scale(ds);
            torque += (-x.im * t.re + x.re * t.im) * ds;
        }
        (force, torque)
    }

    fn table(re: &[f64], im: &[f64]) -> Vec<Complex> {
        let mut t = alloc::vec![Complex::ZERO; horner_len(re.len())];
        horner_table(re, im, &mut t);
        t
    }

    /// A trace with the single mode `m` (FFT index) of value `value`.
    fn single_mode(n: usize, m: usize, value: Complex) -> (Vec<f64>, Vec<f64>) {
        let (mut re, mut im) = (alloc::vec![0.0; n], alloc::vec![0.0; n]);
        re[m] = value.re;
        im[m] = value.im;
        (re, im)
    }

    /// Pressure `-4 mu Re phi'` of the field with trace modes `re + i im`:
    /// `phi = sum_n Y_{-n} (c / zeta)^n`.
    fn pressure(re: &[f64], im: &[f64], zeta: Complex) -> f64 {
        let n = re.len();
        let w = zeta.recip().scale(C);
        let (mut dphi, mut wn) = (Complex::ZERO, Complex::new(1.0, 0.0));
        for k in 1..n / 2 {
            wn = wn * w;
            dphi += Complex::new(re[n - k], im[n - k]) * wn.scale(-(k as f64));
        }
        -4.0 * MU * (dphi * zeta.recip()).re
    }

    #[test]
    fn trace_on_the_circle_is_the_free_part_of_y() {
        let n = 16;
        let re: Vec<f64> = (0..n).map(|m| libm::sin(1.0 + m as f64)).collect();
        let im: Vec<f64> = (0..n).map(|m| libm::cos(2.0 * m as f64)).collect();
        for psi in [0.0, 0.37, 2.0, 4.4] {
            let mut want = Complex::new(re[1], 0.0) * Complex::expi(psi);
            for m in 2..n {
                let k = if m <= n / 2 {
                    m as f64
                } else {
                    m as f64 - n as f64
                };
                want += Complex::new(re[m], im[m]) * Complex::expi(k * psi);
            }
            let got = exterior_velocity(&table(&re, &im), Complex::expi(psi));
            assert!((got - want).abs() < 1e-13, "psi {psi}: {got:?} vs {want:?}");
        }
        let (v, omega) = rigid_motion(&re, &im, C);
        assert_eq!(v, Complex::new(-re[0], -im[0]));
        assert_eq!(omega, -im[1] / C);
    }

    #[test]
    fn points_evaluated_together_get_their_own_values_exactly() {
        let n = 16;
        let re: Vec<f64> = (0..n).map(|m| libm::sin(0.3 + 2.0 * m as f64)).collect();
        let im: Vec<f64> = (0..n).map(|m| libm::cos(1.0 + m as f64)).collect();
        let table = table(&re, &im);
        let z: [Complex; 4] =
            core::array::from_fn(|l| Complex::expi(l as f64).scale(1.0 + 0.7 * l as f64));
        let together = exterior_velocities(&table, z);
        for l in 0..4 {
            assert_eq!(together[l], exterior_velocity(&table, z[l]));
        }
    }

    #[test]
    fn every_mode_solves_stokes_and_is_force_and_torque_free() {
        let n = 16;
        let value = Complex::new(0.6, -0.35);
        for m in [1, 2, 3, 8, 15, 14, 11, 9] {
            let (re, im) = single_mode(n, m, value);
            let table = table(&re, &im);
            let u = |x: Complex| exterior_velocity(&table, x.scale(1.0 / C));
            let p = |x: Complex| pressure(&re, &im, x);
            let order = if m <= n / 2 { m } else { n - m + 2 };
            let residual = stokes_residual((&u, &p), order);
            assert!(
                residual < 1e-7,
                "mode index {m}: Stokes residual {residual:e}"
            );
            for r in [1.3 * C, 2.0 * C] {
                let (f, t) = traction((&u, &p), r);
                assert!(
                    f.abs() < 1e-9 && t.abs() < 1e-9,
                    "mode index {m}: {f:?} {t}"
                );
            }
        }
    }

    #[test]
    fn stokeslet_and_rotlet_carry_minus_force_and_torque() {
        let f = Complex::new(0.7, -1.3);
        let t = 0.9;
        let s = |x: Complex| stokeslet(f, MU, x);
        let sp = |x: Complex| (x.re * f.re + x.im * f.im) / (2.0 * PI * x.norm_sqr());
        let rt = |x: Complex| rotlet(t, MU, x);
        let zero = |_: Complex| 0.0;
        assert!(stokes_residual((&s, &sp), 1) < 1e-7);
        assert!(stokes_residual((&rt, &zero), 1) < 1e-7);
        for r in [C, 3.0 * C] {
            let (fs, ts) = traction((&s, &sp), r);
            assert!((fs + f).abs() < 1e-9 && ts.abs() < 1e-9, "{fs:?} {ts}");
            let (fr, tr) = traction((&rt, &zero), r);
            assert!(fr.abs() < 1e-9 && (tr + t).abs() < 1e-9, "{fr:?} {tr}");
        }
    }
}
