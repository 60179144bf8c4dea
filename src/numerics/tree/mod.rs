//! The adaptive quadtree of the hierarchical (fast multipole) interactions.
//!
//! The disks (centres `a_j`, radii `r_j`) are sorted into square boxes: the
//! root is the bounding square of the centres, and a box holding more than
//! `leaf` disks is split into its four quadrants (`x >= x_c`, `y >= y_c`),
//! the empty ones dropped. A box whose disks all fall in one quadrant is
//! first shrunk to that quadrant (repeatedly), so every box that is not a
//! leaf has at least two children: with `Nb` disks there are at most `Nb`
//! leaves and `2 Nb - 1` boxes, whatever the configuration (dense clusters in
//! empty space cost no empty boxes), and every box hugs its disks (a leaf of
//! one disk shrinks onto it). Each box `b` carries the
//! circle about its centre `c_b` that contains every disk of it,
//!
//! ```text
//! R_b = max_{j in b} |a_j - c_b| + r_j,
//! ```
//!
//! and two boxes `s` (source) and `t` (target) are *well separated* when
//!
//! ```text
//! R_s + R_t <= theta |c_s - c_t|,     0 < theta < 1.
//! ```
//!
//! Then a multipole expansion about `c_s` of the field of `s`'s disks,
//! convergent outside `R_s`, translates into a local expansion about `c_t`
//! convergent inside `R_t`, and a translated series of order `p` converges
//! like `theta^p` (Graf's addition theorem on the screened side, the
//! Laurent/Taylor shifts of the Goursat functions on the Stokes side).
//!
//! The lists come from a dual-tree traversal started at the pair (root,
//! root): a well-separated pair is a *far* pair (source `s` in `far(t)`); a
//! pair of leaves that is not is a *near* pair (`s` in `near(t)`, evaluated
//! directly); any other pair is replaced by the pairs of the larger box's
//! children with the other (the target's when the radii tie, the non-leaf's
//! when one is a leaf). Each step partitions a pair of disk sets, so every
//! ordered (source disk, target disk) pair is covered exactly once: by one
//! near pair of leaves or by one far pair of ancestors.
//!
//! Everything is reserved by [`Tree::new`] (closed form [`Tree::footprint`]);
//! [`Tree::build`] allocates nothing and is deterministic.

pub mod boxes;
pub mod lists;
pub mod workspace;

pub use boxes::{TreeBox, NONE};
pub use workspace::Tree;
