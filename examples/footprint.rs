//! The closed-form memory of a simulation through the tree, component by
//! component, in bytes a particle at `N = 16` with the knob at 1e-2 (GMRES
//! and far field at 1e-6), at 1 000 and 100 000 particles:
//! `cargo run --release --example footprint`. With hydrodynamics the
//! screened solve borrows the Stokes side's Krylov basis.

use janus::buffer::Footprint;
use janus::flow::Flow;
use janus::geometry::cells::Cells;
use janus::numerics::tree::Tree;
use janus::simulation::interactions::Interactions;
use janus::solve::{gmres_scratch, GmresParams};
use janus::stokes::hierarchy::{Hierarchy as StokesHierarchy, Opening};
use janus::stokes::MobilityWorkspace;
use janus::yukawa::coarse::BlockCoarse;
use janus::yukawa::hierarchy::{Hierarchy as YukawaHierarchy, LEAF};
use janus::yukawa::{ForceWorkspace, ScreenedLaplace};
use janus::{Options, Params, Simulation};

fn main() {
    let (n, tol) = (16, 1e-6);
    let options = Options {
        points: n,
        gmres: GmresParams {
            tol,
            ..GmresParams::default()
        },
        series_tol: 1e-4,
        interactions: Interactions::Tree,
        ..Options::default()
    };
    let restart = options.gmres.restart;
    let bytes = |f: Option<Footprint>| f.unwrap().bytes;
    let f64s = |len: usize| len * 8;
    println!(
        "{:<44} {:>10} {:>10}",
        "bytes a particle", "1 000", "100 000"
    );
    let rows: [(&str, &dyn Fn(usize) -> usize); 10] = [
        // the screened solve's Krylov basis is the Stokes side's, lent
        ("screened block coarse space", &|nb| {
            bytes(BlockCoarse::footprint(n, nb))
        }),
        ("screened hierarchy (without its tree)", &|nb| {
            bytes(YukawaHierarchy::footprint(n, nb, tol)) - bytes(Tree::footprint(nb, LEAF))
        }),
        ("screened tree", &|nb| bytes(Tree::footprint(nb, LEAF))),
        ("screened solve, the rest", &|nb| {
            bytes(ScreenedLaplace::footprint_tree_lent(n, nb, tol))
                - bytes(BlockCoarse::footprint(n, nb))
                - bytes(YukawaHierarchy::footprint(n, nb, tol))
        }),
        ("force workspace", &|nb| {
            bytes(ForceWorkspace::footprint(n, nb))
        }),
        ("Stokes GMRES Krylov basis", &|nb| {
            f64s(gmres_scratch(2 * n * nb, restart))
        }),
        ("Stokes hierarchy (without its tree)", &|nb| {
            bytes(StokesHierarchy::footprint(n, nb, tol))
                - bytes(Tree::footprint(nb, Opening::for_tolerance(tol).leaf))
        }),
        ("Stokes tree", &|nb| {
            bytes(Tree::footprint(nb, Opening::for_tolerance(tol).leaf))
        }),
        ("Stokes workspace, the rest", &|nb| {
            bytes(MobilityWorkspace::footprint_tree(n, nb, restart, tol))
                - f64s(gmres_scratch(2 * n * nb, restart))
                - bytes(StokesHierarchy::footprint(n, nb, tol))
        }),
        ("cell list", &|nb| bytes(Cells::footprint(nb))),
    ];
    let total = |nb| {
        Simulation::footprint(&Params::default(), &options, &Flow::None, nb)
            .unwrap()
            .bytes
    };
    let mut listed = [0; 2];
    for (name, f) in rows {
        let at = [1_000, 100_000].map(|nb| f(nb) as f64 / nb as f64);
        listed[0] += f(1_000);
        listed[1] += f(100_000);
        println!("{name:<44} {:>10.0} {:>10.0}", at[0], at[1]);
    }
    let state = [1_000, 100_000].map(total);
    println!(
        "{:<44} {:>10.0} {:>10.0}",
        "state, dynamics and step scratch",
        (state[0] - listed[0]) as f64 / 1e3,
        (state[1] - listed[1]) as f64 / 1e5
    );
    println!(
        "{:<44} {:>10.0} {:>10.0}",
        "total",
        state[0] as f64 / 1e3,
        state[1] as f64 / 1e5
    );
}
