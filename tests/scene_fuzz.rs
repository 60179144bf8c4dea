//! A seeded random-input test of the scene runner's inputs (issue 11): the
//! scenes of `scenes/` and a checkpoint, mutated (bytes flipped, ranges
//! deleted, lines duplicated, values replaced by hostile ones, sections and
//! keys added, names that leave the output folder, truncation), fed to the
//! parser and, when they parse, to the setup (initial particles and the
//! simulation, not a step). Invariants: no panic, an error names the file and
//! its key (a TOML syntax error its line and column), a scene name stays inside the
//! output folder, a changed checkpoint is refused or reads back unchanged,
//! no input beyond a time bound.
//!
//! Bounded by construction: [`INPUTS`] inputs of at most a few kilobytes;
//! the setup runs only for at most [`MAX_SETUP_PARTICLES`] particles (and,
//! with the accuracy knob, which may pick up to 1024 points, at most four).
//! The summary goes to stderr past the output capture, as in
//! `capi/tests/fuzz.rs`.

use std::io::Write;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Component, Path};
use std::time::{Duration, Instant};

use janus::config::rng::Rng;
use janus_scene::checkpoint::Checkpoint;
use janus_scene::parse::parse_scene;
use janus_scene::scene::Scene;
use janus_scene::setup::{checkpoint_of, initial_particles, simulation};

const SEED: u64 = 0x5ce7_e5eed;

/// Inputs per run. `JANUS_FUZZ_INPUTS` asks for another count.
const INPUTS: u64 = 40_000;

/// The setup (which allocates `8 (N nb)^2` bytes) runs only up to this many
/// particles.
const MAX_SETUP_PARTICLES: usize = 64;

/// Longest one input may take: parsing a few kilobytes and setting up at
/// most 64 particles takes milliseconds.
const INPUT_TIME_BOUND: Duration = Duration::from_secs(20);

/// A broken invariant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Violation {
    Panic,
    /// A TOML syntax error that does not start with `file:LINE:COLUMN:`.
    SyntaxErrorWithoutLine,
    /// An error that does not start with the file and name a key (`[section]
    /// key:` or a top-level `key:`).
    ErrorWithoutKey,
    /// A scene name that is not one plain path component.
    NameEscapes,
    /// A mutated checkpoint read as different data without an error.
    CorruptCheckpointAccepted,
    Slow,
}

/// Defects of issue 11 still open that this fuzz finds: each entry
/// tolerates (counts and prints) the findings of its kind. Empty: every
/// defect the fuzz found is fixed, and any finding fails the test.
const KNOWN_OPEN_DEFECTS: &[(&str, Violation, &str)] = &[];

/// Values tried in place of a key's value.
const HOSTILE_VALUES: [&str; 25] = [
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-320",
    "0",
    "-0.0",
    "-1",
    "0.5",
    "9223372036854775807",
    "-9223372036854775808",
    "18446744073709551616",
    "\"text\"",
    "true",
    "[1, 2]",
    "[]",
    "{ a = 1 }",
    "\"..\"",
    "\".\"",
    "\"/tmp\"",
    "\"/dev/zero\"",
    "\"\"",
    "1979-05-27",
    "\"a/../..\"",
];

struct Fuzz {
    rng: Rng,
    inputs: u64,
    /// Calls of the parser, the setup and the checkpoint reader.
    calls: u64,
    parsed: u64,
    set_up: u64,
    findings: Vec<(Violation, String)>,
    /// Per known defect: how often tolerated, and the first example.
    tolerated: Vec<(u64, String)>,
    slowest: Duration,
}

impl Fuzz {
    fn below(&mut self, n: usize) -> usize {
        (self.rng.next_u64() % n as u64) as usize
    }

    fn flag(&mut self, v: Violation, what: String) {
        match KNOWN_OPEN_DEFECTS.iter().position(|k| k.1 == v) {
            Some(k) => {
                let t = &mut self.tolerated[k];
                if t.0 == 0 {
                    t.1 = what;
                }
                t.0 += 1;
            }
            None => self.findings.push((v, what)),
        }
    }

    /// `text` with one to three random mutations (mostly one, so that many
    /// inputs still parse and reach the setup).
    fn mutate(&mut self, text: &str) -> String {
        let mut t = text.as_bytes().to_vec();
        let mutations = [1, 1, 1, 2, 3][self.below(5)];
        for _ in 0..mutations {
            let at = self.below(t.len().max(1));
            match self.below(7) {
                0 => {
                    const BYTES: &[u8] = b" =[]\"'#.\n0123456789eEx-+_azAZ\\{},\xff";
                    let b = BYTES[self.below(BYTES.len())];
                    if let Some(slot) = t.get_mut(at) {
                        *slot = b;
                    }
                }
                1 => {
                    let end = (at + 1 + self.below(20)).min(t.len());
                    t.drain(at.min(end)..end);
                }
                2 => t.truncate(at),
                3 | 4 => t = self.replace_value(&t),
                5 => {
                    let line = self.line_at(&t, at);
                    t.splice(line.0..line.0, t[line.0..line.1].to_vec());
                }
                _ => {
                    let extra = [
                        "\n[extra]\nkey = 1\n",
                        "\nunknown = 2\n",
                        "\n[run]\n",
                        "\nname = \"..\"\n",
                    ];
                    let e = extra[self.below(extra.len())];
                    t.extend_from_slice(e.as_bytes());
                }
            }
        }
        String::from_utf8_lossy(&t).into_owned()
    }

    /// The line around byte `at`, with its newline.
    fn line_at(&self, t: &[u8], at: usize) -> (usize, usize) {
        let at = at.min(t.len());
        let start = t[..at]
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |k| k + 1);
        let end = t[at..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(t.len(), |k| at + k + 1);
        (start, end)
    }

    /// `t` with the value of a random `key = value` line replaced by a
    /// hostile one.
    fn replace_value(&mut self, t: &[u8]) -> Vec<u8> {
        let text = String::from_utf8_lossy(t);
        let lines: Vec<&str> = text.split_inclusive('\n').collect();
        let keyed: Vec<usize> = (0..lines.len())
            .filter(|&k| lines[k].contains(" = "))
            .collect();
        if keyed.is_empty() {
            return t.to_vec();
        }
        let k = keyed[self.below(keyed.len())];
        let key = lines[k].split(" = ").next().unwrap_or("");
        let value = HOSTILE_VALUES[self.below(HOSTILE_VALUES.len())];
        let mut out = String::new();
        for (i, l) in lines.iter().enumerate() {
            match i == k {
                true => out.push_str(&format!("{key} = {value}\n")),
                false => out.push_str(l),
            }
        }
        out.into_bytes()
    }
}

/// Whether a syntax `error` (about `file`) starts with its place,
/// `file:LINE:COLUMN:` (`janus_scene::syntax`).
fn located(file: &str, error: &str) -> bool {
    let Some(rest) = error.strip_prefix(&format!("{file}:")) else {
        return false;
    };
    let mut parts = rest.splitn(3, ':');
    let number =
        |p: Option<&str>| p.is_some_and(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()));
    number(parts.next()) && number(parts.next()) && parts.next().is_some()
}

/// Whether `error` (about `file`) names its key: `file: [section] key: ...`
/// or `file: key: ...`.
fn names_key(file: &str, error: &str) -> bool {
    let Some(rest) = error.strip_prefix(&format!("{file}: ")) else {
        return false;
    };
    let rest = match rest.strip_prefix('[') {
        Some(r) => match r.split_once("] ") {
            Some((_, r)) => r,
            None => return false,
        },
        None => rest,
    };
    rest.split_once(": ")
        .is_some_and(|(key, _)| !key.is_empty() && !key.contains(' '))
}

/// The number of particles a scene's setup makes, when known before reading
/// a file.
fn particle_count(scene: &Scene) -> Option<usize> {
    use janus_scene::scene::Initial;
    match &scene.particles.initial {
        Initial::RandomBox { count, .. } | Initial::Vesicle { count, .. } => Some(*count),
        Initial::Lattice { nx, ny, .. } => nx.checked_mul(*ny),
        Initial::List { x, .. } => Some(x.len()),
        Initial::Checkpoint { .. } => None,
    }
}

/// Parses `text` as the scene `file` and, within the cost bounds, sets it
/// up; checks the invariants on the way.
fn scene_input(f: &mut Fuzz, file: &str, text: &str) {
    f.calls += 1;
    let scene = match parse_scene(file, text) {
        Ok(s) => s,
        Err(e) => {
            let e = e.to_string();
            if text.parse::<toml::Table>().is_err() {
                if !located(file, &e) {
                    f.flag(Violation::SyntaxErrorWithoutLine, e);
                }
            } else if !names_key(file, &e) {
                f.flag(Violation::ErrorWithoutKey, e);
            }
            return;
        }
    };
    f.parsed += 1;
    let plain = Path::new(&scene.name).components().collect::<Vec<_>>();
    if !matches!(plain[..], [Component::Normal(_)]) {
        f.flag(Violation::NameEscapes, format!("name {:?}", scene.name));
    }
    let limit = match scene.accuracy {
        Some(_) => 4,
        None => MAX_SETUP_PARTICLES,
    };
    if particle_count(&scene).is_some_and(|n| n > limit) {
        return;
    }
    f.calls += 1;
    let start = match initial_particles(&scene) {
        Ok(s) if s.x.len() <= limit => s,
        Ok(_) => return,
        Err(e) => {
            if !names_key(file, &format!("{file}: {e}")) {
                f.flag(Violation::ErrorWithoutKey, e);
            }
            return;
        }
    };
    f.calls += 1;
    if let Err(e) = simulation(&scene, &start) {
        if !names_key(file, &format!("{file}: {e}")) {
            f.flag(Violation::ErrorWithoutKey, e);
        }
        return;
    }
    f.set_up += 1;
}

/// A checkpoint after one step of a small scene, as text.
fn checkpoint_text() -> (Checkpoint, String) {
    let scene_text = "[particles]\nkind = \"random_box\"\ncount = 4\nwidth = 12.0\nheight = 12.0\nb = 1.0\n[run]\nsteps = 2\n";
    let scene = parse_scene("small.toml", scene_text).unwrap();
    let start = initial_particles(&scene).unwrap();
    let mut sim = simulation(&scene, &start).unwrap();
    sim.step(0.01).unwrap();
    let c = checkpoint_of(&sim, &start, "small.toml", scene_text);
    let text = c.to_toml();
    (c, text)
}

/// Reads a mutated checkpoint: refused, or the same data.
fn checkpoint_input(f: &mut Fuzz, original: &Checkpoint, text: &str) {
    f.calls += 1;
    if let Ok(c) = Checkpoint::parse(text) {
        f.parsed += 1;
        // Debug text: equal also where both hold the same NaN.
        if format!("{c:?}") != format!("{original:?}") {
            f.flag(
                Violation::CorruptCheckpointAccepted,
                text.chars().take(200).collect(),
            );
        }
    }
}

#[test]
fn the_scene_parser_survives_hostile_inputs() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let mut scenes: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    scenes.sort();
    assert!(scenes.len() >= 35, "{} scenes", scenes.len());
    let (checkpoint, checkpoint_text) = checkpoint_text();
    let inputs = std::env::var("JANUS_FUZZ_INPUTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(INPUTS);
    let mut f = Fuzz {
        rng: Rng::new(SEED),
        inputs: 0,
        calls: 0,
        parsed: 0,
        set_up: 0,
        findings: Vec::new(),
        tolerated: vec![(0, String::new()); KNOWN_OPEN_DEFECTS.len()],
        slowest: Duration::ZERO,
    };
    for index in 0..inputs {
        let start = Instant::now();
        let (what, outcome) = match index % 4 {
            3 => {
                let text = f.mutate(&checkpoint_text);
                let r = catch_unwind(AssertUnwindSafe(|| {
                    checkpoint_input(&mut f, &checkpoint, &text)
                }));
                (text, r)
            }
            _ => {
                let (file, text) = scenes[f.below(scenes.len())].clone();
                let text = f.mutate(&text);
                let r = catch_unwind(AssertUnwindSafe(|| scene_input(&mut f, &file, &text)));
                (text, r)
            }
        };
        let elapsed = start.elapsed();
        f.slowest = f.slowest.max(elapsed);
        if outcome.is_err() {
            f.flag(Violation::Panic, what.clone());
        }
        if elapsed > INPUT_TIME_BOUND {
            f.flag(Violation::Slow, what);
        }
        f.inputs += 1;
    }
    let mut report = format!(
        "fuzz (scenes, checkpoints): {} inputs, {} calls, {} findings ({} parsed, {} set up); slowest input {:.3} s\n",
        f.inputs,
        f.calls,
        f.findings.len(),
        f.parsed,
        f.set_up,
        f.slowest.as_secs_f64()
    );
    for (v, what) in f.findings.iter().take(20) {
        report.push_str(&format!("  FINDING {v:?}: {what:?}\n"));
    }
    for (k, (n, example)) in KNOWN_OPEN_DEFECTS.iter().zip(&f.tolerated) {
        if *n > 0 {
            report.push_str(&format!(
                "  tolerated (issue 11 item {}, {}): {n} x {:?}, e.g. {example:?}\n",
                k.0, k.2, k.1
            ));
        }
    }
    // Past the harness's capture: the summary is part of every CI log.
    let _ = std::io::stderr().write_all(report.as_bytes());
    assert!(
        f.findings.is_empty(),
        "{} findings (listed above)",
        f.findings.len()
    );
}
