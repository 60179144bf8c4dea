//! Time per full step (hydrophobic solve and forces, repulsion, mobility,
//! advance) with the stage breakdown, GMRES iterations and the memory a
//! simulation allocates (measured, and the closed form
//! `Simulation::footprint`):
//!
//! - random boxes (b = 1, radius 1.25 nm, gaps at least 0.5 nm, 15 nm^2 a
//!   particle: the default scene's area fraction 0.33) and clustered
//!   configurations (copies of the relaxed 60-particle cluster of
//!   `benches/data/relaxed_60.toml` on a square lattice at the same mean area
//!   per particle; `Nb` rounded up to a multiple of 60) of `Nb = 60, 200,
//!   1 000, 3 000, 10 000, 30 000, 100 000` particles, with the accuracy
//!   knob at `1e-2` and `1e-6` (and `none`: `N = 16`, GMRES 1e-13), on 1
//!   and 2 threads (2 needs `--features rayon`);
//! - the relaxed 60-particle cluster at `N = 8 .. 64` (`--only points`).
//!
//! A size whose simulation would take more than `--memory-limit` GB
//! (default 4; the closed form, before anything is allocated) is skipped
//! with the reason printed.
//!
//! ```text
//! cargo run --release [--features rayon] --example bench_step -- [--steps K]
//!     [--only sizes|points] [--sizes 60,200,..] [--modes box,cluster]
//!     [--knobs 1e-2,1e-6,none] [--threads 1,2] [--memory-limit GB]
//!     [--interactions direct|tree|auto] [--warm-start on|off] [--dt NS]
//! ```
//!
//! Each step is `dt` = 0.01 ns (`--dt`; the scenes take 0.2). `--warm-start
//! on` starts each step's two solves from the previous step's solutions
//! (`Options::warm_start`, default off): the iterations it saves depend on
//! how far a step moves the particles, so on `dt`.
//!
//! `--interactions` selects how both solves sum the particles'
//! interactions (`Options::interactions`, default `auto`: the tree from
//! `TREE_CROSSOVER` particles on); the memory limit applies to the path
//! chosen, so `direct` skips the large sizes. Each row's configuration
//! ends with the path taken (`direct` or `tree`); `scripts/crossover.sh`
//! sets the two side by side at 200, 400 and 800 particles.
//!
//! With `--kbt KBT` (thermal noise, issue 16) the random boxes are
//! `Nb = 60, 1000` (or `--sizes`), each stepped without and with the
//! temperature at each knob: the time per step of both, their ratio, and the
//! mobility solves a thermal step takes (the deterministic one, the Lanczos
//! square root's products, mean over the steps, and the drift's two).

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use janus::config::random_box::random_box;
use janus::config::tiled::{extent, tiled};
use janus::config::Configuration;
use janus::flow::Flow;
use janus::simulation::interactions::Interactions;
use janus::simulation::{Options, Particles, Simulation};
use janus::step::StageTimes;
use janus::{Accuracy, Params};
use janus_scene::checkpoint::Checkpoint;

/// Counts the bytes allocated and not yet freed, and their peak.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
        PEAK.fetch_max(live, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    Box,
    Cluster,
}

struct Args {
    steps: usize,
    only: Option<String>,
    sizes: Vec<usize>,
    modes: Vec<Mode>,
    knobs: Vec<Option<f64>>,
    threads: Vec<usize>,
    memory_limit: f64,
    interactions: Interactions,
    kbt: Option<f64>,
    warm_start: bool,
    dt: f64,
}

/// The values of a comma-separated list.
fn list<T>(value: &str, parse: impl Fn(&str) -> Result<T, String>) -> Vec<T> {
    value
        .split(',')
        .map(|v| parse(v.trim()).unwrap_or_else(|e| panic!("{e}")))
        .collect()
}

fn args() -> Args {
    let mut a = Args {
        steps: 5,
        only: None,
        sizes: Vec::new(),
        modes: vec![Mode::Box, Mode::Cluster],
        knobs: vec![Some(1e-2), Some(1e-6)],
        threads: vec![1, 2],
        memory_limit: 4.0,
        interactions: Interactions::Auto,
        kbt: None,
        warm_start: false,
        dt: 0.01,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let value = it.next().expect("a value after each flag");
        let number = |v: &str| v.parse::<usize>().map_err(|e| format!("{flag} {v}: {e}"));
        match flag.as_str() {
            "--steps" => a.steps = value.parse().expect("--steps K"),
            "--only" => a.only = Some(value),
            "--sizes" => a.sizes = list(&value, number),
            "--modes" => {
                a.modes = list(&value, |v| match v {
                    "box" => Ok(Mode::Box),
                    "cluster" => Ok(Mode::Cluster),
                    _ => Err(format!("--modes: box or cluster, not {v}")),
                })
            }
            "--knobs" => {
                a.knobs = list(&value, |v| match v {
                    "none" => Ok(None),
                    _ => v.parse().map(Some).map_err(|e| format!("--knobs {v}: {e}")),
                })
            }
            "--threads" => a.threads = list(&value, number),
            "--memory-limit" => a.memory_limit = value.parse().expect("--memory-limit GB"),
            "--kbt" => a.kbt = Some(value.parse().expect("--kbt KBT")),
            "--dt" => a.dt = value.parse().expect("--dt NS"),
            "--warm-start" => {
                a.warm_start = match value.as_str() {
                    "on" => true,
                    "off" => false,
                    _ => panic!("--warm-start: on or off, not {value}"),
                }
            }
            "--interactions" => {
                let paths = [Interactions::Direct, Interactions::Tree, Interactions::Auto];
                a.interactions = paths
                    .into_iter()
                    .find(|p| p.name() == value)
                    .unwrap_or_else(|| panic!("--interactions: direct, tree or auto, not {value}"))
            }
            _ => panic!("unknown flag {flag}"),
        }
    }
    if a.sizes.is_empty() {
        a.sizes = match a.kbt {
            Some(_) => vec![60, 1_000],
            None => vec![60, 200, 1_000, 3_000, 10_000, 30_000, 100_000],
        };
    }
    a
}
/// Median seconds per step and per stage over `steps` steps after one
/// warm-up step, GMRES iterations of the last step, MB allocated by the
/// simulation, the points used, and the thermal square root's mean
/// mobility products per step (0 with the temperature off).
struct Measured {
    total: f64,
    stages: StageTimes,
    iterations: (usize, usize),
    megabytes: f64,
    points: usize,
    products: f64,
}

fn measure(particles: Particles, options: Options, steps: usize, dt: f64) -> Measured {
    measure_at(Params::default(), particles, options, steps, dt).expect("step")
}

/// [`measure`] under `params`; a refused step is the error.
fn measure_at(
    params: Params,
    particles: Particles,
    options: Options,
    steps: usize,
    dt: f64,
) -> Result<Measured, janus::Error> {
    let before = LIVE.load(Ordering::Relaxed);
    PEAK.store(before, Ordering::Relaxed);
    let mut sim = Simulation::new(params, options, Flow::None, particles)?;
    sim.step(dt)?;
    let megabytes = (PEAK.load(Ordering::Relaxed) - before) as f64 / 1e6;
    let mut rows = Vec::new();
    let mut last = None;
    let mut products = 0;
    for _ in 0..steps {
        let t = Instant::now();
        let r = sim.step(dt)?;
        products += r.thermal.map_or(0, |t| t.products);
        rows.push((t.elapsed().as_secs_f64(), r.seconds.unwrap_or_default()));
        last = Some(r);
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (total, stages) = rows[rows.len() / 2];
    let r = last.expect("at least one step");
    Ok(Measured {
        total,
        stages,
        iterations: (
            r.hydrophobic.map_or(0, |s| s.iterations),
            r.mobility.map_or(0, |s| s.iterations),
        ),
        megabytes,
        points: sim.options().points,
        products: products as f64 / steps as f64,
    })
}

/// The thermal table: each random box without and with the temperature
/// `kbt`, at each knob.
fn thermal(a: &Args, kbt: f64, relaxed: &Checkpoint) {
    println!("| Nb | knob | N | deterministic ms | thermal ms | ratio | mobility solves (1 + Lanczos + drift 2) | MB thermal |");
    println!("| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |");
    let params = Params {
        kbt,
        ..Params::default()
    };
    for &nb in &a.sizes {
        let (conf, b) = configuration(Mode::Box, nb, relaxed);
        for &knob in &a.knobs {
            let o = options(16, knob, a.interactions, a.warm_start);
            let knob = knob.map_or("none".into(), |t| format!("{t:e}"));
            let cold = measure(conf.particles(&b), o, a.steps, a.dt);
            match measure_at(params, conf.particles(&b), o, a.steps, a.dt) {
                Ok(hot) => println!(
                    "| {nb} | {knob} | {} | {:.1} | {:.1} | {:.2} | {:.1} | {:.0} |",
                    hot.points,
                    cold.total * 1e3,
                    hot.total * 1e3,
                    hot.total / cold.total,
                    3.0 + hot.products,
                    hot.megabytes
                ),
                Err(e) => println!(
                    "| {nb} | {knob} | | {:.1} | refused: {e} | | | |",
                    cold.total * 1e3
                ),
            }
        }
    }
}

fn header(first: &str) {
    println!("| {first} | threads | N | step ms | hydrophobic | repulsion | mobility | advance | GMRES its (hyd, mob) | MB | MB closed form |");
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
}

fn row(first: &str, threads: usize, m: &Measured, closed: f64) {
    let ms = |s: f64| s * 1e3;
    println!(
        "| {first} | {threads} | {} | {:.1} | {:.1} | {:.2} | {:.1} | {:.2} | {}, {} | {:.0} | {:.0} |",
        m.points,
        ms(m.total),
        ms(m.stages.hydrophobic),
        ms(m.stages.repulsion),
        ms(m.stages.mobility),
        ms(m.stages.advance),
        m.iterations.0,
        m.iterations.1,
        m.megabytes,
        closed
    );
}

/// The particles of `mode` at about `nb` (the cluster's copies round up).
fn configuration(mode: Mode, nb: usize, relaxed: &Checkpoint) -> (Configuration, Vec<f64>) {
    match mode {
        Mode::Box => {
            let side = (nb as f64 * AREA_PER_PARTICLE).sqrt();
            let c = random_box(nb, side, side, 1.25, 0.5, 1).expect("random box");
            (c, vec![1.0; nb])
        }
        Mode::Cluster => {
            let s = &relaxed.state;
            let cluster = Configuration {
                x: s.x.clone(),
                y: s.y.clone(),
                theta: s.theta.clone(),
                radius: relaxed.radius.clone(),
            };
            let n = cluster.len();
            let copies = nb.div_ceil(n);
            let spacing = (n as f64 * AREA_PER_PARTICLE)
                .sqrt()
                .max(extent(&cluster) + 1.0);
            let c = tiled(&cluster, copies, spacing).expect("tiled clusters");
            let b = (0..copies)
                .flat_map(|_| relaxed.b.iter().copied())
                .collect();
            (c, b)
        }
    }
}

/// Runs `f` on a pool of `threads` threads (with rayon), or here (one).
fn on_threads<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> Option<R> {
    #[cfg(feature = "rayon")]
    {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        Some(pool.install(f))
    }
    #[cfg(not(feature = "rayon"))]
    {
        (threads == 1).then(f)
    }
}

fn options(
    points: usize,
    tolerance: Option<f64>,
    interactions: Interactions,
    warm_start: bool,
) -> Options {
    Options {
        points,
        accuracy: tolerance.map(|tolerance| Accuracy {
            tolerance,
            design_gap: None,
        }),
        interactions,
        warm_start,
        ..Options::default()
    }
}

/// The path `options` take at `nb` particles (what `auto` chose):
/// `scripts/crossover.sh` pairs the rows of the direct and the tree runs by
/// the configuration's name without it.
fn path(options: &Options, nb: usize) -> &'static str {
    if options.interactions.uses_tree(nb, options.gmres.tol) {
        Interactions::Tree.name()
    } else {
        Interactions::Direct.name()
    }
}

/// Area per particle, nm^2: the default scene's area fraction
/// `pi 1.25^2 / 15 = 0.33`.
const AREA_PER_PARTICLE: f64 = 15.0;

fn main() {
    let a = args();
    println!(
        "median of {} steps; memory limit {} GB",
        a.steps, a.memory_limit
    );
    let relaxed = Checkpoint::read(Path::new("benches/data/relaxed_60.toml")).expect("checkpoint");
    if let Some(kbt) = a.kbt {
        thermal(&a, kbt, &relaxed);
        return;
    }
    if a.only.as_deref() != Some("points") {
        header("configuration");
        for &nb in &a.sizes {
            for &mode in &a.modes {
                let (conf, b) = configuration(mode, nb, &relaxed);
                let particles = conf.particles(&b);
                for &knob in &a.knobs {
                    let resolved = options(16, knob, a.interactions, a.warm_start)
                        .resolved(&conf.disks())
                        .expect("options");
                    let name = format!(
                        "{mode:?} {} {} {}",
                        conf.len(),
                        knob.map_or("N = 16".into(), |t| format!("knob {t:e}")),
                        path(&resolved, conf.len())
                    );
                    let closed = Simulation::footprint(
                        &Params::default(),
                        &resolved,
                        &Flow::None,
                        conf.len(),
                    )
                    .expect("footprint")
                    .bytes as f64
                        / 1e6;
                    if closed > a.memory_limit * 1e3 {
                        println!("| {name} | skipped: the simulation would take {:.1} GB (limit {} GB) |", closed / 1e3, a.memory_limit);
                        continue;
                    }
                    for &threads in &a.threads {
                        match on_threads(threads, || measure(particles, options(16, knob, a.interactions, a.warm_start), a.steps, a.dt)) {
                            Some(m) => row(&name, threads, &m, closed),
                            None => println!("| {name} | {threads} | skipped: more than one thread needs --features rayon |"),
                        }
                    }
                }
            }
        }
    }
    if a.only.as_deref() != Some("sizes") {
        let s = &relaxed.state;
        let particles = Particles {
            x: &s.x,
            y: &s.y,
            theta: &s.theta,
            b: &relaxed.b,
            radius: &relaxed.radius,
        };
        println!();
        header("relaxed 60");
        for n in [8, 12, 16, 24, 32, 48, 64] {
            let opts = options(n, None, Interactions::Direct, false);
            let closed = Simulation::footprint(&Params::default(), &opts, &Flow::None, 60)
                .expect("footprint")
                .bytes as f64
                / 1e6;
            row(
                "relaxed 60",
                1,
                &measure(particles, opts, a.steps, a.dt),
                closed,
            );
        }
    }
}
