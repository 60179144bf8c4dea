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
            "[numerics]\ncoarsen = true\n[run]",
            "scene.toml: [numerics] coarsen: needs `tolerance`",
        ),
        (
            "[run]",
            "[numerics]\ntolerance = 1e-3\ncoarsen = true\n[run]",
            "scene.toml: [numerics] coarsen: needs `refine = true`",
        ),
        (
            "[run]",
            "[numerics]\ntolerance = 1e-3\nrefine = true\ncoarsen = 1\n[run]",
            "scene.toml: [numerics] coarsen: expected true or false, found 1",
        ),
        (
            "[run]",
            "[numerics]\nwarm_start = \"yes\"\n[run]",
            "scene.toml: [numerics] warm_start: expected true or false, found \"yes\"",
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
            "[physics]\nexternal_fx = 1e300\n[run]",
            "scene.toml: [physics] external_fx: must lie in [-1e6, 1e6] pN, found 1e300",
        ),
        (
            "[run]",
            "[physics]\nexternal_torque = -2e6\n[run]",
            "scene.toml: [physics] external_torque: must lie in [-1e6, 1e6] pN nm, found -2e6",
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

/// A scene name is one folder inside `out/`: `..`, absolute paths,
/// separators, drives, control characters and empty names are refused (the
/// issue's `name = ".."` wrote the whole output into the working directory).
#[test]
fn a_scene_name_stays_inside_the_output_folder() {
    let rule = "scene.toml: name: must name one folder inside the output folder: not empty, \
                not \".\" or \"..\", no \"/\", \"\\\", \":\" or control characters, at most 255 \
                bytes; found";
    let long = "n".repeat(256);
    for (toml, shown) in [
        (r#""..""#, r#""..""#),
        (r#"".""#, r#"".""#),
        (r#""""#, r#""""#),
        (r#""/tmp/x""#, r#""/tmp/x""#),
        (r#""../up""#, r#""../up""#),
        (r#""a\\b""#, r#""a\\b""#),
        (r#""C:x""#, r#""C:x""#),
        (r#""a\u0000b""#, r#""a\0b""#),
        (r#""line\nbreak""#, r#""line\nbreak""#),
        (&format!("\"{long}\""), &format!("\"{long}\"")),
    ] {
        let text = format!("name = {toml}\n{GOOD}");
        assert_eq!(error(&text), format!("{rule} {shown}"), "{toml}");
    }
    // a name from the file's stem is checked too
    let e = parse_scene("scenes/..toml", GOOD).unwrap_err().to_string();
    assert!(
        e.ends_with("found \".\" (the file's stem: give `name`)"),
        "{e}"
    );
    // names that are fine
    for ok in ["relax_60_b1", "bilayer_shear_0.05", "a b", "..x", "Ünïcode"] {
        let s = parse_scene("scene.toml", &format!("name = \"{ok}\"\n{GOOD}")).unwrap();
        assert_eq!(s.out_dir(), std::path::Path::new("out").join(ok));
    }
}

/// TOML syntax errors give the line and column, and the section and key
/// where there is one (the issue's six cases and more).
#[test]
fn syntax_errors_give_line_column_and_key() {
    for (text, want) in [
        (
            "[particles]\nkind = \"list\"\nx = [0\n\n",
            "scene.toml:5:1: [particles] x: invalid array, expected `]`",
        ),
        (
            "name = \"a\" \"b\"\n",
            "scene.toml:1:12: name: expected newline, `#`",
        ),
        (
            "[run]\nsteps = 1\nsteps = 2\n",
            "scene.toml:3:1: [run] steps: duplicate key `steps` in table `run`",
        ),
        (
            "[run\nsteps = 1\n",
            "scene.toml:1:5: invalid table header, expected `.`, `]`",
        ),
        (
            "a.b = 1\na = 2\n",
            "scene.toml:2:1: a: duplicate key `a` in document root",
        ),
        (
            "[physics]\nrho = 1e\n",
            "scene.toml:2:9: [physics] rho: invalid floating-point number",
        ),
        (
            "[flow]\nkind = \"shear\"\nrate = \"fast\n",
            "scene.toml:3:13: [flow] rate: invalid basic string",
        ),
        (
            "[output]\nwidth 3\n",
            "scene.toml:2:7: [output] width: expected `.`, `=`",
        ),
        (
            "[particles]\nx = [\n  1,\n  2\n  3]\n",
            "scene.toml:5:3: [particles] x: invalid array, expected `]`",
        ),
        ("every = 1\n!!!\n", "scene.toml:2:1: invalid key"),
    ] {
        assert_eq!(error(text), want, "{text:?}");
    }
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("janus-scene-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Two particles, one step: a run of a fraction of a second.
const SHORT: &str = r#"
[particles]
kind = "list"
x = [0.0, 3.0]
y = [0.0, 0.0]
theta = [0.0, 3.141592653589793]
b = 1.0
[run]
steps = 1
"#;

/// The scene errors the kernel finds in setting up (the issue's five exited
/// 1 with only the section named): `[section] key:`, and nothing written.
#[test]
fn setup_errors_name_the_key_and_write_nothing() {
    use janus_scene::run::{prepare, Job};
    let tmp = scratch("setup");
    let out = tmp.join("out");
    for (from, to, want) in [
        (
            "kind = \"list\"\nx = [0.0, 3.0]\ny = [0.0, 0.0]\ntheta = [0.0, 3.141592653589793]",
            "kind = \"random_box\"\ncount = 100\nwidth = 5\nheight = 5",
            "s.toml: [particles] count: invalid parameter: random_box: cannot place every disk \
             with the required gap (box too small or too crowded)",
        ),
        (
            "x = [0.0, 3.0]",
            "x = [0.0, 1.0]",
            "s.toml: [particles] x: particles 0 and 1 overlap",
        ),
        (
            "x = [0.0, 3.0]",
            "x = [0.0, 2.5000001]",
            "s.toml: [numerics] tolerance: invalid parameter: tolerance unreachable: the closest \
             pair would need more than 1024 points",
        ),
        (
            "kind = \"list\"\nx = [0.0, 3.0]\ny = [0.0, 0.0]\ntheta = [0.0, 3.141592653589793]",
            "kind = \"checkpoint\"\npath = \"no/such/checkpoint.toml\"",
            "s.toml: [particles] path: no/such/checkpoint.toml: cannot read: No such file or \
             directory (os error 2)",
        ),
        // issue 11: a device was read without end; a directory likewise
        (
            "kind = \"list\"\nx = [0.0, 3.0]\ny = [0.0, 0.0]\ntheta = [0.0, 3.141592653589793]",
            "kind = \"checkpoint\"\npath = \"/dev/zero\"",
            "s.toml: [particles] path: /dev/zero: a device, pipe or socket, not a regular file: a \
             checkpoint must be a file",
        ),
    ] {
        let mut text = SHORT.replace(from, to);
        if want.contains("tolerance") {
            text.push_str("[numerics]\ntolerance = 1e-12\n");
        }
        let job = Job {
            scene: parse_scene("s.toml", &text).unwrap(),
            scene_file: "s.toml".into(),
            scene_text: text,
            out: out.clone(),
            resume: None,
            quiet: true,
        };
        assert_eq!(prepare(&job).err().unwrap(), want);
        assert!(!out.exists());
    }
    // the lattice's spacing is checked with the scene
    let text = SHORT.replace(
        "kind = \"list\"\nx = [0.0, 3.0]\ny = [0.0, 0.0]\ntheta = [0.0, 3.141592653589793]",
        "kind = \"lattice\"\nnx = 2\nny = 2\nspacing = 2.5",
    );
    assert_eq!(
        error(&text),
        "scene.toml: [particles] spacing: must exceed 2 radius = 2.5, found 2.5"
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

/// Exit 0 done; 1 the run failed after it began (its files stay); 2
/// nothing ran and no folder was made: bad
/// arguments, a bad scene, a scene the kernel cannot set up, a bad
/// checkpoint.
#[test]
fn every_documented_exit_code() {
    use janus_scene::checkpoint::Checkpoint;
    use janus_scene::cli::main;
    let tmp = scratch("exit");
    let scene = |name: &str, text: &str| {
        let path = tmp.join(format!("{name}.toml"));
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    };
    let out = |name: &str| tmp.join(name).display().to_string();
    let args = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();

    let good = scene("good", SHORT);
    assert_eq!(main(&args(&[&good, "--out", &out("done"), "--quiet"])), 0);
    assert!(tmp.join("done/summary.json").exists());

    let failing = scene("failing", &format!("{SHORT}[numerics]\nmax_iters = 1\n"));
    assert_eq!(
        main(&args(&[&failing, "--out", &out("failed"), "--quiet"])),
        1
    );
    // the first solve fails: the folder holds the scene, and no summary
    assert!(tmp.join("failed/scene.toml").exists());
    assert!(!tmp.join("failed/summary.json").exists());

    // a checkpoint changed after it was written
    let changed = tmp.join("changed.toml");
    let text = std::fs::read_to_string(tmp.join("done/checkpoint.toml")).unwrap();
    let at = text.find("x = [\"").unwrap() + 6;
    let mut bytes = text.into_bytes();
    bytes[at] ^= 1; // one bit of x[0]
    std::fs::write(&changed, bytes).unwrap();
    let changed = changed.display().to_string();
    // a checkpoint whose checksum matches, with a design gap no run writes
    let mut c = Checkpoint::read(&tmp.join("done/checkpoint.toml")).unwrap();
    c.design_gap = Some(f64::NAN);
    let nan_gap = tmp.join("nan_gap.toml");
    std::fs::write(&nan_gap, c.to_toml()).unwrap();
    let e = Checkpoint::read(&nan_gap).unwrap_err();
    assert!(e.ends_with("[numerics] design_gap: must be a finite number > 0, found NaN"));
    let nan_gap = nan_gap.display().to_string();
    let mut overlap = SHORT.replace("x = [0.0, 3.0]", "x = [0.0, 1.0]");
    overlap.insert_str(0, "name = \"overlap\"\n");
    let nothing_runs: [Vec<String>; 12] = [
        args(&["--bogus"]),
        args(&[&good, "--steps", "0"]),
        args(&[&good, "--steps"]),
        args(&[&good, &good]),
        args(&[&out("no_such.toml")]),
        args(&[&scene("syntax", "[run\nsteps = 1\n")]),
        args(&[&scene("unknown", &format!("{SHORT}speed = 1\n"))]),
        args(&[&scene("dots", &format!("name = \"..\"\n{SHORT}"))]),
        args(&[&scene("overlap", &overlap)]),
        args(&["--resume", &changed]),
        args(&["--resume", &out("no_such_checkpoint.toml")]),
        args(&["--resume", &nan_gap]),
    ];
    for a in nothing_runs {
        let mut a = a;
        a.extend(args(&["--out", &out("nothing"), "--quiet"]));
        assert_eq!(main(&a), 2, "{a:?}");
        assert!(!tmp.join("nothing").exists(), "{a:?}");
    }
    let _ = std::fs::remove_dir_all(&tmp);
}

/// Snapshots are at most 4096 pixels a side (an 8192-wide field picture
/// took minutes): a larger width, or a fixed view that would be taller, is
/// refused with the scene.
#[test]
fn snapshot_sizes_are_bounded() {
    let with = |output: &str| error(&GOOD.replace("[run]", &format!("[output]\n{output}\n[run]")));
    assert_eq!(
        with("width = 8192"),
        "scene.toml: [output] width: must be in 64..=4096, found 8192"
    );
    assert_eq!(
        with("width = 2048\nview = [0, 10, 0, 25]"),
        "scene.toml: [output] view: a picture 2048 pixels wide would be 5120 tall, more than \
         the 4096 at most: a view at most 4 times as tall as it is wide, or a smaller width"
    );
    assert_eq!(
        with("width = 100\nview = [0, 10, 0, 41]"),
        "scene.toml: [output] view: a picture 100 pixels wide would be 410 tall, more than \
         the 400 at most: a view at most 4 times as tall as it is wide, or a smaller width"
    );
    let s = parse_scene(
        "scene.toml",
        &GOOD.replace(
            "[run]",
            "[output]\nwidth = 4096\nview = [0, 10, 0, 10]\n[run]",
        ),
    )
    .unwrap();
    assert_eq!(s.output.width, 4096);
}

/// The temperature and the thermal seed: out of range or not finite, named.
#[test]
fn the_temperature_and_the_thermal_seed_are_checked() {
    let physics = |v: &str| GOOD.replace("[run]", &format!("[physics]\nkbt = {v}\n[run]"));
    for v in ["-0.5", "100.5", "nan", "inf"] {
        let e = error(&physics(v));
        assert!(e.starts_with("scene.toml: [physics] kbt: "), "{v}: {e}");
    }
    let s = parse_scene("scene.toml", &physics("4.11")).unwrap();
    assert_eq!(s.params.kbt, 4.11);
    assert_eq!(s.params.contact_gap, 0.0);
    let core = |v: &str| GOOD.replace("[run]", &format!("[physics]\ncontact_gap = {v}\n[run]"));
    for v in ["-0.01", "1001", "nan", "\"wide\""] {
        let e = error(&core(v));
        assert!(
            e.starts_with("scene.toml: [physics] contact_gap: "),
            "{v}: {e}"
        );
    }
    assert_eq!(
        parse_scene("scene.toml", &core("0.05"))
            .unwrap()
            .params
            .contact_gap,
        0.05
    );
    assert_eq!(s.thermal_seed, janus::simulation::DEFAULT_THERMAL_SEED);
    let seeded = |v: &str| format!("{GOOD}[numerics]\nthermal_seed = {v}\n");
    for v in ["-1", "1.5", "\"one\""] {
        let e = error(&seeded(v));
        assert!(
            e.starts_with("scene.toml: [numerics] thermal_seed: "),
            "{v}: {e}"
        );
    }
    assert_eq!(
        parse_scene("scene.toml", &seeded("7"))
            .unwrap()
            .thermal_seed,
        7
    );
}

#[test]
fn a_vesicle_jitter_out_of_range_is_named() {
    let vesicle = "[particles]\nkind = \"vesicle\"\ncount = 12\nb = 1.0\n[run]\nsteps = 2\n";
    for (jitter, found) in [("0.25", "0.25"), ("-0.01", "-0.01"), ("nan", "NaN")] {
        let text = vesicle.replace("b = 1.0", &format!("b = 1.0\njitter = {jitter}"));
        assert_eq!(
            error(&text),
            format!("scene.toml: [particles] jitter: must be in [0, gap / 2) = [0, 0.25), found {found}")
        );
    }
    let text = vesicle.replace("b = 1.0", "b = 1.0\ngap = 0.3\njitter = 0.15");
    assert_eq!(
        error(&text),
        "scene.toml: [particles] jitter: must be in [0, gap / 2) = [0, 0.15), found 0.15"
    );
    let text = vesicle.replace("b = 1.0", "b = 1.0\nseed = -1");
    assert_eq!(
        error(&text),
        "scene.toml: [particles] seed: must be in 0..=9223372036854775807, found -1"
    );
}

/// `[numerics] interactions`: the three paths, "auto" by default; anything
/// else refused naming the key.
#[test]
fn the_interaction_path_is_checked() {
    use janus::simulation::interactions::Interactions;
    let path = |v: &str| format!("{GOOD}[numerics]\ninteractions = {v}\n");
    assert_eq!(
        parse_scene("scene.toml", GOOD).unwrap().interactions,
        Interactions::Auto
    );
    for (v, want) in [
        ("\"direct\"", Interactions::Direct),
        ("\"tree\"", Interactions::Tree),
        ("\"auto\"", Interactions::Auto),
    ] {
        assert_eq!(
            parse_scene("scene.toml", &path(v)).unwrap().interactions,
            want
        );
    }
    for v in ["\"fast\"", "\"Tree\"", "1", "true"] {
        let e = error(&path(v));
        assert!(
            e.starts_with("scene.toml: [numerics] interactions: "),
            "{v}: {e}"
        );
    }
}
