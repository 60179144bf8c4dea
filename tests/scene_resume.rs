//! Resume: running 200 steps equals running 100, stopping, and resuming from
//! the checkpoint for 100 more, bit for bit (state, AB2 history, series).

use std::path::Path;

use janus_scene::checkpoint::Checkpoint;
use janus_scene::parse::parse_scene;
use janus_scene::run::{run, Job};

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

fn job(steps: u64, out: &Path, resume: Option<Checkpoint>) -> Job {
    let mut scene = parse_scene("resume.toml", SCENE).unwrap();
    scene.run.steps = steps;
    Job {
        scene,
        scene_file: "resume.toml".into(),
        scene_text: SCENE.into(),
        out: out.to_path_buf(),
        resume,
        quiet: true,
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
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
    let resumed = run(&job(200, &split, Some(checkpoint))).unwrap();

    let (a, b) = (&full.checkpoint.state, &resumed.checkpoint.state);
    assert_eq!(b.steps, 200);
    assert_eq!(a.time.to_bits(), b.time.to_bits());
    for (u, v) in [(&a.x, &b.x), (&a.y, &b.y), (&a.theta, &b.theta)] {
        assert_eq!(bits(u), bits(v));
    }
    let (pa, pb) = (a.previous.as_ref().unwrap(), b.previous.as_ref().unwrap());
    for (u, v) in [(&pa.vx, &pb.vx), (&pa.vy, &pb.vy), (&pa.omega, &pb.omega)] {
        assert_eq!(bits(u), bits(v));
    }
    // the series continues the earlier one: same rows, same values
    // (the wall-clock column aside)
    let strip = |rows: &[janus_scene::series::Row]| {
        rows.iter()
            .map(|r| janus_scene::series::Row {
                step_seconds: None,
                ..*r
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(resumed.rows.len(), 9);
    assert_eq!(strip(&full.rows), strip(&resumed.rows));
    // and the run moved: the test compares something
    assert_ne!(bits(&a.x), bits(&full.checkpoint.reference_x));
    let _ = std::fs::remove_dir_all(&tmp);
}
