//! Scene-file errors name the key, and nothing runs.

use janus_scene::parse::parse_scene;

const GOOD: &str = r#"
[particles]
kind = "random_box"
count = 4
width = 10.0
height = 10.0
b = 1.0
[flow]
kind = "shear"
rate = 0.05
[run]
steps = 2
"#;

fn error(text: &str) -> String {
    parse_scene("scene.toml", text).unwrap_err().to_string()
}

#[test]
fn the_good_scene_parses() {
    let s = parse_scene("scene.toml", GOOD).unwrap();
    assert_eq!(s.name, "scene");
    assert_eq!(s.run.steps, 2);
}

#[test]
fn wrong_type_names_the_key() {
    let text = GOOD.replace("rate = 0.05", "rate = \"fast\"");
    assert_eq!(
        error(&text),
        "scene.toml: [flow] rate: expected a number, found \"fast\""
    );
    let text = GOOD.replace("[run]", "[effects]\nrepulsion = 1\n[run]");
    assert_eq!(
        error(&text),
        "scene.toml: [effects] repulsion: expected true or false, found 1"
    );
    let text = GOOD.replace("count = 4", "count = 4.5");
    assert_eq!(
        error(&text),
        "scene.toml: [particles] count: expected an integer, found 4.5"
    );
}

#[test]
fn unknown_keys_and_sections_are_named() {
    let text = GOOD.replace("rate = 0.05", "rate = 0.05\nspeed = 2.0");
    assert_eq!(error(&text), "scene.toml: [flow] speed: unknown key");
    let text = format!("{GOOD}\n[outputs]\nevery = 3\n");
    assert_eq!(error(&text), "scene.toml: outputs: unknown key");
    // a key of another particle kind is unknown for this one
    let text = GOOD.replace("b = 1.0", "b = 1.0\ngap = 0.5");
    assert_eq!(error(&text), "scene.toml: [particles] gap: unknown key");
    let text = GOOD.replace("kind = \"shear\"", "kind = \"poiseuille\"");
    assert_eq!(
        error(&text),
        "scene.toml: [flow] kind: expected one of \"none\", \"shear\", \"taylor_green\", found \"poiseuille\""
    );
}

#[test]
fn out_of_range_values_are_named() {
    for (from, to, want) in [
        (
            "steps = 2",
            "steps = 0",
            "scene.toml: [run] steps: must be in 1..=4294967295, found 0",
        ),
        (
            "steps = 2",
            "dt = -0.1\nsteps = 2",
            "scene.toml: [run] dt: must be a finite number > 0, found -0.1",
        ),
        (
            "steps = 2",
            "steps = 2\nt_end = 1.0",
            "scene.toml: [run] t_end: give either steps or t_end, not both",
        ),
        (
            "width = 10.0",
            "width = 0",
            "scene.toml: [particles] width: must be a finite number > 0, found 0",
        ),
        (
            "[run]",
            "[numerics]\npoints = 9\n[run]",
            "scene.toml: [numerics] points: must be even, found 9",
        ),
        (
            "[run]",
            "[numerics]\ntolerance = 1e-6\npoints = 32\n[run]",
            "scene.toml: [numerics] points: conflicts with `tolerance`, which picks it",
        ),
        (
            "[run]",
            "[numerics]\ntolerance = 2.0\n[run]",
            "scene.toml: [numerics] tolerance: must lie in (0, 1), found 2",
        ),
        (
            "[run]",
            "[numerics]\ndesign_gap = 0.1\n[run]",
            "scene.toml: [numerics] design_gap: needs `tolerance`",
        ),
        (
            "[run]",
            "[numerics]\nrefine = true\n[run]",
            "scene.toml: [numerics] refine: needs `tolerance`",
        ),
        (
            "[run]",
            "[numerics]\ntolerance = 1e-3\nrefine = 1\n[run]",
            "scene.toml: [numerics] refine: expected true or false, found 1",
        ),
        (
            "[run]",
            "[physics]\nM = -1.0\n[run]",
            "scene.toml: [physics] M: must be >= 0, found -1",
        ),
        (
            "[run]",
            "[physics]\nrho = nan\n[run]",
            "scene.toml: [physics] rho: must be a finite number > 0, found NaN",
        ),
        (
            "[run]",
            "[physics]\nrho = 1e-12\n[run]",
            "scene.toml: [physics] rho: rho / radius must lie in [1e-4, 1e6], found 8e-13",
        ),
        (
            "[run]",
            "[physics]\nmu = 1e-310\n[run]",
            "scene.toml: [physics] mu: must lie in [1e-6, 1e6] pN ns/nm^2, found 1e-310",
        ),
        (
            "[run]",
            "[physics]\nM = 2e6\n[run]",
            "scene.toml: [physics] M: repulsion_modulus must lie in [0, 1e6], found 2e6",
        ),
        (
            "steps = 2",
            "dt = 5e-324\nsteps = 2",
            "scene.toml: [run] dt: must lie in [1e-6, 1e6] ns, found 5e-324",
        ),
        (
            "rate = 0.05",
            "rate = 1e300",
            "scene.toml: [flow] rate: shear rate must lie in [-1e6, 1e6], found 1e300",
        ),
        (
            "b = 1.0",
            "b = 1e154",
            "scene.toml: [particles] b: must lie in [-1e3, 1e3], found 1e154",
        ),
        (
            "[run]",
            "[output]\nfield = true\n[effects]\nhydrophobic = false\n[run]",
            "scene.toml: [output] field: needs [effects] hydrophobic = true",
        ),
    ] {
        assert_eq!(error(&GOOD.replace(from, to)), want);
    }
}

#[test]
fn nothing_runs_on_a_bad_scene() {
    let tmp = std::env::temp_dir().join(format!("janus-scene-errors-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).unwrap();
    let file = tmp.join("bad.toml");
    std::fs::write(&file, GOOD.replace("rate = 0.05", "rate = \"fast\"")).unwrap();
    let out = tmp.join("out");
    let args = [
        file.display().to_string(),
        "--out".into(),
        out.display().to_string(),
    ];
    assert_eq!(janus_scene::cli::main(&args), 2);
    assert!(
        !out.exists(),
        "no output folder for a scene that does not parse"
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn every_scene_in_the_repository_parses() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let text = std::fs::read_to_string(&path).unwrap();
            let scene = parse_scene(&path.display().to_string(), &text);
            assert!(scene.is_ok(), "{}", scene.unwrap_err());
            count += 1;
        }
    }
    assert!(count >= 35, "{count} scenes");
}
