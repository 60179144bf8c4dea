//! Time per full step (hydrophobic solve and forces, repulsion, mobility,
//! advance) with the stage breakdown, GMRES iterations and the memory a
//! simulation allocates:
//!
//! - random boxes of `Nb = 10, 30, 60, 120, 198, 400` particles (b = 1, gaps
//!   at least 0.5 nm, the default scene's area fraction 0.33) at `N = 16`;
//! - the relaxed 60-particle cluster (`benches/data/relaxed_60.toml`) at
//!   `N = 8 .. 64`.
//!
//! Options are the defaults (GMRES tolerance 1e-13) unless `--tolerance T`
//! asks for the accuracy knob instead. Built with `--features rayon` the
//! stages run on rayon's pool (`RAYON_NUM_THREADS` sets its size).
//!
//! With `--kbt KBT` (thermal noise, issue 16) the boxes are `Nb = 60, 1000`
//! (or `--nb NB`), each stepped without and with the temperature: the time
//! per step of both, their ratio, and the mobility solves a thermal step
//! takes (the deterministic one, the Lanczos square root's products, mean
//! over the steps, and the drift's two).
//!
//! `cargo run --release --example bench_step [-- --steps K] [--tolerance T] [--only boxes|points] [--nb NB] [--kbt KBT]`

use std::alloc::{GlobalAlloc, Layout, System};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use janus::config::random_box::random_box;
use janus::flow::Flow;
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

struct Args {
    steps: usize,
    tolerance: Option<f64>,
    only: Option<String>,
    nb: Option<usize>,
    kbt: Option<f64>,
}

fn args() -> Args {
    let mut a = Args {
        steps: 5,
        tolerance: None,
        only: None,
        nb: None,
        kbt: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let value = it.next().expect("a value after each flag");
        match flag.as_str() {
            "--steps" => a.steps = value.parse().expect("--steps K"),
            "--tolerance" => a.tolerance = Some(value.parse().expect("--tolerance T")),
            "--only" => a.only = Some(value),
            "--nb" => a.nb = Some(value.parse().expect("--nb NB")),
            "--kbt" => a.kbt = Some(value.parse().expect("--kbt KBT")),
            _ => panic!("unknown flag {flag}"),
        }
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

fn measure(particles: Particles, options: Options, steps: usize) -> Measured {
    measure_at(Params::default(), particles, options, steps).expect("step")
}

/// [`measure`] under `params`; a refused step is the error.
fn measure_at(
    params: Params,
    particles: Particles,
    options: Options,
    steps: usize,
) -> Result<Measured, janus::Error> {
    let before = LIVE.load(Ordering::Relaxed);
    PEAK.store(before, Ordering::Relaxed);
    let mut sim = Simulation::new(params, options, Flow::None, particles)?;
    sim.step(0.01)?;
    let megabytes = (PEAK.load(Ordering::Relaxed) - before) as f64 / 1e6;
    let mut rows = Vec::new();
    let mut last = None;
    let mut products = 0;
    for _ in 0..steps {
        let t = Instant::now();
        let r = sim.step(0.01)?;
        rows.push((t.elapsed().as_secs_f64(), r.seconds.unwrap_or_default()));
        products += r.thermal.map_or(0, |t| t.products);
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

/// The thermal table: each box without and with the temperature `kbt`.
fn thermal(a: &Args, kbt: f64) {
    println!("| Nb | N | deterministic ms | thermal ms | ratio | mobility solves (1 + Lanczos + drift 2) | MB thermal |");
    println!("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    for nb in a.nb.map_or(vec![60, 1000], |nb| vec![nb]) {
        let conf = random_box_of(nb);
        let b = vec![1.0; nb];
        let o = options(16, a.tolerance);
        let cold = measure(conf.particles(&b), o, a.steps);
        let params = Params {
            kbt,
            ..Params::default()
        };
        let hot = match measure_at(params, conf.particles(&b), o, a.steps) {
            Ok(hot) => hot,
            Err(e) => {
                println!("| {nb} | | {:.1} | refused: {e} | | | |", cold.total * 1e3);
                continue;
            }
        };
        println!(
            "| {nb} | {} | {:.1} | {:.1} | {:.2} | {:.1} | {:.0} |",
            hot.points,
            cold.total * 1e3,
            hot.total * 1e3,
            hot.total / cold.total,
            3.0 + hot.products,
            hot.megabytes
        );
    }
}

/// The seeded random box of `nb` particles at area fraction 0.33 (gaps at
/// least 0.5 nm).
fn random_box_of(nb: usize) -> janus::config::Configuration {
    let side = (nb as f64 * 15.0).sqrt();
    random_box(nb, side, side, 1.25, 0.5, 1).expect("random box")
}

fn header(first: &str) {
    println!("| {first} | N | step ms | hydrophobic | repulsion | mobility | advance | GMRES its (hyd, mob) | MB |");
    println!("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
}

fn row(first: usize, m: &Measured) {
    let ms = |s: f64| s * 1e3;
    println!(
        "| {first} | {} | {:.1} | {:.1} | {:.2} | {:.1} | {:.2} | {}, {} | {:.0} |",
        m.points,
        ms(m.total),
        ms(m.stages.hydrophobic),
        ms(m.stages.repulsion),
        ms(m.stages.mobility),
        ms(m.stages.advance),
        m.iterations.0,
        m.iterations.1,
        m.megabytes
    );
}

fn options(points: usize, tolerance: Option<f64>) -> Options {
    Options {
        points,
        accuracy: tolerance.map(|tolerance| Accuracy {
            tolerance,
            design_gap: None,
        }),
        ..Options::default()
    }
}

fn main() {
    let a = args();
    let threads = if cfg!(feature = "rayon") {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        1
    };
    let threads = std::env::var("RAYON_NUM_THREADS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(threads);
    println!(
        "{} thread(s), tolerance {}, median of {} steps",
        threads,
        a.tolerance
            .map_or("default (N = 16, GMRES 1e-13)".into(), |t| format!("{t:e}")),
        a.steps
    );
    if let Some(kbt) = a.kbt {
        thermal(&a, kbt);
        return;
    }
    if a.only.as_deref() != Some("points") {
        header("Nb");
        let sizes = a.nb.map_or(vec![10, 30, 60, 120, 198, 400], |nb| vec![nb]);
        for nb in sizes {
            let conf = random_box_of(nb);
            let b = vec![1.0; nb];
            row(
                nb,
                &measure(conf.particles(&b), options(16, a.tolerance), a.steps),
            );
        }
    }
    if a.only.as_deref() != Some("boxes") {
        let cp = Checkpoint::read(Path::new("benches/data/relaxed_60.toml")).expect("checkpoint");
        let s = &cp.state;
        let particles = Particles {
            x: &s.x,
            y: &s.y,
            theta: &s.theta,
            b: &cp.b,
            radius: &cp.radius,
        };
        println!();
        header("relaxed Nb");
        for n in [8, 12, 16, 24, 32, 48, 64] {
            row(60, &measure(particles, options(n, None), a.steps));
        }
    }
}
