//! What accuracy costs: on four hard cases, the relative error of the forces
//! and torques (hydrophobic + repulsion) and of the rigid velocities against
//! a converged reference, and the wall time of one evaluation (all stages of
//! a step but the advance), over the points per particle `N`, the GMRES
//! tolerance and the force stage's series tolerance.
//!
//! `cargo run --release --example accuracy_vs_time [-- OUT.png] [--knob] [--knob-plot KNOB.png]`
//! `cargo run --release --example accuracy_vs_time -- --box 2000`
//! `cargo run --release --example accuracy_vs_time -- --state CHECKPOINT [--reference N]`
//!
//! Prints a table (markdown) and draws the error-time plane as a PNG (default
//! `docs/img/accuracy_vs_time.png`); then, for the accuracy knob
//! (`Options::accuracy`) at tolerances 1e-2 to 1e-10, the points it picks, the
//! achieved errors and the time, through the direct path and through the
//! tree (`Options::interactions`), with the plot of both (default
//! `docs/img/accuracy_knob.png`; `--knob`: only this second table and plot).
//! `--box NB`: the tree alone on a random box of `NB` disks. The cases:
//! - `relaxed`: the 60-particle cluster after 400 ns of `scenes/relax_60_b1.toml`
//!   (`benches/data/relaxed_60.toml`, smallest gap 0.39 nm);
//! - `striated`: the dense striated structure after 400 ns of
//!   `scenes/relax_60_b0.toml` (`benches/data/striated_60.toml`, smallest gap 0.094 nm);
//! - `contact`: a pair at a 0.05 nm gap;
//! - `screening`: the relaxed cluster with `rho = 125` (`rho/c = 100`).
//!
//! `--state`: the error of a scene run's checkpointed state at the run's own
//! numerics (its scene's points, GMRES and series tolerances, or what its
//! accuracy knob chose), against `N = 128` (or `--reference N`) with GMRES at
//! 1e-14; with the accuracy model's estimate and the closest gap beside it.

use std::path::Path;
use std::time::Instant;

use janus::accuracy::dynamics_errors;
use janus::config::random_box::random_box;
use janus::config::Configuration;
use janus::flow::Flow;
use janus::simulation::interactions::Interactions;
use janus::simulation::{Dynamics, Options, Particles, Simulation, DEFAULT_SERIES_TOL};
use janus::solve::GmresParams;
use janus::{Accuracy, Params};
use janus_scene::checkpoint::Checkpoint;

/// A configuration with its physics.
struct Case {
    name: &'static str,
    config: Configuration,
    b: Vec<f64>,
    params: Params,
    /// Points of the reference solution.
    reference: usize,
    /// The point counts swept.
    points: &'static [usize],
}

impl Case {
    fn from_checkpoint(name: &'static str, file: &str, params: Params) -> Case {
        let cp = Checkpoint::read(Path::new(file)).expect("checkpoint");
        Case {
            name,
            config: Configuration {
                x: cp.state.x,
                y: cp.state.y,
                theta: cp.state.theta,
                radius: cp.radius,
            },
            b: cp.b,
            params,
            reference: 96,
            points: &[8, 12, 16, 24, 32, 48, 64],
        }
    }

    fn particles(&self) -> Particles<'_> {
        self.config.particles(&self.b)
    }
}

fn cases() -> Vec<Case> {
    let contact = Case {
        name: "contact",
        config: Configuration {
            x: vec![0.0, 2.55],
            y: vec![0.0, 0.0],
            theta: vec![0.4, 2.8],
            radius: vec![1.25, 1.25],
        },
        b: vec![1.0, 1.0],
        params: Params::default(),
        reference: 512,
        points: &[8, 16, 32, 48, 64, 96, 128, 192, 256],
    };
    let screening = Params {
        rho: 125.0,
        ..Params::default()
    };
    vec![
        Case::from_checkpoint("relaxed", "benches/data/relaxed_60.toml", Params::default()),
        Case::from_checkpoint(
            "striated",
            "benches/data/striated_60.toml",
            Params::default(),
        ),
        contact,
        Case::from_checkpoint("screening", "benches/data/relaxed_60.toml", screening),
    ]
}

/// Forces/torques and velocities at one setting, and the seconds of one
/// evaluation (the fastest of `repeats`).
fn evaluate(case: &Case, options: Options, repeats: usize) -> (Dynamics, f64) {
    let mut sim =
        Simulation::new(case.params, options, Flow::None, case.particles()).expect("simulation");
    let state = sim.state();
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        sim.set_state(&state).expect("state");
        let t = Instant::now();
        sim.dynamics().expect("dynamics");
        best = best.min(t.elapsed().as_secs_f64());
    }
    (sim.dynamics().expect("dynamics").clone(), best)
}

fn options(points: usize, gmres_tol: f64, series_tol: f64) -> Options {
    Options {
        points,
        gmres: GmresParams {
            tol: gmres_tol,
            ..GmresParams::default()
        },
        series_tol,
        ..Options::default()
    }
}

/// The knob at `tolerance` on one interaction path.
fn knob_options(tolerance: f64, interactions: Interactions) -> Options {
    Options {
        accuracy: Some(Accuracy::of(tolerance)),
        interactions,
        ..Options::default()
    }
}

/// The accuracy knob at tolerances 1e-2 .. 1e-10 on each case (where its
/// `N` stays below the reference's), through both interaction paths: each
/// path's errors against the converged (direct) reference and its time, and
/// the tree's largest difference from the direct path. Draws both paths'
/// error against time to `plot` (the contact pair only in the table: with two
/// disks the tree has no far boxes).
fn knob(plot: &str) {
    println!("| case | tolerance | N | GMRES tol | direct: force error | velocity error | ms | tree: force error | velocity error | ms | tree - direct |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    let mut series: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    for case in cases() {
        let tight = options(case.reference, 1e-14, DEFAULT_SERIES_TOL);
        let (reference, _) = evaluate(&case, tight, 1);
        let (mut direct, mut tree) = (Vec::new(), Vec::new());
        for tolerance in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10] {
            let o = knob_options(tolerance, Interactions::Direct);
            let chosen = o.resolved(&case.particles().disks()).expect("options");
            if chosen.points + 16 > case.reference {
                println!(
                    "| {} | {tolerance:.0e} | {} | — | (not measured: reference N = {}) | | | | | | |",
                    case.name, chosen.points, case.reference
                );
                continue;
            }
            let (d, seconds) = evaluate(&case, o, 3);
            let (t, tree_seconds) = evaluate(&case, knob_options(tolerance, Interactions::Tree), 3);
            let (ef, ev) = dynamics_errors(&d, &reference);
            let (tf, tv) = dynamics_errors(&t, &reference);
            let (df, dv) = dynamics_errors(&t, &d);
            println!(
                "| {} | {tolerance:.0e} | {} | {:.0e} | {ef:.1e} | {ev:.1e} | {:.2} | {tf:.1e} | {tv:.1e} | {:.2} | {:.1e} |",
                case.name,
                chosen.points,
                chosen.gmres.tol,
                seconds * 1e3,
                tree_seconds * 1e3,
                df.max(dv)
            );
            let point = |e: f64, s: f64| [(s * 1e3).log10(), e.max(1e-16).log10()];
            direct.push(point(ef.max(ev), seconds));
            tree.push(point(tf.max(tv), tree_seconds));
        }
        if case.config.x.len() > 2 {
            series.push((format!("{} direct", case.name), direct));
            series.push((format!("{} tree", case.name), tree));
        }
    }
    write_plot(
        "The accuracy knob at 1e-2 ... 1e-10: direct and tree",
        &series,
        plot,
    );
}

/// Draws named series of (log10 ms, log10 error) points to `out` (PNG).
fn write_plot(title: &str, series: &[(String, Vec<[f64; 2]>)], out: &str) {
    let named: Vec<(&str, &[[f64; 2]])> = series
        .iter()
        .map(|(name, points)| (name.as_str(), points.as_slice()))
        .collect();
    let plot = janus_scene::plot::plot(
        title,
        "log10 time per evaluation (ms)",
        "log10 relative error (forces, velocities)",
        &named,
    )
    .expect("draw the plot");
    std::fs::write(out, plot.png).expect("write the plot");
    eprintln!("wrote {out}");
}

/// `--box NB`: a random box of `NB` disks at the default scene's area
/// fraction through the tree, the knob at 1e-2 and 1e-6, against the tree
/// at the same `N` with GMRES and far field at 1e-13 and the series at
/// round-off (the direct path's matrix, `8 (N NB)^2` bytes, does not fit
/// for thousands of disks; the tree's products at 1e-13 are the direct sums
/// to round-off, `tests/yukawa_tree.rs`, `tests/stokes_tree.rs`). One
/// evaluation each.
fn large_box(nb: usize) {
    let side = 30.0 * (nb as f64 / 60.0).sqrt();
    let config = random_box(nb, side, side, 1.25, 0.5, 1).expect("random box");
    let case = Case {
        name: "box",
        b: vec![1.0; nb],
        config,
        params: Params::default(),
        reference: 0,
        points: &[],
    };
    println!("| case | tolerance | N | GMRES tol | tree: force error | velocity error | s |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: |");
    for tolerance in [1e-2, 1e-6] {
        let (t, seconds) = evaluate(&case, knob_options(tolerance, Interactions::Tree), 1);
        let chosen = knob_options(tolerance, Interactions::Tree)
            .resolved(&case.particles().disks())
            .expect("options");
        let round_off = Options {
            interactions: Interactions::Tree,
            ..options(chosen.points, 1e-13, DEFAULT_SERIES_TOL)
        };
        let (reference, _) = evaluate(&case, round_off, 1);
        let (tf, tv) = dynamics_errors(&t, &reference);
        println!(
            "| {nb} disks | {tolerance:.0e} | {} | {:.0e} | {tf:.1e} | {tv:.1e} | {seconds:.1} |",
            chosen.points, chosen.gmres.tol
        );
    }
}

/// The value after `flag` in `args`.
fn value<'a>(args: &'a [String], flag: &str) -> Option<&'a str> {
    let i = args.iter().position(|a| a == flag)?;
    Some(args.get(i + 1).expect("a value after the flag").as_str())
}

/// `--state`: a run's last state at its own numerics against a reference.
fn state(file: &str, reference_points: usize) {
    let cp = Checkpoint::read(Path::new(file)).expect("checkpoint");
    let scene = janus_scene::parse::parse_scene(&cp.scene_file, &cp.scene_text).expect("scene");
    let mut run = janus_scene::setup::resumed(&scene, &cp).expect("simulation");
    let t = Instant::now();
    let d = run.dynamics().expect("dynamics").clone();
    let seconds = t.elapsed().as_secs_f64();
    let diagnostics = run.diagnostics().expect("diagnostics");
    let o = *run.options();
    let particles = Particles {
        x: &cp.state.x,
        y: &cp.state.y,
        theta: &cp.state.theta,
        b: &cp.b,
        radius: &cp.radius,
    };
    let tight = Options {
        effects: o.effects,
        ..options(reference_points, 1e-14, DEFAULT_SERIES_TOL)
    };
    // the run's own background flow: its velocities include it
    let flow = janus_scene::setup::kernel_flow(scene.flow);
    let mut exact = Simulation::new(scene.params, tight, flow, particles).expect("reference");
    let reference = exact.dynamics().expect("dynamics").clone();
    let (ef, ev) = dynamics_errors(&d, &reference);
    println!("| state | t (ns) | closest gap (nm) | N | GMRES tol | series tol | predicted error | force error | velocity error | s |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    println!(
        "| {file} | {:.1} | {:.4} | {} | {:.0e} | {:.0e} | {:.1e} | {ef:.1e} | {ev:.1e} | {seconds:.2} |",
        cp.state.time,
        diagnostics.closest_gap,
        o.points,
        o.gmres.tol,
        o.series_tol,
        diagnostics.predicted_error
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Some(file) = value(&args, "--state") {
        let reference = value(&args, "--reference").map_or(128, |n| n.parse().expect("N"));
        state(file, reference);
        return;
    }
    if let Some(nb) = value(&args, "--box") {
        large_box(nb.parse().expect("a particle count"));
        return;
    }
    let knob_plot = value(&args, "--knob-plot").unwrap_or("docs/img/accuracy_knob.png");
    if args.iter().any(|a| a == "--knob") {
        knob(knob_plot);
        return;
    }
    let out = args
        .first()
        .cloned()
        .unwrap_or("docs/img/accuracy_vs_time.png".into());
    let mut series: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    println!("| case | N | GMRES tol | series tol | force error | velocity error | ms |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: |");
    for case in cases() {
        let tight = options(case.reference, 1e-14, DEFAULT_SERIES_TOL);
        let (reference, _) = evaluate(&case, tight, 1);
        let mut front = Vec::new();
        let row = |n: usize, gmres_tol: f64, series_tol: f64| {
            let (d, seconds) = evaluate(&case, options(n, gmres_tol, series_tol), 3);
            let (ef, ev) = dynamics_errors(&d, &reference);
            println!(
                "| {} | {n} | {gmres_tol:.0e} | {series_tol:.0e} | {ef:.1e} | {ev:.1e} | {:.2} |",
                case.name,
                seconds * 1e3
            );
            (ef.max(ev), seconds)
        };
        for &n in case.points {
            for gmres_tol in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-13] {
                let (e, s) = row(n, gmres_tol, DEFAULT_SERIES_TOL);
                front.push([s * 1e3, e]);
            }
        }
        for series_tol in [1e-4, 1e-8, 1e-12] {
            row(32, 1e-13, series_tol);
        }
        // the lower-left envelope: settings no other setting beats in both
        front.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let mut best = f64::INFINITY;
        let pareto: Vec<[f64; 2]> = front
            .into_iter()
            .filter(|p| {
                let keep = p[1] < best;
                best = best.min(p[1]);
                keep
            })
            .map(|[ms, e]| [ms.log10(), e.max(1e-16).log10()])
            .collect();
        series.push((case.name.to_owned(), pareto));
    }
    write_plot(
        "Error against time per evaluation (best settings)",
        &series,
        &out,
    );
    println!();
    knob(knob_plot);
}
