//! The tree itself: its storage, reserved once, and its rebuild.

use alloc::vec::Vec;

use super::boxes::{self, TreeBox, NONE};
use super::lists::{self, Pair, Rows};
use crate::buffer::{self, Footprint};
use crate::check::{finite_result, length};
use crate::Error;

/// The smallest opening criterion the reserved lists are sized for: the
/// smallest the hierarchies use (the Stokes side's below `1e-8`; the
/// screened side and the Stokes side above take 0.6). The lists' lengths
/// grow like `theta^-2` (the far and near boxes of a box of radius `R` lie
/// within `2 R / theta` of it); [`FAR_PER_BOX`] and [`NEAR_PER_DISK`] are
/// sized at this `theta`, and a larger `theta` needs fewer (module
/// [`super`], list lengths).
pub const THETA_RESERVED: f64 = 0.5;
/// Far pairs reserved per box, beyond the all-pairs bound of small trees
/// (see [`Tree::footprint`]): 1.4 times the most measured at
/// [`THETA_RESERVED`], 44.9 a box, on the hexagonal packing at contact
/// with leaves of one disk (`tests/tree.rs`, adversarial configurations:
/// leaves of 1 to 32 disks; 23 to 31 with leaves of 4 and 8, 21 to 34 at
/// `theta = 0.6`). Not proven (module [`super`]).
pub const FAR_PER_BOX: usize = 64;
/// Near pairs reserved per disk, beyond the all-pairs bound of small trees
/// (see [`Tree::footprint`]): the proven bound for leaves of one disk and
/// equal radii at [`THETA_RESERVED`] (module [`super`]: 25), 1.9 times the
/// most measured on the adversarial configurations (13.3 a disk).
pub const NEAR_PER_DISK: usize = 25;

/// An adaptive quadtree over up to `nb` disks, with its far and near lists
/// (module [`super`]).
#[derive(Debug)]
pub struct Tree {
    capacity: usize,
    leaf: usize,
    boxes: Vec<TreeBox>,
    order: Vec<u32>,
    scratch: Vec<u32>,
    leaves: Vec<u32>,
    leaf_of: Vec<u32>,
    far: Rows,
    near: Rows,
    stack: Vec<[u32; 2]>,
}

impl Clone for Tree {
    /// The same tree with the same reserved room
    /// ([`crate::buffer::clone_with_room`]): a clone builds without
    /// allocating, as the original does.
    fn clone(&self) -> Self {
        use crate::buffer::clone_with_room as room;
        Tree {
            capacity: self.capacity,
            leaf: self.leaf,
            boxes: room(&self.boxes),
            order: room(&self.order),
            scratch: room(&self.scratch),
            leaves: room(&self.leaves),
            leaf_of: room(&self.leaf_of),
            far: self.far.clone(),
            near: self.near.clone(),
            stack: room(&self.stack),
        }
    }
}

/// The sizes of a tree's buffers: boxes, disks, far pairs, near pairs, stack.
struct Sizes {
    boxes: usize,
    disks: usize,
    far: usize,
    near: usize,
    stack: usize,
}

impl Sizes {
    /// For `nb >= 1` disks: at most `2 nb - 1` boxes (every box that is not
    /// a leaf has two children or more) and `nb` leaves, no deeper than
    /// `nb - 1`; far pairs at most `B^2` for `B` boxes and near pairs at most
    /// `nb^2` (all pairs), of which `FAR_PER_BOX B` and `NEAR_PER_DISK nb`
    /// are reserved when fewer (measured bounds at `theta >=
    /// THETA_RESERVED`). `None` on overflow.
    fn of(nb: usize) -> Option<Sizes> {
        let boxes = nb.checked_mul(2)?.checked_sub(1)?;
        let pairs = |n: usize, per: usize| Some(n.saturating_mul(n).min(n.checked_mul(per)?));
        Some(Sizes {
            boxes,
            disks: nb,
            far: pairs(boxes, FAR_PER_BOX)?,
            near: pairs(nb, NEAR_PER_DISK)?,
            stack: (nb - 1).checked_mul(6)?.checked_add(1)?,
        })
    }
}

impl Tree {
    /// Storage for up to `nb` disks, every buffer reserved here, fallibly
    /// ([`crate::buffer`]); `leaf` = max disks per leaf. `nb` and `leaf`
    /// must be at least 1, and `nb` below `2^31` (box indices are `u32`).
    pub fn new(nb: usize, leaf: usize) -> Result<Tree, Error> {
        if nb == 0 {
            return Err(Error::NoParticles);
        }
        if leaf == 0 {
            return Err(Error::InvalidParameter {
                what: "leaf: a tree's leaves must hold at least one disk",
            });
        }
        if nb >= 1 << 31 {
            return Err(Error::InvalidParameter {
                what: "nb: a tree holds fewer than 2^31 disks",
            });
        }
        let s = Sizes::of(nb).ok_or(Error::OutOfMemory { bytes: None })?;
        Ok(Tree {
            capacity: nb,
            leaf,
            boxes: buffer::with_room(Some(s.boxes))?,
            order: buffer::with_room(Some(s.disks))?,
            scratch: buffer::with_room(Some(s.disks))?,
            leaves: buffer::with_room(Some(s.disks))?,
            leaf_of: buffer::with_room(Some(s.disks))?,
            far: Rows {
                start: buffer::with_room(Some(s.boxes + 1))?,
                entries: buffer::with_room(Some(s.far))?,
            },
            near: Rows {
                start: buffer::with_room(Some(s.boxes + 1))?,
                entries: buffer::with_room(Some(s.near))?,
            },
            stack: buffer::with_room(Some(s.stack))?,
        })
    }

    /// What [`Tree::new`] reserves, in closed form (`None`: the size
    /// overflows, or `nb`/`leaf` would be refused). With `B = 2 nb - 1`:
    /// `B` boxes of 64 bytes; four `u32` arrays of `nb` (order, partition
    /// room, leaves, leaf of each disk); two row starts of `B + 1` `u32`;
    /// `min(B^2, 64 B)` far and `min(nb^2, 25 nb)` near `u32` entries; a
    /// traversal stack of `6 (nb - 1) + 1` pairs of `u32`. For large `nb`
    /// `128 + 16 + 16 + 512 + 100 + 48 = 820` bytes per disk.
    pub fn footprint(nb: usize, leaf: usize) -> Option<Footprint> {
        if nb == 0 || leaf == 0 || nb >= 1 << 31 {
            return None;
        }
        let s = Sizes::of(nb)?;
        Footprint::total([
            Footprint::of::<TreeBox>(s.boxes),
            Footprint::of::<u32>(s.disks),
            Footprint::of::<u32>(s.disks),
            Footprint::of::<u32>(s.disks),
            Footprint::of::<u32>(s.disks),
            Footprint::of::<u32>(s.boxes + 1),
            Footprint::of::<u32>(s.far),
            Footprint::of::<u32>(s.boxes + 1),
            Footprint::of::<u32>(s.near),
            Footprint::of::<[u32; 2]>(s.stack),
        ])
    }

    /// Rebuilds for the disks (centres `x, y`, radii `radius`) with opening
    /// criterion `theta` in `(0, 1)`: boxes `s` and `t` are well separated
    /// when `s.radius + t.radius <= theta |s.center - t.center|`. Allocates
    /// nothing. Deterministic: the same input gives the same boxes, order
    /// and lists. Errors (the tree is then left empty, [`Tree::is_built`]
    /// false): lengths that differ, no disks, a non-finite coordinate or
    /// radius, a radius not positive, `theta` outside `(0, 1)`, more disks
    /// than reserved or lists longer than reserved ([`Error::TreeStorage`]).
    pub fn build(&mut self, x: &[f64], y: &[f64], radius: &[f64], theta: f64) -> Result<(), Error> {
        self.clear();
        let n = x.len();
        if n == 0 {
            return Err(Error::NoParticles);
        }
        length(n, y.len())?;
        length(n, radius.len())?;
        finite_result("x", x)?;
        finite_result("y", y)?;
        finite_result("radius", radius)?;
        if let Some(index) = radius.iter().position(|&r| r <= 0.0) {
            return Err(Error::NonPositive {
                what: "radius",
                index,
            });
        }
        if !(theta > 0.0 && theta < 1.0) {
            return Err(Error::InvalidParameter {
                what: "theta: the opening criterion must lie in (0, 1)",
            });
        }
        if n > self.capacity {
            return Err(Error::TreeStorage {
                what: "disks",
                needed: n,
                reserved: self.capacity,
            });
        }
        boxes::split(
            &mut self.boxes,
            &mut self.order,
            &mut self.scratch,
            (x, y, radius),
            self.leaf,
        );
        self.leaf_of.resize(n, NONE);
        for (b, bx) in self.boxes.iter().enumerate().filter(|(_, b)| b.is_leaf()) {
            self.leaves.push(b as u32);
            for &j in &self.order[bx.first as usize..(bx.first + bx.count) as usize] {
                self.leaf_of[j as usize] = b as u32;
            }
        }
        match self.lists(theta) {
            Ok(()) => Ok(()),
            Err(e) => {
                self.clear();
                Err(e)
            }
        }
    }

    /// The far and near lists of the built boxes: counted in a first
    /// traversal, checked against the reserved room, filled in a second.
    fn lists(&mut self, theta: f64) -> Result<(), Error> {
        let nboxes = self.boxes.len();
        let (far, near) = (&mut self.far, &mut self.near);
        far.begin(nboxes);
        near.begin(nboxes);
        lists::traverse(
            &self.boxes,
            &mut self.stack,
            theta,
            |kind, t, _| match kind {
                Pair::Far => far.count(t),
                Pair::Near => near.count(t),
            },
        );
        for (what, rows) in [("far pairs", &mut *far), ("near pairs", &mut *near)] {
            let total = rows.total();
            if total > rows.entries.capacity() {
                return Err(Error::TreeStorage {
                    what,
                    needed: total,
                    reserved: rows.entries.capacity(),
                });
            }
            rows.open(total);
        }
        lists::traverse(
            &self.boxes,
            &mut self.stack,
            theta,
            |kind, t, s| match kind {
                Pair::Far => far.push(t, s),
                Pair::Near => near.push(t, s),
            },
        );
        far.close();
        near.close();
        Ok(())
    }

    /// Empties the tree (not built).
    fn clear(&mut self) {
        self.boxes.clear();
        self.order.clear();
        self.leaves.clear();
        self.leaf_of.clear();
        self.far.clear();
        self.near.clear();
    }

    /// True after a successful [`Tree::build`], false before and after a
    /// failed one (every list is then empty).
    pub fn is_built(&self) -> bool {
        !self.boxes.is_empty()
    }

    /// The disks the tree has room for.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// The boxes: box 0 the root; every parent before its children (forward
    /// = top-down, reverse = bottom-up).
    pub fn boxes(&self) -> &[TreeBox] {
        &self.boxes
    }

    /// Disk indices, grouped box by box.
    pub fn order(&self) -> &[u32] {
        &self.order
    }

    /// The leaf boxes, in increasing index.
    pub fn leaves(&self) -> &[u32] {
        &self.leaves
    }

    /// The leaf holding `disk`.
    pub fn leaf_of(&self, disk: usize) -> u32 {
        self.leaf_of[disk]
    }

    /// Far (multipole-to-local) list of box `t`: boxes `s` well separated
    /// from `t` whose pair was reached from a pair of `s` or `t`'s parent
    /// that is not (dual-tree traversal; `s` and `t` may be at different
    /// levels). A source's multipole expansion about `s.center` (valid
    /// outside `s.radius`) is translated into a local expansion about
    /// `t.center` (valid inside `t.radius`), then passed down to `t`'s
    /// children.
    pub fn far(&self, t: usize) -> &[u32] {
        self.far.row(t)
    }

    /// Near list of leaf `t` (empty for other boxes): the leaves (`t` itself
    /// included) whose disks act on `t`'s disks directly.
    pub fn near(&self, t: usize) -> &[u32] {
        self.near.row(t)
    }
}
