//! The step's warm start ([`crate::Options::warm_start`]): each step's
//! screened-Laplace and mobility solves start from the previous step's
//! solutions ([`crate::numerics::solve::guess`]). The solutions of the
//! evaluation a step advances from become the next step's guesses when it
//! advances ([`Simulation::commit_solver_guess`]): evaluations at one state
//! (`dynamics`, `diagnostics`, a recomputation after
//! `set_external_forces`, a step that failed) all start from the same
//! guesses and change none, so observing a run leaves it as it was.
//!
//! The kept solutions are what a run needs beside its [`crate::State`] to
//! continue bit for bit: [`Simulation::solver_guess`] reads them,
//! [`Simulation::set_solver_guess`] puts them back (after
//! [`Simulation::set_state`], which drops them: they belong to the state
//! they were solved at). Without them a restored run starts cold and agrees
//! with the uninterrupted one to the solves' tolerance.

use crate::numerics::solve::{Guess, Start};
use crate::simulation::Simulation;
use crate::Error;

/// The solutions a step's solves start from, borrowed: the screened-Laplace
/// unknown `y` (`N` node values a particle, particle after particle) and the
/// Stokes traces (`2 N` values a particle: the real parts at the nodes, then
/// the imaginary ones). `None`: none kept (before the first step, after
/// [`Simulation::set_state`], without warm start, or without that solve:
/// hydrophobic attraction or hydrodynamics off).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SolverGuess<'a> {
    pub hydrophobic: Option<&'a [f64]>,
    pub mobility: Option<&'a [f64]>,
}

impl Simulation {
    /// Where the step's solves start: their previous solutions with
    /// [`crate::Options::warm_start`], else their right-hand sides.
    pub(crate) fn step_start(&self) -> Start {
        match self.options.warm_start {
            true => Start::Previous,
            false => Start::RightHandSide,
        }
    }

    /// The solutions kept for the next step's solves ([`SolverGuess`]).
    pub fn solver_guess(&self) -> SolverGuess<'_> {
        SolverGuess {
            hydrophobic: self.yukawa.as_ref().and_then(|s| s.guess().get()),
            mobility: self.mobility.as_ref().and_then(|m| m.guess().get()),
        }
    }

    /// Replaces the kept solutions (e.g. from a checkpoint, after
    /// [`Simulation::set_state`]); `None` drops one. Errors, nothing changed:
    /// `LengthMismatch` (`N Nb` and `2 N Nb` values), `NonFinite`,
    /// `InvalidParameter` for a guess of a solve the simulation does not
    /// make, or any guess without [`crate::Options::warm_start`].
    pub fn set_solver_guess(&mut self, guess: SolverGuess) -> Result<(), Error> {
        let absent = |what: &'static str| Error::InvalidParameter { what };
        let given = guess.hydrophobic.is_some() || guess.mobility.is_some();
        if given && !self.options.warm_start {
            return Err(absent(
                "solver guess: the simulation does not start its solves from guesses (warm_start off)",
            ));
        }
        let parts = [
            (guess.hydrophobic, "hydrophobic guess", "hydrophobic guess: the simulation makes no screened-Laplace solve (hydrophobic attraction off)"),
            (guess.mobility, "mobility guess", "mobility guess: the simulation makes no mobility solve (hydrodynamics off)"),
        ];
        // Every part checked before any is set: on error nothing changes.
        for (kept, (values, what, missing)) in self.guesses_mut().into_iter().zip(parts) {
            match (kept, values) {
                (Some(g), Some(v)) => g.check(what, v)?,
                (None, Some(_)) => return Err(absent(missing)),
                (_, None) => {}
            }
        }
        for (kept, (values, what, _)) in self.guesses_mut().into_iter().zip(parts) {
            if let Some(g) = kept {
                g.set(what, values)?;
            }
        }
        Ok(())
    }

    /// Makes the solutions of the evaluation the step advanced from the
    /// next step's guesses ([`crate::numerics::solve::Guess::commit`]).
    pub(crate) fn commit_solver_guess(&mut self) {
        self.guesses_mut()
            .into_iter()
            .flatten()
            .for_each(Guess::commit);
    }

    /// Drops the kept solutions (the state they were solved at is gone).
    pub(crate) fn drop_solver_guess(&mut self) {
        self.guesses_mut()
            .into_iter()
            .flatten()
            .for_each(Guess::clear);
    }

    /// The guesses of the screened-Laplace and the mobility solve, where the
    /// simulation makes them.
    fn guesses_mut(&mut self) -> [Option<&mut Guess>; 2] {
        [
            self.yukawa.as_mut().map(|s| s.guess_mut()),
            self.mobility.as_mut().map(|m| m.guess_mut()),
        ]
    }
}
