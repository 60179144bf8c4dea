//! Resume: running 200 steps equals running 100, stopping, and resuming from
//! the checkpoint for 100 more, bit for bit (state, AB2 history, series);
//! likewise across the accuracy knob's refinements of the points, and with
//! external forces (`[physics] external_*`, saved in the checkpoint), and
//! with thermal noise (`[physics] kbt`, `[numerics] thermal_seed`: the
//! stream is a function of the seed, in the checkpoint's scene text, and the
//! step count, in its state).

use std::path::Path;

use janus::State;
use janus_scene::checkpoint::Checkpoint;
use janus_scene::parse::parse_scene;
use janus_scene::run::{run, Job};
use janus_scene::series::Row;

const SCENE: &str = r#"
name = "resume"
[particles]
kind = "random_box"
count = 5
width = 11.0
height = 11.0
seed = 9
b = 2.0
[flow]
kind = "taylor_green"
amplitude = 0.1
length = 2.0
[run]
steps = 200
[output]
every = 25
snapshots = 0
"#;

/// Two particles attracting without steric repulsion: the gap closes from
/// 0.2 nm and the knob refines the points every few steps.
const CLOSING: &str = r#"
name = "closing"
[particles]
kind = "list"
x = [0.0, 2.7]
y = [0.0, 0.0]
theta = [0.0, 3.141592653589793]
b = 1.0
[physics]
M = 0.0
[run]
steps = 40
[output]
every = 5
snapshots = 0
[numerics]
tolerance = 1e-3
refine = true
"#;

fn job(steps: u64, out: &Path, resume: Option<Checkpoint>) -> Job {
    job_of(SCENE, steps, out, resume)
}

fn job_of(text: &str, steps: u64, out: &Path, resume: Option<Checkpoint>) -> Job {
    let mut scene = parse_scene("resume.toml", text).unwrap();
    scene.run.steps = steps;
    Job {
        scene,
        scene_file: "resume.toml".into(),
        scene_text: text.into(),
        out: out.to_path_buf(),
        resume,
        quiet: true,
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn assert_same_states(a: &State, b: &State) {
    assert_eq!(a.time.to_bits(), b.time.to_bits());
    for (u, v) in [(&a.x, &b.x), (&a.y, &b.y), (&a.theta, &b.theta)] {
        assert_eq!(bits(u), bits(v));
    }
    let (pa, pb) = (a.previous.as_ref().unwrap(), b.previous.as_ref().unwrap());
    for (u, v) in [(&pa.vx, &pb.vx), (&pa.vy, &pb.vy), (&pa.omega, &pb.omega)] {
        assert_eq!(bits(u), bits(v));
    }
}

/// The rows without the wall-clock column.
fn strip(rows: &[Row]) -> Vec<Row> {
    rows.iter()
        .map(|r| Row {
            step_seconds: None,
            ..*r
        })
        .collect()
}

#[test]
fn two_hundred_steps_equal_one_hundred_and_a_resume() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-resume-{}", std::process::id()));
    let (straight, split) = (tmp.join("straight"), tmp.join("split"));
    let _ = std::fs::remove_dir_all(&tmp);

    let full = run(&job(200, &straight, None)).unwrap();
    let half = run(&job(100, &split, None)).unwrap();
    assert_eq!(half.checkpoint.state.steps, 100);
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    assert_eq!(checkpoint, half.checkpoint);
    // a file of an interrupted run after the checkpoint goes; those before stay
    let stale = split.join("particles/step_0000190.csv");
    std::fs::write(&stale, "interrupted").unwrap();
    // and its trajectory frames after the checkpoint (the straight run's)
    let trajectory = std::fs::read_to_string(straight.join("trajectory.xyz")).unwrap();
    let comment = trajectory.find(" Step=125 ").unwrap();
    let comment = trajectory[..comment].rfind('\n').unwrap();
    let after = &trajectory[trajectory[..comment].rfind('\n').unwrap() + 1..];
    assert!(after.starts_with("5\n") && after.contains(" Step=200 "));
    let own = std::fs::read_to_string(split.join("trajectory.xyz")).unwrap();
    std::fs::write(split.join("trajectory.xyz"), own + after).unwrap();
    let resumed = run(&job(200, &split, Some(checkpoint))).unwrap();
    assert!(!stale.exists());
    assert!(split.join("particles/step_0000050.csv").exists());
    // the trajectory is the uninterrupted run's, byte for byte
    let split_trajectory = std::fs::read_to_string(split.join("trajectory.xyz")).unwrap();
    assert_eq!(split_trajectory.matches("Properties=").count(), 9);
    assert!(
        split_trajectory == trajectory,
        "the resumed trajectory differs"
    );

    let (a, b) = (&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(b.steps, 200);
    assert_same_states(a, b);
    // the series continues the earlier one: same rows, same values
    // (the wall-clock column aside)
    assert_eq!(resumed.rows.len(), 9);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    // and the run moved: the test compares something
    assert_ne!(bits(&a.x), bits(&full.checkpoint.reference_x));
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn a_resume_continues_at_the_refined_points() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-refine-{}", std::process::id()));
    let (straight, split) = (tmp.join("straight"), tmp.join("split"));
    let _ = std::fs::remove_dir_all(&tmp);

    let full = run(&job_of(CLOSING, 40, &straight, None)).unwrap();
    let half = run(&job_of(CLOSING, 20, &split, None)).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    assert_eq!(checkpoint, half.checkpoint);
    let refined_gap = checkpoint.design_gap.expect("refined by step 20");
    let resumed = run(&job_of(CLOSING, 40, &split, Some(checkpoint))).unwrap();
    assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    // the points grew in both halves, and every row is within the tolerance
    let points: Vec<usize> = full.rows.iter().map(|r| r.points).collect();
    let at = |step| full.rows.iter().find(|r| r.step == step).unwrap().points;
    assert!(at(0) < at(20) && at(20) < at(40), "{points:?}");
    assert!(full.rows.iter().all(|r| r.predicted_error <= 1e-3));
    assert!(resumed.checkpoint.design_gap.unwrap() < refined_gap);
    let _ = std::fs::remove_dir_all(&tmp);
}

/// Two particles pushed apart by a strong repulsion from 0.01 nm: with
/// `coarsen` the knob lowers the points as the gap opens.
const OPENING: &str = r#"
name = "opening"
[particles]
kind = "list"
x = [0.0, 2.52]
y = [0.0, 0.0]
theta = [0.0, 0.0]
b = 1.0
[physics]
M = 20.0
rho0 = 1.0
[run]
dt = 0.02
steps = 40
[output]
every = 5
snapshots = 0
[numerics]
tolerance = 1e-3
refine = true
coarsen = true
"#;

#[test]
fn a_resume_continues_at_the_coarsened_points() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-coarsen-{}", std::process::id()));
    let (straight, split) = (tmp.join("straight"), tmp.join("split"));
    let _ = std::fs::remove_dir_all(&tmp);

    let full = run(&job_of(OPENING, 40, &straight, None)).unwrap();
    let half = run(&job_of(OPENING, 20, &split, None)).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    assert_eq!(checkpoint, half.checkpoint);
    let coarsened_gap = checkpoint.design_gap.expect("coarsened by step 20");
    assert_eq!(checkpoint.points, Some(half.rows.last().unwrap().points));
    // a checkpoint written before the points were kept resumes the same
    let older = tmp.join("older");
    run(&job_of(OPENING, 20, &older, None)).unwrap();
    let without_points = Checkpoint {
        points: None,
        ..checkpoint.clone()
    };
    let from_older = run(&job_of(OPENING, 40, &older, Some(without_points))).unwrap();
    assert_same_states(&full.checkpoint.state, &from_older.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&from_older.rows));
    let resumed = run(&job_of(OPENING, 40, &split, Some(checkpoint))).unwrap();
    assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    // the points fell in both halves, and every row is within the tolerance
    let points: Vec<usize> = full.rows.iter().map(|r| r.points).collect();
    println!("points {points:?}");
    let at = |step| full.rows.iter().find(|r| r.step == step).unwrap().points;
    assert!(at(0) > at(20) && at(20) > at(40), "{points:?}");
    assert!(full.rows.iter().all(|r| r.predicted_error <= 1e-3));
    assert!(resumed.checkpoint.design_gap.unwrap() > coarsened_gap);
    // without `coarsen` the same scene keeps the points it started with
    let kept = OPENING.replace("coarsen = true", "");
    let refined = run(&job_of(&kept, 40, &tmp.join("refine"), None)).unwrap();
    assert!(refined.rows.iter().all(|r| r.points == at(0)));
    let _ = std::fs::remove_dir_all(&tmp);
}

/// A coarsening run resumed from a checkpoint written before its first
/// rebuild: its points are still those of the reference configuration,
/// though the pair has opened since (0.020 nm needs N = 96 at 1e-3, 0.021
/// nm 94, a coarsening about 0.044 nm), and the resume continues at them.
#[test]
fn a_coarsening_run_resumes_before_its_first_rebuild() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-unbuilt-{}", std::process::id()));
    let (straight, split) = (tmp.join("straight"), tmp.join("split"));
    let _ = std::fs::remove_dir_all(&tmp);
    let slowly = OPENING
        .replace("dt = 0.02", "dt = 0.0005")
        .replace("every = 5", "every = 2");
    let full = run(&job_of(&slowly, 8, &straight, None)).unwrap();
    let half = run(&job_of(&slowly, 4, &split, None)).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    assert_eq!(checkpoint, half.checkpoint);
    let gaps: Vec<_> = full
        .rows
        .iter()
        .map(|r| (r.step, r.closest_gap, r.points))
        .collect();
    // no rebuild in the whole run: the points of the start throughout
    assert_eq!(checkpoint.design_gap, None);
    assert_eq!(full.checkpoint.design_gap, None);
    assert!(full.rows.iter().all(|r| r.points == full.rows[0].points));
    // though the checkpoint's positions would need other points
    let at_checkpoint = janus::accuracy::resolve(
        &janus::Accuracy::of(1e-3),
        &janus::geometry::Disks {
            x: &checkpoint.state.x,
            y: &checkpoint.state.y,
            theta: &checkpoint.state.theta,
            radius: &checkpoint.radius,
        },
    )
    .unwrap();
    assert_ne!(at_checkpoint.points, full.rows[0].points, "{gaps:?}");
    let resumed = run(&job_of(&slowly, 8, &split, Some(checkpoint))).unwrap();
    assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    // the same scene refining only (no rebuild either) resumes right too
    let refining = slowly.replace("coarsen = true", "");
    let (straight, split) = (tmp.join("straight_refine"), tmp.join("split_refine"));
    let full = run(&job_of(&refining, 8, &straight, None)).unwrap();
    run(&job_of(&refining, 4, &split, None)).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    assert_eq!(checkpoint.design_gap, None);
    let resumed = run(&job_of(&refining, 8, &split, Some(checkpoint))).unwrap();
    assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn a_series_of_another_format_stops_the_resume() {
    let dir = std::env::temp_dir().join(format!("janus-scene-format-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    run(&job_of(CLOSING, 10, &dir, None)).unwrap();
    let checkpoint = Checkpoint::read(&dir.join("checkpoint.toml")).unwrap();
    std::fs::write(dir.join("series.csv"), "step,t,F\n0,0,1\n").unwrap();
    let e = run(&job_of(CLOSING, 20, &dir, Some(checkpoint))).unwrap_err();
    assert!(
        e.contains("series.csv: not a series of this runner's format"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// An interrupted run's folder: a series whose last row (after the
/// checkpoint) was cut short, and temporary files of writes cut short. The
/// resume reads the rows up to the checkpoint, removes the temporaries and
/// continues bit for bit; a series cut before the checkpoint's row is a
/// clear error.
#[test]
fn an_interrupted_folder_resumes() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-cut-{}", std::process::id()));
    let (straight, split) = (tmp.join("straight"), tmp.join("split"));
    let _ = std::fs::remove_dir_all(&tmp);
    let full = run(&job_of(CLOSING, 20, &straight, None)).unwrap();
    run(&job_of(CLOSING, 10, &split, None)).unwrap();
    let series = split.join("series.csv");
    let whole = std::fs::read_to_string(&series).unwrap();
    let straight_csv = std::fs::read_to_string(straight.join("series.csv")).unwrap();
    let row_15 = straight_csv.lines().find(|l| l.starts_with("15,")).unwrap();
    std::fs::write(&series, format!("{whole}{}", &row_15[..20])).unwrap();
    let strays = [
        split.join(".series.csv.tmp"),
        split.join(".checkpoint.toml.tmp"),
        split.join("particles/.step_0000015.csv.tmp"),
    ];
    for stray in &strays {
        std::fs::write(stray, "cut").unwrap();
    }
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    let resumed = run(&job_of(CLOSING, 20, &split, Some(checkpoint.clone()))).unwrap();
    assert!(strays.iter().all(|s| !s.exists()));
    assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));

    // a series cut before the checkpoint's row
    let cut = whole.lines().take(2).collect::<Vec<_>>().join("\n");
    std::fs::write(&series, cut).unwrap();
    let e = run(&job_of(CLOSING, 20, &split, Some(checkpoint))).unwrap_err();
    assert!(
        e.contains("series.csv: it ends at step 0, before the checkpoint's step 10")
            && e.contains("remove it"),
        "{e}"
    );

    // a series that is not a regular file (a FIFO would block a plain read)
    std::fs::remove_file(&series).unwrap();
    std::fs::create_dir(&series).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    let e = run(&job_of(CLOSING, 20, &split, Some(checkpoint))).unwrap_err();
    assert!(
        e.contains("series.csv: a directory, not a regular file") && e.contains("remove it"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

/// With a constant external force and torque: a resume continues bit for
/// bit, the checkpoint holds them, and they moved the particles.
#[test]
fn a_resume_with_external_forces_continues_bit_for_bit() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-external-{}", std::process::id()));
    let (straight, split, plain) = (tmp.join("straight"), tmp.join("split"), tmp.join("plain"));
    let _ = std::fs::remove_dir_all(&tmp);
    let text = SCENE.replace(
        "[flow]",
        "[physics]\nexternal_fx = 0.25\nexternal_fy = -0.5\nexternal_torque = 0.125\n[flow]",
    );
    let full = run(&job_of(&text, 50, &straight, None)).unwrap();
    let half = run(&job_of(&text, 25, &split, None)).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    let external = checkpoint.state.external.as_ref().unwrap();
    assert!(external.fx.iter().all(|&f| f == 0.25) && external.torque[4] == 0.125);
    assert_eq!(checkpoint, half.checkpoint);
    let resumed = run(&job_of(&text, 50, &split, Some(checkpoint))).unwrap();
    assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    let without = run(&job(50, &plain, None)).unwrap();
    assert_eq!(without.checkpoint.state.external, None);
    assert_ne!(
        bits(&without.checkpoint.state.x),
        bits(&full.checkpoint.state.x)
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn a_thermal_resume_continues_bit_for_bit() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-thermal-{}", std::process::id()));
    let (straight, split, other) = (tmp.join("straight"), tmp.join("split"), tmp.join("other"));
    let _ = std::fs::remove_dir_all(&tmp);
    let hot = |seed: u64| {
        SCENE
            .replace("[flow]", "[physics]\nkbt = 4.11\n[flow]")
            .replace("[run]\nsteps = 200", "[run]\ndt = 0.05\nsteps = 200")
            + &format!("[numerics]\nthermal_seed = {seed}\n")
    };
    let text = hot(5);
    let full = run(&job_of(&text, 50, &straight, None)).unwrap();
    let half = run(&job_of(&text, 25, &split, None)).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    assert!(checkpoint.scene_text.contains("thermal_seed = 5"));
    assert_eq!(checkpoint.state.steps, 25);
    assert_eq!(checkpoint, half.checkpoint);
    let resumed = run(&job_of(&text, 50, &split, Some(checkpoint))).unwrap();
    assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    // Another seed, another run.
    let reseeded = run(&job_of(&hot(6), 50, &other, None)).unwrap();
    assert_ne!(
        bits(&reseeded.checkpoint.state.x),
        bits(&full.checkpoint.state.x)
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

/// Through the tree (`[numerics] interactions = "tree"`, a box of 40 with
/// far pairs on both solves): a resume continues bit for bit, and the tree
/// path was the one taken (its results are not the direct path's bits).
#[test]
fn a_resume_through_the_tree_continues_bit_for_bit() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-tree-{}", std::process::id()));
    let (straight, split, direct) = (tmp.join("straight"), tmp.join("split"), tmp.join("direct"));
    let _ = std::fs::remove_dir_all(&tmp);
    let boxed = |interactions: &str| {
        SCENE
            .replace("count = 5", "count = 40")
            .replace("width = 11.0\nheight = 11.0", "width = 24.5\nheight = 24.5")
            .replace("every = 25", "every = 5")
            + &format!("[numerics]\ntolerance = 1e-2\ninteractions = \"{interactions}\"\n")
    };
    let text = boxed("tree");
    let full = run(&job_of(&text, 10, &straight, None)).unwrap();
    let half = run(&job_of(&text, 5, &split, None)).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    assert!(checkpoint.scene_text.contains("interactions = \"tree\""));
    assert_eq!(checkpoint, half.checkpoint);
    let resumed = run(&job_of(&text, 10, &split, Some(checkpoint))).unwrap();
    assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    let reference = run(&job_of(&boxed("direct"), 10, &direct, None)).unwrap();
    assert_ne!(
        bits(&reference.checkpoint.state.x),
        bits(&full.checkpoint.state.x)
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

/// With the warm start (`[numerics] warm_start = true`): the checkpoint keeps
/// the solutions the next step's solves start from (`[guess]`), and a resume
/// continues bit for bit, also across the knob's refinements (which rebuild
/// the solves and drop the guesses); without them the resumed run would
/// start cold and differ in the last bits.
#[test]
fn a_warm_resume_continues_bit_for_bit() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-warm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let warm = |text: &str| match text.contains("[numerics]") {
        true => text.replace("[numerics]", "[numerics]\nwarm_start = true"),
        false => format!("{text}[numerics]\nwarm_start = true\n"),
    };
    // every output step recorded (`every = 1`): the resumed series, GMRES
    // iterations included, is the uninterrupted one's
    let each = |text: String| {
        text.replace("every = 25", "every = 1")
            .replace("every = 5", "every = 1")
    };
    for (name, text, steps) in [
        ("box", each(warm(SCENE)), 50),
        ("closing", each(warm(CLOSING)), 20),
    ] {
        let (straight, split) = (
            tmp.join(name).join("straight"),
            tmp.join(name).join("split"),
        );
        let full = run(&job_of(&text, steps, &straight, None)).unwrap();
        let half = run(&job_of(&text, steps / 2, &split, None)).unwrap();
        let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
        assert_eq!(checkpoint, half.checkpoint);
        assert!(
            checkpoint.guess.hydrophobic.is_some() && checkpoint.guess.mobility.is_some(),
            "{name}: the guesses are kept"
        );
        let cold = Checkpoint {
            guess: Default::default(),
            ..checkpoint.clone()
        };
        let resumed = run(&job_of(&text, steps, &split, Some(checkpoint))).unwrap();
        assert_same_states(&full.checkpoint.state, &resumed.checkpoint.state);
        assert_eq!(strip(&full.rows), strip(&resumed.rows), "{name}");
        let restarted = run(&job_of(
            &text,
            steps,
            &tmp.join(name).join("cold"),
            Some(cold),
        ))
        .unwrap();
        assert_ne!(
            bits(&restarted.checkpoint.state.x),
            bits(&full.checkpoint.state.x),
            "{name}: the guesses make a difference"
        );
    }
    // A scene resumed with the warm start turned off ignores the guesses
    // and starts cold.
    let (text, steps) = (warm(SCENE), 50);
    let split = tmp.join("off").join("split");
    run(&job_of(&text, steps / 2, &split, None)).unwrap();
    let checkpoint = Checkpoint::read(&split.join("checkpoint.toml")).unwrap();
    assert!(checkpoint.guess.hydrophobic.is_some());
    let off = text.replace("warm_start = true", "warm_start = false");
    let resumed = run(&job_of(&off, steps, &split, Some(checkpoint))).unwrap();
    assert_eq!(resumed.checkpoint.guess, Default::default());
    let _ = std::fs::remove_dir_all(&tmp);
}
