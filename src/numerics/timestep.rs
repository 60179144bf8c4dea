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

use crate::check::{finite_of_length, length, positive};
use crate::Error;

/// The largest step ratio `r = dt / dt_prev`: `1e6`. The previous rates enter
/// with weight `r/2`, so their rounding (relative `eps`) is amplified `r/2`
/// times: at `1e6`, 1.1e-10 of the step's motion. Beyond, the update is
/// rounding noise, and overflows (`dt_prev = 1e-300`, `dt = 1e300` gave NaN).
/// A shorter step than the previous (`r < 1`) is always fine.
pub const MAX_STEP_RATIO: f64 = 1e6;

/// One AB2 update of `y` (in place) with current rates `f`, previous rates
/// `f_prev` taken with step `dt_prev`; `None` for the first (Euler) step.
/// Errors, with nothing written: rates of another length than `y`
/// (`LengthMismatch`); a NaN or infinite entry of `y`, `f` or `f_prev`
/// (`NonFinite`); a `dt` or `dt_prev` that is not finite and positive; a
/// ratio `dt / dt_prev` above [`MAX_STEP_RATIO`] (`OutOfRange`); an update
/// that is not finite (`NonFinite { what: "AB2 update" }`: the rates times
/// `dt` overflow).
pub fn adams_bashforth2(
    y: &mut [f64],
    f: &[f64],
    previous: Option<(&[f64], f64)>,
    dt: f64,
) -> Result<(), Error> {
    positive("dt", dt)?;
    length(y.len(), f.len())?;
    finite_of_length("y", y, y.len())?;
    finite_of_length("f", f, y.len())?;
    // AB2's weights `(a, b)` of `f` and `f_prev`; `None`: forward Euler.
    let (weights, f_prev) = match previous {
        None => (None, f),
        Some((f_prev, dt_prev)) => {
            positive("dt_prev", dt_prev)?;
            finite_of_length("f_prev", f_prev, y.len())?;
            let r = dt / dt_prev;
            if r > MAX_STEP_RATIO {
                return Err(Error::OutOfRange {
                    what: "dt / dt_prev",
                    index: 0,
                    value: r,
                    range: "(0, 1e6]",
                });
            }
            (Some((dt * (1.0 + 0.5 * r), -dt * 0.5 * r)), f_prev)
        }
    };
    let update = |(y, (f, g)): (&f64, (&f64, &f64))| match weights {
        None => *y + dt * f,
        Some((a, b)) => *y + (a * f + b * g),
    };
    let values = || y.iter().zip(f.iter().zip(f_prev));
    if let Some(index) = values().map(update).position(|v| !v.is_finite()) {
        return Err(Error::NonFinite {
            what: "AB2 update",
            index,
        });
    }
    for (k, v) in y.iter_mut().enumerate() {
        *v = update((&*v, (&f[k], &f_prev[k])));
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

    /// The audit's cases: NaN rates, an overflowing ratio, an overflowing
    /// update; each refused with nothing written.
    #[test]
    fn non_finite_inputs_ratios_and_updates_are_refused() {
        let mut y = [1.0, 2.0];
        let nan = adams_bashforth2(&mut y, &[1.0, f64::NAN], None, 0.1);
        assert_eq!(
            nan,
            Err(Error::NonFinite {
                what: "f",
                index: 1
            })
        );
        let prev = [1.0, 1.0];
        let nan_prev = adams_bashforth2(&mut y, &[1.0, 1.0], Some((&[0.0, f64::NAN], 0.1)), 0.1);
        assert_eq!(
            nan_prev,
            Err(Error::NonFinite {
                what: "f_prev",
                index: 1
            })
        );
        let ratio = adams_bashforth2(&mut y, &[1.0, 1.0], Some((&prev, 1e-300)), 1e300);
        assert!(
            matches!(
                ratio,
                Err(Error::OutOfRange {
                    what: "dt / dt_prev",
                    ..
                })
            ),
            "{ratio:?}"
        );
        let overflow = adams_bashforth2(&mut y, &[1.0, 1e300], None, 1e10);
        assert_eq!(
            overflow,
            Err(Error::NonFinite {
                what: "AB2 update",
                index: 1
            })
        );
        assert_eq!(y, [1.0, 2.0]);
        // the largest ratio is accepted
        adams_bashforth2(&mut y, &[1.0, 1.0], Some((&prev, 1e-6)), 1.0).unwrap();
        assert_eq!(y, [2.0, 3.0]);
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
