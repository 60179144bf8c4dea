//! The Stokes mobility problem of rigid disks in a viscous solvent (paper
//! eqs. stokes–force): given the force `F_i` and torque `T_i` applied to each
//! disk and a background flow `u_inf`, find the rigid velocities
//! `(v_i, omega_i)` such that the Stokes flow `u -> u_inf` with
//! `u = v_i + omega_i (x - a_i)^perp` on each circle exerts `-F_i`, `-T_i` on
//! disk `i`.
//!
//! # Formulation: the double layer plus Stokeslets and rotlets, in closed form
//!
//! The paper represents the velocity (eq. velocity) as
//! `u = u_inf + D[eta] + sum_j (S(x, a_j) F_j + R(x, a_j) T_j)`. Outside a
//! circle the double layer of a trigonometric density is a force- and
//! torque-free Stokes field decaying at infinity, hence the unique such field
//! with its exterior trace; on a circle these fields have closed forms, the
//! Fourier–Laurent (Goursat) series of [`exterior`]. So here each disk's double
//! layer is written directly as that series, parametrised by its trace: the
//! unknown of disk `i` is the trace itself at its `N` nodes,
//! `Y_i = M_i - v_i - omega_i (x - a_i)^perp` ([`interaction`]). The double
//! layer's three rigid-motion modes (the exterior limit `+1/2 eta + D[eta]`
//! annihilates rigid densities) are replaced by the rigid velocities: mode 0 of
//! `Y_i` is `-v_i`, the imaginary part of mode 1 is `-omega_i c_i`. The jump
//! sign is then settled by construction: no jump term is ever applied, and the
//! self-interaction of a disk is the identity, an exact block preconditioner.
//! `tests/stokes_jump_sign.rs` discretises the paper's eq. vel_BLM_rep
//! directly: with `+1/2 eta` it reproduces the single-disk laws; with the
//! printed `-1/2 eta` the system is singular (the normal density is in its
//! kernel).
//!
//! The system `Y + C Y = -u_inf - sum_j (S F_j + R T_j)` at the nodes is of the
//! second kind and is solved by GMRES ([`mobility`]). Cross terms `C` are exact
//! evaluations of the other disks' Laurent series at the target nodes: no
//! quadrature, so near-contact pairs are as accurate as their traces'
//! N-point interpolation allows. For two disks of radius `c` at centre
//! distance `d` the traces' Fourier modes decay like `rho^n`,
//! `rho = p / c`, `p = d/2 - sqrt(d^2/4 - c^2)` (the limit point of the images
//! of one disk in the other); velocities converge like `rho^N` and the
//! fluid velocity between nodes like `rho^(N/2)`. Everything is written in the
//! disks' own frames ([`frames`]), with nodes attached to the directors, so
//! results turn with the configuration to round-off.
//!
//! The 2D source `conj(w)` (real part of mode 1) is force- and torque-free but
//! carries flux; it is zero in the exact solution (every boundary velocity is
//! divergence-free) and is kept so the system stays square; its amplitude
//! measures truncation.
//!
//! The layer potentials themselves, the paper's double layer and the
//! Stokeslet single layer of any trigonometric density on the circles, are
//! evaluated in the same closed form by [`layer`] (building blocks for callers;
//! the solve does not need them).
//!
//! Cost of one operator application: `O(Nb^2 N^2)` (every pair, every node,
//! every mode) on the direct path ([`interaction`], the reference). A
//! workspace made by [`MobilityWorkspace::new_tree`] sums the same fields
//! through an adaptive quadtree ([`hierarchy`]): the disks of nearby leaves
//! exactly as the direct path, however close, and far boxes through Goursat
//! multipole and local expansions ([`multipole`]: the Laurent and Taylor
//! shifts of `phi` and `chi`, with the `chi` shift `conj(c2 - c1) phi'`),
//! of the order that meets the tree tolerance; `O(Nb)` in time and memory.
//! Measured on a random box of 2 000 disks at `N = 16` (this 2-core
//! machine, one core, loaded): one application 0.15 s at tolerance 1e-2,
//! 0.3–0.5 s at 1e-13, against 1.5–3.5 s direct (before the changes whose
//! instruction counts [`hierarchy`] lists: about half the instructions at
//! 1e-2, 0.7 times at 1e-6, then near disk pairs translated disk to disk
//! and real-shift translations: 2.1 times fewer again at 1e-2, 1.75 at
//! 1e-6; the seconds above are not measured again); GMRES iterations flat in
//! `Nb` (27, 32, 34, 33 at 60, 600, 2 000, 5 000 disks at 1e-13).

pub mod complex;
pub mod exterior;
pub mod field;
pub mod frames;
pub mod gradient;
pub mod hierarchy;
pub mod interaction;
pub mod isolated;
pub mod layer;
pub mod mobility;
pub mod multipole;
pub mod singularity;

pub use field::fluid_velocity;
pub use frames::node_positions;
pub use gradient::fluid_velocity_gradient;
pub use isolated::isolated_mobility;
pub use mobility::{
    solve_mobility, solve_mobility_from, MobilityInfo, MobilityInput, MobilityWorkspace,
};
