//! A small seeded pseudo-random generator: xoshiro256** (Blackman and Vigna,
//! "Scrambled linear pseudorandom number generators", ACM TOMS 2021;
//! reference code <https://prng.di.unimi.it/xoshiro256starstar.c>), its
//! state seeded by SplitMix64 (<https://prng.di.unimi.it/splitmix64.c>), as
//! the authors recommend. Not for cryptography.

use crate::Error;

/// SplitMix64 step: advance `state` by the golden-ratio increment and mix.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// xoshiro256** generator with a 256-bit state.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rng {
    s: [u64; 4],
}

impl Rng {
    /// The generator whose state is the first four SplitMix64 outputs from
    /// `seed` (never all zero: SplitMix64 is a bijection of its counter).
    pub fn new(seed: u64) -> Self {
        let mut state = seed;
        Rng {
            s: core::array::from_fn(|_| splitmix64(&mut state)),
        }
    }

    /// The generator with the given raw state, which must not be all zero.
    pub fn from_state(s: [u64; 4]) -> Result<Self, Error> {
        if s == [0; 4] {
            return Err(Error::InvalidParameter {
                what: "rng: the xoshiro256** state must not be all zero",
            });
        }
        Ok(Rng { s })
    }

    /// Next 64 random bits: output `rotl(5 s1, 7) 9`, then the xoshiro step.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform double in `[0, 1)`: the top 53 bits times `2^-53`.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_reference_outputs() {
        // first outputs of splitmix64.c for seed 1477776061723855037, as
        // listed in the reference test of rand_xoshiro (rust-random/rngs,
        // rand_xoshiro/src/splitmix64.rs)
        let mut state = 1_477_776_061_723_855_037;
        for want in [
            1_985_237_415_132_408_290u64,
            2_979_275_885_539_914_483,
            13_511_426_838_097_143_398,
            8_488_337_342_461_049_707,
            15_141_737_807_933_549_159,
        ] {
            assert_eq!(splitmix64(&mut state), want);
        }
    }

    #[test]
    fn xoshiro256starstar_reference_outputs() {
        // outputs of xoshiro256starstar.c from the state [1, 2, 3, 4], as
        // listed in rand_xoshiro/src/xoshiro256starstar.rs
        let mut rng = Rng::from_state([1, 2, 3, 4]).unwrap();
        for want in [
            11_520u64,
            0,
            1_509_978_240,
            1_215_971_899_390_074_240,
            1_216_172_134_540_287_360,
            607_988_272_756_665_600,
            16_172_922_978_634_559_625,
            8_476_171_486_693_032_832,
            10_595_114_339_597_558_777,
            2_904_607_092_377_533_576,
        ] {
            assert_eq!(rng.next_u64(), want);
        }
        assert!(Rng::from_state([0; 4]).is_err());
    }

    #[test]
    fn uniform_is_in_the_unit_interval_and_reproducible() {
        let mut a = Rng::new(42);
        let mut b = Rng::new(42);
        let mut sum = 0.0;
        let n = 10_000;
        for _ in 0..n {
            let u = a.uniform();
            assert_eq!(u, b.uniform());
            assert!((0.0..1.0).contains(&u));
            sum += u;
        }
        // mean of n uniforms: 1/2 with standard deviation 1/sqrt(12 n) ~ 0.0029;
        // five standard deviations
        assert!((sum / n as f64 - 0.5).abs() < 5.0 * 0.0029);
        assert_ne!(Rng::new(1).next_u64(), Rng::new(2).next_u64());
    }
}
