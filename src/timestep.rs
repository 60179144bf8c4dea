//! Second-order Adams–Bashforth time stepping of positions and angles, with
//! forward Euler for the first step (paper section II).
//!
//! With velocities `f_n` at step `n`, step `dt_n` and ratio `r = dt_n / dt_{n-1}`,
//! the variable-step AB2 update is
//!
//! ```text
//! y_{n+1} = y_n + dt_n [ (1 + r/2) f_n - (r/2) f_{n-1} ],
//! ```
//!
//! which is the classical `y_n + dt (3/2 f_n - 1/2 f_{n-1})` for a constant step,
//! and stays second order when a caller retries a failed step with a smaller
//! `dt`.

use crate::check::{length, positive};
use crate::Error;

/// One AB2 update of `y` (in place) with current rates `f`, previous rates
/// `f_prev` taken with step `dt_prev`; `None` for the first (Euler) step.
/// Errors (nothing written): rates of another length than `y`, a `dt` or
/// `dt_prev` that is not finite and positive.
pub fn adams_bashforth2(
    y: &mut [f64],
    f: &[f64],
    previous: Option<(&[f64], f64)>,
    dt: f64,
) -> Result<(), Error> {
    positive("dt", dt)?;
    length(y.len(), f.len())?;
    if let Some((f_prev, dt_prev)) = previous {
        positive("dt_prev", dt_prev)?;
        length(y.len(), f_prev.len())?;
    }
    match previous {
        None => y.iter_mut().zip(f).for_each(|(y, f)| *y += dt * f),
        Some((f_prev, dt_prev)) => {
            let r = dt / dt_prev;
            let (a, b) = (dt * (1.0 + 0.5 * r), -dt * 0.5 * r);
            for ((y, f), g) in y.iter_mut().zip(f).zip(f_prev) {
                *y += a * f + b * g;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y' = cos t from y(0) = 0 on [0, 1]: the end error falls fourfold when
    /// dt halves (second order), with a first Euler step (local error O(dt^2)).
    #[test]
    fn second_order_on_a_known_solution() {
        let run = |steps: usize| {
            let dt = 1.0 / steps as f64;
            let mut y = [0.0];
            let mut prev: Option<[f64; 1]> = None;
            for k in 0..steps {
                let f = [libm::cos(k as f64 * dt)];
                adams_bashforth2(&mut y, &f, prev.as_ref().map(|p| (&p[..], dt)), dt).unwrap();
                prev = Some(f);
            }
            (y[0] - libm::sin(1.0)).abs()
        };
        let (e1, e2, e3) = (run(50), run(100), run(200));
        for ratio in [e1 / e2, e2 / e3] {
            assert!((3.6..4.4).contains(&ratio), "ratio {ratio}");
        }
    }

    #[test]
    fn variable_step_reduces_to_constant_step() {
        let (mut a, mut b) = ([1.0, 2.0], [1.0, 2.0]);
        adams_bashforth2(&mut a, &[0.5, -1.0], Some((&[0.25, 3.0], 0.2)), 0.2).unwrap();
        for (y, (f, g)) in b.iter_mut().zip([(0.5, 0.25), (-1.0, 3.0)]) {
            *y += 0.2 * (1.5 * f - 0.5 * g);
        }
        assert!((a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15);
    }

    #[test]
    fn bad_input_writes_nothing() {
        let mut y = [1.0, 2.0];
        assert!(adams_bashforth2(&mut y, &[1.0], None, 0.1).is_err());
        assert!(adams_bashforth2(&mut y, &[1.0, 1.0], None, 0.0).is_err());
        assert!(adams_bashforth2(&mut y, &[1.0, 1.0], Some((&[1.0, 1.0], f64::NAN)), 0.1).is_err());
        assert_eq!(y, [1.0, 2.0]);
    }

    /// Variable steps stay second order: y' = y, alternating dt and dt/2.
    #[test]
    fn variable_step_is_second_order() {
        let run = |h: f64| {
            let (mut t, mut y) = (0.0, [1.0]);
            let mut prev: Option<([f64; 1], f64)> = None;
            let mut k = 0;
            while t < 1.0 - 1e-12 {
                let dt = if k % 2 == 0 { h } else { 0.5 * h };
                let f = [y[0]];
                adams_bashforth2(&mut y, &f, prev.as_ref().map(|(p, d)| (&p[..], *d)), dt).unwrap();
                prev = Some((f, dt));
                t += dt;
                k += 1;
            }
            (y[0] - libm::exp(t)).abs()
        };
        let ratio = run(0.02) / run(0.01);
        assert!((3.5..4.5).contains(&ratio), "ratio {ratio}");
    }
}
