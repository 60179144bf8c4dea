//! The adaptive quadtree (`janus::numerics::tree`): every ordered pair of
//! disks covered exactly once by its near and far lists, far pairs well
//! separated, box circles containing their disks, determinism, the
//! footprint, no allocation in a rebuild, and storage errors.

mod counting;

use counting::{allocations_in, bytes_in};
use janus::config::random_box::random_box;
use janus::config::Configuration;
use janus::numerics::tree::lists::well_separated;
use janus::numerics::tree::{Tree, TreeBox, NONE};
use janus::Error;
use janus_scene::checkpoint::Checkpoint;

/// The relaxed 60-particle cluster of `benches/data/`.
fn relaxed() -> Configuration {
    let cp = Checkpoint::read(std::path::Path::new("benches/data/relaxed_60.toml")).unwrap();
    Configuration {
        radius: cp.state.x.iter().map(|_| 1.25).collect(),
        x: cp.state.x,
        y: cp.state.y,
        theta: cp.state.theta,
    }
}

fn built(c: &Configuration, leaf: usize, theta: f64) -> Tree {
    let mut t = Tree::new(c.x.len(), leaf).unwrap();
    t.build(&c.x, &c.y, &c.radius, theta).unwrap();
    t
}

/// The disks of box `b`.
fn disks(t: &Tree, b: u32) -> &[u32] {
    let b = &t.boxes()[b as usize];
    &t.order()[b.first as usize..(b.first + b.count) as usize]
}

/// Every structural invariant of a built tree over `c`, and the coverage of
/// every ordered (source disk, target disk) pair exactly once.
fn check(t: &Tree, c: &Configuration, leaf: usize, theta: f64) {
    let (n, boxes) = (c.x.len(), t.boxes());
    assert!(boxes.len() < 2 * n);
    let mut sorted = t.order().to_vec();
    sorted.sort_unstable();
    assert_eq!(sorted, (0..n as u32).collect::<Vec<_>>());
    assert_eq!(boxes[0].parent, NONE);
    assert_eq!((boxes[0].first, boxes[0].count), (0, n as u32));
    for (i, b) in boxes.iter().enumerate() {
        for &j in disks(t, i as u32) {
            let j = j as usize;
            let reach = (c.x[j] - b.center[0]).hypot(c.y[j] - b.center[1]) + c.radius[j];
            // Both sides are `hypot + r`, each within 2 ulp of the exact
            // value (a correctly rounded hypot within one, the sum one more).
            let slack = 1.0 + 4.0 * f64::EPSILON;
            assert!(
                reach <= b.radius * slack,
                "box {i} does not contain disk {j}"
            );
        }
        if b.is_leaf() {
            continue;
        }
        let kids: Vec<&TreeBox> = b.kids().map(|k| &boxes[k as usize]).collect();
        assert!(kids.len() >= 2, "box {i} has one child");
        assert!(b.count as usize > leaf);
        let mut first = b.first;
        for (k, kid) in b.kids().zip(&kids) {
            assert!(k as usize > i, "child {k} before its parent {i}");
            assert_eq!(
                (kid.parent, kid.level, kid.first),
                (i as u32, b.level + 1, first)
            );
            assert!(kid.half <= 0.5 * b.half);
            first += kid.count;
        }
        assert_eq!(first, b.first + b.count);
    }
    for &l in t.leaves() {
        for &j in disks(t, l) {
            assert_eq!(t.leaf_of(j as usize), l);
        }
    }
    let leaves: Vec<usize> = (0..boxes.len()).filter(|&b| boxes[b].is_leaf()).collect();
    assert_eq!(
        t.leaves().iter().map(|&l| l as usize).collect::<Vec<_>>(),
        leaves
    );
    // cover[s * n + t]: how many list entries cover source disk s on target disk t.
    let mut cover = vec![0u8; n * n];
    let mut mark = |s: u32, tb: u32| {
        for &i in disks(t, s) {
            for &j in disks(t, tb) {
                cover[i as usize * n + j as usize] += 1;
            }
        }
    };
    for tb in 0..boxes.len() {
        for &s in t.far(tb) {
            let (sb, bb) = (&boxes[s as usize], &boxes[tb]);
            assert!(
                sb.radius + bb.radius
                    <= theta * (sb.center[0] - bb.center[0]).hypot(sb.center[1] - bb.center[1])
            );
            assert!(well_separated(sb, bb, theta));
            mark(s, tb as u32);
        }
        if !boxes[tb].is_leaf() {
            assert!(t.near(tb).is_empty());
        }
        for &s in t.near(tb) {
            assert!(boxes[s as usize].is_leaf());
            mark(s, tb as u32);
        }
    }
    if let Some(k) = cover.iter().position(|&v| v != 1) {
        panic!(
            "disk pair ({}, {}) covered {} times",
            k / n,
            k % n,
            cover[k]
        );
    }
}

/// The disks of `c` followed by `extra` (centre, radius).
fn with(c: &Configuration, extra: &[([f64; 2], f64)]) -> Configuration {
    let mut c = c.clone();
    for &(p, r) in extra {
        c.x.push(p[0]);
        c.y.push(p[1]);
        c.theta.push(0.0);
        c.radius.push(r);
    }
    c
}

fn disks_at(extra: &[([f64; 2], f64)]) -> Configuration {
    with(
        &Configuration {
            x: vec![],
            y: vec![],
            theta: vec![],
            radius: vec![],
        },
        extra,
    )
}

const THETAS: [f64; 3] = [0.5, 0.6, 0.75];

#[test]
fn random_boxes_cover_every_pair_once() {
    for (n, seed) in [(50, 1), (300, 2), (700, 3)] {
        let w = (n as f64 * 9.8f64).sqrt() * 1.25 * 1.8;
        let c = random_box(n, w, w, 1.25, 0.05, seed).unwrap();
        for leaf in [1, 4, 16] {
            for theta in THETAS {
                check(&built(&c, leaf, theta), &c, leaf, theta);
            }
        }
    }
}

/// A dense cluster in empty space, with outliers far away and of other
/// radii (1/10 to 10 times the cluster's): the tree adapts, and shrinks the
/// boxes that hold one group only.
#[test]
fn a_dense_cluster_with_far_outliers_covers_every_pair_once() {
    let outliers = [
        ([60.0, 0.0], 0.125),
        ([-300.0, 40.0], 12.5),
        ([1e3, 1e3], 1.25),
        ([1e5, -2e4], 0.2),
        ([1e5 + 3.0, -2e4], 1.25),
    ];
    let c = with(&relaxed(), &outliers);
    for leaf in [1, 3, 8, 64] {
        for theta in THETAS {
            check(&built(&c, leaf, theta), &c, leaf, theta);
        }
    }
}

/// Two disks 0.05 nm apart, one disk, two disks far apart, and coincident
/// centres (not a valid configuration, but the tree must end: they share a
/// leaf however small the box).
#[test]
fn small_and_degenerate_sets_cover_every_pair_once() {
    let pair = disks_at(&[([0.0, 0.0], 1.25), ([2.55, 0.0], 1.25)]);
    let one = disks_at(&[([3.0, -7.0], 1.25)]);
    let apart = disks_at(&[([0.0, 0.0], 1.25), ([1e4, 1e4], 1.25)]);
    let same = disks_at(&[
        ([1.0, 2.0], 1.0),
        ([1.0, 2.0], 1.0),
        ([1.0, 2.0], 1.0),
        ([5.0, 2.0], 1.0),
    ]);
    for c in [&pair, &one, &apart, &same] {
        for leaf in [1, 2] {
            for theta in THETAS {
                check(&built(c, leaf, theta), c, leaf, theta);
            }
        }
    }
    let t = built(&one, 1, 0.5);
    assert_eq!(
        (t.boxes().len(), t.near(0), t.far(0)),
        (1, &[0u32][..], &[][..])
    );
    let t = built(&apart, 1, 0.5);
    assert_eq!(t.boxes().len(), 3);
    assert_eq!((t.far(1), t.far(2)), (&[2u32][..], &[1u32][..]));
    let t = built(&same, 1, 0.5);
    assert!(t.leaves().iter().any(|&l| t.boxes()[l as usize].count == 3));
}

fn lists(t: &Tree) -> Vec<(TreeBox, Vec<u32>, Vec<u32>)> {
    (0..t.boxes().len())
        .map(|b| (t.boxes()[b], t.far(b).to_vec(), t.near(b).to_vec()))
        .collect()
}

#[test]
fn rebuilds_are_deterministic() {
    let c = random_box(400, 80.0, 80.0, 1.25, 0.05, 9).unwrap();
    let other = with(&relaxed(), &[([500.0, 0.0], 1.0)]);
    let mut t = built(&c, 4, 0.5);
    let first = (t.order().to_vec(), t.leaves().to_vec(), lists(&t));
    t.build(&other.x, &other.y, &other.radius, 0.3).unwrap();
    t.build(&c.x, &c.y, &c.radius, 0.5).unwrap();
    assert_eq!((t.order().to_vec(), t.leaves().to_vec(), lists(&t)), first);
    let fresh = built(&c, 4, 0.5);
    assert_eq!(
        (
            fresh.order().to_vec(),
            fresh.leaves().to_vec(),
            lists(&fresh)
        ),
        first
    );
}

#[test]
fn the_footprint_is_what_new_reserves() {
    for nb in [1, 2, 7, 100, 5_000] {
        for leaf in [1, 8] {
            let (bytes, tree) = bytes_in(|| Tree::new(nb, leaf).unwrap());
            assert_eq!(
                Some(bytes),
                Tree::footprint(nb, leaf).map(|f| f.bytes),
                "nb = {nb}"
            );
            assert_eq!(tree.capacity(), nb);
        }
    }
    assert_eq!(Tree::footprint(0, 1), None);
    assert_eq!(Tree::footprint(3, 0), None);
    // Linear: 820 bytes a disk, less a box (64 bytes, 64 far entries of 4)
    // and 5 stack pairs of 8.
    let f = Tree::footprint(100_000, 8).unwrap();
    assert_eq!(f.bytes, 820 * 100_000 - 64 - 4 * 64 - 5 * 8);
}

#[test]
fn builds_do_not_allocate() {
    let c = with(&relaxed(), &[([400.0, 0.0], 2.0), ([-1e4, 5.0], 0.5)]);
    let b = random_box(62, 40.0, 40.0, 1.25, 0.05, 4).unwrap();
    let mut t = Tree::new(c.x.len(), 4).unwrap();
    let (allocations, results) = allocations_in(|| {
        [
            t.build(&c.x, &c.y, &c.radius, 0.5),
            t.build(&b.x, &b.y, &b.radius, 0.25),
            t.build(&c.x[..10], &c.y[..10], &c.radius[..10], 0.75),
            t.build(&c.x, &c.y, &c.radius, 0.5),
        ]
    });
    assert_eq!(allocations, 0, "allocations during builds");
    assert!(results.iter().all(Result::is_ok));
}

/// Lists at the reserved criterion fit the reserved room on a large random
/// box (the case the constants were measured on).
#[test]
fn the_reserved_lists_hold_a_large_random_box() {
    let c = random_box(10_000, 358.0, 358.0, 1.25, 0.05, 3).unwrap();
    for leaf in [1, 8] {
        let mut t = Tree::new(c.x.len(), leaf).unwrap();
        t.build(
            &c.x,
            &c.y,
            &c.radius,
            janus::numerics::tree::workspace::THETA_RESERVED,
        )
        .unwrap();
    }
}

#[test]
fn bad_input_and_oversized_configurations_leave_the_tree_unbuilt() {
    let c = random_box(2_000, 160.0, 160.0, 1.25, 0.05, 3).unwrap();
    let mut t = Tree::new(c.x.len(), 1).unwrap();
    let refused = |t: &mut Tree, e: Result<(), Error>, expected: Error| {
        assert_eq!(e, Err(expected));
        assert!(!t.is_built());
        assert!(t.boxes().is_empty() && t.order().is_empty() && t.leaves().is_empty());
        t.build(&c.x, &c.y, &c.radius, 0.5).unwrap();
        assert!(t.is_built());
    };
    let r = t.build(&c.x, &c.y, &c.radius, 0.01);
    let Err(Error::TreeStorage {
        what: "near pairs",
        needed,
        reserved,
    }) = r
    else {
        panic!("{r:?}");
    };
    assert!(
        needed > reserved && reserved == janus::numerics::tree::workspace::NEAR_PER_DISK * 2_000
    );
    refused(
        &mut t,
        r,
        Error::TreeStorage {
            what: "near pairs",
            needed,
            reserved,
        },
    );
    let big = random_box(2_001, 160.0, 160.0, 1.25, 0.05, 3).unwrap();
    let r = t.build(&big.x, &big.y, &big.radius, 0.5);
    refused(
        &mut t,
        r,
        Error::TreeStorage {
            what: "disks",
            needed: 2_001,
            reserved: 2_000,
        },
    );
    let bad_theta = Error::InvalidParameter {
        what: "theta: the opening criterion must lie in (0, 1)",
    };
    for theta in [0.0, 1.0, -0.5, f64::NAN, f64::INFINITY] {
        let r = t.build(&c.x, &c.y, &c.radius, theta);
        refused(&mut t, r, bad_theta);
    }
    let mut x = c.x.clone();
    x[7] = f64::NAN;
    let r = t.build(&x, &c.y, &c.radius, 0.5);
    refused(
        &mut t,
        r,
        Error::NonFinite {
            what: "x",
            index: 7,
        },
    );
    let mut radius = c.radius.clone();
    radius[3] = 0.0;
    let r = t.build(&c.x, &c.y, &radius, 0.5);
    refused(
        &mut t,
        r,
        Error::NonPositive {
            what: "radius",
            index: 3,
        },
    );
    let r = t.build(&c.x, &c.y[1..], &c.radius, 0.5);
    refused(
        &mut t,
        r,
        Error::LengthMismatch {
            expected: 2_000,
            found: 1_999,
        },
    );
    let r = t.build(&[], &[], &[], 0.5);
    refused(&mut t, r, Error::NoParticles);
    assert_eq!(Tree::new(0, 1).err(), Some(Error::NoParticles));
    assert!(matches!(
        Tree::new(5, 0),
        Err(Error::InvalidParameter { .. })
    ));
}

/// A hexagonal packing of `rows x cols` disks of radius `r`, centre spacing
/// `2 r (1 + gap)`.
fn hexagonal(rows: usize, cols: usize, r: f64, gap: f64) -> Configuration {
    let d = 2.0 * r * (1.0 + gap);
    let mut p = Vec::new();
    for i in 0..rows {
        for j in 0..cols {
            let x = d * (j as f64 + 0.5 * (i % 2) as f64);
            p.push(([x, d * 0.75f64.sqrt() * i as f64], r));
        }
    }
    disks_at(&p)
}

/// The adversarial configurations of the list bounds (module doc of
/// `janus::numerics::tree`).
fn adversarial() -> Vec<(&'static str, Configuration)> {
    let hex = hexagonal(50, 60, 1.25, 1e-12);
    // The dense packing with outliers from 10 to 1e5 nm away, of radii 0.1
    // to 10 times the cluster's.
    let mut far = Vec::new();
    for k in 0..60 {
        let (angle, dist) = (k as f64 * 2.4, 10f64.powf(2.0 + 3.0 * k as f64 / 60.0));
        let r = 1.25 * 10f64.powf(-1.0 + 2.0 * (k % 7) as f64 / 6.0);
        far.push(([60.0 + dist * angle.cos(), 50.0 + dist * angle.sin()], r));
    }
    let outliers = with(&hex, &far);
    let chain = disks_at(
        &(0..3000)
            .map(|k| ([2.5 * (1.0 + 1e-12) * k as f64, 0.0], 1.25))
            .collect::<Vec<_>>(),
    );
    // Radii 100 times apart: large disks in a square lattice, the gaps
    // filled with small ones packed at contact.
    let mut mixed = Vec::new();
    let (big, small) = (12.5, 0.125);
    for i in 0..6 {
        for j in 0..6 {
            let c = [60.0 * i as f64, 60.0 * j as f64];
            mixed.push((c, big));
            for a in 0..24 {
                for b in 0..24 {
                    let p = [c[0] + 15.0 + 1.25 * a as f64, c[1] + 15.0 + 1.25 * b as f64];
                    if p[0] - c[0] < 45.0 && p[1] - c[1] < 45.0 {
                        mixed.push((p, small * (1.0 + (a * b % 5) as f64)));
                    }
                }
            }
        }
    }
    // A leaf whose two disks span its quadrant, beside a dense cluster in
    // the next quadrant: the cluster's leaves are all near it.
    let mut spread = vec![([1000.0, 1000.0], 1.25), ([1999.0, 1999.0], 1.25)];
    spread.extend(
        hexagonal(40, 40, 1.25, 1e-12)
            .x
            .iter()
            .zip(hexagonal(40, 40, 1.25, 1e-12).y)
            .map(|(&x, y)| ([900.0 - x, 1500.0 + y], 1.25)),
    );
    spread.push(([0.0, 0.0], 1.25));
    spread.push(([0.0, 2000.0], 1.25));
    spread.push(([2000.0, 0.0], 1.25));
    vec![
        ("hexagonal at contact", hex),
        ("packing with far outliers", outliers),
        ("chain at contact", chain),
        ("radii 100 times apart", disks_at(&mixed)),
        ("spread leaf beside a cluster", disks_at(&spread)),
    ]
}

/// The adversarial configurations fit the reserved lists at the reserved
/// criterion and above, with leaves of 1 to 32 disks (the margins are
/// printed), and the near rows of leaves of one disk keep the proven
/// packing bound.
#[test]
fn adversarial_configurations_stay_within_the_reserved_lists() {
    use janus::numerics::tree::workspace::{FAR_PER_BOX, NEAR_PER_DISK, THETA_RESERVED};
    for (name, c) in adversarial() {
        let n = c.x.len();
        for leaf in [1, 4, 8, 32] {
            for theta in [THETA_RESERVED, 0.5, 0.6] {
                let t = built(&c, leaf, theta);
                let boxes = t.boxes().len();
                let far: usize = (0..boxes).map(|b| t.far(b).len()).sum();
                let near: usize = (0..boxes).map(|b| t.near(b).len()).sum();
                let (most_far, most_near) = (
                    (0..boxes).map(|b| t.far(b).len()).max().unwrap(),
                    (0..boxes).map(|b| t.near(b).len()).max().unwrap(),
                );
                println!(
                    "{name:<30} n {n:5} leaf {leaf:2} theta {theta}: far {:.1} a box (row max {most_far}), near {:.1} a disk (row max {most_near})",
                    far as f64 / boxes as f64,
                    near as f64 / n as f64
                );
                assert!(far <= FAR_PER_BOX * boxes && near <= NEAR_PER_DISK * n);
                // The proven bound of leaves of one disk, row by row:
                // ((r_i + r_max) / theta + r_max)^2 / r_min^2.
                let (lo, hi) = c
                    .radius
                    .iter()
                    .fold((f64::INFINITY, 0.0f64), |(l, h), &r| (l.min(r), h.max(r)));
                for &l in t.leaves().iter().filter(|_| leaf == 1) {
                    let r = c.radius[disks(&t, l)[0] as usize];
                    let rho = (r + hi) / theta + hi;
                    assert!(t.near(l as usize).len() as f64 <= (rho / lo).powi(2));
                }
            }
        }
    }
}
