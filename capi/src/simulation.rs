//! The simulation handle: creation (on the heap or in caller memory), steps,
//! state, forces and velocities, diagnostics and fields.

use core::cell::UnsafeCell;
use core::sync::atomic::{AtomicU8, Ordering};

use kernel::buffer::Footprint;
use kernel::simulation::interactions::Interactions;
use kernel::simulation::PreviousView;
use kernel::solve::GmresParams;
use kernel::{Accuracy, Effects, Error, Options, Particles, Simulation, SolverGuess, StateView};

use crate::arena::{self, try_box};
use crate::boundary::{count, guard, input, non_null, output, positive_count, store};
use crate::executor::{thread_count, Executor};
use crate::flow::{flow_footprint, flow_of};
use crate::status::{fail, fail_with, janus_status};
use crate::structs::{
    self, janus_diagnostics, janus_interactions, janus_options, janus_params, janus_step_report,
};

/// An opaque simulation: the particles, the physics, the time-stepping state,
/// every buffer a step needs, and its own thread pool. Made by
/// `janus_simulation_create` or `janus_simulation_create_in`; free it with
/// `janus_simulation_free`. One handle must not be used from two threads at
/// once (such a call, like one from the handle's own flow callback, is
/// refused with `JANUS_STATUS_REENTRANT`); distinct handles are independent
/// and may be stepped concurrently.
pub struct janus_simulation {
    /// [`IDLE`], [`BUSY`] while a call runs, or [`POISONED`] after a panic.
    state: AtomicU8,
    /// Touched only by the call that moved `state` from `IDLE` to `BUSY`.
    inner: UnsafeCell<Handle>,
}

/// What a handle holds.
pub(crate) struct Handle {
    pub(crate) sim: Simulation,
    pub(crate) exec: Executor,
    /// The caller's buffer, for a handle made by `janus_simulation_create_in`.
    region: Option<arena::Carved>,
}

/// The states of a handle.
const IDLE: u8 = 0;
const BUSY: u8 = 1;
const POISONED: u8 = 2;

impl janus_simulation {
    fn new(sim: Simulation, exec: Executor) -> Self {
        janus_simulation {
            state: AtomicU8::new(IDLE),
            inner: UnsafeCell::new(Handle {
                sim,
                exec,
                region: None,
            }),
        }
    }
}

/// The kernel's options for the C options (counts checked here; the kernel
/// checks the rest when the simulation is made).
fn kernel_options(o: &janus_options) -> Result<Options, janus_status> {
    if o.tolerance == 0.0 && o.design_gap != 0.0 {
        return Err(fail(
            janus_status::InvalidParameter,
            format_args!("options.design_gap needs options.tolerance"),
        ));
    }
    Ok(Options {
        points: count(o.points, "options.points")?,
        gmres: GmresParams {
            tol: o.gmres_tol,
            restart: count(o.gmres_restart, "options.gmres_restart")?,
            max_iters: count(o.gmres_max_iters, "options.gmres_max_iters")?,
        },
        effects: Effects {
            hydrophobic: o.hydrophobic != 0,
            repulsion: o.repulsion != 0,
            hydrodynamics: o.hydrodynamics != 0,
        },
        series_tol: o.series_tol,
        accuracy: match o.tolerance {
            0.0 => None,
            tolerance => Some(Accuracy {
                tolerance,
                design_gap: match o.design_gap {
                    0.0 => None,
                    gap => Some(gap),
                },
            }),
        },
        thermal_seed: count(o.thermal_seed, "options.thermal_seed")? as u64,
        interactions: interactions_of(o.interactions)?,
        sqrt_max_products: count(o.sqrt_max_products, "options.sqrt_max_products")?,
        warm_start: o.warm_start != 0,
    })
}

/// The kernel's interaction path for `janus_options.interactions`.
fn interactions_of(value: i64) -> Result<Interactions, janus_status> {
    [
        (janus_interactions::Auto, Interactions::Auto),
        (janus_interactions::Direct, Interactions::Direct),
        (janus_interactions::Tree, Interactions::Tree),
    ]
    .into_iter()
    .find(|(c, _)| *c as i64 == value)
    .map(|(_, k)| k)
    .ok_or_else(|| {
        fail(
            janus_status::InvalidParameter,
            format_args!("options.interactions = {value} is not a janus_interactions value"),
        )
    })
}

/// The C particle arrays, each of length `nb`.
struct Arrays<'a> {
    x: &'a [f64],
    y: &'a [f64],
    theta: &'a [f64],
    b: &'a [f64],
    radius: &'a [f64],
}

impl Arrays<'_> {
    /// # Safety
    /// Each pointer must be NULL or point to `nb` readable doubles.
    unsafe fn from_raw(
        nb: i64,
        x: *const f64,
        y: *const f64,
        theta: *const f64,
        b: *const f64,
        radius: *const f64,
    ) -> Result<Self, janus_status> {
        let nb = positive_count(nb, "nb")?;
        // SAFETY: the caller's contract, forwarded.
        unsafe {
            Ok(Arrays {
                x: input(x, nb, "x")?,
                y: input(y, nb, "y")?,
                theta: input(theta, nb, "theta")?,
                b: input(b, nb, "b")?,
                radius: input(radius, nb, "radius")?,
            })
        }
    }

    fn particles(&self) -> Particles<'_> {
        Particles {
            x: self.x,
            y: self.y,
            theta: self.theta,
            b: self.b,
            radius: self.radius,
        }
    }
}

/// Everything a creation needs, read and checked.
struct Recipe {
    params: kernel::Params,
    options: janus_options,
    kernel_options: Options,
    /// The pool size, from `options.threads`.
    threads: usize,
}

/// The status of the kernel's error `e` in making `nb` particles: an
/// out-of-memory names the count.
fn creation_error(nb: usize, e: Error) -> janus_status {
    match e {
        Error::OutOfMemory { .. } => fail(
            janus_status::OutOfMemory,
            format_args!("nb = {nb} particles: {e}"),
        ),
        e => fail_with(e),
    }
}

impl Recipe {
    /// # Safety
    /// `params` and `options` must be NULL or valid for reads of their
    /// `struct_size` bytes.
    unsafe fn read(
        params: *const janus_params,
        options: *const janus_options,
    ) -> Result<Self, janus_status> {
        // SAFETY: the caller's contract, forwarded.
        let (p, o) = unsafe {
            (
                structs::read(params, "params")?,
                structs::read(options, "options")?,
            )
        };
        Ok(Recipe {
            params: p.to_kernel(),
            kernel_options: kernel_options(&o)?,
            threads: thread_count(o.threads)?,
            options: o,
        })
    }

    /// The simulation of `arrays` (allocating on this thread's mode).
    fn simulation(&self, arrays: &Arrays) -> Result<Simulation, janus_status> {
        let flow = flow_of(&self.options)?;
        Simulation::new(self.params, self.kernel_options, flow, arrays.particles())
            .map_err(|e| creation_error(arrays.x.len(), e))
    }

    /// The handle of `arrays` with the pool `exec` (allocating on this
    /// thread's mode).
    fn handle(
        &self,
        arrays: &Arrays,
        exec: Executor,
    ) -> Result<Box<janus_simulation>, janus_status> {
        let sim = self.simulation(arrays)?;
        try_box(janus_simulation::new(sim, exec))
    }

    /// The handle's thread pool, always on the system heap: its threads
    /// outlive any single call.
    fn executor(&self) -> Result<Executor, janus_status> {
        Executor::new(self.threads)
    }

    /// The kernel options for `arrays`: with the accuracy knob, the points,
    /// GMRES and series tolerances it picks for them.
    fn options_for(&self, arrays: &Arrays) -> Result<Options, janus_status> {
        let particles = arrays.particles();
        self.kernel_options
            .resolved(&particles.disks())
            .map_err(fail_with)
    }

    /// The bytes [`Recipe::handle`] carves from a caller's buffer for `nb`
    /// particles under `options` (resolved): the kernel's footprint, the
    /// handle and the flow callback, each at its worst alignment, and the
    /// region's header. Closed form: constant time, nothing allocated but
    /// the callback's few bytes.
    fn bytes_needed(&self, nb: usize, options: &Options) -> Result<usize, janus_status> {
        let flow = flow_of(&self.options)?;
        let kernel = Simulation::footprint(&self.params, options, &flow, nb)
            .map_err(|e| creation_error(nb, e))?;
        Footprint::total([
            Some(kernel),
            Footprint::of::<janus_simulation>(1),
            flow_footprint(&self.options),
        ])
        .and_then(|f| f.carved()?.checked_add(arena::HEADER_BYTES))
        .ok_or_else(|| creation_error(nb, Error::OutOfMemory { bytes: None }))
    }
}

/// Takes the handle at `h` for one call (`IDLE` to `BUSY`); a handle in a
/// call is refused with REENTRANT, a poisoned one with PANIC.
fn enter(h: &janus_simulation) -> Result<(), janus_status> {
    match h
        .state
        .compare_exchange(IDLE, BUSY, Ordering::Acquire, Ordering::Acquire)
    {
        Ok(_) => Ok(()),
        Err(POISONED) => Err(fail(
            janus_status::Panic,
            format_args!("the handle was poisoned by an earlier panic; free it"),
        )),
        Err(_) => Err(fail(
            janus_status::Reentrant,
            format_args!(
                "the handle is inside another call (from its own flow callback, or another thread)"
            ),
        )),
    }
}

/// Ends a call: the handle is `IDLE` again, or `POISONED` when the call is
/// unwinding from a panic (its state may be torn).
struct EndOfCall<'a>(&'a AtomicU8);

impl Drop for EndOfCall<'_> {
    fn drop(&mut self) {
        let next = match std::thread::panicking() {
            true => POISONED,
            false => IDLE,
        };
        self.0.store(next, Ordering::Release);
    }
}

/// Runs `f` on the handle at `p`, poisoning it if `f` panics; a call that
/// arrives while another runs on the handle (from its flow callback) is
/// refused with REENTRANT and changes nothing.
///
/// # Safety
/// `p` must be NULL or a live handle.
pub(crate) unsafe fn on_handle<F>(p: *mut janus_simulation, f: F) -> janus_status
where
    F: FnOnce(&mut Handle) -> Result<(), janus_status>,
{
    guard(|| {
        non_null(p, "simulation")?;
        // SAFETY: a live handle by the caller's contract; only shared
        // references to it are made, its contents reached through the cell.
        let h = unsafe { &*p };
        enter(h)?;
        let _end = EndOfCall(&h.state);
        // SAFETY: this call moved the state to BUSY: no other reference to
        // the contents exists until `_end` drops.
        f(unsafe { &mut *h.inner.get() })
    })
}

/// Creates a simulation of `nb` particles on the heap.
///
/// Particles: centres `(x[i], y[i])` in nm, director angles `theta[i]` in
/// radians, boundary shifts `b[i]` (eq. bc-type; dimensionless), radii
/// `radius[i]` in nm (the paper's 1.25); five separate arrays of length `nb`,
/// copied. Valid ranges (outside: INVALID_PARAMETER naming the array and
/// index): `|x|, |y|, |theta| <= 1e6` (coordinates are rounded to 1.1e-10
/// there, far below any gap resolved), `b` in [-1e3, 1e3] (beyond, `g` is
/// uniform to 1e-3; `b^2` overflowed from 1.3e154), radii in [1e-3, 1e3] nm
/// with the largest at most 10 times the smallest (the force stage's
/// translated series need about `39 / ln(1 + c_j / c_i)` modes at contact,
/// at most 512); `params` as documented at `janus_params`, `options` at
/// `janus_options`. `params` and `options` are read and may be discarded afterwards
/// (except what `options.flow_user` points to). On success `*out` is the new
/// handle; free it with `janus_simulation_free`. On failure `*out` is left
/// unchanged.
///
/// Every buffer is allocated before the pairwise checks, by reservations
/// that can fail: a count too large for the memory at hand is
/// OUT_OF_MEMORY at once (with `options.tolerance`, after the knob's scan of
/// every pair, O(nb^2)).
///
/// Errors: NULL_POINTER, BAD_STRUCT_SIZE, NO_PARTICLES (`nb <= 0`),
/// BAD_POINT_COUNT, NON_FINITE, NON_POSITIVE, OVERLAP, INVALID_PARAMETER
/// (also `options.threads` outside 0..=JANUS_MAX_THREADS), OUT_OF_MEMORY,
/// THREAD_POOL.
///
/// # Safety
/// Pointers must be NULL or valid: `params` and `options` for their
/// `struct_size`, each array for `nb` doubles, `out` for a write.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_create(
    params: *const janus_params,
    options: *const janus_options,
    nb: i64,
    x: *const f64,
    y: *const f64,
    theta: *const f64,
    b: *const f64,
    radius: *const f64,
    out: *mut *mut janus_simulation,
) -> janus_status {
    guard(|| {
        non_null(out, "out")?;
        // SAFETY: the caller's contract, forwarded.
        let recipe = unsafe { Recipe::read(params, options)? };
        let arrays = unsafe { Arrays::from_raw(nb, x, y, theta, b, radius)? };
        let sim = arena::on_system_heap(|| recipe.simulation(&arrays))?;
        let exec = recipe.executor()?;
        let handle = arena::on_system_heap(|| try_box(janus_simulation::new(sim, exec)))?;
        // SAFETY: `out` is non-NULL and writable.
        unsafe { store(out, Box::into_raw(handle), "out") }
    })
}

/// The bytes `janus_simulation_create_in` needs for `nb` particles with
/// these `params` and `options`, written to `*bytes`: computed from the
/// counts in closed form (constant time; nothing is made), exact up to the
/// alignment of the caller's buffer, which it covers (at most 7 bytes per
/// buffer, a few hundred in all). It depends on `nb`, `options.points`,
/// `options.gmres_restart`, the effects switched on and the kind of
/// background flow. With hydrophobic attraction on, it grows as
/// `8 (points^2 + 9) nb^2` bytes: the screened-Laplace interaction matrix
/// and its coarse matrix. With the accuracy
/// knob (`options.tolerance > 0`) the points depend on the particles' closest
/// pair and radii: ask `janus_simulation_workspace_size_for`, which reads
/// them.
///
/// Errors: those of `janus_simulation_create` that do not need the
/// particles; INVALID_PARAMETER with `options.tolerance > 0`; OUT_OF_MEMORY
/// when the size overflows `size_t`.
///
/// # Safety
/// `params` and `options` must be NULL or valid for their `struct_size`;
/// `bytes` NULL or valid for a write.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_workspace_size(
    params: *const janus_params,
    options: *const janus_options,
    nb: i64,
    bytes: *mut usize,
) -> janus_status {
    guard(|| {
        non_null(bytes, "bytes")?;
        // SAFETY: the caller's contract, forwarded.
        let recipe = unsafe { Recipe::read(params, options)? };
        if recipe.kernel_options.accuracy.is_some() {
            return Err(fail(
                janus_status::InvalidParameter,
                format_args!(
                    "options.tolerance: the accuracy knob picks the points from the particles; \
                     ask janus_simulation_workspace_size_for"
                ),
            ));
        }
        let nb = positive_count(nb, "nb")?;
        let needed = recipe.bytes_needed(nb, &recipe.kernel_options)?;
        unsafe { store(bytes, needed, "bytes") }
    })
}

/// The bytes `janus_simulation_create_in` needs for these particles (as
/// for `janus_simulation_create`), `params` and `options`, written to
/// `*bytes`: exact for every option, the accuracy knob included (whose
/// choice of points it makes from the particles, as creation does: O(nb^2)
/// with the knob, constant time without). A creation in a buffer of this
/// size with the same arguments fits. Without the knob it equals
/// `janus_simulation_workspace_size`, and the particles are not read
/// beyond their pointers.
///
/// Errors: those of `janus_simulation_workspace_size`, but not
/// INVALID_PARAMETER for the knob; with the knob, those of the particles.
///
/// # Safety
/// As for `janus_simulation_create`; `bytes` NULL or valid for a write.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_workspace_size_for(
    params: *const janus_params,
    options: *const janus_options,
    nb: i64,
    x: *const f64,
    y: *const f64,
    theta: *const f64,
    b: *const f64,
    radius: *const f64,
    bytes: *mut usize,
) -> janus_status {
    guard(|| {
        non_null(bytes, "bytes")?;
        // SAFETY: the caller's contract, forwarded.
        let recipe = unsafe { Recipe::read(params, options)? };
        let arrays = unsafe { Arrays::from_raw(nb, x, y, theta, b, radius)? };
        let needed = recipe.bytes_needed(arrays.x.len(), &recipe.options_for(&arrays)?)?;
        unsafe { store(bytes, needed, "bytes") }
    })
}

/// Creates a simulation that lives in the caller's buffer `memory[0..bytes]`
/// (any alignment), which must hold at least what
/// `janus_simulation_workspace_size_for` (or, without the accuracy knob,
/// `janus_simulation_workspace_size`) reported. Arguments and errors as for
/// `janus_simulation_create`, and BUFFER_TOO_SMALL (refused before anything
/// is carved). The handle `*out` points
/// into `memory`; every buffer of the simulation is carved from it, and a
/// step allocates nothing. The handle's thread pool (a few hundred bytes of
/// bookkeeping and its threads) is made by the system. Free the handle with
/// `janus_simulation_free` before reusing or releasing `memory`; on failure
/// `memory` is free again at once.
///
/// # Safety
/// As for `janus_simulation_create`; `memory` must be NULL or point to
/// `bytes` writable bytes that the caller does not touch until the handle is
/// freed.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_create_in(
    params: *const janus_params,
    options: *const janus_options,
    nb: i64,
    x: *const f64,
    y: *const f64,
    theta: *const f64,
    b: *const f64,
    radius: *const f64,
    memory: *mut core::ffi::c_void,
    bytes: usize,
    out: *mut *mut janus_simulation,
) -> janus_status {
    guard(|| {
        non_null(out, "out")?;
        non_null(memory, "memory")?;
        // SAFETY: the caller's contract, forwarded.
        let recipe = unsafe { Recipe::read(params, options)? };
        let arrays = unsafe { Arrays::from_raw(nb, x, y, theta, b, radius)? };
        let needed = recipe.bytes_needed(arrays.x.len(), &recipe.options_for(&arrays)?)?;
        let too_small = || {
            Err(fail(
                janus_status::BufferTooSmall,
                format_args!("caller memory of {bytes} bytes, {needed} needed"),
            ))
        };
        if bytes < needed {
            return too_small();
        }
        let exec = recipe.executor()?;
        // SAFETY: `memory[..bytes]` is the caller's until the handle is freed.
        let carved = unsafe { arena::carve(memory.cast(), bytes, || recipe.handle(&arrays, exec)) };
        let Some((region, made, fitted)) = carved else {
            return too_small();
        };
        match made {
            Ok(mut handle) if fitted => {
                handle.inner.get_mut().region = Some(region);
                // SAFETY: `out` is non-NULL and writable.
                unsafe { store(out, Box::into_raw(handle), "out") }
            }
            made => {
                // A made handle is dropped here, while the region is still
                // registered: its frees of carved memory are ignored.
                let error = made.err();
                arena::release(region);
                match error {
                    Some(status) => Err(status),
                    None => too_small(),
                }
            }
        }
    })
}

/// Frees a handle made by `janus_simulation_create` or
/// `janus_simulation_create_in` (after which the caller's memory is free
/// again). NULL is ignored. The handle must not be used afterwards. A
/// handle inside a call (freed from its own flow callback) is not freed:
/// the last error is then JANUS_STATUS_REENTRANT.
///
/// # Safety
/// `simulation` must be NULL or a live handle, not used elsewhere.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_free(simulation: *mut janus_simulation) {
    guard(|| {
        if simulation.is_null() {
            return Ok(());
        }
        // SAFETY: a live handle; a shared reference until it is taken.
        let state = unsafe { &(*simulation).state };
        if state.swap(BUSY, Ordering::Acquire) == BUSY {
            return Err(fail(
                janus_status::Reentrant,
                format_args!("janus_simulation_free: the handle is inside a call; not freed"),
            ));
        }
        // SAFETY: a live handle made by `Box::into_raw`, handed back once,
        // and no call runs on it. Its box is freed at the end of the block,
        // while its region (if any) is still registered.
        let mut handle = {
            let boxed = unsafe { Box::from_raw(simulation) };
            boxed.inner.into_inner()
        };
        let region = handle.region.take();
        // While the region is registered, frees of carved memory are ignored.
        drop(handle);
        if let Some(region) = region {
            arena::release(region);
        }
        Ok(())
    });
}

/// The number of particles, written to `*nb`.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `nb` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_len(
    simulation: *mut janus_simulation,
    nb: *mut i64,
) -> janus_status {
    unsafe { on_handle(simulation, |h| store(nb, h.sim.len() as i64, "nb")) }
}

/// The numerical parameters in effect: points per particle `N`, the GMRES
/// tolerance and the force stage's series tolerance — those given in the
/// options, or those chosen from `options.tolerance`.
///
/// # Safety
/// `simulation` must be NULL or a live handle; the outputs writable (NULL
/// is an error, and nothing is written).
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_resolution(
    simulation: *mut janus_simulation,
    points: *mut i64,
    gmres_tol: *mut f64,
    series_tol: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let o = h.sim.options();
            non_null(points, "points")?;
            non_null(gmres_tol, "gmres_tol")?;
            non_null(series_tol, "series_tol")?;
            store(points, o.points as i64, "points")?;
            store(gmres_tol, o.gmres.tol, "gmres_tol")?;
            store(series_tol, o.series_tol, "series_tol")
        })
    }
}

/// With the accuracy knob (`options.tolerance`): when the accuracy model's
/// estimate for the current closest pair (`janus_diagnostics.predicted_error`)
/// exceeds the tolerance, rebuilds the simulation with the points that 0.8 of
/// that pair's gap needs, keeping the state, the Adams–Bashforth history and
/// the strain reference; `*points` receives the new points per particle, or
/// 0 when nothing changed (also without the knob). Call it between steps:
/// it allocates on the heap, so a handle made by
/// `janus_simulation_create_in` (whose buffers are the caller's) is refused.
/// Errors: NULL_POINTER, INVALID_PARAMETER (a caller-memory handle, or a gap
/// that would need more than 1024 points), OUT_OF_MEMORY, PANIC; on error
/// nothing changes.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `points` NULL (an error) or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_refine(
    simulation: *mut janus_simulation,
    points: *mut i64,
) -> janus_status {
    unsafe { rebuild(simulation, points, "refinement", Simulation::refine) }
}

/// The body of `janus_simulation_refine` and `janus_simulation_adapt`: a
/// caller-memory handle refused (`what` reallocates), else `op` run on
/// the simulation and its new points (0: none) stored in `*points`.
///
/// # Safety
/// Those of `janus_simulation_refine`.
unsafe fn rebuild(
    simulation: *mut janus_simulation,
    points: *mut i64,
    what: &str,
    op: fn(&mut Simulation) -> Result<Option<usize>, Error>,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            non_null(points, "points")?;
            if h.region.is_some() {
                return Err(fail(
                    janus_status::InvalidParameter,
                    format_args!("{what} reallocates: it needs a janus_simulation_create handle"),
                ));
            }
            let rebuilt = op(&mut h.sim).map_err(fail_with)?;
            store(points, rebuilt.map_or(0, |n| n as i64), "points")
        })
    }
}

/// `janus_simulation_refine`, and otherwise coarsening (the Rust API's
/// `Simulation::adapt`): with the accuracy knob, when the current points
/// resolve the closest pair and the knob's design for 0.8 of its gap needs
/// at most 3/4 of them, rebuilds the simulation with those fewer points (the
/// predicted error stays within the tolerance; the hysteresis keeps a pair
/// oscillating within about a factor 2 of its gap from rebuilding at every
/// step), keeping the state, the Adams–Bashforth history, the external
/// forces and the strain reference (and, with the temperature on, the
/// noise's stream: a function of the seed and the step count). `*points`
/// receives the new points per particle, or 0 when nothing changed (also
/// without the knob, and when the current points resolve the closest pair
/// but the knob's design for 0.8 of its gap would need more than 1024
/// points: nothing to coarsen). Call it between steps: it allocates on the
/// heap, so a handle made by `janus_simulation_create_in` is refused. Errors:
/// NULL_POINTER, INVALID_PARAMETER (a caller-memory handle, or a gap that
/// would need more than 1024 points), OUT_OF_MEMORY, PANIC; on error nothing
/// changes.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `points` NULL (an error) or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_adapt(
    simulation: *mut janus_simulation,
    points: *mut i64,
) -> janus_status {
    unsafe { rebuild(simulation, points, "adaptation", Simulation::adapt) }
}

/// Advances the simulation by `dt` ns: the hydrophobic solve, repulsion,
/// the external forces (`janus_simulation_set_external_forces`) added,
/// background flow, mobility solve at the current state (each stage only if
/// switched on) and one Adams–Bashforth 2 update of positions and angles
/// (forward Euler on the first step), `y += dt ((1 + r/2) f_n - (r/2) f_{n-1})`
/// with `r = dt / dt_prev`. Allocates nothing. `report` may be NULL; else
/// its `struct_size` must be set (`sizeof(janus_step_report)`, or an older
/// header's), and its first `struct_size` bytes receive what the step did.
///
/// The new state is computed aside and accepted only when it is valid:
/// `dt` in [1e-6, 1e6] ns and `dt / dt_prev <= 1e6` (AB2 amplifies the
/// previous rates' rounding `r/2` times), every new coordinate and angle
/// finite and within `|v| <= 1e6`, no pair overlapping at the end of the
/// step nor at any moment of the straight-line motion from the old centres
/// to the new ones (the minimum over `t` in [0, 1] of the pair distance: a
/// step must not carry particles through each other). A step that breaks a
/// rule is refused, not split; these checks change nothing in an accepted
/// step.
///
/// Errors: NON_FINITE or NON_POSITIVE (`dt`), NON_FINITE (a computed force,
/// velocity or energy that is not finite), INVALID_PARAMETER (`dt` or
/// `dt / dt_prev` out of range, a coordinate leaving its range, the step
/// count passing 2^53),
/// NO_CONVERGENCE, OVERLAP (the step would make particles overlap, or move
/// them through each other: retry with a smaller `dt`), BAD_STRUCT_SIZE.
/// On error the state is exactly as before.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `report` NULL or valid for
/// its `struct_size`.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_step(
    simulation: *mut janus_simulation,
    dt: f64,
    report: *mut janus_step_report,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            if !report.is_null() {
                // Refuse a bad struct_size before stepping.
                structs::check(report, "report")?;
            }
            let (exec, sim) = (&h.exec, &mut h.sim);
            let r = exec.run(|| sim.step(dt)).map_err(fail_with)?;
            if !report.is_null() {
                structs::write(report, janus_step_report::from_kernel(&r), "report")?;
            }
            Ok(())
        })
    }
}

/// Reads the state: `*time` (ns), `*steps`, positions `x, y` and angles
/// `theta` (arrays of `nb` doubles), and what Adams–Bashforth needs to
/// continue: `*has_previous` (1 after the first step, else 0), the previous
/// step `*previous_dt` and the velocities `previous_vx, previous_vy,
/// previous_omega` used in it (arrays of `nb`; zeros, and `*previous_dt = 0`,
/// when `*has_previous` is 0). Restoring these with `janus_simulation_set_state`
/// continues the run bit for bit (with the external forces, which are saved
/// apart: `janus_simulation_get_external_forces`). Allocates temporarily.
///
/// # Safety
/// `simulation` must be NULL or a live handle; every other pointer NULL or
/// writable for its value or `nb` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_get_state(
    simulation: *mut janus_simulation,
    time: *mut f64,
    steps: *mut i64,
    x: *mut f64,
    y: *mut f64,
    theta: *mut f64,
    has_previous: *mut i64,
    previous_dt: *mut f64,
    previous_vx: *mut f64,
    previous_vy: *mut f64,
    previous_omega: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let outputs = [
                output(x, nb, "x")?,
                output(y, nb, "y")?,
                output(theta, nb, "theta")?,
                output(previous_vx, nb, "previous_vx")?,
                output(previous_vy, nb, "previous_vy")?,
                output(previous_omega, nb, "previous_omega")?,
            ];
            for p in [time, previous_dt] {
                non_null(p, "time or previous_dt")?;
            }
            for p in [steps, has_previous] {
                non_null(p, "steps or has_previous")?;
            }
            let s = h.sim.state_view();
            let [ox, oy, ot, pvx, pvy, pom] = outputs;
            ox.copy_from_slice(s.x);
            oy.copy_from_slice(s.y);
            ot.copy_from_slice(s.theta);
            let (dt, ok) = match s.previous {
                Some(p) => {
                    pvx.copy_from_slice(p.vx);
                    pvy.copy_from_slice(p.vy);
                    pom.copy_from_slice(p.omega);
                    (p.dt, 1)
                }
                None => {
                    for v in [pvx, pvy, pom] {
                        v.fill(0.0);
                    }
                    (0.0, 0)
                }
            };
            store(time, s.time, "time")?;
            store(steps, s.steps as i64, "steps")?;
            store(has_previous, ok, "has_previous")?;
            store(previous_dt, dt, "previous_dt")
        })
    }
}

/// Replaces the state (for example from a checkpoint written with
/// `janus_simulation_get_state`); arguments as there, read. With
/// `has_previous` 0 the next step is forward Euler and `previous_dt`,
/// `previous_vx, previous_vy, previous_omega` are ignored (they may be NULL).
/// The external forces are left as they are
/// (`janus_simulation_set_external_forces`).
///
/// Errors: NULL_POINTER, INVALID_PARAMETER (`steps` outside [0, 2^53] (a
/// count exact as a double, which a run never reaches; the step that would
/// count past it is refused too), a coordinate or `previous_dt` outside its
/// range: see `janus_simulation_create` and `janus_simulation_step`),
/// NON_FINITE, NON_POSITIVE (`previous_dt`), OVERLAP. On error nothing
/// changes.
///
/// # Safety
/// `simulation` must be NULL or a live handle; every array NULL or readable
/// for `nb` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_set_state(
    simulation: *mut janus_simulation,
    time: f64,
    steps: i64,
    x: *const f64,
    y: *const f64,
    theta: *const f64,
    has_previous: i64,
    previous_dt: f64,
    previous_vx: *const f64,
    previous_vy: *const f64,
    previous_omega: *const f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let steps = count(steps, "steps")? as u64;
            let previous = match has_previous {
                0 => None,
                _ => Some(PreviousView {
                    dt: previous_dt,
                    vx: input(previous_vx, nb, "previous_vx")?,
                    vy: input(previous_vy, nb, "previous_vy")?,
                    omega: input(previous_omega, nb, "previous_omega")?,
                }),
            };
            let state = StateView {
                time,
                steps,
                x: input(x, nb, "x")?,
                y: input(y, nb, "y")?,
                theta: input(theta, nb, "theta")?,
                previous,
            };
            h.sim.set_state_view(state).map_err(fail_with)
        })
    }
}

/// Reads the solutions the next step's solves start from
/// (`janus_options.warm_start`): `hydrophobic`, the screened-Laplace unknown
/// at each particle's nodes, particle after particle (`points * nb`
/// doubles), and `mobility`, each particle's Stokes traces: the real parts
/// at its nodes, then the imaginary ones (`2 * points * nb` doubles);
/// `points` as `janus_simulation_resolution` gives it now (a refinement or
/// adaptation changes it and drops the guesses). `hydrophobic_len` and
/// `mobility_len` give the arrays' lengths, which must be those; an array
/// may be NULL (its length is then not read), and is then not written.
/// `*has_hydrophobic` and `*has_mobility` are 1 when one is kept (else 0,
/// and the array zeros): 0 before the first step, after
/// `janus_simulation_set_state` or a refinement, without warm start, or
/// without that solve (hydrophobic attraction or hydrodynamics off). Saved
/// with the state and set back after it (`janus_simulation_set_solver_guess`),
/// a warm-started run continues bit for bit.
///
/// Errors: NULL_POINTER (a flag), LENGTH_MISMATCH (its detail naming the
/// array and the length it needs). Nothing is written on error.
///
/// # Safety
/// `simulation` must be NULL or a live handle; each array NULL or writable
/// for its given length; the flags NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_get_solver_guess(
    simulation: *mut janus_simulation,
    hydrophobic: *mut f64,
    hydrophobic_len: i64,
    has_hydrophobic: *mut i64,
    mobility: *mut f64,
    mobility_len: i64,
    has_mobility: *mut i64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let [ny, nt] = guess_lengths(&h.sim);
            let y = guess_array(hydrophobic, hydrophobic_len, ny, "hydrophobic")?;
            let t = guess_array(mobility, mobility_len, nt, "mobility")?;
            for p in [has_hydrophobic, has_mobility] {
                non_null(p, "has_hydrophobic or has_mobility")?;
            }
            let g = h.sim.solver_guess();
            for (out, kept, flag, what) in [
                (y, g.hydrophobic, has_hydrophobic, "has_hydrophobic"),
                (t, g.mobility, has_mobility, "has_mobility"),
            ] {
                if let Some(out) = out {
                    match kept {
                        Some(v) => out.copy_from_slice(v),
                        None => out.fill(0.0),
                    }
                }
                store(flag, i64::from(kept.is_some()), what)?;
            }
            Ok(())
        })
    }
}

/// Replaces the solutions the next step's solves start from (arguments as
/// in `janus_simulation_get_solver_guess`, read): a flag 0 drops that one
/// (its array and length are then not read; the array may be NULL). Call
/// it after `janus_simulation_set_state`, which drops them.
///
/// Errors: NULL_POINTER, LENGTH_MISMATCH, NON_FINITE, INVALID_PARAMETER (a
/// guess without `janus_options.warm_start`, or of a solve the simulation
/// does not make: hydrophobic attraction or hydrodynamics off). On error
/// nothing changes.
///
/// # Safety
/// `simulation` must be NULL or a live handle; each array whose flag is
/// nonzero readable for its given length.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_set_solver_guess(
    simulation: *mut janus_simulation,
    has_hydrophobic: i64,
    hydrophobic: *const f64,
    hydrophobic_len: i64,
    has_mobility: i64,
    mobility: *const f64,
    mobility_len: i64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let [ny, nt] = guess_lengths(&h.sim);
            let read = |has: i64, p: *const f64, len: i64, n: usize, what: &'static str| match has {
                0 => Ok(None),
                _ => {
                    non_null(p, what)?;
                    guess_length(len, n, what)?;
                    input(p, n, what).map(Some)
                }
            };
            let guess = SolverGuess {
                hydrophobic: read(
                    has_hydrophobic,
                    hydrophobic,
                    hydrophobic_len,
                    ny,
                    "hydrophobic",
                )?,
                mobility: read(has_mobility, mobility, mobility_len, nt, "mobility")?,
            };
            h.sim.set_solver_guess(guess).map_err(fail_with)
        })
    }
}

/// The lengths of the two guesses: `points * nb` and twice that.
fn guess_lengths(sim: &Simulation) -> [usize; 2] {
    let n = sim.options().points * sim.len();
    [n, 2 * n]
}

/// LENGTH_MISMATCH unless the caller's `len` is the `n` a guess needs.
fn guess_length(len: i64, n: usize, what: &str) -> Result<(), janus_status> {
    match usize::try_from(len) == Ok(n) {
        true => Ok(()),
        false => Err(fail(
            janus_status::LengthMismatch,
            format_args!("{what}: the array has length {len}, the guess needs {n}"),
        )),
    }
}

/// The caller's array for a guess: `None` for NULL, else its `n` values
/// once `len` is checked.
///
/// # Safety
/// `p` must be NULL or writable for `len` values.
unsafe fn guess_array<'a>(
    p: *mut f64,
    len: i64,
    n: usize,
    what: &str,
) -> Result<Option<&'a mut [f64]>, janus_status> {
    if p.is_null() {
        return Ok(None);
    }
    guess_length(len, n, what)?;
    // SAFETY: non-NULL and, as checked, `n` writable values.
    unsafe { output(p, n, what) }.map(Some)
}

/// Forces `fx, fy` (pN), torques (pN nm), velocities `vx, vy` (nm/ns) and
/// angular velocities `omega` (1/ns) at the current state, arrays of `nb`
/// doubles, and the free energy (eq. free_energy, pN) split into
/// `*energy_hydrophobic` and `*energy_repulsion`. Forces and torques are
/// those the hydrophobic stress and the repulsion apply to each particle,
/// plus the external ones (`janus_simulation_set_external_forces`);
/// velocities are the rigid motion they cause (with the background flow).
/// Computed if the state changed since the last step or call (then the next
/// step reuses them).
///
/// Errors: NO_CONVERGENCE, NULL_POINTER.
///
/// # Safety
/// `simulation` must be NULL or a live handle; arrays NULL or writable for
/// `nb` doubles; energies NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_dynamics(
    simulation: *mut janus_simulation,
    fx: *mut f64,
    fy: *mut f64,
    torque: *mut f64,
    vx: *mut f64,
    vy: *mut f64,
    omega: *mut f64,
    energy_hydrophobic: *mut f64,
    energy_repulsion: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let outputs = [
                output(fx, nb, "fx")?,
                output(fy, nb, "fy")?,
                output(torque, nb, "torque")?,
                output(vx, nb, "vx")?,
                output(vy, nb, "vy")?,
                output(omega, nb, "omega")?,
            ];
            non_null(energy_hydrophobic, "energy_hydrophobic")?;
            non_null(energy_repulsion, "energy_repulsion")?;
            let (exec, sim) = (&h.exec, &mut h.sim);
            let d = exec.run(|| sim.dynamics()).map_err(fail_with)?;
            let [ofx, ofy, otq, ovx, ovy, oom] = outputs;
            for (o, v) in [
                (ofx, &d.fx),
                (ofy, &d.fy),
                (otq, &d.torque),
                (ovx, &d.vx),
                (ovy, &d.vy),
                (oom, &d.omega),
            ] {
                o.copy_from_slice(v);
            }
            store(
                energy_hydrophobic,
                d.energy.hydrophobic,
                "energy_hydrophobic",
            )?;
            store(energy_repulsion, d.energy.repulsion, "energy_repulsion")
        })
    }
}

/// The diagnostics of the current state (see `janus_diagnostics`), written
/// to the first `struct_size` bytes of `*diagnostics`, whose `struct_size`
/// must be set (`sizeof(janus_diagnostics)`, or an older header's).
/// Computes the energy if needed.
///
/// Errors: NULL_POINTER, BAD_STRUCT_SIZE (nothing written), NO_CONVERGENCE.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `diagnostics` NULL or valid
/// for its `struct_size`.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_diagnostics(
    simulation: *mut janus_simulation,
    diagnostics: *mut janus_diagnostics,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            structs::check(diagnostics, "diagnostics")?;
            let (exec, sim) = (&h.exec, &mut h.sim);
            let d = exec.run(|| sim.diagnostics()).map_err(fail_with)?;
            structs::write(
                diagnostics,
                janus_diagnostics::from_kernel(&d),
                "diagnostics",
            )
        })
    }
}

/// Makes the current positions the reference configuration of the strain
/// parameter (by default the initial positions).
///
/// # Safety
/// `simulation` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_set_reference(
    simulation: *mut janus_simulation,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            h.sim.set_reference();
            Ok(())
        })
    }
}

/// The water order parameter `u` (eq. SL: `-rho^2 Lap u + u = 0` outside the
/// particles, `u = g` on them) at the `m` targets `(tx[k], ty[k])` (nm),
/// outside every particle, written to `u[k]`. Needs hydrophobic attraction
/// switched on. Allocates nothing.
///
/// Errors: INVALID_PARAMETER (hydrophobic off, a target inside a particle
/// or beyond `|t| <= 1e6` nm), NON_FINITE (a target, or a value that is not
/// finite: then `u` is undefined; never returned with success),
/// NULL_POINTER; nothing is written on any other error.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `tx, ty` NULL or readable
/// and `u` NULL or writable for `m` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_order_parameter(
    simulation: *mut janus_simulation,
    m: i64,
    tx: *const f64,
    ty: *const f64,
    u: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let m = count(m, "m")?;
            let (tx, ty, u) = (input(tx, m, "tx")?, input(ty, m, "ty")?, output(u, m, "u")?);
            let (exec, sim) = (&h.exec, &mut h.sim);
            exec.run(|| sim.order_parameter(tx, ty, u))
                .map_err(fail_with)
        })
    }
}

/// The fluid velocity `(ux[k], uy[k])` (nm/ns) at the `m` targets
/// `(tx[k], ty[k])`, background flow included; a target inside a particle
/// gets that particle's rigid velocity. Needs hydrodynamics switched on.
/// Allocates nothing.
///
/// Errors: INVALID_PARAMETER (hydrodynamics off, a target beyond
/// `|t| <= 1e6` nm), NON_FINITE (a target, or a velocity that is not
/// finite: never returned with success), NULL_POINTER.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `tx, ty` NULL or readable
/// and `ux, uy` NULL or writable for `m` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_fluid_velocity(
    simulation: *mut janus_simulation,
    m: i64,
    tx: *const f64,
    ty: *const f64,
    ux: *mut f64,
    uy: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let m = count(m, "m")?;
            let (tx, ty) = (input(tx, m, "tx")?, input(ty, m, "ty")?);
            let (ux, uy) = (output(ux, m, "ux")?, output(uy, m, "uy")?);
            let (exec, sim) = (&h.exec, &mut h.sim);
            exec.run(|| sim.fluid_velocity(tx, ty, ux, uy))
                .map_err(fail_with)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::ptr::null_mut;

    /// Two particles with every effect on, made through the C entry.
    fn pair() -> *mut janus_simulation {
        let (mut p, mut o) = (
            <janus_params as structs::Versioned>::defaults(),
            <janus_options as structs::Versioned>::defaults(),
        );
        o.points = 8;
        p.rho = 1.0;
        let (x, y, theta, b, r) = ([0.0, 3.0], [0.0, 0.0], [0.0, 3.0], [0.0; 2], [1.25; 2]);
        let mut sim = null_mut();
        let s = unsafe {
            janus_simulation_create(
                &p,
                &o,
                2,
                x.as_ptr(),
                y.as_ptr(),
                theta.as_ptr(),
                b.as_ptr(),
                r.as_ptr(),
                &mut sim,
            )
        };
        assert_eq!(s, janus_status::Ok);
        sim
    }

    /// A panic inside an operation on a handle becomes JANUS_STATUS_PANIC,
    /// and the handle refuses every later call (its state may be torn) but
    /// can still be freed.
    #[test]
    fn a_panic_poisons_the_handle() {
        let sim = pair();
        assert_eq!(
            unsafe { janus_simulation_step(sim, 0.01, null_mut()) },
            janus_status::Ok
        );
        let s = unsafe {
            on_handle(sim, |h| {
                h.sim.set_reference();
                panic!("deliberate, in the middle of an operation")
            })
        };
        assert_eq!(s, janus_status::Panic);
        assert_eq!(
            unsafe { janus_simulation_step(sim, 0.01, null_mut()) },
            janus_status::Panic
        );
        let mut nb = 0;
        assert_eq!(
            unsafe { janus_simulation_len(sim, &mut nb) },
            janus_status::Panic
        );
        unsafe { janus_simulation_free(sim) };
    }

    /// A panic on the handle's worker crosses back to the caller's
    /// thread and is caught there.
    #[test]
    fn a_panic_on_the_worker_is_caught() {
        let sim = pair();
        let s = unsafe { on_handle(sim, |h| h.exec.run(|| panic!("on a worker"))) };
        assert_eq!(s, janus_status::Panic);
        unsafe { janus_simulation_free(sim) };
    }
}

#[cfg(test)]
mod sizes {
    use super::*;
    use crate::structs::{janus_flow, janus_interactions, Versioned, JANUS_MAX_THREADS};
    use core::ffi::c_void;
    use core::ptr::null_mut;

    /// `nb` disks in a row, gaps 0.35 to 0.45 nm, radii 1.15 to 1.25 (below
    /// the free-draining bound of 1.65).
    fn row(nb: usize) -> [Vec<f64>; 5] {
        let radius: Vec<f64> = (0..nb).map(|i| 1.25 - 0.05 * (i % 3) as f64).collect();
        let mut x = vec![0.0; nb];
        for i in 1..nb {
            x[i] = x[i - 1] + radius[i - 1] + radius[i] + 0.35 + 0.05 * (i % 3) as f64;
        }
        let theta = (0..nb).map(|i| 0.7 * i as f64).collect();
        [x, vec![0.0; nb], theta, vec![0.5; nb], radius]
    }

    unsafe extern "C" fn still(_: f64, _: f64, u: *mut f64, v: *mut f64, _: *mut c_void) {
        unsafe { (*u, *v) = (0.0, 0.0) };
    }

    /// The closed form equals, byte for byte, what a creation in caller
    /// memory takes (measured: `size + align - 1` per allocation, the
    /// region's header), for every combination of the options the size
    /// depends on, the accuracy knob included.
    #[test]
    fn the_closed_form_is_what_creation_takes() {
        let p = janus_params::defaults();
        let mut tried = 0;
        for nb in [1, 3, 7] {
            for (points, restart, effects, flow, knob) in cases() {
                let mut o = janus_options::defaults();
                (o.points, o.gmres_restart) = (points, restart);
                (o.hydrophobic, o.repulsion, o.hydrodynamics) = effects;
                o.flow = flow as i64;
                o.shear_rate = 0.1;
                o.flow_callback = Some(still);
                (o.tolerance, o.design_gap) = knob;
                let (closed, measured) = closed_and_measured(&p, &o, nb);
                let case = (nb, points, restart, effects, flow, knob);
                assert_eq!(closed, measured, "{case:?}");
                if knob.0 == 0.0 {
                    let mut query = 0;
                    let s =
                        unsafe { janus_simulation_workspace_size(&p, &o, nb as i64, &mut query) };
                    assert_eq!((s, query), (janus_status::Ok, closed), "{case:?}");
                }
                tried += 1;
            }
        }
        assert_eq!(tried, 3 * 2 * 3 * 8 * 3 * 3);
        // With the temperature on, the thermal step's buffers are counted too.
        let hot = janus_params { kbt: 4.11, ..p };
        for nb in [1, 3, 7, 40] {
            for hydrodynamics in [0, 1] {
                let mut o = janus_options::defaults();
                o.hydrodynamics = hydrodynamics;
                let (closed, measured) = closed_and_measured(&hot, &o, nb);
                assert!(closed > closed_and_measured(&p, &o, nb).0);
                assert_eq!(
                    closed, measured,
                    "kbt on, nb {nb}, hydrodynamics {hydrodynamics}"
                );
            }
        }
    }

    /// The tree path's buffers are counted in closed form too (every
    /// interaction value, with and without the knob, which sets the tree's
    /// tolerance through `gmres_tol`), and the size query agrees.
    #[test]
    fn the_closed_form_is_what_creation_takes_on_the_tree_path() {
        let p = janus_params::defaults();
        let paths = [
            janus_interactions::Tree,
            janus_interactions::Direct,
            janus_interactions::Auto,
        ];
        for nb in [1, 3, 7, 40] {
            for path in paths {
                for tolerance in [0.0, 1e-2, 1e-6] {
                    let mut o = janus_options::defaults();
                    (o.interactions, o.tolerance) = (path as i64, tolerance);
                    let (closed, measured) = closed_and_measured(&p, &o, nb);
                    assert_eq!(closed, measured, "nb {nb}, {path:?}, tolerance {tolerance}");
                    if tolerance == 0.0 {
                        let mut query = 0;
                        let s = unsafe {
                            janus_simulation_workspace_size(&p, &o, nb as i64, &mut query)
                        };
                        assert_eq!((s, query), (janus_status::Ok, closed));
                    }
                }
            }
        }
    }

    /// The closed-form size of a creation of `row(nb)` under `p`, `o`, and
    /// what the creation took.
    fn closed_and_measured(p: &janus_params, o: &janus_options, nb: usize) -> (usize, usize) {
        let [x, y, theta, b, radius] = row(nb);
        let arrays = Arrays {
            x: &x,
            y: &y,
            theta: &theta,
            b: &b,
            radius: &radius,
        };
        let recipe = unsafe { Recipe::read(p, o) }.unwrap();
        let options = recipe.options_for(&arrays).unwrap();
        let closed = recipe.bytes_needed(nb, &options).unwrap();
        let exec = recipe.executor().unwrap();
        let (made, measured) = arena::measured(|| recipe.handle(&arrays, exec));
        assert!(made.is_ok());
        (closed, measured)
    }

    /// `options.interactions`: each value is its kernel path, any other is
    /// INVALID_PARAMETER naming the field, and an older caller's struct
    /// (without the field) gets the default, auto.
    #[test]
    fn interaction_values_map_to_the_kernel_paths() {
        let mut o = janus_options::defaults();
        assert_eq!(kernel_options(&o).unwrap().interactions, Interactions::Auto);
        for (c, k) in [
            (janus_interactions::Direct, Interactions::Direct),
            (janus_interactions::Tree, Interactions::Tree),
            (janus_interactions::Auto, Interactions::Auto),
        ] {
            o.interactions = c as i64;
            assert_eq!(kernel_options(&o).unwrap().interactions, k);
        }
        for bad in [3, -1, i64::MAX] {
            o.interactions = bad;
            assert_eq!(
                kernel_options(&o).unwrap_err(),
                janus_status::InvalidParameter
            );
            let mut text = [0u8; 256];
            let len =
                unsafe { crate::status::janus_last_error_message(text.as_mut_ptr().cast(), 256) };
            let text = core::str::from_utf8(&text[..len.min(255)]).unwrap();
            assert!(text.contains("options.interactions"), "{text}");
        }
        let mut old = janus_options::defaults();
        old.interactions = 77;
        old.struct_size = core::mem::offset_of!(janus_options, interactions);
        let read = unsafe { structs::read(&old, "options") }.unwrap();
        assert_eq!(read.interactions, janus_interactions::Auto as i64);
        use kernel::simulation::interactions as k;
        assert_eq!(structs::JANUS_TREE_CROSSOVER, k::TREE_CROSSOVER as i64);
        assert_eq!(
            structs::JANUS_TREE_CROSSOVER_TIGHT,
            k::TREE_CROSSOVER_TIGHT as i64
        );
        assert_eq!(structs::JANUS_TREE_CROSSOVER_TOL, k::TREE_CROSSOVER_TOL);
    }

    type Case = (i64, i64, (i64, i64, i64), janus_flow, (f64, f64));

    /// Points, restart, effects, flow kind and knob (tolerance, design gap).
    fn cases() -> impl Iterator<Item = Case> {
        let flows = [janus_flow::None, janus_flow::Shear, janus_flow::Callback];
        let knobs = [(0.0, 0.0), (1e-6, 0.0), (1e-3, 0.1)];
        [8, 34].into_iter().flat_map(move |points| {
            [1, 40, 500].into_iter().flat_map(move |restart| {
                (0..8).flat_map(move |e: i64| {
                    let effects = (e & 1, (e >> 1) & 1, (e >> 2) & 1);
                    flows.into_iter().flat_map(move |flow| {
                        knobs
                            .into_iter()
                            .map(move |knob| (points, restart, effects, flow, knob))
                    })
                })
            })
        })
    }

    /// Issue 11, item 4: with the knob, the size for the particles is what
    /// a creation of them in caller memory takes (the points the knob picks
    /// for their closest pair, 0.35 nm: more than the 22 the positions-free
    /// query used to size from disks 3 nm apart): a buffer of exactly that
    /// size at an odd address fits; the positions-free query refuses the
    /// knob, naming it.
    #[test]
    fn the_knob_is_sized_from_the_particles() {
        let p = janus_params::defaults();
        let mut o = janus_options::defaults();
        o.tolerance = 1e-6;
        let [x, y, theta, b, radius] = row(3);
        let mut bytes = 0;
        let s = unsafe { janus_simulation_workspace_size(&p, &o, 3, &mut bytes) };
        assert_eq!((s, bytes), (janus_status::InvalidParameter, 0));
        let s = unsafe {
            janus_simulation_workspace_size_for(
                &p,
                &o,
                3,
                x.as_ptr(),
                y.as_ptr(),
                theta.as_ptr(),
                b.as_ptr(),
                radius.as_ptr(),
                &mut bytes,
            )
        };
        assert_eq!(s, janus_status::Ok);
        let mut memory = vec![0u8; bytes + 1];
        let mut sim = null_mut();
        let s = unsafe {
            janus_simulation_create_in(
                &p,
                &o,
                3,
                x.as_ptr(),
                y.as_ptr(),
                theta.as_ptr(),
                b.as_ptr(),
                radius.as_ptr(),
                memory.as_mut_ptr().wrapping_add(1).cast(),
                bytes,
                &mut sim,
            )
        };
        assert_eq!(s, janus_status::Ok);
        let (mut points, mut gmres_tol, mut series_tol) = (0, 0.0, 0.0);
        let s = unsafe {
            janus_simulation_resolution(sim, &mut points, &mut gmres_tol, &mut series_tol)
        };
        let accuracy = Accuracy {
            tolerance: 1e-6,
            design_gap: None,
        };
        let particles = Arrays {
            x: &x,
            y: &y,
            theta: &theta,
            b: &b,
            radius: &radius,
        };
        let want = kernel::accuracy::resolve(&accuracy, &particles.particles().disks()).unwrap();
        assert_eq!((s, points), (janus_status::Ok, want.points as i64));
        assert!(points > 22, "{points}");
        unsafe { janus_simulation_free(sim) };
    }

    /// Issue 11, item 2: particle counts whose size overflows `size_t` are
    /// OUT_OF_MEMORY from the size query at once (closed form: nothing is
    /// built or allocated), and a count that fits is answered in constant
    /// time, however large.
    #[test]
    fn huge_counts_are_a_status() {
        let (p, o) = (janus_params::defaults(), janus_options::defaults());
        for nb in [1 << 40, 1 << 61, i64::MAX] {
            let mut bytes = 0;
            let s = unsafe { janus_simulation_workspace_size(&p, &o, nb, &mut bytes) };
            assert_eq!((s, bytes), (janus_status::OutOfMemory, 0), "nb = {nb}");
        }
        // 2^20 particles at N = 16 on the direct path: the quadratic terms
        // are 8 (N nb)^2 (the interaction matrix) and 8 (3 nb)^2 (the coarse
        // matrix); the linear ones about 40 kB per particle. Through the tree
        // (the default, `auto`, at this size) there is no quadratic term,
        // and the linear ones are below 128 kB per particle (the expansions
        // at GMRES 1e-13).
        for (path, factor, linear) in [
            (janus_interactions::Direct, 16 * 16 + 9, 1 << 36),
            (janus_interactions::Auto, 0, 1 << 37),
        ] {
            let o = janus_options {
                interactions: path as i64,
                ..o
            };
            let mut bytes = 0;
            let s = unsafe { janus_simulation_workspace_size(&p, &o, 1 << 20, &mut bytes) };
            assert_eq!(s, janus_status::Ok);
            let quadratic = (8 * factor) << 40;
            assert!(
                bytes > quadratic && bytes - quadratic < linear,
                "{path:?}: {bytes}"
            );
        }
    }

    /// Issue 11, item 3: thread counts beyond JANUS_MAX_THREADS, or
    /// negative, are refused at once, naming `options.threads`; 0 resolves
    /// within the cap.
    #[test]
    fn thread_counts_are_capped() {
        let p = janus_params::defaults();
        let mut o = janus_options::defaults();
        let [x, y, theta, b, radius] = row(2);
        for threads in [100_000, JANUS_MAX_THREADS + 1, -1, i64::MIN] {
            o.threads = threads;
            let mut sim = null_mut();
            let s = unsafe {
                janus_simulation_create(
                    &p,
                    &o,
                    2,
                    x.as_ptr(),
                    y.as_ptr(),
                    theta.as_ptr(),
                    b.as_ptr(),
                    radius.as_ptr(),
                    &mut sim,
                )
            };
            assert_eq!(s, janus_status::InvalidParameter, "{threads}");
            assert!(sim.is_null());
            let mut buf = [0 as core::ffi::c_char; 128];
            unsafe { crate::status::janus_last_error_message(buf.as_mut_ptr(), buf.len()) };
            let text = unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) };
            assert!(
                text.to_str().unwrap().starts_with("options.threads"),
                "{text:?}"
            );
        }
        let chosen = thread_count(0).unwrap();
        assert!((1..=JANUS_MAX_THREADS as usize).contains(&chosen));
        assert_eq!(
            thread_count(JANUS_MAX_THREADS),
            Ok(JANUS_MAX_THREADS as usize)
        );
    }

    /// What the re-entrant callback saw: the handle and the statuses of its
    /// calls into it.
    struct Reentry {
        sim: *mut janus_simulation,
        len: Option<janus_status>,
        step: Option<janus_status>,
    }

    unsafe extern "C" fn reentering(_: f64, _: f64, u: *mut f64, v: *mut f64, user: *mut c_void) {
        let r = unsafe { &mut *user.cast::<Reentry>() };
        let mut nb = 0;
        r.len = Some(unsafe { janus_simulation_len(r.sim, &mut nb) });
        r.step = Some(unsafe { janus_simulation_step(r.sim, 0.01, null_mut()) });
        unsafe { janus_simulation_free(r.sim) };
        unsafe { (*u, *v) = (0.01, 0.0) };
    }

    /// Issue 11, item 7: a flow callback that calls back into its own handle
    /// gets REENTRANT (not PANIC), its free is refused, and the outer step
    /// and every later call succeed.
    #[test]
    fn a_reentrant_call_gets_its_own_status() {
        let p = janus_params::defaults();
        let mut o = janus_options::defaults();
        o.points = 8;
        o.flow = janus_flow::Callback as i64;
        o.flow_callback = Some(reentering);
        let mut r = Reentry {
            sim: null_mut(),
            len: None,
            step: None,
        };
        o.flow_user = (&mut r as *mut Reentry).cast();
        let [x, y, theta, b, radius] = row(2);
        let s = unsafe {
            janus_simulation_create(
                &p,
                &o,
                2,
                x.as_ptr(),
                y.as_ptr(),
                theta.as_ptr(),
                b.as_ptr(),
                radius.as_ptr(),
                &mut r.sim,
            )
        };
        assert_eq!(s, janus_status::Ok);
        let sim = r.sim;
        assert_eq!(
            unsafe { janus_simulation_step(sim, 0.01, null_mut()) },
            janus_status::Ok
        );
        assert_eq!(r.len, Some(janus_status::Reentrant));
        assert_eq!(r.step, Some(janus_status::Reentrant));
        let mut nb = 0;
        assert_eq!(
            unsafe { janus_simulation_len(sim, &mut nb) },
            janus_status::Ok
        );
        assert_eq!(nb, 2);
        assert_eq!(
            unsafe { janus_simulation_step(sim, 0.01, null_mut()) },
            janus_status::Ok
        );
        unsafe { janus_simulation_free(sim) };
    }
}
