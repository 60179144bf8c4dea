//! The initial guess of a sequence of GMRES solves: the right-hand side,
//! or the previous solve's solution (a warm start).
//!
//! GMRES stops at the same relative residual `||b - A x|| <= tol ||b||`
//! whatever `x0` ([`super::gmres()`]), so a warm start changes a solution
//! only within the solve's tolerance, and saves the iterations that bring
//! the residual from `||b - A x_prev||` down: when `A` and `b` change little
//! from one solve to the next (a time step), that is most of them.
//!
//! A [`Guess`] holds, in buffers allocated once, the solution the next
//! solve from [`Start::Previous`] starts from (the *kept* one) and the last
//! such solve's own solution (*pending*), which [`Guess::commit`] makes the
//! kept one: a time step commits when it advances, so that solves repeated
//! at one state (an observation before the step, a recomputation after
//! the cached results were dropped, a step that failed) all start from the
//! same guess, and a run's results do not depend on how often it was
//! observed. A solve from [`Start::RightHandSide`] neither reads nor writes
//! either, so that other solves with the same workspace (another right-hand
//! side) do not change the sequence's results.

use alloc::vec::Vec;

use crate::buffer::{zeros, Footprint};
use crate::check::finite_of_length;
use crate::Error;

/// Where a solve starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// `x0 = b`, the guess untouched.
    RightHandSide,
    /// `x0` = the solution kept from the last solve that started so (`b`
    /// when there is none); the converged solution is kept for the next.
    Previous,
}

/// The kept and the pending solution (module doc).
#[derive(Debug, Clone)]
pub struct Guess {
    values: Vec<f64>,
    held: bool,
    pending: Vec<f64>,
    pending_held: bool,
}

impl Guess {
    /// Room for two solutions of `len` values (`None`: the size overflowed,
    /// `OutOfMemory`), none held.
    pub fn new(len: Option<usize>) -> Result<Guess, Error> {
        Ok(Guess {
            values: zeros(len)?,
            held: false,
            pending: zeros(len)?,
            pending_held: false,
        })
    }

    /// The memory of [`Guess::new`] (closed form).
    pub fn footprint(len: usize) -> Option<Footprint> {
        Footprint::total([Footprint::of::<f64>(len), Footprint::of::<f64>(len)])
    }

    /// Sets `x` to the initial guess of a solve from `start` with
    /// right-hand side `b` (same length as the guess): the kept solution,
    /// or `b`.
    pub fn start(&self, start: Start, b: &[f64], x: &mut [f64]) {
        match (start, self.held) {
            (Start::Previous, true) => x.copy_from_slice(&self.values),
            _ => x.copy_from_slice(b),
        }
    }

    /// Holds the converged solution `x` of a solve from `start` as the
    /// pending one.
    pub fn keep(&mut self, start: Start, x: &[f64]) {
        if start == Start::Previous {
            self.pending.copy_from_slice(x);
            self.pending_held = true;
        }
    }

    /// Makes the pending solution, if any, the kept one (module doc).
    pub fn commit(&mut self) {
        if self.pending_held {
            core::mem::swap(&mut self.values, &mut self.pending);
            (self.held, self.pending_held) = (true, false);
        }
    }

    /// The kept solution, if any.
    pub fn get(&self) -> Option<&[f64]> {
        self.held.then_some(&self.values[..])
    }

    /// Replaces the kept solution by `values` (`None`: none held) and drops
    /// the pending one. Errors: `LengthMismatch`, `NonFinite` (naming
    /// `what`), the guess unchanged.
    pub fn set(&mut self, what: &'static str, values: Option<&[f64]>) -> Result<(), Error> {
        match values {
            None => self.clear(),
            Some(v) => {
                self.check(what, v)?;
                self.values.copy_from_slice(v);
                (self.held, self.pending_held) = (true, false);
            }
        }
        Ok(())
    }

    /// Whether `values` could be the kept solution: its length, every value
    /// finite. Errors: `LengthMismatch`, `NonFinite` (naming `what`).
    pub fn check(&self, what: &'static str, values: &[f64]) -> Result<(), Error> {
        finite_of_length(what, values, self.values.len())
    }

    /// Holds no solution, kept or pending, any more.
    pub fn clear(&mut self) {
        (self.held, self.pending_held) = (false, false);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_solve_from_the_previous_solution_reads_or_keeps_it() {
        let mut g = Guess::new(Some(2)).unwrap();
        let (b, mut x) = ([1.0, 2.0], [0.0; 2]);
        g.start(Start::Previous, &b, &mut x);
        assert_eq!(x, b, "nothing held yet: the right-hand side");
        g.keep(Start::RightHandSide, &[5.0, 6.0]);
        g.commit();
        assert_eq!(g.get(), None);
        g.keep(Start::Previous, &[3.0, 4.0]);
        g.start(Start::Previous, &b, &mut x);
        assert_eq!(x, b, "pending until committed");
        g.commit();
        g.start(Start::Previous, &b, &mut x);
        assert_eq!(x, [3.0, 4.0]);
        g.start(Start::RightHandSide, &b, &mut x);
        assert_eq!(x, b);
        // a repeated solve replaces the pending one; committing twice keeps it
        g.keep(Start::Previous, &[7.0, 8.0]);
        g.keep(Start::Previous, &[9.0, 1.0]);
        g.commit();
        g.commit();
        assert_eq!(g.get(), Some(&[9.0, 1.0][..]));
    }

    #[test]
    fn a_bad_guess_is_refused_and_the_kept_one_stays() {
        let mut g = Guess::new(Some(2)).unwrap();
        g.keep(Start::Previous, &[3.0, 4.0]);
        g.commit();
        assert!(matches!(
            g.set("guess", Some(&[1.0])),
            Err(Error::LengthMismatch { .. })
        ));
        assert!(matches!(
            g.set("guess", Some(&[1.0, f64::NAN])),
            Err(Error::NonFinite { .. })
        ));
        assert_eq!(g.get(), Some(&[3.0, 4.0][..]));
        g.set("guess", None).unwrap();
        assert_eq!(g.get(), None);
    }
}
