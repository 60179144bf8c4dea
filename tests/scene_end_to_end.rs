//! A short scene end to end through the runner: every output file exists and
//! holds what `docs/scenes.md` says.

use std::path::{Path, PathBuf};

use janus_scene::checkpoint::Checkpoint;
use janus_scene::parse::parse_scene;
use janus_scene::plot::{HEIGHT, WIDTH};
use janus_scene::run::{run, Job};
use janus_scene::series::{from_csv, COLUMNS};

const SCENE: &str = r#"
name = "e2e"
[particles]
kind = "random_box"
count = 6
width = 12.0
height = 12.0
seed = 3
b = 1.0
[flow]
kind = "shear"
rate = 0.05
[run]
dt = 0.2
steps = 20
[output]
every = 5
snapshots = 10
field = true
streamlines = true
width = 320
"#;

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("janus-scene-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Width and height from a PNG's IHDR, after checking the signature.
fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", path.display());
    assert_eq!(&bytes[12..16], b"IHDR");
    assert_eq!(&bytes[bytes.len() - 8..bytes.len() - 4], b"IEND");
    let be = |k: usize| u32::from_be_bytes(bytes[k..k + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn short_scene_writes_every_output() {
    let out = temp_dir("e2e");
    // an earlier, longer run's files: its per-step files go, others stay
    for (sub, file) in [
        ("particles", "step_0000040.csv"),
        ("snapshots", "step_0000040.png"),
        ("particles", "notes.txt"),
    ] {
        std::fs::create_dir_all(out.join(sub)).unwrap();
        std::fs::write(out.join(sub).join(file), "earlier").unwrap();
    }
    let job = Job {
        scene: parse_scene("e2e.toml", SCENE).unwrap(),
        scene_file: "e2e.toml".into(),
        scene_text: SCENE.into(),
        out: out.clone(),
        resume: None,
        quiet: true,
    };
    let summary = run(&job).unwrap();

    // time series: a row every 5 steps, both ends included
    let csv = std::fs::read_to_string(out.join("series.csv")).unwrap();
    assert_eq!(csv.lines().next().unwrap(), COLUMNS.join(","));
    let rows = from_csv(&csv).unwrap();
    assert_eq!(rows, summary.rows);
    assert_eq!(
        rows.iter().map(|r| r.step).collect::<Vec<_>>(),
        [0, 5, 10, 15, 20]
    );
    for r in &rows {
        assert!((r.t - 0.2 * r.step as f64).abs() < 1e-12);
        for v in [
            r.f,
            r.f_hydrophobic,
            r.f_repulsion,
            r.s2,
            r.area_fraction,
            r.com[0],
            r.com[1],
        ] {
            assert!(v.is_finite());
        }
        assert!((r.f - r.f_hydrophobic - r.f_repulsion).abs() <= 1e-12 * r.f.abs());
        // S2 as printed in the paper lies in [1/4, 1] in 2D
        assert!((0.25..=1.0).contains(&r.s2));
        assert!(r.strain.is_some_and(f64::is_finite));
        if r.step > 0 {
            assert!(r.gmres_hydrophobic.is_some_and(|k| k > 0));
            assert!(r.gmres_mobility.is_some_and(|k| k > 0));
            assert!(r.step_seconds.is_some_and(|s| s > 0.0));
        }
    }
    // the closest gap of the last row is the checkpoint's, pair by pair
    let st = &summary.checkpoint.state;
    let mut closest = f64::INFINITY;
    for i in 0..st.x.len() {
        for j in 0..i {
            let d = (st.x[i] - st.x[j]).hypot(st.y[i] - st.y[j]);
            closest = closest.min(d - summary.checkpoint.radius[i] - summary.checkpoint.radius[j]);
        }
    }
    let last = rows.last().unwrap();
    assert!((last.closest_gap.unwrap() - closest).abs() < 1e-12);
    assert!(rows.iter().all(|r| r.predicted_error > 0.0));
    // the reference configuration is the initial one
    assert!(rows[0].strain.unwrap() < 1e-12);
    // hydrophobic attraction relaxes: the free energy falls
    assert!(rows[4].f < rows[0].f, "{} -> {}", rows[0].f, rows[4].f);

    let json = std::fs::read_to_string(out.join("series.json")).unwrap();
    assert!(json.contains("\"scene\": \"e2e\""));
    for c in COLUMNS {
        assert!(json.contains(&format!("\"{c}\": [")), "{c}");
    }
    // the first row has no solve yet
    let mobility = json.split("\"gmres_mobility\": [").nth(1).unwrap();
    assert!(mobility.trim_start().starts_with("null,"), "{json}");

    // per-particle states at each output step
    for step in [0, 5, 10, 15, 20] {
        let text =
            std::fs::read_to_string(out.join(format!("particles/step_{step:07}.csv"))).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "i,x,y,theta,b,radius,vx,vy,omega,fx,fy,torque");
        assert_eq!(lines.len(), 7);
        for line in &lines[1..] {
            let v: Vec<f64> = line.split(',').map(|s| s.parse().unwrap()).collect();
            assert_eq!(v.len(), 12);
            assert!(v.iter().all(|x| x.is_finite()));
            assert_eq!([v[4], v[5]], [1.0, 1.25]);
        }
    }

    // the trajectory: a frame per output step, the particle states'
    let xyz = std::fs::read_to_string(out.join("trajectory.xyz")).unwrap();
    assert_eq!(xyz.lines().count(), 5 * (2 + 6));
    for (step, frame) in [0, 5, 10, 15, 20].iter().zip(xyz.split("\n6\n")) {
        assert!(frame.contains(&format!(" Step={step} ")), "{frame}");
    }

    // snapshots at steps 0, 10, 20 (width 320, height from the frame), plots
    for step in [0, 10, 20] {
        let (w, h) = png_size(&out.join(format!("snapshots/step_{step:07}.png")));
        assert_eq!(w, 320);
        assert!((16..=4 * 320).contains(&h));
    }
    assert!(!out.join("snapshots/step_0000005.png").exists());
    assert!(!out.join("snapshots/step_0000040.png").exists());
    assert!(!out.join("particles/step_0000040.csv").exists());
    assert!(out.join("particles/notes.txt").exists());
    for plot in ["free_energy", "local_order", "strain"] {
        assert_eq!(png_size(&out.join(format!("{plot}.png"))), (WIDTH, HEIGHT));
        assert!(out.join(format!("{plot}.svg")).exists());
    }

    let summary_json = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary_json.contains("\"steps\": 20,"), "{summary_json}");
    // a shear run reports its assembly viscosity (or null if E does not grow)
    assert!(summary_json.contains("\"mu_asm\": "));

    // the checkpoint parses and is the final state, bit for bit
    let c = Checkpoint::read(&out.join("checkpoint.toml")).unwrap();
    assert_eq!(c.state.steps, 20);
    assert_eq!(c, summary.checkpoint);
    assert_eq!(c.scene_text, SCENE);
    assert_eq!(
        std::fs::read_to_string(out.join("scene.toml")).unwrap(),
        SCENE
    );
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn a_jittered_vesicle_is_seeded_bounded_and_the_ring_without_jitter() {
    let start = |extra: &str| {
        let text = format!(
            "[particles]\nkind = \"vesicle\"\ncount = 60\nb = 1.0\n{extra}\n[run]\nsteps = 1\n"
        );
        janus_scene::setup::initial_particles(&parse_scene("v.toml", &text).unwrap()).unwrap()
    };
    let ring = start("");
    assert_eq!(start("jitter = 0.0\nseed = 5"), ring);
    let (a, b) = (
        start("jitter = 0.2\nseed = 1"),
        start("jitter = 0.2\nseed = 2"),
    );
    assert_eq!(
        start("jitter = 0.2\nseed = 1"),
        a,
        "the same seed, the same start"
    );
    assert_ne!(a.x, b.x, "another seed, another start");
    for p in [&a, &b] {
        for i in 0..60 {
            let moved = (p.x[i] - ring.x[i]).hypot(p.y[i] - ring.y[i]);
            assert!(moved <= 0.2 && moved > 0.0, "particle {i} moved {moved}");
            assert!((p.theta[i] - ring.theta[i]).abs() <= 0.2 / 1.25);
        }
    }
}

#[test]
fn vesicle_scene_measures_area_and_length() {
    let text = r#"
name = "vesicle"
[particles]
kind = "vesicle"
count = 12
b = 1.0
[effects]
hydrodynamics = false
[run]
steps = 4
[output]
every = 2
vesicle = true
width = 128
"#;
    let out = temp_dir("vesicle");
    let job = Job {
        scene: parse_scene("vesicle.toml", text).unwrap(),
        scene_file: "vesicle.toml".into(),
        scene_text: text.into(),
        out: out.clone(),
        resume: None,
        quiet: true,
    };
    let summary = run(&job).unwrap();
    assert_eq!(summary.rows.len(), 3);
    // the mean leaflet polygon lies between the leaflets: the inner ring's
    // centres are at R_in >= c + gap/2 = 1.5 from the centre, so its area
    // exceeds that of a hexagon of circumradius 1.5
    let hexagon = 1.5 * 1.5 * 3.0 * 3f64.sqrt() / 2.0;
    for r in &summary.rows {
        assert!(r.vesicle_area.is_some_and(|a| a > hexagon), "{r:?}");
        assert!(r.vesicle_length.is_some_and(|l| l > 6.0 * 1.5));
    }
    for plot in ["vesicle_area", "vesicle_length"] {
        assert_eq!(png_size(&out.join(format!("{plot}.png"))), (WIDTH, HEIGHT));
        assert!(out.join(format!("{plot}.svg")).exists());
    }
    let _ = std::fs::remove_dir_all(&out);
}
