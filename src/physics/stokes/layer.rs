//! The Stokes double and single layer potentials on circles, of a density
//! given at the `N` nodes of each disk, evaluated exactly for its
//! trigonometric interpolant: closed-form Fourier–Laurent images of each
//! density mode, no quadrature, so targets may be arbitrarily close to a
//! circle.
//!
//! # Kernels
//!
//! With `r = x - y`, `nu` the outward normal of the circle at `y`:
//!
//! - double layer (paper's `DDD`, eq. velocity):
//!   `D[eta](x) = (1/pi) int ((r . nu) / |r|^2) (r r^T / |r|^2) eta(y) ds_y`;
//! - single layer (the Stokeslet of viscosity `mu`):
//!   `S[f](x) = (1/(4 pi mu)) int (-log|r| I + r r^T / |r|^2) f(y) ds_y`.
//!
//! # Images of one mode
//!
//! In the frame of a disk of centre `a`, director `e^{i theta}`, radius `c`
//! (complex notation: `z = e^{-i theta} (x - a) / c`, `y = a + c e^{i theta} t`,
//! `t = e^{i alpha}`, velocities and densities rotated by `e^{-i theta}`), the
//! density mode `A t^m` has, with `w = 1/z`, the images below. They follow by
//! residues from the complex forms of the kernels, `nu ds = -i dy`,
//! `(r . nu) / |r|^2 = Re(nu / r)`, `r r^T eta / |r|^2 = (eta + conj(eta) r / conj(r)) / 2`,
//! treating `z` and `conj(z)` as independent (the pole `t = 1/conj(z)` is inside
//! the unit circle exactly when `z` is outside).
//!
//! Double layer (scale-free), outside `|z| >= 1`:
//!
//! - `m = -k <= -1`: `(A w^k + k conj(A) conj(w)^{k+1} (1 - |w|^2) / w) / 2`,
//! - `m = 0`: `0`; `m = 1`: `Re(A) conj(w)`; `m >= 2`: `A conj(w)^m / 2`;
//!
//! inside `|z| < 1`:
//!
//! - `m = -k <= -1`: `-A conj(z)^k / 2`; `m = 0`: `-A`; `m = 1`: `-i Im(A) z`,
//! - `m >= 2`: `-(A z^m + m conj(A) conj(z)^{m-2} (1 - |z|^2)) / 2`.
//!
//! Outside, these are the force- and torque-free Goursat fields of
//! [`super::exterior`] with trace `Y_m = A/2` (`Y_1 = A`): the exterior limit
//! `+1/2 eta + D[eta]` (principal value `D`) halves every mode but `m = 0`
//! (annihilated, `D[e] = 0` outside and `-e` inside for a constant `e`) and
//! `m = 1` (its rotation `i Im A` annihilated, its normal part `Re A` kept).
//! Inside, they are the interior Goursat fields (`phi`, `chi` polynomials)
//! whose trace is the exterior trace minus `eta`: the jump
//! `D_out - D_in = eta` across the circle.
//!
//! Single layer of `B t^m`, `(c / (2 mu)) [-B (L_m + delta_{m0} log c) + (delta_{m0} B + conj(B) H_m) / 2]`,
//! outside:
//!
//! - `L_0 = log|z|`, `L_{-k} = -w^k / (2k)`, `L_k = -conj(w)^k / (2k)`,
//! - `H_m = conj(w)^{1-m} (1 - |w|^2) / w` for `m <= 0`, `H_1 = -conj(w)`,
//!   `H_m = 0` for `m >= 2`;
//!
//! inside:
//!
//! - `L_0 = 0`, `L_k = -z^k / (2k)`, `L_{-k} = -conj(z)^k / (2k)`,
//! - `H_m = 0` for `m <= 0`, `H_1 = -z`, `H_m = conj(z)^{m-2} (1 - |z|^2)` for `m >= 2`.
//!
//! Both pieces agree on the circle (`w = conj(z)`): the single layer is
//! continuous. A constant density `f` (total force `F = 2 pi c f`) gives the
//! translating disk: `F (1/2 - ln c) / (4 pi mu)` inside,
//! `S F - conj(F) c^2 / (8 pi mu conj(zeta)^2)` outside (`zeta = x - a`,
//! `S F` the Stokeslet of [`super::singularity`]).
//!
//! # Conventions
//!
//! The interpolant uses modes `-N/2 ..= N/2` with the Nyquist mode split
//! evenly between `+-N/2` (`a_{N/2} cos(N alpha / 2)` per component, as in
//! [`crate::numerics::geometry::fourier`]), so it is real for real components. A target
//! on a circle (`| |x - a| - c | <= 16 eps max(|a|, |x|, c)`, the rounding
//! of the coordinates: [`crate::numerics::geometry::disks::on_circle_band`]; so node
//! positions `a + c e^{i phi}` computed in the global frame qualify, however
//! far from the origin) gets the exterior limit: `+1/2 eta + D[eta]`
//! for the double layer, the (continuous) value for the single layer. A
//! target strictly inside a disk gets that disk's interior field. Cost
//! `O(Nb N^2 + Nb N M)` for `M` targets; the sums are evaluated by Horner's
//! rule in powers of modulus at most 1.

use super::complex::Complex;
use crate::buffer::zeros;
use crate::check::{finite_of_length, finite_result, targets};
use crate::numerics::geometry::disks::strictly_inside;
use crate::numerics::geometry::{Disks, Fourier};
use crate::Error;

/// Stokes double layer (paper's `DDD`, eq. velocity) of a density `eta` on
/// each circle, `eta` given at the `N = n` nodes of each disk (node `k` of
/// disk `i` at angle `theta_i + 2 pi k / N`, index `i N + k`), as its
/// trigonometric interpolant, evaluated at the targets `(tx[m], ty[m])` into
/// `(ux[m], uy[m])`. On a circle: the exterior limit `+1/2 eta + D[eta]`;
/// inside a disk: the interior field (module docs).
///
/// Errors: `BadPointCount` (`n` odd or below 8), the errors of
/// [`Disks::validate`], `LengthMismatch`, `NonFinite`, `OutOfRange` (a
/// target beyond [`crate::numerics::geometry::disks::COORDINATES`]), and `NonFinite`
/// for a result that is not finite (never returned with success).
#[allow(clippy::too_many_arguments)]
pub fn double_layer(
    disks: &Disks,
    n: usize,
    eta_x: &[f64],
    eta_y: &[f64],
    tx: &[f64],
    ty: &[f64],
    ux: &mut [f64],
    uy: &mut [f64],
) -> Result<(), Error> {
    let targets = Targets { tx, ty, ux, uy };
    evaluate(disks, n, Layer::Double, (eta_x, eta_y), targets)
}

/// Stokes single layer `(1/(4 pi mu)) int (-log|r| I + r r^T / |r|^2) f ds`
/// of a density `f` given at the nodes of each disk (layout of
/// [`double_layer`]), as its trigonometric interpolant, at the targets.
/// Continuous across the circles.
///
/// Errors: those of [`double_layer`], and `NonFinite`, `NonPositive` or
/// `OutOfRange` ([`crate::params::VISCOSITIES`]) for `mu`.
#[allow(clippy::too_many_arguments)]
pub fn single_layer(
    disks: &Disks,
    n: usize,
    mu: f64,
    f_x: &[f64],
    f_y: &[f64],
    tx: &[f64],
    ty: &[f64],
    ux: &mut [f64],
    uy: &mut [f64],
) -> Result<(), Error> {
    crate::params::viscosity(mu)?;
    let targets = Targets { tx, ty, ux, uy };
    evaluate(disks, n, Layer::Single { mu }, (f_x, f_y), targets)
}

#[derive(Clone, Copy)]
enum Layer {
    Double,
    Single { mu: f64 },
}

struct Targets<'a> {
    tx: &'a [f64],
    ty: &'a [f64],
    ux: &'a mut [f64],
    uy: &'a mut [f64],
}

fn evaluate(
    disks: &Disks,
    n: usize,
    layer: Layer,
    (dx, dy): (&[f64], &[f64]),
    t: Targets,
) -> Result<(), Error> {
    let fourier = Fourier::new(n)?;
    disks.validate()?;
    finite_of_length("density x", dx, n * disks.len())?;
    finite_of_length("density y", dy, n * disks.len())?;
    let len = t.tx.len();
    targets(t.tx, t.ty)?;
    for out in [&*t.ux, &*t.uy] {
        if out.len() != len {
            return Err(Error::LengthMismatch {
                expected: len,
                found: out.len(),
            });
        }
    }
    t.ux.fill(0.0);
    t.uy.fill(0.0);
    let (mut re, mut im) = (zeros(Some(n))?, zeros(Some(n))?);
    for j in 0..disks.len() {
        fourier.analyze_complex(
            &dx[j * n..(j + 1) * n],
            &dy[j * n..(j + 1) * n],
            &mut re,
            &mut im,
        );
        // the density in the disk's frame: every mode turns by e^{-i theta}
        let phase = Complex::expi(disks.theta[j]);
        for (r, i) in re.iter_mut().zip(im.iter_mut()) {
            let m = phase.conj() * Complex::new(*r, *i);
            (*r, *i) = (m.re, m.im);
        }
        let modes = Modes { re: &re, im: &im };
        let (center, c) = (Complex::new(disks.x[j], disks.y[j]), disks.radius[j]);
        for m in 0..len {
            let zeta = Complex::new(t.tx[m], t.ty[m]) - center;
            let z = (phase.conj() * zeta).scale(1.0 / c);
            let outside = !strictly_inside(t.tx[m], t.ty[m], center.re, center.im, c);
            let u = match (layer, outside) {
                (Layer::Double, true) => double_outside(&modes, z),
                (Layer::Double, false) => double_inside(&modes, z),
                (Layer::Single { mu }, true) => {
                    single_outside(&modes, z, libm::log(zeta.abs())).scale(c / (2.0 * mu))
                }
                (Layer::Single { mu }, false) => {
                    single_inside(&modes, z, libm::log(c)).scale(c / (2.0 * mu))
                }
            };
            let u = phase * u;
            t.ux[m] += u.re;
            t.uy[m] += u.im;
        }
    }
    finite_result("Stokes layer potential x", t.ux)?;
    finite_result("Stokes layer potential y", t.uy)
}

/// The modes of one disk's density in its frame (FFT order), read as
/// `A_m` for `m = 0 ..= h` and `A_{-k}` for `k = 1 ..= h`, the Nyquist
/// coefficient split evenly between `+-h`.
struct Modes<'a> {
    re: &'a [f64],
    im: &'a [f64],
}

impl Modes<'_> {
    fn h(&self) -> usize {
        self.re.len() / 2
    }

    fn at(&self, index: usize) -> Complex {
        let a = Complex::new(self.re[index], self.im[index]);
        if index == self.h() {
            a.scale(0.5)
        } else {
            a
        }
    }

    /// `A_m`, `0 <= m <= h`.
    fn pos(&self, m: usize) -> Complex {
        self.at(m)
    }

    /// `A_{-k}`, `1 <= k <= h`.
    fn neg(&self, k: usize) -> Complex {
        self.at(self.re.len() - k)
    }
}

/// `sum_{m=lo}^{hi} coef(m) x^(m - lo)` by Horner's rule.
fn horner(lo: usize, hi: usize, x: Complex, coef: impl Fn(usize) -> Complex) -> Complex {
    (lo..=hi).rev().fold(Complex::ZERO, |s, m| s * x + coef(m))
}

/// Double layer at `z`, `|z| >= 1`, in the disk's frame.
fn double_outside(a: &Modes, z: Complex) -> Complex {
    let h = a.h();
    let w = z.recip();
    let wb = w.conj();
    let p = horner(1, h, w, |k| a.neg(k)) * w;
    let q = horner(1, h, wb, |k| a.neg(k).conj().scale(k as f64)) * wb;
    let r = horner(2, h, wb, |m| a.pos(m)) * wb * wb;
    // conj(w) / w = z / conj(z), a unit phase
    let phase = z * z.scale(1.0 / z.norm_sqr());
    (p + phase * q.scale(1.0 - w.norm_sqr()) + r).scale(0.5) + wb.scale(a.pos(1).re)
}

/// Double layer at `z`, `|z| < 1`, in the disk's frame.
fn double_inside(a: &Modes, z: Complex) -> Complex {
    let h = a.h();
    let zb = z.conj();
    let p = horner(1, h, zb, |k| a.neg(k)) * zb;
    let q = horner(2, h, z, |m| a.pos(m)) * z * z;
    let r = horner(2, h, zb, |m| a.pos(m).conj().scale(m as f64));
    let rotation = Complex::new(0.0, a.pos(1).im) * z;
    -(a.pos(0) + rotation + (p + q + r.scale(1.0 - z.norm_sqr())).scale(0.5))
}

/// Single layer at `z`, `|z| >= 1`, in the disk's frame, divided by
/// `c / (2 mu)`; `log_r = log|x - a|`.
fn single_outside(a: &Modes, z: Complex, log_r: f64) -> Complex {
    let h = a.h();
    let w = z.recip();
    let wb = w.conj();
    let l = horner(1, h, w, |k| a.neg(k).scale(0.5 / k as f64)) * w
        + horner(1, h, wb, |k| a.pos(k).scale(0.5 / k as f64)) * wb;
    let phase = z * z.scale(1.0 / z.norm_sqr());
    let hm = phase
        * horner(0, h, wb, |k| {
            if k == 0 { a.pos(0) } else { a.neg(k) }.conj()
        })
        .scale(1.0 - w.norm_sqr())
        - a.pos(1).conj() * wb;
    a.pos(0).scale(0.5 - log_r) + l + hm.scale(0.5)
}

/// Single layer at `z`, `|z| < 1`, in the disk's frame, divided by
/// `c / (2 mu)`; `log_c = log c`.
fn single_inside(a: &Modes, z: Complex, log_c: f64) -> Complex {
    let h = a.h();
    let zb = z.conj();
    let l = horner(1, h, z, |k| a.pos(k).scale(0.5 / k as f64)) * z
        + horner(1, h, zb, |k| a.neg(k).scale(0.5 / k as f64)) * zb;
    let hm = horner(2, h, zb, |m| a.pos(m).conj()).scale(1.0 - z.norm_sqr()) - a.pos(1).conj() * z;
    a.pos(0).scale(0.5 - log_c) + l + hm.scale(0.5)
}

#[cfg(test)]
mod tests {
    use super::super::frames::node_positions;
    use super::super::singularity::stokeslet;
    use super::*;
    use crate::numerics::geometry::fourier::eval_real;
    use alloc::vec::Vec;
    use core::f64::consts::PI;

    const N: usize = 16;
    const MU: f64 = 0.7;

    /// Owned disk arrays.
    struct Scene {
        x: [f64; 3],
        y: [f64; 3],
        theta: [f64; 3],
        radius: [f64; 3],
    }

    const SCENE: Scene = Scene {
        x: [0.0, 3.1, -0.4],
        y: [0.0, 0.5, 2.9],
        theta: [0.3, -2.2, 1.4],
        radius: [1.25, 0.8, 1.0],
    };

    impl Scene {
        fn disks(&self) -> Disks<'_> {
            Disks {
                x: &self.x,
                y: &self.y,
                theta: &self.theta,
                radius: &self.radius,
            }
        }
    }

    /// A density with every mode up to Nyquist present.
    fn density() -> (Vec<f64>, Vec<f64>) {
        let len = 3 * N;
        let dx = (0..len).map(|k| libm::sin(1.3 + 0.7 * k as f64 + 0.01 * (k * k) as f64));
        let dy = (0..len).map(|k| libm::cos(0.4 - 1.9 * k as f64));
        (dx.collect(), dy.collect())
    }

    /// Targets at least `0.3 c` from every circle, inside and outside the disks.
    fn targets() -> (Vec<f64>, Vec<f64>) {
        let s = &SCENE;
        let mut tx = alloc::vec![7.0, -4.0, 1.6, 1.5];
        let mut ty = alloc::vec![-3.0, -0.5, 1.9, -1.2];
        for j in 0..3 {
            for (rho, psi) in [
                (0.0, 0.0),
                (0.45, 1.0),
                (0.7, -2.5),
                (1.3, 0.2),
                (1.45, 2.8),
            ] {
                tx.push(s.x[j] + rho * s.radius[j] * libm::cos(psi));
                ty.push(s.y[j] + rho * s.radius[j] * libm::sin(psi));
            }
        }
        (tx, ty)
    }

    type Kernel = fn(Complex, Complex, Complex) -> Complex;

    /// `(1/pi) ((r . nu) / |r|^2) r (r . eta) / |r|^2`.
    fn double_kernel(r: Complex, nu: Complex, eta: Complex) -> Complex {
        let r2 = r.norm_sqr();
        let rn = r.re * nu.re + r.im * nu.im;
        let re = r.re * eta.re + r.im * eta.im;
        r.scale(rn * re / (PI * r2 * r2))
    }

    fn single_kernel(r: Complex, _nu: Complex, f: Complex) -> Complex {
        stokeslet(f, MU, r)
    }

    /// `M`-point trapezoid rule of `kernel(x - y, nu_y, density(y)) ds_y` over
    /// the circles `disks`, the density being the real interpolant of its
    /// nodal values.
    fn quadrature(
        kernel: Kernel,
        dx: &[f64],
        dy: &[f64],
        x: Complex,
        disks: core::ops::Range<usize>,
    ) -> Complex {
        let m = 4096;
        let fourier = Fourier::new(N).unwrap();
        let (mut cx, mut cy) = ([0.0; N], [0.0; N]);
        let s = &SCENE;
        let mut u = Complex::ZERO;
        for j in disks {
            fourier.analyze_real(&dx[j * N..(j + 1) * N], &mut cx);
            fourier.analyze_real(&dy[j * N..(j + 1) * N], &mut cy);
            for q in 0..m {
                let alpha = 2.0 * PI * q as f64 / m as f64;
                let nu = Complex::expi(s.theta[j] + alpha);
                let y = Complex::new(s.x[j], s.y[j]) + nu.scale(s.radius[j]);
                let eta = Complex::new(eval_real(&cx, alpha), eval_real(&cy, alpha));
                u += kernel(x - y, nu, eta).scale(2.0 * PI * s.radius[j] / m as f64);
            }
        }
        u
    }

    type Potential<'a> = &'a dyn Fn(&[f64], &[f64], &[f64], &[f64], &mut [f64], &mut [f64]);

    fn double(dx: &[f64], dy: &[f64], tx: &[f64], ty: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        double_layer(&SCENE.disks(), N, dx, dy, tx, ty, ux, uy).unwrap();
    }

    fn single(dx: &[f64], dy: &[f64], tx: &[f64], ty: &[f64], ux: &mut [f64], uy: &mut [f64]) {
        single_layer(&SCENE.disks(), N, MU, dx, dy, tx, ty, ux, uy).unwrap();
    }

    fn eval(potential: Potential, dx: &[f64], dy: &[f64], tx: &[f64], ty: &[f64]) -> Vec<Complex> {
        let (mut ux, mut uy) = (alloc::vec![0.0; tx.len()], alloc::vec![0.0; tx.len()]);
        potential(dx, dy, tx, ty, &mut ux, &mut uy);
        ux.iter()
            .zip(&uy)
            .map(|(&u, &v)| Complex::new(u, v))
            .collect()
    }

    #[test]
    fn match_a_fine_trapezoid_rule_away_from_the_circles() {
        // at distance >= 0.3 c the 4096-point rule converges like e^{-0.3 * 4096}:
        // the reference is exact to round-off
        let (dx, dy) = density();
        let (tx, ty) = targets();
        for (potential, kernel) in [
            (&double as Potential, double_kernel as Kernel),
            (&single as Potential, single_kernel as Kernel),
        ] {
            let got = eval(potential, &dx, &dy, &tx, &ty);
            for m in 0..tx.len() {
                let want = quadrature(kernel, &dx, &dy, Complex::new(tx[m], ty[m]), 0..3);
                let err = (got[m] - want).abs();
                assert!(err < 1e-13 * (1.0 + want.abs()), "target {m}: {err:e}");
            }
        }
    }

    /// Complex modes `A_m` (frame of disk 0) of the density on disk 0.
    fn modes_of_disk_0(dx: &[f64], dy: &[f64]) -> Vec<(i64, Complex)> {
        let fourier = Fourier::new(N).unwrap();
        let (mut re, mut im) = ([0.0; N], [0.0; N]);
        fourier.analyze_complex(&dx[..N], &dy[..N], &mut re, &mut im);
        (0..N)
            .map(|m| (fourier.mode(m), Complex::new(re[m], im[m])))
            .collect()
    }

    #[test]
    fn double_layer_jumps_by_the_density_and_takes_the_exterior_limit_on_the_circle() {
        let (dx, dy) = density();
        let s = &SCENE;
        let (a, c, theta) = (Complex::new(s.x[0], s.y[0]), s.radius[0], s.theta[0]);
        let fourier = Fourier::new(N).unwrap();
        let (mut cx, mut cy) = ([0.0; N], [0.0; N]);
        fourier.analyze_real(&dx[..N], &mut cx);
        fourier.analyze_real(&dy[..N], &mut cy);
        let eps = 1e-9;
        // each mode's image has a gradient of at most 2 (|m| + 1) |A_m| / c
        // near the circle, on either side; other disks' fields are smooth there
        let lipschitz: f64 = modes_of_disk_0(&dx, &dy)
            .iter()
            .map(|(m, am)| 2.0 * (m.abs() + 1) as f64 * am.abs() / c)
            .sum();
        let tol = 2.0 * eps * lipschitz + 1e-13;
        let psis = [0.1, 1.7, 3.3, 5.0];
        let at = |scale: f64| -> (Vec<f64>, Vec<f64>) {
            psis.iter()
                .map(|&p| {
                    let x = a + Complex::expi(theta + p).scale(c * scale);
                    (x.re, x.im)
                })
                .unzip()
        };
        let (ox, oy) = at(1.0 + eps);
        let (ix, iy) = at(1.0 - eps);
        let (cx0, cy0) = at(1.0);
        let outer = eval(&double, &dx, &dy, &ox, &oy);
        let inner = eval(&double, &dx, &dy, &ix, &iy);
        let on = eval(&double, &dx, &dy, &cx0, &cy0);
        for (q, &p) in psis.iter().enumerate() {
            let eta = Complex::new(eval_real(&cx, p), eval_real(&cy, p));
            let jump = (outer[q] - inner[q] - eta).abs();
            assert!(jump < tol, "psi {p}: jump error {jump:e} (tol {tol:e})");
            let limit = (on[q] - outer[q]).abs();
            assert!(limit < tol, "psi {p}: {limit:e}");
        }
        let single_gap = eval(&single, &dx, &dy, &ox, &oy)
            .iter()
            .zip(eval(&single, &dx, &dy, &ix, &iy))
            .fold(0.0f64, |g, (o, i)| g.max((*o - i).abs()));
        assert!(single_gap < tol, "single layer jumps by {single_gap:e}");
    }

    #[test]
    fn at_the_nodes_the_double_layer_is_half_the_density_plus_the_principal_value() {
        // on a circle (x - y) . nu_y = -|x - y|^2 / (2c): the principal value is
        // -(1/(2 pi c)) int rhat rhat^T eta ds, rhat = +-i e^{i (alpha + beta)/2}
        // (the tangent at y = x), so rhat rhat^T has degree 1 in alpha and the
        // trapezoid rule integrates the whole trigonometric polynomial exactly
        let (dx, dy) = density();
        let s = &SCENE;
        let disks = s.disks();
        let (mut px, mut py) = ([0.0; 3 * N], [0.0; 3 * N]);
        node_positions(&disks, N, &mut px, &mut py).unwrap();
        let got = eval(&double, &dx, &dy, &px, &py);
        let fourier = Fourier::new(N).unwrap();
        let (mut cx, mut cy) = ([0.0; N], [0.0; N]);
        fourier.analyze_real(&dx[..N], &mut cx);
        fourier.analyze_real(&dy[..N], &mut cy);
        let (a, c, theta) = (Complex::new(s.x[0], s.y[0]), s.radius[0], s.theta[0]);
        let m = 4096;
        for k in 0..N {
            let x = Complex::new(px[k], py[k]);
            let tangent = Complex::I * Complex::expi(theta + 2.0 * PI * k as f64 / N as f64);
            let mut pv = Complex::ZERO;
            for q in 0..m {
                let alpha = 2.0 * PI * q as f64 / m as f64;
                let y = a + Complex::expi(theta + alpha).scale(c);
                let r = x - y;
                let rhat = if r.abs() < 1e-12 {
                    tangent
                } else {
                    r.scale(1.0 / r.abs())
                };
                let eta = Complex::new(eval_real(&cx, alpha), eval_real(&cy, alpha));
                let along = rhat.re * eta.re + rhat.im * eta.im;
                pv += rhat.scale(-along / (m as f64));
            }
            let others = quadrature(double_kernel, &dx, &dy, x, 1..3);
            let want = Complex::new(dx[k], dy[k]).scale(0.5) + pv + others;
            let err = (got[k] - want).abs();
            assert!(err < 1e-13, "node {k}: {err:e}");
        }
    }

    /// One disk of radius `C1` at `A1` with director `THETA1`.
    const C1: f64 = 1.25;
    const A1: Complex = Complex::new(0.4, -0.3);
    const THETA1: f64 = 2.1;

    fn one_disk<'a>(
        x: &'a [f64; 1],
        y: &'a [f64; 1],
        t: &'a [f64; 1],
        r: &'a [f64; 1],
    ) -> Disks<'a> {
        Disks {
            x,
            y,
            theta: t,
            radius: r,
        }
    }

    /// Targets `A1 + C1 rho e^{i psi}` just inside, just outside, on, and far
    /// from the circle, and at the centre.
    fn radii() -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let rho = [0.0, 0.3, 1.0 - 1e-12, 1.0, 1.0 + 1e-12, 1.7, 40.0];
        let mut out = (Vec::new(), Vec::new(), Vec::new());
        for r in rho {
            for psi in [0.2, 2.9, -1.3] {
                let x = A1 + Complex::expi(psi).scale(C1 * r);
                out.0.push(x.re);
                out.1.push(x.im);
                out.2.push(r);
            }
        }
        out
    }

    /// Nodal values of `density(nu)` on the one disk, `nu` the outward normal.
    fn on_nodes(density: impl Fn(Complex) -> Complex) -> (Vec<f64>, Vec<f64>) {
        (0..N)
            .map(|k| {
                let d = density(Complex::expi(THETA1 + 2.0 * PI * k as f64 / N as f64));
                (d.re, d.im)
            })
            .unzip()
    }

    #[test]
    fn rigid_densities_give_minus_themselves_inside_and_nothing_outside() {
        let (x, y, t, r) = ([A1.re], [A1.im], [THETA1], [C1]);
        let disks = one_disk(&x, &y, &t, &r);
        let (tx, ty, rho) = radii();
        let (mut ux, mut uy) = (alloc::vec![0.0; tx.len()], alloc::vec![0.0; tx.len()]);
        let (v, omega) = (Complex::new(0.6, -1.1), 0.45);
        // v + omega (x - a)^perp, and the normal density
        let rigid = |zeta: Complex| v + Complex::I * zeta.scale(omega);
        let normal = |nu: Complex| nu;
        for (density, inside, outside) in [
            (
                &(|nu: Complex| rigid(nu.scale(C1))) as &dyn Fn(Complex) -> Complex,
                &(|zeta: Complex| -rigid(zeta)) as &dyn Fn(Complex) -> Complex,
                &(|_: Complex| Complex::ZERO) as &dyn Fn(Complex) -> Complex,
            ),
            // the normal density: a 2D source c / conj(zeta) outside, nothing inside
            (
                &normal,
                &(|_: Complex| Complex::ZERO),
                &(|zeta: Complex| zeta.conj().recip().scale(C1)),
            ),
        ] {
            let (dx, dy) = on_nodes(density);
            double_layer(&disks, N, &dx, &dy, &tx, &ty, &mut ux, &mut uy).unwrap();
            for m in 0..tx.len() {
                let zeta = Complex::new(tx[m], ty[m]) - A1;
                let want = if rho[m] < 1.0 {
                    inside(zeta)
                } else {
                    outside(zeta)
                };
                let err = (Complex::new(ux[m], uy[m]) - want).abs();
                assert!(err < 1e-14, "rho {}: {err:e}", rho[m]);
            }
        }
    }

    #[test]
    fn single_layer_of_a_constant_density_is_the_translating_disk() {
        let (x, y, t, r) = ([A1.re], [A1.im], [THETA1], [C1]);
        let disks = one_disk(&x, &y, &t, &r);
        let (tx, ty, rho) = radii();
        let (mut ux, mut uy) = (alloc::vec![0.0; tx.len()], alloc::vec![0.0; tx.len()]);
        let f = Complex::new(-0.3, 0.8);
        let (dx, dy) = on_nodes(|_| f);
        single_layer(&disks, N, MU, &dx, &dy, &tx, &ty, &mut ux, &mut uy).unwrap();
        let force = f.scale(2.0 * PI * C1);
        for m in 0..tx.len() {
            let zeta = Complex::new(tx[m], ty[m]) - A1;
            let want = if rho[m] < 1.0 {
                force.scale((0.5 - libm::log(C1)) / (4.0 * PI * MU))
            } else {
                let z2 = zeta.conj() * zeta.conj();
                stokeslet(force, MU, zeta)
                    - force.conj() * z2.recip().scale(C1 * C1 / (8.0 * PI * MU))
            };
            let err = (Complex::new(ux[m], uy[m]) - want).abs();
            assert!(err < 1e-14 * (1.0 + want.abs()), "rho {}: {err:e}", rho[m]);
        }
    }

    #[test]
    fn rejects_bad_input() {
        let disks = SCENE.disks();
        let (dx, dy) = density();
        let (tx, ty) = ([0.0, 9.0], [0.0, f64::NAN]);
        let (mut ux, mut uy) = ([0.0; 2], [0.0; 2]);
        let mut d = |n: usize, dx: &[f64], tx: &[f64], ty: &[f64], ux: &mut [f64]| {
            double_layer(&disks, n, dx, &dy, tx, ty, ux, &mut uy)
        };
        assert_eq!(
            d(7, &dx, &tx, &tx, &mut ux),
            Err(Error::BadPointCount { n: 7 })
        );
        assert_eq!(
            d(N, &dx[1..], &tx, &tx, &mut ux),
            Err(Error::LengthMismatch {
                expected: 3 * N,
                found: 3 * N - 1
            })
        );
        assert_eq!(
            d(N, &dx, &tx, &ty, &mut ux),
            Err(Error::NonFinite {
                what: "target y",
                index: 1
            })
        );
        assert_eq!(
            d(N, &dx, &tx, &tx, &mut ux[1..]),
            Err(Error::LengthMismatch {
                expected: 2,
                found: 1
            })
        );
        let mut bad = dx.clone();
        bad[5] = f64::INFINITY;
        assert_eq!(
            d(N, &bad, &tx, &tx, &mut ux),
            Err(Error::NonFinite {
                what: "density x",
                index: 5
            })
        );
        let close = Disks {
            x: &[0.0, 1.8, -0.4],
            ..disks
        };
        assert_eq!(
            double_layer(&close, N, &dx, &dy, &tx, &tx, &mut ux, &mut uy),
            Err(Error::Overlap { i: 0, j: 1 })
        );
        assert_eq!(
            single_layer(&disks, N, 0.0, &dx, &dy, &tx, &tx, &mut ux, &mut uy),
            Err(Error::NonPositive {
                what: "mu",
                index: 0
            })
        );
    }
}
