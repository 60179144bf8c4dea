//! The FFI harness: compiles the C, C++ and Fortran programs of `ffi-tests/`
//! against the `libjanus.a` cargo built for this test run, runs them (the C
//! ones under valgrind), and compares what they print with the same scene
//! run through the kernel's Rust API: bit for bit, for every thread count.
//! Also: `include/janus.f90` against `include/janus.h` (every function, its
//! argument count, every struct's size), the examples, and an install with
//! a pkg-config file.
//!
//! Needs gcc, g++, gfortran, valgrind and pkg-config.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::*;

const STEPS: usize = 4;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The directory with the libjanus.a and libjanus.so cargo built for this
/// test run: the test executable's own `deps` directory (cargo copies them
/// up to the profile directory only for `cargo build`).
fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().to_path_buf();
    for lib in ["libjanus.a", "libjanus.so"] {
        assert!(
            dir.join(lib).exists(),
            "{lib} not found in {}",
            dir.display()
        );
    }
    dir
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = lib_dir().join("../ffi-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

const SYSTEM_LIBS: [&str; 3] = ["-lpthread", "-ldl", "-lm"];

/// Compiles `source` (C, C++ or Fortran by extension) with the header and
/// links it statically against libjanus.a.
fn build(dir: &Path, source: &str, exe: &str) -> PathBuf {
    let src = root().join("ffi-tests").join(source);
    let include = root().join("include");
    let out = dir.join(exe);
    let mut cmd = match src.extension().and_then(|e| e.to_str()) {
        Some("c") => {
            let mut c = Command::new("gcc");
            c.args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-g"]);
            c
        }
        Some("cpp") => {
            let mut c = Command::new("g++");
            c.args(["-std=c++17", "-Wall", "-Wextra", "-Werror", "-g"]);
            c
        }
        _ => {
            let module = dir.join("janus.o");
            if !module.exists() {
                run(Command::new("gfortran")
                    .args(["-std=f2018", "-Wall", "-Werror", "-c", "-J"])
                    .arg(dir)
                    .arg(include.join("janus.f90"))
                    .arg("-o")
                    .arg(&module));
            }
            let mut c = Command::new("gfortran");
            c.args(["-std=f2018", "-Wall", "-g", "-I"])
                .arg(dir)
                .arg(&module);
            c
        }
    };
    run(cmd
        .arg("-I")
        .arg(&include)
        .arg(&src)
        .arg(lib_dir().join("libjanus.a"))
        .args(SYSTEM_LIBS)
        .arg("-o")
        .arg(&out));
    out
}

/// `exe args` under valgrind: any memory error or leak fails.
fn valgrind(exe: &Path, args: &[&str]) -> String {
    let supp = root().join("ffi-tests/valgrind.supp");
    run(Command::new("valgrind")
        .args(["-q", "--error-exitcode=1", "--leak-check=full"])
        .arg(format!("--suppressions={}", supp.display()))
        .arg(exe)
        .args(args))
}

fn values(text: &str) -> Vec<f64> {
    text.split_whitespace()
        .map(|v| v.parse().unwrap_or_else(|_| panic!("not a number: {v}")))
        .collect()
}

/// What the scene programs print, computed through the Rust API.
fn expected() -> Vec<f64> {
    expected_with(native(true))
}

/// What `sim` prints before its first step and after each of `STEPS`.
fn expected_with(mut sim: kernel::Simulation) -> Vec<f64> {
    let mut out = observe_native(&mut sim);
    for _ in 0..STEPS {
        sim.step(DT).unwrap();
        out.extend(observe_native(&mut sim));
    }
    out
}

#[test]
fn c_scene_matches_the_rust_api_bit_for_bit_under_valgrind() {
    let dir = scratch("c");
    let exe = build(&dir, "scene.c", "scene");
    let want = expected();
    for (threads, variant) in [
        ("1", "heap"),
        ("2", "heap"),
        ("1", "callback"),
        ("2", "caller-memory"),
    ] {
        let got = values(&valgrind(&exe, &[threads, variant]));
        assert_eq!(got.len(), 29 * (STEPS + 1), "{threads} {variant}");
        assert_bits(&got, &want);
    }
}

#[test]
fn cpp_scene_matches_the_rust_api_bit_for_bit() {
    let dir = scratch("cpp");
    let exe = build(&dir, "scene.cpp", "scene_cpp");
    let want = expected();
    for threads in ["1", "2"] {
        assert_bits(&values(&run(Command::new(&exe).arg(threads))), &want);
    }
}

#[test]
fn fortran_scene_matches_the_rust_api_bit_for_bit() {
    let dir = scratch("fortran");
    let exe = build(&dir, "scene.f90", "scene_f90");
    let want = expected();
    for threads in ["1", "2"] {
        assert_bits(&values(&run(Command::new(&exe).arg(threads))), &want);
    }
}

/// The external forces of `host_parts.c` and `host_parts.f90`.
fn host_external() -> kernel::external::ExternalView<'static> {
    kernel::external::ExternalView {
        fx: &[0.4, -1.1, 0.25],
        fy: &[-0.7, 0.3, 0.9],
        torque: &[0.2, 0.6, -0.5],
    }
}

/// A host loop through the parts, with external forces (`host_parts.c`):
/// its checks pass under valgrind and it steps as the Rust API does with the
/// same external forces, bit for bit.
#[test]
fn host_parts_under_valgrind_match_the_rust_api() {
    let dir = scratch("parts");
    let exe = build(&dir, "host_parts.c", "host_parts");
    let got = values(&valgrind(&exe, &[]));
    let mut sim = native(true);
    sim.set_external_forces(host_external()).unwrap();
    assert_eq!(got.len(), 29 * (STEPS + 1));
    assert_bits(&got, &expected_with(sim));
}

/// The parts through the Fortran module (`host_parts.f90`): forces and
/// velocities before and after one step equal the Rust API's dynamics with
/// the same external forces, bit for bit.
#[test]
fn fortran_parts_match_the_rust_api() {
    let dir = scratch("fortran-parts");
    let exe = build(&dir, "host_parts.f90", "host_parts_f90");
    let got = values(&run(&mut Command::new(&exe)));
    let mut sim = native(true);
    sim.set_external_forces(host_external()).unwrap();
    let mut want = Vec::new();
    for step in 0..2 {
        if step > 0 {
            sim.step(DT).unwrap();
        }
        let d = sim.dynamics().unwrap();
        for v in [&d.fx, &d.fy, &d.torque, &d.vx, &d.vy, &d.omega] {
            want.extend_from_slice(v);
        }
    }
    assert_bits(&got, &want);
}

#[test]
fn error_handling_under_valgrind() {
    let dir = scratch("errors");
    let exe = build(&dir, "error_handling.c", "error_handling");
    let out = valgrind(&exe, &[]);
    assert!(out.contains("all statuses as documented"), "{out}");
}

/// The functions of janus.h with their argument counts: every declaration
/// (comments and preprocessor lines removed, split at `;`) whose name, the
/// identifier before its first `(`, starts with `janus_`; typedefs aside.
fn header_functions() -> Vec<(String, usize)> {
    let text = std::fs::read_to_string(root().join("include/janus.h")).unwrap();
    let mut code = String::new();
    let mut rest = text.as_str();
    while let Some(at) = rest.find("/*") {
        code.push_str(&rest[..at]);
        rest = &rest[at + rest[at..].find("*/").unwrap() + 2..];
    }
    code.push_str(rest);
    let code: String = code
        .lines()
        .filter(|l| !l.trim_start().starts_with('#'))
        .map(|l| l.split("//").next().unwrap())
        .collect::<Vec<_>>()
        .join("\n");
    let mut out = Vec::new();
    for decl in code.split(';').filter(|d| !d.contains("typedef")) {
        let Some(open) = decl.find('(') else {
            continue;
        };
        let head = decl[..open].trim_end();
        let start = head
            .rfind(|c: char| !(c.is_alphanumeric() || c == '_'))
            .map_or(0, |k| k + 1);
        let name = &head[start..];
        if !name.starts_with("janus_") {
            continue;
        }
        let args = decl[open + 1..decl.rfind(')').unwrap()].trim();
        let n = match args {
            "void" => 0,
            a => a.split(',').count(),
        };
        out.push((name.to_string(), n));
    }
    out
}

/// The bind(c) interfaces of janus.f90 with their argument counts.
fn fortran_interfaces() -> Vec<(String, usize)> {
    let text = std::fs::read_to_string(root().join("include/janus.f90")).unwrap();
    let joined = text.replace("&\n", " ");
    let mut out = Vec::new();
    for line in joined.lines() {
        let l = line.trim();
        let Some(at) = l.find("bind(c, name=\"") else {
            continue;
        };
        let name = l[at + 14..].split('"').next().unwrap().to_string();
        if !name.starts_with("janus_") {
            continue;
        }
        let open = l.find('(').unwrap();
        let close = l[open..].find(')').unwrap() + open;
        let args = l[open + 1..close].trim();
        let n = if args.is_empty() {
            0
        } else {
            args.split(',').count()
        };
        out.push((name, n));
    }
    out
}

#[test]
fn fortran_module_matches_the_header() {
    let mut h = header_functions();
    let mut f = fortran_interfaces();
    assert!(
        h.iter()
            .any(|(n, k)| n == "janus_simulation_create_in" && *k == 11),
        "{h:?}"
    );
    h.sort();
    f.sort();
    assert_eq!(h, f, "janus.h (left) and janus.f90 (right) differ");
    let dir = scratch("sizes");
    let c = run(&mut Command::new(build(&dir, "sizes.c", "sizes_c")));
    let fortran = run(&mut Command::new(build(&dir, "sizes.f90", "sizes_f90")));
    assert_eq!(c, fortran);
    let structs = std::fs::read_to_string(root().join("include/janus.h"))
        .unwrap()
        .matches("typedef struct janus_")
        .count();
    // Every struct but the opaque janus_simulation is printed.
    assert_eq!(c.lines().count(), structs - 1, "{c}");
}

#[test]
fn install_and_pkg_config_then_build_the_examples() {
    let dir = scratch("install");
    let prefix = dir.join("prefix");
    run(Command::new(root().join("scripts/install.sh"))
        .arg(&prefix)
        .arg(lib_dir()));
    let pc = prefix.join("lib/pkgconfig");
    let flags = run(Command::new("pkg-config")
        .args(["--cflags", "--libs", "janus"])
        .env("PKG_CONFIG_PATH", &pc));
    let want = format!("-I{0}/include -L{0}/lib -ljanus", prefix.display());
    assert_eq!(flags.trim(), want);
    let libdir = prefix.join("lib");
    // C, linked against the installed shared library with pkg-config's flags.
    let c = dir.join("driver_c");
    run(Command::new("gcc")
        .args(["-std=c11", "-Wall", "-Werror"])
        .arg(root().join("examples/c/driver.c"))
        .args(flags.split_whitespace())
        .arg("-o")
        .arg(&c));
    let out = run(Command::new(&c).env("LD_LIBRARY_PATH", &libdir));
    assert!(out.contains("after 10 steps"), "{out}");
    // C++, the same way.
    let cpp = dir.join("driver_cpp");
    run(Command::new("g++")
        .args(["-std=c++17", "-Wall", "-Werror"])
        .arg(root().join("examples/cpp/driver.cpp"))
        .args(flags.split_whitespace())
        .arg("-o")
        .arg(&cpp));
    let out = run(Command::new(&cpp).env("LD_LIBRARY_PATH", &libdir));
    assert!(out.contains("checkpoint resumed bit for bit"), "{out}");
    // Fortran, against the installed module source and static library.
    let module = dir.join("janus.o");
    run(Command::new("gfortran")
        .args(["-std=f2018", "-c", "-J"])
        .arg(&dir)
        .arg(prefix.join("include/janus.f90"))
        .arg("-o")
        .arg(&module));
    let f = dir.join("driver_f90");
    run(Command::new("gfortran")
        .arg("-I")
        .arg(&dir)
        .arg(root().join("examples/fortran/driver.f90"))
        .arg(&module)
        .arg(libdir.join("libjanus.a"))
        .args(SYSTEM_LIBS)
        .arg("-o")
        .arg(&f));
    let out = run(&mut Command::new(&f));
    assert!(out.contains("GMRES solved"), "{out}");
}
