//! Thermal fluctuations: overdamped Brownian dynamics of the rigid disks with
//! hydrodynamic interactions (issue 16). This doc is the design; what is
//! built so far is listed at the end.
//!
//! # The equation
//!
//! With `q` the generalised coordinates (`x_i, y_i, theta_i`, laid out as
//! `[x_0..x_{Nb-1}, y_0.., theta_0..]`), `F` the generalised forces (forces,
//! pN, and torques, pN nm) and `M(q)` the grand mobility the kernel computes
//! (the map `F -> (v, omega)` of [`crate::physics::stokes`], background flow off):
//!
//! `dq = [M F + kBT div M] dt + sqrt(2 kBT) M^{1/2} dW`,
//!
//! the Itô form whose invariant density is `exp(-F(q)/kBT)` when `M` is
//! symmetric positive semi-definite.
//!
//! # The 2D Stokes paradox: the noise acts on the zero-net-force subspace
//!
//! In unbounded 2D Stokes flow the Stokeslet grows like `-log r`, and the
//! grand mobility is not positive definite on the net-force modes: a
//! six-disk cluster's 18 x 18 `M` has two negative eigenvalues (issue 16:
//! -0.55 and -0.44 beside 16 positive ones). `M^{1/2}` does not exist there.
//! We therefore put the noise on the subspace of zero net force,
//!
//! `P F = (fx - mean(fx), fy - mean(fy), torque)`, `A = P M P`,
//!
//! (`P` the Euclidean orthogonal projector; torques are untouched, the net
//! torque is not projected out). `A` is symmetric positive semi-definite
//! (tested in `tests/brownian.rs`, `M` built column by column through the
//! mobility solve), and the noise velocity is `sqrt(2 kBT / dt) A^{1/2} W`
//! with `W` standard normal. Because the Krylov vectors below start from
//! `P W` and `A = P A = A P`, every random translational velocity has zero
//! mean over the particles: **the mean centre of the particles does not
//! diffuse**. An isolated disk therefore does not translate thermally
//! (its only translational modes are net-force modes); it rotates, with
//! the isolated-disk rotational mobility `1/(4 pi mu c^2)`. A pair's
//! relative motion diffuses with the relative mobility. The interparticle
//! forces of the kernel (hydrophobic, repulsion) have zero net force (Newton's
//! third law), so `P F = F` for them and the deterministic drift and the
//! noise satisfy fluctuation–dissipation on the same subspace; an external
//! net force still moves the centre deterministically through the full `M`.
//!
//! `M` is symmetric only to the discretisation error (`max|M - M^T|/max|M|`
//! is 5.7e-5 at `N = 16`, 3.3e-9 at `N = 32`, README). We do not
//! symmetrise: Lanczos applied to a nonsymmetric `A` of asymmetry `e`
//! returns the square root of a matrix within `O(e)` of `(A + A^T)/2`, so
//! the covariance is wrong by `O(e)` relative, the same order as the error
//! of the deterministic mobility itself: the noise is as accurate as the
//! drift it must balance.
//!
//! # The square root: Lanczos through the mobility solve
//!
//! `A^{1/2} b` by the Lanczos method (Chow and Saad, "Preconditioned Krylov
//! subspace methods for sampling multivariate Gaussian distributions", SIAM J.
//! Sci. Comput. 2014; Ando, Chow, Saad, Skolnick, J. Chem. Phys. 2012): with
//! `V_k` the orthonormal Krylov basis of `A` from `b` and `T_k = V_k^T A V_k`
//! tridiagonal, `A^{1/2} b ~ |b| V_k T_k^{1/2} e_1`, `T_k^{1/2}` from the
//! eigen-decomposition of the small `T_k` ([`eigen`]). `M` is never formed:
//! each iteration is one mobility solve. Stop when two consecutive iterates
//! differ by at most `tol` relative; `tol` follows the accuracy of each
//! application of `M`, the mobility's GMRES tolerance `t`: `tol = 10 t`
//! (a square root resolved beyond the error of the products it is built
//! from buys nothing; with it the covariance's relative bias is `O(t)`,
//! below the discretisation error when the accuracy knob picks `t` at
//! 1e-4 of the requested accuracy). A square root not converged in
//! `max_iterations` is `NoConvergence`, and nothing is written. Ritz values
//! below `-tol * max` mean `A` is not semi-definite: refused; those within
//! round-off of zero (the null directions of `P`) are set to zero.
//!
//! # The drift `kBT div M`: random finite differences
//!
//! `kBT div A ~ (kBT / delta) [A(q + delta/2 W~) - A(q - delta/2 W~)] W~`,
//! `W~` standard normal (projected, from its own stream), `delta` = 1e-4 of
//! the smallest radius (Delong, Usabiaga, Donev, J. Chem. Phys. 2014): its
//! mean is `kBT div A + O(delta^2)`; two extra mobility solves per step.
//!
//! # The integrator: Euler–Maruyama, weak order 1
//!
//! `q_{n+1} = q_n + dt (M F + kBT div A) + sqrt(2 kBT dt) A^{1/2} W_n`.
//! Adams–Bashforth 2 is a scheme for ODEs (it would correlate the noise of
//! consecutive steps), so when the temperature is on the step switches to
//! this one-step scheme; with the temperature 0 the step is exactly
//! today's AB2, bit for bit.
//!
//! # The random stream: counter-based
//!
//! Every normal number is a pure function of `(seed, step, stream, index)`
//! ([`stream`]): SplitMix64 finalisers hash the key, Box–Muller turns two
//! hashes into a normal. No state but `(seed, step counter)`, so results do
//! not depend on the thread count or the order of evaluation, and a resumed
//! run (whose state carries the step counter) continues bit for bit; no
//! allocation.
//!
//! # Built so far
//!
//! [`stream`] (the normals), [`eigen`] (the small symmetric
//! eigen-decomposition), [`lanczos`] (the square root with its workspace),
//! [`projection`] (`P`, and the noise velocities of a simulation,
//! [`crate::Simulation::thermal_velocities`]), [`drift`] (one random finite
//! difference, [`crate::Simulation::thermal_drift`]), [`workspace`] (their
//! buffers, and the step's). The temperature is `Params::kbt` (range
//! [`projection::KBT`]), the seed `Options::thermal_seed`; with `kbt > 0`
//! `Simulation::new` allocates the step's buffers ([`workspace::ThermalStep`],
//! counted in `Simulation::footprint`) and `Simulation::step` is the
//! Euler–Maruyama step above ([`crate::simulation::step`]). Not yet: the Boltzmann
//! equilibrium test, the cost benchmarks.
//!
pub mod drift;
pub mod eigen;
pub mod lanczos;
pub mod projection;
pub mod stream;
pub mod workspace;
