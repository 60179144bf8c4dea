//! Scene files (TOML) to [`Scene`]s. Every key is documented in
//! `docs/scenes.md`; an unknown key, a wrong type or a value out of range is
//! an error naming the key, and nothing runs.

use std::path::PathBuf;

use janus::simulation::interactions::Interactions;
use janus::simulation::Effects;
use janus::solve::GmresParams;
use janus::{Accuracy, Params};
use toml::{Table, Value};

use crate::scene::{FlowSpec, Initial, OutputSpec, ParticleSpec, RunSpec, Scene};
use crate::snapshot::{full_height, max_height, MAX_SIDE};
use crate::table::{SceneError, Section};

/// Largest particle count a scene may ask for.
const MAX_PARTICLES: u64 = 100_000;

/// Parses the scene in `text`; `file` names it in errors and gives the
/// default scene name (its stem).
pub fn parse_scene(file: &str, text: &str) -> Result<Scene, SceneError> {
    let root: Table = text
        .parse()
        .map_err(|e| SceneError(crate::syntax::located(file, text, &e)))?;
    let empty = Table::new();
    let top = Section::new(file, "", &root);
    let section = |name: &'static str| -> Result<&Table, SceneError> {
        match root.get(name) {
            None => Ok(&empty),
            Some(Value::Table(t)) => Ok(t),
            Some(v) => Err(top.error(name, format!("expected a table [{name}], found {v}"))),
        }
    };
    let stem = std::path::Path::new(file)
        .file_stem()
        .map_or("scene".into(), |s| s.to_string_lossy().into_owned());
    let (name, given) = match top.string("name")? {
        Some(name) => (name.to_owned(), ""),
        None => (stem, " (the file's stem: give `name`)"),
    };
    if !is_folder_name(&name) {
        return Err(top.error(
            "name",
            format!(
                "must name one folder inside the output folder: not empty, not \".\" or \
                 \"..\", no \"/\", \"\\\", \":\" or control characters, at most \
                 {MAX_NAME_BYTES} bytes; found {name:?}{given}"
            ),
        ));
    }
    top.string("description")?;
    let particles = particles(Section::new(file, "particles", section("particles")?))?;
    let (params, external) = physics(Section::new(file, "physics", section("physics")?))?;
    if !matches!(particles.initial, Initial::Checkpoint { .. }) {
        // the kernel's ranges that join the physics to the particles
        let (physics, p) = (
            Section::new(file, "physics", section("physics")?),
            Section::new(file, "particles", section("particles")?),
        );
        janus::params::screening(params.rho, &[particles.radius])
            .map_err(|e| range_error(&physics, "rho", e))?;
        janus::params::shifts(&[particles.b.unwrap_or(0.0)])
            .map_err(|e| range_error(&p, "b", e))?;
    }
    let effects = effects(Section::new(file, "effects", section("effects")?))?;
    let flow = flow(Section::new(file, "flow", section("flow")?))?;
    let numerics = numerics(Section::new(file, "numerics", section("numerics")?))?;
    let run = run(Section::new(file, "run", section("run")?))?;
    let output = output(Section::new(file, "output", section("output")?))?;
    for key in [
        "particles",
        "physics",
        "effects",
        "flow",
        "numerics",
        "run",
        "output",
    ] {
        top.known(key);
    }
    top.finish()?;
    let needs = |key: &str, effect: &str| {
        SceneError(format!(
            "{file}: [output] {key}: needs [effects] {effect} = true"
        ))
    };
    if output.field && !effects.hydrophobic {
        return Err(needs("field", "hydrophobic"));
    }
    if output.streamlines && !effects.hydrodynamics {
        return Err(needs("streamlines", "hydrodynamics"));
    }
    Ok(Scene {
        name,
        particles,
        params,
        external,
        effects,
        flow,
        points: numerics.points,
        gmres: numerics.gmres,
        accuracy: numerics.accuracy,
        refine: numerics.refine,
        coarsen: numerics.coarsen,
        thermal_seed: numerics.thermal_seed,
        interactions: numerics.interactions,
        warm_start: numerics.warm_start,
        run,
        output,
    })
}

/// Longest scene name, bytes (a file name's limit on common file systems).
const MAX_NAME_BYTES: usize = 255;

/// Whether `name` names one folder inside another on every common file
/// system: `out/<name>` cannot escape `out/` (no `..`, no separators, not
/// absolute, no drive), and holds no NUL or other control character.
fn is_folder_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= MAX_NAME_BYTES
        && name != "."
        && name != ".."
        && !name.contains(['/', '\\', ':'])
        && !name.chars().any(char::is_control)
}

fn count(s: &Section, key: &'static str) -> Result<usize, SceneError> {
    Ok(s.integer(key, None, 1, MAX_PARTICLES)? as usize)
}

fn particles(s: Section) -> Result<ParticleSpec, SceneError> {
    let kinds = ["random_box", "vesicle", "lattice", "list", "checkpoint"];
    let kind = s.choice("kind", &kinds, None)?;
    let initial = match kind {
        "random_box" => Initial::RandomBox {
            count: count(&s, "count")?,
            width: s.positive("width", None)?,
            height: s.positive("height", None)?,
            min_gap: s.positive("min_gap", Some(0.5))?,
            seed: s.integer("seed", Some(1), 0, i64::MAX as u64)?,
        },
        "vesicle" => {
            let center = s.numbers("center")?.unwrap_or(vec![0.0, 0.0]);
            let center: [f64; 2] = center
                .try_into()
                .map_err(|_| s.error("center", "expected two numbers [x, y]"))?;
            let gap = s.positive("gap", Some(0.5))?;
            let jitter = s.number("jitter")?.unwrap_or(0.0);
            if !(0.0..0.5 * gap).contains(&jitter) {
                let what = format!(
                    "must be in [0, gap / 2) = [0, {}), found {jitter}",
                    0.5 * gap
                );
                return Err(s.error("jitter", what));
            }
            Initial::Vesicle {
                count: s.integer("count", None, 6, MAX_PARTICLES)? as usize,
                gap,
                center,
                jitter,
                seed: s.integer("seed", Some(1), 0, i64::MAX as u64)?,
            }
        }
        "lattice" => Initial::Lattice {
            nx: count(&s, "nx")?,
            ny: count(&s, "ny")?,
            spacing: s.positive("spacing", None)?,
            theta: s.finite("theta", 0.0)?,
            alternate: s.boolean("alternate", false)?,
        },
        "list" => {
            let need = |key: &'static str| {
                s.numbers(key)?
                    .ok_or_else(|| s.error(key, "missing (expected an array of numbers)"))
            };
            let (x, y, theta) = (need("x")?, need("y")?, need("theta")?);
            if x.is_empty() {
                return Err(s.error("x", "needs at least one particle"));
            }
            for (key, v) in [("y", &y), ("theta", &theta)] {
                if v.len() != x.len() {
                    return Err(s.error(key, format!("has {} entries, x has {}", v.len(), x.len())));
                }
            }
            Initial::List { x, y, theta }
        }
        _ => Initial::Checkpoint {
            path: PathBuf::from(
                s.string("path")?
                    .ok_or_else(|| s.error("path", "missing (expected a file name)"))?,
            ),
        },
    };
    let b = match (kind, s.number("b")?) {
        (_, Some(b)) if !b.is_finite() => return Err(s.error("b", "must be finite")),
        ("checkpoint", b) => b,
        (_, b) => Some(b.ok_or_else(|| s.error("b", "missing (expected a number)"))?),
    };
    let radius = match kind {
        "checkpoint" => janus::params::PAPER_RADIUS,
        _ => s.positive("radius", Some(janus::params::PAPER_RADIUS))?,
    };
    if let Initial::Lattice { spacing, .. } = initial {
        if spacing <= 2.0 * radius {
            let what = format!("must exceed 2 radius = {}, found {spacing}", 2.0 * radius);
            return Err(s.error("spacing", what));
        }
    }
    let recenter = s.boolean("recenter", false)?;
    s.finish()?;
    Ok(ParticleSpec {
        initial,
        b,
        radius,
        recenter,
    })
}

/// The physical parameters and the constant external force and torque.
fn physics(s: Section) -> Result<(Params, [f64; 3]), SceneError> {
    let d = Params::default();
    let modulus = s.finite("M", d.repulsion_modulus)?;
    if modulus < 0.0 {
        return Err(s.error("M", format!("must be >= 0, found {modulus}")));
    }
    let p = Params {
        rho: s.positive("rho", Some(d.rho))?,
        gamma: s.positive("gamma", Some(d.gamma))?,
        repulsion_modulus: modulus,
        repulsion_distance: s.positive("rho0", Some(d.repulsion_distance))?,
        mu: s.positive("mu", Some(d.mu))?,
        kbt: s.finite("kbt", d.kbt)?,
        contact_gap: s.finite("contact_gap", d.contact_gap)?,
    };
    p.validate().map_err(|e| {
        let key = match e {
            janus::Error::OutOfRange {
                what: "repulsion_modulus",
                ..
            } => "M",
            janus::Error::OutOfRange {
                what: "repulsion_distance",
                ..
            } => "rho0",
            janus::Error::OutOfRange { what, .. } => what,
            _ => "",
        };
        range_error(&s, key, e)
    })?;
    let external = [
        s.finite("external_fx", 0.0)?,
        s.finite("external_fy", 0.0)?,
        s.finite("external_torque", 0.0)?,
    ];
    let checks = [
        janus::external::check_force("external_fx", external[0]),
        janus::external::check_force("external_fy", external[1]),
        janus::external::check_torque("external_torque", external[2]),
    ];
    for (key, check) in ["external_fx", "external_fy", "external_torque"]
        .iter()
        .zip(checks)
    {
        check.map_err(|e| range_error(&s, key, e))?;
    }
    s.finish()?;
    Ok((p, external))
}

/// The kernel's range error `e` as an error about `key` of section `s`.
fn range_error(s: &Section, key: &str, e: janus::Error) -> SceneError {
    match e {
        janus::Error::OutOfRange {
            what, value, range, ..
        } if what == key => s.error(key, format!("must lie in {range}, found {value:e}")),
        janus::Error::OutOfRange {
            what, value, range, ..
        } => s.error(key, format!("{what} must lie in {range}, found {value:e}")),
        e => s.error(key, e),
    }
}

fn effects(s: Section) -> Result<Effects, SceneError> {
    let e = Effects {
        hydrophobic: s.boolean("hydrophobic", true)?,
        repulsion: s.boolean("repulsion", true)?,
        hydrodynamics: s.boolean("hydrodynamics", true)?,
    };
    s.finish()?;
    Ok(e)
}

fn flow(s: Section) -> Result<FlowSpec, SceneError> {
    let f = match s.choice("kind", &["none", "shear", "taylor_green"], Some("none"))? {
        "none" => FlowSpec::None,
        "shear" => FlowSpec::Shear {
            rate: s.required_finite("rate")?,
        },
        _ => FlowSpec::TaylorGreen {
            amplitude: s.required_finite("amplitude")?,
            length: s.positive("length", Some(2.0))?,
        },
    };
    crate::setup::kernel_flow(f).validate().map_err(|e| {
        let key = match e {
            janus::Error::OutOfRange {
                what: "shear rate", ..
            } => "rate",
            janus::Error::OutOfRange {
                what: "Taylor-Green amplitude",
                ..
            } => "amplitude",
            _ => "length",
        };
        range_error(&s, key, e)
    })?;
    s.finish()?;
    Ok(f)
}

/// The keys of `[numerics]`, read.
struct Numerics {
    points: usize,
    gmres: GmresParams,
    accuracy: Option<Accuracy>,
    refine: bool,
    coarsen: bool,
    thermal_seed: u64,
    interactions: Interactions,
    warm_start: bool,
}

/// `[numerics]`: the points, GMRES parameters, the accuracy knob (with
/// `tolerance`, `points` and `gmres_tol` are chosen by the kernel and may
/// not be given), whether the knob's points follow closing pairs
/// (`refine`, needs `tolerance`) and open again (`coarsen`, needs `refine`),
/// the thermal seed, the interaction path
/// (`interactions`: "direct", "tree" or "auto") and the warm start
/// (`warm_start`).
fn numerics(s: Section) -> Result<Numerics, SceneError> {
    let d = GmresParams::default();
    let accuracy = match s.number("tolerance")? {
        None => {
            for key in ["design_gap", "refine", "coarsen"] {
                if s.has(key) {
                    return Err(s.error(key, "needs `tolerance`"));
                }
            }
            None
        }
        Some(tolerance) => {
            if !(tolerance > 0.0 && tolerance < 1.0) {
                return Err(s.error(
                    "tolerance",
                    format!("must lie in (0, 1), found {tolerance}"),
                ));
            }
            for key in ["points", "gmres_tol"] {
                if s.has(key) {
                    return Err(s.error(key, "conflicts with `tolerance`, which picks it"));
                }
            }
            let design_gap = match s.number("design_gap")? {
                None => None,
                Some(_) => Some(s.positive("design_gap", None)?),
            };
            Some(Accuracy {
                tolerance,
                design_gap,
            })
        }
    };
    let points = s.integer(
        "points",
        Some(16),
        8,
        janus::geometry::fourier::MAX_POINTS as u64,
    )?;
    if !points.is_multiple_of(2) {
        return Err(s.error("points", format!("must be even, found {points}")));
    }
    let tol = s.positive("gmres_tol", Some(d.tol))?;
    if tol >= 1.0 {
        return Err(s.error("gmres_tol", format!("must be below 1, found {tol}")));
    }
    let gmres = GmresParams {
        tol,
        restart: s.integer("restart", Some(d.restart as u64), 1, 10_000)? as usize,
        max_iters: s.integer("max_iters", Some(d.max_iters as u64), 1, 10_000_000)? as usize,
    };
    let refine = s.boolean("refine", false)?;
    let coarsen = s.boolean("coarsen", false)?;
    if coarsen && !refine {
        return Err(s.error("coarsen", "needs `refine = true`"));
    }
    let seed = janus::simulation::DEFAULT_THERMAL_SEED;
    let thermal_seed = s.integer("thermal_seed", Some(seed), 0, i64::MAX as u64)?;
    let paths = [Interactions::Direct, Interactions::Tree, Interactions::Auto];
    let names = paths.map(Interactions::name);
    let chosen = s.choice("interactions", &names, Some(Interactions::Auto.name()))?;
    // `choice` returned one of the names.
    let interactions = paths
        .into_iter()
        .find(|p| p.name() == chosen)
        .unwrap_or_default();
    let warm_start = s.boolean("warm_start", false)?;
    s.finish()?;
    Ok(Numerics {
        points: points as usize,
        gmres,
        accuracy,
        refine,
        coarsen,
        thermal_seed,
        interactions,
        warm_start,
    })
}

fn run(s: Section) -> Result<RunSpec, SceneError> {
    let dt = s.positive("dt", Some(0.2))?;
    if !(janus::step::TIME_STEPS.0..=janus::step::TIME_STEPS.1).contains(&dt) {
        let range = janus::step::TIME_STEP_RANGE;
        return Err(s.error("dt", format!("must lie in {range}, found {dt:e}")));
    }
    let steps = match (s.number("steps")?, s.number("t_end")?) {
        (Some(_), Some(_)) => return Err(s.error("t_end", "give either steps or t_end, not both")),
        (None, None) => return Err(s.error("steps", "missing (give steps or t_end)")),
        (Some(_), None) => s.integer("steps", None, 1, u32::MAX as u64)?,
        (None, Some(_)) => {
            let t_end = s.positive("t_end", None)?;
            let steps = (t_end / dt).round();
            if steps < 1.0 || steps > u32::MAX as f64 {
                return Err(s.error("t_end", format!("gives {steps} steps of dt = {dt}")));
            }
            steps as u64
        }
    };
    s.finish()?;
    Ok(RunSpec { dt, steps })
}

fn output(s: Section) -> Result<OutputSpec, SceneError> {
    let view = match s.numbers("view")? {
        None => None,
        Some(v) => {
            let v: [f64; 4] = v
                .try_into()
                .map_err(|_| s.error("view", "expected four numbers [xmin, xmax, ymin, ymax]"))?;
            if !(v[0] < v[1] && v[2] < v[3]) {
                return Err(s.error("view", "needs xmin < xmax and ymin < ymax"));
            }
            Some(v)
        }
    };
    let o = OutputSpec {
        dir: s.string("dir")?.map(PathBuf::from),
        every: s.integer("every", Some(10), 1, u32::MAX as u64)?,
        snapshots: s.integer("snapshots", Some(0), 0, u32::MAX as u64)?,
        field: s.boolean("field", false)?,
        streamlines: s.boolean("streamlines", false)?,
        vesicle: s.boolean("vesicle", false)?,
        width: s.integer("width", Some(640), 64, MAX_SIDE as u64)? as usize,
        view,
    };
    if let Some(v) = &o.view {
        let height = full_height(o.width, v);
        if height > max_height(o.width) as f64 {
            let what = format!(
                "a picture {} pixels wide would be {height:.0} tall, more than the {} at most: \
                 a view at most 4 times as tall as it is wide, or a smaller width",
                o.width,
                max_height(o.width)
            );
            return Err(s.error("view", what));
        }
    }
    s.finish()?;
    Ok(o)
}
