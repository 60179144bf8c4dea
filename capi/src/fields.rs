//! Fields of the current state beyond `u` and the fluid velocity at points:
//! the gradient of `u`, `u`'s normal derivative on the boundaries, the
//! densities of both solves, and each particle's local order. Per-node
//! arrays hold `nb * n` doubles, node `k` of particle `i` at `i n + k`, with
//! `n` the points per particle (`janus_simulation_resolution`) and node `k`
//! at angle `2 pi k / n` from the particle's director.

use crate::boundary::{count, input, output};
use crate::simulation::{janus_simulation, on_handle, Handle};
use crate::status::{fail_with, janus_status};

/// The per-node array at `p` (`nb * n` doubles).
///
/// # Safety
/// `p` NULL or writable for `nb * n` doubles.
unsafe fn per_node<'a>(h: &Handle, p: *mut f64, what: &str) -> Result<&'a mut [f64], janus_status> {
    unsafe { output(p, h.sim.len() * h.sim.options().points, what) }
}

/// The water order parameter `u` and its gradient `(gx[k], gy[k])` (1/nm) at
/// the `m` targets `(tx[k], ty[k])` (nm) outside every particle. Needs
/// hydrophobic attraction on. Allocates nothing.
///
/// Errors: INVALID_PARAMETER (hydrophobic off, a target inside a particle,
/// `m < 0`), NON_FINITE, NULL_POINTER; nothing is written on error.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `tx, ty` NULL or readable,
/// `u, gx, gy` NULL or writable for `m` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_order_parameter_gradient(
    simulation: *mut janus_simulation,
    m: i64,
    tx: *const f64,
    ty: *const f64,
    u: *mut f64,
    gx: *mut f64,
    gy: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let m = count(m, "m")?;
            let (tx, ty) = (input(tx, m, "tx")?, input(ty, m, "ty")?);
            let (u, gx, gy) = (
                output(u, m, "u")?,
                output(gx, m, "gx")?,
                output(gy, m, "gy")?,
            );
            let (exec, sim) = (&h.exec, &mut h.sim);
            exec.run(|| sim.order_parameter_gradient(tx, ty, u, gx, gy))
                .map_err(fail_with)
        })
    }
}

/// The fluid velocity `(ux[k], uy[k])` (nm/ns) and its gradient
/// `dudx, dudy, dvdx, dvdy` (1/ns) at the `m` targets `(tx[k], ty[k])`,
/// background flow included, in closed form (Wirtinger derivatives of the
/// Stokeslets, rotlets and free fields); a target inside a particle gets its
/// rigid motion's (`dudy = -omega`, `dvdx = omega`). Needs hydrodynamics on
/// and a flow of known gradient (none, shear or Taylor–Green: not
/// JANUS_FLOW_CALLBACK). Allocates nothing.
///
/// Errors: INVALID_PARAMETER (hydrodynamics off, a callback flow, `m < 0`),
/// NON_FINITE, NULL_POINTER; nothing is written on error.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `tx, ty` NULL or readable,
/// the outputs NULL or writable for `m` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_fluid_velocity_gradient(
    simulation: *mut janus_simulation,
    m: i64,
    tx: *const f64,
    ty: *const f64,
    ux: *mut f64,
    uy: *mut f64,
    dudx: *mut f64,
    dudy: *mut f64,
    dvdx: *mut f64,
    dvdy: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let m = count(m, "m")?;
            let (tx, ty) = (input(tx, m, "tx")?, input(ty, m, "ty")?);
            let (ux, uy) = (output(ux, m, "ux")?, output(uy, m, "uy")?);
            let grad = [
                output(dudx, m, "dudx")?,
                output(dudy, m, "dudy")?,
                output(dvdx, m, "dvdx")?,
                output(dvdy, m, "dvdy")?,
            ];
            let (exec, sim) = (&h.exec, &mut h.sim);
            exec.run(|| sim.fluid_velocity_gradient(tx, ty, ux, uy, grad))
                .map_err(fail_with)
        })
    }
}

/// `u`'s normal derivative `du/dnu = grad u . nu` (outward normal, 1/nm) at
/// every particle's nodes, `dudn[i n + k]` (`nb * n` doubles: node `k` of
/// particle `i`, at angle `2 pi k / n` from its director, `n` from
/// `janus_simulation_resolution`):
/// the Fourier–Bessel series differentiated exactly, equal to the paper's
/// identity (eq. normal_deriv) to round-off. Needs hydrophobic attraction on.
/// Allocates nothing.
///
/// Errors: INVALID_PARAMETER (hydrophobic off), NULL_POINTER,
/// NO_CONVERGENCE.
///
/// # Safety
/// `simulation` must be NULL or a live handle; `dudn` NULL or writable for
/// `nb * n` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_boundary_normal_derivative(
    simulation: *mut janus_simulation,
    dudn: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let out = per_node(h, dudn, "dudn")?;
            let (exec, sim) = (&h.exec, &mut h.sim);
            exec.run(|| sim.boundary_normal_derivative(out))
                .map_err(fail_with)
        })
    }
}

/// The solved densities of the current state at every particle's nodes
/// (`nb * n` doubles each, node `k` of particle `i` at `i n + k`, as in
/// `janus_simulation_boundary_normal_derivative`); each output may be NULL
/// (not wanted):
/// - `sigma`: the screened-Laplace double-layer density,
///   `u = sum_j D_j[sigma_j]` (eq. SL_BIE); needs hydrophobic attraction;
/// - `yx, yy`: the Stokes mobility system's density, the trace
///   `Y = M - v - omega (x - a)^perp` of each particle's force- and
///   torque-free field `M` minus its rigid motion, in nm/ns, global frame;
///   needs hydrodynamics (both or neither).
///
/// Allocates nothing.
///
/// Errors: INVALID_PARAMETER (a density whose effect is off, or only one of
/// `yx, yy`), NO_CONVERGENCE; nothing is written on error.
///
/// # Safety
/// `simulation` must be NULL or a live handle; each output NULL or writable
/// for `nb * n` doubles.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_densities(
    simulation: *mut janus_simulation,
    sigma: *mut f64,
    yx: *mut f64,
    yy: *mut f64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            if yx.is_null() != yy.is_null() {
                return Err(crate::status::fail(
                    janus_status::InvalidParameter,
                    format_args!("yx and yy: give both or neither"),
                ));
            }
            let effects = h.sim.options().effects;
            if !sigma.is_null() && !effects.hydrophobic {
                return Err(crate::status::fail(
                    janus_status::InvalidParameter,
                    format_args!("sigma needs hydrophobic attraction switched on"),
                ));
            }
            if !yx.is_null() && !effects.hydrodynamics {
                return Err(crate::status::fail(
                    janus_status::InvalidParameter,
                    format_args!("yx, yy need hydrodynamics switched on"),
                ));
            }
            let (exec, sim) = (&h.exec, &mut h.sim);
            exec.run(|| sim.dynamics().map(|_| ())).map_err(fail_with)?;
            if !sigma.is_null() {
                let out = per_node(h, sigma, "sigma")?;
                h.sim.screened_laplace_density(out).map_err(fail_with)?;
            }
            if !yx.is_null() {
                let (x, y) = (per_node(h, yx, "yx")?, per_node(h, yy, "yy")?);
                h.sim.stokes_density(x, y).map_err(fail_with)?;
            }
            Ok(())
        })
    }
}

/// Each particle's local order: its term of `S2~` (eq. localS2, neighbours
/// within 4c, c the largest radius; `janus_diagnostics.local_s2` is their
/// mean over non-isolated particles), `(3 cos^2(theta_i - theta_bar_i) - 1)/2`
/// in [-1/2, 1], into `s2[i]`, and its number of neighbours within the
/// cut-off into `neighbours[i]` (arrays of `nb`); an isolated particle (no
/// neighbour) gets `s2[i] = 0`. Allocates nothing.
///
/// Errors: NULL_POINTER (nothing is written).
///
/// # Safety
/// `simulation` must be NULL or a live handle; `s2` NULL or writable for
/// `nb` doubles, `neighbours` for `nb` int64_t.
#[no_mangle]
pub unsafe extern "C" fn janus_simulation_local_order(
    simulation: *mut janus_simulation,
    s2: *mut f64,
    neighbours: *mut i64,
) -> janus_status {
    unsafe {
        on_handle(simulation, |h| {
            let nb = h.sim.len();
            let s2 = output(s2, nb, "s2")?;
            crate::boundary::non_null(neighbours, "neighbours")?;
            // SAFETY: non-NULL, `nb` writable values by the caller's contract.
            let counts = core::slice::from_raw_parts_mut(neighbours, nb);
            h.sim
                .local_orders(|i, value, near| {
                    s2[i] = value.unwrap_or(0.0);
                    counts[i] = near as i64;
                })
                .map_err(fail_with)
        })
    }
}
