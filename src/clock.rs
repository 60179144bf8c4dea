//! Wall-clock time for the per-stage timings of a step report. The kernel has
//! no clock of its own in `no_std`; a caller passes one, or the `std` feature
//! provides [`StdClock`].

/// A monotonic clock in seconds from an arbitrary origin.
pub trait Clock {
    fn seconds(&self) -> f64;
}

/// `std::time::Instant` as a [`Clock`].
#[cfg(feature = "std")]
#[derive(Debug, Clone, Copy)]
pub struct StdClock(std::time::Instant);

#[cfg(feature = "std")]
impl Default for StdClock {
    fn default() -> Self {
        StdClock(std::time::Instant::now())
    }
}

#[cfg(feature = "std")]
impl Clock for StdClock {
    fn seconds(&self) -> f64 {
        self.0.elapsed().as_secs_f64()
    }
}
