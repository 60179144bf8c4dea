//! Arguments for the C entries, drawn from a mixture: mostly valid values,
//! else boundary and hostile ones (zeros, subnormals, huge values, NaN,
//! infinities, integer extremes, NULL, wrong struct sizes). Every hostile
//! draw is recorded under its parameter's name, so that a finding says what
//! was hostile in the input that produced it.

use kernel::config::rng::Rng;

/// Boundary and hostile doubles, tried in place of any real argument.
pub const HOSTILE_REALS: [f64; 18] = [
    0.0,
    -0.0,
    5e-324,
    f64::MIN_POSITIVE,
    1e-300,
    1e-12,
    -1.0,
    1.0,
    2.0,
    1e12,
    1e154,
    1e300,
    1.7e308,
    f64::MAX,
    -f64::MAX,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

/// Boundary and hostile values of a count that sizes no caller array (a
/// count that sizes one is never larger than what the caller allocated: that
/// would break the header's contract, not test the library).
pub const HOSTILE_COUNTS: [i64; 6] = [0, -1, -2, i64::MIN, i64::MAX, 7];

/// Non-positive counts: the hostile values of a count that sizes an array.
pub const NON_POSITIVE_COUNTS: [i64; 3] = [0, -1, i64::MIN];

/// The generator of one input, and the parameters it drew hostile.
pub struct Draw {
    rng: Rng,
    /// The chance that one parameter is drawn hostile (fixed per input, so
    /// that some inputs are valid everywhere and reach deep into a run).
    pub hostility: f64,
    /// The parameters drawn hostile since the last [`Draw::take_hostile`].
    hostile: Vec<&'static str>,
}

impl Draw {
    /// The generator of input `index` of the run seeded with `seed`.
    pub fn new(seed: u64, index: u64) -> Draw {
        let mut rng = Rng::new(seed ^ index.wrapping_mul(0x9e37_79b9_7f4a_7c15));
        let hostility = [0.0, 0.02, 0.05, 0.15, 0.4][(rng.next_u64() % 5) as usize];
        Draw {
            rng,
            hostility,
            hostile: Vec::new(),
        }
    }

    /// Uniform in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.rng.next_u64() % n as u64) as usize
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.rng.uniform() < p
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.rng.uniform()
    }

    /// One of `values`, uniformly.
    pub fn pick<T: Copy>(&mut self, values: &[T]) -> T {
        values[self.below(values.len())]
    }

    /// True when `name` is to be drawn hostile; records it.
    pub fn hostile(&mut self, name: &'static str) -> bool {
        let h = self.chance(self.hostility);
        if h && !self.hostile.contains(&name) {
            self.hostile.push(name);
        }
        h
    }

    /// Whether `name` was drawn hostile since the last [`Draw::take_hostile`].
    pub fn drew_hostile(&self, name: &str) -> bool {
        self.hostile.contains(&name)
    }

    /// The parameters drawn hostile since the last call, sorted.
    pub fn take_hostile(&mut self) -> Vec<&'static str> {
        let mut h = core::mem::take(&mut self.hostile);
        h.sort_unstable();
        h
    }

    /// `valid`, or one of [`HOSTILE_REALS`].
    pub fn real(&mut self, name: &'static str, valid: f64) -> f64 {
        match self.hostile(name) {
            true => self.pick(&HOSTILE_REALS),
            false => valid,
        }
    }

    /// One of `valid`, or one of [`HOSTILE_REALS`].
    pub fn real_of(&mut self, name: &'static str, valid: &[f64]) -> f64 {
        let v = self.pick(valid);
        self.real(name, v)
    }

    /// Uniform in `[lo, hi)`, or one of [`HOSTILE_REALS`].
    pub fn real_in(&mut self, name: &'static str, lo: f64, hi: f64) -> f64 {
        let valid = self.uniform(lo, hi);
        self.real(name, valid)
    }

    /// `values` of which each may be replaced by a hostile one.
    pub fn reals(&mut self, name: &'static str, values: &[f64]) -> Vec<f64> {
        values.iter().map(|&v| self.real(name, v)).collect()
    }

    /// `values` of which one (at most) may be replaced by a hostile one:
    /// for long arrays, where [`Draw::reals`] would spoil nearly every
    /// input.
    pub fn reals_sparse(&mut self, name: &'static str, values: &[f64]) -> Vec<f64> {
        let mut v = values.to_vec();
        if self.hostile(name) {
            let k = self.below(v.len());
            v[k] = self.pick(&HOSTILE_REALS);
        }
        v
    }

    /// One of `valid`, or one of `hostile`.
    pub fn int(&mut self, name: &'static str, valid: &[i64], hostile: &[i64]) -> i64 {
        match self.hostile(name) {
            true => self.pick(hostile),
            false => self.pick(valid),
        }
    }

    /// `p`, or NULL.
    pub fn pointer<T>(&mut self, name: &'static str, p: *mut T) -> *mut T {
        match self.hostile(name) {
            true => core::ptr::null_mut(),
            false => p,
        }
    }

    /// A struct's `struct_size`: its size or (valid too) the size of one of
    /// its older prefixes, else a size that is none of them.
    pub fn struct_size(&mut self, name: &'static str, size: usize, prefixes: &[usize]) -> usize {
        match self.hostile(name) {
            true => self.pick(&[0, 1, 7, size - 1, size + 8, usize::MAX]),
            false if self.chance(0.2) => self.pick(prefixes),
            false => size,
        }
    }
}
