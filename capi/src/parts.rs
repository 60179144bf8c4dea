//! The step's parts for a host code: external forces held by the handle, the
//! hydrophobic forces alone, the repulsion alone, and the mobility solve of
//! given forces. Each equals, bit for bit, the corresponding stage of
//! `janus_simulation_step` (which is made of them) and allocates nothing.

use core::mem::size_of;

use kernel::external::ExternalView;
use kernel::step::SolveReport;

use crate::boundary::{input, output, store};
use crate::simulation::{janus_simulation, on_handle};
use crate::status::{fail_with, janus_status};
use crate::structs::{self, janus_gmres_info};

/// The names of the force and torque arrays.
const LOADS: [&str; 3] = ["fx", "fy", "torque"];

/// Three caller arrays of `nb` doubles to write, named `names`.
///
/// # Safety
/// Each pointer NULL or writable for `nb` doubles.
unsafe fn outputs3<'a>(
    [a, b, c]: [*mut f64; 3],
    nb: usize,
    names: [&str; 3],
) -> Result<[&'a mut [f64]; 3], janus_status> {
    unsafe {
        Ok([
            output(a, nb, names[0])?,
            output(b, nb, names[1])?,
            output(c, nb, names[2])?,
        ])
    }
}

/// Three caller arrays of `nb` doubles to read, named `names`.
///
/// # Safety
/// Each pointer NULL or readable for `nb` doubles.
unsafe fn inputs3<'a>(
    [a, b, c]: [*const f64; 3],
    nb: usize,
    names: [&str; 3],
) -> Result<[&'a [f64]; 3], janus_status> {
    unsafe {
        Ok([
            input(a, nb, names[0])?,
            input(b, nb, names[1])?,
            input(c, nb, names[2])?,
        ])
    }
}

/// Refuses a bad `info` (NULL is fine) before anything runs.
///
/// # Safety
/// `info` NULL or valid for its `struct_size`.
unsafe fn check_info(info: *mut janus_gmres_info) -> Result<(), janus_status> {
    match info.is_null() {
        true => Ok(()),
        false => unsafe { structs::check(info, "info") },
    }
}

/// Writes a solve's report to `info` (NULL: not wanted); a solve that did not
/// run reports iterations -1, residual 0.
///
/// # Safety
/// `info` NULL or valid for its `struct_size`.
unsafe fn write_info(
    info: *mut janus_gmres_info,
    solve: Option<SolveReport>,
) -> Result<(), janus_status> {
    if info.is_null() {
        return Ok(());
    }
    let (iterations, residual) = solve.map_or((-1, 0.0), |s| (s.iterations as i64, s.residual));
    let value = janus_gmres_info {
        struct_size: size_of::<janus_gmres_info>(),
        iterations,
        residual,
    };
    unsafe { structs::write(info, value, "info") }
}

/// Sets the external forces `(fx[i], fy[i])` (pN) and torques `torque[i]`
/// (pN nm) on each particle (arrays of `nb` doubles, copied): held until
/// changed (zero at creation), added to the computed ones by every
/// `janus_simulation_step` and by `janus_simulation_dynamics`,
/// `F = (F_hydrophobic + F_repulsion) + F_external`,
/// `T = T_hydrophobic + T_external`; part of the state a checkpoint saves
/// (`janus_simulation_get_external_forces`; `janus_simulation_set_state`
/// leaves them as they are). Allocates nothing.
///
/// Errors: NULL_POINTER, NON_FINITE (NaN or infinite, naming the array and
/// the index), INVALID_PARAMETER (a force outside [-1e6, 1e6] pN or a torque
/// outside [-1e6, 1e6] pN nm, naming the array and the index); on error
/// nothing changes.
///
/// # Safety
/// `simulation` must be NULL or a live handle; each array NULL or readable
/// for `nb` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_set_external_forces(
    simulation: *mut janus_simulation,
    fx: *const f64,
    fy: *const f64,
    torque: *const f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let [fx, fy, torque] = inputs3([fx, fy, torque], nb, LOADS)?;
            let external = ExternalView { fx, fy, torque };
            h.sim.set_external_forces(external).map_err(fail_with)
        })
    }
}

/// Reads the external forces (pN) and torques (pN nm) in effect into arrays
/// of `nb` doubles (zeros unless set). Allocates nothing.
///
/// Errors: NULL_POINTER (nothing is written).
///
/// # Safety
/// `simulation` must be NULL or a live handle; each array NULL or writable
/// for `nb` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_get_external_forces(
    simulation: *mut janus_simulation,
    fx: *mut f64,
    fy: *mut f64,
    torque: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let outputs = outputs3([fx, fy, torque], nb, LOADS)?;
            let e = h.sim.external_forces();
            for (o, v) in outputs.into_iter().zip([e.fx, e.fy, e.torque]) {
                o.copy_from_slice(v);
            }
            Ok(())
        })
    }
}

/// The hydrophobic part alone at the current configuration: the
/// screened-Laplace solve (eq. SL_BIE2) and the stress forces (eq. FandTdef):
/// forces `fx, fy` (pN) and torques (pN nm), arrays of `nb` doubles, and the
/// free energy `*energy` (eq. free_energy2, pN). `info` may be NULL; else its
/// `struct_size` must be set (`janus_gmres_info_default`) and it receives
/// the solve's GMRES report. With hydrophobic attraction switched off: zeros,
/// and iterations -1, residual 0. Allocates nothing.
///
/// Errors: NULL_POINTER, BAD_STRUCT_SIZE, NO_CONVERGENCE; nothing is written
/// on error.
///
/// # Safety
/// `simulation` must be NULL or a live handle; arrays NULL or writable for
/// `nb` doubles; `energy` NULL or writable; `info` NULL or valid for its
/// `struct_size`.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_hydrophobic_forces(
    simulation: *mut janus_simulation,
    fx: *mut f64,
    fy: *mut f64,
    torque: *mut f64,
    energy: *mut f64,
    info: *mut janus_gmres_info,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let [fx, fy, torque] = outputs3([fx, fy, torque], nb, LOADS)?;
            crate::boundary::non_null(energy, "energy")?;
            check_info(info)?;
            let (exec, sim) = (&h.exec, &mut h.sim);
            let part = exec
                .run(|| sim.hydrophobic_forces(fx, fy, torque))
                .map_err(fail_with)?;
            store(energy, part.energy, "energy")?;
            write_info(info, part.solve)
        })
    }
}

/// The steric repulsion alone at the current configuration: forces `fx, fy`
/// (pN), torques (zero: central forces; written for symmetry with
/// `janus_simulation_hydrophobic_forces`), arrays of `nb` doubles, and its
/// energy `*energy` (pN). Zeros with repulsion switched off. Allocates
/// nothing.
///
/// Errors: NULL_POINTER; nothing is written on error.
///
/// # Safety
/// `simulation` must be NULL or a live handle; arrays NULL or writable for
/// `nb` doubles; `energy` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_repulsion_forces(
    simulation: *mut janus_simulation,
    fx: *mut f64,
    fy: *mut f64,
    torque: *mut f64,
    energy: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let [fx, fy, torque] = outputs3([fx, fy, torque], nb, LOADS)?;
            crate::boundary::non_null(energy, "energy")?;
            let e = h.sim.repulsion_forces(fx, fy, torque).map_err(fail_with)?;
            store(energy, e, "energy")
        })
    }
}

/// The mobility solve at the current configuration (eqs. stokes–force):
/// given forces `fx, fy` (pN) and torques (pN nm) on each particle, and the
/// handle's background flow at the current time, the rigid velocities
/// `vx, vy` (nm/ns) and angular velocities `omega` (1/ns); arrays of `nb`
/// doubles, outputs not overlapping inputs. The handle's external forces are
/// not added: pass the total. With hydrodynamics off, each particle's
/// isolated-disk mobility, as in a step. `info` may be NULL; else its
/// `struct_size` must be set, and it receives the Stokes GMRES report
/// (iterations -1, residual 0 when hydrodynamics are off). Allocates
/// nothing. Afterwards `janus_simulation_dynamics` and the fields recompute
/// the step's own forces.
///
/// Errors: NULL_POINTER, NON_FINITE (naming fx, fy or torque and the index),
/// BAD_STRUCT_SIZE, NO_CONVERGENCE; nothing is written on error.
///
/// # Safety
/// `simulation` must be NULL or a live handle; inputs NULL or readable and
/// outputs NULL or writable for `nb` doubles; `info` NULL or valid for its
/// `struct_size`.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_mobility(
    simulation: *mut janus_simulation,
    fx: *const f64,
    fy: *const f64,
    torque: *const f64,
    vx: *mut f64,
    vy: *mut f64,
    omega: *mut f64,
    info: *mut janus_gmres_info,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let [fx, fy, torque] = inputs3([fx, fy, torque], nb, LOADS)?;
            let [vx, vy, omega] = outputs3([vx, vy, omega], nb, ["vx", "vy", "omega"])?;
            check_info(info)?;
            let (exec, sim) = (&h.exec, &mut h.sim);
            let part = exec
                .run(|| sim.mobility(fx, fy, torque, vx, vy, omega))
                .map_err(fail_with)?;
            write_info(info, part.solve)
        })
    }
}
