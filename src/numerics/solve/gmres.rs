//! Restarted GMRES(m) for a real linear operator, with all storage in a
//! caller-provided workspace.
//!
//! A cycle starts from the true residual `r0 = b - A x0`, `beta = ||r0||`,
//! `v_0 = r0 / beta`, and builds by Arnoldi (modified Gram–Schmidt, applied
//! twice) an orthonormal basis `V_k = [v_0 .. v_{k-1}]` of the Krylov space
//! `K_k(A, r0)` with `A V_k = V_{k+1} Hbar_k`. The iterate
//! `x_k = x0 + V_k y_k`, `y_k = argmin_y ||beta e_1 - Hbar_k y||`, minimises the
//! residual over `x0 + K_k`; Givens rotations reduce `Hbar_k` to triangular
//! form as it grows and give `||b - A x_k||` as the last entry of the rotated
//! right-hand side. After `m` steps, or when that estimate reaches the
//! tolerance, `x` is updated and the next cycle recomputes the true residual:
//! convergence is declared on the true residual only.
//!
//! The paper solves its second-kind integral equations (eq. SL_BIE2 and the
//! Stokes mobility problem) with this method.

use super::givens::Givens;
use super::vector::{axpy, dot, norm};
use crate::Error;

/// A real linear operator y = A x of dimension `dim()`.
pub trait LinOp {
    fn dim(&self) -> usize;
    /// out = A x; `out` and `x` have length `dim()`.
    fn apply(&mut self, out: &mut [f64], x: &[f64]);
}

/// Adapter: a closure as an operator.
pub struct FnOp<F: FnMut(&mut [f64], &[f64])> {
    pub dim: usize,
    pub f: F,
}

impl<F: FnMut(&mut [f64], &[f64])> LinOp for FnOp<F> {
    fn dim(&self) -> usize {
        self.dim
    }

    fn apply(&mut self, out: &mut [f64], x: &[f64]) {
        (self.f)(out, x)
    }
}

/// Stopping and restart parameters of [`gmres`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GmresParams {
    /// Stop when ||b - A x|| <= tol * ||b||; in `(0, 1)`.
    pub tol: f64,
    /// Krylov dimension before restart.
    pub restart: usize,
    /// Maximum total number of inner iterations (matrix-vector products after the first residual).
    pub max_iters: usize,
}

impl Default for GmresParams {
    fn default() -> Self {
        GmresParams {
            tol: 1e-13,
            restart: 40,
            max_iters: 1000,
        }
    }
}

impl GmresParams {
    /// Checks the parameters: `tol` in `(0, 1)` (a relative residual of 1 is
    /// met by `x = 0`: `tol >= 1` stops after no iteration with a wrong
    /// answer), `restart >= 1`.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.tol > 0.0 && self.tol < 1.0) {
            return Err(Error::InvalidParameter {
                what: "GMRES tol must lie in (0, 1)",
            });
        }
        if self.restart == 0 {
            return Err(Error::InvalidParameter {
                what: "GMRES restart must be at least 1",
            });
        }
        Ok(())
    }
}

/// The outcome of a converged solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GmresInfo {
    /// Inner (Arnoldi) iterations, one product `A v` each, over all cycles.
    /// Each cycle costs one further product, for its true residual.
    pub iterations: usize,
    /// The true relative residual `||b - A x|| / ||b||`, recomputed from `x`.
    pub residual: f64,
}

/// The Krylov dimension actually used: more than `dim` basis vectors cannot
/// be independent.
fn krylov_dim(dim: usize, restart: usize) -> usize {
    restart.min(dim)
}

/// Number of f64 values of workspace `gmres` needs for dimension `dim`, restart `m`.
///
/// With `k = min(m, dim)`: the basis `(k + 1) dim`, the Hessenberg matrix
/// `(k + 1) k`, the rotations `2 k` and the right-hand side `k + 1`.
/// Saturates at `usize::MAX` instead of overflowing.
pub fn gmres_scratch(dim: usize, restart: usize) -> usize {
    let k = krylov_dim(dim, restart);
    let k1 = k.saturating_add(1);
    k1.saturating_mul(dim)
        .saturating_add(k1.saturating_mul(k))
        .saturating_add(k.saturating_mul(2))
        .saturating_add(k1)
}

/// Solves A x = b; `x` holds the initial guess on entry and the solution on exit.
///
/// The iteration runs on the problem scaled by a power of two,
/// `A (x / 2^k) = b / 2^k`: `k = 0`, the problem as
/// given and its results bit for bit, whenever the largest `|b_i|` lies in
/// `[2^-200, 2^200)`; otherwise the scaled right-hand side's largest entry
/// lies in `[1, 2)`, so that no norm or residual overflows or underflows for
/// any finite `b`, subnormal to `f64::MAX` (scaling by `2^k` is exact).
///
/// Errors, before anything is touched: `LengthMismatch` when `b` or `x` is not
/// `op.dim()` long, `InvalidParameter` for a tolerance outside `(0, 1)` or a
/// zero restart, `WorkspaceTooSmall` when `work` is shorter than
/// [`gmres_scratch`], `NonFinite` for a NaN or infinite entry of the
/// right-hand side `b` or the initial guess `x`, `InvalidParameter` for an
/// initial guess beyond about `f64::MAX` times the largest `|b_i|` (which
/// only a right-hand side below `2^-200` can meet: `x / 2^k` overflows).
/// During the solve: `NoConvergence` with the true relative residual when
/// `max_iters` inner iterations did not reach `tol` (`x` holds the last
/// iterate), `NonFinite { what: "A x", .. }` when the operator returns a
/// non-finite value (`x` holds the last finite iterate: the initial guess
/// as given, bit for bit, when the first product fails), `NonFinite { what:
/// "GMRES solution x", .. }` when the solution exceeds `f64::MAX`.
///
/// `b = 0` (every entry zero) gives `x = 0` after no iterations. Allocates
/// nothing.
pub fn gmres(
    op: &mut dyn LinOp,
    b: &[f64],
    x: &mut [f64],
    params: &GmresParams,
    work: &mut [f64],
) -> Result<GmresInfo, Error> {
    let n = op.dim();
    validate(n, b, x, params, work.len())?;
    if b.iter().all(|&v| v == 0.0) {
        x.fill(0.0);
        return Ok(GmresInfo {
            iterations: 0,
            residual: 0.0,
        });
    }
    let k = scale_exponent(b);
    if x.iter().any(|&v| !libm::scalbn(v, -k).is_finite()) {
        return Err(Error::InvalidParameter {
            what: "GMRES initial guess x too large beside the right-hand side (|x| / max |b| beyond about 1e308)",
        });
    }
    if k != 0 && x.iter().any(|&v| libm::scalbn(libm::scalbn(v, -k), k) != v) {
        initial_product(op, k, x, work)?;
    }
    scale_by_power_of_two(x, -k);
    let result = iterate(op, b, k, x, params, work);
    scale_by_power_of_two(x, k);
    match first_non_finite(x) {
        Some(index) if result.is_ok() => Err(Error::NonFinite {
            what: "GMRES solution x",
            index,
        }),
        _ => result,
    }
}

/// Checks `A (x / 2^k)` for finiteness in `work` (at least `2 n` long),
/// leaving `x` alone. Needed when scaling `x` by `2^-k` rounds some of its
/// entries (subnormal results): scaling back would not restore the caller's
/// guess, so a first product that is not finite must be found before `x` is
/// touched (`NonFinite { what: "A x", .. }` with `x` as given).
fn initial_product(op: &mut dyn LinOp, k: i32, x: &[f64], work: &mut [f64]) -> Result<(), Error> {
    let n = x.len();
    let (product, rest) = work.split_at_mut(n);
    let scaled = &mut rest[..n];
    for (s, &v) in scaled.iter_mut().zip(x) {
        *s = libm::scalbn(v, -k);
    }
    op.apply(product, scaled);
    match first_non_finite(product) {
        Some(index) => Err(Error::NonFinite { what: "A x", index }),
        None => Ok(()),
    }
}

/// The binary exponent `k` of the scaling `A (x / 2^k) = b / 2^k` (see
/// [`gmres`]): 0 when the largest `|b_i|` lies in `[2^-200, 2^200)`, else the
/// one that brings it into `[1, 2)`. `b` is finite and not all zero.
fn scale_exponent(b: &[f64]) -> i32 {
    let largest = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let (_, e) = libm::frexp(largest); // largest in [2^(e-1), 2^e)
    match (-199..=200).contains(&e) {
        true => 0,
        false => e - 1,
    }
}

/// `v *= 2^k`, exactly (but for overflow and subnormal results); nothing for
/// `k = 0`.
fn scale_by_power_of_two(v: &mut [f64], k: i32) {
    if k != 0 {
        v.iter_mut().for_each(|t| *t = libm::scalbn(*t, k));
    }
}

/// GMRES on the problem scaled by `2^-k`: `x` holds `x / 2^k`.
fn iterate(
    op: &mut dyn LinOp,
    b: &[f64],
    k: i32,
    x: &mut [f64],
    params: &GmresParams,
    work: &mut [f64],
) -> Result<GmresInfo, Error> {
    let n = op.dim();
    let b_norm = match k {
        0 => norm(b),
        _ => libm::sqrt(b.iter().map(|&v| libm::scalbn(v, -k)).map(|v| v * v).sum()),
    };
    let mut krylov = Krylov::new(n, krylov_dim(n, params.restart), work);
    let mut iterations = 0;
    loop {
        let residual = krylov.start(op, b, k, x)? / b_norm;
        if residual <= params.tol {
            return Ok(GmresInfo {
                iterations,
                residual,
            });
        }
        if iterations >= params.max_iters {
            return Err(Error::NoConvergence {
                iterations,
                residual,
            });
        }
        let budget = krylov.m.min(params.max_iters - iterations);
        let cycle = krylov.cycle(op, budget, params.tol * b_norm)?;
        iterations += cycle.steps;
        krylov.update(x, cycle.columns);
    }
}

fn validate(
    n: usize,
    b: &[f64],
    x: &[f64],
    params: &GmresParams,
    work_len: usize,
) -> Result<(), Error> {
    for s in [b, x] {
        if s.len() != n {
            return Err(Error::LengthMismatch {
                expected: n,
                found: s.len(),
            });
        }
    }
    params.validate()?;
    let needed = gmres_scratch(n, params.restart);
    if work_len < needed {
        return Err(Error::WorkspaceTooSmall {
            needed,
            given: work_len,
        });
    }
    for (what, s) in [("right-hand side b", b), ("initial guess x", x)] {
        if let Some(index) = first_non_finite(s) {
            return Err(Error::NonFinite { what, index });
        }
    }
    Ok(())
}

/// The storage of one GMRES(m) cycle, carved from the workspace.
struct Krylov<'a> {
    n: usize,
    m: usize,
    /// `m + 1` basis vectors of length `n`, one after the other.
    basis: &'a mut [f64],
    /// `m` columns of length `m + 1`: the Hessenberg matrix, rotated in place
    /// into the triangular factor `R`.
    hess: &'a mut [f64],
    /// The rotations, `(c, s)` pairs.
    rot: &'a mut [f64],
    /// The rotated right-hand side `Q^T beta e_1`, then the coefficients `y`.
    g: &'a mut [f64],
}

/// What one cycle did: `steps` products `A v`, of which the first `columns`
/// basis vectors enter the update.
struct Cycle {
    steps: usize,
    columns: usize,
}

impl<'a> Krylov<'a> {
    fn new(n: usize, m: usize, work: &'a mut [f64]) -> Self {
        let (basis, rest) = work.split_at_mut((m + 1) * n);
        let (hess, rest) = rest.split_at_mut((m + 1) * m);
        let (rot, rest) = rest.split_at_mut(2 * m);
        let g = &mut rest[..m + 1];
        Krylov {
            n,
            m,
            basis,
            hess,
            rot,
            g,
        }
    }

    /// Puts `r0 = b / 2^k - A x` into `v_0`, normalised when nonzero, sets
    /// `g = beta e_1` and returns `beta = ||r0||`.
    fn start(&mut self, op: &mut dyn LinOp, b: &[f64], k: i32, x: &[f64]) -> Result<f64, Error> {
        let r = &mut self.basis[..self.n];
        op.apply(r, x);
        if let Some(index) = first_non_finite(r) {
            return Err(Error::NonFinite { what: "A x", index });
        }
        for (ri, &bi) in r.iter_mut().zip(b) {
            *ri = libm::scalbn(bi, -k) - *ri;
        }
        let beta = norm(r);
        if beta > 0.0 {
            scale(r, 1.0 / beta);
        }
        self.g.fill(0.0);
        self.g[0] = beta;
        Ok(beta)
    }

    /// At most `budget` Arnoldi steps, stopping early when the residual
    /// estimate `|g_{j+1}|` reaches `target` or the Krylov space is invariant.
    fn cycle(&mut self, op: &mut dyn LinOp, budget: usize, target: f64) -> Result<Cycle, Error> {
        for j in 0..budget {
            let (h_next, invariant) = self.arnoldi(op, j)?;
            let (r_jj, estimate) = self.rotate_column(j, h_next);
            if invariant {
                // A zero diagonal means column j is dependent on the earlier
                // ones (A is singular on the Krylov space): leave it out.
                let columns = if r_jj == 0.0 { j } else { j + 1 };
                return Ok(Cycle {
                    steps: j + 1,
                    columns,
                });
            }
            if estimate <= target {
                return Ok(Cycle {
                    steps: j + 1,
                    columns: j + 1,
                });
            }
            let n = self.n;
            scale(&mut self.basis[(j + 1) * n..(j + 2) * n], 1.0 / h_next);
        }
        Ok(Cycle {
            steps: budget,
            columns: budget,
        })
    }

    /// `w = A v_j`, orthogonalised against `v_0 .. v_j` by two passes of
    /// modified Gram–Schmidt, into `v_{j+1}` (not normalised); the
    /// coefficients go to column `j` of the Hessenberg matrix. Returns
    /// `h_{j+1,j} = ||w||` and whether the space is numerically invariant:
    /// `||w||` at most the rounding error `n eps ||A v_j||` of the projections.
    fn arnoldi(&mut self, op: &mut dyn LinOp, j: usize) -> Result<(f64, bool), Error> {
        let n = self.n;
        let (head, tail) = self.basis.split_at_mut((j + 1) * n);
        let w = &mut tail[..n];
        op.apply(w, &head[j * n..]);
        if let Some(index) = first_non_finite(w) {
            return Err(Error::NonFinite { what: "A x", index });
        }
        let w_norm = norm(w);
        let h = &mut self.hess[j * (self.m + 1)..(j + 1) * (self.m + 1)];
        h.fill(0.0);
        for _pass in 0..2 {
            for (i, v) in head.chunks_exact(n).enumerate() {
                let c = dot(w, v);
                axpy(w, -c, v);
                h[i] += c;
            }
        }
        let h_next = norm(w);
        h[j + 1] = h_next;
        Ok((h_next, h_next <= n as f64 * f64::EPSILON * w_norm))
    }

    /// Applies the earlier rotations to column `j`, then the new one that
    /// zeroes `h_{j+1,j}`, also to `g`. Returns the diagonal `r_jj` and the
    /// residual estimate `|g_{j+1}|`.
    fn rotate_column(&mut self, j: usize, h_next: f64) -> (f64, f64) {
        let h = &mut self.hess[j * (self.m + 1)..(j + 1) * (self.m + 1)];
        for i in 0..j {
            let rotation = Givens {
                c: self.rot[2 * i],
                s: self.rot[2 * i + 1],
            };
            (h[i], h[i + 1]) = rotation.rotate(h[i], h[i + 1]);
        }
        let (rotation, r_jj) = Givens::zeroing(h[j], h_next);
        h[j] = r_jj;
        h[j + 1] = 0.0;
        self.rot[2 * j] = rotation.c;
        self.rot[2 * j + 1] = rotation.s;
        (self.g[j], self.g[j + 1]) = rotation.rotate(self.g[j], 0.0);
        (r_jj, self.g[j + 1].abs())
    }

    /// `x += V y` with `R y = g` over the first `columns` columns (back
    /// substitution in place in `g`; their diagonals are positive).
    fn update(&mut self, x: &mut [f64], columns: usize) {
        let ld = self.m + 1;
        for i in (0..columns).rev() {
            let mut s = self.g[i];
            for l in i + 1..columns {
                s -= self.hess[l * ld + i] * self.g[l];
            }
            self.g[i] = s / self.hess[i * ld + i];
        }
        for (v, &y) in self.basis.chunks_exact(self.n).zip(&self.g[..columns]) {
            axpy(x, y, v);
        }
    }
}

fn first_non_finite(v: &[f64]) -> Option<usize> {
    v.iter().position(|t| !t.is_finite())
}

fn scale(v: &mut [f64], a: f64) {
    for t in v {
        *t *= a;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;
    use alloc::vec::Vec;
    use core::cell::Cell;

    /// splitmix64, mapped to uniform values in [-1, 1).
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }

        fn vector(&mut self, n: usize) -> Vec<f64> {
            (0..n).map(|_| self.next()).collect()
        }
    }

    /// A dense row-major test matrix with a proven lower bound on its smallest
    /// singular value.
    struct Dense {
        n: usize,
        a: Vec<f64>,
        sigma_min: f64,
    }

    impl Dense {
        fn apply(&self, out: &mut [f64], x: &[f64]) {
            for (o, row) in out.iter_mut().zip(self.a.chunks_exact(self.n)) {
                *o = dot(row, x);
            }
        }

        /// `|| |A| ||_2 <= sqrt(||A||_1 ||A||_inf)`.
        fn abs_norm_bound(&self) -> f64 {
            let n = self.n;
            let row = (0..n)
                .map(|i| (0..n).map(|j| self.a[i * n + j].abs()).sum::<f64>())
                .fold(0.0, f64::max);
            let col = (0..n)
                .map(|j| (0..n).map(|i| self.a[i * n + j].abs()).sum::<f64>())
                .fold(0.0, f64::max);
            libm::sqrt(row * col)
        }

        fn solve(
            &self,
            b: &[f64],
            x: &mut [f64],
            params: &GmresParams,
        ) -> Result<GmresInfo, Error> {
            let mut work = vec![0.0; gmres_scratch(self.n, params.restart)];
            let mut op = FnOp {
                dim: self.n,
                f: |out: &mut [f64], v: &[f64]| self.apply(out, v),
            };
            gmres(&mut op, b, x, params, &mut work)
        }
    }

    fn identity(n: usize) -> Vec<f64> {
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            a[i * n + i] = 1.0;
        }
        a
    }

    /// `I + E`, `E` random with `||E||_F = 1/2`: `sigma_min >= 1 - ||E||_2 >= 1/2`.
    fn identity_plus_random(n: usize, rng: &mut Rng) -> Dense {
        let e = rng.vector(n * n);
        let s = 0.5 / norm(&e);
        let mut a = identity(n);
        for (aij, eij) in a.iter_mut().zip(&e) {
            *aij += s * eij;
        }
        Dense {
            n,
            a,
            sigma_min: 0.5,
        }
    }

    /// `I + K`, `K` skew with entries of size `1/sqrt(n)` (`||K||_2 ~ 2`, so
    /// the eigenvalues spread over `1 + i[-2, 2]`). `A` is normal with
    /// singular values `|1 + i mu| >= 1`.
    fn shifted_skew(n: usize, rng: &mut Rng) -> Dense {
        let s = 1.0 / libm::sqrt(n as f64);
        let mut a = identity(n);
        for i in 0..n {
            for j in i + 1..n {
                let k = s * rng.next();
                a[i * n + j] = k;
                a[j * n + i] = -k;
            }
        }
        Dense {
            n,
            a,
            sigma_min: 1.0,
        }
    }

    /// The cyclic shift `P e_i = e_{i+1 mod n}`.
    fn cyclic_shift(n: usize) -> Dense {
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            a[((i + 1) % n) * n + i] = 1.0;
        }
        Dense {
            n,
            a,
            sigma_min: 1.0,
        }
    }

    /// Solves `A x = A x*` from `x0` and checks the forward error bound
    /// `||x - x*|| <= ||b - A x|| / sigma_min`, where the exact residual is
    /// bounded by the reported one plus the rounding of its evaluation,
    /// `(n + 1) eps (||b|| + || |A| || ||x||)` (dot products of length `n`,
    /// Higham, ch. 3).
    fn check_forward_error(
        a: &Dense,
        x_star: &[f64],
        x0: &[f64],
        params: &GmresParams,
    ) -> GmresInfo {
        let n = a.n;
        let mut b = vec![0.0; n];
        a.apply(&mut b, x_star);
        let mut x = x0.to_vec();
        let info = a.solve(&b, &mut x, params).unwrap();
        assert!(info.residual <= params.tol);
        let (eps, nf, b_norm) = (f64::EPSILON, n as f64, norm(&b));
        let rounding = (nf + 1.0) * eps * (b_norm + a.abs_norm_bound() * norm(&x));
        let bound = (info.residual * b_norm * (1.0 + nf * eps) + rounding) / a.sigma_min;
        let error = libm::sqrt(x.iter().zip(x_star).map(|(s, t)| (s - t) * (s - t)).sum());
        assert!(error <= bound, "n = {n}: error {error:e} > bound {bound:e}");
        info
    }

    #[test]
    fn solves_identity_plus_perturbation() {
        let mut rng = Rng(1);
        for n in [10, 50, 200] {
            let a = identity_plus_random(n, &mut rng);
            let x_star = rng.vector(n);
            check_forward_error(&a, &x_star, &vec![0.0; n], &GmresParams::default());
        }
    }

    #[test]
    fn solves_nonsymmetric_shifted_skew() {
        let mut rng = Rng(2);
        for n in [10, 50, 200] {
            let a = shifted_skew(n, &mut rng);
            let x_star = rng.vector(n);
            check_forward_error(&a, &x_star, &vec![0.0; n], &GmresParams::default());
        }
    }

    #[test]
    fn restart_smaller_than_n_converges() {
        let mut rng = Rng(3);
        let n = 200;
        let params = GmresParams {
            restart: 8,
            ..GmresParams::default()
        };
        for a in [identity_plus_random(n, &mut rng), shifted_skew(n, &mut rng)] {
            let x_star = rng.vector(n);
            let x0 = rng.vector(n);
            let info = check_forward_error(&a, &x_star, &x0, &params);
            assert!(info.iterations > params.restart);
        }
    }

    /// `A = I + U V^T`, rank-`k` perturbation: `K_j(A, b)` lies in
    /// `span(b, range U)`, so exact GMRES finishes in `k + 1` steps; one more
    /// is allowed for rounding.
    #[test]
    fn rank_k_perturbation_converges_within_k_plus_2_steps() {
        let mut rng = Rng(4);
        for n in [50, 200] {
            for k in [1, 3, 6] {
                let s = 1.0 / libm::sqrt(n as f64);
                let u = rng.vector(n * k);
                let v = rng.vector(n * k);
                let mut a = identity(n);
                for i in 0..n {
                    for j in 0..n {
                        a[i * n + j] +=
                            s * s * (0..k).map(|l| u[i * k + l] * v[j * k + l]).sum::<f64>();
                    }
                }
                let a = Dense {
                    n,
                    a,
                    sigma_min: 0.0,
                };
                let b = rng.vector(n);
                let mut x = vec![0.0; n];
                let info = a.solve(&b, &mut x, &GmresParams::default()).unwrap();
                assert!(info.iterations <= k + 2, "n = {n}, k = {k}: {info:?}");
            }
        }
    }

    #[test]
    fn cyclic_shift_stagnates_with_restart_below_n() {
        let n = 20;
        let a = cyclic_shift(n);
        let mut b = vec![0.0; n];
        b[0] = 1.0;
        let mut x = vec![0.0; n];
        let params = GmresParams {
            restart: 5,
            max_iters: 60,
            ..GmresParams::default()
        };
        // K_m(P, e_0) = span(e_0 .. e_{m-1}) and P K_m is orthogonal to e_0:
        // every cycle keeps x = 0 and the residual at exactly 1.
        assert_eq!(
            a.solve(&b, &mut x, &params),
            Err(Error::NoConvergence {
                iterations: 60,
                residual: 1.0
            })
        );
        assert!(x.iter().all(|&t| t == 0.0));
    }

    #[test]
    fn cyclic_shift_solved_in_n_steps_without_restart() {
        let n = 20;
        let a = cyclic_shift(n);
        let mut b = vec![0.0; n];
        b[0] = 1.0;
        let mut x = vec![0.0; n];
        // restart 40 > n is capped at n; step n finds the invariant space.
        let info = a.solve(&b, &mut x, &GmresParams::default()).unwrap();
        assert_eq!(
            info,
            GmresInfo {
                iterations: n,
                residual: 0.0
            }
        );
        let mut expected = vec![0.0; n];
        expected[n - 1] = 1.0;
        assert_eq!(x, expected);
    }

    #[test]
    fn eigenvector_right_hand_side_breaks_down_after_one_step() {
        let n = 10;
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            a[i * n + i] = (i + 1) as f64;
        }
        let a = Dense {
            n,
            a,
            sigma_min: 1.0,
        };
        let mut b = vec![0.0; n];
        b[3] = 2.0;
        let mut x = vec![0.0; n];
        let info = a.solve(&b, &mut x, &GmresParams::default()).unwrap();
        assert_eq!(
            info,
            GmresInfo {
                iterations: 1,
                residual: 0.0
            }
        );
        assert_eq!(x[3], 0.5);
        assert!(x.iter().enumerate().all(|(i, &t)| i == 3 || t == 0.0));
    }

    #[test]
    fn operator_singular_on_krylov_space_does_not_divide_by_zero() {
        let n = 6;
        let a = Dense {
            n,
            a: vec![0.0; n * n],
            sigma_min: 0.0,
        };
        let b = vec![1.0; n];
        let mut x = vec![0.0; n];
        let params = GmresParams {
            max_iters: 7,
            ..GmresParams::default()
        };
        assert_eq!(
            a.solve(&b, &mut x, &params),
            Err(Error::NoConvergence {
                iterations: 7,
                residual: 1.0
            })
        );
        assert!(x.iter().all(|&t| t == 0.0));
    }

    #[test]
    fn zero_rhs_gives_zero_solution() {
        let mut rng = Rng(5);
        let a = shifted_skew(10, &mut rng);
        let mut x = rng.vector(10);
        let info = a
            .solve(&[0.0; 10], &mut x, &GmresParams::default())
            .unwrap();
        assert_eq!(
            info,
            GmresInfo {
                iterations: 0,
                residual: 0.0
            }
        );
        assert!(x.iter().all(|&t| t == 0.0));
    }

    #[test]
    fn unreachable_tolerance_reports_the_true_residual() {
        let mut rng = Rng(6);
        let n = 50;
        let a = identity_plus_random(n, &mut rng);
        // b_i in [1, 2): a nonzero fl(b_i - (A x)_i) is at least 2^-53, so a
        // relative residual below 2^-53 / (2 sqrt(n)) ~ 7.8e-18 means every
        // component cancels exactly. The Givens estimate passes tol = 1e-18 in
        // the first cycle; the recomputed residual does not, and GMRES restarts.
        let b: Vec<f64> = (0..n).map(|_| 1.5 + 0.5 * rng.next()).collect();
        let mut x = vec![0.0; n];
        let params = GmresParams {
            tol: 1e-18,
            max_iters: 200,
            ..GmresParams::default()
        };
        let Err(Error::NoConvergence {
            iterations,
            residual,
        }) = a.solve(&b, &mut x, &params)
        else {
            panic!("expected NoConvergence");
        };
        assert_eq!(iterations, 200);
        let mut r = vec![0.0; n];
        a.apply(&mut r, &x);
        for (ri, bi) in r.iter_mut().zip(&b) {
            *ri = bi - *ri;
        }
        assert_eq!(residual, norm(&r) / norm(&b));
        assert!(residual > params.tol && residual <= GmresParams::default().tol);
    }

    #[test]
    fn non_finite_operator_output_is_reported() {
        let n = 5;
        let calls = Cell::new(0);
        let mut op = FnOp {
            dim: n,
            f: |out: &mut [f64], v: &[f64]| {
                calls.set(calls.get() + 1);
                out.copy_from_slice(v);
                out[0] *= 2.0;
                if calls.get() == 3 {
                    out[2] = f64::NAN;
                }
            },
        };
        let b = [1.0, 2.0, 3.0, 4.0, 5.0];
        let mut x = [0.0; 5];
        let mut work = vec![0.0; gmres_scratch(n, 40)];
        assert_eq!(
            gmres(&mut op, &b, &mut x, &GmresParams::default(), &mut work),
            Err(Error::NonFinite {
                what: "A x",
                index: 2
            })
        );
        assert!(x.iter().all(|t| t.is_finite()));
    }

    /// Found by the C ABI's fuzz: a right-hand side near `f64::MAX` (scaled
    /// by `2^-1023`) turned the initial guess's entries of order one
    /// subnormal, and a non-finite first product returned them scaled back,
    /// rounded: the failed call changed `x`.
    #[test]
    fn a_failed_first_product_leaves_a_scaled_guess_as_given() {
        let n = 3;
        let mut op = FnOp {
            dim: n,
            f: |out: &mut [f64], _: &[f64]| out.fill(f64::NAN),
        };
        let b = [1e-12, 1.5e308, -8.7e307];
        let x0 = [0.0, -0.8978897019088781, 0.4542889781152284];
        assert_ne!(libm::scalbn(libm::scalbn(x0[1], -1023), 1023), x0[1]);
        let mut x = x0;
        let mut work = vec![0.0; gmres_scratch(n, 1)];
        let params = GmresParams {
            restart: 1,
            ..GmresParams::default()
        };
        assert_eq!(
            gmres(&mut op, &b, &mut x, &params, &mut work),
            Err(Error::NonFinite {
                what: "A x",
                index: 0
            })
        );
        assert_eq!(x.map(f64::to_bits), x0.map(f64::to_bits));
    }

    #[test]
    fn scratch_caps_the_krylov_dimension_and_saturates() {
        assert_eq!(gmres_scratch(10, 40), gmres_scratch(10, 10));
        assert_eq!(gmres_scratch(10, 3), 4 * 10 + 4 * 3 + 2 * 3 + 4);
        assert_eq!(gmres_scratch(usize::MAX, 4), usize::MAX);
        assert_eq!(gmres_scratch(0, 40), 1);
    }

    /// Runs `gmres` on bad input and checks it returns `expected` without
    /// calling the operator or writing to `x` or the workspace.
    fn assert_rejected(
        b: &[f64],
        x0: &[f64],
        params: GmresParams,
        work_len: usize,
        expected: Error,
    ) {
        let calls = Cell::new(0);
        let mut op = FnOp {
            dim: 4,
            f: |out: &mut [f64], v: &[f64]| {
                calls.set(calls.get() + 1);
                out.copy_from_slice(v);
            },
        };
        let mut x = x0.to_vec();
        let mut work = vec![7.0; work_len];
        assert_eq!(gmres(&mut op, b, &mut x, &params, &mut work), Err(expected));
        assert_eq!(calls.get(), 0);
        assert!(x.iter().zip(x0).all(|(s, t)| s.to_bits() == t.to_bits()));
        assert!(work.iter().all(|&t| t == 7.0));
    }

    #[test]
    fn bad_input_is_rejected_untouched() {
        let good = GmresParams::default();
        let needed = gmres_scratch(4, good.restart);
        let ones = [1.0; 4];
        let mismatch = |found| Error::LengthMismatch { expected: 4, found };
        assert_rejected(&ones[..3], &ones, good, needed, mismatch(3));
        assert_rejected(&ones, &[1.0; 5], good, needed, mismatch(5));
        let bad_tol = Error::InvalidParameter {
            what: "GMRES tol must lie in (0, 1)",
        };
        for tol in [0.0, -1e-10, f64::NAN, f64::INFINITY, 1.0, 2.0] {
            let params = GmresParams { tol, ..good };
            assert_rejected(&ones, &ones, params, needed, bad_tol);
        }
        let params = GmresParams { restart: 0, ..good };
        let bad_restart = Error::InvalidParameter {
            what: "GMRES restart must be at least 1",
        };
        assert_rejected(&ones, &ones, params, needed, bad_restart);
        let small = Error::WorkspaceTooSmall {
            needed,
            given: needed - 1,
        };
        assert_rejected(&ones, &ones, good, needed - 1, small);
        let nan_b = [1.0, f64::NAN, 0.0, 0.0];
        let b_error = Error::NonFinite {
            what: "right-hand side b",
            index: 1,
        };
        assert_rejected(&nan_b, &ones, good, needed, b_error);
        let inf_x = [0.0, 0.0, f64::INFINITY, 0.0];
        let x_error = Error::NonFinite {
            what: "initial guess x",
            index: 2,
        };
        assert_rejected(&ones, &inf_x, good, needed, x_error);
        let tiny_b = [1e-310; 4];
        let guess_error = Error::InvalidParameter {
            what: "GMRES initial guess x too large beside the right-hand side (|x| / max |b| beyond about 1e308)",
        };
        assert_rejected(&tiny_b, &[1e10; 4], good, needed, guess_error);
    }

    /// Right-hand sides from subnormal to near `f64::MAX` (the audit found
    /// `x = 0` with residual 0 below 1e-162 and an overflowing norm above
    /// 1e154): each solved to the tolerance, its solution `2^k` times that of
    /// the same right-hand side scaled into `[1, 2)` to round-off, since
    /// the iteration runs on exactly that problem; and `|b|` in the normal
    /// range gives the unscaled iteration's bits.
    #[test]
    fn right_hand_sides_of_any_magnitude_are_solved() {
        let mut rng = Rng(11);
        let n = 30;
        let a = identity_plus_random(n, &mut rng);
        let unit: Vec<f64> = (0..n).map(|_| 1.0 + 0.5 * (1.0 + rng.next())).collect();
        let params = GmresParams::default();
        let mut reference = vec![0.0; n];
        let info = a.solve(&unit, &mut reference, &params).unwrap();
        for k in [-1070, -1000, -540, -300, -201, 200, 300, 520, 1000, 1022] {
            let b: Vec<f64> = unit.iter().map(|&v| libm::scalbn(v, k)).collect();
            let mut x = vec![0.0; n];
            let got = a.solve(&b, &mut x, &params).unwrap();
            assert!(got.residual <= params.tol, "2^{k}: {got:?}");
            let bits = k >= -1022 + 60; // solutions far from the subnormal range
            for (xi, ri) in x.iter().zip(&reference) {
                let expected = libm::scalbn(*ri, k);
                match bits {
                    true => assert_eq!(xi.to_bits(), expected.to_bits(), "2^{k}"),
                    false => assert!((xi - expected).abs() <= 1e-9 * expected.abs() + 1e-320),
                }
            }
            if bits {
                assert_eq!(got.iterations, info.iterations, "2^{k}: the same iteration");
            }
        }
        // within [2^-200, 2^200): the problem as given, unscaled
        for k in [-199, 0, 150] {
            let b: Vec<f64> = unit.iter().map(|&v| libm::scalbn(v, k)).collect();
            assert_eq!(scale_exponent(&b), 0);
        }
        assert_eq!(scale_exponent(&[0.0, -1e-300]), -997);
        assert_eq!(scale_exponent(&[f64::MAX]), 1023);
    }
}
