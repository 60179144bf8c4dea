//! The initial guess of a sequence of GMRES solves: the right-hand side,
//! or the previous solve's solution (a warm start).
//!
//! GMRES stops at the same relative residual `||b - A x|| <= tol ||b||`
//! whatever `x0` ([`super::gmres()`]), so a warm start changes a solution
//! only within the solve's tolerance, and saves the iterations that bring
//! the residual from `||b - A x_prev||` down: when `A` and `b` change little
//! from one solve to the next (a time step), that is most of them.
//!
//! A [`Guess`] holds the last solution of the solves that asked for it
//! ([`Start::Previous`]) in a buffer allocated once; a solve from
//! [`Start::RightHandSide`] neither reads nor writes it, so that other
//! solves with the same workspace (another right-hand side) do not change
//! the sequence's results.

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

/// The kept solution (module doc).
#[derive(Debug, Clone)]
pub struct Guess {
    values: Vec<f64>,
    held: bool,
}

impl Guess {
    /// Room for a solution of `len` values (`None`: the size overflowed,
    /// `OutOfMemory`), none held.
    pub fn new(len: Option<usize>) -> Result<Guess, Error> {
        Ok(Guess {
            values: zeros(len)?,
            held: false,
        })
    }

    /// The memory of [`Guess::new`] (closed form).
    pub fn footprint(len: usize) -> Option<Footprint> {
        Footprint::of::<f64>(len)
    }

    /// Sets `x` to the initial guess of a solve from `start` with
    /// right-hand side `b` (same length as the guess).
    pub fn start(&self, start: Start, b: &[f64], x: &mut [f64]) {
        match (start, self.held) {
            (Start::Previous, true) => x.copy_from_slice(&self.values),
            _ => x.copy_from_slice(b),
        }
    }

    /// Keeps the converged solution `x` of a solve from `start`.
    pub fn keep(&mut self, start: Start, x: &[f64]) {
        if start == Start::Previous {
            self.values.copy_from_slice(x);
            self.held = true;
        }
    }

    /// The kept solution, if any.
    pub fn get(&self) -> Option<&[f64]> {
        self.held.then_some(&self.values[..])
    }

    /// Replaces the kept solution by `values` (`None`: none held). Errors:
    /// `LengthMismatch`, `NonFinite` (naming `what`), the guess unchanged.
    pub fn set(&mut self, what: &'static str, values: Option<&[f64]>) -> Result<(), Error> {
        match values {
            None => self.clear(),
            Some(v) => {
                finite_of_length(what, v, self.values.len())?;
                self.values.copy_from_slice(v);
                self.held = true;
            }
        }
        Ok(())
    }

    /// Holds no solution any more.
    pub fn clear(&mut self) {
        self.held = false;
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
        assert_eq!(g.get(), None);
        g.keep(Start::Previous, &[3.0, 4.0]);
        g.start(Start::Previous, &b, &mut x);
        assert_eq!(x, [3.0, 4.0]);
        g.start(Start::RightHandSide, &b, &mut x);
        assert_eq!(x, b);
        assert_eq!(g.get(), Some(&[3.0, 4.0][..]));
    }

    #[test]
    fn a_bad_guess_is_refused_and_the_kept_one_stays() {
        let mut g = Guess::new(Some(2)).unwrap();
        g.keep(Start::Previous, &[3.0, 4.0]);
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
