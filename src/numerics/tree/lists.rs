//! The far and near lists: a dual-tree traversal of (source, target) box
//! pairs (module [`super`]), stored box by box in compressed rows (CSR).

use alloc::vec::Vec;

use super::boxes::TreeBox;

/// Which list a resolved pair goes to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Pair {
    /// Well separated: through a multipole-to-local translation.
    Far,
    /// Two leaves that are not: evaluated directly.
    Near,
}

/// `R_s + R_t <= theta |c_s - c_t|`: the opening criterion.
pub fn well_separated(s: &TreeBox, t: &TreeBox, theta: f64) -> bool {
    let d = libm::hypot(s.center[0] - t.center[0], s.center[1] - t.center[1]);
    s.radius + t.radius <= theta * d
}

/// Calls `visit(kind, t, s)` for every resolved pair of the traversal from
/// (root, root), depth first in a fixed order. `stack` needs room for
/// `1 + 6 D` pairs, `D` the deepest level: each expansion replaces a pair by
/// at most four, and the pairs' depth (the sum of their boxes' levels) grows
/// by one each time, up to `2 D`.
pub(crate) fn traverse(
    boxes: &[TreeBox],
    stack: &mut Vec<[u32; 2]>,
    theta: f64,
    mut visit: impl FnMut(Pair, usize, usize),
) {
    stack.clear();
    stack.push([0, 0]);
    while let Some([s, t]) = stack.pop() {
        let (sb, tb) = (&boxes[s as usize], &boxes[t as usize]);
        if well_separated(sb, tb, theta) {
            visit(Pair::Far, t as usize, s as usize);
        } else if sb.is_leaf() && tb.is_leaf() {
            visit(Pair::Near, t as usize, s as usize);
        } else if !sb.is_leaf() && (tb.is_leaf() || sb.radius > tb.radius) {
            stack.extend(sb.kids().rev().map(|c| [c, t]));
        } else {
            stack.extend(tb.kids().rev().map(|c| [s, c]));
        }
    }
}

/// One list in compressed rows: the entries of box `t` are
/// `entries[start[t] .. start[t + 1]]`.
#[derive(Debug)]
pub(crate) struct Rows {
    pub(crate) start: Vec<u32>,
    pub(crate) entries: Vec<u32>,
}

impl Clone for Rows {
    /// The same rows with the same reserved room
    /// ([`crate::buffer::clone_with_room`]).
    fn clone(&self) -> Self {
        Rows {
            start: crate::buffer::clone_with_room(&self.start),
            entries: crate::buffer::clone_with_room(&self.entries),
        }
    }
}

impl Rows {
    /// Row `t`.
    pub(crate) fn row(&self, t: usize) -> &[u32] {
        &self.entries[self.start[t] as usize..self.start[t + 1] as usize]
    }

    /// Empties the rows.
    pub(crate) fn clear(&mut self) {
        self.start.clear();
        self.entries.clear();
    }

    /// Zero counts for `boxes` rows (counted into `start[t + 1]`).
    pub(crate) fn begin(&mut self, boxes: usize) {
        self.clear();
        self.start.resize(boxes + 1, 0);
    }

    /// Counts one entry of row `t`.
    pub(crate) fn count(&mut self, t: usize) {
        self.start[t + 1] += 1;
    }

    /// Turns the counts into row starts; returns the number of entries.
    pub(crate) fn total(&mut self) -> usize {
        for t in 1..self.start.len() {
            self.start[t] += self.start[t - 1];
        }
        self.start.last().map_or(0, |&n| n as usize)
    }

    /// Room for the entries (`total` of them, within the reserved capacity):
    /// the row starts serve as cursors while they are filled.
    pub(crate) fn open(&mut self, total: usize) {
        self.entries.resize(total, 0);
    }

    /// Appends `s` to row `t` (between [`Rows::open`] and [`Rows::close`]).
    pub(crate) fn push(&mut self, t: usize, s: usize) {
        let at = self.start[t] as usize;
        self.entries[at] = s as u32;
        self.start[t] += 1;
    }

    /// After the fill each cursor is its row's end: shifts them back into
    /// the starts.
    pub(crate) fn close(&mut self) {
        for t in (1..self.start.len()).rev() {
            self.start[t] = self.start[t - 1];
        }
        if let Some(s) = self.start.first_mut() {
            *s = 0;
        }
    }
}
