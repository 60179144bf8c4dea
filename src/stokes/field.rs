//! The fluid velocity anywhere after a mobility solve (paper eq. velocity):
//! `u(x) = u_inf(x) + sum_j [S F_j + R T_j + M_j](x)` outside the disks, the
//! rigid motion `v_i + omega_i (x - a_i)^perp` inside disk `i`.

use super::complex::Complex;
use super::exterior::rigid_motion;
use super::interaction::free_field;
use super::mobility::{check_array, MobilityWorkspace};
use crate::Error;

/// Fluid velocity `(ux[m], uy[m])` at the targets `(tx[m], ty[m])` for the
/// problem last solved in `ws`. `background` is `u_inf` at the targets (the
/// kernel only knows it at the nodes), or `None` for a fluid at rest at
/// infinity. A target inside disk `i` (`|x - a_i| < c_i`) gets that disk's
/// rigid velocity; on a circle both expressions agree to truncation accuracy.
///
/// Errors: `InvalidParameter` when `ws` holds no successful solve,
/// `LengthMismatch`, `NonFinite`.
pub fn fluid_velocity(
    ws: &MobilityWorkspace,
    tx: &[f64],
    ty: &[f64],
    background: Option<(&[f64], &[f64])>,
    ux: &mut [f64],
    uy: &mut [f64],
) -> Result<(), Error> {
    if !ws.solved {
        return Err(Error::InvalidParameter {
            what: "workspace holds no solved mobility problem",
        });
    }
    let len = tx.len();
    check_array("target x", tx, len)?;
    check_array("target y", ty, len)?;
    if let Some((bx, by)) = background {
        check_array("background x", bx, len)?;
        check_array("background y", by, len)?;
    }
    for out in [&*ux, &*uy] {
        if out.len() != len {
            return Err(Error::LengthMismatch {
                expected: len,
                found: out.len(),
            });
        }
    }
    let n = ws.n_points();
    let frames = &ws.frames;
    for m in 0..len {
        let x = Complex::new(tx[m], ty[m]);
        let inside = (0..frames.len()).find(|&i| frames.offset(i, x).abs() < frames.radius[i]);
        let u = match inside {
            Some(i) => {
                let modes = &ws.modes[2 * n * i..2 * n * (i + 1)];
                let (v, omega) = rigid_motion(&modes[..n], &modes[n..], frames.radius[i]);
                frames.phase[i] * v + Complex::I * frames.offset(i, x).scale(omega)
            }
            None => {
                let u = ws.loads.velocity(frames, x) + free_field(frames, &ws.modes, n, x, None);
                match background {
                    Some((bx, by)) => u + Complex::new(bx[m], by[m]),
                    None => u,
                }
            }
        };
        ux[m] = u.re;
        uy[m] = u.im;
    }
    Ok(())
}
