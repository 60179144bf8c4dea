//! A counter-based stream of standard normal numbers: the `index`-th normal
//! of `(seed, step, stream)` is a pure function of the four, so it does not
//! depend on the thread count, on the order of evaluation, or on anything
//! but the step counter a checkpoint already holds.
//!
//! Key hashing: `h = mix(mix(mix(seed ^ C1) ^ step) ^ (stream << 56 | index))`
//! with `mix` the SplitMix64 finaliser (Steele, Lea, Flood, "Fast splittable
//! pseudorandom number generators", OOPSLA 2014; a bijection of `u64`), and
//! two uniforms `u1 = (mix(h) >> 11 + 1) 2^-53` in `(0, 1]`,
//! `u2 = (mix(h ^ C2) >> 11) 2^-53` in `[0, 1)`; then Box–Muller,
//! `z = sqrt(-2 ln u1) cos(2 pi u2)`, so `|z| <= sqrt(2 ln 2^53) = 8.57`.
//! `index < 2^56`.

use core::f64::consts::TAU;

/// The SplitMix64 finaliser (a bijection of `u64`).
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The golden-ratio increment: decorrelates the seed 0 from the counter.
const C1: u64 = 0x9e37_79b9_7f4a_7c15;
/// Separates the second uniform's hash from the first's.
const C2: u64 = 0xd1b5_4a32_d192_ed03;
/// `2^-53`.
const ULP: f64 = 1.0 / (1u64 << 53) as f64;

/// Which use a normal is drawn for: the noise and the random finite
/// difference of the drift draw from independent streams.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// The Brownian increment `W`.
    Noise = 0,
    /// The random finite difference's direction `W~`.
    Drift = 1,
}

/// The `index`-th standard normal of `(seed, step, stream)`.
pub fn normal(seed: u64, step: u64, stream: Stream, index: u64) -> f64 {
    let h = mix(mix(mix(seed ^ C1) ^ step) ^ ((stream as u64) << 56 | index));
    let u1 = ((mix(h) >> 11) + 1) as f64 * ULP;
    let u2 = (mix(h ^ C2) >> 11) as f64 * ULP;
    libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(TAU * u2)
}

/// `out[k] = normal(seed, step, stream, k)`.
pub fn fill_normal(seed: u64, step: u64, stream: Stream, out: &mut [f64]) {
    for (k, o) in out.iter_mut().enumerate() {
        *o = normal(seed, step, stream, k as u64);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mean, variance, fourth moment of 200 000 normals and the correlation of
    /// neighbours, within 5 standard errors (`sqrt(Var/n)`: 1, 2, 96 and 1
    /// over `sqrt(n)` for the four statistics of a standard normal).
    #[test]
    fn moments_of_a_standard_normal() {
        let n = 200_000u64;
        let (mut s1, mut s2, mut s4, mut c) = (0.0, 0.0, 0.0, 0.0);
        let mut prev = 0.0;
        for k in 0..n {
            let z = normal(7, k / 100, Stream::Noise, k % 100);
            s1 += z;
            s2 += z * z;
            s4 += z * z * z * z;
            c += z * prev;
            prev = z;
        }
        let nf = n as f64;
        let se = 1.0 / libm::sqrt(nf);
        assert!((s1 / nf).abs() < 5.0 * se, "mean {}", s1 / nf);
        assert!(
            (s2 / nf - 1.0).abs() < 5.0 * 2f64.sqrt() * se,
            "var {}",
            s2 / nf
        );
        assert!(
            (s4 / nf - 3.0).abs() < 5.0 * 96f64.sqrt() * se,
            "m4 {}",
            s4 / nf
        );
        assert!((c / nf).abs() < 5.0 * se, "lag-1 correlation {}", c / nf);
    }

    #[test]
    fn streams_seeds_and_steps_differ_and_repeat() {
        let a = normal(1, 2, Stream::Noise, 3);
        assert_eq!(a.to_bits(), normal(1, 2, Stream::Noise, 3).to_bits());
        for b in [
            normal(0, 2, Stream::Noise, 3),
            normal(1, 3, Stream::Noise, 3),
            normal(1, 2, Stream::Drift, 3),
            normal(1, 2, Stream::Noise, 4),
        ] {
            assert_ne!(a, b);
        }
        let mut out = [0.0; 5];
        fill_normal(1, 2, Stream::Noise, &mut out);
        assert_eq!(out[3].to_bits(), a.to_bits());
    }
}
