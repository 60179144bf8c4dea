//! How the disks' interactions are summed in the two solves: every pair
//! directly (the reference), or through the adaptive quadtree
//! ([`crate::numerics::tree`]: nearby disks exactly, far boxes through
//! multipole and local expansions to the GMRES tolerance), or the one
//! expected to be faster for the size.

/// The particle count from which [`Interactions::Auto`] takes the tree at
/// a GMRES tolerance of [`TREE_CROSSOVER_TOL`] or looser (the accuracy
/// knob at 1e-2 and looser: its GMRES tolerance is 1e-4 times its own),
/// measured (`bench_step --interactions direct|tree`, random boxes at the
/// default area fraction, one thread, median of 3 steps, idle machine): at `N = 16` with the knob at 1e-2 (GMRES 1e-6) the
/// direct path takes 33.5, 102 and 229 ms a step at 60, 100 and 150
/// particles, the tree 41.9, 89.6 and 161 ms (at 200: 424 against 266 ms).
/// The direct path also takes `8 (N Nb)^2` bytes for its matrix (20.5 MB at
/// 100 particles), the tree about 50 KB a particle.
pub const TREE_CROSSOVER: usize = 100;

/// The particle count from which [`Interactions::Auto`] takes the tree at
/// GMRES tolerances tighter than [`TREE_CROSSOVER_TOL`], where the far
/// field's orders are higher: at the default 1e-13 (`N = 16`) the direct
/// path takes 188, 707 and 2 834 ms a step at 100, 200 and 400 particles,
/// the tree 495, 911 and 2 735 ms (same benchmark). (At the knob's 1e-6,
/// GMRES 1e-10 with `N = 34`, the tree was faster from 60 particles on,
/// 141 against 179 ms: the larger `N` favours it; this size-and-tolerance
/// switch does not use that.)
pub const TREE_CROSSOVER_TIGHT: usize = 400;

/// The GMRES tolerance from which (inclusive, and looser) [`TREE_CROSSOVER`]
/// applies; [`TREE_CROSSOVER_TIGHT`] below.
pub const TREE_CROSSOVER_TOL: f64 = 1e-6;

/// The interaction path of both solves (`Options::interactions`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Interactions {
    /// Every pair directly: the dense interaction matrix of the screened
    /// Laplace solve and the Stokes fields of every disk at every other
    /// disk's nodes (the reference; `O(Nb^2)`).
    Direct,
    /// Through the quadtree (`ScreenedLaplace::new_tree`,
    /// `MobilityWorkspace::new_tree`), the far field to the GMRES tolerance:
    /// `O(Nb)` memory and time per operator application.
    Tree,
    /// The tree from [`TREE_CROSSOVER`] particles on at GMRES tolerances
    /// of [`TREE_CROSSOVER_TOL`] and looser, from [`TREE_CROSSOVER_TIGHT`]
    /// at tighter ones; direct below (the default).
    #[default]
    Auto,
}

impl Interactions {
    /// True when `nb` particles go through the tree with the solves at GMRES
    /// tolerance `gmres_tol`.
    pub fn uses_tree(self, nb: usize, gmres_tol: f64) -> bool {
        match self {
            Interactions::Direct => false,
            Interactions::Tree => true,
            Interactions::Auto => nb >= crossover(gmres_tol),
        }
    }

    /// The name of the path, as scene files and the C ABI spell it.
    pub fn name(self) -> &'static str {
        match self {
            Interactions::Direct => "direct",
            Interactions::Tree => "tree",
            Interactions::Auto => "auto",
        }
    }
}

/// The particle count from which [`Interactions::Auto`] takes the tree at
/// GMRES tolerance `gmres_tol`.
pub fn crossover(gmres_tol: f64) -> usize {
    match gmres_tol >= TREE_CROSSOVER_TOL {
        true => TREE_CROSSOVER,
        false => TREE_CROSSOVER_TIGHT,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_takes_the_tree_from_the_crossover() {
        let (loose, tight) = (TREE_CROSSOVER_TOL, TREE_CROSSOVER_TOL / 2.0);
        assert!(!Interactions::Auto.uses_tree(TREE_CROSSOVER - 1, loose));
        assert!(Interactions::Auto.uses_tree(TREE_CROSSOVER, loose));
        assert!(!Interactions::Auto.uses_tree(TREE_CROSSOVER_TIGHT - 1, tight));
        assert!(Interactions::Auto.uses_tree(TREE_CROSSOVER_TIGHT, tight));
        assert!(Interactions::Tree.uses_tree(1, tight));
        assert!(!Interactions::Direct.uses_tree(1 << 20, loose));
        assert_eq!(Interactions::default(), Interactions::Auto);
        assert_eq!(Interactions::Tree.name(), "tree");
    }
}
