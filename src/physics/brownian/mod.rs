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
//! # The 2D Stokes paradox: `P M P` on relative motion, free draining on the centre
//!
//! In unbounded 2D Stokes flow the Stokeslet grows like `-log r`, and the
//! grand mobility is not positive definite on the net-force modes: a
//! six-disk cluster's 18 x 18 `M` has two negative eigenvalues (issue 16:
//! -0.55 and -0.44 beside 16 positive ones). `M^{1/2}` does not exist there:
//! how a cluster's centre moves under a net force depends on the length at
//! which the Stokeslet vanishes (the kernel's unit, 1 nm), and no choice
//! makes it positive for every cluster. We split the generalised vectors with
//! the Euclidean orthogonal projector on zero net force and its complement,
//!
//! `P F = (fx - mean(fx), fy - mean(fy), torque)`, `Q = I - P`
//!
//! (`Q F` = the mean force on every particle, zero torque; the net torque is
//! not projected out), and take as the noise's mobility
//!
//! `A = P M P + m Q`, `m = mean_i (1/2 - ln c_i) / (4 pi mu)`
//!
//! ([`centre`]): the many-body mobility on the relative motions and the
//! rotations, and on the net-force modes the free-draining one, `Q D Q = m Q`
//! with `D` the isolated-disk mobilities of [`crate::physics::stokes::isolated`] (for
//! equal radii `m` is the isolated-disk mobility itself). `P M P` is
//! symmetric positive semi-definite (tested in `tests/brownian.rs`, `M` built
//! column by column through the mobility solve), its null space is `Q`'s
//! range, so `A` is positive definite, and
//! `A^{1/2} W = (P M P)^{1/2} P W + sqrt(m) Q W`: the noise velocity is
//! `sqrt(2 kBT / dt) A^{1/2} W` with `W` standard normal, the Lanczos root
//! below on `P W` and no square root for the constant `m Q` (the means of
//! `W` that `P` removed). So:
//!
//! - **an isolated disk diffuses exactly at the isolated-disk mobility**:
//!   `kBT (1/2 - ln c)/(4 pi mu)` in each direction, `kBT / (4 pi mu c^2)` in
//!   rotation (for one disk the many-body `M` is `D`, so `A = M`);
//! - **the particles' mean centre diffuses at `kBT m / Nb`** (`Nb` free
//!   draining disks), whatever the assembly: this is a regularisation of the
//!   2D Stokes paradox, not a hydrodynamic result (a real membrane or film
//!   cuts the logarithm off at its Saffman–Delbrück length, which the
//!   kernel's model does not have). It needs `m > 0`, every radius below
//!   `e^{1/2}` = 1.6487 nm: larger radii are refused when the temperature is
//!   on (`InvalidParameter` naming `kbt`);
//! - a pair's relative motion diffuses with its relative mobility
//!   `(e_j - e_i)^T M (e_j - e_i)` (a relative direction lies in `P`'s range).
//!
//! Fluctuation–dissipation, where the deterministic velocities stay `M F`
//! with the full `M`: the kernel's interparticle forces (hydrophobic,
//! repulsion) have zero net force (Newton's third law), so `F = P F`, and
//! both they and `M` depend on the relative coordinates and the angles
//! only (translation invariance). The relative coordinates and the angles,
//! `r = P q`, then obey `dr = [P M P F + kBT div (P M P)] dt + sqrt(2 kBT)
//! (P M P)^{1/2} dW`, a closed equation with the same mobility in drift,
//! divergence and noise, whose invariant density is `exp(-F(r)/kBT)`; the
//! centre, `Q q`, is carried by `Q M F` and its own noise and leaves `r`
//! alone. So the marginal of the relative coordinates is Boltzmann, while the
//! centre (not normalisable in an unbounded plane) diffuses. The constant
//! `m Q` has no divergence: the drift is that of `P M P`. An external net
//! force (the host's) still moves the centre through the full `M` (the
//! kernel's unit-dependent paradoxical mobility for an assembly, `m` exactly
//! for one disk), not through `m`: with a net external force on an
//! assembly, the centre's fluctuation and dissipation do not match.
//!
//! `M` is symmetric only to the discretisation error (`max|M - M^T|/max|M|`
//! is 5.7e-5 at `N = 16`, 3.3e-9 at `N = 32` for gaps of 0.6 nm, README; 3e-3
//! at `N = 16` for a 0.05 nm gap). The square root takes that of the
//! symmetric part `(A + A^T)/2` without forming it ([`lanczos`]: the Krylov
//! projection's symmetric part is the symmetric part's projection, positive
//! semi-definite whenever that is), so the covariance is that of the
//! symmetric part, wrong by `O(e)` relative like the deterministic mobility
//! itself: the noise is as accurate as the drift it must balance. (Found
//! while testing: with the tridiagonal of `alpha, beta` alone, a close pair
//! at `N = 16`, whose asymmetry is of the order of its squeeze mode's
//! eigenvalue, got negative Ritz values and every step was refused.)
//!
//! # The square root: Lanczos through the mobility solve
//!
//! `(P M P)^{1/2} b`, `b = P W` (written `A^{1/2} b` in this section and in
//! [`lanczos`], `A` the operator given by its products), by the Lanczos method (Chow and Saad, "Preconditioned Krylov
//! subspace methods for sampling multivariate Gaussian distributions", SIAM J.
//! Sci. Comput. 2014; Ando, Chow, Saad, Skolnick, J. Chem. Phys. 2012): with
//! `V_k` the orthonormal Krylov basis of `A` from `b` and `T_k = V_k^T A V_k`
//! tridiagonal, `A^{1/2} b ~ |b| V_k T_k^{1/2} e_1`, `T_k^{1/2}` from the
//! eigen-decomposition of the small `T_k` ([`eigen`]). `M` is never formed:
//! each iteration is one mobility solve. Stop when two consecutive iterates
//! differ by at most `tol` relative ([`projection::square_root_tolerance`]).
//! With the accuracy knob at a requested accuracy `a` (of the forces and
//! the velocities), `tol = a / 10`: the deterministic velocities `M F`
//! that the noise must balance are themselves accurate only to `a`, so a
//! covariance resolved to a tenth of that adds a tenth to the error of
//! the balance (the effective temperature of the fluctuation–dissipation
//! pair), and a tighter root buys nothing; it stays at least `10 t`, the
//! accuracy of the products it is built from (the knob picks the GMRES
//! tolerance `t` at 1e-4 of `a`). For 60 particles at `a` = 1e-2 this is
//! 19 mobility solves a step instead of 34 at `10 t` (README, "Thermal
//! noise"), and the root of the six-disk cluster lies within `a / 10` of
//! the dense one (`tests/brownian.rs`). Without the knob `tol = max(10
//! t, 1e-6)`: a square root resolved beyond the error of its products
//! buys nothing, and with it the covariance's relative bias is
//! `O(tol)`. The floor 1e-6: `10 t` at the default `t = 1e-13` was not
//! reached in 100 products for 60 particles (the last change 1e-7: every
//! thermal step refused; `examples/bench_step.rs --kbt`). A relative bias
//! of 1e-6 in the covariance is below the discretisation error at `N <= 24`
//! (README, accuracy study: 2e-3 to 5e-5 in a relaxed cluster) and would
//! take about 1e12 samples to see; at larger `N` with a tight GMRES
//! tolerance the noise is then the less accurate part, by at most that. A square root not converged in
//! its workspace's most products (`min(3 Nb, Options::sqrt_max_products)`, default 100) is `SquareRootNoConvergence` (the products,
//! the last relative change and the tolerance; C status
//! `JANUS_STATUS_NO_CONVERGENCE`), and nothing is written. Ritz values
//! below `-tol * max` mean `A` is not semi-definite: refused; those within
//! round-off of zero (the null directions of `P`) are set to zero.
//!
//! # The drift `kBT div M`: random finite differences
//!
//! `kBT div A ~ (kBT / delta) [A(q + delta/2 W~) - A(q - delta/2 W~)] W~`,
//! `W~` standard normal (from its own stream), `A` here `P M P` (the
//! constant `m Q` has no divergence), `delta` = 1e-4 of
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
//! [`crate::Simulation::thermal_velocities`]), [`centre`] (the net-force
//! modes' mobility `m` and noise), [`drift`] (one random finite
//! difference, [`crate::Simulation::thermal_drift`]), [`workspace`] (their
//! buffers, and the step's). The temperature is `Params::kbt` (range
//! [`projection::KBT`]), the seed `Options::thermal_seed`; with `kbt > 0`
//! `Simulation::new` allocates the step's buffers ([`workspace::ThermalStep`],
//! counted in `Simulation::footprint`) and `Simulation::step` is the
//! Euler–Maruyama step above ([`crate::simulation::step`]). Tested: free diffusion
//! (`tests/brownian_diffusion.rs`), a pair's Boltzmann equilibrium
//! (`tests/brownian_boltzmann.rs`, CI-sized); measured: the cost
//! (`examples/bench_step.rs --kbt`, at 60 particles). Not yet: a long
//! equilibrium run (near contact the discretised `P M P` turns indefinite at
//! `N = 16` and `24`: README), the cost at 1000 particles.
//!
pub mod centre;
pub mod drift;
pub mod eigen;
pub mod lanczos;
pub mod projection;
pub mod stream;
pub mod workspace;
