//! A seeded small perturbation of a configuration: independent starts of
//! the same construction (the vesicle's ensembles, `docs/reproduction.md`).
//!
//! Each particle `i`, in order, draws three uniforms `u, v, w` in `[0, 1)`
//! from the generator of `seed` (xoshiro256**, `janus::config::rng`) and is
//! moved by `j sqrt(u) (cos 2 pi v, sin 2 pi v)` — uniform in the disk of
//! radius `j` — and its director turned by `(2 w - 1) j / c`, the same arc
//! length `j` at its rim (`c` its radius). No centre moves by more than `j`,
//! so a surface gap shrinks by at most `2 j`: with `j < gap / 2` no two
//! particles of the construction touch.

use std::f64::consts::PI;

use janus::config::rng::Rng;

/// Moves and turns every particle of `(x, y, theta)` (radii `radius`) by the
/// perturbation of amplitude `amplitude` (nm) and `seed` above; `amplitude
/// = 0` leaves them bit for bit.
pub fn jitter(
    x: &mut [f64],
    y: &mut [f64],
    theta: &mut [f64],
    radius: &[f64],
    amplitude: f64,
    seed: u64,
) {
    if amplitude == 0.0 {
        return;
    }
    let mut rng = Rng::new(seed);
    for (((x, y), theta), c) in x.iter_mut().zip(y).zip(theta).zip(radius) {
        let (u, v, w) = (rng.uniform(), rng.uniform(), rng.uniform());
        let r = amplitude * u.sqrt();
        let (s, co) = (2.0 * PI * v).sin_cos();
        *x += r * co;
        *y += r * s;
        *theta += (2.0 * w - 1.0) * amplitude / c;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring() -> [Vec<f64>; 4] {
        let n = 40;
        let phi = |k: usize| 2.0 * PI * k as f64 / n as f64;
        [
            (0..n).map(|k| 10.0 * phi(k).cos()).collect(),
            (0..n).map(|k| 10.0 * phi(k).sin()).collect(),
            (0..n).map(phi).collect(),
            vec![1.25; n],
        ]
    }

    #[test]
    fn moves_within_the_amplitude_reproducibly_and_differently_per_seed() {
        let [x0, y0, t0, c] = ring();
        let perturbed = |amplitude: f64, seed: u64| {
            let (mut x, mut y, mut t) = (x0.clone(), y0.clone(), t0.clone());
            jitter(&mut x, &mut y, &mut t, &c, amplitude, seed);
            (x, y, t)
        };
        let j = 0.1;
        let (x, y, t) = perturbed(j, 3);
        let mut largest = 0.0f64;
        for i in 0..x.len() {
            let moved = (x[i] - x0[i]).hypot(y[i] - y0[i]);
            assert!(moved <= j, "particle {i} moved {moved}");
            assert!((t[i] - t0[i]).abs() <= j / c[i], "particle {i} turned");
            largest = largest.max(moved);
        }
        // 40 draws of sqrt(u): all below 0.5 with probability 0.25^40
        assert!(largest > 0.5 * j, "{largest}");
        assert_eq!(perturbed(j, 3), (x.clone(), y.clone(), t.clone()));
        assert_ne!(perturbed(j, 4).0, x);
        assert_eq!(perturbed(0.0, 3), (x0, y0, t0));
    }
}
