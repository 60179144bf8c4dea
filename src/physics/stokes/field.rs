//! The fluid velocity anywhere after a mobility solve (paper eq. velocity):
//! `u(x) = u_inf(x) + sum_j [S F_j + R T_j + M_j](x)` outside the disks, the
//! rigid motion `v_i + omega_i (x - a_i)^perp` inside disk `i`. After a
//! solve in a tree workspace the sum over the disks goes through the tree
//! ([`super::hierarchy::Hierarchy::velocity_at`]): the disks of nearby leaves
//! exactly, far boxes through their multipoles, within the tree tolerance.

use super::complex::Complex;
use super::exterior::{horner_len, rigid_motion};
use super::hierarchy::Site;
use super::interaction::{disk_free_field_at, free_field};
use super::mobility::MobilityWorkspace;
use crate::check::{finite_of_length, finite_result, targets};
use crate::numerics::geometry::disks::strictly_inside;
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
    targets(tx, ty)?;
    if let Some((bx, by)) = background {
        finite_of_length("background x", bx, len)?;
        finite_of_length("background y", by, len)?;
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
    let len_table = horner_len(n);
    for m in 0..len {
        let x = Complex::new(tx[m], ty[m]);
        let site = match &ws.hierarchy {
            None => match (0..frames.len()).find(|&i| {
                let c = frames.center[i];
                strictly_inside(x.re, x.im, c.re, c.im, frames.radius[i])
            }) {
                Some(i) => Site::Inside(i),
                None => Site::Outside(
                    ws.loads.velocity(frames, x) + free_field(frames, &ws.tables, n, x),
                ),
            },
            Some(h) => h.velocity_at(frames, x, |j| {
                let table = &ws.tables[j * len_table..(j + 1) * len_table];
                disk_free_field_at(frames, j, table, x) + ws.loads.of_disk(frames, j, x)
            }),
        };
        let u = match site {
            Site::Inside(i) => {
                let modes = &ws.modes[2 * n * i..2 * n * (i + 1)];
                let (v, omega) = rigid_motion(&modes[..n], &modes[n..], frames.radius[i]);
                frames.phase[i] * v + Complex::I * frames.offset(i, x).scale(omega)
            }
            Site::Outside(u) => match background {
                Some((bx, by)) => u + Complex::new(bx[m], by[m]),
                None => u,
            },
        };
        ux[m] = u.re;
        uy[m] = u.im;
    }
    finite_result("fluid velocity x", ux)?;
    finite_result("fluid velocity y", uy)
}

#[cfg(test)]
mod tests {
    use super::super::mobility::{solve_mobility, MobilityInput};
    use super::*;
    use crate::numerics::geometry::Disks;
    use crate::numerics::solve::GmresParams;
    use core::f64::consts::PI;

    #[test]
    fn translating_disk_field_inside_and_out() {
        // A disk under force F alone translates with v = F (1/2 - ln c)/(4 pi mu);
        // outside, u = S F + (F c^2 / (8 pi mu)) (I / r^2 - 2 r r^T / r^4), whose
        // complex form is S F - conj(F) c^2 / (8 pi mu conj(zeta)^2).
        let (c, mu) = (1.25, 0.6);
        let (x, y, t, r) = ([0.4], [-0.3], [1.1], [c]);
        let disks = Disks {
            x: &x,
            y: &y,
            theta: &t,
            radius: &r,
        };
        let f = Complex::new(0.9, 0.4);
        let input = MobilityInput {
            disks,
            mu,
            fx: &[f.re],
            fy: &[f.im],
            torque: &[0.0],
            background: None,
        };
        let mut ws = MobilityWorkspace::new(16, 1, GmresParams::default()).unwrap();
        let (mut ux, mut uy) = ([0.0; 3], [0.0; 3]);
        let (tx, ty) = ([0.9, 2.0, -5.0], [0.0, 1.5, 3.0]);
        assert!(matches!(
            fluid_velocity(&ws, &tx, &ty, None, &mut ux, &mut uy),
            Err(Error::InvalidParameter { .. })
        ));
        let (mut vx, mut vy, mut om) = ([0.0], [0.0], [0.0]);
        solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut om).unwrap();
        fluid_velocity(&ws, &tx, &ty, None, &mut ux, &mut uy).unwrap();
        assert!((ux[0] - vx[0]).abs() < 1e-15 && (uy[0] - vy[0]).abs() < 1e-15);
        for m in 1..3 {
            let zeta = Complex::new(tx[m] - x[0], ty[m] - y[0]);
            let s = super::super::singularity::stokeslet(f, mu, zeta);
            let want = s - f.conj()
                * (zeta.conj() * zeta.conj())
                    .recip()
                    .scale(c * c / (8.0 * PI * mu));
            assert!((ux[m] - want.re).abs() < 1e-15 && (uy[m] - want.im).abs() < 1e-15);
        }
        assert_eq!(
            fluid_velocity(&ws, &tx, &ty[1..], None, &mut ux, &mut uy),
            Err(Error::LengthMismatch {
                expected: 3,
                found: 2
            })
        );
    }
}
