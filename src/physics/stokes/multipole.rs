//! Goursat expansions about box centres and their translations: the pieces of
//! a 2D Stokes fast multipole method (Greengard–Rokhlin's complex-variable
//! Laplace FMM applied to the two Goursat functions).
//!
//! # The representation about a centre
//!
//! In the global frame, with `X = x + i y`, every Stokes velocity of
//! [`super::exterior`] and [`super::singularity`] is, about a centre `c`,
//!
//! `U(X) = phi(X) - (X - c) conj(phi'(X)) - conj(chi_c(X))`.
//!
//! The centre enters only through the middle term, so moving it from `c1` to
//! `c2` changes `chi` alone (`X - c1 = (X - c2) + (c2 - c1)`):
//!
//! `chi_c2 = chi_c1 + conj(c2 - c1) phi'`.        (shift)
//!
//! Disk `j` (centre `a`, director phase `e^{i theta}`, radius `c_j`) writes its
//! field in its own frame, `zeta = e^{-i theta} (X - a)`, `U = e^{i theta}
//! U_loc`; in the global frame about `a` its functions are
//! `phi(X) = e^{i theta} phi_loc(zeta)` and `chi_a(X) = e^{-i theta} chi_loc(zeta)`.
//!
//! # Expansions
//!
//! An expansion of order `p` about a centre `c` with scale `r` holds `p + 1`
//! coefficients of each function, `[phi_0 ..= phi_p, chi_0 ..= chi_p]`:
//!
//! - multipole (outgoing, valid outside the sources):
//!   `f(X) = f_0 l(X - c) + sum_{k=1}^p f_k (r / (X - c))^k`,
//!   `l(Z) = log Z - 1/2`;
//! - local (incoming, valid inside the nearest source):
//!   `f(X) = sum_{k=0}^p f_k ((X - c) / r)^k`.
//!
//! Scaling by `r` keeps every power of modulus at most 1 where the expansion
//! is used, so nothing overflows for coordinates up to 1e6 and boxes of any
//! size; the logarithm of `l` is the only unscaled term. A disk's free field
//! ([`disk_free_field`]) is a multipole of order `N/2 + 1` about its centre,
//! exact; its Stokeslet and rotlet ([`disk_loads`]) one of order 1: the
//! Stokeslet is `phi = -s F l`, `chi = s conj(F) l` (`s = 1/(4 pi mu)`; the
//! `-1/2` of `l` is its constant velocity `s F / 2`), the rotlet
//! `chi = i s T / (X - a)`. The two `log` terms combine into the single-valued
//! `-2 s F log|X - a|` because `chi_0 = -conj(phi_0)`, which every
//! translation keeps.
//!
//! # Translations (each applied to `phi` and `chi` alike, then (shift))
//!
//! With `C(n, k)` the binomial coefficients and `T[a][b] = C(a + b - 1, b)`
//! ([`Binomials`]):
//!
//! - multipole to multipole, `(c1, r1) -> (c2, r2)`, `s = r1 / r2`,
//!   `t = (c1 - c2) / r2` (Laurent shift):
//!   `g_l = sum_{k=1}^l T[k][l-k] f_k s^k t^(l-k) - f_0 t^l / l`, `g_0 = f_0`;
//! - multipole to local, `(c_s, r_s) -> (c_t, r_t)`, `D = c_t - c_s`,
//!   `u = r_s / D`, `v = -r_t / D` (Laurent to Taylor):
//!   `g_0 = f_0 l(D) + sum_k f_k u^k`,
//!   `g_l = v^l (sum_{k=1}^p T[k][l] f_k u^k - f_0 / l)`;
//! - local to local, `(c1, r1) -> (c2, r2)`, `t = (c2 - c1) / r1`,
//!   `s = r2 / r1` (Taylor shift): `g_m = s^m sum_{k=m}^p T[m+1][k-m] f_k t^(k-m)`;
//! - multipole to velocity at `X` outside the sources ([`multipole_velocity`]);
//! - local to velocity at `X`, `y = (X - c) / r`:
//!   `U = phi(y) - y conj(sum_k k phi_k y^(k-1)) - conj(chi(y))`.
//!
//! Multipole to multipole and local to local run rotated: with
//! `t = |t| e^{i a}` the coefficients turn by `e^{-i k a}` (`e^{i k a}`), so
//! the shift is real and the matrix `T[k][l-k] |t|^(l-k)` (`T[m+1][k-m]
//! |t|^(k-m)`) is real: `O(p^2)` real multiply-adds on `phi` and `chi` at
//! once, then the turn back. Multipole to local sums the rows of `T` against
//! `f_k u^k` in blocks of four orders `l`, `phi` and `chi` together, and
//! takes a source of any order (a disk's own multipole, of order `N/2 + 1`,
//! into a local expansion of another order: the near disk pairs of
//! [`super::hierarchy`]).
//!
//! (shift) uses the derivative of the translated `phi` in the new
//! expansion: multipole `r phi'_l = [l = 1] phi_0 - (l - 1) phi_{l-1}`, local
//! `r phi'_m = (m + 1) phi_{m+1}`; the `p + 1`-st terms it produces are those
//! of the truncation.
//!
//! # Error and order
//!
//! Let the sources lie inside a circle of radius `r_s` about `c_s`, the
//! targets inside `r_t` about `c_t`, with `r_s + r_t <= theta |c_t - c_s|`
//! (the tree's opening criterion). Each analytic function's multipole and
//! local series then converge geometrically with ratio at most `theta`, and
//! the classic bound of the 2D Laplace FMM (Greengard–Rokhlin 1987, Lemma
//! 2.3 and Theorem 2.2) bounds the truncation error of `phi` and `chi` by
//! `A theta^(p+1) / (1 - theta)`, `A` the sum of the sources' coefficient
//! moduli at their own scales. The middle term and (shift) differentiate
//! `phi` once, which multiplies the terms of order `k` by at most `k`: the
//! velocity error is at most
//!
//! `A (p + 2) theta^(p+1) / (1 - theta)^2` (per function; twice that in all),
//!
//! and [`order_for`] takes the least `p` that brings
//! `4 (p + 2) theta^(p+1) / (1 - theta)^2` to the tolerance. The tests check
//! this bound against direct evaluation at the criterion's edge.
//!
//! The bound holds for every pair at its own ratio `rho = (r_s + r_t) / d
//! <= theta`: multipole to multipole is exact in the first `p + 1`
//! coefficients (`g_l` uses `f_k`, `k <= l`) and local to local exact for
//! the polynomial, so the only truncations are those of each multipole to
//! local translation, and a pair whose `rho` lies below `theta` is
//! translated at the least order `q` with `4 (q + 2) rho^(q+1) / (1 - rho)^2
//! <= tol` ([`reach`] tabulates the largest `rho` of each `q`), the first
//! `q + 1` coefficients of each function in and out.

use alloc::vec::Vec;

use super::complex::Complex;
use crate::buffer::{zeros, Footprint};
use crate::Error;

/// The opening criterion of the Stokes tree: boxes `s`, `t` are well
/// separated when `r_s + r_t <= THETA |c_s - c_t|`.
pub const THETA: f64 = 0.5;

/// The largest expansion order (`order_for(1e-16, THETA)` is 63).
pub const MAX_ORDER: usize = 64;

/// The bound of the module doc on the velocity error of order `p` at
/// separation ratio `theta` in `(0, 1)`, per unit of source strength.
pub fn error_bound(p: usize, theta: f64) -> f64 {
    4.0 * (p + 2) as f64 * libm::pow(theta, (p + 1) as f64) / ((1.0 - theta) * (1.0 - theta))
}

/// The least order whose [`error_bound`] at `theta` is at most `tol`.
/// Errors: `InvalidParameter` when `tol` is not in `(0, 1)` or needs an
/// order above [`MAX_ORDER`].
pub fn order_for(tol: f64, theta: f64) -> Result<usize, Error> {
    if !(tol > 0.0 && tol < 1.0) {
        return Err(Error::InvalidParameter {
            what: "tree tolerance must lie in (0, 1)",
        });
    }
    (1..=MAX_ORDER)
        .find(|&p| error_bound(p, theta) <= tol)
        .ok_or(Error::InvalidParameter {
            what: "tree tolerance below what expansions of order 64 reach (at least 1e-16)",
        })
}

/// The largest separation ratio `rho` in `(0, 1)` at which order `q` meets
/// `tol`: `error_bound(q, rho) <= tol` (the bound grows with `rho`; found
/// by bisection to the last bit, deterministic). A translation between boxes
/// of radii `r_s`, `r_t` at distance `d` with `(r_s + r_t) / d <= reach(q,
/// tol)` is within `tol` at order `q`.
pub fn reach(q: usize, tol: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if error_bound(q, mid) <= tol {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// A centre and the scale of an expansion about it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Centre {
    pub at: Complex,
    pub scale: f64,
}

/// The table `T[a][b] = C(a + b - 1, b)`, `a <= m + 1`, `b <= m + LANES`
/// (`T[0][0] = 1`, `T[0][b] = 0`), built by Pascal's rule
/// `T[a][b] = T[a-1][b] + T[a][b-1]`; the `LANES - 1` columns past `m + 1`
/// let [`multipole_to_local`] read whole blocks of `LANES` (4).
#[derive(Debug, Clone)]
pub struct Binomials {
    m: usize,
    t: Vec<f64>,
}

/// Coefficients of a local expansion summed together in
/// [`multipole_to_local`] (one AVX2 register).
const LANES: usize = 4;

impl Binomials {
    /// The table for translations between orders up to `m`.
    pub fn new(m: usize) -> Result<Self, Error> {
        let (rows, w) = (m + 2, m + 1 + LANES);
        let mut t = zeros(rows.checked_mul(w))?;
        t[0] = 1.0;
        for a in 1..rows {
            t[a * w] = 1.0;
            for b in 1..w {
                t[a * w + b] = t[(a - 1) * w + b] + t[a * w + b - 1];
            }
        }
        Ok(Binomials { m, t })
    }

    /// The memory of [`Binomials::new`]: `(m + 2) (m + 5)` values.
    pub fn footprint(m: usize) -> Option<Footprint> {
        let w = m.checked_add(1 + LANES)?;
        Footprint::of::<f64>(w.checked_mul(m.checked_add(2)?)?)
    }

    fn width(&self) -> usize {
        self.m + 1 + LANES
    }

    /// `T[a][0 ..= m + LANES]`.
    fn row(&self, a: usize) -> &[f64] {
        &self.t[a * self.width()..(a + 1) * self.width()]
    }
}

/// Coefficients of an expansion of order `p`: `2 (p + 1)`.
pub const fn expansion_len(p: usize) -> usize {
    2 * (p + 1)
}

/// The order of a disk's free-field multipole for `n` nodes: `n/2 + 1`.
pub const fn disk_order(n: usize) -> usize {
    n / 2 + 1
}

/// `log z` (principal branch).
fn log(z: Complex) -> Complex {
    Complex::new(libm::log(z.abs()), libm::atan2(z.im, z.re))
}

/// `z^0 ..= z^m` into `out[..=m]`.
fn powers(z: Complex, out: &mut [Complex]) {
    let mut w = Complex::new(1.0, 0.0);
    for o in out.iter_mut() {
        *o = w;
        w = w * z;
    }
}

/// The powers of `t / |t|` into `phase` and of `|t|` into `modulus`
/// (`phase` all 1 for `t = 0`): the rotation that makes a shift by `t` real.
fn rotation(t: Complex, phase: &mut [Complex], modulus: &mut [Complex]) {
    let r = t.abs();
    let turn = if r > 0.0 {
        t.scale(1.0 / r)
    } else {
        Complex::new(1.0, 0.0)
    };
    powers(turn, phase);
    powers(Complex::new(r, 0.0), modulus);
}

/// The free field of a disk with trace modes `re + i im` (FFT order, `n`
/// values) and director phase `phase`, as its multipole of order
/// [`disk_order`] about its centre at the scale of its radius (module doc;
/// [`super::exterior`]): with `Y_k` the modes and `w = c / zeta`,
/// `phi_loc = sum_{k=1}^{h-1} Y_{-k} w^k`,
/// `chi_loc = sum_{k=1}^{h-1} k Y_{-k} w^(k+2) - Re(Y_1) w - sum_{k=2}^h conj(Y_k) w^k`,
/// so `phi_k = e^{i (k+1) theta} [phi_loc]_k`, `chi_k = e^{i (k-1) theta} [chi_loc]_k`.
/// `out` has length `expansion_len(disk_order(n))`.
pub fn disk_free_field(re: &[f64], im: &[f64], phase: Complex, out: &mut [Complex]) {
    let n = re.len();
    let h = n / 2;
    let q = disk_order(n);
    let mode = |m: usize| Complex::new(re[m], im[m]);
    out.fill(Complex::ZERO);
    let (phi, chi) = out.split_at_mut(q + 1);
    for k in 1..h {
        phi[k] = mode(n - k);
        chi[k + 2] = mode(n - k).scale(k as f64);
    }
    chi[1] = Complex::new(-re[1], 0.0);
    for (k, c) in chi.iter_mut().enumerate().take(h + 1).skip(2) {
        *c = *c - mode(k).conj();
    }
    let (mut rot_phi, mut rot_chi) = (phase, Complex::new(1.0, 0.0));
    for k in 1..=q {
        rot_phi = rot_phi * phase;
        phi[k] = rot_phi * phi[k];
        chi[k] = rot_chi * chi[k];
        rot_chi = rot_chi * phase;
    }
}

/// The Stokeslet of force `force` and the rotlet of torque `torque` of a disk
/// of radius `radius` in a fluid of viscosity `mu`, as a multipole of order 1
/// about its centre (module doc): `phi = -(s/2) F l`,
/// `chi = (s/2) conj(F) l + (i s T / c) (c / (X - a))`,
/// `s = 1/(4 pi mu)`. `out` has length `expansion_len(1)`.
pub fn disk_loads(force: Complex, torque: f64, mu: f64, radius: f64, out: &mut [Complex]) {
    let s = 1.0 / (4.0 * core::f64::consts::PI * mu);
    out[0] = force.scale(-0.5 * s);
    out[1] = Complex::ZERO;
    out[2] = force.conj().scale(0.5 * s);
    out[3] = Complex::new(0.0, s * torque / radius);
}

/// Room for one translated expansion on the stack.
type Scratch = [Complex; expansion_len(MAX_ORDER)];

/// Adds `g` (the translated expansion, order `q`) to the first `q + 1`
/// coefficients of each function of `dst` (order `p >= q`), with (shift)
/// `chi += conj(c2 - c1) phi'` where `shift = conj(c2 - c1) / r2` and
/// `derivative(phi, l)` is `r2 phi'_l` in the new expansion.
fn accumulate(
    g: &mut Scratch,
    q: usize,
    shift: Complex,
    derivative: impl Fn(&[Complex], usize) -> Complex,
    dst: &mut [Complex],
) {
    for l in 0..=q {
        let d = derivative(&g[..=q], l);
        g[q + 1 + l] += shift * d;
    }
    let (phi, chi) = dst.split_at_mut(dst.len() / 2);
    for (d, g) in phi.iter_mut().zip(&g[..=q]) {
        *d += *g;
    }
    for (d, g) in chi.iter_mut().zip(&g[q + 1..2 * q + 2]) {
        *d += *g;
    }
}

/// `r phi'_l` of a multipole: `[l = 1] phi_0 - (l - 1) phi_{l-1}`.
fn multipole_derivative(phi: &[Complex], l: usize) -> Complex {
    match l {
        0 => Complex::ZERO,
        1 => phi[0],
        _ => -phi[l - 1].scale((l - 1) as f64),
    }
}

/// `r phi'_m` of a local expansion: `(m + 1) phi_{m+1}` (zero at `m = p`).
fn local_derivative(phi: &[Complex], m: usize) -> Complex {
    phi.get(m + 1)
        .map_or(Complex::ZERO, |f| f.scale((m + 1) as f64))
}

/// Adds to the multipole `dst` (order `p`, about `to`) the multipole `src`
/// (any order `q`, about `from`), translated (module doc); `b` must reach
/// `p`. The
/// sources of `src` must lie inside `to.scale` of `to.at`, and
/// `|from.at - to.at| + from.scale <= to.scale`, so every power has modulus
/// at most 1.
pub fn multipole_to_multipole(
    b: &Binomials,
    src: &[Complex],
    from: Centre,
    dst: &mut [Complex],
    to: Centre,
    scratch: &mut TranslationScratch,
) {
    let (q, p) = (src.len() / 2 - 1, dst.len() / 2 - 1);
    let s = from.scale / to.scale;
    let t = (from.at - to.at).scale(1.0 / to.scale);
    // rotated so the shift is real: with t = |t| e^{i a},
    // g_l e^{-i l a} = sum_k T[k][l-k] |t|^(l-k) (f_k s^k e^{-i k a}) - f_0 |t|^l / l
    let TranslationScratch {
        up: phase,
        vp: rp,
        g,
        both,
        acc,
    } = scratch;
    rotation(t, &mut phase[..=p], &mut rp[..=p]);
    let (phi, chi) = (&src[..=q], &src[q + 1..]);
    let mut sk = 1.0;
    for k in 1..=q.min(p) {
        sk *= s;
        let back = phase[k].conj();
        let (a, c) = ((phi[k] * back).scale(sk), (chi[k] * back).scale(sk));
        both[k] = [a.re, a.im, c.re, c.im];
    }
    let f0 = [phi[0].re, phi[0].im, chi[0].re, chi[0].im];
    for l in 1..=p {
        let w = -rp[l].re / l as f64;
        for (a, f) in acc.iter_mut().zip(f0) {
            a[l] = w * f;
        }
    }
    // k by k over rows of T (times the powers of |t|), phi and chi
    // together, so the l loop vectorises
    for (k, a) in both.iter().enumerate().take(q.min(p) + 1).skip(1) {
        let row = &b.row(k)[..=p - k];
        for (acc, a) in acc.iter_mut().zip(a) {
            for ((o, t), r) in acc[k..=p].iter_mut().zip(row).zip(&rp[..=p - k]) {
                *o += t * r.re * a;
            }
        }
    }
    (g[0], g[p + 1]) = (phi[0], chi[0]);
    for l in 1..=p {
        g[l] = phase[l] * Complex::new(acc[0][l], acc[1][l]);
        g[p + 1 + l] = phase[l] * Complex::new(acc[2][l], acc[3][l]);
    }
    let shift = (to.at - from.at).conj().scale(1.0 / to.scale);
    accumulate(g, p, shift, multipole_derivative, dst);
}

/// Stack room for the translations, made once and reused for every
/// translation of a run of boxes or disks (every entry a translation reads it
/// has written first, so the result does not depend on what a previous one
/// left).
#[derive(Debug, Clone)]
pub struct TranslationScratch {
    up: Scratch,
    vp: Scratch,
    g: Scratch,
    /// Per function `[Re phi, Im phi, Re chi, Im chi]`, per order: sums.
    acc: [[f64; MAX_ORDER + 1]; 4],
    /// Per `k`, `[Re, Im]` of `phi_k u^k` and of `chi_k u^k`.
    both: [[f64; 4]; MAX_ORDER + 1],
}

impl TranslationScratch {
    /// Zeroed room for orders up to [`MAX_ORDER`].
    pub const fn new() -> Self {
        const Z: Scratch = [Complex::ZERO; expansion_len(MAX_ORDER)];
        TranslationScratch {
            up: Z,
            vp: Z,
            g: Z,
            acc: [[0.0; MAX_ORDER + 1]; 4],
            both: [[0.0; 4]; MAX_ORDER + 1],
        }
    }
}

impl Default for TranslationScratch {
    fn default() -> Self {
        Self::new()
    }
}

/// Adds to the local expansion `dst` (order `p`, about `to`) the multipole
/// `src` (order `p_s`, about `from`), translated at order `q <= p` (module
/// doc: the first `min(q, p_s) + 1` coefficients of each function in, the
/// first `q + 1` out; the error is [`error_bound`]`(q, rho)` at the pair's
/// separation ratio `rho`). The sources of `src` must lie outside
/// `to.scale` of `to.at`, well separated (module doc). A source without
/// logarithmic terms (`phi_0 = chi_0 = 0`, a free field) skips the
/// logarithm.
pub fn multipole_to_local(
    b: &Binomials,
    src: &[Complex],
    from: Centre,
    dst: &mut [Complex],
    to: Centre,
    q: usize,
    scratch: &mut TranslationScratch,
) {
    let ps = src.len() / 2 - 1;
    let qs = q.min(ps);
    let d = to.at - from.at;
    let inv = d.recip();
    let (u, v) = (inv.scale(from.scale), -inv.scale(to.scale));
    let TranslationScratch {
        up, vp, g, both, ..
    } = scratch;
    powers(u, &mut up[..=qs]);
    powers(v, &mut vp[..=q]);
    let (phi, chi) = (&src[..=qs], &src[ps + 1..ps + 2 + qs]);
    let logarithmic = phi[0] != Complex::ZERO || chi[0] != Complex::ZERO;
    let ld = if logarithmic {
        log(d) - Complex::new(0.5, 0.0)
    } else {
        Complex::ZERO
    };
    let (mut g0, mut c0) = (phi[0] * ld, chi[0] * ld);
    for k in 1..=qs {
        let (a, c) = (phi[k] * up[k], chi[k] * up[k]);
        both[k] = [a.re, a.im, c.re, c.im];
        g0 += a;
        c0 += c;
    }
    (g[0], g[q + 1]) = (g0, c0);
    // g_l / v^l for LANES consecutive l at once, phi and chi together: one
    // row block of T against the k-th coefficients of both, summed over k
    // in increasing order
    for l0 in (1..=q).step_by(LANES) {
        let mut acc = [[0.0; LANES]; 4];
        if logarithmic {
            for (x, l) in (l0..l0 + LANES).enumerate() {
                let w = -1.0 / l as f64;
                for (a, f) in acc
                    .iter_mut()
                    .zip([phi[0].re, phi[0].im, chi[0].re, chi[0].im])
                {
                    a[x] = w * f;
                }
            }
        }
        for (k, a) in both.iter().enumerate().take(qs + 1).skip(1) {
            let t = &b.row(k)[l0..l0 + LANES];
            for (acc, a) in acc.iter_mut().zip(a) {
                for x in 0..LANES {
                    acc[x] += t[x] * a;
                }
            }
        }
        for (x, l) in (l0..=q.min(l0 + LANES - 1)).enumerate() {
            g[l] = vp[l] * Complex::new(acc[0][x], acc[1][x]);
            g[q + 1 + l] = vp[l] * Complex::new(acc[2][x], acc[3][x]);
        }
    }
    let shift = d.conj().scale(1.0 / to.scale);
    accumulate(g, q, shift, local_derivative, dst);
}

/// Adds to the local expansion `dst` (about `to`) the local expansion `src`
/// (same order, about `from`), re-expanded (module doc); exact for the
/// polynomial `src` is.
pub fn local_to_local(
    b: &Binomials,
    src: &[Complex],
    from: Centre,
    dst: &mut [Complex],
    to: Centre,
    scratch: &mut TranslationScratch,
) {
    let p = dst.len() / 2 - 1;
    let t = (to.at - from.at).scale(1.0 / from.scale);
    let s = to.scale / from.scale;
    // rotated so the shift is real: with t = |t| e^{i a},
    // g_m e^{i m a} / s^m = sum_k T[m+1][k-m] |t|^(k-m) (f_k e^{i k a})
    let TranslationScratch {
        up: phase,
        vp: rp,
        g,
        both,
        ..
    } = scratch;
    rotation(t, &mut phase[..=p], &mut rp[..=p]);
    let (phi, chi) = src.split_at(p + 1);
    for k in 0..=p {
        let (a, c) = (phi[k] * phase[k], chi[k] * phase[k]);
        both[k] = [a.re, a.im, c.re, c.im];
    }
    let mut sm = 1.0;
    for m in 0..=p {
        // phi and chi together, k in increasing order
        let mut acc = [0.0; 4];
        let row = &b.row(m + 1)[..=p - m];
        for ((t, r), f) in row.iter().zip(&rp[..=p - m]).zip(&both[m..=p]) {
            let w = t * r.re;
            for (a, f) in acc.iter_mut().zip(f) {
                *a += w * f;
            }
        }
        let back = phase[m].conj().scale(sm);
        g[m] = back * Complex::new(acc[0], acc[1]);
        g[p + 1 + m] = back * Complex::new(acc[2], acc[3]);
        sm *= s;
    }
    let shift = (to.at - from.at).conj().scale(1.0 / to.scale);
    accumulate(g, p, shift, local_derivative, dst);
}

/// The velocities at `L` points `x` of the local expansion `local` about
/// `centre` (module doc), by Horner's rule: `f = phi(y)`, `df = phi'(y)`,
/// `g = chi(y)`, `U = f - y conj(df) - conj(g)`. The `L` recurrences run on
/// separate real and imaginary arrays so they vectorise, with the operations
/// of `Complex` arithmetic: each point's value does not depend on `L`.
pub fn local_velocities<const L: usize>(
    local: &[Complex],
    centre: Centre,
    x: [Complex; L],
) -> [Complex; L] {
    let p = local.len() / 2 - 1;
    let inv = 1.0 / centre.scale;
    let y = x.map(|x| (x - centre.at).scale(inv));
    let (yr, yi) = (y.map(|y| y.re), y.map(|y| y.im));
    let (phi, chi) = local.split_at(p + 1);
    let (mut fr, mut fi) = ([phi[p].re; L], [phi[p].im; L]);
    let (mut dr, mut di) = ([0.0; L], [0.0; L]);
    let (mut gr, mut gi) = ([chi[p].re; L], [chi[p].im; L]);
    for k in (0..p).rev() {
        let (a, c) = (phi[k], chi[k]);
        for l in 0..L {
            (dr[l], di[l]) = (
                (dr[l] * yr[l] - di[l] * yi[l]) + fr[l],
                (dr[l] * yi[l] + di[l] * yr[l]) + fi[l],
            );
            (fr[l], fi[l]) = (
                (fr[l] * yr[l] - fi[l] * yi[l]) + a.re,
                (fr[l] * yi[l] + fi[l] * yr[l]) + a.im,
            );
            (gr[l], gi[l]) = (
                (gr[l] * yr[l] - gi[l] * yi[l]) + c.re,
                (gr[l] * yi[l] + gi[l] * yr[l]) + c.im,
            );
        }
    }
    core::array::from_fn(|l| {
        let (f, df, g) = (
            Complex::new(fr[l], fi[l]),
            Complex::new(dr[l], di[l]),
            Complex::new(gr[l], gi[l]),
        );
        f - y[l] * df.conj() - g.conj()
    })
}

/// [`local_velocities`] at one point.
pub fn local_velocity(local: &[Complex], centre: Centre, x: Complex) -> Complex {
    local_velocities(local, centre, [x])[0]
}

/// The velocity at `x` (outside the sources) of the multipole `m` about
/// `centre`: with `z = X - c`, `u = r / z`,
/// `U = phi - (z / conj(z)) conj(z phi') - conj(chi)`,
/// `z phi' = phi_0 - sum_k k phi_k u^k`.
pub fn multipole_velocity(m: &[Complex], centre: Centre, x: Complex) -> Complex {
    let p = m.len() / 2 - 1;
    let z = x - centre.at;
    let u = z.recip().scale(centre.scale);
    let (phi, chi) = m.split_at(p + 1);
    let l = log(z) - Complex::new(0.5, 0.0);
    let (mut f, mut zdf, mut g) = (phi[0] * l, phi[0], chi[0] * l);
    let mut uk = Complex::new(1.0, 0.0);
    for k in 1..=p {
        uk = uk * u;
        f += phi[k] * uk;
        zdf = zdf - (phi[k] * uk).scale(k as f64);
        g += chi[k] * uk;
    }
    f - z * z.conj().recip() * zdf.conj() - g.conj()
}

#[cfg(test)]
mod tests {
    use super::super::exterior::{exterior_velocity, horner_len, horner_table};
    use super::super::singularity::{rotlet, stokeslet};
    use super::*;
    use alloc::vec;

    /// A trace of `n` modes with decaying, irregular coefficients.
    fn modes(n: usize, seed: f64) -> (Vec<f64>, Vec<f64>) {
        let decay = |m: usize| libm::pow(0.7, m.min(n - m) as f64);
        let re = (0..n)
            .map(|m| libm::sin(seed + 1.3 * m as f64) * decay(m))
            .collect();
        let im = (0..n)
            .map(|m| libm::cos(seed * 2.0 + m as f64) * decay(m))
            .collect();
        (re, im)
    }

    /// A disk: centre, phase, radius, trace modes, force, torque.
    struct Source {
        a: Complex,
        phase: Complex,
        c: f64,
        re: Vec<f64>,
        im: Vec<f64>,
        force: Complex,
        torque: f64,
    }

    const MU: f64 = 0.7;

    impl Source {
        fn direct(&self, x: Complex) -> Complex {
            let mut table = vec![Complex::ZERO; horner_len(self.re.len())];
            horner_table(&self.re, &self.im, &mut table);
            let z = (self.phase.conj() * (x - self.a)).scale(1.0 / self.c);
            let zeta = x - self.a;
            self.phase * exterior_velocity(&table, z)
                + stokeslet(self.force, MU, zeta)
                + rotlet(self.torque, MU, zeta)
        }

        /// Free field and loads as one multipole of order `q` about the centre.
        fn own(&self, q: usize) -> (Vec<Complex>, Centre) {
            let n = self.re.len();
            let at = Centre {
                at: self.a,
                scale: self.c,
            };
            let mut free = vec![Complex::ZERO; expansion_len(disk_order(n))];
            disk_free_field(&self.re, &self.im, self.phase, &mut free);
            let mut loads = vec![Complex::ZERO; expansion_len(1)];
            disk_loads(self.force, self.torque, MU, self.c, &mut loads);
            let mut out = vec![Complex::ZERO; expansion_len(q)];
            let b = Binomials::new(q).unwrap();
            // a translation onto its own centre is the identity
            multipole_to_multipole(&b, &free, at, &mut out, at, &mut TranslationScratch::new());
            multipole_to_multipole(&b, &loads, at, &mut out, at, &mut TranslationScratch::new());
            (out, at)
        }
    }

    /// Disks of radius 1.25 scattered in a circle of radius `spread` about
    /// `centre`, at least 2.6 apart.
    fn cluster(centre: Complex, spread: f64, count: usize, n: usize) -> Vec<Source> {
        let mut out: Vec<Source> = Vec::new();
        let mut k = 0;
        while out.len() < count {
            k += 1;
            let t = 2.399963 * k as f64;
            let r = (spread - 1.25) * libm::sqrt((k % 97) as f64 / 97.0);
            let a = centre + Complex::expi(t).scale(r);
            if out.iter().any(|s| (s.a - a).abs() < 2.6) {
                continue;
            }
            let (re, im) = modes(n, 0.1 * k as f64);
            out.push(Source {
                a,
                phase: Complex::expi(0.7 * k as f64),
                c: 1.25,
                re,
                im,
                force: Complex::new(libm::sin(k as f64), libm::cos(3.0 * k as f64)),
                torque: libm::sin(5.0 * k as f64),
            });
        }
        out
    }

    #[test]
    fn a_disks_own_multipole_is_its_field_exactly() {
        for n in [8, 16, 32] {
            let (re, im) = modes(n, 0.4);
            let s = Source {
                a: Complex::new(3.0e5, -7.0e5),
                phase: Complex::expi(2.1),
                c: 1.25,
                re,
                im,
                force: Complex::new(0.3, -1.1),
                torque: 0.8,
            };
            let (m, at) = s.own(disk_order(n));
            for x in [
                Complex::new(1.26, 0.0),
                Complex::new(-0.9, 2.0),
                Complex::new(40.0, 3.0),
            ] {
                let x = x + s.a;
                let (got, want) = (multipole_velocity(&m, at, x), s.direct(x));
                assert!(
                    (got - want).abs() < 1e-13 * (1.0 + want.abs()),
                    "n {n} at {x:?}: {got:?} vs {want:?}"
                );
            }
        }
    }

    #[test]
    fn multipole_to_multipole_converges_as_the_bound_says() {
        let n = 16;
        let box_centre = Complex::new(-2.0e3, 5.0e2);
        let disks = cluster(box_centre, 12.0, 12, n);
        let q = disk_order(n);
        for p in [4, 10, 20, 40] {
            let b = Binomials::new(p).unwrap();
            let to = Centre {
                at: box_centre,
                scale: 12.0,
            };
            let mut m = vec![Complex::ZERO; expansion_len(p)];
            let mut strength = 0.0;
            for s in &disks {
                let (own, at) = s.own(q);
                strength += own.iter().map(|c| c.abs()).sum::<f64>();
                multipole_to_multipole(&b, &own, at, &mut m, to, &mut TranslationScratch::new());
            }
            // targets at distance 12 / THETA: the criterion's edge for a point
            for k in 0..16 {
                let x = box_centre + Complex::expi(0.4 * k as f64).scale(12.0 / THETA);
                let want: Complex = disks.iter().fold(Complex::ZERO, |u, s| u + s.direct(x));
                let err = (multipole_velocity(&m, to, x) - want).abs();
                assert!(
                    err <= strength * error_bound(p, THETA) + 1e-13 * want.abs(),
                    "p {p}: {err:e} vs {:e}",
                    strength * error_bound(p, THETA)
                );
            }
        }
    }

    #[test]
    fn far_field_through_local_expansions_meets_the_bound() {
        // Two source boxes M2M'd into a parent; their parent's multipole to a
        // target box's local expansion at the criterion's edge; then L2L to
        // two children and evaluation at points inside them.
        let n = 16;
        let q = disk_order(n);
        let rs = 10.0;
        let rt = 8.0;
        let cs = Complex::new(7.0e5, -3.0e5);
        let ct = cs + Complex::expi(0.8).scale((rs + rt) / THETA);
        let disks = cluster(cs, rs, 10, n);
        for p in [3, 8, 16, 30, 45] {
            let b = Binomials::new(p).unwrap();
            let from = Centre { at: cs, scale: rs };
            let mut m = vec![Complex::ZERO; expansion_len(p)];
            let mut strength = 0.0;
            for s in &disks {
                let (own, at) = s.own(q);
                strength += own.iter().map(|c| c.abs()).sum::<f64>();
                multipole_to_multipole(&b, &own, at, &mut m, from, &mut TranslationScratch::new());
            }
            let to = Centre { at: ct, scale: rt };
            let mut local = vec![Complex::ZERO; expansion_len(p)];
            multipole_to_local(
                &b,
                &m,
                from,
                &mut local,
                to,
                p,
                &mut TranslationScratch::new(),
            );
            for (k, off) in [Complex::new(4.0, 3.0), Complex::new(-3.5, -4.0)]
                .into_iter()
                .enumerate()
            {
                let child = Centre {
                    at: ct + off,
                    scale: rt - off.abs(),
                };
                let mut lc = vec![Complex::ZERO; expansion_len(p)];
                local_to_local(
                    &b,
                    &local,
                    to,
                    &mut lc,
                    child,
                    &mut TranslationScratch::new(),
                );
                for j in 0..8 {
                    let x = child.at + Complex::expi(j as f64 + k as f64).scale(child.scale);
                    let want: Complex = disks.iter().fold(Complex::ZERO, |u, s| u + s.direct(x));
                    let err = (local_velocity(&lc, child, x) - want).abs();
                    let bound = strength * error_bound(p, THETA) + 1e-13 * want.abs();
                    assert!(err <= bound, "p {p}: {err:e} vs {bound:e}");
                    if p == 45 {
                        assert!(err <= 1e-13 * want.abs(), "p 45: {err:e} of {want:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_far_pair_at_its_own_order_meets_the_bound() {
        // an order-45 multipole translated at the least order `q` whose
        // reach covers the pair's ratio `rho = (r_s + r_t) / d`, from well
        // inside the criterion to its edge; one scratch for all pairs
        let n = 16;
        let (rs, rt, p) = (10.0, 8.0, 45);
        let cs = Complex::new(-2.0e5, 4.0e5);
        let disks = cluster(cs, rs, 10, n);
        let b = Binomials::new(p).unwrap();
        let from = Centre { at: cs, scale: rs };
        let mut m = vec![Complex::ZERO; expansion_len(p)];
        let mut strength = 0.0;
        for s in &disks {
            let (own, at) = s.own(disk_order(n));
            strength += own.iter().map(|c| c.abs()).sum::<f64>();
            multipole_to_multipole(&b, &own, at, &mut m, from, &mut TranslationScratch::new());
        }
        let mut scratch = TranslationScratch::new();
        for tol in [1e-2, 1e-6, 1e-10] {
            for rho in [0.1, 0.25, 0.4, THETA] {
                let q = (1..=p).find(|&q| rho <= reach(q, tol)).unwrap();
                assert!(q < order_for(tol, THETA).unwrap() || rho == THETA);
                let to = Centre {
                    at: cs + Complex::expi(2.3).scale((rs + rt) / rho),
                    scale: rt,
                };
                let mut local = vec![Complex::ZERO; expansion_len(p)];
                multipole_to_local(&b, &m, from, &mut local, to, q, &mut scratch);
                for j in 0..8 {
                    let x = to.at + Complex::expi(0.7 * j as f64).scale(rt);
                    let want: Complex = disks.iter().fold(Complex::ZERO, |u, s| u + s.direct(x));
                    let err = (local_velocity(&local, to, x) - want).abs();
                    let bound = strength * tol + 1e-13 * want.abs();
                    assert!(
                        err <= bound,
                        "tol {tol:e}, rho {rho}, q {q}: {err:e} vs {bound:e}"
                    );
                }
            }
        }
    }

    /// A velocity field.
    type Field<'a> = dyn Fn(Complex) -> Complex + 'a;

    #[test]
    fn a_disks_own_multipole_to_a_neighbours_local_meets_the_bound() {
        // the near pairs of the tree: a disk's own multipole (order 9, with
        // and without its Stokeslet and rotlet, the logarithmic terms)
        // straight into a local expansion about a disk of another radius at
        // ratio `rho = (c_s + c_t) / d`, at the least order that reaches
        // `rho`, below and above the source's order
        let n = 16;
        let [s] = <[Source; 1]>::try_from(cluster(Complex::new(3.0e4, -2.0e4), 1.25, 1, n))
            .ok()
            .unwrap();
        let (own, from) = s.own(disk_order(n));
        let mut free = vec![Complex::ZERO; expansion_len(disk_order(n))];
        disk_free_field(&s.re, &s.im, s.phase, &mut free);
        let free_direct = |x: Complex| {
            let mut table = vec![Complex::ZERO; horner_len(n)];
            horner_table(&s.re, &s.im, &mut table);
            s.phase * exterior_velocity(&table, (s.phase.conj() * (x - s.a)).scale(1.0 / s.c))
        };
        let ct = 0.9;
        let mut scratch = TranslationScratch::new();
        for tol in [1e-2, 1e-6, 1e-10] {
            let p = order_for(tol, 0.6).unwrap();
            let b = Binomials::new(p).unwrap();
            for rho in [0.1, 0.25, 0.4, 0.5] {
                let q = (1..=p).find(|&q| rho <= reach(q, tol)).unwrap();
                let to = Centre {
                    at: s.a + Complex::expi(-1.1).scale((s.c + ct) / rho),
                    scale: ct,
                };
                let cases: [(&[Complex], &Field<'_>); 2] =
                    [(&own, &|x| s.direct(x)), (&free, &free_direct)];
                for (src, direct) in cases {
                    let strength = src.iter().map(|c| c.abs()).sum::<f64>();
                    let mut local = vec![Complex::ZERO; expansion_len(p)];
                    multipole_to_local(&b, src, from, &mut local, to, q, &mut scratch);
                    let x: [Complex; 16] =
                        core::array::from_fn(|j| to.at + Complex::expi(0.4 * j as f64).scale(ct));
                    for (x, got) in x.iter().zip(local_velocities(&local, to, x)) {
                        let want = direct(*x);
                        assert_eq!(got, local_velocity(&local, to, *x));
                        let err = (got - want).abs();
                        let bound = strength * tol + 1e-13 * want.abs();
                        assert!(
                            err <= bound,
                            "tol {tol:e}, rho {rho}, q {q}: {err:e} vs {bound:e}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn scales_from_a_cluster_to_ten_thousand_disks_across() {
        // a small cluster M2M'd up through boxes doubling to 3e4 nm (some
        // 10^4 disks across) near coordinates 1e6, across to a box of that
        // size (M2L), and down to a small box (L2L): every power stays at
        // most 1 and the field is the direct one to the order's accuracy
        let n = 16;
        let q = disk_order(n);
        let p = order_for(1e-13, THETA).unwrap();
        let b = Binomials::new(p).unwrap();
        let base = Complex::new(-1.0e6, 9.0e5);
        let disks = cluster(base, 10.0, 6, n);
        let mut at = Centre {
            at: base,
            scale: 10.0,
        };
        let mut m = vec![Complex::ZERO; expansion_len(p)];
        for s in &disks {
            let (own, c) = s.own(q);
            multipole_to_multipole(&b, &own, c, &mut m, at, &mut TranslationScratch::new());
        }
        while at.scale < 3.0e4 {
            let up = Centre {
                at: at.at + Complex::new(0.5, -0.5).scale(at.scale),
                scale: 2.0 * at.scale,
            };
            let mut next = vec![Complex::ZERO; expansion_len(p)];
            multipole_to_multipole(&b, &m, at, &mut next, up, &mut TranslationScratch::new());
            (m, at) = (next, up);
        }
        let mut to = Centre {
            at: at.at + Complex::expi(2.0).scale(4.0 * at.scale / THETA),
            scale: at.scale,
        };
        let mut local = vec![Complex::ZERO; expansion_len(p)];
        multipole_to_local(
            &b,
            &m,
            at,
            &mut local,
            to,
            p,
            &mut TranslationScratch::new(),
        );
        while to.scale > 10.0 {
            let down = Centre {
                at: to.at + Complex::new(-0.3, 0.4).scale(to.scale),
                scale: 0.5 * to.scale,
            };
            let mut next = vec![Complex::ZERO; expansion_len(p)];
            local_to_local(
                &b,
                &local,
                to,
                &mut next,
                down,
                &mut TranslationScratch::new(),
            );
            (local, to) = (next, down);
        }
        for k in 0..8 {
            let x = to.at + Complex::expi(0.8 * k as f64).scale(to.scale);
            let want: Complex = disks.iter().fold(Complex::ZERO, |u, s| u + s.direct(x));
            let got = local_velocity(&local, to, x);
            assert!(got.re.is_finite() && got.im.is_finite());
            assert!(
                (got - want).abs() <= 1e-12 * want.abs(),
                "{got:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn order_follows_the_tolerance() {
        assert_eq!(order_for(1e-16, THETA), Ok(63));
        for tol in [1e-2, 1e-6, 1e-10, 1e-13] {
            let p = order_for(tol, THETA).unwrap();
            assert!(error_bound(p, THETA) <= tol && error_bound(p - 1, THETA) > tol);
        }
        for (q, tol) in [(3, 1e-2), (14, 1e-2), (20, 1e-6), (50, 1e-13)] {
            let r = reach(q, tol);
            assert!(r > 0.0 && r < 1.0);
            assert!(error_bound(q, r) <= tol && error_bound(q, r * (1.0 + 1e-12)) > tol);
            assert!(reach(q + 1, tol) > r);
        }
        for bad in [0.0, 1.0, f64::NAN, 1e-17] {
            assert!(matches!(
                order_for(bad, THETA),
                Err(Error::InvalidParameter { .. })
            ));
        }
    }

    #[test]
    fn binomials_by_pascal() {
        let b = Binomials::new(10).unwrap();
        assert_eq!(b.row(3)[2], 6.0); // C(4, 2)
        assert_eq!(b.row(1)[7], 1.0);
        assert_eq!(b.row(0)[3], 0.0);
        assert_eq!(b.row(5)[5], 126.0); // C(9, 5)
        assert_eq!(Binomials::footprint(10).unwrap().bytes, 12 * 15 * 8);
    }
}
