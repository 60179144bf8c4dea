//! The simulation handle: creation (on the heap or in caller memory), steps,
//! state, forces and velocities, diagnostics and fields.

use core::mem::MaybeUninit;

use kernel::simulation::PreviousView;
use kernel::solve::GmresParams;
use kernel::{Accuracy, Effects, Options, Particles, Simulation, StateView};

use crate::arena;
use crate::boundary::{count, guard, input, non_null, output, positive_count, store};
use crate::executor::Executor;
use crate::flow::flow_of;
use crate::status::{fail, fail_with, janus_status};
use crate::structs::{self, janus_diagnostics, janus_options, janus_params, janus_step_report};

/// An opaque simulation: the particles, the physics, the time-stepping state,
/// every buffer a step needs, and its own thread pool. Made by
/// `janus_simulation_create` or `janus_simulation_create_in`; free it with
/// `janus_simulation_free`. One handle must not be used from two threads at
/// once; distinct handles are independent and may be stepped concurrently.
pub struct janus_simulation {
    pub(crate) sim: Simulation,
    pub(crate) exec: Executor,
    /// The caller's buffer, for a handle made by `janus_simulation_create_in`.
    region: Option<arena::Carved>,
    /// Set while an operation runs; stays set if it panicked.
    poisoned: bool,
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
        count(o.threads, "options.threads")?;
        Ok(Recipe {
            params: p.to_kernel(),
            kernel_options: kernel_options(&o)?,
            options: o,
        })
    }

    /// The simulation of `arrays` (allocating on this thread's mode).
    fn simulation(&self, arrays: &Arrays) -> Result<Simulation, janus_status> {
        let flow = flow_of(&self.options)?;
        Simulation::new(self.params, self.kernel_options, flow, arrays.particles())
            .map_err(fail_with)
    }

    /// The handle's thread pool, always on the system heap: its threads
    /// outlive any single call.
    fn executor(&self) -> Result<Executor, janus_status> {
        // `threads` was checked non-negative by `read`.
        Executor::new(self.options.threads as usize)
            .map_err(|e| fail(janus_status::ThreadPool, format_args!("{e}")))
    }

    /// An upper bound on the bytes `janus_simulation_create_in` needs for
    /// `nb` particles: a dry creation of well-separated unit disks (the
    /// kernel's allocations depend on `nb`, the options and the flow kind
    /// only), measured.
    fn bytes_needed(&self, nb: usize) -> Result<usize, janus_status> {
        let x: Vec<f64> = (0..nb).map(|i| 3.0 * i as f64).collect();
        let zeros = vec![0.0; nb];
        let ones = vec![1.0; nb];
        let arrays = Arrays {
            x: &x,
            y: &zeros,
            theta: &zeros,
            b: &zeros,
            radius: &ones,
        };
        let (made, bytes) = arena::measured(|| {
            let sim = self.simulation(&arrays)?;
            let handle = Box::new(MaybeUninit::<janus_simulation>::uninit());
            Ok::<_, janus_status>((sim, handle))
        });
        made.map(|_| bytes)
    }
}

/// Runs `f` on the handle at `p`, poisoning it if `f` panics.
///
/// # Safety
/// `p` must be NULL or a live handle not used elsewhere during the call.
pub(crate) unsafe fn on_handle<F>(p: *mut janus_simulation, f: F) -> janus_status
where
    F: FnOnce(&mut janus_simulation) -> Result<(), janus_status>,
{
    guard(|| {
        non_null(p, "simulation")?;
        // SAFETY: a live, exclusively used handle by the caller's contract.
        let h = unsafe { &mut *p };
        if h.poisoned {
            return Err(fail(
                janus_status::Panic,
                format_args!("the handle was poisoned by an earlier panic; free it"),
            ));
        }
        h.poisoned = true;
        let r = f(h);
        h.poisoned = false;
        r
    })
}

/// Creates a simulation of `nb` particles on the heap.
///
/// Particles: centres `(x[i], y[i])` in nm, director angles `theta[i]` in
/// radians, boundary shifts `b[i]` (eq. bc-type; dimensionless), radii
/// `radius[i]` in nm (the paper's 1.25); five separate arrays of length `nb`,
/// copied. `params` and `options` are read and may be discarded afterwards
/// (except what `options.flow_user` points to). On success `*out` is the new
/// handle; free it with `janus_simulation_free`. On failure `*out` is left
/// unchanged.
///
/// Errors: NULL_POINTER, BAD_STRUCT_SIZE, NO_PARTICLES (`nb <= 0`),
/// BAD_POINT_COUNT, NON_FINITE, NON_POSITIVE, OVERLAP, INVALID_PARAMETER,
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
        let handle = arena::on_system_heap(|| {
            Box::new(janus_simulation {
                sim,
                exec,
                region: None,
                poisoned: false,
            })
        });
        // SAFETY: `out` is non-NULL and writable.
        unsafe { store(out, Box::into_raw(handle), "out") }
    })
}

/// The bytes `janus_simulation_create_in` needs for `nb` particles with
/// these `params` and `options`, written to `*bytes`. The size depends on
/// `nb`, `options.points`, `options.gmres_restart`, the effects switched on
/// and whether there is a background flow; it covers any alignment of the
/// caller's buffer.
///
/// Errors: those of `janus_simulation_create` that do not need the particles.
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
        let needed = recipe.bytes_needed(positive_count(nb, "nb")?)?;
        unsafe { store(bytes, needed, "bytes") }
    })
}

/// Creates a simulation that lives in the caller's buffer `memory[0..bytes]`
/// (any alignment), which must hold at least what
/// `janus_simulation_workspace_size` reported. Arguments and errors as for
/// `janus_simulation_create`, and BUFFER_TOO_SMALL. The handle `*out` points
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
        let exec = recipe.executor()?;
        let too_small = |recipe: &Recipe| {
            let needed = recipe.bytes_needed(arrays.x.len())?;
            Err(fail(
                janus_status::BufferTooSmall,
                format_args!("caller memory of {bytes} bytes, {needed} needed"),
            ))
        };
        // SAFETY: `memory[..bytes]` is the caller's until the handle is freed.
        let carved = unsafe {
            arena::carve(memory.cast(), bytes, || {
                recipe.simulation(&arrays).map(|sim| {
                    Box::new(janus_simulation {
                        sim,
                        exec,
                        region: None,
                        poisoned: false,
                    })
                })
            })
        };
        let Some((region, made, fitted)) = carved else {
            return too_small(&recipe);
        };
        match made {
            Ok(mut handle) if fitted => {
                handle.region = Some(region);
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
                    None => too_small(&recipe),
                }
            }
        }
    })
}

/// Frees a handle made by `janus_simulation_create` or
/// `janus_simulation_create_in` (after which the caller's memory is free
/// again). NULL is ignored. The handle must not be used afterwards.
///
/// # Safety
/// `simulation` must be NULL or a live handle, not used elsewhere.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_free(simulation: *mut janus_simulation) {
    guard(|| {
        if simulation.is_null() {
            return Ok(());
        }
        // SAFETY: a live handle made by `Box::into_raw`, handed back once.
        let mut handle = unsafe { Box::from_raw(simulation) };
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
/// that would need more than 1024 points), PANIC; on error nothing changes.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `points` NULL (an error) or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_refine(
    simulation: *mut janus_simulation,
    points: *mut i64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            non_null(points, "points")?;
            if h.region.is_some() {
                return Err(fail(
                    janus_status::InvalidParameter,
                    format_args!(
                        "refinement reallocates: it needs a janus_simulation_create handle"
                    ),
                ));
            }
            let refined = h.sim.refine().map_err(fail_with)?;
            store(points, refined.map_or(0, |n| n as i64), "points")
        })
    }
}

/// Advances the simulation by `dt` ns: the hydrophobic solve, repulsion,
/// the external forces (`janus_simulation_set_external_forces`) added,
/// background flow, mobility solve at the current state (each stage only if
/// switched on) and one Adams–Bashforth 2 update of positions and angles
/// (forward Euler on the first step), `y += dt ((1 + r/2) f_n - (r/2) f_{n-1})`
/// with `r = dt / dt_prev`. Allocates nothing. `report` may be NULL; else
/// its `struct_size` must be set (`janus_step_report_default`), and it
/// receives what the step did.
///
/// Errors: NON_FINITE or NON_POSITIVE (`dt`), NO_CONVERGENCE, OVERLAP (the
/// step would make particles overlap: retry with a smaller `dt`),
/// BAD_STRUCT_SIZE. On error the state is exactly as before.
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
/// Errors: NULL_POINTER, INVALID_PARAMETER (`steps < 0`), NON_FINITE,
/// NON_POSITIVE (`previous_dt`), OVERLAP. On error nothing changes.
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
/// to `*diagnostics`, whose `struct_size` must be set
/// (`janus_diagnostics_default`). Computes the energy if needed.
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
/// Errors: INVALID_PARAMETER (hydrophobic off, or a target inside a
/// particle), NON_FINITE, NULL_POINTER; nothing is written on error.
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
/// Errors: INVALID_PARAMETER (hydrodynamics off), NON_FINITE, NULL_POINTER.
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
