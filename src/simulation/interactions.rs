//! How the disks' interactions are summed in the two solves: every pair
//! directly (the reference), or through the adaptive quadtree
//! ([`crate::numerics::tree`]: nearby disks exactly, far boxes through
//! multipole and local expansions to the GMRES tolerance), or the one
//! expected to be faster for the size.

/// The particle count from which [`Interactions::Auto`] takes the tree,
/// measured (`bench_step --interactions direct|tree`, random boxes at the
/// default area fraction, one thread, median of 3 steps, idle machine): at
/// `N = 16` with the knob at 1e-2 the direct path takes 33.5, 102 and 229
/// ms a step at 60, 100 and 150 particles, the tree 41.9, 89.6 and 161 ms
/// (at 200: 424 against 266 ms); at the knob's 1e-6 (`N = 34`) the tree is
/// already faster at 60 (141 against 179 ms). The direct path also takes
/// `8 (N Nb)^2` bytes for its matrix (20.5 MB at 100 particles), the tree about 50 KB a
/// particle.
pub const TREE_CROSSOVER: usize = 100;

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
    /// The tree from [`TREE_CROSSOVER`] particles on, direct below (the
    /// default).
    #[default]
    Auto,
}

impl Interactions {
    /// True when `nb` particles go through the tree.
    pub fn uses_tree(self, nb: usize) -> bool {
        match self {
            Interactions::Direct => false,
            Interactions::Tree => true,
            Interactions::Auto => nb >= TREE_CROSSOVER,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_takes_the_tree_from_the_crossover() {
        assert!(!Interactions::Auto.uses_tree(TREE_CROSSOVER - 1));
        assert!(Interactions::Auto.uses_tree(TREE_CROSSOVER));
        assert!(Interactions::Tree.uses_tree(1) && !Interactions::Direct.uses_tree(1 << 20));
        assert_eq!(Interactions::default(), Interactions::Auto);
        assert_eq!(Interactions::Tree.name(), "tree");
    }
}
