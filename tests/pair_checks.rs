//! The `O(Nb)` pair checks through a cell list (`janus::geometry::cells`)
//! against the direct `O(Nb^2)` loops they replace: the same results, bit
//! for bit, on random boxes, clusters with far outliers, radii 10 times
//! apart, disks exactly on cell boundaries, coordinates near 1e6 and
//! configurations built to collide in the hash; and the local order `S2~`.

use janus::accuracy::{
    convergence_ratio, convergence_ratio_in, predicted_error, predicted_error_in,
};
use janus::config::random_box::random_box;
use janus::config::rng::Rng;
use janus::config::Configuration;
use janus::diagnostics::order::{local_s2, local_s2_in, particle_local_s2, particle_local_s2_in};
use janus::geometry::cells::Cells;
use janus::geometry::sweep::{swept_overlap, swept_overlap_in};
use janus::geometry::Disks;
use janus::repulsion::{repulsion, repulsion_in};
use janus::Error;

fn disks(c: &Configuration) -> Disks<'_> {
    Disks {
        x: &c.x,
        y: &c.y,
        theta: &c.theta,
        radius: &c.radius,
    }
}

fn config(p: &[([f64; 2], f64)]) -> Configuration {
    Configuration {
        x: p.iter().map(|q| q.0[0]).collect(),
        y: p.iter().map(|q| q.0[1]).collect(),
        theta: vec![0.3; p.len()],
        radius: p.iter().map(|q| q.1).collect(),
    }
}

/// A random box whose radii are 0.125 to 1.25 (10 times apart).
fn mixed(n: usize, width: f64, seed: u64) -> Configuration {
    let mut c = random_box(n, width, width, 1.25, 0.05, seed).unwrap();
    let mut rng = Rng::new(seed + 100);
    for r in c.radius.iter_mut() {
        *r = 0.125 + 1.125 * rng.uniform();
    }
    c
}

/// The configurations every check is tried on (all valid).
fn cases() -> Vec<Configuration> {
    let mut v = vec![
        random_box(300, 60.0, 60.0, 1.25, 0.05, 1).unwrap(),
        random_box(500, 400.0, 400.0, 1.25, 0.05, 2).unwrap(),
        mixed(300, 70.0, 3),
        config(&[([0.0, 0.0], 1.25)]),
        config(&[([0.0, 0.0], 1.25), ([2.55, 0.0], 1.25)]),
        config(&[([0.0, 0.0], 1.25), ([3e5, -4e5], 1.25)]),
    ];
    // Centres exactly on the cell boundaries of a square lattice at the
    // ranges used (spacing 2.5 + gap): every pair at the boundary.
    for spacing in [2.55, 5.0, 10.0] {
        let p: Vec<_> = (0..400)
            .map(|k| ([spacing * (k % 20) as f64, spacing * (k / 20) as f64], 1.25))
            .collect();
        v.push(config(&p));
    }
    // A dense cluster with outliers far away, near the coordinate bound.
    let mut c = random_box(200, 50.0, 50.0, 1.25, 0.05, 4).unwrap();
    for (k, p) in [
        [9.9e5, 9.9e5],
        [-9.9e5, 3.0],
        [9.9e5, 9.9e5 + 2.6],
        [5e4, -5e4],
    ]
    .iter()
    .enumerate()
    {
        c.x.push(p[0]);
        c.y.push(p[1]);
        c.theta.push(k as f64);
        c.radius.push(1.25);
    }
    v.push(c);
    // Many cells, few buckets: each bucket shared by several cells.
    let p: Vec<_> = (0..64)
        .map(|k| ([97.0 * k as f64, 31.0 * (k % 7) as f64], 1.0))
        .collect();
    v.push(config(&p));
    v
}

#[test]
fn overlap_checks_agree() {
    let mut cells = Cells::new(1_000).unwrap();
    for c in cases() {
        let d = disks(&c);
        assert_eq!(d.validate_in(&mut cells), d.validate());
        assert_eq!(d.validate_in(&mut cells), Ok(()));
        // Overlaps put in at random: the same first pair is named.
        let mut rng = Rng::new(c.x.len() as u64);
        for _ in 0..20 {
            let mut o = c.clone();
            let n = o.x.len();
            if n < 2 {
                break;
            }
            for _ in 0..3 {
                let (i, j) = (
                    (rng.uniform() * n as f64) as usize,
                    (rng.uniform() * n as f64) as usize,
                );
                if i != j {
                    o.x[i] = o.x[j] + 0.5 * rng.uniform();
                    o.y[i] = o.y[j];
                }
            }
            let d = disks(&o);
            assert_eq!(d.validate_in(&mut cells), d.validate());
        }
    }
    // Touching exactly counts as overlap in both.
    let c = config(&[([0.0, 0.0], 1.0), ([2.0, 0.0], 1.0), ([9.0, 0.0], 1.0)]);
    assert_eq!(
        disks(&c).validate_in(&mut cells),
        Err(Error::Overlap { i: 0, j: 1 })
    );
    // Too many disks for the cells: an error, not a panic.
    let mut small = Cells::new(2).unwrap();
    assert_eq!(
        disks(&c).validate_in(&mut small),
        Err(Error::WorkspaceTooSmall {
            needed: 3,
            given: 2
        })
    );
}

#[test]
fn closest_gaps_and_convergence_ratios_agree() {
    let mut cells = Cells::new(1_000).unwrap();
    for c in cases() {
        let d = disks(&c);
        assert_eq!(
            d.min_gap_in(&mut cells).unwrap().to_bits(),
            d.min_gap().to_bits()
        );
        // The closest pair: the same gap, and a pair that has it.
        let (fast, direct) = (d.closest_pair_in(&mut cells).unwrap(), d.closest_pair());
        assert_eq!(fast.map(|p| p.2.to_bits()), direct.map(|p| p.2.to_bits()));
        if let Some((i, j, gap)) = fast {
            assert!(i < j && d.gap(i, j).to_bits() == gap.to_bits());
        }
        for design_gap in [None, Some(0.01), Some(0.4), Some(5.0), Some(1e3)] {
            let fast = convergence_ratio_in(&d, design_gap, &mut cells).unwrap();
            assert_eq!(
                fast.to_bits(),
                convergence_ratio(&d, design_gap).to_bits(),
                "{design_gap:?}"
            );
        }
        for n in [8, 16, 64] {
            let fast = predicted_error_in(&d, n, &mut cells).unwrap();
            assert_eq!(fast.to_bits(), predicted_error(&d, n).to_bits());
        }
    }
}

#[test]
fn swept_checks_agree() {
    let mut cells = Cells::new(1_000).unwrap();
    for c in cases() {
        let d = disks(&c);
        let mut rng = Rng::new(7);
        for step in [0.01, 0.3, 2.0, 30.0] {
            let x: Vec<f64> =
                c.x.iter()
                    .map(|&a| a + step * (rng.uniform() - 0.5))
                    .collect();
            let y: Vec<f64> =
                c.y.iter()
                    .map(|&a| a + step * (rng.uniform() - 0.5))
                    .collect();
            assert_eq!(
                swept_overlap_in(&d, &x, &y, &mut cells).unwrap(),
                swept_overlap(&d, &x, &y)
            );
        }
        // One disk jumps across the whole configuration.
        if c.x.len() > 2 {
            let (mut x, y) = (c.x.clone(), c.y.clone());
            let k = c.x.len() / 2;
            x[k] += 1e3;
            assert_eq!(
                swept_overlap_in(&d, &x, &y, &mut cells).unwrap(),
                swept_overlap(&d, &x, &y)
            );
        }
    }
}

#[test]
fn repulsion_agrees_bit_for_bit() {
    let mut cells = Cells::new(1_000).unwrap();
    for c in cases() {
        let d = disks(&c);
        let n = c.x.len();
        for (modulus, distance) in [(1.0, 0.5), (3.0, 2.0), (0.5, 40.0)] {
            let (mut fx, mut fy) = (vec![0.0; n], vec![0.0; n]);
            let e = repulsion(&d, modulus, distance, &mut fx, &mut fy).unwrap();
            let (mut gx, mut gy) = (vec![1.0; n], vec![1.0; n]);
            let f = repulsion_in(&d, modulus, distance, (&mut gx, &mut gy), &mut cells).unwrap();
            assert_eq!(e.to_bits(), f.to_bits());
            let bits = |v: &[f64]| v.iter().map(|a| a.to_bits()).collect::<Vec<_>>();
            assert_eq!((bits(&fx), bits(&fy)), (bits(&gx), bits(&gy)));
        }
    }
}

/// `S2~` through the cells is the direct scan's, bit for bit, and so is
/// each particle's term and neighbour count.
#[test]
fn local_order_agrees_bit_for_bit() {
    let mut cells = Cells::new(1_000).unwrap();
    for mut c in cases() {
        let mut rng = Rng::new(11);
        c.theta.iter_mut().for_each(|t| *t = 6.0 * rng.uniform());
        for cutoff in [2.6, 5.0, 12.0, 1e3] {
            let direct = local_s2(&c.x, &c.y, &c.theta, cutoff).unwrap();
            let fast = local_s2_in(&c.x, &c.y, &c.theta, cutoff, &mut cells).unwrap();
            assert_eq!(
                fast.map(f64::to_bits),
                direct.map(f64::to_bits),
                "cutoff {cutoff}"
            );
            // Each particle's term and neighbour count, through the cells
            // local_s2_in built for the cutoff.
            for i in 0..c.x.len() {
                let direct = particle_local_s2(&c.x, &c.y, &c.theta, cutoff, i);
                let fast = particle_local_s2_in(&c.x, &c.y, &c.theta, cutoff, &cells, i);
                assert_eq!(fast.0.map(f64::to_bits), direct.0.map(f64::to_bits));
                assert_eq!(fast.1, direct.1, "particle {i}, cutoff {cutoff}");
            }
        }
    }
}

/// A simulation's `local_orders` (through its cell list) are its
/// `local_order`s, bit for bit.
#[test]
fn a_simulations_local_orders_are_its_local_order_bit_for_bit() {
    let mut c = mixed(300, 70.0, 4);
    let mut rng = Rng::new(13);
    c.theta.iter_mut().for_each(|t| *t = 6.0 * rng.uniform());
    let b = vec![1.0; c.x.len()];
    let mut sim = janus::Simulation::new(
        janus::Params::default(),
        janus::Options::default(),
        janus::flow::Flow::None,
        c.particles(&b),
    )
    .unwrap();
    let mut fast = Vec::new();
    sim.local_orders(|i, term, near| fast.push((i, term.map(f64::to_bits), near)))
        .unwrap();
    let direct: Vec<_> = (0..c.x.len())
        .map(|i| {
            let (term, near) = sim.local_order(i).unwrap();
            (i, term.map(f64::to_bits), near)
        })
        .collect();
    assert_eq!(fast, direct);
}

/// The solvers check overlaps through their own cell lists: on overlapping
/// configurations both solves refuse with the error of the direct scan
/// `Disks::validate` (the same first pair), on the direct and the tree
/// workspaces (valid configurations are solved by every other test).
#[test]
fn the_solvers_refuse_overlaps_as_the_direct_scan_does() {
    use janus::solve::GmresParams;
    use janus::stokes::{solve_mobility, MobilityInput, MobilityWorkspace};
    use janus::yukawa::ScreenedLaplace;
    let g = GmresParams::default();
    let mut rng = Rng::new(21);
    for c in [
        mixed(300, 70.0, 5),
        random_box(200, 60.0, 60.0, 1.25, 0.05, 6).unwrap(),
    ] {
        let n = c.x.len();
        for trial in 0..6 {
            let mut o = c.clone();
            let i = (rng.uniform() * n as f64) as usize;
            let j = (i + 1 + (rng.uniform() * (n - 1) as f64) as usize) % n;
            o.x[i] = o.x[j] + 0.5 * rng.uniform();
            o.y[i] = o.y[j];
            let d = disks(&o);
            let want = d.validate();
            assert!(matches!(want, Err(Error::Overlap { .. })));
            let b = vec![1.0; n];
            let zero = vec![0.0; n];
            let (mut vx, mut vy, mut w) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            for tree in [false, true] {
                let mut s = match tree {
                    true => ScreenedLaplace::new_tree(16, n, g, 1e-6).unwrap(),
                    false => ScreenedLaplace::new(16, n, g).unwrap(),
                };
                let got = s.solve(&d, &b, 5.0).map(|_| ());
                assert_eq!(got, want, "screened, tree {tree}, trial {trial}");
                let mut ws = match tree {
                    true => MobilityWorkspace::new_tree(16, n, g, 1e-6).unwrap(),
                    false => MobilityWorkspace::new(16, n, g).unwrap(),
                };
                let input = MobilityInput {
                    disks: disks(&o),
                    mu: 1.0,
                    fx: &b,
                    fy: &zero,
                    torque: &zero,
                    background: None,
                };
                let got = solve_mobility(&mut ws, &input, &mut vx, &mut vy, &mut w).map(|_| ());
                assert_eq!(got, want, "Stokes, tree {tree}, trial {trial}");
            }
        }
    }
}
