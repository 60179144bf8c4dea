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
//!
//! # List lengths
//!
//! The far and near lists are stored in room reserved for `theta >=`
//! [`workspace::THETA_RESERVED`] (`1/2`): [`workspace::FAR_PER_BOX`] far
//! entries a box and [`workspace::NEAR_PER_DISK`] near entries a disk in
//! all (not per row), or all pairs when fewer; a configuration that needs
//! more is refused with [`crate::Error::TreeStorage`], the tree left unbuilt.
//!
//! *Proven, leaves of one disk.* Such a leaf shrinks onto its disk (centre
//! `a_i` up to the rounding of the shrunk square, `R = r_i`). Two of them
//! are near only when not well separated, `|a_i - a_j| < (r_i + r_j) /
//! theta`; the disks do not overlap, so every near disk `j` lies whole in the
//! circle of radius `rho = (r_i + r_max) / theta + r_max` about `a_i`, and,
//! each of area at least `pi r_min^2`, there are at most `rho^2 / r_min^2`
//! of them (`i` included, as a leaf is in its own near list). For equal
//! radii `(2/theta + 1)^2`: 25 at `theta = 1/2`, 49 at `1/3`. Hence
//! `NEAR_PER_DISK = 25`. With radii `kappa` times apart the bound grows like
//! `kappa^2 (1 + 1/theta)^2`.
//!
//! *Not bounded per row, larger leaves.* A leaf of a few disks can be as
//! wide as its square: two disks at opposite corners of one quadrant of a
//! box, beside a dense cluster in the next quadrant, form a leaf of radius
//! `~ 0.7 L` (`L` the quadrant's side) to which every leaf of the cluster
//! within `0.7 L / theta` is near, however many. No constant bounds a row;
//! such a leaf adds `O(cluster)` entries in all, so the totals stay linear in
//! the measured cases, but no proof of a linear total with a useful
//! constant (a packing argument over boxes of comparable size needs boxes
//! whose radius is comparable to their square, which shrinking onto
//! clusters breaks) is given here. The far room is a measured bound: 1.4
//! times the most seen, and the near room at leaves of 4 and 8 is 1.9
//! times the most seen (`tests/tree.rs`, adversarial configurations: the
//! hexagonal packing at contact, the packing with far outliers of radii
//! 0.1 to 10 times, a chain at contact, radii 100 times apart, the spread
//! leaf above; at `theta = 1/2`, at most 44.9 far entries a box and 13.3
//! near a disk).

pub mod boxes;
pub mod lists;
pub mod workspace;

pub use boxes::{TreeBox, NONE};
pub use workspace::Tree;
