//! The boxes of the tree: adaptive splitting of the bounding square of the
//! centres into quadrants (module [`super`]), in place in the disk order.

use alloc::vec::Vec;

/// The index that stands for "no box" (the root's parent, absent children).
pub const NONE: u32 = u32::MAX;

/// Halvings of the root's side after which a box is not split further: a box
/// of side `2^-64` of the root's (or at the rounding `4 eps |c|` of its
/// centre) whose disks still share one quadrant holds coincident or nearly
/// coincident centres, and stays one leaf (exact, only larger than `leaf`).
const SMALLEST_HALF: f64 = 5.421010862427522e-20; // 2^-64

/// One box of the tree.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TreeBox {
    /// Centre of the square box.
    pub center: [f64; 2],
    /// Half its side.
    pub half: f64,
    /// Radius about `center` of a circle containing every disk (whole
    /// circle) of the box: `max_j |a_j - center| + r_j`.
    pub radius: f64,
    /// The parent box; [`NONE`] for the root (box 0).
    pub parent: u32,
    /// The children; [`NONE`] where absent, all [`NONE`] for a leaf.
    pub children: [u32; 4],
    /// Its disks are `order[first .. first + count]` (contiguous for every
    /// box, leaf or not).
    pub first: u32,
    /// The number of its disks.
    pub count: u32,
    /// Depth below the root (the root's is 0).
    pub level: u32,
}

impl TreeBox {
    /// True when the box has no children.
    pub fn is_leaf(&self) -> bool {
        self.children == [NONE; 4]
    }

    /// Its children, in quadrant order (absent ones skipped).
    pub fn kids(&self) -> impl DoubleEndedIterator<Item = u32> + '_ {
        self.children.iter().copied().filter(|&c| c != NONE)
    }
}

/// The disks `x, y, radius` sorted into boxes: fills `boxes` (parents before
/// children) and `order` (the disks box by box), `scratch` as room for the
/// partition. The vectors must have room for `2 n - 1` boxes and `n` disks
/// (`n >= 1`): nothing is allocated.
pub(crate) fn split(
    boxes: &mut Vec<TreeBox>,
    order: &mut Vec<u32>,
    scratch: &mut Vec<u32>,
    (x, y, radius): (&[f64], &[f64], &[f64]),
    leaf: usize,
) {
    let n = x.len();
    order.clear();
    order.extend(0..n as u32);
    scratch.clear();
    scratch.resize(n, 0);
    boxes.clear();
    let (lo_x, hi_x) = bounds(x);
    let (lo_y, hi_y) = bounds(y);
    let root_half = 0.5 * (hi_x - lo_x).max(hi_y - lo_y);
    boxes.push(TreeBox {
        center: [0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y)],
        half: root_half,
        parent: NONE,
        children: [NONE; 4],
        first: 0,
        count: n as u32,
        ..TreeBox::default()
    });
    let mut b = 0;
    while b < boxes.len() {
        let counts = shrink(&mut boxes[b], order, (x, y), root_half);
        if boxes[b].count as usize > leaf && counts.iter().filter(|&&k| k > 0).count() > 1 {
            divide(boxes, b, counts, order, scratch, (x, y));
        }
        b += 1;
    }
    for b in boxes.iter_mut() {
        b.radius = enclosing(b, order, (x, y, radius));
    }
}

/// The least and largest of `v`.
fn bounds(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &a| {
            (lo.min(a), hi.max(a))
        })
}

/// The quadrant of `p` about `c`: bit 0 for `x >= x_c`, bit 1 for `y >= y_c`.
fn quadrant(p: [f64; 2], c: [f64; 2]) -> usize {
    usize::from(p[0] >= c[0]) + 2 * usize::from(p[1] >= c[1])
}

/// The centre of quadrant `q` of the square of centre `c`, half side `half`.
fn quadrant_center(c: [f64; 2], half: f64, q: usize) -> [f64; 2] {
    let step = 0.5 * half;
    let sign = |bit: usize| if q & bit != 0 { step } else { -step };
    [c[0] + sign(1), c[1] + sign(2)]
}

/// Shrinks box `b` to its quadrant while all its disks lie in one (down to
/// [`SMALLEST_HALF`] of the root's half side, or the rounding of its
/// centre), so that its circle hugs its disks; returns how many of them lie
/// in each quadrant of the final box.
fn shrink(b: &mut TreeBox, order: &[u32], (x, y): (&[f64], &[f64]), root_half: f64) -> [usize; 4] {
    let disks = &order[b.first as usize..(b.first + b.count) as usize];
    loop {
        let mut counts = [0usize; 4];
        for &j in disks {
            counts[quadrant([x[j as usize], y[j as usize]], b.center)] += 1;
        }
        let Some(q) = counts.iter().position(|&k| k == disks.len()) else {
            return counts;
        };
        let floor = (SMALLEST_HALF * root_half)
            .max(4.0 * f64::EPSILON * b.center[0].abs().max(b.center[1].abs()));
        if b.half <= floor {
            return counts;
        }
        b.center = quadrant_center(b.center, b.half, q);
        b.half *= 0.5;
    }
}

/// Splits box `b` into its non-empty quadrants (`counts` disks in each).
fn divide(
    boxes: &mut Vec<TreeBox>,
    b: usize,
    counts: [usize; 4],
    order: &mut [u32],
    scratch: &mut [u32],
    (x, y): (&[f64], &[f64]),
) {
    let (first, count) = (boxes[b].first as usize, boxes[b].count as usize);
    let disks = first..first + count;
    // A stable counting sort of the box's disks by quadrant.
    let c = boxes[b].center;
    let mut start = [0usize; 4];
    for q in 1..4 {
        start[q] = start[q - 1] + counts[q - 1];
    }
    let mut cursor = start;
    for &j in &order[disks.clone()] {
        let q = quadrant([x[j as usize], y[j as usize]], c);
        scratch[cursor[q]] = j;
        cursor[q] += 1;
    }
    order[disks].copy_from_slice(&scratch[..count]);
    let (half, level) = (boxes[b].half, boxes[b].level);
    for q in (0..4).filter(|&q| counts[q] > 0) {
        boxes[b].children[q] = boxes.len() as u32;
        boxes.push(TreeBox {
            center: quadrant_center(c, half, q),
            half: 0.5 * half,
            parent: b as u32,
            children: [NONE; 4],
            first: (first + start[q]) as u32,
            count: counts[q] as u32,
            level: level + 1,
            ..TreeBox::default()
        });
    }
}

/// `max_{j in b} |a_j - c_b| + r_j`: the radius of the circle about the
/// box's centre that contains its disks.
pub(crate) fn enclosing(
    b: &TreeBox,
    order: &[u32],
    (x, y, radius): (&[f64], &[f64], &[f64]),
) -> f64 {
    let disks = &order[b.first as usize..(b.first + b.count) as usize];
    disks.iter().fold(0.0, |m: f64, &j| {
        let j = j as usize;
        m.max(libm::hypot(x[j] - b.center[0], y[j] - b.center[1]) + radius[j])
    })
}
