//! The gradient of the fluid velocity after a mobility solve, in closed form
//! from the representation of [`super::field`], with Wirtinger derivatives of
//! `U = u + i v`: `U_x = U_zeta + U_zetabar`, `U_y = i (U_zeta - U_zetabar)`,
//! so `du/dx = Re U_x`, `dv/dx = Im U_x`, `du/dy = Re U_y`, `dv/dy = Im U_y`.
//!
//! - Stokeslet ([`super::singularity`]): `4 pi mu U_zeta = (conj(F)/conj(zeta) - F/zeta) / 2`,
//!   `4 pi mu U_zetabar = -(F + conj(F) zeta / conj(zeta)) / (2 conj(zeta))`;
//! - rotlet: `U_zeta = 0`, `4 pi mu U_zetabar = -i T / conj(zeta)^2`;
//! - free field of a disk ([`super::exterior`]), in its frame with `w = 1/z`:
//!   `U = P(w) + (z - conj(w)) G(conj(w)) + R(conj(w))` with
//!   `P(w) = sum_k Y_{-k} w^k`, `G(wb) = sum_k k conj(Y_{-k}) wb^{k+1}`,
//!   `R(wb) = Re Y_1 wb + sum_{k>=2} Y_k wb^k`, whence
//!   `U_z = -w^2 P'(w) + G(wb)`,
//!   `U_zb = -wb^2 [R'(wb) - G(wb) + (z - wb) G'(wb)]`; back in the global
//!   frame (`z = e^{-i theta} zeta / c`): `U_zeta = U_z / c`,
//!   `U_zetabar = e^{2 i theta} U_zb / c`;
//! - inside disk `i`, the rigid motion: `U_zeta = i omega_i`, `U_zetabar = 0`.

use core::f64::consts::PI;

use super::complex::Complex;
use super::exterior::{horner_len, rigid_motion};
use super::mobility::MobilityWorkspace;
use crate::check::{finite_of_length, length};
use crate::numerics::geometry::disks::strictly_inside;
use crate::Error;

/// Wirtinger derivatives `(U_zeta, U_zetabar)`.
type Wirtinger = (Complex, Complex);

/// One Horner step with derivative: `(v, d) -> (v s + c, d s + v)`.
fn horner(vd: (Complex, Complex), s: Complex, c: Complex) -> (Complex, Complex) {
    (vd.0 * s + c, vd.1 * s + vd.0)
}

/// `(U_z, U_zb)` of the free field with Horner table `table`
/// ([`super::exterior::horner_table`]) at `z`, `|z| >= 1`, in the disk's frame.
pub fn exterior_gradient(table: &[Complex], z: Complex) -> Wirtinger {
    let w = z.recip();
    let wb = w.conj();
    let zero = (Complex::ZERO, Complex::ZERO);
    // p(w) = sum Y_{-k} w^{k-1}, q(wb) = sum k conj(Y_{-k}) wb^{k-1},
    // r(wb) = Y_h wb^{h-1} + sum t2_k wb^{k-1}, with their derivatives
    let (mut p, mut q, mut r) = (zero, zero, (table[0], Complex::ZERO));
    for t in table[1..].chunks_exact(3) {
        p = horner(p, w, t[0]);
        q = horner(q, wb, t[1]);
        r = horner(r, wb, t[2]);
    }
    let dp = p.0 + w * p.1; // P' = (w p)'
    let dr = r.0 + wb * r.1; // R' = (wb r)'
    let g = wb * wb * q.0;
    let dg = (wb * q.0).scale(2.0) + wb * wb * q.1;
    let uz = g - w * w * dp;
    let uzb = -(wb * wb * (dr - g + (z - wb) * dg));
    (uz, uzb)
}

/// `(U_zeta, U_zetabar)` of the Stokeslet of force `f` and the rotlet of
/// torque `t` at `zeta = x - a`.
fn singularity_gradient(f: Complex, t: f64, mu: f64, zeta: Complex) -> Wirtinger {
    let s = 1.0 / (4.0 * PI * mu);
    let zb_inv = zeta.conj().recip();
    let uz = (f.conj() * zb_inv - f * zeta.recip()).scale(0.5 * s);
    let stokeslet = -((f + f.conj() * zeta * zb_inv) * zb_inv).scale(0.5 * s);
    let rotlet = -(Complex::I * zb_inv * zb_inv).scale(t * s);
    (uz, stokeslet + rotlet)
}

/// The disturbance velocity gradient at `x` for the problem solved in `ws`:
/// `(U_zeta, U_zetabar)`, the rigid motion's inside a disk.
fn wirtinger_at(ws: &MobilityWorkspace, x: Complex) -> Wirtinger {
    let n = ws.n_points();
    let frames = &ws.frames;
    let inside = (0..frames.len()).find(|&i| {
        let c = frames.center[i];
        strictly_inside(x.re, x.im, c.re, c.im, frames.radius[i])
    });
    if let Some(i) = inside {
        let modes = &ws.modes[2 * n * i..2 * n * (i + 1)];
        let (_, omega) = rigid_motion(&modes[..n], &modes[n..], frames.radius[i]);
        return (Complex::new(0.0, omega), Complex::ZERO);
    }
    let loads = &ws.loads;
    let (mut uz, mut uzb) = (Complex::ZERO, Complex::ZERO);
    for (j, t) in ws.tables.chunks_exact(horner_len(n)).enumerate() {
        let (sz, szb) = singularity_gradient(
            loads.force[j],
            loads.torque[j],
            loads.mu,
            frames.offset(j, x),
        );
        let (fz, fzb) = exterior_gradient(t, frames.local(j, x));
        let (phase, scale) = (frames.phase[j], 1.0 / frames.radius[j]);
        uz += sz + fz.scale(scale);
        uzb += szb + (phase * phase * fzb).scale(scale);
    }
    (uz, uzb)
}

/// The gradient of the disturbance velocity (the background flow's not
/// included) at the targets `(tx[m], ty[m])` for the problem last solved in
/// `ws`: `grad[0][m] = du/dx`, `grad[1][m] = du/dy`, `grad[2][m] = dv/dx`,
/// `grad[3][m] = dv/dy` (1/ns). A target inside a disk gets its rigid
/// rotation's (`du/dy = -omega`, `dv/dx = omega`). Errors: no successful
/// solve (`InvalidParameter`), lengths, non-finite targets. Allocates nothing.
///
/// On a tree workspace ([`MobilityWorkspace::new_tree`]) too this is the
/// direct sum over every disk, exact and `O(Nb)` a target (the velocity
/// itself, [`super::fluid_velocity`], goes through the tree): the gradient
/// through the tree needs the derivative of the hierarchy's local
/// expansions, which [`super::hierarchy`] does not offer yet.
pub fn fluid_velocity_gradient(
    ws: &MobilityWorkspace,
    tx: &[f64],
    ty: &[f64],
    grad: [&mut [f64]; 4],
) -> Result<(), Error> {
    if !ws.solved {
        return Err(Error::InvalidParameter {
            what: "workspace holds no solved mobility problem",
        });
    }
    let len = tx.len();
    finite_of_length("target x", tx, len)?;
    finite_of_length("target y", ty, len)?;
    for g in &grad {
        length(len, g.len())?;
    }
    let [ux, uy, vx, vy] = grad;
    for m in 0..len {
        let (uz, uzb) = wirtinger_at(ws, Complex::new(tx[m], ty[m]));
        let dx = uz + uzb;
        let dy = Complex::I * (uz - uzb);
        (ux[m], uy[m], vx[m], vy[m]) = (dx.re, dy.re, dx.im, dy.im);
    }
    Ok(())
}
