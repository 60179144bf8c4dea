//! The real host: janus coupled with LAMMPS (`examples/lammps/`). Builds the
//! driver and `ffi-tests/lammps_errors.c` against this test run's
//! `libjanus.a` and LAMMPS's C library (`pkg-config liblammps`), then:
//! - the coupled run (LAMMPS owns the particles and adds its fixes' forces,
//!   janus steps them) equals the janus-only run with the same forces
//!   computed in C, bit for bit, at every output step up to step 50;
//! - LAMMPS's dump file, read back, holds exactly those positions and
//!   directors, and forces equal bit for bit to the C formula of its fixes;
//! - bad input at the coupling (a LAMMPS set up wrongly, an atom count or
//!   IDs that differ from janus's, a force that is not finite, a particle
//!   leaving LAMMPS's box, an overlap) returns a status and changes nothing.
//!
//! Bit for bit, not a tolerance: LAMMPS's fixes (`addforce`,
//! `wall/harmonic`) and the driver's `fix_forces` perform the same IEEE
//! double operations in the same order, so the external forces are equal
//! bitwise (checked here on every dumped frame), and janus's step is a
//! deterministic function of its state and those forces.
//!
//! Both programs run under valgrind (`ffi-tests/valgrind.supp` names Open
//! MPI's allocations, which LAMMPS starts). Needs gcc, valgrind, pkg-config
//! and LAMMPS's C library (Debian: liblammps-dev,
//! which `.ci/run` installs); without them the tests fail, saying so.

mod toolchain;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use toolchain::*;

/// The driver's constants (examples/lammps/driver.c).
const NB: usize = 6;
const STEPS: u64 = 50;
const DUMP_EVERY: u64 = 10;
/// Its field, pN: the fixes' force on a particle out of the walls' reach.
const FIELD: f64 = 5.0;

/// `pkg-config --cflags --libs liblammps`, or a failure that says what to install.
fn lammps_flags() -> Vec<String> {
    let out = Command::new("pkg-config")
        .args(["--cflags", "--libs", "liblammps"])
        .output();
    match out {
        Ok(o) if o.status.success() => String::from_utf8(o.stdout)
            .unwrap()
            .split_whitespace()
            .map(String::from)
            .collect(),
        _ => panic!(
            "LAMMPS's C library was not found (pkg-config liblammps): \
             install it (Debian: apt-get install liblammps-dev; .ci/run does)"
        ),
    }
}

/// Compiles `sources` (C, relative to the root) with janus.h and
/// examples/lammps/coupling.h, linked against libjanus.a and LAMMPS.
fn build(dir: &Path, sources: &[&str], exe: &str) -> PathBuf {
    let out = dir.join(exe);
    run(Command::new("gcc")
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-g", "-I"])
        .arg(root().join("include"))
        .arg("-I")
        .arg(root().join("examples/lammps"))
        .args(sources.iter().map(|s| root().join(s)))
        .arg(lib_dir().join("libjanus.a"))
        .args(lammps_flags())
        .args(SYSTEM_LIBS)
        .arg("-o")
        .arg(&out));
    out
}

/// Runs `cmd` in `dir`; on failure, LAMMPS's log too (a LAMMPS error ends
/// the process and is written only there).
fn run_in(dir: &Path, cmd: &mut Command) -> String {
    let out = cmd
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    let log = std::fs::read_to_string(dir.join("log.lammps")).unwrap_or_default();
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{}{}\nlog.lammps:\n{log}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    String::from_utf8(out.stdout).unwrap()
}

fn number(v: &str) -> f64 {
    v.parse().unwrap_or_else(|_| panic!("not a number: {v}"))
}

/// The lines `tag STEP ID v...` of a driver's output, keyed by (STEP, ID).
fn tagged(output: &str, tag: &str) -> BTreeMap<(u64, u64), Vec<f64>> {
    output
        .lines()
        .filter_map(|l| l.strip_prefix(tag))
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            let key = (w[0].parse().unwrap(), w[1].parse().unwrap());
            (key, w[2..].iter().map(|v| number(v)).collect())
        })
        .collect()
}

/// One frame of a LAMMPS text dump: its timestep, box bounds, column names
/// and rows.
struct Frame {
    timestep: u64,
    bounds: Vec<[f64; 2]>,
    columns: Vec<String>,
    rows: Vec<Vec<f64>>,
}

/// Reads a `dump custom` file: `ITEM: TIMESTEP`, `ITEM: NUMBER OF ATOMS`,
/// `ITEM: BOX BOUNDS ..` (three lines) and `ITEM: ATOMS <columns>` (one line
/// per atom), frame after frame.
fn read_dump(text: &str) -> Vec<Frame> {
    let mut lines = text.lines();
    let mut frames = Vec::new();
    while let Some(item) = lines.next() {
        assert_eq!(item, "ITEM: TIMESTEP");
        let timestep = lines.next().unwrap().trim().parse().unwrap();
        assert_eq!(lines.next(), Some("ITEM: NUMBER OF ATOMS"));
        let atoms: usize = lines.next().unwrap().trim().parse().unwrap();
        assert!(lines.next().unwrap().starts_with("ITEM: BOX BOUNDS"));
        let bounds = (0..3)
            .map(|_| {
                let b: Vec<f64> = lines
                    .next()
                    .unwrap()
                    .split_whitespace()
                    .map(number)
                    .collect();
                [b[0], b[1]]
            })
            .collect();
        let header = lines.next().unwrap();
        let columns = header
            .strip_prefix("ITEM: ATOMS ")
            .unwrap_or_else(|| panic!("not an atoms header: {header}"))
            .split_whitespace()
            .map(String::from)
            .collect();
        let rows = (0..atoms)
            .map(|_| {
                lines
                    .next()
                    .unwrap()
                    .split_whitespace()
                    .map(number)
                    .collect()
            })
            .collect();
        frames.push(Frame {
            timestep,
            bounds,
            columns,
            rows,
        });
    }
    frames
}

fn assert_bits(what: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (k, (a, b)) in got.iter().zip(want).enumerate() {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "{what}, value {k}: {a:e} vs {b:e}"
        );
    }
}

/// The driver's coupled run against its janus-only run, with `flags` (none:
/// many-body hydrodynamics; `--free-draining`), in the scratch directory
/// `name`, and its dump read back. Returns whether the walls acted (a
/// force other than the field's in a dumped frame).
fn coupled_equals_janus_only(name: &str, flags: &[&str]) -> bool {
    let dir = scratch(name);
    let exe = build(
        &dir,
        &["examples/lammps/driver.c", "examples/lammps/coupling.c"],
        "janus-lammps",
    );
    let coupled = run_in(&dir, valgrind_command(&exe).args(flags));
    let alone = run_in(&dir, valgrind_command(&exe).arg("--janus-only").args(flags));
    assert!(coupled.contains("coupled run: 6 particles"), "{coupled}");

    // The coupled run equals the janus-only run, bit for bit, at every
    // output step, 50 included.
    let states = tagged(&coupled, "state ");
    let reference = tagged(&alone, "state ");
    let steps: Vec<u64> = (0..=STEPS).step_by(DUMP_EVERY as usize).collect();
    assert_eq!(states.len(), steps.len() * NB);
    assert_eq!(
        states.keys().collect::<Vec<_>>(),
        reference.keys().collect::<Vec<_>>()
    );
    for (key, s) in &states {
        assert_eq!(s.len(), 3, "x y theta at {key:?}");
        assert_bits(&format!("state at {key:?}"), s, &reference[key]);
    }
    // The particles moved (the run did something to compare).
    let moved = (1..=NB as u64)
        .map(|id| (states[&(STEPS, id)][1] - states[&(0, id)][1]).abs())
        .fold(0.0, f64::max);
    assert!(moved > 1e-2, "largest motion in y: {moved} nm");

    // LAMMPS's dump: one frame every 10 steps, the coupled run's positions
    // and directors exactly, and LAMMPS's forces equal to the fixes' C
    // formula at those positions.
    let forces = tagged(&alone, "force ");
    let frames = read_dump(&std::fs::read_to_string(dir.join("dump.janus")).unwrap());
    assert_eq!(frames.iter().map(|f| f.timestep).collect::<Vec<_>>(), steps);
    let mut walls_act = false;
    for frame in &frames {
        assert_eq!(
            frame.columns,
            ["id", "type", "x", "y", "d_theta", "fx", "fy"]
        );
        assert_eq!(frame.bounds[1], [0.0, 6.3], "the channel");
        assert_eq!(frame.rows.len(), NB);
        for (i, row) in frame.rows.iter().enumerate() {
            let key = (frame.timestep, i as u64 + 1);
            assert_eq!(row[0], key.1 as f64, "sorted by id");
            assert_bits(
                &format!("dump x y theta {key:?}"),
                &row[2..5],
                &states[&key],
            );
            assert_bits(&format!("dump fx fy {key:?}"), &row[5..7], &forces[&key]);
            walls_act |= row[6].abs() != FIELD;
        }
    }
    walls_act
}

#[test]
fn coupled_run_equals_the_janus_only_run_and_its_dump_reads_back_under_valgrind() {
    assert!(
        coupled_equals_janus_only("lammps", &[]),
        "the walls never acted: the fixes' forces were the field alone"
    );
}

#[test]
fn free_draining_coupled_run_equals_the_janus_only_run_under_valgrind() {
    coupled_equals_janus_only("lammps-free-draining", &["--free-draining"]);
}

#[test]
fn bad_lammps_input_returns_a_status_and_changes_nothing_under_valgrind() {
    let dir = scratch("lammps-errors");
    let exe = build(
        &dir,
        &["ffi-tests/lammps_errors.c", "examples/lammps/coupling.c"],
        "lammps_errors",
    );
    let out = run_in(&dir, &mut valgrind_command(&exe));
    assert!(out.contains("all refusals as documented"), "{out}");
}
