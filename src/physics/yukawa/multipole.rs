//! Multipole and local expansions of the screened kernel and their
//! translations (Graf's addition theorem), for the hierarchical operator.
//!
//! An expansion of order `p` about a centre `b` with normalisation radius `R`
//! (`X = R/rho`) is a real field given by complex coefficients `C_k`,
//! `k = 0..=p` (`C_{-k} = conj C_k`), lab angle `phi` about `b`:
//!
//! ```text
//! multipole (exterior):  u(x) = sum_{k=-p}^{p} C_k K_k(r/rho)/K_k(X) e^{i k phi},   r >= R,
//! local (regular):       u(x) = sum_{k=-p}^{p} C_k I_k(r/rho)/I_k(X) e^{i k phi},   r <= R.
//! ```
//!
//! Normalised so, the coefficients are the Fourier coefficients of the field
//! on the circle `r = R`: they are of the size of the field whatever `rho/c`
//! and the box size (no `K_k` or `I_k` is ever formed, [`super::ladder`]). A
//! disk's own field (exterior basis of [`super::basis`], real layout `w`,
//! director `theta`) is the multipole about its centre with `R = c` and
//! `C_n = W_n e^{-i n theta}` ([`disk_coefficients`]).
//!
//! Graf's addition theorem (DLMF §10.44(ii); `I_{-m} = I_m`,
//! `K_{-m} = K_m`), for centres `a` (source) and `b` (target):
//!
//! ```text
//! K->K (M2M), |x-b| > |a-b|:  K_n(|x-a|) e^{in phi_a} = sum_k I_{n-k}(|a-b|) e^{i(n-k) arg(a-b)} K_k(|x-b|) e^{ik phi_b}
//! K->I (M2L), |x-b| < |b-a|:  K_n(|x-a|) e^{in phi_a} = sum_k (-1)^k K_{n-k}(|b-a|) e^{i(n-k) arg(b-a)} I_k(|x-b|) e^{ik phi_b}
//! I->I (L2L), any x:          I_n(|x-a|) e^{in phi_a} = sum_k I_{n-k}(|b-a|) e^{i(n-k) arg(b-a)} I_k(|x-b|) e^{ik phi_b}
//! ```
//!
//! (arguments in units of `rho`; the `K->I` form is the one of
//! [`super::translation`]). With the normalisations above each is
//!
//! ```text
//! D_k = s^k S_k e^{-ik gamma} sum_{n=-p_in}^{p_in} C_n F_{|n-k|} e^{in gamma} / B_{|n|},
//! ```
//!
//! `B_n` the source's normaliser (`K_n(X_a)` or `I_n(X_a)`), `S_k` the
//! target's (`K_k(X_b)` or `I_k(X_b)`), `F` the shift function (`I` or `K`
//! at `|a-b|/rho`), `gamma` the angle of the shift and `s = -1` for `K->I`.
//! When the normalisers and `F_0` are normal doubles within `e^{+-230}` and
//! no `F_j` exceeds `e^{230}` (arguments and orders of the boxes that are
//! not dropped out) the sum is a plain Toeplitz-like product,
//! `S_k sum_n (C_n / B_n) F_{|n-k|}`: an `F_j` that underflows (a short
//! `I`-shift) multiplies `S_k / B_n <= e^{460}`, so its terms are below
//! `e^{-240}` of the coefficients wherever it loses digits (below
//! `e^{-700}`); the plain path is exact there to round-off. Otherwise each
//! term is walked outward from the diagonal `n = k` (where `F_0` sits) by
//! ratios as a [`super::ladder::Product`], one exponential per row, so no
//! factor can overflow.
//!
//! Truncation (the analysis that picks `p`): for source and target circles
//! with `R_s + R_t <= theta d`, `d` the distance of the centres, the term
//! `(n, k)` of the `K->I` series is bounded by `binom(n+k, k) (R_s/d)^n
//! (R_t/d)^k` times the largest source coefficient (since `x^n K_n(x)`
//! decreases and `I_k(y)/I_k(Y) <= (y/Y)^k` for `y <= Y`: screening only
//! makes the terms smaller than Laplace's), so the terms dropped by a
//! truncation at order `p` in either index sum to at most
//! `sum_{L > p} theta^L = theta^{p+1}/(1 - theta)`. [`order`] takes the
//! smallest `p` with this below the tolerance; the same bound holds for the
//! `K->K` and `I->I` shifts into a circle that contains the evaluation
//! points. The tests check the bound against direct evaluation.

use super::ladder::{extend, fill, Kind, Product};
use crate::numerics::geometry::fourier::complex_mode;
use crate::numerics::special::k0_k1;

/// The expansion order `p` for tolerance `tol` and separation ratio `theta`
/// (module doc): the smallest `p` with `theta^{p+1}/(1 - theta) <= tol`.
pub fn order(tol: f64, theta: f64) -> usize {
    let p = libm::ceil(libm::log(tol * (1.0 - theta)) / libm::log(theta)) - 1.0;
    p.max(1.0) as usize
}

/// The orders of [`order`] for `tol` as a table: `reach[q - 1]` is the
/// square of the largest double `theta` with `order(tol, theta) <= q`,
/// `q = 1..=reach.len()`, so that the order of a pair of squared ratio `t`
/// is [`table_order`]`(reach, t)`, without a logarithm. Found by bisection
/// on the bits of the doubles in `[0, 1)` (ordered as the doubles; `order`
/// is 1 at 0 and grows without bound towards 1): exact to the last bit,
/// deterministic.
pub fn order_table(tol: f64, reach: &mut [f64]) {
    for (q, r) in (1..).zip(reach.iter_mut()) {
        let (mut lo, mut hi) = (0u64, 1.0f64.to_bits());
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            match order(tol, f64::from_bits(mid)) <= q {
                true => lo = mid,
                false => hi = mid,
            }
        }
        let theta = f64::from_bits(lo);
        *r = theta * theta;
    }
}

/// The order of a pair of squared separation ratio `ratio2` from the table
/// of [`order_table`]: `order(tol, sqrt(ratio2))`, at most
/// `reach.len() + 1`.
pub fn table_order(reach: &[f64], ratio2: f64) -> usize {
    1 + reach.partition_point(|&r| r < ratio2)
}

/// The translation kinds (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Translation {
    /// Multipole to multipole (`K -> K`), also a disk's field to a box's multipole.
    MultipoleToMultipole,
    /// Multipole to local (`K -> I`).
    MultipoleToLocal,
    /// Local to local (`I -> I`), also a box's local expansion to a disk's circle.
    LocalToLocal,
}

impl Translation {
    /// The kind of the source's and of the shift's radial functions.
    fn kinds(self) -> (Kind, Kind) {
        match self {
            Translation::MultipoleToMultipole => (Kind::Exterior, Kind::Regular),
            Translation::MultipoleToLocal => (Kind::Exterior, Kind::Exterior),
            Translation::LocalToLocal => (Kind::Regular, Kind::Regular),
        }
    }
}

/// The source of a translation: its centre, and its normaliser's ladder
/// `ln B_n(X)`, `B_{n+1}/B_n` and `B_n` itself (`exp` of the logarithm,
/// [`super::ladder::values`]; read only where it is a normal double) for
/// `n = 0..=p_in` ([`super::ladder::fill`]).
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    pub center: [f64; 2],
    pub ln: &'a [f64],
    pub ratio: &'a [f64],
    pub value: &'a [f64],
}

/// Scratch values of [`translate`] from order `p_in` to order `p_out`.
pub fn translate_scratch(p_in: usize, p_out: usize) -> usize {
    2 * (p_in + 1) + (p_out + 1) + 2 * (p_in + p_out + 1) + p_out
}

/// Bound on `|ln|` of each factor of a term computed as plain doubles: a
/// product of three such factors stays within `e^{+-690}`.
const PLAIN: f64 = 230.0;

/// Rows of the plain product of [`translate`] summed together (one AVX2
/// register).
const LANES: usize = 4;

/// Whether `|l| <= PLAIN`.
fn within(l: f64) -> bool {
    l.abs() <= PLAIN
}

/// Whether the normalisers of the terms — source `exp(ln B_n)`, target
/// `exp(ln S_k)` — are normal doubles within `e^{+-PLAIN}`. A ladder's
/// logarithms are monotone in the order (`ln K_n` sums logarithms of ratios
/// `>= 1`, `ln I_n` of ratios `<= 1`, [`super::ladder`]; a NaN reaches the
/// last entry), so its first and last entries decide.
fn plain_normalisers(source_ln: &[f64], target_ln: &[f64]) -> bool {
    let ends = |ln: &[f64]| within(ln[0]) && within(ln[ln.len() - 1]);
    ends(source_ln) && ends(target_ln)
}

/// Whether the normalisers ([`plain_normalisers`]) and the shift function's
/// `F_0` are normal doubles within `e^{+-PLAIN}` and every `F_j` (monotone
/// in `j`, from `ln F_0` and its ratios; exact zeros for a shift `d = 0`)
/// is below `e^{PLAIN}` (module doc: those that underflow do not matter);
/// then fills `f_val[j] = F_j`.
pub(super) fn plain(
    source_ln: &[f64],
    target_ln: &[f64],
    f0_ln: f64,
    f_ratio: &[f64],
    f_val: &mut [f64],
) -> bool {
    if !(plain_normalisers(source_ln, target_ln) && within(f0_ln)) {
        return false;
    }
    let mut f = libm::exp(f0_ln);
    for (v, r) in f_val
        .iter_mut()
        .zip(core::iter::once(&1.0).chain(f_ratio.iter()))
    {
        f *= r;
        *v = f;
    }
    below_plain(f_val)
}

/// `e^{PLAIN}` and `e^{-PLAIN}` (the doubles nearest; their logarithms
/// are `+-PLAIN` exactly).
const EXP_PLAIN: f64 = 7.722018499983836e99;
const EXP_MINUS_PLAIN: f64 = 1.2949981925089835e-100;

/// Whether the last (largest) of the shift values is at most `e^{PLAIN}`:
/// 0 (an underflow, or a shift by zero) passes; inf and NaN fail.
fn below_plain(f_val: &[f64]) -> bool {
    f_val[f_val.len() - 1] <= EXP_PLAIN
}

/// The shift function `F_j` of a translation at `x = d/rho`: for the plain
/// product ([`plain`]) fills `f_val[j] = F_j`, `j = 0..f_val.len()`, and
/// returns true; otherwise fills `f_ln[0] = ln F_0` and the ratios
/// `f_ratio[j] = F_{j+1}/F_j` for the walked terms and returns false.
/// `K_j(x)` (`x > 0`) comes from `K_0`, `K_1` (plain when `K_0` lies
/// within `e^{+-PLAIN}`) and the upward recurrence `K_{j+1} = K_{j-1} +
/// (2j/x) K_j` (stable: `K` is the dominant solution upward; no
/// logarithm, no division); `I_j` from its ratios
/// ([`super::ladder::fill`]).
fn shift(
    kind: Kind,
    x: f64,
    source_ln: &[f64],
    target_ln: &[f64],
    f_ln: &mut [f64],
    f_ratio: &mut [f64],
    f_val: &mut [f64],
) -> bool {
    if kind == Kind::Exterior && plain_normalisers(source_ln, target_ln) {
        let (mut prev, mut f) = k0_k1(x);
        if (EXP_MINUS_PLAIN..=EXP_PLAIN).contains(&prev) {
            let two_over_x = 2.0 / x;
            f_val[0] = prev;
            for (j, v) in (1..).zip(f_val[1..].iter_mut()) {
                *v = f;
                (prev, f) = (f, prev + j as f64 * two_over_x * f);
            }
            if below_plain(f_val) {
                return true;
            }
        }
    }
    fill(kind, x, &mut f_ln[..1], f_ratio);
    plain(source_ln, target_ln, f_ln[0], f_ratio, f_val)
}

/// `values[at..at + LANES]`.
#[inline(always)]
fn lanes_at(values: &[f64], at: usize) -> &[f64; LANES] {
    values[at..]
        .first_chunk()
        .expect("the rows of the plain product lie inside the ladder")
}

/// Adds to `out` (`D_k`, `k = 0..=p_out`, complex interleaved) the
/// translation `kind` of the expansion `src` (`C_n`, `n = 0..=p_in`) about
/// `source` into an expansion about `center` with normaliser
/// `ln S_k = target_ln[k]`, `S_k = target_value[k]` (module doc). `scratch`
/// has at least [`translate_scratch`] values.
#[allow(clippy::too_many_arguments)]
pub fn translate(
    kind: Translation,
    src: &[f64],
    source: &Source,
    center: [f64; 2],
    target_ln: &[f64],
    target_value: &[f64],
    rho: f64,
    scratch: &mut [f64],
    out: &mut [f64],
) {
    let p_in = src.len() / 2 - 1;
    let p_out = out.len() / 2 - 1;
    let (_, shift_kind) = kind.kinds();
    // The shift vector: a - b for K -> K, b - a otherwise.
    let (mut dx, mut dy) = (center[0] - source.center[0], center[1] - source.center[1]);
    if kind == Translation::MultipoleToMultipole {
        (dx, dy) = (-dx, -dy);
    }
    let d = libm::hypot(dx, dy);
    let gamma = if d > 0.0 {
        [dx / d, dy / d]
    } else {
        [1.0, 0.0]
    };
    let (g, rest) = scratch.split_at_mut(2 * (p_in + 1));
    let (f_ln, rest) = rest.split_at_mut(p_out + 1);
    let (f_ratio, rest) = rest.split_at_mut(p_in + p_out + 1);
    // G_n = C_n e^{i n gamma}
    let mut e = [1.0, 0.0];
    for n in 0..=p_in {
        let (cr, ci) = (src[2 * n], src[2 * n + 1]);
        g[2 * n] = cr * e[0] - ci * e[1];
        g[2 * n + 1] = cr * e[1] + ci * e[0];
        e = [
            e[0] * gamma[0] - e[1] * gamma[1],
            e[0] * gamma[1] + e[1] * gamma[0],
        ];
    }
    let alternate = kind == Translation::MultipoleToLocal;
    // e^{-i k gamma}, with (-1)^k folded in for K -> I.
    let step = match alternate {
        true => [-gamma[0], gamma[1]],
        false => [gamma[0], -gamma[1]],
    };
    let sym = &mut rest[..p_in + 2 * p_out + 1];
    let (mirror, f_val) = sym.split_at_mut(p_out);
    // The shift values; ln F_0 and the ratios when walked (the other
    // logarithms only then).
    if shift(
        shift_kind,
        d / rho,
        source.ln,
        target_ln,
        f_ln,
        f_ratio,
        f_val,
    ) {
        // F_{|j|} for j = -p_out..=p_in + p_out.
        for (m, f) in mirror.iter_mut().rev().zip(&f_val[1..]) {
            *m = *f;
        }
        let sym = &*sym;
        let f_val = &sym[p_out..];
        // Every factor is a normal double: D_k = S_k e^{-ik gamma} sum_n G_n T_n F_{|n-k|}.
        for (gn, b) in g.chunks_mut(2).zip(source.value) {
            gn[0] /= b;
            gn[1] /= b;
        }
        let (g0, gs) = g.split_at(2);
        // Row k: S_k sum_n (...), n = 1..=p_in: G_n (F_{|n-k|} + F_{n+k}) and
        // conj(G_n) terms (`sym`: F_{|j|} at `p_out + j`), each row's sum
        // over n in increasing order; LANES rows at once, the remainder
        // one by one (the same sums).
        let (mut sr, mut si) = ([0.0; LANES], [0.0; LANES]);
        let mut phase = [1.0, 0.0];
        let mut k0 = 0;
        while k0 <= p_out {
            let lanes = LANES.min(p_out + 1 - k0);
            if lanes == LANES {
                for x in 0..LANES {
                    sr[x] = g0[0] * f_val[k0 + x];
                    si[x] = g0[1] * f_val[k0 + x];
                }
                for (n, gn) in (1..).zip(gs.chunks_exact(2)) {
                    // F_{|n-k|} for k = k0 + LANES - 1 down to k0, F_{n+k} up.
                    let fd = lanes_at(sym, p_out + n - k0 - (LANES - 1));
                    let fs = lanes_at(f_val, k0 + n);
                    for x in 0..LANES {
                        let f = fd[LANES - 1 - x];
                        sr[x] += gn[0] * (f + fs[x]);
                        si[x] += gn[1] * (f - fs[x]);
                    }
                }
            } else {
                for (k, (r, i)) in (k0..=p_out).zip(sr.iter_mut().zip(&mut si)) {
                    (*r, *i) = (g0[0] * f_val[k], g0[1] * f_val[k]);
                    let toeplitz = &sym[p_out + 1 - k..p_out + 1 - k + p_in];
                    let hankel = &f_val[k + 1..k + 1 + p_in];
                    for ((gn, fd), fs) in gs.chunks_exact(2).zip(toeplitz).zip(hankel) {
                        *r += gn[0] * (fd + fs);
                        *i += gn[1] * (fd - fs);
                    }
                }
            }
            for (k, (&r, &i)) in (k0..k0 + lanes).zip(sr.iter().zip(&si)) {
                let sk = target_value[k];
                out[2 * k] += sk * (phase[0] * r - phase[1] * i);
                out[2 * k + 1] += sk * (phase[0] * i + phase[1] * r);
                phase = [
                    phase[0] * step[0] - phase[1] * step[1],
                    phase[0] * step[1] + phase[1] * step[0],
                ];
            }
            k0 += lanes;
        }
        return;
    }
    extend(f_ln, f_ratio);
    let b_ratio = source.ratio;
    let mut phase = [1.0, 0.0];
    for k in 0..=p_out {
        let n0 = k.min(p_in);
        let start = Product::from_ln(target_ln[k] - source.ln[n0] + f_ln[k - n0]);
        // sum_n G_n E(k, n) + sum_{n >= 1} conj(G_n) E(k, -n), E = S_k F_{|n-k|} / B_{|n|}.
        let (mut sr, mut si) = (0.0, 0.0);
        let mut add = |n: isize, e: f64| {
            let m = n.unsigned_abs();
            let (gr, gi) = (g[2 * m], g[2 * m + 1]);
            sr += gr * e;
            si += if n >= 0 { gi * e } else { -gi * e };
        };
        add(n0 as isize, start.get());
        // Right: n = n0 + 1 ..= p_in (only when n0 = k): F_{n-k} up, B_n up.
        let mut right = start;
        for n in n0 + 1..=p_in {
            right.times(f_ratio[n - k - 1] / b_ratio[n - 1]);
            add(n as isize, right.get());
        }
        // Left: n = n0 - 1 down to -p_in: F_{k-n} up; |n| down, then up past 0.
        let mut left = start;
        let mut n = n0 as isize - 1;
        while n >= -(p_in as isize) {
            let j = (k as isize - n) as usize;
            let b = match n >= 0 {
                true => b_ratio[n as usize],
                false => 1.0 / b_ratio[(-n - 1) as usize],
            };
            left.times(f_ratio[j - 1] * b);
            add(n, left.get());
            n -= 1;
        }
        out[2 * k] += phase[0] * sr - phase[1] * si;
        out[2 * k + 1] += phase[0] * si + phase[1] * sr;
        phase = [
            phase[0] * step[0] - phase[1] * step[1],
            phase[0] * step[1] + phase[1] * step[0],
        ];
    }
}

/// The lab-frame coefficients `C_n = W_n e^{-i n theta}`, `n = 0..=N/2`, of a
/// disk's field with real-layout coefficients `w` and director
/// `(cos theta, sin theta)`; `out` has `2 (N/2 + 1)` values.
pub fn disk_coefficients(w: &[f64], cos_theta: f64, sin_theta: f64, out: &mut [f64]) {
    let mut e = [1.0, 0.0];
    for (n, c) in out.chunks_mut(2).enumerate() {
        let wn = complex_mode(w, n);
        c[0] = wn[0] * e[0] - wn[1] * e[1];
        c[1] = wn[0] * e[1] + wn[1] * e[0];
        e = [
            e[0] * cos_theta + e[1] * sin_theta,
            e[1] * cos_theta - e[0] * sin_theta,
        ];
    }
}

/// Rotates lab-frame coefficients `D_m` into the frame of a director
/// `(cos theta, sin theta)`: `U_m = D_m e^{i m theta}`, in place.
pub fn to_director_frame(d: &mut [f64], cos_theta: f64, sin_theta: f64) {
    let mut e = [1.0, 0.0];
    for c in d.chunks_mut(2) {
        let (re, im) = (c[0], c[1]);
        c[0] = re * e[0] - im * e[1];
        c[1] = re * e[1] + im * e[0];
        e = [
            e[0] * cos_theta - e[1] * sin_theta,
            e[1] * cos_theta + e[0] * sin_theta,
        ];
    }
}

#[cfg(test)]
mod tests {
    use super::super::basis::{bessel_k_ratios, field, SourceDisk};
    use super::super::dropout::{drop_gap, drops};
    use super::super::ladder::values;
    use super::*;
    use alloc::vec;
    use alloc::vec::Vec;

    /// A ladder of `p + 1` entries (and `p + 1` ratios) at `x`.
    fn ladder(kind: Kind, x: f64, p: usize) -> (Vec<f64>, Vec<f64>) {
        let (mut ln, mut ratio) = (vec![0.0; p + 1], vec![0.0; p + 1]);
        fill(kind, x, &mut ln, &mut ratio);
        (ln, ratio)
    }

    /// The values of a ladder's logarithms.
    fn valued(ln: &[f64]) -> Vec<f64> {
        let mut v = vec![0.0; ln.len()];
        values(ln, &mut v);
        v
    }

    /// The field of an expansion (module doc) at `(px, py)`.
    fn evaluate(
        kind: Kind,
        c: &[f64],
        center: [f64; 2],
        radius: f64,
        rho: f64,
        px: f64,
        py: f64,
    ) -> f64 {
        let p = c.len() / 2 - 1;
        let (norm, _) = ladder(kind, radius / rho, p);
        let (dx, dy) = (px - center[0], py - center[1]);
        let r = libm::hypot(dx, dy);
        let (at, _) = ladder(kind, r / rho, p);
        let (c1, s1) = (dx / r, dy / r);
        let (mut e, mut u) = ([1.0, 0.0], 0.0);
        for k in 0..=p {
            let f = if k == 0 { 1.0 } else { 2.0 };
            let mag = Product::from_ln(at[k] - norm[k]).get();
            u += f * mag * (c[2 * k] * e[0] - c[2 * k + 1] * e[1]);
            e = [e[0] * c1 - e[1] * s1, e[0] * s1 + e[1] * c1];
        }
        u
    }

    /// `Nb` disks of radius `c` scattered in a square of side `side` about
    /// `center`, with coefficients of size 1.
    struct Cluster {
        disks: Vec<SourceDisk>,
        qz: Vec<Vec<f64>>,
        w: Vec<Vec<f64>>,
    }

    fn cluster(
        center: [f64; 2],
        side: f64,
        count: usize,
        c: f64,
        rho: f64,
        n: usize,
        seed: u64,
    ) -> Cluster {
        let mut s = seed;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut disks = Vec::new();
        let mut qz = Vec::new();
        let mut w = Vec::new();
        for _ in 0..count {
            let x = center[0] + (next() - 0.5) * side;
            let y = center[1] + (next() - 0.5) * side;
            let d = SourceDisk::new(x, y, 6.0 * next(), c, rho);
            let mut q = vec![0.0; n / 2 + 1];
            bessel_k_ratios(d.z, &mut q);
            disks.push(d);
            qz.push(q);
            w.push((0..n).map(|_| 2.0 * next() - 1.0).collect());
        }
        Cluster { disks, qz, w }
    }

    impl Cluster {
        fn field(&self, rho: f64, px: f64, py: f64) -> f64 {
            (0..self.disks.len())
                .map(|j| field::<false>(&self.w[j], &self.disks[j], &self.qz[j], rho, px, py).u)
                .sum()
        }

        /// The multipole of order `p` about `center`, radius `radius`.
        fn multipole(&self, center: [f64; 2], radius: f64, p: usize, rho: f64) -> Vec<f64> {
            let n = self.w[0].len();
            let h = n / 2;
            let (target_ln, _) = ladder(Kind::Exterior, radius / rho, p);
            let mut out = vec![0.0; 2 * (p + 1)];
            let mut scratch = vec![0.0; translate_scratch(h, p)];
            let mut c = vec![0.0; 2 * (h + 1)];
            for (j, d) in self.disks.iter().enumerate() {
                disk_coefficients(&self.w[j], d.cos_theta, d.sin_theta, &mut c);
                let (ln, ratio) = ladder(Kind::Exterior, d.z, h);
                let value = valued(&ln);
                let source = Source {
                    center: [d.x, d.y],
                    ln: &ln,
                    ratio: &ratio,
                    value: &value,
                };
                let kind = Translation::MultipoleToMultipole;
                translate(
                    kind,
                    &c,
                    &source,
                    center,
                    &target_ln,
                    &valued(&target_ln),
                    rho,
                    &mut scratch,
                    &mut out,
                );
            }
            out
        }
    }

    /// The radius about `center` of a circle containing the disks.
    fn radius(cl: &Cluster, center: [f64; 2]) -> f64 {
        cl.disks
            .iter()
            .map(|d| libm::hypot(d.x - center[0], d.y - center[1]) + d.radius)
            .fold(0.0, f64::max)
    }

    fn shift(
        kind: Translation,
        c: &[f64],
        from: ([f64; 2], f64),
        to: ([f64; 2], f64),
        p: usize,
        rho: f64,
    ) -> Vec<f64> {
        let (sk, tk) = match kind {
            Translation::MultipoleToMultipole => (Kind::Exterior, Kind::Exterior),
            Translation::MultipoleToLocal => (Kind::Exterior, Kind::Regular),
            Translation::LocalToLocal => (Kind::Regular, Kind::Regular),
        };
        let p_in = c.len() / 2 - 1;
        let (ln, ratio) = ladder(sk, from.1 / rho, p_in);
        let (target_ln, _) = ladder(tk, to.1 / rho, p);
        let value = valued(&ln);
        let source = Source {
            center: from.0,
            ln: &ln,
            ratio: &ratio,
            value: &value,
        };
        let mut out = vec![0.0; 2 * (p + 1)];
        let mut scratch = vec![0.0; translate_scratch(p_in, p)];
        translate(
            kind,
            c,
            &source,
            to.0,
            &target_ln,
            &valued(&target_ln),
            rho,
            &mut scratch,
            &mut out,
        );
        out
    }

    /// Every translation against the directly summed field of the disks,
    /// for screening lengths from `1e-4 c` to `1e6 c` and boxes from 4 to
    /// 10^4 disks across: the error is within the bound of [`order`] (with
    /// the largest coefficient as the scale) for each tolerance, wherever
    /// the pair is not dropped out.
    #[test]
    fn translations_reproduce_the_direct_field_within_the_bound() {
        let (c, n) = (1.25, 16);
        let theta = 0.5;
        for rho_over_c in [1e-4, 0.3, 1.0, 4.0, 100.0, 1e6] {
            for across in [4.0, 40.0, 1e4] {
                let rho = rho_over_c * c;
                let side = across * 2.0 * c;
                // Source box about the origin; target box of the same size
                // at distance d with 2 R <= theta d.
                let src = cluster([0.0, 0.0], side, 6, c, rho, n, 7);
                let rs = radius(&src, [0.0, 0.0]);
                let d = 2.0 * rs / theta;
                let tc = [d * libm::cos(0.4), d * libm::sin(0.4)];
                let targets = cluster(tc, side, 6, c, rho, n, 11);
                let rt = radius(&targets, tc).max(rs);
                let scale = src.field(rho, tc[0], tc[1]).abs().max(1e-300);
                for tol in [1e-2, 1e-6, 1e-10, 1e-13] {
                    let p = order(tol, theta);
                    // Pairs beyond the drop-out gap are never translated
                    // (super::dropout); their field is below the bound there.
                    if drops(([0.0, 0.0], rs), (tc, rt), drop_gap(tol, rho, n, 12)) {
                        assert!(
                            src.field(rho, targets.disks[0].x + c, targets.disks[0].y)
                                .abs()
                                <= tol
                        );
                        continue;
                    }
                    // P2M into a child box about a shifted centre, M2M to the
                    // source box centre.
                    let child = [0.1 * side, -0.05 * side];
                    let rc = radius(&src, child);
                    let mc = src.multipole(child, rc, p, rho);
                    let m = shift(
                        Translation::MultipoleToMultipole,
                        &mc,
                        (child, rc),
                        ([0.0, 0.0], rs),
                        p,
                        rho,
                    );
                    let direct_m = src.multipole([0.0, 0.0], rs, p, rho);
                    let l = shift(
                        Translation::MultipoleToLocal,
                        &m,
                        ([0.0, 0.0], rs),
                        (tc, rt),
                        p,
                        rho,
                    );
                    // L2L into a box about one target disk, then to its circle.
                    let t0 = &targets.disks[0];
                    let sub = [t0.x + 0.3 * c, t0.y - 0.2 * c];
                    let rsub = 1.5 * c;
                    let l2 = shift(Translation::LocalToLocal, &l, (tc, rt), (sub, rsub), p, rho);
                    let u = shift(
                        Translation::LocalToLocal,
                        &l2,
                        (sub, rsub),
                        ([t0.x, t0.y], c),
                        p,
                        rho,
                    );
                    let mut err: f64 = 0.0;
                    let mut peak: f64 = 0.0;
                    for psi in [0.0, 1.1, 2.3, 4.0, 5.2] {
                        let (s, co) = libm::sincos(psi);
                        let (px, py) = (t0.x + c * co, t0.y + c * s);
                        let exact = src.field(rho, px, py);
                        peak = peak.max(exact.abs());
                        let via_u = evaluate(Kind::Regular, &u, [t0.x, t0.y], c, rho, px, py);
                        let via_l = evaluate(Kind::Regular, &l, tc, rt, rho, px, py);
                        let via_m = evaluate(Kind::Exterior, &m, [0.0, 0.0], rs, rho, px, py);
                        let via_dm =
                            evaluate(Kind::Exterior, &direct_m, [0.0, 0.0], rs, rho, px, py);
                        for v in [via_u, via_l, via_m, via_dm] {
                            assert!(v.is_finite(), "rho/c {rho_over_c} across {across} tol {tol}: {via_u} {via_l} {via_m} {via_dm}");
                            err = err.max((v - exact).abs());
                        }
                    }
                    // Scale: the source coefficients are of size 1 (the
                    // field on its circle is at most 6 N); bound of `order`
                    // for each of the chained truncations, plus round-off.
                    let bound = 4.0 * tol * 6.0 * n as f64 + 1e-14 * peak.max(scale);
                    assert!(
                        err <= bound,
                        "rho/c {rho_over_c} across {across} tol {tol} p {p}: {err:e} > {bound:e} (field {peak:e})"
                    );
                }
            }
        }
    }

    #[test]
    fn orders_follow_the_bound() {
        assert_eq!(order(0.25, 0.5), 2);
        assert_eq!(order(1e-13, 0.5), 44);
        for tol in [1e-2, 1e-6, 1e-10, 1e-16] {
            let p = order(tol, 0.5);
            let bound = |p: usize| libm::pow(0.5, (p + 1) as f64) / 0.5;
            assert!(bound(p) <= tol && bound(p - 1) > tol, "{tol}");
        }
    }

    /// The table's orders are [`order`]'s (capped at `p`) at ratios from
    /// 1e-4 to the opening criterion's 0.6, and at every double within 64
    /// ulps of each step (where a bisection short of the last bit, or a
    /// squared ratio that merged two doubles, would show: squaring is
    /// strictly increasing on the normal doubles).
    #[test]
    fn tabled_orders_are_the_orders() {
        for tol in [0.3, 1e-2, 1e-6, 1e-10, 1e-13] {
            let p = order(tol, 0.6);
            let mut reach = vec![0.0; p - 1];
            order_table(tol, &mut reach);
            let agrees = |r: f64| {
                let q = table_order(&reach, r * r);
                assert_eq!(q, order(tol, r).min(p), "{tol} {r:e}");
                q
            };
            for k in 1..=6000 {
                agrees(1e-4 * k as f64 + 1e-7 * libm::sin(k as f64));
            }
            for &t in &reach {
                let step = libm::sqrt(t).to_bits();
                let orders: Vec<usize> = (step - 64..=step + 64)
                    .map(|b| agrees(f64::from_bits(b)))
                    .collect();
                assert!(orders[0] < orders[128], "{tol} {t:e}");
            }
        }
    }

    /// The `K`-shift values by the upward recurrence ([`shift`]) against
    /// those from the ladder's logarithm and ratios ([`plain`]), from
    /// `x = 1e-6` (where high orders overflow) to past the underflow of
    /// `K_0` below `e^-230`: the same choice of the plain product, and
    /// values within the two paths' roundings. The recurrence's `K_j` is
    /// within `3 j + 4` roundings of `K_j` (each step adds three to the
    /// larger of its inputs' errors, `K_0` and `K_1` within two), the
    /// ladder's within `4 j` (a ratio's error does not grow upward, one
    /// more for its product) plus `|ln K_0| + 4` (the logarithm of `F_0`
    /// rounded to a unit in its last place, `exp` of it).
    #[test]
    fn k_shifts_by_recurrence_are_the_ladders() {
        let (mut x, mut plains, mut walks) = (1e-6, 0, 0);
        while x < 300.0 {
            for len in [9, 41, 121] {
                let (mut f_ln, mut f_ratio) = (vec![0.0; len], vec![0.0; len]);
                let mut f_val = vec![0.0; len];
                let by_recurrence = super::shift(
                    Kind::Exterior,
                    x,
                    &[0.0],
                    &[0.0],
                    &mut f_ln,
                    &mut f_ratio,
                    &mut f_val,
                );
                let (mut ln, mut ratio) = (vec![0.0; 1], vec![0.0; len]);
                fill(Kind::Exterior, x, &mut ln, &mut ratio);
                let mut by_ladder = vec![0.0; len];
                assert_eq!(
                    by_recurrence,
                    plain(&[0.0], &[0.0], ln[0], &ratio, &mut by_ladder),
                    "x = {x:e}, {len} values"
                );
                if !by_recurrence {
                    walks += 1;
                    continue;
                }
                plains += 1;
                for (j, (a, b)) in f_val.iter().zip(&by_ladder).enumerate() {
                    let ulps = (7 * j) as f64 + ln[0].abs() + 8.0;
                    assert!(
                        (a - b).abs() <= ulps * f64::EPSILON * b,
                        "x = {x:e}, K_{j}: {a:e} against {b:e}"
                    );
                }
            }
            x *= 1.07;
        }
        assert!(plains > 100 && walks > 100, "{plains} {walks}");
    }

    #[test]
    fn a_disk_field_is_its_own_multipole() {
        let (rho, n) = (5.0, 16);
        let cl = cluster([1.0, 2.0], 0.0, 1, 1.25, rho, n, 3);
        let d = cl.disks[0];
        let mut c = vec![0.0; 2 * (n / 2 + 1)];
        disk_coefficients(&cl.w[0], d.cos_theta, d.sin_theta, &mut c);
        for (px, py) in [(4.0, 2.0), (1.0, -3.0), (-7.0, 9.0)] {
            let a = evaluate(Kind::Exterior, &c, [d.x, d.y], d.radius, rho, px, py);
            let b = cl.field(rho, px, py);
            assert!((a - b).abs() < 1e-14 * (1.0 + b.abs()), "{a} {b}");
        }
        // And back to the director frame on its own circle: the real layout.
        to_director_frame(&mut c, d.cos_theta, d.sin_theta);
        for m in 0..=n / 2 {
            let w = complex_mode(&cl.w[0], m);
            assert!((c[2 * m] - w[0]).abs() < 1e-15 && (c[2 * m + 1] - w[1]).abs() < 1e-15);
        }
    }
}
