//! The C structs of the ABI and their versioning.
//!
//! Every struct begins with `size_t struct_size`, which the caller sets to
//! the `sizeof` of the struct in the header it was compiled with, before any
//! call that reads or writes the struct (`janus_*_default` included). The
//! library accepts the size of every prefix of the fields, as an older and
//! shorter header would have declared it: fields beyond `struct_size` take
//! their defaults on input, and are never written on output (the library
//! touches exactly the caller's `struct_size` bytes). A size that is not a
//! field boundary of a prefix (smaller than `struct_size` plus the first
//! field, cutting a field, or larger than the library knows) is
//! `JANUS_STATUS_BAD_STRUCT_SIZE`, and nothing is read or written. New
//! fields are only ever appended.

use core::ffi::c_void;
use core::mem::{offset_of, size_of};

use crate::boundary::non_null;
use crate::status::{fail, janus_status};

/// A struct that starts with `struct_size` and may be read or written as a
/// prefix.
///
/// # Safety
/// `Self` is `#[repr(C)]`, its first field is `struct_size: usize`, every bit
/// pattern of its fields is valid, and [`Versioned::BOUNDARIES`] lists the
/// offsets of its fields after the first (the sizes of its prefixes
/// with at least one field) followed by its size.
pub(crate) unsafe trait Versioned: Copy {
    /// The C name of the struct, for error messages.
    const NAME: &'static str;
    /// Every accepted `struct_size`, increasing.
    const BOUNDARIES: &'static [usize];
    /// The defaults, with `struct_size` = `size_of::<Self>()`.
    fn defaults() -> Self;
    fn set_size(&mut self, size: usize);
}

/// Declares the accepted sizes of a struct from the names of its fields after
/// `struct_size`, in order.
macro_rules! boundaries {
    ($t:ty; $first:ident $(, $field:ident)*) => {
        &[$(offset_of!($t, $field),)* size_of::<$t>()]
    };
}

/// `Ok` when `size` is an accepted `struct_size` of `T`.
fn check_size<T: Versioned>(size: usize, what: &str) -> Result<(), janus_status> {
    match T::BOUNDARIES.contains(&size) {
        true => Ok(()),
        false => Err(fail(
            janus_status::BadStructSize,
            format_args!(
                "{what}.struct_size = {size} is not the size of a version of {0} \
                 (one of {1:?}): set it to sizeof({0}) before the call",
                T::NAME,
                T::BOUNDARIES
            ),
        )),
    }
}

/// `Ok` when the caller's struct at `p` has an accepted `struct_size`.
///
/// # Safety
/// `p` must be NULL or point to a readable `size_t`.
pub(crate) unsafe fn check<T: Versioned>(p: *const T, what: &str) -> Result<(), janus_status> {
    non_null(p, what)?;
    // SAFETY: every accepted struct starts with a size_t.
    check_size::<T>(unsafe { p.cast::<usize>().read_unaligned() }, what)
}

/// Reads the caller's struct at `p`: its `struct_size` bytes over the defaults.
///
/// # Safety
/// `p` must be NULL or point to at least `struct_size` readable bytes that
/// start with a `size_t`.
pub(crate) unsafe fn read<T: Versioned>(p: *const T, what: &str) -> Result<T, janus_status> {
    non_null(p, what)?;
    // SAFETY: every accepted struct starts with a size_t.
    let size = unsafe { p.cast::<usize>().read_unaligned() };
    check_size::<T>(size, what)?;
    let mut value = T::defaults();
    // SAFETY: the caller provides `size <= size_of::<T>()` bytes, each field
    // accepts any bit pattern, and `value` is a distinct local.
    unsafe {
        core::ptr::copy_nonoverlapping(p.cast::<u8>(), (&mut value as *mut T).cast::<u8>(), size)
    };
    value.set_size(size_of::<T>());
    Ok(value)
}

/// Writes the prefix of `value` that the caller's struct at `p` holds.
///
/// # Safety
/// `p` must be NULL or point to at least `struct_size` writable bytes that
/// start with a `size_t`.
pub(crate) unsafe fn write<T: Versioned>(
    p: *mut T,
    mut value: T,
    what: &str,
) -> Result<(), janus_status> {
    non_null(p, what)?;
    // SAFETY: every accepted struct starts with a size_t.
    let size = unsafe { p.cast::<usize>().read_unaligned() };
    check_size::<T>(size, what)?;
    value.set_size(size);
    // SAFETY: the caller provides `size <= size_of::<T>()` writable bytes.
    unsafe {
        core::ptr::copy_nonoverlapping((&value as *const T).cast::<u8>(), p.cast::<u8>(), size)
    };
    Ok(())
}

macro_rules! versioned {
    ($t:ty, $defaults:expr; $($field:ident),+) => {
        // SAFETY: `#[repr(C)]`, first field `struct_size`, fields are numbers,
        // nullable function pointers or raw pointers, listed in order.
        unsafe impl Versioned for $t {
            const NAME: &'static str = stringify!($t);
            const BOUNDARIES: &'static [usize] = boundaries!($t; $($field),+);
            fn defaults() -> Self {
                $defaults
            }
            fn set_size(&mut self, size: usize) {
                self.struct_size = size;
            }
        }
    };
}

/// Physical parameters (paper section III). Units: nm, ns, pN. Each has a
/// valid range; `janus_simulation_create` refuses a value outside it with
/// INVALID_PARAMETER naming the parameter (NON_FINITE, NON_POSITIVE for NaN,
/// infinite or non-positive values).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct janus_params {
    /// `sizeof(janus_params)` of the caller's header.
    pub struct_size: usize,
    /// Screening length `rho` of the water order parameter, nm. Valid:
    /// `rho / c` in [1e-4, 1e6] for every radius `c` (below, a step's time
    /// grows like `c / rho` without bound; above, forces grow like `rho / c`,
    /// tested converged to 1e8). Default 5.
    pub rho: f64,
    /// Interfacial tension `gamma`, pN/nm, in (0, 1e6] (forces are
    /// proportional to it; the bound keeps them and the velocities far from
    /// overflow). Default 4.1.
    pub gamma: f64,
    /// Repulsion modulus `M`, pN, in [0, 1e6] (as `gamma`). Default 2.
    pub repulsion_modulus: f64,
    /// Repulsion distance `rho0`, nm, in [1e-3, 1e3] (the range of the
    /// radii; the repulsion force is `M / rho0` times an order-one profile).
    /// Default 0.5.
    pub repulsion_distance: f64,
    /// Solvent viscosity `mu`, pN ns / nm^2, in [1e-6, 1e6] (velocities are
    /// proportional to `1/mu`: at 1e-310 they were infinite). Default 1
    /// (water).
    pub mu: f64,
    /// Thermal energy `kBT`, pN nm, in [0, 100] (room temperature 4.11; 100
    /// is 24 times it). 0 switches thermal noise off: steps are then the
    /// deterministic Adams–Bashforth 2 steps, bit for bit as without this
    /// field. Above 0 every step is Euler–Maruyama (weak order 1) with
    /// Brownian noise of covariance `2 kBT A dt`, `A = P M P + m Q`: the
    /// grand mobility `M` on the zero-net-force subspace (projector `P`),
    /// the free-draining `m = mean (1/2 - ln c)/(4 pi mu)` on the net-force
    /// modes `Q = I - P` (an isolated disk diffuses at its isolated-disk
    /// mobility, the mean centre of the particles at `kBT m / Nb`; radii
    /// must then be below e^(1/2) nm, else INVALID_PARAMETER naming `kbt`),
    /// and the drift `kBT div (P M P)` (README, Thermal fluctuations); the
    /// random numbers are a function of `janus_options.thermal_seed` and the
    /// step count.
    /// Appended (a caller's shorter struct, from a header without it, gets
    /// 0). Default 0.
    pub kbt: f64,
    /// The thermal step's hard core, nm, in [0, 1e3] (else INVALID_PARAMETER;
    /// NaN NON_FINITE): with `kbt > 0`, a step whose move would bring a pair
    /// closer than this gap, or into overlap, is rejected — the particles
    /// stay, time and the step count advance, and the step report's
    /// `rejected` is 1 — the Metropolis rule for a hard core (README,
    /// Thermal fluctuations). 0: only moves that overlap or come closer than
    /// the drift's clearance (13e-4 times the smallest radius, 1.6e-3 nm
    /// for 1.25 nm) are rejected. Unused with `kbt = 0`. Appended last (a caller's shorter struct gets 0).
    /// Default 0.
    pub contact_gap: f64,
}

versioned!(janus_params, {
    let p = kernel::Params::default();
    janus_params {
        struct_size: size_of::<janus_params>(),
        rho: p.rho,
        gamma: p.gamma,
        repulsion_modulus: p.repulsion_modulus,
        repulsion_distance: p.repulsion_distance,
        mu: p.mu,
        kbt: p.kbt,
        contact_gap: p.contact_gap,
    }
}; rho, gamma, repulsion_modulus, repulsion_distance, mu, kbt, contact_gap);

impl janus_params {
    pub(crate) fn to_kernel(self) -> kernel::Params {
        kernel::Params {
            rho: self.rho,
            gamma: self.gamma,
            repulsion_modulus: self.repulsion_modulus,
            repulsion_distance: self.repulsion_distance,
            mu: self.mu,
            kbt: self.kbt,
            contact_gap: self.contact_gap,
        }
    }
}

/// A background velocity field supplied by the caller: writes the velocity
/// `(*u, *v)` in nm/ns at the point `(x, y)` in nm. `user` is the
/// `flow_user` pointer of the options, passed through untouched. NULL when
/// there is none.
pub type janus_velocity_fn =
    Option<unsafe extern "C" fn(x: f64, y: f64, u: *mut f64, v: *mut f64, user: *mut c_void)>;

/// The kind of background flow, for `janus_options.flow`.
#[repr(i64)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum janus_flow {
    /// Quiescent solvent.
    None = 0,
    /// Linear shear `u_inf = (shear_rate * y, 0)`.
    Shear = 1,
    /// Taylor–Green `u_inf = V0 (-cos(x/l) sin(y/l), sin(x/l) cos(y/l))` with
    /// `V0 = taylor_green_amplitude`, `l = taylor_green_length`.
    TaylorGreen = 2,
    /// The caller's `flow_callback(x, y, &u, &v, flow_user)`.
    Callback = 3,
}

/// How both solves sum the particles' interactions, for
/// `janus_options.interactions`.
#[repr(i64)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum janus_interactions {
    /// The tree from `JANUS_TREE_CROSSOVER` particles on (from
    /// `JANUS_TREE_CROSSOVER_TIGHT` when `gmres_tol < JANUS_TREE_CROSSOVER_TOL`),
    /// every pair directly below (the default).
    Auto = 0,
    /// Every pair directly: the dense interaction matrix (`8 (N nb)^2`
    /// bytes) and every disk's Stokes field at every other disk's nodes; the
    /// reference, `O(nb^2)` in time and memory.
    Direct = 1,
    /// Through an adaptive quadtree: nearby disks exactly, far boxes through
    /// multipole and local expansions to `gmres_tol`; `O(nb)` in time and
    /// memory.
    Tree = 2,
}

/// The particle count from which `JANUS_INTERACTIONS_AUTO` takes the tree
/// when `gmres_tol >= JANUS_TREE_CROSSOVER_TOL` (measured: `TREE_CROSSOVER`'s
/// doc in the kernel). (Equal to the kernel's `TREE_CROSSOVER`, a test checks.)
pub const JANUS_TREE_CROSSOVER: i64 = 100;

/// The particle count from which `JANUS_INTERACTIONS_AUTO` takes the tree
/// when `gmres_tol < JANUS_TREE_CROSSOVER_TOL` (the default 1e-13).
/// (Equal to the kernel's `TREE_CROSSOVER_TIGHT`, a test checks.)
pub const JANUS_TREE_CROSSOVER_TIGHT: i64 = 400;

/// The GMRES tolerance from which (and looser) `JANUS_TREE_CROSSOVER`
/// applies. (Equal to the kernel's `TREE_CROSSOVER_TOL`, a test checks.)
pub const JANUS_TREE_CROSSOVER_TOL: f64 = 1e-6;

/// The most threads a handle's pool may have (`janus_options.threads`).
/// More threads than cores never helps (results are the same for every
/// count); the cap bounds the time and memory a pool's creation takes.
pub const JANUS_MAX_THREADS: i64 = 256;

/// Numerical options, physics switches, background flow and threads.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct janus_options {
    /// `sizeof(janus_options)` of the caller's header.
    pub struct_size: usize,
    /// Collocation points per particle `N`, even and >= 8. Default 16.
    pub points: i64,
    /// GMRES relative residual tolerance of both solves, in (0, 1) (at 1,
    /// `x = 0` meets it after no iteration: a wrong answer). Default 1e-13.
    pub gmres_tol: f64,
    /// GMRES restart length (>= 1). Default 40.
    pub gmres_restart: i64,
    /// GMRES maximum number of iterations (>= 0). Default 1000.
    pub gmres_max_iters: i64,
    /// Hydrophobic attraction on (nonzero) or off (0). Default on.
    pub hydrophobic: i64,
    /// Steric repulsion on (nonzero) or off (0). Default on.
    pub repulsion: i64,
    /// Many-body hydrodynamics on (nonzero) or off (0: each particle moves
    /// with the exact mobility of an isolated disk). Default on.
    pub hydrodynamics: i64,
    /// A `janus_flow` value. Default `JANUS_FLOW_NONE`.
    pub flow: i64,
    /// Shear rate `gdot`, 1/ns, for `JANUS_FLOW_SHEAR`, in [-1e6, 1e6] (with
    /// coordinates within 1e6 nm every background velocity stays finite).
    /// Default 0.
    pub shear_rate: f64,
    /// Taylor–Green amplitude `V0`, nm/ns, in [-1e6, 1e6]. Default 0.
    pub taylor_green_amplitude: f64,
    /// Taylor–Green cell length `l`, nm, in [1e-3, 1e6] (below, a cell is
    /// smaller than any particle and its phase at the largest coordinates is
    /// rounded by more than 1e-7 rad). Default 2.
    pub taylor_green_length: f64,
    /// The velocity field for `JANUS_FLOW_CALLBACK`; NULL otherwise. It is
    /// called from the handle's worker thread during steps and field
    /// evaluations, one call at a time, and must neither unwind nor
    /// `longjmp` out. Default NULL.
    pub flow_callback: janus_velocity_fn,
    /// Passed to `flow_callback` untouched; must stay valid while the handle
    /// lives. Default NULL.
    pub flow_user: *mut c_void,
    /// Threads of the handle's own pool: 1 runs serially, 0 lets the pool
    /// choose (RAYON_NUM_THREADS or the number of CPUs, at most
    /// `JANUS_MAX_THREADS`), k in 2..=`JANUS_MAX_THREADS` uses k; anything
    /// else is INVALID_PARAMETER. Results are bit for bit the same for every
    /// count. Default 1.
    pub threads: i64,
    /// Truncation of the neighbours' translated series in the force stage,
    /// relative to the largest coefficient, in (0, 1). Default 1e-17
    /// (round-off).
    pub series_tol: f64,
    /// The accuracy knob: when > 0 (and < 1), the relative accuracy of
    /// forces, torques and velocities; `janus_simulation_create` then picks
    /// `points`, `gmres_tol` and `series_tol` from it and the particles,
    /// replacing the values given (read them back with
    /// `janus_simulation_resolution`). 0 = off; NaN or infinite is
    /// NON_FINITE, other values outside (0, 1) INVALID_PARAMETER. Default 0.
    pub tolerance: f64,
    /// With `tolerance`: the smallest surface gap (nm) to resolve; 0 = the
    /// particles' own closest pair (nonzero without `tolerance` is
    /// INVALID_PARAMETER; NaN or infinite NON_FINITE; negative
    /// NON_POSITIVE). Default 0.
    pub design_gap: f64,
    /// The seed of the thermal noise (used when `janus_params.kbt > 0`), in
    /// [0, 2^63 - 1] (negative is INVALID_PARAMETER): step `n`'s random
    /// numbers are a function of `(thermal_seed, n)` alone, so results do
    /// not depend on `threads`, and a state saved and set back (its step
    /// count) continues bit for bit. Appended (a caller's shorter struct
    /// gets the default). Default 16.
    pub thermal_seed: i64,
    /// A `janus_interactions` value: how both solves sum the particles'
    /// interactions (any other value is INVALID_PARAMETER). Appended (a
    /// caller's shorter struct gets the default). Default
    /// `JANUS_INTERACTIONS_AUTO`. (An `int64_t` like every other field:
    /// a narrower one would leave padding bytes in the struct.)
    pub interactions: i64,
    /// The most mobility products the thermal noise's Lanczos square root
    /// may take in one step (used when `janus_params.kbt > 0`), in [1,
    /// 1000] (else INVALID_PARAMETER at creation, the detail naming it): a
    /// step whose square root has
    /// not converged within them is NO_CONVERGENCE, its detail naming the
    /// products, the last relative change and the tolerance, and the state
    /// is unchanged. Appended (a caller's shorter struct gets the
    /// default). Default 100.
    pub sqrt_max_products: i64,
    /// Nonzero: each step's two GMRES solves start from the previous step's
    /// solutions instead of their right-hand sides (the same stopping rule:
    /// results agree with a cold start to `gmres_tol`, in fewer
    /// iterations). A run then continues bit for bit only when the
    /// solutions are saved and set back with the state
    /// (`janus_simulation_get_solver_guess`, `..._set_solver_guess`, after
    /// `janus_simulation_set_state`, which drops them). The parts
    /// (`janus_simulation_hydrophobic_forces`, `janus_simulation_mobility`,
    /// the thermal noise) start cold and keep nothing. Appended last (a
    /// caller's shorter struct gets the default). Default 0.
    pub warm_start: i64,
}

versioned!(janus_options, {
    let o = kernel::Options::default();
    janus_options {
        struct_size: size_of::<janus_options>(),
        points: o.points as i64,
        gmres_tol: o.gmres.tol,
        gmres_restart: o.gmres.restart as i64,
        gmres_max_iters: o.gmres.max_iters as i64,
        hydrophobic: o.effects.hydrophobic as i64,
        repulsion: o.effects.repulsion as i64,
        hydrodynamics: o.effects.hydrodynamics as i64,
        flow: janus_flow::None as i64,
        shear_rate: 0.0,
        taylor_green_amplitude: 0.0,
        taylor_green_length: 2.0,
        flow_callback: None,
        flow_user: core::ptr::null_mut(),
        threads: 1,
        series_tol: o.series_tol,
        tolerance: 0.0,
        design_gap: 0.0,
        thermal_seed: o.thermal_seed as i64,
        interactions: janus_interactions::Auto as i64,
        sqrt_max_products: o.sqrt_max_products as i64,
        warm_start: o.warm_start as i64,
    }
}; points, gmres_tol, gmres_restart, gmres_max_iters, hydrophobic, repulsion,
   hydrodynamics, flow, shear_rate, taylor_green_amplitude, taylor_green_length,
   flow_callback, flow_user, threads, series_tol, tolerance, design_gap, thermal_seed,
   interactions, sqrt_max_products, warm_start);

/// Parameters of `janus_gmres`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct janus_gmres_params {
    /// `sizeof(janus_gmres_params)` of the caller's header.
    pub struct_size: usize,
    /// Stop when `||b - A x|| <= tol ||b||`, in (0, 1). Default 1e-13.
    pub tol: f64,
    /// Krylov dimension before restart (>= 1). Default 40.
    pub restart: i64,
    /// Maximum number of inner iterations over all cycles (>= 0). Default 1000.
    pub max_iters: i64,
}

versioned!(janus_gmres_params, {
    let g = kernel::solve::GmresParams::default();
    janus_gmres_params {
        struct_size: size_of::<janus_gmres_params>(),
        tol: g.tol,
        restart: g.restart as i64,
        max_iters: g.max_iters as i64,
    }
}; tol, restart, max_iters);

/// The outcome of `janus_gmres`, written also when it did not converge.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct janus_gmres_info {
    /// `sizeof(janus_gmres_info)` of the caller's header.
    pub struct_size: usize,
    /// Inner (Arnoldi) iterations over all cycles.
    pub iterations: i64,
    /// True relative residual `||b - A x|| / ||b||` of the returned `x`.
    pub residual: f64,
}

versioned!(janus_gmres_info, janus_gmres_info {
    struct_size: size_of::<janus_gmres_info>(),
    iterations: 0,
    residual: 0.0,
}; iterations, residual);

/// What one `janus_simulation_step` did.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct janus_step_report {
    /// `sizeof(janus_step_report)` of the caller's header.
    pub struct_size: usize,
    /// GMRES iterations of the screened-Laplace solve; -1 if it did not run.
    pub hydrophobic_iterations: i64,
    /// Its final relative residual; 0 if it did not run.
    pub hydrophobic_residual: f64,
    /// GMRES iterations of the many-body Stokes solve; -1 if it did not run.
    pub mobility_iterations: i64,
    /// Its final relative residual; 0 if it did not run.
    pub mobility_residual: f64,
    /// 1 if the repulsion stage ran, else 0.
    pub repulsion: i64,
    /// 1 if a background flow was sampled, else 0.
    pub flow: i64,
    /// Screened-Laplace exterior fields evaluated at a point.
    pub screened_laplace_evaluations: i64,
    /// Stokes exterior fields evaluated at a point.
    pub stokes_evaluations: i64,
    /// Background-flow samples (calls of a callback flow).
    pub flow_samples: i64,
    /// Wall time of the hydrophobic stage, s.
    pub seconds_hydrophobic: f64,
    /// Wall time of the repulsion stage, s.
    pub seconds_repulsion: f64,
    /// Wall time of the flow sampling, s.
    pub seconds_flow: f64,
    /// Wall time of the mobility stage, s.
    pub seconds_mobility: f64,
    /// Wall time of the Adams–Bashforth update, s.
    pub seconds_advance: f64,
    /// 1 if the temperature is on and the step's move was rejected by the
    /// hard core (`janus_params.contact_gap`): the particles stayed, time
    /// advanced; else 0. Appended last (a caller's shorter struct does not
    /// get it).
    pub rejected: i64,
}

versioned!(janus_step_report, janus_step_report::from_kernel(&Default::default());
    hydrophobic_iterations, hydrophobic_residual, mobility_iterations, mobility_residual,
    repulsion, flow, screened_laplace_evaluations, stokes_evaluations, flow_samples,
    seconds_hydrophobic, seconds_repulsion, seconds_flow, seconds_mobility, seconds_advance,
    rejected);

impl janus_step_report {
    pub(crate) fn from_kernel(r: &kernel::StepReport) -> Self {
        let solve = |s: Option<kernel::step::SolveReport>| {
            s.map_or((-1, 0.0), |s| (s.iterations as i64, s.residual))
        };
        let (hi, hr) = solve(r.hydrophobic);
        let (mi, mr) = solve(r.mobility);
        let t = r.seconds.unwrap_or_default();
        janus_step_report {
            struct_size: size_of::<janus_step_report>(),
            hydrophobic_iterations: hi,
            hydrophobic_residual: hr,
            mobility_iterations: mi,
            mobility_residual: mr,
            repulsion: r.repulsion as i64,
            flow: r.flow as i64,
            screened_laplace_evaluations: r.counts.screened_laplace as i64,
            stokes_evaluations: r.counts.stokes as i64,
            flow_samples: r.counts.flow_samples as i64,
            seconds_hydrophobic: t.hydrophobic,
            seconds_repulsion: t.repulsion,
            seconds_flow: t.flow,
            seconds_mobility: t.mobility,
            seconds_advance: t.advance,
            rejected: r.rejected as i64,
        }
    }
}

/// Diagnostics of the current state (paper section IV).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct janus_diagnostics {
    /// `sizeof(janus_diagnostics)` of the caller's header.
    pub struct_size: usize,
    /// Hydrophobic free energy (eq. free_energy), pN (energy per unit length).
    pub energy_hydrophobic: f64,
    /// Repulsion energy, pN.
    pub energy_repulsion: f64,
    /// Orientational order `S2` (eq. S2; 1/4 for isotropic directors).
    pub s2: f64,
    /// Local order `S2~` with neighbours within `4c` (eq. localS2), `c` the
    /// largest radius; NaN when every particle is isolated.
    pub local_s2: f64,
    /// Strain parameter `E` (eq. SP) against the reference configuration;
    /// NaN when undefined (fewer than three particles, collinear neighbours).
    pub strain: f64,
    /// Solid area fraction of the assembly.
    pub area_fraction: f64,
    /// Centre of mass, x, nm.
    pub center_x: f64,
    /// Centre of mass, y, nm.
    pub center_y: f64,
    /// The smallest surface gap over all pairs, nm (infinity for one
    /// particle).
    pub closest_gap: f64,
    /// The accuracy model's relative error estimate at the simulation's
    /// points per particle and the current worst pair (`tolerance` in
    /// `janus_options`): above the requested tolerance, pairs have come
    /// closer than the points resolve.
    pub predicted_error: f64,
}

versioned!(janus_diagnostics, janus_diagnostics {
    struct_size: size_of::<janus_diagnostics>(),
    energy_hydrophobic: 0.0,
    energy_repulsion: 0.0,
    s2: 0.0,
    local_s2: f64::NAN,
    strain: f64::NAN,
    area_fraction: 0.0,
    center_x: 0.0,
    center_y: 0.0,
    closest_gap: f64::INFINITY,
    predicted_error: 0.0,
}; energy_hydrophobic, energy_repulsion, s2, local_s2, strain, area_fraction, center_x, center_y,
   closest_gap, predicted_error);

impl janus_diagnostics {
    pub(crate) fn from_kernel(d: &kernel::observe::Diagnostics) -> Self {
        janus_diagnostics {
            struct_size: size_of::<janus_diagnostics>(),
            energy_hydrophobic: d.energy.hydrophobic,
            energy_repulsion: d.energy.repulsion,
            s2: d.s2,
            local_s2: d.local_s2.unwrap_or(f64::NAN),
            strain: d.strain.unwrap_or(f64::NAN),
            area_fraction: d.area_fraction,
            center_x: d.center_of_mass[0],
            center_y: d.center_of_mass[1],
            closest_gap: d.closest_gap,
            predicted_error: d.predicted_error,
        }
    }
}

/// Fills the caller's struct at `p` with the defaults: its `struct_size`
/// bytes, nothing beyond.
///
/// # Safety
/// `p` must be NULL or point to at least `struct_size` writable bytes that
/// start with a `size_t`.
unsafe fn fill_defaults<T: Versioned>(p: *mut T, what: &str) -> janus_status {
    crate::boundary::guard(|| unsafe { write(p, T::defaults(), what) })
}

/// Fills `*params` with the paper's parameters. Set
/// `params->struct_size = sizeof(janus_params)` first: exactly that many
/// bytes are written (an older header's shorter struct receives its prefix).
///
/// Errors: NULL_POINTER, BAD_STRUCT_SIZE (`struct_size` 0, unset, cutting a
/// field or larger than this library's struct); then nothing is written.
///
/// # Safety
/// `params` must be NULL or point to `struct_size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn janus_params_default(params: *mut janus_params) -> janus_status {
    unsafe { fill_defaults(params, "params") }
}

/// Fills `*options` with the defaults. Set
/// `options->struct_size = sizeof(janus_options)` first; errors and bytes
/// written as for `janus_params_default`.
///
/// # Safety
/// `options` must be NULL or point to `struct_size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn janus_options_default(options: *mut janus_options) -> janus_status {
    unsafe { fill_defaults(options, "options") }
}

/// Fills `*params` with the GMRES defaults. Set
/// `params->struct_size = sizeof(janus_gmres_params)` first; errors and
/// bytes written as for `janus_params_default`.
///
/// # Safety
/// `params` must be NULL or point to `struct_size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn janus_gmres_params_default(
    params: *mut janus_gmres_params,
) -> janus_status {
    unsafe { fill_defaults(params, "params") }
}

/// Prepares `*info` for `janus_gmres` (values zero). Set
/// `info->struct_size = sizeof(janus_gmres_info)` first; errors and bytes
/// written as for `janus_params_default`.
///
/// # Safety
/// `info` must be NULL or point to `struct_size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn janus_gmres_info_default(info: *mut janus_gmres_info) -> janus_status {
    unsafe { fill_defaults(info, "info") }
}

/// Prepares `*report` for `janus_simulation_step` (iterations -1, the rest
/// zero). Set `report->struct_size = sizeof(janus_step_report)` first;
/// errors and bytes written as for `janus_params_default`.
///
/// # Safety
/// `report` must be NULL or point to `struct_size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn janus_step_report_default(report: *mut janus_step_report) -> janus_status {
    unsafe { fill_defaults(report, "report") }
}

/// Prepares `*diagnostics` for `janus_simulation_diagnostics`. Set
/// `diagnostics->struct_size = sizeof(janus_diagnostics)` first; errors and
/// bytes written as for `janus_params_default`.
///
/// # Safety
/// `diagnostics` must be NULL or point to `struct_size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn janus_diagnostics_default(
    diagnostics: *mut janus_diagnostics,
) -> janus_status {
    unsafe { fill_defaults(diagnostics, "diagnostics") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundaries_are_the_prefix_sizes() {
        assert_eq!(janus_params::BOUNDARIES, &[16, 24, 32, 40, 48, 56, 64]);
        assert_eq!(janus_gmres_info::BOUNDARIES, &[16, 24]);
        assert_eq!(
            *janus_options::BOUNDARIES.last().unwrap(),
            size_of::<janus_options>()
        );
    }

    #[test]
    fn a_prefix_is_read_over_the_defaults() {
        let mut old = janus_params::defaults();
        old.rho = 7.0;
        old.gamma = 1.0;
        old.struct_size = offset_of!(janus_params, repulsion_modulus);
        // What lies beyond struct_size must not be read.
        old.repulsion_modulus = f64::NAN;
        let got = unsafe { read(&old, "params") }.unwrap();
        assert_eq!((got.rho, got.gamma), (7.0, 1.0));
        assert_eq!(
            got.repulsion_modulus,
            janus_params::defaults().repulsion_modulus
        );
        assert_eq!(got.struct_size, size_of::<janus_params>());
    }

    /// `janus_options_default` on a buffer of the library's size holding an
    /// older caller's struct: the prefix gets the defaults, the bytes beyond
    /// it and every byte under a refused size stay as they were.
    #[test]
    fn defaults_fill_exactly_the_callers_struct_size() {
        #[repr(C, align(8))]
        struct Buffer([u8; size_of::<janus_options>()]);
        let old = offset_of!(janus_options, series_tol);
        let mut buf = Buffer([0xA5; size_of::<janus_options>()]);
        let p = buf.0.as_mut_ptr().cast::<janus_options>();
        unsafe { p.cast::<usize>().write(old) };
        assert_eq!(unsafe { janus_options_default(p) }, janus_status::Ok);
        let got = unsafe { read(p, "options") }.unwrap();
        let want = janus_options::defaults();
        assert_eq!((got.points, got.threads), (want.points, want.threads));
        assert_eq!(got.taylor_green_length, want.taylor_green_length);
        assert!(buf.0[old..].iter().all(|&b| b == 0xA5));
        for size in [0, 20, size_of::<janus_options>() + 8, usize::MAX] {
            let mut buf = Buffer([0xA5; size_of::<janus_options>()]);
            let p = buf.0.as_mut_ptr().cast::<janus_options>();
            unsafe { p.cast::<usize>().write(size) };
            let before = buf.0;
            assert_eq!(
                unsafe { janus_options_default(p) },
                janus_status::BadStructSize
            );
            assert_eq!(buf.0, before, "size {size}");
        }
        let mut text = [0u8; 256];
        let len = unsafe { crate::status::janus_last_error_message(text.as_mut_ptr().cast(), 256) };
        let text = core::str::from_utf8(&text[..len.min(255)]).unwrap();
        assert!(
            text.contains("options.struct_size") && text.contains("sizeof(janus_options)"),
            "{text}"
        );
        let null = core::ptr::null_mut();
        assert_eq!(
            unsafe { janus_options_default(null) },
            janus_status::NullPointer
        );
    }

    #[test]
    fn bad_sizes_are_refused_and_output_prefixes_respected() {
        let mut p = janus_params::defaults();
        for size in [0, 8, 20, 72, usize::MAX] {
            p.struct_size = size;
            assert_eq!(
                unsafe { read(&p, "params") }.unwrap_err(),
                janus_status::BadStructSize
            );
        }
        let mut info = janus_gmres_info {
            struct_size: 16,
            iterations: 0,
            residual: -1.0,
        };
        let full = janus_gmres_info {
            struct_size: 24,
            iterations: 9,
            residual: 0.5,
        };
        unsafe { write(&mut info, full, "info") }.unwrap();
        assert_eq!(
            (info.struct_size, info.iterations, info.residual),
            (16, 9, -1.0)
        );
    }
}
